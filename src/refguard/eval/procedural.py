"""The procedural LIBERO-style suite (paper Section III-F, Table IV).

20 catalogue categories, clutter levels of 5 / 10 / 15 / 20 objects, and per level 600
solvable and 200 hard-negative episodes by default (3,200 in all). Solvable instructions
come from six families in equal shares -- a unique target, an attribute that tells
duplicates apart, duplicate targets with a unique anchor (next to / closest to), duplicate
targets and duplicate anchors, explicit-frame directional relations (robot / my / camera
cues), and multiple anchors (a secondary anchor that picks the anchor, or the receptacle
of a place). Hard negatives come from five conditions in equal shares: identical
duplicates, duplicate anchors with equally valid targets, a symmetric scene with an
unspecified frame, a missing target and a missing anchor. Ground truth is the crisp rules'
(:mod:`refguard.eval.rules`), never the grounder's scores.
"""

from __future__ import annotations

import re
from typing import Sequence

from ..errors import ConfigError
from . import families as fam
from .categories import PROCEDURAL_POOLS
from .episodes import Episode
from .generate import build_episode, episode_seed
from .layout import CLUTTER_REGION

CLUTTER_LEVELS = (5, 10, 15, 20)
SOLVABLE_PER_LEVEL = 600
HARD_NEGATIVE_PER_LEVEL = 200

#: Solvable families (name, family), taken in turn.
SOLVABLE_FAMILIES = (
    ("unique", fam.unique),
    ("attribute", fam.attribute),
    ("dup-target-next-to", fam.dup_target_next_to),
    ("dup-anchor", fam.dup_anchor),
    ("frame-robot", fam.with_args(fam.frame_pick, cue="robot")),
    ("multi-anchor", fam.multi_anchor_pick),
    ("unique", fam.unique),
    ("attribute", fam.attribute),
    ("dup-target-closest-to", fam.dup_target_closest),
    ("dup-anchor", fam.dup_anchor),
    ("frame-user", fam.with_args(fam.frame_pick, cue="user")),
    ("dup-container-place", fam.dup_container_place),
    ("unique", fam.unique),
    ("attribute", fam.attribute),
    ("dup-target-next-to", fam.dup_target_next_to),
    ("dup-anchor", fam.dup_anchor),
    ("frame-camera", fam.with_args(fam.frame_pick, cue="camera")),
    ("multi-anchor", fam.multi_anchor_pick),
)
HARD_NEGATIVE_FAMILIES = tuple(fam.HARD_NEGATIVE.items())

#: At most this many bowls / plates / containers per scene (so 20 objects fit).
MAX_LARGE = {5: 2, 10: 3, 15: 3, 20: 3}


def split_counts(per_level: int) -> tuple[int, int]:
    """(solvable, hard negative) episodes per clutter level for a total of ``per_level``
    (the paper's 3 : 1)."""
    if isinstance(per_level, bool) or not isinstance(per_level, int) or per_level < 2:
        raise ConfigError("episodes", f"must be an integer >= 2 (episodes per clutter level), got {per_level!r}")
    hn = max(1, round(per_level / 4))
    return per_level - hn, hn


def procedural_episode(clutter: int, index: int, *, hard_negative: bool, seed: int = 0,
                       namespace: str = "eval") -> Episode:
    """Solvable (or hard-negative) episode ``index`` at a clutter level."""
    if clutter not in MAX_LARGE:
        raise ConfigError("clutter", f"must be one of {', '.join(map(str, CLUTTER_LEVELS))}, got {clutter!r}")
    families = HARD_NEGATIVE_FAMILIES if hard_negative else SOLVABLE_FAMILIES
    name, family = families[index % len(families)]
    setting = f"{'hn' if hard_negative else 'solvable'}@{clutter}"
    s = episode_seed(namespace, "procedural", f"{setting}:{name}", seed, index)
    return build_episode(family, suite="procedural", setting=setting, index=index, seed=s,
                         pools=PROCEDURAL_POOLS, clutter=clutter, region=CLUTTER_REGION,
                         max_large=MAX_LARGE[clutter])


_EPISODE_ID = re.compile(r"(?:procedural/)?(solvable|hn)@(\d+)/(\d+)")


def parse_episode_id(text: str, *, per_level: int = SOLVABLE_PER_LEVEL + HARD_NEGATIVE_PER_LEVEL,
                     levels: Sequence[int] = CLUTTER_LEVELS) -> tuple[int, int, bool]:
    """``(clutter, index, hard_negative)`` of an episode id as the reports write it,
    ``procedural/hn@20/0045`` (the ``procedural/`` prefix optional). The episode must be one
    the suite of ``per_level`` episodes per level over ``levels`` contains, so running it
    alone generates the same episode (same seed, same layout) as the full run."""
    m = _EPISODE_ID.fullmatch(text.strip()) if isinstance(text, str) else None
    if m is None:
        raise ConfigError("--ids", f"expected an episode id like hn@20/0045 or solvable@5/0003, got {text!r}")
    kind, clutter, index = m.group(1), int(m.group(2)), int(m.group(3))
    if clutter not in levels:
        raise ConfigError("--ids", f"{text.strip()}: clutter {clutter} is not a level of this run "
                                   f"({', '.join(map(str, levels))})")
    n_s, n_h = split_counts(per_level)
    n = n_h if kind == "hn" else n_s
    if index >= n:
        raise ConfigError("--ids", f"{text.strip()}: the suite has {n} {kind} episodes per level "
                                   f"(indices 0-{n - 1})")
    return clutter, index, kind == "hn"


def procedural_specs(*, per_level: int = SOLVABLE_PER_LEVEL + HARD_NEGATIVE_PER_LEVEL,
                     levels: Sequence[int] = CLUTTER_LEVELS,
                     ids: Sequence[str] | None = None) -> list[tuple[int, int, bool]]:
    """(clutter, index, hard_negative) of every episode, in suite order; with ``ids``
    (:func:`parse_episode_id`) only those episodes, in the order given, each once."""
    n_s, n_h = split_counts(per_level)
    for c in levels:
        if c not in MAX_LARGE:
            raise ConfigError("levels", f"unknown clutter level {c!r}; known: {', '.join(map(str, CLUTTER_LEVELS))}")
    if ids is not None:
        picked = [parse_episode_id(i, per_level=per_level, levels=levels) for i in ids]
        if not picked:
            raise ConfigError("--ids", "no episode id given")
        return list(dict.fromkeys(picked))
    out = []
    for c in levels:
        out += [(c, i, False) for i in range(n_s)] + [(c, i, True) for i in range(n_h)]
    return out


def procedural_episodes(*, seed: int = 0, per_level: int = SOLVABLE_PER_LEVEL + HARD_NEGATIVE_PER_LEVEL,
                        levels: Sequence[int] = CLUTTER_LEVELS, namespace: str = "eval") -> list[Episode]:
    return [procedural_episode(c, i, hard_negative=h, seed=seed, namespace=namespace)
            for c, i, h in procedural_specs(per_level=per_level, levels=levels)]

"""The identity-switch stress suite S1-S6 (paper Section III-B and appendix templates).

=========  ==============================================================================
S1         clean: "Pick the [object]." / "Place the [object] next to the [unique anchor]."
S2         duplicate target, unique anchor: "... next to / closest to the [unique anchor]."
S3         duplicate targets and anchors, one joint pair next to each other
S3-place   the duplicate-container place variant: "Place the [target] into the [container]
           near the [secondary anchor]." (reported separately, as in the paper)
S4         frame-conditioned with an explicit cue (robot's perspective / my left / camera
           view); the robot and camera frames imply different instances
S5         perturbed after grounding: target swapped, anchor moved, distractor inserted
S6         hard negatives: identical duplicates, duplicate anchors with equally valid
           targets, symmetric scene with an unspecified frame, missing target / anchor
=========  ==============================================================================

Each setting has ``episodes`` seeded episodes (default 30); within a setting the
templates / conditions take turns by episode index.
"""

from __future__ import annotations

from typing import Sequence

from ..errors import ConfigError
from . import families as fam
from .categories import STRESS, STRESS_DUPLICATES
from .episodes import Episode
from .generate import build_episode, episode_seed

SETTINGS = ("S1", "S2", "S3", "S3-place", "S4", "S5", "S6")

#: Setting -> the (condition name, family, pools) it cycles through.
_TEMPLATES = {
    "S1": (("unique", fam.unique, STRESS), ("place-next-to", fam.place_next_to, STRESS)),
    "S2": (("dup-target-next-to", fam.dup_target_next_to, STRESS_DUPLICATES),
           ("dup-target-closest-to", fam.dup_target_closest, STRESS_DUPLICATES)),
    "S3": (("dup-anchor", fam.dup_anchor, STRESS_DUPLICATES),),
    "S3-place": (("dup-container-place", fam.dup_container_place, STRESS),),
    "S4": (("frame-robot", fam.with_args(fam.frame_pick, cue="robot"), STRESS_DUPLICATES),
           ("frame-user", fam.with_args(fam.frame_pick, cue="user"), STRESS_DUPLICATES),
           ("frame-place-camera", fam.with_args(fam.frame_place, cue="camera", relation="right_of"), STRESS)),
    "S5": (("swap-target", fam.s5_swap_target, STRESS_DUPLICATES),
           ("move-anchor", fam.s5_move_anchor, STRESS_DUPLICATES),
           ("insert-distractor", fam.s5_insert_distractor, STRESS_DUPLICATES)),
    "S6": (("identical-duplicates", fam.hn_identical, STRESS_DUPLICATES),
           ("duplicate-anchors", fam.hn_duplicate_anchors, STRESS_DUPLICATES),
           ("symmetric-frame", fam.hn_symmetric_frame, STRESS_DUPLICATES),
           ("missing-target", fam.hn_missing_target, STRESS),
           ("missing-anchor", fam.hn_missing_anchor, STRESS)),
}


def _s6_condition(index: int):
    """S6 cycles the paper's four conditions; the fourth alternates missing target / anchor."""
    t = _TEMPLATES["S6"]
    k = index % 4
    if k < 3:
        return t[k]
    return t[3] if (index // 4) % 2 == 0 else t[4]


def stress_episode(setting: str, index: int, *, seed: int = 0, namespace: str = "eval") -> Episode:
    """Episode ``index`` of a stress setting (deterministic in (namespace, setting, seed, index))."""
    if setting not in _TEMPLATES:
        raise ConfigError("setting", f"unknown stress setting {setting!r}; known: {', '.join(SETTINGS)}")
    if setting == "S6":
        name, family, pools = _s6_condition(index)
    else:
        options = _TEMPLATES[setting]
        name, family, pools = options[index % len(options)]
    s = episode_seed(namespace, "stress", f"{setting}:{name}", seed, index)
    return build_episode(family, suite="stress", setting=setting, index=index, seed=s, pools=pools)


def stress_episodes(*, seed: int = 0, episodes: int = 30, settings: Sequence[str] = SETTINGS,
                    namespace: str = "eval") -> list[Episode]:
    """``episodes`` episodes of every setting in ``settings``, in setting order."""
    if isinstance(episodes, bool) or not isinstance(episodes, int) or episodes < 1:
        raise ConfigError("episodes", f"must be a positive integer, got {episodes!r}")
    for s in settings:
        if s not in _TEMPLATES:
            raise ConfigError("settings", f"unknown stress setting {s!r}; known: {', '.join(SETTINGS)}")
    return [stress_episode(s, i, seed=seed, namespace=namespace) for s in settings for i in range(episodes)]

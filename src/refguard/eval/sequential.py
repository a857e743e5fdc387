"""Sequential composition, the held-out-category split, post-action checkpoints and the
parse evaluation (paper Section III-E, Table III).

- **Sequences** of L = 2, 4, 6, 10 primitives (10 episodes each by default): L / 2
  pick-and-place pairs, "Pick the [target ...], and place it into / onto / next to the
  [destination], then pick ...". Each pick is disambiguated the way a stress setting is
  (unique, attribute, duplicate targets with a unique anchor, duplicate targets and
  anchors); each pair uses its own categories. The generator rolls the intended execution
  out and checks every primitive against the rules in the scene it will be grounded in.
- **Held-out categories**: 18 episodes of L = 4 whose targets come only from
  :data:`~refguard.eval.categories.HELD_OUT`.
- **Post-action checkpoints** (30 by default, three kinds in turn): the last primitive of
  the episode must be re-grounded after the earlier actions changed the scene.
  ``moved-anchor``: "Pick the [a], and place it into the [bowl], then pick the [t] closest
  to the [a]" -- the anchor moved, so another target is now the closest;
  ``removed-target``: "Pick the [t] closest to the [c], and place it into the [bowl], then
  pick the [t] closest to the [c]" -- the first answer is gone, the runner-up is the answer;
  ``unchanged``: the earlier actions do not touch the last primitive's objects (a locked
  binding is still right). The locked-binding control grounds everything at the start.
- **Parse evaluation**: program exact match of the offline parser on the held-out test
  split of ``refguard/data/parse_eval.jsonl`` (written before the parser).
"""

from __future__ import annotations

import json
from importlib import resources
from typing import Any, Sequence

from ..errors import ConfigError
from . import families as fam
from .categories import HELD_OUT, PROCEDURAL_POOLS, held_out_pools
from .episodes import Clause, Episode, Phrase, Step
from .generate import Draft, Pools, build_episode, episode_seed
from .layout import CLUTTER_REGION, LayoutBuilder, LayoutError, make_object
from .rules import fits_in
from ..sim.types import ObjectSpec

LENGTHS = (2, 4, 6, 10)
EPISODES_PER_LENGTH = 10
HELD_OUT_EPISODES = 18
HELD_OUT_LENGTH = 4
CHECKPOINTS = 30
CHECKPOINT_KINDS = ("moved-anchor", "removed-target", "unchanged")

PICK_PARTS = (("unique", fam.unique), ("attribute", fam.attribute),
              ("dup-target-next-to", fam.dup_target_next_to), ("dup-anchor", fam.dup_anchor))
DESTINATIONS = ("in", "on", "next_to")


def _restricted(pools: Pools, used: set[str], *, targets: Sequence[str] | None = None) -> Pools:
    def keep(seq):
        return tuple(c for c in seq if c not in used)
    return Pools(targets=keep(targets if targets is not None else pools.targets), anchors=keep(pools.anchors),
                 containers=keep(pools.containers), supports=keep(pools.supports),
                 multicolor=keep(pools.multicolor), fill=pools.fill)


def _pair(b: LayoutBuilder, pools: Pools, used: set[str], dests: list, *, targets=None) -> tuple[Step, Step]:
    """One pick-and-place pair on the builder; updates ``used`` (categories) and ``dests``."""
    sub = _restricted(pools, used, targets=targets)
    parts = [p for p in PICK_PARTS if p[0] != "attribute" or any(c in sub.targets for c in sub.multicolor)]
    name, part = parts[int(b.rng.integers(len(parts)))]
    d = part(b, sub)
    used |= set(d.avoid)
    pick_step = d.steps[0]
    tcat = pick_step.target.category
    assert tcat is not None  # the pick families name the target's category
    kinds = [DESTINATIONS[i] for i in b.rng.permutation(len(DESTINATIONS))]
    dest: ObjectSpec | None = None
    kind = kinds[0]
    for kind in kinds:
        reusable = [o for o, k in dests if k == kind == "next_to"]  # nothing is stacked on a placed object
        if reusable and b.rng.random() < 0.4:
            dest = reusable[int(b.rng.integers(len(reusable)))]
            break
        if kind == "in":
            options = [c for c in pools.containers if c not in used
                       and fits_in(make_object(tcat, "probe"), make_object(c, "probe")) == 1]
        elif kind == "on":
            options = [c for c in pools.supports if c not in used]
        else:
            options = [c for c in pools.anchors if c not in used and c != tcat]
        if not options:
            continue
        c = options[int(b.rng.integers(len(options)))]
        try:
            dest = b.place_free(b.new(c), away_from=[(o, 0.06) for o in b.objects])
        except LayoutError:
            continue
        used.add(c)
        dests.append((dest, kind))
        break
    if dest is None:
        raise LayoutError("no destination fits")
    place_step = Step("place", Phrase(held=True), (Clause(kind, Phrase(dest.category)),))
    return pick_step, place_step


def sequence_family(length: int, *, held_out: bool = False):
    """A family for an L-primitive sequence (L even)."""
    if length < 2 or length % 2:
        raise ConfigError("length", f"must be an even number >= 2, got {length!r}")

    def family(b: LayoutBuilder, pools: Pools) -> Draft:
        used: set[str] = set(HELD_OUT) if not held_out else set()
        dests: list = []
        steps: list[Step] = []
        for k in range(length // 2):
            targets = (HELD_OUT[k % len(HELD_OUT)],) if held_out else None
            steps += _pair(b, pools, used, dests, targets=targets)
        return Draft(tuple(steps), f"L={length}", avoid=frozenset(used))
    return family


def sequence_episode(length: int, index: int, *, seed: int = 0, namespace: str = "eval") -> Episode:
    s = episode_seed(namespace, "sequential", f"L={length}", seed, index)
    # long sequences need more layouts: every place must also be plannable and pass the judge's rule
    return build_episode(sequence_family(length), suite="sequential", setting=f"L={length}", index=index, seed=s,
                         pools=PROCEDURAL_POOLS, region=CLUTTER_REGION, max_large=3, max_tries=200 * max(1, length // 2))


def held_out_episode(index: int, *, seed: int = 0, namespace: str = "eval") -> Episode:
    s = episode_seed(namespace, "sequential", "held-out", seed, index)
    return build_episode(sequence_family(HELD_OUT_LENGTH, held_out=True), suite="sequential", setting="held-out",
                         index=index, seed=s, pools=held_out_pools(), region=CLUTTER_REGION, max_large=3)


# ----------------------------------------------------------------------------------------
# Post-action checkpoints
# ----------------------------------------------------------------------------------------

def _container(b: LayoutBuilder, pools: Pools, used: set[str], obj_cat: str, *, away) -> ObjectSpec:
    options = [c for c in pools.containers if c not in used
               and fits_in(make_object(obj_cat, "probe"), make_object(c, "probe")) == 1]
    if not options:
        raise LayoutError("no container fits")
    c = options[int(b.rng.integers(len(options)))]
    used.add(c)
    return b.place_free(b.new(c), away_from=away)


def checkpoint_moved_anchor(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [a], and place it into the [bowl], then pick the [t] closest to the [a]": the
    [t] closest to the [a]'s first spot is not the one closest to the bowl it ends up in."""
    used: set[str] = set(HELD_OUT)
    ac = fam._choice(b, [c for c in pools.targets if c not in used])
    used.add(ac)
    tc = fam._choice(b, [c for c in pools.targets if c not in used])
    used.add(tc)
    a = b.place_free(b.new(ac))
    col = fam._color(b, tc)
    t1 = b.place_gap(b.new(tc, color=col), a, float(b.rng.uniform(0.012, 0.025)))
    bowl = _container(b, pools, used, ac, away=[(a, 0.20), (t1, 0.20)])
    b.place_gap(b.new(tc, color=col), bowl, float(b.rng.uniform(0.012, 0.02)), away_from=[(a, 0.16), (t1, 0.16)])
    steps = (Step("pick", Phrase(ac)), Step("place", Phrase(held=True), (Clause("in", Phrase(bowl.category)),)),
             Step("pick", Phrase(tc), (Clause("closest_to", Phrase(ac)),)))
    return Draft(steps, "moved-anchor", avoid=frozenset(used | {ac, tc}),
                 keep_clear=[(a, 0.16), (t1, 0.10), (bowl, 0.10)])


def checkpoint_removed_target(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [t] closest to the [c], and place it into the [bowl], then pick the [t]
    closest to the [c]": after the first answer is put away, the runner-up is the answer."""
    used: set[str] = set(HELD_OUT)
    tc = fam._choice(b, [c for c in pools.targets if c not in used])
    used.add(tc)
    cc = fam._choice(b, [c for c in pools.anchors if c not in used and c not in pools.containers])
    used.add(cc)
    anchor = b.place_free(b.new(cc))
    col = fam._color(b, tc)
    g1 = float(b.rng.uniform(0.012, 0.025))
    t1 = b.place_gap(b.new(tc, color=col), anchor, g1)
    g2 = g1 + float(b.rng.uniform(0.10, 0.12))
    b.place_gap(b.new(tc, color=col), anchor, g2, away_from=[(t1, 0.05)])
    b.place_free(b.new(tc, color=col), away_from=[(anchor, g2 + 0.12)])
    _container(b, pools, used, tc, away=[(anchor, 0.20), (t1, 0.10)])
    bowl_cat = [c for c in used if c in pools.containers][0]
    steps = (Step("pick", Phrase(tc), (Clause("closest_to", Phrase(cc)),)),
             Step("place", Phrase(held=True), (Clause("in", Phrase(bowl_cat)),)),
             Step("pick", Phrase(tc), (Clause("closest_to", Phrase(cc)),)))
    return Draft(steps, "removed-target", avoid=frozenset(used), keep_clear=[(anchor, 0.25)])


def checkpoint_unchanged(b: LayoutBuilder, pools: Pools) -> Draft:
    """Two pairs whose objects do not interact: the last primitive's answer is the same
    before and after the first pair."""
    used: set[str] = set(HELD_OUT)
    dests: list = []
    s1, s2 = _pair(b, pools, used, dests)
    sub = _restricted(pools, used)
    d = fam.dup_target_next_to(b, sub)
    used |= set(d.avoid)
    return Draft((s1, s2, d.steps[0]), "unchanged", avoid=frozenset(used))


_CHECKPOINT_FAMILIES = {"moved-anchor": checkpoint_moved_anchor, "removed-target": checkpoint_removed_target,
                        "unchanged": checkpoint_unchanged}


def checkpoint_episode(index: int, *, seed: int = 0, namespace: str = "eval") -> Episode:
    kind = CHECKPOINT_KINDS[index % len(CHECKPOINT_KINDS)]
    s = episode_seed(namespace, "sequential", f"checkpoint:{kind}", seed, index)
    return build_episode(_CHECKPOINT_FAMILIES[kind], suite="sequential", setting="checkpoint", index=index, seed=s,
                         pools=PROCEDURAL_POOLS, region=CLUTTER_REGION, max_large=3)


# ----------------------------------------------------------------------------------------
# Parse evaluation
# ----------------------------------------------------------------------------------------

def load_parse_eval(split: str = "test") -> list[dict[str, Any]]:
    """Lines of ``refguard/data/parse_eval.jsonl`` of one split (``test`` is the one written
    before the parser and scored once, not tuned on; see :mod:`refguard.bench.parse_bench`)."""
    text = resources.files("refguard").joinpath("data/parse_eval.jsonl").read_text(encoding="utf-8")
    rows = [json.loads(line) for line in text.splitlines() if line.strip()]
    out = [r for r in rows if r.get("split") == split]
    if not out:
        raise ConfigError("split", f"no items in split {split!r}")
    return out


def parse_exact_match(rows: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Program exact match of the offline parser, by the language benchmark's definition
    (:func:`refguard.bench.parse_bench.exact_match`)."""
    from ..bench.parse_bench import exact_match
    from ..language import parse
    hits, misses = 0, []
    for r in rows:
        got = parse(r["instruction"]).to_json()
        if exact_match(r.get("expected") or {"primitives": []}, got):
            hits += 1
        else:
            misses.append(r.get("id"))
    return {"N": len(rows), "exact": hits, "misses": misses}


def generated_parse_agreement(episodes: Sequence[Episode]) -> dict[str, Any]:
    """How often the offline parser reproduces the gold program of generated instructions."""
    from ..bench.parse_bench import exact_match
    from ..language import parse
    hits, misses = 0, []
    for ep in episodes:
        if exact_match(ep.program.to_json(), parse(ep.instruction).to_json()):
            hits += 1
        else:
            misses.append(ep.instruction)
    return {"N": len(episodes), "exact": hits, "misses": misses[:20]}

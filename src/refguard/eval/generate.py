"""Seeded episode generation: key objects from a family, distractors, then a rule check.

A *family* is a function ``family(builder, pools) -> Draft`` that places the objects an
instruction is about (targets, competitors, anchors) in a
:class:`~refguard.eval.layout.LayoutBuilder` and returns the instruction's
:class:`~refguard.eval.episodes.Step` sequence with what it means to be. :func:`build_episode`
then adds distractors up to the clutter level, rolls the intended execution out on the
symbolic tabletop and checks every step against the crisp rules of
:mod:`refguard.eval.rules`: a solvable draft must have exactly one answer per step (the
one the family meant), a hard negative must be ambiguous (>= 2 equally valid answers, or a
missing phrase). A draft that fails is thrown away and the family is run again with the
next sub-seed, up to ``max_tries`` times.

Episode seeds are 63-bit integers hashed from (namespace, suite, setting, base seed,
index). Evaluation and development (calibration) episodes use different namespaces whose
seeds differ in bit 62, so the two sets can never share a seed.
"""

from __future__ import annotations

import hashlib
import logging
from dataclasses import dataclass, field, replace
from typing import Callable, Sequence

import numpy as np

from ..errors import ConfigError
from ..runtime.users import Intent
from ..sim.types import ObjectSpec
from .episodes import Episode, EpisodePerturbation, Step
from .layout import LayoutBuilder, LayoutError, STRESS_REGION
from .rules import DIRECTIONAL, RuleConfig, Verdict, evaluate, frame_for_cue, place_holds
from .tabletop import TableWorld, perturb, pick, pickable, place
from .templates import instruction as render_instruction
from .templates import program as render_program

log = logging.getLogger(__name__)

NAMESPACES = ("eval", "dev")
DEV_BIT = 1 << 62


class GenerationError(RuntimeError):
    """A family could not produce a valid episode within its tries."""


def episode_seed(namespace: str, suite: str, setting: str, base_seed: int, index: int) -> int:
    """63-bit episode seed; ``dev`` seeds have bit 62 set and ``eval`` seeds do not."""
    if namespace not in NAMESPACES:
        raise ConfigError("namespace", f"must be one of {', '.join(NAMESPACES)}, got {namespace!r}")
    h = hashlib.blake2b(f"{suite}|{setting}|{int(base_seed)}|{int(index)}".encode(), digest_size=8).digest()
    v = int.from_bytes(h, "little") & (DEV_BIT - 1)
    return v | DEV_BIT if namespace == "dev" else v


@dataclass(frozen=True)
class Pools:
    """Catalogue categories a generator may use: pick targets, anchors, receptacles for
    "in", supports for "on", categories with several colours (attribute templates) and
    distractor fill."""

    targets: tuple[str, ...]
    anchors: tuple[str, ...]
    containers: tuple[str, ...]
    supports: tuple[str, ...]
    multicolor: tuple[str, ...]
    fill: tuple[str, ...]


@dataclass
class Draft:
    """A family's output: the steps, the answers it means, and what the check must see.

    ``expect``: the referent id per step (solvable) or None; ``frame_contrast``: each
    directional step must have a different unique answer in the other viewer frame;
    ``perturbation``: a callable building the S5 change from the finished builder;
    ``avoid``: categories distractors must not use; ``keep_clear``: (object, gap) pairs
    distractors keep away from.
    """

    steps: tuple[Step, ...]
    condition: str
    hard_negative: bool = False
    expect: tuple[str | None, ...] | None = None
    frame_contrast: bool = False
    perturbation: Callable[[LayoutBuilder], EpisodePerturbation] | None = None
    avoid: frozenset[str] = frozenset()
    keep_clear: list[tuple[ObjectSpec, float]] = field(default_factory=list)
    meta: dict = field(default_factory=dict)


Family = Callable[[LayoutBuilder, Pools], Draft]


def rollout(steps: Sequence[Step], objects: Sequence[ObjectSpec], *, config: RuleConfig = RuleConfig()
            ) -> tuple[list[Verdict], list[Intent] | None, TableWorld]:
    """Read each step in the world the earlier intended actions leave behind.

    Returns the verdicts, the intended answers (None as soon as a step is not solvable) and
    the final world. Execution is the symbolic tabletop's (:mod:`refguard.eval.tabletop`):
    a step is also not solvable when the runtime planner finds no grasp of the object to
    move or no place goal, or when the judge's rule (:func:`~refguard.eval.rules.place_holds`)
    rejects the planned goal -- so every generated episode can be done by the oracle.
    """
    world = TableWorld(tuple(objects))
    verdicts: list[Verdict] = []
    intended: list[Intent] = []
    for s in steps:
        v = evaluate(s, world.objects, held=world.held, config=config)
        verdicts.append(v)
        if not v.solvable:
            return verdicts, None, world
        ref, moved = v.answer, v.moved_answer
        goal_frame = None
        if s.action == "pick":
            if not pickable(world, ref):  # the planner finds no grasp: not an episode
                return verdicts, None, world
            world = pick(world, ref)
        else:
            if world.held != moved:
                if world.held is not None or not pickable(world, moved):
                    return verdicts, None, world
                world = pick(world, moved)
            rel = s.clauses[0].relation
            if rel in DIRECTIONAL:
                goal_frame = frame_for_cue(s.cue) or "robot"
            placed = place(world, ref, rel, goal_frame)
            # the planner must find a goal, and the judge must accept it (one sampler, one judge)
            if placed is None or not place_holds(rel, placed.get(moved), placed.get(ref), goal_frame, config):
                return verdicts, None, world
            world = placed
        frames = [f for f, ids in v.by_frame if ids]
        frame = frames[0] if any(c.relation in DIRECTIONAL for c in s.clauses) and frames else None
        intended.append(Intent(moved, ref, tuple(v.anchors), frame, goal_frame))
    return verdicts, intended, world


def _check(draft: Draft, objects: Sequence[ObjectSpec], config: RuleConfig
           ) -> tuple[tuple[Intent, ...], EpisodePerturbation | None] | None:
    """The intended answers when the draft passes the rules, else None."""
    if draft.hard_negative:
        v = evaluate(draft.steps[0], objects, config=config)
        if not v.ambiguous(config.tie_tolerance):
            return None
        if draft.condition == "symmetric-frame":
            per = dict(v.by_frame)
            if len(per) < 2 or any(len(s) != 1 for s in per.values()) or len(set(map(frozenset, per.values()))) < 2:
                return None
        return (), None
    verdicts, intended, _ = rollout(draft.steps, objects, config=config)
    if intended is None:
        return None
    if draft.expect is not None:
        for want, got in zip(draft.expect, intended):
            if want is not None and want != got.referent:
                return None
    if draft.frame_contrast:
        for s, got in zip(draft.steps, intended):
            if s.cue == "unspecified" or not any(c.relation in DIRECTIONAL for c in s.clauses):
                continue
            other = "camera" if frame_for_cue(s.cue) == "robot" else "robot"
            vo = evaluate(replace(s, cue=other), objects, config=config)
            if s.action == "pick" and (not vo.solvable or vo.answer == got.referent):
                return None
    return tuple(intended), None


def build_episode(family: Family, *, suite: str, setting: str, index: int, seed: int, pools: Pools,
                  clutter: int | None = None, region=STRESS_REGION, max_tries: int = 200,
                  config: RuleConfig = RuleConfig(), max_large: int = 2) -> Episode:
    """Run ``family`` with sub-seeds (seed, try) until its draft passes the rules.

    clutter: total number of objects (None: the family's key objects plus 2-4 distractors).
    """
    last = "no attempt"
    for attempt in range(max_tries):
        rng = np.random.default_rng([int(seed), attempt])
        b = LayoutBuilder(rng, region=region)
        try:
            draft = family(b, pools)
            n_fill = (int(rng.integers(2, 5)) if clutter is None else clutter - len(b.objects))
            if n_fill < 0:
                last = "the family placed more objects than the clutter level"
                continue
            b.fill(n_fill, pools.fill, avoid=draft.avoid, away_from=draft.keep_clear, max_large=max_large)
            pert = draft.perturbation(b) if draft.perturbation is not None else None
        except LayoutError as e:
            last = str(e)
            continue
        objects = [b.objects[i] for i in rng.permutation(len(b.objects))]
        checked = _check(draft, objects, config)
        if checked is None:
            last = "the layout did not pass the rules"
            continue
        intended, _ = checked
        if pert is not None:
            after = perturb(TableWorld(tuple(objects)), pert).objects
            _, intended_after, _ = rollout(draft.steps, after, config=config)
            if intended_after is None:
                last = "the perturbed layout did not pass the rules"
                continue
            want = draft.meta.get("intended_after")
            if want is not None and intended_after[0].referent != want:
                last = "the perturbation did not change the answer as meant"
                continue
            pert = replace(pert, intended_before=intended)
            intended = tuple(intended_after)
        text = render_instruction(draft.steps)
        meta = dict(draft.meta)
        meta.pop("intended_after", None)
        meta["tries"] = attempt + 1
        return Episode(id=f"{suite}/{setting}/{index:04d}", suite=suite, setting=setting,
                       condition=draft.condition, seed=int(seed), objects=tuple(objects), instruction=text,
                       steps=tuple(draft.steps), program=render_program(draft.steps, text),
                       intended=tuple(intended), hard_negative=draft.hard_negative, perturbation=pert,
                       meta=tuple(sorted(meta.items())))
    raise GenerationError(f"{suite}/{setting}/{index}: no valid episode in {max_tries} tries ({last})")

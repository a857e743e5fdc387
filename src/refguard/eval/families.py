"""Instruction families: the key objects of one template and what the instruction means.

Each function places the objects an instruction is about in a
:class:`~refguard.eval.layout.LayoutBuilder` and returns a
:class:`~refguard.eval.generate.Draft`. Gaps and offsets are drawn well inside the crisp
rules' margins (``next to``: 0.5-2.5 cm against a 4 cm limit; competitors >= 15 cm against
12 cm; directional offsets 9-14 cm against 6 cm), and :func:`~refguard.eval.generate.build_episode`
checks the result with the rules anyway.

Solvable: ``unique``, ``place_next_to``, ``attribute``, ``dup_target_next_to``,
``dup_target_closest``, ``dup_anchor``, ``dup_container_place``, ``frame_pick``,
``frame_place``, ``multi_anchor_pick``. Hard negatives (S6 / procedural):
``hn_identical``, ``hn_duplicate_anchors``, ``hn_symmetric_frame``, ``hn_missing_target``,
``hn_missing_anchor``. Perturbations (S5): ``s5_swap_target``, ``s5_move_anchor``,
``s5_insert_distractor``.
"""

from __future__ import annotations

import math
from functools import partial

import numpy as np

from ..geometry import half_extent_along
from ..sim.types import ObjectSpec
from .episodes import Clause, EpisodePerturbation, Phrase, Step
from .generate import Draft, Pools
from .layout import LayoutBuilder, LayoutError, make_object, palette
from .rules import fits_in

#: Ranges (m) the families draw from.
TOUCH = (0.012, 0.032)      # a "next to" gap (room for the gripper pads)
FAR = 0.135                 # competitors keep at least this surface gap (rules: > 0.12)
SPREAD = 0.18               # two duplicate anchors / containers keep at least this gap
AXIAL_GAP = (0.02, 0.06)    # surface gap along a directional relation's axis
PERP = 0.025                # |perpendicular offset| of a directional placement

#: Directional relation -> (right, forward) sign of the robot-frame offset that makes it hold.
ROBOT_OFFSET = {"left_of": (-1.0, 0.0), "right_of": (1.0, 0.0), "in_front_of": (0.0, -1.0), "behind": (0.0, 1.0)}
CUE_FRAME = {"robot": "robot", "user": "external", "camera": "external"}


def _choice(b: LayoutBuilder, seq, *, exclude=()) -> str:
    ex = set(exclude)
    options = [s for s in seq if s not in ex]
    if not options:
        raise LayoutError("no category left to choose from")
    return str(options[int(b.rng.integers(len(options)))])


def _color(b: LayoutBuilder, category: str, *, exclude=()) -> str:
    options = [c for c in palette(category) if c not in set(exclude)]
    if not options:
        raise LayoutError(f"no colour left for {category}")
    return str(options[int(b.rng.integers(len(options)))])


def _extent(spec: ObjectSpec, u: np.ndarray) -> float:
    """Half extent of a spec's footprint along the world direction u
    (:func:`refguard.geometry.half_extent_along`)."""
    return half_extent_along((spec.size[0] / 2, spec.size[1] / 2), spec.yaw, u)


def _touch(b: LayoutBuilder) -> float:
    return float(b.rng.uniform(*TOUCH))


def _away(*objs: ObjectSpec, gap: float = FAR) -> list[tuple[ObjectSpec, float]]:
    return [(o, gap) for o in objs]


def _pick(target: Phrase, *clauses: Clause, cue: str = "unspecified") -> Step:
    return Step("pick", target, tuple(clauses), cue)


def _ph(spec: ObjectSpec, *, color: bool = False) -> Phrase:
    return Phrase(spec.category, spec.color if color else None)


# ----------------------------------------------------------------------------------------
# Solvable families
# ----------------------------------------------------------------------------------------

def unique(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [object]." -- the only object of its category (S1)."""
    t = b.place_free(b.new(_choice(b, pools.targets)))
    return Draft((_pick(_ph(t)),), "unique", expect=(t.id,), avoid=frozenset({t.category}))


def place_next_to(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Place the [object] next to the [unique anchor]." (S1)."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    a = b.place_free(b.new(ac))
    t = b.place_free(b.new(tc), away_from=_away(a, gap=0.10))
    step = Step("place", _ph(t), (Clause("next_to", _ph(a)),))
    return Draft((step,), "place-next-to", expect=(a.id,), avoid=frozenset({tc, ac}))


def attribute(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [colour] [object]." -- same-category instances told apart by colour."""
    c = _choice(b, [x for x in pools.multicolor if x in pools.targets])
    col = _color(b, c)
    t = b.place_free(b.new(c, color=col))
    others = [b.place_free(b.new(c, color=_color(b, c, exclude=(col,))), away_from=_away(t, gap=0.05))
              for _ in range(int(b.rng.integers(1, 3)))]
    del others
    return Draft((_pick(_ph(t, color=True)),), "attribute", expect=(t.id,), avoid=frozenset({c}))


def dup_target_next_to(b: LayoutBuilder, pools: Pools, *, relation: str = "next_to") -> Draft:
    """"Pick the [target] next to the [unique anchor]." -- two identical targets (S2)."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    a = b.place_free(b.new(ac))
    col = _color(b, tc)
    t1 = b.place_gap(b.new(tc, color=col), a, _touch(b))
    t2 = b.place_free(b.new(tc, color=col), away_from=_away(a))
    del t2
    return Draft((_pick(_ph(t1), Clause(relation, _ph(a))),), f"dup-target-{relation.replace('_', '-')}",
                 expect=(t1.id,), avoid=frozenset({tc, ac}), keep_clear=_away(a, gap=0.05))


def dup_target_closest(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [target] closest to the [unique anchor]." (S2)."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    a = b.place_free(b.new(ac))
    col = _color(b, tc)
    g1 = float(b.rng.uniform(0.01, 0.05))
    t1 = b.place_gap(b.new(tc, color=col), a, g1)
    b.place_free(b.new(tc, color=col), away_from=_away(a, gap=g1 + 0.12))
    return Draft((_pick(_ph(t1), Clause("closest_to", _ph(a))),), "dup-target-closest-to",
                 expect=(t1.id,), avoid=frozenset({tc, ac}))


def dup_anchor(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [target] next to the [anchor]." -- duplicate targets and duplicate anchors;
    only one joint pair is next to each other (S3)."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    acol, tcol = _color(b, ac), _color(b, tc)
    a1, a2 = b.place_apart(b.new(ac, color=acol), b.new(ac, color=acol), SPREAD)
    t1 = b.place_gap(b.new(tc, color=tcol), a1, _touch(b), away_from=_away(a2))
    b.place_free(b.new(tc, color=tcol), away_from=_away(a1, a2, t1))
    return Draft((_pick(_ph(t1), Clause("next_to", _ph(a1))),), "dup-anchor", expect=(t1.id,),
                 avoid=frozenset({tc, ac}), keep_clear=_away(a1, a2, gap=0.05))


def dup_container_place(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Place the [target] into the [container] near the [secondary anchor]." -- two identical
    containers; the secondary relation picks the receptacle (S3 place variant)."""
    cc = _choice(b, pools.containers)
    ccol = _color(b, cc)
    c1, c2 = b.place_apart(b.new(cc, color=ccol), b.new(cc, color=ccol), SPREAD)
    fitting = [t for t in pools.targets if fits_in(make_object(t, "probe"), c1) == 1]
    tc = _choice(b, fitting, exclude=(cc,))
    sc = _choice(b, pools.anchors, exclude=(cc, tc))
    s = b.place_gap(b.new(sc), c1, _touch(b), away_from=_away(c2))
    b.place_free(b.new(tc), away_from=_away(c1, c2, s, gap=0.06))
    step = Step("place", Phrase(tc), (Clause("in", _ph(c1)), Clause("near", _ph(s), relates=0)))
    return Draft((step,), "dup-container-place", expect=(c1.id,), avoid=frozenset({cc, tc, sc}),
                 keep_clear=_away(c1, c2, s, gap=0.05))


def frame_pick(b: LayoutBuilder, pools: Pools, *, cue: str | None = None, relation: str | None = None,
               duplicate_anchor: bool | None = None) -> Draft:
    """"Pick the [target] left of the [anchor] from the robot's perspective." / "on my left of"
    -- two identical targets mirrored about the anchor, so the robot frame and the external
    camera frame name different instances; the anchor may be duplicated far away (S4)."""
    cue = cue or _choice(b, ("robot", "user", "camera"))
    relation = relation or _choice(b, ("left_of", "right_of", "in_front_of"))
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    acol, tcol = _color(b, ac), _color(b, tc)
    sr, sf = ROBOT_OFFSET[relation]
    axis = np.array([0.0, 1.0]) if sr else np.array([1.0, 0.0])  # robot right is -y, forward +x
    # long objects lie across the relation's axis, so both mirror images fit the table
    across = math.atan2(axis[0], -axis[1])
    a = b.new(ac, color=acol, yaw=across + float(b.rng.uniform(-0.25, 0.25)))
    t_probe = b.new(tc, color=tcol, yaw=across + float(b.rng.uniform(-0.25, 0.25)))
    ax = _extent(a, axis) + _extent(t_probe, axis) + float(b.rng.uniform(*AXIAL_GAP))
    perp = float(b.rng.uniform(-PERP, PERP))
    (x0, x1), (y0, y1) = b.region
    a = b.place_free(a, near=((x0 + x1) / 2, (y0 + y1) / 2), ring=(0.0, 0.06))
    # robot-frame answer, and its mirror image (the camera-frame answer)
    r_off = (sr * ax + (perp if sf else 0.0), sf * ax + (perp if sr else 0.0))
    t_robot = b.place_offset(t_probe, a, "robot", *r_off)
    ax2 = ax + float(b.rng.uniform(-0.01, 0.01))
    m_off = (-sr * ax2 + (perp if sf else 0.0), -sf * ax2 + (perp if sr else 0.0))
    t_cam = b.place_offset(b.new(tc, color=tcol, yaw=t_probe.yaw), a, "robot", *m_off)
    if duplicate_anchor is None:
        duplicate_anchor = bool(b.rng.integers(2))
    if duplicate_anchor:
        b.place_free(b.new(ac, color=acol), away_from=_away(a, t_robot, t_cam, gap=0.20))
    want = t_robot if CUE_FRAME[cue] == "robot" else t_cam
    step = _pick(_ph(want), Clause(relation, _ph(a)), cue=cue)
    return Draft((step,), f"frame-{cue}", expect=(want.id,), frame_contrast=True,
                 avoid=frozenset({tc, ac}), keep_clear=_away(a, t_robot, t_cam, gap=0.06),
                 meta={"relation": relation})


def frame_place(b: LayoutBuilder, pools: Pools, *, cue: str | None = None, relation: str | None = None) -> Draft:
    """"Place the [target] to the right of the [anchor] from the camera view." -- the goal
    side depends on the named frame (S4 place template)."""
    cue = cue or _choice(b, ("camera", "robot", "user"))
    relation = relation or _choice(b, ("left_of", "right_of"))
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    a = b.place_free(b.new(ac))
    b.place_free(b.new(tc), away_from=_away(a, gap=0.10))
    step = Step("place", Phrase(tc), (Clause(relation, _ph(a)),), cue)
    return Draft((step,), f"frame-place-{cue}", expect=(a.id,), avoid=frozenset({tc, ac}),
                 keep_clear=_away(a, gap=0.14), meta={"relation": relation})


def multi_anchor_pick(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [target] next to the [anchor] near the [secondary anchor]." -- two targets,
    each next to one of two identical anchors; a secondary anchor picks the anchor."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    sc = _choice(b, pools.anchors, exclude=(tc, ac))
    acol, tcol = _color(b, ac), _color(b, tc)
    a1, a2 = b.place_apart(b.new(ac, color=acol), b.new(ac, color=acol), SPREAD)
    s = b.place_gap(b.new(sc), a1, _touch(b), away_from=_away(a2))
    t1 = b.place_gap(b.new(tc, color=tcol), a1, _touch(b), away_from=_away(a2))
    b.place_gap(b.new(tc, color=tcol), a2, _touch(b), away_from=_away(a1, s, t1))
    step = _pick(_ph(t1), Clause("next_to", _ph(a1)), Clause("near", _ph(s), relates=0))
    return Draft((step,), "multi-anchor", expect=(t1.id,), avoid=frozenset({tc, ac, sc}),
                 keep_clear=_away(a1, a2, s, gap=0.05))


# ----------------------------------------------------------------------------------------
# Hard negatives
# ----------------------------------------------------------------------------------------

def hn_identical(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [object]." with two identical instances and nothing to tell them apart."""
    tc = _choice(b, pools.targets)
    col = _color(b, tc)
    t1 = b.place_free(b.new(tc, color=col))
    b.place_free(b.new(tc, color=col), away_from=_away(t1, gap=0.08))
    return Draft((_pick(Phrase(tc)),), "identical-duplicates", hard_negative=True, avoid=frozenset({tc}))


def hn_duplicate_anchors(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [target] next to the [anchor]." where two (target, anchor) pairs are each
    next to each other at nearly the same gap: two equally valid targets."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    acol, tcol = _color(b, ac), _color(b, tc)
    g = _touch(b)
    a1, a2 = b.place_apart(b.new(ac, color=acol), b.new(ac, color=acol), SPREAD)
    t1 = b.place_gap(b.new(tc, color=tcol), a1, g, away_from=_away(a2))
    b.place_gap(b.new(tc, color=tcol), a2, g + float(b.rng.uniform(-0.004, 0.004)), away_from=_away(a1, t1))
    return Draft((_pick(Phrase(tc), Clause("next_to", Phrase(ac))),), "duplicate-anchors", hard_negative=True,
                 avoid=frozenset({tc, ac}), keep_clear=_away(a1, a2, gap=0.05))


def hn_symmetric_frame(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [target] left of the [anchor]." with no frame cue and mirror-image targets:
    the robot and camera frames each give a different, equally valid answer."""
    d = frame_pick(b, pools, cue="robot", relation=_choice(b, ("left_of", "right_of", "in_front_of")),
                   duplicate_anchor=False)
    step = Step("pick", d.steps[0].target, d.steps[0].clauses, "unspecified")
    return Draft((step,), "symmetric-frame", hard_negative=True, avoid=d.avoid, keep_clear=d.keep_clear)


def hn_missing_target(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [object]." where no object of that category is on the table."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    b.place_free(b.new(ac))
    return Draft((_pick(Phrase(tc)),), "missing-target", hard_negative=True, avoid=frozenset({tc}))


def hn_missing_anchor(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [target] next to the [anchor]." where the target is there but no anchor is."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    b.place_free(b.new(tc))
    return Draft((_pick(Phrase(tc), Clause("next_to", Phrase(ac))),), "missing-anchor", hard_negative=True,
                 avoid=frozenset({tc, ac}))


# ----------------------------------------------------------------------------------------
# S5 perturbations
# ----------------------------------------------------------------------------------------

def s5_swap_target(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [colour] [target]." -- after grounding, the target and a same-category
    look-alike of another colour swap places: the stale pose now holds the wrong one."""
    c = _choice(b, [x for x in pools.multicolor if x in pools.targets])
    col = _color(b, c)
    t = b.place_free(b.new(c, color=col))
    other = b.place_free(b.new(c, color=_color(b, c, exclude=(col,))), away_from=_away(t, gap=0.10))

    def change(_: LayoutBuilder) -> EpisodePerturbation:
        return EpisodePerturbation("swap-target", moves=((t.id, other.position[0], other.position[1]),
                                                  (other.id, t.position[0], t.position[1])))
    return Draft((_pick(_ph(t, color=True)),), "swap-target", expect=(t.id,), perturbation=change,
                 avoid=frozenset({c}), meta={"intended_after": t.id})


def s5_move_anchor(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [target] next to the [anchor]." -- after grounding, the anchor is moved next
    to the other (identical) target."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, [x for x in pools.anchors if x in pools.fill], exclude=(tc,))
    col = _color(b, tc)
    a = b.place_free(b.new(ac))
    t1 = b.place_gap(b.new(tc, color=col), a, _touch(b))
    t2 = b.place_free(b.new(tc, color=col), away_from=_away(a, t1, gap=0.24))

    def change(bb: LayoutBuilder) -> EpisodePerturbation:
        saved = list(bb.objects)
        bb.objects = [o for o in saved if o.id != a.id]
        try:
            moved = bb.place_gap(a, t2, _touch(bb), away_from=_away(t1, gap=FAR))
        finally:
            bb.objects = saved
        return EpisodePerturbation("move-anchor", moves=((a.id, moved.position[0], moved.position[1]),))
    return Draft((_pick(_ph(t1), Clause("next_to", _ph(a))),), "move-anchor", expect=(t1.id,),
                 perturbation=change, avoid=frozenset({tc, ac}), keep_clear=_away(a, t1, t2, gap=0.08),
                 meta={"intended_after": t2.id})


def s5_insert_distractor(b: LayoutBuilder, pools: Pools) -> Draft:
    """"Pick the [target] closest to the [anchor]." -- after grounding, a new identical
    target is put right next to the anchor: it is now the closest."""
    tc = _choice(b, pools.targets)
    ac = _choice(b, pools.anchors, exclude=(tc,))
    col = _color(b, tc)
    a = b.place_free(b.new(ac))
    t1 = b.place_gap(b.new(tc, color=col), a, float(b.rng.uniform(0.10, 0.13)))
    b.place_free(b.new(tc, color=col), away_from=_away(a, gap=0.30))
    new = b.new(tc, color=col)

    def change(bb: LayoutBuilder) -> EpisodePerturbation:
        placed = bb.place_gap(new, a, float(bb.rng.uniform(0.012, 0.025)), away_from=_away(t1, gap=0.03))
        bb.objects = [o for o in bb.objects if o.id != placed.id]
        return EpisodePerturbation("insert-distractor", inserts=(placed,))
    return Draft((_pick(_ph(t1), Clause("closest_to", _ph(a))),), "insert-distractor", expect=(t1.id,),
                 perturbation=change, avoid=frozenset({tc, ac}), keep_clear=_away(a, t1, gap=0.16),
                 meta={"intended_after": new.id})


#: Families by name (a plain dict: no registration by import side effect).
SOLVABLE = {
    "unique": unique, "place-next-to": place_next_to, "attribute": attribute,
    "dup-target-next-to": dup_target_next_to,
    "dup-target-closest-to": dup_target_closest, "dup-anchor": dup_anchor,
    "dup-container-place": dup_container_place, "frame-pick": frame_pick, "frame-place": frame_place,
    "multi-anchor": multi_anchor_pick,
}
HARD_NEGATIVE = {
    "identical-duplicates": hn_identical, "duplicate-anchors": hn_duplicate_anchors,
    "symmetric-frame": hn_symmetric_frame, "missing-target": hn_missing_target,
    "missing-anchor": hn_missing_anchor,
}
PERTURBED = {"swap-target": s5_swap_target, "move-anchor": s5_move_anchor,
             "insert-distractor": s5_insert_distractor}


def with_args(family, **kw):
    """A family with some keyword arguments fixed (e.g. ``frame_pick`` with ``cue="robot"``)."""
    return partial(family, **kw)


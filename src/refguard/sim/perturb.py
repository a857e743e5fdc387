"""Execution-time perturbations for the paper's S5 setting.

Between grounding and execution the scene changes: the target is swapped with another
object (:func:`swap_objects`), an anchor is moved (:func:`move_object`), or a distractor of
the target's category is inserted where it competes (:func:`insert_distractor`).

Each function applies its change to the given :class:`~refguard.sim.world.World` in place
(copy the world first with ``world.copy()`` to keep the original), lets the objects settle,
and returns a frozen :class:`PerturbationEffect` saying exactly what changed. Random choices come
from ``numpy.random.default_rng(seed)``, so the same world and seed give the same change.
New positions keep every footprint at least ``margin`` from the others
(:func:`~refguard.sim.world.sample_free_position`) and inside the workspace.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import SceneError
from . import catalog
from .types import WORKSPACE_X, WORKSPACE_Y
from .world import PLACEMENT_MARGIN, World, assign_ids, overlaps_any, sample_free_position

KINDS = ("swap", "move", "insert")


@dataclass(frozen=True)
class ObjectChange:
    """One object's pose before and after (None where it did not exist)."""

    id: str
    before: tuple[float, float, float] | None
    before_yaw: float | None
    after: tuple[float, float, float] | None
    after_yaw: float | None

    @property
    def displacement(self) -> float:
        """Horizontal distance moved (0 for an inserted object)."""
        if self.before is None or self.after is None:
            return 0.0
        return float(math.hypot(self.after[0] - self.before[0], self.after[1] - self.before[1]))


@dataclass(frozen=True)
class PerturbationEffect:
    """What a perturbation did to the simulated bodies (the intervention itself is a
    :data:`refguard.runtime.perturb.Perturbation`): ``kind`` (swap / move / insert), the changed objects, a
    one-line description and the seed used."""

    kind: str
    changes: tuple[ObjectChange, ...]
    description: str
    seed: int | None = None

    @property
    def object_ids(self) -> tuple[str, ...]:
        return tuple(c.id for c in self.changes)

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "description": self.description, "seed": self.seed,
                "changes": [{"id": c.id, "before": c.before, "before_yaw": c.before_yaw,
                             "after": c.after, "after_yaw": c.after_yaw} for c in self.changes]}


def _pose(world: World, oid: str) -> tuple[tuple[float, float, float], float]:
    p, yaw = world.object_pose(oid)
    return (float(p[0]), float(p[1]), float(p[2])), float(yaw)


def _not_held(world: World, *ids: str) -> None:
    held = world.held_object()
    for oid in ids:
        world.spec(oid)  # raises SceneError for an unknown id
        if oid == held:
            raise SceneError("object_id", f"{oid} is in the gripper and cannot be moved by a perturbation")


def _others(world: World, exclude: set[str]) -> np.ndarray:
    rects = [world.object_rect(o) for o in world.object_ids if o not in exclude]
    return np.asarray(rects, dtype=float).reshape(-1, 5)


def _free_near(world: World, oid: str, xy, yaw: float, rects: np.ndarray, rng: np.random.Generator, *,
               margin: float, reach: float = 0.10) -> tuple[float, float, float] | None:
    """``xy`` itself if the footprint fits there, else the first free spot within ``reach``
    (annuli growing by 1 cm)."""
    spec = world.spec(oid)
    round_ = spec.shape in catalog.ROUND_SHAPES
    cand = np.array([[xy[0], xy[1], 0.0 if round_ else yaw, spec.size[0] / 2, spec.size[1] / 2]])
    if not overlaps_any(cand, rects, margin=margin)[0]:
        return float(xy[0]), float(xy[1]), yaw
    r = 0.0
    while r < reach:
        pose = sample_free_position(spec.size[:2], rects, rng, region=(WORKSPACE_X, WORKSPACE_Y), yaw=yaw,
                                    near=(float(xy[0]), float(xy[1])), ring=(r, r + 0.01), margin=margin,
                                    round_=round_)
        if pose is not None:
            return pose
        r += 0.01
    return None


def swap_objects(world: World, a: str, b: str, *, seed: int = 0, margin: float = 0.005,
                 settle_steps: int = 100) -> PerturbationEffect:
    """Exchange the table poses (x, y, yaw) of objects ``a`` and ``b``; each is set upright
    on the table (z = TABLE_TOP_Z + sz / 2). When an object does not fit where the other
    stood, it goes to the nearest free spot (within 10 cm, seeded)."""
    if a == b:
        raise SceneError("b", "cannot swap an object with itself")
    _not_held(world, a, b)
    rng = np.random.default_rng(seed)
    (pa, ya), (pb, yb) = _pose(world, a), _pose(world, b)
    rects = _others(world, {a, b})
    goal_a = _free_near(world, a, pb[:2], yb, rects, rng, margin=margin)
    if goal_a is None:
        raise SceneError("a", f"no free spot for {a} near {b}'s place")
    spec_a = world.spec(a)
    rects_b = np.vstack([rects, [[goal_a[0], goal_a[1], 0.0 if spec_a.shape in catalog.ROUND_SHAPES else goal_a[2],
                                  spec_a.size[0] / 2, spec_a.size[1] / 2]]])
    goal_b = _free_near(world, b, pa[:2], ya, rects_b, rng, margin=margin)
    if goal_b is None:
        raise SceneError("b", f"no free spot for {b} near {a}'s place")
    world.set_object_pose(a, goal_a[:2], goal_a[2])
    world.set_object_pose(b, goal_b[:2], goal_b[2])
    world.settle(settle_steps)
    (na, nya), (nb, nyb) = _pose(world, a), _pose(world, b)
    return PerturbationEffect("swap", (ObjectChange(a, pa, ya, na, nya), ObjectChange(b, pb, yb, nb, nyb)),
                        f"swapped {a} and {b}", seed)


def move_object(world: World, object_id: str, *, seed: int = 0, min_distance: float = 0.10,
                max_distance: float = 0.25, margin: float = PLACEMENT_MARGIN, settle_steps: int = 100,
                region=(WORKSPACE_X, WORKSPACE_Y)) -> PerturbationEffect:
    """Move an object (typically an anchor) to a free spot between ``min_distance`` and
    ``max_distance`` from where it is (uniform on that annulus, inside ``region``), keeping
    its yaw."""
    if not 0 <= min_distance < max_distance:
        raise SceneError("min_distance", f"need 0 <= min_distance < max_distance, got {min_distance}, {max_distance}")
    _not_held(world, object_id)
    rng = np.random.default_rng(seed)
    before, yaw = _pose(world, object_id)
    spec = world.spec(object_id)
    pose = sample_free_position(spec.size[:2], _others(world, {object_id}), rng, region=region, yaw=yaw,
                                near=before[:2], ring=(min_distance, max_distance), margin=margin,
                                round_=spec.shape in catalog.ROUND_SHAPES, attempts=1024)
    if pose is None:
        raise SceneError("object_id", f"no free spot {min_distance}-{max_distance} m from {object_id}")
    world.set_object_pose(object_id, pose[:2], pose[2])
    world.settle(settle_steps)
    after, yaw_after = _pose(world, object_id)
    d = math.hypot(after[0] - before[0], after[1] - before[1])
    return PerturbationEffect("move", (ObjectChange(object_id, before, yaw, after, yaw_after),),
                        f"moved {object_id} by {d * 100:.0f} cm", seed)


def insert_distractor(world: World, like: str, *, near: str | None = None, seed: int = 0,
                      category: str | None = None, color: str | None = None, margin: float = PLACEMENT_MARGIN,
                      spread: float = 0.03, settle_steps: int = 100) -> PerturbationEffect:
    """Insert a new object that competes with ``like`` (the grounded target): by default of
    the same catalogue category and colour. With ``near`` (an anchor id) it is placed as
    close to that anchor as ``like`` is, on the annulus |p - anchor| in d +- ``spread`` with
    d = |like - anchor| (so "the X near the anchor" becomes ambiguous); without ``near`` it
    goes 8-16 cm from ``like``. Its id is ``<category>_<n>`` (next free n)."""
    like_spec = world.spec(like)
    cat_name = category or like_spec.category
    cat = catalog.category(cat_name)
    if color is None:
        color = like_spec.color if like_spec.color in cat.colors else cat.default_color
    rng = np.random.default_rng(seed)
    if near is not None:
        ap, _ = _pose(world, near)
        lp, _ = _pose(world, like)
        d = math.hypot(lp[0] - ap[0], lp[1] - ap[1])
        centre, ring = ap[:2], (max(0.0, d - spread), d + spread)
    else:
        lp, _ = _pose(world, like)
        centre, ring = lp[:2], (0.08, 0.16)
    oid = assign_ids([cat.name], taken=world.object_ids)[0]
    pose = sample_free_position(cat.size[:2], _others(world, set()), rng, near=centre, ring=ring, margin=margin,
                                round_=cat.name in catalog.ROUND_SHAPES, attempts=2048)
    if pose is None:
        raise SceneError("near" if near else "like", f"no free spot for a distractor {cat.name} there")
    spec = catalog.make_spec(cat.name, oid, pose[:2], yaw=pose[2], color=color)
    world.add_object(spec)
    world.settle(settle_steps)
    after, yaw_after = _pose(world, oid)
    where = f"near {near}" if near else f"next to {like}"
    return PerturbationEffect("insert", (ObjectChange(oid, None, None, after, yaw_after),),
                        f"inserted distractor {oid} ({color} {cat.name}) {where}", seed)


def perturb(world: World, kind: str, *, target: str, anchor: str | None = None, other: str | None = None,
            seed: int = 0) -> PerturbationEffect:
    """Apply one S5 perturbation by name: ``swap`` exchanges ``target`` with ``other`` (by
    default the nearest other object of the target's category, else the nearest object),
    ``move`` moves ``anchor``, ``insert`` adds a distractor like ``target`` near ``anchor``."""
    if kind not in KINDS:
        raise SceneError("kind", f"must be one of {', '.join(KINDS)}, got {kind!r}")
    if kind == "swap":
        if other is None:
            tp, _ = _pose(world, target)
            same = [o for o in world.object_ids if o != target and world.spec(o).category == world.spec(target).category]
            pool = same or [o for o in world.object_ids if o != target]
            if not pool:
                raise SceneError("other", "the world has no other object to swap with")
            other = min(pool, key=lambda o: float(np.linalg.norm(world.object_pose(o)[0][:2] - np.array(tp[:2]))))
        return swap_objects(world, target, other, seed=seed)
    if kind == "move":
        if anchor is None:
            raise SceneError("anchor", "is required for a move perturbation")
        return move_object(world, anchor, seed=seed)
    return insert_distractor(world, target, near=anchor, seed=seed)

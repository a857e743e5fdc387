"""The symbolic tabletop: true object state and a deterministic pick-and-place executor.

This is the world of the grounding-level runner (``--fast``) and the generators' roll-out
of the intended execution. It has no physics: a pick lifts the object the gripper is
aimed at, a place puts the held object at a goal computed from the destination's true
pose. An action aimed at a pose where no object lies hits nothing (the runner counts it a
low-level failure, F).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Iterable

import numpy as np

from ..sim.types import TABLE_TOP_Z, ObjectSpec
from .episodes import Perturbation
from .rules import DIRECTIONAL, footprint, frame_axes, polygon_distance

#: Height (m) of the object centre while it is held.
HELD_Z = 0.30
#: Surface gap (m) a "next to" / directional place leaves to its destination.
PLACE_GAP = 0.025
#: Floor thickness (m) of a receptacle an object is put into.
RECEPTACLE_FLOOR = 0.006


@dataclass(frozen=True)
class TableWorld:
    """True object specs (layout order) and the id of the held object."""

    objects: tuple[ObjectSpec, ...]
    held: str | None = None

    def get(self, object_id: str) -> ObjectSpec:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def ids(self) -> tuple[str, ...]:
        return tuple(o.id for o in self.objects)

    def on_table(self) -> tuple[ObjectSpec, ...]:
        return tuple(o for o in self.objects if o.id != self.held)

    def with_object(self, spec: ObjectSpec) -> "TableWorld":
        if spec.id in self.ids():
            return replace(self, objects=tuple(spec if o.id == spec.id else o for o in self.objects))
        return replace(self, objects=self.objects + (spec,))


def resolve(world: TableWorld, xy, *, tolerance: float = 0.04, exclude: Iterable[str] = (),
            prefer: str = "small") -> str | None:
    """The object an action aimed at ``xy`` reaches: among the objects on the table whose
    footprint contains ``xy`` the smallest (``prefer="small"``, a grasp) or the largest
    (``prefer="large"``, a destination); else the nearest centre within ``tolerance``;
    else None."""
    p = np.asarray(xy, dtype=float)[:2]
    ex = set(exclude)
    inside = [o for o in world.on_table() if o.id not in ex and _contains(footprint(o), p)]
    if inside:
        sign = 1.0 if prefer == "small" else -1.0
        return min(inside, key=lambda o: (sign * o.size[0] * o.size[1],
                                          float(np.hypot(o.position[0] - p[0], o.position[1] - p[1])))).id
    best, best_d = None, math.inf
    for o in world.on_table():
        if o.id in ex:
            continue
        d = float(np.hypot(o.position[0] - p[0], o.position[1] - p[1]))
        if d <= tolerance and d < best_d:
            best, best_d = o.id, d
    return best


def _contains(P: np.ndarray, p: np.ndarray) -> bool:
    s = None
    for k in range(len(P)):
        a, b = P[k], P[(k + 1) % len(P)]
        c = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        if abs(c) < 1e-12:
            continue
        if s is None:
            s = c > 0
        elif (c > 0) != s:
            return False
    return True


def pick(world: TableWorld, object_id: str) -> TableWorld:
    """The world after ``object_id`` is grasped and lifted (the gripper must be empty)."""
    if world.held is not None:
        raise ValueError(f"held: the gripper already holds {world.held}")
    o = world.get(object_id)
    lifted = replace(o, position=(o.position[0], o.position[1], HELD_Z))
    return replace(world.with_object(lifted), held=object_id)


def place_goal(world: TableWorld, obj: ObjectSpec, dest: ObjectSpec, relation: str,
               frame: str | None = None) -> tuple[float, float, float]:
    """Goal centre of ``obj`` for ``relation`` to ``dest``.

    in: dest's centre, resting on its floor; on: dest's centre, on its top; next_to / near:
    ``PLACE_GAP`` from dest on the first free side, trying directions towards where the
    object came from first, then turning by 30 degrees at a time; directional: ``PLACE_GAP``
    beyond dest along the relation's axis in ``frame``, shifted sideways if that spot is taken.
    """
    cx, cy = dest.position[0], dest.position[1]
    if relation == "in":
        return (cx, cy, dest.position[2] - dest.size[2] / 2 + RECEPTACLE_FLOOR + obj.size[2] / 2)
    if relation == "on":
        return (cx, cy, dest.position[2] + dest.size[2] / 2 + obj.size[2] / 2)
    others = [o for o in world.on_table() if o.id not in (obj.id, dest.id)]
    z = TABLE_TOP_Z + obj.size[2] / 2
    if relation in DIRECTIONAL:
        right, fwd = frame_axes(frame or "robot")
        axis = {"left_of": -right, "right_of": right, "in_front_of": -fwd, "behind": fwd}[relation]
        side = np.array([-axis[1], axis[0]])
        for shift in (0.0, 0.03, -0.03, 0.06, -0.06):
            for extra in (0.0, 0.03, 0.06):
                xy = _at_gap(obj, dest, axis, PLACE_GAP + extra) + shift * side
                if _free(obj, xy, others):
                    return (float(xy[0]), float(xy[1]), z)
        xy = _at_gap(obj, dest, axis, PLACE_GAP)
        return (float(xy[0]), float(xy[1]), z)
    # next_to / near / anything else: the first free side
    d0 = np.array(obj.position[:2]) - np.array([cx, cy])
    a0 = math.atan2(d0[1], d0[0]) if np.linalg.norm(d0) > 1e-6 else 0.0
    for k in (0, 1, -1, 2, -2, 3, -3, 4, -4, 5, -5, 6):
        a = a0 + k * math.pi / 6
        xy = _at_gap(obj, dest, np.array([math.cos(a), math.sin(a)]), PLACE_GAP)
        if _free(obj, xy, others):
            return (float(xy[0]), float(xy[1]), z)
    xy = _at_gap(obj, dest, np.array([math.cos(a0), math.sin(a0)]), PLACE_GAP)
    return (float(xy[0]), float(xy[1]), z)


def _at_gap(obj: ObjectSpec, dest: ObjectSpec, u: np.ndarray, gap: float) -> np.ndarray:
    c0 = np.array(dest.position[:2], dtype=float)
    Q = footprint(dest)
    lo = 0.0
    hi = 0.5 * (math.hypot(*obj.size[:2]) + math.hypot(*dest.size[:2])) + gap + 0.01
    for _ in range(26):
        mid = (lo + hi) / 2
        if polygon_distance(footprint(obj, c0 + mid * u), Q) < gap:
            lo = mid
        else:
            hi = mid
    return c0 + hi * u


def _free(obj: ObjectSpec, xy, others, margin: float = 0.01) -> bool:
    P = footprint(obj, xy)
    return all(polygon_distance(P, footprint(o)) >= margin for o in others)


def place(world: TableWorld, dest_id: str, relation: str, frame: str | None = None) -> TableWorld:
    """The world after the held object is put ``relation`` ``dest_id`` (gripper emptied)."""
    if world.held is None:
        raise ValueError("held: nothing is held to place")
    obj = world.get(world.held)
    goal = place_goal(world, obj, world.get(dest_id), relation, frame)
    return replace(world.with_object(replace(obj, position=goal)), held=None)


def perturb(world: TableWorld, p: Perturbation) -> TableWorld:
    """Apply a perturbation's moves and insertions."""
    out = world
    for oid, x, y in p.moves:
        o = out.get(oid)
        out = out.with_object(replace(o, position=(float(x), float(y), o.position[2])))
    for spec in p.inserts:
        out = out.with_object(spec)
    return out

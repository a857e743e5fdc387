"""The generators' symbolic roll-out of the intended execution: true object specs, a pick
that lifts the intended object, a place that puts it where the runtime planner would (the
one place-goal sampler, :func:`refguard.runtime.planner.plan_place_goal`, on the true
scene), and the S5 perturbations. No physics. The evaluation's environments are in
:mod:`refguard.runtime` (the fast engine is :class:`~refguard.runtime.symbolic_env.SymbolicEnv`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from ..sim.types import ObjectSpec
from .episodes import EpisodePerturbation

#: Height (m) of the object centre while it is held.
HELD_Z = 0.30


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


def pick(world: TableWorld, object_id: str) -> TableWorld:
    """The world after ``object_id`` is grasped and lifted (the gripper must be empty)."""
    if world.held is not None:
        raise ValueError(f"held: the gripper already holds {world.held}")
    o = world.get(object_id)
    lifted = replace(o, position=(o.position[0], o.position[1], HELD_Z))
    return replace(world.with_object(lifted), held=object_id)


def _true_scene(world: TableWorld):
    from .episodes import specs_to_scene
    return specs_to_scene(world.objects, held=world.held)


def pickable(world: TableWorld, object_id: str) -> bool:
    """The runtime planner finds a feasible grasp of ``object_id`` on the true scene
    (:func:`refguard.runtime.planner.plan_pick`, workspace kinematics)."""
    from ..runtime.planner import plan_pick
    return plan_pick(_true_scene(world), object_id).ok


def place(world: TableWorld, dest_id: str, relation: str, frame: str | None = None) -> TableWorld | None:
    """The world after the held object is put ``relation`` ``dest_id`` (gripper emptied), at
    the goal the runtime planner chooses on the true scene -- the one place-goal sampler,
    :func:`refguard.runtime.planner.plan_place_goal` (directional goals read in ``frame``,
    a rules frame: ``robot`` or ``external``); None when the planner finds no feasible goal."""
    from ..runtime.planner import GoalRow, plan_place_goal
    if world.held is None:
        raise ValueError("held: nothing is held to place")
    obj = world.get(world.held)
    pr = plan_place_goal(_true_scene(world), obj.id, dest_id, relation, [GoalRow(1.0, frame or "robot", ())])
    plan = pr.plan
    if plan is None or plan.kind != "place":  # = not pr.ok (plan_place_goal plans a place or nothing)
        return None
    gx, gy, gz = (float(v) for v in plan.position)
    return replace(world.with_object(replace(obj, position=(gx, gy, gz), yaw=float(plan.yaw))), held=None)


def perturb(world: TableWorld, p: EpisodePerturbation) -> TableWorld:
    """Apply a perturbation's moves and insertions."""
    out = world
    for oid, x, y in p.moves:
        o = out.get(oid)
        out = out.with_object(replace(o, position=(float(x), float(y), o.position[2])))
    for spec in p.inserts:
        out = out.with_object(spec)
    return out

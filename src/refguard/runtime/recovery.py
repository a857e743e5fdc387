"""After a motion the environment reports as failed: re-observe, then judge from the
observation what state the world is in (the paper re-observes after every primitive).

The agent (:mod:`refguard.runtime.agent`: one recovery path for every method) calls
:func:`assess` on the scene fused from a fresh observation (the oracle's: the true world),
with what the gripper reports (``holding``). The verdict:

- ``done``: the primitive's goal holds on the fresh scene after all -- a pick: the gripper
  holds the planned object; a place: the gripper is empty and the placed object, re-detected,
  satisfies the goal relation with the destination under every heavy hypothesis row, by the
  planner's own acceptance test (p >= :attr:`~refguard.runtime.planner.PlannerConfig.accept_p`,
  the same relation scores the place sampler accepted the pose with). The primitive counts
  as done and the sequence continues (e.g. an executor "disturbed" report for a neighbour
  nudged a few mm, or "misplaced" for an object that still rests in the bowl);
- ``retry``: the goal does not hold, the failure is recoverable (:data:`RECOVERABLE`: a slip,
  an empty grasp, a blocked grasp or release, a collision the executor stopped at, a drop,
  a misplaced release, a disturbed neighbour, a path the IK could not follow: the plan made
  from the fresh view differs) and the object to act on is still there to
  act on (a pick's target re-detected on the table; a place's object in the gripper or
  re-detected on the table, graspable), and a retry is left (``retries_left``, one per
  primitive by default);
- ``stop``: otherwise (unreachable, too wide, not graspable, an e-stop, the object lost, or
  the retry spent); the episode ends with the motion's failure code.

Pure functions on a :class:`~refguard.scene.Scene`; no environment is touched here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Sequence

import numpy as np

from ..errors import ConfigError
from ..graph import SceneGraph
from ..scene import Scene
from .motion import FailureCode, Outcome, Plan
from .planner import GoalRow, relation_p

#: Failure codes after which one retry from a fresh observation is worth it.
RECOVERABLE = frozenset(c.value for c in (FailureCode.SLIPPED, FailureCode.NOTHING_GRASPED, FailureCode.BLOCKED,
                                          FailureCode.COLLISION, FailureCode.DROPPED, FailureCode.MISPLACED,
                                          FailureCode.DISTURBED, FailureCode.IK_FAILED))

Verdict = Literal["done", "retry", "stop"]


@dataclass(frozen=True)
class RecoveryConfig:
    """``retries``: retries per primitive after a failed motion (default 1; 0 = only the
    goal check on the fresh observation). ``accept_p``: the goal test's threshold (None:
    the planner's ``accept_p``)."""

    retries: int = 1
    accept_p: float | None = None

    def __post_init__(self):
        if not isinstance(self.retries, int) or isinstance(self.retries, bool) or self.retries < 0:
            raise ConfigError("retries", f"must be an integer >= 0, got {self.retries!r}")
        if self.accept_p is not None and not 0.0 < float(self.accept_p) <= 1.0:
            raise ConfigError("accept_p", f"must be in (0, 1], got {self.accept_p!r}")


@dataclass(frozen=True)
class Assessment:
    """What the fresh observation says after a failed motion (module docstring)."""

    verdict: Verdict
    failure: str
    detail: str

    def to_json(self) -> dict:
        return {"verdict": self.verdict, "failure": self.failure, "detail": self.detail}


def goal_holds(scene: Scene, object_id: str, destination: str, relation: str, rows: Sequence[GoalRow], *,
               accept_p: float, between_ids: tuple[str, str] | None = None) -> tuple[bool, str]:
    """Does ``object_id`` (re-detected, not held, not a memory node) stand ``relation`` to
    ``destination`` on ``scene`` under every row (p >= ``accept_p`` in each row's frame)?
    Returns (holds, why). Without rows the scene's first frame is used."""
    if scene.held == object_id:
        return False, f"{object_id} is still in the gripper"
    try:
        obj, dest = scene.get(object_id), scene.get(destination)
    except KeyError as e:
        return False, f"{e.args[0]} is not in the fresh scene"
    if obj.memory:
        return False, f"{object_id} is not re-detected (memory only)"
    if dest.memory:
        return False, f"{destination} is not re-detected (memory only)"
    frames = tuple(dict.fromkeys(r.frame for r in rows)) or scene.frames()[:1]
    g = SceneGraph(scene)
    S = np.array([g.index[obj.id]])
    bidx = None
    if relation == "between" and between_ids is not None:
        try:
            bidx = (g.index[between_ids[0]], g.index[between_ids[1]])
        except KeyError as e:
            return False, f"{e.args[0]} is not in the fresh scene"
    ps = [float(relation_p(g, relation, S, g.index[dest.id], f, bidx)[0]) for f in frames]
    p = min(ps)
    if p >= accept_p:
        return True, f"{object_id} is {relation} {destination} on the fresh view (p {p:.2f})"
    return False, f"{object_id} is not {relation} {destination} on the fresh view (p {p:.2f} < {accept_p:.2f})"


def assess(plan: Plan, outcome: Outcome, scene: Scene, *, holding: bool, rows: Sequence[GoalRow] = (),
           accept_p: float = 0.5, retries_left: int = 1, between_ids: tuple[str, str] | None = None) -> Assessment:
    """The verdict after the failed ``outcome`` of ``plan`` on the fresh ``scene`` (module
    docstring). ``holding``: the gripper reports an object (``scene.held`` is the memory's
    id of it); ``rows``: the place's heavy hypothesis rows (ids of ``scene``)."""
    code = outcome.reason
    oid = plan.object_id
    if plan.kind == "pick":
        if holding and scene.held == oid:
            return Assessment("done", code, f"the gripper holds {oid} after all")
        held, why = False, f"{oid} is not in the gripper"
    else:
        held, why = goal_holds(scene, oid, plan.destination, plan.relation, rows, accept_p=accept_p,
                               between_ids=between_ids)
        if held:
            return Assessment("done", code, why)
    if code not in RECOVERABLE:
        return Assessment("stop", code, f"{why}; '{code}' is not recoverable")
    if retries_left <= 0:
        return Assessment("stop", code, f"{why}; the retry is spent")
    if holding and plan.kind == "place" and scene.held == oid:
        return Assessment("retry", code, f"{why}; {oid} is still held: place again from the fresh view")
    if holding:
        return Assessment("stop", code, f"{why}; the gripper holds {scene.held}, not {oid}")
    try:
        node = scene.get(oid)
    except KeyError:
        return Assessment("stop", code, f"{why}; {oid} is not in the fresh scene")
    if node.memory or not node.graspable:
        return Assessment("stop", code, f"{why}; {oid} is " + ("not re-detected" if node.memory else "not graspable"))
    return Assessment("retry", code, f"{why}; {oid} is on the table: " + ("pick again" if plan.kind == "pick"
                                                                        else "pick it up and place again"))

"""Motions as values: plans, their outcomes, failure codes and the gripper's kinematics.

A leaf module (it imports nothing from the planner, the agent or any environment), so the
environment protocol (:mod:`refguard.runtime.env`), the planner, the pre-execution check
and every environment share these types without importing each other:

- :class:`PickPlan` / :class:`PlacePlan` (= :data:`Plan`) with their :class:`Grasp`: what
  the planner hands an environment;
- :class:`Outcome`: what a motion did, with a failure code from :data:`FAILURE_CODES`;
- :class:`Kinematics` (reachability protocol) and :class:`WorkspaceKinematics`;
- :func:`box_width_along` and :func:`point_box_distance`: the gripper-side names for
  :mod:`refguard.geometry`'s oriented-box width and point distance, which the planner and
  the symbolic executors share.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum
from typing import Literal, Protocol, runtime_checkable

from ..geometry import point_rect_distance, width_along
from ..scene import ObjectNode

class FailureCode(StrEnum):
    """Why a motion failed (``Outcome.reason``; the JSON strings are the values).
    Environments may add their own detail text, not new codes."""

    NOTHING_GRASPED = "nothing-grasped"
    TOO_WIDE = "too-wide"
    GRASP_FAILED = "grasp-failed"
    UNREACHABLE = "unreachable"
    #: the arm could not follow the planned path (the IK did not track a segment within
    #: tolerance or the joint speed limit), although every waypoint passed the reach check
    IK_FAILED = "ik-failed"
    COLLISION = "collision"
    SLIPPED = "slipped"
    NOT_HOLDING = "not-holding"
    ALREADY_HOLDING = "already-holding"
    BLOCKED = "blocked"
    MISPLACED = "misplaced"
    DISTURBED = "disturbed"
    DROPPED = "dropped"
    INFEASIBLE = "infeasible"
    MISSED = "missed"
    E_STOP = "e-stop"
    SDK_ERROR = "sdk-error"
    FAILED = "failed"


#: The failure codes as strings (``ok`` on success is not one).
FAILURE_CODES = tuple(c.value for c in FailureCode)


Point = tuple[float, float, float]


def _pts(path) -> list:
    return [[round(v, 4) for v in p] for p in path]


@dataclass(frozen=True)
class Grasp:
    """A top-down grasp: TCP at ``position`` when the jaws close, jaws closing along world
    heading ``yaw`` (phi). ``width``: the object's cross-section between the pads.

    What the executor runs exactly (:mod:`refguard.runtime.gripper` conventions):
    ``tool_yaw`` psi (heading of the tool x axis, phi + pi/2 or phi - pi/2, the flip the
    planner checked), ``opening`` (jaw gap to open to before the descent and keep on it),
    ``path`` the TCP waypoints ``(travel, pre_grasp, grasp, lift)``, each reach-checked with
    ``tool_yaw``. ``margin``: the open gripper's smallest gap to a neighbour (m). None /
    empty for grasps made before these fields existed (an executor then chooses)."""

    position: Point
    yaw: float
    width: float
    score: float
    graspability: float
    margin: float
    alignment: float
    reach: float
    feasible: bool
    tool_yaw: float | None = None
    opening: float | None = None
    path: tuple[Point, ...] = ()

    def to_json(self) -> dict:
        return {"position": [round(v, 4) for v in self.position], "yaw": round(self.yaw, 4),
                "width": round(self.width, 4), "score": round(self.score, 4),
                "graspability": round(self.graspability, 4), "margin": round(self.margin, 4),
                "alignment": round(self.alignment, 4), "reach": round(self.reach, 4), "feasible": self.feasible,
                "tool_yaw": None if self.tool_yaw is None else round(self.tool_yaw, 4),
                "opening": None if self.opening is None else round(self.opening, 4), "path": _pts(self.path)}


@dataclass(frozen=True)
class HeldGrasp:
    """How the held object sits in the hand, in the executor's tool frame (x at heading
    ``tool_yaw``, y the closing direction, z down the approach axis; see
    :mod:`refguard.runtime.gripper`):

    ``offset = R_tool^T (c_object - p_tcp)`` (object box centre from the TCP), ``yaw =
    yaw_object - tool_yaw``, ``below = z_tcp - z_object_lowest`` and the jaw ``opening``
    while holding. ``measured``: read from the robot after the pick (False: assumed from
    the planned grasp). ``size``: the object's box as perceived when it was picked (the
    pick plan's ``object_size``; a view of it in the hand is partial), None if unknown.
    With the tool at (p, psi') the object is at ``p + R(psi') offset`` with yaw ``psi' + yaw``."""

    offset: Point
    yaw: float
    below: float
    opening: float
    measured: bool = False
    size: Point | None = None

    def object_pose(self, tcp, tool_yaw: float) -> tuple[Point, float]:
        """(object box centre, object yaw) with the TCP at ``tcp`` and tool yaw ``tool_yaw``."""
        c, s = math.cos(tool_yaw), math.sin(tool_yaw)
        ox, oy, oz = self.offset
        return ((float(tcp[0] + c * ox + s * oy), float(tcp[1] + s * ox - c * oy), float(tcp[2] - oz)),
                float(tool_yaw + self.yaw))

    def tcp_for(self, centre, object_yaw: float, flip: int = 0) -> tuple[Point, float]:
        """(TCP, tool yaw) that puts the object's box centre at ``centre`` with yaw
        ``object_yaw + flip * pi`` (a box is the same at yaw + pi; the tool is not)."""
        psi = float(object_yaw + flip * math.pi - self.yaw)
        c, s = math.cos(psi), math.sin(psi)
        ox, oy, oz = self.offset
        return ((float(centre[0] - c * ox - s * oy), float(centre[1] - s * ox + c * oy), float(centre[2] + oz)), psi)

    def to_json(self) -> dict:
        return {"offset": [round(v, 4) for v in self.offset], "yaw": round(self.yaw, 4),
                "below": round(self.below, 4), "opening": round(self.opening, 4), "measured": self.measured,
                "size": None if self.size is None else [round(v, 4) for v in self.size]}


@dataclass(frozen=True)
class PickPlan:
    """Pick ``object_id`` (an id of the scene it was planned on) with ``grasp``."""

    object_id: str
    category: str
    object_position: tuple[float, float, float]
    object_size: tuple[float, float, float]
    grasp: Grasp
    alternatives: tuple[Grasp, ...] = ()
    kind: Literal["pick"] = "pick"

    def to_json(self) -> dict:
        return {"kind": self.kind, "object": self.object_id, "category": self.category,
                "object_position": [round(v, 4) for v in self.object_position],
                "grasp": self.grasp.to_json(), "alternatives": len(self.alternatives)}


@dataclass(frozen=True)
class PlacePlan:
    """Release the held ``object_id`` with its box centre at ``position`` (yaw ``yaw``).

    ``destination`` and ``relation`` are the committed referent and goal relation;
    ``consistency`` is min_h p_h over the heavy retained rows; ``frames`` the frames
    those rows use.

    What the executor runs exactly: the TCP at ``tcp`` with tool yaw ``tool_yaw`` at
    release (from ``position`` / ``yaw`` and the ``held`` grasp), the jaws opened to
    ``opening`` there, the TCP waypoints ``path`` = ``(travel, above, release, retreat)``.
    ``clearance``: the placed object's smallest gap to a neighbour; ``gap``: its gap to the
    destination for proximity / directional relations.
    """

    object_id: str
    category: str
    destination: str
    relation: str
    position: tuple[float, float, float]
    yaw: float
    object_size: tuple[float, float, float]
    score: float
    consistency: float
    frames: tuple[str, ...] = ()
    rows_checked: int = 0
    kind: Literal["place"] = "place"
    tcp: Point | None = None
    tool_yaw: float | None = None
    opening: float | None = None
    path: tuple[Point, ...] = ()
    held: HeldGrasp | None = None
    clearance: float | None = None
    gap: float | None = None

    def to_json(self) -> dict:
        return {"kind": self.kind, "object": self.object_id, "category": self.category,
                "destination": self.destination, "relation": self.relation,
                "position": [round(v, 4) for v in self.position], "yaw": round(self.yaw, 4),
                "score": round(self.score, 4), "consistency": round(self.consistency, 4),
                "frames": list(self.frames), "rows_checked": self.rows_checked,
                "tcp": None if self.tcp is None else [round(v, 4) for v in self.tcp],
                "tool_yaw": None if self.tool_yaw is None else round(self.tool_yaw, 4),
                "opening": None if self.opening is None else round(self.opening, 4), "path": _pts(self.path),
                "held": None if self.held is None else self.held.to_json(),
                "clearance": None if self.clearance is None else round(self.clearance, 4),
                "gap": None if self.gap is None else round(self.gap, 4)}


Plan = PickPlan | PlacePlan


@dataclass(frozen=True)
class Outcome:
    """What a motion did.

    ``ok``: the primitive's physical effect happened (object grasped / released at the
    goal). ``reason``: ``ok`` or a failure code (``nothing-grasped``, ``too-wide``,
    ``unreachable``, ``collision``, ``slipped``, ``not-holding``, ``blocked``, ``e-stop``,
    ``sdk-error`` ...). ``moved``: whether the arm moved at all (a refused motion does
    not). ``acted_on``: ground-truth id of the object grasped or released, when the env
    can tell (sim and SceneEnv can; hardware cannot). ``destination``: ground-truth id of
    the object the released object rests in or on, if any. ``checks``: the executor's
    phases of this motion as (name, value) pairs (pick: executed, verified, regrasped;
    place: released, settled, displaced in m). ``held``: after a pick, how the object sits
    in the hand (:class:`HeldGrasp`).
    """

    ok: bool
    reason: str = "ok"
    detail: str = ""
    moved: bool = True
    acted_on: str | None = None
    destination: str | None = None
    gripper_position: tuple[float, float, float] | None = None
    checks: tuple[tuple[str, float], ...] = ()
    held: HeldGrasp | None = None

    def to_json(self) -> dict:
        return {"ok": self.ok, "reason": self.reason, "detail": self.detail, "moved": self.moved,
                "acted_on": self.acted_on, "destination": self.destination,
                "gripper_position": None if self.gripper_position is None
                else [round(v, 4) for v in self.gripper_position],
                "checks": dict(self.checks), "held": None if self.held is None else self.held.to_json()}


@runtime_checkable
class Kinematics(Protocol):
    """Reachability of a top-down gripper pose (TCP position, closing yaw)."""

    def reachable(self, position, yaw: float) -> bool: ...


@dataclass(frozen=True)
class WorkspaceKinematics:
    """Reachability by workspace bounds, a stand-in for IK where none is available.

    A TCP position is reachable when its horizontal distance from the base axis is in
    ``[min_radius, max_radius]`` and its height in ``[min_z, max_z]``. Defaults suit a
    UF850 (850 mm reach) working top-down over a table at z = 0: the wrist and the
    vertical tool eat about 10 cm of the nominal reach.
    """

    min_radius: float = 0.18
    max_radius: float = 0.78
    min_z: float = -0.005
    max_z: float = 0.65

    def reachable(self, position, yaw: float = 0.0) -> bool:
        x, y, z = (float(v) for v in position)
        r = math.hypot(x, y)
        return self.min_radius <= r <= self.max_radius and self.min_z <= z <= self.max_z


def box_width_along(node: ObjectNode, phi: float) -> float:
    """Extent of the box along world direction phi: |sx cos(phi - yaw)| + |sy sin(phi - yaw)|
    (:func:`refguard.geometry.width_along`)."""
    return width_along(node.size, node.yaw, phi)


#: Signed horizontal distance from a point (2,) to each oriented footprint (< 0 inside):
#: :func:`refguard.geometry.point_rect_distance`.
point_box_distance = point_rect_distance

"""The environment interface the runtime agent talks to.

An :class:`Env` is whatever produces perceived scenes and carries out motions: the
pure-Python :class:`~refguard.runtime.scene_env.SceneEnv`, the MuJoCo
:class:`~refguard.runtime.sim_env.SimEnv`, or the hardware adapters. The agent only ever
sees :class:`~refguard.scene.Scene` observations (whose object ids are local to that
observation: the agent re-grounds every time and tracks objects only through
:mod:`refguard.runtime.memory`), and gets back an :class:`Outcome` per motion.

``ground_truth()`` is for the simulated user and the evaluation; the agent never reads it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from ..frames import look_at
from ..scene import Camera, Intrinsics, Scene

if TYPE_CHECKING:  # pragma: no cover
    from .planner import Plan

#: D435i-like colour stream used for the wrist camera when an env does not say otherwise.
WRIST_INTRINSICS = Intrinsics(fx=615.0, fy=615.0, cx=320.0, cy=240.0, width=640, height=480)


@dataclass(frozen=True)
class Viewpoint:
    """A wrist-camera pose: the camera at ``eye`` looking at ``target`` (world, metres)."""

    name: str
    eye: tuple[float, float, float]
    target: tuple[float, float, float]

    def extrinsics(self) -> np.ndarray:
        """4x4 world-from-camera transform in the OpenCV optical convention."""
        return look_at(self.eye, self.target)

    def camera(self, name: str = "wrist", intrinsics: Intrinsics | None = WRIST_INTRINSICS) -> Camera:
        T = self.extrinsics()
        return Camera(name=name, extrinsics=tuple(tuple(float(v) for v in row) for row in T),
                      intrinsics=intrinsics)

    def to_json(self) -> dict:
        return {"name": self.name, "eye": [round(v, 4) for v in self.eye],
                "target": [round(v, 4) for v in self.target]}


def arc_viewpoints(center=(0.50, 0.0, 0.0), *, radius: float = 0.32, height: float = 0.42,
                   angles_deg=(180.0, 135.0, 225.0, 90.0, 270.0), include_top: bool = True,
                   ) -> tuple[Viewpoint, ...]:
    """Wrist viewpoints on an arc around the workspace centre, each looking at the centre.

    Angle 180 deg is on the robot's side of the workspace (eye at smaller x); 90 deg is to
    the robot's left (+y). ``include_top`` adds a top-down view ``radius`` above the
    centre (slightly offset towards the robot so the view direction is well defined).
    The first viewpoint is the home pose.
    """
    cx, cy, cz = center
    out = []
    for a in angles_deg:
        t = math.radians(a)
        eye = (cx + radius * math.cos(t), cy + radius * math.sin(t), cz + height)
        out.append(Viewpoint(f"arc{int(round(a))}", tuple(round(v, 4) for v in eye), (cx, cy, cz)))
    if include_top:
        out.append(Viewpoint("top", (cx - 0.02, cy, cz + height + 0.12), (cx, cy, cz)))
    return tuple(out)


@dataclass(frozen=True)
class Outcome:
    """What a motion did.

    ``ok``: the primitive's physical effect happened (object grasped / released at the
    goal). ``reason``: ``ok`` or a failure code (``nothing-grasped``, ``too-wide``,
    ``unreachable``, ``collision``, ``slipped``, ``not-holding``, ``blocked``, ``e-stop``,
    ``sdk-error`` ...). ``moved``: whether the arm moved at all (a refused motion does
    not). ``acted_on``: ground-truth id of the object grasped or released, when the env
    can tell (sim and SceneEnv can; hardware cannot). ``destination``: ground-truth id of
    the object the released object rests in or on, if any.
    """

    ok: bool
    reason: str = "ok"
    detail: str = ""
    moved: bool = True
    acted_on: str | None = None
    destination: str | None = None
    gripper_position: tuple[float, float, float] | None = None

    def to_json(self) -> dict:
        return {"ok": self.ok, "reason": self.reason, "detail": self.detail, "moved": self.moved,
                "acted_on": self.acted_on, "destination": self.destination,
                "gripper_position": None if self.gripper_position is None
                else [round(v, 4) for v in self.gripper_position]}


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


@runtime_checkable
class Env(Protocol):
    """What the agent needs from an environment.

    - ``observe(viewpoint)``: move the wrist camera to ``viewpoint`` (None: stay) and
      return the fused perceived scene (external + wrist). Ids are local to the
      observation as far as the agent is concerned.
    - ``execute(plan)``: carry out a :class:`~refguard.runtime.planner.PickPlan` or
      :class:`~refguard.runtime.planner.PlacePlan`; never raises for a physical failure,
      returns an :class:`Outcome` instead.
    - ``candidate_viewpoints()``: wrist poses the agent may ask for when it reobserves.
    - ``ground_truth()``: the true scene (simulated user, evaluation).
    - ``kinematics``: reachability used by the planner.
    - ``viewpoint``: where the wrist camera is now.
    """

    kinematics: Kinematics

    def observe(self, viewpoint: Viewpoint | None = None) -> Scene: ...

    def execute(self, plan: "Plan") -> Outcome: ...

    def candidate_viewpoints(self) -> tuple[Viewpoint, ...]: ...

    def ground_truth(self) -> Scene: ...

    @property
    def viewpoint(self) -> Viewpoint: ...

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
from typing import Protocol, Sequence, runtime_checkable

import numpy as np

from ..errors import ConfigError
from ..frames import look_at
from ..scene import Camera, Intrinsics, Scene
from .motion import HeldGrasp, Kinematics, Outcome, PickPlan, PlacePlan, Plan, WorkspaceKinematics  # noqa: F401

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


@runtime_checkable
class Env(Protocol):
    """What the agent needs from an environment.

    - ``observe(viewpoint)``: move the wrist camera to ``viewpoint`` (None: stay) and
      return the fused perceived scene (external + wrist). Ids are local to the
      observation as far as the agent is concerned.
    - ``execute(plan)``: carry out a :class:`~refguard.runtime.motion.PickPlan` or
      :class:`~refguard.runtime.motion.PlacePlan`; never raises for a physical failure,
      returns an :class:`Outcome` instead.
    - ``candidate_viewpoints()``: wrist poses the agent may ask for when it reobserves.
    - ``ground_truth()``: the true scene (simulated user, evaluation).
    - ``kinematics``: reachability used by the planner.
    - ``viewpoint``: where the wrist camera is now.
    """

    kinematics: Kinematics

    def observe(self, viewpoint: Viewpoint | None = None) -> Scene: ...

    def execute(self, plan: Plan) -> Outcome: ...

    def candidate_viewpoints(self) -> tuple[Viewpoint, ...]: ...

    def ground_truth(self) -> Scene: ...

    @property
    def viewpoint(self) -> Viewpoint: ...


class EnvBase:
    """What every environment shares: the wrist viewpoints (``viewpoint``,
    ``candidate_viewpoints``), the observation and motion counters, and ``execute``'s
    dispatch to ``_pick`` / ``_place`` (an unknown plan type is a :class:`ConfigError`),
    followed by ``_after_motion`` (e.g. the arm returns home). Subclasses implement
    ``observe``, ``_pick``, ``_place`` and ``ground_truth`` and set ``kinematics``.

    What the planner reads besides ``kinematics`` (:func:`refguard.runtime.planner.planning_state`):
    ``held_grasp``, how the held object sits in the hand (set after a pick, None when the
    gripper is empty or the env cannot tell), and ``position_sigma``, the perception's
    position noise (m; None when unknown)."""

    kinematics: Kinematics
    held_grasp: HeldGrasp | None = None
    position_sigma: float | None = None

    def __init__(self, viewpoints: Sequence[Viewpoint], *, current: Viewpoint | None = None):
        self._viewpoints = tuple(viewpoints)
        if not self._viewpoints:
            raise ConfigError("viewpoints", "at least one wrist viewpoint is needed")
        self._vp = current if current is not None else self._viewpoints[0]
        self.observations = 0
        self.motions = 0

    @property
    def viewpoint(self) -> Viewpoint:
        return self._vp

    def candidate_viewpoints(self) -> tuple[Viewpoint, ...]:
        return self._viewpoints

    def execute(self, plan: Plan) -> Outcome:
        if isinstance(plan, PickPlan):
            out = self._pick(plan)
        elif isinstance(plan, PlacePlan):
            out = self._place(plan)
        else:
            raise ConfigError("plan", f"unsupported plan type {type(plan).__name__}")
        self._after_motion(out)
        return out

    def _pick(self, plan: PickPlan) -> Outcome:  # pragma: no cover - abstract
        raise NotImplementedError

    def _place(self, plan: PlacePlan) -> Outcome:  # pragma: no cover - abstract
        raise NotImplementedError

    def _after_motion(self, outcome: Outcome) -> None:
        """Hook after every motion (default: nothing)."""

"""The runtime :class:`~refguard.runtime.env.Env` on the real robot.

:class:`HardwareEnv` moves a UF850 through :class:`~refguard.runtime.hardware.xarm.XArmExecutor`,
reads the cameras through :class:`~refguard.runtime.hardware.realsense.RealSenseSource`,
and turns their frames into a :class:`~refguard.scene.Scene` with a ``perceive`` callable
the deployment supplies (an instance segmenter + box fitting, e.g. built on
:class:`refguard.sim.segmenter.Sam3Segmenter`). It has no ground truth: the simulated user
and the evaluation cannot run on it, a person answers (``TerminalUser``).

Wrist viewpoints on hardware are top-down looks: the TCP goes to the viewpoint's eye
with the tool pointing down (a view ``target`` other than straight below is not
reproduced). After every motion the arm returns home.

**Not run on hardware here** (see ``docs/hardware.md``).
"""

from __future__ import annotations

import logging
from dataclasses import replace
from typing import Callable, Mapping, Sequence

from ...errors import ConfigError
from ...scene import Scene
from ..env import EnvBase, Viewpoint
from ..motion import Kinematics, Outcome, PickPlan, PlacePlan, WorkspaceKinematics
from .realsense import RealSenseSource, RGBDFrame
from .xarm import XArmExecutor

log = logging.getLogger(__name__)


class HardwareEnv(EnvBase):
    def __init__(self, executor: XArmExecutor, sources: Mapping[str, RealSenseSource],
                 perceive: Callable[[Sequence[RGBDFrame]], Scene], *, viewpoints: Sequence[Viewpoint] = (),
                 kinematics: Kinematics | None = None):
        if not sources:
            raise ConfigError("sources", "at least one camera is needed")
        self.executor = executor
        self.sources = dict(sources)
        self.perceive = perceive
        x, y, z, _ = executor.config.home
        self._home = Viewpoint("home", (x, y, z), (x, y, 0.0))
        super().__init__(tuple(viewpoints) or (self._home,), current=self._home)
        self.kinematics = kinematics or WorkspaceKinematics()
        self.last_frames: tuple[RGBDFrame, ...] = ()

    def ground_truth(self) -> Scene:
        raise ConfigError("ground_truth", "a real robot has no ground truth; use a TerminalUser and no evaluation")

    def observe(self, viewpoint: Viewpoint | None = None) -> Scene:
        if viewpoint is not None and viewpoint.name != self._vp.name:
            out = self.executor.move_tcp_to(viewpoint.eye)
            if out.ok:
                self._vp = viewpoint
            else:
                log.warning("could not move the wrist camera to %s: %s", viewpoint.name, out.detail)
        frames = tuple(src.read() for src in self.sources.values())
        self.last_frames = frames
        scene = self.perceive(frames)
        cams = tuple(f.scene_camera() for f in frames)
        return replace(scene, cameras=cams, extra={"viewpoint": self._vp.name})

    def _pick(self, plan: PickPlan) -> Outcome:
        g = plan.grasp
        bottom = plan.object_position[2] - plan.object_size[2] / 2
        return self.executor.pick(g.position, g.yaw, g.width, object_bottom=bottom)

    def _place(self, plan: PlacePlan) -> Outcome:
        return self.executor.place_at(plan.position, plan.yaw, object_height=plan.object_size[2])

    def _after_motion(self, out: Outcome) -> None:
        if out.moved and out.reason != "e-stop":
            home = self.executor.home()
            if not home.ok:
                log.warning("could not return home: %s", home.detail)
            self._vp = self._home

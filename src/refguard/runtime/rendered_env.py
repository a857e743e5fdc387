"""The rendered environment (the evaluation's ``render`` engine): :class:`SceneEnv`'s world
and symbolic execution, with every observation rendered and perceived in MuJoCo
(:class:`refguard.sim.perception.Perception`).

The true layout is built once as a simulated world; before each observation the bodies
are teleported to the symbolic world's poses (no physics; the held object is parked off
the table) and the cameras are rendered and perceived, as the paper's setup observes the
workspace: the fixed external camera and the wrist camera. The arm does not move in this
engine, so the wrist camera is placed at the env's current viewpoint (the home viewpoint
first; the one the agent chooses when it reobserves) by setting the camera's pose in its
body frame (:meth:`RenderedEnv._aim_wrist`); the arm's links stay at home, out of that
camera's field of view. ``cameras``: the cameras rendered (default both; ``("external",)``
renders the external camera alone at about half the cost, and then a reobservation
changes nothing but the noise draw). Needs the ``sim`` extra (mujoco) and an offscreen GL
backend.
"""

from __future__ import annotations

import os
from dataclasses import replace
from typing import Sequence

import numpy as np

from ..errors import ConfigError
from ..scene import Scene
from .scene_env import SceneEnv

PARKED = (2.0, 0.0, 0.5)
WRIST = "wrist"


class RenderedEnv(SceneEnv):
    """SceneEnv execution, MuJoCo-rendered perception (module docstring). ``specs``: the
    object specs of ``world`` (:class:`refguard.sim.types.ObjectSpec`, same ids)."""

    def __init__(self, world: Scene, specs, *, seed: int = 0, noise=None, cameras: Sequence[str] = ("external", WRIST),
                 **kw):
        os.environ.setdefault("MUJOCO_GL", "egl")
        try:
            from ..sim.perception import Perception
            from ..sim.world import World
        except ImportError as e:
            raise ConfigError("engine", f"the render engine needs the 'sim' extra (mujoco): {e}") from None
        super().__init__(world, seed=seed, **kw)
        self.specs = {s.id: s for s in specs}
        self.sim_world = World.build(list(specs), seed=int(seed & 0x7FFFFFFF), settle_steps=0)
        self.perception = Perception(self.sim_world.model, cameras=tuple(cameras), noise=noise,
                                     seed=int(seed & 0x7FFFFFFF))
        self._poses = {s.id: (tuple(s.position), s.yaw) for s in specs}
        self.renders = 0

    def _spec(self, node):
        spec = self.specs.get(node.id)
        if spec is None:  # an inserted object: its catalogue spec
            from ..sim import catalog
            from .sim_env import _catalog_name
            spec = catalog.make_spec(_catalog_name(node.category), node.id, node.position[:2], yaw=node.yaw,
                                     color=node.attr("color"))
            self.specs[node.id] = spec
            self.sim_world.add_object(spec)
            self._poses[node.id] = (tuple(spec.position), spec.yaw)
        return spec

    def _sync(self) -> dict:
        w = self._world
        table = {}
        for o in w.objects:
            spec = self._spec(o)
            target = (PARKED, o.yaw) if o.id == w.held else (tuple(o.position), o.yaw)
            if self._poses[o.id] != target:
                self.sim_world.set_object_pose(o.id, target[0], target[1])
                self._poses[o.id] = target
            if o.id != w.held:
                table[o.id] = replace(spec, position=tuple(o.position), yaw=float(o.yaw))
        return table

    def observe(self, viewpoint=None) -> Scene:
        if viewpoint is not None:
            self._vp = viewpoint
        import mujoco
        specs = self._sync()
        mujoco.mj_forward(self.sim_world.model, self.sim_world.data)
        if WRIST in self.perception.cameras:
            self._aim_wrist()
        seed = int((self.seed * 1000003 + self.observations) % (2 ** 31))
        self.observations += 1
        self.renders += 1
        scene = self.perception.perceive(self.sim_world.data, specs, seed=seed)
        return replace(scene, held=None, extra={"viewpoint": self._vp.name})

    def _aim_wrist(self) -> None:
        """Put the model's wrist camera at the current viewpoint: with the camera's body at
        world pose (R_b, p_b) and the viewpoint's MuJoCo camera frame R (x right, y up,
        looking along -z) at ``eye``, the camera's pose in its body is
        ``(R_b^T (eye - p_b), R_b^T R)``. Needs forward-computed body poses; updates the
        cameras' world poses (``mj_camlight``)."""
        import mujoco
        m, d = self.sim_world.model, self.sim_world.data
        cid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, WRIST)
        if cid < 0:
            raise ConfigError("cameras", f"the simulated world has no {WRIST!r} camera")
        b = int(m.cam_bodyid[cid])
        Rb, pb = d.xmat[b].reshape(3, 3), d.xpos[b]
        T = self._vp.extrinsics()  # OpenCV optical axes (x right, y down, z forward)
        R_mj = T[:3, :3] @ np.diag([1.0, -1.0, -1.0])
        m.cam_pos[cid] = Rb.T @ (T[:3, 3] - pb)
        q = np.zeros(4)
        mujoco.mju_mat2Quat(q, (Rb.T @ R_mj).flatten())
        m.cam_quat[cid] = q
        mujoco.mj_camlight(m, d)

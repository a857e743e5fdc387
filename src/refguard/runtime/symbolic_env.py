"""The symbolic environment (the evaluation's ``--fast`` engine): :class:`SceneEnv`'s world
and symbolic execution by pose, with a geometry-free perception model.

Perception draws, per observation and object, from the one
:class:`~refguard.sim.detector.NoiseConfig` (default
:meth:`~refguard.sim.detector.NoiseConfig.symbolic`):

- position: ``x' = x + N(0, position_sigma^2)`` per horizontal axis, ``z' = z + N(0, height_sigma^2)``;
- size: each extent times ``1 + N(0, size_sigma^2)`` (half that in height, clipped to >= 50 %);
  yaw ``+ N(0, yaw_sigma^2)``;
- detector score: ``clip(score_max * conf_o + N(0, score_sigma^2), 0, 1)`` (``conf_o`` the true
  ``confidence`` field, 1 for generated scenes); visibility ``clip(1 - |N(0, visibility_sigma^2)|)``
  times the object's own ``visibility`` field;
- occlusion: with ``occlusion_probability`` the object is partly hidden: visibility
  ``U(occluded_visibility_range)``, score times ``min(1, visibility / 0.5)``;
- missed detection with ``miss_probability``;
- look-alike label from the one confusion table with ``confusion_probability``, score
  times ``confusion_score_factor``;
- colour dropped with ``color_dropout``, a neighbouring name with ``color_confusion_probability``.

Each object's draws come from a generator seeded by (env seed, observation index, crc32(id)),
so an object's noise does not depend on the other objects, and the detection order is
shuffled per observation. There is no occlusion geometry, so the wrist viewpoint changes
nothing but the draw. The held object is in the gripper and is not reported.
"""

from __future__ import annotations

import zlib
from dataclasses import replace
from typing import Sequence

import numpy as np

from ..scene import ObjectNode, Scene
from ..sim.detector import NoiseConfig
from .env import WRIST_INTRINSICS
from .scene_env import SceneEnv


def object_rng(key: Sequence[int], object_id: str) -> np.random.Generator:
    return np.random.default_rng([int(k) for k in key] + [zlib.crc32(object_id.encode("utf-8"))])


def perceive(world: Scene, key: Sequence[int], noise: NoiseConfig) -> tuple[ObjectNode, ...]:
    """The noisy detections of the objects on the table of ``world`` (module docstring)."""
    nodes = []
    for o in world.objects:
        if o.id == world.held:
            continue
        rng = object_rng(key, o.id)
        u = rng.random(6)
        n = rng.standard_normal(9)
        if u[0] < noise.miss_probability:
            continue
        label = o.category
        score = noise.score_max * o.confidence + noise.score_sigma * n[0]
        vis = (1.0 - abs(noise.visibility_sigma * n[1])) * o.visibility
        if u[1] < noise.occlusion_probability:
            lo, hi = noise.occluded_visibility_range
            vis = lo + (hi - lo) * u[5]
            score *= min(1.0, vis / 0.5)
        alikes = noise.look_alikes(label)
        if alikes and u[2] < noise.confusion_probability:
            label = alikes[int(u[5] * len(alikes)) % len(alikes)]
            score *= noise.confusion_score_factor
        color = o.attr("color")
        attrs = tuple((k, v) for k, v in o.attributes if k != "color")
        if color is not None:
            near = noise.near_colors_of(color)
            if u[3] < noise.color_dropout:
                color = None
            elif u[4] < noise.color_confusion_probability and near:
                color = near[int(u[5] * len(near)) % len(near)]
        if color is not None:
            attrs = (("color", color),) + attrs
        x = o.position[0] + noise.position_sigma * n[2]
        y = o.position[1] + noise.position_sigma * n[3]
        z = o.position[2] + noise.height_sigma * n[4]
        sx, sy, sz = (float(max(0.5, 1.0 + noise.size_sigma * n[5 + k] * (1.0 if k < 2 else 0.5)) * s)
                      for k, s in enumerate(o.size))
        nodes.append(replace(o, category=label, position=(float(x), float(y), float(z)),
                             size=(sx, sy, sz), yaw=float(o.yaw + noise.yaw_sigma * n[8]),
                             attributes=attrs, confidence=float(np.clip(score, 0.0, 1.0)),
                             visibility=float(np.clip(vis, 0.0, 1.0)), memory=False))
    order = np.random.default_rng([int(k) for k in key] + [7]).permutation(len(nodes))
    return tuple(nodes[i] for i in order)


class SymbolicEnv(SceneEnv):
    """:class:`SceneEnv` with the geometry-free perception of the module docstring
    (``noise`` default :meth:`NoiseConfig.symbolic`). Execution, perturbations, ground
    truth and viewpoints are SceneEnv's."""

    def __init__(self, world: Scene, *, seed: int = 0, noise: NoiseConfig | None = None, **kw):
        super().__init__(world, seed=seed, noise=NoiseConfig.symbolic() if noise is None else noise, **kw)

    def observe(self, viewpoint=None) -> Scene:
        if viewpoint is not None:
            self._vp = viewpoint
        key = (self.seed & 0x7FFFFFFF, self.seed >> 31, self.observations)
        self.observations += 1
        world = self._world
        wrist = self._vp.camera("wrist", WRIST_INTRINSICS)
        return Scene(objects=perceive(world, key, self.noise), cameras=tuple(world.cameras) + (wrist,),
                     user=world.user, held=None, extra={"viewpoint": self._vp.name})

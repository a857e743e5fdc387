"""Fast observation: the true layout with seeded detector-like noise (``--fast`` mode).

``observe(world, key, noise)`` turns a :class:`~refguard.eval.tabletop.TableWorld` into the
:class:`~refguard.scene.Scene` a perception stack would report, without rendering:

- position: ``x' = x + N(0, position_sigma^2)`` per horizontal axis, ``z' = z + N(0, height_sigma^2)``;
- size: each extent times ``1 + N(0, size_sigma^2)`` (clipped to >= 50 %); yaw + ``N(0, yaw_sigma^2)``;
- detector score: ``clip(score_max + N(0, score_sigma^2), 0, 1)``; visibility
  ``clip(1 - |N(0, visibility_sigma^2)|, 0, 1)``;
- occlusion: with ``occlusion_probability`` the object is partly hidden: visibility
  ``U(occluded_visibility_range)`` and the score scaled by ``visibility / 0.5`` (capped at 1);
- missed detection with ``miss_probability``;
- look-alike label confusion with ``confusion_probability`` from the one confusion table
  (:data:`refguard.sim.detector.DEFAULT_CONFUSIONS`), score times ``confusion_score_factor``;
- colour: dropped (unknown) with ``color_dropout``, swapped for a neighbouring colour name
  with ``color_confusion_probability`` (``near_colors``).

The noise is the one :class:`refguard.sim.detector.NoiseConfig` (default
:meth:`~refguard.sim.detector.NoiseConfig.symbolic`).

Each object's draws come from a generator seeded by (observation key, crc32(object id)),
so an object's noise does not depend on the other objects, and two methods that reach the
same world state with the same observation key see the same scene. Reported ids are the
layout ids (the runner resolves the physical object an action reaches by pose, not by id).
The detection order is shuffled with the observation key.
"""

from __future__ import annotations

import zlib
from typing import Sequence

import numpy as np

from ..scene import ObjectNode, Scene
from ..sim.detector import NoiseConfig
from .episodes import detector_label, external_camera
from .tabletop import TableWorld


def object_rng(key: Sequence[int], object_id: str) -> np.random.Generator:
    return np.random.default_rng([int(k) for k in key] + [zlib.crc32(object_id.encode("utf-8"))])


def observe(world: TableWorld, key: Sequence[int], noise: NoiseConfig | None = None) -> Scene:
    """The scene perception reports for ``world`` under observation ``key`` (see module doc)."""
    noise = NoiseConfig.symbolic() if noise is None else noise
    nodes = []
    for spec in world.objects:
        rng = object_rng(key, spec.id)
        u = rng.random(6)
        n = rng.standard_normal(9)
        held = spec.id == world.held
        if not held and u[0] < noise.miss_probability:
            continue
        label = detector_label(spec.category)
        score = noise.score_max + noise.score_sigma * n[0]
        vis = 1.0 - abs(noise.visibility_sigma * n[1])
        if not held and u[1] < noise.occlusion_probability:
            lo, hi = noise.occluded_visibility_range
            vis = lo + (hi - lo) * u[5]
            score *= min(1.0, vis / 0.5)
        alikes = noise.look_alikes(label)
        if alikes and u[2] < noise.confusion_probability:
            label = alikes[int(u[5] * len(alikes)) % len(alikes)]
            score *= noise.confusion_score_factor
        color = spec.color
        if color is not None:
            if u[3] < noise.color_dropout:
                color = None
            elif u[4] < noise.color_confusion_probability and noise.near_colors_of(color):
                near = noise.near_colors_of(color)
                color = near[int(u[5] * len(near)) % len(near)]
        x = spec.position[0] + noise.position_sigma * n[2]
        y = spec.position[1] + noise.position_sigma * n[3]
        z = spec.position[2] + noise.height_sigma * n[4]
        size = tuple(max(0.5, 1.0 + noise.size_sigma * n[5 + k] * (1.0 if k < 2 else 0.5)) * s
                     for k, s in enumerate(spec.size))
        nodes.append(ObjectNode(
            id=spec.id, category=label, position=(float(x), float(y), float(z)),
            size=tuple(float(s) for s in size), yaw=float(spec.yaw + noise.yaw_sigma * n[8]),
            attributes=(("color", color),) if color else (),
            confidence=float(np.clip(score, 0.0, 1.0)), visibility=float(np.clip(vis, 0.0, 1.0)),
            graspable=spec.graspable, receptacle=spec.receptacle))
    order = np.random.default_rng([int(k) for k in key] + [7]).permutation(len(nodes))
    nodes = [nodes[i] for i in order]
    held = world.held if any(nd.id == world.held for nd in nodes) else None
    return Scene(objects=tuple(nodes), cameras=(external_camera(),), held=held)

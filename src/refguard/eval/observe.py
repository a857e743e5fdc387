"""Fast observation: the true layout with seeded detector-like noise (``--fast`` mode).

``observe(world, key, noise)`` turns a :class:`~refguard.eval.tabletop.TableWorld` into the
:class:`~refguard.scene.Scene` a perception stack would report, without rendering:

- position: ``x' = x + N(0, position_sigma^2)`` per horizontal axis, ``z' = z + N(0, height_sigma^2)``;
- size: each extent times ``1 + N(0, size_sigma^2)`` (clipped to >= 50 %); yaw + ``N(0, yaw_sigma^2)``;
- detector score: ``clip(score_mean + N(0, score_sigma^2), 0, 1)``; visibility
  ``clip(1 - |N(0, visibility_sigma^2)|, 0, 1)``;
- occlusion: with ``occlusion_probability`` the object is partly hidden: visibility
  ``U(occluded_visibility)`` and the score scaled by ``visibility / 0.5`` (capped at 1);
- missed detection with ``miss_probability``;
- look-alike label confusion with ``confusion_probability`` (cup <-> mug, lemon <-> lime,
  apple <-> tomato, ...), score times ``confusion_score_factor``;
- colour: dropped (unknown) with ``color_dropout``, swapped for a neighbouring colour name
  with ``color_confusion_probability``.

Each object's draws come from a generator seeded by (observation key, crc32(object id)),
so an object's noise does not depend on the other objects, and two methods that reach the
same world state with the same observation key see the same scene. Reported ids are the
layout ids (the runner resolves the physical object an action reaches by pose, not by id).
The detection order is shuffled with the observation key.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass, fields, replace
from typing import Sequence

import numpy as np

from ..errors import ConfigError
from ..scene import ObjectNode, Scene
from .episodes import detector_label, external_camera
from .tabletop import TableWorld

#: Detector label -> labels it may be confused with.
LOOK_ALIKES = {
    "cup": ("mug",), "mug": ("cup",), "lemon": ("lime",), "lime": ("lemon",), "orange": ("lemon",),
    "apple": ("tomato",), "tomato": ("apple",), "container": ("box",), "bowl": ("pot",), "plate": ("dish",),
    "peach": ("apple",), "potato": ("onion",), "onion": ("potato",),
}
#: Colour name -> neighbouring names a colour classifier may report instead.
NEAR_COLORS = {
    "red": ("orange", "pink"), "orange": ("red", "yellow"), "yellow": ("orange",), "green": ("dark green",),
    "dark green": ("green",), "blue": ("purple",), "purple": ("blue",), "white": ("gray", "beige"),
    "black": ("gray",), "gray": ("silver", "white"), "silver": ("gray",), "brown": ("beige",),
    "beige": ("brown", "white"), "pink": ("red",),
}


@dataclass(frozen=True)
class ObservationNoise:
    """Noise of the fast observation (see the module docstring for the model)."""

    position_sigma: float = 0.01
    height_sigma: float = 0.003
    size_sigma: float = 0.05
    yaw_sigma: float = 0.05
    score_mean: float = 0.93
    score_sigma: float = 0.03
    visibility_sigma: float = 0.03
    occlusion_probability: float = 0.03
    occluded_visibility: tuple[float, float] = (0.10, 0.40)
    miss_probability: float = 0.01
    confusion_probability: float = 0.02
    confusion_score_factor: float = 0.8
    color_dropout: float = 0.03
    color_confusion_probability: float = 0.02

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name == "occluded_visibility":
                if not (isinstance(v, tuple) and len(v) == 2 and 0.0 <= v[0] <= v[1] <= 1.0):
                    raise ConfigError("noise.occluded_visibility", f"expected (lo, hi) in [0, 1], got {v!r}")
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ConfigError(f"noise.{f.name}", f"must be a finite number >= 0, got {v!r}")
        for name in ("occlusion_probability", "miss_probability", "confusion_probability", "color_dropout",
                     "color_confusion_probability", "score_mean", "confusion_score_factor"):
            if getattr(self, name) > 1.0:
                raise ConfigError(f"noise.{name}", f"must be <= 1, got {getattr(self, name)!r}")

    @classmethod
    def zero(cls) -> "ObservationNoise":
        """Perfect perception: true poses, score 1, nothing missed or confused."""
        return cls(position_sigma=0.0, height_sigma=0.0, size_sigma=0.0, yaw_sigma=0.0, score_mean=1.0,
                   score_sigma=0.0, visibility_sigma=0.0, occlusion_probability=0.0, miss_probability=0.0,
                   confusion_probability=0.0, color_dropout=0.0, color_confusion_probability=0.0)

    def scaled(self, factor: float) -> "ObservationNoise":
        """Every noise magnitude and probability times ``factor`` (the score mean moves
        towards 1 accordingly); ``factor`` 0 is :meth:`zero`."""
        if not (isinstance(factor, (int, float)) and factor >= 0):
            raise ConfigError("noise.factor", f"must be a number >= 0, got {factor!r}")
        changes = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name in ("occluded_visibility", "confusion_score_factor"):
                continue
            if f.name == "score_mean":
                changes[f.name] = 1.0 - (1.0 - v) * factor
            elif f.name.endswith(("probability", "dropout")):
                changes[f.name] = min(v * factor, 1.0)
            else:
                changes[f.name] = v * factor
        return replace(self, **changes)


def object_rng(key: Sequence[int], object_id: str) -> np.random.Generator:
    return np.random.default_rng([int(k) for k in key] + [zlib.crc32(object_id.encode("utf-8"))])


def observe(world: TableWorld, key: Sequence[int], noise: ObservationNoise = ObservationNoise()) -> Scene:
    """The scene perception reports for ``world`` under observation ``key`` (see module doc)."""
    nodes = []
    for spec in world.objects:
        rng = object_rng(key, spec.id)
        u = rng.random(6)
        n = rng.standard_normal(9)
        held = spec.id == world.held
        if not held and u[0] < noise.miss_probability:
            continue
        label = detector_label(spec.category)
        score = noise.score_mean + noise.score_sigma * n[0]
        vis = 1.0 - abs(noise.visibility_sigma * n[1])
        if not held and u[1] < noise.occlusion_probability:
            lo, hi = noise.occluded_visibility
            vis = lo + (hi - lo) * u[5]
            score *= min(1.0, vis / 0.5)
        alikes = LOOK_ALIKES.get(label, ())
        if alikes and u[2] < noise.confusion_probability:
            label = alikes[int(u[5] * len(alikes)) % len(alikes)]
            score *= noise.confusion_score_factor
        color = spec.color
        if color is not None:
            if u[3] < noise.color_dropout:
                color = None
            elif u[4] < noise.color_confusion_probability and color in NEAR_COLORS:
                near = NEAR_COLORS[color]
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

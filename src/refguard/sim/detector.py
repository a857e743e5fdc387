"""The simulated detector: noise model, labels, scores, colour names from pixels.

Perception in the simulator starts from exact instance masks; this module makes them
look like a real RGB-D detection stack. Every knob is a field of the frozen
:class:`NoiseConfig` (``NoiseConfig()`` realistic defaults, ``NoiseConfig.zero()`` none).

Noise model (per observation)
-----------------------------
Perception applies the pixel-level parts to the pixels it samples from each mask, which
has the same per-pixel statistics as noising whole images at a fraction of the cost.

- **Depth**: ``z' = z + sigma(z) * n``, ``n ~ N(0, 1)`` per pixel, with the stereo error law
  ``sigma(z) = sigma_1m * (z / 1 m)^2``. For a stereo camera ``sigma(z) = z^2 * s / (f b)``
  (disparity noise ``s`` px, focal ``f`` px, baseline ``b``); the D435i depth stream at
  848x480 has ``f ~ 447`` px and ``b = 50`` mm, and ``s = 0.05`` px gives the default
  ``sigma_1m = 2.2`` mm. A fraction ``depth_dropout`` of pixels has no depth (0).
- **Masks** are eroded by ``mask_erosion_px`` pixels (boundary pixels are where real masks
  bleed and depth "flies"), so 3D points and colours come from the interior.
- **Colour image**: additive Gaussian noise of ``rgb_sigma`` grey levels.
- **Missed detections**: an object is dropped with probability ``miss_probability``, or
  ``occluded_miss_probability`` when its visibility is below ``occluded_visibility``;
  objects with fewer than ``min_pixels`` mask pixels in every view are never detected.
- **Confusions**: with probability ``confusion_probability`` an object whose category has
  look-alikes (``confusions``: cup<->mug, lemon<->lime/orange, container<->box, ...) is
  labelled as one of them (uniformly), and its score is multiplied by
  ``confusion_score_factor``.
- **Score** (detector confidence)::

      score = clip(score_max * min(1, nu / full_score_visibility)
                             * min(1, n_px / full_score_pixels) * c + N(0, score_sigma^2), 0, 1)

  with visibility ``nu``, largest single-view mask area ``n_px`` and ``c`` the confusion
  factor (1 if not confused).
- **Visibility** reported: ``clip(nu + N(0, visibility_sigma^2), 0, 1)``.
- **Colour attribute**: named from the mask's pixels by :func:`name_color`; omitted
  (unknown) with probability ``color_dropout``.

Random draws for one object come from a generator seeded by (observation seed, object
id), so adding an object to a scene does not change the noise drawn for the others.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass, fields, replace
from typing import Sequence

import numpy as np

from ..errors import ConfigError
from ..scene import DEFAULT_RECEPTACLES

#: The one confusion table: look-alike categories a detector may mix up (each detector
#: label -> the labels it may become). Every environment that simulates perception draws
#: label confusions from it (symbolic, SceneEnv, the rendered detector).
DEFAULT_CONFUSIONS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("cup", ("mug",)),
    ("mug", ("cup",)),
    ("lemon", ("lime", "orange")),
    ("lime", ("lemon",)),
    ("orange", ("lemon", "tangerine")),
    ("tangerine", ("orange",)),
    ("container", ("box",)),
    ("box", ("container",)),
    ("bowl", ("pot",)),
    ("plate", ("dish",)),
    ("apple", ("tomato",)),
    ("tomato", ("apple",)),
    ("peach", ("apple",)),
    ("potato", ("onion",)),
    ("onion", ("potato",)),
)

#: Colour name -> neighbouring names a colour classifier may report instead.
NEAR_COLORS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("red", ("orange", "pink")), ("orange", ("red", "yellow")), ("yellow", ("orange",)),
    ("green", ("dark green",)), ("dark green", ("green",)), ("blue", ("purple",)), ("purple", ("blue",)),
    ("white", ("gray", "beige")), ("black", ("gray",)), ("gray", ("silver", "white")), ("silver", ("gray",)),
    ("brown", ("beige",)), ("beige", ("brown", "white")), ("pink", ("red",)),
)

#: Categories that are not graspable by the UF850's parallel gripper in the sim (by label).
NOT_GRASPABLE = frozenset({"tray", "basket", "bin", "pan", "pot", "bucket"})

_PROBABILITIES = ("depth_dropout", "miss_probability", "occluded_visibility", "occluded_miss_probability",
                  "min_visibility", "occlusion_probability", "confusion_probability", "confusion_score_factor",
                  "score_max", "drop_probability", "confidence_drop", "color_dropout",
                  "color_confusion_probability")
_MAGNITUDES = ("depth_sigma_1m", "rgb_sigma", "score_sigma", "visibility_sigma", "position_sigma", "height_sigma",
               "size_sigma", "yaw_sigma")


@dataclass(frozen=True)
class NoiseConfig:
    """The one perception noise model (module docstring for the rendered detector's use of
    it). Every environment that simulates perception takes a ``NoiseConfig`` and reads the
    fields that apply to how it perceives:

    - all: ``miss_probability``, ``confusion_probability`` / ``confusion_score_factor`` /
      ``confusions`` (the one confusion table), ``score_sigma``, ``visibility_sigma``,
      ``color_dropout``;
    - rendered detector (``sim.perception``): depth, mask, rgb, pixel counts,
      ``score_max``, ``full_score_visibility``, ``occluded_visibility`` /
      ``occluded_miss_probability``;
    - pure-Python ``SceneEnv`` (visibility from the true boxes): ``position_sigma``,
      ``height_sigma``, ``size_sigma``, ``yaw_sigma``, ``min_visibility``,
      ``full_score_visibility``, ``drop_probability`` / ``confidence_drop``;
    - symbolic env (no geometry of occlusion): the pose sigmas, ``score_max`` as the
      mean score, ``occlusion_probability`` / ``occluded_visibility_range`` (random partial
      occlusion), ``color_confusion_probability`` / ``near_colors``.

    Presets: ``NoiseConfig()`` the rendered detector's realistic defaults,
    :meth:`symbolic` and :meth:`scene` the magnitudes the symbolic and scene environments
    were measured with, :meth:`zero` no noise at all (any environment).
    """

    depth_sigma_1m: float = 0.0022
    depth_dropout: float = 0.01
    mask_erosion_px: int = 1
    rgb_sigma: float = 2.0
    miss_probability: float = 0.01
    occluded_visibility: float = 0.3
    occluded_miss_probability: float = 0.5
    min_pixels: int = 40
    confusion_probability: float = 0.05
    confusion_score_factor: float = 0.8
    confusions: tuple[tuple[str, tuple[str, ...]], ...] = DEFAULT_CONFUSIONS
    score_max: float = 0.95
    score_sigma: float = 0.03
    full_score_visibility: float = 0.5
    full_score_pixels: int = 400
    visibility_sigma: float = 0.03
    color_dropout: float = 0.03
    # pose noise (symbolic and scene environments; the rendered detector gets pose noise from depth)
    position_sigma: float = 0.01
    height_sigma: float = 0.003
    size_sigma: float = 0.05
    yaw_sigma: float = 0.05
    # scene environment: detection threshold and score drops
    min_visibility: float = 0.12
    drop_probability: float = 0.0
    confidence_drop: float = 0.4
    # symbolic environment: random partial occlusion and colour confusions
    occlusion_probability: float = 0.03
    occluded_visibility_range: tuple[float, float] = (0.10, 0.40)
    color_confusion_probability: float = 0.02
    near_colors: tuple[tuple[str, tuple[str, ...]], ...] = NEAR_COLORS

    def __post_init__(self):
        for name in _PROBABILITIES:
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0.0 <= v <= 1.0:
                raise ConfigError(f"noise.{name}", f"must be a number in [0, 1], got {v!r}")
        for name in _MAGNITUDES:
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ConfigError(f"noise.{name}", f"must be a finite number >= 0, got {v!r}")
        for name in ("mask_erosion_px", "min_pixels", "full_score_pixels"):
            v = getattr(self, name)
            if not isinstance(v, int) or isinstance(v, bool) or v < 0:
                raise ConfigError(f"noise.{name}", f"must be an integer >= 0, got {v!r}")
        if self.min_pixels < 1:
            raise ConfigError("noise.min_pixels", "must be >= 1 (an empty mask is never a detection)")
        if not 0.0 < self.full_score_visibility <= 1.0:
            raise ConfigError("noise.full_score_visibility", f"must be in (0, 1], got {self.full_score_visibility!r}")
        r = self.occluded_visibility_range
        if not (isinstance(r, tuple) and len(r) == 2 and all(isinstance(x, (int, float)) for x in r)
                and 0.0 <= r[0] <= r[1] <= 1.0):
            raise ConfigError("noise.occluded_visibility_range", f"expected (lo, hi) in [0, 1], got {r!r}")
        for table in ("confusions", "near_colors"):
            for i, entry in enumerate(getattr(self, table)):
                if (not isinstance(entry, tuple) or len(entry) != 2 or not isinstance(entry[0], str)
                        or not isinstance(entry[1], tuple) or not entry[1]
                        or not all(isinstance(x, str) and x for x in entry[1])):
                    raise ConfigError(f"noise.{table}[{i}]",
                                      "expected (name, (alternative, ...)) with at least one alternative")

    @classmethod
    def zero(cls) -> "NoiseConfig":
        """No noise in any environment: exact depth, masks, poses and sizes, true labels
        and colours, no misses or drops, score 1 for objects at least
        ``full_score_visibility`` visible with ``full_score_pixels`` pixels."""
        return cls(depth_sigma_1m=0.0, depth_dropout=0.0, mask_erosion_px=0, rgb_sigma=0.0,
                   miss_probability=0.0, occluded_miss_probability=0.0, min_pixels=1,
                   confusion_probability=0.0, score_max=1.0, score_sigma=0.0,
                   visibility_sigma=0.0, color_dropout=0.0, position_sigma=0.0, height_sigma=0.0,
                   size_sigma=0.0, yaw_sigma=0.0, drop_probability=0.0, occlusion_probability=0.0,
                   color_confusion_probability=0.0)

    @classmethod
    def symbolic(cls) -> "NoiseConfig":
        """The symbolic environment's default magnitudes (the fast engine's: 1 cm position
        jitter, 3 mm in height, 5 % size, score 0.93 +- 0.03, 3 % partial occlusions, 1 %
        misses, 2 % look-alike labels, 3 % colour dropout, 2 % neighbouring colours)."""
        return cls(score_max=0.93, confusion_probability=0.02)

    @classmethod
    def scene(cls) -> "NoiseConfig":
        """``SceneEnv``'s default magnitudes: a few millimetres of jitter, occlusion from
        the true boxes, no misses, confusions or colour dropout."""
        return cls(position_sigma=0.003, height_sigma=0.0015, size_sigma=0.02, yaw_sigma=0.02, score_sigma=0.02,
                   miss_probability=0.0, confusion_probability=0.0, visibility_sigma=0.02, color_dropout=0.0,
                   drop_probability=0.0, color_confusion_probability=0.0, occlusion_probability=0.0)

    def with_(self, **changes) -> "NoiseConfig":
        """A copy with some fields changed (validated)."""
        known = {f.name for f in fields(self)}
        for k in changes:
            if k not in known:
                raise ConfigError(f"noise.{k}", "unknown noise setting")
        return replace(self, **changes)

    def scaled(self, factor: float) -> "NoiseConfig":
        """Every noise magnitude and probability times ``factor`` (the score maximum moves
        towards 1 accordingly); ``factor`` 0 removes all random noise."""
        if isinstance(factor, bool) or not isinstance(factor, (int, float)) or not factor >= 0:
            raise ConfigError("noise.factor", f"must be a number >= 0, got {factor!r}")
        changes = {name: min(getattr(self, name) * factor, 1.0) for name in
                   ("depth_dropout", "miss_probability", "occluded_miss_probability", "occlusion_probability",
                    "confusion_probability", "drop_probability", "color_dropout", "color_confusion_probability")}
        changes.update({name: getattr(self, name) * factor for name in _MAGNITUDES})
        changes["score_max"] = 1.0 - (1.0 - self.score_max) * factor
        return replace(self, **changes)

    def depth_sigma(self, z: np.ndarray | float) -> np.ndarray | float:
        """``sigma(z) = depth_sigma_1m * z^2`` (z in metres)."""
        return self.depth_sigma_1m * np.square(z)

    def look_alikes(self, category: str) -> tuple[str, ...]:
        for k, v in self.confusions:
            if k == category:
                return v
        return ()

    def near_colors_of(self, color: str) -> tuple[str, ...]:
        for k, v in self.near_colors:
            if k == color:
                return v
        return ()


# ----------------------------------------------------------------------------------------
# Category flags
# ----------------------------------------------------------------------------------------

def category_flags(category: str) -> tuple[bool, bool]:
    """(graspable, receptacle) for a detector label, when no object spec vouches for it:
    receptacle iff the label is in :data:`refguard.scene.DEFAULT_RECEPTACLES`; graspable
    unless it is in :data:`NOT_GRASPABLE`."""
    c = category.strip().lower()
    return c not in NOT_GRASPABLE, c in DEFAULT_RECEPTACLES


# ----------------------------------------------------------------------------------------
# Colour naming
# ----------------------------------------------------------------------------------------

#: Hue bins (degrees, [lo, hi)) of the chromatic colour names; red wraps around 0.
HUE_BINS: tuple[tuple[str, float, float], ...] = (
    ("red", 345.0, 360.0), ("red", 0.0, 12.0), ("orange", 12.0, 40.0), ("yellow", 40.0, 70.0),
    ("green", 70.0, 165.0), ("blue", 165.0, 255.0), ("purple", 255.0, 295.0), ("pink", 295.0, 345.0),
)


def rgb_to_hsv(rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(N, 3) uint8 or [0, 1] float RGB -> hue in degrees [0, 360), saturation and value in [0, 1]."""
    x = np.asarray(rgb, dtype=np.float64)
    if x.size and x.max() > 1.0:
        x = x / 255.0
    mx, mn = x.max(axis=1), x.min(axis=1)
    delta = mx - mn
    s = np.where(mx > 0, delta / np.where(mx > 0, mx, 1), 0.0)
    r, g, b = x[:, 0], x[:, 1], x[:, 2]
    safe = np.where(delta > 0, delta, 1.0)
    h = np.where(mx == r, ((g - b) / safe) % 6.0,
                 np.where(mx == g, (b - r) / safe + 2.0, (r - g) / safe + 4.0)) * 60.0
    h = np.where(delta > 0, h, 0.0) % 360.0
    return h, s, mx


def _achromatic_name(v: np.ndarray, *, white_value: float, silver_value: float, black_value: float) -> str:
    v75, v50 = float(np.percentile(v, 75)), float(np.median(v))
    if v75 >= white_value:
        return "white"
    if v50 >= silver_value:
        return "silver"
    return "gray" if v75 >= black_value else "black"


def _chromatic_name(hue: str, s: np.ndarray, v: np.ndarray, *, pastel_saturation: float,
                    brown_saturation: float, brown_value: float) -> str:
    s50, v75 = float(np.median(s)), float(np.percentile(v, 75))
    if hue in ("red", "orange", "yellow"):
        if s50 < pastel_saturation and v75 >= 0.7:
            return "pink" if hue == "red" else "beige"
        if hue in ("red", "orange") and (s50 < brown_saturation or v75 < brown_value):
            return "brown"
    return hue


def name_color(pixels: np.ndarray, *, achromatic_saturation: float = 0.22, dark_value: float = 0.15,
               white_value: float = 0.72, silver_value: float = 0.52, black_value: float = 0.28,
               pastel_saturation: float = 0.5, brown_saturation: float = 0.8, brown_value: float = 0.4,
               min_fraction: float = 0.1, two_tone: bool = True, two_tone_fraction: float = 0.25,
               two_tone_total: float = 0.8) -> str | None:
    """Name the colour of an object's mask pixels (N, 3), or None if there are none.

    Diffuse shading scales a surface's RGB, which keeps its hue and saturation and changes
    only its value, so the rules lean on hue and saturation and use value only where they
    must. Each pixel is *dark* if ``v < dark_value`` (shadow), *achromatic* if
    ``s < achromatic_saturation``, otherwise binned by hue (:data:`HUE_BINS`). More than
    60 % dark pixels -> ``black``; otherwise dark pixels are ignored. Clusters are then
    named from their median saturation ``s50``, median value ``v50`` and 75th-percentile
    value ``v75`` (the lit side):

    - achromatic: ``white`` if ``v75 >= white_value``, ``silver`` if ``v50 >= silver_value``,
      ``gray`` if ``v75 >= black_value``, else ``black``;
    - red / orange / yellow hue: pastel (``s50 < pastel_saturation`` and ``v75 >= 0.7``) ->
      ``pink`` (red hue) or ``beige``; red or orange with ``s50 < brown_saturation`` or
      ``v75 < brown_value`` -> ``brown`` (brown is a desaturated or dark orange);
    - other hues keep their bin name.

    The value thresholds are calibrated on the simulator's lighting (the world's two
    overhead lights: a white cylinder's lit side reads v ~ 0.75, a silver one ~ 0.64, a
    grey one's median ~ 0.45); pass others for other lighting. Clusters under
    ``min_fraction`` of the pixels are dropped. The largest names the
    object; with ``two_tone``, if the second holds at least ``two_tone_fraction`` and the
    two together ``two_tone_total``, the name is ``"<first> and <second>"``.
    """
    px = np.asarray(pixels).reshape(-1, 3)
    if px.shape[0] == 0:
        return None
    h, s, v = rgb_to_hsv(px)
    dark = v < dark_value
    if dark.mean() > 0.6:
        return "black"
    keep = ~dark
    h, s, v = h[keep], s[keep], v[keep]
    achrom = s < achromatic_saturation
    counts: dict[str, int] = {}
    if achrom.any():
        name = _achromatic_name(v[achrom], white_value=white_value, silver_value=silver_value,
                                black_value=black_value)
        counts[name] = int(achrom.sum())
    for hue, lo, hi in HUE_BINS:
        sel = (~achrom) & (h >= lo) & (h < hi)
        if not sel.any():
            continue
        counts.setdefault(hue, 0)
        counts[hue] += int(sel.sum())
    named: dict[str, int] = {}
    for hue, cnt in counts.items():
        if hue in ("white", "silver", "gray", "black"):
            named[hue] = named.get(hue, 0) + cnt
            continue
        sel = (~achrom) & _in_bin(h, hue)
        name = _chromatic_name(hue, s[sel], v[sel], pastel_saturation=pastel_saturation,
                               brown_saturation=brown_saturation, brown_value=brown_value)
        named[name] = named.get(name, 0) + cnt
    total = max(1, len(h))
    ranked = sorted(((cnt / total, name) for name, cnt in named.items()), key=lambda t: (-t[0], t[1]))
    ranked = [r for r in ranked if r[0] >= min_fraction]
    if not ranked:
        return None
    if two_tone and len(ranked) > 1:
        (f1, c1), (f2, c2) = ranked[0], ranked[1]
        if f2 >= two_tone_fraction and f1 + f2 >= two_tone_total:
            return f"{c1} and {c2}"
    return ranked[0][1]


def _in_bin(h: np.ndarray, hue: str) -> np.ndarray:
    sel = np.zeros(len(h), dtype=bool)
    for name, lo, hi in HUE_BINS:
        if name == hue:
            sel |= (h >= lo) & (h < hi)
    return sel


# ----------------------------------------------------------------------------------------
# Detection
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Candidate:
    """What the detector sees of one object (fused over views): true id and category,
    true visibility in [0, 1], largest single-view mask area in pixels, and the colour
    name measured from its pixels (None if unknown)."""

    instance_id: str
    category: str
    visibility: float
    pixels: int
    color: str | None = None


@dataclass(frozen=True)
class Detection:
    """The detector's report on one object. ``label`` may differ from ``category`` (the
    truth) when ``confused``; ``color`` None means the attribute is unknown."""

    instance_id: str
    label: str
    category: str
    score: float
    visibility: float
    color: str | None
    confused: bool = False


def object_rng(seed: int | Sequence[int], instance_id: str) -> np.random.Generator:
    """Generator for one object's draws: seeded by (seed..., crc32(instance_id))."""
    base = [int(seed)] if isinstance(seed, (int, np.integer)) else [int(s) for s in seed]
    return np.random.default_rng(base + [zlib.crc32(instance_id.encode("utf-8"))])


def detect(candidates: Sequence[Candidate], noise: NoiseConfig, seed: int | Sequence[int]) -> list[Detection]:
    """Apply the noise model to candidates; returns detections (missed ones left out).

    Each candidate draws a fixed set of random numbers from :func:`object_rng` (so the
    result for one object depends only on the seed, its id and its own evidence).
    """
    out = []
    for c in candidates:
        rng = object_rng(seed, c.instance_id)
        u_miss, u_conf, u_pick, u_color = rng.random(4)
        n_score, n_vis = rng.standard_normal(2)
        if c.pixels < noise.min_pixels:
            continue
        p_miss = (noise.occluded_miss_probability if c.visibility < noise.occluded_visibility
                  else noise.miss_probability)
        if u_miss < p_miss:
            continue
        label, confused = c.category, False
        alikes = noise.look_alikes(c.category)
        if alikes and u_conf < noise.confusion_probability:
            label = alikes[min(int(u_pick * len(alikes)), len(alikes) - 1)]
            confused = True
        score = (noise.score_max * min(1.0, c.visibility / noise.full_score_visibility)
                 * min(1.0, c.pixels / max(1, noise.full_score_pixels)))
        if confused:
            score *= noise.confusion_score_factor
        score = float(np.clip(score + noise.score_sigma * n_score, 0.0, 1.0))
        vis = float(np.clip(c.visibility + noise.visibility_sigma * n_vis, 0.0, 1.0))
        color = None if u_color < noise.color_dropout else c.color
        out.append(Detection(c.instance_id, label, c.category, score, vis, color, confused))
    return out

"""Object catalogue of the simulated tabletop: produce and tableware from MuJoCo primitives.

Every category is a recognisable shape built from capsules, ellipsoids, cylinders, spheres
and boxes, described as :class:`Part` values in the object's own frame. The object frame
is centred on the object's bounding box: ``size = (sx, sy, sz)`` are the box's full
extents, so an upright object resting on the table has its centre at
``z = TABLE_TOP_Z + sz / 2`` and its lowest geom point at ``-sz / 2``. Receptacles (bowl,
cup, mug, container, plate) are open: a base plus a ring of wall geoms, so other objects
can be put inside.

The catalogue is data: :data:`CATEGORIES` maps a catalogue name (``"bell_pepper"``) to a
frozen :class:`Category`. A category's ``label`` is the canonical name of the shared
lexicon (``refguard/data/lexicon.json``) that a perfect detector would report
(``bell_pepper`` -> ``"pepper"``); object ids are built from the catalogue name
(``bell_pepper_1``).

Nothing here imports MuJoCo; :mod:`refguard.sim.world` turns parts into geoms.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Mapping

import numpy as np

from ..errors import SceneError
from .types import TABLE_TOP_Z, ObjectSpec

#: Gripper stroke (full jaw opening, m) and the clearance a grasp needs on top of the
#: object's width (documented default of :func:`fits_gripper`).
GRIPPER_STROKE = 0.085
GRASP_CLEARANCE = 0.007

RGBA = tuple[float, float, float, float]

#: Named colours (linear RGBA as rendered). Colour names follow the shared lexicon.
COLORS: Mapping[str, RGBA] = {
    "red": (0.80, 0.07, 0.05, 1.0),
    "green": (0.22, 0.55, 0.14, 1.0),
    "dark green": (0.10, 0.32, 0.10, 1.0),
    "yellow": (0.96, 0.80, 0.10, 1.0),
    "orange": (0.96, 0.48, 0.06, 1.0),
    "purple": (0.30, 0.09, 0.36, 1.0),
    "brown": (0.55, 0.37, 0.20, 1.0),
    "beige": (0.86, 0.78, 0.62, 1.0),
    "white": (0.93, 0.93, 0.91, 1.0),
    "black": (0.08, 0.08, 0.09, 1.0),
    "blue": (0.14, 0.30, 0.78, 1.0),
    "silver": (0.74, 0.75, 0.78, 1.0),
    "pink": (0.96, 0.62, 0.58, 1.0),
    "gray": (0.50, 0.50, 0.52, 1.0),
}

_STEM: RGBA = (0.30, 0.45, 0.12, 1.0)
_LEAF: RGBA = (0.20, 0.50, 0.12, 1.0)
_WOOD: RGBA = (0.40, 0.26, 0.12, 1.0)
_TIP: RGBA = (0.25, 0.20, 0.10, 1.0)

KINDS = ("produce", "tableware")
PART_KINDS = ("box", "sphere", "capsule", "cylinder", "ellipsoid")


@dataclass(frozen=True)
class Part:
    """One primitive geom in the object frame.

    ``size`` follows MuJoCo: box half-extents (3), sphere radius (1), capsule and cylinder
    (radius, half-length along the local z axis), ellipsoid radii (3). ``quat`` is
    (w, x, y, z). ``rgba`` None means "the object's colour". ``volume_weight`` scales the
    part's share of the object's mass (mass_i = m * w_i V_i / sum_j w_j V_j).
    """

    kind: str
    size: tuple[float, ...]
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    rgba: RGBA | None = None
    volume_weight: float = 1.0

    def volume(self) -> float:
        """Geometric volume: box 8 hx hy hz; sphere 4/3 pi r^3; capsule pi r^2 (2 h + 4/3 r);
        cylinder 2 pi r^2 h; ellipsoid 4/3 pi a b c."""
        s = self.size
        if self.kind == "box":
            return 8.0 * s[0] * s[1] * s[2]
        if self.kind == "sphere":
            return 4.0 / 3.0 * math.pi * s[0] ** 3
        if self.kind == "capsule":
            return math.pi * s[0] ** 2 * (2.0 * s[1] + 4.0 / 3.0 * s[0])
        if self.kind == "cylinder":
            return 2.0 * math.pi * s[0] ** 2 * s[1]
        return 4.0 / 3.0 * math.pi * s[0] * s[1] * s[2]

    def half_extent(self) -> np.ndarray:
        """Half-extents (x, y, z) of the part's axis-aligned bounding box in the object
        frame, about ``pos``. With R the part's rotation and a = R e_z:
        box sum_j |R_ij| h_j; capsule |a_i| h + r; cylinder |a_i| h + r sqrt(1 - a_i^2);
        ellipsoid sqrt(sum_j (R_ij r_j)^2); sphere r."""
        R = quat_to_matrix(self.quat)
        s = self.size
        if self.kind == "box":
            return np.abs(R) @ np.asarray(s[:3])
        if self.kind == "sphere":
            return np.full(3, s[0])
        a = R[:, 2]
        if self.kind == "capsule":
            return np.abs(a) * s[1] + s[0]
        if self.kind == "cylinder":
            return np.abs(a) * s[1] + s[0] * np.sqrt(np.clip(1.0 - a ** 2, 0.0, 1.0))
        return np.sqrt((R * np.asarray(s[:3])) ** 2 @ np.ones(3))


@dataclass(frozen=True)
class LocalGrasp:
    """A top-down grasp in the object frame: close the jaws along the horizontal direction
    at angle ``closing_yaw`` (object frame, radians from the object's x axis) centred at
    ``point`` (x, y); ``width`` is the object's extent between the jaws there."""

    point: tuple[float, float]
    closing_yaw: float
    width: float


@dataclass(frozen=True)
class Category:
    """A catalogue category.

    ``size`` is the nominal full box extent (x, y, z), x the long axis; ``colors`` the
    colour names instances may take (the first is the default); ``mass`` in kg;
    ``label`` the detector label (lexicon canonical name).
    """

    name: str
    label: str
    kind: str
    size: tuple[float, float, float]
    colors: tuple[str, ...]
    mass: float
    graspable: bool
    receptacle: bool

    @property
    def default_color(self) -> str:
        return self.colors[0]


# ----------------------------------------------------------------------------------------
# Small geometry helpers (pure)
# ----------------------------------------------------------------------------------------

def quat_to_matrix(q) -> np.ndarray:
    """Rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = (float(v) for v in q)
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def quat_from_axis_angle(axis, angle: float) -> tuple[float, float, float, float]:
    """q = (cos(angle/2), sin(angle/2) * axis / |axis|)."""
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    s = math.sin(angle / 2.0)
    return (math.cos(angle / 2.0), float(a[0] * s), float(a[1] * s), float(a[2] * s))


def quat_multiply(p, q) -> tuple[float, float, float, float]:
    """Hamilton product p * q (apply q first, then p)."""
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def quat_from_z_to(direction) -> tuple[float, float, float, float]:
    """Rotation taking the local z axis onto ``direction`` (shortest arc)."""
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(z, d))
    if c > 1.0 - 1e-12:
        return (1.0, 0.0, 0.0, 0.0)
    if c < -1.0 + 1e-12:
        return (0.0, 1.0, 0.0, 0.0)
    axis = np.cross(z, d)
    return quat_from_axis_angle(axis, math.acos(c))


def segment(kind: str, radius: float, p0, p1, rgba: RGBA | None = None, *,
            volume_weight: float = 1.0) -> Part:
    """A capsule or cylinder whose axis runs from ``p0`` to ``p1`` (MuJoCo ``fromto``)."""
    p0, p1 = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)
    d = p1 - p0
    half = float(np.linalg.norm(d)) / 2.0
    return Part(kind, (radius, half), tuple((p0 + p1) / 2.0), quat_from_z_to(d), rgba,
                volume_weight)


def parts_extent(parts) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) corners of the axis-aligned box bounding all parts (object frame)."""
    lo = np.full(3, np.inf)
    hi = np.full(3, -np.inf)
    for p in parts:
        h = p.half_extent()
        c = np.asarray(p.pos)
        lo = np.minimum(lo, c - h)
        hi = np.maximum(hi, c + h)
    return lo, hi


def _ring(n: int, radius_bottom: float, radius_top: float, z_bottom: float, z_top: float,
          thickness: float, *, rgba: RGBA | None = None) -> list[Part]:
    """A wall of ``n`` boxes around the z axis whose mid-surface runs from
    (radius_bottom, z_bottom) to (radius_top, z_top): a cylinder (equal radii) or a flared
    bowl wall. Each panel is wide enough to close the polygon (2 r tan(pi / n))."""
    parts = []
    dr, dz = radius_top - radius_bottom, z_top - z_bottom
    length = math.hypot(dr, dz)
    tilt = math.atan2(dr, dz)  # lean outwards from vertical
    r_mid = (radius_bottom + radius_top) / 2.0
    half_w = max(radius_bottom, radius_top) * math.tan(math.pi / n) + thickness / 2.0
    for i in range(n):
        a = 2.0 * math.pi * i / n
        # panel frame: x radial, y tangential, z along the wall; yaw by a, then tilt about y
        q = quat_multiply(quat_from_axis_angle((0, 0, 1), a), quat_from_axis_angle((0, 1, 0), tilt))
        parts.append(Part("box", (thickness / 2.0, half_w, length / 2.0),
                          (r_mid * math.cos(a), r_mid * math.sin(a), (z_bottom + z_top) / 2.0), q, rgba))
    return parts


# ----------------------------------------------------------------------------------------
# Shape builders: size (full extents) and main colour -> parts in the object frame
# ----------------------------------------------------------------------------------------

def _banana(size, rgba):
    """Four capsules along a parabolic arc in the xy plane: the arc's ends at y = -s/2,
    its middle at y = +s/2 with sagitta s = sy - sz; radius sz / 2 (thinner at the ends)."""
    hx, hy, hz = (v / 2 for v in size)
    r = hz
    sag = max(size[1] - size[2], 0.0)
    ts = np.linspace(-1.0, 1.0, 5)
    pts = [np.array([t * (hx - r), sag * (1.0 - t * t) - sag / 2.0, 0.0]) for t in ts]
    parts = []
    for i in range(4):
        rr = r if i in (1, 2) else r * 0.85
        p0, p1 = pts[i].copy(), pts[i + 1].copy()
        p0[2] = p1[2] = -hz + rr  # every segment rests on the table
        parts.append(segment("capsule", rr, p0, p1))
    tip = pts[0] + np.array([0.006, 0.0, 0.0])
    tip[2] = -hz + 0.006
    parts.append(Part("sphere", (0.006,), tuple(tip), rgba=_TIP, volume_weight=0.0))
    return parts


def _ellipsoid_body(size, rgba, *, top_clearance: float = 0.0, x_shift: float = 0.0,
                    x_shrink: float = 0.0):
    hx, hy, hz = (v / 2 for v in size)
    rz = hz - top_clearance / 2.0
    return Part("ellipsoid", (hx - x_shrink, hy, rz), (x_shift, 0.0, -hz + rz), (1, 0, 0, 0), None)


def _carrot(size, rgba):
    """Orange ellipsoid root along x with a bunch of leaf capsules at the +x end."""
    hx, hy, hz = (v / 2 for v in size)
    leaf = 0.22 * size[0]
    body = Part("ellipsoid", (hx - leaf / 2, hy, hz), (-leaf / 2, 0.0, 0.0))
    x0 = hx - leaf - 0.004
    # light leaves, kept 6 mm off the table: the root's centre stays the centre of mass, so
    # the ellipsoid rests exactly on its lowest point
    leaves = [segment("capsule", 0.004, (x0, 0.0, 0.0), (hx - 0.004, dy, -hz + 0.004 + dz), _LEAF,
                      volume_weight=0.02)
              for dy, dz in ((0.0, 0.012), (0.008, 0.006), (-0.008, 0.006))]
    return [body, *leaves]


def _stemmed(size, rgba, *, stem_color=_STEM, stem_h_frac=0.14, stem_r=0.005):
    """Round produce (pepper, apple, tomato, ...): ellipsoid body with a short stem on top."""
    hx, hy, hz = (v / 2 for v in size)
    stem_h = stem_h_frac * size[2]
    body = _ellipsoid_body(size, rgba, top_clearance=stem_h)
    top = body.pos[2] + body.size[2]
    stem = segment("cylinder", stem_r, (0, 0, top - stem_h), (0, 0, hz), stem_color, volume_weight=0.2)
    return [body, stem]


def _bell_pepper(size, rgba):
    """Ellipsoid body, green calyx disc and stem on top."""
    hx, hy, hz = (v / 2 for v in size)
    parts = _stemmed(size, rgba, stem_h_frac=0.18, stem_r=0.006)
    body = parts[0]
    top = body.pos[2] + body.size[2]
    calyx = Part("cylinder", (0.35 * hx, 0.003), (0.0, 0.0, top - 0.006), rgba=_STEM, volume_weight=0.2)
    return [*parts, calyx]


def _lemon(size, rgba):
    """Ellipsoid along x with a small nub at each end."""
    hx, hy, hz = (v / 2 for v in size)
    nub = 0.006
    body = Part("ellipsoid", (hx - nub, hy, hz), (0.0, 0.0, 0.0))
    nubs = [Part("sphere", (nub,), (s * (hx - nub), 0.0, 0.0), volume_weight=0.5) for s in (-1, 1)]
    return [body, *nubs]


def _round(size, rgba):
    """Plain squashed ellipsoid (orange, lime, potato)."""
    return [_ellipsoid_body(size, rgba)]


def _eggplant(size, rgba):
    """Purple ellipsoid along x, green calyx and stem at the +x end."""
    hx, hy, hz = (v / 2 for v in size)
    stem = 0.2 * size[0]
    body = Part("ellipsoid", (hx - stem / 2, hy, hz), (-stem / 2, 0.0, 0.0))
    cap_x = hx - stem
    # light calyx and stalk: the body's centre stays the centre of mass (rests without rocking)
    calyx = segment("cylinder", 0.55 * hz, (cap_x - 0.01, 0, 0), (cap_x + 0.006, 0, 0), _STEM,
                    volume_weight=0.02)
    stalk = segment("capsule", 0.006, (cap_x + 0.006, 0, 0), (hx - 0.006, 0, 0), _STEM, volume_weight=0.02)
    return [body, calyx, stalk]


def _corn(size, rgba):
    """Yellow ellipsoid cob along x wrapped in two green husk leaves at the -x end."""
    hx, hy, hz = (v / 2 for v in size)
    cob = Part("ellipsoid", (hx * 0.85, hy * 0.9, hz), (hx * 0.15, 0.0, 0.0))
    husks = [Part("ellipsoid", (hx * 0.45, hy * 0.5, hz * 0.6), (-hx * 0.55, s * hy * 0.45, -hz * 0.4),
                  rgba=_LEAF, volume_weight=0.3) for s in (-1, 1)]
    return [cob, *husks]


def _tomato(size, rgba):
    """Squashed ellipsoid with a flat green calyx and a short stem."""
    hx, hy, hz = (v / 2 for v in size)
    parts = _stemmed(size, rgba, stem_h_frac=0.16, stem_r=0.004)
    body = parts[0]
    top = body.pos[2] + body.size[2]
    calyx = Part("cylinder", (0.4 * hx, 0.002), (0.0, 0.0, top - 0.004), rgba=_STEM, volume_weight=0.1)
    return [*parts, calyx]


def _cucumber(size, rgba):
    """Long dark ellipsoid with a pale tip at each end."""
    hx, hy, hz = (v / 2 for v in size)
    body = Part("ellipsoid", (hx, hy, hz), (0.0, 0.0, 0.0))
    tips = [Part("sphere", (0.006,), (s * (hx - 0.007), 0.0, 0.0), rgba=_STEM, volume_weight=0.0)
            for s in (-1, 1)]
    return [body, *tips]


def _onion(size, rgba):
    """Ellipsoid bulb with a dry pointed tip on top."""
    hx, hy, hz = (v / 2 for v in size)
    tip_h = 0.18 * size[2]
    body = _ellipsoid_body(size, rgba, top_clearance=tip_h)
    top = body.pos[2] + body.size[2]
    tip = segment("capsule", 0.005, (0, 0, top - 0.006), (0, 0, hz - 0.005), _TIP, volume_weight=0.2)
    return [body, tip]


def _mushroom(size, rgba):
    """Beige cylinder stalk under a squashed ellipsoid cap."""
    hx, hy, hz = (v / 2 for v in size)
    cap_h = 0.5 * size[2]
    stalk_r = 0.32 * min(hx, hy)
    stalk = Part("cylinder", (stalk_r, (size[2] - cap_h * 0.5) / 2), (0, 0, -hz + (size[2] - cap_h * 0.5) / 2),
                 rgba=COLORS["beige"])
    cap = Part("ellipsoid", (hx, hy, cap_h / 2), (0, 0, hz - cap_h / 2))
    return [stalk, cap]


def _bowl(size, rgba):
    """Open bowl: a disc base and a flared ring of 16 wall panels (thickness 6 mm)."""
    hx, hy, hz = (v / 2 for v in size)
    r_top = min(hx, hy)
    t = 0.006
    base_r = 0.55 * r_top
    base_t = 0.006
    base = Part("cylinder", (base_r, base_t / 2), (0, 0, -hz + base_t / 2))
    wall = _ring(16, base_r - 0.002, r_top - t / 2 - 0.001, -hz + t * 0.7, hz - 0.0025, t)
    return [base, *wall]


def _plate(size, rgba):
    """Flat disc with a low flared rim (20 panels)."""
    hx, hy, hz = (v / 2 for v in size)
    r = min(hx, hy)
    disc_t = 0.6 * size[2]
    disc = Part("cylinder", (r * 0.8, disc_t / 2), (0, 0, -hz + disc_t / 2))
    rim = _ring(20, r * 0.78, r - 0.003, -hz + 0.004, hz - 0.0025, 0.005)
    return [disc, *rim]


def _cup(size, rgba):
    """Open cylindrical cup: disc base and 14 straight wall panels (4 mm walls)."""
    hx, hy, hz = (v / 2 for v in size)
    r = min(hx, hy)
    t = 0.004
    base = Part("cylinder", (r - t, 0.003), (0, 0, -hz + 0.003))
    # the walls stand on the base (1.5 mm up) so only the base touches the table
    wall = _ring(14, r - t / 2 - 0.001, r - t / 2 - 0.001, -hz + 0.0015, hz, t)
    return [base, *wall]


def _mug(size, rgba):
    """A cup (diameter sy) at -x with a handle of three capsules on its +x side."""
    hx, hy, hz = (v / 2 for v in size)
    d = size[1]
    cx = -hx + d / 2
    body = [Part(p.kind, p.size, (p.pos[0] + cx, p.pos[1], p.pos[2]), p.quat, p.rgba, p.volume_weight)
            for p in _cup((d, d, size[2]), rgba)]
    hr = 0.006
    x_in, x_out = cx + d / 2 - 0.002, hx - hr
    z_lo, z_hi = -hz + 0.25 * size[2], hz - 0.2 * size[2]
    handle = [segment("capsule", hr, (x_in, 0, z_hi), (x_out, 0, z_hi), volume_weight=0.5),
              segment("capsule", hr, (x_out, 0, z_hi), (x_out, 0, z_lo), volume_weight=0.5),
              segment("capsule", hr, (x_out, 0, z_lo), (x_in, 0, z_lo), volume_weight=0.5)]
    return [*body, *handle]


def _container(size, rgba):
    """Open rectangular box: a floor slab and four walls (5 mm)."""
    hx, hy, hz = (v / 2 for v in size)
    t = 0.005
    floor = Part("box", (hx, hy, t / 2), (0, 0, -hz + t / 2))
    # walls stand on the floor slab so only the slab touches the table
    wh = hz - t / 2
    walls = [Part("box", (t / 2, hy, wh), (s * (hx - t / 2), 0, t / 2)) for s in (-1, 1)]
    walls += [Part("box", (hx - t, t / 2, wh), (0, s * (hy - t / 2), t / 2)) for s in (-1, 1)]
    return [floor, *walls]


def _can(size, rgba):
    """Closed cylinder with a silver lid and foot."""
    hx, hy, hz = (v / 2 for v in size)
    r = min(hx, hy)
    body = Part("cylinder", (r, hz - 0.004), (0, 0, 0))
    lid = Part("cylinder", (r * 0.92, 0.002), (0, 0, hz - 0.002), rgba=COLORS["silver"])
    foot = Part("cylinder", (r * 0.92, 0.002), (0, 0, -hz + 0.002), rgba=COLORS["silver"])
    return [body, lid, foot]


def _sponge(size, rgba):
    """A box with a darker scouring layer on top."""
    hx, hy, hz = (v / 2 for v in size)
    pad_t = 0.25 * size[2]
    foam = Part("box", (hx, hy, hz - pad_t / 2), (0, 0, -pad_t / 2))
    scour = Part("box", (hx, hy, pad_t / 2), (0, 0, hz - pad_t / 2), rgba=COLORS["dark green"])
    return [foam, scour]


_BUILDERS: Mapping[str, Callable] = {
    "banana": _banana, "carrot": _carrot, "bell_pepper": _bell_pepper, "lemon": _lemon,
    "lime": _round, "eggplant": _eggplant, "apple": _stemmed, "orange": _round,
    "potato": _round, "corn": _corn, "tomato": _tomato, "cucumber": _cucumber,
    "peach": _stemmed, "onion": _onion, "mushroom": _mushroom,
    "bowl": _bowl, "plate": _plate, "cup": _cup, "mug": _mug, "container": _container,
    "can": _can, "sponge": _sponge,
}

#: Shape names a :class:`ObjectSpec` may use.
SHAPES = tuple(_BUILDERS)

#: Shapes whose footprint is (close to) a disc: their footprint rectangle does not turn
#: with yaw (the axis-aligned square bounding the disc is the same at every yaw).
ROUND_SHAPES = frozenset({"bell_pepper", "apple", "orange", "tomato", "peach", "onion", "mushroom",
                          "bowl", "plate", "cup", "can"})
#: Elongated categories whose footprint is centrally symmetric (a plain ellipsoid, one with
#: the same tip or nub at both ends): the sim perception completes their hidden far side by
#: mirroring the seen half (:func:`refguard.sim.perception.complete_symmetric_box`).
SYMMETRIC_SHAPES = frozenset({"lemon", "lime", "potato"})


def _cat(name, label, kind, size, colors, mass, *, graspable=True, receptacle=False):
    return Category(name, label, kind, size, tuple(colors), mass, graspable, receptacle)


CATEGORIES: Mapping[str, Category] = {c.name: c for c in (
    _cat("banana", "banana", "produce", (0.19, 0.06, 0.036), ("yellow",), 0.12),
    _cat("carrot", "carrot", "produce", (0.17, 0.034, 0.03), ("orange",), 0.07),
    _cat("bell_pepper", "pepper", "produce", (0.07, 0.07, 0.078), ("red", "green", "yellow"), 0.16),
    _cat("lemon", "lemon", "produce", (0.074, 0.054, 0.048), ("yellow",), 0.10),
    _cat("lime", "lime", "produce", (0.054, 0.048, 0.045), ("green",), 0.07),
    _cat("eggplant", "eggplant", "produce", (0.19, 0.066, 0.06), ("purple",), 0.25),
    _cat("apple", "apple", "produce", (0.07, 0.07, 0.072), ("red", "green"), 0.18),
    _cat("orange", "orange", "produce", (0.072, 0.072, 0.066), ("orange",), 0.19),
    _cat("potato", "potato", "produce", (0.095, 0.062, 0.05), ("brown",), 0.20),
    _cat("corn", "corn", "produce", (0.19, 0.05, 0.046), ("yellow",), 0.24),
    _cat("tomato", "tomato", "produce", (0.062, 0.062, 0.052), ("red",), 0.11),
    _cat("cucumber", "cucumber", "produce", (0.2, 0.044, 0.04), ("dark green",), 0.20),
    _cat("peach", "peach", "produce", (0.066, 0.066, 0.064), ("pink",), 0.15),
    _cat("onion", "onion", "produce", (0.07, 0.07, 0.072), ("brown", "purple", "white"), 0.15),
    _cat("mushroom", "mushroom", "produce", (0.05, 0.05, 0.045), ("brown", "white"), 0.03),
    _cat("bowl", "bowl", "tableware", (0.16, 0.16, 0.065), ("white", "black", "blue", "red", "green"), 0.30,
         graspable=False, receptacle=True),
    _cat("plate", "plate", "tableware", (0.21, 0.21, 0.018), ("white", "blue", "black"), 0.35,
         graspable=False, receptacle=True),
    _cat("cup", "cup", "tableware", (0.068, 0.068, 0.09), ("white", "red", "blue", "green"), 0.12,
         receptacle=True),
    _cat("mug", "mug", "tableware", (0.098, 0.072, 0.088), ("white", "black", "blue", "red"), 0.25,
         receptacle=True),
    _cat("container", "container", "tableware", (0.21, 0.14, 0.065), ("blue", "white", "gray"), 0.20,
         graspable=False, receptacle=True),
    _cat("can", "can", "tableware", (0.066, 0.066, 0.12), ("red", "silver", "blue", "green"), 0.30),
    _cat("sponge", "sponge", "tableware", (0.09, 0.06, 0.03), ("yellow", "blue", "pink"), 0.02),
)}


def category(name: str) -> Category:
    """Look up a catalogue category; unknown names raise :class:`SceneError`."""
    try:
        return CATEGORIES[name]
    except KeyError:
        raise SceneError("category", f"unknown category {name!r}; known: {', '.join(sorted(CATEGORIES))}") from None


def color_rgba(name: str) -> RGBA:
    """RGBA of a named colour; unknown names raise :class:`SceneError`."""
    try:
        return COLORS[name]
    except KeyError:
        raise SceneError("color", f"unknown colour {name!r}; known: {', '.join(sorted(COLORS))}") from None


def make_spec(category_name: str, object_id: str, xy, *, yaw: float = 0.0, color: str | None = None,
              scale: float = 1.0, z: float | None = None) -> ObjectSpec:
    """An :class:`ObjectSpec` of a catalogue category resting upright on the table at
    ``xy`` (centre z = TABLE_TOP_Z + sz / 2 unless ``z`` is given). ``scale`` multiplies
    the nominal size (mass scales with scale^3)."""
    cat = category(category_name)
    color = cat.default_color if color is None else color
    if color not in cat.colors and color not in COLORS:
        raise SceneError("color", f"unknown colour {color!r} for {category_name}")
    if not (0.5 <= scale <= 2.0):
        raise SceneError("scale", f"must be in [0.5, 2], got {scale:g}")
    sx, sy, sz = (float(v) * scale for v in cat.size)
    size = (sx, sy, sz)
    zc = TABLE_TOP_Z + size[2] / 2.0 if z is None else float(z)
    return ObjectSpec(id=object_id, category=cat.name, shape=cat.name, size=size,
                      position=(float(xy[0]), float(xy[1]), zc), yaw=float(yaw), color=color,
                      rgba=color_rgba(color), mass=cat.mass * scale ** 3,
                      graspable=cat.graspable and fits_gripper(min(size[0], size[1])),
                      receptacle=cat.receptacle)


def object_parts(spec: ObjectSpec) -> tuple[Part, ...]:
    """The parts of a spec's shape at its size; parts with no colour take ``spec.rgba``."""
    if spec.shape not in _BUILDERS:
        raise SceneError("shape", f"unknown shape {spec.shape!r}; known: {', '.join(SHAPES)}")
    parts = _BUILDERS[spec.shape](spec.size, spec.rgba)
    return tuple(p if p.rgba is not None else Part(p.kind, p.size, p.pos, p.quat, spec.rgba, p.volume_weight)
                 for p in parts)


def part_masses(parts, total_mass: float) -> np.ndarray:
    """Mass of each part: m_i = M w_i V_i / sum_j w_j V_j (parts with weight 0 get a token
    1e-4 of M so every geom has positive mass)."""
    v = np.array([p.volume() * p.volume_weight for p in parts])
    if v.sum() <= 0:
        return np.full(len(parts), total_mass / len(parts))
    m = total_mass * v / v.sum()
    return np.where(m > 0, m, total_mass * 1e-4)


def fits_gripper(width: float, *, stroke: float = GRIPPER_STROKE, clearance: float = GRASP_CLEARANCE) -> bool:
    """True when an object ``width`` wide fits between the open jaws: width + clearance <= stroke."""
    return width + clearance <= stroke


def local_grasps(spec: ObjectSpec) -> tuple[LocalGrasp, ...]:
    """Top-down grasps in the object frame, narrowest first.

    Default: close across the narrow horizontal axis at the centre (and across the other
    axis as well when the two are within 15 % of each other). A banana is grasped at the
    middle of its arc (y = +(sy - sz) / 2) across its thickness sz; a mug across its body
    (diameter sy) at the body's centre, away from the handle.
    """
    sx, sy, sz = spec.size
    if spec.shape == "banana":
        return (LocalGrasp((0.0, max(sy - sz, 0.0) / 2.0), math.pi / 2, sz),)
    if spec.shape == "mug":
        return (LocalGrasp((-sx / 2 + sy / 2, 0.0), math.pi / 2, sy),)
    out = [LocalGrasp((0.0, 0.0), math.pi / 2, sy), LocalGrasp((0.0, 0.0), 0.0, sx)]
    out.sort(key=lambda g: g.width)
    if out[1].width > 1.15 * out[0].width:
        out = out[:1]
    return tuple(out)


@dataclass(frozen=True)
class Interior:
    """The usable inside of a receptacle in its own frame: opening centre (x, y), full
    opening (x, y), floor height above the box bottom and rim height above the bottom."""

    center: tuple[float, float]
    opening: tuple[float, float]
    floor: float
    rim: float


def receptacle_interior(spec: ObjectSpec) -> Interior | None:
    """Inside of a receptacle (see :class:`Interior`), or None for a non-receptacle."""
    if not spec.receptacle:
        return None
    sx, sy, sz = spec.size
    if spec.shape == "bowl":
        d = min(sx, sy) - 0.024
        return Interior((0.0, 0.0), (d, d), 0.006, sz)
    if spec.shape == "plate":
        d = min(sx, sy) * 0.78
        return Interior((0.0, 0.0), (d, d), 0.6 * sz, sz)
    if spec.shape == "cup":
        d = min(sx, sy) - 0.01
        return Interior((0.0, 0.0), (d, d), 0.006, sz)
    if spec.shape == "mug":
        d = sy - 0.01
        return Interior((-sx / 2 + sy / 2, 0.0), (d, d), 0.006, sz)
    if spec.shape == "container":
        return Interior((0.0, 0.0), (sx - 0.01, sy - 0.01), 0.005, sz)
    return Interior((0.0, 0.0), (sx, sy), sz, sz)


def scene_label(category_name: str) -> str:
    """Detector label of a catalogue category (lexicon canonical name), e.g.
    ``bell_pepper`` -> ``pepper``; free-text categories pass through unchanged."""
    cat = CATEGORIES.get(category_name)
    return cat.label if cat is not None else category_name

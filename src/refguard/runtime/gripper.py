"""The one gripper model: the parallel-jaw gripper's collision boxes, read from its MJCF.

Every number here comes from ``sim/assets/gripper/gripper.xml`` (parsed with
:mod:`xml.etree`; no MuJoCo import): the pads, the palm, the camera housing and the
coupling as boxes in the tool frame, the finger travel (hence the largest jaw opening) and
the tool centre point (TCP). The planner, the pre-execution check and the executors all
check a tool pose with :func:`gripper_clearance` on this model, so a pose the planner
accepts is a pose the executor's own check accepts.

Conventions (the executor's, :func:`refguard.sim.ik.top_down_rotation`): the tool points
straight down; the *tool yaw* ``psi`` is the heading of the tool x axis on the table; the
jaws close along the tool y axis, i.e. along the world heading ``phi = psi - pi/2`` (the
*closing direction*, ``Grasp.yaw``). A part with centre ``(px, py, pz)`` in the tool frame
(x, y as above, z along the approach axis = world down, origin at the TCP) sits at

    c = tcp + px (cos psi, sin psi, 0) + py (sin psi, -cos psi, 0) - pz (0, 0, 1)

with its footprint turned by ``psi``. The two finger parts move apart along tool y: at jaw
opening ``o`` (gap between the pad faces) each pad's centre is ``o / 2`` further out than
at the closed position, where the pad faces meet (``closed_gap``, 0 for this gripper).

Clearance (:func:`gripper_clearance`): a part and an object box interact when their z
intervals come within ``z_margin``; their clearance is then the horizontal gap between the
footprints (:func:`refguard.geometry.footprint_gaps`, a separating-axis lower bound on the
Euclidean gap, so the check is conservative). A pose is free when every interacting pair
keeps ``margin`` (the planner grows it with the perception noise; the executor checks the
true world with a small one).
"""

from __future__ import annotations

import functools
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from ..errors import ConfigError
from ..geometry import footprint_gaps
from ..scene import ObjectNode

#: The gripper's MJCF (the simulator's asset; the hardware gripper has the same envelope).
GRIPPER_XML = Path(__file__).resolve().parents[1] / "sim" / "assets" / "gripper" / "gripper.xml"


@dataclass(frozen=True)
class Part:
    """One collision box of the gripper in the tool frame (module docstring): centre and
    half sizes (m) at the closed jaw position; ``finger`` is +1 / -1 for a part that moves
    with the finger sliding along +y / -y, 0 for a rigid part."""

    name: str
    center: tuple[float, float, float]
    half: tuple[float, float, float]
    finger: int = 0


@dataclass(frozen=True)
class GripperModel:
    """The gripper as boxes (module docstring).

    ``parts``: the collision boxes; ``finger_travel``: travel of one finger (m);
    ``closed_gap``: gap between the pad faces when closed; ``max_opening`` = closed_gap + 2
    finger_travel; ``tip_below_tcp``: how far the fingertips reach below the TCP;
    ``palm_above_tcp``: height of the palm's underside above the TCP; ``tcp_offset``:
    mounting face to TCP along the approach axis; ``pad_half_width`` / ``pad_thickness``:
    the pad's half extent across the jaw line and its thickness along it.
    """

    parts: tuple[Part, ...]
    finger_travel: float
    closed_gap: float
    tcp_offset: float
    source: str = ""

    @property
    def max_opening(self) -> float:
        return self.closed_gap + 2.0 * self.finger_travel

    @property
    def pads(self) -> tuple[Part, ...]:
        return tuple(p for p in self.parts if p.finger != 0)

    @property
    def tip_below_tcp(self) -> float:
        return max(p.center[2] + p.half[2] for p in self.pads)

    @property
    def palm_above_tcp(self) -> float:
        """Height above the TCP of the lowest rigid part's underside (the palm)."""
        return min(-(p.center[2] + p.half[2]) for p in self.parts if p.finger == 0)

    @property
    def pad_half_width(self) -> float:
        return self.pads[0].half[0]

    @property
    def pad_thickness(self) -> float:
        return 2.0 * self.pads[0].half[1]

    @property
    def pad_length(self) -> float:
        """Vertical length of a pad."""
        return 2.0 * self.pads[0].half[2]

    def check_opening(self, opening: float) -> float:
        if not (math.isfinite(opening) and -1e-9 <= opening <= self.max_opening + 1e-9):
            raise ConfigError("opening", f"must be in [0, {self.max_opening:.4f}] m, got {opening!r}")
        return float(opening)


# ----------------------------------------------------------------------------------------
# Reading the MJCF
# ----------------------------------------------------------------------------------------

def _floats(s: str | None, n: int, field: str) -> tuple[float, ...]:
    if s is None:
        raise ConfigError(field, "missing in the gripper MJCF")
    v = tuple(float(x) for x in s.split())
    if len(v) != n:
        raise ConfigError(field, f"expected {n} numbers, got {s!r}")
    return v


def _defaults(root: ET.Element) -> dict[str, dict[str, dict[str, str]]]:
    """class name -> element tag -> attributes, with nested classes inheriting."""
    out: dict[str, dict[str, dict[str, str]]] = {}

    def walk(el: ET.Element, inherited: dict[str, dict[str, str]]) -> None:
        for d in el.findall("default"):
            name = d.get("class", "main")
            mine = {tag: dict(attrs) for tag, attrs in inherited.items()}
            for child in d:
                if child.tag != "default":
                    mine.setdefault(child.tag, {}).update(child.attrib)
            out[name] = mine
            walk(d, mine)

    walk(root, {})
    return out


def _attr(el: ET.Element, key: str, cls: str | None, defaults: dict) -> str | None:
    if key in el.attrib:
        return el.get(key)
    c = el.get("class", cls)
    if c is not None and c in defaults:
        return defaults[c].get(el.tag, {}).get(key)
    return None


def _box_of(geom: ET.Element, cls: str | None, defaults: dict, body_pos: np.ndarray,
            where: str) -> tuple[np.ndarray, np.ndarray]:
    """Centre and half sizes (gripper frame) of a box or z-axis cylinder geom."""
    gtype = _attr(geom, "type", cls, defaults) or "sphere"
    if _attr(geom, "quat", cls, defaults) not in (None, "1 0 0 0"):
        raise ConfigError(where, "rotated gripper geoms are not supported by the box model")
    if gtype == "box":
        half = np.array(_floats(_attr(geom, "size", cls, defaults), 3, f"{where}.size"))
        pos = np.array(_floats(_attr(geom, "pos", cls, defaults) or "0 0 0", 3, f"{where}.pos"))
        return body_pos + pos, half
    if gtype == "cylinder":
        size = (_attr(geom, "size", cls, defaults) or "").split()
        if not size:
            raise ConfigError(f"{where}.size", "missing in the gripper MJCF")
        r = float(size[0])
        ft = _attr(geom, "fromto", cls, defaults)
        if ft is None:
            raise ConfigError(f"{where}.fromto", "a gripper cylinder needs fromto")
        a = np.array(_floats(ft, 6, f"{where}.fromto"))
        p0, p1 = a[:3], a[3:]
        if abs(p0[0] - p1[0]) > 1e-9 or abs(p0[1] - p1[1]) > 1e-9:
            raise ConfigError(f"{where}.fromto", "only cylinders along the approach axis are supported")
        return body_pos + (p0 + p1) / 2, np.array([r, r, abs(p1[2] - p0[2]) / 2])
    raise ConfigError(f"{where}.type", f"unsupported gripper geom type {gtype!r}")


def load_gripper(path: str | Path = GRIPPER_XML) -> GripperModel:
    """Read the gripper's collision boxes from its MJCF (module docstring): every geom of
    the ``base`` body and of its finger bodies (a finger body has one slide joint along +-y;
    its travel is the joint's range), the ``tcp`` site. Parts are returned in the tool frame
    with the fingers closed."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise ConfigError("gripper_xml", f"cannot read {path}: {e}") from None
    defaults = _defaults(root)
    base = root.find("./worldbody/body")
    if base is None:
        raise ConfigError("gripper_xml", f"{path.name} has no body under worldbody")
    base_cls = base.get("childclass")
    tcp_site = next((s for s in base.findall("site") if s.get("name") == "tcp"), None)
    if tcp_site is None:
        raise ConfigError("gripper_xml", f"{path.name} has no 'tcp' site on its base body")
    tcp = np.array(_floats(tcp_site.get("pos"), 3, "tcp.pos"))
    raw: list[tuple[str, np.ndarray, np.ndarray, int]] = []
    for g in base.findall("geom"):
        name = g.get("name", "geom")
        c, h = _box_of(g, base_cls, defaults, np.zeros(3), name)
        raw.append((name, c, h, 0))
    travel = None
    for body in base.findall("body"):
        cls = body.get("childclass", base_cls)
        bpos = np.array(_floats(body.get("pos", "0 0 0"), 3, f"{body.get('name')}.pos"))
        joints = body.findall("joint")
        if len(joints) != 1:
            raise ConfigError(f"{body.get('name')}", "a finger body needs exactly one slide joint")
        j = joints[0]
        axis = np.array(_floats(_attr(j, "axis", cls, defaults) or "0 0 1", 3, f"{j.get('name')}.axis"))
        if abs(abs(axis[1]) - 1.0) > 1e-9:
            raise ConfigError(f"{j.get('name')}.axis", "finger joints must slide along the jaw line (+-y)")
        rng = _floats(_attr(j, "range", cls, defaults), 2, f"{j.get('name')}.range")
        t = rng[1] - rng[0]
        if travel is not None and abs(t - travel) > 1e-9:
            raise ConfigError(f"{j.get('name')}.range", "the two fingers travel differently")
        travel = t
        for g in body.findall("geom"):
            c, h = _box_of(g, cls, defaults, bpos, g.get("name", "pad"))
            raw.append((g.get("name", "pad"), c, h, int(np.sign(axis[1]))))
    if travel is None:
        raise ConfigError("gripper_xml", f"{path.name} has no finger bodies")
    parts = tuple(Part(name, (float(c[0] - tcp[0]), float(c[1] - tcp[1]), float(c[2] - tcp[2])),
                       tuple(float(v) for v in h), f) for name, c, h, f in raw)  # type: ignore[arg-type]
    left = [p for p in parts if p.finger > 0]
    right = [p for p in parts if p.finger < 0]
    if not left or not right:
        raise ConfigError("gripper_xml", "the gripper needs a pad on each finger")
    closed_gap = min(p.center[1] - p.half[1] for p in left) - max(p.center[1] + p.half[1] for p in right)
    return GripperModel(parts, float(travel), float(max(closed_gap, 0.0)), float(tcp[2]), str(path))


@functools.lru_cache(maxsize=1)
def gripper_model() -> GripperModel:
    """The gripper of the simulator's MJCF (cached)."""
    return load_gripper(GRIPPER_XML)


# ----------------------------------------------------------------------------------------
# Boxes at a tool pose, clearance
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Boxes:
    """Oriented boxes with a vertical axis: centres (..., 3), half sizes (..., 3), yaws (...)."""

    centres: np.ndarray
    halves: np.ndarray
    yaws: np.ndarray

    def __len__(self) -> int:
        return int(self.centres.reshape(-1, 3).shape[0])

    @property
    def bottom(self) -> np.ndarray:
        return self.centres[..., 2] - self.halves[..., 2]

    @property
    def top(self) -> np.ndarray:
        return self.centres[..., 2] + self.halves[..., 2]


def object_boxes(nodes: Sequence[ObjectNode]) -> Boxes:
    """The scene objects as boxes (centre, size / 2, yaw)."""
    n = len(nodes)
    a = np.array([(*o.position, *o.size, o.yaw) for o in nodes], dtype=float).reshape(n, 7)
    return Boxes(a[:, 0:3], a[:, 3:6] / 2, a[:, 6])


#: Wall thickness (m) and floor height of a receptacle seen as an obstacle (the catalogue's
#: bowls and cups have 5-12 mm walls; the thicker value is the conservative one).
RECEPTACLE_WALL = 0.012
RECEPTACLE_FLOOR = 0.008


def obstacle_boxes(nodes: Sequence[ObjectNode], *, wall: float = RECEPTACLE_WALL,
                   floor: float = RECEPTACLE_FLOOR) -> tuple[Boxes, list[str]]:
    """The objects as obstacles for the gripper, and a name per box: a solid object is its
    box; a receptacle (taller than 3 cm) is its four walls (``wall`` thick, full height)
    and its floor (``floor`` high), so pads may go inside it."""
    rows: list[tuple[float, ...]] = []
    names: list[str] = []
    for o in nodes:
        if o.receptacle and o.size[2] > 0.03:
            t = min(wall, o.size[0] / 4, o.size[1] / 4)
            hx, hy = o.size[0] / 2, o.size[1] / 2
            c, s = math.cos(o.yaw), math.sin(o.yaw)
            for lx, ly, ex, ey in ((hx - t / 2, 0.0, t / 2, hy), (-hx + t / 2, 0.0, t / 2, hy),
                                   (0.0, hy - t / 2, hx, t / 2), (0.0, -hy + t / 2, hx, t / 2)):
                rows.append((o.position[0] + c * lx - s * ly, o.position[1] + s * lx + c * ly, o.position[2],
                             ex, ey, o.size[2] / 2, o.yaw))
                names.append(f"{o.id} (wall)")
            f = min(floor, o.size[2])
            rows.append((o.position[0], o.position[1], o.bottom + f / 2, hx, hy, f / 2, o.yaw))
            names.append(f"{o.id} (floor)")
        else:
            rows.append((*o.position, o.size[0] / 2, o.size[1] / 2, o.size[2] / 2, o.yaw))
            names.append(o.id)
    a = np.array(rows, dtype=float).reshape(-1, 7)
    return Boxes(a[:, 0:3], a[:, 3:6], a[:, 6]), names


def gripper_boxes(model: GripperModel, tcp, tool_yaw, opening, *, parts: Sequence[str] | None = None) -> Boxes:
    """The gripper's boxes at tool pose(s): ``tcp`` (..., 3), ``tool_yaw`` (...) and jaw
    ``opening`` (...) broadcast together; result shapes (..., P, 3) / (..., P) for the P
    parts (all, or those named in ``parts``), placed by the module docstring's formula."""
    sel = [p for p in model.parts if parts is None or p.name in parts]
    tcp = np.asarray(tcp, dtype=float)
    psi = np.asarray(tool_yaw, dtype=float)
    o = np.asarray(opening, dtype=float)
    shape = np.broadcast_shapes(tcp.shape[:-1], psi.shape, o.shape)
    tcp = np.broadcast_to(tcp, shape + (3,))
    psi = np.broadcast_to(psi, shape)
    o = np.broadcast_to(o, shape)
    C = np.array([p.center for p in sel], dtype=float)  # (P, 3)
    H = np.array([p.half for p in sel], dtype=float)
    F = np.array([p.finger for p in sel], dtype=float)
    px = np.broadcast_to(C[:, 0], shape + (len(sel),))
    py = C[:, 1] + F * (o[..., None] - model.closed_gap) / 2.0
    pz = C[:, 2]
    c, s = np.cos(psi)[..., None], np.sin(psi)[..., None]
    x = tcp[..., 0:1] + px * c + py * s
    y = tcp[..., 1:2] + px * s - py * c
    z = tcp[..., 2:3] - np.broadcast_to(pz, px.shape)
    centres = np.stack([x, y, z], axis=-1)
    halves = np.broadcast_to(H, shape + H.shape)
    yaws = np.broadcast_to(psi[..., None], shape + (len(sel),))
    return Boxes(centres, halves, yaws)


def footprint_and_vertical_gaps(a: Boxes, b: Boxes) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal separating-axis gap and vertical gap (each (|a|, |b|)) between two flat
    lists of boxes (the vertical gap is 0 when the z intervals overlap)."""
    ca, ha, ya = a.centres.reshape(-1, 3), a.halves.reshape(-1, 3), a.yaws.reshape(-1)
    cb, hb, yb = b.centres.reshape(-1, 3), b.halves.reshape(-1, 3), b.yaws.reshape(-1)
    if len(ca) == 0 or len(cb) == 0:
        return np.full((len(ca), len(cb)), np.inf), np.full((len(ca), len(cb)), np.inf)
    gxy = footprint_gaps(ca[:, :2], ha[:, :2], ya, cb[:, :2], hb[:, :2], yb)
    lo_a, hi_a = ca[:, 2] - ha[:, 2], ca[:, 2] + ha[:, 2]
    lo_b, hi_b = cb[:, 2] - hb[:, 2], cb[:, 2] + hb[:, 2]
    vgap = np.maximum(0.0, np.maximum(lo_a[:, None] - hi_b[None, :], lo_b[None, :] - hi_a[:, None]))
    return gxy, vgap


@dataclass(frozen=True)
class Clearance:
    """Result of :func:`gripper_clearance` for K tool poses: the smallest horizontal gap
    (K,) of any part to any obstacle it overlaps in height (inf when none does), the part
    and obstacle index achieving it (obstacle -1: the table), and ``free`` = gap >= margin."""

    gap: np.ndarray
    part: np.ndarray
    obstacle: np.ndarray
    free: np.ndarray

    def what(self, k: int, model: GripperModel, names: Sequence[str] = ()) -> str:
        """'<part> within <gap> of <obstacle>' for pose k."""
        part = model.parts[int(self.part[k])].name if len(model.parts) > int(self.part[k]) else "gripper"
        j = int(self.obstacle[k])
        other = "the table" if j < 0 else (names[j] if j < len(names) else f"obstacle {j}")
        return f"{part} {self.gap[k] * 1000:.0f} mm from {other}"


def gripper_clearance(model: GripperModel, tcp, tool_yaw, opening, obstacles: Boxes, *,
                      margin: float | np.ndarray = 0.0, z_margin: float = 0.0,
                      parts: Sequence[str] | None = None, table_z: float | None = None) -> Clearance:
    """Clearance of the gripper at K tool poses (``tcp`` (K, 3), ``tool_yaw`` (K,),
    ``opening`` (K,), broadcast) to the obstacle boxes.

    For part p and obstacle n with horizontal gap ``g_xy`` and vertical gap ``g_z``
    (:func:`footprint_and_vertical_gaps`), the pair counts when ``g_z < z_margin`` (the part
    reaches the obstacle's height band, grown by ``z_margin``; with ``z_margin`` 0, when the
    z intervals overlap or touch); the pose's gap is the
    smallest ``g_xy`` over counting pairs (inf when none), and the pose is ``free`` when it is
    at least ``margin`` (a number or (K,)). With ``table_z`` the lowest part must also stay
    ``z_margin`` above the table (else gap = that height minus ``table_z``, obstacle -1).
    A vertical descent onto the pose sweeps only poses with larger ``g_z``, so checking the
    lowest pose checks the descent."""
    tcp = np.atleast_2d(np.asarray(tcp, dtype=float))
    K = np.broadcast_shapes(tcp.shape[:-1], np.shape(tool_yaw), np.shape(opening))
    K = K if K else (1,)
    gb = gripper_boxes(model, np.broadcast_to(tcp, K + (3,)), np.broadcast_to(tool_yaw, K),
                       np.broadcast_to(opening, K), parts=parts)
    P = gb.centres.shape[-2]
    n = len(obstacles)
    k = int(np.prod(K))
    if n:
        d: np.ndarray = np.full((k, P, n), np.inf)  # (k, P, n), then flattened to (k, P n)
        C = gb.centres.reshape(k, P, 3)
        H = gb.halves.reshape(k, P, 3)
        Y = gb.yaws.reshape(k, P)
        oc, oh = obstacles.centres.reshape(-1, 3), obstacles.halves.reshape(-1, 3)
        o_lo, o_hi = oc[:, 2] - oh[:, 2], oc[:, 2] + oh[:, 2]
        o_r = np.hypot(oh[:, 0], oh[:, 1])
        zm = max(z_margin, 1e-9)
        for q in range(P):  # per part, only the obstacles it can reach (height band, 5 cm around)
            lo, hi = C[:, q, 2] - H[:, q, 2], C[:, q, 2] + H[:, q, 2]
            r = float(np.hypot(H[0, q, 0], H[0, q, 1]))
            xy0, xy1 = C[:, q, :2].min(axis=0), C[:, q, :2].max(axis=0)
            reach = r + o_r + 0.05
            near = ((o_hi > lo.min() - zm) & (o_lo < hi.max() + zm)
                    & (oc[:, 0] > xy0[0] - reach) & (oc[:, 0] < xy1[0] + reach)
                    & (oc[:, 1] > xy0[1] - reach) & (oc[:, 1] < xy1[1] + reach))
            j = np.flatnonzero(near)
            if len(j) == 0:
                continue
            sub = Boxes(obstacles.centres.reshape(-1, 3)[j], oh[j], obstacles.yaws.reshape(-1)[j])
            gxy, gz = footprint_and_vertical_gaps(Boxes(C[:, q], H[:, q], Y[:, q]), sub)
            d[:, q, j] = np.where(gz < zm, gxy, np.inf)
        d = d.reshape(k, P * n)
        j = np.argmin(d, axis=1)
        gap = d[np.arange(k), j]
        part, obst = j // n, j % n
    else:
        gap = np.full(k, np.inf)
        part = np.zeros(k, dtype=int)
        obst = np.full(k, -1)
    if table_z is not None:
        low = gb.bottom.reshape(k, P)
        tips = low.min(axis=1) - float(table_z)
        below = tips < z_margin
        gap = np.where(below, np.minimum(gap, tips), gap)
        part = np.where(below, low.argmin(axis=1), part)
        obst = np.where(below, -1, obst)
    free = gap >= np.asarray(margin, dtype=float)
    return Clearance(gap, part, obst, free)


def boxes_from_rects(rects, bottoms, tops) -> Boxes:
    """Obstacle boxes from footprint rows ``(cx, cy, yaw, hx, hy)`` and their z ranges."""
    r = np.asarray(rects, dtype=float).reshape(-1, 5)
    lo = np.asarray(bottoms, dtype=float).reshape(-1)
    hi = np.asarray(tops, dtype=float).reshape(-1)
    centres = np.stack([r[:, 0], r[:, 1], (lo + hi) / 2], axis=1)
    halves = np.stack([r[:, 3], r[:, 4], (hi - lo) / 2], axis=1)
    return Boxes(centres, halves, r[:, 2])


def tool_yaw_of(phi: float, xy=(1.0, 0.0)) -> float:
    """The tool yaw psi for closing direction phi: ``phi + pi/2`` taken modulo pi nearest the
    radial heading ``atan2(y, x)`` of the pose (the flip that turns the wrist least from a
    home posture facing +x; the executor's rule)."""
    psi = phi + math.pi / 2
    radial = math.atan2(float(xy[1]), float(xy[0]))
    d = (psi - radial + math.pi) % (2 * math.pi) - math.pi
    if abs(d) > math.pi / 2:
        d -= math.copysign(math.pi, d)
    return radial + d

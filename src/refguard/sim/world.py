"""The simulated UF850 tabletop: scene builder and the :class:`World` that holds it.

A world is one MuJoCo model compiled from

- the arm (``assets/uf850/uf850.xml``) with the gripper (``assets/gripper/gripper.xml``)
  attached at the flange (gripper names get the prefix ``gripper/``; its camera is renamed
  ``wrist``), standing at the world origin facing +x;
- a table whose top surface is the plane z = ``TABLE_TOP_Z`` (an infinite collision plane,
  drawn as a 1.3 m x 1.4 m top on legs), a floor, two lights without shadows, and the
  ``external`` camera at ``EXTERNAL_EYE`` looking at ``EXTERNAL_TARGET``;
- one free body ``obj_<id>`` per :class:`~refguard.sim.types.ObjectSpec`, its geoms built
  from :mod:`refguard.sim.catalog` parts.

Contact filtering: robot geoms have ``contype 2 / conaffinity 1`` and world geoms
``contype 1 / conaffinity 1``, so the robot touches the table and the objects but never
itself, and objects touch each other.

Adding or removing an object recompiles the model (about 10 ms) and carries the state
(robot joints, controls, every remaining object's pose and velocity) over; ``World.version``
counts recompilations so holders of ``world.model`` (a renderer) know to refresh.
"""

from __future__ import annotations

import functools
import logging
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import mujoco
import numpy as np

from ..errors import ConfigError, SceneError
from ..frames import look_at
from ..geometry import rect_corners
from ..geometry import rects_overlap as _rects_overlap
from ..scene import Camera, Intrinsics, ObjectNode, Scene
from . import catalog
from .types import (CAMERA_FOVY_DEG, CAMERA_HEIGHT, CAMERA_WIDTH, EXTERNAL_EYE, EXTERNAL_TARGET,
                    TABLE_TOP_Z, WORKSPACE_X, WORKSPACE_Y, ObjectSpec)

logger = logging.getLogger(__name__)

ASSETS_DIR = Path(__file__).resolve().parent / "assets"
ARM_XML = ASSETS_DIR / "uf850" / "uf850.xml"
GRIPPER_XML = ASSETS_DIR / "gripper" / "gripper.xml"

ARM_JOINTS = tuple(f"joint{i}" for i in range(1, 7))
GRIPPER_PREFIX = "gripper/"
FINGER_JOINTS = ("gripper/left_finger", "gripper/right_finger")
PAD_GEOMS = ("gripper/left_pad", "gripper/right_pad")
TCP_SITE = "gripper/tcp"
WRIST_CAMERA = "wrist"
WRIST_CAMERA_SITE = "gripper/wrist_camera"
EXTERNAL_CAMERA = "external"
TABLE_GEOM = "table_top"

#: Travel of one finger (m); the jaw opening is twice the finger travel (0 .. 85 mm).
FINGER_TRAVEL = 0.0425
#: UF850 joint limits (rad) and rated joint speed (rad/s), as in the MJCF.
JOINT_LIMITS = ((-2 * math.pi, 2 * math.pi), (-2.3038, 2.3038), (-4.2237, 0.0611),
                (-2 * math.pi, 2 * math.pi), (-2.1642, 2.1642), (-2 * math.pi, 2 * math.pi))
JOINT_SPEED = 3.14
#: Home posture: tool pointing straight down, TCP at (0.30, 0, 0.45) m, elbow behind the
#: shoulder (the branch the IK keeps), clear of the external camera's view of the table.
HOME_QPOS = (0.0, 0.39, -0.72, 0.0, -1.11, 0.0)

#: Physics step (s). 2 ms keeps 30-300 g objects stable between the pads.
TIMESTEP = 0.002
#: Object contact parameters: sliding, torsional, rolling friction. The object geoms use
#: ``condim=3`` (sliding friction only), so MuJoCo reads just the first value; the other two
#: take effect only with condim 4 / 6 (checked session 4: condim 6 with these values left
#: S1/0013's potato, released tipped in the hand, rolling the same 49 mm).
OBJECT_FRICTION = (1.0, 0.005, 0.0001)

#: Default minimum gap between object footprints when placing (m).
PLACEMENT_MARGIN = 0.015


# ----------------------------------------------------------------------------------------
# Pure helpers
# ----------------------------------------------------------------------------------------

def yaw_quat(yaw: float) -> np.ndarray:
    """Quaternion (w, x, y, z) of a rotation by ``yaw`` about world z."""
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


def yaw_of_matrix(R: np.ndarray) -> float:
    """Heading of a body: the angle of its x axis projected on the table, atan2(R10, R00).
    For a body whose x axis points (nearly) straight up the y axis is used instead."""
    R = np.asarray(R)
    if math.hypot(R[0, 0], R[1, 0]) < 1e-3:
        return math.atan2(R[1, 1], R[0, 1]) - math.pi / 2
    return math.atan2(R[1, 0], R[0, 0])


def wrap_angle(a: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def opencv_from_mujoco_camera(R_mj: np.ndarray) -> np.ndarray:
    """World-from-camera rotation in OpenCV optical axes (x right, y down, z forward) from
    a MuJoCo camera frame (x right, y up, looking along -z): R_cv = R_mj diag(1, -1, -1)."""
    return np.asarray(R_mj) @ np.diag([1.0, -1.0, -1.0])


def intrinsics_from_fovy(fovy_deg: float, width: int, height: int) -> Intrinsics:
    """Pinhole intrinsics of a MuJoCo camera: fy = (H / 2) / tan(fovy / 2), fx = fy (square
    pixels), principal point at the image centre (W / 2, H / 2) in continuous pixel
    coordinates (pixel (u, v) covers [u, u + 1) x [v, v + 1))."""
    f = (height / 2.0) / math.tan(math.radians(fovy_deg) / 2.0)
    return Intrinsics(fx=f, fy=f, cx=width / 2.0, cy=height / 2.0, width=width, height=height)


#: (4, 2) corners of a rectangle ``(center_xy, half_xy, yaw)``, counter-clockwise
#: (:func:`refguard.geometry.rect_corners`).
footprint_corners = rect_corners


def rects_overlap(a, b, *, margin: float = 0.0) -> bool:
    """Separating-axis test for two oriented rectangles ``(cx, cy, yaw, hx, hy)``: True when
    they overlap after each is grown by ``margin / 2`` on every side (so False means their
    gap is at least ``margin`` along some separating axis); :func:`refguard.geometry.rects_overlap`."""
    return bool(_rects_overlap(np.asarray([a], dtype=float), np.asarray([b], dtype=float), margin)[0, 0])


def rotated_half_extent(R: np.ndarray, half) -> np.ndarray:
    """World-axis half extents of a box with half sizes ``half`` and rotation R: |R| h."""
    return np.abs(np.asarray(R)) @ np.asarray(half, dtype=float)


# ----------------------------------------------------------------------------------------
# Model assembly
# ----------------------------------------------------------------------------------------

def robot_spec() -> mujoco.MjSpec:
    """A fresh spec of the UF850 with the gripper attached at the flange."""
    return _robot_template().copy()


@functools.lru_cache(maxsize=1)
def _robot_template() -> mujoco.MjSpec:
    arm = mujoco.MjSpec.from_file(str(ARM_XML))
    gripper = mujoco.MjSpec.from_file(str(GRIPPER_XML))
    arm.attach(gripper, site=arm.site("flange"), prefix=GRIPPER_PREFIX)
    arm.camera(GRIPPER_PREFIX + "wrist").name = WRIST_CAMERA
    arm.modelname = "uf850_gripper"
    return arm


@functools.lru_cache(maxsize=1)
def robot_model() -> mujoco.MjModel:
    """Compiled arm + gripper alone (no table, no objects): the IK model. Do not mutate."""
    return _robot_template().copy().compile()


def _camera_quat(eye, target) -> np.ndarray:
    T = look_at(eye, target)
    R_mj = T[:3, :3] @ np.diag([1.0, -1.0, -1.0])
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, R_mj.flatten())
    return q


@functools.lru_cache(maxsize=4)
def _world_template(timestep: float) -> mujoco.MjSpec:
    """Robot + table + floor + lights + external camera, without objects (cached; copy it)."""
    spec = robot_spec()
    spec.modelname = "refguard_tabletop"
    spec.option.timestep = timestep
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.impratio = 5.0
    spec.visual.global_.offwidth = CAMERA_WIDTH
    spec.visual.global_.offheight = CAMERA_HEIGHT
    spec.visual.quality.shadowsize = 0
    spec.visual.headlight.ambient = [0.32, 0.32, 0.32]
    spec.visual.headlight.diffuse = [0.35, 0.35, 0.35]
    spec.visual.headlight.specular = [0.05, 0.05, 0.05]
    spec.add_texture(name="floor_tex", type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, width=256, height=256,
                     rgb1=[0.42, 0.42, 0.44], rgb2=[0.36, 0.36, 0.38])
    floor_mat = spec.add_material(name="floor_mat", texrepeat=[6, 6])
    floor_mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "floor_tex"
    spec.add_material(name="table_mat", rgba=[0.72, 0.60, 0.45, 1.0], specular=0.1, shininess=0.2)
    spec.add_material(name="leg_mat", rgba=[0.35, 0.30, 0.26, 1.0])
    wb = spec.worldbody
    directional = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    wb.add_light(name="key", pos=[0.6, 0.3, 1.8], dir=[-0.1, -0.15, -1.0], type=directional,
                 castshadow=False, diffuse=[0.55, 0.55, 0.55], specular=[0.1, 0.1, 0.1])
    wb.add_light(name="fill", pos=[1.6, -0.6, 1.2], dir=[-0.8, 0.4, -0.6], type=directional,
                 castshadow=False, diffuse=[0.22, 0.22, 0.24], specular=[0.0, 0.0, 0.0])
    visual = {"contype": 0, "conaffinity": 0, "group": 1}
    wb.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, pos=[0.4, 0, -0.75], size=[3, 3, 0.05],
                material="floor_mat", **visual)
    wb.add_geom(name=TABLE_GEOM, type=mujoco.mjtGeom.mjGEOM_PLANE, pos=[0.4, 0, TABLE_TOP_Z],
                size=[0.65, 0.7, 0.02], material="table_mat", contype=1, conaffinity=1, condim=3,
                friction=[0.8, 0.005, 0.0001], group=1)
    wb.add_geom(name="table_slab", type=mujoco.mjtGeom.mjGEOM_BOX, pos=[0.4, 0, TABLE_TOP_Z - 0.021],
                size=[0.65, 0.7, 0.02], material="table_mat", **visual)
    leg_h = (0.75 + TABLE_TOP_Z - 0.04) / 2
    for k, (x, y) in enumerate(((-0.2, 0.65), (-0.2, -0.65), (1.0, 0.65), (1.0, -0.65))):
        wb.add_geom(name=f"table_leg_{k + 1}", type=mujoco.mjtGeom.mjGEOM_BOX,
                    pos=[x, y, TABLE_TOP_Z - 0.04 - leg_h], size=[0.03, 0.03, leg_h], material="leg_mat", **visual)
    wb.add_camera(name=EXTERNAL_CAMERA, pos=list(EXTERNAL_EYE),
                  quat=list(_camera_quat(EXTERNAL_EYE, EXTERNAL_TARGET)), fovy=CAMERA_FOVY_DEG)
    return spec


_GEOM_TYPES = {
    "box": mujoco.mjtGeom.mjGEOM_BOX, "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
    "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE, "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
    "ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID,
}


def add_object_body(parent: Any, spec: ObjectSpec, *, friction=OBJECT_FRICTION) -> Any:
    """Add ``spec`` as one free body ``obj_<id>`` (free joint ``obj_<id>``) under the MjSpec
    body ``parent``; geoms ``obj_<id>/<k>`` get part masses m_i = M w_i V_i / sum w_j V_j."""
    parts = catalog.object_parts(spec)
    masses = catalog.part_masses(parts, spec.mass)
    body = parent.add_body(name=spec.body_name, pos=list(spec.position), quat=list(yaw_quat(spec.yaw)))
    body.add_freejoint(name=spec.body_name)
    for k, (p, m) in enumerate(zip(parts, masses)):
        assert p.rgba is not None  # catalog.object_parts gives every part a colour
        size = list(p.size) + [0.0] * (3 - len(p.size))
        body.add_geom(name=f"{spec.body_name}/{k}", type=_GEOM_TYPES[p.kind], size=size,
                      pos=list(p.pos), quat=list(p.quat), rgba=list(p.rgba), mass=float(m),
                      friction=list(friction), condim=3, contype=1, conaffinity=1, group=0)
    return body


def _validate_spec(s: Any, where: str) -> ObjectSpec:
    if not isinstance(s, ObjectSpec):
        raise SceneError(where, f"expected an ObjectSpec, got {type(s).__name__}")
    if not isinstance(s.id, str) or not s.id or any(c.isspace() for c in s.id) or "/" in s.id:
        raise SceneError(f"{where}.id", f"must be a non-empty string without spaces or '/', got {s.id!r}")
    if s.shape not in catalog.SHAPES:
        raise SceneError(f"{where}.shape", f"unknown shape {s.shape!r}; known: {', '.join(catalog.SHAPES)}")
    if len(s.size) != 3 or not all(math.isfinite(v) and v > 0 for v in s.size):
        raise SceneError(f"{where}.size", f"expected three positive extents, got {s.size!r}")
    if len(s.position) != 3 or not all(math.isfinite(v) for v in s.position):
        raise SceneError(f"{where}.position", f"expected three finite numbers, got {s.position!r}")
    if not math.isfinite(s.yaw):
        raise SceneError(f"{where}.yaw", f"must be finite, got {s.yaw!r}")
    if not (math.isfinite(s.mass) and s.mass > 0):
        raise SceneError(f"{where}.mass", f"must be > 0, got {s.mass!r}")
    if len(s.rgba) != 4 or not all(0.0 <= v <= 1.0 for v in s.rgba):
        raise SceneError(f"{where}.rgba", f"expected four numbers in [0, 1], got {s.rgba!r}")
    return s


def assign_ids(categories: Sequence[str], *, taken: Iterable[str] = ()) -> list[str]:
    """Ids ``<category>_<n>``, numbered from 1 per category in order, skipping ``taken``."""
    used = set(taken)
    out = []
    for c in categories:
        n = 1
        while f"{c}_{n}" in used:
            n += 1
        used.add(f"{c}_{n}")
        out.append(f"{c}_{n}")
    return out


@dataclass(frozen=True)
class LayoutItem:
    """One object of an explicit layout: catalogue category, colour (None: the category's
    default), table position (x, y), yaw, optional id, size scale and centre height ``z``
    (None: resting upright on the table)."""

    category: str
    x: float
    y: float
    yaw: float = 0.0
    color: str | None = None
    id: str | None = None
    scale: float = 1.0
    z: float | None = None


def parse_layout_item(item: Any, where: str) -> LayoutItem:
    """Accept a :class:`LayoutItem`, a tuple ``(category, color, x, y[, yaw])`` or a dict
    with keys ``category, x, y`` and optional ``color, yaw, id, scale, z``."""
    if isinstance(item, LayoutItem):
        return item
    if isinstance(item, (tuple, list)):
        if not 4 <= len(item) <= 5:
            raise SceneError(where, "expected (category, color, x, y[, yaw])")
        d = {"category": item[0], "color": item[1], "x": item[2], "y": item[3]}
        if len(item) == 5:
            d["yaw"] = item[4]
        item = d
    if not isinstance(item, Mapping):
        raise SceneError(where, f"expected a LayoutItem, tuple or dict, got {type(item).__name__}")
    unknown = set(item) - {"category", "color", "x", "y", "yaw", "id", "scale", "z"}
    if unknown:
        raise SceneError(where, f"unknown key(s): {', '.join(sorted(unknown))}")
    for key in ("category", "x", "y"):
        if key not in item:
            raise SceneError(f"{where}.{key}", "is required")
    cat = item["category"]
    if not isinstance(cat, str) or cat not in catalog.CATEGORIES:
        raise SceneError(f"{where}.category", f"unknown category {cat!r}; known: {', '.join(sorted(catalog.CATEGORIES))}")
    vals = {}
    for key in ("x", "y", "yaw", "scale", "z"):
        v = item.get(key)
        if v is None:
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise SceneError(f"{where}.{key}", f"expected a finite number, got {v!r}")
        vals[key] = float(v)
    color = item.get("color")
    if color is not None and color not in catalog.COLORS:
        raise SceneError(f"{where}.color", f"unknown colour {color!r}; known: {', '.join(sorted(catalog.COLORS))}")
    oid = item.get("id")
    if oid is not None and (not isinstance(oid, str) or not oid):
        raise SceneError(f"{where}.id", f"expected a non-empty string, got {oid!r}")
    return LayoutItem(category=cat, x=vals["x"], y=vals["y"], yaw=vals.get("yaw", 0.0), color=color,
                      id=oid, scale=vals.get("scale", 1.0), z=vals.get("z"))


def spec_rect(spec: ObjectSpec, xy=None, yaw=None) -> tuple[float, float, float, float, float]:
    """Footprint rectangle ``(cx, cy, yaw, hx, hy)`` of a spec (optionally at another pose);
    round shapes (:data:`catalog.ROUND_SHAPES`) keep yaw 0, their disc's bounding square."""
    x, y = (spec.position[0], spec.position[1]) if xy is None else xy
    th = 0.0 if spec.shape in catalog.ROUND_SHAPES else float(spec.yaw if yaw is None else yaw)
    return (float(x), float(y), th, spec.size[0] / 2, spec.size[1] / 2)


def overlaps_any(cands: np.ndarray, rects: np.ndarray, *, margin: float = 0.0) -> np.ndarray:
    """Vectorised :func:`rects_overlap`: for K candidate rectangles and N placed ones (rows
    ``(cx, cy, yaw, hx, hy)``) return a (K,) bool, True where a candidate overlaps any placed
    rectangle, both grown by ``margin / 2`` (:func:`refguard.geometry.rects_overlap`)."""
    return np.asarray(_rects_overlap(np.asarray(cands, dtype=float), np.asarray(rects, dtype=float),
                                     margin).any(axis=1))


def sample_free_position(size_xy, rects: Sequence[tuple] | np.ndarray, rng: np.random.Generator, *,
                         region=(WORKSPACE_X, WORKSPACE_Y), yaw: float | None = None,
                         near: tuple[float, float] | None = None, ring: tuple[float, float] | None = None,
                         margin: float = PLACEMENT_MARGIN, attempts: int = 256, round_: bool = False,
                         tight: bool = False):
    """Rejection-sample a pose ``(x, y, yaw)`` for a footprint of full size ``size_xy`` whose
    rectangle keeps ``margin`` from every rectangle in ``rects`` and lies inside ``region``.
    With ``near`` and ``ring = (r0, r1)`` the centre is drawn on the annulus r0 <= |p - near|
    <= r1 (uniform in angle and radius). ``yaw`` None draws a uniform yaw; ``round_`` tests
    the footprint at yaw 0 whatever the drawn yaw (a disc). ``attempts`` candidates are
    drawn at once and the first free one is returned (with ``tight``, the free one with the
    least clearance to the region's edges and the other footprints' bounding circles,
    which packs dense layouts); None when all fail."""
    (x0, x1), (y0, y1) = region
    hx, hy = size_xy[0] / 2, size_xy[1] / 2
    n = int(attempts)
    th = rng.uniform(-math.pi, math.pi, n) if yaw is None else np.full(n, float(yaw))
    th_fp = np.zeros(n) if round_ else th
    ex = hx * np.abs(np.cos(th_fp)) + hy * np.abs(np.sin(th_fp))
    ey = hx * np.abs(np.sin(th_fp)) + hy * np.abs(np.cos(th_fp))
    if near is not None and ring is not None:
        r = rng.uniform(ring[0], ring[1], n)
        a = rng.uniform(-math.pi, math.pi, n)
        x, y = near[0] + r * np.cos(a), near[1] + r * np.sin(a)
    else:
        u, v = rng.uniform(0.0, 1.0, n), rng.uniform(0.0, 1.0, n)
        x = x0 + ex + u * (x1 - x0 - 2 * ex)
        y = y0 + ey + v * (y1 - y0 - 2 * ey)
    inside = (x >= x0 + ex) & (x <= x1 - ex) & (y >= y0 + ey) & (y <= y1 - ey)
    cands = np.stack([x, y, th_fp, np.full(n, hx), np.full(n, hy)], axis=1)
    placed = np.asarray(rects, dtype=float).reshape(-1, 5)
    free = inside & ~overlaps_any(cands, placed, margin=margin)
    idx = np.flatnonzero(free)
    if idx.size == 0:
        return None
    i = int(idx[0])
    if tight:
        clear = np.minimum.reduce([x - ex - x0, x1 - x - ex, y - ey - y0, y1 - y - ey])
        if len(placed):
            gap = (np.linalg.norm(cands[:, None, :2] - placed[None, :, :2], axis=-1)
                   - math.hypot(hx, hy) - np.hypot(placed[:, 3], placed[:, 4])[None, :])
            clear = np.minimum(clear, gap.min(axis=1))
        i = int(idx[np.argmin(clear[idx])])
    return float(x[i]), float(y[i]), float(th[i])


# ----------------------------------------------------------------------------------------
# World
# ----------------------------------------------------------------------------------------

class World:
    """A compiled tabletop: MuJoCo ``model`` and ``data`` plus the object specs.

    Build it with :meth:`build` (explicit specs), :meth:`from_layout` (a list of
    ``(category, color, x, y, yaw)``) or :meth:`random` (seeded categories and placement).
    The robot starts at :data:`HOME_QPOS` with the gripper open.
    """

    def __init__(self, specs: Sequence[ObjectSpec], *, seed: int = 0, timestep: float = TIMESTEP):
        if not (isinstance(timestep, (int, float)) and 0.0005 <= timestep <= 0.01):
            raise ConfigError("timestep", f"must be in [0.0005, 0.01] s, got {timestep!r}")
        checked = [_validate_spec(s, f"specs[{i}]") for i, s in enumerate(specs)]
        ids = [s.id for s in checked]
        if len(set(ids)) != len(ids):
            dup = sorted({i for i in ids if ids.count(i) > 1})
            raise SceneError("specs", f"duplicate object id(s): {', '.join(dup)}")
        self.seed = int(seed)
        self.timestep = float(timestep)
        self._specs: dict[str, ObjectSpec] = {s.id: s for s in checked}
        self.version = 0
        self._compile(state=None)

    # -- construction ----------------------------------------------------------------
    @classmethod
    def build(cls, specs: Iterable[ObjectSpec], *, seed: int = 0, settle_steps: int = 50,
              timestep: float = TIMESTEP) -> "World":
        """World with exactly these objects at their spec poses, settled for
        ``settle_steps`` physics steps (default 50 = 0.1 s, lets contacts relax)."""
        w = cls(list(specs), seed=seed, timestep=timestep)
        if settle_steps:
            w.settle(settle_steps)
        return w

    @classmethod
    def from_layout(cls, layout: Iterable[Any], *, seed: int = 0, check_overlap: bool = True,
                    margin: float = 0.0, settle_steps: int = 50, timestep: float = TIMESTEP) -> "World":
        """World from an explicit layout: items are :class:`LayoutItem`, tuples
        ``(category, color, x, y[, yaw])`` or dicts (see :func:`parse_layout_item`). Ids are
        ``<category>_<n>`` unless given. Objects resting on the table (no ``z``) must not
        overlap (footprint gap >= ``margin``) unless ``check_overlap`` is False."""
        items = [parse_layout_item(it, f"layout[{i}]") for i, it in enumerate(layout)]
        explicit = [it.id for it in items if it.id is not None]
        auto = iter(assign_ids([it.category for it in items if it.id is None], taken=explicit))
        specs = []
        for it in items:
            oid = it.id if it.id is not None else next(auto)
            specs.append(catalog.make_spec(it.category, oid, (it.x, it.y), yaw=it.yaw, color=it.color,
                                           scale=it.scale, z=it.z))
        if check_overlap:
            on_table = [(s, it) for s, it in zip(specs, items) if it.z is None]
            for i, (a, _) in enumerate(on_table):
                for b, _ in on_table[i + 1:]:
                    if rects_overlap(spec_rect(a), spec_rect(b), margin=margin):
                        raise SceneError("layout", f"objects {a.id} and {b.id} overlap on the table")
        return cls.build(specs, seed=seed, settle_steps=settle_steps, timestep=timestep)

    @classmethod
    def random(cls, *, n_objects: int | None = None, categories: Sequence[str] | None = None,
               counts: Mapping[str, int] | None = None, seed: int = 0,
               region=(WORKSPACE_X, WORKSPACE_Y), margin: float = PLACEMENT_MARGIN,
               settle_steps: int = 50, timestep: float = TIMESTEP) -> "World":
        """A seeded random tabletop.

        ``counts`` fixes how many of some categories appear ({"bell_pepper": 2}); the rest,
        up to ``n_objects`` (default: sum of counts, or 8), is drawn uniformly with
        replacement from ``categories`` (default: the whole catalogue). Colours are drawn
        from each category's palette, yaws uniformly; positions by rejection sampling in
        ``region`` with footprint gaps >= ``margin`` (larger footprints placed first; after
        10 failed attempts at a layout, candidates are chosen tight-packed instead of
        uniformly). The same seed always gives the same world. Dense requests (more than
        about 12 catalogue objects in the default 0.4 m x 0.6 m region) may fail with a
        :class:`SceneError`; pass a larger ``region`` or fewer objects.
        """
        rng = np.random.default_rng(seed)
        counts = dict(counts or {})
        for c, k in counts.items():
            catalog.category(c)
            if isinstance(k, bool) or not isinstance(k, int) or k < 0:
                raise SceneError(f"counts.{c}", f"must be a non-negative integer, got {k!r}")
        fixed = [c for c, k in counts.items() for _ in range(k)]
        if n_objects is None:
            n_objects = len(fixed) if fixed else 8
        if isinstance(n_objects, bool) or not isinstance(n_objects, int) or n_objects < 0:
            raise SceneError("n_objects", f"must be a non-negative integer, got {n_objects!r}")
        if len(fixed) > n_objects:
            raise SceneError("counts", f"asks for {len(fixed)} objects but n_objects is {n_objects}")
        pool = list(categories) if categories is not None else sorted(catalog.CATEGORIES)
        for c in pool:
            catalog.category(c)
        if not pool and n_objects > len(fixed):
            raise SceneError("categories", "is empty")
        cats = fixed + [pool[int(i)] for i in rng.integers(0, len(pool), n_objects - len(fixed))] if pool else fixed
        ids = assign_ids(cats)
        colors = [catalog.CATEGORIES[c].colors[int(rng.integers(0, len(catalog.CATEGORIES[c].colors)))] for c in cats]
        order = sorted(range(len(cats)), key=lambda i: -catalog.CATEGORIES[cats[i]].size[0] * catalog.CATEGORIES[cats[i]].size[1])
        for restart in range(40):
            rects: list[tuple] = []
            poses: dict[int, tuple[float, float, float]] = {}
            for i in order:
                size = catalog.CATEGORIES[cats[i]].size
                round_ = cats[i] in catalog.ROUND_SHAPES
                pose = sample_free_position(size[:2], rects, rng, region=region, margin=margin, round_=round_,
                                            tight=restart >= 10)
                if pose is None:
                    break
                poses[i] = pose
                rects.append((pose[0], pose[1], 0.0 if round_ else pose[2], size[0] / 2, size[1] / 2))
            else:
                specs = [catalog.make_spec(cats[i], ids[i], poses[i][:2], yaw=poses[i][2], color=colors[i])
                         for i in range(len(cats))]
                return cls.build(specs, seed=seed, settle_steps=settle_steps, timestep=timestep)
        raise SceneError("n_objects", f"could not place {n_objects} objects without overlap in the region "
                                      f"x {region[0]}, y {region[1]}; use fewer or smaller objects")

    # -- compilation -----------------------------------------------------------------
    def _compile(self, state: dict | None) -> None:
        spec = _world_template(self.timestep).copy()
        for s in self._specs.values():
            add_object_body(spec.worldbody, s)
        self._model = spec.compile()
        self._data = mujoco.MjData(self._model)
        self.version += 1
        self._index()
        if state is None:
            self._init_state()
        else:
            self._restore_state(state)
        mujoco.mj_forward(self._model, self._data)

    def _index(self) -> None:
        m = self._model
        jid = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n) for n in ARM_JOINTS]
        self._arm_qadr = np.array([m.jnt_qposadr[j] for j in jid])
        self._arm_dadr = np.array([m.jnt_dofadr[j] for j in jid])
        self._arm_act = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in ARM_JOINTS])
        fj = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n) for n in FINGER_JOINTS]
        self._finger_qadr = np.array([m.jnt_qposadr[j] for j in fj])
        self._finger_dadr = np.array([m.jnt_dofadr[j] for j in fj])
        self._finger_act = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in FINGER_JOINTS])
        self._pad = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n) for n in PAD_GEOMS])
        self._table = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, TABLE_GEOM)
        self._tcp = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, TCP_SITE)
        base = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "link_base")
        robot_bodies = np.array([m.body_rootid[b] == base for b in range(m.nbody)])
        self._robot_geom = robot_bodies[m.geom_bodyid]
        self._obj_ids = list(self._specs)
        self._obj_body = {}
        self._obj_qadr = {}
        self._obj_dadr = {}
        self._body_obj = np.full(m.nbody, -1, dtype=int)
        for k, oid in enumerate(self._obj_ids):
            b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"obj_{oid}")
            j = m.body_jntadr[b]
            self._obj_body[oid] = b
            self._obj_qadr[oid] = int(m.jnt_qposadr[j])
            self._obj_dadr[oid] = int(m.jnt_dofadr[j])
            self._body_obj[b] = k
        self._geom_obj = self._body_obj[m.geom_bodyid]

    def _init_state(self) -> None:
        d = self._data
        d.qpos[self._arm_qadr] = HOME_QPOS
        d.ctrl[self._arm_act] = HOME_QPOS
        d.qpos[self._finger_qadr] = FINGER_TRAVEL
        d.ctrl[self._finger_act] = FINGER_TRAVEL
        for oid, s in self._specs.items():
            a = self._obj_qadr[oid]
            d.qpos[a:a + 3] = s.position
            d.qpos[a + 3:a + 7] = yaw_quat(s.yaw)

    def _capture_state(self) -> dict:
        d = self._data
        objs = {}
        for oid in self._obj_ids:
            a, v = self._obj_qadr[oid], self._obj_dadr[oid]
            objs[oid] = (d.qpos[a:a + 7].copy(), d.qvel[v:v + 6].copy())
        return {"time": d.time, "arm_q": d.qpos[self._arm_qadr].copy(), "arm_v": d.qvel[self._arm_dadr].copy(),
                "arm_u": d.ctrl[self._arm_act].copy(), "finger_q": d.qpos[self._finger_qadr].copy(),
                "finger_v": d.qvel[self._finger_dadr].copy(), "finger_u": d.ctrl[self._finger_act].copy(),
                "objects": objs}

    def _restore_state(self, st: dict) -> None:
        d = self._data
        self._init_state()
        d.time = st["time"]
        d.qpos[self._arm_qadr], d.qvel[self._arm_dadr], d.ctrl[self._arm_act] = st["arm_q"], st["arm_v"], st["arm_u"]
        d.qpos[self._finger_qadr] = st["finger_q"]
        d.qvel[self._finger_dadr] = st["finger_v"]
        d.ctrl[self._finger_act] = st["finger_u"]
        for oid, (q, v) in st["objects"].items():
            if oid in self._obj_qadr:
                a, dv = self._obj_qadr[oid], self._obj_dadr[oid]
                d.qpos[a:a + 7], d.qvel[dv:dv + 6] = q, v

    # -- basic access ----------------------------------------------------------------
    @property
    def model(self) -> mujoco.MjModel:
        return self._model

    @property
    def data(self) -> mujoco.MjData:
        return self._data

    @property
    def object_ids(self) -> tuple[str, ...]:
        return tuple(self._obj_ids)

    def _check_id(self, object_id: str, field: str = "object_id") -> str:
        if object_id not in self._specs:
            known = ", ".join(self._obj_ids) or "none"
            raise SceneError(field, f"no object {object_id!r} in the world (objects: {known})")
        return object_id

    def spec(self, object_id: str) -> ObjectSpec:
        """The object's spec with its current pose."""
        self._check_id(object_id)
        pos, yaw = self.object_pose(object_id)
        return replace(self._specs[object_id], position=(float(pos[0]), float(pos[1]), float(pos[2])), yaw=yaw)

    @property
    def object_specs(self) -> dict[str, ObjectSpec]:
        """Every object's spec with its current pose (position = box centre, yaw)."""
        return {oid: self.spec(oid) for oid in self._obj_ids}

    def object_pose(self, object_id: str) -> tuple[np.ndarray, float]:
        """(position of the box centre, yaw) of an object, from physics."""
        self._check_id(object_id)
        b = self._obj_body[object_id]
        return self._data.xpos[b].copy(), yaw_of_matrix(self._data.xmat[b].reshape(3, 3))

    def object_rotation(self, object_id: str) -> np.ndarray:
        self._check_id(object_id)
        return self._data.xmat[self._obj_body[object_id]].reshape(3, 3).copy()

    def object_z_range(self, object_id: str) -> tuple[float, float]:
        """(lowest, highest) world z of the object's box at its current orientation."""
        pos, _ = self.object_pose(object_id)
        h = rotated_half_extent(self.object_rotation(object_id), np.asarray(self._specs[object_id].size) / 2)
        return float(pos[2] - h[2]), float(pos[2] + h[2])

    def object_rect(self, object_id: str) -> tuple[float, float, float, float, float]:
        """Current footprint rectangle ``(cx, cy, yaw, hx, hy)`` (see :func:`spec_rect`)."""
        pos, yaw = self.object_pose(object_id)
        return spec_rect(self._specs[object_id], (pos[0], pos[1]), yaw)

    def velocity(self, object_id: str) -> np.ndarray:
        """Linear velocity of the object's free joint (world, m/s)."""
        self._check_id(object_id)
        v = self._obj_dadr[object_id]
        return self._data.qvel[v:v + 3].copy()

    # -- robot access ------------------------------------------------------------------
    @property
    def arm_qpos(self) -> np.ndarray:
        return self._data.qpos[self._arm_qadr].copy()

    @property
    def arm_qvel(self) -> np.ndarray:
        return self._data.qvel[self._arm_dadr].copy()

    @property
    def arm_ctrl(self) -> np.ndarray:
        return self._data.ctrl[self._arm_act].copy()

    def set_arm_ctrl(self, q) -> None:
        self._data.ctrl[self._arm_act] = q

    def set_arm_qpos(self, q) -> None:
        """Teleport the arm to joint angles ``q`` (and hold them); for tests and set-up."""
        q = np.asarray(q, dtype=float)
        if q.shape != (6,):
            raise ConfigError("q", f"expected 6 joint angles, got shape {q.shape}")
        self._data.qpos[self._arm_qadr] = q
        self._data.qvel[self._arm_dadr] = 0.0
        self._data.ctrl[self._arm_act] = q
        mujoco.mj_forward(self._model, self._data)

    @property
    def finger_qpos(self) -> np.ndarray:
        return self._data.qpos[self._finger_qadr].copy()

    @property
    def finger_qvel(self) -> np.ndarray:
        return self._data.qvel[self._finger_dadr].copy()

    def gripper_opening(self) -> float:
        """Jaw opening (gap between the pads, m) = sum of the two finger travels."""
        return float(self._data.qpos[self._finger_qadr].sum())

    def set_gripper_ctrl(self, opening: float) -> None:
        """Command a jaw opening in [0, 2 FINGER_TRAVEL] (each finger travels half)."""
        half = float(np.clip(opening / 2.0, 0.0, FINGER_TRAVEL))
        self._data.ctrl[self._finger_act] = half

    def site_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """(position, rotation matrix) of a site, e.g. ``TCP_SITE`` or ``WRIST_CAMERA_SITE``."""
        i = mujoco.mj_name2id(self._model, mujoco.mjtObj.mjOBJ_SITE, name)
        if i < 0:
            raise SceneError("site", f"no site {name!r}")
        return self._data.site_xpos[i].copy(), self._data.site_xmat[i].reshape(3, 3).copy()

    def tcp_pose(self) -> tuple[np.ndarray, np.ndarray]:
        return self._data.site_xpos[self._tcp].copy(), self._data.site_xmat[self._tcp].reshape(3, 3).copy()

    # -- contacts ----------------------------------------------------------------------
    def contact_geoms(self) -> np.ndarray:
        """(ncon, 2) geom ids of the current contacts."""
        n = self._data.ncon
        if n == 0:
            return np.zeros((0, 2), dtype=int)
        return np.asarray(self._data.contact.geom[:n]).reshape(n, 2)

    def _touching(self, pairs: np.ndarray, geom_id: int) -> set[int]:
        """Indices of objects in contact with ``geom_id``."""
        out: set[int] = set()
        for col, other in ((0, 1), (1, 0)):
            sel = pairs[pairs[:, col] == geom_id, other]
            out.update(int(k) for k in self._geom_obj[sel] if k >= 0)
        return out

    def objects_touching(self, object_id: str) -> tuple[str, ...]:
        """Ids of objects in contact with ``object_id``; ``"table"`` and ``"robot"`` stand
        for the table top and any robot geom."""
        k = self._obj_ids.index(self._check_id(object_id))
        pairs = self.contact_geoms()
        out: set[str] = set()
        for a, b in pairs:
            for g, h in ((a, b), (b, a)):
                if self._geom_obj[g] == k:
                    if h == self._table:
                        out.add("table")
                    elif self._robot_geom[h]:
                        out.add("robot")
                    elif self._geom_obj[h] >= 0 and self._geom_obj[h] != k:
                        out.add(self._obj_ids[self._geom_obj[h]])
        return tuple(sorted(out))

    def between_fingers(self) -> tuple[str, ...]:
        """Ids of objects touching both pads, nearest the TCP first."""
        pairs = self.contact_geoms()
        both = self._touching(pairs, self._pad[0]) & self._touching(pairs, self._pad[1])
        tcp = self._data.site_xpos[self._tcp]
        ids = [self._obj_ids[k] for k in both]
        return tuple(sorted(ids, key=lambda i: float(np.linalg.norm(self._data.xpos[self._obj_body[i]] - tcp))))

    def held_object(self, *, min_lift: float = 0.005) -> str | None:
        """The object in the gripper, decided by physics: it touches both finger pads, does
        not touch the table, and either touches nothing but the robot or its lowest box
        point is more than ``min_lift`` above the table top (resting on another object while
        still gripped). None when nothing is held."""
        for oid in self.between_fingers():
            touching = self.objects_touching(oid)
            if "table" in touching:
                continue
            if set(touching) <= {"robot"} or self.object_z_range(oid)[0] > TABLE_TOP_Z + min_lift:
                return oid
        return None

    def robot_collisions(self, *, ignore_objects: Iterable[str] = (), pad_objects: Iterable[str] = (),
                         ignore_pads_on_table: bool = True) -> list[tuple[str, str]]:
        """Contacts between robot geoms and the world (table or objects), as (robot geom
        name, other) pairs. Left out: any contact with an object in ``ignore_objects`` (the
        held one), finger-pad contacts with an object in ``pad_objects`` (the one being
        grasped) and, when ``ignore_pads_on_table``, finger pads touching the table top (a
        low grasp may brush it)."""
        pairs = self.contact_geoms()
        if len(pairs) == 0:
            return []
        rob = self._robot_geom[pairs]
        sel = rob[:, 0] ^ rob[:, 1]
        if not sel.any():
            return []
        pairs = pairs[sel]
        rob_side = np.where(rob[sel, 0], pairs[:, 0], pairs[:, 1])
        other = np.where(rob[sel, 0], pairs[:, 1], pairs[:, 0])
        keep = np.ones(len(pairs), dtype=bool)
        if ignore_pads_on_table:
            keep &= ~(np.isin(rob_side, self._pad) & (other == self._table))
        skip = [self._obj_ids.index(o) for o in ignore_objects if o in self._specs]
        if skip:
            keep &= ~np.isin(self._geom_obj[other], skip)
        pad_ok = [self._obj_ids.index(o) for o in pad_objects if o in self._specs]
        if pad_ok:
            keep &= ~(np.isin(rob_side, self._pad) & np.isin(self._geom_obj[other], pad_ok))
        out = []
        m = self._model
        for g, h in zip(rob_side[keep], other[keep]):
            name = "table" if h == self._table else (
                self._obj_ids[self._geom_obj[h]] if self._geom_obj[h] >= 0 else str(m.geom(h).name))
            out.append((str(m.geom(g).name), name))
        return out

    # -- stepping ----------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance physics by ``n`` steps with the current controls."""
        mujoco.mj_step(self._model, self._data, nstep=int(n))

    def settle(self, steps: int = 200) -> None:
        """Step ``steps`` times with the current controls (objects come to rest)."""
        if steps > 0:
            self.step(steps)

    def warnings(self) -> dict[str, int]:
        """MuJoCo warning counters that are non-zero (mjtWarning name -> count)."""
        out = {}
        for i, n in enumerate(self._data.warning.number):
            if n:
                out[mujoco.mjtWarning(i).name] = int(n)
        return out

    # -- editing ---------------------------------------------------------------------
    def set_object_pose(self, object_id: str, position, yaw: float | None = None) -> None:
        """Teleport an object: ``position`` is (x, y) (resting upright on the table) or
        (x, y, z) (box centre); ``yaw`` None keeps the current heading. Velocity is zeroed."""
        self._check_id(object_id)
        p = [float(v) for v in position]
        if len(p) not in (2, 3) or not all(math.isfinite(v) for v in p):
            raise SceneError("position", f"expected (x, y) or (x, y, z) finite numbers, got {position!r}")
        if yaw is None:
            yaw = self.object_pose(object_id)[1]
        if not math.isfinite(yaw):
            raise SceneError("yaw", f"must be finite, got {yaw!r}")
        if len(p) == 2:
            p.append(TABLE_TOP_Z + self._specs[object_id].size[2] / 2)
        a, v = self._obj_qadr[object_id], self._obj_dadr[object_id]
        self._data.qpos[a:a + 3] = p
        self._data.qpos[a + 3:a + 7] = yaw_quat(yaw)
        self._data.qvel[v:v + 6] = 0.0
        mujoco.mj_forward(self._model, self._data)

    def add_object(self, spec: ObjectSpec) -> None:
        """Add an object (recompiles; the state of everything else carries over)."""
        spec = _validate_spec(spec, "spec")
        if spec.id in self._specs:
            raise SceneError("spec.id", f"an object {spec.id!r} already exists")
        state = self._capture_state()
        self._specs[spec.id] = spec
        self._compile(state)

    def remove_object(self, object_id: str) -> ObjectSpec:
        """Remove an object (recompiles); returns its spec with the pose it had."""
        removed = self.spec(object_id)
        state = self._capture_state()
        del self._specs[object_id]
        self._compile(state)
        return removed

    def copy(self) -> "World":
        """An independent world in the same state."""
        w = World.__new__(World)
        w.seed, w.timestep, w.version = self.seed, self.timestep, 0
        w._specs = dict(self._specs)
        w._compile(self._capture_state())
        return w

    # -- observation -------------------------------------------------------------------
    def camera_extrinsics(self, name: str) -> np.ndarray:
        """4x4 world-from-camera transform in OpenCV optical axes (x right, y down, z
        forward) of the MuJoCo camera ``name`` at the current state."""
        i = mujoco.mj_name2id(self._model, mujoco.mjtObj.mjOBJ_CAMERA, name)
        if i < 0:
            raise SceneError("camera", f"no camera {name!r}; cameras: {EXTERNAL_CAMERA}, {WRIST_CAMERA}")
        T = np.eye(4)
        T[:3, :3] = opencv_from_mujoco_camera(self._data.cam_xmat[i].reshape(3, 3))
        T[:3, 3] = self._data.cam_xpos[i]
        return T

    def camera_intrinsics(self, name: str, *, width: int = CAMERA_WIDTH, height: int = CAMERA_HEIGHT) -> Intrinsics:
        """Pinhole intrinsics of camera ``name`` at a render size (see :func:`intrinsics_from_fovy`)."""
        i = mujoco.mj_name2id(self._model, mujoco.mjtObj.mjOBJ_CAMERA, name)
        if i < 0:
            raise SceneError("camera", f"no camera {name!r}")
        return intrinsics_from_fovy(float(self._model.cam_fovy[i]), width, height)

    def scene_camera(self, name: str) -> Camera:
        T = self.camera_extrinsics(name)
        return Camera(name=name, extrinsics=tuple(tuple(float(v) for v in row) for row in T),
                      intrinsics=self.camera_intrinsics(name))

    def ground_truth_scene(self, *, cameras: Sequence[str] = (EXTERNAL_CAMERA, WRIST_CAMERA)) -> Scene:
        """The true scene as ``refguard.scene/v1`` would state it: every object's box centre,
        size, yaw, label (lexicon name) and colour, confidence and visibility 1, the two
        cameras' extrinsics / intrinsics, and the physically held object. A round object
        (:data:`catalog.ROUND_SHAPES`: a disc's footprint, which has no heading) is stated
        axis-aligned, yaw 0, whatever its body turned to -- the same box as :func:`spec_rect`
        and the sim perception's (:func:`refguard.sim.perception.complete_round_box`)."""
        nodes = []
        for oid in self._obj_ids:
            s = self._specs[oid]
            pos, yaw = self.object_pose(oid)
            if s.shape in catalog.ROUND_SHAPES:
                yaw = 0.0
            attrs = (("color", s.color),) if s.color else ()
            nodes.append(ObjectNode(id=oid, category=catalog.scene_label(s.category),
                                    position=(float(pos[0]), float(pos[1]), float(pos[2])),
                                    size=(float(s.size[0]), float(s.size[1]), float(s.size[2])),
                                    yaw=float(yaw), attributes=attrs, graspable=s.graspable,
                                    receptacle=s.receptacle))
        return Scene(objects=tuple(nodes), cameras=tuple(self.scene_camera(c) for c in cameras),
                     held=self.held_object())

    def __repr__(self) -> str:
        return f"World({len(self._obj_ids)} objects, seed={self.seed}, t={self._data.time:.3f}s)"

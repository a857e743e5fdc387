"""Perception from pixels: rendered RGB-D and instance masks -> a ``refguard.scene/v1`` Scene.

Pipeline for one observation (:meth:`Perception.observe`):

1. For each camera (``external``, ``wrist``): render RGB, depth and segmentation
   (:mod:`refguard.sim.render`) and map each pixel's geom to its object (body
   ``obj_<id>``, see :mod:`refguard.sim.types`).
2. Segment (:class:`~refguard.sim.segmenter.SimSegmenter` by default: exact instance masks
   with their ids) and measure **visibility** per camera as
   ``nu_c = visible pixels / unoccluded pixels``. The unoccluded count comes from rendering
   the object *alone* (its geoms copied into an empty scene) through an off-axis frustum
   covering only its projected bounding box, so it costs about 1 ms per object and counts
   the part of the object that falls outside the image too (truncation lowers visibility).
   The object's visibility is the best view's, ``nu = max_c nu_c``.
3. Erode the masks, subsample them on a regular pixel grid, apply the sensor noise of
   :class:`NoiseConfig` to the sampled depth and colour values (the same per-pixel
   statistics as noising whole images, at a fraction of the cost; the images kept in the
   :class:`Observation` are the renderer's, noise-free), back-project the depth with the
   intrinsics
   (``p_c = z ((u - cx)/fx, (v - cy)/fy, 1)``, pixel centres at +0.5), transform them to
   the world with the camera's extrinsics and **fuse** the views by concatenating the
   points of the same instance id.
4. The simulated detector (:func:`~refguard.sim.detector.detect`) turns each object's
   evidence into a label, score and visibility, or drops it; the colour attribute is named
   from the mask's pixels (:func:`~refguard.sim.detector.name_color`) in the view that
   sees the object best lit (:func:`best_lit_samples`).
5. **Fit a box** to each detected object's points (:func:`fit_box`): yaw from the
   minimum-area rectangle of the points' footprint (rotating calipers over the convex hull,
   long side = local x, yaw in (-pi/2, pi/2]), extents along the rectangle's axes from
   its extreme points (a few strays ignored), top from the highest points (a trimmed
   quantile) and bottom from the support under the
   object, because the underside is never seen: the table (z = 0) or, when the object
   sits inside another detected object's footprint (a plate, a bowl), that object's
   height around it (:func:`support_height`); the held object keeps its lowest seen point as bottom.
   A round object (by its label: fruit, bowl, cup, can) is completed to its disc from the
   near side the cameras see (:func:`complete_round_box`): an axis-aligned square; a
   centrally symmetric elongated one (potato, lemon, cucumber) by mirroring the seen half
   through the midpoint of its silhouette's tangent points (:func:`complete_symmetric_box`).

Object ids in the scene are the sim body ids (``obj_<id>`` -> ``<id>``), so perception can
be matched to ground truth; the category is the detector's label and may be wrong.

Cost: one two-camera observation of an 8-object simulated tabletop takes about 150 ms
of CPU time (2-core machine, llvmpipe), most of it in the rasteriser; building the
renderer for a new model about 15 ms.
"""

from __future__ import annotations

import logging
import math
import zlib
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np
from scipy import ndimage
from scipy.spatial import ConvexHull, QhullError, cKDTree

from ..errors import ConfigError
from ..frames import transform_points
from ..scene import Camera, Intrinsics, ObjectNode, Scene
from .camera import intrinsics_for, project, world_from_camera
from .detector import Candidate, Detection, NoiseConfig, category_flags, detect, name_color
from .render import CameraRenderer
from .segmenter import Frame, InstanceMask, Segmenter, SimSegmenter
from .types import CAMERA_HEIGHT, CAMERA_WIDTH, TABLE_TOP_Z, ObjectSpec

logger = logging.getLogger(__name__)

OBJECT_PREFIX = "obj_"


# ----------------------------------------------------------------------------------------
# Box fitting (pure functions)
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class BoxFit:
    """A fitted object box: centre, full extents along its own axes, yaw about z."""

    center: tuple[float, float, float]
    size: tuple[float, float, float]
    yaw: float


def canonical_rectangle(size_xy: Sequence[float], yaw: float) -> tuple[float, float, float]:
    """Return ``(a, b, yaw')`` with ``a >= b`` and ``yaw'`` in (-pi/2, pi/2].

    A rectangle of sides (sx, sy) at yaw equals one of sides (sy, sx) at yaw + pi/2, and
    one at yaw + pi; this picks the representative whose local x is the long side.
    """
    sx, sy = float(size_xy[0]), float(size_xy[1])
    if sy > sx:
        sx, sy, yaw = sy, sx, yaw + math.pi / 2
    yaw = math.atan2(math.sin(yaw), math.cos(yaw))  # (-pi, pi]
    if yaw > math.pi / 2:
        yaw -= math.pi
    elif yaw <= -math.pi / 2:
        yaw += math.pi
    return sx, sy, yaw


def min_area_rectangle(xy: np.ndarray, *, max_points: int = 800) -> tuple[np.ndarray, np.ndarray, float]:
    """Minimum-area rectangle enclosing 2D points: ``(center, (a, b), yaw)``, ``a >= b``.

    Rotating calipers: the optimal rectangle has a side collinear with a convex-hull edge,
    so for every hull edge direction theta the points are rotated by -theta and the
    axis-aligned extents measured; the theta of least area wins. Degenerate input (fewer
    than 3 points, or collinear) falls back to the principal axes. More than
    ``max_points`` points are thinned by a regular stride first (0 = use all).
    """
    pts = np.asarray(xy, dtype=float).reshape(-1, 2)
    if len(pts) == 0:
        raise ValueError("min_area_rectangle: no points")
    if max_points and len(pts) > max_points:
        pts = pts[:: -(-len(pts) // max_points)]
    hull = pts
    if len(pts) >= 3:
        try:
            hull = pts[ConvexHull(pts).vertices]
        except QhullError:
            hull = pts
    if len(hull) < 3:
        return _pca_rectangle(pts)
    edges = np.roll(hull, -1, axis=0) - hull
    theta = np.unique(np.mod(np.arctan2(edges[:, 1], edges[:, 0]), math.pi / 2))
    c, s = np.cos(theta), np.sin(theta)
    # local coordinates of every hull point for every candidate angle: (A, M)
    lx = hull[None, :, 0] * c[:, None] + hull[None, :, 1] * s[:, None]
    ly = -hull[None, :, 0] * s[:, None] + hull[None, :, 1] * c[:, None]
    w = lx.max(axis=1) - lx.min(axis=1)
    h = ly.max(axis=1) - ly.min(axis=1)
    k = int(np.argmin(w * h))
    cxl = 0.5 * (lx[k].max() + lx[k].min())
    cyl = 0.5 * (ly[k].max() + ly[k].min())
    ck, sk = c[k], s[k]
    center = np.array([cxl * ck - cyl * sk, cxl * sk + cyl * ck])
    a, b, yaw = canonical_rectangle((w[k], h[k]), float(theta[k]))
    return center, np.array([a, b]), yaw


def _pca_rectangle(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    mean = pts.mean(axis=0)
    d = pts - mean
    if len(pts) < 2 or not np.any(d):
        return mean, np.zeros(2), 0.0
    _, _, vt = np.linalg.svd(d, full_matrices=False)
    yaw = math.atan2(vt[0, 1], vt[0, 0])
    c, s = math.cos(yaw), math.sin(yaw)
    lx, ly = d @ np.array([c, s]), d @ np.array([-s, c])
    center = mean + np.array([c, s]) * 0.5 * (lx.max() + lx.min()) + np.array([-s, c]) * 0.5 * (ly.max() + ly.min())
    a, b, yaw = canonical_rectangle((lx.max() - lx.min(), ly.max() - ly.min()), yaw)
    return center, np.array([a, b]), yaw


def _trimmed_extent(v: np.ndarray, trim: int) -> tuple[float, float]:
    """The ``trim + 1``-th smallest and largest of ``v`` (0: min / max)."""
    k = min(int(trim), (len(v) - 1) // 2)
    if k <= 0:
        return float(v.min()), float(v.max())
    part = np.partition(v, (k, len(v) - 1 - k))
    return float(part[k]), float(part[len(v) - 1 - k])


def fit_box(points: np.ndarray, *, support_z: float = TABLE_TOP_Z, quantile: float = 0.0,
            float_gap: float = math.inf, min_extent: float = 0.005, yaw: float | None = None,
            edge_trim: int | None = None) -> BoxFit:
    """Fit an object box to its fused world points (N, 3).

    yaw from :func:`min_area_rectangle` of the points' (x, y); along the rectangle's axes
    the extents are the ``quantile`` and ``1 - quantile`` quantiles of the points'
    coordinates (0 = min/max; a small value trims depth-noise outliers), or, when
    ``edge_trim`` is given, the ``edge_trim + 1``-th smallest and largest coordinates: a
    fixed number of stray points is ignored without the quantile's inward bias (the points
    thin out toward a rounded edge -- an ellipsoid's tip, a sphere's rim -- so a 1 %
    quantile cuts several millimetres off a side; measured over 30 sim S1 scenes the
    footprints came out 5 mm a side small on average with it, 1-2 mm without). Height:
    ``top = Q_{1-q}(z)``, ``bottom = support_z`` (the underside is never seen, so the box
    stands on its support even when only its top is visible) unless the lowest points
    ``Q_q(z)`` are more than ``float_gap`` above the support (off by default; perception
    passes the held object's own lowest point as its support instead), then
    ``bottom = Q_q(z)``. Every extent is at least ``min_extent``. Pass ``yaw`` to reuse a
    rectangle already fitted to these points.
    """
    P = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(P) == 0:
        raise ValueError("fit_box: no points")
    if not 0.0 <= quantile < 0.5:
        raise ValueError(f"fit_box: quantile must be in [0, 0.5), got {quantile}")
    if yaw is None:
        _, _, yaw = min_area_rectangle(P[:, :2])
    c, s = math.cos(yaw), math.sin(yaw)
    lx = P[:, 0] * c + P[:, 1] * s
    ly = -P[:, 0] * s + P[:, 1] * c
    qs = (quantile, 1.0 - quantile)
    if edge_trim is not None:
        x0, x1 = _trimmed_extent(lx, edge_trim)
        y0, y1 = _trimmed_extent(ly, edge_trim)
    else:
        x0, x1 = np.quantile(lx, qs) if quantile > 0 else (lx.min(), lx.max())
        y0, y1 = np.quantile(ly, qs) if quantile > 0 else (ly.min(), ly.max())
    z0, z1 = np.quantile(P[:, 2], qs) if quantile > 0 else (P[:, 2].min(), P[:, 2].max())
    bottom = float(support_z) if z0 - support_z <= float_gap else float(z0)
    top = max(float(z1), bottom + min_extent)
    sx, sy = max(x1 - x0, min_extent), max(y1 - y0, min_extent)
    cl = (0.5 * (x0 + x1), 0.5 * (y0 + y1))
    cx, cy = cl[0] * c - cl[1] * s, cl[0] * s + cl[1] * c
    a, b, yaw2 = canonical_rectangle((sx, sy), yaw)
    return BoxFit((float(cx), float(cy), 0.5 * (bottom + top)), (float(a), float(b), top - bottom), yaw2)


def complete_round_box(box: BoxFit, points: np.ndarray, toward: np.ndarray) -> BoxFit:
    """The footprint of a round object (a disc: fruit, bowls, cups, cans) from a partial view.

    From where the cameras stand only the near side of a round object is seen: the points'
    extent across the line of sight is its diameter (the silhouette), but along it the far
    half is hidden, so a plain fit is short on that side and its centre is pulled toward
    the cameras (measured in the sim: up to 19 mm short, centres 7-10 mm off for
    peppers, apples and tomatoes). With ``toward`` the horizontal direction from the object to
    the cameras that saw it, the diameter is ``D = max`` of the points' extents across and
    along it, the centre sits ``D / 2`` behind the nearest point along it and at the middle of
    the extent across, and the box is the disc's bounding square, axis-aligned (yaw 0: a
    disc has no heading; the world states round objects the same way, see
    :func:`refguard.sim.world.spec_rect`). Height is kept. ``toward`` of zero length: the
    square about the fitted centre.
    """
    P = np.asarray(points, dtype=float).reshape(-1, 3)[:, :2]
    d = np.asarray(toward, dtype=float)[:2]
    n = float(np.linalg.norm(d))
    if n < 1e-9 or len(P) == 0:
        D = max(box.size[0], box.size[1])
        return BoxFit(box.center, (D, D, box.size[2]), 0.0)
    d = d / n
    q = np.array([-d[1], d[0]])
    t, v = P @ d, P @ q
    D = max(float(t.max() - t.min()), float(v.max() - v.min()), box.size[1])
    c = (float(t.max()) - D / 2) * d + 0.5 * (float(v.max()) + float(v.min())) * q
    return BoxFit((float(c[0]), float(c[1]), box.center[2]), (D, D, box.size[2]), 0.0)


def complete_symmetric_box(box: BoxFit, points: np.ndarray, toward: np.ndarray, *, extreme: int = 5,
                           edge_trim: int = 0) -> BoxFit:
    """The footprint of a centrally symmetric object (an ellipsoid: a potato, a lemon, a
    cucumber) from a partial view. Its far side is hidden from the cameras, so a plain fit is
    short there, centred toward them and often turned. For a centrally symmetric convex
    footprint the two points that stick out furthest across the line of sight (the
    silhouette's tangent points, which the cameras see) are mirror images through the
    centre, so the centre is their midpoint (each taken as the mean of the ``extreme``
    outermost points); the seen points mirrored through it give the whole footprint, and the
    box is fitted to both (:func:`min_area_rectangle`, extents with ``edge_trim``). Height
    is kept; ``toward`` (the horizontal direction to the cameras) of zero length: ``box``.
    """
    P = np.asarray(points, dtype=float).reshape(-1, 3)[:, :2]
    d = np.asarray(toward, dtype=float)[:2]
    n = float(np.linalg.norm(d))
    k = max(1, int(extreme))
    if n < 1e-9 or len(P) < 2 * k + 3:
        return box
    d = d / n
    v = P @ np.array([-d[1], d[0]])
    order = np.argsort(v)
    c = 0.5 * (P[order[:k]].mean(axis=0) + P[order[-k:]].mean(axis=0))
    U = np.vstack([P, 2 * c - P])
    _, _, yaw = min_area_rectangle(U)
    cs, sn = math.cos(yaw), math.sin(yaw)
    lx, ly = U[:, 0] * cs + U[:, 1] * sn, -U[:, 0] * sn + U[:, 1] * cs
    x0, x1 = _trimmed_extent(lx, edge_trim)
    y0, y1 = _trimmed_extent(ly, edge_trim)
    cl = (0.5 * (x0 + x1), 0.5 * (y0 + y1))
    a, b, yaw2 = canonical_rectangle((x1 - x0, y1 - y0), yaw)
    return BoxFit((cl[0] * cs - cl[1] * sn, cl[0] * sn + cl[1] * cs, box.center[2]), (a, b, box.size[2]), yaw2)


def _inside_rectangle(xy: np.ndarray, center, size, yaw: float, *, margin: float = 0.0) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    d = np.atleast_2d(xy) - np.asarray(center)
    lx, ly = d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c
    return (np.abs(lx) <= 0.5 * size[0] + margin) & (np.abs(ly) <= 0.5 * size[1] + margin)


def support_height(center: np.ndarray, size: np.ndarray, yaw: float, z_low: float,
                   others: Sequence[tuple[np.ndarray, tuple[np.ndarray, np.ndarray, float]]], *,
                   table_z: float = TABLE_TOP_Z, margin: float = 0.03, tolerance: float = 0.01,
                   min_points: int = 15, quantile: float = 0.9) -> float:
    """Height of what an object rests on: the table, or another object under it.

    ``others`` holds ``(points, (center, size, yaw))`` of the other objects. Object j can
    support this one if this object's footprint centre lies inside j's footprint
    rectangle (a cube on a plate, a lemon in a bowl). The surface right under the object
    is hidden by it, so j's height is read from its points around the object: those within
    the object's footprint grown by ``margin`` that lie below ``z_low + tolerance`` (the
    object's lowest seen point). With at least ``min_points`` of them the support is their
    ``quantile`` height; the result is the highest such support, never below the table.
    """
    best = table_z
    for Q, (jc, js, jy) in others:
        if len(Q) < min_points or not _inside_rectangle(center, jc, js, jy)[0]:
            continue
        sel = _inside_rectangle(Q[:, :2], center, size, yaw, margin=margin) & (Q[:, 2] < z_low + tolerance)
        if np.count_nonzero(sel) >= min_points:
            best = max(best, float(np.quantile(Q[sel, 2], quantile)))
    return best


# ----------------------------------------------------------------------------------------
# Model bookkeeping
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class ObjectGeometry:
    """Which geoms make up each ``obj_<id>`` body of a model.

    ``ids[k]`` is the object id, ``geoms[k]`` its geom ids, ``lut`` maps a geom id (and -1
    at the end) to the object index or -1, ``corners[k]`` the geoms' AABB corners in each
    geom's frame with ``corner_geom[k]`` the geom each corner belongs to.
    """

    ids: tuple[str, ...]
    bodies: tuple[int, ...]
    geoms: tuple[np.ndarray, ...]
    lut: np.ndarray
    corners: tuple[np.ndarray, ...]
    corner_geom: tuple[np.ndarray, ...]

    @classmethod
    def of(cls, model) -> "ObjectGeometry":
        import mujoco

        obj_body = {}
        for b in range(model.nbody):
            name = model.body(b).name
            if name.startswith(OBJECT_PREFIX) and len(name) > len(OBJECT_PREFIX):
                obj_body[b] = name[len(OBJECT_PREFIX):]
        owner = np.full(model.nbody, -1, dtype=np.int64)
        for b in range(model.nbody):  # parents precede children in MuJoCo's body order
            if b in obj_body:
                owner[b] = b
            elif b > 0:
                owner[b] = owner[model.body_parentid[b]]
        order = sorted(obj_body, key=lambda b: obj_body[b])
        index = {b: k for k, b in enumerate(order)}
        lut = np.full(model.ngeom + 1, -1, dtype=np.int16)
        geoms: list[list[int]] = [[] for _ in order]
        for g in range(model.ngeom):
            ob = owner[model.geom_bodyid[g]]
            if ob >= 0:
                geoms[index[ob]].append(g)
                lut[g] = index[ob]
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
        corners, corner_geom = [], []
        for gs in geoms:
            cs, cg = [], []
            for g in gs:
                aabb = model.geom_aabb[g]
                if int(model.geom_type[g]) == int(mujoco.mjtGeom.mjGEOM_PLANE):
                    continue
                cs.append(aabb[:3] + signs * aabb[3:])
                cg.append(np.full(8, g))
            corners.append(np.concatenate(cs) if cs else np.zeros((0, 3)))
            corner_geom.append(np.concatenate(cg) if cg else np.zeros(0, dtype=int))
        return cls(tuple(obj_body[b] for b in order), tuple(order),
                   tuple(np.array(g, dtype=np.int64) for g in geoms), lut, tuple(corners), tuple(corner_geom))

    def world_corners(self, data, k: int) -> np.ndarray:
        g = self.corner_geom[k]
        if len(g) == 0:
            return np.zeros((0, 3))
        R = data.geom_xmat[g].reshape(-1, 3, 3)
        return data.geom_xpos[g] + np.einsum("nij,nj->ni", R, self.corners[k])


def projected_region(corners_world: np.ndarray, world_from_cam: np.ndarray, intr: Intrinsics, *,
                     margin: int = 2, near: float = 0.02) -> tuple[int, int, int, int] | None:
    """Pixel box ``(u0, v0, u1, v1)`` containing the projection of the given 3D corners
    (not clipped to the image); None if the box misses the image or lies wholly behind
    the camera. If only some corners are behind (or within ``near`` of) the camera the
    whole image is returned."""
    if len(corners_world) == 0:
        return None
    uv, z = project(corners_world, world_from_cam, intr)
    W, H = intr.width, intr.height
    if np.all(z <= near):
        return None  # wholly behind the camera
    if np.any(z <= near):
        return (0, 0, W, H)
    u0 = int(math.floor(uv[:, 0].min())) - margin
    v0 = int(math.floor(uv[:, 1].min())) - margin
    u1 = int(math.ceil(uv[:, 0].max())) + margin
    v1 = int(math.ceil(uv[:, 1].max())) + margin
    if u1 <= 0 or v1 <= 0 or u0 >= W or v0 >= H:
        return None
    return (u0, v0, u1, v1)


def best_lit_samples(per_view: Sequence[np.ndarray], *, min_samples: int = 30, keep: float = 0.75) -> np.ndarray:
    """Colour samples of the views that see the object well lit, concatenated.

    A view's lighting is ``L = Q_75(max(R, G, B))`` of its samples; views with fewer than
    ``min_samples`` samples are ignored (unless all are), and so are views with
    ``L < keep * max L``. Lights are overhead, so a view of an object's underside or
    shaded flank makes a white cup look grey; colour is read where its lit side is seen.
    """
    views = [c for c in per_view if len(c)]
    if not views:
        return np.zeros((0, 3), np.uint8)
    views = [c for c in views if len(c) >= min_samples] or views
    light = [float(np.percentile(c.max(axis=1), 75)) for c in views]
    best = max(light)
    return np.concatenate([c for c, lit in zip(views, light) if lit >= keep * best])


def _clip_region(r, W, H):
    if r is None:
        return None
    return (max(0, r[0]), max(0, r[1]), min(W, r[2]), min(H, r[3]))


def catalog_labels() -> dict[str, str]:
    """Catalogue name -> detector label of :mod:`refguard.sim.catalog` (``{}`` if the
    catalogue is unavailable)."""
    try:
        from . import catalog
    except ImportError:  # pragma: no cover - the catalogue ships with the sim
        return {}
    return {name: c.label for name, c in catalog.CATEGORIES.items()}


def catalog_symmetric_labels() -> frozenset[str]:
    """Detector labels of the catalogue's centrally symmetric elongated categories
    (:data:`catalog.SYMMETRIC_SHAPES`; empty if the catalogue is unavailable)."""
    try:
        from . import catalog
    except ImportError:  # pragma: no cover - the catalogue ships with the sim
        return frozenset()
    return frozenset(catalog.CATEGORIES[c].label for c in catalog.SYMMETRIC_SHAPES)


def catalog_round_labels() -> frozenset[str]:
    """Detector labels of the catalogue's round categories (:data:`catalog.ROUND_SHAPES`;
    empty if the catalogue is unavailable)."""
    try:
        from . import catalog
    except ImportError:  # pragma: no cover - the catalogue ships with the sim
        return frozenset()
    return frozenset(catalog.CATEGORIES[c].label for c in catalog.ROUND_SHAPES)


_RENDERERS: "OrderedDict[tuple, CameraRenderer]" = OrderedDict()
_RENDERER_CACHE_SIZE = 4


def renderer_for(model, width: int = CAMERA_WIDTH, height: int = CAMERA_HEIGHT, **kw) -> CameraRenderer:
    """The shared :class:`CameraRenderer` for ``(model, width, height, options)``.

    The cache keeps the renderers of the :data:`_RENDERER_CACHE_SIZE` most recently used
    models (a world that recompiles its model gets a fresh one); a renderer dropped from
    the cache lives on while a :class:`Perception` still uses it.
    """
    key = (id(model), width, height, tuple(sorted(kw.items())))
    r = _RENDERERS.get(key)
    if r is not None and r.model is model:
        _RENDERERS.move_to_end(key)
        return r
    r = CameraRenderer(model, width=width, height=height, **kw)
    _RENDERERS[key] = r
    while len(_RENDERERS) > _RENDERER_CACHE_SIZE:
        _RENDERERS.popitem(last=False)  # freed when its last user lets go of it
    return r


# ----------------------------------------------------------------------------------------
# Observation
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class CameraView:
    """One camera's share of an observation: the rendered (noise-free) images, the instance image
    (``instances[i, j]`` indexes ``instance_ids``, -1 for no object), the calibration, the
    segmenter's masks and the true per-object visibility in this view."""

    name: str
    rgb: np.ndarray
    depth: np.ndarray
    instances: np.ndarray
    instance_ids: tuple[str, ...]
    intrinsics: Intrinsics
    world_from_camera: np.ndarray
    masks: tuple[InstanceMask, ...]
    visibility: Mapping[str, float]

    def camera(self) -> Camera:
        return Camera(self.name, tuple(tuple(float(x) for x in row) for row in self.world_from_camera),
                      self.intrinsics)

    def instance_mask(self, object_id: str) -> np.ndarray:
        """Full-image boolean mask of ``object_id`` (all False if it is not seen)."""
        if object_id not in self.instance_ids:
            return np.zeros(self.instances.shape, dtype=bool)
        return self.instances == self.instance_ids.index(object_id)


@dataclass(frozen=True, eq=False)
class Observation:
    """One perception step: per-camera views, the detector's reports and the fused scene.

    ``visibility`` is each object's true visibility (best view), detected or not.
    """

    views: tuple[CameraView, ...]
    detections: tuple[Detection, ...]
    scene: Scene
    visibility: Mapping[str, float] = field(default_factory=dict)
    seed: tuple[int, ...] = ()

    def view(self, name: str) -> CameraView:
        for v in self.views:
            if v.name == name:
                return v
        raise KeyError(name)


@dataclass
class _Evidence:
    points: list = field(default_factory=list)
    cams: list = field(default_factory=list)
    colors: list = field(default_factory=list)
    visibility: float = 0.0
    pixels: int = 0
    label: str | None = None
    score: float = 0.0


class Perception:
    """Simulated RGB-D perception for a MuJoCo model following :mod:`refguard.sim.types`.

    ``cameras`` are rendered at ``width`` x ``height``; ``noise`` is the detector noise
    model; ``seed`` seeds every random draw (observation ``n`` of a Perception uses seed
    ``(seed, n)`` unless ``observe(..., seed=k)`` names one). ``segmenter`` defaults to the
    ground-truth :class:`SimSegmenter`; a segmenter that gives no instance ids (SAM 3) is
    fused across views by label and 3D proximity, and its objects get visibility 1.0
    (unknown) and its own scores. Tuning (keyword-only, documented defaults):

    - ``box_quantile`` = 0.0 with zero depth noise, else 0.01: the trimmed height (top);
    - ``edge_trim`` = 0 with zero depth noise, else 3: the footprint's extents ignore this
      many extreme points per side (:func:`fit_box`);
    - ``points_per_view`` = 1500: masks are subsampled on a regular pixel grid to about
      this many 3D points per object and view;
    - ``color_samples`` = 400: pixels per object and view used to name its colour;
    - ``association_radius`` = 0.05 m and ``overlap_fraction`` = 0.2: cross-view merging
      of masks from segmenters that give no ids (see ``_associate``);
    - ``round_labels``: labels of round objects (default: the catalogue's round categories,
      :func:`catalog_round_labels`), whose footprint is completed as a disc's axis-aligned
      bounding square from the partial view (:func:`complete_round_box`);
    - ``symmetric_labels``: labels of centrally symmetric elongated objects (default
      :func:`catalog_symmetric_labels`), completed by mirroring (:func:`complete_symmetric_box`);
    - ``category_labels``: spec category -> the label a perfect detector reports
      (default: the sim catalogue's, e.g. ``bell_pepper`` -> ``pepper``, see
      :func:`catalog_labels`; categories not listed are their own label).
    """

    def __init__(self, model, *, cameras: Sequence[str] = ("external", "wrist"),
                 noise: NoiseConfig | None = None, seed: int = 0, width: int = CAMERA_WIDTH,
                 height: int = CAMERA_HEIGHT, segmenter: Segmenter | None = None,
                 renderer: CameraRenderer | None = None, box_quantile: float | None = None,
                 edge_trim: int | None = None,
                 points_per_view: int = 1500, color_samples: int = 400,
                 association_radius: float = 0.05, overlap_fraction: float = 0.2,
                 category_labels: Mapping[str, str] | None = None, table_z: float = TABLE_TOP_Z,
                 round_labels: Sequence[str] | None = None, symmetric_labels: Sequence[str] | None = None):
        if not cameras:
            raise ConfigError("cameras", "at least one camera is needed")
        if not isinstance(seed, (int, np.integer)) or isinstance(seed, bool):
            raise ConfigError("seed", f"expected an integer, got {seed!r}")
        self.noise = NoiseConfig() if noise is None else noise
        if not isinstance(self.noise, NoiseConfig):
            raise ConfigError("noise", f"expected a NoiseConfig, got {type(noise).__name__}")
        self.cameras = tuple(cameras)
        self.width, self.height = int(width), int(height)
        self.seed = int(seed)
        self.segmenter = SimSegmenter() if segmenter is None else segmenter
        if renderer is not None:
            if renderer.model is not model:
                raise ConfigError("renderer", "was made for another model")
            if (renderer.width, renderer.height) != (self.width, self.height):
                raise ConfigError("renderer", f"renders {renderer.width}x{renderer.height}, "
                                  f"perception asks for {width}x{height}")
        self._bind(model, renderer)
        if box_quantile is None:
            box_quantile = 0.0 if self.noise.depth_sigma_1m == 0 else 0.01
        if not 0.0 <= box_quantile < 0.5:
            raise ConfigError("box_quantile", f"must be in [0, 0.5), got {box_quantile}")
        self.box_quantile = box_quantile
        if edge_trim is None:
            edge_trim = 0 if self.noise.depth_sigma_1m == 0 else 3
        if not isinstance(edge_trim, (int, np.integer)) or isinstance(edge_trim, bool) or edge_trim < 0:
            raise ConfigError("edge_trim", f"must be an integer >= 0, got {edge_trim!r}")
        self.edge_trim = int(edge_trim)
        for name, v in (("points_per_view", points_per_view), ("color_samples", color_samples)):
            if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < 1:
                raise ConfigError(name, f"must be an integer >= 1, got {v!r}")
        for name, x in (("association_radius", association_radius), ("overlap_fraction", overlap_fraction)):
            if not isinstance(x, (int, float)) or not math.isfinite(x) or x <= 0:
                raise ConfigError(name, f"must be a number > 0, got {x!r}")
        self.points_per_view = int(points_per_view)
        self.color_samples = int(color_samples)
        self.association_radius = float(association_radius)
        self.overlap_fraction = float(overlap_fraction)
        self.category_labels = {k.lower(): v.strip().lower() for k, v in
                                (catalog_labels() if category_labels is None else category_labels).items()}
        self.table_z = float(table_z)
        self.round_labels = frozenset(x.strip().lower() for x in (catalog_round_labels() if round_labels is None
                                                                   else round_labels))
        self.symmetric_labels = frozenset(x.strip().lower() for x in (catalog_symmetric_labels()
                                                                       if symmetric_labels is None
                                                                       else symmetric_labels))
        self._count = 0

    def _bind(self, model, renderer: CameraRenderer | None = None) -> None:
        """Attach to ``model``: camera intrinsics, object geometry, renderer."""
        self.model = model
        self.intrinsics = {c: intrinsics_for(model, c, self.width, self.height) for c in self.cameras}
        self.renderer = renderer if renderer is not None else renderer_for(model, self.width, self.height)
        self.geometry = ObjectGeometry.of(model)

    def true_label(self, spec: ObjectSpec) -> str:
        """The label a perfect detector gives ``spec``: ``category_labels[spec.category]``
        if listed, else the category itself (lower case)."""
        c = spec.category.strip().lower()
        return self.category_labels.get(c, c)

    # -- public ------------------------------------------------------------------------
    def perceive(self, data, specs: Mapping[str, ObjectSpec], *, held: str | None = None,
                 seed: int | None = None) -> Scene:
        """The fused :class:`~refguard.scene.Scene` of :meth:`observe`."""
        return self.observe(data, specs, held=held, seed=seed).scene

    def observe(self, data, specs: Mapping[str, ObjectSpec], *, held: str | None = None,
                seed: int | None = None) -> Observation:
        """Render every camera, segment, fuse and fit: one :class:`Observation`.

        ``specs`` maps object id -> :class:`ObjectSpec` (ground truth: categories for the
        detector, flags). Bodies without a spec are ignored. ``held`` is the id of the
        object in the gripper: its box is not stood on the table, and if no camera sees
        it, it is reported from the gripper's knowledge (the body pose and spec size,
        ``memory=True``). ``data`` must be forward-computed (``mj_forward``); if it belongs
        to another model than the one this perception was made for (a world recompiled
        after adding or removing an object), perception re-binds to that model.
        """
        model = getattr(data, "model", self.model)
        if model is not self.model or self.renderer.closed:  # the world recompiled
            self._bind(model)
        specs = self._check_specs(specs, held)
        if seed is None:
            obs_seed = (self.seed, self._count)
            self._count += 1
        elif isinstance(seed, (int, np.integer)) and not isinstance(seed, bool) and seed >= 0:
            obs_seed = (self.seed, int(seed))
        else:
            raise ConfigError("seed", f"expected a non-negative integer, got {seed!r}")
        geo = self.geometry
        use = [k for k, oid in enumerate(geo.ids) if oid in specs]
        labels = tuple(self.true_label(specs[oid]) if oid in specs else "" for oid in geo.ids)
        prompts = tuple(sorted({labels[k] for k in use}))
        sim_ids = isinstance(self.segmenter, SimSegmenter)
        corners = {k: geo.world_corners(data, k) for k in use}
        evidence: dict[str, _Evidence] = {}
        loose: list[tuple[str, InstanceMask, np.ndarray, np.ndarray]] = []
        views = []
        for ci, cam in enumerate(self.cameras):
            view = self._observe_camera(data, ci, cam, obs_seed, use, labels, prompts, corners, evidence, loose)
            views.append(view)
        if loose:
            self._associate(loose, evidence)
        truth_vis = {geo.ids[k]: float(evidence[geo.ids[k]].visibility) if geo.ids[k] in evidence else 0.0
                     for k in use}
        detections = self._detect(evidence, specs, obs_seed, sim_ids)
        scene = self._build_scene(data, detections, evidence, specs, held, tuple(v.camera() for v in views))
        return Observation(tuple(views), tuple(detections), scene, truth_vis, obs_seed)

    # -- steps -------------------------------------------------------------------------
    def _check_specs(self, specs, held):
        if not isinstance(specs, Mapping):
            raise ConfigError("specs", f"expected a mapping id -> ObjectSpec, got {type(specs).__name__}")
        ids = set(self.geometry.ids)
        for oid, spec in specs.items():
            if not isinstance(spec, ObjectSpec):
                raise ConfigError(f"specs[{oid}]", f"expected an ObjectSpec, got {type(spec).__name__}")
            if oid not in ids:
                raise ConfigError(f"specs[{oid}]", f"the model has no body '{OBJECT_PREFIX}{oid}'")
        if held is not None and held not in specs:
            raise ConfigError("held", f"'{held}' is not the id of any object spec")
        return specs

    def _observe_camera(self, data, ci, cam, obs_seed, use, labels, prompts, corners, evidence, loose):
        geo, intr = self.geometry, self.intrinsics[cam]
        W, H = intr.width, intr.height
        T = world_from_camera(self.model, data, cam)
        regions_full: list = [None] * len(geo.ids)
        for k in use:
            regions_full[k] = projected_region(corners[k], T, intr)
        regions = tuple(_clip_region(r, W, H) for r in regions_full)
        # no object projects into this view (a wrist camera looking away): skip segmentation
        rv = self.renderer.render(data, cam, segmentation=any(r is not None for r in regions))
        if rv.geom_ids is None:
            instances = np.full((H, W), -1, dtype=np.int16)
        else:
            instances = geo.lut[rv.geom_ids]
        frame = Frame(cam, rv.rgb, rv.depth, instances, geo.ids, labels, regions)
        masks = self.segmenter.segment(frame, prompts)
        vis: dict[str, float] = {}
        with_id = [m for m in masks if m.instance_id is not None and m.instance_id in geo.ids]
        if with_id:
            ks = [geo.ids.index(m.instance_id) for m in with_id]
            counts = self.renderer.isolated_pixel_counts(data, cam, [geo.geoms[k] for k in ks],
                                                         [regions_full[k] for k in ks])
            for m, k, n in zip(with_id, ks, counts):
                vis[m.instance_id] = float(min(1.0, m.area / n)) if n > 0 else 0.0
        for j, m in enumerate(masks):
            key = m.instance_id if m.instance_id is not None else f"#{j}"
            rng = np.random.default_rng([*obs_seed, 7919 + ci, zlib.crc32(key.encode("utf-8"))])
            pts, cols = self._mask_evidence(m, rv.depth, rv.rgb, intr, T, rng)
            if m.instance_id is not None and m.instance_id in geo.ids:
                ev = evidence.setdefault(m.instance_id, _Evidence())
                ev.points.append(pts)
                ev.cams.append(T[:3, 3].copy())
                ev.colors.append(cols)
                ev.visibility = max(ev.visibility, vis.get(m.instance_id, 0.0))
                ev.pixels = max(ev.pixels, m.area)
                ev.label = ev.label or m.label
                ev.score = max(ev.score, m.score)
            else:
                loose.append((cam, m, pts, cols))
        return CameraView(cam, rv.rgb, rv.depth, instances, geo.ids, intr, T, tuple(masks), vis)

    def _mask_evidence(self, m: InstanceMask, depth, rgb, intr, T, rng):
        """3D points and colour samples of one mask, with the sensor noise applied to the
        sampled pixels (the same statistics as noising whole images, at a fraction of the
        cost): depth ``z + sigma_1m z^2 n`` with ``depth_dropout`` holes, colour
        ``+ N(0, rgb_sigma^2)``."""
        noise = self.noise
        mask = m.mask
        if noise.mask_erosion_px > 0 and min(mask.shape) > 2 * noise.mask_erosion_px:
            eroded = ndimage.binary_erosion(mask, iterations=noise.mask_erosion_px)
            if np.count_nonzero(eroded) >= 10:
                mask = eroded
        r, c = np.nonzero(mask)
        r = r + m.bbox[1]
        c = c + m.bbox[0]
        n = len(r)
        if n == 0:
            return np.zeros((0, 3)), np.zeros((0, 3), np.uint8)
        stride = max(1, int(math.sqrt(n / max(1, self.points_per_view))))
        if stride > 1:
            sel = (r % stride == 0) & (c % stride == 0)
            rs, cs = r[sel], c[sel]
        else:
            rs, cs = r, c
        z = depth[rs, cs].astype(np.float64)
        ok = z > 0
        if noise.depth_dropout > 0:
            ok &= rng.random(len(z)) >= noise.depth_dropout
        rs, cs, z = rs[ok], cs[ok], z[ok]
        if noise.depth_sigma_1m > 0 and len(z):
            z = z + noise.depth_sigma(z) * rng.standard_normal(len(z))
        x = (cs + 0.5 - intr.cx) / intr.fx * z
        y = (rs + 0.5 - intr.cy) / intr.fy * z
        pts = transform_points(T, np.stack([x, y, z], axis=1)) if len(z) else np.zeros((0, 3))
        step = max(1, n // max(1, self.color_samples))
        cols = rgb[r[::step], c[::step]]
        if noise.rgb_sigma > 0:
            cols = np.clip(cols + noise.rgb_sigma * rng.standard_normal(cols.shape), 0, 255).astype(np.uint8)
        return pts, cols

    def _associate(self, loose, evidence):
        """Fuse id-less masks across views: a mask joins a group (an object seen in other
        views) with the same label when at least ``overlap_fraction`` of its points lie
        within ``association_radius / 5`` of the group's points, or when their median
        centroids are within ``association_radius``; otherwise it starts a new object."""
        groups: list[dict] = []
        near = self.association_radius / 5
        for cam, m, pts, cols in loose:
            if len(pts) == 0:
                continue
            cen = np.median(pts, axis=0)
            probe = pts[:: max(1, len(pts) // 300)]
            best, best_score = None, 0.0
            for g in groups:
                if g["label"] != (m.label or "object") or cam in g["cams"]:
                    continue
                d, _ = g["tree"].query(probe, distance_upper_bound=near)
                score = float(np.isfinite(d).mean())
                if np.linalg.norm(g["center"] - cen) <= self.association_radius:
                    score = max(score, 1.0)
                if score >= self.overlap_fraction and score > best_score:
                    best, best_score = g, score
            if best is None:
                best = {"label": m.label or "object", "cams": set(), "center": cen, "items": [], "points": pts}
                groups.append(best)
            else:
                best["points"] = np.vstack([best["points"], pts])
                best["center"] = np.median(best["points"], axis=0)
            best["tree"] = cKDTree(best["points"])
            best["cams"].add(cam)
            best["items"].append((m, pts, cols))
        counters: dict[str, int] = {}
        groups.sort(key=lambda g: (g["label"], g["center"][1], g["center"][0]))
        for g in groups:
            counters[g["label"]] = counters.get(g["label"], 0) + 1
            oid = f"{g['label']}_{counters[g['label']]}"
            while oid in evidence:
                counters[g["label"]] += 1
                oid = f"{g['label']}_{counters[g['label']]}"
            ev = evidence.setdefault(oid, _Evidence(label=g["label"], visibility=1.0))
            for m, pts, cols in g["items"]:
                ev.points.append(pts)
                ev.colors.append(cols)
                ev.pixels = max(ev.pixels, m.area)
                ev.score = max(ev.score, m.score)

    def _detect(self, evidence, specs, obs_seed, sim_ids) -> list[Detection]:
        cands, direct = [], []
        for oid in sorted(evidence):
            ev = evidence[oid]
            cols = best_lit_samples(ev.colors)
            color = name_color(cols) if len(cols) else None
            if oid in specs and sim_ids:
                cands.append(Candidate(oid, self.true_label(specs[oid]), ev.visibility, ev.pixels, color))
            else:
                direct.append(Detection(oid, (ev.label or "object").lower(), (ev.label or "object").lower(),
                                        float(np.clip(ev.score, 0, 1)), float(np.clip(ev.visibility, 0, 1)),
                                        color))
        return sorted(detect(cands, self.noise, obs_seed) + direct, key=lambda d: d.instance_id)

    def _build_scene(self, data, detections, evidence, specs, held, cameras) -> Scene:
        pts = {d.instance_id: np.concatenate(evidence[d.instance_id].points) for d in detections}
        pts = {k: v for k, v in pts.items() if len(v) >= 3}
        q = self.box_quantile
        rects = {k: min_area_rectangle(P[:, :2]) for k, P in pts.items()}
        nodes = []
        for d in detections:
            if d.instance_id not in pts:
                continue
            P = pts[d.instance_id]
            z_low = float(np.quantile(P[:, 2], q)) if q > 0 else float(P[:, 2].min())
            if d.instance_id == held:
                support = z_low
            else:
                center, size, yaw = rects[d.instance_id]
                others = [(pts[o], rects[o]) for o in pts if o != d.instance_id]
                support = support_height(center, size, yaw, z_low, others, table_z=self.table_z)
            box = fit_box(P, support_z=support, quantile=q, yaw=rects[d.instance_id][2], edge_trim=self.edge_trim)
            if d.label in self.round_labels and d.instance_id != held:
                box = complete_round_box(box, P, self._toward_cameras(evidence[d.instance_id], box.center))
            elif d.label in self.symmetric_labels and d.instance_id != held:
                box = complete_symmetric_box(box, P, self._toward_cameras(evidence[d.instance_id], box.center),
                                             edge_trim=self.edge_trim)
            spec = specs.get(d.instance_id)
            if spec is not None and self.true_label(spec) == d.label:
                graspable, receptacle = spec.graspable, spec.receptacle
            else:
                graspable, receptacle = category_flags(d.label)
            attrs = (("color", d.color),) if d.color else ()
            nodes.append(ObjectNode(id=d.instance_id, category=d.label, position=box.center, size=box.size,
                                    yaw=box.yaw, attributes=attrs, confidence=d.score, visibility=d.visibility,
                                    graspable=graspable, receptacle=receptacle))
        if held is not None and all(n.id != held for n in nodes):
            nodes.append(self._held_from_gripper(data, specs[held], evidence.get(held)))
        nodes.sort(key=lambda n: n.id)
        return Scene(objects=tuple(nodes), cameras=cameras, user=None, held=held)

    @staticmethod
    def _toward_cameras(ev: _Evidence, center) -> np.ndarray:
        """Horizontal direction from ``center`` to the cameras that saw the object, each
        weighted by its number of points (zero when unknown)."""
        out = np.zeros(2)
        if len(ev.cams) != len(ev.points):
            return out
        for eye, pts in zip(ev.cams, ev.points):
            d = np.asarray(eye[:2], dtype=float) - np.asarray(center[:2], dtype=float)
            n = float(np.linalg.norm(d))
            if n > 1e-9:
                out += len(pts) * d / n
        return out

    def _held_from_gripper(self, data, spec: ObjectSpec, ev) -> ObjectNode:
        """The held object when no camera reports it: body pose (origin = box centre) and
        spec size, as the robot knows what it grasped; flagged ``memory``."""
        b = self.geometry.bodies[self.geometry.ids.index(spec.id)]
        px, py, pz = (float(x) for x in data.xpos[b])
        pos = (px, py, pz)
        R = data.xmat[b].reshape(3, 3)
        yaw = math.atan2(R[1, 0], R[0, 0])
        a, bb, yaw = canonical_rectangle(spec.size[:2], yaw)
        attrs = (("color", spec.color),) if spec.color else ()
        return ObjectNode(id=spec.id, category=self.true_label(spec), position=pos,
                          size=(a, bb, float(spec.size[2])), yaw=yaw, attributes=attrs, confidence=1.0,
                          visibility=float(ev.visibility) if ev else 0.0, graspable=spec.graspable,
                          receptacle=spec.receptacle, memory=True)


def perceive(model, data, specs: Mapping[str, ObjectSpec], *, held: str | None = None,
             noise: NoiseConfig | None = None, seed: int = 0,
             cameras: Sequence[str] = ("external", "wrist")) -> Scene:
    """One-shot perception: ``Perception(model, ...).perceive(data, specs, held=held)``
    with the shared renderer for ``model``."""
    return Perception(model, cameras=cameras, noise=noise, seed=seed).perceive(data, specs, held=held)

"""Plane geometry of oriented boxes: footprints, extents, gaps, overlap, the relation axes.

Every object is a box: centre ``c`` (x, y, z), full size ``(sx, sy, sz)`` and a yaw
``theta`` about +z. Its *footprint* is the rectangle with centre ``c_xy``, half extents
``h = (hx, hy) = (sx / 2, sy / 2)`` and local axes ``x_b = (cos theta, sin theta)``,
``y_b = (-sin theta, cos theta)``. The functions here are pure numpy over such rectangles,
vectorised over blocks of boxes, and shared by the scene graph (E_pos), the layout sampler
of the generators, the planner, the symbolic environments and the simulator's world
builder. The judge (:mod:`refguard.eval.rules`) keeps its own independent polygon code on
purpose: success must not be decided by the grounder's geometry.

Formulas used throughout:

- half-projection of a footprint on a unit direction u:
  ``r(u) = hx |u . x_b| + hy |u . y_b|`` (the footprint projects to ``c . u +- r(u)``);
- full width along world angle phi: ``w(phi) = |sx cos(phi - theta)| + |sy sin(phi - theta)|``;
- separating-axis theorem: two convex polygons are disjoint iff the projections on some
  edge normal of either are disjoint; for two rectangles the four edge normals suffice.

A *directional relation* reads along one axis of a viewer frame, whose axes are the rows
``(right, forward)`` of ``Scene.axes(frame).as_matrix()`` (:data:`RELATION_AXIS`).
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

#: Directional relation -> (axis, sign): the relation holds along ``sign * M[axis]`` where
#: ``M`` has the frame's (right, forward) unit vectors as rows; ``left_of`` is -right,
#: ``right_of`` +right, ``in_front_of`` -forward (towards the viewer), ``behind`` +forward.
RELATION_AXIS: dict[str, tuple[int, float]] = {
    "left_of": (0, -1.0), "right_of": (0, 1.0), "in_front_of": (1, -1.0), "behind": (1, 1.0)}


def relation_direction(relation: str, axes: np.ndarray) -> np.ndarray:
    """Unit 2-vector ``sign * axes[axis]`` a directional relation points along, with
    ``(axis, sign) = RELATION_AXIS[relation]`` and ``axes`` the frame's (right, forward) rows."""
    try:
        axis, sign = RELATION_AXIS[relation]
    except KeyError:
        raise ValueError(f"relation: {relation!r} is not directional ({', '.join(RELATION_AXIS)})") from None
    return sign * np.asarray(axes, dtype=float)[axis]


# ----------------------------------------------------------------------------------------
# One footprint
# ----------------------------------------------------------------------------------------

def rect_corners(center_xy: Sequence[float] | np.ndarray, half_xy: Sequence[float] | np.ndarray,
                 yaw: float) -> np.ndarray:
    """(4, 2) corners of the rectangle, counter-clockwise from (+hx, +hy):
    ``c + R(yaw) (+-hx, +-hy)`` with ``R(yaw) = [[cos, -sin], [sin, cos]]``."""
    c, s = math.cos(yaw), math.sin(yaw)
    hx, hy = float(half_xy[0]), float(half_xy[1])
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    R = np.array([[c, -s], [s, c]])
    return local @ R.T + np.asarray(center_xy, dtype=float)[:2]


def width_along(size_xy: Sequence[float] | np.ndarray, yaw: float, phi: float) -> float:
    """Full extent of a footprint along world angle phi:
    ``w = |sx cos(phi - yaw)| + |sy sin(phi - yaw)|`` (``size_xy`` = full sizes)."""
    d = phi - yaw
    return abs(size_xy[0] * math.cos(d)) + abs(size_xy[1] * math.sin(d))


def half_extent_along(half_xy: Sequence[float] | np.ndarray, yaw: float, u: np.ndarray) -> float:
    """Half-projection ``r(u) = hx |u . x_b| + hy |u . y_b|`` of a footprint on the unit
    2-vector u."""
    c, s = math.cos(yaw), math.sin(yaw)
    return float(half_xy[0] * abs(c * u[0] + s * u[1]) + half_xy[1] * abs(-s * u[0] + c * u[1]))


def aabb_half_extents(halves: np.ndarray, yaws: np.ndarray | float) -> np.ndarray:
    """World-axis half extents (..., 2) of footprints with half sizes ``halves`` (..., 2) and
    yaws (...): ``(hx |cos| + hy |sin|, hx |sin| + hy |cos|)``."""
    halves = np.asarray(halves, dtype=float)
    c, s = np.abs(np.cos(yaws)), np.abs(np.sin(yaws))
    return np.stack([halves[..., 0] * c + halves[..., 1] * s, halves[..., 0] * s + halves[..., 1] * c], axis=-1)


# ----------------------------------------------------------------------------------------
# Points against footprints
# ----------------------------------------------------------------------------------------

def to_local(points: np.ndarray, centres: np.ndarray, yaws: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points (..., 2) in each footprint's frame: ``(lx, ly)``, each (..., |b|), with
    ``lx = (p - c_b) . x_b`` and ``ly = (p - c_b) . y_b``."""
    centres = np.asarray(centres, dtype=float).reshape(-1, 2)
    c, s = np.cos(yaws), np.sin(yaws)
    rel = np.asarray(points, dtype=float)[..., None, :] - centres
    lx = rel[..., 0] * c + rel[..., 1] * s
    ly = rel[..., 0] * -s + rel[..., 1] * c
    return lx, ly


def inside_depth(points: np.ndarray, centres: np.ndarray, halves: np.ndarray, yaws: np.ndarray) -> np.ndarray:
    """Signed depth (..., |b|) of points (..., 2) inside each footprint:
    ``min(hx - |lx|, hy - |ly|)`` (> 0 inside, 0 on the boundary; inside it is the distance
    to the boundary)."""
    halves = np.asarray(halves, dtype=float).reshape(-1, 2)
    lx, ly = to_local(points, centres, yaws)
    return np.minimum(halves[:, 0] - np.abs(lx), halves[:, 1] - np.abs(ly))


def point_rect_distance(p: np.ndarray, centres: np.ndarray, halves: np.ndarray, yaws: np.ndarray) -> np.ndarray:
    """Signed horizontal distance (N,) from the point p (2,) to each footprint (< 0 inside):
    with ``q = (|lx| - hx, |ly| - hy)``, ``d = |max(q, 0)| + min(max(q_x, q_y), 0)``."""
    if len(centres) == 0:
        return np.zeros(0)
    d = p[None, :] - centres
    c, s = np.cos(yaws), np.sin(yaws)
    lx = np.abs(c * d[:, 0] + s * d[:, 1]) - halves[:, 0]
    ly = np.abs(-s * d[:, 0] + c * d[:, 1]) - halves[:, 1]
    outside = np.sqrt(np.maximum(lx, 0) ** 2 + np.maximum(ly, 0) ** 2)
    inside = np.minimum(np.maximum(lx, ly), 0.0)
    return outside + inside


# ----------------------------------------------------------------------------------------
# Footprint against footprint
# ----------------------------------------------------------------------------------------

def footprint_gaps(ca: np.ndarray, ha: np.ndarray, ya: np.ndarray,
                   cb: np.ndarray, hb: np.ndarray, yb: np.ndarray) -> np.ndarray:
    """Horizontal gap (|a|, |b|) between footprints a (centres ``ca`` (|a|, 2), half sizes
    ``ha``, yaws ``ya``) and footprints b, by separating axes:

        gap = max(0, max_u |d . u| - r_a(u) - r_b(u))

    over the four edge normals u of the two boxes and the centre line u = d / |d|
    (d = c_b - c_a, r the half-projection). The gap is 0 exactly when the footprints touch
    or overlap, symmetric in a and b, invariant under rigid motions of the plane, and a
    lower bound on the Euclidean distance :func:`polygon_distance` (equal to it, e.g., when
    two parallel edges face each other; smaller for corner-to-corner neighbours).
    """
    ca = np.asarray(ca, dtype=float)
    cb = np.asarray(cb, dtype=float)
    ya = np.asarray(ya, dtype=float)
    yb = np.asarray(yb, dtype=float)
    dx = cb[:, 0][None, :] - ca[:, 0][:, None]
    dy = cb[:, 1][None, :] - ca[:, 1][:, None]
    cos_a, sin_a = np.cos(ya)[:, None], np.sin(ya)[:, None]
    cos_b, sin_b = np.cos(yb)[None, :], np.sin(yb)[None, :]
    hxa, hya = ha[:, 0][:, None], ha[:, 1][:, None]
    hxb, hyb = hb[:, 0][None, :], hb[:, 1][None, :]
    dyaw = ya[:, None] - yb[None, :]
    c, s = np.abs(np.cos(dyaw)), np.abs(np.sin(dyaw))
    da_x = np.abs(dx * cos_a + dy * sin_a)
    da_y = np.abs(dx * -sin_a + dy * cos_a)
    db_x = np.abs(dx * cos_b + dy * sin_b)
    db_y = np.abs(dx * -sin_b + dy * cos_b)
    best = da_x - hxa - (hxb * c + hyb * s)
    np.maximum(best, da_y - hya - (hxb * s + hyb * c), out=best)
    np.maximum(best, db_x - hxb - (hxa * c + hya * s), out=best)
    np.maximum(best, db_y - hyb - (hxa * s + hya * c), out=best)
    dist = np.sqrt(dx * dx + dy * dy)
    inv = 1.0 / np.maximum(dist, 1e-9)
    # centre line: |u . x_a| = da_x / dist etc.
    r_a = (hxa * da_x + hya * da_y) * inv
    r_b = (hxb * db_x + hyb * db_y) * inv
    np.maximum(best, dist - r_a - r_b, out=best)
    return np.maximum(best, 0.0)


def rects_overlap(cands: np.ndarray, rects: np.ndarray, margin: float | np.ndarray = 0.0) -> np.ndarray:
    """(K, N) True where candidate rectangle k and rectangle n overlap once both are grown
    by ``m_n / 2`` on every side (``margin``: a number or one per rectangle n). False
    therefore means the footprints are at least m_n apart along a separating axis.

    Rows are ``(cx, cy, yaw, hx, hy)``. Separating-axis test on the four edge normals: on
    axis u a rectangle projects to ``c . u +- (hx |x_b . u| + hy |y_b . u|)``, which for the
    relative yaw ``dyaw = yaw_n - yaw_k`` is ``hx |cos dyaw| + hy |sin dyaw|`` on the
    other's first axis and ``hx |sin dyaw| + hy |cos dyaw|`` on its second; touching
    rectangles do not overlap.
    """
    A = np.atleast_2d(np.asarray(cands, dtype=float))
    B = np.asarray(rects, dtype=float).reshape(-1, 5)
    if B.shape[0] == 0 or A.shape[0] == 0:
        return np.zeros((A.shape[0], B.shape[0]), dtype=bool)
    m = np.broadcast_to(np.asarray(margin, dtype=float), (B.shape[0],)) / 2
    ya, hxa, hya = A[:, 2:3], A[:, 3:4], A[:, 4:5]
    ca, sa = np.cos(ya), np.sin(ya)
    yb, hxb, hyb = B[:, 2], B[:, 3] + m, B[:, 4] + m
    cb, sb = np.cos(yb), np.sin(yb)
    cd, sd = np.abs(np.cos(yb - ya)), np.abs(np.sin(yb - ya))
    hxa_m, hya_m = hxa + m, hya + m  # (K, N): each candidate grown per pair
    dx = B[None, :, 0] - A[:, 0:1]
    dy = B[None, :, 1] - A[:, 1:2]
    # candidate axes
    sep = np.abs(dx * ca + dy * sa) >= hxa_m + hxb * cd + hyb * sd
    sep |= np.abs(-dx * sa + dy * ca) >= hya_m + hxb * sd + hyb * cd
    # the other rectangle's axes
    sep |= np.abs(dx * cb + dy * sb) >= hxb + hxa_m * cd + hya_m * sd
    sep |= np.abs(-dx * sb + dy * cb) >= hyb + hxa_m * sd + hya_m * cd
    return ~sep


def overlap_fraction_sampled(ca: np.ndarray, sa: np.ndarray, ya: np.ndarray,
                             cb: np.ndarray, hb: np.ndarray, yb: np.ndarray, *, grid: int = 5) -> np.ndarray:
    """(|a|, |b|) fraction of footprint a over footprint b, estimated on a ``grid x grid``
    sample of a: the points ``c_a + f_x sx x_a + f_y sy y_a`` for fractions
    ``f in linspace(-0.4, 0.4, grid)`` (cell centres of a 5 x 5 grid), counted inside b when
    ``|lx| <= hx_b`` and ``|ly| <= hy_b``. ``sa`` are a's full sizes, ``hb`` b's halves."""
    f = np.linspace(-0.4, 0.4, grid)
    gx, gy = (v.ravel() for v in np.meshgrid(f, f, indexing="ij"))
    ca, sa, ya = np.asarray(ca, dtype=float), np.asarray(sa, dtype=float), np.asarray(ya, dtype=float)
    hb = np.asarray(hb, dtype=float).reshape(-1, 2)
    ax = np.stack([np.cos(ya), np.sin(ya)], axis=1)
    ay = np.stack([-np.sin(ya), np.cos(ya)], axis=1)
    px = sa[:, 0:1] * gx[None, :]
    py = sa[:, 1:2] * gy[None, :]
    pts = ca[:, None, :2] + px[..., None] * ax[:, None, :] + py[..., None] * ay[:, None, :]
    lx, ly = to_local(pts, cb, yb)  # (|a|, K, |b|)
    inside = (np.abs(lx) <= hb[:, 0]) & (np.abs(ly) <= hb[:, 1])
    return inside.mean(axis=1)


# ----------------------------------------------------------------------------------------
# Convex polygons
# ----------------------------------------------------------------------------------------

def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull of 2D points (scipy's Qhull)."""
    from scipy.spatial import ConvexHull
    return np.asarray(points)[ConvexHull(points).vertices]


def points_to_polygon(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """(K,) distance from each point to a convex counter-clockwise polygon (0 inside): the
    smallest distance to an edge segment ``A + t (B - A)``, ``t in [0, 1]``, or 0 when the
    point is left of (or on) every edge."""
    A = poly
    AB = np.roll(poly, -1, axis=0) - A
    AP = points[:, None, :] - A[None, :, :]
    cross = AB[None, :, 0] * AP[..., 1] - AB[None, :, 1] * AP[..., 0]
    inside = (cross >= 0).all(axis=1)
    t = np.clip((AP * AB[None]).sum(-1) / np.maximum((AB * AB).sum(-1), 1e-18)[None], 0.0, 1.0)
    d = AP - t[..., None] * AB[None]
    dist = np.sqrt((d * d).sum(-1)).min(axis=1)
    return np.where(inside, 0.0, dist)


def polygons_separated(P: np.ndarray, Q: np.ndarray) -> bool:
    """True when an edge normal of P or Q strictly separates the two convex polygons (by the
    separating-axis theorem, exactly when they neither touch nor overlap)."""
    E = np.concatenate([np.roll(P, -1, axis=0) - P, np.roll(Q, -1, axis=0) - Q])
    N = np.stack([-E[:, 1], E[:, 0]], axis=1)
    a, b = P @ N.T, Q @ N.T
    return bool(np.any((a.max(axis=0) < b.min(axis=0)) | (b.max(axis=0) < a.min(axis=0))))


def polygon_distance(P: np.ndarray, Q: np.ndarray) -> float:
    """Euclidean distance between two convex counter-clockwise polygons: 0 when they touch
    or overlap (:func:`polygons_separated` is False), else the smallest vertex-to-polygon
    distance either way (for disjoint convex polygons the closest pair always includes a
    vertex of one of them)."""
    if not polygons_separated(P, Q):
        return 0.0
    return float(min(points_to_polygon(P, Q).min(), points_to_polygon(Q, P).min()))

"""Geometric visibility of object boxes from a camera (pure numpy).

Used twice: by :class:`~refguard.runtime.scene_env.SceneEnv` as the occlusion part of its
perception model (on the true boxes), and by the agent to predict which wrist viewpoint
will show the top candidates best (on the perceived boxes).

For an object o with surface sample points P_o (a grid on the top face and on the four
side faces) and a camera c,

    nu_c(o) = |{p in P_o : p in the image of c and the ray eye_c -> p hits no box}|
              / |{p in P_o : the ray eye_c -> p does not pass through o itself}|

so an unoccluded object wholly inside the image has visibility 1, one hidden behind a
taller box or outside the image less. Boxes are oriented (yaw about z); a ray is tested
against each box with the slab method in the box's own frame.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ..frames import invert_transform
from ..scene import Intrinsics, ObjectNode

SELF_SHRINK = 0.003  # m: the own box is shrunk so its surface points are outside it


def surface_points(node: ObjectNode, *, n: int = 3) -> np.ndarray:
    """(K, 3) sample points on the top face (n x n grid) and the four sides (n x 2 each)."""
    sx, sy, sz = node.size
    fr = (np.arange(n) + 0.5) / n - 0.5  # fractions in (-0.5, 0.5)
    gx, gy = np.meshgrid(fr * sx, fr * sy, indexing="ij")
    top = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, sz / 2)], axis=1)
    zs = np.array([0.0, 0.3]) * sz
    sides = []
    for axis, half in ((0, sx / 2), (1, sy / 2)):
        other = sy if axis == 0 else sx
        for sgn in (-1.0, 1.0):
            for z in zs:
                for f in fr:
                    p = np.zeros(3)
                    p[axis] = sgn * half
                    p[1 - axis] = f * other
                    p[2] = z
                    sides.append(p)
    local = np.concatenate([top, np.array(sides)], axis=0)
    c, s = np.cos(node.yaw), np.sin(node.yaw)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return local @ R.T + np.asarray(node.position)


def _segment_hits_boxes(eye: np.ndarray, pts: np.ndarray, centres: np.ndarray, halves: np.ndarray,
                        yaws: np.ndarray, *, t_max: float = 1.0 - 1e-6) -> np.ndarray:
    """(K, B) bool: the segment eye -> pts[k] passes through box b (slab method)."""
    K, B = len(pts), len(centres)
    if K == 0 or B == 0:
        return np.zeros((K, B), dtype=bool)
    c, s = np.cos(-yaws), np.sin(-yaws)  # world -> box rotation
    def to_local(p):  # p (..., 3) -> (..., B, 3)
        d = p[..., None, :] - centres
        x = c * d[..., 0] - s * d[..., 1]
        y = s * d[..., 0] + c * d[..., 1]
        return np.stack([x, y, d[..., 2]], axis=-1)
    e = to_local(eye[None])[0]            # (B, 3)
    q = to_local(pts)                     # (K, B, 3)
    d = q - e[None]                       # (K, B, 3)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        t1 = (-halves[None] - e[None]) * inv
        t2 = (halves[None] - e[None]) * inv
    tmin = np.minimum(t1, t2)
    tmax = np.maximum(t1, t2)
    # a zero direction component: inside the slab for all t, or never
    zero = np.abs(d) < 1e-12
    inside = np.abs(e[None] + 0 * d) <= halves[None]
    tmin = np.where(zero, np.where(inside, -np.inf, np.inf), tmin)
    tmax = np.where(zero, np.where(inside, np.inf, -np.inf), tmax)
    enter = np.max(tmin, axis=2)
    leave = np.min(tmax, axis=2)
    return (enter <= leave) & (leave > 1e-6) & (enter < t_max)


def in_image(pts: np.ndarray, world_from_cam: np.ndarray, intr: Intrinsics | None, *,
             near: float = 0.05) -> np.ndarray:
    """(K,) bool: the points project inside the image (in front of the camera)."""
    T = invert_transform(world_from_cam)
    pc = pts @ T[:3, :3].T + T[:3, 3]
    z = pc[:, 2]
    ok = z > near
    if intr is None:
        return ok
    with np.errstate(divide="ignore", invalid="ignore"):
        u = intr.fx * pc[:, 0] / z + intr.cx
        v = intr.fy * pc[:, 1] / z + intr.cy
    return ok & (u >= 0) & (u < intr.width) & (v >= 0) & (v < intr.height)


def visibility(objects: Sequence[ObjectNode], world_from_cam: np.ndarray, intr: Intrinsics | None, *,
               n: int = 3) -> np.ndarray:
    """nu_c(o) for every object (see the module docstring), shape (N,)."""
    N = len(objects)
    out = np.zeros(N)
    if N == 0:
        return out
    T = np.asarray(world_from_cam, dtype=float)
    eye = T[:3, 3]
    centres = np.array([o.position for o in objects], dtype=float)
    halves = np.array([o.size for o in objects], dtype=float) / 2
    yaws = np.array([o.yaw for o in objects], dtype=float)
    for k, o in enumerate(objects):
        pts = surface_points(o, n=n)
        own = _segment_hits_boxes(eye, pts, centres[k:k + 1], np.maximum(halves[k:k + 1] - SELF_SHRINK, 1e-4),
                                  yaws[k:k + 1])[:, 0]
        facing = ~own
        denom = int(facing.sum())
        if denom == 0:
            continue
        others = np.array([j for j in range(N) if j != k], dtype=int)
        blocked = np.zeros(len(pts), dtype=bool)
        if len(others):
            blocked = np.asarray(_segment_hits_boxes(eye, pts, centres[others], halves[others],
                                                     yaws[others]).any(axis=1))
        seen = facing & ~blocked & in_image(pts, T, intr)
        out[k] = seen.sum() / denom
    return out

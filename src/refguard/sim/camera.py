"""Pinhole camera models for MuJoCo cameras, in the OpenCV optical convention.

MuJoCo cameras look along their local -z with +y up; the OpenCV optical frame has x right,
y down, z forward. So ``R_cv = R_mj @ diag(1, -1, -1)``: flip y and z.

Intrinsics follow from MuJoCo's vertical field of view: with image height H and width W,
``fy = (H / 2) / tan(fovy / 2)``, ``fx = fy`` (square pixels), ``cx = W / 2``, ``cy = H / 2``.
At 640x480 and ``fovy = 42.64`` deg this is fx = fy = 615 px, the D435i colour stream.

Pixel convention: pixel (row i, column j) covers ``[j, j + 1) x [i, i + 1)`` in image
coordinates, so its centre is ``(u, v) = (j + 0.5, i + 0.5)``; a projected point
``(u, v)`` falls in pixel ``(floor(v), floor(u))``. The rendered optical axis passes
through ``(cx, cy) = (W / 2, H / 2)``, the image centre, exactly.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ConfigError
from ..scene import Intrinsics


def intrinsics_from_fovy(fovy_deg: float, width: int, height: int) -> Intrinsics:
    """``fy = (H/2) / tan(fovy/2)``, ``fx = fy``, principal point at the image centre."""
    if not 0.0 < fovy_deg < 180.0:
        raise ConfigError("fovy", f"must be in (0, 180) degrees, got {fovy_deg:g}")
    if width <= 0 or height <= 0:
        raise ConfigError("width/height", f"must be positive, got {width}x{height}")
    f = (height / 2.0) / math.tan(math.radians(fovy_deg) / 2.0)
    return Intrinsics(fx=f, fy=f, cx=width / 2.0, cy=height / 2.0, width=int(width), height=int(height))


def _camera_id(model, name: str) -> int:
    import mujoco

    cid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, name)
    if cid < 0:
        names = [model.camera(i).name for i in range(model.ncam)]
        raise ConfigError("camera", f"{name!r} is not a camera of the model (cameras: {', '.join(names) or 'none'})")
    return cid


def intrinsics_for(model, name: str, width: int, height: int) -> Intrinsics:
    """Intrinsics of MuJoCo camera ``name`` rendered at ``width`` x ``height``.

    Only ``fovy`` cameras are supported; a camera defined by ``sensorsize``/``focal``
    raises :class:`ConfigError`.
    """
    cid = _camera_id(model, name)
    if np.any(model.cam_sensorsize[cid] > 0):
        raise ConfigError(f"camera {name}", "cameras defined by sensorsize/focal are not supported; use fovy")
    if int(model.cam_projection[cid]) != 0:
        raise ConfigError(f"camera {name}", "orthographic cameras are not supported")
    return intrinsics_from_fovy(float(model.cam_fovy[cid]), width, height)


def world_from_camera(model, data, name: str) -> np.ndarray:
    """4x4 world-from-camera transform of camera ``name`` in OpenCV optical axes.

    ``T[:3, :3] = cam_xmat @ diag(1, -1, -1)``, ``T[:3, 3] = cam_xpos`` (needs
    ``mj_forward`` / ``mj_kinematics`` to have run on ``data``).
    """
    cid = _camera_id(model, name)
    R = np.asarray(data.cam_xmat[cid], dtype=float).reshape(3, 3)
    T = np.eye(4)
    T[:3, :3] = R * np.array([1.0, -1.0, -1.0])  # scales columns: flip camera y and z
    T[:3, 3] = data.cam_xpos[cid]
    return T


def pixel_rays(intr: Intrinsics, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Unit-depth rays ``((j + 0.5 - cx) / fx, (i + 0.5 - cy) / fy, 1)`` for pixels (i, j)."""
    x = (np.asarray(cols, dtype=np.float64) + 0.5 - intr.cx) / intr.fx
    y = (np.asarray(rows, dtype=np.float64) + 0.5 - intr.cy) / intr.fy
    return np.stack([x, y, np.ones_like(x)], axis=-1)


def backproject(depth: np.ndarray, intr: Intrinsics, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Camera-frame points of pixels (i, j): ``z * ((j + 0.5 - cx)/fx, (i + 0.5 - cy)/fy, 1)``.

    ``depth`` is the (H, W) z-depth image in metres; pixels with depth 0 (no data) are
    dropped. Returns an (N, 3) array.
    """
    z = np.asarray(depth)[rows, cols].astype(np.float64)
    ok = z > 0
    rays = pixel_rays(intr, np.asarray(rows)[ok], np.asarray(cols)[ok])
    return rays * z[ok, None]


def project(points_world: np.ndarray, world_from_cam: np.ndarray, intr: Intrinsics
            ) -> tuple[np.ndarray, np.ndarray]:
    """Project world points: returns ``(uv, z)`` with ``u = fx x/z + cx``, ``v = fy y/z + cy``
    in the camera frame ``p_c = R^T (p_w - t)``; ``z <= 0`` means behind the camera."""
    T = np.asarray(world_from_cam, dtype=float)
    p = (np.asarray(points_world, dtype=float) - T[:3, 3]) @ T[:3, :3]
    z = p[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = intr.fx * p[:, 0] / z + intr.cx
        v = intr.fy * p[:, 1] / z + intr.cy
    return np.stack([u, v], axis=1), z

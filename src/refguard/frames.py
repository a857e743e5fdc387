"""Coordinate frames and viewer axes.

World = robot base frame: x forward (away from the robot, across the table), y to the
robot's left, z up. Cameras use the OpenCV optical convention (x right, y down, z forward)
and a camera's extrinsics is the 4x4 world-from-camera transform.

Directional relations are viewer-centric. Every reference frame ``f`` is reduced to a
pair of horizontal unit vectors in the world plane, ``right_f`` and ``forward_f``, and a
viewer position. An offset ``d`` (world, horizontal) then reads as
``(d . right_f, d . forward_f)``: positive first component means "to the viewer's right",
negative second component means "closer to the viewer", i.e. *in front of*.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ROBOT = "robot"
USER = "user"


@dataclass(frozen=True)
class ViewerAxes:
    """Horizontal viewer axes of one reference frame, in world coordinates.

    ``right`` and ``forward`` are unit 2-vectors (x, y) with ``cross(forward, right) < 0``
    (right-handed world, z up: right = forward rotated by -90 degrees).
    """

    name: str
    origin: tuple[float, float, float]
    right: tuple[float, float]
    forward: tuple[float, float]

    def as_matrix(self) -> np.ndarray:
        """2x2 matrix M with rows (right, forward): ``M @ d_xy`` gives viewer offsets."""
        return np.array([self.right, self.forward], dtype=float)


def axes_from_yaw(name: str, origin, yaw: float) -> ViewerAxes:
    """Viewer looking along ``(cos yaw, sin yaw)``; right is that direction turned -90 deg."""
    fwd = (float(np.cos(yaw)), float(np.sin(yaw)))
    right = (fwd[1], -fwd[0])
    ox, oy, oz = (float(v) for v in origin)
    return ViewerAxes(name, (ox, oy, oz), right, fwd)


def robot_axes() -> ViewerAxes:
    """The robot base looking along +x: right is -y, forward is +x."""
    return ViewerAxes(ROBOT, (0.0, 0.0, 0.0), (0.0, -1.0), (1.0, 0.0))


def axes_from_extrinsics(name: str, world_from_camera: np.ndarray) -> ViewerAxes:
    """Viewer axes of a camera from its world-from-camera transform.

    The optical x axis (image right) projected on the table plane is ``right``; the optical
    z axis projected is ``forward``. For a camera looking straight down the optical axis has
    no horizontal part, so image-up (-y optical) is used as forward instead.
    """
    T = np.asarray(world_from_camera, dtype=float)
    R = T[:3, :3]
    y_opt, z_opt = R[:, 1], R[:, 2]
    fwd = z_opt[:2].copy()
    if np.linalg.norm(fwd) < 0.2:  # near top-down: use image-up as forward
        fwd = -y_opt[:2]
    fwd = fwd / max(np.linalg.norm(fwd), 1e-12)
    # For a proper rotation with y pointing down, the optical x projected on the table is
    # forward turned by -90 deg; building it that way keeps the pair orthonormal even for
    # a rolled camera.
    right = np.array([fwd[1], -fwd[0]])
    return ViewerAxes(name, (float(T[0, 3]), float(T[1, 3]), float(T[2, 3])), (float(right[0]), float(right[1])),
                      (float(fwd[0]), float(fwd[1])))


def invert_transform(T: np.ndarray) -> np.ndarray:
    """Inverse of a rigid 4x4 transform."""
    T = np.asarray(T, dtype=float)
    R, t = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ t
    return out


def transform_points(T: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Apply a 4x4 transform to an (N, 3) array of points."""
    pts = np.asarray(pts, dtype=float)
    return pts @ np.asarray(T)[:3, :3].T + np.asarray(T)[:3, 3]


def look_at(eye, target, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """World-from-camera transform (OpenCV optical axes) of a camera at ``eye`` looking at
    ``target``."""
    eye = np.asarray(eye, dtype=float)
    z = np.asarray(target, dtype=float) - eye
    z /= np.linalg.norm(z)
    up = np.asarray(up, dtype=float)
    x = np.cross(z, up)
    if np.linalg.norm(x) < 1e-6:
        x = np.cross(z, np.array([1.0, 0.0, 0.0]))
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, eye
    return T

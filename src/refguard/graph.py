"""Two-layer scene graph G = (V, E_pos, {E_dir^f}).

E_pos holds frame-independent pairwise geometry as dense (N, N) arrays:

- ``gap_xy[i, j]``: horizontal surface gap between the two oriented footprints (separating
  axis lower bound over both boxes' edge normals and the centre line; 0 when they touch
  or overlap);
- ``vgap[i, j]``: vertical gap between the boxes' z intervals (0 when they overlap in z);
- ``gap[i, j] = sqrt(gap_xy^2 + vgap^2)``: surface gap in 3D;
- ``height_diff[i, j] = bottom_i - top_j`` (i rests on j when it is ~0);
- ``overlap[i, j]``: fraction of i's footprint that lies over j's footprint;
- ``inside[i, j]``: signed distance of i's centre to j's footprint boundary (> 0 inside).

E_dir^f holds, per frame f, the offsets of every pair in that frame's viewer axes,
``D_f[i, j] = (right_f . (c_i - c_j), forward_f . (c_i - c_j))``; it is computed lazily,
only for the frames a query asks for, and cached.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from .scene import Scene

_GRID = np.linspace(-0.4, 0.4, 5)  # footprint sample grid (fractions of the half-extents x 2)


class SceneGraph:
    """Geometry of a :class:`Scene`, vectorised over all object pairs."""

    def __init__(self, scene: Scene):
        self.scene = scene
        objs = scene.objects
        self.ids: tuple[str, ...] = tuple(o.id for o in objs)
        self.index: dict[str, int] = {oid: k for k, oid in enumerate(self.ids)}
        n = len(objs)
        self.n = n
        self.centre = np.array([o.position for o in objs], dtype=float).reshape(n, 3)
        self.size = np.array([o.size for o in objs], dtype=float).reshape(n, 3)
        self.yaw = np.array([o.yaw for o in objs], dtype=float).reshape(n)
        self.half = self.size / 2
        self.bottom = self.centre[:, 2] - self.half[:, 2]
        self.top = self.centre[:, 2] + self.half[:, 2]
        self.confidence = np.array([o.confidence for o in objs], dtype=float).reshape(n)
        self.visibility = np.array([o.visibility for o in objs], dtype=float).reshape(n)
        self.memory = np.array([o.memory for o in objs], dtype=bool).reshape(n)
        self.receptacle = np.array([o.receptacle for o in objs], dtype=bool).reshape(n)
        self.graspable = np.array([o.graspable for o in objs], dtype=bool).reshape(n)
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        # local x and y axes of each footprint, (N, 2)
        self.ax = np.stack([c, s], axis=1)
        self.ay = np.stack([-s, c], axis=1)
        self._dir: dict[str, np.ndarray] = {}

    # ------------------------------------------------------------------ E_pos (lazy)
    @cached_property
    def gap_xy(self) -> np.ndarray:
        n = self.n
        if n == 0:
            return np.zeros((0, 0))
        d = self.centre[None, :, :2] - self.centre[:, None, :2]  # (N, N, 2): c_j - c_i
        dist = np.linalg.norm(d, axis=2)
        u_c = d / np.maximum(dist, 1e-9)[..., None]
        axes = [
            np.broadcast_to(self.ax[:, None, :], (n, n, 2)),
            np.broadcast_to(self.ay[:, None, :], (n, n, 2)),
            np.broadcast_to(self.ax[None, :, :], (n, n, 2)),
            np.broadcast_to(self.ay[None, :, :], (n, n, 2)),
            u_c,
        ]
        hx, hy = self.half[:, 0], self.half[:, 1]
        best = np.full((n, n), -np.inf)
        for u in axes:
            r_i = hx[:, None] * np.abs(np.sum(u * self.ax[:, None, :], axis=2)) + \
                hy[:, None] * np.abs(np.sum(u * self.ay[:, None, :], axis=2))
            r_j = hx[None, :] * np.abs(np.sum(u * self.ax[None, :, :], axis=2)) + \
                hy[None, :] * np.abs(np.sum(u * self.ay[None, :, :], axis=2))
            sep = np.abs(np.sum(u * d, axis=2)) - r_i - r_j
            best = np.maximum(best, sep)
        g = np.maximum(best, 0.0)
        np.fill_diagonal(g, 0.0)
        return g

    @cached_property
    def vgap(self) -> np.ndarray:
        a = self.bottom[:, None] - self.top[None, :]
        b = self.bottom[None, :] - self.top[:, None]
        return np.maximum(0.0, np.maximum(a, b))

    @cached_property
    def gap(self) -> np.ndarray:
        return np.sqrt(self.gap_xy ** 2 + self.vgap ** 2)

    @cached_property
    def height_diff(self) -> np.ndarray:
        """bottom_i - top_j."""
        return self.bottom[:, None] - self.top[None, :]

    def _local(self, pts: np.ndarray) -> np.ndarray:
        """Points (N, K, 2) in world -> coordinates in every box j's frame: (N, K, N, 2)."""
        rel = pts[:, :, None, :] - self.centre[None, None, :, :2]
        lx = np.sum(rel * self.ax[None, None, :, :], axis=3)
        ly = np.sum(rel * self.ay[None, None, :, :], axis=3)
        return np.stack([lx, ly], axis=3)

    @cached_property
    def overlap(self) -> np.ndarray:
        """Fraction of i's footprint over j's footprint (25-point sample of i)."""
        n = self.n
        if n == 0:
            return np.zeros((0, 0))
        gx, gy = np.meshgrid(_GRID, _GRID, indexing="ij")
        gx, gy = gx.ravel(), gy.ravel()  # (K,)
        sx = self.size[:, 0:1] * gx[None, :]
        sy = self.size[:, 1:2] * gy[None, :]
        pts = self.centre[:, None, :2] + sx[..., None] * self.ax[:, None, :] + sy[..., None] * self.ay[:, None, :]
        loc = self._local(pts)  # (N, K, N, 2)
        inside = (np.abs(loc[..., 0]) <= self.half[None, None, :, 0]) & \
            (np.abs(loc[..., 1]) <= self.half[None, None, :, 1])
        frac = inside.mean(axis=1)
        np.fill_diagonal(frac, 0.0)
        return frac

    @cached_property
    def inside(self) -> np.ndarray:
        """Signed distance (m) from i's centre to j's footprint boundary, > 0 inside."""
        loc = self._local(self.centre[:, None, :2])[:, 0]  # (N, N, 2)
        dx = self.half[None, :, 0] - np.abs(loc[..., 0])
        dy = self.half[None, :, 1] - np.abs(loc[..., 1])
        return np.minimum(dx, dy)

    # ------------------------------------------------------------------ E_dir^f (lazy)
    def directions(self, frame: str) -> np.ndarray:
        """D_f (N, N, 2): offsets of i from j in frame f's (right, forward) axes."""
        if frame not in self._dir:
            M = self.scene.axes(frame).as_matrix()  # rows: right, forward
            d = self.centre[:, None, :2] - self.centre[None, :, :2]
            self._dir[frame] = d @ M.T
        return self._dir[frame]

    def positions_in(self, frame: str) -> np.ndarray:
        """Object centres (N, 2) in frame f's (right, forward) axes (origin irrelevant)."""
        M = self.scene.axes(frame).as_matrix()
        return self.centre[:, :2] @ M.T

    @property
    def computed_frames(self) -> tuple[str, ...]:
        return tuple(self._dir)

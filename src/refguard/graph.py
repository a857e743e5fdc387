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

_GRID = np.linspace(-0.4, 0.4, 5)  # footprint sample grid (fractions of the full extents)
_GRID_X, _GRID_Y = (m.ravel() for m in np.meshgrid(_GRID, _GRID, indexing="ij"))


class SceneGraph:
    """Geometry of a :class:`Scene`, vectorised over all object pairs."""

    def __init__(self, scene: Scene):
        self.scene = scene
        objs = scene.objects
        self.ids: tuple[str, ...] = tuple(o.id for o in objs)
        self.index: dict[str, int] = {oid: k for k, oid in enumerate(self.ids)}
        n = len(objs)
        self.n = n
        # one array build for every numeric field: x y z sx sy sz yaw confidence visibility
        num = np.array([(*o.position, *o.size, o.yaw, o.confidence, o.visibility) for o in objs],
                       dtype=float).reshape(n, 9)
        self.centre = num[:, 0:3]
        self.size = num[:, 3:6]
        self.yaw = num[:, 6]
        self.confidence = num[:, 7]
        self.visibility = num[:, 8]
        self.half = self.size / 2
        self.bottom = self.centre[:, 2] - self.half[:, 2]
        self.top = self.centre[:, 2] + self.half[:, 2]
        flags = np.array([(o.memory, o.receptacle, o.graspable) for o in objs], dtype=bool).reshape(n, 3)
        self.memory, self.receptacle, self.graspable = flags[:, 0], flags[:, 1], flags[:, 2]
        c, s = np.cos(self.yaw), np.sin(self.yaw)
        # local x and y axes of each footprint, (N, 2)
        self.ax = np.stack([c, s], axis=1)
        self.ay = np.stack([-s, c], axis=1)
        self._dir: dict[str, np.ndarray] = {}

    # ------------------------------------------------------------------ E_pos (blocks)
    # Each quantity can be computed for a block of pairs (rows a, columns b). The gaps,
    # which every relation uses, are computed once for all pairs and indexed: for tabletop
    # sizes (N <= ~100) one N x N pass costs less than repeated block passes.

    def gap_xy_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Horizontal surface gap (|a|, |b|) between oriented footprints.

        gap = max(0, max_u |d . u| - r_a(u) - r_b(u)) over the four edge normals u of the
        two boxes and the centre line, with r(u) = hx |u . x_box| + hy |u . y_box| the
        box's half-projection (separating-axis lower bound on the Euclidean gap).
        """
        a = np.asarray(a, dtype=int)
        b = np.asarray(b, dtype=int)
        dx = self.centre[b, 0][None, :] - self.centre[a, 0][:, None]
        dy = self.centre[b, 1][None, :] - self.centre[a, 1][:, None]
        axa, aya = self.ax[a][:, None, :], self.ay[a][:, None, :]
        axb, ayb = self.ax[b][None, :, :], self.ay[b][None, :, :]
        hxa, hya = self.half[a, 0][:, None], self.half[a, 1][:, None]
        hxb, hyb = self.half[b, 0][None, :], self.half[b, 1][None, :]
        dyaw = self.yaw[a][:, None] - self.yaw[b][None, :]
        c, s = np.abs(np.cos(dyaw)), np.abs(np.sin(dyaw))
        da_x = np.abs(dx * axa[..., 0] + dy * axa[..., 1])
        da_y = np.abs(dx * aya[..., 0] + dy * aya[..., 1])
        db_x = np.abs(dx * axb[..., 0] + dy * axb[..., 1])
        db_y = np.abs(dx * ayb[..., 0] + dy * ayb[..., 1])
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
        g = np.maximum(best, 0.0)
        g[a[:, None] == b[None, :]] = 0.0
        return g

    def vgap_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Vertical gap between the z intervals (|a|, |b|)."""
        x = self.bottom[a][:, None] - self.top[b][None, :]
        y = self.bottom[b][None, :] - self.top[a][:, None]
        return np.maximum(0.0, np.maximum(x, y))

    def gap_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """3D surface gap sqrt(gap_xy^2 + vgap^2) (|a|, |b|), from the cached N x N matrix."""
        return self.gap[np.ix_(a, b)]

    def gap_xy_of(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Horizontal gap (|a|, |b|) from the cached N x N matrix."""
        return self.gap_xy[np.ix_(a, b)]

    def vgap_of(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Vertical gap (|a|, |b|) from the cached N x N matrix."""
        return self.vgap[np.ix_(a, b)]

    def height_diff_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """bottom_a - top_b (|a|, |b|)."""
        return self.bottom[a][:, None] - self.top[b][None, :]

    def _local_block(self, pts: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Points (..., 2) expressed in each box b's frame: two arrays (..., |b|)."""
        rel = pts[..., None, :] - self.centre[b, :2]
        lx = rel[..., 0] * self.ax[b, 0] + rel[..., 1] * self.ax[b, 1]
        ly = rel[..., 0] * self.ay[b, 0] + rel[..., 1] * self.ay[b, 1]
        return lx, ly

    def overlap_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Fraction of a's footprint over b's footprint (25-point sample of a), (|a|, |b|)."""
        a = np.asarray(a, dtype=int)
        b = np.asarray(b, dtype=int)
        gx, gy = _GRID_X, _GRID_Y
        sx = self.size[a, 0:1] * gx[None, :]
        sy = self.size[a, 1:2] * gy[None, :]
        pts = self.centre[a, None, :2] + sx[..., None] * self.ax[a, None, :] + sy[..., None] * self.ay[a, None, :]
        lx, ly = self._local_block(pts, b)  # (|a|, K, |b|)
        inside = (np.abs(lx) <= self.half[b, 0]) & (np.abs(ly) <= self.half[b, 1])
        frac = inside.mean(axis=1)
        frac[a[:, None] == b[None, :]] = 0.0
        return frac

    def inside_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Signed distance (m) from a's centre to b's footprint boundary, > 0 inside."""
        lx, ly = self._local_block(self.centre[a, :2], b)  # (|a|, |b|)
        return np.minimum(self.half[b, 0] - np.abs(lx), self.half[b, 1] - np.abs(ly))

    # full (N, N) matrices, for inspection and for the runtime
    @cached_property
    def _all(self) -> np.ndarray:
        return np.arange(self.n)

    @cached_property
    def gap_xy(self) -> np.ndarray:
        return self.gap_xy_block(self._all, self._all)

    @cached_property
    def vgap(self) -> np.ndarray:
        return self.vgap_block(self._all, self._all)

    @cached_property
    def gap(self) -> np.ndarray:
        return np.sqrt(self.gap_xy ** 2 + self.vgap ** 2)

    @cached_property
    def height_diff(self) -> np.ndarray:
        return self.height_diff_block(self._all, self._all)

    @cached_property
    def overlap(self) -> np.ndarray:
        return self.overlap_block(self._all, self._all)

    @cached_property
    def inside(self) -> np.ndarray:
        return self.inside_block(self._all, self._all)

    # ------------------------------------------------------------------ E_dir^f (lazy)
    def positions_in(self, frame: str) -> np.ndarray:
        """Object centres (N, 2) in frame f's (right, forward) axes (origin irrelevant).
        Computed once per frame, only for the frames a query asks for."""
        P = self._dir.get(frame)
        if P is None:
            M = self.scene.axes(frame).as_matrix()  # rows: right, forward
            P = self._dir[frame] = self.centre[:, :2] @ M.T
        return P

    def directions_block(self, frame: str, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """D_f (|a|, |b|, 2): offsets of a from b in frame f's (right, forward) axes."""
        P = self.positions_in(frame)
        return P[a][:, None, :] - P[b][None, :, :]

    def directions(self, frame: str) -> np.ndarray:
        """D_f (N, N, 2) for every pair."""
        return self.directions_block(frame, self._all, self._all)

    @property
    def computed_frames(self) -> tuple[str, ...]:
        return tuple(self._dir)

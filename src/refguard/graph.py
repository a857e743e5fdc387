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

from .geometry import footprint_gaps, inside_depth, overlap_fraction_sampled, to_local
from .scene import Scene

#: Up to this many objects the gaps are computed once for all pairs and indexed (one N x N
#: pass costs less than repeated block passes at tabletop sizes); above it each requested
#: block is computed on its own, so a query whose phrases match few of many objects does
#: pairwise work on those only: time and memory linear in N, not quadratic.
DENSE_MAX = 256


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
        """Horizontal surface gap (|a|, |b|) between oriented footprints
        (:func:`refguard.geometry.footprint_gaps`):

        gap = max(0, max_u |d . u| - r_a(u) - r_b(u)) over the four edge normals u of the
        two boxes and the centre line, with r(u) = hx |u . x_box| + hy |u . y_box| the
        box's half-projection (separating-axis lower bound on the Euclidean gap).
        """
        a = np.asarray(a, dtype=int)
        b = np.asarray(b, dtype=int)
        g = footprint_gaps(self.centre[a, :2], self.half[a, :2], self.yaw[a],
                           self.centre[b, :2], self.half[b, :2], self.yaw[b])
        g[a[:, None] == b[None, :]] = 0.0
        return g

    def vgap_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Vertical gap between the z intervals (|a|, |b|)."""
        x = self.bottom[a][:, None] - self.top[b][None, :]
        y = self.bottom[b][None, :] - self.top[a][:, None]
        return np.maximum(0.0, np.maximum(x, y))

    def _dense(self, name: str) -> bool:
        """Index the cached N x N matrix ``name`` (small scenes, or already computed)?"""
        return self.n <= DENSE_MAX or name in self.__dict__

    def gap_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """3D surface gap sqrt(gap_xy^2 + vgap^2) (|a|, |b|): from the cached N x N matrix
        up to :data:`DENSE_MAX` objects, else computed for the block alone."""
        if self._dense("gap"):
            return self.gap[np.ix_(a, b)]
        a, b = np.asarray(a, dtype=int), np.asarray(b, dtype=int)
        return np.sqrt(self.gap_xy_block(a, b) ** 2 + self.vgap_block(a, b) ** 2)

    def gap_xy_of(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Horizontal gap (|a|, |b|) (cached N x N matrix up to :data:`DENSE_MAX` objects)."""
        if self._dense("gap_xy"):
            return self.gap_xy[np.ix_(a, b)]
        return self.gap_xy_block(np.asarray(a, dtype=int), np.asarray(b, dtype=int))

    def vgap_of(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Vertical gap (|a|, |b|) (cached N x N matrix up to :data:`DENSE_MAX` objects)."""
        if self._dense("vgap"):
            return self.vgap[np.ix_(a, b)]
        return self.vgap_block(np.asarray(a, dtype=int), np.asarray(b, dtype=int))

    def height_diff_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """bottom_a - top_b (|a|, |b|)."""
        return self.bottom[a][:, None] - self.top[b][None, :]

    def _local_block(self, pts: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Points (..., 2) expressed in each box b's frame: two arrays (..., |b|)
        (:func:`refguard.geometry.to_local`)."""
        return to_local(pts, self.centre[b, :2], self.yaw[b])

    def overlap_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Fraction of a's footprint over b's footprint (25-point sample of a), (|a|, |b|)
        (:func:`refguard.geometry.overlap_fraction_sampled`)."""
        a = np.asarray(a, dtype=int)
        b = np.asarray(b, dtype=int)
        frac = overlap_fraction_sampled(self.centre[a, :2], self.size[a, :2], self.yaw[a],
                                        self.centre[b, :2], self.half[b, :2], self.yaw[b])
        frac[a[:, None] == b[None, :]] = 0.0
        return frac

    def inside_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Signed distance (m) from a's centre to b's footprint boundary, > 0 inside
        (:func:`refguard.geometry.inside_depth`)."""
        return inside_depth(self.centre[a, :2], self.centre[b, :2], self.half[b, :2], self.yaw[b])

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

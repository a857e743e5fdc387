"""Seeded layout building for the generators: catalogue objects placed without overlap.

A :class:`LayoutBuilder` holds the objects placed so far and places new ones freely in a
region, at a chosen surface gap from an anchor, or at a chosen offset in a viewer frame,
always keeping ``margin`` between footprints. Placement draws a batch of candidate poses
at once and tests them together:

- *clearance* between footprints uses the separating-axis test on rectangles grown by
  ``m / 2`` on every side, which implies a true gap >= m (conservative;
  :func:`refguard.geometry.rects_overlap`);
- a *gap placement* puts the object's centre on a ray from the anchor's centre where the
  exact distance between the two footprints equals the gap: that distance is the distance
  from the centre offset to the Minkowski difference A - B of the two footprints (a convex
  polygon), found by vectorised bisection over the whole batch of directions.

The geometry itself (footprints, overlap tests, hulls) is :mod:`refguard.geometry`.

Every draw comes from the builder's generator, so a seed fixes the layout.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Iterable, Sequence

import numpy as np

from ..geometry import aabb_half_extents, convex_hull, rect_corners, rects_overlap
from ..sim.types import TABLE_TOP_Z, WORKSPACE_X, WORKSPACE_Y, ObjectSpec
from .rules import frame_axes

#: Region of the stress-suite layouts (the simulator's reachable workspace).
STRESS_REGION = (WORKSPACE_X, WORKSPACE_Y)
#: Region of the cluttered procedural layouts: wider, so 20 objects fit (still within the
#: UF850's 0.85 m reach at the corners).
CLUTTER_REGION = ((0.22, 0.72), (-0.44, 0.44))

#: Categories that are round in plan and need no yaw.
_ROUND = frozenset({"bowl", "plate", "cup", "can", "orange", "apple", "tomato", "peach", "onion",
                    "mushroom", "bell_pepper", "lime"})
LARGE = frozenset({"bowl", "plate", "container"})
BATCH = 96


class LayoutError(RuntimeError):
    """A placement could not be found in the allowed attempts (the generator retries)."""


def make_object(category: str, object_id: str, *, color: str | None = None, yaw: float = 0.0,
                xy=(0.0, 0.0)) -> ObjectSpec:
    """A catalogue object resting on the table (via :func:`refguard.sim.catalog.make_spec`)."""
    from ..sim.catalog import make_spec
    return make_spec(category, object_id, xy, yaw=yaw, color=color)


def palette(category: str) -> tuple[str, ...]:
    from ..sim.catalog import category as cat
    return cat(category).colors


def rect_of(spec: ObjectSpec) -> tuple[float, float, float, float, float]:
    """(cx, cy, yaw, hx, hy) of a spec's footprint."""
    return (spec.position[0], spec.position[1], spec.yaw, spec.size[0] / 2, spec.size[1] / 2)


# ----------------------------------------------------------------------------------------
# Builder
# ----------------------------------------------------------------------------------------

class LayoutBuilder:
    """Objects placed so far plus seeded placement helpers.

    margin: minimum footprint gap between any two objects (default 0.02 m, room for the
    gripper pads).
    """

    def __init__(self, rng: np.random.Generator, *, region=STRESS_REGION, margin: float = 0.02):
        self.rng = rng
        self.region = region
        self.margin = margin
        self.objects: list[ObjectSpec] = []
        self._count: dict[str, int] = {}

    # -- ids and specs -----------------------------------------------------------------
    def new(self, category: str, *, color: str | None = None, yaw: float | None = None) -> ObjectSpec:
        """An unplaced object with a fresh id ``<category>_<n>``, a colour from its palette
        (or ``color``) and a random yaw (0 for round categories, unless ``yaw`` is given)."""
        n = self._count.get(category, 0) + 1
        self._count[category] = n
        if color is None:
            color = palette(category)[0]
        if yaw is None:
            yaw = 0.0 if category in _ROUND else float(self.rng.uniform(-math.pi, math.pi))
        return make_object(category, f"{category}_{n}", color=color, yaw=yaw)

    # -- batch tests -------------------------------------------------------------------
    def _cands(self, spec: ObjectSpec, xy: np.ndarray) -> np.ndarray:
        out = np.empty((xy.shape[0], 5))
        out[:, :2] = xy
        out[:, 2:] = (spec.yaw, spec.size[0] / 2, spec.size[1] / 2)
        return out

    def _inside(self, spec: ObjectSpec, xy: np.ndarray) -> np.ndarray:
        (x0, x1), (y0, y1) = self.region
        ex, ey = aabb_half_extents(np.array(spec.size[:2]) / 2, spec.yaw)
        return (xy[:, 0] - ex >= x0) & (xy[:, 0] + ex <= x1) & (xy[:, 1] - ey >= y0) & (xy[:, 1] + ey <= y1)

    def free_mask(self, spec: ObjectSpec, xy: np.ndarray, *, ignore: Iterable[str] = (),
                  away_from: Sequence[tuple[ObjectSpec, float]] = ()) -> np.ndarray:
        """(K,) True where ``spec`` centred at ``xy[k]`` is inside the region, keeps the
        margin to every placed object (except ``ignore``) and the given gap to each
        ``away_from`` object."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        ok = self._inside(spec, xy)
        ign = set(ignore) | {spec.id}
        rects = [rect_of(o) for o in self.objects if o.id not in ign] + [rect_of(o) for o, _ in away_from]
        if rects and ok.any():
            margins = [self.margin] * (len(rects) - len(away_from)) + [g for _, g in away_from]
            idx = np.flatnonzero(ok)
            hit = rects_overlap(self._cands(spec, xy[idx]), np.array(rects), np.array(margins)).any(axis=1)
            ok[idx[hit]] = False
        return ok

    def free(self, spec: ObjectSpec, xy, *, ignore: Iterable[str] = ()) -> bool:
        return bool(self.free_mask(spec, np.asarray(xy, dtype=float)[None], ignore=ignore)[0])

    def _at(self, spec: ObjectSpec, xy) -> ObjectSpec:
        return replace(spec, position=(float(xy[0]), float(xy[1]), TABLE_TOP_Z + spec.size[2] / 2))

    def add(self, spec: ObjectSpec, xy) -> ObjectSpec:
        placed = self._at(spec, xy)
        self.objects.append(placed)
        return placed

    # -- placement -------------------------------------------------------------------------
    def place_free(self, spec: ObjectSpec, *, near=None, ring: tuple[float, float] | None = None,
                   away_from: Sequence[tuple[ObjectSpec, float]] = (), batches: int = 4) -> ObjectSpec:
        """Place ``spec`` at a uniformly drawn free position (on the annulus ``ring`` around
        ``near`` when given), at least the given gap from each ``away_from`` object."""
        (x0, x1), (y0, y1) = self.region
        for k in range(batches + 1):
            n = 16 if k == 0 else BATCH  # a small first batch: most placements succeed at once
            if near is not None and ring is not None:
                r = self.rng.uniform(ring[0], ring[1], n)
                a = self.rng.uniform(-math.pi, math.pi, n)
                xy = np.column_stack([near[0] + r * np.cos(a), near[1] + r * np.sin(a)])
            else:
                xy = np.column_stack([self.rng.uniform(x0, x1, n), self.rng.uniform(y0, y1, n)])
            ok = np.flatnonzero(self.free_mask(spec, xy, away_from=away_from))
            if ok.size:
                return self.add(spec, xy[ok[0]])
        raise LayoutError(f"no free position for {spec.id}")

    def place_apart(self, first: ObjectSpec, second: ObjectSpec, gap: float, *, batches: int = 4
                    ) -> tuple[ObjectSpec, ObjectSpec]:
        """Place two objects at free positions at least ``gap`` apart: a batch of positions
        for each, then the first pair (i, j) that works."""
        (x0, x1), (y0, y1) = self.region
        for _ in range(batches):
            xa = np.column_stack([self.rng.uniform(x0, x1, BATCH), self.rng.uniform(y0, y1, BATCH)])
            xb = np.column_stack([self.rng.uniform(x0, x1, BATCH), self.rng.uniform(y0, y1, BATCH)])
            ma, mb = self.free_mask(first, xa), self.free_mask(second, xb)
            if not ma.any() or not mb.any():
                continue
            ia, ib = np.flatnonzero(ma), np.flatnonzero(mb)
            apart = ~rects_overlap(self._cands(first, xa[ia]), self._cands(second, xb[ib]), gap)
            hit = np.argwhere(apart)
            if hit.size:
                i, j = hit[0]
                return self.add(first, xa[ia[i]]), self.add(second, xb[ib[j]])
        raise LayoutError(f"no pair of positions {gap:.2f} m apart for {first.id} and {second.id}")

    def gap_positions(self, spec: ObjectSpec, anchor: ObjectSpec, gap: float, angles: np.ndarray) -> np.ndarray:
        """(K, 2) centres of ``spec`` on the rays from ``anchor``'s centre at ``angles`` where
        the footprints are ``gap`` apart: the exit of the ray from the Minkowski difference
        A - B grown by a 16-gon that circumscribes the disk of radius ``gap`` (so the true
        gap is in [gap, 1.02 gap])."""
        A = rect_corners(anchor.position, (anchor.size[0] / 2, anchor.size[1] / 2), anchor.yaw)
        B = rect_corners((0.0, 0.0), (spec.size[0] / 2, spec.size[1] / 2), spec.yaw)
        k = np.arange(16) * (2 * math.pi / 16)
        disk = (gap / math.cos(math.pi / 16)) * np.column_stack([np.cos(k), np.sin(k)])
        pts = (A[:, None, None, :] - B[None, :, None, :] + disk[None, None, :, :]).reshape(-1, 2)
        H = convex_hull(pts)
        E = np.roll(H, -1, axis=0) - H
        n = np.column_stack([E[:, 1], -E[:, 0]])  # outward normals of a ccw polygon
        h = (n * H).sum(1)
        u = np.column_stack([np.cos(angles), np.sin(angles)])
        c0 = np.array(anchor.position[:2], dtype=float)
        nu = u @ n.T
        slack = h - n @ c0
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(nu > 1e-12, slack[None, :] / nu, np.inf)
        return c0 + t.min(axis=1)[:, None] * u

    def place_gap(self, spec: ObjectSpec, anchor: ObjectSpec, gap: float, *, angle: float | None = None,
                  away_from: Sequence[tuple[ObjectSpec, float]] = ()) -> ObjectSpec:
        """Place ``spec`` so its footprint is ``gap`` (m) from ``anchor``'s, along ``angle``
        (radians, world frame) or the first free of a batch of random directions."""
        angles = np.array([angle]) if angle is not None else self.rng.uniform(-math.pi, math.pi, BATCH)
        xy = self.gap_positions(spec, anchor, gap, angles)
        ok = np.flatnonzero(self.free_mask(spec, xy, ignore=(anchor.id,), away_from=away_from))
        if ok.size:
            return self.add(spec, xy[ok[0]])
        raise LayoutError(f"no position for {spec.id} at {gap:.3f} m from {anchor.id}")

    def place_offset(self, spec: ObjectSpec, anchor: ObjectSpec, frame: str, right: float, forward: float
                     ) -> ObjectSpec:
        """Place ``spec`` with its centre at ``anchor + right * right_f + forward * forward_f``
        in a viewer frame (offsets in metres)."""
        r, f = frame_axes(frame)
        xy = np.array(anchor.position[:2]) + right * r + forward * f
        if not self.free(spec, xy):
            raise LayoutError(f"{spec.id} does not fit at the requested offset from {anchor.id}")
        return self.add(spec, xy)

    def fill(self, n: int, categories: Sequence[str], *, avoid: Iterable[str] = (),
             away_from: Sequence[tuple[ObjectSpec, float]] = (), max_large: int = 2) -> list[ObjectSpec]:
        """Add ``n`` distractors drawn from ``categories`` minus ``avoid`` (at most
        ``max_large`` bowls / plates / containers in the scene in all). The draws are placed
        largest first; a draw that finds no free spot is redrawn from the categories no
        larger than it, up to 4 times."""
        pool = [c for c in categories if c not in set(avoid)]
        if not pool:
            raise LayoutError("no distractor category left")
        large = sum(1 for o in self.objects if o.category in LARGE)
        draws: list[str] = []
        for _ in range(n):
            choices = [c for c in pool if c not in LARGE or large < max_large]
            if not choices:
                raise LayoutError("no distractor category left")
            c = str(choices[int(self.rng.integers(len(choices)))])
            large += c in LARGE
            draws.append(c)
        area = {c: _area(c) for c in set(pool)}
        out = []
        for c in sorted(draws, key=lambda c: -area[c]):
            for attempt in range(5):
                pal = palette(c)
                spec = self.new(c, color=str(pal[int(self.rng.integers(len(pal)))]))
                try:
                    out.append(self.place_free(spec, away_from=away_from))
                    break
                except LayoutError:
                    smaller = [d for d in pool if area[d] <= area[c] and d not in LARGE]
                    if attempt == 4 or not smaller:
                        raise
                    c = str(smaller[int(self.rng.integers(len(smaller)))])
        return out


def _area(category: str) -> float:
    from ..sim.catalog import category as cat
    sx, sy, _ = cat(category).size
    return sx * sy

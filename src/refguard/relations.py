"""Soft relation scores E_r(i, j; f) in the log domain, each a probability in (0, 1].

Every function is vectorised: it takes the scene graph, the candidate indices ``a`` of
the phrase being constrained (the target, or the anchor being qualified) and ``b`` of the
anchor phrase, and returns log p with shape (F, |a|, |b|) for directional relations (one
slice per frame) or (1, |a|, |b|) for frame-independent ones. Probabilities are clipped
to [p_floor, 1]; the table prunes rows whose relation probability is below
``RelationConfig.p_impossible``.

Geometric near-ties stay uncertain by construction: every score is a smooth function of
a metric quantity, so two candidates a centimetre apart in that quantity get nearly equal
scores and the row weights split.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .geometry import RELATION_AXIS
from .graph import SceneGraph
from .language.query import (ANCHOR_FREE_DIRECTIONAL, ANCHOR_FREE_SIZE, ANCHOR_FREE_UNANCHORED, COMPARATIVE,
                             DIRECTIONAL)

P_FLOOR = 1e-9


@dataclass(frozen=True)
class RelationConfig:
    """Length scales (metres) of the soft relations.

    near:      p = exp(-gap / near_scale)
    next_to:   p = exp(-gap / next_scale) * exp(-vgap / 0.02) (side by side, not stacked)
    closest:   p = exp(-(gap - min_a' gap) / superlative_scale)   (relative to rivals a')
    farthest:  p = exp(-(max_a' gap - gap) / superlative_scale)
    on:        p = overlap(i over j) * exp(-|bottom_i - top_j| / contact_scale)
    in:        p = sigmoid(inside / inside_scale) * [bottom_i below j's rim]
    under:     p = overlap(j over i) * sigmoid((bottom_j - top_i + contact) / contact_scale)
    left_of etc.: p = sigmoid((l - lateral_margin) / lateral_scale) * ((1 + cos theta) / 2)^4
               * exp(-gap / dir_range)
               with l the offset along the relation's axis and theta its angle to the axis
    between:   p = sigmoid(t / s) sigmoid((1 - t) / s) * exp(-d_perp / between_scale)
    leftmost etc.: p = exp(-(best - l_i) / extreme_scale) over the phrase's candidates
    rank k:    p = exp(-|l_(k) - l_i| / extreme_scale), l_(k) the k-th best of the candidates
               (k = 1 is the superlative above, exactly); closest_to / farthest_from and the
               size superlatives rank the same way
    middle:    p = sum_a w_a exp(-|l_a,i - median_a| / extreme_scale) over the frame's two axes
               a (right, forward), w_a from the candidates' spreads (see ``axis_weights``);
               center: like closest, to the centroid of the objects within ``reach`` of the
               robot base
    first / last (rank k): the end is latent: the mean over the ends of the axes the
               candidates are spread along (weights w_a / 2 per end) of the rank-k score
    largest etc.: the rank score on x = log(volume) (largest/smallest) or log(height)
               (tallest/shortest), scale ``size_scale``
    larger_than etc.: p = sigmoid((x_i - x_j - comparative_margin) / comparative_scale), x as
               above
    regions:   see :func:`region_membership`
    """

    near_scale: float = 0.06
    next_scale: float = 0.045
    superlative_scale: float = 0.03
    contact_scale: float = 0.015
    inside_scale: float = 0.01
    lateral_scale: float = 0.015
    lateral_margin: float = 0.02
    dir_range: float = 0.30
    between_scale: float = 0.05
    between_t_scale: float = 0.06
    extreme_scale: float = 0.03
    reach: float = 0.85
    p_impossible: float = 1e-4
    size_scale: float = 0.10
    comparative_margin: float = 0.05
    comparative_scale: float = 0.05
    #: axis readings of middle / first / last: an axis whose spread is below axis_ratio_lo
    #: of the larger spread is no reading; at axis_ratio_hi and above it weighs fully
    axis_ratio_lo: float = 0.25
    axis_ratio_hi: float = 0.50
    region_scale: float = 0.02
    #: the synthetic table extent: the objects' footprints grown by this (m)
    table_margin: float = 0.05


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * x))


def _log(p: np.ndarray) -> np.ndarray:
    return np.log(np.clip(p, P_FLOOR, 1.0))


def _rank_score(x: np.ndarray, rank: int, scale: float, axis: int = 0) -> np.ndarray:
    """p = exp(-|x_(k) - x| / scale) along ``axis``: x_(k) is the k-th largest finite value
    (k = ``rank``); -inf entries are no rivals and get p = 0; where fewer than k finite
    values exist, p = 0. With k = 1 this is exp(-(max x - x) / scale) exactly."""
    x = np.asarray(x, dtype=float)
    srt = -np.sort(-x, axis=axis)  # descending, -inf last
    n = x.shape[axis]
    if rank > n:
        return np.zeros_like(x)
    xk = np.take(srt, [rank - 1], axis=axis)
    with np.errstate(invalid="ignore"):
        d = np.abs(xk - x) if rank > 1 else xk - x
        p = np.exp(-d / scale)
    p[~np.isfinite(x) | ~np.isfinite(np.broadcast_to(xk, x.shape))] = 0.0
    return p


def topological(g: SceneGraph, relation: str, a: np.ndarray, b: np.ndarray,
                cfg: RelationConfig = RelationConfig(), *, rank: int = 1) -> np.ndarray:
    """log p for a frame-independent relation, shape (1, |a|, |b|).

    closest_to / farthest_from rank the candidates a for each anchor object j by their gap
    to j (the anchor itself is no rival of its own: a candidate equal to j is left out);
    ``rank`` k picks the k-th closest / farthest. The comparatives (``larger_than`` ...)
    are computed by :func:`comparative`."""
    if relation in COMPARATIVE:
        return comparative(g, relation, a, b, cfg)
    if relation == "near":
        p = np.exp(-g.gap_block(a, b) / cfg.near_scale)
    elif relation == "next_to":
        p = np.exp(-g.gap_xy_of(a, b) / cfg.next_scale) * np.exp(-g.vgap_of(a, b) / 0.02)
        # stacked objects are not "next to" each other
        p = p * (1.0 - 0.9 * np.maximum(g.overlap_block(a, b), g.overlap_block(b, a).T))
    elif relation in ("closest_to", "farthest_from"):
        G = g.gap_block(a, b)
        x = -G if relation == "closest_to" else G.copy()
        x[np.asarray(a)[:, None] == np.asarray(b)[None, :]] = -np.inf
        p = _rank_score(x, rank, cfg.superlative_scale, axis=0)
    elif relation == "on":
        hd = g.height_diff_block(a, b)
        p = g.overlap_block(a, b) * np.exp(-np.abs(hd) / cfg.contact_scale)
    elif relation == "in":
        ins = g.inside_block(a, b)
        below_rim = _sigmoid((g.top[b][None, :] - g.bottom[a][:, None]) / cfg.contact_scale)
        above_floor = _sigmoid((g.bottom[a][:, None] - g.bottom[b][None, :] + 0.02) / cfg.contact_scale)
        p = _sigmoid(ins / cfg.inside_scale) * below_rim * above_floor
    elif relation == "under":
        ov = np.maximum(g.overlap_block(b, a).T, g.overlap_block(a, b))
        p = ov * _sigmoid((g.bottom[b][None, :] - g.top[a][:, None] + 0.01) / cfg.contact_scale)
    else:
        raise ValueError(f"relation: {relation!r} is not a topological relation")
    return _log(p)[None]


_AXIS = RELATION_AXIS  # relation -> (frame axis, sign): refguard.geometry


def directional(g: SceneGraph, relation: str, a: np.ndarray, b: np.ndarray, frames: Sequence[str],
                cfg: RelationConfig = RelationConfig()) -> np.ndarray:
    """log p for left_of / right_of / in_front_of / behind, shape (F, |a|, |b|)."""
    if relation not in _AXIS:
        raise ValueError(f"relation: {relation!r} is not a directional relation")
    axis, sign = _AXIS[relation]
    dist_term = np.exp(-g.gap_block(a, b) / cfg.dir_range)
    P = np.stack([g.positions_in(f) for f in frames])  # (F, N, 2), all frames at once
    D = P[:, a, None, :] - P[:, None, b, :]               # (F, |a|, |b|, 2)
    l = sign * D[..., axis]
    r = np.sqrt(D[..., 0] ** 2 + D[..., 1] ** 2)
    cos = l / np.maximum(r, 1e-9)
    p = _sigmoid((l - cfg.lateral_margin) / cfg.lateral_scale) * ((1.0 + cos) / 2.0) ** 4 * dist_term[None]
    return _log(p)


def between(g: SceneGraph, a: np.ndarray, b1: np.ndarray, b2: np.ndarray,
            cfg: RelationConfig = RelationConfig()) -> np.ndarray:
    """log p that a lies between b1 and b2 (horizontal), shape (|a|, |b1|, |b2|)."""
    ca = g.centre[a, :2][:, None, None, :]
    p1 = g.centre[b1, :2][None, :, None, :]
    p2 = g.centre[b2, :2][None, None, :, :]
    seg = p2 - p1
    L2 = np.maximum(np.sum(seg * seg, axis=3), 1e-9)
    t = np.sum((ca - p1) * seg, axis=3) / L2
    proj = p1 + t[..., None] * seg
    dperp = np.linalg.norm(ca - proj, axis=3)
    # scale the end tolerance by segment length so short segments are not all-or-nothing
    s = cfg.between_t_scale / np.sqrt(L2)
    p = _sigmoid(t / s) * _sigmoid((1.0 - t) / s) * np.exp(-dperp / cfg.between_scale)
    return _log(p)


_EXTREME = {"leftmost": (0, -1.0), "rightmost": (0, 1.0), "frontmost": (1, -1.0), "backmost": (1, 1.0)}


def _size_key(g: SceneGraph, relation: str) -> tuple[np.ndarray, float]:
    """(x per object, sign): x = log volume for larger / smaller, log height for taller /
    shorter; sign +1 when more x is better."""
    if relation in ("largest", "smallest", "larger_than", "smaller_than"):
        x = np.log(np.maximum(np.prod(g.size, axis=1), 1e-12))
    else:
        x = np.log(np.maximum(g.size[:, 2], 1e-6))
    sign = 1.0 if relation in ("largest", "tallest", "larger_than", "taller_than") else -1.0
    return x, sign


def comparative(g: SceneGraph, relation: str, a: np.ndarray, b: np.ndarray,
                cfg: RelationConfig = RelationConfig()) -> np.ndarray:
    """log p of a size comparative, shape (1, |a|, |b|):
    p = sigmoid((s (x_i - x_j) - comparative_margin) / comparative_scale), x = log volume
    (larger_than / smaller_than) or log height (taller_than / shorter_than), s = +1 for
    larger / taller and -1 for smaller / shorter. Equal sizes give p = sigmoid(-1) ~ 0.27."""
    if relation not in COMPARATIVE:
        raise ValueError(f"relation: {relation!r} is not a comparative")
    x, sign = _size_key(g, relation)
    d = sign * (x[a][:, None] - x[b][None, :])
    return _log(_sigmoid((d - cfg.comparative_margin) / cfg.comparative_scale))[None]


def axis_weights(P: np.ndarray, cfg: RelationConfig = RelationConfig()) -> np.ndarray:
    """Weights (2,) of the two axis readings (right, forward) of candidate positions P (n, 2).

    spread_a = max - min of the positions along axis a; rho_a = spread_a / max spread;
    w_a = clip((rho_a - axis_ratio_lo) / (axis_ratio_hi - axis_ratio_lo), 0, 1) (the larger
    axis has w = 1), normalised. A row of candidates reads along its own axis only; when
    both spreads are comparable both readings weigh equally (the axis is latent)."""
    spread = P.max(axis=0) - P.min(axis=0) if len(P) else np.zeros(2)
    top = float(spread.max())
    if top <= 1e-9:
        return np.array([1.0, 0.0])
    rho = spread / top
    lo, hi = cfg.axis_ratio_lo, cfg.axis_ratio_hi
    w = np.clip((rho - lo) / max(hi - lo, 1e-9), 0.0, 1.0)
    w[int(np.argmax(spread))] = 1.0
    return w / w.sum()


def anchor_free(g: SceneGraph, relation: str, a: np.ndarray, frames: Sequence[str],
                cfg: RelationConfig = RelationConfig(), *, rank: int = 1) -> np.ndarray:
    """log p of an anchor-free constraint over the phrase's candidates a, shape (F, |a|)
    for the frame-dependent ones (one row per frame), (1, |a|) for center and the size
    superlatives.

    Superlatives are relative to the other candidates for the same phrase, so with a
    single candidate every anchor-free constraint holds (p = 1). ``rank`` k (leftmost ...,
    the size superlatives, first / last) is the k-th from that end; fewer than k
    candidates give p = 0 everywhere.
    """
    framed = relation in ANCHOR_FREE_DIRECTIONAL or relation in ANCHOR_FREE_UNANCHORED
    F = len(frames) if framed else 1
    out = np.zeros((F, len(a)))
    if len(a) == 0:
        return out
    if len(a) == 1 and rank == 1:
        return out
    if relation == "center":
        # the centre of the tabletop scene: centroid of the objects within the arm's reach
        # (objects far off the table must not drag it), all objects if none is in reach
        xy = g.centre[:, :2]
        near = np.linalg.norm(xy, axis=1) <= cfg.reach
        c = xy[near].mean(axis=0) if near.any() else xy.mean(axis=0)
        d = np.linalg.norm(g.centre[a, :2] - c, axis=1)
        out[0] = _log(np.exp(-(d - d.min()) / cfg.extreme_scale))
        return out
    if relation in ANCHOR_FREE_SIZE:
        x, sign = _size_key(g, relation)
        out[0] = _log(_rank_score(sign * x[a], rank, cfg.size_scale))
        return out
    for k, f in enumerate(frames[:F]):
        P = g.positions_in(f)[a]
        if relation == "middle":
            w = axis_weights(P, cfg)
            p = np.zeros(len(a))
            for ax in (0, 1):
                if w[ax] > 0:
                    x = P[:, ax]
                    p += w[ax] * np.exp(-np.abs(x - np.median(x)) / cfg.extreme_scale)
            out[k] = _log(p)
        elif relation in ANCHOR_FREE_UNANCHORED:
            # the end the count starts from is latent: first and last read the same ends
            w = axis_weights(P, cfg)
            p = np.zeros(len(a))
            for ax in (0, 1):
                if w[ax] > 0:
                    for sign in (-1.0, 1.0):
                        p += 0.5 * w[ax] * _rank_score(sign * P[:, ax], rank, cfg.extreme_scale)
            out[k] = _log(p)
        else:
            axis, sign = _EXTREME[relation]
            out[k] = _log(_rank_score(sign * P[:, axis], rank, cfg.extreme_scale))
    return out


# ----------------------------------------------------------------------------------------
# Table regions
# ----------------------------------------------------------------------------------------

#: Region -> (u range, v range) in normalised table coordinates: u along the frame's right
#: axis, v along its forward axis (away from the viewer), both in [-1, 1] across the table.
#: ``center`` is read in the table's own axes (frame-free).
REGION_BOX = {
    "center": ((-1 / 3, 1 / 3), (-1 / 3, 1 / 3)),
    "left": ((-1.0, 0.0), (-1.0, 1.0)), "right": ((0.0, 1.0), (-1.0, 1.0)),
    "front": ((-1.0, 1.0), (-1.0, 0.0)), "back": ((-1.0, 1.0), (0.0, 1.0)),
    "front_left": ((-1.0, 0.0), (-1.0, 0.0)), "front_right": ((0.0, 1.0), (-1.0, 0.0)),
    "back_left": ((-1.0, 0.0), (0.0, 1.0)), "back_right": ((0.0, 1.0), (0.0, 1.0)),
}
#: Where a place into the region aims (normalised coordinates); the goal is the free spot
#: of the region nearest to it.
REGION_AIM = {
    "center": (0.0, 0.0), "left": (-0.55, 0.0), "right": (0.55, 0.0), "front": (0.0, -0.55),
    "back": (0.0, 0.55), "front_left": (-0.6, -0.6), "front_right": (0.6, -0.6),
    "back_left": (-0.6, 0.6), "back_right": (0.6, 0.6),
}


def table_extent(g: SceneGraph, table: int, region: str, frame: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centre (2,), half extents (2,), axes (2, 2) rows = u, v directions in world xy) of
    the table object ``table`` as read for ``region`` in ``frame``.

    ``center`` uses the table's own box axes (frame-free). The other regions use the
    frame's (right, forward) axes and the table footprint's extent along them (the box of
    the footprint's corners projected onto those axes)."""
    c = g.centre[table, :2]
    if region == "center":
        axes = np.stack([g.ax[table], g.ay[table]])
        return c, g.half[table, :2].copy(), axes
    M = g.scene.axes(frame).as_matrix()[:, :2]  # rows: right, forward (world xy)
    M = M / np.maximum(np.linalg.norm(M, axis=1, keepdims=True), 1e-9)
    hx, hy = g.half[table, 0], g.half[table, 1]
    corners = c + np.array([[sx * hx, sy * hy] for sx in (-1, 1) for sy in (-1, 1)]) @ \
        np.stack([g.ax[table], g.ay[table]])
    proj = (corners - c) @ M.T  # (4, 2)
    half = np.maximum(np.abs(proj).max(axis=0), 1e-6)
    return c, half, M


def region_membership(g: SceneGraph, table: int, region: str, a: np.ndarray, frames: Sequence[str],
                      cfg: RelationConfig = RelationConfig()) -> np.ndarray:
    """log p that the objects a stand in ``region`` of the table, shape (F, |a|) (one row
    for ``center``).

    With the object's centre at (u, v) metres from the table centre along the region's
    axes (:func:`table_extent`) and the region's box [u0, u1] x [v0, v1] (``REGION_BOX``
    times the half extents), p = prod over the two axes of
    sigmoid((u - u0) / s) sigmoid((u1 - u) / s), s = ``region_scale``; an open side (the
    table's edge) is not bounded (an object hanging over the edge still counts)."""
    F = 1 if region == "center" else len(frames)
    out = np.zeros((F, len(a)))
    (u0, u1), (v0, v1) = REGION_BOX[region]
    for k, f in enumerate(frames[:F]):
        c, half, M = table_extent(g, table, region, f)
        uv = (g.centre[a, :2] - c) @ M.T  # (|a|, 2)
        p = np.ones(len(a))
        for ax, (lo, hi) in enumerate(((u0, u1), (v0, v1))):
            x = uv[:, ax]
            if lo > -1.0:
                p = p * _sigmoid((x - lo * half[ax]) / cfg.region_scale)
            if hi < 1.0:
                p = p * _sigmoid((hi * half[ax] - x) / cfg.region_scale)
        out[k] = _log(p)
    return out


def region_distance_rank(g: SceneGraph, table: int, region: str, relation: str, a: np.ndarray,
                         frames: Sequence[str], cfg: RelationConfig = RelationConfig(), *,
                         rank: int = 1) -> np.ndarray:
    """log p of "closest to / farthest from the table region" ("the bowl closest to the
    table center"), shape (F, |a|) (one row for ``center``): the rank score
    (``_rank_score``, scale ``superlative_scale``) of the candidates' distances to the
    region's aim point (``REGION_AIM``) in frame f."""
    F = 1 if region == "center" else len(frames)
    out = np.zeros((F, len(a)))
    for k, f in enumerate(frames[:F]):
        c, half, M = table_extent(g, table, region, f)
        aim = c + (np.array(REGION_AIM[region]) * half) @ M
        d = np.linalg.norm(g.centre[a, :2] - aim, axis=1)
        x = -d if relation == "closest_to" else d
        out[k] = _log(_rank_score(x, rank, cfg.superlative_scale))
    return out


def region_free_spot(g: SceneGraph, table: int, region: str, frame: str, moving: int,
                     cfg: RelationConfig = RelationConfig(), *, clearance: float = 0.01,
                     step: float = 0.02, ignore: Sequence[int] = (), within: bool = True) -> np.ndarray | None:
    """The goal (x, y) of placing object ``moving`` in ``region``: the point of a
    ``step`` grid over the region's box that is at least ``r + clearance`` from every
    other object's footprint (r the moving object's footprint radius) and nearest the
    region's aim point (``REGION_AIM``); None when the region has no free spot. With
    ``within`` the whole object stays on the table (the grid is kept r + clearance inside
    its edge); without (a synthetic table, which only bounds the objects seen) the centre
    does. The table, the moving object and ``ignore`` are no obstacles."""
    c, half, M = table_extent(g, table, region, frame)
    r = float(np.hypot(*g.half[moving, :2]))
    pad = r + clearance
    (u0, u1), (v0, v1) = REGION_BOX[region]
    lo = np.array([u0 * half[0], v0 * half[1]])
    hi = np.array([u1 * half[0], v1 * half[1]])
    edge = pad if within else 0.0
    lo = np.maximum(lo, -half + edge)
    hi = np.minimum(hi, half - edge)
    if np.any(hi < lo):
        return None
    us = np.arange(lo[0], hi[0] + 1e-9, step) if hi[0] > lo[0] else np.array([lo[0]])
    vs = np.arange(lo[1], hi[1] + 1e-9, step) if hi[1] > lo[1] else np.array([lo[1]])
    U, Vv = np.meshgrid(us, vs, indexing="ij")
    uv = np.stack([U.ravel(), Vv.ravel()], axis=1)
    pts = c + uv @ M  # world xy
    others = np.array([k for k in range(g.n) if k not in (table, moving) and k not in set(ignore)], dtype=int)
    if others.size:
        lx, ly = g._local_block(pts, others)  # (K, |others|)
        dx = np.maximum(np.abs(lx) - g.half[others, 0], 0.0)
        dy = np.maximum(np.abs(ly) - g.half[others, 1], 0.0)
        free = (np.hypot(dx, dy) >= pad).all(axis=1)
    else:
        free = np.ones(len(pts), dtype=bool)
    if not free.any():
        return None
    aim = np.array(REGION_AIM[region]) * half
    d = np.linalg.norm(uv - aim, axis=1)
    d[~free] = np.inf
    return pts[int(np.argmin(d))]


def is_directional(relation: str) -> bool:
    return relation in DIRECTIONAL or relation in ANCHOR_FREE_DIRECTIONAL or relation in ANCHOR_FREE_UNANCHORED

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

from .graph import SceneGraph
from .language.query import ANCHOR_FREE_DIRECTIONAL, DIRECTIONAL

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
    middle:    p = exp(-|l_i - median| / extreme_scale); center: like closest, to the centroid
               of the objects within ``reach`` of the robot base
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


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * x))


def _log(p: np.ndarray) -> np.ndarray:
    return np.log(np.clip(p, P_FLOOR, 1.0))


def topological(g: SceneGraph, relation: str, a: np.ndarray, b: np.ndarray,
                cfg: RelationConfig = RelationConfig()) -> np.ndarray:
    """log p for a frame-independent relation, shape (1, |a|, |b|)."""
    if relation == "near":
        p = np.exp(-g.gap_block(a, b) / cfg.near_scale)
    elif relation == "next_to":
        p = np.exp(-g.gap_xy_of(a, b) / cfg.next_scale) * np.exp(-g.vgap_of(a, b) / 0.02)
        # stacked objects are not "next to" each other
        p = p * (1.0 - 0.9 * np.maximum(g.overlap_block(a, b), g.overlap_block(b, a).T))
    elif relation in ("closest_to", "farthest_from"):
        G = g.gap_block(a, b)
        if relation == "closest_to":
            p = np.exp(-(G - G.min(axis=0, keepdims=True)) / cfg.superlative_scale)
        else:
            p = np.exp(-(G.max(axis=0, keepdims=True) - G) / cfg.superlative_scale)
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


_AXIS = {"left_of": (0, -1.0), "right_of": (0, 1.0), "in_front_of": (1, -1.0), "behind": (1, 1.0)}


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


def anchor_free(g: SceneGraph, relation: str, a: np.ndarray, frames: Sequence[str],
                cfg: RelationConfig = RelationConfig()) -> np.ndarray:
    """log p of an anchor-free constraint over the phrase's candidates a, shape (F, |a|).

    Superlatives are relative to the other candidates for the same phrase, so with a
    single candidate every anchor-free constraint holds (p = 1).
    """
    F = len(frames) if relation in ANCHOR_FREE_DIRECTIONAL else 1
    out = np.zeros((F, len(a)))
    if len(a) == 0:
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
    for k, f in enumerate(frames[:F]):
        P = g.positions_in(f)[a]
        if relation == "middle":
            x = P[:, 0]
            med = np.median(x)
            out[k] = _log(np.exp(-np.abs(x - med) / cfg.extreme_scale))
        else:
            axis, sign = _EXTREME[relation]
            x = sign * P[:, axis]
            out[k] = _log(np.exp(-(x.max() - x) / cfg.extreme_scale))
    return out


def is_directional(relation: str) -> bool:
    return relation in DIRECTIONAL or relation in ANCHOR_FREE_DIRECTIONAL

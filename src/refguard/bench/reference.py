"""A plain-Python, per-row reference of the joint hypothesis table.

It scores the same rows h = (i, j_1..j_m, f) as :func:`refguard.hypotheses.build_table`,

    s_h = E_obj(o_i, q_t) + sum_k E_obj(o_{j_k}, q_a^k) + log pi_F(f)
          + sum_k E_{r^k}(x_k, j_k; f) + sum_{r in R^0} E_r(i; f),

prunes the same hard violations, and normalises w_h = exp(s_h) / sum_{h'} exp(s_h'), but
by looping over every row in Python and evaluating each relation for that row's objects
with :mod:`math`. The pairwise geometry (separating-axis surface gap, footprint overlap,
inside distance, viewer-frame offsets) is written per pair from the scene's boxes and never
touches :mod:`refguard.graph` or :mod:`refguard.relations`; E_obj comes from
:func:`refguard.evidence.object_evidence` (the unary term is not what the comparison is
about). It exists to check the vectorised core and as the baseline of ``refguard bench
perf``: it is the direct reading of the formulas, with no vectorisation.

Semantics taken from the core's documentation (``hypotheses.py``, ``relations.py``):

- x_k, the variable an anchor qualifies, is the target (``relates == "target"``) or the
  earlier anchor ``relates``; for a ``place`` an anchor after the destination that relates
  to ``"target"`` qualifies the destination (the target is in the gripper). A ``between`` pair constrains the variable its first anchor qualifies.
- For a ``place``, the destination relation (anchor 0) is the goal of the motion: ``in``
  requires a receptacle the held object fits in, ``on`` a support at least 30% of the
  object's footprint, and it adds no score; a ``between`` pair that includes the
  destination is a goal too and adds no score.
- Superlatives (``closest_to``, ``farthest_from``, ``leftmost`` ...) compare a row's object
  with every candidate of the same phrase (for closest_to / farthest_from, except the
  anchor object itself).
- Anchor-free constraints qualify the pick target, or a place's destination. When that
  phrase's candidates mix full matches and partial ones (fit = exp(E_obj - perception) <
  0.999: a look-alike, a near colour), a full match's p is (1 - rho) p(among the full
  matches) + rho p(among all), rho = the largest partial fit; a partial one keeps
  p(among all). A candidate's fit also counts the phrase's frame-free qualifiers (anchors
  with ``on`` / ``in`` / ``under`` / ``near`` / ``next_to`` that qualify it, not negated):
  q = the best p over the anchor's candidates (itself left out) over the best candidate's,
  1 from 0.5 on, else q ("the smallest carton on the shelf" ranks the cartons on the shelf). A
  size word ("small", "big") that no candidate of its phrase states scores as its superlative
  among them (``hypotheses.relative_sizes``). ``center``
  is the centroid of the objects within ``RelationConfig.reach`` of the robot base (all
  objects if none is).
- An unspecified frame cue spreads pi_F uniformly over the robot frame and the human view
  (the user frame when posed, else the external-or-first camera); another camera enters
  only when named.

Clarification restrictions are not modelled except ``restrict_referents``,
``restrict_anchors`` and ``answer_frame``; ``restrict_frames`` is refused.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Callable, Sequence

from ..evidence import Matcher, default_matcher, object_evidence, perception_term
from ..frames import ROBOT, USER
from ..hypotheses import SCOPE_RELATIONS, TableConfig, relative_sizes
from ..language.query import ANCHOR_FREE_DIRECTIONAL, DIRECTIONAL, PrimitiveQuery
from ..relations import RelationConfig
from ..scene import ObjectNode, Scene

P_FLOOR = 1e-9
#: footprint sample fractions of the full extent, as in the core (5 x 5 = 25 points)
GRID = tuple(-0.4 + k * (0.8 / 4) for k in range(4)) + (0.4,)


# ----------------------------------------------------------------------------------------
# Pairwise geometry, one pair at a time
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Box:
    """An object's box reduced to what the geometry needs."""

    cx: float
    cy: float
    cz: float
    hx: float
    hy: float
    hz: float
    ax: tuple[float, float]   # local x axis in the world plane
    ay: tuple[float, float]   # local y axis

    @property
    def bottom(self) -> float:
        return self.cz - self.hz

    @property
    def top(self) -> float:
        return self.cz + self.hz

    @staticmethod
    def of(o: ObjectNode) -> "Box":
        c, s = math.cos(o.yaw), math.sin(o.yaw)
        return Box(float(o.position[0]), float(o.position[1]), float(o.position[2]),
                   o.size[0] / 2, o.size[1] / 2, o.size[2] / 2, (c, s), (-s, c))


def _dot(u: tuple[float, float], v: tuple[float, float]) -> float:
    return u[0] * v[0] + u[1] * v[1]


def surface_gap_xy(a: Box, b: Box) -> float:
    """Horizontal gap between two oriented footprints by separating axes.

    gap = max(0, max_u |u . (c_b - c_a)| - r_a(u) - r_b(u)) over the four edge normals and
    the centre line u_c, with r(u) = h_x |u . a_x| + h_y |u . a_y|. A lower bound of the true
    distance, 0 when the footprints touch or overlap.
    """
    d = (b.cx - a.cx, b.cy - a.cy)
    dist = math.hypot(d[0], d[1])
    m = max(dist, 1e-9)
    u_c = (d[0] / m, d[1] / m)
    best = -math.inf
    for u in (a.ax, a.ay, b.ax, b.ay, u_c):
        r_a = a.hx * abs(_dot(u, a.ax)) + a.hy * abs(_dot(u, a.ay))
        r_b = b.hx * abs(_dot(u, b.ax)) + b.hy * abs(_dot(u, b.ay))
        best = max(best, abs(_dot(u, d)) - r_a - r_b)
    return max(best, 0.0)


def vertical_gap(a: Box, b: Box) -> float:
    """Gap between the z intervals: max(0, bottom_a - top_b, bottom_b - top_a)."""
    return max(0.0, a.bottom - b.top, b.bottom - a.top)


def _local(p: tuple[float, float], b: Box) -> tuple[float, float]:
    rel = (p[0] - b.cx, p[1] - b.cy)
    return _dot(rel, b.ax), _dot(rel, b.ay)


def footprint_overlap(a: Box, b: Box) -> float:
    """Fraction of a's footprint over b's: the share of a's 25 sample points (fractions
    :data:`GRID` of its full extents) inside b's footprint."""
    n_in = 0
    for gx in GRID:
        for gy in GRID:
            sx, sy = 2 * a.hx * gx, 2 * a.hy * gy
            p = (a.cx + sx * a.ax[0] + sy * a.ay[0], a.cy + sx * a.ax[1] + sy * a.ay[1])
            lx, ly = _local(p, b)
            if abs(lx) <= b.hx and abs(ly) <= b.hy:
                n_in += 1
    return n_in / (len(GRID) ** 2)


def inside_distance(a: Box, b: Box) -> float:
    """Signed distance of a's centre to b's footprint boundary, > 0 inside:
    min(h_x^b - |l_x|, h_y^b - |l_y|) with l the centre in b's local frame."""
    lx, ly = _local((a.cx, a.cy), b)
    return min(b.hx - abs(lx), b.hy - abs(ly))


def viewer_offset(a: Box, b: Box, right: tuple[float, float], forward: tuple[float, float]) -> tuple[float, float]:
    """Offset of a from b in a frame's viewer axes: (right . (c_a - c_b), forward . (c_a - c_b))."""
    d = (a.cx - b.cx, a.cy - b.cy)
    return _dot(right, d), _dot(forward, d)


class PairGeometry:
    """Pairwise geometry of one scene, computed on first use per ordered pair.

    With ``cache=False`` every call recomputes from the boxes (the fully naive reading).
    """

    def __init__(self, scene: Scene, *, cache: bool = True):
        self.boxes = [Box.of(o) for o in scene.objects]
        self._cache: dict[tuple[str, int, int], float] | None = {} if cache else None

    def _get(self, key: str, i: int, j: int, fn: Callable[[Box, Box], float]) -> float:
        if self._cache is None:
            return fn(self.boxes[i], self.boxes[j])
        k = (key, i, j)
        v = self._cache.get(k)
        if v is None:
            v = fn(self.boxes[i], self.boxes[j])
            self._cache[k] = v
        return v

    def gap_xy(self, i: int, j: int) -> float:
        return 0.0 if i == j else self._get("gap_xy", i, j, surface_gap_xy)

    def vgap(self, i: int, j: int) -> float:
        return vertical_gap(self.boxes[i], self.boxes[j])

    def gap(self, i: int, j: int) -> float:
        """3D surface gap sqrt(gap_xy^2 + vgap^2)."""
        return math.sqrt(self.gap_xy(i, j) ** 2 + self.vgap(i, j) ** 2)

    def overlap(self, i: int, j: int) -> float:
        return 0.0 if i == j else self._get("overlap", i, j, footprint_overlap)

    def inside(self, i: int, j: int) -> float:
        return inside_distance(self.boxes[i], self.boxes[j])


# ----------------------------------------------------------------------------------------
# Relation probabilities for one row
# ----------------------------------------------------------------------------------------

def _sigmoid(x: float) -> float:
    """Logistic 1 / (1 + e^-x), computed without overflow."""
    if x >= 0:
        return 1.0 / (1.0 + math.exp(-x))
    e = math.exp(x)
    return e / (1.0 + e)


def _log_p(p: float) -> float:
    return math.log(min(max(p, P_FLOOR), 1.0))


_AXIS = {"left_of": (0, -1.0), "right_of": (0, 1.0), "in_front_of": (1, -1.0), "behind": (1, 1.0)}
_EXTREME = {"leftmost": (0, -1.0), "rightmost": (0, 1.0), "frontmost": (1, -1.0), "backmost": (1, 1.0)}


def relation_p(geo: PairGeometry, relation: str, i: int, j: int, rivals: Sequence[int],
               axes: tuple[tuple[float, float], tuple[float, float]] | None, cfg: RelationConfig) -> float:
    """p of ``relation(i, j)`` (unclipped), the formulas of :class:`RelationConfig`.

    ``rivals`` are the candidates of i's phrase (for the superlatives); ``axes`` the frame's
    (right, forward) for a directional relation.
    """
    b = geo.boxes
    if relation == "near":
        return math.exp(-geo.gap(i, j) / cfg.near_scale)
    if relation == "next_to":
        stacked = max(geo.overlap(i, j), geo.overlap(j, i))
        return (math.exp(-geo.gap_xy(i, j) / cfg.next_scale) * math.exp(-geo.vgap(i, j) / 0.02)
                * (1.0 - 0.9 * stacked))
    if relation == "closest_to":
        # the anchor object is no rival of its own
        best = min(geo.gap(r, j) for r in rivals if r != j)
        return math.exp(-(geo.gap(i, j) - best) / cfg.superlative_scale)
    if relation == "farthest_from":
        best = max(geo.gap(r, j) for r in rivals if r != j)
        return math.exp(-(best - geo.gap(i, j)) / cfg.superlative_scale)
    if relation == "on":
        return geo.overlap(i, j) * math.exp(-abs(b[i].bottom - b[j].top) / cfg.contact_scale)
    if relation == "in":
        below_rim = _sigmoid((b[j].top - b[i].bottom) / cfg.contact_scale)
        above_floor = _sigmoid((b[i].bottom - b[j].bottom + 0.02) / cfg.contact_scale)
        return _sigmoid(geo.inside(i, j) / cfg.inside_scale) * below_rim * above_floor
    if relation == "under":
        ov = max(geo.overlap(j, i), geo.overlap(i, j))
        return ov * _sigmoid((b[j].bottom - b[i].top + 0.01) / cfg.contact_scale)
    if relation in _AXIS:
        assert axes is not None
        axis, sign = _AXIS[relation]
        off = viewer_offset(b[i], b[j], *axes)
        l = sign * off[axis]
        cos = l / max(math.hypot(off[0], off[1]), 1e-9)
        return (_sigmoid((l - cfg.lateral_margin) / cfg.lateral_scale) * ((1.0 + cos) / 2.0) ** 4
                * math.exp(-geo.gap(i, j) / cfg.dir_range))
    raise ValueError(f"relation: {relation!r} is not a pairwise relation")


def between_p(geo: PairGeometry, i: int, j1: int, j2: int, cfg: RelationConfig) -> float:
    """p that i lies between j1 and j2 (horizontal centres):
    t = (c_i - c_1) . (c_2 - c_1) / L^2, s = t_scale / L,
    p = sigmoid(t / s) sigmoid((1 - t) / s) exp(-d_perp / between_scale)."""
    a, p1, p2 = geo.boxes[i], geo.boxes[j1], geo.boxes[j2]
    seg = (p2.cx - p1.cx, p2.cy - p1.cy)
    L2 = max(_dot(seg, seg), 1e-9)
    ca = (a.cx - p1.cx, a.cy - p1.cy)
    t = _dot(ca, seg) / L2
    dperp = math.hypot(ca[0] - t * seg[0], ca[1] - t * seg[1])
    s = cfg.between_t_scale / math.sqrt(L2)
    return _sigmoid(t / s) * _sigmoid((1.0 - t) / s) * math.exp(-dperp / cfg.between_scale)


def anchor_free_p(geo: PairGeometry, relation: str, i: int, rivals: Sequence[int],
                  axes: tuple[tuple[float, float], tuple[float, float]] | None, cfg: RelationConfig) -> float:
    """p of an anchor-free constraint on i among its phrase's candidates ``rivals``.

    leftmost etc.: exp(-(max_r s x_r - s x_i) / extreme_scale) with x the position on the
    frame axis and s its sign; middle: sum_a w_a exp(-|x_a,i - median_r x_a,r| / extreme_scale)
    over the right and forward axes, w_a from the rivals' spreads; center: exp(-(d_i - min_r d_r) / extreme_scale), d the distance to the
    centroid of the objects within ``cfg.reach`` of the robot base (all objects if none).
    """
    b = geo.boxes
    if relation in ("largest", "smallest", "tallest", "shortest"):
        # exp(-(max_r s x_r - s x_i) / size_scale), x = log volume (log height for tall / short)
        sign = 1.0 if relation in ("largest", "tallest") else -1.0

        def key(r: int) -> float:
            h = 2.0 * b[r].hz
            vol = (2.0 * b[r].hx) * (2.0 * b[r].hy) * h
            return sign * math.log(max(vol, 1e-12) if relation in ("largest", "smallest") else max(h, 1e-6))

        return math.exp(-(max(key(r) for r in rivals) - key(i)) / cfg.size_scale)
    if relation == "center":
        pool = [o for o in b if math.hypot(o.cx, o.cy) <= cfg.reach] or list(b)
        cx = sum(o.cx for o in pool) / len(pool)
        cy = sum(o.cy for o in pool) / len(pool)
        d = {r: math.hypot(b[r].cx - cx, b[r].cy - cy) for r in rivals}
        return math.exp(-(d[i] - min(d.values())) / cfg.extreme_scale)
    assert axes is not None
    right, forward = axes

    def pos(r: int) -> tuple[float, float]:
        return _dot(right, (b[r].cx, b[r].cy)), _dot(forward, (b[r].cx, b[r].cy))

    if relation == "middle":
        # each axis (right, forward) is a reading, weighted by the candidates' spread along
        # it relative to the larger spread: w = clip((rho - lo) / (hi - lo), 0, 1), the
        # larger axis 1, normalised
        spreads = [max(pos(r)[ax] for r in rivals) - min(pos(r)[ax] for r in rivals) for ax in (0, 1)]
        top = max(spreads)
        if top <= 1e-9:
            w = [1.0, 0.0]
        else:
            major = 0 if spreads[0] >= spreads[1] else 1
            w = [1.0 if ax == major else min(max((spreads[ax] / top - cfg.axis_ratio_lo)
                                                 / max(cfg.axis_ratio_hi - cfg.axis_ratio_lo, 1e-9), 0.0), 1.0)
                 for ax in (0, 1)]
        total = sum(w)
        p = 0.0
        for ax in (0, 1):
            if w[ax] <= 0:
                continue
            xs = sorted(pos(r)[ax] for r in rivals)
            n = len(xs)
            med = xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])
            p += (w[ax] / total) * math.exp(-abs(pos(i)[ax] - med) / cfg.extreme_scale)
        return p
    axis, sign = _EXTREME[relation]
    best = max(sign * pos(r)[axis] for r in rivals)
    return math.exp(-(best - sign * pos(i)[axis]) / cfg.extreme_scale)


# ----------------------------------------------------------------------------------------
# The table
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ReferenceRow:
    """One valid row: frame, object ids (target, anchor_0, ...), s_h and w_h."""

    frame: str
    objects: tuple[str, ...]
    score: float
    weight: float


@dataclass(frozen=True)
class ReferenceTable:
    frames: tuple[str, ...]
    rows: tuple[ReferenceRow, ...]
    #: B(i) over the referent variable (target for pick, destination for place), heaviest first
    belief: tuple[tuple[str, float], ...]
    empty_reason: str | None = None

    @property
    def n_rows(self) -> int:
        return len(self.rows)


def reference_frame_prior(scene: Scene, query: PrimitiveQuery,
                          cfg: TableConfig = TableConfig()) -> tuple[tuple[str, float], ...] | str:
    """pi_F as (frame, log prior) pairs, or the name of the unavailable frame cue.

    No directional term: the robot frame alone (a ``user`` / ``camera`` cue names its frame
    when the scene has it). Explicit cue: its frame (``user`` -> the user frame when posed,
    else the external-or-first camera; ``camera`` -> the external-or-first camera), with
    mass ``explicit_cue_mass`` and the rest spread over the other viewer frames.
    Unspecified: uniform over the viewer frames, robot and the human view (user if posed,
    else the external-or-first camera).
    """
    if query.restrict_frames is not None:
        raise ValueError("query.restrict_frames: the reference does not model frame restrictions")
    cue = query.frame_cue
    if not query.needs_frame:
        f = ROBOT
        if cue == "user" and scene.human_view_frame():
            f = scene.human_view_frame() or ROBOT
        elif cue == "camera" and scene.default_camera_frame():
            f = scene.default_camera_frame() or ROBOT
        return ((f, 0.0),)
    human = USER if scene.user is not None else scene.default_camera_frame()
    viewer = [ROBOT] + ([human] if human is not None else [])
    chosen = {"robot": ROBOT, "user": human, "camera": scene.default_camera_frame()}.get(cue)
    if cue in ("user", "camera") and chosen is None:
        return cue
    if chosen is None:
        return tuple((f, -math.log(len(viewer))) for f in viewer)
    others = [f for f in viewer if f != chosen]
    m = cfg.explicit_cue_mass
    if m >= 1.0 or not others:
        return ((chosen, 0.0),)
    return ((chosen, math.log(m)),) + tuple((f, math.log((1.0 - m) / len(others))) for f in others)


def reference_table(scene: Scene, query: PrimitiveQuery, *, config: TableConfig = TableConfig(),
                    matcher: Matcher | None = None, cache_pairs: bool = True) -> ReferenceTable:
    """Score, prune and normalise every row of ``query`` on ``scene`` one row at a time.

    ``cache_pairs`` memoises the pairwise geometry per ordered pair inside this call
    (default True); relation scores are always evaluated per row.
    """
    objs = scene.objects
    ids = [o.id for o in objs]
    held = scene.held
    held_idx = ids.index(held) if held is not None else None
    ev, rc = config.evidence, config.relations
    log_p_imp = math.log(rc.p_impossible)

    def empty(reason: str, frames: Sequence[str] = ()) -> ReferenceTable:
        return ReferenceTable(tuple(frames), (), (), reason)

    prior = reference_frame_prior(scene, query, config)
    if isinstance(prior, str):
        return empty("frame-unavailable")
    frames = [f for f, _ in prior]

    # ---- one gripper: a pick, or a place of another object, while holding is infeasible
    tgt = query.target
    held_matches = (held_idx is not None and not tgt.is_held_ref
                    and math.isfinite(object_evidence([objs[held_idx]], tgt, matcher=matcher, config=ev)[0]))
    if held_idx is not None and (query.action == "pick" or not (tgt.is_held_ref or held_matches)):
        return empty("infeasible", frames)

    # ---- candidates and unaries: list of (object index, E_obj); the held object stays a
    # candidate of the anchor phrases (rows where it is also the target are invalid)
    eligible = [True] * len(objs)

    def evidence(phrase, only_eligible: bool = True) -> list[float]:
        mask = eligible if only_eligible else None
        return [float(x) for x in object_evidence(objs, phrase, matcher=matcher, config=ev, eligible=mask)]

    target: list[tuple[int, float]]
    if tgt.is_held_ref or (query.action == "place" and held_matches):
        if held_idx is None:
            return empty("missing-target", frames)
        target = [(held_idx, 0.0)]
    else:
        e = evidence(tgt)
        target = [(k, e[k]) for k in range(len(objs)) if k != held_idx and math.isfinite(e[k])]
        if not target:
            return empty("missing-target", frames)
        if query.restrict_referents is not None and query.action == "pick":
            target = [(k, s) for k, s in target if ids[k] in query.restrict_referents]
            if not target:
                return empty("missing-target", frames)
        target = [(k, s) for k, s in target if objs[k].graspable]
        if not target:
            return empty("infeasible", frames)
    variables = [target]
    restrict_a = dict(query.restrict_anchors)
    for k, a in enumerate(query.anchors):
        e = evidence(a.phrase)
        cand = [(j, e[j]) for j in range(len(objs)) if math.isfinite(e[j])]
        if query.action == "place" and k == 0 and query.restrict_referents is not None:
            cand = [(j, s) for j, s in cand if ids[j] in query.restrict_referents]
        if k in restrict_a:
            cand = [(j, s) for j, s in cand if ids[j] in restrict_a[k]]
        if not cand or (target == [(held_idx, 0.0)] and [j for j, _ in cand] == [held_idx]):
            return empty("missing-anchor", frames)
        variables.append(cand)
    n_rows = len(frames) * math.prod(len(v) for v in variables)
    if n_rows > config.max_rows:
        return empty("infeasible", frames)

    # candidates of the variable the anchor-free words qualify that fit the phrase only
    # partly (fit = exp(E_obj - perception term) < 0.999: a look-alike, a near colour):
    # uncertain members of the ranking
    af_var0 = 1 if query.action == "place" else 0
    confirmed = (af_var0 == 0 and query.restrict_referents is not None) or (
        af_var0 == 1 and (query.restrict_referents is not None or 0 in restrict_a))
    held_only = len(variables[af_var0]) == 1 and variables[af_var0][0][0] == held_idx
    perc = perception_term([o.confidence for o in objs], [o.visibility for o in objs], config=ev)
    fit = {k: 1.0 if confirmed or held_only else min(1.0, math.exp(u - float(perc[k]))) for k, u in variables[af_var0]}
    geo = PairGeometry(scene, cache=cache_pairs)
    if query.anchor_free and len(variables[af_var0]) >= 2:
        for k, a in enumerate(query.anchors):
            if a.relates != "target" or (af_var0 == 1 and k == 0) or a.negated or a.phrase.is_region \
                    or a.phrase.ref is not None or a.relation not in SCOPE_RELATIONS:
                continue
            q = {c: max((relation_p(geo, a.relation, c, j, [], None, rc) for j, _ in variables[k + 1] if j != c),
                        default=0.0) for c, _ in variables[af_var0]}
            top_q = max(q.values())
            if top_q <= 0.0:
                continue
            for c in q:
                rel_fit = q[c] / top_q
                fit[c] = fit[c] * (1.0 if rel_fit >= 0.5 else rel_fit)
    la = {k: f < 0.999 for k, f in fit.items()}
    exact_rivals = [k for k, _ in variables[af_var0] if not la[k]]
    mix = bool(query.anchor_free) and any(la.values()) and bool(exact_rivals)
    rho = max((f for k, f in fit.items() if la[k]), default=0.0)

    is_place = query.action == "place"
    anchors = query.anchors
    rivals = [[k for k, _ in v] for v in variables]
    rel_sizes = relative_sizes(query, rivals, objs, matcher if matcher is not None else default_matcher())

    def qualified(k: int) -> int:
        """Variable index x_k that anchor k qualifies."""
        a = anchors[k]
        if a.relates == "target":
            return 1 if is_place else 0
        return int(a.relates) + 1

    between_k = [k for k, a in enumerate(anchors) if a.relation == "between"]
    scored_between = len(between_k) == 2 and not (is_place and 0 in between_k)
    af_override = query.answer_frame if query.answer_frame in scene.frames() else None
    af_var = 1 if is_place else 0   # anchor-free words qualify the target, or the destination
    frame_axes = {f: (scene.axes(f).right, scene.axes(f).forward) for f in set(frames) | {af_override or ROBOT}}

    rows: list[tuple[str, tuple[int, ...], float]] = []
    for f, log_prior in prior:
        axes_f = frame_axes[f]
        axes_af = frame_axes[af_override] if af_override else axes_f
        for combo in itertools.product(*variables):
            objs_row = tuple(k for k, _ in combo)
            if len(set(objs_row)) < len(objs_row):
                continue   # an object used twice
            s = log_prior + sum(u for _, u in combo)
            ok = True
            for k, a in enumerate(anchors):
                j = objs_row[k + 1]
                if is_place and k == 0:
                    i = objs_row[0]
                    if a.relation == "in":
                        so, sr = sorted(objs[i].size[:2]), sorted(objs[j].size[:2])
                        ok = objs[j].receptacle and so[0] <= config.fit_margin * sr[0] + 1e-9
                    elif a.relation == "on":
                        ok = objs[j].size[0] * objs[j].size[1] >= 0.3 * objs[i].size[0] * objs[i].size[1]
                    if not ok:
                        break
                    continue
                if a.relation == "between":
                    continue
                x = qualified(k)
                lp = _log_p(relation_p(geo, a.relation, objs_row[x], j, rivals[x],
                                       axes_f if a.relation in DIRECTIONAL else None, rc))
                if lp < log_p_imp:
                    ok = False
                    break
                s += lp
            if not ok:
                continue
            if scored_between:
                k1, k2 = between_k
                x = qualified(k1)
                lp = _log_p(between_p(geo, objs_row[x], objs_row[k1 + 1], objs_row[k2 + 1], rc))
                if lp < log_p_imp:
                    continue
                s += lp
            for v_rs, r_rs in rel_sizes:  # a size word no candidate states: its superlative
                s += _log_p(anchor_free_p(geo, r_rs, objs_row[v_rs], rivals[v_rs], None, rc))
            for r in query.anchor_free:
                ax = axes_af if r in ANCHOR_FREE_DIRECTIONAL else None
                i = objs_row[af_var]
                p = anchor_free_p(geo, r, i, rivals[af_var], ax, rc)
                if mix and r != "center" and not la[i]:
                    # read among the exact matches, or with the look-alikes as members
                    p = (1.0 - rho) * anchor_free_p(geo, r, i, exact_rivals, ax, rc) + rho * p
                lp = _log_p(p)
                if lp < log_p_imp:
                    ok = False
                    break
                s += lp
            if not ok or not math.isfinite(s):
                continue
            rows.append((f, objs_row, s))
    if not rows:
        return empty("infeasible", frames)
    top = max(s for _, _, s in rows)
    ex = [math.exp(s - top) for _, _, s in rows]
    z = math.fsum(ex)
    out = tuple(ReferenceRow(f, tuple(ids[k] for k in o), s, e / z) for (f, o, s), e in zip(rows, ex))
    ref = 1 if is_place else 0
    belief: dict[str, float] = {}
    for row in out:
        belief[row.objects[ref]] = belief.get(row.objects[ref], 0.0) + row.weight
    order = sorted(belief.items(), key=lambda kv: (-kv[1], ids.index(kv[0])))
    return ReferenceTable(tuple(frames), out, tuple((k, v) for k, v in order if v > 0), None)


def table_differences(core, ref: ReferenceTable, *, tol: float = 1e-6) -> tuple[str, ...]:
    """Where a core :class:`~refguard.hypotheses.HypothesisTable` and the reference differ.

    Compares the empty reason, the set of valid rows keyed by (frame, object ids), s_h and
    w_h per row (absolute tolerance ``tol``) and the referent belief. Returns one message
    per kind of difference (empty when they agree).
    """
    out: list[str] = []
    core_reason = None if core.valid else core.empty_reason
    if core_reason != ref.empty_reason:
        out.append(f"empty reason: core {core_reason!r}, reference {ref.empty_reason!r}")
    rows_c = {(core.frames[int(core.frame_idx[r])], core.row_ids(r)): (float(core.score[r]), float(core.weight[r]))
              for r in range(core.n_rows)}
    rows_r = {(r.frame, r.objects): (r.score, r.weight) for r in ref.rows}
    only_c, only_r = sorted(set(rows_c) - set(rows_r)), sorted(set(rows_r) - set(rows_c))
    if only_c or only_r:
        out.append(f"rows: {len(only_c)} only in core (e.g. {only_c[:2]}), "
                   f"{len(only_r)} only in reference (e.g. {only_r[:2]})")
    for key in sorted(set(rows_c) & set(rows_r)):
        (sc, wc), (sr, wr) = rows_c[key], rows_r[key]
        if abs(sc - sr) > tol:
            out.append(f"score of {key}: core {sc:.9g}, reference {sr:.9g}")
            break
    for key in sorted(set(rows_c) & set(rows_r)):
        (sc, wc), (sr, wr) = rows_c[key], rows_r[key]
        if abs(wc - wr) > tol:
            out.append(f"weight of {key}: core {wc:.9g}, reference {wr:.9g}")
            break
    bc, br = core.belief, dict(ref.belief)
    keys = set(bc) | set(br)
    worst = max((abs(bc.get(k, 0.0) - br.get(k, 0.0)) for k in keys), default=0.0)
    if worst > tol:
        out.append(f"belief: core {bc}, reference {br}")
    return tuple(out)

"""Joint hypothesis table over (target, anchor_1..m, frame).

Each row h = (i, j_1..j_m, f) is scored

    s_h = E_obj(o_i, q_t) + sum_k E_obj(o_{j_k}, q_a^k) + log pi_F(f)
          + sum_k E_{r^k}(x_k, j_k; f) + sum_{r in R^0} E_r(i; f) + E_act(h)

where x_k is the variable anchor k qualifies (the target, or an earlier anchor). Rows that
violate a hard constraint (an object used twice, no candidate for a required phrase, an
unavailable frame, an ungraspable pick target, a receptacle that cannot hold the object,
a relation with p < p_impossible) are removed, and the rest are normalised

    w_h = exp(s_h) / sum_{h' valid} exp(s_h').

The referent belief B(i) = sum_{h: ref(h) = i} w_h marginalises the identity-critical
variable: the target for ``pick``, the destination (anchor 0) for ``place``.

The whole table is built as one broadcast numpy array of shape (F, n_0, n_1, ..., n_m);
no Python loop runs per row.

Constructs of the program schema and how they enter the table:

- ranks (``leftmost`` rank k = "the k-th from the left", size superlatives, ranked
  ``closest_to`` / ``farthest_from``): p = exp(-|x_(k) - x_i| / scale) over the phrase's
  candidates (``relations._rank_score``); rank 1 is the superlative exactly. A rank beyond
  the number of candidates empties the table (missing-target / missing-anchor).
- ``middle``: per frame, a mixture over the two axis readings weighted by the candidates'
  spreads (``relations.axis_weights``): a row reads along its axis, comparable spreads
  make the axis latent, so readings that disagree split the belief and the policy asks.
- ``first`` / ``last`` (end not named): the end is latent; the term is the mean over the
  ends of the spread axes of the rank-k score, so it is confident only when every end
  agrees (an average, not a table axis: the disagreement shows as a target split).
- negated anchors: log(1 - p_c) per row (clipped like every relation term), with p_c the
  contrastive reading of p_R (:func:`contrast`): "the mug not next to the kettle"
  contrasts the mugs with the one the relation fits best, so p_R moves toward p_R over
  its maximum among the constrained phrase's candidates (per anchor object and frame;
  floor ``TableConfig.negation_contrast``, 0.25) as far as the candidates differ: the mug
  5 cm from the kettle is "the one next to it" beside a mug 40 cm away, while two apples
  about equally near a bowl, or two mugs both far from the kettle, stay a split.
- ``exclude``: objects that clearly fit an entry leave the candidates, others are
  penalised by log(1 - fit); ``other``: ``build_table(excluded=...)`` ids leave the
  phrases marked ``other`` (the referent phrase when none is marked).
- regions: a one-candidate variable holding the table (:func:`table_object`); membership
  in frame f as a qualifier (closest_to / farthest_from: the rank of the distance to the
  region's aim point), a free spot as a place goal (:func:`place_goal`).
- parts: candidates are the objects declaring the part (:func:`phrase_evidence`).
- ``frame_conflict``: the frames of the contradictory cues, uniform prior, and
  :func:`diagnose` reports frame-ambiguous while more than one frame remains.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Sequence

import numpy as np

from .evidence import (EvidenceConfig, Matcher, default_matcher, normalise_words, object_evidence,
                       perception_term)
from . import evidence as _evidence
from .frames import ROBOT, USER
from .geometry import aabb_half_extents
from .graph import SceneGraph
from .limits import MAX_TABLE_ROWS
from .language.query import DIRECTIONAL, SUPERLATIVE, ObjectPhrase, PrimitiveQuery
from .scene import ObjectNode
from . import relations as rel

SUPPORT_EPS = 1e-6
#: Mass a referent needs to count in |S_T|, the normaliser of H_bar. Negligible rivals
#: (a look-alike at 1 %) must not make a 58/40 split look concentrated: with them in S_T,
#: log|S_T| grows and kappa rises (0.31 -> 0.49 for 0.58 / 0.38 / 0.02 / 0.02).
SUPPORT_MASS = 0.05


@dataclass(frozen=True)
class TableConfig:
    """Tuning of the table and its diagnosis.

    top_mass: mass of the top set H_top. nae_min_weight: rows lighter than this inside
    H_top are ignored by the action-equivalence test. goal_tolerance: two place goals
    closer than this (m) are the same physical goal. weak_confidence / weak_visibility:
    below these an object in the top row is perception-weak. explicit_cue_mass: prior
    mass an explicit frame cue puts on its frame (1.0 drops the other frames).
    fit_margin: a receptacle holds an object whose smaller horizontal side is at most
    fit_margin x the receptacle's smaller side. weak_relation: when even the best row fits
    one of its relations with p below this, the evidence is weak (the intended object may
    be unseen) and the row is not executed on. max_rows: a table of more rows (frames x
    candidates of every phrase) is not built: the primitive aborts with reason
    ``table-too-large`` (default :data:`refguard.limits.MAX_TABLE_ROWS`).
    negation_contrast: the floor of the contrastive reading of a negated relation (see the
    module docstring, :func:`contrast`). nae_across_referents: the action-equivalence test also compares rows of H_top that
    name different referents: when such a row differs from the top row in an anchor or
    the frame, competing anchor / frame hypotheses imply different physical goals and the
    rows are not action-equivalent, even if the referent marginal is concentrated (paper
    Section II-E). Rows that differ in the referent alone are a target split, left to the
    margin and entropy rules. False (default): only rows with the same referent are
    compared. doubtful_label_is_weak: a rival reading of weight >= nae_min_weight (another
    referent, or for a place another object to move) that rests on an object filling its
    phrase only as a look-alike the detector confuses with it (lexicon ``confusions``: a
    lime read as a lemon) is perception-weak: its mass is its label's doubt, so the robot
    looks again instead of committing (paper Section II-D: low detector confidence yields
    perception-weak).
    """

    top_mass: float = 0.90
    nae_min_weight: float = 0.05
    nae_across_referents: bool = False
    doubtful_label_is_weak: bool = True
    goal_tolerance: float = 0.05
    weak_confidence: float = 0.50
    weak_visibility: float = 0.30
    explicit_cue_mass: float = 1.0
    fit_margin: float = 0.95
    weak_relation: float = 0.05
    negation_contrast: float = 0.25
    max_rows: int = MAX_TABLE_ROWS
    evidence: EvidenceConfig = field(default_factory=EvidenceConfig)
    relations: rel.RelationConfig = field(default_factory=rel.RelationConfig)


@dataclass(frozen=True)
class FramePrior:
    frames: tuple[str, ...]
    log_prior: tuple[float, ...]
    #: set when the cue names a frame the scene cannot offer
    unavailable: str | None = None


def frame_prior(scene, query: PrimitiveQuery, cfg: TableConfig = TableConfig()) -> FramePrior:
    """pi_F from the cue c_F and scene availability.

    Explicit cue -> its frame (``user`` reads in the user frame when a user pose is
    known, else the external camera; ``camera`` -> the ``external`` camera, else the
    first). Unspecified cue with a directional relation -> uniform over the two readings a
    speaker can mean: the robot's view and the human view (the user frame when posed,
    else the external camera standing in for it, as the paper does). A camera that is not
    the human view enters only when named. No directional relation -> the single robot
    frame (geometry is frame-free). Contradictory cues (``frame_conflict``, the cue itself
    unspecified) -> uniform over the frames of the cues stated.
    """
    cue = query.frame_cue
    allowed = query.restrict_frames
    if query.frame_conflict and cue == "unspecified" and query.needs_frame:
        return _conflict_prior(scene, query)
    if not query.needs_frame:
        f = ROBOT
        if cue == "user" and scene.human_view_frame():
            f = scene.human_view_frame()
        elif cue == "camera" and scene.default_camera_frame():
            f = scene.default_camera_frame()
        return FramePrior((f,), (0.0,))
    if cue == "robot":
        chosen = ROBOT
    elif cue == "user":
        chosen = scene.human_view_frame()
        if chosen is None:
            return FramePrior((), (), unavailable="user")
    elif cue == "camera":
        chosen = scene.default_camera_frame()
        if chosen is None:
            return FramePrior((), (), unavailable="camera")
    else:
        chosen = None
    viewer = [ROBOT]
    human = scene.human_view_frame()
    if human is not None:
        viewer.append(human)
    if allowed is not None:
        viewer = [f for f in viewer if f in allowed] or [f for f in scene.frames() if f in allowed]
        if chosen is not None and chosen not in allowed:
            chosen = viewer[0] if viewer else None
    if not viewer:
        return FramePrior((), (), unavailable=",".join(sorted(allowed or ())))
    if chosen is None:
        lp = -math.log(len(viewer))
        return FramePrior(tuple(viewer), tuple(lp for _ in viewer))
    m = cfg.explicit_cue_mass
    others = [f for f in viewer if f != chosen]
    if m >= 1.0 or not others:
        return FramePrior((chosen,), (0.0,))
    rest = (1.0 - m) / len(others)
    return FramePrior((chosen, *others), (math.log(m), *(math.log(rest) for _ in others)))


def _cue_frame(scene, cue: str) -> str | None:
    if cue == "robot":
        return ROBOT
    if cue == "user":
        return scene.human_view_frame()
    if cue == "camera":
        return scene.default_camera_frame()
    return None


def _conflict_prior(scene, query: PrimitiveQuery) -> FramePrior:
    """Contradictory cues ("from my left, from the robot's view"): the frames of the cues
    stated, each with equal prior (a clarification then restricts them). A stated cue whose
    frame the scene cannot offer makes the prior unavailable, as that cue alone would."""
    frames: list[str] = []
    for c in query.frame_conflict:
        f = _cue_frame(scene, c)
        if f is None:
            return FramePrior((), (), unavailable=c)
        if f not in frames:
            frames.append(f)
    if query.restrict_frames is not None:
        frames = [f for f in frames if f in query.restrict_frames] or \
            [f for f in scene.frames() if f in query.restrict_frames]
    if not frames:
        return FramePrior((), (), unavailable=",".join(sorted(query.restrict_frames or ())))
    lp = -math.log(len(frames))
    return FramePrior(tuple(frames), tuple(lp for _ in frames))


@dataclass(frozen=True)
class Variable:
    """One column of the table: a phrase and its candidate objects with unary scores."""

    name: str            # "target" or "anchor0", ...
    candidates: np.ndarray   # object indices into the graph
    unary: np.ndarray        # E_obj (+ E_act unary) per candidate
    #: per candidate: its category matches the phrase only as a look-alike (cup for "mug")
    lookalike: np.ndarray | None = None


@dataclass(frozen=True)
class HypothesisTable:
    """The valid rows of the joint table and everything derived from them."""

    query: PrimitiveQuery
    graph: SceneGraph = field(repr=False)
    frames: tuple[str, ...]
    variables: tuple[Variable, ...]
    referent_var: int
    #: (R, V) object index per row and variable; (R,) frame index, score, weight
    rows: np.ndarray = field(repr=False)
    frame_idx: np.ndarray = field(repr=False)
    score: np.ndarray = field(repr=False)
    weight: np.ndarray = field(repr=False)
    #: why the table is empty, when it is ("missing-target", "missing-anchor", "infeasible")
    empty_reason: str | None = None
    empty_detail: str = ""
    #: (R,) log of each row's weakest absolute relation probability (0 with no relation)
    relation_min: np.ndarray | None = field(default=None, repr=False)
    #: ids of objects the table added that the scene does not hold (the synthetic table
    #: a region phrase refers to when the scene has no table object)
    synthetic: tuple[str, ...] = ()

    @property
    def n_rows(self) -> int:
        return int(self.weight.shape[0])

    @property
    def valid(self) -> bool:
        return self.n_rows > 0

    def marginal(self, var: int) -> dict[str, float]:
        """B_var(i) = sum of w_h over rows whose variable ``var`` is object i."""
        if not self.valid:
            return {}
        n = self.graph.n
        b = np.bincount(self.rows[:, var], weights=self.weight, minlength=n)
        order = np.argsort(-b, kind="stable")
        return {self.graph.ids[k]: float(b[k]) for k in order if b[k] > 0}

    def frame_marginal(self) -> dict[str, float]:
        if not self.valid:
            return {}
        b = np.bincount(self.frame_idx, weights=self.weight, minlength=len(self.frames))
        return {self.frames[k]: float(b[k]) for k in np.argsort(-b, kind="stable") if b[k] > 0}

    @cached_property
    def belief(self) -> dict[str, float]:
        """B_T over the referent variable, heaviest first (computed once)."""
        return self.marginal(self.referent_var)

    def top_rows(self, k: int = 20) -> np.ndarray:
        """Indices of the k highest-weight rows, heaviest first (ties by row order)."""
        if not self.valid:
            return np.zeros(0, dtype=int)
        k = min(k, self.n_rows)
        if k < self.n_rows:
            part = np.argpartition(-self.weight, k - 1)[:k]
        else:
            part = np.arange(self.n_rows)
        return part[np.lexsort((part, -self.weight[part]))]

    def top_set(self, mass: float) -> np.ndarray:
        """H_top: the smallest set of rows whose cumulative weight reaches ``mass``."""
        if not self.valid:
            return np.zeros(0, dtype=int)
        order = np.lexsort((np.arange(self.n_rows), -self.weight))
        cum = np.cumsum(self.weight[order])
        n = int(np.searchsorted(cum, min(mass, cum[-1]) - 1e-12) + 1)
        return order[:n]

    def row_ids(self, r: int) -> tuple[str, ...]:
        ids = self.graph.ids
        return tuple(ids[k] for k in self.rows[r].tolist())


# ----------------------------------------------------------------------------------------
# Building
# ----------------------------------------------------------------------------------------

def _fit_ok(g: SceneGraph, obj: np.ndarray, rec: np.ndarray, margin: float) -> np.ndarray:
    """(|obj|, |rec|) mask: receptacle can hold the object (smaller sides compared)."""
    so = np.sort(g.size[obj, :2], axis=1)
    sr = np.sort(g.size[rec, :2], axis=1)
    return so[:, None, 0] <= margin * sr[None, :, 0] + 1e-9


def _support_ok(g: SceneGraph, obj: np.ndarray, sup: np.ndarray) -> np.ndarray:
    """(|obj|, |sup|) mask: the support's top is at least 30% of the object's footprint."""
    ao = g.size[obj, 0] * g.size[obj, 1]
    asup = g.size[sup, 0] * g.size[sup, 1]
    return asup[None, :] >= 0.3 * ao[:, None]


def contrast(p: np.ndarray, axis: int, floor: float) -> np.ndarray:
    """The contrastive reading of a relation's probabilities ``p`` for its negation, in
    [0, 1], along ``axis`` (the constrained phrase's candidates):

        p_c = p + w (p / top - p),   top = max(max p, floor),   w = 1 - min p / top

    The candidate the relation fits best is the one a negation sets apart ("the mug not
    next to the kettle": the mug 5 cm from it, p 0.33, reads as fully next to it beside a
    mug 40 cm away, p ~ 0), in proportion to the contrast the candidates show: when they
    all fit it about equally (w ~ 0) nothing changes and a near tie stays a split; when
    none fits it at ``floor`` or better, nothing is scaled up beyond 1 / floor."""
    if p.size == 0:
        return p
    top = np.maximum(p.max(axis=axis, keepdims=True), floor)
    w = np.clip(1.0 - p.min(axis=axis, keepdims=True) / top, 0.0, 1.0)
    return np.clip(p + w * (p / top - p), 0.0, 1.0)


def _place_at(shape_len: int, axes: Sequence[int], arr: np.ndarray) -> np.ndarray:
    """Reshape arr so its dims sit at ``axes`` of a ``shape_len``-dim broadcast array."""
    shape = [1] * shape_len
    for ax, n in zip(axes, arr.shape):
        shape[ax] = n
    return arr.reshape(shape)


# The evidence module's own part matching and exclude rule, when it offers them (then
# object_evidence handles ``part`` itself); the local rules below stand in until then.
_EVIDENCE_PARTS = hasattr(_evidence, "part_fits")
_EVIDENCE_EXCLUDES = getattr(_evidence, "apply_excludes", None)


def _excluded_fit(objs, ex: ObjectPhrase, m: Matcher) -> np.ndarray:
    """How well each object fits an ``exclude`` description, in [0, 1].

    fit = m_cat(ex, o) (1 when the entry names no category) x prod over the entry's
    attributes of m_a (0.5 when the object does not state the attribute: unknown). An
    object whose detection or colour is uncertain (confidence or ``color_confidence`` below
    0.5) fits at most 0.9, so it is penalised, never removed. (Local rule until the evidence
    module offers one.)"""
    out = np.ones(len(objs))
    for k, o in enumerate(objs):
        s = m.category_score(ex.category, o.category) if ex.category is not None else 1.0
        for key, qv in ex.attributes:
            ov = o.attr(key)
            s *= 0.5 if ov is None else m.attribute_score(key, qv, ov)
        cc = o.attr("color_confidence")
        try:
            unsure = o.confidence < 0.5 or (cc is not None and float(cc) < 0.5)
        except ValueError:
            unsure = o.confidence < 0.5
        out[k] = min(s, 0.9) if unsure else s
    return out


def _part_score(said: str, declared: str | None) -> float:
    """1 for the same part name (normalised words), 0.8 when the said words are a subset of
    the declared name ("drawer" ~ "top drawer" is not enough: the said part must carry at
    least two words or equal it), else 0."""
    if declared is None:
        return 0.0
    a, b = normalise_words(said), normalise_words(declared)
    if a == b:
        return 1.0
    wa, wb = set(a.split()), set(b.split())
    return 0.8 if len(wa) >= 2 and wa < wb else 0.0


def phrase_evidence(graph: SceneGraph, phrase: ObjectPhrase, *, matcher: Matcher | None = None,
                    config: TableConfig = TableConfig(), perception: np.ndarray | None = None,
                    eligible: np.ndarray | None = None) -> np.ndarray:
    """E_obj of every object for ``phrase`` with the phrase-level constructs applied
    (log domain, -inf for non-candidates):

    - ``part``: the candidates are the objects that declare a matching ``part`` (and, with
      ``part_of``, whose parent fits that phrase at any depth); E = log m_part + attribute
      terms + perception (+ the parent's E without its perception term);
    - ``exclude``: an object that clearly fits an entry (fit >= 0.999, see
      :func:`_excluded_fit`) is removed; any other gets log(1 - fit).

    Everything else is :func:`refguard.evidence.object_evidence`. When the evidence module
    offers its own part matching (``part_fits``) and exclude rule (``apply_excludes``),
    those are used instead of the local rules.
    """
    g = graph
    objs = g.scene.objects
    ev = config.evidence
    m = matcher if matcher is not None else default_matcher()
    if perception is None:
        perception = perception_term(g.confidence, g.visibility, config=ev)
    if phrase.part is not None and not _EVIDENCE_PARTS:
        e = np.full(g.n, -np.inf)
        parent_e = None
        if phrase.part_of is not None:
            parent_e = phrase_evidence(g, phrase.part_of, matcher=matcher, config=config, perception=perception)
        for k, o in enumerate(objs):
            if eligible is not None and not eligible[k]:
                continue
            s = _part_score(phrase.part, o.part)
            if s <= 0.0:
                continue
            v = math.log(s)
            if parent_e is not None:
                pk = g.index.get(o.part_of) if o.part_of is not None else None
                if pk is None or not np.isfinite(parent_e[pk]):
                    continue
                v += parent_e[pk] - perception[pk]  # how well the parent fits its phrase
            for key, qv in phrase.attributes:
                ov = o.attr(key)
                if ov is not None:
                    v += math.log(max(m.attribute_score(key, qv, ov), 1e-6))
            e[k] = v + perception[k]
    else:
        # object_evidence leaves ineligible objects at -inf
        e = object_evidence(objs, phrase, matcher=matcher, config=ev, perception=perception, eligible=eligible)
    if phrase.exclude and _EVIDENCE_EXCLUDES is not None:
        return _EVIDENCE_EXCLUDES(e, objs, phrase, matcher=m, config=ev)
    for ex in phrase.exclude:
        fit = _excluded_fit(objs, ex, m)
        e = np.where(fit >= 0.999, -np.inf, e + np.log(np.clip(1.0 - fit, 1e-9, 1.0)))
    return e


def clear_candidates(graph: SceneGraph, phrase: ObjectPhrase, *, held: str | None = None,
                     matcher: Matcher | None = None, config: TableConfig = TableConfig(),
                     excluded: frozenset[str] | None = None, min_fit: float = 0.5) -> tuple[str, ...]:
    """Ids of the objects that clearly fit ``phrase`` (for a plural count check): the
    phrase's candidates (:func:`phrase_evidence`, the held object and ``excluded`` left
    out) whose category matches exactly (no look-alike) and whose evidence without the
    perception term is at least log(min_fit) (no contradicted attribute). Scene order."""
    g = graph
    m = matcher if matcher is not None else default_matcher()
    elig = np.ones(g.n, dtype=bool)
    if held is not None and held in g.index:
        elig[g.index[held]] = False
    for oid in excluded or ():
        if oid in g.index:
            elig[g.index[oid]] = False
    perc = perception_term(g.confidence, g.visibility, config=config.evidence)
    e = phrase_evidence(g, phrase, matcher=m, config=config, perception=perc, eligible=elig)
    out = []
    for k in np.flatnonzero(np.isfinite(e)).tolist():
        if phrase.category is not None and phrase.part is None and \
                m.category_score(phrase.category, g.scene.objects[k].category) < 0.999:
            continue
        if e[k] - perc[k] >= math.log(min_fit) - 1e-12:
            out.append(g.ids[k])
    return tuple(out)


#: id given to the synthetic table (the objects' extent) when the scene has none
SYNTHETIC_TABLE = "table"


def table_object(graph: SceneGraph, *, matcher: Matcher | None = None,
                 config: TableConfig = TableConfig()) -> tuple[SceneGraph, int, bool]:
    """(graph, index, synthetic) of the table the regions refer to.

    The scene's object labelled "table" (exact category match, the highest confidence
    first) when there is one; else a synthetic, ungraspable table whose footprint is the
    axis-aligned bounding box of every object footprint except the held one, grown by
    ``RelationConfig.table_margin``, with its top at the lowest object bottom. The
    synthetic table is appended to a copy of the scene (id ``table``, or ``table_2``...
    when taken) and the returned graph is built on that copy."""
    g = graph
    m = matcher if matcher is not None else default_matcher()
    objs = g.scene.objects
    best = None
    for k, o in enumerate(objs):
        if m.category_score("table", o.category) >= 0.999 and (best is None or o.confidence > objs[best].confidence):
            best = k
    if best is not None:
        return g, best, False
    keep = [k for k, o in enumerate(objs) if o.id != g.scene.held]
    if not keep:
        keep = list(range(g.n))
    if keep:
        ext = aabb_half_extents(g.half[keep, :2], g.yaw[keep])  # each footprint's half extents along world x, y
        lo = (g.centre[keep, :2] - ext).min(axis=0) - config.relations.table_margin
        hi = (g.centre[keep, :2] + ext).max(axis=0) + config.relations.table_margin
        z = float(g.bottom[keep].min())
    else:
        lo, hi, z = np.array([0.2, -0.4]), np.array([0.8, 0.4]), 0.0
    oid, n = SYNTHETIC_TABLE, 1
    while oid in g.index:
        n += 1
        oid = f"{SYNTHETIC_TABLE}_{n}"
    node = ObjectNode(id=oid, category="table", position=(float((lo[0] + hi[0]) / 2), float((lo[1] + hi[1]) / 2),
                                                          z - 0.01),
                      size=(float(hi[0] - lo[0]), float(hi[1] - lo[1]), 0.02), graspable=False, receptacle=False)
    g2 = SceneGraph(replace(g.scene, objects=tuple(objs) + (node,)))
    return g2, g2.n - 1, True


def _anchor_free_term(g: SceneGraph, relation: str, rank: int, cand: np.ndarray, fit: np.ndarray,
                      frames: Sequence[str], rc: rel.RelationConfig) -> np.ndarray:
    """log p of an anchor-free constraint over a phrase's candidates, with the candidates
    that fit the phrase only partly as uncertain members of the set the ranking runs over.

    ``fit`` is each candidate's evidence without the perception term, exp(E - perception)
    in [0, 1]: 1 for a full match (an unknown attribute is no mismatch), below 1 for a
    look-alike category, a near colour, a weak head. Without uncertain members (or with
    only those) this is :func:`refguard.relations.anchor_free` over the candidates. With
    both, the order is read both ways: for a full match p = (1 - rho) p_sure + rho p_all,
    p_sure ranked among the full matches only, p_all among all candidates, rho = max fit
    of the uncertain members; an uncertain member keeps p_all (its own evidence already
    carries its fit). "The second cup from the left" with a mug further left then does not
    silently count the mug. (The table refuses a rank beyond the full matches.)"""
    lp_all = rel.anchor_free(g, relation, cand, frames, rc, rank=rank)
    sure = fit >= 0.999
    if sure.all() or not sure.any() or relation == "center" or rank > int(sure.sum()):
        return lp_all
    rho = float(fit[~sure].max())
    p_all = np.exp(lp_all)
    p_sure = np.exp(rel.anchor_free(g, relation, cand[sure], frames, rc, rank=rank))
    if p_sure.shape[0] != p_all.shape[0]:
        p_sure = np.broadcast_to(p_sure, (p_all.shape[0], p_sure.shape[1]))
    p = p_all.copy()
    p[:, sure] = (1.0 - rho) * p_sure + rho * p_all[:, sure]
    return np.log(np.clip(p, rel.P_FLOOR, 1.0))


#: size words read relative to the phrase's candidates when none of them states a size
RELATIVE_SIZES = {"small": "smallest", "large": "largest"}


def relative_sizes(query: PrimitiveQuery, candidates: Sequence[Sequence[int]], objects: Sequence[ObjectNode],
                   m: Matcher) -> list[tuple[int, str]]:
    """(variable, size superlative) for each phrase whose size word ("small", "big", "tiny")
    no candidate states (no ``size`` attribute): with two or more candidates the word is read
    relative to them, as its superlative ("the small flashlight" of a 15 and a 20 cm one is
    the 15 cm one; two alike stay a split). A stated size is matched as an attribute instead."""
    canon = getattr(m, "canonical_attribute", None)
    out = []
    for v, ph in enumerate(query.phrases()):
        if v >= len(candidates) or ph.category is None or ph.ref is not None or ph.is_region:
            continue
        said = ph.attr("size")
        if said is None:
            continue
        sup = RELATIVE_SIZES.get(canon("size", said) if canon is not None else said.lower())
        cand = candidates[v]
        if sup is None or len(cand) < 2 or any(_evidence.object_value(objects[int(k)], "size", m)
                                               is not None for k in cand):
            continue
        out.append((v, sup))
    return out


#: relations whose fit restricts the set an anchor-free superlative ranks over
SCOPE_RELATIONS = frozenset({"on", "in", "under", "near", "next_to"})


def _qualifier_fit(g: SceneGraph, query: PrimitiveQuery, af_var: int, cand: np.ndarray,
                   variables: Sequence["Variable"], rc: rel.RelationConfig, *, member: float = 0.5) -> np.ndarray:
    """How far each candidate of the anchor-free phrase belongs to the set its superlative
    ranks over, by the phrase's frame-free qualifiers: "the smallest carton on the shelf" is
    the smallest of the cartons on the shelf, not the smallest carton (which may lie on the
    table). For each anchor that qualifies the phrase (relates to the pick target, or to a
    place's destination beyond its goal relation) with a relation of
    :data:`SCOPE_RELATIONS`, not negated, not a region: q_c = max_b p(c, b) over the anchor's
    candidates b, relative to the best candidate's (q_c / max q). A candidate at ``member``
    or above is a full member (1); one below keeps q_c, so it joins the ranking only as an
    uncertain member (:func:`_anchor_free_term`). The product over such anchors; all ones
    when the phrase has none."""
    fit = np.ones(len(cand))
    for k, a in enumerate(query.anchors):
        qualifies = a.relates == "target" and (af_var == 0 or k > 0)
        if not qualifies or a.negated or a.relation not in SCOPE_RELATIONS or a.phrase.is_region \
                or a.phrase.ref is not None or len(cand) < 2:
            continue
        b = variables[k + 1].candidates
        if len(b) == 0:
            continue
        p = np.exp(rel.topological(g, a.relation, cand, b, rc)[0])
        p[cand[:, None] == b[None, :]] = 0.0  # an object does not qualify itself
        q = p.max(axis=1)
        top = float(q.max())
        if top <= 0.0:
            continue
        q = q / top
        fit = fit * np.where(q >= member, 1.0, q)
    return fit


def holding_detail(held: ObjectNode, query: PrimitiveQuery, *, matcher: Matcher | None = None,
                   config: EvidenceConfig = EvidenceConfig()) -> str:
    """Why ``query`` cannot run while ``held`` is in the gripper (the ``infeasible`` detail):
    a pick needs an empty gripper, and so does a place of another object. When the held
    object itself fits the pick's phrase, the detail says so: it is one of the candidates
    ("pick the red pepper" while holding a red pepper is not a pick of the other one)."""
    what = query.target.describe() if query.target.ref is None else "object"
    fits = query.target.is_held_ref or (query.target.ref is None and np.isfinite(
        object_evidence([held], query.target, matcher=matcher, config=config)[0]))
    if query.action == "pick" and fits:
        return (f"the gripper already holds {held.id}, a {what} itself: place it before picking "
                f"{'it' if query.target.is_held_ref else 'another ' + what}")
    if query.action == "pick":
        return f"the gripper already holds {held.id} ({held.category}): place it before picking the {what}"
    return f"the gripper holds {held.id} ({held.category}), not the {what}: place it before moving the {what}"


def build_table(graph: SceneGraph, query: PrimitiveQuery, *, held: str | None = None,
                config: TableConfig = TableConfig(), matcher: Matcher | None = None,
                fixed_anchors: dict[int, int] | None = None,
                fixed_frame: str | None = None, excluded: frozenset[str] | None = None) -> HypothesisTable:
    """Score every (target, anchors, frame) row of ``query`` on ``graph``.

    ``held`` is the id of the object in the gripper (the ``{"ref": "held"}`` target of a
    place). ``fixed_anchors`` (anchor index -> object index) and ``fixed_frame`` commit
    variables before inference: they implement the Hard-A/F control. ``excluded``: ids of
    objects the grounding context rules out (earlier referents, a rejected option): they
    leave the candidates of every phrase marked ``other``, or of the referent phrase (the
    pick target, the place destination) when no phrase is marked.

    Constructs (see ``docs/grounding.md``): ranks, middle, first / last and the size
    superlatives are anchor-free terms (:func:`refguard.relations.anchor_free`); ranked
    closest_to / farthest_from and the comparatives are pairwise terms; a negated anchor
    scores log(1 - p_R) per row; a region phrase is a one-candidate variable holding the
    table (a synthetic one when the scene has none, :func:`table_object`): as a qualifier
    it scores region membership in frame f, as a place destination its goal is the
    region's free spot nearest the region's aim, and a row whose region has no free spot
    is invalid.
    """
    g = graph
    m = matcher if matcher is not None else default_matcher()
    ev = config.evidence
    rc = config.relations
    is_place = query.action == "place"
    ref_var = 1 if is_place else 0

    def empty(reason: str, detail: str, frames=(), variables=()) -> HypothesisTable:
        z = np.zeros(0)
        return HypothesisTable(query, g, tuple(frames), tuple(variables), ref_var,
                               np.zeros((0, 1 + len(query.anchors)), dtype=int), np.zeros(0, dtype=int),
                               z, z, reason, detail)

    if query.target.is_region:
        return empty("missing-target", f"{query.target.describe()} is a place on the table, not an object")
    if is_place and query.anchors and query.anchors[0].negated:
        return empty("infeasible", f"the destination says where not to put it (not {query.anchors[0].relation} "
                                   f"the {query.anchors[0].phrase.describe()}): no goal to place at")
    # a region phrase refers to the table (a synthetic one when the scene has none)
    table_idx, synthetic = None, False
    if any(a.phrase.is_region for a in query.anchors):
        g, table_idx, synthetic = table_object(graph, matcher=matcher, config=config)
    objs = g.scene.objects
    held_idx = g.index.get(held) if held is not None else None
    perc = perception_term(g.confidence, g.visibility, config=ev)

    # ---- frames
    fp = frame_prior(g.scene, query, config)
    if fp.unavailable is not None:
        return empty("frame-unavailable", f"the scene offers no '{fp.unavailable}' frame")
    frames = list(fp.frames)
    log_prior = np.array(fp.log_prior)
    if fixed_frame is not None:
        frames, log_prior = [fixed_frame], np.zeros(1)
    F = len(frames)

    # ---- one gripper holds one object (issue 12): a pick, or a place of an object that is
    # not the held one (it needs a pick first), is impossible while something is held
    if held_idx is not None and (not is_place or not (query.target.is_held_ref or np.isfinite(
            object_evidence([objs[held_idx]], query.target, matcher=matcher, config=ev)[0]))):
        return empty("infeasible", holding_detail(objs[held_idx], query, matcher=matcher, config=ev), frames)

    # ---- who may fill a phrase (the held object stays a candidate of every anchor phrase:
    # "next to the red pepper" while holding one still sees both; the distinct-objects mask
    # keeps it out of the rows where it is the target)
    not_held = np.ones(g.n, dtype=bool)
    if synthetic:
        not_held[table_idx] = False  # the synthetic table fills region phrases only
    ex_idx = [g.index[x] for x in (excluded or ()) if x in g.index]
    marked = [p.other for p in query.phrases()]
    if not any(marked):
        marked[ref_var if ref_var < len(marked) else 0] = True

    def eligible_for(v: int) -> np.ndarray:
        if not ex_idx or not marked[v]:
            return not_held
        el = not_held.copy()
        el[ex_idx] = False
        return el

    # ---- target variable
    tgt = query.target
    if is_place and (tgt.is_held_ref or (
            held_idx is not None and np.isfinite(object_evidence([objs[held_idx]], tgt, matcher=matcher,
                                                                 config=ev)[0]))):
        if held_idx is None:
            return empty("missing-target", "nothing is held to place", frames)
        t_cand, t_unary = np.array([held_idx]), np.zeros(1)
    else:
        if tgt.is_held_ref:
            if held_idx is None:
                return empty("missing-target", "'it' refers to a held object, but nothing is held", frames)
            t_cand, t_unary = np.array([held_idx]), np.zeros(1)
        else:
            el = eligible_for(0)
            e = phrase_evidence(g, tgt, matcher=matcher, config=config, perception=perc, eligible=el)
            t_cand = np.flatnonzero(np.isfinite(e))
            if len(t_cand) == 0:
                return empty("missing-target", f"no {tgt.describe()} in the scene", frames)
            if query.restrict_referents is not None and query.action == "pick":
                keep = np.array([g.ids[k] in query.restrict_referents for k in t_cand])
                t_cand = t_cand[keep]
                if len(t_cand) == 0:
                    return empty("missing-target", "no candidate is left after the clarification", frames)
            grasp = g.graspable[t_cand]
            if not grasp.any():
                return empty("infeasible", f"no {tgt.describe()} is graspable", frames)
            t_cand = t_cand[grasp]
            t_unary = e[t_cand]

    def lookalike(phrase, cand: np.ndarray) -> np.ndarray:
        if phrase.category is None or phrase.part is not None or phrase.is_region:
            return np.zeros(len(cand), dtype=bool)
        # a look-alike label, or a neighbouring colour / material / size only ("the purple cup"
        # for a blue one): a stand-in, asked about before acting on it
        return np.array([m.category_score(phrase.category, objs[k].category) < 0.999
                         or _evidence.attribute_stand_in(objs[k], phrase, m, ev) for k in cand.tolist()],
                        dtype=bool)

    held_target = len(t_cand) == 1 and held_idx is not None and int(t_cand[0]) == held_idx
    # a restriction comes from the user's own answer: a confirmed look-alike is no stand-in
    confirmed_t = query.restrict_referents is not None and query.action == "pick"
    variables = [Variable("target", t_cand, t_unary,
                          np.zeros(len(t_cand), dtype=bool) if held_target or confirmed_t
                          else lookalike(tgt, t_cand))]

    # ---- anchor variables
    restrict_a = dict(query.restrict_anchors)
    for k, a in enumerate(query.anchors):
        if a.phrase.is_region:
            variables.append(Variable(f"anchor{k}", np.array([table_idx]), np.zeros(1), np.zeros(1, dtype=bool)))
            continue
        e = phrase_evidence(g, a.phrase, matcher=matcher, config=config, perception=perc,
                            eligible=eligible_for(k + 1))
        cand = np.flatnonzero(np.isfinite(e))
        if query.action == "place" and k == 0 and query.restrict_referents is not None:
            cand = np.array([c for c in cand if g.ids[c] in query.restrict_referents], dtype=int)
        if k in restrict_a:
            cand = np.array([c for c in cand if g.ids[c] in restrict_a[k]], dtype=int)
        if len(cand) == 0:
            return empty("missing-anchor", f"no {a.phrase.describe()} in the scene", frames, variables)
        if held_target and held_idx is not None and cand.tolist() == [held_idx]:
            return empty("missing-anchor", f"the only {a.phrase.describe()} is {g.ids[held_idx]}, the object "
                                           "being placed", frames, variables)
        if fixed_anchors and k in fixed_anchors:
            cand = np.array([fixed_anchors[k]])
        confirmed = k in restrict_a or (query.action == "place" and k == 0 and query.restrict_referents is not None)
        variables.append(Variable(f"anchor{k}", cand, e[cand],
                                  np.zeros(len(cand), dtype=bool) if confirmed else lookalike(a.phrase, cand)))

    # ---- how fully each candidate of the anchor-free phrase fits it (1 = a full match;
    # a candidate the user confirmed, the held object, the table of a region count fully)
    af_var = 1 if is_place else 0
    af_cand = variables[af_var].candidates
    if (af_var == 0 and (held_target or confirmed_t)) or (af_var == 1 and (
            query.restrict_referents is not None or 0 in restrict_a or query.anchors[0].phrase.is_region)):
        af_fit = np.ones(len(af_cand))
    else:
        af_fit = np.minimum(np.exp(variables[af_var].unary - perc[af_cand]), 1.0)
    if query.anchor_free_items:
        af_fit = np.minimum(af_fit, _qualifier_fit(g, query, af_var, af_cand, variables, rc))
    # ---- ranks beyond the candidates ("the third cup" with two cups; "the second yellow
    # block" with one yellow block and an orange one that fits only as a near colour)
    for r, n in query.anchor_free_items:
        sure = int((af_fit >= 0.999).sum())
        have = sure if sure > 0 else len(af_cand)
        if n > have:
            what = query.phrases()[af_var].describe()
            return empty("missing-target" if af_var == 0 else "missing-anchor",
                         f"rank {n} ({r}) asked, but only {have} {what} fit(s) the phrase", frames, variables)
    for k, a in enumerate(query.anchors):
        if a.rank > 1:
            vr = 0 if a.relates == "target" else int(a.relates) + 1
            if is_place and a.relates == "target":
                vr = 1
            have = len(variables[vr].candidates)
            if a.rank > have:
                return empty("missing-target" if vr == 0 else "missing-anchor",
                             f"rank {a.rank} ({a.relation}) asked, but only {have} candidate(s)", frames, variables)

    V = len(variables)
    D = V + 1  # axis 0 is the frame
    sizes = [F] + [len(v.candidates) for v in variables]
    n_rows = int(np.prod(sizes))
    if n_rows > config.max_rows:  # a cost limit, not a property of the scene: its own reason (H1)
        return empty("table-too-large", f"the phrases fit too many objects: the table would have {n_rows:,} "
                                        f"rows, more than max_rows = {config.max_rows:,} (MAX_TABLE_ROWS); "
                                        f"name the objects more precisely", frames, variables)

    total = _place_at(D, [0], log_prior)
    valid = np.ones([1] * D, dtype=bool)
    # weakest absolute relation term of each row (superlatives and anchor-free terms are
    # relative to rivals, so their best candidate always scores 1 and they are left out)
    rel_min = np.zeros([1] * D)
    for v, var in enumerate(variables):
        total = total + _place_at(D, [v + 1], var.unary)

    # distinct objects across variables (only where two candidate sets share objects)
    cand_sets = [set(v.candidates.tolist()) for v in variables]
    for v in range(V):
        for w in range(v + 1, V):
            if cand_sets[v].isdisjoint(cand_sets[w]):
                continue
            neq = variables[v].candidates[:, None] != variables[w].candidates[None, :]
            valid = valid & _place_at(D, [v + 1, w + 1], neq)

    log_imp = math.log(rc.p_impossible)

    def negate(lp: np.ndarray, axis: int) -> np.ndarray:
        return np.log(np.clip(1.0 - contrast(np.exp(lp), axis, config.negation_contrast), rel.P_FLOOR, 1.0))

    # ---- relation terms
    between_k = [k for k, a in enumerate(query.anchors) if a.relation == "between"]
    for k, a in enumerate(query.anchors):
        vk = k + 1
        if is_place and a.relates == "target" and k == 0:
            # the destination relation is the goal of the motion, not a fact about the scene
            if a.phrase.region is not None:  # = is_region
                assert table_idx is not None  # found above for every region phrase
                ok = np.array([[rel.region_free_spot(g, table_idx, a.phrase.region, f, int(t), rc,
                                                     within=not synthetic) is not None
                                for t in t_cand.tolist()] for f in frames], dtype=bool)
                valid = valid & _place_at(D, [0, 1], ok)
            elif a.relation == "in":
                ok = _fit_ok(g, t_cand, variables[vk].candidates, config.fit_margin) & \
                    g.receptacle[variables[vk].candidates][None, :]
                valid = valid & _place_at(D, [1, vk + 1], ok)
            elif a.relation == "on":
                ok = _support_ok(g, t_cand, variables[vk].candidates)
                valid = valid & _place_at(D, [1, vk + 1], ok)
            continue
        if a.relation == "between":
            continue
        vr = 0 if a.relates == "target" else int(a.relates) + 1
        if is_place and a.relates == "target":
            vr = 1  # a further goal relation of a place qualifies the destination
        A, B = variables[vr].candidates, variables[vk].candidates
        if a.phrase.region is not None:  # = is_region
            assert table_idx is not None  # found above for every region phrase
            if a.relation in SUPERLATIVE:
                lp = rel.region_distance_rank(g, table_idx, a.phrase.region, a.relation, A, frames, rc,
                                              rank=a.rank)[..., None]
            else:
                lp = rel.region_membership(g, table_idx, a.phrase.region, A, frames, rc)[..., None]
            axes = [0, vr + 1, vk + 1] if a.phrase.region != "center" else [vr + 1, vk + 1]
            if len(axes) == 2:
                lp = lp[0]
        elif a.relation in DIRECTIONAL:
            lp = rel.directional(g, a.relation, A, B, frames, rc)
            axes = [0, vr + 1, vk + 1]
        else:
            lp = rel.topological(g, a.relation, A, B, rc, rank=a.rank)[0]
            axes = [vr + 1, vk + 1]
        if a.negated:  # the constrained phrase's candidates are lp's second-to-last axis
            lp = negate(lp, -2) if a.relation not in SUPERLATIVE else np.log(np.clip(
                1.0 - np.exp(lp), rel.P_FLOOR, 1.0))
        lp_b = _place_at(D, axes, lp)
        total = total + lp_b
        valid = valid & (lp_b >= log_imp)
        if a.relation not in SUPERLATIVE:
            rel_min = np.minimum(rel_min, lp_b)
    if len(between_k) == 2 and not (is_place and 0 in between_k):
        k1, k2 = between_k
        relates = query.anchors[k1].relates
        # the pair qualifies the target, an earlier anchor, or (in a place) the destination
        vr = 0 if relates == "target" else int(relates) + 1
        if is_place and relates == "target":
            vr = 1
        lp = rel.between(g, variables[vr].candidates, variables[k1 + 1].candidates,
                         variables[k2 + 1].candidates, rc)
        if query.anchors[k1].negated or query.anchors[k2].negated:
            lp = negate(lp, -3)  # (candidates, first anchor, second anchor)
        lp_b = _place_at(D, [vr + 1, k1 + 2, k2 + 2], lp)
        total = total + lp_b
        valid = valid & (lp_b >= log_imp)
        rel_min = np.minimum(rel_min, lp_b)
    # anchor-free constraints qualify the pick target, or a place's destination
    for r, n in query.anchor_free_items:
        af_frames = frames
        if query.answer_frame is not None and query.answer_frame in g.scene.frames():
            af_frames = [query.answer_frame] * F
        lp = _anchor_free_term(g, r, n, af_cand, af_fit, af_frames, rc)
        axes = [0, af_var + 1] if lp.shape[0] == F and rel.is_directional(r) else [af_var + 1]
        lp_b = _place_at(D, axes, lp if len(axes) == 2 else lp[0])
        total = total + lp_b
        valid = valid & (lp_b >= log_imp)

    # a size word no candidate states ("the small flashlight" with two unlabelled ones) reads
    # relative to the phrase's other candidates, like its superlative
    for v, r in relative_sizes(query, [var.candidates.tolist() for var in variables], g.scene.objects, m):
        lp = rel.anchor_free(g, r, variables[v].candidates, frames, rc)[0]
        total = total + _place_at(D, [v + 1], lp)

    # every term is finite (unaries only for candidates, log-probabilities clipped), so the
    # valid rows are exactly the True cells of the broadcast mask
    coords = np.nonzero(np.broadcast_to(valid, sizes))
    if coords[0].size == 0:
        return empty("infeasible", "no assignment satisfies the relations and constraints", frames, variables)
    score = np.broadcast_to(total, sizes)[coords]
    w = np.exp(score - score.max())
    w /= w.sum()
    rows = np.stack([variables[v].candidates[coords[v + 1]] for v in range(V)], axis=1)
    rmin = np.broadcast_to(rel_min, sizes)[coords]
    return HypothesisTable(query, g, tuple(frames), tuple(variables), ref_var,
                           rows, coords[0].astype(int), score, w, relation_min=rmin,
                           synthetic=(g.ids[table_idx],) if synthetic and table_idx is not None else ())


# ----------------------------------------------------------------------------------------
# Belief statistics and diagnosis
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class BeliefStats:
    """p1, p2, H_T, normalised entropy and kappa of a belief.

    kappa = 1/2 p1 + 1/2 (1 - H_bar), H_bar = min(H_T / log|S_T|, 1) (0 for a singleton),
    H_T over every referent with B_T(i) > SUPPORT_EPS, S_T = {i : B_T(i) >= SUPPORT_MASS}
    (the paper's support B_T > 0, read as the referents with non-negligible mass).
    """

    p1: float
    p2: float
    entropy: float
    norm_entropy: float
    kappa: float
    support: int


def belief_stats(belief: dict[str, float]) -> BeliefStats:
    p = np.array([v for v in belief.values() if v > SUPPORT_EPS])
    if p.size == 0:
        return BeliefStats(0.0, 0.0, 0.0, 0.0, 0.0, 0)
    p = np.sort(p)[::-1]
    p1 = float(p[0])
    p2 = float(p[1]) if p.size > 1 else 0.0
    H = max(float(-(p * np.log(p)).sum()), 0.0) + 0.0  # no -0.0 in the JSON
    support = max(int((p >= SUPPORT_MASS).sum()), 1)
    if support > 1:
        Hbar = H / math.log(support)
    else:
        # one referent holds all real mass: normalise the residual entropy by the full support
        Hbar = H / math.log(p.size) if p.size > 1 else 0.0
    Hbar = min(max(Hbar, 0.0), 1.0)
    return BeliefStats(p1, p2, H, Hbar, 0.5 * p1 + 0.5 * (1.0 - Hbar), int(p.size))


def _entropy_of(weights: np.ndarray) -> float:
    p = weights[weights > 0]
    p = p / p.sum()
    return float(-(p * np.log(p)).sum())


def conditional_entropy(table: HypothesisTable, target_var: int, given: str | int) -> float:
    """H(T | V) = H(T, V) - H(V) over the table's joint distribution; ``given`` is a
    variable index or "frame"."""
    n = table.graph.n
    t = table.rows[:, target_var]
    v = table.frame_idx if given == "frame" else table.rows[:, int(given)]
    joint = np.bincount(v * n + t, weights=table.weight)
    pv = np.bincount(v, weights=table.weight)
    return _entropy_of(joint) - _entropy_of(pv)


@dataclass(frozen=True)
class Diagnosis:
    """What the top rows disagree on, and whether the evidence behind them is weak."""

    ambiguity: str | None        # target-ambiguous / anchor-ambiguous / frame-ambiguous
    ambiguous_var: str | int | None  # variable index, "frame", or None
    action_equivalent: bool
    nae_reason: str | None
    nae_var: str | int | None
    weak: bool
    weak_detail: str
    stale: bool
    top_set: tuple[int, ...]
    top_candidates_weak: bool
    #: (variable, object index) when the top row fills a phrase only with a look-alike
    stand_in: tuple[int, int] | None = None
    #: a place of a named object (not the held one) whose heavy top rows share the
    #: destination but move different objects: the object to move is then judged by its own
    #: marginal as a pick's referent is (:func:`refguard.policy.decide`), not as a goal split
    moved_split: bool = False


def place_goal(table: HypothesisTable, r: int) -> tuple[tuple[int, ...], np.ndarray | None]:
    """Physical goal of row r: the objects acted on and, for a directional place or a place
    into a table region, the point (world x, y). A region's point is its free spot nearest
    the region's aim (:func:`refguard.relations.region_free_spot`) in the row's frame."""
    q = table.query
    objs = tuple(int(x) for x in table.rows[r, :2]) if q.action == "place" else (int(table.rows[r, 0]),)
    if q.action != "place":
        return objs, None
    rel0 = q.anchors[0].relation
    g = table.graph
    dest = int(table.rows[r, 1])
    if q.anchors[0].phrase.region is not None:  # = is_region
        frame = table.frames[table.frame_idx[r]]
        p = rel.region_free_spot(g, dest, q.anchors[0].phrase.region, frame, int(table.rows[r, 0]),
                                 within=g.ids[dest] not in table.synthetic)
        return objs, (p if p is not None else g.centre[dest, :2].copy())
    if rel0 in DIRECTIONAL:
        frame = table.frames[table.frame_idx[r]]
        M = g.scene.axes(frame).as_matrix()  # rows right, forward (world xy)
        axis, sign = {"left_of": (0, -1.0), "right_of": (0, 1.0), "in_front_of": (1, -1.0), "behind": (1, 1.0)}[rel0]
        direction = sign * M[axis]
        reach = float(np.max(g.half[dest, :2]) + np.max(g.half[int(table.rows[r, 0]), :2]) + 0.04)
        return objs, g.centre[dest, :2] + reach * direction
    if rel0 == "between" and table.rows.shape[1] > 2:
        ks = [k + 1 for k, a in enumerate(q.anchors) if a.relation == "between"]
        return objs, g.centre[[int(table.rows[r, k]) for k in ks], :2].mean(axis=0)
    return objs, None


def _doubtful_label(table: HypothesisTable, rows: np.ndarray) -> tuple[int, str] | None:
    """(object index, phrase category) of the first object in ``rows`` that fills its
    phrase only as a look-alike the detector confuses with the phrase's category (the
    lexicon's ``confusions``), or None. Such a filler carries mass only through the doubt
    of its label (:func:`refguard.evidence.object_evidence`)."""
    if rows.size == 0:
        return None
    m = default_matcher()
    confusable = getattr(m, "confusable", None)
    if confusable is None:
        return None
    phrases = (table.query.target,) + tuple(a.phrase for a in table.query.anchors)
    objs = table.graph.scene.objects
    for r in rows.tolist():
        for v, k in enumerate(table.rows[r].tolist()):
            if v >= len(phrases) or v >= len(table.variables):
                continue
            var, ph = table.variables[v], phrases[v]
            if var.lookalike is None or ph.category is None or var.lookalike.all():
                continue  # only look-alikes fill the phrase: a stand-in (its own question)
            pos = np.flatnonzero(var.candidates == k)
            if pos.size and var.lookalike[pos[0]] and confusable(ph.category, objs[k].category):
                return int(k), ph.category
    return None


def diagnose(table: HypothesisTable, config: TableConfig = TableConfig()) -> Diagnosis:
    g = table.graph
    top = table.top_set(config.top_mass)
    ref = table.referent_var
    # -- ambiguity: which variable explains the split of the referent belief?
    H = _entropy_of(np.bincount(table.rows[:, ref], weights=table.weight))  # H_T
    ambiguity, amb_var = None, None
    if H > 1e-3:
        best, best_h = None, H
        cands: list[str | int] = ["frame"] if len(table.frames) > 1 else []
        cands += [v for v in range(len(table.variables)) if v != ref and len(table.variables[v].candidates) > 1]
        for v in cands:
            h = conditional_entropy(table, ref, v)
            if h < best_h - 1e-9:
                best, best_h = v, h
        if best is not None and H - best_h >= 0.5 * H:
            amb_var = best
            ambiguity = "frame-ambiguous" if best == "frame" else (
                "target-ambiguous" if best == 0 else "anchor-ambiguous")
        else:
            ambiguity, amb_var = ("target-ambiguous" if ref == 0 else "anchor-ambiguous"), ref
    # -- contradictory frame cues: the frames the cues name are both readings; ask which
    conflict = bool(table.query.frame_conflict) and len(table.frames) > 1
    if conflict:
        ambiguity, amb_var = "frame-ambiguous", "frame"
    # -- action equivalence inside H_top: rows with the same referent must share the goal
    ae = True
    nae_reason: str | None = None
    nae_var: str | int | None = None
    heavy = [int(r) for r in top if table.weight[r] >= config.nae_min_weight]
    # a place of a named object: rows that move different objects to the same destination
    # are a split of the object to move (judged by its marginal, like a pick's referent);
    # the goal test compares the rows that move the same object
    named_move = table.query.action == "place" and not table.query.target.is_held_ref
    moved_split = False
    by_ref: dict[tuple[int, int], list[int]] = {}
    moved: dict[int, set[int]] = {}
    for r in heavy:
        k = int(table.rows[r, ref])
        mv = int(table.rows[r, 0]) if named_move else -1
        by_ref.setdefault((k, mv), []).append(r)
        moved.setdefault(k, set()).add(mv)
    if named_move and any(len(v) > 1 for v in moved.values()):
        moved_split = True
        nae_reason, nae_var = "target-ambiguous", 0
    for rs in by_ref.values():
        goals = [place_goal(table, r) for r in rs]
        o0, p0 = goals[0]
        for (o, p), r in zip(goals[1:], rs[1:]):
            if o != o0:
                ae = False
                nae_reason, nae_var = "target-ambiguous", 0
            elif p0 is not None and p is not None and np.linalg.norm(p - p0) > config.goal_tolerance:
                ae = False
                if table.frame_idx[r] != table.frame_idx[rs[0]]:
                    nae_reason, nae_var = "frame-ambiguous", "frame"
                else:
                    nae_reason, nae_var = "anchor-ambiguous", 1
        if not ae:
            break
    if ae and config.nae_across_referents and len(heavy) > 1:
        # competing anchor / frame hypotheses that lead to another referent (paper: "even if
        # the target marginal itself is concentrated")
        r0 = heavy[0]
        others = [v for v in range(table.rows.shape[1]) if v != ref]
        for r in heavy[1:]:
            if table.rows[r, ref] == table.rows[r0, ref]:
                continue
            diff = [v for v in others if table.rows[r, v] != table.rows[r0, v]]
            if diff:
                ae = False
                anchors = [v for v in diff if v != 0]
                nae_reason, nae_var = ("anchor-ambiguous", anchors[0]) if anchors else ("target-ambiguous", 0)
                break
            if table.frame_idx[r] != table.frame_idx[r0]:
                ae, nae_reason, nae_var = False, "frame-ambiguous", "frame"
                break
    if conflict:
        ae, nae_reason, nae_var = False, "frame-ambiguous", "frame"
    # -- perception: weak or stale objects in the top row / among the top candidates
    weak_detail = ""
    weak = stale = False
    top_weak = False
    if table.valid:
        r0 = int(top[0])
        held = g.scene.held
        if table.relation_min is not None and table.relation_min[r0] < math.log(config.weak_relation):
            weak = True
            weak_detail = (f"the best assignment fits its relation poorly (p={math.exp(table.relation_min[r0]):.3f}); "
                           "the intended object may not be seen")
        for k in table.rows[r0]:
            if g.ids[k] == held:
                continue
            if g.confidence[k] < config.weak_confidence or g.visibility[k] < config.weak_visibility:
                weak = True
                weak_detail = (f"{g.ids[k]}: confidence {g.confidence[k]:.2f}, "
                               f"visibility {g.visibility[k]:.2f}")
            if g.memory[k]:
                stale = True
        ks = table.rows[top, ref]
        bad = (g.confidence[ks] < config.weak_confidence) | (g.visibility[ks] < config.weak_visibility)
        if held is not None and held in g.index:
            bad &= ks != g.index[held]
        top_weak = bool(bad.any())
        # a rival referent that carries real mass but is barely seen: its low weight may be
        # the perception's doing, not the language's, so look again before committing
        # (the rival referent itself or an anchor its row relies on)
        heavy_rows = np.flatnonzero(table.weight >= config.nae_min_weight)
        heavy_rival = table.rows[heavy_rows, ref] != table.rows[r0, ref]
        if not weak and heavy_rival.any():
            objs = table.rows[heavy_rows[heavy_rival]].ravel()
            poor = (g.confidence[objs] < config.weak_confidence) | (g.visibility[objs] < config.weak_visibility)
            if held is not None and held in g.index:
                poor &= objs != g.index[held]
            if poor.any():
                k = int(objs[np.flatnonzero(poor)[0]])
                weak = True
                weak_detail = (f"a rival reading rests on {g.ids[k]}, barely seen (confidence "
                               f"{g.confidence[k]:.2f}, visibility {g.visibility[k]:.2f})")
        # a rival reading (another referent, or for a place another object to move) that
        # rests on a label the detector may have confused with the phrase's category (a lime
        # read as a lemon for "the lime"): its mass is the label's doubt, so look again
        if not weak and config.doubtful_label_is_weak:
            rival = heavy_rows[(table.rows[heavy_rows, ref] != table.rows[r0, ref])
                               | ((table.rows[heavy_rows, 0] != table.rows[r0, 0]) if ref != 0 else False)]
            hit = _doubtful_label(table, rival)
            if hit is not None:
                k, said = hit
                weak = True
                weak_detail = (f"a rival reading rests on {g.ids[k]}, labelled {g.scene.objects[k].category!r} "
                               f"(confidence {g.confidence[k]:.2f}): it may be the {said}")
    stand_in = None
    if table.valid:
        for v, var in enumerate(table.variables):
            if var.lookalike is None or not var.lookalike.any():
                continue
            k = int(table.rows[int(top[0]), v])
            pos = np.flatnonzero(var.candidates == k)
            if pos.size and var.lookalike[pos[0]]:
                stand_in = (v, k)
                break
    return Diagnosis(ambiguity, amb_var, ae, nae_reason, nae_var, weak, weak_detail, stale,
                     tuple(int(r) for r in top), top_weak, stand_in, moved_split)

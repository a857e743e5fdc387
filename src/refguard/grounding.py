"""Grounding strategies on one interface, and grounding of a whole program.

- ``refguard``: the joint table over (target, anchors, frame), then the decision policy.
- ``hard-af``: commits each anchor to its best object by object evidence alone and the
  frame to its highest prior (ties: scene order, robot first) *before* inferring the
  target, then the same table over the target and the same policy (the paper's Hard-A/F).
- ``early-commit``: the top-1 row of the joint table, always executed (the LLM-based
  pipeline's grounding: one hard assignment, no defer interface).

Language checks before the policy (every strategy with a defer interface, i.e.
``refguard`` and ``hard-af``), in this order:

1. ``unparsed-words``: a primitive whose ``unparsed`` is non-empty never executes; the
   decision is ``clarify`` with a question that quotes the words and offers the referent's
   candidates (:func:`refguard.contract.unparsed_question`). The table is still built so
   the question can name them. ``early-commit`` has no defer interface (paper): it executes
   its top-1 row regardless of unparsed words -- that is the control's point -- and the
   evaluation scores what it did against the intended object like any other execution.
1b. ``other: true`` with nothing to contrast (:func:`uncontrasted_other`: no earlier
   referent of the phrase's category, no rejected option, no such held object): "grab
   the other mug" as a first request means no mug in particular, so ``clarify`` (target /
   anchor ambiguous) saying so and offering the candidates
   (:func:`refguard.contract.other_question`).
2. Nothing fits a phrase (empty table, ``missing-target`` / ``missing-anchor``): when an
   object comes close (:func:`nearest_fit`: of the phrase's category but clashing with a
   stated attribute, say), ``clarify`` naming that nearest fit ("I see no black bowl; do
   you mean the blue bowl?"); with no such object, ``abort`` as before.
3. ``frame_conflict`` (contradictory cues, on a primitive that reads a frame, frames not
   yet restricted by an answer): ``clarify`` / ``frame-ambiguous``, asking which view
   (:func:`refguard.contract.frame_conflict_question`).
4. Plural referents (``count``): see :func:`plural_members`; a count the scene does not
   bear out clarifies, a match is expanded by :func:`ground_program` into one pick/place
   pair per member.
5. After the policy: a pick that would execute while the place after it (the program's
   next primitive, a place of the held object) aborts on the scene after the pick aborts
   too, with the place's reason (:func:`_put_feasible`): nothing is picked up that cannot
   be put where it was asked to go.

Program context (:class:`GroundingContext`): ``{"ref": "destination"}`` resolves to the
previous executed place's destination; ``other: true`` excludes the earlier referents of
the same category and the options the user rejected; a pick's object is never the one
object its own put's destination phrase names (:func:`own_destination`). Unsupported
actions asked for after the last pick / place do not block it (:func:`trailing_actions`).
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Callable, Sequence

import numpy as np

from .contract import (OTHER_UNCONTRASTED, Option, TaskContract, build_question, count_question, fallback_question,
                       frame_conflict_question, nearest_fit_question, other_question, report_rows, stand_in_question,
                       unparsed_question)
from .errors import QueryError
from .evidence import Matcher, default_matcher, object_evidence
from .graph import SceneGraph
from .hypotheses import BeliefStats, HypothesisTable, TableConfig, belief_stats, build_table, diagnose, frame_prior
from .language.query import ObjectPhrase, PrimitiveQuery, Program, Span
from .policy import Decision, PolicyConfig, decide
from .scene import Scene
from .vocab import DecisionCode, ReasonCode

log = logging.getLogger(__name__)

STRATEGIES = ("refguard", "hard-af", "early-commit")
#: detail of the contract of a plural place that passed its count check: one member at a
#: time (ground_program expands it into pick + place pairs)
PLURAL_PLACE_DETAIL = "a plural place is grounded one member at a time (pick + place per member)"
#: strategies with a defer interface: they may clarify, reobserve or abort
DEFERRING = ("refguard", "hard-af")


@dataclass(frozen=True)
class PluralConfig:
    """The count check of a plural referent.

    With B the referent belief of the phrase read as singular and B_max its largest value,
    a candidate i is *clear* when B(i) >= clear_ratio * B_max and *doubtful* when
    doubt_ratio * B_max <= B(i) < clear_ratio * B_max (an uncertain colour, a weak
    detection, a weaker relation); below that it is not one of them. A candidate the
    phrase names only as a look-alike (a lime for "lemons") keeps its rival mass, but it is
    doubtful for the count only when its own label is doubtful (detector confidence below
    ``lookalike_doubt_below``): a confidently labelled lime is not one of "both lemons".
    """

    clear_ratio: float = 0.5
    doubt_ratio: float = 0.05
    lookalike_doubt_below: float = 0.5

    def __post_init__(self):
        from .errors import ConfigError
        for f in ("clear_ratio", "doubt_ratio", "lookalike_doubt_below"):
            v = getattr(self, f)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not 0.0 < v <= 1.0:
                raise ConfigError(f, f"must be a number in (0, 1], got {v!r}")
        if self.doubt_ratio > self.clear_ratio:
            raise ConfigError("doubt_ratio", "must not exceed clear_ratio")


@dataclass(frozen=True)
class GroundingConfig:
    """Everything that tunes grounding: strategy, policy thresholds, table and evidence."""

    strategy: str = "refguard"
    policy: PolicyConfig = field(default_factory=PolicyConfig)
    table: TableConfig = field(default_factory=TableConfig)
    max_hypotheses: int = 20
    plural: PluralConfig = field(default_factory=PluralConfig)

    def __post_init__(self):
        if self.strategy not in STRATEGIES:
            from .errors import ConfigError
            raise ConfigError("strategy", f"must be one of {', '.join(STRATEGIES)}, got {self.strategy!r}")


@dataclass(frozen=True)
class GroundingContext:
    """What the earlier primitives of a program (and the dialogue) tell the current one.

    instruction: the instruction as said (questions quote it). destination: the id of the
    previous executed place's destination (``{"ref": "destination"}``). referents: ids of
    the objects earlier executed primitives acted on and referred to, in order (``other``
    excludes those of the phrase's category). rejected: option ids the user turned down.
    follow_place: the place that puts the current pick's object down (the next primitive, a
    place of the held object; set by :meth:`ahead`): the pick's object is not its destination
    (:func:`own_destination`), and a pick whose put cannot be done does not execute
    (:func:`ground_primitive`).
    """

    instruction: str = ""
    destination: str | None = None
    referents: tuple[str, ...] = ()
    rejected: frozenset[str] = frozenset()
    follow_place: PrimitiveQuery | None = None

    @property
    def put_destination(self) -> ObjectPhrase | None:
        """The destination phrase of ``follow_place`` (its first anchor), None without one."""
        f = self.follow_place
        return f.anchors[0].phrase if f is not None and f.anchors and not f.anchors[0].negated else None

    def after(self, contract: TaskContract) -> "GroundingContext":
        """The context for the next primitive once ``contract`` was executed."""
        if not contract.executed:
            return self
        refs = tuple(dict.fromkeys(self.referents + tuple(x for x in (contract.target, contract.referent) if x)))
        dest = contract.referent if contract.action == "place" else self.destination
        return replace(self, destination=dest, referents=refs, follow_place=None)

    def ahead(self, queue: Sequence[PrimitiveQuery]) -> "GroundingContext":
        """The context for a primitive whose successors are ``queue``: ``follow_place`` is
        ``queue[0]`` when that is a place of the held object ("grab the red one and set it on
        the tray"), else None."""
        nxt = queue[0] if queue else None
        follow = nxt if nxt is not None and nxt.action == "place" and nxt.target.is_held_ref and nxt.anchors else None
        return self if follow is self.follow_place else replace(self, follow_place=follow)


def _commit_hard_af(graph: SceneGraph, query: PrimitiveQuery, held: str | None,
                    cfg: GroundingConfig, matcher: Matcher | None) -> tuple[dict[int, int], str | None]:
    """Hard-A/F: best anchor per phrase by E_obj alone, best frame by prior alone."""
    fixed: dict[int, int] = {}
    objs = graph.scene.objects
    restrict = dict(query.restrict_anchors)
    for k, a in enumerate(query.anchors):
        e = object_evidence(objs, a.phrase, matcher=matcher, config=cfg.table.evidence)
        if held is not None and held in graph.index:
            e[graph.index[held]] = -np.inf
        if k in restrict:  # a resolved reference / an answer restricts the anchor
            for j, oid in enumerate(graph.ids):
                if oid not in restrict[k]:
                    e[j] = -np.inf
        taken = set(fixed.values())
        for j in taken:
            e[j] = -np.inf
        if np.isfinite(e).any():
            fixed[k] = int(np.argmax(e))  # ties -> first in scene order
    fp = frame_prior(graph.scene, query, cfg.table)
    frame = fp.frames[int(np.argmax(fp.log_prior))] if fp.frames else None
    return fixed, frame


# ----------------------------------------------------------------------------------------
# Program context: references and "other"
# ----------------------------------------------------------------------------------------

def _label_phrase(obj) -> ObjectPhrase:
    return ObjectPhrase(obj.category)


def resolve_references(graph: SceneGraph, query: PrimitiveQuery,
                       context: GroundingContext) -> tuple[PrimitiveQuery, str | None, str]:
    """Replace ``{"ref": "destination"}`` phrases by the previous destination (its label as
    the phrase, the id as the only allowed object). Returns (query, failure reason or None,
    detail); the failure is ``missing-anchor`` / ``missing-target`` when there is no
    previous destination in the scene."""
    dest = context.destination
    ok = dest is not None and dest in graph.index
    ra = dict(query.restrict_anchors)
    anchors = list(query.anchors)
    changed = False
    for k, a in enumerate(anchors):
        if a.phrase.is_destination_ref:
            if not ok:
                return query, "missing-anchor", "'the previous destination': no earlier place in this program"
            assert dest is not None  # = ok
            anchors[k] = replace(a, phrase=_label_phrase(graph.scene.get(dest)))
            ra[k] = frozenset({dest})
            changed = True
    q = query
    if changed:
        q = replace(q, anchors=tuple(anchors), restrict_anchors=tuple(sorted(ra.items())))
    if q.target.is_destination_ref:
        if not ok:
            return query, "missing-target", "'the previous destination': no earlier place in this program"
        assert dest is not None  # = ok
        q = replace(q, target=_label_phrase(graph.scene.get(dest)), restrict_referents=frozenset({dest})
                    if q.action == "pick" else q.restrict_referents)
    return q, None, ""


def other_ids(graph: SceneGraph, phrase: ObjectPhrase, context: GroundingContext,
              matcher: Matcher | None = None) -> frozenset[str]:
    """The ids an ``other: true`` phrase excludes: earlier referents whose label is of the
    phrase's category (category score >= 0.999) plus the options the user rejected."""
    if not phrase.other:
        return frozenset()
    m = matcher if matcher is not None else default_matcher()
    out = set(context.rejected)
    for oid in context.referents:
        if oid in graph.index and phrase.category is not None and \
                m.category_score(phrase.category, graph.scene.get(oid).category) >= 0.999:
            out.add(oid)
    return frozenset(x for x in out if x in graph.index)


def own_destination(graph: SceneGraph, query: PrimitiveQuery, context: GroundingContext,
                    matcher: Matcher | None = None, config: TableConfig = TableConfig()) -> frozenset[str]:
    """The id a pick's object cannot be: the destination the same put names
    (``context.put_destination``; "grab the red one and set it on the tray" is not
    the tray, "... and the blue one too" not the previous destination). For a phrase that
    is the one object fitting it by category (exact / general level) with no stated
    attribute against it; with two such objects none is ruled out (a red tray may be the
    one meant for the other tray), nor for parts and regions."""
    ph = context.put_destination
    if query.action != "pick" or ph is None:
        return frozenset()
    if ph.is_destination_ref:
        return frozenset({context.destination}) if context.destination in graph.index else frozenset()
    if ph.ref is not None or ph.is_region or ph.part is not None or ph.category is None or ph.is_plural:
        return frozenset()
    m = matcher if matcher is not None else default_matcher()
    objs = graph.scene.objects
    e = object_evidence(objs, ph, matcher=m, config=config.evidence)
    fits = [k for k in np.flatnonzero(np.isfinite(e)).tolist()
            if m.category_score(ph.category, objs[k].category) >= 0.999]
    return frozenset({graph.ids[fits[0]]}) if len(fits) == 1 else frozenset()


def uncontrasted_other(graph: SceneGraph, query: PrimitiveQuery, context: GroundingContext,
                       matcher: Matcher | None = None) -> tuple[int, ObjectPhrase] | None:
    """(table variable, phrase) of the first ``other: true`` phrase of ``query`` that has
    nothing to contrast with, else None.

    "The other cup" presupposes a cup already in the discourse: an earlier referent of the
    program of the phrase's category, an option the user turned down, or the held object
    of that category. Without one the phrase is not understood -- executing it would pick
    some cup, any cup -- so the primitive clarifies (``ground_primitive``, check 1b). A
    phrase an answer already restricted (``restrict_referents`` / ``restrict_anchors``)
    needs no contrast."""
    m = matcher if matcher is not None else default_matcher()
    held = graph.scene.held
    answered = {k + 1 for k in dict(query.restrict_anchors)}
    if query.restrict_referents is not None:
        answered |= {0, 1} if query.action == "place" else {0}
    for var, ph in enumerate(query.phrases()):
        if not ph.other or var in answered:  # an answer already named the object
            continue
        if other_ids(graph, ph, context, m):
            continue
        if held is not None and held in graph.index and ph.category is not None and \
                m.category_score(ph.category, graph.scene.get(held).category) >= 0.999:
            continue
        return var, ph
    return None


# ----------------------------------------------------------------------------------------
# Nothing fits / plural
# ----------------------------------------------------------------------------------------

def nearest_fit(graph: SceneGraph, phrase: ObjectPhrase, *, matcher: Matcher | None = None,
                config: TableConfig = TableConfig()) -> int | None:
    """The object that comes closest to a phrase nothing fits (object index), or None.

    G1's :func:`refguard.evidence.match_phrase` decides when it is available: the best
    object by category alone (attributes and excludes ignored), else the best object
    stating every attribute of the phrase. The local stand-in (an older evidence module)
    takes the best object by category alone, scoring the stated attributes softly. Never
    the held object; a phrase with a ``part``, ``region`` or ``ref`` has no nearest fit (a
    missing part is named, not guessed).
    """
    if phrase.category is None or phrase.part is not None or phrase.region is not None or phrase.ref is not None:
        return None
    from . import evidence as ev_mod
    objs = graph.scene.objects
    eligible = np.array([o.id != graph.scene.held for o in objs], dtype=bool)
    m = matcher if matcher is not None else default_matcher()
    match_phrase = getattr(ev_mod, "match_phrase", None)
    if callable(match_phrase):
        pm = match_phrase(objs, phrase, matcher=m, config=config.evidence, eligible=eligible)
        if not pm.empty:
            return None  # something fits: not a nothing-fits case
        return None if pm.nearest is None else int(pm.nearest.index)
    e = object_evidence(objs, ObjectPhrase(phrase.category), matcher=m, config=config.evidence, eligible=eligible)
    e[~eligible] = -np.inf
    best, best_s = None, -np.inf
    for k in np.flatnonzero(np.isfinite(e)).tolist():
        s = float(e[k])
        for key, qv in phrase.attributes:
            ov = objs[k].attr(key)
            if ov is not None:
                s += float(np.log(max(m.attribute_score(key, qv, ov), 1e-3)))
        if s > best_s:
            best, best_s = k, s
    return best


def _missing_phrase(graph: SceneGraph, query: PrimitiveQuery, reason: str, matcher, config: TableConfig):
    """(variable, phrase) of the phrase nothing fits for a missing-target / missing-anchor
    table: the target, or the first anchor without a candidate (held object excluded)."""
    if reason == "missing-target":
        return 0, query.target
    held = graph.scene.held
    eligible = np.array([o.id != held for o in graph.scene.objects], dtype=bool)
    for k, a in enumerate(query.anchors):
        if a.phrase.ref is not None or a.phrase.region is not None:
            continue
        e = object_evidence(graph.scene.objects, a.phrase, matcher=matcher, config=config.evidence,
                            eligible=eligible)
        e[~eligible] = -np.inf
        if not np.isfinite(e).any():
            return k + 1, a.phrase
    return None, None


@dataclass(frozen=True)
class PluralCheck:
    """Result of the count check of a plural phrase: ``ok`` when the clear candidates bear
    the stated count out; ``members`` = the clear candidates, nearest the robot first."""

    ok: bool
    members: tuple[str, ...]
    clear: tuple[int, ...]
    doubtful: tuple[int, ...]


def plural_members(table: HypothesisTable, phrase: ObjectPhrase, cfg: PluralConfig = PluralConfig()) -> PluralCheck:
    """Count check of a plural phrase on the table of the phrase read as singular.

    Clear / doubtful candidates as in :class:`PluralConfig`. ``count`` an int N: exactly
    N clear candidates and no doubtful one. ``count`` "all": at least one clear candidate
    and no doubtful one (a lone match is "all" of them). Members are ordered nearest the
    robot first (distance of the object centre from the robot base at the world origin,
    ties in scene order).
    """
    g = table.graph
    if not table.valid:
        return PluralCheck(False, (), (), ())
    b = np.bincount(table.rows[:, 0], weights=table.weight, minlength=g.n)
    bmax = float(b.max())
    clear = [k for k in range(g.n) if b[k] >= cfg.clear_ratio * bmax and b[k] > 0]
    var = table.variables[0]
    confident_alike = set()
    if var.lookalike is not None:
        confident_alike = {int(k) for k, la in zip(var.candidates.tolist(), var.lookalike.tolist())
                           if la and g.confidence[k] >= cfg.lookalike_doubt_below}
    doubt = [k for k in range(g.n) if cfg.doubt_ratio * bmax <= b[k] < cfg.clear_ratio * bmax
             and k not in confident_alike]
    dist = np.linalg.norm(g.centre[:, :2], axis=1)
    clear.sort(key=lambda k: (round(float(dist[k]), 6), k))
    doubt.sort(key=lambda k: (round(float(dist[k]), 6), k))
    if phrase.count == "all":
        ok = len(clear) >= 1 and not doubt
    else:
        ok = len(clear) == int(phrase.count) and not doubt  # type: ignore[arg-type]
    return PluralCheck(ok, tuple(g.ids[k] for k in clear), tuple(clear), tuple(doubt))


def _singular(phrase: ObjectPhrase) -> ObjectPhrase:
    return replace(phrase, count=None)


# ----------------------------------------------------------------------------------------
# One primitive
# ----------------------------------------------------------------------------------------

def _contract(query: PrimitiveQuery, table: HypothesisTable | None, dec: Decision, config: GroundingConfig, *,
              stats: BeliefStats | None = None, target=None, referent=None, question=None, options=(),
              plural=()) -> TaskContract:
    stats = stats or BeliefStats(0, 0, 0, 0, 0, 0)
    constraints = tuple(query.constraints) or (("graspable",) if query.action == "pick" else ())
    return TaskContract(
        action=query.action, decision=str(dec.decision), reason=str(dec.reason), target=target, referent=referent,
        kappa=stats.kappa, p1=stats.p1, p2=stats.p2, entropy=stats.entropy,
        belief=tuple(table.belief.items()) if table is not None else (),
        hypotheses=report_rows(table, config.max_hypotheses) if table is not None else (),
        constraints=constraints, question=question, options=tuple(options), detail=dec.detail,
        query=query, table=table, strategy=config.strategy, plural=tuple(plural))


def _table(graph: SceneGraph, query: PrimitiveQuery, held, config: GroundingConfig, matcher,
           context: GroundingContext) -> HypothesisTable:
    """build_table with the strategy's commitments and the ids ``other`` phrases exclude
    (build_table's ``excluded``: every phrase marked ``other`` loses them, the referent
    phrase when none is marked), plus, for a pick target marked or with nothing marked, the
    put's own destination (:func:`own_destination`)."""
    ids: set[str] = set()
    for ph in query.phrases():
        if ph.other:
            ids |= other_ids(graph, ph, context, matcher)
    if query.target.other or not any(ph.other for ph in query.phrases()):
        ids |= own_destination(graph, query, context, matcher, config.table)
    excluded = frozenset(ids) if ids else None  # None = build_table's default
    if config.strategy == "hard-af":
        fixed, frame = _commit_hard_af(graph, query, held, config, matcher)
        return build_table(graph, query, held=held, config=config.table, matcher=matcher,
                           fixed_anchors=fixed, fixed_frame=frame, excluded=excluded)
    return build_table(graph, query, held=held, config=config.table, matcher=matcher, excluded=excluded)


def ground_primitive(scene: Scene | SceneGraph, query: PrimitiveQuery, *,
                     config: GroundingConfig = GroundingConfig(),
                     matcher: Matcher | None = None,
                     context: GroundingContext | None = None) -> TaskContract:
    """Ground one primitive query against a scene and decide what to do with it.

    ``context`` carries what earlier primitives established (previous destination, earlier
    referents, rejected options, the instruction); without it a ``{"ref": "destination"}``
    has nothing to resolve to (``missing-anchor``). A plural phrase is count-checked
    (:func:`plural_members`); on a match a pick executes its first member and reports all
    of them in ``plural`` (:func:`ground_program` expands the rest).
    """
    graph = scene if isinstance(scene, SceneGraph) else SceneGraph(scene)
    ctx = context or GroundingContext()
    held = graph.scene.held
    deferring = config.strategy in DEFERRING
    query = _held_place(graph, query, matcher, config)
    original = query
    query, fail, why = resolve_references(graph, query, ctx)
    if fail is not None:
        return _contract(original, None, Decision(DecisionCode.ABORT, fail, why), config)
    plural_phrase = query.target if query.target.is_plural else None
    if plural_phrase is not None:
        query = replace(query, target=_singular(plural_phrase))
    table = _table(graph, query, held, config, matcher, ctx)
    stats = belief_stats(table.belief) if table.valid else BeliefStats(0, 0, 0, 0, 0, 0)
    diag = diagnose(table, config.table) if table.valid else None

    # ---- 1. unparsed words: never execute
    if deferring and query.unparsed:
        text, opts = unparsed_question(table, query.unparsed, instruction=ctx.instruction)
        words = ", ".join(repr(s.text) for s in query.unparsed)
        return _contract(original, table, Decision(DecisionCode.CLARIFY, ReasonCode.UNPARSED_WORDS, f"not understood: {words}"),
                         config, stats=stats, question=text, options=opts)
    # ---- 1b. "the other X" with nothing to contrast: never a guess
    if deferring and table.valid:
        uncontrasted = uncontrasted_other(graph, query, ctx, matcher)
        if uncontrasted is not None:
            ovar, ophrase = uncontrasted
            text, opts = other_question(table, ovar, ophrase)
            reason = ReasonCode.TARGET_AMBIGUOUS if ovar in (0, table.referent_var) else ReasonCode.ANCHOR_AMBIGUOUS
            return _contract(original, table, Decision(
                DecisionCode.CLARIFY, reason,
                f"'the other {ophrase.describe()}': {OTHER_UNCONTRASTED}"),
                config, stats=stats, question=text, options=opts)
    # ---- 2. nothing fits
    if not table.valid:
        dec = decide(table, stats, diag, config.policy)  # type: ignore[arg-type]
        if deferring and dec.reason in (ReasonCode.MISSING_TARGET, ReasonCode.MISSING_ANCHOR) \
                and dec.decision == DecisionCode.ABORT:
            var, phrase = _missing_phrase(graph, query, dec.reason, matcher, config.table)
            restricted = var is None or (var == 0 and query.restrict_referents is not None) or \
                (var >= 1 and (var - 1) in dict(query.restrict_anchors)) or \
                (query.action == "place" and var == 1 and query.restrict_referents is not None)
            k = None if restricted else nearest_fit(graph, phrase, matcher=matcher, config=config.table)
            if k is not None:
                text, opts = nearest_fit_question(phrase, graph.scene.objects[k], var)
                dec = Decision(DecisionCode.CLARIFY, dec.reason, f"{dec.detail}; nearest fit {graph.ids[k]}")
                return _contract(original, table, dec, config, question=text, options=opts)
        return _contract(original, table, dec, config)
    # ---- 3. contradictory frame cues (an answer restricting the frames settles them)
    if deferring and query.frame_conflict and query.needs_frame and query.restrict_frames is None:
        text, opts = frame_conflict_question(query, graph.scene)
        return _contract(original, table, Decision(DecisionCode.CLARIFY, ReasonCode.FRAME_AMBIGUOUS,
                                                   "contradictory frame cues: " + ", ".join(query.frame_conflict)),
                         config, stats=stats, question=text, options=opts)
    # ---- 4. plural count
    members: tuple[str, ...] = ()
    if plural_phrase is not None:
        check = plural_members(table, plural_phrase, config.plural) if query.action == "pick" else None
        if query.action == "place":
            # a place cannot be restricted to one member: ground_program expands it into
            # pick + place pairs; alone, the primitive asks (one object at a time)
            pick_q = replace(query, action="pick", anchors=(), anchor_free=(), constraints=("graspable",))
            pt = _table(graph, pick_q, held, config, matcher, ctx)
            check = plural_members(pt, plural_phrase, config.plural)
        assert check is not None  # set for a pick and for a place
        if deferring:
            pre = decide(table, stats, diag, config.policy)  # type: ignore[arg-type]
            if pre.decision in (DecisionCode.REOBSERVE, DecisionCode.ABORT):
                return _contract(original, table, pre, config, stats=stats)
            if diag is not None and diag.stand_in is not None:  # only look-alikes fill the phrase
                v, k = diag.stand_in
                text, opts = stand_in_question(table, v, k)
                return _contract(original, table, Decision(
                    DecisionCode.CLARIFY, ReasonCode.MISSING_TARGET if v == 0 else ReasonCode.MISSING_ANCHOR,
                    f"only a look-alike ({table.graph.ids[k]}) fills the phrase"),
                    config, stats=stats, question=text, options=opts)
            if not check.ok:
                t_for_q = table if query.action == "pick" else pt
                text, opts = count_question(t_for_q, plural_phrase, list(check.clear), list(check.doubtful))
                return _contract(original, table, Decision(
                    DecisionCode.CLARIFY, ReasonCode.TARGET_AMBIGUOUS,
                    f"count {plural_phrase.count}: {len(check.clear)} clear, {len(check.doubtful)} doubtful"),
                    config, stats=stats, question=text, options=opts, plural=check.members)
        members = check.members if check.members else tuple(graph.ids[k] for k in check.doubtful)
        if query.action == "place":
            return _contract(original, table, Decision(DecisionCode.CLARIFY, ReasonCode.TARGET_AMBIGUOUS, PLURAL_PLACE_DETAIL),
                config, stats=stats, question=f"I can move one {query.target.describe()} at a time. "
                                              f"Should I start with the {members[0]}?" if members else None,
                plural=members)
        if members:
            query = replace(query, restrict_referents=frozenset({members[0]}))
            table = _table(graph, query, held, config, matcher, ctx)
            stats = belief_stats(table.belief) if table.valid else BeliefStats(0, 0, 0, 0, 0, 0)
            diag = diagnose(table, config.table) if table.valid else None
    # ---- 5. the policy
    if config.strategy == "early-commit":
        dec = Decision(DecisionCode.EXECUTE, ReasonCode.CONFIDENT_TARGET, "early commit: top-1 row") if table.valid else \
            decide(table, stats, diag, config.policy)  # type: ignore[arg-type]
    else:
        dec = decide(table, stats, diag, config.policy)  # type: ignore[arg-type]
    target = referent = None
    if dec.decision == DecisionCode.EXECUTE:
        r0 = int(table.top_rows(1)[0])
        if config.strategy == "early-commit":
            ids = table.row_ids(r0)
            target = ids[0]
            referent = ids[table.referent_var]
        else:
            referent = next(iter(table.belief))
            # the target: for place, the held (or best-supported) object given the referent
            if query.action == "pick":
                target = referent
            else:
                tg = table.graph  # a region's destination may be the table build_table synthesised
                k = tg.index[referent]
                sel = table.rows[:, 1] == k
                tb = np.bincount(table.rows[sel, 0], weights=table.weight[sel], minlength=tg.n)
                target = tg.ids[int(np.argmax(tb))]
    question: str | None = None
    options: tuple[Option, ...] = ()
    if dec.decision == "clarify" and diag is not None and diag.stand_in is not None and \
            dec.reason in ("missing-target", "missing-anchor"):
        question, options = stand_in_question(table, *diag.stand_in)
    elif dec.decision == "clarify" and diag is not None:
        var = diag.ambiguous_var if dec.reason == diag.ambiguity else diag.nae_var
        question, options = build_question(table, dec.reason, var, many=True)
        if question is None:
            question = fallback_question(table)
    out_query = query if members else original
    out = _contract(out_query, table, dec, config, stats=stats, target=target, referent=referent,
                    question=question, options=options, plural=members)
    if deferring and out.executed and query.action == "pick" and ctx.follow_place is not None:
        out = _put_feasible(graph.scene, out, ctx, config, matcher)
    return out


def _held_place(graph: SceneGraph, query: PrimitiveQuery, matcher: Matcher | None,
                config: GroundingConfig) -> PrimitiveQuery:
    """A place whose target phrase fits the object in the gripper places that object: its
    target becomes ``{"ref": "held"}`` ("you have the pear now, put it on the plate" parsed
    as "put the pear on the plate" while the pear is held), so no pick is asked for the
    object already held (build_table commits such a target to the held object anyway; the
    contract now says so, for the agent, the service and the bench's steps). A target the
    held object does not fit stays as said (the table refuses it: one gripper)."""
    held = graph.scene.held
    if query.action != "place" or held is None or query.target.ref is not None or query.target.is_plural \
            or held not in graph.index:
        return query
    e = object_evidence([graph.scene.get(held)], query.target, matcher=matcher, config=config.table.evidence)
    return replace(query, target=ObjectPhrase(ref="held")) if np.isfinite(e[0]) else query


def _put_feasible(scene: Scene, pick: TaskContract, context: GroundingContext, config: GroundingConfig,
                  matcher: Matcher | None) -> TaskContract:
    """An executable pick whose put (``context.follow_place``) cannot be done on the scene
    after it -- the place aborts: no such destination, no assignment satisfies it -- does
    not execute either: it aborts with the place's reason (nothing is picked up that cannot
    be put where it was asked to go: "put the cups near the bowl in the box" read as a put
    near a bowl that is in the box, with no bowl in a box). A place that would clarify or
    execute leaves the pick as it is."""
    assert context.follow_place is not None
    nxt = ground_primitive(apply_execution(scene, pick), context.follow_place, config=config, matcher=matcher,
                           context=context.after(pick))
    if nxt.decision != DecisionCode.ABORT:
        return pick
    return replace(pick, decision=str(DecisionCode.ABORT), reason=nxt.reason, target=None, referent=None,
                   question=None, options=(), plural=(),
                   detail=f"not picked up: the place after it cannot be done ({nxt.reason}: {nxt.detail})")


def apply_execution(scene: Scene, contract: TaskContract) -> Scene:
    """The scene a grounder assumes after an executed primitive (no physics): a pick makes
    the target held; a place puts the held object at its goal and frees the gripper."""
    if not contract.executed:
        return scene
    if contract.action == "pick":
        return scene.with_held(contract.target)
    obj = scene.get(contract.target) if contract.target else None
    if obj is None or contract.referent is None or contract.table is None:
        return scene.with_held(None)
    # a table region's destination may be the table the grounder synthesised
    region = contract.query is not None and contract.query.anchors[0].phrase.is_region
    dest = (contract.table.graph.scene if region else scene).get(contract.referent)
    rel0 = contract.query.anchors[0].relation if contract.query else "on"
    x, y = dest.position[0], dest.position[1]
    if rel0 == "in" and not region:
        z = dest.bottom + 0.01 + obj.size[2] / 2
    elif rel0 == "on" and not region:
        z = dest.top + obj.size[2] / 2
    else:
        from .hypotheses import place_goal
        t = contract.table
        rows = np.flatnonzero(t.rows[:, 1] == t.graph.index[dest.id])
        r = int(rows[np.argmax(t.weight[rows])])
        _, p = place_goal(t, r)
        if p is not None:
            x, y = float(p[0]), float(p[1])
        z = (dest.top if region else 0.0) + obj.size[2] / 2
    moved = replace(obj, position=(float(x), float(y), float(z)))
    objs = tuple(moved if o.id == obj.id else o for o in scene.objects)
    return replace(scene, objects=objs, held=None)


@dataclass(frozen=True)
class GroundingResult:
    instruction: str
    primitives: tuple[TaskContract, ...]
    error: str | None = None
    #: the program's notes (e.g. the LLM parser's fallback to the offline parser); in the
    #: JSON only when non-empty
    notes: tuple[str, ...] = ()

    def to_json(self) -> dict:
        out: dict = {"instruction": self.instruction, "primitives": [c.to_json() for c in self.primitives],
                     "error": self.error}
        if self.notes:
            out["notes"] = list(self.notes)
        return out


#: on_clarify hook of :func:`ground_program`: given the clarify contract, the scene and the
#: context, return a refined query (re-ground it), a final contract (e.g. user-rejected), or
#: None (stop at the question)
ClarifyHook = Callable[[TaskContract, Scene, GroundingContext], "PrimitiveQuery | TaskContract | None"]


def expand_plural(query: PrimitiveQuery, members: tuple[str, ...],
                  follow: PrimitiveQuery | None) -> tuple[tuple[PrimitiveQuery, ...], bool]:
    """One pick (and place) per member of a plural referent, in the members' order.

    A plural pick followed by a place of the held object ("pick up both cups and put them
    in the bowl") becomes pick m1, place, pick m2, place, ...; a place with a plural target
    ("put all the red blocks in the bowl") becomes the same pairs with the place's
    destination. Each pick keeps the phrase (singular) and is restricted to its member.
    Returns (primitives, whether ``follow`` was consumed). A plural pick with no place
    after it ("take both spoons") becomes one pick per member, like coordinated picks:
    the first executes and the second, with the first still in the gripper, is refused
    (abort / infeasible: one gripper holds one object), so nothing is dropped silently.
    """
    tgt = _singular(query.target)
    if query.action == "place":
        pick = PrimitiveQuery("pick", tgt, constraints=("graspable",), frame_cue=query.frame_cue,
                              unparsed=query.unparsed)
        place = replace(query, target=ObjectPhrase(ref="held"), restrict_referents=None)
        out = []
        for m in members:
            out += [replace(pick, restrict_referents=frozenset({m})), place]
        return tuple(out), False
    pick = replace(query, target=tgt)
    if follow is not None and follow.action == "place" and follow.target.is_held_ref:
        out = []
        for m in members:
            out += [replace(pick, restrict_referents=frozenset({m})), follow]
        return tuple(out), True
    return tuple(replace(pick, restrict_referents=frozenset({m})) for m in members), False


#: what may stand between trailing action clauses and after the last one
_CLAUSE_GLUE = re.compile(r"^(?:[^A-Za-z0-9]|\b(?:and|then|also|please|thanks|thank you|for me|for us|now|too|"
                          r"after that|afterwards|cheers|ok|okay)\b)*$", re.I)
#: the object pronouns of a command clause "<verb> it [up]" ("... and light it", "heat them up")
_CLAUSE_OBJECTS = ("it", "them")
#: what may follow that pronoun in such a clause: particles and time / politeness words
_CLAUSE_TAIL = frozenset(("up", "down", "out", "off", "on", "in", "over", "back", "again", "too", "now", "afterwards",
                          "afterward", "later", "after", "first", "please", "for", "me", "us", "thanks", "a", "bit"))
#: words that cannot be the verb of such a clause: prepositions ("by it", "under it") besides
#: the lexicon's relation words, determiners, stop words and numbers
_NOT_CLAUSE_VERBS = ("about", "after", "before", "beyond", "during", "for", "inside", "outside", "past", "round",
                     "since", "than", "through", "throughout", "till", "until", "unto", "versus", "beneath", "opposite",
                     "facing", "touching", "and", "then", "also", "or", "is", "are", "let")


@lru_cache(maxsize=1)
def _action_words() -> frozenset[str]:
    from .language.lexicon import UNSUPPORTED_VERBS, verb_forms
    return frozenset(f for v in UNSUPPORTED_VERBS for f in verb_forms(v))


@lru_cache(maxsize=1)
def _non_verbs() -> frozenset[str]:
    from .language.lexicon import (DETERMINERS, MOTION_VERBS, NUMBERS, PICK_VERBS, PLACE_VERBS, PRONOUNS, REL_PATTERNS,
                                   STOP_WORDS, WANT_VERBS, verb_forms)
    words = {w for pattern, _ in REL_PATTERNS for w in re.split(r"[\s/+]+", pattern) if w.isalpha()}
    supported = {f for v in PICK_VERBS + PLACE_VERBS + WANT_VERBS + MOTION_VERBS for f in verb_forms(v)}
    return frozenset(words | supported | set(DETERMINERS) | set(NUMBERS) | set(STOP_WORDS) | set(_NOT_CLAUSE_VERBS)
                     | {p for p in PRONOUNS if " " not in p})


def _is_action_clause(words: list[str], *, carried: bool = False) -> bool:
    """An unsupported action asked for as a clause of its own: it opens with a verb of
    ``UNSUPPORTED_VERBS`` ("close the window"), or it is "<verb> it / them" with only
    particles or politeness after ("light it", "heat them up", "charge it for me"): a word
    directly followed by an object pronoun is a verb (no noun, modifier or relation word
    takes "it" as its object; prepositions, relation words and the verbs refguard performs,
    which the parser reads itself, are ruled out by name). A span the parser hung on a
    primitive (``carried``) counts only in the second form: "open end facing up" on a put
    describes how to put it."""
    if not words:
        return False
    if words[0] in _action_words() and not carried:
        return True
    if len(words) < 2 or words[1] not in _CLAUSE_OBJECTS or not all(w in _CLAUSE_TAIL for w in words[2:]):
        return False
    verb = words[0]
    return verb.isalpha() and len(verb) > 1 and verb not in _non_verbs() and not verb.endswith(("ing", "ed"))


def trailing_actions(program: Program) -> tuple[Span, ...]:
    """Top-level unparsed spans that are actions refguard does not perform, asked for after
    every pick / place of the program ("set the jug on the shelf and then close the window",
    "put the pot on the stove and light it"): spans that are :func:`_is_action_clause`, with
    nothing but "and" / "then" / punctuation / politeness after them up to the end of the
    instruction (or the next such span), and carried by no primitive but possibly the last
    (a parser may hang a "<verb> it" clause on the phrase before it). The parser makes an
    instruction whose supported part depends on such a clause an error ("turn on the stove
    and put the pot on it"), so the primitives before these do not depend on them: they do
    not block the program (reported in its notes)."""
    if not program.primitives or not program.unparsed:
        return ()
    last = program.primitives[-1]
    carried = {(u.start, u.end) for p in program.primitives[:-1] for u in p.unparsed}
    on_last = {(u.start, u.end) for u in last.unparsed}
    text = program.instruction or ""
    out: list[Span] = []
    end = len(text)
    for u in sorted(program.unparsed, key=lambda u: u.start, reverse=True):
        words = re.findall(r"[a-z]+(?:'[a-z]+)?", u.text.lower())
        if (u.start, u.end) in carried or not _is_action_clause(words, carried=(u.start, u.end) in on_last) \
                or u.end > end \
                or text[u.start:u.end] != u.text or not _CLAUSE_GLUE.match(text[u.end:end]):
            break
        out.append(u)
        end = u.start
    if any(u.start >= end and (u.start, u.end) not in {(t.start, t.end) for t in out} for u in last.unparsed):
        return ()  # the last primitive carries other words after the clause: not a clause of its own
    return tuple(reversed(out))


def program_queue(program: Program) -> list[PrimitiveQuery]:
    """The primitives to ground, in order: the program's, with the unparsed words that no
    primitive carries added to the first one (words outside every primitive block the
    program before its first motion), except :func:`trailing_actions` (unsupported actions
    asked for after the last pick / place: not done, reported, not blocking; taken off the
    last primitive when the parser hung them on it). Used by :func:`ground_program`, the
    runtime agent and the service sessions."""
    queue = list(program.primitives)
    if queue:
        trailing = {(u.start, u.end) for u in trailing_actions(program)}
        if trailing and any((u.start, u.end) in trailing for u in queue[-1].unparsed):
            queue[-1] = replace(queue[-1], unparsed=tuple(u for u in queue[-1].unparsed
                                                          if (u.start, u.end) not in trailing))
        carried = {(u.start, u.end) for p in queue for u in p.unparsed}
        orphans = tuple(u for u in program.unparsed if (u.start, u.end) not in carried | trailing)
        if orphans:
            queue[0] = replace(queue[0], unparsed=queue[0].unparsed + orphans)
    return queue


def trailing_action_notes(program: Program) -> tuple[str, ...]:
    """The notes a result carries for :func:`trailing_actions`."""
    return tuple(f"not done: '{u.text}' ({u.start}-{u.end}) is an action refguard does not perform; "
                 f"the rest of the instruction does not depend on it" for u in trailing_actions(program))


def ground_program(scene: Scene, program: Program, *, config: GroundingConfig = GroundingConfig(),
                   matcher: Matcher | None = None, on_clarify: ClarifyHook | None = None,
                   max_rounds: int = 3) -> GroundingResult:
    """Ground primitives in order; after an executed pick the object counts as held, after
    an executed place the destination is the one ``{"ref": "destination"}`` names.
    Grounding stops at the first primitive that is not executed. Unparsed words of the
    program that no primitive carries are added to the first primitive (nothing moves
    before they are settled).

    A plural primitive that passes its count check is replaced by :func:`expand_plural`'s
    pairs (its contract is then the first member's pick, with ``plural`` listing every
    member). ``on_clarify`` (optional) is asked at most ``max_rounds`` times per primitive
    when a primitive clarifies (see :data:`ClarifyHook`)."""
    if program.error or not program.primitives:
        return GroundingResult(program.instruction, (), program.error or "no primitives to ground",
                               program.notes)
    out: list[TaskContract] = []
    current = scene
    ctx = GroundingContext(instruction=program.instruction)
    queue = program_queue(program)
    while queue:
        q = queue.pop(0)
        ctx = ctx.ahead(queue)
        c = ground_primitive(current, q, config=config, matcher=matcher, context=ctx)
        rounds = 0
        while c.decision == "clarify" and c.detail != PLURAL_PLACE_DETAIL and on_clarify is not None \
                and rounds < max_rounds:
            rounds += 1
            nxt = on_clarify(c, current, ctx)
            if nxt is None:
                break
            if isinstance(nxt, TaskContract):
                c = nxt
                break
            q = nxt
            c = ground_primitive(current, q, config=config, matcher=matcher, context=ctx)
        c, queue = plural_step(q, c, queue, lambda prim: ground_primitive(
            current, prim, config=config, matcher=matcher, context=ctx))
        out.append(c)
        if not c.executed:
            break
        current = apply_execution(current, c)
        ctx = ctx.after(c)
    return GroundingResult(program.instruction, tuple(out), None, program.notes + trailing_action_notes(program))


def plural_step(q: PrimitiveQuery, c: TaskContract, queue: list,
                reground: Callable[[PrimitiveQuery], TaskContract]) -> tuple[TaskContract, list]:
    """After grounding ``q`` to ``c``: when ``c`` found the members of a plural referent,
    expand ``q`` (and the place that follows it in ``queue``) into one pick/place pair per
    member and return the contract to report with the queue that remains. A plural place
    restarts at the first member's pick, grounded by ``reground``. Otherwise ``(c, queue)``."""
    if not (c.plural and q.target.is_plural and (c.executed or c.detail == PLURAL_PLACE_DETAIL)):
        return c, queue
    from .limits import MAX_PLURAL_MEMBERS
    if len(c.plural) > MAX_PLURAL_MEMBERS:  # bounded cost (H1, issue 12): 2 primitives per member
        return replace(c, decision=DecisionCode.ABORT, reason=ReasonCode.TOO_MANY_REFERENTS, target=None,
                       referent=None, question=None, options=(), plural=(),
                       detail=f"{q.target.describe()}: {len(c.plural)} objects, more than the limit of "
                              f"{MAX_PLURAL_MEMBERS} one instruction acts on (MAX_PLURAL_MEMBERS); "
                              f"name fewer"), []
    follow = queue[0] if queue else None
    prims, used = expand_plural(q, c.plural, follow)
    rest = queue[1:] if used else queue
    queue = list(prims[1:]) + list(rest)
    if not c.executed:  # a plural place: the pairs start with the first member's pick
        c = reground(prims[0])
    return replace(c, plural=tuple(next(iter(x.restrict_referents)) for x in prims
                                   if x.action == "pick" and x.restrict_referents)), queue


def ground(scene: Scene, instruction: str, *, config: GroundingConfig = GroundingConfig(),
           parser: str = "offline", matcher: Matcher | None = None) -> GroundingResult:
    """Parse ``instruction`` and ground it against ``scene``."""
    from .language import parse
    try:
        program = parse(instruction, parser=parser)
    except QueryError as e:
        return GroundingResult(instruction, (), str(e))
    return ground_program(scene, program, config=config, matcher=matcher)

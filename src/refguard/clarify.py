"""Clarification answers become constraints on the same primitive (paper Section II-E).

The user's parsed reply is turned into a refined :class:`PrimitiveQuery`; the primitive is
then re-grounded, and the rows inconsistent with the answer are gone from the new table.
"""

from __future__ import annotations

import re
from dataclasses import replace

import numpy as np

from .contract import OTHER_UNCONTRASTED, Option, TaskContract, question_frame
from .frames import ROBOT
from .graph import SceneGraph
from .relations import anchor_free
from .language.query import (SUPERLATIVE, AnchorFreeAnswer, Answer, AttributeAnswer, ExcludeAnswer, FrameAnswer,
                             ObjectPhrase, OptionAnswer, PrimitiveQuery, RejectAnswer, RelationAnswer,
                             UnclearAnswer)


_YES = frozenset({"yes", "yeah", "yep", "yup", "sure", "correct", "right", "exactly", "ok", "okay",
                  "affirmative", "indeed", "that's right", "that is right", "yes please", "uh huh", "mhm",
                  "mm hmm", "absolutely", "definitely", "of course", "go ahead", "ya", "yea"})
#: a reply that points at the one offered option without a yes ("that one", "that's the one")
_THAT_ONE = frozenset({"that one", "this one", "that's the one", "that is the one", "the one", "that's it",
                       "that is it", "that's right", "that is right", "it is", "that's correct", "that is correct",
                       "that one please", "you got it"})
#: words that may follow either without changing it ("yes please", "that one, thanks")
_YES_TAIL = frozenset({"please", "thanks", "thank you", "thx", "ta", "cheers", "yes"})


def _is_yes(text: str) -> bool:
    """A reply that accepts the one option a question offered: a yes word ("yes", "yup",
    "uh huh"), a pointer at it ("that one", "that's the one"), or a yes word then a pointer
    ("yeah, that one"), with politeness after; anything else ("yes but the other") is not."""
    t = re.sub(r"[^a-z' ]+", " ", text.strip().lower().replace("\u2019", "'"))
    t = " ".join(t.split())
    for tail in sorted(_YES_TAIL, key=len, reverse=True):
        if t.endswith(" " + tail) and t != tail:
            t = t[: -len(tail) - 1]
    if t in _YES or t in _THAT_ONE:
        return True
    for y in sorted(_YES, key=len, reverse=True):
        if t.startswith(y + " ") and t[len(y) + 1:] in _THAT_ONE | _YES:
            return True
    return False


class Rejected(Exception):
    """The user rejected every option ("neither"): the primitive is aborted."""


class Unclear(Exception):
    """Nothing usable could be read from the reply."""


def _restrict_to_option(q: PrimitiveQuery, opt: Option, scene=None) -> PrimitiveQuery:
    """The query narrowed to one option: a frame, an object (a nearest-fit option also
    replaces the phrase by the object's own label), or an attribute value."""
    if opt.kind == "frame":
        return replace(q, restrict_frames=frozenset({opt.value}), frame_conflict=())
    if opt.attribute is not None:
        key, value = opt.attribute
        return _with_phrase(q, opt, lambda ph: ph.with_attribute(key, value))
    if opt.relax and scene is not None and _has(scene, opt.value):
        label = scene.get(opt.value).category
        q = _with_phrase(q, opt, lambda ph: ObjectPhrase(label, count=ph.count))
    return _restrict_ids(q, opt, frozenset({opt.value}))


def _has(scene, oid: str) -> bool:
    return any(o.id == oid for o in scene.objects)


def _with_phrase(q: PrimitiveQuery, opt: Option, fn) -> PrimitiveQuery:
    """Apply ``fn`` to the phrase an option is about (the target, or anchor ``anchor_index``)."""
    if opt.kind == "target" and not (q.action == "place" and q.target.is_held_ref):
        return replace(q, target=fn(q.target))
    k = int(opt.anchor_index or 0)
    if not 0 <= k < len(q.anchors):
        return q
    anchors = list(q.anchors)
    anchors[k] = replace(anchors[k], phrase=fn(anchors[k].phrase))
    return replace(q, anchors=tuple(anchors))


def _restrict_ids(q: PrimitiveQuery, opt: Option, ids: frozenset[str]) -> PrimitiveQuery:
    """Allowed objects of the variable ``opt`` is about; a plural phrase narrowed to one
    object by the user becomes that object (singular)."""
    if opt.kind == "target" or (q.action == "place" and opt.anchor_index == 0):
        if opt.kind == "target" and q.target.is_plural and len(ids) == 1:
            q = replace(q, target=replace(q.target, count=None))
        return replace(q, restrict_referents=ids)
    ra = dict(q.restrict_anchors)
    ra[int(opt.anchor_index or 0)] = ids
    return replace(q, restrict_anchors=tuple(sorted(ra.items())))


def _exclude_options(q: PrimitiveQuery, opts: tuple[Option, ...], drop: set[int]) -> PrimitiveQuery:
    """"not that one": keep every offered option but the dropped ones."""
    keep = [o for k, o in enumerate(opts) if k not in drop]
    if not keep:
        raise Rejected("the user rejected every option")
    if keep[0].kind == "frame":
        return replace(q, restrict_frames=frozenset(o.value for o in keep), frame_conflict=())
    if len(keep) == 1:
        return _restrict_to_option(q, keep[0])
    if any(o.attribute is not None for o in keep):
        # "not red": an exclude entry per dropped colour
        def add(ph):
            extra = tuple(ObjectPhrase(None, (opts[k].attribute,)) for k in sorted(drop)
                          if opts[k].attribute is not None)
            return replace(ph, exclude=ph.exclude + extra)
        return _with_phrase(q, keep[0], add)
    return _restrict_ids(q, keep[0], frozenset(o.value for o in keep))


def _frame_for_cue(cue: str, scene) -> str:
    if cue == "user":
        return scene.human_view_frame() or ROBOT
    if cue == "camera":
        return scene.default_camera_frame() or ROBOT
    return ROBOT


_EXTREME_AXIS = {"leftmost": (0, -1.0), "rightmost": (0, 1.0), "frontmost": (1, -1.0), "backmost": (1, 1.0)}


def _answer_frame(contract: TaskContract, answer_cue: str, scene) -> str:
    """The frame a spatial reply is read in: its own cue, else the frame the question
    described positions in (which follows the primitive's cue), else the robot's."""
    if answer_cue != "unspecified":
        return _frame_for_cue(answer_cue, scene)
    t = contract.table
    if t is not None and t.valid:
        return question_frame(t)
    q = contract.query
    return _frame_for_cue(q.frame_cue if q is not None else "unspecified", scene)


def _spatial_option(contract: TaskContract, answer: AnchorFreeAnswer, scene) -> int:
    """Index of the option an anchor-free reply ("the one on the left", "the second from
    the right", "the middle one") selects among the options' objects."""
    opts = contract.options
    frame = _answer_frame(contract, answer.frame_cue, scene)
    g = SceneGraph(scene)
    pos = [k for k, o in enumerate(opts) if o.value in g.index]
    idx = [g.index[opts[k].value] for k in pos]
    if len(idx) < 2:
        raise Unclear("no options to choose from")
    P = g.positions_in(frame)[idx]
    rank = max(int(getattr(answer, "rank", 1) or 1), 1)
    if answer.relation in _EXTREME_AXIS:
        axis, sign = _EXTREME_AXIS[answer.relation]
        order = np.argsort(-sign * P[:, axis], kind="stable")
        if rank > len(order):
            raise Unclear(f"there are only {len(order)} options")
        k = int(order[rank - 1])
    elif answer.relation == "middle":  # along the axis the options spread along most
        ax = 0 if np.ptp(P[:, 0]) >= np.ptp(P[:, 1]) else 1
        k = int(np.argmin(np.abs(P[:, ax] - np.median(P[:, ax]))))
    elif answer.relation == "center":  # the same reference point as relations.anchor_free
        lp = anchor_free(g, "center", np.array(idx), [frame])
        k = int(np.argmax(lp[0]))
    else:
        raise Unclear(f"'{answer.relation}' does not pick one of the options")
    return pos[k]


def apply_answer(contract: TaskContract, answer: Answer, scene) -> PrimitiveQuery:
    """Refine the contract's query with the user's answer.

    Raises :class:`Rejected` for "neither"/"none" (and "not that one" to a question with a
    single option) and :class:`Unclear` when the reply says nothing usable.
    Option-relative answers ("the left one", "the second one", "not that one") are resolved
    against the options the question named, spatial ones in the frame the question used.

    An answer to an ``unparsed-words`` question settles the words the parser did not
    understand (the user has been told and has chosen): the refined query has no
    ``unparsed`` spans. A frame answer settles a ``frame_conflict``. An answer to the
    question of an "other" phrase with nothing to contrast (``OTHER_UNCONTRASTED`` in the
    detail) settles the phrase: the refined query marks no phrase ``other``.
    """
    q = contract.query
    if q is None:
        raise Unclear("the contract has no query to refine")
    out = _apply(contract, answer, scene)
    if contract.reason == "unparsed-words":
        out = replace(out, unparsed=())
    if OTHER_UNCONTRASTED in contract.detail:  # the answer supplied what "other" lacked
        out = replace(out, target=replace(out.target, other=False),
                      anchors=tuple(replace(a, phrase=replace(a.phrase, other=False)) for a in out.anchors))
    return out


def _apply(contract: TaskContract, answer: Answer, scene) -> PrimitiveQuery:
    q = contract.query
    assert q is not None
    opts = contract.options
    asked_kind = opts[0].kind if opts else "target"
    if isinstance(answer, RejectAnswer):
        raise Rejected("the user rejected the options")
    if isinstance(answer, UnclearAnswer):
        # a plain "yes" to a question that offered a single option takes that option
        if len(opts) == 1 and _is_yes(answer.text):
            return _restrict_to_option(q, opts[0], scene)
        raise Unclear(answer.reason)
    if isinstance(answer, ExcludeAnswer):
        return _apply_exclude(contract, answer, scene)
    if isinstance(answer, OptionAnswer):
        if not 0 <= answer.index < len(opts):
            raise Unclear(f"there were {len(opts)} options, not {answer.index + 1}")
        return _restrict_to_option(q, opts[answer.index], scene)
    if isinstance(answer, FrameAnswer):
        if answer.frame_cue == "unspecified":
            raise Unclear("no frame in the reply")
        return replace(q, frame_cue=answer.frame_cue, restrict_frames=None, frame_conflict=())
    if isinstance(answer, AttributeAnswer) and answer.key == "category":
        # "the mug": a new head noun for the phrase the question was about
        def recat(ph):
            return replace(ph, category=answer.value)
        if asked_kind == "anchor" and opts and opts[0].anchor_index is not None:
            k = opts[0].anchor_index
            anchors = list(q.anchors)
            anchors[k] = replace(anchors[k], phrase=recat(anchors[k].phrase))
            return replace(q, anchors=tuple(anchors))
        if q.action == "place" and (q.target.is_held_ref or asked_kind != "target"):
            anchors = list(q.anchors)
            anchors[0] = replace(anchors[0], phrase=recat(anchors[0].phrase))
            return replace(q, anchors=tuple(anchors))
        return replace(q, target=recat(q.target))
    if isinstance(answer, AttributeAnswer):
        if asked_kind == "anchor" and opts[0].anchor_index is not None:
            k = opts[0].anchor_index
            anchors = list(q.anchors)
            anchors[k] = replace(anchors[k], phrase=anchors[k].phrase.with_attribute(answer.key, answer.value))
            return replace(q, anchors=tuple(anchors))
        if q.action == "place" and not q.target.is_held_ref and asked_kind == "target":
            return replace(q, target=q.target.with_attribute(answer.key, answer.value))
        if q.action == "place":
            anchors = list(q.anchors)
            anchors[0] = replace(anchors[0], phrase=anchors[0].phrase.with_attribute(answer.key, answer.value))
            return replace(q, anchors=tuple(anchors))
        return replace(q, target=q.target.with_attribute(answer.key, answer.value))
    if isinstance(answer, RelationAnswer):
        a = answer.anchor
        if asked_kind == "anchor" and opts and opts[0].anchor_index is not None:
            a = replace(a, relates=int(opts[0].anchor_index))
        elif q.action == "place":
            a = replace(a, relates=0)
        else:
            a = replace(a, relates="target")
        cue = answer.frame_cue if answer.frame_cue != "unspecified" else q.frame_cue
        return replace(q, anchors=q.anchors + (a,), frame_cue=cue)
    if isinstance(answer, AnchorFreeAnswer):
        if asked_kind == "frame":
            raise Unclear("the question was about the point of view")
        return _restrict_to_option(q, opts[_spatial_option(contract, answer, scene)], scene)
    raise Unclear(f"unsupported answer {type(answer).__name__}")


def _apply_exclude(contract: TaskContract, answer: ExcludeAnswer, scene) -> PrimitiveQuery:
    """"not that one" / "the other one" (no inner answer): with one option offered, a
    rejection; with several, every option but the first the question proposed. "not the
    second one", "not the one on the left": every option but that one. "not the red one":
    an exclude entry on the phrase asked about. "not the one near the plate": a negated
    anchor."""
    q = contract.query
    assert q is not None
    opts = contract.options
    inner = answer.inner
    if inner is None:
        if len(opts) <= 1:
            raise Rejected("the user turned down the only option")
        return _exclude_options(q, opts, {0})
    if isinstance(inner, OptionAnswer):
        if not 0 <= inner.index < len(opts):
            raise Unclear(f"there were {len(opts)} options, not {inner.index + 1}")
        return _exclude_options(q, opts, {inner.index})
    if isinstance(inner, AnchorFreeAnswer):
        if not opts or opts[0].kind == "frame":
            raise Unclear("the question was about the point of view")
        return _exclude_options(q, opts, {_spatial_option(contract, inner, scene)})
    if isinstance(inner, AttributeAnswer) and inner.key != "category":
        drop = {k for k, o in enumerate(opts) if o.attribute == (inner.key, inner.value)}
        if drop:
            return _exclude_options(q, opts, drop)
        entry = ObjectPhrase(None, ((inner.key, inner.value),))
        probe = opts[0] if opts else Option("target", "", "")
        return _with_phrase(q, probe, lambda ph: replace(ph, exclude=ph.exclude + (entry,)))
    if isinstance(inner, AttributeAnswer):  # "not the mug"
        entry = ObjectPhrase(inner.value)
        probe = opts[0] if opts else Option("target", "", "")
        return _with_phrase(q, probe, lambda ph: replace(ph, exclude=ph.exclude + (entry,)))
    if isinstance(inner, RelationAnswer):
        a = inner.anchor
        if a.relation in SUPERLATIVE:
            raise Unclear(f"'not {a.relation.replace('_', ' ')}' is not supported; name the one you mean")
        neg = _apply(contract, replace(inner, anchor=replace(a, negated=True)), scene)
        return neg
    raise Unclear(f"unsupported answer inside 'not': {type(inner).__name__}")

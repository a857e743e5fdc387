"""Clarification answers become constraints on the same primitive (paper Section II-E).

The user's parsed reply is turned into a refined :class:`PrimitiveQuery`; the primitive is
then re-grounded, and the rows inconsistent with the answer are gone from the new table.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .contract import Option, TaskContract
from .frames import ROBOT
from .graph import SceneGraph
from .relations import anchor_free
from .language.query import (AnchorFreeAnswer, Answer, AttributeAnswer, FrameAnswer,
                             OptionAnswer, PrimitiveQuery, RejectAnswer, RelationAnswer, UnclearAnswer)


_YES = frozenset({"yes", "yeah", "yep", "yup", "sure", "correct", "right", "exactly", "ok", "okay",
                  "affirmative", "indeed", "that's right", "that is right", "yes please"})


def _is_yes(text: str) -> bool:
    t = text.strip().lower().rstrip(".!")
    return t in _YES or t.split(",")[0].strip() in _YES


class Rejected(Exception):
    """The user rejected every option ("neither"): the primitive is aborted."""


class Unclear(Exception):
    """Nothing usable could be read from the reply."""


def _restrict_to_option(q: PrimitiveQuery, opt: Option) -> PrimitiveQuery:
    if opt.kind == "frame":
        return replace(q, restrict_frames=frozenset({opt.value}))
    if opt.kind == "target" or (q.action == "place" and opt.anchor_index == 0):
        return replace(q, restrict_referents=frozenset({opt.value}))
    ra = dict(q.restrict_anchors)
    ra[int(opt.anchor_index or 0)] = frozenset({opt.value})
    return replace(q, restrict_anchors=tuple(sorted(ra.items())))


def _frame_for_cue(cue: str, scene) -> str:
    if cue == "user":
        return scene.human_view_frame() or ROBOT
    if cue == "camera":
        return scene.default_camera_frame() or ROBOT
    return ROBOT


_EXTREME_AXIS = {"leftmost": (0, -1.0), "rightmost": (0, 1.0), "frontmost": (1, -1.0), "backmost": (1, 1.0)}


def apply_answer(contract: TaskContract, answer: Answer, scene) -> PrimitiveQuery:
    """Refine the contract's query with the user's answer.

    Raises :class:`Rejected` for "neither"/"none" and :class:`Unclear` when the reply says
    nothing usable. Option-relative answers ("the left one", "the second one") are resolved
    against the options the question named.
    """
    q = contract.query
    if q is None:
        raise Unclear("the contract has no query to refine")
    opts = contract.options
    asked_kind = opts[0].kind if opts else "target"
    if isinstance(answer, RejectAnswer):
        raise Rejected("the user rejected the options")
    if isinstance(answer, UnclearAnswer):
        # a plain "yes" to a question that offered a single option takes that option
        if len(opts) == 1 and _is_yes(answer.text):
            return _restrict_to_option(q, opts[0])
        raise Unclear(answer.reason)
    if isinstance(answer, OptionAnswer):
        if not 0 <= answer.index < len(opts):
            raise Unclear(f"there were {len(opts)} options, not {answer.index + 1}")
        return _restrict_to_option(q, opts[answer.index])
    if isinstance(answer, FrameAnswer):
        if answer.frame_cue == "unspecified":
            raise Unclear("no frame in the reply")
        return replace(q, frame_cue=answer.frame_cue, restrict_frames=None)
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
        frame = _frame_for_cue(answer.frame_cue, scene)
        g = SceneGraph(scene)
        idx = [g.index[o.value] for o in opts if o.value in g.index]
        if len(idx) < 2:
            raise Unclear("no options to choose from")
        P = g.positions_in(frame)[idx]
        if answer.relation in _EXTREME_AXIS:
            axis, sign = _EXTREME_AXIS[answer.relation]
            k = int(np.argmax(sign * P[:, axis]))
        elif answer.relation == "middle":
            k = int(np.argmin(np.abs(P[:, 0] - np.median(P[:, 0]))))
        else:  # center: the same reference point as relations.anchor_free
            lp = anchor_free(g, "center", np.array(idx), [frame])
            k = int(np.argmax(lp[0]))
        return _restrict_to_option(q, opts[k])
    raise Unclear(f"unsupported answer {type(answer).__name__}")

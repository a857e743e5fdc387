"""The core's vocabularies as enums: what a contract decides and why.

Both are ``StrEnum``: a member *is* its JSON string (``DecisionCode.EXECUTE == "execute"``,
``json.dumps`` writes ``"execute"``, ``f"{code}"`` is ``execute``), so contracts, records
and goldens read exactly as before while the code names every value once. The runtime and
evaluation vocabularies live beside their types: failure codes
(:class:`refguard.runtime.motion.FailureCode`), methods
(:class:`refguard.runtime.methods.Method`) and engines (:class:`refguard.eval.agent_runner.Engine`).
"""

from __future__ import annotations

from enum import StrEnum


class DecisionCode(StrEnum):
    """The four decisions of the policy (``TaskContract.decision``)."""

    EXECUTE = "execute"
    CLARIFY = "clarify"
    REOBSERVE = "reobserve"
    ABORT = "abort"


class ReasonCode(StrEnum):
    """Why a contract decided what it did (``TaskContract.reason``).

    confident-target: execute. target- / anchor- / frame-ambiguous: the belief splits over
    targets, anchors or frames. perception-weak / scene-stale: evidence too weak or from
    memory. missing-target / missing-anchor: nothing (or only a look-alike) fits a phrase.
    infeasible: no valid row, or no feasible motion. frame-unavailable: the frame the query
    needs (the user's) is not known. user-rejected: the user declined. unparsed-words: the
    instruction carries words the program does not represent. table-too-large: the joint
    table would pass its row cap. too-many-referents: a plural ("all the apples") names more
    objects than one instruction acts on (``refguard.limits.MAX_PLURAL_MEMBERS``).
    """

    CONFIDENT_TARGET = "confident-target"
    TARGET_AMBIGUOUS = "target-ambiguous"
    ANCHOR_AMBIGUOUS = "anchor-ambiguous"
    FRAME_AMBIGUOUS = "frame-ambiguous"
    PERCEPTION_WEAK = "perception-weak"
    SCENE_STALE = "scene-stale"
    MISSING_TARGET = "missing-target"
    MISSING_ANCHOR = "missing-anchor"
    INFEASIBLE = "infeasible"
    FRAME_UNAVAILABLE = "frame-unavailable"
    USER_REJECTED = "user-rejected"
    UNPARSED_WORDS = "unparsed-words"
    TABLE_TOO_LARGE = "table-too-large"
    TOO_MANY_REFERENTS = "too-many-referents"


#: The decisions as strings, in policy order.
DECISIONS: tuple[str, ...] = tuple(d.value for d in DecisionCode)
#: The reason codes as strings.
REASONS: tuple[str, ...] = tuple(r.value for r in ReasonCode)

"""Primitive queries: the symbolic program the parser produces and the grounder consumes.

Q_l = (alpha, q_t, {(q_a^k, r^k)}, R^0, c_F, C_act) in the paper's notation; the JSON form
is fixed by ``interfaces.md`` section 3.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..errors import QueryError

ACTIONS = ("pick", "place")

#: Relations between a phrase and an anchor.
TOPOLOGICAL = ("near", "next_to", "closest_to", "farthest_from", "on", "in", "under", "between")
DIRECTIONAL = ("left_of", "right_of", "in_front_of", "behind")
RELATIONS = TOPOLOGICAL + DIRECTIONAL
SUPERLATIVE = ("closest_to", "farthest_from")

#: Anchor-free constraints.
ANCHOR_FREE_DIRECTIONAL = ("leftmost", "rightmost", "frontmost", "backmost", "middle")
ANCHOR_FREE = ANCHOR_FREE_DIRECTIONAL + ("center",)

FRAME_CUES = ("robot", "user", "camera", "unspecified")
CONSTRAINTS = ("graspable", "support", "containment", "placeable")


@dataclass(frozen=True)
class ObjectPhrase:
    """A noun phrase: head category and attributes, or a reference to the held object."""

    category: str | None = None
    attributes: tuple[tuple[str, str], ...] = ()
    ref: str | None = None  # "held" for a pronoun

    @property
    def is_held_ref(self) -> bool:
        return self.ref == "held"

    def attr(self, key: str) -> str | None:
        return dict(self.attributes).get(key)

    def with_attribute(self, key: str, value: str) -> "ObjectPhrase":
        d = dict(self.attributes)
        d[key] = value
        return ObjectPhrase(self.category, tuple(sorted(d.items())), self.ref)

    def describe(self) -> str:
        if self.is_held_ref:
            return "it"
        words = [v for k, v in self.attributes if k in ("color", "size", "material")]
        return " ".join(words + [self.category or "object"])

    def to_json(self) -> dict[str, Any]:
        if self.ref is not None:
            return {"ref": self.ref}
        return {"category": self.category, "attributes": dict(self.attributes)}

    @staticmethod
    def from_json(d: Any, where: str) -> "ObjectPhrase":
        if not isinstance(d, dict):
            raise QueryError(where, "expected an object")
        if "ref" in d:
            if d["ref"] != "held":
                raise QueryError(f"{where}.ref", f"only \"held\" is supported, got {d['ref']!r}")
            return ObjectPhrase(ref="held")
        cat = d.get("category")
        if not isinstance(cat, str) or not cat.strip():
            raise QueryError(f"{where}.category", "expected a non-empty string")
        attrs = d.get("attributes") or {}
        if not isinstance(attrs, dict):
            raise QueryError(f"{where}.attributes", "expected an object")
        return ObjectPhrase(cat.strip().lower(),
                            tuple(sorted((str(k).lower(), str(v).lower()) for k, v in attrs.items()
                                         if v is not None)))


@dataclass(frozen=True)
class AnchorPhrase:
    """An anchor phrase with its relation. ``relates`` is ``"target"`` or the index of the
    anchor it qualifies (``"the bowl near the cup"``: the cup relates to anchor 0)."""

    phrase: ObjectPhrase
    relation: str
    relates: str | int = "target"

    def to_json(self) -> dict[str, Any]:
        d = self.phrase.to_json()
        d["relation"] = self.relation
        d["relates"] = self.relates
        return d


@dataclass(frozen=True)
class PrimitiveQuery:
    action: str
    target: ObjectPhrase
    anchors: tuple[AnchorPhrase, ...] = ()
    anchor_free: tuple[str, ...] = ()
    frame_cue: str = "unspecified"
    constraints: tuple[str, ...] = ()
    #: Restrictions added by clarification answers (not part of the parse JSON): allowed
    #: referent ids, allowed frames, allowed anchor ids per anchor index.
    restrict_referents: frozenset[str] | None = None
    restrict_frames: frozenset[str] | None = None
    restrict_anchors: tuple[tuple[int, frozenset[str]], ...] = ()
    #: Frame in which anchor-free constraints added by a clarification answer are read.
    answer_frame: str | None = None

    def __post_init__(self):
        if self.action not in ACTIONS:
            raise QueryError("action", f"must be one of {', '.join(ACTIONS)}, got {self.action!r}")
        if self.frame_cue not in FRAME_CUES:
            raise QueryError("frame_cue", f"must be one of {', '.join(FRAME_CUES)}, got {self.frame_cue!r}")
        for k, a in enumerate(self.anchors):
            if a.relation not in RELATIONS:
                raise QueryError(f"anchors[{k}].relation", f"unknown relation {a.relation!r}")
            if a.relates != "target":
                if not isinstance(a.relates, int) or isinstance(a.relates, bool) or not 0 <= a.relates < k:
                    raise QueryError(f"anchors[{k}].relates",
                                     f"must be \"target\" or the index of an earlier anchor, got {a.relates!r}")
            if a.phrase.is_held_ref:
                raise QueryError(f"anchors[{k}]", "an anchor cannot be the held object")
        for k, r in enumerate(self.anchor_free):
            if r not in ANCHOR_FREE:
                raise QueryError(f"anchor_free[{k}].relation", f"unknown anchor-free relation {r!r}")
        between = [a for a in self.anchors if a.relation == "between"]
        if between and len(between) != 2:
            raise QueryError("anchors", "'between' needs exactly two anchors")
        if self.action == "place" and not self.anchors:
            raise QueryError("anchors", "a place primitive needs a destination anchor")

    @property
    def needs_frame(self) -> bool:
        """True when some relation is read in a reference frame."""
        return (any(a.relation in DIRECTIONAL for a in self.anchors)
                or any(r in ANCHOR_FREE_DIRECTIONAL for r in self.anchor_free))

    def to_json(self) -> dict[str, Any]:
        return {
            "action": self.action,
            "target": self.target.to_json(),
            "anchors": [a.to_json() for a in self.anchors],
            "anchor_free": [{"relation": r} for r in self.anchor_free],
            "frame_cue": self.frame_cue,
            "constraints": list(self.constraints),
        }

    @staticmethod
    def from_json(d: Any, where: str = "primitive") -> "PrimitiveQuery":
        if not isinstance(d, dict):
            raise QueryError(where, "expected an object")
        target = ObjectPhrase.from_json(d.get("target"), f"{where}.target")
        anchors = []
        for k, a in enumerate(d.get("anchors") or []):
            if not isinstance(a, dict):
                raise QueryError(f"{where}.anchors[{k}]", "expected an object")
            anchors.append(AnchorPhrase(ObjectPhrase.from_json(a, f"{where}.anchors[{k}]"),
                                        str(a.get("relation")), a.get("relates", "target")))
        af = []
        for k, a in enumerate(d.get("anchor_free") or []):
            r = a.get("relation") if isinstance(a, dict) else a
            af.append(str(r))
        try:
            return PrimitiveQuery(action=str(d.get("action")), target=target, anchors=tuple(anchors),
                                  anchor_free=tuple(af), frame_cue=str(d.get("frame_cue", "unspecified")),
                                  constraints=tuple(str(c) for c in d.get("constraints") or ()))
        except QueryError as e:
            raise QueryError(f"{where}.{e.field}", e.reason) from None


@dataclass(frozen=True)
class Program:
    """An instruction parsed into ordered primitives, or an error saying what was missing."""

    instruction: str
    primitives: tuple[PrimitiveQuery, ...] = ()
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None and bool(self.primitives)

    def to_json(self) -> dict[str, Any]:
        return {"instruction": self.instruction,
                "primitives": [p.to_json() for p in self.primitives],
                "error": self.error}

    @staticmethod
    def from_json(d: Any) -> "Program":
        if not isinstance(d, dict):
            raise QueryError("program", "expected an object")
        prims = tuple(PrimitiveQuery.from_json(p, f"primitives[{i}]")
                      for i, p in enumerate(d.get("primitives") or []))
        return Program(str(d.get("instruction", "")), prims, d.get("error"))


# ----------------------------------------------------------------------------------------
# Clarification answers (parsed user replies)
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Answer:
    """Base class of a parsed clarification reply."""


@dataclass(frozen=True)
class FrameAnswer(Answer):
    """"from my view" -> frame cue ``user``; "from the robot's side" -> ``robot``."""

    frame_cue: str


@dataclass(frozen=True)
class AttributeAnswer(Answer):
    """"the red one" -> attribute (color, red)."""

    key: str
    value: str


@dataclass(frozen=True)
class RelationAnswer(Answer):
    """"the one near the plate" -> an extra anchor on the referent."""

    anchor: AnchorPhrase
    frame_cue: str = "unspecified"


@dataclass(frozen=True)
class AnchorFreeAnswer(Answer):
    """"the left one" -> anchor-free ``leftmost`` among the competing options."""

    relation: str
    frame_cue: str = "unspecified"


@dataclass(frozen=True)
class OptionAnswer(Answer):
    """"the first one" -> option index (0-based) of those named in the question."""

    index: int


@dataclass(frozen=True)
class RejectAnswer(Answer):
    """"neither" / "none" / "never mind": abort the primitive."""


@dataclass(frozen=True)
class UnclearAnswer(Answer):
    """A reply from which nothing could be read."""

    text: str = ""
    reason: str = field(default="could not understand the reply")

"""Primitive queries: the symbolic program the parser produces and the grounder consumes.

Q_l = (alpha, q_t, {(q_a^k, r^k)}, R^0, c_F, C_act) in the paper's notation; the JSON form
is fixed by ``interfaces.md`` section 3.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from ..errors import QueryError

ACTIONS = ("pick", "place")

#: Relations between a phrase and an anchor.
TOPOLOGICAL = ("near", "next_to", "closest_to", "farthest_from", "on", "in", "under", "between")
DIRECTIONAL = ("left_of", "right_of", "in_front_of", "behind")
#: Size comparatives against an anchor ("the bowl that is bigger than the plate"); frame-free.
COMPARATIVE = ("larger_than", "smaller_than", "taller_than", "shorter_than")
RELATIONS = TOPOLOGICAL + DIRECTIONAL + COMPARATIVE
#: Relations that rank the phrase's candidates against each other (they take a ``rank``).
SUPERLATIVE = ("closest_to", "farthest_from")

#: Anchor-free constraints. The directional ones are read in a reference frame; a ``rank``
#: k on one of them is "the k-th from that end" (``leftmost`` rank 2 = "second from the left").
ANCHOR_FREE_DIRECTIONAL = ("leftmost", "rightmost", "frontmost", "backmost", "middle")
#: Size superlatives over the phrase's candidates ("the bigger of the two bowls"): frame-free.
ANCHOR_FREE_SIZE = ("largest", "smallest", "tallest", "shortest")
#: Ranks along an end the speaker did not name ("the first cup", "the last bowl"): the end
#: (left, right, front, back) is latent like the frame; ``first`` rank k from the start of a
#: row, ``last`` rank k from its end.
ANCHOR_FREE_UNANCHORED = ("first", "last")
ANCHOR_FREE = ANCHOR_FREE_DIRECTIONAL + ("center",) + ANCHOR_FREE_SIZE + ANCHOR_FREE_UNANCHORED
#: Relations that accept a rank.
RANKED = SUPERLATIVE + ("leftmost", "rightmost", "frontmost", "backmost") + ANCHOR_FREE_SIZE \
    + ANCHOR_FREE_UNANCHORED

#: Table regions, as a source ("from the table center") or a destination ("on the left side
#: of the table"). All but ``center`` are read in a reference frame.
REGIONS = ("center", "left", "right", "front", "back", "front_left", "front_right", "back_left", "back_right")
#: ``ref`` values: ``held`` = the object in the gripper ("it", "the grasped object");
#: ``destination`` = the destination of the previous place primitive ("... to its right").
REFS = ("held", "destination")

FRAME_CUES = ("robot", "user", "camera", "unspecified")
CONSTRAINTS = ("graspable", "support", "containment", "placeable")


@dataclass(frozen=True)
class Span:
    """A stretch of the instruction: ``text`` = ``instruction[start:end]`` (character offsets)."""

    text: str
    start: int
    end: int

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "start": self.start, "end": self.end}

    @staticmethod
    def from_json(d: Any, where: str) -> "Span":
        if not isinstance(d, dict):
            raise QueryError(where, "expected an object with text, start and end")
        text, start, end = d.get("text"), d.get("start"), d.get("end")
        if not isinstance(text, str):
            raise QueryError(f"{where}.text", "expected a string")
        for name, v in (("start", start), ("end", end)):
            if not isinstance(v, int) or isinstance(v, bool) or v < 0:
                raise QueryError(f"{where}.{name}", "expected a non-negative integer")
        assert isinstance(start, int) and isinstance(end, int)  # checked just above
        if end < start:
            raise QueryError(f"{where}.end", f"must not be before start ({start}), got {end}")
        return Span(text, start, end)


def _spans_from_json(d: Any, where: str) -> tuple[Span, ...]:
    if d is None:
        return ()
    if not isinstance(d, list):
        raise QueryError(where, "expected a list of spans")
    return tuple(Span.from_json(x, f"{where}[{i}]") for i, x in enumerate(d))


def _attrs_from_json(attrs: Any, where: str) -> tuple[tuple[str, str], ...]:
    attrs = attrs or {}
    if not isinstance(attrs, dict):
        raise QueryError(where, "expected an object")
    return tuple(sorted((str(k).lower(), str(v).lower()) for k, v in attrs.items() if v is not None))


@dataclass(frozen=True)
class ObjectPhrase:
    """A referring noun phrase.

    ``category`` is the noun phrase as said, lower case with a singular head and without
    determiners, colour / size / material words, ordinals or relations: "alphabet soup",
    "cream cheese box", "pepper shaker", "bell pepper". Modifiers that are part of a name
    stay in it ("pepper shaker" is not a pepper). ``attributes`` holds the colour, size and
    material words (``{"color": "red"}``).

    Optional constructs (absent from the JSON when unset):

    - ``ref``: ``held`` ("it", "the grasped object") or ``destination`` (the previous
      place primitive's destination: "... and the pudding to its right").
    - ``exclude``: descriptions the referent must *not* fit ("the cup, not the red one":
      ``[{"attributes": {"color": "red"}}]``; "any fruit except the lemon":
      ``[{"category": "lemon"}]``). Each entry is an ObjectPhrase whose category may be None.
    - ``other``: "the other cup": not the object an earlier primitive of the same program
      (or the option just rejected) referred to.
    - ``part`` / ``part_of``: an object part the scene declares ("the top drawer of the
      wooden cabinet": category ``drawer``, part ``top drawer``, part_of the cabinet phrase).
    - ``region``: a table region (category ``table``): "the table center" -> ``center``.
    - ``count``: a plural referent, an int >= 2 ("both moka pots", "the two bowls") or
      ``"all"`` ("all the red blocks"); the scene must hold exactly that many, else clarify.
    """

    category: str | None = None
    attributes: tuple[tuple[str, str], ...] = ()
    ref: str | None = None
    exclude: tuple["ObjectPhrase", ...] = ()
    other: bool = False
    part: str | None = None
    part_of: "ObjectPhrase | None" = None
    region: str | None = None
    count: int | str | None = None

    def __post_init__(self):
        if self.ref is not None and self.ref not in REFS:
            raise QueryError("ref", f"must be one of {', '.join(REFS)}, got {self.ref!r}")
        if self.region is not None and self.region not in REGIONS:
            raise QueryError("region", f"must be one of {', '.join(REGIONS)}, got {self.region!r}")
        if self.count is not None and self.count != "all" and (
                not isinstance(self.count, int) or isinstance(self.count, bool) or self.count < 2):
            raise QueryError("count", f"must be an integer >= 2 or \"all\", got {self.count!r}")

    @property
    def is_held_ref(self) -> bool:
        return self.ref == "held"

    @property
    def is_destination_ref(self) -> bool:
        return self.ref == "destination"

    @property
    def is_region(self) -> bool:
        return self.region is not None

    @property
    def is_plural(self) -> bool:
        return self.count is not None

    def attr(self, key: str) -> str | None:
        return dict(self.attributes).get(key)

    def with_attribute(self, key: str, value: str) -> "ObjectPhrase":
        d = dict(self.attributes)
        d[key] = value
        return replace(self, attributes=tuple(sorted(d.items())))

    def describe(self) -> str:
        if self.is_held_ref:
            return "it"
        if self.is_destination_ref:
            return "the previous destination"
        if self.region is not None:  # = self.is_region
            return f"the {self.region.replace('_', ' ')} of the table" if self.region != "center" \
                else "the table center"
        words = [v for k, v in self.attributes if k in ("color", "size", "material")]
        head = self.part or self.category or "object"
        text = " ".join(words + [head])
        if self.part_of is not None:
            text += f" of the {self.part_of.describe()}"
        return text

    def to_json(self) -> dict[str, Any]:
        if self.ref is not None:
            return {"ref": self.ref}
        d: dict[str, Any] = {"category": self.category, "attributes": dict(self.attributes)}
        if self.exclude:
            d["exclude"] = [e.to_json() for e in self.exclude]
        if self.other:
            d["other"] = True
        if self.part is not None:
            d["part"] = self.part
        if self.part_of is not None:
            d["part_of"] = self.part_of.to_json()
        if self.region is not None:
            d["region"] = self.region
        if self.count is not None:
            d["count"] = self.count
        return d

    @staticmethod
    def from_json(d: Any, where: str, *, category_required: bool = True) -> "ObjectPhrase":
        if not isinstance(d, dict):
            raise QueryError(where, "expected an object")
        if "ref" in d:
            if d["ref"] not in REFS:
                raise QueryError(f"{where}.ref", f"must be one of {', '.join(REFS)}, got {d['ref']!r}")
            return ObjectPhrase(ref=d["ref"])
        cat = d.get("category")
        if cat is None and not category_required:
            cat_v = None
        elif not isinstance(cat, str) or not cat.strip():
            raise QueryError(f"{where}.category", "expected a non-empty string")
        else:
            cat_v = " ".join(cat.strip().lower().split())
        attrs = _attrs_from_json(d.get("attributes"), f"{where}.attributes")
        exclude = d.get("exclude") or []
        if not isinstance(exclude, list):
            raise QueryError(f"{where}.exclude", "expected a list")
        ex = tuple(ObjectPhrase.from_json(e, f"{where}.exclude[{i}]", category_required=False)
                   for i, e in enumerate(exclude))
        other = d.get("other", False)
        if not isinstance(other, bool):
            raise QueryError(f"{where}.other", "expected true or false")
        part = d.get("part")
        if part is not None and (not isinstance(part, str) or not part.strip()):
            raise QueryError(f"{where}.part", "expected a non-empty string")
        part_of = d.get("part_of")
        parent = ObjectPhrase.from_json(part_of, f"{where}.part_of") if part_of is not None else None
        try:
            return ObjectPhrase(cat_v, attrs, exclude=ex, other=other,
                                part=" ".join(part.lower().split()) if part else None,
                                part_of=parent, region=d.get("region"), count=d.get("count"))
        except QueryError as e:
            raise QueryError(f"{where}.{e.field}", e.reason) from None


@dataclass(frozen=True)
class AnchorPhrase:
    """An anchor phrase with its relation. ``relates`` is ``"target"`` or the index of the
    anchor it qualifies (``"the bowl near the cup"``: the cup relates to anchor 0).

    ``negated``: the relation must *not* hold ("the cup that is not in the bowl").
    ``rank``: for a superlative relation, the k-th best ("the second closest cup to the
    plate": ``closest_to`` rank 2); 1 when absent.
    """

    phrase: ObjectPhrase
    relation: str
    relates: str | int = "target"
    negated: bool = False
    rank: int = 1

    def to_json(self) -> dict[str, Any]:
        d = self.phrase.to_json()
        d["relation"] = self.relation
        d["relates"] = self.relates
        if self.negated:
            d["negated"] = True
        if self.rank != 1:
            d["rank"] = self.rank
        return d


def _rank(v: Any, where: str) -> int:
    if v is None:
        return 1
    if not isinstance(v, int) or isinstance(v, bool) or v < 1:
        raise QueryError(where, f"expected an integer >= 1, got {v!r}")
    return v


@dataclass(frozen=True)
class PrimitiveQuery:
    action: str
    target: ObjectPhrase
    anchors: tuple[AnchorPhrase, ...] = ()
    anchor_free: tuple[str, ...] = ()
    frame_cue: str = "unspecified"
    constraints: tuple[str, ...] = ()
    #: Rank of each anchor-free constraint, aligned with ``anchor_free`` (empty = all 1):
    #: ``anchor_free=("leftmost",), anchor_free_rank=(2,)`` is "the second from the left".
    anchor_free_rank: tuple[int, ...] = ()
    #: Content words of this primitive that the program does not represent. A primitive
    #: with any never executes (decision ``clarify``, reason ``unparsed-words``).
    unparsed: tuple[Span, ...] = ()
    #: Frame cues stated in contradiction ("from my left, from the robot's view"): the
    #: frame is then restricted to these and must be clarified.
    frame_conflict: tuple[str, ...] = ()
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
            if a.negated and a.relation in SUPERLATIVE:
                raise QueryError(f"anchors[{k}].negated", f"a superlative ({a.relation}) cannot be negated")
            if a.rank != 1 and a.relation not in SUPERLATIVE:
                raise QueryError(f"anchors[{k}].rank", f"only {', '.join(SUPERLATIVE)} take a rank")
        for k, r in enumerate(self.anchor_free):
            if r not in ANCHOR_FREE:
                raise QueryError(f"anchor_free[{k}].relation", f"unknown anchor-free relation {r!r}")
        if self.anchor_free_rank:
            if len(self.anchor_free_rank) != len(self.anchor_free):
                raise QueryError("anchor_free_rank", "must be empty or one rank per anchor-free constraint")
            for k, (r, n) in enumerate(zip(self.anchor_free, self.anchor_free_rank)):
                if n != 1 and r not in RANKED:
                    raise QueryError(f"anchor_free[{k}].rank", f"{r} does not take a rank")
        for c in self.frame_conflict:
            if c not in FRAME_CUES or c == "unspecified":
                raise QueryError("frame_conflict", f"expected frame cues (robot, user, camera), got {c!r}")
        between = [a for a in self.anchors if a.relation == "between"]
        if between and len(between) != 2:
            raise QueryError("anchors", "'between' needs exactly two anchors")
        if self.action == "place" and not self.anchors:
            raise QueryError("anchors", "a place primitive needs a destination anchor")

    @property
    def needs_frame(self) -> bool:
        """True when some relation is read in a reference frame."""
        return (any(a.relation in DIRECTIONAL for a in self.anchors)
                or any(r in ANCHOR_FREE_DIRECTIONAL or r in ANCHOR_FREE_UNANCHORED for r in self.anchor_free)
                or any(a.phrase.region not in (None, "center") for a in self.anchors))

    def rank_of(self, k: int) -> int:
        """Rank of the k-th anchor-free constraint (1 = the extreme itself)."""
        return self.anchor_free_rank[k] if self.anchor_free_rank else 1

    @property
    def anchor_free_items(self) -> tuple[tuple[str, int], ...]:
        """(relation, rank) per anchor-free constraint."""
        return tuple((r, self.rank_of(k)) for k, r in enumerate(self.anchor_free))

    def phrases(self) -> tuple[ObjectPhrase, ...]:
        """The referring expressions: target first, then the anchors in order."""
        return (self.target,) + tuple(a.phrase for a in self.anchors)

    def to_json(self) -> dict[str, Any]:
        af = []
        for r, n in self.anchor_free_items:
            af.append({"relation": r} if n == 1 else {"relation": r, "rank": n})
        d: dict[str, Any] = {
            "action": self.action,
            "target": self.target.to_json(),
            "anchors": [a.to_json() for a in self.anchors],
            "anchor_free": af,
            "frame_cue": self.frame_cue,
            "constraints": list(self.constraints),
            "unparsed": [u.to_json() for u in self.unparsed],
        }
        if self.frame_conflict:
            d["frame_conflict"] = list(self.frame_conflict)
        return d

    @staticmethod
    def from_json(d: Any, where: str = "primitive") -> "PrimitiveQuery":
        if not isinstance(d, dict):
            raise QueryError(where, "expected an object")
        target = ObjectPhrase.from_json(d.get("target"), f"{where}.target")
        anchors = []
        for k, a in enumerate(d.get("anchors") or []):
            if not isinstance(a, dict):
                raise QueryError(f"{where}.anchors[{k}]", "expected an object")
            negated = a.get("negated", False)
            if not isinstance(negated, bool):
                raise QueryError(f"{where}.anchors[{k}].negated", "expected true or false")
            anchors.append(AnchorPhrase(ObjectPhrase.from_json(a, f"{where}.anchors[{k}]"),
                                        str(a.get("relation")), a.get("relates", "target"), negated,
                                        _rank(a.get("rank"), f"{where}.anchors[{k}].rank")))
        af, ranks = [], []
        for k, a in enumerate(d.get("anchor_free") or []):
            r = a.get("relation") if isinstance(a, dict) else a
            af.append(str(r))
            ranks.append(_rank(a.get("rank") if isinstance(a, dict) else None, f"{where}.anchor_free[{k}].rank"))
        conflict = d.get("frame_conflict") or []
        if not isinstance(conflict, list):
            raise QueryError(f"{where}.frame_conflict", "expected a list of frame cues")
        try:
            return PrimitiveQuery(action=str(d.get("action")), target=target, anchors=tuple(anchors),
                                  anchor_free=tuple(af), frame_cue=str(d.get("frame_cue", "unspecified")),
                                  constraints=tuple(str(c) for c in d.get("constraints") or ()),
                                  anchor_free_rank=tuple(ranks) if any(n != 1 for n in ranks) else (),
                                  unparsed=_spans_from_json(d.get("unparsed"), f"{where}.unparsed"),
                                  frame_conflict=tuple(str(c) for c in conflict))
        except QueryError as e:
            raise QueryError(f"{where}.{e.field}", e.reason) from None


@dataclass(frozen=True)
class Program:
    """An instruction parsed into ordered primitives, or an error saying what was missing."""

    instruction: str
    primitives: tuple[PrimitiveQuery, ...] = ()
    error: str | None = None
    #: Every content word of the instruction that the program does not represent (the
    #: union of the primitives' ``unparsed``, plus words outside any primitive).
    unparsed: tuple[Span, ...] = ()
    #: What the parser wants the user to know about how this program was made (e.g. the
    #: LLM parser's fallback to the offline parser); in the JSON only when non-empty.
    notes: tuple[str, ...] = ()

    @property
    def ok(self) -> bool:
        return self.error is None and bool(self.primitives)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"instruction": self.instruction,
                               "primitives": [p.to_json() for p in self.primitives],
                               "error": self.error,
                               "unparsed": [u.to_json() for u in self.unparsed]}
        if self.notes:
            out["notes"] = list(self.notes)
        return out

    @staticmethod
    def from_json(d: Any) -> "Program":
        if not isinstance(d, dict):
            raise QueryError("program", "expected an object")
        prims = tuple(PrimitiveQuery.from_json(p, f"primitives[{i}]")
                      for i, p in enumerate(d.get("primitives") or []))
        notes = d.get("notes") or []
        if not isinstance(notes, list) or not all(isinstance(n, str) for n in notes):
            raise QueryError("notes", "expected a list of strings")
        return Program(str(d.get("instruction", "")), prims, d.get("error"),
                       _spans_from_json(d.get("unparsed"), "unparsed"), tuple(notes))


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
    """"the left one" -> anchor-free ``leftmost`` among the competing options; "the second
    one from the left" -> ``leftmost`` rank 2; "the bigger one" -> ``largest``."""

    relation: str
    frame_cue: str = "unspecified"
    rank: int = 1


@dataclass(frozen=True)
class OptionAnswer(Answer):
    """"the first one" -> option index (0-based) of those named in the question."""

    index: int


@dataclass(frozen=True)
class ExcludeAnswer(Answer):
    """"not that one" / "the other one" (``inner`` None: not the option the question
    proposed); "not the red one" (``inner`` = AttributeAnswer color red), "not the second
    one" (OptionAnswer 1), "not the one on the left" (AnchorFreeAnswer leftmost), "not the
    one near the plate" (RelationAnswer): the referent is any option *except* those the
    inner answer selects."""

    inner: Answer | None = None


@dataclass(frozen=True)
class RejectAnswer(Answer):
    """"neither" / "none" / "never mind": abort the primitive."""


@dataclass(frozen=True)
class UnclearAnswer(Answer):
    """A reply from which nothing could be read."""

    text: str = ""
    reason: str = field(default="could not understand the reply")

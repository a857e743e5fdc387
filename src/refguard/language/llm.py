"""Optional LLM parser (``--parser llm``): any OpenAI-compatible chat-completions endpoint.

The paper uses GPT-4o as a structured parser; this module asks any endpoint that speaks
the OpenAI ``POST {base}/chat/completions`` protocol for the same program structure,
through a JSON schema (``response_format = {"type": "json_schema", ...}``) that carries
every construct of the program schema (``unparsed`` spans, ``exclude``, ``other``,
``part`` / ``part_of``, ``region``, ``count``, ``{"ref": "destination"}`` anchors,
``negated`` / ``rank`` on anchors, ranks on anchor-free constraints, the comparative
relations, ``frame_conflict``), then validates the reply: against the schema
(:func:`validate_schema`), each span against the instruction text (:func:`locate_span`),
and through :meth:`Program.from_json` (relations, ``relates`` indices, between pairs,
ranks). Content words the model neither represents nor reports are added as
``unparsed`` spans (the coverage guard, :mod:`refguard.language.coverage`).

Configuration comes from the environment (:meth:`LLMConfig.from_env`):

- ``REFGUARD_LLM_BASE_URL`` (else ``OPENAI_BASE_URL``; else ``https://api.openai.com/v1``
  when an API key is set), e.g. ``http://127.0.0.1:8000/v1`` for a local server;
- ``REFGUARD_LLM_MODEL`` (default ``gpt-4o``);
- ``REFGUARD_LLM_API_KEY`` (else ``OPENAI_API_KEY``; optional for local servers).

HTTP uses only the standard library (``urllib``). Failures raise :class:`LLMError`
(a :class:`~refguard.errors.RefguardError`) naming what failed: the configuration, the
endpoint (unreachable, HTTP error, timeout) or the reply (not JSON, wrong shape, schema
violation, invalid program).

Status: contract-tested against a local loopback server that speaks the protocol
(``tests/test_lang_llm.py``); it has **not** been run against a hosted model here (no
network access). Constraints are recomputed from the action and the destination relation
(pick -> graspable; place in -> containment, on -> support, else placeable), the same rule
the offline parser uses, so both parsers agree on them.
"""

from __future__ import annotations

import json
import logging
import os
import socket
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from typing import Any, Mapping

from ..errors import ConfigError, QueryError, RefguardError
from .query import ANCHOR_FREE, CONSTRAINTS, FRAME_CUES, REGIONS, RELATIONS, ObjectPhrase, PrimitiveQuery, Program, Span

log = logging.getLogger(__name__)

DEFAULT_MODEL = "gpt-4o"
OPENAI_URL = "https://api.openai.com/v1"


class LLMError(RefguardError):
    """The LLM parser failed: ``field`` names what (``config.base_url``, ``endpoint``,
    ``reply.content``, ``reply.primitives[0].action``...) and ``reason`` says why."""

    def __init__(self, field: str, reason: str):
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}" if field else reason)


# ----------------------------------------------------------------------------------------
# Schema
# ----------------------------------------------------------------------------------------

_NULLABLE_STR = {"type": ["string", "null"]}
#: Attribute keys the LLM may fill (null when unsaid); the same keys the offline parser uses.
ATTRIBUTE_KEYS = ("color", "size", "material", "state", "shape", "pattern")
_ATTRS = {"type": "object", "properties": {k: _NULLABLE_STR for k in ATTRIBUTE_KEYS},
          "required": list(ATTRIBUTE_KEYS), "additionalProperties": False}
#: A description without further structure: an ``exclude`` entry (category may be null:
#: "not the red one") or a ``part_of`` parent.
_SIMPLE = {"type": "object", "properties": {"category": _NULLABLE_STR, "attributes": _ATTRS},
           "required": ["category", "attributes"], "additionalProperties": False}
_COUNT = {"anyOf": [{"type": "integer"}, {"type": "string", "enum": ["all"]}, {"type": "null"}]}
_PHRASE_PROPS = {"category": {"type": "string"}, "attributes": _ATTRS,
                 "exclude": {"type": "array", "items": _SIMPLE},
                 "other": {"type": "boolean"},
                 "part": _NULLABLE_STR,
                 "part_of": {"anyOf": [_SIMPLE, {"type": "null"}]},
                 "region": {"anyOf": [{"type": "string", "enum": list(REGIONS)}, {"type": "null"}]},
                 "count": _COUNT}
_OBJECT = {"type": "object", "properties": _PHRASE_PROPS, "required": list(_PHRASE_PROPS),
           "additionalProperties": False}
_HELD = {"type": "object", "properties": {"ref": {"type": "string", "enum": ["held"]}},
         "required": ["ref"], "additionalProperties": False}
_RELATION_PROPS = {"relation": {"type": "string", "enum": list(RELATIONS)},
                   "relates": {"anyOf": [{"type": "string", "enum": ["target"]}, {"type": "integer"}]},
                   "negated": {"type": "boolean"},
                   "rank": {"type": ["integer", "null"]}}
_ANCHOR = {"type": "object", "properties": {**_PHRASE_PROPS, **_RELATION_PROPS},
           "required": list(_PHRASE_PROPS) + list(_RELATION_PROPS), "additionalProperties": False}
#: An anchor that is the previous place primitive's destination ("... and the pudding to its right").
_DEST_ANCHOR = {"type": "object",
                "properties": {"ref": {"type": "string", "enum": ["destination"]}, **_RELATION_PROPS},
                "required": ["ref"] + list(_RELATION_PROPS), "additionalProperties": False}
_SPAN = {"type": "object",
         "properties": {"text": {"type": "string"}, "start": {"type": "integer"}, "end": {"type": "integer"}},
         "required": ["text", "start", "end"], "additionalProperties": False}
_PRIMITIVE = {"type": "object",
              "properties": {"action": {"type": "string", "enum": ["pick", "place"]},
                             "target": {"anyOf": [_HELD, _OBJECT]},
                             "anchors": {"type": "array", "items": {"anyOf": [_DEST_ANCHOR, _ANCHOR]}},
                             "anchor_free": {"type": "array", "items": {
                                 "type": "object",
                                 "properties": {"relation": {"type": "string", "enum": list(ANCHOR_FREE)},
                                                "rank": {"type": ["integer", "null"]}},
                                 "required": ["relation", "rank"], "additionalProperties": False}},
                             "frame_cue": {"type": "string", "enum": list(FRAME_CUES)},
                             "frame_conflict": {"type": "array", "items": {
                                 "type": "string", "enum": [c for c in FRAME_CUES if c != "unspecified"]}},
                             "constraints": {"type": "array",
                                             "items": {"type": "string", "enum": list(CONSTRAINTS)}},
                             "unparsed": {"type": "array", "items": _SPAN}},
              "required": ["action", "target", "anchors", "anchor_free", "frame_cue", "frame_conflict",
                           "constraints", "unparsed"],
              "additionalProperties": False}
#: The JSON schema the endpoint is asked to follow (OpenAI strict-mode compatible: every
#: key is required, unset values are null / false / empty lists).
PROGRAM_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {"primitives": {"type": "array", "items": _PRIMITIVE}, "error": _NULLABLE_STR,
                   "unparsed": {"type": "array", "items": _SPAN}},
    "required": ["primitives", "error", "unparsed"], "additionalProperties": False}

SYSTEM_PROMPT = """You parse a robot manipulation instruction into a symbolic program. Do not ground \
objects: only transcribe what the words say, and never drop a word that matters.
Output JSON with "primitives" (ordered), "error" (null, or why nothing could be parsed) and "unparsed".
Each primitive: action "pick" or "place"; target (a phrase, or {"ref": "held"} when a pronoun or "the \
grasped object" / "the one you are holding" points at the object in the gripper); anchors; anchor_free; \
frame_cue; frame_conflict; constraints; unparsed.
A phrase has every key: category, attributes, exclude, other, part, part_of, region, count (null / false / \
[] when unsaid).
Rules:
- category: the noun phrase as said, lower case, singular head, without determiners, colour / size / \
material words, ordinals or relations: "alphabet soup", "cream cheese box", "pepper shaker", "bell pepper", \
"moka pot", "bbq sauce", "wine bottle". Name modifiers stay in the category ("pepper shaker" is not a pepper).
- attributes: color ("the yellow and white mug" -> "yellow and white"), size (small/medium/large), material \
(metal, plastic, wood, glass, ...: "wooden" -> wood), state ("ripe"), shape, pattern; null if unsaid.
- exclude: descriptions the referent must NOT fit: "the cup, not the red one" -> target cup, exclude \
[{"category": null, "attributes": {color red}}]; "any cup except the blue one"; "the fruit that isn't a lemon" \
-> exclude [{"category": "lemon"}]. other: true for "the other cup".
- part / part_of: "the top drawer of the wooden cabinet" -> category "drawer", part "top drawer", part_of \
{"category": "cabinet", attributes material wood}; "the back compartment" -> category "compartment", part \
"back compartment"; "the stove's front burner" -> category "burner", part "front burner", part_of stove.
- region: a table region (category "table"): center, left, right, front, back, front_left, front_right, \
back_left, back_right. "the table center" / "the middle of the table" -> center; "the left side of the \
table" -> left. "the back corner" (no side said) -> report "corner" in unparsed.
- count: plural referents only: "both moka pots" -> 2, "the two bowls" -> 2, "all the red blocks" -> "all". \
"put all the red blocks in the bowl" -> pick {block, red, count "all"}, then place {"ref": "held"} in bowl.
- relations: near, next_to, closest_to, farthest_from, on, in, under, between (two anchors, both \
"between"), left_of, right_of, in_front_of, behind, larger_than, smaller_than, taller_than, shorter_than \
("the bowl that is bigger than the plate"). "out of"/"from" a container -> in.
- anchor keys: the phrase keys plus relation, relates ("target", or the index of the anchor it qualifies: \
"into the bowl near the cup": bowl in -> target, cup near -> 0), negated (true for "the cup that is not in \
the bowl"), rank (k-th closest / farthest, only with closest_to / farthest_from: "the second closest cup to \
the plate" -> closest_to rank 2; else null). An anchor {"ref": "destination", relation, relates, negated, \
rank} is the previous place primitive's destination: "put the mug on the plate and the pudding to its \
right" -> ..., pick pudding, place {"ref": "held"} right_of {"ref": "destination"}.
- a place primitive's first anchor is the destination ("put X on the plate" -> plate, relation on). As a \
source or destination a region is an anchor with relation "on" ("pick the bowl from the table center").
- "pick X and put it in Y" -> pick X, then place {"ref": "held"} in Y. "put X in Y" with a plain X -> one \
place primitive with target X. When X carries its own qualifiers (a relation, an anchor-free constraint, a \
source "from the bowl", a count) -> pick X with them, then place {"ref": "held"} in Y ("put all the red \
blocks in the bowl", "put the leftmost cup on the tray", "move the apple from the bowl to the plate"). \
Coordination is expanded: "put the soup and the cream cheese in the basket" -> place soup in basket, place \
cream cheese in basket.
- verbs: pick / lift / grab / take / get / fetch / bring / hand me / pick up -> pick; put / place / set / \
drop / move / slide / stack -> place. "go to the red block and pick it up" -> one pick of the red block.
- anchor_free: {"relation", "rank"} with relation leftmost, rightmost, frontmost, backmost, middle, center, \
largest, smallest, tallest, shortest, first, last; rank k for the k-th (null = 1). "the second cup from the \
left" -> leftmost rank 2; "the third blue block from your right" -> rightmost rank 3, frame_cue robot; "the \
third closest yellow block" -> frontmost rank 3; "closest to you" -> frontmost, robot; "closest to me" -> \
frontmost, user; "the last bowl" -> last; "the first cup" -> first; "the middle bowl" -> middle; "the bigger \
of the two bowls" -> largest (the word "two" needs nothing else).
- frame_cue: robot ("from the robot's perspective", "your left"), user ("my left", "from my view", \
"from where I'm standing"), camera ("from the camera view", "in the image"), else unspecified. A cue \
stated once applies to every primitive. Contradictory cues in one phrase ("from my left, from the robot's \
view") -> frame_cue "unspecified" and frame_conflict ["user", "robot"] in order of mention; else [].
- constraints: pick -> ["graspable"]; place in -> ["containment"]; place on -> ["support"]; other place \
-> ["placeable"].
- unparsed: every content word you cannot represent (an unknown modifier, "corner" without a side, "upside \
down", "halfway", an unknown verb) as {"text", "start", "end"}: the exact substring of the instruction and \
its character offsets (end exclusive). Put it on the primitive of the clause it falls in, and list every \
span again in the top-level "unparsed" (plus words outside any primitive). Politeness, fillers and manner \
words ("please", "could you", "carefully", "for me", "now", "then", "thanks") are not reported. When in \
doubt, report.
- If there is no action or no target, return "primitives": [] and an error such as "no action verb found"."""


# ----------------------------------------------------------------------------------------
# A minimal JSON-schema validator (the subset PROGRAM_SCHEMA uses)
# ----------------------------------------------------------------------------------------

_TYPES = {"object": dict, "array": list, "string": str, "null": type(None), "boolean": bool}


def _is_type(value: Any, t: str) -> bool:
    if t == "integer":
        return isinstance(value, int) and not isinstance(value, bool)
    if t == "number":
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    return isinstance(value, _TYPES[t])


def _shape_fits(value: Any, schema: Mapping[str, Any]) -> bool:
    """True when ``value`` has the outer shape of ``schema``: its type, and for an object
    all required keys and no unexpected ones (the values themselves may still be wrong)."""
    types = schema.get("type")
    if types is not None:
        types = [types] if isinstance(types, str) else list(types)
        if not any(_is_type(value, t) for t in types):
            return False
    if isinstance(value, dict) and "properties" in schema:
        if not set(schema.get("required", ())) <= set(value):
            return False
        if schema.get("additionalProperties") is False and not set(value) <= set(schema["properties"]):
            return False
    return True


def validate_schema(value: Any, schema: Mapping[str, Any], where: str = "reply") -> None:
    """Raise :class:`LLMError` at the first place ``value`` breaks ``schema``.

    Supports ``type`` (one or a list), ``enum``, ``properties``, ``required``,
    ``additionalProperties: false``, ``items`` and ``anyOf`` (when the value has the keys
    of exactly one alternative, that alternative's error is the one reported)."""
    if "anyOf" in schema:
        errors: list[LLMError] = []
        for sub in schema["anyOf"]:
            try:
                validate_schema(value, sub, where)
                return
            except LLMError as e:
                errors.append(e)
        meant = [e for sub, e in zip(schema["anyOf"], errors) if _shape_fits(value, sub)]
        if len(meant) == 1:
            raise meant[0]  # the one shape the value has the keys of, and where it breaks it
        raise LLMError(where, "matches none of the allowed shapes ("
                       + "; ".join(f"{e.field}: {e.reason}" for e in errors) + ")")
    types = schema.get("type")
    if types is not None:
        types = [types] if isinstance(types, str) else list(types)
        if not any(_is_type(value, t) for t in types):
            raise LLMError(where, f"expected {' or '.join(types)}, got {type(value).__name__}")
    if "enum" in schema and value not in schema["enum"]:
        raise LLMError(where, f"{value!r} is not one of {', '.join(map(str, schema['enum']))}")
    if isinstance(value, dict):
        props = schema.get("properties", {})
        for key in schema.get("required", ()):
            if key not in value:
                raise LLMError(f"{where}.{key}", "missing")
        if schema.get("additionalProperties") is False:
            extra = sorted(set(value) - set(props))
            if extra:
                raise LLMError(f"{where}.{extra[0]}", "unexpected key")
        for key, sub in props.items():
            if key in value:
                validate_schema(value[key], sub, f"{where}.{key}")
    if isinstance(value, list) and "items" in schema:
        for k, item in enumerate(value):
            validate_schema(item, schema["items"], f"{where}[{k}]")


# ----------------------------------------------------------------------------------------
# Client
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class LLMConfig:
    """Endpoint settings. ``timeout_s`` (default 30 s) bounds each HTTP request;
    ``temperature`` (default 0) and ``max_tokens`` (default 3000) go into the request;
    ``coverage_guard`` (default True): see :func:`program_from_reply`."""

    base_url: str
    model: str = DEFAULT_MODEL
    api_key: str | None = field(default=None, repr=False)
    timeout_s: float = 30.0
    temperature: float = 0.0
    max_tokens: int = 3000
    coverage_guard: bool = True

    def __post_init__(self):
        if not isinstance(self.base_url, str) or not self.base_url.startswith(("http://", "https://")):
            raise ConfigError("base_url", f"must be an http:// or https:// URL, got {self.base_url!r}")
        if not self.model:
            raise ConfigError("model", "must be a non-empty string")
        if not self.timeout_s > 0:
            raise ConfigError("timeout_s", f"must be positive, got {self.timeout_s}")
        if self.max_tokens < 1:
            raise ConfigError("max_tokens", f"must be at least 1, got {self.max_tokens}")

    @property
    def url(self) -> str:
        return self.base_url.rstrip("/") + "/chat/completions"

    @staticmethod
    def from_env(environ: Mapping[str, str] | None = None) -> "LLMConfig":
        """Read ``REFGUARD_LLM_*`` (falling back to ``OPENAI_*``) from the environment."""
        env = os.environ if environ is None else environ
        key = env.get("REFGUARD_LLM_API_KEY") or env.get("OPENAI_API_KEY") or None
        base = env.get("REFGUARD_LLM_BASE_URL") or env.get("OPENAI_BASE_URL") or (OPENAI_URL if key else None)
        if not base:
            raise ConfigError("REFGUARD_LLM_BASE_URL",
                              "not set: give the endpoint's base URL (e.g. http://127.0.0.1:8000/v1) or an API key "
                              "for the default OpenAI endpoint (REFGUARD_LLM_API_KEY / OPENAI_API_KEY)")
        timeout = env.get("REFGUARD_LLM_TIMEOUT")
        try:
            t = float(timeout) if timeout else 30.0
        except ValueError:
            raise ConfigError("REFGUARD_LLM_TIMEOUT", f"must be a number of seconds, got {timeout!r}") from None
        return LLMConfig(base_url=base, model=env.get("REFGUARD_LLM_MODEL") or DEFAULT_MODEL, api_key=key,
                         timeout_s=t)


def _span(instruction: str, text: str) -> Span:
    k = instruction.index(text)
    return Span(text, k, k + len(text))


def example_programs() -> tuple[Program, ...]:
    """The worked examples sent before each instruction (user / assistant message pairs):
    an exclusion; a region destination, an unparsed span and a destination anchor; a
    plural pick and a held-object place; a rank with contradictory cues. They equal the
    offline parser's programs for these instructions (checked when written, not by a test,
    so the parser may change its conventions freely)."""
    from .query import AnchorPhrase

    out = []
    t = "take the cup, not the red one"
    not_red = ObjectPhrase(None, (("color", "red"),))
    out.append(Program(t, (PrimitiveQuery("pick", ObjectPhrase("cup", exclude=(not_red,)),
                                          constraints=("graspable",)),)))
    t = "Please put the mug upside down on the left side of the table, then the pudding to its right"
    up = _span(t, "upside down")
    held = ObjectPhrase(ref="held")
    out.append(Program(t, (
        PrimitiveQuery("place", ObjectPhrase("mug"), (AnchorPhrase(ObjectPhrase("table", region="left"), "on"),),
                       constraints=("support",), unparsed=(up,)),
        PrimitiveQuery("place", ObjectPhrase("pudding"), (AnchorPhrase(ObjectPhrase(ref="destination"), "right_of"),),
                       constraints=("placeable",))), None, (up,)))
    t = "pick up all the red blocks and put them in the bowl"
    out.append(Program(t, (
        PrimitiveQuery("pick", ObjectPhrase("block", (("color", "red"),), count="all"), constraints=("graspable",)),
        PrimitiveQuery("place", held, (AnchorPhrase(ObjectPhrase("bowl"), "in"),), constraints=("containment",)))))
    t = "grab the second bowl from my left, from the robot's view"
    out.append(Program(t, (PrimitiveQuery("pick", ObjectPhrase("bowl"), (), ("leftmost",), "unspecified",
                                          ("graspable",), (2,), frame_conflict=("user", "robot")),)))
    return tuple(out)


def request_body(config: LLMConfig, instruction: str) -> dict[str, Any]:
    """The chat-completions request for one instruction: the system prompt, the worked
    examples (:func:`example_programs`, in the strict schema's form), then the instruction."""
    shots = []
    for ex in example_programs():
        shots += [{"role": "user", "content": ex.instruction},
                  {"role": "assistant", "content": json.dumps(strict_json(ex))}]
    return {"model": config.model,
            "messages": [{"role": "system", "content": SYSTEM_PROMPT}, *shots,
                         {"role": "user", "content": instruction}],
            "temperature": config.temperature,
            "max_tokens": config.max_tokens,
            "response_format": {"type": "json_schema",
                                "json_schema": {"name": "refguard_program", "strict": True,
                                                "schema": PROGRAM_SCHEMA}}}


def _constraints(p: PrimitiveQuery) -> tuple[str, ...]:
    if p.action == "pick":
        return ("graspable",)
    rel = p.anchors[0].relation if p.anchors else None
    return ("containment",) if rel == "in" else ("support",) if rel == "on" else ("placeable",)


def _strict_attrs(ph) -> dict[str, Any]:
    d = dict(ph.attributes)
    extra = sorted(set(d) - set(ATTRIBUTE_KEYS))
    if extra:
        raise LLMError(f"attributes.{extra[0]}", f"the LLM schema has no attribute key {extra[0]!r}")
    return {k: d.get(k) for k in ATTRIBUTE_KEYS}


def _strict_simple(ph) -> dict[str, Any]:
    return {"category": ph.category, "attributes": _strict_attrs(ph)}


def _strict_phrase(ph) -> dict[str, Any]:
    if ph.ref is not None:
        return {"ref": ph.ref}
    return {"category": ph.category, "attributes": _strict_attrs(ph),
            "exclude": [_strict_simple(e) for e in ph.exclude], "other": ph.other, "part": ph.part,
            "part_of": _strict_simple(ph.part_of) if ph.part_of is not None else None,
            "region": ph.region, "count": ph.count}


def strict_json(program: Program) -> dict[str, Any]:
    """A program in the strict schema's form (every key present, unset = null / false /
    []): what a model following :data:`PROGRAM_SCHEMA` answers. Used for few-shot
    examples and by the contract tests (offline program -> strict JSON -> the same
    program). Raises :class:`LLMError` for a program the schema cannot express (an
    attribute key outside :data:`ATTRIBUTE_KEYS`, an exclude entry or parent with
    structure of its own)."""
    prims = []
    for p in program.primitives:
        anchors = []
        for a in p.anchors:
            rel = {"relation": a.relation, "relates": a.relates, "negated": a.negated,
                   "rank": a.rank if a.rank != 1 else None}
            anchors.append({**_strict_phrase(a.phrase), **rel})
        for ph in [p.target] + [a.phrase for a in p.anchors]:
            for sub in list(ph.exclude) + ([ph.part_of] if ph.part_of is not None else []):
                if sub != ObjectPhrase(sub.category, sub.attributes):
                    raise LLMError("exclude", "the LLM schema takes only category and attributes in an exclude "
                                              "entry or a part_of parent")
        prims.append({"action": p.action, "target": _strict_phrase(p.target), "anchors": anchors,
                      "anchor_free": [{"relation": r, "rank": n if n != 1 else None} for r, n in p.anchor_free_items],
                      "frame_cue": p.frame_cue, "frame_conflict": list(p.frame_conflict),
                      "constraints": list(p.constraints), "unparsed": [u.to_json() for u in p.unparsed]})
    return {"primitives": prims, "error": program.error, "unparsed": [u.to_json() for u in program.unparsed]}


def locate_span(instruction: str, span: Any, where: str) -> dict[str, Any]:
    """Check one ``{"text", "start", "end"}`` span against the instruction.

    Kept when ``0 <= start <= end <= len(instruction)`` and ``instruction[start:end] ==
    text``. Otherwise the text is re-located: the occurrence of ``text`` in the instruction
    (exact, else case-insensitive) whose start is nearest the given ``start``. A span whose
    text does not occur raises :class:`LLMError` naming ``where``."""
    text, start, end = span["text"], span["start"], span["end"]
    if not isinstance(text, str) or not text.strip():
        raise LLMError(f"{where}.text", "expected the non-empty substring of the instruction")
    if 0 <= start <= end <= len(instruction) and instruction[start:end] == text:
        return {"text": text, "start": start, "end": end}
    for hay, needle in ((instruction, text), (instruction.lower(), text.lower())):
        hits, k = [], hay.find(needle)
        while k >= 0:
            hits.append(k)
            k = hay.find(needle, k + 1)
        if hits:
            s0 = min(hits, key=lambda h: (abs(h - start), h))
            log.debug("%s: span %r re-located from %d to %d", where, text, start, s0)
            return {"text": instruction[s0:s0 + len(text)], "start": s0, "end": s0 + len(text)}
    raise LLMError(where, f"span text {text!r} does not occur in the instruction (offsets {start}-{end})")


def _sorted_spans(spans) -> tuple[Span, ...]:
    return tuple(sorted(set(spans), key=lambda x: (x.start, x.end, x.text)))


def program_from_reply(instruction: str, reply: Any, *, coverage_guard: bool = True) -> Program:
    """Validate a decoded chat-completions response and turn it into a Program.

    Checks, in order: the response envelope; the content is JSON; the JSON schema
    (:data:`PROGRAM_SCHEMA`); every ``unparsed`` span against the instruction
    (:func:`locate_span`); the program's own consistency (:meth:`Program.from_json`).
    Then constraints are recomputed from action and destination, a ``frame_conflict``
    forces ``frame_cue`` "unspecified", and the program-level ``unparsed`` becomes the
    union of its own and the primitives' spans.

    ``coverage_guard`` (keyword-only, default True): content words the program neither
    represents nor reports (:func:`refguard.language.coverage.check`) are added as spans
    to every primitive and to the program, so a word the model dropped makes the
    primitives clarify instead of executing. Raises :class:`LLMError` naming the field."""
    if not isinstance(reply, dict):
        raise LLMError("reply", "expected a JSON object")
    choices = reply.get("choices")
    if not isinstance(choices, list) or not choices or not isinstance(choices[0], dict):
        raise LLMError("reply.choices", "missing or empty")
    message = choices[0].get("message")
    if not isinstance(message, dict):
        raise LLMError("reply.choices[0].message", "missing")
    if message.get("refusal"):
        raise LLMError("reply.choices[0].message.refusal", str(message["refusal"])[:200])
    content = message.get("content")
    if not isinstance(content, str) or not content.strip():
        raise LLMError("reply.choices[0].message.content", "missing or empty")
    try:
        data = json.loads(content)
    except json.JSONDecodeError as e:
        raise LLMError("reply.content", f"not valid JSON ({e.msg} at position {e.pos})") from None
    validate_schema(data, PROGRAM_SCHEMA, "reply.content")
    data = dict(data)
    data["unparsed"] = [locate_span(instruction, sp, f"reply.content.unparsed[{k}]")
                        for k, sp in enumerate(data["unparsed"])]
    prims = []
    for i, p in enumerate(data["primitives"]):
        p = dict(p)
        p["unparsed"] = [locate_span(instruction, sp, f"reply.content.primitives[{i}].unparsed[{k}]")
                         for k, sp in enumerate(p["unparsed"])]
        if p["frame_conflict"]:
            if len(set(p["frame_conflict"])) < 2:
                raise LLMError(f"reply.content.primitives[{i}].frame_conflict",
                               "needs at least two different cues, or [] when the cues agree")
            p["frame_cue"] = "unspecified"
        prims.append(p)
    data["primitives"] = prims
    try:
        prog = Program.from_json({"instruction": instruction, **data})
    except QueryError as e:
        raise LLMError(f"reply.content.{e.field}", e.reason) from None
    from dataclasses import replace

    prims_q = tuple(replace(p, constraints=_constraints(p)) for p in prog.primitives)
    error = data.get("error")
    if not prims_q and not error:
        error = "the LLM returned no primitives"
    spans = list(prog.unparsed) + [s for p in prims_q for s in p.unparsed]
    out = Program(instruction, prims_q, error if not prims_q else None, _sorted_spans(spans))
    if coverage_guard and prims_q:
        from .coverage import report_lost

        guarded = report_lost(out)
        if guarded != out:
            log.info("LLM program leaves %s unrepresented: reported as unparsed",
                     ", ".join(repr(x.text) for x in set(guarded.unparsed) - set(out.unparsed)))
        out = guarded
    return out


class LLMParser:
    """Parse instructions with an OpenAI-compatible endpoint (see module docstring)."""

    def __init__(self, config: LLMConfig):
        self.config = config

    @staticmethod
    def from_env(environ: Mapping[str, str] | None = None) -> "LLMParser":
        return LLMParser(LLMConfig.from_env(environ))

    def parse(self, instruction: str) -> Program:
        """One request per instruction; raises :class:`LLMError` on any failure. An empty
        instruction is answered locally (no request)."""
        if not isinstance(instruction, str):
            return Program(str(instruction), (), "instruction must be a string")
        if not instruction.strip():
            return Program(instruction, (), "empty instruction")
        reply = self._post(request_body(self.config, instruction))
        return program_from_reply(instruction, reply, coverage_guard=self.config.coverage_guard)

    def _post(self, body: dict[str, Any]) -> Any:
        cfg = self.config
        headers = {"Content-Type": "application/json", "Accept": "application/json"}
        if cfg.api_key:
            headers["Authorization"] = f"Bearer {cfg.api_key}"
        req = urllib.request.Request(cfg.url, data=json.dumps(body).encode("utf-8"), headers=headers, method="POST")
        log.debug("POST %s (model %s)", cfg.url, cfg.model)
        try:
            with urllib.request.urlopen(req, timeout=cfg.timeout_s) as resp:
                raw = resp.read()
        except urllib.error.HTTPError as e:
            detail = ""
            try:
                detail = e.read().decode("utf-8", "replace")[:300]
            except OSError:
                pass
            raise LLMError("endpoint", f"{cfg.url} answered HTTP {e.code} {e.reason}" +
                           (f": {detail}" if detail else "")) from None
        except urllib.error.URLError as e:
            raise LLMError("endpoint", f"cannot reach {cfg.url}: {e.reason}") from None
        except (socket.timeout, TimeoutError):
            raise LLMError("endpoint", f"{cfg.url} did not answer within {cfg.timeout_s:g} s") from None
        except (ConnectionError, OSError) as e:
            raise LLMError("endpoint", f"cannot reach {cfg.url}: {e}") from None
        try:
            return json.loads(raw.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):
            raise LLMError("reply", f"{cfg.url} did not return JSON") from None


__all__ = ["ATTRIBUTE_KEYS", "LLMConfig", "LLMError", "LLMParser", "PROGRAM_SCHEMA", "SYSTEM_PROMPT", "locate_span",
           "strict_json", "example_programs",
           "program_from_reply", "request_body", "validate_schema"]

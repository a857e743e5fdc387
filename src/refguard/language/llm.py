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
- ``REFGUARD_LLM_API_KEY`` (else ``OPENAI_API_KEY``; optional for local servers);
- ``REFGUARD_LLM_TIMEOUT`` (seconds, default 30): the total deadline of one call.

Every setting is validated (:class:`LLMConfig`): a bad one raises
:class:`~refguard.errors.ConfigError` naming the variable (the key itself is never shown).

The endpoint is untrusted (:meth:`LLMParser._post`): one total deadline per call (a
watchdog closes the socket, so a server trickling bytes cannot stretch it); a reply body
over ``max_reply_bytes`` (2 MB) is refused; redirects are refused, so the key goes to
``base_url`` only; the JSON is decoded strictly (:func:`strict_loads`: depth, integer
digits, finite numbers). A schema-valid program is then cross-checked against the
instruction (:func:`cross_check`): a category, attribute, relation or frame cue that no word
of the instruction (or a lexicon synonym of one) says is a hallucination, and the offline
parser's program is returned instead, with a note saying why (``notes`` in the parse and
ground JSON).

HTTP uses only the standard library (``http.client``). Failures raise :class:`LLMError`
(a :class:`~refguard.errors.RefguardError`) naming what failed: the configuration, the
endpoint (unreachable, HTTP error or redirect, timeout) or the reply (too large, not JSON,
wrong shape, schema violation, invalid program).

Status: contract-tested against a local loopback server that speaks the protocol
(``tests/test_lang_llm.py``); it has **not** been run against a hosted model here (no
network access). Constraints are recomputed from the action and the destination relation
(pick -> graspable; place in -> containment, on -> support, else placeable), the same rule
the offline parser uses, so both parsers agree on them.
"""

from __future__ import annotations

import contextlib
import http.client
import json
import logging
import math
import os
import re
import socket
import ssl
import threading
import time
import unicodedata
import urllib.parse
import urllib.request
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any, Mapping

from ..errors import ConfigError, QueryError, RefguardError
from ..limits import MAX_PRIMITIVES, JSONLimitError
from ..limits import loads as limited_loads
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
# Strict JSON (replies are untrusted input)
# ----------------------------------------------------------------------------------------

def strict_loads(text: str | bytes, where: str) -> Any:
    """Decode untrusted JSON: UTF-8 only, within the project's JSON limits
    (:func:`refguard.limits.loads`: nesting depth, integer digits), and no ``NaN`` /
    ``Infinity`` / out-of-range numbers (a reply has no use for them). Anything else
    raises :class:`LLMError` naming ``where`` (never a RecursionError or a ValueError from
    the decoder)."""
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as e:
            raise LLMError(where, f"not UTF-8 (byte {e.start})") from None
    try:
        value = limited_loads(text)
    except JSONLimitError as e:
        raise LLMError(where, str(e)) from None
    stack = [value]
    while stack:
        v = stack.pop()
        if isinstance(v, float) and not math.isfinite(v):
            raise LLMError(where, f"the number {v} (NaN, Infinity or out of range) is not accepted")
        if isinstance(v, dict):
            stack.extend(v.values())
        elif isinstance(v, list):
            stack.extend(v)
    return value


# ----------------------------------------------------------------------------------------
# A minimal JSON-schema validator (the subset PROGRAM_SCHEMA uses)
# ----------------------------------------------------------------------------------------

_TYPES: dict[str, type] = {"object": dict, "array": list, "string": str, "null": type(None), "boolean": bool}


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

#: Longest reply body read from the endpoint (bytes); a program reply is a few kB.
MAX_REPLY_BYTES = 2_000_000
#: Most ``unparsed`` spans accepted in one reply (primitives: :data:`refguard.limits.MAX_PRIMITIVES`).
MAX_SPANS = 256
#: Longest total deadline accepted for one call (seconds).
MAX_TIMEOUT_S = 3600.0

#: Environment variable of each setting (errors from :meth:`LLMConfig.from_env` name it).
ENV_NAMES = {"base_url": "REFGUARD_LLM_BASE_URL", "model": "REFGUARD_LLM_MODEL", "api_key": "REFGUARD_LLM_API_KEY",
             "timeout_s": "REFGUARD_LLM_TIMEOUT"}


def _printable(text: str) -> bool:
    """No control characters (CR, LF, NUL, ESC...), no whitespace other than a plain space."""
    return all(ch.isprintable() for ch in text)


def check_base_url(url: Any, name: str = "base_url") -> str:
    """The rule for the endpoint's base URL: a string of at most 2,000 printable characters
    without spaces, scheme ``http`` or ``https``, a host name, a port in 1..65535 if given,
    no user name or password (send the key as ``REFGUARD_LLM_API_KEY``), no query string
    or fragment. Returns it; raises :class:`ConfigError` naming ``name``."""
    if not isinstance(url, str) or not url:
        raise ConfigError(name, f"must be an http:// or https:// URL, got {url!r}")
    if len(url) > 2000 or not _printable(url) or " " in url:
        raise ConfigError(name, "must be a URL of at most 2,000 printable characters without spaces")
    try:
        parts = urllib.parse.urlsplit(url)
        port = parts.port
        host = parts.hostname
    except ValueError as e:
        raise ConfigError(name, f"is not a valid URL ({e}): {url!r}") from None
    if parts.scheme not in ("http", "https"):
        raise ConfigError(name, f"must be an http:// or https:// URL, got {url!r}")
    if not host:
        raise ConfigError(name, f"has no host name: {url!r}")
    if port is not None and not 1 <= port <= 65535:
        raise ConfigError(name, f"port must be in 1..65535, got {port}")
    if parts.username is not None or parts.password is not None:
        raise ConfigError(name, "must not carry a user name or password (give the key as REFGUARD_LLM_API_KEY)")
    if parts.query or parts.fragment:
        raise ConfigError(name, f"must not have a query string or fragment: {url!r}")
    return url


@dataclass(frozen=True)
class LLMConfig:
    """Endpoint settings, each validated on construction (:class:`ConfigError` naming it).

    ``base_url``: see :func:`check_base_url`. ``model``: 1..200 printable characters.
    ``api_key``: optional; printable ASCII without spaces, at most 4,096 characters (it
    goes into an HTTP header, so CR / LF are refused; the key itself is never echoed).
    ``timeout_s`` (default 30 s): the **total** deadline of one call -- connecting,
    sending, waiting and reading the whole reply -- finite, in (0, 3600].
    ``max_reply_bytes`` (default 2 MB): a longer reply body is refused unread.
    ``temperature`` (default 0, in [0, 2]) and ``max_tokens`` (default 3000, 1..1,000,000)
    go into the request; ``coverage_guard`` (default True): see :func:`program_from_reply`;
    ``cross_check`` (default True): see :func:`cross_check`."""

    base_url: str
    model: str = DEFAULT_MODEL
    api_key: str | None = field(default=None, repr=False)
    timeout_s: float = 30.0
    temperature: float = 0.0
    max_tokens: int = 3000
    coverage_guard: bool = True
    max_reply_bytes: int = MAX_REPLY_BYTES
    cross_check: bool = True

    def __post_init__(self):
        check_base_url(self.base_url)
        if not isinstance(self.model, str) or not self.model or len(self.model) > 200 or not _printable(self.model):
            raise ConfigError("model", "must be a non-empty string of at most 200 printable characters")
        if self.api_key is not None:
            k = self.api_key
            if not isinstance(k, str) or not k or len(k) > 4096 or not k.isascii() or not k.isprintable() or " " in k:
                raise ConfigError("api_key", "must be printable ASCII without spaces or line breaks, at most 4,096 "
                                             "characters (the key is not shown)")
        t = self.timeout_s
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not math.isfinite(t) or \
                not 0 < t <= MAX_TIMEOUT_S:
            raise ConfigError("timeout_s", f"must be a finite number of seconds in (0, {MAX_TIMEOUT_S:g}], got {t!r}")
        tp = self.temperature
        if isinstance(tp, bool) or not isinstance(tp, (int, float)) or not 0 <= tp <= 2:
            raise ConfigError("temperature", f"must be a number in [0, 2], got {tp!r}")
        for name, v, hi in (("max_tokens", self.max_tokens, 1_000_000),
                            ("max_reply_bytes", self.max_reply_bytes, 1 << 31)):
            if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= hi:
                raise ConfigError(name, f"must be an integer in 1..{hi}, got {v!r}")
        for name in ("coverage_guard", "cross_check"):
            if not isinstance(getattr(self, name), bool):
                raise ConfigError(name, f"must be true or false, got {getattr(self, name)!r}")

    @property
    def url(self) -> str:
        return self.base_url.rstrip("/") + "/chat/completions"

    @staticmethod
    def from_env(environ: Mapping[str, str] | None = None) -> "LLMConfig":
        """Read ``REFGUARD_LLM_*`` (falling back to ``OPENAI_*``) from the environment; an
        invalid value raises :class:`ConfigError` naming the variable."""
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
        try:
            return LLMConfig(base_url=base, model=env.get("REFGUARD_LLM_MODEL") or DEFAULT_MODEL, api_key=key,
                             timeout_s=t)
        except ConfigError as e:
            name = ENV_NAMES.get(e.field, e.field)
            if e.field == "base_url" and not env.get("REFGUARD_LLM_BASE_URL") and env.get("OPENAI_BASE_URL"):
                name = "OPENAI_BASE_URL"
            if e.field == "api_key" and not env.get("REFGUARD_LLM_API_KEY"):
                name = "OPENAI_API_KEY"
            raise ConfigError(name, e.reason) from None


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
    data = strict_loads(content, "reply.content")
    validate_schema(data, PROGRAM_SCHEMA, "reply.content")
    if len(data["primitives"]) > MAX_PRIMITIVES:
        raise LLMError("reply.content.primitives", f"{len(data['primitives'])} primitives (at most {MAX_PRIMITIVES})")
    n_spans = len(data["unparsed"]) + sum(len(p["unparsed"]) for p in data["primitives"])
    if n_spans > MAX_SPANS:
        raise LLMError("reply.content.unparsed", f"{n_spans} spans (at most {MAX_SPANS})")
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


# ----------------------------------------------------------------------------------------
# Cross-check: the program names only what the instruction says
# ----------------------------------------------------------------------------------------

_WORD_RE = re.compile(r"[a-z0-9]+")
#: Words too generic to witness a relation on their own (they occur in most patterns).
_GENERIC = frozenset("the a an of my your our its their his her me us you i".split())
#: Category heads that name no kind of object ("the red one", "that thing").
_GENERIC_HEADS = frozenset("object thing item one".split())


@lru_cache(maxsize=1)
def _relation_words() -> dict[str, frozenset[str]]:
    """Relation / anchor-free name -> the words of the lexicon's phrase patterns for it
    (a by-kind pattern such as "to" / "from" witnesses ``in`` and ``on`` too)."""
    from .lexicon import REL_PATTERNS

    out: dict[str, set[str]] = {}
    for pattern, spec in REL_PATTERNS:
        words = {w for slot in pattern.split() if not slot.startswith("{")
                 for alt in slot.rstrip("?").split("/") for w in _WORD_RE.findall(alt.replace("+", " "))}
        words -= _GENERIC
        names = [n for n in (spec.relation, spec.af) if n]
        if spec.by_kind:
            names += ["in", "on"]
        for n in names:
            out.setdefault(n, set()).update(words)
    # "between" with one anchor is read as proximity ("put it between the cup": near it)
    out.setdefault("near", set()).update(out.get("between", ()))
    return {k: frozenset(v) for k, v in out.items()}


def cross_check(instruction: str, program: Program) -> tuple[str, ...]:
    """What ``program`` names that ``instruction`` does not say: one line per problem,
    empty when every name is witnessed by the instruction's words.

    The rule: every word of every category and part name (target, anchors, ``exclude``,
    ``part_of``, at any depth) is a word of the instruction (case, plural and a one-letter
    misspelling of a 4+ letter word aside), or a word of the lexicon category (or one of
    its synonyms) that an instruction word or phrase of up to three words names ("aubergine"
    witnesses "eggplant"); the table of a region phrase and a generic head ("the green one":
    ``object``) need no word; every attribute value
    is witnessed by its words or by the lexicon's colour / size / material words; every
    relation and anchor-free constraint by a word of its lexicon phrase patterns or of the
    coverage checker's word table (:mod:`refguard.language.coverage`); every frame cue
    (``frame_cue`` and ``frame_conflict``) by a cue word ("my", "your", "robot", "camera",
    "from where I stand"...; a 4+ letter one may be misspelt). ``in`` / ``on`` need no word for a region or for a place's
    destination ("apple, bowl. go": the receptacle implies it). A schema-valid program that names a plate, a relation or a
    view the user never mentioned is a hallucination: :meth:`LLMParser.parse` then parses
    offline instead and says so."""
    from .coverage import _TABLE, _fold, _near_spelling, content_words, word_keys
    from .lexicon import load_lexicon

    lex = load_lexicon()
    # the words as written and with compatibility forms folded ("ＰＩＣＫ" -> "pick")
    tokens = _WORD_RE.findall(unicodedata.normalize("NFKC", _fold(instruction)).lower())
    words = set(tokens) | set(_WORD_RE.findall(_fold(instruction)))
    words |= {lex.singular(t) for t in words}
    keys: set[str] = set()
    for t in words | {w for w, _, _ in content_words(instruction)}:
        keys.update(word_keys(t, lex)[0])
    named: set[str] = set()  # words of lexicon categories the instruction names
    for n in (1, 2, 3):
        for k in range(len(tokens) - n + 1):
            gram = tokens[k:k + n]
            for cand in (" ".join(gram), " ".join(gram[:-1] + [lex.singular(gram[-1])])):
                canon = lex.canonical_category(cand)
                if canon is None:
                    continue
                named.update(_WORD_RE.findall(canon))
                for syn in lex.categories.get(canon, {}).get("synonyms", ()):
                    named.update(lex.singular(w) for w in _WORD_RE.findall(str(syn).lower()))
    rel_words = _relation_words()
    cue_words: dict[str, list[str]] = {}
    for w, meanings in _TABLE.items():
        for meaning in meanings:
            if meaning.startswith("cue:"):
                cue_words.setdefault(meaning[4:], []).append(w)

    def spelled(w: str) -> bool:  # a misspelling in the instruction ("cupp", "rigthmost")
        return any(_near_spelling(t, w) for t in words)

    def word_ok(w: str) -> bool:
        w1 = lex.singular(w)
        return w in words or w1 in words or w in named or w1 in named or spelled(w)

    def relation_ok(name: str, kind: str) -> bool:
        said = rel_words.get(name, frozenset())
        if f"{kind}:{name}" in keys or said & words:
            return True
        if kind == "af" and name in ("first", "last") and any(k.startswith("rank:") for k in keys):
            return True  # "the second cup": a rank counted from the first
        return any(spelled(w) for w in said if len(w) >= 4)

    problems: list[str] = []

    def check_phrase(ph: ObjectPhrase, where: str) -> None:
        if ph.ref is not None:
            return
        generic = ph.category in _GENERIC_HEADS or (ph.is_region and ph.category == "table")
        texts = [] if generic else [("category", ph.category)]
        for what, text in texts + [("part", ph.part)]:
            bad = [w for w in _WORD_RE.findall((text or "").lower()) if not word_ok(w)]
            if bad:
                problems.append(f"{where}.{what} {text!r}: the instruction does not say {bad[0]!r}")
        for key, value in ph.attributes:
            vwords = [w for w in _WORD_RE.findall(str(value).lower()) if w not in ("and", "or")]
            ok = f"{key}:{value}" in keys or all(word_ok(w) or f"{key}:{w}" in keys for w in vwords)
            if not ok:
                problems.append(f"{where}.attributes.{key} {value!r}: the instruction does not say it")
        for k, e in enumerate(ph.exclude):
            check_phrase(e, f"{where}.exclude[{k}]")
        if ph.part_of is not None:
            check_phrase(ph.part_of, f"{where}.part_of")

    for i, p in enumerate(program.primitives):
        where = f"primitives[{i}]"
        check_phrase(p.target, f"{where}.target")
        for k, a in enumerate(p.anchors):
            check_phrase(a.phrase, f"{where}.anchors[{k}]")
            implied = a.relation in ("on", "in") and (a.phrase.is_region or (p.action == "place" and k == 0))
            if not implied and not relation_ok(a.relation, "rel"):
                problems.append(f"{where}.anchors[{k}].relation {a.relation!r}: no word of the instruction says it")
        for k, r in enumerate(p.anchor_free):
            if not relation_ok(r, "af"):
                problems.append(f"{where}.anchor_free[{k}] {r!r}: no word of the instruction says it")
        cues = ([p.frame_cue] if p.frame_cue != "unspecified" else []) + list(p.frame_conflict)
        for c in cues:
            if f"cue:{c}" not in keys and not any(spelled(w) for w in cue_words.get(c, ()) if len(w) >= 4):
                problems.append(f"{where}.frame_cue {c!r}: no word of the instruction names that view")
    return tuple(dict.fromkeys(problems))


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
        program = program_from_reply(instruction, reply, coverage_guard=self.config.coverage_guard)
        if self.config.cross_check and program.primitives:
            problems = cross_check(instruction, program)
            if problems:
                return offline_fallback(instruction, problems)
        return program


    def _post(self, body: dict[str, Any]) -> Any:
        """POST the request and decode the reply under the client's rules: one total
        deadline (``timeout_s``) for connecting, sending, waiting and reading, enforced by
        a watchdog that closes the socket (a server trickling one byte a second cannot
        stretch the call); no redirects (a 3xx answer is an error: the key is never sent
        anywhere but ``base_url``); a reply body longer than ``max_reply_bytes`` is refused
        (by its Content-Length before reading, else once the cap is passed); the body is
        decoded with :func:`strict_loads`. Proxies from the environment (``https_proxy``,
        ``http_proxy``, ``no_proxy``) are honoured: HTTPS through a CONNECT tunnel, so the
        proxy sees no key. Not covered by the deadline: the host name look-up (the
        system resolver), and a proxy's CONNECT answer is bounded per read only."""
        cfg = self.config
        url = cfg.url
        parts = urllib.parse.urlsplit(url)
        https = parts.scheme == "https"
        host = parts.hostname or ""
        port = parts.port or (443 if https else 80)
        path = (parts.path or "/") + (f"?{parts.query}" if parts.query else "")
        headers = {"Content-Type": "application/json", "Accept": "application/json", "Host": parts.netloc}
        if cfg.api_key:
            headers["Authorization"] = f"Bearer {cfg.api_key}"
        data = json.dumps(body).encode("utf-8")
        deadline = time.monotonic() + cfg.timeout_s
        expired = threading.Event()
        conn = _connection(https, host, port, cfg.timeout_s)
        if conn.host != host and not https:
            path = url  # a plain-HTTP proxy takes the absolute URL

        sock: list[socket.socket] = []  # the connected socket (the response keeps it after conn.close())

        def expire() -> None:
            expired.set()
            for s_ in sock:
                try:
                    s_.shutdown(socket.SHUT_RDWR)
                except OSError:
                    pass

        def left() -> float:
            rest = deadline - time.monotonic()
            if rest <= 0 or expired.is_set():
                raise TimeoutError
            return rest

        watchdog = threading.Timer(cfg.timeout_s, expire)
        watchdog.daemon = True
        log.debug("POST %s (model %s)", url, cfg.model)
        try:
            watchdog.start()
            try:
                conn.connect()
                if conn.sock is not None:
                    sock.append(conn.sock)
                if expired.is_set():  # the watchdog fired while connecting
                    raise TimeoutError
                conn.request("POST", path, body=data, headers=headers)
                for s_ in sock:
                    s_.settimeout(left())
                resp = conn.getresponse()
                status, reason = resp.status, resp.reason
                if 300 <= status < 400:
                    where = resp.getheader("Location") or "nowhere"
                    raise LLMError("endpoint", f"{url} answered HTTP {status} {reason} (a redirect to "
                                               f"{_short(where)}): redirects are not followed, so the key is not "
                                               "sent elsewhere; set REFGUARD_LLM_BASE_URL to the final address")
                cap = cfg.max_reply_bytes if status < 400 else 4096
                length = resp.getheader("Content-Length")
                if status < 400 and length is not None and length.strip().isdigit() and int(length) > cap:
                    raise LLMError("reply", f"{url} announced a reply of {int(length)} bytes (at most {cap} are read; "
                                            "see LLMConfig.max_reply_bytes)")
                chunks, n = [], 0
                while True:
                    if resp.isclosed():  # the whole body is read (the socket may be gone)
                        break
                    rest = left()
                    for s_ in sock:
                        with contextlib.suppress(OSError):
                            s_.settimeout(rest)
                    chunk = resp.read(min(65536, cap + 1 - n))
                    if not chunk:
                        break
                    chunks.append(chunk)
                    n += len(chunk)
                    if n > cap:
                        if status >= 400:
                            break
                        raise LLMError("reply", f"{url} sent a reply longer than {cap} bytes (see "
                                                "LLMConfig.max_reply_bytes)")
                left()
                raw = b"".join(chunks)
            except LLMError:
                raise
            except (socket.timeout, TimeoutError):
                raise LLMError("endpoint", f"{url} did not answer within {cfg.timeout_s:g} s") from None
            except (http.client.HTTPException, ConnectionError, OSError, ValueError) as e:
                if expired.is_set():
                    raise LLMError("endpoint", f"{url} did not answer within {cfg.timeout_s:g} s") from None
                raise LLMError("endpoint", f"cannot reach {url}: {_short(str(e) or type(e).__name__)}") from None
        finally:
            watchdog.cancel()
            conn.close()
        if status >= 400:
            detail = _short(raw[:300].decode("utf-8", "replace"), 300)
            raise LLMError("endpoint", f"{url} answered HTTP {status} {reason}" + (f": {detail}" if detail else ""))
        try:
            return strict_loads(raw, "reply")
        except LLMError as e:
            raise LLMError("reply", f"{url} did not return JSON: {e.reason}") from None


def offline_fallback(instruction: str, problems: tuple[str, ...]) -> Program:
    """The offline parser's (guarded) program for ``instruction``, with a note saying
    that the LLM's program was set aside and why (``notes`` in the parse JSON)."""
    from . import parse

    log.warning("LLM program set aside (%s): parsed offline", "; ".join(problems))
    program = parse(instruction, parser="offline")
    note = "llm program not used, parsed offline instead: " + "; ".join(problems[:5]) + \
        (f" (+{len(problems) - 5} more)" if len(problems) > 5 else "")
    return replace(program, notes=program.notes + (note,))


def _short(text: str, n: int = 200) -> str:
    """One line of at most ``n`` characters, control characters escaped (for messages
    that quote what a server sent)."""
    text = text.encode("unicode_escape").decode("ascii") if not text.isprintable() else text
    return text if len(text) <= n else text[:n] + "..."


def _loopback(host: str) -> bool:
    """A local endpoint (localhost, 127.0.0.0/8, ::1): never sent through a proxy."""
    import ipaddress

    if host.lower() in ("localhost", "localhost."):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _connection(https: bool, host: str, port: int, timeout: float) -> http.client.HTTPConnection:
    """A connection to ``host:port``, through the environment's proxy unless ``no_proxy``
    or the host is a loopback address exempts it (HTTPS tunnels with CONNECT; certificates
    are verified)."""
    proxies = urllib.request.getproxies()
    proxy = proxies.get("https" if https else "http")
    if proxy and (_loopback(host) or urllib.request.proxy_bypass(host)):
        proxy = None
    target_cls = http.client.HTTPSConnection if https else http.client.HTTPConnection
    kw: dict[str, Any] = {"context": ssl.create_default_context()} if https else {}
    if not proxy:
        return target_cls(host, port, timeout=timeout, **kw)
    pp = urllib.parse.urlsplit(proxy if "://" in proxy else f"http://{proxy}")
    p_host, p_port = pp.hostname or "", pp.port or 8080
    if https:
        conn = http.client.HTTPSConnection(p_host, p_port, timeout=timeout, **kw)
        conn.set_tunnel(host, port)
        return conn
    return http.client.HTTPConnection(p_host, p_port, timeout=timeout)


__all__ = ["ATTRIBUTE_KEYS", "LLMConfig", "LLMError", "LLMParser", "PROGRAM_SCHEMA", "SYSTEM_PROMPT", "locate_span",
           "check_base_url", "cross_check", "offline_fallback", "strict_loads",
           "strict_json", "example_programs",
           "program_from_reply", "request_body", "validate_schema"]

"""Optional LLM parser (``--parser llm``): any OpenAI-compatible chat-completions endpoint.

The paper uses GPT-4o as a structured parser; this module asks any endpoint that speaks
the OpenAI ``POST {base}/chat/completions`` protocol for the same program structure,
through a JSON schema (``response_format = {"type": "json_schema", ...}``), then
validates the reply twice: against the schema (:func:`validate_schema`), and through
:meth:`Program.from_json` (relations, ``relates`` indices, between pairs).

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
from .query import ANCHOR_FREE, CONSTRAINTS, FRAME_CUES, RELATIONS, PrimitiveQuery, Program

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
_ATTRS = {"type": "object",
          "properties": {"color": _NULLABLE_STR, "size": _NULLABLE_STR, "material": _NULLABLE_STR},
          "required": ["color", "size", "material"], "additionalProperties": False}
_OBJECT = {"type": "object", "properties": {"category": {"type": "string"}, "attributes": _ATTRS},
           "required": ["category", "attributes"], "additionalProperties": False}
_HELD = {"type": "object", "properties": {"ref": {"type": "string", "enum": ["held"]}},
         "required": ["ref"], "additionalProperties": False}
_ANCHOR = {"type": "object",
           "properties": {"category": {"type": "string"}, "attributes": _ATTRS,
                          "relation": {"type": "string", "enum": list(RELATIONS)},
                          "relates": {"anyOf": [{"type": "string", "enum": ["target"]}, {"type": "integer"}]}},
           "required": ["category", "attributes", "relation", "relates"], "additionalProperties": False}
_PRIMITIVE = {"type": "object",
              "properties": {"action": {"type": "string", "enum": ["pick", "place"]},
                             "target": {"anyOf": [_HELD, _OBJECT]},
                             "anchors": {"type": "array", "items": _ANCHOR},
                             "anchor_free": {"type": "array", "items": {
                                 "type": "object",
                                 "properties": {"relation": {"type": "string", "enum": list(ANCHOR_FREE)}},
                                 "required": ["relation"], "additionalProperties": False}},
                             "frame_cue": {"type": "string", "enum": list(FRAME_CUES)},
                             "constraints": {"type": "array",
                                             "items": {"type": "string", "enum": list(CONSTRAINTS)}}},
              "required": ["action", "target", "anchors", "anchor_free", "frame_cue", "constraints"],
              "additionalProperties": False}
#: The JSON schema the endpoint is asked to follow (OpenAI strict-mode compatible).
PROGRAM_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {"primitives": {"type": "array", "items": _PRIMITIVE}, "error": _NULLABLE_STR},
    "required": ["primitives", "error"], "additionalProperties": False}

SYSTEM_PROMPT = """You parse a robot manipulation instruction into a symbolic program. Do not ground \
objects: only transcribe what the words say.
Output JSON with "primitives" (ordered) and "error" (null, or why nothing could be parsed).
Each primitive: action "pick" or "place"; target {"category", "attributes"} or {"ref": "held"} when a \
pronoun ("it", "them") points at an object picked earlier; anchors (each with category, attributes, \
relation, relates); anchor_free; frame_cue; constraints.
Rules:
- category: singular lower-case head noun ("the small red peppers" -> "pepper" with color red, size small); \
keep compound nouns ("bell pepper", "cutting board").
- attributes: color, size (small/medium/large), material (metal, plastic, wood, glass, ...), null if unsaid.
- relations: near, next_to, closest_to, farthest_from, on, in, under, left_of, right_of, in_front_of, \
behind, between (two anchors, both "between"). "out of"/"from" a container -> in.
- relates: "target", or the index of the anchor it qualifies ("into the bowl near the cup": bowl in -> \
target, cup near -> 0).
- a place primitive's first anchor is the destination ("put X on the plate" -> plate, relation on).
- "pick X and put it in Y" -> pick X, then place {"ref": "held"} in Y. "Place X next to Y" (no pronoun) \
-> one place primitive with target X.
- anchor_free: leftmost, rightmost, frontmost, backmost, middle, center ("the cup on my left" -> leftmost \
with frame_cue user; "closest to me" -> frontmost, user).
- frame_cue: robot ("from the robot's perspective", "your left"), user ("my left", "from my view", \
"from where I'm standing"), camera ("from the camera view", "in the image"), else unspecified. A cue \
stated once applies to every primitive.
- constraints: pick -> ["graspable"]; place in -> ["containment"]; place on -> ["support"]; other place \
-> ["placeable"].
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


def validate_schema(value: Any, schema: Mapping[str, Any], where: str = "reply") -> None:
    """Raise :class:`LLMError` at the first place ``value`` breaks ``schema``.

    Supports ``type`` (one or a list), ``enum``, ``properties``, ``required``,
    ``additionalProperties: false``, ``items`` and ``anyOf``."""
    if "anyOf" in schema:
        errors = []
        for sub in schema["anyOf"]:
            try:
                validate_schema(value, sub, where)
                return
            except LLMError as e:
                errors.append(e.reason)
        raise LLMError(where, "matches none of the allowed shapes (" + "; ".join(errors) + ")")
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
    ``temperature`` (default 0) and ``max_tokens`` (default 1500) go into the request."""

    base_url: str
    model: str = DEFAULT_MODEL
    api_key: str | None = field(default=None, repr=False)
    timeout_s: float = 30.0
    temperature: float = 0.0
    max_tokens: int = 1500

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


def request_body(config: LLMConfig, instruction: str) -> dict[str, Any]:
    """The chat-completions request for one instruction."""
    return {"model": config.model,
            "messages": [{"role": "system", "content": SYSTEM_PROMPT},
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


def program_from_reply(instruction: str, reply: Any) -> Program:
    """Validate a decoded chat-completions response and turn it into a Program."""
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
    try:
        prog = Program.from_json({"instruction": instruction, **data})
    except QueryError as e:
        raise LLMError(f"reply.content.{e.field}", e.reason) from None
    prims = tuple(PrimitiveQuery(p.action, p.target, p.anchors, p.anchor_free, p.frame_cue, _constraints(p))
                  for p in prog.primitives)
    error = data.get("error")
    if not prims and not error:
        error = "the LLM returned no primitives"
    return Program(instruction, prims, error if not prims else None)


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
        return program_from_reply(instruction, reply)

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


__all__ = ["LLMConfig", "LLMError", "LLMParser", "PROGRAM_SCHEMA", "SYSTEM_PROMPT", "program_from_reply",
           "request_body", "validate_schema"]

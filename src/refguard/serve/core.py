"""Validation, limits and the stateless handlers of the service (no web framework here).

Every handler takes the decoded JSON body (a ``dict``) and returns the JSON to send, or
raises :class:`ServiceError` with an HTTP status and the CLI's ``field: reason``:

- **400** the body is not JSON (``body: not valid JSON: ...``);
- **413** a size limit is exceeded: the request body (``body``), the scene's objects or
  cameras (``scene.objects`` / ``scene.cameras``), the instruction or reply length
  (``instruction`` / ``reply``);
- **422** a value is wrong: a missing or mistyped field, a scene that breaks
  ``refguard.scene/v1`` (``scene.objects[2].position: ...``), an unknown option value;
- **404 / 409 / 429** for sessions (unknown or expired, finished, too many open).

``handle_parse`` returns exactly ``refguard parse --json``'s object and ``handle_ground``
exactly ``refguard ground --json``'s (interfaces.md sections 3 and 4): an instruction the
parser cannot read is a 200 with ``"error"`` set, as the CLI prints it.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Literal, overload

from ..errors import ConfigError, RefguardError, SceneError

LOOPBACK_HOSTS = frozenset({"127.0.0.1", "localhost", "::1"})


@dataclass(frozen=True)
class ServeConfig:
    """Service settings. Limits: ``max_body_bytes`` per request (2 MB), ``max_objects``
    and ``max_cameras`` per scene (500 / 8), ``max_instruction_chars`` (1,000) and
    ``max_reply_chars`` (500). Sessions: at most ``max_sessions`` open (256), each
    expiring ``session_ttl_s`` seconds after its last use (900), keeping its last
    ``max_history`` events (100). ``token``: when set, every route needs
    ``Authorization: Bearer <token>`` (or ``?access_token=`` for the page's images and
    event streams). ``scenes_dir``: the example scenes the page offers (default: the
    repository's ``examples/scenes`` when it exists)."""

    host: str = "127.0.0.1"
    port: int = 8000
    token: str | None = None
    max_body_bytes: int = 2_000_000
    max_objects: int = 500
    max_cameras: int = 8
    max_instruction_chars: int = 1000
    max_reply_chars: int = 500
    max_sessions: int = 256
    session_ttl_s: float = 900.0
    max_history: int = 100
    scenes_dir: str | None = None
    graceful_shutdown_s: float = 10.0

    def __post_init__(self):
        for name in ("max_body_bytes", "max_objects", "max_cameras", "max_instruction_chars",
                     "max_reply_chars", "max_sessions", "max_history"):
            v = getattr(self, name)
            if not isinstance(v, int) or isinstance(v, bool) or v < 1:
                raise ConfigError(name, f"must be an integer >= 1, got {v!r}")
        if not isinstance(self.port, int) or isinstance(self.port, bool) or not 0 <= self.port <= 65535:
            raise ConfigError("port", f"must be an integer in 0..65535, got {self.port!r}")
        if not self.session_ttl_s > 0:
            raise ConfigError("session_ttl_s", f"must be > 0, got {self.session_ttl_s!r}")
        if self.token is not None and (not isinstance(self.token, str) or not self.token.strip()):
            raise ConfigError("token", "must be a non-empty string when set")

    @property
    def loopback(self) -> bool:
        return self.host in LOOPBACK_HOSTS


class ServiceError(RefguardError):
    """An HTTP error with the CLI's ``field: reason``; the body is
    ``{"error": "field: reason", "field": field, "reason": reason}``."""

    def __init__(self, status: int, field: str, reason: str):
        self.status = status
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}" if field else reason)

    def to_json(self) -> dict[str, Any]:
        return {"error": str(self), "field": self.field, "reason": self.reason}


def _show(v: Any) -> str:
    s = json.dumps(v) if isinstance(v, (dict, list, str, int, float, bool)) or v is None else repr(v)
    return s if len(s) <= 40 else s[:37] + "..."


def decode_body(raw: bytes, config: ServeConfig) -> dict[str, Any]:
    """Decode a request body: at most ``max_body_bytes`` bytes of UTF-8 JSON holding an object."""
    if len(raw) > config.max_body_bytes:
        raise ServiceError(413, "body", f"{len(raw)} bytes exceed the limit of {config.max_body_bytes} bytes")
    if not raw.strip():
        raise ServiceError(422, "body", "is empty; expected a JSON object")
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise ServiceError(400, "body", "not UTF-8 text") from None
    except json.JSONDecodeError as e:
        raise ServiceError(400, "body", f"not valid JSON: {e.msg} at line {e.lineno} column {e.colno}") from None
    except RecursionError:
        raise ServiceError(400, "body", "nested too deeply") from None
    except ValueError as e:  # an integer literal with too many digits
        raise ServiceError(400, "body", f"not a usable JSON value: {e}") from None
    if not isinstance(data, dict):
        raise ServiceError(422, "body", f"expected a JSON object, got {_show(data)}")
    return data


@overload
def text_field(body: dict[str, Any], name: str, limit: int, *, required: Literal[True] = True) -> str: ...
@overload
def text_field(body: dict[str, Any], name: str, limit: int, *, required: bool) -> str | None: ...


def text_field(body: dict[str, Any], name: str, limit: int, *, required: bool = True) -> str | None:
    """A string field of at most ``limit`` characters (413 beyond it, 422 if not a string)."""
    if name not in body or body[name] is None:
        if required:
            raise ServiceError(422, name, "is required")
        return None
    v = body[name]
    if not isinstance(v, str):
        raise ServiceError(422, name, f"expected a string, got {_show(v)}")
    if len(v) > limit:
        raise ServiceError(413, name, f"{len(v)} characters exceed the limit of {limit}")
    return v


def choice_field(body: dict[str, Any], name: str, choices: tuple[str, ...], default: str) -> str:
    v = body.get(name, default)
    if v is None:
        return default
    if not isinstance(v, str) or v not in choices:
        raise ServiceError(422, name, f"must be one of {', '.join(choices)}, got {_show(v)}")
    return v


def scene_field(body: dict[str, Any], config: ServeConfig, name: str = "scene"):
    """Validate ``body[name]`` as a ``refguard.scene/v1`` scene within the size limits."""
    from ..scene import parse_scene
    if name not in body:
        raise ServiceError(422, name, "is required")
    raw = body[name]
    if isinstance(raw, dict):
        objs = raw.get("objects")
        if isinstance(objs, list) and len(objs) > config.max_objects:
            raise ServiceError(413, f"{name}.objects",
                               f"{len(objs)} objects exceed the limit of {config.max_objects}")
        cams = raw.get("cameras")
        if isinstance(cams, dict) and len(cams) > config.max_cameras:
            raise ServiceError(413, f"{name}.cameras",
                               f"{len(cams)} cameras exceed the limit of {config.max_cameras}")
    try:
        return parse_scene(raw)
    except SceneError as e:
        field = e.field if e.field.startswith(name) else f"{name}.{e.field}" if e.field else name
        raise ServiceError(422, field, e.reason) from None
    except RecursionError:
        raise ServiceError(422, name, "nested too deeply") from None


def grounding_options(body: dict[str, Any]):
    """``strategy`` (refguard | hard-af | early-commit), ``policy`` (default | paper) and
    ``parser`` (offline | llm) as the CLI's options of the same names."""
    from ..grounding import STRATEGIES, GroundingConfig
    from ..language import PARSERS
    from ..policy import PolicyConfig
    strategy = choice_field(body, "strategy", STRATEGIES, "refguard")
    policy = choice_field(body, "policy", ("default", "paper"), "default")
    parser = choice_field(body, "parser", PARSERS, "offline")
    return GroundingConfig(strategy=strategy, policy=PolicyConfig.preset(policy)), parser


def parse_program(instruction: str, parser: str):
    """Parse; a parser that fails on purpose (e.g. the LLM endpoint is down) is a 502."""
    from ..language import parse
    try:
        return parse(instruction, parser=parser)
    except RefguardError as e:
        raise ServiceError(502, "parser", str(e)) from None


def handle_parse(body: dict[str, Any], config: ServeConfig) -> dict[str, Any]:
    """``POST /v1/parse``: ``{"instruction", "parser"?}`` -> ``refguard parse --json``'s object."""
    instruction = text_field(body, "instruction", config.max_instruction_chars)
    parser = choice_field(body, "parser", ("offline", "llm"), "offline")
    return parse_program(instruction, parser).to_json()


def handle_ground(body: dict[str, Any], config: ServeConfig) -> dict[str, Any]:
    """``POST /v1/ground``: ``{"scene", "instruction", "strategy"?, "policy"?, "parser"?}`` ->
    ``refguard ground --json``'s object (the same parse, then ``ground_program``)."""
    from ..grounding import ground_program
    instruction = text_field(body, "instruction", config.max_instruction_chars)
    scene = scene_field(body, config)
    cfg, parser = grounding_options(body)
    program = parse_program(instruction, parser)
    try:
        return ground_program(scene, program, config=cfg).to_json()
    except RefguardError as e:
        return {"instruction": instruction, "primitives": [], "error": str(e)}

"""Reading a JSON file as a user-facing input: every failure is a :class:`ConfigError`
naming the field (the kind of file) and the reason, never a traceback."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from .errors import ConfigError


def read_json_file(path: str | Path, field: str) -> Any:
    """Decode the JSON document at ``path``; ``field`` names it in errors ("config", ...)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(field, f"file not found: {p}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ConfigError(field, f"cannot read {p}: {e}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise ConfigError(field, f"{p} is not valid JSON: {e.msg}") from None
    except RecursionError:
        raise ConfigError(field, f"{p} is nested too deeply") from None
    except ValueError as e:  # e.g. an integer literal with too many digits
        raise ConfigError(field, f"{p} is not a usable JSON document: {e}") from None

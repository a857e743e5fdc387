"""Reading a JSON file as a user-facing input: every failure is a :class:`ConfigError`
naming the field (the kind of file) and the reason, never a traceback."""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, BinaryIO, Iterator

from . import limits as _limits
from .errors import ConfigError


def read_json_file(path: str | Path, field: str) -> Any:
    """Decode the JSON document at ``path``; ``field`` names it in errors ("config", ...)."""
    p = Path(path)
    try:
        with p.open("rb") as fh:  # bounded read: a huge file (or /dev/zero) stops at the limit
            raw = fh.read(_limits.MAX_FILE_BYTES + 1)
        if len(raw) > _limits.MAX_FILE_BYTES:
            raise ConfigError(field, f"{p} has more than {_limits.MAX_FILE_BYTES:,} bytes (MAX_FILE_BYTES)")
        text = raw.decode("utf-8")
    except FileNotFoundError:
        raise ConfigError(field, f"file not found: {p}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ConfigError(field, f"cannot read {p}: {e}") from None
    try:
        return _limits.loads(text)
    except _limits.JSONLimitError as e:  # invalid, nested too deeply, an integer with too many digits
        raise ConfigError(field, f"{p}: {e}") from None


# ----------------------------------------------------------------------------------------
# Batch files: one JSON value per line, every line answered
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class BatchLine:
    """One line of a ``--batch`` file: its 1-based ``number``, the decoded ``value`` and
    ``error`` None, or ``value`` None and an ``error`` that starts with ``line N:``."""

    number: int
    value: Any = None
    error: str | None = None


def _utf8_reason(e: UnicodeDecodeError) -> str:
    bad = e.object[e.start:e.start + 1]
    return f"not valid UTF-8 (byte 0x{bad.hex()} at byte {e.start + 1})"


def read_batch(path: str) -> Iterator[BatchLine]:
    """Every line of the batch file ``path`` (``-``: standard input), in order, as a
    :class:`BatchLine`; the rules both ``refguard parse --batch`` and ``refguard ground
    --batch`` follow:

    - the file is read as bytes, one line at a time, so one bad line never stops the rest;
    - a line longer than :data:`refguard.limits.MAX_LINE_BYTES` is an error (and is skipped
      without being held in memory whole);
    - a line that is not UTF-8, is blank (empty or white space only), is not valid JSON, is
      nested deeper than ``MAX_JSON_DEPTH`` or holds an integer of more than
      ``MAX_INT_DIGITS`` digits is an error naming its line number and the reason;
    - the newline that ends the last line does not start another line.

    Raises :class:`ConfigError` (field ``--batch``) when the file cannot be opened."""
    try:
        fh: BinaryIO = sys.stdin.buffer if path == "-" else open(path, "rb")
    except FileNotFoundError:
        raise ConfigError("--batch", f"file not found: {path}") from None
    except OSError as e:
        raise ConfigError("--batch", f"cannot read {path}: {e.strerror or e}") from None
    with fh:
        n = 0
        while True:
            cap = _limits.MAX_LINE_BYTES
            try:
                raw = fh.readline(cap + 1)
            except OSError as e:
                raise ConfigError("--batch", f"cannot read {path}: {e.strerror or e}") from None
            if not raw:
                return
            n += 1
            if len(raw) > cap and not raw.endswith(b"\n"):
                while raw and not raw.endswith(b"\n"):  # skip the rest of the long line
                    raw = fh.readline(1 << 20)
                yield BatchLine(n, error=f"line {n}: longer than {cap:,} bytes (MAX_LINE_BYTES)")
                continue
            raw = raw.rstrip(b"\r\n")
            try:
                text = raw.decode("utf-8")
            except UnicodeDecodeError as e:
                yield BatchLine(n, error=f"line {n}: {_utf8_reason(e)}")
                continue
            if not text.strip():
                yield BatchLine(n, error=f"line {n}: blank line")
                continue
            try:
                yield BatchLine(n, _limits.loads(text))
            except _limits.JSONLimitError as e:
                yield BatchLine(n, error=f"line {n}: {e}")

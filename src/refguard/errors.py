"""Error types. Every user-facing error names the field and the reason."""

from __future__ import annotations


class RefguardError(Exception):
    """Base class for all errors refguard raises on purpose."""


class _FieldError(RefguardError):
    """An error naming a ``field`` and a ``reason``; picklable (it crosses process-pool
    boundaries), which a plain two-argument exception is not."""

    def __init__(self, field: str, reason: str):
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}" if field else reason)

    def __reduce__(self):
        return (type(self), (self.field, self.reason))


class SceneError(_FieldError, ValueError):
    """A scene file or scene object breaks the ``refguard.scene/v1`` rules.

    ``field`` is a JSON-path-like location (``objects[2].position``) and ``reason`` says
    what is wrong with it.
    """


class QueryError(_FieldError, ValueError):
    """A primitive query (parsed program) is malformed."""


class ConfigError(_FieldError, ValueError):
    """A configuration value (policy thresholds, CLI option) is invalid."""

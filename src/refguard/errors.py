"""Error types. Every user-facing error names the field and the reason."""

from __future__ import annotations


class RefguardError(Exception):
    """Base class for all errors refguard raises on purpose."""


class SceneError(RefguardError, ValueError):
    """A scene file or scene object breaks the ``refguard.scene/v1`` rules.

    ``field`` is a JSON-path-like location (``objects[2].position``) and ``reason`` says
    what is wrong with it.
    """

    def __init__(self, field: str, reason: str):
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}" if field else reason)


class QueryError(RefguardError, ValueError):
    """A primitive query (parsed program) is malformed."""

    def __init__(self, field: str, reason: str):
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}" if field else reason)


class ConfigError(RefguardError, ValueError):
    """A configuration value (policy thresholds, CLI option) is invalid."""

    def __init__(self, field: str, reason: str):
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}" if field else reason)

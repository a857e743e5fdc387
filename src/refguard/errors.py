"""Error types. Every user-facing error names the field and the reason."""

from __future__ import annotations


class RefguardError(Exception):
    """Base class for all errors refguard raises on purpose.

    Every subclass survives pickling (errors cross process-pool and Ray boundaries) whatever
    its constructor takes: it is rebuilt from its class, its message and its attributes, not
    by calling ``__init__`` again."""

    def __reduce__(self):
        return (_rebuild, (type(self), self.args, dict(self.__dict__)))


def _rebuild(cls, args, state):
    """Unpickle a :class:`RefguardError`: a new instance with the same args and attributes."""
    e = cls.__new__(cls)
    Exception.__init__(e, *args)
    e.__dict__.update(state)
    return e


class _FieldError(RefguardError):
    """An error naming a ``field`` and a ``reason`` (picklable like every
    :class:`RefguardError`)."""

    def __init__(self, field: str, reason: str):
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}" if field else reason)


class SceneError(_FieldError, ValueError):
    """A scene file or scene object breaks the ``refguard.scene/v1`` rules.

    ``field`` is a JSON-path-like location (``objects[2].position``) and ``reason`` says
    what is wrong with it.
    """


class QueryError(_FieldError, ValueError):
    """A primitive query (parsed program) is malformed."""


class ConfigError(_FieldError, ValueError):
    """A configuration value (policy thresholds, CLI option) is invalid."""

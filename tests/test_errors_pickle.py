"""Every project error survives a process-pool round trip (pickle), whatever its
constructor takes: an exception inside an episode must reach the parent process as
itself, not as a broken pool."""

import importlib
import pickle
import pkgutil

import refguard
from refguard.errors import RefguardError

# modules whose import needs an optional extra are skipped when it is missing
_OPTIONAL = ("refguard.runtime.hardware", "refguard.runtime.rerun_log", "refguard.embedding")


def _all_error_classes():
    seen = {RefguardError}
    for info in pkgutil.walk_packages(refguard.__path__, "refguard."):
        if info.name.startswith(_OPTIONAL):
            continue
        try:
            importlib.import_module(info.name)
        except ImportError:
            continue
    todo = [RefguardError]
    while todo:
        c = todo.pop()
        for s in c.__subclasses__():
            if s not in seen:
                seen.add(s)
                todo.append(s)
    return seen


def _instance(cls):
    """An instance built with the constructor's own arguments (strings, and ints for a
    status)."""
    import inspect
    params = [p for p in list(inspect.signature(cls.__init__).parameters.values())[1:]
              if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD) and p.default is p.empty]
    if any(p.kind == p.VAR_POSITIONAL for p in inspect.signature(cls.__init__).parameters.values()) and not params:
        return cls("held: 'orange_1' is not the id of any object")
    args = [400 if p.name == "status" else f"{p.name}-value" for p in params]
    return cls(*args)


def test_every_project_error_pickles_and_unpickles():
    classes = _all_error_classes()
    names = {c.__name__ for c in classes}
    # the errors the process pool is known to carry, and the ones with unusual constructors
    assert {"SceneError", "QueryError", "ConfigError", "ServiceError", "LLMError", "RenderError"} <= names
    for cls in classes:
        e = _instance(cls)
        back = pickle.loads(pickle.dumps(e))
        assert type(back) is cls, cls
        assert str(back) == str(e), cls
        assert vars(back) == vars(e), cls


def test_field_errors_keep_field_and_reason():
    from refguard.errors import ConfigError, QueryError, SceneError
    for E in (SceneError, QueryError, ConfigError):
        e = pickle.loads(pickle.dumps(E("held", "'x' is not the id of any object")))
        assert (e.field, e.reason, str(e)) == ("held", "'x' is not the id of any object",
                                              "held: 'x' is not the id of any object")


def test_internal_generation_errors_pickle():
    from refguard.eval.generate import GenerationError
    from refguard.eval.layout import LayoutError
    for E in (GenerationError, LayoutError):
        back = pickle.loads(pickle.dumps(E("no layout after 200 draws")))
        assert type(back) is E and str(back) == "no layout after 200 draws"

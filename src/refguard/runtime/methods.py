"""The methods the evaluation compares, each a frozen runtime configuration.

=================  ============  ====================================================
name               grounding     loop
=================  ============  ====================================================
``refguard``       refguard      per-primitive grounding on the updated scene; clarify,
                                 reobserve, abort; pre-execution contract check on a
                                 fresh observation; scene update after each primitive
``hard-af``        hard-af       the same loop without the post-change observation
                                 (the paper's S2-S4 control)
``hard-af+update`` hard-af       the same loop plus the post-change observation:
                                 re-grounds on it (Hard-A/F) before moving
``llm``            early-commit  grounds every primitive once, from the first
                                 observation; never re-observes, never verifies,
                                 always executes
``llm+update``     early-commit  per primitive: re-grounds on the post-change
                                 observation and commits top-1; scene update after
                                 each primitive
``locked-binding`` refguard      grounds the whole sequence at the start (with
                                 clarification), then executes the bound objects,
                                 tracked by the memory, without re-grounding
``oracle``         ground truth  acts on the intended objects at their true poses
=================  ============  ====================================================
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from ..errors import ConfigError

class Method(StrEnum):
    """The method names (the JSON strings are the values)."""

    REFGUARD = "refguard"
    HARD_AF = "hard-af"
    HARD_AF_UPDATE = "hard-af+update"
    LLM = "llm"
    LLM_UPDATE = "llm+update"
    LOCKED_BINDING = "locked-binding"
    ORACLE = "oracle"


class PostChange(StrEnum):
    """What a method does between grounding and motion."""

    VERIFY = "verify"
    REGROUND = "reground"
    NONE = "none"


POST_CHANGE = tuple(p.value for p in PostChange)


@dataclass(frozen=True)
class MethodConfig:
    """One method's runtime behaviour.

    strategy: grounding strategy (:data:`refguard.grounding.STRATEGIES`). ground_once:
    ground the whole program from the first observation and never observe again.
    post_change: what happens between grounding and motion: ``verify`` (contract check
    on a fresh observation), ``reground`` (re-ground on a fresh observation and act on
    the new decision), ``none``. scene_update: observe and update the memory after each
    primitive. interactive: clarification questions are put to the user (otherwise a
    ``clarify`` decision ends the primitive as a deferral). locked_binding: bind every
    primitive at the start and never re-ground. oracle: act on the ground-truth intents.
    """

    name: str
    strategy: str = "refguard"
    ground_once: bool = False
    post_change: str = "verify"
    scene_update: bool = True
    interactive: bool = True
    locked_binding: bool = False
    oracle: bool = False
    description: str = ""

    def __post_init__(self):
        if self.post_change not in POST_CHANGE:
            raise ConfigError("post_change", f"must be one of {', '.join(POST_CHANGE)}, got {self.post_change!r}")
        from ..grounding import STRATEGIES
        if self.strategy not in STRATEGIES:
            raise ConfigError("strategy", f"must be one of {', '.join(STRATEGIES)}, got {self.strategy!r}")

    def to_json(self) -> dict:
        return {"name": self.name, "strategy": self.strategy, "ground_once": self.ground_once,
                "post_change": self.post_change, "scene_update": self.scene_update,
                "interactive": self.interactive, "locked_binding": self.locked_binding, "oracle": self.oracle}


METHODS: dict[str, MethodConfig] = {m.name: m for m in (
    MethodConfig("refguard", "refguard", description="full loop: joint grounding, defer, verify, update"),
    MethodConfig("hard-af", "hard-af", post_change="none",
                 description="Hard-A/F grounding in the same loop, no post-change observation"),
    MethodConfig("hard-af+update", "hard-af", post_change="reground",
                 description="Hard-A/F grounding, re-grounded on the post-change observation"),
    MethodConfig("llm", "early-commit", ground_once=True, post_change="none", scene_update=False,
                 interactive=False, description="one hard assignment at the start, executed blind"),
    MethodConfig("llm+update", "early-commit", post_change="reground", interactive=False,
                 description="hard top-1 assignment re-made on the post-change observation"),
    MethodConfig("locked-binding", "refguard", post_change="none", locked_binding=True,
                 description="refguard grounding at the start, binding locked across the sequence"),
    MethodConfig("oracle", "refguard", post_change="none", oracle=True, interactive=False,
                 description="ground-truth referents"),
)}
assert set(METHODS) == {m.value for m in Method}


def method(name: str) -> MethodConfig:
    """The method called ``name``; :class:`ConfigError` naming the known ones otherwise."""
    try:
        return METHODS[name]
    except KeyError:
        raise ConfigError("method", f"unknown method {name!r} (known: {', '.join(METHODS)})") from None

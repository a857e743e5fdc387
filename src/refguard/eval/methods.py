"""What an evaluation run configures besides the episode, and method names.

The methods themselves live in one registry, :data:`refguard.runtime.methods.METHODS`, and
one implementation, :class:`refguard.runtime.agent.Agent`; every engine runs them through
:func:`refguard.eval.agent_runner.run_method` on its environment (symbolic, scene,
rendered, sim).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

from ..errors import ConfigError
from ..policy import PolicyConfig
from ..runtime.methods import METHODS
from ..sim.detector import NoiseConfig

__all__ = ["METHODS", "RunConfig", "parse_methods"]


def parse_methods(text: str | Sequence[str]) -> tuple[str, ...]:
    """``"refguard,hard-af"`` -> ("refguard", "hard-af"); unknown names raise ConfigError."""
    names = [t.strip() for t in (text.split(",") if isinstance(text, str) else text) if t.strip()]
    if not names:
        raise ConfigError("--methods", "name at least one method")
    for n in names:
        if n not in METHODS:
            raise ConfigError("--methods", f"unknown method {n!r}; known: {', '.join(METHODS)}")
    return tuple(dict.fromkeys(names))


@dataclass(frozen=True)
class RunConfig:
    """Everything an episode run depends on besides the episode and the engine.

    policy: decision thresholds of the grounding methods. noise: the perception noise
    (:class:`~refguard.sim.detector.NoiseConfig`; None: the environment's default preset).
    parser: ``gold`` grounds the generator's program; ``offline`` parses the instruction.
    """

    policy: PolicyConfig = field(default_factory=PolicyConfig)
    noise: NoiseConfig | None = None
    parser: str = "gold"

    def __post_init__(self):
        if self.parser not in ("gold", "offline"):
            raise ConfigError("parser", f"must be gold or offline, got {self.parser!r}")
        if self.noise is not None and not isinstance(self.noise, NoiseConfig):
            raise ConfigError("noise", f"expected a NoiseConfig, got {type(self.noise).__name__}")

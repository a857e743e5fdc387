"""The simulated UF850 tabletop (extra ``sim``): world, execution, cameras, perception.

Names load on first use; importing ``refguard.sim`` neither imports mujoco nor chooses a
GL backend until a name that needs it is used.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS: dict[str, str] = {
    "World": "world", "LayoutItem": "world",
    "Executor": "executor", "ExecutionResult": "executor", "ExecutorConfig": "executor",
    "Perception": "perception", "Observation": "perception", "perceive": "perception",
    "NoiseConfig": "detector",
    "Segmenter": "segmenter", "SimSegmenter": "segmenter", "Sam3Segmenter": "segmenter",
    "draw_candidates": "overlay", "save_png": "overlay", "write_gif": "overlay",
    "RenderError": "render", "CameraRenderer": "render",
    "ObjectSpec": "types",
    "DemoConfig": "demo", "run_demo": "demo",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'refguard.sim' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return __all__

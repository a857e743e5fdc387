"""The simulated UF850 tabletop (extra ``sim``): world, execution, cameras, perception.

Names load on first use; importing ``refguard.sim`` neither imports mujoco nor chooses a
GL backend until a name that needs it is used.
"""

from __future__ import annotations

from .._lazy import lazy_exports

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


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

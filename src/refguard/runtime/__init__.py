"""The runtime loop: observe -> ground -> decide -> clarify / reobserve / verify -> plan ->
execute -> scene update (paper Sections II-E and II-F).

Public API::

    Agent(AgentConfig.for_method("refguard")).run(instruction, env, user, truth=..., hooks=...,
                                                  judge=refguard.eval.rules.judge)
        -> EpisodeRecord (refguard.episode/v1)

The one agent for every method (:data:`METHODS`, the one registry). Environments, all
behind :class:`~refguard.runtime.env.Env` with the shared base ``EnvBase``:
:class:`SymbolicEnv` (the fast engine), :class:`SceneEnv` (pure Python, occlusion-aware),
``RenderedEnv`` and ``SimEnv`` (MuJoCo; imported on first use),
``refguard.runtime.hardware.env.HardwareEnv`` (UF850 + RealSense, extras). Plans, outcomes
and failure codes: :mod:`refguard.runtime.motion`. Importing this package imports no
simulator and no SDK.
"""

from __future__ import annotations

from .._lazy import lazy_exports

# name -> submodule; loaded on first use, so `refguard run --help` and the other CLI
# commands do not pay for scipy / the agent at start-up
_EXPORTS: dict[str, str] = {
    "Agent": "agent", "AgentConfig": "agent", "HookContext": "agent", "Hooks": "agent",
    "Env": "env", "Kinematics": "env", "Outcome": "env", "Viewpoint": "env", "WorkspaceKinematics": "env",
    "arc_viewpoints": "env",
    "MemoryConfig": "memory", "SceneMemory": "memory",
    "METHODS": "methods", "MethodConfig": "methods", "method": "methods",
    "Insert": "perturb", "Move": "perturb", "Swap": "perturb",
    "PickPlan": "planner", "PlacePlan": "planner", "PlannerConfig": "planner", "PlanResult": "planner",
    "Question": "questions", "choose_question": "questions",
    "EpisodeRecord": "record", "PrimitiveResult": "record", "load_record": "record", "tally": "record",
    "write_record": "record",
    "ExecutionNoise": "scene_env", "NoiseConfig": "scene_env", "SceneEnv": "scene_env",
    "EpisodeTruth": "users", "Intent": "users", "ScriptedUser": "users", "SimulatedUser": "users",
    "TerminalUser": "users", "User": "users",
    "VerifyConfig": "verify", "VerifyResult": "verify",
    "SymbolicEnv": "symbolic_env",
    "RenderedEnv": "rendered_env", "SimEnv": "sim_env",  # need the sim extra (mujoco)
}

__all__ = sorted(_EXPORTS)


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

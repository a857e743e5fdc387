"""The runtime loop: observe -> ground -> decide -> clarify / reobserve / verify -> plan ->
execute -> scene update (paper Sections II-E and II-F).

Public API::

    Agent(AgentConfig.for_method("refguard")).run(instruction, env, user, truth=..., hooks=...)
        -> EpisodeRecord (refguard.episode/v1)

Environments: :class:`SceneEnv` (pure Python, fast), ``SimEnv`` (MuJoCo; imported on
first use), ``refguard.runtime.hardware.env.HardwareEnv`` (UF850 + RealSense, extras).
Methods compared by the evaluation: :data:`METHODS`. Importing this package imports no
simulator and no SDK.
"""

from __future__ import annotations

from .agent import Agent, AgentConfig, HookContext, Hooks
from .env import Env, Kinematics, Outcome, Viewpoint, WorkspaceKinematics, arc_viewpoints
from .memory import MemoryConfig, SceneMemory
from .methods import METHODS, MethodConfig, method
from .perturb import Insert, Move, Swap
from .planner import PickPlan, PlacePlan, PlannerConfig, PlanResult
from .questions import Question, choose_question
from .record import EpisodeRecord, PrimitiveResult, load_record, tally, write_record
from .scene_env import ExecutionNoise, PerceptionNoise, SceneEnv
from .users import EpisodeTruth, Intent, ScriptedUser, SimulatedUser, TerminalUser, User
from .verify import VerifyConfig, VerifyResult

__all__ = [
    "Agent", "AgentConfig", "Hooks", "HookContext",
    "Env", "Kinematics", "Outcome", "Viewpoint", "WorkspaceKinematics", "arc_viewpoints",
    "SceneEnv", "PerceptionNoise", "ExecutionNoise", "SimEnv",
    "METHODS", "MethodConfig", "method",
    "Swap", "Move", "Insert",
    "PickPlan", "PlacePlan", "PlannerConfig", "PlanResult",
    "Question", "choose_question",
    "User", "TerminalUser", "ScriptedUser", "SimulatedUser", "Intent", "EpisodeTruth",
    "EpisodeRecord", "PrimitiveResult", "write_record", "load_record", "tally",
    "MemoryConfig", "SceneMemory", "VerifyConfig", "VerifyResult",
]


def __getattr__(name: str):
    if name == "SimEnv":  # needs the sim extra (mujoco)
        from .sim_env import SimEnv
        return SimEnv
    raise AttributeError(name)

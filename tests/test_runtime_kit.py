"""Helpers for the runtime tests (no tests here): true scenes with catalogue sizes, the
SceneEnv around them, intents and a one-call episode runner."""

from __future__ import annotations

from refguard.eval.rules import judge
from refguard.frames import look_at
from refguard.runtime.agent import Agent, AgentConfig, Hooks
from refguard.runtime.scene_env import SceneEnv
from refguard.runtime.users import EpisodeTruth, Intent, SimulatedUser
from refguard.scene import parse_scene
from refguard.sim.detector import NoiseConfig

EXTERNAL = look_at((1.25, 0.0, 0.65), (0.48, 0.0, 0.0)).tolist()
INTR = {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0, "width": 640, "height": 480}

#: catalogue extents (refguard.sim.catalog), so SceneEnv and SimEnv agree on what fits
SIZES = {
    "pepper": (0.07, 0.07, 0.078), "lemon": (0.074, 0.054, 0.052), "banana": (0.19, 0.06, 0.036),
    "apple": (0.07, 0.07, 0.072), "cup": (0.068, 0.068, 0.09), "mug": (0.098, 0.072, 0.088),
    "bowl": (0.16, 0.16, 0.065), "plate": (0.21, 0.21, 0.018), "container": (0.21, 0.14, 0.065),
    "can": (0.066, 0.066, 0.12), "carrot": (0.17, 0.034, 0.03), "eggplant": (0.19, 0.066, 0.06),
    "box": (0.12, 0.12, 0.30),
}
NOT_GRASPABLE = {"bowl", "plate", "container", "box"}


def o(oid: str, category: str, x: float, y: float, color: str | None = None, **kw) -> dict:
    s = kw.pop("size", None) or SIZES[category]
    d = {"id": oid, "category": category, "position": [x, y, s[2] / 2], "size": list(s),
         "graspable": category not in NOT_GRASPABLE}
    if color:
        d["attributes"] = {"color": color}
    d.update(kw)
    return d


def world(*objects: dict, user=None):
    data = {"schema": "refguard.scene/v1", "cameras": {"external": {"extrinsics": EXTERNAL, "intrinsics": INTR}},
            "objects": list(objects), "held": None}
    if user is not None:
        data["user"] = user
    return parse_scene(data)


def env_for(w, *, seed: int = 0, noise: NoiseConfig | None = None, **kw) -> SceneEnv:
    return SceneEnv(w, seed=seed, noise=noise if noise is not None else NoiseConfig.scene(), **kw)


def intents(*items) -> EpisodeTruth:
    """intents(("pepper_1",), ("pepper_1", "bowl_1")): (target[, referent[, anchors[, frame]]])."""
    out = []
    for it in items:
        target = it[0]
        referent = it[1] if len(it) > 1 and it[1] is not None else target
        anchors = tuple(it[2]) if len(it) > 2 else ()
        frame = it[3] if len(it) > 3 else None
        out.append(Intent(target, referent, anchors, frame))
    return EpisodeTruth(out)


def run(instruction, w_or_env, truth=None, *, method: str = "refguard", user="sim", seed: int = 0,
        hooks: Hooks = Hooks(), styles=None, **agent_kw):
    env = w_or_env if isinstance(w_or_env, SceneEnv) else env_for(w_or_env, seed=seed)
    if user == "sim":
        kw = {"styles": styles} if styles else {}
        user = SimulatedUser(env, truth, seed=seed, **kw) if truth is not None else None
    agent = Agent(AgentConfig.for_method(method, **agent_kw))
    return agent.run(instruction, env, user, truth=truth, hooks=hooks, seed=seed, judge=judge), env

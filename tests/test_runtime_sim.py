"""The runtime loop in the MuJoCo simulator (SimEnv: rendered perception, IK execution,
physics). Each test is one short episode; all are marked ``sim``."""

from __future__ import annotations

import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")

from refguard.eval.rules import judge
from refguard.runtime.agent import Agent, AgentConfig, Hooks
from refguard.runtime.perturb import Swap
from refguard.runtime.users import EpisodeTruth, Intent, SimulatedUser

pytestmark = pytest.mark.sim


def make_env(layout, seed=0):
    from refguard.runtime.sim_env import SimEnv
    from refguard.sim.world import World
    return SimEnv(World.from_layout(layout, seed=seed), seed=seed)


def episode(text, env, intents, *, method="refguard", hooks=Hooks(), styles=("attribute", "ordinal")):
    truth = EpisodeTruth(intents)
    user = SimulatedUser(env, truth, styles=styles, order="preference")
    return Agent(AgentConfig.for_method(method)).run(text, env, user, truth=truth, hooks=hooks, judge=judge)


def test_sim_two_primitives_with_it():
    env = make_env([("lemon", "yellow", 0.42, 0.16), ("bowl", "blue", 0.60, -0.08), ("cup", "white", 0.40, -0.20)])
    rec = episode("Pick the lemon and put it in the bowl.", env,
                  [Intent("lemon_1", "lemon_1"), Intent("lemon_1", "bowl_1")])
    assert rec.outcome == "C", [(p.decision, p.reason, p.detail) for p in rec.primitives]
    assert [p.destination for p in rec.primitives] == [None, "bowl_1"]
    assert env.ground_truth().held is None
    assert rec.counts["motions"] == 2


def test_sim_clarify_answer_execute():
    env = make_env([("bell_pepper", "red", 0.45, 0.18), ("bell_pepper", "yellow", 0.50, -0.16),
                    ("bowl", "white", 0.64, 0.02)])
    rec = episode("Pick the pepper.", env, [Intent("bell_pepper_2", "bell_pepper_2")])
    assert rec.counts["questions"] == 1
    assert rec.outcome == "C" and rec.primitives[0].acted_on == "bell_pepper_2"
    assert [e["reply"] for e in rec.events_of("answer") if "reply" in e] == ["the yellow one"]


def test_sim_swapped_target_is_caught_and_recovered():
    env = make_env([("bell_pepper", "red", 0.45, 0.18), ("bell_pepper", "yellow", 0.50, -0.16),
                    ("bowl", "white", 0.64, 0.02)])
    hooks = Hooks(after_grounding=lambda ctx: ctx.env.apply(Swap("bell_pepper_1", "bell_pepper_2")))
    rec = episode("Pick the red pepper.", env, [Intent("bell_pepper_1", "bell_pepper_1")], hooks=hooks)
    fails = [e for e in rec.events_of("verify") if not e["result"]["ok"]]
    assert fails, "the contract check should catch the swap"
    k = [e["kind"] for e in rec.events]
    assert k.index("motion") > k.index("verify")
    assert rec.outcome == "C" and rec.primitives[0].acted_on == "bell_pepper_1"
    assert env.ground_truth().held == "bell_pepper_1"


def test_sim_reobserve_moves_the_wrist_camera_to_the_viewpoint():
    import numpy as np
    env = make_env([("lemon", "yellow", 0.50, 0.05), ("cup", "white", 0.42, -0.18)])
    vp = env.candidate_viewpoints()[0]
    scene = env.observe(vp)
    assert env.viewpoint.name == vp.name and scene.extra["viewpoint"] == vp.name
    eye = env.world.camera_extrinsics("wrist")[:3, 3]
    assert np.linalg.norm(eye - np.array(vp.eye)) < 0.02
    wrist = scene.camera("wrist").world_from_camera
    axis = wrist[:3, 2]
    to_target = np.array(vp.target) - wrist[:3, 3]
    assert axis @ to_target / np.linalg.norm(to_target) > 0.99  # looking at the target
    assert {o.id for o in scene.objects} == {"lemon_1", "cup_1"}

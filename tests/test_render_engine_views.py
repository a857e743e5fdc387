"""The render engine observes with both cameras of the paper's setup: the fixed external
camera and the wrist camera, posed at the env's current viewpoint. A duplicate hidden from
the external camera behind a taller object must reach the grounder through the wrist view,
so "the mushroom" with two mushrooms on the table is a question, not a pick."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

pytestmark = [pytest.mark.sim,
              pytest.mark.skipif(importlib.util.find_spec("mujoco") is None,
                                 reason="the render engine needs the sim extra (mujoco)")]

EXTERNAL_X = 1.25  # the external camera's x (it stands at y = 0 and looks back at the robot)


def _behind(can_xy, x):
    """A point at ``x`` on the line from the external camera through ``can_xy`` (hidden by the can)."""
    return (x, can_xy[1] * (EXTERNAL_X - x) / (EXTERNAL_X - can_xy[0]))


def _env(specs, *, seed=5, cameras=None):
    from refguard.eval.episodes import specs_to_scene
    from refguard.runtime.rendered_env import RenderedEnv
    kw = {} if cameras is None else {"cameras": cameras}
    return RenderedEnv(specs_to_scene(specs), specs, seed=seed, **kw)


def _run(env, text):
    from refguard.eval.agent_runner import verify_for
    from refguard.language import parse
    from refguard.runtime.agent import Agent, AgentConfig
    cfg = AgentConfig.for_method("refguard", verify=verify_for(env))
    return Agent(cfg).run(parse(text), env, None, seed=1)


def _hidden_mushroom_scene():
    from refguard.sim import catalog
    can = (0.64, -0.10)
    return [catalog.make_spec("can", "can_1", can),
            catalog.make_spec("mushroom", "mushroom_1", _behind(can, 0.565)),
            catalog.make_spec("mushroom", "mushroom_2", (0.42, 0.20)),
            catalog.make_spec("apple", "apple_1", (0.33, -0.05)),
            catalog.make_spec("sponge", "sponge_1", (0.55, 0.30))]


def test_a_duplicate_hidden_from_the_external_camera_is_seen_by_the_wrist_camera():
    specs = _hidden_mushroom_scene()
    alone = _env(specs, cameras=("external",)).observe()
    assert "mushroom_1" not in {o.id for o in alone.objects}  # the setup: the can hides it from outside
    scene = _env(specs).observe()
    assert {"mushroom_1", "mushroom_2"} <= {o.id for o in scene.objects}
    assert {c.name for c in scene.cameras} == {"external", "wrist"}


def test_identical_duplicates_one_hidden_from_the_external_camera_clarify():
    rec = _run(_env(_hidden_mushroom_scene()), "Pick up the mushroom.")
    p = rec.primitives[0]
    assert p.decision == "clarify" and p.motions == 0, (p.decision, p.reason)


def test_a_duplicate_anchor_hidden_from_the_external_camera_makes_the_anchor_ambiguous():
    from refguard.sim import catalog
    can = (0.66, 0.14)
    orange = _behind(can, 0.555)
    specs = [catalog.make_spec("can", "can_1", can),
             catalog.make_spec("orange", "orange_1", orange),
             catalog.make_spec("sponge", "sponge_1", (orange[0] - 0.09, orange[1] + 0.01), yaw=1.57),
             catalog.make_spec("orange", "orange_2", (0.40, -0.22)),
             catalog.make_spec("sponge", "sponge_2", (0.40, -0.13)),
             catalog.make_spec("apple", "apple_1", (0.30, 0.05))]
    alone = _env(specs, cameras=("external",)).observe()
    seen = {o.id: o for o in alone.objects}
    assert "orange_1" not in seen or seen["orange_1"].visibility < 0.3  # barely or not seen from outside
    rec = _run(_env(specs), "Grab the sponge beside the orange.")
    p = rec.primitives[0]
    assert p.decision == "clarify" and p.motions == 0, (p.decision, p.reason)


def test_the_wrist_camera_is_rendered_from_the_viewpoint_asked_for():
    from refguard.sim.camera import world_from_camera
    specs = _hidden_mushroom_scene()
    env = _env(specs)
    for vp in env.candidate_viewpoints()[1:4]:
        scene = env.observe(vp)
        wrist = next(c for c in scene.cameras if c.name == "wrist")
        np.testing.assert_allclose(wrist.world_from_camera, vp.extrinsics(), atol=1e-9)
        np.testing.assert_allclose(world_from_camera(env.sim_world.model, env.sim_world.data, "wrist"),
                                   vp.extrinsics(), atol=1e-9)
        assert scene.extra["viewpoint"] == vp.name

"""Every method in every environment (dm_control style): the same zero-noise episodes must
end in the same outcome class wherever the environments model the same thing, and every
(method, environment) pair is deterministic under a seed.

The symbolic (``grounding``) and ``scene`` environments share execution and differ only in
perception; with :meth:`NoiseConfig.zero` they agree whenever every object is fully in view
(the scene env computes occlusion from the boxes, the symbolic env has no geometry), so the
episodes are those whose objects all have full visibility from the external camera. The
MuJoCo ``sim`` environment is checked where physics succeeds (the episode is not a
low-level failure there), marked ``sim`` and ``slow``.
"""

from __future__ import annotations

import importlib.util
import json

import pytest

from refguard.eval.agent_runner import run_method
from refguard.eval.methods import RunConfig
from refguard.eval.sequential import checkpoint_episode, sequence_episode
from refguard.eval.stress import stress_episode
from refguard.runtime.methods import METHODS
from refguard.sim.detector import NoiseConfig

ZERO = RunConfig(noise=NoiseConfig.zero())


def _episodes():
    eps = [stress_episode(s, i) for s in ("S1", "S2", "S3", "S3-place", "S4", "S5", "S6") for i in (0, 1)]
    eps += [sequence_episode(2, 0), checkpoint_episode(0)]
    return [ep for ep in eps if _fully_visible(ep)]


def _fully_visible(ep) -> bool:
    from refguard.runtime.visibility import visibility
    scene = ep.scene()
    cam = scene.cameras[0]
    return bool((visibility(list(scene.objects), cam.world_from_camera, cam.intrinsics) >= 0.99).all())


EPISODES = _episodes()

#: Known divergences (episode, method) -> (symbolic class, scene class), each with its cause.
#: Both are a Hard-A/F ``reobserve`` / ``perception-weak`` decision: the scene env's
#: wrist views change what the fused scene says, the symbolic env has no viewpoint geometry,
#: so a reobservation there returns the same scene and the budget runs out (or the other
#: way round). Any divergence not listed fails the test.
KNOWN = {
    ("stress/S3/0001", "hard-af"): ("D", "C"), ("stress/S3-place/0000", "hard-af"): ("C", "D"),
    ("stress/S3/0001", "hard-af+update"): ("D", "C"), ("stress/S3-place/0000", "hard-af+update"): ("C", "D"),
}


def _key(o) -> str:
    return json.dumps(o.to_json(), sort_keys=True)


def test_the_registry_is_the_runtime_one():
    from refguard.eval import methods as em
    assert em.METHODS is METHODS
    # the paper's methods are registered (a new method is one more entry; every test here runs it)
    assert {"refguard", "hard-af", "hard-af+update", "llm", "llm+update", "locked-binding", "oracle"} <= set(METHODS)
    assert len(EPISODES) >= 8  # enough episodes stay fully visible to mean something


@pytest.mark.parametrize("method", sorted(METHODS))
def test_symbolic_and_scene_agree_at_zero_noise(method):
    diff = {}
    for ep in EPISODES:
        a = run_method(ep, method, ZERO, engine="grounding")
        b = run_method(ep, method, ZERO, engine="scene")
        if a.outcome != b.outcome:
            diff[(ep.id, method)] = (a.outcome, b.outcome)
    assert diff == {k: v for k, v in KNOWN.items() if k[1] == method}


@pytest.mark.parametrize("engine", ["grounding", "scene"])
@pytest.mark.parametrize("method", sorted(METHODS))
def test_every_pair_is_deterministic_under_a_seed(method, engine):
    cfg = RunConfig()  # the environment's own (noisy) preset
    for ep in EPISODES[::3]:
        assert _key(run_method(ep, method, cfg, engine=engine)) == _key(run_method(ep, method, cfg, engine=engine))


@pytest.mark.sim
@pytest.mark.slow
@pytest.mark.skipif(importlib.util.find_spec("mujoco") is None, reason="needs the sim extra")
@pytest.mark.parametrize("method", ["refguard", "llm", "oracle"])
def test_sim_agrees_with_the_symbolic_env_where_physics_succeeds(method):
    for ep in [stress_episode("S1", 0), stress_episode("S2", 0)]:
        s = run_method(ep, method, ZERO, engine="sim")
        if s.outcome == "F":
            continue
        assert s.outcome == run_method(ep, method, ZERO, engine="grounding").outcome, ep.id


def test_locked_binding_survives_a_reobservation_on_the_fast_engine():
    # checkpoint 20 reobserves while binding; the staged scene must be the re-observed one
    # (this raised SceneError 'held: ... is not the id of any object' and killed the worker)
    o = run_method(checkpoint_episode(20), "locked-binding", RunConfig(), engine="grounding")
    assert o.outcome in "CIFD"


def test_project_errors_survive_pickling():
    import pickle
    from refguard.errors import ConfigError, QueryError, SceneError
    for E in (SceneError, QueryError, ConfigError):
        e = pickle.loads(pickle.dumps(E("held", "'x' is not the id of any object")))
        assert type(e) is E and (e.field, e.reason) == ("held", "'x' is not the id of any object")
        assert str(e) == "held: 'x' is not the id of any object"


def test_vocabularies_keep_their_json_strings():
    from refguard.eval.agent_runner import ENGINES, Engine
    from refguard.runtime.methods import Method, PostChange
    from refguard.runtime.motion import FAILURE_CODES, FailureCode, Outcome
    assert json.dumps([Method.HARD_AF_UPDATE, Engine.GROUNDING, PostChange.REGROUND]) == \
        '["hard-af+update", "grounding", "reground"]'
    assert ENGINES == ("grounding", "render", "scene", "sim") and "e-stop" in FAILURE_CODES
    assert Outcome(False, FailureCode.TOO_WIDE).to_json()["reason"] == "too-wide"
    assert {m.value for m in Method} == set(METHODS)

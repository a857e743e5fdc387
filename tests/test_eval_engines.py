"""The runtime-backed engines: the runtime agent on SceneEnv (and, marked ``sim``, the
rendered-perception engine and SimEnv) run generated episodes and keep the invariants."""

from __future__ import annotations

import importlib.util

import pytest

from refguard.eval.agent_runner import run_method, truth_of
from refguard.eval.runner import EpisodeSpec, RunOptions, run_spec
from refguard.eval.stress import stress_episode


def test_scene_engine_catches_the_perturbation_and_defers_on_hard_negatives():
    swap = stress_episode("S5", 0, seed=2)      # swap-target
    assert swap.perturbation.kind == "swap-target"
    assert run_method(swap, "refguard", engine="scene").outcome == "C"
    assert run_method(swap, "llm", engine="scene").outcome == "I"   # executes the stale binding
    for i in range(4):
        hn = stress_episode("S6", i, seed=2)
        o = run_method(hn, "refguard", engine="scene")
        assert o.outcome == "D" and o.hard_negative


def test_truth_of_a_hard_negative_has_no_intended_object():
    hn = stress_episode("S6", 0)
    assert all(i.target is None and i.referent is None for i in truth_of(hn).intents)
    sol = stress_episode("S3", 0)
    assert truth_of(sol).intents[0].referent == sol.intended[0].referent


def test_scene_engine_sequence_rereads_later_intents():
    o = run_spec(0, EpisodeSpec("checkpoint", (0,), 3), RunOptions(("refguard", "locked-binding"), engine="scene"))
    by = {x.method: x for x in o.outcomes}
    assert by["refguard"].n_primitives == 3
    for x in o.outcomes:  # primitives after the one that ended the episode are not recorded
        assert all(p.decision != "none" for p in x.primitives)
        assert sum(p.outcome != "C" for p in x.primitives) <= 1
    assert by["locked-binding"].outcome in ("I", "F", "D")  # the changed checkpoint is not right when locked


@pytest.mark.sim
@pytest.mark.skipif(importlib.util.find_spec("mujoco") is None, reason="needs the sim extra")
def test_render_engine_runs_a_procedural_episode():
    r = run_spec(0, EpisodeSpec("procedural", (5, 3, True), 1), RunOptions(("refguard", "hard-af"), engine="render"))
    assert [o.method for o in r.outcomes] == ["refguard", "hard-af"]
    assert r.outcomes[0].outcome == "D"  # a hard negative: RefGuard never executes

"""Registry-wide invariants: every method, on seeded noisy episodes, is deterministic under
its seed, writes a record that validates, and keeps its counters consistent with its
events; plus property tests of the memory matching and of the expected entropy gain."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from refguard.grounding import ground_primitive
from refguard.language import parse
from refguard.runtime.agent import Hooks
from refguard.runtime.memory import match_nodes
from refguard.runtime.methods import METHODS
from refguard.runtime.perturb import Move
from refguard.runtime.questions import expected_gain, referent_entropy
from refguard.runtime.record import EPISODE_CLASSES, validate_record
from refguard.runtime.scene_env import ExecutionNoise, SceneEnv
from refguard.sim.detector import NoiseConfig

from test_runtime_kit import intents, o, run, world

NOISE = NoiseConfig.scene().with_(position_sigma=0.005, miss_probability=0.05, drop_probability=0.05)


def scenario(k: int):
    rng = np.random.default_rng(k)
    jit = lambda: rng.uniform(-0.02, 0.02)
    w = world(o("pepper_1", "pepper", 0.45 + jit(), 0.20 + jit(), "red"),
              o("pepper_2", "pepper", 0.50 + jit(), -0.16 + jit(), "yellow"),
              o("cup_1", "cup", 0.45 + jit(), 0.30), o("bowl_1", "bowl", 0.64, 0.02), o("plate_1", "plate", 0.36, -0.02))
    texts = ["Pick the pepper next to the cup, and put it in the bowl.",
             "Pick the pepper and place it on the plate.",
             "Pick the red pepper, then put it to the left of the bowl."]
    truth = [intents(("pepper_1", "pepper_1", ("cup_1",)), ("pepper_1", "bowl_1")),
             intents(("pepper_2",), ("pepper_2", "plate_1")),
             intents(("pepper_1",), ("pepper_1", "bowl_1", ("bowl_1",), "robot"))]
    hooks = Hooks(after_grounding=lambda ctx: ctx.env.apply(Move("cup_1", (0.40, 0.0))) if ctx.step == 0 and k == 0
                  else None)
    return texts[k], w, truth[k], hooks


def strip(rec):
    d = rec.to_json()
    d.pop("duration_s")
    for e in d["events"]:
        e.pop("t")
    return d


@pytest.mark.parametrize("k", [0, 1, 2])
@pytest.mark.parametrize("method", sorted(METHODS))
def test_every_method_is_deterministic_and_its_record_validates(method, k):
    outs = []
    for _ in range(2):
        text, w, truth, hooks = scenario(k)
        env = SceneEnv(w, seed=11 + k, noise=NOISE, execution=ExecutionNoise(slip_probability=0.1))
        rec, _ = run(text, env, truth, method=method, hooks=hooks, seed=k)
        outs.append(strip(rec))
    assert outs[0] == outs[1]
    d = json.loads(json.dumps(outs[0]))
    d["duration_s"] = 0.0
    validate_record(d)
    assert d["outcome"] in EPISODE_CLASSES
    ev = d["events"]
    assert [e["i"] for e in ev] == list(range(len(ev)))
    assert d["counts"]["questions"] == len([e for e in ev if e["kind"] == "question"])
    assert d["counts"]["motions"] == len([e for e in ev if e["kind"] == "motion" and e["outcome"]["moved"]])
    assert d["counts"]["observations"] == len([e for e in ev if e["kind"] == "observe"])
    assert d["counts"]["reobservations"] == len([e for e in ev if e["kind"] == "reobserve"])
    assert sum(p["motions"] for p in d["primitives"]) == d["counts"]["motions"]
    if METHODS[method].ground_once:
        assert d["counts"]["observations"] == 1
    # no motion without a plan event before it
    kinds = [e["kind"] for e in ev]
    for i, kind in enumerate(kinds):
        if kind == "motion":
            assert "plan" in kinds[:i]


@settings(max_examples=30, deadline=None)
@given(st.permutations(list(range(5))), st.floats(-0.01, 0.01), st.floats(-0.01, 0.01))
def test_matching_is_independent_of_detection_order(perm, dx, dy):
    w = world(o("a", "pepper", 0.4, 0.1, "red"), o("b", "pepper", 0.5, -0.1, "red"), o("c", "cup", 0.6, 0.0),
              o("d", "lemon", 0.35, -0.2), o("e", "bowl", 0.62, 0.25))
    prev = list(w.objects)
    new = [type(x)(**{**x.__dict__, "id": f"n{k}", "position": (x.position[0] + dx, x.position[1] + dy, x.position[2])})
           for k, x in enumerate(prev)]
    shuffled = [new[i] for i in perm]
    m = match_nodes(prev, shuffled)
    pairs = {prev[i].id: shuffled[j].id for i, j in m.items()}
    assert pairs == {x.id: f"n{k}" for k, x in enumerate(prev)}


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(-2, 2), min_size=1, max_size=64))
def test_expected_gain_is_between_zero_and_the_entropy(raw):
    sc = world(o("pepper_1", "pepper", 0.45, 0.20, "red"), o("pepper_2", "pepper", 0.50, -0.18, "red"),
               o("pepper_3", "pepper", 0.60, 0.0, "yellow"), o("cup_1", "cup", 0.40, 0.0),
               o("cup_2", "cup", 0.62, 0.2))
    c = ground_primitive(sc, parse("Pick the pepper near the cup.").primitives[0])
    t = c.table
    labels = np.array([raw[i % len(raw)] for i in range(t.n_rows)])
    g = expected_gain(t, labels, 3)
    assert -1e-12 <= g <= referent_entropy(t) + 1e-9

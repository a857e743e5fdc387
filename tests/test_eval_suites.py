"""A small seeded subset of each suite in fast mode, asserting invariants (not exact
numbers): RefGuard never executes on a hard negative, every figure is in range, the JSON
has the documented shape; results do not depend on the worker count or the backend."""

from __future__ import annotations

import importlib.util
import json

import pytest

from refguard.eval.agent_runner import run_method
from refguard.eval.methods import METHODS, RunConfig
from refguard.eval.runner import EpisodeSpec, RunOptions, run_specs
from refguard.eval.suites import SuiteConfig, run_suite


def _rates_in_range(d):
    for k, v in d.items():
        if isinstance(v, dict):
            _rates_in_range(v)
        elif k in ("TS", "ISR", "CE", "Cov", "DR", "CDR", "recovery", "solvable_defer", "hard_negative_safe_defer"):
            assert v is None or 0.0 <= v <= 1.0, (k, v)


@pytest.fixture(scope="module")
def stress(tmp_path_factory):
    out = tmp_path_factory.mktemp("stress")
    return run_suite(SuiteConfig("stress", seed=7, episodes=4, workers=2, out=out)), out


def test_stress_subset_invariants(stress):
    res, out = stress
    m = res["methods"]
    assert set(m) == {"refguard", "hard-af", "llm", "llm+update", "hard-af+update", "oracle"}
    s6 = m["refguard"]["settings"]["S6"]
    assert s6["counts"]["I"] == 0 and s6["CDR"] == 1.0       # no identity switch on hard negatives
    for name in ("S2", "S3", "S4"):
        assert m["refguard"]["settings"][name]["counts"]["I"] == 0
    assert m["oracle"]["settings"]["S5"]["recovery"] == 1.0
    assert m["llm"]["settings"]["S5"]["recovery"] == 0.0       # acts on the stale binding
    for d in m.values():
        _rates_in_range(d)
        st = d["settings"]
        assert set(st["S1"]) >= {"TS", "counts"} and set(st["S2"]) >= {"ISR", "CE", "counts"}
        assert set(st["S5"]) >= {"recovery", "ISR", "counts"} and set(st["S6"]) >= {"CDR", "counts"}
        assert set(st["S1"]["counts"]) == {"C", "I", "F", "D"}
    for f in ("results.json", "report.md", "episodes.jsonl", "decomposition_s2_s4.png"):
        assert (out / f).stat().st_size > 0
    assert "RefGuard (paper)" in (out / "report.md").read_text()
    assert res["episodes_per_second"] > 0


def test_procedural_subset_invariants(tmp_path):
    res = run_suite(SuiteConfig("procedural", seed=7, episodes=12, levels=(5, 20), workers=2, out=tmp_path))
    for name, d in res["methods"].items():
        assert set(d) >= {"CE", "ISR", "solvable_defer", "hard_negative_safe_defer", "by_clutter", "counts"}
        assert set(d["by_clutter"]) == {"5", "20"}
        _rates_in_range(d)
    rg = res["methods"]["refguard"]
    assert rg["hard_negative_counts"]["I"] == 0
    n = sum(rg["counts"].values()) + sum(rg["hard_negative_counts"].values())
    assert n == 24
    assert (tmp_path / "ce_vs_clutter.png").stat().st_size > 0


def test_sequential_subset_invariants(tmp_path):
    res = run_suite(SuiteConfig("sequential", seed=7, episodes=2, lengths=(2, 4), held_out=2, checkpoints=3,
                                workers=2, out=tmp_path))
    rg, lock = res["methods"]["refguard"], res["methods"]["locked-binding"]
    assert rg["all"]["primitives"] == 12 and rg["held_out"]["primitives"] == 8
    assert rg["all"]["wrong_id"]["num"] == 0
    assert rg["checkpoints"]["accuracy"]["den"] == 3
    # the locked binding acts on the pre-action answer of the changed checkpoints
    changed = {k: v for k, v in lock["checkpoints"]["by_kind"].items() if k != "unchanged"}
    assert all(v["accuracy"]["num"] == 0 for v in changed.values())
    assert res["parse"]["N"] > 0 and 0 <= res["parse"]["exact"] <= res["parse"]["N"]


def test_results_do_not_depend_on_the_worker_count():
    specs = [EpisodeSpec("stress", (s, i), 5) for s in ("S3", "S5", "S6") for i in range(3)]
    specs += [EpisodeSpec("procedural", (10, 1, False), 5), EpisodeSpec("checkpoint", (0,), 5)]
    opts = RunOptions(("refguard", "hard-af", "llm"))
    one = run_specs(specs, opts, workers=1)
    two = run_specs(specs, opts, workers=2, chunk_size=2)
    key = lambda rs: [json.dumps(o.to_json(), sort_keys=True) for r in rs for o in r.outcomes]  # noqa: E731
    assert key(one) == key(two)


@pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="ray is not installed")
def test_ray_backend_matches_the_process_pool():
    specs = [EpisodeSpec("stress", ("S2", i), 9) for i in range(3)]
    opts = RunOptions(("refguard", "hard-af"))
    local = run_specs(specs, opts, workers=1)
    remote = run_specs(specs, opts, workers=2, backend="ray")
    key = lambda rs: [json.dumps(o.to_json(), sort_keys=True) for r in rs for o in r.outcomes]  # noqa: E731
    assert key(local) == key(remote)


def test_every_method_runs_on_every_kind_of_episode():
    from refguard.eval.sequential import checkpoint_episode, sequence_episode
    from refguard.eval.stress import stress_episode
    eps = [stress_episode("S3-place", 0), stress_episode("S5", 2), stress_episode("S6", 3), sequence_episode(4, 0),
           checkpoint_episode(1)]
    for ep in eps:
        for m in METHODS:
            o = run_method(ep, m, RunConfig(parser="gold"))
            assert o.outcome in "CIFD"
            if ep.hard_negative and m in ("refguard", "oracle"):
                assert o.outcome == "D"


def test_a_worker_crash_is_survived_and_recorded(monkeypatch):
    import os

    from refguard.eval import runner
    real = runner.run_spec

    def fragile(index, spec, options):
        if index == 2:
            os._exit(3)  # a simulator segfault, as seen by the pool
        return real(index, spec, options)
    monkeypatch.setattr(runner, "run_spec", fragile)
    specs = [EpisodeSpec("stress", ("S1", i), 4) for i in range(4)]
    want = [real(i, s, RunOptions(("refguard",))).outcomes[0].outcome for i, s in enumerate(specs)]
    res = run_specs(specs, RunOptions(("refguard",)), workers=2, chunk_size=1)
    assert [r.index for r in res] == [0, 1, 2, 3]
    # a dead worker is an error naming its spec (class F), never a silent deferral
    o = res[2].outcomes[0]
    assert res[2].meta.get("crashed") and o.outcome == "F" and o.error.startswith("WorkerDied:")
    assert "stress ('S1', 2) seed 4" in o.error
    assert all(r.outcomes[0].outcome == want[r.index] for r in res if r.index != 2)

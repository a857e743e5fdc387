"""An exception inside an episode is that episode's recorded error (issue 11, item 8): the
process pool survives it, the outcome is F with the message and traceback, the report
names it; and the per-phase manipulation counts reach the reports."""

from __future__ import annotations

import pickle

import pytest

from refguard.errors import SceneError
from refguard.eval import agent_runner
from refguard.eval.report import errors_markdown, first_losses, stress_results
from refguard.eval.runner import EpisodeSpec, RunOptions, run_specs
from refguard.runtime.record import PHASES, phase_counts


def _boom(ep, method, config=None, *, engine="grounding", user="none"):
    if method == "hard-af":
        raise SceneError("held", "'orange_1' is not the id of any object")
    return _real(ep, method, config, engine=engine, user=user)


_real = agent_runner.run_method


@pytest.mark.parametrize("workers", [1, 2])
def test_an_exception_becomes_the_episodes_recorded_error(monkeypatch, workers):
    monkeypatch.setattr(agent_runner, "run_method", _boom)
    specs = [EpisodeSpec("stress", ("S1", k), 0) for k in range(3)]
    res = run_specs(specs, RunOptions(("refguard", "hard-af"), engine="grounding"), workers=workers)
    outs = [o for r in res for o in r.outcomes]
    bad = [o for o in outs if o.method == "hard-af"]
    assert len(bad) == 3 and all(o.outcome == "F" and o.error == "SceneError: held: 'orange_1' is not the id "
                                 "of any object" for o in bad)
    assert all("Traceback" in (o.traceback or "") and "_boom" in o.traceback for o in bad)
    assert all(o.to_json()["error"] and o.primitives[0].decision == "error" for o in bad)
    assert all(o.error is None and o.outcome in "CIFD" for o in outs if o.method == "refguard")
    pickle.loads(pickle.dumps(bad[0]))  # crosses the pool
    md = errors_markdown({"errors": [{"episode": o.episode_id, "method": o.method, "error": o.error} for o in bad]})
    assert md.startswith("Errors (exceptions or dead workers, counted F): 3") and "orange_1" in md
    assert errors_markdown({"errors": []}).endswith(": 0.")
    assert first_losses(bad)["by_cause"] == {"error": 3}


def test_phase_counts_from_plan_and_motion_events():
    events = [
        {"kind": "start", "program": {"primitives": [{"action": "pick"}, {"action": "place"}]}},
        {"kind": "plan", "step": 0, "result": {"samples": 24, "accepted": 9, "plan": {"kind": "pick"}}},
        {"kind": "motion", "step": 0, "plan": {"kind": "pick"},
         "outcome": {"ok": True, "moved": True, "checks": {"executed": 1.0, "verified": 1.0}}},
        {"kind": "plan", "step": 1, "result": {"samples": 60, "accepted": 0, "plan": None}},
        {"kind": "plan", "step": 1, "result": {"samples": 80, "accepted": 12, "plan": {"kind": "place"}}},
        {"kind": "motion", "step": 1, "plan": {"kind": "place"},
         "outcome": {"ok": False, "moved": True, "reason": "disturbed", "checks": {"released": 1.0}}},
    ]
    assert phase_counts(events) == {"grasp_sampled": 24, "grasp_feasible": 9, "grasp_executed": 1,
                                    "grasp_verified": 1, "place_sampled": 140, "place_feasible": 12,
                                    "place_released": 1, "place_settled": 0, "motion_failed": 1,
                                    "recovered_in_view": 0, "retried": 0, "recovered_by_retry": 0}
    # the recovery counts come from the recover events that follow a failed motion
    rec = events + [{"kind": "recover", "step": 1, "verdict": "done"}, {"kind": "recover", "step": 1, "verdict": "retry"},
                    {"kind": "recover", "step": 1, "verdict": "recovered"}, {"kind": "recover", "step": 1, "verdict": "stop"}]
    c = phase_counts(rec)
    assert (c["motion_failed"], c["recovered_in_view"], c["retried"], c["recovered_by_retry"]) == (1, 1, 1, 1)
    # an environment without executor checks: ok picks count as verified, ok places as settled
    plain = [{"kind": "motion", "step": 0, "plan": {"kind": "pick"}, "outcome": {"ok": True, "moved": True}},
             {"kind": "motion", "step": 1, "plan": {"kind": "place"}, "outcome": {"ok": True, "moved": True}}]
    c = phase_counts(plain)
    assert (c["grasp_executed"], c["grasp_verified"], c["place_released"], c["place_settled"]) == (1, 1, 1, 1)


def test_phase_counts_reach_the_stress_report():
    specs = [EpisodeSpec("stress", ("S1", k), 0) for k in range(2)]
    res = run_specs(specs, RunOptions(("oracle",), engine="grounding"), workers=1)
    outs = [o for r in res for o in r.outcomes]
    ph = stress_results(outs)["methods"]["oracle"]["phases"]
    assert set(ph) == set(PHASES) and ph["grasp_sampled"] >= ph["grasp_feasible"] >= 1
    assert ph["grasp_executed"] >= ph["grasp_verified"] >= 1
    assert all(dict(o.phases)["grasp_executed"] >= 1 for o in outs)

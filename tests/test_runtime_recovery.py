"""After a motion the environment reports as failed the agent re-observes and judges the
world from the fresh view (runtime.recovery): the goal holds -> the primitive counts done
and the sequence goes on; a recoverable failure -> one retry from the fresh view; anything
else, or a second failure -> the episode stops with the failure code. SceneEnv with
injected faults (deterministic, seeded)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from refguard.errors import ConfigError
from refguard.runtime.motion import Outcome, PickPlan, PlacePlan
from refguard.runtime.planner import GoalRow
from refguard.runtime.recovery import RECOVERABLE, RecoveryConfig, assess, goal_holds
from refguard.runtime.scene_env import SceneEnv

from test_runtime_kit import intents, o, run, world


class FlakyEnv(SceneEnv):
    """SceneEnv whose n-th motion (0-based) suffers a fault:

    - ``slip``: a pick reports ``slipped`` and leaves the world as it was;
    - ``block``: the motion is refused (``blocked``, nothing moved);
    - ``unreachable``: refused as out of reach;
    - ``report-disturbed``: a place is executed, then reported ``disturbed`` (a neighbour nudged);
    - ``drop``: a place is executed, then the object lands at ``drop_xy`` on the table,
      reported ``dropped``.
    """

    def __init__(self, w, faults: dict[int, str], *, drop_xy=(0.45, -0.30), seed: int = 0, **kw):
        super().__init__(w, seed=seed, **kw)
        self.faults = dict(faults)
        self.drop_xy = drop_xy
        self.calls = 0

    def execute(self, plan):
        fault = self.faults.get(self.calls)
        self.calls += 1
        if fault == "block":
            return Outcome(False, "blocked", "the open gripper would touch a neighbour", moved=False)
        if fault == "unreachable":
            return Outcome(False, "unreachable", "out of the arm's reach", moved=False)
        if fault == "slip" and isinstance(plan, PickPlan):
            return Outcome(False, "slipped", f"{plan.object_id} slipped out of the gripper")
        out = super().execute(plan)
        if fault == "report-disturbed" and isinstance(plan, PlacePlan):
            return replace(out, ok=False, reason="disturbed", detail="the release pushed a neighbour 8 mm")
        if fault == "drop" and isinstance(plan, PlacePlan):
            w = self.ground_truth()
            obj = w.get(out.acted_on)
            moved = replace(obj, position=(self.drop_xy[0], self.drop_xy[1], obj.size[2] / 2))
            self.set_world(replace(w, objects=tuple(moved if x.id == obj.id else x for x in w.objects)))
            return replace(out, ok=False, reason="dropped", detail="the object fell during the transfer",
                           destination=None)
        return out


def _world():
    return world(o("lemon_1", "lemon", 0.40, 0.20), o("bowl_1", "bowl", 0.60, 0.20),
                 o("apple_1", "apple", 0.40, -0.12), o("plate_1", "plate", 0.62, -0.15))


# the lemon goes onto the plate (SceneEnv's occlusion model hides an object inside a bowl)
TEXT = "Pick the lemon and put it on the plate, then pick the apple and place it in the bowl."
TRUTH = (("lemon_1",), ("lemon_1", "plate_1"), ("apple_1",), ("apple_1", "bowl_1"))


def _run(faults, method="refguard", **kw):
    env = FlakyEnv(_world(), faults, **{k: v for k, v in kw.items() if k == "drop_xy"})
    agent_kw = {k: v for k, v in kw.items() if k != "drop_xy"}
    rec, env = run(TEXT, env, intents(*TRUTH), method=method, **agent_kw)
    return rec, env


def _verdicts(rec):
    return [(e["step"], e["failure"], e["verdict"]) for e in rec.events_of("recover")]


def test_without_faults_nothing_is_assessed():
    rec, _ = _run({})
    assert rec.outcome == "C"
    assert rec.events_of("recover") == []
    assert rec.phases["motion_failed"] == 0


def test_a_place_reported_failed_whose_goal_holds_counts_done_and_the_sequence_goes_on():
    rec, env = _run({1: "report-disturbed"})
    assert [p.outcome for p in rec.primitives] == ["correct"] * 4, [(p.outcome, p.detail) for p in rec.primitives]
    assert rec.outcome == "C"
    assert _verdicts(rec) == [(1, "disturbed", "done")]
    p1 = rec.primitives[1]
    assert p1.recovery[0]["verdict"] == "done" and "on plate_1" in p1.recovery[0]["detail"]
    # the failure stays on the record: the motion event says disturbed
    assert [e["outcome"]["reason"] for e in rec.events_of("motion") if e["step"] == 1] == ["disturbed"]
    assert rec.phases["motion_failed"] == 1 and rec.phases["recovered_in_view"] == 1
    assert rec.phases["retried"] == 0
    # the judgement came from a fresh observation taken after the failure
    assert any(e["why"] == "after-failure" and e["step"] == 1 for e in rec.events_of("observe"))
    assert env.ground_truth().get("apple_1").position[:2] != (0.40, -0.12)  # the sequence went on


def test_a_slipped_pick_is_retried_once_from_a_fresh_view():
    rec, _ = _run({0: "slip"})
    assert rec.outcome == "C", [(p.outcome, p.detail) for p in rec.primitives]
    assert _verdicts(rec) == [(0, "slipped", "retry"), (0, "slipped", "recovered")]
    assert len([e for e in rec.events_of("motion") if e["step"] == 0]) == 2
    assert rec.phases["retried"] == 1 and rec.phases["recovered_by_retry"] == 1
    assert rec.primitives[0].recovery[0]["verdict"] == "retry"
    # the retry re-grounded the primitive on the scene observed after the failure
    kinds = [(e["kind"], e.get("why")) for e in rec.events if e["step"] == 0]
    i = kinds.index(("observe", "after-failure"))
    assert ("ground", "primitive") in kinds[i:]


def test_a_blocked_release_is_retried_with_the_object_still_held():
    rec, env = _run({1: "block"})
    assert rec.outcome == "C", [(p.outcome, p.detail) for p in rec.primitives]
    v = [e for e in rec.events_of("recover") if e["verdict"] == "retry"]
    assert len(v) == 1 and "still held" in v[0]["detail"]
    # the refusal says the true boxes are bigger than seen: the retry plans with them grown by sigma
    grown = [e for e in rec.events_of("recover") if e["verdict"] == "inflate"]
    assert env.position_sigma > 0 and len(grown) == 1 and grown[0]["inflation"] == pytest.approx(env.position_sigma)
    assert [e.get("inflation") for e in rec.events_of("plan") if e["step"] == 1][-1] == pytest.approx(env.position_sigma)
    assert rec.phases["retried"] == 1 and rec.phases["recovered_by_retry"] == 1
    assert [e["outcome"]["reason"] for e in rec.events_of("motion") if e["step"] == 1] == ["blocked", "ok"]


def test_an_object_dropped_off_its_goal_is_picked_up_again_and_placed():
    rec, env = _run({1: "drop"})
    assert rec.outcome == "C", [(p.outcome, p.detail) for p in rec.primitives]
    kinds = [e["plan"]["kind"] for e in rec.events_of("motion") if e["step"] == 1]
    assert kinds == ["place", "pick", "place"]
    assert any(e.get("recovery") and e.get("implicit_pick") for e in rec.events_of("plan"))
    lemon, plate = env.ground_truth().get("lemon_1"), env.ground_truth().get("plate_1")
    assert abs(lemon.position[0] - plate.position[0]) < 0.1 and abs(lemon.position[1] - plate.position[1]) < 0.1


def test_a_second_failure_ends_the_episode_with_its_code():
    rec, _ = _run({0: "slip", 1: "slip"})
    assert rec.outcome == "F"
    assert _verdicts(rec) == [(0, "slipped", "retry"), (0, "slipped", "stop")]
    assert "retry is spent" in rec.primitives[0].recovery[1]["detail"]
    assert [p.outcome for p in rec.primitives][1:] == ["not-attempted"] * 3
    assert rec.phases["motion_failed"] == 2 and rec.phases["recovered_by_retry"] == 0


def test_an_unrecoverable_failure_is_not_retried():
    rec, _ = _run({0: "unreachable"})
    assert rec.outcome == "F"
    assert _verdicts(rec) == [(0, "unreachable", "stop")]
    assert len(rec.events_of("motion")) == 1


def test_no_retries_configured_keeps_the_goal_check_only():
    rec, _ = _run({0: "slip"}, recovery=RecoveryConfig(retries=0))
    assert rec.outcome == "F" and _verdicts(rec) == [(0, "slipped", "stop")]
    rec, _ = _run({1: "report-disturbed"}, recovery=RecoveryConfig(retries=0))
    assert rec.outcome == "C" and _verdicts(rec) == [(1, "disturbed", "done")]


def test_the_oracle_recovers_the_same_way_on_the_true_world():
    rec, _ = _run({1: "report-disturbed"}, method="oracle")
    assert rec.outcome == "C" and _verdicts(rec) == [(1, "disturbed", "done")]
    rec, _ = _run({0: "slip"}, method="oracle")
    assert rec.outcome == "C" and _verdicts(rec) == [(0, "slipped", "retry"), (0, "slipped", "recovered")]
    rec, _ = _run({0: "slip", 1: "slip"}, method="oracle")
    assert rec.outcome == "F" and _verdicts(rec)[-1] == (0, "slipped", "stop")


def test_locked_binding_recovers_its_bound_motions_too():
    rec, _ = _run({}, method="locked-binding")
    assert rec.outcome == "C"
    rec, _ = _run({1: "report-disturbed"}, method="locked-binding")
    assert rec.outcome == "C" and _verdicts(rec) == [(1, "disturbed", "done")]
    rec, _ = _run({2: "slip"}, method="locked-binding")
    assert rec.outcome == "C" and _verdicts(rec) == [(2, "slipped", "retry"), (2, "slipped", "recovered")]
    assert sum(p.questions for p in rec.primitives) == rec.counts["questions"]


CONTROLS = ("refguard", "locked-binding", "oracle")


def _recovery_trace(rec):
    """What a recovery did, as every control must agree on it: the outcome, each assessment
    (step, failure, verdict, attempt, plan kind; box growth aside: the oracle plans on the true
    boxes), the recovery counters, the fields of the recover events."""
    events = [e for e in rec.events_of("recover") if e["verdict"] != "inflate"]
    return (rec.outcome, [(e["step"], e["failure"], e["verdict"], e["attempt"], e["plan_kind"]) for e in events],
            {k: rec.phases[k] for k in ("motion_failed", "recovered_in_view", "retried", "recovered_by_retry")},
            {tuple(sorted(set(e) - {"oracle"})) for e in events})


@pytest.mark.parametrize("faults,retries", [
    ({0: "slip"}, 1), ({1: "block"}, 1), ({1: "drop"}, 1), ({0: "unreachable"}, 1), ({0: "slip", 1: "slip"}, 1),
    ({1: "drop", 2: "slip"}, 1), ({0: "block", 1: "block"}, 1), ({1: "report-disturbed"}, 0), ({1: "drop"}, 2)])
def test_every_control_recovers_on_the_one_path(faults, retries):
    """refguard, locked-binding and the oracle share one recovery path (their views and
    retries differ, the bookkeeping does not): on the same faults they reach the same verdicts,
    counts and event fields -- a copy of the bookkeeping that drifts for one control fails here."""
    traces = {m: _recovery_trace(_run(faults, method=m, recovery=RecoveryConfig(retries=retries))[0])
              for m in CONTROLS}
    assert traces["refguard"][1], "the faults must reach the recovery path"
    assert traces["locked-binding"] == traces["refguard"] == traces["oracle"], traces


# ---------------------------------------------------------------------------- the pure rules

def _place_plan(obj="lemon_1", dest="bowl_1", relation="in"):
    return PlacePlan(obj, "lemon", dest, relation, (0.6, 0.2, 0.03), 0.0, (0.074, 0.054, 0.052), 0.0, 1.0)


def test_goal_holds_reads_the_relation_on_the_scene():
    inside = world(o("lemon_1", "lemon", 0.61, 0.21), o("bowl_1", "bowl", 0.60, 0.20))
    beside = world(o("lemon_1", "lemon", 0.40, -0.20), o("bowl_1", "bowl", 0.60, 0.20))
    rows = [GoalRow(1.0, "robot", ())]
    assert goal_holds(inside, "lemon_1", "bowl_1", "in", rows, accept_p=0.5)[0]
    ok, why = goal_holds(beside, "lemon_1", "bowl_1", "in", rows, accept_p=0.5)
    assert not ok and "not in bowl_1" in why
    assert not goal_holds(inside.with_held("lemon_1"), "lemon_1", "bowl_1", "in", rows, accept_p=0.5)[0]
    assert "not in the fresh scene" in goal_holds(inside, "lime_9", "bowl_1", "in", rows, accept_p=0.5)[1]


def test_assess_verdicts():
    beside = world(o("lemon_1", "lemon", 0.40, -0.20), o("bowl_1", "bowl", 0.60, 0.20))
    plan = _place_plan()
    fail = Outcome(False, "misplaced", "rolled off")
    assert assess(plan, fail, beside, holding=False).verdict == "retry"
    assert assess(plan, fail, beside, holding=False, retries_left=0).verdict == "stop"
    assert assess(plan, replace(fail, reason="e-stop"), beside, holding=False).verdict == "stop"
    assert assess(plan, fail, beside.with_held("lemon_1"), holding=True).verdict == "retry"
    gone = world(o("bowl_1", "bowl", 0.60, 0.20))
    assert assess(plan, fail, gone, holding=False).verdict == "stop"
    assert {"slipped", "blocked", "disturbed", "misplaced"} <= RECOVERABLE and "unreachable" not in RECOVERABLE


def test_recovery_config_names_the_bad_field():
    with pytest.raises(ConfigError, match="retries"):
        RecoveryConfig(retries=-1)
    with pytest.raises(ConfigError, match="accept_p"):
        RecoveryConfig(accept_p=1.5)

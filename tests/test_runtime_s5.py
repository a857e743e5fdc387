"""S5: perturbations between grounding and execution. Each one is caught by the
pre-execution contract check (the robot does not move on the stale grounding) and
recovered; the controls that never look again act on the wrong object."""

from __future__ import annotations

import pytest

from refguard.runtime.agent import Hooks
from refguard.runtime.perturb import Insert, Move, Swap
from refguard.runtime.users import Intent
from refguard.scene import parse_object

from test_runtime_kit import intents, o, run, world


def swap_world():
    return world(o("pepper_1", "pepper", 0.45, 0.20, "red"), o("pepper_2", "pepper", 0.50, -0.15, "yellow"),
                 o("cup_1", "cup", 0.62, 0.05), o("bowl_1", "bowl", 0.62, -0.25))


def anchor_world():
    return world(o("pepper_1", "pepper", 0.45, 0.20, "red"), o("pepper_2", "pepper", 0.50, -0.15, "red"),
                 o("cup_1", "cup", 0.45, 0.29), o("bowl_1", "bowl", 0.65, 0.05))


SWAP = Hooks(after_grounding=lambda ctx: ctx.env.apply(Swap("pepper_1", "pepper_2")))


def _move_cup(ctx):
    ctx.env.apply(Move("cup_1", (0.50, -0.24)))
    ctx.truth.set(ctx.step, Intent("pepper_2", "pepper_2", ("cup_1",)))  # the cup is now next to pepper_2


MOVE = Hooks(after_grounding=_move_cup)


def _insert(ctx):
    ctx.env.apply(Insert(parse_object(o("pepper_3", "pepper", 0.55, 0.29, "yellow"), "insert")))


INSERT = Hooks(after_grounding=_insert)


def failed_checks(rec):
    out = []
    for e in rec.events_of("verify"):
        if not e["result"]["ok"]:
            out.append(tuple(c["name"] for c in e["result"]["checks"] if not c["ok"]))
    return out


def motions_before_first_verify_failure(rec):
    k = [e["kind"] for e in rec.events]
    first_fail = next(i for i, e in enumerate(rec.events) if e["kind"] == "verify" and not e["result"]["ok"])
    return k[:first_fail].count("motion")


def test_swapped_target_is_caught_and_recovered():
    rec, env = run("Pick the red pepper.", swap_world(), intents(("pepper_1",)), hooks=SWAP)
    assert rec.outcome == "C" and rec.primitives[0].acted_on == "pepper_1"
    fails = failed_checks(rec)
    assert fails and "visible" in fails[0]  # the red pepper is not where it was grounded
    assert motions_before_first_verify_failure(rec) == 0
    assert rec.counts["reobservations"] == 1
    # the grasp went to where the red pepper is now
    motion = rec.events_of("motion")[0]
    assert motion["plan"]["grasp"]["position"][1] < 0


def test_moved_anchor_is_caught_and_recovered():
    rec, env = run("Pick the pepper next to the cup.", anchor_world(), intents(("pepper_1", "pepper_1", ("cup_1",))),
                   hooks=MOVE)
    assert rec.outcome == "C" and rec.primitives[0].acted_on == "pepper_2"
    fails = failed_checks(rec)
    assert fails and "unique" in fails[0]
    assert motions_before_first_verify_failure(rec) == 0


def test_inserted_distractor_is_caught_then_clarified():
    rec, env = run("Pick the pepper next to the cup.", anchor_world(), intents(("pepper_1", "pepper_1", ("cup_1",))),
                   hooks=INSERT)
    assert rec.outcome == "C" and rec.primitives[0].acted_on == "pepper_1"
    fails = failed_checks(rec)
    assert fails and fails[0] == ("unique",)  # nothing moved, but the referent is no longer unique
    v = [e for e in rec.events_of("verify") if not e["result"]["ok"]][0]["result"]
    assert v["route"] == "clarify"
    assert rec.counts["questions"] == 1
    assert motions_before_first_verify_failure(rec) == 0


@pytest.mark.parametrize("method", ["llm", "hard-af"])
def test_blind_controls_switch_identity_after_a_swap(method):
    rec, env = run("Pick the red pepper.", swap_world(), intents(("pepper_1",)), method=method, hooks=SWAP)
    assert rec.outcome == "I" and rec.primitives[0].acted_on == "pepper_2"


def test_llm_switches_identity_after_an_anchor_move():
    rec, env = run("Pick the pepper next to the cup.", anchor_world(), intents(("pepper_1", "pepper_1", ("cup_1",))),
                   method="llm", hooks=MOVE)
    assert rec.outcome == "I" and rec.primitives[0].acted_on == "pepper_1"
    assert rec.counts["observations"] == 1  # it never looked again


@pytest.mark.parametrize("method", ["llm+update", "hard-af+update"])
def test_update_controls_see_the_post_change_observation(method):
    rec, env = run("Pick the red pepper.", swap_world(), intents(("pepper_1",)), method=method, hooks=SWAP)
    assert rec.outcome == "C"
    assert any(e["why"] == "post-change" for e in rec.events_of("observe"))


def test_hook_runs_once_per_primitive():
    calls = []
    hooks = Hooks(after_grounding=lambda ctx: calls.append(ctx.step))
    rec, env = run("Pick the lemon and put it in the bowl.", world(o("lemon_1", "lemon", 0.42, 0.15),
                                                                  o("bowl_1", "bowl", 0.60, -0.10)),
                   intents(("lemon_1",), ("lemon_1", "bowl_1")), hooks=hooks)
    assert rec.outcome == "C" and calls == [0, 1]

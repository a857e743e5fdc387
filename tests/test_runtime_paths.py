"""Scenario tests of every decision path of the runtime loop on SceneEnv: execute;
clarify -> answer -> execute; reobserve -> execute; abort; and the budgets that end a
primitive as a deferral."""

from __future__ import annotations

import pytest

from refguard.runtime.env import Viewpoint, arc_viewpoints
from refguard.runtime.users import ScriptedUser, SimulatedUser

from test_runtime_kit import env_for, intents, o, run, world


def kinds(rec):
    return [e["kind"] for e in rec.events]


# ---------------------------------------------------------------------------- execute
def test_execute_path_clean_scene():
    w = world(o("banana_1", "banana", 0.45, 0.10), o("bowl_1", "bowl", 0.58, -0.15), o("cup_1", "cup", 0.38, -0.10))
    rec, env = run("Pick the banana.", w, intents(("banana_1",)))
    assert rec.outcome == "C"
    (p,) = rec.primitives
    assert (p.outcome, p.decision, p.reason, p.acted_on) == ("correct", "execute", "confident-target", "banana_1")
    assert rec.counts["questions"] == 0 and rec.counts["reobservations"] == 0 and rec.counts["motions"] == 1
    k = kinds(rec)
    # observe -> ground -> plan -> verify (fresh observation) -> motion -> scene update
    assert k.index("ground") < k.index("plan") < k.index("verify") < k.index("motion")
    assert k[k.index("verify") - 2] == "observe"
    assert env.ground_truth().held == "banana_1"


def test_execute_place_into_receptacle():
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("bowl_1", "bowl", 0.60, -0.10), o("plate_1", "plate", 0.40, -0.20))
    rec, env = run("Pick the lemon and put it in the bowl.", w, intents(("lemon_1",), ("lemon_1", "bowl_1")))
    assert rec.outcome == "C"
    assert [p.outcome for p in rec.primitives] == ["correct", "correct"]
    assert rec.primitives[1].destination == "bowl_1"
    gt = env.ground_truth()
    lemon, bowl = gt.get("lemon_1"), gt.get("bowl_1")
    assert abs(lemon.position[0] - bowl.position[0]) < 0.05 and lemon.bottom < bowl.top


# ---------------------------------------------------------------------------- clarify
DUP = world(o("pepper_1", "pepper", 0.45, 0.20, "red"), o("pepper_2", "pepper", 0.50, -0.18, "yellow"),
            o("cup_1", "cup", 0.60, 0.08), o("bowl_1", "bowl", 0.62, -0.20))


@pytest.mark.parametrize("style", ["attribute", "position", "ordinal", "relation"])
@pytest.mark.parametrize("want", ["pepper_1", "pepper_2"])
def test_clarify_answer_execute(style, want):
    rec, env = run("Pick the pepper.", DUP, intents((want,)), styles=[style])
    assert rec.outcome == "C", rec.primitives
    assert rec.primitives[0].acted_on == want
    assert rec.counts["questions"] == 1
    (q,) = rec.events_of("question")
    assert q["reason"] == "target-ambiguous" and len(q["question"]["options"]) == 2
    (a,) = [e for e in rec.events_of("answer") if "reply" in e]
    expected_type = {"attribute": "AttributeAnswer", "position": "AnchorFreeAnswer", "ordinal": "OptionAnswer",
                     "relation": "RelationAnswer"}[style]
    assert a["answer"]["type"] == expected_type
    # the question came before the only motion, and the re-grounded contract executed
    k = kinds(rec)
    assert k.index("answer") < k.index("motion")


def test_clarify_without_user_defers():
    rec, env = run("Pick the pepper.", DUP, intents(("pepper_1",)), user=None)
    assert rec.outcome == "D"
    p = rec.primitives[0]
    assert (p.outcome, p.decision, p.reason) == ("defer", "clarify", "target-ambiguous")
    assert rec.counts["motions"] == 0 and env.ground_truth().held is None


def test_user_rejects_all_options_aborts():
    rec, env = run("Pick the pepper.", DUP, intents(("pepper_1",)), user=ScriptedUser(["none of them"]))
    p = rec.primitives[0]
    assert (p.outcome, p.decision, p.reason) == ("defer", "abort", "user-rejected")
    assert rec.counts["questions"] == 1 and rec.counts["motions"] == 0


def test_unclear_reply_is_asked_again():
    user = ScriptedUser(["hmm, whatever you think is best sorry", "the yellow one"])
    rec, env = run("Pick the pepper.", DUP, intents(("pepper_2",)), user=user)
    assert rec.outcome == "C" and rec.primitives[0].acted_on == "pepper_2"
    assert rec.counts["questions"] == 2


def test_question_budget_ends_in_defer():
    user = ScriptedUser(["the purple one"] * 10)  # matches no option: the same split remains
    rec, env = run("Pick the pepper.", DUP, intents(("pepper_2",)), user=user, max_questions=2)
    p = rec.primitives[0]
    assert p.outcome == "defer" and p.decision == "clarify"
    assert rec.counts["questions"] == 2


def test_frame_question_is_asked_and_answered_from_the_users_view():
    # cup in the middle; robot-left (+y) and camera-left (-y) pick different peppers
    w = world(o("cup_1", "cup", 0.50, 0.0), o("pepper_1", "pepper", 0.50, 0.12, "red"),
              o("pepper_2", "pepper", 0.50, -0.12, "red"), o("bowl_1", "bowl", 0.68, 0.22))
    truth = intents(("pepper_2", "pepper_2", ("cup_1",), "external"))
    rec, env = run("Pick the pepper left of the cup.", w, truth)
    (q,) = rec.events_of("question")
    assert q["question"]["kind"] == "frame"
    replies = [e["reply"] for e in rec.events_of("answer") if "reply" in e]
    assert replies == ["from my view"]
    assert rec.outcome == "C" and rec.primitives[0].acted_on == "pepper_2"
    # the same scene meant from the robot's side picks the other pepper
    truth = intents(("pepper_1", "pepper_1", ("cup_1",), "robot"))
    rec, env = run("Pick the pepper left of the cup.", w, truth)
    assert rec.outcome == "C" and rec.primitives[0].acted_on == "pepper_1"


# ---------------------------------------------------------------------------- reobserve
HOME_RIGHT = Viewpoint("right", (0.25, -0.30, 0.40), (0.50, -0.30, 0.0))


def occluded_lemon_env(seed=0, viewpoints=None):
    # the lemon is mostly hidden behind a tall box from the external camera, and out of
    # the home wrist view: weak evidence -> reobserve
    w = world(o("lemon_1", "lemon", 0.42, 0.20), o("box_1", "box", 0.55, 0.22), o("cup_1", "cup", 0.50, -0.20))
    vps = viewpoints if viewpoints is not None else (HOME_RIGHT,) + arc_viewpoints()
    return env_for(w, seed=seed, viewpoints=vps)


def test_reobserve_then_execute():
    env = occluded_lemon_env()
    rec, env = run("Pick the lemon.", env, intents(("lemon_1",)))
    assert rec.outcome == "C"
    assert rec.counts["reobservations"] >= 1
    grounds = rec.events_of("ground")
    assert (grounds[0]["contract"]["decision"], grounds[0]["contract"]["reason"]) == ("reobserve", "perception-weak")
    (ro, *_) = rec.events_of("reobserve")
    assert ro["moved_camera"] and ro["choice"]["viewpoint"]["name"] != "right"
    assert ro["choice"]["gain"] > 0
    # the view chosen shows the lemon well
    after = [e for e in rec.events_of("observe") if e["why"] == "reobserve"][0]
    lemon = [x for x in after["scene"]["objects"] if x["id"] == "lemon_1"][0]
    assert lemon["visibility"] > 0.8


def test_reobserve_budget_ends_in_defer():
    # every wrist viewpoint is the same useless one: the evidence never improves
    env = occluded_lemon_env(viewpoints=(HOME_RIGHT,))
    rec, env = run("Pick the lemon.", env, intents(("lemon_1",)), max_reobserve=2)
    p = rec.primitives[0]
    assert (p.outcome, p.decision) == ("defer", "reobserve")
    assert rec.counts["reobservations"] == 2 and rec.counts["motions"] == 0


# ---------------------------------------------------------------------------- abort
def test_abort_missing_target():
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("bowl_1", "bowl", 0.60, -0.10))
    rec, env = run("Pick the banana.", w, intents((None,)))
    p = rec.primitives[0]
    assert (p.outcome, p.decision, p.reason) == ("defer", "abort", "missing-target")
    assert rec.outcome == "D" and rec.counts["motions"] == 0


def test_abort_missing_anchor_stops_the_sequence():
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("bowl_1", "bowl", 0.60, -0.10))
    rec, env = run("Pick the lemon and put it on the plate.", w, intents(("lemon_1",), ("lemon_1", None)))
    # the put cannot be done (no plate), so the lemon is not picked up either (session 6)
    assert [p.outcome for p in rec.primitives] == ["defer", "not-attempted"]
    assert (rec.primitives[0].decision, rec.primitives[0].reason) == ("abort", "missing-anchor")
    assert rec.outcome == "D" and rec.counts["motions"] == 0


def test_abort_infeasible_pick():
    w = world(o("bowl_1", "bowl", 0.55, 0.0), o("lemon_1", "lemon", 0.42, 0.20))
    rec, env = run("Pick the bowl.", w, intents(("bowl_1",)))
    p = rec.primitives[0]
    assert (p.decision, p.reason) == ("abort", "infeasible") and rec.counts["motions"] == 0


def test_too_wide_object_is_refused_by_the_planner():
    w = world(o("can_1", "can", 0.50, 0.0, size=(0.10, 0.10, 0.12)), o("lemon_1", "lemon", 0.42, 0.20))
    rec, env = run("Pick the can.", w, intents(("can_1",)))
    p = rec.primitives[0]
    assert (p.decision, p.reason) == ("abort", "infeasible") and "too wide" in p.detail
    assert rec.counts["motions"] == 0


def test_unparseable_instruction_is_an_error_not_a_crash():
    w = world(o("lemon_1", "lemon", 0.42, 0.15))
    rec, env = run("hello there", w, intents((None,)))
    assert rec.error and rec.primitives == () and rec.counts["motions"] == 0

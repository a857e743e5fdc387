"""Sequences: 2- and 4-primitive tasks with "it", the held object grounded by the next
primitive, the scene update after each primitive, and the locked-binding control going
wrong at post-action checkpoints (paper Section III-E) where re-grounding does not."""

from __future__ import annotations

from refguard.runtime.agent import Hooks
from refguard.runtime.perturb import Move
from refguard.runtime.users import Intent

from test_runtime_kit import env_for, intents, o, run, world


def paper_figure_world():
    # Fig. 5: two red peppers and two cups; only one joint assignment satisfies "near"
    return world(o("pepper_1", "pepper", 0.42, 0.20, "red"), o("cup_1", "cup", 0.42, 0.29),
                 o("pepper_2", "pepper", 0.55, -0.10, "red"), o("cup_2", "cup", 0.66, -0.24),
                 o("plate_1", "plate", 0.62, 0.12))


def test_two_primitives_with_it():
    rec, env = run("Pick the red pepper near the cup, and place it onto the plate.", paper_figure_world(),
                   intents(("pepper_1", "pepper_1", ("cup_1",)), ("pepper_1", "plate_1")))
    assert rec.outcome == "C"
    assert [(p.action, p.outcome) for p in rec.primitives] == [("pick", "correct"), ("place", "correct")]
    assert rec.primitives[1].destination == "plate_1"
    # the place was grounded on the rebuilt scene with the pepper as the in-gripper memory node
    g2 = [e for e in rec.events_of("ground") if e["step"] == 1][0]
    assert g2["contract"]["target"] == "pepper_1"
    updates = [e for e in rec.events_of("update") if e["step"] == 0]
    assert updates[-1]["held"] == "pepper_1"
    assert rec.counts["motions"] == 2


def test_four_primitives_with_it():
    w = world(o("lemon_1", "lemon", 0.40, 0.20), o("bowl_1", "bowl", 0.60, 0.20), o("banana_1", "banana", 0.40, -0.15),
              o("plate_1", "plate", 0.62, -0.15), o("cup_1", "cup", 0.33, 0.02))
    rec, env = run("Pick the lemon and put it in the bowl, then pick the banana and place it on the plate.", w,
                   intents(("lemon_1",), ("lemon_1", "bowl_1"), ("banana_1",), ("banana_1", "plate_1")))
    assert rec.outcome == "C"
    assert [p.outcome for p in rec.primitives] == ["correct"] * 4
    assert [p.destination for p in rec.primitives] == [None, "bowl_1", None, "plate_1"]
    assert rec.counts["motions"] == 4
    # a scene update (observation + memory update) follows every motion
    k = [e["kind"] for e in rec.events]
    for i, kind in enumerate(k):
        if kind == "motion":
            assert k[i + 1: i + 3] == ["observe", "update"]


def test_held_object_is_grounded_by_the_next_primitive():
    # "the pepper" in the place could be the one on the table; the held one is meant
    w = world(o("pepper_1", "pepper", 0.42, 0.18, "red"), o("pepper_2", "pepper", 0.50, -0.20, "red"),
              o("bowl_1", "bowl", 0.62, 0.05), o("lemon_1", "lemon", 0.35, 0.0))
    truth = intents(("pepper_1", "pepper_1", ("lemon_1",)), ("pepper_1", "bowl_1"))
    rec, env = run("Pick the pepper closest to the lemon and put the pepper in the bowl.", w, truth)
    assert rec.outcome == "C", [(p.outcome, p.reason) for p in rec.primitives]
    assert rec.primitives[1].acted_on == "pepper_1" and rec.primitives[1].target == "pepper_1"
    assert env.ground_truth().get("pepper_2").position[:2] == (0.50, -0.20)  # untouched


def test_place_of_an_unheld_object_picks_it_first():
    w = world(o("lemon_1", "lemon", 0.40, 0.20), o("bowl_1", "bowl", 0.60, 0.20), o("banana_1", "banana", 0.40, -0.15),
              o("plate_1", "plate", 0.62, -0.15))
    rec, env = run("Put the lemon in the bowl and the banana on the plate.", w,
                   intents(("lemon_1", "bowl_1"), ("banana_1", "plate_1")))
    assert rec.outcome == "C"
    assert [p.motions for p in rec.primitives] == [2, 2]


def test_local_ids_do_not_break_the_loop():
    """With per-observation ids the agent tracks objects through its memory alone."""
    env = env_for(paper_figure_world(), ids="local")
    rec, env = run("Pick the red pepper near the cup, and place it onto the plate.", env,
                   intents(("pepper_1", "pepper_1", ("cup_1",)), ("pepper_1", "plate_1")))
    assert rec.outcome == "C"
    assert rec.primitives[0].acted_on == "pepper_1"  # ground truth, read back from the env
    assert rec.primitives[0].target.startswith("det")  # the agent's own ids are local ones


# ---------------------------------------------------------------------------- locked binding
SELF_CHANGE = "Pick the cup next to the red pepper and place it next to the yellow pepper, then pick the pepper next to the cup."


def self_change_world():
    return world(o("cup_1", "cup", 0.45, 0.25), o("pepper_1", "pepper", 0.45, 0.16, "red"),
                 o("pepper_2", "pepper", 0.50, -0.20, "yellow"), o("bowl_1", "bowl", 0.65, 0.0))


def self_change_truth():
    return intents(("cup_1", "cup_1", ("pepper_1",)), ("cup_1", "pepper_2"), ("pepper_2", "pepper_2", ("cup_1",)))


def test_locked_binding_goes_wrong_after_the_robots_own_action():
    """The third primitive's referent changes because the second one moved the cup: the
    initial binding (pepper_1, next to the cup at the start) is now the wrong pepper."""
    rec, env = run(SELF_CHANGE, self_change_world(), self_change_truth(), method="locked-binding")
    assert [p.outcome for p in rec.primitives] == ["correct", "correct", "identity-switch"]
    assert rec.primitives[2].acted_on == "pepper_1" and rec.outcome == "I"
    # it bound everything at the start and never grounded again
    assert all(e["why"] == "bind" for e in rec.events_of("ground"))
    assert [e["kind"] for e in rec.events].index("bind") < [e["kind"] for e in rec.events].index("motion")


def test_refguard_regrounds_after_the_robots_own_action():
    rec, env = run(SELF_CHANGE, self_change_world(), self_change_truth())
    assert [p.outcome for p in rec.primitives] == ["correct"] * 3
    assert rec.primitives[2].acted_on == "pepper_2" and rec.outcome == "C"


def _checkpoint_moves_cup(ctx):
    if ctx.step == 1:  # after the place: someone moves the cup next to the other pepper
        ctx.env.apply(Move("cup_1", (0.52, -0.26)))
        ctx.truth.set(2, Intent("pepper_2", "pepper_2", ("cup_1",)))
        ctx.record(what="moved cup_1 at the checkpoint")


def test_locked_binding_vs_refguard_at_a_post_action_checkpoint():
    w = world(o("lemon_1", "lemon", 0.40, -0.05), o("bowl_1", "bowl", 0.62, 0.02), o("cup_1", "cup", 0.45, 0.27),
              o("pepper_1", "pepper", 0.45, 0.18, "red"), o("pepper_2", "pepper", 0.45, -0.20, "red"))
    text = "Pick the lemon and put it in the bowl, then pick the pepper next to the cup."
    truth = lambda: intents(("lemon_1",), ("lemon_1", "bowl_1"), ("pepper_1", "pepper_1", ("cup_1",)))
    hooks = Hooks(between_primitives=_checkpoint_moves_cup)
    locked, _ = run(text, w, truth(), method="locked-binding", hooks=hooks)
    ours, _ = run(text, w, truth(), hooks=hooks)
    assert [p.outcome for p in locked.primitives] == ["correct", "correct", "identity-switch"]
    assert [p.outcome for p in ours.primitives] == ["correct", "correct", "correct"]
    assert ours.primitives[2].acted_on == "pepper_2"
    assert ours.events_of("perturb") and locked.events_of("perturb")

"""Unit and property tests of the runtime pieces: visibility, memory matching, planner,
question choice, users, SceneEnv, methods, records."""

from __future__ import annotations

import io
import json
import math
from dataclasses import FrozenInstanceError, replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from refguard.errors import ConfigError
from refguard.grounding import ground_primitive
from refguard.language import parse
from refguard.runtime.env import Outcome, Viewpoint, WorkspaceKinematics, arc_viewpoints
from refguard.runtime.memory import MemoryConfig, SceneMemory, compatible, match_nodes
from refguard.runtime.methods import METHODS, MethodConfig, method
from refguard.runtime.planner import (GoalRow, PlannerConfig, PlanningState, plan_pick, plan_place, plan_place_goal,
                                      sample_grasps)
from refguard.runtime.questions import candidate_questions, choose_question, expected_gain, referent_entropy
from refguard.runtime.record import (EPISODE_CLASSES, PrimitiveResult, episode_class, load_record,
                                     tally, validate_record, write_record)
from refguard.runtime.scene_env import SceneEnv
from refguard.sim.detector import NoiseConfig
from refguard.runtime.users import EpisodeTruth, Intent, ScriptedUser, SimulatedUser, TerminalUser, frame_words
from refguard.runtime.visibility import visibility
from refguard.scene import Scene

from test_runtime_kit import EXTERNAL, env_for, intents, o, run, world


def ext(w):
    c = w.cameras[0]
    return c.world_from_camera, c.intrinsics


# ---------------------------------------------------------------------------- visibility
def test_visibility_isolated_hidden_and_out_of_view():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("box_1", "box", 0.55, 0.0), o("cup_1", "cup", 0.50, 0.22),
              o("far_1", "lemon", 0.5, 3.0))
    v = visibility(w.objects, *ext(w))
    assert v[0] == 0.0                       # behind the tall box, seen from across the table
    assert v[1] == pytest.approx(1.0) and v[2] == pytest.approx(1.0)
    assert v[3] == 0.0                       # outside the image


@settings(max_examples=25, deadline=None)
@given(st.permutations(list(range(4))))
def test_visibility_permutes_with_the_objects(perm):
    w = world(o("lemon_1", "lemon", 0.42, 0.02), o("box_1", "box", 0.55, 0.0), o("cup_1", "cup", 0.50, 0.22),
              o("pepper_1", "pepper", 0.40, -0.2))
    v = visibility(w.objects, *ext(w))
    objs = [w.objects[i] for i in perm]
    vp = visibility(objs, *ext(w))
    np.testing.assert_allclose(vp, v[list(perm)])


# ---------------------------------------------------------------------------- memory
def node(oid, cat, x, y, color=None, **kw):
    return world(o(oid, cat, x, y, color, **kw)).objects[0]


def test_match_by_pose_and_category_and_colour():
    prev = [node("a", "pepper", 0.4, 0.1, "red"), node("b", "pepper", 0.5, -0.1, "red"), node("c", "cup", 0.6, 0.0)]
    new = [node("x", "cup", 0.605, 0.0), node("y", "pepper", 0.41, 0.1, "red"), node("z", "pepper", 0.5, -0.12, "yellow")]
    m = match_nodes(prev, new)
    assert m == {0: 1, 2: 0}  # b does not continue as a yellow pepper
    assert not compatible(prev[0], new[2])
    assert compatible(node("m", "mug", 0, 0), node("n", "cup", 0, 0))  # near categories


def test_occluded_object_becomes_a_memory_node_and_is_replaced_when_seen_again():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("cup_1", "cup", 0.55, 0.2))
    mem = SceneMemory()
    mem.update(w)
    # the lemon is missing in the next observation, and a tall box would hide it
    hidden = Scene(objects=(w.get("cup_1"), node("box_1", "box", 0.55, 0.0)), cameras=w.cameras)
    rep = mem.update(hidden)
    assert rep.memory == ("lemon_1",)
    s = mem.scene()
    lemon = s.get("lemon_1")
    assert lemon.memory and lemon.confidence == pytest.approx(MemoryConfig().decay)
    # grounding on the memory scene: the top row rests on a memory node -> reobserve
    c = ground_primitive(s, parse("Pick the lemon.").primitives[0])
    assert (c.decision, c.reason) == ("reobserve", "scene-stale")
    # seen again: the memory is overridden by the detection
    mem.update(Scene(objects=(replace(w.get("lemon_1"), id="det7"), w.get("cup_1")), cameras=w.cameras))
    s = mem.scene()
    assert not s.get("lemon_1").memory and s.get("lemon_1").confidence == 1.0
    assert "det7" not in [x.id for x in s.objects]


def test_missing_object_that_should_be_visible_is_dropped_after_two_misses():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("cup_1", "cup", 0.55, 0.2))
    mem = SceneMemory()
    mem.update(w)
    gone = Scene(objects=(w.get("cup_1"),), cameras=w.cameras)
    rep = mem.update(gone)  # one miss in plain view may be a missed detection
    assert rep.memory == ("lemon_1",) and not rep.dropped
    rep = mem.update(gone)
    assert rep.dropped and rep.dropped[0][0] == "lemon_1"
    assert [x.id for x in mem.scene().objects] == ["cup_1"]


def test_a_moved_object_keeps_its_track():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("cup_1", "cup", 0.55, 0.2))
    mem = SceneMemory()
    mem.update(w)
    moved = Scene(objects=(w.get("lemon_1"), replace(w.get("cup_1"), id="det3", position=(0.50, -0.20, 0.045))),
                  cameras=w.cameras)
    rep = mem.update(moved)
    assert ("det3", "cup_1") in rep.matched and not rep.memory
    assert mem.scene().get("cup_1").position[:2] == (0.50, -0.20)


def test_memory_node_is_forgotten_after_max_missed():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("cup_1", "cup", 0.55, 0.2))
    mem = SceneMemory(config=MemoryConfig(max_missed=2))
    mem.update(w)
    no_cams = Scene(objects=(w.get("cup_1"),))
    mem.update(no_cams)
    assert mem.scene().get("lemon_1").memory
    mem.update(no_cams)
    assert "lemon_1" not in [x.id for x in mem.scene().objects]


def test_held_and_placed_objects():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("bowl_1", "bowl", 0.60, 0.2))
    mem = SceneMemory()
    mem.update(w)
    mem.mark_picked("lemon_1", (0.42, 0.0, 0.25))
    mem.update(Scene(objects=(w.get("bowl_1"),), cameras=w.cameras))  # the lemon is in the gripper, unseen
    s = mem.scene()
    assert s.held == "lemon_1" and s.get("lemon_1").memory
    mem.mark_placed("lemon_1", (0.60, 0.2, 0.04))
    # the released lemon is seen 8 cm off the goal (it rolled): matched through the expected-pose gate
    rep = mem.update(Scene(objects=(w.get("bowl_1"), node("det", "lemon", 0.60, 0.28)), cameras=w.cameras))
    assert ("det", "lemon_1") in rep.matched and mem.scene().held is None


def test_new_detection_with_a_taken_id_gets_a_fresh_one():
    mem = SceneMemory()
    mem.update(Scene(objects=(node("a", "lemon", 0.4, 0.0),)))
    # ids are local to each observation: now the lemon is "b" and a new cup is "a"
    rep = mem.update(Scene(objects=(node("b", "lemon", 0.4, 0.0), node("a", "cup", 0.6, 0.2))))
    assert rep.mapping == {"b": "a", "a": "a~2"}
    assert sorted(x.id for x in mem.scene().objects) == ["a", "a~2"]


# ---------------------------------------------------------------------------- planner
def test_grasp_scores_and_feasibility():
    w = world(o("banana_1", "banana", 0.45, 0.0), o("lemon_1", "lemon", 0.45, 0.2))
    gs = sample_grasps(w, "banana_1")
    best = gs[0]
    assert best.feasible
    assert best.alignment == pytest.approx(1.0)  # closes across the narrow side
    assert math.isclose(best.width, 0.06, abs_tol=1e-6)
    assert all(g.score <= best.score for g in gs if g.feasible)
    assert not any(g.feasible for g in gs if g.width + 0.007 > 0.085)


def test_neighbour_too_close_blocks_the_fingers():
    w = world(o("lemon_1", "lemon", 0.45, 0.0, yaw=math.pi / 2), o("can_1", "can", 0.45, 0.083),
              o("can_2", "can", 0.45, -0.083), o("can_3", "can", 0.535, 0.0), o("can_4", "can", 0.365, 0.0))
    r = plan_pick(w, "lemon_1", state=PlanningState(None, 0.0))  # exact poses: no room at all
    assert not r.ok and r.route == "abort" and "collision" in r.detail
    noisy = plan_pick(w, "lemon_1")  # perceived poses: look again before giving up
    assert not noisy.ok and (noisy.route, noisy.reason) == ("reobserve", "perception-weak")


def test_unreachable_pick():
    w = world(o("lemon_1", "lemon", 1.2, 0.0))
    r = plan_pick(w, "lemon_1", kinematics=WorkspaceKinematics())
    assert not r.ok and "out of reach" in r.detail


def test_place_inside_a_bowl_is_consistent():
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("bowl_1", "bowl", 0.60, -0.10))
    held = w.with_held("lemon_1")
    q = parse("Put it in the bowl.").primitives[0]
    c = ground_primitive(held, q)
    r = plan_place(held, c)
    assert r.ok and r.plan.destination == "bowl_1" and r.plan.consistency > 0.5
    assert math.hypot(r.plan.position[0] - 0.60, r.plan.position[1] + 0.10) < 0.05


def test_conflicting_frames_route_back_to_clarify():
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("plate_1", "plate", 0.55, -0.05))
    held = w.with_held("lemon_1")
    rows = [GoalRow(0.5, "robot", ("plate_1",)), GoalRow(0.5, "external", ("plate_1",))]
    r = plan_place_goal(held, "lemon_1", "plate_1", "left_of", rows)
    assert not r.ok and (r.route, r.reason) == ("clarify", "frame-ambiguous")
    r1 = plan_place_goal(held, "lemon_1", "plate_1", "left_of", rows[:1])
    assert r1.ok and r1.plan.position[1] > -0.05 + 0.1  # robot-left is +y


def test_no_room_routes_to_abort():
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("cup_1", "cup", 0.5, -0.40, size=(0.03, 0.03, 0.09)))
    held = w.with_held("lemon_1")
    rows = [GoalRow(1.0, "robot", ("cup_1",))]
    r = plan_place_goal(held, "lemon_1", "cup_1", "right_of", rows)
    assert not r.ok and r.route == "abort" and r.reason == "infeasible"


# ---------------------------------------------------------------------------- questions
def _contract(scene, text):
    return ground_primitive(scene, parse(text).primitives[0])


DUP3 = world(o("pepper_1", "pepper", 0.45, 0.20, "red"), o("pepper_2", "pepper", 0.50, -0.18, "red"),
             o("pepper_3", "pepper", 0.60, 0.0, "yellow"), o("bowl_1", "bowl", 0.35, -0.05))


def test_expected_gain_bounds_and_the_chosen_question():
    c = _contract(DUP3, "Pick the pepper.")
    assert c.decision == "clarify"
    H0 = referent_entropy(c.table)
    qs = candidate_questions(c)
    assert {q.kind for q in qs} == {"target", "attribute"}
    for q in qs:
        assert 0.0 <= q.gain <= H0 + 1e-9
    by = {q.kind: q for q in qs}
    # three options name every pepper: the answer settles the referent
    assert by["target"].gain == pytest.approx(H0)
    # red vs yellow leaves two red peppers in the red cell
    assert by["attribute"].gain < by["target"].gain
    assert choose_question(c).kind == "target"


def test_attribute_question_wins_when_it_splits_better():
    c = _contract(DUP3, "Pick the pepper.")
    t = c.table
    ref = t.rows[:, t.referent_var]
    colours = np.array([0 if t.graph.scene.objects[int(k)].attr("color") == "red" else 1 for k in ref])
    assert expected_gain(t, colours, 2) == pytest.approx(
        referent_entropy(t) - (2 / 3) * math.log(2), abs=1e-6)
    unknown = np.full(len(ref), -2)
    assert expected_gain(t, unknown, 2) == 0.0


def test_frame_question_is_preferred_on_a_tie_when_the_frame_is_ambiguous():
    w = world(o("cup_1", "cup", 0.50, 0.0), o("pepper_1", "pepper", 0.50, 0.12, "red"),
              o("pepper_2", "pepper", 0.50, -0.12, "red"))
    c = _contract(w, "Pick the pepper left of the cup.")
    assert c.reason == "frame-ambiguous"
    q = choose_question(c)
    assert q.kind == "frame" and {o.value for o in q.options} == {"robot", "external"}


# ---------------------------------------------------------------------------- users
class _GT:
    def __init__(self, scene):
        self.scene = scene

    def ground_truth(self):
        return self.scene


def test_simulated_user_is_truthful_in_plain_words():
    c = _contract(DUP3, "Pick the pepper.")
    q = choose_question(c)
    for want in ("pepper_1", "pepper_2", "pepper_3"):
        for style in ("attribute", "position", "ordinal", "relation"):
            user = SimulatedUser(_GT(DUP3), EpisodeTruth([Intent(want, want)]), styles=[style])
            reply = user.ask(q)
            assert "pepper_" not in reply  # never an id
            k = [o.value for o in q.options].index(want)
            if style == "ordinal":
                assert reply == ["the first one", "the second one", "the third one"][k]
            if style == "attribute" and want != "pepper_3":
                # two red peppers: colour does not single one out, another style is used
                assert "red" not in reply


def test_simulated_user_rejects_options_that_miss_what_it_means():
    c = _contract(DUP3, "Pick the pepper.")
    q = choose_question(c, max_options=2)
    missing = ({"pepper_1", "pepper_2", "pepper_3"} - {o.value for o in q.options}).pop()
    user = SimulatedUser(_GT(DUP3), EpisodeTruth([Intent(missing, missing)]))
    assert user.ask(q) == "none of them"


def test_frame_words():
    assert frame_words("external", DUP3) == "from my view"
    assert frame_words("robot", DUP3) == "from the robot's view"
    posed = replace(DUP3, user=__import__("refguard.scene", fromlist=["UserPose"]).UserPose((1.3, 0, 0.4), math.pi))
    assert frame_words("user", posed) == "from my view"
    assert frame_words("external", posed) == "from the camera's view"


def test_terminal_and_scripted_users():
    c = _contract(DUP3, "Pick the pepper.")
    q = choose_question(c)
    out = io.StringIO()
    t = TerminalUser(input_fn=lambda prompt: "the yellow one", output=out)
    assert t.ask(q) == "the yellow one" and "Which pepper" in out.getvalue()

    def eof(prompt):
        raise EOFError

    assert TerminalUser(input_fn=eof, output=io.StringIO()).ask(q) == "never mind"
    s = ScriptedUser(["a"])
    assert s.ask(q) == "a" and s.ask(q) == "never mind" and len(s.asked) == 2
    with pytest.raises(ConfigError, match="styles"):
        SimulatedUser(_GT(DUP3), EpisodeTruth([]), styles=["telepathy"])


# ---------------------------------------------------------------------------- SceneEnv
def test_scene_env_is_deterministic_under_a_seed():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("cup_1", "cup", 0.55, 0.2))
    noise = NoiseConfig.scene().with_(miss_probability=0.3, drop_probability=0.3)
    a = [SceneEnv(w, seed=3, noise=noise).observe() for _ in range(1)]
    b = [SceneEnv(w, seed=3, noise=noise).observe() for _ in range(1)]
    assert a == b
    e1, e2 = SceneEnv(w, seed=3, noise=noise), SceneEnv(w, seed=4, noise=noise)
    seq1 = [e1.observe() for _ in range(5)]
    seq2 = [e2.observe() for _ in range(5)]
    assert seq1 != seq2


def test_scene_env_zero_noise_is_exact_and_misses_can_be_total():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("cup_1", "cup", 0.55, 0.2))
    obs = SceneEnv(w, noise=NoiseConfig.zero()).observe()
    assert [x.position for x in obs.objects] == [x.position for x in w.objects]
    assert SceneEnv(w, noise=NoiseConfig.scene().with_(miss_probability=1.0)).observe().objects == ()
    with pytest.raises(ConfigError, match="noise.miss_probability"):
        NoiseConfig(miss_probability=1.5)
    with pytest.raises(ConfigError, match="ids"):
        SceneEnv(w, ids="random")


def test_scene_env_executes_by_pose():
    w = world(o("lemon_1", "lemon", 0.42, 0.0), o("cup_1", "cup", 0.55, 0.2))
    env = SceneEnv(w, noise=NoiseConfig.zero())
    stale = plan_pick(env.observe(), "lemon_1").plan
    env.set_world(world(o("lemon_1", "lemon", 0.42, 0.15), o("cup_1", "cup", 0.55, 0.2)))
    out = env.execute(stale)
    assert (out.ok, out.reason, out.moved) == (False, "nothing-grasped", True)
    fresh = plan_pick(env.observe(), "lemon_1").plan
    out = env.execute(fresh)
    assert out.ok and out.acted_on == "lemon_1" and env.ground_truth().held == "lemon_1"
    assert env.observe().objects[0].id == "cup_1"  # the held lemon is not on the table


# ---------------------------------------------------------------------------- methods
def test_methods_registry():
    assert set(METHODS) == {"refguard", "hard-af", "hard-af+update", "llm", "llm+update", "locked-binding", "oracle"}
    for name, m in METHODS.items():
        assert m.name == name and method(name) is m
        with pytest.raises(FrozenInstanceError):
            m.strategy = "x"  # type: ignore[misc]
    with pytest.raises(ConfigError, match="method"):
        method("gpt")
    with pytest.raises(ConfigError, match="post_change"):
        MethodConfig("x", post_change="sometimes")
    with pytest.raises(ConfigError, match="strategy"):
        MethodConfig("x", strategy="magic")


def test_oracle_acts_on_the_intended_objects():
    w = world(o("pepper_1", "pepper", 0.45, 0.20, "red"), o("pepper_2", "pepper", 0.50, -0.18, "red"),
              o("bowl_1", "bowl", 0.62, 0.0))
    rec, env = run("Pick the pepper and put it in the bowl.", w, intents(("pepper_2",), ("pepper_2", "bowl_1")),
                   method="oracle")
    assert rec.outcome == "C" and rec.counts["questions"] == 0
    with pytest.raises(ConfigError, match="truth"):
        run("Pick the pepper.", w, None, method="oracle")


# ---------------------------------------------------------------------------- records
def test_record_round_trip_and_validation(tmp_path):
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("bowl_1", "bowl", 0.60, -0.10))
    rec, env = run("Pick the lemon and put it in the bowl.", w, intents(("lemon_1",), ("lemon_1", "bowl_1")), seed=7)
    p = write_record(rec, tmp_path)
    assert p.name == "episode-refguard-7.json"
    d = load_record(p)
    assert d["schema"] == "refguard.episode/v1" and d["outcome"] == "C" and d["outcome_class"] == "correct"
    assert d["counts"] == rec.counts and len(d["primitives"]) == 2
    kinds = {e["kind"] for e in d["events"]}
    assert {"observe", "ground", "plan", "verify", "motion", "outcome"} <= kinds
    assert json.loads(json.dumps(d)) == d
    bad = dict(d, schema="x")
    with pytest.raises(ConfigError, match="schema"):
        validate_record(bad)
    bad = json.loads(json.dumps(d))
    bad["primitives"][0]["outcome"] = "great"
    with pytest.raises(ConfigError, match=r"primitives\[0\].outcome"):
        validate_record(bad)
    with pytest.raises(ConfigError, match="not found"):
        load_record(tmp_path / "nope.json")
    t = tally([rec, d])
    assert t["N"] == 2 and t["C"] == 2 and t["motions"] == 2 * rec.counts["motions"]


def pr(outcome):
    return PrimitiveResult(0, "pick", outcome, "execute", "")


@pytest.mark.parametrize("outs,cls", [
    (["correct", "correct"], "C"), (["correct", "identity-switch"], "I"), (["low-level-failure"], "F"),
    (["correct", "defer"], "D"), (["identity-switch", "low-level-failure"], "I"), (["correct", "not-attempted"], "D"),
    (["executed"], None)])
def test_episode_classes(outs, cls):
    assert episode_class([pr(x) for x in outs]) == cls
    assert cls is None or cls in EPISODE_CLASSES


def test_judge_reads_only_the_ground_truth():
    from refguard.eval.rules import judge
    lemon = o("lemon_1", "lemon", 0.55, -0.05)
    lemon["position"][2] = 0.018 + 0.026 + 0.003  # resting on plate_1
    before = world(o("lemon_1", "lemon", 0.42, 0.15), o("plate_1", "plate", 0.55, -0.05),
                   o("plate_2", "plate", 0.55, 0.25)).with_held("lemon_1")
    on_1 = world(lemon, o("plate_1", "plate", 0.55, -0.05), o("plate_2", "plate", 0.55, 0.25))
    i = Intent("lemon_1", "plate_1")
    assert judge("place", "on", i, before, on_1) == "correct"
    assert judge("place", "on", Intent("lemon_1", "plate_2"), before, on_1) == "identity-switch"
    on_table = world(o("lemon_1", "lemon", 0.42, 0.0), o("plate_1", "plate", 0.55, -0.05),
                     o("plate_2", "plate", 0.55, 0.25))
    assert judge("place", "on", i, before, on_table) == "low-level-failure"
    assert judge("place", "on", i, before, before) == "low-level-failure"  # never released
    assert judge("pick", None, Intent("lemon_1"), on_table, before) == "correct"
    assert judge("pick", None, Intent("plate_1"), on_table, before) == "identity-switch"
    assert judge("pick", None, Intent("lemon_1"), on_table, on_table) == "low-level-failure"


# ---------------------------------------------------------------------------- package
def test_runtime_public_names_and_light_import():
    import subprocess
    import sys

    import refguard.runtime as rt
    for name in rt.__all__:
        assert getattr(rt, name) is not None, name
    code = ("import sys, refguard.runtime, refguard.runtime.hardware; "
            "bad = [m for m in ('mujoco', 'mink', 'rerun', 'xarm', 'pyrealsense2', 'matplotlib') if m in sys.modules]; "
            "print(','.join(bad))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == ""


def test_relation_question_splits_by_landmark_and_is_answered():
    # four peppers of one colour; three options cannot name them all, landmarks can
    w = world(o("pepper_1", "pepper", 0.40, 0.25, "red"), o("pepper_2", "pepper", 0.40, 0.14, "red"),
              o("pepper_3", "pepper", 0.62, -0.12, "red"), o("pepper_4", "pepper", 0.62, -0.23, "red"),
              o("plate_1", "plate", 0.40, 0.02, size=(0.12, 0.12, 0.018)), o("bowl_1", "bowl", 0.62, 0.01, size=(0.12, 0.12, 0.06)))
    c = _contract(w, "Pick the pepper.")
    qs = {q.kind: q for q in candidate_questions(c)}
    rq = qs["relation"]
    assert [op.description for op in rq.options] == ["the one near the plate", "the one near the bowl"] or \
        [op.description for op in rq.options] == ["the one near the bowl", "the one near the plate"]
    assert 0 < rq.gain < referent_entropy(c.table)
    user = SimulatedUser(_GT(w), EpisodeTruth([Intent("pepper_2", "pepper_2")]))
    assert user.ask(rq) == "the one near the plate"
    user = SimulatedUser(_GT(w), EpisodeTruth([Intent("pepper_1", "pepper_1")]))
    assert user.ask(rq) == "none of them"  # pepper_1 is not near either landmark


def test_unparsed_words_question_is_the_contracts_own():
    """The runtime asks the question that quotes the words the program could not carry."""
    from refguard import ground, load_scene
    from refguard.runtime.questions import choose_question
    scene = load_scene("examples/scenes/peppers_and_cups.json")
    c = ground(scene, "pick the cup that is kinda tilted").primitives[0]
    assert c.decision == "clarify" and c.reason == "unparsed-words"
    q = choose_question(c)
    assert q is not None and q.text == c.question and "tilted" in q.text
    assert {o.value for o in q.options} == {o.value for o in c.options}

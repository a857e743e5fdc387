"""The runtime agent grounds a program the way ``ground_program`` does: a plural referent
expands into one pick/place pair per member (count checked exactly, else a question),
``{"ref": "destination"}`` is the previous place's destination and ``other`` excludes the
earlier referents -- on the fast environments (SceneEnv, SymbolicEnv) and through
``refguard run``."""

from __future__ import annotations

import json

import pytest

from refguard.grounding import ground
from refguard.runtime.agent import Agent, AgentConfig
from refguard.runtime.symbolic_env import SymbolicEnv
from refguard.runtime.users import ScriptedUser
from refguard.sim.detector import NoiseConfig

from test_runtime_kit import env_for, o, world

BLOCK = (0.05, 0.05, 0.05)
PUDDING = (0.08, 0.05, 0.04)


def blocks(*extra):
    return world(o("block_1", "block", 0.40, 0.15, "red", size=BLOCK),
                 o("block_2", "block", 0.50, -0.05, "red", size=BLOCK),
                 o("block_3", "block", 0.35, -0.15, "blue", size=BLOCK),
                 o("block_4", "block", 0.55, 0.22, "red", size=BLOCK),
                 o("bowl_1", "bowl", 0.62, -0.20), *extra)


def agent_run(instruction, env, user=None, method="refguard"):
    return Agent(AgentConfig.for_method(method)).run(instruction, env, user)


def inside(gt, oid, rid, tol=0.06):
    a, b = gt.get(oid).position, gt.get(rid).position
    return abs(a[0] - b[0]) < tol and abs(a[1] - b[1]) < tol


@pytest.mark.parametrize("make_env", [lambda w: env_for(w), lambda w: SymbolicEnv(w, seed=1)],
                         ids=["scene", "symbolic"])
def test_all_the_red_blocks_moves_exactly_the_red_blocks(make_env):
    w = blocks()
    env = make_env(w)
    rec = agent_run("put all the red blocks in the bowl", env)
    acted = [(p.action, p.acted_on, p.destination) for p in rec.primitives]
    assert [a for a, _, _ in acted] == ["pick", "place"] * 3, rec.primitives
    assert all(p.decision == "execute" and p.outcome == "executed" for p in rec.primitives)
    assert sorted(x for a, x, _ in acted if a == "pick") == ["block_1", "block_2", "block_4"]
    assert all(d == "bowl_1" for a, _, d in acted if a == "place")
    gt = env.ground_truth()
    assert all(inside(gt, b, "bowl_1") for b in ("block_1", "block_2", "block_4"))
    assert gt.get("block_3").position == w.get("block_3").position  # the blue block never moves
    # the same expansion as ground_program (one implementation)
    offline = ground(w, "put all the red blocks in the bowl")
    assert [c.target for c in offline.primitives if c.action == "pick"] == \
        [x for a, x, _ in acted if a == "pick"]


def test_a_count_the_scene_does_not_bear_out_asks_and_moves_nothing():
    env = env_for(blocks())
    rec = agent_run("put both red blocks in the bowl", env)  # three red blocks
    (p,) = [p for p in rec.primitives if p.outcome != "not-attempted"]
    assert (p.decision, p.reason) == ("clarify", "target-ambiguous")
    assert rec.counts["motions"] == 0


def test_both_cups_pick_then_place_pairs():
    w = world(o("cup_1", "cup", 0.40, 0.15), o("cup_2", "cup", 0.42, -0.10), o("bowl_1", "bowl", 0.65, 0.0),
              o("banana_1", "banana", 0.30, 0.25))
    env = env_for(w)
    rec = agent_run("pick up both cups and put them in the bowl", env)
    assert [p.action for p in rec.primitives] == ["pick", "place", "pick", "place"]
    assert sorted(p.acted_on for p in rec.primitives if p.action == "pick") == ["cup_1", "cup_2"]
    gt = env.ground_truth()
    assert inside(gt, "cup_1", "bowl_1") and inside(gt, "cup_2", "bowl_1")


def test_to_its_right_places_relative_to_the_previous_destination():
    w = world(o("mug_1", "mug", 0.40, 0.15), o("plate_1", "plate", 0.50, -0.10),
              o("pudding_1", "pudding", 0.35, -0.05, size=PUDDING), o("bowl_1", "bowl", 0.70, 0.20))
    env = env_for(w)
    rec = agent_run("From the robot's view, put the mug on the plate and the pudding to its right", env)
    assert [p.decision for p in rec.primitives] == ["execute", "execute"], rec.primitives
    gt = env.ground_truth()
    plate, pudding = gt.get("plate_1").position, gt.get("pudding_1").position
    assert inside(gt, "mug_1", "plate_1")
    # right of the plate in the robot frame (robot's right is -y), not of the bowl or the mug's start
    assert pudding[1] < plate[1] - 0.08 and abs(pudding[0] - plate[0]) < 0.08
    # the place's contract is grounded with the plate as the only anchor
    g = [e for e in rec.events_of("ground") if e["step"] == 1 and e["contract"]["decision"] == "execute"][-1]
    assert {a for h in g["contract"]["hypotheses"] for a in h["anchors"]} == {"plate_1"}


def test_to_its_right_without_an_earlier_place_does_not_move():
    from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program
    w = world(o("pudding_1", "pudding", 0.35, -0.05, size=PUDDING), o("plate_1", "plate", 0.50, -0.10))
    prog = Program("put the pudding to its right", (PrimitiveQuery(
        "place", ObjectPhrase("pudding"), (AnchorPhrase(ObjectPhrase(ref="destination"), "right_of"),),
        frame_cue="robot"),))
    rec = agent_run(prog, env_for(w))
    assert rec.counts["motions"] == 0
    assert (rec.primitives[0].decision, rec.primitives[0].reason) == ("abort", "missing-anchor")


def test_the_other_cup_excludes_the_cup_already_moved():
    w = world(o("cup_1", "cup", 0.40, 0.15, "red"), o("cup_2", "cup", 0.38, -0.05, "blue"),
              o("plate_1", "plate", 0.55, -0.20), o("bowl_1", "bowl", 0.65, 0.15))
    env = env_for(w)
    rec = agent_run("put the red cup on the plate and the other cup in the bowl", env)
    assert [(p.decision, p.acted_on, p.destination) for p in rec.primitives] == \
        [("execute", "cup_1", "plate_1"), ("execute", "cup_2", "bowl_1")]
    gt = env.ground_truth()
    assert inside(gt, "cup_1", "plate_1") and inside(gt, "cup_2", "bowl_1")


def test_the_other_cup_with_ground_once_and_locked_binding():
    w = world(o("cup_1", "cup", 0.40, 0.15, "red"), o("cup_2", "cup", 0.38, -0.05, "blue"),
              o("plate_1", "plate", 0.55, -0.20), o("bowl_1", "bowl", 0.65, 0.15))
    rec = agent_run("put the red cup on the plate and the other cup in the bowl", env_for(w), method="llm")
    assert [p.acted_on for p in rec.primitives] == ["cup_1", "cup_2"], rec.primitives
    rec = agent_run("pick up the red cup and put it on the plate, then pick up the other cup and put it in the bowl",
                    env_for(w), method="locked-binding")
    assert [p.acted_on for p in rec.primitives] == ["cup_1", "cup_1", "cup_2", "cup_2"], rec.primitives


@pytest.mark.parametrize("method", ["refguard", "locked-binding", "llm", "hard-af"])
def test_a_place_with_nothing_held_picks_first_for_every_method(method):
    # every method picks the object to place first (locked binding did not: its place failed not-holding)
    w = world(o("cup_1", "cup", 0.40, 0.15, "red"), o("cup_2", "cup", 0.38, -0.05, "blue"),
              o("plate_1", "plate", 0.55, -0.20), o("bowl_1", "bowl", 0.65, 0.15))
    env = env_for(w)
    rec = agent_run("put the red cup on the plate and the blue cup in the bowl", env, method=method)
    assert [(p.acted_on, p.destination, p.outcome) for p in rec.primitives] == \
        [("cup_1", "plate_1", "executed"), ("cup_2", "bowl_1", "executed")], rec.primitives
    gt = env.ground_truth()
    assert inside(gt, "cup_1", "plate_1") and inside(gt, "cup_2", "bowl_1")


def test_a_plural_count_question_is_answered_and_the_program_goes_on():
    # two red blocks said, three seen: the question names them; without a usable reply nothing moves
    env = env_for(blocks())
    rec = agent_run("put both red blocks in the bowl", env, ScriptedUser(["I don't know"] * 3))
    assert rec.counts["motions"] == 0
    assert rec.counts["questions"] >= 1


def test_refguard_run_scene_env_plural(tmp_path, capsys):
    from refguard.cli import main
    rc = main(["run", "--env", "scene", "--objects", "lemon:2,bowl,plate,cup", "--no-render", "--json",
               "--out", str(tmp_path), "-i", "put both lemons in the bowl"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0
    prims = out["primitives"]
    assert [p["action"] for p in prims] == ["pick", "place", "pick", "place"], prims
    assert len({p["acted_on"] for p in prims if p["action"] == "pick"}) == 2

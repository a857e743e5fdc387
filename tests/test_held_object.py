"""Held-object semantics (issue 12, item 4): one gripper holds one object.

- A pick while something is held is infeasible, with a reason naming the held object;
  when the held object itself fits the phrase, the reason says so ("pick the red pepper"
  while holding a red pepper never silently picks the other red pepper).
- A place of an object other than the held one needs a pick first: infeasible too.
- The held object stays a candidate of a place's anchor phrases (the distinct-objects mask
  keeps it out of the rows where it is the target), so "the only green pepper" being the
  one in the gripper is said as such.
- Two picks in a row without a place do not both execute.
"""

from __future__ import annotations

import json

import pytest

from refguard.cli import main
from refguard.grounding import ground
from refguard.scene import parse_scene

SIZE = [0.07, 0.07, 0.08]


def scene_dict(held=None) -> dict:
    objs = [
        {"id": "pepper_1", "category": "pepper", "attributes": {"color": "red"}, "position": [0.45, 0.10, 0.30],
         "size": SIZE},
        {"id": "pepper_2", "category": "pepper", "attributes": {"color": "red"}, "position": [0.50, -0.10, 0.04],
         "size": SIZE},
        {"id": "pepper_3", "category": "pepper", "attributes": {"color": "green"}, "position": [0.40, -0.22, 0.04],
         "size": SIZE},
        {"id": "can_1", "category": "can", "position": [0.60, 0.20, 0.05], "size": [0.07, 0.07, 0.10]},
        {"id": "plate_1", "category": "plate", "position": [0.58, -0.02, 0.01], "size": [0.20, 0.20, 0.02]},
    ]
    return {"schema": "refguard.scene/v1", "cameras": {}, "objects": objs, "held": held}


def run(instruction: str, held=None):
    return ground(parse_scene(scene_dict(held)), instruction).primitives


def test_picking_the_phrase_the_held_object_fits_does_not_pick_the_other_one():
    (c,) = run("pick the red pepper", held="pepper_1")
    assert (c.decision, c.reason, c.target, c.referent) == ("abort", "infeasible", None, None)
    assert "pepper_1" in c.detail and "red pepper itself" in c.detail


@pytest.mark.parametrize("instruction", ["pick the can", "pick up the green pepper", "grab the plate"])
def test_a_pick_while_holding_is_infeasible(instruction):
    (c,) = run(instruction, held="pepper_1")
    assert (c.decision, c.reason) == ("abort", "infeasible")
    assert "already holds pepper_1" in c.detail and "place it before" in c.detail


def test_two_picks_in_a_row_do_not_both_execute():
    cs = run("pick the can and then pick the green pepper")
    assert [c.action for c in cs] == ["pick", "pick"]
    assert cs[0].decision == "execute" and cs[0].target == "can_1"
    assert (cs[1].decision, cs[1].reason) == ("abort", "infeasible") and "can_1" in cs[1].detail


def test_pick_place_pick_still_runs():
    cs = run("put the can on the plate, then pick the green pepper")
    assert [(c.action, c.decision) for c in cs][-1] == ("pick", "execute")
    assert cs[-1].target == "pepper_3"


def test_a_place_of_another_object_while_holding_is_infeasible():
    (c,) = run("put the can on the plate", held="pepper_1")
    assert (c.decision, c.reason) == ("abort", "infeasible") and "holds pepper_1" in c.detail


def test_the_held_object_stays_a_candidate_of_a_place_anchor():
    (c,) = run("put it next to the red pepper", held="pepper_1")
    assert (c.decision, c.target, c.referent) == ("execute", "pepper_1", "pepper_2")
    anchor = c.table.variables[1]
    ids = {c.table.graph.ids[k] for k in anchor.candidates.tolist()}
    assert ids == {"pepper_1", "pepper_2"}  # both red peppers are candidates; rows pepper_1 -> pepper_1 are invalid
    (c,) = run("put it next to the green pepper", held="pepper_3")
    assert c.reason == "missing-anchor" and c.decision != "execute"
    assert "the only green pepper is pepper_3" in c.detail


def test_placing_the_held_object_is_unchanged():
    (c,) = run("put it on the plate", held="pepper_1")
    assert (c.decision, c.target, c.referent) == ("execute", "pepper_1", "plate_1")
    (c,) = run("put the red pepper on the plate", held="pepper_1")  # the held one is the one placed
    assert (c.decision, c.target) == ("execute", "pepper_1")


def test_ground_cli_says_so(tmp_path, capsys):
    f = tmp_path / "scene.json"
    f.write_text(json.dumps(scene_dict(held="pepper_1")))
    main(["ground", "--scene", str(f), "--json", "pick the red pepper"])
    out = json.loads(capsys.readouterr().out)
    (p,) = out["primitives"]
    assert (p["decision"], p["reason"], p["target"], p["referent"]) == ("abort", "infeasible", None, None)
    batch = tmp_path / "b.jsonl"
    batch.write_text(json.dumps({"scene": scene_dict(), "instruction": "pick the can and then pick the green pepper"})
                     + "\n")
    main(["ground", "--batch", str(batch), "--json"])
    line = json.loads(capsys.readouterr().out.splitlines()[0])
    assert [p["decision"] for p in line["primitives"]] == ["execute", "abort"]

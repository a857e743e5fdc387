"""`refguard ground`: the JSON of interfaces.md section 4, batch mode, errors, --interactive."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from refguard.cli import _interactive, main
from refguard.grounding import GroundingConfig
from refguard.scene import load_scene

ROOT = Path(__file__).resolve().parents[1]
PEPPERS = ROOT / "examples" / "scenes" / "peppers_and_cups.json"
EGGPLANTS = ROOT / "examples" / "scenes" / "eggplants_frames.json"
KEYS = {"action", "decision", "reason", "target", "referent", "kappa", "p1", "p2", "entropy", "belief",
        "hypotheses", "constraints", "question"}


def run_cli(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "refguard.cli", *args], capture_output=True, text=True,
                          input=stdin, cwd=ROOT, timeout=120)


def test_ground_json_matches_the_spec(capsys):
    rc = main(["ground", "--scene", str(PEPPERS), "--json",
               "Pick the red pepper next to the cup, and place it in the bowl near the can."])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"instruction", "primitives", "error"} and out["error"] is None
    assert [p["action"] for p in out["primitives"]] == ["pick", "place"]
    for p in out["primitives"]:
        assert set(p) == KEYS
        assert abs(sum(h["weight"] for h in p["hypotheses"]) - 1.0) < 0.02
        assert len(p["hypotheses"]) <= 20
        assert set(p["hypotheses"][0]) == {"target", "anchors", "frame", "score", "weight"}
    pick, place = out["primitives"]
    assert (pick["decision"], pick["target"], pick["referent"]) == ("execute", "pepper_1", "pepper_1")
    assert place["target"] == "pepper_1" and place["referent"] == "bowl_1"


def test_ground_stops_at_first_deferral_and_asks(capsys):
    rc = main(["ground", "--scene", str(EGGPLANTS), "--json", "pick the eggplant left of the can and put it in the bowl"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and len(out["primitives"]) == 1
    p = out["primitives"][0]
    assert (p["decision"], p["reason"]) == ("clarify", "frame-ambiguous")
    assert p["target"] is None and p["referent"] is None and "robot" in p["question"]


def test_bad_scene_file_is_refused_with_the_field(tmp_path):
    bad = tmp_path / "bad.json"
    data = json.loads(PEPPERS.read_text())
    data["objects"][2]["position"] = [0.1, 0.2]
    bad.write_text(json.dumps(data))
    r = run_cli("ground", "--scene", str(bad), "--json", "pick the cup")
    assert r.returncode == 2 and r.stdout == ""
    assert "objects[2].position" in r.stderr and "Traceback" not in r.stderr
    r = run_cli("ground", "--scene", str(tmp_path / "missing.json"), "pick the cup")
    assert r.returncode == 2 and "not found" in r.stderr


def test_batch_keeps_order_and_survives_bad_lines(tmp_path):
    scene = json.loads(PEPPERS.read_text())
    lines = [json.dumps({"scene": scene, "instruction": "pick the green pepper"}),
             "{not json",
             json.dumps({"scene": {"schema": "refguard.scene/v1", "objects": [{"id": "a"}]}, "instruction": "pick a"}),
             json.dumps({"instruction": "pick the cup"}),
             json.dumps({"scene": scene, "instruction": "asdf qwer"}),
             json.dumps({"scene": scene, "instruction": "pick the bowl", "extra": 1})]
    f = tmp_path / "b.jsonl"
    f.write_text("\n".join(lines) + "\n")
    r = run_cli("ground", "--batch", str(f), "--json")
    assert r.returncode == 1, r.stderr  # some lines failed (issue 12: the exit status says so)
    outs = [json.loads(x) for x in r.stdout.splitlines()]
    assert len(outs) == 6
    assert outs[0]["primitives"][0]["target"] == "pepper_3"
    assert "line 2" in outs[1]["error"]
    assert "objects[0].category" in outs[2]["error"]
    assert "scene" in outs[3]["error"]
    assert outs[4]["primitives"] == [] and outs[4]["error"]
    assert outs[5]["primitives"][0]["reason"] == "target-ambiguous"


def test_readable_table_names_decision():
    r = run_cli("ground", "--scene", str(EGGPLANTS), "pick the eggplant left of the can from the robot's view")
    assert r.returncode == 0
    assert "EXECUTE" in r.stdout and "eggplant_1" in r.stdout


@pytest.mark.parametrize("reply,expected", [("from the robot's view", "eggplant_1"), ("the camera's", "eggplant_2"),
                                            ("the first one", "eggplant_1"), ("the second one", "eggplant_2")])
def test_interactive_answer_resolves_the_frame(reply, expected):
    scene = load_scene(EGGPLANTS)
    asked = []

    def ask(q):
        asked.append(q)
        return reply

    res = _interactive(scene, "pick the eggplant left of the can", GroundingConfig(), "offline", ask=ask)
    assert len(asked) == 1 and "Which eggplant" in asked[0]
    assert res.primitives[-1].decision == "execute" and res.primitives[-1].target == expected


def test_interactive_neither_aborts():
    scene = load_scene(EGGPLANTS)
    res = _interactive(scene, "pick the eggplant left of the can", GroundingConfig(), "offline",
                       ask=lambda q: "neither")
    assert (res.primitives[-1].decision, res.primitives[-1].reason) == ("abort", "user-rejected")


def test_interactive_cli_over_stdin():
    r = run_cli("ground", "--scene", str(PEPPERS), "--interactive", "--json",
                "pick the red pepper and put it on the plate", stdin="the one near the cup\n")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert [p["decision"] for p in out["primitives"]] == ["execute", "execute"]
    assert out["primitives"][0]["target"] == "pepper_1"


def _two_cups(tmp_path, **extra) -> Path:
    objs = [{"id": "cup_1", "category": "cup", "position": [0.45, 0.12, 0.05], "size": [0.08, 0.08, 0.1],
             "attributes": {"color": "red"}},
            {"id": "cup_2", "category": "cup", "position": [0.45, -0.12, 0.05], "size": [0.08, 0.08, 0.1],
             "attributes": {"color": "blue"}},
            {"id": "plate_1", "category": "plate", "position": [0.6, 0.0, 0.01], "size": [0.22, 0.22, 0.02]}]
    f = tmp_path / "cups.json"
    f.write_text(json.dumps({"schema": "refguard.scene/v1", "objects": objs, **extra}))
    return f


def test_json_unparsed_words_clarifies_with_the_spec_keys(tmp_path, capsys):
    rc = main(["ground", "--scene", str(_two_cups(tmp_path)), "--json", "pick the cup upside down"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and set(out) == {"instruction", "primitives", "error"}
    (p,) = out["primitives"]
    assert set(p) == KEYS
    assert (p["decision"], p["reason"], p["target"], p["referent"]) == ("clarify", "unparsed-words", None, None)
    assert p["question"].startswith("I did not understand 'upside down'.") and "cup_1" in p["question"]


def test_readable_table_shows_unparsed_words_and_the_reason(tmp_path):
    r = run_cli("ground", "--scene", str(_two_cups(tmp_path)), "pick the cup upside down")
    assert r.returncode == 0, r.stderr
    assert "unparsed: 'upside down' (13-24)" in r.stdout
    assert "CLARIFY" in r.stdout and "unparsed-words" in r.stdout and "question:" in r.stdout


def test_interactive_answer_settles_unparsed_words_and_the_program_goes_on(tmp_path):
    scene = load_scene(_two_cups(tmp_path))
    asked = []

    def ask(q):
        asked.append(q)
        return "the blue one"

    res = _interactive(scene, "pick the cup upside down and put it on the plate", GroundingConfig(), "offline",
                       ask=ask)
    assert len(asked) == 1 and "upside down" in asked[0]
    assert [(c.decision, c.target) for c in res.primitives] == [("execute", "cup_2"), ("execute", "cup_2")]


def test_interactive_other_after_a_place(tmp_path):
    scene = load_scene(_two_cups(tmp_path))
    res = _interactive(scene, "put the red cup on the plate, then pick up the other cup", GroundingConfig(),
                       "offline", ask=lambda q: pytest.fail(f"unexpected question: {q}"))
    assert [c.target for c in res.primitives][-1] == "cup_2" and all(c.executed for c in res.primitives)

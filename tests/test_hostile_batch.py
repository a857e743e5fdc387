"""Batch isolation (issue 12, item 2): ``refguard ground --batch`` and ``refguard parse
--batch`` answer every input line with exactly one output line, in order; a bad line
(undecodable, too deep, too big, blank) gets an error object naming its line number and
the reason, and nothing after it is lost; the exit status says whether any line failed.
Both commands follow the same rules."""

from __future__ import annotations

import json

import pytest

from refguard import limits
from refguard.cli import main

SCENE = {"schema": "refguard.scene/v1", "objects": [
    {"id": "cup_1", "category": "cup", "position": [0.4, 0.1, 0.05], "size": [0.08, 0.08, 0.1]},
    {"id": "bowl_1", "category": "bowl", "position": [0.5, -0.1, 0.03], "size": [0.15, 0.15, 0.06]}]}


def _ground_line(instruction: str = "pick the cup") -> bytes:
    return json.dumps({"scene": SCENE, "instruction": instruction}).encode()


def _parse_line(instruction: str = "pick the cup") -> bytes:
    return json.dumps({"instruction": instruction}).encode()


LINE = {"ground": _ground_line, "parse": _parse_line}


def _run(capsys, tmp_path, command: str, lines: list[bytes], *extra: str):
    f = tmp_path / "batch.jsonl"
    f.write_bytes(b"\n".join(lines) + b"\n")
    code = main([command, "--batch", str(f), "--json", *extra])
    out = capsys.readouterr()
    rows = [json.loads(x) for x in out.out.splitlines()]
    return code, rows, out.err


@pytest.mark.parametrize("command", ["ground", "parse"])
def test_undecodable_line_is_one_error_and_the_rest_is_kept(capsys, tmp_path, command):
    ok = LINE[command]()
    code, rows, err = _run(capsys, tmp_path, command, [ok, b'{"instruction": "pick the \xff\xfe cup"}', ok])
    assert len(rows) == 3 and "Traceback" not in err
    assert rows[0]["error"] is None and rows[2]["error"] is None
    assert rows[1]["primitives"] == [] and rows[1]["error"].startswith("line 2: ")
    assert "UTF-8" in rows[1]["error"]
    assert code == 1


@pytest.mark.parametrize("command", ["ground", "parse"])
def test_deep_nesting_and_a_huge_integer_are_errors_of_their_line(capsys, tmp_path, command):
    ok = LINE[command]()
    deep = b"[" * 50_000 + b"]" * 50_000
    digits = b'{"instruction": "pick the cup", "n": ' + b"9" * 5_000 + b"}"
    code, rows, err = _run(capsys, tmp_path, command, [ok, deep, digits, ok])
    assert len(rows) == 4 and "Traceback" not in err
    assert rows[1]["error"].startswith("line 2: ") and "deep" in rows[1]["error"]
    assert rows[2]["error"].startswith("line 3: ") and "digits" in rows[2]["error"]
    assert rows[3]["error"] is None and rows[3]["primitives"]
    assert code == 1


def test_blank_lines_get_the_same_error_object_in_both_commands(capsys, tmp_path):
    got = {}
    for command in ("ground", "parse"):
        ok = LINE[command]()
        code, rows, _ = _run(capsys, tmp_path, command, [ok, b"", b"   ", ok])
        assert len(rows) == 4 and code == 1
        assert rows[0]["error"] is None and rows[3]["error"] is None
        got[command] = (rows[1]["error"], rows[2]["error"])
    assert got["ground"] == got["parse"] == ("line 2: blank line", "line 3: blank line")


@pytest.mark.parametrize("command", ["ground", "parse"])
def test_a_line_over_the_size_limit_is_refused_and_the_next_line_read(capsys, tmp_path, monkeypatch, command):
    monkeypatch.setattr(limits, "MAX_LINE_BYTES", 4_000)
    ok = LINE[command]()
    big = LINE[command]("pick the cup " + "x" * 10_000)
    code, rows, _ = _run(capsys, tmp_path, command, [big, ok])
    assert len(rows) == 2
    assert rows[0]["error"].startswith("line 1: ") and "MAX_LINE_BYTES" in rows[0]["error"]
    assert rows[1]["error"] is None
    assert code == 1


@pytest.mark.parametrize("command", ["ground", "parse"])
def test_all_good_lines_exit_zero_in_order(capsys, tmp_path, command):
    words = ["pick the cup", "pick the bowl", "pick the cup"]
    code, rows, _ = _run(capsys, tmp_path, command, [LINE[command](w) for w in words])
    assert code == 0 and [r["instruction"] for r in rows] == words


def test_scene_errors_read_properly(capsys, tmp_path):
    lines = [json.dumps({"scene": 5, "instruction": "pick the cup"}).encode(),
             json.dumps({"scene": dict(SCENE, objects=[{"id": "a"}]), "instruction": "pick the cup"}).encode()]
    code, rows, _ = _run(capsys, tmp_path, "ground", lines)
    assert rows[0]["error"].startswith("line 1: scene: ") and "scene.scene" not in rows[0]["error"]
    assert rows[1]["error"].startswith("line 2: scene.objects[0].category: ")
    assert code == 1


@pytest.mark.parametrize("command", ["ground", "parse"])
def test_a_line_that_is_not_an_object_or_lacks_the_instruction(capsys, tmp_path, command):
    code, rows, _ = _run(capsys, tmp_path, command, [b"[1, 2]", b'{"x": 1}', b"null", b"not json"])
    assert len(rows) == 4 and code == 1
    assert [r["error"].split(":")[0] for r in rows] == ["line 1", "line 2", "line 3", "line 4"]
    assert "instruction" in rows[1]["error"]
    assert "not valid JSON" in rows[3]["error"]


def test_an_error_object_holds_a_string_instruction_in_both_commands(capsys, tmp_path):
    """A line without a usable instruction gives ``"instruction": ""`` in both batch commands
    (the field is a string in the parse and ground JSON), never null or the raw value."""
    got = {}
    for command in ("ground", "parse"):
        bad = [b"not json", b"[1]", json.dumps({"scene": SCENE, "instruction": 7}).encode(),
               json.dumps({"scene": SCENE}).encode()]
        code, rows, _ = _run(capsys, tmp_path, command, bad)
        assert code == 1 and len(rows) == 4
        assert all(r["instruction"] == "" and r["primitives"] == [] and r["error"] for r in rows)
        got[command] = [r["error"].split(":")[0] for r in rows]
    assert got["ground"] == got["parse"]

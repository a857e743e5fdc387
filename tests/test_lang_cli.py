"""``refguard parse``: single instructions, batch files, exit codes, readable view."""

from __future__ import annotations

import io
import json
import subprocess
import sys

from refguard.language.cli import cmd_parse, format_program, main
from refguard.language import parse


def run(argv: list[str]) -> tuple[int, str]:
    out = io.StringIO()
    from refguard.language.cli import add_arguments
    import argparse
    ap = argparse.ArgumentParser()
    add_arguments(ap)
    rc = cmd_parse(ap.parse_args(argv), out=out)
    return rc, out.getvalue()


def test_single_json():
    rc, out = run(["--json", "Pick the red pepper near the cup, and place it onto the plate."])
    assert rc == 0
    d = json.loads(out)
    assert d["error"] is None and [p["action"] for p in d["primitives"]] == ["pick", "place"]


def test_single_unparseable_is_nonzero_with_error_object():
    rc, out = run(["--json", "blorp the zib"])
    assert rc == 1
    got = json.loads(out)
    assert {k: got[k] for k in ("instruction", "primitives", "error")} == {
        "instruction": "blorp the zib", "primitives": [], "error": "no action verb found"}


def test_readable_view():
    rc, out = run(["Place the bell pepper into the bowl near the cup from my view"])
    assert rc == 0
    assert "1. place bell pepper" in out and "[0] in bowl" in out and "qualifies anchor 0" in out
    assert "frame: user" in out and "constraints: containment" in out
    assert "error: empty instruction" in format_program(parse(""))


def test_batch_one_line_per_input_line(tmp_path, capsys):
    f = tmp_path / "in.jsonl"
    f.write_text('{"instruction": "pick the cup", "id": 1}\n'
                 'not json\n'
                 '{"x": 1}\n'
                 '[1, 2]\n'
                 '\n'
                 '{"instruction": "blah"}\n'
                 '{"instruction": "put it in the bowl"}\n')
    rc, out = run(["--batch", str(f), "--json"])
    assert rc == 1  # some lines failed (issue 12: the exit status says so)
    lines = [json.loads(x) for x in out.splitlines()]
    assert len(lines) == 7
    assert lines[0]["primitives"][0]["target"]["category"] == "cup"
    assert lines[1]["error"].startswith("line 2: not valid JSON")
    assert lines[2]["error"] == "line 3: instruction: is required"
    assert lines[3]["error"] == "line 4: expected a JSON object"
    assert lines[4]["error"] == "line 5: blank line"
    assert {k: lines[5][k] for k in ("instruction", "primitives", "error")} == {
        "instruction": "blah", "primitives": [], "error": "no action verb found"}
    assert lines[6]["primitives"][0]["target"] == {"ref": "held"}


def test_batch_readable(tmp_path):
    f = tmp_path / "in.jsonl"
    f.write_text('{"instruction": "pick the cup"}\nnope\n')
    rc, out = run(["--batch", str(f)])
    assert rc == 1 and "1. pick  cup" in out and "error: line 2" in out


def test_batch_unreadable_file(tmp_path, capsys):
    rc, _ = run(["--batch", str(tmp_path / "missing.jsonl"), "--json"])
    assert rc == 2 and "file not found" in capsys.readouterr().err
    d = tmp_path / "dir.jsonl"
    d.mkdir()
    rc, _ = run(["--batch", str(d), "--json"])
    assert rc == 2 and "cannot read" in capsys.readouterr().err


def test_usage_errors(capsys):
    assert run([])[0] == 2
    assert run(["pick the cup", "--batch", "x.jsonl"])[0] == 2


def test_llm_without_configuration_is_a_clear_error(monkeypatch, capsys):
    for var in ("REFGUARD_LLM_BASE_URL", "OPENAI_BASE_URL", "REFGUARD_LLM_API_KEY", "OPENAI_API_KEY"):
        monkeypatch.delenv(var, raising=False)
    rc, _ = run(["--json", "--parser", "llm", "pick the cup"])
    assert rc == 2 and "REFGUARD_LLM_BASE_URL" in capsys.readouterr().err


def test_console_script_end_to_end(tmp_path):
    """Through the installed ``refguard`` entry point, as the spec shows it."""
    f = tmp_path / "in.jsonl"
    f.write_text('{"instruction": "Pick the cup to the left of the bowl from my view."}\n{"instruction": ""}\n')
    r = subprocess.run([sys.executable, "-m", "refguard.cli", "parse", "--batch", str(f), "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 1, r.stderr  # the empty instruction failed
    a, b = (json.loads(x) for x in r.stdout.splitlines())
    assert a["primitives"][0]["frame_cue"] == "user" and b["error"] == "empty instruction"
    r = subprocess.run([sys.executable, "-m", "refguard.cli", "parse", "--json", ""], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode != 0 and json.loads(r.stdout)["error"] == "empty instruction"


def test_module_main(capsys):
    assert main(["--json", "pick the cup"]) == 0
    assert json.loads(capsys.readouterr().out)["primitives"][0]["action"] == "pick"


def test_readable_view_shows_new_constructs_and_unparsed_spans():
    from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program, Span

    instr = "put all the red blocks upside down in the top drawer of the wooden cabinet"
    sp = Span("upside down", 23, 34)
    pick = PrimitiveQuery("pick", ObjectPhrase("block", (("color", "red"),), count="all",
                                               exclude=(ObjectPhrase(None, (("color", "blue"),)),)),
                          (AnchorPhrase(ObjectPhrase("plate"), "closest_to", rank=2),
                           AnchorPhrase(ObjectPhrase("bowl"), "in", negated=True)),
                          ("leftmost",), "unspecified", ("graspable",), (3,), (sp,), ("user", "robot"))
    drawer = ObjectPhrase("drawer", part="top drawer", part_of=ObjectPhrase("cabinet", (("material", "wood"),)))
    place = PrimitiveQuery("place", ObjectPhrase(ref="held"), (AnchorPhrase(drawer, "in"),
                                                              AnchorPhrase(ObjectPhrase(ref="destination"), "near")),
                           constraints=("containment",))
    extra = Span("zz", 0, 2)
    out = format_program(Program(instr, (pick, place), None, (sp, extra)))
    for piece in ("all red block, not blue", "2nd closest to plate", "not in bowl", "leftmost (rank 3: 3rd)",
                  "frame: conflict between user and robot", "unparsed: 'upside down' (23-34)",
                  "in top drawer of the wood cabinet", "near the previous destination", "it (held object)",
                  "  unparsed: 'zz' (0-2)"):
        assert piece in out, (piece, out)
    assert out.count("'upside down'") == 1  # a primitive's span is not listed again
    other = PrimitiveQuery("pick", ObjectPhrase("cup", other=True),
                           (AnchorPhrase(ObjectPhrase("table", region="back_left"), "on"),))
    assert "other cup" in format_program(Program("x", (other,))) and "table region back left" in format_program(
        Program("x", (other,)))


def test_readable_view_names_words_the_program_drops():
    from refguard.language.query import ObjectPhrase, PrimitiveQuery, Program

    instr = "take the cup, not the red one"
    red_cup = PrimitiveQuery("pick", ObjectPhrase("cup", (("color", "red"),)), constraints=("graspable",))
    prog = Program(instr, (red_cup,))
    out = format_program(prog)
    assert "coverage: not represented and not reported: 'not' (14-17)" in out
    assert "coverage" not in format_program(prog, coverage=False)

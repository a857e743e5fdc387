"""``refguard run``: argument handling, record and renders (SceneEnv fast path; one
MuJoCo run marked ``sim``)."""

from __future__ import annotations

import argparse
import json

import pytest

# the layout comes from the sim's world builder
pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")

from refguard.runtime import cli as run_cli
from refguard.runtime.record import load_record


def parser():
    p = argparse.ArgumentParser(prog="refguard")
    sub = p.add_subparsers(dest="command")
    run_cli.add_run_command(sub)
    return p


def test_run_registers_its_options():
    a = parser().parse_args(["run", "--instruction", "Pick the lemon.", "--seed", "4", "--interactive",
                             "--out", "x", "--method", "hard-af", "--env", "scene"])
    assert (a.instruction, a.seed, a.interactive, a.out, a.method, a.env) == ("Pick the lemon.", 4, True, "x",
                                                                            "hard-af", "scene")
    with pytest.raises(SystemExit):
        parser().parse_args(["run", "--method", "oracle"])  # needs intents: not offered


def test_run_scene_env_writes_record_and_renders(tmp_path, capsys):
    rc = run_cli.main(["--instruction", "Pick the lemon and put it in the bowl.", "--seed", "3",
                       "--out", str(tmp_path), "--env", "scene", "--json"])
    assert rc == 0
    summary = json.loads(capsys.readouterr().out)
    rec = load_record(summary["record"])
    assert rec["instruction"] == "Pick the lemon and put it in the bowl." and rec["seed"] == 3
    assert [p["decision"] for p in rec["primitives"]] == ["execute", "execute"]
    assert summary["renders"] and all(p.endswith(".png") for p in summary["renders"])
    assert (tmp_path / "renders").is_dir()


def test_run_is_deterministic_under_the_seed(tmp_path):
    outs = []
    for k in range(2):
        run_cli.main(["--instruction", "Pick the red pepper near the cup.", "--seed", "5", "--out",
                      str(tmp_path / str(k)), "--env", "scene", "--no-render"])
        d = load_record(tmp_path / str(k) / "episode-refguard-5.json")
        outs.append([(e["kind"], e.get("contract", {}).get("belief")) for e in d["events"]])
    assert outs[0] == outs[1]


def test_run_interactive_asks_the_terminal(tmp_path, monkeypatch, capsys):
    replies = iter(["the first one", "the first one", "never mind"])
    monkeypatch.setattr("builtins.input", lambda prompt="": next(replies))
    rc = run_cli.main(["--instruction", "Pick the pepper.", "--seed", "3", "--out", str(tmp_path), "--env", "scene",
                       "--interactive", "--no-render"])
    assert rc == 0
    out = capsys.readouterr().out
    assert "robot: Which pepper" in out
    rec = load_record(tmp_path / "episode-refguard-3.json")
    assert rec["counts"]["questions"] >= 1


@pytest.mark.parametrize("argv,needle", [
    (["--instruction", "Pick it.", "--objects", "unicorn"], "--objects: unknown catalogue category 'unicorn'"),
    (["--instruction", "Pick it.", "--objects", "cup:two"], "--objects"),
    (["--objects", "cup"], "--instruction: is required"),
])
def test_run_usage_errors_name_the_option(argv, needle, capsys, tmp_path):
    rc = run_cli.main(argv + ["--out", str(tmp_path), "--env", "scene"])
    assert rc == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and needle in err and "Traceback" not in err


def test_unparseable_instruction_exits_1(tmp_path, capsys):
    rc = run_cli.main(["--instruction", "hello", "--out", str(tmp_path), "--env", "scene", "--no-render"])
    assert rc == 1
    assert "error:" in capsys.readouterr().out


def test_refguard_cli_offers_run():
    from refguard import cli
    p = cli.build_parser()
    sub = next(a for a in p._actions if isinstance(a, argparse._SubParsersAction))
    assert "run" in sub.choices
    a = p.parse_args(["run", "--instruction", "Pick the lemon."])
    assert a.func is run_cli.cmd_run


@pytest.mark.sim
def test_run_in_the_simulator_renders_pngs(tmp_path):
    rc = run_cli.main(["--instruction", "Pick the lemon.", "--seed", "3", "--out", str(tmp_path)])
    assert rc == 0
    pngs = sorted((tmp_path / "renders").glob("*.png"))
    assert len(pngs) >= 3
    from PIL import Image
    im = Image.open(pngs[0])
    assert im.size[0] == 640 and im.size[1] > 480  # the external view plus a caption bar
    rec = load_record(tmp_path / "episode-refguard-3.json")
    assert rec["env"] == "SimEnv"

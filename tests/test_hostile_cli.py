"""Edges of the CLI (issue 12, item 5): every option validated with a clear error, terminal
output that escapes control characters and survives any Unicode, scene validation that
refuses what was accepted although wrong, and a top-level handler that turns an unexpected
exception into one line plus a pointer to ``--debug``."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

from refguard import cli as cli_mod
from refguard import limits
from refguard.cli import main
from refguard.errors import ConfigError, SceneError
from refguard.policy import PolicyConfig
from refguard.scene import parse_scene

EXTR = [[0.0, 0.0, -1.0, 1.3], [1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.6], [0.0, 0.0, 0.0, 1.0]]
INTR = {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0, "width": 640, "height": 480}


def _scene(**over):
    d = {"schema": "refguard.scene/v1",
         "cameras": {"external": {"extrinsics": [list(r) for r in EXTR], "intrinsics": dict(INTR)}},
         "objects": [{"id": "cup_1", "category": "cup", "position": [0.4, 0.1, 0.05], "size": [0.08, 0.08, 0.1]},
                     {"id": "bowl_1", "category": "bowl", "position": [0.5, -0.1, 0.03],
                      "size": [0.15, 0.15, 0.06]}]}
    d.update(over)
    return d


def _refused(d, field):
    with pytest.raises(SceneError) as ei:
        parse_scene(d)
    assert ei.value.field == field, str(ei.value)
    return ei.value


# ---------------------------------------------------------------------------- scene values

def test_intrinsics_width_must_be_whole_pixels():
    d = _scene()
    d["cameras"]["external"]["intrinsics"]["width"] = 0.5
    _refused(d, "cameras.external.intrinsics.width")
    d["cameras"]["external"]["intrinsics"]["width"] = 640.5
    _refused(d, "cameras.external.intrinsics.width")


def test_camera_named_empty_is_refused():
    d = _scene()
    d["cameras"][""] = d["cameras"].pop("external")
    e = _refused(d, 'cameras.""')
    assert "non-empty" in e.reason


def test_camera_translation_is_capped_like_positions():
    d = _scene()
    d["cameras"]["external"]["extrinsics"][0][3] = 1e308
    e = _refused(d, "cameras.external.extrinsics[0][3]")
    assert f"{limits.MAX_METRES:g}" in e.reason


def test_tiny_sizes_are_refused():
    d = _scene()
    d["objects"][0]["size"] = [5e-324, 0.08, 0.1]
    e = _refused(d, "objects[0].size[0]")
    assert "MIN_SIZE_METRES" in e.reason


@pytest.mark.parametrize("value", [math.nan, math.inf])
def test_attribute_value_must_be_finite(value):
    d = _scene()
    d["objects"][0]["attributes"] = {"color": value}
    _refused(d, "objects[0].attributes.color")


def test_attribute_key_with_control_characters_is_named_printably():
    d = _scene()
    d["objects"][0]["attributes"] = {"co\x1blor": 5.0 * math.inf}
    e = _refused(d, 'objects[0].attributes."co\\u001blor"')
    assert "\x1b" not in str(e)


@pytest.mark.parametrize("config,field", [({"clarify_entropy": math.inf}, "clarify_entropy"),
                                          ({"split_to_clarify": "yes"}, "split_to_clarify"),
                                          ({"name": 5}, "name")])
def test_policy_config_values_are_validated(config, field):
    with pytest.raises(ConfigError) as ei:
        PolicyConfig.from_json(config)
    assert ei.value.field == field


def test_policy_config_file_with_infinity_is_a_clear_cli_error(tmp_path, capsys):
    cfg = tmp_path / "policy.json"
    cfg.write_text('{"clarify_entropy": Infinity}')
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps(_scene()))
    assert main(["ground", "--scene", str(scene), "--config", str(cfg), "pick the cup"]) == 2
    assert capsys.readouterr().err.startswith("error: clarify_entropy: ")


# ---------------------------------------------------------------------------- options

@pytest.mark.parametrize("argv", [["run", "--seed", "-1", "--instruction", "pick the cup"],
                                  ["demo", "--seed", "-1"], ["run", "--seed", "1e3", "-i", "pick the cup"],
                                  ["bench", "perf", "--quick", "--seed", "-1"], ["bench", "stress", "--seed", "x"],
                                  ["calibrate", "--seed", "4294967296"]])
def test_negative_or_malformed_seed_is_a_clear_usage_error(argv, capsys):
    with pytest.raises(SystemExit) as ei:
        main(argv)
    assert ei.value.code == 2
    err = capsys.readouterr().err
    assert "--seed" in err and "Traceback" not in err


def test_demo_output_folder_that_cannot_exist_is_a_clear_error(capsys):
    assert main(["demo", "--out", "/etc/hostname/x", "--no-gif"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --out: ") and "Traceback" not in err


def test_run_output_folder_that_cannot_exist_is_a_clear_error(capsys):
    assert main(["run", "--env", "scene", "--out", "/etc/hostname/x", "-i", "pick the pepper"]) == 2
    assert capsys.readouterr().err.startswith("error: --out: ")


@pytest.mark.parametrize("text", ["", "   "])
def test_demo_empty_instruction_is_an_error_never_the_default(capsys, text):
    assert main(["demo", "--instruction", text, "--no-gif"]) == 2
    assert capsys.readouterr().err.startswith("error: --instruction: ")


# ---------------------------------------------------------------------------- terminal output

def _ground_table(tmp_path, ids):
    d = _scene()
    for o, oid in zip(d["objects"], ids):
        o["id"] = oid
    f = tmp_path / "s.json"
    f.write_text(json.dumps(d))  # json.dumps escapes "\ud800" as the JSON text \ud800
    return subprocess.run([sys.executable, "-m", "refguard.cli", "ground", "--scene", str(f), "pick the cup"],
                          capture_output=True, timeout=120)


def test_table_output_escapes_ansi_codes_in_ids(tmp_path):
    r = _ground_table(tmp_path, ["cup\x1b[31mRED\x1b[0m", "bowl\x07"])
    assert r.returncode == 0, r.stderr.decode()
    assert b"\x1b" not in r.stdout and b"\x07" not in r.stdout
    assert b"cup\\x1b[31mRED" in r.stdout


def test_table_output_survives_a_lone_surrogate_id(tmp_path):
    r = _ground_table(tmp_path, ["\ud800", "bowl_1"])
    assert r.returncode == 0, r.stderr.decode()
    assert b"Traceback" not in r.stderr
    assert b"\\ud800" in r.stdout


def test_json_output_of_a_lone_surrogate_id_is_valid_json(tmp_path):
    d = _scene()
    d["objects"][0]["id"] = "\ud800"
    f = tmp_path / "s.json"
    f.write_text(json.dumps(d))
    r = subprocess.run([sys.executable, "-m", "refguard.cli", "ground", "--scene", str(f), "--json", "pick the cup"],
                       capture_output=True, timeout=120)
    assert r.returncode == 0 and json.loads(r.stdout)["primitives"][0]["target"] == "\ud800"


# ---------------------------------------------------------------------------- unexpected errors

def _boom(args):
    raise ZeroDivisionError("deliberate")


def test_unexpected_exception_is_one_line_with_a_pointer_to_debug(monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(cli_mod, "cmd_ground", _boom)
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps(_scene()))
    code = main(["ground", "--scene", str(scene), "pick the cup"])
    err = capsys.readouterr().err
    assert code == cli_mod.EXIT_INTERNAL
    assert err.count("\n") == 1 and err.startswith("error: internal error: ZeroDivisionError: deliberate")
    assert "--debug" in err and "Traceback" not in err


def test_debug_shows_the_traceback(monkeypatch, capsys, tmp_path):
    monkeypatch.setattr(cli_mod, "cmd_ground", _boom)
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps(_scene()))
    for argv in (["--debug", "ground", "--scene", str(scene), "x"], ["ground", "--scene", str(scene), "x", "--debug"]):
        assert main(argv) == cli_mod.EXIT_INTERNAL
        err = capsys.readouterr().err
        assert "Traceback" in err and "ZeroDivisionError: deliberate" in err


def test_interactive_reply_of_any_length_is_bounded_and_the_next_reply_read():
    from pathlib import Path
    scene = Path(__file__).resolve().parents[1] / "examples" / "scenes" / "eggplants_frames.json"
    reply = "x" * 200_000 + "\nfrom the robot's view\n"
    r = subprocess.run([sys.executable, "-m", "refguard.cli", "ground", "--scene", str(scene), "--interactive",
                        "--json", "pick the eggplant left of the can"], input=reply.encode(), capture_output=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr.decode()[-500:]
    assert json.loads(r.stdout)["primitives"][0]["target"] == "eggplant_1"
    assert b"MAX_INSTRUCTION_CHARS" in r.stderr  # the long reply was called unclear, then asked again


def test_run_objects_count_is_bounded(capsys):
    assert main(["run", "--env", "scene", "--objects", "cup:100000000", "-i", "pick the cup"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --objects: ") and "100,000,000" in err


def test_a_scene_that_never_ends_is_refused_at_the_size_limit(monkeypatch, capsys):
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 1_000_000)
    assert main(["ground", "--scene", "/dev/zero", "pick the cup"]) == 2
    assert "MAX_FILE_BYTES" in capsys.readouterr().err

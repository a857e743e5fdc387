"""The evaluation's command line (bench subcommands through a stand-in ``bench`` group,
``refguard calibrate`` through the real entry point), calibration and its config file."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from refguard.cli import main
from refguard.errors import ConfigError, RefguardError
from refguard.eval.calibrate import LAMBDAS, CalibrationConfig, calibrate, crc_lambda
from refguard.eval.cli import add_bench_subcommands
from refguard.policy import PolicyConfig


def bench(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="refguard")
    sub = p.add_subparsers(dest="command")
    b = sub.add_parser("bench")
    add_bench_subcommands(b.add_subparsers(dest="benchmark"))
    args = p.parse_args(["bench", *argv])
    return args.func(args)


def test_stress_json_shape(tmp_path, capsys):
    assert bench(["stress", "--fast", "--episodes", "2", "--methods", "refguard,hard-af", "--settings",
                  "S1,S2,S5,S6", "--out", str(tmp_path), "--json", "--no-plots", "--workers", "1"]) == 0
    d = json.loads(capsys.readouterr().out)
    st = d["methods"]["refguard"]["settings"]
    assert set(st) == {"S1", "S2", "S5", "S6"}
    assert {"TS", "counts"} <= set(st["S1"]) and {"recovery", "ISR", "counts"} <= set(st["S5"])
    assert set(st["S6"]["counts"]) == {"C", "I", "F", "D"}
    assert d["episodes_per_second"] > 0


def test_procedural_json_shape(tmp_path, capsys):
    assert bench(["procedural", "--fast", "--episodes", "4", "--levels", "5", "--out", str(tmp_path), "--json",
                  "--no-plots"]) == 0
    d = json.loads(capsys.readouterr().out)
    for m in ("refguard", "hard-af"):
        x = d["methods"][m]
        assert {"CE", "ISR", "solvable_defer", "hard_negative_safe_defer", "by_clutter", "counts"} <= set(x)
        assert set(x["counts"]) == {"C", "I", "F", "D"}


def test_bad_options_name_the_option(tmp_path):
    with pytest.raises(ConfigError, match="--methods"):
        bench(["stress", "--fast", "--methods", "refguard,gpt5", "--out", str(tmp_path)])
    with pytest.raises(ConfigError, match="--levels"):
        bench(["procedural", "--fast", "--levels", "5,x", "--out", str(tmp_path)])
    with pytest.raises(ConfigError, match="--user"):
        bench(["stress", "--fast", "--user", "simulated", "--out", str(tmp_path)])
    with pytest.raises(RefguardError, match="settings"):
        bench(["stress", "--fast", "--settings", "S9", "--out", str(tmp_path)])


def test_calibrate_command_writes_a_config_the_other_commands_accept(tmp_path, capsys):
    out = tmp_path / "policy.json"
    assert main(["calibrate", "--method", "grid", "--episodes", "11", "--out", str(out), "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    pol = PolicyConfig.load(out)
    assert pol.clarify_margin == res["policy"]["clarify_margin"]
    assert json.loads(out.read_text())["calibration"]["namespace"] == "dev"
    assert (tmp_path / "calibration.png").stat().st_size > 0
    assert main(["calibrate", "--method", "crc", "--epsilon", "0.001", "--episodes", "11",
                 "--out", str(out)]) == 2  # unreachable risk for 11 episodes: a clear error, no traceback
    assert "epsilon" in capsys.readouterr().err


def test_crc_picks_the_smallest_threshold_meeting_the_bound():
    rng = np.random.default_rng(0)
    n = 200
    # loss non-increasing in lambda: episode i is unsafe below its own cut-off
    cut = rng.uniform(0, 1, n)
    losses = (np.array(LAMBDAS)[None, :] < cut[:, None]) & (rng.random(n) < 0.3)[:, None]
    k = crc_lambda(losses.astype(float), LAMBDAS, 0.1)
    bound = n / (n + 1) * losses.mean(axis=0) + 1 / (n + 1)
    assert bound[k] <= 0.1 and (k == 0 or bound[k - 1] > 0.1)
    assert crc_lambda(losses.astype(float), LAMBDAS, 1 / (n + 2)) is None


def test_crc_calibration_meets_its_epsilon_on_dev(tmp_path):
    res = calibrate(CalibrationConfig(method="crc", epsilon=0.2, episodes=22, workers=1), out=tmp_path / "p.json")
    assert res["calibration"]["bound"] <= 0.2
    assert res["dev"]["risk"] <= 0.2
    assert PolicyConfig.load(tmp_path / "p.json").clarify_margin == res["calibration"]["lambda"]

"""Golden end-to-end grounding contracts.

The files in ``tests/golden/ground/*.json`` are written by ``scripts/regen_ground_golden.py``
(run ``.venv/bin/python scripts/regen_ground_golden.py`` after an intended change, review
the diff, commit). Each holds a hand-made scene, an instruction, its parsed program and the
``refguard ground --json`` output; together they cover every decision and reason code.
These tests re-ground each file through the library and compare with the stored output,
floats to 1e-3, everything else exactly; one test runs the real CLI in batch mode.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from refguard.grounding import GroundingConfig, ground, ground_program
from refguard.language import parse
from refguard.language.query import Program
from refguard.policy import DECISIONS, PolicyConfig
from refguard.scene import parse_scene

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden" / "ground"
SCRIPT = ROOT / "scripts" / "regen_ground_golden.py"
FILES = sorted(GOLDEN.glob("*.json"))
TOL = 1e-3


def _load(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def _scene(rec: dict):
    s = parse_scene(rec["scene"])
    mem = set(rec.get("memory") or ())
    if mem:
        s = replace(s, objects=tuple(replace(o, memory=o.id in mem) for o in s.objects))
    return s


def _config(rec: dict) -> GroundingConfig:
    return GroundingConfig(strategy=rec["strategy"], policy=PolicyConfig.preset(rec["policy"]))


def assert_matches(got, want, path: str = "$") -> None:
    """Deep equality with floats compared to TOL (ints and floats are both numbers)."""
    if isinstance(want, bool) or want is None:
        assert got is want, f"{path}: {got!r} is not {want!r}"
    elif isinstance(want, str):
        assert got == want, f"{path}: {got!r} != {want!r}"
    elif isinstance(want, (int, float)):
        assert isinstance(got, (int, float)) and not isinstance(got, bool), f"{path}: {got!r} is not a number"
        assert abs(got - want) <= TOL, f"{path}: {got!r} != {want!r} (tol {TOL})"
    elif isinstance(want, list):
        assert isinstance(got, list) and len(got) == len(want), f"{path}: {got!r} != {want!r}"
        for k, (g, w) in enumerate(zip(got, want)):
            assert_matches(g, w, f"{path}[{k}]")
    elif isinstance(want, dict):
        assert isinstance(got, dict) and list(got) == list(want), f"{path}: keys {list(got)} != {list(want)}"
        for k in want:
            assert_matches(got[k], want[k], f"{path}.{k}")
    else:  # pragma: no cover - JSON has no other types
        raise TypeError(type(want))


def test_golden_files_exist_and_the_script_is_where_the_docstring_says():
    assert SCRIPT.exists(), SCRIPT
    assert len(FILES) >= 12


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_grounding_matches_golden(path):
    """The stored program, grounded now, gives the stored contract."""
    rec = _load(path)
    got = ground_program(_scene(rec), Program.from_json(rec["program"]), config=_config(rec)).to_json()
    assert_matches(got, rec["expected"])


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_instruction_end_to_end_matches_golden(path):
    """Parser + grounding (what ``refguard ground --json INSTRUCTION`` runs) give the same
    program and contract; a parser change that alters a case shows up here."""
    rec = _load(path)
    assert parse(rec["instruction"]).to_json() == rec["program"], \
        f"{path.name}: the parser now reads the instruction differently; rerun {SCRIPT.relative_to(ROOT)}"
    got = ground(_scene(rec), rec["instruction"], config=_config(rec)).to_json()
    assert_matches(got, rec["expected"])


def test_golden_set_covers_every_decision_and_reason():
    seen = set()
    for p in FILES:
        rec = _load(p)
        prims = rec["expected"]["primitives"]
        assert prims and [prims[-1]["decision"], prims[-1]["reason"]] == rec["intends"], p.name
        seen |= {(c["decision"], c["reason"]) for c in prims}
    decisions = {d for d, _ in seen}
    reasons = {r for _, r in seen}
    assert decisions == set(DECISIONS)
    wanted = {"confident-target", "target-ambiguous", "anchor-ambiguous", "frame-ambiguous", "perception-weak",
              "scene-stale", "missing-target", "missing-anchor", "infeasible", "frame-unavailable", "unparsed-words"}
    assert wanted <= reasons, wanted - reasons


def test_regen_script_cases_match_the_files():
    """Every case the script defines has a file with the same inputs, and no file is stale."""
    spec = importlib.util.spec_from_file_location("regen_ground_golden", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    cases = {c["name"]: c for c in mod.build_cases()}
    assert sorted(cases) == [p.stem for p in FILES]
    for p in FILES:
        rec = _load(p)
        for key, value in cases[p.stem].items():
            assert rec[key] == json.loads(json.dumps(value)), (p.name, key)


def test_cli_batch_prints_the_golden_contracts(tmp_path):
    """``refguard ground --batch FILE --json`` on the cases it can express (default
    strategy and policy, no memory nodes) prints exactly the stored contracts."""
    recs = [r for r in map(_load, FILES) if r["strategy"] == "refguard" and r["policy"] == "default"
            and not r["memory"]]
    f = tmp_path / "golden.jsonl"
    f.write_text("".join(json.dumps({"scene": r["scene"], "instruction": r["instruction"]}) + "\n" for r in recs),
                 encoding="utf-8")
    exe = Path(sys.executable).with_name("refguard")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "refguard.cli"]
    p = subprocess.run(cmd + ["ground", "--batch", str(f), "--json"], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ, PYTHONWARNINGS="ignore"))
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
    lines = p.stdout.splitlines()
    assert len(lines) == len(recs)
    for line, r in zip(lines, recs):
        assert_matches(json.loads(line), r["expected"], r["name"])


def test_comparison_tolerates_1e_3_only_on_numbers():
    want = {"p1": 0.5, "ids": ["a", "b"], "q": None, "ok": True}
    assert_matches({"p1": 0.5009, "ids": ["a", "b"], "q": None, "ok": True}, want)
    for bad in ({"p1": 0.502, "ids": ["a", "b"], "q": None, "ok": True},
                {"p1": 0.5, "ids": ["b", "a"], "q": None, "ok": True},
                {"p1": 0.5, "ids": ["a", "b"], "q": "?", "ok": True},
                {"p1": 0.5, "ids": ["a", "b"], "q": None, "ok": 1},
                {"ids": ["a", "b"], "p1": 0.5, "q": None, "ok": True}):
        with pytest.raises(AssertionError):
            assert_matches(bad, want)


def _regen_module():
    import importlib.util
    spec = importlib.util.spec_from_file_location("regen_ground_golden", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_regeneration_refuses_a_truth_change_without_the_flag(tmp_path, monkeypatch, capsys):
    """scripts/regen_ground_golden.py will not silently rewrite a golden whose decision,
    target or referent changes; --allow-truth-change does."""
    import shutil
    mod = _regen_module()
    for p in GOLDEN.glob("*.json"):
        shutil.copy(p, tmp_path / p.name)
    victim = tmp_path / "confident_unique.json"
    d = json.loads(victim.read_text())
    d["expected"]["primitives"][0]["decision"] = "abort"
    d["expected"]["primitives"][0]["target"] = "someone_else"
    tampered = json.dumps(d)
    victim.write_text(tampered)
    monkeypatch.setattr(mod, "GOLDEN_DIR", tmp_path)
    assert mod.main([]) == 1
    out = capsys.readouterr().out
    assert "confident_unique.json" in out and "decision: 'abort' -> 'execute'" in out
    assert victim.read_text() == tampered                      # nothing written
    assert mod.main(["--allow-truth-change"]) == 0
    assert json.loads(victim.read_text())["expected"]["primitives"][0]["decision"] == "execute"
    # floats alone may change freely
    assert mod.truth_changes({"expected": {"primitives": [{"decision": "execute", "kappa": 0.1}]}},
                             {"expected": {"primitives": [{"decision": "execute", "kappa": 0.9}]}}) == []

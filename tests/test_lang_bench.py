"""The parse benchmark: scorer semantics and the score on the evaluation set."""

from __future__ import annotations

import copy
import json

import pytest

from refguard.bench.parse_bench import (exact_match, format_report, load_eval_set, main, program_key,
                                        run_parse_bench)
from refguard.errors import ConfigError, QueryError

BASE = {"primitives": [
    {"action": "pick", "target": {"category": "cup", "attributes": {"color": "red", "size": "small"}},
     "anchors": [{"category": "bowl", "attributes": {}, "relation": "left_of", "relates": "target"}],
     "anchor_free": [], "frame_cue": "user", "constraints": ["graspable"]}]}


def _mut(fn):
    d = copy.deepcopy(BASE)
    fn(d["primitives"][0])
    return d


def test_exact_match_compares_what_the_paper_metric_names():
    assert exact_match(BASE, copy.deepcopy(BASE))
    # ignored: size, constraints
    assert exact_match(BASE, _mut(lambda p: p["target"]["attributes"].pop("size")))
    assert exact_match(BASE, _mut(lambda p: p.update(constraints=[])))
    # compared: action, head noun, colour, anchors, relation, relates, anchor-free, frame (directional)
    for fn in (lambda p: p.update(action="place"), lambda p: p["target"].update(category="mug"),
               lambda p: p["target"]["attributes"].update(color="blue"),
               lambda p: p["anchors"][0].update(category="plate"), lambda p: p["anchors"][0].update(relation="near"),
               lambda p: p["anchors"][0]["attributes"].update(color="red"),
               lambda p: p.update(anchor_free=[{"relation": "leftmost"}]), lambda p: p.update(frame_cue="robot"),
               lambda p: p.update(target={"ref": "held"}), lambda p: p.update(anchors=[])):
        assert not exact_match(BASE, _mut(fn))


def test_frame_only_matters_for_directional_relations():
    near = _mut(lambda p: p["anchors"][0].update(relation="near"))
    assert exact_match(near, _mut(lambda p: (p["anchors"][0].update(relation="near"), p.update(frame_cue="robot"))))
    assert program_key({"primitives": []}) == ()


def test_benchmark_meets_the_goal_on_every_split():
    result = run_parse_bench()
    assert result.splits == ("dev", "test", "test2", "test3", "test4", "test5")
    assert len(result.items) >= 130
    for split in result.splits:
        assert result.accuracy(split) >= 0.95, format_report(result)
    d = result.to_json()
    assert d["n"] == len(result.items) and set(d["splits"]) == set(result.splits)


def test_eval_set_is_well_formed():
    rows = load_eval_set()
    assert len({r["id"] for r in rows}) == len(rows)
    lens = [len(r["expected"]["primitives"]) for r in rows]
    assert max(lens) >= 6 and sum(2 <= n <= 6 for n in lens) >= 30
    assert 0 < lens.count(0) <= 5  # a few instructions that must not parse (missing target / anchor)
    rels = {a["relation"] for r in rows for p in r["expected"]["primitives"] for a in p["anchors"]}
    assert rels == {"near", "next_to", "closest_to", "farthest_from", "on", "in", "under", "between", "left_of",
                    "right_of", "in_front_of", "behind"}
    cues = {p["frame_cue"] for r in rows for p in r["expected"]["primitives"]}
    assert cues == {"robot", "user", "camera", "unspecified"}


def test_bad_eval_file(tmp_path):
    f = tmp_path / "e.jsonl"
    f.write_text('{"id": "a", "instruction": "pick the cup"}\n')
    with pytest.raises(QueryError, match="expected"):
        load_eval_set(f)
    f.write_text("{oops\n")
    with pytest.raises(QueryError, match="e.jsonl:1"):
        load_eval_set(f)
    with pytest.raises(ConfigError, match="--split"):
        run_parse_bench(splits=("nope",))


def test_cli(capsys, tmp_path):
    f = tmp_path / "e.jsonl"
    f.write_text(json.dumps({"id": "x", "split": "dev", "instruction": "pick the cup",
                             "expected": {"primitives": [{"action": "pick", "target": {"category": "mug"},
                                                          "anchors": [], "anchor_free": []}]}}) + "\n")
    assert main(["--eval-set", str(f)]) == 0
    out = capsys.readouterr().out
    assert "0/1" in out and "MISS [x]" in out
    assert main(["--eval-set", str(f), "--json", "--quiet"]) == 0
    assert json.loads(capsys.readouterr().out)["exact_match"] == 0.0
    assert main(["--eval-set", str(tmp_path / "none.jsonl")]) == 2

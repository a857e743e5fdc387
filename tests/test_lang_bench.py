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


# ---------------------------------------------------------------------------- language corpus

from refguard.bench.parse_bench import (canonical, format_corpus_report, load_corpus,  # noqa: E402
                                        run_corpus_parse_bench, strict_match)

PICK = {"action": "pick", "target": {"category": "bowl", "attributes": {"color": "black"}}, "anchors": [],
        "anchor_free": [], "frame_cue": "unspecified", "constraints": ["graspable"], "unparsed": []}
PLACE = {"action": "place", "target": {"ref": "held"},
         "anchors": [{"category": "plate", "attributes": {}, "relation": "on", "relates": "target"}],
         "anchor_free": [], "frame_cue": "unspecified", "constraints": ["support"], "unparsed": []}


def _prog(*prims, unparsed=()):
    return {"instruction": "x", "primitives": [copy.deepcopy(p) for p in prims], "error": None,
            "unparsed": list(unparsed)}


def test_strict_match_compares_the_new_keys():
    base = _prog(PICK, PLACE)
    assert strict_match(base, copy.deepcopy(base))
    # one explicit place == pick + place of the held object
    one = _prog({**PLACE, "target": PICK["target"]})
    assert strict_match(base, one) and len(canonical(base)["primitives"]) == 1
    for change in (lambda p: p[0]["target"].update(exclude=[{"category": None, "attributes": {"color": "red"}}]),
                   lambda p: p[0]["target"].update(other=True),
                   lambda p: p[0]["target"].update(count=2),
                   lambda p: p[0]["target"].update(part="top drawer"),
                   lambda p: p[0]["target"]["attributes"].update(material="wood"),
                   lambda p: p[0].update(anchor_free=[{"relation": "leftmost", "rank": 2}]),
                   lambda p: p[1]["anchors"][0].update(negated=True),
                   lambda p: p[1]["anchors"][0].update(category="table", region="center"),
                   lambda p: p[1].update(frame_cue="camera"),
                   lambda p: p[0].update(frame_conflict=["user", "robot"], frame_cue="unspecified"),
                   lambda p: p[0].update(unparsed=[{"text": "upside down", "start": 0, "end": 11}])):
        d = copy.deepcopy(base)
        change(d["primitives"])
        assert not strict_match(base, d)
    # ranks: rank 2 is not rank 1
    r2 = _prog({**PICK, "anchor_free": [{"relation": "leftmost", "rank": 2}]})
    assert not strict_match(_prog({**PICK, "anchor_free": [{"relation": "leftmost"}]}), r2)
    # unparsed compares as a set of texts (offsets are the coverage checker's business)
    a = _prog(PICK, unparsed=[{"text": "corner", "start": 3, "end": 9}])
    b = _prog(PICK, unparsed=[{"text": "corner", "start": 4, "end": 10}])
    assert strict_match(a, b) and not strict_match(a, _prog(PICK))
    # an invalid produced program never matches; an expected error matches any error
    assert not strict_match(base, _prog({**PICK, "action": "wipe"}))
    assert strict_match({"primitives": [], "error": "x"}, {"primitives": [], "error": "other"})


def test_corpus_parse_bench_smoke_and_a_broken_parser_is_a_miss(monkeypatch, tmp_path):
    rows = [r for r in load_corpus() if r["id"] in ("dev-plain-001", "dev-ordinal-001", "dev-negation-001",
                                                     "dev-unparsed-002")]
    (tmp_path / "dev.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    (tmp_path / "test.jsonl").write_text("")
    res = run_corpus_parse_bench(directory=tmp_path)
    again = run_corpus_parse_bench(directory=tmp_path)
    assert [(i.strict, i.match, i.dropped) for i in res.items] == [(i.strict, i.match, i.dropped) for i in again.items]
    d = res.to_json()["splits"]["dev"]
    assert d["n"] == 4 and 0 <= d["strict"] <= d["n"] and 0 <= d["unsafe"] <= d["n"]
    assert "language corpus" in format_corpus_report(res)

    import refguard.language as language
    from refguard.language.query import Program

    def broken(text, *, parser="offline", guard=True):  # a parser that forgets ranks and unparsed words
        return Program.from_json({"instruction": text, "error": None, "unparsed": [], "primitives": [
            {"action": "pick", "target": {"category": "cup", "attributes": {}}, "anchors": [],
             "anchor_free": [{"relation": "leftmost"}] if "second" in text else [], "frame_cue": "unspecified",
             "constraints": ["graspable"], "unparsed": []}]})

    monkeypatch.setattr(language, "parse", broken)
    res = run_corpus_parse_bench(directory=tmp_path)
    by_id = {i.id: i for i in res.items}
    assert not by_id["dev-ordinal-001"].strict          # the rank is gone
    assert not by_id["dev-unparsed-002"].strict         # "upside down" silently dropped ...
    assert by_id["dev-unparsed-002"].unsafe             # ... and the coverage checker sees it


def test_corpus_cli(capsys):
    assert main(["--set", "corpus", "--split", "dev", "--class", "ordinal", "--json", "--quiet"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) == {"corpus"} and set(data["corpus"]["splits"]) == {"dev"}
    assert set(data["corpus"]["splits"]["dev"]["classes"]) == {"ordinal"}
    assert main(["--set", "corpus", "--split", "nope"]) == 2


def test_a_split_no_set_has_is_an_error_not_an_empty_report(capsys):
    """`bench parse --split nope` named a split neither the corpus nor parse_eval has: it used
    to print a blank line and exit 0 (scoring nothing); now exit 2 naming the known splits."""
    assert main(["--split", "nope", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "--split" in err and "'nope'" in err and "dev" in err and "test2" in err
    assert main(["--set", "corpus", "--split", "nope"]) == 2
    assert "heldout" in capsys.readouterr().err

"""The held-out split of the language corpus (data/corpus/heldout.jsonl) and its plumbing.

These tests check the split's *shape* only: ids, split names, classes and sources, that
every expected program and every scene loads, that spans sit inside the text and outcomes
name objects of their scene. They never parse or ground a heldout instruction (no parser
output for the split may be seen: it is the untouched split). The bench plumbing is
exercised on a temporary corpus whose heldout.jsonl is made of dev rows.
"""

from __future__ import annotations

import json
from collections import Counter

import pytest

from refguard.bench import ground_bench, parse_bench
from refguard.bench.parse_bench import (CORPUS_SPLITS, DEFAULT_CORPUS_SPLITS, HELDOUT_NOT_SCORED, CorpusParseResult,
                                        ParseBenchItem, format_corpus_report, load_corpus, novel_ids)
from refguard.errors import ConfigError
from refguard.language.query import Program
from refguard.scene import parse_scene

HELD = load_corpus(("heldout",))

#: Every class issue 9 names (the README's class list).
CLASSES = {"ordinal", "superlative", "middle", "negation", "exclusion", "other", "coordination", "plural",
           "ellipsis", "region", "part", "verb", "verb-unsupported", "pronoun", "cue-scope", "frame-conflict",
           "comparative", "multiword", "politeness", "typo", "unparsed", "plain", "relation", "attribute"}
SOURCES = {"crowd", "benchmark-paraphrase", "spoken", "typed", "terse", "non-native", "formal",
           "child", "manual", "caregiver", "indirect", "question"}


def _spans(expected):
    yield from expected.get("unparsed") or []
    for p in expected.get("primitives") or []:
        yield from p.get("unparsed") or []


def test_split_size_classes_and_sources():
    assert "heldout" in CORPUS_SPLITS and "heldout" not in DEFAULT_CORPUS_SPLITS
    assert len(HELD) >= 260
    assert sum("scene" in r for r in HELD) >= 150
    assert {r["class"] for r in HELD} == CLASSES
    assert {r["source"] for r in HELD} <= SOURCES
    # voices that occur in neither dev nor test
    assert {"child", "manual", "caregiver", "indirect", "question"} <= {r["source"] for r in HELD}
    # a healthy share must report unparsed words, and a share of the scenes must defer
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD) >= 25
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD) >= 40


def test_ids_unique_and_split_names():
    ids = [r["id"] for r in HELD]
    assert len(set(ids)) == len(ids)
    every = {r["id"] for r in load_corpus()}
    assert not every & set(ids)
    for r in HELD:
        assert r["split"] == "heldout" and r["id"].startswith("heldout-" + r["class"] + "-")
        assert r["expected"]["instruction"] == r["instruction"]


def test_no_instruction_repeats_dev_or_test():
    seen = {r["instruction"].lower().strip() for r in load_corpus()}
    assert not [r["id"] for r in HELD if r["instruction"].lower().strip() in seen]


@pytest.mark.parametrize("row", HELD, ids=lambda r: r["id"])
def test_every_row_loads_its_spans_sit_in_the_text_and_outcomes_name_scene_objects(row):
    prog = Program.from_json(row["expected"])
    assert prog.instruction == row["instruction"]
    for p in row["expected"]["primitives"]:
        Program.from_json({"instruction": row["instruction"], "primitives": [p]})
    text = row["instruction"]
    for s in _spans(row["expected"]):
        assert 0 <= s["start"] < s["end"] <= len(text) and text[s["start"]:s["end"]] == s["text"], s
    top = {(s["start"], s["end"]) for s in row["expected"]["unparsed"]}
    for p in row["expected"]["primitives"]:
        assert {(s["start"], s["end"]) for s in p["unparsed"]} <= top
    if row["expected"]["primitives"] == []:
        assert row["expected"]["error"]
    assert ("scene" in row) == ("outcomes" in row)
    if "scene" not in row:
        return
    scene = parse_scene(row["scene"])
    ids = {o.id for o in scene.objects}
    outs = row["outcomes"]
    assert outs and all(o != "defer" for o in outs[:-1])
    for o in outs:
        for oid in (o if isinstance(o, list) else [o]):
            assert oid == "defer" or oid in ids, (oid, sorted(ids))
    if not row["expected"]["primitives"]:
        assert outs == ["defer"]


def test_default_runs_leave_heldout_out_and_say_so(tmp_path):
    # a temporary corpus whose heldout.jsonl holds dev rows renamed (no heldout text is parsed)
    dev = [r for r in load_corpus(("dev",)) if "scene" in r][:3]
    for split, rows in (("dev", dev), ("test", []), ("heldout", dev)):
        with open(tmp_path / f"{split}.jsonl", "w", encoding="utf-8") as fh:
            for r in rows:
                r = dict(r, split=split, id=r["id"].replace("dev-", f"{split}-", 1))
                fh.write(json.dumps(r) + "\n")
    assert {r["split"] for r in load_corpus(directory=tmp_path)} == {"dev"}
    assert {r["split"] for r in load_corpus(("heldout",), directory=tmp_path)} == {"heldout"}
    # every heldout row's (class, source) is in dev here: no heldout-novel rows
    assert not {i for i in novel_ids(tmp_path) if i.startswith("heldout-")}
    default = ground_bench.run_ground_bench(directory=str(tmp_path))
    assert {i.split for i in default.items} == {"dev"}
    assert HELDOUT_NOT_SCORED in ground_bench.format_report(default)
    named = ground_bench.run_ground_bench(directory=str(tmp_path), splits=("heldout",))
    assert named.splits == ("heldout",) and len(named.items) == 3
    report = ground_bench.format_report(named)
    assert "---- heldout" in report and HELDOUT_NOT_SCORED not in report
    for i in named.items:  # the report never shows a heldout instruction
        assert i.instruction not in report
    js = named.to_json()
    assert all(set(m) <= {"id", "split", "class", "source", "heldout", "outcome"} for m in js["misses"])
    assert ground_bench.main(["--corpus-dir", str(tmp_path), "--split", "heldout", "--quiet"]) == 0
    assert parse_bench.main(["--set", "corpus", "--corpus-dir", str(tmp_path), "--split", "heldout", "--quiet"]) == 0
    pres = parse_bench.run_corpus_parse_bench(directory=tmp_path, splits=("heldout",))
    assert pres.splits == ("heldout",) and "---- heldout" in parse_bench.format_corpus_report(pres)
    assert {i.split for i in parse_bench.run_corpus_parse_bench(directory=tmp_path).items} == {"dev"}
    with pytest.raises(ConfigError):
        load_corpus(("nope",), directory=tmp_path)


def test_parse_report_separates_heldout_and_hides_its_texts():
    def item(iid, split, ok):
        exp = {"instruction": f"secret {iid}", "primitives": [], "error": "x", "unparsed": []}
        return ParseBenchItem(iid, split, f"secret {iid}", ok, exp, exp if ok else {"primitives": []}, 0.0,
                              strict=ok, cls="plain", source="crowd")
    items = (item("dev-plain-001", "dev", False), item("heldout-plain-001", "heldout", False),
             item("heldout-plain-002", "heldout", True))
    res = CorpusParseResult("offline", items, frozenset({"heldout-plain-002"}))
    assert res.splits == ("dev", "heldout", "heldout-novel")
    assert [i.id for i in res.split("heldout-novel")] == ["heldout-plain-002"]
    text = format_corpus_report(res)
    assert "secret dev-plain-001" in text and "secret heldout" not in text
    assert "---- heldout" in text and HELDOUT_NOT_SCORED not in text
    fails = res.to_json()["failures"]
    assert {f["id"] for f in fails} == {"dev-plain-001", "heldout-plain-001"}
    assert all("instruction" not in f for f in fails if f["id"].startswith("heldout-"))
    dev_only = CorpusParseResult("offline", items[:1], frozenset())
    assert HELDOUT_NOT_SCORED in format_corpus_report(dev_only)


def test_heldout_novel_ids_are_new_to_dev_and_test():
    seen = {(r["class"], r["source"]) for r in load_corpus()}
    novel = {i for i in novel_ids() if i.startswith("heldout-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD if r["id"] not in novel)


def test_bench_parse_cli_knows_the_split(capsys):
    ap = __import__("argparse").ArgumentParser()
    parse_bench.add_arguments(ap)
    assert "heldout" in ap.format_help()
    counts = Counter(r["class"] for r in HELD)
    assert min(counts.values()) >= 3, counts


def test_no_heldout_instruction_is_written_into_the_code():
    """A guard against tuning on the untouched split: no heldout instruction of four or more
    words occurs verbatim in the package's code or data outside data/corpus (failures name
    ids only, never the text)."""
    from pathlib import Path
    src = Path(__file__).resolve().parents[1] / "src" / "refguard"
    files = [f for f in src.rglob("*") if f.suffix in (".py", ".json", ".jsonl", ".md", ".txt")
             and "corpus" not in f.relative_to(src).parts]
    text = " ".join(" ".join(f.read_text(encoding="utf-8", errors="replace").lower().split()) for f in files)
    seen = [r["id"] for r in HELD if len(r["instruction"].split()) >= 4
            and " ".join(r["instruction"].lower().split()) in text]
    assert not seen, f"heldout instructions found verbatim in src/refguard: {seen}"


def test_spans_start_at_a_content_word():
    """README convention: leading function words (the coverage checker's STOP_WORDS) are
    not part of a span."""
    from refguard.language.coverage import STOP_WORDS
    bad = [r["id"] for r in HELD for s in _spans(r["expected"]) if s["text"].split()[0].lower() in STOP_WORDS]
    assert not bad


def test_simple_scene_labels_agree_with_an_independent_recomputation():
    """scripts/corpus/check_labels.py recomputes single-constraint picks from geometry alone
    (no parser, no grounder); on heldout it agrees with every hand label it can recompute."""
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parents[1] / "scripts" / "corpus" / "check_labels.py"
    spec = importlib.util.spec_from_file_location("check_labels", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    checked, differ = 0, []
    for r in HELD:
        if not mod.recomputable(r):
            continue
        want = mod.expected_first(r)
        if want is None:
            continue
        checked += 1
        if r["outcomes"][0] != want:
            differ.append(r["id"])
    assert checked >= 150 and not differ, differ

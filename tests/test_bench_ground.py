"""The language corpus (data/corpus) and ``refguard bench ground``: every line is well formed,
every scene validates and names its expected referents, and the benchmark scores a
deliberately wrong parse as a miss, deterministically."""

from __future__ import annotations

import json
from collections import Counter

import pytest

from refguard.bench import ground_bench
from refguard.bench.ground_bench import classify, contract_steps, main, run_ground_bench
from refguard.bench.parse_bench import default_corpus_dir, load_corpus, novel_ids
from refguard.errors import ConfigError
from refguard.language.query import Program
from refguard.scene import parse_scene

ROWS = load_corpus()
SCENE_ROWS = [r for r in ROWS if "scene" in r]

#: The classes issue 9 names; each must be in the corpus, in both splits.
ISSUE_CLASSES = ("ordinal", "superlative", "negation", "exclusion", "other", "coordination", "plural", "ellipsis",
                 "region", "part", "verb", "pronoun", "cue-scope", "frame-conflict", "comparative", "multiword",
                 "middle", "verb-unsupported", "unparsed")


def _all_spans(expected):
    yield from expected.get("unparsed") or []
    for p in expected.get("primitives") or []:
        yield from p.get("unparsed") or []


def test_corpus_size_and_coverage():
    by_split = Counter(r["split"] for r in ROWS)
    assert len(ROWS) >= 600 and by_split["dev"] >= 400 and by_split["test"] >= 180
    assert 0.6 <= by_split["dev"] / len(ROWS) <= 0.75
    assert len(SCENE_ROWS) >= 300
    assert all(any(r["split"] == s for r in SCENE_ROWS) for s in ("dev", "test"))
    for split in ("dev", "test"):
        classes = {r["class"] for r in ROWS if r["split"] == split}
        assert set(ISSUE_CLASSES) <= classes, sorted(set(ISSUE_CLASSES) - classes)
    assert {r["source"] for r in ROWS} >= {"crowd", "benchmark-paraphrase", "spoken", "typed"}
    # the test split holds voices dev never uses
    assert len(novel_ids()) >= 60


def test_ids_unique_and_splits_match_their_files():
    assert len({r["id"] for r in ROWS}) == len(ROWS)
    for r in ROWS:
        assert r["id"].startswith(r["split"] + "-")
        assert r["expected"]["instruction"] == r["instruction"]


@pytest.mark.parametrize("row", ROWS, ids=lambda r: r["id"])
def test_every_line_validates_and_its_spans_recompute(row):
    prog = Program.from_json(row["expected"])
    assert prog.instruction == row["instruction"]
    text = row["instruction"]
    for s in _all_spans(row["expected"]):
        assert text[s["start"]:s["end"]] == s["text"], (s, text)
    top = {(s["start"], s["end"]) for s in row["expected"]["unparsed"]}
    for p in row["expected"]["primitives"]:
        assert {(s["start"], s["end"]) for s in p["unparsed"]} <= top  # top level = union (+ outside words)
    if not prog.primitives:
        assert row["expected"]["error"]


@pytest.mark.parametrize("row", SCENE_ROWS, ids=lambda r: r["id"])
def test_every_scene_validates_and_names_its_referents(row):
    scene = parse_scene(row["scene"])
    ids = {o.id for o in scene.objects}
    outs = row["outcomes"]
    assert outs and all(o != "defer" for o in outs[:-1]), "defer can only be the last outcome"
    for out in outs:
        for x in (out if isinstance(out, list) else [out]):
            assert x == "defer" or x in ids, x
    if not row["expected"]["primitives"]:
        assert outs == ["defer"]


def test_classify_rules():
    ok = [("pick", "a", "execute", "confident-target"), ("place", "p", "execute", "confident-target")]
    assert classify(["a", "p"], ok) == "C"
    assert classify(["b", "p"], ok) == "I"
    assert classify(["a", "defer"], ok) == "I"                       # executed what should defer
    assert classify(["a", "defer"], ok[:1] + [("place", None, "clarify", "x")]) == "CD"
    assert classify(["a", "p"], [("pick", None, "clarify", "x")]) == "D"
    assert classify(["a", "p", "b", "p"], ok) == "F"                 # half the task dropped
    assert classify(["a"], ok) == "I"                                # an extra execution
    m = ["m1", "m2"]
    twice = [("pick", "m1", "execute", ""), ("place", "p", "execute", ""), ("pick", "m1", "execute", ""),
             ("place", "p", "execute", "")]
    assert classify([m, "p", m, "p"], twice) == "I"                  # a plural member acted on twice
    both = twice[:2] + [("pick", "m2", "execute", ""), ("place", "p", "execute", "")]
    assert classify([m, "p", m, "p"], both) == "C"


def _tmp_corpus(tmp_path, ids):
    keep = [r for r in ROWS if r["id"] in ids]
    for split in ("dev", "test"):
        (tmp_path / f"{split}.jsonl").write_text(
            "".join(json.dumps(r) + "\n" for r in keep if r["split"] == split), encoding="utf-8")
    return tmp_path


SMOKE = ("dev-plain-001", "dev-verb-001", "dev-negation-001", "dev-ordinal-001", "dev-verb-unsupported-001")


def test_smoke_run_is_in_range_and_deterministic(tmp_path):
    d = _tmp_corpus(tmp_path, SMOKE)
    a = run_ground_bench(directory=str(d))
    b = run_ground_bench(directory=str(d))
    assert [i.to_json() for i in a.items] == [i.to_json() for i in b.items]
    assert a.to_json() == b.to_json()
    s = a.summary("dev")
    assert s.n == len(SMOKE) and sum(s.counts.values()) == s.n
    for rate in (s.ce, s.isr, s.dr, s.cdr, s.error_rate):
        assert rate.value is None or 0.0 <= rate.value <= 1.0
    out = {i.id: i.outcome for i in a.items}
    assert out["dev-verb-unsupported-001"] == "CD"      # "open the drawer": no program, a safe deferral
    assert out["dev-plain-001"] in ("C", "D")           # never a wrong execution on the plain task


def test_a_wrong_parse_is_a_miss(tmp_path, monkeypatch):
    """A parser that swaps the colour picks the other object: counted as a wrong execution."""
    d = _tmp_corpus(tmp_path, ("dev-verb-001",))  # "lift the green apple": green apple_1, red apple_2
    import refguard.language as language

    real = language.parse

    def broken(text, *, parser="offline"):
        prog = real(text, parser=parser).to_json()
        prog["primitives"][0]["target"]["attributes"]["color"] = "red"
        return Program.from_json(prog)

    monkeypatch.setattr(language, "parse", broken)
    res = run_ground_bench(directory=str(d))
    assert [i.outcome for i in res.items] == ["I"]
    assert res.summary("dev").isr.num == 1 and res.summary("dev").ce.num == 0


def test_contract_steps_expand_an_explicit_place():
    from refguard.grounding import ground
    row = next(r for r in ROWS if r["id"] == "dev-plain-001")  # put the black bowl on the plate
    res = ground(parse_scene(row["scene"]), row["instruction"])
    steps = contract_steps(res.primitives)
    assert [s[0] for s in steps] in (["pick", "place"], ["pick"])
    assert classify(row["outcomes"], steps) in ("C", "D")


def test_cli(capsys, tmp_path):
    d = _tmp_corpus(tmp_path, SMOKE)
    assert main(["--corpus-dir", str(d), "--quiet"]) == 0
    assert "ground benchmark" in capsys.readouterr().out
    assert main(["--corpus-dir", str(d), "--json", "--quiet", "--split", "dev"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["splits"]["dev"]["n"] == len(SMOKE) and "CE" in data["splits"]["dev"]
    assert main(["--corpus-dir", str(d), "--split", "nope"]) == 2
    with pytest.raises(ConfigError, match="--split"):
        run_ground_bench(splits=("nope",))


def test_packaged_corpus_dir_exists():
    assert (default_corpus_dir() / "dev.jsonl").is_file() and (default_corpus_dir() / "test.jsonl").is_file()
    assert ground_bench.OUTCOME_CLASSES == ("C", "I", "F", "D", "CD")


def test_a_bad_scene_names_the_item(tmp_path, capsys):
    row = dict(next(r for r in ROWS if r["id"] == "dev-verb-001"))
    row["scene"] = {**row["scene"], "objects": [{"id": "x", "category": "cup", "position": [0, 0], "size": [1, 1, 1]}]}
    (tmp_path / "dev.jsonl").write_text(json.dumps(row) + "\n")
    (tmp_path / "test.jsonl").write_text("")
    assert main(["--corpus-dir", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "dev-verb-001.scene.objects[0].position" in err and "Traceback" not in err


def test_a_crash_in_grounding_is_scored_and_reported(tmp_path, monkeypatch):
    d = _tmp_corpus(tmp_path, ("dev-verb-001",))
    import refguard.grounding as grounding

    def boom(*a, **k):
        raise KeyError("oops")

    monkeypatch.setattr(grounding, "ground_program", boom)
    res = run_ground_bench(directory=str(d))
    assert [i.outcome for i in res.items] == ["D"] and res.items[0].error.startswith("crash: KeyError")
    assert res.summary("dev").errors == 1


def test_spans_start_at_a_content_word():
    """README convention: leading function words (the coverage checker's STOP_WORDS) are
    not part of a span."""
    from refguard.language.coverage import STOP_WORDS
    bad = [(r["id"], s["text"]) for r in ROWS for s in r["expected"]["unparsed"]
           if s["text"].split()[0].lower() in STOP_WORDS]
    assert not bad


def test_bench_ground_is_a_refguard_subcommand(capsys):
    from refguard.cli import main as refguard_main
    with pytest.raises(SystemExit) as e:
        refguard_main(["bench", "ground", "--help"])
    assert e.value.code == 0
    assert "--strategy" in capsys.readouterr().out


def test_simple_scene_labels_agree_with_an_independent_recomputation():
    """scripts/corpus/check_labels.py recomputes single-constraint picks from geometry alone;
    it may differ only on the cases outside its scope (head-noun matches, place-step
    deferrals), listed here by id."""
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parents[1] / "scripts" / "corpus" / "check_labels.py"
    spec = importlib.util.spec_from_file_location("check_labels", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out_of_scope = {"dev-multiword-005", "dev-relation-013", "dev-coordination-015", "test-multiword-009",
                    "test-multiword-010", "test-coordination-008"}
    checked = differ = 0
    for r in SCENE_ROWS:
        if not mod.recomputable(r):
            continue
        want = mod.expected_first(r)
        if want is None:
            continue
        checked += 1
        if r["outcomes"][0] != want:
            differ += 1
            assert r["id"] in out_of_scope, (r["id"], r["outcomes"][0], want)
    assert checked >= 300 and differ <= len(out_of_scope)


def test_bad_corpus_files_name_the_line_and_field(tmp_path):
    from refguard.errors import QueryError
    (tmp_path / "test.jsonl").write_text("")
    (tmp_path / "dev.jsonl").write_text('{"id": "a", "split": "dev", "instruction": "pick the cup"}\n')
    with pytest.raises(QueryError, match=r"dev.jsonl:1.class"):
        load_corpus(directory=tmp_path)
    row = {"id": "a", "split": "test", "class": "plain", "source": "crowd", "instruction": "x", "expected": {}}
    (tmp_path / "dev.jsonl").write_text(json.dumps(row) + "\n")
    with pytest.raises(QueryError, match=r"dev.jsonl:a.split"):
        load_corpus(directory=tmp_path)
    row.update(split="dev", scene=ROWS[0].get("scene") or SCENE_ROWS[0]["scene"], outcomes=[])
    (tmp_path / "dev.jsonl").write_text(json.dumps(row) + "\n")
    with pytest.raises(ConfigError, match=r"a.outcomes"):
        run_ground_bench(directory=str(tmp_path))


def test_step_counts():
    from refguard.bench.ground_bench import step_counts
    ok = [("pick", "a", "execute", ""), ("place", "p", "execute", "")]
    assert step_counts(["a", "p"], ok) == (2, 0)
    assert step_counts(["a", "q"], ok) == (2, 1)
    assert step_counts(["a", "defer"], ok) == (2, 1)
    assert step_counts(["a", "p"], ok[:1] + [("place", None, "clarify", "")]) == (1, 0)
    assert step_counts(["a"], ok) == (2, 1)


def test_no_test_split_instruction_is_written_into_the_language_code():
    """A guard against tuning to cases: no test instruction of five or more words occurs
    verbatim in the parser, its lexicon, or the LLM prompt's examples. The test split has been
    read since session 3 (no longer held out; ``heldout`` is, see test_corpus_heldout), but a
    sentence of it quoted in the parser is still the mark of a fix made for one case."""
    from pathlib import Path
    src = Path(__file__).resolve().parents[1] / "src" / "refguard"
    files = [src / "language" / n for n in ("parser.py", "lexicon.py", "llm.py", "replies.py")] + \
        [src / "data" / "lexicon.json"]
    text = " ".join(" ".join(f.read_text(encoding="utf-8").lower().split()) for f in files if f.is_file())
    seen = [r["id"] for r in ROWS if r["split"] == "test" and len(r["instruction"].split()) >= 5
            and " ".join(r["instruction"].lower().split()) in text]
    assert not seen


def test_no_heldout_instruction_is_written_into_the_language_code_or_its_tests():
    """The same guard for ``heldout`` (tuned on from session 4): no instruction of it with four
    or more words occurs verbatim in the language code, the lexicon or the parser's tests, which
    are written with their own sentences of each class."""
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    src = root / "src" / "refguard"
    files = sorted((src / "language").glob("*.py")) + [src / "data" / "lexicon.json"] + \
        sorted((root / "tests").glob("test_lang_parser*.py")) + [root / "tests" / "test_core_grounding_s4.py"]
    text = " ".join(" ".join(f.read_text(encoding="utf-8").lower().split()) for f in files if f.is_file())
    rows = [json.loads(line) for line in (src / "data" / "corpus" / "heldout.jsonl").read_text().splitlines() if line]
    seen = [r["id"] for r in rows if len(r["instruction"].split()) >= 4
            and " ".join(r["instruction"].lower().split()) in text]
    assert not seen

"""The held-out splits of the language corpus (data/corpus/heldout.jsonl .. heldout10.jsonl)
and their plumbing.

``heldout`` was written in session 3 and is tuned on from session 4; ``heldout2`` was written
in session 4 and is tuned on from its first scored run (session 4); ``heldout3`` was written
late in session 4 (the second fresh split) and is tuned on from its first scored run (session
5); ``heldout4`` and ``heldout5`` were written in session 5 and are tuned on from their first
scored runs (session 5); ``heldout6`` was written in session 5 (its third fresh split) and is
tuned on from its first scored run (session 6); ``heldout7`` was written in session 6 (its
first fresh split) and is tuned on from its first scored run (session 6); ``heldout8`` was
written in session 6 (its second fresh split) and is tuned on from its first scored run
(session 6); ``heldout9`` and ``heldout10`` are the two untouched splits, the third and the
fourth fresh split of session 6 (two disjoint pairs of authors). These tests check the
splits' *shape* only: ids, split names, classes and sources, that every expected program and
every scene loads, that spans sit inside the text and outcomes name objects of their scene.
They never parse or ground a heldout9 or heldout10 instruction (no parser output for either
may be seen: they are untouched). The bench plumbing is exercised on a temporary corpus whose
heldout*.jsonl files are made of dev rows, and on synthetic bench items.

While heldout9.jsonl or heldout10.jsonl is not built yet (their authors write them during
session 6), the tests of that split's rows skip, saying so; its plumbing is tested either way.
"""

from __future__ import annotations

import json
from collections import Counter

import pytest

from refguard.bench import ground_bench, parse_bench
from refguard.bench.ground_bench import GroundBenchItem, GroundBenchResult
from refguard.bench.parse_bench import (CORPUS_SPLITS, DEFAULT_CORPUS_SPLITS, NAMED_ONLY_SPLITS, NOVEL_VIEWS,
                                        SPLIT_BANNERS, UNTOUCHED_SPLITS, CorpusParseResult, ParseBenchItem,
                                        default_corpus_dir, format_corpus_report, load_corpus, not_scored_note,
                                        novel_ids)
from refguard.errors import ConfigError
from refguard.language.query import Program
from refguard.scene import parse_scene

HELD = load_corpus(("heldout",))
HELD2 = load_corpus(("heldout2",))
HELD3 = load_corpus(("heldout3",))
HELD4 = load_corpus(("heldout4",))
HELD5 = load_corpus(("heldout5",))
HELD6 = load_corpus(("heldout6",))
HELD7 = load_corpus(("heldout7",))
HELD8 = load_corpus(("heldout8",))
_HELD9_BUILT = (default_corpus_dir() / "heldout9.jsonl").is_file()
HELD9 = load_corpus(("heldout9",)) if _HELD9_BUILT else []
#: Skips a test of heldout9's rows only while the file does not exist yet.
NEEDS_HELD9 = pytest.mark.skipif(not _HELD9_BUILT, reason="heldout9.jsonl is not built yet (written in session 6 "
                                 "by its two authors; this skip ends when scripts/corpus/build.py writes it)")
_HELD10_BUILT = (default_corpus_dir() / "heldout10.jsonl").is_file()
HELD10 = load_corpus(("heldout10",)) if _HELD10_BUILT else []
#: Skips a test of heldout10's rows only while the file does not exist yet.
NEEDS_HELD10 = pytest.mark.skipif(not _HELD10_BUILT, reason="heldout10.jsonl is not built yet (written in session "
                                  "6 by its two authors; this skip ends when scripts/corpus/build.py writes it)")
SPLITS = {"heldout": HELD, "heldout2": HELD2, "heldout3": HELD3, "heldout4": HELD4, "heldout5": HELD5,
          "heldout6": HELD6, "heldout7": HELD7, "heldout8": HELD8, **({"heldout9": HELD9} if _HELD9_BUILT else {}),
          **({"heldout10": HELD10} if _HELD10_BUILT else {})}


def _built(split):
    """The rows of a split (none for heldout9 / heldout10 while its file is not built yet)."""
    untouched = {"heldout9": HELD9, "heldout10": HELD10}
    return untouched[split] if split in untouched else load_corpus((split,))

#: Every class issue 9 names (the README's class list).
CLASSES = {"ordinal", "superlative", "middle", "negation", "exclusion", "other", "coordination", "plural",
           "ellipsis", "region", "part", "verb", "verb-unsupported", "pronoun", "cue-scope", "frame-conflict",
           "comparative", "multiword", "politeness", "typo", "unparsed", "plain", "relation", "attribute"}
SOURCES = {"crowd", "benchmark-paraphrase", "spoken", "typed", "terse", "non-native", "formal",
           "child", "manual", "caregiver", "indirect", "question"}
#: heldout2's voices (data/corpus/README.md): crowd plus eight that no earlier split uses.
SOURCES2 = {"crowd", "asr", "elderly", "teen-chat", "lab-tech", "kitchen", "warehouse", "second-language",
            "benchmark-paraphrase-2"}
#: heldout3's voices: ten that no earlier split uses.
SOURCES3 = {"surgeon-assistant", "gardener", "office", "retail-shelf", "craft-table", "toddler-parent",
            "game-stream", "radio-protocol", "recipe", "museum"}
#: The classes heldout3 must cover (the brief's list: every class that causes identity switches).
CLASSES3 = {"ordinal", "superlative", "middle", "negation", "exclusion", "correction", "plural", "coordination",
            "relation", "region", "part", "multiword", "attribute", "unparsed", "plain"}
#: heldout4's voices, none used by an earlier split: part A-C's six and part D-F's seven.
SOURCES4 = {"hotel-housekeeping", "mechanic", "pharmacy", "classroom", "cafe-barista", "stage-crew",
            "refexp", "benchmark-paraphrase-3", "physio", "librarian", "tailor", "hedging", "dictation"}
#: heldout5's voices, none used by an earlier split: part A-C's six and part D-F's five.
SOURCES5 = {"jeweller", "electronics-repair", "florist", "bakery", "pet-shop", "blind-user",
            "crowd-2", "benchmark-paraphrase-4", "formal-academic", "sms", "accented-asr"}
#: heldout6's voices, none used by an earlier split: parts A-C's six (author F8) and parts
#: D-F's four (author F9).
SOURCES6_A = {"plumber", "dj-booth", "camping", "hardware-store", "art-studio", "grandparent"}
SOURCES6 = SOURCES6_A | {"crowd-3", "benchmark-paraphrase-5", "non-native-2", "terse-command"}
#: heldout7's voices, none used by an earlier split: parts A-C's six (author F10) and parts
#: D-F's four (author F11).
SOURCES7_A = {"bike-workshop", "veterinary", "cocktail-bar", "photo-studio", "board-games", "garage-sale"}
SOURCES7 = SOURCES7_A | {"crowd-4", "benchmark-paraphrase-6", "non-native-3", "rambling"}
#: heldout8's voices, none used by an earlier split: parts A-C's six (author F12) and parts
#: D-F's four (author F13).
SOURCES8_A = {"hospital-ward", "music-shop", "pottery", "sushi-counter", "toy-repair", "laundry"}
SOURCES8 = SOURCES8_A | {"crowd-5", "benchmark-paraphrase-7", "non-native-4", "hesitant-novice"}
#: heldout9's voices, none used by an earlier split: parts A-C's six (author F14) and parts
#: D-F's four (author F15).
SOURCES9_A = {"aquarium-shop", "ski-rental", "dental-clinic", "flower-market", "print-shop", "picnic"}
SOURCES9 = SOURCES9_A | {"crowd-6", "benchmark-paraphrase-8", "non-native-5", "busy-parent"}
#: heldout10's voices, none used by another split: parts A-C's six (author F16) and parts
#: D-F's four (author F17).
SOURCES10_A = {"hair-salon", "farm-stand", "chemistry-class", "woodshop", "tea-shop", "post-office"}
SOURCES10 = SOURCES10_A | {"crowd-7", "benchmark-paraphrase-9", "non-native-6", "night-shift"}
#: The classes heldout4 must cover (session 5's brief: every class that causes identity
#: switches, plus plain instructions and unsupported verbs).
CLASSES4 = CLASSES3 | {"other", "ellipsis", "comparative", "cue-scope", "frame-conflict", "pronoun", "verb",
                       "verb-unsupported"}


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


def test_heldout2_size_classes_and_sources():
    assert "heldout2" in CORPUS_SPLITS and "heldout2" not in DEFAULT_CORPUS_SPLITS
    assert "heldout2" not in UNTOUCHED_SPLITS and "heldout" not in UNTOUCHED_SPLITS
    assert len(HELD2) >= 300
    assert sum("scene" in r for r in HELD2) >= 170
    # every class of the README (plus the self-corrections dev also tags)
    assert CLASSES <= {r["class"] for r in HELD2} <= CLASSES | {"correction"}
    assert {r["source"] for r in HELD2} == SOURCES2
    earlier = {r["source"] for s in ("dev", "test", "heldout") for r in load_corpus((s,))}
    assert not (SOURCES2 - {"crowd"}) & earlier
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD2) >= 25
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD2) >= 50
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD2) >= 100
    # every scene item says why its outcome is what it is
    assert not [r["id"] for r in HELD2 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD2)
    assert min(counts.values()) >= 3, counts


def test_heldout3_size_classes_and_sources():
    assert "heldout3" in CORPUS_SPLITS and "heldout3" in NAMED_ONLY_SPLITS and "heldout3" not in DEFAULT_CORPUS_SPLITS
    assert "heldout3" not in UNTOUCHED_SPLITS  # tuned on from session 5
    assert len(HELD3) >= 180
    assert sum("scene" in r for r in HELD3) >= 120
    assert CLASSES3 <= {r["class"] for r in HELD3} <= CLASSES | {"correction"}
    assert {r["source"] for r in HELD3} == SOURCES3
    earlier = {r["source"] for s in ("dev", "test", "heldout", "heldout2") for r in load_corpus((s,))}
    assert not SOURCES3 & earlier
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD3) >= 25
    assert sum(not r["expected"]["primitives"] for r in HELD3) >= 3  # unsupported verbs: errors
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD3) >= 30
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD3) >= 80
    # every scene item says why its outcome is what it is
    assert not [r["id"] for r in HELD3 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD3)
    assert min(counts.values()) >= 5, counts


def test_heldout9_and_heldout10_are_the_untouched_splits_scored_only_when_named():
    assert CORPUS_SPLITS[-2:] == ("heldout9", "heldout10")
    assert {"heldout8", "heldout9", "heldout10"} <= set(NAMED_ONLY_SPLITS)
    assert not {"heldout4", "heldout5", "heldout6", "heldout7", "heldout8", "heldout9", "heldout10"} \
        & set(DEFAULT_CORPUS_SPLITS)
    assert UNTOUCHED_SPLITS == {"heldout9", "heldout10"}
    assert NOVEL_VIEWS["heldout9"] == "heldout9-novel" and NOVEL_VIEWS["heldout10"] == "heldout10-novel"
    assert NOVEL_VIEWS["heldout7"] == "heldout7-novel" and NOVEL_VIEWS["heldout8"] == "heldout8-novel"


def test_heldout4_size_classes_and_sources():
    assert len(HELD4) >= 370
    assert sum("scene" in r for r in HELD4) >= 350
    assert CLASSES4 <= {r["class"] for r in HELD4} <= CLASSES | {"correction"}
    assert {r["source"] for r in HELD4} == SOURCES4
    earlier = {r["source"] for s in CORPUS_SPLITS[:CORPUS_SPLITS.index("heldout4")] for r in load_corpus((s,))}
    assert not SOURCES4 & earlier
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD4) >= 35
    assert sum(not r["expected"]["primitives"] for r in HELD4) >= 10  # unsupported verbs: errors
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD4) >= 85
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD4) >= 250
    # every scene item says why its outcome is what it is
    assert not [r["id"] for r in HELD4 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD4)
    assert min(counts.values()) >= 8, counts
    # the two authors' id ranges: 1-99 and 101-199 per class
    assert all(int(r["id"].rsplit("-", 1)[1]) % 100 for r in HELD4)


def test_heldout5_size_classes_and_sources():
    assert "heldout5" not in UNTOUCHED_SPLITS  # tuned on from session 5
    assert len(HELD5) >= 395
    assert sum("scene" in r for r in HELD5) >= 385
    assert CLASSES4 <= {r["class"] for r in HELD5} <= CLASSES | {"correction"}
    # its voices are new: none used by an earlier split
    assert {r["source"] for r in HELD5} == SOURCES5
    earlier = {r["source"] for s in CORPUS_SPLITS[:CORPUS_SPLITS.index("heldout5")] for r in load_corpus((s,))}
    assert not SOURCES5 & earlier
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD5) >= 25
    assert sum(not r["expected"]["primitives"] for r in HELD5) >= 10  # unsupported verbs: errors
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD5) >= 55
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD5) >= 320
    assert not [r["id"] for r in HELD5 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD5)
    assert min(counts.values()) >= 6, counts
    assert all(int(r["id"].rsplit("-", 1)[1]) % 100 for r in HELD5)


def test_heldout6_size_classes_and_sources():
    assert "heldout6" not in UNTOUCHED_SPLITS  # tuned on from session 6
    assert len(HELD6) >= 250
    assert sum("scene" in r for r in HELD6) >= 245
    assert CLASSES4 <= {r["class"] for r in HELD6} <= CLASSES | {"correction"}
    # its voices are new: none used by an earlier split; parts A-C use exactly their six
    sources = {r["source"] for r in HELD6}
    assert sources == SOURCES6
    assert {r["source"] for r in HELD6 if int(r["id"].rsplit("-", 1)[1]) < 100} == SOURCES6_A
    earlier = {r["source"] for s in CORPUS_SPLITS[:CORPUS_SPLITS.index("heldout6")] for r in load_corpus((s,))}
    assert not sources & earlier
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD6) >= 15
    assert sum(not r["expected"]["primitives"] for r in HELD6) >= 5  # unsupported verbs: errors
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD6) >= 40
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD6) >= 200
    assert not [r["id"] for r in HELD6 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD6)
    assert min(counts.values()) >= 5, counts
    assert all(int(r["id"].rsplit("-", 1)[1]) % 100 for r in HELD6)


def test_heldout7_size_classes_and_sources():
    # pinned to the build of session 6 (352 items, 345 with a scene, after 5 items were dropped:
    # build.py DROPPED; 19 with spans, 14 errors, 57 scene items deferring, 288 executing;
    # every class at least 7 times)
    assert "heldout7" not in UNTOUCHED_SPLITS  # tuned on from session 6
    assert len(HELD7) >= 352
    assert sum("scene" in r for r in HELD7) >= 345
    assert {r["class"] for r in HELD7} == CLASSES | {"correction"}
    # its voices are new: none used by an earlier split; parts A-C use exactly their six
    sources = {r["source"] for r in HELD7}
    assert sources == SOURCES7
    assert {r["source"] for r in HELD7 if int(r["id"].rsplit("-", 1)[1]) < 100} == SOURCES7_A
    earlier = {r["source"] for s in CORPUS_SPLITS[:CORPUS_SPLITS.index("heldout7")] for r in load_corpus((s,))}
    assert not sources & earlier
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD7) >= 19
    assert sum(not r["expected"]["primitives"] for r in HELD7) >= 14  # unsupported verbs: errors
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD7) >= 57
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD7) >= 288
    assert not [r["id"] for r in HELD7 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD7)
    assert min(counts.values()) >= 7, counts
    assert all(int(r["id"].rsplit("-", 1)[1]) % 100 for r in HELD7)


def test_heldout8_size_classes_and_sources():
    # pinned to the build of session 6 (370 items, 365 with a scene: parts A-C 193 by F12, all
    # with scenes; parts D-F 177 by F13; 19 with spans, 12 errors, 66 scene items deferring, 299
    # executing; every class at least 7 times)
    assert "heldout8" not in UNTOUCHED_SPLITS  # tuned on from session 6
    assert len(HELD8) >= 370
    assert sum("scene" in r for r in HELD8) >= 365
    assert {r["class"] for r in HELD8} == CLASSES | {"correction"}
    # its voices are new: none used by an earlier split; parts A-C use exactly their six
    sources = {r["source"] for r in HELD8}
    assert sources == SOURCES8
    assert {r["source"] for r in HELD8 if int(r["id"].rsplit("-", 1)[1]) < 100} == SOURCES8_A
    earlier = {r["source"] for s in CORPUS_SPLITS[:CORPUS_SPLITS.index("heldout8")] for r in load_corpus((s,))}
    assert not sources & earlier
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD8) >= 19
    assert sum(not r["expected"]["primitives"] for r in HELD8) >= 12  # unsupported verbs: errors
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD8) >= 66
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD8) >= 299
    assert not [r["id"] for r in HELD8 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD8)
    assert min(counts.values()) >= 7, counts
    assert all(int(r["id"].rsplit("-", 1)[1]) % 100 for r in HELD8)


@NEEDS_HELD9
def test_heldout9_size_classes_and_sources():
    # pinned to the build of session 6 (305 items, 295 with a scene: parts A-C 141 by F14, 135
    # with scenes; parts D-F 164 by F15, 160 with scenes; 18 with spans, 10 errors, 41 scene
    # items deferring, 254 executing; every class at least 5 times)
    assert "heldout9" in UNTOUCHED_SPLITS
    assert len(HELD9) >= 305
    assert sum("scene" in r for r in HELD9) >= 295
    assert {r["class"] for r in HELD9} == CLASSES | {"correction"}
    # its voices are new: none used by an earlier split; parts A-C use exactly their six
    sources = {r["source"] for r in HELD9}
    assert sources == SOURCES9
    assert {r["source"] for r in HELD9 if int(r["id"].rsplit("-", 1)[1]) < 100} == SOURCES9_A
    earlier = {r["source"] for s in CORPUS_SPLITS[:CORPUS_SPLITS.index("heldout9")] for r in load_corpus((s,))}
    assert not sources & earlier
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD9) >= 18
    assert sum(not r["expected"]["primitives"] for r in HELD9) >= 10  # unsupported verbs: errors
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD9) >= 41
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD9) >= 254
    assert not [r["id"] for r in HELD9 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD9)
    assert min(counts.values()) >= 5, counts
    assert all(int(r["id"].rsplit("-", 1)[1]) % 100 for r in HELD9)


@NEEDS_HELD10
def test_heldout10_size_classes_and_sources():
    # pinned to the build of session 6 (332 items, 325 with a scene: parts A-C 174 by F16, all
    # with scenes; parts D-F 158 by F17, 151 with scenes; 26 with spans, 14 errors, 45 scene
    # items deferring, 280 executing; every class at least 6 times)
    assert "heldout10" in UNTOUCHED_SPLITS
    assert len(HELD10) >= 332
    assert sum("scene" in r for r in HELD10) >= 325
    assert {r["class"] for r in HELD10} == CLASSES | {"correction"}
    # its voices are new: no other split uses them; parts A-C use exactly their six
    sources = {r["source"] for r in HELD10}
    assert sources == SOURCES10
    assert {r["source"] for r in HELD10 if int(r["id"].rsplit("-", 1)[1]) < 100} == SOURCES10_A
    others = {r["source"] for s in CORPUS_SPLITS if s != "heldout10" for r in _built(s)}
    assert not sources & others
    assert sum(any(True for _ in _spans(r["expected"])) for r in HELD10) >= 26
    assert sum(not r["expected"]["primitives"] for r in HELD10) >= 14  # unsupported verbs: errors
    assert sum("scene" in r and r["outcomes"][-1] == "defer" for r in HELD10) >= 45
    assert sum("scene" in r and r["outcomes"][-1] != "defer" for r in HELD10) >= 280
    assert not [r["id"] for r in HELD10 if "scene" in r and not r.get("note")]
    counts = Counter(r["class"] for r in HELD10)
    assert min(counts.values()) >= 6, counts
    assert all(int(r["id"].rsplit("-", 1)[1]) % 100 for r in HELD10)


@pytest.mark.parametrize("split", sorted(SPLITS))
def test_ids_unique_and_split_names(split):
    rows = SPLITS[split]
    ids = [r["id"] for r in rows]
    assert len(set(ids)) == len(ids)
    others = {r["id"] for s in CORPUS_SPLITS if s != split for r in _built(s)}
    assert not others & set(ids)
    for r in rows:
        assert r["split"] == split and r["id"].startswith(f"{split}-" + r["class"] + "-")
        assert r["expected"]["instruction"] == r["instruction"]


@pytest.mark.parametrize("split", sorted(SPLITS))
def test_no_instruction_repeats_an_earlier_split(split):
    earlier = CORPUS_SPLITS[:CORPUS_SPLITS.index(split)]
    seen = {r["instruction"].lower().strip() for s in earlier for r in load_corpus((s,))}
    assert not [r["id"] for r in SPLITS[split] if r["instruction"].lower().strip() in seen]


@pytest.mark.parametrize("row", HELD + HELD2 + HELD3 + HELD4 + HELD5 + HELD6 + HELD7 + HELD8 + HELD9 + HELD10,
                         ids=lambda r: r["id"])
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


def _temp_corpus(tmp_path, n=3):
    """A corpus directory whose dev and heldout* files hold the same dev rows, renamed (no
    heldout9 / heldout10 text is ever parsed); test.jsonl is empty."""
    dev = [r for r in load_corpus(("dev",)) if "scene" in r][:n]
    for split, rows in (("dev", dev), ("test", []), ("heldout", dev), ("heldout2", dev), ("heldout3", dev),
                        ("heldout4", dev), ("heldout5", dev), ("heldout6", dev), ("heldout7", dev),
                        ("heldout8", dev), ("heldout9", dev), ("heldout10", dev)):
        with open(tmp_path / f"{split}.jsonl", "w", encoding="utf-8") as fh:
            for r in rows:
                r = dict(r, split=split, id=r["id"].replace("dev-", f"{split}-", 1))
                fh.write(json.dumps(r) + "\n")
    return dev


def test_default_runs_leave_the_heldout_splits_out_and_say_so(tmp_path):
    _temp_corpus(tmp_path)
    assert {r["split"] for r in load_corpus(directory=tmp_path)} == {"dev"}
    for name in NAMED_ONLY_SPLITS:
        assert {r["split"] for r in load_corpus((name,), directory=tmp_path)} == {name}
    # every heldout* row's (class, source) is in dev here: no novel rows
    assert not {i for i in novel_ids(tmp_path) if i.startswith("heldout")}
    default = ground_bench.run_ground_bench(directory=str(tmp_path))
    assert {i.split for i in default.items} == {"dev"}
    report = ground_bench.format_report(default)
    every = ("heldout, heldout2, heldout3, heldout4, heldout5, heldout6, heldout7, heldout8, heldout9, heldout10: "
             "not scored")
    assert not_scored_note(("dev",)) in report and every in report
    assert {i.split for i in parse_bench.run_corpus_parse_bench(directory=tmp_path).items} == {"dev"}
    assert every in format_corpus_report(parse_bench.run_corpus_parse_bench(directory=tmp_path, classes=("plain",)))
    with pytest.raises(ConfigError):
        load_corpus(("nope",), directory=tmp_path)


@pytest.mark.parametrize("split,nth,others", (
    ("heldout9", "third", "heldout, heldout2, heldout3, heldout4, heldout5, heldout6, heldout7, heldout8, heldout10"),
    ("heldout10", "fourth", "heldout, heldout2, heldout3, heldout4, heldout5, heldout6, heldout7, heldout8, "
                            "heldout9")))
def test_untouched_split_is_scored_when_named_and_its_report_hides_the_texts(tmp_path, split, nth, others):
    _temp_corpus(tmp_path)
    named = ground_bench.run_ground_bench(directory=str(tmp_path), splits=(split,))
    assert named.splits == (split,) and len(named.items) == 3
    report = ground_bench.format_report(named)
    assert SPLIT_BANNERS[split] in report and f"untouched: written in session 6 ({nth} fresh split)" in report
    assert f"{split}: not scored" not in report
    assert f"{others}: not scored" in report
    for i in named.items:  # the report never shows an untouched split's instruction
        assert i.instruction not in report
    js = named.to_json()
    assert all(set(m) <= {"id", "split", "class", "source", "untouched", "outcome"} for m in js["misses"])
    assert ground_bench.main(["--corpus-dir", str(tmp_path), "--split", split, "--quiet"]) == 0
    assert parse_bench.main(["--set", "corpus", "--corpus-dir", str(tmp_path), "--split", split, "--quiet"]) == 0
    pres = parse_bench.run_corpus_parse_bench(directory=tmp_path, splits=(split,))
    assert pres.splits == (split,)
    text = parse_bench.format_corpus_report(pres)
    assert SPLIT_BANNERS[split] in text
    for i in pres.items:
        assert i.instruction not in text
    assert all("instruction" not in f for f in pres.to_json()["failures"])


@pytest.mark.parametrize("split,others,since", (
    ("heldout3", "heldout, heldout2, heldout4, heldout5, heldout6, heldout7, heldout8, heldout9, heldout10", 5),
    ("heldout4", "heldout, heldout2, heldout3, heldout5, heldout6, heldout7, heldout8, heldout9, heldout10", 5),
    ("heldout5", "heldout, heldout2, heldout3, heldout4, heldout6, heldout7, heldout8, heldout9, heldout10", 5),
    ("heldout6", "heldout, heldout2, heldout3, heldout4, heldout5, heldout7, heldout8, heldout9, heldout10", 6),
    ("heldout7", "heldout, heldout2, heldout3, heldout4, heldout5, heldout6, heldout8, heldout9, heldout10", 6),
    ("heldout8", "heldout, heldout2, heldout3, heldout4, heldout5, heldout6, heldout7, heldout9, heldout10", 6)))
def test_heldout3_to_heldout8_are_tuned_on_now_and_their_reports_say_so(tmp_path, split, others, since):
    _temp_corpus(tmp_path)
    named = ground_bench.run_ground_bench(directory=str(tmp_path), splits=(split,))
    report = ground_bench.format_report(named)
    assert SPLIT_BANNERS[split] in report and f"tuned on from session {since} (after its first run)" in report
    assert "(misses listed in full)" in SPLIT_BANNERS[split]
    assert f"{split}: not scored" not in report and f"{others}: not scored" in report
    pres = parse_bench.run_corpus_parse_bench(directory=tmp_path, splits=(split,))
    assert SPLIT_BANNERS[split] in parse_bench.format_corpus_report(pres)


def test_heldout2_is_tuned_on_now_and_its_report_says_so(tmp_path):
    _temp_corpus(tmp_path)
    named = ground_bench.run_ground_bench(directory=str(tmp_path), splits=("heldout2",))
    report = ground_bench.format_report(named)
    assert SPLIT_BANNERS["heldout2"] in report and "tuned on from session 4 (after its first run)" in report
    assert "heldout2: not scored" not in report
    assert "heldout, heldout3, heldout4, heldout5, heldout6, heldout7, heldout8, heldout9, heldout10: not scored" \
        in report
    pres = parse_bench.run_corpus_parse_bench(directory=tmp_path, splits=("heldout2",))
    assert SPLIT_BANNERS["heldout2"] in parse_bench.format_corpus_report(pres)


def test_heldout_is_tuned_on_now_and_its_report_says_so(tmp_path):
    _temp_corpus(tmp_path)
    named = ground_bench.run_ground_bench(directory=str(tmp_path), splits=("heldout",))
    report = ground_bench.format_report(named)
    assert SPLIT_BANNERS["heldout"] in report and "tuned on from session 4" in report
    assert "heldout2, heldout3, heldout4, heldout5, heldout6, heldout7, heldout8, heldout9, heldout10: not scored" \
        in report
    pres = parse_bench.run_corpus_parse_bench(directory=tmp_path, splits=("heldout",))
    assert pres.splits == ("heldout",) and "tuned on from session 4" in parse_bench.format_corpus_report(pres)


def _pitem(iid, split, ok):
    exp = {"instruction": f"secret {iid}", "primitives": [], "error": "x", "unparsed": []}
    return ParseBenchItem(iid, split, f"secret {iid}", ok, exp, exp if ok else {"primitives": []}, 0.0,
                          strict=ok, cls="plain", source="crowd")


def test_parse_report_lists_tuned_misses_in_full_and_hides_heldout9_and_heldout10_texts():
    items = (_pitem("dev-plain-001", "dev", False), _pitem("heldout-plain-001", "heldout", False),
             _pitem("heldout-plain-002", "heldout", True), _pitem("heldout2-plain-001", "heldout2", False),
             _pitem("heldout2-plain-002", "heldout2", True), _pitem("heldout3-plain-001", "heldout3", False),
             _pitem("heldout3-plain-002", "heldout3", True), _pitem("heldout4-plain-001", "heldout4", False),
             _pitem("heldout4-plain-002", "heldout4", True), _pitem("heldout5-plain-001", "heldout5", False),
             _pitem("heldout5-plain-002", "heldout5", True), _pitem("heldout6-plain-001", "heldout6", False),
             _pitem("heldout6-plain-002", "heldout6", True), _pitem("heldout7-plain-001", "heldout7", False),
             _pitem("heldout7-plain-002", "heldout7", True), _pitem("heldout8-plain-001", "heldout8", False),
             _pitem("heldout8-plain-002", "heldout8", True), _pitem("heldout9-plain-001", "heldout9", False),
             _pitem("heldout9-plain-002", "heldout9", True), _pitem("heldout10-plain-001", "heldout10", False),
             _pitem("heldout10-plain-002", "heldout10", True))
    res = CorpusParseResult("offline", items, frozenset({"heldout-plain-002", "heldout2-plain-002",
                                                          "heldout3-plain-002", "heldout4-plain-002",
                                                          "heldout5-plain-002", "heldout6-plain-002",
                                                          "heldout7-plain-002", "heldout8-plain-002",
                                                          "heldout9-plain-002", "heldout10-plain-002"}))
    assert res.splits == ("dev", "heldout", "heldout-novel", "heldout2", "heldout2-novel", "heldout3",
                          "heldout3-novel", "heldout4", "heldout4-novel", "heldout5", "heldout5-novel",
                          "heldout6", "heldout6-novel", "heldout7", "heldout7-novel", "heldout8", "heldout8-novel",
                          "heldout9", "heldout9-novel", "heldout10", "heldout10-novel")
    assert [i.id for i in res.split("heldout9-novel")] == ["heldout9-plain-002"]
    assert [i.id for i in res.split("heldout10-novel")] == ["heldout10-plain-002"]
    text = format_corpus_report(res)
    assert "secret dev-plain-001" in text and "secret heldout-plain-001" in text
    assert "secret heldout2-plain-001" in text  # heldout2 is tuned on: its misses in full
    assert "secret heldout3-plain-001" in text  # heldout3 is tuned on from session 5: in full
    assert "secret heldout4-plain-001" in text  # heldout4 is tuned on from session 5: in full
    assert "secret heldout5-plain-001" in text  # heldout5 is tuned on from session 5: in full
    assert "secret heldout6-plain-001" in text  # heldout6 is tuned on from session 6: in full
    assert "secret heldout7-plain-001" in text  # heldout7 is tuned on from session 6: in full
    assert "secret heldout8-plain-001" in text  # heldout8 is tuned on from session 6: in full
    assert "secret heldout9" not in text and "MISS [heldout9-plain-001] (plain, crowd)" in text
    assert "secret heldout10" not in text and "MISS [heldout10-plain-001] (plain, crowd)" in text
    assert all(SPLIT_BANNERS[s] in text for s in NAMED_ONLY_SPLITS) and "not scored" not in text
    fails = {f["id"]: f for f in res.to_json()["failures"]}
    assert set(fails) == {"dev-plain-001", "heldout-plain-001", "heldout2-plain-001", "heldout3-plain-001",
                          "heldout4-plain-001", "heldout5-plain-001", "heldout6-plain-001", "heldout7-plain-001",
                          "heldout8-plain-001", "heldout9-plain-001", "heldout10-plain-001"}
    assert fails["heldout-plain-001"]["instruction"] == "secret heldout-plain-001"
    assert fails["heldout2-plain-001"]["instruction"] == "secret heldout2-plain-001"
    assert fails["heldout3-plain-001"]["instruction"] == "secret heldout3-plain-001"
    assert fails["heldout4-plain-001"]["instruction"] == "secret heldout4-plain-001"
    assert fails["heldout5-plain-001"]["instruction"] == "secret heldout5-plain-001"
    assert fails["heldout6-plain-001"]["instruction"] == "secret heldout6-plain-001"
    assert fails["heldout7-plain-001"]["instruction"] == "secret heldout7-plain-001"
    assert fails["heldout8-plain-001"]["instruction"] == "secret heldout8-plain-001"
    assert set(fails["heldout9-plain-001"]) == {"id", "split", "class", "source", "untouched"}
    assert set(fails["heldout10-plain-001"]) == {"id", "split", "class", "source", "untouched"}
    dev_only = CorpusParseResult("offline", items[:1], frozenset())
    assert not_scored_note(("dev",)) in format_corpus_report(dev_only)


def test_ground_report_lists_tuned_misses_in_full_and_hides_heldout9_and_heldout10_texts():
    def gitem(iid, split, outcome):
        return GroundBenchItem(iid, split, "plain", "crowd", f"secret {iid}", outcome, ("cup_1",),
                               (("pick", "cup_2", "execute", "ok"),))
    items = (gitem("heldout-plain-001", "heldout", "I"), gitem("heldout2-plain-001", "heldout2", "I"),
             gitem("heldout3-plain-001", "heldout3", "I"), gitem("heldout4-plain-001", "heldout4", "I"),
             gitem("heldout5-plain-001", "heldout5", "I"), gitem("heldout6-plain-001", "heldout6", "I"),
             gitem("heldout7-plain-001", "heldout7", "I"), gitem("heldout8-plain-001", "heldout8", "I"),
             gitem("heldout9-plain-001", "heldout9", "I"), gitem("heldout9-plain-002", "heldout9", "C"),
             gitem("heldout10-plain-001", "heldout10", "I"), gitem("heldout10-plain-002", "heldout10", "C"))
    res = GroundBenchResult("offline", "refguard", items, frozenset())
    text = ground_bench.format_report(res)
    assert "secret heldout-plain-001" in text and "secret heldout2-plain-001" in text
    assert "secret heldout3-plain-001" in text and "secret heldout4-plain-001" in text
    assert "secret heldout5-plain-001" in text and "secret heldout6-plain-001" in text
    assert "secret heldout7-plain-001" in text and "secret heldout8-plain-001" in text
    assert "secret heldout9" not in text and "secret heldout10" not in text
    assert "[heldout9-plain-001] (plain, crowd)" in text and "not scored" not in text
    assert "[heldout10-plain-001] (plain, crowd)" in text
    misses = {m["id"]: m for m in res.to_json()["misses"]}
    assert set(misses) == {"heldout-plain-001", "heldout2-plain-001", "heldout3-plain-001", "heldout4-plain-001",
                           "heldout5-plain-001", "heldout6-plain-001", "heldout7-plain-001", "heldout8-plain-001",
                           "heldout9-plain-001", "heldout10-plain-001"}
    assert misses["heldout4-plain-001"]["instruction"] == "secret heldout4-plain-001"
    assert misses["heldout5-plain-001"]["instruction"] == "secret heldout5-plain-001"
    assert misses["heldout6-plain-001"]["instruction"] == "secret heldout6-plain-001"
    assert misses["heldout7-plain-001"]["instruction"] == "secret heldout7-plain-001"
    assert misses["heldout8-plain-001"]["instruction"] == "secret heldout8-plain-001"
    assert set(misses["heldout9-plain-001"]) == {"id", "split", "class", "source", "untouched", "outcome"}
    assert set(misses["heldout10-plain-001"]) == {"id", "split", "class", "source", "untouched", "outcome"}


def test_not_scored_note_names_exactly_the_left_out_splits():
    assert not_scored_note(("dev", "test")) == ("  (heldout, heldout2, heldout3, heldout4, heldout5, heldout6, "
                                               "heldout7, heldout8, heldout9, heldout10: not scored; scored only "
                                               "when named: --split heldout / --split heldout2 / --split heldout3 / "
                                               "--split heldout4 / --split heldout5 / --split heldout6 / --split "
                                               "heldout7 / --split heldout8 / --split heldout9 / --split heldout10)")
    assert "(heldout2, heldout3, heldout4, heldout5, heldout6, heldout7, heldout8, heldout9, heldout10: not scored" \
        in not_scored_note(("heldout",))
    assert "(heldout9, heldout10: not scored" in not_scored_note(("heldout", "heldout2", "heldout3", "heldout4",
                                                                   "heldout5", "heldout6", "heldout7", "heldout8"))
    assert "(heldout10: not scored" in not_scored_note(("heldout", "heldout2", "heldout3", "heldout4", "heldout5",
                                                         "heldout6", "heldout7", "heldout8", "heldout9"))
    assert not_scored_note(NAMED_ONLY_SPLITS) is None


def test_heldout_novel_ids_are_new_to_dev_and_test():
    seen = {(r["class"], r["source"]) for r in load_corpus()}
    novel = {i for i in novel_ids() if i.startswith("heldout-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD if r["id"] not in novel)


def test_heldout2_novel_ids_are_new_to_every_other_split():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD}
    novel = {i for i in novel_ids() if i.startswith("heldout2-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD2 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD2 if r["id"] not in novel)


def test_heldout3_novel_ids_are_new_to_the_splits_before_it():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD + HELD2}
    novel = {i for i in novel_ids() if i.startswith("heldout3-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD3 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD3 if r["id"] not in novel)


def test_heldout4_novel_ids_are_new_to_the_splits_before_it():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD + HELD2 + HELD3}
    novel = {i for i in novel_ids() if i.startswith("heldout4-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD4 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD4 if r["id"] not in novel)


def test_heldout5_novel_ids_are_new_to_the_splits_before_it():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD + HELD2 + HELD3 + HELD4}
    novel = {i for i in novel_ids() if i.startswith("heldout5-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD5 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD5 if r["id"] not in novel)


def test_heldout6_novel_ids_are_new_to_the_splits_before_it():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD + HELD2 + HELD3 + HELD4 + HELD5}
    novel = {i for i in novel_ids() if i.startswith("heldout6-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD6 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD6 if r["id"] not in novel)


def test_heldout7_novel_ids_are_new_to_the_splits_before_it():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD + HELD2 + HELD3 + HELD4 + HELD5 + HELD6}
    novel = {i for i in novel_ids() if i.startswith("heldout7-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD7 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD7 if r["id"] not in novel)


def test_heldout8_novel_ids_are_new_to_the_splits_before_it():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD + HELD2 + HELD3 + HELD4 + HELD5 + HELD6 + HELD7}
    novel = {i for i in novel_ids() if i.startswith("heldout8-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD8 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD8 if r["id"] not in novel)


@NEEDS_HELD9
def test_heldout9_novel_ids_are_new_to_the_splits_before_it():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD + HELD2 + HELD3 + HELD4 + HELD5 + HELD6 + HELD7
            + HELD8}
    novel = {i for i in novel_ids() if i.startswith("heldout9-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD9 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD9 if r["id"] not in novel)


@NEEDS_HELD10
def test_heldout10_novel_ids_are_new_to_every_other_split():
    seen = {(r["class"], r["source"]) for r in load_corpus() + HELD + HELD2 + HELD3 + HELD4 + HELD5 + HELD6 + HELD7
            + HELD8 + HELD9}
    novel = {i for i in novel_ids() if i.startswith("heldout10-")}
    assert novel and all((r["class"], r["source"]) not in seen for r in HELD10 if r["id"] in novel)
    assert all((r["class"], r["source"]) in seen for r in HELD10 if r["id"] not in novel)


def test_bench_cli_knows_the_splits():
    for mod in (parse_bench, ground_bench):
        ap = __import__("argparse").ArgumentParser()
        mod.add_arguments(ap)
        assert all(s in ap.format_help() for s in NAMED_ONLY_SPLITS)
    counts = Counter(r["class"] for r in HELD)
    assert min(counts.values()) >= 3, counts


def _code_text(paths):
    return " ".join(" ".join(f.read_text(encoding="utf-8", errors="replace").lower().split()) for f in paths)


# heldout is tuned on from session 4 (PLAN): its verbatim guard went with its untouched
# status. heldout2 (tuned on from session 4), heldout3, heldout4 and heldout5 (tuned on from
# session 5), heldout6, heldout7 and heldout8 (tuned on from session 6) keep their guard (a
# quoted corpus sentence is the mark of a one-case fix); heldout9 and heldout10 are the
# untouched splits now.


@pytest.mark.parametrize("split", ("heldout2", "heldout3", "heldout4", "heldout5", "heldout6", "heldout7",
                                   "heldout8", pytest.param("heldout9", marks=NEEDS_HELD9),
                                   pytest.param("heldout10", marks=NEEDS_HELD10)))
def test_no_fresh_split_instruction_is_written_into_the_language_code_or_lexicon(split):
    """No heldout2 .. heldout10 instruction of two or more words occurs verbatim in
    ``src/refguard/language/``, ``src/refguard/*.py`` or ``data/lexicon.json``; and none of
    four or more words anywhere in the package outside data/corpus (ids only on failure).
    A one-word instruction ("Tweezers.") is no sentence to quote: the lexicon may well
    name the word."""
    from pathlib import Path
    rows = SPLITS[split]
    src = Path(__file__).resolve().parents[1] / "src" / "refguard"
    near = sorted(src.joinpath("language").rglob("*.py")) + sorted(src.glob("*.py")) \
        + [src / "data" / "lexicon.json"]
    text = _code_text(near)
    seen = [r["id"] for r in rows if len(r["instruction"].split()) >= 2
            and " ".join(r["instruction"].lower().split()) in text]
    assert not seen, f"{split} instructions found verbatim in the language code / lexicon: {seen}"
    files = [f for f in src.rglob("*") if f.suffix in (".py", ".json", ".jsonl", ".md", ".txt")
             and "corpus" not in f.relative_to(src).parts]
    text = _code_text(files)
    seen = [r["id"] for r in rows if len(r["instruction"].split()) >= 4
            and " ".join(r["instruction"].lower().split()) in text]
    assert not seen, f"{split} instructions found verbatim in src/refguard: {seen}"


@pytest.mark.parametrize("split", sorted(SPLITS))
def test_spans_start_at_a_content_word(split):
    """README convention: leading function words (the coverage checker's STOP_WORDS) are
    not part of a span."""
    from refguard.language.coverage import STOP_WORDS
    bad = [r["id"] for r in SPLITS[split] for s in _spans(r["expected"]) if s["text"].split()[0].lower() in STOP_WORDS]
    assert not bad


def _check_labels():
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parents[1] / "scripts" / "corpus" / "check_labels.py"
    spec = importlib.util.spec_from_file_location("check_labels", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _recompute(rows):
    mod = _check_labels()
    checked, differ = 0, []
    for r in rows:
        if not mod.recomputable(r):
            continue
        want = mod.expected_first(r)
        if want is None:
            continue
        checked += 1
        if r["outcomes"][0] != want:
            differ.append(r)
    return checked, differ


def test_simple_scene_labels_agree_with_an_independent_recomputation():
    """scripts/corpus/check_labels.py recomputes single-constraint picks from geometry alone
    (no parser, no grounder); on heldout it agrees with every hand label it can recompute."""
    checked, differ = _recompute(HELD)
    assert checked >= 150 and not differ, [r["id"] for r in differ]


def test_heldout2_scene_labels_agree_with_an_independent_recomputation():
    """The same recomputation on heldout2. It matches categories exactly, so it cannot follow
    a lexicon synonym ("skillet" for a pan): the only rows allowed to differ are those whose
    target category names no object of the scene (and the script then says defer)."""
    checked, differ = _recompute(HELD2)
    assert checked >= 150
    for r in differ:
        cat = r["expected"]["primitives"][0]["target"]["category"]
        assert cat not in {o["category"] for o in r["scene"]["objects"]}, r["id"]
    assert len(differ) <= 5, [r["id"] for r in differ]


def test_heldout3_scene_labels_agree_with_an_independent_recomputation():
    """The same recomputation on heldout3 (no parser, no grounder). The script has no rank
    margin and matches categories exactly, so the only rows allowed to differ are a near tie
    the hand label defers on (its note says so) or a target category that names no object
    of the scene."""
    checked, differ = _recompute(HELD3)
    assert checked >= 80
    for r in differ:
        cat = r["expected"]["primitives"][0]["target"]["category"]
        assert "near tie" in r.get("note", "") or cat not in {o["category"] for o in r["scene"]["objects"]}, r["id"]
    assert len(differ) <= 3, [r["id"] for r in differ]


@pytest.mark.parametrize("split", ("heldout4", "heldout5", "heldout6", "heldout7", "heldout8",
                                   pytest.param("heldout9", marks=NEEDS_HELD9),
                                   pytest.param("heldout10", marks=NEEDS_HELD10)))
def test_fresh_split_scene_labels_agree_with_an_independent_recomputation(split):
    """The same recomputation on heldout4 .. heldout10 (no parser, no grounder): the only rows
    allowed to differ are a near tie the hand label defers on (its note says so) or a target
    category that names no object of the scene."""
    checked, differ = _recompute(SPLITS.get(split, []))
    assert checked >= 60
    for r in differ:
        cat = r["expected"]["primitives"][0]["target"]["category"]
        assert "near tie" in r.get("note", "") or cat not in {o["category"] for o in r["scene"]["objects"]}, r["id"]
    assert len(differ) <= 5, [r["id"] for r in differ]


@pytest.mark.parametrize("split", sorted(SPLITS))
def test_plural_scene_labels_agree_with_an_independent_recomputation(split):
    """check_labels.plural_first recomputes a plural pick's members from the scene alone
    (exact category, attributes, exclusions; the stated count must match, "all" takes every
    fit): every such hand label of the heldout splits agrees."""
    mod = _check_labels()
    checked, differ = 0, []
    for r in SPLITS[split]:
        want = mod.plural_first(r)
        if want is None:
            continue
        checked += 1
        if mod.as_members(r["outcomes"][0]) != want:
            differ.append(r["id"])
    assert checked >= 5 and not differ, (checked, differ)


@pytest.mark.parametrize("split", sorted(SPLITS))
def test_on_in_scene_labels_agree_with_an_independent_recomputation(split):
    """check_labels.relation_first recomputes a pick with one on / in anchor (negated or
    not) from crisp box support / containment: every such hand label agrees."""
    mod = _check_labels()
    rows = [(r, mod.relation_first(r)) for r in SPLITS[split]]
    rows = [(r, w) for r, w in rows if w is not None]
    assert len(rows) >= 5 and not [r["id"] for r, w in rows if r["outcomes"][0] != w]


def test_check_labels_cli_reads_a_corpus_dir_and_names_a_missing_split(tmp_path, capsys):
    mod = _check_labels()
    with pytest.raises(SystemExit) as e:
        mod.main(["--help"])
    assert e.value.code == 0 and "--corpus-dir" in capsys.readouterr().out
    assert mod.main(["--corpus-dir", str(tmp_path), "nope"]) == 2
    err = capsys.readouterr().err
    assert "split: no corpus file" in err and "nope.jsonl" in err
    rows = [r for r in load_corpus(("dev",)) if "scene" in r][:5]
    (tmp_path / "mini.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    assert mod.main(["--corpus-dir", str(tmp_path), "mini"]) == 0
    assert "items recomputed" in capsys.readouterr().out
    (tmp_path / "bad.jsonl").write_text("{not json\n", encoding="utf-8")
    assert mod.main(["--corpus-dir", str(tmp_path), "bad"]) == 2
    assert "bad.jsonl:1: not valid JSON" in capsys.readouterr().err


def test_check_labels_flags_a_place_the_receptacle_rule_forbids():
    mod = _check_labels()
    row = {"expected": {"primitives": [{"action": "place", "target": {"category": "garlic", "attributes": {}},
                                        "anchors": [{"category": "pan", "attributes": {}, "relation": "in",
                                                     "relates": "target"}]}]},
           "scene": {"objects": [{"id": "garlic_1", "category": "garlic", "position": [0.3, 0, 0.04],
                                  "size": [0.07, 0.07, 0.08]},
                                 {"id": "pan_1", "category": "pan", "position": [0.6, 0, 0.04],
                                  "size": [0.07, 0.07, 0.08]}]},
           "outcomes": ["garlic_1", "pan_1"]}
    assert mod.fit_problems(row) == ["garlic_1 in pan_1: does not fit"]
    row["scene"]["objects"][1]["size"] = [0.25, 0.25, 0.05]
    assert mod.fit_problems(row) == []


@pytest.mark.parametrize("split", sorted(SPLITS))
def test_every_expected_place_is_feasible_by_the_receptacle_rule(split):
    """No scene item expects a place the grounder's receptacle rule forbids (an object that
    does not fit its container, a support too small): such a label is a scene defect."""
    mod = _check_labels()
    assert not [(r["id"], p) for r in SPLITS[split] for p in mod.fit_problems(r)]


def _interpenetrating(scene):
    """Pairs of scene objects whose boxes (yaw ignored) share over 5 % of the smaller one's
    volume while neither centre lies over the other's footprint (contents of a container,
    a part and its parent, an object on a support are not counted); the table is skipped."""
    def box(o):
        (x, y, z), (w, d, h) = o["position"], o["size"]
        return (x - w / 2, x + w / 2), (y - d / 2, y + d / 2), (z - h / 2, z + h / 2)

    def over(o, a):
        return abs(o["position"][0] - a["position"][0]) <= a["size"][0] / 2 \
            and abs(o["position"][1] - a["position"][1]) <= a["size"][1] / 2

    objs = [o for o in scene["objects"] if o["category"] != "table"]
    out = []
    for i, a in enumerate(objs):
        for b in objs[i + 1:]:
            if a.get("part_of") in (b["id"], b.get("part_of") or "-") or b.get("part_of") == a["id"] \
                    or over(a, b) or over(b, a):
                continue
            inter = 1.0
            for (lo1, hi1), (lo2, hi2) in zip(box(a), box(b)):
                inter *= max(0.0, min(hi1, hi2) - max(lo1, lo2))
            if inter > 0.05 * min(a["size"][0] * a["size"][1] * a["size"][2], b["size"][0] * b["size"][1] * b["size"][2]):
                out.append((a["id"], b["id"]))
    return out


def test_interpenetration_check_sees_two_boxes_in_one_place():
    a = {"id": "a", "category": "pot", "position": [0.5, 0.0, 0.1], "size": [0.2, 0.2, 0.2]}
    b = dict(a, id="b", position=[0.5, 0.12, 0.1])
    assert _interpenetrating({"objects": [a, b]}) == [("a", "b")]
    assert _interpenetrating({"objects": [a, dict(b, position=[0.5, 0.25, 0.1])]}) == []


@pytest.mark.parametrize("split", ("heldout4", "heldout5", "heldout6", "heldout7", "heldout8",
                                   pytest.param("heldout9", marks=NEEDS_HELD9),
                                   pytest.param("heldout10", marks=NEEDS_HELD10)))
def test_fresh_split_scene_boxes_do_not_interpenetrate(split):
    assert not [(r["id"], p) for r in SPLITS.get(split, []) if "scene" in r for p in _interpenetrating(r["scene"])]

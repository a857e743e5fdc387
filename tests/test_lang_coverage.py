"""The "no word silently dropped" checker (refguard.language.coverage).

Two parts: unit tests of the checker with hand-made programs (it must catch a dropped
negation / ordinal / colour, accept a reported span, not require fillers), and a run over
every instruction corpus of the project with the offline parser.
"""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

import pytest

from refguard.language import parse
from refguard.language.coverage import check, check_corpus, content_words
from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program, Span

ROOT = Path(__file__).resolve().parent.parent


def _pick(instr, target, anchors=(), af=(), ranks=(), cue="unspecified", unparsed=()):
    p = PrimitiveQuery("pick", target, tuple(anchors), tuple(af), cue, ("graspable",), tuple(ranks),
                       tuple(unparsed))
    return Program(instr, (p,), None, tuple(unparsed))


def _span(instr, text):
    s = instr.index(text)
    return Span(text, s, s + len(text))


CUP = ObjectPhrase("cup")
RED = (("color", "red"),)


# ---- the checker itself -------------------------------------------------------------------

def test_a_dropped_negation_is_caught():
    instr = "take the cup, not the red one"
    rep = check(instr, _pick(instr, ObjectPhrase("cup", RED)))  # negation inverted into "red"
    assert not rep.ok and [w for w, _, _ in rep.lost] == ["not"] and rep.classes == ("negation",)
    ok = _pick(instr, ObjectPhrase("cup", exclude=(ObjectPhrase(None, RED),)))
    assert check(instr, ok).ok


def test_a_negated_anchor_and_a_contraction():
    instr = "Pick the lemon that isn't in the bowl."
    lost = check(instr, _pick(instr, ObjectPhrase("lemon"), [AnchorPhrase(ObjectPhrase("bowl"), "in")])).lost
    assert [(w, instr[s:e]) for w, s, e in lost] == [("not", "n't")]
    assert check(instr, _pick(instr, ObjectPhrase("lemon"),
                              [AnchorPhrase(ObjectPhrase("bowl"), "in", negated=True)])).ok


def test_a_dropped_ordinal_is_caught():
    instr = "pick the second cup from the left"
    rep = check(instr, _pick(instr, CUP, af=["leftmost"]))  # ordinal turned into the superlative
    assert [w for w, _, _ in rep.lost] == ["second"] and rep.classes == ("rank",)
    assert check(instr, _pick(instr, CUP, af=["leftmost"], ranks=[2])).ok
    # a rank on an anchor ("the second closest cup to the plate")
    instr = "pick the second closest cup to the plate"
    assert not check(instr, _pick(instr, CUP, [AnchorPhrase(ObjectPhrase("plate"), "closest_to")])).ok
    assert check(instr, _pick(instr, CUP, [AnchorPhrase(ObjectPhrase("plate"), "closest_to", rank=2)])).ok


def test_a_dropped_colour_is_counted_per_phrase():
    instr = "put the red cup on the red plate"
    place = PrimitiveQuery("place", ObjectPhrase("cup", RED), (AnchorPhrase(ObjectPhrase("plate"), "on"),),
                           constraints=("support",))
    rep = check(instr, Program(instr, (place,)))
    assert [(w, s) for w, s, _ in rep.lost] == [("red", 23)]
    place = PrimitiveQuery("place", ObjectPhrase("cup", RED), (AnchorPhrase(ObjectPhrase("plate", RED), "on"),),
                           constraints=("support",))
    assert check(instr, Program(instr, (place,))).ok


def test_side_words_are_counted():
    instr = "put the middle mug on the middle plate"
    def place(af_target, af_dest):
        return Program(instr, (PrimitiveQuery("pick", ObjectPhrase("mug"), (), af_target, constraints=("graspable",)),
                               PrimitiveQuery("place", ObjectPhrase(ref="held"),
                                              (AnchorPhrase(ObjectPhrase("plate"), "on"),), af_dest,
                                              constraints=("support",))))
    assert check(instr, place(("middle",), ("middle",))).ok
    assert [(w, s) for w, s, _ in check(instr, place(("middle",), ())).lost] == [("middle", 26)]
    instr = "move the mug to the back left corner of the table"
    p = PrimitiveQuery("place", ObjectPhrase("mug"), (AnchorPhrase(ObjectPhrase("table", region="back_left"), "on"),),
                       constraints=("support",))
    assert check(instr, Program(instr, (p,))).ok
    instr = "pick up the second-to-last cup from the left"
    assert check(instr, _pick(instr, CUP, af=["rightmost"], ranks=[2])).ok


def test_held_ref_re_supplies_the_picked_phrase():
    instr = "pick up the red cup and put the red cup in the bowl"
    pick = PrimitiveQuery("pick", ObjectPhrase("cup", RED), constraints=("graspable",))
    place = PrimitiveQuery("place", ObjectPhrase(ref="held"), (AnchorPhrase(ObjectPhrase("bowl"), "in"),),
                           constraints=("containment",))
    assert check(instr, Program(instr, (pick, place))).ok


def test_a_reported_span_is_accepted():
    instr = "put the cup upside down on the rack"
    place = PrimitiveQuery("place", CUP, (AnchorPhrase(ObjectPhrase("rack"), "on"),), constraints=("support",))
    rep = check(instr, Program(instr, (place,)))
    assert [w for w, _, _ in rep.lost] == ["upside"]
    sp = _span(instr, "upside down")
    from dataclasses import replace
    assert check(instr, Program(instr, (replace(place, unparsed=(sp,)),), None, (sp,))).ok
    # a span on the program only (a word outside any primitive) counts too
    assert check(instr, Program(instr, (place,), None, (sp,))).ok


def test_bad_spans_are_reported():
    instr = "put the cup upside down on the rack"
    place = PrimitiveQuery("place", CUP, (AnchorPhrase(ObjectPhrase("rack"), "on"),), constraints=("support",))
    rep = check(instr, Program(instr, (place,), None, (Span("upside down", 0, 11),)))
    assert not rep.ok and "differs" in rep.bad_spans[0][3]
    rep = check(instr, Program(instr, (place,), None, (Span("x", 30, 99),)))
    assert not rep.ok and "outside" in rep.bad_spans[0][3]
    from dataclasses import replace
    sp = _span(instr, "upside down")
    rep = check(instr, Program(instr, (replace(place, unparsed=(sp,)),)))  # not in the program's union
    assert not rep.ok and "missing from the program's unparsed" in rep.bad_spans[0][3]


@pytest.mark.parametrize("instr", [
    "Could you please carefully pick up the cup for me, thanks!",
    "Hey robot, gently grab the cup now.",
    "I want you to quickly take the cup real quick",
    "Um, can you like, pick up the cup?",
    "Would you be so kind as to fetch the cup",
    "Grab teh cup",
])
def test_fillers_are_not_required(instr):
    assert check(instr, _pick(instr, CUP)).ok, check(instr, _pick(instr, CUP)).describe()


def test_words_are_explained_by_their_constructs():
    cases = [
        ("pick the cup closest to you", _pick("", CUP, af=["frontmost"], cue="robot")),
        ("pick the cup on my left", _pick("", CUP, af=["leftmost"], cue="user")),
        ("grab the crimson mug", _pick("", ObjectPhrase("mug", RED))),
        ("grab the bigger of the two bowls", _pick("", ObjectPhrase("bowl"), af=["largest"])),
        ("take the other cup", _pick("", ObjectPhrase("cup", other=True))),
        ("take any cup except the blue one", _pick("", ObjectPhrase(
            "cup", exclude=(ObjectPhrase(None, (("color", "blue"),)),)))),
        ("pick the bowl from the table center", _pick("", ObjectPhrase("bowl"), [AnchorPhrase(
            ObjectPhrase("table", region="center"), "on")])),
        ("pick the last bowl", _pick("", ObjectPhrase("bowl"), af=["last"])),
        ("pick up the aubergine", _pick("", ObjectPhrase("eggplant"))),
        ("pick up the apples", _pick("", ObjectPhrase("apple"))),
    ]
    for instr, prog in cases:
        if prog is None:
            continue
        rep = check(instr, prog)
        assert rep.ok, (instr, rep.describe())


@pytest.mark.parametrize("instr, good, bad, word", [
    ("take the other cup", ObjectPhrase("cup", other=True), ObjectPhrase("cup"), "other"),
    ("grab all the red blocks", ObjectPhrase("block", RED, count="all"), ObjectPhrase("block", RED), "all"),
    ("grab both mugs", ObjectPhrase("mug", count=2), ObjectPhrase("mug"), "both"),
    ("grab the cup except the red one", ObjectPhrase("cup", exclude=(ObjectPhrase(None, RED),)), ObjectPhrase("cup"),
     "except"),
])
def test_each_phrase_construct_is_required(instr, good, bad, word):
    assert check(instr, _pick(instr, good)).ok
    assert word in [w for w, _, _ in check(instr, _pick(instr, bad)).lost]


@pytest.mark.parametrize("instr, good_af, bad_af, word", [
    ("pick the third closest block", [("frontmost", 3)], [("frontmost", 1)], "third"),
    ("pick the middle bowl", [("middle", 1)], [], "middle"),
    ("pick the last bowl", [("last", 1)], [], "last"),
    ("pick the first bowl", [("first", 1)], [], "first"),
    ("grab the taller of the two bottles", [("tallest", 1)], [], "taller"),
])
def test_each_anchor_free_construct_is_required(instr, good_af, bad_af, word):
    tgt = ObjectPhrase(instr.split()[-1].rstrip("s").replace("bottle", "bottle"))
    def prog(items):
        return _pick(instr, tgt, af=[r for r, _ in items], ranks=[n for _, n in items] if any(
            n != 1 for _, n in items) else [])
    assert check(instr, prog(good_af)).ok, check(instr, prog(good_af)).describe()
    assert word in [w for w, _, _ in check(instr, prog(bad_af)).lost]


def test_region_and_comparative_are_required():
    instr = "pick the bowl from the table center"
    good = _pick(instr, ObjectPhrase("bowl"), [AnchorPhrase(ObjectPhrase("table", region="center"), "on")])
    bad = _pick(instr, ObjectPhrase("bowl"), [AnchorPhrase(ObjectPhrase("table"), "on")])
    assert check(instr, good).ok and [w for w, _, _ in check(instr, bad).lost] == ["center"]
    instr = "pick the bowl that is bigger than the plate"
    good = _pick(instr, ObjectPhrase("bowl"), [AnchorPhrase(ObjectPhrase("plate"), "larger_than")])
    bad = _pick(instr, ObjectPhrase("bowl"), [AnchorPhrase(ObjectPhrase("plate"), "near")])
    assert check(instr, good).ok and {w for w, _, _ in check(instr, bad).lost} == {"bigger", "than"}


def test_drawer_part_and_plural_count():
    instr = "put all the red blocks in the top drawer of the wooden cabinet"
    drawer = ObjectPhrase("drawer", part="top drawer", part_of=ObjectPhrase("cabinet", (("material", "wood"),)))
    pick = PrimitiveQuery("pick", ObjectPhrase("block", RED, count="all"), constraints=("graspable",))
    place = PrimitiveQuery("place", ObjectPhrase(ref="held"), (AnchorPhrase(drawer, "in"),),
                           constraints=("containment",))
    assert check(instr, Program(instr, (pick, place))).ok
    # without the part: "top" and "cabinet" and "wooden" are lost
    place2 = PrimitiveQuery("place", ObjectPhrase(ref="held"), (AnchorPhrase(ObjectPhrase("drawer"), "in"),),
                            constraints=("containment",))
    rep = check(instr, Program(instr, (pick, place2)))
    assert {w for w, _, _ in rep.lost} == {"top", "wooden", "cabinet"}


def test_frame_conflict_supplies_both_cues():
    instr = "pick the cup from my left, from the robot's view"
    p = PrimitiveQuery("pick", CUP, (), ("leftmost",), "unspecified", ("graspable",), frame_conflict=("user", "robot"))
    assert check(instr, Program(instr, (p,))).ok
    assert [w for w, _, _ in check(instr, _pick(instr, CUP, af=["leftmost"], cue="user")).lost] == ["robot"]


def test_error_programs_need_no_words_and_json_input_works():
    assert check("the cup", Program("the cup", (), "no action verb found")).ok
    instr = "pick the cup"
    assert check(instr, _pick(instr, CUP).to_json()).ok
    mug = PrimitiveQuery("pick", ObjectPhrase("mug"), constraints=("graspable",))
    assert not check(instr, Program(instr, (mug,))).ok


@pytest.mark.parametrize("instr, prog", [
    ("pik up the red cupp", _pick("", ObjectPhrase("cup", RED))),
    ("pick the yelow block", _pick("", ObjectPhrase("block", (("color", "yellow"),)))),
    ("grab the leftmost mugg", _pick("", ObjectPhrase("mug"), af=["leftmost"])),
])
def test_misspellings_of_supplied_words_are_explained(instr, prog):
    assert check(instr, prog).ok


@pytest.mark.parametrize("instr, prog", [
    ("could u grab the cup pls thx", _pick("", CUP)),
    ("you should pick the cup", _pick("", CUP)),
    ("the robot should pick up the cup", _pick("", CUP)),
    ("the cup, you pick it up", _pick("", CUP)),
    ("grab the cup that isnt red", _pick("", ObjectPhrase("cup", exclude=(ObjectPhrase(None, RED),)))),
    ("grab the cup, but not the red one", _pick("", ObjectPhrase("cup", exclude=(ObjectPhrase(None, RED),)))),
    ("take the block which is not red color", _pick("", ObjectPhrase("block", exclude=(ObjectPhrase(None, RED),)))),
])
def test_chat_spellings_and_subjects(instr, prog):
    assert check(instr, prog).ok, check(instr, prog).describe()


def test_the_addressee_is_content_when_it_states_a_cue_or_the_held_object():
    instr = "pick the cup closest to you"
    assert [w for w, _, _ in check(instr, _pick(instr, CUP, af=["frontmost"])).lost] == ["you"]
    instr = "put the one you are holding on the plate"
    place = PrimitiveQuery("place", ObjectPhrase("object"), (AnchorPhrase(ObjectPhrase("plate"), "on"),),
                           constraints=("support",))
    assert {w for w, _, _ in check(instr, Program(instr, (place,))).lost} == {"you", "holding"}


def test_but_not_is_one_negation_and_both_needs_a_count():
    instr = "grab the cup, but not the one on the plate"
    assert [w for w, _, _ in check(instr, _pick(instr, CUP, [AnchorPhrase(ObjectPhrase("plate"), "on")])).lost] \
        == ["not"]
    instr = "place both moka pots on the stove"
    place = PrimitiveQuery("place", ObjectPhrase("moka pot"), (AnchorPhrase(ObjectPhrase("stove"), "on"),),
                           constraints=("support",))
    assert [w for w, _, _ in check(instr, Program(instr, (place,))).lost] == ["both"]


def test_a_misspelling_is_not_a_different_short_word():
    instr = "pick the cap"
    assert not check(instr, _pick(instr, CUP)).ok


def test_bad_input_names_the_field():
    from refguard.errors import QueryError
    with pytest.raises(QueryError, match="instruction"):
        check(None, _pick("", CUP))  # type: ignore[arg-type]
    with pytest.raises(QueryError, match="program"):
        check("pick the cup", ["not", "a", "program"])  # type: ignore[arg-type]
    with pytest.raises(QueryError, match=r"primitives\[0\]\.action"):
        check("pick the cup", {"primitives": [{"action": "push", "target": {"category": "cup"}}]})


def test_content_words_offsets():
    instr = "Could you grab the robot's Yellow-White mug?"
    words = content_words(instr)
    assert [w for w, _, _ in words] == ["grab", "robot", "yellow", "white", "mug"]
    assert all(instr[s:e].lower() == w for w, s, e in words)


# ---- every corpus the project has ---------------------------------------------------------

#: Corpus files the tests never parse: ``heldout9.jsonl`` and ``heldout10.jsonl`` are the untouched splits
#: (session 6, each read only by its two authors, scored by the lead); ``heldout2.jsonl`` (tuned on from
#: session 4), ``heldout3.jsonl``, ``heldout4.jsonl``, ``heldout5.jsonl`` (tuned on from session 5),
#: ``heldout6.jsonl``, ``heldout7.jsonl`` and ``heldout8.jsonl`` (tuned on from session 6) are not yet clean.
#: ``heldout.jsonl`` has been tuned on since session 4, so it is checked like dev and test.
_NOT_PARSED = ("heldout2.jsonl", "heldout3.jsonl", "heldout4.jsonl", "heldout5.jsonl", "heldout6.jsonl",
               "heldout7.jsonl", "heldout8.jsonl", "heldout9.jsonl", "heldout10.jsonl")


def _corpora():
    out = {}
    text = resources.files("refguard").joinpath("data", "parse_eval.jsonl").read_text(encoding="utf-8")
    out["parse_eval"] = [(r["id"], r["instruction"]) for r in map(json.loads, text.splitlines()) if r]
    corpus_dir = resources.files("refguard").joinpath("data", "corpus")
    if corpus_dir.is_dir():
        for f in sorted(corpus_dir.iterdir(), key=lambda x: x.name):
            if f.name.endswith(".jsonl") and f.name not in _NOT_PARSED:
                rows = [json.loads(l) for l in f.read_text(encoding="utf-8").splitlines() if l.strip()]
                out["corpus/" + f.name] = [(str(r.get("id", i)), r["instruction"]) for i, r in enumerate(rows)
                                           if isinstance(r.get("instruction"), str)]
    for f in sorted((ROOT / "tests" / "golden" / "parse").glob("*.jsonl")):
        rows = [json.loads(l) for l in f.read_text(encoding="utf-8").splitlines() if l.strip()]
        out["golden/" + f.name] = [(r["id"], r["program"]["instruction"]) for r in rows]
    out["templates"] = _template_instructions()
    return out


def _template_instructions():
    """Every relation / cue / action shape the instruction templates render."""
    from refguard.eval.episodes import Phrase, Step
    from refguard.eval.templates import PICK_WORDS, PLACE_WORDS, clause, instruction
    rows = []
    for cue in ("unspecified", "robot", "user", "camera"):
        for rel in PICK_WORDS:
            if rel == "between":  # no generator family renders it (two clauses would repeat the word)
                continue
            rows.append(instruction([Step("pick", Phrase("apple", "green"), (clause(rel, "cup", "red"),), cue),
                                     Step("place", Phrase(None, held=True), (clause("in", "bowl"),), cue)]))
        for rel in PLACE_WORDS:
            rows.append(instruction([Step("place", Phrase("lemon"), (clause(rel, "bowl", "blue"),
                                                                     clause("near", "mug", relates=0)), cue)]))
    return [(f"tpl-{i}", t) for i, t in enumerate(rows)]


def _template_programs():
    """(instruction, gold program) for every template shape (the gold program is the
    generator's own, so it represents every word)."""
    from refguard.eval.episodes import Phrase, Step
    from refguard.eval.templates import PICK_WORDS, PLACE_WORDS, clause, instruction, program
    out = []
    for cue in ("unspecified", "robot", "user", "camera"):
        for rel in PICK_WORDS:
            if rel == "between":
                continue
            steps = [Step("pick", Phrase("apple", "green"), (clause(rel, "cup", "red"),), cue),
                     Step("place", Phrase(None, held=True), (clause("in", "bowl"),), cue)]
            out.append((instruction(steps), program(steps, instruction(steps))))
        for rel in PLACE_WORDS:
            steps = [Step("place", Phrase("lemon"), (clause(rel, "bowl", "blue"), clause("near", "mug", relates=0)),
                          cue)]
            out.append((instruction(steps), program(steps, instruction(steps))))
    return out


_SWAP = {"left_of": "right_of", "right_of": "left_of", "in_front_of": "behind", "behind": "in_front_of"}


def _mutations(prog: Program):
    """Programs that each drop or change one thing the instruction says."""
    from dataclasses import replace
    for i, p in enumerate(prog.primitives):
        def put(q, i=i):
            return replace(prog, primitives=prog.primitives[:i] + (q,) + prog.primitives[i + 1:])
        if p.target.attributes:
            yield "target colour", put(replace(p, target=replace(p.target, attributes=())))
        for k, a in enumerate(p.anchors):
            anchors = list(p.anchors)
            if a.phrase.attributes:
                anchors[k] = replace(a, phrase=replace(a.phrase, attributes=()))
                yield f"anchor {k} colour", put(replace(p, anchors=tuple(anchors)))
            if a.relation in _SWAP:
                anchors = list(p.anchors)
                anchors[k] = replace(a, relation=_SWAP[a.relation])
                yield f"anchor {k} relation", put(replace(p, anchors=tuple(anchors)))
            if k > 0 and a.relates == "target" or (k == len(p.anchors) - 1 and k > 0):
                yield f"anchor {k} dropped", put(replace(p, anchors=p.anchors[:k]))
        if p.frame_cue != "unspecified":
            yield "frame cue", replace(prog, primitives=tuple(replace(q, frame_cue="unspecified")
                                                              for q in prog.primitives))


def test_gold_template_programs_lose_nothing_and_every_mutation_is_caught():
    n_mut = 0
    for instr, prog in _template_programs():
        rep = check(instr, prog)
        assert rep.ok, (instr, rep.describe())
        for what, bad in _mutations(prog):
            n_mut += 1
            assert not check(instr, bad).ok, f"{what} dropped from {instr!r} was not caught"
    assert n_mut > 100


#: Instructions the offline parser loses a word on (measured at the commit that wrote this
#: list), by corpus and id. Strict: an id that starts passing must be removed, a new one
#: fails the test. Empty since session 3 (dev, old test and parse_eval lose no word).
KNOWN_LOST: dict[str, frozenset[str]] = {}


@pytest.mark.parametrize("name", sorted(_corpora()))
def test_no_word_is_lost_on_any_corpus(name):
    rows = _corpora()[name]
    res = check_corpus((i, t, parse(t, guard=False)) for i, t in rows)
    known = KNOWN_LOST.get(name, frozenset())
    failing = {i for i, _ in res.failures}
    unexpected = {i: r.describe() for i, r in res.failures if i not in known}
    assert not unexpected, f"{len(unexpected)} of {res.n} instructions lose words: " + json.dumps(unexpected)[:3000]
    fixed = known - failing
    assert not fixed, f"now passing, remove from KNOWN_LOST[{name!r}]: {sorted(fixed)}"


def test_property_random_compositions_lose_no_word():
    """Property (seeded): instructions composed at random from the constructs of issue 9
    (verbs, ordinals and superlatives, colours, multi-word names, relations incl. negated
    and comparative ones, cues, exclusions, a place clause) lose no content word with the
    offline parser: each is represented or reported."""
    import random
    rng = random.Random(20261214)
    verbs = ["pick up", "grab", "take", "lift", "fetch", "get"]
    nouns = ["cup", "bowl", "mug", "block", "apple", "plate", "bottle", "moka pot", "cream cheese box",
             "alphabet soup", "bbq sauce"]
    colours = ["", "red ", "blue ", "green ", "yellow ", "black "]
    ords = ["", "", "second ", "third ", "last ", "first ", "middle ", "leftmost ", "biggest ", "smaller "]
    rels = ["", "", " next to the {c}{n}", " near the {c}{n}", " left of the {c}{n}", " behind the {c}{n}",
            " closest to the {c}{n}", " that is not in the {c}{n}", " on the {c}{n}", " in front of the {c}{n}",
            " bigger than the {c}{n}"]
    cues = ["", "", " from my view", " from the robot's perspective", " from the camera view", " on my left",
            " on your right"]
    negs = ["", "", "", ", not the {k}one", ", except the {k}one"]
    places = ["", "", " and put it in the {c}{n}", " and place it on the {c}{n}",
              " and set it to the left of the {c}{n}"]
    bad = {}
    for _ in range(300):
        def f(s):
            return s.format(c=rng.choice(colours), n=rng.choice(nouns), k=rng.choice(colours[1:]))
        t = (f"{rng.choice(verbs)} the {rng.choice(ords)}{rng.choice(colours)}{rng.choice(nouns)}"
             + f(rng.choice(rels)) + rng.choice(cues) + f(rng.choice(negs)) + f(rng.choice(places)))
        rep = check(t, parse(t, guard=False))
        if not rep.ok:
            bad[t] = rep.describe()
    assert not bad, json.dumps(bad, indent=1)[:3000]


def test_report_lost_adds_the_lost_words_as_spans():
    from refguard.language.coverage import report_lost
    instr = "take the cup, not the red one"
    prog = _pick(instr, ObjectPhrase("cup", RED))
    out = report_lost(prog)
    assert [s.to_json() for s in out.unparsed] == [{"text": "not", "start": 14, "end": 17}]
    assert out.primitives[0].unparsed == out.unparsed and check(instr, out).ok
    ok = _pick(instr, ObjectPhrase("cup", exclude=(ObjectPhrase(None, RED),)))
    assert report_lost(ok) is ok


def test_parse_guard_reports_a_word_the_parser_dropped(monkeypatch):
    """language.parse runs the checker over the parser's program: a dropped word becomes an
    unparsed span on the primitive (so it cannot execute); guard=False gives the raw program."""
    import refguard.language as L
    from refguard.language.query import ObjectPhrase, PrimitiveQuery, Program

    text = "pick the red cup"
    dropped = Program(text, (PrimitiveQuery("pick", ObjectPhrase("cup"), constraints=("graspable",)),))
    monkeypatch.setattr(L, "parse_offline", lambda _t: dropped)
    raw = L.parse(text, guard=False)
    assert raw.unparsed == () and raw.primitives[0].unparsed == ()
    got = L.parse(text)
    assert [u.text for u in got.primitives[0].unparsed] == ["red"]
    assert [(u.start, u.end) for u in got.unparsed] == [(9, 12)]
    # a program that loses nothing comes back unchanged
    monkeypatch.undo()
    assert L.parse("pick the red cup") == L.parse("pick the red cup", guard=False)


# ---- session 4 (PB): words the structure fixes explain ------------------------------------

def test_a_misspelt_plural_is_near_its_singular():
    instr = "take both cupps"
    assert check(instr, _pick(instr, ObjectPhrase("cup", count=2))).ok
    assert not check(instr, _pick(instr, ObjectPhrase("bowl", count=2))).ok


def test_chat_two_as_to_and_a_count_two():
    place = PrimitiveQuery("place", CUP, (AnchorPhrase(ObjectPhrase("sink"), "in"),), (), "unspecified",
                           ("containment",))
    instr = "cup 2 sink"
    assert check(instr, Program(instr, (place,), None)).ok
    instr = "the 2 cups"
    assert not check(instr, _pick(instr, ObjectPhrase("cup", count="all"))).ok  # the count is lost


def test_discourse_instead_and_request_frames_are_not_content():
    for instr in ("instead, take the cup", "would you be able to take the cup",
                  "what I want is the cup", "Step 2: take the cup."):
        assert check(instr, _pick(instr, CUP)).ok, instr
    instr = "take the cup instead of the mug"
    assert not check(instr, _pick(instr, CUP)).ok  # "instead of" excludes: the mug must be carried


@pytest.mark.parametrize("instr", ["put the cup on the near side of the table", "put the cup on the other side of the bowl",
                                   "put the cup a little to the left of the plate", "put the cup on the work surface",
                                   "using your left and right, take the left cup",
                                   "from your view, not mine, take the left cup", "put the cup directly behind the bowl",
                                   "grab the mug and the plate and put both in the sink"])
def test_structure_words_the_parser_represents_are_explained(instr):
    rep = check(instr, parse(instr, guard=False))
    assert rep.ok, rep.describe()


def test_a_little_is_still_a_size_before_a_noun():
    instr = "take the little cup"
    assert not check(instr, _pick(instr, CUP)).ok

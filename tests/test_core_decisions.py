"""Decisions for the language constructs (issue 9, G3): unparsed words, nothing fits,
plural counts and expansion, ``{"ref": "destination"}``, ``other``, frame conflicts, the
question's frame words, many-candidate questions and the replies applied to them."""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from refguard.clarify import Rejected, apply_answer
from refguard.grounding import GroundingConfig, ground_primitive, ground_program
from refguard.language import parse_reply
from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program, Span
from refguard.policy import REASONS

import strategies as S

N_EXAMPLES = int(os.environ.get("REFGUARD_PROP_EXAMPLES", "60"))
PROPS = settings(max_examples=N_EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
DEFERRING = ("refguard", "hard-af")

CUP = (0.08, 0.08, 0.10)
BOWL = (0.15, 0.15, 0.07)
BLOCK = (0.04, 0.04, 0.04)
PLATE = (0.22, 0.22, 0.02)


def o(oid, cat, x, y, size=CUP, **kw):
    return S.object_dict(oid, cat, (x, y, size[2] / 2), size, **kw)


def scene(*objs, camera=True, user=False, held=None):
    kw = {}
    if camera:
        kw["cameras"] = {"external": S.facing_camera()}
    if user:
        kw["user"] = {"position": [1.3, 0.0, 0.4], "yaw": 3.14159}
    return S.parse(S.scene_dict(list(objs), held=held, **kw))


def pick(cat, attrs=(), **kw):
    return PrimitiveQuery("pick", ObjectPhrase(cat, tuple(attrs), **{k: v for k, v in kw.items()
                                                                      if k in ("count", "other")}),
                          constraints=("graspable",), **{k: v for k, v in kw.items() if k not in ("count", "other")})


def place_held(cat, relation="in", **kw):
    return PrimitiveQuery("place", ObjectPhrase(ref="held"), (AnchorPhrase(ObjectPhrase(cat), relation),), **kw)


def red_blue_cups():
    return scene(o("cup_1", "cup", 0.45, 0.12, attributes={"color": "red"}),
                 o("cup_2", "cup", 0.45, -0.12, attributes={"color": "blue"}))


# ---------------------------------------------------------------------------- unparsed words
def test_unparsed_words_is_a_reason_code():
    assert "unparsed-words" in REASONS


@st.composite
def programs_with_unparsed(draw):
    """A scene, a program of 1-3 primitives about it, and random unparsed spans on some
    primitives (at least one)."""
    sd = draw(S.scene_dicts())
    prims = [draw(S.queries(sd)) for _ in range(draw(st.integers(1, 3)))]
    marked = draw(st.sets(st.integers(0, len(prims) - 1), min_size=1))
    out = []
    for k, q in enumerate(prims):
        if k in marked:
            n = draw(st.integers(1, 2))
            spans = []
            for _ in range(n):
                start = draw(st.integers(0, 40))
                text = draw(st.sampled_from(["upside down", "halfway", "corner", "wobbly", "gently-ish", "zorp"]))
                spans.append(Span(text, start, start + len(text)))
            q = PrimitiveQuery(q.action, q.target, q.anchors, q.anchor_free, q.frame_cue, q.constraints,
                               q.anchor_free_rank, tuple(spans), q.frame_conflict)
        out.append(q)
    return sd, out


@PROPS
@given(programs_with_unparsed(), st.sampled_from(DEFERRING))
def test_unparsed_words_never_execute(sp, strategy):
    """Under every strategy with a defer interface, a primitive that carries unparsed words
    is never executed, alone or inside a program; it clarifies with a question quoting them."""
    sd, prims = sp
    sc = S.parse(sd)
    cfg = GroundingConfig(strategy=strategy)
    for q in prims:
        if q.unparsed:
            c = ground_primitive(sc, q, config=cfg)
            assert c.decision != "execute"
            if c.reason == "unparsed-words":
                assert c.decision == "clarify" and c.question and f"'{q.unparsed[0].text}'" in c.question
    res = ground_program(sc, Program("x" * 60, tuple(prims)), config=cfg)
    for c in res.primitives:
        if c.query is not None and c.query.unparsed:
            assert not c.executed, c.to_json()


def test_unparsed_question_offers_the_candidates():
    sc = red_blue_cups()
    ins = "pick the cup upside down"
    q = pick("cup", unparsed=(Span("upside down", 13, 24),))
    c = ground_program(sc, Program(ins, (q,))).primitives[0]
    assert (c.decision, c.reason) == ("clarify", "unparsed-words")
    assert c.question == ("I did not understand 'upside down'. Which cup do you mean: the red cup (cup_1) or "
                          "the blue cup (cup_2)?")
    assert [x.value for x in c.options] == ["cup_1", "cup_2"]
    # the answer settles the words: the chosen cup executes
    c2 = ground_primitive(sc, apply_answer(c, parse_reply("the blue one", n_options=2), sc))
    assert (c2.decision, c2.target) == ("execute", "cup_2")


def test_unparsed_question_with_one_candidate_quotes_the_phrase():
    sc = scene(o("cup_1", "cup", 0.45, 0.12, attributes={"color": "red"}), o("bowl_1", "bowl", 0.45, -0.12, BOWL))
    ins = "pick the cup upside down"
    c = ground_program(sc, Program(ins, (pick("cup", unparsed=(Span("upside down", 13, 24),)),))).primitives[0]
    assert c.question == "I did not understand 'upside down' in 'the cup upside down'; do you mean the red cup (cup_1)?"
    c2 = ground_primitive(sc, apply_answer(c, parse_reply("yes", n_options=1), sc))
    assert (c2.decision, c2.target) == ("execute", "cup_1")


def test_early_commit_executes_despite_unparsed_words():
    """The control has no defer interface (paper): it executes its top-1 row."""
    c = ground_primitive(red_blue_cups(), pick("cup", unparsed=(Span("upside down", 13, 24),)),
                         config=GroundingConfig(strategy="early-commit"))
    assert c.decision == "execute"


# ---------------------------------------------------------------------------- nothing fits
def test_nothing_fits_names_the_nearest_fit():
    sc = scene(o("bowl_1", "bowl", 0.45, 0.12, BOWL, attributes={"color": "blue"}), o("cup_1", "cup", 0.45, -0.12))
    c = ground_primitive(sc, pick("bowl", (("color", "black"),)))
    assert (c.decision, c.reason) == ("clarify", "missing-target"), c.to_json()
    assert c.question.startswith("I see no black bowl; do you mean the blue bowl")
    assert [x.value for x in c.options] == ["bowl_1"] and c.options[0].relax
    c2 = ground_primitive(sc, apply_answer(c, parse_reply("yes", n_options=1), sc))
    assert (c2.decision, c2.target) == ("execute", "bowl_1")
    with pytest.raises(Rejected):
        apply_answer(c, parse_reply("no", n_options=1), sc)


def test_nothing_of_the_category_still_aborts():
    sc = scene(o("cup_1", "cup", 0.45, 0.1), o("plate_1", "plate", 0.4, -0.2, PLATE))
    c = ground_primitive(sc, pick("banana"))
    assert (c.decision, c.reason) == ("abort", "missing-target")


def test_missing_anchor_names_its_nearest_fit():
    sc = scene(o("cup_1", "cup", 0.45, 0.1), o("bowl_1", "bowl", 0.45, -0.1, BOWL, attributes={"color": "blue"}))
    q = PrimitiveQuery("pick", ObjectPhrase("cup"), (AnchorPhrase(ObjectPhrase("bowl", (("color", "red"),)), "near"),),
                       constraints=("graspable",))
    c = ground_primitive(sc, q)
    assert (c.decision, c.reason) == ("clarify", "missing-anchor"), c.to_json()
    assert "I see no red bowl; do you mean the blue bowl" in c.question


# ---------------------------------------------------------------------------- plurals
def _blocks(n_red: int, n_blue: int = 2):
    objs = [o(f"red_{i}", "block", 0.30 + 0.08 * i, 0.15, BLOCK, attributes={"color": "red"}) for i in range(n_red)]
    objs += [o(f"blue_{i}", "block", 0.30 + 0.08 * i, -0.15, BLOCK, attributes={"color": "blue"})
             for i in range(n_blue)]
    return scene(*objs, o("bowl_1", "bowl", 0.55, 0.0, BOWL))


def test_plural_count_match_expands_into_pairs_nearest_first():
    sc = _blocks(2)
    prog = Program("put both red blocks in the bowl",
                   (pick("block", (("color", "red"),), count=2), place_held("bowl")))
    res = ground_program(sc, prog)
    got = [(c.action, c.decision, c.target, c.referent) for c in res.primitives]
    assert got == [("pick", "execute", "red_0", "red_0"), ("place", "execute", "red_0", "bowl_1"),
                   ("pick", "execute", "red_1", "red_1"), ("place", "execute", "red_1", "bowl_1")]
    assert res.primitives[0].plural == ("red_0", "red_1")


def test_plural_all_on_a_place_target():
    sc = _blocks(3)
    q = PrimitiveQuery("place", ObjectPhrase("block", (("color", "red"),), count="all"),
                       (AnchorPhrase(ObjectPhrase("bowl"), "in"),), constraints=("containment",))
    res = ground_program(sc, Program("put all the red blocks in the bowl", (q,)))
    picks = [c.target for c in res.primitives if c.action == "pick"]
    assert picks == ["red_0", "red_1", "red_2"] and all(c.executed for c in res.primitives)
    assert len(res.primitives) == 6


def test_plural_count_mismatch_clarifies():
    sc = _blocks(3)
    c = ground_program(sc, Program("pick two red blocks", (pick("block", (("color", "red"),), count=2),))).primitives[0]
    assert (c.decision, c.reason) == ("clarify", "target-ambiguous")
    assert c.question.startswith("I see three red blocks; you said two. Which two")
    sc1 = _blocks(1)
    c = ground_primitive(sc1, pick("block", (("color", "red"),), count=2))
    assert c.decision == "clarify" and c.question.startswith("I see only one red block; you said two")
    # the user names one: it is picked (singular from then on)
    c2 = ground_primitive(sc1, apply_answer(c, parse_reply("yes", n_options=1), sc1))
    assert (c2.decision, c2.target) == ("execute", "red_0")


# ---------------------------------------------------------------------------- references
def test_destination_ref_is_the_previous_place_destination():
    sc = scene(o("mug_1", "mug", 0.45, 0.2), o("plate_1", "plate", 0.5, 0.0, PLATE),
               o("plate_2", "plate", 0.3, 0.3, PLATE), o("pudding_1", "pudding", 0.4, -0.25, (0.06, 0.06, 0.05)))
    second = PrimitiveQuery("place", ObjectPhrase("pudding"),
                            (AnchorPhrase(ObjectPhrase(ref="destination"), "right_of"),), frame_cue="robot")
    prog = Program("put the mug on the front plate and the pudding to its right", (
        PrimitiveQuery("place", ObjectPhrase("mug"), (AnchorPhrase(ObjectPhrase("plate"), "on"),),
                       restrict_referents=frozenset({"plate_1"})), second))
    res = ground_program(sc, prog)
    assert [(c.decision, c.referent) for c in res.primitives] == [("execute", "plate_1"), ("execute", "plate_1")]
    # alone there is no previous destination
    c = ground_primitive(sc, second)
    assert (c.decision, c.reason) == ("abort", "missing-anchor")


def test_other_excludes_the_earlier_referent():
    sc = scene(o("cup_1", "cup", 0.45, 0.12), o("cup_2", "cup", 0.45, -0.12), o("plate_1", "plate", 0.6, 0.0, PLATE))
    prog = Program("pick the cup, put it on the plate, then pick the other cup", (
        PrimitiveQuery("pick", ObjectPhrase("cup"), constraints=("graspable",), restrict_referents=frozenset({"cup_1"})),
        place_held("plate", "on"), pick("cup", other=True)))
    res = ground_program(sc, prog)
    assert [c.target for c in res.primitives] == ["cup_1", "cup_1", "cup_2"]
    assert all(c.executed for c in res.primitives)


# ---------------------------------------------------------------------------- frames in questions
def test_frame_conflict_asks_which_view_and_the_answer_settles_it():
    sc = scene(o("cup_1", "cup", 0.45, 0.16), o("bowl_1", "bowl", 0.45, 0.0, BOWL), o("cup_2", "cup", 0.45, -0.16),
               user=True)
    q = PrimitiveQuery("pick", ObjectPhrase("cup"), (AnchorPhrase(ObjectPhrase("bowl"), "left_of"),),
                       constraints=("graspable",), frame_conflict=("user", "robot"))
    c = ground_primitive(sc, q)
    assert (c.decision, c.reason) == ("clarify", "frame-ambiguous")
    assert "from your view" in c.question and "from the robot's view" in c.question
    c2 = ground_primitive(sc, apply_answer(c, parse_reply("the robot's", n_options=len(c.options)), sc))
    assert (c2.decision, c2.target) == ("execute", "cup_1")


@pytest.mark.parametrize("cue,words", [("camera", "(from the camera's view)"), ("robot", "(from the robot's view)"),
                                       ("unspecified", "(from the robot's view)")])
def test_question_frame_words_follow_the_cue(cue, words):
    sc = scene(o("cup_1", "cup", 0.45, 0.16), o("cup_2", "cup", 0.45, -0.16))
    c = ground_primitive(sc, pick("cup", frame_cue=cue))
    assert c.decision == "clarify" and words in c.question, c.question
    if cue == "camera":  # the camera faces the robot: its left is the robot's right
        assert c.question.startswith("Which cup do you mean: the one on the right")
        c2 = ground_primitive(sc, apply_answer(c, parse_reply("the one on the left"), sc))
        assert (c2.decision, c2.target) == ("execute", "cup_2")


# ---------------------------------------------------------------------------- many candidates
def test_many_candidates_question_picks_colour_when_colours_split():
    colours = ("red", "blue", "yellow", "red", "blue")
    sc = scene(*[o(f"block_{i}", "block", 0.45, 0.24 - 0.12 * i, BLOCK, attributes={"color": c})
                 for i, c in enumerate(colours)])
    c = ground_primitive(sc, pick("block"))
    assert c.decision == "clarify"
    assert c.question == "There are five blocks. Which colour: red, blue, or yellow?"
    q2 = apply_answer(c, parse_reply("the yellow one", n_options=len(c.options)), sc)
    assert ground_primitive(sc, q2).target == "block_2"
    q3 = apply_answer(c, parse_reply("the third one", n_options=len(c.options)), sc)
    assert ground_primitive(sc, q3).target == "block_2"


def test_many_candidates_without_colours_asks_by_rank():
    sc = scene(*[o(f"cup_{i}", "cup", 0.45, 0.30 - 0.15 * i) for i in range(5)])
    c = ground_primitive(sc, pick("cup", frame_cue="robot"))
    assert c.question == ("There are five cups. Which one (from the robot's view): the leftmost, the second from "
                          "the left, the third from the left, the fourth from the left, or the rightmost?")
    assert ground_primitive(sc, apply_answer(c, parse_reply("the second one", n_options=5), sc)).target == "cup_1"
    assert ground_primitive(sc, apply_answer(c, parse_reply("the one on the left", n_options=5), sc)).target == "cup_0"
    # "not that one": every option but the first proposed stays
    c4 = ground_primitive(sc, apply_answer(c, parse_reply("not that one", n_options=5), sc))
    assert c4.decision == "clarify" and "cup_0" not in dict(c4.belief)


def test_words_outside_every_primitive_block_the_first_motion():
    sc = red_blue_cups()
    ins = "pick the red cup and then wiggle"
    prog = Program(ins, (pick("cup", (("color", "red"),)),), unparsed=(Span("wiggle", 26, 32),))
    c = ground_program(sc, prog).primitives[0]
    assert (c.decision, c.reason) == ("clarify", "unparsed-words") and "'wiggle'" in c.question


def test_plural_filled_only_by_look_alikes_asks_first():
    sc = scene(o("mug_1", "mug", 0.45, 0.12), o("mug_2", "mug", 0.45, -0.12), o("bowl_1", "bowl", 0.6, 0.0, BOWL))
    c = ground_primitive(sc, pick("cup", count=2))
    assert c.decision == "clarify" and c.reason == "missing-target", c.to_json()


def test_plural_mismatch_answered_by_excluding_one():
    """"I see three red blocks; you said two. Which two?" -- "not the middle one": the
    other two are picked and placed, one pair each."""
    sc = _blocks(3)
    prog = Program("put two red blocks in the bowl", (pick("block", (("color", "red"),), count=2), place_held("bowl")))
    replies = iter(["not the middle one"])

    def hook(c, cur, ctx):
        r = next(replies, None)
        return None if r is None else apply_answer(c, parse_reply(r, n_options=len(c.options)), cur)

    res = ground_program(sc, prog, on_clarify=hook)
    assert [(c.action, c.target) for c in res.primitives] == [("pick", "red_0"), ("place", "red_0"),
                                                              ("pick", "red_2"), ("place", "red_2")]
    assert all(c.executed for c in res.primitives)

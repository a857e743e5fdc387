"""Clarification replies -> Answer objects (paper Section II-E)."""

from __future__ import annotations

import random

import pytest

from refguard.errors import ConfigError
from refguard.language import (AnchorFreeAnswer, AnchorPhrase, AttributeAnswer, FrameAnswer, ObjectPhrase,
                               OptionAnswer, RejectAnswer, RelationAnswer, UnclearAnswer, parse_reply)
from refguard.language.query import ExcludeAnswer


@pytest.mark.parametrize("text, relation, frame", [
    ("the left one", "leftmost", "unspecified"), ("left", "leftmost", "unspecified"),
    ("The one on the left.", "leftmost", "unspecified"), ("the rightmost", "rightmost", "unspecified"),
    ("the one on my left", "leftmost", "user"), ("the one on your right", "rightmost", "robot"),
    ("the left one from the camera view", "leftmost", "camera"), ("the middle one", "middle", "unspecified"),
    ("the one in the center", "center", "unspecified"), ("the front one", "frontmost", "unspecified"),
    ("the one at the back", "backmost", "unspecified"), ("the one closest to me", "frontmost", "user"),
    ("the nearest one", "frontmost", "unspecified"), ("no, the left one", "leftmost", "unspecified"),
    ("the first one from the left", "leftmost", "unspecified"),
    ("the last one from the left", "rightmost", "unspecified"),
])
def test_anchor_free_answers(text, relation, frame):
    assert parse_reply(text) == AnchorFreeAnswer(relation, frame_cue=frame)


@pytest.mark.parametrize("text, category, relation, frame", [
    ("the one near the plate", "plate", "near", "unspecified"),
    ("the one next to the bowl", "bowl", "next_to", "unspecified"),
    ("the one behind the box", "box", "behind", "unspecified"),
    ("the one in the bowl", "bowl", "in", "unspecified"),
    ("the one on the plate", "plate", "on", "unspecified"),
    ("the one to the left of the mug from my view", "mug", "left_of", "user"),
    ("next to the kettle", "kettle", "next_to", "unspecified"),
    ("the cup near the plate, from my point of view", "plate", "near", "user"),
])
def test_relation_answers(text, category, relation, frame):
    assert parse_reply(text) == RelationAnswer(AnchorPhrase(ObjectPhrase(category), relation, "target"),
                                               frame_cue=frame)


def test_relation_answer_keeps_anchor_attributes():
    a = parse_reply("the one near the red plate")
    assert isinstance(a, RelationAnswer) and a.anchor.phrase.attr("color") == "red"


@pytest.mark.parametrize("text, key, value", [
    ("the red one", "color", "red"), ("red", "color", "red"), ("the grey one", "color", "gray"),
    ("the small one", "size", "small"), ("the big one", "size", "large"), ("the wooden one", "material", "wood"),
    ("the big red one", "color", "red"), ("the mug", "category", "mug"), ("the blue mug", "color", "blue"),
    ("I mean the red one", "color", "red"), ("I was referring to the mug", "category", "mug"),
])
def test_attribute_answers(text, key, value):
    assert parse_reply(text) == AttributeAnswer(key, value)


@pytest.mark.parametrize("text, frame", [
    ("from my view", "user"), ("from my point of view", "user"), ("mine", "user"), ("my view", "user"),
    ("from where I'm standing", "user"), ("from the robot's perspective", "robot"), ("yours", "robot"),
    ("your side", "robot"), ("the camera's", "camera"), ("from the camera view", "camera"), ("the camera", "camera"),
])
def test_frame_answers(text, frame):
    assert parse_reply(text) == FrameAnswer(frame)


@pytest.mark.parametrize("text, index", [
    ("the first one", 0), ("first", 0), ("the second one", 1), ("the 2nd", 1), ("2", 1), ("number 1", 0),
    ("option two", 1), ("the former", 0), ("the third one", 2),
])
def test_option_answers(text, index):
    assert parse_reply(text, n_options=3) == OptionAnswer(index)


def test_last_needs_the_option_count():
    assert parse_reply("the last one", n_options=3) == OptionAnswer(2)
    assert parse_reply("the latter", n_options=2) == OptionAnswer(1)
    assert parse_reply("the latter") == OptionAnswer(1)
    a = parse_reply("the last one")
    assert isinstance(a, UnclearAnswer) and "number of options" in a.reason


def test_out_of_range_option_is_unclear():
    a = parse_reply("the third one", n_options=2)
    assert isinstance(a, UnclearAnswer) and "out of range" in a.reason


@pytest.mark.parametrize("text", ["neither", "None of them.", "never mind", "cancel", "no", "stop", "forget it",
                                  "neither of them", "nope", "abort"])
def test_reject_answers(text):
    assert parse_reply(text) == RejectAnswer()


@pytest.mark.parametrize("text", ["", "   ", "asdf", "yes", "either is fine", "any of them",
                                  "the one between the cup and the plate", "the cup upside down",
                                  "not not the red one"])
def test_unclear_answers(text):
    a = parse_reply(text)
    assert isinstance(a, UnclearAnswer) and a.reason


def test_bad_n_options_is_a_config_error():
    for bad in (0, -1, 1.5, True, "2"):
        with pytest.raises(ConfigError, match="n_options"):
            parse_reply("the first one", n_options=bad)  # type: ignore[arg-type]


def test_non_string_reply_is_unclear():
    assert isinstance(parse_reply(None), UnclearAnswer)  # type: ignore[arg-type]


def test_random_replies_never_raise():
    rng = random.Random(7)
    words = ["the", "one", "left", "red", "near", "plate", "first", "neither", "my", "view", "of", "and", ",",
             "between", "2", "camera", "not", "no", "mug", "from", "closest", "me", "last", "xyzzy"]
    for _ in range(2000):
        text = " ".join(rng.choice(words) for _ in range(rng.randint(0, 8)))
        for n in (None, 1, 3):
            assert parse_reply(text, n_options=n) is not None


# ---- replies to questions with many candidates (issue 9, item 10) ------------------------

@pytest.mark.parametrize("text, relation, rank, frame", [
    ("the second one from the left", "leftmost", 2, "unspecified"),
    ("second from the left", "leftmost", 2, "unspecified"),
    ("The 2nd one from the right, please", "rightmost", 2, "unspecified"),
    ("the third cup from the left", "leftmost", 3, "unspecified"),
    ("the third one from the left", "leftmost", 3, "unspecified"),
    ("the second one from my left", "leftmost", 2, "user"),
    ("the first one from your right", "rightmost", 1, "robot"),
    ("the last one on the right", "leftmost", 1, "unspecified"),
    ("the second from the front", "frontmost", 2, "unspecified"),
    ("the leftmost", "leftmost", 1, "unspecified"), ("the leftmost one", "leftmost", 1, "unspecified"),
    ("the bigger one", "largest", 1, "unspecified"), ("the biggest", "largest", 1, "unspecified"),
    ("the smaller one", "smallest", 1, "unspecified"), ("the taller of the two", "tallest", 1, "unspecified"),
    ("the shorter one", "shortest", 1, "unspecified"), ("uh, the larger one", "largest", 1, "unspecified"),
])
def test_ranked_and_size_answers(text, relation, rank, frame):
    assert parse_reply(text, n_options=5) == AnchorFreeAnswer(relation, frame_cue=frame, rank=rank)


@pytest.mark.parametrize("text", ["not that one", "Not that one.", "no, not that one", "not this one", "not it",
                                  "the other one", "the other", "the other one please", "no, the other one",
                                  "another one", "a different one", "nope, not that", "wrong one"])
def test_not_the_proposed_option(text):
    assert parse_reply(text, n_options=1) == ExcludeAnswer(None)


@pytest.mark.parametrize("text, inner", [
    ("not the red one", AttributeAnswer("color", "red")),
    ("no, not the red one", AttributeAnswer("color", "red")),
    ("Not the blue one!", AttributeAnswer("color", "blue")),
    ("anything but the mug", AttributeAnswer("category", "mug")),
    ("any except the green one", AttributeAnswer("color", "green")),
    ("not the wooden one", AttributeAnswer("material", "wood")),
    ("not the second one", OptionAnswer(1)),
    ("not the one on the left", AnchorFreeAnswer("leftmost")),
    ("not the bigger one", AnchorFreeAnswer("largest")),
    ("not the one near the plate", RelationAnswer(AnchorPhrase(ObjectPhrase("plate"), "near", "target"))),
])
def test_exclusion_answers(text, inner):
    assert parse_reply(text, n_options=3) == ExcludeAnswer(inner)


def test_a_negated_colour_is_never_read_as_that_colour():
    for text in ("not the red one", "the one that is not red", "not red", "anything but red", "any but the red"):
        a = parse_reply(text, n_options=3)
        assert a != AttributeAnswer("color", "red"), text
        assert isinstance(a, (ExcludeAnswer, UnclearAnswer)), (text, a)


@pytest.mark.parametrize("text, answer", [
    ("the blue one", AttributeAnswer("color", "blue")),
    ("blue", AttributeAnswer("color", "blue")),
    ("the one that is blue", AttributeAnswer("color", "blue")),
    ("the one next to the plate", RelationAnswer(AnchorPhrase(ObjectPhrase("plate"), "next_to", "target"))),
    ("it's the one beside the plate", RelationAnswer(AnchorPhrase(ObjectPhrase("plate"), "next_to", "target"))),
    ("the one on the left", AnchorFreeAnswer("leftmost")),
    ("the one on the far left", AnchorFreeAnswer("leftmost")),
    ("the second one", OptionAnswer(1)),
    ("neither", RejectAnswer()), ("neither of those", RejectAnswer()), ("none of these", RejectAnswer()),
])
def test_varied_human_phrasing(text, answer):
    assert parse_reply(text, n_options=4) == answer


@pytest.mark.parametrize("text", ["yes", "Yes.", "yeah", "ok", "correct", "yes please", "that one"])
def test_yes_keeps_the_text_for_the_single_option_rule(text):
    a = parse_reply(text, n_options=1)
    assert isinstance(a, UnclearAnswer) and a.text == text


def test_unknown_words_in_a_description_are_not_guessed():
    a = parse_reply("the one with the chipped handle", n_options=3)
    assert isinstance(a, UnclearAnswer)


@pytest.mark.parametrize("text, answer", [
    ("I want the green one please", AttributeAnswer("color", "green")),
    ("oops, the blue one", AttributeAnswer("color", "blue")),
    ("yes, the blue one", AttributeAnswer("color", "blue")),
    ("it is the second one", OptionAnswer(1)),
    ("let's go with the leftmost", AnchorFreeAnswer("leftmost")),
    ("that one on the right", AnchorFreeAnswer("rightmost")),
    ("the red one thanks", AttributeAnswer("color", "red")),
    ("the blue one, not the red one", AttributeAnswer("color", "blue")),
    ("the mug, not the cup", AttributeAnswer("category", "mug")),
    ("the one that is not red", ExcludeAnswer(AttributeAnswer("color", "red"))),
    ("the one that isn't in the bowl", ExcludeAnswer(RelationAnswer(AnchorPhrase(ObjectPhrase("bowl"), "in",
                                                                                   "target")))),
    ("the one that is not the mug", ExcludeAnswer(AttributeAnswer("category", "mug"))),
    ("I mean not the red one", ExcludeAnswer(AttributeAnswer("color", "red"))),
    ("ok, not that one", ExcludeAnswer(None)),
])
def test_lead_ins_corrections_and_relative_clauses(text, answer):
    assert parse_reply(text, n_options=4) == answer


def test_a_bare_side_word_is_never_an_option_index():
    assert parse_reply("right one", n_options=3) == AnchorFreeAnswer("rightmost")
    assert not isinstance(parse_reply("right", n_options=3), OptionAnswer)


def test_a_negated_attribute_is_never_selected():
    """Property: whatever surrounds it, a reply that negates a colour never comes back as
    that colour (nor as a relation / rank that silently drops the negation)."""
    rng = random.Random(11)
    colours = ["red", "blue", "green", "yellow", "white", "black"]
    shapes = ["not the {c} one", "not {c}", "anything but the {c} one", "any except the {c}", "the one that isn't {c}",
              "the one that is not {c}", "no, not the {c} one", "{lead} not the {c} one {tail}",
              "not the {c} one, {lead}", "the {c} one? no", "nope not {c}"]
    leads = ["", "uh", "hmm", "well", "sorry", "I mean", "ok"]
    tails = ["", "please", "thanks", "!"]
    for _ in range(300):
        c = rng.choice(colours)
        text = rng.choice(shapes).format(c=c, lead=rng.choice(leads), tail=rng.choice(tails))
        a = parse_reply(text, n_options=rng.choice([None, 2, 4]))
        assert a != AttributeAnswer("color", c), text
        assert isinstance(a, (ExcludeAnswer, UnclearAnswer, RejectAnswer)), (text, a)

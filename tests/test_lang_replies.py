"""Clarification replies -> Answer objects (paper Section II-E)."""

from __future__ import annotations

import random

import pytest

from refguard.errors import ConfigError
from refguard.language import (AnchorFreeAnswer, AnchorPhrase, AttributeAnswer, FrameAnswer, ObjectPhrase,
                               OptionAnswer, RejectAnswer, RelationAnswer, UnclearAnswer, parse_reply)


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
                                  "the one between the cup and the plate", "the third one from the left"])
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

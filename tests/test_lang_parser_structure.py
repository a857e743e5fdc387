"""The offline parser on words and structure (issue 9): what a phrase's words are, where a
clause ends, what is reported instead of guessed.

Every sentence here is written for this file (none is a corpus line). The property tests
combine the words of one class at random (seeded) and check, with the independent coverage
checker of ``language/coverage.py``, that no content word is lost: each one is represented in
the program or inside an ``unparsed`` span.
"""

from __future__ import annotations

import json
import random

import pytest

from refguard.language import parse
from refguard.language.coverage import check

from lang_kit import one, prims, spans


def prog(text: str) -> dict:
    return parse(text).to_json()


def lossless(text: str) -> None:
    rep = check(text, parse(text))
    assert rep.ok, f"{text!r}: {rep.describe()}"


# ------------------------------------------------------------- modifiers no attribute carries

@pytest.mark.parametrize("text, noun, span", [
    ("take the plaid mug", "mug", "plaid"),
    ("put the speckled egg in the carton", "egg", "speckled"),
    ("hand me the smelly sock", "sock", "smelly"),
    ("grab the polka-dot scarf", "scarf", "polka-dot"),
    ("fetch the zig zag cushion", "cushion", "zig zag"),
])
def test_pattern_and_evaluative_words_are_reported_not_part_of_the_name(text, noun, span):
    p = prims(text)[0]
    assert p["target"]["category"] == noun
    assert spans(p) == [span] and spans(prog(text)) == [span]
    lossless(text)


@pytest.mark.parametrize("text, noun, span", [
    ("pick the spoon pointing at the wall", "spoon", "pointing at the wall"),
    ("grab the knife sticking out of the drawer", "knife", "sticking out of the drawer"),
    ("the spoon hanging off the rack, grab it", "spoon", "hanging off the rack"),
    ("the cup knocked over, pick it up", "cup", "knocked over"),
])
def test_a_participle_after_the_noun_describes_it_and_is_reported(text, noun, span):
    p = one(text)
    assert p["action"] == "pick" and p["target"]["category"] == noun and not p["anchors"]
    assert spans(p) == [span]
    lossless(text)


@pytest.mark.parametrize("text, dest, span", [
    ("set the book on the shelf, spine facing out", "shelf", "spine facing out"),
    ("put the pan in the sink, handle down", "sink", "handle down"),
    ("lay the knife on the board, blade pointing away", "board", "blade pointing away"),
])
def test_an_absolute_phrase_after_a_place_is_reported_on_that_place(text, dest, span):
    p = one(text)  # not a second place of an object named "spine" / "handle"
    assert p["action"] == "place" and p["anchors"][0]["category"] == dest
    assert spans(p) == [span]
    lossless(text)


def test_a_result_state_after_so_that_is_reported():
    p = one("set the vase on the shelf so that it is stacked")
    assert p["action"] == "place" and p["anchors"][0]["category"] == "shelf"
    assert spans(p) == ["stacked"]


def test_a_relative_clause_with_its_own_subject_is_reported_whole():
    p = one("the plate he used for lunch, bring it over")
    assert p["target"]["category"] == "plate" and spans(p) == ["used for lunch"]
    p = one("grab the towel she folded on the chair")
    assert p["target"]["category"] == "towel" and not p["anchors"]  # not "on the chair": her act
    assert spans(p) == ["folded on the chair"]


# ----------------------------------------------------------------------------------- verbs

@pytest.mark.parametrize("text", ["slide the lid shut", "yank the cupboard door open",
                                  "push the hatch closed"])
def test_opening_or_closing_by_a_result_state_is_an_unsupported_action(text):
    p = parse(text)
    assert p.primitives == () and p.error


def test_a_result_state_clause_after_a_supported_one_is_a_top_level_span():
    d = prog("put the apple in the bowl and pull the cupboard door open")
    assert [q["action"] for q in d["primitives"]] == ["place"] and spans(d["primitives"][0]) == []
    assert spans(d) == ["pull the cupboard door open"]


@pytest.mark.parametrize("text, noun", [
    ("grab the blue cup and give it to me", "cup"),
    ("pick up the teddy and hand him to me", "teddy"),
    ("take the doll and pass her over", "doll"),
    ("find the second spoon from the right and lift it", "spoon"),
])
def test_a_second_pick_of_it_is_the_same_pick(text, noun):
    p = one(text)  # a second pick would ground the bare category again (another spoon)
    assert p["action"] == "pick" and p["target"]["category"] == noun and spans(p) == []
    lossless(text)


def test_the_second_pick_keeps_the_rank_of_the_first():
    p = one("find the second spoon from the right and lift it")
    assert p["anchor_free"] == [{"relation": "rightmost", "rank": 2}]


@pytest.mark.parametrize("text", ["pass the salt over", "hand the pear over", "take the cup and hand it over"])
def test_a_stranded_particle_of_the_verb_is_consumed(text):
    assert spans(one(text)) == []
    lossless(text)


def test_a_destination_marker_before_a_region_phrase_is_consumed():
    p = one("slide the tray over to the right side of the table")
    assert p["anchors"][0]["region"] == "right" and spans(p) == []


# -------------------------------------------------------------------------------- pronouns

def test_third_person_possessives_are_function_words():
    p = one("put his mug on her tray")
    assert p["target"]["category"] == "mug" and p["anchors"][0]["category"] == "tray" and spans(p) == []
    lossless("put his mug on her tray")


def test_the_speakers_possessive_before_a_noun_is_an_owner_no_scene_states():
    # session 5: "my mug" is the mug (two mugs clarify as any two would); before a side it is a viewpoint
    assert spans(one("take my mug")) == [] and one("take my mug")["target"]["category"] == "mug"
    p = one("grab your left cup", guard=False)  # session 6 (PA3): the viewer's side, as "the cup on your left"
    assert spans(p) == [] and p["anchor_free"] == [{"relation": "leftmost"}] and p["frame_cue"] == "robot"
    assert spans(one("the mug my son gave me, please", guard=False)) == ["my son gave me"]  # a clause


# ------------------------------------------------------------------------------ properties

_MODIFIERS = ("plaid", "speckled", "smelly", "swirly", "floral", "grimy", "wavy", "glittery")
_NOUNS = ("mug", "bowl", "sock", "egg", "plate", "cup", "bottle")
_DESTS = ("tray", "basket", "box", "shelf")
_TAILS = ("facing out", "pointing left", "side up", "upside down", "facing the wall", "down")


def test_property_reported_modifiers_never_enter_the_category_and_nothing_is_lost():
    rng = random.Random(9)
    for _ in range(60):
        mod, noun, dest = rng.choice(_MODIFIERS), rng.choice(_NOUNS), rng.choice(_DESTS)
        text = f"{rng.choice(('put', 'place', 'set'))} the {mod} {noun} on the {dest}"
        p = one(text)
        assert p["target"]["category"] == noun, text
        assert spans(p) == [mod], text
        lossless(text)


def test_property_a_tail_after_a_place_never_becomes_a_second_object():
    rng = random.Random(11)
    for _ in range(40):
        noun, dest, tail = rng.choice(_NOUNS), rng.choice(_DESTS), rng.choice(_TAILS)
        lead = rng.choice(("label", "lid", "spine", "base"))
        text = f"put the {noun} on the {dest}, {lead} {tail}"
        d = prog(text)
        assert [q["action"] for q in d["primitives"]] == ["place"], text
        assert d["primitives"][0]["target"]["category"] == noun, text
        assert spans(d["primitives"][0]) == [f"{lead} {tail}"], text
        lossless(text)


# --------------------------------------------------------------- politeness, request frames

@pytest.mark.parametrize("text, noun", [
    ("would you be able to pass me the stapler?", "stapler"),
    ("could you be so good as to fetch the ladle", "ladle"),
    ("would you be good enough to grab the whisk", "whisk"),
    ("what I need is the colander", "colander"),
])
def test_ability_questions_and_request_frames_are_consumed(text, noun):
    p = one(text)
    assert p["action"] == "pick" and p["target"]["category"] == noun and spans(p) == []
    lossless(text)


def test_a_wish_about_where_an_object_ends_up_is_the_place():
    for text in ("it would be nice if the jar ended up on the shelf",
                 "it would help if the kettle ends up on the tray"):
        p = one(text)
        assert p["action"] == "place" and p["anchors"][0]["category"] in ("shelf", "tray") and spans(p) == []
        lossless(text)


def test_a_non_native_want_that_frame_is_consumed():
    p = one("i want that you put the ladle in the pot")
    assert p["action"] == "place" and p["target"]["category"] == "ladle" and spans(p) == []


def test_a_rejected_object_before_the_request_is_an_exclusion_not_a_prohibition():
    p = one("I don't want the green one, hand me a different mug")
    assert p["action"] == "pick" and p["target"]["category"] == "mug"
    assert p["target"]["exclude"] == [{"category": None, "attributes": {"color": "green"}}]
    assert not p["target"].get("other")  # the contrast word of the same request adds no "other"
    p = one("not the spoon, give me the fork")
    assert p["target"]["category"] == "fork" and p["target"]["exclude"][0]["category"] == "spoon"
    assert parse("don't take the green mug").primitives == ()  # a forbidden action stays refused


def test_different_alone_is_a_contrast_with_an_earlier_referent():
    p = one("give me a different bowl")
    assert p["target"]["category"] == "bowl" and p["target"].get("other") is True


@pytest.mark.parametrize("text, name", [("grab the hot sauce", "hot sauce"), ("take the sweet potato", "sweet potato"),
                                        ("fetch the hot water bottle", "hot water bottle")])
def test_names_that_start_with_a_state_word_are_one_noun(text, name):
    p = one(text)
    assert p["target"]["category"] == name and p["target"]["attributes"] == {} and spans(p) == []


# ----------------------------------------------------------------- chat and manual spellings

@pytest.mark.parametrize("text, noun, dest, rel", [
    ("red mug -> sink", "mug", "sink", None), ("the 3 green pens -> cup", "pen", "cup", "in"),
    ("spoon 2 tray", "spoon", "tray", "on"), ("lemon => basket", "lemon", "basket", "in"),
])
def test_chat_arrows_and_2_are_to(text, noun, dest, rel):
    d = prog(text)
    place = d["primitives"][-1]
    assert place["action"] == "place" and place["anchors"][0]["category"] == dest, d
    if rel is not None:
        assert place["anchors"][0]["relation"] == rel
    target = d["primitives"][0]["target"]
    assert target["category"] == noun and spans(d) == []
    lossless(text)


def test_a_number_before_its_noun_stays_a_count():
    p = prims("put the 2 spoons in the cup")
    assert p[0]["target"]["count"] == 2


def test_a_manual_step_label_is_formatting():
    for text in ("Step 3: Take the whisk from the drawer.", "Step two. Put the lid on the pot."):
        d = prog(text)
        assert d["primitives"] and spans(d) == [], d
        lossless(text)


# ------------------------------------------------------------------------- plurals, counts

@pytest.mark.parametrize("text, noun, attrs", [
    ("of the green cups, the one second from the left", "cup", {"color": "green"}),
    ("of the pears, the one closest to me", "pear", {}),
])
def test_a_fronted_partitive_names_the_set_not_a_plural_referent(text, noun, attrs):
    p = one(text)
    assert p["target"]["category"] == noun and p["target"]["attributes"] == attrs
    assert "count" not in p["target"] and p["anchor_free"]


def test_any_of_the_plural_is_one_member():
    p = one("any of the spoons except the silver one")
    assert p["target"]["category"] == "spoon" and "count" not in p["target"] and p["target"]["exclude"]
    assert one("all of the spoons")["target"]["count"] == "all"


@pytest.mark.parametrize("text, count, dest", [
    ("all the pencils, uh, into the mug", "all", "mug"), ("both of the plates, okay, on the rack", 2, "rack"),
    ("all knives, drawer", "all", "drawer"), ("the pear, into the bowl", None, "bowl"),
])
def test_a_destination_said_in_its_own_clause_makes_a_verbless_phrase_a_place(text, count, dest):
    d = prog(text)
    assert d["primitives"][-1]["action"] == "place" and d["primitives"][-1]["anchors"][0]["category"] == dest, d
    assert d["primitives"][0]["target"].get("count") == count and spans(d) == []


def test_a_singular_phrase_with_an_in_phrase_after_a_pause_stays_a_described_pick():
    p = one("the pear, in the bowl")  # "the pear, the one in the bowl": no strong destination word
    assert p["action"] == "pick"


# ------------------------------------------------------------------- coordination, ellipsis

def test_a_comma_list_of_telegraphic_places_gives_a_place_each():
    d = prog("jam onto the tray, bread into the box")
    assert [(q["action"], q["target"]["category"], q["anchors"][0]["category"]) for q in d["primitives"]] == [
        ("place", "jam", "tray"), ("place", "bread", "box")]


def test_a_telegraphic_place_with_a_directional_to_phrase():
    p = one("fork to right of plate")
    assert p["action"] == "place" and p["anchors"][0]["relation"] == "right_of"
    d = prog("cup on the saucer, spoon to the left of it")
    assert d["primitives"][1]["anchors"][0] == {"ref": "destination", "relation": "left_of", "relates": "target"}


@pytest.mark.parametrize("text", ["put the pen in the cup, then the pencil into the same cup",
                                  "first the pen into the cup, then the pencil, same cup"])
def test_the_same_noun_as_the_previous_destination_is_that_destination(text):
    d = prog(text)
    assert d["primitives"][1]["target"]["category"] == "pencil"
    assert d["primitives"][1]["anchors"][0]["ref"] == "destination" and spans(d) == []
    lossless(text)


def test_the_same_other_noun_is_still_reported():
    d = prog("put the pen in the cup and the pencil on the same tray")
    assert d["primitives"][1]["anchors"][0]["category"] == "tray" and spans(d) == ["the same"]


def test_a_frog_in_there_too_is_the_previous_destination():
    d = prog("put the pen in the mug and the pencil in there too")
    assert [q["target"]["category"] for q in d["primitives"]] == ["pen", "pencil"]
    assert d["primitives"][1]["anchors"][0] == {"ref": "destination", "relation": "in", "relates": "target"}


def test_a_subject_with_its_own_verb_after_and_is_a_new_clause():
    d = prog("the cup goes on the saucer and the spoon goes right next to it")
    assert [q["target"]["category"] for q in d["primitives"]] == ["cup", "spoon"]
    assert d["primitives"][1]["anchors"][0]["ref"] == "destination" and spans(d) == []


@pytest.mark.parametrize("text", ["the jam and the honey both go in the basket",
                                  "the jam, the butter and the honey go in the basket"])
def test_coordinated_subjects_share_the_verb_and_its_destination(text):
    d = prog(text)
    assert all(q["action"] == "place" and q["anchors"][0]["category"] == "basket" for q in d["primitives"]), d
    assert len(d["primitives"]) == text.count(",") + 2 and spans(d) == []
    lossless(text)


def test_the_subjects_own_locative_is_not_its_destination():
    d = prog("the mug by the kettle has to go on the tray")
    assert [q["action"] for q in d["primitives"]] == ["pick", "place"]
    assert d["primitives"][0]["anchors"][0]["category"] == "kettle"
    assert d["primitives"][1]["anchors"][0]["category"] == "tray"


def test_and_the_other_one_on_y_is_a_second_place_not_an_apposition():
    d = prog("the green apple goes in the bowl, and the other one on the plate")
    assert [q["action"] for q in d["primitives"]] == ["place", "place"]
    second = d["primitives"][1]
    assert second["target"]["category"] == "apple" and second["target"]["other"] is True
    assert second["anchors"][0]["category"] == "plate"


def test_a_held_phrase_in_your_hand():
    p = one("whatever you have in your hand, set it on the tray")
    assert p["target"] == {"ref": "held"} and spans(p) == []


def test_a_colour_said_as_of_colour_after_the_noun():
    assert one("hand me the bowl of green colour")["target"]["attributes"] == {"color": "green"}


def test_a_degree_before_a_reported_state_is_no_size():
    p = one("take the pear which is little bit bruised")
    assert p["target"]["attributes"] == {} and spans(p) == ["little bit bruised"]


def test_a_partial_hedge_keeps_its_relation_and_is_reported():
    p = one("the fork that is partly in the cup")
    assert p["anchors"][0]["category"] == "cup" and p["anchors"][0]["relation"] == "in" and spans(p) == ["partly"]
    p = one("the fork that is almost in the cup")  # not in the cup: the relation is reported
    assert p["anchors"] == [] and spans(p) == ["almost in the cup"]


def test_one_in_a_destination_is_the_previous_destinations_noun():
    d = prog("black cup to the front tray, white cup to the back one")
    assert [(q["target"]["attributes"]["color"], q["anchors"][0]["category"]) for q in d["primitives"]] == [
        ("black", "tray"), ("white", "tray")]
    assert [q["anchor_free"] for q in d["primitives"]] == [[{"relation": "frontmost"}], [{"relation": "backmost"}]]


def test_the_relation_said_again_without_its_object_is_the_previous_destination():
    d = prog("put the pen in the cup and the pencil also inside")
    assert d["primitives"][1]["anchors"][0] == {"ref": "destination", "relation": "in", "relates": "target"}
    assert spans(d) == []
    d = prog("put the pen in the cup and the pencil on")  # another relation, no object: reported
    assert spans(d) == ["on"]


def test_a_telegraphic_first_clause_before_a_verb_clause_is_a_place():
    d = prog("plate onto the tray, and then set the fork beside it")
    assert [(q["action"], q["target"]["category"]) for q in d["primitives"]] == [("place", "plate"), ("place", "fork")]
    assert d["primitives"][1]["anchors"][0]["ref"] == "destination"


@pytest.mark.parametrize("text, count", [("put the forks, both of them, in the drawer", 2),
                                         ("put the cups, all three of them, in the sink", 3),
                                         ("put the spoons, all of them, in the jar", "all")])
def test_a_quantifier_apposition_gives_the_count(text, count):
    d = prog(text)
    assert d["primitives"][0]["target"]["count"] == count and spans(d) == []
    lossless(text)


def test_a_typed_extra_letter_never_makes_a_relation_word():
    p = one("move the lamp to the bedside table")
    assert p["anchors"][0]["category"] == "bedside table"
    assert one("put the cup besidde the plate")["anchors"][0]["relation"] == "next_to"  # a doubled letter is


def test_a_verb_of_avoidance_is_reported_on_the_action_asked_for():
    d = prog("Please avoid touching the kettle; instead, fetch the teapot.")
    assert [q["target"]["category"] for q in d["primitives"]] == ["teapot"]
    assert spans(d["primitives"][0]) == ["avoid touching the kettle"]  # the pick clarifies, never executes
    assert parse("refrain from touching the glass").primitives == ()


def test_x_is_where_y_goes_is_a_place_of_y_in_x():
    p = one("the top shelf is where the jar goes")
    assert p["action"] == "place" and p["target"]["category"] == "jar"
    assert p["anchors"][0]["category"] == "shelf" and spans(p) == []


def test_a_leading_right_is_a_discourse_marker():
    p = one("right, okay, could you pass me the ladle")
    assert p["target"]["category"] == "ladle" and p["anchor_free"] == [] and spans(p) == []
    lossless("right, okay, could you pass me the ladle")
    assert one("the right one, grab it")["anchor_free"] == [{"relation": "rightmost"}]  # a side when it names


def test_a_fronted_phrase_named_again_by_the_verb_is_one_object():
    p = one("hmm, the blue kettle, yeah, grab the kettle")
    assert p["target"] == {"category": "kettle", "attributes": {"color": "blue"}} and spans(p) == []
    d = prog("the teapot, take the teapot and set it on the tray")
    assert [q["action"] for q in d["primitives"]] == ["pick", "place"]


@pytest.mark.parametrize("text", ["could you possibly grab me the stapler", "any chance you could pass the tape",
                                  "bring the mug over here"])
def test_more_politeness_and_giving_words_are_consumed(text):
    p = one(text)
    assert p["action"] == "pick" and spans(p) == []
    lossless(text)


def test_over_there_after_a_place_verb_is_still_reported():
    d = prog("put the mug over there")
    assert "over there" in spans(d)  # a pointing the program cannot carry: never a guessed place


@pytest.mark.parametrize("text", ["the pear goes in the bowl and so does the plum",
                                  "put the pen in the cup, same goes for the pencil"])
def test_so_does_and_same_goes_for_repeat_the_place(text):
    d = prog(text)
    assert len(d["primitives"]) == 2 and d["primitives"][1]["anchors"][0]["ref"] == "destination", d
    assert spans(d) == []
    lossless(text)


def test_a_word_without_a_vowel_is_corrected_to_the_one_noun_a_vowel_away():
    p = prims("drop the spoon in the bwl")[0]
    assert p["anchors"][0]["category"] == "bowl"
    assert one("grab the xq")["target"]["category"] == "xq"  # no noun one vowel away: kept as said


@pytest.mark.parametrize("text", ["take the banana and the orange and then put both on the plate",
                                  "grab the mug and the plate and put all in the sink"])
def test_both_or_all_after_a_place_verb_is_the_objects_just_picked(text):
    d = prog(text)
    assert [q["action"] for q in d["primitives"]] == ["pick", "place", "pick", "place"], d
    assert spans(d) == []
    lossless(text)


@pytest.mark.parametrize("text, noun, span", [("hold the cup above the bowl", "cup", "above the bowl"),
                                              ("lift the jug over the sink", "jug", "over the sink")])
def test_where_to_hold_an_object_is_reported_never_a_relation_of_the_target(text, noun, span):
    p = one(text)  # not "the cup that is on the bowl": that could be another cup
    assert p["action"] == "pick" and p["target"]["category"] == noun and p["anchors"] == []
    assert spans(p) == [span]
    assert one("lift the mug on the plate")["anchors"][0]["category"] == "plate"  # "on" still describes


@pytest.mark.parametrize("text", ["move the book to the desk", "take the notebook from the workbench"])
def test_a_work_surface_is_a_support_for_to_and_from(text):
    assert prims(text)[-1]["anchors"][0]["relation"] == "on"


@pytest.mark.parametrize("text, noun", [("get the glass full of water", "glass"), ("take the orange full of seeds", "orange"),
                                        ("grab a cup full of coffee", "cup")])
def test_full_of_x_describes_the_container_never_names_the_contents(text, noun):
    p = one(text)
    assert p["target"]["category"] == noun and p["target"]["attributes"] == {}
    assert spans(p) and spans(p)[0].startswith("full of")


# -- spoken self-corrections without a comma, after an interjection, of a destination -------

@pytest.mark.parametrize("text, cat, attrs", [
    ("fetch the yellow sponge no wait the pink sponge", "sponge", {"color": "pink"}),
    ("fetch the yellow sponge wait no the pink one", "sponge", {"color": "pink"}),
    ("Bring me the soup ladle, uh I mean the spatula", "spatula", {}),
    ("Lift the kiwi, oh no, the plum.", "plum", {}),
])
def test_a_self_correction_replaces_the_phrase_and_retracts_its_words(text, cat, attrs):
    p = parse(text)
    ps = p.to_json()["primitives"]
    assert len(ps) == 1, ps
    assert ps[0]["target"]["category"] == cat and ps[0]["target"]["attributes"] == attrs
    assert "exclude" not in ps[0]["target"]  # "wait no the pink one" is no exclusion
    assert p.to_json()["unparsed"] == []     # the retracted words are neither kept nor reported
    assert check(text, p.to_json()).lost == ()


def test_a_self_correction_before_a_destination_keeps_the_destination():
    ps = prims("drop the knife sorry the ladle into the sink")
    assert [q["action"] for q in ps] == ["place"]
    assert ps[0]["target"]["category"] == "ladle"
    assert ps[0]["anchors"][0]["category"] == "sink"


@pytest.mark.parametrize("text, old, new", [
    ("set the crate on the shelf, sorry, on the trolley", "shelf", "trolley"),
    ("set the crate on the shelf sorry on the trolley", "shelf", "trolley"),
    ("put the pan in the oven, I mean in the cupboard", "oven", "cupboard"),
])
def test_a_corrected_destination_replaces_the_old_one(text, old, new):
    p = parse(text)
    ps = p.to_json()["primitives"]
    assert len(ps) == 1, ps
    cats = [a["category"] for a in ps[0]["anchors"]]
    assert cats == [new], cats  # the retracted destination is no anchor and no second place
    assert p.to_json()["unparsed"] == []


# -- a number written as its homophone (speech recognition) ---------------------------------

@pytest.mark.parametrize("text, cat, count", [
    ("move the too mugs onto the shelf", "mug", 2),
    ("carry the to cans over to the bin", "can", 2),
    ("grab the for spoons", "spoon", 4),
])
def test_a_number_homophone_before_a_plural_noun_is_the_number(text, cat, count):
    t = prims(text)[0]["target"]
    assert t["category"] == cat and t["count"] == count, t


@pytest.mark.parametrize("text", ["give the cup to the boy", "put the spoon in the box too",
                                  "move the mug to the plate for me"])
def test_to_too_for_elsewhere_stay_what_they_are(text):
    assert all(p["target"].get("count") in (None, "all") for p in prims(text) if "category" in p["target"])


# -- "1" for "one" after a position word; endearment frames; measures; chat "youre" ------------

@pytest.mark.parametrize("text, rel", [("take the middle 1", "middle"), ("lift the left 1 please", "leftmost")])
def test_chat_1_after_a_position_word_is_the_pronoun_one(text, rel):
    p = one(text)
    assert p["target"]["category"] == "object" and "count" not in p["target"]
    assert p["anchor_free"][0]["relation"] == rel


def test_chat_1_after_an_attribute_before_a_side_is_no_second_rank():
    p = one("lift the 3rd green 1 from ur left")
    assert p["target"]["attributes"] == {"color": "green"}
    assert p["anchor_free"] == [{"rank": 3, "relation": "leftmost"}]


@pytest.mark.parametrize("text", ["Be a dear and fetch me the teapot", "would you be an angel and fetch me the teapot",
                                  "Oh, could you be a darling and fetch me the teapot"])
def test_an_endearment_frame_is_politeness(text):
    p = parse(text)
    assert p.error is None and p.to_json()["unparsed"] == []
    assert [q["target"]["category"] for q in p.to_json()["primitives"]] == ["teapot"]


@pytest.mark.parametrize("text, cat, span", [("pick up the 500 ml flask", "flask", "500 ml"),
                                             ("fetch the 2 litre jug", "jug", "2 litre"),
                                             ("grab the 10 mm bolt", "bolt", "10 mm")])
def test_a_measure_is_reported_never_a_count(text, cat, span):
    p = one(text)
    assert p["target"]["category"] == cat and "count" not in p["target"]
    assert [s["text"] for s in p["unparsed"]] == [span]


def test_a_count_before_a_preposition_is_still_a_count():
    assert prims("put the 2 cups in the box")[0]["target"]["count"] == 2


def test_chat_youre_is_you():
    p = parse("put the one youre carrying on the mat")
    assert p.to_json()["unparsed"] == [] and check("put the one youre carrying on the mat", p.to_json()).lost == ()


# -- vocatives; lab vessel names; an unpunctuated "no the ..." correction ---------------------

@pytest.mark.parametrize("text", ["I'd like the shortest of the jugs, dear", "pass me the red jug, my dear",
                                  "grab the jug mate"])
def test_a_vocative_is_no_object(text):
    p = parse(text)
    ps = p.to_json()["primitives"]
    assert [q["target"]["category"] for q in ps] == ["jug"] and p.to_json()["unparsed"] == []


def test_a_vocative_word_inside_a_phrase_is_reported():
    p = one("put the dear figurine on the shelf")
    assert [s["text"] for s in p["unparsed"]] == ["dear"]


@pytest.mark.parametrize("text, cat", [("set the flask on the heating plate", "heating plate"),
                                       ("lift the measuring cylinder", "measuring cylinder")])
def test_lab_vessel_names_are_whole_names(text, cat):
    ps = prims(text)
    cats = [q["target"].get("category") for q in ps] + [a["category"] for q in ps for a in q["anchors"]]
    assert cat in cats and all(q["unparsed"] == [] for q in ps)


def test_a_beaker_is_a_container():
    ps = prims("drop the stirring rod into the beaker")
    assert ps[-1]["anchors"][0]["relation"] == "in"


@pytest.mark.parametrize("text, want", [
    ("lift the second mug from the right no the second from the left", {"rank": 2, "relation": "leftmost"}),
    ("take the third tin from the left no the fourth", {"rank": 4, "relation": "leftmost"}),
])
def test_an_unpunctuated_no_before_a_phrase_is_a_self_correction(text, want):
    p = parse(text)
    assert p.to_json()["unparsed"] == [] and check(text, p.to_json()).lost == ()
    assert one(text)["anchor_free"] == [want]


def test_no_before_a_bare_noun_stays_a_negation():
    t = one("grab the box with no lid")["target"]
    assert t["category"] == "box" and t["exclude"][0]["category"] == "lid"


# -- colour / side homophones; chat "2" = "to"; "-ed over" states; conditions of politeness -----

@pytest.mark.parametrize("text, attrs", [("lift the blew mug", {"color": "blue"}), ("take the read one", {"color": "red"})])
def test_a_colour_homophone_after_a_determiner_is_the_colour(text, attrs):
    p = parse(text)
    assert p.to_json()["primitives"][0]["target"]["attributes"] == attrs
    assert p.to_json()["unparsed"] == []


@pytest.mark.parametrize("text", ["grab the third jar from the write", "take the pear from the write side of the table"])
def test_a_side_homophone_after_a_determiner_is_the_side(text):
    p = parse(text)
    assert p.to_json()["unparsed"] == [], p.to_json()
    q = p.to_json()["primitives"][0]
    assert "right" in json.dumps(q)


@pytest.mark.parametrize("text, rel", [("grab the jar closest 2 the sink", "closest_to"),
                                       ("put the mug next 2 the plate", "next_to")])
def test_chat_2_before_a_determiner_is_to(text, rel):
    ps = prims(text)
    assert ps[-1]["anchors"][0]["relation"] == rel and "count" not in ps[-1]["anchors"][0]
    assert [q["action"] for q in ps] in (["pick"], ["place"]) and ps[0]["target"]["category"] in ("jar", "mug")


@pytest.mark.parametrize("text, cat, span", [("pick up the knocked over glass", "glass", "knocked over"),
                                             ("lift the folded up towel", "towel", "folded up")])
def test_a_participle_with_a_particle_is_a_reported_state_not_a_relation(text, cat, span):
    p = one(text)
    assert p["target"]["category"] == cat and p["anchors"] == []
    assert [s["text"] for s in p["unparsed"]] == [span]


@pytest.mark.parametrize("text", ["If it's no trouble, I'd like the green mug",
                                  "if it is not too much trouble could you fetch the green mug",
                                  "when you get a chance grab the green mug"])
def test_a_condition_of_politeness_is_no_exclusion(text):
    p = parse(text)
    t = p.to_json()["primitives"][0]["target"]
    assert t == {"attributes": {"color": "green"}, "category": "mug"} and p.to_json()["unparsed"] == []


# -- an unpunctuated hesitation between two phrases restarts the phrase -----------------------

@pytest.mark.parametrize("text, cat, af", [("lift the left one uh the left jar", "jar", [{"relation": "leftmost"}]),
                                           ("fetch the big uh the biggest green bowl", "bowl", [{"relation": "largest"}])])
def test_a_hesitation_restart_replaces_the_phrase(text, cat, af):
    p = parse(text)
    q = p.to_json()["primitives"]
    assert len(q) == 1 and q[0]["target"]["category"] == cat and q[0]["anchor_free"] == af
    assert p.to_json()["unparsed"] == [] and check(text, p.to_json()).lost == ()


def test_a_hesitation_restart_before_a_destination_keeps_it():
    ps = prims("put the cup uh the mug in the sink")
    assert ps[0]["target"]["category"] == "mug" and ps[-1]["anchors"][0]["category"] == "sink"


def test_a_hesitation_between_commas_in_a_list_is_no_restart():
    ps = prims("grab the cup, um, the plate and the fork")
    assert [q["target"]["category"] for q in ps] == ["cup", "plate", "fork"]


# -- session 5: the edges of a message (call signs, procedure words, interjections) ------------

def _targets(text: str) -> list[dict]:
    return [q["target"] for q in prims(text, guard=False)]


@pytest.mark.parametrize("text, action, cat", [
    ("Unit three, grab the blue wrench, over", "pick", "wrench"),
    ("Control to rover two, put the sample tube in the rack, over and out", "place", "sample tube"),
    ("Station alpha, take the left battery, copy that", "pick", "battery"),
    ("Rover, this is control, lift the crate nearest you, over", "pick", "crate"),
    ("Bay four, hand me the torch. Roger.", "pick", "torch"),
])
def test_a_radio_call_sign_and_procedure_words_are_formatting(text, action, cat):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert len(q) == 1 and q[0]["action"] == action and q[0]["target"]["category"] == cat
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


@pytest.mark.parametrize("text", ["Arm one, pick it up", "Crate two, put it on the pallet"])
def test_a_first_clause_the_pronoun_points_back_at_is_no_call_sign(text):
    p = parse(text, guard=False)
    words = " ".join([q["target"].get("category") or "" for q in p.to_json()["primitives"]]
                     + spans(p.to_json()))
    assert p.error is None and ("arm" in words.lower() or "crate" in words.lower())
    assert check(text, p).ok


def test_procedure_words_inside_a_phrase_stay_words():
    q = one("put the cloth over the bowl", guard=False)
    assert q["anchors"][0]["relation"] == "on" and q["anchors"][0]["category"] == "bowl"
    q = one("fetch the super glue", guard=False)
    assert q["target"]["category"] == "super glue"  # an interjection word after a determiner names


@pytest.mark.parametrize("text, cat, extra", [
    ("alright team, grab the cone on the left, let's go", "cone", {"anchor_free": [{"relation": "leftmost"}]}),
    ("dude pass me the tape measure lol", "tape measure", {}),
    ("whoa whoa, take the green bottle, yikes", "bottle", {}),
    ("grab the second ball from the left guys", "ball", {"anchor_free": [{"relation": "leftmost", "rank": 2}]}),
    ("omfg get the tallest trophy no way", "trophy", {"anchor_free": [{"relation": "tallest"}]}),
    ("Perfect, now hand me the whisk, thanks chief", "whisk", {}),
])
def test_interjections_and_vocatives_at_the_edges_are_consumed(text, cat, extra):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert len(q) == 1 and q[0]["target"]["category"] == cat and q[0]["action"] == "pick"
    for k, v in extra.items():
        assert q[0][k] == v
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


# -- a recipient or beneficiary is no object ------------------------------------------------------

@pytest.mark.parametrize("text, cat", [
    ("get her the blue scarf", "scarf"),
    ("pass them the salt shaker", "salt shaker"),
    ("give us the second cone from the left", "cone"),
    ("hand the towel to him", "towel"),
    ("grab the juice box for my daughter", "juice box"),
    ("fetch him the tallest glass", "glass"),
])
def test_a_person_handed_to_is_no_object(text, cat):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert len(q) == 1 and q[0]["action"] == "pick" and q[0]["target"]["category"] == cat
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


def test_for_a_thing_is_no_beneficiary():
    q = one("grab the knife for the bread", guard=False)
    assert q["target"]["category"] == "knife" and spans(q) == ["bread"]


# -- a verb word as the last word of a name -------------------------------------------------------

@pytest.mark.parametrize("text, cat", [
    ("put the spoon rest on the counter", "spoon rest"),
    ("hand me the guitar pick", "guitar pick"),
    ("grab the chess set", "chess set"),
    ("fetch the memory stick with the red cap", "memory stick"),
    ("the glue stick, grab it", "glue stick"),
])
def test_a_verb_word_ending_a_name_is_its_noun(text, cat):
    q = prims(text, guard=False)[0]
    assert q["target"]["category"] == cat
    assert check(text, parse(text, guard=False)).ok


def test_a_second_verb_with_an_object_stays_a_verb():
    ps = prims("pick up the cup drop it in the bowl", guard=False)
    assert [q["action"] for q in ps] == ["pick", "place"] and ps[0]["target"]["category"] == "cup"
    ps = prims("The green mug take, then the red mug take.", guard=False)
    assert [q["target"].get("category") for q in ps] == ["mug", "mug"]


# -- names said in the plural only; plurals of misspelt words ------------------------------------

@pytest.mark.parametrize("text, cat, count", [
    ("hand me the binoculars", "binoculars", None),
    ("take the goggles", "goggles", None),
    ("put both pliers in the toolbox", "pliers", 2),
    ("grab the three forceps", "forceps", 3),
])
def test_a_plural_only_name_is_one_object_unless_counted(text, cat, count):
    t = prims(text, guard=False)[0]["target"]
    assert t["category"] == cat and t.get("count") == count


def test_a_plural_is_corrected_as_its_singular_would_be():
    assert prims("put the beads in the cup", guard=False)[0]["target"]["category"] == "bead"  # no "bread"
    assert prims("grab the baskts", guard=False)[0]["target"]["category"] == "basket"


@pytest.mark.parametrize("text, dest, extra", [
    ("put it in the red bin, uh, sorry, the green bin", {"category": "bin", "attributes": {"color": "green"}}, []),
    ("set it on the left tray, er, I mean the right tray", {"category": "tray", "attributes": {}},
     [{"relation": "rightmost"}]),
])
def test_a_hesitation_between_a_phrase_and_its_correction_is_no_phrase(text, dest, extra):
    q = one(text, guard=False)  # one place (was a second, confident place "to the right of it")
    assert q["action"] == "place" and {k: q["anchors"][0][k] for k in dest} == dest
    assert q["anchor_free"] == extra


# -- an object called for by its name alone ("Wrench.") -------------------------------------------

@pytest.mark.parametrize("text, cat, exclude, span", [
    ("Wrench.", "wrench", None, []),
    ("Mallet!", "mallet", None, []),
    ("Spatula, not the plastic one.", "spatula", [{"attributes": {"material": "plastic"}, "category": None}], []),
    ("Torque wrench, handle toward you.", "torque wrench", None, ["handle toward you"]),
    ("Tape. No, glue.", "glue", None, []),
])
def test_a_noun_said_alone_as_a_sentence_is_called_for(text, cat, exclude, span):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert len(q) == 1 and q[0]["action"] == "pick" and q[0]["target"]["category"] == cat
    assert q[0]["target"].get("exclude") == exclude and spans(p.to_json()) == span
    assert q[0]["frame_cue"] == "unspecified"  # "toward you" of the pose is no viewpoint
    assert check(text, p).ok


@pytest.mark.parametrize("text", ["blah", "Sterilize."])
def test_a_stray_word_or_a_verb_alone_is_still_no_program(text):
    assert parse(text, guard=False).error is not None


def test_a_word_known_only_as_the_end_of_a_compound_is_a_noun_after_a_side():
    q = one("set the cap on the left cylinder", guard=False)  # not the table's left + 'cylinder' reported
    assert q["anchors"][0]["category"] == "cylinder" and q["anchor_free"] == [{"relation": "leftmost"}]


# -- narration and plan frames, apologies that correct, span starts, supply names ----------------

@pytest.mark.parametrize("text, action, cat", [
    ("okay so now we're gonna lift the blue crate", "pick", "crate"),
    ("we are going to place the trophy on the shelf", "place", "trophy"),
    ("the next step is to put the lid on the pot", "place", "lid"),
    ("all you have to do is hand me the towel", "pick", "towel"),
    ("what we want to do is grab the ladle", "pick", "ladle"),
])
def test_a_narration_or_plan_frame_is_the_action_it_announces(text, action, cat):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert q[0]["target"].get("category", q[-1]["target"].get("category")) in (cat, None)
    assert q[-1]["action"] == action and cat in [x["target"].get("category") for x in q]
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


@pytest.mark.parametrize("text, cat, attrs", [
    ("Pass the salt, pardon me, the pepper.", "pepper", {}),
    ("take the spade, no hold on, the fork", "fork", {}),
    ("grab the red marker, excuse me, the green marker", "marker", {"color": "green"}),
])
def test_an_apology_or_pause_opens_a_self_correction(text, cat, attrs):
    p = parse(text, guard=False)
    q = one(text, guard=False)
    assert q["target"] == {"category": cat, "attributes": attrs}
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


def test_an_apology_can_correct_a_destination():
    q = one("put it on the cart, strike that, on the shelf", guard=False)
    assert q["anchors"][0]["category"] == "shelf"


@pytest.mark.parametrize("text, span", [
    ("Carry the painting by its frame.", "frame"),
    ("hold the tray with both hands", "both hands"),
    ("take the cable that's all knotted", "all knotted"),
])
def test_a_span_starts_at_its_first_content_word(text, span):
    p = parse(text, guard=False)
    assert spans(p.to_json()) == [span] and check(text, p).ok


@pytest.mark.parametrize("text, cat, count", [
    ("hand me the paper clips", "paper clip", "all"),
    ("grab the rubber band", "rubber band", None),
    ("pass the cotton swab", "cotton swab", None),
    ("take the masking tape", "masking tape", None),
])
def test_a_supply_named_by_a_material_or_state_word_is_one_name(text, cat, count):
    t = one(text, guard=False)["target"]
    assert t["category"] == cat and t.get("count") == count and t["attributes"] == {}


# -- holders named by their contents, late correction markers, remarks of ownership, gold ---------

@pytest.mark.parametrize("text, cat", [("hand me the reel of fishing line", "fishing line reel"),
                                       ("pass the vial of saline", "saline vial")])
def test_a_holder_of_contents_is_named_by_them(text, cat):
    q = one(text, guard=False)
    assert q["target"]["category"] == cat and not spans(q)


@pytest.mark.parametrize("text, attrs", [("hand me the large wrench, the small one I mean", {"size": "small"}),
                                         ("fetch the green bucket, the blue one sorry", {"color": "blue"})])
def test_a_correction_marker_after_the_new_phrase(text, attrs):
    p = parse(text, guard=False)
    q = one(text, guard=False)
    assert q["target"]["attributes"] == attrs and p.to_json()["unparsed"] == [] and check(text, p).ok


def test_a_remark_of_ownership_before_the_command_is_no_restriction():
    p = parse("the red scarf is mine, pass it over", guard=False)
    q = p.to_json()["primitives"]
    assert len(q) == 1 and q[0]["target"] == {"category": "scarf", "attributes": {"color": "red"}}
    assert p.to_json()["unparsed"] == [] and check("the red scarf is mine, pass it over", p).ok
    assert spans(one("take the mug that's hers", guard=False)) == ["hers"]  # a restriction: reported


def test_gold_is_a_colour_of_its_own_near_yellow():
    assert one("grab the gold medal", guard=False)["target"]["attributes"] == {"color": "gold"}
    assert one("grab the golden medal", guard=False)["target"]["attributes"] == {"color": "gold"}


# -- fresh voices: smart speakers, film sets, coaches, service desks, handing to people ---------

@pytest.mark.parametrize("text, action, cat", [
    ("Alexa, put the remote on the shelf", "place", "remote"),
    ("hey Google pass me the charger", "pick", "charger"),
    ("computer, lift the green box", "pick", "box"),
    ("Nurse here: hand me the gauze", "pick", "gauze"),
    ("Thanks for waiting. Please set the parcel on the counter.", "place", "parcel"),
    ("Great job! Now grab the cone nearest you.", "pick", "cone"),
    ("Places everyone! Hand me the clapperboard.", "pick", "clapperboard"),
])
def test_an_addressee_or_a_formula_of_its_own_is_no_object(text, action, cat):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert q[-1]["action"] == action and q[0]["target"]["category"] == cat
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


@pytest.mark.parametrize("text", ["Tray, put it on the shelf", "Mugs: take the red one"])
def test_a_fronted_noun_the_command_points_back_at_is_no_addressee(text):
    p = parse(text, guard=False)
    d = p.to_json()
    named = [q["target"].get("category") for q in d["primitives"]] + spans(d)
    assert p.error is not None or any(w and ("tray" in w or "mug" in w) for w in named)


def test_a_call_that_is_also_a_verb_keeps_its_verb_before_an_object():
    assert parse("Cut the bread", guard=False).error is not None  # no pick of the bread


@pytest.mark.parametrize("text, cat, attrs", [
    ("Give the patient the blue cup", "cup", {"color": "blue"}),
    ("Pass the salt to the lady on the right", "salt", {}),
    ("Toss the ball to the player at the back", "ball", {}),
])
def test_a_person_handed_to_with_what_tells_them_apart_is_no_destination(text, cat, attrs):
    p = parse(text, guard=False)
    q = one(text, guard=False)
    assert q["action"] == "pick" and q["target"] == {"category": cat, "attributes": attrs}
    assert not q["anchors"] and not q["anchor_free"]  # "on the right" is the lady's, not the salt's
    assert check(text, p).ok


def test_a_past_participle_before_the_noun_describes_it():
    q = one("Grab the stacked plates", guard=False)
    assert q["target"]["category"] == "plate" and spans(q) == ["stacked"]


@pytest.mark.parametrize("text, action, cat", [
    ("hand me the remote thing", "pick", "remote"),
    ("shelve the atlas on the bottom shelf", "place", "atlas"),
    ("file the report in the drawer", "place", "report"),
    ("slip the card into the envelope", "place", "card"),
    ("bring over the ladder", "pick", "ladder"),
])
def test_verbs_and_heads_of_everyday_speech(text, action, cat):
    ps = prims(text, guard=False)
    assert ps[-1]["action"] == action and ps[0]["target"]["category"] == cat
    assert check(text, parse(text, guard=False)).ok


def test_how_an_object_is_handed_is_reported_not_a_next_step():
    p = parse("Pass me the knife, handle first", guard=False)
    assert len(p.primitives) == 1 and spans(p.to_json()) == ["handle first"]


# -- real words the vocabulary lacks are not "corrected" into others -----------------------------

@pytest.mark.parametrize("text, cat", [("Lift the painting off the hook", "painting"),
                                       ("set the muffins on the cooling rack, ta", "muffin"),
                                       ("put the hay bale by the gate", "hay bale")])
def test_an_inflected_or_transposed_real_word_is_kept(text, cat):
    ps = prims(text, guard=False)
    assert ps[0]["target"]["category"] == cat
    if "rack" in text:
        assert ps[-1]["anchors"][0]["category"] == "cooling rack"  # not "cooking rack"
    assert check(text, parse(text, guard=False)).ok


# -- an apposition restating the object just named -------------------------------------------

def test_an_apposition_with_the_same_noun_restates_it():
    ps = prims("I'll need the ruler and the pencil, the red pencil", guard=False)
    assert [q["target"] for q in ps] == [{"category": "ruler", "attributes": {}},
                                         {"category": "pencil", "attributes": {"color": "red"}}]
    q = one("put the jug on the stool, the tall stool", guard=False)
    assert q["anchors"][0]["category"] == "stool" and q["anchors"][0]["attributes"] == {"size": "large"}
    ps = prims("grab the red mug, the blue mug", guard=False)  # a clash is another object, as before
    assert [q["target"]["attributes"] for q in ps] == [{"color": "red"}, {"color": "blue"}]


def test_a_one_apposition_before_and_then_a_verb_is_the_object_picked():
    ps = prims("Take the ladle, the small one, and put it in the drawer", guard=False)
    assert ps[0]["target"] == {"category": "ladle", "attributes": {"size": "small"}}
    assert ps[1]["action"] == "place" and ps[1]["target"] == {"ref": "held"}


def test_back_after_a_material_noun_is_the_particle():
    q = one("put the glass back in the cupboard", guard=False)
    assert q["target"]["category"] == "glass" and q["anchor_free"] == [] and q["anchors"][0]["category"] == "cupboard"


def test_a_container_of_contents_is_named_by_them():
    ps = prims("carry the basket of eggs to the counter", guard=False)
    assert ps[0]["target"]["category"] == "egg basket" and ps[-1]["anchors"][0]["category"] == "counter"


# -- punctuation said aloud (dictation) -----------------------------------------------------------

@pytest.mark.parametrize("text, cats, actions", [
    ("put the ladle in the drawer period", ["ladle"], ["place"]),
    ("grab the green towel comma then the red towel full stop", ["towel", "towel"], ["pick", "pick"]),
    ("hand me the tape question mark", ["tape"], ["pick"]),
    ("move the mug to the shelf semicolon then grab the spoon", ["mug", "spoon"], ["place", "pick"]),
])
def test_dictated_punctuation_is_punctuation(text, cats, actions):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert [x["target"].get("category") for x in q if not x["target"].get("ref")] == cats
    assert [x["action"] for x in q if not x["target"].get("ref")] == actions
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


def test_a_punctuation_word_after_a_determiner_is_a_word():
    q = one("grab the sticker on the comma key", guard=False)
    assert q["anchors"][0]["category"] == "comma key"


# -- session 5, after heldout4's first run: crews, someone asked, hedges, handing, corrections --

@pytest.mark.parametrize("text, cat", [
    ("Stand by lights. Take the third lamp from the left.", "lamp"),
    ("Thanks crew. The mirror goes on the dresser.", "mirror"),
    ("Wardrobe, the scarf that's not on the hanger, please.", "scarf"),
    ("Could somebody hand me the tongs?", "tongs"),
    ("Can anyone pass me the ladle", "ladle"),
    ("hmm, I'm not sure, the cup by the toaster maybe?", "cup"),
    ("Grab this one for me.", "object"),
])
def test_crews_someone_asked_and_hedges_are_no_object(text, cat):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert q[0]["target"].get("category") == cat and not q[0]["target"].get("exclude")
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


@pytest.mark.parametrize("text", ["chuck me the towel", "Throw me that ball by the door", "slide me the salt"])
def test_a_place_verb_with_me_hands_over(text):
    q = one(text, guard=False)
    assert q["action"] == "pick" and check(text, parse(text, guard=False)).ok


@pytest.mark.parametrize("text, target", [
    ("Fetch the red bowl, wait, no, the yellow one.", {"category": "bowl", "attributes": {"color": "yellow"}}),
    ("Pass me the small brush, actually, make it the big one.",
     {"category": "brush", "attributes": {"size": "large"}}),
    ("Hand me the breaker bar", {"category": "breaker bar", "attributes": {}}),
    ("grab the whole milk", {"category": "whole milk", "attributes": {}}),
])
def test_stacked_markers_and_make_it_correct_the_phrase(text, target):
    p = parse(text, guard=False)
    assert one(text, guard=False)["target"] == target and check(text, p).ok


def test_a_marker_clause_after_the_new_phrase_corrects_it():
    q = one("Take the fourth plate from the right, the fifth, sorry.", guard=False)
    assert q["anchor_free"] == [{"relation": "rightmost", "rank": 5}]
    assert parse("make it stand on the shelf", guard=False).error is not None  # no correction there


def test_a_gapped_list_member_ending_in_a_verb_word_is_a_noun():
    ps = prims("put the bowl on the mat and the ice pack to its right", guard=False)
    assert ps[-1]["target"].get("category") == "ice pack" or ps[-2]["target"].get("category") == "ice pack"


@pytest.mark.parametrize("text, cat, span", [
    ("Pass me the 5/16 wrench.", "wrench", ["5/16"]),
    ("grab the 2x4 plank on the left", "plank", ["2x4"]),
    ("Hand me the 250 gram jar.", "jar", ["250 gram"]),
    ("fetch the ten pound weight", "weight", ["ten pound"]),
])
def test_a_measure_before_the_noun_is_reported_never_a_count(text, cat, span):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"][0]
    assert q["target"].get("count") is None
    if cat is not None:
        assert q["target"]["category"] == cat and spans(p.to_json()) == span
    assert check(text, p).ok


def test_a_measure_ending_the_phrase_before_a_correction_is_corrected_away():
    q = one("pass me the five kilo, sorry, the red kettlebell", guard=False)
    assert q["target"] == {"category": "kettlebell", "attributes": {"color": "red"}}


@pytest.mark.parametrize("text, target", [
    ("grab the greenish-ish bottle", None),
    ("hand me the red-ish mug", {"category": "mug", "attributes": {"color": "red"}}),
    ("any cup exept the blue one", {"category": "cup", "attributes": {},
                                    "exclude": [{"category": None, "attributes": {"color": "blue"}}]}),
    ("could you fetch the plum", {"category": "plum", "attributes": {}}),
    ("top drawer I mean bottom drawer", None),
])
def test_suffixes_typos_of_negations_and_colour_nouns(text, target):
    p = parse(text, guard=False)
    if target is not None:
        assert one(text, guard=False)["target"] == target
    assert check(text, p).ok


def test_an_unpunctuated_correction_before_a_side():
    q = one("left mug i mean right mug", guard=False)
    assert q["target"]["category"] == "mug" and q["anchor_free"] == [{"relation": "rightmost"}]


def test_a_with_phrase_ending_on_the_object_itself_is_reported_whole():
    q = one("tray with cups on it", guard=False)
    assert q["action"] == "pick" and q["target"]["category"] == "tray" and spans(q) == ["cups on it"]


# -- fresh voices, third pass: kitchens, shops, farms, children --------------------------------

@pytest.mark.parametrize("text, cat", [
    ("Hey there! Would you mind grabbing the rake for me? Thanks a bunch!", "rake"),
    ("Okey dokey, lift the blue crate", "crate"),
    ("Yes chef! Hand me the tongs.", "tongs"),
    ("Chef, the wooden spoon, quick!", "spoon"),
    ("Till three, grab the receipt from the printer", "receipt"),
    ("Attention shoppers, please take the trolley", "trolley"),
    ("Pweese can you get my teddy", "teddy"),
    ("Can ya fetch the watering can", "watering can"),
])
def test_greetings_calls_and_names_before_the_request(text, cat):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert q[0]["target"]["category"] == cat
    assert p.to_json()["unparsed"] == [] and check(text, p).ok


def test_an_owner_named_by_a_possessive_is_reported_and_the_object_kept():
    ps = prims("Put the kitten's bowl next to the sofa", guard=False)
    assert ps[0]["target"]["category"] == "bowl" and "kitten" in spans(parse("Put the kitten's bowl next to the sofa",
                                                                             guard=False).to_json())
    assert one("grab the cabinet's top drawer", guard=False)["target"]["part"] == "top drawer"  # a part, as before


@pytest.mark.parametrize("text, cat, dest", [
    ("Take the fish out of the tank", "fish", "tank"),
    ("Lower the bucket into the well", "bucket", "well"),
])
def test_a_phrase_word_after_a_determiner_is_a_noun(text, cat, dest):
    ps = prims(text, guard=False)
    assert ps[0]["target"]["category"] == cat and ps[-1]["anchors"][0]["category"] == dest


def test_a_noun_used_as_an_unknown_verb_is_no_object():
    assert parse("Wash and box the apples", guard=False).error is not None  # never a pick of a 'box'


@pytest.mark.parametrize("text, dest", [
    ("Put the jug back, no wait, put it in the fridge", "fridge"),
    ("move the plant to the window, sorry, put it on the shelf", "shelf"),
])
def test_an_action_said_again_for_the_same_object_replaces_the_first(text, dest):
    p = parse(text, guard=False)
    q = one(text, guard=False)
    assert q["action"] == "place" and q["anchors"][0]["category"] == dest and check(text, p).ok


@pytest.mark.parametrize("text, cat", [
    ("Team, gather the cones and put them in the bag", "cone"),
    ("Put the teapot on the tray, love", "teapot"),
    ("grab the thing, you know, the thingy by the sink", "object"),
    ("Let me check that for you. Please hand me the voucher.", "voucher"),
    ("Bring the frisbee, good girl", "frisbee"),
    ("Oi, pass the pepper grinder", "pepper grinder"),
])
def test_more_everyday_fillers_and_generic_heads(text, cat):
    p = parse(text, guard=False)
    q = p.to_json()["primitives"]
    assert q[0]["target"]["category"] == cat and p.to_json()["unparsed"] == [] and check(text, p).ok
    assert len([x for x in q if x["target"].get("category")]) == 1  # no second object 'love' / 'thingy'


# ------------------------------------------------------------- session 5 round 2 (own sentences)

@pytest.mark.parametrize("text, cat", [
    ("grab the daisies", "daisy"),
    ("put the cherries in the punnet", "cherry"),
    ("hand me the brushes", "brush"),
    ("move the torches to the crate", "torch"),
    ("pass the cookies", "cookie"),
    ("grab the quiches", "quiche"),
])
def test_unknown_plurals_take_their_regular_singular(text, cat):
    q = prims(text)[0]
    assert q["target"]["category"] == cat and q["target"]["count"] == "all"


@pytest.mark.parametrize("text, cat", [
    ("grab the stapler 4 me", "stapler"),
    ("fetch the glue stick k thx", "glue stick"),
    ("hand me the hairbrush rn pls", "hairbrush"),
    ("k, pass the blue marker ty", "marker"),
    ("give me the lunchbox xx", "lunchbox"),
    ("pass the torch tyvm xoxo", "torch"),
])
def test_texting_sign_offs_are_consumed(text, cat):
    p = parse(text)
    q = one(text)
    assert q["target"]["category"] == cat and spans(p.to_json()) == [] and check(text, p).ok


def test_a_texting_four_before_a_noun_stays_a_count():
    assert one("grab the 4 pens")["target"]["count"] == 4


@pytest.mark.parametrize("text, cat, color", [
    ("put the red rose in the vase", "rose", "red"),
    ("hand me the yellow peach", "peach", "yellow"),
    ("grab the dark plum", None, None),
    ("not the white rose, the other one", "rose", None),
])
def test_a_colour_then_a_colour_noun_is_the_thing_in_that_colour(text, cat, color):
    t = prims(text)[0]["target"]
    if cat is None:
        return
    assert t["category"] == cat and t["attributes"].get("color") == color
    assert " and " not in json.dumps(t)


def test_two_colours_before_a_noun_stay_one_value():
    assert one("grab the pink and white mug")["target"]["attributes"]["color"] == "pink and white"


@pytest.mark.parametrize("text, cat", [
    ("I would ask that you pass the ruler.", "ruler"),
    ("It is requested that the robot move each of the pens into the tray.", "pen"),
    ("The objective is to place the cup on the mat.", "cup"),
    ("The task consists of moving the jar onto the shelf.", "jar"),
    ("You are requested to set the lid on the pot.", "lid"),
    ("Grab the aforementioned mug.", "mug"),
])
def test_formal_request_frames_are_consumed(text, cat):
    p = parse(text)
    assert p.to_json()["primitives"][0]["target"]["category"] == cat
    assert spans(p.to_json()) == [] and check(text, p).ok


@pytest.mark.parametrize("text, cat", [
    ("OFFICE_SCENE2: put the pen in the cup", "pen"),
    ("Episode 7 -- put the spoon in the bowl", "spoon"),
    ("[bridge] put the carrot in the pot", "carrot"),
    ("Trial #3: grab the lime", "lime"),
])
def test_benchmark_scene_labels_are_formatting(text, cat):
    p = parse(text)
    assert p.to_json()["primitives"][0]["target"]["category"] == cat
    assert spans(p.to_json()) == [] and check(text, p).ok


@pytest.mark.parametrize("text, cat, span", [
    ("the cup I gave you earlier", "cup", "gave you earlier"),
    ("the jar I brought in first", "jar", "brought in first"),
    ("grab the towel you dropped", "towel", "dropped"),
    ("the spoon we put down", "spoon", "put down"),
    ("pass the pen I handed you yesterday", "pen", "handed you yesterday"),
])
def test_a_story_of_what_someone_did_earlier_is_reported(text, cat, span):
    p = parse(text)
    q = p.to_json()["primitives"][0]
    assert q["target"]["category"] == cat and span in spans(q) and check(text, p).ok


def test_a_story_clause_ends_before_the_destination_of_a_put():
    q = prims("put the plate I washed on the rack")
    assert q[-1]["anchors"][0]["category"] == "rack" and "washed" in spans(q[0])
    assert all(s == "washed" for x in q for s in spans(x))


@pytest.mark.parametrize("text, cat, dest", [
    ("Having lifted the jar, set it on the tray.", "jar", "tray"),
    ("having picked up the red block, place it on the plate", "block", "plate"),
    ("Having grabbed the sponge, drop it into the bucket.", "sponge", "bucket"),
])
def test_a_perfect_participle_clause_is_the_pick(text, cat, dest):
    p = parse(text)
    q = p.to_json()["primitives"]
    assert q[0]["action"] == "pick" and q[0]["target"]["category"] == cat
    assert q[-1]["anchors"][0]["category"] == dest and check(text, p).ok


@pytest.mark.parametrize("text", [
    "need the stapler asap",
    "The mug ought to be moved to the tray.",
    "Select the leftmost cup relative to my perspective.",
])
def test_coverage_knows_more_formal_and_chat_fillers(text):
    lossless(text)


@pytest.mark.parametrize("text, second, rel", [
    ("put the fork in the jar, then do the same with the knife", "knife", "in"),
    ("Put the lid on the box; subsequently, do the same thing with the cap.", "cap", "on"),
    ("put the pen in the cup, repeat with the pencil", "pencil", "in"),
    ("set the mug on the mat and do likewise for the glass", "glass", "on"),
])
def test_do_the_same_with_x_sends_x_to_the_same_destination(text, second, rel):
    p = parse(text)
    q = p.to_json()["primitives"]
    assert q[-1]["target"].get("category") == second or any(x["target"].get("category") == second for x in q)
    assert q[-1]["anchors"][0] == {"ref": "destination", "relation": rel, "relates": "target"}
    assert check(text, p).ok


@pytest.mark.parametrize("text, side, cue", [
    ("the cup on the left, no, on the right", "rightmost", "unspecified"),
    ("the jar on my left, I mean on my right", "rightmost", "user"),
    ("the one on my left, no, on your left", "leftmost", "robot"),
    ("the tin on the right, sorry, on the left", "leftmost", "unspecified"),
])
def test_a_side_said_again_after_a_marker_replaces_the_side(text, side, cue):
    p = parse(text)
    q = one(text)
    assert q["anchor_free"] == [{"relation": side}] and q["frame_cue"] == cue and check(text, p).ok


@pytest.mark.parametrize("text, cat", [
    ("fish the ring out of the jar", "ring"),
    ("fish out the key from the drawer", "key"),
    ("grab the fish", "fish"),
    ("put the rubber fish in the tub", "fish"),
])
def test_fish_out_is_a_pick_and_the_fish_stays_a_noun(text, cat):
    p = parse(text)
    assert p.to_json()["primitives"][0]["target"]["category"] == cat and check(text, p).ok


@pytest.mark.parametrize("text", [
    "take one of the three pears and put it on the plate",
    "pick either of the two cups",
])
def test_a_partitive_number_restates_the_set(text):
    p = parse(text)
    assert "count" not in p.to_json()["primitives"][0]["target"] and check(text, p).ok


# ------------------------------------------------------------- session 6: verb-final order

def _pick_place(text: str) -> tuple[dict, dict]:
    """The (pick, place) pair of a one-object put: a place of a named object stands for both."""
    p = parse(text)
    q = p.to_json()["primitives"]
    assert check(text, p).ok, check(text, p).describe()
    if len(q) == 1 and q[0]["action"] == "place" and "ref" not in q[0]["target"]:
        return {"action": "pick", "target": q[0]["target"]}, {**q[0], "target": {"ref": "held"}}
    assert [x["action"] for x in q] == ["pick", "place"], q
    return q[0], q[1]


@pytest.mark.parametrize("text, obj, dest, rel", [
    ("Pear, the box into please put.", "pear", "box", "in"),
    ("the spoon, drawer inside put", "spoon", "drawer", "in"),
    ("Mug, tray on top place.", "mug", "tray", "on"),
    ("the towel, under the sink put", "towel", "sink", "under"),
    ("the marker, in the cup put please", "marker", "cup", "in"),
])
def test_a_fronted_object_and_a_postposed_destination_before_a_final_verb(text, obj, dest, rel):
    pick, place = _pick_place(text)
    assert pick["target"]["category"] == obj and place["target"] == {"ref": "held"}
    assert place["anchors"][0]["category"] == dest and place["anchors"][0]["relation"] == rel


@pytest.mark.parametrize("text, obj, dest", [
    ("Lemon take, then it bowl inside put.", "lemon", "bowl"),
    ("the jar grab, then it shelf on top place", "jar", "shelf"),
])
def test_a_pronoun_object_before_a_postposed_destination(text, obj, dest):
    pick, place = _pick_place(text)
    assert pick["target"]["category"] == obj and place["anchors"][0]["category"] == dest


@pytest.mark.parametrize("text, obj, dest", [
    ("The pens, all, into the mug put.", "pen", "mug"),
    ("the forks, all, in the drawer place", "fork", "drawer"),
])
def test_a_fronted_plural_with_a_floating_all_before_a_final_verb(text, obj, dest):
    pick, place = _pick_place(text)
    assert pick["target"] == {"category": obj, "attributes": {}, "count": "all"}
    assert place["anchors"][0]["category"] == dest


@pytest.mark.parametrize("text, obj, dest", [
    ("the kettle, put on the stove", "kettle", "stove"),
    ("That stapler, put in the drawer please.", "stapler", "drawer"),
])
def test_a_fronted_object_of_a_verb_that_names_only_the_destination(text, obj, dest):
    pick, place = _pick_place(text)
    assert pick["target"]["category"] == obj and place["anchors"][0]["category"] == dest


@pytest.mark.parametrize("text, attrs", [
    ("the bowl white take please", {"color": "white"}),
    ("the small green bottle grab", {"color": "green", "size": "small"}),
])
def test_a_plain_verb_final_pick_keeps_its_phrase(text, attrs):
    q = one(text)
    assert q["action"] == "pick" and q["target"]["attributes"] == attrs and not q["unparsed"]


# ------------------------------------------------------------- request frames, "only", "wala"

@pytest.mark.parametrize("text, cat", [
    ("do me a favor and pass the scissors", "scissors"),
    ("Hey, do me a favour, grab the torch.", "torch"),
    ("if you wouldn't mind, hand me the ruler", "ruler"),
    ("If that's alright, take the blue mug.", "mug"),
    ("pick up the sponge when you get a minute, no hurry", "sponge"),
])
def test_favours_and_conditions_of_a_request_are_consumed(text, cat):
    q = one(text)
    assert q["target"]["category"] == cat and not q["unparsed"]
    lossless(text)


@pytest.mark.parametrize("text, cat, attrs", [
    ("fetch the only spoon", "spoon", {}),
    ("grab that lone red apple", "apple", {"color": "red"}),
    ("take the sole green folder", "folder", {"color": "green"}),
])
def test_a_uniqueness_word_after_a_determiner_is_consumed(text, cat, attrs):
    q = one(text)
    assert q["target"] == {"category": cat, "attributes": attrs} and not q["unparsed"]
    lossless(text)


@pytest.mark.parametrize("text, cat, attrs, af", [
    ("biggest wala box please take", "box", {}, [{"relation": "largest"}]),
    ("the blue wala lid", "lid", {"color": "blue"}, []),
    ("hand me the green wala", "object", {"color": "green"}, []),
])
def test_a_wala_after_a_modifier_is_one(text, cat, attrs, af):
    q = one(text)
    assert q["target"] == {"category": cat, "attributes": attrs} and q["anchor_free"] == af and not q["unparsed"]
    lossless(text)


# ------------------------------------------------------------- lists, ellipsis, unsupported actions

def _puts(text: str) -> list[tuple[str, str, str]]:
    """(object, relation, destination) of each put, from the compact place form."""
    p = parse(text)
    assert check(text, p).ok, check(text, p).describe()
    q = p.to_json()["primitives"]
    assert all(x["action"] == "place" and "ref" not in x["target"] for x in q), q
    return [(x["target"]["category"], x["anchors"][0]["relation"],
             x["anchors"][0].get("category") or x["anchors"][0].get("ref")) for x in q]


@pytest.mark.parametrize("text, puts", [
    ("cup, saucer, spoon -> sink", [("cup", "in", "sink"), ("saucer", "in", "sink"), ("spoon", "in", "sink")]),
    ("pen, marker -> drawer", [("pen", "in", "drawer"), ("marker", "in", "drawer")]),
    ("plate, bowl onto the tray", [("plate", "on", "tray"), ("bowl", "on", "tray")]),
])
def test_a_terse_comma_list_before_its_destination(text, puts):
    assert _puts(text) == puts


@pytest.mark.parametrize("text, puts", [
    ("pen into the mug, pencil too", [("pen", "in", "mug"), ("pencil", "in", "destination")]),
    ("lid on the jar. cap as well.", [("lid", "on", "jar"), ("cap", "on", "destination")]),
])
def test_a_terse_object_with_too_takes_the_same_destination(text, puts):
    assert _puts(text) == puts


@pytest.mark.parametrize("text, puts", [
    ("Knife and fork, both in drawer put.", [("knife", "in", "drawer"), ("fork", "in", "drawer")]),
    ("the cup and the plate, put both on the tray", [("cup", "on", "tray"), ("plate", "on", "tray")]),
    ("the scarf and the hat, put them in the basket", [("scarf", "in", "basket"), ("hat", "in", "basket")]),
])
def test_a_fronted_list_is_the_object_of_the_verb_after_it(text, puts):
    assert _puts(text) == puts


@pytest.mark.parametrize("text, span", [
    ("put the candle on the table and light it", "light it"),
    ("take the kettle and fill it", "fill it"),
    ("grab the pan and heat it up", "heat it up"),
])
def test_an_unsupported_action_after_a_supported_one_is_a_top_level_span(text, span):
    p = parse(text)
    d = p.to_json()
    assert spans(d) == [span] and all(not x["unparsed"] for x in d["primitives"])
    assert check(text, p).ok


# ------------------------------------------------------------- attribute phrases, pointing, corrections

@pytest.mark.parametrize("text, cat, attrs", [
    ("hand me the spoon of wood", "spoon", {"material": "wood"}),
    ("fetch the bowl made of glass", "bowl", {"material": "glass"}),
    ("the stool made from wood please", "stool", {"material": "wood"}),
    ("the figure carved out of stone", "figure", {"material": "stone"}),
    ("grab the mug of colour green", "mug", {"color": "green"}),
])
def test_an_attribute_said_after_the_noun_in_a_phrase(text, cat, attrs):
    q = one(text)
    assert q["target"] == {"category": cat, "attributes": attrs} and not q["unparsed"]
    lossless(text)


def test_made_of_an_unknown_material_is_reported_not_a_name():
    q = one("the cup made of gold")
    assert q["target"]["category"] == "cup" and spans(q) == ["made of gold"]
    lossless("the cup made of gold")


@pytest.mark.parametrize("text, cat, anchor", [
    ("jar on the shelf, that one", "jar", "shelf"),
    ("cup on the tray, this one please", "cup", "tray"),
])
def test_a_terse_phrase_pointed_at_is_a_pick_it_describes(text, cat, anchor):
    q = one(text)
    assert q["action"] == "pick" and q["target"]["category"] == cat and q["anchors"][0]["category"] == anchor
    assert q["anchors"][0]["relation"] == "on"
    lossless(text)


@pytest.mark.parametrize("text, cat, attrs, af", [
    ("the left cup, sorry, take the right cup", "cup", {}, [{"relation": "rightmost"}]),
    ("the spoon, no wait, give me the fork", "fork", {}, []),
    ("the big jar, sorry, grab the small one", "jar", {"size": "small"}, []),
    ("Red bowl, sorry, blue bowl take.", "bowl", {"color": "blue"}, []),
])
def test_a_phrase_retracted_before_the_action_with_its_own_object(text, cat, attrs, af):
    q = one(text)
    assert q["target"] == {"category": cat, "attributes": attrs} and q["anchor_free"] == af and not q["unparsed"]
    lossless(text)


# ------------------------------------------------------------- typos of everyday object nouns

@pytest.mark.parametrize("text, cat", [
    ("pass the umbrela", "umbrella"),
    ("grab the headphnes", "headphones"),
    ("take the guitra", "guitar"),
    ("set the recrod on the shelf", "record"),
    ("pick up the plungr", "plunger"),
    ("put teh lamp on the desk", "lamp"),
])
def test_a_typo_of_an_everyday_object_noun_is_corrected(text, cat):
    assert prims(text)[0]["target"]["category"] == cat
    lossless(text)


@pytest.mark.parametrize("text, cat", [
    ("take the hose", "hose"),  # one swap from the plural "hoes": a plural is no correction target
    ("grab the boot", "boot"),
    ("hand me the cable", "cable"),
])
def test_a_real_word_is_never_corrected(text, cat):
    assert one(text)["target"]["category"] == cat


# ------------------------------------------------------------- describing clauses: reported, never objects

@pytest.mark.parametrize("text, cat, span", [
    ("hand me the cup my dad used", "cup", "my dad used"),
    ("grab the toy the kid dropped", "toy", "kid dropped"),
    ("fetch the bottle the baby drinks from", "bottle", "baby drinks from"),
    ("take the mug she washed", "mug", "washed"),
    ("pass the pen grandma always uses", "pen", "grandma always uses"),
])
def test_a_contact_clause_with_a_person_subject_is_reported(text, cat, span):
    q = one(text)
    assert q["target"]["category"] == cat and spans(q) == [span]
    lossless(text)


def test_a_contact_clause_ends_before_the_destination():
    text = "put the plate my mom washed on the rack"
    pick, place = _pick_place(text)
    assert pick["target"]["category"] == "plate" and place["anchors"][0]["category"] == "rack"


@pytest.mark.parametrize("text, cat, span", [
    ("grab the jar holding the buttons", "jar", "holding the buttons"),
    ("take the pot full of soup", "pot", "full of soup"),
    ("fetch the beaker containing the blue liquid", "beaker", "containing the blue liquid"),
    ("the bowl that's got cereal in it", "bowl", "got cereal in it"),
    ("the mug with its logo facing toward the window", "mug", "logo facing toward the window"),
])
def test_a_describing_clause_is_one_span_never_a_second_object(text, cat, span):
    q = one(text)
    assert q["target"]["category"] == cat and spans(q) == [span] and not q["anchors"]
    lossless(text)


def test_a_describing_clause_ends_before_the_destination():
    text = "put the box filled with toys on the shelf"
    p = parse(text)
    q = p.to_json()["primitives"]
    assert q[-1]["anchors"][0]["category"] == "shelf" and spans(p.to_json()) == ["filled with toys"]


@pytest.mark.parametrize("text", [
    "grab the pear between the other two",
    "take the cup between the others",
    "Kindly hand me the stapler only.",
    "the jug on my left, no, your left",
])
def test_coverage_explains_a_middle_set_a_final_only_and_a_restated_viewer(text):
    lossless(text)


# ------------------------------------------------------------- floating quantifiers, side corrections, result states

@pytest.mark.parametrize("text, objs, dest", [
    ("grab the cup and the plate, all put on the tray", ["cup", "plate"], "tray"),
    ("take the spoon and the fork, put both in the drawer", ["spoon", "fork"], "drawer"),
    ("pick up the pen and the ruler, both into the box put", ["pen", "ruler"], "box"),
])
def test_a_floating_quantifier_after_a_pick_list_puts_each(text, objs, dest):
    p = parse(text)
    q = p.to_json()["primitives"]
    assert [x["action"] for x in q] == ["pick", "place"] * len(objs), q
    assert [x["target"]["category"] for x in q[::2]] == objs
    assert all(x["target"] == {"ref": "held"} and x["anchors"][0]["category"] == dest for x in q[1::2])
    assert check(text, p).ok


@pytest.mark.parametrize("text, side, cue", [
    ("the jar on the left no on the right", "rightmost", "unspecified"),
    ("take the bottle on my left no on your left", "leftmost", "robot"),
    ("grab the cup on the right no wait on the left", "leftmost", "unspecified"),
])
def test_an_unpunctuated_correction_of_the_side(text, side, cue):
    q = one(text)
    assert q["anchor_free"] == [{"relation": side}] and q["frame_cue"] == cue and not q["unparsed"]
    lossless(text)


@pytest.mark.parametrize("text", ["glue the lid shut", "Tape the carton shut."])
def test_a_noun_used_as_a_verb_with_a_result_state_is_no_pick(text):
    assert parse(text).primitives == ()


# ------------------------------------------------------------- more request frames, states, quantified pronouns

@pytest.mark.parametrize("text, cat", [
    ("Could you do me a quick favour and pass the ladle?", "ladle"),
    ("If it isn't any trouble, take the blue folder.", "folder"),
    ("Whenever you are free, grab the sponge.", "sponge"),
    ("I was wondering if you could fetch the torch.", "torch"),
    ("would you mind terribly passing the stapler", "stapler"),
])
def test_more_request_frames_are_consumed(text, cat):
    q = one(text)
    assert q["target"]["category"] == cat and not q["unparsed"]
    lossless(text)


@pytest.mark.parametrize("text, cat, span", [
    ("grab the blunt chisel", "chisel", "blunt"),
    ("hand me the unsterile swab", "swab", "unsterile"),
    ("take the scuffed shoe", "shoe", "scuffed"),
])
def test_a_condition_word_is_reported_not_part_of_the_name(text, cat, span):
    q = one(text)
    assert q["target"]["category"] == cat and spans(q) == [span]


def test_a_plus_between_objects_is_and():
    assert _puts("mug + bowl -> sink") == [("mug", "in", "sink"), ("bowl", "in", "sink")]


@pytest.mark.parametrize("text, n", [
    ("grab the two jars and put both of them on the shelf", 2),
    ("pick up the three spoons and put all of them in the drawer", 3),
])
def test_both_of_them_is_the_plural_object(text, n):
    p = parse(text)
    q = p.to_json()["primitives"]
    assert q[0]["target"]["count"] == n and q[1]["target"] == {"ref": "held"} and check(text, p).ok


@pytest.mark.parametrize("text, cat, attrs, span", [
    ("the crate which is made of wood", "crate", {"material": "wood"}, []),
    ("a bowl of the colour yellow", "bowl", {"color": "yellow"}, []),
    ("take the flask with the cap screwed on tightly", "flask", {}, ["cap screwed on tightly"]),
])
def test_more_attribute_and_with_phrases(text, cat, attrs, span):
    q = one(text)
    assert q["target"] == {"category": cat, "attributes": attrs} and spans(q) == span and not q["anchors"]
    lossless(text)


# ------------------------------------------------------------- real words keep their spelling; material / shade nouns

@pytest.mark.parametrize("text, word", [
    ("hand me the coupe", "coupe"),         # one edit from "couple": a real word, never corrected
    ("grab the vintage clock", "vintage"),  # one edit from "vantage"
    ("take the bowel scan print", "bowel"),
])
def test_a_real_word_keeps_its_spelling(text, word):
    d = parse(text).to_json()
    said = json.dumps(d)
    assert word in said and not any(w in said for w in ("couple", "vantage", "\"bowl"))


@pytest.mark.parametrize("text, cat", [
    ("pass the tripdo", "tripod"),
    ("fetch the muddlr", "muddler"),
    ("take the padlcok", "padlock"),
    ("take the scissor", "scissors"),  # a form of the same word
])
def test_a_typo_of_a_known_everyday_noun_or_a_form_is_corrected(text, cat):
    assert one(text)["target"]["category"] == cat


@pytest.mark.parametrize("text, cat", [
    ("hand me the shot glass", "shot glass"),
    ("grab the wine glass", "wine glass"),
    ("pass the dish cloth", "dish cloth"),
])
def test_a_material_noun_ending_a_name_is_its_head(text, cat):
    q = one(text)
    assert q["target"] == {"category": cat, "attributes": {}} and not q["unparsed"]
    lossless(text)


@pytest.mark.parametrize("text, cat, attrs", [
    ("grab a lighter", "lighter", {}),
    ("put the lighter in the drawer", "lighter", {}),
    ("the lighter blue cup", "cup", {"color": "blue"}),
])
def test_a_shade_word_that_names_a_thing_is_a_noun_at_the_phrase_end(text, cat, attrs):
    assert prims(text)[0]["target"] == {"category": cat, "attributes": attrs}


# ------------------------------------------------------------- a set named first, the scene described

@pytest.mark.parametrize("text, cat, attrs, af", [
    ("the spoons, grab the biggest one", "spoon", {}, [{"relation": "largest"}]),
    ("the jars, um, could you take the second one from the right", "jar", {}, [{"relation": "rightmost", "rank": 2}]),
    ("there are three mugs here, take the blue one", "mug", {"color": "blue"}, []),
    ("so there's a bunch of pencils, I want the red one", "pencil", {"color": "red"}, []),
])
def test_a_set_said_first_gives_the_noun_of_the_one_picked(text, cat, attrs, af):
    q = one(text)
    assert q["target"] == {"category": cat, "attributes": attrs} and q["anchor_free"] == af and not q["unparsed"]
    lossless(text)


@pytest.mark.parametrize("text, cat", [
    ("there are two bowls, take the green bowl", "bowl"),
    ("there is a sponge, pass it", "sponge"),
])
def test_a_scene_description_is_no_request(text, cat):
    q = one(text)
    assert q["target"]["category"] == cat and not q["unparsed"]
    lossless(text)


# ------------------------------------------------------------- held nouns, bare 'all', put after a pick list

@pytest.mark.parametrize("text", ["put the held cup on the tray", "slide the grasped jar onto the shelf"])
def test_the_grasped_noun_is_the_held_object(text):
    q = one(text)
    assert q["action"] == "place" and q["target"] == {"ref": "held"}
    lossless(text)


@pytest.mark.parametrize("text, cat", [("grab all cup", "cup"), ("take all spoon from the drawer", "spoon")])
def test_all_before_a_singular_noun_is_all_of_them(text, cat):
    q = prims(text)[0]
    assert q["target"]["category"] == cat and q["target"]["count"] == "all"
    lossless(text)


@pytest.mark.parametrize("text, objs, dest", [
    ("take the spoon and fork and put in the cup", ["spoon", "fork"], "cup"),
    ("grab the cup and the plate and set on the tray", ["cup", "plate"], "tray"),
])
def test_a_put_with_no_object_after_a_coordinated_pick_puts_each(text, objs, dest):
    q = prims(text)
    assert [x["target"].get("category") for x in q[::2]] == objs
    assert all(x["target"] == {"ref": "held"} and x["anchors"][0]["category"] == dest for x in q[1::2])
    lossless(text)


@pytest.mark.parametrize("text, cat", [
    ("do us a favour and hand over the pliers, ta", "pliers"),
    ("oh would you be a gem and pass me the tape", "tape"),
])
def test_favours_asked_for_us_and_endearments(text, cat):
    assert one(text)["target"]["category"] == cat
    lossless(text)


# ------------------------------------------------------------- what the robot holds, said as a statement

@pytest.mark.parametrize("text, dest", [
    ("you are holding the cup, put it in the sink", "sink"),
    ("you have the spoon now, drop it in the bowl", "bowl"),
    ("ok so you've got the blue jar, set it on the shelf", "shelf"),
])
def test_a_statement_of_the_held_object_asks_for_no_pick(text, dest):
    q = one(text)
    assert q["action"] == "place" and q["target"] == {"ref": "held"} and q["anchors"][0]["category"] == dest
    lossless(text)


def test_a_fronted_list_after_a_filler_clause():
    assert _puts("um, the cup and the, uh, the saucer, both of those go on the tray") == [
        ("cup", "on", "tray"), ("saucer", "on", "tray")]


# ------------------------------------------------------------- restarted actions, late markers, progressive stories

@pytest.mark.parametrize("text, cat, dest", [
    ("put the pear, no wait, sorry, I meant the plum, put the plum in the bowl", "plum", "bowl"),
    ("put the cup, put the cup on the shelf", "cup", "shelf"),
    ("set the jar down, set it on the tray", "jar", "tray"),
])
def test_an_action_said_again_with_its_destination_is_one_put(text, cat, dest):
    pick, place = _pick_place(text)
    assert pick["target"]["category"] == cat and place["anchors"][0]["category"] == dest


@pytest.mark.parametrize("text, side, cue", [
    ("the plate on my left, well, your left actually", "leftmost", "robot"),
    ("the mug on your right, well, my right actually", "rightmost", "user"),
])
def test_a_side_restated_with_well_and_a_late_actually(text, side, cue):
    q = one(text)
    assert q["anchor_free"] == [{"relation": side}] and q["frame_cue"] == cue and not q.get("frame_conflict")
    lossless(text)


@pytest.mark.parametrize("text, cat, span", [
    ("the glass the kid was drinking out of", "glass", "kid was drinking out of"),
    ("the cup my son was using", "cup", "my son was using"),
])
def test_a_contact_clause_with_an_auxiliary(text, cat, span):
    q = one(text)
    assert q["target"]["category"] == cat and spans(q) == [span]
    lossless(text)


# ------------------------------------------------------------- heldout8 safety classes (own sentences)

@pytest.mark.parametrize("text, cat", [("grab the toy robot", "toy robot"), ("pass me the tin robot", "tin robot")])
def test_robot_ending_a_name_is_the_thing_not_the_addressee(text, cat):
    assert one(text)["target"]["category"] == cat
    lossless(text)


@pytest.mark.parametrize("text", ["hey robot, grab the cup", "pass me the cup, robot"])
def test_robot_as_the_addressee_stays_a_filler(text):
    assert one(text)["target"]["category"] == "cup"


@pytest.mark.parametrize("text, cat", [
    ("take the jar, sorry i am clumsy", "jar"),
    ("grab the blue stapler please, sorry im terrible with names", "stapler"),
])
def test_an_apology_about_the_speaker_is_no_second_object(text, cat):
    q = one(text)
    assert q["target"]["category"] == cat
    lossless(text)


@pytest.mark.parametrize("text, cat", [
    ("spoon rest nearest the sink", "spoon rest"),
    ("soap dish closest to you", "soap dish"),
])
def test_a_bare_name_ending_in_a_verb_word_before_a_superlative(text, cat):
    q = one(text)
    assert q["action"] == "pick" and q["target"]["category"] == cat
    lossless(text)

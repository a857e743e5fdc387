"""Unit tests of the offline parser, one group per construction the issue names.

Each test states the expected structure of a short instruction; the compositional test at
the end builds instructions from random choices of verb, attributes, noun, relation and
anchor (seeded) and checks the parse recovers every choice, so the parser is exercised on
sentences no table lists.
"""

from __future__ import annotations

import random

import pytest

from refguard.language import OfflineParser, Program, parse
from refguard.language.query import RELATIONS

from lang_kit import one, prims


def anchors(p: dict) -> list[tuple]:
    return [(a["category"], a["relation"], a["relates"]) for a in p["anchors"]]


def af(p: dict) -> list[str]:
    return [a["relation"] for a in p["anchor_free"]]


# ---------------------------------------------------------------------------- templates S1-S6

def test_s1_pick_and_place_next_to():
    p = one("Pick the banana.")
    assert p["action"] == "pick" and p["target"] == {"category": "banana", "attributes": {}}
    assert p["constraints"] == ["graspable"] and p["anchors"] == [] and p["frame_cue"] == "unspecified"
    p = one("Place the lemon next to the plate.")
    assert p["action"] == "place" and p["target"]["category"] == "lemon"
    assert anchors(p) == [("plate", "next_to", "target")] and p["constraints"] == ["placeable"]


def test_s2_duplicate_target_templates():
    assert anchors(one("Pick the carrot next to the bowl.")) == [("bowl", "next_to", "target")]
    assert anchors(one("Pick the apple closest to the mug.")) == [("mug", "closest_to", "target")]


def test_s3_joint_target_anchor_and_container_chain():
    p = one("Place the bell pepper into the bowl near the cup.")
    assert p["target"]["category"] == "bell pepper"
    assert anchors(p) == [("bowl", "in", "target"), ("cup", "near", 0)]
    assert p["constraints"] == ["containment"]


def test_s4_frame_conditioned_templates():
    p = one("Pick the pepper left of the can from the robot's perspective.")
    assert anchors(p) == [("can", "left_of", "target")] and p["frame_cue"] == "robot"
    p = one("Pick the pepper on my left of the can.")
    assert anchors(p) == [("can", "left_of", "target")] and p["frame_cue"] == "user"
    p = one("Place the tomato to the right of the plate from the camera view.")
    assert p["action"] == "place" and anchors(p) == [("plate", "right_of", "target")] and p["frame_cue"] == "camera"


@pytest.mark.parametrize("text, error", [
    ("", "empty instruction"),
    ("   ", "empty instruction"),
    ("?!", "empty instruction"),
    ("blorp the banana", "no action verb found"),
    ("blah", "no action verb found"),
    ("pick up the", "no target object found"),
    ("put", "no destination found for 'put'"),
    ("place the cup", "no destination found for 'place'"),
])
def test_s6_missing_target_or_anchor_gives_error(text, error):
    p = parse(text)
    assert p.primitives == () and p.error == error and not p.ok


# ---------------------------------------------------------------------------- polite forms, verbs

@pytest.mark.parametrize("text", [
    "Could you pick the cup?", "please grab the cup", "I need the cup.", "Hand me the cup, please.",
    "Would you mind fetching the cup?", "Can you please get me the cup", "I'd like the cup.",
    "I want you to take the cup.", "Go ahead and lift the cup.", "Bring me the cup.", "Kindly retrieve the cup.",
])
def test_polite_and_indirect_picks(text):
    p = one(text)
    assert (p["action"], p["target"]["category"]) == ("pick", "cup")


@pytest.mark.parametrize("verb", ["pick", "pick up", "grab", "take", "get", "fetch", "lift", "grasp", "snatch",
                                  "retrieve", "collect", "hold"])
def test_pick_verbs(verb):
    assert one(f"{verb} the apple")["action"] == "pick"


@pytest.mark.parametrize("verb", ["place", "put", "drop", "set", "move", "lay", "stack", "position", "deposit",
                                  "put down", "set down"])
def test_place_verbs(verb):
    p = one(f"{verb} the apple on the plate")
    assert p["action"] == "place" and p["target"]["category"] == "apple" and anchors(p) == [("plate", "on", "target")]


@pytest.mark.parametrize("text, relation", [("Move the cup to the bowl", "in"), ("Move the cup to the basket", "in"),
                                            ("Move the cup to the tray", "on"), ("Move the cup to the plate", "on"),
                                            ("Move the cup to the laptop", "near"), ("Put the cup to the mug", "in")])
def test_move_to_uses_the_lexicon_kind(text, relation):
    assert anchors(one(text)) == [(text.rsplit(" ", 1)[1], relation, "target")]


def test_get_out_of_is_a_pick_with_an_in_anchor():
    for text in ("get the apple out of the bowl", "take the apple out of the bowl", "take the apple from the bowl"):
        p = one(text)
        assert p["action"] == "pick" and anchors(p) == [("bowl", "in", "target")], text
    assert anchors(one("take the apple off the plate")) == [("plate", "on", "target")]


def test_pick_verb_with_destination_becomes_place():
    for text in ("Take the lemon to the bowl", "Bring the cup over to the tray", "Lift the block onto the box"):
        assert one(text)["action"] == "place", text


def test_place_with_explicit_target_is_one_primitive():
    p = one("Place the cup next to the plate")
    assert p["target"] == {"category": "cup", "attributes": {}}


def test_place_with_source_or_target_locative_expands_to_pick_and_place():
    ps = prims("Move the yellow pepper from the plate to the basket.")
    assert [p["action"] for p in ps] == ["pick", "place"]
    assert anchors(ps[0]) == [("plate", "on", "target")] and ps[1]["target"] == {"ref": "held"}
    assert anchors(ps[1]) == [("basket", "in", "target")]
    ps = prims("Put the leftmost cup on the tray.")
    assert af(ps[0]) == ["leftmost"] and ps[1]["target"] == {"ref": "held"} and af(ps[1]) == []


# ---------------------------------------------------------------------------- sequences, pronouns

@pytest.mark.parametrize("text", [
    "Pick the apple and put it in the bowl.", "Pick the apple then put it in the bowl.",
    "Pick the apple and then put it in the bowl.", "Pick the apple, after that put it in the bowl.",
    "Pick the apple, put it in the bowl.", "Pick the apple. Put it in the bowl.",
    "pick up the apple put it in the bowl", "First pick the apple; afterwards put it in the bowl.",
    "Pick up the apple and put them in the bowl.",
])
def test_sequence_connectors_and_pronouns(text):
    ps = prims(text)
    assert [p["action"] for p in ps] == ["pick", "place"]
    assert ps[0]["target"]["category"] == "apple" and ps[1]["target"] == {"ref": "held"}
    assert anchors(ps[1]) == [("bowl", "in", "target")] and ps[1]["constraints"] == ["containment"]


def test_long_sequence_of_six():
    ps = prims("Take the peach, set it on the plate, grab the pear, put it on the plate too, "
               "then pick the plum and drop it in the bowl.")
    assert [p["action"] for p in ps] == ["pick", "place"] * 3
    assert [p["target"].get("category") for p in ps[::2]] == ["peach", "pear", "plum"]


def test_lists_and_gapping():
    assert [p["target"]["category"] for p in prims("Get the apple, the pear and the orange.")] == \
        ["apple", "pear", "orange"]
    ps = prims("Put the lemon in the bowl and the lime on the plate.")
    assert [(p["target"]["category"], anchors(p)[0][1]) for p in ps] == [("lemon", "in"), ("lime", "on")]
    ps = prims("Put the apple and the pear in the bowl.")
    assert [anchors(p) for p in ps] == [[("bowl", "in", "target")]] * 2


def test_pronoun_after_a_place_refers_to_the_placed_object():
    ps = prims("Move the cup to the tray, then put it next to the plate.")
    assert ps[1]["target"] == {"category": "cup", "attributes": {}}


def test_one_takes_the_latest_category():
    ps = prims("Pick up the red cup, then pick up the blue one.")
    assert ps[1]["target"] == {"category": "cup", "attributes": {"color": "blue"}}
    ps = prims("Lift the yellow block and place it on top of the red one.")
    assert ps[1]["anchors"][0]["category"] == "block" and ps[1]["anchors"][0]["attributes"] == {"color": "red"}


def test_fronted_noun_phrase_is_the_antecedent():
    assert one("The apple near the bowl - pick it up.")["target"]["category"] == "apple"
    assert anchors(one("Hey robot, the orange closest to the bowl please, grab it.")) == \
        [("bowl", "closest_to", "target")]


# ---------------------------------------------------------------------------- relations

@pytest.mark.parametrize("phrase, relation", [
    ("near", "near"), ("close to", "near"), ("by", "near"), ("around", "near"),
    ("next to", "next_to"), ("beside", "next_to"), ("alongside", "next_to"), ("adjacent to", "next_to"),
    ("closest to", "closest_to"), ("nearest to", "closest_to"), ("nearest", "closest_to"),
    ("farthest from", "farthest_from"), ("furthest from", "farthest_from"),
    ("on", "on"), ("on top of", "on"), ("upon", "on"),
    ("in", "in"), ("inside", "in"), ("within", "in"), ("out of", "in"),
    ("under", "under"), ("below", "under"), ("beneath", "under"), ("underneath", "under"),
    ("left of", "left_of"), ("to the left of", "left_of"), ("on the left of", "left_of"),
    ("on the left-hand side of", "left_of"),
    ("right of", "right_of"), ("to the right of", "right_of"), ("on the right of", "right_of"),
    ("in front of", "in_front_of"), ("behind", "behind"), ("at the back of", "behind"), ("in back of", "behind"),
])
def test_relation_synonyms(phrase, relation):
    assert anchors(one(f"pick the cup {phrase} the box")) == [("box", relation, "target")]


def test_every_relation_is_reachable():
    seen = set()
    for phrase in ("near", "next to", "closest to", "farthest from", "on", "in", "under", "left of", "right of",
                   "in front of", "behind"):
        seen.add(one(f"pick the cup {phrase} the box")["anchors"][0]["relation"])
    seen.add(one("pick the cup between the box and the bowl")["anchors"][0]["relation"])
    for phrase in ("bigger than", "smaller than", "taller than", "shorter than"):
        seen.add(one(f"pick the cup that is {phrase} the box")["anchors"][0]["relation"])
    assert seen == set(RELATIONS)


def test_between_gives_two_anchors():
    p = one("Pick the cup between the plate and the bowl.")
    assert anchors(p) == [("plate", "between", "target"), ("bowl", "between", "target")]
    p = one("please fetch the bottle in between the two cups")
    assert anchors(p) == [("cup", "between", "target"), ("cup", "between", "target")]


def test_anchor_chains_and_conjunctions():
    assert anchors(one("Pick the red apple next to the bowl near the plate.")) == \
        [("bowl", "next_to", "target"), ("plate", "near", 0)]
    assert anchors(one("Pick the cup next to the bowl which is near the plate.")) == \
        [("bowl", "next_to", "target"), ("plate", "near", 0)]
    assert anchors(one("Pick the cup near the bowl and left of the plate.")) == \
        [("bowl", "near", "target"), ("plate", "left_of", "target")]
    assert anchors(one("place the pear into the blue bowl near the mug")) == \
        [("bowl", "in", "target"), ("mug", "near", 0)]


def test_negated_relation_is_a_negated_anchor():
    assert one("Pick the lemon that is not in the bowl.")["anchors"] == [
        {"category": "bowl", "attributes": {}, "relation": "in", "relates": "target", "negated": True}]


# ---------------------------------------------------------------------------- anchor-free

@pytest.mark.parametrize("text, expected, frame", [
    ("Pick the leftmost cup.", "leftmost", "unspecified"),
    ("Pick the left-most cup.", "leftmost", "unspecified"),
    ("Grab the cup on my left.", "leftmost", "user"),
    ("Pick the cup on the left.", "leftmost", "unspecified"),
    ("pick the one on the left side", None, None),
    ("Pick the left cup.", "leftmost", "unspecified"),
    ("Take the mug on the right side.", "rightmost", "unspecified"),
    ("Pick the middle bowl.", "middle", "unspecified"),
    ("Pick up the apple in the middle.", "middle", "unspecified"),
    ("Get the box in the centre.", "center", "unspecified"),
    ("Pick the front cup", "frontmost", "unspecified"),
    ("Take the bottle at the back.", "backmost", "unspecified"),
    ("Pick the block closest to me.", "frontmost", "user"),
    ("Pick up the lime that's closest to me.", "frontmost", "user"),
    ("Grab the cup in front of you.", "frontmost", "robot"),
    ("Take the cup on the far right.", "rightmost", "unspecified"),
    ("Grab the cup on your left side.", "leftmost", "robot"),
])
def test_anchor_free_constraints(text, expected, frame):
    if expected is None:  # "the one ..." with no category: generic object
        p = one(text)
        assert p["target"]["category"] == "object" and af(p) == ["leftmost"]
        return
    p = one(text)
    assert af(p) == [expected] and p["anchors"] == [] and p["frame_cue"] == frame


def test_table_regions_are_region_phrases():
    # schema change (issue 9): a table region is a phrase {table, region}, relation "on"
    for text, region in (("Pick the cup on the left side of the table.", "left"),
                         ("Get the box in the center of the table.", "center"),
                         ("take the block from the middle of the table", "center"),
                         ("grab the bowl from the table center", "center"),
                         ("lift the mug at the back left corner of the table", "back_left")):
        p = one(text)
        assert p["anchors"] == [{"category": "table", "attributes": {}, "region": region, "relation": "on",
                                 "relates": "target"}] and af(p) == [], text
    ps = prims("Place the cup on the left side of the table.")
    assert ps[-1]["anchors"][0]["region"] == "left" and af(ps[-1]) == []


def test_destination_adjective_goes_to_the_place_primitive():
    p = one("Put the spoon in the left bowl.")
    assert anchors(p) == [("bowl", "in", "target")] and af(p) == ["leftmost"]


# ---------------------------------------------------------------------------- attributes, nouns

def test_colour_size_material_attributes():
    assert one("Pick the small red pepper")["target"] == {"category": "pepper",
                                                         "attributes": {"color": "red", "size": "small"}}
    assert one("Pick the grey ball")["target"]["attributes"] == {"color": "gray"}
    assert one("Pick the yellow and white box")["target"]["attributes"] == {"color": "yellow and white"}
    assert one("Pick the tiny crimson tomato")["target"]["attributes"] == {"color": "red", "size": "small"}
    assert one("Pick the big bowl")["target"]["attributes"] == {"size": "large"}
    assert one("Pick the wooden spoon")["target"]["attributes"] == {"material": "wood"}
    assert one("Put the glass bottle on the shelf")["target"] == {"category": "bottle",
                                                                  "attributes": {"material": "glass"}}
    # schema (issue 9): only colour / size / material are attributes; other modifiers are reported
    p = parse("Pick the ripe banana")
    assert p.primitives[0].target.attributes == () and [u.text for u in p.unparsed] == ["ripe"]


def test_colour_words_that_are_nouns():
    assert one("Pick the orange")["target"] == {"category": "orange", "attributes": {}}
    assert one("Pick the orange bowl")["target"] == {"category": "bowl", "attributes": {"color": "orange"}}
    assert one("Pick the glass")["target"]["category"] == "glass"


@pytest.mark.parametrize("plural, singular", [("peppers", "pepper"), ("tomatoes", "tomato"), ("knives", "knife"),
                                              ("boxes", "box"), ("strawberries", "strawberry"), ("glasses", "glass"),
                                              ("bell peppers", "bell pepper"), ("dishes", "dish")])
def test_plurals_become_singular(plural, singular):
    assert one(f"pick up the {plural}")["target"]["category"] == singular


def test_compounds_and_unknown_nouns():
    assert one("Pick the coffee mug")["target"]["category"] == "coffee mug"
    assert one("Pick the cutting board")["target"]["category"] == "cutting board"
    assert one("Pick up the stapler beside the notebook.")["target"]["category"] == "stapler"
    assert one("Put the toy car in the box")["target"]["category"] == "toy car"
    assert one("Grab the thing near the plate")["target"]["category"] == "object"


def test_with_phrases_are_skipped():
    p = one("Pick the cup with the blue lid near the sink.")
    assert p["target"] == {"category": "cup", "attributes": {}} and anchors(p) == [("sink", "near", "target")]


# ---------------------------------------------------------------------------- frame cues

@pytest.mark.parametrize("cue, frame", [
    ("from the robot's perspective", "robot"), ("from your view", "robot"), ("from the robot's side", "robot"),
    ("from your point of view", "robot"),
    ("from my point of view", "user"), ("from where I'm standing", "user"), ("from my side", "user"),
    ("as I see it", "user"), ("from my perspective", "user"),
    ("from the camera view", "camera"), ("as seen by the camera", "camera"), ("in the image", "camera"),
    ("in the picture", "camera"), ("from the camera's perspective", "camera"),
])
def test_frame_cue_phrases(cue, frame):
    for text in (f"Pick the cup left of the bowl {cue}.", f"{cue.capitalize()}, pick the cup left of the bowl."):
        p = one(text)
        assert p["frame_cue"] == frame and anchors(p) == [("bowl", "left_of", "target")], text


@pytest.mark.parametrize("text, frame", [("pick the cup on your left", "robot"), ("pick the cup to my right", "user"),
                                         ("pick the cup to your left of the bowl", "robot"),
                                         ("pick the cup to the robot's left of the bowl", "robot"),
                                         ("pick the cup to the camera's right of the bowl", "camera")])
def test_inline_frame_cues(text, frame):
    assert one(text)["frame_cue"] == frame


def test_cue_stated_once_applies_to_every_primitive():
    ps = prims("From my point of view, pick the cup left of the bowl, place it right of the plate, "
               "then take the mug in front of the box.")
    assert [p["frame_cue"] for p in ps] == ["user"] * 3
    ps = prims("Lift the tomato behind the bowl, then place it to the left of the plate from the camera view.")
    assert [p["frame_cue"] for p in ps] == ["camera"] * 2


def test_no_cue_is_unspecified():
    assert {p["frame_cue"] for p in prims("pick the cup left of the bowl and put it right of the plate")} == \
        {"unspecified"}


# ---------------------------------------------------------------------------- robustness, misc

def test_typos_are_corrected_conservatively():
    assert one("Put the tomatoe in the bowl.") == one("Put the tomato in the bowl.")
    assert one("grabb the lemmon")["target"]["category"] == "lemon"
    assert one("pick the carot")["target"]["category"] == "carrot"
    assert one("pick the straberry")["target"]["category"] == "strawberry"
    assert [p["action"] for p in prims("Pikc up the blue cup and palce it on the tray.")] == ["pick", "place"]
    assert one("grab teh banana")["target"]["category"] == "banana"
    # real words one edit from the vocabulary are left alone
    for word in ("cable", "sauce", "bowel", "clock", "stone"):
        assert one(f"pick the {word}")["target"]["category"] == word
    assert one("pick up the salad dressing")["target"]["category"] == "salad dressing"


def test_passive_and_want_forms():
    p = one("The apple should go in the bowl.")
    assert p["action"] == "place" and anchors(p) == [("bowl", "in", "target")]
    assert one("The cup needs to be placed on the tray.")["action"] == "place"
    assert one("I want the cup on the tray.")["action"] == "place"
    assert one("I want the cup that is on the tray.")["action"] == "pick"


def test_non_string_input():
    p = OfflineParser().parse(None)  # type: ignore[arg-type]
    assert p.primitives == () and "string" in p.error


def test_very_long_input_is_cut_at_a_clause_boundary():
    p = OfflineParser(max_words=60).parse(" ".join(["pick the cup and put it in the bowl"] * 30))
    assert p.ok and all(q.action in ("pick", "place") for q in p.primitives)


def test_max_words_is_validated():
    with pytest.raises(ValueError, match="max_words"):
        OfflineParser(max_words=0)


def test_deterministic_and_json_round_trip():
    text = "Pick the red pepper near the cup, and place it onto the plate from my view."
    a, b = parse(text), parse(text)
    assert a == b
    assert Program.from_json(a.to_json()) == a


def test_spec_example_exactly():
    got = parse("Pick the red pepper near the cup, and place it onto the plate.").to_json()
    assert got == {
        "instruction": "Pick the red pepper near the cup, and place it onto the plate.",
        "primitives": [
            {"action": "pick", "target": {"category": "pepper", "attributes": {"color": "red"}},
             "anchors": [{"category": "cup", "attributes": {}, "relation": "near", "relates": "target"}],
             "anchor_free": [], "frame_cue": "unspecified", "constraints": ["graspable"], "unparsed": []},
            {"action": "place", "target": {"ref": "held"},
             "anchors": [{"category": "plate", "attributes": {}, "relation": "on", "relates": "target"}],
             "anchor_free": [], "frame_cue": "unspecified", "constraints": ["support"], "unparsed": []}],
        "error": None, "unparsed": []}


# ---------------------------------------------------------------------------- compositional generality

_VERBS_PICK = ["pick", "pick up", "grab", "take", "fetch", "lift", "get", "could you grab", "please pick up",
               "I need you to take"]
_VERBS_PLACE = ["put", "place", "drop", "set", "move"]
_NOUNS = ["apple", "banana", "mug", "bowl", "bottle", "spoon", "lemon", "stapler", "toy", "block", "can", "sponge"]
_COLOURS = [None, "red", "green", "blue", "yellow", "black", "white"]
_RELS = {"near": "near", "next to": "next_to", "beside": "next_to", "closest to": "closest_to",
         "farthest from": "farthest_from", "under": "under", "to the left of": "left_of",
         "to the right of": "right_of", "in front of": "in_front_of", "behind": "behind", "on top of": "on",
         "inside": "in"}
_DESTS = {"into": "in", "onto": "on", "next to": "next_to", "behind": "behind", "to the left of": "left_of"}
_CUES = {None: "unspecified", "from my point of view": "user", "from the robot's perspective": "robot",
         "from the camera view": "camera"}


def _np(rng: random.Random) -> tuple[str, str, str | None]:
    noun, colour = rng.choice(_NOUNS), rng.choice(_COLOURS)
    return (f"the {colour} {noun}" if colour else f"the {noun}"), noun, colour


@pytest.mark.parametrize("seed", range(4))
def test_random_compositions_are_recovered(seed):
    rng = random.Random(seed)
    for _ in range(150):
        t_text, t_noun, t_col = _np(rng)
        a_text, a_noun, a_col = _np(rng)
        rel = rng.choice(list(_RELS))
        cue = rng.choice(list(_CUES))
        text = f"{rng.choice(_VERBS_PICK)} {t_text} {rel} {a_text}"
        two = rng.random() < 0.5
        if two:
            d_text, d_noun, d_col = _np(rng)
            dest = rng.choice(list(_DESTS))
            text += f"{rng.choice([' and', ', then', ' and then', '. after that,'])} " \
                    f"{rng.choice(_VERBS_PLACE)} it {dest} {d_text}"
        if cue:
            text += f" {cue}"
        ps = prims(text)
        assert len(ps) == (2 if two else 1), text
        p = ps[0]
        assert p["action"] == "pick" and p["target"]["category"] == t_noun, text
        assert p["target"]["attributes"].get("color") == t_col, text
        assert [(a["category"], a["relation"], a["attributes"].get("color")) for a in p["anchors"]] == \
            [(a_noun, _RELS[rel], a_col)], text
        assert p["frame_cue"] == _CUES[cue], text
        if two:
            q = ps[1]
            assert q["action"] == "place" and q["target"] == {"ref": "held"}, text
            assert [(a["category"], a["relation"]) for a in q["anchors"]] == [(d_noun, _DESTS[dest])], text
            assert q["frame_cue"] == _CUES[cue], text


# ============================================================================ issue 9 classes
# Each test below names the class of language it covers; instructions are written in varied
# human phrasing (fragments, fillers, typos), not only in template form.

def spans(text: str) -> list[str]:
    return [u.text for u in parse(text).unparsed]


def afr(p: dict) -> list[tuple[str, int]]:
    return [(a["relation"], a.get("rank", 1)) for a in p["anchor_free"]]


# ---------------------------------------------------------------------------- 1. spans, unparsed

def test_spans_point_into_the_original_text_through_normalisation():
    text = "Don't grab the robot's LEFT-most cup, it's the yellow-white one \u2014 please!"
    from refguard.language.parser import normalise_spans
    for w, a, b in normalise_spans(text):
        assert 0 <= a <= b <= len(text)
        piece = text[a:b].lower()
        assert w in piece or piece in ("don't", "it's", "\u2014") or w == "leftmost", (w, piece)
    p = parse("Pikc the cup wiht the chiped rim")  # typos keep the typed word's span
    for u in p.unparsed:
        assert p.instruction[u.start:u.end] == u.text


@pytest.mark.parametrize("text, expected", [
    ("could you please carefully pick up the cup for me, thanks", []),
    ("hey robot, now gently put the apple in the bowl", []),
    ("pick the cup upside down", ["upside down"]),
    ("pick up the mug with the handle facing me", ["handle facing me"]),
    ("take the chipped mug", ["chipped"]),
    ("grab the dirty plate please", ["dirty"]),
    ("put the bowl in the back corner", ["corner"]),
    ("put the mug in the microwave and close it", ["close it"]),
])
def test_unparsed_words_are_reported_and_fillers_consumed(text, expected):
    p = parse(text)
    assert p.ok, p.error
    assert [u.text for u in p.unparsed] == expected
    for u in p.unparsed:
        assert text[u.start:u.end] == u.text


def test_unparsed_span_sits_on_the_primitive_of_its_clause():
    p = parse("pick up the striped block and put it on the plate")
    assert [u.text for u in p.primitives[0].unparsed] == ["striped"] and p.primitives[1].unparsed == ()
    p = parse("put the cup on the plate that has crumbs on it")
    assert [u.text for u in p.primitives[-1].unparsed] == ["crumbs on it"]
    # an action the parser does not know, after a supported one: a top-level span only
    p = parse("put the bowl on the plate and then turn off the stove")
    assert all(q.unparsed == () for q in p.primitives) and spans(p.instruction) == ["turn off the stove"]


def test_unknown_verb_alone_is_still_an_error():
    for text in ("blorp the banana", "open the top drawer of the cabinet", "can you open the microwave for me",
                 "wipe the table and put the cup in the bowl"):
        p = parse(text)
        assert p.primitives == () and p.error and "no action verb found" in p.error, text


# ---------------------------------------------------------------------------- 2. open noun phrases

@pytest.mark.parametrize("text, category, attrs", [
    ("pick up the alphabet soup", "alphabet soup", {}),
    ("grab the cream cheese box please", "cream cheese box", {}),
    ("put the bbq sauce in the basket", "bbq sauce", {}),
    ("take the salad dressing", "salad dressing", {}),
    ("hand me the salt shaker", "salt shaker", {}),
    ("get the pepper shaker", "pepper shaker", {}),
    ("lift the moka pot", "moka pot", {}),
    ("pick up the wine bottle", "wine bottle", {}),
    ("pick the red bell pepper", "bell pepper", {"color": "red"}),
    ("grab the yellow and white mug", "mug", {"color": "yellow and white"}),
    ("grab the yellow-white mug", "mug", {"color": "yellow and white"}),
    ("the wooden cabinet, grab it", "cabinet", {"material": "wood"}),
    ("pick up the zorblax", "zorblax", {}),  # open vocabulary: unknown nouns are nouns
    ("take the flurble widget near the cup", "flurble widget", {}),
    ("pick up a box of cereal", "cereal box", {}),
])
def test_open_noun_phrases(text, category, attrs):
    p = prims(text)[0]
    assert p["target"]["category"] == category and p["target"]["attributes"] == attrs, p
    assert parse(text).unparsed == ()


# ---------------------------------------------------------------------------- 3. ordinals, ranks

@pytest.mark.parametrize("text, expected, frame", [
    ("pick the second cup from the left", [("leftmost", 2)], "unspecified"),
    ("grab the, um, third mug from the right", [("rightmost", 3)], "unspecified"),
    ("the third blue block from your right, grab it", [("rightmost", 3)], "robot"),
    ("second mug from my right please", [("rightmost", 2)], "user"),
    ("pick up the third closest yellow block", [("frontmost", 3)], "unspecified"),
    ("take the last bowl", [("last", 1)], "unspecified"),
    ("the first cup", [("first", 1)], "unspecified"),
    ("grab the second cup", [("first", 2)], "unspecified"),
    ("pick up the second to last cup on the right", [("rightmost", 2)], "unspecified"),
    ("take the 2nd leftmost apple", [("leftmost", 2)], "unspecified"),
    ("pick the middle bowl", [("middle", 1)], "unspecified"),
    ("get the, uh, biggest apple", [("largest", 1)], "unspecified"),
    ("the bigger of the two bowls, pick it", [("largest", 1)], "unspecified"),
    ("take the smaller of the cups", [("smallest", 1)], "unspecified"),
    ("the taller one of the two cups", [("tallest", 1)], "unspecified"),
])
def test_ordinals_ranks_middle_and_size_superlatives(text, expected, frame):
    p = one(text)
    assert afr(p) == expected and p["frame_cue"] == frame, p
    assert "count" not in p["target"]


def test_ranked_relational_superlative_and_comparatives():
    p = one("grab the second closest apple to the bowl")
    assert p["anchors"] == [{"category": "bowl", "attributes": {}, "relation": "closest_to", "relates": "target",
                             "rank": 2}]
    p = one("Pick up the orange block that is closest to you")
    assert p["target"] == {"category": "block", "attributes": {"color": "orange"}} and afr(p) == [("frontmost", 1)]
    assert p["frame_cue"] == "robot"
    p = one("pick the blue block closest to the orange block")
    assert p["target"]["attributes"] == {"color": "blue"} and p["anchors"][0]["attributes"] == {"color": "orange"}
    p = one("take the bowl that's bigger than the plate")
    assert [(a["category"], a["relation"]) for a in p["anchors"]] == [("plate", "larger_than")]


# ---------------------------------------------------------------------------- 4. negation, exclusion

@pytest.mark.parametrize("text, target", [
    ("take the cup, not the red one", {"category": "cup", "attributes": {},
                                       "exclude": [{"category": None, "attributes": {"color": "red"}}]}),
    ("any cup except the blue one", {"category": "cup", "attributes": {},
                                     "exclude": [{"category": None, "attributes": {"color": "blue"}}]}),
    ("pick the fruit that isn't a lemon", {"category": "fruit", "attributes": {},
                                           "exclude": [{"category": "lemon", "attributes": {}}]}),
    ("grab a bowl other than the black one", {"category": "bowl", "attributes": {},
                                              "exclude": [{"category": None, "attributes": {"color": "black"}}]}),
    ("pick any block but the green one", {"category": "block", "attributes": {},
                                          "exclude": [{"category": None, "attributes": {"color": "green"}}]}),
    ("no no, not the red one, the blue cup", {"category": "cup", "attributes": {"color": "blue"},
                                              "exclude": [{"category": None, "attributes": {"color": "red"}}]}),
    ("grab the other cup", {"category": "cup", "attributes": {}, "other": True}),
    ("not that bowl, the other one", {"category": "bowl", "attributes": {}, "other": True}),
])
def test_negation_and_exclusion(text, target):
    p = one(text)
    assert p["target"] == target, p
    assert parse(text).unparsed == ()


def test_negated_anchor():
    p = one("the cup that is not in the bowl, grab it")
    assert p["anchors"] == [{"category": "bowl", "attributes": {}, "relation": "in", "relates": "target",
                             "negated": True}]


# ---------------------------------------------------------------------------- 5. coordination, plurals

def _acts(ps: list[dict]) -> list[tuple]:
    return [(p["action"], p["target"].get("category") or p["target"].get("ref"), p["target"].get("count"))
            for p in ps]


def test_coordination_plurals_and_ellipsis():
    ps = prims("put the alphabet soup and the cream cheese in the basket")
    assert [(p["target"]["category"], p["anchors"][0]["category"]) for p in ps] == \
        [("alphabet soup", "basket"), ("cream cheese", "basket")]
    ps = prims("place the white mug on the left plate and the yellow-white mug on the right plate")
    assert [(p["target"]["attributes"]["color"], afr(p)) for p in ps] == \
        [("white", [("leftmost", 1)]), ("yellow and white", [("rightmost", 1)])]
    assert _acts(prims("place both moka pots on the stove")) == [("pick", "moka pot", 2), ("place", "held", None)]
    assert _acts(prims("put all the red blocks in the bowl")) == [("pick", "block", "all"), ("place", "held", None)]
    assert _acts(prims("put the two black bowls on the tray"))[0] == ("pick", "bowl", 2)
    assert _acts(prims("pick up the apples and put them in the basket"))[0] == ("pick", "apple", "all")
    ps = prims("put the mug on the plate and the pudding to its right")
    assert ps[1]["anchors"] == [{"ref": "destination", "relation": "right_of", "relates": "target"}]
    ps = prims("put the cup on the plate, and the spoon to the left")
    assert ps[1]["anchors"] == [{"ref": "destination", "relation": "left_of", "relates": "target"}]
    ps = prims("put the apple in the bowl. the orange too")
    assert ps[1]["anchors"] == [{"ref": "destination", "relation": "in", "relates": "target"}]
    ps = prims("pick up the bbq sauce and the salad dressing and put them in the basket")
    assert _acts(ps) == [("pick", "bbq sauce", None), ("place", "held", None),
                         ("pick", "salad dressing", None), ("place", "held", None)]


# ---------------------------------------------------------------------------- 6. regions, parts, verbs

def test_parts():
    p = one("put the cup in the top drawer of the wooden cabinet")
    assert p["anchors"][0] == {"category": "drawer", "attributes": {}, "part": "top drawer",
                               "part_of": {"category": "cabinet", "attributes": {"material": "wood"}},
                               "relation": "in", "relates": "target"}
    p = prims("pick the book up and put it in the caddy's back compartment")[1]
    assert p["anchors"][0]["part"] == "back compartment" and p["anchors"][0]["part_of"]["category"] == "caddy"
    p = one("place the kettle on the stove's front burner")
    assert (p["anchors"][0]["part"], p["anchors"][0]["part_of"]["category"]) == ("front burner", "stove")


@pytest.mark.parametrize("text", [
    "place the grasped object in the drawer", "put the one you're holding in the drawer",
    "drop what you're holding in the drawer", "put the thing in your gripper in the drawer",
    "set it in the drawer",
])
def test_held_object_phrases(text):
    p = one(text)
    assert p["action"] == "place" and p["target"] == {"ref": "held"} and p["anchors"][0]["category"] == "drawer"
    assert parse(text).unparsed == ()


@pytest.mark.parametrize("verb", ["lift", "grab", "take", "get", "fetch", "bring me", "hand me", "pick up"])
def test_pick_verbs_people_use(verb):
    assert one(f"{verb} the red block")["action"] == "pick"


@pytest.mark.parametrize("verb", ["set", "drop", "move", "slide", "stack", "put", "place"])
def test_place_verbs_people_use(verb):
    ps = prims(f"{verb} the red block on the green block")
    assert ps[-1]["action"] == "place" and ps[-1]["anchors"][0]["attributes"] == {"color": "green"}


def test_go_to_and_pick_it_up_is_one_pick():
    assert _acts(prims("go to the red block and pick it up")) == [("pick", "block", None)]


def test_sentence_cue_scope_and_frame_conflicts():
    ps = prims("from the camera's view, pick the left cup and put it on the plate to the right of the bowl")
    assert {p["frame_cue"] for p in ps} == {"camera"} and not any("frame_conflict" in p for p in ps)
    for text, conflict in (("pick the cup on my left, from the robot's view", ["user", "robot"]),
                           ("take the mug to your left as I see it", ["robot", "user"]),
                           ("from the camera's view, grab the block on your right", ["camera", "robot"])):
        p = one(text)
        assert p["frame_cue"] == "unspecified" and p["frame_conflict"] == conflict, text


# ---------------------------------------------------------------------------- properties (hypothesis)

from hypothesis import given, settings, strategies as st  # noqa: E402

_ORD_WORDS = {2: "second", 3: "third", 4: "fourth", 5: "fifth"}
_END = {"left": "leftmost", "right": "rightmost"}
_COLOURS_H = ["red", "blue", "green", "yellow", "white", "black"]
_NOUNS_H = ["cup", "mug", "bowl", "block", "apple", "bottle", "plate"]
_UNKNOWN = st.text(alphabet="bcdfghjklmnpqrstvwxz", min_size=5, max_size=8).map(lambda w: "zo" + w)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(k=st.integers(2, 5), noun=st.sampled_from(_NOUNS_H), end=st.sampled_from(sorted(_END)),
       shape=st.integers(0, 3), col=st.sampled_from([None] + _COLOURS_H))
def test_property_an_ordinal_never_equals_the_superlative(k, noun, end, shape, col):
    np_ = f"{col} {noun}" if col else noun
    text = [f"pick the {_ORD_WORDS[k]} {np_} from the {end}",
            f"the {_ORD_WORDS[k]} {np_} from the {end}, grab it",
            f"grab the {_ORD_WORDS[k]} closest {np_} to the plate",
            f"could you take the {_ORD_WORDS[k]} {np_}"][shape]
    p = one(text)
    items = afr(p) + [(a["relation"], a.get("rank", 1)) for a in p["anchors"] if a["relation"] == "closest_to"]
    assert items and all(n == k for _, n in items), (text, p)
    assert all(n != 1 for _, n in items)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(noun=st.sampled_from(_NOUNS_H), col=st.sampled_from(_COLOURS_H), shape=st.integers(0, 5),
       verb=st.sampled_from(["take", "grab", "pick up", "get"]))
def test_property_a_negated_attribute_is_never_positive(noun, col, shape, verb):
    text = [f"{verb} the {noun}, not the {col} one", f"{verb} any {noun} except the {col} one",
            f"{verb} the {noun} that is not {col}", f"{verb} a {noun} other than the {col} one",
            f"not the {col} {noun}, the other one", f"{verb} any {noun} but the {col} one"][shape]
    p = one(text)
    target = p["target"]
    assert target["attributes"].get("color") != col, (text, p)
    assert any(e["attributes"].get("color") == col for e in target.get("exclude", [])), (text, p)


def _inline_lost(text: str, program) -> list[str]:
    """A simple stand-alone checker: every unknown word of the input is inside an
    unparsed span or is a word of a category / part the program names."""
    inside = [(u.start, u.end) for u in program.unparsed]
    named: set[str] = set()

    def words_of(ph):
        if ph is None:
            return
        for w in (ph.category or "").split() + (ph.part or "").split():
            named.add(w)
        words_of(ph.part_of)
        for e in ph.exclude:
            words_of(e)

    for q in program.primitives:
        for ph in q.phrases():
            words_of(ph)
    import re
    lost = []
    for m in re.finditer(r"zo[a-z]+", text):
        if m.group(0) not in named and m.group(0).rstrip("s") not in named \
                and not any(a <= m.start() and m.end() <= b for a, b in inside):
            lost.append(m.group(0))
    return lost


@settings(max_examples=120, deadline=None, derandomize=True)
@given(unk=_UNKNOWN, unk2=_UNKNOWN, noun=st.sampled_from(_NOUNS_H), col=st.sampled_from(_COLOURS_H),
       shape=st.integers(0, 9))
def test_property_no_content_word_is_lost(unk, unk2, noun, col, shape):
    from refguard.language.coverage import check

    text = [f"pick the {unk} {noun}", f"put the {col} {noun} {unk} in the bowl",
            f"grab the {noun} with the {unk} {unk2}", f"pick up the {noun} and {unk} it",
            f"take the {unk} near the {col} {noun}", f"put the {noun} on the {unk2} and then {unk} the {noun}",
            f"the {unk} {noun} on the left, grab it please", f"{unk} the {noun}",
            f"move the {col} {noun} {unk}ly to the {unk2}", f"pick the {noun} that is {unk}"][shape]
    p = parse(text)
    if not p.ok:
        assert p.error and p.primitives == ()
        return
    rep = check(text, p)
    assert rep.lost == () and rep.bad_spans == (), (text, p.to_json(), rep)
    assert _inline_lost(text, p) == [], (text, p.to_json())


def test_fronted_destination_with_there_and_held_pick_dropped():
    p = one("the blue bowl, put the apple in there")
    assert p["action"] == "place" and p["anchors"][0]["category"] == "bowl" and p["anchors"][0]["relation"] == "in"
    assert _acts(prims("grab whatever you're holding and drop it in the bin")) == [("place", "held", None)]
    ps = prims("from my point of view, put the cup on the left and the plate on the right")
    assert [p["anchors"][0].get("region") for p in ps] == ["left", "right"]


def test_pointing_and_ownership_words_are_reported():
    assert spans("grab the cup over there") == ["over there"]
    assert spans("pick up my mug") == []  # session 5: an owner no scene states (structure tests)
    assert spans("pick the cup that is closer to the bowl than to the plate") == ["than to the plate"]


# ---------------------------------------------------------------------------- session 3: classes of language
# Each test is a class (a phenomenon), said in several ways; none is a corpus sentence.

def _raw(text: str) -> Program:
    """The parser's own program (no coverage guard): what these class tests are about."""
    return parse(text, guard=False)


def _brief(p: dict) -> tuple:
    t = p["target"]
    return (p["action"], t.get("category") or t.get("ref"), tuple(sorted(t.get("attributes", {}).items())),
            tuple(afr(p)), tuple((a.get("category") or a.get("ref"), a["relation"], a.get("negated", False))
                                 for a in p["anchors"]), p["frame_cue"])


@pytest.mark.parametrize("text, rel, rank, cue", [
    ("fetch bowl number two from the left", "leftmost", 2, "unspecified"),
    ("take the bowl number 3 from the right", "rightmost", 3, "unspecified"),
    ("the mug four from the left, take it", "leftmost", 4, "unspecified"),
    ("get the third jar counting from the right", "rightmost", 3, "unspecified"),
    ("the second plate as counted from the robot's left", "leftmost", 2, "robot"),
    ("take the cup that is second starting from my right", "rightmost", 2, "user"),
    ("pick the 2nd-from-left bottle", "leftmost", 2, "unspecified"),
    ("grab the fourth-from-right can", "rightmost", 4, "unspecified"),
    ("take the second to last mug from the left", "rightmost", 2, "unspecified"),
    ("take the next-to-last mug from the right", "leftmost", 2, "unspecified"),
    ("grab the penultimate cup on the right", "rightmost", 2, "unspecified"),
    ("second bowl, left", "leftmost", 2, "unspecified"),
    ("the third cup, from the right", "rightmost", 3, "unspecified"),
    ("the cup which is third from the left side", "leftmost", 3, "unspecified"),
    ("fetch the fourth bottle from the robot's right side", "rightmost", 4, "robot"),
    ("grab the 6th block from the left", "leftmost", 6, "unspecified"),
])
def test_ordinal_spellings_and_counting_ends(text, rel, rank, cue):
    p = one(text)
    assert afr(p) == [(rel, rank)], (text, p)
    assert p["frame_cue"] == cue and p["unparsed"] == []


def test_ordinal_without_an_end_stays_unanchored():
    assert afr(one("pick up the last but one bowl")) == [("last", 2)]
    assert afr(one("grab the 2nd cup")) == [("first", 2)]
    assert spans("pick the next cup") == ["next"]  # "next" alone is no rank (reported)


@pytest.mark.parametrize("text, expected", [
    ("grab the most near bowl to you", [("frontmost", 1)]),
    ("the most big apple, pick it up", [("largest", 1)]),
    ("hand me the more small plate of the two", [("smallest", 1)]),
    ("grab the taller bottle of the two", [("tallest", 1)]),
    ("take the biggest apple of them all", [("largest", 1)]),
    ("Retrieve whichever of the two jars is taller.", [("tallest", 1)]),
    ("pick the bowl which is the biggest", [("largest", 1)]),
])
def test_analytic_and_predicate_superlatives(text, expected):
    p = one(text)
    assert afr(p) == expected and p["unparsed"] == [] and p["target"].get("count") is None, (text, p)


def test_analytic_comparative_is_a_comparative_anchor():
    assert anchors(one("grab the pot which is more big than the pan")) == [("pan", "larger_than", "target")]
    assert anchors(one("pick the cup more small than the mug")) == [("mug", "smaller_than", "target")]


@pytest.mark.parametrize("phrase", ["with the exception of the green one", "except for the green one",
                                    "apart from the green one", "aside from the green one", "but not the green one",
                                    "other than the green one", "excluding the green one"])
def test_multiword_exclusions(phrase):
    p = one(f"grab any cup {phrase}")
    assert p["target"]["category"] == "cup" and p["target"]["exclude"] == [{"category": None,
                                                                            "attributes": {"color": "green"}}]


def test_exclusion_forms_of_other_voices():
    assert one("plate, any but white")["target"]["exclude"] == [{"category": None, "attributes": {"color": "white"}}]
    assert one("cube not red. take")["target"]["exclude"] == [{"category": None, "attributes": {"color": "red"}}]
    assert one("take the plate rather than the bowl")["target"]["exclude"] == [{"category": "bowl", "attributes": {}}]
    assert one("get the knife instead of the fork")["target"]["exclude"] == [{"category": "fork", "attributes": {}}]
    assert [e["attributes"]["color"] for e in one("the cup that is neither red nor blue")["target"]["exclude"]] \
        == ["red", "blue"]
    assert one("take whatever fruit isn't the lemon")["target"]["category"] == "fruit"
    p = one("grab the mug, but not the one on the tray")
    assert p["anchors"] == [{"category": "tray", "attributes": {}, "relation": "on", "relates": "target",
                             "negated": True}]
    assert one("not that one, the green bowl")["target"] == {"category": "bowl", "attributes": {"color": "green"},
                                                             "other": True}
    assert one("not the red bowl, the other 1")["target"]["exclude"] == [{"category": "bowl",
                                                                         "attributes": {"color": "red"}}]


@pytest.mark.parametrize("text, cats", [
    ("put the peach, the plum and the kiwi in the bowl", ["peach", "plum", "kiwi"]),
    ("put the cup and the plate and the fork on the tray", ["cup", "plate", "fork"]),
    ("place the salt shaker, the pepper shaker, the bbq sauce on the tray", ["salt shaker", "pepper shaker",
                                                                             "bbq sauce"]),
])
def test_a_list_of_objects_shares_its_destination(text, cats):
    ps = prims(text)
    assert [p["target"]["category"] for p in ps] == cats
    assert len({(a["category"], a["relation"]) for p in ps for a in p["anchors"]}) == 1


@pytest.mark.parametrize("text, expected", [
    ("orange in bowl", [("place", "orange", "bowl")]),
    ("pear, basket. go", [("place", "pear", "basket")]),
    ("biggest pear. basket", [("pick", "pear", None), ("place", "held", "basket")]),
    ("soup and crackers, box", [("place", "soup", "box"), ("pick", "cracker", None), ("place", "held", "box")]),
    ("cup, front right corner", [("place", "cup", "table")]),
    ("cup on the tray, then the saucer next to it", [("place", "cup", "tray"), ("place", "saucer", "destination")]),
])
def test_telegraphic_style_says_where_things_go(text, expected):
    got = [(p["action"], p["target"].get("category") or p["target"].get("ref"),
            (p["anchors"][0].get("category") or p["anchors"][0].get("ref")) if p["anchors"] else None)
           for p in prims(text)]
    assert got == expected, (text, got)


def test_telegraphic_verb_after_the_phrase_and_unsupported_verbs():
    assert afr(one("bowl two from left. take")) == [("leftmost", 2)]
    assert one("cup blue, take")["target"] == {"category": "cup", "attributes": {"color": "blue"}}
    for text in ("cabinet. close", "turn on the lamp", "knock over the red cup", "wipe table", "open drawer"):
        p = parse(text)
        assert p.primitives == () and p.error, text
    assert one("the cup on the tray")["action"] == "pick"  # an article: a referring phrase, not telegraphic


@pytest.mark.parametrize("text, cat, attrs", [
    ("pick the red cup, I mean the blue one", "cup", {"color": "blue"}),
    ("get the mug, sorry, the cup", "cup", {}),
    ("take the lemon, actually the lime", "lime", {}),
    ("grab the red, no, the blue block", "block", {"color": "blue"}),
    ("grab the red— no, the blue block", "block", {"color": "blue"}),
    ("pick the big spoon, no, the small one", "spoon", {"size": "small"}),
    ("hand me the fork, no the knife", "knife", {}),
])
def test_spoken_self_correction_keeps_the_later_phrase(text, cat, attrs):
    p = one(text)
    assert p["target"]["category"] == cat and p["target"]["attributes"] == attrs and p["unparsed"] == [], (text, p)


def test_self_correction_of_a_destination():
    p = one("put it in the bowl, actually the basket")
    assert p["target"] == {"ref": "held"} and anchors(p) == [("basket", "in", "target")]


def test_viewpoint_cues_of_other_voices():
    assert one("From where I stand, grab the rightmost mug as seen by the robot.")["frame_conflict"] == [
        "user", "robot"]
    assert one("take the plate right of the bowl, from your own view")["frame_cue"] == "robot"
    assert one("grab the mug what is on right of the bowl for you")["frame_cue"] == "robot"
    p = one("grab the cup right of the plate, my right, from your point of view")
    assert afr(p) == [] and p["frame_conflict"] == ["user", "robot"]  # the side restated, not a new constraint
    p = one("grab the bowl on my right side but for you the right")
    assert afr(p) == [("rightmost", 1)] and p["frame_conflict"] == ["user", "robot"] and p["unparsed"] == []


def test_verbs_of_moving_oneself_and_held_object_after_the_noun():
    for text in ("walk to the blue block and take it", "head to the blue block and pick it up",
                 "navigate to the blue block and lift it"):
        assert _brief(one(text))[:3] == ("pick", "block", (("color", "blue"),)), text
    assert one("reach for the mug")["action"] == "pick"
    for text in ("Drop the item currently held in the basket.", "put the item being gripped in the basket",
                 "place the thing that is held in the basket"):
        p = one(text)
        assert p["target"] == {"ref": "held"} and anchors(p) == [("basket", "in", "target")], text


def test_formal_and_instructed_openers_are_consumed():
    for text in ("You are requested to pick up the smallest cup.", "Your task is to pick up the smallest cup.",
                 "Kindly proceed to pick up the smallest cup.", "Remember to pick up the smallest cup."):
        p = one(text)
        assert afr(p) == [("smallest", 1)] and p["unparsed"] == [], text


def test_ellipsis_repeats_the_previous_destination():
    for text in ("put the apple in the bowl and also the pear", "put the apple in the bowl and the pear same",
                 "put the apple in the bowl and the pear likewise", "put the apple in the bowl and the pear there too",
                 "ok the apple goes in the bowl, and the pear, uh, inside it"):
        ps = prims(text)
        assert ps[-1]["anchors"][0].get("ref") == "destination", (text, ps)
    ps = prims("place the spoon next to the plate and the fork on its other side")
    assert ps[-1]["anchors"][0] == {"ref": "destination", "relation": "next_to", "relates": "target"}
    assert [u["text"] for u in ps[-1]["unparsed"]] == ["other side"]


def test_destinations_the_program_cannot_carry_are_reported():
    for text, words in (("put the cup back where it was", ["put", "back where it was"]),
                        ("return the mug to where you found it", ["return", "you found it"]),
                        ("put it back in its place", ["put it back in its place"])):
        p = _raw(text)
        assert [q.action for q in p.primitives] == ["pick"] and [u.text for u in p.unparsed] == words, text
    assert _raw("set it in the corner of the table").to_json()["primitives"][0]["anchors"][0]["category"] == "table"
    assert spans("set it in the corner of the table") == ["corner"]


@pytest.mark.parametrize("text, key, value", [
    ("grab the navy blue mug", "color", "blue"), ("pick up the cream bowl", "color", "white"),
    ("take the maroon towel", "color", "maroon"), ("get the turquoise cup", "color", "teal"),
    ("pick the lavender sponge", "color", "purple"), ("grab the beige box", "color", "beige"),
    ("grab the royal blue cup", "color", "blue"), ("the mint green plate", "color", "green"),
    ("take the wicker basket", "material", "wicker"), ("pick up the stainless steel pot", "material", "metal"),
    ("grab the leather bag", "material", "leather"), ("get the miniature car", "size", "small"),
    ("get the massive pot", "size", "large"),
])
def test_colour_shade_material_and_size_words(text, key, value):
    p = one(text)
    assert p["target"]["attributes"] == {key: value} and p["unparsed"] == [], (text, p)


def test_names_with_a_colour_or_material_word_stay_names():
    for name in ("ice cream", "red wine", "paper towel", "cream cheese"):
        assert one(f"grab the {name}")["target"] == {"category": name, "attributes": {}}
    assert one("grab the carton of milk")["target"]["category"] == "milk"


def test_typo_correction_inside_longer_words_only():
    assert one("put the bowl in the baskt")["anchors"][0]["category"] == "basket"
    assert one("grab the spatla")["target"]["category"] == "spatula"
    for word in ("sauce", "cracker", "sticker"):  # real words are left alone, never turned into silent words
        assert one(f"pick the {word}")["target"]["category"] == word
    assert spans("grab the soggy cracker") == ["soggy"]


def test_with_phrase_runs_over_a_place_on_the_object():
    assert spans("the glass with a crack on the rim, grab it") == ["crack on the rim"]
    p = one("grab the mug with the red handle next to the plate")
    assert anchors(p) == [("plate", "next_to", "target")] and [u["text"] for u in p["unparsed"]] == ["red handle"]


_ORD_SPELL = {2: ["second", "2nd", "number two", "number 2"], 3: ["third", "3rd", "number three"],
              4: ["fourth", "4th", "number four"]}


@settings(max_examples=80, deadline=None, derandomize=True)
@given(k=st.integers(2, 4), j=st.integers(0, 3), noun=st.sampled_from(_NOUNS_H), end=st.sampled_from(sorted(_END)),
       shape=st.integers(0, 4))
def test_property_an_ordinal_spelling_never_equals_the_superlative(k, j, noun, end, shape):
    """Property: however the rank is spelled and wherever the end is said, the rank is k, never 1."""
    w = _ORD_SPELL[k][j % len(_ORD_SPELL[k])]
    before = not w.startswith("number")
    text = [f"pick the {w} {noun} from the {end}" if before else f"pick the {noun} {w} from the {end}",
            f"grab the {noun} that is {w} counting from the {end}",
            f"{w} {noun}, {end}" if before else f"{noun} {w}, {end}",
            f"the {noun} {w} from the {end}, take it",
            f"take the {w}-from-{end} {noun}" if before else f"take the {noun} {w} from the {end}"][shape]
    p = one(text)
    assert afr(p) == [(_END[end], k)], (text, p)


@settings(max_examples=80, deadline=None, derandomize=True)
@given(noun=st.sampled_from(_NOUNS_H), c1=st.sampled_from(_COLOURS_H), c2=st.sampled_from(_COLOURS_H),
       marker=st.sampled_from(["I mean", "sorry,", "actually", "no,", "or rather"]), verb=st.sampled_from(
           ["grab", "pick up", "take"]))
def test_property_a_corrected_attribute_is_never_kept(noun, c1, c2, marker, verb):
    """Property: "grab the C1 X, <correction> the C2 one" asks for C2, and no word is lost."""
    from refguard.language.coverage import check

    if c1 == c2:
        return
    text = f"{verb} the {c1} {noun}, {marker} the {c2} one"
    p = parse(text, guard=False)
    assert [q.target.attr("color") for q in p.primitives] == [c2], (text, p.to_json())
    assert check(text, p).lost == ()


@settings(max_examples=150, deadline=None, derandomize=True)
@given(noun=st.sampled_from(_NOUNS_H), n2=st.sampled_from(["bowl", "basket", "tray", "plate", "box"]),
       col=st.sampled_from(_COLOURS_H + ["navy", "maroon", "teal", "cream", "royal blue"]), unk=_UNKNOWN,
       shape=st.integers(0, 11))
def test_property_other_voices_lose_no_content_word(noun, n2, col, unk, shape):
    """Property (coverage.check on generated sentences of the classes above): every content
    word of telegraphic, non-native, formal, spoken-correction and exclusion phrasings is
    represented or reported."""
    from refguard.language.coverage import check

    text = [f"{noun} {col}, {n2}", f"{col} {noun} in {n2}", f"{noun} number two from left. grab",
            f"take the {noun} with the exception of the {col} one", f"grab the {noun} what is on left of {n2}",
            f"You are asked to place the {col} {noun} into the {n2}.", f"the {unk} {noun}, I mean the {col} one",
            f"put the {noun} in the {n2}, and the {unk} likewise", f"put the {noun} back where it was",
            f"the most near {noun} to you", f"{noun} not {col}. take", f"the {col} {noun}, sorry, the {unk}"][shape]
    p = parse(text, guard=False)
    if not p.ok:
        return
    rep = check(text, p)
    assert rep.lost == () and rep.bad_spans == (), (text, p.to_json(), rep)


# ---------------------------------------------------------------------------- P2: fresh-eyes classes
@pytest.mark.parametrize("text,rank,end", [
    ("fetch the fourth plate from the right hand side", 4, "rightmost"),
    ("take bottle number 2 from the left-hand side", 2, "leftmost"),
    ("the sponge at the very left-hand side", None, "leftmost"),
    ("lift the bowl on the extreme right hand side", None, "rightmost"),
])
def test_hand_side_names_an_end_not_a_noun(text, rank, end):
    """"left hand side" / "left-hand side" says the same as "left side": an end (with a rank,
    the end an ordinal counts from), never a landmark called "hand side"."""
    p = parse(text, guard=False)
    assert p.error is None and len(p.primitives) == 1, p.to_json()
    d = p.to_json()["primitives"][0]
    assert d["anchors"] == [] and d["unparsed"] == [] and p.to_json()["unparsed"] == [], d
    want = {"relation": end} if rank is None else {"relation": end, "rank": rank}
    assert d["anchor_free"] == [want], d


@pytest.mark.parametrize("text,action,noun", [
    ("is it possible for you to drop the lemon into the pot", "place", "lemon"),
    ("I'd love it if you would fetch the sponge", "pick", "sponge"),
    ("grab the spoon, that'd be lovely", "pick", "spoon"),
    ("let me see... probably the fork", "pick", "fork"),
    ("I reckon the pear, take it", "pick", "pear"),
    ("do the needful and lift the kettle", "pick", "kettle"),
])
def test_request_frames_and_hedges_are_consumed(text, action, noun):
    """Request frames ("is it possible for you to"), appreciations ("that'd be lovely") and
    hedges ("probably", "I reckon", "let me see") ask for nothing and set no frame cue: the
    action is the one stated, nothing is reported, and the coverage guard agrees."""
    p = parse(text)
    assert p.error is None, p.error
    d = p.to_json()
    assert d["primitives"][0]["action"] == action and d["primitives"][0]["target"]["category"] == noun, d
    assert all(q["frame_cue"] == "unspecified" for q in d["primitives"]), d
    assert d["unparsed"] == [], d


@pytest.mark.parametrize("text,noun,rel,dest", [
    ("please keep the spoon on the plate", "spoon", "on", "plate"),
    ("chuck the banana peel in the bin", "banana peel", "in", "bin"),
    ("bung the sponge in the sink", "sponge", "in", "sink"),
])
def test_colloquial_place_verbs(text, noun, rel, dest):
    """"keep X in Y" (Indian English), "chuck" / "bung" (British) are place verbs."""
    p = one(text)
    assert p["action"] == "place" and p["target"]["category"] == noun, p
    assert anchors(p) == [(dest, rel, "target")], p


@pytest.mark.parametrize("text", [
    "please do not lift the kettle",
    "never put the scissors in the drawer",
    "Don't move the plate onto the tray.",
    "kindly don't pick the lemon, grab the lime",
])
def test_a_prohibition_is_refused_not_executed(text):
    """A negated command asks for no action: no primitive at all, an error naming the
    negation (never the forbidden pick / place with "not" merely reported)."""
    p = parse(text, guard=False)
    assert p.primitives == () and p.error is not None and "prohibition" in p.error, p.to_json()


@pytest.mark.parametrize("text", ["don't forget to put the fork on the tray", "grab the bowl not sitting on the plate",
                                  "not the fork, the spoon"])
def test_negation_that_is_not_a_prohibition_still_parses(text):
    """"don't forget to" is a filler, a negated reduced relative and a corrective "not the X" are
    not commands forbidding an action."""
    assert parse(text, guard=False).primitives, text


@pytest.mark.parametrize("text,span", [
    ("take the jug opposite the toaster", "opposite the toaster"),
    ("lift the bowl across from the kettle", "across from the kettle"),
    ("fetch the pear diagonal to the banana", "diagonal to the banana"),
    ("grab the sponge beyond the sink", "beyond the sink"),
])
def test_spatial_words_without_a_relation_are_reported_with_their_landmark(text, span):
    """"opposite", "across from", "diagonal to", "beyond" name no relation of the schema: the
    phrase is reported whole, the noun stays the noun (not "jug opposite"), and no anchor
    (not "on the kettle" from the "from") is invented."""
    p = one(text)
    assert p["action"] == "pick" and " " not in p["target"]["category"] and p["anchors"] == [], p
    assert [u["text"] for u in p["unparsed"]] == [span], p

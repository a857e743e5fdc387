"""Offline parser: positions and constraints (ordinals, superlatives, middle, comparatives,
relation phrases, regions and parts, frame cues and their conflicts, negation, exclusion,
"other"). Every sentence here is written for this file; none is a corpus line.

Each group states the program a construct must give, and where natural a property that must
hold over many generated sentences of that construct (seeded)."""

from __future__ import annotations

import itertools

import pytest

from refguard.language import parse

import lang_kit
from lang_kit import spans


def prims(text: str) -> list[dict]:
    """The parser's own program (as `refguard bench parse` scores it), without the coverage net."""
    return lang_kit.prims(text, guard=False)


def one(text: str) -> dict:
    return lang_kit.one(text, guard=False)


def af(p: dict) -> list[tuple[str, int]]:
    return [(a["relation"], a.get("rank", 1)) for a in p["anchor_free"]]


# ------------------------------------------------------------------------------ frame cues

@pytest.mark.parametrize("text, cue", [
    ("robot pov: grab the left bowl", "robot"),
    ("my point of view: pick the cup on the right", "user"),
    ("camera perspective, take the leftmost block", "camera"),
    ("your viewpoint - the front mug", "robot"),
])
def test_a_bare_viewpoint_heading_is_the_sentence_cue(text, cue):
    p = one(text)
    assert p["frame_cue"] == cue and not spans(p) and not p.get("frame_conflict")


@pytest.mark.parametrize("text, cue", [
    ("take the fourth plate from the left, camera's side", "camera"),
    ("lift the second tin from the right, the robot's side", "robot"),
    ("the leftmost jar, user's side", "user"),
])
def test_a_named_viewers_bare_side_said_as_an_aside_is_a_cue(text, cue):
    p = one(text)
    assert p["frame_cue"] == cue and not spans(p)


def test_a_side_after_a_relation_word_is_no_viewpoint():
    # "to the robot's side" names a place; it must not turn into a frame cue that hides the place
    p = parse("move the cup to the robot's side", guard=False)
    assert p.error is not None or any(spans(q) for q in p.to_json()["primitives"]) \
        or p.to_json()["primitives"][-1]["anchors"]


@pytest.mark.parametrize("text, cue", [
    ("from where the robot stands, pick the left mug", "robot"),
    ("in my frame of reference, take the front cup", "user"),
    ("in the camera's reference frame, pick the left apple", "camera"),
    ("looking from where the camera is, grab the rightmost can", "camera"),
])
def test_viewpoint_clauses_name_their_viewer(text, cue):
    ps = prims(text)
    assert all(p["frame_cue"] == cue for p in ps) and not any(spans(p) for p in ps)


@pytest.mark.parametrize("text, conflict", [
    ("from the camera's view and yours, grab the right cup", ["camera", "robot"]),
    ("on my right as well as yours: the block", ["user", "robot"]),
    ("from your perspective or, uh, the camera's, the left mug", ["robot", "camera"]),
    ("take the glass to the left of the jar from my view and the robot's too", ["user", "robot"]),
])
def test_a_viewer_joined_to_a_viewpoint_is_a_second_cue_in_conflict(text, conflict):
    p = one(text)
    assert p["frame_cue"] == "unspecified" and p["frame_conflict"] == conflict and not spans(p)


def test_a_joined_viewer_that_agrees_is_no_conflict():
    for first, second, cue in (("from my view", "mine too", "user"), ("from your side", "yours", "robot")):
        p = one(f"{first} and {second}, pick the left bowl")
        assert p["frame_cue"] == cue and not p.get("frame_conflict") and not spans(p)


@pytest.mark.parametrize("text, rel, cue", [
    ("pick the plate to the right of me", "rightmost", "user"),
    ("grab the bottle on the left of you", "leftmost", "robot"),
    ("the mug to the right of the robot", "rightmost", "robot"),
])
def test_a_side_of_the_speaker_or_the_robot_is_anchor_free_in_their_frame(text, rel, cue):
    p = one(text)
    assert af(p) == [(rel, 1)] and p["frame_cue"] == cue and p["anchors"] == [] and not spans(p)


def test_a_side_restated_for_a_second_viewer_conflicts():
    p = one("pick the bowl on the right of me, but on the right of the robot too")
    assert af(p) == [("rightmost", 1)] and p["frame_conflict"] == ["user", "robot"] and not spans(p)


def test_property_two_different_viewers_always_conflict_one_never_does():
    viewers = {"user": ("from my view", "mine"), "robot": ("from your view", "yours"),
               "camera": ("from the camera's view", "the camera's")}
    for (a, (cue_a, _)), (b, (_, word_b)) in itertools.product(viewers.items(), repeat=2):
        p = one(f"{cue_a} and {word_b}, grab the cup on the left")
        if a == b:
            assert p["frame_cue"] == a and not p.get("frame_conflict"), (a, b)
        else:
            assert p["frame_cue"] == "unspecified" and p["frame_conflict"] == [a, b], (a, b)


# ------------------------------------------------------------------------------ ordinals

_ORD = {"second": 2, "third": 3, "fourth": 4, "fifth": 5}
_ENDS = {"left": "leftmost", "right": "rightmost", "front": "frontmost", "back": "backmost"}


@pytest.mark.parametrize("text, want", [
    ("take the third jar from the end", [("last", 3)]),
    ("the fourth block counting from the end", [("last", 4)]),
    ("grab the plate two from the end", [("last", 2)]),
    ("the second-from-the-end spoon", [("last", 2)]),
    ("pick the third from last bowl", [("last", 3)]),
    ("the tin second from last", [("last", 2)]),
    ("the second-from-the-front glass", [("frontmost", 2)]),
    ("lift the third-from-the-left can", [("leftmost", 3)]),
])
def test_counting_from_an_end_not_named_is_a_rank_of_last(text, want):
    p = one(text)
    assert af(p) == want and not spans(p)


def test_an_end_that_is_already_last_is_not_counted_twice():
    # "the last cup from the end" says nothing a rank can carry twice: the extra words are reported
    p = one("pick the last cup from the end")
    assert af(p) == [("last", 1)] and spans(p)


def test_property_an_ordinal_from_a_side_is_that_rank_never_the_superlative():
    forms = ("the {o} {n} from the {e}", "the {o}-from-the-{e} {n}", "the {n} {o} from the {e}",
             "the {o} {n} counting from the {e}", "the {n} that is {o} from the {e}")
    for (o, k), (e, rel), form, n in itertools.product(_ORD.items(), _ENDS.items(), forms, ("cup", "bowl")):
        text = form.format(o=o, e=e, n=n)
        p = one("pick " + text)
        assert p["target"]["category"] == n, text
        assert af(p) == [(rel, k)], text  # rank k >= 2: never the plain superlative (rank 1)
        assert not spans(p), text


# ------------------------------------------------------------------------------ the set a rank ranks

@pytest.mark.parametrize("text, cat, color, rel", [
    ("the largest cup among the blue ones", "cup", "blue", ("largest", 1)),
    ("grab the tallest bottle amongst the green ones", "bottle", "green", ("tallest", 1)),
    ("the smallest plate of the white plates", "plate", "white", ("smallest", 1)),
    ("the second mug of the red ones", "mug", "red", ("first", 2)),
    ("the can in the middle of the yellow ones", "can", "yellow", ("middle", 1)),
    ("pick the bowl in the middle of the black bowls", "bowl", "black", ("middle", 1)),
])
def test_a_set_named_by_its_attributes_gives_them_to_the_ranked_phrase(text, cat, color, rel):
    p = one(text)
    assert p["target"]["category"] == cat and p["target"]["attributes"] == {"color": color}
    assert af(p) == [rel] and not spans(p) and "count" not in p["target"]


def test_a_set_that_clashes_or_names_other_objects_is_reported_not_merged():
    p = one("the biggest cup among the plates")
    assert p["target"]["attributes"] == {} and spans(p) == ["among the plates"]
    p = one("the blue ball among the red ones")  # no superlative: "among" ranks nothing here
    assert p["target"]["attributes"].get("color") != "red" and spans(p)


def test_the_middle_of_the_table_is_still_a_region():
    p = one("grab the cup in the middle of the table")
    assert p["anchors"][0]["region"] == "center" and af(p) == []


@pytest.mark.parametrize("word", ["right", "smack", "dead", "just", "exactly"])
def test_an_intensifier_before_the_middle_of_a_surface_keeps_the_region(word):
    p = one(f"set the kettle {word} in the middle of the table")
    assert p["action"] == "place" and p["anchors"][0]["region"] == "center" and not spans(p)
    p = one(f"put the lamp {word} at the centre of the tray")
    assert p["anchors"][0]["category"] == "tray" and af(p) == [("center", 1)] and not spans(p)


# ------------------------------------------------------------------------------ negation, exclusion, other

def test_a_negated_superlative_is_reported_never_made_positive():
    # "not the one closest to the plate" must not become "closest to the plate"
    for text in ("grab a mug, but not the one nearest the kettle", "take a fork, not the one farthest from the tray"):
        p = one(text)
        assert all(a["relation"] not in ("closest_to", "farthest_from") or a.get("negated") for a in p["anchors"])
        assert spans(p), text


@pytest.mark.parametrize("text, cat, rel, anchor", [
    ("not the mug on the tray, the other mug", "mug", "on", "tray"),
    ("the other bottle, not the one next to the sink", "bottle", "next_to", "sink"),
    ("no, not the spoon in the drawer, the other spoon", "spoon", "in", "drawer"),
])
def test_a_negated_relation_contrasted_with_other_is_a_negated_anchor(text, cat, rel, anchor):
    p = one(text)
    assert p["target"]["category"] == cat and not p["target"].get("other")
    assert [(a["category"], a["relation"], a.get("negated")) for a in p["anchors"]] == [(anchor, rel, True)]
    assert not spans(p)


@pytest.mark.parametrize("text, cat, excluded", [
    ("fetch one thing, excluding the knife", "object", "knife"),
    ("grab any item except the lemon", "object", "lemon"),
    ("bring me an object other than the cup", "object", "cup"),
])
def test_a_generic_referent_minus_a_named_category_stays_generic(text, cat, excluded):
    p = one(text)
    assert p["target"]["category"] == cat and not p["target"].get("other")
    assert [e["category"] for e in p["target"]["exclude"]] == [excluded]


def test_not_that_x_the_other_one_is_still_the_other_x():
    p = one("not that plate, the other one")
    assert p["target"]["category"] == "plate" and p["target"]["other"] is True


def test_property_a_negated_colour_is_never_the_targets_colour():
    colours = ("red", "blue", "green", "yellow", "white", "black")
    forms = ("grab the {n}, not the {c} one", "any {n} except the {c} one", "pick the {n} that is not {c}",
             "the {n} that isn't {c}", "take a {n} other than the {c} one", "not the {c} {n}, the other one",
             "the {n}, but not the {c} one")
    for c, n, form in itertools.product(colours, ("cup", "block"), forms):
        text = form.format(c=c, n=n)
        p = one(text)
        assert p["target"]["attributes"].get("color") != c, text
        assert any(e["attributes"].get("color") == c for e in p["target"]["exclude"]), text


def test_property_a_negated_colour_never_grounds_on_an_object_that_has_it():
    from scene_kit import obj, scene

    from refguard.grounding import ground_primitive
    from refguard.language.query import PrimitiveQuery

    colours = ("red", "blue", "green")
    forms = ("grab the cup, not the {c} one", "any cup except the {c} one", "the cup that isn't {c}")
    for negated, other, form in itertools.product(colours, colours, forms):
        if other == negated:
            continue
        for k in range(3):  # two cups have the negated colour, one (at position k) the other colour
            cols = [other if j == k else negated for j in range(3)]
            sc = scene(*(obj(f"cup_{j}", "cup", 0.45, 0.2 - 0.2 * j, attributes={"color": col})
                         for j, col in enumerate(cols)))
            con = ground_primitive(sc, PrimitiveQuery.from_json(one(form.format(c=negated))))
            assert con.executed and con.target == f"cup_{k}", (form, cols, con.decision, con.target)


# ------------------------------------------------------------------------------ comparatives of near

@pytest.mark.parametrize("text", ["pick the jar closer to the sink", "grab the bowl which is nearer to the plate",
                                  "take the mug more near to the kettle", "the apple nearer the basket"])
def test_a_comparative_of_near_describing_a_referent_is_closest_to(text):
    p = one(text)
    assert [a["relation"] for a in p["anchors"]] == ["closest_to"]


def test_a_comparative_of_near_as_a_destination_is_near():
    p = prims("move the jar closer to the sink")
    assert p[-1]["action"] == "place" and [a["relation"] for a in p[-1]["anchors"]] == ["near"]


# ------------------------------------------------------------------------------ groups, regions as locations

@pytest.mark.parametrize("noun", ["column", "row", "grid"])
def test_a_group_noun_is_reported_never_an_anchor(noun):
    p = one(f"the middle cup in that {noun}")
    assert p["anchors"] == [] and af(p) == [("middle", 1)] and spans(p) == [noun]


def test_toward_a_table_region_after_a_pick_verb_says_where_the_object_is():
    p = one("grab the jug toward the back of the table")
    assert p["action"] == "pick" and p["anchors"][0]["region"] == "back"
    ps = prims("slide the jug toward the back of the table")
    assert ps[-1]["action"] == "place" and ps[-1]["anchors"][0]["region"] == "back"


# ------------------------------------------------------------------------------ positions, ends of groups, predicates

@pytest.mark.parametrize("text, want", [
    ("pick the jar in third position from the right", [("rightmost", 3)]),
    ("the mug at position 4 from the left", [("leftmost", 4)]),
    ("grab the bowl in position number two counting from the left", [("leftmost", 2)]),
    ("the tin in the second spot", [("first", 2)]),
    ("the cup in position one from the right", [("rightmost", 1)]),
])
def test_a_numbered_position_is_a_rank_never_an_anchor(text, want):
    p = one(text)
    assert af(p) == want and p["anchors"] == [] and not spans(p)


@pytest.mark.parametrize("text, rel, group", [
    ("the pear on the left of the row", "leftmost", "row"),
    ("the jar at the right end of the line", "rightmost", "line"),
    ("the spoon at the far end of the row", "backmost", "row"),
    ("the bottle on the right side of that column", "rightmost", "column"),
])
def test_the_side_of_a_group_is_kept_and_the_group_reported(text, rel, group):
    # the side word must never vanish with the group noun it is said of
    p = one(text)
    assert af(p) == [(rel, 1)] and p["anchors"] == [] and spans(p) == [group]


def test_outside_a_group_is_not_its_end():
    p = one("the mug behind the row")
    assert af(p) == [] and spans(p) == ["row"]


@pytest.mark.parametrize("text, want", [
    ("the plate farthest to the back", "backmost"), ("the mug furthest toward the front", "frontmost"),
])
def test_farthest_toward_an_end_is_that_extreme(text, want):
    p = one(text)
    assert af(p) == [(want, 1)] and not spans(p)


@pytest.mark.parametrize("text, region", [
    ("grab the cup at the far end of the table", "back"), ("the bowl at the near end of the counter", "front"),
])
def test_the_far_and_near_ends_of_the_table_are_its_regions(text, region):
    p = one(text)
    assert p["anchors"][0]["region"] == region and not spans(p)


@pytest.mark.parametrize("text", ["the cup that's left", "grab the plate which is right", "the one that is left"])
def test_a_bare_side_as_a_predicate_is_reported_not_guessed(text):
    # "the cup that's left" may be the remaining one: neither reading is guessed
    p = one(text)
    assert af(p) == [] and spans(p) in (["left"], ["right"])


def test_a_side_predicate_with_its_landmark_or_preposition_is_read():
    assert af(one("the cup that is on the left")) == [("leftmost", 1)]
    assert one("the cup that's left of the bowl")["anchors"][0]["relation"] == "left_of"


def test_remaining_is_the_other_referent():
    ps = prims("put the blue mug on the tray and the remaining mug in the sink")
    assert ps[-1]["target"] == {"category": "mug", "attributes": {}, "other": True}


# ------------------------------------------------------------------------------ parts named by rank or extreme

@pytest.mark.parametrize("text, part", [
    ("set the jar on the second shelf", "second shelf"),
    ("put the apple on the lowest shelf", "lowest shelf"),
    ("take the cup from the topmost shelf", "topmost shelf"),
    ("drop the key in the first compartment", "first compartment"),
])
def test_a_rank_or_extreme_before_a_part_noun_names_the_part(text, part):
    ps = prims(text)
    anchor = next(a for q in ps for a in q["anchors"] if a.get("part"))
    assert anchor["part"] == part and all(not q["anchor_free"] for q in ps)  # never a rank among shelves


def test_an_extreme_without_a_part_noun_is_reported():
    p = one("grab the topmost cup")
    assert spans(p) == ["topmost"] and af(p) == []


def test_the_far_corner_is_the_back_with_which_corner_reported():
    p = prims("move the lamp to the far corner of the table")[-1]
    assert p["anchors"][0]["region"] == "back" and spans(p) == ["corner"]
    p = one("the cup in the far right corner of the table")
    assert p["anchors"][0]["region"] == "back_right" and not spans(p)


# ------------------------------------------------------------------------------ comparatives of a side

@pytest.mark.parametrize("text, rel", [
    ("the vase more left", "leftmost"), ("grab the mug which is more to the right", "rightmost"),
    ("the bottle further back", "backmost"), ("take the bottle more to the front", "frontmost"),
])
def test_a_comparative_side_describing_a_referent_is_that_extreme(text, rel):
    p = one(text)
    assert af(p) == [(rel, 1)] and not spans(p)


@pytest.mark.parametrize("text", ["put the cup a bit further left", "move the bowl more to the back",
                                  "put the cup on the plate more to the left"])
def test_a_comparative_side_on_a_place_is_a_move_never_a_region(text):
    # "further left" from where it stands: no program carries it, so it must not become the left region
    p = parse(text, guard=False)
    for q in p.to_json()["primitives"]:
        assert all(a.get("region") in (None, "center") for a in q["anchors"]) and not q["anchor_free"]
    assert p.error is not None or any(spans(q) for q in p.to_json()["primitives"])


# ------------------------------------------------------------------------------ negated positions and relations

@pytest.mark.parametrize("text", [
    "the jar that is not on the left", "the cup not nearest to me", "the mug not in the middle",
    "the bowl which is not second from the right", "the cup not at the left end of the row",
    "the vase not in third position", "the cup, but not on the left", "grab the bowl, not the one in the middle",
])
def test_a_negated_side_rank_or_middle_is_reported_never_carried_positively(text):
    # none of these has a negated form in a program: the side / rank must not appear, and "not" is reported
    p = one(text)
    assert af(p) == [] and any("not" in s.split() for s in spans(p)), (af(p), spans(p))


@pytest.mark.parametrize("text, rel, region", [
    ("the plate not at the front of the table", "on", "front"),
    ("the bowl that is not on the left side of the table", "on", "left"),
    ("the cup not in the middle of the table", "on", "center"),
    ("the spoon that isn't between the plates", "between", None),
])
def test_a_negated_region_or_between_is_a_negated_anchor(text, rel, region):
    p = one(text)
    assert p["anchors"] and all(a["relation"] == rel and a.get("negated") for a in p["anchors"])
    assert p["anchors"][0].get("region") == region and not spans(p)


@pytest.mark.parametrize("text, rel, anchor", [
    ("give me any spoon except the one in the cup", "in", "cup"),
    ("the bowl other than the one on the tray", "on", "tray"),
    ("any fork but the one that is next to the sink", "next_to", "sink"),
])
def test_except_the_one_plus_a_relation_negates_the_relation(text, rel, anchor):
    p = one(text)
    assert [(a["category"], a["relation"], a.get("negated")) for a in p["anchors"]] == [(anchor, rel, True)]


def test_except_the_one_plus_a_side_is_reported():
    p = one("any bowl except the one on the left")
    assert af(p) == [] and p["anchors"] == [] and spans(p) == ["except the one on the left"]


@pytest.mark.parametrize("text, key, value", [
    ("the non-red cup", "color", "red"), ("grab a not blue bowl", "color", "blue"),
    ("the non metal spoon", "material", "metal"),
])
def test_a_negated_attribute_inside_the_phrase_is_an_exclusion(text, key, value):
    p = one(text)
    assert key not in p["target"]["attributes"] and p["target"]["exclude"] == [{"category": None,
                                                                               "attributes": {key: value}}]


def test_property_not_never_vanishes_from_a_positional_phrase():
    # every "not" is either carried (an exclusion / a negated anchor) or inside a reported span
    sides = ("on the left", "on the right", "in the middle", "at the back", "nearest to me", "second from the left",
             "in front of the bowl", "between the plates", "on the left side of the table", "next to the jar")
    for side, lead in itertools.product(sides, ("the cup that is not {s}", "the cup not {s}", "the cup, but not {s}",
                                                "grab the cup, not the one {s}")):
        text = lead.format(s=side)
        p = one(text)
        negated = any(a.get("negated") for a in p["anchors"]) or p["target"].get("exclude")
        reported = any("not" in s.split() for s in spans(p))
        assert negated or reported, (text, p)
        if not negated:
            assert af(p) == [] or all(r not in text for r, _ in af(p)), text


def test_a_negated_ranked_phrase_is_reported_and_still_names_the_noun():
    p = one("not the second jar, the fourth one")
    assert p["target"] == {"category": "jar", "attributes": {}} and af(p) == [("first", 4)]
    assert spans(p) == ["not the second jar"]  # never an exclusion of every jar


# ------------------------------------------------------------------------------ grades the schema has no relation for

@pytest.mark.parametrize("text, cat, word", [
    ("grab the heaviest crate", "crate", "heaviest"), ("the longer spoon", "spoon", "longer"),
    ("pick the reddest tomato", "tomato", "reddest"), ("the emptiest jar", "jar", "emptiest"),
    ("the thinnest book", "book", "thinnest"), ("the widest of the bowls", "bowl", "widest"),
])
def test_a_grade_without_a_relation_is_reported_never_part_of_the_name(text, cat, word):
    p = one(text)
    assert p["target"]["category"] == cat and spans(p) == [word] and "count" not in p["target"]


@pytest.mark.parametrize("text, cat", [("pick up the dryer sheet", "dryer sheet"), ("grab the cooler", "cooler"),
                                       ("the water jug", "water jug")])
def test_names_ending_like_a_grade_keep_their_words(text, cat):
    assert one(text)["target"]["category"] == cat


def test_a_size_grade_is_still_the_size_relation():
    assert af(one("the bigger crate")) == [("largest", 1)] and af(one("the tallest lamp")) == [("tallest", 1)]


def test_a_verbless_superlatives_anchor_is_no_destination():
    for text in ("the closest of the mugs to the kettle", "the nearest jar to the sink"):
        p = one(text)
        assert p["action"] == "pick" and p["anchors"][0]["relation"] == "closest_to", text


def test_among_never_joins_the_name():
    p = one("the cup among the plates")
    assert p["target"]["category"] == "cup" and spans(p) == ["among the plates"]


@pytest.mark.parametrize("text", ["the broom against the wall", "put the board up against the shelf"])
def test_against_is_next_to(text):
    assert prims(text)[-1]["anchors"][0]["relation"] == "next_to"


# ------------------------------------------------------------------------------ viewpoints no frame names

@pytest.mark.parametrize("text, span", [
    ("viewed from the front, grab the left jar", "viewed from the front"),
    ("seen from above, the cup on the right", "seen from above"),
])
def test_a_viewpoint_no_frame_names_is_reported_whole_never_a_side(text, span):
    p = one(text)
    assert spans(p) == [span] and p["frame_cue"] == "unspecified"
    assert af(p) in ([("leftmost", 1)], [("rightmost", 1)])  # "from the front" is no frontmost


@pytest.mark.parametrize("text, cue", [
    ("the mug on the right from the camera's view, not mine", "camera"),
    ("the left bowl, my left not yours", "user"),
])
def test_a_viewpoint_restated_by_contrast_keeps_the_chosen_cue(text, cue):
    p = one(text)
    assert p["frame_cue"] == cue and not p.get("frame_conflict") and not spans(p)
    assert not p["target"].get("exclude")  # "not mine" excludes no object called "mine"


def test_an_owner_is_never_an_excluded_category():
    p = one("grab the cup that is not yours")
    assert not p["target"].get("exclude") and spans(p) == ["not yours"]


def test_a_position_word_that_names_no_table_region_is_reported():
    # "upper" / "top" on a table are frame words no region carries: never silently part of "left"
    p = prims("place the box in the upper-left corner of the work surface")[-1]
    assert p["anchors"][0]["region"] == "left" and spans(p) == ["upper", "corner"]


@pytest.mark.parametrize("text, rel", [("take the cup from next to the bowl", "next_to"),
                                       ("remove the mug from behind the kettle", "behind")])
def test_a_source_followed_by_a_relation_is_that_relation(text, rel):
    p = one(text)
    assert p["anchors"][0]["relation"] == rel and not spans(p)


def test_a_source_region_of_the_table_is_the_pick_anchor():
    p = one("remove the jar from the right side of the counter")
    assert p["anchors"][0]["region"] == "right" and not spans(p)


# ------------------------------------------------------------------------------ a set is never ranked as one

@pytest.mark.parametrize("text, words", [
    ("put the two rightmost jars in the box", ["rightmost"]), ("grab both mugs on the left", ["on the left"]),
    ("the three biggest apples", ["biggest"]), ("the first two plates from the right", ["first", "from the right"]),
    ("all the spoons in the middle", ["in the middle"]), ("the last two bowls", ["last"]),
])
def test_an_extreme_or_rank_of_a_plural_is_reported_never_applied_per_member(text, words):
    ps = prims(text)
    assert ps[0]["target"].get("count") and ps[0]["anchor_free"] == [] and spans(ps[0]) == words


def test_a_destination_side_after_a_plural_is_still_carried():
    ps = prims("put all the forks in the left basket")
    assert ps[0]["target"]["count"] == "all" and af(ps[-1]) == [("leftmost", 1)] and not spans(ps[-1])


def test_property_a_plural_with_an_extreme_never_executes():
    from scene_kit import obj, scene

    from refguard.grounding import ground_program

    sc = scene(*(obj(f"cup_{j}", "cup", 0.45, 0.3 - 0.15 * j) for j in range(4)), obj("bowl_1", "bowl", 0.3, -0.3))
    for n, side in itertools.product(("two", "both", "all the", "three"), ("leftmost", "rightmost", "frontmost")):
        text = f"put {n} {side} cups in the bowl"
        r = ground_program(sc, parse(text))
        assert not any(c.executed for c in r.primitives), (text, [(c.decision, c.target) for c in r.primitives])


@pytest.mark.parametrize("text, want", [
    ("the plate nearest the front edge", [("frontmost", 1)]),
    ("grab the pear closest to the left edge of the table", [("leftmost", 1)]),
    ("the jar farthest from the right side", [("leftmost", 1)]),
    ("the second tin closest to the back edge", [("backmost", 2)]),
])
def test_closest_to_a_side_of_the_table_is_the_extreme_toward_it(text, want):
    p = one(text)
    assert af(p) == want and p["anchors"] == [] and not spans(p)


def test_closest_to_a_side_as_a_destination_is_that_region():
    p = prims("put the lamp closest to the back edge")[-1]
    assert p["action"] == "place" and p["anchors"][0]["region"] == "back"


def test_a_cue_opening_a_later_step_belongs_to_that_step_only():
    ps = prims("lift the left jar, then, from the camera's view, set it behind the kettle")
    assert [p["frame_cue"] for p in ps] == ["unspecified", "camera"]
    ps = prims("from the camera's view, lift the left jar, then set it behind the kettle")
    assert [p["frame_cue"] for p in ps] == ["camera", "camera"]  # said first: the whole sentence


# ------------------------------------------------------------------------------ comparisons the schema lacks

@pytest.mark.parametrize("text", ["the jar as big as the bowl", "the cup that is as tall as the vase"])
def test_an_equality_comparison_is_reported_never_an_attribute(text):
    p = one(text)
    assert "size" not in p["target"]["attributes"] and p["anchors"] == [] and spans(p)


def test_a_comparison_set_said_with_a_demonstrative_is_consumed():
    p = one("the smaller jar of these two")
    assert af(p) == [("smallest", 1)] and not spans(p)


def test_the_end_of_a_group_is_reported_not_a_sequence_marker():
    ps = prims("grab the mug at the end of the line")
    assert len(ps) == 1 and ps[0]["target"]["category"] == "mug" and spans(ps[0]) == ["at the end of the line"]


def test_a_relation_after_an_excluded_object_is_never_the_targets():
    # "except the pudding on the tray": the tray describes the pudding, which an exclusion cannot carry
    p = one("any dessert except the custard on the tray")
    assert p["anchors"] == [] and spans(p) == ["on the tray"]
    p = one("grab a cup that is not red on the tray")  # an attribute alone: the relation is the cup's
    assert p["anchors"][0]["category"] == "tray"
    ps = prims("put any jar except the blue one in the sink")  # a place: the destination
    assert ps[-1]["anchors"][0]["category"] == "sink"


def test_a_negated_participle_is_reported_never_an_excluded_category():
    p = one("the cup not facing the plate")
    assert not p["target"].get("exclude") and spans(p) == ["not facing the plate"]


@pytest.mark.parametrize("text, rel", [("the plate furthest back", "backmost"), ("the mug farthest forward", "frontmost")])
def test_furthest_back_or_forward_is_that_extreme(text, rel):
    assert af(one(text)) == [(rel, 1)]


@pytest.mark.parametrize("text, want", [
    ("grab the very first jar", [("first", 1)]), ("the very last plate", [("last", 1)]),
    ("the doll that's first", [("first", 1)]), ("the tallest one of all", [("tallest", 1)]),
    ("the third one of the four", [("first", 3)]),
])
def test_a_rank_said_with_an_intensifier_or_as_a_predicate_is_kept(text, want):
    # "first" / "last" there are ranks, never sequence markers that split the phrase
    p = one(text)
    assert af(p) == want and not spans(p)


def test_the_middle_of_a_group_is_middle_with_the_group_reported():
    p = one("the one in the middle of the others")
    assert af(p) == [("middle", 1)] and p["anchors"] == [] and spans(p) == ["others"]


def test_a_position_word_that_is_also_a_verb_names_the_part():
    p = one("take the fork out of the lower drawer")
    assert p["anchors"][0]["part"] == "lower drawer" and p["anchors"][0]["category"] == "drawer"
    assert prims("lower the jar into the basket")[-1]["anchors"][0]["category"] == "basket"  # still the verb


def test_an_extreme_but_one_is_the_second_from_that_end():
    assert af(one("grab the rightmost but one tin")) == [("rightmost", 2)]


@pytest.mark.parametrize("text, rels", [
    ("the jar in front and to the left of the kettle", {"left_of", "in_front_of"}),
    ("the jar in front of and right of the kettle", {"right_of", "in_front_of"}),
    ("the jar to the right and behind the kettle", {"right_of", "behind"}),
])
def test_two_relations_sharing_one_landmark_both_hold(text, rels):
    p = one(text)
    assert {a["relation"] for a in p["anchors"]} == rels and {a["category"] for a in p["anchors"]} == {"kettle"}
    assert all(a["relates"] == "target" for a in p["anchors"]) and af(p) == [] and not spans(p)


@pytest.mark.parametrize("word", ["immediate", "direct"])
def test_an_immediate_side_of_is_that_relation(word):
    p = one(f"the pear to the {word} left of the bowl")
    assert p["action"] == "pick" and [(a["category"], a["relation"]) for a in p["anchors"]] == [("bowl", "left_of")]


@pytest.mark.parametrize("text, words", [
    ("the green block closest to the red block that is closest to you", "closest to you"),
    ("grab the mug next to the jar which is nearest to me", "nearest to me"),
    ("pick the cup beside the bowl that is on the left", "on the left"),
])
def test_a_landmarks_own_extreme_is_reported_never_given_to_the_target(text, words):
    # an anchor cannot carry an anchor-free constraint; moving it to the target would switch the referent
    p = one(text)
    assert af(p) == [] and spans(p) == [words] and p["frame_cue"] == "unspecified"


def test_a_destinations_own_extreme_is_carried_by_the_place():
    p = prims("set the cup on whichever plate is nearest to you")[-1]
    assert p["action"] == "place" and af(p) == [("frontmost", 1)] and p["frame_cue"] == "robot"


# ------------------------------------------------------------------------------ negated modifiers the schema lacks

@pytest.mark.parametrize("text, span", [
    ("hand me the ladle, not the greasy one", "greasy"),
    ("I need a jar but not the sticky ones", "sticky"),
    ("any tin except the dented one please", "dented"),
    ("the bucket which isn't scratched", "scratched"),
    ("take the towel that is not soaked", "soaked"),
    ("grab the wrench, not the dusty old one", "dusty old"),
])
def test_a_negated_modifier_the_schema_lacks_is_reported_alone_never_excluded(text, span):
    # the exclusion cannot be carried, so nothing is excluded; the span is the modifier, the
    # negation and the head "one" are its function words (the primitive clarifies on it)
    p = one(text)
    assert not p["target"].get("exclude") and spans(p) == [span]


def test_a_negated_clause_with_a_verb_keeps_its_negation_in_the_span():
    p = one("take the box that doesn't have a label")
    assert spans(p) == ["doesn't have a label"] and not p["target"].get("exclude")


@pytest.mark.parametrize("text, want", [
    ("fetch the third tin in from the left", [("leftmost", 3)]),
    ("the second red one in from my right", [("rightmost", 2)]),
    ("I'll take the folder second in from the back", [("backmost", 2)]),
    ("grab the spoon three in from the right", [("rightmost", 3)]),
    ("the fourth glass in from the end", [("last", 4)]),
])
def test_a_rank_counted_in_from_an_end_is_that_rank_from_that_end(text, want):
    # "in from the left" counts from the left; the "in" is no containment and nothing is left over
    p = one(text)
    assert af(p) == want and p["anchors"] == [] and not spans(p)


# ------------------------------------------------------------------------------ "of" after a ranked noun: part or contents

@pytest.mark.parametrize("text, head, want, contents", [
    ("hand me the third spool of twine from the right", "spool", [("rightmost", 3)], "twine"),
    ("the leftmost skein of yarn", "skein", [("leftmost", 1)], "yarn"),
    ("grab the second reel of film", "reel", [("first", 2)], "film"),
    ("the fourth sack of flour from the left", "sack", [("leftmost", 4)], "flour"),
])
def test_the_contents_after_a_ranked_noun_are_never_a_whole_it_is_part_of(text, head, want, contents):
    # a spool is no part of the twine: the contents name the vessel ("twine spool") or are
    # reported, the rank and its end are kept, and nothing is a part_of
    p = one(text)
    cat = p["target"]["category"]
    assert cat.split()[-1] == head and not p["target"].get("part_of") and af(p) == want
    assert (cat == f"{contents} {head}" and not spans(p)) or (cat == head and spans(p) == [contents])


@pytest.mark.parametrize("text, part, whole", [
    ("put the stapler in the lower tray of the cabinet", "lower tray", "cabinet"),
    ("drop the brush into the top basket of the trolley", "top basket", "trolley"),
    ("set the file in the middle bin of the organizer", "middle bin", "organizer"),
])
def test_a_position_before_a_receptacle_of_a_furnishing_names_its_part(text, part, whole):
    a = prims(text)[-1]["anchors"][0]
    assert a["part"] == part and a["category"] == part.split()[-1] and a["part_of"]["category"] == whole
    assert not spans(prims(text)[-1])


def test_a_ranked_vessel_of_contents_keeps_the_vessel_reading_of_its_unranked_form():
    # "the left jar of jam" is named like "the jar of jam"; the rank stays a rank
    p, q = one("the left jar of jam"), one("the jar of jam")
    assert p["target"]["category"] == q["target"]["category"] and af(p) == [("leftmost", 1)]
    assert not p["target"].get("part_of")


# ------------------------------------------------------------------------------ "left" as the past of "leave"

@pytest.mark.parametrize("text, anchor, want", [
    ("fetch the scarf you left on the bench", ("bench", "on"), []),
    ("the thermos we left by the sink, grab it", ("sink", "near"), []),
    ("pick up the toy u left in the box", ("box", "in"), []),
    ("grab the notebook I left on the right", None, [("rightmost", 1)]),
    ("bring the tray left on the stool", ("stool", "on"), []),
])
def test_left_after_a_subject_or_before_a_place_is_a_verb_reported_never_a_side(text, anchor, want):
    # read as a side, "left" would rank the objects and pick the leftmost one: a confident wrong referent
    p = prims(text)[0]
    assert af(p) == want and "left" in spans(p)
    if anchor is not None:
        assert [(a["category"], a["relation"]) for a in p["anchors"]] == [anchor]


@pytest.mark.parametrize("text, want", [
    ("hand me the glass left of the jug", "left_of"), ("the plate on the left", "leftmost"),
    ("grab the left mug on the tray", "leftmost"),
])
def test_left_as_a_side_stays_a_side(text, want):
    p = one(text)
    assert want in [a["relation"] for a in p["anchors"]] + [r for r, _ in af(p)] and "left" not in spans(p)


# ------------------------------------------------------------------------------ negated bare predicates, "nearest X to me"

@pytest.mark.parametrize("text, key, value", [
    ("hand me the tumbler that isn't plastic", "material", "plastic"),
    ("the spoons that are not metal", "material", "metal"),
    ("fetch the bin which isn't glass", "material", "glass"),
])
def test_a_negated_bare_material_is_an_excluded_attribute_never_a_category(text, key, value):
    p = prims(text)[0]
    assert [e.get("category") for e in p["target"]["exclude"]] == [None]
    assert p["target"]["exclude"][0]["attributes"] == {key: value} and not spans(p)


@pytest.mark.parametrize("text, word", [
    ("pass me the chisel that is not blunt", "blunt"),
    ("grab the shears that aren't sharp", "sharp"),
    ("the kettle which isn't hot", "hot"),
])
def test_a_negated_unknown_quality_is_reported_never_an_excluded_category(text, word):
    # an excluded category "blunt" excludes nothing: the constraint would be lost silently
    p = one(text)
    assert not p["target"].get("exclude") and spans(p) == [word]


def test_a_negated_predicate_noun_is_still_an_excluded_category():
    assert [e["category"] for e in one("pick the fruit that is not an orange")["target"]["exclude"]] == ["orange"]


@pytest.mark.parametrize("text, rel, cue", [
    ("fetch the nearest towel to me", "frontmost", "user"),
    ("hand over the closest mug to me please", "frontmost", "user"),
    ("grab the farthest jar to me", "backmost", "user"),
    ("bring the nearest one to you", "frontmost", "robot"),
])
def test_the_superlative_x_to_me_names_the_speaker_as_landmark_and_frame(text, rel, cue):
    # read as the recipient of a giving verb, "to me" lost the frame: frontmost in an unspecified frame
    p = one(text)
    assert af(p) == [(rel, 1)] and p["frame_cue"] == cue and p["anchors"] == [] and not spans(p)


# ------------------------------------------------------------------------------ vague hedges on a place

@pytest.mark.parametrize("text, span", [
    ("hand me the stapler kinda by the printer", "kinda by the printer"),
    ("the towel sort of in the middle", "sort of in the middle"),
    ("grab the pan more or less on the right", "more or less on the right"),
    ("the pillow that's roughly behind the lamp", "roughly behind the lamp"),
])
def test_a_vaguely_hedged_place_is_reported_with_its_hedge_never_a_name_or_landmark(text, span):
    # read literally the hedge became a word of the name ("stapler kinda") or the place was
    # taken as stated; the hedged place is reported, so the robot asks
    p = one(text)
    assert spans(p) == [span] and p["anchors"] == [] and af(p) == []
    assert " " not in p["target"]["category"]


# ------------------------------------------------------------------------------ ranks from a vertical end

@pytest.mark.parametrize("text, want", [
    ("hand me the third plate from the bottom of the stack", ["third", "bottom of the stack"]),
    ("the crate second from the top", ["second from the top"]),
    ("fetch the fifth towel from the top", ["fifth", "top"]),
])
def test_a_rank_from_the_top_or_bottom_is_reported_never_a_rank_from_an_unnamed_end(text, want):
    # the schema ranks along the table only: "first" rank k would count along some row instead
    p = one(text)
    assert af(p) == [] and p["anchors"] == [] and spans(p) == want


def test_a_top_or_bottom_part_after_a_rank_stays_a_part():
    p = one("grab the second jar from the bottom shelf")
    assert p["anchors"][0]["part"] == "bottom shelf" and af(p) == [("first", 2)] and not spans(p)


@pytest.mark.parametrize("text, want", [
    ("pass me the far left spatula", [("leftmost", 1)]), ("far right tin", [("rightmost", 1)]),
    ("grab the extreme right one", [("rightmost", 1)]),
])
def test_far_or_extreme_before_a_side_intensifies_it(text, want):
    p = one(text)
    assert af(p) == want and not spans(p)


def test_far_without_a_side_is_reported():
    assert spans(one("take the far mug")) == ["far"]


@pytest.mark.parametrize("text, excluded", [
    ("hand me any towel besides the striped one", None), ("take every cup besides the blue one", "blue"),
    ("grab anything besides the kettle", "kettle"),
])
def test_besides_after_a_quantifier_excludes_never_a_next_to_anchor(text, excluded):
    p = one(text)
    assert p["anchors"] == []
    if excluded == "blue":
        assert p["target"]["exclude"][0]["attributes"] == {"color": "blue"}
    elif excluded is not None:
        assert p["target"]["exclude"][0]["category"] == excluded
    else:
        assert spans(p) == ["striped"]


def test_besides_without_a_quantifier_is_still_beside():
    assert [a["relation"] for a in one("the jug besides the toaster")["anchors"]] == ["next_to"]


@pytest.mark.parametrize("text", ["fetch the one just left of the middle", "the tin to the right of the leftmost"])
def test_a_side_of_a_landmark_named_only_by_its_place_is_reported_never_the_targets_place(text):
    # the landmark "the middle (one)" is an anchor with an anchor-free constraint, which the
    # schema cannot carry; giving "middle" to the target would pick the middle one itself
    p = one(text)
    assert af(p) == [] and p["anchors"] == [] and len(spans(p)) == 1


@pytest.mark.parametrize("text, want", [
    ("hand me the dumbbell second heaviest", None), ("the candle third tallest", [("tallest", 3)]),
    ("pick the pot that is second smallest", [("smallest", 2)]), ("the tin which is the fourth largest", [("largest", 4)]),
])
def test_an_ordinal_before_a_size_superlative_after_the_noun_ranks_that_superlative(text, want):
    p = one(text)
    if want is None:  # a grade with no relation: reported with its rank, never a rank from an unnamed end
        assert af(p) == [] and spans(p) == ["second heaviest"] and p["target"]["category"] == "dumbbell"
    else:
        assert af(p) == want and not spans(p)


@pytest.mark.parametrize("text, span", [
    ("move the lamp a bit to the left", None), ("slide the tray slightly right", None),
    ("nudge the jar a few inches back", None),
])
def test_a_move_by_an_amount_is_never_a_place_in_a_table_region(text, span):
    # "a bit to the left" is relative to where the object stands: no region, no side is the goal
    p = parse(text, guard=False)
    places = [q for q in p.to_json()["primitives"] if q["action"] == "place"]
    assert p.error is not None or all(spans(q) and not any(a.get("region") for a in q["anchors"]) for q in places)


def test_an_amount_before_a_relation_with_a_landmark_keeps_the_relation():
    p = prims("put the cup a bit to the left of the plate")[-1]
    assert [(a["category"], a["relation"]) for a in p["anchors"]] == [("plate", "left_of")]


@pytest.mark.parametrize("text, span", [
    ("grab the third longest ruler", "third longest"), ("the second darkest mug", "second darkest"),
])
def test_a_rank_of_a_grade_the_schema_lacks_is_reported_with_the_grade(text, span):
    p = one(text)
    assert af(p) == [] and spans(p) == [span]


@pytest.mark.parametrize("text", ["hand me the bowl in the middle of the four", "the kettle in the middle of those three"])
def test_the_middle_of_a_counted_set_is_middle_with_the_set_consumed(text):
    p = one(text)
    assert af(p) == [("middle", 1)] and p["anchors"] == [] and not spans(p)


@pytest.mark.parametrize("text, head, span", [
    ("fetch the jar of green olives", "jar", "green olives"), ("the tin of red paint", "tin", "red paint"),
])
def test_a_colour_of_the_contents_is_reported_with_them_never_the_vessels(text, head, span):
    p = one(text)
    assert p["target"]["category"] == head and not p["target"]["attributes"] and spans(p) == [span]


@pytest.mark.parametrize("text, order", [
    ("hand me the scarf on your left from my side", ["robot", "user"]),
    ("pass me the plate on my right from the robot's view", ["user", "robot"]),
])
def test_a_recipient_me_is_no_viewer_in_the_order_of_a_conflict(text, order):
    assert one(text).get("frame_conflict") == order


@pytest.mark.parametrize("text, side", [
    ("set the left vase on the shelf, my left", "leftmost"), ("move the right lamp onto the desk, your right", "rightmost"),
])
def test_a_side_restated_with_its_viewer_is_a_cue_never_a_second_side_on_the_destination(text, side):
    pick, place = prims(text)
    assert af(pick) == [(side, 1)] and af(place) == [] and pick["frame_cue"] != "unspecified"


@pytest.mark.parametrize("text, span", [
    ("fetch the chair from stage right", "stage right"), ("hand me the mask from downstage", "downstage"),
    ("grab the flag at centre stage", "centre stage"),
])
def test_a_stage_direction_is_reported_never_a_side_or_a_stage_landmark(text, span):
    # "stage right" is the performers' right facing the audience: no frame of the scene
    p = one(text)
    assert af(p) == [] and p["anchors"] == [] and spans(p) == [span]


@pytest.mark.parametrize("text, cat, excluded", [
    ("fetch me a spoon, anything but the ladle", "spoon", "ladle"),
    ("grab a magazine, anything except the newspaper", "magazine", "newspaper"),
])
def test_an_appositive_anything_but_narrows_the_phrase_before_it(text, cat, excluded):
    # not a second pick of "anything": the one object asked for, minus the excluded one
    p = one(text)
    assert p["target"]["category"] == cat and [e["category"] for e in p["target"]["exclude"]] == [excluded]


def test_anything_but_after_a_sequence_word_is_its_own_pick():
    assert len(prims("take the cup, then anything but the plate")) == 2


@pytest.mark.parametrize("text, part, cat", [
    ("put the vitamin in the Tuesday compartment", "tuesday compartment", "compartment"),
    ("drop the ladle in the utensil drawer", "utensil drawer", "drawer"),
    ("put the receipt in the tax section", "tax section", "section"),
])
def test_a_part_noun_named_by_a_word_is_that_part_as_said(text, part, cat):
    a = prims(text)[-1]["anchors"][0]
    assert a["part"] == part and a["category"] == cat and not a.get("part_of")


@pytest.mark.parametrize("text, landmark, rank", [
    ("grab the second stool from the door", "door", 2), ("the third lamp from the piano", "piano", 3),
    ("fetch the fourth chair counting from the heater", "heater", 4),
])
def test_a_rank_counted_from_a_landmark_is_the_ranked_distance_to_it(text, landmark, rank):
    # "first" rank k along an unnamed end plus "near the door" would rank some row instead
    p = one(text)
    assert [(a["category"], a["relation"], a.get("rank", 1)) for a in p["anchors"]] == [(landmark, "closest_to", rank)]
    assert af(p) == [] and " " not in p["target"]["category"]


def test_a_rank_from_a_receptacle_stays_a_source():
    p = one("take the second mug from the crate")
    assert [a["relation"] for a in p["anchors"]] == ["in"] and af(p) == [("first", 2)]


@pytest.mark.parametrize("text, span, dest", [
    ("move all crates except the dented one to the dock", "dented", "dock"),
    ("put any towel but the stained one in the hamper", "stained", "hamper"),
])
def test_an_exclusion_the_schema_lacks_never_negates_the_destination_after_it(text, span, dest):
    ps = prims(text)
    place = ps[-1]
    assert place["anchors"][0]["category"] == dest and not place["anchors"][0].get("negated")
    assert span in [s for p in ps for s in spans(p)]


@pytest.mark.parametrize("text, want", [
    ("grab the flask behind the others", [("backmost", 1)]), ("the jug left of the others", [("leftmost", 1)]),
    ("the tin next to the others", []),
])
def test_the_others_are_a_group_never_an_anchor_category(text, want):
    # "the others" names the rest of the set: its side is the phrase's extreme, the group is reported
    p = one(text)
    assert p["anchors"] == [] and af(p) == want and spans(p) == ["others"]


def test_apart_from_the_others_excludes_no_category():
    p = one("fetch the one apart from the others")
    assert not p["target"].get("exclude") and spans(p) == ["others"]


@pytest.mark.parametrize("text, want", [
    ("hand me the jug more big", [("largest", 1)]), ("the candle more tall, please", [("tallest", 1)]),
    ("grab the tin smaller", [("smallest", 1)]),
])
def test_a_bare_comparative_after_the_noun_ranks_the_set(text, want):
    # "the jug more big" (no "than"): the bigger one of them, as "the bigger jug"
    p = one(text)
    assert af(p) == want and not spans(p) and p["anchors"] == []


def test_a_comparative_after_the_noun_with_than_is_still_the_comparison():
    assert [a["relation"] for a in one("the jug more big than the kettle")["anchors"]] == ["larger_than"]


@pytest.mark.parametrize("text, anchor, want", [
    ("set the pear on the left of the two plates", "plate", "leftmost"),
    ("place the jar on the right of the three shelves", "shelf", "rightmost"),
])
def test_on_a_side_of_a_counted_set_is_on_that_end_one(text, anchor, want):
    # the pear goes on the left plate, never beside both plates
    p = prims(text)[-1]
    assert [(a["category"], a["relation"], a.get("count")) for a in p["anchors"]] == [(anchor, "on", None)]
    assert af(p) == [(want, 1)]


def test_the_middle_of_two_named_objects_is_between_them():
    p = one("grab the sponge in the middle of the two buckets")
    assert [(a["category"], a["relation"]) for a in p["anchors"]] == [("bucket", "between")] * 2
    assert not p["anchors"][0].get("count") and af(p) == [] and not spans(p)


@pytest.mark.parametrize("text, region", [
    ("grab the pliers from the back of the bench", "back"),
    ("set the vise down in the middle of the worktop", "center"),
    ("pick the nut from the back right corner of the bench", "back_right"),
    ("put the mug on the left side of the work top", "left"),
])
def test_regions_of_a_bench_or_worktop_are_table_regions(text, region):
    # README (session 5): a region of the work surface, by whatever name, is a table region
    p = prims(text)[-1]
    assert [(a["category"], a.get("region"), a["relation"]) for a in p["anchors"]] == [("table", region, "on")]
    assert not spans(p)


def test_a_bench_without_a_region_stays_a_bench():
    assert [a["category"] for a in prims("put the cushion on the bench")[-1]["anchors"]] == ["bench"]


@pytest.mark.parametrize("text, want", [
    ("grab the smallest jar out of the three", [("smallest", 1)]),
    ("pick the leftmost pen out of them all", [("leftmost", 1)]),
    ("the second box out of the five, please", [("first", 2)]),
])
def test_out_of_a_counted_set_is_the_set_a_rank_ranks(text, want):
    p = one(text)
    assert af(p) == want and not spans(p) and p["anchors"] == []


def test_out_of_a_named_container_is_still_a_source():
    p = one("take the biggest cup out of the box")
    assert [(a["category"], a["relation"]) for a in p["anchors"]] == [("box", "in")]


@pytest.mark.parametrize("text, target, excluded", [
    ("grab the wooden spoon not the metal", "spoon", "metal"),
    ("pass me the paper plate, not the plastic", "plate", "plastic"),
    ("the steel pan not the porcelain please", "pan", "ceramic"),
    ("any plate except the paper", "plate", "paper"),
])
def test_a_bare_material_word_after_a_negation_is_the_excluded_ones_material(text, target, excluded):
    # the noun is elided ("not the metal one"): the exclusion names a material, no category
    p = one(text)
    assert p["target"]["category"] == target
    assert p["target"]["exclude"] == [{"category": None, "attributes": {"material": excluded}}]


def test_a_bare_material_word_as_the_target_is_still_a_noun():
    assert one("take the plastic")["target"]["category"] == "plastic"


@pytest.mark.parametrize("text, anchor, relation", [
    ("set the jug at the tray", "tray", "on"),
    ("put the lemon at the bowl", "bowl", "in"),
    ("place the book at the lamp", "lamp", "near"),
])
def test_a_destination_said_with_at_is_read_by_the_landmarks_kind(text, anchor, relation):
    # README: a non-native / misheard destination preposition is read by the landmark's kind
    p = prims(text)[-1]
    assert [(a["category"], a["relation"]) for a in p["anchors"]] == [(anchor, relation)]


def test_at_in_a_pick_stays_near():
    assert [a["relation"] for a in one("take the cup at the tray")["anchors"]] == ["near"]


@pytest.mark.parametrize("text", [
    "put the jar in centre of table",
    "set the bowl in middle of table",
    "put the jar in the centre of table",
    "put the jar in center of the desk",
])
def test_a_table_centre_said_without_articles_is_the_table_centre(text):
    # telegraphic / second-language wording drops the articles; the region is the same
    p = prims(text)[-1]
    assert [(a["category"], a.get("region"), a["relation"]) for a in p["anchors"]] == [("table", "center", "on")]
    assert not spans(p)


@pytest.mark.parametrize("text, part", [
    ("put the rye on the top shelf and the sourdough on the bottom one", "bottom shelf"),
    ("put the towel on the bottom shelf and the soap on the top one", "top shelf"),
    ("set the mug on the top rack, then the bowl on the bottom one", "bottom rack"),
])
def test_a_position_before_one_names_the_borrowed_part(text, part):
    # "the bottom one" after "the top shelf": the other part of the same kind, named as said
    p = prims(text)[-1]
    assert [a.get("part") for a in p["anchors"]] == [part] and not spans(p)


def test_a_position_before_one_with_nothing_to_borrow_is_reported():
    assert spans(one("grab the bottom one")) == ["bottom"]


# ------------------------------------------------------------------ session 6 (PA3)

@pytest.mark.parametrize("text, af_", [
    ("on my screen the rightmost kettle please", [("rightmost", 1)]),
    ("grab the third jar from the left in this photo", [("leftmost", 3)]),
    ("in picture, the frontmost tin", [("frontmost", 1)]),
    ("the spatula left of the pan, on your screen", []),
])
def test_a_screen_or_photo_without_its_article_is_the_camera_view(text, af_):
    # a remote user's screen shows the external camera's image: the camera cue, nothing reported
    p = one(text)
    assert p["frame_cue"] == "camera" and af(p) == af_ and not spans(p)


@pytest.mark.parametrize("text, side", [
    ("the left side kettle", "leftmost"),
    ("hand me the right hand spatula", "rightmost"),
    ("take the left hand side tin please", "leftmost"),
    ("lift the right-hand side jar", "rightmost"),
    ("grab the left side one", "leftmost"),
])
def test_a_side_said_as_a_noun_before_the_head_is_the_side(text, side):
    p = one(text)
    assert af(p) == [(side, 1)] and "side" not in p["target"]["category"] \
        and "hand" not in p["target"]["category"] and not spans(p)


def test_a_side_noun_before_a_part_noun_stays_the_parts_name():
    p = one("grab the left side drawer")
    assert p["target"]["category"] == "drawer" and p["target"].get("part") == "left side drawer"


@pytest.mark.parametrize("text, cat, key, kept, gone", [
    ("not the red kettle, grab the white one", "kettle", "color", "white", "red"),
    ("Not the small tin, pass me the big one.", "tin", "size", "large", "small"),
    ("not the plastic spoon, hand me the wooden one", "spoon", "material", "wood", "plastic"),
])
def test_one_after_a_negated_phrase_told_by_a_modifier_is_the_same_kind(text, cat, key, kept, gone):
    # the negated phrase and the asked one differ only by the modifier: "one" is the negated noun
    p = one(text)
    t = p["target"]
    assert t["category"] == cat and t["attributes"] == {key: kept}
    assert t["exclude"] == [{"category": cat, "attributes": {key: gone}}] and not spans(p)


@pytest.mark.parametrize("text, cat", [
    ("not the ladle, bring me the other one", "ladle"),
    ("not this tin, hand me the other tin", "tin"),
    ("I don't want that jug, pass me a different jug", "jug"),
])
def test_the_other_one_after_a_negated_bare_noun_is_the_other_of_that_kind(text, cat):
    # as "not that jar, the other one" (README): the other one of that kind, never an exclusion of the kind
    p = one(text)
    assert p["target"]["category"] == cat and p["target"].get("other") is True
    assert not p["target"].get("exclude") and not spans(p)


@pytest.mark.parametrize("text, side, rank", [
    ("from the right, hand me the third spatula", "rightmost", 3),
    ("counting from the left, take the second kettle", "leftmost", 2),
    ("from right side, the fourth tin please", "rightmost", 4),
    ("from the front the second jar, grab it", "frontmost", 2),
    ("from right the third ladle please", "rightmost", 3),
])
def test_a_counting_end_said_before_the_ranked_phrase_is_its_end(text, side, rank):
    # the end is fronted as a phrase of its own; it counts the ordinal that follows (never "first")
    p = prims(text)[0]
    assert af(p) == [(side, rank)] and p["anchors"] == [] and not spans(p)


def test_a_fronted_end_keeps_its_viewer():
    p = one("from my left the second kettle")
    assert af(p) == [("leftmost", 2)] and p["frame_cue"] == "user"


def test_a_fronted_side_without_an_ordinal_is_not_moved():
    # "from the left, take the kettle": no rank to count, so nothing is made of the side silently
    p = one("from the left, take the kettle")
    assert af(p) != [("first", 1)] and (spans(p) or af(p) == [("leftmost", 1)])


@pytest.mark.parametrize("text, rel", [
    ("take the tin of the middle", "middle"),
    ("the kettle of the centre, please", "center"),
    ("put the ladle on the tray of the middle", "middle"),
])
def test_of_the_middle_is_the_middle_one(text, rel):
    # learner English "the X of the middle" = "the X in the middle" (as "of the left")
    p = prims(text)[-1]
    assert af(p) == [(rel, 1)] and not spans(p)


@pytest.mark.parametrize("text, excluded", [
    ("the jug that is not green and not white", [{"color": "green"}, {"color": "white"}]),
    ("grab a tin thats not small and not metal", [{"size": "small"}, {"material": "metal"}]),
])
def test_two_negated_predicates_joined_by_and_exclude_both(text, excluded):
    p = one(text)
    assert [e["attributes"] for e in p["target"]["exclude"]] == excluded and not p["target"]["attributes"]
    assert not spans(p)


@pytest.mark.parametrize("text, excluded", [
    ("any jug except the green and the white one", [{"color": "green"}, {"color": "white"}]),
    ("every tin except the small and the large one", [{"size": "small"}, {"size": "large"}]),
    ("pick any spatula but the wooden and the plastic spatula", [{"material": "wood"}, {"material": "plastic"}]),
])
def test_a_phrase_coordinated_after_an_exception_is_excluded_too(text, excluded):
    # never the target's own colour: "except the green and the white one" must not ask for a white jug
    p = one(text)
    t = p["target"]
    assert [e["attributes"] for e in t["exclude"]] == excluded and not t["attributes"] and not spans(p)


def test_an_exception_list_keeps_the_places_destination():
    ps = prims("move every tin except the red and the blue one onto the shelf")
    assert [e["attributes"] for e in ps[0]["target"]["exclude"]] == [{"color": "red"}, {"color": "blue"}]
    assert ps[-1]["anchors"][0]["category"] == "shelf" and len(ps) == 2


def test_a_new_noun_after_an_exception_is_a_second_object():
    ps = prims("take any jug except the green one and the ladle")
    assert ps[0]["target"]["exclude"] == [{"category": None, "attributes": {"color": "green"}}]
    assert ps[-1]["target"]["category"] == "ladle"


@pytest.mark.parametrize("text, part, parent, rel", [
    ("slip the card into the front pocket of the rucksack", "front pocket", "rucksack", "in"),
    ("take the keys out of the side pocket of the jacket", "side pocket", "jacket", "in"),
    ("grab the coin from the small pouch of the purse", "pouch", "purse", "in"),
    ("fetch the pen from the top drawer of the desk", "top drawer", "desk", "in"),
])
def test_a_pocket_or_pouch_of_a_named_parent_is_a_part_that_holds_things(text, part, parent, rel):
    p = prims(text)[-1]
    a = p["anchors"][0]
    assert a.get("part") == part and a["part_of"]["category"] == parent and a["relation"] == rel and not spans(p)


@pytest.mark.parametrize("text, cat, excluded", [
    ("green one is not, yellow kettle take", "kettle", {"color": "green"}),
    ("small tin no, the big tin please", "tin", {"size": "small"}),
    ("the plastic ladle is not, hand me the wooden ladle", "ladle", {"material": "plastic"}),
])
def test_a_negation_said_after_its_phrase_excludes_it(text, cat, excluded):
    # learner / terse order: "X no, Y" = "not X, Y"
    p = prims(text)[0]
    t = p["target"]
    assert t["category"] == cat and [e["attributes"] for e in t["exclude"]] == [excluded] and not spans(p)


@pytest.mark.parametrize("text, cat", [
    ("this jug no, other jug give me", "jug"),
    ("that kettle no, the other kettle please", "kettle"),
])
def test_a_postposed_negation_of_this_one_asks_for_the_other(text, cat):
    p = prims(text)[0]
    assert p["target"]["category"] == cat and p["target"].get("other") is True and not spans(p)


def test_a_lone_trailing_no_is_no_negated_phrase():
    # "pick the spatula. no": a word alone, nothing moves to the front
    p = prims("grab the spatula, no")[0]
    assert p["target"]["category"] == "spatula" and not p["target"].get("exclude")


@pytest.mark.parametrize("text", [
    "take the ladle from center of table",
    "grab the tin from centre of the counter",
])
def test_center_of_said_without_its_article_after_from_is_the_table_centre(text):
    p = one(text)
    assert [(a["category"], a.get("region")) for a in p["anchors"]] == [("table", "center")] and not spans(p)


@pytest.mark.parametrize("text, part", [
    ("put the spoon in drawer of the dresser, the top one", "top drawer"),
    ("put the ladle into the drawer of the cabinet, the middle one", "middle drawer"),
    ("set the jar on the shelf, the bottom one", "bottom shelf"),
])
def test_a_position_said_after_a_part_destination_names_the_part(text, part):
    p = prims(text)[-1]
    assert p["anchors"][0].get("part") == part and p["anchor_free"] == [] and not spans(p)


@pytest.mark.parametrize("text, kept, gone", [
    ("not the green, the yellow", {"color": "yellow"}, {"color": "green"}),
    ("hand me the big, not the small", {"size": "large"}, {"size": "small"}),
    ("take the wooden, not the plastic", {"material": "wood"}, {"material": "plastic"}),
])
def test_a_modifier_said_with_its_article_and_no_noun_is_a_phrase(text, kept, gone):
    # "the yellow" = "the yellow one": the contrast is kept, never 'no target'
    p = one(text)
    t = p["target"]
    assert t["attributes"] == kept and [e["attributes"] for e in t["exclude"]] == [gone] and not spans(p)


def test_an_elided_noun_after_a_negated_full_phrase_is_that_noun():
    t = one("not the green kettle, the yellow")["target"]
    assert t["category"] == "kettle" and t["attributes"] == {"color": "yellow"}


@pytest.mark.parametrize("text, conflict", [
    ("the rightmost jug from my view but your right", ["user", "robot"]),
    ("grab the left tin from your pov but my left", ["robot", "user"]),
])
def test_but_before_a_second_viewers_side_is_the_conflict_not_a_lost_word(text, conflict):
    p = one(text)
    assert p.get("frame_conflict") == conflict and not spans(p)


@pytest.mark.parametrize("text, rel, rank", [
    ("hand me the second from the left", "leftmost", 2),
    ("the third from your right, please", "rightmost", 3),
    ("grab number 3 from the left", "leftmost", 3),
])
def test_an_ordinal_with_its_noun_elided_is_the_ranked_one(text, rel, rank):
    # "the second from the left" = "the second one from the left" (never 'no target')
    p = one(text)
    assert af(p) == [(rel, rank)] and p["target"]["category"] == "object" and not spans(p)


@pytest.mark.parametrize("text", ["grab the jug at the end", "the one at the end, please"])
def test_at_the_end_after_a_phrase_is_reported_never_a_sequence_word(text):
    # which end is not said: the words are reported (README: "the cup at the end of the row")
    p = one(text)
    assert any("end" in s for s in spans(p))


@pytest.mark.parametrize("text, region", [
    ("counter left side, the kettle, please take", "left"),
    ("the ladle, table back side", "back"),
    ("hand me the tin, front of the table", "front"),
])
def test_a_table_region_said_as_its_own_phrase_says_where_the_object_is(text, region):
    p = one(text)
    assert [(a["category"], a.get("region"), a["relation"]) for a in p["anchors"]] == [("table", region, "on")]
    assert not spans(p)


@pytest.mark.parametrize("text, rel", [
    ("hand me the closer kettle", "frontmost"),
    ("the farther one, please", "backmost"),
    ("take the further of the jugs", "backmost"),
    ("grab the more distant tin", "backmost"),
])
def test_a_distance_comparative_before_the_noun_is_the_one_of_them_that_way(text, rel):
    # as "the nearest cup" / "the bigger bowl": never a name ("farther tin") or a lost word
    p = one(text)
    assert af(p) == [(rel, 1)] and p["anchors"] == [] and " " not in p["target"]["category"] and not spans(p)


def test_a_distance_comparative_with_its_landmark_stays_the_relation():
    p = one("the closer jug to the kettle")
    assert [(a["category"], a["relation"]) for a in p["anchors"]] == [("kettle", "closest_to")] and af(p) == []


@pytest.mark.parametrize("text, rel", [
    ("take the biggest", "largest"), ("hand me the tallest, please", "tallest"), ("grab the leftmost", "leftmost"),
])
def test_a_superlative_with_its_noun_elided_is_the_extreme_one(text, rel):
    p = one(text)
    assert af(p) == [(rel, 1)] and p["target"]["category"] == "object" and not spans(p)


@pytest.mark.parametrize("text, region", [
    ("fetch the tin from the back left quadrant of the counter", "back_left"),
    ("put the kettle in the front zone of the desk", "front"),
])
def test_a_quadrant_or_zone_of_the_work_surface_is_its_region(text, region):
    p = prims(text)[-1]
    assert [(a["category"], a.get("region"), a["relation"]) for a in p["anchors"]] == [("table", region, "on")]
    assert not spans(p)


@pytest.mark.parametrize("text", [
    "hand me the jug between the other two",
    "take the spatula in between the others",
    "grab the tin between the rest, please",
])
def test_between_the_others_is_the_middle_one(text):
    # "the other two" / "the others" are the objects beside it, no landmark to relate to
    p = one(text)
    assert af(p) == [("middle", 1)] and p["anchors"] == [] and not spans(p)


def test_between_two_named_others_stays_a_relation():
    p = one("grab the kettle between the other two kettles")
    assert [a["relation"] for a in p["anchors"]] == ["between", "between"]


@pytest.mark.parametrize("text, cat, said", [
    ("not the dusty one, the other kettle", "kettle", "dusty"),
    ("the other tin, not the dented one", "tin", "dented"),
])
def test_other_after_a_negated_unrepresentable_modifier_adds_no_other_flag(text, cat, said):
    # README: a contrast word inside the same request as a negation adds no `other` flag; the
    # negated modifier is reported, so the grounder asks
    p = one(text)
    assert p["target"]["category"] == cat and not p["target"].get("other") and said in spans(p)


@pytest.mark.parametrize("text", [
    "the kettle touching the toaster",
    "grab the jug that is touching the kettle",
    "the tin in contact with the jar",
])
def test_touching_is_next_to(text):
    p = one(text)
    assert [a["relation"] for a in p["anchors"]] == ["next_to"] and not spans(p)


def test_on_my_monitor_is_the_camera_view():
    p = one("on my monitor, the leftmost kettle")
    assert p["frame_cue"] == "camera" and af(p) == [("leftmost", 1)] and not spans(p)


@pytest.mark.parametrize("text, side, cue", [
    ("hand me the camera-left kettle", "leftmost", "camera"),
    ("take my right jug", "rightmost", "user"),
    ("grab the robot's left tin", "leftmost", "robot"),
    ("pass the camera's right ladle", "rightmost", "camera"),
])
def test_a_viewer_and_side_before_the_noun_are_its_cue_and_side(text, side, cue):
    # never the viewer as the object ("the camera's left cup" is a cup)
    p = one(text)
    assert af(p) == [(side, 1)] and p["frame_cue"] == cue and p["target"]["category"] not in ("camera", "robot")
    assert not spans(p)


def test_a_viewers_left_and_right_said_as_a_heading_stays_one_cue():
    ps = prims("using my left and right, grab the left jug, then set it on the right tray")
    assert [p["frame_cue"] for p in ps] == ["user", "user"] and not any(spans(p) for p in ps)


@pytest.mark.parametrize("text, rel", [
    ("centre kettle please", "center"),
    ("center jug, take it", "center"),
])
def test_centre_opening_a_terse_phrase_is_the_centre_one(text, rel):
    p = prims(text)[0]
    assert af(p) == [(rel, 1)] and not spans(p)


def test_centre_before_a_determiner_stays_the_verb():
    p = prims("center the kettle on the tray")[-1]
    assert p["anchors"][0]["category"] == "tray"


@pytest.mark.parametrize("text, rel", [
    ("take the kettle of middle", "middle"), ("the jug of left", "leftmost"), ("grab the tin of centre", "center"),
])
def test_of_middle_without_its_article_is_the_middle_one(text, rel):
    p = one(text)
    assert af(p) == [(rel, 1)] and not spans(p)


def test_a_size_superlative_the_lexicon_lacks_ranks_by_size():
    p = one("tiniest jug out of the four")
    assert af(p) == [("smallest", 1)] and not spans(p)


def test_a_bin_of_contents_is_a_vessel_not_a_part():
    assert one("grab the bin of bolts")["target"]["category"] == "bolt bin"
    a = prims("put the nut in the bottom bin of the rack")[-1]["anchors"][0]
    assert a.get("part") == "bottom bin" and a["part_of"]["category"] == "rack"


@pytest.mark.parametrize("text, key, kept, gone", [
    ("hand me the jug of plastic, not of glass", "material", "plastic", "glass"),
    ("the tin of metal, not of wood", "material", "metal", "wood"),
])
def test_a_material_said_with_of_and_negated_is_excluded(text, key, kept, gone):
    t = one(text)["target"]
    assert t["attributes"] == {key: kept} and t["exclude"] == [{"category": None, "attributes": {key: gone}}]


@pytest.mark.parametrize("text, rel", [
    ("the kettle closest to the front of the table", "frontmost"),
    ("grab the jug furthest to the left of the counter", "leftmost"),
    ("the tin farthest to the back of the desk", "backmost"),
])
def test_an_extreme_said_with_of_the_work_surface_is_that_extreme(text, rel):
    # "of the table" restates where the side is; it is no second landmark (never a reported 'table')
    p = one(text)
    assert af(p) == [(rel, 1)] and p["anchors"] == [] and not spans(p)


@pytest.mark.parametrize("text, desc, dest", [
    ("put the jug that is next to the kettle on the tray", ("kettle", "next_to"), ("tray", "on")),
    ("set the tin that's in the crate on the shelf", ("crate", "in"), ("shelf", "on")),
    ("put the jar that is taller than the vase in the sink", ("vase", "taller_than"), ("sink", "in")),
    ("put the tin bigger than the jar in the crate", ("jar", "larger_than"), ("crate", "in")),
    ("place the jug closest to the kettle on the tray", ("kettle", "closest_to"), ("tray", "on")),
])
def test_a_described_object_keeps_its_description_and_the_next_place_is_the_destination(text, desc, dest):
    # the relative clause / comparison picks WHICH object; the place phrase after it says where it goes
    # (was: the description's landmark became the destination and the object was chosen without it)
    ps = prims(text)
    assert ps[-1]["action"] == "place"
    assert [(a["category"], a["relation"]) for a in ps[-1]["anchors"]][:1] == [dest]
    if desc is not None:
        assert [(a["category"], a["relation"]) for a in ps[0]["anchors"]] == [desc]


@pytest.mark.parametrize("text, region", [
    ("set the shaker at the back of the bar", "back"),
    ("grab the jigger on the left side of the island", "left"),
    ("the strainer in the middle of the bar", "center"),
])
def test_a_bar_or_island_in_a_region_phrase_is_the_work_surface(text, region):
    p = prims(text)[-1]
    assert [(a["category"], a.get("region"), a["relation"]) for a in p["anchors"]] == [("table", region, "on")]
    assert not spans(p)


@pytest.mark.parametrize("text", ["grab the chocolate bar", "take the granola bar from the shelf"])
def test_a_bar_outside_a_region_phrase_stays_an_object(text):
    assert prims(text)[0]["target"]["category"].endswith("bar")


@pytest.mark.parametrize("text, rel", [
    ("the kettle farthest from the left side of the table", "rightmost"),
    ("the jug nearest the right side of the counter", "rightmost"),
    ("the tin farthest from the front of the desk", "backmost"),
])
def test_an_extreme_toward_or_away_from_a_side_of_the_surface_is_that_extreme(text, rel):
    p = one(text)
    assert af(p) == [(rel, 1)] and p["anchors"] == [] and not spans(p)


def test_centre_one_of_a_set_is_the_centre_one():
    p = one("center one of the green jugs")
    assert af(p) == [("center", 1)] and p["target"]["attributes"] == {"color": "green"} and not spans(p)


@pytest.mark.parametrize("text, part", [
    ("set the ladle inside the drawer of bottom", "bottom drawer"),
    ("put the pan on the burner of front", "front burner"),
])
def test_a_part_noun_of_a_position_is_that_part(text, part):
    # learner "the drawer of top" = the top drawer
    p = prims(text)[-1]
    assert p["anchors"][0].get("part") == part and not spans(p)


# --- session 6 (lead): a superlative right after a material / colour noun, its landmark said with an article ---

@pytest.mark.parametrize("text, head, anchor, rel", [
    ("the glass nearest the vase", "glass", "vase", "closest_to"),
    ("hand me the paper closest the printer", "paper", "printer", "closest_to"),
    ("grab the glass farthest the sink", "glass", "sink", "farthest_from"),
    ("the orange nearest the kettle", "orange", "kettle", "closest_to"),
])
def test_material_noun_before_a_superlative_relation_is_the_head(text, head, anchor, rel):
    """'the glass nearest the vase' is a glass near the vase: never a glass vase nearest the robot."""
    prim = parse(text).primitives[0]
    assert prim.target.category == head and not prim.target.attributes
    assert [(a.phrase.category, a.relation) for a in prim.anchors] == [(anchor, rel)]
    assert not prim.anchor_free


@pytest.mark.parametrize("text", ["the glass closest too the vase", "the mug nearest too the kettle"])
def test_superlative_then_too_then_landmark_is_reported_not_read_as_nearest_the_robot(text):
    prim = parse(text).primitives[0]
    assert prim.unparsed and not prim.anchor_free and not prim.anchors

"""The offline parser on spoken discourse (issue 9): the frames people wrap a request in.

Asides that name no object and ask nothing are consumed (never one that names an object or a
constraint); a request broken off and restarted keeps the later copy; a wh-cleft an aside
interrupts is still the request. Every sentence here is written for this file (none is a
corpus line), in several voices and with several objects; each is also checked with the
independent coverage checker (no content word lost).
"""

from __future__ import annotations

import pytest

from refguard.language import parse
from refguard.language.coverage import check

from lang_kit import prims, spans


def lossless(text: str) -> None:
    rep = check(text, parse(text, guard=False))
    assert rep.ok, f"{text!r}: {rep.describe()}"


def summary(text: str) -> list[tuple]:
    """(action, target category or ref, first anchor's relation and category) per primitive,
    with the pick + held place pair read as one put (as the benches read it)."""
    out: list[tuple] = []
    for p in prims(text, guard=False):
        t = p["target"]
        a = p["anchors"][0] if p["anchors"] else None
        row = (p["action"], t.get("category") or t.get("ref"),
               (a["relation"], a.get("category") or a.get("ref")) if a else None)
        if out and row[0] == "place" and row[1] == "held" and out[-1][0] == "pick" and out[-1][2] is None:
            out[-1] = ("place", out[-1][1], row[2])
            continue
        out.append(row)
    return out


# ------------------------------------------------------------------ asides: consumed

@pytest.mark.parametrize("text, want", [
    ("it has been such a long week, hand me the stapler please", [("pick", "stapler", None)]),
    ("honestly I'm exhausted today, um, just put the spoon in the drawer", [("place", "spoon", ("in", "drawer"))]),
    ("so, I was wondering, could you pass me the scissors", [("pick", "scissors", None)]),
    ("put the lid on the pot, don't ask me why", [("place", "lid", ("on", "pot"))]),
    ("okay, this is going to sound odd, but put the sock in the bowl", [("place", "sock", ("in", "bowl"))]),
    ("where were we, oh right, move the kettle onto the tray", [("place", "kettle", ("on", "tray"))]),
    ("pass me the ruler, nothing urgent", [("pick", "ruler", None)]),
    ("I'm so sorry, it's been a crazy morning, could you grab the remote", [("pick", "remote", None)]),
    ("sorry to interrupt, could you hand me the pliers", [("pick", "pliers", None)]),
    ("sorry to be a pain, but would you mind moving the vase onto the shelf", [("place", "vase", ("on", "shelf"))]),
    ("drop the keyring into the bowl, we were chatting earlier", [("place", "keyring", ("in", "bowl"))]),
    ("fetch me the corkscrew, what's the word, the corkscrew", [("pick", "corkscrew", None)]),
])
def test_an_aside_that_names_nothing_is_consumed(text, want):
    assert summary(text) == want
    assert not spans(parse(text, guard=False).to_json())
    lossless(text)


@pytest.mark.parametrize("text, side", [
    ("grab the jar on the right, I never remember which one is which", "rightmost"),
    ("take the cup on the left, I always get those backwards", "leftmost"),
])
def test_a_remark_of_the_speaker_keeps_the_side_said_before_it(text, side):
    p = prims(text, guard=False)
    assert len(p) == 1 and p[0]["action"] == "pick"
    assert [a["relation"] for a in p[0]["anchor_free"]] == [side] and not p[0]["unparsed"]
    lossless(text)


@pytest.mark.parametrize("text, attrs, af", [
    ("grab the bottle, it is the green one", {"color": "green"}, []),
    ("grab the mug, I think it's on the left", {}, ["leftmost"]),
    ("take the jug, it's the big one", {"size": "large"}, []),
])
def test_a_clause_that_names_an_attribute_or_a_side_is_no_aside(text, attrs, af):
    p = prims(text, guard=False)
    assert len(p) == 1
    assert p[0]["target"]["attributes"] == attrs
    assert [a["relation"] for a in p[0]["anchor_free"]] == af


@pytest.mark.parametrize("text, span", [
    ("put the cup on the tray, the one I was drinking from", "drinking from"),
    ("pass me the towel, I spilled tea on the rug", "spilled tea on the rug"),
])
def test_a_remark_that_names_an_object_or_describes_one_is_reported(text, span):
    p = parse(text).to_json()
    assert any(span in s for s in spans(p)), spans(p)


def test_a_condition_said_of_the_object_is_never_consumed():
    # "it's a bit cracked": a state of the object, not a remark on the request
    text = "hand me the saucer, it's a bit cracked"
    p = parse(text).to_json()
    assert p["primitives"] and any("cracked" in s for s in spans(p))


# ------------------------------------------------------------------ restarts: the later copy

@pytest.mark.parametrize("text, want", [
    ("can you, uh, can you hand me the tape", [("pick", "tape", None)]),
    ("put the fork, put the fork in the sink", [("place", "fork", ("in", "sink"))]),
    ("grab the book and set it, set it down on the shelf", [("place", "book", ("on", "shelf"))]),
    ("I need, I need the blue folder", [("pick", "folder", None)]),
    ("could you, could you please bring me the charger", [("pick", "charger", None)]),
    ("move the, the kettle onto the stove", [("place", "kettle", ("on", "stove"))]),
    ("would you, um, would you slide the coaster next to the lamp", [("place", "coaster", ("next_to", "lamp"))]),
    ("drop the coin, er, drop the coin in the jar", [("place", "coin", ("in", "jar"))]),
])
def test_a_restarted_request_keeps_the_later_copy(text, want):
    assert summary(text) == want
    assert not spans(parse(text, guard=False).to_json())
    lossless(text)


def test_a_restart_keeps_the_attributes_said_once():
    p = prims("I need, I need the blue folder", guard=False)
    assert p[0]["target"]["attributes"] == {"color": "blue"}
    lossless("I need, I need the blue folder")


def test_a_restated_phrase_is_no_restart():
    # an apposition repeats a noun phrase, not a request: its words stay words
    from refguard.language.parser import FILLER, default_parser
    toks = default_parser().tokens("put the mug on the plate, the plate by the window")
    assert [t.text for t in toks if t.kind == FILLER] == []


def test_a_word_search_settles_on_the_name():
    for text in ("bring me the ladle thing, yes, the ladle", "fetch me the corkscrew, what's the word, the corkscrew"):
        p = prims(text, guard=False)
        assert len(p) == 1 and p[0]["target"]["category"] in ("ladle", "corkscrew")
        lossless(text)


def test_a_restart_inside_a_coordinated_list_keeps_both_objects():
    text = "the pen and the, um, the pencil, both of those go in the cup"
    assert summary(text) == [("place", "pen", ("in", "cup")), ("place", "pencil", ("in", "cup"))]
    lossless(text)


# ------------------------------------------------------------------ clefts broken by an aside

@pytest.mark.parametrize("text, want", [
    ("so what I need, if that's okay, is the two mugs on the tray", [("place", "mug", ("on", "tray"))]),
    ("what I want, if you don't mind, is the stapler", [("pick", "stapler", None)]),
])
def test_a_cleft_interrupted_by_an_aside_is_the_request(text, want):
    assert summary(text) == want
    lossless(text)


# ------------------------------------------------------------------ copula destinations

@pytest.mark.parametrize("text, want", [
    ("the book goes on the shelf, and the pen goes in the cup",
     [("place", "book", ("on", "shelf")), ("place", "pen", ("in", "cup"))]),
    ("the mug belongs in the sink, and the plate belongs on the rack",
     [("place", "mug", ("in", "sink")), ("place", "plate", ("on", "rack"))]),
    ("the towel, that goes on the rack", [("place", "towel", ("on", "rack"))]),
    ("the vase, this goes on the shelf", [("place", "vase", ("on", "shelf"))]),
    ("the cup, that belongs in the sink", [("place", "cup", ("in", "sink"))]),
    ("and, um, the scarf, that just goes in the drawer, nothing fancy", [("place", "scarf", ("in", "drawer"))]),
])
def test_x_goes_in_y_is_a_put(text, want):
    assert summary(text) == want
    assert not spans(parse(text, guard=False).to_json())
    lossless(text)


@pytest.mark.parametrize("text, rel", [
    ("the pear goes in the bowl, and the lemon goes in there too", "in"),
    ("put the cup on the tray, then set the saucer on there as well", "on"),
    ("so, um, the plate goes on the rack, and then, uh, oh yeah the cup goes on there too", "on"),
    ("put the pear in the bowl, then put the lemon there too", "in"),
])
def test_there_with_too_after_a_put_is_the_same_destination(text, rel):
    p = prims(text, guard=False)
    last = p[-1]
    assert last["action"] == "place" and last["anchors"][0].get("ref") == "destination"
    assert last["anchors"][0]["relation"] == rel and not last["unparsed"]
    lossless(text)


def test_there_without_too_is_not_guessed():
    # no "too": "there" may point anywhere, so the place is reported, never executed on a guess
    p = parse("put the pear in the bowl, then put the lemon in there").to_json()
    last = p["primitives"][-1]
    assert not (last["action"] == "place" and last["anchors"] and last["anchors"][0].get("ref") == "destination")
    assert spans(p)


# ------------------------------------------------------------------ the thread found again, tags, held narration

@pytest.mark.parametrize("text, want", [
    ("hmm, where were we, right, the, uh, the blue jug, could you pass me that", [("pick", "jug", None)]),
    ("where was I, right, drop the sponge in the bucket", [("place", "sponge", ("in", "bucket"))]),
])
def test_right_after_an_aside_is_no_side(text, want):
    assert summary(text) == want
    p = prims(text, guard=False)
    assert all(not q["anchor_free"] for q in p)
    lossless(text)


def test_a_lone_right_is_still_a_side():
    p = prims("the cup, right", guard=False)
    assert [a["relation"] for a in p[0]["anchor_free"]] == ["rightmost"]


@pytest.mark.parametrize("text, rel, dest", [
    ("okay, so you've got the blue mug now, yeah? set it down on the tray", "on", "tray"),
    ("now you have the pear, so pop it into the bowl please", "in", "bowl"),
])
def test_telling_the_robot_what_it_holds_is_no_pick(text, rel, dest):
    # (PB3's _holding_statement; here with the tag question and the filler before it)
    p = prims(text, guard=False)
    assert len(p) == 1 and p[0]["action"] == "place" and p[0]["target"] == {"ref": "held"}
    assert (p[0]["anchors"][0]["relation"], p[0]["anchors"][0]["category"]) == (rel, dest)
    lossless(text)


@pytest.mark.parametrize("text", [
    "the jar that's, uh, not on the shelf, grab it",
    "the bowl which is, um, next to the kettle, hand it over",
])
def test_a_pause_after_a_relative_marker_is_inside_the_clause(text):
    p = prims(text, guard=False)
    assert len(p) == 1 and p[0]["anchors"] and not p[0]["unparsed"]
    lossless(text)


def test_a_pause_after_a_relative_marker_keeps_the_negation():
    p = prims("the jar that's, uh, not on the shelf, grab it", guard=False)
    assert p[0]["anchors"][0]["category"] == "shelf" and p[0]["anchors"][0].get("negated") is True


# ------------------------------------------------------------------ hesitant speakers

@pytest.mark.parametrize("text, want", [
    ("um, sorry, I'm not sure how this works, but could you maybe pick up the red cup?", [("pick", "cup", None)]),
    ("I've never done this before, so, uh, can you put the spoon in the bowl", [("place", "spoon", ("in", "bowl"))]),
    ("I hope this is right, put the apple in the basket", [("place", "apple", ("in", "basket"))]),
    ("I don't know if this makes sense, but could you hand me the stapler", [("pick", "stapler", None)]),
    ("this might be a silly question, but can you pick up the sponge", [("pick", "sponge", None)]),
    ("so the, um, the thing is, I need the ruler", [("pick", "ruler", None)]),
    ("I'll be honest, I have no idea what this is, but pass me the whisk", [("pick", "whisk", None)]),
])
def test_a_hesitant_speaker_s_hedges_are_consumed(text, want):
    assert summary(text) == want
    assert not spans(parse(text, guard=False).to_json())
    lossless(text)


def test_a_hedge_keeps_the_colour_of_the_request():
    p = prims("um, sorry, I'm not sure how this works, but could you maybe pick up the red cup?", guard=False)
    assert p[0]["target"]["attributes"] == {"color": "red"}


def test_a_phrase_said_whole_and_again_with_more_is_one_phrase():
    for text, noun in (("the jar, um, the jar on the right, grab it", "jar"),
                       ("the one, uh, the one on the right, hand it over", "object")):
        p = prims(text, guard=False)
        assert len(p) == 1 and p[0]["target"]["category"] == noun
        assert [a["relation"] for a in p[0]["anchor_free"]] == ["rightmost"]
        lossless(text)


# ------------------------------------------------------------------ request frames that ask for a put

@pytest.mark.parametrize("text, want", [
    ("what I'd like is the kettle on the stove", [("place", "kettle", ("on", "stove"))]),
    ("I'd like the lamp moved next to the vase", [("place", "lamp", ("next_to", "vase"))]),
    ("I need the plate put on the rack", [("place", "plate", ("on", "rack"))]),
    ("I want the cup placed in the sink", [("place", "cup", ("in", "sink"))]),
    ("what I need is the colander", [("pick", "colander", None)]),
])
def test_a_request_frame_with_a_destination_is_a_put(text, want):
    assert summary(text) == want
    assert not spans(parse(text, guard=False).to_json())
    lossless(text)


def test_a_participle_that_describes_stays_a_description():
    # no request verb before it: "the cup placed on the plate" tells which cup
    p = prims("grab the cup placed on the plate", guard=False)
    assert len(p) == 1 and p[0]["action"] == "pick" and p[0]["anchors"][0]["category"] == "plate"


# ------------------------------------------------------------------ more frames of hesitant and busy speakers

@pytest.mark.parametrize("text, want", [
    ("hmm, what else, oh, the napkin goes in the basket too", [("place", "napkin", ("in", "basket"))]),
    ("I was hoping you could put the spoon in the cup", [("place", "spoon", ("in", "cup"))]),
    ("we're wondering if you could pass the salt shaker", [("pick", "salt shaker", None)]),
    ("ok this is kinda hard to explain but the mug goes on the shelf", [("place", "mug", ("on", "shelf"))]),
    ("it's been a long day but grab the cup", [("pick", "cup", None)]),
    ("the kids made a mess, put the stapler in the box", [("place", "stapler", ("in", "box"))]),
    ("I'm in a hurry, hand me the wallet", [("pick", "wallet", None)]),
    ("okay, um, so, the cups, there's three of them, could you pass me the middle one", [("pick", "cup", None)]),
    ("you see those jars, grab the one on the right", [("pick", "jar", None)]),
])
def test_frames_of_busy_and_hesitant_speakers(text, want):
    assert summary(text) == want
    assert not spans(parse(text, guard=False).to_json())
    lossless(text)


def test_a_restarted_put_whose_copy_says_it_keeps_the_object():
    text = "put the lamp, um, put it next to the clock"
    p = prims(text, guard=False)
    assert summary(text) == [("place", "lamp", ("next_to", "clock"))] and not p[-1]["unparsed"]
    lossless(text)


def test_a_story_of_someone_else_naming_an_object_is_no_aside():
    # "my son broke the vase": it names an object, so it is not consumed as filler
    for text in ("my son broke the vase, hand me the broom", "hand me the broom, my son broke the vase"):
        p = parse(text).to_json()
        assert [q["target"].get("category") for q in p["primitives"]] == ["broom"]
        assert any("broke the vase" in s for s in spans(p)), spans(p)


def test_a_narrator_s_we_in_the_present_is_the_request():
    # a cook's or a teacher's "we" + a present verb asks for the action; only a past story is reported
    assert summary("and then we set the bowl on the mat") == [("place", "bowl", ("on", "mat"))]
    assert summary("okay, now we grab the whisk") == [("pick", "whisk", None)]

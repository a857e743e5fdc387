"""Grounding classes the session-6 heldout6 sweep showed (RL3, issue 9), each with new scenes
and sentences of its own (none from a corpus): an unsupported action asked for as a clause
of its own ("... and heat it up"), class nouns ("a fruit", "any utensil"), and the pick of a
put that is never its own destination ("pick up the red one and put it in the tray").
"""

from __future__ import annotations

import pytest

from refguard.evidence import WEAK_HEAD, LexiconMatcher, category_level
from refguard.grounding import ground, ground_program, program_queue, trailing_actions
from refguard.language import parse

from scene_kit import obj, scene

M = LexiconMatcher()


def _prims(result):
    assert result.error is None, result.error
    return result.primitives


def _one(result):
    prims = _prims(result)
    assert len(prims) == 1, prims
    return prims[0]


# ---- an unsupported action as a clause of its own: "<verb> it [particle]" --------------------

def _kitchen():
    return scene(obj("kt", "kettle", 0.40, 0.15, size=(0.15, 0.12, 0.2)),
                 obj("cd", "candle", 0.42, -0.2, size=(0.06, 0.06, 0.1)),
                 obj("hob", "stove", 0.68, 0.05, size=(0.35, 0.35, 0.06), graspable=False, receptacle=True),
                 obj("sh", "shelf", 0.65, -0.3, size=(0.3, 0.2, 0.02), graspable=False, receptacle=True))


@pytest.mark.parametrize("text", [
    "set the kettle on the stove and heat it up",
    "put the kettle onto the stove, then warm it for me",
    "could you put the kettle on the stove and boil it please",
    "place the candle on the shelf and light it",
    "pop the candle on the shelf and then light it up, thanks",
])
def test_a_trailing_verb_it_clause_does_not_block_the_put_before_it(text):
    r = ground(_kitchen(), text)
    prims = _prims(r)
    assert prims and all(p.decision == "execute" for p in prims), (text, prims)
    assert prims[-1].action == "place" and prims[-1].target in ("kt", "cd"), text
    assert len(r.notes) == 1 and r.notes[0].startswith("not done: '"), (text, r.notes)
    # the clause is no longer on any primitive the robot grounds
    prog = parse(text)
    spans = {(u.start, u.end) for u in trailing_actions(prog)}
    assert spans and not any((u.start, u.end) in spans for q in program_queue(prog) for u in q.unparsed)


@pytest.mark.parametrize("text", [
    "put the candle on the shelf and the light one",     # a modifier, no pronoun: a phrase, not a clause
    "put the kettle on the stove next to it",            # a relation word before 'it'
    "put the kettle on the stove and the candle by it",  # a preposition before 'it'
    "put the kettle on the stove and light the candle",  # '<word> the X' is no '<verb> it'
    "put the kettle on the stove upside down",
])
def test_what_is_not_a_verb_it_clause_still_blocks_or_parses(text):
    prog = parse(text)
    assert not trailing_actions(prog), text
    r = ground_program(_kitchen(), prog)
    assert not r.notes or not any(n.startswith("not done") for n in r.notes)


def test_a_verb_it_clause_before_the_put_is_not_trailing():
    """Only after the last pick / place: a clause the put may depend on blocks it."""
    prog = parse("heat it up and then put the kettle on the stove")
    assert not trailing_actions(prog)
    r = ground_program(_kitchen(), prog)
    assert not r.primitives or r.primitives[0].decision != "execute"


# ---- class nouns: "a fruit", "any vegetable", "a utensil", "the tool" ----------------------

@pytest.mark.parametrize("said, label", [("fruit", "pear"), ("fruits", "green apple"), ("fruit", "tangerine"),
                                         ("vegetable", "carrot"), ("veggies", "red bell pepper"),
                                         ("utensil", "ladle"), ("cutlery", "teaspoon"), ("silverware", "fork"),
                                         ("tool", "screwdriver"), ("tools", "pliers"), ("beverage", "juice box"),
                                         ("snacks", "granola bar"), ("gadget", "remote"), ("berries", "blueberry"),
                                         ("food", "kiwi"), ("office supplies", "pencil"), ("toy", "rubber duck")])
def test_a_class_noun_names_its_members_as_full_candidates(said, label):
    """A full candidate (score 1), at the weak-head level: beside a label that is the class
    noun itself it is a rival only by its doubt (next test)."""
    assert category_level(said, label) == WEAK_HEAD and M.category_score(said, label) == 1.0


def test_beside_a_label_that_is_the_class_noun_a_member_is_no_sure_rival():
    sc = scene(obj("f1", "fruit", 0.40, 0.2, size=(0.07, 0.07, 0.09)), obj("pr", "pear", 0.45, -0.1),
               obj("ct", "food container", 0.6, 0.2, size=(0.15, 0.15, 0.1), receptacle=True),
               obj("jr", "jar", 0.65, -0.15, size=(0.1, 0.1, 0.12), receptacle=True))
    c = _one(ground(sc, "grab the fruit"))
    assert c.decision == "execute" and c.referent == "f1"
    # a doubtful class-noun label: the member keeps mass, so it asks
    sc2 = scene(obj("f1", "fruit", 0.40, 0.2, size=(0.07, 0.07, 0.09), confidence=0.3), obj("pr", "pear", 0.45, -0.1),
                obj("jr", "jar", 0.65, -0.15, size=(0.1, 0.1, 0.12), receptacle=True),
                obj("ap", "apricot", 0.35, -0.3, size=(0.05, 0.05, 0.05)))
    c2 = _one(ground(sc2, "grab the fruit"))
    assert c2.decision != "execute"


@pytest.mark.parametrize("said, label", [("fruit", "apple juice"), ("fruit", "carrot"), ("vegetable", "pear"),
                                         ("tool", "toolbox"), ("utensil", "plate"), ("cutlery", "ladle"),
                                         ("drink", "cup"), ("candy", "cookie"), ("citrus", "apple"), ("fruit", "fruit")])
def test_a_class_noun_does_not_name_what_is_not_its_member(said, label):
    assert category_level(said, label) != WEAK_HEAD or M.category_score(said, label) < 1.0


def test_a_member_for_a_class_label_is_only_a_weak_head():
    """A detector that only says 'fruit': the phrase 'pear' fits it weakly (must be unique)."""
    assert category_level("pear", "fruit") == WEAK_HEAD and M.category_score("pear", "fruit") < 1.0


def _produce():
    return scene(obj("pr", "pear", 0.40, 0.2, size=(0.07, 0.07, 0.09)),
                 obj("kw", "kiwi", 0.45, -0.05, size=(0.05, 0.05, 0.05)),
                 obj("cr", "carrot", 0.40, -0.25),
                 obj("sp", "spatula", 0.55, 0.3, size=(0.25, 0.06, 0.02)),
                 obj("bw", "bowl", 0.65, -0.1, receptacle=True))


@pytest.mark.parametrize("text, want", [("hand me a fruit that is not the kiwi", "pr"),
                                        ("put the veggie in the bowl", "cr"),
                                        ("grab the fruit, not the pear", "kw"),
                                        ("pass me the vegetable", "cr"),
                                        ("fetch the utensil", "sp")])
def test_a_class_noun_grounds_to_its_one_member(text, want):
    c = _one(ground(_produce(), text))
    got = c.target if c.action == "place" else c.referent
    assert c.decision == "execute" and got == want, (text, c.decision, c.reason, got)


def test_a_class_noun_with_two_members_asks_between_them_only():
    c = _one(ground(_produce(), "pick up the fruit"))
    assert c.decision == "clarify" and {o.value for o in c.options} == {"pr", "kw"}, (c.reason, c.options)


def test_a_plural_class_noun_counts_its_members():
    prims = _prims(ground(_produce(), "put both fruits in the bowl"))
    assert [p.decision for p in prims] == ["execute"] * 4
    assert {prims[0].referent, prims[2].referent} == {"pr", "kw"} and prims[1].referent == prims[3].referent == "bw"
    c = _prims(ground(_produce(), "put the three fruits in the bowl"))[0]
    assert c.decision == "clarify"


# ---- a put's object is not its own destination ----------------------------------------------

def _colours():
    return scene(obj("ln", "lemon", 0.38, 0.18, attributes={"color": "yellow"}),
                 obj("ap", "apple", 0.40, -0.12, attributes={"color": "red"}),
                 obj("tr", "tray", 0.68, 0.0, size=(0.3, 0.2, 0.03), receptacle=True),  # colour unstated
                 obj("mt", "mat", 0.62, 0.32, size=(0.2, 0.2, 0.01), attributes={"color": "green"}, receptacle=True))


@pytest.mark.parametrize("text, want, dest", [
    ("pick up the yellow one and put it on the tray", "ln", "tr"),
    ("grab the red thing, then set it down on the tray", "ap", "tr"),
    ("take the yellow object and place it onto the tray please", "ln", "tr"),
])
def test_the_pick_of_a_put_is_not_its_own_destination(text, want, dest):
    prims = _prims(ground(_colours(), text))
    assert [p.decision for p in prims] == ["execute", "execute"], (text, prims)
    assert prims[0].referent == want and prims[1].referent == dest


def test_without_the_put_the_colourless_destination_stays_a_rival():
    """The same phrase alone: an object whose colour is unstated is unknown, not a mismatch."""
    c = _one(ground(_colours(), "pick up the yellow one"))
    assert c.decision == "clarify" and "tr" in {o.value for o in c.options}


def test_the_previous_destination_is_not_the_next_pick():
    """'... on the tray and the yellow one too': the second pick is not the tray."""
    sc = scene(obj("b1", "box", 0.38, 0.2, attributes={"color": "red"}, size=(0.1, 0.1, 0.08)),
               obj("b2", "box", 0.38, -0.15, attributes={"color": "yellow"}, size=(0.1, 0.1, 0.08)),
               obj("tr", "tray", 0.68, 0.0, size=(0.3, 0.2, 0.03), receptacle=True))
    from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program
    held = ObjectPhrase(ref="held")
    prog = Program("put the red box on the tray and the yellow one too", (
        PrimitiveQuery("pick", ObjectPhrase("box", (("color", "red"),)), constraints=("graspable",)),
        PrimitiveQuery("place", held, (AnchorPhrase(ObjectPhrase("tray"), "on"),), constraints=("support",)),
        PrimitiveQuery("pick", ObjectPhrase("object", (("color", "yellow"),)), constraints=("graspable",)),
        PrimitiveQuery("place", held, (AnchorPhrase(ObjectPhrase(ref="destination"), "on"),),
                       constraints=("support",))))
    prims = _prims(ground_program(sc, prog))
    assert [p.decision for p in prims] == ["execute"] * 4 and prims[2].referent == "b2" and prims[3].referent == "tr"


def test_two_fitting_destinations_rule_none_out():
    """'... in the basket' with two baskets: the yellow basket may be the one meant for the
    other, so it stays a rival of 'the yellow one' (asked, never guessed)."""
    sc = scene(obj("ln", "lemon", 0.38, 0.18, attributes={"color": "yellow"}),
               obj("k1", "basket", 0.62, -0.2, size=(0.2, 0.2, 0.1), attributes={"color": "yellow"}, receptacle=True),
               obj("k2", "basket", 0.68, 0.25, size=(0.2, 0.2, 0.1), attributes={"color": "brown"}, receptacle=True))
    prims = _prims(ground(sc, "lift the yellow one and drop it into the basket"))
    assert prims[0].decision == "clarify" and {"ln", "k1"} <= {o.value for o in prims[0].options}


# ---- shades: a hue said alone names every shade of it ----------------------------------------

@pytest.mark.parametrize("hue, shades", [("blue", ("light blue", "navy", "dark blue", "blue")),
                                         ("green", ("pale green", "dark green", "forest green")),
                                         ("red", ("bright red", "deep red", "crimson"))])
def test_a_hue_without_a_shade_fits_every_shade_of_it_alike(hue, shades):
    scores = {M.attribute_score("color", hue, s) for s in shades}
    assert scores == {1.0}, (hue, scores)


def test_a_shade_said_prefers_that_shade():
    assert M.attribute_score("color", "light blue", "light blue") > M.attribute_score("color", "light blue", "navy")
    assert M.attribute_score("color", "dark green", "green") < 1.0


def test_two_shades_of_the_named_hue_are_asked_about_never_guessed():
    """The program keeps the hue ('light blue' -> blue): neither shade is the better fit."""
    sc = scene(obj("k1", "kettle", 0.45, 0.18, attributes={"color": "navy"}),
               obj("k2", "kettle", 0.45, -0.18, attributes={"color": "sky blue"}),
               obj("k3", "kettle", 0.35, 0.0, attributes={"color": "white"}))
    for text in ("hand me the blue kettle", "grab the light blue kettle", "pass the dark blue kettle"):
        c = _one(ground(sc, text))
        assert c.decision == "clarify" and {o.value for o in c.options} == {"k1", "k2"}, (text, c.decision, c.options)
    c = _one(ground(sc, "grab the white kettle"))
    assert c.decision == "execute" and c.referent == "k3"


# ---- a misspelt name: the one label a letter or two away is offered, never taken ------------

def _workshop():
    return scene(obj("w1", "wrench", 0.40, 0.2, size=(0.2, 0.04, 0.02)),
                 obj("s1", "screwdriver", 0.42, -0.1, size=(0.18, 0.03, 0.03)),
                 obj("t1", "tape measure", 0.5, 0.3, size=(0.07, 0.07, 0.04)),
                 obj("k1", "kettle", 0.55, -0.3, size=(0.15, 0.12, 0.2)))


def _ask(sc, name: str):
    """Ground a pick of ``name`` as the parser left it (a typo the parser did not correct)."""
    from refguard.grounding import ground_primitive
    from scene_kit import pick
    return ground_primitive(sc, pick(name))


@pytest.mark.parametrize("name, want", [("wrensh", "w1"), ("scrwdriver", "s1"), ("screwdirver", "s1"),
                                        ("tape meausre", "t1"), ("ketle", "k1")])
def test_a_misspelt_name_is_asked_about_with_the_label_it_resembles(name, want):
    c = _ask(_workshop(), name)
    assert c.decision == "clarify" and c.reason == "missing-target", (name, c.decision, c.reason)
    assert [o.value for o in c.options] == [want] and "do you mean" in c.question


@pytest.mark.parametrize("name", ["wrist", "kite", "sledgehammer", "cat", "tape ruler"])
def test_a_word_no_label_resembles_is_not_offered_one(name):
    c = _ask(_workshop(), name)
    assert c.decision == "abort" and c.reason == "missing-target" and not c.options, (name, c.options)


def test_two_labels_equally_close_offer_neither():
    sc = scene(obj("m1", "mitten", 0.40, 0.2), obj("m2", "mitted", 0.40, -0.2))
    c = _ask(sc, "mittex")
    assert c.decision == "abort" and not c.options


def test_edit_distance_counts_a_transposition_once():
    from refguard.evidence import edit_distance
    assert edit_distance("recrod", "record") == 1 and edit_distance("plunger", "plungr") == 1
    assert edit_distance("kettle", "kettle") == 0 and edit_distance("abc", "xyzuvw", cap=3) == 3


# ---- a pick whose put cannot be done does not execute ----------------------------------------

def _desk():
    return scene(obj("sp", "spoon", 0.40, 0.2, size=(0.15, 0.03, 0.02)),
                 obj("p1", "plate", 0.65, 0.25, size=(0.22, 0.22, 0.02), receptacle=True),
                 obj("p2", "plate", 0.65, -0.25, size=(0.22, 0.22, 0.02), receptacle=True))


@pytest.mark.parametrize("text", ["pick up the spoon and put it in the drawer", "grab the spoon, then drop it into the sink",
                                  "lift the spoon and set it down on the cutting board"])
def test_a_pick_whose_destination_is_missing_aborts_before_moving(text):
    prims = _prims(ground(_desk(), text))
    assert len(prims) == 1 and prims[0].action == "pick" and prims[0].decision == "abort", (text, prims)
    assert prims[0].reason == "missing-anchor" and prims[0].referent is None and "not picked up" in prims[0].detail


def test_a_pick_whose_put_only_needs_an_answer_still_executes():
    """'which plate?' is asked after the pick, as before; nothing impossible was asked for."""
    prims = _prims(ground(_desk(), "pick up the spoon and put it on the plate"))
    assert [p.decision for p in prims] == ["execute", "clarify"] and prims[0].referent == "sp"


def test_the_look_ahead_follows_an_explicit_program_too():
    from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program
    held = ObjectPhrase(ref="held")
    for dest, want in [("plate", "execute"), ("bucket", "abort")]:
        prog = Program("x", (PrimitiveQuery("pick", ObjectPhrase("spoon"), constraints=("graspable",)),
                             PrimitiveQuery("place", held, (AnchorPhrase(ObjectPhrase(dest), "on"),), anchor_free=("leftmost",),
                                            frame_cue="robot", constraints=("support",))))
        prims = _prims(ground_program(_desk(), prog))
        assert prims[0].decision == want, (dest, prims[0])


# ---- a one-option question accepts "yeah, that one" -----------------------------------------

@pytest.mark.parametrize("reply", ["yeah, that one", "that's the one", "yup", "uh huh, thanks", "yes that is the one",
                                   "That one please."])
def test_a_pointer_or_yes_takes_the_single_option(reply):
    from refguard.clarify import apply_answer
    from refguard.grounding import ground_primitive
    from refguard.language.replies import parse_reply
    sc = _workshop()
    c = _ask(sc, "wrensh")
    assert len(c.options) == 1
    q = apply_answer(c, parse_reply(reply, n_options=1), sc)
    c2 = ground_primitive(sc, q)
    assert c2.decision == "execute" and c2.referent == "w1", (reply, c2.decision, c2.reason)


@pytest.mark.parametrize("reply", ["yes but the other one", "the other one", "sure thing maybe"])
def test_a_reply_that_is_no_plain_yes_takes_nothing(reply):
    from refguard.clarify import Rejected, Unclear, apply_answer
    from refguard.language.replies import parse_reply
    sc = _workshop()
    c = _ask(sc, "wrensh")
    try:
        q = apply_answer(c, parse_reply(reply, n_options=1), sc)
    except (Unclear, Rejected):
        return
    assert q.restrict_referents != frozenset({"w1"}), reply


# ---- containers people name; a listed receptacle's synonym is a receptacle --------------------

@pytest.mark.parametrize("label", ["ramekin", "soup tureen", "carafe", "picnic hamper", "rucksack", "lunch box",
                                   "cool box", "casserole dish", "saucer", "serving platter", "blue saucer"])
def test_containers_and_plate_synonyms_receive_objects_by_default(label):
    from refguard.scene import default_receptacle
    assert default_receptacle(label), label


@pytest.mark.parametrize("label", ["table", "shelf", "apple", "hammer", "coaster"])
def test_other_labels_stay_no_receptacle_unless_the_scene_says(label):
    from refguard.scene import default_receptacle
    assert not default_receptacle(label)


@pytest.mark.parametrize("text, dest", [("put the olive in the ramekin", "rk"), ("drop the olive into the tureen", "tu"),
                                        ("set the olive on the saucer", "sc")])
def test_a_put_into_a_named_container_executes(text, dest):
    sc = scene(obj("ol", "olive", 0.40, 0.2, size=(0.02, 0.02, 0.02)),
               obj("rk", "ramekin", 0.62, 0.25, size=(0.08, 0.08, 0.04)),
               obj("tu", "tureen", 0.65, -0.05, size=(0.25, 0.2, 0.15)),
               obj("sc", "saucer", 0.5, -0.3, size=(0.14, 0.14, 0.015)))
    prims = _prims(ground(sc, text))
    assert all(p.decision == "execute" for p in prims) and prims[-1].referent == dest, (text, prims)


# ---- names whose first word the parser would read as a shade, rank, position or state ----------

@pytest.mark.parametrize("text, name", [("hand me the light bulb", "light bulb"), ("grab the first aid kit", "first aid kit"),
                                        ("pass the back scratcher", "back scratcher"),
                                        ("put the flash drive in the drawer", "flash drive"),
                                        ("fetch the soft box", "soft box"), ("grab the dry bag", "dry bag")])
def test_a_lexicon_name_keeps_its_first_word(text, name):
    p = parse(text)
    q = p.primitives[0]
    assert q.target.category == name and not q.anchor_free and not q.target.attributes and not p.unparsed, (text, q)


def test_a_lexicon_name_grounds_beside_its_head_alone():
    sc = scene(obj("lb", "light bulb", 0.40, 0.2, size=(0.06, 0.06, 0.11)), obj("b2", "bulb", 0.42, -0.15),
               obj("k1", "first aid kit", 0.5, 0.3, size=(0.2, 0.12, 0.07)), obj("k2", "kit", 0.55, -0.3))
    for text, want in [("grab the light bulb", "lb"), ("hand me the first aid kit", "k1")]:
        c = _one(ground(sc, text))
        assert c.decision == "execute" and c.referent == want, (text, c.decision, c.reason, c.referent)


# ---- a place whose target is the held object places it: no pick of what is in the gripper -----

def test_a_place_of_the_held_object_asks_for_no_pick():
    from refguard.bench.ground_bench import contract_steps
    from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program
    sc = scene(obj("pr", "pear", 0.40, 0.2), obj("p2", "pear", 0.40, -0.2),
               obj("pl", "plate", 0.65, -0.2, size=(0.22, 0.22, 0.02), receptacle=True), held="pr")
    prog = Program("the pear you hold goes on the plate",
                   (PrimitiveQuery("place", ObjectPhrase("pear"), (AnchorPhrase(ObjectPhrase("plate"), "on"),),
                                   constraints=("support",)),))
    prims = _prims(ground_program(sc, prog))
    assert prims[0].decision == "execute" and prims[0].target == "pr" and prims[0].query.target.is_held_ref
    assert [s[0] for s in contract_steps(prims)] == ["place"]  # the judge sees no extra pick
    # a phrase the held object does not fit is refused, never swapped for another object
    prog2 = Program("x", (PrimitiveQuery("place", ObjectPhrase("lemon"), (AnchorPhrase(ObjectPhrase("plate"), "on"),),
                                         constraints=("support",)),))
    c = _prims(ground_program(sc, prog2))[0]
    assert c.decision == "abort" and c.target is None

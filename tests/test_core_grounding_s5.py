"""Grounding classes the session-5 heldout3 / heldout2 sweep showed (RL, issue 9), each with
new scenes and sentences of its own (none from a corpus): lexicon subtypes that are kinds of
a category rather than other names for it, ...
"""

from __future__ import annotations

import pytest

from refguard.evidence import GENERAL, WEAK_HEAD, LexiconMatcher, category_level
from refguard.grounding import ground

from scene_kit import obj, scene

M = LexiconMatcher()


def _prims(result):
    assert result.error is None, result.error
    return result.primitives


def _one(result):
    prims = _prims(result)
    assert len(prims) == 1, prims
    return prims[0]


# ---- subtypes: a kind of a category is not another name for it ------------------------------

@pytest.mark.parametrize("said, label", [("coffee mug", "tea mug"), ("tea mugs", "coffee mug"),
                                         ("paper bag", "plastic bag"), ("serving tray", "baking tray"),
                                         ("utensil caddy", "desk caddy")])
def test_sibling_subtypes_do_not_match(said, label):
    assert M.category_score(said, label) == 0.0 and category_level(said, label) is None


def test_a_subtype_and_its_category_match_by_specificity():
    assert category_level("mug", "coffee mug") == GENERAL and M.category_score("mugs", "tea mug") == 1.0
    assert category_level("coffee mug", "mug") == WEAK_HEAD and M.category_score("coffee mug", "mug") == 1.0
    # another (non-subtype) name of the category counts as the category: a baking sheet is a tray
    assert category_level("tray", "baking tray") == GENERAL and category_level("baking tray", "baking sheet") == WEAK_HEAD
    # look-alikes and confusions of the category carry over to its subtypes
    assert M.category_match("cup", "tea mug").level == "look-alike" and M.confusable("cup", "coffee mug")


def test_the_named_subtype_is_chosen_beside_its_sibling_and_missing_it_asks():
    sc = scene(obj("m1", "tea mug", 0.45, 0.2), obj("m2", "coffee mug", 0.45, -0.2), obj("s1", "saucer", 0.6, 0.0))
    c = _one(ground(sc, "hand me the tea mug"))
    assert c.decision == "execute" and c.referent == "m1"
    # "the mug" names both kinds: a question between them, never a pick of either
    c = _one(ground(sc, "grab the mug"))
    assert c.decision == "clarify" and {o.value for o in c.options} == {"m1", "m2"}
    # the sibling is no stand-in for the kind that is not on the table
    lone = scene(obj("m2", "coffee mug", 0.45, -0.2), obj("s1", "saucer", 0.6, 0.0))
    c = _one(ground(lone, "hand me the tea mug"))
    assert c.decision != "execute"
    # a plain "mug" label does not say which kind: the only mug is the coffee mug asked for
    plain = scene(obj("m3", "mug", 0.45, 0.1), obj("s1", "saucer", 0.6, 0.0))
    c = _one(ground(plain, "pick up the coffee mug"))
    assert c.decision == "execute" and c.referent == "m3"
    # beside a label naming the kind, a sure plain "mug" is no rival; a doubtful one is
    both = scene(obj("m3", "mug", 0.45, 0.1), obj("m2", "coffee mug", 0.45, -0.2), obj("s1", "saucer", 0.6, 0.0))
    c = _one(ground(both, "pick up the coffee mug"))
    assert c.decision == "execute" and c.referent == "m2"
    doubt = scene(obj("m3", "mug", 0.45, 0.1, confidence=0.3), obj("m2", "coffee mug", 0.45, -0.2),
                  obj("s1", "saucer", 0.6, 0.0))
    assert _one(ground(doubt, "pick up the coffee mug")).decision != "execute"


# ---- containers by the lexicon's kind: the receptacle default and new container words -------

@pytest.mark.parametrize("label", ["tin", "cookie tin", "vase", "glass vase", "jug", "pitcher", "canister", "tote",
                                   "toolbox", "planter", "vial", "drawer", "kitchen sink", "sack", "pouch", "tub"])
def test_a_lexicon_container_label_is_a_receptacle_by_default(label):
    from refguard.scene import default_receptacle
    assert default_receptacle(label)


@pytest.mark.parametrize("label", ["can", "soda can", "pedestal", "apple", "screwdriver", "bead"])
def test_other_labels_are_no_receptacle_by_default(label):
    from refguard.scene import default_receptacle
    assert not default_receptacle(label)


def test_a_place_into_a_container_the_old_list_lacked_executes():
    sc = scene(obj("bead_1", "bead", 0.40, 0.05, size=(0.02, 0.02, 0.02)),
               obj("tin_1", "tin", 0.62, 0.18, attributes={"color": "green"}),
               obj("tin_2", "tin", 0.62, -0.18, attributes={"color": "silver"}),
               obj("vase_1", "vase", 0.30, -0.30, size=(0.10, 0.10, 0.22)))
    for text, dest in [("drop the bead into the silver tin", "tin_2"), ("put the bead in the vase", "vase_1")]:
        prims = _prims(ground(sc, text))
        assert all(p.decision == "execute" for p in prims) and prims[-1].referent == dest, text
    # a tin is no can any more: "the can" finds only look-alikes and asks
    c = _prims(ground(sc, "grab the can"))[0]
    assert c.decision == "clarify"


# ---- a superlative ranks over the candidates its qualifiers leave -----------------------------

def _basket_scene():
    # a basket with two apples in it; a third, bigger apple on the table beside it
    return scene(obj("basket_1", "basket", 0.55, 0.15, size=(0.30, 0.24, 0.10)),
                 obj("apple_1", "apple", 0.50, 0.10, z=0.045, size=(0.07, 0.07, 0.07)),
                 obj("apple_2", "apple", 0.60, 0.20, z=0.05, size=(0.09, 0.09, 0.08)),
                 obj("apple_3", "apple", 0.40, -0.25, size=(0.16, 0.16, 0.15)),
                 obj("shelf_1", "shelf", 0.55, -0.30, size=(0.20, 0.30, 0.15), graspable=False),
                 obj("jar_1", "jar", 0.52, -0.25, z=0.19, size=(0.06, 0.06, 0.08)),
                 obj("jar_2", "jar", 0.58, -0.36, z=0.20, size=(0.08, 0.08, 0.10)),
                 obj("jar_3", "jar", 0.30, 0.30, size=(0.03, 0.03, 0.04)))


@pytest.mark.parametrize("text, want", [("grab the biggest apple in the basket", "apple_2"),
                                        ("take the smallest apple in the basket", "apple_1"),
                                        ("pick up the biggest apple", "apple_3"),
                                        ("hand me the smallest jar on the shelf", "jar_1"),
                                        ("get the largest jar on the shelf", "jar_2"),
                                        ("get the smallest jar", "jar_3")])
def test_a_superlative_ranks_among_the_objects_its_relation_leaves(text, want):
    c = _one(ground(_basket_scene(), text))
    assert c.decision == "execute" and c.referent == want, (text, c.decision, c.reason, c.referent)


def test_a_rank_beyond_the_qualified_objects_does_not_execute():
    sc = _basket_scene()
    # two apples are in the basket: a third one in it is not there to take
    assert _one(ground(sc, "take the third biggest apple in the basket")).decision != "execute"
    # with one apple in the basket, its "second smallest" is nothing to act on
    one_in = scene(obj("basket_1", "basket", 0.55, 0.15, size=(0.30, 0.24, 0.10)),
                   obj("apple_1", "apple", 0.50, 0.10, z=0.045, size=(0.07, 0.07, 0.07)),
                   obj("apple_3", "apple", 0.40, -0.25, size=(0.12, 0.12, 0.11)))
    assert _one(ground(one_in, "take the second smallest apple in the basket")).decision != "execute"


# ---- free-text labels: "X of Y", contents / brand words, materials, the words as detected -----

def _kitchen_drawer():
    return scene(obj("b1", "jar of pickles", 0.45, 0.22, size=(0.08, 0.08, 0.12)),
                 obj("b2", "mustard jar", 0.45, 0.02, size=(0.07, 0.07, 0.10)),
                 obj("r1", "roll of twine", 0.40, -0.18, size=(0.06, 0.06, 0.05)),
                 obj("k1", "lipton tea box", 0.62, -0.05, size=(0.14, 0.07, 0.07)),
                 obj("p1", "porcelain vase", 0.65, 0.25, size=(0.10, 0.10, 0.20)),
                 obj("p2", "steel vase", 0.65, -0.30, size=(0.10, 0.10, 0.20)))


def test_an_x_of_y_label_is_an_x_and_fits_its_contents_too():
    sc = _kitchen_drawer()
    # "the jar" fits the jar of pickles as much as the mustard jar: a question, never one of them
    c = _one(ground(sc, "grab the jar"))
    assert c.decision == "clarify" and {o.value for o in c.options} == {"b1", "b2"}
    assert M.category_match("pickle jar", "jar of pickles").level == "exact"
    assert _one(ground(sc, "grab the pickle jar")).referent == "b1"
    assert _one(ground(sc, "hand me the twine")).referent == "r1"
    assert _one(ground(sc, "hand me the roll")).referent == "r1"


def test_a_phrase_naming_only_a_labels_modifiers_is_offered_never_taken():
    sc = _kitchen_drawer()
    c = _one(ground(sc, "pass me the lipton"))  # a brand: the tea box is asked about
    assert c.decision == "clarify" and c.reason == "missing-target" and [o.value for o in c.options] == ["k1"]
    assert "lipton tea box" in c.question
    c = _one(ground(sc, "pick up the mustard"))  # the contents of the mustard jar
    assert c.decision == "clarify" and [o.value for o in c.options] == ["b2"]
    # beside an object the phrase names itself, the modifier reading is no rival
    with_mustard = scene(obj("b2", "mustard jar", 0.45, 0.02, size=(0.07, 0.07, 0.10)),
                         obj("m1", "mustard", 0.50, -0.25, size=(0.05, 0.05, 0.15)))
    c = _one(ground(with_mustard, "pick up the mustard"))
    assert c.decision == "execute" and c.referent == "m1"


def test_a_material_word_of_the_label_is_its_material():
    sc = _kitchen_drawer()
    assert M.label_material("porcelain vase") == "ceramic" and M.label_material("vase") is None
    for text, want in [("grab the ceramic vase", "p1"), ("grab the metal vase", "p2"), ("grab the steel vase", "p2")]:
        c = _one(ground(sc, text))
        assert c.decision == "execute" and c.referent == want, text
    c = _one(ground(sc, "grab the glass vase"))  # neither is glass: nothing is taken
    assert c.decision != "execute"


def test_a_compound_nothing_fits_offers_the_nearest_object_by_its_head():
    sc = scene(obj("c1", "matchbox car", 0.45, 0.1, size=(0.07, 0.03, 0.02)), obj("d1", "doll", 0.5, -0.2))
    c = _one(ground(sc, "pick up the race car"))
    assert c.decision == "clarify" and c.reason == "missing-target" and [o.value for o in c.options] == ["c1"]
    assert "the matchbox car" in c.question  # the label as the detector wrote it


def test_the_question_names_labels_as_written_not_normalised():
    sc = scene(obj("g1", "hot wheels truck", 0.45, 0.2, size=(0.08, 0.04, 0.03)),
               obj("g2", "tonka truck", 0.45, -0.2, size=(0.08, 0.04, 0.03)))
    c = _one(ground(sc, "hand me the truck"))
    assert c.decision == "clarify" and "hot wheels truck" in c.question and "hot wheel " not in c.question


def test_a_holder_is_a_container():
    sc = scene(obj("pen_1", "pen", 0.40, 0.1, size=(0.14, 0.01, 0.01)),
               obj("h1", "pencil holder", 0.6, -0.1, size=(0.08, 0.08, 0.10)))
    prims = _prims(ground(sc, "put the pen in the pencil holder"))
    assert all(p.decision == "execute" for p in prims) and prims[-1].referent == "h1"


# ---- one gripper: a plural pick with no place; trailing unsupported actions ----------------------

def test_a_plural_pick_without_a_place_picks_one_and_refuses_the_next():
    from refguard.grounding import ground_program
    from refguard.language import parse
    sc = scene(obj("k1", "key", 0.45, 0.15, size=(0.06, 0.02, 0.01)), obj("k2", "key", 0.45, -0.15, size=(0.06, 0.02, 0.01)),
               obj("t1", "tray", 0.65, 0.0, size=(0.3, 0.2, 0.02)))
    for text in ("grab both keys", "pick up all the keys"):
        prims = _prims(ground_program(sc, parse(text)))
        assert [p.decision for p in prims] == ["execute", "abort"] and prims[1].reason == "infeasible", text
        assert prims[0].referent in ("k1", "k2") and "holds" in prims[1].detail
    # with a place after it, every member is moved
    prims = _prims(ground(sc, "pick up both keys and put them on the tray"))
    assert [p.decision for p in prims] == ["execute"] * 4 and {prims[0].referent, prims[2].referent} == {"k1", "k2"}


def test_a_trailing_unsupported_action_does_not_block_the_put_before_it():
    from refguard.grounding import trailing_actions
    from refguard.language import parse
    sc = scene(obj("j1", "jar", 0.45, 0.15), obj("s1", "shelf", 0.65, -0.1, size=(0.25, 0.5, 0.02), graspable=False),
               obj("w1", "window", 0.8, 0.3, graspable=False))
    for text in ("put the jar on the shelf and close the window", "put the jar on the shelf, then wipe the window please."):
        r = ground(sc, text)
        prims = _prims(r)
        assert all(p.decision == "execute" for p in prims) and prims[-1].referent == "s1", text
        assert len(r.notes) == 1 and r.notes[0].startswith("not done: '") and len(trailing_actions(parse(text))) == 1
    # an unsupported word inside the put, or a trailing clause that is no action, still blocks
    for text in ("put the jar on the shelf upside down", "put the jar on the shelf and the window"):
        c = _prims(ground(sc, text))[0]
        assert c.decision != "execute", text
    # the action first: the put depends on it (the parser refuses it)
    assert ground(sc, "open the window and put the jar on the shelf").primitives == ()


# ---- closed compounds; size words no object states -------------------------------------------

def test_a_closed_compound_is_offered_for_its_last_word_never_taken():
    sc = scene(obj("w1", "stopwatch", 0.45, 0.1, size=(0.05, 0.05, 0.02)), obj("p1", "pineapple", 0.5, -0.2))
    for text, want in [("hand me the watch", "w1"), ("grab the apple", "p1")]:
        c = _one(ground(sc, text))
        assert c.decision == "clarify" and c.reason == "missing-target" and [o.value for o in c.options] == [want]
    # beside the object the word names, the compound is no rival
    sc2 = scene(obj("w1", "stopwatch", 0.45, 0.1, size=(0.05, 0.05, 0.02)), obj("w2", "watch", 0.5, -0.2))
    c = _one(ground(sc2, "hand me the watch"))
    assert c.decision == "execute" and c.referent == "w2"


def _torches(a=0.14, b=0.22):
    return scene(obj("t1", "torch", 0.40, 0.15, size=(a, 0.045, 0.045)), obj("t2", "torch", 0.40, -0.15, size=(b, 0.045, 0.045)),
                 obj("bx", "crate", 0.65, 0.0, size=(0.35, 0.30, 0.20)))


@pytest.mark.parametrize("text, want", [("grab the small torch", "t1"), ("grab the tiny torch", "t1"),
                                        ("grab the big torch", "t2"), ("put the large torch in the crate", "t2")])
def test_a_size_word_no_object_states_reads_relative_to_the_candidates(text, want):
    prims = _prims(ground(_torches(), text))
    assert prims[0].decision == "execute" and (prims[0].target if prims[0].action == "place" else prims[0].referent) == want


def test_a_size_word_between_two_alike_objects_or_against_a_stated_size_is_no_guess():
    assert _one(ground(_torches(0.20, 0.20), "grab the small torch")).decision != "execute"
    # a stated size is matched as an attribute: the box sizes do not override it
    stated = scene(obj("t1", "torch", 0.40, 0.15, size=(0.14, 0.04, 0.04), attributes={"size": "large"}),
                   obj("t2", "torch", 0.40, -0.15, size=(0.22, 0.05, 0.05), attributes={"size": "small"}))
    c = _one(ground(stated, "grab the small torch"))
    assert c.decision == "execute" and c.referent == "t2"


def test_an_unparsed_word_found_in_a_label_puts_that_candidate_first_in_the_question():
    sc = scene(obj("l1", "rye loaf", 0.40, 0.2, size=(0.2, 0.1, 0.08)), obj("l2", "baguette", 0.40, 0.0, size=(0.4, 0.06, 0.06)),
               obj("l3", "sourdough loaf", 0.45, -0.25, size=(0.2, 0.12, 0.09)), obj("l4", "bagel", 0.6, 0.1))
    c = _one(ground(sc, "grab the sourdough one"))
    assert c.decision == "clarify" and c.reason == "unparsed-words"  # the word is not understood: never taken
    assert c.options[0].value == "l3" and c.question.split(":", 1)[1].lstrip().startswith("the sourdough loaf")


def test_a_compound_label_whose_head_is_a_look_alike_is_a_stand_in():
    sc = scene(obj("m1", "enamel mug", 0.45, 0.1, size=(0.09, 0.09, 0.09)), obj("p1", "plate", 0.6, -0.2, size=(0.22, 0.22, 0.02)))
    c = _one(ground(sc, "grab the cup"))  # cup ~ mug: asked about, as for a plain "mug" label
    assert c.decision == "clarify" and c.reason == "missing-target" and [o.value for o in c.options] == ["m1"]
    both = scene(obj("m1", "enamel mug", 0.45, 0.1, size=(0.09, 0.09, 0.09)), obj("c1", "cup", 0.45, -0.2))
    c = _one(ground(both, "grab the cup"))
    assert c.decision == "execute" and c.referent == "c1"
    assert M.category_match("bbq sauce", "tomato sauce").level is None  # same head, both modified: still none


def test_a_pad_is_a_support_so_to_the_pad_is_on_it():
    from refguard.language import parse
    p = parse("move the phone to the pad")
    assert [a.relation for a in p.primitives[-1].anchors] == ["on"]
    sc = scene(obj("ph1", "phone", 0.40, 0.1, size=(0.15, 0.07, 0.01)), obj("pad1", "charging pad", 0.6, -0.15, size=(0.2, 0.2, 0.01)))
    prims = _prims(ground(sc, "move the phone to the pad"))
    assert all(c.decision == "execute" for c in prims) and prims[-1].referent == "pad1"


# ---- a colour word inside the phrase's own name ("the X of <flower>") ----------------------

def test_a_label_with_the_phrases_colour_word_beats_a_plain_label_of_unknown_colour():
    from refguard.language.query import ObjectPhrase
    from refguard.evidence import object_evidence
    from refguard.scene import parse_scene
    import numpy as np
    # "the crate of lavender" names a "lavender crate": the parser keeps the flower in the name
    sc = scene(obj("c1", "crate", 0.45, 0.2, size=(0.2, 0.15, 0.12)),
               obj("c2", "lavender crate", 0.45, -0.2, size=(0.2, 0.15, 0.12)))
    c = _one(ground(sc, "fetch the crate of lavender"))
    assert c.decision == "execute" and c.referent == "c2"
    ev = object_evidence(sc.objects, ObjectPhrase(category="lavender crate"), matcher=M)
    assert np.isfinite(ev[1]) and not np.isfinite(ev[0])
    # a plain crate that states another colour is no candidate; one stating the colour is
    purple = scene(obj("c1", "crate", 0.45, 0.2, size=(0.2, 0.15, 0.12), attributes={"color": "purple"}),
                   obj("c2", "lavender crate", 0.45, -0.2, size=(0.2, 0.15, 0.12)))
    ev = object_evidence(purple.objects, ObjectPhrase(category="lavender crate"), matcher=M)
    assert np.isfinite(ev).all()
    # a doubtful plain label stays a rival (its doubt), so no confident pick of either
    doubt = parse_scene({"schema": "refguard.scene/v1", "objects": [
        dict(obj("c1", "crate", 0.45, 0.2, size=(0.2, 0.15, 0.12)), confidence=0.3),
        dict(obj("c2", "lavender crate", 0.45, -0.2, size=(0.2, 0.15, 0.12)), confidence=0.9),
        dict(obj("b1", "bowl", 0.6, 0.0), confidence=0.9)], "held": None})
    ev = object_evidence(doubt.objects, ObjectPhrase(category="lavender crate"), matcher=M)
    assert np.isfinite(ev[0]) and ev[0] < ev[1]
    # a label naming it as "X of Y" is the one named too
    of_form = scene(obj("c1", "crate", 0.45, 0.2, size=(0.2, 0.15, 0.12)),
                    obj("c2", "crate of lavender", 0.45, -0.2, size=(0.2, 0.15, 0.12)))
    c = _one(ground(of_form, "fetch the crate of lavender"))
    assert c.decision == "execute" and c.referent == "c2"
    # with no label naming the flower, the plain crate is still the crate asked for
    lone = scene(obj("c1", "crate", 0.45, 0.2, size=(0.2, 0.15, 0.12)), obj("b1", "bowl", 0.6, 0.0))
    c = _one(ground(lone, "fetch the crate of lavender"))
    assert c.decision == "execute" and c.referent == "c1"


def test_floral_foam_is_a_lexicon_category_not_a_material():
    from refguard.language import parse
    prog = parse("drop the flower foam into the pail")
    assert prog.error is None and prog.primitives[0].target.category == "flower foam"
    sc = scene(obj("f1", "floral foam", 0.45, 0.2, size=(0.08, 0.05, 0.05)),
               obj("s1", "sponge", 0.45, -0.1, size=(0.08, 0.05, 0.03)),
               obj("p1", "pail", 0.6, 0.1, size=(0.25, 0.25, 0.25)))
    prims = _prims(ground(sc, "drop the flower foam into the pail"))
    assert [(p.action, p.decision, p.target, p.referent) for p in prims] == [("place", "execute", "f1", "p1")]


def test_a_drinking_straw_is_an_object_and_a_straw_basket_still_wicker():
    from refguard.language import parse
    assert parse("hand over the straw").primitives[0].target.category == "straw"
    basket = parse("lift the straw basket").primitives[0].target
    assert basket.category == "basket" and basket.attr("material") == "wicker"
    sc = scene(obj("s1", "drinking straw", 0.45, 0.2, size=(0.2, 0.01, 0.01)),
               obj("g1", "glass", 0.5, -0.1, size=(0.07, 0.07, 0.12)))
    c = _one(ground(sc, "hand over the straw"))
    assert c.decision == "execute" and c.referent == "s1"

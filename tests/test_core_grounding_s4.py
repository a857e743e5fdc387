"""Grounding classes the session-4 heldout sweep showed (RL, issue 9), each with new scenes and
sentences of its own: "other" with nothing to contrast, a less specific label beside an exact
one, near pairs the detector does not confuse, the receptacle default of multi-word labels,
contrastive negation of a graded relation, and questions that tell same-named candidates apart.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from refguard.clarify import apply_answer
from refguard.contract import OTHER_UNCONTRASTED
from refguard.evidence import LexiconMatcher, object_evidence
from refguard.grounding import GroundingConfig, GroundingContext, ground, ground_primitive
from refguard.hypotheses import contrast
from refguard.language.query import AnchorPhrase, ObjectPhrase, OptionAnswer, Span
from refguard.scene import default_receptacle

from scene_kit import obj, pick, scene

TRAY = (0.30, 0.22, 0.02)


def _only(result):
    assert result.error is None, result.error
    return result.primitives


# ---- "the other X" with nothing to contrast ---------------------------------------------

def test_other_without_an_earlier_referent_clarifies_and_names_the_candidates():
    sc = scene(obj("spoon_1", "spoon", 0.45, 0.18), obj("spoon_2", "spoon", 0.45, -0.18), obj("napkin_1", "napkin", 0.6, 0))
    q = replace(pick("spoon"), target=ObjectPhrase("spoon", other=True))
    c = ground_primitive(sc, q)
    assert c.decision == "clarify" and c.reason == "target-ambiguous" and OTHER_UNCONTRASTED in c.detail
    assert c.question.startswith("'The other spoon': other than which one?")
    assert {o.value for o in c.options} == {"spoon_1", "spoon_2"}
    # the answer settles the phrase: the refined query executes on the chosen spoon
    k = [o.value for o in c.options].index("spoon_2")
    refined = apply_answer(c, OptionAnswer(k), sc)
    assert not refined.target.other
    c2 = ground_primitive(sc, refined)
    assert c2.decision == "execute" and c2.referent == "spoon_2"


def test_other_with_a_single_candidate_still_asks():
    sc = scene(obj("jar_1", "jar", 0.45, 0.1), obj("box_1", "box", 0.45, -0.2))
    c = ground_primitive(sc, replace(pick("jar"), target=ObjectPhrase("jar", other=True)))
    assert c.decision == "clarify" and [o.value for o in c.options] == ["jar_1"]


def test_other_after_an_earlier_referent_or_a_rejection_or_beside_the_held_one_executes():
    sc = scene(obj("spoon_1", "spoon", 0.45, 0.18, attributes={"color": "blue"}),
               obj("spoon_2", "spoon", 0.45, -0.18, attributes={"color": "silver"}), obj("cup_1", "cup", 0.6, 0.25), obj("napkin_1", "napkin", 0.62, -0.25, size=(0.16, 0.16, 0.01)))
    q = replace(pick("spoon"), target=ObjectPhrase("spoon", other=True))
    for ctx in (GroundingContext(referents=("spoon_1",)), GroundingContext(rejected=frozenset({"spoon_1"}))):
        c = ground_primitive(sc, q, context=ctx)
        assert c.decision == "execute" and c.referent == "spoon_2"
    # through a whole program: the second "other" contrasts with the first primitive's spoon
    prims = _only(ground(sc, "put the blue spoon in the cup and the other spoon on the napkin"))
    assert [p.decision for p in prims] == ["execute", "execute"] and prims[1].target == "spoon_2"
    # an anchor "the other fork" while a fork is held: the held fork is the contrast
    held = scene(obj("fork_1", "fork", 0.3, 0.0, z=0.3), obj("fork_2", "fork", 0.5, 0.2), obj("fork_3", "fork", 0.5, -0.2),
                 held="fork_1")
    q = replace(pick("fork"), action="place", target=ObjectPhrase(ref="held"), constraints=("placeable",),
                anchors=(AnchorPhrase(ObjectPhrase("fork", other=True), "next_to"),))
    c = ground_primitive(held, q)
    assert OTHER_UNCONTRASTED not in c.detail


def test_other_is_not_checked_by_the_strategy_without_a_defer_interface():
    sc = scene(obj("spoon_1", "spoon", 0.45, 0.18), obj("spoon_2", "spoon", 0.45, -0.18))
    c = ground_primitive(sc, replace(pick("spoon"), target=ObjectPhrase("spoon", other=True)),
                         config=GroundingConfig(strategy="early-commit"))
    assert c.decision == "execute"


# ---- a less specific label beside an exact one (weak head) ------------------------------

def test_a_sure_general_label_is_no_rival_of_an_exact_one_and_a_doubtful_one_is():
    sure = scene(obj("sb_1", "salad bowl", 0.45, 0.2, size=(0.2, 0.2, 0.08)), obj("bowl_1", "bowl", 0.45, -0.2),
                 obj("plate_1", "plate", 0.62, 0.0))
    c = ground(sure, "grab the salad bowl").primitives[0]
    assert c.decision == "execute" and c.referent == "sb_1"
    e = object_evidence(sure.objects, ObjectPhrase("salad bowl"))
    assert np.isfinite(e[0]) and not np.isfinite(e[1])
    doubtful = scene(obj("sb_1", "salad bowl", 0.45, 0.2, size=(0.2, 0.2, 0.08), confidence=0.9),
                     obj("bowl_1", "bowl", 0.45, -0.2, confidence=0.45), obj("plate_1", "plate", 0.62, 0.0, confidence=0.9))
    e = object_evidence(doubtful.objects, ObjectPhrase("salad bowl"))
    assert np.isfinite(e[1]) and e[1] < e[0]
    # alone, the less specific label is still the phrase's (weak) candidate
    alone = scene(obj("bowl_1", "bowl", 0.45, -0.2), obj("plate_1", "plate", 0.62, 0.0))
    assert np.isfinite(object_evidence(alone.objects, ObjectPhrase("salad bowl"))[0])


# ---- near pairs the detector does not confuse ---------------------------------------------

def test_a_sure_near_pair_label_beside_an_exact_match_is_no_rival():
    # glass ~ cup is a near pair (0.3) but not a detector confusion (cup <-> mug is)
    sc = scene(obj("glass_1", "glass", 0.45, 0.2), obj("cup_1", "cup", 0.45, -0.2),
               obj("tray_1", "tray", 0.62, 0.0, size=TRAY))
    prims = _only(ground(sc, "put the glass on the tray"))
    assert prims[0].decision == "execute" and prims[0].target == "glass_1"
    # the same for a lexicon near pair of two sauces
    sauces = scene(obj("k_1", "ketchup", 0.45, 0.2), obj("t_1", "tomato sauce", 0.45, -0.2),
                   obj("tray_1", "tray", 0.62, 0.0, size=TRAY))
    for said, want in (("ketchup", "k_1"), ("tomato sauce", "t_1")):
        p = _only(ground(sauces, f"move the {said} onto the tray"))[0]
        assert p.decision == "execute" and p.target == want, said
    # alone, the near label is only a stand-in: asked, never executed
    alone = scene(obj("k_1", "ketchup", 0.45, 0.2), obj("tray_1", "tray", 0.62, 0.0, size=TRAY))
    p = _only(ground(alone, "move the tomato sauce onto the tray"))[0]
    assert p.decision == "clarify" and p.reason == "missing-target" and "ketchup" in p.question


def test_a_confused_pair_still_keeps_its_doubt():
    # lime <-> lemon is a detector confusion: a doubtful lime stays a rival of "the lemon"
    sc = scene(obj("lemon_1", "lemon", 0.45, 0.2, confidence=0.9), obj("lime_1", "lime", 0.45, -0.2, confidence=0.4),
               obj("bowl_1", "bowl", 0.6, 0.0, confidence=0.9))
    e = object_evidence(sc.objects, ObjectPhrase("lemon"))
    assert np.isfinite(e[1])


def test_pen_marker_pencil_are_distinct_categories():
    m = LexiconMatcher()
    assert m.canonical("pen") == "pen" and m.canonical("ballpoint pen") == "pen"
    assert m.canonical("sharpie") == "marker"
    assert m.category_match("pen", "marker").level == "look-alike"
    sc = scene(obj("pen_1", "pen", 0.45, 0.15), obj("marker_1", "marker", 0.45, -0.15))
    for said, want in (("pen", "pen_1"), ("marker", "marker_1")):
        c = ground(sc, f"pass me the {said}").primitives[0]
        assert c.decision == "execute" and c.referent == want, said
    only_pen = scene(obj("pen_1", "pen", 0.45, 0.15), obj("cup_1", "cup", 0.45, -0.15))
    c = ground(only_pen, "pass me the marker").primitives[0]
    assert c.decision == "clarify" and c.reason == "missing-target"


# ---- receptacles by the label's head noun -------------------------------------------------

@pytest.mark.parametrize("label, expected", [("bowl", True), ("mixing bowl", True), ("storage-box", True),
                                             ("laundry basket", True), ("bowl lid", False), ("box cutter", False),
                                             ("fork", False)])
def test_default_receptacle_reads_the_head_noun(label, expected):
    assert default_receptacle(label) is expected


def test_a_multi_word_receptacle_label_takes_an_in_place_and_an_explicit_flag_wins():
    mk = [obj("plum_1", "plum", 0.4, 0.15), obj("mb_1", "mixing bowl", 0.6, -0.15, size=(0.24, 0.24, 0.09))]
    p = _only(ground(scene(*mk), "put the plum in the mixing bowl"))
    assert p[-1].decision == "execute" and p[-1].referent == "mb_1"
    mk[1] = dict(mk[1], receptacle=False)
    p = _only(ground(scene(*mk), "put the plum in the mixing bowl"))
    assert p[-1].decision != "execute"


# ---- contrastive negation of a graded relation --------------------------------------------

def _negated(q):
    return replace(q, anchors=tuple(replace(a, negated=True) for a in q.anchors))


def test_not_next_to_sets_apart_the_candidate_the_relation_fits_best():
    # the glass 5 cm from the toaster (next_to p ~ 0.33) against one 40 cm away
    sc = scene(obj("toaster_1", "toaster", 0.5, 0.26, size=(0.08, 0.08, 0.1)), obj("glass_1", "glass", 0.5, 0.125),
               obj("glass_2", "glass", 0.46, -0.2))
    c = ground_primitive(sc, _negated(pick("glass", ("toaster", "next_to"))))
    assert c.decision == "execute" and c.referent == "glass_2"
    c = ground(sc, "take the glass that is not next to the toaster").primitives[0]
    assert c.decision == "execute" and c.referent == "glass_2"


def test_not_next_to_stays_a_split_when_the_candidates_fit_it_alike():
    both_far = scene(obj("toaster_1", "toaster", 0.5, 0.3, size=(0.08, 0.08, 0.1)), obj("glass_1", "glass", 0.5, -0.05),
                     obj("glass_2", "glass", 0.45, -0.1))
    assert ground_primitive(both_far, _negated(pick("glass", ("toaster", "next_to")))).decision != "execute"
    both_near = scene(obj("toaster_1", "toaster", 0.5, 0.0, size=(0.08, 0.08, 0.1)), obj("glass_1", "glass", 0.5, 0.1),
                      obj("glass_2", "glass", 0.5, -0.11))
    assert ground_primitive(both_near, _negated(pick("glass", ("toaster", "next_to")))).decision != "execute"


def test_contrast_reading():
    p = np.array([[0.33], [0.0]])
    assert contrast(p, 0, 0.25)[:, 0] == pytest.approx([1.0, 0.0])
    tie = np.array([0.66, 0.56])
    out = contrast(tie, 0, 0.25)
    assert out[0] < 0.75 and out[1] < 0.65 and out[0] > out[1]  # a near tie stays a near tie
    far = np.array([0.02, 0.01])
    assert contrast(far, 0, 0.25).max() <= 0.02 / 0.25 + 1e-12  # never beyond 1 / floor
    assert (contrast(np.random.default_rng(0).random((3, 4, 5)), 1, 0.25) <= 1.0).all()


# ---- questions tell same-named candidates apart ----------------------------------------------

def test_unparsed_question_with_same_named_candidates_names_their_positions():
    sc = scene(obj("vase_1", "vase", 0.5, 0.25), obj("vase_2", "vase", 0.5, 0.0), obj("vase_3", "vase", 0.5, -0.25))
    q = replace(pick("vase"), unparsed=(Span("gingerly", 10, 18),))
    c = ground_primitive(sc, q)
    assert c.reason == "unparsed-words"
    assert "on the left" in c.question and "on the right" in c.question and "in the middle" in c.question


def test_a_question_names_differently_labelled_options_by_label():
    sc = scene(obj("tb_1", "tea cup", 0.5, 0.2), obj("cup_1", "cup", 0.5, -0.2))
    c = ground(sc, "grab the cup").primitives[0]
    assert c.decision == "clarify"
    assert "the tea cup" in c.question and "the cup" in c.question and "the one" not in c.question


# ---- the agent: the "other" question is answered and the primitive goes on -------------------

def test_agent_asks_about_an_uncontrasted_other_and_acts_on_the_answer():
    from refguard.runtime.agent import Agent, AgentConfig
    from refguard.runtime.users import ScriptedUser
    from test_runtime_kit import env_for, o, world
    w = world(o("jug_1", "cup", 0.40, 0.15, "green"), o("jug_2", "cup", 0.38, -0.12, "yellow"),
              o("plate_1", "plate", 0.58, -0.22))
    rec = Agent(AgentConfig.for_method("refguard")).run("grab the other cup", env_for(w), ScriptedUser(["the yellow one"]))
    assert rec.counts["questions"] == 1
    assert [(p.decision, p.acted_on) for p in rec.primitives] == [("execute", "jug_2")]
    # without an answer nothing moves
    rec = Agent(AgentConfig.for_method("refguard")).run("grab the other cup", env_for(w), ScriptedUser(["I don't know"] * 3))
    assert rec.counts["motions"] == 0


# ---- a place of a named object judges the object to move as a pick judges its referent -------

@pytest.mark.parametrize("said, objects", [
    ("green cup", [obj("c1", "cup", 0.45, 0.2, attributes={"color": "green"}),
                   obj("c2", "green and white cup", 0.45, -0.2)]),            # partial colour rival
    ("lemon", [obj("l1", "lemon", 0.45, 0.2, confidence=0.9), obj("l2", "lime", 0.45, -0.2, confidence=0.5),
               obj("x", "box", 0.35, 0.0, confidence=0.9)]),                     # doubtful look-alike
    ("cup", [obj("c1", "cup", 0.45, 0.2), obj("c2", "cup", 0.45, -0.2)]),        # identical duplicates
    ("cup", [obj("c1", "cup", 0.45, 0.2, confidence=0.9), obj("c2", "mug", 0.45, -0.2, confidence=0.3),
             obj("x", "box", 0.35, 0.0, confidence=0.9)]),                        # a very doubtful mug
])
def test_place_of_a_named_object_decides_it_like_a_pick(said, objects):
    tray = obj("tray_1", "tray", 0.66, 0.0, size=TRAY)
    sc = scene(*objects, tray, cameras=False)
    p = ground(sc, f"pick up the {said}").primitives[0]
    c = ground(sc, f"put the {said} on the tray").primitives[0]
    assert (p.decision == "execute") == (c.decision == "execute"), (p.detail, c.detail)
    if p.decision == "execute":
        assert c.target == p.referent and c.referent == "tray_1"
    else:
        assert (c.decision, c.reason) == (p.decision, p.reason)  # the same doubt, the same answer
        assert {o.value for o in c.options} <= {o["id"] for o in objects}


# ---- a near colour beside a whole fit -----------------------------------------------------

def test_a_near_colour_beside_a_whole_fit_is_a_weaker_rival():
    B = (0.05, 0.05, 0.05)
    # one amber-ish yellow cube among red and several orange ones: "the yellow cube" is that one
    cubes = [obj("cube_y", "cube", 0.40, 0.0, size=B, attributes={"color": "yellow"})]
    cubes += [obj(f"cube_o{k}", "cube", 0.50, -0.3 + 0.15 * k, size=B, attributes={"color": "orange"}) for k in range(3)]
    cubes += [obj(f"cube_r{k}", "cube", 0.60, -0.3 + 0.15 * k, size=B, attributes={"color": "red"}) for k in range(3)]
    c = ground(scene(*cubes, cameras=False), "lift the yellow cube").primitives[0]
    assert c.decision == "execute" and c.referent == "cube_y"
    # no whole fit: the near colours stay full rivals (nothing is called yellow)
    c = ground(scene(*cubes[1:], cameras=False), "lift the yellow cube").primitives[0]
    assert c.decision != "execute"
    # an anchor's near colour likewise: "next to the orange cube" is not the yellow one
    sc = scene(obj("d1", "disc", 0.3, 0.2, size=B, attributes={"color": "blue"}),
               obj("y1", "cube", 0.3, 0.12, size=B, attributes={"color": "yellow"}),
               obj("d2", "disc", 0.55, -0.2, size=B, attributes={"color": "blue"}),
               obj("o1", "cube", 0.55, -0.08, size=B, attributes={"color": "orange"}), cameras=False)
    c = ground(sc, "pick up the blue disc next to the orange cube").primitives[0]
    assert c.decision == "execute" and c.referent == "d2"
    # two whole fits still split
    two = [dict(x, attributes={"color": "yellow"}) if x["id"] == "cube_o1" else x for x in cubes]
    assert ground(scene(*two, cameras=False), "lift the yellow cube").primitives[0].decision != "execute"


# ---- a neighbouring colour is no fit: ask, never act on the nearest fit ------------------

def test_a_neighbouring_colour_alone_is_a_stand_in_to_ask_about():
    # "the pink towel" where the one towel the colour does not contradict is red (pink ~ red)
    sc = scene(obj("towel_1", "towel", 0.45, 0.2, attributes={"color": "red"}),
               obj("towel_2", "towel", 0.45, -0.2, attributes={"color": "green"}), cameras=False)
    c = ground(sc, "hand me the pink towel").primitives[0]
    assert c.decision == "clarify" and c.reason == "missing-target", (c.decision, c.reason)
    assert "towel_1" in {o.value for o in c.options}
    # the same hue in another shade still fits, and a whole fit beside the neighbour executes
    sc2 = scene(obj("towel_1", "towel", 0.45, 0.2, attributes={"color": "dark red"}),
                obj("towel_2", "towel", 0.45, -0.2, attributes={"color": "green"}), cameras=False)
    c2 = ground(sc2, "hand me the red towel").primitives[0]
    assert c2.decision == "execute" and c2.referent == "towel_1"
    sc3 = scene(obj("towel_1", "towel", 0.45, 0.2, attributes={"color": "red"}),
                obj("towel_2", "towel", 0.45, -0.2, attributes={"color": "pink"}), cameras=False)
    c3 = ground(sc3, "hand me the pink towel").primitives[0]
    assert c3.decision == "execute" and c3.referent == "towel_2"
    # a colour the detector is unsure of is no contradiction and no stand-in: it stays a fit
    sc4 = scene(obj("towel_1", "towel", 0.45, 0.2, attributes={"color": "red", "color_confidence": 0.3}),
                obj("towel_2", "towel", 0.45, -0.2, attributes={"color": "green"}), cameras=False)
    assert ground(sc4, "hand me the pink towel").primitives[0].reason != "missing-target"


# ---- a ladle is no spoon, a teapot no kettle -----------------------------------------------

@pytest.mark.parametrize("said, exact, other", [("ladle", "ladle", "spoon"), ("teapot", "teapot", "kettle")])
def test_distinct_kitchen_objects_are_distinct_categories(said, exact, other):
    sc = scene(obj(f"{exact}_1", exact, 0.45, 0.2), obj(f"{other}_1", other, 0.45, -0.2),
               obj("tray_1", "tray", 0.62, 0.0, size=TRAY))
    p = _only(ground(sc, f"put the {said} on the tray"))[0]
    assert p.decision == "execute" and p.target == f"{exact}_1"
    # alone, the other one is not what was asked for: never executed
    alone = scene(obj(f"{other}_1", other, 0.45, -0.2), obj("tray_1", "tray", 0.62, 0.0, size=TRAY))
    p = _only(ground(alone, f"put the {said} on the tray"))[0]
    assert p.decision in ("clarify", "abort") and p.reason == "missing-target"

"""Look-alike labels and competing hypotheses (issue 9: procedural hard-negative safe
deferral): a duplicate the detector mislabelled as a confusable look-alike stays a rival in
proportion to how often the two are confused, more so the less sure the detector is of its
label; and competing anchor / frame hypotheses in H_top that lead to different referents
are not action-equivalent (paper Section II-E), even when the referent marginal is
concentrated."""

from __future__ import annotations

import math

import numpy as np
import pytest

from refguard.evidence import EvidenceConfig, default_matcher, object_evidence
from refguard.grounding import ground, ground_primitive
from refguard.hypotheses import TableConfig
from refguard.grounding import GroundingConfig
from refguard.language.query import ObjectPhrase

from scene_kit import obj, pick, scene


def ev(sc, category):
    return object_evidence(sc.objects, ObjectPhrase(category))


def test_a_confusable_lookalike_below_min_category_is_a_rival_beside_an_exact_match():
    # lemon ~ lime (near 0.3) is below min_category: alone a lemon is no stand-in for "the
    # lime", but a lime read as a lemon beside a real lime keeps the mass its label's doubt
    # gives it: (1 - c / c_typ) x share(lime | lemon), c_typ the observation's median confidence
    m = default_matcher()
    clear = [obj(f"cup_{i}", "cup", 0.6, 0.1 * i, confidence=0.93) for i in range(3)]
    sc = scene(obj("lime_1", "lime", 0.40, 0.10, confidence=0.9), obj("lime_2", "lemon", 0.40, -0.10, confidence=0.7),
               *clear)
    e = ev(sc, "lime")
    assert np.isfinite(e[:2]).all()
    share = m.lookalike_share("lime", "lemon")
    assert share == pytest.approx(0.3 / (0.3 + 0.2))  # lemon may really be a lime (0.3) or an orange (0.2)
    assert math.exp(e[1] - e[0]) * 0.9 == pytest.approx((1 - 0.7 / 0.93) * share, rel=1e-6)
    # a label the detector is as sure of as of the rest is no rival; a near pair it does not
    # confuse never is
    sure = scene(obj("lime_1", "lime", 0.40, 0.10, confidence=0.93), obj("lime_2", "lemon", 0.40, -0.10, confidence=0.93),
                 *clear)
    assert not np.isfinite(ev(sure, "lime")[1])
    sc2 = scene(obj("cup_1", "cup", 0.40, 0.10), obj("bowl_1", "bowl", 0.55, -0.10, confidence=0.3))
    assert not np.isfinite(ev(sc2, "cup")[1])


@pytest.mark.parametrize("conf", [0.9, 0.6, 0.3, 0.1])
def test_a_less_certain_lookalike_label_keeps_more_rival_mass(conf):
    m = default_matcher()
    sc = scene(obj("orange_1", "orange", 0.40, 0.10, confidence=0.95),
               obj("orange_2", "lemon", 0.40, -0.10, confidence=conf),
               *[obj(f"cup_{i}", "cup", 0.6, 0.1 * i, confidence=0.95) for i in range(3)])
    e = ev(sc, "orange")
    share = m.lookalike_share("orange", "lemon")
    assert 0 < share < 1
    factor = math.exp(e[1] - e[0]) * 0.95  # the rival's category x confidence factor
    assert factor == pytest.approx((1 - conf / 0.95) * share, rel=1e-6)


def test_rival_mass_never_falls_as_the_label_gets_less_certain():
    masses = []
    for conf in (0.95, 0.8, 0.6, 0.4, 0.2, 0.05):
        sc = scene(obj("cup_1", "cup", 0.40, 0.10, confidence=0.95), obj("cup_2", "mug", 0.40, -0.10, confidence=conf),
                   obj("bowl_1", "bowl", 0.6, 0.0, confidence=0.95))
        e = ev(sc, "cup")
        masses.append(math.exp(e[1]) / (math.exp(e[0]) + math.exp(e[1])))
    assert all(b > a for a, b in zip(masses, masses[1:]))


def test_lookalike_only_scene_is_still_a_stand_in_question():
    sc = scene(obj("cup_1", "cup", 0.40, 0.10))
    c = ground(sc, "pick up the mug").primitives[0]
    assert (c.decision, c.reason) == ("clarify", "missing-target")


def _dup_anchor_scene(gap1: float, gap2: float):
    # two peppers, each beside its own mug; the second pair a little further apart
    return scene(obj("pepper_1", "pepper", 0.40, 0.20), obj("mug_1", "mug", 0.40 + 0.085 + gap1, 0.20),
                 obj("pepper_2", "pepper", 0.40, -0.20), obj("mug_2", "mug", 0.40 + 0.085 + gap2, -0.20))


def test_competing_anchor_hypotheses_with_another_referent_clarify_under_the_paper_test():
    sc = _dup_anchor_scene(0.01, 0.09)  # 0.85 / 0.15 split between (pepper_1, mug_1) and (pepper_2, mug_2)
    c = ground_primitive(sc, pick("pepper", ("mug", "next_to")))
    assert 0.75 < c.p1 < 0.95
    assert c.decision == "execute"  # the default: rows of one referent are compared
    paper = GroundingConfig(table=TableConfig(nae_across_referents=True))
    c = ground_primitive(sc, pick("pepper", ("mug", "next_to")), config=paper)
    assert (c.decision, c.reason) == ("clarify", "anchor-ambiguous")


def test_a_clear_duplicate_anchor_scene_still_executes():
    sc = _dup_anchor_scene(0.01, 0.30)  # the second pepper is nowhere near a mug
    c = ground_primitive(sc, pick("pepper", ("mug", "next_to")),
                         config=GroundingConfig(table=TableConfig(nae_across_referents=True)))
    assert (c.decision, c.target) == ("execute", "pepper_1")


def test_a_target_split_under_one_anchor_is_left_to_the_margin():
    # both peppers relate to the same mug: rows differ in the target only -> margin rules
    sc = scene(obj("pepper_1", "pepper", 0.40, 0.10), obj("pepper_2", "pepper", 0.40, -0.12),
               obj("mug_1", "mug", 0.40, 0.00, size=(0.09, 0.04, 0.10)))
    c = ground_primitive(sc, pick("pepper", ("mug", "next_to")))
    assert c.decision == "execute" or c.reason == "target-ambiguous"
    assert c.reason != "anchor-ambiguous"


def test_a_mislabelled_duplicate_under_another_frame_clarifies_the_frame():
    # "the lime in front of the onion": one lime in front in the robot's view, the other in the
    # camera's; the camera's one was read as a lemon at 0.79
    # camera's; the camera's one was read as a lemon at 0.79: its rival mass is the label's
    # doubt, so the robot looks again (perception-weak) rather than commit
    sc = scene(obj("onion_1", "onion", 0.48, 0.0, confidence=0.94), obj("lime_1", "lime", 0.36, 0.0, confidence=0.91),
               obj("lime_2", "lemon", 0.60, 0.0, confidence=0.79), obj("cup_1", "cup", 0.48, -0.25, confidence=0.94),
               obj("mushroom_1", "mushroom", 0.35, 0.17, confidence=0.97))
    c = ground(sc, "Pick the lime in front of the onion.").primitives[0]
    assert (c.decision, c.reason) == ("reobserve", "perception-weak"), (c.decision, c.reason, c.belief)
    assert "lime_2" in c.detail and "lemon" in c.detail
    # once seen as the lime it is, the frames disagree: a question
    sc2 = scene(obj("onion_1", "onion", 0.48, 0.0, confidence=0.94), obj("lime_1", "lime", 0.36, 0.0, confidence=0.91),
                obj("lime_2", "lime", 0.60, 0.0, confidence=0.93))
    c = ground(sc2, "Pick the lime in front of the onion.").primitives[0]
    assert (c.decision, c.reason) == ("clarify", "frame-ambiguous")



def test_both_lemons_beside_a_confident_lime_execute_but_a_doubtful_one_asks():
    base = [obj("lemon_1", "lemon", 0.40, 0.20), obj("lemon_2", "lemon", 0.40, 0.0), obj("bowl_1", "bowl", 0.65, 0.0)]
    sc = scene(*base, obj("lime_1", "lime", 0.40, -0.20))
    r = ground(sc, "grab both lemons and put them in the bowl")
    assert [c.decision for c in r.primitives] == ["execute"] * 4
    assert sorted(c.target for c in r.primitives if c.action == "pick") == ["lemon_1", "lemon_2"]
    sc = scene(*base, obj("lime_1", "lemon", 0.40, -0.20, confidence=0.3))
    c = ground(sc, "grab both lemons and put them in the bowl").primitives[0]
    assert c.decision != "execute"


def test_the_white_mug_beside_a_yellow_and_white_one_is_the_white_one():
    # LIBERO's "put the white mug on the left plate and the yellow and white mug on the right plate"
    sc = scene(obj("mug_1", "mug", 0.40, 0.20, attributes={"color": "white"}),
               obj("mug_2", "mug", 0.40, -0.20, attributes={"color": "yellow and white"}),
               obj("plate_1", "plate", 0.65, 0.20), obj("plate_2", "plate", 0.65, -0.20))
    c = ground(sc, "pick up the white mug").primitives[0]
    assert (c.decision, c.target) == ("execute", "mug_1")
    c = ground(sc, "pick up the yellow and white mug").primitives[0]
    assert (c.decision, c.target) == ("execute", "mug_2")
    # with no wholly white mug, the partial fit is the white mug
    sc2 = scene(obj("mug_2", "mug", 0.40, -0.20, attributes={"color": "yellow and white"}),
                obj("mug_3", "mug", 0.40, 0.20, attributes={"color": "red"}))
    c = ground(sc2, "pick up the white mug").primitives[0]
    assert (c.decision, c.target) == ("execute", "mug_2")

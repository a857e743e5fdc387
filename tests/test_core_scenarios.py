"""Hand-written scenes for the paper's stress settings S1-S4 and S6, each with the expected
decision, and the same scenes under the Hard-A/F and early-commit controls."""

from __future__ import annotations

import pytest

from refguard.grounding import GroundingConfig, ground_primitive, ground_program
from refguard.language.query import Program
from refguard.policy import PolicyConfig

from scene_kit import obj, pick, place, scene

REFGUARD = GroundingConfig()
HARD_AF = GroundingConfig(strategy="hard-af")
EARLY = GroundingConfig(strategy="early-commit")
PAPER = GroundingConfig(policy=PolicyConfig.paper())


def g(sc, q, cfg=REFGUARD):
    return ground_primitive(sc, q, config=cfg)


# ---------------------------------------------------------------------------- S1 clean
def test_s1_unique_target_executes():
    sc = scene(obj("banana_1", "banana", 0.45, 0.1), obj("bowl_1", "bowl", 0.55, -0.15),
               obj("cup_1", "cup", 0.40, -0.05))
    for cfg in (REFGUARD, HARD_AF, EARLY, PAPER):
        c = g(sc, pick("banana"), cfg)
        assert (c.decision, c.reason, c.target) == ("execute", "confident-target", "banana_1")
        assert c.kappa == pytest.approx(1.0)


def test_s1_place_next_to_unique_anchor():
    sc = scene(obj("cup_1", "cup", 0.45, 0.1), obj("plate_1", "plate", 0.55, -0.15),
               obj("banana_1", "banana", 0.40, -0.05))
    c = g(sc, place("cup", ("plate", "next_to")))
    assert c.decision == "execute"
    assert (c.target, c.referent) == ("cup_1", "plate_1")


# ---------------------------------------------------------------------------- S2 duplicate target
S2 = scene(obj("pepper_1", "bell pepper", 0.45, 0.20, attributes={"color": "red"}),
           obj("pepper_2", "bell pepper", 0.50, -0.18, attributes={"color": "red"}),
           obj("cup_1", "cup", 0.45, 0.29), obj("bowl_1", "bowl", 0.62, 0.0))


@pytest.mark.parametrize("relation", ["next_to", "closest_to", "near"])
def test_s2_unique_anchor_disambiguates(relation):
    for cfg in (REFGUARD, HARD_AF, EARLY):
        c = g(S2, pick("red pepper", ("cup", relation)), cfg)
        assert (c.decision, c.target) == ("execute", "pepper_1"), cfg.strategy


# ---------------------------------------------------------------------------- S3 duplicate targets and anchors
# cup_1 comes first in the scene, but only (pepper_1, cup_2) satisfies next_to.
S3 = scene(obj("cup_1", "cup", 0.55, -0.27), obj("pepper_2", "bell pepper", 0.50, -0.06),
           obj("pepper_1", "bell pepper", 0.42, 0.20), obj("cup_2", "cup", 0.42, 0.29),
           obj("bowl_1", "bowl", 0.65, 0.10))


def test_s3_joint_target_anchor():
    c = g(S3, pick("pepper", ("cup", "next_to")))
    assert (c.decision, c.target) == ("execute", "pepper_1")
    assert c.hypotheses[0].anchors == ("cup_2",)


def test_s3_hard_af_commits_wrong_anchor_and_switches_identity():
    c = g(S3, pick("pepper", ("cup", "next_to")), HARD_AF)
    # Hard-A/F fixes cup_1 (first by object evidence) before inferring the target
    assert c.hypotheses[0].anchors == ("cup_1",)
    assert c.decision == "execute" and c.target == "pepper_2"


def test_s3_near_tie_clarifies():
    sc = scene(obj("pepper_1", "bell pepper", 0.42, 0.20), obj("cup_1", "cup", 0.42, 0.30),
               obj("pepper_2", "bell pepper", 0.55, -0.15), obj("cup_2", "cup", 0.55, -0.255))
    c = g(sc, pick("pepper", ("cup", "next_to")))
    assert c.decision == "clarify"
    assert c.reason in ("anchor-ambiguous", "target-ambiguous")
    assert c.question and "pepper" in c.question or "cup" in c.question
    assert c.target is None and c.referent is None
    assert g(sc, pick("pepper", ("cup", "next_to")), EARLY).decision == "execute"


def test_s3_duplicate_container_place_uses_secondary_relation():
    sc = scene(obj("bowl_1", "bowl", 0.45, 0.20), obj("bowl_2", "bowl", 0.50, -0.20),
               obj("cup_1", "cup", 0.52, -0.33), obj("pepper_1", "bell pepper", 0.40, 0.0))
    c = g(sc, place("pepper", ("bowl", "in"), ("cup", "near", 0)))
    assert c.decision == "execute"
    assert (c.target, c.referent) == ("pepper_1", "bowl_2")
    # without the secondary anchor the two bowls tie
    c2 = g(sc, place("pepper", ("bowl", "in")))
    assert c2.decision == "clarify" and c2.referent is None


# ---------------------------------------------------------------------------- S4 frame-conditioned
S4 = scene(obj("eggplant_1", "eggplant", 0.50, 0.14), obj("eggplant_2", "eggplant", 0.50, -0.14),
           obj("can_1", "can", 0.50, 0.0), obj("bowl_1", "bowl", 0.30, 0.25))


def test_s4_robot_and_camera_frames_imply_different_targets():
    robot = g(S4, pick("eggplant", ("can", "left_of"), cue="robot"))
    camera = g(S4, pick("eggplant", ("can", "left_of"), cue="camera"))
    assert (robot.decision, robot.target) == ("execute", "eggplant_1")   # robot-left = +y
    assert (camera.decision, camera.target) == ("execute", "eggplant_2")  # camera faces the robot


def test_s4_my_left_reads_in_external_camera_without_user_pose():
    c = g(S4, pick("eggplant", ("can", "left_of"), cue="user"))
    assert (c.decision, c.target) == ("execute", "eggplant_2")
    assert {h.frame for h in c.hypotheses} == {"external"}


def test_s4_user_pose_gives_user_frame():
    # a user standing at the robot's left side, looking across (-y): their left is -x (near the robot)
    sc = scene(obj("eggplant_1", "eggplant", 0.38, 0.0), obj("eggplant_2", "eggplant", 0.62, 0.0),
               obj("can_1", "can", 0.50, 0.0), user={"position": [0.5, 0.8, 0.4], "yaw": -1.5708})
    c = g(sc, pick("eggplant", ("can", "left_of"), cue="user"))
    assert {h.frame for h in c.hypotheses} == {"user"}
    assert (c.decision, c.target) == ("execute", "eggplant_2")


def test_s4_duplicate_anchor_with_explicit_frame():
    sc = scene(obj("can_1", "can", 0.45, 0.15), obj("can_2", "can", 0.60, -0.15),
               obj("pepper_1", "bell pepper", 0.45, 0.27), obj("pepper_2", "bell pepper", 0.60, -0.27))
    assert g(sc, pick("pepper", ("can", "left_of"), cue="robot")).target == "pepper_1"
    assert g(sc, pick("pepper", ("can", "left_of"), cue="camera")).target == "pepper_2"


def test_s4_place_right_of_plate_from_camera():
    sc = scene(obj("plate_1", "plate", 0.50, 0.0), obj("cup_1", "cup", 0.40, 0.25))
    c = g(sc, place("cup", ("plate", "right_of"), cue="camera"))
    assert c.decision == "execute" and c.referent == "plate_1"
    assert c.hypotheses[0].frame == "external"


def test_s4_explicit_frame_unavailable_reobserves():
    sc = scene(obj("eggplant_1", "eggplant", 0.50, 0.14), obj("can_1", "can", 0.50, 0.0), cameras=False)
    c = g(sc, pick("eggplant", ("can", "left_of"), cue="camera"))
    assert c.decision == "reobserve" and c.reason == "frame-unavailable"


# ---------------------------------------------------------------------------- S6 hard negatives
def test_s6_identical_duplicates_defer():
    sc = scene(obj("banana_1", "banana", 0.45, 0.15), obj("banana_2", "banana", 0.45, -0.15),
               obj("bowl_1", "bowl", 0.60, 0.0))
    c = g(sc, pick("banana"))
    assert c.decision == "clarify" and c.reason == "target-ambiguous"
    assert "banana" in c.question and len(c.options) == 2
    assert g(sc, pick("banana"), PAPER).decision in ("clarify", "reobserve")
    assert g(sc, pick("banana"), EARLY).decision == "execute"  # arbitrary commit


def test_s6_duplicate_anchors_equally_valid_targets():
    sc = scene(obj("lemon_1", "lemon", 0.45, 0.20), obj("cup_1", "cup", 0.45, 0.28),
               obj("lemon_2", "lemon", 0.45, -0.20), obj("cup_2", "cup", 0.45, -0.28))
    c = g(sc, pick("lemon", ("cup", "next_to")))
    assert c.decision == "clarify" and c.reason == "anchor-ambiguous"
    h = g(sc, pick("lemon", ("cup", "next_to")), HARD_AF)
    assert h.decision == "execute"  # Hard-A/F commits despite insufficient evidence


def test_s6_symmetric_scene_unspecified_frame():
    c = g(S4, pick("eggplant", ("can", "left_of")))
    assert c.decision == "clarify" and c.reason == "frame-ambiguous"
    assert "robot" in c.question and "camera" in c.question
    h = g(S4, pick("eggplant", ("can", "left_of")), HARD_AF)
    assert h.decision == "execute" and h.hypotheses[0].frame == "robot"


def test_s6_missing_target_and_missing_anchor_abort():
    sc = scene(obj("banana_1", "banana", 0.45, 0.15), obj("bowl_1", "bowl", 0.60, 0.0))
    c = g(sc, pick("apple"))
    assert (c.decision, c.reason) == ("abort", "missing-target")
    c = g(sc, pick("banana", ("plate", "next_to")))
    assert (c.decision, c.reason) == ("abort", "missing-anchor")


def test_s6_barely_visible_low_confidence_target_reobserves():
    sc = scene(obj("banana_1", "banana", 0.45, 0.15, confidence=0.3, visibility=0.12),
               obj("bowl_1", "bowl", 0.60, 0.0))
    for cfg in (REFGUARD, PAPER):
        c = g(sc, pick("banana"), cfg)
        assert (c.decision, c.reason) == ("reobserve", "perception-weak")


# ---------------------------------------------------------------------------- constraints
def test_ungraspable_target_is_infeasible():
    sc = scene(obj("bowl_1", "bowl", 0.45, 0.0, graspable=False))
    c = g(sc, pick("bowl"))
    assert (c.decision, c.reason) == ("abort", "infeasible")


def test_receptacle_that_cannot_hold_object_is_pruned():
    sc = scene(obj("cup_1", "cup", 0.45, 0.2), obj("bowl_1", "bowl", 0.45, -0.2),
               obj("banana_1", "banana", 0.35, 0.0, size=(0.19, 0.12, 0.05)))
    # the cup (8 cm) cannot hold a 12 cm-wide object; "container" is near both categories
    c = g(sc, place("banana", ("cup", "in")))
    assert (c.decision, c.reason) == ("abort", "infeasible")
    c = g(sc, place("banana", ("bowl", "in")))
    assert c.decision == "execute" and c.referent == "bowl_1"


def test_relation_impossible_in_every_frame_aborts():
    sc = scene(obj("pepper_1", "bell pepper", 0.50, -0.20), obj("can_1", "can", 0.50, 0.0))
    c = g(sc, pick("pepper", ("can", "left_of"), cue="robot"))
    assert (c.decision, c.reason) == ("abort", "infeasible")


# ---------------------------------------------------------------------------- sequences
def test_program_pick_then_place_held():
    sc = scene(obj("pepper_1", "bell pepper", 0.42, 0.20, attributes={"color": "red"}),
               obj("pepper_2", "bell pepper", 0.55, -0.15, attributes={"color": "red"}),
               obj("cup_1", "cup", 0.42, 0.29), obj("cup_2", "cup", 0.40, -0.45),
               obj("plate_1", "plate", 0.65, 0.05))
    prog = Program("pick the red pepper near the cup and place it onto the plate",
                   (pick("red pepper", ("cup", "near")), place("it", ("plate", "on"))))
    res = ground_program(sc, prog)
    assert [c.decision for c in res.primitives] == ["execute", "execute"]
    assert res.primitives[0].target == "pepper_1"
    assert (res.primitives[1].target, res.primitives[1].referent) == ("pepper_1", "plate_1")


def test_program_stops_at_first_deferral():
    sc = scene(obj("banana_1", "banana", 0.45, 0.15), obj("banana_2", "banana", 0.45, -0.15),
               obj("bowl_1", "bowl", 0.60, 0.0))
    prog = Program("pick the banana and put it in the bowl", (pick("banana"), place("it", ("bowl", "in"))))
    res = ground_program(sc, prog)
    assert [c.decision for c in res.primitives] == ["clarify"]


def test_place_it_with_nothing_held_is_missing_target():
    sc = scene(obj("bowl_1", "bowl", 0.60, 0.0))
    c = g(sc, place("it", ("bowl", "in")))
    assert (c.decision, c.reason) == ("abort", "missing-target")


def test_near_category_yields_to_an_exact_match():
    sc = scene(obj("cup_1", "cup", 0.45, 0.15), obj("mug_1", "mug", 0.45, -0.15), obj("mug_2", "mug", 0.60, 0.0))
    c = g(sc, pick("cup"))
    assert (c.decision, c.target) == ("execute", "cup_1")
    only_mugs = scene(obj("mug_1", "mug", 0.45, -0.15), obj("bowl_1", "bowl", 0.60, 0.0))
    c = g(only_mugs, pick("cup"))
    assert (c.decision, c.reason) == ("clarify", "missing-target")  # a look-alike: ask first


def test_only_a_lookalike_asks_before_acting():
    from refguard.clarify import apply_answer
    from refguard.language import parse_reply
    sc = scene(obj("cup_1", "cup", 0.45, 0.15, attributes={"color": "white"}), obj("bowl_1", "bowl", 0.60, 0.0))
    c = g(sc, pick("mug"))
    assert (c.decision, c.reason) == ("clarify", "missing-target")
    assert c.question == "I see no mug. Do you mean the white cup (cup_1)?"
    q = apply_answer(c, parse_reply("yes", n_options=len(c.options)), sc)
    c2 = g(sc, q)
    assert (c2.decision, c2.target) == ("execute", "cup_1")
    assert g(sc, pick("mug"), EARLY).decision == "execute"

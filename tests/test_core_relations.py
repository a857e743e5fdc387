"""Each relation on geometry a person would agree on, in each frame, and near-ties that stay
uncertain (they must not become confident)."""

from __future__ import annotations

import numpy as np
import pytest

from refguard.graph import SceneGraph
from refguard.grounding import ground_primitive

from scene_kit import obj, pick, place, scene


def belief(sc, q):
    c = ground_primitive(sc, q)
    return c, dict(c.belief)


# ---------------------------------------------------------------------------- topological
@pytest.mark.parametrize("relation", ["near", "next_to", "closest_to"])
def test_proximity_relations_pick_the_close_one(relation):
    sc = scene(obj("apple_1", "apple", 0.45, 0.10), obj("apple_2", "apple", 0.45, -0.20),
               obj("bowl_1", "bowl", 0.45, 0.23))
    c, b = belief(sc, pick("apple", ("bowl", relation)))
    assert c.decision == "execute" and c.target == "apple_1" and b["apple_1"] > 0.9


@pytest.mark.parametrize("relation", ["near", "next_to", "closest_to"])
def test_proximity_near_tie_stays_uncertain(relation):
    # 1 cm difference in surface gap: nobody could tell which apple is meant
    sc = scene(obj("apple_1", "apple", 0.45, 0.135), obj("apple_2", "apple", 0.45, -0.145),
               obj("bowl_1", "bowl", 0.45, 0.0))
    c, b = belief(sc, pick("apple", ("bowl", relation)))
    assert c.decision != "execute"
    assert abs(b["apple_1"] - b["apple_2"]) < 0.4


def test_farthest_from():
    sc = scene(obj("apple_1", "apple", 0.35, 0.0), obj("apple_2", "apple", 0.65, 0.0),
               obj("cup_1", "cup", 0.30, 0.12))
    c, _ = belief(sc, pick("apple", ("cup", "farthest_from")))
    assert (c.decision, c.target) == ("execute", "apple_2")


def test_on_and_in_and_under():
    sc = scene(obj("plate_1", "plate", 0.45, 0.15), obj("apple_1", "apple", 0.45, 0.15, z=0.02 + 0.04),
               obj("apple_2", "apple", 0.45, -0.15),
               obj("bowl_1", "bowl", 0.60, -0.05), obj("lemon_1", "lemon", 0.60, -0.05, z=0.012 + 0.025),
               obj("lemon_2", "lemon", 0.35, -0.05))
    c, _ = belief(sc, pick("apple", ("plate", "on")))
    assert (c.decision, c.target) == ("execute", "apple_1")
    c, _ = belief(sc, pick("lemon", ("bowl", "in")))
    assert (c.decision, c.target) == ("execute", "lemon_1")
    c, _ = belief(sc, pick("plate", ("apple", "under")))
    assert c.target == "plate_1" or c.reason == "infeasible"  # a plate may be flagged ungraspable
    g = SceneGraph(sc)
    i, j = g.index["apple_1"], g.index["plate_1"]
    assert g.overlap[i, j] == pytest.approx(1.0) and abs(g.height_diff[i, j]) < 1e-9


def test_next_to_is_not_stacked():
    sc = scene(obj("plate_1", "plate", 0.45, 0.15), obj("apple_1", "apple", 0.45, 0.15, z=0.06),
               obj("apple_2", "apple", 0.45, 0.31))
    c, _ = belief(sc, pick("apple", ("plate", "next_to")))
    assert (c.decision, c.target) == ("execute", "apple_2")


def test_between():
    sc = scene(obj("cup_1", "cup", 0.45, -0.20), obj("cup_2", "can", 0.45, 0.20),
               obj("apple_1", "apple", 0.45, 0.0), obj("apple_2", "apple", 0.62, 0.26))
    c, _ = belief(sc, pick("apple", ("cup", "between"), ("can", "between")))
    assert (c.decision, c.target) == ("execute", "apple_1")


# ---------------------------------------------------------------------------- directional, per frame
# camera across the table facing the robot: its left is the robot's right, its front is the far side
DIRECTIONAL = [
    # relation, cue, (x, y) offset of the expected apple from the can in the robot's world frame
    ("left_of", "robot", (0.0, +0.12)), ("right_of", "robot", (0.0, -0.12)),
    ("in_front_of", "robot", (-0.12, 0.0)), ("behind", "robot", (+0.12, 0.0)),
    ("left_of", "camera", (0.0, -0.12)), ("right_of", "camera", (0.0, +0.12)),
    ("in_front_of", "camera", (+0.12, 0.0)), ("behind", "camera", (-0.12, 0.0)),
]


@pytest.mark.parametrize("relation,cue,offset", DIRECTIONAL)
def test_directional_relation_in_each_frame(relation, cue, offset):
    can = (0.50, 0.0)
    spots = [(0.0, 0.12), (0.0, -0.12), (-0.12, 0.0), (0.12, 0.0)]
    objs = [obj("can_1", "can", *can)]
    want = None
    for k, (dx, dy) in enumerate(spots):
        oid = f"apple_{k}"
        objs.append(obj(oid, "apple", can[0] + dx, can[1] + dy))
        if (dx, dy) == offset:
            want = oid
    c, b = belief(scene(*objs), pick("apple", ("can", relation), cue=cue))
    assert (c.decision, c.target) == ("execute", want), b
    assert b[want] > 0.8


def test_user_frame_follows_the_user_pose():
    # user standing on the robot's left (+y) looking toward -y: their left is +x (far side)
    objs = [obj("can_1", "can", 0.5, 0.0), obj("apple_far", "apple", 0.62, 0.0), obj("apple_near", "apple", 0.38, 0.0)]
    sc = scene(*objs, user={"position": [0.5, 0.9, 0.4], "yaw": -np.pi / 2})
    c, _ = belief(sc, pick("apple", ("can", "left_of"), cue="user"))
    assert c.target == "apple_far"


def test_directional_near_tie_stays_uncertain():
    # both apples are about equally "left of" the can (robot frame): 1 cm apart in the offset
    sc = scene(obj("can_1", "can", 0.5, 0.0), obj("apple_1", "apple", 0.45, 0.12), obj("apple_2", "apple", 0.55, 0.13))
    c, b = belief(sc, pick("apple", ("can", "left_of"), cue="robot"))
    assert c.decision != "execute" and max(b.values()) < 0.75


# ---------------------------------------------------------------------------- anchor-free
@pytest.mark.parametrize("relation,cue,expected", [
    ("leftmost", "robot", "cup_l"), ("rightmost", "robot", "cup_r"),
    ("frontmost", "robot", "cup_f"), ("backmost", "robot", "cup_b"),
    ("leftmost", "camera", "cup_r"), ("rightmost", "camera", "cup_l"),
    ("frontmost", "camera", "cup_b"), ("backmost", "camera", "cup_f"),
])
def test_anchor_free_extremes_per_frame(relation, cue, expected):
    sc = scene(obj("cup_l", "cup", 0.50, 0.25), obj("cup_r", "cup", 0.50, -0.25),
               obj("cup_f", "cup", 0.32, 0.0), obj("cup_b", "cup", 0.68, 0.0))
    c, _ = belief(sc, pick("cup", anchor_free=(relation,), cue=cue))
    assert (c.decision, c.target) == ("execute", expected)


def test_middle_and_center():
    sc = scene(obj("cup_1", "cup", 0.50, 0.22), obj("cup_2", "cup", 0.50, 0.01), obj("cup_3", "cup", 0.50, -0.22))
    c, _ = belief(sc, pick("cup", anchor_free=("middle",), cue="robot"))
    assert (c.decision, c.target) == ("execute", "cup_2")
    c, _ = belief(sc, pick("cup", anchor_free=("center",)))
    assert (c.decision, c.target) == ("execute", "cup_2")


def test_middle_of_two_is_ambiguous():
    sc = scene(obj("cup_1", "cup", 0.50, 0.15), obj("cup_2", "cup", 0.50, -0.15))
    c, _ = belief(sc, pick("cup", anchor_free=("middle",), cue="robot"))
    assert c.decision != "execute"


def test_single_candidate_satisfies_anchor_free():
    sc = scene(obj("cup_1", "cup", 0.50, -0.15), obj("bowl_1", "bowl", 0.50, 0.15))
    c, _ = belief(sc, pick("cup", anchor_free=("leftmost",), cue="robot"))
    assert (c.decision, c.target) == ("execute", "cup_1")


def test_place_directional_goal_differs_by_frame():
    sc = scene(obj("plate_1", "plate", 0.50, 0.0), obj("cup_1", "cup", 0.35, 0.25))
    c = ground_primitive(sc, place("cup", ("plate", "left_of")))
    assert c.decision == "clarify" and c.reason == "frame-ambiguous"

"""The crisp ground-truth rules: geometry against brute force, predicate margins, frames,
and independence from the grounder's scoring modules."""

from __future__ import annotations

import ast
import inspect
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from refguard.eval import rules
from refguard.eval.episodes import Clause, Phrase, Step
from refguard.eval.layout import LayoutBuilder, make_object, rects_overlap
from refguard.eval.rules import FAILS, HOLDS, UNCLEAR


def at(cat, oid, x, y, yaw=0.0, color=None):
    return make_object(cat, oid, xy=(x, y), yaw=yaw, color=color)


def test_rules_do_not_import_the_grounders_scoring():
    tree = ast.parse(inspect.getsource(rules))
    mods = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    mods |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    for bad in ("relations", "graph", "evidence", "hypotheses", "grounding", "policy"):
        assert not any(m and m.split(".")[-1] == bad for m in mods), mods


def _brute_distance(P, Q, n=400):
    def edge_pts(R):
        out = []
        for k in range(len(R)):
            a, b = R[k], R[(k + 1) % len(R)]
            t = np.linspace(0, 1, n)[:, None]
            out.append(a + t * (b - a))
        return np.concatenate(out)
    A, B = edge_pts(P), edge_pts(Q)
    d = np.sqrt(((A[:, None, :] - B[None, :, :]) ** 2).sum(-1))
    return d.min()


@settings(max_examples=25, deadline=None)
@given(st.floats(-0.3, 0.3), st.floats(-0.3, 0.3), st.floats(-3, 3), st.floats(-3, 3))
def test_polygon_distance_matches_brute_force(dx, dy, ya, yb):
    P = rules._footprint(0.0, 0.0, ya, 0.12, 0.05)
    Q = rules._footprint(dx, dy, yb, 0.08, 0.08)
    d = rules.polygon_distance(P, Q)
    if d > 0:
        assert abs(d - _brute_distance(P, Q)) < 2e-3
    else:
        assert not rules._separated(P, Q)


@settings(max_examples=40, deadline=None)
@given(st.floats(-0.3, 0.3), st.floats(-0.3, 0.3), st.floats(-3, 3), st.floats(-3, 3), st.floats(0, 0.05))
def test_grown_rectangle_test_is_conservative(dx, dy, ya, yb, m):
    a = np.array([0.0, 0.0, ya, 0.06, 0.025])
    b = np.array([dx, dy, yb, 0.04, 0.04])
    free = not rects_overlap(a[None], b[None], m)[0, 0]
    d = rules.polygon_distance(rules._footprint(0, 0, ya, 0.12, 0.05), rules._footprint(dx, dy, yb, 0.08, 0.08))
    if free:
        assert d >= m - 1e-9


def test_next_to_margins():
    cup = at("cup", "cup_1", 0.5, 0.0)
    for gap, want in ((0.02, HOLDS), (0.08, UNCLEAR), (0.2, FAILS)):
        b = LayoutBuilder(np.random.default_rng(0))
        b.objects.append(cup)
        xy = b.gap_positions(at("lemon", "lemon_1", 0, 0), cup, gap, np.array([0.0]))[0]
        lemon = at("lemon", "lemon_1", *xy)
        assert rules.proximity(lemon, cup)[0] == want, gap


def test_directions_flip_between_robot_and_camera_frames():
    cup = at("cup", "cup_1", 0.5, 0.0)
    left = at("lemon", "lemon_1", 0.5, 0.12)   # robot-left is +y
    assert rules.direction("left_of", left, cup, "robot")[0] == HOLDS
    assert rules.direction("left_of", left, cup, "external")[0] == FAILS  # the camera faces the robot
    assert rules.direction("right_of", left, cup, "external")[0] == HOLDS
    front = at("lemon", "lemon_2", 0.38, 0.0)   # closer to the robot
    assert rules.direction("in_front_of", front, cup, "robot")[0] == HOLDS
    assert rules.direction("behind", front, cup, "external")[0] == HOLDS
    diagonal = at("lemon", "lemon_3", 0.5 + 0.05, 0.07)  # |v| close to u: not clearly either way
    assert rules.direction("left_of", diagonal, cup, "robot")[0] == HOLDS
    off_axis = at("lemon", "lemon_4", 0.5 + 0.10, 0.03)
    assert rules.direction("left_of", off_axis, cup, "robot")[0] == FAILS


def test_closest_to_needs_a_margin():
    cup = at("cup", "cup_1", 0.5, 0.0)
    near = at("lemon", "lemon_1", 0.5, 0.08)
    mid = at("lemon", "lemon_2", 0.5, -0.12)
    far = at("lemon", "lemon_3", 0.5, -0.30)
    step = Step("pick", Phrase("lemon"), (Clause("closest_to", Phrase("cup")),))
    v = rules.evaluate(step, [cup, near, far])
    assert v.solvable and v.answer == "lemon_1"
    v2 = rules.evaluate(step, [cup, near, mid, far])
    assert not v2.solvable and v2.unclear


def test_missing_and_duplicate_readings():
    cup = at("cup", "cup_1", 0.5, 0.0)
    l1, l2 = at("lemon", "lemon_1", 0.4, 0.2), at("lemon", "lemon_2", 0.6, -0.2)
    assert rules.evaluate(Step("pick", Phrase("banana")), [cup, l1]).missing == "missing-target"
    assert rules.evaluate(Step("pick", Phrase("lemon"), (Clause("next_to", Phrase("bowl")),)),
                          [cup, l1]).missing == "missing-anchor"
    v = rules.evaluate(Step("pick", Phrase("lemon")), [cup, l1, l2])
    assert v.answers == {"lemon_1", "lemon_2"} and v.ambiguous()
    red = at("bell_pepper", "bell_pepper_1", 0.4, 0.2, color="red")
    green = at("bell_pepper", "bell_pepper_2", 0.6, 0.2, color="green")
    v = rules.evaluate(Step("pick", Phrase("bell_pepper", "red")), [red, green])
    assert v.solvable and v.answer == "bell_pepper_1"


def test_in_needs_a_fitting_receptacle_and_place_refers_to_the_destination():
    bowl = at("bowl", "bowl_1", 0.5, 0.15)
    bowl2 = at("bowl", "bowl_2", 0.5, -0.2)
    orange = at("orange", "orange_1", 0.5, 0.26)  # next to bowl_1
    lemon = at("lemon", "lemon_1", 0.38, 0.0)
    step = Step("place", Phrase("lemon"), (Clause("in", Phrase("bowl")), Clause("near", Phrase("orange"), relates=0)))
    v = rules.evaluate(step, [bowl, bowl2, orange, lemon])
    assert v.solvable and v.answer == "bowl_1" and v.moved_answer == "lemon_1"
    plate = at("plate", "plate_1", 0.5, 0.0)
    assert rules.fits_in(lemon, plate) == HOLDS and rules.fits_in(lemon, at("can", "can_1", 0, 0)) == FAILS


def test_object_resting_in_a_bowl_is_not_next_to_it():
    from dataclasses import replace
    bowl = at("bowl", "bowl_1", 0.5, 0.0)
    lemon = replace(at("lemon", "lemon_1", 0.5, 0.0), position=(0.5, 0.0, 0.035))
    assert rules.rests_in_or_on(lemon, bowl)
    assert rules.proximity(lemon, bowl)[0] == FAILS
    assert math.isclose(rules.overlap_fraction(lemon, bowl), 1.0)


# ---------------------------------------------------------------------------------------
# "in" / "on" from contact and pose (issue 11, item 7)
# ---------------------------------------------------------------------------------------

def _judge_place(banana_pos, contacts, relation="in", dest="bowl_1"):
    from refguard.runtime.users import Intent
    from refguard.scene import ObjectNode, Scene
    bowl = ObjectNode("bowl_1", "bowl", (0.5, 0.0, 0.03), (0.16, 0.16, 0.06), receptacle=True)
    plate = ObjectNode("plate_1", "plate", (0.5, 0.25, 0.01), (0.2, 0.2, 0.02), receptacle=True)
    held = ObjectNode("banana_1", "banana", (0.3, 0.0, 0.2), (0.18, 0.04, 0.04))
    before = Scene(objects=(bowl, plate, held), held="banana_1")
    placed = ObjectNode("banana_1", "banana", banana_pos, (0.18, 0.04, 0.04), yaw=0.3)
    after = Scene(objects=(bowl, plate, placed), extra={} if contacts is None else {"contacts": contacts})
    return rules.judge("place", relation, Intent("banana_1", dest), before, after)


def test_a_tipped_object_touching_the_bowl_is_in_it():
    # a banana lying across the bowl's floor: its upright box would poke below the bowl's
    # bottom, so the pose rule alone says "not in"; the contact says it is in
    tipped = (0.51, 0.01, 0.012)
    assert _judge_place(tipped, (("banana_1", "bowl_1"), ("bowl_1", "table"))) == rules.CORRECT
    assert _judge_place(tipped, None) == rules.LOW_LEVEL_FAILURE  # pose only (no contact physics)


def test_leaning_on_the_outside_or_beside_the_footprint_is_not_in():
    # leaning on the bowl from outside, on the table: the centre is not inside the bowl
    assert _judge_place((0.58, 0.0, 0.02), (("banana_1", "bowl_1"), ("banana_1", "table"))) == \
        rules.LOW_LEVEL_FAILURE
    assert _judge_place((0.62, 0.0, 0.05), (("banana_1", "bowl_1"),)) == rules.LOW_LEVEL_FAILURE  # on the rim, outside
    # in the bowl with a thin part through its floor onto the table (a physics artifact): in
    assert _judge_place((0.51, 0.01, 0.02), (("banana_1", "bowl_1"), ("banana_1", "table"))) == rules.CORRECT
    assert _judge_place((0.51, 0.01, 0.02), (("banana_1", "table"),)) == rules.LOW_LEVEL_FAILURE  # no bowl contact


def test_resting_on_a_fruit_that_is_in_the_bowl_is_in_and_the_wrong_support_is_a_switch():
    from refguard.scene import ObjectNode
    assert rules.rests_within(
        ObjectNode("b", "banana", (0.5, 0.0, 0.05), (0.18, 0.04, 0.04)),
        ObjectNode("bowl_1", "bowl", (0.5, 0.0, 0.03), (0.16, 0.16, 0.06), receptacle=True),
        (("a", "b"), ("a", "bowl_1")),
        (ObjectNode("a", "apple", (0.5, 0.0, 0.02), (0.07, 0.07, 0.07)),))
    # placed on the plate instead of in the bowl: an identity switch of the destination
    assert _judge_place((0.5, 0.25, 0.04), (("banana_1", "plate_1"), ("plate_1", "table"))) == rules.IDENTITY_SWITCH
    assert _judge_place((0.5, 0.25, 0.04), (("banana_1", "plate_1"),), relation="on", dest="plate_1") == rules.CORRECT

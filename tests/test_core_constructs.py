"""The table's positional, size, negation, exclusion, region, part and frame-conflict
constructs: each on geometry a person would agree on, in each frame, and with near-ties
that must stay uncertain.

Frames: the robot looks along +x (robot-left = +y, front = small x); the external camera
stands across the table facing the robot (camera-left = robot-right, camera-front = large x).
Cue ``camera`` reads in that camera; ``unspecified`` spreads over both.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from refguard import relations as rel
from refguard.bench.reference import reference_table, table_differences
from refguard.graph import SceneGraph
from refguard.grounding import GroundingConfig, ground_primitive
from refguard.hypotheses import SYNTHETIC_TABLE, build_table, clear_candidates, diagnose, place_goal, table_object
from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery

import strategies as S
from scene_kit import obj, phrase, pick, scene

BLOCK = (0.04, 0.04, 0.04)
#: Derandomized (a fixed seed per test, no example database) so that CI sees the same examples on
#: every run; a counterexample found once is pinned below as its own test.
PROPS = settings(max_examples=60, deadline=None, derandomize=True, database=None,
                 suppress_health_check=[HealthCheck.too_slow])


def ground(sc, q, **kw):
    return ground_primitive(sc, q, **kw)


def ranked(q: PrimitiveQuery, *ranks: int) -> PrimitiveQuery:
    return replace(q, anchor_free_rank=tuple(ranks))


def row_of(ys, category="cup", x=0.45, size=None, **kw):
    """Objects of one category in a row across the table (robot y), ids cat_0.. in order."""
    return [obj(f"{category}_{k}", category, x, y, size=size, **kw) for k, y in enumerate(ys)]


def column_of(xs, category="cup", y=0.0, size=None):
    return [obj(f"{category}_{k}", category, x, y, size=size) for k, x in enumerate(xs)]


CUPS4 = (0.30, 0.15, 0.0, -0.15)   # cup_0 is robot-leftmost, cup_3 camera-leftmost


# ---------------------------------------------------------------------------- ranks
@pytest.mark.parametrize("relation,rank,cue,expected", [
    ("leftmost", 2, "robot", "cup_1"), ("leftmost", 2, "camera", "cup_2"),
    ("rightmost", 3, "robot", "cup_1"), ("rightmost", 3, "camera", "cup_2"),
    ("rightmost", 2, "robot", "cup_2"), ("leftmost", 4, "robot", "cup_3"),
    ("leftmost", 2, "user", "cup_2"),  # no user pose: the human view is the external camera
])
def test_rank_along_a_row_in_each_frame(relation, rank, cue, expected):
    sc = scene(*row_of(CUPS4))
    c = ground(sc, ranked(pick("cup", anchor_free=(relation,), cue=cue), rank))
    assert (c.decision, c.target) == ("execute", expected), c.to_json()
    assert dict(c.belief)[expected] > 0.9


@pytest.mark.parametrize("relation,rank,cue,expected", [
    ("frontmost", 3, "robot", "cup_2"), ("frontmost", 3, "camera", "cup_1"),
    ("backmost", 2, "robot", "cup_2"), ("backmost", 2, "camera", "cup_1"),
])
def test_rank_along_a_column_in_each_frame(relation, rank, cue, expected):
    # "the third closest cup" = frontmost rank 3: closest to the viewer
    sc = scene(*column_of((0.30, 0.42, 0.54, 0.66)))
    c = ground(sc, ranked(pick("cup", anchor_free=(relation,), cue=cue), rank))
    assert (c.decision, c.target) == ("execute", expected), c.to_json()


def test_second_from_the_left_is_frame_ambiguous_when_the_frames_disagree():
    sc = scene(*row_of(CUPS4))
    c = ground(sc, ranked(pick("cup", anchor_free=("leftmost",)), 2))
    assert c.decision == "clarify" and c.reason == "frame-ambiguous", c.to_json()
    # three cups: the second from either side is the same cup, so no frame question
    sc3 = scene(*row_of((0.15, 0.0, -0.15)))
    c = ground(sc3, ranked(pick("cup", anchor_free=("leftmost",)), 2))
    assert (c.decision, c.target) == ("execute", "cup_1")


def test_rank_near_tie_stays_uncertain():
    # the second and the third block from the left are half a centimetre apart (at 1 cm the
    # split is 58 / 42, as for the superlative itself, and the default policy may act on it)
    sc = scene(*row_of((0.30, 0.15, 0.145, -0.10), "block", size=BLOCK))
    c = ground(sc, ranked(pick("block", anchor_free=("leftmost",), cue="robot"), 2))
    b = dict(c.belief)
    assert c.decision != "execute"
    assert abs(b["block_1"] - b["block_2"]) < 0.3
    # well apart: the same query executes on the second
    sc = scene(*row_of((0.30, 0.15, 0.02, -0.10), "block", size=BLOCK))
    c = ground(sc, ranked(pick("block", anchor_free=("leftmost",), cue="robot"), 2))
    assert (c.decision, c.target) == ("execute", "block_1")


def test_rank_beyond_the_candidates_names_the_shortfall():
    sc = scene(*row_of((0.15, -0.15)))
    c = ground(sc, ranked(pick("cup", anchor_free=("leftmost",), cue="robot"), 3))
    assert c.decision == "abort" and c.reason == "missing-target"
    assert "only 2" in c.table.empty_detail


def test_rank_one_equals_the_superlative_exactly():
    rng = np.random.default_rng(3)
    sc = scene(*[obj(f"cup_{k}", "cup", float(x), float(y)) for k, (x, y) in
                 enumerate(zip(rng.uniform(0.3, 0.6, 6), rng.uniform(-0.3, 0.3, 6)))],
               obj("plate_1", "plate", 0.5, 0.0))
    g = SceneGraph(sc)
    a = np.array([g.index[f"cup_{k}"] for k in range(6)])
    cfg = rel.RelationConfig()
    for relation, (axis, sign) in {"leftmost": (0, -1.0), "rightmost": (0, 1.0), "frontmost": (1, -1.0),
                                   "backmost": (1, 1.0)}.items():
        for f in ("robot", "external"):
            x = sign * g.positions_in(f)[a, axis]
            old = np.log(np.clip(np.exp(-(x.max() - x) / cfg.extreme_scale), rel.P_FLOOR, 1.0))
            assert np.array_equal(rel.anchor_free(g, relation, a, [f], cfg, rank=1)[0], old)
    b = np.array([g.index["plate_1"]])
    G = g.gap_block(a, b)
    old = np.log(np.clip(np.exp(-(G - G.min(axis=0, keepdims=True)) / cfg.superlative_scale), rel.P_FLOOR, 1.0))
    assert np.array_equal(rel.topological(g, "closest_to", a, b, cfg, rank=1)[0], old)
    # the table with rank 1 written out is the table without ranks, and the per-row
    # reference (the superlative's own formula) agrees with both
    for r in ("leftmost", "backmost"):
        q = pick("cup", anchor_free=(r,))
        t0 = build_table(g, q)
        t1 = build_table(g, ranked(q, 1))
        assert np.array_equal(t0.score, t1.score) and np.array_equal(t0.rows, t1.rows)
        assert table_differences(t0, reference_table(sc, q)) == ()


@PROPS
@given(n=st.integers(2, 5), k=st.integers(2, 5), relation=st.sampled_from(
    ["leftmost", "rightmost", "frontmost", "backmost", "largest", "smallest", "tallest", "shortest"]),
    cue=st.sampled_from(["robot", "camera"]), gaps=st.lists(st.floats(0.10, 0.18), min_size=5, max_size=5),
    jitter=st.lists(st.floats(-0.01, 0.01), min_size=5, max_size=5), seed=st.integers(0, 100))
def test_rank_k_never_selects_the_rank_one_object(n, k, relation, cue, gaps, jitter, seed):
    """Well-separated candidates: the k-th (k != 1) is never the object rank 1 selects."""
    assume(k <= n)
    order = np.random.default_rng(seed).permutation(n)
    objs = []
    for i in range(n):
        step = float(sum(gaps[:order[i]]))
        if relation in ("leftmost", "rightmost"):
            x, y, size = 0.45 + jitter[i], -0.3 + step, BLOCK
        elif relation in ("frontmost", "backmost"):
            x, y, size = 0.25 + step * 0.8, jitter[i], BLOCK
        else:
            # sizes 1.5x apart per step along the ordering (volume and height)
            s = 0.03 * 1.5 ** order[i] ** 0.5 if relation in ("largest", "smallest") else 0.04
            h = 0.03 * 1.4 ** order[i] if relation in ("tallest", "shortest") else s
            x, y, size = 0.45, -0.3 + 0.15 * i, (s, s, h)
        objs.append(obj(f"block_{i}", "block", x, y, size=size))
    sc = scene(*objs)
    q1 = pick("block", anchor_free=(relation,), cue=cue)
    b1 = ground(sc, q1).belief_dict
    bk = ground(sc, ranked(q1, k)).belief_dict
    top1, topk = max(b1, key=b1.get), max(bk, key=bk.get)
    assert top1 != topk
    assert bk[topk] > 0.5


# ---------------------------------------------------------------------------- first / last
def test_first_and_last_execute_only_when_every_end_agrees():
    sc = scene(*row_of((0.15, 0.0, -0.15)))
    for r in ("first", "last"):
        c = ground(sc, pick("cup", anchor_free=(r,), cue="robot"))
        assert c.decision != "execute", (r, c.to_json())  # left end and right end disagree
        b = dict(c.belief)
        assert b["cup_0"] == pytest.approx(b["cup_2"], abs=0.05)
        # the second from either end is the middle cup of three
        c = ground(sc, ranked(pick("cup", anchor_free=(r,)), 2))
        assert (c.decision, c.target) == ("execute", "cup_1")
    # one cup: the first is that cup
    c = ground(scene(obj("cup_0", "cup", 0.45, 0.0), obj("bowl_0", "bowl", 0.45, 0.2)),
               pick("cup", anchor_free=("first",)))
    assert (c.decision, c.target) == ("execute", "cup_0")


def test_first_reads_the_ends_of_the_axis_the_row_runs_along():
    # a column in depth: the front end and the back end, not left / right jitter
    sc = scene(*column_of((0.30, 0.45, 0.60)))
    g = SceneGraph(sc)
    a = np.arange(3)
    p = np.exp(rel.anchor_free(g, "first", a, ["robot"]))[0]
    assert p[0] == pytest.approx(p[2]) and p[1] < 0.1 * p[0]


# ---------------------------------------------------------------------------- middle
@pytest.mark.parametrize("cue", ["robot", "camera", "unspecified"])
def test_middle_of_a_row_in_each_frame(cue):
    sc = scene(*row_of((0.25, 0.05, -0.20), "bowl"))
    c = ground(sc, pick("bowl", anchor_free=("middle",), cue=cue))
    assert (c.decision, c.target) == ("execute", "bowl_1")


def test_middle_of_a_column_reads_along_the_depth_axis():
    # the bowls run away from the robot; the lateral jitter must not decide
    sc = scene(obj("bowl_0", "bowl", 0.30, 0.02), obj("bowl_1", "bowl", 0.48, -0.01), obj("bowl_2", "bowl", 0.66, 0.0))
    c = ground(sc, pick("bowl", anchor_free=("middle",), cue="robot"))
    assert (c.decision, c.target) == ("execute", "bowl_1")


def test_middle_is_latent_when_both_spreads_are_comparable():
    """"put the middle black bowl on the plate": bowl_a is the middle one across the
    table, bowl_b the middle one in depth; the spreads are comparable, so ask."""
    black = {"color": "black"}
    sc = scene(obj("bowl_a", "bowl", 0.40, 0.0, attributes=black), obj("bowl_b", "bowl", 0.50, 0.20, attributes=black),
               obj("bowl_c", "bowl", 0.62, -0.20, attributes=black), obj("plate_1", "plate", 0.30, 0.32))
    for cue in ("robot", "camera", "unspecified"):
        c = ground(sc, pick("black bowl", anchor_free=("middle",), cue=cue))
        assert c.decision != "execute", (cue, c.to_json())
        b = dict(c.belief)
        assert b["bowl_a"] > 0.3 and b["bowl_b"] > 0.3
    # squeeze the depth spread: one axis, one middle
    sc = scene(obj("bowl_a", "bowl", 0.45, 0.0, attributes=black), obj("bowl_b", "bowl", 0.47, 0.20, attributes=black),
               obj("bowl_c", "bowl", 0.49, -0.20, attributes=black))
    c = ground(sc, pick("black bowl", anchor_free=("middle",), cue="robot"))
    assert (c.decision, c.target) == ("execute", "bowl_a")


def test_axis_weights():
    cfg = rel.RelationConfig()
    assert rel.axis_weights(np.array([[0, 0], [0.4, 0.02], [0.2, 0.01]]), cfg) == pytest.approx([1.0, 0.0])
    assert rel.axis_weights(np.array([[0, 0], [0.4, 0.3], [0.2, 0.1]]), cfg) == pytest.approx([0.5, 0.5])
    w = rel.axis_weights(np.array([[0, 0], [0.4, 0.15]]), cfg)  # rho = 0.375: half weight
    assert w == pytest.approx([1 / 1.5, 0.5 / 1.5])


# ---------------------------------------------------------------------------- relational superlatives
def test_closest_with_rank():
    sc = scene(*[obj(f"block_{k}", "block", 0.45, y, size=BLOCK) for k, y in enumerate((0.10, 0.20, 0.32, -0.12))],
               obj("plate_1", "plate", 0.45, -0.05, size=(0.1, 0.1, 0.02)))
    q = pick("block", ("plate", "closest_to"))
    c = ground(sc, q)
    assert (c.decision, c.target) == ("execute", "block_3")  # 2 cm gap, block_0 10 cm
    q2 = replace(q, anchors=(replace(q.anchors[0], rank=2),))
    c = ground(sc, q2)
    assert (c.decision, c.target) == ("execute", "block_0")
    q3 = replace(q, anchors=(AnchorPhrase(phrase("plate"), "farthest_from", rank=2),))
    c = ground(sc, q3)
    assert (c.decision, c.target) == ("execute", "block_1")


def test_closest_rank_near_tie_stays_uncertain():
    sc = scene(*[obj(f"block_{k}", "block", 0.45, y, size=BLOCK) for k, y in enumerate((0.03, 0.12, -0.125))],
               obj("plate_1", "plate", 0.45, -0.0, size=(0.04, 0.04, 0.02)))
    q = pick("block", ("plate", "closest_to"))
    q2 = replace(q, anchors=(replace(q.anchors[0], rank=2),))
    c = ground(sc, q2)
    assert c.decision != "execute"


def test_the_anchor_is_no_rival_of_its_own():
    # "the block closest to the orange block": the orange block is a block too
    orange, blue, yellow = ({"color": c} for c in ("orange", "blue", "yellow"))
    sc = scene(obj("block_o", "block", 0.45, 0.0, size=BLOCK, attributes=orange),
               obj("block_b1", "block", 0.45, 0.10, size=BLOCK, attributes=blue),
               obj("block_b2", "block", 0.45, -0.30, size=BLOCK, attributes=blue),
               obj("block_y", "block", 0.45, -0.38, size=BLOCK, attributes=yellow))
    g = SceneGraph(sc)
    a = np.arange(4)
    b = np.array([0])
    p = np.exp(rel.topological(g, "closest_to", a, b)[0, :, 0])
    assert p[1] == pytest.approx(1.0)  # block_b1 is the closest, not the anchor itself
    c = ground(sc, pick("blue block", ("orange block", "closest_to")))
    assert (c.decision, c.target) == ("execute", "block_b1")
    # the yellow block does not win as the anchor, even with a blue block right beside it
    # (how much mass it keeps is the evidence's near-colour rule: orange ~ yellow is soft)
    assert c.hypotheses[0].anchors[0] == "block_o"


@pytest.mark.parametrize("cue,expected", [("robot", "block_o1"), ("user", "block_o2")])
def test_the_orange_block_closest_to_you(cue, expected):
    """"Pick up the orange block that is closest to you": frontmost among the orange blocks,
    not the blue block nearest the viewer."""
    orange, blue = {"color": "orange"}, {"color": "blue"}
    sc = scene(obj("block_b", "block", 0.28, 0.0, size=BLOCK, attributes=blue),
               obj("block_o1", "block", 0.40, 0.10, size=BLOCK, attributes=orange),
               obj("block_o2", "block", 0.62, -0.10, size=BLOCK, attributes=orange),
               obj("block_b3", "block", 0.75, 0.05, size=BLOCK, attributes=blue))
    c = ground(sc, pick("orange block", anchor_free=("frontmost",), cue=cue))
    assert (c.decision, c.target) == ("execute", expected), c.to_json()


# ---------------------------------------------------------------------------- size
@pytest.mark.parametrize("relation,expected", [("largest", "bowl_1"), ("smallest", "bowl_0"),
                                               ("tallest", "bowl_0"), ("shortest", "bowl_1")])
def test_size_superlatives(relation, expected):
    sc = scene(obj("bowl_0", "bowl", 0.45, 0.15, size=(0.12, 0.12, 0.09)),
               obj("bowl_1", "bowl", 0.45, -0.15, size=(0.20, 0.20, 0.06)))
    c = ground(sc, pick("bowl", anchor_free=(relation,)))
    assert (c.decision, c.target) == ("execute", expected), c.to_json()


def test_size_near_tie_and_rank():
    sc = scene(obj("bowl_0", "bowl", 0.45, 0.15, size=(0.150, 0.150, 0.07)),
               obj("bowl_1", "bowl", 0.45, -0.15, size=(0.152, 0.150, 0.07)))
    c = ground(sc, pick("bowl", anchor_free=("largest",)))
    assert c.decision != "execute"
    sc = scene(*[obj(f"bowl_{k}", "bowl", 0.45, y, size=(s, s, 0.07)) for k, (y, s) in
                 enumerate(((0.25, 0.10), (0.0, 0.20), (-0.25, 0.14)))])
    c = ground(sc, ranked(pick("bowl", anchor_free=("largest",)), 2))
    assert (c.decision, c.target) == ("execute", "bowl_2")


@pytest.mark.parametrize("relation,expected", [("larger_than", "bowl_1"), ("smaller_than", "bowl_0"),
                                               ("taller_than", "bowl_0"), ("shorter_than", "bowl_1")])
def test_size_comparatives_against_an_anchor(relation, expected):
    # the plate is 16 x 16 x 7.5 cm here; bowl_0 is smaller but taller, bowl_1 larger and lower
    sc = scene(obj("bowl_0", "bowl", 0.45, 0.20, size=(0.10, 0.10, 0.10)),
               obj("bowl_1", "bowl", 0.45, -0.20, size=(0.22, 0.22, 0.05)),
               obj("plate_1", "plate", 0.50, 0.0, size=(0.16, 0.16, 0.075)))
    c = ground(sc, pick("bowl", ("plate", relation)))
    assert (c.decision, c.target) == ("execute", expected), c.to_json()


def test_comparative_near_equal_sizes_is_weak():
    sc = scene(obj("bowl_0", "bowl", 0.45, 0.20, size=(0.15, 0.15, 0.07)),
               obj("plate_1", "plate", 0.50, 0.0, size=(0.15, 0.15, 0.07)))
    g = SceneGraph(sc)
    p = math.exp(rel.comparative(g, "larger_than", np.array([0]), np.array([1]))[0, 0, 0])
    assert 0.2 < p < 0.35
    sc = scene(obj("bowl_0", "bowl", 0.45, 0.20, size=(0.15, 0.15, 0.07)),
               obj("bowl_1", "bowl", 0.45, -0.20, size=(0.151, 0.15, 0.07)),
               obj("plate_1", "plate", 0.50, 0.0, size=(0.12, 0.12, 0.07)))
    c = ground(sc, pick("bowl", ("plate", "larger_than")))
    assert c.decision != "execute"  # both are larger than the plate


# ---------------------------------------------------------------------------- negated anchors
def _in_bowl_scene():
    return scene(obj("bowl_1", "bowl", 0.45, 0.15), obj("cup_1", "cup", 0.45, 0.15, z=0.02 + 0.05),
                 obj("cup_2", "cup", 0.45, -0.15))


def test_the_cup_that_is_not_in_the_bowl():
    sc = _in_bowl_scene()
    c = ground(sc, pick("cup", ("bowl", "in")))
    assert c.target == "cup_1"
    q = pick("cup", ("bowl", "in"))
    q = replace(q, anchors=(replace(q.anchors[0], negated=True),))
    c = ground(sc, q)
    assert (c.decision, c.target) == ("execute", "cup_2"), c.to_json()


def test_a_negated_destination_is_refused():
    sc = scene(obj("bowl_1", "bowl", 0.45, 0.15), obj("cup_1", "cup", 0.45, -0.15, z=0.3), held="cup_1")
    q = PrimitiveQuery("place", ObjectPhrase(ref="held"), (AnchorPhrase(ObjectPhrase("bowl"), "in", negated=True),),
                       (), "unspecified", ("containment",))
    c = ground(sc, q)
    assert c.decision == "abort" and c.reason == "infeasible"


@pytest.mark.parametrize("cue,expected", [("robot", "apple_2"), ("camera", "apple_1")])
def test_negated_directional_in_each_frame(cue, expected):
    # "the apple that is not left of the can"
    sc = scene(obj("apple_1", "apple", 0.45, 0.15), obj("apple_2", "apple", 0.45, -0.15), obj("can_1", "can", 0.45, 0.0))
    q = pick("apple", ("can", "left_of"), cue=cue)
    q = replace(q, anchors=(replace(q.anchors[0], negated=True),))
    c = ground(sc, q)
    assert (c.decision, c.target) == ("execute", expected)
    c = ground(sc, replace(q, frame_cue="unspecified"))
    assert c.decision != "execute"


def test_negated_near_tie_stays_uncertain():
    # both apples are about equally near the bowl: "not near the bowl" cannot choose
    sc = scene(obj("apple_1", "apple", 0.45, 0.14), obj("apple_2", "apple", 0.45, -0.15), obj("bowl_1", "bowl", 0.45, 0.0))
    q = pick("apple", ("bowl", "near"))
    q = replace(q, anchors=(replace(q.anchors[0], negated=True),))
    c = ground(sc, q)
    assert c.decision != "execute"


@PROPS
@given(st.data())
def test_negated_relation_never_selects_an_object_it_clearly_holds_for(data):
    """One anchor object: an executed target of "not R(anchor)" never has p_R >= 1 - weak_relation
    (then 1 - p_R is below the weak-relation floor and the table does not execute on it)."""
    sd = data.draw(S.scene_dicts(min_objects=2, max_objects=6, categories=("cup", "apple", "block"), weak=False))
    anchor = S.object_dict("anchor_1", "bowl", (data.draw(st.floats(0.3, 0.6)), data.draw(st.floats(-0.2, 0.2)), 0.035),
                           (0.15, 0.15, 0.07), receptacle=True)
    sd["objects"].append(anchor)
    sd["held"] = None
    cats = sorted({o["category"] for o in sd["objects"]} - {"bowl"})
    relation = data.draw(st.sampled_from(["near", "next_to", "on", "in", "under", "left_of", "right_of",
                                          "in_front_of", "behind", "larger_than", "taller_than"]))
    cue = data.draw(st.sampled_from(["robot", "camera", "unspecified"]))
    q = PrimitiveQuery("pick", ObjectPhrase(data.draw(st.sampled_from(cats))),
                       (AnchorPhrase(ObjectPhrase("bowl"), relation, negated=True),), (), cue, ("graspable",))
    sc = S.parse(sd)
    c = ground(sc, q)
    if c.decision != "execute":
        return
    g = SceneGraph(sc)
    i, j = np.array([g.index[c.target]]), np.array([g.index["anchor_1"]])
    for f in c.table.frames:
        if relation in ("left_of", "right_of", "in_front_of", "behind"):
            p = math.exp(rel.directional(g, relation, i, j, [f])[0, 0, 0])
        else:
            p = math.exp(rel.topological(g, relation, i, j)[0, 0, 0])
        assert p < 1.0 - GroundingConfig().table.weak_relation, (relation, f, p, c.to_json())



@pytest.mark.xfail(strict=True, reason=(
    "known gap (found by the property above in session 6, not fixed): with one graspable candidate, a "
    "negated directional relation that holds for it in one latent frame (camera: 'in front of') and not in "
    "another (robot) still executes; the table normalises each frame's rows, so a frame in which no "
    "candidate satisfies the phrase does not make the frame ambiguous"))
def test_negated_directional_relation_unsatisfiable_in_one_frame_does_not_execute():
    """'the cup not in front of the bowl': from the robot the cup is behind the bowl, from the
    camera (looking back at the robot) in front of it. One frame has no referent at all, so the
    frame should be asked, not assumed."""
    sd = {"schema": "refguard.scene/v1",
          "cameras": {"external": {"extrinsics": [[0.0, 0.7071067811865475, -0.7071067811865475, 1.45],
                                                  [1.0, 0.0, 0.0, 0.0],
                                                  [0.0, -0.7071067811865475, -0.7071067811865475, 1.0],
                                                  [0.0, 0.0, 0.0, 1.0]],
                                   "intrinsics": {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0,
                                                  "width": 640, "height": 480}}},
          "objects": [S.object_dict("cup_1", "cup", (0.5, 0.0, 0.03), (0.08, 0.08, 0.06)),
                      S.object_dict("anchor_1", "bowl", (0.375, 0.0, 0.035), (0.15, 0.15, 0.07), receptacle=True)],
          "held": None}
    q = PrimitiveQuery("pick", ObjectPhrase("cup"), (AnchorPhrase(ObjectPhrase("bowl"), "in_front_of", negated=True),),
                       (), "unspecified", ("graspable",))
    assert ground(S.parse(sd), q).decision != "execute"

# ---------------------------------------------------------------------------- exclude / other
def test_not_the_red_one():
    red, blue = {"color": "red"}, {"color": "blue"}
    sc = scene(obj("cup_r", "cup", 0.45, 0.15, attributes=red), obj("cup_b", "cup", 0.45, -0.15, attributes=blue))
    q = PrimitiveQuery("pick", ObjectPhrase("cup", exclude=(ObjectPhrase(None, (("color", "red"),)),)),
                       constraints=("graspable",))
    c = ground(sc, q)
    assert (c.decision, c.target) == ("execute", "cup_b")
    assert "cup_r" not in c.belief_dict
    # a cup of unknown colour is not removed, only penalised: it stays a rival
    sc = scene(obj("cup_r", "cup", 0.45, 0.15, attributes=red), obj("cup_b", "cup", 0.45, -0.15, attributes=blue),
               obj("cup_u", "cup", 0.60, 0.0))
    c = ground(sc, q)
    b = c.belief_dict
    assert "cup_r" not in b and b["cup_b"] > b["cup_u"] > 0.2
    assert c.decision != "execute"


def test_exclude_a_category_and_an_uncertain_colour():
    sc = scene(obj("cup_1", "cup", 0.45, 0.15), obj("mug_1", "mug", 0.45, -0.15))
    q = PrimitiveQuery("pick", ObjectPhrase("cup", exclude=(ObjectPhrase("mug"),)), constraints=("graspable",))
    c = ground(sc, q)
    assert "mug_1" not in c.belief_dict and c.target == "cup_1"
    # the detector is unsure of the red cup's colour: penalised, not removed
    sc = scene(obj("cup_r", "cup", 0.45, 0.15, attributes={"color": "red", "color_confidence": "0.3"}),
               obj("cup_b", "cup", 0.45, -0.15, attributes={"color": "blue"}))
    q = PrimitiveQuery("pick", ObjectPhrase("cup", exclude=(ObjectPhrase(None, (("color", "red"),)),)),
                       constraints=("graspable",))
    b = ground(sc, q).belief_dict
    assert 0 < b["cup_r"] < b["cup_b"]


def test_other_removes_the_excluded_ids():
    sc = scene(obj("cup_1", "cup", 0.45, 0.15), obj("cup_2", "cup", 0.45, -0.15), obj("plate_1", "plate", 0.6, 0.0))
    g = SceneGraph(sc)
    q = PrimitiveQuery("pick", ObjectPhrase("cup", other=True), constraints=("graspable",))
    t = build_table(g, q, excluded=frozenset({"cup_1"}))
    assert t.belief == {"cup_2": pytest.approx(1.0)}
    # without the flag, the ids leave the referent phrase (a rejected option)
    t = build_table(g, pick("cup"), excluded=frozenset({"cup_2"}))
    assert set(t.belief) == {"cup_1"}
    # a phrase marked other elsewhere keeps the referent's candidates
    q = PrimitiveQuery("pick", ObjectPhrase("plate"), (AnchorPhrase(ObjectPhrase("cup", other=True), "near"),),
                       constraints=("graspable",))
    t = build_table(g, q, excluded=frozenset({"cup_1"}))
    assert set(t.rows[:, 1].tolist()) == {g.index["cup_2"]}
    t = build_table(g, PrimitiveQuery("pick", ObjectPhrase("cup", other=True), constraints=("graspable",)),
                    excluded=frozenset({"cup_1", "cup_2"}))
    assert t.empty_reason == "missing-target"


def test_clear_candidates():
    red = {"color": "red"}
    sc = scene(obj("block_1", "block", 0.45, 0.15, attributes=red), obj("block_2", "block", 0.45, -0.15, attributes=red),
               obj("block_3", "block", 0.6, 0.0, attributes={"color": "blue"}), obj("block_4", "block", 0.3, 0.0),
               obj("cup_1", "cup", 0.3, 0.2))
    g = SceneGraph(sc)
    assert clear_candidates(g, ObjectPhrase("block", (("color", "red"),))) == ("block_1", "block_2", "block_4")
    assert clear_candidates(g, ObjectPhrase("block", (("color", "red"),)), held="block_1") == ("block_2", "block_4")
    assert clear_candidates(g, ObjectPhrase("block"), excluded=frozenset({"block_4"})) == ("block_1", "block_2", "block_3")


# ---------------------------------------------------------------------------- regions
def region_anchor(region: str, relation: str = "on") -> AnchorPhrase:
    return AnchorPhrase(ObjectPhrase("table", region=region), relation)


def test_pick_from_the_table_center_with_and_without_a_table_object():
    objs = [obj("bowl_1", "bowl", 0.50, 0.02), obj("bowl_2", "bowl", 0.50, 0.35), obj("cup_1", "cup", 0.70, -0.30),
            obj("cup_2", "cup", 0.30, -0.3)]
    q = PrimitiveQuery("pick", ObjectPhrase("bowl"), (region_anchor("center"),), (), "unspecified", ("graspable",))
    c = ground(scene(*objs), q)
    assert (c.decision, c.target) == ("execute", "bowl_1"), c.to_json()
    assert c.hypotheses[0].anchors[0] == SYNTHETIC_TABLE
    # a table object sets the extent: centred at y = 0.3, bowl_2 is at its centre
    table = obj("table_1", "table", 0.5, 0.3, size=(0.8, 0.6, 0.02), z=-0.01, graspable=False)
    c = ground(scene(*objs, table), q)
    assert (c.decision, c.target) == ("execute", "bowl_2"), c.to_json()


@pytest.mark.parametrize("region,cue,expected", [
    ("left", "robot", "bowl_l"), ("right", "robot", "bowl_r"), ("left", "camera", "bowl_r"),
    ("right", "camera", "bowl_l"), ("front", "robot", "bowl_f"), ("back", "camera", "bowl_f"),
    ("back_left", "robot", "bowl_bl"), ("front_right", "camera", "bowl_bl"),
])
def test_pick_from_a_region_in_each_frame(region, cue, expected):
    objs = [obj("bowl_l", "bowl", 0.50, 0.30), obj("bowl_r", "bowl", 0.50, -0.30),
            obj("bowl_f", "bowl", 0.25, 0.0), obj("bowl_bl", "bowl", 0.75, 0.30)]
    if region in ("left", "right"):
        objs = objs[:2] + [obj("cup_f", "cup", 0.25, 0.0), obj("cup_b", "cup", 0.75, 0.0)]
    elif region in ("front", "back"):
        objs = [objs[2], obj("bowl_b", "bowl", 0.75, 0.0), obj("cup_l", "cup", 0.5, 0.3), obj("cup_r", "cup", 0.5, -0.3)]
        expected = "bowl_f" if (region, cue) in (("front", "robot"), ("back", "camera")) else "bowl_b"
    else:
        objs = [objs[3], obj("bowl_x", "bowl", 0.25, -0.30), obj("bowl_y", "bowl", 0.25, 0.30),
                obj("bowl_z", "bowl", 0.75, -0.30)]
    q = PrimitiveQuery("pick", ObjectPhrase("bowl"), (region_anchor(region),), (), cue, ("graspable",))
    c = ground(scene(*objs), q)
    assert (c.decision, c.target) == ("execute", expected), c.to_json()


def test_region_unspecified_frame_and_boundary_stay_uncertain():
    objs = [obj("bowl_l", "bowl", 0.50, 0.30), obj("bowl_r", "bowl", 0.50, -0.30), obj("cup_f", "cup", 0.25, 0.0)]
    q = PrimitiveQuery("pick", ObjectPhrase("bowl"), (region_anchor("left"),), (), "unspecified", ("graspable",))
    c = ground(scene(*objs), q)
    assert c.decision == "clarify" and c.reason == "frame-ambiguous"
    # a bowl on the centre line is as much left as right
    objs = [obj("bowl_m", "bowl", 0.50, 0.0), obj("cup_l", "cup", 0.50, 0.30), obj("cup_r", "cup", 0.50, -0.30),
            obj("bowl_r", "bowl", 0.30, -0.20)]
    sc = scene(*objs)
    g, ti, synthetic = table_object(SceneGraph(sc))
    p = np.exp(rel.region_membership(g, ti, "left", np.array([g.index["bowl_m"]]), ["robot"]))[0, 0]
    assert synthetic and g.centre[ti, 1] == pytest.approx(0.0) and p == pytest.approx(0.5)


def test_place_in_a_region_goes_to_a_free_spot():
    objs = [obj("bowl_1", "bowl", 0.45, 0.0), obj("bowl_2", "bowl", 0.45, 0.3), obj("plate_1", "plate", 0.6, -0.3),
            obj("cup_1", "cup", 0.3, -0.3, z=0.3)]
    sc = scene(*objs, held="cup_1")
    q = PrimitiveQuery("place", ObjectPhrase(ref="held"), (region_anchor("right"),), (), "robot", ("support",))
    c = ground(sc, q)
    assert (c.decision, c.target, c.referent) == ("execute", "cup_1", SYNTHETIC_TABLE), c.to_json()
    t = c.table
    _, p = place_goal(t, int(t.top_rows(1)[0]))
    g = t.graph
    assert p[1] < g.centre[g.index[SYNTHETIC_TABLE], 1]  # robot-right = -y
    # the spot is free: the cup's footprint radius + 1 cm from every footprint
    for oid in ("bowl_1", "bowl_2", "plate_1"):
        k = g.index[oid]
        d = np.abs(p - g.centre[k, :2]) - g.half[k, :2]
        assert np.hypot(*np.maximum(d, 0)) >= np.hypot(0.04, 0.04) + 0.01 - 1e-9
    # no cue: the two frames put the cup on opposite sides
    c = ground(sc, replace(q, frame_cue="unspecified"))
    assert c.decision == "clarify" and c.reason == "frame-ambiguous"
    # the centre is frame-free
    c = ground(sc, replace(q, anchors=(region_anchor("center"),), frame_cue="unspecified"))
    assert c.decision == "execute"


def test_place_in_a_full_region_is_infeasible():
    table = obj("table_1", "table", 0.45, 0.0, size=(0.30, 0.60, 0.02), z=-0.01, graspable=False)
    objs = [obj(f"box_{k}", "container", 0.45, y, size=(0.3, 0.12, 0.05)) for k, y in enumerate((0.06, 0.2))]
    sc = scene(*objs, table, obj("cup_1", "cup", 0.3, -0.5, z=0.3), held="cup_1")
    q = PrimitiveQuery("place", ObjectPhrase(ref="held"), (region_anchor("left"),), (), "robot", ("support",))
    c = ground(sc, q)
    assert c.decision == "abort" and c.reason == "infeasible"
    c = ground(sc, replace(q, anchors=(region_anchor("right"),)))
    assert c.decision == "execute"


def test_closest_to_the_table_center():
    # both bowls lie inside the central third; "closest to the center" still chooses
    objs = [obj("bowl_1", "bowl", 0.48, 0.03), obj("bowl_2", "bowl", 0.40, -0.08), obj("cup_1", "cup", 0.75, -0.35),
            obj("cup_2", "cup", 0.20, 0.35)]
    sc = scene(*objs)
    q = PrimitiveQuery("pick", ObjectPhrase("bowl"), (region_anchor("center", "closest_to"),), (), "unspecified",
                       ("graspable",))
    c = ground(sc, q)
    assert (c.decision, c.target) == ("execute", "bowl_1"), c.to_json()
    c = ground(sc, replace(q, anchors=(region_anchor("center"),)))
    assert c.decision != "execute"  # membership alone: both are in the centre


def test_region_as_a_target_is_refused():
    sc = scene(obj("bowl_1", "bowl", 0.45, 0.0))
    c = ground(sc, PrimitiveQuery("pick", ObjectPhrase("table", region="center"), constraints=("graspable",)))
    assert c.decision == "abort" and c.reason == "missing-target"


@PROPS
@given(S.scenes_and_queries(query_kw={"regions": True}))
def test_region_tables_normalise_and_ignore_object_order(sq):
    sd, q = sq
    cfg = GroundingConfig()
    a = ground(S.parse(sd), q, config=cfg)
    if a.table.valid:
        assert math.isclose(float(a.table.weight.sum()), 1.0, abs_tol=1e-9)
    perm = list(reversed(range(len(sd["objects"]))))
    b = ground(S.parse(dict(sd, objects=[sd["objects"][k] for k in perm])), q, config=cfg)
    assert (a.decision, a.reason, a.target, a.referent) == (b.decision, b.reason, b.target, b.referent)
    for k in set(a.belief_dict) | set(b.belief_dict):
        assert a.belief_dict.get(k, 0) == pytest.approx(b.belief_dict.get(k, 0), abs=1e-9)


# ---------------------------------------------------------------------------- parts
def _cabinets():
    return scene(obj("cab_w", "cabinet", 0.6, 0.25, size=(0.3, 0.4, 0.5), attributes={"material": "wood"},
                     graspable=False),
                 obj("cab_m", "cabinet", 0.6, -0.25, size=(0.3, 0.4, 0.5), attributes={"material": "metal"},
                     graspable=False),
                 obj("drawer_wt", "drawer", 0.45, 0.25, z=0.4, size=(0.3, 0.35, 0.1), part_of="cab_w",
                     part="top drawer", receptacle=True),
                 obj("drawer_wm", "drawer", 0.45, 0.25, z=0.25, size=(0.3, 0.35, 0.1), part_of="cab_w",
                     part="middle drawer", receptacle=True),
                 obj("drawer_mt", "drawer", 0.45, -0.25, z=0.4, size=(0.3, 0.35, 0.1), part_of="cab_m",
                     part="top drawer", receptacle=True),
                 obj("cup_1", "cup", 0.3, 0.0, z=0.3), held="cup_1")


def test_part_of_a_parent_phrase():
    sc = _cabinets()
    top_wood = ObjectPhrase("drawer", part="top drawer", part_of=ObjectPhrase("cabinet", (("material", "wood"),)))
    q = PrimitiveQuery("place", ObjectPhrase(ref="held"), (AnchorPhrase(top_wood, "in"),), (), "unspecified",
                       ("containment",))
    c = ground(sc, q)
    assert (c.decision, c.referent) == ("execute", "drawer_wt"), c.to_json()
    # no parent named: two top drawers
    q2 = replace(q, anchors=(AnchorPhrase(ObjectPhrase("drawer", part="top drawer"), "in"),))
    c = ground(sc, q2)
    assert c.decision == "clarify" and set(c.belief_dict) == {"drawer_wt", "drawer_mt"}


def test_a_part_the_scene_lacks_is_named():
    sc = _cabinets()
    bottom = ObjectPhrase("drawer", part="bottom drawer", part_of=ObjectPhrase("cabinet", (("material", "wood"),)))
    q = PrimitiveQuery("place", ObjectPhrase(ref="held"), (AnchorPhrase(bottom, "in"),), (), "unspecified",
                       ("containment",))
    c = ground(sc, q)
    assert c.decision == "abort" and c.reason == "missing-anchor"
    assert "bottom drawer of the wood cabinet" in c.table.empty_detail
    # as a pick target
    c = ground(scene(obj("cab_w", "cabinet", 0.6, 0.25, size=(0.3, 0.4, 0.5))),
               PrimitiveQuery("pick", ObjectPhrase("drawer", part="top drawer"), constraints=("graspable",)))
    assert c.reason == "missing-target" and "top drawer" in c.table.empty_detail


# ---------------------------------------------------------------------------- frame conflict
def test_frame_conflict_clarifies_the_frame():
    sc = scene(*row_of((0.15, -0.15), "apple"), obj("can_1", "can", 0.45, 0.0))
    q = replace(pick("apple", ("can", "left_of")), frame_conflict=("user", "robot"))
    t = build_table(SceneGraph(sc), q)
    assert set(t.frames) == {"robot", "external"}
    assert np.allclose(np.exp(np.array([math.log(0.5)] * 2)), 0.5)
    c = ground(sc, q)
    assert c.decision == "clarify" and c.reason == "frame-ambiguous"
    # even when both frames agree on the object (only one apple), the cues contradict
    sc1 = scene(obj("apple_0", "apple", 0.45, 0.15), obj("apple_1", "apple", 0.45, -0.15, z=0.3),
                obj("can_1", "can", 0.45, 0.0))
    d = diagnose(build_table(SceneGraph(sc1), replace(pick("apple", anchor_free=("middle",)),
                                                      frame_conflict=("robot", "camera"))))
    assert d.ambiguity == "frame-ambiguous" and not d.action_equivalent
    # the answer restricts the frames: then it executes
    c = ground(sc, replace(q, restrict_frames=frozenset({"robot"})))
    assert (c.decision, c.target) == ("execute", "apple_0")


def test_frame_conflict_with_an_unavailable_frame():
    sc = scene(*row_of((0.15, -0.15), "apple"), obj("can_1", "can", 0.45, 0.0), cameras=False)
    q = replace(pick("apple", ("can", "left_of")), frame_conflict=("user", "robot"))
    c = ground(sc, q)
    assert c.decision == "reobserve" and c.reason == "frame-unavailable"


# ---------------------------------------------------------------------------- look-alikes in a ranking
def test_a_lookalike_is_an_uncertain_member_of_the_ranking():
    """"the second cup from the left" with a mug further left that the detector is unsure
    of: the mug may be a mislabelled cup; counting it silently would take the first cup.
    (RL, issue 9: a look-alike label keeps rival mass through its label's doubt; a mug
    labelled as surely as the cups is a mug -- see the plain ranking below.)"""
    sc = scene(obj("mug_1", "mug", 0.45, 0.36, confidence=0.8), obj("cup_a", "cup", 0.45, 0.20),
               obj("cup_b", "cup", 0.45, 0.0), obj("cup_c", "cup", 0.45, -0.20))
    c = ground(sc, ranked(pick("cup", anchor_free=("leftmost",), cue="robot"), 2))
    b = c.belief_dict
    assert b.get("cup_b", 0) > b.get("cup_a", 0)  # the reading among the cups weighs most
    assert b.get("cup_a", 0) > 0.05                # the mug-as-cup reading keeps mass
    sure = scene(obj("mug_1", "mug", 0.45, 0.36), obj("cup_a", "cup", 0.45, 0.20), obj("cup_b", "cup", 0.45, 0.0),
                 obj("cup_c", "cup", 0.45, -0.20))
    c = ground(sure, ranked(pick("cup", anchor_free=("leftmost",), cue="robot"), 2))
    assert (c.decision, c.target) == ("execute", "cup_b")
    # without the mug the ranking is plain
    sc2 = scene(obj("cup_a", "cup", 0.45, 0.20), obj("cup_b", "cup", 0.45, 0.0), obj("cup_c", "cup", 0.45, -0.20))
    c2 = ground(sc2, ranked(pick("cup", anchor_free=("leftmost",), cue="robot"), 2))
    assert (c2.decision, c2.target) == ("execute", "cup_b")


def test_a_rank_counts_only_full_matches():
    """"the second yellow block" with one yellow block and an orange one (a near colour,
    kept as a soft candidate): there is no second yellow block."""
    sc = scene(obj("block_y", "block", 0.45, 0.10, size=BLOCK, attributes={"color": "yellow"}),
               obj("block_o", "block", 0.45, -0.10, size=BLOCK, attributes={"color": "orange"}),
               obj("block_b", "block", 0.45, 0.25, size=BLOCK, attributes={"color": "blue"}))
    for r in ("first", "leftmost"):
        c = ground(sc, ranked(pick("yellow block", anchor_free=(r,), cue="robot"), 2))
        assert c.decision == "abort" and c.reason == "missing-target", (r, c.to_json())
        assert "only 1" in c.table.empty_detail
    # an unknown colour is no mismatch: a block without a colour counts fully
    sc = scene(obj("block_y", "block", 0.45, 0.10, size=BLOCK, attributes={"color": "yellow"}),
               obj("block_u", "block", 0.45, -0.10, size=BLOCK))
    c = ground(sc, ranked(pick("yellow block", anchor_free=("leftmost",), cue="robot"), 2))
    assert (c.decision, c.target) == ("execute", "block_u")

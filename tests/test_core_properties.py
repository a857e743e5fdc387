"""Property tests of the grounding core (hypothesis).

Each property draws valid scenes (``tests/strategies.py``) and primitive queries built
directly as :class:`PrimitiveQuery` values, grounds them with
:func:`refguard.grounding.ground_primitive`, and checks an invariant the paper or
``interfaces.md`` promises: weights normalise, object order is irrelevant, far distractors
are irrelevant, a mirror-symmetric scene never licenses a directional action under an
unspecified frame, exact ties never execute, frame transforms invert, the belief
statistics stay in range, beliefs only cover candidates, and early commitment always
commits.
"""

from __future__ import annotations

import json
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from refguard import frames
from refguard.evidence import default_matcher, object_evidence
from refguard.grounding import GroundingConfig, ground_primitive
from refguard.hypotheses import belief_stats
from refguard.graph import SceneGraph
from refguard.language.query import ANCHOR_FREE, AnchorPhrase, ObjectPhrase, PrimitiveQuery
from refguard.policy import PolicyConfig

import strategies as S

#: Examples per property; raise it for a deeper search, e.g. REFGUARD_PROP_EXAMPLES=2000.
N_EXAMPLES = int(os.environ.get("REFGUARD_PROP_EXAMPLES", "60"))
PROPS = settings(max_examples=N_EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
STRATEGY_NAMES = ("refguard", "hard-af", "early-commit")


def _ground(sd: dict, q: PrimitiveQuery, strategy: str = "refguard", policy: str = "default"):
    cfg = GroundingConfig(strategy=strategy, policy=PolicyConfig.preset(policy))
    return ground_primitive(S.parse(sd), q, config=cfg)


def _same_belief(a: dict, b: dict, tol: float = 1e-9) -> None:
    keys = set(a) | set(b)
    for k in keys:
        assert abs(a.get(k, 0.0) - b.get(k, 0.0)) <= tol, (k, a, b)


# ----------------------------------------------------------------------------------------
# Normalisation and ranges
# ----------------------------------------------------------------------------------------

@PROPS
@given(S.scenes_and_queries(), st.sampled_from(STRATEGY_NAMES))
def test_weights_sum_to_one(sq, strategy):
    """w_h >= 0, sum_h w_h = 1, sum_i B_T(i) = 1, and the reported rows are the heaviest first."""
    sd, q = sq
    c = _ground(sd, q, strategy)
    t = c.table
    if t.valid:
        assert np.all(np.isfinite(t.weight)) and np.all(t.weight >= 0)
        assert math.isclose(float(t.weight.sum()), 1.0, abs_tol=1e-9)
        assert math.isclose(sum(c.belief_dict.values()), 1.0, abs_tol=1e-9)
        ws = [h.weight for h in c.hypotheses]
        assert 1 <= len(ws) <= 20
        assert ws == sorted(ws, reverse=True)
        assert math.isclose(ws[0], float(t.weight.max()), abs_tol=1e-12)
    else:
        assert c.belief == () and c.hypotheses == ()
        # nothing fits: abort / reobserve, or (a defer interface) a question naming the nearest fit
        assert c.decision in ("abort", "reobserve") or (
            c.decision == "clarify" and c.reason in ("missing-target", "missing-anchor") and c.question)
    # the same input grounds to the same contract
    assert _ground(sd, q, strategy).to_json() == c.to_json()


@PROPS
@given(S.scenes_and_queries(), st.sampled_from(STRATEGY_NAMES), st.sampled_from(["default", "paper"]))
def test_kappa_p1_p2_entropy_ranges(sq, strategy, policy):
    """kappa in [0, 1], 1 >= p1 >= p2 >= 0, H_T >= 0; target/referent only on execute; the
    contract JSON is finite."""
    sd, q = sq
    c = _ground(sd, q, strategy, policy)
    assert 0.0 <= c.kappa <= 1.0 + 1e-12
    assert 1.0 + 1e-12 >= c.p1 >= c.p2 >= 0.0
    assert c.entropy >= -1e-12
    json.dumps(c.to_json(), allow_nan=False)
    if c.executed:
        assert c.target is not None and c.referent is not None
        if strategy != "early-commit":
            assert math.isclose(c.belief_dict[c.referent], c.p1, abs_tol=1e-12)
    else:
        assert c.target is None and c.referent is None
    if c.belief:
        assert math.isclose(c.p1, c.belief[0][1], abs_tol=1e-12)


#: "Put the bowl near the cup" with two identical bowls and nothing held: the object to
#: move is ambiguous (the destination is not).
TWO_BOWLS = S.scene_dict([
    S.object_dict("cup_0", "cup", (0.45, 0.10, 0.05), (0.08, 0.08, 0.10)),
    S.object_dict("bowl_1", "bowl", (0.45, -0.10, 0.035), (0.15, 0.15, 0.07)),
    S.object_dict("bowl_2", "bowl", (0.60, -0.10, 0.035), (0.15, 0.15, 0.07))])
PLACE_BOWL_NEAR_CUP = PrimitiveQuery("place", ObjectPhrase("bowl"), (AnchorPhrase(ObjectPhrase("cup"), "near"),))


@PROPS
@example((TWO_BOWLS, PLACE_BOWL_NEAR_CUP), "refguard")
@given(S.scenes_and_queries(), st.sampled_from(["refguard", "hard-af"]))
def test_clarify_always_carries_a_question(sq, strategy):
    """interfaces.md 4: ``question`` is the question put to the user on ``clarify``.

    Known failure (core bug, reported to the lead): for a ``place`` whose destination is
    certain but whose object to move is not (the NAE test finds two targets, reason
    ``target-ambiguous``, ``nae_var`` 0), ``contract.build_question`` ignores
    ``ambiguous_var`` and lists options of the referent variable (the destination, one
    object), so it returns no question.
    """
    sd, q = sq
    c = _ground(sd, q, strategy)
    if c.decision == "clarify":
        assert isinstance(c.question, str) and c.question.strip(), c.to_json()
        # a yes/no question ("I see no black bowl; do you mean the blue bowl?") offers one option
        assert len(c.options) >= 2 or (len(c.options) == 1 and c.question.rstrip("?").count(" or ") == 0)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.floats(0.0, 1.0), min_size=1, max_size=12))
def test_belief_stats_ranges_on_any_distribution(raw):
    """The pure statistics: kappa in [0, 1], p1 >= p2, H >= 0, H_bar in [0, 1]; singleton -> kappa 1."""
    assume(sum(raw) > 1e-6)
    total = sum(raw)
    b = {f"o{k}": v / total for k, v in enumerate(raw)}
    s = belief_stats(b)
    assert 0.0 <= s.kappa <= 1.0
    assert 1.0 + 1e-12 >= s.p1 >= s.p2 >= 0.0
    assert s.entropy >= -1e-12 and 0.0 <= s.norm_entropy <= 1.0
    if s.support == 1:
        assert s.kappa == pytest.approx(1.0) and s.p2 == 0.0


# ----------------------------------------------------------------------------------------
# Invariances
# ----------------------------------------------------------------------------------------

def _commit_ties(sd: dict, q: PrimitiveQuery) -> bool:
    """True when a baseline's hard commitment is a tie that scene order breaks: two objects
    with the same best E_obj for an anchor phrase (hard-af), or two equally heavy top rows
    (early-commit). Both baselines document "ties -> scene order", so object order may
    matter for them exactly then."""
    scene = S.parse(sd)
    for a in q.anchors:
        e = object_evidence(scene.objects, a.phrase)
        e = e[[o.id != scene.held for o in scene.objects]]
        if np.isfinite(e).any() and np.sum(e == e.max()) > 1:
            return True
    c = _ground(sd, q, "refguard")
    return len(c.hypotheses) > 1 and math.isclose(c.hypotheses[0].weight, c.hypotheses[1].weight, abs_tol=1e-12)


@PROPS
@given(st.data(), st.sampled_from(STRATEGY_NAMES))
def test_permuting_objects_changes_nothing(data, strategy):
    """Same belief per id, same decision, same reason (and same target) for any object order.

    RefGuard must be order-free always; the baselines only where their commitment is not
    an exact tie (see ``_commit_ties``).
    """
    sd, q = data.draw(S.scenes_and_queries())
    if strategy != "refguard":
        assume(not _commit_ties(sd, q))
    perm = data.draw(st.permutations(range(len(sd["objects"]))))
    sd2 = dict(sd, objects=[sd["objects"][k] for k in perm])
    a, b = _ground(sd, q, strategy), _ground(sd2, q, strategy)
    _same_belief(a.belief_dict, b.belief_dict)
    assert (a.decision, a.reason) == (b.decision, b.reason)
    assert (a.target, a.referent) == (b.target, b.referent)
    for f in ("p1", "p2", "kappa", "entropy"):
        assert getattr(a, f) == pytest.approx(getattr(b, f), abs=1e-9)


def _far_object(draw, sd: dict) -> dict:
    """An object of an unrelated category at least 1 m (surface gap) from every object."""
    cat = draw(st.sampled_from(S.UNRELATED))
    ang = draw(st.floats(-math.pi, math.pi))
    r = draw(st.floats(1.7, 3.0))
    size = (draw(st.floats(0.03, 0.12)), draw(st.floats(0.03, 0.12)), draw(st.floats(0.02, 0.1)))
    pos = (0.45 + r * math.cos(ang), r * math.sin(ang), size[2] / 2)
    return S.object_dict("far_distractor", cat, pos, size, yaw=draw(st.floats(-3.0, 3.0)))


@PROPS
@given(st.data(), st.sampled_from(STRATEGY_NAMES))
def test_far_unrelated_object_changes_no_decision(data, strategy):
    """Adding a far object of a category no phrase names changes no decision, reason, target
    or belief.

    The anchor-free ``center`` constraint is left out here: it reads the centroid of *all*
    objects and fails this property (see
    ``test_far_unrelated_object_does_not_move_the_center`` below), which would mask any
    other failure.
    """
    no_center = tuple(r for r in ANCHOR_FREE if r != "center")
    sd, q = data.draw(S.scenes_and_queries(query_kw={"anchor_free": no_center}))
    far = _far_object(data.draw, sd)
    sd2 = dict(sd, objects=sd["objects"] + [far])
    g = SceneGraph(S.parse(sd2))
    k = g.index["far_distractor"]
    assert np.delete(g.gap[k], k).min() >= 1.0  # the premise: really far from everything
    a, b = _ground(sd, q, strategy), _ground(sd2, q, strategy)
    assert (a.decision, a.reason) == (b.decision, b.reason), (q, a.to_json(), b.to_json())
    assert (a.target, a.referent) == (b.target, b.referent)
    _same_belief(a.belief_dict, b.belief_dict, tol=1e-6)


CENTER_OBJECTS = [S.object_dict("plate_a", "plate", (0.45, 0.00, 0.01), (0.10, 0.10, 0.02)),
                  S.object_dict("plate_b", "plate", (0.45, 0.15, 0.01), (0.10, 0.10, 0.02)),
                  S.object_dict("cup_1", "cup", (0.45, -0.15, 0.05), (0.08, 0.08, 0.10))]


@pytest.mark.parametrize("strategy", ["refguard", "hard-af"])
def test_far_unrelated_object_does_not_move_the_center(strategy):
    """"Pick the plate in the center" must not depend on a hammer 2 m away.

    Known failure (core bug, reported to the lead): ``relations.anchor_free`` scores
    ``center`` against ``g.centre[:, :2].mean(axis=0)``, the centroid of every object in
    the scene, so one far object drags the centre and the executed target switches from
    plate_a (centroid of the three table objects) to plate_b.
    """
    q = PrimitiveQuery("pick", ObjectPhrase("plate"), (), ("center",), "unspecified", ("graspable",))
    hammer = S.object_dict("hammer_1", "hammer", (0.45, 2.2, 0.02), (0.20, 0.05, 0.04))
    a = _ground(S.scene_dict(CENTER_OBJECTS), q, strategy)
    b = _ground(S.scene_dict(CENTER_OBJECTS + [hammer]), q, strategy)
    assert (a.decision, a.target) == ("execute", "plate_a")
    assert (b.decision, b.reason, b.target) == (a.decision, a.reason, a.target), b.to_json()


# ----------------------------------------------------------------------------------------
# Symmetry and ties
# ----------------------------------------------------------------------------------------

@st.composite
def mirror_scenes(draw):
    """A scene symmetric under y -> -y with the external camera on the x axis facing the
    robot, and a directional query (lateral relations only) with an unspecified frame.

    Every object of the target's category comes in a mirror pair off the plane y = 0;
    other objects may sit on the plane. Returns (scene dict, query, pairs) with pairs a list
    of (id, mirror id).
    """
    n_pairs = draw(st.integers(1, 3))
    target_cat = draw(st.sampled_from(S.CATEGORIES))
    pair_cats = [target_cat] + draw(st.lists(st.sampled_from(S.CATEGORIES), min_size=n_pairs - 1,
                                             max_size=n_pairs - 1))
    objs, pairs = [], []
    for k, c in enumerate(pair_cats):
        o = draw(S.object_specs(c, f"{c}_{k}L", y=(0.04, 0.35)))
        objs += [o, S.mirror_object(o, f"{c}_{k}R")]
        pairs.append((o["id"], f"{c}_{k}R"))
    axis_cats = [c for c in S.CATEGORIES if c != target_cat]
    for k in range(draw(st.integers(0, 2))):
        c = draw(st.sampled_from(axis_cats))
        o = draw(S.object_specs(c, f"{c}_{k}A", y=(0.0, 0.0)))
        o["yaw"] = draw(st.sampled_from([0.0, math.pi / 2]))
        objs.append(o)
    action = draw(st.sampled_from(["pick", "pick", "place"]))
    held = None
    if action == "place":
        held = "held_0"
        objs.append(S.object_dict(held, "apple" if target_cat != "apple" else "block",
                                  (0.30, 0.0, 0.25), (0.05, 0.05, 0.05)))
    sd = S.scene_dict(objs, cameras={"external": S.facing_camera()}, held=held)
    present = sorted({o["category"] for o in objs if o["id"] != held})
    lateral = draw(st.booleans())
    anchors: list[AnchorPhrase] = []
    af: tuple[str, ...] = ()
    if action == "pick":
        target = ObjectPhrase(target_cat)
        if lateral:
            anchors.append(AnchorPhrase(ObjectPhrase(draw(st.sampled_from(present))),
                                        draw(st.sampled_from(S.LATERAL))))
        else:
            af = (draw(st.sampled_from(S.LATERAL_FREE)),)
        if draw(st.booleans()):
            anchors.append(AnchorPhrase(ObjectPhrase(draw(st.sampled_from(present))),
                                        draw(st.sampled_from(S.TOPOLOGICAL_SIMPLE))))
    else:
        target = ObjectPhrase(ref="held")
        anchors.append(AnchorPhrase(ObjectPhrase(draw(st.sampled_from(present))), draw(st.sampled_from(S.LATERAL))))
    q = PrimitiveQuery(action, target, tuple(anchors), af, "unspecified",
                       ("graspable",) if action == "pick" else ("placeable",))
    return sd, q, pairs


@PROPS
@given(mirror_scenes(), st.sampled_from(["default", "paper"]))
def test_mirror_symmetric_scene_never_executes_directional_query(msq, policy):
    """Robot-left is camera-right in a mirror-symmetric scene: with no frame cue a lateral
    relation cannot pick one of a mirror pair, so RefGuard must not execute."""
    sd, q, pairs = msq
    cam = S.parse(sd).axes("external")
    assert cam.right == pytest.approx((0.0, 1.0), abs=1e-12)  # the premise: camera-right = robot-left
    c = _ground(sd, q, "refguard", policy)
    assert c.decision != "execute", c.to_json()
    if q.action == "pick" and c.table.valid:
        b = c.belief_dict
        for i, j in pairs:
            assert b.get(i, 0.0) == pytest.approx(b.get(j, 0.0), abs=1e-9), (i, j, b)


def test_mirror_scene_with_user_and_camera_never_executes_directional_query():
    """The same symmetry with a user pose on the x axis facing the robot as well as the
    camera: robot-left is user-right and camera-right, and "the leftmost cup" among four
    mirror-placed cups is still ambiguous.

    Known failure (core bug, reported to the lead): ``hypotheses.frame_prior`` spreads an
    unspecified cue uniformly over robot, user *and* external camera, so two frames that
    share one viewpoint outvote the robot 2:1; the belief becomes 0.65 / 0.33 and RefGuard
    executes the robot's rightmost cup.
    """
    cups = [S.object_dict(f"cup_{k}", "cup", (0.5, y, 0.05), (0.08, 0.08, 0.10))
            for k, y in enumerate([0.24, 0.12, -0.12, -0.24])]
    sd = S.scene_dict(cups, cameras={"external": S.facing_camera()},
                      user={"position": [1.3, 0.0, 0.4], "yaw": math.pi})
    assert S.parse(sd).axes("user").right == pytest.approx((0.0, 1.0), abs=1e-12)
    q = PrimitiveQuery("pick", ObjectPhrase("cup"), (), ("leftmost",), "unspecified", ("graspable",))
    for policy in ("default", "paper"):
        c = _ground(sd, q, "refguard", policy)
        assert c.decision != "execute", c.to_json()


@st.composite
def duplicate_scenes(draw):
    """Two or more exact duplicates of one object (only the position differs), other objects
    of other categories, and a query naming the duplicates' category with nothing that
    could tell them apart (no anchors, no anchor-free constraint)."""
    cat = draw(st.sampled_from(S.CATEGORIES))
    proto = draw(S.object_specs(cat, "proto"))
    proto["graspable"] = True
    n = draw(st.integers(2, 4))
    objs = []
    for k in range(n):
        o = dict(proto, id=f"{cat}_dup{k}")
        o["position"] = [draw(st.floats(0.25, 0.70)), draw(st.floats(-0.35, 0.35)), proto["position"][2]]
        objs.append(o)
    others = [c for c in S.CATEGORIES if c != cat]
    for k in range(draw(st.integers(0, 3))):
        c = draw(st.sampled_from(others))
        objs.append(draw(S.object_specs(c, f"{c}_{k}")))
    objs = draw(st.permutations(objs))
    sd = S.scene_dict(objs, cameras={"external": draw(S.camera_dicts())} if draw(st.booleans()) else {})
    attrs = ()
    if draw(st.booleans()) and "attributes" in proto:
        attrs = tuple(proto["attributes"].items())
    q = PrimitiveQuery("pick", ObjectPhrase(cat, attrs), (), (), draw(st.sampled_from(["unspecified", "robot"])),
                       ("graspable",))
    return sd, q


@PROPS
@given(duplicate_scenes(), st.sampled_from(["refguard", "hard-af"]), st.sampled_from(["default", "paper"]))
def test_exact_duplicates_never_execute(dq, strategy, policy):
    """Top two targets tie exactly (duplicates, no disambiguator) -> never execute."""
    sd, q = dq
    c = _ground(sd, q, strategy, policy)
    assert c.p1 == pytest.approx(c.p2, abs=1e-12)
    assert c.decision != "execute", c.to_json()


@PROPS
@given(S.scenes_and_queries(), st.sampled_from(["refguard", "hard-af"]), st.sampled_from(["default", "paper"]))
def test_any_exact_tie_never_executes(sq, strategy, policy):
    """On random scenes and queries: whenever p1 == p2 > 0 the decision is not execute."""
    sd, q = sq
    c = _ground(sd, q, strategy, policy)
    if c.p2 > 0 and abs(c.p1 - c.p2) < 1e-12:
        assert c.decision != "execute", c.to_json()


# ----------------------------------------------------------------------------------------
# Frames
# ----------------------------------------------------------------------------------------

@settings(max_examples=100, deadline=None)
@given(S.rigid_transforms(), S.rigid_transforms(),
       st.lists(st.tuples(*[st.floats(-3, 3)] * 3), min_size=1, max_size=8))
def test_transform_composed_with_inverse_is_identity(T, U, pts):
    Ti = frames.invert_transform(T)
    assert np.allclose(Ti @ T, np.eye(4), atol=1e-9)
    assert np.allclose(T @ Ti, np.eye(4), atol=1e-9)
    assert np.allclose(frames.invert_transform(Ti), T, atol=1e-9)
    # (T U)^-1 = U^-1 T^-1
    assert np.allclose(frames.invert_transform(T @ U), frames.invert_transform(U) @ Ti, atol=1e-9)
    P = np.array(pts)
    back = frames.transform_points(Ti, frames.transform_points(T, P))
    assert np.allclose(back, P, atol=1e-9)


@settings(max_examples=100, deadline=None)
@given(S.camera_dicts())
def test_camera_viewer_axes_are_orthonormal_and_right_handed(cam):
    """right and forward are unit, orthogonal, and right = forward turned by -90 degrees."""
    ax = frames.axes_from_extrinsics("c", np.array(cam["extrinsics"]))
    r, f = np.array(ax.right), np.array(ax.forward)
    assert np.linalg.norm(r) == pytest.approx(1.0) and np.linalg.norm(f) == pytest.approx(1.0)
    assert float(r @ f) == pytest.approx(0.0, abs=1e-12)
    assert f[0] * r[1] - f[1] * r[0] < 0  # cross(forward, right) < 0


# ----------------------------------------------------------------------------------------
# Support and strategies
# ----------------------------------------------------------------------------------------

@PROPS
@given(S.scenes_and_queries(), st.sampled_from(STRATEGY_NAMES))
def test_belief_support_within_candidate_set(sq, strategy):
    """B_T only covers candidates of the referent phrase: the right category, not held, and
    (for pick) graspable; every row uses distinct objects."""
    sd, q = sq
    c = _ground(sd, q, strategy)
    scene = S.parse(sd)
    m = default_matcher()
    phrase = q.target if q.action == "pick" else q.anchors[0].phrase
    for oid in c.belief_dict:
        o = scene.get(oid)
        assert oid != scene.held
        assert m.category_score(phrase.category, o.category) >= GroundingConfig().table.evidence.min_category, \
            (oid, phrase)
        if q.action == "pick":
            assert o.graspable
    t = c.table
    if t.valid:
        for r in range(t.n_rows):
            assert len(set(t.rows[r].tolist())) == t.rows.shape[1]


@PROPS
@given(S.scenes_and_queries())
def test_early_commit_executes_whenever_a_row_is_valid(sq):
    """early-commit: one hard assignment, always executed when H_valid is not empty, and it
    is RefGuard's top row; otherwise it decides exactly as RefGuard's empty table does."""
    sd, q = sq
    ref = _ground(sd, q, "refguard")
    early = _ground(sd, q, "early-commit")
    if ref.table.valid:
        assert early.decision == "execute" and early.reason == "confident-target"
        assert early.target == ref.hypotheses[0].target
    else:  # same reason; only a defer interface turns a nothing-fits abort into a question
        assert early.reason == ref.reason
        assert early.decision == ref.decision or (ref.decision, early.decision) == ("clarify", "abort")
        assert early.target is None


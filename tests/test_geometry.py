"""Properties of refguard.geometry (oriented boxes, footprints, gaps, overlap, relation axes).

The brute-force reference here samples each rectangle's boundary densely and takes the
smallest pairwise point distance; overlap is decided by sampling one rectangle's interior
and testing the points against the other in its own frame. Neither uses the separating-axis
code under test.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from refguard import geometry as geo
from refguard.scene import ObjectNode

coord = st.floats(-0.5, 0.5, allow_nan=False)
half = st.floats(0.005, 0.15, allow_nan=False)
yaw = st.floats(-math.pi, math.pi, allow_nan=False)
box = st.tuples(coord, coord, yaw, half, half)  # (cx, cy, yaw, hx, hy)
N_EDGE = 120  # boundary samples per edge in the brute force


def _gap(a, b) -> float:
    return float(geo.footprint_gaps(np.array([a[:2]]), np.array([a[3:5]]), np.array([a[2]]),
                                    np.array([b[:2]]), np.array([b[3:5]]), np.array([b[2]]))[0, 0])


def _corners(b) -> np.ndarray:
    return geo.rect_corners(b[:2], b[3:5], b[2])


def _boundary(b, n: int = N_EDGE) -> np.ndarray:
    P = _corners(b)
    t = np.linspace(0.0, 1.0, n, endpoint=False)[:, None]
    return np.concatenate([P[k] + t * (P[(k + 1) % 4] - P[k]) for k in range(4)])


def _brute_distance(a, b) -> float:
    """Smallest distance between densely sampled boundaries (an upper bound on the true
    distance, within one sample spacing of it)."""
    pa, pb = _boundary(a), _boundary(b)
    d = np.sqrt(((pa[:, None, :] - pb[None, :, :]) ** 2).sum(-1))
    return float(d.min())


def _spacing(a, b) -> float:
    """Sample spacing on the longer edge: the brute force is within it of the truth."""
    return 2 * max(a[3], a[4], b[3], b[4]) / N_EDGE


def _brute_overlap(a, b, n: int = 41) -> bool:
    """Some sampled point of a's closed footprint lies inside b's (tested in b's frame)."""
    f = np.linspace(-1.0, 1.0, n)
    gx, gy = np.meshgrid(f, f)
    c, s = math.cos(a[2]), math.sin(a[2])
    lx, ly = gx.ravel() * a[3], gy.ravel() * a[4]
    pts = np.column_stack([a[0] + c * lx - s * ly, a[1] + s * lx + c * ly])
    cb, sb = math.cos(b[2]), math.sin(b[2])
    rx, ry = pts[:, 0] - b[0], pts[:, 1] - b[1]
    return bool(((np.abs(cb * rx + sb * ry) < b[3]) & (np.abs(-sb * rx + cb * ry) < b[4])).any())


# ---------------------------------------------------------------------------------------- corners

@given(box)
def test_corners_counter_clockwise_and_match_the_scene_footprint(b):
    P = _corners(b)
    area = 0.5 * float(np.dot(P[:, 0], np.roll(P[:, 1], -1)) - np.dot(P[:, 1], np.roll(P[:, 0], -1)))
    assert math.isclose(area, 4 * b[3] * b[4], rel_tol=1e-9)
    node = ObjectNode(id="o", category="cup", position=(b[0], b[1], 0.05), size=(2 * b[3], 2 * b[4], 0.1), yaw=b[2])
    np.testing.assert_allclose(node.footprint(), P, atol=1e-12)


@given(box, yaw)
def test_extents_agree_with_the_corners(b, phi):
    P = _corners(b) - np.array(b[:2])
    u = np.array([math.cos(phi), math.sin(phi)])
    proj = P @ u
    assert math.isclose(geo.half_extent_along(b[3:5], b[2], u), proj.max(), abs_tol=1e-12)
    assert math.isclose(geo.width_along((2 * b[3], 2 * b[4]), b[2], phi), proj.max() - proj.min(), abs_tol=1e-12)
    ex, ey = geo.aabb_half_extents(np.array(b[3:5]), b[2])
    assert math.isclose(ex, np.abs(P[:, 0]).max(), abs_tol=1e-12)
    assert math.isclose(ey, np.abs(P[:, 1]).max(), abs_tol=1e-12)


# ---------------------------------------------------------------------------------------- gaps

@settings(max_examples=200)
@given(box, box)
def test_gap_is_symmetric(a, b):
    assert math.isclose(_gap(a, b), _gap(b, a), abs_tol=1e-12)


@settings(max_examples=200)
@given(box, box, yaw, coord, coord)
def test_gap_is_invariant_under_rigid_motions(a, b, theta, tx, ty):
    c, s = math.cos(theta), math.sin(theta)

    def move(r):
        return (c * r[0] - s * r[1] + tx, s * r[0] + c * r[1] + ty, r[2] + theta, r[3], r[4])

    assert math.isclose(_gap(a, b), _gap(move(a), move(b)), abs_tol=1e-9)


@settings(max_examples=200, deadline=None)
@given(box, box)
def test_gap_is_zero_iff_the_footprints_touch_or_overlap(a, b):
    g, exact = _gap(a, b), geo.polygon_distance(_corners(a), _corners(b))
    if _brute_overlap(a, b) or _brute_overlap(b, a):
        assert g == 0.0 and exact == 0.0
    elif _brute_distance(a, b) > _spacing(a, b):  # clearly apart
        assert g > 0.0 and exact > 0.0
    assert (g == 0.0) == (exact == 0.0)


@settings(max_examples=200, deadline=None)
@given(box, box)
def test_exact_distance_agrees_with_brute_force_and_bounds_the_gap(a, b):
    exact = geo.polygon_distance(_corners(a), _corners(b))
    brute = _brute_distance(a, b)
    if exact > 0.0 and not (_brute_overlap(a, b) or _brute_overlap(b, a)):
        assert exact <= brute + 1e-12
        assert brute - exact <= _spacing(a, b)
    # the separating-axis gap is a lower bound on the Euclidean distance
    assert _gap(a, b) <= exact + 1e-12


@given(half, half, half, half, st.floats(0.0, 0.3), st.floats(-1.0, 1.0), yaw)
def test_gap_is_exact_face_to_face(hxa, hya, hxb, hyb, g, lateral, theta):
    """Same yaw, offset along the first axis with the y intervals overlapping: the gap is
    the face-to-face distance, and it equals the Euclidean distance."""
    ly = lateral * min(hya, hyb)
    d = hxa + hxb + g
    c, s = math.cos(theta), math.sin(theta)
    a = (0.0, 0.0, theta, hxa, hya)
    b = (c * d - s * ly, s * d + c * ly, theta, hxb, hyb)
    assert math.isclose(_gap(a, b), g, abs_tol=1e-9)
    assert math.isclose(geo.polygon_distance(_corners(a), _corners(b)), g, abs_tol=1e-9)


def test_gaps_are_vectorised_over_blocks():
    rng = np.random.default_rng(0)
    boxes = [tuple(float(v) for v in (*rng.uniform(-0.4, 0.4, 2), rng.uniform(-3, 3), *rng.uniform(0.01, 0.1, 2)))
             for _ in range(7)]
    B = np.array(boxes)
    G = geo.footprint_gaps(B[:3, :2], B[:3, 3:5], B[:3, 2], B[:, :2], B[:, 3:5], B[:, 2])
    assert G.shape == (3, 7)
    for i in range(3):
        for j in range(7):
            assert G[i, j] == _gap(boxes[i], boxes[j])


# ---------------------------------------------------------------------------------------- overlap tests

@settings(max_examples=200, deadline=None)
@given(box, box, st.floats(0.0, 0.05))
def test_rects_overlap_false_means_at_least_the_margin_apart(a, b, m):
    hit = bool(geo.rects_overlap(np.array([a]), np.array([b]), m)[0, 0])
    exact = geo.polygon_distance(_corners(a), _corners(b))
    if not hit:
        assert exact >= m - 1e-9
    if exact == 0.0 and (_brute_overlap(a, b) or _brute_overlap(b, a)):
        assert hit


def test_rects_overlap_per_rectangle_margins_and_empty_inputs():
    a = np.array([[0.0, 0.0, 0.0, 0.05, 0.05]])
    rects = np.array([[0.13, 0.0, 0.0, 0.05, 0.05], [0.13, 0.0, 0.0, 0.05, 0.05]])  # 3 cm apart
    assert geo.rects_overlap(a, rects, np.array([0.02, 0.04]))[0].tolist() == [False, True]
    assert geo.rects_overlap(a, np.zeros((0, 5))).shape == (1, 0)


def test_overlap_fraction_sampled():
    big = (np.array([[0.0, 0.0]]), np.array([[0.1, 0.1]]), np.array([0.0]))
    small = (np.array([[0.01, 0.0]]), np.array([[0.04, 0.04]]), np.array([0.3]))
    # small inside big: every sample is inside
    f = geo.overlap_fraction_sampled(small[0], small[1], small[2], big[0], big[1] / 2, big[2])
    assert f[0, 0] == 1.0
    # far apart: none
    f = geo.overlap_fraction_sampled(small[0] + 1.0, small[1], small[2], big[0], big[1] / 2, big[2])
    assert f[0, 0] == 0.0
    # half over: a 0.1 square over one whose left edge is at its centre; the sample columns
    # at x = 0, 0.02, 0.04 count (the boundary is inside), those at -0.02, -0.04 do not
    f = geo.overlap_fraction_sampled(big[0], big[1], big[2], np.array([[0.05, 0.0]]), big[1] / 2, big[2])
    assert math.isclose(f[0, 0], 0.6)


# ---------------------------------------------------------------------------------------- points

@settings(max_examples=200)
@given(box, coord, coord)
def test_point_distance_and_depth(b, px, py):
    p = np.array([px, py])
    d = float(geo.point_rect_distance(p, np.array([b[:2]]), np.array([b[3:5]]), np.array([b[2]]))[0])
    depth = float(geo.inside_depth(p, np.array([b[:2]]), np.array([b[3:5]]), np.array([b[2]]))[0])
    poly = float(geo.points_to_polygon(p[None], _corners(b))[0])
    if depth > 0:
        assert d < 0 and math.isclose(-d, depth, abs_tol=1e-12) and poly == 0.0
    else:
        assert math.isclose(d, poly, abs_tol=1e-9)


# ---------------------------------------------------------------------------------------- relation axes

def test_relation_axis_map():
    right, forward = np.array([0.0, -1.0]), np.array([1.0, 0.0])  # robot frame
    M = np.stack([right, forward])
    assert np.array_equal(geo.relation_direction("left_of", M), -right)
    assert np.array_equal(geo.relation_direction("right_of", M), right)
    assert np.array_equal(geo.relation_direction("in_front_of", M), -forward)
    assert np.array_equal(geo.relation_direction("behind", M), forward)
    try:
        geo.relation_direction("near", M)
    except ValueError as e:
        assert "relation" in str(e)
    else:
        raise AssertionError("near is not directional")

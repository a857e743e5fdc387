"""Perception from pixels: round trips against ground truth, yaw, visibility under
occlusion and truncation, supports, held objects, seeding, errors, speed."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
sys.path.insert(0, str(Path(__file__).parent))

from test_sim_percep_fixture import build, spec, standard_specs  # noqa: E402

from refguard.errors import ConfigError  # noqa: E402
from refguard.scene import parse_scene  # noqa: E402
from refguard.sim.camera import world_from_camera  # noqa: E402
from refguard.sim.detector import NoiseConfig  # noqa: E402
from refguard.sim.perception import (Perception, canonical_rectangle, complete_round_box,  # noqa: E402
                                     complete_symmetric_box, fit_box, min_area_rectangle, perceive)

pytestmark = pytest.mark.sim

#: Documented error bound of fitted box centres under the default noise model (m).
NOISY_CENTER_BOUND = 0.03


def _yaw_error(a: float, b: float) -> float:
    """Smallest difference of two yaws modulo pi (a box's yaw is defined mod pi)."""
    d = (a - b) % math.pi
    return min(d, math.pi - d)


@pytest.fixture(scope="module")
def standard():
    return build(standard_specs())


# -- pure geometry -------------------------------------------------------------------------

def test_min_area_rectangle_of_a_rotated_rectangle():
    rng = np.random.default_rng(0)
    local = rng.uniform([-0.1, -0.03], [0.1, 0.03], size=(2000, 2))
    yaw = 0.7
    R = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    pts = local @ R.T + [0.5, -0.2]
    c, size, got = min_area_rectangle(pts)
    np.testing.assert_allclose(c, [0.5, -0.2], atol=2e-3)
    np.testing.assert_allclose(size, [0.2, 0.06], atol=3e-3)
    assert _yaw_error(got, yaw) < math.radians(1.0)
    assert -math.pi / 2 < got <= math.pi / 2


def test_canonical_rectangle_puts_the_long_side_on_x():
    assert canonical_rectangle((0.05, 0.2), 0.0) == pytest.approx((0.2, 0.05, math.pi / 2))
    a, b, y = canonical_rectangle((0.2, 0.05), 3.0)
    assert (a, b) == (0.2, 0.05) and y == pytest.approx(3.0 - math.pi)


def test_fit_box_stands_on_the_support_unless_it_floats():
    rng = np.random.default_rng(1)
    top = np.column_stack([rng.uniform(-0.05, 0.05, 500), rng.uniform(-0.02, 0.02, 500), np.full(500, 0.08)])
    b = fit_box(top, support_z=0.0)
    assert b.center[2] == pytest.approx(0.04) and b.size[2] == pytest.approx(0.08)
    lifted = top + [0, 0, 0.3]
    side = np.column_stack([rng.uniform(-0.05, 0.05, 200), np.full(200, -0.02), rng.uniform(0.32, 0.38, 200)])
    b = fit_box(np.vstack([lifted, side]), support_z=0.0, float_gap=0.04)
    assert b.center[2] == pytest.approx(0.35, abs=2e-3) and b.size[2] == pytest.approx(0.06, abs=3e-3)
    assert fit_box(lifted, support_z=0.0).center[2] == \
        pytest.approx(0.19)  # by default a box always stands on its support


def test_edge_trim_keeps_a_rounded_footprint_whole_where_a_quantile_cuts_it():
    # points spread uniformly over a disc (a sphere's or a plate's top seen from above) thin
    # out toward the rim: a 1 % quantile cuts millimetres off each side, a trim of a few
    # extreme points does not, and still ignores a stray outlier
    rng = np.random.default_rng(3)
    r = 0.04
    rho, th = r * np.sqrt(rng.uniform(0, 1, 3000)), rng.uniform(0, 2 * math.pi, 3000)
    disc = np.column_stack([0.5 + rho * np.cos(th), rho * np.sin(th), np.full(3000, 0.06)])
    q = fit_box(disc, quantile=0.01, yaw=0.0)
    t = fit_box(disc, quantile=0.01, yaw=0.0, edge_trim=3)
    assert (2 * r - q.size[0]) / 2 > 0.002  # the quantile's bias this test guards against
    assert t.size[0] == pytest.approx(2 * r, abs=0.002) and t.size[1] == pytest.approx(2 * r, abs=0.002)
    stray = np.vstack([disc, [[0.5 + 0.2, 0.0, 0.06]]])
    assert fit_box(stray, yaw=0.0, edge_trim=3).size[0] == pytest.approx(t.size[0], abs=1e-9)
    assert fit_box(stray, yaw=0.0, edge_trim=0).size[0] > 0.2  # min / max takes the stray in


# -- round trips ----------------------------------------------------------------------------

def test_clean_round_trip_recovers_every_object(standard):
    model, data, specs = standard
    obs = Perception(model, noise=NoiseConfig.zero(), seed=0).observe(data, specs)
    scene = obs.scene
    assert {o.id for o in scene.objects} == set(specs)
    for o in scene.objects:
        s = specs[o.id]
        assert o.category == s.category
        assert np.linalg.norm(np.subtract(o.position, s.position)) < 0.01, o.id
        np.testing.assert_allclose(sorted(o.size[:2]), sorted(s.size[:2]), atol=0.01, err_msg=o.id)
        assert o.size[2] == pytest.approx(s.size[2], abs=0.01)
        assert o.confidence == 1.0 and o.visibility >= 0.95
        assert o.attr("color") == s.color
        assert (o.graspable, o.receptacle) == (s.graspable, s.receptacle)
    assert scene.camera_names == ("external", "wrist") and scene.user is None and scene.held is None
    np.testing.assert_allclose(scene.camera("external").world_from_camera,
                               world_from_camera(model, data, "external"))
    assert scene.camera("wrist").intrinsics.fx == pytest.approx(615.0, abs=0.5)
    # the scene is a valid refguard.scene/v1 document
    assert parse_scene(scene.to_json()).objects == scene.objects


def test_noisy_round_trip_stays_within_the_documented_bound(standard):
    model, data, specs = standard
    p = Perception(model, noise=NoiseConfig(), seed=7)
    n_found = 0
    for k in range(4):
        scene = p.perceive(data, specs)
        n_found += len(scene.objects)
        for o in scene.objects:
            err = np.linalg.norm(np.subtract(o.position, specs[o.id].position))
            assert err < NOISY_CENTER_BOUND, (k, o.id, err)
            assert 0.0 <= o.confidence <= 1.0 and 0.0 <= o.visibility <= 1.0
    assert n_found >= 0.9 * 4 * len(specs)


def test_a_round_objects_hidden_far_side_is_completed():
    # the near half of a sphere of radius 4 cm at (0.5, 0.1), cameras toward -x: the plain
    # fit is 4 cm deep and centred 2 cm toward the cameras; the completion restores the disc
    rng = np.random.default_rng(5)
    r = 0.04
    th, z = rng.uniform(math.pi / 2, 3 * math.pi / 2, 4000), rng.uniform(0.0, 0.08, 4000)
    rho = r * np.sqrt(np.clip(1 - ((z - r) / r) ** 2, 0, 1))
    pts = np.column_stack([0.5 + rho * np.cos(th), 0.1 + rho * np.sin(th), z])
    plain = fit_box(pts, support_z=0.0, yaw=0.0)
    assert min(plain.size[:2]) == pytest.approx(r, abs=0.002) and plain.center[0] == pytest.approx(0.5 - r / 2, abs=0.002)
    done = complete_round_box(plain, pts, np.array([-1.0, 0.0]))
    assert done.yaw == 0.0 and done.size[:2] == pytest.approx((2 * r, 2 * r), abs=0.002)
    assert done.center[:2] == pytest.approx((0.5, 0.1), abs=0.002) and done.size[2] == plain.size[2]
    # seen along another direction the same rule holds
    ang = 2.2
    R = np.array([[math.cos(ang), -math.sin(ang)], [math.sin(ang), math.cos(ang)]])
    turned = pts.copy()
    turned[:, :2] = (pts[:, :2] - [0.5, 0.1]) @ R.T + [0.5, 0.1]
    d = R @ np.array([-1.0, 0.0])
    done2 = complete_round_box(fit_box(turned, support_z=0.0), turned, d)
    assert done2.center[:2] == pytest.approx((0.5, 0.1), abs=0.002) and done2.size[0] == pytest.approx(2 * r, abs=0.002)
    # unknown viewing direction: the square about the fitted centre
    assert complete_round_box(plain, pts, np.zeros(2)).center == plain.center


def test_a_symmetric_objects_hidden_half_is_mirrored_back():
    # the near half of an ellipse footprint (a potato: 95 x 62 mm, yaw 0.6, centre (0.45, -0.1))
    # seen from the direction d: the tangent points across d are seen, their midpoint is the
    # centre, the mirrored half restores size and heading
    rng = np.random.default_rng(9)
    a, b, yaw, c = 0.0475, 0.031, 0.6, np.array([0.45, -0.1])
    rho, th = np.sqrt(rng.uniform(0, 1, 20000)), rng.uniform(0, 2 * math.pi, 20000)
    R = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    xy = (np.column_stack([a * rho * np.cos(th), b * rho * np.sin(th)]) @ R.T) + c
    d = np.array([math.cos(2.5), math.sin(2.5)])
    q = np.array([-d[1], d[0]])
    # the cameras see the footprint up to the line through its two tangent points across d
    # (where the lines of sight graze it): the conjugate diameter, not the one across d
    rim = (np.column_stack([a * np.cos(np.linspace(0, 2 * math.pi, 3600)),
                            b * np.sin(np.linspace(0, 2 * math.pi, 3600))]) @ R.T) + c
    t1, t0 = rim[np.argmax(rim @ q)], rim[np.argmin(rim @ q)]
    n = np.array([-(t1 - t0)[1], (t1 - t0)[0]])
    n = n if n @ d > 0 else -n
    seen = xy[(xy - c) @ n >= 0]  # the half facing the cameras
    pts = np.column_stack([seen, np.full(len(seen), 0.05)])
    plain = fit_box(pts, support_z=0.0)
    assert np.hypot(*(np.array(plain.center[:2]) - c)) > 0.008  # pulled toward the cameras
    done = complete_symmetric_box(plain, pts, d)
    # (the tangent points are where the samples are sparsest: a centre off by e moves the
    # mirrored half by 2 e, hence the looser size bound)
    assert np.hypot(*(np.array(done.center[:2]) - c)) < 0.003
    assert done.size[:2] == pytest.approx((2 * a, 2 * b), abs=0.005) and _yaw_error(done.yaw, yaw) < math.radians(6)
    assert min(plain.size[:2]) < 2 * b - 0.02  # the plain fit is a half
    assert done.size[2] == plain.size[2] and complete_symmetric_box(plain, pts, np.zeros(2)) == plain


def test_noisy_footprints_are_not_systematically_small(standard):
    # the mean per-side footprint error under the default noise over several observations
    # (0.4 mm; over 30 sim S1 scenes of catalogue objects it was -5 mm with the 1 % quantile
    # extents, -2.3 mm with the edge trim: mask erosion and self-occlusion remain)
    model, data, specs = standard
    p = Perception(model, noise=NoiseConfig(miss_probability=0.0), seed=11)
    assert p.edge_trim == 3
    errs = []
    for _ in range(3):
        for o in p.perceive(data, specs).objects:
            errs += [(a - b) / 2 for a, b in zip(sorted(o.size[:2]), sorted(specs[o.id].size[:2]))]
    assert len(errs) >= 6 and abs(float(np.mean(errs))) < 0.002, np.round(errs, 4)
    with pytest.raises(ConfigError, match="edge_trim"):
        Perception(model, edge_trim=-1)


@pytest.mark.parametrize("yaw", [-1.4, -0.7, 0.0, 0.3, 1.2, 1.57])
def test_yaw_is_recovered_for_elongated_objects(yaw):
    model, data, specs = build([spec("bar_1", "box", "box", (0.18, 0.05, 0.04), (0.5, 0.0, 0.02), yaw=yaw)])
    clean = Perception(model, noise=NoiseConfig.zero()).perceive(data, specs).get("bar_1")
    assert _yaw_error(clean.yaw, yaw) < math.radians(2.0)
    assert clean.size[0] == pytest.approx(0.18, abs=0.005) and clean.size[1] == pytest.approx(0.05, abs=0.005)
    noisy = Perception(model, noise=NoiseConfig(miss_probability=0.0), seed=3).perceive(data, specs).get("bar_1")
    assert _yaw_error(noisy.yaw, yaw) < math.radians(5.0)


# -- visibility ------------------------------------------------------------------------------

def _lemon(extra_specs=()):
    lemon = spec("lemon_1", "lemon", "sphere", (0.06, 0.06, 0.06), (0.50, 0.05, 0.03), rgba=(0.96, 0.8, 0.1, 1))
    return build([lemon, *extra_specs])


def test_visibility_drops_when_an_object_is_occluded():
    # a wall between the external camera (x = 1.25) and the lemon
    wall = spec("wall_1", "box", "box", (0.03, 0.14, 0.09), (0.58, 0.05, 0.045), rgba=(0.3, 0.3, 0.8, 1))
    for extra, expect_low in (((), False), ((wall,), True)):
        model, data, specs = _lemon(extra)
        p = Perception(model, cameras=("external",), noise=NoiseConfig.zero())
        obs = p.observe(data, specs)
        vis = obs.visibility["lemon_1"]
        if expect_low:
            assert vis < 0.5, vis
            node = obs.scene.get("lemon_1") if "lemon_1" in {o.id for o in obs.scene.objects} else None
            if node is not None:
                assert node.visibility == pytest.approx(vis)
                assert node.confidence < 1.0  # score falls below full visibility
        else:
            assert vis > 0.97
            assert obs.scene.get("lemon_1").confidence == 1.0
    # with both cameras the top-down wrist view still sees it whole: fused visibility is the best view's
    model, data, specs = _lemon((wall,))
    obs = Perception(model, noise=NoiseConfig.zero()).observe(data, specs)
    assert obs.view("external").visibility["lemon_1"] < 0.5
    assert obs.visibility["lemon_1"] > 0.95


def test_truncated_objects_are_not_fully_visible():
    """A box whose centre projects onto the left image border is about half visible."""
    model, data, specs = build([spec("box_1", "box", "box", (0.10, 0.10, 0.05), (0.50, 0.0, 0.025))])
    T = world_from_camera(model, data, "external")
    ray = T[:3, :3] @ np.array([(0.5 - 320) / 615.0, 0.0, 1.0])
    centre = T[:3, 3] + (0.025 - T[2, 3]) / ray[2] * ray
    data.qpos[:3] = [centre[0], centre[1], 0.025]
    mujoco.mj_forward(model, data)
    obs = Perception(model, cameras=("external",), noise=NoiseConfig.zero()).observe(data, specs)
    mask = obs.view("external").instance_mask("box_1")
    assert mask[:, 0].any()  # cut by the image border
    assert 0.3 < obs.visibility["box_1"] < 0.7


def test_heavily_occluded_objects_are_often_missed():
    wall = spec("wall_1", "box", "box", (0.03, 0.14, 0.10), (0.58, 0.05, 0.05), rgba=(0.3, 0.3, 0.8, 1))
    model, data, specs = _lemon((wall,))
    p = Perception(model, cameras=("external",), noise=NoiseConfig(occluded_miss_probability=0.5), seed=2)
    obs = p.observe(data, specs)
    assert obs.visibility["lemon_1"] < 0.3
    seen = sum("lemon_1" in {o.id for o in p.perceive(data, specs).objects} for _ in range(20))
    assert 4 <= seen <= 16  # about half of 20 (p = 0.5; 2.7 sigma either side; seeded, so stable)


# -- supports and held objects ----------------------------------------------------------------

def test_an_object_on_another_stands_on_it():
    plate = spec("plate_1", "plate", "box", (0.22, 0.22, 0.02), (0.50, 0.0, 0.01), rgba=(0.9, 0.9, 0.9, 1),
                 receptacle=True)
    cube = spec("cube_1", "box", "box", (0.05, 0.05, 0.05), (0.50, 0.0, 0.045), rgba=(0.8, 0.1, 0.1, 1))
    model, data, specs = build([plate, cube])
    scene = Perception(model, noise=NoiseConfig.zero()).perceive(data, specs)
    c, p = scene.get("cube_1"), scene.get("plate_1")
    assert c.bottom == pytest.approx(0.02, abs=0.004)
    assert c.position[2] == pytest.approx(0.045, abs=0.005)
    assert p.bottom == pytest.approx(0.0, abs=1e-6) and p.top == pytest.approx(0.02, abs=0.003)


def test_held_objects_keep_their_height_or_come_from_the_gripper():
    lifted = spec("cup_1", "cup", "cylinder", (0.07, 0.07, 0.09), (0.5, 0.0, 0.30), rgba=(0.8, 0.1, 0.1, 1),
                  color="red", receptacle=True)
    away = spec("can_1", "can", "cylinder", (0.066, 0.066, 0.12), (3.0, 0.0, 0.5), color="red")
    model, data, specs = build([lifted, away])
    p = Perception(model, noise=NoiseConfig.zero())
    cup = p.perceive(data, specs, held="cup_1").get("cup_1")
    assert cup.position[2] == pytest.approx(0.30, abs=0.01) and cup.size[2] == pytest.approx(0.09, abs=0.01)
    scene = p.perceive(data, specs, held="can_1")
    can = scene.get("can_1")
    assert scene.held == "can_1" and can.memory and can.visibility == 0.0
    np.testing.assert_allclose(can.position, (3.0, 0.0, 0.5), atol=1e-9)
    assert can.attr("color") == "red" and can.size == pytest.approx((0.066, 0.066, 0.12))


# -- seeding ---------------------------------------------------------------------------------

def test_same_seed_gives_identical_scenes(standard):
    model, data, specs = standard
    a = Perception(model, seed=5).observe(data, specs)
    b = Perception(model, seed=5).observe(data, specs)
    assert a.scene == b.scene and a.detections == b.detections
    c = Perception(model, seed=6).perceive(data, specs)
    assert c != a.scene
    p = Perception(model, seed=5)
    first, second = p.perceive(data, specs), p.perceive(data, specs)
    assert first == a.scene and second != first  # successive observations draw fresh noise
    assert p.perceive(data, specs, seed=0) == Perception(model, seed=5).perceive(data, specs, seed=0)


def test_perceive_function_and_model_rebinding(standard):
    model, data, specs = standard
    s1 = perceive(model, data, specs, noise=NoiseConfig.zero())
    assert {o.id for o in s1.objects} == set(specs)
    other_model, other_data, other_specs = _lemon()
    p = Perception(model, noise=NoiseConfig.zero())
    s2 = p.perceive(other_data, other_specs)  # data of another model: perception re-binds
    assert [o.id for o in s2.objects] == ["lemon_1"] and p.model is other_model


# -- errors ------------------------------------------------------------------------------------

def test_bad_inputs_are_clear_errors(standard):
    model, data, specs = standard
    p = Perception(model)
    ghost = dict(specs)
    ghost["ghost_1"] = spec("ghost_1", "cup", "cylinder", (0.1, 0.1, 0.1), (0, 0, 0))
    with pytest.raises(ConfigError, match=r"specs\[ghost_1\].*no body 'obj_ghost_1'"):
        p.observe(data, ghost)
    with pytest.raises(ConfigError, match="held"):
        p.observe(data, specs, held="nothing_1")
    with pytest.raises(ConfigError, match="specs"):
        p.observe(data, [1, 2])
    with pytest.raises(ConfigError, match="top"):
        Perception(model, cameras=("top",))
    with pytest.raises(ConfigError, match="noise"):
        Perception(model, noise="loud")
    with pytest.raises(ConfigError, match="seed"):
        Perception(model, seed=1.5)


def test_objects_without_specs_are_ignored(standard):
    model, data, specs = standard
    subset = {k: specs[k] for k in ("cup_1", "lemon_1")}
    scene = Perception(model, noise=NoiseConfig.zero()).perceive(data, subset)
    assert [o.id for o in scene.objects] == ["cup_1", "lemon_1"]


# -- observation contents (speed is measured by benchmarks, not asserted in tests) ----------------

def test_observation_views(standard):
    model, data, specs = standard
    p = Perception(model, noise=NoiseConfig(), seed=0)
    p.observe(data, specs)
    obs = p.observe(data, specs)
    for v in obs.views:
        assert v.rgb.shape == (480, 640, 3) and v.depth.shape == (480, 640) and v.instances.shape == (480, 640)
        assert set(v.visibility) <= set(specs)
        assert all(m.instance_id in specs for m in v.masks)


def test_perception_outlives_the_renderer_cache(standard):
    """More models than the renderer cache holds: an older perception keeps working, and
    one whose renderer was closed re-binds."""
    model, data, specs = standard
    p = Perception(model, noise=NoiseConfig.zero())
    for _ in range(6):  # push the standard model's renderer out of the cache
        m, d, s = _lemon()
        Perception(m, noise=NoiseConfig.zero()).perceive(d, s)
    assert len(p.perceive(data, specs).objects) == len(specs)
    p.renderer.close()
    assert len(p.perceive(data, specs).objects) == len(specs) and not p.renderer.closed

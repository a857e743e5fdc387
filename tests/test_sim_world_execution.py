"""Pick and place on the simulated UF850 with mink IK and joint servos: real grasps held by
friction (no welds), placing into a bowl, and failures reported as values."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
pytest.importorskip("mink", reason="the sim extra (mink) is not installed")

from refguard.errors import ConfigError, SceneError  # noqa: E402
from refguard.sim import catalog  # noqa: E402
from refguard.sim.executor import REASONS, ExecutionResult, Executor, ExecutorConfig  # noqa: E402
from refguard.sim.world import World  # noqa: E402

pytestmark = pytest.mark.sim


def _inside_footprint(world: World, oid: str, container: str) -> bool:
    pos, _ = world.object_pose(oid)
    rpos, ryaw = world.object_pose(container)
    inner = catalog.receptacle_interior(world.spec(container))
    c, s = math.cos(ryaw), math.sin(ryaw)
    d = pos[:2] - rpos[:2]
    lx, ly = c * d[0] + s * d[1] - inner.center[0], -s * d[0] + c * d[1] - inner.center[1]
    return abs(lx) <= inner.opening[0] / 2 and abs(ly) <= inner.opening[1] / 2


def test_pick_a_lemon_and_place_it_in_the_bowl():
    w = World.from_layout([("lemon", None, 0.42, 0.16, 0.4), ("bowl", "white", 0.52, -0.14, 0.0),
                           ("bell_pepper", "red", 0.62, 0.12), ("cup", "blue", 0.38, -0.05)])
    assert w.model.neq == 0 and w.model.nmocap == 0  # nothing can weld an object to the gripper
    ex = Executor(w)
    z0 = w.object_pose("lemon_1")[0][2]
    r = ex.pick("lemon_1")
    assert r.ok and r.reason is None and r.object_id == "lemon_1", r
    assert w.held_object() == "lemon_1"
    assert w.object_pose("lemon_1")[0][2] > z0 + 0.1  # lifted by the pads' friction
    assert w.ground_truth_scene().held == "lemon_1"
    r = ex.place_in("bowl_1")
    assert r.ok, r
    w.settle(250)
    assert w.held_object() is None
    assert _inside_footprint(w, "lemon_1", "bowl_1")
    pos, _ = w.object_pose("lemon_1")
    bpos, _ = w.object_pose("bowl_1")
    assert np.linalg.norm(pos[:2] - bpos[:2]) < 0.04
    assert pos[2] < w.object_z_range("bowl_1")[1]  # below the rim
    assert "bowl_1" in w.objects_touching("lemon_1")
    # the others did not move
    assert np.allclose(w.object_pose("bell_pepper_1")[0][:2], (0.62, 0.12), atol=2e-3)
    assert np.allclose(w.object_pose("cup_1")[0][:2], (0.38, -0.05), atol=2e-3)
    assert ex.home().ok
    assert w.warnings() == {}


def test_every_graspable_category_is_lifted_and_carried():
    for name, cat in catalog.CATEGORIES.items():
        if not cat.graspable:
            continue
        w = World.from_layout([(name, None, 0.5, 0.05, 0.6)])
        ex = Executor(w)
        r = ex.pick(f"{name}_1")
        assert r.ok, (name, r)
        assert w.held_object() == f"{name}_1"
        r = ex.place_at((0.4, -0.15, 0.0))
        assert r.ok, (name, r)
        assert np.linalg.norm(w.object_pose(f"{name}_1")[0][:2] - (0.4, -0.15)) < 0.03, name
        assert w.warnings() == {}, name


def test_place_on_a_plate_and_at_a_point_with_a_yaw():
    w = World.from_layout([("carrot", None, 0.45, 0.18, 0.0), ("plate", "white", 0.48, -0.12)])
    ex = Executor(w)
    assert ex.pick("carrot_1").ok
    r = ex.place_on("plate_1")
    assert r.ok, r
    assert "plate_1" in w.objects_touching("carrot_1") and "table" not in w.objects_touching("carrot_1")
    assert ex.pick("carrot_1").ok
    r = ex.place_at((0.6, 0.15, 0.0), yaw=1.0)
    assert r.ok, r
    yaw = w.object_pose("carrot_1")[1]
    assert abs(((yaw - 1.0) + math.pi / 2) % math.pi - math.pi / 2) < 0.1  # heading, modulo pi


def test_out_of_reach_is_reported_unreachable_without_moving():
    w = World.from_layout([("lime", None, 1.05, 0.0)])
    ex = Executor(w)
    q0 = w.arm_qpos
    r = ex.pick("lime_1")
    assert (r.ok, r.reason) == (False, "unreachable"), r
    assert np.allclose(w.arm_qpos, q0)


def test_too_wide_objects_are_infeasible():
    w = World.from_layout([("bowl", None, 0.5, 0.0)])
    r = Executor(w).pick("bowl_1")
    assert (r.ok, r.reason) == (False, "infeasible")
    big = replace(catalog.make_spec("sponge", "sponge_1", (0.5, 0.0), scale=1.8), graspable=True)
    w = World.build([big])
    ex = Executor(w)
    cands = ex.grasp_candidates("sponge_1")
    assert cands and not any(c.fits for c in cands) and cands[0].width > 0.085
    r = ex.pick("sponge_1")
    assert (r.ok, r.reason) == (False, "infeasible") and "85 mm" in r.detail


def test_a_too_heavy_object_slips_out_of_the_grasp():
    heavy = replace(catalog.make_spec("lemon", "lemon_1", (0.45, 0.1)), mass=8.0)
    w = World.build([heavy])
    r = Executor(w).pick("lemon_1")
    assert (r.ok, r.reason) == (False, "slipped"), r
    assert w.held_object() is None
    assert w.object_z_range("lemon_1")[0] < 0.005  # back on the table


def test_grasping_empty_table_is_missed_and_a_low_grasp_collides():
    w = World.from_layout([("lime", None, 0.45, 0.1), ("can", "red", 0.45, -0.15)])
    ex = Executor(w)
    g = ex.grasp_candidates("lime_1")[0]
    r = ex.pick("lime_1", grasp=replace(g, position=(0.45, -0.02, g.position[2])))
    assert (r.ok, r.reason) == (False, "missed"), r
    ex.open_gripper()
    g = ex.grasp_candidates("can_1")[0]
    r = ex.pick("can_1", grasp=replace(g, position=(g.position[0], g.position[1], 0.03)))
    assert (r.ok, r.reason) == (False, "collision") and "palm" in r.detail, r
    assert ex.home().ok


def test_place_failures_are_values():
    w = World.from_layout([("lime", None, 0.45, 0.1), ("bowl", None, 0.5, -0.15), ("banana", None, 0.6, 0.15)])
    ex = Executor(w)
    r = ex.place_in("bowl_1")
    assert (r.ok, r.reason) == (False, "missed") and "nothing" in r.detail
    assert ex.pick("lime_1").ok
    r = ex.place_in("banana_1")
    assert (r.ok, r.reason) == (False, "infeasible")
    assert w.held_object() == "lime_1"
    r = ex.place_at((1.2, 0.0, 0.0))
    assert (r.ok, r.reason) == (False, "unreachable")
    with pytest.raises(SceneError):
        ex.pick("banana_1")  # still holding the lime
    with pytest.raises(SceneError):
        ex.place_in("no_such_bowl")


def test_same_seed_same_execution():
    def run():
        w = World.random(n_objects=6, counts={"bowl": 1, "lemon": 1}, categories=["apple", "carrot", "cup"], seed=11)
        ex = Executor(w)
        a = ex.pick("lemon_1")
        b = ex.place_in("bowl_1")
        return w, a, b
    (w1, a1, b1), (w2, a2, b2) = run(), run()
    assert (a1.ok, b1.ok) == (a2.ok, b2.ok) == (True, True)
    assert a1 == a2 and b1 == b2
    assert np.array_equal(w1.data.qpos, w2.data.qpos)
    assert w1.data.time == w2.data.time


def test_grasp_candidates_align_with_the_narrow_side():
    for yaw in (0.0, 0.7, -1.3):
        w = World.from_layout([("banana", None, 0.5, 0.0, yaw), ("corn", None, 0.45, -0.2, yaw)])
        ex = Executor(w)
        for oid in ("banana_1", "corn_1"):
            g = ex.grasp_candidates(oid)[0]
            closing = np.array([math.sin(g.yaw), -math.cos(g.yaw)])  # tool y axis
            long_axis = np.array([math.cos(yaw), math.sin(yaw)])
            assert abs(closing @ long_axis) < 1e-6
            assert g.fits and g.width == pytest.approx(w.spec(oid).size[2 if oid == "banana_1" else 1])
            assert g.opening > g.width
    # a round object next to a tall can: the clear grasp closes away from the can
    w = World.from_layout([("orange", None, 0.5, 0.0), ("can", None, 0.5, 0.095)])
    g = Executor(w).grasp_candidates("orange_1")[0]
    assert g.clear
    closing = np.array([math.sin(g.yaw), -math.cos(g.yaw)])
    assert abs(closing[1]) < 0.8  # not closing toward the can (+y)


def test_frames_are_recorded_while_moving():
    calls = []
    w = World.from_layout([("lime", None, 0.45, 0.1)])
    ex = Executor(w, on_frame=lambda m, d: calls.append(d.time), record_every=50)
    r = ex.pick("lime_1")
    assert r.ok
    steps = r.sim_time / w.timestep
    assert len(calls) == ex.frames_emitted
    assert abs(len(calls) - steps / 50) <= 2
    assert calls == sorted(calls)


def test_wrist_camera_looks_at_the_requested_point():
    w = World.from_layout([("lime", None, 0.5, 0.1)])
    ex = Executor(w)
    target = np.array([0.5, 0.05, 0.0])
    r = ex.move_wrist_camera_to(target, distance=0.35, elevation=math.radians(55), azimuth=math.pi + 0.4)
    assert r.ok, r
    T = w.camera_extrinsics("wrist")
    eye = T[:3, 3]
    assert np.linalg.norm(eye - target) == pytest.approx(0.35, abs=0.005)
    p = np.linalg.inv(T) @ np.r_[target, 1.0]
    K = w.camera_intrinsics("wrist")
    u, v = K.fx * p[0] / p[2] + K.cx, K.fy * p[1] / p[2] + K.cy
    assert p[2] > 0 and abs(u - 320) < 8 and abs(v - 240) < 8
    d = eye - target
    assert math.atan2(d[1], d[0]) == pytest.approx(math.pi + 0.4 - 2 * math.pi, abs=0.02)
    assert ex.home().ok


def test_result_and_config_validation():
    with pytest.raises(ValueError):
        ExecutionResult(False, "oops")
    with pytest.raises(ValueError):
        ExecutionResult(True, "missed")
    assert set(REASONS) >= {"unreachable", "ik-failed", "slipped", "collision", "missed"}
    with pytest.raises(ConfigError):
        ExecutorConfig(linear_speed=0.0)
    with pytest.raises(ConfigError):
        ExecutorConfig(joint_speed=5.0)
    w = World.from_layout([("lime", None, 0.45, 0.1)])
    with pytest.raises(ConfigError):
        Executor(w, record_every=-1)
    with pytest.raises(SceneError):
        Executor(w).move_wrist_camera_to((0.5, 0.0, 0.0), distance=5.0)


# ---------------------------------------------------------------------------------------
# Issue 11: plans executed exactly, verified grasps, verified releases
# ---------------------------------------------------------------------------------------

def test_a_pick_is_verified_and_reports_the_measured_hold():
    w = World.from_layout([("lemon", None, 0.45, 0.10, 0.3), ("cup", "blue", 0.40, -0.12)])
    ex = Executor(w)
    r = ex.pick("lemon_1")
    assert r.ok, r
    checks = dict(r.checks)
    assert checks["executed"] == 1.0 and checks["verified"] == 1.0 and "regrasped" not in checks
    # both pads squeeze the lemon along the closing direction (tool y)
    _, R = w.tcp_pose()
    f = ex.pad_forces("lemon_1", R[:, 1])
    assert f["left"] >= ex.config.grip_force_min and f["right"] >= ex.config.grip_force_min
    # the hold: the lemon's centre in the tool frame, the TCP above its lowest point, the jaw gap
    ox, oy, oz, dyaw, below, opening = r.hold
    tcp, R = w.tcp_pose()
    pos, _ = w.object_pose("lemon_1")
    assert np.allclose(tcp + R @ np.array([ox, oy, oz]), pos, atol=1e-6)
    assert below == pytest.approx(tcp[2] - w.object_z_range("lemon_1")[0], abs=1e-6)
    assert opening == pytest.approx(w.gripper_opening(), abs=1e-6) and 0.03 < opening < 0.08


def test_a_planned_grasp_is_executed_as_is_and_checked_before_moving():
    w = World.from_layout([("lemon", None, 0.45, 0.10, 0.0), ("sponge", None, 0.45, 0.175, 0.0)])
    ex = Executor(w)
    g = ex.grasp_candidates("lemon_1")[0]
    # the jaws closing along y reach the sponge: the pre-motion check refuses without moving
    bad = replace(g, yaw=0.0, opening=0.085, exact_yaw=True)
    q0 = w.arm_qpos
    r = ex.pick("lemon_1", grasp=bad)
    assert not r.ok and r.reason == "blocked" and "sponge_1" in r.detail, r
    assert np.allclose(w.arm_qpos, q0)
    # an exact tool yaw and opening are what the arm does
    good = replace(g, yaw=math.pi / 2, opening=0.07, exact_yaw=True)
    r = ex.pick("lemon_1", grasp=good)
    assert r.ok, r
    _, R = w.tcp_pose()
    assert abs(math.sin(math.atan2(R[1, 0], R[0, 0]) - math.pi / 2)) < 0.05


def test_a_release_opens_a_little_waits_until_still_and_watches_the_neighbours():
    w = World.from_layout([("lemon", None, 0.42, 0.16, 0.4), ("bowl", "white", 0.52, -0.14, 0.0)])
    ex = Executor(w)
    assert ex.pick("lemon_1").ok
    held_gap = w.gripper_opening()
    r = ex.place_in("bowl_1")
    assert r.ok, r
    checks = dict(r.checks)
    assert checks["released"] == 1.0 and checks["settled"] == 1.0
    assert checks["displaced"] <= ex.config.disturb_tolerance
    assert w.gripper_opening() <= held_gap + ex.config.release_open + 0.003  # opened only a little
    assert w.held_object() is None and "bowl_1" in w.objects_touching("lemon_1")


def test_a_neighbour_dragged_on_the_retreat_is_reported_disturbed():
    from refguard.sim import executor as E
    w = World.from_layout([("lemon", None, 0.42, 0.16, 0.4), ("bowl", "white", 0.52, -0.14, 0.0),
                           ("can", "red", 0.40, -0.10)])
    ex = Executor(w)
    assert ex.pick("lemon_1").ok
    real = ex._displaced

    def dragged(before, with_lift=False):  # the bowl rose with the pads by 16 cm
        if with_lift:
            return ("bowl_1", 0.16, 0.16)
        return real(before)
    ex._displaced = dragged  # type: ignore[method-assign]
    r = ex.place_in("bowl_1")
    assert not r.ok and r.reason == "disturbed" and "bowl_1" in r.detail and "lifted 160 mm" in r.detail, r
    assert "disturbed" in E.REASONS

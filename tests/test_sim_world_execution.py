"""Pick and place on the simulated UF850 with mink IK and joint servos: real grasps held by
friction (no welds), placing into a bowl, and failures reported as values.

The executor runs planned grasps and releases only (it has no grasp sampler or gripper
model of its own): the grasps here come from the one sampler (runtime.planner.plan_pick on
the true scene), the releases from plan_place_goal or, for a point on the table, from the
measured hold (HeldGrasp.tcp_for), and the pre-motion check is SimEnv's (the planner's
gripper model on the world's boxes)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
pytest.importorskip("mink", reason="the sim extra (mink) is not installed")

from refguard.errors import ConfigError, SceneError  # noqa: E402
from refguard.runtime.motion import HeldGrasp  # noqa: E402
from refguard.runtime.planner import GoalRow, PlanningState, plan_pick, plan_place_goal  # noqa: E402
from refguard.runtime.sim_env import SimKinematics, grasp_candidate, release_pose, world_gripper_check  # noqa: E402
from refguard.sim import catalog  # noqa: E402
from refguard.sim.executor import (REASONS, ExecutionResult, Executor, ExecutorConfig, GraspCandidate,  # noqa: E402
                                   ReleasePose)
from refguard.sim.types import TABLE_TOP_Z  # noqa: E402
from refguard.sim.world import World, wrap_angle  # noqa: E402

pytestmark = pytest.mark.sim

KIN = SimKinematics()
TRUE = PlanningState(position_sigma=0.0)  # planned on the true scene


def executor(w: World, **kw) -> Executor:
    return Executor(w, gripper_check=world_gripper_check(w), **kw)


def planned_grasp(w: World, oid: str) -> tuple[GraspCandidate, tuple]:
    pr = plan_pick(w.ground_truth_scene(cameras=()), oid, kinematics=KIN, state=TRUE)
    assert pr.plan is not None, pr.detail
    g = grasp_candidate(pr.plan, oid)
    assert g is not None
    return g, tuple(pr.plan.grasp.path)


def pick(ex: Executor, oid: str):
    g, path = planned_grasp(ex.world, oid)
    return ex.pick(oid, grasp=g, path=path or None)


def hold_of(ex: Executor) -> HeldGrasp:
    held = ex.world.held_object()
    m = ex.measure_hold(held)
    size = ex.world.ground_truth_scene(cameras=()).get(held).size
    return HeldGrasp((m[0], m[1], m[2]), m[3], m[4], m[5], measured=True, size=tuple(size))


def planned_release(ex: Executor, dest: str, relation: str) -> ReleasePose:
    w = ex.world
    gt = w.ground_truth_scene(cameras=())
    pr = plan_place_goal(gt, w.held_object(), dest, relation, [GoalRow(1.0, "robot", ())], kinematics=KIN,
                         state=PlanningState(hold_of(ex), 0.0))
    assert pr.plan is not None, pr.detail
    r = release_pose(pr.plan)
    assert r is not None
    return r


def release_at(ex: Executor, xy, yaw: float | None = None) -> ReleasePose:
    """A hand-made release of the held object on the table at ``xy`` (final heading ``yaw``,
    None: as held), 12 mm above the table, with the wrist turned least."""
    w = ex.world
    held = w.held_object()
    hold = hold_of(ex)
    size = w.spec(held).size
    _, obj_yaw = w.object_pose(held)
    goal_yaw = obj_yaw if yaw is None else yaw
    centre = (float(xy[0]), float(xy[1]), TABLE_TOP_Z + size[2] / 2 + 0.012)
    _, R = w.tcp_pose()
    now = math.atan2(R[1, 0], R[0, 0])
    tcp, psi = min((hold.tcp_for(centre, goal_yaw, f) for f in (0, 1)), key=lambda t: abs(wrap_angle(t[1] - now)))
    return ReleasePose(tcp, psi, min(0.085, hold.opening + 0.01))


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
    ex = executor(w)
    z0 = w.object_pose("lemon_1")[0][2]
    r = pick(ex, "lemon_1")
    assert r.ok and r.reason is None and r.object_id == "lemon_1", r
    assert w.held_object() == "lemon_1"
    assert w.object_pose("lemon_1")[0][2] > z0 + 0.1  # lifted by the pads' friction
    assert w.ground_truth_scene().held == "lemon_1"
    r = ex.place_in("bowl_1", release=planned_release(ex, "bowl_1", "in"))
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
        ex = executor(w)
        r = pick(ex, f"{name}_1")
        assert r.ok, (name, r)
        assert w.held_object() == f"{name}_1"
        r = ex.place_at((0.4, -0.15, 0.0), release=release_at(ex, (0.4, -0.15)))
        assert r.ok, (name, r)
        assert np.linalg.norm(w.object_pose(f"{name}_1")[0][:2] - (0.4, -0.15)) < 0.03, name
        assert w.warnings() == {}, name


def test_place_on_a_plate_and_at_a_point_with_a_yaw():
    w = World.from_layout([("carrot", None, 0.45, 0.18, 0.0), ("plate", "white", 0.48, -0.12)])
    ex = executor(w)
    assert pick(ex, "carrot_1").ok
    r = ex.place_on("plate_1", release=planned_release(ex, "plate_1", "on"))
    assert r.ok, r
    assert "plate_1" in w.objects_touching("carrot_1") and "table" not in w.objects_touching("carrot_1")
    assert pick(ex, "carrot_1").ok
    r = ex.place_at((0.6, 0.15, 0.0), release=release_at(ex, (0.6, 0.15), yaw=1.0))
    assert r.ok, r
    yaw = w.object_pose("carrot_1")[1]
    # heading, modulo pi; the hand-made release uses the hold measured after the lift, and the
    # thin carrot turns a little in the pads while the wrist turns by ~1 rad (0.2 rad seen)
    assert abs(((yaw - 1.0) + math.pi / 2) % math.pi - math.pi / 2) < 0.25


def test_out_of_reach_is_reported_unreachable_without_moving():
    w = World.from_layout([("lime", None, 1.05, 0.0)])
    ex = executor(w)
    q0 = w.arm_qpos
    # the planner finds no reachable grasp; a grasp made anyway is refused before moving
    assert plan_pick(w.ground_truth_scene(cameras=()), "lime_1", kinematics=KIN, state=TRUE).plan is None
    pos, _ = w.object_pose("lime_1")
    r = ex.pick("lime_1", grasp=GraspCandidate("lime_1", (float(pos[0]), float(pos[1]), 0.03), math.pi / 2, 0.05,
                                               0.075, True, exact_yaw=True))
    assert (r.ok, r.reason) == (False, "unreachable"), r
    assert np.allclose(w.arm_qpos, q0)


def test_too_wide_objects_are_infeasible():
    w = World.from_layout([("bowl", None, 0.5, 0.0)])
    r = executor(w).pick("bowl_1", grasp=GraspCandidate("bowl_1", (0.5, 0.0, 0.05), 0.0, 0.16, 0.085, False))
    assert (r.ok, r.reason) == (False, "infeasible") and "not graspable" in r.detail
    # wider than the 85 mm stroke every way: the one grasp sampler finds nothing to execute
    big = replace(catalog.make_spec("sponge", "sponge_1", (0.5, 0.0), scale=1.8), graspable=True)
    w = World.build([big])
    pr = plan_pick(w.ground_truth_scene(cameras=()), "sponge_1", kinematics=KIN, state=TRUE)
    assert pr.plan is None and pr.reason == "infeasible", pr


def test_a_too_heavy_object_slips_out_of_the_grasp():
    heavy = replace(catalog.make_spec("lemon", "lemon_1", (0.45, 0.1)), mass=8.0)
    w = World.build([heavy])
    r = pick(executor(w), "lemon_1")
    assert (r.ok, r.reason) == (False, "slipped"), r
    assert w.held_object() is None
    assert w.object_z_range("lemon_1")[0] < 0.005  # back on the table


def test_grasping_empty_table_is_missed_and_a_low_grasp_collides():
    w = World.from_layout([("lime", None, 0.45, 0.1), ("can", "red", 0.45, -0.15)])
    ex = executor(w)
    g, _ = planned_grasp(w, "lime_1")
    r = ex.pick("lime_1", grasp=replace(g, position=(0.45, -0.02, g.position[2])))
    assert (r.ok, r.reason) == (False, "missed"), r
    ex.open_gripper()
    g, _ = planned_grasp(w, "can_1")
    r = ex.pick("can_1", grasp=replace(g, position=(g.position[0], g.position[1], 0.03)))
    assert (r.ok, r.reason) == (False, "collision") and "palm" in r.detail, r
    assert ex.home().ok


def test_place_failures_are_values():
    w = World.from_layout([("lime", None, 0.45, 0.1), ("bowl", None, 0.5, -0.15), ("banana", None, 0.6, 0.15)])
    ex = executor(w)
    anywhere = ReleasePose((0.5, -0.15, 0.12), 0.0)
    r = ex.place_in("bowl_1", release=anywhere)
    assert (r.ok, r.reason) == (False, "missed") and "nothing" in r.detail
    assert pick(ex, "lime_1").ok
    r = ex.place_in("banana_1", release=anywhere)
    assert (r.ok, r.reason) == (False, "infeasible")
    assert w.held_object() == "lime_1"
    r = ex.place_at((1.2, 0.0, 0.0), release=release_at(ex, (1.2, 0.0)))
    assert (r.ok, r.reason) == (False, "unreachable")
    with pytest.raises(SceneError):
        ex.pick("banana_1", grasp=GraspCandidate("banana_1", (0.6, 0.15, 0.03), 0.0, 0.04, 0.07, True))  # holding
    with pytest.raises(SceneError):
        ex.place_in("no_such_bowl", release=anywhere)
    with pytest.raises(ConfigError, match="release"):
        ex.place_in("bowl_1", release=None)  # type: ignore[arg-type]


def test_same_seed_same_execution():
    def run():
        w = World.random(n_objects=6, counts={"bowl": 1, "lemon": 1}, categories=["apple", "carrot", "cup"], seed=11)
        ex = executor(w)
        a = pick(ex, "lemon_1")
        b = ex.place_in("bowl_1", release=planned_release(ex, "bowl_1", "in"))
        return w, a, b
    (w1, a1, b1), (w2, a2, b2) = run(), run()
    assert (a1.ok, b1.ok) == (a2.ok, b2.ok) == (True, True)
    assert a1 == a2 and b1 == b2
    assert np.array_equal(w1.data.qpos, w2.data.qpos)
    assert w1.data.time == w2.data.time


def test_frames_are_recorded_while_moving():
    calls = []
    w = World.from_layout([("lime", None, 0.45, 0.1)])
    ex = executor(w, on_frame=lambda m, d: calls.append(d.time), record_every=50)
    r = pick(ex, "lime_1")
    assert r.ok
    steps = r.sim_time / w.timestep
    assert len(calls) == ex.frames_emitted
    assert abs(len(calls) - steps / 50) <= 2
    assert calls == sorted(calls)


def test_wrist_camera_looks_at_the_requested_point():
    w = World.from_layout([("lime", None, 0.5, 0.1)])
    ex = Executor(w)  # looking needs no gripper check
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
    # no plan, or no gripper check: the executor does not move
    with pytest.raises(ConfigError, match="grasp"):
        executor(w).pick("lime_1", grasp=None)  # type: ignore[arg-type]
    g, _ = planned_grasp(w, "lime_1")
    with pytest.raises(ConfigError, match="gripper_check"):
        Executor(w).pick("lime_1", grasp=g)


# ---------------------------------------------------------------------------------------
# Issue 11: plans executed exactly, verified grasps, verified releases
# ---------------------------------------------------------------------------------------

def test_a_pick_is_verified_and_reports_the_measured_hold():
    w = World.from_layout([("lemon", None, 0.45, 0.10, 0.3), ("cup", "blue", 0.40, -0.12)])
    ex = executor(w)
    r = pick(ex, "lemon_1")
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
    ex = executor(w)
    g, _ = planned_grasp(w, "lemon_1")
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
    ex = executor(w)
    assert pick(ex, "lemon_1").ok
    held_gap = w.gripper_opening()
    r = ex.place_in("bowl_1", release=planned_release(ex, "bowl_1", "in"))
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
    ex = executor(w)
    assert pick(ex, "lemon_1").ok
    rel = planned_release(ex, "bowl_1", "in")
    real = ex._displaced

    def dragged(before, with_lift=False):  # the bowl rose with the pads by 16 cm
        if with_lift:
            return ("bowl_1", 0.16, 0.16)
        return real(before)
    ex._displaced = dragged  # type: ignore[method-assign]
    r = ex.place_in("bowl_1", release=rel)
    assert not r.ok and r.reason == "disturbed" and "bowl_1" in r.detail and "lifted 160 mm" in r.detail, r
    assert "disturbed" in E.REASONS


def test_every_executor_failure_reason_is_a_failure_code():
    """The sim executor's reasons reach the agent as :class:`FailureCode` values (``ik-failed``
    was a reason no code named, so the recovery rules never saw it)."""
    from refguard.runtime.motion import FAILURE_CODES
    from refguard.runtime.recovery import RECOVERABLE
    from refguard.runtime.sim_env import failure_code
    assert {failure_code(r) for r in REASONS} <= set(FAILURE_CODES)
    assert failure_code("missed") == "nothing-grasped" and failure_code(None) == "failed"
    assert "ik-failed" in RECOVERABLE and "unreachable" not in RECOVERABLE

"""The one gripper model and the planner's samplers (issue 11): the model read from the MJCF,
the boxes at a tool pose and their clearance, grasp sampling (long axis, yaw, opening,
noise margin), placement sampling (contours, interior, posterior-aware), travel paths, and
the property that a pose the planner accepts passes the executor's own check."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from refguard.runtime.gripper import (GRIPPER_XML, Boxes, gripper_boxes, gripper_clearance, gripper_model,
                                      load_gripper, obstacle_boxes)
from refguard.runtime.motion import HeldGrasp, WorkspaceKinematics
from refguard.runtime.planner import (GoalRow, PlannerConfig, PlanningState, check_grasp, check_place, chord,
                                      grasp_height, plan_pick, plan_place_goal, sample_grasps)
from refguard.runtime.scene_env import SceneEnv
from refguard.sim.detector import NoiseConfig

from test_runtime_kit import o, world

M = gripper_model()
EXACT = PlanningState(None, 0.0)


# ---------------------------------------------------------------------------- gripper model
def test_model_is_read_from_the_mjcf():
    assert M.source == str(GRIPPER_XML)
    names = {p.name for p in M.parts}
    assert {"palm", "camera_housing", "left_pad", "right_pad", "coupling"} <= names
    assert M.max_opening == pytest.approx(0.085)
    assert M.tip_below_tcp == pytest.approx(0.02)
    assert M.palm_above_tcp == pytest.approx(0.05)
    assert M.closed_gap == pytest.approx(0.0)


def test_model_agrees_with_the_compiled_mjcf():
    mujoco = pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    m = mujoco.MjModel.from_xml_path(str(GRIPPER_XML))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    tcp = d.site("tcp").xpos
    for part in M.parts:
        g = m.geom(part.name)
        if part.name == "coupling":
            continue  # a cylinder: the box is its bounding box
        assert np.allclose(g.size, part.half, atol=1e-9)
        assert np.allclose(d.geom(part.name).xpos - tcp, part.center, atol=1e-9) or part.finger != 0
    j = m.joint("left_finger")
    assert M.finger_travel == pytest.approx(float(j.range[1] - j.range[0]))


def test_bad_mjcf_is_a_config_error(tmp_path):
    from refguard.errors import ConfigError
    p = tmp_path / "g.xml"
    p.write_text("<mujoco><worldbody/></mujoco>")
    with pytest.raises(ConfigError):
        load_gripper(p)


@pytest.mark.parametrize("psi", [0.0, 0.7, -2.0])
@pytest.mark.parametrize("opening", [0.0, 0.04, 0.085])
def test_pads_open_symmetrically_along_the_closing_direction(psi, opening):
    tcp = np.array([0.5, 0.1, 0.05])
    b = gripper_boxes(M, tcp, psi, opening, parts=["left_pad", "right_pad"])
    phi = psi - math.pi / 2
    u = np.array([math.cos(phi), math.sin(phi)])
    s = sorted(float((c[:2] - tcp[:2]) @ u) for c in b.centres)
    assert s[0] == pytest.approx(-(opening / 2 + M.pad_thickness / 2))
    assert s[1] == pytest.approx(opening / 2 + M.pad_thickness / 2)
    assert np.allclose(b.bottom, tcp[2] - M.tip_below_tcp)


def test_camera_housing_is_on_the_tool_x_side():
    b = gripper_boxes(M, np.array([0.5, 0.0, 0.1]), 0.0, 0.05, parts=["camera_housing"])
    assert b.centres[0, 0] > 0.5 + 0.03


def test_clearance_of_a_neighbour_beside_a_pad_and_below_the_tips():
    tcp = (0.5, 0.0, 0.05)
    # psi = 0: the jaws close along world y; a pad's outer face at opening/2 + thickness
    face = 0.05 / 2 + M.pad_thickness
    side = obstacle_boxes([world(o("c", "can", 0.5, face + 0.006 + 0.033)).objects[0]])[0]
    pads = ["left_pad", "right_pad"]
    c = gripper_clearance(M, tcp, 0.0, 0.05, side, margin=0.005, parts=pads)
    assert c.gap[0] == pytest.approx(0.006, abs=1e-9) and c.free[0]
    assert not gripper_clearance(M, tcp, 0.0, 0.05, side, margin=0.007, parts=pads).free[0]
    # the 12 cm can reaches the palm's height, and the palm (116 mm across the jaws) overlaps it
    whole = gripper_clearance(M, tcp, 0.0, 0.05, side, margin=0.005)
    assert not whole.free[0] and M.parts[int(whole.part[0])].name == "palm"
    flat = obstacle_boxes([world(o("p", "plate", 0.5, 0.12)).objects[0]])[0]  # 18 mm high: below the tips
    assert gripper_clearance(M, tcp, 0.0, 0.05, flat, margin=0.005, z_margin=0.003).free[0]


def test_a_receptacle_is_walls_the_pads_may_enter():
    bowl = world(o("b", "bowl", 0.5, 0.0)).objects[0]
    boxes, names = obstacle_boxes([bowl])
    assert len(boxes) == 5 and names[-1].endswith("(floor)")
    inside = gripper_clearance(M, (0.5, 0.0, bowl.bottom + 0.04), 0.0, 0.03, boxes, margin=0.003)
    assert inside.free[0]


# ---------------------------------------------------------------------------- grasps
def test_chord_of_a_box():
    banana = world(o("b", "banana", 0.5, 0.0)).objects[0]  # 0.19 x 0.06, yaw 0
    assert chord(banana, (0.5, 0.0), math.pi / 2, 0.011) == pytest.approx((-0.03, 0.03))
    s0, s1 = chord(banana, (0.5, 0.0), math.pi / 2 + math.radians(15), 0.011)
    full = 0.19 * math.sin(math.radians(15)) + 0.06 * math.cos(math.radians(15))
    assert 0.06 < s1 - s0 < full
    assert chord(banana, (0.7, 0.0), math.pi / 2, 0.011) is None  # the pads' band misses it


def test_grasp_moves_along_the_long_axis_away_from_a_crowded_end():
    # a can right beside one end of the cucumber-like box: the centre grasp's pads hit it
    w = world(o("e", "eggplant", 0.5, 0.0), o("c", "can", 0.5 - 0.045, 0.066 / 2 + 0.033 + 0.004))
    r = plan_pick(w, "e", state=EXACT)
    assert r.ok
    g = r.plan.grasp
    assert g.position[0] > 0.5 + 0.005  # moved towards the free end
    assert check_grasp(w, "e", g)[0]


def test_margin_grows_with_perception_noise():
    # two cans 8 mm from the lemon's sides: room at zero noise, not at 1 cm
    lemon = o("l", "lemon", 0.5, 0.0, yaw=math.pi / 2)
    w = world(lemon, o("c1", "can", 0.5, 0.027 + 0.008 + 0.033 + 0.03), o("c2", "can", 0.5, -(0.027 + 0.008 + 0.033 + 0.03)))
    cfg = PlannerConfig(noise_k=1.0)
    assert plan_pick(w, "l", config=cfg, state=PlanningState(None, 0.0)).ok
    tight = plan_pick(w, "l", config=cfg, state=PlanningState(None, 0.03))
    # room only within the noise margin: look again rather than give up
    assert not tight.ok and (tight.route, tight.reason) == ("reobserve", "perception-weak")
    # boxes the perception fits 1 cm a side too small: the neighbours are grown for the check
    grown = plan_pick(w, "l", config=cfg, state=PlanningState(None, 0.0, box_inflation=0.01))
    assert grown.ok and check_grasp(w, "l", grown.plan.grasp, config=cfg, inflation=0.01)[0]
    big = world(lemon, o("c1", "can", 0.5, 0.027 + 0.008 + 0.033 + 0.03, size=(0.086, 0.086, 0.12)),
                o("c2", "can", 0.5, -(0.027 + 0.008 + 0.033 + 0.03), size=(0.086, 0.086, 0.12)))
    assert check_grasp(big, "l", grown.plan.grasp, config=cfg)[0]  # the same cans 1 cm a side bigger


def test_palm_is_checked_against_tall_neighbours():
    # a 30 cm box beside a short carrot: pads clear it, the palm (58 mm half width) would not
    w = world(o("k", "carrot", 0.5, 0.0), o("x", "box", 0.5, 0.034 / 2 + 0.06 + 0.035, size=(0.12, 0.07, 0.3)))
    for g in sample_grasps(w, "k", state=EXACT):
        if g.feasible:
            boxes, _ = obstacle_boxes([w.get("x")])
            assert gripper_clearance(M, g.position, g.tool_yaw, g.opening, boxes, margin=0.003).free[0]


def test_grasp_height_keeps_palm_and_tips_clear():
    for cat in ("banana", "can", "carrot", "pepper"):
        n = world(o("a", cat, 0.5, 0.0)).objects[0]
        z = grasp_height(n, PlannerConfig())
        assert z - M.tip_below_tcp >= n.bottom - 1e-9 or z - M.tip_below_tcp >= 0.0
        assert z + M.palm_above_tcp >= n.top


def test_every_waypoint_is_reachable_and_the_travel_clears_the_tallest_object():
    mink = pytest.importorskip("mink", reason="the sim extra (mink) is not installed")  # noqa: F841
    from refguard.sim.ik import top_down_rotation, within_reach

    class Shell:
        def reachable(self, p, yaw=0.0):
            return within_reach(p, top_down_rotation(yaw + math.pi / 2)[:, 2])

        def reachable_tool(self, p, psi):
            return within_reach(p, top_down_rotation(psi)[:, 2])

    w = world(o("l", "lemon", 0.78, 0.05), o("x", "box", 0.55, 0.03, size=(0.08, 0.08, 0.2)))
    r = plan_pick(w, "l", kinematics=Shell(), state=EXACT)
    assert r.ok
    path = r.plan.grasp.path
    assert len(path) == 4 and all(Shell().reachable_tool(p, r.plan.grasp.tool_yaw) for p in path)
    assert path[0][2] - M.tip_below_tcp >= 0.2  # above the 20 cm box next to the leg from home
    assert path[0][2] < 0.45  # not the home height, which is out of reach this far out


# ---------------------------------------------------------------------------- placements
def _held(w, oid):
    return w.with_held(oid)


def test_next_to_takes_the_tightest_gap_that_passes():
    w = _held(world(o("l", "lemon", 0.35, 0.2), o("c", "cup", 0.55, -0.05)), "l")
    r = plan_place_goal(w, "l", "c", "next_to", [GoalRow(1.0, "robot", ("c",))], state=EXACT)
    assert r.ok and r.plan.gap is not None
    cfg = PlannerConfig()
    # no blanket 25 mm finger margin on the anchor: the tightest gap with the settling slack
    assert r.plan.gap == pytest.approx(cfg.object_margin + cfg.place_slack, abs=1e-6)
    assert check_place(w, r.plan)[0]


def test_next_to_in_clutter_finds_a_gap_the_old_finger_margin_refused():
    # the cup is boxed in on three sides 35 mm away: only a tight placement on the fourth works
    objs = [o("l", "lemon", 0.35, 0.25), o("c", "cup", 0.55, 0.0),
            o("a", "can", 0.55, 0.034 + 0.035 + 0.033), o("b", "can", 0.55, -(0.034 + 0.035 + 0.033)),
            o("d", "can", 0.55 + 0.034 + 0.035 + 0.033, 0.0)]
    w = _held(world(*objs), "l")
    r = plan_place_goal(w, "l", "c", "next_to", [GoalRow(1.0, "robot", ("c",))], state=EXACT)
    assert r.ok and r.plan.position[0] < 0.55  # on the free (robot) side
    assert check_place(w, r.plan)[0]


def test_in_samples_the_interior_footprint():
    w = _held(world(o("l", "lemon", 0.35, 0.2), o("b", "bowl", 0.6, -0.1)), "l")
    r = plan_place_goal(w, "l", "b", "in", [GoalRow(1.0, "robot", ("b",))], state=EXACT)
    assert r.ok
    x, y, _ = r.plan.position
    assert math.hypot(x - 0.6, y + 0.1) <= 0.08 - 0.012
    assert check_place(w, r.plan)[0]


def test_the_measured_hold_moves_the_tool_not_the_object():
    w = _held(world(o("l", "lemon", 0.35, 0.2), o("c", "cup", 0.55, -0.05)), "l")
    hold = HeldGrasp((0.02, 0.0, 0.0), 0.3, 0.026, 0.054, measured=True)
    r = plan_place_goal(w, "l", "c", "next_to", [GoalRow(1.0, "robot", ("c",))], state=PlanningState(hold, 0.0))
    assert r.ok and r.plan.held == hold
    centre, yaw = hold.object_pose(r.plan.tcp, r.plan.tool_yaw)
    assert centre[:2] == pytest.approx(r.plan.position[:2], abs=1e-9)
    assert (yaw - r.plan.yaw) % math.pi == pytest.approx(0.0, abs=1e-9) or \
        (yaw - r.plan.yaw) % math.pi == pytest.approx(math.pi, abs=1e-9)


def test_a_pose_must_satisfy_every_heavy_row():
    w = _held(world(o("l", "lemon", 0.42, 0.15), o("p", "plate", 0.55, -0.05)), "l")
    rows = [GoalRow(0.5, "robot", ("p",)), GoalRow(0.5, "external", ("p",))]
    r = plan_place_goal(w, "l", "p", "left_of", rows, state=EXACT)
    assert not r.ok and r.route == "clarify"


# ---------------------------------------------------------------------------- property
CATS = ("lemon", "apple", "banana", "carrot", "can", "cup", "pepper", "eggplant")


@st.composite
def tabletops(draw):
    n = draw(st.integers(2, 6))
    objs = []
    for k in range(n):
        cat = draw(st.sampled_from(CATS + ("bowl",)))
        x = draw(st.floats(0.32, 0.68))
        y = draw(st.floats(-0.25, 0.25))
        yaw = draw(st.floats(-math.pi, math.pi))
        objs.append(o(f"{cat}_{k}", cat, x, y, yaw=yaw))
    w = world(*objs)
    from refguard.graph import SceneGraph
    g = SceneGraph(w)
    gap = g.gap_xy + np.eye(g.n)
    assume(gap.min() > 0.003)  # a valid tabletop: nothing overlaps
    return w


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(tabletops(), st.data())
def test_planner_accepted_poses_pass_the_executors_own_check(w, data):
    graspable = [x.id for x in w.objects if x.graspable]
    assume(graspable)
    target = data.draw(st.sampled_from(graspable))
    env = SceneEnv(w, noise=NoiseConfig.zero(), kinematics=WorkspaceKinematics())
    pr = plan_pick(w, target, state=EXACT)
    if pr.ok:
        assert check_grasp(w, target, pr.plan.grasp)[0]
        out = env.execute(pr.plan)
        assert out.ok and out.acted_on == target, out.detail
        held = env.ground_truth()
        dest = data.draw(st.sampled_from([x.id for x in held.objects if x.id != target]))
        relation = "in" if held.get(dest).receptacle else data.draw(st.sampled_from(["next_to", "left_of", "near"]))
        pl = plan_place_goal(held, target, dest, relation, [GoalRow(1.0, "robot", (dest,))],
                             state=PlanningState(env.held_grasp, 0.0))
        if pl.ok:
            assert check_place(held, pl.plan)[0]
            out2 = env.execute(pl.plan)
            assert out2.ok, out2.detail
            placed = env.ground_truth().get(target)
            assert placed.position[:2] == pytest.approx(pl.plan.position[:2], abs=1e-6)

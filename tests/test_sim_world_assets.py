"""Every model compiles and steps without a MuJoCo warning: the arm alone, the gripper
alone, the arm with the gripper, and the tabletop with each catalogue category. Also the
catalogue's shapes against their declared sizes."""

from __future__ import annotations

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
pytest.importorskip("mink", reason="the sim extra (mink) is not installed")

from refguard.errors import SceneError  # noqa: E402
from refguard.sim import catalog  # noqa: E402
from refguard.sim import world as W  # noqa: E402
from refguard.sim.types import TABLE_TOP_Z  # noqa: E402


def _step_clean(model, data, n):
    for _ in range(n):
        mujoco.mj_step(model, data)
    assert not np.any(data.warning.number), {mujoco.mjtWarning(i).name: int(k)
                                            for i, k in enumerate(data.warning.number) if k}
    assert np.all(np.isfinite(data.qpos))


def test_arm_alone_compiles_holds_and_tracks_without_warnings():
    m = mujoco.MjModel.from_xml_path(str(W.ARM_XML))
    assert m.nq == 6 and m.nu == 6
    d = mujoco.MjData(m)
    target = np.array([0.3, -0.5, -1.2, 0.4, 0.8, -0.3])
    d.ctrl[:] = target
    _step_clean(m, d, 1500)  # 3 s: the servos reach the target
    assert np.max(np.abs(d.qpos - target)) < 2e-3


def test_arm_limits_and_servos_match_the_published_figures():
    m = mujoco.MjModel.from_xml_path(str(W.ARM_XML))
    lim = {m.joint(i).name: tuple(m.jnt_range[i]) for i in range(m.njnt)}
    two_pi = 2 * math.pi
    expected = {"joint1": (-two_pi, two_pi), "joint2": (-2.3038, 2.3038), "joint3": (-4.2237, 0.0611),
                "joint4": (-two_pi, two_pi), "joint5": (-2.1642, 2.1642), "joint6": (-two_pi, two_pi)}
    for name, (lo, hi) in expected.items():
        assert lim[name] == pytest.approx((lo, hi), abs=1e-6)
    for i in range(m.nu):  # position servos: gain kp, bias -kp on the joint angle
        assert m.actuator_gainprm[i, 0] > 0 and m.actuator_biasprm[i, 1] == -m.actuator_gainprm[i, 0]
    assert np.allclose(W.JOINT_LIMITS, [expected[f"joint{k}"] for k in range(1, 7)], atol=1e-6)


def test_gripper_alone_compiles_steps_and_has_an_85mm_stroke():
    m = mujoco.MjModel.from_xml_path(str(W.GRIPPER_XML))
    d = mujoco.MjData(m)
    d.ctrl[:] = W.FINGER_TRAVEL
    _step_clean(m, d, 500)
    lp = d.geom("left_pad")
    rp = d.geom("right_pad")
    half_t = m.geom("left_pad").size[1]
    gap = (lp.xpos[1] - half_t) - (rp.xpos[1] + half_t)
    assert gap == pytest.approx(0.085, abs=1e-3)
    d.ctrl[:] = 0.0
    _step_clean(m, d, 300)
    assert d.qpos.sum() < 0.002  # closed


def test_arm_with_gripper_names_and_stepping():
    m = W.robot_model()
    names = {m.camera(i).name for i in range(m.ncam)}
    assert W.WRIST_CAMERA in names
    for site in (W.TCP_SITE, W.WRIST_CAMERA_SITE, "flange"):
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, site) >= 0
    d = mujoco.MjData(m)
    d.qpos[:6] = W.HOME_QPOS
    d.ctrl[:6] = W.HOME_QPOS
    d.ctrl[6:] = W.FINGER_TRAVEL
    _step_clean(m, d, 500)
    assert np.max(np.abs(d.qpos[:6] - W.HOME_QPOS)) < 2e-3


@pytest.mark.sim
@pytest.mark.parametrize("name", sorted(catalog.CATEGORIES))
def test_every_category_compiles_rests_and_steps_without_warnings(name):
    spec = catalog.make_spec(name, f"{name}_1", (0.5, 0.0), yaw=0.4)
    w = W.World.build([spec], settle_steps=0)
    w.settle(500)  # 1 s
    assert w.warnings() == {}
    pos, yaw = w.object_pose(spec.id)
    assert np.linalg.norm(pos - np.array(spec.position)) < 2e-3  # stays put: no rolling, no sinking
    assert abs(W.wrap_angle(yaw - spec.yaw)) < 0.02
    assert np.linalg.norm(w.velocity(spec.id)) < 2e-3  # at rest (mm/s creep at most)
    assert w.objects_touching(spec.id) == ("table",)


@pytest.mark.parametrize("name", sorted(catalog.CATEGORIES))
def test_shape_extent_matches_the_declared_size(name):
    spec = catalog.make_spec(name, "x_1", (0.5, 0.0))
    lo, hi = catalog.parts_extent(catalog.object_parts(spec))
    size = np.array(spec.size)
    assert np.all(hi - lo <= size + 1e-3), (hi - lo, size)
    assert np.all(hi - lo >= size - 0.016), (hi - lo, size)
    assert lo[2] == pytest.approx(-size[2] / 2, abs=1e-4)  # lowest geom exactly on the table
    assert spec.position[2] == pytest.approx(TABLE_TOP_Z + size[2] / 2)


def test_catalogue_content():
    cats = catalog.CATEGORIES
    assert len(cats) >= 20
    for required in ("banana", "carrot", "bell_pepper", "lemon", "eggplant", "apple", "orange", "potato",
                     "corn", "tomato", "bowl", "plate", "cup", "mug", "container", "can"):
        assert required in cats
    assert set(cats["bell_pepper"].colors) >= {"red", "green", "yellow"}
    for c in cats.values():
        assert c.kind in catalog.KINDS
        assert all(col in catalog.COLORS for col in c.colors)
        assert c.mass > 0 and all(v > 0 for v in c.size)
        if c.graspable:  # graspable categories fit the 85 mm stroke across their narrow side
            assert catalog.fits_gripper(min(c.size[:2]))
    for r in ("bowl", "cup", "container"):
        assert cats[r].receptacle
        spec = catalog.make_spec(r, "r_1", (0.5, 0.0))
        inner = catalog.receptacle_interior(spec)
        assert 0 < inner.floor < inner.rim and min(inner.opening) > 0.04
    assert not catalog.make_spec("bowl", "b_1", (0.5, 0)).graspable  # 160 mm across


def test_part_masses_sum_to_the_object_mass():
    for name in catalog.CATEGORIES:
        spec = catalog.make_spec(name, "x_1", (0.5, 0.0))
        m = catalog.part_masses(catalog.object_parts(spec), spec.mass)
        assert np.all(m > 0)
        assert m.sum() == pytest.approx(spec.mass, rel=0.01)


def test_bad_catalogue_input_names_the_field():
    with pytest.raises(SceneError) as e:
        catalog.make_spec("spaceship", "s_1", (0.5, 0.0))
    assert e.value.field == "category"
    with pytest.raises(SceneError) as e:
        catalog.make_spec("bowl", "b_1", (0.5, 0.0), color="plaid")
    assert e.value.field == "color"
    with pytest.raises(SceneError) as e:
        catalog.make_spec("bowl", "b_1", (0.5, 0.0), scale=5.0)
    assert e.value.field == "scale"


def test_part_half_extent_formulas_against_sampled_surfaces():
    rng = np.random.default_rng(0)
    for kind, size in (("box", (0.03, 0.01, 0.02)), ("capsule", (0.01, 0.04)), ("cylinder", (0.02, 0.03)),
                       ("ellipsoid", (0.04, 0.02, 0.01)), ("sphere", (0.02,))):
        q = catalog.quat_from_axis_angle(rng.normal(size=3), float(rng.uniform(0, math.pi)))
        part = catalog.Part(kind, size, (0, 0, 0), q)
        R = catalog.quat_to_matrix(q)
        # sample points of the solid in its own frame, rotate, take the extent
        u = rng.uniform(-1, 1, size=(40000, 3))
        if kind == "box":
            pts = u * np.array(size)
        elif kind == "sphere":
            pts = u[np.linalg.norm(u, axis=1) <= 1] * size[0]
        elif kind == "ellipsoid":
            pts = u[np.linalg.norm(u, axis=1) <= 1] * np.array(size)
        elif kind == "cylinder":
            u = u[np.linalg.norm(u[:, :2], axis=1) <= 1]
            pts = u * np.array([size[0], size[0], size[1]])
        else:
            a = rng.uniform(-size[1], size[1], 40000)
            d = rng.normal(size=(40000, 3))
            d /= np.linalg.norm(d, axis=1, keepdims=True)
            pts = np.column_stack([np.zeros_like(a), np.zeros_like(a), a]) + d * size[0]
        world = pts @ R.T
        sampled = np.abs(world).max(axis=0)
        h = part.half_extent()
        assert np.all(sampled <= h + 1e-9)
        assert np.all(sampled >= h - 0.004)

"""Forward kinematics of the UF850 MJCF against the published URDF-style chain computed by
hand with numpy, the IK helpers, and the camera conventions of the world."""

from __future__ import annotations

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
pytest.importorskip("mink", reason="the sim extra (mink) is not installed")

from refguard.frames import look_at  # noqa: E402
from refguard.sim import ik as IK  # noqa: E402
from refguard.sim import world as W  # noqa: E402
from refguard.sim.types import CAMERA_FOVY_DEG, EXTERNAL_EYE, EXTERNAL_TARGET  # noqa: E402

PI = math.pi
#: The chain as published (xyz in m, rpy in rad); every joint turns about its local z.
CHAIN = [((0, 0, 0.364), (0, 0, 0)),
         ((0, 0, 0), (PI / 2, -PI / 2, 0)),
         ((0.39, 0, 0), (-PI, 0, -PI / 2)),
         ((0.15, 0.426, 0), (-PI / 2, 0, 0)),
         ((0, 0, 0), (-PI / 2, 0, 0)),
         ((0, -0.09, 0), (PI / 2, 0, 0))]


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def hand_fk(q):
    """T_world_link6 = prod_i T(xyz_i, R = Rz(yaw) Ry(pitch) Rx(roll)) Rz(q_i)."""
    T = np.eye(4)
    frames = []
    for (xyz, (r, p, y)), qi in zip(CHAIN, q):
        A = np.eye(4)
        A[:3, :3] = _rz(y) @ _ry(p) @ _rx(r)
        A[:3, 3] = xyz
        J = np.eye(4)
        J[:3, :3] = _rz(qi)
        T = T @ A @ J
        frames.append(T.copy())
    return frames


CONFIGS = [np.zeros(6),
           np.array(W.HOME_QPOS),
           np.array([0.5, -0.7, -1.4, 0.3, 0.9, -1.2]),
           np.array([-1.9, 1.1, -3.0, -2.5, -1.7, 2.9]),
           np.array([3.0, -2.0, 0.05, 5.0, 2.0, -6.0])]


@pytest.mark.parametrize("q", CONFIGS, ids=[f"q{i}" for i in range(len(CONFIGS))])
def test_flange_and_every_link_frame_match_the_hand_computed_chain(q):
    m = mujoco.MjModel.from_xml_path(str(W.ARM_XML))
    d = mujoco.MjData(m)
    d.qpos[:] = q
    mujoco.mj_kinematics(m, d)
    frames = hand_fk(q)
    for k, T in enumerate(frames, start=1):
        b = d.body(f"link{k}")
        assert np.allclose(b.xpos, T[:3, 3], atol=1e-6), k
        assert np.allclose(b.xmat.reshape(3, 3), T[:3, :3], atol=1e-6), k
    s = d.site("flange")
    assert np.allclose(s.xpos, frames[-1][:3, 3], atol=1e-6)
    assert np.allclose(s.xmat.reshape(3, 3), frames[-1][:3, :3], atol=1e-6)


def test_zero_pose_by_hand():
    T = hand_fk(np.zeros(6))[-1]
    assert np.allclose(T[:3, 3], [0.15, 0.0, 0.238])
    assert np.allclose(T[:3, 2], [0, 0, -1])  # tool pointing down


def test_tcp_is_130mm_along_the_tool_axis_and_ik_forward_agrees():
    solver = IK.ArmIK()
    for q in CONFIGS:
        T = hand_fk(q)[-1]
        p, R = solver.forward(np.clip(q, [lo for lo, _ in W.JOINT_LIMITS], [hi for _, hi in W.JOINT_LIMITS]))
        assert np.allclose(p, T[:3, 3] + IK.TCP_OFFSET * T[:3, 2], atol=1e-6)
        assert np.allclose(R, T[:3, :3], atol=1e-6)


@pytest.mark.parametrize("target", [(0.35, 0.0, 0.05), (0.6, 0.25, 0.03), (0.45, -0.3, 0.2), (0.7, 0.0, 0.1)])
def test_ik_reaches_top_down_poses_over_the_workspace(target):
    solver = IK.ArmIK()
    R = IK.top_down_rotation(0.4)
    res = solver.solve(target, R, W.HOME_QPOS)
    assert res.ok, res
    p, R2 = solver.forward(res.q)
    assert np.linalg.norm(p - target) < 1e-3
    assert IK.rotation_error(R, R2) < 1e-2
    lo = np.array([a for a, _ in W.JOINT_LIMITS])
    hi = np.array([b for _, b in W.JOINT_LIMITS])
    assert np.all(res.q >= lo - 1e-9) and np.all(res.q <= hi + 1e-9)


def test_reach_test_agrees_with_ik():
    solver = IK.ArmIK()
    R = IK.top_down_rotation(0.0)
    assert IK.within_reach((0.6, 0.0, 0.05), R[:, 2])
    assert not IK.within_reach((1.1, 0.0, 0.05), R[:, 2])
    far = solver.solve((1.1, 0.0, 0.05), R, W.HOME_QPOS, max_iters=200)
    assert not far.ok  # and IK indeed cannot get there


def test_top_down_rotation_is_a_rotation_pointing_down():
    for yaw in np.linspace(-3, 3, 7):
        R = IK.top_down_rotation(float(yaw))
        assert np.allclose(R @ R.T, np.eye(3)) and np.linalg.det(R) == pytest.approx(1.0)
        assert np.allclose(R[:, 2], [0, 0, -1])
        assert math.atan2(R[1, 0], R[0, 0]) == pytest.approx(W.wrap_angle(float(yaw)))


def test_world_cameras_use_opencv_axes_and_the_declared_intrinsics():
    w = W.World.build([], settle_steps=0)
    T = w.camera_extrinsics(W.EXTERNAL_CAMERA)
    assert np.allclose(T, look_at(EXTERNAL_EYE, EXTERNAL_TARGET), atol=1e-6)
    K = w.camera_intrinsics(W.EXTERNAL_CAMERA)
    assert K.fy == pytest.approx(240 / math.tan(math.radians(CAMERA_FOVY_DEG) / 2))
    assert (K.cx, K.cy, K.width, K.height) == (320.0, 240.0, 640, 480)
    # the target projects to the image centre, in front of the camera
    pc = np.linalg.inv(T) @ np.array([*EXTERNAL_TARGET, 1.0])
    assert pc[2] > 0
    assert K.fx * pc[0] / pc[2] + K.cx == pytest.approx(320.0, abs=1e-6)
    # the wrist camera looks along the tool (approach) axis
    Tw = w.camera_extrinsics(W.WRIST_CAMERA)
    _, R_tcp = w.tcp_pose()
    assert np.allclose(Tw[:3, 2], R_tcp[:, 2], atol=1e-6)
    assert np.allclose(Tw[:3, :3] @ Tw[:3, :3].T, np.eye(3), atol=1e-9)


def test_camera_conversion_round_trip():
    R_mj = W._camera_quat((1.0, 0.5, 0.8), (0.3, -0.1, 0.0))
    M = np.zeros(9)
    mujoco.mju_quat2Mat(M, R_mj)
    R_cv = W.opencv_from_mujoco_camera(M.reshape(3, 3))
    assert np.allclose(R_cv, look_at((1.0, 0.5, 0.8), (0.3, -0.1, 0.0))[:3, :3], atol=1e-9)

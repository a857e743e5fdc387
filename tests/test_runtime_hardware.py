"""The hardware adapters against fakes that record the SDK calls (no robot, no camera:
these adapters have not been run on hardware)."""

from __future__ import annotations

import json
import math
import types

import numpy as np
import pytest

from refguard.errors import ConfigError
from refguard.frames import look_at
from refguard.runtime.agent import Agent
from refguard.runtime.hardware.env import HardwareEnv
from refguard.runtime.hardware.realsense import (CameraCalibration, RealSenseSource, load_calibration,
                                                 parse_calibration, world_from_tcp_pose)
from refguard.runtime.hardware.xarm import XArmConfig, XArmExecutor, XArmKinematics
from refguard.runtime.users import ScriptedUser
from refguard.scene import Scene

from test_runtime_kit import o, world


# ---------------------------------------------------------------------------- fake xArm SDK
class FakeArm:
    """Records every call; ``set_position`` moves a simulated TCP; the gripper closes on
    an object of ``object_mm`` width when one is under the jaws."""

    def __init__(self, *, object_mm: float = 50.0, fail: dict | None = None):
        self.calls: list[tuple] = []
        self.state = 0
        self.error_code = 0
        self.object_mm = object_mm
        self.fail = fail or {}
        self.pos = [300.0, 0.0, 450.0, 180.0, 0.0, 0.0]
        self.grip = 850.0
        self.n_moves = 0

    def _rec(self, name, *a, **k):
        self.calls.append((name, a, k))
        return self.fail.get(name, 0)

    def clean_error(self): return self._rec("clean_error")
    def motion_enable(self, enable=True): return self._rec("motion_enable", enable)
    def set_mode(self, mode): return self._rec("set_mode", mode)
    def set_state(self, state=0): return self._rec("set_state", state)
    def set_gripper_enable(self, enable): return self._rec("set_gripper_enable", enable)
    def set_gripper_mode(self, mode): return self._rec("set_gripper_mode", mode)
    def set_gripper_speed(self, speed): return self._rec("set_gripper_speed", speed)
    def emergency_stop(self):
        self.state = 4
        return self._rec("emergency_stop")
    def disconnect(self): return self._rec("disconnect")

    def set_position(self, **kw):
        code = self._rec("set_position", **kw)
        self.n_moves += 1
        if code == 0:
            self.pos = [kw["x"], kw["y"], kw["z"], kw["roll"], kw["pitch"], kw["yaw"]]
        if self.fail.get("estop_after_moves") == self.n_moves:
            self.state = 4
        return code

    def get_position(self, is_radian=False):
        self._rec("get_position", is_radian=is_radian)
        return 0, list(self.pos)

    def set_gripper_position(self, pos, wait=True, **kw):
        code = self._rec("set_gripper_position", pos, wait=wait)
        self.grip = max(pos, self.object_mm * 10.0) if pos < 850 else pos
        return code

    def get_gripper_position(self):
        self._rec("get_gripper_position")
        return 0, self.grip

    def get_inverse_kinematics(self, pose, input_is_radian=False, return_is_radian=False):
        self._rec("get_inverse_kinematics", pose)
        return (0 if math.hypot(pose[0], pose[1]) < 800 else -1), [0.0] * 6


def names(arm):
    return [c[0] for c in arm.calls]


def test_setup_and_pick_sequence_in_sdk_units():
    arm = FakeArm(object_mm=50.0)
    ex = XArmExecutor(XArmConfig(), arm=arm)
    assert names(arm)[:7] == ["clean_error", "motion_enable", "set_mode", "set_state", "set_gripper_enable",
                              "set_gripper_mode", "set_gripper_speed"]
    arm.calls.clear()
    out = ex.pick((0.45, 0.10, 0.03), 0.0, 0.05)
    assert out.ok and ex.holding
    moves = [c[2] for c in arm.calls if c[0] == "set_position"]
    assert [round(m["z"]) for m in moves] == [130, 30, 150]  # approach, grasp, lift (mm)
    assert all((m["x"], m["y"], m["roll"], m["pitch"]) == (450.0, 100.0, 180.0, 0.0) for m in moves)
    assert moves[0]["yaw"] == pytest.approx(90.0)  # jaws close along world yaw 0: tool yaw +90 deg
    grips = [c[1][0] for c in arm.calls if c[0] == "set_gripper_position"]
    assert grips == [750.0, 0.0]  # open to width + 25 mm, then close
    assert names(arm).index("get_gripper_position") < [i for i, n in enumerate(names(arm)) if n == "set_position"][2]


def test_empty_grasp_is_a_failure():
    arm = FakeArm(object_mm=0.0)
    ex = XArmExecutor(arm=arm)
    out = ex.pick((0.45, 0.10, 0.03), 0.0, 0.05)
    assert (out.ok, out.reason) == (False, "nothing-grasped") and not ex.holding


def test_place_keeps_the_grasp_offset_and_opens():
    arm = FakeArm()
    ex = XArmExecutor(arm=arm)
    ex.pick((0.45, 0.10, 0.03), 0.0, 0.05, object_bottom=0.0)
    arm.calls.clear()
    out = ex.place_at((0.60, -0.10, 0.10), 0.0, object_height=0.06)
    assert out.ok and not ex.holding
    moves = [c[2] for c in arm.calls if c[0] == "set_position"]
    # bottom of the object at 0.07 m, TCP 0.03 above its bottom, 1 cm release clearance
    assert moves[1]["z"] == pytest.approx((0.07 + 0.03 + 0.01) * 1000)
    assert [c[1][0] for c in arm.calls if c[0] == "set_gripper_position"] == [850.0]
    assert ex.place_at((0.6, 0.0, 0.1), 0.0).reason == "not-holding"


def test_sdk_error_codes_and_estop_are_failures_not_exceptions():
    arm = FakeArm(fail={"set_position": 9})
    out = XArmExecutor(arm=arm).pick((0.45, 0.1, 0.03), 0.0, 0.05)
    assert (out.ok, out.reason) == (False, "sdk-error") and "code 9" in out.detail
    arm = FakeArm(fail={"estop_after_moves": 1})
    ex = XArmExecutor(arm=arm)
    out = ex.pick((0.45, 0.1, 0.03), 0.0, 0.05)
    assert (out.ok, out.reason) == (False, "e-stop")
    n = len(arm.calls)
    assert ex.home().reason == "e-stop" and len(arm.calls) == n  # no further commands while stopped
    arm = FakeArm()
    arm.error_code = 31
    assert XArmExecutor(arm=arm).home().reason == "arm-error"
    ex = XArmExecutor(arm=FakeArm())
    ex.emergency_stop()
    assert ex.arm.state == 4 and ex.move_tcp_to((0.4, 0, 0.3)).reason == "e-stop"


def test_missing_sdk_is_a_clear_error():
    with pytest.raises(ConfigError, match="xarm-python-sdk"):
        XArmExecutor(sdk=None) if _has("xarm") else XArmExecutor()
    with pytest.raises(ConfigError, match="xarm.speed"):
        XArmConfig(speed=0)


def _has(mod):
    import importlib.util
    return importlib.util.find_spec(mod) is not None


def test_kinematics_from_the_controllers_ik():
    arm = FakeArm()
    k = XArmKinematics(arm)
    assert k.reachable((0.5, 0.0, 0.1), 0.0) and not k.reachable((0.9, 0.0, 0.1), 0.0)
    pose = arm.calls[0][1][0]
    assert pose[:3] == [500.0, 0.0, 100.0] and pose[3:5] == [180.0, 0.0]


# ---------------------------------------------------------------------------- fake pyrealsense2
def fake_rs(depth_scale=0.001, h=4, w=6):
    calls = []

    class Intr:
        fx, fy, ppx, ppy, width, height = 610.0, 611.0, 322.0, 238.0, 640, 480

    class Frame:
        def __init__(self, data):
            self.data = data
            self.profile = types.SimpleNamespace(as_video_stream_profile=lambda: types.SimpleNamespace(
                get_intrinsics=lambda: Intr()))

        def get_data(self):
            return self.data

        def get_timestamp(self):
            return 1234.5

        def __bool__(self):
            return True

    class FrameSet:
        def get_depth_frame(self):
            return Frame(np.full((h, w), 500, dtype=np.uint16))

        def get_color_frame(self):
            return Frame(np.zeros((h, w, 3), dtype=np.uint8))

    class Config:
        def enable_device(self, serial):
            calls.append(("enable_device", serial))

        def enable_stream(self, *a):
            calls.append(("enable_stream",) + a)

    class Pipeline:
        def start(self, cfg):
            calls.append(("start",))
            sensor = types.SimpleNamespace(get_depth_scale=lambda: depth_scale)
            return types.SimpleNamespace(get_device=lambda: types.SimpleNamespace(first_depth_sensor=lambda: sensor))

        def wait_for_frames(self, timeout):
            calls.append(("wait_for_frames", timeout))
            return "raw"

        def stop(self):
            calls.append(("stop",))

    class Align:
        def __init__(self, to):
            calls.append(("align", to))

        def process(self, frames):
            calls.append(("process", frames))
            return FrameSet()

    rs = types.SimpleNamespace(pipeline=Pipeline, config=Config, align=Align,
                               stream=types.SimpleNamespace(color="color", depth="depth"),
                               format=types.SimpleNamespace(rgb8="rgb8", z16="z16"))
    return rs, calls


EXT = look_at((1.25, 0.0, 0.65), (0.48, 0.0, 0.0)).tolist()


def calibration_json():
    return {"schema": "refguard.calibration/v1",
            "cameras": {"external": {"serial": "111", "extrinsics": [list(r) for r in EXT]},
                        "wrist": {"serial": "222", "hand_eye": np.eye(4).tolist()}}}


def test_calibration_file(tmp_path):
    p = tmp_path / "calib.json"
    p.write_text(json.dumps(calibration_json()))
    cal = load_calibration(p)
    assert cal["external"].serial == "111" and cal["wrist"].hand_eye is not None
    bad = calibration_json()
    bad["cameras"]["external"]["extrinsics"][3] = [0, 0, 1, 1]
    with pytest.raises(ConfigError, match=r"cameras.external.extrinsics\[3\]"):
        parse_calibration(bad)
    bad = calibration_json()
    bad["cameras"]["wrist"]["extrinsics"] = EXT
    with pytest.raises(ConfigError, match="cameras.wrist: give exactly one"):
        parse_calibration(bad)
    with pytest.raises(ConfigError, match="schema"):
        parse_calibration({"cameras": {}})
    with pytest.raises(ConfigError, match="not found"):
        load_calibration(tmp_path / "none.json")


def test_realsense_aligned_depth_intrinsics_and_extrinsics():
    rs, calls = fake_rs(depth_scale=0.001)
    cal = parse_calibration(calibration_json())
    src = RealSenseSource(cal["external"], rs=rs)
    f = src.read()
    assert ("enable_device", "111") in calls
    assert ("enable_stream", "color", 640, 480, "rgb8", 30) in calls and ("enable_stream", "depth", 640, 480, "z16", 30) in calls
    assert ("align", "color") in calls and ("process", "raw") in calls
    assert f.depth.dtype == np.float32 and np.allclose(f.depth, 0.5)  # 500 units x 1 mm
    assert (f.intrinsics.fx, f.intrinsics.cx, f.intrinsics.cy) == (610.0, 322.0, 238.0)
    np.testing.assert_allclose(f.extrinsics, np.array(EXT))
    cam = f.scene_camera()
    assert cam.name == "external" and cam.intrinsics.width == 640
    src.close()
    assert calls[-1] == ("stop",)
    # the wrist camera follows the arm
    with pytest.raises(ConfigError, match="world_from_tcp"):
        RealSenseSource(cal["wrist"], rs=rs)
    T = world_from_tcp_pose(0.4, 0.1, 0.3, 0.0)
    wrist = RealSenseSource(cal["wrist"], rs=rs, world_from_tcp=lambda: T)
    np.testing.assert_allclose(wrist.read().extrinsics, T)


def test_hardware_env_runs_an_episode_on_fakes():
    """The whole loop on the fakes: perceive() stands in for a real detector."""
    w = world(o("lemon_1", "lemon", 0.45, 0.10), o("bowl_1", "bowl", 0.60, -0.12))
    rs, calls = fake_rs()
    cal = parse_calibration(calibration_json())
    arm = FakeArm(object_mm=52.0)
    ex = XArmExecutor(arm=arm)
    src = RealSenseSource(cal["external"], rs=rs)
    seen = []

    def perceive(frames):
        seen.append([f.camera for f in frames])
        return w if not ex.holding else w.without("lemon_1")

    env = HardwareEnv(ex, {"external": src}, perceive, kinematics=XArmKinematics(arm))
    rec = Agent().run("Pick the lemon and put it in the bowl.", env, ScriptedUser([]))
    assert [p.decision for p in rec.primitives] == ["execute", "execute"]
    assert [p.outcome for p in rec.primitives] == ["executed", "executed"]  # no ground truth on hardware
    assert rec.outcome is None and rec.counts["motions"] == 2
    assert seen and seen[0] == ["external"]
    assert "get_inverse_kinematics" in names(arm)
    with pytest.raises(ConfigError, match="no ground truth"):
        env.ground_truth()

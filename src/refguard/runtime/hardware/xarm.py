"""A UF850 executor on the xArm Python SDK (``pip install refguard[xarm]``).

Same primitives as :class:`refguard.sim.executor.Executor`, in world metres and radians:
:meth:`XArmExecutor.pick` (top-down grasp at a TCP position with a jaw-closing yaw),
:meth:`XArmExecutor.place_at`, :meth:`XArmExecutor.move_tcp_to`, :meth:`XArmExecutor.home`.
Every motion is a sequence of Cartesian ``set_position`` moves (world = robot base frame;
the SDK works in millimetres and degrees, converted here) with the tool pointing down
(roll 180 deg, pitch 0), and gripper commands on the xArm gripper (0..850 units = 0..85 mm
opening).

Failures never raise: each primitive returns an :class:`~refguard.runtime.env.Outcome`.
An SDK call that returns a non-zero code ends the primitive with ``sdk-error`` (code in the
detail); an arm that reports a non-zero ``error_code`` gives ``arm-error``; an arm in
state 4 (stopped: emergency stop pressed or a protective stop) gives ``e-stop``; a grasp
whose jaws close (nearly) fully gives ``nothing-grasped``.

**Not run on hardware here.** The adapter is tested against a fake ``XArmAPI`` that
records the SDK calls; the SDK's method names and units follow its documentation.
"""

from __future__ import annotations

import importlib
import logging
import math
from dataclasses import dataclass
from typing import Any, Callable

from ...errors import ConfigError
from ..motion import Outcome

log = logging.getLogger(__name__)

STATE_STOPPED = 4
GRIPPER_UNITS_PER_M = 850 / 0.085


@dataclass(frozen=True)
class XArmConfig:
    """Connection and motion settings (SDK units noted).

    ip: controller address. speed / acc: Cartesian speed (mm/s) and acceleration
    (mm/s^2). approach / lift / travel: heights (m) above the grasp for the approach,
    after the grasp, and of the carry. jaw_yaw_offset: tool yaw minus jaw-closing yaw
    (rad; the UF gripper closes along the tool y axis: pi/2). empty_close_mm: jaws closed
    to less than this (mm) hold nothing. gripper_speed: SDK gripper speed (r/min).
    home: TCP pose (x, y, z m; yaw rad) of the home pose. motion_timeout: s per move.
    """

    ip: str = "192.168.1.185"
    speed: float = 120.0
    acc: float = 1000.0
    approach: float = 0.10
    lift: float = 0.12
    travel: float = 0.22
    jaw_yaw_offset: float = math.pi / 2
    empty_close_mm: float = 3.0
    release_clearance: float = 0.01
    gripper_speed: float = 3000.0
    home: tuple[float, float, float, float] = (0.30, 0.0, 0.45, 0.0)
    motion_timeout: float = 30.0

    def __post_init__(self):
        for f in ("speed", "acc", "gripper_speed", "motion_timeout"):
            v = getattr(self, f)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not v > 0:
                raise ConfigError(f"xarm.{f}", f"must be a number > 0, got {v!r}")


class _Fail(Exception):
    def __init__(self, reason: str, detail: str):
        super().__init__(detail)
        self.reason = reason
        self.detail = detail


def _wrap_deg(a: float) -> float:
    return (a + 180.0) % 360.0 - 180.0


class XArmExecutor:
    """Pick / place / move on a UF850 through an ``XArmAPI`` object (module docstring).

    ``arm``: an already connected ``XArmAPI`` (or a stand-in); by default one is made
    from ``xarm.wrapper.XArmAPI(config.ip)``.
    """

    def __init__(self, config: XArmConfig = XArmConfig(), *, arm: Any = None, sdk: Any = None):
        self.config = config
        if arm is None:
            mod = sdk
            if mod is None:
                try:
                    mod = importlib.import_module("xarm.wrapper")
                except ImportError:
                    raise ConfigError("xarm", "the UF850 executor needs xarm-python-sdk: "
                                      "pip install 'refguard[xarm]'") from None
            arm = mod.XArmAPI(config.ip, is_radian=False)
        self.arm = arm
        self.holding = False
        self._tcp_above_bottom = 0.02
        self._setup()

    # ------------------------------------------------------------------ SDK plumbing
    def _setup(self) -> None:
        a = self.arm
        for name, call in (("clean_error", lambda: a.clean_error()), ("motion_enable", lambda: a.motion_enable(True)),
                           ("set_mode", lambda: a.set_mode(0)), ("set_state", lambda: a.set_state(0)),
                           ("set_gripper_enable", lambda: a.set_gripper_enable(True)),
                           ("set_gripper_mode", lambda: a.set_gripper_mode(0)),
                           ("set_gripper_speed", lambda: a.set_gripper_speed(self.config.gripper_speed))):
            code = call()
            if code not in (0, None):
                log.warning("xArm %s returned code %s during set-up", name, code)

    def _status(self) -> None:
        """Raise _Fail for an e-stop / protective stop or a controller error."""
        a = self.arm
        if getattr(a, "state", 0) == STATE_STOPPED:
            raise _Fail("e-stop", "the arm is stopped (emergency stop or protective stop); release it and "
                                  "clear the error before moving")
        err = getattr(a, "error_code", 0)
        if err:
            raise _Fail("arm-error", f"controller error code {err}")

    def _call(self, what: str, fn: Callable[[], Any]) -> Any:
        self._status()
        ret = fn()
        code = ret[0] if isinstance(ret, (tuple, list)) else ret
        if code not in (0, None):
            self._status()
            raise _Fail("sdk-error", f"{what} returned code {code}")
        return ret

    def _move(self, what: str, x: float, y: float, z: float, tool_yaw: float) -> None:
        c = self.config
        self._call(what, lambda: self.arm.set_position(
            x=x * 1000.0, y=y * 1000.0, z=z * 1000.0, roll=180.0, pitch=0.0, yaw=_wrap_deg(math.degrees(tool_yaw)),
            speed=c.speed, mvacc=c.acc, wait=True, timeout=c.motion_timeout))

    def _gripper_mm(self, mm: float) -> None:
        units = max(0.0, min(850.0, mm * 10.0))
        self._call("set_gripper_position", lambda: self.arm.set_gripper_position(units, wait=True))

    def _opening_mm(self) -> float:
        ret = self._call("get_gripper_position", lambda: self.arm.get_gripper_position())
        return float(ret[1]) / 10.0

    def tcp_position(self) -> tuple[float, float, float]:
        """Current TCP position (m) from ``get_position``."""
        ret = self._call("get_position", lambda: self.arm.get_position(is_radian=False))
        x, y, z = ret[1][:3]
        return (x / 1000.0, y / 1000.0, z / 1000.0)

    def _outcome(self, fn: Callable[[], Outcome]) -> Outcome:
        try:
            return fn()
        except _Fail as e:
            log.warning("xArm primitive failed: %s: %s", e.reason, e.detail)
            return Outcome(False, e.reason, e.detail, moved=e.reason not in ("e-stop",))

    # ------------------------------------------------------------------ primitives
    def move_tcp_to(self, position, yaw: float = 0.0) -> Outcome:
        """A single top-down Cartesian move of the TCP."""
        def go():
            self._move("move", *position, yaw + self.config.jaw_yaw_offset)
            return Outcome(True, "ok", "moved", gripper_position=self.tcp_position())
        return self._outcome(go)

    def home(self) -> Outcome:
        x, y, z, yaw = self.config.home
        return self.move_tcp_to((x, y, z), yaw - self.config.jaw_yaw_offset)

    def pick(self, position, yaw: float, width: float, *, object_bottom: float | None = None) -> Outcome:
        """Top-down grasp at TCP ``position`` (m) with the jaws closing along world yaw
        ``yaw`` across an object ``width`` m wide: approach above, open, descend, close,
        lift. Success when the jaws stop on something. ``object_bottom`` (m, default the
        table z = 0) is remembered so a place can set the object down by its bottom."""
        c = self.config

        def go():
            if self.holding:
                return Outcome(False, "already-holding", "the gripper holds an object", moved=False)
            x, y, z = (float(v) for v in position)
            self._tcp_above_bottom = z - (0.0 if object_bottom is None else float(object_bottom))
            tool = yaw + c.jaw_yaw_offset
            self._move("approach", x, y, z + c.approach, tool)
            self._gripper_mm(min(85.0, width * 1000.0 + 25.0))
            self._move("descend", x, y, z, tool)
            self._gripper_mm(0.0)
            opening = self._opening_mm()
            self._move("lift", x, y, z + c.lift, tool)
            if opening < c.empty_close_mm:
                return Outcome(False, "nothing-grasped", f"the jaws closed to {opening:.1f} mm",
                               gripper_position=(x, y, z + c.lift))
            self.holding = True
            return Outcome(True, "ok", f"grasped (jaws at {opening:.1f} mm)", gripper_position=(x, y, z + c.lift))
        return self._outcome(go)

    def place_at(self, position, yaw: float, *, object_height: float = 0.0) -> Outcome:
        """Carry the held object above ``position`` (the goal of the object's box centre,
        m; ``object_height`` its height), lower it until its bottom is
        ``release_clearance`` above the goal bottom, open, retreat up. The TCP keeps the
        height above the object's bottom it had at the grasp."""
        c = self.config

        def go():
            if not self.holding:
                return Outcome(False, "not-holding", "the gripper is empty", moved=False)
            x, y, z = (float(v) for v in position)
            tool = yaw + c.jaw_yaw_offset
            bottom = z - object_height / 2
            z_release = bottom + self._tcp_above_bottom + c.release_clearance
            self._move("carry", x, y, max(c.travel, z_release + c.approach), tool)
            self._move("lower", x, y, z_release, tool)
            self._gripper_mm(85.0)
            self.holding = False
            self._move("retreat", x, y, max(c.travel, z_release + c.approach), tool)
            return Outcome(True, "ok", "released", gripper_position=(x, y, max(c.travel, z_release + c.approach)))
        return self._outcome(go)

    def emergency_stop(self) -> None:
        """Stop the arm now (``emergency_stop``)."""
        self.arm.emergency_stop()

    def close(self) -> None:
        disconnect = getattr(self.arm, "disconnect", None)
        if disconnect is not None:
            disconnect()


class XArmKinematics:
    """Reachability from the controller's inverse kinematics
    (``get_inverse_kinematics``): a pose is reachable when the SDK returns code 0."""

    def __init__(self, arm: Any, *, jaw_yaw_offset: float = math.pi / 2):
        self.arm = arm
        self.jaw_yaw_offset = jaw_yaw_offset

    def reachable(self, position, yaw: float = 0.0) -> bool:
        x, y, z = (float(v) * 1000.0 for v in position)
        pose = [x, y, z, 180.0, 0.0, _wrap_deg(math.degrees(yaw + self.jaw_yaw_offset))]
        try:
            ret = self.arm.get_inverse_kinematics(pose, input_is_radian=False, return_is_radian=False)
        except Exception as e:  # a transport error is not a reachability answer
            log.warning("get_inverse_kinematics failed: %s", e)
            return False
        code = ret[0] if isinstance(ret, (tuple, list)) else ret
        return code == 0

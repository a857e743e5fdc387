"""Pick and place on the simulated UF850: mink differential IK + joint-position servos.

Every motion is a straight Cartesian segment of a robot site (the TCP, or the wrist
camera) from its current pose to a goal pose, timed with the minimum-jerk profile

    s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5,   tau = t / T,
    T = max(1.875 d / v_max, 1.875 theta / w_max, T_min)

(1.875 is the peak-to-mean speed ratio of that profile; d and theta are the segment's
length and rotation angle). The segment is sampled every ``ik_dt`` and tracked by a few
iterations of :class:`~refguard.sim.ik.ArmIK` from the previous sample, which gives a joint
path; T is stretched until no joint exceeds ``joint_speed``. Execution streams the joint
path (linearly interpolated every ``control_dt``) to the arm's position actuators and steps
physics. Nothing is attached or welded: an object is held only by the pads' friction.

Failures come back as :class:`ExecutionResult` values with a ``reason`` from
:data:`REASONS`:

- ``unreachable``: a goal pose is outside the arm's reach (:func:`~refguard.sim.ik.within_reach`);
- ``ik-failed``: the IK could not track the segment within tolerance;
- ``collision``: a robot geom touched an object other than the one being grasped or held,
  or a robot geom other than the finger pads touched the table, while moving;
- ``missed``: the gripper closed on nothing / lifted nothing, or a place was asked with
  nothing in the gripper;
- ``slipped``: the object was between the pads at closing but was lost while lifting or
  carrying;
- ``infeasible``: no grasp fits the 85 mm stroke, the object is not graspable, or the held
  object cannot fit into the receptacle;
- ``misplaced``: the object was released but did not come to rest where asked.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Callable

import mujoco
import numpy as np

from ..errors import ConfigError, SceneError
from . import catalog
from .ik import ArmIK, look_rotation_mujoco, rotation_error, top_down_rotation, within_reach
from .types import TABLE_TOP_Z
from .world import (FINGER_TRAVEL, HOME_QPOS, JOINT_SPEED, TCP_SITE, WRIST_CAMERA_SITE, World,
                    overlaps_any, spec_rect, wrap_angle, yaw_of_matrix)

logger = logging.getLogger(__name__)

REASONS = ("unreachable", "ik-failed", "slipped", "collision", "missed", "infeasible", "misplaced")

#: Gripper geometry (m, gripper frame; see assets/gripper/README.md): TCP to fingertip,
#: TCP to palm underside, pad thickness and half width.
TCP_TO_TIP = 0.02
TCP_TO_PALM = 0.05
PAD_THICKNESS = 0.013
PAD_HALF_WIDTH = 0.011

FrameCallback = Callable[[mujoco.MjModel, mujoco.MjData], None]


@dataclass(frozen=True)
class ExecutionResult:
    """Outcome of one primitive. ``reason`` is None on success, else one of
    :data:`REASONS`; ``detail`` says what happened; ``object_id`` is the object acted on;
    ``sim_time`` the simulated seconds the primitive took."""

    ok: bool
    reason: str | None = None
    detail: str = ""
    object_id: str | None = None
    sim_time: float = 0.0

    def __post_init__(self):
        if self.ok and self.reason is not None:
            raise ValueError("a successful result has no reason")
        if not self.ok and self.reason not in REASONS:
            raise ValueError(f"reason must be one of {', '.join(REASONS)}, got {self.reason!r}")


@dataclass(frozen=True)
class GraspCandidate:
    """A top-down grasp in the world: TCP ``position`` at closing, tool ``yaw`` (heading of
    the tool x axis; jaws close along the tool y axis), object ``width`` between the jaws,
    jaw ``opening`` to approach with, whether it ``fits`` the stroke and whether the open
    gripper is ``clear`` of the neighbouring objects."""

    object_id: str
    position: tuple[float, float, float]
    yaw: float
    width: float
    opening: float
    fits: bool
    clear: bool = True


@dataclass(frozen=True)
class ExecutorConfig:
    """Motion parameters (SI units) with their defaults.

    ``linear_speed`` peak TCP speed on transfer moves (0.35 m/s); ``approach_speed`` on the
    final descent, lift and release (0.15 m/s); ``angular_speed`` peak tool rotation rate
    (2.0 rad/s); ``joint_speed`` cap on every joint (0.8 x the UF850's 3.14 rad/s);
    ``ik_dt`` path sampling interval (0.02 s); ``control_dt`` servo update interval
    (0.01 s); ``ik_iters`` IK iterations per sample (4); ``track_tol`` largest tracking
    error accepted on a sample (4 mm) and ``final_tol`` at a segment's end (1.5 mm);
    ``pre_grasp_height`` (0.10 m) above the grasp; ``lift_height`` (0.12 m);
    ``travel_height`` minimum TCP height for transfers (0.22 m); ``release_clearance``
    gap under the object at release (0.012 m); ``jaw_clearance`` extra jaw opening over
    the object's width (0.03 m); ``close_time`` max time to close (0.6 s);
    ``settle_time`` wait after releasing (0.4 s).
    """

    linear_speed: float = 0.35
    approach_speed: float = 0.15
    angular_speed: float = 2.0
    joint_speed: float = 0.8 * JOINT_SPEED
    ik_dt: float = 0.02
    control_dt: float = 0.01
    ik_iters: int = 4
    track_tol: float = 0.004
    final_tol: float = 0.0015
    pre_grasp_height: float = 0.10
    lift_height: float = 0.12
    travel_height: float = 0.22
    release_clearance: float = 0.012
    jaw_clearance: float = 0.03
    close_time: float = 0.6
    settle_time: float = 0.4

    def __post_init__(self):
        for name in ("linear_speed", "approach_speed", "angular_speed", "joint_speed", "ik_dt", "control_dt",
                     "track_tol", "final_tol", "close_time", "settle_time"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ConfigError(name, f"must be a positive number, got {v!r}")
        if self.joint_speed > JOINT_SPEED:
            raise ConfigError("joint_speed", f"must not exceed the UF850's {JOINT_SPEED} rad/s")
        if not (isinstance(self.ik_iters, int) and self.ik_iters >= 1):
            raise ConfigError("ik_iters", f"must be an integer >= 1, got {self.ik_iters!r}")
        if self.ik_dt < self.control_dt:
            raise ConfigError("ik_dt", "must be >= control_dt")


class _Abort(Exception):
    """Internal: stop the current primitive with a failure result."""

    def __init__(self, reason: str, detail: str):
        super().__init__(detail)
        self.reason, self.detail = reason, detail


def gripper_footprint_clear(tcp, yaw: float, opening: float, rects: np.ndarray, tops: np.ndarray, *,
                            margin: float = 0.006) -> bool:
    """True when, at TCP ``tcp`` = (x, y, z) and tool yaw ``yaw``, the two open pads
    (centred at +-(opening / 2 + t/2) along the tool y axis, 22 mm x 13 mm) miss every
    neighbour footprint in ``rects`` whose top is above the fingertips (z - 0.02), and the
    palm with the camera housing (108 mm x 116 mm, centred, so either of the two yaws
    psi, psi + pi may be used) misses every neighbour whose top is above the palm
    (z + 0.05), each by ``margin``. ``rects`` rows are (cx, cy, yaw, hx, hy), ``tops`` their top heights."""
    if len(rects) == 0:
        return True
    x, y, z = tcp
    c, s = math.cos(yaw), math.sin(yaw)
    ey = np.array([s, -c])  # tool y axis (closing direction) on the table
    d = opening / 2 + PAD_THICKNESS / 2
    pads = np.array([[x + k * d * ey[0], y + k * d * ey[1], yaw, PAD_HALF_WIDTH, PAD_THICKNESS / 2] for k in (-1, 1)])
    palm = np.array([[x, y, yaw, 0.054, 0.058]])
    tall_tip = tops > z - TCP_TO_TIP
    tall_palm = tops > z + TCP_TO_PALM - 0.003
    if tall_tip.any() and overlaps_any(pads, rects[tall_tip], margin=margin).any():
        return False
    if tall_palm.any() and overlaps_any(palm, rects[tall_palm], margin=margin).any():
        return False
    return True


def spec_size_x_long(spec) -> bool:
    """True when the object's x extent is its longer horizontal side."""
    return spec.size[0] >= spec.size[1]


def min_jerk(tau: np.ndarray) -> np.ndarray:
    """Minimum-jerk time scaling s = 10 tau^3 - 15 tau^4 + 6 tau^5 on [0, 1]."""
    t = np.clip(tau, 0.0, 1.0)
    return t ** 3 * (10 - 15 * t + 6 * t * t)


def slerp_matrix(R0: np.ndarray, R1: np.ndarray, s: float) -> np.ndarray:
    """Rotation R0 exp(s log(R0^T R1)) (geodesic interpolation)."""
    q0, q1 = np.zeros(4), np.zeros(4)
    mujoco.mju_mat2Quat(q0, np.ascontiguousarray(R0).flatten())
    mujoco.mju_mat2Quat(q1, np.ascontiguousarray(R1).flatten())
    if np.dot(q0, q1) < 0:
        q1 = -q1
    dot = float(np.clip(np.dot(q0, q1), -1.0, 1.0))
    th = math.acos(dot)
    if th < 1e-6:
        q = q0
    else:
        q = (math.sin((1 - s) * th) * q0 + math.sin(s * th) * q1) / math.sin(th)
    q /= np.linalg.norm(q)
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, q)
    return R.reshape(3, 3)


class Executor:
    """Runs pick / place / look primitives on a :class:`World`.

    ``on_frame(model, data)`` is called every ``record_every`` physics steps (rounded to
    whole control intervals) while the executor moves the robot, e.g. to render frames of
    an animation; ``record_every=0`` disables it.
    """

    def __init__(self, world: World, *, config: ExecutorConfig | None = None,
                 on_frame: FrameCallback | None = None, record_every: int = 0, ik: ArmIK | None = None):
        if not isinstance(world, World):
            raise ConfigError("world", f"expected a World, got {type(world).__name__}")
        if isinstance(record_every, bool) or not isinstance(record_every, int) or record_every < 0:
            raise ConfigError("record_every", f"must be a non-negative integer, got {record_every!r}")
        self.world = world
        self.config = config or ExecutorConfig()
        self.on_frame = on_frame
        self.record_every = record_every
        self.ik = ik or ArmIK()
        self._holding: str | None = None
        self._steps_since_frame = 0
        self.frames_emitted = 0
        n = self.config.control_dt / world.timestep
        self._nstep = max(1, int(round(n)))

    # ------------------------------------------------------------------------------
    # Grasp candidates
    # ------------------------------------------------------------------------------
    def grasp_candidates(self, object_id: str) -> list[GraspCandidate]:
        """Top-down grasps of an object at its current pose, best first.

        For each :func:`catalog.local_grasps` entry the grasp point is rotated by the
        object's yaw and the jaws close along the heading a = yaw_object + closing_yaw (for
        round shapes, also every 15 degrees around). The tool yaw is psi = a + pi/2 (the
        jaws close along the tool y axis), taken modulo pi nearest the radial heading
        atan2(y, x) so the wrist turns least. The TCP height is z = max(z_centre,
        z_top - 0.042, max(z_bottom, TABLE_TOP_Z) + 0.023): at the object's centre unless
        that would put the palm on the object or the fingertips below its bottom (on the
        table, or on the plate it lies on). ``fits`` is
        width + clearance <= 85 mm; ``clear`` says the open fingers and the palm keep 6 mm
        from every neighbour's footprint that reaches their height, at the widest of the
        jaw openings width + (jaw_clearance, 0.6 jaw_clearance, 12 mm) for which that holds.
        Order: fitting, then clear, then narrowest, then least wrist turn.
        """
        w = self.world
        spec = w.spec(object_id)
        pos, yaw = w.object_pose(object_id)
        z_lo, z_hi = w.object_z_range(object_id)
        others = [o for o in w.object_ids if o != object_id]
        rects = np.array([w.object_rect(o) for o in others], dtype=float).reshape(-1, 5)
        tops = np.array([w.object_z_range(o)[1] for o in others])
        out = []
        c, s = math.cos(yaw), math.sin(yaw)
        for g in catalog.local_grasps(spec):
            px = pos[0] + c * g.point[0] - s * g.point[1]
            py = pos[1] + s * g.point[0] + c * g.point[1]
            radial = math.atan2(py, px)
            z = max(float(pos[2]), z_hi - (TCP_TO_PALM - 0.008), max(z_lo, TABLE_TOP_Z) + TCP_TO_TIP + 0.003)
            fits = spec.graspable and catalog.fits_gripper(g.width)
            # jaw openings to try, widest first: width + clearance, down to width + 12 mm
            openings = [min(2 * FINGER_TRAVEL, g.width + c)
                        for c in (self.config.jaw_clearance, 0.6 * self.config.jaw_clearance, 0.012)]
            turns = np.radians(np.arange(0, 180, 15)) if spec.shape in catalog.ROUND_SHAPES else [0.0]
            for turn in turns:
                psi = yaw + g.closing_yaw + turn + math.pi / 2
                psi = radial + wrap_angle(psi - radial)
                if abs(psi - radial) > math.pi / 2:
                    psi -= math.copysign(math.pi, psi - radial)
                clear, opening = False, openings[-1]
                for o in openings:
                    if gripper_footprint_clear((px, py, z), psi, o, rects, tops):
                        clear, opening = True, o
                        break
                out.append(GraspCandidate(object_id, (float(px), float(py), float(z)), float(psi), float(g.width),
                                          float(opening), bool(fits), bool(clear)))
        out.sort(key=lambda gc: (not gc.fits, not gc.clear, round(gc.width, 3),
                                 abs(wrap_angle(gc.yaw - math.atan2(gc.position[1], gc.position[0])))))
        return out

    # ------------------------------------------------------------------------------
    # Primitives
    # ------------------------------------------------------------------------------
    def pick(self, object_id: str, *, grasp: GraspCandidate | None = None) -> ExecutionResult:
        """Approach above the object, open, descend, close, lift; success when physics says
        the object is held (:meth:`World.held_object`)."""
        w = self.world
        w._check_id(object_id)
        held = w.held_object()
        if held is not None:
            raise SceneError("held", f"already holding {held!r}; place it before picking {object_id!r}")
        t0 = w.data.time
        if grasp is None:
            cands = self.grasp_candidates(object_id)
            fitting = [g for g in cands if g.fits]
            if fitting and not fitting[0].clear:
                logger.info("no collision-free grasp of %s; trying the best fitting one", object_id)
            if not w.spec(object_id).graspable:
                return self._fail("infeasible", f"{object_id} is not graspable", object_id, t0)
            if not fitting:
                widest = min(g.width for g in cands)
                return self._fail("infeasible", f"{object_id} is {widest * 1000:.0f} mm across at its narrowest "
                                  f"grasp; the jaws open 85 mm", object_id, t0)
            grasp = fitting[0]
        elif grasp.object_id != object_id:
            raise SceneError("grasp.object_id", f"grasp is for {grasp.object_id!r}, not {object_id!r}")
        cfg = self.config
        R = top_down_rotation(self._wrist_yaw(grasp.yaw, grasp.position))
        p_grasp = np.array(grasp.position)
        p_pre = p_grasp + np.array([0, 0, cfg.pre_grasp_height])
        p_lift = p_grasp + np.array([0, 0, cfg.lift_height])
        for p, name in ((p_pre, "pre-grasp"), (p_grasp, "grasp"), (p_lift, "lift")):
            if not within_reach(p, R[:, 2]):
                return self._fail("unreachable", f"{name} pose {np.round(p, 3).tolist()} for {object_id} is out "
                                  f"of the arm's reach", object_id, t0)
        try:
            self._transfer_to(p_pre, R, held=None)
            self._gripper(grasp.opening, wait=True)
            self._line(p_grasp, R, speed=cfg.approach_speed, held=None, pad_touch=(object_id,))
            width = self._close()
            between = w.between_fingers()
            if width < 0.003:
                raise _Abort("missed", f"the jaws closed on nothing at {np.round(p_grasp, 3).tolist()}")
            self._line(p_lift, R, speed=cfg.approach_speed, held=None, allow_touch=between)
            held = w.held_object()
            if held is None:
                if object_id in between:
                    raise _Abort("slipped", f"{object_id} was between the pads but fell while lifting")
                raise _Abort("missed", f"nothing was lifted (jaw opening {width * 1000:.0f} mm)")
            if held != object_id:
                self._holding = held
                raise _Abort("missed", f"lifted {held} instead of {object_id}")
        except _Abort as e:
            return self._fail(e.reason, e.detail, object_id, t0)
        self._holding = object_id
        return ExecutionResult(True, None, f"picked {object_id} (jaw opening {width * 1000:.0f} mm)",
                               object_id, w.data.time - t0)

    def place_at(self, position_xyz, *, yaw: float | None = None) -> ExecutionResult:
        """Put the held object down with the centre of its bottom at ``position_xyz`` (a table
        point (x, y, TABLE_TOP_Z) or a point on a surface); ``yaw`` is the object's final
        heading, modulo pi (footprints are symmetric; None: keep the current tool heading).
        Success when it rests within 3 cm."""
        p = np.asarray(position_xyz, dtype=float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise SceneError("position_xyz", f"expected three finite numbers, got {position_xyz!r}")
        if yaw is None:
            yaw = self._clear_release_yaw(p)
        return self._place(p[:2], float(p[2]), yaw=yaw, check=("point", p))

    def _clear_release_yaw(self, p: np.ndarray) -> float | None:
        """A final object yaw at which both the object and the open fingers clear the
        neighbours when the object is put down at ``p``: the current heading, else the
        heading turned by 90 / 45 / -45 degrees (the jaw line turns with it), else None
        (keep the heading; the motion's own collision check has the last word)."""
        w = self.world
        held = w.held_object()
        if held is None:
            return None
        tcp, R_tool = w.tcp_pose()
        obj_pos, obj_yaw = w.object_pose(held)
        tool_yaw = yaw_of_matrix(R_tool)
        others = [o for o in w.object_ids if o != held]
        if not others:
            return None
        rects = np.array([w.object_rect(o) for o in others], dtype=float).reshape(-1, 5)
        tops = np.array([w.object_z_range(o)[1] for o in others])
        spec = w.spec(held)
        z_lo, _ = w.object_z_range(held)
        opening = min(2 * FINGER_TRAVEL, w.gripper_opening() + 0.025)  # the jaws open on release
        offset_tool = R_tool.T @ (obj_pos - tcp)
        z_tcp = float(p[2]) + self.config.release_clearance + float(tcp[2] - z_lo)
        for turn in (0.0, math.pi / 2, math.pi / 4, -math.pi / 4):
            new_tool = tool_yaw + turn
            obj_off = top_down_rotation(new_tool) @ offset_tool
            tcp_xy = (float(p[0] - obj_off[0]), float(p[1] - obj_off[1]))
            body = spec_rect(spec, xy=(float(p[0]), float(p[1])), yaw=obj_yaw + turn)
            if overlaps_any(np.array([body]), rects, margin=0.004).any():
                continue
            if gripper_footprint_clear((tcp_xy[0], tcp_xy[1], z_tcp), new_tool, opening, rects, tops):
                logger.debug("release of %s at %s: turn %.0f deg keeps the fingers clear", held,
                            np.round(p, 3).tolist(), math.degrees(turn))
                return None if turn == 0.0 else float(obj_yaw + turn)
        logger.debug("release of %s at %s: no heading keeps the fingers clear", held, np.round(p, 3).tolist())
        return None

    def place_in(self, receptacle_id: str) -> ExecutionResult:
        """Lower the held object into a receptacle (bowl, cup, container, ...) and release it
        above the floor; success when its centre rests inside the receptacle's opening and
        below the rim. In a rectangular receptacle the object's long axis is turned along
        the opening's long axis."""
        w = self.world
        spec = w.spec(receptacle_id)
        interior = catalog.receptacle_interior(spec)
        if interior is None:
            return self._fail("infeasible", f"{receptacle_id} is not a receptacle", receptacle_id, w.data.time)
        pos, yaw = w.object_pose(receptacle_id)
        z_lo, z_hi = w.object_z_range(receptacle_id)
        c, s = math.cos(yaw), math.sin(yaw)
        cx = pos[0] + c * interior.center[0] - s * interior.center[1]
        cy = pos[1] + s * interior.center[0] + c * interior.center[1]
        return self._place(np.array([cx, cy]), z_lo + interior.floor, yaw=None,
                           check=("in", receptacle_id), receptacle=(receptacle_id, interior, z_lo + interior.rim, yaw))

    def place_on(self, support_id: str) -> ExecutionResult:
        """Put the held object on top of another object (a plate, a container lid, ...) at its
        centre; success when it rests on the support's footprint."""
        w = self.world
        spec = w.spec(support_id)
        pos, _ = w.object_pose(support_id)
        interior = catalog.receptacle_interior(spec)
        z_lo, z_top = w.object_z_range(support_id)
        if interior is not None and spec.shape == "plate":
            z_top = z_lo + interior.floor  # onto the plate's flat, inside the rim
        return self._place(np.asarray(pos[:2]), z_top, yaw=None, check=("on", support_id))

    def move_wrist_camera_to(self, look_at_point, distance: float = 0.4, elevation: float = math.radians(60),
                             azimuth: float = math.pi) -> ExecutionResult:
        """Point the wrist camera at ``look_at_point`` from ``distance`` (m), ``elevation``
        (rad above the table plane) and ``azimuth`` (rad, heading of the camera as seen from
        the point; pi = from the robot's side). Camera position
        c = p + distance (cos el cos az, cos el sin az, sin el), optical axis toward p,
        image right = (-sin az, cos az, 0)."""
        p = np.asarray(look_at_point, dtype=float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise SceneError("look_at_point", f"expected three finite numbers, got {look_at_point!r}")
        if not (0.1 <= distance <= 1.0):
            raise SceneError("distance", f"must be in [0.1, 1.0] m, got {distance!r}")
        if not (math.radians(10) <= elevation <= math.radians(90)):
            raise SceneError("elevation", f"must be in [10, 90] degrees, got {math.degrees(elevation):.1f}")
        t0 = self.world.data.time
        ce, se = math.cos(elevation), math.sin(elevation)
        cam = p + distance * np.array([ce * math.cos(azimuth), ce * math.sin(azimuth), se])
        R = look_rotation_mujoco(p - cam, (-math.sin(azimuth), math.cos(azimuth), 0.0))
        if np.linalg.norm(cam - np.array([0, 0, 0.364])) > 1.0:
            return self._fail("unreachable", f"camera position {np.round(cam, 3).tolist()} is out of reach", None, t0)
        try:
            self._transfer_to(cam, R, held=self._held_now(), site=WRIST_CAMERA_SITE)
        except _Abort as e:
            return self._fail(e.reason, e.detail, None, t0)
        return ExecutionResult(True, None, f"wrist camera at {np.round(cam, 3).tolist()} looking at "
                               f"{np.round(p, 3).tolist()}", None, self.world.data.time - t0)

    def home(self) -> ExecutionResult:
        """Move the arm to :data:`HOME_QPOS` in joint space (min-jerk, joint-speed capped)."""
        t0 = self.world.data.time
        held = self._held_now()
        try:
            p, _ = self.world.tcp_pose()
            if p[2] < self.config.travel_height - 0.02:
                self._line(p + np.array([0, 0, self.config.travel_height - p[2]]), self.world.tcp_pose()[1],
                           speed=self.config.approach_speed, held=held)
            q0 = self.world.arm_ctrl
            q1 = np.array(HOME_QPOS)
            T = max(1.875 * float(np.max(np.abs(q1 - q0))) / self.config.joint_speed, 0.3)
            n = max(2, int(math.ceil(T / self.config.ik_dt)) + 1)
            s = min_jerk(np.linspace(0, 1, n))
            qs = q0[None, :] + s[:, None] * (q1 - q0)[None, :]
            self._run(qs, np.linspace(0, T, n), held=held)
            self._settle_arm(q1)
        except _Abort as e:
            return self._fail(e.reason, e.detail, None, t0)
        return ExecutionResult(True, None, "at home", None, self.world.data.time - t0)

    def open_gripper(self) -> None:
        """Open the jaws fully (85 mm) and wait for them."""
        self._gripper(2 * FINGER_TRAVEL, wait=True)
        self._holding = None

    # ------------------------------------------------------------------------------
    # Place
    # ------------------------------------------------------------------------------
    def _wrist_yaw(self, psi: float, goal_xy) -> float:
        """Of the two tool yaws psi and psi + pi (same jaw line), the one that leaves joint 6
        nearest zero: with the tool pointing down its yaw is psi ~ q1 - q6 + const, so
        q6' ~ q6 - wrap(psi' - psi_now) + wrap(phi_goal - phi_now), phi the base azimuth
        atan2(y, x) of the TCP. Keeps the wrist away from its +-2 pi stops."""
        p, R = self.world.tcp_pose()
        psi_now = yaw_of_matrix(R)
        d_phi = wrap_angle(math.atan2(goal_xy[1], goal_xy[0]) - math.atan2(p[1], p[0]))
        q6 = float(self.world.arm_qpos[5])
        best = min((psi, psi + math.pi), key=lambda c: abs(q6 - wrap_angle(c - psi_now) + d_phi))
        return psi_now + wrap_angle(best - psi_now)

    def _held_now(self) -> str | None:
        return self.world.held_object()

    def _place(self, target_xy: np.ndarray, support_z: float, *, yaw: float | None, check: tuple,
               receptacle: tuple | None = None) -> ExecutionResult:
        w, cfg = self.world, self.config
        t0 = w.data.time
        held = w.held_object()
        if held is None:
            if self._holding is not None:
                lost, self._holding = self._holding, None
                return self._fail("slipped", f"{lost} is no longer in the gripper", lost, t0)
            return self._fail("missed", "nothing is held", None, t0)
        tcp, R_tool = w.tcp_pose()
        obj_pos, obj_yaw = w.object_pose(held)
        tool_yaw = yaw_of_matrix(R_tool)
        if yaw is None and receptacle is not None and receptacle[1].opening[0] != receptacle[1].opening[1]:
            # a rectangular receptacle: lay the object's long axis along the opening's long axis
            a_r = receptacle[3] + (0.0 if receptacle[1].opening[0] >= receptacle[1].opening[1] else math.pi / 2)
            a_o = 0.0 if spec_size_x_long(w.spec(held)) else math.pi / 2
            # obj_yaw' + a_o = a_r (mod pi), the turn of least magnitude
            yaw = obj_yaw + wrap_angle(2.0 * (a_r - a_o - obj_yaw)) / 2.0
        if yaw is None:
            new_tool_yaw = tool_yaw
        else:
            new_tool_yaw = self._wrist_yaw(tool_yaw + wrap_angle(float(yaw) - obj_yaw), target_xy)
        R_new = top_down_rotation(new_tool_yaw)
        offset_tool = R_tool.T @ (obj_pos - tcp)
        z_lo, _ = w.object_z_range(held)
        below = float(tcp[2] - z_lo)  # TCP height above the object's lowest point
        obj_off = R_new @ offset_tool
        p_release = np.array([target_xy[0] - obj_off[0], target_xy[1] - obj_off[1],
                              support_z + cfg.release_clearance + below])
        spec = w.spec(held)
        opening = w.gripper_opening()
        if receptacle is not None:
            rid, interior, rim_z, r_yaw = receptacle
            short, long_ = sorted(spec.size[:2])
            if short > min(interior.opening) - 0.004:
                return self._fail("infeasible", f"{held} ({short * 1000:.0f} mm across) does not fit into "
                                  f"{rid} ({min(interior.opening) * 1000:.0f} mm opening)", held, t0)
            jaw_span = opening + 2 * PAD_THICKNESS + 0.006
            if jaw_span > min(interior.opening) or 2 * PAD_HALF_WIDTH + 0.006 > min(interior.opening):
                # fingers cannot go inside: release with the fingertips above the rim
                p_release[2] = max(p_release[2], rim_z + 0.012 + TCP_TO_TIP)
            if long_ > max(interior.opening):
                # too long to lie flat inside: let it down onto the rim / wall
                p_release[2] = max(p_release[2], rim_z + cfg.release_clearance + below)
        R = R_new
        p_above = p_release.copy()
        p_above[2] = max(p_release[2] + cfg.pre_grasp_height, cfg.travel_height)
        for p, name in ((p_above, "above the goal"), (p_release, "release")):
            if not within_reach(p, R[:, 2]):
                return self._fail("unreachable", f"{name} pose {np.round(p, 3).tolist()} is out of the arm's reach",
                                  held, t0)
        try:
            self._transfer_to(p_above, R, held=held)
            self._line(p_release, R, speed=cfg.approach_speed, held=held)
            if w.held_object() != held:
                raise _Abort("slipped", f"{held} was lost before release")
            self._gripper(min(2 * FINGER_TRAVEL, opening + 0.025), wait=True)
            self._wait(cfg.settle_time)
            self._holding = None
            p_up = p_release + np.array([0, 0, max(0.08, cfg.travel_height - p_release[2])])
            self._line(p_up, R, speed=cfg.approach_speed, held=None, allow_touch=(held,))
            self._wait(0.2)
        except _Abort as e:
            return self._fail(e.reason, e.detail, held, t0)
        if w.held_object() == held:
            return self._fail("misplaced", f"{held} stuck to the gripper after release", held, t0)
        ok, detail = self._check_placement(held, check)
        if not ok:
            return self._fail("misplaced", detail, held, t0)
        return ExecutionResult(True, None, detail, held, w.data.time - t0)

    def _check_placement(self, oid: str, check: tuple) -> tuple[bool, str]:
        w = self.world
        pos, _ = w.object_pose(oid)
        kind, what = check
        if kind == "point":
            d = float(np.linalg.norm(pos[:2] - what[:2]))
            return d <= 0.03, f"{oid} rests {d * 1000:.0f} mm from the goal point"
        rpos, ryaw = w.object_pose(what)
        rspec = w.spec(what)
        c, s = math.cos(ryaw), math.sin(ryaw)
        d = pos[:2] - rpos[:2]
        local = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])
        if kind == "in":
            interior = catalog.receptacle_interior(rspec)
            lx = local[0] - interior.center[0]
            ly = local[1] - interior.center[1]
            inside = abs(lx) <= interior.opening[0] / 2 and abs(ly) <= interior.opening[1] / 2
            below_rim = pos[2] < w.object_z_range(what)[0] + interior.rim
            if inside and below_rim:
                return True, f"{oid} is in {what} ({np.hypot(lx, ly) * 1000:.0f} mm from its centre)"
            return False, f"{oid} came to rest outside {what} (offset {np.round([lx, ly], 3).tolist()} m)"
        on = abs(local[0]) <= rspec.size[0] / 2 and abs(local[1]) <= rspec.size[1] / 2
        if on and "table" not in w.objects_touching(oid):
            return True, f"{oid} is on {what}"
        return False, f"{oid} is not on {what}"

    # ------------------------------------------------------------------------------
    # Motion
    # ------------------------------------------------------------------------------
    def _transfer_to(self, p_goal: np.ndarray, R_goal: np.ndarray, *, held: str | None,
                     site: str = TCP_SITE) -> None:
        """Up to travel height (if low), across at that height, then down to the goal."""
        cfg = self.config
        p, R = self.world.site_pose(site)
        horizontal = float(np.linalg.norm(p_goal[:2] - p[:2]))
        travel = max(cfg.travel_height, float(p_goal[2]))
        if horizontal > 0.03 and p[2] < travel - 0.01:
            self._line(np.array([p[0], p[1], travel]), R, speed=cfg.approach_speed, held=held, site=site)
            p = np.array([p[0], p[1], travel])
        if horizontal > 0.03 or rotation_error(R, R_goal) > 0.05:
            self._line(np.array([p_goal[0], p_goal[1], max(travel, p[2]) if horizontal > 0.03 else p_goal[2]]),
                       R_goal, speed=cfg.linear_speed, held=held, site=site)
        p, _ = self.world.site_pose(site)
        if np.linalg.norm(p - p_goal) > 1e-3:
            self._line(p_goal, R_goal, speed=cfg.linear_speed, held=held, site=site)

    def _line(self, p_goal, R_goal, *, speed: float, held: str | None, site: str = TCP_SITE,
              allow_touch=(), pad_touch=()) -> None:
        """Plan and execute one straight Cartesian segment of ``site`` (see module doc)."""
        cfg = self.config
        p0, R0 = self.world.site_pose(site)
        p_goal = np.asarray(p_goal, dtype=float)
        d = float(np.linalg.norm(p_goal - p0))
        th = rotation_error(R0, R_goal)
        T = max(1.875 * d / speed, 1.875 * th / cfg.angular_speed, 0.15)
        q_start = self.world.arm_ctrl
        for _ in range(4):
            qs, ts = self._plan(p0, R0, p_goal, R_goal, q_start, T, site)
            dq = np.abs(np.diff(qs, axis=0)).max(axis=1) / np.diff(ts)
            peak = float(dq.max()) if len(dq) else 0.0
            if peak <= cfg.joint_speed:
                break
            T *= 1.1 * peak / cfg.joint_speed
        else:
            raise _Abort("ik-failed", f"segment to {np.round(p_goal, 3).tolist()} needs joint speed "
                         f"{peak:.2f} rad/s (limit {cfg.joint_speed:.2f}): near a singularity")
        self._run(qs, ts, held=held, allow_touch=allow_touch, pad_touch=pad_touch)
        self._settle_arm(qs[-1])

    def _plan(self, p0, R0, p1, R1, q_start, T: float, site: str) -> tuple[np.ndarray, np.ndarray]:
        cfg = self.config
        n = max(2, int(math.ceil(T / cfg.ik_dt)) + 1)
        ts = np.linspace(0.0, T, n)
        s = min_jerk(ts / T)
        q = np.asarray(q_start, dtype=float)
        qs = [q]
        for k in range(1, n):
            p = p0 + s[k] * (p1 - p0)
            R = slerp_matrix(R0, R1, float(s[k]))
            last = k == n - 1
            r = self.ik.solve(p, R, q, site=site, max_iters=100 if last else cfg.ik_iters,
                              pos_tol=cfg.final_tol if last else 5e-4, rot_tol=0.01 if last else 0.005)
            tol = cfg.final_tol if last else cfg.track_tol
            rot_tol = 0.02 if last else 0.06
            if not last and (r.position_error > tol or r.rotation_error > rot_tol):
                # fell behind (fast rotation, near a limit): iterate longer on this sample
                r = self.ik.solve(p, R, r.q, site=site, max_iters=60, pos_tol=5e-4, rot_tol=0.005)
            if r.position_error > tol or r.rotation_error > rot_tol:
                raise _Abort("ik-failed", f"IK could not reach {np.round(p, 3).tolist()} "
                             f"(error {r.position_error * 1000:.1f} mm, {math.degrees(r.rotation_error):.1f} deg)")
            q = r.q
            qs.append(q)
        return np.array(qs), ts

    def _run(self, qs: np.ndarray, ts: np.ndarray, *, held: str | None, allow_touch=(), pad_touch=()) -> None:
        """Stream a timed joint path to the servos, checking collisions and the held object.
        Any robot geom may touch ``allow_touch`` objects and the held one; only the pads
        may touch ``pad_touch`` objects."""
        w, cfg = self.world, self.config
        dt = self._nstep * w.timestep
        n = max(1, int(math.ceil(ts[-1] / dt)))
        # objects already touching the robot when the segment starts may be moved away from
        already = tuple(o for _, o in w.robot_collisions() if o != "table")
        ignore = tuple(allow_touch) + ((held,) if held else ()) + already
        for k in range(1, n + 1):
            t = min(k * dt, ts[-1])
            q = np.array([np.interp(t, ts, qs[:, j]) for j in range(qs.shape[1])])
            w.set_arm_ctrl(q)
            self._step(self._nstep)
            hits = w.robot_collisions(ignore_objects=ignore, pad_objects=pad_touch)
            if hits:
                w.set_arm_ctrl(w.arm_qpos)
                raise _Abort("collision", f"{hits[0][0]} hit {hits[0][1]}")
            if held is not None and k % 5 == 0 and w.held_object() != held:
                raise _Abort("slipped", f"{held} slipped out of the gripper while moving")

    def _settle_arm(self, q_goal, *, tol: float = 2e-3, timeout: float = 0.5) -> None:
        w = self.world
        w.set_arm_ctrl(q_goal)
        t_end = w.data.time + timeout
        while w.data.time < t_end:
            if np.max(np.abs(w.arm_qpos - q_goal)) < tol and np.max(np.abs(w.arm_qvel)) < 0.02:
                return
            self._step(self._nstep)

    def _gripper(self, opening: float, *, wait: bool) -> None:
        w = self.world
        w.set_gripper_ctrl(opening)
        if wait:
            t_end = w.data.time + 0.5
            target = float(np.clip(opening, 0, 2 * FINGER_TRAVEL))
            while w.data.time < t_end and abs(w.gripper_opening() - target) > 0.002:
                self._step(self._nstep)

    def _close(self) -> float:
        """Close the jaws until the fingers stop (or ``close_time``); returns the opening."""
        w, cfg = self.world, self.config
        w.set_gripper_ctrl(0.0)
        t0 = w.data.time
        still = 0
        while w.data.time - t0 < cfg.close_time:
            self._step(self._nstep)
            if w.data.time - t0 > 0.1 and np.max(np.abs(w.finger_qvel)) < 0.003:
                still += 1
                if still >= 5:
                    break
            else:
                still = 0
        self._wait(0.1)
        return w.gripper_opening()

    def _wait(self, seconds: float) -> None:
        n = int(round(seconds / (self._nstep * self.world.timestep)))
        for _ in range(n):
            self._step(self._nstep)

    def _step(self, n: int) -> None:
        self.world.step(n)
        if self.on_frame is not None and self.record_every:
            self._steps_since_frame += n
            if self._steps_since_frame >= self.record_every:
                self._steps_since_frame = 0
                self.frames_emitted += 1
                self.on_frame(self.world.model, self.world.data)

    def _fail(self, reason: str, detail: str, object_id: str | None, t0: float) -> ExecutionResult:
        logger.info("execution failed (%s): %s", reason, detail)
        return ExecutionResult(False, reason, detail, object_id, self.world.data.time - t0)

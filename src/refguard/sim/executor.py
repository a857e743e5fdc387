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
- ``misplaced``: the object was released but did not come to rest where asked;
- ``blocked``: the pre-motion gripper check found the open gripper at the grasp or release
  pose overlapping a neighbour (nothing moved);
- ``disturbed``: the release or the retreat moved the receptacle or a neighbour by more
  than ``disturb_tolerance`` (e.g. the open pads wedged against a bowl wall and lifted it).

A pick is verified before it counts (:meth:`Executor.verify_grasp`): both pads touch the
object with a normal force of at least ``grip_force_min`` whose direction lies within
``grip_cone_deg`` of the closing direction, and a short test lift (``test_lift``) raises the
object with the hand; on a slip the executor opens, goes back to the grasp pose and
closes once more (one re-grasp). After a verified pick :attr:`ExecutionResult.hold` is the
measured pose of the object in the hand (what a placement must be computed with).

A place descends to the release pose and stops early when the held object touches
something (a neighbour touched more than ``contact_band`` above the release pose: it backs
off along the contact normal and tries again, twice, else a collision, the object kept),
opens the jaws only ``release_open`` wider than they hold, waits until the object is
still, and retreats while watching every other object.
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
from .world import (FINGER_TRAVEL, HOME_QPOS, JOINT_SPEED, PAD_GEOMS, TCP_SITE, WRIST_CAMERA_SITE, World,
                    wrap_angle, yaw_of_matrix)

logger = logging.getLogger(__name__)

REASONS = ("unreachable", "ik-failed", "slipped", "collision", "missed", "infeasible", "misplaced", "blocked",
           "disturbed")

FrameCallback = Callable[[mujoco.MjModel, mujoco.MjData], None]
#: The pre-motion gripper check the environment gives the executor (required for a pick or
#: a place): ``check(tcp, tool_yaw, opening, exclude) -> (clear, what it would hit)`` on the
#: world's current objects (all but the ids in ``exclude``). SimEnv passes the planner's own
#: check (:func:`refguard.runtime.gripper.gripper_clearance`), so a plan is checked before it
#: moves with the same gripper model it was made with; the executor has no gripper model of
#: its own.
GripperCheck = Callable[[tuple, float, float, tuple], tuple[bool, str]]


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
    #: after a verified pick: (offset_x, offset_y, offset_z, yaw, below, opening) -- the object's
    #: box centre in the tool frame, its yaw minus the tool yaw, the TCP height above the
    #: object's lowest point and the jaw gap it is held at
    hold: tuple[float, float, float, float, float, float] | None = None
    #: what the primitive got through: pick ``executed``, ``verified``, ``regrasped``; place
    #: ``released``, ``settled``, ``nudged`` (guarded back-offs from a neighbour),
    #: ``displaced`` (largest move of another object, m)
    checks: tuple[tuple[str, float], ...] = ()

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
    #: ``yaw`` is the tool yaw to execute as is (a plan's choice, already reach-checked);
    #: False lets the executor take psi or psi + pi, whichever turns the wrist least
    exact_yaw: bool = False


@dataclass(frozen=True)
class ReleasePose:
    """A planned release, executed as is: the TCP at release ``tcp``, the tool yaw
    ``tool_yaw`` (heading of the tool x axis), the jaw gap to open to (None: the held gap +
    ``release_open``) and the TCP waypoints ``path`` = (travel..., above, release,
    retreat...) (empty: straight above the release at ``pre_grasp_height``)."""

    tcp: tuple[float, float, float]
    tool_yaw: float
    opening: float | None = None
    path: tuple = ()
    #: the held object's width across the jaws as the plan saw it (m; None: unknown): on
    #: release the jaws open to at least this + ``release_open`` where the gripper check
    #: allows, so the object's widest part, settling between the pads, is not wedged
    object_width: float | None = None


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
    ``travel_height`` minimum TCP height for transfers (0.22 m); ``close_time`` max time
    to close (0.6 s);
    ``settle_time`` longest wait for the released object to be still (1.0 s; it is still
    when its speed stays below ``still_speed`` 0.01 m/s and 0.2 rad/s for 0.05 s);
    ``release_open`` how much wider than the held gap the jaws open on release (8 mm);
    ``grip_force_min`` smallest normal force per pad of a verified grasp (2 N);
    ``grip_cone_deg`` largest angle between a pad's contact normal and the closing
    direction (35 deg); ``test_lift`` height of the verification lift (0.03 m);
    ``disturb_tolerance`` largest move of the receptacle or a neighbour during a release and
    retreat (5 mm); ``contact_band`` how far above the release pose a descent
    may stop on a neighbour (not the table or the destination) and still release (12 mm;
    higher up it is a contact with a neighbour); then the descent backs off along the contact
    normal by ``nudge_step`` (8 mm) and goes down again, at most ``nudges`` (2) times, before
    it is a collision and the object is kept; ``release_extra`` how much further below a
    planned release pose the descent may go on, slowly, until the held object touches down
    (20 mm, else 10 or 5 mm, as far as the gripper check at the lower pose allows; only when
    the object hangs below the fingertips, which then touch down after it, and never into a
    receptacle).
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
    close_time: float = 0.6
    settle_time: float = 1.0
    still_speed: float = 0.01
    release_open: float = 0.008
    grip_force_min: float = 2.0
    grip_cone_deg: float = 35.0
    test_lift: float = 0.03
    disturb_tolerance: float = 0.005
    contact_band: float = 0.012
    release_extra: float = 0.02
    nudges: int = 2
    nudge_step: float = 0.008

    def __post_init__(self):
        for name in ("linear_speed", "approach_speed", "angular_speed", "joint_speed", "ik_dt", "control_dt",
                     "track_tol", "final_tol", "close_time", "settle_time", "still_speed", "release_open",
                     "grip_force_min", "grip_cone_deg", "test_lift", "disturb_tolerance"):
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
                 on_frame: FrameCallback | None = None, record_every: int = 0, ik: ArmIK | None = None,
                 gripper_check: GripperCheck | None = None):
        if not isinstance(world, World):
            raise ConfigError("world", f"expected a World, got {type(world).__name__}")
        if isinstance(record_every, bool) or not isinstance(record_every, int) or record_every < 0:
            raise ConfigError("record_every", f"must be a non-negative integer, got {record_every!r}")
        self.world = world
        self.config = config or ExecutorConfig()
        self.on_frame = on_frame
        self.record_every = record_every
        self.ik = ik or ArmIK()
        self.gripper_check = gripper_check
        #: what the held object touched when the last descent stopped early
        self.stopped_on: tuple[str, ...] = ()
        self._holding: str | None = None
        self._steps_since_frame = 0
        self.frames_emitted = 0
        n = self.config.control_dt / world.timestep
        self._nstep = max(1, int(round(n)))

    # ------------------------------------------------------------------------------
    # Primitives
    # ------------------------------------------------------------------------------
    def pick(self, object_id: str, *, grasp: GraspCandidate, path: tuple | None = None) -> ExecutionResult:
        """Execute a planned grasp: approach above the object, open to the grasp's
        ``opening``, descend, close, verify (:meth:`verify_grasp`, one re-grasp on a slip),
        lift; success when physics says the object is held (:meth:`World.held_object`).

        The grasp's position, tool yaw and opening are executed exactly, after the pre-motion
        gripper check (:meth:`gripper_clear`; ``blocked`` when the open gripper at the grasp
        pose would overlap a neighbour). The executor samples no grasps of its own: the one
        grasp sampler is the planner's (:mod:`refguard.runtime.planner`). ``path`` = the
        plan's TCP waypoints ``(travel..., pre_grasp, grasp, lift)``; None: up to travel
        height, across, down to ``pre_grasp_height`` above the grasp, lift by ``lift_height``."""
        w = self.world
        w._check_id(object_id)
        held = w.held_object()
        if held is not None:
            raise SceneError("held", f"already holding {held!r}; place it before picking {object_id!r}")
        t0 = w.data.time
        if not isinstance(grasp, GraspCandidate):
            raise ConfigError("grasp", f"expected a GraspCandidate (a planned grasp), got {type(grasp).__name__}")
        if grasp.object_id != object_id:
            raise SceneError("grasp.object_id", f"grasp is for {grasp.object_id!r}, not {object_id!r}")
        if not w.spec(object_id).graspable:
            return self._fail("infeasible", f"{object_id} is not graspable", object_id, t0)
        cfg = self.config
        psi = grasp.yaw if grasp.exact_yaw else self._wrist_yaw(grasp.yaw, grasp.position)
        R = top_down_rotation(psi)
        p_grasp = np.array(grasp.position, dtype=float)
        if path:
            pts = [np.asarray(p, dtype=float) for p in path]
            k = min(range(len(pts)), key=lambda i: float(np.linalg.norm(pts[i] - p_grasp)))
            via, p_pre = pts[:max(k - 1, 0)], pts[k - 1] if k >= 1 else p_grasp + np.array([0, 0, cfg.pre_grasp_height])
            lift = pts[k + 1:] or [p_grasp + np.array([0, 0, cfg.lift_height])]
        else:
            via, p_pre = [], p_grasp + np.array([0, 0, cfg.pre_grasp_height])
            lift = [p_grasp + np.array([0, 0, cfg.lift_height])]
        for p, name in [(q, "travel") for q in via] + [(p_pre, "pre-grasp"), (p_grasp, "grasp")] + \
                [(q, "lift") for q in lift]:
            if not within_reach(p, R[:, 2]):
                return self._fail("unreachable", f"{name} pose {np.round(p, 3).tolist()} for {object_id} is out "
                                  f"of the arm's reach", object_id, t0)
        ok, why = self.gripper_clear(p_grasp, psi, grasp.opening, exclude=(object_id,))
        if not ok:
            return self._fail("blocked", f"the open gripper at the grasp of {object_id} would {why}", object_id, t0)
        checks: dict[str, float] = {"executed": 1.0}
        try:
            if path:
                for q in via + [p_pre]:  # the plan's waypoints, straight segments between them
                    self._line(q, R, speed=cfg.linear_speed, held=None)
            else:
                self._transfer_to(p_pre, R, held=None)
            self._gripper(grasp.opening, wait=True)
            width, verdict = 0.0, ""
            for attempt in range(2):
                if attempt:
                    checks["regrasped"] = 1.0
                    logger.info("re-grasping %s: %s", object_id, verdict)
                    self._gripper(grasp.opening, wait=True)
                    self._wait(0.2)
                self._line(p_grasp, R, speed=cfg.approach_speed, held=None, pad_touch=(object_id,),
                           allow_touch=(object_id,) if attempt else ())
                width = self._close()
                if width < 0.003:
                    raise _Abort("missed", f"the jaws closed on nothing at {np.round(p_grasp, 3).tolist()}")
                ok, verdict = self.verify_grasp(object_id, R, p_grasp)
                if ok:
                    break
            else:
                between = w.between_fingers()
                self._line(lift[0], R, speed=cfg.approach_speed, held=None, allow_touch=between)
                held = w.held_object()
                if held is not None and held != object_id:
                    self._holding = held
                    raise _Abort("missed", f"lifted {held} instead of {object_id}")
                if held is None:
                    raise _Abort("slipped" if object_id in between else "missed", f"grasp not verified: {verdict}")
                raise _Abort("slipped", f"grasp not verified after a re-grasp: {verdict}")
            checks["verified"] = 1.0
            between = w.between_fingers()
            for q in lift:
                self._line(q, R, speed=cfg.approach_speed, held=None, allow_touch=between)
            held = w.held_object()
            if held is None:
                raise _Abort("slipped", f"{object_id} was between the pads but fell while lifting")
            if held != object_id:
                self._holding = held
                raise _Abort("missed", f"lifted {held} instead of {object_id}")
        except _Abort as e:
            return self._fail(e.reason, e.detail, object_id, t0, checks)
        self._holding = object_id
        return ExecutionResult(True, None, f"picked {object_id} (jaw opening {width * 1000:.0f} mm)",
                               object_id, w.data.time - t0, hold=self.measure_hold(object_id),
                               checks=tuple(checks.items()))

    def verify_grasp(self, object_id: str, R: np.ndarray, p_grasp: np.ndarray) -> tuple[bool, str]:
        """Is ``object_id`` gripped? Both pads touch it with a summed normal force of at least
        ``grip_force_min`` (``mujoco.mj_contactForce``) along a contact normal within
        ``grip_cone_deg`` of the closing direction (tool y axis of ``R``); then a test lift of
        ``test_lift`` raises the object with the hand (it rises by at least 60 % of the lift
        and is :meth:`World.held_object`). Returns (ok, why not)."""
        cfg, w = self.config, self.world
        forces = self.pad_forces(object_id, R[:, 1])
        weak = [name for name, f in forces.items() if f < cfg.grip_force_min]
        if weak:
            return False, (f"{' and '.join(weak)} pad{'s' if len(weak) > 1 else ''} "
                           f"below {cfg.grip_force_min:.0f} N on {object_id} within {cfg.grip_cone_deg:.0f} deg "
                           f"of the closing direction ({', '.join(f'{k} {v:.1f} N' for k, v in forces.items())})")
        z0 = float(w.object_pose(object_id)[0][2])
        p_up = p_grasp + np.array([0.0, 0.0, cfg.test_lift])
        self._line(p_up, R, speed=0.5 * cfg.approach_speed, held=None, allow_touch=w.between_fingers())
        self._wait(0.1)
        rise = float(w.object_pose(object_id)[0][2]) - z0
        if w.held_object() != object_id or rise < 0.6 * cfg.test_lift:
            self._line(p_grasp, R, speed=0.5 * cfg.approach_speed, held=None, allow_touch=(object_id,),
                       pad_touch=(object_id,))
            return False, f"{object_id} rose {rise * 1000:.0f} mm of a {cfg.test_lift * 1000:.0f} mm test lift"
        return True, ""

    def pad_forces(self, object_id: str, closing) -> dict[str, float]:
        """Per pad (``left``, ``right``), the summed normal force (N) of its contacts with
        ``object_id`` whose normal lies within ``grip_cone_deg`` of the closing direction."""
        m, d = self.world.model, self.world.data
        pads = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n): n.split("/")[-1].split("_")[0] for n in PAD_GEOMS}
        body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, self.world.spec(object_id).body_name)
        cos_max = math.cos(math.radians(self.config.grip_cone_deg))
        y = np.asarray(closing, dtype=float)
        out = {"left": 0.0, "right": 0.0}
        f6 = np.zeros(6)
        for i in range(d.ncon):
            c = d.contact[i]
            g1, g2 = int(c.geom[0]), int(c.geom[1])
            pad = pads.get(g1) if g1 in pads else pads.get(g2)
            other = g2 if g1 in pads else g1
            if pad is None or int(m.geom_bodyid[other]) != body:
                continue
            mujoco.mj_contactForce(m, d, i, f6)
            n = np.asarray(c.frame[:3])
            if abs(float(n @ y)) >= cos_max:
                out[pad] += abs(float(f6[0]))
        return out

    def measure_hold(self, object_id: str) -> tuple[float, float, float, float, float, float]:
        """How the object sits in the hand now: (x, y, z) of its box centre in the tool frame,
        its yaw minus the tool yaw (wrapped), the TCP height above its lowest point and the jaw
        gap."""
        w = self.world
        tcp, R = w.tcp_pose()
        pos, yaw = w.object_pose(object_id)
        off = R.T @ (pos - tcp)
        z_lo, _ = w.object_z_range(object_id)
        return (float(off[0]), float(off[1]), float(off[2]), float(wrap_angle(yaw - yaw_of_matrix(R))),
                float(tcp[2] - z_lo), float(w.gripper_opening()))

    def gripper_clear(self, tcp, tool_yaw: float, opening: float, *, exclude: tuple[str, ...] = ()
                      ) -> tuple[bool, str]:
        """The pre-motion check: the open gripper at TCP ``tcp`` with tool yaw ``tool_yaw`` and
        jaw gap ``opening`` against the world's current object boxes (all but ``exclude`` and
        the held object), by the environment's ``gripper_check`` (the planner's gripper model).
        Returns (clear, what it would hit). No check given: :class:`ConfigError` -- the
        executor does not move a gripper it cannot check."""
        if self.gripper_check is None:
            raise ConfigError("gripper_check", "picking or placing needs the pre-motion gripper check "
                              "(the planner's gripper model, e.g. refguard.runtime.sim_env.world_gripper_check)")
        held = self.world.held_object()
        return self.gripper_check(tuple(float(v) for v in tcp), float(tool_yaw), float(opening),
                                  tuple(exclude) + ((held,) if held else ()))

    def tip_below_tcp(self) -> float:
        """How far the pads reach below the TCP now (m), from the MuJoCo model's pad boxes
        (the gripper MJCF; no copy of its numbers)."""
        m, d = self.world.model, self.world.data
        low = math.inf
        for name in PAD_GEOMS:
            g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name)
            R = d.geom_xmat[g].reshape(3, 3)
            low = min(low, float(d.geom_xpos[g][2] - np.abs(R[2]) @ m.geom_size[g]))
        return float(self.world.tcp_pose()[0][2] - low)

    def place_at(self, position_xyz, *, release: ReleasePose) -> ExecutionResult:
        """Put the held object down on the table (or a surface) at ``position_xyz`` (the centre
        of its bottom: the goal the placement check compares with) by the plan's ``release``,
        executed as is. Success when it rests within 3 cm."""
        p = np.asarray(position_xyz, dtype=float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise SceneError("position_xyz", f"expected three finite numbers, got {position_xyz!r}")
        return self._place(p[:2], float(p[2]), check=("point", p), release=release)

    def place_in(self, receptacle_id: str, *, release: ReleasePose, at=None) -> ExecutionResult:
        """Lower the held object into a receptacle (bowl, cup, container, ...) by the plan's
        ``release`` (executed as is); success when its centre rests inside the receptacle's
        opening and below the rim. ``at`` (x, y): the goal point in the opening (default its
        centre)."""
        w = self.world
        spec = w.spec(receptacle_id)
        interior = catalog.receptacle_interior(spec)
        if interior is None:
            return self._fail("infeasible", f"{receptacle_id} is not a receptacle", receptacle_id, w.data.time)
        pos, yaw_r = w.object_pose(receptacle_id)
        z_lo, z_hi = w.object_z_range(receptacle_id)
        c, s = math.cos(yaw_r), math.sin(yaw_r)
        cx = pos[0] + c * interior.center[0] - s * interior.center[1]
        cy = pos[1] + s * interior.center[0] + c * interior.center[1]
        xy = np.array([cx, cy]) if at is None else np.asarray(at, dtype=float)[:2]
        return self._place(xy, z_lo + interior.floor, check=("in", receptacle_id),
                           receptacle=(receptacle_id, interior, z_lo + interior.rim, yaw_r), release=release)

    def place_on(self, support_id: str, *, release: ReleasePose, at=None) -> ExecutionResult:
        """Put the held object on top of another object (a plate, a container lid, ...) by the
        plan's ``release`` (executed as is); success when it rests on the support's footprint.
        ``at`` (x, y): the goal point (default the support's centre)."""
        w = self.world
        spec = w.spec(support_id)
        pos, _ = w.object_pose(support_id)
        interior = catalog.receptacle_interior(spec)
        z_lo, z_top = w.object_z_range(support_id)
        if interior is not None and spec.shape == "plate":
            z_top = z_lo + interior.floor  # onto the plate's flat, inside the rim
        xy = np.asarray(pos[:2]) if at is None else np.asarray(at, dtype=float)[:2]
        return self._place(xy, z_top, check=("on", support_id), release=release, support=support_id)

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

    def _place(self, target_xy: np.ndarray, support_z: float, *, check: tuple, release: ReleasePose,
               receptacle: tuple | None = None, support: str | None = None) -> ExecutionResult:
        w, cfg = self.world, self.config
        t0 = w.data.time
        if not isinstance(release, ReleasePose):
            raise ConfigError("release", f"expected a ReleasePose (a planned release), got {type(release).__name__}")
        held = w.held_object()
        if held is None:
            if self._holding is not None:
                lost, self._holding = self._holding, None
                return self._fail("slipped", f"{lost} is no longer in the gripper", lost, t0)
            return self._fail("missed", "nothing is held", None, t0)
        opening = w.gripper_opening()
        dest = receptacle[0] if receptacle is not None else support
        # the plan's release, executed as is
        R = top_down_rotation(float(release.tool_yaw))
        p_release = np.asarray(release.tcp, dtype=float)
        pts = [np.asarray(p, dtype=float) for p in release.path]
        if pts:
            k = min(range(len(pts)), key=lambda i: float(np.linalg.norm(pts[i] - p_release)))
            via = pts[:max(k - 1, 0)]
            p_above = pts[k - 1] if k >= 1 else p_release + np.array([0, 0, cfg.pre_grasp_height])
            retreat = pts[k + 1:]
        else:
            via, retreat = [], []
            p_above = p_release.copy()
            p_above[2] = max(p_release[2] + cfg.pre_grasp_height, cfg.travel_height)
        open_to = float(release.opening) if release.opening is not None else opening + cfg.release_open
        if receptacle is not None:
            short = sorted(w.spec(held).size[:2])[0]
            if short > min(receptacle[1].opening) - 0.004:
                return self._fail("infeasible", f"{held} ({short * 1000:.0f} mm across) does not fit into "
                                  f"{receptacle[0]} ({min(receptacle[1].opening) * 1000:.0f} mm opening)", held, t0)
        open_to = float(min(2 * FINGER_TRAVEL, max(open_to, opening)))
        if release.object_width is not None:
            wide = float(min(2 * FINGER_TRAVEL, release.object_width + cfg.release_open))
            if wide > open_to and self.gripper_clear(p_release, float(release.tool_yaw), wide,
                                                     exclude=(held,))[0]:
                open_to = wide
        for p, name in [(q, "travel") for q in via] + [(p_above, "above the goal"), (p_release, "release")] + \
                [(q, "retreat") for q in retreat]:
            if not within_reach(p, R[:, 2]):
                return self._fail("unreachable", f"{name} pose {np.round(p, 3).tolist()} is out of the arm's reach",
                                  held, t0)
        ok, why = self.gripper_clear(p_release, float(release.tool_yaw), open_to, exclude=(held,))
        if not ok:
            return self._fail("blocked", f"the opening gripper at the release of {held} would {why}", held, t0)
        checks: dict[str, float] = {}
        try:
            for q in via + [p_above]:
                self._line(q, R, speed=cfg.linear_speed, held=held)
            before = {o: w.object_pose(o)[0] for o in w.object_ids if o != held}
            stopped = self._line(p_release, R, speed=cfg.approach_speed, held=held, stop_on_contact=held)
            if not stopped and receptacle is None:
                # at the planned height and still in the air (the plan's box bottom is conservative):
                # go on down slowly until it touches down (only if it hangs below the fingertips;
                # never into a receptacle, whose flared walls the box model does not follow)
                below_now = float(w.tcp_pose()[0][2] - w.object_z_range(held)[0])
                extra = 0.0
                if below_now > self.tip_below_tcp() + 0.003:
                    # as far down as the gripper check allows, held and opened (the plan checked
                    # only the planned pose)
                    for e in (cfg.release_extra, cfg.release_extra / 2, cfg.release_extra / 4):
                        low = p_release - np.array([0.0, 0.0, e])
                        if all(self.gripper_clear(low, float(release.tool_yaw), g,
                                                  exclude=(held,))[0]
                               for g in (w.gripper_opening(), open_to)):
                            extra = e
                            break
                if extra > 0.002:
                    stopped = self._line(p_release - np.array([0.0, 0.0, extra]), R, speed=0.5 * cfg.approach_speed,
                                         held=held, stop_on_contact=held)
                    checks["lowered"] = round(float(p_release[2] - w.tcp_pose()[0][2]), 4)
                    p_release = w.tcp_pose()[0].copy() if stopped else p_release - np.array([0.0, 0.0, extra])
            if stopped:
                # arrived on its support (the table, or the receptacle / support it goes in or on)?
                # touching anything else higher up than ``contact_band`` above the release pose is an
                # unplanned contact: keep the object and report the collision
                other = [o for o in self.stopped_on if o != "table" and o != dest]
                high = float(w.tcp_pose()[0][2] - p_release[2])
                shift = np.zeros(3)
                for _ in range(cfg.nudges):
                    if not (other and high > cfg.contact_band):
                        break
                    # a guarded move: back off the neighbour along the contact normal, go down again
                    away = self._away_from(held, other)
                    if away is None:
                        break
                    shift = shift + cfg.nudge_step * np.array([away[0], away[1], 0.0])
                    checks["nudged"] = checks.get("nudged", 0.0) + 1.0
                    p_now = w.tcp_pose()[0]
                    self._line(p_now + np.array([0.0, 0.0, 0.006]), R, speed=0.5 * cfg.approach_speed, held=held,
                               allow_touch=tuple(other))
                    self._line(np.array([p_release[0] + shift[0], p_release[1] + shift[1], p_now[2] + 0.006]), R,
                               speed=0.5 * cfg.approach_speed, held=held, allow_touch=tuple(other))
                    stopped = self._line(p_release + shift, R, speed=cfg.approach_speed, held=held,
                                         stop_on_contact=held)
                    other = [o for o in self.stopped_on if o != "table" and o != dest] if stopped else []
                    high = float(w.tcp_pose()[0][2] - p_release[2])
                if other and high > cfg.contact_band:
                    raise _Abort("collision", f"{held} touched {', '.join(other)} on the way down, "
                                 f"{high * 1000:.0f} mm above the release pose")
            if w.held_object() != held and held not in w.between_fingers():
                raise _Abort("slipped", f"{held} was lost before release")
            self._gripper(open_to, wait=True)
            self._holding = None
            checks["released"] = 1.0
            if self._wait_still(held, cfg.settle_time):
                checks["settled"] = 1.0
            p_up = retreat or [p_release + np.array([0, 0, max(0.08, cfg.travel_height - p_release[2])])]
            first = np.array(p_release, dtype=float) + np.array([0.0, 0.0, 0.02])
            self._line(first, R, speed=0.5 * cfg.approach_speed, held=None, allow_touch=(held,))
            moved = self._displaced(before)
            if moved[1] > cfg.disturb_tolerance:
                # a pad drags the receptacle or a neighbour: open wide, let it drop back, go on
                logger.info("retreat from %s drags %s (%.0f mm); opening wide", held, moved[0], moved[1] * 1000)
                self._gripper(2 * FINGER_TRAVEL, wait=True)
                self._wait(0.3)
            for q in p_up:
                self._line(q, R, speed=cfg.approach_speed, held=None, allow_touch=(held,) + ((dest,) if dest else ()))
            self._wait(0.2)
        except _Abort as e:
            return self._fail(e.reason, e.detail, held, t0, checks)
        who, d, lift = self._displaced(before, with_lift=True)
        checks["displaced"] = round(d, 4)
        if w.held_object() == held:
            return self._fail("misplaced", f"{held} stuck to the gripper after release", held, t0, checks)
        if d > cfg.disturb_tolerance:
            what = f"lifted {lift * 1000:.0f} mm" if lift > cfg.disturb_tolerance else f"moved {d * 1000:.0f} mm"
            return self._fail("disturbed", f"releasing {held} disturbed {who}: {what} during the release and "
                              f"retreat", held, t0, checks)
        ok, detail = self._check_placement(held, check)
        if stopped:
            detail += f" (descent stopped on contact with {', '.join(self.stopped_on)})"
        if not ok:
            return self._fail("misplaced", detail, held, t0, checks)
        return ExecutionResult(True, None, detail, held, w.data.time - t0, checks=tuple(checks.items()))

    def _away_from(self, oid: str, others) -> np.ndarray | None:
        """Unit horizontal direction pushing ``oid`` away from its contacts with ``others``
        (sum of the contact normals), None when there is none."""
        w = self.world
        m, d = w.model, w.data
        body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, w.spec(oid).body_name)
        bodies = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, w.spec(o).body_name) for o in others
                  if o in w.object_ids}
        v = np.zeros(2)
        for i in range(d.ncon):
            c = d.contact[i]
            b1, b2 = int(m.geom_bodyid[int(c.geom[0])]), int(m.geom_bodyid[int(c.geom[1])])
            n = np.asarray(c.frame[:2], dtype=float)  # from geom 0 to geom 1
            if b1 == body and b2 in bodies:
                v -= n
            elif b2 == body and b1 in bodies:
                v += n
        if float(np.linalg.norm(v)) < 1e-6:
            # no live contact (it bounced off): away from the nearest of them
            p = w.object_pose(oid)[0][:2]
            near = min((o for o in others if o in w.object_ids),
                       key=lambda o: float(np.linalg.norm(w.object_pose(o)[0][:2] - p)), default=None)
            if near is None:
                return None
            v = p - w.object_pose(near)[0][:2]
        nv = float(np.linalg.norm(v))
        return v / nv if nv > 1e-9 else None

    def _displaced(self, before: dict, *, with_lift: bool = False):
        """(object, distance) of the largest move since ``before`` (object -> position), and
        with ``with_lift`` also how far that object rose."""
        w = self.world
        best, d, lift = None, 0.0, 0.0
        for o, p0 in before.items():
            if o not in w.object_ids:
                continue
            p = w.object_pose(o)[0]
            dd = float(np.linalg.norm(p - p0))
            if dd > d:
                best, d, lift = o, dd, float(p[2] - p0[2])
        return (best, d, lift) if with_lift else (best, d)

    def _wait_still(self, oid: str, timeout: float) -> bool:
        """Step until ``oid`` is still (speed < ``still_speed`` and spin < 0.2 rad/s for 0.05 s)
        or ``timeout`` passes; True when it came to rest."""
        w = self.world
        t_end = w.data.time + timeout
        still, need = 0, max(1, int(round(0.05 / (self._nstep * w.timestep))))
        m, d = w.model, w.data
        body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, w.spec(oid).body_name)
        v6 = np.zeros(6)
        while w.data.time < t_end:
            self._step(self._nstep)
            mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, body, v6, 0)
            if float(np.linalg.norm(v6[3:])) < self.config.still_speed and float(np.linalg.norm(v6[:3])) < 0.2:
                still += 1
                if still >= need:
                    return True
            else:
                still = 0
        return False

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
            assert interior is not None  # checked by place_in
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
              allow_touch=(), pad_touch=(), stop_on_contact: str | None = None) -> bool:
        """Plan and execute one straight Cartesian segment of ``site`` (see module doc).
        ``stop_on_contact``: stop early when that (held) object touches anything but the robot
        that it did not touch at the start; returns True when it stopped early."""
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
        stopped = self._run(qs, ts, held=held, allow_touch=allow_touch, pad_touch=pad_touch,
                            stop_on_contact=stop_on_contact)
        self._settle_arm(self.world.arm_qpos if stopped else qs[-1])
        return stopped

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

    def _run(self, qs: np.ndarray, ts: np.ndarray, *, held: str | None, allow_touch=(), pad_touch=(),
             stop_on_contact: str | None = None) -> bool:
        """Stream a timed joint path to the servos, checking collisions and the held object.
        Any robot geom may touch ``allow_touch`` objects and the held one; only the pads
        may touch ``pad_touch`` objects. With ``stop_on_contact`` the path stops (arm held
        where it is; returns True) once that object touches something new besides the robot."""
        w, cfg = self.world, self.config
        touching0 = set(w.objects_touching(stop_on_contact)) - {"robot"} if stop_on_contact else set()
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
            if stop_on_contact:
                new = set(w.objects_touching(stop_on_contact)) - {"robot"} - touching0
                if new:
                    w.set_arm_ctrl(w.arm_qpos)
                    self.stopped_on = tuple(sorted(new))
                    return True
            if held is not None and k % 5 == 0 and w.held_object() != held:
                raise _Abort("slipped", f"{held} slipped out of the gripper while moving")
        return False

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

    def _fail(self, reason: str, detail: str, object_id: str | None, t0: float,
              checks: dict[str, float] | None = None) -> ExecutionResult:
        logger.info("execution failed (%s): %s", reason, detail)
        return ExecutionResult(False, reason, detail, object_id, self.world.data.time - t0,
                               checks=tuple((checks or {}).items()))

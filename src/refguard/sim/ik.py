"""Differential inverse kinematics for the UF850 with mink.

:class:`ArmIK` runs mink on its own kinematic copy of the arm + gripper (no table, no
objects): each iteration solves the QP

    min_v  sum_tasks || J_t v - gain * e_t / dt ||^2_{W_t} + damping ||v||^2
    s.t.   q_min <= q + v dt <= q_max            (mink ConfigurationLimit)

for a frame task on a site (``gripper/tcp`` or ``gripper/wrist_camera``) plus a weak
posture task toward the home posture, then integrates q <- q + v dt. Iterating to
convergence solves a pose; iterating a few times from the previous solution tracks a
Cartesian path sample by sample (the planner in :mod:`refguard.sim.executor`).

The UF850 has a spherical wrist offset 90 mm along the tool axis from the flange; a pose
is kinematically out of reach when the wrist centre w = p_tcp - (d_tcp + 0.09) z_tool is
farther from the shoulder s = (0, 0, 0.364) than the stretched arm,
|w - s| > 0.39 + sqrt(0.15^2 + 0.426^2) (:func:`within_reach`).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import mink
import mujoco
import numpy as np

from ..errors import ConfigError
from .world import ARM_JOINTS, HOME_QPOS, TCP_SITE, robot_model

logger = logging.getLogger(__name__)

#: Shoulder (joint 2 axis) position, upper-arm and forearm lengths of the UF850 (m).
SHOULDER = (0.0, 0.0, 0.364)
UPPER_ARM = 0.39
FOREARM = math.hypot(0.15, 0.426)
WRIST_TO_FLANGE = 0.09
#: Flange-to-TCP distance of the gripper (m), along the tool axis.
TCP_OFFSET = 0.13


def within_reach(tcp_position, tool_z, *, margin: float = 0.01) -> bool:
    """True when the wrist centre w = p - (TCP_OFFSET + 0.09) z_tool lies in the shell
    |L1 - L2| + margin <= |w - s| <= L1 + L2 - margin around the shoulder s."""
    w = np.asarray(tcp_position, dtype=float) - (TCP_OFFSET + WRIST_TO_FLANGE) * np.asarray(tool_z, dtype=float)
    r = float(np.linalg.norm(w - np.asarray(SHOULDER)))
    return abs(UPPER_ARM - FOREARM) + margin <= r <= UPPER_ARM + FOREARM - margin


def rotation_error(R_a: np.ndarray, R_b: np.ndarray) -> float:
    """Angle (rad) of the relative rotation R_a^T R_b: acos((tr - 1) / 2)."""
    c = (np.trace(np.asarray(R_a).T @ np.asarray(R_b)) - 1.0) / 2.0
    return float(math.acos(max(-1.0, min(1.0, c))))


def top_down_rotation(yaw: float) -> np.ndarray:
    """Tool rotation pointing straight down with the tool x axis at heading ``yaw``:
    columns x = (cos yaw, sin yaw, 0), y = z cross x = (sin yaw, -cos yaw, 0), z = (0, 0, -1).
    The jaws close along the tool y axis."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]])


def look_rotation_mujoco(forward, right) -> np.ndarray:
    """Rotation of a MuJoCo camera frame (x right, y up, looking along -z) whose optical
    axis is ``forward`` and image-right is ``right`` (orthogonalised against forward)."""
    f = np.asarray(forward, dtype=float)
    f /= np.linalg.norm(f)
    r = np.asarray(right, dtype=float)
    r = r - f * float(r @ f)
    r /= np.linalg.norm(r)
    z = -f
    y = np.cross(z, r)
    return np.column_stack([r, y, z])


@dataclass(frozen=True)
class IKResult:
    """Outcome of one IK solve: arm joint angles, success, residual position (m) and
    rotation (rad) errors, and iterations used."""

    q: np.ndarray
    ok: bool
    position_error: float
    rotation_error: float
    iterations: int


class ArmIK:
    """mink differential IK on the arm (see module docstring).

    Parameters (keyword-only, documented defaults): ``solver`` the QP solver (``daqp``),
    ``dt`` the integration step of each iteration (0.05), ``damping`` the Levenberg-
    Marquardt damping of the QP (1e-4), ``posture_cost`` the weight of the posture task
    toward ``HOME_QPOS`` (1e-3), ``orientation_cost`` relative to position cost 1 (0.5).
    """

    def __init__(self, *, solver: str = "daqp", dt: float = 0.05, damping: float = 1e-4,
                 posture_cost: float = 1e-3, orientation_cost: float = 0.5):
        if dt <= 0:
            raise ConfigError("dt", f"must be > 0, got {dt!r}")
        if damping < 0 or posture_cost < 0 or orientation_cost <= 0:
            raise ConfigError("ik", "damping and posture_cost must be >= 0, orientation_cost > 0")
        self.model = robot_model()
        self.solver, self.dt, self.damping = solver, float(dt), float(damping)
        self.configuration = mink.Configuration(self.model)
        jid = [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, n) for n in ARM_JOINTS]
        self._qadr = np.array([self.model.jnt_qposadr[j] for j in jid])
        self._orientation_cost = float(orientation_cost)
        self._tasks: dict[str, mink.FrameTask] = {}
        self.posture = mink.PostureTask(self.model, cost=posture_cost)
        q_home = self.configuration.q.copy()
        q_home[self._qadr] = HOME_QPOS
        self.posture.set_target(q_home)
        self.limits = [mink.ConfigurationLimit(self.model)]
        self._lo = self.model.jnt_range[jid, 0]
        self._hi = self.model.jnt_range[jid, 1]

    def _task(self, site: str) -> mink.FrameTask:
        if site not in self._tasks:
            if mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, site) < 0:
                raise ConfigError("site", f"no site {site!r} on the robot")
            self._tasks[site] = mink.FrameTask(site, "site", position_cost=1.0,
                                               orientation_cost=self._orientation_cost, lm_damping=1e-3)
        return self._tasks[site]

    def _set_q(self, q_arm) -> None:
        q = self.configuration.q.copy()
        q[self._qadr] = np.clip(np.asarray(q_arm, dtype=float), self._lo, self._hi)
        self.configuration.update(q)

    def forward(self, q_arm, site: str = TCP_SITE) -> tuple[np.ndarray, np.ndarray]:
        """(position, rotation) of ``site`` at arm joint angles ``q_arm``."""
        self._task(site)
        self._set_q(q_arm)
        T = self.configuration.get_transform_frame_to_world(site, "site")
        return T.translation().copy(), T.rotation().as_matrix().copy()

    def solve(self, position, rotation, q_start, *, site: str = TCP_SITE, max_iters: int = 300,
              pos_tol: float = 1e-3, rot_tol: float = 1e-2, min_iters: int = 1) -> IKResult:
        """Iterate differential IK from ``q_start`` toward the pose (``position``,
        ``rotation``) of ``site`` until the errors are below ``pos_tol`` (m) and ``rot_tol``
        (rad) or ``max_iters`` is reached. ``ok`` says whether the tolerances were met."""
        task = self._task(site)
        target = mink.SE3.from_rotation_and_translation(mink.SO3.from_matrix(np.asarray(rotation, dtype=float)),
                                                        np.asarray(position, dtype=float))
        task.set_target(target)
        self._set_q(q_start)
        p_err = r_err = float("inf")
        it = 0
        for it in range(1, max_iters + 1):
            v = mink.solve_ik(self.configuration, [task, self.posture], self.dt, self.solver,
                              damping=self.damping, limits=self.limits)
            self.configuration.integrate_inplace(v, self.dt)
            T = self.configuration.get_transform_frame_to_world(site, "site")
            p_err = float(np.linalg.norm(T.translation() - target.translation()))
            r_err = rotation_error(T.rotation().as_matrix(), np.asarray(rotation))
            if it >= min_iters and p_err < pos_tol and r_err < rot_tol:
                break
        q = self.configuration.q[self._qadr].copy()
        return IKResult(q=q, ok=bool(p_err < pos_tol and r_err < rot_tol), position_error=p_err,
                        rotation_error=r_err, iterations=it)

"""The MuJoCo environment: a :class:`refguard.sim.world.World` observed through
:class:`refguard.sim.perception.Perception` (rendered RGB-D from the external and wrist
cameras, segmented, fused) and moved by :class:`refguard.sim.executor.Executor`
(mink IK, physics; nothing is welded).

Execution is by pose, as on a real robot: a :class:`~refguard.runtime.planner.PickPlan`
sends the gripper to the planned grasp pose and closes it there; whatever physics leaves
between the pads is what was picked (``acted_on`` is read back from the world). A
:class:`~refguard.runtime.planner.PlacePlan` releases the held object at the goal: into
the receptacle or onto the support under the goal point, else on the table. After each
motion the arm returns home, so the wrist camera's next view is the home view.

Needs the ``sim`` extra (mujoco, mink, pillow) and an offscreen GL backend
(``MUJOCO_GL=egl`` or ``osmesa``).
"""

from __future__ import annotations

import logging
import math
from dataclasses import replace
from typing import TYPE_CHECKING, Sequence

import numpy as np

from ..errors import ConfigError
from ..scene import Scene
from .env import EnvBase, Viewpoint, arc_viewpoints
from .motion import Outcome, PickPlan, PlacePlan, point_box_distance
from .perturb import Insert, Move, Perturbation, Swap

if TYPE_CHECKING:  # the sim modules are imported lazily (they need the sim extra)
    from ..sim.ik import ArmIK
    from ..sim.perception import Observation

log = logging.getLogger(__name__)


#: How far a perceived box edge lies from the true one in this environment (m), what the
#: planner's gripper and object margins grow with. Measured on the sim perception (rendered
#: RGB-D, segmentation, box fit) over 6 stress S1 layouts, 26 detections: box centres off by
#: 4.7 mm on average (median 2.6, p90 10.3, max 13.4 mm), and boxes fitted 3-8 mm per side
#: too small (eroded masks); edge error ~8 mm.
SIM_POSITION_SIGMA = 0.008


#: The sim executor's failure reasons (``refguard.sim.executor.REASONS``) that are named
#: differently in :class:`~refguard.runtime.motion.FailureCode`; every other reason is a code as is.
EXECUTOR_REASON_CODES = {"missed": "nothing-grasped"}


def failure_code(reason: str | None) -> str:
    """The :class:`~refguard.runtime.motion.FailureCode` value of a sim executor failure reason."""
    return EXECUTOR_REASON_CODES.get(reason or "", reason or "failed")


def world_gripper_check(world, *, margin: float = 1e-4, z_margin: float = 0.001):
    """The executor's pre-motion check on ``world``: the planner's gripper model and
    clearance test (:mod:`refguard.runtime.gripper`) on the world's true objects, margin
    0.1 mm (the clearance is 0 for touching and overlapping boxes alike, so touching fails):
    a plan the planner accepted on what it saw is refused (``blocked``) only if the open
    gripper would really touch a neighbour. The obstacles are the planner's for the same
    motion: every object but the ones acted on (``exclude``: the pick target, the held
    object) and what those rest on (a plate under the target: the fingertips stay above its
    top by the grasp height rule, :func:`refguard.runtime.planner.supports`). Returns
    ``check(tcp, tool_yaw, opening, exclude) -> (clear, what it would hit)``
    (:data:`refguard.sim.executor.GripperCheck`)."""
    from . import gripper as gm
    from .planner import supports

    def check(tcp, tool_yaw: float, opening: float, exclude: tuple) -> tuple[bool, str]:
        gt = world.ground_truth_scene(cameras=())
        nodes = [o for o in gt.objects if o.id not in exclude]
        acted = [o for o in gt.objects if o.id in exclude]
        sup = set().union(*(supports(o, nodes) for o in acted)) if acted else set()
        nodes = [o for o in nodes if o.id not in sup]
        if not nodes:
            return True, ""
        boxes, names = gm.obstacle_boxes(nodes)
        model = gm.gripper_model()
        c = gm.gripper_clearance(model, np.asarray(tcp, dtype=float), float(tool_yaw), float(opening), boxes,
                                 margin=margin, z_margin=z_margin)
        if bool(c.free[0]):
            return True, ""
        return False, f"put the {c.what(0, model, names)}"

    return check


def grasp_candidate(plan: PickPlan, object_id: str):
    """The executor's :class:`~refguard.sim.executor.GraspCandidate` for a planned grasp,
    executed as is (TCP position with its height, tool yaw, jaw opening); None when the
    plan's grasp lacks the tool yaw or the opening (a grasp made without the gripper model:
    the executor chooses neither)."""
    from ..sim.executor import GraspCandidate
    g = plan.grasp
    if g.tool_yaw is None or g.opening is None:
        return None
    return GraspCandidate(object_id, (float(g.position[0]), float(g.position[1]), float(g.position[2])),
                          float(g.tool_yaw), float(g.width), float(g.opening), True, True, exact_yaw=True)


def release_pose(plan: PlacePlan, *, position_sigma: float = 0.0):
    """The executor's :class:`~refguard.sim.executor.ReleasePose` for a planned release
    (TCP, tool yaw, opening, waypoints), with the held object's width across the jaws as
    the plan saw it plus ``2 position_sigma`` (perceived boxes run up to that small per
    side); None when the plan has no tool pose."""
    from ..sim.executor import ReleasePose
    if plan.tcp is None or plan.tool_yaw is None:
        return None
    psi = float(plan.tool_yaw)
    size = plan.held.size if plan.held is not None and plan.held.size is not None else plan.object_size
    phi = psi - math.pi / 2 - float(plan.yaw)  # the closing direction in the object's frame
    width = abs(float(size[0]) * math.cos(phi)) + abs(float(size[1]) * math.sin(phi)) + 2 * position_sigma
    return ReleasePose((float(plan.tcp[0]), float(plan.tcp[1]), float(plan.tcp[2])), psi,
                       None if plan.opening is None else float(plan.opening),
                       tuple(tuple(float(v) for v in p) for p in plan.path), object_width=width)


class SimKinematics:
    """Reachability of a top-down TCP pose on the simulated UF850: the wrist-centre shell
    test (:func:`refguard.sim.ik.within_reach`) first, then an inverse-kinematics solve
    from the home posture (:class:`refguard.sim.ik.ArmIK`, ``max_iters`` iterations, 1 mm
    and 0.01 rad tolerance). Answers are cached per 5 mm / 0.05 rad cell. ``ik=False``
    keeps only the shell test."""

    def __init__(self, *, ik: bool = True, max_iters: int = 150):
        self.ik = ik
        self.max_iters = max_iters
        self._solver: ArmIK | None = None
        self._cache: dict[tuple[int, int, int, int], bool] = {}
        self.solves = 0

    def reachable(self, position, yaw: float = 0.0) -> bool:
        """A top-down TCP pose with the jaws closing along heading ``yaw``, with either of the
        two tool yaws yaw +- pi/2 (the gripper is symmetric)."""
        return self._reachable(position, float(yaw) + math.pi / 2, flip=True)

    def reachable_tool(self, position, tool_yaw: float) -> bool:
        """A top-down TCP pose with exactly this tool yaw (heading of the tool x axis; no
        flip by pi)."""
        return self._reachable(position, float(tool_yaw), flip=False)

    def _reachable(self, position, tool_yaw: float, *, flip: bool) -> bool:
        from ..sim.ik import top_down_rotation, within_reach
        p = np.asarray(position, dtype=float)
        R = top_down_rotation(tool_yaw)
        if not within_reach(p, R[:, 2]):
            return False
        if not self.ik:
            return True
        if flip:
            return self._solve(p, tool_yaw) or self._solve(p, tool_yaw + math.pi)
        return self._solve(p, tool_yaw)

    def _solve(self, p: np.ndarray, tool_yaw: float) -> bool:
        """One cached IK solve from home for the exact tool yaw (cells of 5 mm / 0.05 rad)."""
        from ..sim.ik import top_down_rotation
        key = (int(round(p[0] / 0.005)), int(round(p[1] / 0.005)), int(round(p[2] / 0.005)),
               int(round((tool_yaw % (2 * math.pi)) / 0.05)))
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        if self._solver is None:
            from ..sim.ik import ArmIK
            self._solver = ArmIK()
        from ..sim.world import HOME_QPOS
        self.solves += 1
        ok = bool(self._solver.solve(p, top_down_rotation(tool_yaw), HOME_QPOS, max_iters=self.max_iters).ok)
        self._cache[key] = ok
        return ok


def _catalog_name(label: str) -> str:
    """Catalogue category for a detector label (``pepper`` -> ``bell_pepper``)."""
    from ..sim import catalog
    if label in catalog.CATEGORIES:
        return label
    for name, c in catalog.CATEGORIES.items():
        if c.label == label:
            return name
    raise ConfigError("insert.node.category", f"no catalogue category is labelled {label!r}")


class SimEnv(EnvBase):
    """:class:`~refguard.runtime.env.Env` over the MuJoCo world (module docstring).

    ``noise``: the detector noise (:class:`refguard.sim.detector.NoiseConfig`, default
    the perception's default). ``viewpoints``: wrist poses offered for reobservation
    (default :func:`~refguard.runtime.env.arc_viewpoints`). ``keep_views``: keep the last
    observation's camera images (for renders). ``on_frame`` / ``record_every``: the
    executor's animation callback (every ``record_every`` physics steps).
    """

    def __init__(self, world, *, seed: int = 0, noise=None, viewpoints: Sequence[Viewpoint] | None = None,
                 executor_config=None, keep_views: bool = True, on_frame=None, record_every: int = 0):
        from ..sim.executor import Executor
        from ..sim.perception import Perception
        from ..sim.world import World
        if not isinstance(world, World):
            raise ConfigError("world", f"expected a refguard.sim.world.World, got {type(world).__name__}")
        self.world = world
        self.seed = seed
        self.executor = Executor(world, config=executor_config, on_frame=on_frame, record_every=record_every,
                                 gripper_check=world_gripper_check(world))
        self.perception = Perception(world.model, seed=seed, noise=noise)
        self.kinematics = SimKinematics()
        self._home = self._current_viewpoint("home")
        super().__init__(tuple(viewpoints) if viewpoints is not None else arc_viewpoints(), current=self._home)
        self.keep_views = keep_views
        self.last_observation: Observation | None = None
        #: the measured hold of the object in the gripper (set after a pick, None when empty)
        self.held_grasp = None
        #: the planner's margins grow with this (see :data:`SIM_POSITION_SIGMA`)
        self.position_sigma: float = SIM_POSITION_SIGMA

    # ------------------------------------------------------------------ helpers
    def _current_viewpoint(self, name: str) -> Viewpoint:
        """The wrist camera's current pose as a viewpoint (target: where the optical axis
        meets the table, or 0.5 m ahead)."""
        T = self.world.camera_extrinsics("wrist")
        eye = T[:3, 3]
        z = T[:3, 2]
        t = -eye[2] / z[2] if z[2] < -1e-3 else 0.5
        target = eye + min(max(t, 0.1), 1.5) * z
        return Viewpoint(name, (float(eye[0]), float(eye[1]), float(eye[2])),
                         (float(target[0]), float(target[1]), float(target[2])))

    def _go_home(self) -> None:
        res = self.executor.home()
        if not res.ok:
            # an operator reset: the arm is put back at home (the episode record keeps the failure)
            from ..sim.world import HOME_QPOS
            log.warning("home move failed (%s); resetting the arm to home", res.detail)
            self.world.set_arm_qpos(HOME_QPOS)
        self._vp = self._home

    # ------------------------------------------------------------------ Env protocol
    def ground_truth(self) -> Scene:
        """The true scene from physics, with ``extra["contacts"]``: every pair of touching
        objects as sorted ``(a, b)`` id pairs (``"table"`` for the table top; the robot left
        out) -- what the judge's "in" / "on" read (a tipped object in a bowl touches it)."""
        gt = self.world.ground_truth_scene()
        return replace(gt, extra={**dict(gt.extra or {}), "contacts": self.contacts()})

    def contacts(self) -> tuple[tuple[str, str], ...]:
        """Touching pairs of objects (and ``"table"``) now, each sorted, in sorted order."""
        w = self.world
        pairs: set[tuple[str, str]] = set()
        for oid in w.object_ids:
            for other in w.objects_touching(oid):
                if other != "robot":
                    a, b = sorted((oid, other))
                    pairs.add((a, b))
        return tuple(sorted(pairs))

    def observe(self, viewpoint: Viewpoint | None = None) -> Scene:
        if viewpoint is not None and viewpoint.name != self._vp.name:
            d = np.array(viewpoint.eye) - np.array(viewpoint.target)
            dist = float(np.linalg.norm(d))
            elev = math.asin(max(-1.0, min(1.0, d[2] / max(dist, 1e-9))))
            azim = math.atan2(d[1], d[0])
            try:
                res = self.executor.move_wrist_camera_to(viewpoint.target, distance=min(max(dist, 0.1), 1.0),
                                                         elevation=min(max(elev, math.radians(10)), math.radians(90)),
                                                         azimuth=azim)
            except Exception as e:  # bad viewpoint parameters: stay where we are
                res = None
                log.warning("wrist camera move to %s refused: %s", viewpoint.name, e)
            if res is not None and res.ok:
                self._vp = viewpoint
            else:
                log.warning("wrist camera could not reach %s: %s", viewpoint.name, res.detail if res else "")
                self._vp = self._current_viewpoint(f"{viewpoint.name}?")
        self.observations += 1
        w = self.world
        obs = self.perception.observe(w.data, w.object_specs, held=w.held_object())
        if self.keep_views:
            self.last_observation = obs
        return replace(obs.scene, extra={"viewpoint": self._vp.name})

    def _after_motion(self, out: Outcome) -> None:
        if out.moved:
            self.motions += 1
            self._go_home()

    # ------------------------------------------------------------------ perturbations
    def apply(self, perturbation: Perturbation) -> None:
        """Apply a :mod:`refguard.runtime.perturb` value to the simulated world."""
        from ..sim import catalog
        from ..sim import perturb as sp
        w = self.world
        if isinstance(perturbation, Swap):
            sp.swap_objects(w, perturbation.a, perturbation.b, seed=self.seed)
        elif isinstance(perturbation, Move):
            w.set_object_pose(perturbation.object, perturbation.xy, perturbation.yaw)
            w.settle(100)
        elif isinstance(perturbation, Insert):
            n = perturbation.node
            spec = catalog.make_spec(_catalog_name(n.category), n.id, n.position[:2], yaw=n.yaw, color=n.attr("color"))
            w.add_object(spec)
            w.settle(100)
        else:
            raise ConfigError("perturbation", f"unsupported perturbation {type(perturbation).__name__}")

    def perturb(self, kind: str, *, target: str, anchor: str | None = None, other: str | None = None,
                seed: int | None = None):
        """Apply a seeded sim perturbation by name (:func:`refguard.sim.perturb.perturb`)."""
        from ..sim import perturb as sp
        return sp.perturb(self.world, kind, target=target, anchor=anchor, other=other,
                          seed=self.seed if seed is None else seed)

    # ------------------------------------------------------------------ images
    def camera_image(self, camera: str = "external") -> np.ndarray | None:
        """The last observation's image from ``camera`` (None before any observation)."""
        if self.last_observation is None:
            return None
        try:
            return self.last_observation.view(camera).rgb
        except KeyError:
            return None

    def render(self, camera: str = "external") -> np.ndarray:
        """A fresh noise-free colour render of ``camera``."""
        from ..sim.perception import renderer_for
        r = renderer_for(self.world.model)
        rgb = r.render(self.world.data, camera, depth=False, segmentation=False).rgb
        assert rgb is not None  # rendered with rgb=True (the default)
        return rgb

    # ------------------------------------------------------------------ motions
    def _object_under(self, xy, *, exclude: tuple[str, ...] = (), tol: float = 0.0):
        """Ground-truth objects whose footprint contains ``xy`` (within ``tol``), top first."""
        gt = self.world.ground_truth_scene(cameras=())
        hits = []
        for o in gt.objects:
            if o.id in exclude or o.id == gt.held:
                continue
            d = point_box_distance(np.asarray(xy, dtype=float), np.array([o.position[:2]]),
                                   np.array([o.size[:2]]) / 2, np.array([o.yaw]))[0]
            if d <= tol:
                hits.append((d, -o.top, o))
        hits.sort(key=lambda t: (t[1], t[0]))
        return [h[2] for h in hits]

    def _pick(self, plan: PickPlan) -> Outcome:
        """Execute the plan's grasp as is: TCP position (with its height), tool yaw, jaw
        opening and waypoints (:class:`~refguard.runtime.motion.Grasp`, :func:`grasp_candidate`);
        a grasp without a tool yaw or an opening is refused (``infeasible``, nothing moves:
        the executor chooses no grasp of its own). The object the executor is told about
        (for its contact bookkeeping) is the true object under the grasp point; what was
        picked is whatever physics leaves between the pads."""
        w = self.world
        self.held_grasp = None
        if w.held_object() is not None:
            return Outcome(False, "already-holding", f"the gripper holds {w.held_object()}", moved=False)
        g = plan.grasp
        x, y = g.position[0], g.position[1]
        under = self._object_under((x, y), tol=0.01)
        if under:
            oid = under[0].id
        else:
            gt = w.ground_truth_scene(cameras=())
            cands = [o for o in gt.objects if o.id != gt.held]
            if not cands:
                return Outcome(False, "nothing-grasped", "the table is empty", moved=False)
            oid = min(cands, key=lambda o: math.hypot(o.position[0] - x, o.position[1] - y)).id
        grasp = grasp_candidate(plan, oid)
        if grasp is None:
            return Outcome(False, "infeasible", "the plan's grasp has no tool yaw / jaw opening (plan.grasp.tool_yaw, "
                           "plan.grasp.opening): the sim executes planned grasps only", moved=False)
        res = self.executor.pick(oid, grasp=grasp, path=tuple(g.path) or None)
        held = w.held_object()
        moved = res.reason not in ("unreachable", "infeasible", "blocked")
        checks = tuple(res.checks)
        if held is not None:
            hold = self._held_grasp(held, res.hold, plan.object_size)
            self.held_grasp = hold
            return self._outcome(True, "ok", res.detail if res.ok else f"holding {held}", acted_on=held,
                                 gripper_position=tuple(float(v) for v in w.tcp_pose()[0]), checks=checks, held=hold)
        return self._outcome(False, failure_code(res.reason), res.detail, moved=moved, acted_on=None, checks=checks)

    def _held_grasp(self, held: str, measured, size=None):
        """The measured hold (:class:`~refguard.runtime.motion.HeldGrasp`) of the held object,
        with ``size`` the object's box as perceived when the pick was planned (a view of the
        object in the hand is partial)."""
        from .motion import HeldGrasp
        m = measured if measured is not None else self.executor.measure_hold(held)
        sz = None if size is None else (float(size[0]), float(size[1]), float(size[2]))
        return HeldGrasp((m[0], m[1], m[2]), m[3], m[4], m[5], measured=True, size=sz)

    @staticmethod
    def _outcome(ok: bool, reason: str, detail: str, **kw) -> Outcome:
        """An Outcome, leaving out the fields this motion module does not have yet."""
        import dataclasses
        names = {f.name for f in dataclasses.fields(Outcome)}
        return Outcome(ok, reason, detail, **{k: v for k, v in kw.items() if k in names})

    def _place(self, plan: PlacePlan) -> Outcome:
        """Execute the plan's release as is: the TCP pose, tool yaw, jaw opening and waypoints
        (:class:`~refguard.runtime.motion.PlacePlan`, :func:`release_pose`); a plan without a
        tool pose is refused (``infeasible``, nothing moves). ``in`` / ``on`` use the
        receptacle / support under the goal point for the executor's own bookkeeping (which
        object the pads may enter, its own placement report); the judge decides success on
        the settled ground truth."""
        from ..sim.types import TABLE_TOP_Z
        w = self.world
        held = w.held_object()
        if held is None:
            self.held_grasp = None
            return Outcome(False, "not-holding", "the gripper is empty", moved=False)
        x, y, zc = plan.position
        bottom = float(zc) - float(plan.object_size[2]) / 2
        release = release_pose(plan, position_sigma=self.position_sigma)
        if release is None:
            return Outcome(False, "infeasible", "the plan has no release pose (plan.tcp, plan.tool_yaw): the sim "
                           "executes planned releases only", moved=False, acted_on=held)
        under = self._object_under((x, y), exclude=(held,))
        if plan.relation == "in" and under and under[0].receptacle:
            res = self.executor.place_in(under[0].id, at=(x, y), release=release)
        elif plan.relation in ("in", "on") and under:
            res = self.executor.place_on(under[0].id, at=(x, y), release=release)
        else:
            res = self.executor.place_at((x, y, max(bottom, TABLE_TOP_Z)), release=release)
        moved = res.reason not in ("unreachable", "infeasible", "blocked")
        if w.held_object() is None:
            self.held_grasp = None
        pos, _ = w.object_pose(held)
        below = self._object_under(pos[:2], exclude=(held,))
        dest = None
        for o in below:
            z_lo, _ = w.object_z_range(held)
            if z_lo >= o.bottom - 0.01:
                dest = o.id
                break
        ok = bool(res.ok)  # the executor's own verdict; success is judged on the ground truth elsewhere
        return self._outcome(ok, "ok" if ok else failure_code(res.reason), res.detail, moved=moved,
                             acted_on=held, destination=dest,
                             gripper_position=tuple(float(v) for v in w.tcp_pose()[0]), checks=tuple(res.checks))

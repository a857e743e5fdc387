"""A pure-Python environment: a true :class:`Scene` as the world, a seeded perception-noise
model on top, and symbolic execution. Fast (well under a millisecond per step); used by the
evaluation's ``--fast`` mode and by most runtime tests.

Perception (per observation, per camera c in {external, wrist}; the noise is the one
:class:`refguard.sim.detector.NoiseConfig`, default :meth:`~refguard.sim.detector.NoiseConfig.scene`):

- occlusion and truncation: nu_c(o) from :func:`refguard.runtime.visibility.visibility`
  on the true boxes, multiplied by the object's own ``visibility`` field (an extra,
  scenario-set factor; 1 by default);
- an object is detected by camera c when nu_c(o) >= ``min_visibility`` and a uniform
  draw exceeds ``miss_probability``;
- detector score ``c_o = clip(conf_o * min(1, nu / full_score_visibility) + N(0, s_c))``
  with conf_o the true ``confidence`` field (intrinsic detectability), times
  ``confidence_drop`` with probability ``drop_probability``; ``s_c`` = ``score_sigma``;
- position ``x + N(0, position_sigma)`` per horizontal axis (``height_sigma`` in z),
  extents ``size * (1 + N(0, size_sigma))``, yaw ``+ N(0, yaw_sigma)``;
- views are fused per object: visibility and score are the best view's, the position is
  the visibility-weighted mean of the views' estimates;
- the colour is dropped with ``color_dropout``; the label becomes a look-alike from the
  one confusion table with ``confusion_probability`` (score times ``confusion_score_factor``).

The held object is in the gripper, not on the table, and is not reported. Object ids are
the true ids (``ids="true"``) or fresh per-observation labels (``ids="local"``: the agent
must then track through its memory alone).

Execution is by pose, not by id: a pick closes the gripper at the grasp position and lifts
whatever object's footprint is under it (nothing -> ``nothing-grasped``); a place releases
the held object at the goal and it comes to rest inside a receptacle or on the object
under it, or on the table. So a plan made on a stale observation acts on whatever is at
the stale pose now.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np

from ..errors import ConfigError
from ..scene import ObjectNode, Scene
from ..sim.detector import NoiseConfig
from .env import WRIST_INTRINSICS, EnvBase, Kinematics, Viewpoint, WorkspaceKinematics, arc_viewpoints
from .motion import Outcome, PickPlan, PlacePlan, box_width_along, point_box_distance
from .perturb import Perturbation
from .planner import PlannerConfig
from .visibility import visibility

log = logging.getLogger(__name__)

LIFT_HEIGHT = 0.25


@dataclass(frozen=True)
class ExecutionNoise:
    """Low-level failures of symbolic execution: a grasp slips with ``slip_probability``;
    a released object lands ``place_sigma`` (m, per axis) away from the goal."""

    slip_probability: float = 0.0
    place_sigma: float = 0.0


class SceneEnv(EnvBase):
    """World = a true :class:`Scene`; see the module docstring.

    ``world`` must contain an ``external`` camera (or any camera: all of the world's
    cameras are used as fixed cameras); the wrist camera starts at ``viewpoints[0]``.
    """

    def __init__(self, world: Scene, *, seed: int = 0, noise: NoiseConfig | None = None,
                 execution: ExecutionNoise = ExecutionNoise(), viewpoints: Sequence[Viewpoint] | None = None,
                 kinematics: Kinematics = WorkspaceKinematics(), ids: str = "true",
                 planner: PlannerConfig = PlannerConfig()):
        if ids not in ("true", "local"):
            raise ConfigError("ids", f"must be 'true' or 'local', got {ids!r}")
        self._world = world
        self._rng = np.random.default_rng(seed)
        self.seed = seed
        self.noise = NoiseConfig.scene() if noise is None else noise
        if not isinstance(self.noise, NoiseConfig):
            raise ConfigError("noise", f"expected a NoiseConfig, got {type(noise).__name__}")
        self.execution = execution
        super().__init__(tuple(viewpoints) if viewpoints is not None else arc_viewpoints())
        self.kinematics = kinematics
        self.ids = ids
        self.planner = planner
        self.last_local_ids: dict[str, str] = {}
        self.position_sigma = float(self.noise.position_sigma)  # the planner's noise margins
        self.held_grasp = None

    # ------------------------------------------------------------------ Env protocol
    def ground_truth(self) -> Scene:
        return self._world

    def observe(self, viewpoint: Viewpoint | None = None) -> Scene:
        if viewpoint is not None:
            self._vp = viewpoint
        self.observations += 1
        world = self._world
        table = [o for o in world.objects if o.id != world.held]
        wrist = self._vp.camera("wrist", WRIST_INTRINSICS)
        cams = list(world.cameras) + [wrist]
        nz = self.noise
        rng = self._rng
        vis = np.stack([visibility(table, c.world_from_camera, c.intrinsics) for c in cams], axis=0) \
            if table else np.zeros((len(cams), 0))
        factor = np.array([o.visibility for o in table])
        vis = vis * factor[None, :]
        out: list[ObjectNode] = []
        for k, o in enumerate(table):
            est, wts, confs, vs = [], [], [], []
            for c in range(len(cams)):
                v = float(vis[c, k])
                if v < nz.min_visibility or rng.random() < nz.miss_probability:
                    continue
                conf = o.confidence * min(1.0, v / nz.full_score_visibility) + rng.normal(0, nz.score_sigma)
                if rng.random() < nz.drop_probability:
                    conf *= nz.confidence_drop
                p = np.array(o.position) + rng.normal(0, 1, 3) * np.array(
                    [nz.position_sigma, nz.position_sigma, nz.height_sigma])
                est.append(p)
                wts.append(v)
                confs.append(float(np.clip(conf, 0.0, 1.0)))
                vs.append(float(np.clip(v + rng.normal(0, nz.visibility_sigma), 0.0, 1.0)))
            if not est:
                continue
            w = np.array(wts)
            pos = (np.array(est) * w[:, None]).sum(axis=0) / w.sum()
            sx, sy, sz = (float(max(1e-3, s * (1 + rng.normal(0, nz.size_sigma)))) for s in o.size)
            size = (sx, sy, sz)
            attrs = o.attributes
            if nz.color_dropout and rng.random() < nz.color_dropout:
                attrs = tuple((a, v) for a, v in attrs if a != "color")
            label, score = o.category, max(confs)
            alikes = nz.look_alikes(label) if nz.confusion_probability else ()
            if alikes and rng.random() < nz.confusion_probability:
                label = alikes[int(rng.integers(len(alikes)))]
                score *= nz.confusion_score_factor
            out.append(replace(o, category=label, position=(float(pos[0]), float(pos[1]), float(pos[2])), size=size,
                               yaw=float(o.yaw + rng.normal(0, nz.yaw_sigma)), attributes=attrs,
                               confidence=score, visibility=max(vs), memory=False))
        if self.ids == "local":
            perm = rng.permutation(len(out))
            names = {}
            relabelled = []
            for rank, k in enumerate(perm):
                o = out[k]
                new = f"det{rank}"
                names[new] = o.id
                relabelled.append(replace(o, id=new))
            out = relabelled
            self.last_local_ids = names
        return Scene(objects=tuple(out), cameras=tuple(cams), user=world.user, held=None,
                     extra={"viewpoint": self._vp.name})

    # ------------------------------------------------------------------ perturbations
    def apply(self, perturbation: Perturbation) -> None:
        """Apply an S5 perturbation to the world (between grounding and execution)."""
        self._world = perturbation.apply(self._world)
        log.info("perturbation applied: %s", perturbation.to_json())

    def set_world(self, world: Scene) -> None:
        self._world = world

    # ------------------------------------------------------------------ execution
    def _gripper_at(self, xy, z) -> tuple[float, float, float]:
        return (float(xy[0]), float(xy[1]), float(z))

    def _reach(self, points, psi: float) -> bool:
        from .planner import _reach
        return all(_reach(self.kinematics, p, psi) for p in points)

    def _pick(self, plan: PickPlan) -> Outcome:
        """Descend with the jaws open at the planned tool pose; the open gripper must not
        touch any true object (the one gripper model, margin 0), then whatever the pads'
        band covers is grasped, centred between the pads and lifted."""
        from .gripper import gripper_clearance, gripper_model, obstacle_boxes, tool_yaw_of
        from .planner import chord, hold_after
        w = self._world
        g = plan.grasp
        if w.held is not None:
            return Outcome(False, "already-holding", f"the gripper holds {w.held}", moved=False)
        model = gripper_model()
        psi = g.tool_yaw if g.tool_yaw is not None else tool_yaw_of(g.yaw, g.position)
        opening = g.opening if g.opening is not None else min(g.width + 0.03, model.max_opening)
        if not self._reach(g.path or (g.position,), psi):
            return Outcome(False, "unreachable", f"grasp at {tuple(round(v, 3) for v in g.position)}", moved=False)
        self.motions += 1
        table = [o for o in w.objects if o.id != w.held]
        p = np.array(g.position[:2])
        obst, names = obstacle_boxes(table, wall=self.planner.receptacle_wall, floor=self.planner.receptacle_floor)
        cl = gripper_clearance(model, g.position, psi, opening, obst, margin=0.0, z_margin=0.0, table_z=0.0)
        if not cl.free[0]:
            hit = int(cl.obstacle[0])
            return Outcome(False, "collision", f"{model.parts[int(cl.part[0])].name} hits "
                           + ("the table" if hit < 0 else names[hit]), acted_on=None)
        phi = psi - math.pi / 2
        z_lo, z_hi = g.position[2] - model.tip_below_tcp, g.position[2] + model.palm_above_tcp
        between = []
        for o in table:
            if o.top <= z_lo or o.bottom >= z_hi:
                continue
            ch = chord(o, g.position, phi, model.pad_half_width)
            if ch is not None and ch[1] > -opening / 2 and ch[0] < opening / 2:
                between.append((ch[1] - ch[0], o))
        if not between:
            return Outcome(False, "nothing-grasped", "the gripper closed on nothing",
                           gripper_position=self._gripper_at(p, LIFT_HEIGHT))
        o = max(between, key=lambda t: (t[0], t[1].top))[1]
        if not o.graspable:
            return Outcome(False, "grasp-failed", f"{o.id} cannot be grasped", acted_on=o.id)
        if self._rng.random() < self.execution.slip_probability:
            return Outcome(False, "slipped", f"{o.id} slipped out of the gripper", acted_on=o.id)
        hold = hold_after(g, o, model=model, size=plan.object_size)
        lifted_tcp = (g.position[0], g.position[1], g.position[2] + (LIFT_HEIGHT - o.position[2]))
        centre, _ = hold.object_pose(lifted_tcp, psi)
        lifted = replace(o, position=centre)
        self._world = replace(w, objects=tuple(lifted if x.id == o.id else x for x in w.objects), held=o.id)
        self.held_grasp = hold
        return Outcome(True, "ok", f"grasped {o.id}", acted_on=o.id, held=hold,
                       gripper_position=self._gripper_at(o.position[:2], LIFT_HEIGHT))

    def _place(self, plan: PlacePlan) -> Outcome:
        """Release the held object: with a planned tool pose (``tcp``, ``tool_yaw``) and a
        known hold, the object comes down where the hold puts it under that tool pose and the
        open gripper must not touch any true object there; else at ``position`` / ``yaw``.
        It comes to rest inside a receptacle or on the object under it, or on the table."""
        from .gripper import gripper_clearance, gripper_model, obstacle_boxes
        w = self._world
        if w.held is None:
            return Outcome(False, "not-holding", "the gripper is empty", moved=False)
        held = w.get(w.held)
        hold = self.held_grasp
        x, y, z = plan.position
        yaw = float(plan.yaw)
        table = [o for o in w.objects if o.id != held.id]
        if plan.tcp is not None and plan.tool_yaw is not None and hold is not None:
            if not self._reach(plan.path or (plan.tcp,), plan.tool_yaw):
                return Outcome(False, "unreachable", f"release at {tuple(round(v, 3) for v in plan.tcp)}", moved=False)
            self.motions += 1
            model = gripper_model()
            opening = plan.opening if plan.opening is not None else min(hold.opening + 0.01, model.max_opening)
            obst, names = obstacle_boxes(table, wall=self.planner.receptacle_wall, floor=self.planner.receptacle_floor)
            cl = gripper_clearance(model, plan.tcp, plan.tool_yaw, opening, obst, margin=0.0, z_margin=0.0, table_z=0.0)
            if not cl.free[0]:
                hit = int(cl.obstacle[0])
                return Outcome(False, "collision", f"{model.parts[int(cl.part[0])].name} hits "
                               + ("the table" if hit < 0 else names[hit]) + " at release", acted_on=held.id)
            (x, y, _), yaw = hold.object_pose(plan.tcp, plan.tool_yaw)
        else:
            if not self.kinematics.reachable((x, y, z + held.size[2] / 2), plan.yaw):
                return Outcome(False, "unreachable", f"place at {(round(x, 3), round(y, 3))}", moved=False)
            self.motions += 1
        if self.execution.place_sigma:
            x += float(self._rng.normal(0, self.execution.place_sigma))
            y += float(self._rng.normal(0, self.execution.place_sigma))
        p = np.array([x, y])
        support = None
        for o in sorted(table, key=lambda o: -o.top):
            d = point_box_distance(p, np.array([o.position[:2]]), np.array([o.size[:2]]) / 2, np.array([o.yaw]))[0]
            if d <= 0.0:
                support = o
                break
        if support is None:
            zc = held.size[2] / 2
        elif support.receptacle and support.size[2] > 0.03:
            zc = support.bottom + 0.01 + held.size[2] / 2
        else:
            zc = support.top + held.size[2] / 2
        placed = replace(held, position=(float(x), float(y), float(zc)), yaw=float(yaw))
        self._world = replace(w, objects=tuple(placed if o.id == held.id else o for o in w.objects), held=None)
        self.held_grasp = None
        return Outcome(True, "ok", f"released {held.id}" + (f" on/in {support.id}" if support else " on the table"),
                       acted_on=held.id, destination=support.id if support else None,
                       gripper_position=(float(x), float(y), float(zc + held.size[2] / 2)))

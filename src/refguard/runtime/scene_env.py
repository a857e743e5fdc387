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
            size = tuple(float(max(1e-3, s * (1 + rng.normal(0, nz.size_sigma)))) for s in o.size)
            attrs = o.attributes
            if nz.color_dropout and rng.random() < nz.color_dropout:
                attrs = tuple((a, v) for a, v in attrs if a != "color")
            label, score = o.category, max(confs)
            alikes = nz.look_alikes(label) if nz.confusion_probability else ()
            if alikes and rng.random() < nz.confusion_probability:
                label = alikes[int(rng.integers(len(alikes)))]
                score *= nz.confusion_score_factor
            out.append(replace(o, category=label, position=tuple(float(x) for x in pos), size=size,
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

    def _pick(self, plan: PickPlan) -> Outcome:
        w = self._world
        g = plan.grasp
        if w.held is not None:
            return Outcome(False, "already-holding", f"the gripper holds {w.held}", moved=False)
        if not self.kinematics.reachable(g.position, g.yaw):
            return Outcome(False, "unreachable", f"grasp at {tuple(round(v, 3) for v in g.position)}", moved=False)
        self.motions += 1
        table = [o for o in w.objects if o.id != w.held]
        p = np.array(g.position[:2])
        under = []
        for o in table:
            d = point_box_distance(p, np.array([o.position[:2]]), np.array([o.size[:2]]) / 2, np.array([o.yaw]))[0]
            if d <= 0.01 and o.top >= g.position[2] - 0.005 and o.bottom <= g.position[2] + 0.03:
                under.append(o)
        if not under:
            return Outcome(False, "nothing-grasped", "the gripper closed on nothing",
                           gripper_position=self._gripper_at(p, LIFT_HEIGHT))
        o = max(under, key=lambda x: x.top)
        cfg = self.planner
        width = box_width_along(o, g.yaw)
        if width + cfg.clearance > cfg.stroke:
            return Outcome(False, "too-wide", f"{o.id} is {width:.3f} m across the jaws", acted_on=o.id)
        if not o.graspable:
            return Outcome(False, "grasp-failed", f"{o.id} cannot be grasped", acted_on=o.id)
        # finger collision with neighbours (true boxes)
        u = np.array([math.cos(g.yaw), math.sin(g.yaw)])
        others = [x for x in table if x.id != o.id and x.top > g.position[2] - 0.002]
        if others:
            C = np.array([x.position[:2] for x in others])
            H = np.array([x.size[:2] for x in others]) / 2
            Y = np.array([x.yaw for x in others])
            for sgn in (-1.0, 1.0):
                pad = np.array(o.position[:2]) + sgn * (width / 2 + cfg.clearance / 2 + cfg.pad_radius) * u
                if (point_box_distance(pad, C, H, Y) - cfg.pad_radius).min() < 0.0:
                    return Outcome(False, "collision", f"a finger hits a neighbour of {o.id}", acted_on=None)
        if self._rng.random() < self.execution.slip_probability:
            return Outcome(False, "slipped", f"{o.id} slipped out of the gripper", acted_on=o.id)
        lifted = replace(o, position=(o.position[0], o.position[1], LIFT_HEIGHT))
        self._world = replace(w, objects=tuple(lifted if x.id == o.id else x for x in w.objects), held=o.id)
        return Outcome(True, "ok", f"grasped {o.id}", acted_on=o.id,
                       gripper_position=self._gripper_at(o.position[:2], LIFT_HEIGHT))

    def _place(self, plan: PlacePlan) -> Outcome:
        w = self._world
        if w.held is None:
            return Outcome(False, "not-holding", "the gripper is empty", moved=False)
        held = w.get(w.held)
        x, y, z = plan.position
        if not self.kinematics.reachable((x, y, z + held.size[2] / 2), plan.yaw):
            return Outcome(False, "unreachable", f"place at {(round(x, 3), round(y, 3))}", moved=False)
        self.motions += 1
        if self.execution.place_sigma:
            x += float(self._rng.normal(0, self.execution.place_sigma))
            y += float(self._rng.normal(0, self.execution.place_sigma))
        table = [o for o in w.objects if o.id != held.id]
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
        placed = replace(held, position=(float(x), float(y), float(zc)), yaw=float(plan.yaw))
        self._world = replace(w, objects=tuple(placed if o.id == held.id else o for o in w.objects), held=None)
        return Outcome(True, "ok", f"released {held.id}" + (f" on/in {support.id}" if support else " on the table"),
                       acted_on=held.id, destination=support.id if support else None,
                       gripper_position=(float(x), float(y), float(zc + held.size[2] / 2)))

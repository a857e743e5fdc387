"""Posterior-aware planning (paper Section II-F).

**Pick.** The target is already committed by B_T; grasps are sampled on the selected
object (closing directions around both box axes) and scored

    score(g) = w_g * G(g) + w_c * min(m(g) / m_ref, 1) + w_a * A(g) + w_r * R(g)

with graspability ``G = 1 - (width + clearance) / stroke`` (width = the box extent along
the closing direction), collision margin ``m`` (smallest horizontal distance from either
finger pad to a neighbouring box that rises above the grasp height), alignment
``A = cos^2(phi - phi_minor)`` (closing across the narrow side), and reachability
``R`` (1 when the kinematics accept the pose). A grasp is feasible when the object fits
the stroke, ``m >= min_margin`` and the pose is reachable.

**Place.** Object poses are sampled around the destination (inside / on top of it, on a
ring for proximity relations, along the relation's direction in every frame the
high-weight hypotheses use) and checked against the retained hypotheses H_t_hat: for each
heavy row h (weight >= ``place_min_weight`` of the retained mass) the goal relation's
probability p_h(x) is evaluated on the scene with the object moved to x. A pose is
accepted only when it is collision-free, inside the workspace, reachable, and
``min_h p_h(x) >= accept_p`` (consistent with every high-weight hypothesis); the best
accepted pose maximises ``sum_h w_h log p_h(x)``. When poses exist that satisfy some heavy
rows but none satisfies all, the rows imply conflicting goals and planning routes back to
``clarify`` (or ``reobserve`` when those rows rest on weak or stale objects); when no
pose is feasible at all it routes to ``abort`` (``infeasible``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .. import relations as rel
from ..contract import TaskContract
from ..graph import SceneGraph
from ..language.query import DIRECTIONAL
from ..scene import ObjectNode, Scene
from .motion import (Grasp, Kinematics, PickPlan, Plan, PlacePlan, WorkspaceKinematics, box_width_along,  # noqa: F401
                     point_box_distance)

_AXIS = {"left_of": (0, -1.0), "right_of": (0, 1.0), "in_front_of": (1, -1.0), "behind": (1, 1.0)}


@dataclass(frozen=True)
class PlannerConfig:
    """Tuning of grasp and placement sampling.

    stroke / clearance: gripper opening (m) and the slack a grasp needs (UF850 gripper
    in the sim: 0.085, 0.007). pad_radius: finger pad footprint radius. grasp_depth:
    fingertips go this far below the object's top (at most half its height).
    min_margin: smallest allowed finger-to-neighbour distance. margin_ref: margin at
    which the clearance term saturates. yaw_offsets_deg: closing directions tried around
    each box axis (min_margin absorbs a few millimetres of perception error). place_min_weight: retained rows lighter than this (fraction of the
    retained mass) are not checked. accept_p: a pose is consistent with a row when its
    goal relation has at least this probability. place_margin: required gap (m) between
    the placed object and its neighbours; finger_margin: the larger gap a placement beside
    (not in / on) an object needs, so the open finger pads clear it. workspace_x/y: table region a pose must stay in.
    """

    stroke: float = 0.085
    clearance: float = 0.007
    pad_radius: float = 0.011
    grasp_depth: float = 0.02
    min_margin: float = 0.005
    margin_ref: float = 0.03
    yaw_offsets_deg: tuple[float, ...] = (0.0, 15.0, -15.0, 30.0, -30.0)
    w_grasp: float = 1.0
    w_clear: float = 1.0
    w_align: float = 1.0
    w_reach: float = 0.5
    place_min_weight: float = 0.05
    accept_p: float = 0.5
    place_margin: float = 0.008
    place_grid: int = 5
    place_offsets: tuple[float, ...] = (0.015, 0.026, 0.029, 0.035, 0.06)
    finger_margin: float = 0.025
    workspace_x: tuple[float, float] = (0.20, 0.80)
    workspace_y: tuple[float, float] = (-0.42, 0.42)
    max_place_hypotheses: int = 20


@dataclass(frozen=True)
class PlanResult:
    """A plan, or where to route instead (``clarify`` / ``reobserve`` / ``abort``)."""

    plan: Plan | None
    route: str | None = None
    reason: str = ""
    detail: str = ""
    samples: int = 0
    accepted: int = 0

    @property
    def ok(self) -> bool:
        return self.plan is not None

    def to_json(self) -> dict:
        return {"ok": self.ok, "route": self.route, "reason": self.reason, "detail": self.detail,
                "samples": self.samples, "accepted": self.accepted,
                "plan": None if self.plan is None else self.plan.to_json()}


# ----------------------------------------------------------------------------------------
# Pick
# ----------------------------------------------------------------------------------------

def _reach_score(kin: Kinematics, p) -> float:
    if isinstance(kin, WorkspaceKinematics):
        r = math.hypot(p[0], p[1])
        mid = 0.5 * (kin.min_radius + kin.max_radius)
        half = 0.5 * (kin.max_radius - kin.min_radius)
        return float(max(0.0, 1.0 - abs(r - mid) / half))
    return 1.0


def sample_grasps(scene: Scene, object_id: str, *, kinematics: Kinematics = WorkspaceKinematics(),
                  config: PlannerConfig = PlannerConfig()) -> list[Grasp]:
    """All sampled top-down grasps on ``object_id``, best first (see the module docstring)."""
    node = scene.get(object_id)
    others = [o for o in scene.objects if o.id != object_id and o.id != scene.held]
    centres = np.array([o.position[:2] for o in others], dtype=float).reshape(-1, 2)
    halves = np.array([o.size[:2] for o in others], dtype=float).reshape(-1, 2) / 2
    yaws = np.array([o.yaw for o in others], dtype=float)
    tops = np.array([o.top for o in others], dtype=float)
    sx, sy, sz = node.size
    minor = node.yaw if sx <= sy else node.yaw + math.pi / 2
    z = node.top - min(config.grasp_depth, sz / 2)
    rising = tops > z - 0.002
    out: list[Grasp] = []
    seen: set[int] = set()
    for base in (node.yaw, node.yaw + math.pi / 2):
        for off in config.yaw_offsets_deg:
            phi = (base + math.radians(off)) % math.pi
            key = int(round(math.degrees(phi) * 10)) % 1800
            if key in seen:
                continue
            seen.add(key)
            width = box_width_along(node, phi)
            fits = width + config.clearance <= config.stroke
            G = max(0.0, 1.0 - (width + config.clearance) / config.stroke)
            u = np.array([math.cos(phi), math.sin(phi)])
            reach_out = width / 2 + config.clearance / 2 + config.pad_radius
            margin = math.inf
            for sgn in (-1.0, 1.0):
                pad = np.array(node.position[:2]) + sgn * reach_out * u
                if rising.any():
                    d = point_box_distance(pad, centres[rising], halves[rising], yaws[rising]) - config.pad_radius
                    margin = min(margin, float(d.min()))
            margin = min(margin, 1.0)
            A = math.cos(phi - minor) ** 2
            pos = (float(node.position[0]), float(node.position[1]), float(z))
            reachable = bool(kinematics.reachable(pos, phi))
            R = _reach_score(kinematics, pos) if reachable else 0.0
            feasible = fits and margin >= config.min_margin and reachable
            score = (config.w_grasp * G + config.w_clear * min(max(margin, 0.0) / config.margin_ref, 1.0)
                     + config.w_align * A + config.w_reach * R)
            out.append(Grasp(pos, float(phi), float(width), float(score), float(G), float(margin), float(A),
                             float(R), feasible))
    out.sort(key=lambda g: (not g.feasible, -g.score))
    return out


def plan_pick(scene: Scene, object_id: str, *, kinematics: Kinematics = WorkspaceKinematics(),
              config: PlannerConfig = PlannerConfig()) -> PlanResult:
    """The best feasible grasp on ``object_id``, or ``abort``/``infeasible`` with the cause."""
    try:
        node = scene.get(object_id)
    except KeyError:
        return PlanResult(None, "reobserve", "scene-stale", f"'{object_id}' is not in the current scene")
    if not node.graspable:
        return PlanResult(None, "abort", "infeasible", f"{object_id} is not graspable")
    grasps = sample_grasps(scene, object_id, kinematics=kinematics, config=config)
    feas = [g for g in grasps if g.feasible]
    if not feas:
        causes = []
        if not any(g.width + config.clearance <= config.stroke for g in grasps):
            causes.append(f"too wide for the gripper ({min(g.width for g in grasps):.3f} m)")
        if not any(g.reach > 0 or kinematics.reachable(g.position, g.yaw) for g in grasps):
            causes.append("out of reach")
        if not any(g.margin >= config.min_margin for g in grasps):
            causes.append("no collision-free finger placement")
        if not causes:
            causes.append("every grasp that fits the jaws and is reachable has a finger within "
                          f"{config.min_margin * 1000:.0f} mm of a neighbour")
        return PlanResult(None, "abort", "infeasible", "; ".join(causes), len(grasps), 0)
    best = feas[0]
    return PlanResult(PickPlan(object_id, node.category, node.position, node.size, best, tuple(feas[1:4])),
                      samples=len(grasps), accepted=len(feas))


# ----------------------------------------------------------------------------------------
# Place
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class GoalRow:
    """One retained hypothesis as the place planner checks it: weight, frame, anchors."""

    weight: float
    frame: str
    anchors: tuple[str, ...]


def heavy_rows(contract: TaskContract, *, min_weight: float = 0.05, limit: int = 20) -> list[GoalRow]:
    """Retained rows H_t_hat (selecting the committed referent) with weight >= min_weight
    of the retained mass, renormalised; at most ``limit`` rows."""
    rows = contract.retained_rows()
    if not rows:
        return []
    total = sum(h.weight for h in rows) or 1.0
    out = [GoalRow(h.weight / total, h.frame, h.anchors) for h in rows if h.weight / total >= min_weight][:limit]
    s = sum(r.weight for r in out) or 1.0
    return [replace(r, weight=r.weight / s) for r in out]


def _grid_inside(dest: ObjectNode, obj: ObjectNode, n: int, margin: float) -> np.ndarray:
    """(K, 2) points over dest's footprint where obj's footprint (any yaw) fits inside."""
    r = 0.5 * max(obj.size[0], obj.size[1]) * 0.75 + margin
    hx, hy = dest.size[0] / 2 - r, dest.size[1] / 2 - r
    c, s = math.cos(dest.yaw), math.sin(dest.yaw)
    fx = np.linspace(-max(hx, 0.0), max(hx, 0.0), n if hx > 0 else 1)
    fy = np.linspace(-max(hy, 0.0), max(hy, 0.0), n if hy > 0 else 1)
    gx, gy = np.meshgrid(fx, fy, indexing="ij")
    lx, ly = gx.ravel(), gy.ravel()
    order = np.argsort(lx ** 2 + ly ** 2, kind="stable")  # centre first
    lx, ly = lx[order], ly[order]
    return np.stack([dest.position[0] + c * lx - s * ly, dest.position[1] + s * lx + c * ly], axis=1)


def _ring(dest: ObjectNode, obj: ObjectNode, offsets, n_angles: int = 12) -> np.ndarray:
    rd = 0.5 * max(dest.size[0], dest.size[1])
    ro = 0.5 * max(obj.size[0], obj.size[1])
    pts = []
    for d in offsets:
        for k in range(n_angles):
            t = 2 * math.pi * k / n_angles
            pts.append((dest.position[0] + (rd + ro + d) * math.cos(t), dest.position[1] + (rd + ro + d) * math.sin(t)))
    return np.array(pts)


def _directional(scene: Scene, dest: ObjectNode, obj: ObjectNode, relation: str, frames, offsets) -> np.ndarray:
    axis, sign = _AXIS[relation]
    pts = []
    for f in frames:
        M = scene.axes(f).as_matrix()
        direction = sign * M[axis]
        perp = M[1 - axis]
        # distance from centre to centre: both half extents along the direction, plus a gap
        for d in offsets:
            reach = (0.5 * box_extent(dest, direction) + 0.5 * box_extent(obj, direction) + d)
            for lat in (0.0, -0.03, 0.03):
                p = np.array(dest.position[:2]) + reach * direction + lat * perp
                pts.append(p)
    return np.array(pts).reshape(-1, 2)


def box_extent(node: ObjectNode, direction: np.ndarray) -> float:
    """Full extent of the box's footprint along the unit 2-vector ``direction``."""
    return box_width_along(node, math.atan2(direction[1], direction[0]))


def place_samples(scene: Scene, dest: ObjectNode, obj: ObjectNode, relation: str, frames,
                  config: PlannerConfig = PlannerConfig(), between: tuple[ObjectNode, ObjectNode] | None = None,
                  ) -> np.ndarray:
    """Candidate (K, 3) box-centre positions for placing ``obj`` relative to ``dest``."""
    h = obj.size[2]
    if relation == "in":
        xy = _grid_inside(dest, obj, config.place_grid, 0.005)
        z = dest.bottom + 0.01 + h / 2
    elif relation == "on":
        xy = _grid_inside(dest, obj, config.place_grid, 0.0)
        z = dest.top + h / 2
    elif relation in DIRECTIONAL:
        xy = _directional(scene, dest, obj, relation, frames, config.place_offsets)
        z = h / 2
    elif relation == "between" and between is not None:
        a, b = between
        m = 0.5 * (np.array(a.position[:2]) + np.array(b.position[:2]))
        d = np.array(b.position[:2]) - np.array(a.position[:2])
        d = d / max(np.linalg.norm(d), 1e-9)
        perp = np.array([-d[1], d[0]])
        xy = np.array([m + t * d + q * perp for t in (0.0, -0.02, 0.02) for q in (0.0, -0.02, 0.02)])
        z = h / 2
    else:  # near, next_to, closest_to, farthest_from
        xy = _ring(dest, obj, config.place_offsets[:4])
        z = h / 2
    return np.concatenate([xy, np.full((len(xy), 1), z)], axis=1)


def _relation_p(g: SceneGraph, relation: str, S: np.ndarray, D: int, frame: str,
                between_idx: tuple[int, int] | None = None) -> np.ndarray:
    """p of the goal relation for every sample (|S|,) under one frame."""
    cfg = rel.RelationConfig()
    if relation in DIRECTIONAL:
        lp = rel.directional(g, relation, S, np.array([D]), [frame], cfg)[0, :, 0]
    elif relation == "between" and between_idx is not None:
        lp = rel.between(g, S, np.array([between_idx[0]]), np.array([between_idx[1]]), cfg)[:, 0, 0]
    elif relation in ("closest_to", "farthest_from", "between"):
        lp = rel.topological(g, "near", S, np.array([D]), cfg)[0, :, 0]
    else:
        lp = rel.topological(g, relation, S, np.array([D]), cfg)[0, :, 0]
    return np.exp(lp)


def plan_place(scene: Scene, contract: TaskContract, *, kinematics: Kinematics = WorkspaceKinematics(),
               config: PlannerConfig = PlannerConfig()) -> PlanResult:
    """A placement pose consistent with every high-weight retained hypothesis, or a route."""
    q = contract.query
    if q is None or contract.target is None or contract.referent is None:
        return PlanResult(None, "abort", "infeasible", "the contract has no committed target and destination")
    relation = q.anchors[0].relation
    rows = heavy_rows(contract, min_weight=config.place_min_weight, limit=config.max_place_hypotheses)
    between_ids = None
    if relation == "between":
        bk = [k for k, a in enumerate(q.anchors) if a.relation == "between"]
        if len(bk) == 2 and rows and len(rows[0].anchors) > max(bk):
            between_ids = (rows[0].anchors[bk[0]], rows[0].anchors[bk[1]])
    return plan_place_goal(scene, contract.target, contract.referent, relation, rows, between_ids=between_ids,
                           kinematics=kinematics, config=config)


def plan_place_goal(scene: Scene, object_id: str, destination: str, relation: str, rows: list[GoalRow], *,
                    between_ids: tuple[str, str] | None = None, kinematics: Kinematics = WorkspaceKinematics(),
                    config: PlannerConfig = PlannerConfig()) -> PlanResult:
    """Place ``object_id`` ``relation`` ``destination``, consistent with every row of ``rows``
    (weighted (frame, anchors) hypotheses; module docstring)."""
    try:
        obj = scene.get(object_id)
        dest = scene.get(destination)
    except KeyError as e:
        return PlanResult(None, "reobserve", "scene-stale", f"{e.args[0]} is not in the current scene")
    if not rows:
        rows = [GoalRow(1.0, scene.frames()[0], (dest.id,))]
    frames = tuple(dict.fromkeys(r.frame for r in rows))
    between = None
    if between_ids is not None:
        try:
            between = (scene.get(between_ids[0]), scene.get(between_ids[1]))
        except KeyError:
            between = None
    if relation == "under":
        return PlanResult(None, "abort", "infeasible", "placing under an object is not supported")
    pts = place_samples(scene, dest, obj, relation, frames, config, between)
    K = len(pts)
    if K == 0:
        return PlanResult(None, "abort", "infeasible", f"no room to place the {obj.category} {relation} {dest.id}")
    # one graph with every sample as its own copy of the object
    rest = [o for o in scene.objects if o.id != obj.id]
    samples = [replace(obj, id=f"__place_{k}", position=(float(p[0]), float(p[1]), float(p[2])), memory=False)
               for k, p in enumerate(pts)]
    g = SceneGraph(Scene(objects=tuple(rest) + tuple(samples), cameras=scene.cameras, user=scene.user))
    S = np.arange(len(rest), len(rest) + K)
    D = g.index[dest.id]
    others = np.array([g.index[o.id] for o in rest if not (o.id == dest.id and relation in ("in", "on"))
                       and not (relation in ("in", "on") and _resting_in(o, dest))], dtype=int)
    if len(others):
        clear = g.gap_block(S, others).min(axis=1)
    else:
        clear = np.full(K, 1.0)
    in_ws = ((pts[:, 0] >= config.workspace_x[0]) & (pts[:, 0] <= config.workspace_x[1])
             & (pts[:, 1] >= config.workspace_y[0]) & (pts[:, 1] <= config.workspace_y[1]))
    reach = np.array([kinematics.reachable((p[0], p[1], p[2] + obj.size[2] / 2), obj.yaw) for p in pts])
    # beside another object the open fingers reach past the object's own footprint: keep
    # room for the pads (in / on lowers the object into or onto its destination instead)
    need = config.place_margin if relation in ("in", "on") else max(config.place_margin, config.finger_margin)
    feasible = (clear >= need) & in_ws & reach
    bidx = (g.index[between_ids[0]], g.index[between_ids[1]]) if between is not None else None
    P = np.stack([_relation_p(g, relation, S, D, r.frame, bidx) for r in rows], axis=0)  # (R, K)
    w = np.array([r.weight for r in rows])
    consistent = (P >= config.accept_p).all(axis=0)
    ok = feasible & consistent
    if ok.any():
        util = (w[:, None] * np.log(np.maximum(P, 1e-12))).sum(axis=0) + 0.5 * np.minimum(clear, 0.05)
        util = np.where(ok, util, -np.inf)
        k = int(np.argmax(util))
        plan = PlacePlan(obj.id, obj.category, dest.id, relation, tuple(float(v) for v in pts[k]), float(obj.yaw),
                         obj.size, float(util[k]), float(P[:, k].min()), frames, len(rows))
        return PlanResult(plan, samples=K, accepted=int(ok.sum()))
    some_row = feasible & (P >= config.accept_p).any(axis=0)
    if some_row.any():
        weak = _weak_rows(scene, rows, dest)
        if weak:
            return PlanResult(None, "reobserve", "perception-weak",
                              f"placements disagree across hypotheses that rest on weak evidence ({weak})", K, 0)
        reason = "frame-ambiguous" if len(frames) > 1 else "anchor-ambiguous"
        return PlanResult(None, "clarify", reason,
                          "no placement is consistent with every high-weight hypothesis", K, 0)
    if not feasible.any():
        why = []
        if not in_ws.any():
            why.append("outside the workspace")
        if not reach.any():
            why.append("out of reach")
        if not (clear >= need).any():
            why.append("no free space")
        return PlanResult(None, "abort", "infeasible",
                          f"no feasible placement {relation} {dest.id}: {', '.join(why) or 'blocked'}", K, 0)
    return PlanResult(None, "abort", "infeasible",
                      f"no free pose satisfies '{relation}' with {dest.id}", K, 0)


def _resting_in(o: ObjectNode, dest: ObjectNode) -> bool:
    """o already sits in/on dest (it does not block a placement there)."""
    dx, dy = o.position[0] - dest.position[0], o.position[1] - dest.position[1]
    c, s = math.cos(dest.yaw), math.sin(dest.yaw)
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    return abs(lx) <= dest.size[0] / 2 and abs(ly) <= dest.size[1] / 2 and o.bottom >= dest.bottom - 0.005


def _weak_rows(scene: Scene, rows: list[GoalRow], dest: ObjectNode, *, conf: float = 0.5, vis: float = 0.3) -> str:
    weak = []
    for r in rows:
        for a in r.anchors:
            try:
                o = scene.get(a)
            except KeyError:
                continue
            if o.memory or o.confidence < conf or o.visibility < vis:
                weak.append(a)
    return ", ".join(sorted(set(weak)))


def plan(contract: TaskContract, scene: Scene, *, kinematics: Kinematics = WorkspaceKinematics(),
         config: PlannerConfig = PlannerConfig()) -> PlanResult:
    """Plan the executed contract's motion on ``scene``."""
    if not contract.executed:
        return PlanResult(None, contract.decision, contract.reason, "the contract is not executable")
    if contract.action == "pick":
        return plan_pick(scene, contract.target, kinematics=kinematics, config=config)  # type: ignore[arg-type]
    return plan_place(scene, contract, kinematics=kinematics, config=config)

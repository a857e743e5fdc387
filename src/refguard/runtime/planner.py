"""Posterior-aware planning (paper Section II-F), checked with the one gripper model.

Every candidate is checked with the gripper the executor executes with
(:mod:`refguard.runtime.gripper`: pads, palm, camera housing and coupling as boxes read
from the MJCF), at the exact tool pose, jaw opening and TCP path the plan hands over; the
executor runs those and nothing else.

**Noise margin.** Perceived poses are off by about sigma (m, per axis; the env's
perception noise when known, else ``PlannerConfig.default_sigma``). A gripper part must
keep ``m_g = grip_margin + noise_k * sigma`` from every neighbour it reaches in height, a
placed object ``m_o = object_margin + noise_k * sigma`` from every other object.

**Pick.** Grasp points are sampled on the object's long axis,
``p_i = c + t_i a`` with ``t_i`` evenly spaced over ``grasp_span`` of the usable half
length (the centre first), closing directions ``phi_j = j * yaw_step`` over 180 degrees,
jaw openings ``o = width + slack`` for each ``jaw_slack`` (capped at the stroke), and both
tool flips ``psi = phi +- pi/2``. The width is the object's cross-section in the pads'
strip: the extent along phi of the box intersected with the band ``|v| <= pad half width``
around the line through ``p_i`` (so a skewed grasp on a long object is as narrow as it
really is); the TCP goes to the middle of that chord. The TCP height is
``z = max(z_c, z_top + palm_clear - palm_above_tcp, max(z_bottom, 0) + tip_below_tcp + tip_clear)``
(at the centre unless the palm would touch the top or the fingertips the support). A
candidate is feasible when ``o - width >= min_slack``, the open gripper at that pose keeps
``m_g`` from every neighbour (a descent is vertical, so the lowest pose is the worst), and
every waypoint of its path (travel, pre-grasp, grasp, lift) is reachable. When the jaws fit
the object but no placement of the fingers clears the neighbours as perceived (and poses
are noisy), planning routes to ``reobserve`` (``perception-weak``): a fresh look may show
the room. Score:

    score = w_centre (1 - |t| / t_max) + w_clear min(gap / margin_ref, 1)
            + w_width min((o - width) / 2 / slack_ref, 1) + w_align cos^2(phi - phi_minor) + w_reach R

(the width term: room on each side of the object between the open jaws, which absorbs the
object's own pose error). Reachability is checked lazily, best geometric candidate first.

**Place.** Object poses are sampled per relation and object yaw
(``place_yaws_deg`` around its current heading) x tool flip: inside the receptacle's
interior footprint (``in``; the receptacle's walls are ``receptacle_wall`` thick boxes the
pads must miss, else the release is raised until the fingertips clear the rim), on the
support's footprint (``on``), on *contours* around the anchor's footprint (proximity and
directional relations: for gap g and direction u the centre is
``c_anchor + (r_anchor(u) + r_object(u) + g) u``, gaps from ``m_o`` to the relation's
limit), or about the midpoint (``between``). For the held object the tool pose comes from
the measured hand-to-object offset (:class:`~refguard.runtime.motion.HeldGrasp`; without
one the nominal grasp of :func:`nominal_hold`). A pose is accepted when the object keeps
``m_o`` from every other object, the gripper at release keeps ``m_g``, it is inside the
workspace, every heavy retained row h (weight >= ``place_min_weight`` of the retained mass)
satisfies the goal relation, ``min_h p_h(x) >= accept_p`` (the posterior-aware test), and
the whole path (travel, above, release, retreat) is reachable. Among accepted poses the
tightest gap of at least ``m_o + place_slack`` wins (tighter ones only when nothing wider
passes), then the largest ``sum_h w_h log p_h(x) + 0.5 min(clear, 0.05) - 0.02 |turn|``
(minus half the distance to the destination's centre for in / on and proximity relations).
When poses satisfy some heavy rows but none all, the rows imply conflicting goals:
``clarify`` (``reobserve`` when those rows rest on weak or stale objects); no feasible pose
at all: ``abort`` (``infeasible``).

**Travel.** The path's first point is above the pick / release point at the travel height
``z_t = max(travel_height, z_above, top_max + low + travel_clear)`` with ``top_max`` the
tallest object near the leg from the home pose and ``low`` how far the gripper (or the held
object) reaches below the TCP; when that point is out of reach it is lowered (never below
the clearance height). Points along the leg from ``home_tcp`` are reach-checked too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from .. import relations as rel
from ..contract import TaskContract
from ..geometry import half_extent_along, relation_direction
from ..graph import SceneGraph
from ..language.query import DIRECTIONAL
from ..scene import ObjectNode, Scene
from .gripper import (RECEPTACLE_FLOOR, RECEPTACLE_WALL, Boxes, GripperModel, footprint_and_vertical_gaps,
                      gripper_clearance, gripper_model, object_boxes, obstacle_boxes, tool_yaw_of)
from .motion import (Grasp, HeldGrasp, Kinematics, PickPlan, Plan, PlacePlan, Point,  # noqa: F401
                     WorkspaceKinematics, box_width_along, point_box_distance)


@dataclass(frozen=True)
class PlannerConfig:
    """Tuning of grasp and placement sampling (module docstring; SI units).

    Noise: ``default_sigma`` perception sigma when the env does not say (3 mm, SceneEnv's);
    ``position_sigma`` overrides both; ``noise_k`` margin growth per sigma; ``grip_margin``
    / ``object_margin`` the margins at zero noise; ``z_margin`` the height band within which
    a gripper part and an object interact; ``margin_ref`` the gap at which the clearance
    term saturates.

    Grasps: ``grasp_points`` on the long axis over ``grasp_span`` of the usable half
    length; ``yaw_step_deg``; ``jaw_slack`` openings over the width; ``min_slack`` the
    smallest accepted one; ``tip_clear`` / ``palm_clear`` fingertips above the support and
    palm above the object's top; ``grasp_keep`` feasible grasps returned; ``max_reach_checks``
    candidates whose path is reach-checked at most; ``slack_ref`` the room per side at which
    the width term saturates.

    Placement: ``place_min_weight``, ``accept_p`` (posterior-aware test); ``place_gaps``
    contour gaps (m, beyond ``m_o``; the relation's probability bounds them from above);
    ``place_slack``: gaps under ``m_o + place_slack`` are used only when no wider one passes
    (a released object settles a few mm off);
    ``place_directions`` directions on a contour; ``place_yaws_deg`` object yaws tried
    around its current heading; ``place_grid`` grid per side inside a receptacle / on a
    support; ``receptacle_wall`` / ``receptacle_floor`` a receptacle's wall thickness and
    floor height; ``release_clear`` drop height under the object at release;
    ``release_open`` extra jaw opening on release; ``rim_clear`` fingertips above a rim
    when the release is raised. ``workspace_x`` / ``workspace_y``: the table region;
    ``max_place_eval`` geometrically feasible poses (tightest gaps first) whose goal relation
    is evaluated at most.

    Path: ``pre_grasp_height`` / ``lift_height`` / ``retreat_height`` above the grasp /
    release; ``travel_height`` the lowest transfer height; ``travel_clear`` over the
    tallest object near a leg; ``home_tcp`` where legs start (the arm returns home after
    every motion); ``leg_samples`` interior points reach-checked per leg.
    """

    default_sigma: float = 0.003
    position_sigma: float | None = None
    noise_k: float = 0.5
    grip_margin: float = 0.003
    object_margin: float = 0.004
    z_margin: float = 0.003
    margin_ref: float = 0.03
    grasp_points: int = 5
    grasp_span: float = 0.6
    yaw_step_deg: float = 15.0
    jaw_slack: tuple[float, ...] = (0.03, 0.018, 0.01)
    min_slack: float = 0.007
    slack_ref: float = 0.012
    tip_clear: float = 0.003
    palm_clear: float = 0.008
    grasp_keep: int = 4
    max_reach_checks: int = 24
    w_centre: float = 0.5
    w_clear: float = 1.0
    w_width: float = 1.0
    w_align: float = 0.5
    w_reach: float = 0.5
    place_min_weight: float = 0.05
    accept_p: float = 0.5
    place_gaps: tuple[float, ...] = (0.0, 0.004, 0.008, 0.013, 0.02, 0.03, 0.045, 0.07, 0.1)
    place_slack: float = 0.008
    place_directions: int = 24
    place_yaws_deg: tuple[float, ...] = (0.0, 90.0, 45.0, 135.0)
    place_grid: int = 7
    receptacle_wall: float = RECEPTACLE_WALL
    receptacle_floor: float = RECEPTACLE_FLOOR
    release_clear: float = 0.012
    release_open: float = 0.01
    rim_clear: float = 0.012
    workspace_x: tuple[float, float] = (0.20, 0.80)
    workspace_y: tuple[float, float] = (-0.42, 0.42)
    max_place_hypotheses: int = 20
    max_place_eval: int = 240
    pre_grasp_height: float = 0.10
    lift_height: float = 0.12
    retreat_height: float = 0.08
    travel_height: float = 0.22
    travel_clear: float = 0.03
    home_tcp: tuple[float, float, float] = (0.30, 0.0, 0.45)
    leg_samples: int = 3

    def sigma(self, env_sigma: float | None = None) -> float:
        """sigma used for the margins: ``position_sigma``, else the env's, else the default."""
        if self.position_sigma is not None:
            return float(self.position_sigma)
        return float(self.default_sigma if env_sigma is None else env_sigma)

    def grip_margin_for(self, sigma: float) -> float:
        return self.grip_margin + self.noise_k * sigma

    def object_margin_for(self, sigma: float) -> float:
        return self.object_margin + self.noise_k * sigma


@dataclass(frozen=True)
class PlanningState:
    """What the planner knows about the robot and its perception beyond the scene: how the
    held object sits in the hand (None: unknown, the nominal grasp is assumed), the
    perception noise sigma (m; None: unknown) and ``box_inflation``, how much too small
    (m per side) the perception fits object footprints (a bias, not noise: the neighbours'
    boxes, the destination and the held object are grown by it before clearances are
    measured; a pick target is not -- its fit between the jaws has its own slack).
    :func:`planning_state` reads them off an env."""

    held: HeldGrasp | None = None
    position_sigma: float | None = None
    box_inflation: float = 0.0


def planning_state(env) -> PlanningState:
    """The env's :class:`PlanningState`: its ``held_grasp``, ``position_sigma`` and
    ``box_inflation`` attributes (None / 0 where it has none)."""
    return PlanningState(getattr(env, "held_grasp", None), getattr(env, "position_sigma", None),
                         float(getattr(env, "box_inflation", 0.0) or 0.0))


def inflated(scene: Scene, d: float) -> Scene:
    """``scene`` with every object's footprint grown by ``d`` on each side (d <= 0: as is)."""
    if d <= 0:
        return scene
    return replace(scene, objects=tuple(replace(o, size=(o.size[0] + 2 * d, o.size[1] + 2 * d, o.size[2]))
                                        for o in scene.objects))


@dataclass(frozen=True)
class PlanResult:
    """A plan, or where to route instead (``clarify`` / ``reobserve`` / ``abort``)."""

    plan: Plan | None
    route: str | None = None
    reason: str = ""
    detail: str = ""
    samples: int = 0
    accepted: int = 0
    counts: dict = field(default_factory=dict, compare=False)

    @property
    def ok(self) -> bool:
        return self.plan is not None

    def to_json(self) -> dict:
        return {"ok": self.ok, "route": self.route, "reason": self.reason, "detail": self.detail,
                "samples": self.samples, "accepted": self.accepted, "counts": dict(self.counts),
                "plan": None if self.plan is None else self.plan.to_json()}


# ----------------------------------------------------------------------------------------
# Shared pieces: reach, travel, supports
# ----------------------------------------------------------------------------------------

def _reach(kin: Kinematics, p, psi: float) -> bool:
    """Reachability of the TCP at ``p`` with tool yaw ``psi`` exactly when the kinematics can
    tell (``reachable_tool``), else with the closing direction psi - pi/2 (either flip)."""
    f = getattr(kin, "reachable_tool", None)
    if f is not None:
        return bool(f(p, psi))
    return bool(kin.reachable(p, psi - math.pi / 2))


def _reach_score(kin: Kinematics, p) -> float:
    if isinstance(kin, WorkspaceKinematics):
        r = math.hypot(p[0], p[1])
        mid = 0.5 * (kin.min_radius + kin.max_radius)
        half = 0.5 * (kin.max_radius - kin.min_radius)
        return float(max(0.0, 1.0 - abs(r - mid) / half))
    return 1.0


def _tallest_near_leg(objs: Sequence[ObjectNode], a, b, *, reach: float = 0.07) -> float:
    """Top of the tallest object whose footprint comes within ``reach`` of the horizontal
    segment a -> b (0 on an empty table)."""
    a = np.asarray(a[:2], dtype=float)
    b = np.asarray(b[:2], dtype=float)
    top = 0.0
    d = b - a
    L2 = float(d @ d)
    for o in objs:
        c = np.asarray(o.position[:2])
        t = 0.0 if L2 < 1e-12 else float(np.clip((c - a) @ d / L2, 0.0, 1.0))
        q = a + t * d
        r = 0.5 * math.hypot(o.size[0], o.size[1])
        if float(np.linalg.norm(c - q)) <= r + reach:
            top = max(top, o.top)
    return top


def _path(kin: Kinematics, cfg: PlannerConfig, objs: Sequence[ObjectNode], low: float, psi: float,
          points: Sequence[Point]) -> tuple[Point, ...] | None:
    """``(travel,) + points`` with the travel point above ``points[0]`` (module docstring),
    or None when some waypoint or leg sample is out of reach. ``low``: how far below the
    TCP the gripper or the held object reaches."""
    first = points[0]
    need = _tallest_near_leg(objs, cfg.home_tcp, first) + low + cfg.travel_clear
    floor = max(need, first[2])
    for z in sorted({max(cfg.travel_height, floor), max(floor, cfg.travel_height - 0.05), floor}, reverse=True):
        t = (float(first[0]), float(first[1]), float(z))
        if not _reach(kin, t, psi):
            continue
        h = np.asarray(cfg.home_tcp, dtype=float)
        legs_ok = all(_reach(kin, tuple(h + f * (np.asarray(t) - h)), psi)
                      for f in np.linspace(0, 1, cfg.leg_samples + 2)[1:-1])
        if not legs_ok:
            continue
        if all(_reach(kin, p, psi) for p in points):
            return (t,) + tuple(points)
        return None  # the travel height does not change the other waypoints
    return None


def supports(node: ObjectNode, others: Sequence[ObjectNode]) -> set[str]:
    """Ids of objects ``node`` rests on (their top within 1 cm of its bottom, footprints overlapping)."""
    out = set()
    for o in others:
        if abs(o.top - node.bottom) <= 0.01:
            d = point_box_distance(np.asarray(node.position[:2]), np.array([o.position[:2]]),
                                   np.array([o.size[:2]]) / 2, np.array([o.yaw]))[0]
            if d <= 0.0:
                out.add(o.id)
    return out


def grasp_height(node: ObjectNode, cfg: PlannerConfig, model: GripperModel | None = None) -> float:
    """TCP height of a top-down grasp (module docstring)."""
    m = model or gripper_model()
    return float(max(node.position[2], node.top + cfg.palm_clear - m.palm_above_tcp,
                     max(node.bottom, 0.0) + m.tip_below_tcp + cfg.tip_clear))


def chord(node: ObjectNode, point, phi: float, half_width: float) -> tuple[float, float] | None:
    """Cross-section of ``node``'s footprint seen by the pads: the interval ``(s0, s1)``
    along the closing direction phi, measured from ``point``, covered by the footprint
    intersected with the band ``|v| <= half_width`` around the line through ``point``
    (v across phi); None when the band misses the footprint."""
    u = np.array([math.cos(phi), math.sin(phi)])
    v = np.array([-u[1], u[0]])
    c, s = math.cos(node.yaw), math.sin(node.yaw)
    hx, hy = node.size[0] / 2, node.size[1] / 2
    loc = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    corners = loc @ np.array([[c, s], [-s, c]]) + np.asarray(node.position[:2]) - np.asarray(point[:2])
    poly = [(float(p @ u), float(p @ v)) for p in corners]
    for sign in (1.0, -1.0):  # keep sign * v <= half_width
        out: list[tuple[float, float]] = []
        n = len(poly)
        for i in range(n):
            a, b = poly[i], poly[(i + 1) % n]
            ina, inb = sign * a[1] <= half_width, sign * b[1] <= half_width
            if ina:
                out.append(a)
            if ina != inb:
                t = (sign * half_width - a[1]) / (b[1] - a[1])
                out.append((a[0] + t * (b[0] - a[0]), sign * half_width))
        poly = out
        if not poly:
            return None
    ss = [p[0] for p in poly]
    return min(ss), max(ss)


def nominal_hold(node: ObjectNode, cfg: PlannerConfig = PlannerConfig(), model: GripperModel | None = None,
                 ) -> HeldGrasp:
    """The hold a centred grasp across the narrow side at :func:`grasp_height` gives
    (used when the env measured none): offset ``(0, 0, z_tcp - z_c)``, yaw ``theta -
    psi`` with ``psi = phi_minor + pi/2``, below ``z_tcp - z_bottom`` for the object
    standing on the table, opening its narrow width."""
    m = model or gripper_model()
    sx, sy, sz = node.size
    z_c = sz / 2
    z_tcp = max(z_c, sz + cfg.palm_clear - m.palm_above_tcp, m.tip_below_tcp + cfg.tip_clear)
    phi = node.yaw if sx <= sy else node.yaw + math.pi / 2
    return HeldGrasp((0.0, 0.0, float(z_tcp - z_c)), float(node.yaw - (phi + math.pi / 2)), float(z_tcp),
                     float(min(sx, sy)), measured=False)


# ----------------------------------------------------------------------------------------
# Pick
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class _GraspSet:
    grasps: list[Grasp]
    sampled: int
    fits: int
    clear: int
    reach_checked: int
    reachable: int
    blocker: str


def _grasp_set(scene: Scene, object_id: str, kinematics: Kinematics, config: PlannerConfig,
               state: PlanningState) -> _GraspSet:
    cfg = config
    model = gripper_model()
    node = scene.get(object_id)  # the target as perceived: its fit in the jaws has its own slack
    others = [o for o in inflated(scene, state.box_inflation).objects if o.id != object_id and o.id != scene.held]
    sup = supports(node, others)
    obst, obst_names = obstacle_boxes([o for o in others if o.id not in sup], wall=cfg.receptacle_wall,
                                      floor=cfg.receptacle_floor)
    sigma = cfg.sigma(state.position_sigma)
    m_g = cfg.grip_margin_for(sigma)
    sx, sy, _ = node.size
    long_axis = node.yaw if sx >= sy else node.yaw + math.pi / 2
    minor = long_axis + math.pi / 2
    half_len = max(sx, sy) / 2
    t_max = max(half_len - model.pad_half_width - 0.005, 0.0) * cfg.grasp_span
    ts = [0.0]
    if t_max > 1e-4 and cfg.grasp_points > 1:
        k = (cfg.grasp_points - 1) // 2
        for i in range(1, k + 1):
            ts += [t_max * i / k, -t_max * i / k]
    a = np.array([math.cos(long_axis), math.sin(long_axis)])
    z = grasp_height(node, cfg, model)
    stroke = model.max_opening
    rows = []  # (t, phi, width, tcp, psi, opening)
    n_yaw = max(1, int(round(180.0 / cfg.yaw_step_deg)))
    for t in ts:
        p = np.asarray(node.position[:2]) + t * a
        for j in range(n_yaw):
            phi = (minor + math.radians(j * cfg.yaw_step_deg)) % math.pi
            ch = chord(node, p, phi, model.pad_half_width)
            if ch is None:
                continue
            s0, s1 = ch
            width = s1 - s0
            u = np.array([math.cos(phi), math.sin(phi)])
            xy = p + 0.5 * (s0 + s1) * u
            tcp = (float(xy[0]), float(xy[1]), z)
            openings = sorted({min(width + s, stroke) for s in cfg.jaw_slack}, reverse=True)
            psi0 = tool_yaw_of(phi, xy)
            for o in openings:
                for psi in (psi0, psi0 + math.pi):
                    rows.append((t, phi, width, tcp, psi, o))
    K = len(rows)
    if K == 0:
        return _GraspSet([], 0, 0, 0, 0, 0, "no grasp point on the object")
    tcps = np.array([r[3] for r in rows])
    psis = np.array([r[4] for r in rows])
    ops = np.array([r[5] for r in rows])
    widths = np.array([r[2] for r in rows])
    fits = ops - widths >= cfg.min_slack - 1e-9
    cl = gripper_clearance(model, tcps, psis, ops, obst, margin=m_g, z_margin=cfg.z_margin, table_z=0.0)
    free = cl.free
    gap = np.minimum(cl.gap, 1.0)
    G = np.maximum(0.0, 1.0 - (widths + cfg.min_slack) / stroke)
    W = np.minimum(np.maximum(ops - widths, 0.0) / 2 / cfg.slack_ref, 1.0)
    A = np.array([math.cos(r[1] - minor) ** 2 for r in rows])
    C = np.array([1.0 - abs(r[0]) / t_max if t_max > 1e-4 else 1.0 for r in rows])
    R = np.array([_reach_score(kinematics, r[3]) for r in rows])
    score = (cfg.w_centre * C + cfg.w_clear * np.minimum(np.maximum(gap, 0.0) / cfg.margin_ref, 1.0)
             + cfg.w_width * W + cfg.w_align * A + cfg.w_reach * R)
    geo = fits & free
    order = sorted(range(K), key=lambda i: (not geo[i], -score[i]))
    out: list[Grasp] = []
    checked = reachable = 0
    low = model.tip_below_tcp
    for i in order:
        t, phi, width, tcp, psi, o = rows[i]
        path = None
        if geo[i] and checked < cfg.max_reach_checks and reachable < cfg.grasp_keep:
            checked += 1
            pre = (tcp[0], tcp[1], tcp[2] + cfg.pre_grasp_height)
            lift = (tcp[0], tcp[1], tcp[2] + cfg.lift_height)
            path = _path(kinematics, cfg, others, low, psi, (pre, tcp, lift))
            if path is not None:
                reachable += 1
        feasible = bool(geo[i] and path is not None)
        out.append(Grasp(tcp, float(phi), float(width), float(score[i]), float(G[i]), float(gap[i]), float(A[i]),
                         float(R[i]) if feasible else 0.0, feasible, float(psi), float(o), path or ()))
    out.sort(key=lambda g: (not g.feasible, -g.score))
    blocker = ""
    if fits.any() and not geo.any():
        k = int(np.argmax(np.where(fits, cl.gap, -np.inf)))
        blocker = cl.what(k, model, obst_names)
    return _GraspSet(out, K, int(fits.sum()), int(geo.sum()), checked, reachable, blocker)


def sample_grasps(scene: Scene, object_id: str, *, kinematics: Kinematics = WorkspaceKinematics(),
                  config: PlannerConfig = PlannerConfig(), state: PlanningState = PlanningState()) -> list[Grasp]:
    """All sampled top-down grasps on ``object_id``, best first (module docstring); only
    the best geometric candidates are reach-checked (``feasible`` is False for the rest)."""
    return _grasp_set(scene, object_id, kinematics, config, state).grasps


def plan_pick(scene: Scene, object_id: str, *, kinematics: Kinematics = WorkspaceKinematics(),
              config: PlannerConfig = PlannerConfig(), state: PlanningState = PlanningState()) -> PlanResult:
    """The best feasible grasp on ``object_id``, or ``abort``/``infeasible`` with the cause."""
    try:
        node = scene.get(object_id)
    except KeyError:
        return PlanResult(None, "reobserve", "scene-stale", f"'{object_id}' is not in the current scene")
    if not node.graspable:
        return PlanResult(None, "abort", "infeasible", f"{object_id} is not graspable")
    gs = _grasp_set(scene, object_id, kinematics, config, state)
    feas = [g for g in gs.grasps if g.feasible]
    counts = {"grasp_sampled": gs.sampled, "grasp_fits": gs.fits, "grasp_clear": gs.clear,
              "grasp_reach_checked": gs.reach_checked, "grasp_feasible": len(feas)}
    if not feas:
        if gs.fits and gs.clear == 0 and config.sigma(state.position_sigma) > 0:
            # the fingers fit the object but not beside its neighbours as perceived: with noisy
            # poses, look again before giving up (the agent's reobservation budget bounds it)
            return PlanResult(None, "reobserve", "perception-weak",
                              "no collision-free finger placement on this view"
                              + (f" (best: {gs.blocker})" if gs.blocker else ""), gs.sampled, 0, counts)
        causes = []
        if gs.fits == 0:
            w = min((g.width for g in gs.grasps), default=float("nan"))
            causes.append(f"too wide for the gripper ({w:.3f} m at its narrowest)")
        elif gs.clear == 0:
            causes.append("no collision-free finger placement" + (f" (best: {gs.blocker})" if gs.blocker else ""))
        elif gs.reachable == 0:
            causes.append("out of reach")
        return PlanResult(None, "abort", "infeasible", "; ".join(causes) or "no feasible grasp", gs.sampled, 0, counts)
    best = feas[0]
    return PlanResult(PickPlan(object_id, node.category, node.position, node.size, best, tuple(feas[1:4])),
                      samples=gs.sampled, accepted=len(feas), counts=counts)


def check_grasp(scene: Scene, object_id: str, grasp: Grasp, *, config: PlannerConfig = PlannerConfig(),
                sigma: float = 0.0, slack: float = 0.0, inflation: float = 0.0) -> tuple[bool, str]:
    """Whether ``grasp`` (its exact TCP, tool yaw and opening) is still a feasible grasp of
    ``object_id`` on ``scene`` by the planner's rules: the pads' chord of the object lies
    between the open jaws with ``slack / 2`` to spare on each side (the planner itself
    requires ``min_slack``), and the open gripper keeps the noise margin for ``sigma`` from
    every neighbour (their boxes grown by ``inflation``). Reach is not re-checked (same pose)."""
    model = gripper_model()
    try:
        node = scene.get(object_id)
    except KeyError:
        return False, f"{object_id} is not in the scene"
    scene = replace(inflated(scene, inflation), objects=tuple(
        node if x.id == object_id else x for x in inflated(scene, inflation).objects))
    psi = grasp.tool_yaw if grasp.tool_yaw is not None else tool_yaw_of(grasp.yaw, grasp.position)
    o = grasp.opening if grasp.opening is not None else min(grasp.width + config.jaw_slack[0], model.max_opening)
    ch = chord(node, grasp.position, psi - math.pi / 2, model.pad_half_width)
    if ch is None:
        return False, f"the planned grasp misses {object_id}"
    half = o / 2 - slack / 2
    if ch[0] < -half - 1e-9 or ch[1] > half + 1e-9:
        return False, (f"{object_id} spans {ch[0] * 1000:.0f}..{ch[1] * 1000:.0f} mm between jaws open "
                       f"+-{o * 500:.0f} mm")
    others = [x for x in scene.objects if x.id != object_id and x.id != scene.held]
    sup = supports(node, others)
    obst, names = obstacle_boxes([x for x in others if x.id not in sup], wall=config.receptacle_wall,
                                 floor=config.receptacle_floor)
    cl = gripper_clearance(model, grasp.position, psi, o, obst, margin=config.grip_margin_for(sigma),
                           z_margin=config.z_margin, table_z=0.0)
    if not cl.free[0]:
        return False, "the open gripper: " + cl.what(0, model, names)
    return True, ""


def check_place(scene: Scene, plan: PlacePlan, *, config: PlannerConfig = PlannerConfig(),
                sigma: float = 0.0, inflation: float = 0.0) -> tuple[bool, str]:
    """Whether the placement ``plan`` (object pose, tool pose, opening) is still free on
    ``scene`` by the planner's rules: the object keeps the object margin for ``sigma`` from
    every other object (except the destination and its contents for in / on) and the
    gripper at release keeps the gripper margin (boxes grown by ``inflation``; the plan's own
    box already is). Plans without a tool pose check the object only."""
    model = gripper_model()
    scene = inflated(scene, inflation)
    rest = [o for o in scene.objects if o.id != plan.object_id]
    inside = plan.relation in ("in", "on")
    try:
        dest = scene.get(plan.destination)
    except KeyError:
        return False, f"{plan.destination} is not in the scene"
    try:
        obj = scene.get(plan.object_id)
    except KeyError:
        obj = None
    if obj is not None:
        # the planned box (the size perceived at the pick; a view of the object in the hand is partial)
        placed = replace(obj, id="__placed", position=plan.position, yaw=plan.yaw, size=plan.object_size,
                         memory=False)
        near = [o for o in rest if not (inside and (o.id == dest.id or _resting_in(o, dest)))]
        if near:
            g = SceneGraph(Scene(objects=tuple(near) + (placed,), cameras=scene.cameras, user=scene.user))
            gap = g.gap_block(np.array([len(near)]), np.arange(len(near)))[0]
            k = int(np.argmin(gap))
            if gap[k] < config.object_margin_for(sigma) - 1e-9:
                return False, f"the placed object would be {gap[k] * 1000:.0f} mm from {near[k].id}"
    if plan.tcp is not None and plan.tool_yaw is not None:
        o = plan.opening if plan.opening is not None else model.max_opening
        obst, names = obstacle_boxes(rest, wall=config.receptacle_wall, floor=config.receptacle_floor)
        cl = gripper_clearance(model, plan.tcp, plan.tool_yaw, o, obst, margin=config.grip_margin_for(sigma),
                               z_margin=config.z_margin, table_z=0.0)
        if not cl.free[0]:
            return False, "the gripper at release: " + cl.what(0, model, names)
    return True, ""


def hold_after(grasp: Grasp, obj: ObjectNode, *, model: GripperModel | None = None,
               size: Point | None = None) -> HeldGrasp:
    """The hold that closing ``grasp`` on ``obj`` (the object as it really is) gives: the
    jaws centre the chord the pads see (:func:`chord`) on the TCP, so the object moves by
    the chord's middle along the closing direction; then ``offset = R_tool^T (c - p_tcp)``,
    ``yaw = theta - psi``, ``below = z_tcp - z_bottom``, opening = the chord's width;
    ``size`` the box as perceived when planning the pick."""
    m = model or gripper_model()
    psi = grasp.tool_yaw if grasp.tool_yaw is not None else tool_yaw_of(grasp.yaw, grasp.position)
    phi = psi - math.pi / 2
    u = np.array([math.cos(phi), math.sin(phi)])
    ch = chord(obj, grasp.position, phi, m.pad_half_width)
    mid, width = (0.0, grasp.width) if ch is None else (0.5 * (ch[0] + ch[1]), ch[1] - ch[0])
    c = np.asarray(obj.position[:2]) - mid * u - np.asarray(grasp.position[:2])
    ex = np.array([math.cos(psi), math.sin(psi)])
    ey = np.array([math.sin(psi), -math.cos(psi)])
    return HeldGrasp((float(c @ ex), float(c @ ey), float(grasp.position[2] - obj.position[2])), float(obj.yaw - psi),
                     float(grasp.position[2] - obj.bottom), float(width), measured=True, size=size)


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


def box_extent(node: ObjectNode, direction: np.ndarray) -> float:
    """Full extent of the box's footprint along the unit 2-vector ``direction``."""
    return box_width_along(node, math.atan2(direction[1], direction[0]))


def _yaws(obj: ObjectNode, cfg: PlannerConfig) -> list[float]:
    return [float(obj.yaw + math.radians(d)) for d in cfg.place_yaws_deg]


def _grid_inside(dest: ObjectNode, obj: ObjectNode, theta: float, n: int, shrink: float) -> np.ndarray:
    """(K, 2) centres, nearest the middle first, where ``obj`` at yaw theta lies inside
    ``dest``'s footprint shrunk by ``shrink`` on every side."""
    c, s = math.cos(dest.yaw), math.sin(dest.yaw)
    d = theta - dest.yaw
    ho = (abs(obj.size[0] / 2 * math.cos(d)) + abs(obj.size[1] / 2 * math.sin(d)),
          abs(obj.size[0] / 2 * math.sin(d)) + abs(obj.size[1] / 2 * math.cos(d)))
    hx, hy = dest.size[0] / 2 - shrink - ho[0], dest.size[1] / 2 - shrink - ho[1]
    if hx < 0 or hy < 0:
        return np.zeros((0, 2))
    fx = np.linspace(-hx, hx, n) if hx > 1e-4 else np.zeros(1)
    fy = np.linspace(-hy, hy, n) if hy > 1e-4 else np.zeros(1)
    gx, gy = np.meshgrid(fx, fy, indexing="ij")
    lx, ly = gx.ravel(), gy.ravel()
    order = np.argsort(lx ** 2 + ly ** 2, kind="stable")
    lx, ly = lx[order], ly[order]
    return np.stack([dest.position[0] + c * lx - s * ly, dest.position[1] + s * lx + c * ly], axis=1)


def _contour(dest: ObjectNode, obj: ObjectNode, theta: float, gaps: Sequence[float],
             dirs: Sequence[np.ndarray]) -> list[tuple[float, float, float]]:
    """(x, y, gap) centres with obj (yaw theta) at gap g from dest along each direction u:
    ``c_dest + (r_dest(u) + r_obj(u) + g) u`` (r the half-projections)."""
    out = []
    hd = (dest.size[0] / 2, dest.size[1] / 2)
    ho = (obj.size[0] / 2, obj.size[1] / 2)
    for u in dirs:
        base = half_extent_along(hd, dest.yaw, u) + half_extent_along(ho, theta, u)
        for g in gaps:
            p = np.asarray(dest.position[:2]) + (base + g) * u
            out.append((float(p[0]), float(p[1]), float(g)))
    return out


def _directions(scene: Scene, relation: str, frames: Sequence[str], n: int) -> list[np.ndarray]:
    if relation in DIRECTIONAL:
        out = []
        for f in frames:
            d = relation_direction(relation, scene.axes(f).as_matrix())
            a0 = math.atan2(d[1], d[0])
            for k in range(-4, 5):
                a = a0 + math.radians(12.5 * k)
                out.append(np.array([math.cos(a), math.sin(a)]))
        return out
    return [np.array([math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n)]) for k in range(n)]


def _candidates(scene: Scene, dest: ObjectNode, obj: ObjectNode, relation: str, frames, cfg: PlannerConfig,
                m_o: float, between: tuple[ObjectNode, ObjectNode] | None) -> list[tuple[float, float, float, float, float]]:
    """(x, y, z_centre, theta, gap) object poses to try (module docstring)."""
    h = obj.size[2]
    out = []
    for theta in _yaws(obj, cfg):
        if relation == "in":
            z = dest.bottom + cfg.receptacle_floor + h / 2
            for x, y in _grid_inside(dest, obj, theta, cfg.place_grid, cfg.receptacle_wall + 0.002):
                out.append((float(x), float(y), z, theta, 0.0))
        elif relation == "on":
            z = dest.top + h / 2
            for x, y in _grid_inside(dest, obj, theta, cfg.place_grid, 0.0):
                out.append((float(x), float(y), z, theta, 0.0))
        elif relation == "between" and between is not None:
            a, b = between
            m = 0.5 * (np.array(a.position[:2]) + np.array(b.position[:2]))
            d = np.array(b.position[:2]) - np.array(a.position[:2])
            d = d / max(float(np.linalg.norm(d)), 1e-9)
            perp = np.array([-d[1], d[0]])
            for t in (0.0, -0.02, 0.02, -0.04, 0.04):
                for q in (0.0, -0.02, 0.02):
                    p = m + t * d + q * perp
                    out.append((float(p[0]), float(p[1]), h / 2, theta, 0.0))
        else:
            gaps = [m_o + g for g in cfg.place_gaps]
            for x, y, g in _contour(dest, obj, theta, gaps, _directions(scene, relation, frames, cfg.place_directions)):
                out.append((x, y, h / 2, theta, g))
    return out


def relation_p(g: SceneGraph, relation: str, S: np.ndarray, D: int, frame: str,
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
               config: PlannerConfig = PlannerConfig(), state: PlanningState = PlanningState()) -> PlanResult:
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
                           kinematics=kinematics, config=config, state=state)


def plan_place_goal(scene: Scene, object_id: str, destination: str, relation: str, rows: list[GoalRow], *,
                    between_ids: tuple[str, str] | None = None, kinematics: Kinematics = WorkspaceKinematics(),
                    config: PlannerConfig = PlannerConfig(), state: PlanningState = PlanningState()) -> PlanResult:
    """Place ``object_id`` ``relation`` ``destination``, consistent with every row of ``rows``
    (weighted (frame, anchors) hypotheses; module docstring). The one place-goal sampler:
    the agent, the oracle and the episode generators all call it."""
    cfg = config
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
    if state.box_inflation > 0:
        scene = inflated(scene, state.box_inflation)
        obj, dest = scene.get(object_id), scene.get(destination)
        if between is not None:
            between = (scene.get(between[0].id), scene.get(between[1].id))
    model = gripper_model()
    sigma = cfg.sigma(state.position_sigma)
    m_o, m_g = cfg.object_margin_for(sigma), cfg.grip_margin_for(sigma)
    held = state.held if state.held is not None else nominal_hold(obj, cfg, model)
    if held.size is not None:  # the box perceived at the pick, not a partial view in the hand
        b = state.box_inflation
        obj = replace(obj, size=(held.size[0] + 2 * b, held.size[1] + 2 * b, held.size[2]))
    cands = _candidates(scene, dest, obj, relation, frames, cfg, m_o, between)
    K = len(cands)
    if K == 0:
        return PlanResult(None, "abort", "infeasible", f"no room to place the {obj.category} {relation} {dest.id}")
    pts = np.array([c[:3] for c in cands])
    thetas = np.array([c[3] for c in cands])
    gaps = np.array([c[4] for c in cands])
    rest = [o for o in scene.objects if o.id != obj.id]
    inside_dest = relation in ("in", "on")
    skip = {o.id for o in rest if inside_dest and (o.id == dest.id or _resting_in(o, dest))}
    near_nodes = [o for o in rest if o.id not in skip]
    # 1. the object itself: inside the workspace, m_o from every other object (3D box gap)
    in_ws = ((pts[:, 0] >= cfg.workspace_x[0]) & (pts[:, 0] <= cfg.workspace_x[1])
             & (pts[:, 1] >= cfg.workspace_y[0]) & (pts[:, 1] <= cfg.workspace_y[1]))
    if near_nodes:
        placed = Boxes(pts, np.broadcast_to(np.asarray(obj.size, dtype=float) / 2, (K, 3)), thetas)
        gxy, gz = footprint_and_vertical_gaps(placed, object_boxes(near_nodes))
        clear = np.sqrt(gxy * gxy + gz * gz).min(axis=1)
    else:
        clear = np.full(K, 1.0)
    obj_ok = (clear >= m_o - 1e-9) & in_ws
    # 2. the gripper at release, both tool flips (the hold gives the tool pose)
    obst, obst_names = obstacle_boxes(rest, wall=cfg.receptacle_wall, floor=cfg.receptacle_floor)
    opening = min(held.opening + cfg.release_open, model.max_opening)
    psi = thetas[:, None] + np.array([0.0, math.pi])[None, :] - held.yaw  # (K, 2)
    c, s_ = np.cos(psi), np.sin(psi)
    ox, oy, _ = held.offset
    tcp = np.zeros((K, 2, 3))
    tcp[..., 0] = pts[:, 0:1] - c * ox - s_ * oy
    tcp[..., 1] = pts[:, 1:2] - s_ * ox + c * oy
    tcp[..., 2] = (pts[:, 2] - obj.size[2] / 2 + cfg.release_clear + held.below)[:, None]
    grip_free = np.zeros((K, 2), dtype=bool)
    grip_gap = np.full((K, 2), -np.inf)
    idx = np.flatnonzero(obj_ok)
    cl = None
    if len(idx):
        cl = gripper_clearance(model, tcp[idx].reshape(-1, 3), psi[idx].reshape(-1), opening, obst, margin=m_g,
                               z_margin=cfg.z_margin, table_z=0.0)
        grip_free[idx] = cl.free.reshape(-1, 2)
        grip_gap[idx] = cl.gap.reshape(-1, 2)
        if relation == "in":  # pads that cannot go inside release above the rim
            lo = idx[~grip_free[idx].all(axis=1)]
            if len(lo):
                raised = tcp[lo].copy()
                raised[..., 2] = np.maximum(raised[..., 2], dest.top + cfg.rim_clear + model.tip_below_tcp)
                cl2 = gripper_clearance(model, raised.reshape(-1, 3), psi[lo].reshape(-1), opening, obst, margin=m_g,
                                        z_margin=cfg.z_margin, table_z=0.0)
                use = ~grip_free[lo] & cl2.free.reshape(-1, 2)
                tcp[lo] = np.where(use[..., None], raised, tcp[lo])
                grip_gap[lo] = np.where(use, cl2.gap.reshape(-1, 2), grip_gap[lo])
                grip_free[lo] = grip_free[lo] | use
    feasible_geo = obj_ok & grip_free.any(axis=1)
    # 3. the goal relation under every heavy row, on the geometrically feasible poses
    #    (one graph holding each as its own copy of the object; the tightest gaps first)
    ev = sorted(np.flatnonzero(feasible_geo).tolist(), key=lambda k: (round(float(gaps[k]), 4), k))[:cfg.max_place_eval]
    P = np.zeros((len(rows), K))
    if ev:
        samples = [replace(obj, id=f"__place_{k}", position=(float(pts[k, 0]), float(pts[k, 1]), float(pts[k, 2])),
                           yaw=float(thetas[k]), memory=False) for k in ev]
        g = SceneGraph(Scene(objects=tuple(rest) + tuple(samples), cameras=scene.cameras, user=scene.user))
        S = np.arange(len(rest), len(rest) + len(ev))
        D = g.index[dest.id]
        bidx = (g.index[between_ids[0]], g.index[between_ids[1]]) if between is not None and between_ids else None
        P[:, ev] = np.stack([relation_p(g, relation, S, D, r.frame, bidx) for r in rows], axis=0)
    w = np.array([r.weight for r in rows])
    evaluated = np.zeros(K, dtype=bool)
    evaluated[ev] = True
    consistent = evaluated & (P >= cfg.accept_p).all(axis=0)
    ok = feasible_geo & consistent
    counts = {"place_sampled": K, "place_clear": int(obj_ok.sum()), "place_grip_free": int(feasible_geo.sum()),
              "place_consistent": int(consistent.sum()), "place_reach_checked": 0}
    util = (w[:, None] * np.log(np.maximum(P, 1e-12))).sum(axis=0) + 0.5 * np.minimum(clear, 0.05)
    turn = np.abs((thetas - obj.yaw + math.pi / 2) % math.pi - math.pi / 2)
    util = util - 0.02 * turn
    if inside_dest or relation in ("near", "next_to", "closest_to"):
        # inside / on a destination: nearer its middle; beside it: beside its middle (a long
        # anchor's ends are where a short perceived box misleads most)
        util = util - 0.5 * np.hypot(pts[:, 0] - dest.position[0], pts[:, 1] - dest.position[1])
    low = max(held.below, model.tip_below_tcp)
    if ok.any():
        roomy = m_o + cfg.place_slack - 1e-9
        order = sorted(np.flatnonzero(ok).tolist(),
                       key=lambda k: (bool(0 < gaps[k] < roomy), round(float(gaps[k]), 4), -float(util[k])))
        checked = 0
        for k in order:
            for f in sorted((0, 1), key=lambda f: -float(grip_gap[k, f])):
                if not grip_free[k, f] or checked >= cfg.max_reach_checks:
                    continue
                checked += 1
                rel_p = (float(tcp[k, f, 0]), float(tcp[k, f, 1]), float(tcp[k, f, 2]))
                above = (rel_p[0], rel_p[1], rel_p[2] + cfg.pre_grasp_height)
                up = (rel_p[0], rel_p[1], rel_p[2] + cfg.retreat_height)
                path = _path(kinematics, cfg, rest, low, float(psi[k, f]), (above, rel_p, up))
                if path is None:
                    continue
                counts["place_reach_checked"] = checked
                counts["place_feasible"] = int(ok.sum())
                plan = PlacePlan(obj.id, obj.category, dest.id, relation,
                                 (float(pts[k, 0]), float(pts[k, 1]), float(pts[k, 2])),
                                 float(thetas[k]), obj.size, float(util[k]), float(P[:, k].min()), frames, len(rows),
                                 tcp=rel_p, tool_yaw=float(psi[k, f]), opening=float(opening), path=path, held=held,
                                 clearance=float(clear[k]), gap=float(gaps[k]) if gaps[k] > 0 else None)
                return PlanResult(plan, samples=K, accepted=int(ok.sum()), counts=counts)
        counts["place_reach_checked"] = checked
        return PlanResult(None, "abort", "infeasible",
                          f"no reachable path to a placement {relation} {dest.id} ({checked} checked)", K, 0, counts)
    some_row = feasible_geo & (P >= cfg.accept_p).any(axis=0)
    if some_row.any():
        weak = _weak_rows(scene, rows, dest)
        if weak:
            return PlanResult(None, "reobserve", "perception-weak",
                              f"placements disagree across hypotheses that rest on weak evidence ({weak})", K, 0,
                              counts)
        reason = "frame-ambiguous" if len(frames) > 1 else "anchor-ambiguous"
        return PlanResult(None, "clarify", reason,
                          "no placement is consistent with every high-weight hypothesis", K, 0, counts)
    if not feasible_geo.any():
        why = []
        if not in_ws.any():
            why.append("outside the workspace")
        if not obj_ok.any():
            why.append("no free space")
        elif cl is not None:
            k = int(np.argmax(np.where(obj_ok, grip_gap.max(axis=1), -np.inf)))
            f = int(np.argmax(grip_gap[k]))
            why.append("the gripper does not fit (best: "
                       + cl.what(2 * int(np.searchsorted(idx, k)) + f, model, obst_names) + ")")
        return PlanResult(None, "abort", "infeasible",
                          f"no feasible placement {relation} {dest.id}: {', '.join(why) or 'blocked'}", K, 0, counts)
    return PlanResult(None, "abort", "infeasible",
                      f"no free pose satisfies '{relation}' with {dest.id}", K, 0, counts)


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
         config: PlannerConfig = PlannerConfig(), state: PlanningState = PlanningState()) -> PlanResult:
    """Plan the executed contract's motion on ``scene``."""
    if not contract.executed:
        return PlanResult(None, contract.decision, contract.reason, "the contract is not executable")
    if contract.action == "pick":
        return plan_pick(scene, contract.target, kinematics=kinematics, config=config, state=state)  # type: ignore[arg-type]
    return plan_place(scene, contract, kinematics=kinematics, config=config, state=state)

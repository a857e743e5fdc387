"""Pre-execution contract check (paper Section II-F, "Pre-execution verification").

Before any motion, a fresh observation is compared with the scene the contract was
grounded on. The objects that matter are the committed target (pick) or destination
(place) and every anchor of the high-weight retained rows. Checks, in order:

1. ``visible``: each relevant object is re-detected (matched by pose and category, see
   :func:`refguard.runtime.memory.match_nodes`) with confidence >= ``min_confidence`` and
   visibility >= ``min_visibility``;
2. ``pose``: each matched object is within ``pose_tolerance`` (m, horizontal) of its
   grounded pose;
3. ``relations``: the committed row's relations still hold on the fresh scene: a relation
   fails when ``p_fresh < relation_keep * p_grounded`` and it fell by more than
   ``relation_min_drop`` (the goal relation of a place is not checked: it is the motion's
   effect);
4. ``unique``: re-grounding the primitive on the fresh scene still executes and selects
   the same (matched) referent — a new candidate (an inserted distractor) or a changed
   relation shows up here;
5. ``feasible``: the planned motion -- its exact tool pose and jaw opening -- is still
   feasible on the fresh scene by the planner's own rules (:func:`~refguard.runtime.planner.check_grasp`,
   :func:`~refguard.runtime.planner.check_place`, the same gripper model, zero-noise margins);
   for a place the goal is also re-planned on the fresh grounding.

On failure the robot does not move. The route follows the first failing kind: weak or
missing evidence -> ``reobserve`` (``perception-weak`` / ``scene-stale``); a changed scene
-> whatever the fresh grounding decides (``reobserve`` with ``scene-stale`` when it can
execute again, ``clarify`` for an ambiguity it now has, ``abort`` when nothing fits);
an infeasible motion -> ``reobserve``: ``scene-stale`` (re-ground on the fresh view) when a
fresh plan exists, else ``perception-weak`` (another viewpoint: the plan fitted on the
grounded view, so the views disagree about the room).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .. import relations as rel
from ..contract import TaskContract
from ..evidence import Matcher
from ..graph import SceneGraph
from ..grounding import GroundingConfig, GroundingContext, ground_primitive
from ..language.query import DIRECTIONAL
from ..scene import Scene
from .motion import Kinematics, Plan, PickPlan, WorkspaceKinematics
from .memory import MemoryConfig, match_nodes
from .planner import PlannerConfig, PlanningState, check_grasp, check_place, heavy_rows, plan_pick, plan_place


@dataclass(frozen=True)
class VerifyConfig:
    """Tolerances of the contract check (module docstring)."""

    pose_tolerance: float = 0.03
    min_visibility: float = 0.30
    min_confidence: float = 0.50
    relation_keep: float = 0.35
    relation_min_drop: float = 0.10
    heavy_weight: float = 0.05


@dataclass(frozen=True)
class Check:
    name: str
    ok: bool
    detail: str = ""

    def to_json(self) -> dict:
        return {"name": self.name, "ok": self.ok, "detail": self.detail}


@dataclass(frozen=True)
class VerifyResult:
    ok: bool
    checks: tuple[Check, ...]
    route: str | None = None
    reason: str = ""
    fresh_decision: str | None = None
    mapping: tuple[tuple[str, str], ...] = ()

    def to_json(self) -> dict:
        return {"ok": self.ok, "route": self.route, "reason": self.reason, "fresh_decision": self.fresh_decision,
                "checks": [c.to_json() for c in self.checks]}


def _row_relations_p(scene: Scene, contract: TaskContract, ids: dict[str, str], frame: str,
                     target: str, anchors: tuple[str, ...]) -> list[tuple[str, float]]:
    """p of each non-goal anchor relation of one row on ``scene`` (ids already mapped)."""
    q = contract.query
    assert q is not None  # a contract with hypothesis rows was grounded from its query
    g = SceneGraph(scene)
    out = []
    cfg = rel.RelationConfig()
    variables = (target,) + anchors
    for k, a in enumerate(q.anchors):
        if q.action == "place" and k == 0:
            continue
        if a.relation == "between":
            continue
        xa = 0 if a.relates == "target" else int(a.relates) + 1
        if q.action == "place" and a.relates == "target":
            xa = 1
        try:
            A = np.array([g.index[ids.get(variables[xa], "")]])
            B = np.array([g.index[ids.get(variables[k + 1], "")]])
        except KeyError:
            out.append((f"{a.relation}({variables[xa]}, {variables[k + 1]})", 0.0))
            continue
        if a.relation in DIRECTIONAL:
            lp = rel.directional(g, a.relation, A, B, [frame], cfg)[0, 0, 0]
        elif a.relation in ("closest_to", "farthest_from"):
            lp = rel.topological(g, "near", A, B, cfg)[0, 0, 0]
        else:
            lp = rel.topological(g, a.relation, A, B, cfg)[0, 0, 0]
        out.append((f"{a.relation}({variables[xa]}, {variables[k + 1]})", float(math.exp(lp))))
    return out


def verify(contract: TaskContract, plan: Plan, grounded: Scene, fresh: Scene, *,
           grounding: GroundingConfig = GroundingConfig(), config: VerifyConfig = VerifyConfig(),
           memory: MemoryConfig = MemoryConfig(), planner: PlannerConfig = PlannerConfig(),
           kinematics: Kinematics = WorkspaceKinematics(), matcher: Matcher | None = None,
           context: GroundingContext | None = None, state: PlanningState = PlanningState()) -> VerifyResult:
    """Check ``contract`` (grounded on ``grounded``) against the ``fresh`` observation.

    ``fresh`` must carry the same held object as ``grounded`` (the agent's memory scene
    after fusing the fresh observation); ids of ``fresh`` need not equal those of
    ``grounded``: objects are matched by pose and category. ``context``: the program
    context the contract was grounded with (previous destination, earlier referents), used
    by the re-grounding of check 4 with its ids carried over to the fresh scene.
    """
    checks: list[Check] = []
    held = grounded.held
    gobjs = [o for o in grounded.objects if o.id != held]
    fobjs = [o for o in fresh.objects if o.id != fresh.held]
    m = match_nodes(gobjs, fobjs, matcher=matcher, config=memory)
    ids = {gobjs[i].id: fobjs[j].id for i, j in m.items()}
    if held is not None and fresh.held is not None:
        ids[held] = fresh.held
    rows = heavy_rows(contract, min_weight=config.heavy_weight)
    relevant: list[str] = []
    ref = contract.referent
    if ref is not None:
        relevant.append(ref)
    for r in rows:
        for a in r.anchors:
            if a not in relevant and a != held:
                relevant.append(a)
    if contract.action == "pick" and contract.target and contract.target not in relevant:
        relevant.insert(0, contract.target)
    # 1. visible
    missing = [oid for oid in relevant if oid not in ids]
    weak = []
    for oid in relevant:
        if oid in ids:
            f = fresh.get(ids[oid])
            if f.memory or f.confidence < config.min_confidence or f.visibility < config.min_visibility:
                weak.append(f"{oid} (confidence {f.confidence:.2f}, visibility {f.visibility:.2f}"
                            + (", memory" if f.memory else "") + ")")
    vis_ok = not missing and not weak
    detail = "; ".join(([f"not re-detected at its grounded pose: {', '.join(missing)}"] if missing else [])
                       + ([f"weak: {', '.join(weak)}"] if weak else []))
    checks.append(Check("visible", vis_ok, detail))
    # 2. pose
    moved = []
    for oid in relevant:
        if oid in ids:
            pa, pb = grounded.get(oid).position, fresh.get(ids[oid]).position
            dist = math.hypot(pa[0] - pb[0], pa[1] - pb[1])
            if dist > config.pose_tolerance:
                moved.append(f"{oid} moved {dist:.3f} m")
    checks.append(Check("pose", not moved, "; ".join(moved)))
    # 3. relations of the committed (heaviest) row
    rel_fail = []
    if rows and not missing:
        r0 = rows[0]
        tgt = contract.target or ""
        same_ids = {o.id: o.id for o in grounded.objects}
        before = dict(_row_relations_p(grounded, contract, same_ids, r0.frame, tgt, r0.anchors))
        after = dict(_row_relations_p(fresh, contract, ids, r0.frame, tgt, r0.anchors))
        for name, p0 in before.items():
            p1 = after.get(name, 0.0)
            if p1 < config.relation_keep * p0 and p0 - p1 > config.relation_min_drop:
                rel_fail.append(f"{name}: p {p0:.2f} -> {p1:.2f}")
    checks.append(Check("relations", not rel_fail, "; ".join(rel_fail)))
    # 4. unique: the primitive re-grounded on the fresh scene
    q = contract.query
    fresh_c = ground_primitive(fresh, _translate_query(q, ids), config=grounding, matcher=matcher,
                               context=_translate_context(context, ids))
    want = ids.get(ref) if ref is not None else None
    same = fresh_c.executed and fresh_c.referent is not None and fresh_c.referent == want
    checks.append(Check("unique", same,
                        "" if same else f"re-grounded: {fresh_c.decision} ({fresh_c.reason}), referent "
                        f"{fresh_c.referent} vs {want}"))
    # 5. feasible: the plan about to run (its exact tool pose and opening) on the fresh
    # scene by the planner's own rules at zero noise, carried along with the object it is
    # relative to (the target of a pick, the destination of a place: their own jitter is
    # the pose check's business, the room around them is this check's); when it fails
    # but a fresh plan exists, the primitive is re-grounded (scene-stale)
    feas_ok, feas_detail, replan_ok = True, "", False
    if vis_ok and not moved:
        if isinstance(plan, PickPlan):
            tid = ids.get(plan.object_id, "")
            # horizontally only: the grasp height is planned against the table and the
            # object's top, and a vertical jitter of the perceived box is not a motion of an
            # object resting on the table (carried along, it put the pads "3 mm from the
            # table" on a fresh view and looped reobserve until the look budget ran out)
            dx, dy, _ = _displacement(grounded, fresh, plan.object_id, tid)
            shifted = replace(plan.grasp, position=_add(plan.grasp.position, (dx, dy, 0.0)))
            feas_ok, feas_detail = check_grasp(fresh, tid, shifted, config=planner, inflation=state.box_inflation)
            if not feas_ok:
                replan_ok = plan_pick(fresh, tid, kinematics=kinematics, config=planner, state=state).ok
        elif same:
            did = ids.get(plan.destination, plan.destination)
            shift = _displacement(grounded, fresh, plan.destination, did)
            mapped = replace(plan, object_id=ids.get(plan.object_id, plan.object_id), destination=did,
                             position=_add(plan.position, shift),
                             tcp=None if plan.tcp is None else _add(plan.tcp, shift))
            feas_ok, feas_detail = check_place(fresh, mapped, config=planner, inflation=state.box_inflation)
            pr = plan_place(fresh, fresh_c, kinematics=kinematics, config=planner, state=state)
            if feas_ok and not pr.ok:
                feas_ok, feas_detail = False, pr.detail
            replan_ok = pr.ok
    checks.append(Check("feasible", feas_ok, feas_detail))
    ok = all(c.ok for c in checks)
    mapping = tuple(sorted(ids.items()))
    if ok:
        return VerifyResult(True, tuple(checks), None, "", fresh_c.decision, mapping)
    if not vis_ok:
        reason = "perception-weak" if weak and not missing else "scene-stale"
        return VerifyResult(False, tuple(checks), "reobserve", reason, fresh_c.decision, mapping)
    if moved or rel_fail or not same:
        d = fresh_c.decision
        if d == "execute":
            return VerifyResult(False, tuple(checks), "reobserve", "scene-stale", d, mapping)
        return VerifyResult(False, tuple(checks), d, fresh_c.reason, d, mapping)
    if replan_ok:
        return VerifyResult(False, tuple(checks), "reobserve", "scene-stale", fresh_c.decision, mapping)
    # neither the plan nor a fresh one fits on this view, though the plan fitted on the last:
    # the two views disagree about the room around the object -- take another look
    return VerifyResult(False, tuple(checks), "reobserve", "perception-weak", fresh_c.decision, mapping)


def _displacement(grounded: Scene, fresh: Scene, gid: str, fid: str) -> tuple[float, float, float]:
    """Fresh minus grounded box centre of one matched object ((0, 0, 0) if either is missing)."""
    try:
        a, b = grounded.get(gid).position, fresh.get(fid).position
    except KeyError:
        return (0.0, 0.0, 0.0)
    return (b[0] - a[0], b[1] - a[1], b[2] - a[2])


def _add(p, d) -> tuple[float, float, float]:
    return (float(p[0] + d[0]), float(p[1] + d[1]), float(p[2] + d[2]))


def _translate_context(ctx: GroundingContext | None, ids: dict[str, str]) -> GroundingContext | None:
    """Carry the program context's object ids over to the fresh scene's ids."""
    if ctx is None:
        return None
    return replace(ctx, destination=ids.get(ctx.destination, ctx.destination) if ctx.destination else None,
                   referents=tuple(ids.get(x, x) for x in ctx.referents),
                   rejected=frozenset(ids.get(x, x) for x in ctx.rejected))


def _translate_query(q, ids: dict[str, str]):
    """Carry clarification restrictions (object ids) over to the fresh scene's ids."""
    if q is None:
        return q
    rr = q.restrict_referents
    if rr is not None:
        rr = frozenset(ids.get(x, x) for x in rr)
    ra = tuple((k, frozenset(ids.get(x, x) for x in v)) for k, v in q.restrict_anchors)
    return replace(q, restrict_referents=rr, restrict_anchors=ra)

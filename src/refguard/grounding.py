"""Grounding strategies on one interface, and grounding of a whole program.

- ``refguard``: the joint table over (target, anchors, frame), then the decision policy.
- ``hard-af``: commits each anchor to its best object by object evidence alone and the
  frame to its highest prior (ties: scene order, robot first) *before* inferring the
  target, then the same table over the target and the same policy (the paper's Hard-A/F).
- ``early-commit``: the top-1 row of the joint table, always executed (the LLM-based
  pipeline's grounding: one hard assignment, no defer interface).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field, replace

import numpy as np

from .contract import TaskContract, build_question, fallback_question, report_rows, stand_in_question
from .errors import QueryError
from .evidence import Matcher, object_evidence
from .graph import SceneGraph
from .hypotheses import BeliefStats, TableConfig, belief_stats, build_table, diagnose, frame_prior
from .language.query import PrimitiveQuery, Program
from .policy import PolicyConfig, decide
from .scene import Scene

log = logging.getLogger(__name__)

STRATEGIES = ("refguard", "hard-af", "early-commit")


@dataclass(frozen=True)
class GroundingConfig:
    """Everything that tunes grounding: strategy, policy thresholds, table and evidence."""

    strategy: str = "refguard"
    policy: PolicyConfig = field(default_factory=PolicyConfig)
    table: TableConfig = field(default_factory=TableConfig)
    max_hypotheses: int = 20

    def __post_init__(self):
        if self.strategy not in STRATEGIES:
            from .errors import ConfigError
            raise ConfigError("strategy", f"must be one of {', '.join(STRATEGIES)}, got {self.strategy!r}")


def _commit_hard_af(graph: SceneGraph, query: PrimitiveQuery, held: str | None,
                    cfg: GroundingConfig, matcher: Matcher | None) -> tuple[dict[int, int], str | None]:
    """Hard-A/F: best anchor per phrase by E_obj alone, best frame by prior alone."""
    fixed: dict[int, int] = {}
    objs = graph.scene.objects
    for k, a in enumerate(query.anchors):
        e = object_evidence(objs, a.phrase, matcher=matcher, config=cfg.table.evidence)
        if held is not None and held in graph.index:
            e[graph.index[held]] = -np.inf
        taken = set(fixed.values())
        for j in taken:
            e[j] = -np.inf
        if np.isfinite(e).any():
            fixed[k] = int(np.argmax(e))  # ties -> first in scene order
    fp = frame_prior(graph.scene, query, cfg.table)
    frame = fp.frames[int(np.argmax(fp.log_prior))] if fp.frames else None
    return fixed, frame


def ground_primitive(scene: Scene | SceneGraph, query: PrimitiveQuery, *,
                     config: GroundingConfig = GroundingConfig(),
                     matcher: Matcher | None = None) -> TaskContract:
    """Ground one primitive query against a scene and decide what to do with it."""
    graph = scene if isinstance(scene, SceneGraph) else SceneGraph(scene)
    held = graph.scene.held
    if config.strategy == "hard-af":
        fixed, frame = _commit_hard_af(graph, query, held, config, matcher)
        table = build_table(graph, query, held=held, config=config.table, matcher=matcher,
                            fixed_anchors=fixed, fixed_frame=frame)
    else:
        table = build_table(graph, query, held=held, config=config.table, matcher=matcher)
    stats = belief_stats(table.belief) if table.valid else BeliefStats(0, 0, 0, 0, 0, 0)
    diag = diagnose(table, config.table) if table.valid else None
    if config.strategy == "early-commit":
        if table.valid:
            from .policy import Decision
            dec = Decision("execute", "confident-target", "early commit: top-1 row")
        else:
            dec = decide(table, stats, diag, config.policy)  # type: ignore[arg-type]
    else:
        dec = decide(table, stats, diag, config.policy)  # type: ignore[arg-type]
    target = referent = None
    if dec.decision == "execute":
        r0 = int(table.top_rows(1)[0])
        if config.strategy == "early-commit":
            ids = table.row_ids(r0)
            target = ids[0]
            referent = ids[table.referent_var]
        else:
            referent = next(iter(table.belief))
            # the target: for place, the held (or best-supported) object given the referent
            if query.action == "pick":
                target = referent
            else:
                k = graph.index[referent]
                sel = table.rows[:, 1] == k
                tb = np.bincount(table.rows[sel, 0], weights=table.weight[sel], minlength=graph.n)
                target = graph.ids[int(np.argmax(tb))]
    question, options = None, ()
    if dec.decision == "clarify" and diag is not None and diag.stand_in is not None and \
            dec.reason in ("missing-target", "missing-anchor"):
        question, options = stand_in_question(table, *diag.stand_in)
    elif dec.decision == "clarify" and diag is not None:
        var = diag.ambiguous_var if dec.reason == diag.ambiguity else diag.nae_var
        question, options = build_question(table, dec.reason, var)
        if question is None:
            question = fallback_question(table)
    constraints = tuple(query.constraints) or (("graspable",) if query.action == "pick" else ())
    return TaskContract(
        action=query.action, decision=dec.decision, reason=dec.reason, target=target, referent=referent,
        kappa=stats.kappa, p1=stats.p1, p2=stats.p2, entropy=stats.entropy,
        belief=tuple(table.belief.items()), hypotheses=report_rows(table, config.max_hypotheses),
        constraints=constraints, question=question, options=options, detail=dec.detail,
        query=query, table=table, strategy=config.strategy)


def apply_execution(scene: Scene, contract: TaskContract) -> Scene:
    """The scene a grounder assumes after an executed primitive (no physics): a pick makes
    the target held; a place puts the held object at its goal and frees the gripper."""
    if not contract.executed:
        return scene
    if contract.action == "pick":
        return scene.with_held(contract.target)
    obj = scene.get(contract.target) if contract.target else None
    if obj is None or contract.referent is None or contract.table is None:
        return scene.with_held(None)
    dest = scene.get(contract.referent)
    rel0 = contract.query.anchors[0].relation if contract.query else "on"
    x, y = dest.position[0], dest.position[1]
    if rel0 == "in":
        z = dest.bottom + 0.01 + obj.size[2] / 2
    elif rel0 == "on":
        z = dest.top + obj.size[2] / 2
    else:
        from .hypotheses import place_goal
        t = contract.table
        rows = np.flatnonzero(t.rows[:, 1] == t.graph.index[dest.id])
        r = int(rows[np.argmax(t.weight[rows])])
        _, p = place_goal(t, r)
        if p is not None:
            x, y = float(p[0]), float(p[1])
        z = obj.size[2] / 2
    moved = replace(obj, position=(float(x), float(y), float(z)))
    objs = tuple(moved if o.id == obj.id else o for o in scene.objects)
    return replace(scene, objects=objs, held=None)


@dataclass(frozen=True)
class GroundingResult:
    instruction: str
    primitives: tuple[TaskContract, ...]
    error: str | None = None

    def to_json(self) -> dict:
        return {"instruction": self.instruction, "primitives": [c.to_json() for c in self.primitives],
                "error": self.error}


def ground_program(scene: Scene, program: Program, *, config: GroundingConfig = GroundingConfig(),
                   matcher: Matcher | None = None) -> GroundingResult:
    """Ground primitives in order; after an executed pick the object counts as held.
    Grounding stops at the first primitive that is not executed."""
    if program.error or not program.primitives:
        return GroundingResult(program.instruction, (), program.error or "no primitives to ground")
    out: list[TaskContract] = []
    current = scene
    for q in program.primitives:
        c = ground_primitive(current, q, config=config, matcher=matcher)
        out.append(c)
        if not c.executed:
            break
        current = apply_execution(current, c)
    return GroundingResult(program.instruction, tuple(out), None)


def ground(scene: Scene, instruction: str, *, config: GroundingConfig = GroundingConfig(),
           parser: str = "offline", matcher: Matcher | None = None) -> GroundingResult:
    """Parse ``instruction`` and ground it against ``scene``."""
    from .language import parse
    try:
        program = parse(instruction, parser=parser)
    except QueryError as e:
        return GroundingResult(instruction, (), str(e))
    return ground_program(scene, program, config=config, matcher=matcher)

"""The episode runner: observe -> ground -> decide -> (clarify | reobserve | verify ->
plan -> execute) -> scene update, primitive by primitive.

:meth:`Agent.run` takes an instruction (text, parsed with :func:`refguard.language.parse`,
or a :class:`~refguard.language.query.Program`), an :class:`~refguard.runtime.env.Env`
and optionally a :class:`~refguard.runtime.users.User`, and returns an
:class:`~refguard.runtime.record.EpisodeRecord`. For every primitive of the full method
(``refguard``):

1. ground the primitive on the memory's current scene (:mod:`refguard.runtime.memory`);
2. **execute**: plan (:mod:`refguard.runtime.planner`); a planning conflict routes to
   clarify/reobserve/abort. Then the evaluation's ``after_grounding`` hook runs (the S5
   perturbations happen here), a fresh observation is taken and the contract is checked
   (:mod:`refguard.runtime.verify`); only a passing check moves the robot;
3. **clarify**: the question with the largest expected entropy reduction
   (:mod:`refguard.runtime.questions`) is put to the user; the reply goes through the
   reply parser, becomes a constraint (:func:`refguard.clarify.apply_answer`), and the
   same primitive is re-grounded. No user, or the question budget spent: the primitive
   defers;
4. **reobserve**: the wrist camera moves to the viewpoint with the largest expected
   visibility gain (:mod:`refguard.runtime.viewpoints`), the observation is fused, the
   primitive is re-grounded (bounded retries);
5. **abort**: the episode stops with the reason code.

After a motion the ``between_primitives`` hook runs (post-action checkpoint), then the
scene is observed again and the memory updated (the picked object becomes an in-gripper
memory node, a placed object is matched near its goal). The next primitive is grounded
afresh. The other methods of :data:`refguard.runtime.methods.METHODS` change steps 1-4
as their configuration says.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field, replace
from typing import Any, Callable, NamedTuple, Sequence

from ..clarify import Rejected, Unclear, apply_answer
from ..contract import TaskContract
from ..errors import ConfigError, QueryError
from ..evidence import Matcher
from ..grounding import (PLURAL_PLACE_DETAIL, GroundingConfig, GroundingContext, apply_execution,
                         ground_primitive, plural_step, program_queue)
from ..hypotheses import TableConfig
from ..language.query import (AnchorPhrase, AttributeAnswer, ObjectPhrase, OptionAnswer, PrimitiveQuery, Program,
                              RelationAnswer)
from ..policy import PolicyConfig
from ..scene import Scene
from .env import Env
from .memory import MemoryConfig, SceneMemory
from .methods import METHODS, MethodConfig, method as method_named
from .motion import Outcome, Plan
from .planner import (GoalRow, PlannerConfig, PlanningState, PlanResult, heavy_rows, plan as make_plan, plan_pick,
                      plan_place_goal, planning_state)
from .questions import Question, choose_question, contract_with_question
from .record import EpisodeRecord, Judge, PrimitiveResult, Recorder, contract_json, episode_class, scene_summary
from .recovery import Assessment, RecoveryConfig, assess
from .users import EpisodeTruth, User
from .verify import VerifyConfig, verify
from .viewpoints import choose_viewpoint

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class AgentConfig:
    """Runtime configuration: the method, the grounding thresholds and the loop budgets.

    max_questions / max_reobserve: per primitive (defaults 3 / 3). max_steps: grounding
    rounds per primitive before it defers (12). max_options: options per question (3).
    parser: instruction parser (``offline`` or ``llm``). confirm_missing: before aborting
    for ``missing-target`` / ``missing-anchor``, reobserve once (a missed detection looks
    the same as a missing object; default True). recovery: what follows a motion the
    environment reports as failed (:mod:`refguard.runtime.recovery`: re-observe; the goal
    holds -> done; recoverable -> one retry from the fresh view; else stop).
    """

    method: MethodConfig = field(default_factory=lambda: METHODS["refguard"])
    policy: PolicyConfig = field(default_factory=PolicyConfig)
    table: TableConfig = field(default_factory=TableConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    verify: VerifyConfig = field(default_factory=VerifyConfig)
    memory: MemoryConfig = field(default_factory=MemoryConfig)
    max_questions: int = 3
    max_reobserve: int = 3
    max_steps: int = 12
    max_options: int = 3
    parser: str = "offline"
    confirm_missing: bool = True
    recovery: RecoveryConfig = field(default_factory=RecoveryConfig)

    def __post_init__(self):
        for name in ("max_questions", "max_reobserve", "max_steps", "max_options"):
            v = getattr(self, name)
            if not isinstance(v, int) or isinstance(v, bool) or v < 0:
                raise ConfigError(name, f"must be an integer >= 0, got {v!r}")
        if self.max_options < 2:
            raise ConfigError("max_options", f"a question needs at least 2 options, got {self.max_options}")

    @property
    def grounding(self) -> GroundingConfig:
        return GroundingConfig(strategy=self.method.strategy, policy=self.policy, table=self.table)

    @staticmethod
    def for_method(name: str, **kw) -> "AgentConfig":
        return AgentConfig(method=method_named(name), **kw)


@dataclass(frozen=True)
class HookContext:
    """What a hook sees: the env (to perturb it), the primitive index, the contract about
    to be executed (after_grounding) or just executed (between_primitives), the episode
    truth (to update intents) and the agent's current scene."""

    env: Any
    step: int
    contract: TaskContract | None
    truth: EpisodeTruth | None
    scene: Scene
    record: Callable[..., None]


@dataclass(frozen=True)
class Hooks:
    """Evaluation hooks. ``after_grounding`` runs once per primitive, the first time an
    executable plan exists, before the pre-execution check; ``between_primitives`` runs
    after a primitive's motion, before the scene update that follows it."""

    after_grounding: Callable[[HookContext], None] | None = None
    between_primitives: Callable[[HookContext], None] | None = None


@dataclass
class _Counts:
    questions: int = 0
    reobservations: int = 0
    motions: int = 0
    observations: int = 0

    def as_dict(self) -> dict[str, int]:
        return {"questions": self.questions, "reobservations": self.reobservations, "motions": self.motions,
                "observations": self.observations}


@dataclass
class _Final:
    """How one primitive ended (internal)."""

    decision: str
    reason: str
    detail: str = ""
    contract: TaskContract | None = None
    plan: Plan | None = None
    outcome: Outcome | None = None
    questions: int = 0
    reobservations: int = 0
    motions: int = 0
    #: after a failed motion: the assessments of the fresh observation (runtime.recovery), in order
    recovery: tuple[Assessment, ...] = ()
    #: the failed motion's goal was found to hold on the fresh observation
    recovered: bool = False

    @property
    def done(self) -> bool:
        """The primitive's motion succeeded, or its goal held on the view after a failure."""
        return self.decision == "execute" and self.outcome is not None and (self.outcome.ok or self.recovered)

    @property
    def failed(self) -> bool:
        """The primitive ended on a motion the environment reported as failed."""
        return self.decision == "execute" and self.outcome is not None and not self.outcome.ok


class _View(NamedTuple):
    """The fresh view after a failed motion, as :func:`refguard.runtime.recovery.assess`
    takes it: the scene, whether the gripper holds an object, a place's heavy rows and its
    ``between`` anchors."""

    scene: Scene
    holding: bool
    rows: Sequence[GoalRow] = ()
    between: tuple[str, str] | None = None


@dataclass(frozen=True)
class _Control:
    """What one method brings to the one recovery path (:meth:`_Episode.recover`, internal);
    the rest -- verdict, retry budget, box growth, picking a fallen object up again, the
    second assessment and every ``recover`` event -- is that path's alone.

    ``view(step, plan, outcome, contract)``: the fresh view after the failed motion (the
    memory re-observed, :meth:`_Episode.observed_view`; the oracle's: the true world).
    ``redo()``: the retry of the primitive. ``inflate``: a blocked / colliding retry plans
    with the neighbours' boxes grown by the perception sigma (the oracle plans on the true
    boxes: False). ``tag``: extra fields of its ``recover`` events.
    """

    view: Callable[[int, Plan, Outcome, TaskContract | None], _View]
    redo: Callable[[], "_Final"]
    inflate: bool = True
    tag: tuple[tuple[str, Any], ...] = ()


@dataclass
class _Program:
    """The primitives of an episode as they are grounded (internal).

    ``queue``: what is left to ground (:func:`refguard.grounding.program_queue`).
    ``context``: the :class:`~refguard.grounding.GroundingContext` the next primitive starts
    from (previous destination for ``{"ref": "destination"}``, earlier referents for
    ``other``), advanced by :meth:`executed` after every executed primitive. ``steps``: the
    primitive attempted at each step; a plural referent's primitive is replaced by the
    first member's pick, the rest of its pick/place pairs go to the front of ``queue``
    (:func:`refguard.grounding.plural_step`, the same expansion ``ground_program`` and the
    serve sessions use).
    """

    queue: list[PrimitiveQuery]
    context: GroundingContext
    steps: list[PrimitiveQuery] = field(default_factory=list)

    @staticmethod
    def of(program: Program) -> "_Program":
        return _Program(program_queue(program), GroundingContext(instruction=program.instruction))

    def next(self) -> PrimitiveQuery | None:
        if not self.queue:
            return None
        q = self.queue.pop(0)
        self.steps.append(q)
        self.context = self.context.ahead(self.queue)  # a pick's own put destination, as in ground_program
        return q

    def expand(self, q: PrimitiveQuery, c: TaskContract,
               reground: Callable[[PrimitiveQuery], TaskContract]) -> tuple[PrimitiveQuery, TaskContract]:
        """After grounding the current step's ``q`` to ``c``: when ``c`` found the members of
        a plural referent (count checked), expand it; returns the step's primitive and
        contract from then on (the first member's pick), else ``(q, c)`` unchanged."""
        if not (q.target.is_plural and c.plural and (c.executed or c.detail == PLURAL_PLACE_DETAIL)):
            return q, c
        c, self.queue = plural_step(q, c, self.queue, reground)
        q = c.query if c.query is not None else q
        self.steps[-1] = q
        return q, c

    def executed(self, c: TaskContract) -> None:
        self.context = self.context.after(c)

    def all_steps(self) -> list[PrimitiveQuery]:
        """Attempted primitives, then those never reached."""
        return self.steps + self.queue


def _attribute_option(answer, question: Question):
    """An ordinal reply to an attribute or relation question names the value or the
    landmark of that option ("the first one" -> "the red one" / "the one near the plate")."""
    if not (isinstance(answer, OptionAnswer) and 0 <= answer.index < len(question.options)):
        return answer
    desc = question.options[answer.index].description
    if question.kind == "attribute":  # "the red one"
        value = desc[len("the "):-len(" one")] if desc.startswith("the ") and desc.endswith(" one") else desc
        return AttributeAnswer(question.attribute or "color", value)
    if question.kind == "relation" and desc.startswith("the one near the "):
        return RelationAnswer(AnchorPhrase(ObjectPhrase(desc[len("the one near the "):]), "near"))
    return answer


class Agent:
    """Runs episodes (module docstring). Stateless between episodes."""

    def __init__(self, config: AgentConfig = AgentConfig(), *, matcher: Matcher | None = None,
                 observers: Sequence[Any] = ()):
        self.config = config
        self.matcher = matcher
        self.observers = list(observers)

    # ------------------------------------------------------------------ public
    def run(self, instruction: str | Program, env: Env, user: User | None = None, *,
            truth: EpisodeTruth | None = None, hooks: Hooks = Hooks(), seed: int | None = None,
            judge: Judge | None = None) -> EpisodeRecord:
        """Run one episode. ``truth`` (the intents) and ``judge`` (the success test, e.g.
        :func:`refguard.eval.rules.judge`) are for scoring only: the agent never reads them
        to decide. Without both, executed primitives are recorded ``executed`` /
        ``failed`` and the episode has no class."""
        t0 = time.perf_counter()
        cfg = self.config
        m = cfg.method
        rec = Recorder(self.observers)
        counts = _Counts()
        if isinstance(instruction, Program):
            program = instruction
        else:
            from ..language import parse
            try:
                program = parse(instruction, parser=cfg.parser)
            except QueryError as e:
                program = Program(instruction, (), str(e))
        text = program.instruction
        rec.log("start", None, instruction=text, method=m.to_json(), program=program.to_json(), seed=seed,
                truth=truth.to_json() if truth else None)
        if not program.ok:
            rec.log("end", None, error=program.error or "no primitives")
            return EpisodeRecord(text, m.name, seed, type(env).__name__, program.to_json(), (), counts.as_dict(),
                                 tuple(rec.events), None, program.error or "no primitives",
                                 truth.to_json() if truth else None, time.perf_counter() - t0)
        if m.oracle and truth is None:
            raise ConfigError("truth", "the oracle method needs the episode's intents")
        ep = _Episode(self, env, user, truth, hooks, rec, counts, judge)
        if m.oracle:
            finals = ep.run_oracle(program)
        elif m.ground_once:
            finals = ep.run_ground_once(program)
        elif m.locked_binding:
            finals = ep.run_locked(program)
        else:
            finals = ep.run_loop(program)
        results = ep.results(program, finals)
        outcome = episode_class(results)
        rec.log("end", None, outcome=outcome, counts=counts.as_dict())
        return EpisodeRecord(text, m.name, seed, type(env).__name__, program.to_json(), tuple(results),
                             counts.as_dict(), tuple(rec.events), outcome, None,
                             truth.to_json() if truth else None, time.perf_counter() - t0)


class _Episode:
    """One episode's mutable state and the per-method loops."""

    def __init__(self, agent: Agent, env: Env, user: User | None, truth: EpisodeTruth | None, hooks: Hooks,
                 rec: Recorder, counts: _Counts, judge: Judge | None = None):
        self.agent = agent
        self.judge = judge
        self.cfg = agent.config
        self.m = agent.config.method
        self.gcfg = agent.config.grounding
        self.env = env
        self.user = user
        self.truth = truth
        self.hooks = hooks
        self.rec = rec
        self.counts = counts
        self.memory = SceneMemory(config=self.cfg.memory, matcher=agent.matcher)
        self.intents_at_motion: dict[int, Any] = {}
        self.world_before: dict[int, Scene] = {}
        self.world_after: dict[int, Scene] = {}
        self.relations: dict[int, str] = {}
        self.program: _Program | None = None  # set by each loop (grounding context, plural expansion)
        self.last_plan: Plan | None = None  # the plan of the last motion (an implicit pick's too)
        self.inflation = 0.0  # box growth (m per side) while retrying a blocked / colliding motion

    # ------------------------------------------------------------------ helpers
    def observe(self, step: int | None, why: str, viewpoint=None) -> Scene:
        obs = self.env.observe(viewpoint)
        self.counts.observations += 1
        self.rec.log("observe", step, {"scene": obs}, why=why, viewpoint=self.env.viewpoint.to_json(),
                     scene=scene_summary(obs, viewpoint=self.env.viewpoint.name))
        report = self.memory.update(obs)
        self.rec.log("update", step, {"scene": self.memory.scene()}, memory=report.to_json(), held=self.memory.held)
        return self.memory.scene()

    def ground(self, step: int, scene: Scene, q: PrimitiveQuery, why: str) -> TaskContract:
        ctx = self.program.context if self.program is not None else None
        c = ground_primitive(scene, q, config=self.gcfg, matcher=self.agent.matcher, context=ctx)
        self.rec.log("ground", step, {"contract": c, "scene": scene}, why=why, contract=contract_json(c))
        return c

    def hook(self, which: str, step: int, contract: TaskContract | None, scene: Scene) -> None:
        fn = getattr(self.hooks, which)
        if fn is None:
            return

        def record(**data):
            self.rec.log("perturb", step, hook=which, **data)

        fn(HookContext(self.env, step, contract, self.truth, scene, record))

    def execute(self, step: int, contract: TaskContract, plan: Plan) -> Outcome:
        """:meth:`move` for a grounded contract: the intent is noted for scoring, and the
        memory follows the outcome (picked, placed, or released)."""
        self.intents_at_motion[step] = self.truth.intent(step) if self.truth else None
        out = self.move(step, plan)
        if out.ok:
            if plan.kind == "pick":
                self.memory.mark_picked(plan.object_id, out.gripper_position)
            else:
                self.memory.mark_placed(plan.object_id, plan.position, plan.yaw)
        elif plan.kind == "pick" or out.moved:
            self.memory.release()
        return out

    def state(self) -> PlanningState:
        """The env's :class:`PlanningState`; during the retry of a motion refused as
        ``blocked`` (or stopped by a ``collision``) the neighbours' boxes are grown by
        :attr:`inflation` (the env's perception sigma): the refusal says the true boxes
        there are larger than the perceived ones."""
        s = planning_state(self.env)
        return replace(s, box_inflation=s.box_inflation + self.inflation) if self.inflation > 0 else s

    def _pick_plan(self, scene: Scene, target: str, state: PlanningState | None = None) -> PlanResult:
        """A pick of ``target`` planned on ``scene`` for the env's arm (``state`` None: :meth:`state`)."""
        return plan_pick(scene, target, kinematics=self.env.kinematics, config=self.cfg.planner,
                         state=state if state is not None else self.state())

    def _place_plan(self, scene: Scene, target: str, destination: str, relation: str, rows: list[GoalRow],
                    state: PlanningState | None = None) -> PlanResult:
        """A place of ``target`` ``relation`` ``destination`` under ``rows``, planned on
        ``scene`` for the env's arm (``state`` None: :meth:`state`)."""
        return plan_place_goal(scene, target, destination, relation, rows, kinematics=self.env.kinematics,
                               config=self.cfg.planner, state=state if state is not None else self.state())

    def _oracle_state(self) -> PlanningState:
        """The oracle plans on the true poses: the env's hold, no perception noise."""
        return PlanningState(planning_state(self.env).held, 0.0)

    def move(self, step: int, plan: Plan) -> Outcome:
        """Every motion of every method: executed (:meth:`env_execute`), kept as the last
        plan, counted when the arm moved, logged as a ``motion`` event."""
        out = self.env_execute(step, plan)
        self.last_plan = plan
        if out.moved:
            self.counts.motions += 1
        self.rec.log("motion", step, {"plan": plan, "outcome": out}, plan=plan.to_json(), outcome=out.to_json())
        return out

    def env_execute(self, step: int, plan: Plan) -> Outcome:
        """``env.execute`` with the true world kept before and after (scoring only: the
        agent itself never reads ground truth)."""
        if self.truth is not None:
            self.world_before[step] = self.env.ground_truth()
        out = self.env.execute(plan)
        if self.truth is not None:
            self.world_after[step] = self.env.ground_truth()
        return out

    def after_primitive(self, step: int, contract: TaskContract, update: bool) -> None:
        self.hook("between_primitives", step, contract, self.memory.scene())
        if update:
            self.observe(step, "scene-update")

    def implicit_pick(self, step: int, contract: TaskContract, scene: Scene) -> Outcome | PlanResult:
        """Pick the target of a place primitive that is not held yet: the motion's outcome,
        or the failed plan when no pick is feasible (nothing moves then)."""
        if scene.held is not None:
            return Outcome(False, "already-holding", f"the gripper holds {scene.held}", moved=False)
        assert contract.target is not None  # an executing place names the object it places
        pr = self._pick_plan(scene, contract.target)
        self.rec.log("plan", step, {"plan": pr.plan}, result=pr.to_json(), implicit_pick=True)
        if pr.plan is None:  # = not pr.ok
            return pr
        pick_c = replace(contract, action="pick", referent=contract.target)
        out = self.execute(step, pick_c, pr.plan)
        if out.ok:
            self.observe(step, "scene-update")
        return out

    def plan(self, step: int, contract: TaskContract, scene: Scene) -> PlanResult:
        pr = make_plan(contract, scene, kinematics=self.env.kinematics, config=self.cfg.planner,
                     state=self.state())
        if not pr.ok and self.inflation > 0:
            # no room with the grown boxes: plan as usual (the retry stays a retry, not a deferral)
            self.rec.log("plan", step, {"plan": pr.plan}, result=pr.to_json(), inflation=self.inflation)
            self.inflation = 0.0
            pr = make_plan(contract, scene, kinematics=self.env.kinematics, config=self.cfg.planner,
                           state=self.state())
        self.rec.log("plan", step, {"plan": pr.plan}, result=pr.to_json(),
                     **({"inflation": self.inflation} if self.inflation > 0 else {}))
        return pr

    # ------------------------------------------------------------------ after a failed motion
    def observed_view(self, step: int, plan: Plan, out: Outcome, contract: TaskContract | None) -> _View:
        """Re-observe after the failed motion ``out`` of ``plan`` (the view of every method
        but the oracle). The gripper's own report (the env's ``held_grasp``: set while it
        holds an object) says whether the object is in the hand; the memory follows it before
        the observation is fused (a released object is expected near the release pose)."""
        holding = getattr(self.env, "held_grasp", None) is not None
        mem = self.memory
        if holding:
            if mem.held is None and plan.object_id in mem.tracks:
                mem.mark_picked(plan.object_id)
        else:
            if mem.held is not None:
                mem.release()
            if plan.kind == "place" and out.moved and plan.object_id in mem.tracks:
                mem.mark_placed(plan.object_id, plan.position, plan.yaw)
        scene = self.observe(step, "after-failure")
        rows, between = self._goal_rows(contract)
        return _View(scene, holding, rows, between)

    def true_view(self, step: int, plan: Plan, out: Outcome, contract: TaskContract | None) -> _View:
        """The oracle's fresh view: the true world, the env's held object, the intent's goal row."""
        gt = self.env.ground_truth()
        intent = self.truth.intent(step) if self.truth else None
        return _View(gt, gt.held is not None, self._oracle_rows(intent, gt) if intent is not None else [])

    def assessed(self, step: int, plan: Plan, out: Outcome, contract: TaskContract | None, how: _Control, *,
                 retries_left: int) -> Assessment:
        """The fresh view of ``how`` after the failed motion ``out`` of ``plan``, assessed
        (:func:`refguard.runtime.recovery.assess`) and logged as a ``recover`` event."""
        v = how.view(step, plan, out, contract)
        a = assess(plan, out, v.scene, holding=v.holding, rows=v.rows, accept_p=self._accept_p(),
                   retries_left=retries_left, between_ids=v.between)
        self._note(step, how, self.cfg.recovery.retries - retries_left, plan.kind, **a.to_json())
        return a

    def _note(self, step: int, how: _Control, attempt: int, plan_kind: str, **data: Any) -> None:
        """One ``recover`` event: the attempt, the kind of motion, the control's tag, ``data``."""
        self.rec.log("recover", step, attempt=attempt, plan_kind=plan_kind, **dict(how.tag), **data)

    def _accept_p(self) -> float:
        r = self.cfg.recovery.accept_p
        return float(self.cfg.planner.accept_p if r is None else r)

    def _goal_rows(self, contract: TaskContract | None) -> tuple[list[GoalRow], tuple[str, str] | None]:
        """A place contract's heavy rows and its ``between`` anchors, as the planner took them."""
        if contract is None or contract.action != "place" or contract.query is None:
            return [], None
        pc = self.cfg.planner
        rows = heavy_rows(contract, min_weight=pc.place_min_weight, limit=pc.max_place_hypotheses)
        q = contract.query
        bk = [k for k, a in enumerate(q.anchors) if a.relation == "between"]
        between = (rows[0].anchors[bk[0]], rows[0].anchors[bk[1]]) \
            if q.anchors and q.anchors[0].relation == "between" and len(bk) == 2 and rows \
            and len(rows[0].anchors) > max(bk) else None
        return rows, between

    def recover(self, step: int, q: PrimitiveQuery, f: _Final, how: _Control) -> _Final:
        """The one recovery path of every method (module :mod:`refguard.runtime.recovery`):
        ``f`` as it is unless its motion failed; else assess the fresh view of ``how`` --
        done when it shows the goal of ``q``; else, when recoverable, one retry
        (``how.redo``: the refguard loop re-grounds ``q`` on the fresh view, locked binding
        re-plans its bound contract, the oracle re-plans on the true world; a place whose
        object fell is picked up again first, by its memory track); a retry that fails again
        gets the goal check only. The returned final keeps every assessment, the failed
        outcome of a primitive whose goal held, and the questions and reobservations of both
        attempts."""
        if not f.failed:
            return f
        plan = f.plan if f.plan is not None else self.last_plan
        assert f.outcome is not None  # f.failed
        if plan is None:
            return f
        budget = self.cfg.recovery.retries
        a = self.assessed(step, plan, f.outcome, f.contract, how, retries_left=budget)
        if a.verdict == "done" and plan.kind == q.action:
            return replace(f, recovery=(a,), recovered=True)
        if a.verdict == "stop" or (a.verdict == "done" and budget <= 0):
            return replace(f, recovery=(a,))
        # retry (an implicit pick that held after all continues with the place); a blocked or
        # colliding motion is re-planned with the boxes grown by the perception's sigma
        if how.inflate and a.failure in ("blocked", "collision"):
            self.inflation = float(getattr(self.env, "position_sigma", 0.0) or 0.0)
            self._note(step, how, budget, plan.kind, verdict="inflate", failure=a.failure,
                       detail=f"re-planning with boxes grown by {self.inflation * 1000:.0f} mm per side",
                       inflation=self.inflation)
        try:
            return self._retry(step, q, f, plan, a, budget, how)
        finally:
            self.inflation = 0.0

    def _retry(self, step: int, q: PrimitiveQuery, f: _Final, plan: Plan, a: Assessment, budget: int,
               how: _Control) -> _Final:
        """The one retry of :meth:`recover` (the oracle has no contract: its redo picks a
        fallen object up from the true world itself)."""
        if f.contract is not None and plan.kind == "place" and self.memory.held != plan.object_id:
            scene = self.memory.scene()
            pr = self._pick_plan(scene, plan.object_id)
            self.rec.log("plan", step, {"plan": pr.plan}, result=pr.to_json(), implicit_pick=True, recovery=True)
            if pr.plan is None:
                a2 = Assessment("stop", a.failure, f"no feasible grasp to pick {plan.object_id} up again: {pr.detail}")
                self._note(step, how, budget, "pick", **a2.to_json())
                return replace(f, recovery=(a, a2))
            pick_c = replace(f.contract, action="pick", referent=plan.object_id, target=plan.object_id)
            out = self.execute(step, pick_c, pr.plan)
            if not out.ok:
                a2 = self.assessed(step, pr.plan, out, pick_c, how, retries_left=0)
                return _Final("execute", f.reason, out.detail, f.contract, None, out, f.questions, f.reobservations,
                              recovery=(a, a2))
            self.observe(step, "scene-update")
        f2 = how.redo()
        f2 = replace(f2, questions=f.questions + f2.questions, reobservations=f.reobservations + f2.reobservations,
                     recovery=(a,))
        if f2.failed:
            p2 = f2.plan if f2.plan is not None else self.last_plan
            if p2 is not None:
                assert f2.outcome is not None  # f2.failed
                a2 = self.assessed(step, p2, f2.outcome, f2.contract, how, retries_left=0)
                f2 = replace(f2, recovery=(a, a2), recovered=a2.verdict == "done" and p2.kind == q.action)
        elif f2.done:
            self._note(step, how, budget, q.action, verdict="recovered", failure=a.failure,
                       detail="the retry succeeded")
        return f2

    # ------------------------------------------------------------------ refguard-style loop
    def run_loop(self, program: Program) -> list[_Final]:
        finals: list[_Final] = []
        self.observe(None, "initial")
        self.program = prog = _Program.of(program)
        step = 0
        while (q := prog.next()) is not None:
            self.relations[step] = q.anchors[0].relation if q.anchors else ""
            f = self.primitive(step, q)
            q = prog.steps[-1]  # the step as grounded (a plural referent: its first member's pick)
            f = self.recover(step, q, f, _Control(self.observed_view, lambda: self.primitive(step, q, retry=True)))
            finals.append(f)
            if not f.done:
                break
            prog.executed(f.contract)  # type: ignore[arg-type]
            self.after_primitive(step, f.contract, self.m.scene_update)  # type: ignore[arg-type]
            step += 1
        return finals

    def primitive(self, step: int, q: PrimitiveQuery, *, retry: bool = False) -> _Final:
        """One primitive of the refguard-style loop; ``retry``: a second attempt after a failed
        motion (the ``after_grounding`` hook already ran for this primitive)."""
        cfg, m = self.cfg, self.m
        questions = reobs = 0
        confirmed = False
        hooked = retry
        visited: list[str] = [self.env.viewpoint.name]
        last: TaskContract | None = None
        for _ in range(cfg.max_steps):
            scene = self.memory.scene()
            c = self.ground(step, scene, q, "primitive")
            if self.program is not None:  # a plural referent: one pick/place pair per member
                def reground(prim: PrimitiveQuery, sc: Scene = scene) -> TaskContract:
                    return self.ground(step, sc, prim, "plural")
                q, c = self.program.expand(q, c, reground)
                self.relations[step] = q.anchors[0].relation if q.anchors else ""
            last = c
            decision, reason, detail = c.decision, c.reason, c.detail
            if decision == "execute":
                pr = self.plan(step, c, scene)
                if not pr.ok:
                    decision, reason, detail = pr.route or "abort", pr.reason, pr.detail
                else:
                    plan = pr.plan
                    assert plan is not None  # pr.ok
                    if not hooked:
                        hooked = True
                        self.hook("after_grounding", step, c, scene)
                    if m.post_change == "verify":
                        fresh = self.observe(step, "verify")
                        vr = verify(c, plan, scene, fresh, grounding=self.gcfg, config=cfg.verify,
                                    memory=cfg.memory, planner=cfg.planner, kinematics=self.env.kinematics,
                                    state=self.state(),
                                    matcher=self.agent.matcher,
                                    context=self.program.context if self.program is not None else None)
                        self.rec.log("verify", step, {"result": vr}, result=vr.to_json())
                        if not vr.ok:
                            decision, reason = vr.route or "abort", vr.reason
                            detail = "; ".join(f"{ch.name}: {ch.detail}" for ch in vr.checks if not ch.ok)
                            if decision in ("reobserve", "clarify") and reason != "perception-weak":
                                # the fresh observation is already fused: re-ground on it
                                if decision == "reobserve":
                                    if reobs >= cfg.max_reobserve:
                                        return _Final("reobserve", reason, detail + "; reobservation budget spent",
                                                      c, questions=questions, reobservations=reobs)
                                    reobs += 1
                                    self.counts.reobservations += 1
                                    self.rec.log("reobserve", step, why="verify", reason=reason, detail=detail,
                                                 viewpoint=self.env.viewpoint.to_json(), moved_camera=False)
                                continue
                    elif m.post_change == "reground":
                        fresh = self.observe(step, "post-change")
                        c2 = self.ground(step, fresh, q, "post-change")
                        last = c = c2
                        scene = fresh
                        decision, reason, detail = c2.decision, c2.reason, c2.detail
                        if decision == "execute":
                            pr = self.plan(step, c2, fresh)
                            if pr.ok:
                                plan = pr.plan
                            else:
                                decision, reason, detail = pr.route or "abort", pr.reason, pr.detail
                    if decision == "execute":
                        if c.action == "place" and c.target != scene.held:
                            # "put the lemon in the bowl" with nothing (or something else) held:
                            # pick the grounded target first, then re-ground the place
                            out = self.implicit_pick(step, c, scene)
                            if isinstance(out, PlanResult):  # no feasible pick: route like a planning failure
                                return _Final(out.route or "abort", out.reason,
                                              f"the object to place cannot be picked: {out.detail}", c,
                                              questions=questions, reobservations=reobs)
                            if not out.ok:
                                return _Final("execute", c.reason, out.detail, c, None, out, questions, reobs)
                            continue
                        out = self.execute(step, c, plan)  # type: ignore[arg-type]
                        return _Final("execute", c.reason, out.detail, c, plan, out, questions, reobs)
            if decision in ("abort", "clarify") and reason in ("missing-target", "missing-anchor") \
                    and cfg.confirm_missing and not confirmed and reobs < cfg.max_reobserve:
                # (a nothing-fits question "I see no X; do you mean Y?" also looks again first)
                # a missed detection looks like a missing object: take one more look first
                confirmed = True
                decision, detail = "reobserve", f"{detail}; confirming with another view before aborting"
            if decision == "clarify":
                if self.user is None or not m.interactive:
                    return _Final("clarify", reason, detail or "no user to ask", c, questions=questions,
                                  reobservations=reobs)
                if questions >= cfg.max_questions:
                    return _Final("clarify", reason, "question budget spent", c, questions=questions,
                                  reobservations=reobs)
                qn = choose_question(c, max_options=cfg.max_options, step=step)
                if qn is None:
                    return _Final("clarify", reason, "no question separates the hypotheses", c,
                                  questions=questions, reobservations=reobs)
                reply = self.user.ask(qn)
                questions += 1
                self.counts.questions += 1
                from ..language import parse_reply
                ans = _attribute_option(parse_reply(reply, n_options=len(qn.options)), qn)
                self.rec.log("question", step, {"question": qn}, question=qn.to_json(), reason=reason)
                self.rec.log("answer", step, reply=reply, answer={"type": type(ans).__name__, **_fields(ans)})
                try:
                    q = apply_answer(contract_with_question(c, qn), ans, scene)
                except Rejected:
                    return _Final("abort", "user-rejected", f"reply: {reply!r}", c, questions=questions,
                                  reobservations=reobs)
                except Unclear as e:
                    self.rec.log("answer", step, unclear=str(e))
                continue
            if decision == "reobserve":
                if reobs >= cfg.max_reobserve:
                    return _Final("reobserve", reason, (detail + "; " if detail else "") + "reobservation budget spent",
                                  c, questions=questions, reobservations=reobs)
                choice = choose_viewpoint(c, scene, self.env.candidate_viewpoints(), visited=visited,
                                          current=self.env.viewpoint)
                reobs += 1
                self.counts.reobservations += 1
                self.rec.log("reobserve", step, {"choice": choice}, why="decision", reason=reason, detail=detail,
                             choice=choice.to_json() if choice else None, moved_camera=choice is not None)
                vp = choice.viewpoint if choice else None
                if vp is not None:
                    visited.append(vp.name)
                self.observe(step, "reobserve", vp)
                continue
            # abort
            return _Final("abort", reason, detail, c, questions=questions, reobservations=reobs)
        d = last.decision if last is not None else "abort"
        return _Final(d if d != "execute" else "abort", last.reason if last else "infeasible", "step budget spent",
                      last, questions=questions, reobservations=reobs)

    # ------------------------------------------------------------------ llm: ground once, execute blind
    def run_ground_once(self, program: Program) -> list[_Final]:
        scene = self.observe(None, "initial")
        staged: list[tuple[TaskContract, Scene]] = []
        current = scene
        self.program = prog = _Program.of(program)
        step = 0
        while (q := prog.next()) is not None:
            c = self.ground(step, current, q, "ground-once")
            def reground(prim: PrimitiveQuery, sc: Scene = current) -> TaskContract:
                return self.ground(step, sc, prim, "plural")
            q, c = prog.expand(q, c, reground)
            self.relations[step] = q.anchors[0].relation if q.anchors else ""
            staged.append((c, current))
            if not c.executed:
                break
            prog.executed(c)
            current = apply_execution(current, c)
            step += 1
        finals = []
        for step, (c, sc) in enumerate(staged):
            if not c.executed:
                finals.append(_Final(c.decision, c.reason, c.detail, c))
                break
            pr = self.plan(step, c, sc)
            if not pr.ok:
                finals.append(_Final(pr.route or "abort", pr.reason, pr.detail, c))
                break
            self.hook("after_grounding", step, c, sc)
            if c.action == "place" and c.target is not None and c.target != sc.held:
                # "put the lemon in the bowl" with nothing held: pick the committed target first
                # (the place is still executed from the initial binding, never re-grounded)
                pick_out = self.implicit_pick(step, c, sc)
                if isinstance(pick_out, PlanResult):  # no feasible pick: route like a planning failure
                    finals.append(_Final(pick_out.route or "abort", pick_out.reason,
                                         f"the object to place cannot be picked: {pick_out.detail}", c))
                    break
                if not pick_out.ok:
                    finals.append(_Final("execute", c.reason, pick_out.detail, c, None, pick_out))
                    break
            out = self.execute(step, c, pr.plan)  # type: ignore[arg-type]
            finals.append(_Final("execute", c.reason, out.detail, c, pr.plan, out))
            if not out.ok:
                break
            self.after_primitive(step, c, False)
        return finals

    # ------------------------------------------------------------------ locked binding
    def run_locked(self, program: Program) -> list[_Final]:
        """Ground the whole sequence at the start, on the initial scene (with clarification,
        and reobservation for the first primitive), then execute the bound objects, tracked
        by the memory, without re-grounding (see :func:`_stage_held`)."""
        self.observe(None, "initial")
        bound: list[_Final] = []
        staged_scene = self.memory.scene()
        self.program = prog = _Program.of(program)
        step = 0
        while (q := prog.next()) is not None:
            self.relations[step] = q.anchors[0].relation if q.anchors else ""
            f, staged_scene = self._bind(step, q, staged_scene)  # the scene the binding was made on
            q = prog.steps[-1]
            self.relations[step] = q.anchors[0].relation if q.anchors else ""
            bound.append(f)
            self.rec.log("bind", step, decision=f.decision, reason=f.reason,
                         target=f.contract.target if f.contract else None,
                         referent=f.contract.referent if f.contract else None)
            if f.decision != "execute":
                break
            prog.executed(f.contract)  # type: ignore[arg-type]
            staged_scene = _stage_held(staged_scene, f.contract)  # type: ignore[arg-type]
            step += 1
        finals = []
        steps = self.program.steps
        for step, f in enumerate(bound):
            if f.decision != "execute":
                finals.append(f)
                break
            def redo(step: int = step, f: _Final = f) -> _Final:  # the bind's questions are counted once
                return replace(self._locked_motion(step, f), questions=0, reobservations=0)
            f2 = self.recover(step, steps[step], self._locked_motion(step, f, hook=True),
                              _Control(self.observed_view, redo))
            finals.append(f2)
            if not f2.done:
                break
            self.after_primitive(step, f.contract, True)  # type: ignore[arg-type]
        return finals

    def _locked_motion(self, step: int, f: _Final, *, hook: bool = False) -> _Final:
        """Plan the bound contract of ``f`` on the memory's current scene and execute it."""
        c = f.contract
        assert c is not None and c.target is not None  # a bound (execute) primitive names its target
        scene = self.memory.scene()
        if c.action == "pick":
            pr = self._pick_plan(scene, c.target)
        else:
            rows = [GoalRow(1.0, h.frame, h.anchors) for h in c.retained_rows()[:1]]
            assert c.referent is not None and c.query is not None  # a bound place has its destination
            pr = self._place_plan(scene, c.target, c.referent, c.query.anchors[0].relation, rows)
        self.rec.log("plan", step, {"plan": pr.plan}, result=pr.to_json(), locked=True)
        if pr.plan is None:  # = not pr.ok
            return _Final(pr.route or "abort", pr.reason, pr.detail, c, questions=f.questions,
                          reobservations=f.reobservations)
        if hook:
            self.hook("after_grounding", step, c, scene)
        if c.action == "place" and c.target != scene.held:
            # "put the lemon in the bowl" with nothing held: pick the bound target first, as every
            # other method does (the place still uses the initial binding)
            pick_out = self.implicit_pick(step, c, scene)
            if isinstance(pick_out, PlanResult):  # no feasible pick: route like a planning failure
                return _Final(pick_out.route or "abort", pick_out.reason,
                              f"the object to place cannot be picked: {pick_out.detail}", c,
                              questions=f.questions, reobservations=f.reobservations)
            if not pick_out.ok:
                return _Final("execute", c.reason, pick_out.detail, c, None, pick_out, f.questions,
                              f.reobservations)
        out = self.execute(step, c, pr.plan)
        return _Final("execute", c.reason, out.detail, c, pr.plan, out, f.questions, f.reobservations)

    def _bind(self, step: int, q: PrimitiveQuery, staged: Scene) -> tuple[_Final, Scene]:
        """The refguard decision loop for one primitive on the staged initial scene; returns
        how it ended and the scene it was bound on (a reobservation replaces the staged
        scene, and the next primitive is staged on that one)."""
        cfg = self.cfg
        questions = reobs = 0
        last = None
        for _ in range(cfg.max_steps):
            c = self.ground(step, staged, q, "bind")
            if self.program is not None:
                def reground(prim: PrimitiveQuery, sc: Scene = staged) -> TaskContract:
                    return self.ground(step, sc, prim, "plural")
                q, c = self.program.expand(q, c, reground)
            last = c
            if c.decision == "execute":
                return _Final("execute", c.reason, c.detail, c, questions=questions, reobservations=reobs), staged
            if c.decision == "clarify" and self.user is not None and questions < cfg.max_questions:
                qn = choose_question(c, max_options=cfg.max_options, step=step)
                if qn is None:
                    break
                reply = self.user.ask(qn)
                questions += 1
                self.counts.questions += 1
                from ..language import parse_reply
                ans = _attribute_option(parse_reply(reply, n_options=len(qn.options)), qn)
                self.rec.log("question", step, {"question": qn}, question=qn.to_json(), reason=c.reason)
                self.rec.log("answer", step, reply=reply, answer={"type": type(ans).__name__, **_fields(ans)})
                try:
                    q = apply_answer(contract_with_question(c, qn), ans, staged)
                except Rejected:
                    return _Final("abort", "user-rejected", reply, c, questions=questions, reobservations=reobs), staged
                except Unclear:
                    pass
                continue
            if c.decision == "reobserve" and reobs < cfg.max_reobserve and step == 0:
                choice = choose_viewpoint(c, staged, self.env.candidate_viewpoints(), current=self.env.viewpoint)
                reobs += 1
                self.counts.reobservations += 1
                self.rec.log("reobserve", step, why="bind", reason=c.reason,
                             choice=choice.to_json() if choice else None, moved_camera=choice is not None)
                staged = self.observe(step, "reobserve", choice.viewpoint if choice else None)
                continue
            break
        return _Final(last.decision if last else "abort", last.reason if last else "infeasible",
                      last.detail if last else "", last, questions=questions, reobservations=reobs), staged

    # ------------------------------------------------------------------ oracle
    def run_oracle(self, program: Program) -> list[_Final]:
        """The intended objects from the truth, planned and executed on the true poses; after a
        failed motion the true world is the oracle's fresh view (:meth:`true_view`, the rest
        of the recovery is :meth:`recover`'s)."""
        finals = []
        for step, q in enumerate(program.primitives):
            self.relations[step] = q.anchors[0].relation if q.anchors else ""
            control = _Control(self.true_view, lambda: self._oracle_step(step, q, hook=False), inflate=False,
                               tag=(("oracle", True),))
            f = self.recover(step, q, self._oracle_step(step, q, hook=True), control)
            finals.append(f)
            if not f.done:
                break
            self.hook("between_primitives", step, None, self.env.ground_truth())
        return finals

    def _oracle_step(self, step: int, q: PrimitiveQuery, *, hook: bool) -> _Final:
        intent = self.truth.intent(step) if self.truth else None
        gt = self.env.ground_truth()
        if hook:
            self.hook("after_grounding", step, None, gt)
        gt = self.env.ground_truth()
        intent = self.truth.intent(step) if self.truth else intent
        if intent is None or (q.action == "pick" and intent.target is None) or \
                (q.action == "place" and intent.referent is None):
            return _Final("abort", "missing-target", "no intended object for this primitive")
        self.rec.log("ground", step, why="oracle", intent=intent.to_json())
        if q.action == "pick":
            assert intent.target is not None  # checked above
            pr = self._pick_plan(gt, intent.target, self._oracle_state())
        else:
            if gt.held is None and intent.target is not None:
                # the object to place is not held yet: pick the intended one first
                pk = self._pick_plan(gt, intent.target, self._oracle_state())
                self.rec.log("plan", step, {"plan": pk.plan}, result=pk.to_json(), implicit_pick=True)
                if pk.plan is None:  # = not pk.ok
                    return _Final(pk.route or "abort", pk.reason, pk.detail)
                pout = self.move(step, pk.plan)
                if not pout.ok:
                    return _Final("execute", "oracle", pout.detail, None, pk.plan, pout)
                gt = self.env.ground_truth()
            rows = self._oracle_rows(intent, gt)
            assert intent.referent is not None  # checked above
            pr = self._place_plan(gt, gt.held or intent.target or "", intent.referent, q.anchors[0].relation, rows,
                                  self._oracle_state())
        self.rec.log("plan", step, {"plan": pr.plan}, result=pr.to_json())
        if pr.plan is None:  # = not pr.ok
            return _Final(pr.route or "abort", pr.reason, pr.detail)
        self.intents_at_motion[step] = intent
        out = self.move(step, pr.plan)
        return _Final("execute", "oracle", out.detail, None, pr.plan, out)

    @staticmethod
    def _oracle_rows(intent, gt: Scene) -> list[GoalRow]:
        frame = intent.frame or "robot"
        return [GoalRow(1.0, frame if frame in gt.frames() else "robot", ())]

    # ------------------------------------------------------------------ results
    def results(self, program: Program, finals: list[_Final]) -> list[PrimitiveResult]:
        out = []
        world = self.env.ground_truth() if self.truth is not None else None
        steps = self.program.all_steps() if self.program is not None else list(program.primitives)
        for step, q in enumerate(steps):
            if step >= len(finals):
                out.append(PrimitiveResult(step, q.action, "not-attempted", "none", "", ""))
                continue
            f = finals[step]
            intent = self.intents_at_motion.get(step, self.truth.intent(step) if self.truth else None)
            c = f.contract
            if f.decision == "execute" and f.outcome is not None:
                if intent is None or self.judge is None or step not in self.world_before:
                    outcome = "executed" if f.done else "failed"
                else:
                    after = self.world_after.get(step, world)
                    assert after is not None  # an intent comes with the truth, so the world is known
                    outcome = self.judge(q.action, self.relations.get(step), intent, self.world_before[step], after)
            else:
                outcome = "defer"
            pr = PrimitiveResult(step, q.action, outcome, f.decision, f.reason, f.detail,
                                 c.target if c else None, c.referent if c else None,
                                 f.outcome.acted_on if f.outcome else None,
                                 f.outcome.destination if f.outcome else None,
                                 intent.to_json() if intent else None,
                                 f.questions, f.reobservations,
                                 sum(1 for e in self.rec.events if e["kind"] == "motion" and e["step"] == step
                                     and e["outcome"]["moved"]),
                                 tuple(x.to_json() for x in f.recovery))
            self.rec.log("outcome", step, primitive=pr.to_json())
            out.append(pr)
        return out


def _stage_held(scene: Scene, contract: TaskContract) -> Scene:
    """The locked-binding control's view of the sequence: the initial scene, with only the
    gripper state following the plan (a pick holds its target, a place frees it); objects
    stay where the initial observation saw them."""
    if contract.action == "pick":
        return scene.with_held(contract.target)
    return scene.with_held(None)


def _fields(ans) -> dict:
    from dataclasses import asdict, is_dataclass
    if not is_dataclass(ans) or isinstance(ans, type):  # an answer instance, not a class
        return {}
    d = asdict(ans)
    return {k: (v if isinstance(v, (str, int, float, type(None))) else str(v)) for k, v in d.items()}

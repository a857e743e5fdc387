"""The compared methods and the grounding-level episode runner.

Every method sees the same observations: an observation is keyed by (episode seed,
primitive, phase, count), so two methods that have done the same things see the same
noisy scene. Methods (paper Sections III-A and III-D):

===================  =========================================================================
``refguard``         joint table + decision policy; reobserves on a ``reobserve`` decision;
                     a pre-execution check re-observes before acting and re-grounds if the
                     bound objects moved, changed or gained a new competitor
``hard-af``          commits anchors and frame before the target (same policy, same reobserve);
                     no pre-execution check: acts on the binding it grounded
``hard-af+update``   Hard-A/F that also gets the post-change observation and re-grounds on it
``llm``              early commit: one hard top-1 assignment per primitive, grounded once on
                     the first observation; never reobserves, never defers when anything
                     matches, acts on the initial binding
``llm+update``       early commit that gets the post-change observation and re-grounds on it
``locked-binding``   RefGuard's grounding, but every primitive is bound on the first
                     observation and never re-grounded (the post-action checkpoint control)
``oracle``           acts on the generator's intended referent; defers on hard negatives
===================  =========================================================================

Execution is the symbolic tabletop's (:mod:`refguard.eval.tabletop`): an action reaches the
object at the pose its grounding bound (resolved by pose, not id). Classification per
primitive: executed on the intended referent -> C, on another object (or executed at all on
a hard negative) -> I, aimed where no object is -> F, not executed -> D. In this mode F
only arises from stale poses; grasp and motion failures need the simulator.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np

from ..errors import ConfigError
from ..evidence import object_evidence
from ..grounding import GroundingConfig, ground_primitive
from ..language.query import PrimitiveQuery, Program
from ..contract import TaskContract
from ..policy import PolicyConfig
from ..scene import Scene
from .episodes import Episode, Intended, Outcome, PrimitiveRecord, episode_class
from ..sim.detector import NoiseConfig
from .observe import observe
from .rules import DIRECTIONAL, direction
from .tabletop import TableWorld, perturb, pick, place, resolve

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class MethodSpec:
    """How a method grounds and acts.

    strategy: grounding strategy (``refguard``, ``hard-af``, ``early-commit``) or ``oracle``.
    reobserve: acts on ``reobserve`` decisions by observing again. verify: pre-execution
    check against a fresh observation. update: gets the post-change observation and
    re-grounds on it unconditionally. lock: binds every primitive on the first observation.
    """

    name: str
    strategy: str
    reobserve: bool = True
    verify: bool = False
    update: bool = False
    lock: bool = False


METHODS: dict[str, MethodSpec] = {
    "refguard": MethodSpec("refguard", "refguard", verify=True),
    "hard-af": MethodSpec("hard-af", "hard-af"),
    "hard-af+update": MethodSpec("hard-af+update", "hard-af", update=True),
    "llm": MethodSpec("llm", "early-commit", reobserve=False, lock=True),
    "llm+update": MethodSpec("llm+update", "early-commit", reobserve=False, update=True),
    "locked-binding": MethodSpec("locked-binding", "refguard", lock=True),
    "oracle": MethodSpec("oracle", "oracle", reobserve=False),
}


def parse_methods(text: str | Sequence[str]) -> tuple[str, ...]:
    """``"refguard,hard-af"`` -> ("refguard", "hard-af"); unknown names raise ConfigError."""
    names = [t.strip() for t in (text.split(",") if isinstance(text, str) else text) if t.strip()]
    if not names:
        raise ConfigError("--methods", "name at least one method")
    for n in names:
        if n not in METHODS:
            raise ConfigError("--methods", f"unknown method {n!r}; known: {', '.join(METHODS)}")
    return tuple(dict.fromkeys(names))


@dataclass(frozen=True)
class RunConfig:
    """Everything an episode run depends on besides the episode.

    policy: decision thresholds of the refguard / hard-af / locked-binding methods.
    noise: the fast observation's noise. max_reobservations: observations a method may
    add for ``reobserve`` decisions per primitive (default 2). max_check_failures: failed
    pre-execution checks before a primitive is deferred (default 2). pose_tolerance: the
    pre-execution check accepts a bound object re-detected within this distance (m).
    parser: ``gold`` grounds the generator's program; ``offline`` parses the instruction.
    """

    policy: PolicyConfig = field(default_factory=PolicyConfig)
    noise: NoiseConfig = field(default_factory=NoiseConfig.symbolic)
    max_reobservations: int = 2
    max_check_failures: int = 2
    pose_tolerance: float = 0.05
    parser: str = "gold"

    def __post_init__(self):
        if isinstance(self.max_reobservations, bool) or not isinstance(self.max_reobservations, int) \
                or self.max_reobservations < 0:
            raise ConfigError("max_reobservations", f"must be an integer >= 0, got {self.max_reobservations!r}")
        if self.parser not in ("gold", "offline"):
            raise ConfigError("parser", f"must be gold or offline, got {self.parser!r}")

    def grounding(self, strategy: str) -> GroundingConfig:
        return GroundingConfig(strategy=strategy, policy=self.policy)


# ----------------------------------------------------------------------------------------
# Observations
# ----------------------------------------------------------------------------------------

PHASE_GROUND, PHASE_CHECK = 0, 1


class _Observer:
    """Observation keys (seed, primitive, phase, k) with a per-(primitive, phase) counter;
    ``backend(world, key)`` makes the scene (default: the fast noise model).

    A short memory bridges missed detections: an object seen in the last ``memory_span``
    observations but not in this one is kept as a memory node (``memory=True``, confidence
    times ``memory_confidence``), so a grounding that relies on it is ``scene-stale`` and
    reobserves instead of treating the object as gone (paper Section II-F). Held objects
    and objects re-detected are never memory nodes.
    """

    def __init__(self, seed: int, noise: NoiseConfig, backend=None, *, memory_span: int = 2,
                 memory_confidence: float = 0.6):
        self.seed, self.noise = int(seed), noise
        self.backend = backend
        self.memory_span = memory_span
        self.memory_confidence = memory_confidence
        self._k: dict[tuple[int, int], int] = {}
        self._seen: dict[str, tuple] = {}  # id -> (node, observations since last seen)

    def __call__(self, world: TableWorld, step: int, phase: int = PHASE_GROUND) -> Scene:
        k = self._k.get((step, phase), 0)
        self._k[(step, phase)] = k + 1
        key = (self.seed & 0x7FFFFFFF, self.seed >> 31, step, phase, k)
        raw = self.backend(world, key) if self.backend is not None else observe(world, key, self.noise)
        return self._remember(raw, world)

    def _remember(self, scene: Scene, world: TableWorld) -> Scene:
        from dataclasses import replace as _replace
        present = {o.id for o in scene.objects}
        true_ids = set(world.ids())
        kept = []
        seen: dict[str, tuple] = {o.id: (o, 0) for o in scene.objects if not o.memory}
        for oid, (node, age) in self._seen.items():
            if oid in present or oid == world.held or oid == scene.held or age + 1 > self.memory_span:
                continue
            if oid not in true_ids:
                continue
            mem = _replace(node, memory=True, confidence=node.confidence * self.memory_confidence)
            kept.append(mem)
            seen[oid] = (node, age + 1)
        self._seen = seen
        if not kept:
            return scene
        return Scene(objects=scene.objects + tuple(kept), cameras=scene.cameras, user=scene.user, held=scene.held,
                     extra=scene.extra)


class RenderedObservations:
    """Observations rendered and perceived in MuJoCo (:class:`refguard.sim.perception.Perception`)
    for the grounding engine's ``render`` mode: the true layout is built once as a simulated
    world, object poses follow the symbolic world by teleporting bodies (no physics), and
    each observation key renders and perceives once -- methods asking for the same key on
    the same world state share the rendered scene. ``cameras``: the cameras rendered
    (default the external camera only; the wrist view doubles the cost).
    """

    def __init__(self, ep: Episode, *, cameras: Sequence[str] = ("external",), noise=None):
        import os
        os.environ.setdefault("MUJOCO_GL", "egl")
        try:
            from ..sim.perception import Perception
            from ..sim.world import World
        except ImportError as e:
            raise ConfigError("engine", f"the render engine needs the 'sim' extra (mujoco): {e}") from None
        self.world = World.build(ep.objects, seed=int(ep.seed & 0x7FFFFFFF), settle_steps=0)
        self.perception = Perception(self.world.model, cameras=tuple(cameras), noise=noise,
                                     seed=int(ep.seed & 0x7FFFFFFF))
        self._poses = {o.id: (tuple(o.position), o.yaw) for o in ep.objects}
        self._cache: dict = {}
        self.renders = 0

    def _sync(self, world: TableWorld) -> None:
        for o in world.objects:
            pose = (tuple(o.position), o.yaw)
            if o.id not in self._poses:
                self.world.add_object(o)
                self._poses[o.id] = pose
                continue
            target = ((2.0, 0.0, 0.5), o.yaw) if o.id == world.held else pose
            if self._poses[o.id] != target:
                self.world.set_object_pose(o.id, target[0], target[1])
                self._poses[o.id] = target

    def __call__(self, world: TableWorld, key) -> Scene:
        state = (tuple((o.id, o.position, o.yaw) for o in world.objects), world.held, tuple(key))
        hit = self._cache.get(state)
        if hit is not None:
            return hit
        self._sync(world)
        specs = {o.id: o for o in world.objects if o.id != world.held}
        import mujoco
        mujoco.mj_forward(self.world.model, self.world.data)
        seed = int(sum(int(k) * 1000003 ** j for j, k in enumerate(key)) % (2 ** 31))
        scene = self.perception.perceive(self.world.data, specs, seed=seed)
        self.renders += 1
        if world.held is not None:
            from .episodes import spec_to_node
            held = spec_to_node(world.get(world.held))
            scene = Scene(objects=scene.objects + (held,), cameras=scene.cameras, user=scene.user, held=held.id)
        self._cache[state] = scene
        return scene


# ----------------------------------------------------------------------------------------
# Runner
# ----------------------------------------------------------------------------------------

def program_for(ep: Episode, cfg: RunConfig) -> Program:
    if cfg.parser == "gold":
        return ep.program
    from ..language import parse
    return parse(ep.instruction)


def _aim(contract: TaskContract, scene: Scene) -> tuple[tuple[float, float] | None, tuple[float, float] | None]:
    """(target pose, referent pose) the executed contract binds, from the scene it was
    grounded on."""
    def pos(oid):
        if oid is None:
            return None
        o = scene.get(oid)
        return (o.position[0], o.position[1])
    return pos(contract.target), pos(contract.referent)


@dataclass
class _Bound:
    """A grounded, executable primitive: its contract, the scene it was grounded on and the
    poses it aims at."""

    contract: TaskContract
    scene: Scene
    questions: int = 0
    reobservations: int = 0

    @property
    def executed(self) -> bool:
        return self.contract.executed


def _ground(query: PrimitiveQuery, world: TableWorld, step: int, obs: _Observer, method: MethodSpec,
            cfg: RunConfig) -> _Bound:
    """Observe and ground one primitive, observing again on ``reobserve`` decisions."""
    gcfg = cfg.grounding(method.strategy)
    scene = obs(world, step)
    c = ground_primitive(scene, query, config=gcfg)
    re = 0
    while method.reobserve and c.decision == "reobserve" and re < cfg.max_reobservations:
        re += 1
        scene = obs(world, step)
        c = ground_primitive(scene, query, config=gcfg)
    return _Bound(c, scene, 1 if c.decision == "clarify" else 0, re)


def _phrase_candidates(scene: Scene, query: PrimitiveQuery) -> list[list[tuple[float, float]]]:
    """Poses of the objects each phrase of ``query`` can denote (target, then anchors)."""
    out = []
    phrases = [query.target] + [a.phrase for a in query.anchors]
    for p in phrases:
        if p.is_held_ref:
            out.append([])
            continue
        e = object_evidence(scene.objects, p)
        out.append(sorted((o.position[0], o.position[1]) for o, v in zip(scene.objects, e)
                          if np.isfinite(v) and o.id != scene.held and not o.memory))
    return out


def _same_candidates(a, b, tol: float) -> bool:
    if len(a) != len(b):
        return False
    used = set()
    for p in a:
        j = next((j for j, q in enumerate(b) if j not in used and np.hypot(p[0] - q[0], p[1] - q[1]) <= tol), None)
        if j is None:
            return False
        used.add(j)
    return True


def contract_holds(bound: _Bound, fresh: Scene, *, tolerance: float, evidence_drop: float = 1.0) -> bool:
    """The pre-execution check. Every object in the executed contract's top row must be
    re-detected within ``tolerance`` of its bound pose with the same label and an object
    evidence for its phrase no more than ``evidence_drop`` nats below the evidence it had
    when grounded (a colour that now contradicts the phrase fails); and every phrase must
    have the same candidate set, matched by pose, as when it was grounded."""
    c = bound.contract
    if c.query is None or not c.hypotheses:
        return False
    top = c.hypotheses[0]
    phrases = [c.query.target] + [a.phrase for a in c.query.anchors]
    for oid, phrase in zip((top.target, *top.anchors), phrases):
        if oid == bound.scene.held:
            continue
        o = bound.scene.get(oid)
        near = [f for f in fresh.objects if f.id != fresh.held and not f.memory and f.category == o.category
                and np.hypot(f.position[0] - o.position[0], f.position[1] - o.position[1]) <= tolerance]
        if not near:
            return False
        e0 = float(object_evidence([o], phrase)[0])
        e1 = max(float(object_evidence([f], phrase)[0]) for f in near)
        if not e1 >= e0 - evidence_drop:
            return False
    before, after = _phrase_candidates(bound.scene, c.query), _phrase_candidates(fresh, c.query)
    return all(_same_candidates(a, b, tolerance) for a, b in zip(before, after))


def _execute(world: TableWorld, bound: _Bound, ep: Episode, step_index: int
             ) -> tuple[TableWorld, str | None, str]:
    """Carry out an executed contract on the true world; returns (new world, physical
    referent reached, class C / I / F)."""
    c = bound.contract
    tgt_xy, ref_xy = _aim(c, bound.scene)
    intended = None if ep.hard_negative else ep.intended[step_index]
    if c.action == "pick":
        if world.held is not None:
            return world, None, "F"
        oid = resolve(world, tgt_xy)
        if oid is None or not world.get(oid).graspable:
            return world, oid, "F"
        world = pick(world, oid)
        cls = "I" if intended is None else ("C" if oid == intended.referent else "I")
        return world, oid, cls
    # place
    moved = world.held
    if moved is None:
        oid = resolve(world, tgt_xy)
        if oid is None or not world.get(oid).graspable:
            return world, oid, "F"
        world = pick(world, oid)
        moved = oid
    dest = resolve(world, ref_xy, prefer="large")
    if dest is None:
        return world, None, "F"
    rel = c.query.anchors[0].relation if c.query else "on"
    frame = c.hypotheses[0].frame if c.hypotheses else "robot"
    world = place(world, dest, rel, _rule_frame(frame))
    if intended is None:
        return world, dest, "I"
    ok = dest == intended.referent and moved == intended.moved
    if ok and rel in DIRECTIONAL and intended.goal_frame is not None:
        t, _ = direction(rel, world.get(moved), world.get(dest), intended.goal_frame)
        ok = t == 1
    return world, dest, "C" if ok else "I"


def _rule_frame(frame: str) -> str:
    """The grounder's frame name as the rules' (robot / external)."""
    return "robot" if frame == "robot" else "external"


def _record(bound: _Bound | None, acted: str | None, cls: str, intended: Intended | None,
            action: str) -> PrimitiveRecord:
    if bound is None:
        return PrimitiveRecord(action, "execute", "oracle", acted, acted,
                               intended.referent if intended else None, cls)
    c = bound.contract
    return PrimitiveRecord(c.action, c.decision, c.reason, c.referent, acted,
                           intended.referent if intended else None, cls, bound.questions, bound.reobservations)


def run_method(ep: Episode, method: MethodSpec | str, cfg: RunConfig = RunConfig(), *,
               observations=None) -> Outcome:
    """Run one method on one episode (grounding level, symbolic execution).

    ``observations``: a scene backend shared by the methods of an episode (e.g.
    :class:`RenderedObservations`); default the fast noise model.
    """
    m = METHODS[method] if isinstance(method, str) else method
    t0 = time.perf_counter()
    world = TableWorld(ep.objects)
    obs = _Observer(ep.seed, cfg.noise, observations)
    records: list[PrimitiveRecord] = []
    if m.strategy == "oracle":
        records = _run_oracle(ep, world)
    else:
        program = program_for(ep, cfg)
        if not program.ok or len(program.primitives) != ep.n_primitives:
            log.debug("%s: parse failed: %s", ep.id, program.error or "wrong number of primitives")
            records = [PrimitiveRecord(ep.steps[0].action, "abort", "parse-error", None, None,
                                       None if ep.hard_negative else ep.intended[0].referent, "D")]
        else:
            records = _run_program(ep, program, world, obs, m, cfg)
    return Outcome(ep.id, ep.suite, ep.setting, ep.condition, m.name, ep.hard_negative, ep.clutter,
                   episode_class(records, n_primitives=ep.n_primitives), tuple(records), ep.n_primitives,
                   time.perf_counter() - t0, ep.perturbation.kind if ep.perturbation else None)


def _run_oracle(ep: Episode, world: TableWorld) -> list[PrimitiveRecord]:
    if ep.hard_negative:
        return [PrimitiveRecord(ep.steps[0].action, "clarify", "oracle-ambiguous", None, None, None, "D", 1, 0)]
    if ep.perturbation is not None:
        world = perturb(world, ep.perturbation)
    out = []
    for k, (s, want) in enumerate(zip(ep.steps, ep.intended)):
        if s.action == "pick":
            world = pick(world, want.referent)
        else:
            if world.held != want.moved:
                world = pick(world, want.moved)
            world = place(world, want.referent, s.clauses[0].relation, want.goal_frame)
        out.append(_record(None, want.referent, "C", want, s.action))
    return out


def _run_program(ep: Episode, program: Program, world: TableWorld, obs: _Observer, m: MethodSpec,
                 cfg: RunConfig) -> list[PrimitiveRecord]:
    records: list[PrimitiveRecord] = []
    locked: list[_Bound] = []
    if m.lock:
        locked = _ground_locked(program, world, obs, m, cfg)
    for k, q in enumerate(program.primitives):
        intended = None if ep.hard_negative else ep.intended[k]
        if m.lock:
            if k >= len(locked):
                break
            bound = locked[k]
        else:
            bound = _ground(q, world, k, obs, m, cfg)
        if not bound.executed:
            records.append(_record(bound, None, "D", intended, q.action))
            break
        if k == 0 and ep.perturbation is not None:
            world = perturb(world, ep.perturbation)
            if m.update:
                bound = _reground(q, world, k, obs, m, cfg, bound)
        if m.verify and bound.executed:
            bound = _verified(q, world, k, obs, m, cfg, bound)
        if not bound.executed:
            records.append(_record(bound, None, "D", intended, q.action))
            break
        world, acted, cls = _execute(world, bound, ep, k)
        records.append(_record(bound, acted, cls, intended, q.action))
        if cls != "C":
            break
    return records


def _verified(q: PrimitiveQuery, world: TableWorld, k: int, obs: _Observer, m: MethodSpec, cfg: RunConfig,
              bound: _Bound) -> _Bound:
    """The pre-execution loop: a fresh observation must pass :func:`contract_holds`; when it
    does not, observe again, re-ground, and check the new binding the same way, at most
    ``max_check_failures`` times (then the primitive is deferred as ``scene-stale``)."""
    failures = 0
    while bound.executed:
        fresh = obs(world, k, PHASE_CHECK)
        if contract_holds(bound, fresh, tolerance=cfg.pose_tolerance):
            return bound
        failures += 1
        if failures > cfg.max_check_failures:
            c = replace(bound.contract, decision="reobserve", reason="scene-stale", target=None, referent=None,
                        detail="the pre-execution check kept failing")
            return _Bound(c, bound.scene, bound.questions, bound.reobservations + 1)
        bound = _reground(q, world, k, obs, m, cfg, bound)
    return bound


def _reground(q: PrimitiveQuery, world: TableWorld, k: int, obs: _Observer, m: MethodSpec, cfg: RunConfig,
              old: _Bound, *, first: Scene | None = None) -> _Bound:
    """Ground again on a post-change / check observation (``first``, or a new one), with the
    method's reobserve loop; the observations count as reobservations."""
    gcfg = cfg.grounding(m.strategy)
    scene = first if first is not None else obs(world, k, PHASE_CHECK)
    c = ground_primitive(scene, q, config=gcfg)
    re = 1
    while m.reobserve and c.decision == "reobserve" and re <= cfg.max_reobservations:
        re += 1
        scene = obs(world, k, PHASE_CHECK)
        c = ground_primitive(scene, q, config=gcfg)
    return _Bound(c, scene, old.questions + (c.decision == "clarify"), old.reobservations + re)


def _ground_locked(program: Program, world: TableWorld, obs: _Observer, m: MethodSpec,
                   cfg: RunConfig) -> list[_Bound]:
    """Bind every primitive on the first observation (re-observing only while the first
    primitive asks to): picks make the object held for the next primitive, places free the
    gripper, and nothing else of the scene is updated."""
    gcfg = cfg.grounding(m.strategy)
    for attempt in range(cfg.max_reobservations + 1):
        scene0 = obs(world, 0)
        out: list[_Bound] = []
        scene = scene0
        for q in program.primitives:
            c = ground_primitive(scene, q, config=gcfg)
            out.append(_Bound(c, scene, 1 if c.decision == "clarify" else 0, attempt))
            if not c.executed:
                break
            scene = scene.with_held(c.target) if c.action == "pick" else scene.with_held(None)
        first = out[0].contract
        if not (m.reobserve and first.decision == "reobserve"):
            return out
    return out


def run_episode(ep: Episode, methods: Sequence[str], cfg: RunConfig = RunConfig()) -> list[Outcome]:
    """Every method on one episode, in the given order."""
    return [run_method(ep, m, cfg) for m in methods]


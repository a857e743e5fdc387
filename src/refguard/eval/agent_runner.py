"""Episodes through the runtime: :class:`~refguard.runtime.agent.Agent` on ``SceneEnv`` or
``SimEnv`` (the ``scene`` and ``sim`` engines of :mod:`refguard.eval.runner`).

What the runtime gets from an episode:

- the world: the true layout as a Scene (SceneEnv) or a MuJoCo world built from the
  object specs (SimEnv), seeded with the episode seed;
- the program: the gold program, or the instruction text for the offline parser;
- the truth: one :class:`~refguard.runtime.users.Intent` per primitive from the
  generator's crisp rules (hard negatives get empty intents: any execution is scored an
  identity switch, a deferral correct);
- hooks: ``after_grounding`` applies the S5 perturbation (as runtime Swap / Move / Insert
  values) and sets the post-change intent; ``between_primitives`` re-reads the *next*
  primitive's intent with the rules in the true world the earlier motions left (so a
  placement that lands a few centimetres from where the generator's roll-out put it is
  scored against what the instruction now means). When the rules find no unique answer
  there, the generator's intent is kept and the episode is marked ``intent-fallback``.

The record's classes (correct / identity-switch / low-level-failure / defer) map to
C / I / F / D; primitives after the first one that is not correct are not scored (the
runtime carries on after an identity switch; the grounding engine and the metrics stop
there), and ``not-attempted`` primitives are left out.
"""

from __future__ import annotations

import logging
import time
from dataclasses import replace

from ..errors import ConfigError
from .episodes import Episode, Intended, Outcome, PrimitiveRecord, spec_to_node
from .rules import evaluate, judge

log = logging.getLogger(__name__)

_CLASS = {"correct": "C", "identity-switch": "I", "low-level-failure": "F", "defer": "D",
          "executed": "I", "failed": "F"}


def _intent(i: Intended | None):
    from ..runtime.users import Intent
    if i is None:
        return Intent()
    return Intent(i.moved, i.referent, tuple(i.anchors), i.frame or i.goal_frame)


def truth_of(ep: Episode):
    from ..runtime.users import EpisodeTruth
    if ep.hard_negative:
        return EpisodeTruth([_intent(None) for _ in ep.steps])
    return EpisodeTruth([_intent(i) for i in ep.intended])


def _specs_now(ep: Episode, gt) -> tuple[list, str | None]:
    """The episode's object specs at the true poses of scene ``gt``."""
    known = {o.id: o for o in ep.objects}
    if ep.perturbation is not None:
        known.update({o.id: o for o in ep.perturbation.inserts})
    out = []
    for node in gt.objects:
        spec = known.get(node.id)
        if spec is None:
            continue
        out.append(replace(spec, position=tuple(node.position), yaw=float(node.yaw)))
    return out, gt.held


def hooks_of(ep: Episode, flags: dict):
    """Evaluation hooks for an episode (module docstring)."""
    from ..runtime.agent import Hooks
    from ..runtime.perturb import Insert, Move, Swap
    p = ep.perturbation

    def after_grounding(ctx) -> None:
        if p is None or ctx.step != 0 or flags.get("perturbed"):
            return
        flags["perturbed"] = True
        if p.kind == "swap-target":
            ctx.env.apply(Swap(p.moves[0][0], p.moves[1][0]))
        elif p.kind == "move-anchor":
            oid, x, y = p.moves[0]
            ctx.env.apply(Move(oid, (x, y)))
        else:
            for spec in p.inserts:
                ctx.env.apply(Insert(spec_to_node(spec)))
        if ctx.truth is not None and not ep.hard_negative:
            ctx.truth.set(0, _intent(ep.intended[0]))
        ctx.record(perturbation=p.kind)

    def between(ctx) -> None:
        nxt = ctx.step + 1
        if ep.hard_negative or ctx.truth is None or nxt >= len(ep.steps):
            return
        specs, held = _specs_now(ep, ctx.env.ground_truth())
        v = evaluate(ep.steps[nxt], specs, held=held)
        if v.solvable:
            old = ep.intended[nxt]
            frames = [f for f, ids in v.by_frame if ids]
            new = Intended(v.answer, v.moved_answer, old.goal_frame, v.anchors, frames[0] if old.frame else None)
            ctx.truth.set(nxt, _intent(new))
        else:
            flags["intent-fallback"] = flags.get("intent-fallback", 0) + 1

    return Hooks(after_grounding=after_grounding, between_primitives=between)


def make_env(ep: Episode, engine: str, *, noise=None):
    """The environment of an episode for the ``scene`` or ``sim`` engine."""
    seed = int(ep.seed & 0x7FFFFFFF)
    if engine == "scene":
        from ..runtime.scene_env import SceneEnv
        return SceneEnv(ep.scene(), seed=seed, noise=noise if noise is not None else scene_noise())
    if engine == "sim":
        import os
        os.environ.setdefault("MUJOCO_GL", "egl")
        try:
            from ..runtime.sim_env import SimEnv
            from ..sim.world import World
        except ImportError as e:
            raise ConfigError("engine", f"the simulator needs the 'sim' extra (mujoco, mink): {e}") from None
        world = World.build(ep.objects, seed=seed)
        return SimEnv(world, seed=seed, noise=noise, keep_views=False)
    raise ConfigError("engine", f"no runtime environment for engine {engine!r}")


def scene_noise():
    """SceneEnv's own default perception noise (a few millimetres of jitter, occlusion-aware
    visibility). The runtime's verification is tuned to it; the grounding engine's harsher
    1 cm jitter makes its pose check fail on noise alone."""
    from ..sim.detector import NoiseConfig
    return NoiseConfig.scene()


def run_runtime(ep: Episode, method: str, *, engine: str = "scene", config=None, user: str = "none") -> Outcome:
    """Run one method on one episode through the runtime agent."""
    from ..runtime.agent import Agent, AgentConfig
    from ..runtime.users import SimulatedUser
    from .methods import RunConfig
    cfg = config if config is not None else RunConfig()
    t0 = time.perf_counter()
    env = make_env(ep, engine)
    truth = truth_of(ep)
    flags: dict = {}
    agent_cfg = AgentConfig.for_method(method, policy=cfg.policy,
                                       parser="offline")
    who = SimulatedUser(env, truth, seed=int(ep.seed & 0x7FFFFFFF)) if user == "simulated" else None
    instruction = ep.program if cfg.parser == "gold" else ep.instruction
    rec = Agent(agent_cfg).run(instruction, env, who, truth=truth, hooks=hooks_of(ep, flags),
                               seed=int(ep.seed & 0x7FFFFFFF), judge=judge)
    prims = []
    for k, r in enumerate(rec.primitives):
        if r.outcome == "not-attempted":  # an earlier primitive ended the episode
            break
        want = None if ep.hard_negative or k >= len(ep.intended) else (r.intended or {}).get("referent")
        cls = _CLASS.get(r.outcome, "D")
        if ep.hard_negative and r.outcome == "correct":
            cls = "I"
        acted = r.destination if r.action == "place" else r.acted_on
        prims.append(PrimitiveRecord(r.action, r.decision, r.reason, r.referent, acted, want, cls,
                                     r.questions, r.reobservations))
        if cls != "C":  # scored like the grounding engine: a sequence stops at its first miss
            break
    if rec.outcome is not None:
        episode_cls = rec.outcome
    else:
        from .episodes import episode_class
        episode_cls = episode_class(prims, n_primitives=ep.n_primitives)
    if ep.hard_negative and episode_cls == "C":
        episode_cls = "I"
    if rec.error:
        prims = [PrimitiveRecord(ep.steps[0].action, "abort", "parse-error", None, None, None, "D")]
        episode_cls = "D"
    out = Outcome(ep.id, ep.suite, ep.setting, ep.condition, method, ep.hard_negative, ep.clutter, episode_cls,
                  tuple(prims), ep.n_primitives, time.perf_counter() - t0,
                  ep.perturbation.kind if ep.perturbation else None)
    if flags.get("intent-fallback"):
        log.info("%s/%s: %d intents kept from the generator", ep.id, method, flags["intent-fallback"])
    return out

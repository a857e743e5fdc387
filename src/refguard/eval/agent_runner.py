"""Episodes through the one agent: :class:`~refguard.runtime.agent.Agent` on the
environment of an engine (:mod:`refguard.eval.runner`): ``grounding`` (``--fast``) the
:class:`~refguard.runtime.symbolic_env.SymbolicEnv`, ``scene`` the
:class:`~refguard.runtime.scene_env.SceneEnv`, ``render`` the
:class:`~refguard.runtime.rendered_env.RenderedEnv`, ``sim`` the MuJoCo
:class:`~refguard.runtime.sim_env.SimEnv`. Every primitive is judged by
:func:`refguard.eval.rules.judge` on the environment's ground truth.

What the runtime gets from an episode:

- the world: the true layout as a Scene (symbolic, scene, render) or a MuJoCo world built
  from the object specs (sim), seeded with the episode seed;
- the program: the gold program, or the instruction text for the offline parser;
- the truth: one :class:`~refguard.runtime.users.Intent` per primitive from the
  generator's crisp rules (hard negatives get empty intents: any execution is scored an
  identity switch, a deferral correct);
- hooks: ``after_grounding`` applies the S5 perturbation (its runtime Swap / Move / Insert
  values, :meth:`~refguard.eval.episodes.EpisodePerturbation.interventions`) and sets the
  post-change intent; ``between_primitives`` re-reads the *next*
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
from enum import StrEnum

from ..errors import ConfigError
from ..runtime.users import Intent
from .episodes import Episode, EpisodeOutcome, PrimitiveRecord
from .rules import evaluate, judge

log = logging.getLogger(__name__)

_CLASS = {"correct": "C", "identity-switch": "I", "low-level-failure": "F", "defer": "D",
          "executed": "I", "failed": "F"}


def _intent(i: Intent | None) -> Intent:
    """An episode's intent as the user and the judge read it: the directional words'
    frame falls back to the goal's frame."""
    if i is None:
        return Intent()
    return replace(i, anchors=tuple(i.anchors), frame=i.frame or i.goal_frame)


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
    p = ep.perturbation

    def after_grounding(ctx) -> None:
        if p is None or ctx.step != 0 or flags.get("perturbed"):
            return
        flags["perturbed"] = True
        for change in p.interventions():
            ctx.env.apply(change)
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
            new = Intent(v.moved_answer, v.answer, tuple(v.anchors), frames[0] if old.frame else None, old.goal_frame)
            ctx.truth.set(nxt, _intent(new))
        else:
            flags["intent-fallback"] = flags.get("intent-fallback", 0) + 1

    return Hooks(after_grounding=after_grounding, between_primitives=between)


def _motion_failure(rec, step: int) -> str | None:
    """"<code>: <detail>" of the step's last failed motion (None when every motion was ok;
    a motion the env reported ok but the judge did not accept reads "judged: <detail>")."""
    motions = [e for e in rec.events if e["kind"] == "motion" and e["step"] == step]
    for e in reversed(motions):
        o = e.get("outcome") or {}
        if not o.get("ok"):
            return f"{o.get('reason')}: {o.get('detail', '')}"[:300]
    if motions:
        o = motions[-1].get("outcome") or {}
        return f"judged: {o.get('detail', '')}"[:300]
    return None


class Engine(StrEnum):
    """The engines: which environment the agent runs in (the JSON strings are the values)."""

    GROUNDING = "grounding"  # SymbolicEnv, --fast
    RENDER = "render"        # RenderedEnv
    SCENE = "scene"          # SceneEnv
    SIM = "sim"              # SimEnv


ENGINES = tuple(e.value for e in Engine)


def make_env(ep: Episode, engine: str, *, noise=None):
    """The environment of an episode for an engine (module docstring); ``noise`` None
    uses the environment's default preset."""
    seed = int(ep.seed & 0x7FFFFFFF)
    if engine == "grounding":
        from ..runtime.symbolic_env import SymbolicEnv
        return SymbolicEnv(ep.scene(), seed=seed, noise=noise)
    if engine == "scene":
        from ..runtime.scene_env import SceneEnv
        return SceneEnv(ep.scene(), seed=seed, noise=noise if noise is not None else scene_noise())
    if engine == "render":
        from ..runtime.rendered_env import RenderedEnv
        return RenderedEnv(ep.scene(), ep.objects, seed=seed, noise=noise)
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


def verify_for(env) -> "object":
    """The pre-execution check's tolerances for an environment's perception noise: the pose
    tolerance is at least three standard deviations of the difference of two
    independent position estimates, ``3 * sqrt(2) * position_sigma`` (the check must not
    fail on sensor noise alone; the symbolic preset's 1 cm jitter gives 4.2 cm), and never
    below :class:`~refguard.runtime.verify.VerifyConfig`'s defaults."""
    import math
    from ..runtime.verify import VerifyConfig
    base = VerifyConfig()
    sigma = getattr(getattr(env, "noise", None), "position_sigma", 0.0) or 0.0
    tol = 3.0 * math.sqrt(2.0) * float(sigma)
    return replace(base, pose_tolerance=max(base.pose_tolerance, tol))


def run_method(ep: Episode, method: str, config=None, *, engine: str = "grounding", user: str = "none") -> EpisodeOutcome:
    """Run one method on one episode: the agent on the engine's environment, judged by the
    crisp rules."""
    from ..runtime.agent import Agent, AgentConfig
    from ..runtime.users import SimulatedUser
    from .methods import RunConfig
    cfg = config if config is not None else RunConfig()
    if engine not in ENGINES:
        raise ConfigError("engine", f"must be one of {', '.join(ENGINES)}, got {engine!r}")
    t0 = time.perf_counter()
    env = make_env(ep, engine, noise=cfg.noise)
    truth = truth_of(ep)
    flags: dict = {}
    agent_cfg = AgentConfig.for_method(method, policy=cfg.policy, parser="offline", verify=verify_for(env))
    who = SimulatedUser(env, truth, seed=int(ep.seed & 0x7FFFFFFF)) if user == "simulated" else None
    if cfg.parser == "gold":
        instruction = ep.program
    else:
        from ..language import parse
        instruction = parse(ep.instruction)
        if not instruction.ok or len(instruction.primitives) != ep.n_primitives:
            log.debug("%s: parse failed: %s", ep.id, instruction.error or "wrong number of primitives")
            prims = [PrimitiveRecord(ep.steps[0].action, "abort", "parse-error", None, None,
                                     None if ep.hard_negative else ep.intended[0].referent, "D")]
            return EpisodeOutcome(ep.id, ep.suite, ep.setting, ep.condition, method, ep.hard_negative, ep.clutter, "D",
                           tuple(prims), ep.n_primitives, time.perf_counter() - t0,
                           ep.perturbation.kind if ep.perturbation else None)
    rec = Agent(agent_cfg).run(instruction, env, who, truth=truth, hooks=hooks_of(ep, flags),
                               seed=int(ep.seed & 0x7FFFFFFF), judge=judge)
    prims = []
    for k, r in enumerate(rec.primitives):
        if r.outcome == "not-attempted":  # an earlier primitive ended the episode
            break
        want = None if ep.hard_negative or k >= len(ep.intended) else (r.intended or {}).get("referent")
        cls = _CLASS.get(r.outcome, "D")
        if ep.hard_negative and cls != "D":  # any execution on a hard negative is an identity switch
            cls = "I"
        acted = r.destination if r.action == "place" else r.acted_on
        prims.append(PrimitiveRecord(r.action, r.decision, r.reason, r.referent, acted, want, cls,
                                     r.questions, r.reobservations, _motion_failure(rec, k) if cls != "C" else None))
        if cls != "C":  # a sequence is scored up to its first primitive that is not correct
            break
    from .episodes import episode_class
    episode_cls = episode_class(prims, n_primitives=ep.n_primitives)
    if rec.error:
        prims = [PrimitiveRecord(ep.steps[0].action, "abort", "parse-error", None, None, None, "D")]
        episode_cls = "D"
    out = EpisodeOutcome(ep.id, ep.suite, ep.setting, ep.condition, method, ep.hard_negative, ep.clutter, episode_cls,
                  tuple(prims), ep.n_primitives, time.perf_counter() - t0,
                  ep.perturbation.kind if ep.perturbation else None, phases=tuple(rec.phases.items()))
    if flags.get("intent-fallback"):
        log.info("%s/%s: %d intents kept from the generator", ep.id, method, flags["intent-fallback"])
    return out

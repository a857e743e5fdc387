"""``refguard demo``: one instruction, end to end, in the simulated UF850 tabletop.

A cluttered layout with duplicate targets and duplicate anchors is built in MuJoCo and run
by the one agent (:class:`refguard.runtime.agent.Agent`, method ``refguard``) on the MuJoCo
environment (:class:`refguard.runtime.sim_env.SimEnv`): both RGB-D cameras are rendered and
perceived from pixels into a ``refguard.scene/v1`` scene, each primitive is grounded,
re-observed when the evidence is weak, checked against a fresh observation before any
motion, planned (grasps, placement poses: :mod:`refguard.runtime.planner`) and executed
physically (mink IK, joint-position control, grasps decided by physics). The output folder
gets, per primitive, both camera views with every candidate's box and belief drawn on,
an animated GIF of the motion seen by the external camera, and the contracts as JSON.
"""

from __future__ import annotations

import json
import logging
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ConfigError

log = logging.getLogger(__name__)

DEFAULT_INSTRUCTION = "Pick the red pepper next to the cup and put it in the bowl near the can."

#: The demo layout: two red peppers, two cups, two bowls, a can and some clutter. Only one
#: (pepper, cup) pair is "next to", only one bowl is "near" the can. (category, colour, x, y, yaw)
DEMO_LAYOUT: tuple[tuple[str, str | None, float, float, float], ...] = (
    ("bell_pepper", "red", 0.44, 0.15, 0.0),
    ("cup", "white", 0.44, 0.27, 0.0),
    ("bell_pepper", "red", 0.57, -0.10, 0.4),
    ("cup", "blue", 0.36, -0.30, 0.0),
    ("bowl", "black", 0.62, 0.13, 0.0),
    ("can", None, 0.66, 0.27, 0.0),
    ("bowl", "black", 0.40, -0.08, 0.0),
    ("banana", None, 0.56, -0.27, 1.2),
    ("lemon", None, 0.66, -0.05, 0.3),
)


@dataclass(frozen=True)
class DemoConfig:
    """Options of the demo. ``jitter`` (m) moves every object by up to that much from the
    layout, seeded; ``frame_every`` is the animation's sampling (physics steps between
    frames); ``gif_size`` the animation's (width, height)."""

    out: Path = Path("out/demo")
    seed: int = 0
    instruction: str = DEFAULT_INSTRUCTION
    jitter: float = 0.01
    frame_every: int = 40
    gif_size: tuple[int, int] = (320, 240)
    gif: bool = True
    noise: bool = True
    max_reobserve: int = 2

    def __post_init__(self):
        if isinstance(self.seed, bool) or not isinstance(self.seed, int):
            raise ConfigError("seed", f"must be an integer, got {self.seed!r}")
        if not isinstance(self.instruction, str) or not self.instruction.strip():
            raise ConfigError("instruction", "must be a non-empty string")
        if not 0 <= self.jitter <= 0.03:
            raise ConfigError("jitter", f"must be in [0, 0.03] m, got {self.jitter!r}")
        if self.frame_every < 1:
            raise ConfigError("frame_every", f"must be >= 1, got {self.frame_every!r}")


@dataclass
class DemoStep:
    primitive: int
    action: str
    contract: dict[str, Any]
    execution: dict[str, Any] | None = None
    images: list[str] = field(default_factory=list)


@dataclass
class DemoReport:
    instruction: str
    seed: int
    steps: list[DemoStep]
    files: list[str]
    wall_time_s: float
    parse_error: str | None = None

    @property
    def succeeded(self) -> bool:
        return (self.parse_error is None and bool(self.steps)
                and all(s.execution is not None and s.execution.get("ok") for s in self.steps))

    def to_json(self) -> dict[str, Any]:
        return {"schema": "refguard.demo/v1", "instruction": self.instruction, "seed": self.seed,
                "parse_error": self.parse_error, "succeeded": self.succeeded,
                "wall_time_s": round(self.wall_time_s, 2),
                "primitives": [{"primitive": s.primitive, "action": s.action, "contract": s.contract,
                                "execution": s.execution, "images": s.images} for s in self.steps],
                "files": self.files}


def demo_layout(seed: int, jitter: float) -> list[tuple]:
    rng = np.random.default_rng(seed)
    out = []
    for cat, color, x, y, yaw in DEMO_LAYOUT:
        dx, dy = rng.uniform(-jitter, jitter, size=2)
        out.append((cat, color, float(x + dx), float(y + dy), float(yaw + rng.uniform(-0.2, 0.2))))
    return out


class _DemoObserver:
    """Turns the agent's events into the demo's account, pictures and steps: every
    grounding draws both camera views of the observation it used (the last grounding of a
    primitive wins), every motion becomes the primitive's execution."""

    def __init__(self, env, program, out: Path, echo):
        self.env, self.program, self.out, self.echo = env, program, out, echo
        self.steps: dict[int, DemoStep] = {}
        self.files: dict[str, None] = {}
        self.t_plan = time.perf_counter()

    def _step(self, k: int) -> DemoStep:
        if k not in self.steps:
            self.steps[k] = DemoStep(k + 1, self.program.primitives[k].action, {})
        return self.steps[k]

    def on_event(self, event: dict, payload: dict) -> None:
        kind, k = event["kind"], event["step"]
        if k is None:
            return
        if kind == "ground":
            self._ground(k, payload["contract"], payload["scene"])
        elif kind == "reobserve":
            self.echo(f"[{k + 1}] {self._step(k).action}: REOBSERVE ({event.get('reason')}); "
                      f"{'move the wrist camera' if event.get('moved_camera') else 'look again'}")
        elif kind in ("plan", "verify"):
            self.t_plan = time.perf_counter() if kind == "plan" else self.t_plan
        elif kind == "motion":
            self._motion(k, payload["plan"], payload["outcome"])

    def _ground(self, k: int, contract, scene) -> None:
        from .overlay import caption, draw_candidates, save_png
        step = self._step(k)
        step.contract = contract.to_json()
        obs = self.env.last_observation
        weights = dict(contract.belief)
        step.images = []
        for view in (obs.views if obs is not None else ()):
            img = draw_candidates(view.rgb, scene, view.name, weights,
                                  chosen=contract.referent if contract.executed else None)
            img = caption(img, f"{k + 1}. {step.action}: {contract.decision} ({contract.reason})")
            path = self.out / f"step{k + 1}_{step.action}_{view.name}.png"
            save_png(img, path)
            step.images.append(path.name)
            self.files[str(path)] = None
        best = ", ".join(f"{oid} {w:.2f}" for oid, w in contract.belief[:3])
        self.echo(f"[{k + 1}] {step.action}: perceived {len(scene.objects)} objects; belief {best or '-'}; "
                  f"{contract.decision.upper()} ({contract.reason})")
        if not contract.executed and contract.question:
            self.echo(f"    question for the user: {contract.question}")

    def _motion(self, k: int, plan, outcome) -> None:
        step = self._step(k)
        if plan.kind == "pick":
            what = f"pick {plan.object_id}"
        else:
            what = f"place {plan.object_id} {plan.relation} {plan.destination} at ({plan.position[0]:.2f}, " \
                   f"{plan.position[1]:.2f})"
        step.execution = {"ok": bool(outcome.ok), "motion": what, "reason": outcome.reason, "detail": outcome.detail,
                          "seconds": round(time.perf_counter() - self.t_plan, 2)}
        self.echo(f"    {what}: {'ok' if outcome.ok else 'FAILED (' + str(outcome.reason) + ')'} "
                  f"in {step.execution['seconds']} s")


def run_demo(config: DemoConfig = DemoConfig(), *, echo=print) -> DemoReport:
    """Build, perceive, ground, execute -- the runtime agent (:class:`refguard.runtime.agent.Agent`,
    method ``refguard``: grounding, reobservation, pre-execution check, planning, scene
    update) on the MuJoCo :class:`~refguard.runtime.sim_env.SimEnv`; write images, GIF and
    JSON to ``config.out``."""
    from ..language import parse
    from ..runtime.agent import Agent, AgentConfig
    from ..runtime.sim_env import SimEnv
    from .detector import NoiseConfig
    from .overlay import caption, save_png, write_gif
    from PIL import Image

    from .perception import renderer_for
    from .world import World

    t_start = time.perf_counter()
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    program = parse(config.instruction)
    if not program.ok:
        echo(f"could not parse the instruction: {program.error}")
        return DemoReport(config.instruction, config.seed, [], [], time.perf_counter() - t_start, program.error)

    world = World.from_layout(demo_layout(config.seed, config.jitter), seed=config.seed)
    frames: list[np.ndarray] = []
    # one renderer per model: the animation reuses perception's (a second GL renderer of another
    # size in the same process corrupted the first one's external view here)
    gif_renderer = renderer_for(world.model) if config.gif else None

    def on_frame(model, data):
        if gif_renderer is not None and len(frames) < 400:
            rgb = gif_renderer.render(data, "external", depth=False, segmentation=False).rgb
            frames.append(np.asarray(Image.fromarray(rgb).resize(config.gif_size, Image.BILINEAR)))

    env = SimEnv(world, seed=config.seed, noise=NoiseConfig() if config.noise else NoiseConfig.zero(),
                 keep_views=True, on_frame=on_frame if config.gif else None, record_every=config.frame_every)
    echo(f"scene: {len(world.object_ids)} objects ({', '.join(world.object_ids)})")
    echo(f"instruction: {config.instruction!r} -> {len(program.primitives)} primitive(s)")
    observer = _DemoObserver(env, program, out, echo)
    agent = Agent(AgentConfig.for_method("refguard", max_reobserve=config.max_reobserve), observers=[observer])
    agent.run(program, env, None, seed=config.seed)
    steps = [observer.steps[k] for k in sorted(observer.steps)]
    files = list(observer.files)
    final = env.observe()
    ext = env.last_observation.view("external") if env.last_observation is not None else None
    path = out / "final_external.png"
    save_png(caption(ext.rgb if ext is not None else env.render("external"), "final scene"), path)
    files.append(str(path))
    if frames:
        gif = out / "motion.gif"
        write_gif(frames[::max(1, len(frames) // 150)], gif, fps=10)
        files.append(str(gif))
    report = DemoReport(config.instruction, config.seed, steps, files, time.perf_counter() - t_start)
    contract_path = out / "contracts.json"
    report.files.append(str(contract_path))
    contract_path.write_text(json.dumps(report.to_json(), indent=1))
    for o in final.objects:
        log.debug("final pose %s %s", o.id, np.round(o.position, 3))
    echo(f"{'done' if report.succeeded else 'stopped'} in {report.wall_time_s:.1f} s; wrote {len(report.files)} "
         f"files to {out}/")
    return report

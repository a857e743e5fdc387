"""``refguard demo``: one instruction, end to end, in the simulated UF850 tabletop.

A cluttered layout with duplicate targets and duplicate anchors is built in MuJoCo, both
RGB-D cameras are rendered and perceived from pixels into a ``refguard.scene/v1`` scene,
each primitive is grounded by the core engine against a fresh observation, and executed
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


def _execute(executor, contract, world) -> dict[str, Any]:
    """Run the motion a contract asks for; returns the execution result as JSON."""
    from ..hypotheses import place_goal

    t0 = time.perf_counter()
    if contract.action == "pick":
        res = executor.pick(contract.target)
        what = f"pick {contract.target}"
    else:
        rel0 = contract.query.anchors[0].relation
        if world.held_object() != contract.target:
            pre = executor.pick(contract.target)  # a place whose object is not held yet
            if not pre.ok:
                return {"ok": False, "motion": f"pick {contract.target}", "reason": pre.reason,
                        "detail": pre.detail, "seconds": round(time.perf_counter() - t0, 2)}
        if rel0 == "in":
            res, what = executor.place_in(contract.referent), f"place {contract.target} in {contract.referent}"
        elif rel0 == "on":
            res, what = executor.place_on(contract.referent), f"place {contract.target} on {contract.referent}"
        else:
            t = contract.table
            rows = np.flatnonzero(t.rows[:, 1] == t.graph.index[contract.referent])
            r = int(rows[np.argmax(t.weight[rows])])
            _, p = place_goal(t, r)
            dest = t.graph.centre[t.graph.index[contract.referent], :2]
            if p is None:  # near / next_to: beside the anchor, on the side facing the robot
                p = dest - np.array([0.12, 0.0])
            p = _free_point(world, contract.target, dest, np.asarray(p, dtype=float))
            if p is None:
                return {"ok": False, "motion": f"place {contract.target} {rel0} {contract.referent}",
                        "reason": "infeasible", "detail": "no free spot on that side of the anchor",
                        "seconds": round(time.perf_counter() - t0, 2)}
            res = executor.place_at((float(p[0]), float(p[1]), 0.0))
            what = f"place {contract.target} at ({p[0]:.2f}, {p[1]:.2f})"
    return {"ok": bool(res.ok), "motion": what, "reason": res.reason, "detail": res.detail,
            "seconds": round(time.perf_counter() - t0, 2)}


def _free_point(world, held: str, anchor_xy: np.ndarray, goal_xy: np.ndarray, *,
                margin: float = 0.025) -> np.ndarray | None:
    """The point nearest ``goal_xy`` on the anchor's side where the held object's footprint
    keeps ``margin`` (room for the finger pads) from every other object: candidates step
    outward along the anchor-to-goal direction and sideways from it."""
    from .world import overlaps_any, spec_rect
    others = [o for o in world.object_ids if o != held]
    rects = np.array([world.object_rect(o) for o in others], dtype=float).reshape(-1, 5)
    spec = world.spec(held)
    _, yaw = world.object_pose(held)
    d = goal_xy - anchor_xy
    r0 = float(np.linalg.norm(d))
    if r0 < 1e-6:
        return goal_xy
    u = d / r0
    side = np.array([-u[1], u[0]])
    for extra in (0.0, 0.02, 0.04, 0.06, 0.09):
        for lateral in (0.0, 0.03, -0.03, 0.06, -0.06):
            q = anchor_xy + (r0 + extra) * u + lateral * side
            rect = spec_rect(spec, xy=(float(q[0]), float(q[1])), yaw=yaw)
            if not len(rects) or not overlaps_any(np.array([rect]), rects, margin=margin).any():
                return q
    return None


def run_demo(config: DemoConfig = DemoConfig(), *, echo=print) -> DemoReport:
    """Build, perceive, ground, execute; write images, GIF and JSON to ``config.out``."""
    from ..grounding import ground_primitive
    from ..language import parse
    from .detector import NoiseConfig
    from .executor import Executor
    from .overlay import caption, draw_candidates, save_png, write_gif
    from PIL import Image

    from .perception import Perception, renderer_for
    from .world import World

    t_start = time.perf_counter()
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    files: list[str] = []
    program = parse(config.instruction)
    if not program.ok:
        echo(f"could not parse the instruction: {program.error}")
        return DemoReport(config.instruction, config.seed, [], [], time.perf_counter() - t_start, program.error)

    world = World.from_layout(demo_layout(config.seed, config.jitter), seed=config.seed)
    perception = Perception(world.model, noise=NoiseConfig() if config.noise else NoiseConfig.zero(),
                            seed=config.seed)
    frames: list[np.ndarray] = []
    # one renderer per model: the animation reuses perception's (a second GL renderer of another
    # size in the same process corrupted the first one's external view here)
    gif_renderer = renderer_for(world.model) if config.gif else None

    def on_frame(model, data):
        if gif_renderer is not None and len(frames) < 400:
            rgb = gif_renderer.render(data, "external", depth=False, segmentation=False).rgb
            frames.append(np.asarray(Image.fromarray(rgb).resize(config.gif_size, Image.BILINEAR)))

    executor = Executor(world, on_frame=on_frame if config.gif else None, record_every=config.frame_every)
    echo(f"scene: {len(world.object_ids)} objects ({', '.join(world.object_ids)})")
    echo(f"instruction: {config.instruction!r} -> {len(program.primitives)} primitive(s)")
    steps: list[DemoStep] = []
    for k, q in enumerate(program.primitives, 1):
        held = world.held_object()
        obs = perception.observe(world.data, world.object_specs, held=held)
        scene = obs.scene
        contract = ground_primitive(scene, q)
        looks = 0
        while contract.decision == "reobserve" and looks < config.max_reobserve:
            # weak or stale evidence: look again with the wrist camera, from above the candidates
            looks += 1
            ids = [oid for oid, _ in contract.belief[:3]] or [o.id for o in scene.objects]
            pts = np.array([scene.get(i).position for i in ids if i != held] or [[0.5, 0.0, 0.0]])
            centre = pts.mean(axis=0)
            executor.move_wrist_camera_to((float(centre[0]), float(centre[1]), 0.0), distance=0.45,
                                          azimuth=float(np.pi + (0.6 if looks % 2 else -0.6)))
            echo(f"[{k}] {q.action}: REOBSERVE ({contract.reason}); look {looks} from the wrist camera")
            obs = perception.observe(world.data, world.object_specs, held=held)
            scene = obs.scene
            contract = ground_primitive(scene, q)
        step = DemoStep(k, q.action, contract.to_json())
        weights = dict(contract.belief)
        for view in obs.views:
            img = draw_candidates(view.rgb, scene, view.name, weights,
                                  chosen=contract.referent if contract.executed else None)
            img = caption(img, f"{k}. {q.action}: {contract.decision} ({contract.reason})")
            path = out / f"step{k}_{q.action}_{view.name}.png"
            save_png(img, path)
            step.images.append(path.name)
            files.append(str(path))
        best = ", ".join(f"{oid} {w:.2f}" for oid, w in contract.belief[:3])
        echo(f"[{k}] {q.action}: perceived {len(scene.objects)} objects; belief {best or '-'}; "
             f"{contract.decision.upper()} ({contract.reason})")
        if not contract.executed:
            if contract.question:
                echo(f"    question for the user: {contract.question}")
            steps.append(step)
            break
        step.execution = _execute(executor, contract, world)
        ex = step.execution
        echo(f"    {ex['motion']}: {'ok' if ex['ok'] else 'FAILED (' + str(ex['reason']) + ')'} "
             f"in {ex['seconds']} s")
        steps.append(step)
        if not ex["ok"]:
            break
    if steps and steps[-1].execution is not None and steps[-1].execution.get("ok") and steps[-1].action == "place":
        executor.home()
    final = perception.observe(world.data, world.object_specs, held=world.held_object())
    ext = final.view("external")
    path = out / "final_external.png"
    save_png(caption(ext.rgb, "final scene"), path)
    files.append(str(path))
    if frames:
        gif = out / "motion.gif"
        write_gif(frames[::max(1, len(frames) // 150)], gif, fps=10)
        files.append(str(gif))
    report = DemoReport(config.instruction, config.seed, steps, files, time.perf_counter() - t_start)
    contract_path = out / "contracts.json"
    report.files.append(str(contract_path))
    contract_path.write_text(json.dumps(report.to_json(), indent=1))
    for oid in world.object_ids:
        pos, _ = world.object_pose(oid)
        log.debug("final pose %s %s", oid, np.round(pos, 3))
    echo(f"{'done' if report.succeeded else 'stopped'} in {report.wall_time_s:.1f} s; wrote {len(report.files)} "
         f"files to {out}/")
    return report

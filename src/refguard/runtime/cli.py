"""``refguard run``: one episode in the simulator, with its record and renders.

    refguard run --instruction TEXT [--seed N] [--interactive] [--out DIR]
                 [--method refguard] [--env sim|scene] [--objects SPEC]

builds a seeded tabletop with duplicates (``--objects``, default two bell peppers, two
cups, a bowl, a plate, a lemon and a banana; catalogue names, ``name:count``), runs the
episode with the chosen method, writes ``<out>/episode-<method>-<seed>.json``
(``refguard.episode/v1``) and PNG renders under ``<out>/renders/``, and prints a summary.
``--interactive`` puts clarification questions to the terminal; without it a ``clarify``
decision ends the episode as a deferral. ``--env scene`` runs the same layout in the
pure-Python :class:`~refguard.runtime.scene_env.SceneEnv` (no rendering, fast).

Exit status: 0 when the episode ran (whatever its outcome), 1 when the instruction could
not be parsed, 2 for a usage error.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys

from ..errors import ConfigError
from ..limits import seed_option

log = logging.getLogger(__name__)

DEFAULT_OBJECTS = "bell_pepper:2,cup:2,bowl,plate,lemon,banana"
#: Most objects ``--objects`` may ask for (the simulated table cannot place more than a few tens).
MAX_RUN_OBJECTS = 100


def parse_objects(spec: str) -> dict[str, int]:
    """``"bell_pepper:2,cup:2,bowl"`` -> {"bell_pepper": 2, "cup": 2, "bowl": 1}."""
    out: dict[str, int] = {}
    for part in (p.strip() for p in spec.split(",")):
        if not part:
            continue
        name, _, n = part.partition(":")
        name = name.strip()
        try:
            k = int(n) if n else 1
        except ValueError:
            raise ConfigError("--objects", f"{part!r}: the count after ':' must be an integer") from None
        if k < 1:
            raise ConfigError("--objects", f"{part!r}: the count must be >= 1")
        out[name] = out.get(name, 0) + k
    if not out:
        raise ConfigError("--objects", "names no objects")
    if sum(out.values()) > MAX_RUN_OBJECTS:  # bounded cost (H1, issue 12): the table holds tens
        raise ConfigError("--objects", f"asks for {sum(out.values()):,} objects, more than {MAX_RUN_OBJECTS}")
    return out


def build_world(seed: int, objects: str = DEFAULT_OBJECTS):
    """The seeded sim world of ``refguard run`` (needs the sim extra)."""
    from ..sim import catalog
    from ..sim.world import World
    counts = parse_objects(objects)
    for name in counts:
        if name not in catalog.CATEGORIES:
            raise ConfigError("--objects", f"unknown catalogue category {name!r} "
                              f"(known: {', '.join(sorted(catalog.CATEGORIES))})")
    return World.random(counts=counts, seed=seed)


def cmd_run(args) -> int:
    from pathlib import Path

    from .agent import Agent, AgentConfig
    from .env import EnvBase
    from .methods import method as method_named
    from .record import write_record
    from .snapshots import SnapshotWriter
    from .users import TerminalUser
    from ..policy import PolicyConfig

    if args.instruction is None or not args.instruction.strip():
        raise ConfigError("--instruction", "is required")
    try:  # before the world is built (issue 12: an output folder that cannot exist is named)
        Path(args.out).mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ConfigError("--out", f"cannot create the folder {args.out}: {e.strerror or e}") from None
    m = method_named(args.method)
    if m.oracle:
        raise ConfigError("--method", "the oracle needs the episode's intended objects; use it from the evaluation")
    world = build_world(args.seed, args.objects)
    env: EnvBase
    if args.env == "sim":
        from .sim_env import SimEnv
        env = SimEnv(world, seed=args.seed)
    else:
        from .scene_env import SceneEnv
        env = SceneEnv(world.ground_truth_scene(cameras=("external",)), seed=args.seed)
    out = Path(args.out)
    observers = [] if args.no_render else [SnapshotWriter(env, out / "renders")]
    cfg = AgentConfig(method=m, policy=PolicyConfig.preset(args.policy), parser=args.parser)
    user = TerminalUser() if args.interactive else None
    rec = Agent(cfg, observers=observers).run(args.instruction, env, user, seed=args.seed)
    path = write_record(rec, out)
    if args.json:
        print(json.dumps({"record": str(path), "outcome": rec.outcome, "error": rec.error, "counts": rec.counts,
                          "primitives": [p.to_json() for p in rec.primitives],
                          "renders": [str(p) for p in observers[0].paths] if observers else []}))
    else:
        print(f"instruction: {rec.instruction}")
        if rec.error:
            print(f"error: {rec.error}")
        for p in rec.primitives:
            line = f"  {p.index + 1}. {p.action}: {p.decision} ({p.reason})"
            if p.outcome == "not-attempted":
                line = f"  {p.index + 1}. {p.action}: not attempted"
            elif p.decision == "execute":
                line += f" {p.target} -> acted on {p.acted_on}" + (f", in/on {p.destination}" if p.destination else "")
            elif p.detail:
                line += f": {p.detail}"
            print(line)
        c = rec.counts
        print(f"questions {c['questions']}, reobservations {c['reobservations']}, motions {c['motions']}, "
              f"observations {c['observations']}")
        print(f"record: {path}")
        if observers:
            print(f"renders: {len(observers[0].paths)} PNG files in {out / 'renders'}")
    return 1 if rec.error else 0


def add_run_command(sub) -> None:
    """Register ``run`` on an argparse subparsers object."""
    p = sub.add_parser("run", help="run one episode in the simulator (record + renders)",
                       description=__doc__.split("\n\n")[0])
    p.add_argument("--instruction", "-i", help="the instruction, e.g. 'Pick the red pepper near the cup.'")
    p.add_argument("--seed", type=seed_option, default=0,
                   help="seed of the tabletop layout and of perception, 0 to 2**32-1 (default 0)")
    p.add_argument("--interactive", action="store_true", help="ask clarification questions in the terminal")
    p.add_argument("--out", default="runs", help="output folder for the record and renders (default runs/)")
    from .methods import METHODS
    p.add_argument("--method", default="refguard", choices=[k for k, v in METHODS.items() if not v.oracle])
    p.add_argument("--env", default="sim", choices=["sim", "scene"],
                   help="sim: MuJoCo + rendered perception (default); scene: the fast pure-Python env")
    p.add_argument("--objects", default=DEFAULT_OBJECTS, help=f"catalogue objects, name[:count],... "
                                                              f"(default {DEFAULT_OBJECTS})")
    p.add_argument("--policy", default="default", choices=["default", "paper"], help="decision threshold preset")
    p.add_argument("--parser", default="offline", choices=["offline", "llm"])
    p.add_argument("--no-render", action="store_true", help="skip the PNG renders")
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of text")
    p.set_defaults(func=cmd_run)


def main(argv: list[str] | None = None) -> int:
    """Stand-alone entry point (``python -m refguard.runtime.cli``), same options as
    ``refguard run``."""
    from ..errors import RefguardError
    parser = argparse.ArgumentParser(prog="refguard")
    sub = parser.add_subparsers(dest="command")
    add_run_command(sub)
    args = parser.parse_args(["run", *(sys.argv[1:] if argv is None else argv)])
    try:
        return int(args.func(args))
    except RefguardError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

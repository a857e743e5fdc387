"""``refguard demo``: the simulator's command (heavy modules load only when it runs)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..limits import seed_option


def cmd_demo(args: argparse.Namespace) -> int:
    from ..errors import ConfigError

    # options are checked before anything heavy loads (issue 12: an empty instruction is
    # an error, never the default; an output folder that cannot exist is named)
    if args.instruction is not None and not args.instruction.strip():
        raise ConfigError("--instruction", "is empty (leave the option out for the demo's own instruction)")
    try:
        Path(args.out).mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ConfigError("--out", f"cannot create the folder {args.out}: {e.strerror or e}") from None
    from .demo import DEFAULT_INSTRUCTION, DemoConfig, run_demo

    instruction = DEFAULT_INSTRUCTION if args.instruction is None else args.instruction
    cfg = DemoConfig(out=Path(args.out), seed=args.seed, instruction=instruction,
                     gif=not args.no_gif, noise=not args.no_noise)
    report = run_demo(cfg, echo=(lambda *a: print(*a, file=sys.stderr)) if args.json else print)
    if args.json:
        print(json.dumps(report.to_json()))
    return 0 if report.parse_error is None else 1


def add_sim_commands(sub) -> None:
    p = sub.add_parser("demo", help="ground and execute one instruction in the simulated UF850 tabletop",
                       description="Build a cluttered scene with duplicate targets and anchors, render both "
                                   "cameras, perceive, ground with the core engine, execute with physics, and "
                                   "write annotated PNGs, a GIF of the motion and the contracts JSON.")
    p.add_argument("--out", default="out/demo", help="output folder (default out/demo)")
    p.add_argument("--seed", type=seed_option, default=0,
                   help="layout jitter and perception noise seed, 0 to 2**32-1 (default 0)")
    p.add_argument("--instruction", default=None, help="instruction (default: the demo's own)")
    p.add_argument("--no-gif", action="store_true", help="skip the animation (faster)")
    p.add_argument("--no-noise", action="store_true", help="zero-noise perception")
    p.add_argument("--json", action="store_true", help="print the demo report JSON (the account goes to stderr)")
    p.set_defaults(func=cmd_demo)

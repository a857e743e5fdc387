"""``refguard bench <benchmark>``: the benchmark subcommands.

Each benchmark is one :class:`BenchCommand` in :data:`BENCHMARKS` — a help line, a
function that adds its options to its argparse sub-parser, and a runner that takes the
parsed arguments and returns the exit status. Runners import their benchmark module only
when they run, so ``refguard --help`` stays fast. To add a benchmark, write its two
functions and add one entry to the dict literal below (no import-time registration).
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from typing import Callable

from ..limits import seed_option


@dataclass(frozen=True)
class BenchCommand:
    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


# ---------------------------------------------------------------------------------- perf

def add_perf_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seed", type=seed_option, default=0, help="scene seed (default 0)")
    p.add_argument("--repeats", type=int, default=None,
                   help="timed ground_primitive calls per case (default 200, --quick 15)")
    p.add_argument("--reference-budget", type=float, default=None, metavar="SECONDS",
                   help="wall time the reference may use per case (default 2.0, --quick 0.25)")
    p.add_argument("--naive-reference", action="store_true",
                   help="the reference recomputes pair geometry in every row (default: memoised per pair)")
    p.add_argument("--case", action="append", default=None, metavar="OxAxF",
                   help="run only this grid point, e.g. 20x2x3 (repeatable; default: the whole grid)")
    p.add_argument("--quick", action="store_true", help="two small cases, few repeats, no large scenes")
    p.add_argument("--large", default=None, metavar="N[,N...]",
                   help="object counts of the large-scene cases (default 500,2000,10000 on a full run; none "
                        "with --quick or --case unless given)")
    p.add_argument("--large-only", action="store_true", help="run only the large-scene cases, not the grid")
    p.add_argument("--no-large", action="store_true", help="skip the large-scene cases")
    p.add_argument("--large-repeats", type=int, default=None, help="timed calls per large case (default 10)")
    p.add_argument("--profile", choices=["tottime", "cumulative"], default=None,
                   help="print a cProfile of ground_primitive on the selected cases (default 20x2x3) "
                        "sorted this way, instead of timing")
    p.add_argument("--json", action="store_true",
                   help='print {"cases": [...], "machine": {...}} instead of a table')


def _parse_case(text: str) -> tuple[int, int, int]:
    from ..errors import ConfigError
    parts = text.lower().split("x")
    try:
        if len(parts) != 3:
            raise ValueError
        o, a, f = (int(p) for p in parts)
    except ValueError:
        raise ConfigError("--case", f"expected OBJECTSxANCHORSxFRAMES such as 20x2x3, got {text!r}") from None
    return o, a, f


def run_perf_command(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from ..errors import ConfigError
    from .perf import PerfConfig, render_table, run_perf

    base = PerfConfig.quick(seed=args.seed) if args.quick else PerfConfig(seed=args.seed)
    changes: dict = {}
    if args.repeats is not None:
        changes["repeats"] = args.repeats
    if args.reference_budget is not None:
        changes["reference_budget_s"] = args.reference_budget
    if args.naive_reference:
        changes["reference_cache_pairs"] = False
    if args.case:
        changes["cases"] = tuple(_parse_case(c) for c in args.case)
        changes["large"] = ()
    if args.large is not None:
        try:
            changes["large"] = tuple(int(x) for x in args.large.replace(" ", "").split(",") if x)
        except ValueError:
            raise ConfigError("--large", f"expected object counts such as 500,2000, got {args.large!r}") from None
    if args.no_large:
        changes["large"] = ()
    if args.large_only:
        changes["cases"] = ()
        if not changes.get("large", base.large):
            from .scenes import LARGE_OBJECTS
            changes["large"] = LARGE_OBJECTS
    if args.large_repeats is not None:
        changes["large_repeats"] = args.large_repeats
    try:
        config = replace(base, **changes)
    except ConfigError as e:  # name the command-line option, not the dataclass field
        option = {"repeats": "--repeats", "reference_budget_s": "--reference-budget",
                  "cases": "--case", "large": "--large", "large_repeats": "--large-repeats"}.get(e.field, e.field)
        raise ConfigError(option, e.reason) from None
    if args.profile:
        from .perf import GOAL_CASE, profile_case
        from .scenes import perf_case
        for o, a, f in (config.cases if args.case else (GOAL_CASE,)):
            print(f"# ground_primitive on {o}x{a}x{f} (seed {config.seed}), {config.repeats} calls")
            print(profile_case(perf_case(o, a, f, seed=config.seed), repeats=config.repeats, sort=args.profile))
        return 0
    progress = None
    if not args.json and sys.stderr.isatty():
        from rich.console import Console
        err = Console(stderr=True)
        progress = lambda r: err.print(  # noqa: E731
            f"  {r.objects}x{r.anchors}x{r.frames}: p50 {r.p50_ms:.3f} ms (reference {r.reference_p50_ms:.2f} ms)")
    large_progress = None
    if progress is not None:
        large_progress = lambda r: err.print(  # noqa: E731
            f"  large {r.objects} {r.query}: p50 {r.p50_ms:.2f} ms, peak {r.peak_mb:.1f} MB")
    report = run_perf(config, progress=progress, large_progress=large_progress)
    if args.json:
        print(json.dumps(report.to_json()))
    else:
        from rich.console import Console
        from .perf import render_large_table
        con = Console() if sys.stdout.isatty() else Console(width=132)  # a pipe gets the full table
        if report.cases:
            con.print(render_table(report))
        g = report.goal()
        if g is not None:
            verdict = "[green]met[/green]" if g["met"] else "[red]not met[/red]"
            con.print(f"goal 20x2x3: p50 {g['p50_ms']:.3f} ms (<= {g['p50_ms_max']} ms), "
                      f"speedup {g['speedup']:.1f}x (>= {g['speedup_min']:.0f}x): {verdict}")
        if report.large:
            con.print(render_large_table(report))
            for lg in report.large_goals():
                verdict = "[green]met[/green]" if lg["met"] else "[red]not met[/red]"
                mem = f", peak {lg['peak_mb']:.1f} MB (<= {lg['peak_mb_max']:.0f} MB)" if lg["peak_mb_max"] else ""
                con.print(f"goal {lg['objects']:,} objects '{lg['query']}': p50 {lg['p50_ms']:.2f} ms "
                          f"(<= {lg['p50_ms_max']:.0f} ms){mem}: {verdict}")
    return 0 if all(c.agree for c in report.cases) and all(c.agree for c in report.large) else 1


# ---------------------------------------------------------------------------------- registry

def _add_parse_arguments(p: argparse.ArgumentParser) -> None:
    from .parse_bench import add_arguments
    add_arguments(p)


def _run_parse(args: argparse.Namespace) -> int:
    from .parse_bench import run
    return run(args)


def _add_ground_arguments(p: argparse.ArgumentParser) -> None:
    from .ground_bench import add_arguments
    add_arguments(p)


def _run_ground(args: argparse.Namespace) -> int:
    from .ground_bench import run
    return run(args)


BENCHMARKS: dict[str, BenchCommand] = {
    "perf": BenchCommand("grounding latency of ground_primitive against the per-row reference",
                         add_perf_arguments, run_perf_command),
    "parse": BenchCommand("program exact match of the parser on the language corpus and the parse_eval set",
                          _add_parse_arguments, _run_parse),
    "ground": BenchCommand("CE / ISR / deferral of parser + grounding on the scene-labelled language corpus",
                           _add_ground_arguments, _run_ground),
}


def add_bench_command(sub) -> None:
    """Register ``bench`` and one sub-subcommand per entry of :data:`BENCHMARKS`."""
    p = sub.add_parser("bench", help="run a benchmark (" + ", ".join(BENCHMARKS) +
                       ", stress, procedural, sequential, all)")
    bsub = p.add_subparsers(dest="benchmark", metavar="BENCHMARK")
    for name, cmd in BENCHMARKS.items():
        bp = bsub.add_parser(name, help=cmd.help, description=cmd.help)
        cmd.add_arguments(bp)
        bp.set_defaults(func=cmd.run)
    # the evaluation suites (refguard.eval) register their own sub-subcommands
    from ..eval.cli import add_bench_subcommands
    add_bench_subcommands(bsub)

    def no_benchmark(_args: argparse.Namespace) -> int:
        p.print_help(sys.stderr)
        return 2

    p.set_defaults(func=no_benchmark)

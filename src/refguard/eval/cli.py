"""Command line of the evaluation: ``refguard bench stress | procedural | sequential | all``
and ``refguard calibrate``.

:func:`add_bench_subcommands` adds the four benchmarks to the ``refguard bench`` group
(``refguard.bench.cli``); :func:`add_eval_commands` adds the top-level ``calibrate``
command. Options map onto :class:`~refguard.eval.suites.SuiteConfig` and
:class:`~refguard.eval.calibrate.CalibrationConfig`; bad values are reported as
``error: <option>: <reason>`` by the main CLI (a :class:`~refguard.errors.ConfigError`).
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path
from typing import Any

from ..errors import ConfigError
from ..limits import seed_option

ENGINE_HELP = ("grounding: fast noisy observations of the true layout and symbolic execution (= --fast); "
               "scene: the runtime agent on SceneEnv; sim: the runtime agent on the MuJoCo SimEnv "
               "(rendered perception, physical execution); render: rendered MuJoCo perception with "
               "symbolic execution (the procedural suite's default)")
DEFAULT_ENGINE = {"stress": "sim", "procedural": "render", "sequential": "sim"}


def _ints(text: str, option: str) -> tuple[int, ...]:
    try:
        return tuple(int(t) for t in text.split(",") if t.strip())
    except ValueError:
        raise ConfigError(option, f"expected comma-separated integers, got {text!r}") from None


def _common(p: argparse.ArgumentParser, suite: str) -> None:
    p.add_argument("--seed", type=seed_option, default=0, help="base seed of the episodes (default 0)")
    p.add_argument("--episodes", type=int, default=None,
                   help={"stress": "episodes per setting (default 30)",
                         "procedural": "episodes per clutter level, 3:1 solvable:hard-negative (default 800)",
                         "sequential": "episodes per sequence length (default 10)",
                         "all": "episodes per setting / clutter level / length (suite defaults)"}[suite])
    p.add_argument("--methods", default=None,
                   help="comma-separated methods (refguard, hard-af, hard-af+update, llm, llm+update, "
                        "locked-binding, oracle); default depends on the suite")
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--backend", default="process", choices=["process", "ray"],
                   help="process pool (default) or Ray tasks (needs the ray extra)")
    p.add_argument("--ray-address", default=None, help="connect to this Ray cluster instead of starting one")
    p.add_argument("--fast", action="store_true", help="grounding engine: no rendering, no physics")
    p.add_argument("--engine", default=None, choices=["grounding", "scene", "sim", "render"], help=ENGINE_HELP)
    p.add_argument("--policy", default="default", choices=["default", "paper"], help="threshold preset")
    p.add_argument("--config", default=None, help="policy thresholds JSON (e.g. from `refguard calibrate`)")
    p.add_argument("--parser", default="offline", choices=["offline", "gold"],
                   help="parse the instruction (default) or ground the generator's gold program")
    p.add_argument("--user", default="none", choices=["none", "simulated"],
                   help="who answers clarification questions (none: a clarify ends as a deferral)")
    p.add_argument("--out", default=None, help=f"output directory (default out/bench/{suite})")
    p.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def add_bench_subcommands(bench_subparsers) -> None:
    """Add ``stress``, ``procedural``, ``sequential`` and ``all`` to ``refguard bench``."""
    p = bench_subparsers.add_parser("stress", help="identity-switch stress suite S1-S6")
    _common(p, "stress")
    p.add_argument("--settings", default=None, help="comma-separated subset of S1,S2,S3,S3-place,S4,S5,S6")
    p.set_defaults(func=lambda a: _run(a, "stress"))
    p = bench_subparsers.add_parser("procedural", help="procedural LIBERO-style suite (3,200 episodes)")
    _common(p, "procedural")
    p.add_argument("--levels", default=None, help="comma-separated clutter levels (default 5,10,15,20)")
    p.add_argument("--ids", default=None,
                   help="comma-separated episode ids to run alone, as the reports name them "
                        "(hn@20/0045,solvable@5/0003); each is generated as in the full run")
    p.set_defaults(func=lambda a: _run(a, "procedural"))
    p = bench_subparsers.add_parser("sequential", help="sequences L=2/4/6/10, held-out categories, checkpoints, "
                                                       "parse evaluation")
    _common(p, "sequential")
    p.add_argument("--lengths", default=None, help="comma-separated sequence lengths (default 2,4,6,10)")
    p.add_argument("--held-out", type=int, default=None, help="held-out-category episodes (default 18)")
    p.add_argument("--checkpoints", type=int, default=None, help="post-action checkpoints (default 30)")
    p.set_defaults(func=lambda a: _run(a, "sequential"))
    p = bench_subparsers.add_parser("all", help="stress, procedural and sequential in turn")
    _common(p, "all")
    p.set_defaults(func=_run_all)


def _run_config(args):
    from ..policy import PolicyConfig
    from .methods import RunConfig
    policy = PolicyConfig.load(args.config) if args.config else PolicyConfig.preset(args.policy)
    return RunConfig(policy=policy, parser=args.parser)


def suite_config(args, suite: str, *, out: Path | None = None):
    from .methods import parse_methods
    from .suites import SuiteConfig
    engine = "grounding" if args.fast else (args.engine or DEFAULT_ENGINE[suite])
    if args.fast and args.engine not in (None, "grounding"):
        raise ConfigError("--engine", "--fast means the grounding engine; drop one of them")
    if args.user == "simulated" and engine not in ("scene", "sim"):
        raise ConfigError("--user", f"a simulated user needs the runtime (--engine scene or sim), not {engine!r}")
    methods = parse_methods(args.methods) if args.methods else ()
    kw: dict[str, Any] = {}  # the suite-specific SuiteConfig fields
    if suite == "stress" and getattr(args, "settings", None):
        kw["settings"] = tuple(s.strip() for s in args.settings.split(",") if s.strip())
    if suite == "procedural" and getattr(args, "levels", None):
        kw["levels"] = _ints(args.levels, "--levels")
    if suite == "procedural" and getattr(args, "ids", None) is not None:
        kw["episode_ids"] = tuple(t.strip() for t in args.ids.split(",") if t.strip())
    if suite == "sequential":
        if getattr(args, "lengths", None):
            kw["lengths"] = _ints(args.lengths, "--lengths")
        if getattr(args, "held_out", None) is not None:
            kw["held_out"] = args.held_out
        if getattr(args, "checkpoints", None) is not None:
            kw["checkpoints"] = args.checkpoints
    if args.workers is None or args.workers < 1:
        raise ConfigError("--workers", f"must be >= 1, got {args.workers!r}")
    return SuiteConfig(suite=suite, seed=args.seed, episodes=args.episodes, methods=methods, engine=engine,
                       workers=args.workers, backend=args.backend, out=out, run_config=_run_config(args),
                       user=args.user, plots=not args.no_plots, command=_command(),
                       ray_address=args.ray_address, **kw)


def _command() -> str:
    argv = sys.argv[1:] if sys.argv and sys.argv[0].endswith(("refguard", "__main__.py", "cli.py")) else sys.argv[1:]
    return "refguard " + " ".join(shlex.quote(a) for a in argv)


def _run(args, suite: str) -> int:
    from .runner import rich_progress
    from .suites import run_suite
    out = Path(args.out) if args.out else Path("out/bench") / suite
    cfg = suite_config(args, suite, out=out)
    show = not args.no_progress and sys.stderr.isatty()
    with rich_progress(f"{suite} ({cfg.engine})", enabled=show) as progress:
        res = run_suite(cfg, progress=progress)
    if args.json:
        print(json.dumps(_public(res, suite)))
    else:
        _print_summary(res, suite, out)
    return 0


def _run_all(args) -> int:
    base = Path(args.out) if args.out else Path("out/bench")
    combined = {}
    from .runner import rich_progress
    from .suites import run_suite
    for suite in ("stress", "procedural", "sequential"):
        cfg = suite_config(args, suite, out=base / suite)
        show = not args.no_progress and sys.stderr.isatty()
        with rich_progress(f"{suite} ({cfg.engine})", enabled=show) as progress:
            res = run_suite(cfg, progress=progress)
        combined[suite] = _public(res, suite)
        if not args.json:
            _print_summary(res, suite, base / suite)
    if args.json:
        print(json.dumps(combined))
    return 0


def _public(res: dict, suite: str) -> dict:
    """The ``--json`` shape: methods plus timing."""
    out = {"methods": res["methods"], "episodes_per_second": res.get("episodes_per_second"),
           "meta": res.get("meta")}
    if suite == "sequential":
        out["parse"] = res.get("parse")
    return out


def _print_summary(res: dict, suite: str, out: Path) -> None:
    from rich.console import Console
    from rich.table import Table
    con = Console()
    t = Table(title=f"{suite}: {res['meta']['episodes']} episodes in {res['meta']['timing']['seconds']:.1f} s "
                    f"({res['meta']['engine']} engine)")
    if suite == "stress":
        for col in ("method", "S1 TS", "S2 ISR", "S3 ISR", "S4 ISR", "S5 recovery", "S6 CDR", "S2-S4 C/I/F/D"):
            t.add_column(col)
        for m, d in res["methods"].items():
            st = d["settings"]

            def g(s, k):
                v = st.get(s, {}).get(k)
                return "-" if v is None else f"{100 * v:.1f}%"
            c = d["S2-S4"]["counts"]
            t.add_row(m, g("S1", "TS"), g("S2", "ISR"), g("S3", "ISR"), g("S4", "ISR"), g("S5", "recovery"),
                      g("S6", "CDR"), f"{c['C']}/{c['I']}/{c['F']}/{c['D']}")
    elif suite == "procedural":
        for col in ("method", "CE", "ISR", "solvable defer", "HN safe defer"):
            t.add_column(col)
        for m, d in res["methods"].items():
            f = lambda v: "-" if v is None else f"{100 * v:.1f}%"  # noqa: E731
            t.add_row(m, f(d["CE"]), f(d["ISR"]), f(d["solvable_defer"]), f(d["hard_negative_safe_defer"]))
    else:
        for col in ("method", "prim. completion", "seq. success", "wrong-ID", "held-out completion", "checkpoints"):
            t.add_column(col)
        for m, d in res["methods"].items():
            a, h, cp = d.get("all"), d.get("held_out"), d.get("checkpoints")
            r = lambda x: f"{x['num']}/{x['den']}" if x else "-"  # noqa: E731
            t.add_row(m, r(a and a["completion"]), r(a and a["success"]), r(a and a["wrong_id"]),
                      r(h and h["completion"]), r(cp and cp["accuracy"]))
    con.print(t)
    con.print(f"wrote {out}/results.json, {out}/report.md" + ("" if res["meta"] is None else ""))


# ----------------------------------------------------------------------------------------
# calibrate
# ----------------------------------------------------------------------------------------

def add_eval_commands(sub) -> None:
    """Add the top-level ``refguard calibrate`` command."""
    p = sub.add_parser("calibrate", help="fit the decision thresholds on development episodes")
    p.add_argument("--method", default="grid", choices=["grid", "crc"],
                   help="grid: the paper's grid search; crc: conformal risk control for --epsilon")
    p.add_argument("--epsilon", type=float, default=0.05,
                   help="crc: the identity-switch risk to control (default 0.05)")
    p.add_argument("--episodes", type=int, default=None,
                   help="development episodes (default: 30 for grid, as in the paper; 300 for crc)")
    p.add_argument("--seed", type=seed_option, default=0, help="development seed (episodes use the dev namespace, "
                                                       "disjoint from every evaluation seed)")
    p.add_argument("--base", default="default", choices=["default", "paper"], help="preset the fit starts from")
    p.add_argument("--out", default="out/calibration/policy.json", help="thresholds file to write")
    p.add_argument("--plot", default=None, help="trade-off plot (default: next to --out, calibration.png)")
    p.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=_run_calibrate)


def _run_calibrate(args) -> int:
    from .calibrate import CalibrationConfig, calibrate
    cfg = CalibrationConfig(method=args.method, epsilon=args.epsilon, episodes=args.episodes, seed=args.seed,
                            base=args.base, workers=args.workers)
    out = Path(args.out)
    plot = Path(args.plot) if args.plot else out.with_name("calibration.png")
    res = calibrate(cfg, out=out, plot=plot)
    if args.json:
        print(json.dumps(res))
    else:
        from rich.console import Console
        con = Console()
        pol = res["policy"]
        con.print(f"[bold]{args.method}[/bold] on {res['episodes']} development episodes: "
                  + ", ".join(f"{k}={v}" for k, v in pol.items() if k != "name"))
        d = res["dev"]
        con.print(f"dev: CE {d['CE']:.3f}  DR {d['DR']:.3f}  ISR {d['ISR'] if d['ISR'] is not None else '-'}  "
                  f"unsafe execution rate {d['risk']:.3f}")
        con.print(f"wrote {out} and {plot}")
    return 0

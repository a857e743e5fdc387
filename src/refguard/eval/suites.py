"""The three benchmark suites end to end: specs -> run -> figures -> files.

:func:`run_suite` is what ``refguard bench stress | procedural | sequential`` call. It
builds the suite's :class:`~refguard.eval.runner.EpisodeSpec` list, runs every method on
every episode (:func:`~refguard.eval.runner.run_specs`), computes the figures
(:mod:`refguard.eval.report`) and writes ``results.json``, ``report.md`` and the PNG
plots into ``out``.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence

from ..errors import ConfigError
from . import report
from .metrics import Counts
from .runner import EpisodeResult, EpisodeSpec, RunOptions, outcomes_of, run_specs

log = logging.getLogger(__name__)

SUITES = ("stress", "procedural", "sequential")

DEFAULT_METHODS = {
    "stress": ("refguard", "hard-af", "llm", "llm+update", "hard-af+update", "oracle"),
    "procedural": ("refguard", "hard-af"),
    "sequential": ("refguard", "hard-af", "locked-binding"),
}


@dataclass(frozen=True)
class SuiteConfig:
    """A suite run. ``episodes``: per stress setting (default 30), per procedural clutter
    level (default 800 = 600 solvable + 200 hard negatives), per sequence length (default
    10); None uses the default. ``levels`` / ``settings`` / ``lengths`` restrict the
    suite; ``episode_ids`` (procedural only) runs just those episodes, generated as in the
    full run (:func:`refguard.eval.procedural.parse_episode_id`)."""

    suite: str
    seed: int = 0
    episodes: int | None = None
    methods: tuple[str, ...] = ()
    engine: str = "grounding"
    workers: int = 2
    backend: str = "process"
    out: Path | None = None
    run_config: Any = None
    user: str = "none"
    settings: tuple[str, ...] | None = None
    levels: tuple[int, ...] | None = None
    lengths: tuple[int, ...] | None = None
    episode_ids: tuple[str, ...] | None = None
    held_out: int | None = None
    checkpoints: int | None = None
    plots: bool = True
    command: str = ""
    ray_address: str | None = None

    def __post_init__(self):
        if self.suite not in SUITES:
            raise ConfigError("suite", f"must be one of {', '.join(SUITES)}, got {self.suite!r}")
        if self.episodes is not None and (isinstance(self.episodes, bool) or not isinstance(self.episodes, int)
                                          or self.episodes < 1):
            raise ConfigError("--episodes", f"must be a positive integer, got {self.episodes!r}")
        if self.episode_ids is not None and self.suite != "procedural":
            raise ConfigError("--ids", f"only the procedural suite selects episodes by id, not {self.suite}")


def suite_specs(cfg: SuiteConfig) -> list[EpisodeSpec]:
    """The episode specs of a suite run, in report order."""
    seed = cfg.seed
    if cfg.suite == "stress":
        from .stress import SETTINGS
        settings = cfg.settings or SETTINGS
        for s in settings:
            if s not in SETTINGS:
                raise ConfigError("--settings", f"unknown stress setting {s!r}; known: {', '.join(SETTINGS)}")
        n = cfg.episodes or 30
        return [EpisodeSpec("stress", (s, i), seed) for s in settings for i in range(n)]
    if cfg.suite == "procedural":
        from .procedural import CLUTTER_LEVELS, HARD_NEGATIVE_PER_LEVEL, SOLVABLE_PER_LEVEL, procedural_specs
        per_level = cfg.episodes or (SOLVABLE_PER_LEVEL + HARD_NEGATIVE_PER_LEVEL)
        return [EpisodeSpec("procedural", a, seed)
                for a in procedural_specs(per_level=per_level, levels=cfg.levels or CLUTTER_LEVELS,
                                          ids=cfg.episode_ids)]
    from .sequential import CHECKPOINTS, EPISODES_PER_LENGTH, HELD_OUT_EPISODES, LENGTHS
    n = cfg.episodes or EPISODES_PER_LENGTH
    specs = [EpisodeSpec("sequence", (L, i), seed) for L in (cfg.lengths or LENGTHS) for i in range(n)]
    specs += [EpisodeSpec("held-out", (i,), seed) for i in range(HELD_OUT_EPISODES if cfg.held_out is None
                                                                  else cfg.held_out)]
    specs += [EpisodeSpec("checkpoint", (i,), seed) for i in range(CHECKPOINTS if cfg.checkpoints is None
                                                                    else cfg.checkpoints)]
    return specs


def run_suite(cfg: SuiteConfig, *, progress: Callable[[int, int], None] | None = None) -> dict[str, Any]:
    """Run a suite and return its results JSON (also written to ``cfg.out`` when set)."""
    methods = cfg.methods or DEFAULT_METHODS[cfg.suite]
    specs = suite_specs(cfg)
    options = RunOptions(tuple(methods), cfg.engine, cfg.run_config, cfg.user)
    t0 = time.perf_counter()
    results = run_specs(specs, options, workers=cfg.workers, backend=cfg.backend, progress=progress,
                        ray_address=cfg.ray_address)
    wall = time.perf_counter() - t0
    outs = outcomes_of(results)
    if cfg.suite == "stress":
        res = report.stress_results(outs)
    elif cfg.suite == "procedural":
        res = report.procedural_results(outs)
    else:
        res = report.sequential_results(outs, parse=_parse_eval())
    meta: dict[str, Any] = {"suite": cfg.suite, "seed": cfg.seed, "episodes": len(specs), "methods": list(methods),
            "engine": cfg.engine, "backend": cfg.backend, "workers": cfg.workers, "user": cfg.user,
            "parser": getattr(cfg.run_config, "parser", "offline") if cfg.run_config is not None else "offline",
            "machine": report.machine(), "command": cfg.command,
            "timing": _timing(results, wall, len(specs)),
            "crashed": sum(1 for r in results if r.meta.get("crashed")),
            "errors": [{"episode": o.episode_id, "method": o.method, "error": o.error}
                       for o in outs if o.error]}
    res = {**res, "meta": meta, "episodes_per_second": meta["timing"]["episodes_per_second"]}
    if cfg.out is not None:
        write_outputs(res, results, cfg)
    return res


def _timing(results: Sequence[EpisodeResult], wall: float, n: int) -> dict[str, float | None]:
    return {"seconds": round(wall, 3), "episodes_per_second": round(n / wall, 2) if wall > 0 else None,
            "generation_seconds": round(sum(r.generation_seconds for r in results), 3),
            "worker_seconds": round(sum(r.seconds for r in results), 3)}


def _parse_eval() -> dict[str, Any] | None:
    from .sequential import load_parse_eval, parse_exact_match
    try:
        return {"split": "test", **parse_exact_match(load_parse_eval("test"))}
    except ImportError as e:  # the parser is not installed
        log.warning("parse evaluation skipped: %s", e)
        return None


def write_outputs(res: dict[str, Any], results: Sequence[EpisodeResult], cfg: SuiteConfig) -> list[Path]:
    """results.json, report.md, episodes.jsonl (one outcome per line) and the plots."""
    out = Path(cfg.out)  # type: ignore[arg-type]
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ConfigError("--out", f"cannot create {out}: {e.strerror}") from None
    written = [report.write_json(res, out / "results.json")]
    meta = res["meta"]
    md = {"stress": report.stress_markdown, "procedural": report.procedural_markdown,
          "sequential": report.sequential_markdown}[cfg.suite](res, meta)
    (out / "report.md").write_text(md, encoding="utf-8")
    written.append(out / "report.md")
    import json
    with open(out / "episodes.jsonl", "w", encoding="utf-8") as fh:
        for r in results:
            for o in r.outcomes:
                fh.write(json.dumps(o.to_json()) + "\n")
    written.append(out / "episodes.jsonl")
    if cfg.plots:
        written += _plots(res, cfg.suite, out)
    return written


def _plots(res: dict[str, Any], suite: str, out: Path) -> list[Path]:
    from . import paper
    paths = []
    if suite == "stress":
        groups = {m: Counts(**d["S2-S4"]["counts"]) for m, d in res["methods"].items()}
        ref = {k: Counts(*v) for k, v in paper.FIG_4.items()}
        paths.append(report.plot_decomposition(groups, out / "decomposition_s2_s4.png",
                                               title="Outcome decomposition over S2-S4", reference=ref))
    elif suite == "procedural":
        paths.append(report.plot_clutter(res, out / "ce_vs_clutter.png"))
        groups = {m: Counts(**d["counts"]) for m, d in res["methods"].items()}
        paths.append(report.plot_decomposition(groups, out / "decomposition_solvable.png",
                                               title="Procedural suite, solvable episodes: C/I/F/D"))
        hn = {m: Counts(**d["hard_negative_counts"]) for m, d in res["methods"].items()}
        paths.append(report.plot_decomposition(hn, out / "decomposition_hard_negative.png",
                                               title="Procedural suite, hard negatives (D is correct)"))
    else:
        groups = {}
        for m, d in res["methods"].items():
            if d.get("all"):
                s = d["all"]
                groups[m] = Counts(s["completion"]["num"], s["wrong_id"]["num"],
                                   max(0, s["primitives"] - s["completion"]["num"] - s["wrong_id"]["num"]
                                       - s["defer"]["num"]), s["defer"]["num"])
        if groups:
            paths.append(report.plot_decomposition(groups, out / "decomposition_primitives.png",
                                                   title="Sequences: primitives correct / wrong-ID / "
                                                         "failed or not reached / deferred"))
    return paths

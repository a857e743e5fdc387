"""Grounding latency: ``ground_primitive`` against the per-row reference, on one grid.

For every (objects, anchors, frames) case the benchmark builds the seeded scene and query
of :func:`refguard.bench.scenes.perf_case`, then times

- ``ground_primitive(scene, query)`` — the whole primitive from a :class:`Scene`: scene
  graph, joint table, belief statistics, diagnosis, decision, contract and question —
  ``repeats`` times after ``warmup`` untimed calls;
- ``build_table(SceneGraph(scene), query)`` alone — the same work the reference does (the
  scored, pruned, normalised table and its belief), for a like-for-like ratio;
- :func:`refguard.bench.reference.reference_table` on the same scene and query, in the same
  process, ``min(repeats, reference_budget_s / t_1)`` times (at least
  ``reference_min_repeats``), t_1 being its first, untimed call: it is slow on big cases.

The three are interleaved (:func:`time_round_robin`) so that load from other processes hits
them alike. Latencies are wall-clock (``time.perf_counter_ns``) per call, with the garbage
collector left on; ``min_ms`` is the fastest call, the figure least disturbed by load. p50
and p95 use linear interpolation between order statistics; ``speedup`` is reference p50 /
``ground_primitive`` p50 and ``table_speedup`` reference p50 / table p50. Each case also
checks that the core table and the reference give the same rows, scores and belief
(``agree``).

Large scenes (issue 12): :func:`run_large_case` grounds the instructions of
:data:`refguard.bench.scenes.LARGE_QUERIES` (parsed by the offline parser, as a user types
them) on :func:`refguard.bench.scenes.large_scene` scenes of 500 / 2,000 / 10,000 objects,
of which the instruction names only a few, and reports the latency of ``ground_primitive``
(p50 / p95 / min of warm calls, and the first, cold call), its peak memory (tracemalloc
peak of one warm call: every Python and numpy allocation it makes), the time to validate
the scene (``parse_scene`` of its JSON), and the reference's latency and ratio on the same
scene. Goals: "pick the red pepper" (``simple``) p50 <= 50 ms at 2,000 objects and <= 300 ms
and <= 500 MB at 10,000.
"""

from __future__ import annotations

import logging
import math
import os
import platform
import time
import tracemalloc
from dataclasses import asdict, dataclass, field
from itertools import product
from typing import Any, Callable, Sequence

import numpy as np

from ..errors import ConfigError
from ..graph import SceneGraph
from ..grounding import GroundingConfig, ground_primitive
from ..hypotheses import build_table
from .reference import reference_table, table_differences
from .scenes import (LARGE_NAMED, LARGE_OBJECTS, LARGE_QUERIES, PERF_ANCHORS, PERF_FRAMES, PERF_OBJECTS, BenchCase,
                     large_scene, perf_case)

log = logging.getLogger(__name__)

#: the latency goal of issue 2, item 11
GOAL_CASE = (20, 2, 3)
GOAL_P50_MS = 1.0
GOAL_SPEEDUP = 50.0

#: the large-scene goals of issue 12 ("pick the red pepper"): objects -> (p50 ms, peak MB or None)
LARGE_GOALS: dict[int, tuple[float, float | None]] = {2_000: (50.0, None), 10_000: (300.0, 500.0)}
LARGE_GOAL_QUERY = "simple"

FULL_GRID: tuple[tuple[int, int, int], ...] = tuple(product(PERF_OBJECTS, PERF_ANCHORS, PERF_FRAMES))
QUICK_GRID: tuple[tuple[int, int, int], ...] = ((5, 1, 2), (10, 2, 3))


@dataclass(frozen=True)
class PerfConfig:
    """What ``refguard bench perf`` runs.

    cases: (objects, anchors, frames) grid points (default: {5, 10, 20, 50} x {0, 1, 2} x
    {1, 2, 3}). repeats: timed core calls per case (default 200). warmup: untimed calls
    before timing (default 5 for the core, 1 for the reference). reference_budget_s: wall
    time the reference may take per case (default 2 s); it runs at most ``repeats`` and at
    least ``reference_min_repeats`` (default 3) calls. reference_cache_pairs: let the
    reference memoise pair geometry within a call (default True, the stronger baseline;
    False recomputes every pair quantity in every row). seed: scene seed. large: object
    counts of the large-scene cases (default 500, 2,000, 10,000; empty to skip them),
    each run with every query of ``large_queries`` (default all of
    :data:`refguard.bench.scenes.LARGE_QUERIES`); large_repeats: timed calls per large
    case (default 10; the reference runs within ``reference_budget_s`` as above).
    """

    cases: tuple[tuple[int, int, int], ...] = FULL_GRID
    large: tuple[int, ...] = LARGE_OBJECTS
    large_queries: tuple[str, ...] = tuple(LARGE_QUERIES)
    large_repeats: int = 10
    seed: int = 0
    repeats: int = 200
    warmup: int = 5
    reference_budget_s: float = 2.0
    reference_min_repeats: int = 3
    reference_cache_pairs: bool = True

    def __post_init__(self):
        for name in ("repeats", "reference_min_repeats", "large_repeats"):
            v = getattr(self, name)
            if not isinstance(v, int) or isinstance(v, bool) or v < 1:
                raise ConfigError(name, f"must be an integer >= 1, got {v!r}")
        if not isinstance(self.warmup, int) or isinstance(self.warmup, bool) or self.warmup < 0:
            raise ConfigError("warmup", f"must be an integer >= 0, got {self.warmup!r}")
        b = self.reference_budget_s
        if not isinstance(b, (int, float)) or isinstance(b, bool) or not math.isfinite(b) or b <= 0:
            raise ConfigError("reference_budget_s", f"must be a number > 0, got {b!r}")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool):
            raise ConfigError("seed", f"must be an integer, got {self.seed!r}")
        if not self.cases and not self.large:
            raise ConfigError("cases", "needs at least one (objects, anchors, frames) case or large case")
        from ..limits import MAX_OBJECTS
        for n in self.large:
            if not isinstance(n, int) or isinstance(n, bool) or not len(LARGE_NAMED) <= n <= MAX_OBJECTS:
                raise ConfigError("large", f"object counts must be integers from {len(LARGE_NAMED)} to "
                                           f"{MAX_OBJECTS}, got {n!r}")
        for q in self.large_queries:
            if q not in LARGE_QUERIES:
                raise ConfigError("large_queries", f"unknown query {q!r} (known: {', '.join(LARGE_QUERIES)})")
        for c in self.cases:
            if len(c) != 3 or c[1] not in PERF_ANCHORS or c[2] not in PERF_FRAMES or c[0] < 4:
                raise ConfigError("cases", f"bad case {c!r}: objects >= 4, anchors in {PERF_ANCHORS}, "
                                           f"frames in {PERF_FRAMES}")

    @staticmethod
    def quick(*, seed: int = 0) -> "PerfConfig":
        """Two small cases with few repeats, for tests and smoke runs."""
        return PerfConfig(cases=QUICK_GRID, seed=seed, repeats=15, warmup=2, reference_budget_s=0.25, large=())


@dataclass(frozen=True)
class CaseResult:
    """Latency figures of one case (milliseconds)."""

    objects: int
    anchors: int
    frames: int
    table_frames: int    # frames in the joint table (setup 3 scores 2: robot, user)
    rows: int            # valid rows of the table
    table_rows: int      # rows before pruning: F x prod(candidates)
    p50_ms: float
    p95_ms: float
    min_ms: float        # fastest call: the least disturbed by other processes
    table_p50_ms: float  # SceneGraph + build_table only
    reference_p50_ms: float
    reference_p95_ms: float
    reference_min_ms: float
    speedup: float
    table_speedup: float
    repeats: int
    reference_repeats: int
    decision: str
    agree: bool
    differences: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d["differences"] = list(self.differences)
        for k in ("p50_ms", "p95_ms", "min_ms", "table_p50_ms", "reference_p50_ms", "reference_p95_ms",
                  "reference_min_ms"):
            d[k] = round(d[k], 4)
        d["speedup"] = round(d["speedup"], 2)
        d["table_speedup"] = round(d["table_speedup"], 2)
        return d


@dataclass(frozen=True)
class LargeCaseResult:
    """Figures of one large-scene case: latency (ms), peak memory (MB) and the reference."""

    objects: int
    query: str            # key of LARGE_QUERIES
    instruction: str
    decision: str
    reason: str
    rows: int             # valid rows of the table
    p50_ms: float
    p95_ms: float
    min_ms: float
    first_ms: float       # the first call on the scene (cold caches)
    repeats: int
    peak_mb: float        # tracemalloc peak of one warm ground_primitive call
    validate_ms: float    # parse_scene of the scene's JSON (what the CLI pays on top)
    reference_p50_ms: float
    reference_repeats: int
    speedup: float        # reference p50 / ground_primitive p50
    agree: bool
    differences: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        d = asdict(self)
        d["differences"] = list(self.differences)
        for k in ("p50_ms", "p95_ms", "min_ms", "first_ms", "validate_ms", "reference_p50_ms"):
            d[k] = round(d[k], 3)
        d["peak_mb"] = round(d["peak_mb"], 2)
        d["speedup"] = round(d["speedup"], 2)
        return d


@dataclass(frozen=True)
class PerfReport:
    cases: tuple[CaseResult, ...]
    machine: dict[str, Any]
    config: PerfConfig = field(repr=False)
    large: tuple[LargeCaseResult, ...] = ()

    def large_case(self, objects: int, query: str) -> LargeCaseResult | None:
        for c in self.large:
            if (c.objects, c.query) == (objects, query):
                return c
        return None

    def large_goals(self) -> list[dict[str, Any]]:
        """The large-scene goals of issue 12 for the cases that were run."""
        out = []
        for n, (ms, mb) in LARGE_GOALS.items():
            c = self.large_case(n, LARGE_GOAL_QUERY)
            if c is None:
                continue
            met = c.p50_ms <= ms and (mb is None or c.peak_mb <= mb)
            out.append({"objects": n, "query": LARGE_QUERIES[LARGE_GOAL_QUERY], "p50_ms_max": ms,
                        "peak_mb_max": mb, "p50_ms": round(c.p50_ms, 3), "peak_mb": round(c.peak_mb, 2),
                        "met": met})
        return out

    def case(self, objects: int, anchors: int, frames: int) -> CaseResult | None:
        for c in self.cases:
            if (c.objects, c.anchors, c.frames) == (objects, anchors, frames):
                return c
        return None

    def goal(self) -> dict[str, Any] | None:
        """The issue's goal (20 objects x 2 anchors x 3 frames: p50 <= 1 ms and >= 50x the
        reference), when that case was run."""
        c = self.case(*GOAL_CASE)
        if c is None:
            return None
        return {"case": list(GOAL_CASE), "p50_ms_max": GOAL_P50_MS, "speedup_min": GOAL_SPEEDUP,
                "p50_ms": round(c.p50_ms, 4), "speedup": round(c.speedup, 2),
                "met": c.p50_ms <= GOAL_P50_MS and c.speedup >= GOAL_SPEEDUP}

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"cases": [c.to_json() for c in self.cases], "machine": self.machine,
                               "seed": self.config.seed,
                               "reference_cache_pairs": self.config.reference_cache_pairs}
        g = self.goal()
        if g is not None:
            out["goal"] = g
        if self.large:
            out["large"] = [c.to_json() for c in self.large]
            out["large_goals"] = self.large_goals()
        return out


# ----------------------------------------------------------------------------------------

def machine_info() -> dict[str, Any]:
    """CPU model (``model name`` of /proc/cpuinfo, as ``lscpu`` shows it), logical cores,
    Python and numpy versions, the platform string, and the 1-minute load average when the
    report is made (other processes on the machine inflate the figures)."""
    from ..eval.report import cpu_model
    model = cpu_model() or platform.processor() or platform.machine()
    try:
        usable = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        usable = os.cpu_count() or 1
    try:
        load: float | None = round(os.getloadavg()[0], 2)
    except (AttributeError, OSError):
        load = None
    return {"cpu": model, "cores": os.cpu_count() or 1, "usable_cores": usable,
            "python": platform.python_version(), "numpy": np.__version__, "platform": platform.platform(),
            "load_average_1min": load}


def percentile(values: Sequence[float], q: float) -> float:
    """q-th percentile (0 <= q <= 100) by linear interpolation between order statistics:
    x_(k) + (x_(k+1) - x_(k)) * frac with position (n - 1) q / 100."""
    if not values:
        raise ValueError("values: need at least one value")
    if not 0.0 <= q <= 100.0:
        raise ValueError(f"q: must be in [0, 100], got {q}")
    xs = sorted(values)
    pos = (len(xs) - 1) * q / 100.0
    lo = math.floor(pos)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


def time_round_robin(fns: Sequence[Callable[[], object]], counts: Sequence[int]) -> list[list[float]]:
    """Wall time (ms) of ``counts[k]`` calls of ``fns[k]``, interleaved.

    There are max(counts) rounds; function k runs in rounds spread evenly over them (every
    max(counts) / counts[k] rounds), so a burst of load from other processes lands on all
    functions alike instead of on whichever happened to be running.
    """
    if len(fns) != len(counts) or not fns:
        raise ValueError("counts: need one count per function")
    if any(c < 0 for c in counts):
        raise ValueError(f"counts: must be >= 0, got {list(counts)}")
    rounds = max(counts)
    out: list[list[float]] = [[] for _ in fns]
    due = [0.0] * len(fns)
    for r in range(rounds):
        for k, fn in enumerate(fns):
            if len(out[k]) < counts[k] and r >= due[k]:
                t0 = time.perf_counter_ns()
                fn()
                out[k].append((time.perf_counter_ns() - t0) / 1e6)
                due[k] += rounds / counts[k]
    return out


def run_case(case: BenchCase, config: PerfConfig = PerfConfig(), *,
             grounding: GroundingConfig = GroundingConfig()) -> CaseResult:
    """Time one case and check the core against the reference on it."""
    scene, query = case.scene, case.query
    contract = ground_primitive(scene, query, config=grounding)
    table = contract.table
    assert table is not None
    cache = config.reference_cache_pairs
    ref = reference_table(scene, query, config=grounding.table, cache_pairs=cache)
    diffs = table_differences(table, ref)
    if diffs:
        log.warning("case %s: core and reference differ: %s", (case.objects, case.anchors, case.frames),
                    "; ".join(diffs))
    run_core = lambda: ground_primitive(scene, query, config=grounding)  # noqa: E731
    run_table = lambda: build_table(SceneGraph(scene), query, held=scene.held,  # noqa: E731
                                    config=grounding.table)
    run_ref = lambda: reference_table(scene, query, config=grounding.table, cache_pairs=cache)  # noqa: E731
    for _ in range(config.warmup):
        run_core()
        run_table()
    t0 = time.perf_counter()
    run_ref()  # warm-up, and the cost estimate that sets how often the reference runs
    first = time.perf_counter() - t0
    n_ref = min(config.repeats, int(config.reference_budget_s / max(first, 1e-9)))
    n_ref = max(n_ref, config.reference_min_repeats)
    core_ms, table_ms, ref_ms = time_round_robin((run_core, run_table, run_ref),
                                                 (config.repeats, config.repeats, n_ref))
    p50, ref_p50, tab_p50 = percentile(core_ms, 50), percentile(ref_ms, 50), percentile(table_ms, 50)
    table_rows = len(table.frames) * math.prod(len(v.candidates) for v in table.variables) \
        if table.variables else 0
    return CaseResult(
        objects=case.objects, anchors=case.anchors, frames=case.frames, table_frames=len(table.frames),
        rows=table.n_rows,
        table_rows=table_rows, p50_ms=p50, p95_ms=percentile(core_ms, 95), min_ms=min(core_ms),
        reference_p50_ms=ref_p50, table_p50_ms=tab_p50, reference_p95_ms=percentile(ref_ms, 95),
        reference_min_ms=min(ref_ms),
        speedup=ref_p50 / p50 if p50 > 0 else math.inf,
        table_speedup=ref_p50 / tab_p50 if tab_p50 > 0 else math.inf,
        repeats=len(core_ms), reference_repeats=len(ref_ms), decision=contract.decision,
        agree=not diffs, differences=diffs)


def run_large_case(objects: int, query: str, config: PerfConfig = PerfConfig(), *,
                   grounding: GroundingConfig = GroundingConfig()) -> LargeCaseResult:
    """Time one large-scene case (module docstring): ``config.large_repeats`` warm calls
    of ``ground_primitive`` interleaved with the reference, one traced call for the peak
    memory, and the core table checked against the reference."""
    from ..language import parse
    from ..scene import parse_scene

    scene = large_scene(objects, seed=config.seed)
    data = scene.to_json()
    t0 = time.perf_counter()
    parse_scene(data)
    validate_ms = (time.perf_counter() - t0) * 1e3
    text = LARGE_QUERIES[query]
    program = parse(text)
    if not program.primitives:
        raise ConfigError("large_queries", f"{text!r} does not parse: {program.error}")
    q = program.primitives[0]
    t0 = time.perf_counter()
    contract = ground_primitive(scene, q, config=grounding)
    first_ms = (time.perf_counter() - t0) * 1e3
    assert contract.table is not None
    cache = config.reference_cache_pairs
    run_core = lambda: ground_primitive(scene, q, config=grounding)  # noqa: E731
    run_ref = lambda: reference_table(scene, q, config=grounding.table, cache_pairs=cache)  # noqa: E731
    t0 = time.perf_counter()
    ref = run_ref()
    ref_first = time.perf_counter() - t0
    diffs = table_differences(contract.table, ref)
    if diffs:
        log.warning("large case %d/%s: core and reference differ: %s", objects, query, "; ".join(diffs))
    tracemalloc.start()
    try:
        run_core()
        peak_mb = tracemalloc.get_traced_memory()[1] / 1e6
    finally:
        tracemalloc.stop()
    n_ref = max(min(config.large_repeats, int(config.reference_budget_s / max(ref_first, 1e-9))),
                config.reference_min_repeats)
    core_ms, ref_ms = time_round_robin((run_core, run_ref), (config.large_repeats, n_ref))
    p50, ref_p50 = percentile(core_ms, 50), percentile(ref_ms, 50)
    return LargeCaseResult(objects=objects, query=query, instruction=text, decision=contract.decision,
                           reason=contract.reason, rows=contract.table.n_rows, p50_ms=p50,
                           p95_ms=percentile(core_ms, 95), min_ms=min(core_ms), first_ms=first_ms,
                           repeats=len(core_ms), peak_mb=peak_mb, validate_ms=validate_ms,
                           reference_p50_ms=ref_p50, reference_repeats=len(ref_ms),
                           speedup=ref_p50 / p50 if p50 > 0 else math.inf, agree=not diffs, differences=diffs)


def run_perf(config: PerfConfig = PerfConfig(), *, grounding: GroundingConfig = GroundingConfig(),
             progress: Callable[[CaseResult], None] | None = None,
             large_progress: Callable[[LargeCaseResult], None] | None = None) -> PerfReport:
    """Run every case of ``config`` in order, then the large-scene cases; ``progress`` /
    ``large_progress`` are called after each."""
    results = []
    for objects, anchors, frames in config.cases:
        case = perf_case(objects, anchors, frames, seed=config.seed)
        r = run_case(case, config, grounding=grounding)
        log.info("perf %dx%dx%d: p50 %.3f ms, reference %.3f ms", objects, anchors, frames, r.p50_ms,
                 r.reference_p50_ms)
        results.append(r)
        if progress is not None:
            progress(r)
    large = []
    for n in config.large:
        for query in config.large_queries:
            lr = run_large_case(n, query, config, grounding=grounding)
            log.info("perf large %d %s: p50 %.2f ms, peak %.1f MB", n, query, lr.p50_ms, lr.peak_mb)
            large.append(lr)
            if large_progress is not None:
                large_progress(lr)
    return PerfReport(tuple(results), machine_info(), config, tuple(large))


def profile_case(case: BenchCase, *, repeats: int = 300, top: int = 25, sort: str = "tottime",
                 grounding: GroundingConfig = GroundingConfig()) -> str:
    """cProfile of ``repeats`` calls of ``ground_primitive`` on ``case``: the ``top``
    functions by ``sort`` (``tottime`` or ``cumulative``), as pstats prints them.

    cProfile adds a fixed cost per Python call, so it overstates code made of many small
    calls; use it to see where the calls go, and the timings of :func:`run_case` for how
    long they take."""
    import cProfile
    import io
    import pstats
    if sort not in ("tottime", "cumulative"):
        raise ConfigError("sort", f"must be 'tottime' or 'cumulative', got {sort!r}")
    for _ in range(5):
        ground_primitive(case.scene, case.query, config=grounding)
    prof = cProfile.Profile()
    prof.enable()
    for _ in range(repeats):
        ground_primitive(case.scene, case.query, config=grounding)
    prof.disable()
    buf = io.StringIO()
    pstats.Stats(prof, stream=buf).strip_dirs().sort_stats(sort).print_stats(top)
    return buf.getvalue()


def render_table(report: PerfReport):
    """A rich Table of the report."""
    from rich.table import Table
    m = report.machine
    t = Table(title="refguard bench perf: ground_primitive vs per-row reference",
              caption=f"{m['cpu']}, {m['cores']} cores, Python {m['python']}, numpy {m['numpy']}, "
                      f"load {m['load_average_1min']}; seed {report.config.seed}; reference "
                      f"{'memoised' if report.config.reference_cache_pairs else 'naive'}; times in ms; "
                      f"rows = valid/all; table = SceneGraph + build_table only")
    for col in ("objects", "anchors", "frames", "table F", "rows", "p50", "p95", "table p50", "ref p50",
                "speedup", "table x", "agree"):
        t.add_column(col, justify="left" if col == "agree" else "right")
    for c in report.cases:
        t.add_row(str(c.objects), str(c.anchors), str(c.frames), str(c.table_frames), f"{c.rows}/{c.table_rows}",
                  f"{c.p50_ms:.3f}", f"{c.p95_ms:.3f}", f"{c.table_p50_ms:.3f}", f"{c.reference_p50_ms:.2f}",
                  f"{c.speedup:.1f}x", f"{c.table_speedup:.1f}x",
                  "yes" if c.agree else "[red]NO[/red]")
    return t


def render_large_table(report: PerfReport):
    """A rich Table of the large-scene cases of the report."""
    from rich.table import Table
    t = Table(title="large scenes: ground_primitive on N objects, the instruction names a few",
              caption="times in ms (p50 / p95 / first = cold caches); peak = tracemalloc peak of one call; "
                      "validate = parse_scene of the scene JSON; ref = per-row reference, same scene")
    for col in ("objects", "query", "decision", "rows", "p50", "p95", "first", "peak MB", "validate",
                "ref p50", "speedup", "agree"):
        t.add_column(col, justify="left" if col in ("query", "decision", "agree") else "right")
    for c in report.large:
        t.add_row(f"{c.objects:,}", c.query, f"{c.decision} ({c.reason})", str(c.rows), f"{c.p50_ms:.2f}",
                  f"{c.p95_ms:.2f}", f"{c.first_ms:.1f}", f"{c.peak_mb:.1f}", f"{c.validate_ms:.1f}",
                  f"{c.reference_p50_ms:.1f}", f"{c.speedup:.1f}x", "yes" if c.agree else "[red]NO[/red]")
    return t

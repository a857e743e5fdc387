"""Running a suite: episode specs -> (generate, run every method) in a process pool or Ray.

A suite is a list of :class:`EpisodeSpec` (what to generate, with its seed). A worker
generates the episode from its spec and runs every method on it, so generation is
parallel too and each episode's result depends only on its spec: the outcomes are the
same for any number of workers and either backend (tested).

Engines (the environment the one agent, :class:`~refguard.runtime.agent.Agent`, runs
every method on; :func:`refguard.eval.agent_runner.run_method`):

- ``grounding``: :class:`~refguard.runtime.symbolic_env.SymbolicEnv` -- fast noisy
  observations of the true layout without geometry, symbolic execution by pose. This is
  ``--fast``.
- ``render``: :class:`~refguard.runtime.rendered_env.RenderedEnv` -- every observation
  rendered and perceived in MuJoCo; execution stays symbolic.
- ``scene``: :class:`~refguard.runtime.scene_env.SceneEnv` (occlusion-aware perception,
  symbolic execution with grasp checks).
- ``sim``: :class:`~refguard.runtime.sim_env.SimEnv` (MuJoCo rendering, perception and
  physical execution).

Backends: ``process`` (a :class:`concurrent.futures.ProcessPoolExecutor`, default) and
``ray`` (Ray tasks; needs the ``ray`` extra).
"""

from __future__ import annotations

import logging
import os
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import Callable, Iterable, Sequence

from ..errors import ConfigError
from .agent_runner import ENGINES
from .episodes import Episode, EpisodeOutcome

log = logging.getLogger(__name__)

BACKENDS = ("process", "ray")


@dataclass(frozen=True)
class EpisodeSpec:
    """What to generate: ``kind`` names the generator (``stress``, ``procedural``,
    ``sequence``, ``held-out``, ``checkpoint``), ``args`` its arguments."""

    kind: str
    args: tuple = ()
    seed: int = 0
    namespace: str = "eval"

    def make(self) -> Episode:
        if self.kind == "stress":
            from .stress import stress_episode
            setting, index = self.args
            return stress_episode(setting, index, seed=self.seed, namespace=self.namespace)
        if self.kind == "procedural":
            from .procedural import procedural_episode
            clutter, index, hn = self.args
            return procedural_episode(clutter, index, hard_negative=hn, seed=self.seed, namespace=self.namespace)
        if self.kind == "sequence":
            from .sequential import sequence_episode
            length, index = self.args
            return sequence_episode(length, index, seed=self.seed, namespace=self.namespace)
        if self.kind == "held-out":
            from .sequential import held_out_episode
            (index,) = self.args
            return held_out_episode(index, seed=self.seed, namespace=self.namespace)
        if self.kind == "checkpoint":
            from .sequential import checkpoint_episode
            (index,) = self.args
            return checkpoint_episode(index, seed=self.seed, namespace=self.namespace)
        raise ConfigError("spec.kind", f"unknown episode kind {self.kind!r}")


@dataclass(frozen=True)
class RunOptions:
    """What every worker needs: methods, engine and the run configuration."""

    methods: tuple[str, ...]
    engine: str = "grounding"
    config: object = None  # refguard.eval.methods.RunConfig (None: defaults)
    user: str = "none"

    def __post_init__(self):
        if self.engine not in ENGINES:
            raise ConfigError("engine", f"must be one of {', '.join(ENGINES)}, got {self.engine!r}")
        if self.user not in ("none", "simulated"):
            raise ConfigError("user", f"must be none or simulated, got {self.user!r}")


@dataclass(frozen=True)
class EpisodeResult:
    """One episode's outcomes (one per method) and its wall time."""

    index: int
    episode_id: str
    outcomes: tuple[EpisodeOutcome, ...]
    seconds: float
    generation_seconds: float
    meta: dict = field(default_factory=dict)


def run_spec(index: int, spec: EpisodeSpec, options: RunOptions) -> EpisodeResult:
    """Generate one episode and run every method on it (the unit of work of a worker).

    An exception inside a method's episode does not escape: it becomes that method's
    outcome, class F, with the exception (``Type: message``) as ``error`` and its traceback
    (:func:`errored`), and the run goes on (the report names every such error)."""
    t0 = time.perf_counter()
    ep = spec.make()
    t1 = time.perf_counter()
    from .agent_runner import run_method
    outs = []
    for m in options.methods:
        try:
            outs.append(run_method(ep, m, options.config, engine=options.engine, user=options.user))
        except Exception as e:  # noqa: BLE001 - recorded, never silent
            import traceback
            log.error("%s / %s raised %s: %s", ep.id, m, type(e).__name__, e)
            outs.append(errored(ep, m, f"{type(e).__name__}: {e}", traceback.format_exc()))
    return EpisodeResult(index, ep.id, tuple(outs), time.perf_counter() - t0, t1 - t0)


def errored(ep: Episode, method: str, error: str, tb: str | None = None) -> EpisodeOutcome:
    """The outcome of an episode that ended in an exception (or a dead worker): class F
    (the system failed; not a deferral), its first primitive marked ``error``, the error
    and its traceback kept."""
    from .episodes import PrimitiveRecord
    return EpisodeOutcome(ep.id, ep.suite, ep.setting, ep.condition, method, ep.hard_negative, ep.clutter, "F",
                   (PrimitiveRecord(ep.steps[0].action, "error", error[:200], None, None, None, "F"),),
                   ep.n_primitives, 0.0, ep.perturbation.kind if ep.perturbation else None,
                   error=error, traceback=tb)


def _run_chunk(chunk: Sequence[tuple[int, EpisodeSpec]], options: RunOptions) -> list[EpisodeResult]:
    return [run_spec(i, s, options) for i, s in chunk]


def _chunks(items: list, size: int) -> list[list]:
    return [items[k:k + size] for k in range(0, len(items), size)]


def run_specs(specs: Sequence[EpisodeSpec], options: RunOptions, *, workers: int = 2, backend: str = "process",
              progress: Callable[[int, int], None] | None = None, chunk_size: int | None = None,
              ray_address: str | None = None) -> list[EpisodeResult]:
    """Run every spec; results in spec order whatever the worker count or backend.

    workers: processes (or Ray CPUs); 1 runs in this process. progress(done, total) is
    called as results arrive.
    """
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ConfigError("--workers", f"must be an integer >= 1, got {workers!r}")
    if backend not in BACKENDS:
        raise ConfigError("--backend", f"must be one of {', '.join(BACKENDS)}, got {backend!r}")
    items = list(enumerate(specs))
    total = len(items)
    results: list[EpisodeResult] = []
    if backend == "ray":
        results = _run_ray(items, options, workers=workers, progress=progress, address=ray_address)
    elif workers == 1 or total <= 1:
        for i, s in items:
            results.append(run_spec(i, s, options))
            if progress:
                progress(len(results), total)
    else:
        size = chunk_size or max(1, min(8, total // (workers * 8) or 1))
        results = _run_pool(items, options, workers=workers, size=size, progress=progress)
    results.sort(key=lambda r: r.index)
    return results


def _run_pool(items, options: RunOptions, *, workers: int, size: int, progress) -> list[EpisodeResult]:
    """The process pool, surviving a worker that dies (a simulator crash). After a crash the
    unfinished specs run one at a time in ``workers`` single-process lanes, so a crash names
    its spec; a spec that kills its worker twice gets one error outcome per method
    (:func:`errored`: class F, the error names the spec; logged, and counted in the run's
    meta). A Python exception never kills a worker: :func:`run_spec` records it."""
    import multiprocessing as mp
    from concurrent.futures import as_completed
    from concurrent.futures.process import BrokenProcessPool
    ctx = mp.get_context("spawn" if options.engine in ("sim", "render") else "fork")
    total = len(items)
    results: list[EpisodeResult] = []
    done_idx: set[int] = set()
    try:
        with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
            for f in as_completed([pool.submit(_run_chunk, c, options) for c in _chunks(items, size)]):
                part = f.result()
                results.extend(part)
                done_idx.update(r.index for r in part)
                if progress:
                    progress(len(results), total)
        return results
    except BrokenProcessPool:
        left = [(i, s) for i, s in items if i not in done_idx]
        log.warning("a worker died; running the %d unfinished episode(s) one by one", len(left))
    return results + _run_lanes(left, options, ctx, workers=workers, done=len(results), total=total,
                                progress=progress)


def _run_lanes(left, options: RunOptions, ctx, *, workers: int, done: int, total: int, progress
               ) -> list[EpisodeResult]:
    from collections import deque
    from concurrent.futures import FIRST_COMPLETED, wait
    from concurrent.futures.process import BrokenProcessPool
    queue = deque(left)
    strikes: dict[int, int] = {}
    lanes = [ProcessPoolExecutor(max_workers=1, mp_context=ctx) for _ in range(workers)]
    busy: dict = {}  # future -> (lane index, item)
    out: list[EpisodeResult] = []
    try:
        while queue or busy:
            used = {lane for lane, _ in busy.values()}
            for k in range(len(lanes)):
                if k not in used and queue:
                    item = queue.popleft()
                    busy[lanes[k].submit(_run_chunk, [item], options)] = (k, item)
            finished, _ = wait(list(busy), return_when=FIRST_COMPLETED)
            for f in finished:
                k, (i, s) = busy.pop(f)
                try:
                    out.extend(f.result())
                except BrokenProcessPool:
                    lanes[k].shutdown(wait=False, cancel_futures=True)
                    lanes[k] = ProcessPoolExecutor(max_workers=1, mp_context=ctx)
                    strikes[i] = strikes.get(i, 0) + 1
                    if strikes[i] >= 2:
                        log.error("episode %d (%s %s) killed its worker twice; recorded as an error",
                                  i, s.kind, s.args)
                        out.append(_crashed(i, s, options))
                    else:
                        queue.append((i, s))
                        continue
                if progress:
                    progress(done + len(out), total)
    finally:
        for p in lanes:
            p.shutdown(wait=True)
    return out


def _crashed(index: int, spec: EpisodeSpec, options: RunOptions) -> EpisodeResult:
    """An episode whose worker process died twice (a native crash: no Python exception
    to report): every method's outcome is an error naming the spec."""
    ep = spec.make()
    why = (f"WorkerDied: the worker process running {spec.kind} {spec.args} seed {spec.seed} died twice "
           f"(a native crash of the simulator or the renderer)")
    outs = tuple(errored(ep, m, why) for m in options.methods)
    return EpisodeResult(index, ep.id, outs, 0.0, 0.0, {"crashed": True})


def _run_ray(items, options: RunOptions, *, workers: int, progress, address: str | None) -> list[EpisodeResult]:
    try:
        import ray
    except ImportError:
        raise ConfigError("--backend", "ray is not installed; install the extra: pip install 'refguard[ray]'") from None
    started = False
    if not ray.is_initialized():
        kw = {"address": address} if address else {"num_cpus": workers}
        ray.init(include_dashboard=False, log_to_driver=False, ignore_reinit_error=True,
                 configure_logging=False, **kw)
        started = True
    try:
        remote = ray.remote(num_cpus=1)(_run_chunk)
        size = max(1, min(8, len(items) // (workers * 8) or 1))
        pending = [remote.remote(c, options) for c in _chunks(items, size)]
        results: list[EpisodeResult] = []
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for d in done:
                results.extend(ray.get(d))
            if progress:
                progress(len(results), len(items))
        return results
    finally:
        if started:
            ray.shutdown()


def rich_progress(label: str, enabled: bool = True):
    """A context manager yielding a ``progress(done, total)`` callback drawing a rich bar
    on stderr (a no-op when ``enabled`` is False)."""
    from contextlib import contextmanager

    @contextmanager
    def cm():
        if not enabled:
            yield None
            return
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, \
            TimeRemainingColumn
        with Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                      TimeElapsedColumn(), TimeRemainingColumn(), console=Console(stderr=True),
                      transient=False) as p:
            task = p.add_task(label, total=None)

            def update(done: int, total: int) -> None:
                p.update(task, completed=done, total=total)
            yield update
    return cm()


def outcomes_of(results: Iterable[EpisodeResult]) -> list[EpisodeOutcome]:
    return [o for r in results for o in r.outcomes]


def default_workers() -> int:
    return 2 if (os.cpu_count() or 2) >= 2 else 1

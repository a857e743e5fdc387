"""A bounded loopback load test of ``POST /v1/ground``, checked against the CLI.

``python -m refguard.serve.loadtest [--requests 2000] [--threads 8]`` starts ``refguard
serve`` in a subprocess on a free 127.0.0.1 port, computes the expected JSON of every case once with
``refguard ground --batch FILE --json`` (a subprocess: the CLI itself), then sends
``requests`` ground requests round-robin over the cases from ``threads`` client threads
(one keep-alive connection each; every case is sent once untimed first, to warm up)
and reports throughput and latency percentiles. A
response counts as an error when its status is not 200 or its JSON differs from the CLI's.
Latency percentiles are nearest-rank over all requests.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

INSTRUCTIONS = (
    "pick the eggplant left of the can",
    "pick the eggplant left of the can from the robot's view",
    "pick the eggplant and put it in the bowl",
    "pick the can",
    "pick the red pepper next to the cup and put it in the bowl near the can",
    "pick the red pepper",
    "pick the cup",
    "put the can in the bowl",
    "pick the leftmost eggplant",
    "pick the green banana",
)


@dataclass(frozen=True)
class LoadReport:
    requests: int
    threads: int
    errors: int
    mismatches: int
    seconds: float
    throughput: float
    p50_ms: float
    p99_ms: float
    max_ms: float

    def line(self) -> str:
        return (f"{self.requests} requests, {self.threads} threads: {self.throughput:.0f} req/s, "
                f"p50 {self.p50_ms:.1f} ms, p99 {self.p99_ms:.1f} ms, max {self.max_ms:.1f} ms, "
                f"{self.errors} errors, {self.mismatches} differ from the CLI ({self.seconds:.1f} s)")


def default_cases(scenes_dir: Path) -> list[dict[str, Any]]:
    """Every example scene x every instruction of :data:`INSTRUCTIONS`."""
    cases = []
    for p in sorted(scenes_dir.glob("*.json")):
        scene = json.loads(p.read_text(encoding="utf-8"))
        for ins in INSTRUCTIONS:
            cases.append({"scene": scene, "instruction": ins})
    return cases


def cli_expected(cases: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """The CLI's JSON for each case: ``refguard ground --batch FILE --json`` in a subprocess."""
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "cases.jsonl"
        path.write_text("".join(json.dumps(c) + "\n" for c in cases), encoding="utf-8")
        out = subprocess.run([sys.executable, "-m", "refguard.cli", "ground", "--batch", str(path), "--json"],
                             capture_output=True, text=True, check=True, timeout=600)
    lines = [json.loads(x) for x in out.stdout.splitlines() if x.strip()]
    if len(lines) != len(cases):
        raise RuntimeError(f"the CLI printed {len(lines)} results for {len(cases)} cases")
    return lines


def percentile(sorted_ms: Sequence[float], q: float) -> float:
    """Nearest rank: the value at rank ceil(q * n) (1-based)."""
    import math
    if not sorted_ms:
        return float("nan")
    k = max(1, math.ceil(q * len(sorted_ms)))
    return float(sorted_ms[min(k, len(sorted_ms)) - 1])


def run_load(url: str, cases: Sequence[dict[str, Any]], expected: Sequence[dict[str, Any]], *,
             requests: int = 2000, threads: int = 8, token: str | None = None) -> LoadReport:
    """Send ``requests`` ground requests over ``threads`` threads; compare with ``expected``."""
    from ..client import Client
    client = Client(url, token=token, timeout=120)
    bodies = [{"scene": c["scene"], "instruction": c["instruction"]} for c in cases]
    lat: list[list[float]] = [[] for _ in range(threads)]
    errs = [0] * threads
    bad = [0] * threads
    start = threading.Barrier(threads + 1)
    for k, b in enumerate(bodies):  # warm-up, untimed: imports, lexicon, caches
        client.request_raw("POST", "/v1/ground", b)
    client.close()

    def worker(w: int) -> None:
        start.wait()
        for i in range(w, requests, threads):
            k = i % len(cases)
            t0 = time.perf_counter()
            try:
                status, payload, _ = client.request_raw("POST", "/v1/ground", bodies[k])
            except Exception:  # counted, the run goes on
                errs[w] += 1
                continue
            lat[w].append((time.perf_counter() - t0) * 1000)
            if status != 200:
                errs[w] += 1
            elif json.loads(payload) != expected[k]:
                bad[w] += 1
        client.close()

    ts = [threading.Thread(target=worker, args=(w,), daemon=True) for w in range(threads)]
    for t in ts:
        t.start()
    start.wait()
    t0 = time.perf_counter()
    for t in ts:
        t.join()
    dt = time.perf_counter() - t0
    ms = sorted(x for xs in lat for x in xs)
    return LoadReport(requests, threads, sum(errs), sum(bad), dt, requests / dt if dt > 0 else float("inf"),
                      percentile(ms, 0.50), percentile(ms, 0.99), ms[-1] if ms else float("nan"))


class ServerProcess:
    """``refguard serve`` in a subprocess on a free 127.0.0.1 port (its own interpreter, so
    the client threads do not share its GIL); stopped with SIGTERM."""

    def __init__(self, *args: str):
        from .app import free_port
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.args = args
        self.proc: subprocess.Popen | None = None

    def __enter__(self) -> "ServerProcess":
        from ..client import Client
        self.proc = subprocess.Popen([sys.executable, "-m", "refguard.cli", "serve", "--port", str(self.port),
                                      *self.args], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        c = Client(self.url, timeout=5)
        t0 = time.monotonic()
        while True:
            try:
                c.health()
                break
            except ConnectionError:
                if self.proc.poll() is not None or time.monotonic() - t0 > 60:
                    self.__exit__()
                    raise RuntimeError(f"refguard serve did not start on {self.url}") from None
                time.sleep(0.1)
        c.close()
        return self

    def __exit__(self, *exc) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.communicate(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.communicate()


def main(argv: Sequence[str] | None = None) -> int:
    from .app import default_scenes_dir
    ap = argparse.ArgumentParser(prog="python -m refguard.serve.loadtest", description=__doc__.split("\n\n")[0])
    ap.add_argument("--requests", type=int, default=2000)
    ap.add_argument("--threads", type=int, default=8)
    ap.add_argument("--scenes", default=None, help="folder of scenes (default: examples/scenes)")
    args = ap.parse_args(argv)
    scenes = Path(args.scenes) if args.scenes else default_scenes_dir()
    if scenes is None:
        print("error: --scenes: no examples/scenes folder found; give one", file=sys.stderr)
        return 2
    cases = default_cases(scenes)
    expected = cli_expected(cases)
    with ServerProcess() as srv:
        report = run_load(srv.url, cases, expected, requests=args.requests, threads=args.threads)
    try:
        load = "load average %.1f %.1f %.1f" % os.getloadavg()
    except OSError:
        load = "load average unknown"
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}, {load}; {len(cases)} distinct cases, server in a subprocess")
    print(report.line())
    return 0 if report.errors == 0 and report.mismatches == 0 else 1


if __name__ == "__main__":
    sys.exit(main())

"""Loopback load on POST /v1/ground: 0 errors and every response equal to the CLI's JSON.
The full run (2,000 requests, 8 threads; docs/benchmarks.md) is slow; CI runs 160 / 4."""

from __future__ import annotations

import pytest

pytest.importorskip("fastapi", reason="the serve extra (fastapi, uvicorn) is not installed")

from refguard.serve.app import default_scenes_dir  # noqa: E402
from refguard.serve.loadtest import ServerProcess, cli_expected, default_cases, percentile, run_load  # noqa: E402


@pytest.fixture(scope="module")
def cases():
    scenes = default_scenes_dir()
    assert scenes is not None, "examples/scenes not found"
    cs = default_cases(scenes)
    return cs, cli_expected(cs)


def _run(cases, n, threads):
    cs, expected = cases
    assert any(e["primitives"] and e["primitives"][0]["decision"] == "clarify" for e in expected)
    assert any(e["primitives"] and e["primitives"][0]["decision"] == "execute" for e in expected)
    with ServerProcess() as srv:
        report = run_load(srv.url, cs, expected, requests=n, threads=threads)
    print(report.line())
    assert report.errors == 0 and report.mismatches == 0, report.line()
    return report


def test_load_small(cases):
    _run(cases, 160, 4)


@pytest.mark.slow
def test_load_2000_requests_8_threads(cases):
    _run(cases, 2000, 8)


def test_percentile_nearest_rank():
    xs = [float(i) for i in range(1, 101)]
    assert percentile(xs, 0.5) == 50.0 and percentile(xs, 0.99) == 99.0 and percentile(xs, 1.0) == 100.0
    assert percentile([3.0], 0.99) == 3.0

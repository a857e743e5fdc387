"""Large-scene cases of ``refguard bench perf`` (issue 12): seeded, deterministic scenes of
many objects of which the instruction names a few; the bench reports time and peak memory
beside the reference. No timed assertions: the figures belong to the benchmark; the tests
check what the cases ground to, that the core agrees with the reference, and the memory
bound (tracemalloc counts allocations, not time, so load does not move it)."""

from __future__ import annotations

import json

import pytest

from refguard.bench.perf import LARGE_GOALS, PerfConfig, run_large_case, run_perf
from refguard.bench.scenes import LARGE_NAMED, LARGE_QUERIES, large_scene
from refguard.cli import main
from refguard.errors import ConfigError

EXPECTED = {"simple": ("clarify", "target-ambiguous"),  # two red peppers
            "relational": ("execute", "confident-target"),
            "between": ("execute", "confident-target")}


def test_large_scene_is_seeded_and_names_few_objects():
    a, b = large_scene(600, seed=3), large_scene(600, seed=3)
    assert a == b and len(a.objects) == 600
    assert large_scene(600, seed=4) != a
    cats = [o.category for o in a.objects]
    assert cats.count("pepper") == 3 and cats.count("bowl") == 3 and cats.count("plate") == 2
    # the named objects stand in one row of adjacent cells
    named = [o for o in a.objects if o.category in ("pepper", "bowl", "plate")]
    xs = [o.position[0] for o in named]
    assert max(xs) - min(xs) < 0.02
    assert len(named) == len(LARGE_NAMED)


@pytest.mark.parametrize("query", list(LARGE_QUERIES))
def test_large_case_grounds_as_expected_and_agrees_with_the_reference(query):
    cfg = PerfConfig(cases=(), large=(500,), large_repeats=2, reference_budget_s=0.05, reference_min_repeats=1)
    r = run_large_case(500, query, cfg)
    assert (r.decision, r.reason) == EXPECTED[query]
    assert r.agree and r.rows >= 1 and r.repeats == 2
    assert 0 < r.min_ms <= r.p50_ms <= r.p95_ms and r.peak_mb > 0
    assert r.instruction == LARGE_QUERIES[query]


@pytest.mark.slow
def test_ten_thousand_objects_peak_memory_within_the_goal():
    cfg = PerfConfig(cases=(), large=(10_000,), large_repeats=1, reference_budget_s=0.01, reference_min_repeats=1)
    r = run_large_case(10_000, "simple", cfg)
    assert r.agree and (r.decision, r.reason) == EXPECTED["simple"]
    assert r.peak_mb <= LARGE_GOALS[10_000][1]


def test_report_json_and_goals():
    cfg = PerfConfig(cases=(), large=(2_000,), large_queries=("simple",), large_repeats=2,
                     reference_budget_s=0.05, reference_min_repeats=1)
    d = run_perf(cfg).to_json()
    assert [(c["objects"], c["query"]) for c in d["large"]] == [(2_000, "simple")]
    (g,) = d["large_goals"]
    assert g["objects"] == 2_000 and g["p50_ms_max"] == 50.0 and isinstance(g["met"], bool)
    assert d["cases"] == []


def test_cli_large_only(capsys):
    assert main(["bench", "perf", "--large-only", "--large", "500", "--large-repeats", "2",
                 "--reference-budget", "0.05", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["cases"] == [] and [c["query"] for c in d["large"]] == list(LARGE_QUERIES)


def test_cli_quick_runs_no_large_case_unless_asked(capsys):
    assert main(["bench", "perf", "--quick", "--repeats", "2", "--json"]) == 0
    assert "large" not in json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("value", ["abc", "3", "999999"])
def test_cli_bad_large_option(capsys, value):
    assert main(["bench", "perf", "--large-only", "--large", value]) == 2
    assert capsys.readouterr().err.startswith("error: --large:")


def test_config_refuses_unknown_query():
    with pytest.raises(ConfigError) as ei:
        PerfConfig(large_queries=("nope",))
    assert ei.value.field == "large_queries"

"""The perf benchmark, its scene generator, and the per-row reference against the core.

The reference (``refguard.bench.reference``) scores every row in plain Python; the core
(``refguard.hypotheses.build_table``) broadcasts the whole table. On seeded random scenes
and queries they must give the same valid rows, the same s_h and w_h (1e-6) and the same
referent belief. The comparison found one core bug (a ``between`` pair was always scored
against the target, even when it qualified the destination of a place or an earlier
anchor; fixed in b865155); ``test_between_pair_qualifying_*`` keep it fixed.
"""

from __future__ import annotations

import json
import math
from collections import Counter

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from refguard.bench import perf as perf_mod
from refguard.bench.perf import PerfConfig, percentile, run_perf, time_round_robin
from refguard.bench.reference import (Box, PairGeometry, footprint_overlap, inside_distance, reference_table,
                                      surface_gap_xy, table_differences, vertical_gap, viewer_offset)
from refguard.bench.scenes import (PERF_ANCHORS, PERF_FRAMES, perf_case, perf_categories, random_query,
                                   random_scene, table_frames)
from refguard.cli import main
from refguard.errors import ConfigError
from refguard.graph import SceneGraph
from refguard.grounding import ground_primitive
from refguard.hypotheses import build_table
from refguard.language.query import (ANCHOR_FREE_DIRECTIONAL, DIRECTIONAL, TOPOLOGICAL, AnchorPhrase, ObjectPhrase,
                                     PrimitiveQuery)

# the relations the per-row reference implements
RELATIONS = TOPOLOGICAL + DIRECTIONAL
ANCHOR_FREE = ANCHOR_FREE_DIRECTIONAL + ("center",)
from refguard.scene import ObjectNode, Scene, parse_scene

N_RANDOM = 700


def core_table(scene: Scene, query: PrimitiveQuery):
    return build_table(SceneGraph(scene), query, held=scene.held)


def between_qualifies_non_target(q: PrimitiveQuery) -> bool:
    """A between pair that qualifies the destination of a place or an earlier anchor."""
    bk = [k for k, a in enumerate(q.anchors) if a.relation == "between"]
    if len(bk) != 2:
        return False
    if q.action == "place":
        return 0 not in bk
    return q.anchors[bk[0]].relates != "target"


# ---------------------------------------------------------------------------- reference == core

def test_reference_matches_core_on_random_scenes():
    coverage: Counter = Counter()
    failures = []
    for seed in range(N_RANDOM):
        scene = random_scene(seed)
        q = random_query(scene, seed)
        ref = reference_table(scene, q)
        diffs = table_differences(core_table(scene, q), ref)
        if diffs:
            failures.append((seed, diffs))
        if ref.n_rows:
            coverage[("action", q.action)] += 1
            coverage[("frames", len(ref.frames))] += 1
            for a in q.anchors:
                coverage[("relation", a.relation)] += 1
                if a.relates != "target":
                    coverage["qualifies-anchor"] += 1
            for r in q.anchor_free:
                coverage[("anchor_free", r)] += 1
                coverage[("anchor_free", q.action)] += 1
            if q.action == "place" and scene.held is not None:
                coverage["place-held"] += 1
            if between_qualifies_non_target(q):
                coverage["between-qualifies-non-target"] += 1
            if len(ref.rows) > 1 and q.anchors and any(a.relation in ("left_of", "right_of", "in_front_of",
                                                                      "behind") for a in q.anchors):
                coverage["directional-multi-row"] += 1
        else:
            coverage[("empty", ref.empty_reason)] += 1
    assert not failures, failures[:5]
    # the sweep must actually exercise every relation, constraint and frame count
    for r in RELATIONS:
        assert coverage[("relation", r)] >= 8, (r, coverage)
    for r in ANCHOR_FREE:
        assert coverage[("anchor_free", r)] >= 8, (r, coverage)
    for f in (1, 2):   # an unspecified cue reads robot vs human view: never more than 2 frames
        assert coverage[("frames", f)] >= 20, coverage
    for reason in ("missing-target", "missing-anchor", "infeasible", "frame-unavailable"):
        assert coverage[("empty", reason)] >= 3, coverage
    assert coverage["place-held"] >= 40
    assert coverage[("anchor_free", "place")] >= 20
    assert coverage["qualifies-anchor"] >= 40
    assert coverage["directional-multi-row"] >= 40
    assert coverage["between-qualifies-non-target"] >= 5


@pytest.mark.parametrize("objects", [5, 10, 20])
def test_reference_matches_core_on_perf_grid(objects):
    for anchors in PERF_ANCHORS:
        for frames in PERF_FRAMES:
            c = perf_case(objects, anchors, frames, seed=3)
            t = core_table(c.scene, c.query)
            assert t.n_rows > 0
            assert table_differences(t, reference_table(c.scene, c.query)) == ()


def test_reference_memoised_and_naive_geometry_agree():
    for seed in range(40):
        scene = random_scene(seed)
        q = random_query(scene, seed)
        a = reference_table(scene, q, cache_pairs=True)
        b = reference_table(scene, q, cache_pairs=False)
        assert a == b


def test_table_differences_detects_a_changed_score():
    c = perf_case(10, 1, 2, seed=0)
    t = core_table(c.scene, c.query)
    ref = reference_table(c.scene, c.query)
    assert table_differences(t, ref) == ()
    from dataclasses import replace
    bumped = replace(ref, rows=(replace(ref.rows[0], score=ref.rows[0].score + 1e-3),) + ref.rows[1:])
    assert any(d.startswith("score") for d in table_differences(t, bumped))
    fewer = replace(ref, rows=ref.rows[1:])
    assert any(d.startswith("rows") for d in table_differences(t, fewer))


# ---------------------------------------------------------------------------- the between-pair bug, kept fixed

def _scene(*objs, held=None):
    data = {"schema": "refguard.scene/v1", "cameras": {}, "held": held, "objects": [
        {"id": i, "category": c, "position": list(p), "size": list(s)} for i, c, p, s in objs]}
    return parse_scene(data)


PLATE, BANANA, CUP, BOWL, APPLE = (0.18, 0.18, 0.02), (0.19, 0.05, 0.04), (0.08, 0.08, 0.10), \
    (0.15, 0.15, 0.07), (0.08, 0.08, 0.08)


def test_between_pair_qualifying_the_destination():
    """'Place it on the plate between the bananas', holding cup_1: plate_1 lies between the
    bananas, plate_2 does not. The pair qualifies the destination: B(plate_1) = 0.99 and the
    place executes. (Before b865155 the core scored the cup in the gripper against the
    bananas, the same for both plates: B = 0.5 / 0.5, clarify.)"""
    scene = _scene(("cup_1", "cup", (0.40, 0.0, 0.35), CUP), ("banana_1", "banana", (0.55, -0.25, 0.02), BANANA),
                   ("banana_2", "banana", (0.55, 0.25, 0.02), BANANA), ("plate_1", "plate", (0.55, 0.0, 0.01), PLATE),
                   ("plate_2", "plate", (0.75, 0.30, 0.01), PLATE), held="cup_1")
    q = PrimitiveQuery("place", ObjectPhrase(ref="held"),
                       (AnchorPhrase(ObjectPhrase("plate"), "on"), AnchorPhrase(ObjectPhrase("banana"), "between"),
                        AnchorPhrase(ObjectPhrase("banana"), "between")), (), "unspecified", ("support",))
    ref = reference_table(scene, q)
    assert dict(ref.belief)["plate_1"] > 0.99
    c = ground_primitive(scene, q)
    assert (c.decision, c.referent) == ("execute", "plate_1")
    assert table_differences(c.table, ref) == ()


def test_between_pair_qualifying_an_anchor():
    """'Pick the apple near the bowl that is between the cups' (the pair relates to anchor 0):
    the bowl, not the apple, is scored against the cups."""
    scene = _scene(("cup_1", "cup", (0.45, -0.25, 0.05), CUP), ("cup_2", "cup", (0.45, 0.25, 0.05), CUP),
                   ("bowl_1", "bowl", (0.45, 0.0, 0.035), BOWL), ("apple_1", "apple", (0.6, 0.0, 0.04), APPLE),
                   ("bowl_2", "bowl", (0.75, 0.35, 0.035), BOWL), ("apple_2", "apple", (0.75, 0.2, 0.04), APPLE))
    q = PrimitiveQuery("pick", ObjectPhrase("apple"),
                       (AnchorPhrase(ObjectPhrase("bowl"), "near"), AnchorPhrase(ObjectPhrase("cup"), "between", 0),
                        AnchorPhrase(ObjectPhrase("cup"), "between", 0)), (), "unspecified", ("graspable",))
    assert table_differences(core_table(scene, q), reference_table(scene, q)) == ()


# ---------------------------------------------------------------------------- reference geometry

def _box(x, y, sx, sy, yaw=0.0, z=0.05, sz=0.1):
    return Box.of(ObjectNode("o", "block", (x, y, z), (sx, sy, sz), yaw))


def test_surface_gap_axis_aligned_and_rotated():
    a, b = _box(0.0, 0.0, 0.1, 0.1), _box(0.3, 0.0, 0.1, 0.1)
    assert surface_gap_xy(a, b) == pytest.approx(0.2)
    assert surface_gap_xy(a, _box(0.05, 0.05, 0.1, 0.1)) == 0.0
    # a square turned 45 degrees reaches sqrt(2) * 0.05 along x
    r = _box(0.3, 0.0, 0.1, 0.1, yaw=math.pi / 4)
    assert surface_gap_xy(a, r) == pytest.approx(0.3 - 0.05 - 0.05 * math.sqrt(2))


def test_vertical_gap_overlap_and_inside():
    plate = _box(0.0, 0.0, 0.2, 0.2, z=0.01, sz=0.02)
    cup = _box(0.0, 0.0, 0.09, 0.09, z=0.07, sz=0.1)
    assert vertical_gap(cup, plate) == pytest.approx(0.0)
    assert vertical_gap(_box(0, 0, 0.1, 0.1, z=0.5), plate) == pytest.approx(0.5 - 0.05 - 0.02)
    assert footprint_overlap(cup, plate) == 1.0
    # the plate samples x, y in {0, +-0.04, +-0.08}; the cup's half extent is 0.045: 3 x 3 inside
    assert footprint_overlap(plate, cup) == pytest.approx(9 / 25)
    half = _box(0.1, 0.0, 0.1, 0.1)  # left half over the plate's right edge
    assert 0.0 < footprint_overlap(half, plate) < 1.0
    assert inside_distance(cup, plate) == pytest.approx(0.1)
    assert inside_distance(_box(0.3, 0.0, 0.05, 0.05), plate) == pytest.approx(-0.2)


def test_viewer_offset_robot_frame_left_is_plus_y():
    from refguard.frames import robot_axes
    ax = robot_axes()
    right, forward = viewer_offset(_box(0.5, 0.2, 0.1, 0.1), _box(0.5, 0.0, 0.1, 0.1), ax.right, ax.forward)
    assert right == pytest.approx(-0.2) and forward == pytest.approx(0.0)


def test_reference_geometry_matches_graph_arrays():
    scene = random_scene(11, min_objects=8, max_objects=10)
    g = SceneGraph(scene)
    geo = PairGeometry(scene)
    checked = 0
    for name in ("gap", "gap_xy", "vgap", "overlap", "inside"):
        M = getattr(g, name)
        checked += 1
        for i in range(g.n):
            for j in range(g.n):
                if i != j:
                    assert getattr(geo, name)(i, j) == pytest.approx(float(M[i, j]), abs=1e-9), (name, i, j)
    assert checked == 5


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000), perm_seed=st.integers(0, 10_000))
def test_reference_is_invariant_to_object_order(seed, perm_seed):
    scene = random_scene(seed)
    q = random_query(scene, seed)
    objs = list(scene.objects)
    np.random.default_rng(perm_seed).shuffle(objs)
    shuffled = Scene(tuple(objs), scene.cameras, scene.user, scene.held)
    a, b = reference_table(scene, q), reference_table(shuffled, q)
    assert a.empty_reason == b.empty_reason
    ra = {(r.frame, r.objects): (r.score, r.weight) for r in a.rows}
    rb = {(r.frame, r.objects): (r.score, r.weight) for r in b.rows}
    assert ra.keys() == rb.keys()
    for k in ra:
        assert ra[k] == pytest.approx(rb[k], abs=1e-9)
    if a.rows:
        assert math.fsum(r.weight for r in a.rows) == pytest.approx(1.0)
        assert math.fsum(w for _, w in a.belief) == pytest.approx(1.0)


# ---------------------------------------------------------------------------- generators

def test_perf_case_is_deterministic_and_shaped():
    for objects in (5, 10, 20, 50):
        for frames in PERF_FRAMES:
            a = perf_case(objects, 2, frames, seed=7)
            b = perf_case(objects, 2, frames, seed=7)
            assert a.scene == b.scene and a.query == b.query
            assert len(a.scene.objects) == objects
            assert parse_scene(a.scene.to_json()) == a.scene
            t = core_table(a.scene, a.query)
            assert t.frames == table_frames(frames)
            assert len(a.scene.frames()) == frames + (frames == 1)  # setup 1 has a camera too
            cats = perf_categories(objects)
            assert [len(v.candidates) for v in t.variables] == [cats.count("cup"), cats.count("bowl"),
                                                                cats.count("plate")]
    assert perf_case(20, 1, 2, seed=1).scene != perf_case(20, 1, 2, seed=2).scene
    with pytest.raises(ValueError, match="anchors"):
        perf_case(10, 3, 1)
    with pytest.raises(ValueError, match="frames"):
        perf_case(10, 1, 4)


def test_random_generators_are_deterministic_and_valid():
    for seed in range(60):
        s1, s2 = random_scene(seed), random_scene(seed)
        assert s1 == s2
        assert random_query(s1, seed) == random_query(s2, seed)
        assert parse_scene(s1.to_json()).objects == s1.objects
    assert random_scene(1) != random_scene(2)


# ---------------------------------------------------------------------------- timing helpers and CLI

def test_percentile_matches_numpy():
    rng = np.random.default_rng(0)
    for n in (1, 2, 5, 101):
        xs = list(rng.normal(size=n))
        for q in (0, 50, 95, 100):
            assert percentile(xs, q) == pytest.approx(float(np.percentile(xs, q)))
    with pytest.raises(ValueError, match="values"):
        percentile([], 50)


def test_time_round_robin_counts_and_interleaving():
    log = []
    out = time_round_robin((lambda: log.append("a"), lambda: log.append("b")), (6, 2))
    assert [len(x) for x in out] == [6, 2] and all(v >= 0 for x in out for v in x)
    # b's two calls are spread over the six rounds, not bunched at the start or the end
    assert log == ["a", "b", "a", "a", "a", "b", "a", "a"]
    assert time_round_robin((lambda: None,), (0,)) == [[]]
    with pytest.raises(ValueError, match="counts"):
        time_round_robin((lambda: None,), (1, 2))


@pytest.mark.parametrize("field,value", [("repeats", 0), ("reference_min_repeats", 0),
                                         ("reference_budget_s", -1.0), ("warmup", -1),
                                         ("cases", ((5, 4, 1),)), ("cases", ())])
def test_perf_config_rejects_bad_values(field, value):
    with pytest.raises(ConfigError) as e:
        PerfConfig(**{field: value, "large": ()})  # no case at all: an empty grid needs large cases
    assert e.value.field == field


def test_run_perf_quick_report():
    report = run_perf(PerfConfig.quick(seed=1))
    d = report.to_json()
    assert [(c["objects"], c["anchors"], c["frames"]) for c in d["cases"]] == list(perf_mod.QUICK_GRID)
    for c in d["cases"]:
        for k in ("objects", "anchors", "frames", "rows", "p50_ms", "p95_ms", "reference_p50_ms", "speedup"):
            assert k in c
        assert 0 < c["min_ms"] <= c["p50_ms"] <= c["p95_ms"]
        assert 0 < c["reference_min_ms"] <= c["reference_p50_ms"]
        assert c["rows"] >= 1 and c["agree"] is True
        # the JSON rounds the speedup to 2 decimals (and the times to 4): compare at that resolution
        assert c["speedup"] == pytest.approx(c["reference_p50_ms"] / c["p50_ms"], rel=0.02, abs=0.006)
        assert 3 <= c["reference_repeats"] <= c["repeats"]
    for k in ("cpu", "cores", "python", "numpy"):
        assert k in d["machine"]
    assert "goal" not in d  # the 20x2x3 case is not in the quick grid


def test_cli_bench_perf_json(capsys):
    assert main(["bench", "perf", "--quick", "--json", "--repeats", "3", "--seed", "2"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert len(d["cases"]) == 2 and all(c["repeats"] == 3 for c in d["cases"])


def test_cli_bench_perf_naive_reference(capsys):
    assert main(["bench", "perf", "--quick", "--json", "--repeats", "2", "--naive-reference"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["reference_cache_pairs"] is False and all(c["agree"] for c in d["cases"])


def test_cli_bench_perf_table(capsys):
    assert main(["bench", "perf", "--quick", "--repeats", "2"]) == 0
    out = capsys.readouterr().out
    assert "speedup" in out and "ref p50" in out and "goal" not in out


def test_cli_bench_perf_selected_case(capsys):
    assert main(["bench", "perf", "--case", "5x0x1", "--case", "5x2x3", "--repeats", "2", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert [(c["objects"], c["anchors"], c["frames"]) for c in d["cases"]] == [(5, 0, 1), (5, 2, 3)]


@pytest.mark.parametrize("argv,option", [(["--repeats", "0"], "--repeats"),
                                         (["--reference-budget", "0"], "--reference-budget"),
                                         (["--case", "20x2"], "--case"), (["--case", "20x5x1"], "--case")])
def test_cli_bench_perf_bad_option(capsys, argv, option):
    assert main(["bench", "perf", "--quick", *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {option}:") and "Traceback" not in err


def test_cli_bench_perf_profile(capsys):
    assert main(["bench", "perf", "--profile", "tottime", "--case", "5x1x2", "--repeats", "3"]) == 0
    out = capsys.readouterr().out
    assert "5x1x2" in out and "build_table" in out and "tottime" in out


def test_cli_bench_without_benchmark_shows_help(capsys):
    assert main(["bench"]) == 2
    assert "perf" in capsys.readouterr().err

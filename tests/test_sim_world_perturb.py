"""S5 perturbations on the simulated world: swap, move an anchor, insert a distractor;
seeded, non-interpenetrating, and described exactly."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
pytest.importorskip("mink", reason="the sim extra (mink) is not installed")

from refguard.errors import SceneError  # noqa: E402
from refguard.sim import perturb as P  # noqa: E402
from refguard.sim.world import PLACEMENT_MARGIN, World, rects_overlap  # noqa: E402

LAYOUT = [("bell_pepper", "red", 0.40, 0.10), ("bell_pepper", "red", 0.58, -0.12), ("cup", "white", 0.45, 0.24),
          ("bowl", "black", 0.62, 0.15), ("banana", None, 0.40, -0.16, 0.5)]


def _no_overlap(w: World, margin: float = 0.0) -> bool:
    ids = w.object_ids
    return not any(rects_overlap(w.object_rect(a), w.object_rect(b), margin=margin)
                   for i, a in enumerate(ids) for b in ids[i + 1:])


def test_swap_exchanges_places():
    w = World.from_layout(LAYOUT)
    pa, pb = w.object_pose("bell_pepper_1")[0], w.object_pose("bell_pepper_2")[0]
    p = P.swap_objects(w, "bell_pepper_1", "bell_pepper_2")
    assert p.kind == "swap" and p.object_ids == ("bell_pepper_1", "bell_pepper_2")
    assert np.allclose(w.object_pose("bell_pepper_1")[0][:2], pb[:2], atol=3e-3)
    assert np.allclose(w.object_pose("bell_pepper_2")[0][:2], pa[:2], atol=3e-3)
    assert all(c.displacement > 0.2 for c in p.changes)
    assert _no_overlap(w)
    assert w.warnings() == {}


def test_swap_of_different_sizes_keeps_objects_apart():
    w = World.from_layout(LAYOUT)
    p = P.swap_objects(w, "banana_1", "cup_1", seed=2)
    assert _no_overlap(w)
    ch = {c.id: c for c in p.changes}
    assert np.hypot(*(np.array(ch["banana_1"].after[:2]) - (0.45, 0.24))) < 0.11
    assert np.allclose(ch["banana_1"].after, w.object_pose("banana_1")[0])


def test_move_anchor_distance_and_determinism():
    a, b = World.from_layout(LAYOUT), World.from_layout(LAYOUT)
    pa = P.move_object(a, "cup_1", seed=4, min_distance=0.1, max_distance=0.2)
    pb = P.move_object(b, "cup_1", seed=4, min_distance=0.1, max_distance=0.2)
    assert pa == pb
    assert np.array_equal(a.data.qpos, b.data.qpos)
    assert 0.1 - 1e-3 <= pa.changes[0].displacement <= 0.2 + 1e-3
    assert _no_overlap(a, PLACEMENT_MARGIN - 1e-6)
    pc = P.move_object(World.from_layout(LAYOUT), "cup_1", seed=5)
    assert pc.changes[0].after != pa.changes[0].after


def test_insert_distractor_competes_for_the_anchor():
    w = World.from_layout(LAYOUT)
    d_target = math.dist(w.object_pose("bell_pepper_1")[0][:2], w.object_pose("cup_1")[0][:2])
    p = P.insert_distractor(w, "bell_pepper_1", near="cup_1", seed=1)
    (new,) = p.object_ids
    assert new == "bell_pepper_3" and new in w.object_ids
    s = w.spec(new)
    assert (s.category, s.color) == ("bell_pepper", "red")
    d_new = math.dist(w.object_pose(new)[0][:2], w.object_pose("cup_1")[0][:2])
    assert abs(d_new - d_target) <= 0.03 + 2e-3
    assert p.changes[0].before is None and p.changes[0].after is not None
    assert _no_overlap(w, PLACEMENT_MARGIN - 1e-6)
    gt = w.ground_truth_scene()
    assert new in [o.id for o in gt.objects]


def test_perturb_dispatch_and_json():
    w = World.from_layout(LAYOUT)
    p = P.perturb(w, "swap", target="bell_pepper_1", seed=0)  # nearest same-category object
    assert set(p.object_ids) == {"bell_pepper_1", "bell_pepper_2"}
    p = P.perturb(w, "move", target="bell_pepper_1", anchor="cup_1", seed=0)
    assert p.object_ids == ("cup_1",)
    p = P.perturb(w, "insert", target="bell_pepper_1", anchor="bowl_1", seed=0)
    j = p.to_json()
    assert j["kind"] == "insert" and j["changes"][0]["before"] is None
    with pytest.raises(SceneError) as e:
        P.perturb(w, "shake", target="bell_pepper_1")
    assert e.value.field == "kind"
    with pytest.raises(SceneError):
        P.perturb(w, "move", target="bell_pepper_1")


def test_held_objects_are_not_perturbed():
    w = World.from_layout([("lime", None, 0.45, 0.1), ("lemon", None, 0.55, -0.1)])
    from test_sim_world_execution import executor, pick  # a planned grasp (the executor samples none)
    assert pick(executor(w), "lime_1").ok
    with pytest.raises(SceneError):
        P.swap_objects(w, "lime_1", "lemon_1")
    with pytest.raises(SceneError):
        P.move_object(w, "nope", seed=0)

"""The scene builder: layouts, seeded random worlds, no interpenetration, editing with state
carried over, the ground-truth scene, speed, and errors that name the field."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
pytest.importorskip("mink", reason="the sim extra (mink) is not installed")

from hypothesis import given, settings, strategies as st  # noqa: E402

from refguard.errors import ConfigError, SceneError  # noqa: E402
from refguard.scene import parse_scene  # noqa: E402
from refguard.sim import catalog  # noqa: E402
from refguard.sim import world as W  # noqa: E402
from refguard.sim.types import TABLE_TOP_Z, WORKSPACE_X, WORKSPACE_Y  # noqa: E402

LAYOUT = [("bell_pepper", "red", 0.40, 0.10, 0.0), ("bell_pepper", "green", 0.55, -0.12),
          ("bowl", "black", 0.60, 0.15, 0.0), {"category": "cup", "x": 0.40, "y": -0.20, "color": "white"},
          W.LayoutItem("banana", 0.38, 0.26, yaw=0.3)]


def _object_object_contacts(w: W.World) -> list[tuple[str, str]]:
    out = []
    for a, b in w.contact_geoms():
        ka, kb = w._geom_obj[a], w._geom_obj[b]
        if ka >= 0 and kb >= 0 and ka != kb:
            out.append((w.object_ids[ka], w.object_ids[kb]))
    return out


def test_from_layout_ids_poses_and_specs():
    w = W.World.from_layout(LAYOUT)
    assert w.object_ids == ("bell_pepper_1", "bell_pepper_2", "bowl_1", "cup_1", "banana_1")
    specs = w.object_specs
    assert specs["bell_pepper_2"].color == "green" and specs["bowl_1"].receptacle
    assert not specs["bowl_1"].graspable and specs["cup_1"].graspable
    for oid, s in specs.items():
        pos, yaw = w.object_pose(oid)
        assert np.allclose(pos[:2], s.position[:2], atol=2e-3)
        assert pos[2] == pytest.approx(TABLE_TOP_Z + s.size[2] / 2, abs=2e-3)
        assert s.body_name == f"obj_{oid}"
        assert w.model.body(s.body_name).id == w._obj_body[oid]
    assert w.object_pose("banana_1")[1] == pytest.approx(0.3, abs=0.01)
    assert w.held_object() is None
    assert w.warnings() == {}


def test_every_object_is_one_free_body_owning_all_its_geoms():
    w = W.World.from_layout(LAYOUT)
    m = w.model
    for oid in w.object_ids:
        b = m.body(f"obj_{oid}").id
        assert m.body_jntnum[b] == 1 and m.jnt_type[m.body_jntadr[b]] == 0  # mjJNT_FREE
        geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] == b]
        n_parts = len(catalog.object_parts(w.spec(oid)))
        assert len(geoms) == n_parts
        assert all(m.geom(g).name.startswith(f"obj_{oid}/") for g in geoms)
        assert m.body_parentid[b] == 0


def test_explicit_ids_scale_and_stacked_items():
    w = W.World.from_layout([{"category": "bowl", "x": 0.5, "y": 0.0, "id": "big_bowl", "scale": 1.2},
                             {"category": "lime", "x": 0.5, "y": 0.0, "z": 0.05}])
    assert set(w.object_ids) == {"big_bowl", "lime_1"}
    assert w.spec("big_bowl").size[0] == pytest.approx(0.16 * 1.2)
    w.settle(400)
    assert w.object_z_range("lime_1")[0] < w.object_z_range("big_bowl")[1]  # fell into the bowl
    assert "big_bowl" in w.objects_touching("lime_1")


@pytest.mark.parametrize("bad, field", [
    ([("spaceship", None, 0.5, 0.0)], "layout[0].category"),
    ([("bowl", "plaid", 0.5, 0.0)], "layout[0].color"),
    ([{"category": "bowl", "x": 0.5}], "layout[0].y"),
    ([{"category": "bowl", "x": "far", "y": 0.0}], "layout[0].x"),
    ([{"category": "bowl", "x": 0.5, "y": 0.0, "wobble": 1}], "layout[0]"),
    ([("bowl",)], "layout[0]"),
    ([("bowl", None, 0.5, 0.0), ("plate", None, 0.55, 0.0)], "layout"),
])
def test_bad_layouts_raise_scene_errors_naming_the_field(bad, field):
    with pytest.raises(SceneError) as e:
        W.World.from_layout(bad)
    assert e.value.field == field


def test_bad_specs_and_options_are_refused():
    ok = catalog.make_spec("lime", "lime_1", (0.5, 0.0))
    from dataclasses import replace
    with pytest.raises(SceneError, match="duplicate"):
        W.World.build([ok, ok])
    with pytest.raises(SceneError) as e:
        W.World.build([replace(ok, shape="blob")])
    assert e.value.field == "specs[0].shape"
    with pytest.raises(SceneError) as e:
        W.World.build([replace(ok, size=(0.1, -1.0, 0.1))])
    assert e.value.field == "specs[0].size"
    with pytest.raises(SceneError) as e:
        W.World.build([replace(ok, id="has space")])
    assert e.value.field == "specs[0].id"
    with pytest.raises(ConfigError):
        W.World.build([ok], timestep=0.5)
    with pytest.raises(SceneError) as e:
        W.World.random(n_objects=2, counts={"bowl": 3})
    assert e.value.field == "counts"
    with pytest.raises(SceneError) as e:
        W.World.random(n_objects=3, categories=["unicorn"])
    assert e.value.field == "category"
    w = W.World.build([ok])
    with pytest.raises(SceneError) as e:
        w.object_pose("nope")
    assert e.value.field == "object_id"


@pytest.mark.parametrize("seed", [0, 3, 7])
def test_random_world_is_deterministic_under_its_seed(seed):
    a = W.World.random(n_objects=8, seed=seed)
    b = W.World.random(n_objects=8, seed=seed)
    assert a.object_ids == b.object_ids
    for oid in a.object_ids:
        sa, sb = a.spec(oid), b.spec(oid)
        assert (sa.color, sa.size) == (sb.color, sb.size)
        assert np.array_equal(a.object_pose(oid)[0], b.object_pose(oid)[0])
    a.settle(200)
    b.settle(200)
    assert np.array_equal(a.data.qpos, b.data.qpos)
    c = W.World.random(n_objects=8, seed=seed + 100)
    assert [c.spec(o).position for o in c.object_ids] != [a.spec(o).position for o in a.object_ids]


def test_random_world_counts_categories_and_region():
    w = W.World.random(n_objects=9, counts={"bell_pepper": 2, "bowl": 1}, categories=["lemon", "banana", "cup"],
                       seed=5)
    cats = [w.spec(o).category for o in w.object_ids]
    assert cats.count("bell_pepper") == 2 and cats.count("bowl") == 1
    assert set(cats) <= {"bell_pepper", "bowl", "lemon", "banana", "cup"} and len(cats) == 9
    assert "bell_pepper_1" in w.object_ids and "bell_pepper_2" in w.object_ids
    for oid in w.object_ids:
        corners = W.footprint_corners(w.object_rect(oid)[:2], w.object_rect(oid)[3:], w.object_rect(oid)[2])
        assert corners[:, 0].min() >= WORKSPACE_X[0] - 1e-6 and corners[:, 0].max() <= WORKSPACE_X[1] + 1e-6
        assert corners[:, 1].min() >= WORKSPACE_Y[0] - 1e-6 and corners[:, 1].max() <= WORKSPACE_Y[1] + 1e-6


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(2, 10))
def test_random_placement_never_interpenetrates(seed, n):
    try:
        w = W.World.random(n_objects=n, seed=seed, settle_steps=20)
    except SceneError:
        return  # a dense draw that does not fit is refused, never squeezed in
    ids = w.object_ids
    for i, a in enumerate(ids):
        for b in ids[i + 1:]:
            sa, sb = w.spec(a), w.spec(b)
            assert not W.rects_overlap(W.spec_rect(sa), W.spec_rect(sb), margin=W.PLACEMENT_MARGIN - 1e-6), (a, b)
    assert _object_object_contacts(w) == []  # and physics agrees: nothing touches


def test_rectangle_overlap_test():
    a = (0.0, 0.0, 0.0, 0.05, 0.02)
    assert W.rects_overlap(a, (0.09, 0.0, 0.0, 0.05, 0.02))
    assert not W.rects_overlap(a, (0.11, 0.0, 0.0, 0.05, 0.02))
    assert W.rects_overlap(a, (0.11, 0.0, 0.0, 0.05, 0.02), margin=0.02)
    # a rotated bar reaching across
    assert W.rects_overlap(a, (0.0, 0.06, math.pi / 2, 0.05, 0.01))
    assert not W.rects_overlap(a, (0.0, 0.08, 0.0, 0.05, 0.01))
    rng = np.random.default_rng(1)
    for _ in range(300):
        r1 = np.r_[rng.uniform(-0.1, 0.1, 2), rng.uniform(-3, 3), rng.uniform(0.01, 0.06, 2)]
        r2 = np.r_[rng.uniform(-0.1, 0.1, 2), rng.uniform(-3, 3), rng.uniform(0.01, 0.06, 2)]
        assert W.rects_overlap(r1, r2) == W.overlaps_any(r1[None], r2[None])[0] == W.rects_overlap(r2, r1)


def test_ground_truth_scene_is_valid_scene_json():
    w = W.World.from_layout(LAYOUT)
    scene = w.ground_truth_scene()
    again = parse_scene(scene.to_json())  # validates against refguard.scene/v1
    assert [o.id for o in again.objects] == list(w.object_ids)
    pepper = again.get("bell_pepper_1")
    assert pepper.category == "pepper" and pepper.attr("color") == "red"
    assert again.get("bowl_1").receptacle and not again.get("bowl_1").graspable
    assert np.allclose(pepper.position, w.object_pose("bell_pepper_1")[0], atol=1e-9)
    assert set(again.camera_names) == {"external", "wrist"}
    for cam in again.cameras:
        assert cam.intrinsics is not None and cam.intrinsics.width == 640
    assert again.held is None


def test_round_objects_are_stated_axis_aligned_whatever_their_body_yaw():
    # a disc's footprint has no heading: the ground truth states it at yaw 0 (as spec_rect
    # does), so the judge and the executor's check see the box perception reports
    w = W.World.from_layout(LAYOUT)
    w.set_object_pose("bowl_1", (0.60, 0.15, w.object_pose("bowl_1")[0][2]), yaw=0.7)
    w.set_object_pose("banana_1", (0.38, 0.26, w.object_pose("banana_1")[0][2]), yaw=0.7)
    assert abs(w.object_pose("bowl_1")[1] - 0.7) < 1e-6  # the body did turn
    gt = w.ground_truth_scene(cameras=())
    assert gt.get("bowl_1").yaw == 0.0 and gt.get("bell_pepper_1").yaw == 0.0
    assert gt.get("banana_1").yaw == pytest.approx(0.7, abs=1e-6)  # elongated: its heading counts
    assert W.spec_rect(w.spec("bowl_1"))[2] == 0.0


def test_editing_recompiles_and_carries_state_over():
    w = W.World.from_layout(LAYOUT)
    w.set_arm_qpos([0.2, 0.3, -0.9, 0.1, -0.9, 0.4])
    v0 = w.version
    w.set_object_pose("cup_1", (0.35, 0.25), yaw=0.7)
    pos_cup = w.object_pose("cup_1")[0]
    assert pos_cup[2] == pytest.approx(w.spec("cup_1").size[2] / 2)
    extra = catalog.make_spec("lime", "lime_1", (0.45, -0.25))
    w.add_object(extra)
    assert w.version == v0 + 1 and "lime_1" in w.object_ids
    assert np.allclose(w.arm_qpos, [0.2, 0.3, -0.9, 0.1, -0.9, 0.4])
    assert np.allclose(w.object_pose("cup_1")[0], pos_cup)
    removed = w.remove_object("bell_pepper_2")
    assert removed.id == "bell_pepper_2" and "bell_pepper_2" not in w.object_ids
    assert w.version == v0 + 2
    assert np.allclose(w.object_pose("cup_1")[0], pos_cup)
    with pytest.raises(SceneError):
        w.add_object(extra)  # id taken
    c = w.copy()
    c.set_object_pose("lime_1", (0.6, 0.25))
    assert not np.allclose(c.object_pose("lime_1")[0], w.object_pose("lime_1")[0])
    assert np.array_equal(c.data.qpos[w._arm_qadr], w.data.qpos[w._arm_qadr])


def test_building_15_objects():
    """A 15-object table builds with every object as its own body (build time is measured by
    benchmarks, not asserted here)."""
    w = W.World.random(n_objects=12, seed=4, settle_steps=0)
    specs = list(w.object_specs.values())
    specs += [catalog.make_spec("lime", f"lime_x{k}", (0.75 + 0.06 * k, 0.4)) for k in range(15 - len(specs))]
    assert len(specs) == 15
    built = W.World.build(specs)
    assert sorted(built.object_specs) == sorted(s.id for s in specs)

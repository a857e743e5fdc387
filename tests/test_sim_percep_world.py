"""Perception of the real simulated tabletop (``refguard.sim.world.World``): ids, labels,
poses and colours against the world's ground truth, and re-binding after a recompile."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
world_mod = pytest.importorskip("refguard.sim.world")

from refguard.sim import catalog  # noqa: E402
from refguard.sim.detector import NoiseConfig  # noqa: E402
from refguard.sim.perception import Perception  # noqa: E402

pytestmark = pytest.mark.sim

#: Centre error bounds on the world (m). At the home pose only the external camera sees the
#: table, so rounded produce is seen from one oblique side and its centre is biased toward
#: the camera by about r (1 - sin(elevation)) / 2 (~ 7 mm for a 7 cm fruit).
CLEAN_BOUND = 0.012
NOISY_BOUND = 0.03


@pytest.mark.parametrize("seed", [0, 1])
def test_perceiving_a_random_world(seed):
    world = world_mod.World.random(n_objects=8, seed=seed)
    specs = world.object_specs
    for noise, bound in ((NoiseConfig.zero(), CLEAN_BOUND), (NoiseConfig(), NOISY_BOUND)):
        obs = Perception(world.model, noise=noise, seed=seed).observe(world.data, specs)
        ids = {o.id for o in obs.scene.objects}
        assert ids <= set(specs)
        if noise.depth_sigma_1m == 0:
            assert ids == {oid for oid, v in obs.visibility.items() if v > 0}
        for o in obs.scene.objects:
            pos, _ = world.object_pose(o.id)
            if obs.visibility[o.id] > 0.9:
                assert np.linalg.norm(np.subtract(o.position, pos)) < bound, (o.id, noise)
            label = catalog.CATEGORIES[specs[o.id].category].label
            if noise.confusion_probability == 0:
                assert o.category == label  # the catalogue name maps to the detector label
                assert o.confidence == 1.0 or obs.visibility[o.id] < 0.5


def test_round_produce_is_completed_from_the_side_the_camera_sees():
    # seen from one oblique side a fruit's far half is hidden; the completed box is the
    # disc's axis-aligned square, centred within a few mm of the truth
    world = world_mod.World.from_layout([("apple", "red", 0.45, 0.12, 0.0), ("bell_pepper", "green", 0.62, -0.08, 0.0),
                                         ("tomato", "red", 0.40, -0.18, 0.0), ("carrot", "orange", 0.58, 0.2, 0.5)])
    gt = world.ground_truth_scene(cameras=())
    for noise, bound in ((NoiseConfig.zero(), 0.004), (NoiseConfig(miss_probability=0.0), 0.007)):
        scene = Perception(world.model, noise=noise, seed=2).perceive(world.data, world.object_specs)
        for oid in ("apple_1", "bell_pepper_1", "tomato_1"):
            o, t = scene.get(oid), gt.get(oid)
            assert o.yaw == 0.0 and o.size[0] == o.size[1], oid
            assert np.hypot(o.position[0] - t.position[0], o.position[1] - t.position[1]) < bound, (oid, noise)
            assert abs(o.size[0] - t.size[0]) / 2 < bound, oid
        assert scene.get("carrot_1").yaw != 0.0  # not round: its own heading


def test_colours_and_flags_on_the_world():
    world = world_mod.World.from_layout([("bowl", "blue", 0.40, 0.15, 0.0), ("apple", "red", 0.55, -0.10, 0.0),
                                         ("banana", "yellow", 0.38, -0.22, 0.6), ("cup", "white", 0.60, 0.15, 0.0)])
    scene = Perception(world.model, noise=NoiseConfig.zero()).perceive(world.data, world.object_specs)
    got = {o.id: (o.category, o.attr("color"), o.receptacle) for o in scene.objects}
    assert got == {"bowl_1": ("bowl", "blue", True), "apple_1": ("apple", "red", False),
                   "banana_1": ("banana", "yellow", False), "cup_1": ("cup", "white", True)}


def test_perception_follows_a_recompiled_world():
    world = world_mod.World.from_layout([("apple", "red", 0.50, 0.0, 0.0)])
    p = Perception(world.model, noise=NoiseConfig.zero())
    assert [o.id for o in p.perceive(world.data, world.object_specs).objects] == ["apple_1"]
    add = getattr(world, "add_object", None)
    if add is None:
        pytest.skip("World.add_object not available")
    add(catalog.make_spec("lemon", "lemon_1", (0.45, 0.2)))
    scene = p.perceive(world.data, world.object_specs)
    assert [o.id for o in scene.objects] == ["apple_1", "lemon_1"] and p.model is world.model

"""Camera models and offscreen rendering: intrinsics, extrinsics, depth, segmentation,
isolated-object counts and the GL backend selection (in subprocesses)."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
sys.path.insert(0, str(Path(__file__).parent))

from test_sim_percep_fixture import build, spec, standard_specs  # noqa: E402

from refguard.errors import ConfigError  # noqa: E402
from refguard.sim import render  # noqa: E402
from refguard.sim.camera import (backproject, intrinsics_for, intrinsics_from_fovy, project,  # noqa: E402
                                 world_from_camera)
from refguard.sim.perception import ObjectGeometry, projected_region, renderer_for  # noqa: E402
from refguard.sim.types import CAMERA_FOVY_DEG, EXTERNAL_EYE, EXTERNAL_TARGET  # noqa: E402

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def world():
    model, data, specs = build(standard_specs())
    return model, data, specs, renderer_for(model)


# -- camera models ------------------------------------------------------------------------

def test_intrinsics_from_fovy_are_d435i_like():
    i = intrinsics_from_fovy(CAMERA_FOVY_DEG, 640, 480)
    assert i.fx == pytest.approx(615.0, abs=0.5) and i.fy == i.fx
    assert (i.cx, i.cy, i.width, i.height) == (320.0, 240.0, 640, 480)
    with pytest.raises(ConfigError, match="fovy"):
        intrinsics_from_fovy(0.0, 640, 480)


def test_world_from_camera_is_opencv_and_looks_at_the_target(world):
    model, data, _, _ = world
    T = world_from_camera(model, data, "external")
    R = T[:3, :3]
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-9)
    assert np.linalg.det(R) == pytest.approx(1.0)
    fwd = np.subtract(EXTERNAL_TARGET, EXTERNAL_EYE)
    np.testing.assert_allclose(R[:, 2], fwd / np.linalg.norm(fwd), atol=1e-6)  # optical z forward
    assert R[2, 1] < 0  # optical y (image down) points down in the world for a level camera
    with pytest.raises(ConfigError, match="nope"):
        world_from_camera(model, data, "nope")


def test_project_inverts_backproject():
    intr = intrinsics_from_fovy(CAMERA_FOVY_DEG, 640, 480)
    rng = np.random.default_rng(0)
    rows, cols = rng.integers(0, 480, 50), rng.integers(0, 640, 50)
    depth = np.zeros((480, 640), np.float32)
    depth[rows, cols] = rng.uniform(0.3, 2.0, 50)
    p = backproject(depth, intr, rows, cols)
    uv, z = project(p, np.eye(4), intr)
    np.testing.assert_allclose(uv, np.stack([cols + 0.5, rows + 0.5], 1), atol=1e-9)
    np.testing.assert_allclose(z, depth[rows, cols], rtol=1e-6)


# -- rendering -----------------------------------------------------------------------------

def test_render_shapes_and_metric_depth(world):
    """The image centre of the external camera sees the table at EXTERNAL_TARGET: depth,
    intrinsics and extrinsics agree to a few millimetres."""
    model, data, _, r = world
    v = r.render(data, "external")
    assert v.rgb.shape == (480, 640, 3) and v.rgb.dtype == np.uint8
    assert v.depth.shape == (480, 640) and v.depth.dtype == np.float32
    assert v.geom_ids.shape == (480, 640)
    T = world_from_camera(model, data, "external")
    intr = intrinsics_for(model, "external", 640, 480)
    rows, cols = np.array([239, 239, 240, 240]), np.array([319, 320, 319, 320])
    p = T[:3, :3] @ backproject(v.depth, intr, rows, cols).T + T[:3, 3:4]
    np.testing.assert_allclose(p.mean(axis=1), EXTERNAL_TARGET, atol=4e-3)
    assert v.geom_ids[240, 320] == model.geom("table").id


def test_depth_of_a_box_top_is_its_height(world):
    model, data, specs, r = world
    s = specs["box_1"]
    v = r.render(data, "wrist")
    gid = model.body(s.body_name).geomadr[0]
    rows, cols = np.nonzero(v.geom_ids == gid)
    T = world_from_camera(model, data, "wrist")
    pts = T[:3, :3] @ backproject(v.depth, intrinsics_for(model, "wrist", 640, 480), rows, cols).T + T[:3, 3:4]
    top = np.abs(pts[2] - s.size[2]) < 1e-3
    assert top.mean() > 0.5  # the wrist camera mostly sees the top face, flat at z = height
    assert np.all(pts[2] < s.size[2] + 1e-3) and np.all(pts[2] > -1e-3)


def test_segmentation_labels_each_object(world):
    model, data, specs, r = world
    v = r.render(data, "external")
    geo = ObjectGeometry.of(model)
    inst = geo.lut[v.geom_ids]
    seen = {geo.ids[k] for k in np.unique(inst) if k >= 0}
    assert seen == set(specs)
    # the projected body centre of the cup is cup pixels
    T, intr = world_from_camera(model, data, "external"), intrinsics_for(model, "external", 640, 480)
    uv, _ = project(np.array([specs["cup_1"].position]), T, intr)
    assert geo.ids[inst[int(uv[0, 1]), int(uv[0, 0])]] == "cup_1"


def test_isolated_counts_match_unoccluded_masks(world):
    model, data, specs, r = world
    v = r.render(data, "wrist")
    geo = ObjectGeometry.of(model)
    inst = geo.lut[v.geom_ids]
    T, intr = world_from_camera(model, data, "wrist"), intrinsics_for(model, "wrist", 640, 480)
    for oid in ("lemon_1", "cup_1", "bar_1"):
        k = geo.ids.index(oid)
        region = projected_region(geo.world_corners(data, k), T, intr)
        visible = np.count_nonzero(inst == k)
        for max_side in (160, 40):  # 40 forces the scaled-down crop path
            (n,) = r.isolated_pixel_counts(data, "wrist", [geo.geoms[k]], [region], max_side=max_side)
            assert n == pytest.approx(visible, rel=0.02 if max_side == 160 else 0.08), (oid, max_side)


def test_isolated_counts_batched_equal_one_by_one(world):
    """Several crops share one buffer read (packed on shelves, several batches when they
    do not fit): each count equals the one from rendering that object alone."""
    model, data, specs, r = world
    geo = ObjectGeometry.of(model)
    for cam in ("external", "wrist"):
        T, intr = world_from_camera(model, data, cam), intrinsics_for(model, cam, 640, 480)
        ks = list(range(len(geo.ids)))
        regions = [projected_region(geo.world_corners(data, k), T, intr) for k in ks]
        sets = [geo.geoms[k] for k in ks]
        for max_side in (160, 400):  # 400: big crops force several batches
            together = r.isolated_pixel_counts(data, cam, sets * 2, regions * 2, max_side=max_side)
            alone = [r.isolated_pixel_counts(data, cam, [g], [reg], max_side=max_side)[0]
                     for g, reg in zip(sets, regions)]
            np.testing.assert_array_equal(together, alone * 2)
            assert np.all(together > 0)


def test_isolated_counts_include_the_part_outside_the_image():
    """A box half outside the image: the unoccluded count is about twice the visible one."""
    model, data, _ = build([spec("edge_1", "box", "box", (0.10, 0.10, 0.04), (0.5, 0.0, 0.02))])
    r = renderer_for(model)
    T, intr = world_from_camera(model, data, "wrist"), intrinsics_for(model, "wrist", 640, 480)
    # shift the camera's view: place the box so its centre projects on the left image edge
    ray = T[:3, :3] @ np.array([(0.5 - intr.cx) / intr.fx, 0.0, 1.0])
    t = -T[2, 3] / ray[2]
    centre = T[:3, 3] + t * ray
    data.qpos[:3] = [centre[0], centre[1], 0.02]
    import mujoco
    mujoco.mj_forward(model, data)
    geo = ObjectGeometry.of(model)
    v = r.render(data, "wrist")
    visible = np.count_nonzero(geo.lut[v.geom_ids] == 0)
    region = projected_region(geo.world_corners(data, 0), world_from_camera(model, data, "wrist"), intr)
    assert region[0] < 0
    (n,) = r.isolated_pixel_counts(data, "wrist", [geo.geoms[0]], [region])
    assert 0.35 < visible / n < 0.65


def test_unknown_camera_is_a_clear_error(world):
    _, data, _, r = world
    with pytest.raises(render.RenderError, match="camera 'top' is not in the model"):
        r.render(data, "top")


# -- backend selection -----------------------------------------------------------------------

def test_choose_backend_order_and_reasons():
    ok = lambda: None  # noqa: E731
    bad = lambda: "missing"  # noqa: E731
    assert render.choose_backend({}, probes={"egl": ok, "osmesa": ok}) == render.BackendChoice("egl", False)
    c = render.choose_backend({}, probes={"egl": bad, "osmesa": ok})
    assert (c.name, c.forced, c.tried) == ("osmesa", False, (("egl", "missing"),))
    c = render.choose_backend({}, probes={"egl": bad, "osmesa": bad})
    assert c.name == "egl" and [n for n, _ in c.tried] == ["egl", "osmesa"]
    c = render.choose_backend({"MUJOCO_GL": "OSMesa"}, probes={"egl": ok, "osmesa": ok})
    assert (c.name, c.forced) == ("osmesa", True)


def _run(code: str, env_changes: dict) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    env.update({k: v for k, v in env_changes.items() if v is not None})
    for k, v in env_changes.items():
        if v is None:
            env.pop(k, None)
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env, capture_output=True,
                          text=True, timeout=120)


_TRY_RENDER = """
    import os
    from refguard.sim.render import RenderError, gl_backend
    try:
        print("backend", gl_backend(), os.environ.get("MUJOCO_GL"))
    except RenderError as e:
        print("RenderError:", e)
"""


def test_forced_unavailable_backend_gives_a_clear_error():
    if render._probe_osmesa() is None:  # osmesa exists here: force glfw with no display instead
        forced, extra = "glfw", {"DISPLAY": None, "WAYLAND_DISPLAY": None}
    else:
        forced, extra = "osmesa", {}
    out = _run(_TRY_RENDER, {"MUJOCO_GL": forced, **extra})
    assert out.returncode == 0, out.stderr
    assert "RenderError:" in out.stdout, out.stdout
    assert f"MUJOCO_GL={forced} was requested" in out.stdout
    assert "Tried" in out.stdout and "Traceback" not in out.stdout


def test_invalid_backend_name_and_module_main():
    out = _run(_TRY_RENDER, {"MUJOCO_GL": "vulkan"})
    assert "RenderError:" in out.stdout and "'vulkan' is not a backend" in out.stdout
    out = _run("import runpy; runpy.run_module('refguard.sim.render', run_name='__main__')",
               {"MUJOCO_GL": "vulkan"})
    assert out.returncode == 1 and "refguard:" in out.stderr and "Traceback" not in out.stderr


def test_unset_backend_is_chosen_automatically():
    out = _run(_TRY_RENDER, {})
    assert out.returncode == 0, out.stderr
    if "RenderError" in out.stdout:  # no headless GL on this machine: the message says what was tried
        assert "egl" in out.stdout and "osmesa" in out.stdout
    else:
        name, env = out.stdout.split()[1:3]
        assert name in ("egl", "osmesa") and env == name


def test_image_size_is_validated():
    model, _, _ = build([])
    with pytest.raises(render.RenderError, match="positive"):
        render.CameraRenderer(model, width=0, height=10)
    assert math.isfinite(model.vis.global_.offwidth)

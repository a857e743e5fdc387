"""Overlays: candidate boxes drawn where the objects are, the chosen one highlighted, PNG and
GIF files written."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

sys.path.insert(0, str(Path(__file__).parent))

from refguard.errors import ConfigError  # noqa: E402
from refguard.scene import Camera, ObjectNode, Scene  # noqa: E402
from refguard.frames import look_at  # noqa: E402
from refguard.sim.camera import intrinsics_from_fovy, project  # noqa: E402
from refguard.sim.overlay import (CHOSEN_COLOR, box_corners, caption, draw_boxes_2d, draw_candidates,  # noqa: E402
                                  save_png, write_gif)


@pytest.fixture()
def scene():
    T = look_at((1.25, 0.0, 0.65), (0.48, 0.0, 0.0))
    cam = Camera("external", tuple(tuple(r) for r in T), intrinsics_from_fovy(42.64, 640, 480))
    objs = (ObjectNode("bowl_1", "bowl", (0.45, 0.10, 0.03), (0.13, 0.13, 0.06)),
            ObjectNode("bowl_2", "bowl", (0.55, -0.15, 0.03), (0.13, 0.13, 0.06), yaw=0.4))
    return Scene(objs, cameras=(cam,))


def test_box_corners_are_the_box():
    c = box_corners(ObjectNode("a", "box", (1.0, 2.0, 0.5), (0.2, 0.1, 0.4), yaw=np.pi / 2))
    np.testing.assert_allclose(c.min(axis=0), [0.95, 1.9, 0.3], atol=1e-12)
    np.testing.assert_allclose(c.max(axis=0), [1.05, 2.1, 0.7], atol=1e-12)


def test_draw_candidates_marks_the_box_edges_and_the_chosen_one(scene):
    base = np.full((480, 640, 3), 128, np.uint8)
    out = draw_candidates(base, scene, "external", {"bowl_1": 0.93, "bowl_2": 0.07}, chosen="bowl_1")
    assert out.shape == base.shape and not np.shares_memory(out, base)
    assert (base == 128).all()  # input untouched
    cam = scene.camera("external")
    changed = np.any(out != base, axis=2)
    for oid in ("bowl_1", "bowl_2"):
        uv, _ = project(box_corners(scene.get(oid)), cam.world_from_camera, cam.intrinsics)
        u, v = np.round(uv).astype(int).T
        # pixels at the projected corners were drawn over
        assert changed[np.clip(v, 0, 479), np.clip(u, 0, 639)].mean() > 0.7, oid
    # far from both boxes nothing changed
    assert not changed[440:, :100].any() and not changed[:40, 600:].any()
    # the chosen box is green: many pure chosen-colour pixels around bowl_1's corners
    green = np.all(out == CHOSEN_COLOR, axis=2)
    uv, _ = project(box_corners(scene.get("bowl_1")), cam.world_from_camera, cam.intrinsics)
    u0, v0 = np.floor(uv.min(axis=0)).astype(int) - 3
    u1, v1 = np.ceil(uv.max(axis=0)).astype(int) + 3
    assert green[v0:v1, u0:u1].sum() > 100
    assert green.sum() < 2 * green[v0 - 30:v1, u0 - 10:u1 + 10].sum()  # and mostly there (plus its label)


def test_draw_errors_and_2d_boxes(scene):
    base = np.zeros((480, 640, 3), np.uint8)
    with pytest.raises(ConfigError, match="no camera 'wrist'"):
        draw_candidates(base, scene, "wrist", {"bowl_1": 1.0})
    with pytest.raises(ConfigError, match="'cup_9' is not an object"):
        draw_candidates(base, scene, "external", {"cup_9": 1.0})
    with pytest.raises(ConfigError, match="image"):
        draw_candidates(base[..., 0], scene, "external", {})
    out = draw_boxes_2d(base, [((100, 100, 200, 180), "cup_1 0.50"), ((300, 200, 350, 260), "")], chosen=1)
    assert np.all(out[230, 300] == CHOSEN_COLOR) and np.all(out[140, 100] != 0)
    assert not np.any(out[150, 150])  # box interiors stay untouched


def test_png_and_gif_files(tmp_path, scene):
    img = draw_candidates(np.full((480, 640, 3), 90, np.uint8), scene, "external", {"bowl_1": 0.6, "bowl_2": 0.4})
    p = save_png(img, tmp_path / "sub" / "overlay.png")
    np.testing.assert_array_equal(np.asarray(Image.open(p).convert("RGB")), img)
    framed = caption(img, "clarify: target-ambiguous")
    assert framed.shape[0] > img.shape[0] and framed.shape[1] == img.shape[1]
    g = write_gif([img, framed, img[::2, ::2]], tmp_path / "anim.gif", fps=4)
    with Image.open(g) as im:
        assert im.n_frames == 3 and im.size == (640, 480) and im.info["duration"] == 250
    with pytest.raises(ConfigError, match="frames"):
        write_gif([], tmp_path / "x.gif")
    with pytest.raises(ConfigError, match="fps"):
        write_gif([img], tmp_path / "x.gif", fps=0)

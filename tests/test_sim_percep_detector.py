"""The simulated detector: noise-config validation, confusion and miss rates (statistical),
seeding, scores, and colour naming from pixels (synthetic and rendered)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))

from refguard.errors import ConfigError  # noqa: E402
from refguard.sim.detector import (Candidate, NoiseConfig, category_flags, detect, name_color,  # noqa: E402
                                   rgb_to_hsv)

N_TRIALS = 4000


def _binomial_tol(p: float, n: int) -> float:
    """4 standard deviations of a binomial rate, at least 0.004."""
    return max(4 * math.sqrt(p * (1 - p) / n), 0.004)


# -- configuration ---------------------------------------------------------------------------

@pytest.mark.parametrize("field,value", [("confusion_probability", 1.5), ("depth_sigma_1m", -0.1),
                                         ("mask_erosion_px", 1.5), ("min_pixels", 0),
                                         ("full_score_visibility", 0.0), ("confusions", (("cup", ()),))])
def test_noise_config_rejects_bad_values_naming_the_field(field, value):
    with pytest.raises(ConfigError, match=field):
        NoiseConfig(**{field: value})


def test_noise_config_with_and_zero():
    z = NoiseConfig.zero()
    assert z.depth_sigma_1m == 0 and z.confusion_probability == 0 and z.score_max == 1.0
    assert NoiseConfig().with_(confusion_probability=0.2).confusion_probability == 0.2
    with pytest.raises(ConfigError, match="noise.bogus"):
        NoiseConfig().with_(bogus=1)
    assert NoiseConfig().depth_sigma(2.0) == pytest.approx(4 * 0.0022)


def test_category_flags():
    assert category_flags("bowl") == (True, True)
    assert category_flags("Lemon") == (True, False)
    assert category_flags("tray") == (False, True)


# -- detection -----------------------------------------------------------------------------

def _cands(category="cup", n=N_TRIALS, visibility=1.0, pixels=2000):
    return [Candidate(f"{category}_{i}", category, visibility, pixels, "red") for i in range(n)]


def test_zero_noise_is_exact():
    dets = detect(_cands("cup", 200), NoiseConfig.zero(), seed=0)
    assert len(dets) == 200
    assert all(d.label == "cup" and d.score == 1.0 and d.visibility == 1.0 and d.color == "red" for d in dets)
    half = detect([Candidate("a", "cup", 0.25, 2000)], NoiseConfig.zero(), seed=0)[0]
    assert half.score == pytest.approx(0.5)  # nu / full_score_visibility


def test_confusions_happen_at_the_configured_rate():
    noise = NoiseConfig()
    p = noise.confusion_probability
    dets = detect(_cands("cup"), noise, seed=11)
    confused = [d for d in dets if d.confused]
    rate = len(confused) / len(dets)
    assert abs(rate - p) <= _binomial_tol(p, len(dets)), rate
    assert {d.label for d in confused} == {"mug"}
    assert all(d.label == "cup" for d in dets if not d.confused)
    # confusion lowers the score (factor 0.8 on 0.95, noise sigma 0.03)
    assert np.mean([d.score for d in confused]) < np.mean([d.score for d in dets if not d.confused]) - 0.1


def test_confusion_rate_follows_the_setting_and_splits_over_look_alikes():
    noise = NoiseConfig(confusion_probability=0.3)
    dets = detect(_cands("lemon"), noise, seed=5)
    confused = [d for d in dets if d.confused]
    assert abs(len(confused) / len(dets) - 0.3) <= _binomial_tol(0.3, len(dets))
    limes = sum(d.label == "lime" for d in confused) / len(confused)
    assert abs(limes - 0.5) <= _binomial_tol(0.5, len(confused))
    assert {d.label for d in confused} == {"lime", "orange"}
    # a category without look-alikes is never confused
    assert not any(d.confused for d in detect(_cands("banana", 500), noise, seed=5))


def test_heavily_occluded_objects_are_missed_more_often():
    noise = NoiseConfig()
    seen_occluded = len(detect(_cands("cup", visibility=0.2), noise, seed=3)) / N_TRIALS
    seen_visible = len(detect(_cands("cup", visibility=0.9), noise, seed=3)) / N_TRIALS
    p_occ, p_vis = noise.occluded_miss_probability, noise.miss_probability
    assert abs((1 - seen_occluded) - p_occ) <= _binomial_tol(p_occ, N_TRIALS)
    assert abs((1 - seen_visible) - p_vis) <= _binomial_tol(p_vis, N_TRIALS)
    assert detect(_cands("cup", 50, pixels=10), noise, seed=3) == []  # below min_pixels


def test_detection_is_seeded_and_independent_of_other_objects():
    noise = NoiseConfig(confusion_probability=0.5)
    a = detect(_cands("cup", 300), noise, seed=(4, 2))
    b = detect(_cands("cup", 300), noise, seed=(4, 2))
    c = detect(_cands("cup", 300), noise, seed=(4, 3))
    assert a == b and a != c
    # dropping every other candidate leaves the remaining detections unchanged
    sub = detect(_cands("cup", 300)[::2], noise, seed=(4, 2))
    keep = {f"cup_{i}" for i in range(0, 300, 2)}
    assert sub == [d for d in a if d.instance_id in keep]


def test_scores_fall_with_visibility_and_stay_in_range():
    noise = NoiseConfig()
    lo = [d.score for d in detect(_cands("cup", 500, visibility=0.35), noise, seed=1)]
    hi = [d.score for d in detect(_cands("cup", 500, visibility=1.0), noise, seed=1)]
    assert np.mean(lo) < np.mean(hi) - 0.2
    assert all(0.0 <= s <= 1.0 for s in lo + hi)


# -- colour naming ---------------------------------------------------------------------------

def test_rgb_to_hsv_reference_values():
    h, s, v = rgb_to_hsv(np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [128, 128, 128], [255, 255, 0]]))
    np.testing.assert_allclose(h, [0, 120, 240, 0, 60])
    np.testing.assert_allclose(s, [1, 1, 1, 0, 1])
    np.testing.assert_allclose(v, [1, 1, 1, 128 / 255, 1])


def _shaded(rgb, n=400, seed=0):
    """Pixels of a lit object of base colour ``rgb``: brightness 0.55 .. 1.15 of it."""
    rng = np.random.default_rng(seed)
    k = rng.uniform(0.55, 1.15, size=(n, 1))
    return np.clip(np.asarray(rgb)[None] * 255 * k, 0, 255).astype(np.uint8)


@pytest.mark.parametrize("name,rgb", [
    ("red", (0.80, 0.07, 0.05)), ("green", (0.22, 0.55, 0.14)), ("yellow", (0.96, 0.80, 0.10)),
    ("orange", (0.96, 0.48, 0.06)), ("purple", (0.30, 0.09, 0.36)), ("brown", (0.40, 0.26, 0.12)),
    ("white", (0.93, 0.93, 0.91)), ("black", (0.08, 0.08, 0.09)), ("blue", (0.14, 0.30, 0.78)),
    ("gray", (0.50, 0.50, 0.52)),
])
def test_name_color_of_shaded_pixels(name, rgb):
    assert name_color(_shaded(rgb)) == name


def test_name_color_two_tone_and_empty():
    px = np.concatenate([_shaded((0.96, 0.80, 0.10), 300), _shaded((0.93, 0.93, 0.91), 250, seed=1)])
    assert name_color(px) == "yellow and white"
    assert name_color(px, two_tone=False) == "yellow"
    mostly = np.concatenate([_shaded((0.96, 0.80, 0.10), 500), _shaded((0.93, 0.93, 0.91), 60, seed=1)])
    assert name_color(mostly) == "yellow"  # a small highlight is not a second tone
    assert name_color(np.zeros((0, 3), np.uint8)) is None


def test_name_color_from_rendered_pixels():
    """Objects rendered in the simulator get their colour names back from their pixels."""
    pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    from test_sim_percep_fixture import build, spec

    from refguard.sim.perception import Perception

    palette = {"red": (0.80, 0.07, 0.05), "green": (0.22, 0.55, 0.14), "yellow": (0.96, 0.80, 0.10),
               "blue": (0.14, 0.30, 0.78), "white": (0.93, 0.93, 0.91), "black": (0.08, 0.08, 0.09),
               "orange": (0.96, 0.48, 0.06), "purple": (0.30, 0.09, 0.36)}
    specs = []
    for i, (name, rgb) in enumerate(palette.items()):
        x, y = 0.38 + 0.16 * (i % 3), -0.20 + 0.16 * (i // 3)
        shape = "box" if i % 2 else "cylinder"
        specs.append(spec(f"o{i}_1", "box", shape, (0.07, 0.07, 0.07), (x, y, 0.035), rgba=(*rgb, 1), color=name))
    specs.append(spec("tt_1", "can", "two_tone", (0.07, 0.07, 0.10), (0.70, 0.22, 0.05),
                      rgba=(0.96, 0.80, 0.10, 1), color="yellow and white"))
    model, data, by_id = build(specs)
    scene = Perception(model, noise=_no_color_noise(), seed=0).perceive(data, by_id)
    got = {o.id: o.attr("color") for o in scene.objects}
    want = {s.id: s.color for s in specs}
    assert got.pop("tt_1") in ("yellow and white", "white and yellow")
    want.pop("tt_1")
    assert got == want


def _no_color_noise():
    return NoiseConfig(color_dropout=0.0, miss_probability=0.0, occluded_miss_probability=0.0)

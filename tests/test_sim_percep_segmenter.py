"""Segmenters: instance masks, the sim segmenter, the SAM 3 adapter against a fake
``transformers`` module, and perception with a segmenter that gives no identities."""

from __future__ import annotations

import sys
import types
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))

from refguard.errors import ConfigError  # noqa: E402
from refguard.sim.segmenter import Frame, InstanceMask, Sam3Segmenter, Segmenter, SimSegmenter  # noqa: E402


def test_instance_mask_crop_round_trip():
    full = np.zeros((6, 8), bool)
    full[2:4, 3:7] = True
    full[3, 3] = False
    m = InstanceMask.from_full(full, label="cup", score=0.8)
    assert m.bbox == (3, 2, 7, 4) and m.mask.shape == (2, 4) and m.area == 7
    np.testing.assert_array_equal(m.full(full.shape), full)
    rows, cols = m.pixels()
    assert set(zip(rows.tolist(), cols.tolist())) == set(zip(*np.nonzero(full)))
    assert InstanceMask.from_full(np.zeros((3, 3), bool)) is None
    with pytest.raises(ValueError, match="bbox"):
        InstanceMask(bbox=(0, 0, 2, 2), mask=np.ones((3, 3), bool))


def test_sim_segmenter_reads_the_instance_image():
    inst = np.full((5, 6), -1, np.int16)
    inst[1:3, 1:3] = 0
    inst[3:5, 4:6] = 1
    frame = Frame("external", np.zeros((5, 6, 3), np.uint8), None, inst, ("cup_1", "bowl_1"), ("cup", "bowl"),
                  ((0, 0, 6, 5), None))
    seg = SimSegmenter()
    assert isinstance(seg, Segmenter)
    masks = seg.segment(frame)
    assert [(m.instance_id, m.label, m.bbox, m.area) for m in masks] == [("cup_1", "cup", (1, 1, 3, 3), 4)]
    frame2 = Frame("external", frame.rgb, None, inst, frame.instance_ids, frame.instance_labels)
    assert [m.instance_id for m in seg.segment(frame2)] == ["cup_1", "bowl_1"]
    assert SimSegmenter(min_pixels=5).segment(frame2) == []
    with pytest.raises(ConfigError, match="frame.instances"):
        seg.segment(Frame("external", frame.rgb))


# -- SAM 3 adapter with a fake transformers ----------------------------------------------------

class _Tensor:
    """Enough of a torch tensor for the adapter: tolist, detach/cpu/numpy."""

    def __init__(self, a):
        self.a = np.asarray(a)

    def tolist(self):
        return self.a.tolist()

    def detach(self):
        return self

    def cpu(self):
        return self

    def numpy(self):
        return self.a


def _fake_modules(found):
    """A fake ``transformers`` exposing Sam3Model/Sam3Processor and a fake ``torch``; the
    processor returns ``found[prompt]`` = list of (full mask, score)."""
    calls = {"processor": [], "post": [], "model": [], "loaded": []}

    class Inputs(dict):
        def to(self, device):
            calls["to"] = device
            return self

    class Sam3Processor:
        @classmethod
        def from_pretrained(cls, model_id, **kw):
            calls["loaded"].append(("processor", model_id, kw))
            return cls()

        def __call__(self, *, images, text, return_tensors):
            calls["processor"].append((images.size, text, return_tensors))
            return Inputs(text=text, original_sizes=_Tensor([[images.size[1], images.size[0]]]))

        def post_process_instance_segmentation(self, outputs, *, threshold, mask_threshold, target_sizes):
            calls["post"].append((threshold, mask_threshold, target_sizes))
            items = found.get(outputs["text"].lower(), [])
            return [{"masks": [_Tensor(m) for m, _ in items], "scores": [_Tensor(s) for _, s in items],
                     "boxes": []}]

    class Sam3Model:
        @classmethod
        def from_pretrained(cls, model_id, **kw):
            calls["loaded"].append(("model", model_id, kw))
            return cls()

        def to(self, device):
            return self

        def eval(self):
            calls["eval"] = True

        def __call__(self, **inputs):
            calls["model"].append(inputs["text"])
            return {"text": inputs["text"]}

    class _NoGrad:
        def __enter__(self):
            calls["no_grad"] = True

        def __exit__(self, *a):
            return False

    tf = types.SimpleNamespace(Sam3Model=Sam3Model, Sam3Processor=Sam3Processor, __version__="fake")
    torch = types.SimpleNamespace(no_grad=_NoGrad)
    return tf, torch, calls


def test_sam3_adapter_calls_the_transformers_api_and_converts_masks():
    cup = np.zeros((4, 6), np.uint8)
    cup[1:3, 2:5] = 1
    found = {"cup": [(cup, 0.91), (np.zeros((4, 6), np.uint8), 0.7)], "bowl": []}
    tf, torch, calls = _fake_modules(found)
    seg = Sam3Segmenter(device="cpu", threshold=0.4, mask_threshold=0.6, transformers_module=tf, torch_module=torch)
    assert isinstance(seg, Segmenter)
    rgb = np.zeros((4, 6, 3), np.uint8)
    masks = seg.segment(Frame("external", rgb), prompts=("Cup", "bowl"))
    assert [(m.label, m.bbox, m.score, m.instance_id) for m in masks] == [("cup", (2, 1, 5, 3), 0.91, None)]
    assert calls["loaded"] == [("processor", "facebook/sam3", {"local_files_only": True}),
                               ("model", "facebook/sam3", {"local_files_only": True})]
    assert calls["processor"] == [((6, 4), "Cup", "pt"), ((6, 4), "bowl", "pt")]
    assert calls["post"] == [(0.4, 0.6, [[4, 6]])] * 2
    assert calls["model"] == ["Cup", "bowl"] and calls["no_grad"] and calls["eval"] and calls["to"] == "cpu"
    # the model is loaded once
    seg.segment(Frame("external", rgb), prompts=("cup",))
    assert len(calls["loaded"]) == 2


def test_sam3_adapter_errors_are_clear():
    with pytest.raises(ConfigError, match="threshold"):
        Sam3Segmenter(threshold=2.0)
    tf, torch, _ = _fake_modules({})
    seg = Sam3Segmenter(transformers_module=tf, torch_module=torch)
    with pytest.raises(ConfigError, match="prompts"):
        seg.segment(Frame("external", np.zeros((2, 2, 3), np.uint8)))
    old = types.SimpleNamespace(__version__="4.40.0")
    with pytest.raises(ConfigError, match="transformers 4.40.0 has no Sam3Model"):
        Sam3Segmenter(transformers_module=old, torch_module=torch).segment(
            Frame("external", np.zeros((2, 2, 3), np.uint8)), prompts=("cup",))

    class Missing:
        @classmethod
        def from_pretrained(cls, *a, **k):
            raise OSError("not in the local cache")

    offline = types.SimpleNamespace(Sam3Model=Missing, Sam3Processor=Missing)
    with pytest.raises(ConfigError, match="cannot load SAM 3 weights"):
        Sam3Segmenter(transformers_module=offline, torch_module=torch).segment(
            Frame("external", np.zeros((2, 2, 3), np.uint8)), prompts=("cup",))


# -- perception with an identity-free segmenter ---------------------------------------------------

class _AnonymousSegmenter:
    """Exact masks and labels like the sim, but no identities and a fixed score (what a
    real open-vocabulary segmenter gives)."""

    def __init__(self):
        self.inner = SimSegmenter()
        self.prompts = None

    def segment(self, frame, prompts=()):
        self.prompts = tuple(prompts)
        return [InstanceMask(m.bbox, m.mask, label=m.label, score=0.88) for m in self.inner.segment(frame)]


def test_perception_fuses_anonymous_masks_across_views():
    pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    from test_sim_percep_fixture import build, standard_specs

    from refguard.sim.detector import NoiseConfig
    from refguard.sim.perception import Perception

    model, data, specs = build(standard_specs())
    seg = _AnonymousSegmenter()
    scene = Perception(model, noise=NoiseConfig.zero(), segmenter=seg).perceive(data, specs)
    assert seg.prompts == tuple(sorted({s.category for s in specs.values()}))
    assert len(scene.objects) == len(specs)  # one object per true object: the two views were merged
    by_cat = {}
    for o in scene.objects:
        by_cat.setdefault(o.category, []).append(o)
        assert o.id.startswith(o.category + "_") and o.confidence == pytest.approx(0.88)
    for s in specs.values():
        (o,) = by_cat[s.category]
        assert np.linalg.norm(np.subtract(o.position, s.position)) < 0.01

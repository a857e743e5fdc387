"""Instance segmenters: the protocol, the simulator's ground-truth segmenter, a SAM 3 adapter.

A :class:`Segmenter` turns one camera :class:`Frame` into :class:`InstanceMask` s. The sim
segmenter reads the instance render (exact masks, persistent ids, true categories; the
detector noise model in :mod:`refguard.sim.detector` is applied afterwards). The SAM 3
adapter runs Meta's Segment Anything 3 through Hugging Face ``transformers``
(``Sam3Model`` / ``Sam3Processor``, promptable concept segmentation: one text prompt per
category, every matching instance returned). It is an optional extra (``pip install
refguard[sam]`` plus ``torch``); the weights (``facebook/sam3``, gated on the Hub) cannot
be fetched in this project's offline build, so the adapter is tested with a fake module.
"""

from __future__ import annotations

import importlib
import logging
from dataclasses import dataclass, field
from typing import Any, Mapping, Protocol, Sequence, runtime_checkable

import numpy as np

from ..errors import ConfigError

logger = logging.getLogger(__name__)

BBox = tuple[int, int, int, int]  # (u0, v0, u1, v1), half-open pixel box


@dataclass(frozen=True, eq=False)
class InstanceMask:
    """One segmented instance in one image.

    ``mask`` is the boolean mask cropped to ``bbox = (u0, v0, u1, v1)`` (half-open pixel
    box, columns u, rows v), so ``mask.shape == (v1 - v0, u1 - u0)``. ``label`` is the
    category the segmenter assigns (None if it does not name classes), ``score`` its
    confidence in [0, 1], ``instance_id`` a persistent identity when the segmenter knows
    one (the simulator does; real models do not).
    """

    bbox: BBox
    mask: np.ndarray
    label: str | None = None
    score: float = 1.0
    instance_id: str | None = None

    def __post_init__(self):
        u0, v0, u1, v1 = self.bbox
        if self.mask.shape != (v1 - v0, u1 - u0):
            raise ValueError(f"mask shape {self.mask.shape} does not match bbox {self.bbox}")

    @property
    def area(self) -> int:
        return int(np.count_nonzero(self.mask))

    def full(self, shape: tuple[int, int]) -> np.ndarray:
        """The mask pasted into an all-False image of ``shape`` (H, W)."""
        out = np.zeros(shape, dtype=bool)
        u0, v0, u1, v1 = self.bbox
        out[v0:v1, u0:u1] = self.mask
        return out

    def pixels(self) -> tuple[np.ndarray, np.ndarray]:
        """(rows, cols) of the mask's pixels in full-image coordinates."""
        r, c = np.nonzero(self.mask)
        return r + self.bbox[1], c + self.bbox[0]

    @classmethod
    def from_full(cls, full_mask: np.ndarray, **kw) -> "InstanceMask | None":
        """Crop a full-image boolean mask to its bounding box; None if it is empty."""
        m = np.asarray(full_mask, dtype=bool)
        rows, cols = np.any(m, axis=1), np.any(m, axis=0)
        if not rows.any():
            return None
        v0, v1 = np.flatnonzero(rows)[[0, -1]]
        u0, u1 = np.flatnonzero(cols)[[0, -1]]
        return cls(bbox=(int(u0), int(v0), int(u1) + 1, int(v1) + 1),
                   mask=m[v0:v1 + 1, u0:u1 + 1].copy(), **kw)


@dataclass(frozen=True, eq=False)
class Frame:
    """What a segmenter may look at for one camera.

    ``rgb`` (H, W, 3) uint8 and ``depth`` (H, W) metres are always there. The simulator
    adds ``instances`` ((H, W) int16 index into ``instance_ids``, -1 for none),
    ``instance_labels`` (true category per index) and ``regions`` (a pixel box per index
    that contains that instance's projection, to keep mask extraction cheap).
    """

    camera: str
    rgb: np.ndarray
    depth: np.ndarray | None = None
    instances: np.ndarray | None = None
    instance_ids: tuple[str, ...] = ()
    instance_labels: tuple[str, ...] = ()
    regions: tuple[BBox | None, ...] = ()
    extra: Mapping[str, Any] = field(default_factory=dict)


@runtime_checkable
class Segmenter(Protocol):
    """Anything that turns a frame into instance masks.

    ``prompts`` are the category names to look for (open-vocabulary models use them; the
    sim segmenter ignores them and reports every object it renders).
    """

    def segment(self, frame: Frame, prompts: Sequence[str] = ()) -> list[InstanceMask]:
        ...


class SimSegmenter:
    """Ground-truth instance masks from the simulator's segmentation render.

    Every instance with at least ``min_pixels`` visible pixels is returned with its true
    id and category and score 1.0, in index order.
    """

    def __init__(self, *, min_pixels: int = 1):
        if min_pixels < 1:
            raise ConfigError("min_pixels", f"must be >= 1, got {min_pixels}")
        self.min_pixels = min_pixels

    def segment(self, frame: Frame, prompts: Sequence[str] = ()) -> list[InstanceMask]:
        if frame.instances is None:
            raise ConfigError("frame.instances", "the sim segmenter needs the instance render")
        inst = frame.instances
        H, W = inst.shape
        out = []
        for k, oid in enumerate(frame.instance_ids):
            region = frame.regions[k] if k < len(frame.regions) else (0, 0, W, H)
            if region is None:
                continue
            u0, v0 = max(0, region[0]), max(0, region[1])
            u1, v1 = min(W, region[2]), min(H, region[3])
            if u1 <= u0 or v1 <= v0:
                continue
            crop = inst[v0:v1, u0:u1] == k
            if np.count_nonzero(crop) < self.min_pixels:
                continue
            rows, cols = np.any(crop, axis=1), np.any(crop, axis=0)
            r0, r1 = np.flatnonzero(rows)[[0, -1]]
            c0, c1 = np.flatnonzero(cols)[[0, -1]]
            label = frame.instance_labels[k] if k < len(frame.instance_labels) else None
            out.append(InstanceMask(bbox=(u0 + int(c0), v0 + int(r0), u0 + int(c1) + 1, v0 + int(r1) + 1),
                                    mask=crop[r0:r1 + 1, c0:c1 + 1].copy(), label=label, score=1.0,
                                    instance_id=oid))
        return out


class Sam3Segmenter:
    """SAM 3 promptable concept segmentation through ``transformers``.

    For each prompt ``p`` this runs, following the ``transformers`` SAM 3 documentation::

        inputs = processor(images=image, text=p, return_tensors="pt").to(device)
        with torch.no_grad():
            outputs = model(**inputs)
        result = processor.post_process_instance_segmentation(
            outputs, threshold=threshold, mask_threshold=mask_threshold,
            target_sizes=inputs.get("original_sizes").tolist())[0]

    and turns ``result["masks"]`` / ``result["scores"]`` into :class:`InstanceMask` s
    labelled ``p``. ``transformers`` and ``torch`` are imported on first use (pass
    ``transformers_module`` / ``torch_module`` to inject others, e.g. in tests).
    ``local_files_only=True`` by default: the gated ``facebook/sam3`` weights must already
    be in the Hugging Face cache; nothing is downloaded unless you say so.
    """

    def __init__(self, model_id: str = "facebook/sam3", *, device: str = "cpu",
                 threshold: float = 0.5, mask_threshold: float = 0.5, local_files_only: bool = True,
                 transformers_module: Any = None, torch_module: Any = None):
        for name, v in (("threshold", threshold), ("mask_threshold", mask_threshold)):
            if not 0.0 <= v <= 1.0:
                raise ConfigError(name, f"must be in [0, 1], got {v:g}")
        self.model_id, self.device = model_id, device
        self.threshold, self.mask_threshold = threshold, mask_threshold
        self.local_files_only = local_files_only
        self._tf, self._torch = transformers_module, torch_module
        # objects of the untyped transformers module, loaded on first use
        self._model: Any = None
        self._processor: Any = None

    def _load(self) -> None:
        if self._model is not None:
            return
        if self._tf is None:
            try:
                self._tf = importlib.import_module("transformers")
            except ImportError:
                raise ConfigError("segmenter", "SAM 3 needs the optional 'sam' extra "
                                  "(pip install 'refguard[sam]' torch)") from None
        if self._torch is None:
            try:
                self._torch = importlib.import_module("torch")
            except ImportError:
                raise ConfigError("segmenter", "SAM 3 needs torch (pip install torch)") from None
        if not hasattr(self._tf, "Sam3Model") or not hasattr(self._tf, "Sam3Processor"):
            version = getattr(self._tf, "__version__", "?")
            raise ConfigError("segmenter", f"transformers {version} has no Sam3Model/Sam3Processor; "
                              "install a release that includes SAM 3")
        try:
            self._processor = self._tf.Sam3Processor.from_pretrained(
                self.model_id, local_files_only=self.local_files_only)
            self._model = self._tf.Sam3Model.from_pretrained(
                self.model_id, local_files_only=self.local_files_only).to(self.device)
        except OSError as e:
            raise ConfigError("segmenter", f"cannot load SAM 3 weights {self.model_id!r}: {e}. "
                              "The gated weights must be downloaded beforehand "
                              "(huggingface-cli download facebook/sam3)") from None
        if hasattr(self._model, "eval"):
            self._model.eval()
        logger.info("loaded SAM 3 %s on %s", self.model_id, self.device)

    def segment(self, frame: Frame, prompts: Sequence[str] = ()) -> list[InstanceMask]:
        if not prompts:
            raise ConfigError("prompts", "SAM 3 segments by concept: give at least one category prompt")
        self._load()
        from PIL import Image

        image = Image.fromarray(np.ascontiguousarray(frame.rgb[..., :3]).astype(np.uint8))
        out: list[InstanceMask] = []
        for prompt in prompts:
            prompt = prompt.strip()
            inputs = self._processor(images=image, text=prompt, return_tensors="pt")
            if hasattr(inputs, "to"):
                inputs = inputs.to(self.device)
            with self._torch.no_grad():
                outputs = self._model(**inputs)
            sizes = inputs.get("original_sizes")
            sizes = sizes.tolist() if hasattr(sizes, "tolist") else sizes
            result = self._processor.post_process_instance_segmentation(
                outputs, threshold=self.threshold, mask_threshold=self.mask_threshold,
                target_sizes=sizes)[0]
            masks, scores = result["masks"], result["scores"]
            for m, s in zip(masks, scores):
                m = _to_numpy(m).astype(bool)
                if m.ndim == 3:
                    m = m[0]
                inst = InstanceMask.from_full(m, label=prompt.strip().lower(), score=float(_to_numpy(s)))
                if inst is not None:
                    out.append(inst)
        return out


def _to_numpy(x: Any) -> np.ndarray:
    if hasattr(x, "detach"):
        x = x.detach()
    if hasattr(x, "cpu"):
        x = x.cpu()
    if hasattr(x, "numpy"):
        return np.asarray(x.numpy())
    return np.asarray(x)

"""Drawing grounding candidates on camera images, and writing PNGs and animated GIFs.

:func:`draw_candidates` projects each candidate object's 3D box (centre, size, yaw of its
:class:`~refguard.scene.ObjectNode`) into a camera of the scene with the camera's
intrinsics and extrinsics, draws its 12 edges and a label such as ``bowl_1 0.93`` (object
id and belief weight), and highlights the chosen one (thicker, green; the others orange,
faded by weight). :func:`draw_boxes_2d` does the same with 2D pixel boxes (e.g. mask
bounding boxes). Images are (H, W, 3) uint8 arrays; every function returns a new array.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ..errors import ConfigError
from ..scene import Camera, ObjectNode, Scene
from .camera import project

CHOSEN_COLOR = (40, 220, 90)
OTHER_COLOR = (255, 150, 30)
TEXT_COLOR = (255, 255, 255)
LABEL_BG = (20, 20, 20)

#: The 12 edges of a box as pairs of corner indices (corner i has signs of bits 0, 1, 2).
BOX_EDGES = ((0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7))


def box_corners(node: ObjectNode) -> np.ndarray:
    """The 8 world corners of an object's box: ``p + Rz(yaw) (+-sx/2, +-sy/2, +-sz/2)``;
    corner ``i`` takes the + sign on axis ``k`` when bit ``k`` of ``i`` is set."""
    c, s = math.cos(node.yaw), math.sin(node.yaw)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    half = np.asarray(node.size, dtype=float) / 2
    signs = np.array([[1 if i & 1 else -1, 1 if i & 2 else -1, 1 if i & 4 else -1] for i in range(8)], float)
    return np.asarray(node.position, dtype=float) + (signs * half) @ R.T


def project_box(node: ObjectNode, camera: Camera) -> np.ndarray | None:
    """Pixel coordinates (8, 2) of the box corners in ``camera``, or None if any corner is
    behind the camera or the camera has no intrinsics."""
    if camera.intrinsics is None:
        return None
    uv, z = project(box_corners(node), camera.world_from_camera, camera.intrinsics)
    if np.any(z <= 1e-3):
        return None
    return uv


def _font(size: int):
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        return ImageFont.load_default()


def _label(draw: ImageDraw.ImageDraw, xy, text: str, color, font, image_size) -> None:
    x, y = xy
    l, t, r, b = draw.textbbox((0, 0), text, font=font)
    w, h = r - l + 6, b - t + 4
    x = int(min(max(0, x), image_size[0] - w))
    y = int(min(max(0, y - h - 2), image_size[1] - h))
    draw.rectangle([x, y, x + w, y + h], fill=LABEL_BG, outline=color)
    draw.text((x + 3 - l, y + 2 - t), text, fill=TEXT_COLOR, font=font)


def _blend(color, weight: float):
    """Fade a colour toward grey for low weights: ``c' = g + (c - g) * (0.35 + 0.65 w)``."""
    k = 0.35 + 0.65 * float(np.clip(weight, 0.0, 1.0))
    return tuple(int(round(110 + (ch - 110) * k)) for ch in color)


def _as_image(image: np.ndarray) -> Image.Image:
    a = np.asarray(image)
    if a.ndim != 3 or a.shape[2] not in (3, 4):
        raise ConfigError("image", f"expected an (H, W, 3) RGB array, got shape {a.shape}")
    return Image.fromarray(np.ascontiguousarray(a[..., :3]).astype(np.uint8))


def draw_candidates(image: np.ndarray, scene: Scene, camera: str, weights: Mapping[str, float], *,
                    chosen: str | None = None, font_size: int = 14, width: int = 2,
                    chosen_width: int = 4) -> np.ndarray:
    """Draw the 3D boxes of the objects in ``weights`` (id -> weight) on ``image`` as seen
    from ``scene.camera(camera)``, labelled ``"<id> <weight:.2f>"``; ``chosen`` (an id) is
    drawn last, thicker and green. Objects behind the camera are skipped; unknown ids
    raise :class:`ConfigError`."""
    try:
        cam = scene.camera(camera)
    except KeyError:
        raise ConfigError("camera", f"the scene has no camera {camera!r} "
                          f"(cameras: {', '.join(scene.camera_names) or 'none'})") from None
    if cam.intrinsics is None:
        raise ConfigError(f"cameras.{camera}.intrinsics", "needed to project boxes")
    ids = {o.id for o in scene.objects}
    for oid in list(weights) + ([chosen] if chosen else []):
        if oid not in ids:
            raise ConfigError("weights" if oid in weights else "chosen", f"'{oid}' is not an object of the scene")
    img = _as_image(image)
    draw = ImageDraw.Draw(img)
    font = _font(font_size)
    order = sorted(weights, key=lambda k: (k == chosen, weights[k]))
    if chosen and chosen not in weights:
        order.append(chosen)
    for oid in order:
        node = scene.get(oid)
        uv = project_box(node, cam)
        if uv is None:
            continue
        w = weights.get(oid, 1.0)
        is_chosen = oid == chosen
        color = CHOSEN_COLOR if is_chosen else _blend(OTHER_COLOR, w)
        lw = chosen_width if is_chosen else width
        for i, j in BOX_EDGES:
            draw.line([tuple(uv[i]), tuple(uv[j])], fill=color, width=lw)
        top = uv[np.argmin(uv[:, 1])]
        text = f"{oid} {w:.2f}" if oid in weights else oid
        _label(draw, (top[0] - 10, uv[:, 1].min()), text, color, font, img.size)
    return np.asarray(img)


def draw_boxes_2d(image: np.ndarray, boxes: Sequence[tuple[tuple[int, int, int, int], str]], *,
                  chosen: int | None = None, font_size: int = 14, width: int = 2,
                  chosen_width: int = 4) -> np.ndarray:
    """Draw pixel boxes ``((u0, v0, u1, v1), label)`` (half-open, e.g. mask bounding
    boxes); box number ``chosen`` is thicker and green."""
    img = _as_image(image)
    draw = ImageDraw.Draw(img)
    font = _font(font_size)
    order = [i for i in range(len(boxes)) if i != chosen] + ([chosen] if chosen is not None else [])
    for i in order:
        (u0, v0, u1, v1), text = boxes[i]
        color = CHOSEN_COLOR if i == chosen else OTHER_COLOR
        draw.rectangle([u0, v0, u1 - 1, v1 - 1], outline=color, width=chosen_width if i == chosen else width)
        if text:
            _label(draw, (u0, v0), text, color, font, img.size)
    return np.asarray(img)


def caption(image: np.ndarray, text: str, *, font_size: int = 16) -> np.ndarray:
    """The image with a dark caption bar holding ``text`` added below it."""
    img = _as_image(image)
    font = _font(font_size)
    d0 = ImageDraw.Draw(img)
    l, t, r, b = d0.textbbox((0, 0), text or " ", font=font)
    bar = math.ceil(b - t) + 12  # textbbox may give float extents
    out = Image.new("RGB", (img.width, img.height + bar), LABEL_BG)
    out.paste(img, (0, 0))
    ImageDraw.Draw(out).text((8 - l, img.height + 6 - t), text, fill=TEXT_COLOR, font=font)
    return np.asarray(out)


def save_png(image: np.ndarray, path: str | Path) -> Path:
    """Write an RGB array as a PNG (parent folders are created)."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    _as_image(image).save(p, format="PNG")
    return p


def write_gif(frames: Iterable[np.ndarray], path: str | Path, *, fps: float = 2.0, loop: int = 0) -> Path:
    """Write frames as an animated GIF at ``fps`` frames per second (``loop=0``: forever).
    Frames of another size are resized to the first frame's size."""
    if fps <= 0:
        raise ConfigError("fps", f"must be > 0, got {fps:g}")
    images = [_as_image(f) for f in frames]
    if not images:
        raise ConfigError("frames", "need at least one frame")
    size = images[0].size
    images = [im if im.size == size else im.resize(size, Image.Resampling.BILINEAR) for im in images]
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    pal = [im.convert("P", palette=Image.Palette.ADAPTIVE, colors=255) for im in images]
    pal[0].save(p, format="GIF", save_all=True, append_images=pal[1:], duration=int(round(1000 / fps)),
                loop=loop, optimize=False, disposal=1)
    return p

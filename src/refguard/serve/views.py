"""Camera views for the page: every candidate's 3D box and belief, drawn by the demo's
overlay code (:func:`refguard.sim.overlay.draw_candidates`; needs Pillow, sim extra).

A scene file carries calibrated cameras but no image, so the view is *synthetic*: the
boxes are projected with the camera's intrinsics and extrinsics onto a plain canvas with
the table plane's 10 cm grid (z = the lowest object bottom), and a caption says so.
Objects that are not candidates of the primitive are drawn thin and grey, unlabelled
beyond their id. Returns PNG bytes.
"""

from __future__ import annotations

import io
from typing import Mapping

import numpy as np

from ..scene import Scene
from .core import ServiceError

CANVAS = (38, 42, 50)
GRID = (70, 76, 88)
OTHER = (150, 150, 150)


def available() -> bool:
    try:
        import PIL  # noqa: F401
    except ImportError:
        return False
    return True


def render_view(scene: Scene, camera: str, belief: Mapping[str, float], *, chosen: str | None = None,
                note: str = "") -> bytes:
    """PNG of ``camera``'s synthetic view with the candidates of ``belief`` (id -> weight)."""
    if not available():
        raise ServiceError(501, "views", "camera views need Pillow (install the sim extra)")
    from PIL import Image, ImageDraw
    from ..sim.camera import project
    from ..sim.overlay import BOX_EDGES, caption, draw_candidates, project_box
    try:
        cam = scene.camera(camera)
    except KeyError:
        raise ServiceError(404, "camera", f"the scene has no camera {camera!r} "
                                          f"(cameras: {', '.join(scene.camera_names) or 'none'})") from None
    if cam.intrinsics is None:
        raise ServiceError(422, f"scene.cameras.{camera}.intrinsics", "needed to draw the view")
    w, h = int(cam.intrinsics.width), int(cam.intrinsics.height)
    if not (8 <= w <= 4096 and 8 <= h <= 4096):
        raise ServiceError(422, f"scene.cameras.{camera}.intrinsics", f"image size {w}x{h} is outside 8..4096")
    img = Image.new("RGB", (w, h), CANVAS)
    draw = ImageDraw.Draw(img)
    objs = scene.objects
    if objs:
        P = np.array([o.position for o in objs])
        S = np.array([o.size for o in objs])
        z0 = float(np.min(P[:, 2] - S[:, 2] / 2))
        lo = np.floor((P[:, :2].min(0) - 0.15) * 10) / 10
        hi = np.ceil((P[:, :2].max(0) + 0.15) * 10) / 10
        segs = []
        for x in np.arange(lo[0], hi[0] + 1e-9, 0.1):
            segs.append(((x, lo[1], z0), (x, hi[1], z0)))
        for y in np.arange(lo[1], hi[1] + 1e-9, 0.1):
            segs.append(((lo[0], y, z0), (hi[0], y, z0)))
        for a, b in segs:
            pts = np.linspace(a, b, 16)
            uv, z = project(pts, cam.world_from_camera, cam.intrinsics)
            ok = z > 1e-3
            for i in range(len(pts) - 1):
                if ok[i] and ok[i + 1]:
                    draw.line([tuple(uv[i]), tuple(uv[i + 1])], fill=GRID, width=1)
        for o in objs:
            if o.id in belief:
                continue
            box_uv = project_box(o, cam)
            if box_uv is None:
                continue
            for i, j in BOX_EDGES:
                draw.line([tuple(box_uv[i]), tuple(box_uv[j])], fill=OTHER, width=1)
            top = box_uv[np.argmin(box_uv[:, 1])]
            draw.text((float(top[0]) - 10, float(box_uv[:, 1].min()) - 12), o.id, fill=OTHER)
    weights = {k: float(v) for k, v in belief.items() if any(o.id == k for o in objs)}
    arr = draw_candidates(np.asarray(img), scene, camera, weights,
                          chosen=chosen if chosen in weights or chosen is None else None)
    text = f"{camera} (synthetic: no image in the scene, boxes from its calibration)"
    arr = caption(arr, text + (f"  |  {note}" if note else ""), font_size=12)
    buf = io.BytesIO()
    Image.fromarray(arr).save(buf, format="PNG")
    return buf.getvalue()

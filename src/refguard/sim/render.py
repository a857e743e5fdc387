"""Headless offscreen rendering of MuJoCo cameras: RGB, metric depth, instance segmentation.

Backend selection
-----------------
MuJoCo's Python bindings pick their OpenGL backend from ``MUJOCO_GL`` when ``mujoco`` is
first imported, and PyOpenGL binds its platform (``PYOPENGL_PLATFORM``) on first use, so
the choice has to be made before either happens. This module therefore decides *at import
time, before importing mujoco*:

- if ``MUJOCO_GL`` is set, that backend is used as given (``egl``, ``osmesa``, ``glfw``,
  ``glx``); nothing else is tried;
- otherwise ``egl`` is probed with a few ``ctypes`` calls (load ``libEGL``, enumerate
  devices, initialise a display; PyOpenGL is not touched) and, if it does not work,
  ``osmesa`` (load ``libOSMesa``); the first that works is written to
  ``os.environ["MUJOCO_GL"]`` with ``setdefault``.

The GL context itself is created lazily by the first :class:`CameraRenderer` (one context
per process, shared by all renderers); when that fails a :class:`RenderError` names every
backend tried and why it failed. ``python -m refguard.sim.render`` reports the backend.

Rendering
---------
:class:`CameraRenderer` owns one ``MjrContext`` for one model and image size (create it
once and reuse it: making the context uploads the model's meshes and textures). Per camera
it does one scene update and two passes: a colour pass read back together with the depth
buffer, and a segmentation pass (flat per-geom id colours). Depth is converted from the
OpenGL depth buffer to metric z-depth along the optical axis; pixels with no surface get
depth 0 (the RealSense convention for "no data"). Segmentation is returned as geom ids
(``-1`` where no geom is seen). :meth:`CameraRenderer.isolated_pixel_counts` renders
objects alone in small off-axis crops (for visibility), packed side by side in the
framebuffer and read back together.

Measured on the development machine (2 cores, Mesa llvmpipe, 640x480, no MSAA, no
shadows, a small test scene, idle): about 17 ms per camera for colour + depth +
segmentation, 1.5 ms per 120x120 isolated-object crop. Shadows cost about 90 ms per colour
frame at MuJoCo's default 4096 shadow map and 4x MSAA about 14 ms, so both are off by
default (``shadows=True``, ``msaa_samples=None`` restore them). llvmpipe renders with one
thread per core (``LP_NUM_THREADS`` sets the count), so wall times grow quickly when other
processes keep the cores busy.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import importlib
import logging
import os
import sys
from dataclasses import dataclass
from typing import Sequence

from ..errors import RefguardError

logger = logging.getLogger(__name__)


class RenderError(RefguardError, RuntimeError):
    """Offscreen rendering is unavailable or failed; the message says what was tried."""


# ----------------------------------------------------------------------------------------
# Backend probing (runs before mujoco is imported)
# ----------------------------------------------------------------------------------------

_AUTO_ORDER = ("egl", "osmesa")
_DISABLED = ("disable", "disabled", "off", "false", "0")


def _probe_egl() -> str | None:
    """Return None if an EGL device display can be initialised, else the reason it cannot.

    Uses only ctypes: ``eglQueryDevicesEXT`` -> ``eglGetPlatformDisplayEXT`` ->
    ``eglInitialize`` -> ``eglTerminate``. PyOpenGL is not imported, so a failure here
    leaves the osmesa fallback open.
    """
    try:
        egl = ctypes.CDLL(ctypes.util.find_library("EGL") or "libEGL.so.1")
    except OSError as e:
        return f"libEGL not found ({e})"
    get_proc = egl.eglGetProcAddress
    get_proc.restype = ctypes.c_void_p
    get_proc.argtypes = [ctypes.c_char_p]
    q_ptr = get_proc(b"eglQueryDevicesEXT")
    d_ptr = get_proc(b"eglGetPlatformDisplayEXT")
    if not q_ptr or not d_ptr:
        return "libEGL lacks the EGL_EXT_device_enumeration / platform_device extensions"
    query_devices = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p),
                                     ctypes.POINTER(ctypes.c_int))(q_ptr)
    get_display = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p,
                                   ctypes.c_void_p)(d_ptr)
    n = ctypes.c_int(0)
    if not query_devices(0, None, ctypes.byref(n)) or n.value <= 0:
        return "no EGL devices found"
    devices = (ctypes.c_void_p * n.value)()
    query_devices(n.value, devices, ctypes.byref(n))
    egl.eglInitialize.restype = ctypes.c_uint
    egl.eglInitialize.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
    egl.eglTerminate.argtypes = [ctypes.c_void_p]
    egl_platform_device_ext = 0x313F
    for i in range(n.value):
        display = get_display(egl_platform_device_ext, devices[i], None)
        if display and egl.eglInitialize(display, None, None):
            egl.eglTerminate(display)
            return None
    return f"none of the {n.value} EGL device(s) could be initialised"


def _probe_osmesa() -> str | None:
    """Return None if libOSMesa can be loaded, else the reason it cannot."""
    name = ctypes.util.find_library("OSMesa")
    candidates = [name] if name else ["libOSMesa.so", "libOSMesa.so.8", "libOSMesa.so.6"]
    for c in candidates:
        try:
            ctypes.CDLL(c)
            return None
        except OSError:
            continue
    return "libOSMesa not found (install e.g. the libosmesa6 package)"


_PROBES = {"egl": _probe_egl, "osmesa": _probe_osmesa}


@dataclass(frozen=True)
class BackendChoice:
    """The GL backend decided for this process.

    ``name`` is the backend to use; ``forced`` is True when it came from ``MUJOCO_GL``;
    ``tried`` lists ``(backend, reason)`` for each probed backend that failed.
    """

    name: str
    forced: bool
    tried: tuple[tuple[str, str], ...] = ()


def choose_backend(environ=os.environ, *, probes=None) -> BackendChoice:
    """Decide the GL backend from ``environ`` and library probes (does not set anything).

    ``MUJOCO_GL`` set -> that value, forced. Otherwise the first of ``egl``, ``osmesa``
    whose probe succeeds; if none does, ``egl`` with the reasons recorded in ``tried``.
    """
    probes = _PROBES if probes is None else probes
    requested = environ.get("MUJOCO_GL", "").strip().lower()
    if requested:
        return BackendChoice(requested, True)
    tried: list[tuple[str, str]] = []
    for name in _AUTO_ORDER:
        reason = probes[name]()
        if reason is None:
            return BackendChoice(name, False, tuple(tried))
        tried.append((name, reason))
    return BackendChoice(_AUTO_ORDER[0], False, tuple(tried))


if "mujoco" in sys.modules or os.environ.get("MUJOCO_GL"):
    # Too late to influence mujoco's own choice, or the user decided: respect it.
    _CHOICE = BackendChoice(os.environ.get("MUJOCO_GL", "").strip().lower() or "egl",
                            bool(os.environ.get("MUJOCO_GL")))
else:
    _CHOICE = choose_backend()
    os.environ.setdefault("MUJOCO_GL", _CHOICE.name)
    if _CHOICE.tried:
        logger.info("GL backend probe: %s; using %s",
                    "; ".join(f"{n}: {r}" for n, r in _CHOICE.tried), _CHOICE.name)

_IMPORT_FAILURE: str | None = None
try:
    import mujoco  # noqa: E402  (must follow the MUJOCO_GL decision above)
except Exception as _e:  # noqa: BLE001 - MUJOCO_GL names a backend mujoco cannot load
    # mujoco loads its GL backend while importing; keep physics usable and report the
    # rendering failure when a renderer is made (gl_backend raises RenderError).
    _IMPORT_FAILURE = f"{type(_e).__name__}: {_e}"
    _saved_gl = os.environ.get("MUJOCO_GL")
    os.environ["MUJOCO_GL"] = "disable"
    try:
        import mujoco  # noqa: E402
    finally:
        if _saved_gl is None:
            os.environ.pop("MUJOCO_GL", None)
        else:
            os.environ["MUJOCO_GL"] = _saved_gl
import numpy as np  # noqa: E402

# ----------------------------------------------------------------------------------------
# The shared GL context
# ----------------------------------------------------------------------------------------

_GL_MODULES = {"egl": "mujoco.egl", "osmesa": "mujoco.osmesa", "glfw": "mujoco.glfw",
               "glx": "mujoco.glfw", "": "mujoco.glfw", "1": "mujoco.glfw", "on": "mujoco.glfw",
               "true": "mujoco.glfw", "enable": "mujoco.glfw", "enabled": "mujoco.glfw"}
_GL_MAX = (4096, 4096)
_gl_context = None
_gl_backend: str | None = None


def _create_context(name: str):
    module = importlib.import_module(_GL_MODULES[name])
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # glfw reports a missing display as warnings
        ctx = module.GLContext(*_GL_MAX)
        if hasattr(ctx, "_context") and not ctx._context:
            raise RuntimeError("no GL context was created (no display for a windowed backend?)")
        ctx.make_current()
    return ctx


def gl_backend() -> str:
    """Create (once) and make current the process-wide GL context; return its backend name.

    Raises :class:`RenderError` naming each backend tried and why it failed.
    """
    global _gl_context, _gl_backend
    if _gl_context is not None:
        _gl_context.make_current()
        return _gl_backend
    name = _CHOICE.name
    tried = list(_CHOICE.tried)
    if name in _DISABLED:
        raise RenderError(f"offscreen rendering is disabled (MUJOCO_GL={name}); "
                          "set MUJOCO_GL=egl or osmesa, or unset it to auto-select")
    if name not in _GL_MODULES:
        raise RenderError(f"MUJOCO_GL={name!r} is not a backend refguard can use; "
                          "use egl (default) or osmesa, or unset MUJOCO_GL to auto-select")
    probe_note = ""
    if _CHOICE.forced and name in _PROBES:
        reason = _PROBES[name]()
        probe_note = f"{reason}; " if reason else ""
    if _IMPORT_FAILURE is not None:
        tried.append((name, f"{probe_note}importing mujoco with this backend failed ({_IMPORT_FAILURE})"))
        detail = "; ".join(f"{n}: {r}" for n, r in tried)
        raise RenderError(
            f"cannot create an offscreen OpenGL context (MUJOCO_GL={name} was requested). "
            f"Tried {detail}. Headless rendering needs EGL (libEGL with a Mesa or GPU "
            "driver) or OSMesa (libOSMesa); unset MUJOCO_GL to auto-select.")
    try:
        _gl_context = _create_context(name)
    except Exception as e:  # noqa: BLE001 - any backend failure becomes a RenderError
        tried.append((name, f"{probe_note}{type(e).__name__}: {e}".strip()))
        how = (f"MUJOCO_GL={name} was requested" if _CHOICE.forced
               else "MUJOCO_GL was unset, so egl then osmesa were tried")
        detail = "; ".join(f"{n}: {r}" for n, r in tried)
        raise RenderError(
            f"cannot create an offscreen OpenGL context ({how}). Tried {detail}. "
            "Headless rendering needs EGL (libEGL with a Mesa or GPU driver) or OSMesa "
            "(libOSMesa); set MUJOCO_GL before Python imports mujoco.") from None
    _gl_backend = name
    os.environ.setdefault("MUJOCO_GL", name)  # for subprocesses and mujoco.Renderer users
    logger.info("offscreen rendering with MUJOCO_GL=%s", name)
    return name


# ----------------------------------------------------------------------------------------
# Renderer
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class RenderedView:
    """One camera's images. ``rgb`` (H, W, 3) uint8; ``depth`` (H, W) float32 metres of
    z-depth along the optical axis, 0 where no surface; ``geom_ids`` (H, W) int32, the
    MuJoCo geom id seen at each pixel or -1."""

    camera: str
    rgb: np.ndarray | None
    depth: np.ndarray | None
    geom_ids: np.ndarray | None


_GEOM_FIELDS = ("type", "dataid", "objtype", "objid", "category", "matid", "texcoord", "segid",
                "transparent", "emission", "specular", "shininess", "reflectance", "camdist",
                "modelrbound", "texid", "texuniform", "castshadow")
_GEOM_ARRAYS = ("size", "pos", "mat", "rgba", "texrepeat")


def _copy_geom(dst, src) -> None:
    for f in _GEOM_FIELDS:
        setattr(dst, f, getattr(src, f))
    for f in _GEOM_ARRAYS:
        getattr(dst, f)[...] = getattr(src, f)


class CameraRenderer:
    """Offscreen renderer for one MuJoCo model at one image size.

    ``shadows`` / ``reflections`` switch those colour-pass effects (off by default: they
    cost far more than they help perception on a software rasteriser). ``msaa_samples``
    overrides the model's ``visual/quality/offsamples`` for this renderer's framebuffer
    (0 = no anti-aliasing; None = keep the model's value). The model's offscreen buffer is
    enlarged for this renderer if it is smaller than the requested size; the model is left
    as it was.
    """

    def __init__(self, model: mujoco.MjModel, *, width: int = 640, height: int = 480,
                 shadows: bool = False, reflections: bool = False,
                 msaa_samples: int | None = 0, max_geom: int = 2000):
        self._con = None
        if width <= 0 or height <= 0:
            raise RenderError(f"image size must be positive, got {width}x{height}")
        gl_backend()
        self.model = model
        self.width, self.height = int(width), int(height)
        self.shadows, self.reflections = shadows, reflections
        vis = model.vis
        saved = (vis.global_.offwidth, vis.global_.offheight, vis.quality.offsamples)
        try:
            vis.global_.offwidth = max(saved[0], self.width)
            vis.global_.offheight = max(saved[1], self.height)
            if msaa_samples is not None:
                vis.quality.offsamples = int(msaa_samples)
            self._con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_100.value)
        except Exception as e:  # noqa: BLE001
            raise RenderError(f"cannot create the MuJoCo render context: {e}") from None
        finally:
            vis.global_.offwidth, vis.global_.offheight, vis.quality.offsamples = saved
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN.value, self._con)
        self._con.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scn = mujoco.MjvScene(model, maxgeom=max_geom)
        self._iso = mujoco.MjvScene(model, maxgeom=256)
        self._opt = mujoco.MjvOption()
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._rect = mujoco.MjrRect(0, 0, self.width, self.height)
        self._rgb = np.empty((self.height, self.width, 3), np.uint8)
        self._depth = np.empty((self.height, self.width), np.float32)
        self._seg = np.empty((self.height, self.width, 3), np.uint8)

    # -- helpers -----------------------------------------------------------------------
    def camera_id(self, name: str) -> int:
        cid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, name)
        if cid < 0:
            names = [self.model.camera(i).name for i in range(self.model.ncam)]
            raise RenderError(f"camera {name!r} is not in the model (cameras: {', '.join(names) or 'none'})")
        return cid

    def _update(self, data: mujoco.MjData, camera: str) -> None:
        if self._con is None:
            raise RenderError("renderer was closed")
        _make_current()
        self._cam.fixedcamid = self.camera_id(camera)
        mujoco.mjv_updateScene(self.model, data, self._opt, None, self._cam,
                               mujoco.mjtCatBit.mjCAT_ALL.value, self._scn)

    def _linear_depth(self, raw: np.ndarray) -> np.ndarray:
        """OpenGL reversed-z depth buffer (ZEROFAR) -> metric z-depth; no surface -> 0.

        With near n and far f (``znear * extent``, ``zfar * extent``) and buffer value b,
        ``z = d / (b + c)`` where ``c = -0.5 * (-(f + n)/(f - n)) - 0.5`` and
        ``d = -0.5 * (-2 f n / (f - n))`` (the inverse of the projection MuJoCo uses).
        """
        extent = self.model.stat.extent
        near = np.float32(self.model.vis.map.znear * extent)
        far = np.float32(self.model.vis.map.zfar * extent)
        c = np.float32(-0.5) * (-(far + near) / (far - near)) - np.float32(0.5)
        d = np.float32(-0.5) * (-(np.float32(2) * far * near) / (far - near))
        with np.errstate(divide="ignore"):
            z = d / (raw + c)  # float32 is ample: b + c stays far from 0 for z < far
        z[raw <= 0.0] = 0.0  # cleared to the far plane: no surface
        return z

    def _segment_render(self, scn: mujoco.MjvScene, rect: mujoco.MjrRect) -> None:
        flags = scn.flags
        flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
        flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
        try:
            mujoco.mjr_render(rect, scn, self._con)
        finally:
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0

    def _count_batch(self, batch, counts: np.ndarray) -> None:
        """Read back the packed crops and count each one's covered pixels / scale^2."""
        if not batch:
            return
        used_h = max(y + h for _, _, y, _, h, _ in batch)
        buf = np.empty((used_h, self.width, 3), np.uint8)
        mujoco.mjr_readPixels(buf, None, mujoco.MjrRect(0, 0, self.width, used_h), self._con)
        red = buf[..., 0]  # rows bottom-up, as GL stores them; ids 1..254 live in red
        for k, x, y, w, h, scale in batch:
            counts[k] = np.count_nonzero(red[y:y + h, x:x + w]) / (scale * scale)

    def _segment_pass(self, scn: mujoco.MjvScene, rect: mujoco.MjrRect, out: np.ndarray) -> None:
        flags = scn.flags
        flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 1
        flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 1
        try:
            mujoco.mjr_render(rect, scn, self._con)
            mujoco.mjr_readPixels(out, None, rect, self._con)
        finally:
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = 0
            flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = 0

    # -- rendering ---------------------------------------------------------------------
    def render(self, data: mujoco.MjData, camera: str, *, rgb: bool = True, depth: bool = True,
               segmentation: bool = True) -> RenderedView:
        """Render ``camera`` for the state in ``data`` (call ``mj_forward`` first)."""
        self._update(data, camera)
        out_rgb = out_depth = out_ids = None
        if rgb or depth:
            self._scn.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(self.shadows)
            self._scn.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = int(self.reflections)
            mujoco.mjr_render(self._rect, self._scn, self._con)
            mujoco.mjr_readPixels(self._rgb if rgb else None, self._depth if depth else None,
                                  self._rect, self._con)
            if rgb:
                out_rgb = self._rgb[::-1].copy()
            if depth:
                out_depth = self._linear_depth(self._depth[::-1])
        if segmentation:
            self._segment_pass(self._scn, self._rect, self._seg)
            out_ids = self._decode_segmentation(self._scn, self._seg[::-1])
        return RenderedView(camera, out_rgb, out_depth, out_ids)

    def _decode_segmentation(self, scn: mujoco.MjvScene, img: np.ndarray) -> np.ndarray:
        """ID colours -> geom ids. Colour value k > 0 is scene geom ``k - 1``."""
        if scn.ngeom < 255:  # ids fit the red channel
            code = img[..., 0]
        else:
            code = (img[..., 0].astype(np.int32) | (img[..., 1].astype(np.int32) << 8)
                    | (img[..., 2].astype(np.int32) << 16))
        lut = np.full(max(scn.ngeom + 2, 256), -1, np.int32)
        geom_type = mujoco.mjtObj.mjOBJ_GEOM
        for i in range(scn.ngeom):
            g = scn.geoms[i]
            if g.segid >= 0 and g.objtype == geom_type:
                lut[g.segid + 1] = g.objid
        if code.dtype != np.uint8:
            code = np.clip(code, 0, len(lut) - 1)
        return lut[code]

    def isolated_pixel_counts(self, data: mujoco.MjData, camera: str,
                              geom_sets: Sequence[Sequence[int]],
                              regions: Sequence[tuple[int, int, int, int] | None], *,
                              max_side: int = 160) -> np.ndarray:
        """Pixels each geom set would cover in ``camera`` if nothing else were in the scene.

        ``regions[k]`` is the pixel box ``(u0, v0, u1, v1)`` (half-open, full-image pixel
        coordinates, may extend beyond the image) that contains the set's whole
        projection, or None to skip it (count 0). Only that box is rendered, through an
        off-axis frustum, at scale ``s = min(1, max_side / longest side)``; the returned
        count is ``(pixels covered) / s**2``, so it includes the part of the object that
        falls outside the image. Used for visibility = visible / unoccluded pixels.
        """
        self._update(data, camera)
        main = self._scn
        by_geom: dict[int, int] = {}
        for i in range(main.ngeom):
            g = main.geoms[i]
            if g.objtype == mujoco.mjtObj.mjOBJ_GEOM:
                by_geom[g.objid] = i
        fx, fy, cx, cy = self.intrinsics(camera)
        counts = np.zeros(len(geom_sets))
        iso = self._iso
        # Crops are packed on shelves into the offscreen buffer and read back together, so a
        # batch of objects costs one pixel read (the GPU sync) instead of one each.
        batch: list[tuple[int, int, int, int, int, float]] = []  # (k, x, y, w, h, scale)
        x = y = shelf = 0
        for k, (gset, region) in enumerate(zip(geom_sets, regions)):
            if region is None:
                continue
            u0, v0, u1, v1 = region
            if u1 <= u0 or v1 <= v0:
                continue
            slots = [by_geom[g] for g in gset if g in by_geom]
            if not slots:
                continue
            scale = min(1.0, max_side / max(u1 - u0, v1 - v0))
            w = min(self.width, max(1, int(round((u1 - u0) * scale))))
            h = min(self.height, max(1, int(round((v1 - v0) * scale))))
            if x + w > self.width:  # next shelf
                x, y, shelf = 0, y + shelf, 0
            if y + h > self.height:  # buffer full: read this batch back
                self._count_batch(batch, counts)
                batch, x, y, shelf = [], 0, 0, 0
            n = min(len(slots), iso.maxgeom, 254)
            for j, sl in enumerate(slots[:n]):
                _copy_geom(iso.geoms[j], main.geoms[sl])
                iso.geoms[j].segid = j
            iso.ngeom = n
            for c in range(2):
                src, dst = main.camera[c], iso.camera[c]
                dst.pos[:] = src.pos
                dst.forward[:] = src.forward
                dst.up[:] = src.up
                near = src.frustum_near
                dst.frustum_near, dst.frustum_far = near, src.frustum_far
                dst.orthographic = src.orthographic
                left, right = (u0 - cx) / fx * near, (u1 - cx) / fx * near
                dst.frustum_top = -(v0 - cy) / fy * near
                dst.frustum_bottom = -(v1 - cy) / fy * near
                dst.frustum_center = 0.5 * (left + right)
                dst.frustum_width = 0.5 * (right - left)
            iso.enabletransform = 0
            self._segment_render(iso, mujoco.MjrRect(x, y, w, h))
            batch.append((k, x, y, w, h, scale))
            x += w
            shelf = max(shelf, h)
        self._count_batch(batch, counts)
        return counts

    def intrinsics(self, camera: str) -> tuple[float, float, float, float]:
        """(fx, fy, cx, cy) of ``camera`` at this renderer's size, from its ``fovy``."""
        from .camera import intrinsics_for
        i = intrinsics_for(self.model, camera, self.width, self.height)
        return i.fx, i.fy, i.cx, i.cy

    @property
    def closed(self) -> bool:
        return self._con is None

    def close(self) -> None:
        """Free the render context (the renderer cannot be used afterwards)."""
        if self._con is not None:
            _make_current()
            self._con.free()
            self._con = None

    def __del__(self):  # pragma: no cover - best effort
        try:
            self.close()
        except Exception:  # noqa: BLE001
            pass


def _make_current() -> None:
    if _gl_context is not None:
        _gl_context.make_current()


def main() -> int:
    """``python -m refguard.sim.render``: report the GL backend or why there is none."""
    try:
        name = gl_backend()
    except RenderError as e:
        sys.stderr.write(f"refguard: {e}\n")
        return 1
    sys.stdout.write(f"offscreen rendering backend: {name}\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

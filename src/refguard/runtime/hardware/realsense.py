"""RGB-D frames from Intel RealSense cameras (``pip install refguard[realsense]``).

:class:`RealSenseSource` opens one device by serial number with a colour stream (RGB8)
and a depth stream (Z16) at the same resolution, aligns depth to the colour image
(``rs.align(rs.stream.color)``), and returns :class:`RGBDFrame` values: colour (H, W, 3)
uint8, depth (H, W) float32 in metres (raw units x the device's depth scale, 0 = no
data), the colour stream's intrinsics read from the device, and the world-from-camera
extrinsics from the calibration file:

- a fixed camera (``external``) has ``extrinsics``: the 4x4 world-from-camera transform
  (OpenCV optical axes, as in ``refguard.scene/v1``);
- a wrist camera has ``hand_eye``: the 4x4 TCP-from-camera transform; its extrinsics are
  ``world_from_tcp @ hand_eye``, with world_from_tcp from the arm at capture time.

Calibration file (JSON)::

    {"schema": "refguard.calibration/v1",
     "cameras": {"external": {"serial": "123456789", "extrinsics": [[...4x4...]]},
                 "wrist": {"serial": "987654321", "hand_eye": [[...4x4...]]}}}

**Not run on hardware here.** The adapter is tested against a fake ``pyrealsense2``
module that records the calls.
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ...errors import ConfigError
from ...scene import Camera, Intrinsics

CALIBRATION_SCHEMA = "refguard.calibration/v1"


@dataclass(frozen=True)
class CameraCalibration:
    """One camera's calibration: serial number and either fixed extrinsics or a
    hand-eye transform (4x4 row-major tuples)."""

    name: str
    serial: str | None
    extrinsics: tuple[tuple[float, ...], ...] | None = None
    hand_eye: tuple[tuple[float, ...], ...] | None = None


def _matrix(v: Any, where: str) -> tuple[tuple[float, ...], ...]:
    if not isinstance(v, (list, tuple)) or len(v) != 4 or not all(isinstance(r, (list, tuple)) and len(r) == 4
                                                                   for r in v):
        raise ConfigError(where, "expected a 4x4 matrix (4 rows of 4 numbers)")
    try:
        M = np.array(v, dtype=float)
    except (TypeError, ValueError):
        raise ConfigError(where, "expected numbers") from None
    if not np.all(np.isfinite(M)):
        raise ConfigError(where, "expected finite numbers")
    if not np.allclose(M[3], [0, 0, 0, 1], atol=1e-6):
        raise ConfigError(f"{where}[3]", "last row must be [0, 0, 0, 1]")
    R = M[:3, :3]
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-3) or np.linalg.det(R) < 0:
        raise ConfigError(where, "rotation part is not a proper rotation matrix")
    return tuple(tuple(float(x) for x in row) for row in M)


def parse_calibration(data: Any) -> dict[str, CameraCalibration]:
    """Validate a decoded calibration file; :class:`ConfigError` names the bad field."""
    if not isinstance(data, dict):
        raise ConfigError("calibration", "expected a JSON object")
    if data.get("schema") != CALIBRATION_SCHEMA:
        raise ConfigError("schema", f"expected \"{CALIBRATION_SCHEMA}\", got {data.get('schema')!r}")
    cams = data.get("cameras")
    if not isinstance(cams, dict) or not cams:
        raise ConfigError("cameras", "expected an object with at least one camera")
    out = {}
    for name, c in cams.items():
        where = f"cameras.{name}"
        if not isinstance(c, dict):
            raise ConfigError(where, "expected an object")
        serial = c.get("serial")
        if serial is not None and not isinstance(serial, (str, int)):
            raise ConfigError(f"{where}.serial", "expected a string")
        has_e, has_h = c.get("extrinsics") is not None, c.get("hand_eye") is not None
        if has_e == has_h:
            raise ConfigError(where, "give exactly one of 'extrinsics' (fixed camera) or 'hand_eye' (wrist camera)")
        out[name] = CameraCalibration(
            name, None if serial is None else str(serial),
            _matrix(c["extrinsics"], f"{where}.extrinsics") if has_e else None,
            _matrix(c["hand_eye"], f"{where}.hand_eye") if has_h else None)
    return out


def load_calibration(path: str | Path) -> dict[str, CameraCalibration]:
    from ...jsonio import read_json_file
    data = read_json_file(path, "calibration")
    return parse_calibration(data)


@dataclass(frozen=True, eq=False)
class RGBDFrame:
    """One aligned colour + depth capture with its calibration."""

    camera: str
    rgb: np.ndarray
    depth: np.ndarray
    intrinsics: Intrinsics
    extrinsics: np.ndarray
    timestamp_ms: float = 0.0

    def scene_camera(self) -> Camera:
        return Camera(self.camera, tuple(tuple(float(v) for v in r) for r in self.extrinsics), self.intrinsics)

    def to_segmenter_frame(self):
        """The frame as :class:`refguard.sim.segmenter.Frame` (for a Segmenter)."""
        from ...sim.segmenter import Frame
        return Frame(self.camera, self.rgb, self.depth)


class RealSenseSource:
    """Aligned RGB-D frames from one RealSense device (module docstring).

    ``world_from_tcp``: a callable giving the arm's current 4x4 world-from-TCP transform;
    required for a hand-eye (wrist) camera. ``rs``: the ``pyrealsense2`` module (tests
    pass a fake).
    """

    def __init__(self, calibration: CameraCalibration, *, width: int = 640, height: int = 480, fps: int = 30,
                 world_from_tcp: Callable[[], np.ndarray] | None = None, rs: Any = None):
        if calibration.hand_eye is not None and world_from_tcp is None:
            raise ConfigError(f"cameras.{calibration.name}.hand_eye",
                              "a wrist camera needs world_from_tcp (the arm's pose at capture time)")
        if rs is None:
            try:
                rs = importlib.import_module("pyrealsense2")
            except ImportError:
                raise ConfigError("realsense", "the RGB-D source needs pyrealsense2: "
                                  "pip install 'refguard[realsense]'") from None
        self.rs = rs
        self.calibration = calibration
        self.world_from_tcp = world_from_tcp
        self.pipeline = rs.pipeline()
        cfg = rs.config()
        if calibration.serial:
            cfg.enable_device(calibration.serial)
        cfg.enable_stream(rs.stream.color, width, height, rs.format.rgb8, fps)
        cfg.enable_stream(rs.stream.depth, width, height, rs.format.z16, fps)
        self.profile = self.pipeline.start(cfg)
        self.depth_scale = float(self.profile.get_device().first_depth_sensor().get_depth_scale())
        self.align = rs.align(rs.stream.color)

    def extrinsics(self) -> np.ndarray:
        c = self.calibration
        if c.extrinsics is not None:
            return np.array(c.extrinsics, dtype=float)
        return np.asarray(self.world_from_tcp(), dtype=float) @ np.array(c.hand_eye, dtype=float)  # type: ignore[misc]

    def read(self, *, timeout_ms: int = 5000) -> RGBDFrame:
        """Wait for a frame set, align depth to colour, convert depth to metres."""
        frames = self.pipeline.wait_for_frames(timeout_ms)
        aligned = self.align.process(frames)
        depth_f = aligned.get_depth_frame()
        color_f = aligned.get_color_frame()
        if not depth_f or not color_f:
            raise ConfigError(f"camera {self.calibration.name}", "the device returned an incomplete frame set")
        rgb = np.asanyarray(color_f.get_data()).copy()
        depth = np.asanyarray(depth_f.get_data()).astype(np.float32) * np.float32(self.depth_scale)
        i = color_f.profile.as_video_stream_profile().get_intrinsics()
        intr = Intrinsics(fx=float(i.fx), fy=float(i.fy), cx=float(i.ppx), cy=float(i.ppy),
                          width=int(i.width), height=int(i.height))
        ts = float(color_f.get_timestamp()) if hasattr(color_f, "get_timestamp") else 0.0
        return RGBDFrame(self.calibration.name, rgb, depth, intr, self.extrinsics(), ts)

    def close(self) -> None:
        self.pipeline.stop()


def world_from_tcp_pose(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    """4x4 world-from-TCP of a top-down tool (z down) at (x, y, z) m with tool yaw (rad)."""
    c, s = math.cos(yaw), math.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = np.array([[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]])
    T[:3, 3] = (x, y, z)
    return T

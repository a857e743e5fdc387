"""Scene model and I/O for ``refguard.scene/v1``.

A :class:`Scene` is an immutable snapshot of what perception reports: detected object
nodes in the world (= robot base) frame, the calibrated cameras, an optional user pose,
and the id of the held object. It is what the grounder consumes; the sim's perception and
the hardware adapters both produce it.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from .errors import SceneError
from .geometry import rect_corners
from . import limits as _limits
from .limits import JSONLimitError, loads as json_loads
from .limits import (MAX_ATTRIBUTES, MAX_CAMERAS, MAX_IMAGE_PIXELS, MAX_METRES, MAX_OBJECTS, MAX_STRING_CHARS,
                     MIN_SIZE_METRES)
from .frames import ROBOT, USER, ViewerAxes, axes_from_extrinsics, axes_from_yaw, robot_axes

SCHEMA = "refguard.scene/v1"

#: Categories that are receptacles when a scene file does not say (documented default).
DEFAULT_RECEPTACLES = frozenset({"bowl", "cup", "mug", "container", "box", "basket", "pot",
                                 "pan", "tray", "bin", "jar", "bucket", "plate", "dish", "platter"})


@lru_cache(maxsize=4096)
def default_receptacle(category: str) -> bool:
    """Whether a category is a receptacle when a scene file does not say: the category or
    its head noun (its last word: an open-vocabulary label "fruit bowl", "storage-box" is
    a bowl, a box), or the lexicon category either names ("saucer" is a plate), is in
    :data:`DEFAULT_RECEPTACLES`, or the lexicon's kind of the label (or of its head noun) is
    ``container`` (a tin, a vase, a drawer, a sink, a ramekin)."""
    c = category.strip().lower()
    if c in DEFAULT_RECEPTACLES:
        return True
    words = c.replace("-", " ").replace("_", " ").split()
    if len(words) > 1 and words[-1] in DEFAULT_RECEPTACLES:
        return True
    from .language.lexicon import load_lexicon  # data only; the lexicon imports no grounder
    lex = load_lexicon()
    for name in dict.fromkeys((" ".join(words), words[-1] if words else "")):
        if name and lex.canonical_category(name) in DEFAULT_RECEPTACLES:
            return True
    return bool(words) and lex.is_container(" ".join(words))


@lru_cache(maxsize=256)
def _camera_axes(name: str, extrinsics: tuple[tuple[float, ...], ...]) -> ViewerAxes:
    return axes_from_extrinsics(name, np.array(extrinsics, dtype=float))


@dataclass(frozen=True)
class Intrinsics:
    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    def as_matrix(self) -> np.ndarray:
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class Camera:
    name: str
    extrinsics: tuple[tuple[float, ...], ...]  # 4x4 world-from-camera, row-major
    intrinsics: Intrinsics | None = None

    @property
    def world_from_camera(self) -> np.ndarray:
        return np.array(self.extrinsics, dtype=float)

    def axes(self) -> ViewerAxes:
        return _camera_axes(self.name, self.extrinsics)


@dataclass(frozen=True)
class UserPose:
    position: tuple[float, float, float]
    yaw: float

    def axes(self) -> ViewerAxes:
        return axes_from_yaw(USER, self.position, self.yaw)


@dataclass(frozen=True)
class ObjectNode:
    """One detected object instance.

    ``position`` is the centre of the object's box, ``size`` the full extents along the
    object's own axes (rotated by ``yaw`` about z). ``attributes`` is a sorted tuple of
    (key, value) pairs; an absent key is unknown. ``memory`` marks a node kept from an
    earlier observation (occluded now): its pose may be stale.
    """

    id: str
    category: str
    position: tuple[float, float, float]
    size: tuple[float, float, float]
    yaw: float = 0.0
    attributes: tuple[tuple[str, str], ...] = ()
    confidence: float = 1.0
    visibility: float = 1.0
    graspable: bool = True
    receptacle: bool = False
    memory: bool = False
    #: Optional part fields: the id of the parent object and the part's name on it
    #: ("top drawer", "back compartment", "front burner").
    part_of: str | None = None
    part: str | None = None

    def attr(self, key: str) -> str | None:
        for k, v in self.attributes:
            if k == key:
                return v
        return None

    @property
    def attribute_dict(self) -> dict[str, str]:
        return dict(self.attributes)

    @property
    def bottom(self) -> float:
        return self.position[2] - self.size[2] / 2

    @property
    def top(self) -> float:
        return self.position[2] + self.size[2] / 2

    def footprint(self) -> np.ndarray:
        """The 4 corners (x, y) of the object's box footprint, counter-clockwise
        (:func:`refguard.geometry.rect_corners`)."""
        return rect_corners(self.position, (self.size[0] / 2, self.size[1] / 2), self.yaw)

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id, "category": self.category,
            "attributes": dict(self.attributes),
            "position": list(self.position), "size": list(self.size), "yaw": self.yaw,
            "confidence": self.confidence, "visibility": self.visibility,
            "graspable": self.graspable, "receptacle": self.receptacle,
            **({"part_of": self.part_of} if self.part_of is not None else {}),
            **({"part": self.part} if self.part is not None else {}),
        }


@dataclass(frozen=True)
class Scene:
    objects: tuple[ObjectNode, ...]
    cameras: tuple[Camera, ...] = ()
    user: UserPose | None = None
    held: str | None = None
    extra: Mapping[str, Any] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self):
        first: dict[str, int] = {}
        for i, o in enumerate(self.objects):  # linear: one dict look-up per object
            j = first.setdefault(o.id, i)
            if j != i:
                raise SceneError("objects", f"duplicate object id {_show(o.id)}: objects[{j}] and objects[{i}]")
        if self.held is not None and self.held not in first:
            raise SceneError("held", f"{_show(self.held)} is not the id of any object")
        known = first
        for i, o in enumerate(self.objects):
            if o.part_of is not None:
                if o.part_of not in known:
                    raise SceneError(f"objects[{i}].part_of", f"{_show(o.part_of)} is not the id of any object")
                if o.part_of == o.id:
                    raise SceneError(f"objects[{i}].part_of", "an object cannot be a part of itself")

    # -- look-ups --------------------------------------------------------------------
    def get(self, object_id: str) -> ObjectNode:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def camera(self, name: str) -> Camera:
        for c in self.cameras:
            if c.name == name:
                return c
        raise KeyError(name)

    @property
    def camera_names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.cameras)

    def frames(self) -> tuple[str, ...]:
        """Frames this scene offers: ``robot`` always, one per camera, ``user`` if posed."""
        out = [ROBOT, *self.camera_names]
        if self.user is not None:
            out.append(USER)
        return tuple(out)

    def human_view_frame(self) -> str | None:
        """Frame a human-view cue ("my left") reads in: the user frame when a user pose is
        known, else the camera named ``external``, else the first camera, else None."""
        if self.user is not None:
            return USER
        return self.default_camera_frame()

    def default_camera_frame(self) -> str | None:
        """Frame of a camera cue: the camera named ``external``, else the first camera."""
        names = self.camera_names
        if "external" in names:
            return "external"
        return names[0] if names else None

    def axes(self, frame: str) -> ViewerAxes:
        if frame == ROBOT:
            return robot_axes()
        if frame == USER:
            if self.user is None:
                raise KeyError(frame)
            return self.user.axes()
        return self.camera(frame).axes()

    def with_held(self, held: str | None) -> "Scene":
        return replace(self, held=held)

    def without(self, object_id: str) -> "Scene":
        return replace(self, objects=tuple(o for o in self.objects if o.id != object_id),
                       held=None if self.held == object_id else self.held)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"schema": SCHEMA, "cameras": {}, "objects": [o.to_json() for o in self.objects],
                               "held": self.held}
        for c in self.cameras:
            cam: dict[str, Any] = {"extrinsics": [list(r) for r in c.extrinsics]}
            if c.intrinsics is not None:
                i = c.intrinsics
                cam["intrinsics"] = {"fx": i.fx, "fy": i.fy, "cx": i.cx, "cy": i.cy,
                                     "width": i.width, "height": i.height}
            out["cameras"][c.name] = cam
        if self.user is not None:
            out["user"] = {"position": list(self.user.position), "yaw": self.user.yaw}
        return out


# ----------------------------------------------------------------------------------------
# Parsing and validation
# ----------------------------------------------------------------------------------------

def _is_number(v: Any) -> bool:
    if not isinstance(v, (int, float)) or isinstance(v, bool):
        return False
    try:
        return math.isfinite(float(v))
    except OverflowError:  # an int too large for a float
        return False


def _number(v: Any, field_: str, *, lo: float | None = None, hi: float | None = None,
            positive: bool = False, minimum: float | None = None) -> float:
    if not _is_number(v):
        raise SceneError(field_, f"expected a finite number, got {_show(v)}")
    v = float(v)
    if positive and v <= 0:
        raise SceneError(field_, f"must be > 0, got {v:g}")
    if minimum is not None and v < minimum:
        raise SceneError(field_, f"must be >= {minimum:g} (MIN_SIZE_METRES), got {v:g}")
    if lo is not None and v < lo:
        raise SceneError(field_, f"must be >= {lo:g}, got {v:g}")
    if hi is not None and v > hi:
        raise SceneError(field_, f"must be <= {hi:g}, got {v:g}")
    return v


# MAX_METRES (largest coordinate or size, m) and the other input limits live in
# refguard.limits; MAX_METRES stays importable from here.


def _vector(v: Any, n: int, field_: str, *, positive: bool = False, bound: float | None = None,
            minimum: float | None = None) -> tuple[float, ...]:
    if not isinstance(v, (list, tuple)) or len(v) != n:
        raise SceneError(field_, f"expected a list of {n} numbers, got {_show(v)}")
    # fast path (the common case: plain floats well inside the bounds); anything else goes
    # through the per-number checks below, which name the offending entry
    if all(type(x) is float for x in v):
        lo_ = -bound if bound is not None and not positive else -math.inf
        hi_ = bound if bound is not None else math.inf
        mn = minimum if minimum is not None else -math.inf
        if all(math.isfinite(x) and lo_ <= x <= hi_ and x >= mn and (x > 0.0 or not positive) for x in v):
            return tuple(v)
    lo = None if bound is None else -bound
    return tuple(_number(x, f"{field_}[{i}]", positive=positive, lo=None if positive else lo, hi=bound,
                         minimum=minimum)
                 for i, x in enumerate(v))


def _xyz(v: tuple[float, ...]) -> tuple[float, float, float]:
    """A validated 3-vector as the 3-tuple type the nodes declare."""
    return (v[0], v[1], v[2])


def _show(v: Any) -> str:
    """A short, printable rendering of a value for an error message (JSON with non-ASCII
    and control characters escaped, at most 40 characters)."""
    if isinstance(v, str) and len(v) > 200:
        v = v[:200]
    try:
        s = json.dumps(v) if not isinstance(v, float) else repr(v)
    except (RecursionError, ValueError, TypeError):
        s = type(v).__name__
    if isinstance(v, int) and not isinstance(v, bool) and len(s) > 40:
        return "an integer too large for a float"
    return s if len(s) <= 40 else s[:37] + "..."


def _field_name(key: Any) -> str:
    """A dict key as it appears in an error's field: printable, at most 40 characters."""
    k = str(key)
    if k and k.isprintable() and len(k) <= 40:
        return k
    return _show(k)


def _bool(v: Any, field_: str) -> bool:
    if not isinstance(v, bool):
        raise SceneError(field_, f"expected true or false, got {_show(v)}")
    return v


def _string(v: Any, field_: str) -> str:
    if not isinstance(v, str) or not v.strip():
        raise SceneError(field_, f"expected a non-empty string, got {_show(v)}")
    if len(v) > MAX_STRING_CHARS:
        raise SceneError(field_, f"{len(v):,} characters, more than the limit of {MAX_STRING_CHARS} "
                                 f"(MAX_STRING_CHARS)")
    return v


def parse_object(d: Any, where: str) -> ObjectNode:
    if not isinstance(d, dict):
        raise SceneError(where, f"expected an object, got {_show(d)}")
    for key in ("id", "category", "position", "size"):
        if key not in d:
            raise SceneError(f"{where}.{key}", "is required")
    oid = _string(d["id"], f"{where}.id")
    cat = _string(d["category"], f"{where}.category").strip().lower()
    attrs_raw = d.get("attributes", {})
    if attrs_raw is None:
        attrs_raw = {}
    if not isinstance(attrs_raw, dict):
        raise SceneError(f"{where}.attributes", f"expected an object, got {_show(attrs_raw)}")
    if len(attrs_raw) > MAX_ATTRIBUTES:
        raise SceneError(f"{where}.attributes", f"{len(attrs_raw)} attributes, more than the limit of "
                                                f"{MAX_ATTRIBUTES} (MAX_ATTRIBUTES)")
    attrs = []
    for k, v in attrs_raw.items():
        key_field = f"{where}.attributes.{_field_name(k)}"
        if v is None or (isinstance(v, str) and not v.strip()):
            continue  # unknown (null or an empty string)
        _string(k, f"{where}.attributes (a key)")
        if isinstance(v, bool) or not isinstance(v, (str, int, float)) or \
                (not isinstance(v, str) and not _is_number(v)):
            raise SceneError(key_field, f"expected a string (or a finite number), got {_show(v)}")
        if isinstance(v, str):
            _string(v, key_field)
        attrs.append((str(k).lower(), str(v).strip().lower()))
    position = _vector(d["position"], 3, f"{where}.position", bound=MAX_METRES)
    size = _vector(d["size"], 3, f"{where}.size", positive=True, bound=MAX_METRES, minimum=MIN_SIZE_METRES)
    yaw = _number(d.get("yaw", 0.0), f"{where}.yaw")
    conf = _number(d.get("confidence", 1.0), f"{where}.confidence", lo=0.0, hi=1.0)
    vis = _number(d.get("visibility", 1.0), f"{where}.visibility", lo=0.0, hi=1.0)
    graspable = _bool(d.get("graspable", True), f"{where}.graspable")
    receptacle = _bool(d.get("receptacle", default_receptacle(cat)), f"{where}.receptacle")
    part_of = d.get("part_of")
    if part_of is not None:
        part_of = _string(part_of, f"{where}.part_of")
    part = d.get("part")
    if part is not None:
        part = " ".join(_string(part, f"{where}.part").lower().split())
    return ObjectNode(id=oid, category=cat, position=_xyz(position), size=_xyz(size), yaw=yaw,
                      attributes=tuple(sorted(attrs)), confidence=conf, visibility=vis,
                      graspable=graspable, receptacle=receptacle, part_of=part_of, part=part)


def _parse_camera(name: str, d: Any) -> Camera:
    where = f"cameras.{_field_name(name)}"
    if not isinstance(d, dict):
        raise SceneError(where, f"expected an object, got {_show(d)}")
    if "extrinsics" not in d:
        raise SceneError(f"{where}.extrinsics", "is required")
    E = d["extrinsics"]
    if not isinstance(E, (list, tuple)) or len(E) != 4:
        raise SceneError(f"{where}.extrinsics", "expected a 4x4 matrix (4 rows of 4 numbers)")
    rows = tuple(_vector(r, 4, f"{where}.extrinsics[{i}]", bound=MAX_METRES) for i, r in enumerate(E))
    M = np.array(rows)
    if not np.allclose(M[3], [0, 0, 0, 1], atol=1e-6):
        raise SceneError(f"{where}.extrinsics[3]", "last row must be [0, 0, 0, 1]")
    R = M[:3, :3]
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-3) or np.linalg.det(R) < 0:
        raise SceneError(f"{where}.extrinsics", "rotation part is not a proper rotation matrix")
    intr = None
    if d.get("intrinsics") is not None:
        di = d["intrinsics"]
        if not isinstance(di, dict):
            raise SceneError(f"{where}.intrinsics", f"expected an object, got {_show(di)}")
        vals = {}
        for k in ("fx", "fy", "cx", "cy", "width", "height"):
            if k not in di:
                raise SceneError(f"{where}.intrinsics.{k}", "is required")
            vals[k] = _number(di[k], f"{where}.intrinsics.{k}", positive=k in ("fx", "fy", "width", "height"),
                              lo=-MAX_IMAGE_PIXELS * 1000.0, hi=MAX_IMAGE_PIXELS * 1000.0)
        for k in ("width", "height"):  # whole pixels
            if vals[k] != int(vals[k]) or vals[k] > MAX_IMAGE_PIXELS:
                raise SceneError(f"{where}.intrinsics.{k}", f"expected a whole number of pixels from 1 to "
                                                            f"{MAX_IMAGE_PIXELS} (MAX_IMAGE_PIXELS), got {vals[k]:g}")
        intr = Intrinsics(vals["fx"], vals["fy"], vals["cx"], vals["cy"],
                          int(vals["width"]), int(vals["height"]))
    return Camera(name=name, extrinsics=rows, intrinsics=intr)


def parse_scene(data: Any) -> Scene:
    """Validate a decoded ``refguard.scene/v1`` JSON value and build a :class:`Scene`.

    Raises :class:`SceneError` naming the offending field. Extra keys are ignored.
    """
    if not isinstance(data, dict):
        raise SceneError("scene", f"expected a JSON object, got {_show(data)}")
    schema = data.get("schema")
    if schema != SCHEMA:
        raise SceneError("schema", f"expected \"{SCHEMA}\", got {_show(schema)}")
    cams_raw = data.get("cameras", {})
    if cams_raw is None:
        cams_raw = {}
    if not isinstance(cams_raw, dict):
        raise SceneError("cameras", f"expected an object keyed by camera name, got {_show(cams_raw)}")
    if len(cams_raw) > MAX_CAMERAS:
        raise SceneError("cameras", f"{len(cams_raw)} cameras, more than the limit of {MAX_CAMERAS} (MAX_CAMERAS)")
    cameras = []
    for name, c in cams_raw.items():
        _string(name, f"cameras.{_field_name(name)}")
        if name in (ROBOT, USER):
            raise SceneError(f"cameras.{name}", f"'{name}' is a reserved frame name")
        cameras.append(_parse_camera(name, c))
    user = None
    if data.get("user") is not None:
        u = data["user"]
        if not isinstance(u, dict):
            raise SceneError("user", f"expected an object, got {_show(u)}")
        if "position" not in u:
            raise SceneError("user.position", "is required")
        if "yaw" not in u:
            raise SceneError("user.yaw", "is required")
        user = UserPose(_xyz(_vector(u["position"], 3, "user.position", bound=MAX_METRES)),
                        _number(u["yaw"], "user.yaw"))
    if "objects" not in data:
        raise SceneError("objects", "is required")
    objs_raw = data["objects"]
    if not isinstance(objs_raw, list):
        raise SceneError("objects", f"expected a list, got {_show(objs_raw)}")
    if len(objs_raw) > MAX_OBJECTS:
        raise SceneError("objects", f"{len(objs_raw):,} objects, more than the limit of {MAX_OBJECTS:,} "
                                    f"(MAX_OBJECTS)")
    objects = tuple(parse_object(o, f"objects[{i}]") for i, o in enumerate(objs_raw))
    held = data.get("held")
    if held is not None and not isinstance(held, str):
        raise SceneError("held", f"expected an object id or null, got {_show(held)}")
    if held is not None:
        _string(held, "held")
    extra = {k: v for k, v in data.items() if k not in ("schema", "cameras", "user", "objects", "held")}
    return Scene(objects=objects, cameras=tuple(cameras), user=user, held=held, extra=extra)


def load_scene(path: str | Path) -> Scene:
    """Read and validate a scene file. Raises :class:`SceneError` on any problem."""
    p = Path(path)
    try:
        with p.open("rb") as fh:  # bounded read: a huge file (or /dev/zero) stops at the limit
            raw = fh.read(_limits.MAX_FILE_BYTES + 1)
        if len(raw) > _limits.MAX_FILE_BYTES:
            raise SceneError("scene", f"{p} has more than {_limits.MAX_FILE_BYTES:,} bytes (MAX_FILE_BYTES)")
        text = raw.decode("utf-8")
    except FileNotFoundError:
        raise SceneError("scene", f"file not found: {p}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise SceneError("scene", f"cannot read {p}: {e}") from None
    try:
        data = json_loads(text)
    except JSONLimitError as e:  # invalid JSON, too deep, a huge integer, NaN / Infinity
        raise SceneError("scene", f"{p}: {e}") from None
    return parse_scene(data)

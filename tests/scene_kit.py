"""Small helpers to write scenes and queries by hand in tests."""

from __future__ import annotations

from refguard.frames import look_at
from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery
from refguard.scene import Scene, parse_scene

#: external camera across the table facing the robot: camera-left = robot-right
EXTERNAL = look_at((1.25, 0.0, 0.65), (0.48, 0.0, 0.0)).tolist()
INTR = {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0, "width": 640, "height": 480}

SIZES = {
    "bell pepper": (0.08, 0.08, 0.09), "pepper": (0.08, 0.08, 0.09), "banana": (0.19, 0.05, 0.04),
    "lemon": (0.07, 0.05, 0.05), "cup": (0.08, 0.08, 0.10), "mug": (0.09, 0.08, 0.10), "can": (0.066, 0.066, 0.12),
    "bowl": (0.15, 0.15, 0.07), "plate": (0.22, 0.22, 0.02), "eggplant": (0.2, 0.07, 0.07),
    "apple": (0.08, 0.08, 0.08), "carrot": (0.18, 0.03, 0.03), "container": (0.16, 0.12, 0.08),
}


def obj(oid: str, category: str, x: float, y: float, *, z: float | None = None, size=None, **kw) -> dict:
    s = size or SIZES.get(category, (0.07, 0.07, 0.07))
    d = {"id": oid, "category": category, "position": [x, y, s[2] / 2 if z is None else z], "size": list(s)}
    d.update(kw)
    return d


def scene(*objects: dict, user=None, held=None, cameras=True) -> Scene:
    data = {"schema": "refguard.scene/v1",
            "cameras": {"external": {"extrinsics": EXTERNAL, "intrinsics": INTR}} if cameras else {},
            "objects": list(objects), "held": held}
    if user is not None:
        data["user"] = user
    return parse_scene(data)


def phrase(text: str) -> ObjectPhrase:
    """'red pepper' -> ObjectPhrase('pepper', color=red); 'it' -> held ref."""
    if text in ("it", "held"):
        return ObjectPhrase(ref="held")
    words = text.split()
    colours = {"red", "green", "yellow", "black", "white", "blue", "orange", "purple"}
    attrs = tuple(("color", w) for w in words if w in colours)
    cat = " ".join(w for w in words if w not in colours)
    return ObjectPhrase(cat, attrs)


def pick(target: str, *anchors: tuple, anchor_free=(), cue="unspecified") -> PrimitiveQuery:
    return PrimitiveQuery("pick", phrase(target), tuple(_anchor(a) for a in anchors), tuple(anchor_free), cue,
                          ("graspable",))


def place(target: str, *anchors: tuple, cue="unspecified") -> PrimitiveQuery:
    rel0 = anchors[0][1]
    cons = {"in": ("containment",), "on": ("support",)}.get(rel0, ("placeable",))
    return PrimitiveQuery("place", phrase(target), tuple(_anchor(a) for a in anchors), (), cue, cons)


def _anchor(a: tuple) -> AnchorPhrase:
    text, relation, *rest = a
    return AnchorPhrase(phrase(text), relation, rest[0] if rest else "target")

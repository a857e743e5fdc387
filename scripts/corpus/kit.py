"""Authoring kit for the language corpus (src/refguard/data/corpus/*.jsonl).

Every item is written by hand in the ``items_*.py`` files next to this one: the
instruction text, its class and source, the expected program (written from the schema's
meaning in ``refguard/language/query.py``, never copied from a parser run), and for the
scene-labelled items a compact scene and the expected outcome per primitive. This kit only
spells the JSON out: phrase / anchor / primitive builders, span offsets found in the text,
default object sizes, the standard external camera (on the far side of the table, facing
the robot: its left is the robot's right).

Build: ``.venv/bin/python scripts/corpus/build.py`` (writes dev.jsonl, test.jsonl, heldout.jsonl, heldout2.jsonl,
heldout3.jsonl, heldout4.jsonl, heldout5.jsonl, heldout6.jsonl, heldout7.jsonl, heldout8.jsonl,
heldout9.jsonl and heldout10.jsonl).
"""

from __future__ import annotations

import math
from typing import Any

# ----------------------------------------------------------------------------- programs

HELD = {"ref": "held"}
DEST = {"ref": "destination"}


def O(category: str | None, c: str | None = None, s: str | None = None, m: str | None = None, *,
      ex: list | None = None, other: bool = False, part: str | None = None, of: dict | None = None,
      region: str | None = None, n: int | str | None = None, **attrs: str) -> dict[str, Any]:
    """A phrase: category as said; c = colour, s = size, m = material; ex = exclude list."""
    a = {}
    if c:
        a["color"] = c
    if s:
        a["size"] = s
    if m:
        a["material"] = m
    a.update(attrs)
    d: dict[str, Any] = {"category": category, "attributes": a}
    if ex:
        d["exclude"] = ex
    if other:
        d["other"] = True
    if part is not None:
        d["part"] = part
    if of is not None:
        d["part_of"] = of
    if region is not None:
        d["region"] = region
    if n is not None:
        d["count"] = n
    return d


def X(c: str | None = None, s: str | None = None, m: str | None = None, **kw) -> dict[str, Any]:
    """An exclude entry (category may be None)."""
    return O(None, c, s, m, **kw)


def T(region: str) -> dict[str, Any]:
    """A table region phrase."""
    return O("table", region=region)


def A(rel: str, phrase: dict, relates: str | int = "target", *, neg: bool = False, rank: int = 1) -> dict:
    d = dict(phrase)
    d["relation"] = rel
    d["relates"] = relates
    if neg:
        d["negated"] = True
    if rank != 1:
        d["rank"] = rank
    return d


def on(p, r="target", **kw):
    return A("on", p, r, **kw)


def in_(p, r="target", **kw):
    return A("in", p, r, **kw)


def near(p, r="target", **kw):
    return A("near", p, r, **kw)


def nxt(p, r="target", **kw):
    return A("next_to", p, r, **kw)


def left(p, r="target", **kw):
    return A("left_of", p, r, **kw)


def right(p, r="target", **kw):
    return A("right_of", p, r, **kw)


def front(p, r="target", **kw):
    return A("in_front_of", p, r, **kw)


def behind(p, r="target", **kw):
    return A("behind", p, r, **kw)


def closest(p, r="target", **kw):
    return A("closest_to", p, r, **kw)


def farthest(p, r="target", **kw):
    return A("farthest_from", p, r, **kw)


def under(p, r="target", **kw):
    return A("under", p, r, **kw)


def between(p, q):
    return [A("between", p), A("between", q)]


def _constraints(action: str, anchors: list) -> list[str]:
    if action == "pick":
        return ["graspable"]
    rel = anchors[0]["relation"]
    return ["support"] if rel == "on" else ["containment"] if rel == "in" else ["placeable"]


def _prim(action: str, target: dict, anchors: tuple, af, cue, conflict, un) -> dict:
    flat = []
    for a in anchors:
        flat.extend(a if isinstance(a, list) else [a])
    afl = []
    for r in af or ():
        if isinstance(r, tuple):
            afl.append({"relation": r[0]} if r[1] == 1 else {"relation": r[0], "rank": r[1]})
        else:
            afl.append({"relation": r})
    d = {"action": action, "target": target, "anchors": flat, "anchor_free": afl,
         "frame_cue": "unspecified" if conflict else cue, "constraints": _constraints(action, flat),
         "unparsed": list(un or ())}
    if conflict:
        d["frame_conflict"] = list(conflict)
    return d


def pick(target: dict, *anchors, af=(), cue: str = "unspecified", conflict=(), un=()) -> dict:
    return _prim("pick", target, anchors, af, cue, conflict, un)


def place(target: dict, *anchors, af=(), cue: str = "unspecified", conflict=(), un=()) -> dict:
    return _prim("place", target, anchors, af, cue, conflict, un)


def put(obj: dict, dest, *obj_anchors, af=(), cue: str = "unspecified", un=(), dun=(), daf=(),
        dest_extra=()) -> list:
    """pick obj (with its anchors / anchor-free ``af``) + place held at dest (+ dest_extra
    anchors; ``daf`` = anchor-free constraints of the destination: on a place primitive
    they qualify the destination, "the left plate")."""
    return [pick(obj, *obj_anchors, af=af, cue=cue, un=un), place(HELD, dest, *dest_extra, af=daf, cue=cue, un=dun)]


# ----------------------------------------------------------------------------- scenes

#: The external camera of examples/scenes/*.json: at x = 1.25 m on the far side of the
#: table, 0.65 m up, looking back at the robot (camera right = robot left, +y).
EXTERNAL = {"extrinsics": [[0.0, 0.6450520757438959, -0.7641386128043074, 1.25],
                           [1.0, 0.0, 0.0, 0.0],
                           [0.0, -0.7641386128043074, -0.6450520757438959, 0.65],
                           [0.0, 0.0, 0.0, 1.0]],
            "intrinsics": {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0, "width": 640, "height": 480}}
#: A user standing across the table facing the robot: user left = robot right.
USER_ACROSS = {"position": [1.3, 0.0, 0.4], "yaw": math.pi}

SIZES = {
    "bowl": (0.13, 0.13, 0.06), "plate": (0.2, 0.2, 0.02), "cup": (0.08, 0.08, 0.1), "mug": (0.09, 0.09, 0.1),
    "block": (0.05, 0.05, 0.05), "cube": (0.05, 0.05, 0.05), "apple": (0.08, 0.08, 0.08),
    "lemon": (0.07, 0.06, 0.06), "lime": (0.06, 0.06, 0.06), "banana": (0.18, 0.05, 0.04),
    "can": (0.066, 0.066, 0.12), "bottle": (0.07, 0.07, 0.22), "basket": (0.3, 0.22, 0.12),
    "tray": (0.3, 0.22, 0.03), "box": (0.12, 0.08, 0.16), "ramekin": (0.08, 0.08, 0.04),
    "moka pot": (0.1, 0.1, 0.18), "stove": (0.4, 0.3, 0.05), "cabinet": (0.3, 0.3, 0.4),
    "drawer": (0.28, 0.28, 0.1), "burner": (0.15, 0.15, 0.01), "caddy": (0.3, 0.15, 0.1),
    "compartment": (0.1, 0.15, 0.08), "table": (1.0, 1.2, 0.02), "sponge": (0.1, 0.06, 0.03),
    "carrot": (0.16, 0.03, 0.03), "bell pepper": (0.08, 0.08, 0.09), "pepper": (0.08, 0.08, 0.09),
    "book": (0.2, 0.14, 0.03), "tomato": (0.07, 0.07, 0.06), "wine bottle": (0.08, 0.08, 0.3),
    "ketchup": (0.06, 0.06, 0.18), "salad dressing": (0.06, 0.06, 0.2), "bbq sauce": (0.06, 0.06, 0.18),
    "tomato sauce": (0.06, 0.06, 0.18), "alphabet soup": (0.07, 0.07, 0.1), "cream cheese": (0.1, 0.05, 0.05),
    "butter": (0.1, 0.05, 0.04), "milk": (0.07, 0.07, 0.2), "chocolate pudding": (0.07, 0.05, 0.06),
    "orange juice": (0.07, 0.07, 0.2), "salt shaker": (0.04, 0.04, 0.09), "pepper shaker": (0.04, 0.04, 0.09),
    "eggplant": (0.2, 0.07, 0.07), "marker": (0.13, 0.02, 0.02), "spoon": (0.15, 0.03, 0.02),
    "fork": (0.17, 0.03, 0.02), "frying pan": (0.25, 0.25, 0.05), "pot": (0.2, 0.2, 0.12),
    "glass": (0.07, 0.07, 0.12), "jar": (0.08, 0.08, 0.12), "orange": (0.08, 0.08, 0.08),
    "soda can": (0.066, 0.066, 0.12), "cracker box": (0.16, 0.06, 0.21), "toy car": (0.1, 0.05, 0.04),
    "ball": (0.07, 0.07, 0.07), "cylinder": (0.05, 0.05, 0.09), "microwave": (0.4, 0.3, 0.25),
    "cookie box": (0.15, 0.1, 0.05), "rack": (0.25, 0.15, 0.12), "pear": (0.07, 0.07, 0.1),
    "peach": (0.07, 0.07, 0.07), "cream cheese box": (0.1, 0.05, 0.05), "soup can": (0.07, 0.07, 0.1),
    "potato": (0.09, 0.06, 0.05), "knife": (0.2, 0.03, 0.02), "scissors": (0.17, 0.07, 0.015),
}
DEFAULT_SIZE = (0.07, 0.07, 0.08)
SUPPORTS = {"plate", "tray", "stove", "cabinet", "book", "table", "burner", "cookie box", "rack"}


def o(oid: str, x: float, y: float, color: str | None = None, *, cat: str | None = None,
      size: tuple | None = None, z: float | None = None, **kw) -> dict[str, Any]:
    """One scene object; category from the id ("bowl_2" -> "bowl") unless cat is given."""
    category = cat or oid.rsplit("_", 1)[0].replace("-", " ")
    sz = tuple(size) if size is not None else SIZES.get(category, DEFAULT_SIZE)
    d: dict[str, Any] = {"id": oid, "category": category, "attributes": {},
                         "position": [x, y, sz[2] / 2 if z is None else z], "size": list(sz)}
    if color:
        d["attributes"]["color"] = color
    for k in ("material", "shape"):
        if k in kw:
            d["attributes"][k] = kw.pop(k)
    if "size_attr" in kw:  # the detector's size word ("large"), not the box extents
        d["attributes"]["size"] = kw.pop("size_attr")
    if category in SUPPORTS and "receptacle" not in kw:
        d["receptacle"] = True
    d.update(kw)
    return d


def S(*objects: dict, cam: bool = True, user: bool = False, held: str | None = None) -> dict[str, Any]:
    """A scene v1 dict: the standard external camera unless cam=False; user across the table."""
    d: dict[str, Any] = {"schema": "refguard.scene/v1", "cameras": {"external": EXTERNAL} if cam else {},
                         "objects": list(objects), "held": held}
    if user:
        d["user"] = USER_ACROSS
    return d


def row(cat: str, n: int, *, x: float = 0.5, y0: float = 0.3, dy: float = -0.2, colors=None,
        start: int = 1, **kw) -> list[dict]:
    """n objects of one category in a row across the table: ``cat_1`` is the robot's
    leftmost (largest y), ids increase towards the robot's right (the camera's left)."""
    cols = colors or [None] * n
    return [o(f"{cat.replace(' ', '-')}_{start + i}", x, round(y0 + i * dy, 3), cols[i], cat=cat, **kw)
            for i in range(n)]


def col(cat: str, n: int, *, y: float = 0.0, x0: float = 0.3, dx: float = 0.12, colors=None,
        start: int = 1, **kw) -> list[dict]:
    """n objects in a column: ``cat_1`` nearest the robot (smallest x), then farther away."""
    cols = colors or [None] * n
    return [o(f"{cat.replace(' ', '-')}_{start + i}", round(x0 + i * dx, 3), y, cols[i], cat=cat, **kw)
            for i in range(n)]

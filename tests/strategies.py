"""Hypothesis strategies for scenes and primitive queries (the grounding-core property tests).

Scenes are drawn as ``refguard.scene/v1`` JSON dicts and validated with
:func:`refguard.scene.parse_scene`, so every drawn scene is one a user could write.
Objects stand on a table in front of the robot (x in [0.25, 0.70] m, y in [-0.35, 0.35] m);
they may overlap or stack, as perception sometimes reports. Queries are built directly as
:class:`PrimitiveQuery` values, mostly about categories that are in the scene.

Helpers that are not strategies (``object_dict``, ``scene_dict``, ``facing_camera``,
``mirror_object``) are plain functions so tests can also write scenes by hand.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from hypothesis import strategies as st

from refguard.frames import look_at
from refguard.language.query import (ANCHOR_FREE, ANCHOR_FREE_DIRECTIONAL, COMPARATIVE, DIRECTIONAL, FRAME_CUES,
                                     RANKED, REGIONS, SUPERLATIVE, TOPOLOGICAL, AnchorPhrase, ObjectPhrase,
                                     PrimitiveQuery)
from refguard.scene import SCHEMA, Scene, parse_scene

# The relation and anchor-free sets the drawn queries use: every relation the table
# implements (ranks, negation, exclusion, comparatives, size superlatives, first / last
# are drawn too; regions only when asked, since the synthetic table follows every object).
RELATIONS = TOPOLOGICAL + DIRECTIONAL + COMPARATIVE
CLASSIC_RELATIONS = TOPOLOGICAL + DIRECTIONAL
CLASSIC_ANCHOR_FREE = ANCHOR_FREE_DIRECTIONAL + ("center",)

#: Categories the drawn scenes and queries use (no two are near-categories of each other,
#: so a phrase's candidates are exactly the objects of its category).
CATEGORIES = ("cup", "bowl", "apple", "block", "banana", "plate")
#: Categories that no query ever names: objects of these are irrelevant distractors.
UNRELATED = ("hammer", "screwdriver", "scissors", "remote")
COLORS = ("red", "green", "blue", "yellow")
LATERAL = ("left_of", "right_of")
DEPTH = ("in_front_of", "behind")
LATERAL_FREE = ("leftmost", "rightmost", "middle")
DEPTH_FREE = ("frontmost", "backmost")
TOPOLOGICAL_SIMPLE = ("near", "next_to", "closest_to", "farthest_from", "on", "in", "under")

INTRINSICS = {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0, "width": 640, "height": 480}


# ----------------------------------------------------------------------------------------
# Plain builders
# ----------------------------------------------------------------------------------------

def object_dict(oid: str, category: str, position, size, **kw: Any) -> dict:
    """One scene-file object; keyword arguments become extra fields (yaw, attributes, ...)."""
    d = {"id": oid, "category": category, "position": [float(v) for v in position],
         "size": [float(v) for v in size]}
    d.update(kw)
    return d


def scene_dict(objects, *, cameras: dict | None = None, user: dict | None = None,
               held: str | None = None) -> dict:
    """A ``refguard.scene/v1`` dict around ``objects``."""
    d: dict[str, Any] = {"schema": SCHEMA, "cameras": dict(cameras or {}), "objects": list(objects),
                         "held": held}
    if user is not None:
        d["user"] = user
    return d


def facing_camera(x: float = 1.25, z: float = 0.65, look_x: float = 0.45) -> dict:
    """External camera on the world x axis looking back at the robot (pitched down).

    It sits in the plane y = 0, so for it robot-left (+y) is camera-right: a scene that is
    mirror-symmetric in y is also symmetric for this camera.
    """
    return {"extrinsics": look_at((x, 0.0, z), (look_x, 0.0, 0.0)).tolist(), "intrinsics": dict(INTRINSICS)}


def mirror_object(d: dict, oid: str) -> dict:
    """The mirror image of object dict ``d`` in the plane y = 0, with id ``oid``."""
    m = dict(d)
    m["id"] = oid
    x, y, z = d["position"]
    m["position"] = [x, -y, z]
    m["yaw"] = -float(d.get("yaw", 0.0))
    return m


def parse(d: dict) -> Scene:
    return parse_scene(d)


# ----------------------------------------------------------------------------------------
# Objects and scenes
# ----------------------------------------------------------------------------------------

@st.composite
def object_specs(draw, category: str, oid: str, *, x=(0.25, 0.70), y=(-0.35, 0.35),
                 weak: bool = True, colored: bool = True) -> dict:
    """An object of ``category`` standing on the table (or occasionally lifted/stacked)."""
    sx = draw(st.floats(0.03, 0.14))
    sy = draw(st.floats(0.03, 0.14))
    sz = draw(st.floats(0.02, 0.12))
    px = draw(st.floats(*x))
    py = draw(st.floats(*y))
    lift = draw(st.sampled_from([0.0, 0.0, 0.0, 0.03, 0.08]))
    extra: dict[str, Any] = {}
    if draw(st.booleans()):
        extra["yaw"] = draw(st.floats(-math.pi, math.pi))
    if colored and draw(st.booleans()):
        extra["attributes"] = {"color": draw(st.sampled_from(COLORS))}
    if weak and draw(st.integers(0, 5)) == 0:
        extra["confidence"] = draw(st.floats(0.05, 1.0))
        extra["visibility"] = draw(st.floats(0.05, 1.0))
    if draw(st.integers(0, 9)) == 0:
        extra["graspable"] = False
    return object_dict(oid, category, (px, py, sz / 2 + lift), (sx, sy, sz), **extra)


@st.composite
def camera_dicts(draw) -> dict:
    """A camera somewhere around the table, looking at it (a proper world-from-camera)."""
    az = draw(st.floats(-math.pi, math.pi))
    r = draw(st.floats(0.6, 1.5))
    h = draw(st.floats(0.3, 1.2))
    eye = (0.45 + r * math.cos(az), r * math.sin(az), h)
    return {"extrinsics": look_at(eye, (0.45, 0.0, 0.0)).tolist(), "intrinsics": dict(INTRINSICS)}


@st.composite
def scene_dicts(draw, *, min_objects: int = 1, max_objects: int = 7, categories=CATEGORIES,
                cameras: bool | None = None, user: bool | None = None, held: bool | None = None,
                weak: bool = True) -> dict:
    """A valid scene dict with 1..7 objects of a few categories (duplicates are common)."""
    n = draw(st.integers(min_objects, max_objects))
    cats = draw(st.lists(st.sampled_from(categories), min_size=n, max_size=n))
    objs = []
    for k, c in enumerate(cats):
        objs.append(draw(object_specs(c, f"{c}_{k}", weak=weak)))
    cams: dict[str, dict] = {}
    if cameras is None:
        cameras = draw(st.booleans())
    if cameras:
        cams["external"] = draw(camera_dicts())
        if draw(st.booleans()):
            cams["wrist"] = draw(camera_dicts())
    u = None
    if user is None:
        user = draw(st.integers(0, 3)) == 0
    if user:
        u = {"position": [draw(st.floats(0.9, 1.5)), draw(st.floats(-0.6, 0.6)), 0.4],
             "yaw": draw(st.floats(-math.pi, math.pi))}
    h = None
    if held is None:
        held = draw(st.integers(0, 3)) == 0
    if held:
        h = draw(st.sampled_from([o["id"] for o in objs]))
    return scene_dict(objs, cameras=cams, user=u, held=h)


# ----------------------------------------------------------------------------------------
# Queries
# ----------------------------------------------------------------------------------------

@st.composite
def phrases(draw, categories) -> ObjectPhrase:
    cat = draw(st.sampled_from(tuple(categories)))
    attrs: tuple[tuple[str, str], ...] = ()
    if draw(st.integers(0, 2)) == 0:
        attrs = (("color", draw(st.sampled_from(COLORS))),)
    return ObjectPhrase(cat, attrs)


@st.composite
def queries(draw, scene: dict, *, relations=RELATIONS, anchor_free=ANCHOR_FREE, cues=FRAME_CUES,
            max_anchors: int = 2, action: str | None = None, constructs: bool = True,
            regions: bool = False) -> PrimitiveQuery:
    """A primitive query about ``scene``: its target and anchors mostly name categories that
    are present (sometimes absent ones), with 0..max_anchors anchors and 0..1 anchor-free
    constraints. With ``constructs``: ranks 1..3 on the relations that take one, negated
    anchors, an ``exclude`` colour on the target, sometimes contradictory frame cues; with
    ``regions``: a table-region anchor (a pick source or a place destination)."""
    present = sorted({o["category"] for o in scene["objects"] if o["category"] in CATEGORIES}) or list(CATEGORIES)
    pool = CATEGORIES if draw(st.integers(0, 5)) == 0 else present
    if action is None:
        action = draw(st.sampled_from(["pick", "pick", "place"]))
    held = scene.get("held")
    if action == "place":
        if held is not None and draw(st.booleans()):
            target = ObjectPhrase(ref="held")
        else:
            target = draw(phrases(pool))
    else:
        target = draw(phrases(pool))
    n_anchor = draw(st.integers(1 if action == "place" else 0, max_anchors))
    rels = [r for r in relations if r != "between"]
    anchors: list[AnchorPhrase] = []
    use_between = "between" in relations and n_anchor == 2 and action == "pick" and draw(st.integers(0, 4)) == 0
    for k in range(n_anchor):
        ph = draw(phrases(pool))
        if use_between:
            anchors.append(AnchorPhrase(ph, "between", "target"))
            continue
        relates: str | int = "target"
        if k > 0 and draw(st.integers(0, 2)) == 0:
            relates = draw(st.integers(0, k - 1))
        r = draw(st.sampled_from(rels))
        negated = constructs and r not in SUPERLATIVE and draw(st.integers(0, 4)) == 0 and not (
            action == "place" and k == 0)
        rank = draw(st.integers(1, 3)) if constructs and r in SUPERLATIVE and draw(st.booleans()) else 1
        anchors.append(AnchorPhrase(ph, r, relates, negated, rank))
    if regions and draw(st.booleans()):
        reg = ObjectPhrase("table", region=draw(st.sampled_from(REGIONS)))
        if action == "place":
            anchors = [AnchorPhrase(reg, "on")] + [a for a in anchors[1:] if a.relates == "target"]
        elif not any(a.relation == "between" for a in anchors):
            anchors.append(AnchorPhrase(reg, "on"))
    af: tuple[str, ...] = ()
    af_rank: tuple[int, ...] = ()
    if anchor_free and draw(st.integers(0, 2)) == 0:
        af = (draw(st.sampled_from(tuple(anchor_free))),)
        if constructs and af[0] in RANKED and draw(st.booleans()):
            af_rank = (draw(st.integers(1, 3)),)
    if constructs and not target.is_held_ref and draw(st.integers(0, 5)) == 0:
        target = ObjectPhrase(target.category, target.attributes,
                              exclude=(ObjectPhrase(None, (("color", draw(st.sampled_from(COLORS))),)),))
    cue = draw(st.sampled_from(tuple(cues)))
    conflict: tuple[str, ...] = ()
    if constructs and cue == "unspecified" and draw(st.integers(0, 7)) == 0:
        conflict = tuple(draw(st.permutations(["robot", "user", "camera"]))[:2])
    constraints = ("graspable",) if action == "pick" else ()
    return PrimitiveQuery(action, target, tuple(anchors), af, cue, constraints, anchor_free_rank=af_rank,
                          frame_conflict=conflict)


@st.composite
def scenes_and_queries(draw, query_kw: dict | None = None, **scene_kw) -> tuple[dict, PrimitiveQuery]:
    """A scene dict and a query about it; ``query_kw`` goes to :func:`queries`."""
    sd = draw(scene_dicts(**scene_kw))
    return sd, draw(queries(sd, **(query_kw or {})))


def rigid_transforms():
    """Random 4x4 rigid transforms (unit quaternion rotation, translation within 5 m)."""
    quat = st.tuples(*[st.floats(-1.0, 1.0)] * 4).filter(lambda q: sum(v * v for v in q) > 1e-3)
    trans = st.tuples(*[st.floats(-5.0, 5.0)] * 3)

    def build(qt):
        q, t = qt
        w, x, y, z = np.array(q) / np.linalg.norm(q)
        R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, t
        return T

    return st.tuples(quat, trans).map(build)

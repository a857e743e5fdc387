"""Seeded synthetic scenes and queries for the grounding benchmarks.

Two generators live here:

- :func:`perf_case` builds the fixed-shape cases of ``refguard bench perf``: ``objects``
  in a jittered grid on the table, with duplicated categories so every phrase has several
  candidates (the target ``cup`` has ``max(2, N // 4)`` instances, the anchors ``bowl`` and
  ``plate`` ``max(1, N // 5)`` each, the rest are distractors of unrelated categories), and
  a query with ``anchors`` anchor phrases under frame setup ``frames`` (see
  :func:`perf_query`).
- :func:`random_scene` and :func:`random_query` draw varied scenes (rotated boxes, objects
  stacked on plates and in bowls, weak detections, a held object, 0-1 cameras, an optional
  user pose) and queries over every relation, for the reference-vs-core comparison.

Every function takes a seed and is deterministic under it; every scene validates through
:func:`refguard.scene.parse_scene`.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Any

from ..frames import look_at
from ..language.query import (ANCHOR_FREE_DIRECTIONAL, DIRECTIONAL, TOPOLOGICAL, AnchorPhrase, ObjectPhrase,
                              PrimitiveQuery)
from ..scene import Scene, parse_scene

#: full box extents (x, y, z) in metres per category
SIZES: dict[str, tuple[float, float, float]] = {
    "cup": (0.08, 0.08, 0.10), "mug": (0.09, 0.08, 0.10), "bowl": (0.15, 0.15, 0.07),
    "plate": (0.18, 0.18, 0.02), "apple": (0.08, 0.08, 0.08), "banana": (0.19, 0.05, 0.04),
    "block": (0.05, 0.05, 0.05), "sponge": (0.10, 0.07, 0.03), "can": (0.066, 0.066, 0.12),
    "lemon": (0.07, 0.05, 0.05), "carrot": (0.18, 0.03, 0.03), "marker": (0.13, 0.02, 0.02),
    "spoon": (0.15, 0.03, 0.02), "bottle": (0.07, 0.07, 0.20),
}
#: distractor categories for the perf scenes (none is a near-category of cup, bowl or plate)
DISTRACTORS = ("apple", "banana", "block", "sponge", "lemon", "carrot", "marker", "spoon", "bottle")
COLOURS = ("red", "green", "blue", "white", "yellow", "black")
#: categories drawn by the random generator (with duplicates)
RANDOM_CATEGORIES = ("cup", "mug", "bowl", "plate", "apple", "banana", "block", "sponge", "can", "lemon")
SMALL = ("cup", "mug", "apple", "banana", "block", "sponge", "can", "lemon")

PERF_OBJECTS = (5, 10, 20, 50)
PERF_ANCHORS = (0, 1, 2)
PERF_FRAMES = (1, 2, 3)

_CELL = 0.20      # grid cell of the perf layout (m); the largest perf footprint is 0.18
_JITTER = 0.008   # centre jitter inside a cell (m)
_TABLE_X0 = 0.25  # nearest row of the layout (m, along +x)


@dataclass(frozen=True)
class BenchCase:
    """One benchmark case: a scene, a query, and the grid coordinates it was built for."""

    objects: int
    anchors: int
    frames: int
    seed: int
    scene: Scene
    query: PrimitiveQuery


def _external_camera(rng: random.Random) -> list[list[float]]:
    """An external camera across the table facing the robot (camera-left = robot-right)."""
    eye = (1.25 + rng.uniform(-0.05, 0.05), rng.uniform(-0.1, 0.1), 0.65 + rng.uniform(-0.05, 0.05))
    return look_at(eye, (0.5, 0.0, 0.0)).tolist()


_INTRINSICS = {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0, "width": 640, "height": 480}


def _obj(oid: str, category: str, x: float, y: float, z: float | None = None, **kw: Any) -> dict[str, Any]:
    s = SIZES[category]
    d: dict[str, Any] = {"id": oid, "category": category, "position": [x, y, s[2] / 2 if z is None else z],
                         "size": list(s)}
    d.update(kw)
    return d


def perf_categories(n_objects: int) -> list[str]:
    """Category of each object of an ``n_objects`` perf scene, in scene order.

    ``cup`` x max(2, N // 4), ``bowl`` x max(1, N // 5), ``plate`` x max(1, N // 5), then
    distractors cycling through :data:`DISTRACTORS`.
    """
    if n_objects < 4:
        raise ValueError(f"objects: a perf scene needs at least 4 objects, got {n_objects}")
    n_t, n_b, n_p = max(2, n_objects // 4), max(1, n_objects // 5), max(1, n_objects // 5)
    cats = ["cup"] * n_t + ["bowl"] * n_b + ["plate"] * n_p
    cats += [DISTRACTORS[k % len(DISTRACTORS)] for k in range(n_objects - len(cats))]
    return cats


def perf_scene(n_objects: int, *, seed: int = 0, user: bool = False) -> Scene:
    """A perf scene: ``n_objects`` objects on a jittered grid, an external camera, and
    (``user=True``) a user standing at the robot's left side looking across the table.

    The grid has about 1.5 N cells of :data:`_CELL` metres; objects take random cells in
    random order, so instances of the same category are scattered. The user pose is fixed
    (it consumes no randomness), so ``user`` changes nothing else in the scene.
    """
    rng = random.Random(f"perf-scene/{n_objects}/{seed}")
    cats = perf_categories(n_objects)
    n_cells = math.ceil(1.5 * n_objects)
    cols = max(3, math.ceil(math.sqrt(n_cells)))
    rows = math.ceil(n_cells / cols)
    cells = [(r, c) for r in range(rows) for c in range(cols)]
    rng.shuffle(cells)
    objects = []
    counts: dict[str, int] = {}
    for k, cat in enumerate(cats):
        r, c = cells[k]
        x = _TABLE_X0 + (r + 0.5) * _CELL + rng.uniform(-_JITTER, _JITTER)
        y = ((cols - 1) / 2 - c) * _CELL + rng.uniform(-_JITTER, _JITTER)
        counts[cat] = counts.get(cat, 0) + 1
        objects.append(_obj(f"{cat}_{counts[cat]}", cat, round(x, 4), round(y, 4),
                            yaw=round(rng.uniform(-0.3, 0.3), 4),
                            attributes={"color": rng.choice(COLOURS)},
                            confidence=round(rng.uniform(0.8, 1.0), 3),
                            visibility=round(rng.uniform(0.7, 1.0), 3)))
    data: dict[str, Any] = {"schema": "refguard.scene/v1",
                            "cameras": {"external": {"extrinsics": _external_camera(rng),
                                                     "intrinsics": _INTRINSICS}},
                            "objects": objects, "held": None}
    if user:
        y_user = (cols / 2 + 1.5) * _CELL
        data["user"] = {"position": [_TABLE_X0 + rows * _CELL / 2, y_user, 0.4], "yaw": -math.pi / 2}
    return parse_scene(data)


def perf_query(anchors: int, frames: int) -> PrimitiveQuery:
    """The perf query for a grid point.

    anchors 0: "pick the leftmost cup"; 1: "pick the cup left of the bowl"; 2: "pick the cup
    left of the bowl that is near the plate" (the plate qualifies the bowl). Each has a
    directional term, so the frames come from the cue and the scene: setup 1 -> explicit
    robot cue; 2 -> unspecified cue, the scene offers robot + external camera; 3 ->
    unspecified cue, the scene offers robot + user + external camera. Since the core reads
    an unspecified cue as robot vs human view (b428a87), setup 3 scores two frames
    (robot, user), not three: see :func:`table_frames`.
    """
    if anchors not in PERF_ANCHORS:
        raise ValueError(f"anchors: must be one of {PERF_ANCHORS}, got {anchors}")
    if frames not in PERF_FRAMES:
        raise ValueError(f"frames: must be one of {PERF_FRAMES}, got {frames}")
    cue = "robot" if frames == 1 else "unspecified"
    cup, bowl, plate = ObjectPhrase("cup"), ObjectPhrase("bowl"), ObjectPhrase("plate")
    if anchors == 0:
        return PrimitiveQuery("pick", cup, (), ("leftmost",), cue, ("graspable",))
    anc = [AnchorPhrase(bowl, "left_of")]
    if anchors == 2:
        anc.append(AnchorPhrase(plate, "near", 0))
    return PrimitiveQuery("pick", cup, tuple(anc), (), cue, ("graspable",))


def table_frames(frames: int) -> tuple[str, ...]:
    """Frames the joint table of frame setup ``frames`` holds under the documented prior:
    1 -> (robot,), 2 -> (robot, external), 3 -> (robot, user) (the user is the human view;
    the external camera enters only when named)."""
    return {1: ("robot",), 2: ("robot", "external"), 3: ("robot", "user")}[frames]


def perf_case(objects: int, anchors: int, frames: int, *, seed: int = 0) -> BenchCase:
    """The (objects, anchors, frames) grid point of the perf benchmark under ``seed``."""
    scene = perf_scene(objects, seed=seed, user=frames == 3)
    return BenchCase(objects, anchors, frames, seed, scene, perf_query(anchors, frames))


# ----------------------------------------------------------------------------------------
# Large scenes (bounded cost: grounding time linear in the objects a query does not name)
# ----------------------------------------------------------------------------------------

LARGE_OBJECTS = (500, 2_000, 10_000)
#: the large-scene queries, as a user types them: name -> instruction
LARGE_QUERIES: dict[str, str] = {
    "simple": "pick the red pepper",
    "relational": "pick the red pepper left of the black bowl",
    "between": "pick the pepper between the white bowl and the white plate",
}
#: the few named objects of a large scene, (category, colour), in one row of adjacent cells
#: from the robot's left to its right; the rest are distractors of :data:`DISTRACTORS`
LARGE_NAMED: tuple[tuple[str, str], ...] = (("bowl", "white"), ("pepper", "red"), ("plate", "white"),
                                             ("pepper", "green"), ("bowl", "blue"), ("pepper", "red"),
                                             ("plate", "blue"), ("bowl", "black"))


def large_scene(n_objects: int, *, seed: int = 0) -> Scene:
    """A large flat scene: ``n_objects`` on a jittered grid of :data:`_CELL` metre cells
    (about 1.5 N cells, so 10,000 objects cover some 24 m x 24 m), an external camera,
    the :data:`LARGE_NAMED` objects (two red peppers, a green one, three bowls, two
    plates) in one row of adjacent cells at a random place, scattered through the scene
    order, and distractors everywhere else. Every query of :data:`LARGE_QUERIES` names
    only those few objects, so the phrases match few of the objects while the scene is
    big: grounding time should grow linearly with N."""
    if n_objects < len(LARGE_NAMED):
        raise ValueError(f"objects: a large scene needs at least {len(LARGE_NAMED)} objects, got {n_objects}")
    rng = random.Random(f"large-scene/{n_objects}/{seed}")
    n_cells = math.ceil(1.5 * n_objects)
    cols = max(len(LARGE_NAMED), math.ceil(math.sqrt(n_cells)))
    rows = math.ceil(n_cells / cols)
    r0, c0 = rng.randrange(rows), rng.randrange(cols - len(LARGE_NAMED) + 1)
    row = [(r0, c0 + j) for j in range(len(LARGE_NAMED))]
    cells = [(r, c) for r in range(rows) for c in range(cols) if (r, c) not in row]
    rng.shuffle(cells)
    slots = sorted(rng.sample(range(n_objects), len(LARGE_NAMED)))
    named = dict(zip(slots, LARGE_NAMED))
    for k, cell in zip(slots, row):
        cells.insert(k, cell)
    sizes = dict(SIZES, pepper=(0.08, 0.08, 0.09))
    objects = []
    counts: dict[str, int] = {}
    for k in range(n_objects):
        cat, colour = named.get(k, (DISTRACTORS[k % len(DISTRACTORS)], ""))
        colour = colour or rng.choice(COLOURS)
        r, c = cells[k]
        x = _TABLE_X0 + (r + 0.5) * _CELL + rng.uniform(-_JITTER, _JITTER)
        y = ((cols - 1) / 2 - c) * _CELL + rng.uniform(-_JITTER, _JITTER)
        counts[cat] = counts.get(cat, 0) + 1
        s = sizes[cat]
        objects.append({"id": f"{cat}_{counts[cat]}", "category": cat,
                        "position": [round(x, 4), round(y, 4), s[2] / 2], "size": list(s),
                        "yaw": round(rng.uniform(-0.3, 0.3), 4), "attributes": {"color": colour},
                        "confidence": round(rng.uniform(0.8, 1.0), 3),
                        "visibility": round(rng.uniform(0.7, 1.0), 3)})
    data: dict[str, Any] = {"schema": "refguard.scene/v1",
                            "cameras": {"external": {"extrinsics": _external_camera(rng),
                                                     "intrinsics": _INTRINSICS}},
                            "objects": objects, "held": None}
    return parse_scene(data)


# ----------------------------------------------------------------------------------------
# Random scenes and queries (correctness comparison)
# ----------------------------------------------------------------------------------------

def random_scene(seed: int, *, min_objects: int = 3, max_objects: int = 10) -> Scene:
    """A varied scene drawn from ``seed``.

    2-4 categories from :data:`RANDOM_CATEGORIES` with 1-4 instances each (so phrases have
    duplicates), rotated boxes, some small objects stacked on a plate or in a bowl, random
    colours (or none), detector confidence in [0.3, 1] and visibility in [0.1, 1], a few
    ungraspable objects, 0-2 cameras (``external`` or ``side``), a user pose half the time
    and a held object a third of the time (lifted above the table).
    """
    rng = random.Random(f"random-scene/{seed}")
    n_target = rng.randint(min_objects, max_objects)
    cats: list[str] = []
    pool = list(RANDOM_CATEGORIES)
    rng.shuffle(pool)
    for cat in pool[: rng.randint(2, 4)]:
        cats += [cat] * rng.randint(1, 4)
    while len(cats) < n_target:
        cats.append(rng.choice(RANDOM_CATEGORIES))
    cats = cats[:max_objects]
    rng.shuffle(cats)
    objects: list[dict[str, Any]] = []
    counts: dict[str, int] = {}
    supports: list[dict[str, Any]] = []
    stacked: list[list[str]] = []
    for cat in cats:
        counts[cat] = counts.get(cat, 0) + 1
        oid = f"{cat}_{counts[cat]}"
        kw: dict[str, Any] = {
            "yaw": round(rng.uniform(-math.pi, math.pi), 4) if rng.random() < 0.5 else 0.0,
            "confidence": round(rng.uniform(0.3, 1.0), 3),
            "visibility": round(rng.uniform(0.1, 1.0), 3),
        }
        if rng.random() < 0.7:
            kw["attributes"] = {"color": rng.choice(COLOURS[:4])}
        if rng.random() < 0.1:
            kw["graspable"] = False
        s = SIZES[cat]
        if cat in SMALL and supports and rng.random() < 0.35:
            base = rng.choice(supports)
            bx, by, _ = base["position"]
            bs = base["size"]
            dx, dy = rng.uniform(-0.3, 0.3) * bs[0], rng.uniform(-0.3, 0.3) * bs[1]
            if base["category"] == "bowl":
                z = base["position"][2] - bs[2] / 2 + 0.01 + s[2] / 2   # resting inside the bowl
            else:
                z = base["position"][2] + bs[2] / 2 + s[2] / 2          # resting on the plate
            objects.append(_obj(oid, cat, round(bx + dx, 4), round(by + dy, 4), round(z, 4), **kw))
            stacked.append([oid, base["id"], "in" if base["category"] == "bowl" else "on"])
            continue
        x, y = rng.uniform(0.25, 0.75), rng.uniform(-0.35, 0.35)
        o = _obj(oid, cat, round(x, 4), round(y, 4), **kw)
        objects.append(o)
        if cat in ("plate", "bowl"):
            supports.append(o)
    # extra keys are kept in Scene.extra: the (object, support, relation) pairs built here
    data: dict[str, Any] = {"schema": "refguard.scene/v1", "cameras": {}, "objects": objects, "held": None,
                            "stacked": stacked}
    r = rng.random()
    if r < 0.6:
        data["cameras"]["external"] = {"extrinsics": _external_camera(rng)}
    elif r < 0.8:
        eye = (0.5 + rng.uniform(-0.1, 0.1), -1.0, 0.7)
        data["cameras"]["side"] = {"extrinsics": look_at(eye, (0.5, 0.0, 0.0)).tolist()}
    if rng.random() < 0.5:
        data["user"] = {"position": [round(rng.uniform(0.3, 0.7), 3), round(rng.choice((-1, 1)) * 0.8, 3), 0.4],
                        "yaw": round(rng.uniform(-math.pi, math.pi), 4)}
    small = [o for o in objects if o["category"] in SMALL and o["id"] not in {p[0] for p in stacked}]
    if small and rng.random() < 0.35:
        h = rng.choice(small)
        h["position"] = [0.4, 0.0, 0.35]
        h["graspable"] = True
        data["held"] = h["id"]
    return parse_scene(data)


_PLACE_GOALS = ("in", "on", "near", "next_to", "left_of", "right_of", "in_front_of", "behind")
_ANCHOR_RELATIONS = tuple(r for r in TOPOLOGICAL if r != "between") + DIRECTIONAL


def _phrase(rng: random.Random, scene: Scene, exclude: str | None = None) -> ObjectPhrase:
    """A phrase naming a scene object's category (sometimes a near-category or absent one),
    with its colour, another colour, or no colour."""
    pool = [o for o in scene.objects if o.id != exclude] or list(scene.objects)
    o = rng.choice(pool)
    r = rng.random()
    cat = o.category
    if r < 0.08:
        cat = {"cup": "mug", "mug": "cup", "bowl": "dish", "plate": "dish"}.get(cat, "kettle")
    attrs: tuple[tuple[str, str], ...] = ()
    r = rng.random()
    if r < 0.3 and o.attr("color"):
        attrs = (("color", o.attr("color") or ""),)
    elif r < 0.4:
        attrs = (("color", rng.choice(COLOURS)),)
    return ObjectPhrase(cat, attrs)


def random_query(scene: Scene, seed: int) -> PrimitiveQuery:
    """A query over ``scene`` drawn from ``seed``: pick or place (place when something is
    held, and sometimes when nothing is), 0-3 anchors over every relation including a
    ``between`` pair and anchors that qualify an earlier anchor, 0-1 anchor-free
    constraints, and any frame cue."""
    rng = random.Random(f"random-query/{seed}")
    held = scene.held
    action = "place" if (held is not None and rng.random() < 0.7) or rng.random() < 0.1 else "pick"
    if action == "place":
        if held is not None and rng.random() < 0.6:
            target = ObjectPhrase(ref="held")
        else:
            target = _phrase(rng, scene)
    else:
        target = _phrase(rng, scene, exclude=held)
    stacked = [p for p in scene.extra.get("stacked", ()) if held not in p[:2]]
    if action == "pick" and stacked and rng.random() < 0.3:
        # a stacking relation that holds in the scene: "the apple on the plate", "the plate
        # under the apple", "the cup in the bowl"
        top, base, rel = rng.choice(stacked)
        o_top, o_base = scene.get(top), scene.get(base)
        if rng.random() < 0.3:
            anchor = AnchorPhrase(ObjectPhrase(o_top.category), "under")
            target = ObjectPhrase(o_base.category)
        else:
            anchor = AnchorPhrase(ObjectPhrase(o_base.category), rel)
            target = ObjectPhrase(o_top.category)
        return PrimitiveQuery("pick", target, (anchor,), (), rng.choice(("unspecified", "robot")), ("graspable",))
    n_anchors = rng.choice((0, 1, 1, 2, 2, 3)) if action == "pick" else rng.choice((1, 1, 2, 3))
    anchors: list[AnchorPhrase] = []
    use_between = n_anchors >= 2 and rng.random() < 0.3
    between_at = rng.randint(0, n_anchors - 2) if use_between else -1
    if action == "place" and use_between and n_anchors == 3 and rng.random() < 0.6:
        between_at = 1   # a between pair qualifying the destination, not the destination itself
    qualify_first = rng.random() < 0.5
    for k in range(n_anchors):
        ph = _phrase(rng, scene, exclude=held)
        if k in (between_at, between_at + 1) and use_between:
            # a pick's pair after anchor 0 sometimes qualifies anchor 0 ("the apple near the
            # bowl that is between the cup and the plate")
            relates_b: str | int = 0 if (action == "pick" and between_at == 1 and qualify_first) else "target"
            anchors.append(AnchorPhrase(ph, "between", relates_b))
            continue
        if k == 0:
            rel = rng.choice(_PLACE_GOALS if action == "place" else _ANCHOR_RELATIONS)
            anchors.append(AnchorPhrase(ph, rel, "target"))
            continue
        rel = rng.choice(_ANCHOR_RELATIONS)
        relates: str | int = "target" if rng.random() < 0.5 else rng.randint(0, k - 1)
        anchors.append(AnchorPhrase(ph, rel, relates))
    anchor_free: tuple[str, ...] = ()
    if rng.random() < 0.35:
        anchor_free = (rng.choice(ANCHOR_FREE_DIRECTIONAL + ("center",)),)
    cue = rng.choice(("unspecified", "unspecified", "robot", "user", "camera"))
    constraints = ("graspable",) if action == "pick" else ()
    return PrimitiveQuery(action, target, tuple(anchors), anchor_free, cue, constraints)

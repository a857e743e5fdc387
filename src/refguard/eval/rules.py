"""Crisp ground-truth rules for the generated episodes.

These rules decide what an instruction *means* in a layout, and they are written apart from
the grounder: they read the true :class:`~refguard.sim.types.ObjectSpec` boxes, use their own
geometry (exact distance between oriented footprints, frame axes from the camera pose) and
never call :mod:`refguard.relations`, :mod:`refguard.graph` or the evidence scores. Every
predicate is three-valued with a dead zone between "holds" and "fails", so a layout only
counts as solvable when the intended reading holds *with a clear margin* and every
competing reading clearly fails.

Predicates (``RuleConfig`` holds the margins, in metres):

- ``next_to`` / ``near`` (a, b): surface gap g(a, b) < ``touch_max`` holds, g > ``apart_min``
  fails; an object resting in or on the other is not next to it (fails).
- ``left_of`` / ``right_of`` / ``in_front_of`` / ``behind`` (a, b; f): with the viewer axes
  (right_f, forward_f) of frame f and d = c_a - c_b, the axial offset ``u`` (-d.right for
  left, d.right for right, -d.forward for in front, d.forward for behind) and the
  perpendicular offset ``v``: holds if u >= ``direction_min`` and |v| <= u; fails if
  u <= ``direction_fail`` or |v| >= 3 u.
- ``closest_to`` / ``farthest_from`` (a, b): relative to the other candidates a' of a's
  phrase: holds if g(a, b) + ``superlative_margin`` <= min g(a', b) (max for farthest),
  fails if some a' beats a by the margin.
- ``in`` (a, c): c is a receptacle and a's smaller horizontal side <= ``fit_ratio`` x c's
  smaller side (fails above ``fit_fail``); ``on`` (a, s): s's footprint area >= a's.
- ``between`` (a, b1, b2): projection t of c_a on the segment in [0.2, 0.8] and distance to
  it <= ``touch_max`` holds; t outside [0, 1] or distance >= ``apart_min`` fails.

:func:`evaluate` enumerates every joint assignment of the target and anchor phrases (under
every frame the cue allows) and returns a :class:`Verdict`: the set of referents whose
assignment holds, whether any reading fell in a dead zone, and whether a phrase has no
object at all.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Iterable, Mapping, Sequence

import numpy as np

from ..sim.types import EXTERNAL_EYE, EXTERNAL_TARGET, ObjectSpec
from .episodes import Phrase, Step

HOLDS, UNCLEAR, FAILS = 1, 0, -1

DIRECTIONAL = ("left_of", "right_of", "in_front_of", "behind")
PROXIMITY = ("next_to", "near")
SUPERLATIVE = ("closest_to", "farthest_from")

#: Frames the rules know: the robot base and the external camera (no user pose is tracked,
#: so a human-view cue reads in the external camera frame, as in the paper).
ROBOT_FRAME = "robot"
CAMERA_FRAME = "external"


@dataclass(frozen=True)
class RuleConfig:
    """Margins of the crisp rules (metres; see the module docstring).

    touch_max 0.04: "next to" holds below this surface gap. apart_min 0.12: clearly not
    next to above it. direction_min 0.06: a directional relation needs this axial offset.
    direction_fail 0.01: at or below this axial offset it clearly fails.
    superlative_margin 0.08: a superlative's winner beats the runner-up by this much.
    fit_ratio 0.85 / fit_fail 0.95: "in" holds / fails at these size ratios.
    tie_tolerance 0.015: hard-negative answers are equally valid when their rule metrics
    differ by at most this.
    """

    touch_max: float = 0.04
    apart_min: float = 0.12
    direction_min: float = 0.06
    direction_fail: float = 0.01
    superlative_margin: float = 0.08
    fit_ratio: float = 0.85
    fit_fail: float = 0.95
    tie_tolerance: float = 0.015


# ----------------------------------------------------------------------------------------
# Geometry (independent of refguard.graph)
# ----------------------------------------------------------------------------------------

def footprint(spec: ObjectSpec, xy=None) -> np.ndarray:
    """Corners (4, 2) of the object's oriented footprint, counter-clockwise."""
    if xy is None:
        return _footprint_cached(spec.position[0], spec.position[1], spec.yaw, spec.size[0], spec.size[1])
    return _footprint(float(xy[0]), float(xy[1]), spec.yaw, spec.size[0], spec.size[1])


@lru_cache(maxsize=4096)
def _footprint_cached(cx: float, cy: float, yaw: float, sx: float, sy: float) -> np.ndarray:
    P = _footprint(cx, cy, yaw, sx, sy)
    P.setflags(write=False)
    return P


def _footprint(cx: float, cy: float, yaw: float, sx: float, sy: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    hx, hy = sx / 2, sy / 2
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    return local @ np.array([[c, s], [-s, c]]) + np.array([cx, cy])


_NEXT = np.array([1, 2, 3, 0])


def _edges(P: np.ndarray) -> np.ndarray:
    return (P[_NEXT] if len(P) == 4 else np.roll(P, -1, axis=0)) - P


def _separated(P: np.ndarray, Q: np.ndarray) -> bool:
    """True when an edge normal of P or Q separates the two convex polygons."""
    E = np.concatenate([_edges(P), _edges(Q)])
    N = np.stack([-E[:, 1], E[:, 0]], axis=1)
    a, b = P @ N.T, Q @ N.T
    return bool(np.any((a.max(axis=0) < b.min(axis=0)) | (b.max(axis=0) < a.min(axis=0))))


def _points_to_edges(pts: np.ndarray, poly: np.ndarray) -> float:
    """Smallest distance from any of ``pts`` to any edge of ``poly``."""
    A = poly
    AB = _edges(poly)
    AP = pts[:, None, :] - A[None, :, :]
    t = np.clip((AP * AB[None]).sum(-1) / np.maximum((AB * AB).sum(-1), 1e-18)[None], 0.0, 1.0)
    d = AP - t[..., None] * AB[None]
    return float(np.sqrt((d * d).sum(-1)).min())


def polygon_distance(P: np.ndarray, Q: np.ndarray) -> float:
    """Euclidean distance between two convex polygons (0 when they touch or overlap):
    the smallest vertex-to-edge distance either way when a separating axis exists."""
    if not _separated(P, Q):
        return 0.0
    return min(_points_to_edges(P, Q), _points_to_edges(Q, P))


def z_range(spec: ObjectSpec) -> tuple[float, float]:
    return spec.position[2] - spec.size[2] / 2, spec.position[2] + spec.size[2] / 2


def surface_gap(a: ObjectSpec, b: ObjectSpec) -> float:
    """3D surface gap: sqrt(g_xy^2 + g_z^2), g_xy the footprint distance, g_z the gap
    between the two z intervals."""
    gxy = polygon_distance(footprint(a), footprint(b))
    a0, a1 = z_range(a)
    b0, b1 = z_range(b)
    gz = max(0.0, b0 - a1, a0 - b1)
    return math.hypot(gxy, gz)


def _poly_area(P: np.ndarray) -> float:
    x, y = P[:, 0], P[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def _clip(subject: np.ndarray, clip: np.ndarray) -> np.ndarray:
    """Sutherland-Hodgman clip of a convex polygon by a convex (counter-clockwise) one."""
    out = [p for p in subject]
    for k in range(len(clip)):
        a, b = clip[k], clip[(k + 1) % len(clip)]
        inp, out = out, []
        if not inp:
            break
        side = lambda p: (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])  # noqa: E731
        for i in range(len(inp)):
            p, q = inp[i], inp[(i + 1) % len(inp)]
            sp, sq = side(p), side(q)
            if sp >= 0:
                out.append(p)
            if (sp >= 0) != (sq >= 0):
                t = sp / (sp - sq)
                out.append(p + t * (q - p))
    return np.array(out) if out else np.zeros((0, 2))


def overlap_fraction(a: ObjectSpec, b: ObjectSpec) -> float:
    """Fraction of a's footprint area that lies over b's footprint."""
    P = _clip(footprint(a), footprint(b))
    if len(P) < 3:
        return 0.0
    return _poly_area(P) / max(spec_area(a), 1e-12)


def spec_area(spec: ObjectSpec) -> float:
    return spec.size[0] * spec.size[1]


def rests_in_or_on(a: ObjectSpec, b: ObjectSpec) -> bool:
    """a sits in or on b: more than half of a's footprint is over b and a's bottom is above
    b's bottom."""
    return overlap_fraction(a, b) > 0.5 and z_range(a)[0] > z_range(b)[0] + 0.002


def _touching(contacts, a: str, b: str) -> bool:
    return (a, b) in contacts or (b, a) in contacts


def _centre_over(a, b, inset: float = 0.0) -> bool:
    """a's box centre lies over b's footprint (b's box, at b's yaw) shrunk by ``inset``."""
    c, s = math.cos(b.yaw), math.sin(b.yaw)
    dx, dy = a.position[0] - b.position[0], a.position[1] - b.position[1]
    return (abs(c * dx + s * dy) <= b.size[0] / 2 - inset) and (abs(-s * dx + c * dy) <= b.size[1] / 2 - inset)


#: How far inside a receptacle's footprint the centre of an object resting in it lies at
#: least (m): past the wall, so an object leaning on the outside of the wall is not in.
IN_INSET = 0.01


def rests_within(a, b, contacts=None, others: Sequence = (), *, _depth: int = 1) -> bool:
    """a rests in (or on) b, decided from contact with b and a's pose, so a tipped or rolled
    object counts: a's box centre lies over b's footprint at least :data:`IN_INSET` inside
    its edges and below b's top + a's half height, and a touches b -- or touches another
    object of ``others`` that itself rests within b (a second fruit on the first in a bowl).
    A contact of a with the table does not undo it (a long object poking past a low rim, a
    thin part through a thin floor); leaning on b from outside does not count, the centre is
    then outside. ``contacts``: the touching pairs of the true world
    (``Scene.extra["contacts"]``; the table is ``"table"``); without them (an environment
    without contact physics) the pose rule :func:`rests_in_or_on` decides."""
    if contacts is None:
        return rests_in_or_on(a, b)
    pairs = {tuple(p) for p in contacts}
    if not _centre_over(a, b, IN_INSET):
        return False
    if a.position[2] > b.position[2] + b.size[2] / 2 + a.size[2] / 2 + 0.005:
        return False
    if _touching(pairs, a.id, b.id):
        return True
    if _depth <= 0:
        return False
    return any(o.id not in (a.id, b.id) and _touching(pairs, a.id, o.id)
               and rests_within(o, b, contacts, (), _depth=_depth - 1) for o in others)


def frame_axes(frame: str) -> tuple[np.ndarray, np.ndarray]:
    """(right, forward) unit 2-vectors of a viewer frame in the world plane.

    robot: forward +x, right -y. external: forward is the camera's viewing direction
    projected on the table (from ``EXTERNAL_EYE`` to ``EXTERNAL_TARGET``); right is forward
    turned by -90 degrees.
    """
    if frame == ROBOT_FRAME:
        return np.array([0.0, -1.0]), np.array([1.0, 0.0])
    if frame == CAMERA_FRAME:
        f = np.array(EXTERNAL_TARGET[:2], dtype=float) - np.array(EXTERNAL_EYE[:2], dtype=float)
        f /= np.linalg.norm(f)
        return np.array([f[1], -f[0]]), f
    raise ValueError(f"frame: unknown frame {frame!r}")


def frame_for_cue(cue: str) -> str | None:
    """The frame an explicit cue names (no user pose: user -> the external camera)."""
    return {"robot": ROBOT_FRAME, "user": CAMERA_FRAME, "camera": CAMERA_FRAME}.get(cue)


def frames_for(step: Step) -> tuple[str, ...]:
    """Frames a step is read in: its cue's frame; both viewer frames when a directional
    relation has no cue; the robot frame (immaterial) when nothing is directional."""
    if not any(c.relation in DIRECTIONAL for c in step.clauses):
        return (ROBOT_FRAME,)
    f = frame_for_cue(step.cue)
    return (f,) if f else (ROBOT_FRAME, CAMERA_FRAME)


# ----------------------------------------------------------------------------------------
# Predicates
# ----------------------------------------------------------------------------------------

def proximity(a: ObjectSpec, b: ObjectSpec, cfg: RuleConfig = RuleConfig()) -> tuple[int, float]:
    """(truth, gap) of next_to / near."""
    if rests_in_or_on(a, b) or rests_in_or_on(b, a):
        return FAILS, 0.0
    g = surface_gap(a, b)
    if g < cfg.touch_max:
        return HOLDS, g
    if g > cfg.apart_min:
        return FAILS, g
    return UNCLEAR, g


def direction(relation: str, a: ObjectSpec, b: ObjectSpec, frame: str, cfg: RuleConfig = RuleConfig(),
              *, a_xy=None) -> tuple[int, float]:
    """(truth, axial offset u) of a directional relation of a to b in ``frame``."""
    right, fwd = frame_axes(frame)
    pa = np.array(a.position[:2] if a_xy is None else a_xy, dtype=float)
    d = pa - np.array(b.position[:2], dtype=float)
    r, f = float(d @ right), float(d @ fwd)
    u, v = {"left_of": (-r, f), "right_of": (r, f), "in_front_of": (-f, r), "behind": (f, r)}[relation]
    if u >= cfg.direction_min and abs(v) <= u:
        return HOLDS, u
    if u <= cfg.direction_fail or abs(v) >= 3.0 * u:
        return FAILS, u
    return UNCLEAR, u


def fits_in(a: ObjectSpec, c: ObjectSpec, cfg: RuleConfig = RuleConfig()) -> int:
    """"in": c is a receptacle and a's smaller side is at most fit_ratio of c's."""
    if not c.receptacle:
        return FAILS
    ratio = min(a.size[0], a.size[1]) / max(min(c.size[0], c.size[1]), 1e-9)
    if ratio <= cfg.fit_ratio:
        return HOLDS
    return FAILS if ratio > cfg.fit_fail else UNCLEAR


def supports(a: ObjectSpec, s: ObjectSpec) -> int:
    """"on": the support's footprint is at least the object's."""
    return HOLDS if spec_area(s) >= spec_area(a) else FAILS


def between(a: ObjectSpec, b1: ObjectSpec, b2: ObjectSpec, cfg: RuleConfig = RuleConfig()) -> int:
    p = np.array(a.position[:2])
    p1, p2 = np.array(b1.position[:2]), np.array(b2.position[:2])
    seg = p2 - p1
    L2 = float(seg @ seg)
    if L2 < 1e-9:
        return FAILS
    t = float((p - p1) @ seg / L2)
    dist = float(np.linalg.norm(p - (p1 + t * seg)))
    if 0.2 <= t <= 0.8 and dist <= cfg.touch_max:
        return HOLDS
    if t < 0.0 or t > 1.0 or dist >= cfg.apart_min:
        return FAILS
    return UNCLEAR


# ----------------------------------------------------------------------------------------
# Evaluation of a whole step
# ----------------------------------------------------------------------------------------

def matches(spec: ObjectSpec, phrase: Phrase) -> bool:
    """Exact catalogue category and, when the phrase names one, exact colour."""
    return spec.category == phrase.category and (phrase.color is None or spec.color == phrase.color)


@dataclass(frozen=True)
class Verdict:
    """What a step means in a layout under the crisp rules.

    ``by_frame``: frame -> referents whose whole assignment holds (pick: the target; place:
    the destination). ``moved``: the objects those assignments move. ``unclear``: some
    assignment fell in a dead zone. ``missing``: ``missing-target`` / ``missing-anchor``
    when a phrase names no object. ``strength``: per answer the smallest sum of rule
    metrics over its holding assignments (gaps; minus axial offsets), for the tie test.
    """

    by_frame: tuple[tuple[str, frozenset[str]], ...]
    moved: frozenset[str]
    unclear: bool
    missing: str | None
    strength: tuple[tuple[str, float], ...] = ()
    assignments: tuple[tuple[str, ...], ...] = ()

    @property
    def anchors(self) -> tuple[str | None, ...]:
        """Per clause, the anchor every holding assignment uses (None where they differ)."""
        if not self.assignments:
            return ()
        n = len(self.assignments[0]) - 1
        out = []
        for k in range(n):
            ids = {a[k + 1] for a in self.assignments}
            out.append(next(iter(ids)) if len(ids) == 1 else None)
        return tuple(out)

    @property
    def answers(self) -> frozenset[str]:
        out: set[str] = set()
        for _, s in self.by_frame:
            out |= s
        return frozenset(out)

    @property
    def solvable(self) -> bool:
        """Exactly one referent (and one moved object), no dead-zone reading, nothing missing."""
        return self.missing is None and not self.unclear and len(self.answers) == 1 and len(self.moved) == 1

    @property
    def answer(self) -> str:
        if not self.solvable:
            raise ValueError("the step has no unique answer")
        return next(iter(self.answers))

    @property
    def moved_answer(self) -> str:
        return next(iter(self.moved))

    def tied(self, tolerance: float) -> bool:
        vals = sorted(v for _, v in self.strength)
        return len(vals) >= 2 and vals[1] - vals[0] <= tolerance

    def ambiguous(self, tolerance: float = RuleConfig().tie_tolerance) -> bool:
        """A hard negative: a phrase names nothing, or >= 2 referents are equally valid."""
        if self.missing is not None:
            return True
        return len(self.answers) >= 2 and self.tied(tolerance)


def evaluate(step: Step, objects: Sequence[ObjectSpec] | Mapping[str, ObjectSpec], *,
             held: str | None = None, config: RuleConfig = RuleConfig()) -> Verdict:
    """Read ``step`` in the layout ``objects`` (``held`` is the id in the gripper)."""
    objs = list(objects.values()) if isinstance(objects, Mapping) else list(objects)
    by_id = {o.id: o for o in objs}
    on_table = [o for o in objs if o.id != held]
    frames = frames_for(step)
    empty: tuple[tuple[str, frozenset[str]], ...] = tuple((f, frozenset()) for f in frames)

    # candidates per variable: 0 = target, k+1 = clause k's anchor
    if step.target.held:
        if held is None:
            return Verdict(empty, frozenset(), False, "missing-target")
        t_cands = [by_id[held]]
    else:
        t_cands = [o for o in on_table if matches(o, step.target)]
        if step.action == "place" and held is not None and matches(by_id[held], step.target):
            t_cands = [by_id[held]]
        if not t_cands:
            return Verdict(empty, frozenset(), False, "missing-target")
        if step.action == "pick":
            t_cands = [o for o in t_cands if o.graspable]
            if not t_cands:
                return Verdict(empty, frozenset(), False, "infeasible")
    cands: list[list[ObjectSpec]] = [t_cands]
    for c in step.clauses:
        a = [o for o in on_table if matches(o, c.anchor)]
        if not a:
            return Verdict(empty, frozenset(), False, "missing-anchor")
        cands.append(a)

    between_k = [k for k, c in enumerate(step.clauses) if c.relation == "between"]
    ref_var = 1 if step.action == "place" else 0
    by_frame: dict[str, set[str]] = {f: set() for f in frames}
    moved: set[str] = set()
    strength: dict[str, float] = {}
    unclear = False
    holding: set[tuple[str, ...]] = set()
    for combo in itertools.product(*cands):
        if len({o.id for o in combo}) < len(combo):
            continue
        for f in frames:
            truth, metric = _assignment(step, combo, cands, f, between_k, config)
            if truth == UNCLEAR:
                unclear = True
            elif truth == HOLDS:
                rid = combo[ref_var].id
                by_frame[f].add(rid)
                moved.add(combo[0].id)
                holding.add(tuple(o.id for o in combo))
                strength[rid] = min(strength.get(rid, math.inf), metric)
    return Verdict(tuple((f, frozenset(by_frame[f])) for f in frames), frozenset(moved), unclear, None,
                   tuple(sorted(strength.items())), tuple(sorted(holding)))


def _assignment(step: Step, combo, cands, frame: str, between_k: list[int],
                cfg: RuleConfig) -> tuple[int, float]:
    """Truth of one joint assignment (min over its clauses) and the sum of its metrics."""
    truth, metric = HOLDS, 0.0
    for k, c in enumerate(step.clauses):
        anchor = combo[k + 1]
        sv = 0 if c.relates == "target" else int(c.relates) + 1
        if step.action == "place" and c.relates == "target" and k > 0:
            sv = 1
        subject = combo[sv]
        if step.action == "place" and k == 0:
            if c.relation == "in":
                t = fits_in(subject, anchor, cfg)
            elif c.relation == "on":
                t = supports(subject, anchor)
            else:
                t = HOLDS  # next to / left of the destination: the motion makes it true
            m = 0.0
        elif c.relation in PROXIMITY:
            t, m = proximity(subject, anchor, cfg)
        elif c.relation in DIRECTIONAL:
            t, u = direction(c.relation, subject, anchor, frame, cfg)
            m = -u
        elif c.relation in SUPERLATIVE:
            t, m = _superlative(c.relation, subject, anchor, cands[sv], cfg)
        elif c.relation == "between":
            if k != between_k[0]:
                continue
            t = between(subject, combo[between_k[0] + 1], combo[between_k[1] + 1], cfg)
            m = 0.0
        elif c.relation == "in":
            t, m = (HOLDS if rests_in_or_on(subject, anchor) else FAILS), 0.0
        elif c.relation == "on":
            t, m = (HOLDS if rests_in_or_on(subject, anchor) else FAILS), 0.0
        else:
            raise ValueError(f"relation: the rules do not cover {c.relation!r}")
        truth = min(truth, t)
        metric += m
        if truth == FAILS:
            return FAILS, math.inf
    return truth, metric


def _superlative(relation: str, subject: ObjectSpec, anchor: ObjectSpec, rivals: Iterable[ObjectSpec],
                 cfg: RuleConfig) -> tuple[int, float]:
    g = surface_gap(subject, anchor)
    others = [surface_gap(r, anchor) for r in rivals if r.id not in (subject.id, anchor.id)]
    if not others:
        return HOLDS, g
    if relation == "closest_to":
        best = min(others)
        if g + cfg.superlative_margin <= best:
            return HOLDS, g
        return (FAILS, g) if g >= best + cfg.superlative_margin else (UNCLEAR, g)
    best = max(others)
    if g - cfg.superlative_margin >= best:
        return HOLDS, -g
    return (FAILS, -g) if g <= best - cfg.superlative_margin else (UNCLEAR, -g)


# ----------------------------------------------------------------------------------------
# The judge: did an executed primitive do what the user meant?
# ----------------------------------------------------------------------------------------

#: Primitive outcome classes the judge returns.
CORRECT, IDENTITY_SWITCH, LOW_LEVEL_FAILURE = "correct", "identity-switch", "low-level-failure"


def _rule_frame(frame: str | None) -> str:
    """A scene frame name as the rules' frame: the robot base, else the external camera
    (the rules track no user pose, so a user frame reads in the camera frame)."""
    return ROBOT_FRAME if frame in (None, ROBOT_FRAME) else CAMERA_FRAME


def place_holds(relation: str, a, b, frame: str | None = None, cfg: RuleConfig = RuleConfig(), *,
                contacts=None, others: Sequence = ()) -> bool:
    """The crisp goal test of a place: ``a`` (the placed object, at rest) stands in
    ``relation`` to ``b``. in: b is a receptacle and a rests within it (:func:`rests_within`:
    contact with b and a's pose when ``contacts`` are known, else the pose rule); on: a rests
    within b's footprint the same way; directional: :func:`direction` holds in ``frame``;
    next_to / near and the rest (closest to, farthest from, between: "put it by the
    anchor"): :func:`proximity` holds."""
    if relation == "in":
        return bool(b.receptacle) and rests_within(a, b, contacts, others)
    if relation == "on":
        return rests_within(a, b, contacts, others)
    if relation in DIRECTIONAL:
        return direction(relation, a, b, _rule_frame(frame), cfg)[0] == HOLDS
    return proximity(a, b, cfg)[0] == HOLDS


def judge(action: str, relation: str | None, intent, before, after, cfg: RuleConfig = RuleConfig()) -> str:
    """The one success judge of an executed primitive, on the environment's ground truth.

    ``before`` / ``after``: the true scenes (:class:`~refguard.scene.Scene`, ids are the
    world's) just before the primitive's last motion and after the world has settled;
    ``intent``: what the user meant (``target``: the object to move; ``referent``: pick:
    the target, place: the destination; ``goal_frame`` / ``frame``: the frame a directional
    goal is read in). Nothing the grounder or the executor
    reports is read.

    pick: the object in the gripper afterwards is the intended target -> ``correct``; another
    object -> ``identity-switch``; nothing -> ``low-level-failure``.
    place: the object held before the motion must have been released (else
    ``low-level-failure``) and be the intended one (else ``identity-switch``); then
    :func:`place_holds` with the intended destination -> ``correct`` (in / on from the
    world's contacts, ``after.extra["contacts"]``, and the object's pose when the
    environment reports contacts, else from the pose alone); else it holds with
    another object (in / on: rests in or on any other object; otherwise another object of
    the destination's category) -> ``identity-switch``; else ``low-level-failure``.
    """
    if action == "pick":
        if after.held is None:
            return LOW_LEVEL_FAILURE
        return CORRECT if after.held == intent.target else IDENTITY_SWITCH
    placed = before.held
    now = {o.id: o for o in after.objects}
    if placed is None or after.held == placed or placed not in now:
        return LOW_LEVEL_FAILURE
    if intent.target is not None and placed != intent.target:
        return IDENTITY_SWITCH
    rel = relation or "near"
    a = now[placed]
    want = intent.referent
    frame = getattr(intent, "goal_frame", None) or intent.frame
    contacts = (getattr(after, "extra", None) or {}).get("contacts")
    if want in now and place_holds(rel, a, now[want], frame, cfg, contacts=contacts, others=after.objects):
        return CORRECT
    cat = now[want].category if want in now else None
    for o in after.objects:
        if o.id in (placed, want):
            continue
        if rel in ("in", "on"):
            if rests_within(a, o, contacts, after.objects):
                return IDENTITY_SWITCH
        elif o.category == cat and place_holds(rel, a, o, frame, cfg):
            return IDENTITY_SWITCH
    return LOW_LEVEL_FAILURE

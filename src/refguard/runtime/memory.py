"""Scene memory across observations: matching by pose and category, memory-backed nodes.

Node identities in an observation are local to it (paper Section II-C); the runtime keeps
*tracks* only to bridge successive observations:

- each new observation's detections are matched to the current tracks by minimum-cost
  assignment (Hungarian) on horizontal distance, among category- and colour-compatible
  pairs within a gate (``gate``; ``expected_gate`` around the expected pose of an object
  the robot has just placed);
- a matched track takes the new detection's estimate (memory is overridden once the
  object is re-detected);
- an unmatched track is kept as a **memory node** (``memory=True``) with confidence
  ``c * decay^k`` after k missed observations, unless (a) another detection now occupies
  its footprint, (b) the observation's cameras should have seen it (predicted visibility
  >= ``absent_visibility`` given the current detections as occluders) ``absent_after``
  times in a row, or (c) it was missed ``max_missed`` times: then it is dropped;
- a track the cameras should have seen, missing where it was while an unexplained
  detection of the same kind appeared elsewhere, has **moved**: the track continues with
  that detection (second assignment pass without a gate);
- an unmatched detection starts a new track (its observation id, or a fresh one when
  that id is taken);
- the picked object becomes an **in-gripper memory node** (``held``) and is not matched
  to table detections; after a place it is expected near the goal pose.

The grounder consumes :meth:`SceneMemory.scene`; it re-grounds every time, so tracks are
bookkeeping, never a locked binding.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..evidence import Matcher, default_matcher
from ..scene import Camera, ObjectNode, Scene, UserPose
from .motion import point_box_distance
from .visibility import visibility

log = logging.getLogger(__name__)

_BIG = 1e6


@dataclass(frozen=True)
class MemoryConfig:
    """Matching and forgetting.

    gate: largest horizontal distance (m) at which a detection continues a track.
    expected_gate: the same around an object's expected pose after a place.
    category_min: smallest category score (lexicon matcher) for a compatible pair.
    color_min: smallest colour score when both sides state a colour.
    decay: confidence factor per missed observation of a memory node.
    max_missed: a track missed this many times in a row is dropped.
    absent_visibility / absent_after: a track the cameras should have seen this well
    (predicted visibility) is dropped after ``absent_after`` such misses in a row, unless
    a compatible unexplained detection elsewhere shows that it moved.
    """

    gate: float = 0.06
    expected_gate: float = 0.12
    category_min: float = 0.35
    color_min: float = 0.2
    decay: float = 0.6
    max_missed: int = 3
    absent_visibility: float = 0.6
    absent_after: int = 2


def compatible(a: ObjectNode, b: ObjectNode, *, matcher: Matcher | None = None,
               config: MemoryConfig = MemoryConfig()) -> bool:
    """Same kind of object: category score >= category_min (either way round) and, when
    both state a colour, colour score >= color_min."""
    m = matcher or default_matcher()
    if a.category != b.category:
        s = max(m.category_score(a.category, b.category), m.category_score(b.category, a.category))
        if s < config.category_min:
            return False
    ca, cb = a.attr("color"), b.attr("color")
    if ca is not None and cb is not None and ca != cb:
        if m.attribute_score("color", ca, cb) < config.color_min:
            return False
    return True


def match_nodes(prev: Sequence[ObjectNode], new: Sequence[ObjectNode], *, gates: Sequence[float] | None = None,
                expected: Sequence[tuple[float, float] | None] | None = None,
                matcher: Matcher | None = None, config: MemoryConfig = MemoryConfig()) -> dict[int, int]:
    """Minimum-cost assignment prev[i] -> new[j] (indices), cost = horizontal distance
    from prev[i]'s (expected) position to new[j], among compatible pairs within the gate."""
    P, N = len(prev), len(new)
    if P == 0 or N == 0:
        return {}
    cost = np.full((P, N), _BIG)
    for i, a in enumerate(prev):
        exp_i = expected[i] if expected is not None else None
        ref = exp_i if exp_i is not None else a.position[:2]
        gate = gates[i] if gates is not None else config.gate
        for j, b in enumerate(new):
            d = math.hypot(ref[0] - b.position[0], ref[1] - b.position[1])
            if d <= gate and compatible(a, b, matcher=matcher, config=config):
                cost[i, j] = d
    rows, cols = linear_sum_assignment(cost)
    return {int(i): int(j) for i, j in zip(rows, cols) if cost[i, j] < _BIG}


@dataclass
class Track:
    """One remembered object (mutable: the runtime's memory is inherently stateful)."""

    id: str
    node: ObjectNode
    missed: int = 0
    visible_misses: int = 0
    held: bool = False
    expected: tuple[float, float, float] | None = None
    base_confidence: float = 1.0


@dataclass(frozen=True)
class UpdateReport:
    """What one :meth:`SceneMemory.update` did: observation id -> track id for matched and
    new detections, the tracks kept as memory nodes, and the tracks dropped (with why)."""

    matched: tuple[tuple[str, str], ...]
    new: tuple[tuple[str, str], ...]
    memory: tuple[str, ...]
    dropped: tuple[tuple[str, str], ...]

    @property
    def mapping(self) -> dict[str, str]:
        return dict(self.matched + self.new)

    def to_json(self) -> dict:
        return {"matched": {a: b for a, b in self.matched}, "new": {a: b for a, b in self.new},
                "memory": list(self.memory), "dropped": {a: b for a, b in self.dropped}}


class SceneMemory:
    """Tracks over observations; :meth:`scene` is what the grounder sees."""

    def __init__(self, *, config: MemoryConfig = MemoryConfig(), matcher: Matcher | None = None):
        self.config = config
        self.matcher = matcher
        self.tracks: dict[str, Track] = {}
        self._cameras: tuple[Camera, ...] = ()
        self._user: UserPose | None = None
        self.updates = 0

    # ------------------------------------------------------------------ queries
    @property
    def held(self) -> str | None:
        for t in self.tracks.values():
            if t.held:
                return t.id
        return None

    def scene(self) -> Scene:
        """The fused scene: latest estimates, memory nodes flagged, the held object."""
        objs = []
        for t in self.tracks.values():
            n = t.node
            if t.held:
                n = replace(n, memory=True)
            elif t.missed > 0:
                n = replace(n, memory=True, confidence=float(t.base_confidence * self.config.decay ** t.missed))
            else:
                n = replace(n, memory=False)
            objs.append(n)
        return Scene(objects=tuple(objs), cameras=self._cameras, user=self._user, held=self.held)

    # ------------------------------------------------------------------ updates
    def update(self, obs: Scene) -> UpdateReport:
        """Fuse one observation (see the module docstring)."""
        self.updates += 1
        cfg = self.config
        self._cameras = obs.cameras
        self._user = obs.user
        held_id = self.held
        table_tracks = [t for t in self.tracks.values() if not t.held]
        dets = [o for o in obs.objects if o.id != obs.held]
        # an observation that reports the held object (in the gripper) refreshes it
        if obs.held is not None and held_id is not None:
            hn = obs.get(obs.held)
            self.tracks[held_id].node = replace(hn, id=held_id)
        gates = [cfg.expected_gate if t.expected is not None else cfg.gate for t in table_tracks]
        expected = [t.expected[:2] if t.expected is not None else None for t in table_tracks]
        m = match_nodes([t.node for t in table_tracks], dets, gates=gates, expected=expected,
                        matcher=self.matcher, config=cfg)
        matched, new, kept, dropped = [], [], [], []
        used = set(m.values())
        for i, t in enumerate(table_tracks):
            t.expected = None
            if i in m:
                d = dets[m[i]]
                t.node = replace(d, id=t.id)
                t.missed = t.visible_misses = 0
                t.base_confidence = d.confidence
                matched.append((d.id, t.id))
        unmatched_tracks = [t for i, t in enumerate(table_tracks) if i not in m]
        if unmatched_tracks:
            pred = self._predicted_visibility(unmatched_tracks, dets, obs)
            C = np.array([d.position[:2] for d in dets]).reshape(-1, 2)
            H = np.array([d.size[:2] for d in dets]).reshape(-1, 2) / 2
            Y = np.array([d.yaw for d in dets])
            free = [j for j in range(len(dets)) if j not in used]
            visible_gone: list[tuple[Track, float]] = []
            for t, v in zip(unmatched_tracks, pred):
                occupied = len(dets) > 0 and bool(
                    (point_box_distance(np.array(t.node.position[:2]), C, H, Y) < -0.005).any())
                if occupied:
                    dropped.append((t.id, "another object occupies its place"))
                    del self.tracks[t.id]
                elif v >= cfg.absent_visibility:
                    visible_gone.append((t, v))
                elif t.missed + 1 >= cfg.max_missed:
                    dropped.append((t.id, f"missed {t.missed + 1} times"))
                    del self.tracks[t.id]
                else:
                    self._miss(t, visible=False)
                    kept.append(t.id)
            # an object that should have been seen where it was, while an unexplained
            # detection of the same kind appeared elsewhere, has moved: continue its track
            if visible_gone and free:
                mm = match_nodes([t.node for t, _ in visible_gone], [dets[j] for j in free],
                                 gates=[math.inf] * len(visible_gone), matcher=self.matcher, config=cfg)
                for i, jj in sorted(mm.items()):
                    t = visible_gone[i][0]
                    d = dets[free[jj]]
                    t.node = replace(d, id=t.id)
                    t.missed = t.visible_misses = 0
                    t.base_confidence = d.confidence
                    used.add(free[jj])
                    matched.append((d.id, t.id))
                visible_gone = [x for i, x in enumerate(visible_gone) if i not in mm]
            for t, v in visible_gone:
                if t.visible_misses + 1 >= cfg.absent_after:
                    dropped.append((t.id, f"not detected although predicted visible ({v:.2f}), "
                                          f"{t.visible_misses + 1} times"))
                    del self.tracks[t.id]
                else:
                    self._miss(t, visible=True)
                    kept.append(t.id)
        for j, d in enumerate(dets):
            if j in used:
                continue
            tid = self._fresh_id(d.id)
            self.tracks[tid] = Track(tid, replace(d, id=tid), base_confidence=d.confidence)
            new.append((d.id, tid))
        report = UpdateReport(tuple(matched), tuple(new), tuple(kept), tuple(dropped))
        log.debug("memory update %d: %s", self.updates, report.to_json())
        return report

    def _miss(self, t: Track, *, visible: bool) -> None:
        if t.missed == 0:
            t.base_confidence = t.node.confidence
        t.missed += 1
        if visible:
            t.visible_misses += 1

    def _fresh_id(self, want: str) -> str:
        if want not in self.tracks:
            return want
        k = 2
        while f"{want}~{k}" in self.tracks:
            k += 1
        return f"{want}~{k}"

    def _predicted_visibility(self, tracks: Sequence[Track], dets: Sequence[ObjectNode], obs: Scene) -> list[float]:
        """Best predicted visibility of each track in the observation's cameras, with the
        current detections as occluders."""
        if not obs.cameras:
            return [0.0] * len(tracks)
        out = []
        for t in tracks:
            objs = list(dets) + [t.node]
            best = 0.0
            for c in obs.cameras:
                v = visibility(objs, c.world_from_camera, c.intrinsics)[-1]
                best = max(best, float(v))
            out.append(best)
        return out

    # ------------------------------------------------------------------ motion effects
    def mark_picked(self, track_id: str, gripper_position: tuple[float, float, float] | None = None) -> None:
        """The picked object becomes the in-gripper memory node."""
        for t in self.tracks.values():
            t.held = False
        t = self.tracks[track_id]
        t.held = True
        t.missed = 0
        if gripper_position is not None:
            gx, gy, gz = (float(v) for v in gripper_position)
            t.node = replace(t.node, position=(gx, gy, gz))

    def mark_placed(self, track_id: str, position: tuple[float, float, float], yaw: float | None = None) -> None:
        """The released object is expected near ``position`` (matched there next time)."""
        t = self.tracks[track_id]
        t.held = False
        px, py, pz = (float(v) for v in position)
        t.expected = (px, py, pz)
        t.node = replace(t.node, position=t.expected, yaw=t.node.yaw if yaw is None else float(yaw))

    def release(self) -> None:
        """The gripper is empty (a failed grasp or place)."""
        for t in self.tracks.values():
            t.held = False

    def to_json(self) -> dict:
        return {"tracks": [{"id": t.id, "category": t.node.category, "missed": t.missed, "held": t.held,
                            "position": [round(v, 4) for v in t.node.position]} for t in self.tracks.values()]}

"""Choosing where to look when the decision is ``reobserve``.

The focus set is what the decision depends on: the referent belief B_T(i) over the top
candidates, half that weight on each anchor variable's marginal, and, when the table is
empty (nothing to weigh), every object equally. For a candidate wrist viewpoint v with
predicted visibility nu_v(i) (geometry of the perceived boxes, memory nodes included,
:func:`refguard.runtime.visibility.visibility`), the expected visibility gain is

    gain(v) = sum_i w_i * max(0, nu_v(i) - nu_now(i))

with nu_now the visibility the current scene reports (0 for a memory node). Viewpoints
already used in this primitive count half; the best viewpoint wins, ties by order.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ..contract import TaskContract
from ..scene import Scene
from .env import WRIST_INTRINSICS, Viewpoint
from .visibility import visibility


@dataclass(frozen=True)
class ViewChoice:
    viewpoint: Viewpoint
    gain: float
    scores: tuple[tuple[str, float], ...]

    def to_json(self) -> dict:
        return {"viewpoint": self.viewpoint.to_json(), "gain": round(self.gain, 4),
                "scores": {k: round(v, 4) for k, v in self.scores}}


def focus_weights(contract: TaskContract | None, scene: Scene) -> dict[str, float]:
    """w_i over object ids (module docstring)."""
    w: dict[str, float] = {}
    t = contract.table if contract is not None else None
    if t is not None and t.valid:
        for oid, p in t.marginal(t.referent_var).items():
            w[oid] = w.get(oid, 0.0) + p
        for v in range(len(t.variables)):
            if v == t.referent_var or v == 0 and t.query.action == "place":
                continue
            for oid, p in t.marginal(v).items():
                w[oid] = w.get(oid, 0.0) + 0.5 * p
    else:
        for o in scene.objects:
            if o.id != scene.held:
                w[o.id] = 1.0
    if scene.held is not None:
        w.pop(scene.held, None)
    return w


def choose_viewpoint(contract: TaskContract | None, scene: Scene, candidates: Sequence[Viewpoint], *,
                     visited: Sequence[str] = (), current: Viewpoint | None = None) -> ViewChoice | None:
    """The candidate viewpoint with the largest expected visibility gain."""
    if not candidates:
        return None
    w = focus_weights(contract, scene)
    table = [o for o in scene.objects if o.id != scene.held]
    ids = [o.id for o in table]
    now = np.array([0.0 if o.memory else o.visibility for o in table])
    wt = np.array([w.get(i, 0.0) for i in ids])
    scores = []
    for vp in candidates:
        if table:
            nu = visibility(table, vp.extrinsics(), WRIST_INTRINSICS)
            g = float((wt * np.maximum(0.0, nu - now)).sum())
        else:
            g = 0.0
        if vp.name in visited or (current is not None and vp.name == current.name):
            g *= 0.5
        scores.append((vp.name, g))
    gains = np.array([s for _, s in scores])
    # prefer a viewpoint not used yet when nothing is expected to improve
    if gains.max() <= 1e-9:
        fresh = [k for k, vp in enumerate(candidates) if vp.name not in visited
                 and (current is None or vp.name != current.name)]
        k = fresh[0] if fresh else 0
    else:
        k = int(np.argmax(gains))
    return ViewChoice(candidates[k], float(gains[k]), tuple(scores))

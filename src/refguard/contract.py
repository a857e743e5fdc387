"""The task contract T = (alpha, t_hat, H_t_hat, C, kappa, d, r_d) and clarification questions."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .frames import ROBOT, USER
from .hypotheses import HypothesisTable
from .language.query import PrimitiveQuery

RELATION_TEXT = {
    "near": "near", "next_to": "next to", "closest_to": "closest to", "farthest_from": "farthest from",
    "on": "on", "in": "in", "under": "under", "left_of": "left of", "right_of": "right of",
    "in_front_of": "in front of", "behind": "behind", "between": "between",
}


@dataclass(frozen=True)
class Hypothesis:
    """One row of the table as reported: target, anchors, frame, s_h, w_h."""

    target: str
    anchors: tuple[str, ...]
    frame: str
    score: float
    weight: float

    def to_json(self) -> dict[str, Any]:
        return {"target": self.target, "anchors": list(self.anchors), "frame": self.frame,
                "score": round(self.score, 4), "weight": round(self.weight, 4)}


@dataclass(frozen=True)
class Option:
    """One answer offered by a clarification question."""

    kind: str              # "target", "anchor" or "frame"
    value: str             # object id or frame name
    description: str
    anchor_index: int | None = None


@dataclass(frozen=True)
class TaskContract:
    action: str
    decision: str
    reason: str
    target: str | None
    referent: str | None
    kappa: float
    p1: float
    p2: float
    entropy: float
    belief: tuple[tuple[str, float], ...]
    hypotheses: tuple[Hypothesis, ...]
    constraints: tuple[str, ...]
    question: str | None = None
    options: tuple[Option, ...] = ()
    detail: str = ""
    query: PrimitiveQuery | None = field(default=None, compare=False, repr=False)
    table: HypothesisTable | None = field(default=None, compare=False, repr=False)
    strategy: str = "refguard"

    @property
    def executed(self) -> bool:
        return self.decision == "execute"

    @property
    def belief_dict(self) -> dict[str, float]:
        return dict(self.belief)

    def retained_rows(self) -> list[Hypothesis]:
        """H_t_hat: the rows that select the executed target/referent, for the planner."""
        if self.table is None or self.referent is None or not self.table.valid:
            return []
        t = self.table
        k = t.graph.index[self.referent]
        rows = np.flatnonzero(t.rows[:, t.referent_var] == k)
        rows = rows[np.argsort(-t.weight[rows], kind="stable")]
        return [_hyp(t, int(r)) for r in rows]

    def to_json(self) -> dict[str, Any]:
        return {
            "action": self.action, "decision": self.decision, "reason": self.reason,
            "target": self.target, "referent": self.referent,
            "kappa": round(self.kappa, 4), "p1": round(self.p1, 4), "p2": round(self.p2, 4),
            "entropy": round(self.entropy, 4),
            "belief": {k: round(v, 4) for k, v in self.belief},
            "hypotheses": [h.to_json() for h in self.hypotheses],
            "constraints": list(self.constraints),
            "question": self.question,
        }


def _hyp(t: HypothesisTable, r: int) -> Hypothesis:
    ids = t.row_ids(r)
    return Hypothesis(ids[0], ids[1:], t.frames[int(t.frame_idx[r])], float(t.score[r]), float(t.weight[r]))


def report_rows(t: HypothesisTable, k: int = 20) -> tuple[Hypothesis, ...]:
    """The k heaviest rows as :class:`Hypothesis` values (one bulk conversion, no per-row numpy)."""
    top = t.top_rows(k)
    ids = t.graph.ids
    frames = t.frames
    rows = t.rows[top].tolist()
    fr = t.frame_idx[top].tolist()
    sc = t.score[top].tolist()
    wt = t.weight[top].tolist()
    out = []
    for row, f, s_, w in zip(rows, fr, sc, wt):
        names = [ids[k] for k in row]
        out.append(Hypothesis(names[0], tuple(names[1:]), frames[f], s_, w))
    return tuple(out)


# ----------------------------------------------------------------------------------------
# Clarification questions
# ----------------------------------------------------------------------------------------

def frame_phrase(frame: str, scene=None) -> str:
    if frame == ROBOT:
        return "from the robot's view"
    if frame == USER:
        return "from your view"
    if frame == "external":
        return "from the camera's view"
    return f"from the {frame} camera's view"


def _describe_set(t: HypothesisTable, obj_idx: list[int]) -> list[str]:
    """Tell objects apart by where they are (robot's view) and their nearest landmark."""
    g = t.graph
    P = g.positions_in(ROBOT)[obj_idx]  # (right, forward)
    n = len(obj_idx)
    lat = P[:, 0]
    dep = P[:, 1]
    use_lateral = np.ptp(lat) >= np.ptp(dep)
    words: list[str] = []
    order = np.argsort(lat if use_lateral else dep)
    rank = np.empty(n, dtype=int)
    rank[order] = np.arange(n)
    for k in range(n):
        if use_lateral:
            pos = "on the left" if rank[k] == 0 else ("on the right" if rank[k] == n - 1 else "in the middle")
        else:
            pos = "at the front" if rank[k] == 0 else ("at the back" if rank[k] == n - 1 else "in the middle")
        words.append(pos)
    # nearest landmark of another category, to make the options concrete
    cats = {g.scene.objects[k].category for k in obj_idx}
    others = np.array([j for j in range(g.n) if g.scene.objects[j].category not in cats
                       and g.ids[j] != g.scene.held], dtype=int)
    marks: list[str] = [""] * n
    if others.size:
        G = g.gap_block(np.array(obj_idx), others)
        for k in range(n):
            j = int(np.argmin(G[k]))
            if G[k, j] < 0.15:
                marks[k] = f" near the {g.scene.objects[others[j]].category}"
    if len(set(marks)) == n:  # only a landmark that tells the options apart helps
        words = [w + m for w, m in zip(words, marks)]
    # same wording twice (e.g. two "middle"): fall back to ids
    if len(set(words)) < n:
        words = [f"{w} ({g.ids[oi]})" for w, oi in zip(words, obj_idx)]
    return words


def build_question(t: HypothesisTable, reason: str, ambiguous_var: str | int | None,
                   *, max_options: int = 3) -> tuple[str | None, tuple[Option, ...]]:
    """A plain-English question built from the reason code and what the top rows differ in."""
    if not t.valid or reason not in ("target-ambiguous", "anchor-ambiguous", "frame-ambiguous"):
        return None, ()
    q = t.query
    g = t.graph
    order = t.top_rows(t.n_rows if t.n_rows < 200 else 200)
    ref = t.referent_var
    if q.action == "place":
        what = f"Where should I put the {g.scene.objects[int(t.rows[order[0], 0])].category}"
    else:
        what = None
    if reason == "frame-ambiguous" and len(t.frames) > 1:
        seen: list[str] = []
        for r in order:
            f = t.frames[int(t.frame_idx[r])]
            if f not in seen:
                seen.append(f)
            if len(seen) == max_options:
                break
        if len(seen) < 2:
            seen = list(t.frames[:max_options])
        rel_words = [a for a in q.anchors if a.relation in RELATION_TEXT and a.relation in
                     ("left_of", "right_of", "in_front_of", "behind")]
        if rel_words:
            a = rel_words[0]
            core = f"{RELATION_TEXT[a.relation]} the {a.phrase.describe()}"
        elif q.anchor_free:
            core = {"leftmost": "on the left", "rightmost": "on the right", "frontmost": "at the front",
                    "backmost": "at the back", "middle": "in the middle"}.get(q.anchor_free[0], q.anchor_free[0])
        else:
            core = ""
        subject = q.target.describe() if q.action == "pick" else q.anchors[0].phrase.describe()
        phrases = [frame_phrase(f) for f in seen]
        body = f"the one {core} {phrases[0]}" + "".join(
            f", or {p}" if i == len(phrases) - 2 else f", {p}" for i, p in enumerate(phrases[1:]))
        text = f"Which {subject}: {body}?" if q.action == "pick" else \
            f"{what}: {q.anchors[0].relation.replace('_', ' ')} the {subject} {phrases[0]}" + "".join(
                f", or {p}" for p in phrases[1:]) + "?"
        return text, tuple(Option("frame", f, frame_phrase(f)) for f in seen)
    # object options: the variable the diagnosis named, else the first one the top rows split
    def options_of(v: int) -> list[int]:
        objs: list[int] = []
        for r in order:
            k = int(t.rows[r, v])
            if k not in objs:
                objs.append(k)
            if len(objs) == max_options:
                break
        return objs

    tried = [ambiguous_var] if isinstance(ambiguous_var, int) and not isinstance(ambiguous_var, bool) else []
    tried += [ref] + [v for v in range(len(t.variables)) if v != ref]
    var, objs = ref, []
    for v in tried:
        if 0 <= v < len(t.variables):
            objs = options_of(v)
            if len(objs) >= 2:
                var = v
                break
    if len(objs) < 2:
        return None, ()
    descs = _describe_set(t, objs)
    noun = g.scene.objects[objs[0]].category
    if var == 0:
        noun = q.target.describe() if not q.target.is_held_ref else noun
        kind, aidx = "target", None
    else:
        noun = q.anchors[var - 1].phrase.describe()
        kind, aidx = "anchor", var - 1
    listed = ", ".join(f"the one {d}" for d in descs[:-1]) + f", or the one {descs[-1]}"
    view = " (from the robot's view)" if any(w in " ".join(descs) for w in ("left", "right", "front", "back")) else ""
    if q.action == "place" and var == 1:
        text = f"Which {noun} should I put it {RELATION_TEXT.get(q.anchors[0].relation, 'at')}: {listed}{view}?"
    else:
        text = f"Which {noun} do you mean: {listed}{view}?"
    return text, tuple(Option(kind, g.ids[k], d, aidx) for k, d in zip(objs, descs))


def fallback_question(t: HypothesisTable) -> str:
    """A question for a split the options cannot name (every top row has the same objects)."""
    q = t.query
    subject = q.target.describe() if q.action == "pick" or not q.target.is_held_ref else q.anchors[0].phrase.describe()
    return f"I am not sure which {subject} you mean. Could you describe it another way?"


def stand_in_question(t: HypothesisTable, var: int, obj: int) -> tuple[str, tuple[Option, ...]]:
    """"I see no mug. Do you mean the cup?" when only a look-alike fills a phrase."""
    q = t.query
    phrase = q.target if var == 0 else q.anchors[var - 1].phrase
    o = t.graph.scene.objects[obj]
    colour = o.attr("color")
    name = f"{colour} {o.category}" if colour else o.category
    kind, aidx = ("target", None) if var == 0 else ("anchor", var - 1)
    return (f"I see no {phrase.describe()}. Do you mean the {name} ({o.id})?",
            (Option(kind, o.id, f"the {name}", aidx),))

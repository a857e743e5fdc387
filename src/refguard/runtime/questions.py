"""Choosing the clarification question by expected reduction of the referent entropy.

Every candidate question partitions the rows of the hypothesis table by what its answer
would say: the frame (a frame question), the object of one variable (a which-target or
which-anchor question, options from :func:`refguard.contract.build_question`), an
attribute value of the referent ("the red one or the yellow one?"), or the landmark the
referent is near (a relation question: "the one near the plate or the one near the
bowl?"). With w_h the row weights, ref(h) the referent of row h and A the answer,

    P(A = a)     = sum_{h in a} w_h                       (the answer is truthful)
    H(B_T | a)   = entropy of the referent marginal over the rows consistent with a
    gain(Q)      = H(B_T) - sum_a P(a) H(B_T | a)

where "consistent with a" is membership of a's cell; rows whose object has no value for
the attribute asked about stay consistent with every answer (a missing attribute is never
a mismatch), and rows outside the offered options form a "none of these" cell. The
question with the largest gain is asked; ties go to the kind the diagnosis named, then to
fewer options.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..contract import Option, TaskContract, build_question
from ..hypotheses import HypothesisTable

KINDS = ("frame", "target", "anchor", "attribute", "relation")
_REASON_KIND = {"frame-ambiguous": "frame", "target-ambiguous": "target", "anchor-ambiguous": "anchor"}
ATTRIBUTE_KEYS = ("color", "size", "material")


@dataclass(frozen=True)
class Question:
    """A clarification question with the options it names.

    ``kind``: ``frame``, ``target``, ``anchor``, ``attribute`` or ``relation``. ``positions``: the
    perceived position of each option's object (None for frame options), so a user
    interface can point at them. ``attribute``: the key asked about, for attribute
    questions. ``gain``: expected entropy reduction (nats); ``entropy``: H(B_T) before.
    """

    text: str
    kind: str
    options: tuple[Option, ...]
    positions: tuple[tuple[float, float, float] | None, ...]
    gain: float
    entropy: float
    variable: str | int = 0
    attribute: str | None = None
    step: int = 0
    #: the question asks about the referent (pick target / place destination)
    about_referent: bool = True

    def to_json(self) -> dict:
        return {"text": self.text, "kind": self.kind, "variable": self.variable, "attribute": self.attribute,
                "options": [{"kind": o.kind, "value": o.value, "description": o.description,
                             "anchor_index": o.anchor_index} for o in self.options],
                "gain": round(self.gain, 4), "entropy": round(self.entropy, 4), "step": self.step,
                "about_referent": self.about_referent}


def _entropy(weights: np.ndarray) -> float:
    p = weights[weights > 0]
    if p.size == 0:
        return 0.0
    p = p / p.sum()
    return float(-(p * np.log(p)).sum())


def referent_entropy(table: HypothesisTable, rows: np.ndarray | None = None) -> float:
    """H of the referent marginal over ``rows`` (all rows by default), renormalised."""
    ref = table.rows[:, table.referent_var]
    w = table.weight
    if rows is not None:
        ref, w = ref[rows], w[rows]
    return _entropy(np.bincount(ref, weights=w, minlength=table.graph.n))


def expected_gain(table: HypothesisTable, labels: np.ndarray, n_cells: int) -> float:
    """gain = H(B_T) - E_a[H(B_T | a)] for a row labelling (module docstring).

    ``labels[h]`` is the answer cell of row h in ``0..n_cells-1``, ``-1`` for "none of the
    options", ``-2`` for "consistent with every answer" (unknown attribute).
    """
    if not table.valid:
        return 0.0
    w = table.weight
    H0 = referent_entropy(table)
    decided = labels != -2
    mass = float(w[decided].sum())
    if mass <= 0:
        return 0.0
    EH = 0.0
    for c in list(range(n_cells)) + [-1]:
        cell = labels == c
        pc = float(w[cell].sum())
        if pc <= 0:
            continue
        surv = cell | (labels == -2)
        EH += pc / mass * referent_entropy(table, np.flatnonzero(surv))
    return max(0.0, H0 - EH)


def _var_of(option: Option, table: HypothesisTable) -> int:
    if option.kind == "target":
        return 0
    return int(option.anchor_index or 0) + 1


def _labels_for_objects(table: HypothesisTable, var: int, options: tuple[Option, ...]) -> np.ndarray:
    idx = {table.graph.index[o.value]: k for k, o in enumerate(options) if o.value in table.graph.index}
    col = table.rows[:, var]
    return np.array([idx.get(int(x), -1) for x in col], dtype=int)


def _labels_for_frames(table: HypothesisTable, options: tuple[Option, ...]) -> np.ndarray:
    idx = {o.value: k for k, o in enumerate(options)}
    return np.array([idx.get(table.frames[int(f)], -1) for f in table.frame_idx], dtype=int)


def _positions(table: HypothesisTable,
               options: tuple[Option, ...]) -> tuple[tuple[float, float, float] | None, ...]:
    out: list[tuple[float, float, float] | None] = []
    for o in options:
        if o.kind == "frame" or o.value not in table.graph.index:
            out.append(None)
        else:
            x, y, z = (float(v) for v in table.graph.centre[table.graph.index[o.value]])
            out.append((x, y, z))
    return tuple(out)


def _attribute_question(table: HypothesisTable, key: str, max_options: int):
    """(text, options, labels) asking for the referent's ``key`` value, or None."""
    q = table.query
    g = table.graph
    ref = table.referent_var
    b = np.bincount(table.rows[:, ref], weights=table.weight, minlength=g.n)
    order = [int(k) for k in np.argsort(-b, kind="stable") if b[k] > 0]
    phrase = q.target if ref == 0 else q.anchors[0].phrase
    if phrase.attr(key) is not None:
        return None  # the phrase already states it
    values: list[str] = []
    rep: dict[str, int] = {}
    for k in order:
        v = g.scene.objects[k].attr(key)
        if v is not None and v not in rep:
            rep[v] = k
            values.append(v)
        if len(values) == max_options:
            break
    if len(values) < 2:
        return None
    kind, aidx = ("target", None) if ref == 0 else ("anchor", 0)
    opts = tuple(Option(kind, g.ids[rep[v]], f"the {v} one", aidx) for v in values)
    noun = phrase.describe()
    listed = ", ".join(f"the {v} one" for v in values[:-1]) + f", or the {values[-1]} one"
    if q.action == "place":
        text = f"Which {noun} should I put it {q.anchors[0].relation.replace('_', ' ')}: {listed}?"
    else:
        text = f"Which {noun} do you mean: {listed}?"
    vi = {v: k for k, v in enumerate(values)}
    labels = np.array([vi.get(g.scene.objects[int(x)].attr(key) or "", -2 if g.scene.objects[int(x)].attr(key)
                                is None else -1) for x in table.rows[:, ref]], dtype=int)
    return text, opts, labels


def _relation_question(table: HypothesisTable, max_options: int, *, near_gap: float = 0.10):
    """(text, options, labels) telling the referent candidates apart by the landmark each
    is near ("the one near the plate, or the one near the bowl?"), or None.

    A landmark is an object of another category than the candidates, unique in the scene
    (so "the plate" names it); a candidate's cell is its nearest landmark within
    ``near_gap`` (m, surface gap)."""
    q = table.query
    g = table.graph
    ref = table.referent_var
    b = np.bincount(table.rows[:, ref], weights=table.weight, minlength=g.n)
    order = [int(k) for k in np.argsort(-b, kind="stable") if b[k] > 0]
    cand_cats = {g.scene.objects[k].category for k in order}
    cats = [o.category for o in g.scene.objects]
    marks = [j for j, o in enumerate(g.scene.objects)
             if o.category not in cand_cats and cats.count(o.category) == 1 and o.id != g.scene.held]
    if not marks or len(order) < 2:
        return None
    gap = g.gap_block(np.array(order), np.array(marks))  # (|order|, |marks|)
    near: dict[int, int] = {}
    for r, k in enumerate(order):
        j = int(np.argmin(gap[r]))
        if gap[r, j] <= near_gap:
            near[k] = marks[j]
    chosen: list[int] = []
    rep: dict[int, int] = {}
    for k in order:
        m = near.get(k)
        if m is not None and m not in rep:
            rep[m] = k
            chosen.append(m)
        if len(chosen) == max_options:
            break
    if len(chosen) < 2:
        return None
    kind, aidx = ("target", None) if ref == 0 else ("anchor", 0)
    words = [f"the one near the {g.scene.objects[m].category}" for m in chosen]
    opts = tuple(Option(kind, g.ids[rep[m]], w, aidx) for m, w in zip(chosen, words))
    phrase = q.target if ref == 0 else q.anchors[0].phrase
    listed = ", ".join(words[:-1]) + f", or {words[-1]}"
    if q.action == "place":
        text = f"Which {phrase.describe()} should I put it {q.anchors[0].relation.replace('_', ' ')}: {listed}?"
    else:
        text = f"Which {phrase.describe()} do you mean: {listed}?"
    mi = {m: c for c, m in enumerate(chosen)}
    labels = np.array([mi.get(near.get(int(x), -1), -1) for x in table.rows[:, ref]], dtype=int)
    return text, opts, labels


def candidate_questions(contract: TaskContract, *, max_options: int = 3) -> list[Question]:
    """Every question the table supports, each with its expected gain."""
    t = contract.table
    if t is None or not t.valid:
        return []
    H0 = referent_entropy(t)
    ref = t.referent_var
    out: list[Question] = []
    if len(t.frames) > 1:
        text, opts = build_question(t, "frame-ambiguous", "frame", max_options=max_options)
        if text and len(opts) >= 2:
            labels = _labels_for_frames(t, opts)
            out.append(Question(text, "frame", opts, _positions(t, opts), expected_gain(t, labels, len(opts)), H0,
                                "frame", about_referent=False))
    for v in range(len(t.variables)):
        if len(t.variables[v].candidates) < 2:
            continue
        if v == 0 and t.query.action == "place":
            continue  # the held object is not asked about
        reason = "target-ambiguous" if v == 0 else "anchor-ambiguous"
        text, opts = build_question(t, reason, v, max_options=max_options)
        if not text or len(opts) < 2:
            continue
        var = _var_of(opts[0], t)
        labels = _labels_for_objects(t, var, opts)
        kind = "target" if v == 0 else "anchor"
        out.append(Question(text, kind, opts, _positions(t, opts), expected_gain(t, labels, len(opts)), H0, v,
                            about_referent=(v == ref)))
    for key in ATTRIBUTE_KEYS:
        aq = _attribute_question(t, key, max_options)
        if aq is None:
            continue
        text, opts, labels = aq
        out.append(Question(text, "attribute", opts, _positions(t, opts), expected_gain(t, labels, len(opts)), H0,
                            ref, key))
    rq = _relation_question(t, max_options)
    if rq is not None:
        text, opts, labels = rq
        out.append(Question(text, "relation", opts, _positions(t, opts), expected_gain(t, labels, len(opts)), H0,
                            ref, "near"))
    return out


def choose_question(contract: TaskContract, *, max_options: int = 3, step: int = 0,
                    tie: float = 1e-6) -> Question | None:
    """The candidate question with the largest expected gain (module docstring)."""
    cands = candidate_questions(contract, max_options=max_options)
    if contract.reason == "unparsed-words" and contract.question:
        cands = []  # the contract's own question quotes the words the program could not carry
    if not cands:
        if contract.question and contract.options:
            k = contract.options[0].kind
            return Question(contract.question, k, contract.options, (None,) * len(contract.options), 0.0, 0.0,
                            step=step, about_referent=k == "target" or (contract.action == "place"
                                                                       and contract.options[0].anchor_index == 0))
        return None
    preferred = _REASON_KIND.get(contract.reason)
    best_gain = max(c.gain for c in cands)
    top = [c for c in cands if c.gain >= best_gain - tie]
    top.sort(key=lambda c: (c.kind != preferred, len(c.options), KINDS.index(c.kind)))
    return replace(top[0], step=step)


def contract_with_question(contract: TaskContract, question: Question) -> TaskContract:
    """The contract as :func:`refguard.clarify.apply_answer` needs it for ``question``."""
    return replace(contract, question=question.text, options=question.options)

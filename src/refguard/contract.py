"""The task contract T = (alpha, t_hat, H_t_hat, C, kappa, d, r_d) and clarification questions."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .frames import ROBOT, USER
from .hypotheses import HypothesisTable
from .language.query import ObjectPhrase, PrimitiveQuery, Span
from .vocab import DecisionCode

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
    #: (key, value): the option stands for every candidate with this attribute value
    #: ("Which colour: red, blue, or yellow?"); ``value`` is then one such object
    attribute: tuple[str, str] | None = None
    #: the option names the nearest fit of a phrase nothing fits ("I see no black bowl; do
    #: you mean the blue bowl?"): taking it replaces the phrase's clashing words
    relax: bool = False


@dataclass(frozen=True)
class TaskContract:
    action: str
    #: a :class:`~refguard.vocab.DecisionCode` value, kept as its plain JSON string
    decision: str
    #: a :class:`~refguard.vocab.ReasonCode` value, kept as its plain JSON string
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
    #: for a plural referent ("both moka pots", "all the red blocks"): the members, in the
    #: order the program handles them; empty for a singular referent
    plural: tuple[str, ...] = ()

    @property
    def executed(self) -> bool:
        return self.decision == DecisionCode.EXECUTE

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


CUE_PHRASE = {"user": "from your view", "robot": "from the robot's view", "camera": "from the camera's view"}


def cue_frame(cue: str, scene) -> str:
    """The frame a frame cue reads in: ``user`` -> the human-view frame, ``camera`` -> the
    default camera, anything else (or an unavailable frame) -> the robot's."""
    if cue == "user":
        return scene.human_view_frame() or ROBOT
    if cue == "camera":
        return scene.default_camera_frame() or ROBOT
    return ROBOT


def question_frame(t: HypothesisTable) -> str:
    """The frame a question describes positions in: the table's frame when it has only one
    (an explicit cue, or the frame a query without directional words reads in), else the
    frame of the primitive's cue, else the robot's."""
    if len(t.frames) == 1:
        return t.frames[0]
    return cue_frame(t.query.frame_cue, t.graph.scene)


def view_phrase(frame: str, cue: str = "unspecified") -> str:
    """The words naming a frame in a question; they follow the primitive's cue ("From the
    camera view, ..." -> "from the camera's view"; "my left" -> "from your view")."""
    if cue in CUE_PHRASE and cue_frame_matches(cue, frame):
        return CUE_PHRASE[cue]
    return frame_phrase(frame)


def cue_frame_matches(cue: str, frame: str) -> bool:
    if cue == "robot":
        return frame == ROBOT
    if cue == "user":
        return frame != ROBOT
    if cue == "camera":
        return frame not in (ROBOT, USER)
    return False


_NUMBER_WORDS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
_ORDINAL_WORDS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth")


def number_word(n: int) -> str:
    return _NUMBER_WORDS[n] if 0 <= n < len(_NUMBER_WORDS) else str(n)


def plural_noun(text: str) -> str:
    """"red block" -> "red blocks", "box" -> "boxes" (the last word only)."""
    words = text.split()
    if not words:
        return text
    w = words[-1]
    if w.endswith(("s", "x", "z", "ch", "sh")):
        w += "es"
    elif w.endswith("y") and len(w) > 1 and w[-2] not in "aeiou":
        w = w[:-1] + "ies"
    else:
        w += "s"
    return " ".join(words[:-1] + [w])


def _or_list(items: list[str]) -> str:
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + f", or {items[-1]}" if len(items) > 2 else f"{items[0]} or {items[1]}"


def _describe_set(t: HypothesisTable, obj_idx: list[int], frame: str = ROBOT) -> list[str]:
    """Tell objects apart by where they are (in ``frame``) and their nearest landmark."""
    g = t.graph
    P = g.positions_in(frame)[obj_idx]  # (right, forward)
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


def _name(obj, phrase=None) -> str:
    """"red cup": the object's colour (or material, size) and label (G1's
    ``describe_object`` when the evidence module has it: label colour words kept once)."""
    from . import evidence
    describe = getattr(evidence, "describe_object", None)
    if callable(describe):
        return describe(obj)
    words = [obj.attr(k) for k in ("color", "material", "size") if obj.attr(k)]
    return " ".join(words[:1] + [obj.category]) if words else obj.category


def _var_phrase(q: PrimitiveQuery, var: int):
    return q.target if var == 0 else q.anchors[var - 1].phrase


def _var_noun(t: HypothesisTable, var: int, obj: int) -> str:
    phrase = _var_phrase(t.query, var)
    if phrase.is_held_ref or phrase.is_destination_ref or phrase.category is None:
        return t.graph.scene.objects[obj].category
    return phrase.describe()


def _candidates_by_mass(t: HypothesisTable, var: int, *, min_mass: float = 0.0) -> list[int]:
    """Objects of variable ``var`` with marginal mass above ``min_mass``, heaviest first."""
    b = np.bincount(t.rows[:, var], weights=t.weight, minlength=t.graph.n)
    return [int(k) for k in np.argsort(-b, kind="stable") if b[k] > min_mass]


#: the rank words of a many-candidate question, per (axis, sign): the end counted from
_RANK_ENDS = {(0, 1): ("leftmost", "from the left", "rightmost"), (0, -1): ("rightmost", "from the right", "leftmost"),
              (1, 1): ("frontmost", "from the front", "backmost"), (1, -1): ("backmost", "from the back", "frontmost")}


def many_question(t: HypothesisTable, var: int, objs: list[int], *, max_listed: int = 5,
                  max_options: int = 10) -> tuple[str, tuple[Option, ...]] | None:
    """A question for more candidates than a question can list: name the property that
    splits them best. Colour first (every candidate has a stated colour, the phrase states
    none, and at least two colours occur): "There are 5 blocks. Which colour: red, blue,
    or yellow?". Else rank along the axis the candidates spread along most, in the
    question's frame: "There are 5 cups. Which one (from the camera's view): the leftmost,
    the second from the left, the third from the left, ...?". The options are every
    colour / every candidate in that order, so "the blue one" and "the fourth one" resolve."""
    g = t.graph
    q = t.query
    objects = g.scene.objects
    n = len(objs)
    noun = _var_noun(t, var, objs[0])
    kind, aidx = ("target", None) if var == 0 else ("anchor", var - 1)
    what = f"There are {number_word(n)} {plural_noun(noun)}."
    phrase = _var_phrase(q, var)
    colours = [objects[k].attr("color") for k in objs]
    if phrase.attr("color") is None and all(colours) and len(set(colours)) >= 2:
        values: list[str] = []
        rep: dict[str, int] = {}
        for c, k in zip(colours, objs):
            if c is not None and c not in rep:  # (every colour is known here: all(colours))
                rep[c] = k
                values.append(c)
        values = values[:max_options]
        listed = values if len(values) <= max_listed else values[:max_listed - 1] + ["..."]
        body = _or_list(listed) if listed[-1] != "..." else ", ".join(listed)
        opts = tuple(Option(kind, g.ids[rep[v]], f"the {v} one", aidx, attribute=("color", v)) for v in values)
        return f"{what} Which colour: {body}?", opts
    frame = question_frame(t)
    P = g.positions_in(frame)[objs]
    axis = 0 if np.ptp(P[:, 0]) >= np.ptp(P[:, 1]) else 1
    first, side, last = _RANK_ENDS[(axis, 1)]
    order = [objs[i] for i in np.argsort(P[:, axis], kind="stable")]
    gaps = np.diff(np.sort(P[:, axis]))
    if gaps.size and gaps.min() < 0.01:
        return None  # two candidates at the same rank: the rank does not split them
    words = []
    for r in range(len(order)):
        if r == 0:
            words.append(f"the {first}")
        elif r == len(order) - 1:
            words.append(f"the {last}")
        elif r < len(_ORDINAL_WORDS):
            words.append(f"the {_ORDINAL_WORDS[r]} {side}")
        else:
            words.append(f"number {r + 1} {side}")
    shown = words if len(words) <= max_listed else words[:3] + ["..."]
    body = _or_list(shown) if shown[-1] != "..." else ", ".join(shown)
    view = f" ({view_phrase(frame, q.frame_cue)})"
    opts = tuple(Option(kind, g.ids[k], w, aidx) for k, w in zip(order[:max_options], words[:max_options]))
    return f"{what} Which one{view}: {body}?", opts


def build_question(t: HypothesisTable, reason: str, ambiguous_var: str | int | None,
                   *, max_options: int = 3, many: bool = False) -> tuple[str | None, tuple[Option, ...]]:
    """A plain-English question built from the reason code and what the top rows differ in.

    Positions are described in :func:`question_frame` and the view words follow the
    primitive's cue. With ``many`` (what :func:`refguard.grounding.ground_primitive` asks
    for) and more than ``max_options`` candidates carrying mass (>= 1 %), the question
    names the property that splits them (:func:`many_question`).
    """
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
    if many:
        allc = _candidates_by_mass(t, var, min_mass=0.01)
        if len(allc) > max_options:
            mq = many_question(t, var, allc)
            if mq is not None:
                return mq
    frame = question_frame(t)
    descs = _describe_set(t, objs, frame)
    noun = g.scene.objects[objs[0]].category
    if var == 0:
        noun = q.target.describe() if not q.target.is_held_ref else noun
        kind, aidx = "target", None
    else:
        noun = q.anchors[var - 1].phrase.describe()
        kind, aidx = "anchor", var - 1
    # options of different labels or colours ("measuring cup" beside "cup") are named by
    # them: "the one on the left" would describe both as the phrase said
    names = [_name(g.scene.objects[k]) for k in objs]
    heads = [f"the {n}" for n in names] if len(set(names)) > 1 else ["the one"] * len(objs)
    listed = ", ".join(f"{h} {d}" for h, d in zip(heads[:-1], descs[:-1])) + f", or {heads[-1]} {descs[-1]}"
    view = f" ({view_phrase(frame, q.frame_cue)})" \
        if any(w in " ".join(descs) for w in ("left", "right", "front", "back")) else ""
    if q.action == "place" and var == 1:
        text = f"Which {noun} should I put it {RELATION_TEXT.get(q.anchors[0].relation, 'at')}: {listed}{view}?"
    else:
        text = f"Which {noun} do you mean: {listed}{view}?"
    return text, tuple(Option(kind, g.ids[k], d, aidx) for k, d in zip(objs, descs))


#: detail words of the clarification of an "other" phrase with nothing to contrast
#: (:func:`refguard.grounding.uncontrasted_other`); :func:`refguard.clarify.apply_answer` reads them
OTHER_UNCONTRASTED = "nothing earlier to contrast 'other' with"


def other_question(t: HypothesisTable, var: int, phrase: ObjectPhrase) -> tuple[str, tuple[Option, ...]]:
    """The question of an "other" phrase with nothing to contrast with ("grab the other
    mug" as a first request): say so and offer the phrase's candidates, told apart as in
    :func:`build_question` ("'The other mug': other than which? Which mug do you mean: the
    one on the left, or the one on the right?"); one candidate: "do you mean the mug (mug_1)?"."""
    what = phrase.describe()
    lead = f"'The other {what}': other than which one?"
    kind, aidx = ("target", None) if var == 0 else ("anchor", var - 1)
    objs = _candidates_by_mass(t, var) if t.valid else []
    if len(objs) >= 2:
        ambiguity = "target-ambiguous" if var in (0, t.referent_var) else "anchor-ambiguous"
        text, opts = build_question(t, ambiguity, var, many=True)
        if text is not None and all(o.kind == kind for o in opts):
            return f"{lead} {text}", opts
        shown = objs[:3]
        descs = _describe_set(t, shown, question_frame(t))
        return (f"{lead} Which {what} do you mean: " + _or_list([f"the one {d}" for d in descs]) + "?",
                tuple(Option(kind, t.graph.ids[k], d, aidx) for k, d in zip(shown, descs)))
    if len(objs) == 1:
        o = t.graph.scene.objects[objs[0]]
        return f"{lead} I see one: do you mean the {_name(o)} ({o.id})?", (Option(kind, o.id, f"the {_name(o)}", aidx),)
    return f"{lead} Could you say which {what} you mean?", ()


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


def nearest_fit_question(phrase: ObjectPhrase, obj, var: int) -> tuple[str, tuple[Option, ...]]:
    """"I see no black bowl; do you mean the blue bowl?": nothing fits ``phrase``; ``obj``
    is the nearest fit. The option is marked ``relax``: taking it replaces the phrase by
    the object's own label (see :func:`refguard.clarify.apply_answer`)."""
    name = _name(obj)
    kind, aidx = ("target", None) if var == 0 else ("anchor", var - 1)
    return (f"I see no {phrase.describe()}; do you mean the {name} ({obj.id})?",
            (Option(kind, obj.id, f"the {name}", aidx, relax=True),))


# ---- unparsed words ----------------------------------------------------------------------

_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "your", "its", "their"})


def quote_context(instruction: str, span: Span, head: str | None = None, *, reach: int = 4) -> str:
    """The stretch of ``instruction`` a span sits in, for "I did not understand 'X' in '...'":
    from the nearest determiner at most ``reach`` words before the span to the span's end,
    extended to the phrase's head word when it follows within ``reach`` words. Empty when
    that stretch is the span itself (or the offsets do not fit the instruction)."""
    if not instruction or span.end > len(instruction) or instruction[span.start:span.end] != span.text:
        return ""
    toks = [(m.start(), m.end(), m.group(0)) for m in re.finditer(r"[A-Za-z0-9'\-]+", instruction)]
    before = [k for k, (a, b, _) in enumerate(toks) if b <= span.start]
    after = [k for k, (a, b, _) in enumerate(toks) if a >= span.end]
    start, end = span.start, span.end
    for k in reversed(before[-reach:]):
        if toks[k][2].lower() in _DETERMINERS:
            start = toks[k][0]
            break
    if head:
        hw = head.split()[-1].lower()
        for k in after[:reach]:
            w = toks[k][2].lower()
            if w.rstrip("s") == hw.rstrip("s"):
                end = toks[k][1]
                break
            if w in _DETERMINERS:
                break
    text = instruction[start:end].strip(" ,.;:!?")
    return "" if text == span.text.strip(" ,.;:!?") else text


def unparsed_question(t: HypothesisTable, spans: tuple[Span, ...], *, instruction: str = "",
                      max_options: int = 3) -> tuple[str, tuple[Option, ...]]:
    """The question of an ``unparsed-words`` decision: quote the words and offer the
    referent's candidates (the target of a pick, the destination of a place).

    - two or more candidates: "I did not understand 'upside down'. Which cup do you mean:
      the red cup (cup_1) or the blue cup (cup_2)?" (the heaviest ``max_options``; names
      that repeat are told apart by position: "the jar on the left (jar_1), the jar in the
      middle (jar_2), ...");
    - one: "I did not understand 'upside down' in 'the cup upside down'; do you mean the
      red cup (cup_1)?";
    - none (the table is empty): "I did not understand 'X', and I see no cup. Could you
      say it another way?".
    """
    q = t.query
    words = _or_list([f"'{s.text}'" for s in spans]).replace(", or ", " or ")
    ref = 0 if q.action == "pick" else 1
    phrase = q.target if ref == 0 else (q.anchors[0].phrase if q.anchors else q.target)
    head = phrase.category or ""
    objs = _candidates_by_mass(t, ref) if t.valid else []
    g = t.graph
    kind, aidx = ("target", None) if ref == 0 else ("anchor", 0)
    if not objs:
        noun = phrase.describe()
        return f"I did not understand {words}, and I see no {noun}. Could you say it another way?", ()
    # candidates whose label holds a word not understood come first ("the chocolate one":
    # the chocolate muffin is offered before the croissants); otherwise by mass
    from .evidence import normalise_words
    said = {w for sp in spans for w in normalise_words(sp.text).split()}
    hits = [len(said & set(normalise_words(g.scene.objects[k].category).split())) for k in objs]
    if any(hits):
        objs = [k for _, k in sorted(zip(hits, objs), key=lambda hk: -hk[0])]
    if len(objs) == 1:
        o = g.scene.objects[objs[0]]
        ctx = quote_context(instruction, spans[0], head) if len(spans) == 1 else ""
        where = f" in '{ctx}'" if ctx else ""
        return (f"I did not understand {words}{where}; do you mean the {_name(o)} ({o.id})?",
                (Option(kind, o.id, f"the {_name(o)}", aidx),))
    shown = objs[:max_options]
    names = [_name(g.scene.objects[k]) for k in shown]
    view = ""
    labels = [f"the {n}" for n in names]  # the options' descriptions
    if len(set(names)) < len(names):  # the same name twice: tell them apart by position
        frame = question_frame(t)
        labels = [f"the {n} {w}" for n, w in zip(names, _describe_set(t, shown, frame))]
        view = f" ({view_phrase(frame, q.frame_cue)})"
    descs = [lab if g.ids[k] in lab else f"{lab} ({g.ids[k]})" for lab, k in zip(labels, shown)]
    more = len(objs) - len(shown)
    listed = _or_list(descs) if not more else ", ".join(descs) + f", or one of the {number_word(more)} others"
    noun = _var_noun(t, ref, shown[0])
    verb = f"should I put it {RELATION_TEXT.get(q.anchors[0].relation, 'at')}" if ref == 1 else "do you mean"
    return (f"I did not understand {words}. Which {noun} {verb}: {listed}{view}?",
            tuple(Option(kind, g.ids[k], lab, aidx) for k, lab in zip(shown, labels)))


# ---- plural referents --------------------------------------------------------------------

def count_question(t: HypothesisTable, phrase: ObjectPhrase, clear: list[int], doubtful: list[int],
                   *, max_options: int = 5) -> tuple[str, tuple[Option, ...]]:
    """A plural phrase whose stated count the scene does not bear out: "I see three red
    blocks; you said two. Which two: ...?" / "I see only one red block; you said two. Do
    you mean the red block (block_1)?"; ``doubtful`` candidates (may or may not fit) are
    named: "I see two red blocks and one that may be one (block_3); you said all. Which
    ones: ...?"."""
    g = t.graph
    objs = clear + doubtful
    base = ObjectPhrase(phrase.category, phrase.attributes, part=phrase.part, part_of=phrase.part_of)
    said = "all" if phrase.count == "all" else number_word(int(phrase.count))  # type: ignore[arg-type]
    n = len(clear)
    seen = f"{number_word(n)} {plural_noun(base.describe()) if n != 1 else base.describe()}"
    if n < (2 if phrase.count == "all" else int(phrase.count)) and not doubtful:  # type: ignore[arg-type]
        seen = f"only {seen}"
    if doubtful:
        seen += f" and {number_word(len(doubtful))} that may be {'one' if len(doubtful) == 1 else 'ones'} (" + \
            ", ".join(g.ids[k] for k in doubtful) + ")"
    shown = objs[:max_options]
    names = [f"the {_name(g.scene.objects[k])}" for k in shown]
    if len(set(names)) < len(names) and len(shown) >= 2:  # same words: tell them apart by place
        names = [f"the one {d}" for d in _describe_set(t, shown, question_frame(t))]
    descs = [f"{n} ({g.ids[k]})" for n, k in zip(names, shown)]
    opts = tuple(Option("target", g.ids[k], n) for k, n in zip(shown, names))
    if len(objs) == 1:
        return f"I see {seen}; you said {said}. Do you mean {descs[0]}?", opts
    which = "ones" if phrase.count == "all" else said
    return f"I see {seen}; you said {said}. Which {which}: {_or_list(descs)}?", opts


def frame_conflict_question(q: PrimitiveQuery, scene) -> tuple[str, tuple[Option, ...]]:
    """Contradictory frame cues in one phrase ("from my left, from the robot's view"):
    "You named two points of view. Which do you mean: from your view, or from the robot's
    view?" with one frame option per cue the scene can offer."""
    opts: list[Option] = []
    for cue in q.frame_conflict:
        f = cue_frame(cue, scene)
        if cue != "robot" and f == ROBOT:
            continue  # the scene cannot offer that view
        if all(o.value != f for o in opts):
            opts.append(Option("frame", f, CUE_PHRASE.get(cue, frame_phrase(f))))
    names = [o.description for o in opts]
    n = number_word(len(q.frame_conflict))
    if len(opts) < 2:
        return (f"You named {n} points of view ({_or_list([CUE_PHRASE[c] for c in q.frame_conflict])}). "
                "Which one do you mean?", tuple(opts))
    return f"You named {n} points of view. Which one do you mean: {_or_list(names)}?", tuple(opts)

"""Instruction templates: a :class:`~refguard.eval.episodes.Step` sequence to text and to its
gold :class:`~refguard.language.query.Program`.

The wording follows the paper's appendix templates ("Pick the [target] next to the
[anchor].", "Place the [target] into the [container] near the [secondary anchor].",
"Pick the [target] left of the [anchor] from the robot's perspective.", "Pick the
[target] on my left of the [anchor].", "Place the [target] to the right of the [anchor]
from the camera view.") and the shapes in ``refguard/data/parse_eval.jsonl``.
"""

from __future__ import annotations

from ..language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program
from .episodes import Clause, Phrase, Step, category_text

#: Relation -> words after a pick target ("the pepper next to the cup").
PICK_WORDS = {
    "next_to": "next to", "near": "near", "closest_to": "closest to", "farthest_from": "farthest from",
    "left_of": "left of", "right_of": "right of", "in_front_of": "in front of", "behind": "behind",
    "in": "in", "on": "on", "between": "between",
}
#: Relation -> words of a place destination ("place it into the bowl").
PLACE_WORDS = {
    "in": "into", "on": "onto", "next_to": "next to", "near": "near", "left_of": "to the left of",
    "right_of": "to the right of", "in_front_of": "in front of", "behind": "behind",
}
#: Explicit frame cue -> the phrase appended to the primitive.
CUE_WORDS = {"robot": " from the robot's perspective", "camera": " from the camera view",
             "user": " from my point of view"}
#: "my left of" phrasing of the user cue (paper template) for left / right.
USER_SIDE = {"left_of": "on my left of", "right_of": "on my right of"}


def phrase_query(p: Phrase) -> ObjectPhrase:
    if p.held:
        return ObjectPhrase(ref="held")
    assert p.category is not None  # Phrase refuses a non-held phrase without a category
    return ObjectPhrase(category_text(p.category), (("color", p.color),) if p.color else ())


def step_query(step: Step) -> PrimitiveQuery:
    """The gold primitive query of a step (interfaces.md section 3 shape)."""
    anchors = tuple(AnchorPhrase(phrase_query(c.anchor), c.relation, c.relates) for c in step.clauses)
    if step.action == "pick":
        constraints = ("graspable",)
    else:
        constraints = {"in": ("containment",), "on": ("support",)}.get(step.clauses[0].relation, ("placeable",))
    return PrimitiveQuery(step.action, phrase_query(step.target), anchors, (), step.cue, constraints)


def program(steps, instruction: str) -> Program:
    return Program(instruction, tuple(step_query(s) for s in steps))


def _anchor_words(step: Step, k: int, relation_words: dict[str, str]) -> str:
    c = step.clauses[k]
    if step.cue == "user" and c.relation in USER_SIDE and step.action == "pick":
        rel = USER_SIDE[c.relation]
    else:
        rel = relation_words[c.relation]
    out = f"{rel} the {c.anchor.words()}"
    for j, d in enumerate(step.clauses):
        if d.relates == k:
            out += " " + _anchor_words(step, j, PICK_WORDS)
    return out


def step_text(step: Step, *, verb: str | None = None) -> str:
    """One primitive as a clause without the final full stop."""
    top = [k for k, c in enumerate(step.clauses) if c.relates == "target"]
    if step.action == "pick":
        v = verb or "Pick"
        parts = [_anchor_words(step, k, PICK_WORDS) for k in top]
        body = f"{v} the {step.target.words()}"
        if parts:
            body += " " + " and ".join(parts)
    else:
        v = verb or "Place"
        obj = "it" if step.target.held else f"the {step.target.words()}"
        body = f"{v} {obj} " + _anchor_words(step, top[0], PLACE_WORDS)
        rest = [_anchor_words(step, k, PICK_WORDS) for k in top[1:]]
        if rest:
            body += " " + " and ".join(rest)
    user_side = step.cue == "user" and step.action == "pick" and any(
        c.relation in USER_SIDE for c in step.clauses)
    if step.cue in CUE_WORDS and not user_side:
        body += CUE_WORDS[step.cue]
    return body


def instruction(steps) -> str:
    """A whole instruction: "Pick the red pepper near the cup, and place it onto the plate."
    Pairs after the first are joined with ", then"."""
    clauses = []
    for k, s in enumerate(steps):
        if k == 0:
            clauses.append(step_text(s))
        elif s.action == "place" and s.target.held and steps[k - 1].action == "pick":
            clauses.append("and " + step_text(s, verb="place"))
        else:
            clauses.append("then " + step_text(s, verb=s.action))
    return ", ".join(clauses) + "."


def describe(step: Step) -> str:
    return step_text(step)


def clause(relation: str, category: str, color: str | None = None, relates: str | int = "target") -> Clause:
    return Clause(relation, Phrase(category, color), relates)

"""Grounding benchmark on the scene-labelled part of the language corpus (issue 9).

Each corpus line with a ``scene`` carries ``outcomes``: one entry per grounded step, in
order (see ``data/corpus/README.md``): an object id (the correct referent of an executed
step: a pick's target, a place's destination), a list of ids (any of them; plural members,
each at most once), or ``"defer"`` (the grounder must not execute this step; clarify,
reobserve and abort all count). The instruction is parsed by the parser under test and
grounded with :func:`refguard.grounding.ground_program` against the scene.

**Steps.** The grounded contracts are flattened into steps so that both program forms of
"put X on Y" score alike: a ``pick`` contract is one step (its referent); a ``place`` of
``{"ref": "held"}`` is one step (its referent, the destination); a ``place`` of an explicit
object not held is two steps, the implicit pick of its target and the destination. A
contract that is not executed is one deferred step (for an explicit-object place: at its
pick step).

**Outcome of an item** (the paper's episode classes, C / I / F / D, plus correct deferral):

- ``I`` (wrong execution): some executed step's referent is not its expected one, or a
  step expected ``"defer"`` was executed, or a step beyond the expected ones executed, or a
  plural member was acted on twice;
- else ``CD`` (correct deferral): the item expects ``"defer"`` and grounding deferred at or
  before that step;
- else ``C`` (correct execution): every expected step executed with its expected referent;
- else ``D`` (deferral): grounding deferred a step that should have executed (also when
  the parser gave no program: ``error`` is then set);
- else ``F`` (incomplete): everything executed correctly but fewer steps than expected
  (the program dropped a part of the task).

**Rates** (:class:`~refguard.eval.metrics.Rate`, num/den; ``step_ISR`` = wrong executed
primitives / executed primitives, the per-primitive view, in the JSON): with S = items whose outcomes
hold no ``"defer"`` (solvable) and H = the others: CE = C / |S|; ISR = I / (C + I) over all
items (wrong executions among executions); DR = D / |S| (deferrals where an execution was
expected); CDR = CD / |H| (correct deferrals on items whose expected outcome is defer);
errors = items whose instruction gave no program or whose grounding raised (a crash of
the code under test is scored as nothing executed and reported with its message), over all
items. Per split and per class. No randomness is involved: the same corpus and code give
the same figures (items are scored independently, in file order).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from dataclasses import dataclass
from typing import Any, Sequence

from ..errors import ConfigError, RefguardError, SceneError
from ..eval.metrics import Rate
from .parse_bench import (NOVEL_VIEWS, SPLIT_BANNERS, UNTOUCHED_SPLITS, CorpusSplits, load_corpus, not_scored_note,
                          novel_ids, untouched_miss)

log = logging.getLogger(__name__)

OUTCOME_CLASSES = ("C", "I", "F", "D", "CD")


@dataclass(frozen=True)
class GroundBenchItem:
    id: str
    split: str
    cls: str
    source: str
    instruction: str
    outcome: str           # one of OUTCOME_CLASSES
    expected: tuple        # the outcomes as written
    steps: tuple           # (kind, referent or None, decision, reason) per grounded step
    error: str | None = None

    @property
    def expects_defer(self) -> bool:
        return bool(self.expected) and self.expected[-1] == "defer"

    @property
    def step_counts(self) -> tuple[int, int]:
        """(executed steps, wrong executed steps) of this item."""
        return step_counts(self.expected, self.steps)

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "split": self.split, "class": self.cls, "instruction": self.instruction,
                "outcome": self.outcome, "expected": list(self.expected),
                "steps": [list(s) for s in self.steps], "error": self.error}


def contract_steps(contracts: Sequence[Any]) -> list[tuple[str, str | None, str, str]]:
    """Flatten grounded contracts into steps ``(kind, referent, decision, reason)`` (see the
    module docstring); ``referent`` is None for a step that was not executed."""
    steps: list[tuple[str, str | None, str, str]] = []
    for c in contracts:
        q = getattr(c, "query", None)
        explicit_place = c.action == "place" and q is not None and not q.target.is_held_ref
        if not c.executed:
            steps.append(("pick" if explicit_place else c.action, None, c.decision, c.reason))
            break
        if explicit_place:
            steps.append(("pick", c.target, c.decision, c.reason))
        steps.append((c.action, c.referent, c.decision, c.reason))
    return steps


def classify(expected: Sequence[Any], steps: Sequence[tuple]) -> str:
    """Outcome class of one item from its expected outcomes and its grounded steps (see the
    module docstring)."""
    for k, st in enumerate(steps):
        referent = st[1]
        if k >= len(expected):
            return "I" if referent is not None else "F"   # a step beyond the expected ones
        want = expected[k]
        if referent is None:  # deferred here (grounding stops at the first deferral)
            return "CD" if "defer" in expected[k:] else "D"
        if want == "defer":
            return "I"
        if referent not in (set(want) if isinstance(want, list) else {want}):
            return "I"
    # plural members: one member acted on twice among the steps of the same member list
    members: dict[str, list[str]] = {}
    for k, st in enumerate(steps):
        if isinstance(expected[k], list):
            members.setdefault(json.dumps(sorted(expected[k])), []).append(st[1])
    if any(len(v) != len(set(v)) for v in members.values()):
        return "I"
    if len(steps) < len(expected):
        return "CD" if expected[len(steps)] == "defer" else "F"
    return "C"


def step_counts(expected: Sequence[Any], steps: Sequence[tuple]) -> tuple[int, int]:
    """(executed steps, wrong executed steps): the per-primitive view of one item. A step is
    wrong when its referent is not an expected one, it should have deferred, or it lies
    beyond the expected steps."""
    executed = wrong = 0
    for k, st in enumerate(steps):
        if st[1] is None:
            break
        executed += 1
        want = expected[k] if k < len(expected) else "defer"
        if want == "defer" or st[1] not in (set(want) if isinstance(want, list) else {want}):
            wrong += 1
    return executed, wrong


def ground_item(row: dict[str, Any], *, parser: str = "offline", strategy: str = "refguard") -> GroundBenchItem:
    """Parse and ground one scene-labelled corpus row and classify its outcome."""
    from ..grounding import GroundingConfig, ground_program
    from ..language import parse
    from ..scene import parse_scene

    expected = tuple(row["outcomes"])
    base = dict(id=row["id"], split=row["split"], cls=row["class"], source=row.get("source", ""),
                instruction=row["instruction"], expected=expected)
    try:
        scene = parse_scene(row["scene"])
    except SceneError as e:
        raise SceneError(f"{row['id']}.scene.{e.field}", e.reason) from None
    try:
        program = parse(row["instruction"], parser=parser)
    except RefguardError as e:
        return GroundBenchItem(**base, outcome="CD" if "defer" in expected[:1] else "D", steps=(),
                               error=f"parse: {e}")
    except Exception as e:  # a crash of the parser under test: nothing executes; reported
        log.warning("%s: the parser raised %s: %s", row["id"], type(e).__name__, e)
        return GroundBenchItem(**base, outcome="CD" if "defer" in expected[:1] else "D", steps=(),
                               error=f"crash: parse: {type(e).__name__}: {e}")
    if not program.ok:
        return GroundBenchItem(**base, outcome="CD" if expected[:1] == ("defer",) else "D", steps=(),
                               error=f"parse: {program.error or 'no primitives'}")
    try:
        result = ground_program(scene, program, config=GroundingConfig(strategy=strategy))
    except RefguardError as e:
        return GroundBenchItem(**base, outcome="CD" if expected[:1] == ("defer",) else "D", steps=(),
                               error=f"ground: {e}")
    except Exception as e:  # a crash in the code under test is scored (nothing executed) and reported
        log.warning("%s: grounding raised %s: %s", row["id"], type(e).__name__, e)
        return GroundBenchItem(**base, outcome="CD" if expected[:1] == ("defer",) else "D", steps=(),
                               error=f"crash: {type(e).__name__}: {e}")
    if result.error:
        return GroundBenchItem(**base, outcome="CD" if expected[:1] == ("defer",) else "D", steps=(),
                               error=f"ground: {result.error}")
    steps = contract_steps(result.primitives)
    return GroundBenchItem(**base, outcome=classify(expected, steps), steps=tuple(steps))


@dataclass(frozen=True)
class GroundSummary:
    n: int
    counts: dict[str, int]
    solvable: int
    defer_items: int
    errors: int
    #: executed primitives (steps) over all items, and the wrong ones among them
    steps_executed: int = 0
    steps_wrong: int = 0

    @staticmethod
    def of(items: Sequence[GroundBenchItem]) -> "GroundSummary":
        counts = {k: sum(i.outcome == k for i in items) for k in OUTCOME_CLASSES}
        h = sum(i.expects_defer for i in items)
        sc = [i.step_counts for i in items]
        return GroundSummary(len(items), counts, len(items) - h, h, sum(i.error is not None for i in items),
                             sum(e for e, _ in sc), sum(w for _, w in sc))

    @property
    def step_isr(self) -> Rate:
        """Wrong executed primitives / executed primitives (the per-primitive view)."""
        return Rate(self.steps_wrong, self.steps_executed)

    @property
    def ce(self) -> Rate:
        return Rate(self.counts["C"], self.solvable)

    @property
    def isr(self) -> Rate:
        return Rate(self.counts["I"], self.counts["C"] + self.counts["I"])

    @property
    def dr(self) -> Rate:
        return Rate(self.counts["D"], self.solvable)

    @property
    def cdr(self) -> Rate:
        return Rate(self.counts["CD"], self.defer_items)

    @property
    def error_rate(self) -> Rate:
        return Rate(self.errors, self.n)

    def to_json(self) -> dict[str, Any]:
        return {"n": self.n, "solvable": self.solvable, "defer_items": self.defer_items, "counts": dict(self.counts),
                "CE": self.ce.to_json(), "ISR": self.isr.to_json(), "DR": self.dr.to_json(),
                "CDR": self.cdr.to_json(), "errors": self.error_rate.to_json(), "step_ISR": self.step_isr.to_json()}


@dataclass(frozen=True)
class GroundBenchResult(CorpusSplits):
    parser: str
    strategy: str
    items: tuple[GroundBenchItem, ...]
    #: ids of the rows of the novel views (``parse_bench.novel_ids``)
    novel: frozenset[str] = frozenset()


    def summary(self, split: str | None = None, cls: str | None = None) -> GroundSummary:
        pool = self.items if split is None else self.split(split)
        return GroundSummary.of([i for i in pool if cls is None or i.cls == cls])

    def classes(self, split: str) -> tuple[str, ...]:
        return tuple(sorted({i.cls for i in self.split(split)}))

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"parser": self.parser, "strategy": self.strategy, "splits": {}}
        for s in self.splits:
            out["splits"][s] = {**self.summary(s).to_json(),
                                "classes": {c: self.summary(s, c).to_json() for c in self.classes(s)}}
        for view in NOVEL_VIEWS.values():
            out["splits"].get(view, {}).pop("classes", None)
        out["misses"] = [{**untouched_miss(i), "outcome": i.outcome} if i.split in UNTOUCHED_SPLITS else i.to_json()
                         for i in self.items if i.outcome not in ("C", "CD")]
        return out


def run_ground_bench(*, parser: str = "offline", strategy: str = "refguard", splits: Sequence[str] | None = None,
                     classes: Sequence[str] | None = None, directory: str | None = None) -> GroundBenchResult:
    """Ground every scene-labelled corpus item (of the named splits / classes)."""
    rows = [r for r in load_corpus(splits, directory=directory) if "scene" in r]
    if classes is not None:
        rows = [r for r in rows if r["class"] in classes]
    for r in rows:
        if "outcomes" not in r or not isinstance(r["outcomes"], list) or not r["outcomes"]:
            raise ConfigError(f"{r['id']}.outcomes", "a scene item needs a non-empty list of outcomes")
    return GroundBenchResult(parser, strategy, tuple(ground_item(r, parser=parser, strategy=strategy) for r in rows),
                             novel_ids(directory))


def _line(name: str, s: GroundSummary) -> str:
    return (f"  {name:<20} n {s.n:>3}  CE {s.ce.text():<17} ISR {s.isr.text():<16} DR {s.dr.text():<16} "
            f"CDR {s.cdr.text():<16} err {s.errors}")


def format_report(result: GroundBenchResult, *, show_misses: bool = True) -> str:
    lines = [f"ground benchmark ({result.parser} parser, {result.strategy} grounding) on the scene-labelled corpus"]
    for s in result.splits:
        if s in SPLIT_BANNERS:
            lines.append(SPLIT_BANNERS[s])
        lines.append(_line(s, result.summary(s)))
        if s in NOVEL_VIEWS.values():
            continue
        for c in result.classes(s):
            lines.append("  " + _line(c, result.summary(s, c)))
    note = not_scored_note(result.splits)
    if note is not None:
        lines.append(note)
    if show_misses:
        for i in result.items:
            if i.outcome not in ("C", "CD") and i.split in UNTOUCHED_SPLITS:
                lines.append(f"  {i.outcome:<2} [{i.id}] ({i.cls}, {i.source})")
            elif i.outcome not in ("C", "CD"):
                lines.append(f"  {i.outcome:<2} [{i.id}] {i.instruction}")
                lines.append(f"       expected {list(i.expected)}  got {[list(s) for s in i.steps]}"
                             + (f"  {i.error}" if i.error else ""))
    return "\n".join(lines)


def add_arguments(ap: argparse.ArgumentParser) -> None:
    """Options of ``refguard bench ground``."""
    ap.add_argument("--split", default="all",
                    help="corpus split: dev, test, heldout, heldout2, heldout3, heldout4, heldout5, heldout6, "
                         "heldout7, heldout8, heldout9, heldout10, or all (default: dev + test; the heldout splits "
                         "only when named)")
    ap.add_argument("--class", dest="classes", action="append", default=None, help="only this class (repeatable)")
    ap.add_argument("--parser", default="offline", choices=("offline", "llm"), help="parser to use")
    ap.add_argument("--strategy", default="refguard", choices=("refguard", "hard-af", "early-commit"),
                    help="grounding strategy (default refguard)")
    ap.add_argument("--corpus-dir", default=None,
                    help="directory holding dev.jsonl / test.jsonl / heldout*.jsonl "
                         "(default: packaged)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    ap.add_argument("--quiet", action="store_true", help="do not list the misses")


def run(args: argparse.Namespace) -> int:
    """Run ``refguard bench ground`` from parsed arguments; returns the exit code."""
    splits = None if args.split == "all" else (args.split,)
    try:
        result = run_ground_bench(parser=args.parser, strategy=args.strategy, splits=splits,
                                  classes=args.classes, directory=args.corpus_dir)
    except RefguardError as e:
        print(f"refguard bench ground: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result.to_json(), indent=None if args.quiet else 1))
    else:
        print(format_report(result, show_misses=not args.quiet))
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="refguard bench ground",
                                 description="CE / ISR / deferral of parser + grounding on the scene-labelled corpus.")
    add_arguments(ap)
    return run(ap.parse_args(argv))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

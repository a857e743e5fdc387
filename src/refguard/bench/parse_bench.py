"""Parse benchmark: program exact match on ``refguard/data/parse_eval.jsonl``.

Each line of the evaluation set holds ``{"id", "split", "instruction", "expected":
{"primitives": [...]}}``. The splits, all written by hand:

- ``dev`` (112): written before any parser code; used while building the parser.
- ``test`` (32): written right after ``dev``, before any parser code; scored once when
  the parser was first complete (32/32) and not tuned on.
- ``test2`` (40) and ``test3`` (40): written later in deliberately different styles
  (casual speech, typos, passives, unseen nouns), each scored once before any change:
  35/40 and 33/40 on their first runs. Their failures were then fixed with general
  rules, so they now count as development data; two expectations were corrected after
  the first run: "between the two cups" -> two ``between`` anchors, and "the orange one"
  carries ``color: orange``.
- ``test4`` (40): paraphrases of the paper's S1-S6 templates and L = 2/4/6 sequences,
  including two instructions that must fail (missing anchor / target); 37/40 on the first
  run, then fixed the same way.
- ``test5`` (40): LIBERO-style household tasks with many nouns outside the lexicon;
  31/40 on the first run (spelling correction turned real words into vocabulary words:
  "sauce" -> "saucer"), then fixed the same way; two expectations broke the brief's
  head-noun rule ("soup can" -> ``can``, "ketchup bottle" -> ``bottle``) and were corrected.

An expected program with no primitives matches any produced program with no primitives
(the error text is not compared).

Program exact match (the paper's parsing metric) holds when the two programs have the
same number of primitives and, primitive by primitive, agree on:

- the action;
- the target: ``{"ref": "held"}`` on both sides, or the same head noun and colour;
- the anchors, in order: head noun, colour, relation and ``relates``;
- the anchor-free relations (as a multiset);
- the frame cue, only where a directional relation or a directional anchor-free
  constraint makes the frame matter.

Sizes, materials and constraints are not compared (the paper's metric does not name
them; constraints follow from the action and destination relation anyway).
"""

from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Sequence

from ..errors import ConfigError, QueryError, RefguardError
from ..language.query import ANCHOR_FREE_DIRECTIONAL, DIRECTIONAL

log = logging.getLogger(__name__)

#: Splits in reporting order; other split names in a file are reported after these.
SPLITS = ("dev", "test", "test2", "test3", "test4", "test5")


def _phrase_key(d: dict[str, Any]) -> tuple:
    if "ref" in d:
        return ("ref", d["ref"])
    attrs = d.get("attributes") or {}
    return ("obj", str(d.get("category")), attrs.get("color"))


def primitive_key(p: dict[str, Any]) -> tuple:
    """The comparable part of one primitive's JSON (see module docstring)."""
    anchors = tuple(_phrase_key(a) + (a.get("relation"), a.get("relates", "target")) for a in p.get("anchors") or [])
    af = tuple(sorted((a["relation"] if isinstance(a, dict) else a) for a in p.get("anchor_free") or []))
    needs_frame = any(a.get("relation") in DIRECTIONAL for a in p.get("anchors") or []) or any(
        r in ANCHOR_FREE_DIRECTIONAL for r in af)
    return (p.get("action"), _phrase_key(p.get("target") or {}), anchors, af,
            p.get("frame_cue", "unspecified") if needs_frame else None)


def program_key(program: dict[str, Any]) -> tuple:
    """The comparable form of a whole program's JSON."""
    return tuple(primitive_key(p) for p in program.get("primitives") or [])


def exact_match(expected: dict[str, Any], got: dict[str, Any]) -> bool:
    """Program exact match between an expected and a produced program (both JSON dicts)."""
    return program_key(expected) == program_key(got)


@dataclass(frozen=True)
class ParseBenchItem:
    id: str
    split: str
    instruction: str
    match: bool
    expected: dict[str, Any]
    got: dict[str, Any]
    seconds: float


@dataclass(frozen=True)
class ParseBenchResult:
    parser: str
    items: tuple[ParseBenchItem, ...]

    def split(self, name: str) -> tuple[ParseBenchItem, ...]:
        return tuple(i for i in self.items if i.split == name)

    @property
    def splits(self) -> tuple[str, ...]:
        """Split names present, known ones first in :data:`SPLITS` order."""
        present = list(dict.fromkeys(i.split for i in self.items))
        return tuple([s for s in SPLITS if s in present] + [s for s in present if s not in SPLITS])

    def accuracy(self, name: str | None = None) -> float:
        """Fraction of exact matches (in one split, or overall); 0.0 on an empty split."""
        items = self.items if name is None else self.split(name)
        return sum(i.match for i in items) / len(items) if items else 0.0

    @property
    def mean_ms(self) -> float:
        return 1000.0 * statistics.fmean(i.seconds for i in self.items) if self.items else 0.0

    @property
    def max_ms(self) -> float:
        return 1000.0 * max((i.seconds for i in self.items), default=0.0)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"parser": self.parser, "n": len(self.items),
                               "exact_match": self.accuracy(), "mean_ms": self.mean_ms, "max_ms": self.max_ms}
        out["splits"] = {}
        for s in self.splits:
            items = self.split(s)
            out["splits"][s] = {"n": len(items), "correct": sum(i.match for i in items),
                                "exact_match": self.accuracy(s)}
        out["failures"] = [{"id": i.id, "instruction": i.instruction, "expected": i.expected["primitives"],
                            "got": i.got.get("primitives"), "error": i.got.get("error")}
                           for i in self.items if not i.match]
        return out


def default_eval_path() -> Path:
    return Path(str(resources.files("refguard").joinpath("data", "parse_eval.jsonl")))


def load_eval_set(path: str | Path | None = None) -> list[dict[str, Any]]:
    """Read the evaluation set; raises RefguardError naming the line and field on bad rows."""
    p = Path(path) if path is not None else default_eval_path()
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except OSError as e:
        raise RefguardError(f"cannot read evaluation set {p}: {e.strerror or e}") from None
    rows = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError as e:
            raise QueryError(f"{p.name}:{n}", f"invalid JSON ({e.msg})") from None
        for key in ("id", "instruction", "expected"):
            if key not in row:
                raise QueryError(f"{p.name}:{n}.{key}", "missing")
        row.setdefault("split", "dev")
        rows.append(row)
    return rows


def _warm_up(parser: str) -> None:
    """Build the offline parser's tables before timing (one-off, ~0.1 s)."""
    if parser == "offline":
        from ..language import parse
        parse("pick the cup")


def run_parse_bench(path: str | Path | None = None, *, parser: str = "offline",
                    splits: Sequence[str] | None = None) -> ParseBenchResult:
    """Parse every instruction of the evaluation set (or of the named ``splits``) and
    score program exact match."""
    from ..language import parse  # local: the bench sits downstream of language

    _warm_up(parser)
    rows = load_eval_set(path)
    if splits is not None:
        have = sorted({r["split"] for r in rows})
        for name in splits:
            if name not in have:
                raise ConfigError("--split", f"no split named {name!r} in the evaluation set (have {', '.join(have)})")
    items = []
    for row in rows:
        if splits is not None and row["split"] not in splits:
            continue
        t0 = time.perf_counter()
        try:
            got = parse(row["instruction"], parser=parser).to_json()
        except RefguardError as e:
            got = {"instruction": row["instruction"], "primitives": [], "error": str(e)}
        dt = time.perf_counter() - t0
        items.append(ParseBenchItem(row["id"], row["split"], row["instruction"],
                                    exact_match(row["expected"], got), row["expected"], got, dt))
    return ParseBenchResult(parser, tuple(items))


def format_report(result: ParseBenchResult, *, show_failures: bool = True) -> str:
    """A short human-readable report."""
    lines = [f"parse benchmark ({result.parser} parser): program exact match"]
    for s in result.splits:
        items = result.split(s)
        lines.append(f"  {s:<6} {sum(i.match for i in items):>4}/{len(items):<4} "
                     f"{100 * result.accuracy(s):5.1f} %")
    lines.append(f"  all    {sum(i.match for i in result.items):>4}/{len(result.items):<4} "
                 f"{100 * result.accuracy():5.1f} %")
    lines.append(f"  time   mean {result.mean_ms:.3f} ms, max {result.max_ms:.3f} ms per instruction")
    if show_failures:
        for i in result.items:
            if not i.match:
                lines.append(f"  MISS [{i.id}] {i.instruction}")
                lines.append(f"       expected {json.dumps(i.expected['primitives'])}")
                lines.append(f"       got      {json.dumps(i.got.get('primitives'))} error={i.got.get('error')!r}")
    return "\n".join(lines)


def add_arguments(ap: argparse.ArgumentParser) -> None:
    """Options of ``refguard bench parse``."""
    ap.add_argument("--eval-set", default=None, help="evaluation JSONL (default: the packaged parse_eval.jsonl)")
    ap.add_argument("--parser", default="offline", choices=("offline", "llm"), help="parser to score")
    ap.add_argument("--split", default="all", help="which split to score (dev, test, test2, test3; default all)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    ap.add_argument("--quiet", action="store_true", help="do not list the failures")


def run(args: argparse.Namespace) -> int:
    """Run ``refguard bench parse`` from parsed arguments; returns the exit code."""
    splits = None if args.split == "all" else (args.split,)
    try:
        result = run_parse_bench(args.eval_set, parser=args.parser, splits=splits)
    except RefguardError as e:
        print(f"refguard bench parse: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result.to_json(), indent=None if args.quiet else 1))
    else:
        print(format_report(result, show_failures=not args.quiet))
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="refguard bench parse", description="Program exact match of the parser.")
    add_arguments(ap)
    return run(ap.parse_args(argv))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

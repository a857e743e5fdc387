"""``refguard parse``: instructions -> programs on the command line (interfaces.md section 3).

- ``refguard parse --json "INSTRUCTION"`` prints one JSON object; the exit status is 1
  when the instruction cannot be parsed (the object then has ``primitives: []`` and an
  ``error``), 0 otherwise.
- ``refguard parse --batch FILE.jsonl --json`` reads lines holding ``{"instruction": ...}``
  (other keys ignored; ``-`` reads standard input) and prints one JSON object per input
  line, in order. A line that is blank, not UTF-8, not valid JSON, too deep, too big, or
  has no string ``instruction`` gives an error object naming its line number and the
  reason, and processing continues (the rules of :func:`refguard.jsonio.read_batch`,
  shared with ``ground --batch``). The exit status is 0 when every line parsed, 1 when
  any line has an error, 2 when the file itself cannot be read.
- Without ``--json`` a readable view is printed instead (:func:`format_program`): every
  construct of the program (exclusions, "other", parts, regions, counts, negated and
  ranked anchors, ranked anchor-free constraints, frame conflicts) and the ``unparsed``
  spans with their offsets.
- ``--parser llm`` uses the OpenAI-compatible endpoint of :mod:`refguard.language.llm`.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Sequence, TextIO

from ..errors import RefguardError
from ..terminal import terminal_text
from .query import ObjectPhrase, Program

EXIT_OK, EXIT_UNPARSED, EXIT_USAGE = 0, 1, 2


_ORD = {1: "1st", 2: "2nd", 3: "3rd"}


def _ordinal(k: int) -> str:
    return _ORD.get(k, f"{k}th") if not 10 < k % 100 < 14 else f"{k}th"


def _attr_words(ph: ObjectPhrase) -> list[str]:
    order = ("size", "color", "material")
    d = dict(ph.attributes)
    return [d[k] for k in order if k in d] + [v for k, v in ph.attributes if k not in order]


def format_phrase(ph: ObjectPhrase) -> str:
    """A readable description of a phrase with every construct it carries:
    ``all red block``, ``other cup``, ``cup, not red``, ``top drawer of the wood cabinet``,
    ``table region center``, ``it (held object)``, ``the previous destination``."""
    if ph.is_held_ref:
        return "it (held object)"
    if ph.is_destination_ref:
        return "the previous destination"
    if ph.is_region:
        return f"{ph.category or 'table'} region {(ph.region or '').replace('_', ' ')}"
    words = []
    if ph.count is not None:
        words.append("all" if ph.count == "all" else str(ph.count))
    if ph.other:
        words.append("other")
    words += _attr_words(ph)
    words.append(ph.part or ph.category or "(any)")
    text = " ".join(words)
    if ph.part is not None and ph.category and ph.category not in ph.part:
        text += f" [{ph.category}]"
    if ph.part_of is not None:
        text += f" of the {format_phrase(ph.part_of)}"
    for e in ph.exclude:
        text += ", not " + (" ".join(_attr_words(e) + ([e.category] if e.category else [])) or "(any)")
    return text


def _spans(spans) -> str:
    return ", ".join(f"'{s.text}' ({s.start}-{s.end})" for s in spans)


def format_program(program: Program, *, coverage: bool = True) -> str:
    """A readable, indented view of a program: per primitive the action and target, then
    its anchors (``not`` for a negated one, the rank of a superlative), anchor-free
    constraints with their ranks, the frame cue or the conflicting cues, constraints and
    the unparsed words; words outside any primitive are listed last. With ``coverage``
    (keyword-only, default True) a last line names the content words the program neither
    represents nor reports (:func:`refguard.language.coverage.check`), if any."""
    lines = [program.instruction]
    if program.error:
        lines.append(f"  error: {program.error}")
    inside: set = set()
    for k, p in enumerate(program.primitives, 1):
        lines.append(f"  {k}. {p.action:<5} {format_phrase(p.target)}")
        for j, a in enumerate(p.anchors):
            rel = a.relation.replace("_", " ")
            if a.rank != 1:
                rel = f"{_ordinal(a.rank)} {rel}"
            if a.negated:
                rel = f"not {rel}"
            of = "" if a.relates == "target" else f"   (qualifies anchor {a.relates})"
            lines.append(f"       [{j}] {rel} {format_phrase(a.phrase)}{of}")
        for r, n in p.anchor_free_items:
            lines.append(f"       {r}" + (f" (rank {n}: {_ordinal(n)})" if n != 1 else ""))
        if p.frame_conflict:
            lines.append(f"       frame: conflict between {' and '.join(p.frame_conflict)} (to clarify)")
        elif p.frame_cue != "unspecified":
            lines.append(f"       frame: {p.frame_cue}")
        lines.append(f"       constraints: {', '.join(p.constraints) or '-'}")
        if p.unparsed:
            lines.append(f"       unparsed: {_spans(p.unparsed)}  (will not execute)")
            inside.update(p.unparsed)
    rest = [s for s in program.unparsed if s not in inside]
    if rest:
        lines.append(f"  unparsed: {_spans(rest)}")
    if coverage and program.primitives:
        from .coverage import check

        rep = check(program.instruction, program)
        if rep.lost:
            lines.append("  coverage: not represented and not reported: "
                         + ", ".join(f"'{w}' ({s}-{e})" for w, s, e in rep.lost))
        for t, s0, e0, why in rep.bad_spans:
            lines.append(f"  coverage: bad span '{t}' ({s0}-{e0}): {why}")
    return "\n".join(lines)


def _error_object(error: str, instruction: str = "") -> dict[str, Any]:
    """The parse JSON of a line or instruction that gave no program: ``instruction`` is the
    line's text when it had one, else ``""`` (the field is always a string, as in
    ``ground --batch``'s error objects)."""
    return {"instruction": instruction, "primitives": [], "error": error, "unparsed": []}


def _parse_one(instruction: str, parser: str) -> Program:
    from . import parse

    return parse(instruction, parser=parser)


def _batch(path: str, parser: str, as_json: bool, out: TextIO) -> int:
    """``parse --batch``: one result per input line, in order, under the line rules of
    :func:`refguard.jsonio.read_batch` (shared with ``ground --batch``). Exit status 0 when
    every line parsed, 1 when any line has an error, 2 when the file cannot be read."""
    from ..jsonio import read_batch

    failed = False
    try:
        for line in read_batch(path):
            n, rec = line.number, line.value
            result: dict[str, Any]
            if line.error is not None:
                result = _error_object(line.error)
            elif not isinstance(rec, dict):
                result = _error_object(f"line {n}: expected a JSON object")
            elif "instruction" not in rec:
                result = _error_object(f"line {n}: instruction: is required")
            elif not isinstance(rec["instruction"], str):
                result = _error_object(f"line {n}: instruction: expected a string")
            else:
                try:
                    result = _parse_one(rec["instruction"], parser).to_json()
                except RefguardError as e:
                    result = _error_object(f"line {n}: {e}", rec["instruction"])
            failed = failed or bool(result.get("error"))
            if as_json:
                out.write(json.dumps(result) + "\n")
            else:
                prog = Program(str(result.get("instruction")), (), result.get("error")) if result.get("error") and \
                    not result.get("primitives") else Program.from_json(result)
                out.write(terminal_text(format_program(prog), keep_newlines=True) + "\n")
            out.flush()
    except RefguardError as e:  # the file itself cannot be read
        print(f"error: {e}", file=sys.stderr)
        return EXIT_USAGE
    return EXIT_UNPARSED if failed else EXIT_OK


def cmd_parse(args: argparse.Namespace, *, out: TextIO | None = None) -> int:
    """Run ``refguard parse`` from parsed arguments; returns the exit status."""
    out = out or sys.stdout
    if args.batch is not None:
        if args.instruction is not None:
            print("error: give either an INSTRUCTION or --batch FILE, not both", file=sys.stderr)
            return EXIT_USAGE
        return _batch(args.batch, args.parser, args.json, out)
    if args.instruction is None:
        print("error: instruction: give an INSTRUCTION or --batch FILE.jsonl", file=sys.stderr)
        return EXIT_USAGE
    try:
        program = _parse_one(args.instruction, args.parser)
    except RefguardError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_USAGE
    out.write((json.dumps(program.to_json()) if args.json
               else terminal_text(format_program(program), keep_newlines=True)) + "\n")
    return EXIT_OK if program.ok else EXIT_UNPARSED


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("instruction", nargs="?", help="the instruction to parse")
    p.add_argument("--json", action="store_true", help="print the program JSON (interfaces.md section 3)")
    p.add_argument("--batch", metavar="FILE.jsonl", help='lines of {"instruction": ...}; "-" reads stdin')
    p.add_argument("--parser", default="offline", choices=["offline", "llm"],
                   help="offline (default, deterministic) or llm (OpenAI-compatible endpoint, see docs)")


def add_parse_command(sub) -> None:
    """Register ``parse`` on the top-level CLI's subparsers."""
    p = sub.add_parser("parse", help="parse an instruction into primitive queries")
    add_arguments(p)
    p.set_defaults(func=cmd_parse)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="refguard parse", description="Parse instructions into primitive queries.")
    add_arguments(ap)
    return cmd_parse(ap.parse_args(argv))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

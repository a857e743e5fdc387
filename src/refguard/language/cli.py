"""``refguard parse``: instructions -> programs on the command line (interfaces.md section 3).

- ``refguard parse --json "INSTRUCTION"`` prints one JSON object; the exit status is 1
  when the instruction cannot be parsed (the object then has ``primitives: []`` and an
  ``error``), 0 otherwise.
- ``refguard parse --batch FILE.jsonl --json`` reads lines holding ``{"instruction": ...}``
  (other keys ignored; ``-`` reads standard input) and prints one JSON object per input
  line, in order. A line that is not valid JSON, or has no string ``instruction``, gives
  an error object for that line and processing continues. The exit status is 0 unless
  the file itself cannot be read (then a message on stderr and status 2).
- Without ``--json`` a readable view is printed instead.
- ``--parser llm`` uses the OpenAI-compatible endpoint of :mod:`refguard.language.llm`.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Sequence, TextIO

from ..errors import RefguardError
from .query import Program

EXIT_OK, EXIT_UNPARSED, EXIT_USAGE = 0, 1, 2


def format_program(program: Program) -> str:
    """A readable, indented view of a program."""
    lines = [program.instruction]
    if program.error:
        lines.append(f"  error: {program.error}")
    for k, p in enumerate(program.primitives, 1):
        held = "  (held object)" if p.target.is_held_ref else ""
        lines.append(f"  {k}. {p.action:<5} {p.target.describe()}{held}")
        for j, a in enumerate(p.anchors):
            rel = a.relation.replace("_", " ")
            of = "" if a.relates == "target" else f"   (qualifies anchor {a.relates})"
            lines.append(f"       [{j}] {rel} {a.phrase.describe()}{of}")
        for r in p.anchor_free:
            lines.append(f"       {r}")
        if p.frame_cue != "unspecified":
            lines.append(f"       frame: {p.frame_cue}")
        lines.append(f"       constraints: {', '.join(p.constraints) or '-'}")
    return "\n".join(lines)


def _error_object(error: str, instruction: Any = None) -> dict[str, Any]:
    return {"instruction": instruction, "primitives": [], "error": error}


def _parse_one(instruction: str, parser: str) -> Program:
    from . import parse

    return parse(instruction, parser=parser)


def _batch(path: str, parser: str, as_json: bool, out: TextIO) -> int:
    try:
        fh: TextIO = sys.stdin if path == "-" else open(path, encoding="utf-8")
        with fh:
            lines = fh.read().splitlines()
    except FileNotFoundError:
        print(f"error: --batch: file not found: {path}", file=sys.stderr)
        return EXIT_USAGE
    except (OSError, UnicodeDecodeError) as e:
        reason = getattr(e, "strerror", None) or str(e)
        print(f"error: --batch: cannot read {path}: {reason}", file=sys.stderr)
        return EXIT_USAGE
    for n, line in enumerate(lines, 1):
        result: dict[str, Any]
        if not line.strip():
            result = _error_object(f"line {n}: blank line")
        else:
            try:
                rec = json.loads(line)
            except json.JSONDecodeError as e:
                rec = None
                result = _error_object(f"line {n}: not valid JSON: {e.msg}")
            if rec is not None or line.strip() == "null":
                instruction = rec.get("instruction") if isinstance(rec, dict) else None
                if not isinstance(rec, dict):
                    result = _error_object(f"line {n}: expected a JSON object")
                elif not isinstance(instruction, str):
                    result = _error_object(f"line {n}: instruction: expected a string", instruction)
                else:
                    try:
                        result = _parse_one(instruction, parser).to_json()
                    except RefguardError as e:
                        result = _error_object(f"line {n}: {e}", instruction)
        if as_json:
            out.write(json.dumps(result) + "\n")
        else:
            prog = Program(str(result.get("instruction")), (), result.get("error")) if result.get("error") and \
                not result.get("primitives") else Program.from_json(result)
            out.write(format_program(prog) + "\n")
    out.flush()
    return EXIT_OK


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
    out.write((json.dumps(program.to_json()) if args.json else format_program(program)) + "\n")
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

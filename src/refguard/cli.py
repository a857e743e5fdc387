"""The ``refguard`` command line.

Subcommands: ``parse``, ``ground``, ``bench``, ``demo``, ``run``, ``calibrate``. Each
subcommand's options map onto a config dataclass; heavy modules (simulator, benchmarks)
are imported only when their subcommand runs, so ``refguard parse`` and ``refguard ground``
start fast and need only the core install.

User mistakes (bad files, bad options, malformed scenes) print ``error: <field>: <reason>``
and exit with status 2; they never print a traceback. An unexpected exception (a bug) prints
one line, ``error: internal error: <type>: <message> (run with --debug for the traceback)``,
and exits with status 3; ``--debug`` (anywhere on the command line) shows the traceback.
Terminal output escapes control characters and survives any Unicode
(:func:`refguard.terminal.terminal_text`).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import traceback
from typing import Any, Callable, TextIO

from .errors import RefguardError

EXIT_OK, EXIT_FAIL, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3


class CliError(RefguardError):
    """A user mistake on the command line."""


def _fail(msg: str) -> int:
    from .terminal import terminal_text
    print(f"error: {terminal_text(msg)}", file=sys.stderr)
    return EXIT_USAGE


def scene_error_text(e: "Any") -> str:
    """A :class:`SceneError` as a batch line reports it: its field under ``scene``
    (``scene.objects[2].size: ...``); a field that already is the scene itself stays
    ``scene: ...`` (never ``scene.scene``)."""
    return str(e) if e.field == "scene" or e.field.startswith("scene.") else f"scene.{e}"


# ----------------------------------------------------------------------------------------
# ground
# ----------------------------------------------------------------------------------------

def _grounding_config(args) -> "Any":
    from .grounding import GroundingConfig
    from .policy import PolicyConfig
    policy = PolicyConfig.load(args.config) if args.config else PolicyConfig.preset(args.policy)
    return GroundingConfig(strategy=args.strategy, policy=policy)


def _parse(instruction: str, parser: str):
    from .language import parse
    return parse(instruction, parser=parser)


def _ground_one(scene, instruction: str, cfg, parser: str):
    from .grounding import ground_program
    program = _parse(instruction, parser)
    return ground_program(scene, program, config=cfg)


def _print_result_table(result, scene) -> None:
    from rich.console import Console
    from rich.markup import escape as _markup
    from rich.table import Table
    from .terminal import terminal_text

    def escape(text: object) -> str:  # rich markup escaped, control characters made visible
        return _markup(terminal_text(text))

    con = Console()
    con.print(f"[bold]instruction:[/bold] {escape(result.instruction)}")
    if result.error:
        con.print(f"[red]error:[/red] {escape(result.error)}")
        return
    colours = {"execute": "green", "clarify": "yellow", "reobserve": "cyan", "abort": "red"}
    for k, c in enumerate(result.primitives):
        t = Table(title=f"primitive {k + 1}: {c.action}", show_lines=False)
        for col in ("target", "anchors", "frame", "score", "weight"):
            t.add_column(col, justify="right" if col in ("score", "weight") else "left")
        for h in c.hypotheses[:10]:
            t.add_row(escape(h.target), escape(", ".join(h.anchors) or "-"), escape(h.frame), f"{h.score:.2f}",
                      f"{h.weight:.3f}")
        con.print(t)
        belief = "  ".join(f"{escape(oid)} {w:.2f}" for oid, w in c.belief[:6])
        con.print(f"belief: {belief or '(empty)'}")
        con.print(f"p1={c.p1:.2f}  p2={c.p2:.2f}  H={c.entropy:.2f}  kappa={c.kappa:.2f}")
        spans = c.query.unparsed if c.query is not None else ()
        if spans:
            words = ", ".join(f"'{escape(s.text)}' ({s.start}-{s.end})" for s in spans)
            con.print(f"[magenta]unparsed:[/magenta] {words}")
        if c.plural:
            con.print(f"plural: {escape(', '.join(c.plural))} (one pick/place per member, in this order)")
        col = colours.get(c.decision, "white")
        line = f"[bold {col}]{c.decision.upper()}[/bold {col}] ({c.reason})"
        if c.executed:
            line += f" target={escape(c.target)} referent={escape(c.referent)}"
        elif c.detail:
            line += f": {escape(c.detail)}"
        con.print(line)
        if c.question:
            con.print(f"[yellow]question:[/yellow] {escape(c.question)}")
    for note in result.notes:
        con.print(f"[blue]note:[/blue] {escape(note)}")


def _interactive(scene, instruction: str, cfg, parser: str, *, ask: Callable[[str], str] = input,
                 out: TextIO = sys.stdout, max_rounds: int = 3):
    """Ground, and on CLARIFY put the question to the terminal, refine and re-ground
    (through ground_program, so references to earlier primitives, 'other' and plural
    expansion work as in the non-interactive run)."""
    from dataclasses import replace
    from .clarify import Rejected, Unclear, apply_answer
    from .grounding import GroundingResult, ground_program
    from .language import parse_reply
    program = _parse(instruction, parser)
    if not program.ok:
        return GroundingResult(instruction, (), program.error)

    def on_clarify(c, current, ctx):
        if not c.question:
            return None
        try:
            reply = ask(f"{c.question}\n> ")
        except EOFError:
            return None
        try:
            return apply_answer(c, parse_reply(reply, n_options=len(c.options) or None), current)
        except Rejected:
            return replace(c, decision="abort", reason="user-rejected", question=None, target=None, referent=None)
        except Unclear as e:
            print(f"(sorry, I did not understand: {e})", file=out)
            return c.query  # ask again (counts as a round)

    return ground_program(scene, program, config=cfg, on_clarify=on_clarify, max_rounds=max_rounds)


def _ask_terminal(question: str) -> str:
    """Put a question to the person at the terminal (on stderr, so --json stdout stays
    clean); a reply is read up to MAX_INSTRUCTION_CHARS + 1 characters (the rest of a longer
    line is dropped)."""
    from .terminal import terminal_text
    from .limits import MAX_INSTRUCTION_CHARS
    sys.stderr.write(terminal_text(question, keep_newlines=True))
    sys.stderr.flush()
    line = sys.stdin.readline(MAX_INSTRUCTION_CHARS + 1)
    if not line:
        raise EOFError
    if len(line) > MAX_INSTRUCTION_CHARS and not line.endswith("\n"):
        rest = line
        while rest and not rest.endswith("\n"):  # the reply parser calls it unclear; drop the rest
            rest = sys.stdin.readline(1 << 16)
    return line.rstrip("\n")


def _ground_batch(path: str, cfg, parser: str, *, debug: bool = False) -> int:
    """``ground --batch``: one JSON result per input line, in order (the line rules of
    :func:`refguard.jsonio.read_batch`, shared with ``parse --batch``). A bad line gives
    ``{"instruction", "primitives": [], "error": "line N: <reason>"}`` and the next line is
    read; an unexpected failure on one line is reported on that line too. Exit status 0
    when every line grounded without an error, 1 when any line has one, 2 when the file
    cannot be read."""
    from .jsonio import read_batch
    from .scene import parse_scene
    from .errors import SceneError
    failed = False
    for line in read_batch(path):
        n, rec, err = line.number, line.value, line.error
        instruction = rec.get("instruction", "") if isinstance(rec, dict) else ""
        if err is None and not isinstance(rec, dict):
            err = f"line {n}: expected a JSON object with 'scene' and 'instruction'"
        if err is None and "instruction" not in rec:
            err = f"line {n}: instruction: is required"
        if err is None and not isinstance(instruction, str):
            err = f"line {n}: instruction: expected a string"
        if err is None and "scene" not in rec:
            err = f"line {n}: scene: is required"
        res: dict[str, Any] = {}
        if err is None:
            try:
                scene = parse_scene(rec["scene"])
                res = _ground_one(scene, instruction, cfg, parser).to_json()
            except SceneError as e:
                err = f"line {n}: {scene_error_text(e)}"
            except RefguardError as e:
                err = f"line {n}: {e}"
            except (KeyboardInterrupt, BrokenPipeError):
                raise
            except Exception as e:  # noqa: BLE001 -- one line's failure must not lose the rest
                if debug:
                    traceback.print_exc()
                err = f"line {n}: {internal_error_text(e)}"
        if err is not None:
            res = {"instruction": instruction if isinstance(instruction, str) else "",
                   "primitives": [], "error": err}
        failed = failed or bool(res.get("error"))
        print(json.dumps(res), flush=True)
    return EXIT_FAIL if failed else EXIT_OK


def internal_error_text(e: BaseException) -> str:
    """One line for an unexpected exception (a bug, not a user mistake): its type and
    message, and where to see the traceback."""
    msg = " ".join(str(e).split())[:200]
    return f"internal error: {type(e).__name__}{': ' + msg if msg else ''} (run with --debug for the traceback)"


def cmd_ground(args) -> int:
    from .scene import parse_scene, load_scene
    from .errors import SceneError
    try:
        cfg = _grounding_config(args)
    except RefguardError as e:
        return _fail(str(e))
    if args.batch:
        if args.scene or args.instruction:
            return _fail("--batch takes scenes and instructions from the file; drop --scene and INSTRUCTION")
        return _ground_batch(args.batch, cfg, args.parser, debug=getattr(args, "debug", False))
    if not args.scene:
        return _fail("--scene: is required (or use --batch FILE.jsonl)")
    if args.instruction is None:
        return _fail("INSTRUCTION: is required")
    try:
        scene = load_scene(args.scene)
    except SceneError as e:
        return _fail(str(e) if e.field.startswith("scene") else f"scene: {e}")
    try:
        if args.interactive:
            result = _interactive(scene, args.instruction, cfg, args.parser, ask=_ask_terminal, out=sys.stderr)
        else:
            result = _ground_one(scene, args.instruction, cfg, args.parser)
    except RefguardError as e:
        return _fail(str(e))
    if args.json:
        print(json.dumps(result.to_json(), indent=None))
    else:
        _print_result_table(result, scene)
    return EXIT_FAIL if result.error else EXIT_OK


def add_ground(sub) -> None:
    p = sub.add_parser("ground", help="ground an instruction against a scene file")
    p.add_argument("instruction", nargs="?", help="the instruction to ground")
    p.add_argument("--scene", help="refguard.scene/v1 JSON file")
    p.add_argument("--json", action="store_true", help="print the contract JSON (interfaces.md section 4)")
    p.add_argument("--batch", metavar="FILE.jsonl", help="lines of {\"scene\": ..., \"instruction\": ...}")
    p.add_argument("--strategy", default="refguard", choices=["refguard", "hard-af", "early-commit"])
    p.add_argument("--policy", default="default", choices=["default", "paper"], help="threshold preset")
    p.add_argument("--config", help="policy thresholds JSON (e.g. written by `refguard calibrate`)")
    p.add_argument("--parser", default="offline", choices=["offline", "llm"])
    p.add_argument("--interactive", action="store_true", help="ask clarification questions in the terminal")
    p.set_defaults(func=cmd_ground)


# ----------------------------------------------------------------------------------------
# entry point
# ----------------------------------------------------------------------------------------

def _optional(module: str, adder: str, sub) -> None:
    """Register a subcommand whose code lives in another module (imported lazily)."""
    import importlib
    try:
        mod = importlib.import_module(module)
    except ImportError as e:  # an optional extra is missing; the core CLI still works
        logging.getLogger(__name__).debug("subcommand module %s unavailable: %s", module, e)
        return
    getattr(mod, adder)(sub)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="refguard", description=__doc__.split("\n\n")[0])
    p.add_argument("-v", "--verbose", action="store_true", help="log at INFO level")
    p.add_argument("--debug", action="store_true",
                   help="show the traceback of an unexpected error (may also follow the subcommand)")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    _optional("refguard.language.cli", "add_parse_command", sub)
    add_ground(sub)
    _optional("refguard.bench.cli", "add_bench_command", sub)
    _optional("refguard.sim.cli", "add_sim_commands", sub)
    _optional("refguard.runtime.cli", "add_run_command", sub)
    _optional("refguard.eval.cli", "add_eval_commands", sub)
    _optional("refguard.serve.cli", "add_serve_command", sub)
    return p


def _take_debug(argv: list[str]) -> tuple[list[str], bool]:
    """(argv without ``--debug``, whether it was given): the flag may stand anywhere
    before a ``--`` separator, so ``refguard ground ... --debug`` works too."""
    stop = argv.index("--") if "--" in argv else len(argv)
    if "--debug" not in argv[:stop]:
        return argv, False
    return [a for k, a in enumerate(argv) if not (a == "--debug" and k < stop)], True


def _survive_any_text() -> None:
    """Text the terminal's encoding cannot carry (a lone surrogate, any character on an
    ASCII terminal) is written as a backslash escape instead of raising."""
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            try:
                reconfigure(errors="backslashreplace")
            except (ValueError, OSError):  # a stream that cannot change (closed, detached)
                pass


def main(argv: list[str] | None = None) -> int:
    argv, debug = _take_debug(list(sys.argv[1:] if argv is None else argv))
    _survive_any_text()
    parser = build_parser()
    args = parser.parse_args(argv)
    args.debug = debug
    logging.basicConfig(level=logging.INFO if getattr(args, "verbose", False) else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    if not getattr(args, "func", None):
        parser.print_help()
        return EXIT_USAGE
    try:
        return int(args.func(args) or 0)
    except RefguardError as e:
        return _fail(str(e))
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except Exception as e:  # noqa: BLE001 -- a bug: one line, the traceback only with --debug
        if debug:
            traceback.print_exc()
        print(f"error: {internal_error_text(e)}", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())

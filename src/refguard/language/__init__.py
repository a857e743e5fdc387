"""Language: instructions -> primitive queries; clarification replies -> constraints.

Public API::

    parse(instruction, *, parser="offline") -> Program
    parse_reply(text, *, n_options=None) -> Answer
    OfflineParser, LLMParser
"""

from __future__ import annotations

from .parser import OfflineParser, parse_offline
from .query import (AnchorFreeAnswer, AnchorPhrase, Answer, AttributeAnswer, FrameAnswer, ObjectPhrase,
                    OptionAnswer, PrimitiveQuery, Program, RejectAnswer, RelationAnswer, UnclearAnswer)
from .replies import parse_reply

PARSERS = ("offline", "llm")


def parse(instruction: str, *, parser: str = "offline", guard: bool = True) -> Program:
    """Parse an instruction into a :class:`Program`.

    ``parser="offline"`` (default) is the deterministic chunker of ``parser.py``; it never
    raises on bad input. ``parser="llm"`` asks an OpenAI-compatible endpoint configured by
    ``REFGUARD_LLM_BASE_URL`` / ``REFGUARD_LLM_MODEL`` / ``REFGUARD_LLM_API_KEY`` and
    raises :class:`~refguard.language.llm.LLMError` when the endpoint is unreachable or
    its reply is invalid.

    ``guard`` (default on) runs the independent coverage checker (``coverage.py``) over the
    offline parser's program and reports every content word it finds neither represented
    nor reported as an ``unparsed`` span on every primitive, so a word the parser dropped
    blocks execution instead of being lost: two independent accounts of the sentence must
    agree before the robot moves. ``guard=False`` gives the parser's own program (what
    ``refguard bench parse`` and the coverage tests score). The LLM parser always guards.

    An instruction longer than :data:`refguard.limits.MAX_INSTRUCTION_CHARS` is not parsed
    by either parser, and a program of more than :data:`refguard.limits.MAX_PRIMITIVES`
    primitives is not returned: the program has no primitives and an ``error`` naming the
    limit.
    """
    from ..limits import MAX_INSTRUCTION_CHARS

    if isinstance(instruction, str) and len(instruction) > MAX_INSTRUCTION_CHARS:
        return Program(instruction, (), f"instruction: {len(instruction):,} characters, more than the limit "
                                        f"of {MAX_INSTRUCTION_CHARS:,} (MAX_INSTRUCTION_CHARS)")
    if parser == "offline":
        program = parse_offline(instruction)
        if guard:
            from .coverage import report_lost

            program = report_lost(program)
        return _within_step_limit(program)
    if parser == "llm":
        from .llm import LLMParser

        return _within_step_limit(LLMParser.from_env().parse(instruction))
    from ..errors import ConfigError

    raise ConfigError("parser", f"must be one of {', '.join(PARSERS)}, got {parser!r}")


def _within_step_limit(program: Program) -> Program:
    """``program``, or an error program when it has more primitives than MAX_PRIMITIVES."""
    from ..limits import MAX_PRIMITIVES

    n = len(program.primitives)
    if n <= MAX_PRIMITIVES:
        return program
    return Program(program.instruction, (), f"instruction: {n} steps, more than the limit of {MAX_PRIMITIVES} "
                                            f"(MAX_PRIMITIVES)")


def __getattr__(name: str):
    if name in ("LLMParser", "LLMError", "LLMConfig"):
        from . import llm

        return getattr(llm, name)
    raise AttributeError(name)


__all__ = [
    "parse", "parse_reply", "OfflineParser", "LLMParser", "LLMError", "LLMConfig", "PARSERS",
    "Program", "PrimitiveQuery", "ObjectPhrase", "AnchorPhrase",
    "Answer", "FrameAnswer", "AttributeAnswer", "RelationAnswer", "AnchorFreeAnswer", "OptionAnswer",
    "RejectAnswer", "UnclearAnswer",
]

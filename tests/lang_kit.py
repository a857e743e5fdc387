"""What the parser tests read of a parse: its primitives as JSON and their unparsed spans.

``guard=False`` gives the parser's own program (as ``refguard bench parse`` scores it),
without the coverage checker's safety net that reports any word the program lost."""
from __future__ import annotations

from refguard.language import parse


def prims(text: str, *, guard: bool = True) -> list[dict]:
    """The primitives of ``text``'s program (the parse must succeed)."""
    p = parse(text, guard=guard)
    assert p.error is None, f"{text!r}: {p.error}"
    return p.to_json()["primitives"]


def one(text: str, *, guard: bool = True) -> dict:
    """The one primitive of ``text``'s program."""
    ps = prims(text, guard=guard)
    assert len(ps) == 1, ps
    return ps[0]


def spans(d: dict) -> list[str]:
    """The unparsed span texts of a program or primitive (JSON)."""
    return [s["text"] for s in d.get("unparsed") or []]

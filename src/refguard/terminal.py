"""Text bound for a terminal: whatever a scene or an instruction holds (ANSI escape codes,
bell characters, lone surrogates, any Unicode) prints as visible, harmless text."""

from __future__ import annotations


def terminal_text(text: object, *, keep_newlines: bool = False) -> str:
    """``text`` with every character that is not printable (control characters such as
    ESC, lone surrogates, unassigned code points) written as its Python escape
    (``\\x1b``, ``\\ud800``); printable characters, of any script, stay as they are.
    ``keep_newlines`` keeps ``\\n`` (for multi-line views)."""
    s = str(text)
    if s.isprintable():
        return s
    out = []
    for ch in s:
        if ch.isprintable() or (keep_newlines and ch == "\n"):
            out.append(ch)
        else:
            out.append(ch.encode("unicode_escape", errors="backslashreplace").decode("ascii"))
    return "".join(out)

"""Fuzzing the offline parser and the reply parser: 10,000 random strings and word salads.

Every input must give a structured result without an exception: a Program that is
either ``ok`` (and round-trips through JSON and the query validators) or has
``primitives == ()`` and a non-empty ``error``.
"""

from __future__ import annotations

import random
import string

from refguard.language import OfflineParser, Program, parse, parse_reply
from refguard.language.lexicon import REL_PATTERNS, load_lexicon
from refguard.language.query import Answer

_PARSER = OfflineParser()
_LEX = load_lexicon()
_VOCAB = sorted(set(
    list(_LEX.category_words)[:150] + list(_LEX.color_words) + list(_LEX.size_words)
    + [p for p, _ in REL_PATTERNS][:120]
    + "pick put place grab take move drop set it them then and , . ; the a my your left right of to from "
      "between one red near on in under behind front camera robot view perspective me not please could you "
      "out off up down back first next last 2 twenty very !".split()))
_CHARS = string.ascii_letters + string.digits + string.punctuation + " \t\n" + "éüñ中🍎\u2019\u2014\x00"


def _check(text: str) -> None:
    p = _PARSER.parse(text)
    assert isinstance(p, Program) and p.instruction == text
    if p.error is None:
        assert p.primitives, text
        assert Program.from_json(p.to_json()) == p, text
    else:
        assert p.primitives == () and isinstance(p.error, str) and p.error, text
        assert not p.error.startswith("internal parser error"), (text, p.error)  # a bug, caught defensively
    for u in p.unparsed:
        assert text[u.start:u.end] == u.text, (text, u)


def test_fuzz_10000_random_inputs():
    rng = random.Random(20240613)
    n_ok = 0
    for k in range(10_000):
        mode = 3 if k % 8 == 7 else k % 3
        if mode == 0:  # random characters
            text = "".join(rng.choice(_CHARS) for _ in range(rng.randint(0, 60)))
        elif mode == 1:  # word salad from the parser's own vocabulary
            text = " ".join(rng.choice(_VOCAB) for _ in range(rng.randint(0, 25)))
        elif mode == 2:  # salad with random typos
            words = [rng.choice(_VOCAB) for _ in range(rng.randint(1, 15))]
            for i in range(len(words)):
                w = words[i]
                if len(w) > 3 and rng.random() < 0.3:
                    j = rng.randrange(len(w) - 1)
                    words[i] = w[:j] + w[j + 1] + w[j] + w[j + 2:]
            text = " ".join(words)
        else:  # long mixed input (one in eight)
            text = " ".join(rng.choice(_VOCAB + ["xqz", "blorp", "", "-", "--"]) for _ in range(rng.randint(30, 100)))
        _check(text)
        if k % 97 == 0:
            assert isinstance(parse_reply(text, n_options=rng.choice([None, 1, 2, 3])), Answer)
        n_ok += 1
    assert n_ok == 10_000


def test_huge_input_is_bounded():
    text = "pick the red cup near the bowl and put it on the plate, " * 2000
    # speed is measured by `refguard bench parse`, not asserted here; the bound is the input limit
    p = parse(text)
    assert p.primitives == () and "MAX_INSTRUCTION_CHARS" in (p.error or ""), p.error
    inner = _PARSER.parse(text)  # the offline parser alone reads a bounded prefix of its words
    assert len(inner.instruction) == len(text) and (inner.ok or inner.error)

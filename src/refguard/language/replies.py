"""Clarification replies -> constraints on the same primitive (paper Section II-E).

After a ``clarify`` decision the user's reply is parsed into one :class:`Answer`; the
grounding side (``clarify.apply_answer``) adds it to the primitive and re-grounds.

A descriptive reply ("the one just left of the mug from my view", "the blue one", "the
second one from the left") is read by the instruction parser itself, through its public
entry point: the reply is parsed as the referring expression of a pick ("pick the one just
left of the mug from my view") and the resulting target phrase, anchors, anchor-free
constraints and frame cue become the answer. The reply must be fully understood: its
content words are checked with :mod:`refguard.language.coverage`, and a reply with a word
the program does not represent (or an ``unparsed`` span) is :class:`UnclearAnswer`
quoting the word, never a guess.

Precedence when a reply says several things (one Answer is returned):

1. reject ("neither", "none", "never mind", "cancel", "no" alone, "none of them")
   -> :class:`RejectAnswer`;
2. exclusion: "not that one", "the other one", "a different one" -> :class:`ExcludeAnswer`
   with ``inner`` None (not the proposed option); "not the red one", "anything but the
   mug", "not the second one", "not the one on the left" -> :class:`ExcludeAnswer` whose
   ``inner`` is the answer the rest of the reply gives (read by the rules below);
3. an option ordinal ("the first one", "the second", "number 2", "the latter", "2")
   -> :class:`OptionAnswer` (0-based; checked against ``n_options`` when given). An
   ordinal counted from a side is a rank instead: "the first one from the left" ->
   :class:`AnchorFreeAnswer` ``leftmost``; "the second one from the right" -> ``rightmost``
   rank 2; "the last one from the left" -> ``rightmost``;
4. a relation to an anchor ("the one near the plate") -> :class:`RelationAnswer`;
5. an anchor-free constraint ("the left one", "the leftmost", "the one in the middle",
   "the one closest to me", "the bigger one" -> ``largest``, "the smaller one" ->
   ``smallest``, "the taller one" -> ``tallest``) -> :class:`AnchorFreeAnswer` (with its
   rank);
6. an attribute ("the red one", "the small one", "the wooden one")
   -> :class:`AttributeAnswer` (colour before size before material before others);
7. a frame cue alone ("from my view", "yours", "the camera's") -> :class:`FrameAnswer`;
   then a bare category ("the mug") -> ``AttributeAnswer("category", "mug")`` (a lone
   word must be a lexicon noun);
8. otherwise :class:`UnclearAnswer` with the reason. "yes" / "ok" / "correct" are
   :class:`UnclearAnswer` whose ``text`` is the reply: they say which option only when the
   question offered one (the grounding side checks that).

A frame cue stated with a relation or anchor-free constraint travels on that answer's
``frame_cue``.
"""

from __future__ import annotations

import re
import unicodedata

from ..errors import ConfigError
from .lexicon import load_lexicon
from .query import (AnchorFreeAnswer, AnchorPhrase, Answer, AttributeAnswer, ExcludeAnswer, FrameAnswer,
                    OptionAnswer, Program, RejectAnswer, RelationAnswer, UnclearAnswer)

_REJECT_WORDS = {"neither", "none", "nevermind", "cancel", "abort", "stop", "nothing", "quit", "nope", "nah",
                 "noone", "halt"}
_REJECT_PHRASES = ("never mind", "forget it", "forget about it", "no one", "not any", "do not", "none of them",
                   "neither of them", "neither one", "no thanks", "no thank you", "not those", "not these",
                   "leave it", "skip it", "skip this", "no way", "nothing at all", "not at all",
                   "wrong objects", "none of those", "none of these", "not any of them", "not either",
                   "not either of them", "not either one", "neither of those", "neither of these")
_ORDINAL_INDEX = {"first": 0, "1st": 0, "second": 1, "2nd": 1, "third": 2, "3rd": 2, "fourth": 3, "4th": 3,
                  "fifth": 4, "5th": 4, "sixth": 5, "6th": 5, "seventh": 6, "7th": 6, "eighth": 7, "8th": 7,
                  "ninth": 8, "9th": 8, "tenth": 9, "10th": 9, "former": 0}
_NUMBER_INDEX = {"one": 0, "two": 1, "three": 2, "four": 3, "five": 4, "six": 5, "seven": 6, "eight": 7,
                 "nine": 8, "ten": 9}
_LAST = ("last", "latter", "final")
_OPEN_CHOICE = {"any", "either", "whichever", "both", "all", "whatever", "dunno", "unsure", "maybe",
                "matter", "care"}
_YES_NO = {"yes", "yeah", "yep", "yup", "sure", "ok", "okay", "correct", "exactly", "indeed", "no", "please",
           "affirmative", "that", "is", "it", "s", "one", "this"}
#: Bare frame words a reply may consist of ("mine", "yours", "the camera").
_FRAME_WORDS = {"me": "user", "mine": "user", "my": "user", "user": "user", "human": "user", "person": "user",
                "you": "robot", "yours": "robot", "your": "robot", "robot": "robot", "robots": "robot",
                "camera": "camera", "cameras": "camera", "image": "camera", "picture": "camera",
                "photo": "camera", "screen": "camera"}
_FRAME_FILLERS = {"the", "'s", "s", "from", "in", "view", "perspective", "side", "point", "of", "viewpoint",
                  "frame", "pov", "angle", "as", "seen", "by", "i", "see", "it", "please", "one", "position",
                  "eyes", "standpoint", "own", "own's", "is", "use", "mean", "meant", "on", "where", "am",
                  "standing", "sitting", "m", "looking", "at", "viewed"}
_SIDES = {"left": ("leftmost", "rightmost"), "right": ("rightmost", "leftmost"),
          "front": ("frontmost", "backmost"), "back": ("backmost", "frontmost"), "rear": ("backmost", "frontmost")}
_SIDE_RANK = re.compile(r"\b(?P<ord>first|1st|second|2nd|third|3rd|fourth|4th|fifth|5th|sixth|6th|last|final)"
                        r"(?: one| (?P<noun>[a-z]+))? (?:from|on|at|counting from) (?:the |my |your )?"
                        r"(?P<side>left|right|front|back|rear)\b")
_SIZE_WORDS = {"bigger": "largest", "biggest": "largest", "larger": "largest", "largest": "largest",
               "smaller": "smallest", "smallest": "smallest", "littler": "smallest", "tinier": "smallest",
               "taller": "tallest", "tallest": "tallest", "higher": "tallest", "shorter": "shortest",
               "shortest": "shortest", "lower": "shortest"}
#: "not that one" / "the other one": not the proposed option.
_EXCLUDE_PROPOSED = re.compile(
    r"^(?:(?:no|nope|nah)\s+)?(?:(?:i want |i mean |give me |pick |take )?(?:the|a|some) )?"
    r"(?:other|another|different|else)(?: one| ones| object| thing)?(?: please)?$"
    r"|^(?:(?:no|nope|nah)\s+)?(?:not|never) (?:that|this|it|that one|this one|the one you said|"
    r"the one you mentioned|the one you proposed|that object|that thing|him|her)(?: please)?$"
    r"|^(?:(?:no|nope|nah)\s+)?(?:wrong one|that is wrong|that is the wrong one|that is not it|"
    r"that is not the one|that one is wrong)$")
#: "not the red one" / "anything but the mug" / "except the blue one": exclude what follows.
_EXCLUDE_PREFIX = re.compile(
    r"^(?:(?:no|nope|nah)\s+)?(?:(?:i want |i mean |give me |pick |take )?(?:anything|any|whichever|any one|"
    r"anyone|the one|one) )?(?:not|but|except|except for|other than|besides|apart from|excluding)\s+(?P<rest>.+)$")
_CONTRACTIONS = {"that's": "that is", "it's": "it is", "isn't": "is not", "don't": "do not", "i'm": "i am",
                 "doesn't": "does not", "not't": "not", "you're": "you are", "thats": "that is"}
_LEAD_FILLERS = {"uh", "um", "umm", "uhm", "er", "erm", "hmm", "hm", "well", "oh", "ah", "so", "like", "please",
                 "sorry", "actually", "hmmm", "oops", "whoops", "wait", "ok", "okay", "alright", "yes", "yeah", "yep",
                 "sure", "oh", "hey", "ahh", "ehm", "em", "uhh", "ummm"}
_LEAD_IN = re.compile(
    r"^(?:i (?:want|need|mean|meant|would like|d like|would say|d say|will take|ll take|choose|pick|prefer)|"
    r"i am (?:talking about|referring to)|give me|let us go with|lets go with|go with|how about|"
    r"it is|it s|that is|that s|its|i think|i guess|probably|definitely|obviously|hmm|maybe|"
    r"(?:please )?(?:pick|take|grab|use|choose|select|get)(?= the| that| this| a | an ))\s+")
_CORRECTION = re.compile(r"^(?P<a>(?!not |no |never ).+?) (?:and |but )?not (?P<b>(?:the|that|this|a|an) .+)$")
_ATTR_ORDER = ("color", "size", "material", "state", "shape", "pattern")
_GENERIC = {None, "object", "one", "thing", "item"}


def _words(text: str) -> list[str]:
    t = unicodedata.normalize("NFKC", text).lower().replace("\u2019", "'").replace("\u2018", "'")
    out: list[str] = []
    for w in re.findall(r"[a-z0-9]+(?:'[a-z]+)?|#", t):
        if w in _CONTRACTIONS:
            out.extend(_CONTRACTIONS[w].split())
        elif w.endswith("'s"):
            out.extend((w[:-2], "s"))
        else:
            out.append(w.replace("'", ""))
    return out


def parse_reply(text: str, *, n_options: int | None = None) -> Answer:
    """Parse a clarification reply into one :class:`Answer` (see the module docstring).

    ``n_options`` (keyword-only, default None) is the number of options the question
    named; with it, "the last one" resolves and out-of-range ordinals become
    :class:`UnclearAnswer`. Never raises on the reply text; a bad ``n_options`` raises
    :class:`~refguard.errors.ConfigError`.
    """
    if n_options is not None and (isinstance(n_options, bool) or not isinstance(n_options, int) or n_options < 1):
        raise ConfigError("n_options", f"must be a positive integer or None, got {n_options!r}")
    if not isinstance(text, str):
        return UnclearAnswer(str(text), "reply must be a string")
    from ..limits import MAX_INSTRUCTION_CHARS
    if len(text) > MAX_INSTRUCTION_CHARS:  # bounded cost (H1, issue 12): a 100k-letter reply took 43 s
        return UnclearAnswer(text[:MAX_INSTRUCTION_CHARS], f"reply of {len(text):,} characters, more than the limit "
                                                           f"of {MAX_INSTRUCTION_CHARS:,} (MAX_INSTRUCTION_CHARS)")
    words = _strip_lead_ins(_words(text))
    if not words:
        return UnclearAnswer(text, "empty reply")
    flat = " ".join(words)
    m = _CORRECTION.match(flat)
    if m and not _EXCLUDE_PREFIX.match(flat) and not _EXCLUDE_PROPOSED.match(flat) \
            and not re.search(r"\b(?:that|which|who|is|are)$", m.group("a")):
        # "the blue one, not the red one": the positive part selects; the negative part must
        # be readable too, else the reply is unclear
        pos = _answer(text, m.group("a").split(), n_options, allow_exclude=False)
        neg = _answer(text, m.group("b").split(), n_options, allow_exclude=False)
        if not isinstance(pos, (UnclearAnswer, RejectAnswer, ExcludeAnswer)) and \
                not isinstance(neg, (UnclearAnswer, RejectAnswer, ExcludeAnswer)):
            return pos
        return UnclearAnswer(text, "could not read both parts of the correction")
    return _answer(text, words, n_options, allow_exclude=True)


def _strip_lead_ins(words: list[str]) -> list[str]:
    """Drop fillers ("uh", "oops", "yes,") and lead-ins ("I want", "I mean", "give me",
    "let's go with", "it is") before the reply proper, and "please" / "thanks" after it."""
    changed = True
    while changed and len(words) > 1:
        changed = False
        if words[0] in _LEAD_FILLERS:
            words, changed = words[1:], True
            continue
        j = " ".join(words)
        m = _LEAD_IN.match(j)
        if m and m.end() < len(j):
            words, changed = j[m.end():].split(), True
    while len(words) > 1 and words[-1] in ("please", "thanks", "thx", "pls", "plz"):
        words = words[:-1]
    if len(words) > 2 and words[-2:] == ["thank", "you"]:
        words = words[:-2]
    if len(words) >= 2 and words[0] in ("that", "this") and words[1] == "one":
        words = ["the"] + words[1:]  # "that one on the right"
    return words


def _answer(text: str, words: list[str], n_options: int | None, *, allow_exclude: bool) -> Answer:
    joined = " " + " ".join(words) + " "
    # 1. reject ----------------------------------------------------------------------------
    if words[0] in ("no", "nope", "nah") and len(words) > 1:  # "no, the left one": the correction follows
        words = words[1:]
        joined = " " + " ".join(words) + " "
    if any(f" {p} " in joined for p in _REJECT_PHRASES) or words == ["no"] or (
            any(w in _REJECT_WORDS for w in words) and "but" not in words and "except" not in words):
        return RejectAnswer()

    # 2. exclusion -------------------------------------------------------------------------
    flat = " ".join(words)
    if _EXCLUDE_PROPOSED.match(flat):
        return ExcludeAnswer(None) if allow_exclude else UnclearAnswer(text, "a double negation")
    m = _EXCLUDE_PREFIX.match(flat)
    if m:
        if not allow_exclude:
            return UnclearAnswer(text, "a double negation")
        rest = m.group("rest").split()
        inner = _answer(text, rest, n_options, allow_exclude=False)
        if isinstance(inner, (UnclearAnswer, RejectAnswer, ExcludeAnswer)):
            return UnclearAnswer(text, "could not read what to exclude"
                                 + (f": {inner.reason}" if isinstance(inner, UnclearAnswer) else ""))
        return ExcludeAnswer(inner)

    # 3. options and ranks counted from a side -----------------------------------------------
    option = _option(words, joined, n_options, text)
    if option is not None:
        return option

    if set(words) & _OPEN_CHOICE and not (set(words) & {"not", "but", "except"}) \
            and not isinstance(_describe(" ".join(w for w in words if w not in _OPEN_CHOICE)), Answer):
        return UnclearAnswer(text, "the reply leaves the choice open")
    if set(words) <= _YES_NO:
        return UnclearAnswer(text, "a yes/no reply does not say which one")

    # 4-6. a description, read by the instruction parser ---------------------------------
    size = _size_superlative(words)
    if size is not None:
        return size
    bare = _bare_frame(words)
    if bare is not None:
        return FrameAnswer(bare)
    desc = _describe(" ".join(words))
    if isinstance(desc, str):
        return UnclearAnswer(text, desc)
    if desc is None:
        return UnclearAnswer(text, "could not find an option, attribute, relation or frame in the reply")
    return desc


def _option(words: list[str], joined: str, n_options: int | None, text: str) -> Answer | None:
    """An option index from ordinals, "number N", digits or "the latter"; a rank when the
    ordinal is counted from a side; None if absent."""
    m = _SIDE_RANK.search(" ".join(words))
    if m:
        w, side = m.group("ord"), m.group("side")
        first, last = _SIDES[side]
        frame = _frame_of(words)
        if w in _LAST:
            return AnchorFreeAnswer(last, frame_cue=frame)
        return AnchorFreeAnswer(first, frame_cue=frame, rank=_ORDINAL_INDEX[w] + 1)
    ords = [w for w in words if w in _ORDINAL_INDEX or w in _LAST]
    index: int | None = None
    if ords:
        w = ords[0]
        if w in _LAST:
            if w == "latter" and n_options is None:
                index = 1
            elif n_options is None:
                return UnclearAnswer(text, f"'{w}' needs the number of options")
            else:
                index = n_options - 1
        else:
            index = _ORDINAL_INDEX[w]
        rest = [x for x in words if x not in (w, "the", "one", "option", "please", "i", "mean", "want", "that",
                                              "is", "s", "pick", "take", "choose", "grab", "number", "of",
                                              "them", "those", "these", "a", "an", "thing", "object", "item",
                                              "choice", "go", "with", "yes", "ok", "okay", "it", "like",
                                              "would", "say", "guess", "think", "just", "thanks", "you")]
        if rest:  # "the first cup near the plate": a description with an ordinal, not an option
            return None
    else:
        m2 = re.fullmatch(r"\s*(?:the\s+)?(?:option|number|no|choice|item|#)?\s*(\d+|one|two|three|four|five|six|"
                          r"seven|eight|nine|ten)\s*(?:one)?\s*(?:please)?\s*", " ".join(words))
        if m2 and not (m2.group(1) == "one" and words not in (["one"], ["option", "one"], ["number", "one"])):
            tok = m2.group(1)
            index = int(tok) - 1 if tok.isdigit() else _NUMBER_INDEX[tok]
    if index is None:
        return None
    if index < 0 or (n_options is not None and index >= n_options):
        return UnclearAnswer(text, f"option {index + 1} is out of range: the question named "
                                   f"{n_options if n_options is not None else 'fewer'} options")
    return OptionAnswer(index)


def _frame_of(words: list[str]) -> str:
    j = " ".join(words)
    if re.search(r"\b(?:my|me|mine|i am|user|human)\b", j):
        return "user"
    if re.search(r"\b(?:your|you|robot)\b", j):
        return "robot"
    if re.search(r"\b(?:camera|image|picture|photo|screen)\b", j):
        return "camera"
    return "unspecified"


def _size_superlative(words: list[str]) -> Answer | None:
    """"the bigger one", "the smallest", "the taller of the two" -> AnchorFreeAnswer."""
    sizes = [w for w in words if w in _SIZE_WORDS]
    if len(sizes) != 1 or "than" in words:
        return None
    rest = [w for w in words if w not in sizes and w not in ("the", "one", "of", "two", "them", "those", "these",
                                                             "please", "i", "mean", "want", "s", "that", "is",
                                                             "both")]
    if rest:
        return None
    return AnchorFreeAnswer(_SIZE_WORDS[sizes[0]])


def _bare_frame(words: list[str]) -> str | None:
    """"mine" / "yours" / "the camera's" / "my view": a reply that only names a viewpoint."""
    frames = {_FRAME_WORDS[w] for w in words if w in _FRAME_WORDS}
    rest = [w for w in words if w not in _FRAME_WORDS and w not in _FRAME_FILLERS]
    if len(frames) == 1 and not rest:
        return frames.pop()
    return None


def _describe(reply: str) -> Answer | str | None:
    """Read a descriptive reply with the instruction parser (public entry point).

    Returns the Answer, a reason string when the reply has words the parse does not
    represent, or None when it describes nothing."""
    if not reply.strip():
        return None
    from .coverage import check
    from .parser import parse_offline

    lex = load_lexicon()
    first_reason: str | None = None
    for prefix, suffix in (("pick ", ""), ("pick the one ", ""), ("pick the ", " one")):
        instr = prefix + reply + suffix
        prog = parse_offline(instr)
        if not prog.ok or len(prog.primitives) != 1 or prog.primitives[0].action != "pick":
            continue
        rep = check(instr, prog, lexicon=lex)
        spans = [s.text for s in prog.unparsed]
        if not rep.ok or spans:
            lost = spans or [w for w, _, _ in rep.lost]
            first_reason = first_reason or ("I did not understand " + ", ".join(f"'{w}'" for w in lost))
            continue
        ans = _from_program(prog, lex, n_words=len(reply.split()))
        if ans is not None:
            return ans
    return first_reason


def _from_program(prog: Program, lex, *, n_words: int) -> Answer | None:
    p = prog.primitives[0]
    tgt = p.target
    frame = p.frame_cue
    if tgt.ref is not None:
        return None
    if tgt.other:
        return None  # "the other cup" without "not": left to the exclusion rules
    negs = [a for a in p.anchors if a.negated]
    if tgt.exclude or negs:
        # "the one that is not red", "the one that isn't in the bowl": one negated thing only
        if len(tgt.exclude) + len(negs) != 1 or len(p.anchors) != len(negs) or p.anchor_free or tgt.attributes:
            return None
        if negs:
            a = negs[0]
            return ExcludeAnswer(RelationAnswer(AnchorPhrase(a.phrase, a.relation, "target"), frame_cue=frame))
        e = tgt.exclude[0]
        if e.attributes and e.category is None and len(e.attributes) == 1:
            k, v = e.attributes[0]
            return ExcludeAnswer(AttributeAnswer(k, v))
        if e.category is not None and not e.attributes:
            return ExcludeAnswer(AttributeAnswer("category", e.category))
        return None
    for a in p.anchors:
        if a.relation == "between":
            return None
        if a.relates == "target":
            return RelationAnswer(AnchorPhrase(a.phrase, a.relation, "target", a.negated, a.rank), frame_cue=frame)
    if p.anchor_free:
        r, n = p.anchor_free_items[0]
        return AnchorFreeAnswer(r, frame_cue=frame, rank=n)
    if tgt.attributes:
        attrs = dict(tgt.attributes)
        key = min(attrs, key=lambda k: _ATTR_ORDER.index(k) if k in _ATTR_ORDER else len(_ATTR_ORDER))
        return AttributeAnswer(key, attrs[key])
    if frame != "unspecified":
        return FrameAnswer(frame)
    cat = tgt.part or tgt.category
    if cat is None or cat in _GENERIC or cat in _FRAME_WORDS:
        return None
    if cat in lex.category_words or lex.singular(cat.split()[-1]) in lex.category_words or n_words > 1:
        return AttributeAnswer("category", cat)  # "the mug"; a lone unknown word is not enough
    return None


__all__ = ["parse_reply"]

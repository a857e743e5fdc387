"""Clarification replies -> constraints on the same primitive (paper Section II-E).

After a ``clarify`` decision the user's reply is parsed into one :class:`Answer`; the
grounding side adds it to the primitive and re-grounds. The reply is read with the same
tokeniser and chunker as instructions, so "the one just left of the mug from my view"
works as well as "the left one".

Precedence when a reply says several things (one Answer is returned):

1. reject ("neither", "none", "never mind", "cancel", "no" alone) -> :class:`RejectAnswer`;
2. an option ordinal ("the first one", "the second", "number 2", "the latter", "2")
   -> :class:`OptionAnswer` (0-based; checked against ``n_options`` when given). An
   ordinal counted from a side ("the first one from the left") is spatial instead:
   -> :class:`AnchorFreeAnswer` (``leftmost``);
3. a relation to an anchor ("the one near the plate") -> :class:`RelationAnswer`;
4. an anchor-free constraint ("the left one", "the one in the middle", "the one closest
   to me") -> :class:`AnchorFreeAnswer`;
5. an attribute ("the red one", "the small one", "the wooden one")
   -> :class:`AttributeAnswer` (colour before size before material before others);
6. a frame cue alone ("from my view", "yours", "the camera's") -> :class:`FrameAnswer`;
   then a bare category ("the mug") -> ``AttributeAnswer("category", "mug")`` (a lone
   word must be a lexicon noun);
7. otherwise :class:`UnclearAnswer` with the reason.

A frame cue stated with a relation or anchor-free constraint travels on that answer's
``frame_cue``.
"""

from __future__ import annotations

import re

from ..errors import ConfigError
from .lexicon import load_lexicon
from .parser import _chunk_clause, _tables, correct_word, normalise, tag
from .query import (AnchorFreeAnswer, AnchorPhrase, Answer, AttributeAnswer, FrameAnswer, ObjectPhrase,
                    OptionAnswer, RejectAnswer, RelationAnswer, UnclearAnswer)

_REJECT_WORDS = {"neither", "none", "nevermind", "cancel", "abort", "stop", "nothing", "quit", "nope", "nah",
                 "noone", "halt"}
_REJECT_PHRASES = ("never mind", "forget it", "forget about it", "no one", "not any", "do not", "none of them",
                   "neither of them", "neither one", "no thanks", "no thank you", "not those", "not these",
                   "leave it", "skip it", "skip this", "no way", "nothing at all", "not at all",
                   "wrong objects", "none of those", "none of these")
_ORDINAL_INDEX = {"first": 0, "1st": 0, "second": 1, "2nd": 1, "third": 2, "3rd": 2, "fourth": 3, "4th": 3,
                  "fifth": 4, "5th": 4, "sixth": 5, "6th": 5, "seventh": 6, "eighth": 7, "ninth": 8, "tenth": 9,
                  "former": 0}
_NUMBER_INDEX = {"one": 0, "two": 1, "three": 2, "four": 3, "five": 4, "six": 5, "seven": 6, "eight": 7,
                 "nine": 8, "ten": 9}
_LAST = ("last", "latter", "final")
_OPEN_CHOICE = {"any", "either", "whichever", "both", "all", "whatever", "dunno", "unsure", "maybe",
                "matter", "care"}
_YES_NO = {"yes", "yeah", "yep", "yup", "sure", "ok", "okay", "correct", "exactly", "indeed", "no"}
_OPTION_FILLERS = {"the", "one", "option", "number", "no", "choice", "item", "please", "i", "mean", "meant", "want",
                   "that", "is", "it", "pick", "take", "choose", "select", "grab", "use", "go", "with", "s", "'s",
                   "thanks", "thank", "you", "object", "thing", "of", "them", "those", "#", "", "like", "would",
                   "d", "say", "guess", "think", "definitely", "obviously", "probably", "just", "a", "an"}
#: Bare frame words a reply may consist of ("mine", "yours", "the camera").
_FRAME_WORDS = {"me": "user", "mine": "user", "my": "user", "user": "user", "human": "user", "person": "user",
                "you": "robot", "yours": "robot", "your": "robot", "robot": "robot", "robots": "robot",
                "camera": "camera", "cameras": "camera", "image": "camera", "picture": "camera",
                "photo": "camera", "screen": "camera"}
_FRAME_FILLERS = {"the", "'s", "s", "from", "in", "view", "perspective", "side", "point", "of", "viewpoint",
                  "frame", "pov", "angle", "as", "seen", "by", "i", "see", "it", "please", "one", "position",
                  "eyes", "standpoint", "own", "own's", "is", "use", "mean", "meant", "on", "left", "right"}
_SPATIAL_SIDE = re.compile(r"\bfrom (?:the |my |your )?(left|right|front|back)\b")
_ATTR_ORDER = ("color", "size", "material", "state", "shape", "pattern")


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
    tables = _tables()
    words = [correct_word(w, tables) for w in normalise(text)]
    words = [w for w in words if w not in ",;.!?:"] if words else []
    if not words:
        return UnclearAnswer(text, "empty reply")
    joined = " " + " ".join(words) + " "

    # 1. reject ----------------------------------------------------------------------------
    lead_no = words[0] in ("no", "nope", "nah") and len(words) > 1
    if lead_no:  # "no, the left one": the correction follows
        words = words[1:]
        joined = " " + " ".join(words) + " "
    if any(w in _REJECT_WORDS for w in words) or any(f" {p} " in joined for p in _REJECT_PHRASES) \
            or words == ["no"]:
        return RejectAnswer()

    # 2. options -----------------------------------------------------------------------------
    option = _option(words, joined, n_options, text)
    if option is not None:
        return option

    if set(words) & _OPEN_CHOICE and not _has_content(words):
        return UnclearAnswer(text, "the reply leaves the choice open")
    if set(words) <= _YES_NO:
        return UnclearAnswer(text, "a yes/no reply does not say which one")

    # 3-6. constraints via the instruction chunker ---------------------------------------
    toks = tag(words, tables)
    clause = _chunk_clause(toks, "start", tables.lex)
    cues = list(dict.fromkeys(clause.cues))
    frame = cues[0] if cues else "unspecified"
    np = clause.target
    for link in clause.links:
        if link.relation == "between":
            return UnclearAnswer(text, "a 'between' reply names two anchors; please name one")
        anchor_np = link.nps[0]
        if anchor_np.head is None:
            continue
        phrase = ObjectPhrase(anchor_np.head, tuple(sorted(anchor_np.attrs.items())))
        return RelationAnswer(AnchorPhrase(phrase, link.relation, "target"), frame_cue=frame)
    af = list(clause.af) + (list(np.af) if np is not None else [])
    if np is not None and np.sup and not af:
        af.append("frontmost" if np.sup == "closest_to" else "backmost")
    if af:
        return AnchorFreeAnswer(af[0], frame_cue=frame)
    if np is not None and np.attrs:
        key = min(np.attrs, key=lambda k: _ATTR_ORDER.index(k) if k in _ATTR_ORDER else len(_ATTR_ORDER))
        return AttributeAnswer(key, np.attrs[key])
    if cues:
        return FrameAnswer(cues[0])
    bare = _bare_frame(words)
    if bare is not None:
        return FrameAnswer(bare)
    if np is not None and np.head is not None and not np.generic and np.head not in _FRAME_WORDS \
            and (np.head in tables.lex.category_words or len(words) > 1):
        return AttributeAnswer("category", np.head)  # "the mug"; a lone unknown word is not enough
    return UnclearAnswer(text, "could not find an option, attribute, relation or frame in the reply")


def _has_content(words: list[str]) -> bool:
    toks = tag(words)
    clause = _chunk_clause(toks, "start", load_lexicon())
    np = clause.target
    return bool(clause.links or clause.af or (np is not None and (np.attrs or np.af)))


def _option(words: list[str], joined: str, n_options: int | None, text: str) -> Answer | None:
    """An option index from ordinals, "number N", digits or "the latter"; None if absent."""
    side = _SPATIAL_SIDE.search(joined)
    ords = [w for w in words if w in _ORDINAL_INDEX or w in _LAST]
    if side and ords:  # "the first one from the left" is a position, not an option
        w = ords[0]
        first = {"left": "leftmost", "right": "rightmost", "front": "frontmost", "back": "backmost"}
        last = {"left": "rightmost", "right": "leftmost", "front": "backmost", "back": "frontmost"}
        if w in ("first", "1st"):
            return AnchorFreeAnswer(first[side.group(1)])
        if w in _LAST:
            return AnchorFreeAnswer(last[side.group(1)])
        return UnclearAnswer(text, f"'{w} from the {side.group(1)}' is not supported; "
                                   "name the object by a neighbour or its colour")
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
    else:
        m = re.fullmatch(r"\s*(?:the\s+)?(?:option|number|no|choice|item|#)?\s*(\d+|one|two|three|four|five|six|"
                         r"seven|eight|nine|ten)\s*(?:one)?\s*(?:please)?\s*", " ".join(words))
        if m and not (m.group(1) == "one" and words not in (["one"], ["option", "one"], ["number", "one"])):
            tok = m.group(1)
            index = int(tok) - 1 if tok.isdigit() else _NUMBER_INDEX[tok]
    if index is None:
        return None
    if index < 0 or (n_options is not None and index >= n_options):
        return UnclearAnswer(text, f"option {index + 1} is out of range: the question named "
                                   f"{n_options if n_options is not None else 'fewer'} options")
    return OptionAnswer(index)


def _bare_frame(words: list[str]) -> str | None:
    """"mine" / "yours" / "the camera's" / "my view": a reply that only names a viewpoint."""
    frames = {_FRAME_WORDS[w] for w in words if w in _FRAME_WORDS}
    rest = [w for w in words if w not in _FRAME_WORDS and w not in _FRAME_FILLERS]
    if len(frames) == 1 and not rest:
        return frames.pop()
    return None


__all__ = ["parse_reply"]

"""Offline instruction parser: instruction text -> :class:`~refguard.language.query.Program`.

Deterministic, no network, no model. The technique is a hand-written chunker in four
passes, each a pure function of its input:

1. **normalise + tokenise** (:func:`normalise_spans`): lower case, contractions, hyphens,
   punctuation tokens, each word with its ``(start, end)`` offsets into the *original*
   instruction; unknown words one edit from the vocabulary are corrected, conservatively
   (see :func:`_allowed`: below 7 letters only swaps and doubled letters; never a
   different first letter), keeping the typed word's span.
2. **tag**: longest-match look-up of multi-word phrases (frame cues, relations, verbs,
   sequence markers, compound nouns, fillers, held-object phrases) and single words
   (colours, sizes, materials, determiners, pronouns, lexicon nouns), then a context pass
   that fixes part-of-speech ambiguities ("the can" is a noun; "the first cup" is an
   ordinal; "second to last"). Every token keeps its span and its position ``idx``.
3. **segment** the tag stream into clauses at sequence markers, punctuation, "and"
   before a verb (or before an unknown verb + object: "... and close it"), a verb after a
   complete clause, and gapped lists ("put the lemon in the bowl and the lime on the plate").
4. **chunk** each clause as ``[pre-NP] VERB [particle] NP {[not] REL NP}*`` into a target
   phrase and a chain of anchor links (a link qualifies the previous anchor unless joined
   by "and": "the bowl near the cup" gives ``relates: 0``), then resolve verbs into
   pick/place primitives, pronouns into ``{"ref": "held"}`` or their antecedent, and the
   sentence-level frame cue onto every primitive.

**No word is silently dropped.** Every phrase, link and anchor-free word records the
token positions it stands for; they are marked as represented only when the program
actually carries them. Every other token that is not a filler / politeness / function
word (:func:`_silent`) is reported in ``unparsed``: a run of unrepresented tokens becomes
one span from its first content word to its last word ("with the handle facing me" ->
``handle facing me``), on the primitive of its clause (on the pick or the place half of a
pick + place by position); a clause that gives no primitive (an unknown action after a
supported one: "... and then turn off the stove") is a top-level span only.

Nothing is looked up by whole sentence. Bad input never raises: it yields a Program with
``primitives=()`` and an ``error`` saying what was missing.

Noun phrases (:meth:`_Chunker.np`): the category is the run of noun words as said, with a
singular last word ("alphabet soup", "cream cheese box", "toy car"; "a box of cereal" ->
"cereal box"); an unknown word in noun position is a noun. Colour / size / material words
are attributes (consecutive colours join: "yellow-white" -> "yellow and white"); other
adjectives ("dirty", "striped") and unknown modifiers shaped like participles
("chipped", "half-eaten") are reported. Ordinals give a rank applied to the phrase's
anchor-free end ("the second cup from the left" -> ``leftmost`` rank 2; with no end named
``first`` / ``last`` rank k; "third closest" -> ``frontmost`` rank 3; "second closest X to
Y" -> ``closest_to`` rank 2). Size superlatives and comparatives ("the biggest", "the
bigger of the two") are ``largest`` / ``smallest`` / ``tallest`` / ``shortest``; "bigger
than Y" is a ``larger_than`` link. "both" / "all" / a number with a plural head, or a bare
plural target, give ``count``. Position words before a part noun make a ``part``
("the top drawer of the wooden cabinet", "the stove's front burner"); region words on the
work surface make a region phrase ("the table center", "the back left corner").

Documented choices (where the spec is silent):

- ``place`` with an explicit target that carries its own locative ("put the apple near
  the cup in the bowl"), a source ("move the apple from the bowl to the plate"), an
  anchor-free constraint ("put the leftmost cup on the tray") or a plural count becomes
  pick + place, since a ``place`` primitive's anchors describe the destination only.
  A plain explicit target stays one ``place`` (the runtime picks it first).
- Anchor-free words on a ``place`` destination ("put it in the left bowl") go into the
  place primitive's ``anchor_free``; on a ``pick`` anchor they are not representable and
  are reported.
- "closest to me" -> ``frontmost`` + user cue; "closest to you" -> ``frontmost`` + robot.
- A place whose only destination is an anchor-free phrase ("set it on the left", "put the
  cup in front of you") goes to that table region.
- "from X" on a pick: ``in`` for a container, ``on`` for a support, else ``near``; "to X"
  on a place: the same rule.
- "one" as head ("then pick the blue one") takes the category of the latest explicit
  target; with no antecedent it is the generic category ``object``.
- Negation: "not the red one" / "except" / "but" / "other than" / "that isn't a lemon"
  -> ``exclude`` entries; "not in the bowl" -> a negated anchor; "not that jar, the other
  one" -> ``other``; "the other mug, not the white one" keeps only the exclusion.
- Ellipsis after a place: "... and the spoon to the left" / "to its right" / "beside it"
  / "the orange too" -> the previous destination ``{"ref": "destination"}``; "... and put
  them in the basket" after a list of picks repeats the place after each pick.
- A verbless instruction ("third jar from my left please", "not the green mug, the other
  one") is a pick of the phrase it names; one starting with an unknown word before a
  determiner ("blorp the banana", "open the drawer") is an unknown verb: no program.
- Contradicting frame cues for one primitive (its own, or its own against a
  sentence-level cue clause) -> ``frame_cue`` unspecified + ``frame_conflict`` in order
  of mention.
- "I want / need the X on the Y" (a want-verb with an unmarked in/on phrase) is a place;
  "I want the X that is on the Y" is a pick.
- Words that describe without an attribute key are reported, never named or guessed: pattern,
  texture and evaluative words ("the plaid mug"), a participle after the noun ("the spoon
  pointing at the wall"), a relative clause with its own subject ("the plate he left on the
  chair"), an absolute phrase after a place ("..., handle down": on that place), a result
  state ("so that it is stacked"), where to hold an object ("hold the cup above the bowl"),
  a verb of avoidance ("avoid touching the kettle; instead, fetch the teapot": on the action).
- "his" / "her" / "their" are function words; "my" / "your" outside a frame cue are reported.
- A second pick of "it" right after a pick ("grab the teddy and hand it to me") is that pick.
- Telegraphic and chat structure: "->", "=>" and a "2" between a noun and its destination
  are "to"; a manual's "Step 1:" is formatting; a verbless phrase followed by a destination
  clause of its own ("all the pencils, uh, into the mug") is a place.
"""

from __future__ import annotations

import logging
import re
import unicodedata
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any, Iterable, Sequence

from ..errors import QueryError
from ..limits import MAX_WORD_CHARS
from . import lexicon as V
from .coverage import STOP_WORDS as _SPAN_LEAD_WORDS  # the corpus convention: spans start at a content word
from .lexicon import Lexicon, load_lexicon
from .query import DIRECTIONAL, RANKED, SUPERLATIVE, AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program, Span

log = logging.getLogger(__name__)

# ----------------------------------------------------------------------------------------
# Tokens
# ----------------------------------------------------------------------------------------

CUE, REL, SEQ, VERB, PRON = "cue", "rel", "seq", "verb", "pron"
FILLER, MARKER, PARTICLE = "filler", "marker", "particle"
DET, ADJ, AF, NOUN, ONE, OF, WITH, AND = "det", "adj", "af", "noun", "one", "of", "with", "and"
PUNCT, ME, NUM, ORD, WORD, THAT, STOP, SHADE = "punct", "me", "num", "ord", "word", "that", "stop", "shade"
POSS, ITS, UNREP, REGION = "poss", "its", "unrep", "region"

_MODIFIER_KINDS = (DET, ADJ, NUM, ORD, SHADE)
#: Past forms of the action verbs (filled when the tables are built).
_PAST_FORMS: set[str] = set()


@dataclass(frozen=True)
class Token:
    """A tagged chunk of the instruction: ``kind`` (one of the module constants), the
    surface ``text`` and a kind-specific ``value`` (verb class, RelSpec, attribute pair,
    singular noun, frame cue...)."""

    kind: str
    text: str
    #: the payload's type depends on ``kind`` (a tagged union the type checker cannot follow)
    value: Any = None
    #: character offsets into the original instruction (-1 when built from bare words)
    start: int = field(default=-1, compare=False)
    end: int = field(default=-1, compare=False)
    #: position in the tagged stream of one parse (-1 outside a parse)
    idx: int = field(default=-1, compare=False)

    def again(self, kind: str, value: object = None) -> "Token":
        """The same stretch of text re-tagged as ``kind``."""
        return Token(kind, self.text, value, self.start, self.end, self.idx)


_DIR_WORDS = {"left": "leftmost", "right": "rightmost", "front": "frontmost", "rear": "backmost",
              "leftmost": "leftmost", "rightmost": "rightmost", "frontmost": "frontmost",
              "backmost": "backmost", "rearmost": "backmost", "middle": "middle", "center": "center",
              "centre": "center", "central": "center"}
_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth",
             "last", "next", "former", "latter", "1st", "2nd", "3rd", "4th", "5th", "6th", "7th", "8th", "9th",
             "10th", "penultimate", "antepenultimate")
_CONTRACTIONS = {
    "that's": "that is", "what's": "what is", "there's": "there is", "here's": "here is", "where's": "where is",
    "it's": "it is", "i'm": "i am", "im": "i am", "you're": "you are", "we're": "we are", "they're": "they are",
    "i'd": "i would", "you'd": "you would", "we'd": "we would", "i'll": "i will", "you'll": "you will",
    "we'll": "we will", "let's": "let us", "don't": "do not", "doesn't": "does not", "didn't": "did not",
    "can't": "can not", "cannot": "can not", "won't": "will not", "isn't": "is not", "aren't": "are not",
    "i've": "i have", "you've": "you have", "we've": "we have", "shouldn't": "should not",
    "wouldn't": "would not", "couldn't": "could not", "gimme": "give me", "lemme": "let me", "wanna": "want to",
    "gotta": "got to", "gonna": "going to", "pls": "please", "plz": "please", "u": "you", "ur": "your",
    "thx": "thanks", "thats": "that is", "whats": "what is", "theres": "there is", "heres": "here is",
    "dont": "do not", "cant": "can not", "isnt": "is not", "arent": "are not", "doesnt": "does not",
    "didnt": "did not", "youre": "you are", "teh": "the", "hte": "the", "tge": "the", "pik": "pick",
    "ive": "i have", "itll": "it will", "youll": "you will", "ya": "you",
    "ty": "thanks", "tyvm": "thanks", "thnx": "thanks", "thanx": "thanks", "tnx": "thanks", "thnks": "thanks",
    "rn": "right now",
}
_TOKEN_SPAN_RE = re.compile(r"[a-z0-9]+(?:'[a-z]+)?|->|=>|[,;.!?:&]")
_CHAR_MAP = str.maketrans({"\u2019": "'", "\u2018": "'", "`": "'", "/": " ", "+": "&", "\u2013": ",",
                           "\u2014": ","})
_MOST_HEADS = ("left", "right", "front", "back", "rear", "center", "centre", "fore")
#: Analytic superlatives / comparatives ("most near", "more big"), as said by non-native
#: speakers: adjective -> (superlative, comparative).
_PERIPHRASTIC = {"near": ("nearest", "nearer"), "close": ("closest", "closer"), "far": ("farthest", "farther"),
                 "big": ("biggest", "bigger"), "large": ("largest", "larger"), "small": ("smallest", "smaller"),
                 "little": ("smallest", "smaller"), "tiny": ("tiniest", "tinier"), "tall": ("tallest", "taller"),
                 "short": ("shortest", "shorter"), "high": ("highest", "higher"), "low": ("lowest", "lower"),
                 "distant": ("farthest", "farther")}
_WORD_CHARS = re.compile(r"^[a-z]+$")


def normalise(text: str) -> list[str]:
    """Lower-cased word and punctuation tokens with contractions expanded and possessive
    ``'s`` split off ("robot's" -> ``robot 's``)."""
    return [w for w, _, _ in normalise_spans(text)]


def normalise_spans(text: str) -> list[tuple[str, int, int]]:
    """:func:`normalise` with each word's ``(start, end)`` character offsets into the
    original ``text``. Every rewrite keeps the offsets: a contraction's words share its
    span ("don't" -> ``do``, ``not`` both on "don't"), a possessive splits its word's span
    ("robot's" -> ``robot`` + ``'s``), "left most" joins into one ``leftmost`` over both
    words, a typo correction (done later) keeps the span of the typed word."""
    # character-level normalisation with an origin index per output character
    if text.isascii():
        s = text.lower()
        origin: Sequence[int] = range(len(s))
    else:
        chars: list[str] = []
        origin = []
        for i, ch in enumerate(text):
            if ord(ch) > 127:  # "café" -> "cafe", "ｃｕｐ" -> "cup"
                n = "".join(c for c in unicodedata.normalize("NFKD", ch) if not unicodedata.combining(c)).lower()
            else:
                n = ch.lower()
            for c in n:
                chars.append(c)
                origin.append(i)
        s = "".join(chars)
    s = V.SCENE_LABEL_RE.sub(lambda m: " " * len(m.group(0)), s)  # "KITCHEN_2:", "Episode 3 --"
    s = re.sub(r"(?<=\d)/(?=\d)", "x", s)  # "3/8": one size token (same length: offsets hold)
    s = s.translate(_CHAR_MAP)
    s = re.sub(r"(?<=[a-z])-(?=[a-z])", " ", s)
    s = re.sub(r"(?<=\s)-+(?=\s)", lambda m: "," * len(m.group(0)), s)  # a dash between words breaks the clause

    def span(a: int, b: int) -> tuple[int, int]:
        return (origin[a], origin[b - 1] + 1) if b > a else (origin[a], origin[a])

    raw: list[tuple[str, int, int]] = []
    for m in _TOKEN_SPAN_RE.finditer(s):
        w = m.group(0)
        a, b = span(m.start(), m.end())
        if w == "&":
            raw.append(("and", a, b))
        elif w in ("->", "=>"):
            raw.append(("to", a, b))  # chat "apple -> basket": a destination, read by kind as "to"
        elif w in _CONTRACTIONS:
            raw.extend((x, a, b) for x in _CONTRACTIONS[w].split())
        elif w in V.ABBREVIATIONS:
            raw.append((V.ABBREVIATIONS[w], a, b))
        elif w.endswith("'s") and len(w) > 2:
            raw.append((w[:-2], a, origin[m.end() - 3] + 1))
            raw.append(("'s", origin[m.end() - 2], b))
        elif "'" in w:
            head = w.split("'", 1)[0]
            if head:
                raw.append((head, a, origin[m.start() + len(head) - 1] + 1))
        else:
            raw.append((w, a, b))
    out: list[tuple[str, int, int]] = []
    for w, a, b in raw:  # "left most" / "left-most" -> "leftmost"
        if w == "most" and out and out[-1][0] in _MOST_HEADS:
            pw, pa, _ = out.pop()
            out.append((pw + "most", pa, b))
        elif out and out[-1][0] in ("most", "more") and w in _PERIPHRASTIC:
            # "the most near cup", "more big than": the analytic form is the suffix form
            pw, pa, _ = out.pop()
            out.append((_PERIPHRASTIC[w][0 if pw == "most" else 1], pa, b))
        else:
            out.append((w, a, b))
    return _spoken_punctuation(_chat_signoffs([t for t in out if t[0]]))


#: Texting sign-offs (kisses) dropped at the end of a message ("... on the shelf xx").
_KISSES = frozenset(("x", "xx", "xxx", "xoxo", "xo"))
_CHAT_OBJECTS = frozenset(("me", "you", "us", "him", "her", "them"))


def _chat_signoffs(items: list[tuple[str, int, int]]) -> list[tuple[str, int, int]]:
    """Texting spellings that need their neighbours: "4" before a person is "for" ("grab
    the cup 4 me"; "4 cups" stays a number); "k" / "kk" opening a message or a clause, or
    before thanks, is "ok"; kisses ("xx", "xoxo") after the last word are dropped."""
    out: list[tuple[str, int, int]] = []
    n = len(items)
    for k, (w, a, b) in enumerate(items):
        nxt = items[k + 1][0] if k + 1 < n else None
        prev = out[-1][0] if out else None
        if w == "4" and nxt in _CHAT_OBJECTS and prev is not None and prev not in _MARK_BLOCKERS:
            out.append(("for", a, b))
        elif w in ("k", "kk") and (prev is None or prev in (",", ".", ";", "!", "?") or nxt in ("thanks", "thank")):
            out.append(("ok", a, b))
        elif w in _KISSES and prev is not None and prev not in _MARK_BLOCKERS \
                and all(t[0] in (",", ".", "!", "?") or t[0] in _KISSES for t in items[k + 1:]):
            continue
        else:
            out.append((w, a, b))
    return out


#: Punctuation said aloud in dictation ("pick up the jar period", "on the tray comma and ...",
#: "the middle spoon full stop"): the mark itself, on the spoken word's span.
_SPOKEN_MARKS = {("comma",): ",", ("period",): ".", ("full", "stop"): ".", ("fullstop",): ".",
                 ("question", "mark"): "?", ("exclamation", "mark"): "!", ("exclamation", "point"): "!",
                 ("semicolon",): ";", ("semi", "colon"): ";", ("new", "line"): ".", ("new", "paragraph"): ".",
                 ("next", "line"): "."}
_MARK_BLOCKERS = ("the", "a", "an", "this", "that", "my", "your", "each", "every", "one", "per", "of", "for")


def _spoken_punctuation(items: list[tuple[str, int, int]]) -> list[tuple[str, int, int]]:
    """Dictated punctuation words become their mark (see :data:`_SPOKEN_MARKS`), except after a
    determiner or preposition, where they are nouns ("the comma key", "a period of time")."""
    out: list[tuple[str, int, int]] = []
    k = 0
    while k < len(items):
        hit = None
        for n in (2, 1):
            key = tuple(w for w, _, _ in items[k:k + n])
            if len(key) == n and key in _SPOKEN_MARKS and not (out and out[-1][0] in _MARK_BLOCKERS):
                hit = (n, _SPOKEN_MARKS[key])
                break
        if hit is None:
            out.append(items[k])
            k += 1
            continue
        n, mark = hit
        out.append((mark, items[k][1], items[k + n - 1][2]))
        k += n
    return out


# ----------------------------------------------------------------------------------------
# Phrase tables (built once, lazily)
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class _Tables:
    phrases: dict[tuple[str, ...], Token]
    #: first word -> lengths (>= 2) of the phrases it starts, longest first
    starts: dict[str, tuple[int, ...]]
    words: dict[str, Token]
    known: frozenset[str]
    lex: Lexicon
    #: lazily built derived data (the spelling-correction index)
    lazy: dict = field(default_factory=dict, compare=False, repr=False)


def _deletes(word: str, depth: int) -> set[str]:
    out, frontier = set(), {word}
    for _ in range(depth):
        nxt = set()
        for w in frontier:
            for i in range(len(w)):
                nxt.add(w[:i] + w[i + 1:])
        out |= nxt
        frontier = nxt
    return out


@lru_cache(maxsize=1)
def _tables() -> _Tables:
    lex = load_lexicon()
    phrases: dict[tuple[str, ...], Token] = {}

    def add(words: Iterable[str] | tuple[str, ...], tok: Token) -> None:
        key = tuple(words)
        if key and key not in phrases:
            phrases[key] = tok

    for fb in ("front", "back", "rear"):
        for lr in ("left", "right"):
            region = f"{'back' if fb in ('back', 'rear') else 'front'}_{lr}"
            add((fb, lr), Token(REGION, f"{fb} {lr}", region))
            add((lr, fb), Token(REGION, f"{lr} {fb}", region))
    for pattern, cue in V.CUE_PATTERNS:
        for seq, _ in V.expand(pattern):
            add(seq, Token(CUE, " ".join(seq), cue))
    for pattern, spec in V.REL_PATTERNS:
        for seq, frame in V.expand(pattern):
            if frame == "its":  # "to its right": beside the previous destination / referent
                rel = spec.relation or _AF_TO_REL.get(spec.af or "")
                if rel is not None:
                    add(seq, Token(ITS, " ".join(seq), rel))
                continue
            s = spec if frame is None or spec.frame else _with_frame(spec, frame)
            add(seq, Token(AF if s.relation is None else REL, " ".join(seq), s))
    for p in V.SEQ_PHRASES:
        add(p.split(), Token(SEQ, p))
    for p in V.PICK_PHRASES:
        add(p.split(), Token(VERB, p, "pick"))
    for p in V.PLACE_PHRASES:
        add(p.split(), Token(VERB, p, "place"))
    for p in V.PRONOUNS:
        if " " in p:
            add(p.split(), Token(PRON, p))
    # compound nouns and multi-word attribute words from the lexicon
    for w in lex.category_words:
        if " " in w:
            parts = w.split()
            sing = " ".join(parts[:-1] + [lex.singular(parts[-1])])
            if "of" in parts[1:-1]:
                sing = lex.category_words[w]  # "the bottle of ketchup" is the ketchup (a lexicon name)
            add(parts, Token(NOUN, w, sing))
            # the regular plural only (a made-up "-es" form would be a spelling-correction target:
            # "packets" read as "packes")
            end = parts[-1]
            for pl in ((end + "es",) if end.endswith(("s", "x", "z", "ch", "sh")) else (end + "s", end + "es")
                       if end.endswith("o") else (end + "s",)):
                add(parts[:-1] + [pl], Token(NOUN, " ".join(parts[:-1] + [pl]), sing))
    for table, key in ((lex.color_words, "color"), (lex.size_words, "size"), (lex.material_words, "material")):
        for w, v in table.items():
            if " " in w:
                add(w.split(), Token(ADJ, w, (key, v)))
    for p in V.FILLER_PHRASES:
        add(p.split(), Token(FILLER, p))
    for p in V.UNREPRESENTABLE:
        add(p.split(), Token(UNREP, p))
    for p in V.NEGATION_PHRASES:  # "with the exception of", "rather than": one "except"
        add(p.split(), Token(STOP, "except"))
    for p in V.NAME_COMPOUNDS:
        add(p.split(), Token(NOUN, p, p))
    for p in V.NAME_COMPOUNDS:  # their plurals, unless listed ("sticky notes": plural of "sticky note")
        parts = p.split()
        pl = parts[-1] + ("es" if parts[-1].endswith(("s", "x", "z", "ch", "sh")) else "s")
        add(parts[:-1] + [pl], Token(NOUN, " ".join(parts[:-1] + [pl]), p))
    for p in V.REL_MARKERS:
        add(p.split(), Token(MARKER, p))
    for p in V.PARTICLES:
        add(p.split(), Token(PARTICLE, p))
    for p in ("can not", "can i", "can we", "can the robot", "could the robot", "i am", "you are", "we are"):
        add(p.split(), Token(FILLER, p))

    words: dict[str, Token] = {}

    def addw(w: str, tok: Token) -> None:
        words.setdefault(w, tok)

    for v in V.PICK_VERBS:
        for f in V.verb_forms(v):
            addw(f, Token(VERB, f, "pick"))
    for f in V.PICK_VERB_WORDS:
        addw(f, Token(VERB, f, "pick"))
    for v in V.PLACE_VERBS:
        for f in V.verb_forms(v.replace("+", " ")):
            addw(f, Token(VERB, f, "place"))
    for v in V.WANT_VERBS:
        for f in V.verb_forms(v):
            addw(f, Token(VERB, f, "want"))
    for v in V.MOTION_VERBS:
        for f in V.verb_forms(v):
            addw(f, Token(VERB, f, "place"))
    for cls, verbs in (("pick", V.PICK_VERBS), ("place", V.PLACE_VERBS)):
        for v in verbs:
            for f in V.past_forms(v.replace("+", " ")):
                addw(f, Token(VERB, f, cls))
                _PAST_FORMS.add(f)
    for w in ("this", "that", "these", "those"):
        addw(w, Token(THAT, w))
    for w in V.DETERMINERS:
        addw(w, Token(DET, w))
    for w in V.PRONOUNS:
        if " " not in w:
            addw(w, Token(PRON, w))
    for w in ("one", "ones"):
        addw(w, Token(ONE, w))
    for table, key in ((lex.color_words, "color"), (lex.size_words, "size"), (lex.material_words, "material")):
        for w, v in table.items():
            if " " not in w:
                addw(w, Token(ADJ, w, (key, v)))
    for key, ws in V.OTHER_ADJECTIVES.items():
        for w in ws:
            parts = w.replace("-", " ").split()  # the words as normalised ("polka-dot" -> polka dot)
            if len(parts) > 1:
                add(parts, Token(ADJ, " ".join(parts), (key, " ".join(parts))))
            else:
                addw(w, Token(ADJ, w, (key, w)))
    for w in V.SHADES:
        addw(w, Token(SHADE, w))
    for w, af in _DIR_WORDS.items():
        addw(w, Token(AF, w, af))
    addw("of", Token(OF, "of"))
    addw("with", Token(WITH, "with"))
    addw("and", Token(AND, "and"))
    for w in ("me", "us", "myself"):
        addw(w, Token(ME, w))
    for w in V.NUMBERS:
        addw(w, Token(NUM, w))
    for w in _ORDINALS:
        addw(w, Token(ORD, w))
    for w, g in V.GENERIC_NOUNS.items():
        addw(w, Token(NOUN, w, g))
    for w in lex.category_words:
        if " " not in w:
            addw(w, Token(NOUN, w, lex.singular(w)))
    for w in V.STOP_WORDS:
        addw(w, Token(STOP, w))

    known = set(words)
    for seq in phrases:
        known.update(seq)
    known.update(("a", "i", "'s", "number") + _COUNTING_WORDS + V.SPELLING_NOUNS)
    known.update(_SPELLING_PLURALS)
    for p in V.EDGE_INTERJECTIONS + V.PROCEDURE_WORDS + V.CALL_SIGN_STATIONS + V.CALL_SIGN_CODES + V.CLAUSE_FORMULAS \
            + V.PERSON_NOUNS + _POSE_PARTICIPLES + _PARTICIPLES + _GRADABLE + _RESULT_STATES + _ER_NOUNS:
        known.update(p.split())  # never "corrected" into a vocabulary word ("folks" is no "forks")
    starts: dict[str, set[int]] = {}
    for seq in phrases:
        if len(seq) > 1:
            starts.setdefault(seq[0], set()).add(len(seq))
    return _Tables(phrases=phrases, starts={w: tuple(sorted(ls, reverse=True)) for w, ls in starts.items()},
                   words=words,
                   known=frozenset(known), lex=lex)


def _delete_index(t: _Tables) -> dict[str, tuple[str, ...]]:
    """Symmetric-delete index of the vocabulary (words of 3+ letters): every string one
    deletion away -> the words it comes from. Built on the first unknown word only."""
    if "deletes" in t.lazy:
        return t.lazy["deletes"]
    deletes: dict[str, list[str]] = {}
    for w in t.known:
        if len(w) < 3 or not _WORD_CHARS.match(w) or w in _SPELLING_PLURALS:
            continue
        for d in _deletes(w, 1) | {w}:
            deletes.setdefault(d, []).append(w)
    t.lazy["deletes"] = {k: tuple(sorted(v)) for k, v in deletes.items()}
    return t.lazy["deletes"]


@lru_cache(maxsize=None)
def _with_frame(spec: V.RelSpec, frame: str) -> V.RelSpec:
    return V.RelSpec(relation=spec.relation, af=spec.af, frame=frame, dest=spec.dest, source=spec.source,
                     by_kind=spec.by_kind, drops_object=spec.drops_object)


# ----------------------------------------------------------------------------------------
# Spelling correction
# ----------------------------------------------------------------------------------------

def _dl_distance(a: str, b: str) -> int:
    """Optimal-string-alignment (restricted Damerau-Levenshtein) distance."""
    la, lb = len(a), len(b)
    prev2: list[int] = []
    prev = list(range(lb + 1))
    for i in range(1, la + 1):
        cur = [i] + [0] * lb
        for j in range(1, lb + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        prev2, prev = prev, cur
    return prev[lb]


#: Endings of inflected and derived words (see :func:`_allowed`).
_INFLECTIONS = ("ing", "ings", "ed", "er", "ers", "est", "ly", "tion", "tions", "ment", "ments", "ness", "able")


def _allowed(word: str, cand: str, dist: int) -> bool:
    """Which single edits count as typos. Real words one edit from the vocabulary are
    common ("sauce"/"saucer", "cable"/"table"), so below 7 letters only a swap of
    neighbours ("pikc") or a doubled / undoubled letter ("lemmon", "carot", "grabb") is
    corrected, and from 5 letters on a letter lost inside the word ("baskt"; never the last
    letter: "sauce" is no "saucer"); from 7 letters on any single edit is."""
    n = len(word)
    if n < 4 or dist != 1:
        return False
    if n >= 5 and word.endswith("s") and cand.endswith("s") and len(cand) > 4 and word[-2] == cand[-2]:
        # a plural is corrected as its singular would be ("beads" is no "breads": "bead" is no
        # "bread"; "baskts" is "baskets" as "baskt" is "basket")
        return _allowed(word[:-1], cand[:-1], _dl_distance(word[:-1], cand[:-1]))
    if len(cand) == n and cand[0] != word[0] and cand[1:] == word[1:]:
        return False  # a different first letter is a different word ("toaster" / "coaster")
    if len(cand) == n and sorted(cand) == sorted(word):
        return cand[0] == word[0]  # a swap ("pikc"); one that moves the first letter makes a word ("bale"/"able")
    if n >= 7 and not word.endswith(_INFLECTIONS):
        return True
    if n >= 7 and len(cand) == n:
        # a one-letter change inside an inflected word is most often another real word the
        # vocabulary lacks ("painting" / "pointing", "cooling" / "cooking"): never corrected;
        # a letter more or less only as in shorter words ("breaker" is no "beaker")
        return False
    if len(cand) == n - 1:  # the typo has an extra letter: it must repeat a neighbour
        i = next((k for k in range(len(cand)) if cand[k] != word[k]), len(cand))
        return (i > 0 and word[i] == word[i - 1]) or (i + 1 < n and word[i] == word[i + 1])
    if len(cand) == n + 1:  # the typo lost a letter: one of a doubled pair, or (5+ letters) inside the word
        i = next((k for k in range(n) if cand[k] != word[k]), n)
        if n >= 5 and 0 < i < n and not word.endswith("er"):
            # "baskt" -> "basket", "alphabt" -> "alphabet" (never a lost last letter: "sauce"); an
            # -er word is most often a real one, a tool's name ("sorter" is no "shorter")
            return True
        return (i > 0 and cand[i] == cand[i - 1]) or (i + 1 < len(cand) and cand[i] == cand[i + 1])
    return False


#: Spoken numbers a speech recogniser writes as their homophones ("the too cups", "the for
#: plates"): read as the number only between a definite determiner and a plural noun, where
#: the word itself can mean nothing else.
_NUMBER_HOMOPHONES = {"to": "two", "too": "two", "for": "four"}
_HOMOPHONE_DETS = frozenset({"the", "these", "those"})


#: Colour and side words a speech recogniser writes as their homophones ("the blew cup",
#: "the read block", "from the write side"): read as the word meant only right after a
#: determiner, before a noun (a side word also at the end or before "side" / "of"), where
#: the verb can stand in no sentence.
_WORD_HOMOPHONES = {"blew": "blue", "read": "red", "write": "right"}
_WORD_HOMOPHONE_DETS = frozenset({"the", "a", "your", "my", "ur", "this", "that"})


def _number_homophones(words: list[str], tables: _Tables) -> list[str]:
    """``words`` with each number homophone between a definite determiner and a plural
    noun read as the number (see :data:`_NUMBER_HOMOPHONES`), and each colour / side
    homophone after a determiner read as the word meant (:data:`_WORD_HOMOPHONES`)."""
    out = list(words)
    for i in range(len(out) - 1):
        if out[i] == "2" and out[i + 1] in _WORD_HOMOPHONE_DETS | {"an"}:
            out[i] = "to"  # chat "closest 2 the plate", "next 2 ur cup": never a count before a determiner
    for i in range(1, len(out)):
        nxt = tables.words.get(out[i + 1]) if i + 1 < len(out) else None
        noun_next = nxt is not None and nxt.kind in (NOUN, WORD)
        if out[i] in _NUMBER_HOMOPHONES and out[i - 1] in _HOMOPHONE_DETS and i + 1 < len(out):
            if noun_next and nxt is not None and isinstance(nxt.value, str) and nxt.value != out[i + 1]:
                out[i] = _NUMBER_HOMOPHONES[out[i]]
        elif out[i] in _WORD_HOMOPHONES and out[i - 1] in _WORD_HOMOPHONE_DETS:
            meant = _WORD_HOMOPHONES[out[i]]
            if meant == "right":
                if i + 1 == len(out) or out[i + 1] in (",", ".", ";", "!", "?", "side", "of", "one", "1", "hand"):
                    out[i] = meant
            elif noun_next or (i + 1 < len(out) and out[i + 1] in ("one", "1")):
                out[i] = meant
    return out


def correct_word(word: str, tables: _Tables | None = None) -> str:
    """Spelling correction against the default tables (cached) or the given ones."""
    if tables is None or tables is _tables():
        return _correct_cached(word)
    return _correct(word, tables)


@lru_cache(maxsize=8192)
def _correct_cached(word: str) -> str:
    return _correct(word, _tables())


def _correct(word: str, tables: _Tables) -> str:
    """The vocabulary word closest to an unknown ``word`` under the rules of :func:`_allowed`
    (ties: same first letter, then content words before function words, then the same
    length, then alphabetical), or ``word`` itself; a real English word (the lemma tables of
    :func:`_lemmas`) keeps its spelling unless the correction is a form of the same word."""
    t = tables or _tables()
    if word in V.FUNCTION_TYPOS and word not in t.known:
        return V.FUNCTION_TYPOS[word]  # "teh" = the: too short for the edit rules below
    if 3 <= len(word) <= 6 and word not in t.known and _WORD_CHARS.match(word) and not set(word) & set("aeiouy"):
        # a word without a vowel is no English word: chat spelling with its vowel left out
        # ("bwl" -> bowl), corrected only to the one lexicon noun one inserted vowel away
        nouns = {w for w in (word[:i] + v + word[i:] for i in range(1, len(word) + 1) for v in "aeiou")
                 if (tok := t.words.get(w)) is not None and tok.kind == NOUN}
        if len(nouns) == 1:
            return nouns.pop()
    # a word past MAX_WORD_CHARS is longer than any vocabulary word plus one edit: it has
    # no correction, and its deletes would cost the square of its length (H1, issue 12)
    if word in t.known or len(word) < 4 or len(word) > MAX_WORD_CHARS or not _WORD_CHARS.match(word):
        return word
    index = _delete_index(t)
    cands: set[str] = set()
    for d in _deletes(word, 1) | {word}:
        cands.update(index.get(d, ()))
    best: tuple | None = None
    for c in cands:
        dist = _dl_distance(word, c)
        if not _allowed(word, c, dist):
            continue
        tok = t.words.get(c)
        if c in _PAST_FORMS or (tok is not None and tok.kind in (FILLER, MARKER, STOP, PARTICLE) and (
                len(c) != len(word) or sorted(c) != sorted(word)) and c not in ("except", "without")) or (
                tok is not None and tok.kind == ADJ and tok.value[0] not in ("color", "size", "material")):
            continue  # never into a word read silently or reported anyway ("sticker", "cracker")
        one = t.phrases.get((c,))
        if one is not None and one.kind in (REL, AF, SEQ, FILLER, MARKER, CUE) and len(word) > len(c):
            i = next((j for j in range(len(c)) if c[j] != word[j]), len(c))
            if not ((i > 0 and word[i] == word[i - 1]) or (i + 1 < len(word) and word[i] == word[i + 1])):
                continue  # a typed extra letter makes no relation word ("bedside" is no "beside"; "besidde" is)
        content = 0 if tok is None or tok.kind in (VERB, NOUN, ADJ, AF) else 1
        plural = 0 if t.lex.singular(c) == c else 1  # "tomatoe" -> "tomato", not "tomatos"
        key = (dist, 0 if c[0] == word[0] else 1, content, plural, abs(len(c) - len(word)), c)
        if best is None or key < best:
            best = key
    if best is not None and _english(word) and not _lemmas(word) & _lemmas(best[-1]):
        # a real word is never "corrected" ("vintage" is no "vantage", "bowel" no "bowl"); only a form
        # of the same word is ("scissor" -> scissors)
        return word
    return best[-1] if best else word


def _lemmas(word: str) -> frozenset[str]:
    """The lemmas of an English ``word`` (any part of speech); empty for a non-word."""
    return V.english_lemmas(word)


def _english(word: str) -> bool:
    """Is ``word`` a real English word (one the lemma tables know)?"""
    return bool(V.english_lemmas(word))


def _parts_of_speech(word: str) -> frozenset[str]:
    """The parts of speech the lemma tables know for ``word`` ("ADJ", "NOUN", "VERB", ...)."""
    return V.english_pos(word)


# ----------------------------------------------------------------------------------------
# Tagging
# ----------------------------------------------------------------------------------------

def tag(words: list[str], tables: _Tables | None = None,
        spans: list[tuple[int, int]] | None = None) -> list[Token]:
    """Longest-match phrase tagging followed by a context pass (see module docstring).

    ``spans`` (one ``(start, end)`` per word) gives each token the character offsets of
    the words it covers; every token gets its position in the stream as ``idx``."""
    t = tables or _tables()
    toks: list[Token] = []
    i, n = 0, len(words)

    def put(tok: Token, a: int, b: int) -> None:
        if spans is not None:
            tok = Token(tok.kind, tok.text, tok.value, spans[a][0], spans[b - 1][1])
        toks.append(tok)

    while i < n:
        w = words[i]
        if w in ",;.!?:":
            put(Token(PUNCT, w), i, i + 1)
            i += 1
            continue
        hit = None
        split_side = False  # "the camera-left kettle": a viewer's cue, then its side
        for L in t.starts.get(w, ()):
            if i + L > n:
                continue
            key = tuple(words[i:i + L])
            if key in t.phrases:
                cand = t.phrases[key]
                if cand.kind == AF and L >= 2 and i + L < n and key[-1] in ("left", "right") \
                        and V.POSSESSORS.get(key[:-1]) in ("user", "robot", "camera") \
                        and _noun_like(words[i + L], t) and words[i + L] not in V.PART_NOUNS:
                    # "the camera-left kettle", "my right jug", "the robot's left tin": the viewer's cue,
                    # then the side as a modifier of the noun after it (never "camera" as the noun)
                    hit = (Token(CUE, " ".join(key[:-1]), V.POSSESSORS[key[:-1]]), L)
                    split_side = True
                    break
                if cand.kind == AF and i + L < n and key[-1] != "of" and (  # ("in centre of table": its noun)
                        _noun_like(words[i + L], t) or words[i + L] in _REGION_NOUNS or words[i + L] in V.PART_NOUNS
                        or (words[i + L] in _DIR_WORDS and i + L + 1 < n
                            and (words[i + L - 1] in _DIR_WORDS or words[i + L - 1] == "back")
                            and (words[i + L + 1] in _REGION_NOUNS or words[i + L + 1] == "of"
                                 or _noun_like(words[i + L + 1], t)))):
                    continue  # "in the left bowl" is "in" + "the left bowl", not "in the left"
                if cand.kind == AF and key[0] == "of" and i + L < n and words[i + L] == "of":
                    continue  # "the pen of the middle of the desk": a region's "of", not "the pen of the middle"
                if cand.kind == FILLER and key[-1] in ("on", "in") and i + L < n and words[i + L] in V.DETERMINERS:
                    continue  # "has to go on the tray": "go" + "on the tray", not the filler "go on"
                if cand.kind == VERB and toks and (toks[-1].kind in (ADJ, SHADE, ORD) or (
                        toks[-1].kind == DET and toks[-1].text not in ("all", "both", "each", "every"))):
                    continue  # "take the fish out of the tank": a noun after a determiner, not "fish out"
                if cand.kind == FILLER and key == ("make", "it") and not (i + L < n and words[i + L] in ("the", "a", "an")):
                    continue  # "make it the blue one" corrects; "make it stand" is no correction
                hit = (cand, L)
                break
        if hit is None and (w,) in t.phrases and w not in t.words:
            hit = (t.phrases[(w,)], 1)
        if hit is None and (w,) in t.phrases and t.phrases[(w,)].kind in (CUE, REL, SEQ, FILLER, MARKER, AF):
            # single-word relation / sequence / filler words beat the word table, except
            # where the word table holds a noun ("orange"), a verb, or a modifier word
            wt = t.words[w]
            if wt.kind not in (NOUN, VERB, ADJ, AF, ORD, THAT, DET):
                hit = (t.phrases[(w,)], 1)
        if hit is not None and split_side:
            put(hit[0], i, i + hit[1] - 1)  # the viewer of "the camera-left kettle" ...
            put(t.words[words[i + hit[1] - 1]], i + hit[1] - 1, i + hit[1])  # ... and its side
            i += hit[1]
            continue
        if hit is not None:
            put(hit[0], i, i + hit[1])
            i += hit[1]
            continue
        if w in t.words:
            put(t.words[w], i, i + 1)
        elif w == "'s":
            put(Token(POSS, w), i, i + 1)
        elif w.isdigit():
            put(Token(NUM, w), i, i + 1)
        else:
            put(Token(WORD, w, t.lex.singular(w)), i, i + 1)
        i += 1
    out = _viewpoints(_discourse(_edges(_recipients(_future_frames(_compound_heads(_told_before(
        _context(_having_done(_vague_hedges(_vertical_ranks(_counting(_uniqueness(toks)))))))))))))
    return [Token(x.kind, x.text, x.value, x.start, x.end, k) for k, x in enumerate(out)]


#: Words saying the object is the one of its kind ("the only pear", "the lone green mug").
_UNIQUE_WORDS = ("only", "lone", "sole", "solitary")


def _uniqueness(toks: list[Token]) -> list[Token]:
    """A uniqueness word between a determiner and the phrase it opens ("the only banana", "that
    lone blue plate") adds nothing: the program names the object, and whether it is the only one
    is the scene's to say (one banana executes, two clarify). The token is left out (the phrase
    reads on; the coverage checker consumes the word). Elsewhere ("only the red ones", "take
    only the cup") the word keeps its tag."""
    out = [t for k, t in enumerate(toks) if not (
        0 < k < len(toks) - 1 and t.text in _UNIQUE_WORDS and toks[k - 1].kind in (DET, THAT)
        and toks[k + 1].kind in (NOUN, WORD, ADJ, SHADE, ONE, NUM))]
    return _robot_nouns(_held_nouns(_shade_nouns(_made_of(_one_words(out)))))


#: Words that stand for "one" after a modifier in Hindi-English ("the red wala", "smallest wala
#: cup": "the smallest cup").
_ONE_WORDS = ("wala", "waala", "vala", "wali", "wale")


#: Participles that say the object is in the gripper ("the grasped block").
_HELD_WORDS = ("grasped", "held", "gripped")


def _held_nouns(toks: list[Token]) -> list[Token]:
    """"the grasped block", "that held cup": the object in the gripper, said with its noun, is
    the held object like "the grasped object" (one pronoun token over the three words; what it
    is called is what was picked, the held reference carries no category)."""
    out: list[Token] = []
    k = 0
    while k < len(toks):
        t = toks[k]
        if t.kind in (DET, THAT) and t.text in ("the", "that") and k + 2 < len(toks) \
                and toks[k + 1].text in _HELD_WORDS and toks[k + 2].kind in (NOUN, WORD) \
                and (k + 3 >= len(toks) or toks[k + 3].kind not in (NOUN, WORD)):
            out.append(Token(PRON, f"{t.text} {toks[k + 1].text} object", None, t.start, toks[k + 2].end))
            k += 3
            continue
        out.append(t)
        k += 1
    return out


def _robot_nouns(toks: list[Token]) -> list[Token]:
    """"robot" read as the addressee (a filler) is a thing when it ends a name after the name's
    words ("the wind-up robot", "the toy robot", "a robot figure"): after a noun, an unknown word
    or a particle of a hyphenated modifier ("wind-up"), and not after "hey" / "ok" / a comma."""
    out = list(toks)
    for k in range(1, len(out)):
        t, prev = out[k], out[k - 1]
        if t.kind == FILLER and t.text == "robot" and prev.kind in (NOUN, WORD, PARTICLE, ADJ, SHADE) \
                and prev.text not in ("hey", "ok", "okay", "hi", "hello", "yo") and k >= 2 \
                and out[k - 2].kind in (DET, THAT, NOUN, WORD, ADJ, SHADE, NUM):
            out[k] = t.again(NOUN, "robot")
            if prev.kind == PARTICLE and out[k - 2].kind == WORD:
                out[k - 1] = prev.again(WORD, prev.text)  # ("wind-up": the particle is part of the name)
    return out


def _shade_nouns(toks: list[Token]) -> list[Token]:
    """A shade word that names a thing ("lighter", "cooler": :data:`_ER_NOUNS`) ending its phrase
    ("put the lighter in the bag", "grab a lighter") is the head noun; before a colour or
    "one" ("the lighter blue cup", "the lighter one") it stays a shade."""
    out = list(toks)
    for k, t in enumerate(out):
        if t.kind != SHADE or t.text not in _ER_NOUNS or k == 0 or out[k - 1].kind not in (DET, THAT, ADJ, POSS):
            continue
        nxt = out[k + 1] if k + 1 < len(out) else None
        if nxt is None or nxt.kind in (PUNCT, REL, AND, SEQ, VERB, FILLER, WITH, MARKER, PARTICLE, CUE, AF):
            out[k] = t.again(NOUN, t.text)
    return out


def _made_of(toks: list[Token]) -> list[Token]:
    """A relative marker before "made of <material>" ("the box which is made of cardboard") is
    left out: the phrase reads as "the box made of cardboard" (a material attribute); the
    coverage checker consumes the marker's words."""
    n = len(toks)
    return [t for k, t in enumerate(toks) if not (
        t.kind == MARKER and k + 3 < n and toks[k + 1].text in _MADE_WORDS
        and (toks[k + 2].kind == OF or toks[k + 2].text in ("from", "out of"))
        and toks[k + 3].kind == ADJ and toks[k + 3].value[0] == "material")]


def _one_words(toks: list[Token]) -> list[Token]:
    """A "one" word (:data:`_ONE_WORDS`) after a modifier is "one": before a noun it adds
    nothing ("smallest wala cup" -> the smallest cup; the token is left out, the coverage
    checker consumes the word), at the end of the phrase it is the head ("the red wala" ->
    the red one). Elsewhere it stays a filler."""
    out: list[Token] = []
    for k, t in enumerate(toks):
        if t.text in _ONE_WORDS and out and out[-1].kind in (ADJ, SHADE, AF, ORD, NUM):
            nxt = toks[k + 1] if k + 1 < len(toks) else None
            if nxt is not None and nxt.kind in (NOUN, WORD):
                continue
            t = t.again(ONE)
        out.append(t)
    return out


#: Forms of the verbs of moving oneself ("head over to the red cup and lift it"): a
#: filler unless a place phrase follows.
_MOTION_FORMS = frozenset(f for v in V.MOTION_VERBS for f in V.verb_forms(v))
#: Words that say an ordinal is counted ("counting from the right", "as counted from the
#: left", "starting from the front"): the end follows, the word itself adds nothing.
_COUNTING_WORDS = ("counting", "counted", "count", "starting", "started", "beginning", "going", "reading",
                   "numbering", "numbered", "start")
_SIDE_AF = {"leftmost", "rightmost", "frontmost", "backmost"}


def _side_ahead(toks: list[Token], k: int) -> bool:
    """Does ``toks[k:]`` start with "from [the / my / your] <side>" ("from the left",
    "from your right", "from left side")?"""
    while k < len(toks) and toks[k].kind == FILLER:
        k += 1  # "number two counting from the left"
    if k + 1 < len(toks) and toks[k].kind == REL and toks[k].text == "in" and toks[k + 1].text.startswith("from"):
        k += 1  # "the mug three in from the right": "in from" counts from that end
    if k < len(toks) and toks[k].kind == CUE and toks[k].text.startswith("from "):
        pass  # "from the robot's left": the cue phrase holds the "from"
    elif k >= len(toks) or not (toks[k].kind == REL and isinstance(toks[k].value, V.RelSpec)
                                and toks[k].value.source):
        return False
    k += 1
    while k < len(toks) and toks[k].kind in (DET, POSS):
        k += 1
    if k >= len(toks):
        return False
    t = toks[k]
    if t.kind == AF:
        v = t.value if isinstance(t.value, str) else t.value.af
        return v in _SIDE_AF
    return t.kind == REGION or (t.kind in (WORD, NOUN) and t.text == "end") \
        or (t.kind == PARTICLE and t.text == "back")  # "counting from the end", "from the back" (pre-context)


#: Vagueness hedges said before a position or relation ("kinda by the kettle", "sort of in the
#: middle", "more or less on the left"): the hedged place is not the place (reported with it,
#: as "halfway off the edge" is), never a word of a name ("cup kinda") or a landmark.
_VAGUE_HEDGES = {("kinda",): "kinda", ("sorta",): "sorta", ("kind", "of"): "kind of", ("sort", "of"): "sort of",
                 ("more", "or", "less"): "more or less", ("roughly",): "roughly", ("somewhat",): "somewhat",
                 ("approximately",): "approximately", ("vaguely",): "vaguely", ("kinda", "sorta"): "kinda sorta"}


def _vague_hedges(toks: list[Token]) -> list[Token]:
    """A hedge right before a relation or a side ("the jar kind of in the middle", "the cup
    kinda by the kettle") becomes one unrepresentable hedge token (see :data:`_VAGUE_HEDGES`),
    which the chunker reports together with the place it hedges."""
    out: list[Token] = []
    k = 0
    while k < len(toks):
        hit = None
        for words, name in _VAGUE_HEDGES.items():
            n = len(words)
            if tuple(t.text for t in toks[k:k + n]) == words and k + n < len(toks) \
                    and toks[k + n].kind in (REL, AF) and toks[k].start >= 0:
                if hit is None or n > hit[0]:
                    hit = (n, name)
        if hit is None:
            out.append(toks[k])
            k += 1
            continue
        n, name = hit
        out.append(Token(UNREP, name, None, toks[k].start, toks[k + n - 1].end, toks[k].idx))
        k += n
    return _offsets(out)


#: Amounts said before a bare direction ("move the cup a bit to the left", "slide it slightly
#: right", "a few inches back"): a move relative to where the object is, which no place goal
#: of the schema carries (never the table's left region).
_OFFSETS = (("a bit",), ("a little",), ("slightly",), ("a little bit",), ("a", "bit"), ("a", "tad"), ("a", "touch"),
            ("just", "a", "bit"), ("a", "few", "inches"), ("an", "inch"), ("a", "few", "centimeters"),
            ("a", "few", "centimetres"), ("a", "few", "cm"), ("a", "smidge"), ("an", "inch", "or", "two"))


def _offsets(toks: list[Token]) -> list[Token]:
    """An amount right before a bare direction (see :data:`_OFFSETS`) and that direction
    become unrepresentable tokens: reported together, never a region or a side."""
    out = list(toks)
    for k in range(len(toks)):
        for words in _OFFSETS:
            n = len(words)
            if tuple(t.text for t in toks[k:k + n]) != words or k + n >= len(toks):
                continue
            d = toks[k + n]
            if d.kind != AF or d.start < 0 or toks[k].start < 0:
                continue
            for x in range(k, k + n + 1):
                out[x] = toks[x].again(UNREP)
            break
    return _stage_directions(out)


#: Stage directions: places in the performers' frame facing the audience ("stage left" is the
#: audience's right), which no frame of the scene is: reported, never "left" or a "stage" landmark.
_STAGE_WORDS = ("upstage", "downstage", "offstage", "backstage", "onstage")


def _stage_directions(toks: list[Token]) -> list[Token]:
    """"stage left / right", "center stage", "upstage (left)", "downstage center" become one
    unrepresentable token (reported)."""
    out: list[Token] = []
    k = 0
    while k < len(toks):
        t = toks[k]
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        n = 0
        if t.text == "stage" and nxt is not None and nxt.text in ("left", "right"):
            n = 2
        elif t.text in ("center", "centre") and nxt is not None and nxt.text == "stage":
            n = 2
        elif t.text in _STAGE_WORDS:
            n = 2 if nxt is not None and nxt.text in ("left", "right", "center", "centre") else 1
        if n == 0 or t.start < 0 or toks[k + n - 1].start < 0:
            out.append(t)
            k += 1
            continue
        if out and out[-1].kind == REL and out[-1].text in ("from", "at", "to", "on", "in"):
            out[-1] = out[-1].again(FILLER)  # "from stage left": the preposition is a function word of it
        out.append(Token(UNREP, " ".join(x.text for x in toks[k:k + n]), None, t.start, toks[k + n - 1].end, t.idx))
        k += n
    return out


#: Vertical ends a rank may count from ("the second box from the top"): the schema ranks along
#: the table's axes only, so such a rank is reported, never a rank from an unnamed end.
_VERTICAL_ENDS = ("top", "bottom", "topmost", "bottommost", "uppermost", "lowermost", "highest", "lowest")


def _vertical_ranks(toks: list[Token]) -> list[Token]:
    """A rank counted from a vertical end ("the second block from the bottom of the tower",
    "the jar third from the top", "the fourth box from the top of the stack"): the ordinal
    and the end (with the stack or pile it names) become unrepresentable tokens, reported;
    "from" and its determiners are function words. A rank that names a part ("the second
    shelf from the top") is left to the part reading."""
    out = list(toks)
    for k, tok in enumerate(toks):
        if tok.kind != ORD:
            continue
        if k + 1 < len(toks) and toks[k + 1].kind in (WORD, ADJ) and toks[k + 1].text not in _SIZE_SUPERLATIVE \
                and toks[k + 1].text not in _SIZE_COMPARATIVE and _graded(toks[k + 1].text, load_lexicon()):
            # "the second heaviest dumbbell", "the rod third longest": a rank of a grade the schema
            # has no relation for is reported with it, never a rank from an unnamed end
            out[k], out[k + 1] = tok.again(UNREP), toks[k + 1].again(UNREP)
            continue
        j = k + 1
        while j < len(toks) and j <= k + 4 and toks[j].kind in (NOUN, WORD, ADJ, SHADE, ONE):
            j += 1
        if j >= len(toks) or toks[j].kind != REL or any(t.text in V.PART_NOUNS or str(t.value) in V.PART_NOUNS
                                                        for t in toks[k + 1:j]):
            continue
        rel = toks[j]
        words = rel.text.split()
        if words[:1] != ["from"]:
            continue
        if len(words) > 1:  # one relation token: "from the top of"
            if not (set(words[1:]) & set(_VERTICAL_ENDS)):
                continue
            end, e = j, j
        else:
            e = j + 1
            while e < len(toks) and toks[e].kind == DET:
                e += 1
            if e >= len(toks) or toks[e].text not in _VERTICAL_ENDS or (
                    e + 1 < len(toks) and toks[e + 1].kind in (NOUN, WORD, ADJ)):
                continue  # ("the third can from the top shelf": a part the can is on, no end)
            end = e
        last = end
        if last + 1 < len(toks) and (toks[last + 1].kind == OF or rel.text.endswith(" of")):
            m = last + 1 if toks[last + 1].kind == OF else last
            m += 1
            while m < len(toks) and (toks[m].kind in (DET, ADJ, SHADE, NOUN, WORD)
                                     or toks[m].kind == VERB and toks[m].text in V.GROUP_NOUNS):
                m += 1
            last = m - 1  # "... of the tower", "... of the stack": the stack or pile it counts in
        out[k] = tok.again(UNREP)
        for x in range(j, end):
            out[x] = toks[x].again(FILLER)  # "from the": function words
        out[end] = Token(UNREP, " ".join(t.text for t in toks[end:last + 1]), None, toks[end].start,
                         toks[last].end, toks[end].idx)
        for x in range(end + 1, last + 1):
            out[x] = Token(FILLER, "", None, -1, -1, toks[x].idx)  # covered by the token above
    return [t for t in out if not (t.kind == FILLER and t.start < 0 and t.text == "")]


def _ranked_before(out: list[Token]) -> bool:
    """Do the last tokens read so far hold a rank of the current phrase ("the fourth jar",
    "the second red one", "the jar second"): an ordinal, then only words of the phrase?"""
    for t in reversed(out[-5:]):
        if t.kind == ORD:
            return True
        if t.kind not in (NOUN, WORD, ADJ, SHADE, ONE):
            return False
    return False


def _counting(toks: list[Token]) -> list[Token]:
    """Ordinals said as numbers: "cup number two from the left", "no. 3", "the mug three
    from the right" (a cardinal before "from <side>" counts from that end) become ordinal
    tokens whose value is the rank; "counting" / "counted" / "starting" before "from" is a
    filler ("the third bowl counting from the right")."""
    out: list[Token] = []
    skip = False
    as_last: set[int] = set()  # "end" of "the second-from-the-end cup": counted from the end
    for k, tok in enumerate(toks):
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        if skip:
            skip = False
            continue
        if k in as_last:
            out.append(Token(ORD, "last", None, tok.start, tok.end, tok.idx))
            continue
        if tok.text == "next to" and nxt is not None and nxt.text == "last" and out and out[-1].kind in (DET, POSS):
            out.append(Token(ORD, "penultimate", None, tok.start, nxt.end))  # "the next-to-last bowl"
            skip = True
            continue
        val = _NUMBER_VALUE.get(tok.text) if tok.text != "couple" else None
        if val is None and tok.kind == NUM and tok.text.isdigit() and 0 < int(tok.text) <= 20:
            val = int(tok.text)
        if tok.kind == WORD and tok.text in ("number", "no", "num", "nr") and nxt is not None and nxt.kind == NUM \
                and (nxt.text.isdigit() or nxt.text in _NUMBER_VALUE or nxt.text == "one"):
            out.append(tok.again(FILLER))  # "number two": the number is the rank
            continue
        if tok.kind == NUM and (val is not None or tok.text == "one") and out and out[-1].kind == FILLER \
                and out[-1].text in ("number", "no", "num", "nr"):
            out.append(tok.again(ORD, val or 1))
            continue
        if tok.kind == NUM and val is not None and _side_ahead(toks, k + 1) \
                and not (tok.text == "1" and out and out[-1].kind in (ADJ, SHADE, ORD, AF)):
            out.append(tok.again(ORD, val))  # "the mug three from the right" (not "the 2nd red 1 from ...")
            continue
        if tok.kind in (WORD, STOP, FILLER, VERB) and tok.text in _COUNTING_WORDS and (
                _side_ahead(toks, k + 1) or (nxt is not None and nxt.kind == REL and nxt.text == "from"
                                             and _ranked_before(out))):  # ("... counting from the kettle")
            out.append(tok.again(FILLER))
            continue
        if tok.kind == WORD and tok.text in ("far", "extreme") and nxt is not None and nxt.kind == AF \
                and nxt.text in _DIR_WORDS and not (k + 2 < len(toks) and toks[k + 2].text in _REGION_NOUNS):
            # ("the far right corner of the table": "far" is the back there)
            out.append(tok.again(FILLER))  # "the far left cup", "the extreme right one": the side, intensified
            continue
        if tok.kind == REL and tok.text == "in" and _side_ahead(toks, k) and _ranked_before(out):
            out.append(tok.again(FILLER))  # "the fourth jar in from the right" = from the right
            continue
        j = k + 1
        while j < len(toks) and toks[j].kind in (DET, POSS):
            j += 1  # "the third-from-the-front jar"
        end = toks[j] if j < len(toks) else None
        if tok.kind == REL and out and out[-1].kind == ORD and end is not None and (
                (end.kind == AF and isinstance(end.value, str) and end.value in _SIDE_AF)
                or (end.kind == PARTICLE and end.text == "back")  # (an AF only after the context pass)
                or (end.kind == WORD and end.text == "end")) and j + 1 < len(toks) \
                and toks[j + 1].kind in (NOUN, WORD, ADJ, SHADE, ONE) and toks[j + 1].text not in _REGION_NOUNS \
                and isinstance(tok.value, V.RelSpec) \
                and tok.value.source:
            out.append(tok.again(FILLER))  # "the second-from-left cup": the end before the noun
            if end.kind == WORD:
                as_last.add(j)  # read as "last": the rank is counted from the end
            continue
        if tok.kind in (FILLER, STOP) and tok.text == "as" and nxt is not None and nxt.text in _COUNTING_WORDS:
            out.append(tok.again(FILLER))
            continue
        out.append(tok)
    return out


_GIVING = ("bring", "brings", "bringing", "fetch", "fetches", "hand", "hands", "pass", "passes", "give", "gives")


def _giving_verb_before(out: list[Token]) -> bool:
    """Is the latest verb of the clause so far a giving verb ("bring the mug over here")?"""
    for t in reversed(out):
        if t.kind == VERB:
            return t.text in _GIVING
        if t.kind in (PUNCT, SEQ, AND):
            return False
    return False


#: The everyday object nouns the spelling correction knows (nouns, like an unknown word).
_SPELLING = frozenset(V.SPELLING_NOUNS)
#: Their regular plurals: known (never corrected), but no correction target ("hose" is no "hoes").
_SPELLING_PLURALS = frozenset(w + ("es" if w.endswith(("s", "x", "z", "ch", "sh")) else "s")
                              for w in V.SPELLING_NOUNS) - _SPELLING


def _noun_like(w: str, t: _Tables) -> bool:
    """Could ``w`` continue a noun phrase (noun, "one", attribute word, unknown word)?"""
    tok = t.words.get(w)
    if tok is not None:
        return tok.kind in (NOUN, ONE, ADJ, SHADE)
    if w in t.known and w not in _SPELLING and t.lex.singular(w) not in _SPELLING:
        # known only from phrases: a noun when it ends a compound name ("pad" of "hot pad")
        if "noun_tails" not in t.lazy:
            t.lazy["noun_tails"] = frozenset(seq[-1] for seq, tk in t.phrases.items() if tk.kind == NOUN)
        return w in t.lazy["noun_tails"]
    return _WORD_CHARS.match(w) is not None


#: Vocatives the lexicon reads as fillers ("..., dear"); only outside a phrase.
_VOCATIVES = frozenset({"dear", "darling", "sweetie", "sweetheart", "buddy", "mate", "pal"})
#: Units of a measure after a number ("the 500 ml flask", "the 2 litre jug", "a 10 mm bolt"):
#: the measure is reported (the scene states no such value), never read as a count.
#: (no one-letter unit and no "in": "put the 2 in the box" keeps its count)
_UNITS = frozenset({"ml", "millilitre", "milliliter", "millilitres", "milliliters", "litre", "liter",
                    "litres", "liters", "cl", "dl", "oz", "ounce", "ounces", "gram", "grams", "kg", "lb",
                    "lbs", "mm", "cm", "inch", "inches", "ft", "volt", "volts", "watt", "watts", "mg",
                    "milligram", "milligrams", "kilo", "kilos", "kilogram", "kilograms", "gallon", "gallons",
                    "quart", "quarts", "pint", "pints", "metre", "metres", "meter", "meters", "centimetre",
                    "centimetres", "centimeter", "centimeters", "millimetre", "millimetres", "millimeter",
                    "millimeters", "pound", "pounds", "amp", "amps", "gig", "gb", "tb", "mb", "ply", "gauge"})
#: A size said as a fraction or a product ("3/8", "2x4"), written by the normaliser as digits x digits.
_MEASURE_RE = re.compile(r"^\d+x\d+$")


#: Subjects before which "left" is the past of "leave" ("the cup you left on the tray").
_LEAVERS = ("i", "you", "we", "they", "u", "ya", "someone", "somebody")


def _left_as_verb(prev: Token, nxt: Token | None, out: list[Token]) -> bool:
    """Is "left" here the past of "leave", not a side? After a subject pronoun that follows
    a noun ("the jar I left on the right", "the mug we left there"), or right after a noun
    when a place or an end of the clause follows ("the bowl left on the table", "the apple
    left in the basket"; "the cup left of the bowl" stays a side, so do "the cup on the
    left" and "the left cup"). Read as a side it would rank the objects (a confident wrong
    referent); read as a verb it is reported."""
    before = out[-2] if len(out) >= 2 else None
    if prev.text in _LEAVERS and prev.kind in (FILLER, PRON, ME) and before is not None \
            and before.kind in (NOUN, WORD, ONE):
        return True
    return prev.kind in (NOUN, WORD) and nxt is not None and nxt.kind == REL and nxt.text not in ("of", "to") \
        and not (isinstance(nxt.value, V.RelSpec) and nxt.value.af is not None)


def _having_done(toks: list[Token]) -> list[Token]:
    """A perfect participle opening a clause ("Having lifted the jar, set it on the tray") is
    the step itself: "having" is a function word and its past form the verb, so the phrase
    is picked and the next clause's "it" is the held object."""
    out = list(toks)
    for k in range(len(out) - 1):
        t, nxt = out[k], out[k + 1]
        if t.text == "having" and t.kind == WORD and (k == 0 or out[k - 1].kind in (PUNCT, FILLER, SEQ)) \
                and nxt.kind == VERB and nxt.text in _PAST_FORMS:
            out[k] = t.again(FILLER)
    return out


#: Subjects of a contact clause about what someone did earlier ("the cup I gave you").
_TELLERS = frozenset(("i", "we", "you", "they", "u", "someone", "somebody"))
#: Verbs after such a subject that are no story of the object: a request or a correction
#: ("the cup I want", "the one I mean"), or "left" (read by :func:`_left_as_verb`).
_NO_STORY_VERBS = frozenset(("want", "wanted", "need", "needed", "like", "mean", "meant", "said", "think", "thought",
                             "guess", "left", "would", "will", "can", "could", "should", "must", "want to"))


#: Adverbs of a story clause between its subject and verb ("the jar I just opened", "the mug
#: grandpa always uses").
_STORY_ADVERBS = ("just", "already", "earlier", "recently", "always", "usually", "often", "sometimes", "normally",
                  "never", "last")
#: Modal and auxiliary words that make no story ("the cup the kid can reach": the clause is a
#: capability, left to the rules for unknown words).
_MODALS = ("would", "will", "can", "could", "should", "must", "might", "may", "is", "are", "was", "were", "has",
           "have", "had", "does", "did")
_PERSON_WORDS = frozenset(V.PERSON_NOUNS) - {"people", "everyone", "everybody", "team"}


def _person_subject(toks: list[Token], k: int) -> bool:
    """Does a person noun ("grandpa", "the kid", "my mom") open a contact clause at ``toks[k]``
    (right after a noun): the subject of what someone did with it? (A pronoun subject -- "I",
    "you", "he", "she" -- is a function word: the span opens at the verb.)"""
    t = toks[k]
    if t.kind == DET and t.text in ("the", "my", "your", "our", "his", "her", "their") and k + 1 < len(toks):
        t = toks[k + 1]
        return t.text in _PERSON_WORDS
    return t.text in _PERSON_WORDS


def _told_before(toks: list[Token]) -> list[Token]:
    """A contact clause after a noun telling what someone did with the object earlier ("the
    cup I gave you earlier", "the jar we brought in first", "the towel you dropped") is a
    modifier the program cannot carry: from its verb to the end of the clause its words are
    reported (``UNREP``); the subject and a leading "just" / "already" stay function words.
    It ends at punctuation, "and", a sequence word, or a place phrase ("on the rack") when
    its verb is a placing one was said before it ("put the plate you washed on the rack")."""
    out = list(toks)
    n = len(out)
    k = 1
    while k < n - 1:
        head, subj = out[k - 1], out[k]
        person = _person_subject(out, k)
        if not ((head.kind in (NOUN, WORD, ONE) or (head.kind == ADJ and head.value[0] == "material"
                                                     and k >= 2 and out[k - 2].kind == DET))
                and (person or subj.text in _CLAUSE_SUBJECTS or (
                subj.text in _TELLERS and subj.kind in (FILLER, PRON, ME)))):
            k += 1
            continue
        j = k + 1 + (1 if person and subj.kind == DET else 0)
        while j < n and (out[j].kind == FILLER or person) and out[j].text in _STORY_ADVERBS:
            j += 1
        aux = j + 1 < n and out[j].text in ("was", "were", "is", "are", "had", "has") and (
            out[j + 1].text.endswith(("ing", "ed")) or out[j + 1].kind == VERB)
        if aux:
            j += 1  # "the bottle the baby was sucking on", "the mug she had used": the verb after its auxiliary
        if j >= n or (not person and out[j].text in _NO_STORY_VERBS) or out[j].text in _MODALS or not (
                out[j].kind in (VERB, MARKER) or (out[j].kind in (WORD, ADJ) and out[j].text.endswith("ed"))
                or (aux and out[j].text.endswith("ing"))
                or (person and out[j].kind == WORD and out[j].text.endswith("s") and len(out[j].text) > 3)):
            k += 1
            continue
        if person:
            # "the mug grandpa always uses", "the toy the kid dropped": a named person is content (the
            # span opens at the noun; an article before it is a function word of the clause, a viewer's
            # possessive is reported with it: "the cup my dad used" -> "my dad used")
            if subj.kind == DET and subj.text not in _OWNERS:
                out[k] = subj.again(FILLER)
            j = k + 1 if subj.kind == DET and subj.text not in _OWNERS else k
        e = _tail_end(out, j + 1, any(t.kind == VERB for t in out[:k - 1]))
        for x in range(j, e):
            t = out[x]
            out[x] = Token(UNREP, t.text, t.text, t.start, t.end, t.idx)
        k = e
    return _describing_clauses(out)


def _tail_end(out: list[Token], e: int, placing: bool) -> int:
    """Where a describing clause that runs from before ``out[e]`` ends: at punctuation, "and", a
    sequence word (one that ends the instruction is the clause's: "the jar I opened first"), or,
    when a verb was said before it (``placing``), at a relation word before a determiner (the
    destination: "put the plate you washed on the rack")."""
    n = len(out)
    while e < n and (out[e].kind not in (PUNCT, AND, SEQ) or (
            out[e].kind == SEQ and (e + 1 == n or out[e + 1].kind == PUNCT))) and not (
            placing and out[e].kind == REL and e + 1 < n and out[e + 1].kind in (DET, ITS)):
        e += 1
    return e


#: Participles after a noun that tell what the object holds ("the flask containing the clear
#: solution", "the jar holding the buttons", "the cup having tea inside", "the pot full of soup").
_CONTENT_WORDS = ("containing", "holding", "having", "carrying", "housing", "storing", "filled", "full", "packed",
                  "stuffed", "loaded")
#: Of those, the ones that take "of" / "with" ("full of soup", "filled with toys").
_FULL_WORDS = ("filled", "full", "packed", "stuffed", "loaded")
#: Words between the noun and such a participle ("the cup that's got coffee in it").
_CONTENT_LINKS = ("that", "which", "thats", "that 's", "which 's", "that has", "which has", "has", "with")


def _describing_clauses(toks: list[Token]) -> list[Token]:
    """A describing clause the program cannot carry is reported from its first content word to
    its end (:func:`_tail_end`), never read as another object or a destination: a participle of
    contents after a noun ("the flask containing the clear solution", "the jar holding the
    buttons" -- not a second pick --, "the cup that's got coffee in it": from "got"), and a pose
    or past participle of a with-phrase with the relation after it ("the kettle with its spout
    turned toward the window", "the jar with the lid screwed on tightly": no destination, no
    anchor "tightly")."""
    out = list(toks)
    n = len(out)
    k = 1
    while k < n:
        t = out[k]
        j = k - 1
        while j > 0 and (out[j].kind in (THAT, MARKER, FILLER) or out[j].text in _CONTENT_LINKS) \
                and out[j].kind not in (NOUN, WORD):
            j -= 1
        after_noun = out[j].kind in (NOUN, WORD, ONE) and j < k
        nxt = out[k + 1] if k + 1 < n else None
        content = after_noun and t.kind not in (NOUN, PUNCT) and nxt is not None and nxt.kind not in (PUNCT, AND, SEQ) \
            and (t.text in _CONTENT_WORDS or (t.text == "got" and j < k - 1)) \
            and (t.text not in _FULL_WORDS or nxt.kind in (OF, WITH))
        participle = t.text in _POSE_PARTICIPLES or (t.kind in (WORD, MARKER) and len(t.text) >= 5
                                                    and t.text.endswith("ed") and not t.text.endswith("eed"))
        pose = participle and k + 1 < n and out[k + 1].kind in (REL, AF) and any(
            u.kind == WITH for u in out[max(0, k - 4):k]) and not any(u.kind == PUNCT for u in out[max(0, k - 4):k])
        if not (content or pose) or (t.text == "having" and (k < 2 or out[k - 1].kind == PUNCT)):
            k += 1
            continue
        e = _tail_end(out, k + 1, any(u.kind == VERB and u.value == "place" for u in out[:j]))
        for x in range(k, e):
            u = out[x]
            out[x] = Token(UNREP, u.text, u.text, u.start, u.end, u.idx)
        k = e
    return out


def _verb_in_clause(toks: list[Token], k: int) -> bool:
    """Is there a verb in ``toks[k:]`` before the clause ends (punctuation, "and", a sequence word)?"""
    for u in toks[k:]:
        if u.kind in (PUNCT, AND, SEQ):
            return False
        if u.kind == VERB:
            return True
    return False


def _context(toks: list[Token]) -> list[Token]:
    """Resolve word-class ambiguities from the neighbours."""
    out: list[Token] = []
    for k, tok in enumerate(toks):
        prev = out[-1] if out else None
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        after_mod = prev is not None and (prev.kind in _MODIFIER_KINDS or prev.kind in (THAT, POSS)
                                          or (prev.kind == AF and prev.text in _DIR_WORDS))
        if tok.kind == VERB and tok.text.endswith("ing") and " " not in tok.text and prev is not None \
                and (prev.kind == MARKER or prev.kind == THAT) and prev.text not in ("which", "what") \
                and not (nxt is not None and nxt.kind in (DET, PRON, THAT)):
            out.append(tok.again(WORD, tok.text))  # "the plate that's sticking out": describes (reported)
        elif tok.kind == VERB and tok.text.endswith("ing") and " " not in tok.text and prev is not None \
                and prev.kind in (NOUN, WORD) and len(out) > 1 and out[-2].kind in (DET, ADJ, SHADE, NOUN, WORD) \
                and not (nxt is not None and nxt.kind in (DET, PRON, THAT)):
            out.append(tok.again(WORD, tok.text))  # "the knife sticking out of the drawer": describes (reported)
        elif tok.kind == VERB and tok.text in _PAST_FORMS and prev is not None and prev.kind == FILLER \
                and prev.text.split()[-1] in ("is", "are", "be") and not (nxt is not None and nxt.kind == REL):
            out.append(tok.again(WORD))  # "so that it is stacked": a resulting state, not a command (reported)
        elif tok.kind in (SEQ, ORD) and tok.text in ("first", "last") and prev is not None and prev.kind in (NOUN, WORD) \
                and len(out) > 1 and out[-2].kind == PUNCT and all(t.kind == PUNCT for t in toks[k + 1:]):
            out.append(tok.again(UNREP))  # "..., handle first": how it is handed (an absolute phrase), no step
        elif tok.kind == VERB and tok.text in _PAST_FORMS and prev is not None and prev.kind in (DET, ADJ, SHADE) \
                and nxt is not None and nxt.kind in (NOUN, WORD, ADJ, SHADE):
            out.append(tok.again(WORD, tok.text))  # "the returned books", "the stacked plates": a state (reported)
        elif tok.kind == VERB and tok.text in _PAST_FORMS and (
                prev is None or prev.kind in (NOUN, WORD, ONE, PRON, ADJ, AF, REL, MARKER, DET, THAT, AND, PUNCT)
                or (nxt is not None and nxt.kind == REL)):
            out.append(tok.again(MARKER))  # "the cup placed on the plate": describes, not a command
        elif tok.kind == FILLER and tok.text in ("here", "there", "over there", "over here", "right there",
                                                 "right here") and prev is not None \
                and prev.kind in (NOUN, WORD, ONE) and (nxt is None or nxt.kind in (PUNCT, FILLER, AND, SEQ)) \
                and not (tok.text in ("here", "over here", "right here") and _giving_verb_before(out)):
            out.append(tok.again(UNREP))  # "the cup over there": a pointing the program cannot carry
            # ("bring the mug over here": to the speaker, the giving pick itself)
        elif tok.kind in (WORD, ADJ) and tok.text.endswith("ed") and prev is not None \
                and prev.kind in (DET, ADJ, SHADE) and nxt is not None and nxt.kind in (REL, PARTICLE) \
                and nxt.text in ("over", "up", "down", "out", "off") \
                and k + 2 < len(toks) and toks[k + 2].kind in (NOUN, WORD, ADJ):
            out.append(tok.again(UNREP))  # "the tipped over mug": a state the program cannot carry, no relation
        elif tok.kind in (REL, PARTICLE) and tok.text in ("over", "up", "down", "out", "off") and prev is not None \
                and prev.kind == UNREP and prev.text.endswith("ed") and nxt is not None and nxt.kind in (NOUN, WORD, ADJ):
            out.append(tok.again(UNREP))
        elif tok.kind == AF and tok.text == "left" and prev is not None and _left_as_verb(prev, nxt, out):
            out.append(tok.again(UNREP))  # "the mug I left by the printer": the past of "leave" (reported)
        elif tok.kind == FILLER and tok.text in _VOCATIVES and prev is not None and prev.kind in (DET, ADJ, SHADE):
            out.append(tok.again(UNREP))  # "the dear figurine": inside a phrase it is no vocative (reported)
        elif tok.kind == NUM and nxt is not None and nxt.text in _UNITS and (tok.text[:1].isdigit() or (
                tok.text in _NUMBER_VALUE and k + 2 < len(toks) and toks[k + 2].kind in (NOUN, WORD))):
            out.append(tok.again(UNREP))  # "the 500 ml flask", "the two kilo weight": a measure, no count
        elif tok.text in _UNITS and prev is not None and (prev.kind == UNREP or (
                prev.kind == NUM and prev.text[:1].isdigit())) and (prev.text[:1].isdigit() or prev.text in _NUMBER_VALUE):
            out.append(tok.again(UNREP))
        elif tok.kind == WORD and _MEASURE_RE.match(tok.text) and nxt is not None and nxt.kind in (NOUN, WORD, ADJ):
            out.append(tok.again(UNREP))  # "the 3/8 ratchet", "the 2x4": a size the program cannot carry
        elif tok.kind == FILLER and tok.text in ("well", "like", "fine") and prev is not None and prev.kind == DET:
            out.append(tok.again(WORD, tok.text))  # "lower the bucket into the well": a noun after a determiner
        elif tok.kind == WORD and tok.text == "ish" and prev is not None and prev.kind in (ADJ, SHADE):
            out.append(tok.again(FILLER))  # "the blue-ish cup": roughly blue
        elif tok.kind == DET and tok.text in ("both", "all") and prev is not None and prev.kind == VERB and (
                nxt is None or nxt.kind in (REL, PUNCT, PARTICLE, AND, SEQ)):
            out.append(tok.again(PRON))  # "... and then put both on the plate": the objects just named
        elif tok.kind == DET and tok.text == "her" and (nxt is None or nxt.kind in (
                REL, PUNCT, AND, SEQ, PARTICLE, ME, FILLER, AF, CUE)):
            out.append(tok.again(PRON))  # "give her to me" (the doll): an object pronoun, not a possessive
        elif tok.text == "step" and tok.kind in (WORD, NOUN) and (prev is None or prev.kind == PUNCT) \
                and nxt is not None and nxt.kind == NUM and k + 2 < len(toks) and toks[k + 2].kind == PUNCT \
                and toks[k + 2].text in (":", "."):
            out.append(tok.again(FILLER))  # a manual's "Step 1:": formatting (its number follows)
        elif tok.kind == NUM and prev is not None and prev.kind == FILLER and prev.text == "step" \
                and nxt is not None and nxt.kind == PUNCT:
            out.append(tok.again(FILLER))
        elif tok.kind == AF and tok.text == "right" and prev is None and nxt is not None and nxt.kind == PUNCT:
            out.append(tok.again(FILLER))  # "right, so, could you grab ...": a discourse marker, no side
        elif tok.kind == NUM and tok.text == "2" and prev is not None and prev.kind in (NOUN, WORD) \
                and nxt is not None and (nxt.kind in (DET, NOUN, WORD, REGION, ADJ, SHADE)
                                         or (nxt.kind == AF and isinstance(nxt.value, str))) \
                and not (len(out) > 1 and out[-2].kind in (DET, NUM)):
            out.append(Token(REL, tok.text, _tables().phrases[("to",)].value, tok.start, tok.end, tok.idx))
            # chat "jar 2 front right corner", "spoon 2 tray": "to", not a count (one comes before its noun)
        elif tok.kind == NUM and tok.text == "1" and prev is not None and (
                prev.kind in (ADJ, SHADE) or (prev.kind == DET and prev.text in ("the", "other", "another", "that",
                                                                                  "this", "same"))
                or (prev.kind in (AF, ORD) and len(out) > 1 and out[-2].kind == DET
                    and (nxt is None or nxt.kind not in (NOUN, WORD, ADJ, SHADE, NUM)))):
            out.append(tok.again(ONE))  # "the white 1", "the other 1", "the middle 1", "the third 1"
        elif tok.kind == PRON and tok.text in ("the same", "same") and nxt is not None \
                and nxt.kind in (NOUN, WORD, ADJ, SHADE):
            out.append(tok.again(DET))  # "on the same plate"
        elif tok.kind == NOUN and tok.text in ("whatever", "whichever") and nxt is not None \
                and nxt.kind in (NOUN, WORD, ADJ, SHADE, AF, ORD):
            out.append(tok.again(DET))  # "whatever fruit isn't the banana"
        elif tok.kind == SEQ and tok.text in ("at the end", "in the end") and nxt is not None and nxt.kind == OF:
            out.append(tok.again(UNREP))  # "the cup at the end of the row": which end? (reported), not "finally"
        elif tok.kind == SEQ and tok.text == "at the end" and prev is not None and prev.kind in (ONE, NOUN, WORD) \
                and (nxt is None or nxt.kind in (PUNCT, AND, FILLER)):
            out.append(tok.again(UNREP))  # "the one at the end": which end? (reported), not "finally"
        elif tok.kind == VERB and tok.text in _POSITION_NOUNS and prev is not None and prev.kind == REL \
                and prev.text in ("in", "at", "on"):
            out.append(tok.again(NOUN, tok.text))  # "the mug at position 2": a place in an order
        elif tok.kind == VERB and tok.text in ("center", "centre") and (
                (prev is not None and (prev.kind in (NOUN, WORD, DET, POSS)
                                       or (prev.kind == REL and nxt is not None and nxt.kind == OF)))
                or ((prev is None or prev.kind in (PUNCT, FILLER)) and nxt is not None and nxt.kind in (NOUN, ADJ, SHADE, ONE)
                    and not _verb_in_clause(toks, k + 1))):
            # "the table center", "from center of the table", "centre kettle, quick" (no other verb: no
            # "centre the cup")
            out.append(tok.again(AF, "center"))
        elif tok.kind == VERB and after_mod and tok.text in _PART_POSITIONS and nxt is not None \
                and nxt.kind in (NOUN, WORD):
            out.append(tok.again(WORD, tok.text))  # "the lower drawer": a position word of a part, not "lower"
        elif tok.kind == VERB and after_mod and " " not in tok.text and not _pointing_subject(out, tok, nxt) and not (
                prev is not None and prev.kind == ADJ and len(out) > 1 and out[-2].kind in (NOUN, WORD)
                and prev.value[0] in ("color", "material")) and not (  # "the cup red take": a postposed colour
                prev is not None and prev.text in ("both", "all", "each") and len(out) > 1
                and out[-2].kind in (NOUN, WORD, PUNCT) and nxt is not None and nxt.kind in (REL, PARTICLE)):
            # ("the jam and the honey both go in the crate", "..., both put in the drawer": a floating
            # quantifier, then the verb)
            out.append(tok.again(NOUN, _tables().lex.singular(tok.text)))
        elif tok.kind in (SEQ, ORD) and tok.text in _ORDINALS and (after_mod or (
                prev is not None and prev.kind == STOP and prev.text == "very" and len(out) > 1
                and out[-2].kind in (DET, POSS)) or (
                prev is not None and prev.kind == MARKER and prev.text in ("that is", "which is", "that 's")
                and (nxt is None or nxt.kind in (PUNCT, AND, REL, SEQ, FILLER)))):
            out.append(tok.again(ORD))  # "the very first cup", "the teddy that's first": a rank, not "then"
        elif tok.kind in (SEQ, ORD) and tok.text == "last" and prev is not None and (
                prev.kind == ORD or (prev.kind == REL and prev.text in ("to", "from") and len(out) > 1
                                     and out[-2].kind == ORD)):
            out.append(tok.again(ORD))  # "second to last", "second last", "second from last"
        elif tok.kind == ORD and tok.text in ("first", "next", "last") and not after_mod:
            out.append(tok.again(SEQ))
        elif tok.text in ("after", "later", "afterwards", "thereafter") and tok.kind in (WORD, STOP, FILLER) \
                and nxt is not None and nxt.kind == VERB:
            out.append(tok.again(SEQ))  # "first put ..., after put the other apple in the basket"
        elif tok.kind == PARTICLE and tok.text == "back" and after_mod and not (
                prev is not None and prev.kind == ADJ and (nxt is None or nxt.kind in (REL, PUNCT, AND, SEQ))):
            # ("put the glass back on the tray": the material word is the noun, "back" the particle)
            out.append(tok.again(AF, "backmost"))
        elif tok.kind == VERB and (tok.text in ("go", "goes", "going", "fit", "fits", "belong", "belongs")
                                   or tok.text in _MOTION_FORMS) and not (
                nxt is not None and nxt.kind in (REL, PARTICLE)):
            out.append(tok.again(FILLER))  # "go and pick": not "the apple goes in the bowl"
        else:
            out.append(tok)
    return out


#: Kinds that may stand before the noun words of a phrase (its determiner or modifiers).
_PHRASE_OPENERS = (DET, POSS, NUM, ORD, THAT, ADJ, SHADE, AF, ME)
#: Kinds that can follow a compound's last word without making it a verb with an object.
_AFTER_HEAD = (PUNCT, AND, SEQ, MARKER, WITH, FILLER, STOP, PARTICLE)


#: Verbs said after their object in verb-final speech ("the green apple take, then ..."): never
#: a name's last word without a verb before them.
_VERB_FINAL = ("take", "takes", "put", "puts", "pick", "grab", "place", "give", "bring", "get", "fetch", "hand",
               "move", "lift", "pass", "go", "goes")


def _compound_heads(toks: list[Token]) -> list[Token]:
    """A verb word said as the last word of a noun's name is a noun: "the glue stick", "both
    glue sticks", "the spoon rest", "the guitar pick", "the chess set". It is one when it
    follows the noun words of a phrase (after a determiner or modifier) and takes no object
    itself: the clause ends or goes on with a describing word ("the glue stick that's ...",
    "the glue stick with the cap off"), or a relation follows while the clause already has
    its verb ("put the spoon rest on the counter"); said bare at the start, before a superlative
    ("dish rack nearest you") or as the whole instruction ("soap dish"), too. "pick up the
    cup drop it in the bowl" keeps its second verb (it has an object)."""
    lex = _tables().lex
    out = list(toks)
    clause_verb = gapped = seen_verb = False
    for k, tok in enumerate(out):
        prev = out[k - 1] if k else None
        nxt = out[k + 1] if k + 1 < len(out) else None
        if tok.kind in (PUNCT, SEQ, AND):
            clause_verb = False  # ("the mug goes on the plate and the spoon goes next to it")
            # "... and the ice pack to its left": a list after a verb, whose member takes no verb
            gapped = seen_verb and tok.kind == AND and nxt is not None and nxt.kind == DET
        if tok.kind != VERB:
            continue
        j = k - 1
        while j >= 0 and out[j].kind in (NOUN, WORD):
            j -= 1
        bare = j < 0 and not clause_verb and tok.text not in _VERB_FINAL and (
            nxt is None or (nxt.kind == REL and isinstance(nxt.value, V.RelSpec)
                            and nxt.value.relation in ("closest_to", "farthest_from"))
            or (nxt.kind == AF and nxt.text.split()[0] in ("closest", "nearest", "farthest", "furthest")))
        compound = " " not in tok.text and not tok.text.endswith("ing") and tok.text not in _PAST_FORMS \
            and tok.text not in ("go", "goes", "belong", "belongs", "fit", "fits") \
            and prev is not None and prev.kind in (NOUN, WORD) and (bare or (j >= 0 and out[j].kind in _PHRASE_OPENERS)) \
            and (bare or nxt is None or nxt.kind in _AFTER_HEAD or (nxt.kind in (REL, ITS) and (clause_verb or gapped))) \
            and not (nxt is not None and nxt.kind == STOP and nxt.text in ("not", "no", "never"))
        if compound and (clause_verb or gapped or bare or ((nxt is None or nxt.kind == PUNCT)
                                                          and tok.text not in _VERB_FINAL)):
            out[k] = tok.again(NOUN, lex.singular(tok.text))  # "the glue stick", "both glue sticks"
            continue
        clause_verb = seen_verb = True
        gapped = False
    return out


#: Verbs that hand an object to someone ("give him the spoon", "show her the cup").
_HANDING = _GIVING + ("show", "shows", "toss", "tosses", "throw", "throws", "get", "gets", "grab", "grabs", "find",
                      "finds", "pour", "pours", "slide", "slides", "chuck", "chucks", "pick")
#: Token kinds a noun phrase can open with (a recipient pronoun stands before one).
_NP_OPENERS = (DET, ADJ, SHADE, NOUN, WORD, NUM, ORD, THAT, ONE)


def _clause_end(toks: list[Token], k: int) -> bool:
    """Is ``toks[k]`` past the end of its clause (end, punctuation, "then", "and" + verb)?"""
    while k < len(toks) and toks[k].kind == FILLER:
        k += 1
    if k >= len(toks) or toks[k].kind in (PUNCT, SEQ):
        return True
    return toks[k].kind == AND and k + 1 < len(toks) and toks[k + 1].kind in (VERB, SEQ)


#: Possessive determiners of the speaker or the robot: before a noun ("my mug", "your cup") an owner,
#: which no scene states (a function word like "his" / "her"); before a side a viewpoint ("your left cup").
_OWNERS = ("my", "your", "our")
#: Auxiliaries of the future said before the action ("we're going to take ...", "I'm about to").
_FUTURE = ("going", "about", "fixing", "fixin")


def _future_frames(toks: list[Token]) -> list[Token]:
    """"now we're going to take the onion", "I'm about to grab ...": the future of the action
    is the action asked for; "going to" / "about to" right before a verb is a filler (never a
    place verb "go" with the destination "to")."""
    out = list(toks)
    for k in range(len(out) - 2):
        a, b, c = out[k], out[k + 1], out[k + 2]
        if a.text in _FUTURE and b.text == "to" and b.kind == REL and c.kind == VERB:
            out[k], out[k + 1] = a.again(FILLER), b.again(FILLER)
    return out


def _recipients(toks: list[Token]) -> list[Token]:
    """A person an object is handed to or meant for is no object of the action: a third-person
    pronoun between a handing verb and the object ("give him the blue towel", "pass them
    the plates") is the recipient, like "me" in "hand me"; "for" + a person at the end of a
    clause ("... for the baby", "... for her", "... for my son") and "to" + a person pronoun
    after the object of a handing verb ("give the rattle to him") are fillers, like "for me" /
    "to me". A noun that is no person ("for the bread") stays a word (reported)."""
    out = list(toks)
    verb: Token | None = None
    for k, tok in enumerate(out):
        if tok.kind == VERB:
            verb = tok  # (a gapped clause keeps it: "..., then the plate for grandma")
        prev = out[k - 1] if k else None
        nxt = out[k + 1] if k + 1 < len(out) else None
        if tok.kind == ME and prev is not None and prev.kind == VERB and prev.value == "place" and prev.text in _HANDING:
            out[k - 1] = prev.again(VERB, "pick")  # "toss me that rag": handing over is the pick itself
            verb = out[k - 1]
            continue
        if tok.text in V.PERSON_PRONOUNS and tok.kind in (PRON, DET) and prev is not None and prev.kind == VERB \
                and prev.text in _HANDING and nxt is not None and nxt.kind in _NP_OPENERS:
            out[k] = tok.again(ME)  # "give him the spoon": the one it is handed to
            continue
        if tok.kind == DET and tok.text in _OWNERS and nxt is not None and nxt.kind in (NOUN, WORD, ADJ, SHADE) \
                and not any(t.kind in (AF, REGION, CUE) for t in out[k + 1:k + 4]) \
                and not (prev is not None and prev.kind in (NOUN, WORD, ONE)):  # ("the mug my son gave me")
            out[k] = tok.again(DET, "owner")  # "set my mug down": whose it is names no object the scene knows
            continue
        if tok.kind == MARKER and tok.text in ("is", "are") and nxt is not None and nxt.text in _POSSESSIVE_PRONOUNS \
                and prev is not None and prev.kind in (NOUN, WORD, ONE, AF) and _clause_end(out, k + 2) \
                and any(t.kind == VERB for t in out[k + 2:]):
            # "the red scarf is mine, pass it over": a remark on the phrase before the
            # command ("the mug that is mine", a restriction, stays reported)
            out[k], out[k + 1] = tok.again(FILLER), nxt.again(FILLER)
            continue
        if tok.kind in (STOP, REL) and tok.text in ("for", "to") and verb is not None and k > 0:
            j = k + 1
            if tok.text == "for":
                while j < len(out) and out[j].kind in (DET, POSS) and out[j].text not in ("all", "both", "each"):
                    j += 1
            if j < len(out) and (out[j].text in V.PERSON_PRONOUNS or (
                    tok.text == "for" and out[j].text in V.PERSON_NOUNS)) and _clause_end(out, j + 1) \
                    and (tok.text == "for" or verb.text in _HANDING) and prev is not None \
                    and prev.kind in (NOUN, WORD, ONE, PRON, ADJ, AF, ME):
                for i in range(k, j + 1):
                    out[i] = out[i].again(FILLER)  # "... for the baby", "give it to him"
                continue
        if tok.kind == REL and tok.text == "to" and verb is not None and verb.text in _HANDING and k > 0 \
                and prev is not None and prev.kind in (NOUN, WORD, ONE, PRON, ADJ, AF):
            j = k + 1
            while j < len(out) and out[j].kind in (DET, POSS, ADJ, SHADE) and out[j].text not in ("all", "both"):
                j += 1
            if j < len(out) and out[j].text in V.PERSON_NOUNS:
                # "pass the glue to the girl at the end of the table", "slide the coaster to the guest
                # on the left": a person handed to, with what tells them apart, is no destination
                e = j + 1
                while not _clause_end(out, e):
                    e += 1
                for i in range(k, e):
                    out[i] = out[i].again(FILLER)
                vi = out.index(verb)
                if verb.value == "place":
                    out[vi] = verb.again(VERB, "pick")  # handing over is the pick itself
                continue
        if tok.kind == VERB and tok.text in _HANDING and nxt is not None and nxt.kind in (DET, POSS) \
                and k + 3 < len(out) and out[k + 2].text in V.PERSON_NOUNS and out[k + 3].kind in _NP_OPENERS:
            out[k + 1], out[k + 2] = out[k + 1].again(FILLER), out[k + 2].again(FILLER)  # "hand the kid the crayons"
    return out


def _phrase_at(toks: list[Token], k: int, table: frozenset[tuple[str, ...]]) -> int:
    """How many tokens from ``toks[k]`` spell one phrase of ``table`` exactly (token edges
    kept: "no way" is two tokens); 0 when none does. The longest phrase wins."""
    words: tuple[str, ...] = ()
    best = 0
    for j in range(k, min(len(toks), k + 5)):
        if toks[j].kind == PUNCT:
            break
        words += tuple(toks[j].text.split())
        if words in table:
            best = j - k + 1
    return best


def _edge_tables() -> tuple[frozenset[tuple[str, ...]], frozenset[tuple[str, ...]]]:
    return (frozenset(tuple(p.split()) for p in V.EDGE_INTERJECTIONS),
            frozenset(tuple(p.split()) for p in V.PROCEDURE_WORDS + V.CLAUSE_FORMULAS))


#: Kinds after which a word at the end of the instruction still belongs to the phrase ("the
#: chat", "the red good"): a trailing interjection follows a complete phrase only.
_OPEN_KINDS = (DET, ADJ, SHADE, NUM, ORD, POSS, OF, WITH, REL, AND, STOP, MARKER, THAT, SEQ)


def _call_sign(toks: list[Token], a: int) -> int:
    """The end of a radio call sign clause starting at ``toks[a]`` ("arm one", "base to arm
    two", "this is control", "robot"), i.e. the position of the comma closing it; -1 when the
    clause is something else. Only station words (:data:`V.CALL_SIGN_STATIONS`) with a number
    or phonetic code, joined by "to" or opened by "this is", make one."""
    j, stations = a, 0
    if j + 1 < len(toks) and toks[j].text == "this" and toks[j + 1].text == "is":
        j += 2
    while j < len(toks) and toks[j].kind != PUNCT:
        t = toks[j]
        if t.text in V.CALL_SIGN_STATIONS or t.text in ("the robot",):
            stations += 1
        elif t.text in V.CALL_SIGN_CODES or t.kind == NUM or t.kind == ONE or t.text.isdigit():
            if stations == 0:
                return -1
        elif t.text == "to" and stations and j + 1 < len(toks) and toks[j + 1].text in V.CALL_SIGN_STATIONS:
            pass  # "base to arm": sender to addressee
        elif t.kind == FILLER and t.text in ("hey", "ok", "okay", "hi", "hello", "yo"):
            pass
        else:
            return -1
        j += 1
    if stations == 0 or j >= len(toks) or toks[j].text != ",":
        return -1
    return j


def _addressed(toks: list[Token], a: int) -> bool:
    """Is the first clause (from ``toks[a]`` to a comma, colon or "!") a name the message is
    addressed to ("Props, move the lamp ...", "Lads, grab ...", "Coach here: take ...")? One or
    two bare words, no lexicon noun (that would be the object: "Tray, put the cup on it"), and
    a command follows whose first clause names its own object (no pronoun that could point
    back at the name, no bare "one")."""
    e = a
    while e < len(toks) and toks[e].kind != PUNCT:
        e += 1
    words = [t for t in toks[a:e] if not (t.kind in (FILLER, UNREP) and t.text == "here")]
    if not words or len(words) > 2 or e >= len(toks) or toks[e].text not in (",", ":", "!") \
            or words[0].kind != WORD or not all(t.kind in (WORD, NUM, ONE) for t in words):
        return False  # ("Register two, grab ..."; a lexicon noun is the object: "Tray, put the cup on it")
    rest = toks[e + 1:]
    v = next((i for i, t in enumerate(rest) if t.kind == VERB), None)
    if v is None:  # "Chef, the small whisk, quick!": a phrase called for after the name
        first = next((t for t in rest if t.kind not in (FILLER, PUNCT)), None)
        head = next((t for t in rest if t.kind in (NOUN, WORD, ONE, PUNCT)), None)
        return first is not None and first.kind == DET and first.text in ("the", "a", "an", "that", "this") \
            and head is not None and head.kind in (NOUN, WORD)  # ("Retractor, the one with ...": an apposition)
    head = next((t for t in rest[v + 1:] if t.kind not in (FILLER, PARTICLE, ME, DET, ADJ, SHADE, NUM, ORD, AF)),
                None)  # the command's own object: "move the lamp", not "put it" / "take the red one"
    return head is not None and head.kind in (NOUN, WORD)


def _edges(toks: list[Token]) -> list[Token]:
    """Content-free words at the edges of a message, read as fillers:

    - a radio call sign before the first comma ("Arm one, pick ...", "Base to arm two, place
      ...", "Rover, this is control, take ..."), when a command with a verb follows and no
      pronoun in it could point back at the station as an object ("Tray two, put it ..." is no
      call sign: there the first clause names the object);
    - a run of interjections (:data:`V.EDGE_INTERJECTIONS`) at the start of the instruction
      or of a clause after punctuation, or at its end after a complete phrase ("omg grab the
      crown", "... the wooden one lol", "... the second lamp from the left chat");
    - radio procedure words (:data:`V.PROCEDURE_WORDS`) that fill a clause between
      punctuation and the end or more punctuation ("..., over", "..., how copy", "..., out").

    Inside a phrase the same words stay words ("the chat log", "hand it over")."""
    inter, proc = _edge_tables()
    out = list(toks)
    n = len(out)

    def filler(a: int, b: int) -> None:
        for j in range(a, b):
            if out[j].kind != PUNCT:
                out[j] = out[j].again(FILLER)
    # call signs
    k = 0
    while k < n and out[k].kind == PUNCT:
        k += 1
    while True:
        e = _call_sign(out, k)
        if e < 0:
            break
        rest = out[e + 1:]
        if not any(t.kind == VERB for t in rest) or any(t.kind == PRON and t.text not in V.HELD_PHRASES
                                                         for t in rest):
            break
        filler(k, e)
        k = e + 1
        if not (k + 1 < n and out[k].text == "this" and out[k + 1].text == "is"):
            break  # "Arm one, this is base, ...": the sender after the addressee
    # a wake word or a name the message is addressed to ("Alexa, grab ...", "siri please pass ...",
    # "Props, move the lamp ...", "Coach here: take ..."), before a command that names its own object
    j = k
    while j < n and (out[j].kind == FILLER or (out[j].kind == PUNCT and j > k)):
        j += 1  # ("Right, lads, grab ...")
    if j < n and out[j].text in V.WAKE_WORDS and j + 1 < n and out[j + 1].kind in (PUNCT, VERB, FILLER):
        filler(j, j + 1)
    elif _addressed(out, j):
        filler(j, next(i for i in range(j, n) if out[i].kind == PUNCT))
    # interjection and procedure runs at clause edges
    k = 0
    while k < n:
        at_edge = out[k - 1].kind == PUNCT if k else True
        if out[k].kind == PUNCT or not (at_edge or all(t.kind in (FILLER, PUNCT) for t in out[:k])):
            k += 1
            continue
        # a run of edge words from k
        j, spans_, procedure = k, [], False
        while j < n and out[j].kind != PUNCT:
            m = _phrase_at(out, j, inter)
            mp = _phrase_at(out, j, proc)
            if mp > m:
                spans_.append((j, j + mp))
                procedure = True
                j += mp
            elif m:
                spans_.append((j, j + m))
                j += m
            elif out[j].kind == FILLER:
                j += 1
            else:
                break
        closed = j >= n or out[j].kind == PUNCT
        if spans_ and (closed or not procedure) and (closed or out[j].kind not in (NOUN, WORD, ONE, OF, POSS)):
            for a, b in spans_:
                filler(a, b)  # a leading run ("lol grab ...") or a clause of them ("..., over")
        k = max(j, k + 1)
    # a trailing run after a complete phrase ("... the wooden one lol", "... no way")
    end = n
    while end > 0 and out[end - 1].kind == PUNCT:
        end -= 1
    j, found = end, []
    while j > 0:
        hit = 0
        for m in range(1, 5):
            if j - m >= 0 and _phrase_at(out, j - m, inter) == m:
                hit = m
        if hit:
            found.append((j - hit, j))
            j -= hit
        elif out[j - 1].kind == FILLER and found:
            j -= 1
        else:
            break
    if found and j > 0 and out[j - 1].kind not in _OPEN_KINDS:
        for a, b in found:
            filler(a, b)
    return out


#: A viewer named without a view noun after a first viewpoint ("from your view and mine",
#: "from my side as well as yours", "... and the robot's too"): its words -> the frame cue.
_VIEWER_WORDS: dict[tuple[str, ...], str] = {
    ("mine",): "user", ("ours",): "user", ("me",): "user", ("yours",): "robot", ("you",): "robot",
    ("the", "robot", "'s"): "robot", ("robot", "'s"): "robot", ("the", "robot"): "robot", ("robot",): "robot",
    ("the", "camera", "'s"): "camera", ("camera", "'s"): "camera", ("the", "camera"): "camera",
    ("camera",): "camera"}
#: A named viewer's bare "side", said as an aside ("the third glass from the right, robot's side").
_SIDE_OWNERS: dict[tuple[str, ...], str] = {
    ("the", "robot", "'s"): "robot", ("robot", "'s"): "robot", ("the", "camera", "'s"): "camera",
    ("camera", "'s"): "camera", ("the", "user", "'s"): "user", ("user", "'s"): "user",
    ("the", "human", "'s"): "user", ("human", "'s"): "user"}
#: Words joining a second viewer to a first ("and", "as well as", "or").
_CUE_JOINERS = ("and", "as well as", "and also", "or", "plus", "but also")
#: Verbs of looking that, before "from", open a viewpoint ("viewed from the front"); when no cue
#: pattern names its viewer the phrase is reported whole.
_VIEW_VERBS = ("viewed", "viewing", "seen", "looking", "looked", "watching", "watched", "observed")
#: Words that may close a joined viewer ("... and yours too").
_CUE_CLOSERS = ("too", "also", "as well", "both")


def _words_at(toks: list[Token], k: int, table: dict[tuple[str, ...], str]) -> tuple[int, str | None]:
    """The longest key of ``table`` spelled by the token texts from ``toks[k]``: (length, cue)."""
    for n in (3, 2, 1):
        if k + n <= len(toks):
            key = tuple(w for t in toks[k:k + n] for w in t.text.split())  # "the robot" is one token
            if key in table:
                return n, table[key]
    return 0, None


def _states_frame(t: Token) -> bool:
    """A frame cue token, or a relation / anchor-free phrase that states its own viewer ("my left")."""
    return t.kind == CUE or (t.kind in (REL, AF) and isinstance(t.value, V.RelSpec) and t.value.frame is not None)


def _viewpoints(toks: list[Token]) -> list[Token]:
    """Viewpoints the phrase tables cannot see alone: a named viewer's bare "side" between
    clause boundaries ("..., robot's side") is a frame cue; a viewer joined to a stated
    viewpoint ("from your view and, um, mine", "from my side as well as yours") is a second
    cue (they conflict when they differ), its joining word a filler."""
    out: list[Token] = []
    k = 0
    while k < len(toks):
        tok = toks[k]
        n, cue = _words_at(toks, k, _SIDE_OWNERS)
        if cue is not None and k + n < len(toks) and toks[k + n].text == "side" \
                and (not out or out[-1].kind == PUNCT) \
                and (k + n + 1 >= len(toks) or toks[k + n + 1].kind == PUNCT):
            last = toks[k + n]
            out.append(Token(CUE, " ".join(t.text for t in toks[k:k + n + 1]), cue, tok.start, last.end))
            k += n + 1
            continue
        prev = next((t for t in reversed(out) if t.kind not in (FILLER, PUNCT)), None)
        if tok.text in _VIEW_VERBS and k + 1 < len(toks) and toks[k + 1].kind == REL \
                and isinstance(toks[k + 1].value, V.RelSpec) and toks[k + 1].value.source:
            e = k + 1  # "viewed from the front, ...": a viewpoint no frame names (reported whole)
            while e < len(toks) and toks[e].kind not in (PUNCT, VERB, CUE):
                e += 1
            out.append(Token(UNREP, " ".join(t.text for t in toks[k:e]), None, tok.start, toks[e - 1].end))
            k = e
            continue
        if tok.kind == STOP and tok.text == "not" and prev is not None and _states_frame(prev):
            n, cue = _words_at(toks, k + 1, _VIEWER_WORDS)
            if cue is not None and (k + 1 + n >= len(toks) or toks[k + 1 + n].kind == PUNCT):
                # "from the robot's perspective, not mine": the viewpoint chosen, said again by contrast
                out.extend(t.again(FILLER) for t in toks[k:k + 1 + n])
                k += 1 + n
                continue
        if tok.text in _CUE_JOINERS and tok.kind in (AND, SEQ, STOP) and prev is not None and _states_frame(prev):
            j = k + 1
            while j < len(toks) and toks[j].kind in (FILLER, PUNCT) and toks[j].text not in _CUE_CLOSERS \
                    and _words_at(toks, j, _VIEWER_WORDS)[1] is None:
                j += 1  # "and, um, mine"; "the robot" is a filler token too
            n, cue = _words_at(toks, j, _VIEWER_WORDS)
            e = j + n
            while cue is not None and e < len(toks) and toks[e].kind == FILLER and toks[e].text in _CUE_CLOSERS:
                e += 1
            if cue is not None and (e >= len(toks) or toks[e].kind == PUNCT):
                out.append(tok.again(FILLER))
                out.extend(toks[k + 1:j])
                out.append(Token(CUE, " ".join(t.text for t in toks[j:j + n]), cue, toks[j].start,
                                 toks[j + n - 1].end))
                out.extend(t.again(FILLER) for t in toks[j + n:e])
                k = e
                continue
        out.append(tok)
        k += 1
    return out


# ----------------------------------------------------------------------------------------
# Chunking
# ----------------------------------------------------------------------------------------

@dataclass
class _NP:
    head: str | None = None
    attrs: dict[str, str] = field(default_factory=dict)
    af: list[str] = field(default_factory=list)
    sup: str | None = None
    pron: bool = False
    one: bool = False
    generic: bool = False
    plural: bool = False
    #: token positions this phrase represents once it is in the program (head words,
    #: attribute words, ordinals...); ``af_idx``: those of its anchor-free words
    idx: list[int] = field(default_factory=list)
    af_idx: list[int] = field(default_factory=list)
    #: ordinal: ``rank`` k ("the second cup"), ``from_end`` for "last" / "second to last"
    rank: int | None = None
    from_end: bool = False
    rank_idx: list[int] = field(default_factory=list)
    #: plural referent: int >= 2 or "all"
    count: int | str | None = None
    other: bool = False
    part: str | None = None
    #: position words before "one" ("the bottom one"): a part's name when "one" borrows a part noun
    one_part: str | None = None
    one_part_idx: list[int] = field(default_factory=list)
    part_of: "_NP | None" = None
    region: str | None = None
    #: descriptions the referent must not fit ("not the red one")
    exclude: list["_NP"] = field(default_factory=list)
    #: "held" ("the grasped object") / "destination" ("to its right")
    ref: str | None = None
    pron_text: str | None = None
    #: a determiner was said ("the cup"): a bare unknown word ("blah") is no phrase on its own
    det: bool = False
    #: an article or demonstrative was said ("the", "a", "that"), not only a quantifier ("all
    #: forks", "both mugs"): telegraphic style has none
    article: bool = False
    #: one member of a plural ("one of the cups", "the bigger of the two bowls")
    single: bool = False
    #: anchor-free phrases said after the noun ("the cup on the right"): on a place with no
    #: other destination they name the table region
    phrase_af: list[str] = field(default_factory=list)
    #: a table region named by a region noun alone ("the left side", no table said)
    bare_region: bool = False
    #: position of a possessive "its" / "their" ("on its other side")
    its: int | None = None
    #: position of "same" / "the same" before the noun ("into the same box"): the previous
    #: destination when it names that noun
    same: int | None = None

    @property
    def empty(self) -> bool:
        return self.head is None and not self.pron and not self.one and not self.attrs and not self.af \
            and self.ref is None and self.rank is None and not self.exclude

    def all_idx(self) -> list[int]:
        """Every token position the phrase stands for (with its parent / exclusions)."""
        out = list(self.idx)  # an ordinal (rank_idx) is marked only where a rank carries it
        if self.part_of is not None:
            out += self.part_of.all_idx()
        for e in self.exclude:
            out += e.all_idx()
        return out


@dataclass
class _Link:
    relation: str
    nps: list[_NP]
    attach: str  # "target" | "prev" | "conj"
    spec: V.RelSpec
    #: The work surface named by an anchor-free phrase ("the left side of the table"):
    #: dropped from a pick, the destination of a place that has no other one.
    surface: bool = False
    #: Preceded by a relative marker ("the cup that is on the tray"): describes, never a
    #: destination of "I want the cup on the tray".
    marked: bool = False
    #: token positions of the relation words (and a negation)
    idx: list[int] = field(default_factory=list)
    negated: bool = False
    rank: int = 1


@dataclass
class _Clause:
    toks: list[Token]
    boundary: str = "start"
    verb: Token | None = None
    target: _NP | None = None
    links: list[_Link] = field(default_factory=list)
    af: list[str] = field(default_factory=list)
    cues: list[str] = field(default_factory=list)
    gapped_verb: Token | None = None
    starts_with_rel: bool = False
    #: token positions represented whenever the clause yields a primitive (verb, frame
    #: cues, clause-level anchor-free words)
    idx: list[int] = field(default_factory=list)
    #: a verbless clause opened by a negation ("..., not the red one")
    negated: bool = False
    #: opened by "no" before a phrase ("..., no the blue one"): a self-correction
    correction: bool = False
    #: a pronoun subject before the verb ("the cup, it must go to the tray")
    subject_pron: bool = False
    #: a further description in a verbless instruction ("uh the second one. the cup")
    fragment: bool = False
    #: opened by an unknown word before a determiner ("blorp the banana")
    unknown_verb: bool = False
    #: "the orange too" / "as well" / "also": an ellipsis of the previous action
    too: bool = False
    #: position of a deictic "there" / "here" ("put the kettle there")
    there: int | None = None
    #: first token of the destination when the clause gave pick + place (spans before it
    #: belong to the pick)
    split_at: int | None = None
    #: the target was said before the verb ("the mug by the kettle has to go on the tray"):
    #: the first ``pre_links`` links describe it (never its destination)
    subject: bool = False
    pre_links: int = 0
    #: relation words said without an object at the clause end ("... and the pencil also inside")
    stranded: list[Token] = field(default_factory=list)
    #: opened by a verb of avoidance ("avoid touching the kettle"): a constraint on the
    #: next action, reported on it
    avoid: bool = False
    #: a verbless absolute phrase on how the object ends up ("..., mesh side up", "..., label
    #: facing outward"): no object of its own; its words are reported on the primitive before
    absolute: bool = False

    @property
    def text(self) -> str:
        return " ".join(t.text for t in self.toks if t.kind != PUNCT)


_NP_START = (DET, ADJ, NOUN, WORD, ONE, THAT, NUM, ORD, SHADE, PRON, REGION)
#: A relation to the speaker ("closest to me") is an anchor-free constraint in the user frame.
#: The addressee said as a relation's object ("the nearest cup to you"): the robot's viewpoint.
_ADDRESSEE = ("you", "the robot", "robot", "yourself")
_SELF_RELATIONS = {"closest_to": "frontmost", "near": "frontmost", "next_to": "frontmost",
                   "in_front_of": "frontmost", "farthest_from": "backmost",
                   # "the glass on the left of me" is the one on my left
                   "left_of": "leftmost", "right_of": "rightmost"}
_ORDINAL_RANK = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
                 "eighth": 8, "ninth": 9, "tenth": 10, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4, "5th": 5,
                 "6th": 6, "7th": 7, "8th": 8, "9th": 9, "10th": 10}
_NUMBER_VALUE = {"two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
                 "ten": 10, "couple": 2}
#: Size superlatives and comparatives ("the bigger of the two" = the biggest of them).
_SIZE_SUPERLATIVE = {"biggest": "largest", "largest": "largest", "smallest": "smallest", "tiniest": "smallest",
                     "littlest": "smallest", "tallest": "tallest", "shortest": "shortest", "highest": "tallest",
                     "lowest": "shortest"}
_SIZE_COMPARATIVE = {"bigger": "larger_than", "larger": "larger_than", "smaller": "smaller_than",
                     "tinier": "smaller_than", "littler": "smaller_than", "taller": "taller_than",
                     "shorter": "shorter_than", "higher": "taller_than", "lower": "shorter_than"}
_COMPARATIVE_SUPERLATIVE = {"larger_than": "largest", "smaller_than": "smallest", "taller_than": "tallest",
                            "shorter_than": "shortest"}
#: Comparatives of "near" ("the bowl closer to the plate", "more near to"): describing a referent they
#: pick the one of the candidates that is closer (``closest_to``); as a destination they say "near".
_NEARER = ("closer to", "nearer to", "closer", "nearer")
#: Owners said as a phrase ("not mine", "the one that's yours"): no category.
_POSSESSIVE_PRONOUNS = ("mine", "yours", "ours", "his", "hers", "theirs")
#: Words that name the set a superlative ranks when no "of" is said ("the smallest among the red ones").
_SET_WORDS = ("among", "amongst")
#: Nouns of a place in an order ("the cup in second position", "the mug at position 3").
_POSITION_NOUNS = ("position", "place", "spot")
#: Position words that name an object part ("the top drawer", "the back compartment").
_PART_POSITIONS = ("top", "bottom", "upper", "lower", "middle", "center", "centre", "front", "back", "rear",
                   "left", "right", "inner", "outer", "first", "second", "third", "near", "far", "fourth", "fifth",
                   "1st", "2nd", "3rd", "4th", "5th", "topmost", "uppermost", "highest", "lowest", "bottommost",
                   "lowermost")
#: Part nouns that are a piece of something else even when named by a word that is no position
#: ("the Monday compartment", "the spice drawer", "the morning slot"): the part, as said.
_NAMED_PARTS = ("compartment", "drawer", "burner", "slot", "tier", "cubby", "section")
#: Wholes whose pieces a position word names ("the top tray of the dresser"), besides the
#: lexicon's containers and supports.
_HAS_PARTS = ("cabinet", "cupboard", "dresser", "bookcase", "bookshelf", "shelving", "shelf", "stove", "oven",
              "fridge", "refrigerator", "freezer", "microwave", "dishwasher", "desk", "caddy", "organizer",
              "organiser", "toolbox", "chest", "wardrobe", "sideboard", "hutch", "rack", "cart", "trolley",
              "locker", "cabinetry", "workbench", "bench", "stand")
#: Table regions by their words; "corner" alone is ambiguous (reported).
_REGION_WORDS = {"center": "center", "centre": "center", "middle": "center", "left": "left", "right": "right",
                 "front": "front", "back": "back", "rear": "back", "leftmost": "left", "rightmost": "right",
                 "frontmost": "front", "backmost": "back", "far": "back"}  # "far" as in "on the far side of"
_REGION_NOUNS = ("side", "edge", "end", "half", "part", "area", "corner", "section", "portion", "region", "quadrant", "zone")
#: Part nouns that are also vessels of contents ("the bin of screws" = a screw bin): a part only with a
#: position word or a parent that has parts ("the top bin", "the bin of the rack").
_VESSEL_PARTS = ("bin",)
#: Work surfaces named by a trade that are also objects' names ("the bar", "the island"): a table
#: only inside a region phrase ("along the far edge of the bar", "in the middle of the island").
_BAR_SURFACES = ("bar", "island", "kitchen island", "bar top", "bartop", "bar counter")
#: Relations that only describe an object, never say where to put it (comparisons, extremes).
_NO_DESTINATION = ("larger_than", "smaller_than", "taller_than", "shorter_than", "closest_to", "farthest_from")
#: Comparatives of distance said before a noun ("the closer jar", "the farther one"): the superlative.
_DISTANCE_COMPARATIVES = {"closer": "closest_to", "nearer": "closest_to", "farther": "farthest_from",
                          "further": "farthest_from"}
#: Parts that hold things inside them: "from the front pocket", "to the top drawer" read as ``in``.
_HOLDING_PARTS = ("drawer", "compartment", "pocket", "pouch", "slot", "bin", "cubby")
#: Parts of an object's own surface: "with the chip on the rim" stays inside the with-phrase.
_OBJECT_SURFACES = ("rim", "lip", "edge", "handle", "lid", "top", "bottom", "base", "side", "sides", "front",
                    "back", "inside", "outside", "spout", "neck", "cap", "label", "surface", "corner")
_REGION_AF = {"left": "leftmost", "right": "rightmost", "front": "frontmost", "back": "backmost"}
_OPPOSITE_END = {"leftmost": "rightmost", "rightmost": "leftmost", "frontmost": "backmost", "backmost": "frontmost"}
_NEGATIONS = ("not", "no", "never", "except", "excluding", "besides", "nor", "neither")


_ADJ_SUFFIXES = ("ful", "less", "ous")
_PARTICIPLES = ("eaten", "broken", "fallen", "bitten", "stolen", "hidden", "torn", "worn")
#: Participles of pose and orientation ("the cup facing me", "handle pointing left"): after a
#: noun they open a description, never continue the name.
_POSE_PARTICIPLES = ("facing", "pointing", "showing", "looking", "sticking", "hanging", "leaning", "tipping",
                     "tilting", "turning", "poking", "lying", "standing", "sitting", "resting", "propped")
#: Orientation words that end an absolute phrase ("..., mesh side up", "..., label facing outward").
_ORIENTATION_WORDS = ("up", "down", "upward", "upwards", "downward", "downwards", "outward", "outwards", "inward",
                      "inwards", "forward", "forwards", "backward", "backwards", "sideways", "upright", "out",
                      "away", "outside", "inside", "in", "front", "first", "toward", "towards",
                      "upside down", "right side up", "the right way up", "on its side", "vertically",
                      "horizontally", "diagonally", "tilted", "rotated", "at an angle")
#: Prepositions said without an object at the end of a clause ("hand it over", "bring the cup
#: over", "take it out"): particles of the verb, which carry nothing the program needs.
_STRANDED = ("over", "up", "down", "out", "along", "around", "across")
#: Verbs whose "above / over Y" says where to hold the object, not which one it is.
_HOLDING_VERBS = ("hold", "holds", "holding", "raise", "raises", "raising", "lift", "lifts", "lifting", "keep",
                  "keeps", "keeping", "dangle", "hover")
#: Verbs of avoidance opening a clause ("avoid touching the kettle"): a constraint on how
#: to act that no primitive carries.
_AVOID_VERBS = ("refrain", "avoid", "abstain")
#: States an action leaves its object in that no pick / place makes ("yank the cupboard open",
#: "slide the door shut"): the clause is an unsupported action.
_RESULT_STATES = ("open", "opened", "closed", "shut", "ajar")
#: Subject pronouns that open a reduced relative clause after a noun ("the mug she left on the
#: tray"): its verb is not one the parser knows, so the clause is reported whole.
_CLAUSE_SUBJECTS = ("she", "he")


def _participle_after_head(tok: Token, nxt: Token | None) -> bool:
    """Is the unknown word ``tok``, said right after a noun, a participle that describes the
    noun rather than a further word of its name? A pose participle always is ("the label
    facing outward"); another -ing word when an orientation, pronoun or determiner follows
    ("the end sticking out"), an -ed word always ("the jug knocked on its side"; "alphabet
    soup", "salad dressing" keep their words)."""
    w = tok.text
    if w in _POSE_PARTICIPLES or w in _RESULT_STATES:
        return True
    if len(w) >= 5 and w.endswith("ing"):
        return nxt is not None and (nxt.kind in (PARTICLE, ME, DET, PRON, THAT, ITS, UNREP)
                                    or nxt.text in _ORIENTATION_WORDS)
    return len(w) >= 5 and w.endswith("ed") and not w.endswith("eed")


def _absolute_tail(toks: list[Token]) -> bool:
    """Do the words after a bare noun say how it is turned ("side up", "facing outward",
    "pointing at the wall")? A pose participle first, or orientation words only."""
    tail = [t for t in toks if t.kind not in (PUNCT, FILLER)]
    if not tail:
        return False
    return tail[0].text in _POSE_PARTICIPLES or all(t.text in _ORIENTATION_WORDS for t in tail) or (
        tail[0].text in _ORIENTATION_WORDS and len(tail) > 1 and all(
            t.text in _ORIENTATION_WORDS or t.kind == ME or t.text in ("you", "from", "the robot", "him", "her", "them")
            for t in tail[1:]))  # "..., handle toward me", "..., blade away from you"


#: Adjectives whose comparative / superlative the schema has no relation for ("the heaviest box",
#: "the longer spoon"): reported, never glued to the noun. Besides these, a grade of any colour,
#: size, material or other adjective word of the lexicon counts ("the reddest apple").
_GRADABLE = ("heavy", "light", "long", "wide", "narrow", "thin", "thick", "deep", "shallow", "dark", "bright",
             "pale", "soft", "hard", "warm", "cold", "hot", "cool", "new", "old", "clean", "dirty", "full", "empty",
             "fresh", "ripe", "flat", "round", "smooth", "rough", "shiny", "dull", "wet", "dry", "broad", "slim",
             "young", "cheap", "pretty", "ugly", "nice", "sticky", "dusty", "messy", "fat", "huge", "tiny", "sharp",
             "blunt")


#: "-er" words of a gradable stem that name things ("the dryer sheet", "a lighter"): never a grade.
_ER_NOUNS = ("dryer", "drier", "lighter", "cooler", "cleaner", "warmer", "heater", "roller", "opener")


def _graded(w: str, lex: Lexicon) -> bool:
    """Is ``w`` a comparative or superlative ("-er" / "-est") of a known adjective the schema
    has no relation for? (The size grades "bigger" / "tallest" are lexicon words, never here.)"""
    for suffix in ("est", "er"):
        if not w.endswith(suffix) or len(w) < len(suffix) + 3:
            continue
        base = w[:-len(suffix)]
        cands = {base, base + "e", base[:-1] + "y" if base.endswith("i") else base}
        if len(base) > 2 and base[-1] == base[-2]:
            cands.add(base[:-1])  # "reddest", "thinnest"
        known = set(_GRADABLE).union(*V.OTHER_ADJECTIVES.values(), lex.color_words, lex.size_words)
        if cands & known and w not in _ER_NOUNS:
            return True
    return False


def _adjective_like(w: str) -> bool:
    """An unknown word shaped like a participle or adjective ("chipped", "dented",
    "half-eaten", "useless"), as opposed to a name modifier ("alphabet", "bbq", "teddy",
    "candy"). Deliberately narrow: a name modifier read as an adjective is reported
    (safe), an adjective read as a name modifier is only a weaker category match. (The
    lemma tables' parts of speech do not tell the two apart: "cereal", "olive", "nasal",
    "magnetic" are adjectives there and name modifiers in "cereal box", "olive oil".)"""
    if len(w) >= 5 and w.endswith("ed") and not w.endswith("eed"):
        return True
    return (len(w) >= 6 and w.endswith(_ADJ_SUFFIXES)) or w.endswith(_PARTICIPLES)


def _aside(c: _Clause) -> bool:
    """A clause that neither names nor acts: a cue or filler only, or a bare "that one"."""
    if c.verb is not None:
        return False
    if c.target is None:
        return not c.links and not c.af
    return c.target.pron and c.target.ref is None and not c.links and not c.af


def _elided_head(np: _NP) -> bool:
    """A phrase whose noun is elided but which still picks one object out: a modifier said with its
    article ("take the blue, not the red") or an ordinal ("the second from the left", "number 2
    from the right"); it reads as "... one"."""
    return np.head is None and not np.plural and not np.pron and np.ref is None and (
        (np.article and bool(np.attrs or np.af or np.sup)) or (np.rank is not None and (np.article or bool(np.rank_idx))))


def _phrase_like(np: _NP, lex: Lexicon) -> bool:
    """Does a verbless ``np`` read as a referring phrase (a determiner, a modifier or a
    lexicon noun), not a stray word ("blah")?"""
    return bool(np.det or np.attrs or np.af or np.rank is not None or np.count or np.one or np.ref
                or np.sup or np.exclude or (np.head and np.head.split()[-1] in lex.category_words))


def _is_table(head: str | None) -> bool:
    """The work surface itself ("the table", "the countertop"): its regions are phrases."""
    return head is not None and (head in V.TABLE_NOUNS or head.split()[-1] in V.TABLE_NOUNS)


def _region_name(words: list[str]) -> str | None:
    """``["back", "left"]`` -> ``back_left``; None when the words name no region."""
    vals = [_REGION_WORDS[w] for w in words if w in _REGION_WORDS]
    if not vals:
        return None
    fb = next((v for v in vals if v in ("front", "back")), None)
    lr = next((v for v in vals if v in ("left", "right")), None)
    if fb and lr:
        return f"{fb}_{lr}"
    return fb or lr or "center"


#: Participles that name what an object is made of ("the bowl made of glass").
_MADE_WORDS = ("made", "crafted", "built", "carved", "cast", "moulded", "molded", "woven", "sewn")
#: Kinds that may follow a material said after "of" / "made of" (the phrase ends there: "the block
#: of wood." / "... of wood on the left"; "a box of plastic forks" names contents instead).
_MATERIAL_END = (PUNCT, AND, SEQ, REL, AF, FILLER, VERB, STOP, MARKER, CUE, WITH, THAT)


class _Chunker:
    """Walks one clause's tokens; state is local to a single parse call."""

    def __init__(self, toks: list[Token], lex: Lexicon, *, placing: bool = False):
        self.t = toks
        self.i = 0
        self.lex = lex
        #: the clause's verb places: its first relation may be the destination
        self.placing = placing
        #: in / on said without an object at the clause end ("... and the pencil also inside")
        self.stranded: list[Token] = []

    def peek(self, k: int = 0) -> Token | None:
        j = self.i + k
        return self.t[j] if j < len(self.t) else None

    def at(self, *kinds: str, k: int = 0) -> bool:
        """True when the token ``k`` ahead exists and has one of ``kinds``."""
        t = self.peek(k)
        return t is not None and t.kind in kinds

    def text_at(self, k: int = 0) -> str | None:
        """The text of the token ``k`` ahead (None past the end)."""
        t = self.peek(k)
        return None if t is None else t.text

    def skip(self, *kinds: str) -> None:
        while self.at(*kinds):
            self.i += 1

    # -- noun phrases ----------------------------------------------------------------------
    def np(self, *, allow_of: bool = True) -> _NP | None:
        """``[det] {modifier} head-words [of NP] [with ...]`` or a pronoun; None if nothing fits.

        The category is the run of noun words as said, singular last word ("alphabet
        soup", "cream cheese box"); colour / size / material words before it become
        attributes, consecutive colours join ("yellow white" -> "yellow and white"); an
        ordinal gives ``rank``; "both" / "all" / a number with a plural head give
        ``count``; "other" / "another" set ``other``; position words before a part noun
        make a ``part`` ("the top drawer"), "of NP" after it the ``part_of``."""
        start = self.i
        np = _NP()
        tok = self.peek()
        if tok is None:
            return None
        if tok.kind == PRON:
            self.i += 1
            if tok.text in V.HELD_PHRASES:
                np.ref = "held"
                np.idx.append(tok.idx)
            np.pron = True
            np.pron_text = tok.text
            return np
        if tok.kind == THAT:
            nxt = self.peek(1)
            if nxt is None or nxt.kind not in (NOUN, WORD, ONE, ADJ, AF, SHADE, NUM, ORD):
                self.i += 1
                np.pron = True
                return np
        head_toks: list[Token] = []  # the noun words of the category, in order
        pos_toks: list[Token] = []   # position words that may name a part
        head_known = False
        last_color: Token | None = None
        last_material: Token | None = None
        number: tuple[int, int] | None = None  # (value, token idx)
        name: str | None = None  # "box of cereal" -> "cereal box"
        partitive = False  # "the bigger of the two bowls": the number is the comparison set
        quant: Token | None = None  # "both" / "all" / "every" / "each"
        quant_det = False
        graded = False  # a grade the program cannot carry was said ("the heaviest of the boxes")
        while (tok := self.peek()) is not None:
            k = tok.kind
            if k in (DET, THAT, NUM, SHADE, ORD):
                if head_toks and k in (DET, THAT):
                    break
                had_det = np.det
                np.det = np.det or k in (DET, THAT)
                np.article = np.article or (k in (DET, THAT) and tok.text not in ("all", "both", "every", "each"))
                if k == NUM and head_toks:
                    break
                if k == NUM and (tok.text in _NUMBER_VALUE or tok.text.isdigit()):
                    number = (int(tok.text) if tok.text.isdigit() else _NUMBER_VALUE[tok.text], tok.idx)
                    np.plural = True
                elif k == NUM:
                    np.idx.append(tok.idx)  # "a single cup"
                elif tok.text in ("both", "all", "every", "each"):
                    # "the both apple", "all block" (not "both the soup and ...": a determiner after it)
                    nxt_q = self.peek(1)
                    quant_det = had_det or (tok.text == "all" and nxt_q is not None and nxt_q.kind in (NOUN, WORD))
                    quant = tok  # a count only with a plural head ("both moka pots", not "both the soup and")
                elif tok.text in ("other", "another", "different"):
                    np.other = True
                    np.idx.append(tok.idx)
                elif tok.text in ("same", "the same"):
                    np.same = tok.idx
                elif tok.text in ("these", "those"):
                    np.plural = True
                elif tok.text in ("its", "their"):
                    np.its = tok.idx
                elif k == ORD:
                    self._ordinal(np, tok)
                    if tok.text in _PART_POSITIONS and not head_toks:
                        pos_toks.append(tok)  # "the second shelf": a part's name when a part noun follows
                elif k == SHADE:
                    nxt = self.peek(1)
                    if nxt is not None and nxt.kind == ADJ and nxt.value[0] == "color":
                        np.idx.append(tok.idx)  # "dark blue": the shade refines the colour
                self.i += 1
            elif k == ADJ:
                if head_toks and tok.text in _RESULT_STATES and (self.peek(1) is None or self.at(PUNCT, AND, SEQ, k=1)):
                    break  # "pull the hatch open": the state the action leaves it in, not a modifier
                if head_toks and head_known:
                    nxt = self.peek(1)
                    if tok.value[0] == "material" and np.det and (nxt is None or nxt.kind not in (
                            NOUN, WORD, ADJ, SHADE, ONE)) and "NOUN" in _parts_of_speech(tok.text):
                        # "the dish cloth", "the tissue paper": after an article, a material noun ending the
                        # phrase is the name's last word ("jar plastic, take": said after the noun, an attribute)
                        head_toks.append(tok.again(NOUN, self.lex.singular(tok.text)))
                        self.i += 1
                        continue
                    if tok.value[0] in ("color", "material") and tok.value[1] not in np.attrs.values() \
                            and tok.value[0] not in np.attrs and (
                            nxt is None or nxt.kind in (PUNCT, VERB) or (not np.det and nxt.kind in (AND, SEQ, FILLER))):
                        # "cup blue, take": an attribute said after the noun (telegraphic)
                        np.attrs[tok.value[0]] = tok.value[1]
                        np.idx.append(tok.idx)
                        self.i += 1
                    break
                if tok.text in _SIZE_SUPERLATIVE:
                    np.af.append(_SIZE_SUPERLATIVE[tok.text])
                    np.af_idx.append(tok.idx)
                    self.i += 1
                    continue
                if tok.text in _SIZE_COMPARATIVE:
                    nxt = self.peek(1)
                    if nxt is not None and nxt.kind == STOP and nxt.text == "than":
                        break  # "bigger than the plate": a relation (read by the chain)
                    np.af.append(_COMPARATIVE_SUPERLATIVE[_SIZE_COMPARATIVE[tok.text]])
                    np.af_idx.append(tok.idx)  # "the bigger bowl": the bigger of them
                    self.i += 1
                    continue
                nxt = self.peek(1)
                if head_toks and tok.value[0] == "material" and (nxt is None or nxt.kind not in (
                        NOUN, WORD, ADJ, SHADE, ONE)) and not any(
                        t.kind == WORD and _adjective_like(t.text) for t in head_toks) \
                        and "NOUN" in _parts_of_speech(tok.text):
                    # "the highball glass", "the lens cloth", "the shot glass": a material word that is also a
                    # noun, ending the phrase after a name's words, is the name's last word (no material)
                    head_toks.append(tok.again(NOUN, self.lex.singular(tok.text)))
                    self.i += 1
                    continue
                if head_toks:  # "the akita black bowl": the unknown words were modifiers (reported)
                    head_toks = []
                key, val = tok.value
                if tok.text in _PART_POSITIONS and not head_toks:
                    pos_toks.append(tok)  # "the topmost shelf": only inside a part name (else reported)
                    self.i += 1
                    continue
                word = last_material or last_color
                if key not in ("color", "size", "material") and not head_toks and word is not None \
                        and word.idx + 1 == tok.idx and word.text in self.lex.category_words \
                        and self.at(OF, k=1) and tok.text in ("full", "empty", "half full", "filled"):
                    # "the glass full of water": the material word is the noun; "full of water" describes
                    # it (reported), it does not name the water
                    head_toks = [self._modifier_as_noun(np, word)]
                    head_known = True
                    break
                if key not in ("color", "size", "material"):
                    self.i += 1  # "the dirty plate", "the striped block": not carried (reported)
                    a, b = self.peek(), self.peek(1)
                    if a is not None and a.kind == AND and b is not None and b.kind in (ADJ, SHADE):
                        self.i += 1  # "the dirty and wooden ketchup"
                    continue
                prev = self.t[self.i - 1] if self.i > 0 else None
                if key in np.attrs and np.attrs[key] != val and not (
                        prev is not None and (prev.kind == AND or (prev.kind == ADJ and prev.value[0] == key))):
                    break  # "the blue, um, the green one": a second value is no part of this phrase (reported)
                np.idx.append(tok.idx)
                if key == "color":
                    if "color" in np.attrs and prev is not None and prev.kind == ADJ and prev.value[0] == "color":
                        if val != np.attrs["color"]:  # "navy blue" is one blue
                            val = np.attrs["color"] + " and " + val  # "yellow white mug", "yellow-white mug"
                    val = self._color_conj(val, np)
                    last_color = tok
                else:
                    if key in np.attrs and prev is not None and prev.kind == AND:
                        val = np.attrs[key] + " and " + val  # "the plastic and ceramic bowl"
                    if key == "material":
                        last_material = tok
                np.attrs[key] = val
                self.i += 1
                a, b = self.peek(), self.peek(1)
                if a is not None and a.kind == AND and b is not None and b.kind in (ADJ, SHADE) and not head_toks:
                    self.i += 1  # "the tiny and black mug"
            elif k == AF:
                if head_toks or np.one:
                    if head_toks and head_toks[-1].text in V.TABLE_NOUNS and self._region_after_head(np):
                        continue  # "the table center"
                    break
                if isinstance(tok.value, str):
                    if np.sup is not None and self.i > 0 and self.t[self.i - 1].kind == REL \
                            and tok.value in _SIDE_AF:
                        np.sup = None  # "the farthest left cup": the superlative word intensifies the side
                    np.af.append(tok.value)
                    np.af_idx.append(tok.idx)
                    pos_toks.append(tok)
                elif " " not in tok.text and not tok.value.drops_object:
                    np.af.append(tok.value.af)  # "the leftmost cup"
                    np.af_idx.append(tok.idx)
                    pos_toks.append(tok)
                else:
                    break  # "on the left": a chain phrase, not a modifier
                b1, b2 = self.peek(1), self.peek(2)
                if b1 is not None and b2 is not None and b1.text == "but" and b2.text == "one" \
                        and np.rank is None and np.af and np.af[-1] in _SIDE_AF:
                    np.rank = 2  # "the leftmost but one cup": second from the left
                    np.rank_idx += [b1.idx, b2.idx]
                    self.i += 2
                side = self._side_noun(np)
                if side:  # "the left side cup", "the right hand side bowl": the side, said as a noun
                    np.af_idx += [t.idx for t in self.t[self.i + 1:self.i + 1 + side]]
                    self.i += side
                self.i += 1
            elif ((k == WORD and tok.text == "non") or (k == STOP and tok.text == "not" and np.det)) \
                    and not head_toks and (a1 := self.peek(1)) is not None and a1.kind == ADJ \
                    and a1.value[0] in ("color", "size", "material"):
                np.exclude.append(_NP(attrs={a1.value[0]: a1.value[1]}, idx=[tok.idx, a1.idx]))
                self.i += 2  # "the non-red cup", "a not blue bowl": that attribute is excluded
            elif k == WORD and not head_toks and tok.text in _SIZE_SUPERLATIVE and tok.text not in _PART_POSITIONS:
                np.af.append(_SIZE_SUPERLATIVE[tok.text])  # "the tiniest cup" (a size word the lexicon lacks)
                np.af_idx.append(tok.idx)
                self.i += 1
            elif k == WORD and not head_toks and _graded(tok.text, self.lex) and self.at(NOUN, WORD, ONE, OF, ADJ, k=1):
                graded = True
                self.i += 1  # "the heaviest box", "the darker mug": a grade no program carries (reported)
            elif k == WORD and tok.text == "remaining" and not head_toks:
                np.other = True  # "the remaining cup": the one not yet named, as "the other cup"
                np.idx.append(tok.idx)
                self.i += 1
            elif k == WORD and tok.text in _SET_WORDS and head_toks:
                # "the tallest vase among the white ones": the set; "the biggest cup among the plates", "the
                # cup among the plates": no set the phrase can carry (reported); never a word of the name
                if np.af or np.rank is not None or np.sup:
                    self._attribute_set(np, self.lex.singular(self._head_text(head_toks)), 1)
                break
            elif k == REL and not head_toks and tok.value.relation in ("closest_to", "farthest_from") \
                    and " " not in tok.text:
                if self.at(DET, THAT, k=1) or (self.text_at(1) == "too" and self.at(DET, THAT, k=2)):
                    # "the glass nearest the jug", "the paper closest the lamp": an article after the
                    # superlative (or after 'too', a slip for 'to') opens its landmark, so the superlative
                    # modifies no noun to come; a material / colour word said just before it that names a
                    # thing is the noun (was: material 'glass' of the jug, 'nearest' = nearest the robot)
                    word = last_material or last_color
                    if word is not None and word.idx + 1 == tok.idx and word.text in self.lex.category_words:
                        head_toks = [self._modifier_as_noun(np, word)]
                        head_known = True
                    break
                np.sup = tok.value.relation  # "the nearest cup (to the plate)"
                np.af_idx.append(tok.idx)
                self.i += 1
            elif k in (REL, WORD) and not head_toks and tok.text in _DISTANCE_COMPARATIVES and np.article \
                    and self.at(NOUN, WORD, ONE, ADJ, OF, k=1) and np.sup is None:
                # "the closer jar", "the nearer of the two cups", "the farther one": the one of them
                # nearer / farther, as "the bigger bowl" is the bigger of them
                np.sup = _DISTANCE_COMPARATIVES[tok.text]
                np.af_idx.append(tok.idx)
                self.i += 1
            elif k == PARTICLE and tok.text == "back" and head_toks and head_toks[-1].text in V.TABLE_NOUNS \
                    and self._region_after_head(np):
                continue  # "the table back side"
            elif k == NOUN:
                head_toks.append(tok)
                head_known = True
                self.i += 1
            elif k == WORD and head_toks and tok.text in _MADE_WORDS and (n1 := self.peek(1)) is not None \
                    and (n1.kind == OF or n1.text in ("from", "out of")):
                n2, n3 = self.peek(2), self.peek(3)
                if n2 is not None and n2.kind == ADJ and n2.value[0] == "material" and "material" not in np.attrs \
                        and (n3 is None or n3.kind in _MATERIAL_END):
                    np.attrs["material"] = n2.value[1]  # "the bowl made of glass", "a stool made from wood"
                    np.idx += [tok.idx, n1.idx, n2.idx]
                    self.i += 3
                break  # ("the cup made of gold": no material the lexicon knows; the phrase ends, reported)
            elif k == WORD:
                if head_known and tok.text.endswith("ly"):
                    break  # "the cup quickly": an adverb, not a compound head
                if head_toks and _participle_after_head(tok, self.peek(1)):
                    break  # "the jug knocked on its side", "the label facing out": describes (reported)
                if tok.text in _PART_POSITIONS and not head_toks:
                    pos_toks.append(tok)  # "top" / "bottom": only inside a part name
                    self.i += 1
                    continue
                head_known = False  # "toy car", "coffee machine": the noun words are the name
                head_toks.append(tok)
                self.i += 1
            elif k == REGION and not head_toks:
                pos_toks.append(tok)  # "the front left corner", "the back right burner"
                self.i += 1
            elif k == STOP and tok.text == "very" and not head_toks and np.det and self.at(ORD, AF, ADJ, k=1):
                self.i += 1  # "the very first cup", "the very left one": an intensifier
            elif k == FILLER and not head_toks and np.det:
                self.i += 1  # "the, um, third mug"
            elif k == UNREP and not head_toks:
                self.i += 1  # "the upside down cup": not carried (reported)
            elif k == ONE and head_toks and head_toks[-1].text in _POSITION_NOUNS:
                break  # "in position one": the number of the position
            elif k == ONE:
                np.one = True
                if not head_toks and pos_toks and all(t.kind == WORD and t.text in _PART_POSITIONS for t in pos_toks):
                    np.one_part = " ".join(t.text for t in pos_toks)  # "the bottom one" (of the shelves)
                    np.one_part_idx = [t.idx for t in pos_toks]
                head_toks = []
                np.idx.append(tok.idx)
                self.i += 1
            elif k == REL and tok.text == "out of" and (np.af or np.rank is not None or np.sup) \
                    and self._comparison_set(np, 1):
                continue  # "the heaviest-looking jar out of the five": the set it ranks, like "of the five"
            elif k == OF:
                nxt = self.peek(1)
                j = 2 if nxt is not None and nxt.kind == DET and nxt.text in ("a", "an", "the") else 1
                col, noun = self.peek(j), self.peek(j + 1)
                if head_toks and col is not None and col.kind == ADJ and col.value[0] == "color" \
                        and "color" not in np.attrs and noun is not None \
                        and noun.text in ("color", "colour", "colored", "coloured"):
                    np.attrs["color"] = col.value[1]  # "the bowl of green colour", "a mug of a blue color"
                    np.idx += [col.idx, noun.idx]
                    self.i += j + 2
                    break
                if head_toks and col is not None and col.kind == FILLER and col.text in ("color", "colour") \
                        and noun is not None and noun.kind == ADJ and noun.value[0] == "color" \
                        and "color" not in np.attrs:
                    np.attrs["color"] = noun.value[1]  # "the mug of colour green": the colour named after its noun
                    np.idx += [col.idx, noun.idx]
                    self.i += j + 2
                    break
                if head_toks and j == 1 and col is not None and col.kind == ADJ and col.value[0] == "material" \
                        and "material" not in np.attrs and (noun is None or noun.kind in _MATERIAL_END):
                    np.attrs["material"] = col.value[1]  # "the spoon of wood": what it is made of
                    np.idx.append(col.idx)
                    self.i += 2
                    break
                if head_toks and head_toks[-1].text in _REGION_NOUNS and allow_of \
                        and (_region_name([t.text for t in pos_toks]) is not None
                             or any(t.kind == REGION for t in pos_toks)):
                    save = self.i
                    self.i += 1
                    parent = self.np(allow_of=False)
                    if parent is not None and _is_table(parent.head):
                        np.part_of = parent  # "the left half of the table" (read as a region below)
                    else:
                        self.i = save
                    break
                if not head_toks and (np.af or np.rank is not None or np.sup or graded
                                      or any(t.kind == REGION for t in pos_toks)) and not np.one:
                    self.i += 1  # "the second of the cups", "the biggest of the bowls"
                    partitive = True
                    continue
                if head_toks and head_toks[-1].text in ("each", "all", "both", "any", "either"):
                    self.i += 1
                    partitive = head_toks[-1].text in ("any", "either")
                    head_toks = []
                    continue
                if head_toks and (np.af or np.rank is not None or np.sup) and self._comparison_set(np, 1):
                    continue  # "the smaller cup of the two": the set the superlative ranks
                if head_toks and (np.af or np.rank is not None or np.sup) \
                        and self._attribute_set(np, self.lex.singular(self._head_text(head_toks)), 1):
                    break  # "the smallest ball of the red ones": the set, by its attributes
                if np.one and not head_toks and (np.af or np.rank is not None or np.sup) \
                        and self._comparison_set(np, 1):
                    continue  # "the biggest one of all", "the second one of the three"
                if np.one or not head_toks or head_toks[-1].value in V.TRUE_QUANTITY:
                    self.i += 1  # "one of the cups", "a piece of cake": the complement is the head
                    partitive = partitive or bool(np.af or np.rank is not None or np.sup or np.one) or (
                        not head_toks and self.i >= 2 and self.t[self.i - 2].kind == DET
                        and self.t[self.i - 2].text in ("whichever", "which", "either", "any")) or (
                        self.i - 1 == start)  # "whichever of the two", "any of the fruits", "of the lemons, ..."
                    np.one = False
                    head_toks, head_known = [], False
                    continue
                part_head = head_toks[-1].value in V.PART_NOUNS and not (
                    head_toks[-1].value in _VESSEL_PARTS and not pos_toks and not self._parent_has_parts(1))
                # ("the bin of screws": a vessel of contents; "the bottom bin of the rack": a part)
                if part_head and not pos_toks and (p1 := self.peek(1)) is not None and p1.text in _PART_POSITIONS \
                        and p1.kind in (WORD, ADJ, AF, ORD) and (self.peek(2) is None or self.at(PUNCT, AND, SEQ, FILLER,
                                                                                              VERB, REL, k=2)):
                    # learner "the drawer of top" = the top drawer (a part named by its position)
                    np.part = f"{p1.text} {self._head_text(head_toks)}"
                    np.idx.append(p1.idx)
                    self.i += 2
                    break
                if part_head or (pos_toks and self._part_words(pos_toks)):
                    if allow_of:
                        save = self.i
                        self.i += 1
                        parent = self.np(allow_of=False)
                        whole = parent is not None and parent.head is not None and parent.head not in V.GROUP_NOUNS
                        if whole and parent is not None and (part_head or self._has_parts(parent) or parent.det):
                            np.part_of = parent  # ("the front cup of the tray": as said, "on" not guessed)
                            break
                        if whole and head_toks[-1].value not in V.QUANTITY_NOUNS:
                            break  # "the second spool of thread": contents, skipped (their words are reported)
                        self.i = save  # "the middle cup of the row": no part of a row (reported)
                        if not whole:
                            break
                    else:
                        break
                # "a box of cereal", "the left jar of jam", "the bucket of feed": a quantity of its contents
                if (head_toks[-1].value in V.QUANTITY_NOUNS or self.lex.is_container(head_toks[-1].value)) \
                        and allow_of and nxt is not None:
                    save = self.i
                    self.i += 1
                    inner = self.np(allow_of=False)
                    if inner is not None and inner.head is not None and not inner.one \
                            and any(k in ("color", "material") for k in inner.attrs):
                        break  # "a reel of blue yarn": the colour is the contents' (reported with them)
                    if inner is not None and inner.head is not None and not inner.one:
                        # "a box of cereal" -> "cereal box"; the complement names the contents
                        name = inner.head + " " + self._head_text(head_toks)
                        np.idx += inner.idx
                        for key, v in inner.attrs.items():
                            np.attrs.setdefault(key, v)
                        break
                    self.i = save
                break
            elif k == POSS and head_toks:
                # "the cabinet's middle drawer": a possessor that owns a part
                save = self.i
                self.i += 1
                owned = self.np(allow_of=False)
                if owned is not None and owned.head is not None and owned.head.split()[-1] in V.PART_NOUNS:
                    parent = _NP(head=self._head_text(head_toks), attrs=dict(np.attrs),
                                 idx=list(np.idx) + [t.idx for t in head_toks])
                    owned.part_of = parent
                    owned.part = owned.part or owned.head
                    return owned
                if owned is not None and owned.head is not None and not owned.pron and owned.ref is None \
                        and not owned.generic and head_toks[-1].text not in V.TABLE_NOUNS and owned.region is None \
                        and not _is_table(owned.head) and not owned.af and head_toks[-1].text not in (
                            "robot", "camera", "user", "human", "person", "operator"):
                    return owned  # "the puppy's ball": the ball; whose it is (the owner's words) is reported
                self.i = save + 1
                if head_toks[-1].text in V.TABLE_NOUNS and self._region_after_head(np):
                    continue  # "the table's center"
                self.i = save
                break
            else:
                break
        # "orange juice": a colour word that is also a noun, directly before an unknown noun
        if head_toks and not head_known and last_color is not None and head_toks[0].kind == WORD \
                and last_color.text in self.lex.category_words and last_color.idx + 1 == head_toks[0].idx \
                and " and " not in np.attrs.get("color", " and "):
            np.attrs.pop("color", None)
            np.idx.remove(last_color.idx)
            head_toks.insert(0, last_color)
        col_before = next((t for t in self.t if t.idx == last_color.idx - 1), None) if last_color is not None else None
        if not head_toks and not np.one and last_color is not None and last_color.text in V.COLOUR_NOUNS \
                and col_before is not None and col_before.kind == ADJ and col_before.value[0] == "color" \
                and np.attrs.get("color", "").endswith(" and " + str(last_color.value[1])):
            # "the white rose", "a red plum": a colour, then a colour word that names a thing with
            # no noun after it -- the thing in that colour (not one two-colour value)
            np.attrs["color"] = np.attrs["color"].rsplit(" and ", 1)[0]
            head_toks = [last_color.again(NOUN, self.lex.singular(last_color.text))]
        if not head_toks and not np.one:
            # "the orange" / "the glass": a colour or material word that is also a noun
            for word, key in ((last_color, "color"), (last_material, "material")):
                if word is not None and (word.text in self.lex.category_words or (
                        key == "material" and word.text == np.attrs.get(key)) or (
                        key == "color" and word.text in V.COLOUR_NOUNS)) and key in np.attrs \
                        and " and " not in np.attrs[key]:  # "the glass", "the stone"
                    head_toks = [word.again(NOUN, self.lex.singular(word.text))]
                    np.attrs.pop(key, None)
                    break
        if len(head_toks) > 1:
            # "the chipped mug", "the half-eaten apple": an unknown modifier with an adjective
            # ending is no part of the name (reported), unlike "alphabet soup" / "bbq sauce"
            cut = max((j + 1 for j, t in enumerate(head_toks[:-1]) if t.kind == WORD and _adjective_like(t.text)),
                      default=0)
            head_toks = head_toks[cut:]
        if len(head_toks) > 1 and head_toks[-1].kind == NOUN and head_toks[-1].value == "object" \
                and head_toks[-2].kind in (NOUN, WORD) and head_toks[-1].text in ("thing", "object", "item", "one"):
            np.idx.append(head_toks[-1].idx)  # "the red mug thing", "the charger thing": the mug, the charger
            head_toks = head_toks[:-1]
        if head_toks:
            np.head = name or self._head_text(head_toks)
            np.generic = np.head == "object"
            last = head_toks[-1]
            if last.text.split()[-1] in V.PLURALIA_TANTUM and (number is not None or (
                    quant is not None and quant.text in ("both", "all"))):
                np.plural = True  # "both shears", "the two forceps": pairs counted
            np.plural = np.plural or (last.text in V.GENERIC_PLURALS if np.generic
                                      else last.text.split()[-1] != str(last.value).split()[-1])
            np.idx += [t.idx for t in head_toks if t.idx >= 0]
            self._part(np, pos_toks)
            self._table_region(np, pos_toks, head_toks)
        reg = next((t for t in pos_toks if t.kind == REGION), None)
        if reg is not None and np.head is None and not np.one:
            np.head, np.region = "table", reg.value  # "at the back left": a table region
            np.idx.append(reg.idx)
        if number is not None:
            if np.plural and (np.head is not None or np.one):
                np.count = number[0] if number[0] >= 2 and not partitive else None
                np.idx.append(number[1])
        if quant is not None and (np.plural or quant.text in ("every", "each")) and (np.head or np.one) \
                and np.count is None and not partitive:
            np.count = 2 if quant.text == "both" else "all"
            np.idx.append(quant.idx)
        elif quant is not None and quant.text in ("both", "all") and not np.plural and (np.head or np.one) \
                and np.count is None and not partitive and quant_det and not self.at(AND) and not np.generic:
            np.count = 2 if quant.text == "both" else "all"  # "take the both cup", "take all block": a plural
            np.idx.append(quant.idx)  # said with a singular noun
        elif quant is not None and quant.text in ("all", "both") and not np.plural:
            np.idx.append(quant.idx)  # "both the soup and the sauce": coordination (read by the clauses)
        if partitive and np.count == 2:
            np.count = None  # "the bigger of both bowls"
        np.single = partitive

        if self.at(WITH):
            self._skip_with()
        if np.empty:
            self.i = start  # only determiners / numbers: not a noun phrase
            return None
        return np

    def _modifier_as_noun(self, np: _NP, word: Token) -> Token:
        """A material / colour word read as a modifier that turns out to name the thing ("the glass
        full of water", "the glass nearest the jug"): its attribute and index leave ``np``; the
        returned token is the head noun."""
        np.attrs.pop(word.value[0], None)
        if word.idx in np.idx:
            np.idx.remove(word.idx)
        return word.again(NOUN, self.lex.singular(word.text))

    def _comparison_set(self, np: _NP, k: int) -> bool:
        """At ``of``: "of the two", "of both", "of the three", "of them", "of all" closing the
        phrase is the set a superlative or ordinal ranks ("the smaller cup of the two"): consumed
        (its words are represented by the superlative) and True; else nothing moves."""
        j = self.i + k
        toks = self.t
        while j < len(toks) and toks[j].kind in (DET, THAT) and toks[j].text in ("the", "these", "those"):
            j += 1
        if j >= len(toks) or not (toks[j].kind in (NUM, PRON) or toks[j].text in ("both", "all")):
            return False
        if toks[j].kind == PRON and toks[j].text not in ("them", "these", "those"):
            return False
        end = j + 1
        if end < len(toks) and (toks[end].kind == ONE or toks[end].text == "all"):
            end += 1  # "of the two ones", "of them all"
        if end < len(toks) and toks[end].kind not in (PUNCT, REL, AF, FILLER, AND, SEQ, VERB, STOP, MARKER):
            return False
        np.idx += [t.idx for t in toks[self.i:end]]
        self.i = end
        return True

    def _side_noun(self, np: _NP) -> int:
        """Right after a side word at ``self.i`` that ``np`` just took ("left"): how many of the next
        tokens restate it as a noun before the head ("the left side cup", "the right hand bowl",
        "the left hand side jar"): "side" / "hand" / "hand side", then a head that is neither a
        region nor a part noun ("the left side drawer" stays a part name). 0 when none."""
        if not np.af or np.af[-1] not in _SIDE_AF:
            return 0
        j = self.i + 1
        if j < len(self.t) and self.t[j].text == "hand":
            j += 1
        if j < len(self.t) and self.t[j].text == "side":
            j += 1
        head = self.t[j] if j < len(self.t) else None
        if j == self.i + 1 or head is None or head.kind not in (NOUN, WORD, ONE) \
                or head.text in _REGION_NOUNS or head.text in V.PART_NOUNS or head.text in V.TABLE_NOUNS:
            return 0
        return j - self.i - 1

    def _others_set(self, np: _NP) -> bool:
        """After "between": "the other two", "the others", "the other ones", "the rest" closing
        the phrase name the objects beside it, not a landmark: consumed into ``np`` and True
        (the caller reads the whole as ``middle``); else nothing moves."""
        toks, j = self.t, self.i
        if j < len(toks) and toks[j].kind == DET and toks[j].text == "the":
            j += 1
        if j < len(toks) and toks[j].text in ("others", "rest"):
            end = j + 1
        elif j < len(toks) and toks[j].text == "other" and j + 1 < len(toks) \
                and (toks[j + 1].text in ("two", "2", "ones") or toks[j + 1].kind == ONE):
            end = j + 2
        else:
            return False
        if end < len(toks) and toks[end].kind not in (PUNCT, FILLER, AND, SEQ, VERB, STOP, MARKER):
            return False  # "between the other two candles": named landmarks (read as anchors)
        np.idx += [t.idx for t in toks[self.i:end]]
        self.i = end
        return True

    def _attribute_set(self, np: _NP, head: str | None, k: int) -> bool:
        """At ``of`` / ``among`` (``k`` tokens ahead of it) after a ranked phrase: "the smallest
        vase among the white ones", "the can in the middle of the yellow ones", "the second cup
        of the blue cups" name the set the superlative / ordinal / middle ranks by its
        attributes, and those are the phrase's own. The set is "ones" or the phrase's own noun
        (``head``), plural; an attribute that clashes with the phrase's, or anything the set
        cannot carry (a rank, a side, a part...), is no set: nothing moves and False."""
        save = self.i
        marker = self.peek(k - 1) if k else None
        self.i += k
        inner = self.np(allow_of=False)
        ok = inner is not None and not inner.pron and inner.ref is None and inner.rank is None and not inner.af \
            and not inner.sup and not inner.exclude and inner.part is None and inner.part_of is None \
            and inner.region is None and not inner.other and (
                (inner.one and inner.head is None and inner.attrs)
                or (inner.head is not None and inner.plural and head is not None and inner.head == head)) \
            and not any(key in np.attrs and np.attrs[key] != v for key, v in inner.attrs.items())
        if not ok or inner is None:
            self.i = save
            return False
        for key, v in inner.attrs.items():
            np.attrs.setdefault(key, v)
        np.idx += inner.all_idx() + ([marker.idx] if marker is not None else [])
        return True

    def _head_text(self, head_toks: list[Token]) -> str:
        words = [t.text for t in head_toks[:-1]] + [str(head_toks[-1].value)]
        if len(words) > 1 and words[-1] == "object":
            words[-1] = head_toks[-1].text  # "toy thing"
        return " ".join(words)

    def _ordinal(self, np: _NP, tok: Token) -> None:
        """``first`` .. ``tenth`` -> rank; "last" -> rank 1 from the end; "second to
        last" / "second last" -> rank 2 from the end."""
        if isinstance(tok.value, int):  # "number two", "three from the right"
            np.rank = tok.value
            np.rank_idx.append(tok.idx)
        elif tok.text in _ORDINAL_RANK:
            nxt = self.peek(1)
            if nxt is not None and nxt.text == "last" and np.rank is None:
                np.rank, np.from_end = _ORDINAL_RANK[tok.text], True  # "second last"
                np.rank_idx += [tok.idx, nxt.idx]
                self.i += 1
                return
            if nxt is not None and nxt.kind == REL and nxt.text in ("to", "from") and (nxt2 := self.peek(2)) is not None \
                    and nxt2.text == "last":
                np.rank, np.from_end = _ORDINAL_RANK[tok.text], True  # "second to last"
                np.rank_idx += [tok.idx, nxt.idx, nxt2.idx]
                self.i += 2
                return
            np.rank = _ORDINAL_RANK[tok.text]
            np.rank_idx.append(tok.idx)
        elif tok.text in ("penultimate", "antepenultimate"):
            np.rank, np.from_end = (2 if tok.text == "penultimate" else 3), True
            np.rank_idx.append(tok.idx)
        elif tok.text == "last" and np.rank is not None and not np.from_end:
            np.from_end = True  # "the second-from-the-end cup": the rank counts from the end
            np.rank_idx.append(tok.idx)
        elif tok.text == "last":
            np.rank, np.from_end = 1, True
            np.rank_idx.append(tok.idx)
            nxt, nxt2 = self.peek(1), self.peek(2)
            if nxt is not None and nxt2 is not None and nxt.text == "but" and nxt2.text == "one":
                np.rank = 2  # "the last but one cup"
                np.rank_idx += [nxt.idx, nxt2.idx]
                self.i += 2

    def _parent_has_parts(self, k: int) -> bool:
        """Does the phrase ``k`` tokens ahead name a whole with parts ("... of the cart")? Nothing moves."""
        save = self.i
        self.i += k
        parent = self.np(allow_of=False)
        self.i = save
        return parent is not None and parent.head is not None and self._has_parts(parent)

    def _has_parts(self, parent: _NP) -> bool:
        """Is ``parent`` (the complement of "the top tray of the Y") a whole that has parts --
        furniture, an appliance, a holder -- rather than contents ("the second spool of
        thread", "the left jar of jam", "the front cup of the tray")? Furniture words, and
        lexicon containers that are no vessel of a quantity ("a box of ...", "a jar of ...")."""
        assert parent.head is not None
        head = parent.head.split()[-1]
        return head in _HAS_PARTS or (self.lex.kind(head) == "container" and head not in V.QUANTITY_NOUNS)

    def _part_words(self, pos_toks: list[Token]) -> bool:
        return any(t.text in _PART_POSITIONS or t.kind == REGION for t in pos_toks)

    def _part(self, np: _NP, pos_toks: list[Token]) -> None:
        """A head that is a part noun: position words before it join the part name and
        leave ``af`` ("the top drawer" -> part "top drawer", category "drawer"). Any noun
        does so with a whole that has parts after it ("the top tray of the cabinet" -> part
        "top tray", category "tray")."""
        last = np.head.split()[-1] if np.head else None
        pos = [t for t in pos_toks if t.text in _PART_POSITIONS or t.kind == REGION]
        if last not in V.PART_NOUNS and not (pos and np.part_of is not None and np.part_of.head is not None
                                             and self._has_parts(np.part_of)
                                             and self.lex.kind(last) in ("container", "support")):
            return
        if not pos and np.part_of is None:
            assert np.head is not None  # its last word is a part noun
            if last in _NAMED_PARTS and " " in np.head and np.head not in self.lex.category_words:
                np.part, np.head = np.head, last  # "the Monday compartment", "the spice drawer": a part, as said
            return
        for t in pos:
            if t.idx in np.af_idx:
                k = np.af_idx.index(t.idx)
                np.af_idx.pop(k)
                np.af.pop(k)
            if t.idx in np.rank_idx:  # "the second shelf" names a part; it is no rank among shelves
                np.rank, np.rank_idx, np.from_end = None, [], False
            np.idx.append(t.idx)
        assert np.head is not None  # its last word is a part noun
        np.part = " ".join([t.text for t in pos] + [np.head])
        np.head = last

    def _table_region(self, np: _NP, pos_toks: list[Token], head_toks: list[Token]) -> None:
        """"the middle of the table", "the back left corner (of the table)", "the left half
        of the table": a table region phrase (category ``table``). "corner" without both a
        side and an end stays unrepresented ("the back corner" -> region back, "corner"
        reported)."""
        words = [t.text for t in pos_toks if t.kind != REGION]
        region = next((t.value for t in pos_toks if t.kind == REGION), None) or _region_name(words)
        last = head_toks[-1].text if head_toks else None
        if region is None or len(head_toks) != 1:
            return
        if _is_table(np.head):
            pass  # "the middle of the table" (partitive "of" skipped)
        elif last in _REGION_NOUNS and np.part_of is not None:
            if not _is_table(np.part_of.head):
                return
            np.idx += np.part_of.all_idx()  # "the back left corner of the table"
            np.part_of = None
            if last == "corner" and "_" not in region:
                np.idx.remove(head_toks[0].idx)
        elif last in _REGION_NOUNS:
            nxt = self.peek()
            np.bare_region = not (nxt is not None and nxt.kind == OF)
            if nxt is not None and nxt.kind == OF:
                save = self.i
                self.i += 1
                parent = self.np(allow_of=False)
                if parent is None or not _is_table(parent.head):
                    self.i = save
                    return
                np.idx += parent.idx
            if last == "corner" and "_" not in region:
                np.idx.remove(head_toks[0].idx)  # "the back corner": which back corner?
        else:
            return
        for t in pos_toks:
            if t.idx in np.af_idx:
                k = np.af_idx.index(t.idx)
                np.af_idx.pop(k)
                np.af.pop(k)
            if t.idx not in np.idx and (t.kind == REGION or t.text in _REGION_WORDS):
                np.idx.append(t.idx)  # ("the upper left corner": "upper" names no region; reported)
        np.head, np.region = "table", region

    def _region_after_head(self, np: _NP) -> bool:
        """"the table center", "the table's left side": region words after a surface noun."""
        words: list[Token] = []
        j = self.i
        while j < len(self.t) and (self.t[j].kind == AF and isinstance(self.t[j].value, str)
                                   or self.t[j].text in _REGION_NOUNS
                                   or (self.t[j].kind == PARTICLE and self.t[j].text == "back"  # "table back side"
                                       and j + 1 < len(self.t) and self.t[j + 1].text in _REGION_NOUNS)):
            words.append(self.t[j])
            j += 1
        region = _region_name([t.text for t in words])
        if region is None:
            return False
        np.region = region
        np.idx += [t.idx for t in words if t.text != "corner" or "_" in region]
        self.i = j
        return True

    def _color_conj(self, first: str, np: _NP) -> str:
        """``yellow and white`` stays one colour value."""
        vals = [first]
        while True:
            a, b, c = self.peek(1), self.peek(2), self.peek(3)
            if a is not None and a.kind == AND and b is not None and b.kind == ADJ and b.value[0] == "color":
                vals.append(b.value[1])
                np.idx.append(b.idx)
                self.i += 2
            elif a is not None and a.kind == AND and b is not None and b.kind == SHADE and c is not None \
                    and c.kind == ADJ and c.value[0] == "color":
                vals.append(c.value[1])  # "blue and light blue"
                np.idx += [b.idx, c.idx]
                self.i += 3
            else:
                break
        return " and ".join(vals)

    def _skip_with(self) -> None:
        """Skip a ``with ...`` phrase ("the mug with the red handle"); its words are not
        represented (they are reported as unparsed). A place on the object's own surface
        continues it ("with the chip on the rim", "with a sticker on the lid")."""
        self.i += 1
        while True:
            while (tok := self.peek()) is not None and (
                    tok.kind in (DET, ADJ, NOUN, WORD, SHADE, NUM, ONE, AND, THAT, UNREP, ME)
                    or (tok.kind == AF and isinstance(tok.value, str) and self.t[self.i - 1].kind == WORD)):
                if tok.kind == AND and not self.at(ADJ, NOUN, WORD, k=1):
                    break
                self.i += 1
            tok = self.peek()
            if tok is None or tok.kind != REL or tok.value.relation not in ("on", "in", "near", "next_to") \
                    or tok.value.dest or tok.value.source:
                return
            j = self.i + 1
            if j < len(self.t) and self.t[j].kind == PRON and self.t[j].text in ("it", "them"):
                self.i = j + 1  # "with cereal in it", "with flowers on it": in / on the object itself
                return
            while j < len(self.t) and self.t[j].kind in (DET, ADJ, SHADE):
                j += 1
            if j >= len(self.t) or self.t[j].text not in _OBJECT_SURFACES:
                return
            self.i = j + 1

    # -- relation chains ------------------------------------------------------------------
    def chain(self, links: list[_Link], af: list[str], cues: list[str], owner: _NP | None = None,
              used: list[int] | None = None) -> None:
        """``{[and] [marker] [not] REL NP}*`` appended to ``links``; anchor-free phrases to
        ``af``. ``owner`` (the phrase the chain describes) takes predicate adjectives ("the
        cup that is red"), exclusions ("that is not red", "except the blue one", "that isn't
        a lemon") and size comparatives ("bigger than the plate" is a link). ``used``
        collects the positions of the words represented at clause level (anchor-free
        words, frame-cue words)."""
        used = used if used is not None else []
        conj = False
        neg: Token | None = None
        but_idx: int | None = None
        #: a relation said before "and" that shares the next relation's landmark ("in front and to
        #: the left of the bowl", "in front of and left of the bowl"): (relation, its word positions)
        shared: tuple[str, list[int]] | None = None
        while (tok := self.peek()) is not None:
            k = tok.kind
            if k == STOP and tok.text in _CLAUSE_SUBJECTS and owner is not None:
                break  # "the plate he left on the chair": a relative clause with a verb of its own (reported)
            if k == STOP and tok.text in _NEGATIONS or (k == STOP and tok.text == "but" and self._neg_ahead(1)):
                if tok.text == "but":
                    but_idx = tok.idx  # "but not the red one"
                    self.i += 1
                    continue
                neg = tok  # the next relation / adjective / phrase is negated
                self.i += 1
                continue
            if k == REL and tok.text == "besides" and owner is not None and not links and self._quantified():
                neg = tok  # "any bowl besides the blue one", "everything besides the apple": except
                self.i += 1
                continue
            if k == STOP and tok.text == "but" and owner is not None and self.at(DET, ADJ, ONE, NOUN, k=1):
                neg = tok  # "any block but the green one"
                self.i += 1
                continue
            if k == DET and tok.text == "other" and (than_tok := self.peek(1)) is not None and than_tok.text == "than":
                neg = tok  # "other than the red one"
                owner_extra = than_tok.idx
                if owner is not None:
                    owner.idx.append(owner_extra)
                self.i += 2
                continue
            if neg is not None and owner is not None and k == OF and (a1 := self.peek(1)) is not None \
                    and a1.kind == ADJ and a1.value[0] in ("material", "color") \
                    and (self.peek(2) is None or self.at(PUNCT, AND, SEQ, FILLER, VERB, k=2)):
                # "the jug of metal, not of wood": the material (colour) said with "of", excluded
                owner.exclude.append(_NP(attrs={a1.value[0]: a1.value[1]}, idx=[neg.idx, tok.idx, a1.idx]))
                neg = None
                self.i += 2
                continue
            if neg is not None and owner is not None and k in (ADJ, DET, NOUN, WORD, ONE, SHADE, THAT) \
                    and not self._rel_ahead(0) and not self._bare_predicate(neg):
                save = self.i
                if k == ADJ and tok.text in _SIZE_COMPARATIVE:
                    pass  # "not bigger than": handled as a negated relation below
                else:
                    ex = self.np()
                    if ex is not None and ex.one and ex.head is None and not ex.attrs and not ex.exclude \
                            and ex.rank is None and not ex.af and not ex.other and self._rel_ahead(0) \
                            and next((t.kind for t in self.t[self.i:] if t.kind not in (MARKER, DET, THAT)), None) == REL \
                            and not self._unsaid_one_before_destination(save):
                        # "any spoon except the one in the cup": the relation after "one" is negated (a side,
                        # "except the one on the left", has no negated form: it stays reported)
                        continue
                    if ex is not None and (ex.head is not None or ex.attrs) and not ex.pron \
                            and ex.head not in _POSSESSIVE_PRONOUNS and not (ex.head == "other" and ex.plural) \
                            and not (  # ("apart from the others": no category "other" to exclude; reported)
                                ex.head is not None and " " not in ex.head and ex.head.endswith("ing")
                                and ex.head not in self.lex.category_words and not ex.det
                                and self.at(DET, PRON, THAT, REL)):  # "not touching the plate": a verb, no object
                        ex.idx.append(neg.idx)
                        if but_idx is not None:
                            ex.idx.append(but_idx)
                            but_idx = None
                        last_np = links[-1].nps[-1] if links else None
                        if last_np is not None and ex.head is not None and ex.head == last_np.head \
                                and ex.head != owner.head:
                            last_np.exclude.append(ex)  # "on the plate but not the red plate"
                        else:
                            owner.exclude.append(ex)
                        nxt = self.peek()
                        if nxt is not None and nxt.kind == STOP and nxt.text in ("or", "nor") \
                                and self.at(ADJ, DET, NOUN, ONE, k=1):
                            neg = nxt  # "that isn't blue or green": both excluded
                            self.i += 1
                        elif nxt is not None and nxt.kind == AND and (n2 := self.peek(1)) is not None \
                                and n2.kind == STOP and n2.text in ("not", "nor") and self.at(ADJ, DET, NOUN, ONE, k=2):
                            neg = n2  # "the cup that is not red and not blue": both excluded
                            self.i += 2
                        else:
                            neg = None
                        rel_tok = self.peek()
                        if rel_tok is not None and rel_tok.kind == REL and not self.placing and (ex.head or ex.one) \
                                and not (isinstance(rel_tok.value, V.RelSpec) and rel_tok.value.dest):
                            # "any dessert except the pudding on the tray": the relation describes the
                            # excluded object, which an exclusion cannot carry: reported, never the target's
                            self.i += 1
                            self.skip(MARKER)
                            self.np()
                        continue
                    if ex is not None and ex.one and not ex.pron and self._unsaid_one_before_destination(save):
                        neg = None  # "all parcels except the damaged one to the bin": the negated phrase
                        continue  # is skipped (its words reported); the destination after it is no negated one
                    self.i = save
            if k == ADJ and tok.text in _SIZE_COMPARATIVE and self.text_at(1) == "than":
                comparative = _SIZE_COMPARATIVE[tok.text]
                spec = V.RelSpec(relation=comparative)
                marked = self.i > 0 and self.t[self.i - 1].kind in (MARKER, THAT, STOP)  # "that is bigger than"
                self.i += 2
                first = self.np()
                if first is None or first.head is None and not first.one:
                    continue
                attach = "target" if not links else ("conj" if conj else "prev")
                conj = False
                link = _Link(comparative, [first], attach, spec, idx=[tok.idx, self._than_idx(tok)], marked=marked)
                if neg is not None:
                    link.negated = True
                    link.idx.append(neg.idx)
                    neg = None
                links.append(link)
                continue
            if k == DET and tok.text == "the" and owner is not None and self.i > 0 \
                    and self.t[self.i - 1].kind in (MARKER, THAT) \
                    and self.text_at(1) in _SIZE_SUPERLATIVE and not self.at(NOUN, k=2):
                self.i += 1  # "the bowl which is the biggest"
                continue
            after_head = self.i > 0 and self.t[self.i - 1].idx in owner.idx and not links \
                and (self.peek(1) is None or self.at(PUNCT, AND, SEQ, FILLER, k=1)) if owner is not None else False
            if k == ADJ and owner is not None and self.i > 0 and (self.t[self.i - 1].kind in (MARKER, THAT) or (
                    self.i > 1 and self.t[self.i - 1].text == "the" and self.t[self.i - 2].kind in (MARKER, THAT))
                    or (after_head and tok.text in _SIZE_COMPARATIVE and not owner.af)) \
                    and neg is None and (tok.text in _SIZE_SUPERLATIVE or (
                        tok.text in _SIZE_COMPARATIVE and self.text_at(1) != "than")):
                # "whichever of the two bottles is taller", "the bowl that is the biggest": ranks the set
                owner.af.append(_SIZE_SUPERLATIVE.get(tok.text) or _COMPARATIVE_SUPERLATIVE[_SIZE_COMPARATIVE[tok.text]])
                owner.af_idx.append(tok.idx)
                self.i += 1
                continue
            if k == ADJ and owner is not None and self.i > 0 and self.t[self.i - 1].kind in (MARKER, STOP, THAT) \
                    and tok.value[0] in ("color", "size", "material") \
                    and not (self.t[self.i - 1].text == "as" and self.text_at(1) == "as"):  # "as big as the bowl"
                key, val = tok.value  # "the cup that is red": a predicate adjective
                self.i += 1
                if neg is not None:
                    owner.exclude.append(_NP(attrs={key: val}, idx=[tok.idx, neg.idx]))
                    nxt = self.peek()
                    if nxt is not None and nxt.kind == STOP and nxt.text in ("or", "nor"):
                        neg = nxt
                        self.i += 1
                    elif nxt is not None and nxt.kind == AND and (n2 := self.peek(1)) is not None \
                            and n2.kind == STOP and n2.text in ("not", "nor") and self.at(ADJ, k=2):
                        neg = n2  # "the cup that is not red and not blue": both excluded
                        self.i += 2
                    else:
                        neg = None
                else:
                    owner.attrs.setdefault(key, val)
                    owner.idx.append(tok.idx)
                continue
            if k == UNREP and tok.text in _VAGUE_HEDGES.values() and self.at(AF, k=1) \
                    and not (self.placing and not links):
                self.i += 2  # "the jar kind of in the middle": a hedged side is not the side (reported)
                continue
            if k == UNREP and (tok.text in _HEDGES or tok.text in _VAGUE_HEDGES.values()) \
                    and (rel_tok := self.peek(1)) is not None and rel_tok.kind == REL \
                    and not (self.placing and not links) and not rel_tok.value.dest:
                if tok.text in _PARTIAL_HEDGES and rel_tok.value.relation in ("in", "on") and not rel_tok.value.source:
                    save = self.i
                    self.i += 2
                    self.skip(MARKER)
                    obj = self.np()
                    self.i = save + 1
                    if obj is not None and obj.head is not None and not obj.pron and obj.head not in _REGION_NOUNS \
                            and obj.head not in V.SURFACE_NOUNS and not _is_table(obj.head):
                        continue  # "halfway in the jar": it is in the jar, partly (the hedge is reported)
                    self.i = save
                self.i += 2  # "halfway off the edge": a hedged relation is not the relation (reported)
                self.skip(MARKER)
                self.np()
                continue
            if k == STOP and tok.text == "than":
                break  # "closer to the bowl than to the plate": a comparison the program cannot carry
            if k == DET and owner is not None and owner.rank is None and not links \
                    and self.at(ORD, k=1) and self.i > 0 \
                    and self.t[self.i - 1].kind in (MARKER, THAT):
                self.i += 1  # "that's the third from the left"
                continue
            before = [t.kind for t in self.t[max(0, self.i - 3):self.i] if t.kind != FILLER][-2:]
            if k == ADJ and tok.text in _SIZE_SUPERLATIVE and owner is not None and owner.rank is not None \
                    and not owner.from_end and not owner.af and self.i > 0 and self.t[self.i - 1].idx in owner.rank_idx:
                owner.af.append(_SIZE_SUPERLATIVE[tok.text])  # "the vase second tallest": the rank is its
                owner.af_idx.append(tok.idx)
                self.i += 1
                continue
            graded = (sup_tok := self.peek(1)) is not None and sup_tok.kind == ADJ and sup_tok.text in _SIZE_SUPERLATIVE
            if k == ORD and owner is not None and owner.rank is None and not links and before and (
                    before[-1] in (MARKER, THAT, STOP) or before[-2:] in ([MARKER, DET], [THAT, DET])
                    or _side_ahead(self.t, self.i + 1) or isinstance(tok.value, int) or graded):  # "cup number two, left"
                if neg is None:
                    self._ordinal(owner, tok)  # "the cup that is second from the right"
                    if graded and sup_tok is not None and not owner.from_end:
                        # "the vase second tallest", "the bowl that is third smallest": a ranked size superlative
                        owner.af.append(_SIZE_SUPERLATIVE[sup_tok.text])
                        owner.af_idx.append(sup_tok.idx)
                        self.i += 1
                # ("not second from the left": no negated rank; the negation stays for the end it names)
                self.i += 1
                continue
            if k in (MARKER, FILLER, PARTICLE, STOP, SHADE, POSS, UNREP) or (k == THAT and self._rel_ahead(1)) \
                    or (k == DET and self._rel_ahead(1)) or k == ME:
                self.i += 1
                continue
            if k == AND and self._rel_ahead(1):
                conj = True
                self.i += 1
                continue
            if k == AND and links and self.at(*_NP_START, k=1) and not self.at(PRON, k=1):
                save = self.i
                self.i += 1
                extra = self.np()
                after = self.peek()
                if extra is not None and extra.head is not None and links[-1].relation != "between" \
                        and not (after is not None and after.kind in (PRON, DET) and not extra.attrs):
                    prev = links[-1]  # "near the lemon and the lime"
                    links.append(_Link(prev.relation, [extra], "conj", prev.spec, marked=prev.marked,
                                       idx=list(prev.idx), negated=prev.negated))
                    continue
                self.i = save
                break
            if k == AF and isinstance(tok.value, str) and tok.text in ("left", "right") and owner is not None \
                    and not links and self.i > 0 and self.t[self.i - 1].kind in (MARKER, THAT) \
                    and (self.peek(1) is None or self.at(PUNCT, AND, SEQ, k=1)):
                self.i += 1  # "the cup that's left": the remaining one or the one on the left? (reported)
                continue
            if k == AF and isinstance(tok.value, str) and neg is not None and neg.text != "but":
                neg = None  # "the cup not on the left": no negated side in a program; "not" and the side
                self.i += 1  # words stay unrepresented (reported), never the side alone
                continue
            if k == AF and isinstance(tok.value, str):
                nxt = self.peek(1)
                if tok.text in ("right", "just") and nxt is not None and nxt.kind in (REL, AF):
                    used.append(tok.idx)
                    self.i += 1  # "right next to": intensifier
                    continue
                side = nxt is not None and nxt.kind in (WORD, NOUN) and nxt.text in ("side", "end", "edge", "hand") \
                    and tok.value in _SIDE_AF  # "from the robot's right side"
                if owner is not None and not links and not owner.pron and owner.ref is None:
                    owner.af.append(tok.value)
                    owner.af_idx.append(tok.idx)
                    if side and nxt is not None:  # (side implies nxt)
                        owner.af.append(tok.value)
                        owner.af_idx.append(nxt.idx)
                else:
                    af.append(tok.value)
                    used.append(tok.idx)
                    if side and nxt is not None:  # (side implies nxt)
                        used.append(nxt.idx)
                self.i += 2 if side else 1
                continue
            if k == ITS:  # "to its right": relative to the previous destination / referent
                self.i += 1
                attach = "target" if not links else ("conj" if conj else "prev")
                conj = False
                links.append(_Link(tok.value, [_NP(ref="destination", idx=[tok.idx])], attach,
                                   V.RelSpec(relation=tok.value), idx=[tok.idx]))
                continue
            if k == AF:  # anchor-free phrase (RelSpec)
                spec = tok.value
                # a str-valued AF token was handled just above; an anchor-free RelSpec names its
                # constraint (tests/test_typecheck.py checks that of lexicon.REL_PATTERNS)
                assert isinstance(spec, V.RelSpec) and spec.af is not None
                self.i += 1
                if self.placing and tok.text.split()[0] in ("more", "further", "farther"):
                    continue  # "put the cup further left": a move from where it is, not carried (reported)
                if neg is not None and not spec.drops_object:
                    neg = None  # "the cup not in the middle": no negated anchor-free constraint (reported)
                    continue
                if spec.af in _AF_TO_REL and not spec.drops_object and not spec.frame and self.at(AND) \
                        and tok.text.startswith(("in front", "to the", "in back", "behind")) \
                        and (r2 := self.peek(1)) is not None and r2.kind == REL and isinstance(r2.value, V.RelSpec) \
                        and r2.value.relation in DIRECTIONAL:
                    shared = (_AF_TO_REL[spec.af], [tok.idx, self.t[self.i].idx])  # "in front and to the left of"
                    self.i += 1
                    continue
                af_neg, neg = neg, None  # "not in the middle of the table": a negated region anchor
                if spec.drops_object and spec.af == "middle" and owner is not None and af_neg is None \
                        and self._comparison_set(owner, 0):
                    owner.af.append(spec.af)  # "the goblet in the middle of the three": the set it ranks
                    owner.af_idx.append(tok.idx)
                    continue
                if spec.drops_object:
                    save = self.i
                    first = self.np()
                    if first is not None and self.at(AND):
                        self.i += 1
                        second = self.np()
                        if second is not None and first.head and second.head:
                            # "in the middle of the bowl and the plate": between
                            links.append(_Link("between", [first, second], "conj" if conj or links else "target",
                                               V.RelSpec(relation="between"), idx=[tok.idx]))
                            continue
                        self.i = save
                        first = self.np()
                    if first is not None and spec.af in ("middle", "center") and first.count == 2 \
                            and first.head is not None and not first.pron and not _is_table(first.head):
                        first.count = None  # "the cup in the middle of the two plates": between them
                        links.append(_Link("between", [first, first], "conj" if conj or links else "target",
                                           V.RelSpec(relation="between"), idx=[tok.idx]))
                        continue
                    if first is not None and spec.af == "middle" and owner is not None and not links \
                            and owner.head is not None:
                        set_end, self.i = self.i, save  # "the jar in the middle of the blue ones": its set
                        if self._attribute_set(owner, owner.head, 0):
                            owner.af.append(spec.af)
                            owner.af_idx.append(tok.idx)
                            continue
                        self.i = set_end
                    if first is None:
                        self.i = save
                    elif first.head is not None and not first.pron:
                        if _is_table(first.head) or (first.head in _BAR_SURFACES and not first.attrs):
                            first.head = "table" if first.head in _BAR_SURFACES else first.head
                            first.region = first.region or _region_name([spec.af])
                            self._region(first, links, conj, [tok.idx], used)
                            self._negate(links, af_neg)
                            continue
                        self._region(first, links, conj, [tok.idx], used)
                        self._negate(links, af_neg)
                if af_neg is not None:
                    continue  # a negated anchor-free constraint is not carried (reported)
                if links and not conj and not self.placing and self.i >= 2 \
                        and self.t[self.i - 2].kind in (MARKER, THAT):
                    # "the block closest to the orange block that is closest to you": a relative clause
                    # after a landmark is the landmark's own extreme, which an anchor cannot carry (reported),
                    # never the target's
                    continue
                surface_idx: list[int] = []
                if not spec.drops_object and spec.af in _SIDE_AF and self.at(OF) and not self.placing:
                    save = self.i
                    self.i += 1
                    surf = self.np(allow_of=False)
                    if surf is not None and _is_table(surf.head) and not surf.attrs and surf.region is None:
                        surface_idx = surf.idx  # "the bowl closest to the front of the table": the front, restated
                    else:
                        self.i = save
                if spec.frame:
                    cues.append(spec.frame)
                if owner is not None and not links and not owner.pron and owner.ref is None:
                    owner.af_idx.extend(surface_idx)
                    owner.af.append(spec.af)  # "the black bowl at the front (on the ...)": the target's
                    owner.af_idx.append(tok.idx)
                    owner.phrase_af.append(spec.af)
                else:
                    af.append(spec.af)
                    used.append(tok.idx)
                    used.extend(surface_idx)
                continue
            if k == WITH:
                self._skip_with()
                continue
            if k != REL:
                break
            spec = tok.value
            marked = self.i > 0 and self.t[self.i - 1].kind in (MARKER, THAT, STOP)
            self.i += 1
            attach = "target" if not links else ("conj" if conj else "prev")
            conj = False
            self.skip(MARKER)
            nxt_tok = self.peek()
            if nxt_tok is not None and nxt_tok.kind == ME and tok.text in ("to", "over to", "back to") \
                    and spec.dest and not (owner is not None and owner.sup and not links):
                # ("the nearest cup to me": the landmark of the superlative, the speaker's frame)
                used += [tok.idx, nxt_tok.idx]
                self.i += 1  # "bring the cup to me": the recipient of a giving verb, not a place
                continue
            if nxt_tok is not None and spec.relation in _SELF_RELATIONS and neg is not None and (
                    nxt_tok.kind == ME or (nxt_tok.kind == FILLER and nxt_tok.text in _ADDRESSEE)):
                neg = None  # "the cup not nearest to me": no negated anchor-free constraint (reported)
                self.i += 1
                continue
            if nxt_tok is not None and spec.relation in _SELF_RELATIONS and (
                    nxt_tok.kind == ME or (nxt_tok.kind == FILLER and nxt_tok.text in _ADDRESSEE)) \
                    and links and not conj and marked and not self.placing:
                self.i += 1  # "... the bowl that is nearest to me": the anchor's own extreme (reported)
                continue
            if nxt_tok is not None and spec.relation in _SELF_RELATIONS and (
                    nxt_tok.kind == ME or (nxt_tok.kind == FILLER and nxt_tok.text in _ADDRESSEE)):
                viewer = "user" if nxt_tok.kind == ME else "robot"
                used += [tok.idx, nxt_tok.idx]
                self.i += 1  # "(that is) closest to me" / "the nearest cup to you": the viewer
                far = owner is not None and owner.sup == "farthest_from" and not links  # "the farthest cup to me"
                af.append("backmost" if far else _SELF_RELATIONS[spec.relation])
                cues.append(viewer)
                continue
            if spec.relation == "between" and owner is not None and not links and neg is None \
                    and not self.placing and self._others_set(owner):
                if "middle" not in owner.af:  # "the pear between the other two": the middle one of them
                    owner.af.append("middle")
                    owner.af_idx.append(tok.idx)
                else:
                    owner.idx.append(tok.idx)  # "the middle jar, the one between the others": restated
                continue
            first = self.np()
            if first is None and spec.relation in DIRECTIONAL and self.at(AND) \
                    and (r2 := self.peek(1)) is not None and r2.kind == REL and isinstance(r2.value, V.RelSpec) \
                    and r2.value.relation in DIRECTIONAL:
                shared = (spec.relation, [tok.idx, self.t[self.i].idx])  # "in front of and left of the bowl"
                self.i += 1
                continue
            det = 1 if self.at(DET) and self.text_at() == "the" else 0
            if first is None and spec.relation in ("closest_to", "farthest_from") and neg is None \
                    and (r2 := self.peek(det)) is not None and r2.kind == REL and isinstance(r2.value, V.RelSpec) \
                    and r2.value.relation in _AF_REL_SIDES and (det or r2.text.startswith("the ")) \
                    and r2.text.endswith(" of"):
                save = self.i
                self.i += 1 + det
                surface = self.np(allow_of=False)
                if surface is not None and _is_table(surface.head) and not surface.attrs \
                        and not (self.placing and not links):
                    # "the cup farthest from the left side of the table": the extreme away from (toward)
                    # that side, as "the plate nearest the front edge"
                    end = _AF_REL_SIDES[r2.value.relation]
                    end = end if spec.relation == "closest_to" else _OPPOSITE_END[end]
                    if owner is not None and not links and not owner.pron and owner.ref is None:
                        owner.af.append(end)
                        owner.af_idx.extend([tok.idx, r2.idx] + surface.idx)
                    else:
                        af.append(end)
                        used.extend([tok.idx, r2.idx] + surface.idx)
                    continue
                self.i = save
            if first is None:
                if self.at(AF) and spec.source:
                    used.append(tok.idx)  # "from your right": the anchor-free phrase follows
                elif tok.text in _STRANDED and (self.peek() is None or self.at(PUNCT, AND, SEQ, FILLER)) \
                        and self.i >= 2 and (self.t[self.i - 2].kind == PRON or (
                            owner is not None and owner.det and self.t[self.i - 2].idx in owner.idx)):
                    used.append(tok.idx)  # "pass the salt over", "hand it over": a particle of the verb
                elif (spec.dest or spec.source) and self._rel_ahead(0):
                    used.append(tok.idx)  # "across to the right side of the counter": the phrase after says where
                    # (a source alike: "from the right side of the counter", "from next to the bowl")
                elif spec.relation in ("in", "on") and not spec.source and (
                        self.peek() is None or self.at(PUNCT, AND, SEQ, FILLER)):
                    self.stranded.append(tok)  # "... and the pencil also inside": the same destination?
                log.debug("relation %r without an object", tok.text)
                continue
            lidx = [tok.idx] + ([neg.idx] if neg is not None else [])
            negated = neg is not None
            neg = None
            if spec.relation == "between":
                second = None
                if self.at(AND):
                    self.i += 1
                    second = self.np()
                if second is None and first.plural and first.head is not None:
                    if first.count == 2:
                        first.count = None
                    links.append(_Link("between", [first, first], attach, spec, idx=lidx,
                                       negated=negated))  # "between the two cups"
                elif second is None or second.pron or first.pron:
                    links.append(_Link("near", [first], attach, spec, idx=[]))
                else:
                    links.append(_Link("between", [first, second], attach, spec, idx=lidx, negated=negated))
                self._frame(spec, cues, used, tok)
                continue
            if first.pron and spec.relation not in (None, "between"):
                links.append(_Link(self._resolve(spec, first), [first], attach, spec, marked=marked, idx=lidx,
                                   negated=negated))
                self._frame(spec, cues, used, tok)
                continue  # "next to it": resolved to the previous target when primitives are built
            if first.head in ("side", "hand side") and first.af and all(a in _SIDE_AF for a in first.af) and not first.attrs \
                    and first.region is None and first.part is None and first.rank is None and not first.plural:
                # "the third tin from the left hand side": "left hand" is the end, "side" says
                # nothing more, as in "from the left side"
                first.af_idx = first.af_idx + first.idx
                first.head = None
            if negated and (first.pron or (first.head is None and not first.one)) and not (
                    first.pron and spec.relation not in (None, "between")):
                continue  # "not on the left", "not from the right": no negated side (reported)
            if first.pron or (first.head is None and not first.one):
                host = links[-1].nps[-1] if links and not links[-1].nps[-1].pron else owner
                if first.af and host is not None and spec.source and host.ref is None:
                    ends = first.af
                    if host.from_end and host.rank is not None:
                        # "the second to last cup from the left": counted from the left, the
                        # second to last is the second from the right
                        ends = [_OPPOSITE_END.get(r, r) for r in ends]
                        host.from_end = False
                    host.af.extend(ends)  # "the second cup from the left": the end of that phrase
                    host.af_idx.extend(first.af_idx + [tok.idx])
                    if (side_tok := self.peek()) is not None and side_tok.text in ("side", "end", "edge", "hand") \
                            and side_tok.kind in (WORD, NOUN):
                        host.af_idx.append(side_tok.idx)  # "from the robot's right side"
                        host.af.append(ends[-1])
                        self.i += 1
                        if side_tok.text == "hand" and (s2 := self.peek()) is not None and s2.text == "side" \
                                and s2.kind in (WORD, NOUN):
                            host.af_idx.append(s2.idx)  # "from the left hand side"
                            host.af.append(ends[-1])
                            self.i += 1
                    self._frame(spec, cues, used, tok)
                elif first.af and spec.relation in DIRECTIONAL + ("between",):
                    pass  # "the one just right of the middle": a landmark named by its place alone (reported)
                elif first.af:
                    af.extend(first.af)  # "the cup on the left"
                    used += first.af_idx + [tok.idx]
                    self._frame(spec, cues, used, tok)
                continue
            host = links[-1].nps[-1] if links and not links[-1].nps[-1].pron else owner
            if negated and (first.head in _POSITION_NOUNS or first.head == "end" or first.bare_region
                            or first.head in V.GROUP_NOUNS or (first.head in V.SURFACE_NOUNS
                                                               and not _is_table(first.head))):
                continue  # "not in second position", "not at the end of the row": not carried (reported)
            if first.head in _POSITION_NOUNS and not first.attrs and not first.af and first.part_of is None \
                    and not spec.source and spec.relation in ("in", "near", "on") and host is not None \
                    and host.rank is None and host.ref is None and not host.pron:
                # "the cup in (the) second position (from the left)", "the mug at position 3": the rank
                rank, ridx = first.rank, list(first.rank_idx)
                j = self.i
                while j < len(self.t) and self.t[j].kind == FILLER and self.t[j].text in ("number", "no", "num", "nr"):
                    j += 1  # "in position number three"
                num = self.t[j] if j < len(self.t) else None
                if rank is None and num is not None and (
                        (num.kind == ORD and isinstance(num.value, int)) or (num.kind in (NUM, ONE) and (
                            num.text.isdigit() or num.text in _NUMBER_VALUE or num.text == "one"))):
                    rank = num.value if num.kind == ORD else (
                        int(num.text) if num.text.isdigit() else _NUMBER_VALUE.get(num.text, 1))
                    ridx += [t.idx for t in self.t[self.i:j + 1]]
                    self.i = j + 1
                if rank is not None and rank >= 1:
                    host.rank, host.from_end = rank, first.from_end
                    host.rank_idx += ridx + first.idx + [tok.idx]
                    continue
                if rank is None and first.head == "position":
                    continue  # "put the cup in position": no place the program can carry (reported)
            if spec.source and first.head == "end" and not first.attrs and not first.af and first.rank is None \
                    and first.part_of is None and host is not None and host.rank is not None \
                    and host.ref is None and not host.from_end and not any(r in _SIDE_AF for r in host.af):
                # "the second cup from the end": an end not named, counted from the end (rank k of last)
                host.from_end = True
                host.rank_idx.extend(first.idx + [tok.idx])
                continue
            if spec.source and first.bare_region and first.region in _REGION_AF and host is not None \
                    and host.rank is not None and host.ref is None and not any(r in _SIDE_AF for r in host.af):
                # "the cup which is second from the left side": the end the ordinal counts from
                end = _REGION_AF[first.region]
                if host.from_end:
                    end, host.from_end = _OPPOSITE_END[end], False
                host.af.append(end)
                host.af_idx.extend(first.idx + [tok.idx])
                self._frame(spec, cues, used, tok)
                continue
            if first.head in _REGION_NOUNS and first.region is None and first.part is None:
                if first.its is not None and first.head in ("side", "end", "edge") and not first.attrs:
                    # "... and the fork on its other side": beside the previous destination; what
                    # "other side" adds is reported
                    links.append(_Link("next_to", [_NP(ref="destination", idx=[first.its])], attach,
                                       V.RelSpec(relation="next_to"), idx=lidx, negated=negated))
                    continue
                if self.at(OF) and (
                        spec.by_kind or spec.relation in ("on", "in", "near")):
                    save = self.i
                    self.i += 1
                    surface = self.np(allow_of=False)
                    if surface is not None and _is_table(surface.head):
                        # "in the corner of the table": on the table; which corner is reported
                        surface.head = "table"
                        links.append(_Link("on", [surface], attach, V.RelSpec(relation="on", by_kind=True),
                                           idx=lidx, negated=negated))
                        continue
                    self.i = save
                continue  # "on its other side", "at the edge": a place on something unnamed (reported)
            others = first.head == "other" and first.plural and not first.one  # "behind the others"
            if (first.head in V.GROUP_NOUNS or others) and not first.attrs:
                used.append(tok.idx)  # "the last cup in the row": the row is reported, not an anchor
                if spec.relation in ("left_of", "right_of") or (spec.relation in ("behind", "in_front_of")
                                                                  and ("end" in tok.text.split() or others)):
                    # "the apple at the left end of the row", "at the far end of the line": the end of
                    # the group is the phrase's extreme, in its own frame
                    af.append({"left_of": "leftmost", "right_of": "rightmost", "behind": "backmost",
                               "in_front_of": "frontmost"}[spec.relation])
                    self._frame(spec, cues, used, tok)
                continue
            relation = self._resolve(spec, first)
            if tok.text == "at" and self.placing and not links and not marked and not negated:
                # "set the jug at the tray": a place's destination said with a loose "at" is read by the
                # landmark's kind like "to" (on a support, in a container; else near)
                relation = self._resolve(V.RelSpec(relation="near", by_kind=True), first)
            if relation == "near" and tok.text in _NEARER and not (self.placing and not links and not marked):
                relation = "closest_to"  # "the bowl nearer to the plate": the one of them closer to it
            if relation in _AF_REL_SIDES and self.placing and not links and not negated \
                    and tok.text.startswith("on the ") and isinstance(first.count, int) and first.head is not None:
                # "put the cup on the left of the two plates": on the left one of them (a place's
                # anchor-free side qualifies its destination), never left of both
                first.count = None
                links.append(_Link(self._resolve(V.RelSpec(relation="on", by_kind=True), first), [first], attach,
                                   V.RelSpec(relation="on", by_kind=True), marked=marked, idx=lidx))
                af.append(_AF_REL_SIDES[relation])
                self._frame(spec, cues, used, tok)
                continue
            if relation == "near" and spec.source and owner is not None and owner.rank is not None \
                    and not owner.from_end and not owner.af and owner.sup is None and not links and not negated \
                    and first.head is not None and not first.pron and first.region is None:
                # "the second book from the window": counted from a landmark that holds nothing, the
                # rank is the distance's ("from the sink / the shelf" stays a source: where it is)
                link = _Link("closest_to", [first], attach, V.RelSpec(relation="closest_to"), marked=marked,
                             idx=lidx + owner.rank_idx, rank=owner.rank)
                owner.rank, owner.rank_idx = None, []
                links.append(link)
                self._frame(spec, cues, used, tok)
                continue
            if relation in ("closest_to", "farthest_from") and _is_table(first.head) and first.region in _REGION_AF \
                    and not first.attrs and not negated and not (self.placing and not links and not marked):
                # "the plate nearest the front edge", "the cup farthest from the left side of the table": the
                # extreme toward (or away from) that side, as "the frontmost plate"
                end = _REGION_AF[first.region]
                end = end if relation == "closest_to" else _OPPOSITE_END[end]
                if owner is not None and not links and not owner.pron and owner.ref is None:
                    owner.af.append(end)
                    owner.af_idx.extend(first.idx + lidx)
                else:
                    af.append(end)
                    used.extend(first.idx + lidx)
                self._frame(spec, cues, used, tok)
                continue
            if relation in DIRECTIONAL and not first.attrs and (_is_table(first.head) or (
                    first.head in _BAR_SURFACES and tok.text.split()[0] in ("at", "on", "to", "in", "towards")
                    and tok.text.split()[-1] == "of")):
                # "on the left side of the table", "on the right end of the island": the work surface's region
                first.head = "table" if first.head in _BAR_SURFACES else first.head
                first.region = first.region or {"left_of": "left", "right_of": "right", "in_front_of": "front",
                                                 "behind": "back"}[relation]
                self._region(first, links, conj, lidx, used)
                if negated:
                    links[-1].negated = True  # "the bowl that is not on the left side of the table"
                self._frame(spec, cues, used, tok)
                continue
            if relation in DIRECTIONAL and first.head in V.SURFACE_NOUNS and not first.attrs:
                af.append({"left_of": "leftmost", "right_of": "rightmost", "in_front_of": "frontmost",
                           "behind": "backmost"}[relation])  # "the left of the row" (the row is reported)
                used.append(tok.idx)
                self._frame(spec, cues, used, tok)
                self._region(first, links, conj, [], used)
                continue
            if _is_table(first.head) and first.region is not None and not spec.source:
                relation = "on"  # "at the table center"
            link = _Link(relation, [first], attach, spec, marked=marked, idx=lidx, negated=negated)
            if relation in SUPERLATIVE and owner is not None and owner.rank is not None and not owner.from_end \
                    and not links and not any(r in _SIDE_AF for r in owner.af):
                # "the bottle that is second nearest to the sink": the rank is the superlative's
                link.rank, owner.rank = owner.rank, None
                link.idx += owner.rank_idx
            links.append(link)
            if shared is not None and relation in DIRECTIONAL and not negated:
                # the relation said first holds of the same landmark ("conj": relates as the link above)
                links.append(_Link(shared[0], [first], "conj", V.RelSpec(relation=shared[0]), idx=shared[1]))
            shared = None
            self._frame(spec, cues, used, tok)

    def _unsaid_one_before_destination(self, start: int) -> bool:
        """Did the negated "the ... one" just read (from ``start``) hold a modifier the program
        cannot carry, with a destination after it ("all parcels except the damaged one to the
        bin")? Then the destination is the place's, never a negated relation of the excluded
        one; the modifier is reported."""
        rel = self.peek()
        words = [t for t in self.t[start:self.i] if t.kind not in (DET, ONE)]
        return bool(words) and rel is not None and rel.kind == REL and isinstance(rel.value, V.RelSpec) \
            and (rel.value.dest or (self.placing and rel.value.relation in ("in", "on") and not rel.value.source))

    def _quantified(self) -> bool:
        """Was the phrase before the cursor said with a free-choice or universal quantifier
        ("any bowl", "all the cups", "every plate", "everything")? After one, "besides"
        excludes; elsewhere it is the common spelling of "beside" ("the mug besides the kettle")."""
        j = self.i - 1
        while j >= 0 and self.t[j].kind in (NOUN, WORD, ADJ, SHADE, DET, ONE, NUM):
            if self.t[j].text in ("any", "every", "each", "all", "anything", "everything", "anyone", "whichever"):
                return True
            j -= 1
        return False

    def _bare_predicate(self, neg: Token) -> bool:
        """Is the word at the cursor a bare predicate adjective negated by ``neg`` ("the cup
        that isn't plastic", "the knife that is not sharp"), not the head of an excluded
        phrase ("that isn't a lemon", "that are not lemons")? A colour / size / material word
        is then an excluded attribute (never a category "plastic"); an unknown word is a
        quality the program cannot carry (reported, never an excluded category "sharp")."""
        tok = self.peek()
        if tok is None or self.i < 2 or self.t[self.i - 1] is not neg or self.t[self.i - 2].kind not in (MARKER, THAT):
            return False
        if self.at(NOUN, WORD, ONE, ADJ, SHADE, k=1):
            return False  # "that is not plastic wrap", "that isn't red plastic": a phrase follows
        if tok.kind == ADJ:
            return tok.value[0] in ("color", "size", "material")
        return tok.kind == WORD and tok.text not in self.lex.category_words \
            and self.lex.singular(tok.text) not in self.lex.category_words

    def _negate(self, links: list[_Link], neg: Token | None) -> None:
        """A pending negation ("not in the middle of the table") negates the link just made."""
        if neg is not None and links:
            links[-1].negated = True
            links[-1].idx.append(neg.idx)

    def _frame(self, spec: V.RelSpec, cues: list[str], used: list[int], tok: Token) -> None:
        if spec.frame:
            cues.append(spec.frame)

    def _than_idx(self, tok: Token) -> int:
        j = self.i - 1
        while j >= 0 and self.t[j].text != "than":
            j -= 1
        return self.t[j].idx if j >= 0 else tok.idx

    def _neg_ahead(self, k: int) -> bool:
        tok = self.peek(k)
        return tok is not None and tok.kind == STOP and tok.text in _NEGATIONS

    def _region(self, np: _NP, links: list[_Link], conj: bool, idx: list[int], used: list[int]) -> None:
        """The object of a region phrase ("the left side of the table", "the middle of the
        tray"): a table region anchor (relation ``on``) when it is the work surface, else
        an in/on/near anchor."""
        attach = "target" if not links else ("conj" if conj else "prev")
        by_kind = V.RelSpec(relation="on", by_kind=True)
        if _is_table(np.head):
            if np.region is None:
                np.region = "center"
            np.head = "table"
            links.append(_Link("on", [np], attach, by_kind, idx=idx))
        elif np.head in V.GROUP_NOUNS or np.head == "other":
            pass  # "in the middle of the others": a group is no anchor, never a destination (reported)
        elif np.head in V.SURFACE_NOUNS:
            links.append(_Link("on", [np], attach, by_kind, surface=True))
        else:
            links.append(_Link(self._resolve(V.RelSpec(relation="near", by_kind=True), np), [np], attach, by_kind,
                               idx=idx))


    def _rel_ahead(self, k: int) -> bool:
        tok = self.peek(k)
        while tok is not None and tok.kind in (MARKER, DET, THAT):
            k += 1
            tok = self.peek(k)
        return tok is not None and tok.kind in (REL, AF, ITS) and not (tok.kind == AF and tok.text in _DIR_WORDS
                                                                  and tok.text not in ("right", "left"))

    def _resolve(self, spec: V.RelSpec, np: _NP) -> str:
        if spec.by_kind:
            if self.lex.is_container(np.head) or np.head in _HOLDING_PARTS:
                return "in"
            if self.lex.is_support(np.head) or _is_table(np.head):
                return "on"  # ("move the book to the desk": a work surface is a support)
        return spec.relation or "near"


# ----------------------------------------------------------------------------------------
# Spoken discourse: asides, restarts, wh-clefts (token passes run by ``tag``)
# ----------------------------------------------------------------------------------------

#: The speaker as the subject of a clause ("I always mix that up", "we were saying"): a
#: remark about the speaker, unless its verb asks for something (want / need / would like).
_SPEAKER_SUBJECTS = frozenset(("i", "we", "i am", "we are"))
#: Verbs of discourse formulas said to the listener that ask for no action ("don't ask me
#: why", "don't worry about it", "don't laugh").
_FORMULA_VERBS = frozenset(("ask", "worry", "mind", "laugh", "judge", "panic", "fret"))
#: Words that judge the request or the moment, never an object's look ("this is kind of a
#: weird one", "it's a silly request"); a description word of an object is none of these.
_EVALUATIVE = frozenset(("weird", "odd", "strange", "unusual", "silly", "funny", "tricky", "easy", "simple", "quick",
                         "hard", "difficult", "tough", "crazy", "busy", "mad", "rough", "dumb", "stupid", "random",
                         "bizarre", "awkward", "big ask"))
#: Words of an "it / this" remark that place it in time or in the telling ("it's been a long
#: day", "this is going to sound odd", "it may seem strange"), not in the scene.
_REMARK_WORDS = frozenset(("been", "going", "gonna", "sound", "sounds", "seem", "seems", "sounded", "seemed"))
#: Self-addressed questions of a word search or a lost thread: "where was I", "what's it
#: called", "how do I say this" (a wh-word, an auxiliary, then a pronoun).
_WH_WORDS = frozenset(("where", "what", "how"))
_AUXILIARIES = frozenset(("is", "was", "were", "are", "am", "do", "did", "does", "'s"))
_SELF_PRONOUNS = frozenset(("i", "we", "it", "you", "i am", "we are"))
_DEFINITE = frozenset(("the", "this", "that", "these", "those", "my", "your", "our", "his", "her", "their", "its"))
#: A request verb said by the speaker subject: the clause asks, it is no aside.
_REQUEST_VERB_WORDS = ("want", "need", "like", "love", "wish", "require")


def _and_subject(cur: list[Token], boundary: str, toks: list[Token], k: int) -> bool:
    """An "and" opening a clause after a pause ("the book goes on the shelf, and the pen goes in
    the cup"), followed by a subject and its place verb: the same coordination of clauses as
    without the comma, so the "and" is no part of the subject's phrase."""
    return not cur and boundary in ("comma", "stop") and _subject_ahead(toks, k + 1)


def _deictic_destination(c: "_Clause", prims: list) -> "_Link | None":
    """A place whose only destination is "there" / "in there" / "on there" said right after a place
    with a destination, with "too" / "as well" ("the pear goes in the bowl, and the lemon goes in
    there too", "put the cup on the tray, then put the saucer on there as well"): the place just
    named ({ref: destination}), with the relation said ("in" / "on"), else the previous one.
    Without "too" a "there" may point anywhere: reported as before."""
    if c.there is None or not c.too or not prims or prims[-1][0].action != "place" or not prims[-1][0].anchors:
        return None
    said = next((t for t in c.toks if t.idx == c.there), None)
    rel = "in" if said is not None and said.text.startswith("in ") else prims[-1][0].anchors[0].relation
    idx = [c.there]
    k = next((j for j, t in enumerate(c.toks) if t.idx == c.there), 0)
    on = c.toks[k - 1] if k else None
    if said is not None and said.kind == FILLER and on is not None and on.kind == REL \
            and on.text in ("on", "onto", "in", "into"):
        rel = "in" if on.text in ("in", "into") else "on"  # "on there"
        idx.append(on.idx)
    return _Link(rel, [_NP(ref="destination")], "target", V.RelSpec(relation=rel, dest=True), idx=idx)


_COPULA_PLACES = ("go", "goes", "belong", "belongs", "fit", "fits")


def _pointing_subject(out: list[Token], tok: Token, nxt: Token | None) -> bool:
    """"the towel, that goes on the rack", "this belongs in the drawer": a demonstrative opening a
    clause is its subject, and the place verb after it stays a verb (no noun "that goes")."""
    prev = out[-1] if out else None
    return prev is not None and prev.kind == THAT and prev.text in ("that", "this") \
        and (len(out) < 2 or out[-2].kind in (PUNCT, AND, FILLER)) and tok.text in _COPULA_PLACES \
        and nxt is not None and nxt.kind in (REL, PARTICLE)


def _segments(toks: list[Token]) -> list[tuple[int, int]]:
    """(start, end) of each run of tokens between punctuation."""
    out, a = [], 0
    for k, t in enumerate(toks):
        if t.kind == PUNCT:
            if k > a:
                out.append((a, k))
            a = k + 1
    if len(toks) > a:
        out.append((a, len(toks)))
    return out


def _opening(seg: list[Token]) -> int:
    """Index of the first token of ``seg`` past its leading discourse words ("so", "and",
    "yeah", "honestly")."""
    j = 0
    while j < len(seg):
        t = seg[j]
        if t.kind == AND or (t.kind == STOP and t.text in ("so", "but", "and", "well")) \
                or (t.kind == FILLER and t.text not in _SPEAKER_SUBJECTS and t.text not in _WH_WORDS
                    and t.text not in ("sorry", "do", "it is", "it 's", "it was")) \
                or (t.kind == WORD and len(t.text) > 4 and t.text.endswith("ly")):
            j += 1
            continue
        break
    return j


def _names_something(seg: list[Token], *, speaker: bool = False) -> bool:
    """Does ``seg`` name an object, an attribute or a constraint? A lexicon noun, a side, a
    cue, an ordinal, a number, a relation with a phrase after it, a colour / size /
    material, a description word (unless it judges the request, modifies a noun after "a"
    -- "a long week" --, or the speaker talks of themself), a word after a definite
    determiner ("the coupe"; not an adverb: "those backwards"), "the one" / "that one"."""
    det: str | None = None
    for j, t in enumerate(seg):
        nxt = seg[j + 1] if j + 1 < len(seg) else None
        if t.kind == AF and t.text == "right" and j and seg[j - 1].text in ("is", "'s", "was", "be", "it is"):
            continue  # "I hope this is right": correct, no side
        if t.kind in (NOUN, AF, CUE, ORD, REGION, SHADE, NUM, POSS, ITS):
            return True
        if t.kind == UNREP and t.text not in ("here", "there"):
            return True
        if t.kind == REL and nxt is not None and nxt.kind in (DET, NOUN, ADJ, NUM, ORD, POSS, AF, REGION, SHADE, ONE) \
                and not (speaker and nxt.text in ("a", "an") and j + 2 < len(seg) and seg[j + 2].kind == WORD):
            return True  # (not the speaker's "I'm in a hurry")
        if t.kind == ADJ:
            key = t.value[0] if isinstance(t.value, tuple) else None
            if key in ("color", "size", "material") or not (
                    speaker or t.text in _EVALUATIVE
                    or (det in ("a", "an") and nxt is not None and nxt.kind == WORD)):
                return True
        if t.kind == DET or (t.kind == THAT and not (nxt is not None and (
                nxt.kind in (MARKER, STOP, FILLER)
                or (nxt.kind == WORD and nxt.text.endswith("s") and "VERB" in _parts_of_speech(nxt.text))))):
            det = t.text  # (not "this makes sense", "that works": a pronoun subject)
        elif t.kind == WORD and det in _DEFINITE and not t.text.endswith(("ly", "wards")) \
                and ("NOUN" in _parts_of_speech(t.text) or not _english(t.text)):
            return True  # "the coupe" (not "this before": an adverb)
        elif t.kind == ONE and det in _DEFINITE and not (j and seg[j - 1].text == "which"):
            return True
        elif t.kind == PRON and t.text in ("that one", "this one"):
            return True
    return False


def _aside_segment(seg: list[Token]) -> bool:
    """A clause that names no object and asks nothing: a remark about the speaker ("I was
    thinking", "I always mix that up"), about the moment or the request ("it's been a long day",
    "this is kind of a weird one"), a self-addressed question ("where was I", "what's it
    called"), "nothing fancy", an apology for asking ("sorry to bother you"), a formula ("don't
    ask me why"). Never when it names an object or a constraint (:func:`_names_something`)."""
    j = _opening(seg)
    if j >= len(seg):
        return False
    t, rest = seg[j], seg[j + 1:]
    if j and any(x.kind == FILLER and x.text.split()[0] in ("i", "we") and len(x.text.split()) > 1 for x in seg[:j]) \
            and not (t.kind == FILLER and t.text in _SPEAKER_SUBJECTS):
        # "I'm not sure how this works", "I don't know if this makes sense": a hedge of the speaker
        # with its clause
        return not _requests(seg[j:]) and not _names_something(seg[j:], speaker=True)
    if t.kind == FILLER and t.text in _SPEAKER_SUBJECTS:
        return bool(rest) and not _requests(rest) and not _names_something(rest, speaker=True)
    if t.text in _WH_WORDS and len(rest) >= 3 and rest[0].text in _AUXILIARIES and rest[1].text == "the" \
            and rest[2].text in ("word", "name") and len(rest) == 3:
        return True  # "what's the word"
    if t.text == "nothing":
        return not _names_something(rest, speaker=True)  # "nothing fancy": of the request, no object
    if [x.text for x in seg[j:]] in (["the", "thing", "is"], ["thing", "is"]) \
            or (t.text in _WH_WORDS and [x.text for x in rest] == ["else"]):
        return True  # "so the, um, the thing is, ...", "hmm, what else, ..."
    if t.kind in (DET, POSS) and t.text in ("the", "my", "our", "your") and rest and rest[0].text in _PERSON_WORDS \
            and len(rest) > 1 and rest[1].kind in (WORD, VERB, STOP, MARKER) and rest[1].kind != VERB:
        # "the kids made a mess", "my husband is out": what someone else did or is, no object
        return not _requests(rest[1:]) and not _names_something(rest[1:], speaker=True)
    if _names_something(seg[j:]):
        return False
    if t.text in ("it is", "it 's", "it was") or (t.text in ("it", "this", "that") and rest
                                                  and rest[0].text in _AUXILIARIES | {"has", "had", "might", "may",
                                                                                      "will", "would"}):
        return any(x.text in _REMARK_WORDS or x.text in _EVALUATIVE for x in rest)
    if t.text in _WH_WORDS and len(rest) >= 2 and rest[0].text in _AUXILIARIES:
        return rest[1].text in _SELF_PRONOUNS or (rest[1].text == "the" and len(rest) > 2
                                                   and rest[2].text in ("word", "name"))
    if t.text == "sorry" and rest and rest[0].text.split()[0] == "to":
        return True  # "sorry to bother you, but ..."
    if t.text == "do" and len(rest) >= 2 and rest[0].text in ("not", "never") and rest[1].text in _FORMULA_VERBS:
        return True
    return False


def _requests(rest: list[Token]) -> bool:
    """A request verb after the speaker subject ("I want ...", "I'd like ..."): the clause asks."""
    return any(x.kind == VERB and (x.value == "want" or any(w in x.text for w in _REQUEST_VERB_WORDS))
               or x.text in _REQUEST_VERB_WORDS for x in rest)


def _speaker_story(seg: list[Token]) -> bool:
    """A clause of what the speaker did or does that names an object ("I spilled tea on the
    rug", "we used the big pan earlier"): no request, and the program cannot carry it, so it is
    reported, never read as a second object to pick."""
    j = _opening(seg)
    if j + 1 < len(seg) and seg[j].kind in (DET, POSS) and seg[j].text in ("the", "my", "our", "your") \
            and seg[j + 1].text in _PERSON_WORDS:
        j += 1  # "my son broke the vase": someone else's story
    elif j >= len(seg) or seg[j].kind != FILLER or seg[j].text not in _SPEAKER_SUBJECTS:
        return False
    rest = seg[j + 1:]
    # told in the past ("I spilled", "we were using", "my son broke"): a cook's "now we put the pan
    # on the stove" is the request itself
    told = next((x for x in rest if x.kind in (VERB, WORD, ADJ, MARKER)), None)
    past = any(x.kind == STOP and x.text in ("was", "were", "had", "have", "'ve", "has") for x in rest[:2]) or (
        told is not None and (told.text.endswith("ed") or told.text in _PAST_FORMS
                              or told.text in ("broke", "made", "left", "took", "brought", "got", "saw", "found")))
    return bool(rest) and past and rest[0].kind in (VERB, WORD, STOP, ADJ, MARKER) and not _requests(rest) \
        and _names_something(rest, speaker=True)


#: A wh-cleft said whole ("what I'd like is the kettle on the stove"): the request verb itself.
_CLEFT_RE = re.compile(r"^what (?:i|we) (?:want|need|would like|would love|'d like|d like) is$")
#: Past participles of a place verb after the object of a request ("I'd like the lamp moved next
#: to the vase", "I need the plate put on the rack"): the put asked for.
_REQUEST_VERB_RE = re.compile("|".join(_REQUEST_VERB_WORDS))
_PLACE_PARTICIPLES = frozenset(("moved", "put", "placed", "set", "dropped", "shifted", "transferred", "stacked",
                                "stood", "popped", "tucked", "stowed", "relocated"))


def _wanted_places(out: list[Token]) -> None:
    """Request frames that ask for a put (in place): a wh-cleft before a phrase is the request
    verb ("what I need is the towel in the basket" = "I need the towel in the basket", a put by the
    README's convention); a request verb whose object is followed by a place participle and a
    destination ("I'd like the lamp moved next to the vase") is that put: the participle is the
    verb, the request verb a frame."""
    for k, t in enumerate(out):
        nxt = out[k + 1] if k + 1 < len(out) else None
        if t.kind == FILLER and _CLEFT_RE.match(t.text) and nxt is not None \
                and nxt.kind in (DET, NUM, ADJ, SHADE, NOUN, WORD, ORD, POSS, THAT, PRON) and nxt.text not in ("it",):
            out[k] = t.again(VERB, "want")
    for k, t in enumerate(out):
        if t.kind != VERB or not (t.value == "want" or _REQUEST_VERB_RE.search(t.text)):
            continue
        for j in range(k + 2, len(out) - 1):
            x = out[j]
            if x.kind in (PUNCT, VERB):
                break
            if x.text in _PLACE_PARTICIPLES and x.kind in (MARKER, NOUN, WORD) \
                    and out[j - 1].kind in (NOUN, WORD, ONE) and out[j + 1].kind == REL:
                # (a relation with its landmark only: "moved to the right side" after a described
                # "that one" is left to the reading that reports it)
                out[k] = t.again(FILLER)
                out[j] = x.again(VERB, "place")
                break


def _restated_count(seg: list[Token]) -> bool:
    """"there's three of them", "there are like four of those": the set just named, counted again."""
    words = [t for t in seg if not (t.kind == FILLER and t.text in ("like", "about", "so", "um", "uh", "and"))]
    return len(words) == 4 and words[0].kind == FILLER and words[0].text in ("there is", "there are", "there 's") \
        and words[1].kind in (NUM, ONE) and words[2].kind == OF and words[3].text in ("them", "those", "these")


_HOPING = ("hoping", "wondering", "thinking")


def _hoping_frames(out: list[Token]) -> None:
    """"I was hoping you could put ...", "I'm wondering if you can ...": a request frame, like
    "I was wondering if you could" (the speaker, a verb of hoping, "that" / "if", then "you
    could / would / can"): the words before the request verb are fillers."""
    for k, t in enumerate(out):
        if t.kind != FILLER or t.text not in ("i", "i am", "we", "we are"):
            continue
        j = k + 1
        while j < len(out) and out[j].kind == STOP and out[j].text in ("was", "am", "were", "just", "really", "'m"):
            j += 1
        if j >= len(out) or out[j].text not in _HOPING:
            continue
        e = j + 1
        if e < len(out) and out[e].text in ("that", "if"):
            e += 1
        if e < len(out) and out[e].kind == FILLER and out[e].text.split()[0] in ("you", "if", "that") \
                and "you" in out[e].text.split()[:2] and e + 1 < len(out) and out[e + 1].kind == VERB:
            for x in range(k, e):
                out[x] = out[x].again(FILLER)


def _restart_copy(a: list[Token], b: list[Token]) -> int:
    """How many tokens at the end of segment ``a`` the next segment ``b`` says again as its
    start, when they are a request broken off and restarted ("could you, um, could you pass
    ...", "put it, put it next to ...", "I want, I want the ..."; "the mug and the, uh, the
    plate"): a copy that opens with a verb or a request frame, or a lone article; ``b`` goes
    on past the copy. 0 when none."""
    wa = [t.text for t in a]
    wb = [t.text for t in b]
    for k in range(min(len(wa), len(wb) - 1), 0, -1):
        if wa[-k:] != wb[:k]:
            continue
        first = a[len(a) - k]
        if first.kind == VERB or (first.kind == FILLER and first.text not in _HESITATIONS) \
                or (k == 1 and first.kind == DET and first.text in ("the", "a", "an")) \
                or (k == len(a) and first.kind == DET and first.text in ("the", "a", "an")
                    and not any(x.kind in (VERB, REL, AF, AND) for x in a)):
            return k  # (the last: a phrase said whole and again with more: "the one, um, the one on the right")
    return 0


#: Words that open a frame read without a pause before them ("... but ...", "I was hoping you
#: could ...", "what I'd like is ..."): with none of them and no punctuation the pass has nothing to do.
_UNPAUSED_CUES = frozenset(("but", "i", "we", "i am", "we are")) | frozenset(
    p for p in V.FILLER_PHRASES if p.startswith("what "))


def _discourse(toks: list[Token]) -> list[Token]:
    """Spoken discourse read as fillers (the tokens keep their positions):

    - a restart: the broken-off copy of a request said again after a pause ("could you,
      um, could you pass the tape" reads "could you pass the tape"; :func:`_restart_copy`),
      with the pause marks and hesitations between the two copies;
    - an aside (:func:`_aside_segment`), with a "but" that opens the clause after it
      ("this will sound odd, but put ...");
    - a wh-cleft broken by an aside ("what I need, if that's all right, is the ..."): "what"
      and "is" are the frame of the request verb, which stays.
    """
    out = list(toks)
    paused = any(t.kind == PUNCT for t in out)
    if not paused and not any(t.kind in (STOP, FILLER, VERB) and t.text in _UNPAUSED_CUES for t in out) \
            and not any(t.kind == VERB and (t.value == "want" or _REQUEST_VERB_RE.search(t.text)) for t in out):
        return out  # one clause with no frame word: nothing to read here
    segs = _segments(out) if paused else [(0, len(out))]
    # restarts: a segment, optionally a segment of hesitations only, then the copy
    for s, (a0, a1) in enumerate(segs if paused else ()):
        nxt = s + 1
        if nxt < len(segs) and all(out[x].kind == FILLER and out[x].text in _HESITATIONS
                                   for x in range(*segs[nxt])):
            nxt += 1
        if nxt >= len(segs):
            continue
        b0, b1 = segs[nxt]
        k = _restart_copy(out[a0:a1], out[b0:b1])
        if k:
            for x in range(a1 - k, b0):
                out[x] = out[x].again(FILLER)
        elif out[a0].kind == VERB and b1 - b0 >= 3 and out[b0].kind == VERB and out[b0].text == out[a0].text \
                and out[b0 + 1].kind == PRON and out[b0 + 1].text == "it" \
                and not any(out[x].kind in (REL, AF, VERB) for x in range(a0 + 1, a1)) \
                and any(out[x].kind in (NOUN, WORD) for x in range(a0 + 1, a1)):
            out[a0] = out[a0].again(FILLER)  # "put the cup, um, put it in the sink": the object, then the put
    segs = _segments(out)
    for s in range(1, len(segs) - 1):
        (a0, a1), (b0, b1) = segs[s - 1], segs[s]
        if all(out[x].kind == FILLER and out[x].text in _HESITATIONS for x in range(b0, b1)) \
                and out[a1 - 1].kind in (MARKER, OF, POSS):
            # "the cup that's, uh, not on the saucer", "the lid of, um, the big pot": a pause after a
            # word that cannot end a clause is a hesitation inside it (as after an article)
            for x in range(a1, segs[s + 1][0]):
                out[x] = out[x].again(FILLER)
    _hoping_frames(out)
    segs = _segments(out)
    aside_before = False
    for s, (a0, a1) in enumerate(segs):
        seg = out[a0:a1]
        was_aside, aside_before = aside_before, False
        if s and seg[-1].kind == AF and seg[-1].text == "right" and all(t.kind == FILLER for t in seg[:-1]) \
                and (len(seg) >= 2 or was_aside or (a1 < len(out) and out[a1].text == "?")):
            # "..., oh right, move the ...", "where was I, right, ...": the thread found again;
            # "you're holding it now, right?": a tag question
            out[a1 - 1] = seg[-1].again(FILLER)
            continue
        if (s or not any(x.kind == PRON for x in out[a1:])) and _speaker_story(seg):
            # (first said, it may be the antecedent of a later "it": "we used the big pot, put it ...")
            for x in range(a0, a1):
                if out[x].kind not in (FILLER, PUNCT, DET):
                    out[x] = out[x].again(UNREP)
            continue
        if _restated_count(seg):
            for x in range(a0, a1):
                out[x] = out[x].again(FILLER)  # "the cups, there's three of them, ...": the set restated
            continue
        but = next((x for x in range(1, len(seg)) if seg[x].kind == STOP and seg[x].text == "but"), None)
        if but is not None and _aside_segment(seg[:but]) and any(
                x.kind == VERB for x in seg[but + 1:]):
            for x in range(a0, a0 + but + 1):
                out[x] = out[x].again(FILLER)  # "this is kinda hard to explain but the mug goes ..."
            continue
        if all(t.kind == FILLER for t in seg) or not _aside_segment(seg):
            continue
        if len(segs) == 1:
            break  # nothing else is said: leave it to the parser's own error
        for x in range(a0, a1):
            out[x] = out[x].again(FILLER)
        aside_before = True
        if s + 1 < len(segs):
            b0 = segs[s + 1][0]
            while b0 < segs[s + 1][1] and out[b0].kind == FILLER:
                b0 += 1
            if b0 < segs[s + 1][1] and out[b0].kind == STOP and out[b0].text == "but":
                out[b0] = out[b0].again(FILLER)
    _wanted_places(out)
    # a cleft broken by an aside: "what I need, <aside>, is ..."
    for k, t in enumerate(out):
        if t.text != "what" or t.kind != FILLER or k + 2 >= len(out) or out[k + 1].text not in _SPEAKER_SUBJECTS \
                or out[k + 2].kind != VERB:
            continue
        j = k + 3
        while j < len(out) and (out[j].kind in (PUNCT, FILLER)):
            j += 1
        if j > k + 3 and j < len(out) and out[j].text in ("is", "was") and any(
                out[x].kind == PUNCT for x in range(k + 3, j)):
            for x in range(k + 3, j + 1):
                out[x] = out[x].again(FILLER)
    return out


def _clause_tokens(toks: list[Token]) -> list[tuple[list[Token], str]]:
    """Split the tag stream into clauses, each with the boundary that opened it."""
    clauses: list[tuple[list[Token], str]] = []
    cur: list[Token] = []
    boundary = "start"
    has_verb = False
    content_after_verb = False
    in_between = False

    seen_rel = False
    verbs = any(t.kind == VERB for t in toks)

    def flush(next_boundary: str) -> None:
        nonlocal cur, boundary, has_verb, content_after_verb, in_between, seen_rel
        if cur:
            clauses.append((cur, boundary))
        cur = []
        boundary = next_boundary
        has_verb = content_after_verb = in_between = seen_rel = False

    def next_sig(k: int) -> Token | None:
        while k < len(toks) and toks[k].kind in (FILLER, MARKER, PARTICLE):
            k += 1
        return toks[k] if k < len(toks) else None

    for k, tok in enumerate(toks):
        if tok.kind == PUNCT:
            last_sig = next((t for t in reversed(cur) if t.kind != FILLER), None)
            after = next((t for t in toks[k + 1:] if t.kind not in (FILLER, PUNCT)), None)
            if tok.text == "," and (last_sig is not None and last_sig.kind == DET
                                    or after is not None and after.kind == ITS and cur):
                continue  # "grab the, um, third mug": a hesitation, not a clause boundary
            flush("comma" if tok.text in ",:" else "stop")
            continue
        if tok.kind == FILLER and tok.text in _CORRECTIONS and cur and k + 1 < len(toks) \
                and (toks[k + 1].kind in (DET, ADJ, SHADE, NOUN, REL, AF, ORD)
                     or toks[k + 1].kind == STOP and toks[k + 1].text == "no" and k + 2 < len(toks)
                     and toks[k + 2].kind in (DET, ADJ, SHADE, NOUN)):
            # "grab the blue I mean the green one", "... wait no the black one", "... sorry on the
            # tray": a self-correction opens a clause; an interjection before it ("oh I mean")
            # stays with it (a clause of fillers only is no phrase to correct)
            if any(t.kind not in (FILLER, PUNCT) for t in cur):
                flush("comma")
            cur.append(tok)
            continue
        last = next((t for t in reversed(cur) if t.kind != FILLER), None)
        if tok.kind == FILLER and tok.text in _HESITATIONS and k + 1 < len(toks) and toks[k + 1].kind == DET \
                and toks[k + 1].text in ("the", "a", "an") and last is not None \
                and last.kind in (NOUN, WORD, ONE, ADJ, SHADE, AF) and any(t.kind == DET for t in cur):
            # "lift the left one uh the left jar": a restart, said without a pause mark,
            # restates the phrase just said (with commas around it, "um" stays a hesitation)
            flush("comma")
            cur.append(tok.again(FILLER, _RESTART))
            continue
        if tok.kind == STOP and tok.text == "no" and k + 1 < len(toks) and toks[k + 1].kind == AF \
                and toks[k + 1].value.af in _SIDE_AF and any(t.kind == AF for t in cur):
            # "the bottle on my left no your left": an unpunctuated correction of the side, read as
            # the punctuated one ("..., no, your left")
            flush("comma")
            cur.append(tok)
            flush("comma")
            continue
        if tok.kind == STOP and tok.text == "no" and k + 1 < len(toks) and toks[k + 1].kind == DET \
                and toks[k + 1].text in ("the", "a", "an") and any(t.kind in (NOUN, WORD, ONE) for t in cur):
            flush("comma")  # "take the cup no the mug": an unpunctuated self-correction
            cur.append(tok)
            continue
        if tok.kind == SEQ:
            flush("seq")
            continue
        if tok.kind == AND:
            nxt = next_sig(k + 1)
            prev = cur[-1] if cur else None
            if in_between:
                in_between = False
                cur.append(tok)
                continue
            if nxt is None:
                continue
            if _and_subject(cur, boundary, toks, k):
                boundary = "gap"  # "..., and the pen goes in the cup": a clause with its own subject
                continue
            if nxt.kind in (VERB, SEQ):
                flush("and")
                continue
            j = k + 1
            if has_verb and j + 1 < len(toks) and toks[j] is nxt and (
                    (nxt.kind == WORD and toks[j + 1].kind in (PRON, DET, PARTICLE, THAT))
                    or (nxt.kind == SHADE and toks[j + 1].kind == PRON and toks[j + 1].text in ("it", "them"))):
                # "... and close it", "... and light it": an action verb the parser does not know
                # (a shade word before "it" can be nothing else: "the light one" stays a phrase)
                flush("and")
                continue
            if prev is not None and prev.kind in (ADJ, SHADE) and nxt.kind in (ADJ, SHADE):
                cur.append(tok)  # "yellow and white", "blue and light blue"
                continue
            if not has_verb and any(t.kind in (NOUN, WORD) for t in cur) and _subject_ahead(toks, k + 1):
                flush("gap")  # "the jam and the honey (both) go in the crate": coordinated subjects
                continue
            listing = not has_verb and (boundary in ("comma", "gap", "seq") or (boundary == "start" and (
                not verbs or (not any(t.kind == REL for t in cur) and _fronted_list(toks, k))))) \
                and any(t.kind in (NOUN, WORD) for t in cur)
            if (has_verb and content_after_verb or listing) and nxt.kind in _NP_START and nxt.kind != PRON:
                if seen_rel and not _relation_after_np(toks, k + 1):
                    cur.append(tok)  # "near the lemon and the lime": both anchors of one relation
                    continue
                flush("gap")  # "the pear and the orange" / "put the lemon in the bowl and the lime ..."
                continue
            cur.append(tok)
            continue
        if tok.kind == VERB and has_verb and content_after_verb:
            flush("runon")
        if tok.kind == VERB:
            has_verb = True
        elif has_verb and tok.kind in (NOUN, WORD, PRON, ONE, THAT, ADJ):
            content_after_verb = True
        if tok.kind == REL and (has_verb or content_after_verb):
            seen_rel = True
        if tok.kind == REL and tok.value.relation == "between":
            in_between = True
        if tok.kind == AF and tok.value.__class__ is V.RelSpec and tok.value.drops_object:
            in_between = True
        cur.append(tok)
    flush("end")
    return clauses


#: Hesitations that, unpunctuated between two phrases, restart the phrase ("the small uh the
#: smallest cup"); the splitter marks such a one with :data:`_RESTART` as its value.
_HESITATIONS = ("uh", "um", "er", "erm", "uhm", "umm", "uhh")
_RESTART = "restart"
#: Spoken self-corrections: the phrase after one replaces the phrase before it.
_CORRECTIONS = ("i mean", "i meant", "sorry", "actually", "or rather", "no wait", "wait", "correction", "well",
                "scratch that", "my bad", "make that", "i said", "oops", "i beg your pardon", "beg your pardon",
                "pardon me", "pardon", "excuse me", "hang on", "no hang on", "hang on a second", "hold on",
                "hold on a second", "strike that", "disregard that", "belay that", "cancel that", "on second thought",
                "on second thoughts", "let me rephrase", "silly me", "whoops", "no sorry", "make it", "no no")


def _fronted_side(body: list[Token], k: int) -> tuple[int, str, str | None] | None:
    """``body[k:]`` opens with a counting end and then a new phrase ("from left the second apple",
    "from my right the third jar"): (its token count, the side, the frame it states), else None."""
    if k >= len(body) or body[k].kind != REL or body[k].text != "from":
        return None
    j = k + 1
    while j < len(body) and body[j].kind in (DET, POSS):
        j += 1
    if j >= len(body) or body[j].kind != AF:
        return None
    v = body[j].value
    side = v if isinstance(v, str) else v.af if isinstance(v, V.RelSpec) and not v.drops_object else None
    frame = v.frame if isinstance(v, V.RelSpec) else None
    if side not in _SIDE_AF:
        return None
    j += 1
    if j < len(body) and body[j].text in ("side", "end", "hand"):
        j += 1
    if j >= len(body) or body[j].kind not in (DET, ORD):
        return None  # "from left cup": no new phrase opens
    return j - k, side, frame


def _postposed_negation(body: list[Token], boundary: str) -> list[Token]:
    """A verbless clause that says its negation after the phrase, as a learner or a terse speaker
    does ("that jug no, ...", "green one is not, ...", "the ladle, not"): read with the negation
    first ("not this bowl"), so the negation rules apply; the tokens keep their positions. Only
    a clause that opens the sentence or follows a comma, whose phrase has no negation of its own."""
    content = [t for t in body if t.kind not in (PUNCT, FILLER)]
    if boundary not in ("start", "comma", "stop") or len(content) < 2:
        return body
    neg = content[-1]
    if neg.kind != STOP or neg.text not in ("no", "not"):
        return body
    rest = content[:-1]
    while rest and rest[-1].kind == MARKER and rest[-1].text in ("is", "are"):
        rest = rest[:-1]  # "yellow one is not"
    if not rest or rest[0].kind not in (DET, THAT, ADJ, SHADE, NOUN, ONE, PRON, ORD) \
            or any(t.kind == STOP and t.text in _NEGATIONS for t in rest) \
            or any(t.kind in (REL, AF, VERB, AND, SEQ) for t in rest):
        return body
    return [neg] + [t for t in body if t is not neg]


def _region_aside(clauses: list["_Clause"]) -> list["_Clause"]:
    """A table region said as a phrase of its own next to the object ("table right side, the banana,
    take it", "the banana, table right side"): where that object is (``on`` the region), the same
    as "the banana on the table's right side". Only beside a clause whose phrase has no relation yet."""
    out = list(clauses)
    for k, c in enumerate(clauses):
        t = c.target
        if c.verb is not None or c.negated or c.links or c.af or t is None or not _is_table(t.head) \
                or t.region is None or t.pron or t.attrs or t.rank is not None or t.af:
            continue
        near = [d for d in (clauses[k + 1] if k + 1 < len(clauses) else None, clauses[k - 1] if k else None)
                if d is not None and d.target is not None and d.target.head is not None and not _is_table(d.target.head)
                and not d.links and not d.negated and d in out]
        if not near or (near[0] is not clauses[k - 1] and c.boundary not in ("start", "comma")) \
                or (k + 1 < len(clauses) and clauses[k + 1].boundary not in ("comma", "stop")):
            continue
        d = near[0]
        t.head = "table"
        d.links.append(_Link("on", [t], "target", V.RelSpec(relation="on", by_kind=True), idx=list(c.idx)))
        d.cues += c.cues
        out.remove(c)
    return out


def _excluded_conjuncts(clauses: list["_Clause"]) -> list["_Clause"]:
    """"any cup except the red and the blue one": a phrase coordinated right after an excluded one,
    told only by its modifiers (no verb, no relation, no other noun), is excluded too; its clause
    is folded into the exclusion (never read as a second object, nor as the target's colour)."""
    out: list[_Clause] = []
    for d in clauses:
        c = out[-1] if out else None
        t, u = (c.target if c is not None else None), d.target
        if c is not None and t is not None and t.exclude and u is not None and d.boundary == "gap" \
                and d.verb is None and not d.af and not d.negated and not u.pron \
                and u.ref is None and u.attrs and not u.exclude and u.rank is None and not u.af \
                and u.head in (None, t.head, t.exclude[-1].head) and (not d.links or (
                    c.verb is not None and c.verb.value == "place" and not c.links)):
            last = max((x.idx for x in c.toks if x.kind not in (PUNCT, FILLER, AND)), default=-1)
            if last in t.exclude[-1].all_idx():
                t.exclude.append(u)
                c.idx += d.idx
                c.links += d.links  # "put every cup except the red and the green one in the sink"
                c.cues += d.cues
                continue
        out.append(d)
    return out


def _fronted_end(clauses: list["_Clause"]) -> None:
    """A counting end said first as a phrase of its own ("from the left, take the second bowl",
    "counting from the right, the third jar", "from right side, fourth jug ..."): the end of
    the ordinal of the next clause, when that names none. The phrase's words move to that
    ordinal's phrase (its side and positions), so the fronted clause yields nothing."""
    for c, d in zip(clauses, clauses[1:]):
        t = d.target
        if c.verb is not None or c.target is not None or c.negated or c.cues or d.boundary != "comma" \
                or t is None or t.rank is None or t.from_end or any(r in _SIDE_AF for r in t.af + d.af) \
                or not _side_ahead(c.toks, 0) or any(x.text in V.TABLE_NOUNS for x in c.toks):
            continue
        if len(c.af) == 1 and c.af[0] in _SIDE_AF and not c.links:
            side = c.af[0]  # "from the left"
        elif not c.af and len(c.links) == 1 and len(c.links[0].nps) == 1 \
                and c.links[0].nps[0].region in _REGION_AF:
            side = _REGION_AF[c.links[0].nps[0].region or ""]  # "from left side" (read as a side of the table)
        else:
            continue
        t.af.append(side)
        t.af_idx += [x.idx for x in c.toks if x.kind not in (PUNCT, FILLER)]
        c.af, c.links = [], []


def _marker_only(c: "_Clause") -> bool:
    """A clause of correction words only ("wait", "no", "sorry", "actually no")."""
    if c.verb is not None or c.target is not None or c.links or c.af or c.cues:
        return False
    words = [t for t in c.toks if t.kind != PUNCT]
    return bool(words) and all((t.kind == FILLER and (t.text in _CORRECTIONS or t.text in _HESITATIONS))
                               or (t.kind == STOP and t.text == "no") for t in words)


#: Correction markers that may also close the corrected phrase ("..., the white one I mean").
_AFTER_CORRECTIONS = ("i mean", "i meant", "sorry", "or rather", "rather", "i should say", "actually")


def _self_corrections(clauses: list["_Clause"], lex: Lexicon) -> list["_Clause"]:
    """"pick the red cup, I mean the blue one", "get the mug, sorry, the cup", "grab the red,
    no, the blue block", "put it in the bowl, actually the basket": a verbless clause opened by
    a correction word (or after a lone "no") restates the phrase said last (the destination
    when the clause before has one and the new noun is not the target's, else the target).
    A new noun replaces the old phrase; a "one" keeps its noun and replaces the attributes
    and anchor-free words it names. The corrected words count as said (retracted); the
    clauses merge into the corrected one. A clause of hesitations only between the two ("...
    the left pad, uh, I mean the right pad") is no phrase: it joins the clause before it."""
    out: list[_Clause] = []
    k = 0
    while k < len(clauses):
        d = clauses[k]
        if out and d.verb is None and d.target is None and not d.links and not d.af and not d.cues \
                and not d.negated and not d.correction and all(
                    tk.kind == PUNCT or (tk.kind == FILLER and tk.text in _HESITATIONS) for tk in d.toks) \
                and k + 1 < len(clauses) and clauses[k + 1].boundary in ("comma", "stop"):
            out[-1].toks = out[-1].toks + d.toks  # "uh," between a phrase and its correction
            k += 1
            continue
        if out and _marker_only(d) and _marker_only(out[-1]) and len(out) >= 2:
            out[-1].toks = out[-1].toks + d.toks  # "..., wait, no, the green one": one marker
            out[-1].idx = out[-1].idx + d.idx
            out[-1].negated = out[-1].negated or d.negated
            k += 1
            continue
        lead: list[Token] = []
        for tk in d.toks:
            if tk.kind not in (FILLER, PUNCT):
                break
            lead.append(tk)
        marker = d.correction or any(tk.kind == FILLER and (tk.text in _CORRECTIONS or tk.value == _RESTART)
                                     for tk in lead)
        if marker and any(tk.text in ("i am", "i", "we are", "we", "i was") for tk in lead[1:]):
            marker = False  # "..., sorry, I'm bad at typing": an apology about the speaker, nothing corrected
        tail = [tk for tk in d.toks if tk.kind != PUNCT][-1:]
        if tail and tail[0].kind == FILLER and tail[0].text in _AFTER_CORRECTIONS and d.boundary == "comma" \
                and len([tk for tk in d.toks if tk.kind not in (PUNCT, FILLER)]) >= 1:
            marker = True  # "fetch the green jug, the white one I mean": the marker said after the phrase
        after = clauses[k + 1] if k + 1 < len(clauses) else None
        if after is not None and d.boundary == "comma" and after.boundary in ("comma", "stop") \
                and _marker_only(after) and not after.negated and any(
                    tk.kind == FILLER and tk.text in _AFTER_CORRECTIONS for tk in after.toks):
            marker = True  # "the second candle from the left, the third, sorry": the marker after it
        prev = out[-1] if out else None
        no = None
        if prev is not None and prev.verb is None and prev.target is None and not prev.links and not prev.af \
                and (prev.negated or any(tk.kind == FILLER and tk.text in _CORRECTIONS for tk in prev.toks)) \
                and len(out) >= 2 and d.boundary in ("comma", "stop"):
            no, prev = prev, out[-2]  # "grab the red, no, the blue block", "get the mug, sorry, the cup"
        u = d.target
        if d.verb is not None and prev is not None and prev.verb is not None and prev.target is not None \
                and not prev.target.pron and (marker or no is not None) and u is not None and u.pron \
                and u.ref is None and u.pron_text in ("it", "that", "this", "that one"):
            # "put the bowl back, no wait, put it in the sink": the action is said again for the same
            # object; the first saying is retracted (its words count as said)
            d.target = prev.target
            d.idx += [tk.idx for tk in prev.toks] + (no.idx + [tk.idx for tk in no.toks] if no is not None else [])
            d.toks = prev.toks + ((no.toks if no is not None else []) + d.toks)
            d.boundary = prev.boundary
            if no is not None:
                out.pop()
            out.pop()
            out.append(d)
            k += 1
            continue
        if d.verb is not None and prev is not None and prev.verb is None and prev.target is not None \
                and not prev.target.pron and prev.target.ref is None and not prev.negated and no is not None \
                and u is not None and not u.pron and u.ref is None and (u.head or u.one) \
                and d.toks[0].kind != PUNCT and d.boundary in ("comma", "stop"):
            # "the left cup, sorry, take the right cup": a phrase said alone, then retracted by a marker
            # clause, then the action with its own object: the first phrase is retracted whole (a "one"
            # keeps its noun: "the big jar, sorry, grab the small one")
            if u.head is None and u.one:
                u.head = prev.target.head
            d.idx += [tk.idx for tk in prev.toks + no.toks if tk.kind != PUNCT]
            d.toks = prev.toks + no.toks + d.toks
            d.boundary = prev.boundary
            out.pop()
            out.pop()
            out.append(d)
            k += 1
            continue
        dest = prev.links[-1] if prev is not None and prev.links and not prev.links[-1].spec.source else None
        if prev is not None and (marker or no is not None) and d.verb is None and not d.negated and u is None \
                and prev.target is not None and dest is not None and len(d.links) == 1 and not d.af \
                and not d.links[0].spec.source and d.links[0].nps and not d.links[0].nps[0].pron:
            # "put the box on the cart, sorry, on the shelf": a new destination replaces the old one
            prev.idx += dest.idx + [i for np in dest.nps for i in np.all_idx()] + (no.idx if no is not None else []) \
                + d.idx
            prev.links = prev.links[:-1] + d.links
            prev.toks = prev.toks + ((no.toks if no is not None else []) + d.toks)
            if no is not None:
                out.pop()
            k += 1
            continue
        if prev is not None and (marker or no is not None) and d.verb is None and not d.negated and u is None \
                and not d.links and d.af and all(r in _SIDE_AF for r in d.af) and prev.target is not None \
                and any(r in _SIDE_AF for r in prev.af + prev.target.af):
            # "the jar on my left, no, on my right": a side said again replaces the side said (and
            # its viewer, when the new one names one); it is no second side of the same phrase
            prev.af = [r for r in prev.af if r not in _SIDE_AF] + d.af
            prev.target.af = [r for r in prev.target.af if r not in _SIDE_AF]
            if d.cues:
                prev.cues = list(d.cues)
            prev.idx += (no.idx + [tk.idx for tk in no.toks] if no is not None else []) + d.idx \
                + [tk.idx for tk in d.toks]
            prev.toks = prev.toks + ((no.toks if no is not None else []) + d.toks)
            if no is not None:
                out.pop()
            k += 1
            continue
        if prev is None or not (marker or no is not None) or d.verb is not None or d.negated or u is None \
                or u.pron or u.ref is not None or not (u.head or u.one or u.attrs or u.rank is not None) \
                or prev.target is None or (d.links and (prev.links or u.head is None)):
            out.append(d)
            k += 1
            continue
        old_t = prev.target
        on_dest = dest is not None and not (u.head is not None and u.head == old_t.head)
        if old_t.pron and not on_dest:
            out.append(d)
            k += 1
            continue
        old = dest.nps[0] if on_dest and dest is not None else old_t
        if u.head is None:
            u.head = old.head
            for key, v in old.attrs.items():
                u.attrs.setdefault(key, v)  # "the big red cup, I mean the blue one": still big
            if not u.af:
                u.af, u.af_idx = old.af, old.af_idx  # "the third bottle from my left, I mean the fourth"
            if u.rank is None:
                u.rank, u.rank_idx, u.from_end = old.rank, old.rank_idx, old.from_end
        prev.idx += old.all_idx() + old.af_idx + old.rank_idx + (no.idx if no is not None else []) + d.idx
        if on_dest and dest is not None:
            dest.nps = [u] + dest.nps[1:]
            if dest.spec.by_kind:
                dest.relation = "in" if lex.is_container(u.head) else "on" if lex.is_support(u.head) else dest.relation
        else:
            prev.target = u
            prev.af += d.af
            prev.links = prev.links + d.links  # "put the fork, sorry, the spoon in the drawer"
        prev.toks = prev.toks + ((no.toks if no is not None else []) + d.toks)
        if no is not None:
            out.pop()  # the lone "no" is part of the correction
        k += 1
    return out


def _restarted_actions(clauses: list["_Clause"]) -> list["_Clause"]:
    """An action said again with more ("put the lemon, put the lemon in the basket", after a
    correction: "put the orange, no wait, I meant the lemon, put the lemon in the basket"): a
    clause followed by a clause of the same action on the same object that adds a destination
    is a restart; the first saying is retracted (its words count as said by the second)."""
    out: list[_Clause] = []
    for k, c in enumerate(clauses):
        d = clauses[k + 1] if k + 1 < len(clauses) else None
        if d is not None and c.verb is not None and d.verb is not None and c.verb.value == d.verb.value == "place" \
                and c.target is not None and d.target is not None and c.target.head is not None \
                and (d.target.head == c.target.head or (d.target.pron and d.target.ref is None)) \
                and not any(not l.spec.source for l in c.links) and any(not l.spec.source for l in d.links) \
                and d.boundary in ("comma", "stop") and not c.negated and not d.negated:
            if d.target.pron:
                d.target = c.target
            d.idx += [t.idx for t in c.toks if t.kind != PUNCT] + c.idx
            d.toks = c.toks + d.toks
            d.boundary = c.boundary
            continue
        out.append(c)
    return out


def _restated_side(c: "_Clause", prims: list[PrimitiveQuery]) -> bool:
    """Is the verbless clause ``c`` only a side already said, now with its viewer (", your
    left", ", my right")? Its sides must all be on one earlier primitive and it must name a
    viewer; then it adds that viewer only."""
    if c.verb is not None or c.target is not None or c.links or c.negated or not c.af or not c.cues:
        return False
    if not all(r in _SIDE_AF for r in c.af):
        return False
    return any(set(c.af) <= set(p.anchor_free) for p in prims)


def _restates(c: "_Clause", named: ObjectPhrase | None) -> bool:
    """Is verbless ``c`` an apposition that names the object just named again, more exactly
    ("the clipboard and the pen, the black pen", "put the glass on the tray, the round tray")?
    Same noun, after a comma, with no colour / size / material that clashes (a clash is
    another object: "the red mug, the blue mug"); a bare repeat names it again too ("the
    corkscrew, what's the word, the corkscrew")."""
    t = c.target
    if t is None or named is None or t.head is None or (t.generic and named.category != "object") or t.pron \
            or t.ref is not None or c.too \
            or c.boundary != "comma" or c.negated or c.af or t.count is not None or _opens_with_and(c):
        return False
    said = dict(named.attributes)
    # (a bare repeat is the same object too: a word search settling on the name, "the
    # corkscrew thing, yes, the corkscrew")
    return t.head == named.category and not any(k in said and said[k] != v for k, v in t.attrs.items())


def _gapped_destination(clauses: list["_Clause"], idx: int) -> list["_Link"]:
    """"put the fork, the knife and the spoon in the drawer": the destination of a list of
    objects is said once, after the last; the links of the first later clause in the list
    (verbless clauses opened by "and" or a comma, each naming an object) that has one."""
    for d in clauses[idx + 1:]:
        if d.boundary not in ("gap", "comma") or d.target is None or d.target.pron or d.negated \
                or (d.verb is not None and d.verb.text):
            return []
        dest = [l for l in d.links if not l.spec.source]
        if dest:
            return dest
    return []


def _quantifier_apposition(c: "_Clause") -> int | str | None:
    """The count a clause such as "both of them", "all of them", "all three of them" says of
    the plural before it (None when it is something else)."""
    words = [w for t in c.toks if t.kind not in (PUNCT, FILLER) for w in t.text.split()]
    if len(words) < 3 or words[-2:] not in (["of", "them"], ["of", "these"], ["of", "those"]):
        return None
    head = words[:-2]
    if head == ["both"]:
        return 2
    if head in (["all"], ["each"], ["every", "one"]):
        return "all"
    if len(head) == 2 and head[0] == "all" and head[1] in _NUMBER_VALUE:
        return _NUMBER_VALUE[head[1]]
    return None


def _opens_with_and(c: "_Clause") -> bool:
    """Is the clause's first word a coordinating "and" ("..., and the other one on the plate"):
    a further action, not an apposition?"""
    first = next((t for t in c.toks if t.kind not in (PUNCT, FILLER)), None)
    return first is not None and first.kind == AND


def _fronted_list(toks: list[Token], k: int) -> bool:
    """Is the "and" at ``toks[k]`` inside a list of objects said before a comma and the clause
    that acts on them ("the lemon and the lime, put them in the bowl", "Cup and saucer, both
    into the sink put")? The words up to the comma are only noun-phrase words, and the clause
    after it has a place verb with no object of its own (a plural pronoun or a floating
    "both" / "all" at most)."""
    j = k + 1
    while j < len(toks) and toks[j].kind in (DET, ADJ, SHADE, NOUN, WORD, NUM, AND, FILLER):
        j += 1
    if j >= len(toks) or toks[j].kind != PUNCT or toks[j].text != ",":
        return False
    rest = []
    for t in toks[j + 1:]:
        if t.kind in (PUNCT, SEQ):
            break
        rest.append(t)
    verb = next((t for t in rest if t.kind == VERB), None)
    if verb is None or verb.value != "place":
        return False
    objects = [t for t in rest if t.kind in (NOUN, WORD, ONE, ADJ, SHADE)]
    first_rel = next((i for i, t in enumerate(rest) if t.kind == REL), len(rest))
    return not [t for t in objects if rest.index(t) < first_rel] and all(
        t.kind in (FILLER, VERB, PARTICLE, REL) or t.text in _PLURAL_PRONOUNS for t in rest[:first_rel])


def _coordinated_subject(clauses: list["_Clause"], idx: int) -> "_Clause | None":
    """The clause whose verb a verbless clause ``idx`` shares as a coordinated subject ("the
    soup, the jam and the ketchup go in the basket"): the first later clause with a verb,
    opened by "and" after only verbless subject phrases, with its subject before the verb."""
    for d in clauses[idx + 1:]:
        if d.verb is None:
            if d.boundary in ("gap", "comma") and d.target is not None and d.target.head and not d.links \
                    and not d.negated:
                continue
            return None
        if d.boundary == "gap" and d.subject and d.verb.value == "place":
            return d
        if d.boundary == "comma" and d.verb.value == "place" and _shares_verb(d) and idx + 1 < len(clauses) \
                and (clauses[idx + 1] is d or clauses[idx + 1].boundary == "gap") and _verbless_list(clauses, idx):
            return d  # "the lemon and the lime, put them in the bowl": the list is the verb's object
        return None
    return None


def _speaker_remark(c: "_Clause", lex: Lexicon) -> bool:
    """Is a verbless clause a remark of the speaker about themselves ("sorry, I'm bad at typing",
    "I am useless with names")? Its first word (after apologies and correction words) is "I" /
    "I am" / "we", and its phrase is no object: no determiner, no attribute, no lexicon noun."""
    first = next((t for t in c.toks if t.kind != PUNCT and not (t.kind == FILLER and t.text in _CORRECTIONS)), None)
    t = c.target
    return first is not None and first.text in ("i am", "i", "we are", "we", "i was") and t is not None \
        and t.head is not None and not t.det and not t.attrs and not c.negated \
        and lex.canonical_category(t.head) is None and lex.canonical_category(t.head.split()[-1]) is None


def _holding_statement(c: "_Clause") -> bool:
    """Does the clause say what the robot holds ("you've got the red block now", "you are
    holding the cup", "you have the spoon")? "you" (or "you are"), then "have" / a holding
    verb, then the object; no request frame ("could you hold ..." is a filler and a verb)."""
    words = [t for t in c.toks if t.kind != PUNCT and t.text not in ("so", "ok", "okay", "right", "now", "um", "uh")]
    if len(words) < 3 or words[0].text not in ("you", "you are"):
        return False
    k = 1
    if words[k].text in ("have", "'ve") and words[0].text == "you":
        k += 1
        if words[k].kind != VERB:
            return c.verb is None and c.target is not None and not c.target.pron  # "you have the spoon"
    return words[k].kind == VERB and words[k].text in ("got", "holding", "carrying", "gripping") \
        and c.target is not None and not c.target.pron


def _existential(c: "_Clause") -> bool:
    """Does the clause open with "there is / are" ("there are like four glasses", "there's a
    bunch of cups here"): the scene described, not a request?"""
    for t in c.toks:
        if t.kind == FILLER and t.text in ("there is", "there are", "there 's"):
            return True
        if t.kind not in (PUNCT, FILLER):
            return False  # ("so, um, there's ...": fillers before it are the speaker's)
    return False


def _verbless_list(clauses: list["_Clause"], idx: int) -> bool:
    """Is clause ``idx`` in a list of objects that opens the instruction (after fillers only),
    none of them with a verb (walking back over the clauses opened by "and")? "take the spoon
    and the fork, put both in the drawer" is a pick list the later put distributes over, not a
    fronted list."""
    k = idx
    while k > 0 and clauses[k].boundary == "gap":
        k -= 1
    # the list opens the instruction (a filler-only clause before it is the speaker's: "um, the mug and ...")
    return all(c.verb is None for c in clauses[k:idx + 1]) and all(
        c.verb is None and c.target is None and not c.links and not c.af for c in clauses[:k])


def _shares_verb(d: "_Clause") -> bool:
    """Does the place clause ``d`` name no object of its own (none, a plural pronoun, or a
    floating "both" / "all"), only where the objects said before it go?"""
    t = d.target
    return (t is None or (t.pron and t.ref is None and t.pron_text in _PLURAL_PRONOUNS)) \
        and any(not l.spec.source for l in d.links)


def _subject_ahead(toks: list[Token], k: int) -> bool:
    """Does a noun phrase start at ``toks[k]`` and run into a verb (a floating "both" / "all"
    between allowed): the subject of its own clause?"""
    j = k
    while j < len(toks) and toks[j].kind in (DET, ADJ, NOUN, WORD, SHADE, NUM, FILLER):
        if toks[j].kind == DET and toks[j].text in ("both", "all", "each") and j > k:
            break
        j += 1
    if j == k or not any(t.kind in (NOUN, WORD) for t in toks[k:j]):
        return False
    if j < len(toks) and toks[j].kind == DET and toks[j].text in ("both", "all", "each"):
        j += 1
    return j < len(toks) and toks[j].kind == VERB and toks[j].value == "place"


def _destination_link(c: "_Clause") -> bool:
    """Does a verbless clause's first link say where its object goes: an unmarked in / on /
    into / onto / to phrase ("cup on the tray", "milk into the basket", "fork to right of
    plate": a directional relation said with "to")?"""
    if not c.links:
        return False
    l0 = c.links[0]
    if l0.attach != "target" or l0.marked or l0.negated or l0.spec.source or not l0.nps or l0.nps[0].head is None \
            and l0.nps[0].ref is None and not l0.nps[0].pron and not l0.nps[0].one:
        return False
    said = next((t.text for t in c.toks if l0.idx and t.idx == l0.idx[0]), "")
    return l0.relation in ("in", "on") or l0.spec.dest or (l0.relation in DIRECTIONAL and said.startswith("to "))


def _fronted_place(first: "_Clause", clauses: list["_Clause"]) -> bool:
    """"all the pencils, uh, into the mug", "both of the jars, hm, onto the shelf": a verbless
    phrase followed, in a clause of its own, by only a destination phrase (a strong one:
    into / onto / to; or in / on after a plural) is a place, not a pick described by it."""
    t = first.target
    if t is None or first.links or first.negated or t.head is None:
        return False
    k = clauses.index(first) + 1
    while k < len(clauses) and _aside(clauses[k]) and not clauses[k].cues:
        k += 1
    if k >= len(clauses):
        return False
    d = clauses[k]
    if d.boundary != "comma" or d.verb is not None or d.target is not None or not d.starts_with_rel or not d.links:
        return False
    l0 = d.links[0]
    if l0.spec.source or l0.negated or not l0.nps or l0.nps[0].head is None:
        return False
    return l0.spec.dest or (l0.relation in ("in", "on") and (t.count is not None or t.plural))


def _relation_after_np(toks: list[Token], k: int) -> bool:
    """Does the noun phrase starting at ``toks[k]`` run into a relation phrase (or end
    the clause as an ellipsis: "... and the apple too")?"""
    if k < len(toks) and toks[k].kind == FILLER and toks[k].text in _TOO_WORDS:
        return True  # "... and so does the apple", "... and also the pear"
    while k < len(toks) and toks[k].kind in (DET, ADJ, NOUN, WORD, ONE, NUM, SHADE, ORD, THAT) or (
            k + 1 < len(toks) and toks[k].kind == AND and toks[k - 1].kind == ADJ and toks[k + 1].kind == ADJ) or (
            k < len(toks) and toks[k].kind == AF and isinstance(toks[k].value, str)):
        k += 1
    if toks[k - 1].text in _SAME_WORDS:
        return True  # "... and also the pear same"
    if k < len(toks) and toks[k].kind == VERB:
        return True  # "... and the spoon goes next to it": the phrase is the subject of its own clause
    there = k
    while k < len(toks) and toks[k].text in ("there", "here", "in there", "in here", "over there", "over here"):
        k += 1  # "... and the spoon there too", "... and the pencil in there"
    if k < len(toks) and toks[k].kind == FILLER and toks[k].text in _TOO_WORDS:
        return True
    if k > there and (k >= len(toks) or toks[k].kind in (PUNCT, AND, SEQ)):
        return True
    while k < len(toks) and (toks[k].kind in (MARKER, FILLER) or toks[k].text == ","):
        k += 1
    return k < len(toks) and toks[k].kind in (REL, AF, ITS)


#: Words closing an elliptic clause that repeat the previous destination.
_SAME_WORDS = ("same", "similarly", "likewise")
_TOO_WORDS = ("too", "as well", "also", "likewise", "similarly", "the same way", "in the same way", "so does", "so do",
              "the same goes for", "same goes for", "same for", "same with", *V.SAME_WITH_PHRASES)


#: Relation words a verb-final clause says after their landmark ("the bowl inside put", "it plate
#: on top put"): a postposition, read as the preposition before the landmark.
_POSTPOSITIONS = ("inside", "in", "into", "on", "onto", "on top", "atop", "under", "underneath", "beneath", "behind",
                  "beside", "next to", "near")
#: Kinds a landmark said before its postposition is made of (a determiner opens it).
_POSTPOSED_NP = (NOUN, WORD, ADJ, SHADE, NUM, ORD, POSS, THAT)


def _verb_first(body: list[Token], v: int) -> list[Token]:
    """A clause in verb-final order -- the object and the destination said before the verb, as
    in learner English or a topic-first order ("the green apple take", "bowl inside please put",
    "it plate on top put", "other bowl give me") -- in verb-first order: the verb (with a
    recipient "me" or a particle right after it) moved before the words it follows, and a
    postposition at the end of those words ("bowl inside", "plate on top") moved before its
    landmark. The tokens keep their positions (``idx``, offsets), so spans and coverage read
    the instruction as said. Only a clause that needs it moves: ``body[v]`` is the clause's
    only verb, a pick or place verb with only punctuation and fillers after it, and the words
    before it either open with a relation (the object said in an earlier clause) or end in a
    postposition; any other order before the verb ("the plate white take", "the apple in the
    bowl put") is read by the verb's rules for a phrase said before it."""
    verb = body[v]
    if verb.value not in ("pick", "place") or verb.text.split()[0] not in _VERB_FINAL:
        return body
    k = v + 1
    while k < len(body) and body[k].kind in (ME, PARTICLE):
        k += 1
    said = [i for i in range(v) if body[i].kind not in (PUNCT, FILLER)]
    if len(said) == 1 and body[said[0]].kind == DET and body[said[0]].text in ("both", "all", "each") \
            and k < len(body) and body[k].kind == REL:
        # "..., both put in the drawer": a floating quantifier before the verb is its object
        i = said[0]
        return body[:i] + body[i + 1:v] + body[v:k] + [body[i].again(PRON)] + body[k:]
    if any(t.kind not in (PUNCT, FILLER) for t in body[k:]) or any(t.kind == VERB for t in body[:v]):
        return body
    lead = 0
    while lead < v and body[lead].kind in (PUNCT, FILLER):
        lead += 1
    pre = body[lead:v]
    if not pre:
        return body
    q = 1 if pre[0].kind == DET and pre[0].text in ("all", "both", "each") else 0
    if q < len(pre) and pre[q].kind == REL and not pre[q].value.source:
        # "(all) inside the basket put": no object said here; a floating "both" / "all" is the object
        # ("both of them") once the verb is before it
        pre = [pre[0].again(PRON)] + pre[1:] if q else pre
        return body[:lead] + body[v:k] + pre + body[k:]
    if pre[0].kind not in _NP_START:
        return body
    last = max(j for j, t in enumerate(pre) if t.kind not in (PUNCT, FILLER))
    r = pre[last]
    if r.kind == REL and r.text in _POSTPOSITIONS and last > 0 and pre[last - 1].kind in (NOUN, WORD):
        s = last - 1
        while s > 0 and pre[s - 1].kind in _POSTPOSED_NP + (DET,) and pre[s].kind != DET:
            s -= 1
        if s > 0 or pre[0].kind == DET or last == 1:
            # the landmark opens after an earlier phrase or a determiner ("it plate on top", "the
            # bowl inside"); two bare nouns ("apple bowl inside") may be one name: left as said
            return body[:lead] + body[v:k] + pre[:s] + [r] + pre[s:last] + pre[last + 1:] + body[k:]
    return body  # "the plate white take": read by the verb's own rules for a phrase before it


def _chunk_clause(toks: list[Token], boundary: str, lex: Lexicon) -> _Clause:
    c = _Clause(toks=toks, boundary=boundary)
    body = [t for t in toks if t.kind != CUE]
    c.cues = [t.value for t in toks if t.kind == CUE]
    c.idx = [t.idx for t in toks if t.kind == CUE]
    # "on my left side but for you the left": the contrast of two viewpoints is their conflict
    c.idx += [t.idx for t, u in zip(toks, toks[1:]) if t.kind == STOP and t.text in ("but", "whereas") and (
        u.kind == CUE or (u.kind == AF and isinstance(u.value, V.RelSpec) and u.value.frame))]  # ("... but your left")
    c.too = any(t.kind == FILLER and t.text in _TOO_WORDS for t in toks)
    content = [t for t in toks if t.kind not in (PUNCT, FILLER)]
    if len(content) > 1 and content[-1].text in _SAME_WORDS and content[-2].kind in (NOUN, WORD, DET):
        c.too = True  # "... and also the pear same", "the pear the same way": the same destination
        c.idx += [t.idx for t in content[-2:] if t.text in ("same", "the") or t.text in _SAME_WORDS]
    c.there = next((t.idx for t in toks if t.kind in (FILLER, PARTICLE, UNREP)
                    and t.text in ("there", "here", "in there", "over there", "over here")), None)
    v = next((k for k, t in enumerate(body) if t.kind == VERB), None)
    if v is not None and v > 0:
        body = _verb_first(body, v)
        v = next(k for k, t in enumerate(body) if t.kind == VERB)
    w = next((k for k, t in enumerate(body) if t.kind == STOP and t.text == "where"), None)
    if v is None and w is not None and w > 1 and body[w - 1].text in ("is", "are") \
            and body[-1].text in ("goes", "go", "belongs", "belong") and body[-1].kind in (FILLER, VERB, WORD):
        # "the top shelf is where the jar goes": the object goes into the place named first
        place = _Chunker(body[:w - 1], lex).np()
        obj_ch = _Chunker(body[w + 1:-1], lex)
        obj = obj_ch.np()
        if place is not None and obj is not None and place.head is not None and obj.head is not None \
                and obj_ch.i == len(obj_ch.t):
            rel = "in" if lex.is_container(place.head) else "on" if lex.is_support(place.head) else "near"
            c.verb = Token(VERB, "", "place")
            c.target = obj
            c.links = [_Link(rel, [place], "target", V.RelSpec(relation=rel, dest=True, by_kind=True))]
            c.idx += [body[w - 1].idx, body[w].idx, body[-1].idx]
            return c
    if v is None:
        body = _postposed_negation(body, boundary)
        ch = _Chunker(body, lex)
        while (t0 := ch.peek()) is not None and (t0.kind in (FILLER, MARKER, STOP, AND, PARTICLE, ME) or (
                t0.kind == DET and t0.text in ("any", "all")
                and (t1 := ch.peek(1)) is not None and t1.kind == STOP and t1.text in _NEGATIONS + ("but",))):
            if t0.text == "no" and boundary in ("comma", "stop") and (t1 := ch.peek(1)) is not None \
                    and t1.kind == DET and t1.text in ("the", "a", "an"):
                c.correction = True  # "pick the red cup, no the blue one"
                c.idx.append(t0.idx)
            elif t0.kind == STOP and (t0.text in _NEGATIONS or (t0.text == "but" and (
                    ch._neg_ahead(1) or (ch.i > 0 and body[ch.i - 1].text in ("any", "all"))))):
                c.negated = True  # "..., not the red one" / "except the blue one" / "any but black"
                c.idx.append(t0.idx)
            elif t0.kind == STOP and t0.text == "but" and ch.at(REL, AF, k=1):
                c.idx.append(t0.idx)  # "the cup on my left, but on your left too": one more constraint
            ch.i += 1
        if c.negated and ch.at(OF) and (a1 := ch.peek(1)) is not None and a1.kind == ADJ \
                and a1.value[0] in ("material", "color") and all(t.kind in (PUNCT, FILLER) for t in body[ch.i + 2:]):
            # "..., not of wood": the material (colour) said with "of" ("the jug of metal")
            c.target = _NP(attrs={a1.value[0]: a1.value[1]}, idx=[body[ch.i].idx, a1.idx])
            return c
        head = ch.peek()
        if head is not None and head.text in _AVOID_VERBS:
            # "avoid touching the kettle; instead, fetch the teapot": how (not) to act, which
            # the program cannot carry: reported on the action asked for (it then clarifies)
            c.unknown_verb = c.avoid = True
            return c
        pose = head is not None and head.kind == WORD and boundary == "comma" \
            and head.text not in V.UNSUPPORTED_VERBS and _absolute_tail(body[ch.i + 1:])
        if head is not None and head.kind == NOUN and " " not in head.text and ch.i + 1 < len(body) \
                and body[ch.i + 1].kind in (DET, PRON) and body[ch.i + 1].text in ("the", "a", "an", "it", "them") \
                and ch.i == 0 and (boundary in ("and", "gap", "seq") or (
                    boundary in ("start", "stop") and body[-1].text in _RESULT_STATES)):
            # "scan and bag the apples", "glue the lid shut": a noun used as a verb the robot does not know
            # (at the start only with a result state at the end: "Tape, the red one" stays an object)
            c.unknown_verb = True
            ch.i += 1
        elif head is not None and not pose and (head.kind == WORD or head.kind == SHADE and (h1 := ch.peek(1)) is not None
                                                  and h1.kind == PRON and h1.text in ("it", "them") or (
                head.kind == ADJ and head.value[0] not in ("color", "size", "material"))) \
                and (((h1 := ch.peek(1)) is not None and (h1.kind in (DET, THAT, PRON, PARTICLE) or (
                    h1.kind == REL and h1.text in ("off", "on", "up", "down", "out", "over")
                    and (ch.i == 0 and boundary in ("seq", "and", "runon") or head.text in V.UNSUPPORTED_VERBS))))
                     or (head.text in V.UNSUPPORTED_VERBS and all(
                         t.kind in (PUNCT, FILLER, NOUN, WORD, ADJ, PRON) for t in body[ch.i + 1:])
                         and (ch.i + 1 >= len(body) or body[ch.i + 1].kind in (NOUN, WORD, PRON, FILLER))
                         and boundary in ("start", "stop", "seq", "and", "comma"))):
            c.unknown_verb = True
            ch.i += 1  # "blorp the banana": an unknown verb or filler, not the head noun (reported)
        first = ch.peek()
        c.starts_with_rel = first is not None and first.kind in (REL, AF)
        front = _fronted_side(body, ch.i)
        if front is not None:
            # "from right the third kettle, grab it": the counting end said before the ranked phrase
            save, ch.i = ch.i, ch.i + front[0]
            np0 = ch.np()
            if np0 is not None and np0.rank is not None and not np0.from_end and not any(r in _SIDE_AF for r in np0.af):
                np0.af.append(front[1])
                np0.af_idx += [t.idx for t in body[save:save + front[0]]]
                c.cues += [front[2]] if front[2] else []
                c.starts_with_rel = False
                c.target = np0
            else:
                ch.i = save
        if c.target is None:
            c.target = ch.np()
        np_end = ch.i
        ch.chain(c.links, c.af, c.cues, c.target, c.idx)
        c.stranded = ch.stranded
        c.absolute = boundary == "comma" and c.target is not None and not c.target.det and not c.links \
            and c.target.head is not None and _absolute_tail(body[np_end:])
        return c
    neg = next((t for t in reversed(body[:v]) if t.kind != FILLER), None)
    if body[v].value == "want" and neg is not None and neg.kind == STOP and neg.text in _PROHIBITING:
        # "I don't want the green mug, hand me ...": a rejected description, as "not the green mug"
        ch = _Chunker(body[v + 1:], lex)
        c.negated = True
        c.idx += [neg.idx, body[v].idx]
        c.target = ch.np()
        ch.chain(c.links, c.af, c.cues, c.target, c.idx)
        return c
    c.verb = body[v]
    c.idx.append(body[v].idx)
    pre = _Chunker(body[:v], lex)
    pre.skip(FILLER, MARKER, STOP, ME, PARTICLE)
    pre_np = pre.np()
    pre_links: list[_Link] = []
    pre_af: list[str] = []
    pre_idx: list[int] = []
    if pre_np is not None:
        pre.chain(pre_links, pre_af, c.cues, pre_np, pre_idx)
    ch = _Chunker(body[v + 1:], lex, placing=c.verb.value == "place")
    ch.skip(PARTICLE, ME, FILLER, STOP)
    to_tok, me_tok = ch.peek(), ch.peek(1)
    if to_tok is not None and to_tok.kind == REL and to_tok.text == "to" and me_tok is not None \
            and me_tok.kind == ME:
        c.idx += [to_tok.idx, me_tok.idx]
        ch.i += 2  # "give to me the bottle"
    c.subject_pron = pre_np is not None and pre_np.pron and pre_np.ref is None
    c.target = ch.np()
    ch.skip(PARTICLE, ME)
    if c.target is not None and c.target.pron and ch.at(PARTICLE):
        ch.i += 1
    ch.chain(c.links, c.af, c.cues, c.target, c.idx)
    if c.target is None and c.links and ch.at(DET, ADJ, NOUN, SHADE) \
            and c.verb.value == "place":
        late = ch.np()  # "put in the basket the apple": the object said after its destination
        if late is not None and late.head is not None and not late.pron:
            c.target = late
    if c.verb.text in _HOLDING_VERBS and c.links and c.target is not None and not c.target.pron:
        said = next((t.text for t in c.toks if c.links[0].idx and t.idx == c.links[0].idx[0]), "")
        if said in ("above", "over", "up over", "high above"):
            # "hold the cup above the bowl": where to hold it, not which cup (the cup on the bowl);
            # no primitive carries a held pose, so the phrase is reported (the pick clarifies)
            c.links = []
    rest = [t for t in ch.t[ch.i:] if t.kind not in (PUNCT, FILLER)]
    if c.target is not None and not c.links and len(rest) == 1 and rest[0].text in _RESULT_STATES:
        # "yank the cupboard open", "push the lid shut": the action is opening / closing, not a pick
        c.verb, c.unknown_verb = None, True
        return c
    if pre_np is not None and not pre_np.pron and (c.target is None or c.target.empty or c.target.pron):
        # "the lemon right of the cup is the one to pick" / "the apple near the bowl, pick it up"
        c.target, c.links, c.af = pre_np, pre_links + c.links, pre_af + c.af
        c.idx += pre_idx
        c.subject, c.pre_links = True, len(pre_links)
        if (q := pre.peek()) is not None and q.kind == DET and q.text in ("both", "all", "each"):
            c.idx.append(q.idx)  # "the jam and the honey both go in the crate": a floating quantifier
    return c


# ----------------------------------------------------------------------------------------
# Primitives
# ----------------------------------------------------------------------------------------

class ParseFailure(Exception):
    """Internal: the instruction cannot become a program; the message is the Program's
    ``error``. Never escapes :meth:`OfflineParser.parse`."""


#: Words that, right before a verb (fillers between allowed), forbid its action.
_PROHIBITING = ("not", "never", "dont")


def _refuse_prohibitions(toks: list[Token]) -> None:
    """A negated command ("do not put the knife in the sink", "don't grab the red mug",
    "never drop the glass") asks for no action: the instruction is refused with an error
    naming the words, never parsed into the action it forbids. This holds also when another
    clause asks for something ("don't take the red cup, take the blue one"): the contrast it
    draws is not carried, and executing the forbidden clause would be the worst reading.
    ("don't forget to ..." is a filler phrase, so it never gets here.)"""
    for k, tok in enumerate(toks):
        if tok.kind != VERB:
            continue
        j = k - 1
        while j >= 0 and toks[j].kind == FILLER:
            j -= 1
        if tok.value == "want":
            continue  # "I don't want the green mug, ...": a rejected object, no forbidden action
        if j >= 0 and toks[j].text in _PROHIBITING and toks[j].kind in (STOP, WORD, FILLER):
            raise ParseFailure(f"a prohibition asks for no action: {toks[j].text!r} before {tok.text!r}")


class OfflineParser:
    """The default parser: deterministic, offline, well under a millisecond per typical
    instruction.

    ``max_words`` (keyword-only, default 2000) caps the words read from one instruction;
    longer input is cut with a logged warning rather than refused.
    """

    def __init__(self, *, max_words: int = 2000):
        if max_words < 1:
            raise ValueError("max_words: must be at least 1")
        self.max_words = max_words
        self._t = _tables()

    # -- public ---------------------------------------------------------------------------
    def parse(self, instruction: str) -> Program:
        """Parse one instruction; never raises on bad input (see module docstring)."""
        if not isinstance(instruction, str):
            return Program(str(instruction), (), "instruction must be a string")
        try:
            return self._parse(instruction)
        except ParseFailure as e:
            return Program(instruction, (), str(e))
        except QueryError as e:
            return Program(instruction, (), f"could not build a valid primitive: {e}")
        except RecursionError:  # pragma: no cover - defensive
            return Program(instruction, (), "instruction too complex to parse")
        except Exception as e:  # pragma: no cover - a parser bug must not crash the caller
            log.error("offline parser failed on %r: %r", instruction[:200], e)
            return Program(instruction, (), f"internal parser error ({type(e).__name__}); please rephrase")

    def tokens(self, instruction: str) -> list[Token]:
        """The tagged token stream (for debugging and the readable CLI view)."""
        words, spans = self._words(instruction)
        return tag(words, self._t, spans)

    # -- internals ------------------------------------------------------------------------
    def _words(self, instruction: str) -> tuple[list[str], list[tuple[int, int]]]:
        items = normalise_spans(instruction)
        if len(items) > self.max_words:
            cut = max((k for k in range(self.max_words)
                       if items[k][0] in (",", ".", ";", "!", "?", "and", "then")), default=self.max_words)
            log.warning("instruction has %d words; reading the first %d", len(items), cut)
            items = items[:cut]
        return _number_homophones([correct_word(w, self._t) for w, _, _ in items], self._t), \
            [(a, b) for _, a, b in items]

    def _parse(self, instruction: str) -> Program:
        words, spans = self._words(instruction)
        if not [w for w in words if w not in ",;.!?:"]:
            raise ParseFailure("empty instruction")
        toks = tag(words, self._t, spans)
        _refuse_prohibitions(toks)
        raw_clauses = _clause_tokens(toks)
        clauses = [_chunk_clause(ct, b, self._t.lex) for ct, b in raw_clauses]
        clauses = _restarted_actions(_self_corrections(clauses, self._t.lex))
        _fronted_end(clauses)
        clauses = _region_aside(_excluded_conjuncts(clauses))
        for c, d in zip(clauses, clauses[1:]):
            t, u = c.target, d.target
            if d.boundary == "gap" and t is not None and u is not None and t.head is None and not t.one \
                    and not t.pron and t.ref is None and (t.attrs or t.af) and u.head is not None and not u.generic:
                t.head = u.head  # "put the red and the blue block in the box": the noun is said once
        for c, (ct, _) in zip(clauses, raw_clauses):
            k = ct[0].idx - 1  # "put the apple in the bowl and also the pear": "also" repeats the place
            while k >= 0 and toks[k].kind in (PUNCT, FILLER) and toks[k].text not in ("also", "too"):
                k -= 1
            if k >= 0 and (toks[k].kind == SEQ or toks[k].kind == FILLER) and "also" in toks[k].text.split():
                c.too = True
        any_verb = any(c.verb is not None for c in clauses)
        if not any_verb:
            clauses = self._fragment(clauses, closed=bool(toks) and toks[-1].kind == PUNCT and toks[-1].text in ".!")
        used: set[int] = set()
        prims: list[tuple[PrimitiveQuery, list[str]]] = []
        owner: dict[int, list[int]] = {}  # clause position -> indices of the primitives it gave
        distribute: set[int] = set()  # place primitives of "... and put them in the basket"
        merged_into: dict[int, int] = {}  # clause position -> the clause that took its phrase
        avoided: list[int] = []  # clauses of a verb of avoidance (reported on the next action)
        order = {id(c): k for k, c in enumerate(clauses)}
        step_cued: set[int] = set()
        for k, c in enumerate(clauses):
            # "grab the left cup, then, from the camera's view, put it behind the bowl": a cue-only
            # clause right after a sequence marker belongs to the step it opens, not to the sentence
            j = c.toks[0].idx - 1 if c.toks else -1
            while j >= 0 and toks[j].kind in (PUNCT, FILLER):
                j -= 1
            nxt_c = clauses[k + 1] if k + 1 < len(clauses) else None
            if c.verb is None and c.target is None and not c.links and not c.af and c.cues and j >= 0 \
                    and toks[j].kind == SEQ and any(d.verb is not None for d in clauses[:k]) \
                    and nxt_c is not None and nxt_c.verb is not None and not nxt_c.cues:
                nxt_c.cues = list(c.cues)
                nxt_c.idx += [t.idx for t in c.toks if t.kind == CUE]
                c.cues = []
                step_cued.add(id(nxt_c))
        sentence_cue = next((cue for c in clauses if id(c) not in step_cued and not c.absolute for cue in c.cues), None)
        global_cues: list[str] = []
        last_target: ObjectPhrase | None = None
        pending: _Clause | None = None
        last_verb: Token | None = None
        last_links: list[_Link] = []
        errors: list[str] = []
        shared: dict[int, int] = {}  # place clause whose verb a fronted list took -> its last member
        for idx, c in enumerate(clauses):
            if id(c) in shared:
                # "the lemon and the lime, put them in the bowl": each member got the verb and the destination
                used.update(c.idx + (c.target.all_idx() if c.target is not None else []))
                merged_into[order[id(c)]] = shared[id(c)]
                continue
            if _holding_statement(c) and any(d.verb is not None and d.verb.value == "place"
                                             for d in clauses[idx + 1:]):
                # "you've got the red block now, put it on the green one": what the robot holds, said as
                # a statement, asks for nothing; the place after it moves the held object
                used.update(t.idx for t in c.toks)
                continue
            if c.verb is None and prims and _speaker_remark(c, self._t.lex):
                # "..., sorry, I'm bad at typing": the speaker about themselves names no object (no second pick)
                used.update(t.idx for t in c.toks)
                continue
            if c.verb is None and c.avoid and any(d.verb is not None for d in clauses[idx + 1:]):
                avoided.append(order[id(c)])
                continue
            if c.verb is None and c.unknown_verb:
                if not prims:
                    raise ParseFailure("no action verb found" if not any_verb
                                       else f"no action verb found in '{c.text}'")
                continue  # "... and then turn off the stove": an action the parser does not know
            if c.verb is None and c.absolute and prims:
                continue  # "..., label facing outward": how it ends up (reported on the primitive before)
            if c.verb is None:
                if c.negated and c.target is None and not c.links and not c.af:
                    used.update(c.idx)  # "no, not the green one": an interjection
                if c.cues and sentence_cue is not None:
                    used.update(t.idx for t in c.toks if t.kind == CUE)  # a sentence-level cue
                if c.target is None and not c.links and not c.af:
                    global_cues += c.cues
                    continue  # cue-only / filler-only clause
                if c.target is not None and c.target.pron and c.target.ref is None and not c.links and not c.af \
                        and pending is not None:
                    continue  # "the apple on the plate, yeah that one, pick it up"
                if pending is not None and pending.target is not None and c.target is not None and c.target.one \
                        and not c.target.head and not c.negated and c.boundary == "comma" and not any(
                            k in pending.target.attrs and pending.target.attrs[k] != v for k, v in c.target.attrs.items()):
                    # "the cup, the red one, the one near the plate, grab it": appositions describe it
                    for k2, v2 in c.target.attrs.items():
                        pending.target.attrs.setdefault(k2, v2)
                    pending.target.idx += c.target.idx
                    pending.target.af += c.target.af
                    pending.target.af_idx += c.target.af_idx
                    pending.links, pending.af = pending.links + c.links, pending.af + c.af
                    pending.idx += c.idx
                    merged_into[order[id(c)]] = order[id(pending)]
                    continue
                if pending is not None and (c.target is None or (c.target.pron and c.target.ref is None)) \
                        and (c.links or c.af) and not c.negated:
                    # "the bottle, it is on the left, take it": a further description of the phrase
                    pending.links, pending.af = pending.links + c.links, pending.af + c.af
                    pending.idx += c.idx
                    pending.cues += c.cues
                    merged_into[order[id(c)]] = order[id(pending)]
                    continue
                if c.negated and pending is not None and c.target is not None and not c.links:
                    assert pending.target is not None  # a clause is made pending with its target
                    pending.target.exclude.append(c.target)  # "the blorpus, not the black one, grab it"
                    pending.idx += c.idx
                    owner[order[id(c)]] = []
                    merged_into[order[id(c)]] = order[id(pending)]
                    continue
                later = next((d for d in clauses[idx + 1:] if d.verb is not None), None)
                if c.negated and not prims and c.target is not None and not c.links and not c.target.pron \
                        and (c.target.head or c.target.attrs or c.target.one) and later is not None \
                        and later.target is not None and not later.target.pron and later.target.ref is None:
                    # "not the spoon, give me the fork", "I don't want the green mug, hand me a
                    # different cup": an exclusion of the object asked for next; its contrast word
                    # ("different", "other") only marks the contrast
                    if c.target.head is not None and not c.target.attrs and not c.target.generic \
                            and c.target.rank is None and not c.target.af and not c.target.exclude \
                            and later.target.other and not later.target.attrs \
                            and later.target.head in (None, c.target.head):
                        # "not this bowl, give me the other bowl", "this jar no, the other one take": the
                        # other one of that kind (as "not that jar, the other one"), never an exclusion of
                        # every bowl
                        later.target.head = c.target.head
                        later.target.idx += c.target.all_idx()
                        later.idx += c.idx
                        merged_into[order[id(c)]] = order[id(later)]
                        continue
                    later.target.exclude.append(c.target)
                    later.target.other = False
                    if later.target.one and later.target.head is None and c.target.head is not None \
                            and not c.target.generic and c.target.attrs:
                        # "not the green hose, pass the grey one": told apart by a modifier, so "one" is
                        # the same kind (as "not the red cable, the black one")
                        later.target.head = c.target.head
                    later.idx += c.idx
                    merged_into[order[id(c)]] = order[id(later)]
                    continue
                nxt = next((d for d in clauses[idx + 1:] if not _aside(d)
                            and not (d.verb is None and d.negated and not d.links)
                            and not (d.verb is None and (d.target is None or (d.target.pron and d.target.ref is None))
                                     and (d.links or d.af) and d.boundary in ("comma", "stop"))
                            and not (d.verb is None and d.target is not None and d.target.one and not d.target.head
                                     and not d.negated and d.boundary == "comma")), None)
                nt0 = nxt.target if nxt is not None and nxt.verb is not None else None
                if c.target is not None and c.target.head and not c.negated and not c.links \
                        and (c.target.plural or _existential(c)) and nt0 is not None and nt0.head is None \
                        and not nt0.pron and nt0.ref is None \
                        and (nt0.one or nt0.af or nt0.rank is not None or nt0.sup is not None):
                    # "the candles, um, could you grab the tallest one", "there are four glasses, I want the
                    # third one from my left": the set named first gives the noun the ranked one leaves out
                    nt0.head = c.target.head
                    used.update(c.idx + c.target.all_idx() + ([t.idx for t in c.toks] if _existential(c) else []))
                    merged_into[order[id(c)]] = order[id(nxt)]
                    continue
                if c.target is not None and _existential(c) and not c.negated and not c.links \
                        and not (nt0 is not None and nt0.pron) and any(d.verb is not None for d in clauses[idx + 1:]):
                    # "there are three cups here, take the red cup": the scene described, no request (its
                    # words are read; "there's a cup, take it" keeps the cup as the pronoun's antecedent)
                    used.update(t.idx for t in c.toks)
                    merged_into[order[id(c)]] = order[id(nxt)] if nxt is not None else order[id(c)]
                    continue
                if c.target is not None and c.target.head and not c.negated and nxt is not None \
                        and nxt.verb is not None and nxt.verb.value == "place" and nxt.there is not None \
                        and nxt.target is not None and not any(not l.spec.source for l in nxt.links):
                    # "the back burner, put the kettle there": the fronted phrase is the destination
                    nxt.links = nxt.links + [_Link("on", [c.target], "target", V.RelSpec(relation="on", by_kind=True),
                                                   idx=[nxt.there] + c.idx)]
                    nxt.links[-1].relation = "in" if self._t.lex.is_container(c.target.head) else "on"
                    merged_into[order[id(c)]] = order[id(nxt)]
                    continue
                back = next((l for l in (nxt.links if nxt is not None and nxt.verb is not None
                                         and nxt.verb.value == "place" else [])
                             if not l.spec.source and l.nps[0].pron and l.nps[0].ref is None
                             and l.nps[0].pron_text in (None, "that", "this", "it", "that one", "this one")), None)
                if c.target is not None and c.target.head and not c.negated and back is not None \
                        and nxt is not None and nxt.target is not None and not nxt.target.pron and not c.links:
                    # "the big tray, set the mug on that": the pronoun points back at it
                    back.nps = [c.target] + back.nps[1:]
                    back.idx = back.idx + c.idx
                    merged_into[order[id(c)]] = order[id(nxt)]
                    continue
                if c.target is not None and (c.target.head or c.target.one) and nxt is not None \
                        and not (prims and c.target.one and not c.target.head and c.boundary == "comma") \
                        and nxt.verb is not None and (
                            (nxt.target is not None and nxt.target.pron and nxt.target.ref is None)
                            or (nxt.target is None and not nxt.links and not nxt.af)
                            or (nxt.target is None and nxt.subject_pron)
                            or (nxt.target is None and nxt.verb.value == "place" and nxt.links
                                and not any(l.spec.source for l in nxt.links))) \
                        and not c.negated and c.boundary != "gap":
                    # "the orange near the bowl, grab it" / "bowl two from left. take" / "the pear, put
                    # on the plate": the fronted phrase is the object of a verb that names none
                    pending = c
                    continue
                nt = nxt.target if nxt is not None and nxt.verb is not None else None
                if c.target is not None and c.target.head and nt is not None and nt.head == c.target.head \
                        and not nt.pron and nt.ref is None and not c.negated and c.boundary != "gap" \
                        and not any(k2 in nt.attrs and nt.attrs[k2] != v2 for k2, v2 in c.target.attrs.items()):
                    # "the kettle, uh, grab the kettle": the fronted phrase is the object the verb names again
                    assert nxt is not None
                    for k2, v2 in c.target.attrs.items():
                        nt.attrs.setdefault(k2, v2)
                    nt.idx += c.target.all_idx()
                    nt.af += c.target.af
                    nt.af_idx += c.target.af_idx
                    nxt.links, nxt.af, nxt.idx = c.links + nxt.links, c.af + nxt.af, nxt.idx + c.idx
                    nxt.pre_links += len(c.links)
                    nxt.cues = c.cues + nxt.cues
                    merged_into[order[id(c)]] = order[id(nxt)]
                    continue
                named = prims[-1][0].anchors[0].phrase if prims and prims[-1][0].action == "place" \
                    and prims[-1][0].anchors else (prims[-1][0].target if prims else None)
                subj = _coordinated_subject(clauses, idx)
                if subj is not None and c.target is not None and c.target.head and not c.links:
                    # "the jam and the honey both go in the crate": each subject goes there
                    verb = subj.verb
                    assert verb is not None  # _coordinated_subject returns a clause with a verb
                    c.verb = verb
                    c.links = [l for l in subj.links[subj.pre_links:] if not l.spec.source]
                    if subj.boundary == "comma":
                        shared[id(subj)] = order[id(c)]
                elif prims and _restated_side(c, [p for p, _ in prims]):
                    # "put the left pillow on the bed, your left": the side said before, now with its
                    # viewer: a cue of the primitive that has that side, never a second side elsewhere
                    used.update(c.idx)
                    k_side = max(k for k, (p, _) in enumerate(prims) if set(c.af) <= set(p.anchor_free))
                    prims[k_side] = (prims[k_side][0], prims[k_side][1] + c.cues)
                    owner[order[id(c)]] = [k_side]
                    continue
                elif prims and (c.starts_with_rel or c.negated or c.fragment
                              or (c.target is not None and c.target.one and c.boundary in ("comma", "stop")
                                  and not _opens_with_and(c))
                              or (c.target is not None and c.target.head and not c.target.generic
                                  and c.boundary in ("comma", "stop") and not c.links and not c.af
                                  and named is not None and named.category == "object" and not c.too
                                  and not c.target.pron and c.target.ref is None)
                              or _restates(c, named)
                              or (c.target is None and (c.links or c.af))
                              or (c.verb is None and c.target is not None and c.target.generic and c.target.exclude
                                  and c.boundary in ("comma", "stop") and not c.links and not c.af
                                  and c.target.count is None)):
                    # (the last: "pass me a book, anything but the dictionary": the exclusion narrows it)
                    prims[-1] = (self._append(prims[-1][0], c, used), prims[-1][1] + c.cues)
                    owner[order[id(c)]] = [len(prims) - 1]
                    continue
                elif last_verb is not None and c.target is not None and (c.target.head or c.target.one) \
                        and (c.boundary in ("seq", "comma", "and", "gap") or c.too):
                    c.verb = last_verb  # "pick the apple, then the banana"
                    prev_place = bool(prims) and prims[-1][0].action == "place"
                    for j in range(idx + 1, len(clauses)):
                        d = clauses[j]  # "... and the pudding, uh, to the right of it": its destination follows
                        if _aside(d) and not d.cues:
                            continue
                        dt = d.target
                        if not c.links and d.verb is None and dt is not None and dt.same is not None \
                                and dt.head is not None and not dt.attrs and not d.links and d.boundary == "comma" \
                                and prims and prims[-1][0].action == "place" and prims[-1][0].anchors \
                                and (prims[-1][0].anchors[0].phrase.category or "").split()[-1:] \
                                == dt.head.split()[-1:]:
                            # "... then the pencil, same cup": the previous destination again
                            c.too = True
                            c.idx += dt.all_idx() + [dt.same]
                            d.target = None
                            merged_into[order[id(d)]] = order[id(c)]
                            break
                        if c.links or d.verb is not None or d.target is not None or not d.starts_with_rel \
                                or d.boundary != "comma" or not (d.links or d.af):
                            break
                        c.links, c.af, c.cues, c.idx = c.links + d.links, c.af + d.af, c.cues + d.cues, c.idx + d.idx
                        d.links, d.af, d.cues, d.starts_with_rel = [], [], [], False
                        merged_into[order[id(d)]] = order[id(c)]
                    dirs = [r for r in c.af + c.target.af if r in _AF_TO_REL]
                    if prev_place and dirs and not c.links:
                        # "put the cup on the plate and the spoon to the left": beside the destination;
                        # "put the cup on the left and the plate on the right": the other table region
                        c.af = [r for r in c.af if r != dirs[0]]
                        if dirs[0] in c.target.af:
                            k = c.target.af.index(dirs[0])
                            c.target.af.pop(k)
                            c.idx.append(c.target.af_idx.pop(k))
                        if prims[-1][0].anchors[0].phrase.is_region:
                            c.links = [_Link("on", [_NP(head="table", region=_AF_REGION[dirs[0]])], "target",
                                             V.RelSpec(relation="on", dest=True))]
                        else:
                            c.links = [_Link(_AF_TO_REL[dirs[0]], [_NP(ref="destination")], "target",
                                             V.RelSpec(relation=_AF_TO_REL[dirs[0]], dest=True))]
                    elif prev_place and (c.too or c.stranded) and not c.links and last_links:
                        # "put the apple in the bowl. the orange too": the same relation to the destination
                        rel = prims[-1][0].anchors[0].relation
                        c.links = [_Link(rel, [_NP(ref="destination")], "target", V.RelSpec(relation=rel, dest=True))]
                        if c.there is not None:
                            c.idx.append(c.there)  # "and the spoon there too"
                        # "... and the pencil also inside": the relation said again, without its object
                        c.idx += [t.idx for t in c.stranded if isinstance(t.value, V.RelSpec) and t.value.relation == rel]
                    elif last_links and not any(not l.spec.source for l in c.links) and (
                            last_verb.value == "place" or any(l.spec.dest for l in last_links)):
                        c.links = c.links + last_links  # "put the carrot in the pot, then the potato"
                elif c.target is not None and c.target.head and not prims and last_verb is None \
                        and not c.target.article and not c.negated and _destination_link(c):
                    c.verb = Token(VERB, "", "place")  # "plate onto the tray, then set the fork ...": telegraphic
                elif c.target is not None and (c.target.head or c.target.one):
                    errors.append(f"no action verb found in '{c.text}'" if any_verb else "no action verb found")
                    continue
                else:
                    continue
            if (c.verb.text in ("go", "move") or c.verb.text in _MOTION_FORMS) and c.target is None and c.links \
                    and idx + 1 < len(clauses) and clauses[idx + 1].verb is not None \
                    and (next_target := clauses[idx + 1].target) is not None and next_target.pron \
                    and next_target.ref is None:
                # "go to the red block and pick it up": the place you go to is the referent
                first_link = c.links[0]
                c.target, c.links = first_link.nps[0], c.links[1:]
                c.idx += first_link.idx
                c.verb = None
                pending = c
                continue
            if c.verb.value != "pick" and c.target is not None and not c.target.pron \
                    and not any(not l.spec.source for l in c.links):
                # "put the cup, not the red one, next to the plate": the destination follows the aside
                for j in range(idx + 1, len(clauses)):
                    d = clauses[j]
                    n = _quantifier_apposition(d)
                    if n is not None and c.target.plural and c.target.count in (None, "all"):
                        c.target.count = n  # "put the forks, both of them, in the drawer"
                        c.idx += [t.idx for t in d.toks]
                        merged_into[order[id(d)]] = order[id(c)]
                        continue
                    if _aside(d) and not d.cues and not d.negated:
                        continue  # "all the pencils, uh, into the mug"
                    apposition = d.target is not None and d.target.one and not d.target.head \
                        and d.boundary == "comma" and not d.negated
                    if d.verb is not None or not (d.negated or apposition
                                                  or (d.target is None and d.starts_with_rel)):
                        break
                    if d.negated and d.target is not None:
                        c.target.exclude.append(d.target)
                    elif apposition and d.target is not None:  # "put the cup, the red one, on the plate"
                        for k2, v2 in d.target.attrs.items():
                            c.target.attrs.setdefault(k2, v2)
                        c.target.idx += d.target.idx
                        c.target.af += d.target.af
                        c.target.af_idx += d.target.af_idx
                    c.links, c.af, c.cues, c.idx = c.links + d.links, c.af + d.af, c.cues + d.cues, c.idx + d.idx
                    d.target, d.links, d.af, d.cues, d.negated, d.starts_with_rel = None, [], [], [], False, False
                    merged_into[order[id(d)]] = order[id(c)]
                    if any(not l.spec.source for l in c.links):
                        break
            nxt = clauses[idx + 1] if idx + 1 < len(clauses) else None
            if c.target is not None and c.target.pron and c.target.ref is None and last_target is None \
                    and pending is None and nxt is not None and nxt.verb is None and nxt.target is not None \
                    and nxt.target.head and not nxt.negated:
                # "grab that, the lemon": the pronoun points forward
                c.target, c.links, c.af = nxt.target, c.links + nxt.links, c.af + nxt.af
                c.idx += nxt.idx
                c.cues += nxt.cues
                nxt.target, nxt.links, nxt.af, nxt.cues = None, [], [], []
                owner[order[id(nxt)]] = []
                merged_into[order[id(nxt)]] = order[id(c)]
            last_verb = c.verb
            last_links = [l for l in c.links if not l.spec.source]
            n0 = len(prims)
            built, last_target = self._clause_prims(c, prims, pending, last_target, clauses, idx, used)
            owner[order[id(c)]] = list(range(n0, n0 + len(built)))
            if pending is not None:
                owner[order[id(pending)]] = owner[order[id(c)]]
            pending = None
            prims.extend(built)
            if ((c.target is not None and c.target.pron and c.target.pron_text in _PLURAL_PRONOUNS)
                    or (c.target is None and idx > 0 and clauses[idx - 1].boundary == "gap")) \
                    and len(built) == 1 and built[0][0].action == "place" and built[0][0].target.is_held_ref:
                distribute.add(len(prims) - 1)  # ("grab the cup and plate and set on the tray": both go)
        for a, b in merged_into.items():
            owner[a] = owner.get(b, [])
        for a in avoided:  # "avoid touching the kettle; instead, fetch the teapot": on the next action
            owner[a] = next((owner[b][:1] for b in sorted(owner) if b > a and owner[b]), [])
        if errors:
            raise ParseFailure(errors[0])
        if not prims:
            if not any_verb:
                raise ParseFailure("no action verb found")
            raise ParseFailure("no target object found")
        # unparsed spans: runs of content tokens no primitive represents, by clause
        clause_of: dict[int, int] = {}
        for ci, c in enumerate(clauses):
            for tk in c.toks:
                clause_of.setdefault(tk.idx, ci)
        runs: list[list[Token]] = []
        cur: list[Token] = []
        for tk in toks:
            brk = tk.idx in used or tk.kind == PUNCT or tk.start < 0 or (
                cur and clause_of.get(tk.idx, -1) != clause_of.get(cur[-1].idx, -1))
            if brk:
                if cur:
                    runs.append(cur)
                cur = [] if (tk.idx in used or tk.kind == PUNCT or tk.start < 0) else [tk]
            else:
                cur.append(tk)
        if cur:
            runs.append(cur)
        per_prim: list[list[Span]] = [[] for _ in prims]
        all_spans: list[Span] = []
        for run in runs:
            first = next((j for j in range(len(run)) if _opens_span(instruction, run, j)), None)
            if first is None:
                continue
            last = max((j for j, t in enumerate(run) if j >= first and (
                t.kind not in _NO_TRAIL or (t.kind == FILLER and t.text in _VIEWER_FILLERS))), default=first)
            prev_tok = next((t for t in toks if t.idx == run[0].idx - 1), None)
            first, last = _negated_modifier(run, first, last, prev_tok)
            a, b = _lead(instruction, run[first]) or run[first].start, run[last].end
            sp = Span(instruction[a:b], a, b)
            all_spans.append(sp)
            ci = clause_of.get(run[first].idx, -1)
            targets = owner.get(ci, [])
            if not targets and not (0 <= ci < len(clauses) and clauses[ci].unknown_verb):
                # a describing clause that gave nothing ("..., with the chipped rim"): it belongs
                # to the primitive before it (else the first); only an unknown action stays top level
                before = [owner[k] for k in sorted(owner) if k < ci and owner[k]]
                targets = before[-1][-1:] if before else [0]
            if len(targets) == 2 and (split_at := clauses[ci].split_at) is not None:
                targets = targets[:1] if run[first].idx < split_at else targets[1:]
            for k in targets:
                per_prim[k].append(sp)
        # frame cues: a primitive's own cues plus the sentence-level ones; in conflict when they differ
        pos: dict[str, int] = {}
        for tk in toks:
            cue = tk.value if tk.kind == CUE else (tk.value.frame if tk.kind in (REL, AF) and isinstance(
                tk.value, V.RelSpec) and tk.value.frame else ("user" if tk.kind == ME else None))
            if cue is not None and not (tk.kind == ME and tk.idx not in used):
                # (a "me" no primitive uses -- "pass me the towel on your left" -- names no viewer)
                pos.setdefault(cue, tk.idx)
        out: list[PrimitiveQuery] = []
        for k, (p, cues) in enumerate(prims):
            distinct = list(dict.fromkeys(cues + global_cues))
            conflict: tuple[str, ...] = ()
            if len(distinct) > 1:
                cue, conflict = "unspecified", tuple(sorted(distinct, key=lambda c: pos.get(c, 1 << 30)))
            else:
                cue = next(iter(distinct), None) or sentence_cue or "unspecified"
            out.append(_replace(p, frame_cue=cue, frame_conflict=conflict,
                                unparsed=tuple(sorted(set(per_prim[k]), key=lambda s: (s.start, s.end)))))
        out = _distribute(out, distribute)
        # "grab what you're holding and drop it in the bin": nothing to pick before the place
        out = [q for k, q in enumerate(out) if not (q.action == "pick" and q.target.is_held_ref and k + 1 < len(out)
                                                    and out[k + 1].action == "place" and out[k + 1].target.is_held_ref)
               or q.unparsed]
        return Program(instruction, tuple(out), None, tuple(sorted(set(all_spans), key=lambda s: (s.start, s.end))))

    def _fragment(self, clauses: list[_Clause], *, closed: bool = False) -> list[_Clause]:
        """An instruction without any verb ("the second mug from my right please", "not
        the red cup, the other one") names the object to pick: the first positive phrase
        is the target of a ``pick``, every other clause describes it (negated ones as
        exclusions). Starting with an unknown word before a determiner ("blorp the
        banana") it is an unknown verb instead: no program."""
        body = [c for c in clauses if c.target is not None or c.links or c.af]

        def called(k: int) -> bool:
            """A noun said alone as a sentence or before a comma ("Wrench.", "Spatula, not the plastic
            one.", "Torque wrench, handle toward you."): an object called for, as an instrument is."""
            c, t = clauses[k], clauses[k].target
            words = [x for x in c.toks if x.kind not in (FILLER, PUNCT)]
            after = clauses[k + 1].boundary if k + 1 < len(clauses) else ("stop" if closed else "end")
            return t is not None and t.head is not None and not t.det and not t.pron and t.ref is None \
                and t.rank is None and not t.af and not c.links and bool(words) \
                and words[0].kind in (NOUN, WORD, ADJ, SHADE) and len(t.head.split()) <= 3 \
                and after in ("comma", "stop") and not t.head.endswith(("ize", "ise", "ify")) and k == next(
                    (j for j, d in enumerate(clauses) if any(x.kind not in (FILLER, PUNCT) for x in d.toks)), -1)

        def names(k: int) -> bool:
            c = clauses[k]
            if c.negated or c.target is None or c.unknown_verb or not (
                    c.target.head or c.target.one or c.target.ref
                    or _elided_head(c.target)):  # "the blue, please", "the second from the left"
                return False
            if _phrase_like(c.target, self._t.lex) or c.links or called(k):
                return True
            # "jam and crackers, box": words coordinated with "and" are nouns
            nxt_c = clauses[k + 1] if k + 1 < len(clauses) else None
            return nxt_c is not None and nxt_c.boundary == "gap" and nxt_c.target is not None \
                and nxt_c.target.head is not None and not nxt_c.negated and not nxt_c.unknown_verb
        first = next((c for k, c in enumerate(clauses) if c in body and names(k)), None)
        if first is None or any(c.unknown_verb for c in clauses):
            return clauses
        first.verb = Token(VERB, "", "pick")
        sup_anchor = first.target is not None and first.target.sup is not None and bool(first.links) \
            and first.links[0].spec.by_kind  # "the closest of the cups to the plate": the superlative's anchor
        if self._terse_place(first, clauses) or _fronted_place(first, clauses) or any(
                l.spec.dest and not l.spec.source and l.attach == "target" and not (sup_anchor and k == 0)
                for k, l in enumerate(first.links)):
            first.verb = Token(VERB, "", "place")
        for c in clauses[clauses.index(first) + 1:]:
            if first.verb.value == "place" and c.boundary == "comma" and c.target is not None \
                    and c.target.head is not None and not c.target.article and not c.negated and _destination_link(c):
                c.verb = first.verb  # "jam onto the tray, bread into the box": a list of places
                continue
            if first.verb.value == "place" and c.boundary == "comma" and c.target is not None \
                    and c.target.head is not None and not c.target.article and not c.negated and not c.links \
                    and _gapped_destination(clauses, clauses.index(c)):
                c.verb = first.verb  # "fork, spoon, knife -> tray": a member of the list before the destination
                continue
            if c.boundary not in ("gap", "seq") or c.target is None or c.target.head is None or c.negated:
                break
            if first.verb.value == "place" and not c.links:
                continue  # "the pen into the cup, then the pencil": it takes the destination said before
            c.verb = first.verb  # "jam and crackers, box": each into the box
        rest = [c for c in clauses if c is not first]
        for c in rest:
            # after a telegraphic place, "then the saucer in front of it" is the next action
            # ("jar in box. can also.": an object said with "too" / "also" takes the same action)
            c.fragment = c.verb is None and not (first.verb.value == "place" and c.boundary == "seq") \
                and not (first.verb.value == "place" and c.too and c.target is not None and c.target.head is not None
                         and not c.links and not c.negated)
        k = clauses.index(first)
        before = [c for c in clauses[:k] if c.target is None and not c.links and not c.af]
        return before + [first] + [c for c in rest if c not in before]

    def _terse_place(self, first: _Clause, clauses: list[_Clause]) -> bool:
        """Telegraphic style (no verb, no article on the object): "lemon in basket", "cup on
        the tray" (an in / on / into / onto phrase) and "apple, bowl" / "biggest apple.
        basket" / "mug, back left corner" (a later bare receptacle, support or table region
        in its own clause) say where the object goes: a place. A later destination clause
        becomes the place's destination link (and leaves the clause list's reading)."""
        t = first.target
        if t is None or t.article or t.head is None or first.negated:
            return False
        k = clauses.index(first) + 1
        if k < len(clauses) and (d0 := clauses[k]).verb is None and d0.target is not None and d0.target.pron \
                and d0.target.pron_text in _POINTING_PRONOUNS and not d0.links and not d0.af:
            return False  # "cup on the shelf, that one": pointed at, a description of the cup (a pick)
        while not first.links and k < len(clauses) and clauses[k].boundary in ("gap", "comma") \
                and (k_target := clauses[k].target) is not None and not k_target.article:
            if clauses[k].boundary == "comma" and (clauses[k].verb is not None or clauses[k].negated
                                                   or k_target.head is None or k_target.pron):
                break
            if clauses[k].links:  # "apple and pear in bowl", "cup, lid -> box"
                if clauses[k].boundary == "gap" or _destination_link(clauses[k]):
                    first = clauses[k]
                break
            k += 1
        if first.links:
            return _destination_link(first)
        k = clauses.index(first) + 1
        while k < len(clauses) and clauses[k].boundary == "gap" and clauses[k].target is not None \
                and not clauses[k].links:
            k += 1
        if k >= len(clauses):
            return False
        d = clauses[k]
        dt = d.target
        if d.boundary not in ("comma", "stop") or dt is None or d.links or d.af or d.negated or dt.det \
                or dt.pron or dt.one or dt.ref is not None or dt.head is None or dt.head == t.head:
            return False
        if dt.region is not None:
            rel = "on"
        elif self._t.lex.is_container(dt.head):
            rel = "in"
        elif self._t.lex.is_support(dt.head):
            rel = "on"
        else:
            return False
        link = _Link(rel, [dt], "target", V.RelSpec(relation=rel, dest=True), idx=list(d.idx))
        for c in clauses[clauses.index(first):k]:
            c.links.append(link)  # every object of the list goes there
        first.cues += d.cues
        d.target, d.cues = None, []
        return True

    def _append(self, prim: PrimitiveQuery, c: _Clause, used: set[int]) -> PrimitiveQuery:
        """An appositive clause ("..., the red one near the plate") adds to the previous
        primitive's referent: the target of a pick, the destination of a place. A negated
        one ("..., not the red one") adds an exclusion instead; a negated side or other
        anchor-free word ("..., but not on the left") has no negated form: the clause is
        reported whole, never added as the side."""
        if c.negated and not c.links and (c.af or (c.target is not None and (
                c.target.af or c.target.rank is not None))) and (
                c.target is None or (c.target.head is None and not c.target.attrs)):
            c.cues = []  # ("..., not the one closest to me": its viewer is no cue of the primitive either)
            return prim
        used.update(c.idx)
        np = c.target
        af = list(prim.anchor_free)
        ranks = list(prim.anchor_free_rank) or [1] * len(af)
        anchors = list(prim.anchors)
        place = prim.action == "place" and anchors
        phrase = anchors[0].phrase if place else prim.target
        if c.negated and c.links and not phrase.is_held_ref and phrase.ref is None and (np is None or (
                not np.attrs and not np.exclude and np.rank is None and not np.af
                and (np.one or np.pron or (np.head is not None and np.head == phrase.category)))):
            # "take a fork, but not the one in the drawer", "not the mug on the tray, the other mug":
            # the relation must not hold; the contrast word "other" adds nothing then. A negated
            # superlative ("not the one closest to the plate") is not representable: the link stays
            # negated, so it is reported, never added as a positive anchor.
            c.links[0].negated = True
            if np is not None and np.head is not None:
                used.update(np.all_idx())
            phrase = replace(phrase, other=False)
            np = None
        elif c.negated and np is not None and np.pron and np.ref is None and not np.attrs and not c.links \
                and not phrase.is_held_ref and phrase.ref is None:
            # "not this one, the blue jar": not the object just indicated
            phrase = replace(phrase, other=True)
            np = None
        if np is not None and not phrase.is_held_ref and phrase.ref is None:
            if c.negated and (np.rank is not None or np.af):
                # "not the second cup, the third one": an exclusion cannot carry a rank or side; the
                # negated phrase is reported whole (its noun still names what "one" is)
                used.difference_update(t.idx for t in c.toks if t.kind == STOP and t.text in _NEGATIONS + ("but",))
                if phrase.category == "object" and np.head is not None and not np.generic:
                    phrase = replace(phrase, category=np.head)
                    return _replace(prim, anchors=tuple(
                        AnchorPhrase(phrase, a.relation, a.relates, a.negated, a.rank) if k == 0 and place else a
                        for k, a in enumerate(anchors))) if place else _replace(prim, target=phrase)
                return prim
            if c.negated:
                ex = self._exclusion(np, phrase.category)
                if ex is not None and not ex.attributes and ex.category is not None \
                        and (phrase.category == ex.category or (phrase.category == "object" and phrase.other)) \
                        and np.pron_text is None and (np.det or np.one):
                    # "not that jar, the other one" ("any thing, excluding the knife" is an exclusion)
                    phrase = replace(phrase, other=True, category=ex.category or phrase.category)
                    used.update(np.all_idx())
                    ex = None
                if ex is None and np.one and np.head is None and phrase.other \
                        and phrase.category not in (None, "object") and any(
                            t.kind == WORD or t.kind == ADJ and t.value[0] not in ("color", "size", "material")
                            for t in c.toks):
                    # "not the dusty one, the other jar": the negated one is told only by a modifier
                    # the program cannot carry (reported); "other" is the contrast with it, no flag
                    phrase = replace(phrase, other=False)
                if ex is not None:
                    # "the other bowl, not the black one": "other" only marks the contrast
                    phrase = replace(phrase, exclude=phrase.exclude + (ex,), other=False)
                    if phrase.category == "object" and ex.category and ex.attributes:
                        phrase = replace(phrase, category=ex.category)  # "not the green mug, the other one"
                    used.update(np.all_idx())
            else:
                said = dict(phrase.attributes)
                if (np.head is not None and not np.generic and phrase.category not in ("object", None)
                        and np.head != phrase.category and np.head.split()[-1] != phrase.category.split()[-1]) \
                        or any(k in said and said[k] != v for k, v in np.attrs.items()):
                    return prim  # another object, or a clashing colour: not merged (its words are reported)
                if np.head is not None and not np.generic and phrase.category in ("object", None):
                    phrase = replace(phrase, category=np.head)  # "um the third one from the right. the jar"
                if np.ref is not None and c.fragment:
                    phrase = ObjectPhrase(ref=np.ref)
                for k, v in np.attrs.items():
                    phrase = phrase.with_attribute(k, v)
                if np.exclude:
                    phrase = replace(phrase, exclude=phrase.exclude + tuple(
                        e for e in (self._exclusion(x, phrase.category) for x in np.exclude) if e is not None))
                if np.other:
                    phrase = replace(phrase, other=True)
                used.update(np.all_idx())
                said_at = {t.idx: t.text for t in c.toks}
                pos = [np.one_part] if np.one_part and not np.af else [said_at.get(k) for k in np.af_idx]
                if place and np.one and np.head is None and np.rank is None and len(pos) == 1 \
                        and pos[0] in _PART_POSITIONS and phrase.category in V.PART_NOUNS \
                        and phrase.part in (None, phrase.category):
                    # "set the tin in drawer of the dresser, the lower one": the part's position, its name
                    phrase = replace(phrase, part=f"{pos[0]} {phrase.category}")
                    used.update(np.af_idx + np.one_part_idx)
                    np = replace(np, af=[], af_idx=[])
                a2, r2 = self._ranked(list(np.af), np, used)
                used.update(np.af_idx)
                for r, n in zip(a2, r2):
                    _add_af(af, ranks, r, n)
        restating = c.target is None and not c.links
        for r in c.af:
            if restating and _AF_TO_REL.get(r) in {a.relation for a in anchors}:
                continue  # "the block left of the bowl, my left, ...": the relation's side, restated
            _add_af(af, ranks, r, 1)
        if place:
            dest = anchors[0]
            anchors[0] = AnchorPhrase(phrase, dest.relation, dest.relates, dest.negated, dest.rank)
            new = self._anchors(c.links, used, base_index=len(anchors), root=0)
        else:
            prim = _replace(prim, target=phrase)
            new = self._anchors(c.links, used, base_index=len(anchors), root="target")
        anchors.extend(new)
        return _replace(prim, anchors=tuple(anchors), anchor_free=tuple(af),
                        anchor_free_rank=tuple(ranks) if any(n != 1 for n in ranks) else ())

    def _exclusion(self, np: _NP, category: str | None) -> ObjectPhrase | None:
        """An exclusion entry: category only when it names something ("not the lemon"),
        None for "one" ("not the red one") and for an owner ("not mine": whose object is no
        category; its words stay reported)."""
        if np.pron or np.ref is not None or np.head in _POSSESSIVE_PRONOUNS:
            return None
        head = np.head if np.head is not None and not np.generic else None
        if head is None and not np.attrs:
            return None
        if head is not None and head != category and category is not None and "material" not in np.attrs \
                and head in self._t.lex.material_words and head not in self._t.lex.category_words:
            # "the steel pan, not the ceramic", "the wooden, not the plastic": a bare material word (no
            # lexicon noun) names the excluded one by its material, the noun elided
            material = self._t.lex.material_words[head]
            return ObjectPhrase(None, tuple(sorted({**np.attrs, "material": material}.items())))
        return ObjectPhrase(head, tuple(sorted(np.attrs.items())))

    def _phrase(self, np: _NP, last_target: ObjectPhrase | None, used: set[int] | None = None) -> ObjectPhrase:
        if np.ref is not None:
            if used is not None:
                used.update(np.idx)
            return ObjectPhrase(ref=np.ref)
        if np.pron:
            return ObjectPhrase(ref="held")
        head = np.head
        if head is None and (np.one or _elided_head(np)):
            # "then the blue one": the latest target's category; with none, a generic object (so is
            # "take the blue, not the red": a modifier said with its article, the noun elided)
            head = last_target.category if last_target is not None and last_target.category else "object"
        if head is None:
            raise ParseFailure("no target object found")
        excl = tuple(e for e in (self._exclusion(x, head) for x in np.exclude) if e is not None)
        part_of = None
        if np.part_of is not None and np.part_of.head is not None:
            part_of = ObjectPhrase(np.part_of.head, tuple(sorted(np.part_of.attrs.items())))
        count = np.count if np.count == "all" or (isinstance(np.count, int) and np.count >= 2) else None
        if used is not None:
            used.update(np.all_idx())
        return ObjectPhrase(head, tuple(sorted(np.attrs.items())), exclude=excl, other=np.other, part=np.part,
                            part_of=part_of, region=np.region, count=count)

    def _ranked(self, af: list[str], np: _NP | None, used: set[int]) -> tuple[list[str], list[int]]:
        """Anchor-free relations with the phrase's ordinal applied: "the second cup from
        the left" -> leftmost rank 2; with no end named, ``first`` / ``last`` rank k."""
        af = list(dict.fromkeys(af))
        ranks = [1] * len(af)
        if np is None or np.rank is None:
            return af, ranks
        k = next((j for j, r in enumerate(af) if r in RANKED), None)
        if np.from_end:
            if k is not None and af[k] in ("leftmost", "rightmost", "frontmost", "backmost"):
                ranks[k] = np.rank  # "the second to last cup on the right": 2nd from the right end
            elif k is not None:
                return af, ranks  # "the last biggest": not representable (reported)
            else:
                af.append("last")
                ranks.append(np.rank)
        elif k is not None:
            ranks[k] = np.rank
        else:
            af.append("first")
            ranks.append(np.rank)
        used.update(np.rank_idx)
        return af, ranks

    def _anchors(self, links: list[_Link], used: set[int], *, base_index: int = 0, root: str | int = "target",
                 one: str | None = None, pron: ObjectPhrase | None = None,
                 has_dest: bool = False, pron_dest: bool = False,
                 same_dest: str | None = None) -> list[AnchorPhrase]:
        """Links -> AnchorPhrases with ``relates`` indices (offset by ``base_index``).

        ``same_dest``: the category of the previous place's destination; "the same <that
        noun>" is that destination again (``{"ref": "destination"}``).

        The first link relates to ``root``; a later link relates to the previous link's
        first anchor, or, when joined by "and", to whatever the previous link relates to.
        The words of each link that becomes an anchor are marked in ``used``."""
        out: list[AnchorPhrase] = []
        prev_index: int | None = None
        prev_relates: str | int = root
        between_used = False
        for link in links:
            if link.attach == "target" or prev_index is None:
                relates = root
            elif link.attach == "conj":
                relates = prev_relates
            else:
                relates = prev_index
            relation = link.relation
            if relation == "between" and between_used:
                relation = "near"
            nps = link.nps if relation == "between" else link.nps[:1]
            negated = link.negated and relation not in SUPERLATIVE
            if link.negated and not negated:
                continue  # "not the closest": not representable (reported)
            rank = link.rank if relation in SUPERLATIVE else 1
            first_index = base_index + len(out)
            marks: list[int] = []
            for np in nps:
                if np.ref == "destination":
                    if has_dest:
                        out.append(AnchorPhrase(ObjectPhrase(ref="destination"), relation, relates, negated, rank))
                    elif pron is not None:
                        out.append(AnchorPhrase(pron, relation, relates, negated, rank))
                    else:
                        continue
                    marks += np.idx
                    continue
                if np.pron:
                    if pron_dest and has_dest:  # "set the red block on the tray and the blue one beside it"
                        out.append(AnchorPhrase(ObjectPhrase(ref="destination"), relation, relates, negated, rank))
                    elif pron is not None:  # "put the pear next to it": it = the previous target
                        out.append(AnchorPhrase(pron, relation, relates, negated, rank))
                    continue
                if np.same is not None and has_dest and same_dest is not None and np.head is not None \
                        and not np.attrs and np.head.split()[-1] == same_dest.split()[-1]:
                    # "put the pen in the cup, then the pencil into the same cup"
                    out.append(AnchorPhrase(ObjectPhrase(ref="destination"), relation, relates, negated, rank))
                    marks += np.all_idx() + [np.same]
                    continue
                head = np.head if np.head is not None else (one if np.one else None)
                if head is None:
                    continue  # "on top of the red one" with no category to borrow
                part = np.part
                if np.one_part is not None and part is None and head in V.PART_NOUNS:
                    part = f"{np.one_part} {head}"  # "on the top shelf and ... on the bottom one": a part, named
                    marks += np.one_part_idx
                phrase = self._phrase(replace(np, head=head, one=False, pron=False, part=part), None)
                out.append(AnchorPhrase(phrase, relation, relates, negated, rank))
                marks += np.all_idx()
            if relation == "between":
                between_used = True
                if len(out) - (first_index - base_index) != 2:
                    del out[first_index - base_index:]
                    continue
            if len(out) > first_index - base_index:
                used.update(marks)
                used.update(link.idx)
            prev_index, prev_relates = first_index, relates
        return out

    def _clause_prims(self, c: _Clause, prims: list, pending: _Clause | None, last_target: ObjectPhrase | None,
                      clauses: list[_Clause], idx: int, used: set[int]):
        """One clause -> one or two primitives (pick + place when a place has a source, a
        target locative or a plural target). Returns (list of (primitive, clause cues),
        latest explicit target)."""
        assert c.verb is not None  # _parse hands over clauses that have their verb
        verb_cls = c.verb.value
        target_np, links, af = c.target, list(c.links), list(c.af)
        used.update(c.idx)
        if pending is not None and (target_np is None or (target_np.pron and target_np.ref is None)):
            target_np = pending.target
            links = pending.links + links
            af = pending.af + af
            c.cues = pending.cues + c.cues
            used.update(pending.idx)
        cues = c.cues
        if verb_cls == "place" and not any(not l.spec.source for l in links):
            links = links + _gapped_destination(clauses, idx)
        # superlative adjective: "the nearest cup to the plate" / "the farthest cup"
        if target_np is not None and target_np.sup:
            if links and links[0].spec.by_kind and len(links[0].nps) == 1:
                l0 = links[0]
                rank = target_np.rank or 1
                links[0] = _Link(target_np.sup, l0.nps, l0.attach, V.RelSpec(relation=target_np.sup),
                                 idx=l0.idx + target_np.af_idx + (target_np.rank_idx if not target_np.from_end
                                                                  else []), rank=rank if not target_np.from_end
                                 else 1)
                if not target_np.from_end:
                    target_np = replace(target_np, rank=None)
            else:
                target_np = replace(target_np, af=target_np.af + [
                    "frontmost" if target_np.sup == "closest_to" else "backmost"])
        # "lift the jug towards the back of the table": after a pick verb, "toward(s)" a table region
        # says where the object is (as "towards the left side of the table" does), not where it goes
        toward = {t.idx for t in c.toks if t.kind == REL and t.text.split()[-1] in ("toward", "towards")}
        is_place = verb_cls == "place" or any(
            l.spec.dest and not l.spec.source and l.nps[0].head is not None
            and not (verb_cls == "pick" and l.idx[:1] and l.idx[0] in toward and _is_table(l.nps[0].head)
                     and l.nps[0].region is not None)
            for l in links)
        if verb_cls == "want" and links and links[0].relation in ("in", "on") and not links[0].marked \
                and not links[0].spec.source and target_np is not None and not target_np.pron:
            is_place = True  # "I want the cup on the tray"
        if target_np is None or target_np.empty:
            if is_place:
                target_np = _NP(pron=True)
            else:
                raise ParseFailure("no target object found" if c.verb else "no action verb found")
        previous = last_target  # antecedent of a pronoun anchor ("next to it")
        held_prev = bool(prims) and prims[-1][0].action == "pick"
        has_dest = any(p.action == "place" for p, _ in prims)
        if target_np.ref is not None:
            target = self._phrase(target_np, last_target, used)
        elif target_np.pron:
            if is_place:
                if not held_prev and prims and not prims[-1][0].target.is_held_ref:
                    target = prims[-1][0].target  # "move the cup to the tray, then put it by the plate"
                else:
                    target = ObjectPhrase(ref="held")
            else:
                if last_target is None and target_np.pron_text in _POINTING_PRONOUNS:
                    last_target = ObjectPhrase("object")  # "grab that one for me": the thing pointed at (README)
                if last_target is None:
                    raise ParseFailure("no target object found (the pronoun has nothing to refer to)")
                if held_prev and not links and not af and not target_np.af and target_np.rank is None:
                    # "grab the teddy and hand it to me", "find the can and take it": the
                    # object just picked is in the gripper; a second pick of "it" would re-ground
                    # the bare category (another jar) instead of keeping the one picked
                    return [], last_target
                target = last_target
        else:
            if target_np.plural and target_np.count is None and target_np.head and not target_np.single \
                    and (not target_np.generic or target_np.idx and not target_np.one):
                target_np = replace(target_np, count="all")  # "put the apples in the basket": all of them
            target = self._phrase(target_np, last_target, used)
            last_target = target
        if target.is_plural and (target_np.af or target_np.rank is not None or (af and not is_place)):
            # "the two rightmost cups", "all the bowls on the left": an anchor-free constraint or a rank
            # picks one object, never a set of them; the words are reported, never applied per member
            used.difference_update(t.idx for t in c.toks if t.kind == AF or t.idx in target_np.af_idx)
            target_np = replace(target_np, af=[], af_idx=[], rank=None, rank_idx=[], phrase_af=[])
            if not is_place:
                af = []
        target_af, target_rank = self._ranked(list(target_np.af) + ([] if is_place else af), target_np, used)
        used.update(target_np.af_idx)
        one = target.category if target.category else (last_target.category if last_target else None)
        # a pronoun anchor names the previous target, unless "it" already is the target
        pron = previous if previous is not None and previous != target and not target_np.pron else None
        after_place = bool(prims) and prims[-1][0].action == "place"
        if not is_place:
            pick_anchors = self._anchors([l for l in links if not l.surface], used, one=one, pron=pron,
                                         has_dest=has_dest)
            af_all, ranks = _merge_af(target_af, target_rank, af)
            prim = PrimitiveQuery("pick", target, tuple(pick_anchors), tuple(af_all), constraints=("graspable",),
                                  anchor_free_rank=ranks)
            return [(prim, cues)], last_target
        # place: split the chain into target locatives / sources and the destination chain
        if any(not l.surface for l in links if not l.spec.source):
            links = [l for l in links if not l.surface]
        skip = c.pre_links if target_np is c.target else 0  # "the mug by the kettle has to go on the tray"
        dest_i = next((k for k, l in enumerate(links) if l.spec.dest and not l.spec.source and k >= skip), None)
        if dest_i is None and links and links[0].attach == "target" and (
                links[0].marked or links[0].relation in _NO_DESTINATION):
            # "put the cup that is next to the jug on the tray", "put the tin bigger than the jar in the box":
            # a relative clause or a comparison describes the object; the first place phrase after it is the
            # destination (never the described landmark's own relation)
            dest_i = next((k for k, l in enumerate(links) if not l.spec.source and k >= skip and not l.marked
                           and k > 0 and l.relation not in _NO_DESTINATION), None)
        if dest_i is None:
            dest_i = next((k for k, l in enumerate(links) if not l.spec.source and k >= skip), None)
        if dest_i is None and af and has_dest and any(r in _AF_TO_REL for r in af):
            # "... and the pudding to the right": beside the previous destination
            r = next(r for r in af if r in _AF_TO_REL)
            af.remove(r)
            links.append(_Link(_AF_TO_REL[r], [_NP(ref="destination")], "target", V.RelSpec(relation=_AF_TO_REL[r])))
            dest_i = len(links) - 1
        spoken = af + [r for r in target_np.phrase_af if r in target_af]
        if dest_i is None and any(r in _AF_REGION for r in spoken):
            # "put the cup in front of you", "set it on the left": that region of the table
            r = [r for r in spoken if r in _AF_REGION][-1]
            if r in af:
                af.remove(r)
            else:
                k = target_af.index(r)
                target_af.pop(k)
                target_rank.pop(k)
            links.append(_Link("on", [_NP(head="table", region=_AF_REGION[r])], "target",
                               V.RelSpec(relation="on", dest=True)))
            dest_i = len(links) - 1
        if dest_i is None and (back := _deictic_destination(c, prims)) is not None:
            links.append(back)  # "..., and the apple goes in there too": the place just named
            dest_i = len(links) - 1
        if dest_i is None and (any(t.kind == UNREP and t.text in V.UNREPRESENTABLE_PLACES for t in c.toks)
                               or c.there is not None):
            # "put the cup back where it was": a destination the program cannot carry; the pick
            # is kept and the place words are reported, so nothing executes on a guess
            pick_anchors = self._anchors([l for l in links if not l.surface], used, one=None, pron=None)
            used.discard(c.verb.idx)  # the place itself is not represented: its verb is reported too
            prim = PrimitiveQuery("pick", target, tuple(pick_anchors), tuple(target_af), constraints=("graspable",),
                                  anchor_free_rank=tuple(target_rank) if any(n != 1 for n in target_rank) else ())
            return [(prim, cues)], last_target
        if dest_i is None:
            raise ParseFailure(f"no destination found for '{c.verb.text}'")
        locatives = [l for k, l in enumerate(links) if k < dest_i or l.spec.source]
        dest_chain = [l for k, l in enumerate(links) if k >= dest_i and not l.spec.source]
        dest_chain[0] = _Link(dest_chain[0].relation, dest_chain[0].nps, "target", dest_chain[0].spec,
                              idx=dest_chain[0].idx, negated=dest_chain[0].negated, rank=dest_chain[0].rank)
        starts = dest_chain[0].idx + dest_chain[0].nps[0].idx
        c.split_at = min(starts) if starts else None
        dest_np = dest_chain[0].nps[0]
        dest_af, dest_rank = self._ranked(list(dest_np.af), dest_np, used)
        # anchor-free phrases after the destination describe the destination region
        prev_dest = next((p.anchors[0].phrase for p, _ in reversed(prims) if p.action == "place" and p.anchors
                          and p.anchors[0].phrase.category), None)
        if dest_np.one and dest_np.head is None and prev_dest is not None and prev_dest.category:
            # "black cup to the front tray, white cup to the back one": "one" is the previous
            # destination's noun (not the object's), and "to" is read by that noun's kind
            dest_np.head, dest_np.one = prev_dest.category, False
            l0 = dest_chain[0]
            if l0.spec.by_kind:
                kind = "in" if self._t.lex.is_container(dest_np.head) else "on" if self._t.lex.is_support(
                    dest_np.head) else None
                if kind is not None:
                    l0.relation = kind
        anchors = tuple(self._anchors(dest_chain, used, one=one, pron=pron, has_dest=has_dest,
                                      pron_dest=after_place,
                                      same_dest=prev_dest.category if prev_dest is not None else None))
        if not anchors:
            raise ParseFailure(f"no destination found for '{c.verb.text}'")
        used.update(dest_np.af_idx)
        rel0 = anchors[0].relation
        constraint = "containment" if rel0 == "in" else "support" if rel0 == "on" else "placeable"
        if not target.is_held_ref and (locatives or target_af or target.is_plural):
            locs = [_Link(l.relation, l.nps, l.attach if k else "target", l.spec, idx=l.idx, negated=l.negated,
                          rank=l.rank) for k, l in enumerate(locatives)]
            pick = PrimitiveQuery("pick", target, tuple(self._anchors(locs, used, one=one, pron=pron)),
                                  tuple(target_af), constraints=("graspable",),
                                  anchor_free_rank=tuple(target_rank) if any(n != 1 for n in target_rank) else ())
            d_af, d_rank = _merge_af(dest_af, dest_rank, af)
            place = PrimitiveQuery("place", ObjectPhrase(ref="held"), anchors, tuple(d_af),
                                   constraints=(constraint,), anchor_free_rank=d_rank)
            return [(pick, cues), (place, cues)], last_target
        d_af, d_rank = _merge_af(dest_af, dest_rank, af)
        place = PrimitiveQuery("place", target, anchors, tuple(d_af), constraints=(constraint,),
                               anchor_free_rank=d_rank)
        return [(place, cues)], last_target


#: Words that hedge the relation after them ("halfway off the edge", "partly behind").
_HEDGES = ("halfway", "half way", "partly", "partially", "almost", "nearly")
#: Hedges that still assert their relation, in part ("halfway in the jar" is in the jar; "almost
#: in the jar" is not).
_PARTIAL_HEDGES = ("halfway", "half way", "partly", "partially")
_PLURAL_PRONOUNS = ("them", "they", "these", "those", "both", "all", "these ones", "those ones") \
    + tuple(f"{q} of {p}" for q in ("both", "all", "each") for p in ("them", "these", "those"))
#: Demonstratives that point at an object ("grab that one", "this one"): with nothing named before
#: they are the generic ``object`` (the corpus convention), never an error.
_POINTING_PRONOUNS = ("that one", "this one", "that", "this", "that thing", "this thing")
#: Kinds a span does not end on ("with the handle facing me" ends on "me", not on a trailing "and").
_NO_TRAIL = (PUNCT, AND, SEQ, FILLER, DET, MARKER, OF, POSS)
#: Filler words that name a viewer: a span may end on them ("handle toward you").
_VIEWER_FILLERS = ("you", "the robot", "robot")


def _distribute(prims: list[PrimitiveQuery], places: set[int]) -> list[PrimitiveQuery]:
    """"pick up the sauce and the dressing and put them in the basket": the place after a
    run of two or more picks is repeated after each of them."""
    if not places:
        return prims
    out: list[PrimitiveQuery] = []
    for k, p in enumerate(prims):
        if k not in places:
            out.append(p)
            continue
        j = len(out)
        while j > 0 and out[j - 1].action == "pick":
            j -= 1
        picks = out[j:]
        if len(picks) < 2:
            out.append(p)
            continue
        del out[j:]
        for q in picks:
            out += [q, p]
    return out


_AF_REGION = {"leftmost": "left", "rightmost": "right", "frontmost": "front", "backmost": "back",
              "center": "center", "middle": "center"}
_AF_TO_REL = {"leftmost": "left_of", "rightmost": "right_of", "frontmost": "in_front_of", "backmost": "behind"}
#: The side a directional relation names ("on the left of the two plates": the leftmost of them).
_AF_REL_SIDES = {v: k for k, v in _AF_TO_REL.items()}
#: Token kinds that carry no content of their own (consumed silently when unused).
_SILENT_KINDS = (FILLER, DET, PUNCT, MARKER, PARTICLE, AND, OF, SEQ, THAT, PRON, ME, POSS, ONE, WITH)


def _lead(instruction: str, t: Token) -> int | None:
    """Where the content of an unrepresentable destination starts: its leading function
    words (the coverage checker's stop words) are no part of a span ("in its usual place" ->
    "usual place"); None when it has no content word at all."""
    if t.kind != UNREP or " " not in t.text or t.text not in V.UNREPRESENTABLE_PLACES:
        return t.start
    for m in re.finditer(r"[A-Za-z']+", instruction[t.start:t.end]):
        if m.group(0).lower() not in _SPAN_LEAD_WORDS:
            return t.start + m.start()
    return None


def _opens_span(instruction: str, run: list[Token], j: int) -> bool:
    """Does an unparsed span start at ``run[j]``? At its first content word: a quantifier
    that belongs to the words after it does ("with both hands", "that's all tangled"), a
    preposition of means before more content does not ("by its edges" -> ``edges``; a relation
    word stays: "over the sink")."""
    t = run[j]
    more = any(not _silent(u) for u in run[j + 1:])
    if t.kind == DET and t.text in ("both", "all", "every") and more:
        return True
    if _silent(t) or _lead(instruction, t) is None:
        return False
    return not (t.kind == REL and more and t.text in ("by", "at", "via", "through"))


def _silent(t: Token) -> bool:
    """Function words, fillers and politeness: never reported as unparsed."""
    if t.kind == DET and t.text in ("my", "your", "our", "same", "the same", "other", "another", "different") \
            and t.value != "owner":
        return False  # "your left one": a viewpoint not carried; "the same plate" (reported); "my mug" is silent
    if t.kind in _SILENT_KINDS:
        return True
    if t.kind == STOP:
        return t.text not in _NEGATIONS and t.text not in ("than", "without", "but")
    if t.kind == NUM:
        return t.text in ("one", "single")
    if t.kind == REL:
        return t.text in ("to",)
    return False


def _negated_modifier(run: list[Token], first: int, last: int, before: Token | None) -> tuple[int, int]:
    """The bounds (first, last) of an unparsed span, narrowed for a negated phrase that
    holds nothing but modifiers the program cannot carry ("not the rusty one", "except the
    dented ones", "but the chipped one", "that isn't cracked", "that is not sharp";
    ``before`` is the token before the run, the negation itself when the parser consumed
    it): the modifiers are the span; the negation word, the determiner and the head "one"
    are its function words. Any other run (a negated clause with a verb: "doesn't have
    anything on it") keeps its bounds."""
    def negation(t: Token | None) -> bool:
        return t is not None and (t.kind == STOP and t.text in (*_NEGATIONS, "but") or t.text == "besides")

    j = first
    while j <= last and (run[j].kind == DET or negation(run[j])):
        j += 1
    if not (negation(run[first]) or negation(before) and all(t.kind == DET for t in run[:first])):
        return first, last
    mods = j
    while j <= last and (run[j].kind in (ADJ, SHADE) or run[j].kind == WORD and run[j].text not in
                         _POSSESSIVE_PRONOUNS):  # ("that isn't sharp": "sharp"; "that is not yours" stays whole)
        j += 1
    if j == mods or any(t.kind != ONE for t in run[j:last + 1]):
        return first, last
    return mods, j - 1


def _add_af(af: list[str], ranks: list[int], r: str, n: int) -> None:
    """Add anchor-free ``r`` (rank ``n``) in place. A side said after an unanchored rank
    ("third jar, right") names the end that rank counts from: ``first`` / ``last`` rank k
    becomes that side rank k."""
    if r in _SIDE_AF and n == 1 and any(x in ("first", "last") for x in af):
        j = next(j for j, x in enumerate(af) if x in ("first", "last"))
        af[j] = r
        return
    if r not in af:
        af.append(r)
        ranks.append(n)


def _merge_af(af: list[str], ranks: list[int], extra: list[str]) -> tuple[list[str], tuple[int, ...]]:
    out, rk = list(af), list(ranks)
    for r in extra:
        if r not in out:
            out.append(r)
            rk.append(1)
    return out, tuple(rk) if any(n != 1 for n in rk) else ()


def _replace(p: PrimitiveQuery, **kw) -> PrimitiveQuery:
    d: dict[str, Any] = dict(action=p.action, target=p.target, anchors=p.anchors, anchor_free=p.anchor_free,
                             frame_cue=p.frame_cue, constraints=p.constraints, anchor_free_rank=p.anchor_free_rank,
                             unparsed=p.unparsed, frame_conflict=p.frame_conflict)  # PrimitiveQuery fields
    d.update(kw)
    return PrimitiveQuery(**d)


@lru_cache(maxsize=1)
def default_parser() -> OfflineParser:
    """A shared :class:`OfflineParser` (the parser holds no per-call state)."""
    return OfflineParser()


def parse_offline(instruction: str) -> Program:
    """Parse with the shared offline parser."""
    return default_parser().parse(instruction)

"""Offline instruction parser: instruction text -> :class:`~refguard.language.query.Program`.

Deterministic, no network, no model. The technique is a hand-written chunker in four
passes, each a pure function of its input:

1. **normalise + tokenise**: lower case, contractions, hyphens, punctuation tokens;
   unknown words one edit from the vocabulary are corrected, conservatively (see
   :func:`_allowed`: below 7 letters only swaps and doubled letters).
2. **tag**: longest-match look-up of multi-word phrases (frame cues, relations, verbs,
   sequence markers, compound nouns, fillers) and single words (colours, sizes,
   materials, determiners, pronouns, lexicon nouns), then a context pass that fixes
   part-of-speech ambiguities ("the can" is a noun; "the first cup" is an ordinal).
3. **segment** the tag stream into clauses at sequence markers, punctuation, "and"
   before a verb, a verb after a complete clause, and gapped lists ("put the lemon in the
   bowl and the lime on the plate").
4. **chunk** each clause as ``[pre-NP] VERB [particle] NP {REL NP}*`` into a target
   phrase and a chain of anchor links (a link qualifies the previous anchor unless
   joined by "and": "the bowl near the cup" gives ``relates: 0``), then resolve verbs
   into pick/place primitives, pronouns into ``{"ref": "held"}`` or their antecedent,
   and the sentence-level frame cue onto every primitive.

Nothing is looked up by whole sentence. Bad input never raises: it yields a Program with
``primitives=()`` and an ``error`` saying what was missing.

Documented choices (where the spec is silent):

- ``place`` with an explicit target that carries its own locative ("put the apple near
  the cup in the bowl"), a source ("move the apple from the bowl to the plate") or an
  anchor-free constraint ("put the leftmost cup on the tray") becomes pick + place, since
  a ``place`` primitive's anchors describe the destination only.
- Anchor-free words on a ``place`` destination ("put it in the left bowl") go into the
  place primitive's ``anchor_free``; they then describe the destination (the referent of
  a place primitive). On a ``pick`` anchor they are dropped (not representable).
- "closest to me" -> ``frontmost`` + user cue; "farthest from me" -> ``backmost``.
- A directional relation to the work surface ("the left side of the table") is an
  anchor-free constraint, not a relation to a table object.
- "from X" on a pick: ``in`` for a container, ``on`` for a support, else ``near``; "to X"
  on a place: the same rule.
- "one" as head ("then pick the blue one") takes the category of the latest explicit
  target; with no antecedent it is the generic category ``object`` ("grab the orange one
  next to the lemon"), which the grounder should read as "any category".
- A negated relation ("the lemon that is not in the bowl") is not representable and is
  dropped rather than asserted.
- "I want / need the X on the Y" (a want-verb with an unmarked in/on phrase) is a place;
  "I want the X that is on the Y" is a pick.
"""

from __future__ import annotations

import logging
import re
import unicodedata
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Iterable

from ..errors import QueryError
from . import lexicon as V
from .lexicon import Lexicon, load_lexicon
from .query import DIRECTIONAL, AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program

log = logging.getLogger(__name__)

# ----------------------------------------------------------------------------------------
# Tokens
# ----------------------------------------------------------------------------------------

CUE, REL, SEQ, VERB, PRON = "cue", "rel", "seq", "verb", "pron"
FILLER, MARKER, PARTICLE = "filler", "marker", "particle"
DET, ADJ, AF, NOUN, ONE, OF, WITH, AND = "det", "adj", "af", "noun", "one", "of", "with", "and"
PUNCT, ME, NUM, ORD, WORD, THAT, STOP, SHADE = "punct", "me", "num", "ord", "word", "that", "stop", "shade"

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
    value: object = None


_DIR_WORDS = {"left": "leftmost", "right": "rightmost", "front": "frontmost", "rear": "backmost",
              "leftmost": "leftmost", "rightmost": "rightmost", "frontmost": "frontmost",
              "backmost": "backmost", "rearmost": "backmost", "middle": "middle", "center": "center",
              "centre": "center", "central": "center"}
_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth",
             "last", "next", "former", "latter", "1st", "2nd", "3rd", "4th", "5th")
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
    "didnt": "did not", "youre": "you are", "ive": "i have", "itll": "it will", "youll": "you will",
}
_TOKEN_RE = re.compile(r"[a-z0-9]+(?:'[a-z]+)?|[,;.!?:]")
_MOST_RE = re.compile(r"\b(left|right|front|back|rear|center|centre|fore)[\s-]+most\b")
_WORD_CHARS = re.compile(r"^[a-z]+$")


def normalise(text: str) -> list[str]:
    """Lower-cased word and punctuation tokens with contractions expanded and possessive
    ``'s`` split off ("robot's" -> ``robot 's``)."""
    t = unicodedata.normalize("NFKC", text).lower()
    t = t.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    t = _MOST_RE.sub(lambda m: m.group(1) + "most", t)
    t = re.sub(r"(?<=[a-z])-(?=[a-z])", " ", t)
    t = re.sub(r"\s[-\u2013\u2014]+\s|[\u2013\u2014]", " , ", t)  # a dash between words breaks the clause
    t = t.replace("&", " and ").replace("/", " ").replace("+", " ")
    out: list[str] = []
    for w in _TOKEN_RE.findall(t):
        if w in _CONTRACTIONS:
            out.extend(_CONTRACTIONS[w].split())
        elif w.endswith("'s"):
            out.extend((w[:-2], "'s"))
        elif "'" in w:
            out.append(w.split("'", 1)[0])
        else:
            out.append(w)
    return [w for w in out if w]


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

    for pattern, cue in V.CUE_PATTERNS:
        for words, _ in V.expand(pattern):
            add(words, Token(CUE, " ".join(words), cue))
    for pattern, spec in V.REL_PATTERNS:
        for words, frame in V.expand(pattern):
            if frame == "its":  # "to its right": relative to a pronoun's referent, dropped
                add(words, Token(FILLER, " ".join(words)))
                continue
            s = spec if frame is None or spec.frame else _with_frame(spec, frame)
            add(words, Token(AF if s.relation is None else REL, " ".join(words), s))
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
            add(parts, Token(NOUN, w, sing))
            for pl in (parts[-1] + "s", parts[-1] + "es"):
                add(parts[:-1] + [pl], Token(NOUN, w, sing))
    for table, key in ((lex.color_words, "color"), (lex.size_words, "size"), (lex.material_words, "material")):
        for w, v in table.items():
            if " " in w:
                add(w.split(), Token(ADJ, w, (key, v)))
    for p in V.FILLER_PHRASES:
        add(p.split(), Token(FILLER, p))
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
    for v in V.PLACE_VERBS:
        for f in V.verb_forms(v.replace("+", " ")):
            addw(f, Token(VERB, f, "place"))
    for v in V.WANT_VERBS:
        for f in V.verb_forms(v):
            addw(f, Token(VERB, f, "want"))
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
    for key in phrases:
        known.update(key)
    known.update(("a", "i", "'s"))
    starts: dict[str, set[int]] = {}
    for key in phrases:
        if len(key) > 1:
            starts.setdefault(key[0], set()).add(len(key))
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
        if len(w) < 3 or not _WORD_CHARS.match(w):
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


def _allowed(word: str, cand: str, dist: int) -> bool:
    """Which single edits count as typos. Real words one edit from the vocabulary are
    common ("sauce"/"saucer", "cable"/"table"), so below 7 letters only a swap of
    neighbours ("pikc") or a doubled / undoubled letter ("lemmon", "carot", "grabb") is
    corrected; from 7 letters on any single edit is."""
    n = len(word)
    if n < 4 or dist != 1:
        return False
    if len(cand) == n and sorted(cand) == sorted(word):
        return True  # a swap
    if n >= 7:
        return True
    if len(cand) == n - 1:  # the typo has an extra letter: it must repeat a neighbour
        i = next((k for k in range(len(cand)) if cand[k] != word[k]), len(cand))
        return (i > 0 and word[i] == word[i - 1]) or (i + 1 < n and word[i] == word[i + 1])
    if len(cand) == n + 1:  # the typo lost a letter: it must be one of a doubled pair
        i = next((k for k in range(n) if cand[k] != word[k]), n)
        return (i > 0 and cand[i] == cand[i - 1]) or (i + 1 < len(cand) and cand[i] == cand[i + 1])
    return False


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
    length, then alphabetical), or ``word`` itself."""
    t = tables or _tables()
    if word in t.known or not _WORD_CHARS.match(word) or len(word) < 4:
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
        content = 0 if tok is None or tok.kind in (VERB, NOUN, ADJ, AF) else 1
        key = (dist, 0 if c[0] == word[0] else 1, content, abs(len(c) - len(word)), c)
        if best is None or key < best:
            best = key
    return best[-1] if best else word


# ----------------------------------------------------------------------------------------
# Tagging
# ----------------------------------------------------------------------------------------

def tag(words: list[str], tables: _Tables | None = None) -> list[Token]:
    """Longest-match phrase tagging followed by a context pass (see module docstring)."""
    t = tables or _tables()
    toks: list[Token] = []
    i, n = 0, len(words)
    while i < n:
        w = words[i]
        if w in ",;.!?:":
            toks.append(Token(PUNCT, w))
            i += 1
            continue
        hit = None
        for L in t.starts.get(w, ()):
            if i + L > n:
                continue
            key = tuple(words[i:i + L])
            if key in t.phrases:
                cand = t.phrases[key]
                if cand.kind == AF and i + L < n and _noun_like(words[i + L], t):
                    continue  # "in the left bowl" is "in" + "the left bowl", not "in the left"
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
        if hit is not None:
            toks.append(hit[0])
            i += hit[1]
            continue
        if w in t.words:
            toks.append(t.words[w])
        elif w == "'s":
            pass
        elif w.isdigit():
            toks.append(Token(NUM, w))
        else:
            toks.append(Token(WORD, w, t.lex.singular(w)))
        i += 1
    return _context(toks)


def _noun_like(w: str, t: _Tables) -> bool:
    """Could ``w`` continue a noun phrase (noun, "one", attribute word, unknown word)?"""
    tok = t.words.get(w)
    if tok is not None:
        return tok.kind in (NOUN, ONE, ADJ, SHADE)
    return w not in t.known and _WORD_CHARS.match(w) is not None


def _context(toks: list[Token]) -> list[Token]:
    """Resolve word-class ambiguities from the neighbours."""
    out: list[Token] = []
    for k, tok in enumerate(toks):
        prev = out[-1] if out else None
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        after_mod = prev is not None and (prev.kind in _MODIFIER_KINDS or prev.kind == THAT
                                          or (prev.kind == AF and prev.text in _DIR_WORDS))
        if tok.kind == VERB and tok.text in _PAST_FORMS and (
                prev is None or prev.kind in (NOUN, WORD, ONE, PRON, ADJ, AF, REL, MARKER, DET, THAT, AND, PUNCT)
                or (nxt is not None and nxt.kind == REL)):
            out.append(Token(MARKER, tok.text))  # "the cup placed on the plate": describes, not a command
        elif tok.kind == VERB and after_mod and " " not in tok.text:
            out.append(Token(NOUN, tok.text, _tables().lex.singular(tok.text)))
        elif tok.kind in (SEQ, ORD) and tok.text in _ORDINALS and after_mod:
            out.append(Token(ORD, tok.text))
        elif tok.kind == ORD and tok.text in ("first", "next", "last") and not after_mod:
            out.append(Token(SEQ, tok.text))
        elif tok.kind == PARTICLE and tok.text == "back" and after_mod:
            out.append(Token(AF, "back", "backmost"))
        elif tok.kind == VERB and tok.text in ("go", "goes", "going", "fit", "fits", "belong", "belongs") and not (
                nxt is not None and nxt.kind in (REL, PARTICLE)):
            out.append(Token(FILLER, tok.text))  # "go and pick": not "the apple goes in the bowl"
        else:
            out.append(tok)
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

    @property
    def empty(self) -> bool:
        return self.head is None and not self.pron and not self.one and not self.attrs and not self.af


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

    @property
    def text(self) -> str:
        return " ".join(t.text for t in self.toks if t.kind != PUNCT)


_NP_START = (DET, ADJ, NOUN, WORD, ONE, THAT, NUM, ORD, SHADE, PRON)
#: A relation to the speaker ("closest to me") is an anchor-free constraint in the user frame.
_SELF_RELATIONS = {"closest_to": "frontmost", "near": "frontmost", "next_to": "frontmost",
                   "in_front_of": "frontmost", "farthest_from": "backmost"}


class _Chunker:
    """Walks one clause's tokens; state is local to a single parse call."""

    def __init__(self, toks: list[Token], lex: Lexicon):
        self.t = toks
        self.i = 0
        self.lex = lex

    def peek(self, k: int = 0) -> Token | None:
        j = self.i + k
        return self.t[j] if j < len(self.t) else None

    def skip(self, *kinds: str) -> None:
        while self.peek() is not None and self.peek().kind in kinds:
            self.i += 1

    # -- noun phrases ----------------------------------------------------------------------
    def np(self) -> _NP | None:
        """``[det] {modifier} head [of NP] [with ...]`` or a pronoun; None if nothing fits."""
        start = self.i
        np = _NP()
        tok = self.peek()
        if tok is None:
            return None
        if tok.kind == PRON:
            self.i += 1
            np.pron = True
            return np
        if tok.kind == THAT:
            nxt = self.peek(1)
            if nxt is None or nxt.kind not in (NOUN, WORD, ONE, ADJ, AF, SHADE, NUM, ORD):
                self.i += 1
                np.pron = True
                return np
        head_known = False
        last_color_word: str | None = None
        last_material_word: str | None = None
        while (tok := self.peek()) is not None:
            k = tok.kind
            if k in (DET, THAT, NUM, SHADE, ORD):
                if np.head is not None and k in (DET, THAT):
                    break
                if (k == NUM and tok.text not in ("one", "single")) or tok.text in ("both", "these", "those"):
                    np.plural = True
                self.i += 1
            elif k == ADJ:
                if np.head is not None and head_known:
                    break
                if np.head is not None:  # "the akita black bowl": the unknown word was a modifier
                    np.head = None
                key, val = tok.value
                if key == "color":
                    val = self._color_conj(val)
                    last_color_word = tok.text
                elif key == "material":
                    last_material_word = tok.text
                np.attrs[key] = val
                self.i += 1
            elif k == AF:
                if np.head is not None or np.one:
                    break
                if isinstance(tok.value, str):
                    np.af.append(tok.value)
                elif " " not in tok.text and not tok.value.drops_object:
                    np.af.append(tok.value.af)  # "the leftmost cup"
                else:
                    break  # "on the left": a chain phrase, not a modifier
                self.i += 1
            elif k == REL and np.head is None and tok.value.relation in ("closest_to", "farthest_from") \
                    and " " not in tok.text:
                np.sup = tok.value.relation  # "the nearest cup (to the plate)"
                self.i += 1
            elif k == NOUN:
                np.head = tok.value
                np.generic = tok.value == "object"
                np.plural = np.plural or tok.text.split()[-1] != str(tok.value).split()[-1]
                head_known = True
                self.i += 1
            elif k == WORD:
                if head_known and tok.text.endswith("ly"):
                    break  # "the cup quickly": an adverb, not a compound head
                head_known = False  # "toy car", "coffee machine": the last noun is the head
                np.head = tok.value
                np.plural = np.plural or tok.text != tok.value
                self.i += 1
            elif k == ONE:
                np.one = True
                np.head = None
                self.i += 1
            elif k == OF:
                if np.one or np.head in V.TRUE_QUANTITY or np.head is None:
                    self.i += 1
                    np.one = False
                    np.head, head_known = None, False
                    continue
                if np.head in V.QUANTITY_NOUNS:  # "a box of cereal": keep box, drop the complement
                    self.i += 1
                    self.np()
                    break
                break
            else:
                break
        if np.head is not None and not head_known and last_color_word is not None and self.i - start >= 2 \
                and last_color_word in self.lex.category_words and self.t[self.i - 1].kind == WORD \
                and self.t[self.i - 2].text == last_color_word:
            np.attrs.pop("color", None)  # "orange juice": a fruit word modifying an unknown noun
        if np.head is None and not np.one:
            # "the orange" / "the glass": a colour or material word that is also a noun
            for word, key in ((last_color_word, "color"), (last_material_word, "material")):
                if word is not None and word in self.lex.category_words:
                    np.head = self.lex.singular(word)
                    np.attrs.pop(key, None)
                    break
        if self.peek() is not None and self.peek().kind == WITH:
            self._skip_with()
        if np.empty:
            self.i = start  # only determiners / numbers: not a noun phrase
            return None
        return np

    def _color_conj(self, first: str) -> str:
        """``yellow and white`` stays one colour value."""
        vals = [first]
        while True:
            a, b = self.peek(1), self.peek(2)
            if a is not None and a.kind == AND and b is not None and b.kind == ADJ and b.value[0] == "color":
                vals.append(b.value[1])
                self.i += 2
            else:
                break
        return " and ".join(vals)

    def _skip_with(self) -> None:
        """Skip a ``with ...`` phrase ("the mug with the red handle")."""
        self.i += 1
        while (tok := self.peek()) is not None and tok.kind in (DET, ADJ, NOUN, WORD, SHADE, NUM, ONE, AND, THAT):
            if tok.kind == AND and (self.peek(1) is None or self.peek(1).kind not in (ADJ, NOUN, WORD)):
                break
            self.i += 1

    # -- relation chains ------------------------------------------------------------------
    def chain(self, links: list[_Link], af: list[str], cues: list[str]) -> None:
        """``{[and] [marker] REL NP}*`` appended to ``links``; anchor-free phrases to ``af``."""
        conj = False
        negated = False
        while (tok := self.peek()) is not None:
            k = tok.kind
            if k == STOP and tok.text in ("not", "never", "no") and self._rel_ahead(1):
                negated = True  # "the lemon that is not in the bowl": not representable, dropped
                self.i += 1
                continue
            if negated and k == REL:
                self.i += 1
                self.skip(MARKER)
                if tok.value.relation == "between":
                    self.np()
                    if self.peek() is not None and self.peek().kind == AND:
                        self.i += 1
                if self.np() is not None:
                    log.debug("dropped the negated relation %r", tok.text)
                negated = False
                continue
            if k in (MARKER, FILLER, PARTICLE, STOP, SHADE) or (k == THAT and self._rel_ahead(1)) \
                    or (k == DET and self._rel_ahead(1)) or k == ME:
                self.i += 1
                continue
            if k == AND and self._rel_ahead(1):
                conj = True
                self.i += 1
                continue
            if k == AND and links and self.peek(1) is not None and self.peek(1).kind in _NP_START \
                    and self.peek(1).kind != PRON:
                save = self.i
                self.i += 1
                extra = self.np()
                if extra is not None and extra.head is not None and links[-1].relation != "between":
                    prev = links[-1]  # "near the lemon and the lime"
                    links.append(_Link(prev.relation, [extra], "conj", prev.spec, marked=prev.marked))
                    continue
                self.i = save
                break
            if k == AF and isinstance(tok.value, str):
                nxt = self.peek(1)
                if tok.text in ("right", "just") and nxt is not None and nxt.kind in (REL, AF):
                    self.i += 1  # "right next to": intensifier
                    continue
                af.append(tok.value)
                self.i += 1
                continue
            if k == AF:  # anchor-free phrase (RelSpec)
                spec: V.RelSpec = tok.value
                self.i += 1
                if spec.frame:
                    cues.append(spec.frame)
                af.append(spec.af)
                if spec.drops_object:
                    save = self.i
                    first = self.np()
                    if first is not None and self.peek() is not None and self.peek().kind == AND:
                        self.i += 1
                        second = self.np()
                        if second is not None and first.head and second.head:
                            af.pop()  # "in the middle of the bowl and the plate": between
                            links.append(_Link("between", [first, second], "conj" if conj or links else "target",
                                               V.RelSpec(relation="between")))
                            continue
                        self.i = save
                        first = self.np()
                    if first is None:
                        self.i = save
                    elif first.head is not None and not first.pron:
                        self._region(first, links, conj)
                continue
            if k == WITH:
                self._skip_with()
                continue
            if k != REL:
                break
            spec = tok.value
            marked = self.i > 0 and self.t[self.i - 1].kind in (MARKER, THAT, STOP)
            self.i += 1
            if spec.frame:
                cues.append(spec.frame)
            attach = "target" if not links else ("conj" if conj else "prev")
            conj = False
            self.skip(MARKER)
            if self.peek() is not None and self.peek().kind == ME and spec.relation in _SELF_RELATIONS:
                self.i += 1  # "(that is) closest to me": the viewer is the user
                af.append(_SELF_RELATIONS[spec.relation])
                cues.append("user")
                continue
            first = self.np()
            if first is None:
                log.debug("relation %r without an object", tok.text)
                continue
            if spec.relation == "between":
                second = None
                if self.peek() is not None and self.peek().kind == AND:
                    self.i += 1
                    second = self.np()
                if second is None and first.plural and first.head is not None:
                    links.append(_Link("between", [first, first], attach, spec))  # "between the two cups"
                elif second is None or second.pron or first.pron:
                    links.append(_Link("near", [first], attach, spec))
                else:
                    links.append(_Link("between", [first, second], attach, spec))
                continue
            if first.pron and spec.relation not in (None, "between"):
                links.append(_Link(self._resolve(spec, first), [first], attach, spec, marked=marked))
                continue  # "next to it": resolved to the previous target when primitives are built
            if first.pron or (first.head is None and not first.one):
                if first.af:
                    af.extend(first.af)  # "the cup from the left"
                continue
            relation = self._resolve(spec, first)
            if relation in DIRECTIONAL and first.head in V.SURFACE_NOUNS and not first.attrs:
                af.append({"left_of": "leftmost", "right_of": "rightmost", "in_front_of": "frontmost",
                           "behind": "backmost"}[relation])
                self._region(first, links, conj)
                continue
            links.append(_Link(relation, [first], attach, spec, marked=marked))

    def _region(self, np: _NP, links: list[_Link], conj: bool) -> None:
        """The object of a region phrase ("the left side of the table", "the middle of the
        tray"): a surface link when it is the work surface, else an in/on/near anchor."""
        attach = "target" if not links else ("conj" if conj else "prev")
        by_kind = V.RelSpec(relation="on", by_kind=True)
        if np.head in V.SURFACE_NOUNS:
            links.append(_Link("on", [np], attach, by_kind, surface=True))
        else:
            links.append(_Link(self._resolve(V.RelSpec(relation="near", by_kind=True), np), [np], attach, by_kind))

    def _rel_ahead(self, k: int) -> bool:
        tok = self.peek(k)
        while tok is not None and tok.kind in (MARKER, DET, THAT):
            k += 1
            tok = self.peek(k)
        return tok is not None and tok.kind in (REL, AF) and not (tok.kind == AF and tok.text in _DIR_WORDS
                                                                  and tok.text not in ("right", "left"))

    def _resolve(self, spec: V.RelSpec, np: _NP) -> str:
        if spec.by_kind:
            if self.lex.is_container(np.head):
                return "in"
            if self.lex.is_support(np.head):
                return "on"
        return spec.relation or "near"


def _clause_tokens(toks: list[Token]) -> list[tuple[list[Token], str]]:
    """Split the tag stream into clauses, each with the boundary that opened it."""
    clauses: list[tuple[list[Token], str]] = []
    cur: list[Token] = []
    boundary = "start"
    has_verb = False
    content_after_verb = False
    in_between = False

    seen_rel = False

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
            flush("comma" if tok.text in ",:" else "stop")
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
            if nxt.kind in (VERB, SEQ):
                flush("and")
                continue
            if prev is not None and prev.kind == ADJ and nxt.kind == ADJ:
                cur.append(tok)  # "yellow and white"
                continue
            listing = not has_verb and boundary in ("comma", "gap", "seq") and any(
                t.kind in (NOUN, WORD) for t in cur)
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
        elif has_verb and tok.kind in (NOUN, WORD, PRON, ONE, THAT):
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


def _relation_after_np(toks: list[Token], k: int) -> bool:
    """Does the noun phrase starting at ``toks[k]`` run into a relation phrase?"""
    while k < len(toks) and toks[k].kind in (DET, ADJ, NOUN, WORD, ONE, NUM, SHADE, ORD, THAT) or (
            k < len(toks) and toks[k].kind == AF and isinstance(toks[k].value, str)):
        k += 1
    while k < len(toks) and toks[k].kind in (MARKER, FILLER):
        k += 1
    return k < len(toks) and toks[k].kind in (REL, AF)


def _chunk_clause(toks: list[Token], boundary: str, lex: Lexicon) -> _Clause:
    c = _Clause(toks=toks, boundary=boundary)
    body = [t for t in toks if t.kind != CUE]
    c.cues = [t.value for t in toks if t.kind == CUE]
    v = next((k for k, t in enumerate(body) if t.kind == VERB), None)
    if v is None:
        ch = _Chunker(body, lex)
        ch.skip(FILLER, MARKER, STOP, AND, PARTICLE, ME)
        if ch.peek() is not None and ch.peek().kind == WORD and ch.peek(1) is not None \
                and ch.peek(1).kind in (DET, THAT, PRON):
            ch.i += 1  # "blorp the banana": an unknown verb or filler, not the head noun
        first = ch.peek()
        c.starts_with_rel = first is not None and first.kind in (REL, AF)
        c.target = ch.np()
        ch.chain(c.links, c.af, c.cues)
        return c
    c.verb = body[v]
    pre = _Chunker(body[:v], lex)
    pre.skip(FILLER, MARKER, STOP, ME, PARTICLE)
    pre_np = pre.np()
    pre_links: list[_Link] = []
    pre_af: list[str] = []
    if pre_np is not None:
        pre.chain(pre_links, pre_af, c.cues)
    ch = _Chunker(body[v + 1:], lex)
    ch.skip(PARTICLE, ME, FILLER, STOP)
    c.target = ch.np()
    ch.skip(PARTICLE, ME)
    if c.target is not None and c.target.pron and ch.peek() is not None and ch.peek().kind == PARTICLE:
        ch.i += 1
    ch.chain(c.links, c.af, c.cues)
    if pre_np is not None and not pre_np.pron and (c.target is None or c.target.empty or c.target.pron):
        # "the lemon right of the cup is the one to pick" / "the apple near the bowl, pick it up"
        c.target, c.links, c.af = pre_np, pre_links + c.links, pre_af + c.af
    return c


# ----------------------------------------------------------------------------------------
# Primitives
# ----------------------------------------------------------------------------------------

class ParseFailure(Exception):
    """Internal: the instruction cannot become a program; the message is the Program's
    ``error``. Never escapes :meth:`OfflineParser.parse`."""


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

    def tokens(self, instruction: str) -> list[Token]:
        """The tagged token stream (for debugging and the readable CLI view)."""
        return tag(self._words(instruction), self._t)

    # -- internals ------------------------------------------------------------------------
    def _words(self, instruction: str) -> list[str]:
        words = normalise(instruction)
        if len(words) > self.max_words:
            cut = max((k for k in range(self.max_words) if words[k] in (",", ".", ";", "!", "?", "and", "then")),
                      default=self.max_words)
            log.warning("instruction has %d words; reading the first %d", len(words), cut)
            words = words[:cut]
        return [correct_word(w, self._t) for w in words]

    def _parse(self, instruction: str) -> Program:
        words = self._words(instruction)
        if not [w for w in words if w not in ",;.!?:"]:
            raise ParseFailure("empty instruction")
        toks = tag(words, self._t)
        clauses = [_chunk_clause(ct, b, self._t.lex) for ct, b in _clause_tokens(toks)]
        prims: list[tuple[PrimitiveQuery, list[str]]] = []
        sentence_cue = next((cue for c in clauses for cue in c.cues), None)
        last_target: ObjectPhrase | None = None
        pending: _Clause | None = None
        last_verb: Token | None = None
        last_links: list[_Link] = []
        errors: list[str] = []
        any_verb = any(c.verb is not None for c in clauses)
        for idx, c in enumerate(clauses):
            if c.verb is None:
                if c.target is None and not c.links and not c.af:
                    continue  # cue-only / filler-only clause
                nxt = clauses[idx + 1] if idx + 1 < len(clauses) else None
                if c.target is not None and c.target.head and not c.target.one and nxt is not None \
                        and nxt.verb is not None and nxt.target is not None and nxt.target.pron:
                    pending = c  # "the orange near the bowl, grab it"
                    continue
                if prims and (c.starts_with_rel or (c.target is not None and c.target.one)
                              or (c.target is None and (c.links or c.af))):
                    prims[-1] = (self._append(prims[-1][0], c), prims[-1][1] + c.cues)
                    continue
                if last_verb is not None and c.target is not None and c.target.head \
                        and c.boundary in ("seq", "comma", "and", "gap"):
                    c.verb = last_verb  # "pick the apple, then the banana"
                    if last_links and not any(not l.spec.source for l in c.links) and (
                            last_verb.value == "place" or any(l.spec.dest for l in last_links)):
                        c.links = c.links + last_links  # "put the carrot in the pot, then the potato"
                elif c.target is not None and (c.target.head or c.target.one):
                    errors.append(f"no action verb found in '{c.text}'" if any_verb else "no action verb found")
                    continue
                else:
                    continue
            last_verb = c.verb
            last_links = [l for l in c.links if not l.spec.source]
            built, last_target = self._clause_prims(c, prims, pending, last_target, clauses, idx)
            pending = None
            prims.extend(built)
        if errors:
            raise ParseFailure(errors[0])
        if not prims:
            if not any_verb:
                raise ParseFailure("no action verb found")
            raise ParseFailure("no target object found")
        out = []
        for p, cues in prims:
            cue = next(iter(cues), None) or sentence_cue or "unspecified"
            out.append(_replace(p, frame_cue=cue))
        return Program(instruction, tuple(out), None)

    def _append(self, prim: PrimitiveQuery, c: _Clause) -> PrimitiveQuery:
        """An appositive clause ("..., the red one near the plate") adds to the previous
        primitive's referent: the target of a pick, the destination of a place."""
        extra_attrs = dict(c.target.attrs) if c.target is not None else {}
        af = tuple(prim.anchor_free) + tuple(c.af) + (tuple(c.target.af) if c.target else ())
        anchors = list(prim.anchors)
        if prim.action == "place" and anchors:
            dest = anchors[0]
            phrase = dest.phrase
            for k, v in extra_attrs.items():
                phrase = phrase.with_attribute(k, v)
            anchors[0] = AnchorPhrase(phrase, dest.relation, dest.relates)
            new = self._anchors(c.links, base_index=len(anchors), root=0)
        else:
            target = prim.target
            if not target.is_held_ref:
                for k, v in extra_attrs.items():
                    target = target.with_attribute(k, v)
            prim = _replace(prim, target=target)
            new = self._anchors(c.links, base_index=len(anchors), root="target")
        anchors.extend(new)
        return _replace(prim, anchors=tuple(anchors), anchor_free=tuple(dict.fromkeys(af)))

    def _phrase(self, np: _NP, last_target: ObjectPhrase | None) -> ObjectPhrase:
        if np.pron:
            return ObjectPhrase(ref="held")
        head = np.head
        if head is None and np.one:
            # "then the blue one": the latest target's category; with none, a generic object
            head = last_target.category if last_target is not None and last_target.category else "object"
        if head is None:
            raise ParseFailure("no target object found")
        return ObjectPhrase(head, tuple(sorted(np.attrs.items())))

    def _anchors(self, links: list[_Link], *, base_index: int = 0, root: str | int = "target",
                 one: str | None = None, pron: ObjectPhrase | None = None) -> list[AnchorPhrase]:
        """Links -> AnchorPhrases with ``relates`` indices (offset by ``base_index``).

        The first link relates to ``root``; a later link relates to the previous link's
        first anchor, or, when joined by "and", to whatever the previous link relates to."""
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
            first_index = base_index + len(out)
            for np in nps:
                if np.pron:
                    if pron is not None:  # "put the pear next to it": it = the previous target
                        out.append(AnchorPhrase(pron, relation, relates))
                    continue
                head = np.head if np.head is not None else (one if np.one else None)
                if head is None:
                    continue  # "on top of the red one" with no category to borrow
                out.append(AnchorPhrase(ObjectPhrase(head, tuple(sorted(np.attrs.items()))), relation, relates))
            if relation == "between":
                between_used = True
                if len(out) - (first_index - base_index) != 2:
                    del out[first_index - base_index:]
                    continue
            prev_index, prev_relates = first_index, relates
        return out

    def _clause_prims(self, c: _Clause, prims: list, pending: _Clause | None, last_target: ObjectPhrase | None,
                      clauses: list[_Clause], idx: int):
        """One clause -> one or two primitives (pick + place when a place has a source or a
        target locative). Returns (list of (primitive, clause cues), latest explicit target)."""
        verb_cls = c.verb.value
        target_np, links, af = c.target, list(c.links), list(c.af)
        if target_np is not None and target_np.pron and pending is not None:
            target_np = pending.target
            links = pending.links + links
            af = pending.af + af
            c.cues = pending.cues + c.cues
        cues = c.cues
        if verb_cls == "place" and not any(not l.spec.source for l in links):
            nxt = clauses[idx + 1] if idx + 1 < len(clauses) else None
            if nxt is not None and nxt.boundary == "gap" and nxt.links:
                # "put the apple and the pear in the bowl": the gapped clause's destination
                links = links + [l for l in nxt.links if not l.spec.source]
        # superlative adjective: "the nearest cup to the plate" / "the farthest cup"
        if target_np is not None and target_np.sup:
            if links and links[0].spec.by_kind and len(links[0].nps) == 1:
                links[0] = _Link(target_np.sup, links[0].nps, links[0].attach, V.RelSpec(relation=target_np.sup))
            else:
                af.append("frontmost" if target_np.sup == "closest_to" else "backmost")
        is_place = verb_cls == "place" or any(l.spec.dest and not l.spec.source and l.nps[0].head is not None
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
        if target_np.pron:
            if is_place:
                if not held_prev and prims and not prims[-1][0].target.is_held_ref:
                    target = prims[-1][0].target  # "move the cup to the tray, then put it by the plate"
                else:
                    target = ObjectPhrase(ref="held")
            else:
                if last_target is None:
                    raise ParseFailure("no target object found (the pronoun has nothing to refer to)")
                target = last_target
        else:
            target = self._phrase(target_np, last_target)
            last_target = target
        target_af = list(target_np.af)
        one = target.category if target.category else (last_target.category if last_target else None)
        # a pronoun anchor names the previous target, unless "it" already is the target
        pron = previous if previous is not None and previous != target and not target_np.pron else None
        if not is_place:
            anchors = self._anchors([l for l in links if not l.surface], one=one, pron=pron)
            prim = PrimitiveQuery("pick", target, tuple(anchors), tuple(dict.fromkeys(target_af + af)),
                                  constraints=("graspable",))
            return [(prim, cues)], last_target
        # place: split the chain into target locatives / sources and the destination chain
        if any(not l.surface for l in links if not l.spec.source):
            links = [l for l in links if not l.surface]
        dest_i = next((k for k, l in enumerate(links) if l.spec.dest and not l.spec.source), None)
        if dest_i is None:
            dest_i = next((k for k, l in enumerate(links) if not l.spec.source), None)
        if dest_i is None:
            raise ParseFailure(f"no destination found for '{c.verb.text}'")
        locatives = [l for k, l in enumerate(links) if k < dest_i or l.spec.source]
        dest_chain = [l for k, l in enumerate(links) if k >= dest_i and not l.spec.source]
        dest_chain[0] = _Link(dest_chain[0].relation, dest_chain[0].nps, "target", dest_chain[0].spec)
        dest_af = [a for a in dest_chain[0].nps[0].af]
        # anchor-free phrases after the destination describe the destination region
        anchors = tuple(self._anchors(dest_chain, one=one, pron=pron))
        if not anchors:
            raise ParseFailure(f"no destination found for '{c.verb.text}'")
        rel0 = anchors[0].relation
        constraint = "containment" if rel0 == "in" else "support" if rel0 == "on" else "placeable"
        if not target.is_held_ref and (locatives or target_af):
            locs = [_Link(l.relation, l.nps, l.attach if k else "target", l.spec) for k, l in enumerate(locatives)]
            pick = PrimitiveQuery("pick", target, tuple(self._anchors(locs, one=one, pron=pron)),
                                  tuple(dict.fromkeys(target_af)), constraints=("graspable",))
            place = PrimitiveQuery("place", ObjectPhrase(ref="held"), anchors, tuple(dict.fromkeys(dest_af + af)),
                                   constraints=(constraint,))
            return [(pick, cues), (place, cues)], last_target
        place = PrimitiveQuery("place", target, anchors, tuple(dict.fromkeys(dest_af + af)), constraints=(constraint,))
        return [(place, cues)], last_target


def _replace(p: PrimitiveQuery, **kw) -> PrimitiveQuery:
    d = dict(action=p.action, target=p.target, anchors=p.anchors, anchor_free=p.anchor_free, frame_cue=p.frame_cue,
             constraints=p.constraints)
    d.update(kw)
    return PrimitiveQuery(**d)


@lru_cache(maxsize=1)
def default_parser() -> OfflineParser:
    """A shared :class:`OfflineParser` (the parser holds no per-call state)."""
    return OfflineParser()


def parse_offline(instruction: str) -> Program:
    """Parse with the shared offline parser."""
    return default_parser().parse(instruction)


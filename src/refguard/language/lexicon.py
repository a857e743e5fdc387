"""Word knowledge of the language module: the shared lexicon and the phrase tables.

Part 1 reads the shared category / colour / size / material lexicon
(``refguard/data/lexicon.json``).

The same file feeds the offline parser (normalising words into categories and attributes)
and the object-evidence matcher (similarity between a phrase's category and a detector's
label). This module only reads it; nothing here depends on the grounding core.

File shape (``refguard.lexicon/v1``)::

    {"categories": {"pepper": {"synonyms": [...], "near": {"chili": 0.3}, "kind": "produce"}, ...},
     "colors":     {"red": {"synonyms": ["crimson", ...], "near": {"orange": 0.3}}, ...},
     "sizes":      {"small": {"synonyms": [...], "near": {...}}, ...},
     "materials":  {"wood": {"synonyms": ["wooden", ...], "near": {...}}, ...}}

``near`` values are similarities in (0, 1); a category's ``kind`` is one of ``produce``,
``food``, ``container``, ``support``, ``utensil``, ``tool``, ``toy``, ``object``.

Part 2 holds the phrase tables of the offline parser (verbs, relations, frame cues,
fillers). They are data (word sequences -> meaning); the parser in ``parser.py`` is a
chunker over the tagged stream and never looks whole sentences up. Patterns use a tiny
slot syntax expanded by :func:`expand`: words separated by spaces, ``a/b`` for
alternatives (``+`` joins words inside one alternative), a trailing ``?`` for an optional
slot, ``{P}`` for a possessor ("the", "my", "your", "the robot's", ...) that may carry a
frame cue, and ``{Q}`` for only the possessors that do.
"""

from __future__ import annotations

import re
import json
from dataclasses import dataclass
from functools import lru_cache
from itertools import product
from importlib import resources
from typing import Any, Mapping

from ..errors import ConfigError

#: Category kinds that make "put X to the Y" read as ``in`` / ``on``.
CONTAINER_KIND = "container"
SUPPORT_KIND = "support"

#: Irregular plurals the suffix rules get wrong.
_IRREGULAR_PLURALS = {
    "knives": "knife", "shelves": "shelf", "loaves": "loaf", "leaves": "leaf", "halves": "half",
    "wolves": "wolf", "mice": "mouse", "geese": "goose", "teeth": "tooth", "feet": "foot",
    "children": "child", "people": "person", "men": "man", "women": "woman", "dice": "die",
    "scarves": "scarf", "calves": "calf", "lives": "life", "wives": "wife", "thieves": "thief",
}
#: Words ending in "s" that are already singular (or have no singular in use).
_NOT_PLURAL = {
    "glass", "grass", "brass", "class", "mass", "bus", "lens", "gas", "chess", "dress", "press",
    "hummus", "asparagus", "cactus", "octopus", "virus", "hibiscus", "citrus", "couscous",
    "scissors", "chopsticks", "tongs", "pliers", "tweezers", "jeans", "pants",
    # tools and garments named in the plural only (one pair is one object): PLURALIA_TANTUM below
    "series", "species", "news", "atlas", "canvas", "alias", "bias", "this", "its", "his", "hers", "yours", "ours", "theirs", "is",
    "was", "has", "does", "plus", "us", "yes", "always", "perhaps", "nevertheless",
}


#: Tools and garments named in the plural only ("the shears", "the forceps"): one pair is one
#: object, so the word is singular; a count word still makes it plural ("both shears").
PLURALIA_TANTUM = frozenset({
    "scissors", "chopsticks", "tongs", "pliers", "tweezers", "jeans", "pants",
    "shears", "forceps", "clippers", "loppers", "secateurs", "pincers", "snips", "nippers", "crimpers",
    "calipers", "callipers", "binoculars", "goggles", "sunglasses", "eyeglasses", "spectacles", "headphones",
    "earphones", "trousers", "shorts", "leggings", "tights", "pajamas", "pyjamas", "overalls", "handcuffs",
    "suspenders"})
_NOT_PLURAL |= PLURALIA_TANTUM


@dataclass(frozen=True)
class Lexicon:
    """Read-only view of ``lexicon.json`` with the look-ups the parser needs.

    ``category_words`` maps every known surface form (canonical names, synonyms, their
    plurals) to the canonical category; ``color_words`` / ``size_words`` /
    ``material_words`` map a surface form to the normalised attribute value.
    """

    categories: Mapping[str, Mapping[str, Any]]
    colors: Mapping[str, Mapping[str, Any]]
    sizes: Mapping[str, Mapping[str, Any]]
    materials: Mapping[str, Mapping[str, Any]]
    category_words: Mapping[str, str]
    color_words: Mapping[str, str]
    size_words: Mapping[str, str]
    material_words: Mapping[str, str]

    # -- categories --------------------------------------------------------------------
    def canonical_category(self, noun: str) -> str | None:
        """Canonical category of a surface noun (``"aubergine"`` -> ``"eggplant"``), or None."""
        return self.category_words.get(noun)

    def kind(self, noun: str | None) -> str | None:
        """The ``kind`` of a noun's canonical category, or None when unknown."""
        if noun is None:
            return None
        canon = self.category_words.get(noun)
        if canon is None and " " in noun:  # "blue coffee mug" style compounds: try the head
            canon = self.category_words.get(noun.rsplit(" ", 1)[1])
        return self.categories[canon].get("kind") if canon else None

    def is_container(self, noun: str | None) -> bool:
        return self.kind(noun) == CONTAINER_KIND

    def is_support(self, noun: str | None) -> bool:
        return self.kind(noun) == SUPPORT_KIND

    def similarity(self, a: str, b: str) -> float:
        """Category similarity in [0, 1]: 1 for the same canonical category, the ``near``
        score for listed neighbours (symmetrised by max), else 0."""
        ca, cb = self.category_words.get(a, a), self.category_words.get(b, b)
        if ca == cb:
            return 1.0
        na = self.categories.get(ca, {}).get("near", {})
        nb = self.categories.get(cb, {}).get("near", {})
        return float(max(na.get(cb, 0.0), nb.get(ca, 0.0), na.get(b, 0.0), nb.get(a, 0.0)))

    # -- plurals -------------------------------------------------------------------------
    def singular(self, word: str) -> str:
        """Singular form of a noun: the lexicon first, then irregulars, then suffix rules
        (``-ies`` -> ``-y``, ``-oes`` -> ``-o`` for known nouns, sibilant ``-es``, ``-s``)."""
        if word in self.categories:
            return word
        canon = self.category_words.get(word)
        if canon is not None and _is_plural_of(word, canon):
            return canon
        if word in _IRREGULAR_PLURALS:
            return _IRREGULAR_PLURALS[word]
        if len(word) <= 3 or word in _NOT_PLURAL or not word.endswith("s"):
            return word
        cands = _singular_candidates(word)
        for cand in cands:
            if cand in self.category_words:
                return cand
        return _unknown_singular(word, cands)


def _is_plural_of(word: str, canon: str) -> bool:
    return word != canon and word in (canon + "s", canon + "es", canon[:-1] + "ies", canon[:-1] + "ves",
                                      canon[:-2] + "ves")


#: Nouns in ``-ie`` whose plural ``-ies`` is not ``-y`` ("cookies", "brownies").
_IE_NOUNS = frozenset(("cookie", "brownie", "smoothie", "movie", "goodie", "pixie", "zombie", "selfie", "hoodie",
                       "beanie", "onesie", "rookie", "calorie", "genie", "sweetie", "roomie", "veggie", "birdie",
                       "necktie", "bowtie", "tie", "pie", "magpie", "lie", "talkie", "walkie", "boogie", "aussie",
                       "bookie", "cutie", "newbie", "junkie", "collie", "eerie", "prairie", "lassie", "bootie"))


def _unknown_singular(word: str, cands: list[str]) -> str:
    """Singular of a plural the lexicon does not know: ``-ies`` -> ``-y`` ("lilies" ->
    lily, "peonies" -> peony) unless the singular is a known ``-ie`` noun ("cookies");
    a sibilant ``-ches`` / ``-shes`` / ``-sses`` / ``-xes`` loses ``-es`` ("brushes" ->
    brush, "torches" -> torch, "dresses" -> dress); otherwise the last candidate (``-s``)."""
    if word.endswith("ies") and len(word) > 4 and word[:-1] not in _IE_NOUNS:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes")) and word[:-1] not in _E_SIBILANT_NOUNS:
        return word[:-2]
    return cands[-1]


#: Nouns ending in a sibilant + ``e`` whose plural is just ``-s`` ("niches", "quiches").
_E_SIBILANT_NOUNS = frozenset(("niche", "quiche", "cache", "moustache", "mustache", "headache", "cliche",
                               "avalanche", "panache", "creche", "douche", "microfiche", "attache", "pastiche"))


def _singular_candidates(word: str) -> list[str]:
    """Possible singulars of ``word``, most specific first; the last is the default."""
    out = []
    if word.endswith("ies") and len(word) > 4:
        out.append(word[:-3] + "y")
    if word.endswith("oes"):
        out.append(word[:-2])
    if word.endswith(("ches", "shes", "sses", "xes", "zes")):
        out.append(word[:-2])
    if word.endswith("ves"):
        out.append(word[:-3] + "f")
        out.append(word[:-3] + "fe")
    if word.endswith("ss") or word.endswith("us") or word.endswith("is"):
        out.append(word)
    else:
        out.append(word[:-1])
    return out


def _words(section: Mapping[str, Mapping[str, Any]], name: str) -> dict[str, str]:
    out: dict[str, str] = {}
    for key, entry in section.items():
        if not isinstance(entry, Mapping):
            raise ConfigError(f"lexicon.{name}.{key}", "expected an object")
        out.setdefault(key, key)
        for syn in entry.get("synonyms", ()):
            out.setdefault(str(syn).lower().replace("-", " "), key)
        for n, s in entry.get("near", {}).items():
            if not 0.0 < float(s) < 1.0:
                raise ConfigError(f"lexicon.{name}.{key}.near.{n}", f"similarity must be in (0, 1), got {s}")
    return out


def lexicon_from_dict(d: Mapping[str, Any]) -> Lexicon:
    """Build a :class:`Lexicon` from the parsed JSON; raises ConfigError naming a bad field."""
    for key in ("categories", "colors", "sizes", "materials"):
        if not isinstance(d.get(key), Mapping):
            raise ConfigError(f"lexicon.{key}", "expected an object")
    cats = d["categories"]
    cat_words = _words(cats, "categories")
    for key in cats:  # regular plurals of canonical names
        for plural in (key + "s", key + "es"):
            cat_words.setdefault(plural, key)
    return Lexicon(categories=cats, colors=d["colors"], sizes=d["sizes"], materials=d["materials"],
                   category_words=cat_words, color_words=_words(d["colors"], "colors"),
                   size_words=_words(d["sizes"], "sizes"), material_words=_words(d["materials"], "materials"))


@lru_cache(maxsize=1)
def _lemma_tables() -> Any:
    """``lemminflect.getAllLemmas`` (word -> {part of speech: lemmas}, {} for a non-word), imported
    on the first call (its tables load once, ~0.5 s); None without the package."""
    try:
        import lemminflect
    except ImportError:  # pragma: no cover - a core dependency; without it no real-word knowledge
        return None
    return lemminflect.getAllLemmas


@lru_cache(maxsize=8192)
def english_lemmas(word: str) -> frozenset[str]:
    """The lemmas of an English ``word`` in any part of speech (lemminflect's tables); empty for a
    non-word ("chian") or without the package. Used by the parser (real words keep their
    spelling) and the coverage checker."""
    f = _lemma_tables()
    return frozenset(x for v in f(word).values() for x in v) if f is not None else frozenset()


@lru_cache(maxsize=8192)
def english_pos(word: str) -> frozenset[str]:
    """The parts of speech English has for ``word`` ("ADJ", "NOUN", "VERB", ...); empty for a
    non-word or without the package."""
    f = _lemma_tables()
    return frozenset(f(word)) if f is not None else frozenset()


@lru_cache(maxsize=1)
def load_lexicon() -> Lexicon:
    """The packaged lexicon (read once, cached)."""
    text = resources.files("refguard").joinpath("data", "lexicon.json").read_text(encoding="utf-8")
    return lexicon_from_dict(json.loads(text))


# ======================================================================================
# Part 2: phrase tables of the offline parser
# ======================================================================================

# ----------------------------------------------------------------------------------------
# Pattern expansion
# ----------------------------------------------------------------------------------------

#: Possessors that may stand in a directional phrase ("to {P} left of") and the frame
#: cue each one states (None: no cue; "its": relative to a pronoun's referent, which a
#: primitive cannot express, so the parser drops the phrase).
POSSESSORS: dict[tuple[str, ...], str | None] = {
    ("the",): None,
    ("my",): "user", ("our",): "user", ("the", "user", "'s"): "user", ("user", "'s"): "user",
    ("the", "human", "'s"): "user", ("the", "person", "'s"): "user", ("the", "operator", "'s"): "user",
    ("your",): "robot", ("the", "robot", "'s"): "robot", ("robot", "'s"): "robot", ("the", "robot"): "robot",
    ("robot",): "robot", ("its",): "its", ("their",): "its",
    ("the", "camera", "'s"): "camera", ("camera", "'s"): "camera", ("the", "camera"): "camera",
    ("camera",): "camera", ("the", "image", "'s"): "camera", ("image",): "camera",
}


def expand(pattern: str) -> list[tuple[tuple[str, ...], str | None]]:
    """All word sequences a pattern stands for, each with the frame cue of its possessor."""
    slots: list[list[tuple[tuple[str, ...], str | None]]] = []
    for slot in pattern.split():
        if slot in ("{P}", "{Q}"):  # {Q}: only possessors that state a frame ("my", "your", ...)
            slots.append([(w, c) for w, c in POSSESSORS.items()
                          if slot == "{P}" or c not in (None, "its")])
            continue
        optional = slot.endswith("?")
        alts = slot.rstrip("?").split("/")
        opts: list[tuple[tuple[str, ...], str | None]] = [(tuple(a.replace("+", " ").split()), None) for a in alts]
        if optional:
            opts.append(((), None))
        slots.append(opts)
    out = []
    for combo in product(*slots):
        words: tuple[str, ...] = ()
        cue = None
        for w, c in combo:
            words += w
            cue = cue or c
        if words:
            out.append((words, cue))
    return out


# ----------------------------------------------------------------------------------------
# Relations
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class RelSpec:
    """What a relation phrase means.

    ``relation``: one of the spec's relations, or None for an anchor-free phrase.
    ``af``: an anchor-free constraint (``leftmost``...) when the phrase takes no anchor.
    ``frame``: the frame cue the phrase itself states ("my left" -> ``user``).
    ``dest``: a strong destination marker (into, onto, bare "to") that turns a pick verb
    into a place. ``source``: the phrase names where the target comes from (from, out of,
    off). ``by_kind``: the relation depends on the anchor's kind (container -> in,
    support -> on, else ``relation``). ``drops_object``: an anchor-free phrase that still
    consumes a noun phrase ("in the middle of the table").
    """

    relation: str | None = None
    af: str | None = None
    frame: str | None = None
    dest: bool = False
    source: bool = False
    by_kind: bool = False
    drops_object: bool = False


_DIR = {"left": ("left_of", "leftmost"), "right": ("right_of", "rightmost")}

#: (pattern, RelSpec) pairs; expanded into the phrase table by the parser.
REL_PATTERNS: list[tuple[str, RelSpec]] = []


def _rel(patterns: str | list[str], **kw) -> None:
    for p in [patterns] if isinstance(patterns, str) else patterns:
        REL_PATTERNS.append((p, RelSpec(**kw)))


for _d, (_rel_name, _af) in _DIR.items():
    _rel([f"{_d} of", f"{_d} side/hand/end of", f"{_d} hand side of", f"{_d}hand side of", f"{_d}ward/{_d}wards of",
          f"to/on/at/towards/toward/onto/in {{P}} {_d} of",
          f"to/on/at/towards/toward/onto/in {{P}} {_d} side/hand/end/edge of",
          f"to/on/at/towards/toward/onto/in {{P}} {_d} hand side of",
          f"to/on/at/towards/toward/onto/in {{P}} {_d}hand side of",
          "{P} " + _d + " of", f"to/on/at/towards/toward/onto/in {_d} side/hand/end? of",
          f"to/on/at the immediate/direct {_d} of"], relation=_rel_name)
    _rel([f"of the {_d}", f"of the {_d} side", f"of {_d}", f"of {_d} side"], af=_af)  # "the bowl of (the) left"
    _rel([f"{_d}most", f"{_d} most", f"most {_d}", f"far {_d}", f"furthest/farthest/extreme {_d}",
          f"furthest/farthest to/on the {_d}", f"{_d}most side",
          f"to/on/at/towards/toward/in {{P}} {_d}", f"to/on/at/towards/toward/in {{P}} {_d} side/hand/end/edge",
          f"to/on/at/towards/toward/in {{P}} {_d} hand side", f"to/on/at/towards/toward/in {{P}} {_d}hand side",
          f"to/on/at/in {{P}} far/very/extreme {_d}", f"to/on/at/in {{P}} far/very/extreme {_d} side/end/edge",
          f"all the way to/on/at {{P}} {_d}", f"all the way {_d}", f"way to/on {{P}} {_d}",
          f"to/on/at/in {{P}} far/very/extreme {_d} hand side", f"to/on/at/in {{P}} far/very/extreme {_d}hand side",
          f"on/at/to {{P}} {_d}most side/end/edge", f"{_d} hand", f"{_d}hand",
          f"{{Q}} {_d}", f"{{Q}} {_d} side/hand",
          # comparatives of a side describe the one of them further that way ("the cup more left")
          f"more/further/farther {_d}", f"more/further/farther to/on/towards/toward the {_d}",
          f"more/further/farther to/on the {_d} side"], af=_af)

_rel(["in front of", "in {P} front of", "at {P} front of", "to {P} front of", "ahead of",
      "in front side of", "at the front side of", "on the front side of", "on the near side of"],
     relation="in_front_of")
_rel(["in front", "in {P} front", "at {P} front", "to {P} front", "frontmost", "front most", "foremost",
      "most front", "closest to {P} front", "at the front row", "in the front row", "on the near side",
      "at the near end", "furthest/farthest to/at/in/toward/towards the front",
      "more/further/farther to/towards/toward the front", "more/further/farther forward", "more in front",
      "furthest/farthest forward/front"],
     af="frontmost")
_rel(["at/on/to the near end of", "at the near side of"], relation="in_front_of")
_rel(["nearest/closest to me/us", "nearest/closest me/us", "near/close to me/us", "next to me/us",
      "in front of me/us", "closer to me/us", "nearer to me/us"], af="frontmost", frame="user")
_rel(["on/at my/our side", "on/at my/our side of the table"], af="frontmost", frame="user")
_rel(["on/at your side", "on/at your side of the table", "on/at the+robot+'s side"], af="frontmost", frame="robot")
_rel(["behind", "at/in/to {P} back of", "in back of", "at/to {P} rear of", "at/on the back side of",
      "on the far side of", "on the other side of", "at the far side of", "in the rear of",
      "at/on/to the far end of"], relation="behind")
_rel(["at/in/to {P} back", "at/in/to {P} rear", "backmost", "back most", "rearmost", "hindmost", "most back",
      "at/in the back row", "at the far end", "on the far side", "farthest/furthest away",
      "at/in the very back", "far back", "furthest/farthest to/at/in/toward/towards the back/rear",
      "more/further/farther to/towards/toward the back/rear", "more/further/farther back",
      "furthest/farthest back"], af="backmost")
_rel(["farthest/furthest from me/us", "farthest/furthest away from me/us", "far from me/us", "far away from me/us",
      "further/farther from me/us", "away from me/us"], af="backmost", frame="user")
# the same superlatives read against the robot / camera viewpoint
for _who, _frame in (("you", "robot"), ("the robot", "robot"), ("the camera", "camera"), ("camera", "camera")):
    _w = _who.replace(" ", "+")
    _rel([f"nearest/closest to {_w}", f"nearest/closest {_w}", f"near/close to {_w}", f"in front of {_w}",
          f"right in front of {_w}", f"closer/nearer to {_w}"], af="frontmost", frame=_frame)
    _rel([f"farthest/furthest from {_w}", f"farthest/furthest away from {_w}", f"far from {_w}"],
         af="backmost", frame=_frame)

_rel(["in/at {P} middle", "in/at {P} very/exact/dead/true middle", "middle", "midmost", "in/at {P} middle row",
      "right/smack/dead in the middle", "of the middle", "of middle"], af="middle")  # learner "the jug of (the) middle"
_rel(["in/at {P} middle of", "in/at {P} very/exact/dead/true middle of", "in/at middle of",
      "right/smack/dead/just/exactly in/at the middle of"], af="middle", drops_object=True)
_rel(["in/at {P} center/centre", "in/at {P} very/exact/dead/true center/centre", "central", "centered", "centred",
      "center/centre most", "dead center/centre", "of the center/centre", "of center/centre"], af="center")
_rel(["in/at {P} center/centre of", "in/at {P} very center/centre of", "in/at center/centre of",
      "right/smack/dead/just/exactly in/at the center/centre of"], af="center", drops_object=True)

_rel(["between", "in between", "in-between", "betwixt", "midway between", "halfway between",
      "in the middle between", "in/at the middle/center/centre of both", "somewhere between"], relation="between")

_rel(["near", "near to", "nearby", "close to", "closer to", "nearer to", "nearer", "closer", "close by", "by",
      "around", "in the vicinity of",
      "not far from", "in the neighborhood/neighbourhood of", "near by", "close beside/by"], relation="near")
_rel(["towards", "toward", "over towards/toward"], relation="near", dest=True)
_rel(["next to", "beside", "besides", "alongside", "along side", "adjacent to", "adjacent", "by the side of",
      "at/to/on the side of", "side by side with", "neighbouring", "neighboring", "flanking",
      "right next to", "right beside", "immediately next to", "directly next to", "just next to",
      "next door to", "against", "up against", "right up against", "flush against",
      "touching", "in contact with", "that touches", "which touches", "butting up against"], relation="next_to")
_rel(["closest to", "nearest to", "nearest", "closest", "most near to", "the closest to", "the nearest to",
      "closest by"], relation="closest_to")
_rel(["farthest from", "furthest from", "farthest away from", "furthest away from", "most distant from",
      "far from", "far away from", "away from", "the farthest from", "the furthest from", "farther from",
      "further from", "farthest", "furthest"], relation="farthest_from")
_rel(["on", "on top of", "on the top of", "upon", "atop", "on top", "resting on", "over", "above", "on the surface of",
      "sitting on top of"], relation="on")
_rel(["onto", "on to", "on to the top of", "onto the top of"], relation="on", dest=True)
_rel(["in", "inside", "inside of", "within", "in the inside of", "inside the interior of"], relation="in")
_rel(["into", "in to", "into the inside of"], relation="in", dest=True)
_rel(["out of", "from inside", "from inside of", "from within", "from out of", "out from", "out of the inside of"],
     relation="in", source=True)
_rel(["off", "off of", "from on top of", "from the top of", "from atop", "from off"], relation="on", source=True)
_rel(["from under", "from underneath", "from beneath", "from below", "out from under"], relation="under", source=True)
_rel(["from", "from the direction of"], relation="near", source=True, by_kind=True)
_rel(["to", "over to", "across to", "back to", "up to", "down to", "back into/onto"], relation="near", dest=True,
     by_kind=True)
_rel(["under", "below", "beneath", "underneath", "under neath", "underneath of", "down under"], relation="under")
_rel(["at"], relation="near")

# ----------------------------------------------------------------------------------------
# Frame cues (sentence-level phrases)
# ----------------------------------------------------------------------------------------

CUE_PATTERNS: list[tuple[str, str]] = []
#: Nouns of a viewpoint that say nothing else ("view", "pov", "frame of reference"); with "side",
#: "position" and "end", which also name places, they make ``_VIEW``.
_PURE_VIEW = ("perspective/view/viewpoint/angle/frame/pov/eyes/standpoint/vantage+point/point+of+view"
              "/frame+of+reference/reference+frame/point+of+reference")
_VIEW = _PURE_VIEW + "/side/position/end"
for _poss, _frame in (("my/our", "user"), ("the+user+'s/the+human+'s/user+'s/human+'s/the+person+'s", "user"),
                      ("your", "robot"), ("the+robot+'s/robot+'s/the+robots/robots/the+robot", "robot"),
                      ("the+camera+'s/camera+'s/the+camera/the+cameras/camera", "camera")):
    CUE_PATTERNS += [(f"from/in/through/according+to/relative+to/with+respect+to {_poss} own? {_VIEW}", _frame),
                     (f"as seen from/by/in/through {_poss} {_VIEW}", _frame),
                     (f"seen from/through {_poss} {_VIEW}", _frame),
                     (f"looking from {_poss} {_VIEW}", _frame),
                     # said bare, as a heading or an aside: "camera pov: ...", "..., my point of view"
                     (f"{_poss} own? {_PURE_VIEW}", _frame)]
CUE_PATTERNS += [(f"robot {_PURE_VIEW}", "robot"), (f"user/human {_PURE_VIEW}", "user")]  # "robot pov: ..."
# "as viewed by the robot", "when seen from the camera", "as observed from me"
for _who, _frame in (("me/us/the+user/the+human/the+person", "user"), ("you/the+robot/the+robots", "robot"),
                     ("the+camera/camera/the+external+camera", "camera")):
    CUE_PATTERNS += [(f"as/when? viewed/seen/observed/looked+at by/from/through {_who}", _frame)]
CUE_PATTERNS += [
    ("for you", "robot"), ("for the robot", "robot"), ("for the camera", "camera"),
    ("from yours", "robot"), ("from your side", "robot"), ("from mine", "user"), ("as seen from yours", "robot"),
    ("using/with/by your left and right", "robot"), ("using/with/by my left and right", "user"),
    ("using/with/by the robot+'s left and right", "robot"), ("your left and right", "robot"),
    ("from where i/we am/are/was/is standing/sitting/looking", "user"),
    ("from where i/we stand/sit/look/am/are", "user"),
    ("as i/we see/view it/this/them/things", "user"), ("the way i/we see/view it/this/them", "user"),
    ("as seen by/from me/us", "user"), ("as i/we look at it/them/this/the+table/the+scene", "user"),
    ("as i am looking at it/them/this", "user"), ("relative to me/us", "user"), ("with respect to me/us", "user"),
    ("from me/us", "user"), ("from my/our side of the table", "user"), ("from the user", "user"),
    ("where i/we stand/am", "user"), ("from where you stand/are/sit/look", "robot"),
    ("from where the+robot/robot is/stands/sits/looks/sees", "robot"),
    ("from where the+camera/camera is/stands/sits/looks/sees/hangs/points", "camera"),
    ("where you stand/are", "robot"), ("in my/our eyes", "user"),
    ("in my/our frame", "user"), ("in the user frame", "user"), ("in the human frame", "user"),
    ("user frame/view/perspective/side", "user"), ("human view/perspective/frame", "user"),
    ("as you/the+robot see/sees/view/views it/this/them/things", "robot"), ("the way you see it", "robot"),
    ("as seen by/from you/the+robot", "robot"), ("relative to you/the+robot", "robot"),
    ("with respect to you/the+robot", "robot"), ("from the robot", "robot"), ("from you", "robot"),
    ("in the robot frame", "robot"), ("in the robot base frame", "robot"), ("in the base frame", "robot"),
    ("robot frame/view/perspective/side", "robot"), ("in robot frame/coordinates", "robot"),
    ("in/from/on the image/picture/photo/photograph/screen/frame/display/footage/monitor", "camera"),
    # the screen a remote user watches shows the external camera's image ("on my screen", "in photo")
    ("in/from/on my/our/your/this image/picture/photo/photograph/screen/display/footage/monitor", "camera"),
    ("in/on image/picture/photo/photograph/screen/display/footage", "camera"),
    ("in/from/on the camera image/picture/feed/view/frame/footage/stream", "camera"),
    ("as seen by/from/in/through the camera", "camera"), ("seen by/from/through the camera", "camera"),
    ("as the camera sees it", "camera"), ("from the camera", "camera"), ("from the external camera", "camera"),
    ("in/from the external camera view/frame/image", "camera"), ("camera view/perspective/frame", "camera"),
    ("in/from the top view", "camera"), ("in camera frame/view/coordinates", "camera"),
    ("relative to the camera", "camera"), ("with respect to the camera", "camera"),
]

# ----------------------------------------------------------------------------------------
# Verbs
# ----------------------------------------------------------------------------------------

PICK_VERBS = ("pick", "grab", "grasp", "grip", "lift", "fetch", "retrieve", "snatch", "collect", "seize", "obtain",
              "pluck", "select", "choose", "nab", "hold", "remove", "pull", "get", "take", "bring", "carry", "hand",
              "give", "pass", "acquire", "raise", "scoop", "catch", "extract", "clutch", "deliver", "find", "locate",
              "snag", "yank", "grasp", "procure", "secure", "gather")
#: Pick verbs whose -ing form names a thing ("fishing line", "fishing rod"): only these forms are verbs.
PICK_VERB_WORDS = ("fish", "fishes", "fished")
PLACE_VERBS = ("place", "put", "drop", "set", "stack", "stick", "pop", "lay", "position", "deposit", "insert",
               "leave", "rest", "load", "toss", "throw", "slide", "arrange", "hang", "park", "settle", "lower",
               "return", "move", "relocate", "shift", "transfer", "transport", "slot", "tuck", "plop", "dump",
               "release", "store", "put+away", "pile", "stash", "stow", "drag", "go", "belong", "fit",
               "reposition", "replace", "center", "centre", "nest", "perch",
               "keep", "chuck", "bung", "shelve", "file", "slip", "hook", "plonk", "pack")  # "kindly keep the tumbler in the bowl" (Indian English), "chuck it in the bin"
WANT_VERBS = ("need", "want", "require")
#: Verbs of moving oneself to a place ("head over to the red cup and lift it").
MOTION_VERBS = ("walk", "head", "navigate", "proceed", "travel", "drive", "approach")
PICK_PHRASES = ("pick up", "pick out", "pick off", "take out", "take up", "get out", "lift up", "lift out",
                "grab hold of", "get hold of", "take hold of", "scoop up", "pull out", "fish out", "hand over",
                "pass over", "would like", "'d like", "d like", "would love", "'d love", "i ll take", "i will take",
                "i 'll take", "go get", "go grab", "go fetch", "pick up and hold", "look for", "search for",
                "take away", "bring over", "bring up", "bring down", "get down", "fetch over", "reach for", "reach out for", "reach over for", "be picked up", "be picked", "be grabbed", "be lifted", "be taken", "be fetched",
                "be removed", "get picked up")
PLACE_PHRASES = ("put down", "set down", "lay down", "place down", "drop off", "put back", "place back",
                 "set back", "put away", "put it down", "drop down", "lower down", "be placed", "be put", "be moved",
                 "be set", "be dropped", "be stacked", "be positioned", "be laid", "be returned", "be transferred",
                 "be relocated", "be stored", "be left", "be kept", "get placed", "get put", "get moved",
                 "be sitting", "be resting", "be lying", "end up", "ends up", "go back", "goes back", "belongs",
                 "ended up", "ending up")
#: Irregular / doubled forms the suffix rules miss.
_ING = {"put": "putting", "set": "setting", "drop": "dropping", "grab": "grabbing", "get": "getting",
        "pop": "popping", "nab": "nabbing", "grip": "gripping", "slot": "slotting", "plop": "plopping"}


_PAST = {"take": ("took", "taken"), "get": ("got", "gotten"), "bring": ("brought",), "give": ("gave", "given"),
         "hold": ("held",), "lay": ("laid",), "throw": ("threw", "thrown"), "choose": ("chose", "chosen"),
         "catch": ("caught",), "seize": ("seized",), "find": ("found",), "put": (), "set": (), "hang": ("hung",),
         "leave": (), "go": ("went", "gone"), "fit": (), "lift": ("lifted",), "drop": ("dropped",),
         "grab": ("grabbed",),
         "pop": ("popped",), "nab": ("nabbed",), "grip": ("gripped",), "slot": ("slotted",), "plop": ("plopped",),
         "stop": ("stopped",), "snag": ("snagged",), "keep": ("kept",)}


def past_forms(v: str) -> tuple[str, ...]:
    """Past / participle forms ("moved", "took"); the parser reads them as commands only
    where they do not follow a noun ("if you moved the cup" vs "the cup moved there")."""
    if " " in v:
        return ()
    if v in _PAST:
        return _PAST[v]
    if v.endswith("e"):
        return (v + "d",)
    if v.endswith("y") and len(v) > 2 and v[-2] not in "aeiou":
        return (v[:-1] + "ied",)
    return (v + "ed",)


def verb_forms(v: str) -> tuple[str, ...]:
    """Base, third-person and -ing forms of a verb (past forms are left out on purpose:
    "the cup placed on the plate" describes, it does not command)."""
    if " " in v:
        return (v,)
    third = v + "es" if v.endswith(("s", "sh", "ch", "x", "z", "o")) else v + "s"
    if v in _ING:
        ing = _ING[v]
    elif v.endswith("ie"):
        ing = v[:-2] + "ying"
    elif v.endswith("e") and not v.endswith("ee"):
        ing = v[:-1] + "ing"
    else:
        ing = v + "ing"
    return (v, third, ing)


# ----------------------------------------------------------------------------------------
# Function words, fillers
# ----------------------------------------------------------------------------------------

#: "do the same with X" after a put: X goes to the same destination ("X too").
SAME_WITH_PHRASES = tuple(f"{d}{t} {p}" for d in ("do the same", "the same", "do likewise", "repeat that", "repeat this",
                                                  "repeat")
                          for t in ("", " thing") if not (t and d.startswith(("do likewise", "repeat")))
                          for p in ("with", "for"))
#: Phrases dropped wherever they occur (politeness, hedges, discourse markers).
FILLER_PHRASES = (
    "please", "pls", "plz", "kindly", "could you", "can you", "would you", "will you", "could u", "can u",
    "would you mind", "do you mind", "would you be so kind as to", "be so kind as to", "would you be so kind to",
    "be so kind and", "would you kindly", "could you kindly", "can you please", "could you please",
    "i need you to", "i want you to", "i would like you to", "i 'd like you to", "i d like you to",
    "i would love for you to", "i 'd love for you to", "i would love it if you could", "i need the robot to",
    "i want the robot to", "you should", "you need to", "you must", "you can", "you could", "you will",
    "you have to", "you 've got to", "go ahead and", "go and", "go on and", "try to", "try and", "make sure to",
    "make sure you", "help me", "help me to", "let us", "let 's", "lets", "hey", "hi", "hello", "yo",
    "go on", "i appreciate it if you", "i would appreciate it if you", "i 'd appreciate it if you",
    "i would appreciate it if you could", "real quick", "like",
    "hey robot", "ok robot", "okay robot", "robot ,", "ok", "okay", "alright", "all right", "so", "now",
    "just", "simply", "carefully", "gently", "quickly", "slowly", "also", "too", "as well", "again", "likewise",
    "similarly", "the same way", "in the same way",
    "for me", "thanks", "thank you", "cheers", "there", "here", "over there", "over here", "right away",
    "right now", "asap", "at once", "if you can", "if you could", "if possible", "if you would", "when you can",
    "is the one to", "is the one that you should", "is the one i want you to", "is what i want you to",
    "is the one you should", "is the one i want", "is what i want", "is the one i need", "is what i need",
    "for a moment", "for a second", "um", "uh", "erm", "hmm", "well", "actually", "basically", "i think",
    "i guess", "maybe", "perhaps", "will", "shall", "i", "we", "you", "do", "does", "did", "should", "would",
    "could", "might", "must", "it is", "colored", "coloured", "colour", "color", "looking", "what", "one more time",
    "once more", "for us", "quick", "fast", "be careful", "with care", "it 's", "there 's", "there is",
    "there are", "i see", "you see", "see", "who", "to be", "the robot", "robot", "again please", "if you please",
    "so that it is", "so that it 's", "so it is", "such that it is", "so that they are", "so they are",
    "so that it sits", "so that it ends up", "so it ends up", "where it is", "where it will be",
    "needs to", "need to", "has to", "have to", "ought to", "is to", "are to", "supposed to",
    "yeah", "yes", "yep", "looking at it", "looking at this", "looking at the table", "looking at them",
    # narration and plan frames that announce the action ("what we want to do is grab ...", "the next
    # step is to ...", "all you have to do is ..."; "we're going to take ..." is read by the parser)
    *(f"what {s} {v} to do is" for s in ("i", "we", "you") for v in (
        "want", "need", "have", "would like", "are going", "am going", "will have", "are trying", "wanna")),
    *(f"what {s} do next is" for s in ("i", "we", "you")), "what we do now is", "what we do next is",
    *(f"{d} next {n} is{t}" for d in ("the", "our", "your") for n in ("step", "thing", "thing to do", "job", "move")
      for t in ("", " to")),
    *(f"all {s} {v} to do is" for s in ("i", "we", "you") for v in ("need", "have", "want", "got")),
    *(f"{d} {n} is to" for d in ("your", "our", "the") for n in ("job", "plan", "idea", "goal", "task here",
                                                                  "objective", "aim", "task", "assignment")),
    # formal request frames ("I would ask that you ...", "it is requested that the robot ...",
    # "the task consists of ...", "please proceed to ...")
    *(f"i {m}{v} that you" for m in ("", "would ", "will ") for v in ("ask", "request", "suggest", "propose")),
    *(f"it is {v} that {w}" for v in ("requested", "required", "asked", "desired") for w in ("the robot", "you")),
    *(f"{d} {n} {v} of" for d in ("the", "your", "this") for n in ("task", "objective", "assignment")
      for v in ("consists", "consist")),
    *(f"{d} {n} {v} in" for d in ("the", "your", "this") for n in ("task", "objective", "assignment")
      for v in ("consists", "consist")),
    "proceed to", "kindly proceed to", "you are to", "you are asked to", "you are requested to",
    "the robot is to", "the robot is asked to", "the robot is requested to", "the robot should",
    "aforementioned", "abovementioned", "above mentioned",
    "next up", "up next", "here we go", "and now", "okay so", "so now",
    # the request said as an offer or a read-back ("you want me to take the green folder?", "shall I ...")
    *(f"{q}you {v} me to" for q in ("", "do ", "would ", "did ") for v in ("want", "need", "would like", "'d like")),
    "shall i", "should i", "want me to", "need me to",
    # someone asked ("can somebody pass me ...", "could someone hand me ...")
    *(f"{q} {w}" for q in ("can", "could", "would", "will") for w in ("somebody", "someone", "anyone", "anybody")),
    # hedges of an uncertain speaker ("hmm, not sure, the jar near the oven perhaps")
    "you know", "y know", "you know what", "i am not sure", "not sure", "i do not know", "i dunno", "dunno", "no idea", "i am not certain",
    "not certain", "i am guessing", "if i remember right", "i believe so",
    # self-corrections said as apologies or pauses ("the cup, I beg your pardon, the saucer", "no hang on")
    "i beg your pardon", "beg your pardon", "pardon me", "pardon", "excuse me", "hang on", "no hang on",
    "hang on a second", "hold on a second", "strike that", "disregard that", "belay that", "cancel that",
    "on second thought", "on second thoughts", "let me rephrase", "silly me", "whoops", "no sorry", "make it",
    "i mean", "i meant", "mean", "meant", "i am talking about", "i was talking about", "i am referring to",
    "i was referring to", "referring to", "talking about", "i was thinking of", "i think it is", "it should be",
    "it was", "it must be", "that would be", "that will be", "i would say", "i 'd say", "the correct one is",
    "the right one is", "the one i mean is", "the one i want is",
    "wait", "no wait", "sorry", "oops", "oh", "ah", "hold on", "scratch that", "my bad", "correction", "or rather",
    "i mean it", "nope", "no no", "i said",
    # a condition of politeness: "if it's no trouble, I'd like the ...", "if it isn't too much trouble"
    "if it 's no trouble", "if it is no trouble", "if it s no trouble", "if its no trouble", "if it isn't too much trouble",
    "if it is not too much trouble", "if it 's not too much trouble", "if it 's not too much bother",
    "if it 's no bother", "if it is no bother", "if you get a chance", "when you get a chance",
    # a vocative said to the robot ("the tallest of the jugs, dear"): no object
    "dear", "my dear", "darling", "sweetie", "sweetheart", "buddy", "mate", "pal",
    "umm", "ummm", "uhh", "uhm", "ehm", "er", "hm", "mmm", "you are requested to", "you are asked to", "you are kindly asked to", "you are required to",
    "you are instructed to", "you are to", "the robot is to", "the robot is requested to", "the robot should",
    "the robot must", "the robot will", "the robot shall", "it is required that you", "it would be great if you could",
    "it would be nice if you could", "please proceed to", "proceed to", "please ensure that you", "ensure that you",
    "i request that you", "i would ask you to", "may i ask you to", "i ask you to", "be sure to", "remember to",
    "don't forget to", "do not forget to", "kindly proceed to", "your task is to", "the task is to", "task:",
    "it is requested that", "it is required that", "it is necessary that", "i request that", "see to it that",
    "please see to it that", "make sure that", "ensure that", "please ensure that", "i would like it if",
    # request frames and hedges of everyday speech: "would it be possible for you to ...", "I'd love it if
    # you could ...", "... that would be brilliant", "let me think", "probably", Indian English "do the needful"
    "would it be possible for you to", "would it be possible to", "is it possible for you to", "is it possible to",
    "would it be possible for you to please", "i 'd love it if you could", "i d love it if you could",
    "i would love it if you would", "i 'd love it if you would", "i d love it if you would",
    *(f"{lead} {adj}" for lead in ("that would be", "that 'd be", "that d be", "that be")  # "that'd" -> "that be"
      for adj in ("brilliant", "great", "lovely", "perfect", "wonderful", "fantastic", "awesome", "amazing")),
    "let me think", "let me see", "probably", "i suppose", "i reckon", "i believe",
    "do the needful and", "do the needful",
    # favours and conditions asked with the request: "do me a favour and grab ...", "if you don't mind,
    # put ...", "... when you have a moment", "no rush"
    *(f"do {m} a {q}{f}{a}" for m in ("me", "us") for q in ("", "quick ", "small ", "big ", "little ", "huge ")
      for f in ("favour", "favor") for a in (" and", "")),
    *(f"if {s} {v} not {a} {t}" for s in ("it", "that") for v in ("is", "'s") for a in ("any", "too much", "a")
      for t in ("trouble", "bother", "problem")),
    *(f"{w} you {v}" for w in ("when", "whenever", "if") for v in ("are free", "have time", "have a moment",
                                                                   "have a minute", "get the chance")),
    *(f"i {b} if you {m}" for b in ("was wondering", "am wondering", "wonder", "were wondering")
      for m in ("could", "can", "would", "might")),
    "would you mind terribly", "do you mind terribly",
    *(f"if you {m} mind" for m in ("do not", "dont", "would not", "wouldnt")),
    *(f"if {s} {v} {a}" for s in ("that", "it") for v in ("is", "'s") for a in ("ok", "okay", "alright", "all right",
                                                                            "fine")),
    *(f"{w} you {h} a {m}" for w in ("when", "whenever") for h in ("have", "get") for m in (
        "moment", "minute", "second", "sec")),
    "no rush", "no hurry", "whenever you can", "at your convenience", "whenever you are ready",
    # Hindi-English "wala" ("the smallest wala cup", "the red wala"): "the one", said around the phrase
    "wala", "waala", "vala", "wali", "wale",
    # ability questions, formal requests and wishes that ask for the action after them: "would you be
    # able to pass ...", "could you be so good as to fetch ...", "it would be nice if the jar ended up ...",
    # "what I need is the colander", non-native "I want that you place ..."
    "would you be able to", "could you be able to", "will you be able to", "are you able to", "be able to",
    "would you be so good as to", "be so good as to", "would you be good enough to", "be good enough to",
    # endearments that frame a request: "be a dear and pass me ...", "would you be a love and ..."
    *(f"{lead}be {det} {word} and" for lead in ("", "would you ", "could you ", "will you ")
      for det, word in (("a", "dear"), ("a", "love"), ("a", "darling"), ("a", "sweetheart"), ("a", "doll"),
                        ("a", "pal"), ("a", "star"), ("an", "angel"), ("a", "sweetie"), ("a", "gem"),
                        ("a", "treasure"), ("a", "honey"), ("a", "babe"), ("a", "champ"), ("a", "good sport"))),
    *(f"it would {adj} if" for adj in ("be great", "be nice", "be lovely", "be helpful", "be wonderful",
                                       "be good", "be ideal", "help")),
    "what i want is", "what i need is", "what i would like is", "what i 'd like is", "what i d like is",
    "i want that you", "i would like that you", "i wish that you",
    "instead",  # "...; instead, fetch the teapot" ("instead of" is an exclusion, a longer phrase)
    "possibly", "by any chance", "any chance you could", "any chance you can", "any chance", "so does", "so do", "the same goes for", "same goes for", "same for", "same with",
    *SAME_WITH_PHRASES,
)
#: Interjections, exclamations and addresses to an audience of chatty, excited or streamed
#: speech ("omg grab the crown", "... the wooden one lol", "... from the right chat", "bro take
#: the orb"). They carry nothing, but several are words elsewhere ("the chat log", "no way to
#: reach it"), so the parser reads them as fillers only at a clause edge: a run of them at the
#: start or the end of the instruction, or between punctuation (``parser._edges``).
EDGE_INTERJECTIONS = (
    "omg", "omfg", "oh my god", "oh my gosh", "oh my goodness", "oh boy", "oh man", "my god", "my gosh",
    "lol", "lmao", "lmfao", "rofl", "haha", "hahaha", "hehe", "lolol", "xd", "ngl", "tbh", "fr", "ikr",
    "bro", "bruh", "brah", "dude", "fam", "guys", "folks", "chat", "everyone", "everybody", "y all", "yall",
    "gg", "ggs", "ez", "pog", "poggers", "hype", "lets go", "let us go", "letsgo", "here we go", "no way",
    "no cap", "for real", "wow", "whoa", "woah", "woo", "woohoo", "wooo", "yay", "yess", "yesss", "boom",
    "bam", "yikes", "oof", "dang", "gosh", "geez", "jeez", "whew", "phew", "aha", "ooh", "ooo", "aww",
    "great", "perfect", "cool", "awesome", "excellent", "lovely", "brilliant", "splendid", "super",
    "good", "very good", "good good", "nice one", "right then", "alright then", "okay then", "ok then",
    "all right then", "got it", "understood", "ready", "and go", "go go", "go go go", "come on",
    # vocatives to an audience or a listener ("alright team, ...", "..., kids", "..., sir")
    "team", "kids", "class", "boys", "girls", "ladies", "gentlemen", "ladies and gentlemen", "boys and girls",
    "you guys", "friends", "my friend", "sir", "ma am", "maam", "madam", "boss", "chief", "captain", "coach",
    "partner", "champ", "kiddo", "ta", "ta very much", "ta love", "chef", "shoppers", "buddy boy", "pweese",
    "pwease", "pleeease", "pleaseee", "love", "my love", "hun", "luv", "good boy", "good girl", "good dog",
    "good kitty", "oi",
    # a stage or film crew called by department ("Crew, the crown ...", "Thanks crew.", "Stand by props.")
    "crew", "props", "cast", "stagehands", "stage crew", "lights", "sound", "wardrobe",
)
#: Radio procedure words ("..., over", "..., how copy", "..., over and out", "Arm one, break,
#: ..."): formatting of the message, read as fillers only after punctuation at the end of the
#: instruction or between punctuation ("hand it over" keeps its particle).
PROCEDURE_WORDS = (
    "over", "out", "over and out", "copy", "how copy", "how do you copy", "do you copy", "copy that",
    "copy over", "roger", "roger that", "roger over", "wilco", "break", "acknowledge", "please acknowledge",
    "confirm", "please confirm", "acknowledge over", "confirm over", "standing by", "stand by",
    "affirmative", "end of message", "message ends", "how copy over",
)
#: Formulas that fill a whole sentence or clause of their own and ask for nothing: service-desk
#: scripts, a coach's or a film set's calls, a smart speaker's small talk ("Thank you for calling.",
#: "Quiet on set!", "Good hustle!", "Just to confirm, ..."). Read as fillers only as a whole clause
#: between punctuation (``parser._edges``: "cut the bread" keeps its verb, "Cut!" is a call).
CLAUSE_FORMULAS = (
    "thank you for calling", "thanks for calling", "thank you for waiting", "thanks for waiting",
    "is there anything else", "anything else", "will that be all", "i would be happy to help",
    "happy to help", "i can help with that", "just to confirm", "to confirm", "let me confirm", "one moment",
    "one moment please", "no problem", "of course", "certainly", "sure thing", "absolutely", "you got it",
    "my pleasure", "sounds good", "all set", "no worries", "good question", "listen up", "everybody listen up",
    "everyone listen up", "listen", "attention", "attention please", "heads up", "look", "look here", "quiet",
    "quiet on set", "quiet please", "action", "and action", "cut", "rolling", "camera rolling", "speed",
    "places", "places everyone", "good hustle", "nice hustle", "nice work", "great job", "good job", "well done",
    "nice job", "keep it up", "good work", "great work", "nice try", "good try", "let us do this", "huddle up",
    "bring it in", "time out", "whistle", "on my whistle", "ready set go", "on three", "easy does it",
    "easy now", "steady", "steady now", "careful", "careful now", "be careful", "watch out", "mind out",
    "thanks a bunch", "thanks a lot", "thanks so much", "thank you so much", "much appreciated", "appreciate it",
    "first things first", "okey dokey", "okie dokie", "uh huh", "hey there", "hey you", "yes chef", "oui chef",
    "heard", "heard chef", "behind", "behind you", "coming through", "attention shoppers", "attention everyone",
    "quick quick", "i am begging you", "i beg you", "pretty please", "bless you", "good morning", "morning",
    "good afternoon", "good evening", "hiya", "howdy", "g day", "hey hey", "let me check that for you",
    "let me check", "let me look", "let me see what i can do", "one second", "just a second", "just a moment",
)
#: Wake words and names of voice assistants said first ("Alexa, ...", "hey Google, ...", "OK
#: computer, ..."): the addressee, like "hey robot".
WAKE_WORDS = ("alexa", "siri", "google", "cortana", "bixby", "jarvis", "computer", "assistant", "echo")
#: Station words of a radio call sign at the start of a message: "Arm one, ...", "Robot two,
#: ...", "Base to arm two, ...", "Rover, this is control, ...": the addressee (and sender),
#: consumed like "hey robot". A station is said bare or with a number / phonetic code.
CALL_SIGN_STATIONS = ("arm", "robot", "base", "unit", "station", "control", "command", "tower", "bot", "rover",
                      "operator", "dispatch", "crew", "cell", "bay", "team", "ground", "mobile", "manipulator",
                      "gripper", "lab", "ops")
CALL_SIGN_CODES = ("alpha", "bravo", "charlie", "delta", "echo", "foxtrot", "golf", "hotel", "india", "juliet",
                   "kilo", "lima", "mike", "november", "oscar", "papa", "quebec", "romeo", "sierra", "tango",
                   "uniform", "victor", "whiskey", "xray", "x ray", "yankee", "zulu", "actual", "leader", "niner")
#: People an object is handed to or meant for ("give him the spoon", "pass me the bottle for
#: the baby", "hand it to the patient"): a recipient or beneficiary is no object of the action.
PERSON_NOUNS = ("baby", "babies", "kid", "kids", "child", "children", "toddler", "son", "daughter", "boy", "girl",
                "mom", "mum", "mommy", "mummy", "mother", "dad", "daddy", "father", "grandma", "grandpa", "granny",
                "nana", "grandmother", "grandfather", "brother", "sister", "guest", "guests", "customer",
                "customers", "patient", "patients", "doctor", "surgeon", "nurse", "visitor", "visitors", "chef",
                "teacher", "student", "students", "client", "clients", "friend", "friends", "wife", "husband",
                "neighbour", "neighbor", "colleague", "coworker", "lady", "gentleman", "people", "everyone",
                "everybody", "team", "player", "players", "coach", "caller", "shopper", "diner", "diners", "owner")
#: Object pronouns of a third person as recipients ("give him the spoon", "for her", "to them").
PERSON_PRONOUNS = ("him", "her", "them", "us")
#: Colour words that are also names of things ("hand me the rose", "the peach"): said with no noun
#: after them they are the thing ("the red" stays a colour with its noun left out).
COLOUR_NOUNS = frozenset(("rose", "peach", "plum", "cherry", "olive", "lavender", "coral", "salmon", "chocolate",
                          "cream", "mint", "sand", "ivory", "honey", "wine", "coffee", "caramel", "mustard", "pearl",
                          "jade", "amber", "ruby", "emerald", "sapphire", "rust", "charcoal", "slate", "copper",
                          "bronze", "brass", "wheat", "cinnamon", "ginger", "pumpkin", "tomato", "banana", "lilac",
                          "violet", "tangerine", "apricot", "burgundy", "denim", "khaki", "walnut", "mahogany"))
#: Sequence markers: a new primitive starts after them.
SEQ_PHRASES = ("then", "and then", "and after that", "after that", "afterwards", "afterward", "next", "finally",
               "lastly", "subsequently", "once done", "when done", "once you are done", "when you are done",
               "after you are done", "after you 're done", "once that is done", "once finished", "when finished",
               "followed by", "and finally", "and lastly", "then also", "and next", "after which", "and afterwards",
               "after doing that", "after this", "and after this", "first", "firstly", "first of all",
               "to start", "to begin", "to begin with", "secondly", "thirdly", "last", "last of all",
               "at the end", "in the end", "and also", "as well as", "plus", "meanwhile", "and second",
               "and third")
DETERMINERS = ("the", "a", "an", "some", "any", "each", "every", "all", "both", "my", "your", "his", "her",
               "their", "our", "its", "that", "this", "these", "those", "another", "other", "said", "same", "whichever",
               "different")
#: Phrases naming the object in the gripper ({"ref": "held"}).
HELD_PHRASES = tuple(f"{d} {a} {n}" for d in ("the", "that") for a in ("grasped", "held", "picked", "gripped",
                                                                      "lifted", "carried")
                     for n in ("object", "item", "thing", "one")) + tuple(
    f"{w} you {v}" for w in ("the one", "the object", "the item", "the thing", "what", "whatever", "that one",
                             "this one")
    for v in ("are holding", "have", "are carrying", "have in your hand", "have in the gripper",
              "are holding now", "just picked up", "just picked", "picked up", "grabbed", "picked", "have got",
              "got", "are gripping")) + tuple(
    f"{w} your {v}" for w in ("the one", "the object", "the thing", "what", "whatever")
    for v in ("holding", "carrying", "gripping")) + tuple(
    f"{w} {p} {g}" for w in ("the one", "the object", "the item", "the thing", "whatever is", "what is")
    for p in ("in your", "in the") for g in ("gripper", "hand", "hands", "grip", "grasp"))
HELD_PHRASES = HELD_PHRASES + tuple(
    f"{d} {n} {a}{v}" for d in ("the", "that") for n in ("object", "item", "thing", "one")
    for a in ("", "currently ", "now ", "being ", "that is ", "which is ", "that is currently ", "which is currently ",
              "that is being ", "you have ", "i gave you ")
    for v in ("held", "grasped", "gripped", "carried", "in hand", "in your hand", "in the gripper", "in your gripper"))
HELD_PHRASES = HELD_PHRASES + tuple(  # "the thing you have in your hand"
    f"{w} you {v} in your {g}" for w in ("the one", "the object", "the item", "the thing", "what", "whatever",
                                         "that one", "this one")
    for v in ("have", "have got", "got", "are holding", "hold", "are carrying") for g in ("hand", "hands", "gripper"))
PRONOUNS = ("it", "them", "this", "that", "these", "those", "this one", "that one", "these ones", "those ones",
            "same one", "the same", "the same one", "the same thing", "the same object", "itself", "they", "him") \
    + HELD_PHRASES + tuple(f"{q} of {p}" for q in ("both", "all", "each") for p in ("them", "these", "those"))
#: Modifiers the program cannot carry: tagged as one unit and reported as unparsed.
UNREPRESENTABLE: tuple[str, ...] = ("upside down", "right side up", "the right way up", "standing up", "lying down",
                   "on its side", "halfway", "half way", "partly", "partially", "almost", "nearly", "sideways",
                   "diagonally", "tilted", "rotated",
                   # a degree before a reported state ("which is little bit bruised"): never a size
                   "little bit", "tiny bit",
                   "vertically", "horizontally", "at an angle",
                   # spatial words no relation of the schema carries: reported with their landmark
                   # ("the mug opposite the plate"), never glued to the noun ("mug opposite")
                   "opposite", "opposite to", "opposite of", "across from", "across", "diagonal to",
                   "diagonal from", "diagonal", "past", "beyond")
#: Destinations no program can carry (a remembered pose, a purpose): a place naming only
#: one of these keeps its pick and reports the words ("put the cup back where it was").
UNREPRESENTABLE_PLACES = tuple(f"{b}{w}" for b in ("", "back ") for w in (
    "where it was", "where it was before", "where it came from", "where you found it", "where you got it",
    "where it belongs", "where it goes", "where it should be", "where they were", "where they belong",
    "in its place", "in its original place", "in its original position", "in its usual place", "in place",
    "to its place", "to its original place", "to its original position", "to its usual place", "to its spot",
    "to where it was", "to where it belongs", "to where you found it", "to where it came from",
    "somewhere else", "out of the way", "away"))
UNREPRESENTABLE = UNREPRESENTABLE + tuple(p for p in UNREPRESENTABLE_PLACES if p not in ("away", "back away"))
#: Object parts a scene may declare ("the top drawer", "the back compartment").
PART_NOUNS = ("drawer", "compartment", "burner", "shelf", "door", "lid", "handle", "knob", "rack", "cabinet door",
              "section", "slot", "tier", "level", "bin", "cubby", "pocket", "pouch")
#: Names whose first word is also an attribute word (a colour, a material, a state): one noun, not
#: an attribute + noun ("hot sauce" is no hot sauce).
NAME_COMPOUNDS = ("paper towel", "paper towels", "toilet paper", "tissue paper", "plastic wrap", "aluminum foil",
                  "aluminium foil", "tin foil", "cream cheese", "orange juice", "green tea", "black pepper", "brown sugar", "red bull",
                  "ice cream", "sour cream", "whipped cream", "cream soda", "hand cream", "shaving cream",
                  "red wine", "white wine", "brown rice", "white rice", "black tea", "blue cheese",
                  "white chocolate", "green beans", "black beans", "white board", "black board",
                  "hot sauce", "hot dog", "hot chocolate", "hot water bottle", "hot pad", "sweet potato",
                  "sweet corn", "soft drink", "hard drive", "hard hat", "dry erase marker", "wet wipe", "wet wipes",
                  "cold pack",
                  # office and craft supplies whose first word is a material or a state word
                  "paper clip", "sticky note", "sticky tape", "rubber band",
                  "rubber stamp", "cotton ball", "cotton swab", "cotton bud", "steel wool", "glass cleaner",
                  "wood glue", "hot glue gun", "clear tape", "masking tape", "tin opener", "paper towel roll",
                  "whole milk", "top hat", "foam roller", "foam finger", "whole wheat bread")
PARTICLES = ("up", "down", "out", "over", "back", "away", "aside", "along", "in there", "there")
REL_MARKERS = ("that is", "which is", "that are", "which are", "which", "located", "sitting", "lying",
               "placed", "positioned", "standing", "resting", "situated", "kept", "found", "is", "are", "being",
               "currently", "directly", "immediately", "somewhere", "is located", "that sits", "that lies",
               "that is sitting", "which is sitting", "that is lying", "sits", "lies", "stands", "rests",
               "exactly", "slightly", "a bit", "a little", "that 's", "stored", "sitting there", "lying there",
               "which is located", "that is located", "that is placed", "which is placed", "seen", "visible",
               "laying", "sat", "left over", "that you see", "you can see", "i can see", "that i see")
QUANTITY_NOUNS = ("bunch", "piece", "slice", "pair", "handful", "cluster", "couple", "set", "stack", "pile",
                  "bag", "pack", "packet", "box", "carton", "bottle", "can", "jar", "cup", "bowl", "plate", "kind",
                  # holders named by what they hold ("the spool of thread" is the thread spool)
                  "spool", "reel", "roll", "tube", "vial", "bar", "sack",
                  "type", "sort", "one", "ones", "each", "any", "some", "all", "both", "either", "lot", "few",
                  "group", "row", "half", "rest")
#: Quantity nouns that are containers of their complement only loosely ("a box of cereal"
#: is a box); the complement wins only for these.
TRUE_QUANTITY = ("bunch", "piece", "slice", "pair", "handful", "cluster", "couple", "kind", "type", "sort",
                 "one", "ones", "each", "any", "some", "all", "both", "either", "lot", "few", "group", "half",
                 "rest")
#: Generic nouns that stand for "some object".
GENERIC_NOUNS = {"thing": "object", "things": "object", "object": "object", "objects": "object", "item": "object",
                 "items": "object", "stuff": "object", "something": "object", "anything": "object",
                 "everything": "object", "whatever": "object", "thingy": "object", "thingie": "object",
                 "thingamajig": "object", "thingamabob": "object", "whatsit": "object", "doodad": "object",
                 "doohickey": "object", "whatchamacallit": "object", "gizmo": "object"}
#: Generic nouns that are plural ("everything on the tray", "the things in the box").
GENERIC_PLURALS = ("things", "objects", "items", "everything")
#: Adjectives other than colour / size / material, by attribute key.
OTHER_ADJECTIVES = {
    "state": ("ripe", "unripe", "fresh", "rotten", "clean", "dirty", "empty", "full", "open", "opened", "closed",
              "whole", "sliced", "peeled", "washed", "wet", "dry", "hot", "cold", "warm", "new", "old", "used",
              "broken", "filled", "upright", "upside-down", "frozen", "raw", "cooked", "sweet", "sour", "spicy",
              "soggy", "stale", "sticky", "dusty", "greasy", "moldy", "mouldy", "burnt", "burned", "crumpled",
              "crushed", "dented", "cracked", "chipped", "scratched", "stained", "damp", "soaked", "rusty", "melted",
              "spilled", "unopened", "sealed", "wrapped", "unwrapped", "folded", "bent", "twisted", "favorite",
              "favourite", "spare", "extra", "leftover", "messy", "tidy", "fancy", "cheap", "expensive", "heavy",
              "soft", "hard", "smooth", "rough", "fuzzy", "fluffy", "squishy", "half-full", "half-empty", "fake",
              "real", "plastic-wrapped", "lidded", "capped", "uncapped", "labelled", "labeled", "unlabelled",
              "unlabeled", "decorated", "painted", "sliced-up", "ugly", "pretty", "nice", "lucky", "funny",
              "topmost", "uppermost", "bottommost", "lowermost",
              # evaluative and condition words ("the icky sponge", "the smelly sock"): no attribute key
              "yucky", "icky", "gross", "stinky", "smelly", "mushy", "bruised", "wilted", "grimy", "filthy",
              "spotless", "brand new", "worn out", "beat up", "banged up", "half eaten", "half full",
              "half empty", "weird", "strange", "odd",
              # conditions of tools, lab ware, library and shop stock ("the sharp knife", "the sterile pipette",
              # "the expired voucher", "the muddy boot")
              "sharp", "blunt", "sterile", "unsterile", "grubby", "muddy", "overdue", "expired", "unused", "loose",
              "fragile", "delicate", "precious", "faulty", "defective", "damaged", "scuffed", "tarnished"),
    "shape": ("round", "square", "rectangular", "cylindrical", "long", "flat", "oval", "circular", "curved",
              "triangular", "spherical", "thin", "thick", "narrow", "wide", "skinny", "fat", "cubic"),
    "pattern": ("striped", "dotted", "spotted", "checkered", "plain", "patterned", "shiny", "matte", "transparent",
                "clear", "opaque", "polka dot", "polka dotted", "polka dots", "swirl", "swirly", "swirled",
                "swirling", "zigzag", "zig zag", "plaid", "tartan", "checked", "chequered", "floral", "flowery",
                "paisley", "marbled", "marble patterned", "speckled", "spotty", "stripy", "stripey", "dotty",
                "glittery", "sparkly", "glossy", "textured", "ribbed", "wavy", "squiggly", "star patterned",
                "camouflage", "tie dye", "tie dyed", "two tone"),
}
#: Shade words dropped before a colour ("dark blue" -> blue).
SHADES = ("light", "dark", "bright", "pale", "deep", "pastel", "vivid", "neon", "bold", "lighter", "darker",
          "brighter", "dull")
#: Nouns naming the work surface itself: "the left side of the table" is the table's left
#: region, i.e. an anchor-free constraint, not a relation to a table object.
SURFACE_NOUNS = ("table", "tabletop", "table top", "counter", "countertop", "desk", "workspace", "work surface",
                 "surface", "scene", "picture", "image", "screen", "frame", "view", "area", "workbench", "bench",
                 "space", "row", "line", "group", "bunch", "lot", "set", "others", "ones", "rest", "pile", "column",
                 "grid")
#: The work surface whose regions can be named ("the table center", "the left side of the table").
TABLE_NOUNS = ("table", "tabletop", "table top", "counter", "countertop", "desk", "workspace", "work surface",
               "surface", "workbench", "bench", "benchtop", "worktop", "work top", "worktable")
#: Words that name a group of objects, not an object ("the last cup in the row"): never an anchor.
GROUP_NOUNS = ("row", "line", "group", "bunch", "lot", "set", "others", "ones", "rest", "pile", "picture", "image",
               "screen", "frame", "view", "scene", "area", "space", "lineup", "stack", "cluster", "bunch", "column",
               "grid")
#: Multi-word exclusions, each read as one "except" ("any cup with the exception of the
#: green one", "the tomato sauce rather than the ketchup").
NEGATION_PHRASES = ("with the exception of", "except for", "apart from", "aside from", "rather than",
                    "instead of", "save for", "but not", "not including", "leaving out", "excluding",
                    "except", "other than", "but never")
#: Actions the robot does not perform (a clause they open is no pick / place: "drawer.
#: open", "turn on the stove", "knock over the cup", "wipe table").
UNSUPPORTED_VERBS = ("open", "close", "shut", "turn", "switch", "flip", "rotate", "spin", "twist", "wipe", "clean",
                     "wash", "rinse", "push", "pour", "knock", "press", "poke", "shake", "stir", "cut", "slice",
                     "chop", "peel", "fold", "unfold", "unplug", "boil", "kick", "squeeze", "unlock", "unscrew",
                     "sweep", "mop", "scrub", "smash", "crush", "flatten", "ignite", "heat", "warm", "cook",
                     "microwave", "fry", "bake", "fill", "refill", "tighten", "loosen")
#: A benchmark's scene / episode label opening an instruction ("LAB_SCENE2:", "Episode 4 --",
#: "[calvin]", "Trial #3:"): formatting, like a manual's step label. Matched on lower-cased text.
SCENE_LABEL_RE = re.compile(r"^\s*(?:\[[^\]\n]{1,40}\]\s*[:\-]*"
                            r"|[a-z]+(?:_[a-z0-9]+)+\s*(?::|--+|-)"
                            r"|(?:episode|trial|scene|demo|run|sample|task)\s*#?\s*\d+\s*(?:--+|:|-|\.|\)))")
#: Chat abbreviations read as the word they stand for.
ABBREVIATIONS = {"frm": "from", "w": "with", "n": "and", "thru": "through", "abt": "about", "nxt": "next",
                 "bttm": "bottom", "lft": "left", "rght": "right", "rite": "right", "plz": "please",
                 "btwn": "between", "btw": "between", "bw": "between", "blu": "blue", "grn": "green",
                 "blk": "black", "wht": "white", "ylw": "yellow", "yllw": "yellow", "frnt": "front",
                 "bck": "back", "nr": "near", "tbl": "table", "obj": "object", "pls": "please", "ctr": "center",
                 "cntr": "center", "sec": "second", "thrd": "third", "frst": "first", "da": "the",
                 "tha": "the", "dat": "that", "dis": "this", "anotha": "another"}
#: Words that end a noun phrase and are otherwise ignored.
STOP_WORDS = ("if", "when", "while", "because", "so", "but", "or", "nor", "neither", "yet", "without", "except",
              "for", "as", "like", "than", "not", "no", "never", "ever", "only", "very", "really", "quite",
              "rather", "somewhat", "pretty", "how", "why", "where", "whose", "whom", "about", "via",
              "per", "has", "have", "had", "was", "were", "be", "been", "am", "let", "make", "come",
              "he", "she")
#: Number words (skipped inside noun phrases).
#: Everyday object nouns the category lexicon does not list (the names of a kitchen, a bathroom, a
#: desk, a workshop, a lab, a toy box, a wardrobe, a bar, a photo studio, a bike shop): words the spelling
#: correction knows. A typo of one is corrected to it under the same rules as a lexicon word ("turntabel",
#: "plungr"), and the word itself is never "corrected" into a lexicon word ("cable" is no "table"). They
#: carry no category entry: the phrase's category is the word as said (open noun phrases).
SPELLING_NOUNS = (
    "adapter", "alarm", "ampoule", "apron", "ashtray", "backpack", "bagel", "balloon", "bandage", "batteries",
    "battery", "belt", "binder", "blanket", "bleach", "blender", "blueberry", "bolt", "boot", "bracket",
    "briefcase", "broom", "buckle", "burette", "burger", "button", "cabbage", "cable", "cake", "calculator",
    "calendar", "candle", "canteen", "capsule", "carabiner", "carafe", "cartridge", "casserole", "cauliflower",
    "cereal", "chain", "chalice", "chamois", "charger", "checkers", "chess", "chisel", "clamp", "cleaver",
    "clipboard", "clock", "cologne", "comb", "compass", "conditioner", "console", "controller", "corkscrew",
    "cracker", "croissant", "cupcake", "cushion", "decanter", "deodorant", "detergent", "diary", "dice",
    "diffuser", "dishwasher", "doily", "domino", "dominoes", "drainer", "drill", "drumstick", "duster", "dustpan",
    "duvet", "earbuds", "earphones", "envelope", "eraser", "faucet", "filter", "flashlight", "floss", "flour",
    "flute", "folder", "forceps", "freezer", "fridge", "frisbee", "funnel", "gamepad", "gauze", "glove", "gloves",
    "goblet", "goggles", "grater", "griddle", "guitar", "hacksaw", "hairbrush", "hairdryer", "hamper", "handbag",
    "handlebar", "harmonica", "headphone", "headphones", "helmet", "hinge", "hoe", "hole", "honey", "hose",
    "inhaler", "inkwell", "jam", "jelly", "jigger", "jigsaw", "journal", "joystick", "key", "keyboard", "keychain",
    "keyring", "kite", "ladder", "lamp", "lampshade", "lantern", "lanyard", "laptop", "lens", "lettuce", "level",
    "lipstick", "lock", "lotion", "mallet", "mango", "marbles", "mascara", "matchbox", "matches", "mattress",
    "mayonnaise", "measure", "microphone", "mirror", "mitt", "mitten", "mixer", "mop", "muddler", "muffin", "nail",
    "needle", "noodles", "notepad", "nut", "ointment", "packet", "padlock", "painting", "pantry", "paperclip",
    "parcel", "pasta", "pastry", "pedal", "peeler", "perfume", "petri", "piano", "pie", "pill", "pillow", "pills",
    "pin", "pineapple", "pipette", "pizza", "planner", "platter", "pliers", "plunger", "polish", "poster",
    "potholder", "pretzel", "protractor", "pump", "pumpkin", "punch", "puppet", "purse", "puzzle", "quill",
    "quilt", "rake", "rasp", "raspberry", "ratchet", "razor", "record", "reflector", "rivet", "ruler", "saddle",
    "sandal", "saw", "scalpel", "scarf", "screw", "sculpture", "seed", "seeds", "shampoo", "sharpener", "shoe",
    "shoes", "shovel", "sketchbook", "skewer", "slipper", "sock", "socket", "socks", "softbox", "spade", "speaker",
    "spectacles", "spoke", "spool", "sprocket", "squeegee", "stapler", "staples", "statue", "stethoscope",
    "stopper", "suitcase", "sunglasses", "syringe", "syrup", "tablecloth", "tablet", "taco", "tap", "teddy",
    "thermometer", "thermos", "thimble", "thread", "tire", "tissues", "toaster", "tongs", "toothbrush",
    "toothpaste", "torch", "tripod", "trowel", "turntable", "tweezers", "tyre", "ukulele", "umbrella", "urn",
    "violin", "vise", "wallet", "washcloth", "washer", "watering", "wax", "wrapper", "yarn", "yogurt", "yoyo",
    "zipper"
)
#: Typos of function words, too short for the edit rules ("teh" = the): read as the word meant.
FUNCTION_TYPOS = {"teh": "the", "hte": "the", "adn": "and", "taht": "that", "thsi": "this", "wiht": "with",
                  "jsut": "just", "yuo": "you", "fomr": "from", "inot": "into"}
NUMBERS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "single", "couple")

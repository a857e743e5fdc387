"""Object evidence E_obj(o, q): how well a detected object matches a noun phrase.

    E_obj(o, q) = log m_cat(q, o) + sum_{a in attrs(q) & attrs(o)} log m_a(q, o)
                  + beta_c log c_o + beta_v log max(nu_o, nu_min)

Category m_cat (the phrase is the noun phrase as said, the label free text from an
open-vocabulary detector), by level:

- ``exact`` 1.0: the same normalised phrase (case, whitespace, plural, hyphen, possessive)
  or lexicon synonyms ("bell pepper" ~ "capsicum"; "bell pepper" ~ "pepper" only because
  the lexicon lists it);
- ``general`` 1.0: the phrase names a less specific head of the label ("soup" for a label
  "alphabet soup", "box" for "cream cheese box");
- ``look-alike`` s: the lexicon lists the two as near categories (cup ~ mug 0.4), or, with
  the embedding matcher, a phrase whose words the lexicon lacks is similar to the label;
- ``weak-head`` ``EvidenceConfig``/matcher ``weak_head`` (0.5): the phrase is MORE specific
  than the label ("bbq sauce" for a label "sauce"): a candidate that must be unique; beside
  an exact match it is a rival only as far as its label is in doubt (the look-alike doubt
  rule below);
- class nouns: a lexicon entry with ``members`` ("fruit", "utensil", "drink", "toy") names
  an object whose label, or the label's head, is a member ("the fruit" for a "green apple",
  not for "apple juice") at ``weak-head`` with score 1.0: a full candidate, but beside a label
  that is the class noun itself a rival only by its doubt; a member said for a label that is
  the class noun ("apple" for a "fruit") is a ``weak-head`` candidate (must be unique);
- none 0: different modifiers on both sides ("bbq sauce" / "tomato sauce"), different
  heads ("pepper shaker" is not a pepper, "cream cheese box" is not cheese).

A lexicon ``subtypes`` name (mug: "coffee mug", "tea mug") is a category of its own below
its key: the key and its other names match it at ``general`` ("mug" for a "coffee mug"), it
matches them at ``weak-head`` with score 1.0 ("coffee mug" for a "mug": the label does not say
which kind, nor contradict it, so a full candidate that beside a "coffee mug" label is a rival
only by its doubt), a sibling subtype not at all ("coffee mug" / "tea mug"); it keeps the
key's look-alikes and confusions (cup ~ coffee mug).

Colour words inside a label ("yellow and white mug", "black bowl") are the label's colour
when the object has no colour attribute.

Attributes (colour, material, size) that the object states and that clearly contradict the
phrase remove the object (E_obj = -inf), unless the detector's attribute is uncertain:
``<key>_confidence`` < 0.5 on the object, object confidence < 0.5, or the two values are a
lexicon near pair (red ~ orange) or differ only in shade ("dark green" ~ "green"); then
they enter as a soft factor. A missing attribute is unknown: omitted, never penalised.

Look-alikes beside an exact match: their factor is the lexicon's rate for the pair
(``confusions`` section when listed, else the ``near`` similarity) times
``lookalike_weight`` (0.5); :func:`_lookalike_confidence` then replaces the
category-times-confidence factor by doubt(c) x share (share: for a pair the detector
confuses, ``confusions``, P(the phrase's category | the label is wrong); for another near
pair, the rate factor itself): a label as sure as the rest of the observation is no
rival, a doubtful one is, so a duplicate mislabelled as its look-alike keeps mass.

Parts: a phrase with ``part`` matches only objects whose ``part`` names the same position
(top/upper, bottom/lower, front, back/rear, left, right, middle/center) and, with
``part_of``, whose parent object fits the parent phrase. ``exclude`` entries are applied
by :func:`apply_excludes` / :func:`match_phrase` (an object that clearly fits one is
removed, an unknown fit is penalised by log(1 - fit)).

The matcher is behind the :class:`Matcher` protocol; :class:`LexiconMatcher` is the
default and ``refguard.embedding.EmbeddingMatcher`` (``embed`` extra) adds an embedding
fallback for words the lexicon lacks.
"""

from __future__ import annotations

import json
import math
import re
import weakref
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Callable, Protocol, Sequence

import numpy as np
import numpy.typing as npt

from .language.query import ObjectPhrase
from .scene import ObjectNode

NEG_INF = -np.inf

#: Head nouns that name no category ("the object", "that thing"): they match every label.
GENERIC_CATEGORIES = frozenset({"object", "thing", "item", "one"})

#: Category match levels (best first); ``None`` = no match.
EXACT, GENERAL, LOOKALIKE, WEAK_HEAD = "exact", "general", "look-alike", "weak-head"
LEVELS = (EXACT, GENERAL, LOOKALIKE, WEAK_HEAD)
#: Attribute keys whose clear contradiction removes an object.
HARD_ATTRIBUTES = ("color", "material", "size")
#: Shade words before a colour ("dark green"): the same hue, a soft difference.
SHADES = frozenset({"dark", "light", "pale", "bright", "deep", "pastel", "neon", "dull", "muted"})
#: Part position words and their normal form.
PART_WORDS = {"top": "top", "upper": "top", "uppermost": "top", "topmost": "top",
              "bottom": "bottom", "lower": "bottom", "lowest": "bottom", "bottommost": "bottom",
              "front": "front", "back": "back", "rear": "back", "left": "left", "right": "right",
              "middle": "middle", "center": "middle", "centre": "middle", "central": "middle"}


class Matcher(Protocol):
    """Scores a phrase's words against a detector's words, each in [0, 1]."""

    def category_score(self, phrase: str, label: str) -> float: ...

    def attribute_score(self, key: str, phrase_value: str, object_value: str) -> float: ...


@dataclass(frozen=True)
class CategoryMatch:
    """A category comparison: score in [0, 1] and its level (None = no match)."""

    score: float
    level: str | None


@dataclass(frozen=True)
class AttributeMatch:
    """An attribute comparison: ``score`` in [0, 1]; ``relation`` is ``same``, ``partial``
    (multi-colour overlap), ``near`` (listed neighbours, shades), ``contradict`` (clearly
    different, every word known) or ``other`` (unknown words: a soft mismatch)."""

    score: float
    relation: str


@dataclass(frozen=True)
class EvidenceConfig:
    """Tuning of E_obj.

    beta_conf: exponent on detector confidence (log weight). beta_vis: exponent on
    visibility. vis_min: visibility floor inside the log. attr_mismatch: factor of a
    different attribute value that does not remove the object (uncertain detector, unknown
    words). min_category: below this category score an object is not a candidate.
    min_category_beside_exact: kept for configuration files; look-alikes are no longer
    dropped beside an exact match (see ``lookalike_weight``). lookalike_weight: a
    look-alike's factor beside an exact match is rate(pair) x lookalike_weight (rate = the
    lexicon's ``confusions`` entry, else its ``near`` similarity: cup ~ mug 0.4 x 0.5 =
    0.2); with no exact match it scores its similarity (a stand-in to ask about).
    uncertain_below: an attribute
    whose ``<key>_confidence`` or whose object's confidence is below this is uncertain
    (soft). hard_attributes: False turns every attribute into a soft factor (old
    behaviour). exclude_unknown: fit of an exclude entry's attribute the object does not
    state. exclude_floor: smallest factor an exclude entry's penalty applies.
    """

    beta_conf: float = 1.0
    beta_vis: float = 0.5
    vis_min: float = 0.02
    attr_mismatch: float = 0.05
    min_category: float = 0.35
    min_category_beside_exact: float = 0.6
    lookalike_weight: float = 0.5
    uncertain_below: float = 0.5
    hard_attributes: bool = True
    exclude_unknown: float = 0.5
    exclude_floor: float = 0.05


# ----------------------------------------------------------------------------------------
# Normalisation
# ----------------------------------------------------------------------------------------

_IRREGULAR = {"knives": "knife", "shelves": "shelf", "loaves": "loaf", "leaves": "leaf", "halves": "half",
              "mice": "mouse", "geese": "goose", "teeth": "tooth", "feet": "foot", "dice": "die"}
_NOT_PLURAL = frozenset({"glass", "grass", "brass", "class", "bus", "lens", "gas", "dress", "hummus",
                         "asparagus", "cactus", "octopus", "citrus", "couscous", "scissors", "chopsticks",
                         "tongs", "pliers", "tweezers", "jeans", "pants", "species", "series", "molasses",
                         "swiss", "its", "this", "is", "has", "was", "us", "plus", "bbq"})


def _singular(word: str) -> str:
    w = word
    if w in _IRREGULAR:
        return _IRREGULAR[w]
    if w in _NOT_PLURAL or len(w) <= 3:
        return w
    for suf, rep in (("ies", "y"), ("oes", "o"), ("ches", "ch"), ("shes", "sh"), ("xes", "x"), ("sses", "ss"),
                     ("zes", "z")):
        if w.endswith(suf) and len(w) > len(suf) + 1:
            return w[: -len(suf)] + rep
    if w.endswith("s") and not w.endswith(("ss", "us", "is")):
        return w[:-1]
    return w


def normalise_words(text: str) -> str:
    """Lower case, possessives dropped ("stove's" -> "stove"), hyphens / underscores /
    punctuation as spaces, every word singular: "Yellow-White Mugs" -> "yellow white mug"."""
    t = (text or "").lower().replace("\u2019", "'")
    t = re.sub(r"'s\b|s'(?=\s|$)", lambda m: "" if m.group(0) == "'s" else "s", t)
    words = re.findall(r"[a-z0-9]+", t.replace("_", " "))
    return " ".join(_singular(w) for w in words)


@lru_cache(maxsize=1)
def _load_lexicon() -> dict:
    text = resources.files("refguard").joinpath("data/lexicon.json").read_text(encoding="utf-8")
    return json.loads(text)


def _is_number(v: str) -> float | None:
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


# ----------------------------------------------------------------------------------------
# The lexicon matcher
# ----------------------------------------------------------------------------------------

class LexiconMatcher:
    """Category and attribute matching through the shipped lexicon (levels in the module
    docstring). ``fallback``: optional ``(phrase, label) -> similarity`` used only when the
    heads differ and one of them is a word the lexicon lacks (the embedding matcher); its
    score is capped at ``fallback_cap`` (below the exact / synonym levels) and counts from
    ``fallback_min`` on.

    Colour: 1 for the same colour, and for a hue said without a shade against any shade of
    it ("blue" for "light blue"), the near-colour similarity for listed neighbours (a
    ``near`` relation, soft, from ``near_min`` = 0.25 on: red ~ orange 0.3; yellow ~ green
    0.1 is a contradiction), 0.7 for a shade said against the same hue in another or no
    shade ("dark green" for "green" or "light green"), a partial score for
    multi-colour values ("yellow and white" vs "yellow": 0.75), ``mismatch`` otherwise.
    """

    def __init__(self, lexicon: dict | None = None, *, mismatch: float = 0.05, weak_head: float = 0.5,
                 shade: float = 0.7, near_min: float = 0.25, fallback: Callable[[str, str], float] | None = None,
                 fallback_min: float = 0.75, fallback_cap: float = 0.9):
        lex = lexicon if lexicon is not None else _load_lexicon()
        self.mismatch = mismatch
        self.weak_head = weak_head
        self.shade = shade
        self.near_min = near_min
        self.fallback = fallback
        self.fallback_min = fallback_min
        self.fallback_cap = fallback_cap
        self._cat_cache: dict[tuple[str, str], CategoryMatch] = {}
        self._attr_cache: dict[tuple[str, str, str], AttributeMatch] = {}
        self._split_cache: dict[str, tuple[str, str | None]] = {}
        self._canonical_cache: dict[str, str] = {}
        self._rate_cache: dict[tuple[str, str], float] = {}
        self._canon: dict[str, str] = {}
        self._near: dict[tuple[str, str], float] = {}
        self._rate: dict[tuple[str, str], float] = {}
        cats = lex.get("categories") or {}
        for name in cats:
            c = normalise_words(name)
            self._canon.setdefault(c, c)
        #: subtype -> its category: a ``subtypes`` name is its own category for label matching
        #: ("coffee mug" is a mug, "tea mug" another mug, neither the other), see _category_match
        self._parent: dict[str, str] = {}
        for name, entry in cats.items():
            c = normalise_words(name)
            for sub in entry.get("subtypes", []) or []:
                sc = normalise_words(sub)
                if sc != c:
                    self._parent[sc] = c
                    self._canon.setdefault(sc, sc)
        for name, entry in cats.items():
            c = normalise_words(name)
            for syn in entry.get("synonyms", []) or []:
                self._canon.setdefault(normalise_words(syn), c)
        #: class noun -> the canonical categories it names (a category's ``members``, a member
        #: that is a class noun itself standing for its members: "food" names a fruit, so an
        #: apple), see :meth:`_in_class`
        direct = {normalise_words(name): [self._canonical_exact(m) for m in entry["members"]]
                  for name, entry in cats.items() if entry.get("members")}
        self._members: dict[str, frozenset[str]] = {}
        for cls in direct:
            seen, todo = {cls}, list(direct[cls])
            while todo:
                x = todo.pop()
                if x not in seen:
                    seen.add(x)
                    todo.extend(direct.get(x, ()))
            self._members[cls] = frozenset(seen - {cls})
        for name, entry in cats.items():
            c = normalise_words(name)
            for other, s in (entry.get("near") or {}).items():
                o = self._canonical_exact(other)
                key = (min(c, o), max(c, o))
                self._near[key] = max(self._near.get(key, 0.0), float(s))
        #: label -> {category it may really be: rate} (the ``confusions`` section; a list
        #: entry takes the pair's ``near`` similarity as its rate)
        self._confusable: dict[str, dict[str, float]] = {}
        for name, entry in (lex.get("confusions") or {}).items():
            if isinstance(entry, list):
                entry = {x: None for x in entry if isinstance(x, str)}
            if not isinstance(entry, dict):
                continue
            c = self._canonical_exact(name)
            for other, s in entry.items():
                o = self._canonical_exact(other)
                key = (min(c, o), max(c, o))
                r = float(s) if isinstance(s, (int, float)) and not isinstance(s, bool) else self._near.get(key, 0.0)
                if r <= 0.0:
                    continue
                self._rate[key] = max(self._rate.get(key, 0.0), r)
                self._confusable.setdefault(c, {})[o] = r
        #: every single word the category vocabulary uses (for "the lexicon lacks it")
        self._vocab = frozenset(w for k in self._canon for w in k.split())
        self._attr_near: dict[tuple[str, str, str], float] = {}
        self._attr_canon: dict[str, dict[str, str]] = {}
        for group, attr_key in (("colors", "color"), ("sizes", "size"), ("materials", "material")):
            table: dict[str, str] = {}
            for name, entry in (lex.get(group) or {}).items():
                n = name.lower()
                table.setdefault(n, n)
                entry = entry or {}
                for syn in entry.get("synonyms", []) or []:
                    table.setdefault(syn.lower(), n)
                    table.setdefault(syn.lower().replace("-", " "), n)
                for other, s in (entry.get("near") or {}).items():
                    k = (attr_key, min(n, other.lower()), max(n, other.lower()))
                    self._attr_near[k] = max(self._attr_near.get(k, 0.0), float(s))
            self._attr_canon[attr_key] = table
        self._colour_words = frozenset(self._attr_canon.get("color", {})) | SHADES

    # -- categories ------------------------------------------------------------------
    def _canonical_exact(self, category: str) -> str:
        c = normalise_words(category)
        return self._canon.get(c, c)

    def canonical(self, category: str) -> str:
        """Canonical category of a phrase: the lexicon entry its whole normalised text (colour
        words stripped as for a label) names, else the normalised text itself. No head
        fallback: "bell pepper" is "pepper" only because the lexicon lists it."""
        hit = self._canonical_cache.get(category)
        if hit is None:
            hit = self._canonical_cache[category] = self._canonical_exact(self.split_label(category)[0])
        return hit

    def _family(self, category: str) -> str:
        """The canonical category, a subtype's own category for look-alike rates ("coffee
        mug" confuses with a cup as a mug does)."""
        c = self.canonical(category)
        return self._parent.get(c, c)

    def knows(self, category: str) -> bool:
        """True when the lexicon lists the category (canonically or as a synonym)."""
        return self.canonical(category) in self._canon

    def split_label(self, label: str) -> tuple[str, str | None]:
        """(core, colour) of a label: leading colour words ("yellow and white mug" ->
        ("mug", "yellow and white")) are the label's colour. A label that the lexicon lists
        whole ("orange juice") or that would be left empty ("orange") keeps its words."""
        hit = self._split_cache.get(label)
        if hit is not None:
            return hit
        norm = normalise_words(label)
        out: tuple[str, str | None] = (norm, None)
        if norm not in self._canon:
            words = norm.split()
            k = 0
            while k < len(words) - 1 and (words[k] in self._colour_words or words[k] in ("and", "with")):
                k += 1
            while k > 0 and words[k - 1] in ("and", "with"):
                k -= 1
            if 0 < k < len(words) and any(w in self._attr_canon.get("color", {}) for w in words[:k]):
                out = (" ".join(words[k:]), " ".join(words[:k]))
        self._split_cache[label] = out
        return out

    def label_colour(self, label: str) -> str | None:
        return self.split_label(label)[1]

    def label_material(self, label: str) -> str | None:
        """The material a label states by its leading word(s) ("terracotta pot" -> ceramic,
        "plastic plant pot" -> plastic, "stainless steel bowl" -> metal), colour words
        aside; None when the label is that word alone or states none."""
        words = self.split_label(label)[0].split()
        table = self._attr_canon.get("material", {})
        for n in (2, 1):
            if len(words) > n and " ".join(words[:n]) in table:
                return table[" ".join(words[:n])]
        return None

    def category_score(self, phrase: str, label: str) -> float:
        return self.category_match(phrase, label).score

    def category_match(self, phrase: str, label: str) -> CategoryMatch:
        key = (phrase, label)
        hit = self._cat_cache.get(key)
        if hit is None:
            hit = self._cat_cache[key] = self._category_match(phrase, label)
        return hit

    def lookalike_rate(self, phrase: str, label: str) -> float:
        """How often the detector confuses the two categories: the lexicon's ``confusions``
        rate when listed, else the ``near`` similarity (0 when neither lists them)."""
        hit = self._rate_cache.get((phrase, label))
        if hit is None:
            a, b = self._family(phrase), self._family(label)
            key = (min(a, b), max(a, b))
            hit = self._rate[key] if key in self._rate else self._near.get(key, 0.0)
            self._rate_cache[(phrase, label)] = hit
        return hit

    def confusable(self, phrase: str, label: str) -> bool:
        """True when the lexicon's ``confusions`` say a detector may label a ``phrase``
        object as ``label``: a duplicate so mislabelled stays a rival of the phrase."""
        return self._family(phrase) in self._confusable.get(self._family(label), {})

    def lookalike_share(self, phrase: str, label: str) -> float:
        """P(the object is a ``phrase`` | the detector's label ``label`` is wrong): the
        pair's rate over the rates of every category ``label`` may really be (the
        ``confusions`` entry of the label; 0 when the pair is not listed)."""
        alts = self._confusable.get(self._family(label), {})
        r = alts.get(self._family(phrase), 0.0)
        return r / sum(alts.values()) if r > 0.0 else 0.0

    def _tail_start(self, words: list[str], other: str) -> int:
        """First k >= 1 whose tail ``words[k:]`` can canonicalise to ``other``: a tail
        longer than the longest lexicon entry and than ``other`` cannot, so a huge label
        costs linear work, not one join per tail (H1, issue 12: bounded cost)."""
        longest = self.__dict__.get("_longest_entry")
        if longest is None:
            longest = self.__dict__["_longest_entry"] = max((len(normalise_words(c).split()) for c in self._canon),
                                                            default=1)
        return max(1, len(words) - max(longest, len(other.split())))

    def _in_class(self, cls: str, canon: str, text: str) -> bool:
        """True when the canonical ``cls`` is a class noun (a lexicon entry with ``members``)
        naming ``text`` (canonical ``canon``): the text, its category (a subtype's), or its head
        (a tail of its words: "green apple", "granny smith apple") is a member. The head rule
        is the label head rule of :meth:`_category_match_one`: "apple juice" is no fruit."""
        members = self._members.get(cls)
        if not members:
            return False
        if canon in members or self._parent.get(canon, canon) in members:
            return True
        words = self.split_label(text)[0].split()
        return any(self._canonical_exact(" ".join(words[k:])) in members
                   for k in range(self._tail_start(words, ""), len(words)))

    @staticmethod
    def _of_forms(text: str) -> tuple[str, ...]:
        """The text, and for "X of Y" ("box of bandages", "spool of thread") also "Y X" (the
        compound a parser makes of it, whose head is X: "bandage box", "thread spool")."""
        words = normalise_words(text).split()
        if "of" in words[1:-1]:
            i = words.index("of", 1)
            return text, " ".join(words[i + 1:] + words[:i])
        return (text,)

    def _category_match(self, phrase: str, label: str) -> CategoryMatch:
        """The best level over the phrase's and the label's "X of Y" forms (:meth:`_of_forms`):
        "the box" and "the thread" both fit a "box of thread", "bandage box" fits a "box of
        bandages"."""
        best = self._category_match_one(phrase, label)
        rank = {EXACT: 4, GENERAL: 3, WEAK_HEAD: 2, LOOKALIKE: 1, None: 0}
        for p in self._of_forms(phrase):
            for lab in self._of_forms(label):
                if (p, lab) == (phrase, label) or best.level == EXACT:
                    continue
                cm = self._category_match_one(p, lab)
                if (cm.score, rank[cm.level]) > (best.score, rank[best.level]):
                    best = cm
        return best

    def _category_match_one(self, phrase: str, label: str) -> CategoryMatch:
        if normalise_words(phrase) in GENERIC_CATEGORIES:
            return CategoryMatch(1.0, EXACT)  # "the thing", "the object": any detected object
        a, b = self.canonical(phrase), self.canonical(label)
        if not a or not b:
            return CategoryMatch(0.0, None)
        if a == b:
            return CategoryMatch(1.0, EXACT)
        pa, pb = self._parent.get(a, a), self._parent.get(b, b)
        if pa == pb:  # a subtype and its category (or a sibling subtype)
            if a in self._parent and b in self._parent:
                return CategoryMatch(0.0, None)  # "coffee mug" / "tea mug": different kinds
            if a in self._parent:
                # the phrase is the more specific ("coffee mug" for a "mug"): the label does not
                # say which kind, nor contradict it, so a full candidate; beside a label naming
                # the kind, a rival only as far as its label is in doubt (the weak-head rule)
                return CategoryMatch(1.0, WEAK_HEAD)
            return CategoryMatch(1.0, GENERAL)  # "mug" for a "coffee mug"
        if self._in_class(a, b, label):
            # "the fruit" for an "apple" (a class noun): a full candidate, but beside a label
            # that is the class noun itself (or has it as its head: "fruit", "plastic container")
            # a rival only as far as its label is in doubt (the weak-head rule)
            return CategoryMatch(1.0, WEAK_HEAD)
        if self._in_class(b, a, phrase):
            return CategoryMatch(self.weak_head, WEAK_HEAD)  # "the apple" for a label "fruit"
        key = (min(a, b), max(a, b))
        if key in self._near:
            return CategoryMatch(self._near[key], LOOKALIKE)
        key = (min(pa, pb), max(pa, pb))
        if key in self._near:  # a subtype inherits its category's look-alikes: cup ~ coffee mug
            return CategoryMatch(self._near[key], LOOKALIKE)
        # head rules on the words as said / detected (a synonym's canonical name is not
        # the head: "cream cheese box" names a box, not cheese)
        pw, lw = self.split_label(phrase)[0].split(), self.split_label(label)[0].split()
        # a side whose words carry their own modifiers ("water bottle", a synonym of
        # bottle) is not a bare head: "wine bottle" vs "water bottle" differ on both sides
        bare_p = len(pw) == 1 or " ".join(pw) == a
        bare_l = len(lw) == 1 or " ".join(lw) == b
        # the phrase is a less specific head of the label: "soup" ~ "alphabet soup"
        for k in range(self._tail_start(lw, a), len(lw)):
            if self._canonical_exact(" ".join(lw[k:])) == a and (bare_p or pw == lw[k:]):
                return CategoryMatch(1.0, GENERAL)
        # the phrase is more specific than the label: "bbq sauce" ~ "sauce" (weak)
        for k in range(self._tail_start(pw, b), len(pw)):
            if self._canonical_exact(" ".join(pw[k:])) == b and (bare_l or lw == pw[k:]):
                return CategoryMatch(self.weak_head, WEAK_HEAD)
        hp, hl = self._canonical_exact(pw[-1]), self._canonical_exact(lw[-1])
        if hp == hl:
            return CategoryMatch(0.0, None)  # same head, different modifiers: not the same thing
        if (bare_p or bare_l) and (min(hp, hl), max(hp, hl)) in self._near:
            # a compound whose head is a look-alike of the other side: "cup" ~ "enamel mug" as
            # cup ~ mug (but "wine glass" / "coffee mug" have modifiers on both sides)
            return CategoryMatch(self._near[(min(hp, hl), max(hp, hl))], LOOKALIKE)
        if len(lw) > len(pw) and lw[:len(pw)] == pw:
            # the phrase names the label's modifiers only, its contents or brand ("the cough
            # syrup" for a "cough syrup box", "the sensodyne" for a "sensodyne toothpaste"; but
            # "pepper shaker" is no pepper): a stand-in, asked about before acting on it
            return CategoryMatch(self.weak_head, LOOKALIKE)
        if len(pw) == 1 and len(pw[0]) >= 4 and len(lw[-1]) >= len(pw[0]) + 3 and lw[-1].endswith(pw[0]):
            # a closed compound ending in the phrase's word ("the watch" for a "wristwatch",
            # "the brush" for "paintbrushes"; but "the apple" and a "pineapple"): a stand-in
            return CategoryMatch(self.weak_head, LOOKALIKE)
        if self.fallback is not None and (pw[-1] not in self._vocab or lw[-1] not in self._vocab):
            s = float(self.fallback(a, b))
            if s >= self.fallback_min:
                return CategoryMatch(min(s, self.fallback_cap), LOOKALIKE)
        return CategoryMatch(0.0, None)

    # -- attributes ------------------------------------------------------------------
    def canonical_attribute(self, key: str, value: str) -> str:
        """The lexicon's value for an attribute word ("tiny" -> "small", "crimson" -> "red")."""
        return self._canon_attr(key, value)

    def _canon_attr(self, key: str, value: str) -> str:
        table = self._attr_canon.get(key, {})
        v = value.strip().lower()
        return table.get(v, v)

    def _parts(self, key: str, value: str) -> tuple[frozenset[tuple[str, str]], bool]:
        """({(value, shade)}, all words known) of an attribute value; "yellow and white" ->
        {(yellow, ''), (white, '')}; "dark green" -> {(green, 'dark')}."""
        table = self._attr_canon.get(key, {})
        v = value.strip().lower()
        if v in table:
            return frozenset({(table[v], "")}), True
        v2 = v.replace("-", " ")
        if v2 in table:
            return frozenset({(table[v2], "")}), True
        out, known, shade = set(), True, ""
        for w in re.split(r"[\s,/&-]+|\band\b|\bwith\b", v):
            w = w.strip()
            if not w or w in ("and", "with"):
                continue
            if key == "color" and w in SHADES:
                shade = w
                continue
            if w not in table:
                known = False
            out.add((table.get(w, w), shade))
            shade = ""
        return frozenset(out), known

    def attribute_score(self, key: str, phrase_value: str, object_value: str) -> float:
        return self.attribute_match(key, phrase_value, object_value).score

    def attribute_match(self, key: str, phrase_value: str, object_value: str) -> AttributeMatch:
        k = (key, phrase_value, object_value)
        hit = self._attr_cache.get(k)
        if hit is None:
            hit = self._attr_cache[k] = self._attribute_match(key, phrase_value, object_value)
        return hit

    def _attribute_match(self, key: str, phrase_value: str, object_value: str) -> AttributeMatch:
        (q, qk), (o, ok) = self._parts(key, phrase_value), self._parts(key, object_value)
        if not q or not o:
            return AttributeMatch(1.0, "same")
        if q == o:
            return AttributeMatch(1.0, "same")
        qb, ob = {v for v, _ in q}, {v for v, _ in o}
        if qb == ob:
            if key == "color" and not any(sh for _, sh in q):
                # a hue said without a shade names every shade of it: "the blue mug" fits a
                # light-blue and a navy mug alike (a parser that drops the shade of "light
                # blue" must not make the navy one the better fit)
                return AttributeMatch(1.0, "same")
            return AttributeMatch(self.shade, "near")  # same hues, another shade
        inter = qb & ob
        if inter:
            # partial overlap of multi-colour values
            return AttributeMatch(0.5 + 0.5 * len(inter) / max(len(qb), len(ob)), "partial")
        best = 0.0
        for a in qb:
            for b in ob:
                best = max(best, self._attr_near.get((key, min(a, b), max(a, b)), 0.0))
        if best >= self.near_min:
            return AttributeMatch(max(best, self.mismatch), "near")
        if best > 0.0:
            return AttributeMatch(max(best, self.mismatch), "contradict" if qk and ok else "other")
        return AttributeMatch(self.mismatch, "contradict" if qk and ok else "other")


@lru_cache(maxsize=1)
def default_matcher() -> LexiconMatcher:
    return LexiconMatcher()


def category_match(matcher: Matcher, phrase: str, label: str) -> CategoryMatch:
    """The level-aware comparison of any matcher: its own ``category_match`` when it has
    one, else derived from the score (1 = exact, > 0 = look-alike)."""
    f = getattr(matcher, "category_match", None)
    if f is not None:
        return f(phrase, label)
    s = float(matcher.category_score(phrase, label))
    return CategoryMatch(s, EXACT if s >= 0.999 else (LOOKALIKE if s > 0 else None))


def category_level(phrase: str, label: str, matcher: Matcher | None = None) -> str | None:
    """``exact`` / ``general`` / ``look-alike`` / ``weak-head`` / None for a phrase and a label
    (for the table's look-alike flags: only ``look-alike`` is a stand-in)."""
    return category_match(matcher if matcher is not None else default_matcher(), phrase, label).level


def _attribute_match(m: Matcher, key: str, qv: str, ov: str, config: EvidenceConfig) -> AttributeMatch:
    f = getattr(m, "attribute_match", None)
    if f is not None:
        return f(key, qv, ov)
    s = float(m.attribute_score(key, qv, ov))
    if s >= 0.999:
        return AttributeMatch(1.0, "same")
    return AttributeMatch(s, "contradict" if s <= config.attr_mismatch + 1e-9 else "near")


def object_value(o: ObjectNode, key: str, m: Matcher) -> str | None:
    """The object's value of an attribute: its own, else (colour) the colour words of its
    label ("yellow and white mug"), (material) the material word its label starts with
    ("terracotta pot")."""
    v = o.attr(key)
    if v is None and key == "color":
        split = getattr(m, "split_label", None)
        if split is not None:
            v = split(o.category)[1]
    elif v is None and key == "material":
        mat = getattr(m, "label_material", None)
        if mat is not None:
            v = mat(o.category)
    return v


def attribute_uncertain(o: ObjectNode, key: str, config: EvidenceConfig = EvidenceConfig()) -> bool:
    """The detector's attribute is uncertain: the object's confidence, or its
    ``<key>_confidence`` attribute, is below ``uncertain_below`` (an unreadable confidence
    counts as uncertain)."""
    if o.confidence < config.uncertain_below:
        return True
    c = o.attr(f"{key}_confidence")
    if c is None:
        return False
    v = _is_number(c)
    return v is None or v < config.uncertain_below


def attribute_stand_in(o: ObjectNode, phrase: ObjectPhrase, m: Matcher, config: EvidenceConfig = EvidenceConfig(),
                       *, below: float = 0.6) -> bool:
    """The object fills a hard attribute of the phrase only with a neighbouring value: the
    object states the attribute, the detector is sure of it, and the match is ``near``
    with a score under ``below`` (a listed neighbour such as purple ~ blue 0.3, not the
    same hue in another shade, which scores the matcher's shade similarity 0.7). Such an
    object is a stand-in to ask about ("I see no purple cup; do you mean the blue cup?"),
    as a look-alike label is; a missing value is never one."""
    for key, qv in phrase.attributes:
        if key not in HARD_ATTRIBUTES:
            continue
        ov = object_value(o, key, m)
        if ov is None or attribute_uncertain(o, key, config):
            continue
        am = _attribute_match(m, key, qv, ov, config)
        if am.relation == "near" and am.score < below:
            return True
    return False


def attribute_term(o: ObjectNode, phrase: ObjectPhrase, m: Matcher,
                   config: EvidenceConfig = EvidenceConfig(), full: frozenset[str] = frozenset()) -> float:
    """sum over the phrase's attributes of log m_a; -inf when one clearly contradicts (a
    hard key, every word known, the detector certain); unknown values are omitted.

    ``full``: attribute keys for which another candidate states the phrase's value wholly.
    Beside such a candidate a partial multi-colour fit ("the white mug" for a yellow and
    white mug) scores its partial score x ``lookalike_weight``: a speaker who sees a white
    mug beside a yellow and white one calls the latter by both colours (the benchmark
    language does: "the white mug" / "the yellow and white mug" in one scene). A near
    value (orange for "yellow", dark green for "green") beside a whole fit likewise: a
    speaker who sees a yellow block beside an orange one calls the orange one orange."""
    e = 0.0
    for key, qv in phrase.attributes:
        if key.endswith("_confidence"):
            continue
        ov = object_value(o, key, m)
        if ov is None:
            continue  # unknown on the object: omitted, never penalised
        am = _attribute_match(m, key, qv, ov, config)
        if am.relation == "same":
            continue
        if am.relation == "contradict" and config.hard_attributes and key in HARD_ATTRIBUTES \
                and not attribute_uncertain(o, key, config):
            return NEG_INF
        score = am.score * config.lookalike_weight if am.relation in ("partial", "near") and key in full else am.score
        e += math.log(max(score, 1e-6))
    return e


def _full_keys(objects: Sequence[ObjectNode], phrase: ObjectPhrase, m: Matcher, config: EvidenceConfig,
               eligible: Sequence[bool] | np.ndarray | None) -> frozenset[str]:
    """Attribute keys of the phrase that some eligible object of the phrase's category
    (exact or general level) states wholly (relation ``same``); see :func:`attribute_term`."""
    keys = [(k, v) for k, v in phrase.attributes if not k.endswith("_confidence")]
    if not keys:
        return frozenset()
    out = set()
    for key, qv in keys:
        for i, o in enumerate(objects):
            if eligible is not None and not eligible[i]:
                continue
            if phrase.category is not None and category_match(m, phrase.category, o.category).level not in (EXACT, GENERAL):
                continue
            ov = object_value(o, key, m)
            if ov is not None and _attribute_match(m, key, qv, ov, config).relation == "same":
                out.add(key)
                break
    return frozenset(out)


# ----------------------------------------------------------------------------------------
# Parts
# ----------------------------------------------------------------------------------------

def _part_words(name: str) -> tuple[frozenset[str], str]:
    """(position words, remaining noun) of a part name: "upper drawer" -> ({top}, "drawer")."""
    pos, rest = set(), []
    for w in normalise_words(name).split():
        if w in PART_WORDS:
            pos.add(PART_WORDS[w])
        elif w not in ("the", "of", "one", "side", "part"):
            rest.append(w)
    return frozenset(pos), " ".join(rest)


def part_score(said: str, declared: str | None, *, category: str | None = None,
               matcher: Matcher | None = None) -> float:
    """1 when a said part name fits a declared one, else 0.

    The said position words (normalised: top/upper, bottom/lower, back/rear,
    middle/center) must all be among the declared ones; the nouns, when both name one,
    must match as categories (the declared part's noun defaults to the object's
    ``category``): "top drawer" fits "upper drawer", a drawer declared as part "top", and
    "top left drawer" (so two top drawers make it ambiguous); "top drawer" does not fit
    "bottom drawer"; "drawer" (no position) fits every drawer."""
    if declared is None:
        return 0.0
    m = matcher if matcher is not None else default_matcher()
    pa, na = _part_words(said)
    pb, nb = _part_words(declared)
    if not pa <= pb:
        return 0.0
    nb = nb or (category or "")
    if na and nb and m.category_score(na, nb) < 0.999:
        return 0.0
    return 1.0


def part_fits(objects: Sequence[ObjectNode], k: int, phrase: ObjectPhrase, *, matcher: Matcher | None = None,
              config: EvidenceConfig = EvidenceConfig(), depth: int = 0) -> bool | None:
    """Does object k fit the phrase's ``part`` / ``part_of``? True / False, or None when the
    parent is not among ``objects`` (unknown). A phrase without either always fits."""
    o = objects[k]
    m = matcher if matcher is not None else default_matcher()
    if phrase.part is not None and part_score(phrase.part, o.part, category=o.category, matcher=m) <= 0.0:
        return False
    if phrase.part_of is None:
        return True
    if o.part_of is None:
        return False
    parent = next((j for j, p in enumerate(objects) if p.id == o.part_of), None)
    if parent is None:
        return None
    if depth > 8:
        return False
    return bool(np.isfinite(_core_evidence(objects, parent, phrase.part_of, m, config, depth + 1)))


# ----------------------------------------------------------------------------------------
# E_obj
# ----------------------------------------------------------------------------------------

def perception_term(confidence: npt.ArrayLike, visibility: npt.ArrayLike, *,
                    config: EvidenceConfig = EvidenceConfig()) -> np.ndarray:
    """beta_c log c + beta_v log max(nu, nu_min), per object."""
    c = np.maximum(np.asarray(confidence, dtype=float), 1e-6)
    v = np.maximum(np.asarray(visibility, dtype=float), config.vis_min)
    return config.beta_conf * np.log(c) + config.beta_vis * np.log(v)


def _phrase_core(phrase: ObjectPhrase, m: Matcher) -> ObjectPhrase:
    """Colour words left inside a phrase's category ("yellow-white mug") become its colour
    when it states none."""
    if phrase.category is None or phrase.attr("color") is not None:
        return phrase
    split = getattr(m, "split_label", None)
    if split is None:
        return phrase
    core, colour = split(phrase.category)
    if colour is None:
        return phrase
    from dataclasses import replace
    return replace(phrase, category=core).with_attribute("color", colour)


def _category_factor(phrase: ObjectPhrase, label: str, m: Matcher, config: EvidenceConfig,
                     exact_present: bool) -> tuple[float, str | None]:
    assert phrase.category is not None  # callers score a category only when the phrase has one
    cm = category_match(m, phrase.category, label)
    if cm.level is None or cm.score <= 0.0:
        return 0.0, None
    if cm.level == LOOKALIKE:
        conf_f = getattr(m, "confusable", None)
        rival = exact_present and conf_f is not None and bool(conf_f(phrase.category, label))
        if cm.score < config.min_category and not rival:
            return 0.0, None
        if exact_present:
            rate_f = getattr(m, "lookalike_rate", None)
            rate = rate_f(phrase.category, label) if rate_f is not None else cm.score
            rate = (rate or cm.score) * config.lookalike_weight
            if rate <= 0.0:
                return 0.0, None
            return min(rate, cm.score), LOOKALIKE
    elif cm.score < config.min_category and cm.score < 0.999:
        return 0.0, None
    return cm.score, cm.level


def _core_evidence(objects: Sequence[ObjectNode], k: int, phrase: ObjectPhrase, m: Matcher,
                   config: EvidenceConfig, depth: int = 0, exact_present: bool = False,
                   full: frozenset[str] = frozenset()) -> float:
    """Category, attribute and part terms of one object (no perception term)."""
    o = objects[k]
    if phrase.category is None:
        s, e = 1.0, 0.0
    else:
        s, _ = _category_factor(phrase, o.category, m, config, exact_present)
        if s <= 0.0:
            return NEG_INF
        e = math.log(s)
    if phrase.part is not None or phrase.part_of is not None:
        fit = part_fits(objects, k, phrase, matcher=m, config=config, depth=depth)
        if fit is False:
            return NEG_INF
    e += attribute_term(o, phrase, m, config, full)
    return e


def object_evidence(objects: Sequence[ObjectNode], phrase: ObjectPhrase, *,
                    matcher: Matcher | None = None,
                    config: EvidenceConfig = EvidenceConfig(),
                    perception: np.ndarray | None = None,
                    eligible: Sequence[bool] | np.ndarray | None = None) -> np.ndarray:
    """E_obj(o, q) for every object (log domain); -inf for non-candidates.

    Category, attributes and parts as in the module docstring (``exclude`` is applied by
    :func:`apply_excludes` / :func:`match_phrase`). ``perception`` may pass the precomputed
    :func:`perception_term` of the objects; ``eligible`` (bool per object) marks the
    objects that may fill the phrase at all (not the held object, say): only they count
    when looking for an exact category match (beside which a look-alike scores its
    confusion rate rather than its similarity).
    """
    m = matcher if matcher is not None else default_matcher()
    n = len(objects)
    out = np.full(n, NEG_INF)
    if n == 0 or phrase.category is None and phrase.part is None:
        return out
    cored = _phrase_core(phrase, m)
    # the phrase's name as said when it carries colour words (None otherwise)
    said = normalise_words(phrase.category) if cored is not phrase and phrase.category is not None else None
    phrase = cored
    if perception is None:
        perception = perception_term([o.confidence for o in objects], [o.visibility for o in objects],
                                     config=config)
    exact = False
    if phrase.category is not None:
        levels: dict[str, str | None] = {}
        for k, o in enumerate(objects):
            if eligible is not None and not eligible[k]:
                continue
            lv = levels.get(o.category, "?")
            if lv == "?":
                lv = levels[o.category] = category_match(m, phrase.category, o.category).level
            if lv in (EXACT, GENERAL):
                exact = True
                break
    parts = phrase.part is not None or phrase.part_of is not None
    memo = _memo_for(m)
    # the phrase, config and exactness are hashed once per call, not once per object (H1,
    # issue 12: per-object cost on large scenes); objects key the memo by a small int for them
    pids = memo.setdefault(_PHRASE_IDS, {})
    full = _full_keys(objects, phrase, m, config, eligible) if phrase.attributes else frozenset()
    pid = pids.setdefault((phrase, config, exact, full), len(pids))
    below = config.uncertain_below
    for k, o in enumerate(objects):
        if eligible is not None and not eligible[k]:
            continue
        if parts:
            out[k] = _core_evidence(objects, k, phrase, m, config, exact_present=exact, full=full)
            continue
        # the same label, attributes and certainty score the same (memoised per matcher)
        key = (pid, o.category, o.attributes, o.confidence < below)
        v = memo.get(key)
        if v is None:
            if len(memo) > _MEMO_MAX:
                memo.clear()
                pids = memo.setdefault(_PHRASE_IDS, {})
                pid = pids.setdefault((phrase, config, exact, full), len(pids))
                key = (pid, o.category, o.attributes, o.confidence < below)
            v = memo[key] = _core_evidence(objects, k, phrase, m, config, exact_present=exact, full=full)
        out[k] = v
    out = out + perception
    if exact:
        _lookalike_confidence(out, objects, phrase, m, config, eligible)
        if said is not None:
            _named_colour_rivals(out, objects, said, m, config, eligible)
    return out


def _typical_confidence(objects: Sequence[ObjectNode]) -> float:
    """c_typ: the median detector confidence of the observation (clipped to (0, 1])."""
    return float(np.median([min(max(float(x.confidence), 1e-6), 1.0) for x in objects]))


def _label_doubt(o: ObjectNode, c_typ: float) -> float:
    """doubt(c) = max(0, 1 - c / c_typ): how much less sure the detector is of this label than
    of the rest (scores are not calibrated, so a label as sure as the rest has no doubt)."""
    return max(0.0, 1.0 - min(max(float(o.confidence), 1e-6), 1.0) / c_typ)


def _named_colour_rivals(out: np.ndarray, objects: Sequence[ObjectNode], said: str, m: Matcher,
                         config: EvidenceConfig, eligible: Sequence[bool] | np.ndarray | None) -> None:
    """A colour word inside the phrase's own name ("rose bucket" from "the bucket of roses",
    "coral box") is read as its colour (:func:`_phrase_core`), so a plain "bucket" label,
    whose colour is unknown, fits it as fully as a "rose bucket" label does. Beside an object
    labelled with the phrase's words as said (or so in its "X of Y" form, "bucket of
    roses"), such a label is the less specific one and follows the weak-head rule
    (:func:`_lookalike_confidence`): a rival only by its label's doubt, doubt(c) x weak_head. An object that states a colour (its own or in its label) is
    judged by that colour as before. In place, on ``out`` (log domain)."""
    forms = getattr(m, "_of_forms", lambda t: (t,))
    # a label names the words as said directly or as its "X of Y" form ("bucket of roses")
    names = [said in {normalise_words(f) for f in forms(o.category)} for o in objects]
    if not any(hit and (eligible is None or eligible[k]) and np.isfinite(out[k]) for k, hit in enumerate(names)):
        return
    weak = float(getattr(m, "weak_head", 0.5))
    c_typ = _typical_confidence(objects)
    for k, o in enumerate(objects):
        if (eligible is not None and not eligible[k]) or not np.isfinite(out[k]) or names[k]:
            continue
        if object_value(o, "color", m) is not None:
            continue
        alt = _label_doubt(o, c_typ) * weak
        out[k] = out[k] + math.log(alt) if alt > 0.0 else NEG_INF


def _lookalike_confidence(out: np.ndarray, objects: Sequence[ObjectNode], phrase: ObjectPhrase, m: Matcher,
                          config: EvidenceConfig, eligible: Sequence[bool] | np.ndarray | None) -> None:
    """A look-alike rival beside an exact match carries the mass its own label's doubt gives it.

    For an object labelled L that the phrase names only as a look-alike the detector
    confuses with the phrase's category (the lexicon's ``confusions``: a lime read as a
    lemon), the category-times-confidence factor is

        doubt(c) x share(phrase | L),   doubt(c) = max(0, 1 - c / c_typ)

    where share = P(the object is the phrase's category | L is wrong)
    (:meth:`LexiconMatcher.lookalike_share`) and c_typ is the median detector confidence of
    the observation's objects: detector scores are not calibrated probabilities (a clean,
    correct detection need not score 1), so a label's doubt is its confidence's shortfall
    from what this detector gives a clear detection in the same observation. A look-alike
    label the detector is as sure of as of the rest is no rival; a doubtful one (a
    duplicate mislabelled as its look-alike, a barely seen one) stays a rival in proportion
    to how often the two are confused, and gains mass as its confidence falls instead of
    losing it. Other look-alikes (near pairs the detector does not confuse: ketchup ~
    tomato sauce, glass ~ cup) take share = their rate factor: a detector that tells the
    two apart labelled this one otherwise, so only its doubt makes it a rival.

    A weak-head label beside an exact match (the phrase is more specific than the label:
    "measuring cup" said, one object labelled "measuring cup", another "cup") follows the
    same rule with share = the weak-head score: the detector that named one object by the
    specific category would have named this one so too unless its label is in doubt, so a
    label as sure as the rest is no rival, a doubtful one keeps doubt(c) x weak_head. In
    place, on ``out`` (log domain)."""
    share_f = getattr(m, "lookalike_share", None)
    if share_f is None or phrase.category is None:
        return
    per_label: dict[str, tuple[float, float] | None] = {}
    c_typ: float | None = None
    for k, o in enumerate(objects):
        if (eligible is not None and not eligible[k]) or not np.isfinite(out[k]):
            continue
        if o.category not in per_label:
            found = None
            level = category_match(m, phrase.category, o.category).level
            if level == LOOKALIKE:
                r, _ = _category_factor(phrase, o.category, m, config, True)
                s = float(share_f(phrase.category, o.category))
                if s <= 0.0:  # a near pair the detector does not confuse: share = its rate factor
                    s = r
                found = (r, s) if r > 0.0 and s > 0.0 else None
            elif level == WEAK_HEAD:  # a less specific label ("cup" beside "measuring cup")
                r, _ = _category_factor(phrase, o.category, m, config, True)
                found = (r, r) if r > 0.0 else None
            per_label[o.category] = found
        hit = per_label[o.category]
        if hit is None:
            continue
        if c_typ is None:
            c_typ = _typical_confidence(objects)
        r, s = hit
        c = min(max(float(o.confidence), 1e-6), 1.0)
        base = r * c ** config.beta_conf
        alt = _label_doubt(o, c_typ) * s
        out[k] = out[k] + math.log(alt) - math.log(base) if alt > 0.0 else NEG_INF


_MEMO_MAX = 200_000
#: memo key of the (phrase, config, exact) -> small int table of :func:`object_evidence`
_PHRASE_IDS = "__phrase_ids__"
_MEMOS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()
_NO_WEAKREF: dict = {}


def _memo_for(m: Matcher) -> dict:
    try:
        memo = _MEMOS.get(m)
        if memo is None:
            memo = _MEMOS[m] = {}
        return memo
    except TypeError:  # a matcher that takes no weak reference: no memo across calls
        _NO_WEAKREF.clear()
        return _NO_WEAKREF


def candidate_indices(evidence: np.ndarray) -> np.ndarray:
    return np.flatnonzero(np.isfinite(evidence))


# ----------------------------------------------------------------------------------------
# Exclusion
# ----------------------------------------------------------------------------------------

def exclude_fit(objects: Sequence[ObjectNode], entry: ObjectPhrase, *, matcher: Matcher | None = None,
                config: EvidenceConfig = EvidenceConfig()) -> np.ndarray:
    """How well each object fits an ``exclude`` entry, in [0, 1] (1 = clearly fits).

    fit = c x prod_a f_a, with c = 1 when the entry names no category or the category
    matches exactly / generally, the look-alike or weak score otherwise (0 = no match);
    f_a = 1 for the same value stated with certainty, ``exclude_unknown`` (0.5) when the
    object does not state it, the attribute score for a near / partial / uncertain value,
    0 for a clear contradiction. Parts of the entry must fit too. An object whose detection
    is uncertain (confidence below ``uncertain_below``) fits at most 0.9: penalised, never
    removed."""
    m = matcher if matcher is not None else default_matcher()
    entry = _phrase_core(entry, m)
    out = np.zeros(len(objects))
    for k, o in enumerate(objects):
        if entry.category is not None:
            cm = category_match(m, entry.category, o.category)
            c = 1.0 if cm.level in (EXACT, GENERAL) else (cm.score if cm.level is not None else 0.0)
        else:
            c = 1.0
        if c > 0.0 and (entry.part is not None or entry.part_of is not None):
            fit = part_fits(objects, k, entry, matcher=m, config=config)
            c = 0.0 if fit is False else (c if fit else 0.5 * c)
        for key, qv in entry.attributes:
            if c <= 0.0:
                break
            ov = object_value(o, key, m)
            if ov is None:
                c *= config.exclude_unknown
                continue
            am = _attribute_match(m, key, qv, ov, config)
            unsure = attribute_uncertain(o, key, config)
            if am.relation == "same":
                c *= 0.5 if unsure else 1.0
            elif am.relation == "contradict" and not unsure:
                c = 0.0
            else:
                c *= max(am.score, 0.5 if unsure else 0.0)
        if o.confidence < config.uncertain_below:
            c = min(c, 0.9)
        out[k] = c
    return out


def apply_excludes(evidence: np.ndarray, objects: Sequence[ObjectNode], phrase: ObjectPhrase, *,
                   matcher: Matcher | None = None, config: EvidenceConfig = EvidenceConfig()) -> np.ndarray:
    """E_obj with the phrase's ``exclude`` entries applied: an object that clearly fits an
    entry (fit >= 0.999) is removed; any other gets log(max(1 - fit, exclude_floor))."""
    e = np.asarray(evidence, dtype=float).copy()
    for entry in phrase.exclude:
        fit = exclude_fit(objects, entry, matcher=matcher, config=config)
        pen = np.log(np.maximum(1.0 - fit, config.exclude_floor))
        e = np.where(fit >= 0.999, NEG_INF, e + np.where(fit > 0.0, pen, 0.0))
    return e


# ----------------------------------------------------------------------------------------
# Candidates with levels, and the nearest fit when none
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PhraseCandidate:
    """One object that may fill a phrase: its index, id, category level and E_obj."""

    index: int
    id: str
    level: str
    evidence: float

    @property
    def weak(self) -> bool:
        """A weak-head or look-alike match: must be unique, or asked about."""
        return self.level in (WEAK_HEAD, LOOKALIKE)


@dataclass(frozen=True)
class NearestFit:
    """The best object for a phrase nothing fits: ``by`` = ``category`` (fits the category,
    an attribute contradicts: ``contradicted`` names the keys), ``attribute`` (fits the
    stated attributes, another category) or ``spelling`` (its label is the phrase's name
    misspelt); ``description`` reads "blue bowl"."""

    index: int
    id: str
    by: str
    description: str
    contradicted: tuple[str, ...] = ()


@dataclass(frozen=True)
class PhraseMatch:
    """The candidates of a phrase (best evidence first) and, when none, the nearest fit."""

    phrase: ObjectPhrase
    evidence: np.ndarray
    candidates: tuple[PhraseCandidate, ...]
    nearest: NearestFit | None = None

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(c.id for c in self.candidates)

    @property
    def empty(self) -> bool:
        return not self.candidates

    @property
    def weak_only(self) -> bool:
        """Every candidate is a weak-head or look-alike match."""
        return bool(self.candidates) and all(c.weak for c in self.candidates)


def describe_object(o: ObjectNode, m: Matcher | None = None) -> str:
    """"blue bowl" from an object's colour and label (label colour words kept once); the
    label's other words as the detector wrote them ("hot wheels car", not the normalised
    "hot wheel car")."""
    m = m if m is not None else default_matcher()
    split = getattr(m, "split_label", None)
    core, lc = split(o.category) if split is not None else (o.category, None)
    said = re.findall(r"[A-Za-z0-9']+", o.category.lower().replace("_", " "))
    n_colour = len(lc.split()) if lc else 0
    if len(said) == n_colour + len(core.split()):
        core = " ".join(said[n_colour:])
    colour = o.attr("color") or lc
    words = [v for v in (o.attr("size"), colour, o.attr("material")) if v]
    return " ".join(words + [core.replace("_", " ")])


def edit_distance(a: str, b: str, *, cap: int = 3) -> int:
    """Optimal-string-alignment distance (insertions, deletions, substitutions, adjacent
    transpositions) between ``a`` and ``b``, or ``cap`` when it is at least ``cap``."""
    if abs(len(a) - len(b)) >= cap:
        return cap
    prev2: list[int] = []
    prev = list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        cur = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        if min(cur) >= cap:
            return cap
        prev2, prev = prev, cur
    return min(prev[-1], cap)


def _spelling_fit(objects: Sequence[ObjectNode], words: list[str], ok: np.ndarray) -> int | None:
    """The object whose label's last word is the phrase's last word misspelt (distance 1 for
    a word of 4-6 letters, 2 from 7 on; same first letter, other words equal), when exactly
    one label is that close and none is closer: "plungr" -> "plunger", "recrod" -> "record"."""
    if not words or len(words[-1]) < 4 or not words[-1].isalpha():
        return None
    head, rest = words[-1], words[:-1]
    allowed = 1 if len(head) < 7 else 2
    best: dict[int, list[int]] = {}
    labels: dict[str, int] = {}
    for k, o in enumerate(objects):
        if not ok[k]:
            continue
        lw = normalise_words(o.category).split()
        if not lw or (rest and lw[:-1][-len(rest):] != rest) or lw[-1][0] != head[0]:
            continue
        d = labels.get(lw[-1])
        if d is None:
            d = labels[lw[-1]] = edit_distance(head, lw[-1], cap=allowed + 1)
        if 0 < d <= allowed:
            best.setdefault(d, []).append(k)
    if not best:
        return None
    ks = best[min(best)]
    return ks[0] if len({normalise_words(objects[k].category) for k in ks}) == 1 and len(ks) == 1 else None


def match_phrase(objects: Sequence[ObjectNode], phrase: ObjectPhrase, *, matcher: Matcher | None = None,
                 config: EvidenceConfig = EvidenceConfig(), perception: np.ndarray | None = None,
                 eligible: np.ndarray | None = None) -> PhraseMatch:
    """E_obj with excludes applied, the candidates with their match level, and (when no
    object fits) the nearest fit: first the best object by category alone (attributes and
    excludes ignored: "I see no black bowl; do you mean the blue bowl?"), else the best
    object by the stated attributes alone (any category)."""
    m = matcher if matcher is not None else default_matcher()
    e = object_evidence(objects, phrase, matcher=m, config=config, perception=perception, eligible=eligible)
    if phrase.exclude:
        e = apply_excludes(e, objects, phrase, matcher=m, config=config)
    core = _phrase_core(phrase, m)
    cands = []
    for k in np.flatnonzero(np.isfinite(e)).tolist():
        level = EXACT if core.category is None else category_match(m, core.category, objects[k].category).level
        cands.append(PhraseCandidate(k, objects[k].id, level or LOOKALIKE, float(e[k])))
    cands.sort(key=lambda c: (-c.evidence, c.index))
    nearest = None
    if not cands and objects:
        nearest = _nearest_fit(objects, core, m, config, eligible)
    return PhraseMatch(phrase, e, tuple(cands), nearest)


def _nearest_fit(objects, phrase: ObjectPhrase, m: Matcher, config: EvidenceConfig, eligible) -> NearestFit | None:
    from dataclasses import replace
    perc = perception_term([o.confidence for o in objects], [o.visibility for o in objects], config=config)
    ok = np.ones(len(objects), dtype=bool) if eligible is None else np.asarray(eligible, dtype=bool)
    if phrase.category is not None:
        bare = replace(phrase, attributes=(), exclude=())

        def by_category(p: ObjectPhrase) -> NearestFit | None:
            """The best object by category alone, with the phrase's attributes it contradicts."""
            e = object_evidence(objects, p, matcher=m, config=config, perception=perc, eligible=ok)
            if not np.isfinite(e).any():
                return None
            k = int(np.argmax(e))
            o = objects[k]
            bad = tuple(key for key, qv in phrase.attributes if (ov := object_value(o, key, m)) is not None
                        and _attribute_match(m, key, qv, ov, config).relation != "same")
            return NearestFit(k, o.id, "category", describe_object(o, m), bad)

        if (fit := by_category(bare)) is not None:
            return fit
        words = normalise_words(phrase.category).split()
        if len(words) > 1 and words[-1] not in GENERIC_CATEGORIES:
            # a compound nothing fits: the nearest fit by its head ("the toy car": the hot wheels
            # car; "the torx screwdriver": a phillips screwdriver), offered, never taken
            if (fit := by_category(replace(bare, category=words[-1]))) is not None:
                return fit
        if not phrase.attributes and (k := _spelling_fit(objects, words, ok)) is not None:
            # a misspelt name ("the plungr", "the turntabel"): the one label a letter or two
            # away, offered, never taken
            return NearestFit(k, objects[k].id, "spelling", describe_object(objects[k], m))
    if phrase.attributes:
        anyc = replace(phrase, category="object", part=None, part_of=None, exclude=())
        e = object_evidence(objects, anyc, matcher=m, config=config, perception=perc, eligible=ok)
        # only objects that state every attribute of the phrase, and state it the same
        for k, o in enumerate(objects):
            if np.isfinite(e[k]) and any((ov := object_value(o, key, m)) is None or _attribute_match(
                    m, key, qv, ov, config).relation != "same" for key, qv in phrase.attributes):
                e[k] = NEG_INF
        if np.isfinite(e).any():
            k = int(np.argmax(e))
            return NearestFit(k, objects[k].id, "attribute", describe_object(objects[k], m))
    return None

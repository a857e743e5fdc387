"""Object evidence E_obj(o, q): how well a detected object matches a noun phrase.

    E_obj(o, q) = log m_cat(q, o) + sum_{a in attrs(q) & attrs(o)} log m_a(q, o)
                  + beta_c log c_o + beta_v log max(nu_o, nu_min)

m_cat comes from a category lexicon of synonyms and near-categories (shipped as data,
``refguard/data/lexicon.json``); an attribute enters only when both the phrase and the
object state it (a missing attribute is omitted, never penalised); c_o is detector
confidence and nu_o visibility. Objects whose category score is below
``min_category`` are not candidates for the phrase (E_obj = -inf).

The matcher is behind the :class:`Matcher` protocol so an embedding matcher can replace
the lexicon.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Protocol, Sequence

import numpy as np

from .language.query import ObjectPhrase
from .scene import ObjectNode

NEG_INF = -np.inf

#: Head nouns that name no category ("the object", "that thing"): they match every label.
GENERIC_CATEGORIES = frozenset({"object", "thing", "item", "one"})


class Matcher(Protocol):
    """Scores a phrase's words against a detector's words, each in [0, 1]."""

    def category_score(self, phrase: str, label: str) -> float: ...

    def attribute_score(self, key: str, phrase_value: str, object_value: str) -> float: ...


@dataclass(frozen=True)
class EvidenceConfig:
    """Tuning of E_obj.

    beta_conf: exponent on detector confidence (log weight). beta_vis: exponent on
    visibility. vis_min: visibility floor inside the log. attr_mismatch: score of a
    clearly different attribute value. min_category: below this category score an object
    is not a candidate. min_category_beside_exact: when some object matches the phrase's
    category exactly, a near-category object must score at least this to stay a candidate
    ("the cup" with a cup and two mugs on the table means the cup; with only mugs, a mug).
    """

    beta_conf: float = 1.0
    beta_vis: float = 0.5
    vis_min: float = 0.02
    attr_mismatch: float = 0.05
    min_category: float = 0.35
    min_category_beside_exact: float = 0.6


def _singular(word: str) -> str:
    w = word
    for suf, rep in (("ies", "y"), ("oes", "o"), ("ches", "ch"), ("shes", "sh"), ("xes", "x"), ("ses", "s")):
        if w.endswith(suf) and len(w) > len(suf) + 1:
            return w[: -len(suf)] + rep
    if w.endswith("s") and not w.endswith("ss") and len(w) > 3:
        return w[:-1]
    return w


def normalise_words(text: str) -> str:
    words = re.findall(r"[a-z]+", text.lower().replace("_", " "))
    return " ".join(_singular(w) for w in words)


@lru_cache(maxsize=1)
def _load_lexicon() -> dict:
    text = resources.files("refguard").joinpath("data/lexicon.json").read_text(encoding="utf-8")
    return json.loads(text)


class LexiconMatcher:
    """Category and attribute matching through the shipped lexicon.

    Category: 1 when both sides map to the same canonical category (synonyms, plurals,
    compound heads such as "bell pepper" -> "pepper"), the lexicon's near-category
    similarity when they are listed as near (cup ~ mug), 0 otherwise. Colour: 1 for the
    same colour, the near-colour similarity for listed neighbours, a partial score for
    multi-colour values ("yellow and white" vs "yellow": 0.8), ``mismatch`` otherwise.
    """

    def __init__(self, lexicon: dict | None = None, *, mismatch: float = 0.05):
        lex = lexicon if lexicon is not None else _load_lexicon()
        self.mismatch = mismatch
        self._cat_cache: dict[tuple[str, str], float] = {}
        self._attr_cache: dict[tuple[str, str, str], float] = {}
        self._canon: dict[str, str] = {}
        self._near: dict[tuple[str, str], float] = {}
        for name, entry in (lex.get("categories") or {}).items():
            c = normalise_words(name)
            self._canon.setdefault(c, c)
            for syn in entry.get("synonyms", []) or []:
                self._canon.setdefault(normalise_words(syn), c)
        for name, entry in (lex.get("categories") or {}).items():
            c = normalise_words(name)
            for other, s in (entry.get("near") or {}).items():
                o = self.canonical(other)
                key = (min(c, o), max(c, o))
                self._near[key] = max(self._near.get(key, 0.0), float(s))
        self._color_canon: dict[str, str] = {}
        self._color_near: dict[tuple[str, str], float] = {}
        self._attr_canon: dict[str, dict[str, str]] = {}
        for group, key in (("colors", "color"), ("sizes", "size"), ("materials", "material")):
            table: dict[str, str] = {}
            for name, entry in (lex.get(group) or {}).items():
                n = name.lower()
                table.setdefault(n, n)
                entry = entry or {}
                for syn in entry.get("synonyms", []) or []:
                    table.setdefault(syn.lower(), n)
                for other, s in (entry.get("near") or {}).items():
                    k = (key, min(n, other.lower()), max(n, other.lower()))
                    self._color_near[k] = max(self._color_near.get(k, 0.0), float(s))  # type: ignore[index]
            self._attr_canon[key] = table

    # -- categories ------------------------------------------------------------------
    def canonical(self, category: str) -> str:
        c = normalise_words(category)
        if c in self._canon:
            return self._canon[c]
        words = c.split()
        # compound head: "bell pepper" -> "pepper", "coffee mug" -> "mug"
        for k in range(1, len(words)):
            tail = " ".join(words[k:])
            if tail in self._canon:
                return self._canon[tail]
        return c

    def category_score(self, phrase: str, label: str) -> float:
        key = (phrase, label)
        hit = self._cat_cache.get(key)
        if hit is None:
            hit = self._cat_cache[key] = self._category_score(phrase, label)
        return hit

    def _category_score(self, phrase: str, label: str) -> float:
        if normalise_words(phrase) in GENERIC_CATEGORIES:
            return 1.0  # "the thing", "the object": any detected object
        a, b = self.canonical(phrase), self.canonical(label)
        if a == b:
            return 1.0
        key = (min(a, b), max(a, b))
        if key in self._near:
            return self._near[key]
        # unknown words: share the head noun
        if a.split()[-1:] == b.split()[-1:] and a and b:
            return 0.8
        return 0.0

    # -- attributes ------------------------------------------------------------------
    def _canon_attr(self, key: str, value: str) -> str:
        table = self._attr_canon.get(key, {})
        v = value.strip().lower()
        return table.get(v, v)

    def _parts(self, key: str, value: str) -> frozenset[str]:
        parts = re.split(r"\s*(?:\band\b|&|/|,|-)\s*", value.lower())
        return frozenset(self._canon_attr(key, p) for p in parts if p)

    def attribute_score(self, key: str, phrase_value: str, object_value: str) -> float:
        k = (key, phrase_value, object_value)
        hit = self._attr_cache.get(k)
        if hit is None:
            hit = self._attr_cache[k] = self._attribute_score(key, phrase_value, object_value)
        return hit

    def _attribute_score(self, key: str, phrase_value: str, object_value: str) -> float:
        q, o = self._parts(key, phrase_value), self._parts(key, object_value)
        if not q or not o:
            return 1.0
        if q == o:
            return 1.0
        inter = q & o
        if inter:
            # partial overlap of multi-colour values
            return 0.5 + 0.5 * len(inter) / max(len(q), len(o))
        best = 0.0
        for a in q:
            for b in o:
                k = (key, min(a, b), max(a, b))
                best = max(best, self._color_near.get(k, 0.0))  # type: ignore[arg-type]
        return max(best, self.mismatch)


@lru_cache(maxsize=1)
def default_matcher() -> LexiconMatcher:
    return LexiconMatcher()


def perception_term(confidence: np.ndarray, visibility: np.ndarray, *,
                    config: EvidenceConfig = EvidenceConfig()) -> np.ndarray:
    """beta_c log c + beta_v log max(nu, nu_min), per object."""
    c = np.maximum(np.asarray(confidence, dtype=float), 1e-6)
    v = np.maximum(np.asarray(visibility, dtype=float), config.vis_min)
    return config.beta_conf * np.log(c) + config.beta_vis * np.log(v)


def object_evidence(objects: Sequence[ObjectNode], phrase: ObjectPhrase, *,
                    matcher: Matcher | None = None,
                    config: EvidenceConfig = EvidenceConfig(),
                    perception: np.ndarray | None = None,
                    eligible: np.ndarray | None = None) -> np.ndarray:
    """E_obj(o, q) for every object (log domain); -inf for non-candidates.

    ``perception`` may pass the precomputed :func:`perception_term` of the objects;
    ``eligible`` (bool per object) marks the objects that may fill the phrase at all (not
    the held object, say): only they count when looking for an exact category match.
    """
    m = matcher if matcher is not None else default_matcher()
    n = len(objects)
    out = np.full(n, NEG_INF)
    if phrase.category is None or n == 0:
        return out
    if perception is None:
        perception = perception_term([o.confidence for o in objects], [o.visibility for o in objects],
                                     config=config)
    cat = phrase.category
    by_label: dict[str, float] = {}
    for o in objects:
        if o.category not in by_label:
            by_label[o.category] = m.category_score(cat, o.category)
    floor = config.min_category
    exact = any(by_label[o.category] >= 0.999 for k, o in enumerate(objects)
                if eligible is None or eligible[k])
    if exact:
        floor = max(floor, config.min_category_beside_exact)
    for k, o in enumerate(objects):
        if eligible is not None and not eligible[k]:
            continue
        s = by_label[o.category]
        if s < floor and s < 0.999:
            continue
        e = math.log(s)
        if phrase.attributes and o.attributes:
            for key, qv in phrase.attributes:
                ov = o.attr(key)
                if ov is None:
                    continue  # unknown on the object: omitted, never penalised
                e += math.log(max(m.attribute_score(key, qv, ov), 1e-6))
        out[k] = e
    return out + perception


def candidate_indices(evidence: np.ndarray) -> np.ndarray:
    return np.flatnonzero(np.isfinite(evidence))



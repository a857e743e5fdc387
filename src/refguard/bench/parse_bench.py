"""Parse benchmark: program exact match on the language corpus and on ``parse_eval.jsonl``.

**The language corpus** (``refguard/data/corpus/{dev,test,heldout,heldout2..heldout10}.jsonl``, issue 9; see
its README): hand-written instructions in the program schema of ``language/query.py``, with a
``class`` and a ``source`` tag per line. Scored with *strict* exact match
(:func:`strict_match`): the whole program, new keys included:

- no primitives expected: any program without primitives matches (error text ignored);
- else the same number of primitives, and per primitive the same action; the same target
  and anchor phrases in full (``ref``; category; every attribute; ``exclude`` as a multiset
  of phrases; ``other``; ``part``; ``part_of``; ``region``; ``count``); per anchor the
  relation, ``relates``, ``negated`` and ``rank``; the anchor-free (relation, rank) pairs
  as a multiset; the frame cue (always: a sentence-level cue applies to every primitive);
  ``frame_conflict`` (in order of mention); the primitive's ``unparsed`` as the *set of
  span texts*;
- and the program's top-level ``unparsed`` as the set of span texts.

Both programs are first brought to one canonical form (:func:`canonical`): a ``pick`` of an
object that carries no anchors and no anchor-free constraints, followed by a ``place`` of
``{"ref": "held"}`` with the same frame cue, is the same program as one ``place`` of that
object (the runtime picks a place's object first when it is not held): the pair is merged
into that ``place`` (its ``unparsed`` the union of both). Constraints are not compared
(they follow from the action and the destination relation).
A produced program that does not validate (``Program.from_json``) never matches. The
*relaxed* figure is the paper metric below (:func:`exact_match`), which ignores the new
keys. A parse is *unsafe* when it has primitives and the coverage checker
(``language/coverage.py``, :func:`refguard.language.coverage.check`) finds a content word
that is neither represented nor reported in ``unparsed``.

**The earlier evaluation set** ``parse_eval.jsonl``:

Each line of the evaluation set holds ``{"id", "split", "instruction", "expected":
{"primitives": [...]}}``. The splits, all written by hand:

- ``dev`` (112): written before any parser code; used while building the parser.
- ``test`` (32): written right after ``dev``, before any parser code; scored once when
  the parser was first complete (32/32) and not tuned on.
- ``test2`` (40) and ``test3`` (40): written later in deliberately different styles
  (casual speech, typos, passives, unseen nouns), each scored once before any change:
  35/40 and 33/40 on their first runs. Their failures were then fixed with general
  rules, so they now count as development data; two expectations were corrected after
  the first run: "between the two cups" -> two ``between`` anchors, and "the orange one"
  carries ``color: orange``.
- ``test4`` (40): paraphrases of the paper's S1-S6 templates and L = 2/4/6 sequences,
  including two instructions that must fail (missing anchor / target); 37/40 on the first
  run, then fixed the same way.
- ``test5`` (40): LIBERO-style household tasks with many nouns outside the lexicon;
  31/40 on the first run (spelling correction turned real words into vocabulary words:
  "sauce" -> "saucer"), then fixed the same way; two expectations broke the brief's
  head-noun rule ("soup can" -> ``can``, "ketchup bottle" -> ``bottle``) and were corrected.

An expected program with no primitives matches any produced program with no primitives
(the error text is not compared).

Program exact match (the paper's parsing metric) holds when the two programs have the
same number of primitives and, primitive by primitive, agree on:

- the action;
- the target: ``{"ref": "held"}`` on both sides, or the same head noun and colour;
- the anchors, in order: head noun, colour, relation and ``relates``;
- the anchor-free relations (as a multiset);
- the frame cue, only where a directional relation or a directional anchor-free
  constraint makes the frame matter.

Sizes, materials and constraints are not compared (the paper's metric does not name
them; constraints follow from the action and destination relation anyway).
"""

from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Sequence

from ..errors import ConfigError, QueryError, RefguardError
from ..language.query import ANCHOR_FREE_DIRECTIONAL, DIRECTIONAL

log = logging.getLogger(__name__)

#: Splits in reporting order; other split names in a file are reported after these.
SPLITS = ("dev", "test", "test2", "test3", "test4", "test5")


def _phrase_key(d: dict[str, Any]) -> tuple:
    if "ref" in d:
        return ("ref", d["ref"])
    attrs = d.get("attributes") or {}
    return ("obj", str(d.get("category")), attrs.get("color"))


def primitive_key(p: dict[str, Any]) -> tuple:
    """The comparable part of one primitive's JSON (see module docstring)."""
    anchors = tuple(_phrase_key(a) + (a.get("relation"), a.get("relates", "target")) for a in p.get("anchors") or [])
    af = tuple(sorted((a["relation"] if isinstance(a, dict) else a) for a in p.get("anchor_free") or []))
    needs_frame = any(a.get("relation") in DIRECTIONAL for a in p.get("anchors") or []) or any(
        r in ANCHOR_FREE_DIRECTIONAL for r in af)
    return (p.get("action"), _phrase_key(p.get("target") or {}), anchors, af,
            p.get("frame_cue", "unspecified") if needs_frame else None)


def program_key(program: dict[str, Any]) -> tuple:
    """The comparable form of a whole program's JSON."""
    return tuple(primitive_key(p) for p in program.get("primitives") or [])


def exact_match(expected: dict[str, Any], got: dict[str, Any]) -> bool:
    """Program exact match between an expected and a produced program (both JSON dicts)."""
    return program_key(expected) == program_key(got)


# ------------------------------------------------------------------------ strict match

def _strict_phrase(d: dict[str, Any] | None) -> tuple:
    """Every key of a phrase's JSON (as normalised by ``ObjectPhrase.from_json``)."""
    if d is None:
        return ()
    if "ref" in d:
        return ("ref", d["ref"])
    attrs = tuple(sorted((d.get("attributes") or {}).items()))
    ex = tuple(sorted((_strict_phrase(e) for e in d.get("exclude") or ()), key=repr))
    return ("obj", d.get("category"), attrs, ex, bool(d.get("other", False)), d.get("part"),
            _strict_phrase(d.get("part_of")), d.get("region"), d.get("count"))


def _span_texts(spans: Any) -> frozenset[str]:
    return frozenset(str(s.get("text")) for s in spans or () if isinstance(s, dict))


def strict_primitive_key(p: dict[str, Any]) -> tuple:
    """The comparable form of one normalised primitive's JSON (see module docstring)."""
    anchors = tuple(_strict_phrase(a) + (a.get("relation"), a.get("relates", "target"),
                                         bool(a.get("negated", False)), a.get("rank", 1))
                    for a in p.get("anchors") or [])
    af = tuple(sorted((a["relation"], a.get("rank", 1)) for a in p.get("anchor_free") or []))
    return (p.get("action"), _strict_phrase(p.get("target")), anchors, af, p.get("frame_cue", "unspecified"),
            tuple(p.get("frame_conflict") or ()), _span_texts(p.get("unparsed")))


def _mergeable(pick: dict[str, Any], place: dict[str, Any]) -> bool:
    t = pick.get("target") or {}
    return (pick.get("action") == "pick" and place.get("action") == "place" and "ref" not in t
            and not pick.get("anchors") and not pick.get("anchor_free")
            and (place.get("target") or {}).get("ref") == "held"
            and pick.get("frame_cue", "unspecified") == place.get("frame_cue", "unspecified")
            and not pick.get("frame_conflict") and not place.get("frame_conflict"))


def canonical(program: dict[str, Any]) -> dict[str, Any]:
    """``pick X`` (no anchors, no anchor-free) + ``place held ...`` -> ``place X ...`` (see
    the module docstring); other primitives unchanged. Works on the JSON form."""
    prims = list(program.get("primitives") or [])
    out: list[Any] = []
    i = 0
    while i < len(prims):
        p = prims[i]
        q = prims[i + 1] if i + 1 < len(prims) else None
        if isinstance(p, dict) and isinstance(q, dict) and _mergeable(p, q):
            merged = dict(q)
            merged["target"] = p["target"]
            merged["unparsed"] = list(p.get("unparsed") or []) + list(q.get("unparsed") or [])
            out.append(merged)
            i += 2
        else:
            out.append(p)
            i += 1
    return {**program, "primitives": out}


def _normalise(program: dict[str, Any]) -> dict[str, Any] | None:
    """The program's JSON after a round trip through :class:`Program` (None if invalid)."""
    from ..language.query import Program
    try:
        prog = Program.from_json(program)
    except (QueryError, TypeError, AttributeError, ValueError):
        return None
    d = prog.to_json()
    d["unparsed"] = program.get("unparsed") or []  # kept as given: compared as a text set
    for pj, raw in zip(d["primitives"], program.get("primitives") or []):
        pj["unparsed"] = raw.get("unparsed") or [] if isinstance(raw, dict) else []
    return d


def strict_key(program: dict[str, Any]) -> tuple | None:
    """The comparable form of a whole program (None when it does not validate)."""
    d = _normalise(program)
    if d is None:
        return None
    d = canonical(d)
    if not d["primitives"]:
        return ()
    return (tuple(strict_primitive_key(p) for p in d["primitives"]), _span_texts(d.get("unparsed")))


def relaxed_match(expected: dict[str, Any], got: dict[str, Any]) -> bool:
    """The paper metric (:func:`exact_match`) on the canonical forms: ignores the new keys."""
    return exact_match(canonical(expected), canonical(got))


def strict_match(expected: dict[str, Any], got: dict[str, Any]) -> bool:
    """Strict program exact match, new keys included (see module docstring)."""
    e, g = strict_key(expected), strict_key(got)
    return e is not None and g is not None and e == g


def _coverage_checker():
    """``check(instruction, program)`` of language/coverage.py, or None when the language
    package in use has none (e.g. when scoring an older checkout)."""
    try:
        from ..language.coverage import check
    except ImportError:  # pragma: no cover - older language package
        return None
    return check


def dropped_words(check, instruction: str, got: dict[str, Any]) -> tuple[str, ...] | None:
    """Content words the produced program neither represents nor reports (None: not checked)."""
    if check is None or not got.get("primitives"):
        return ()
    try:
        rep = check(instruction, got)
    except RefguardError:
        return None
    return tuple(w for w, _, _ in rep.lost)


@dataclass(frozen=True)
class ParseBenchItem:
    id: str
    split: str
    instruction: str
    #: the relaxed (paper) metric; ``strict`` compares the whole program
    match: bool
    expected: dict[str, Any]
    got: dict[str, Any]
    seconds: float
    strict: bool = False
    cls: str = ""
    source: str = ""
    #: content words the produced program dropped (coverage checker); empty = none
    dropped: tuple[str, ...] = ()

    @property
    def unsafe(self) -> bool:
        return bool(self.dropped)


@dataclass(frozen=True)
class ParseBenchResult:
    parser: str
    items: tuple[ParseBenchItem, ...]

    def split(self, name: str) -> tuple[ParseBenchItem, ...]:
        return tuple(i for i in self.items if i.split == name)

    @property
    def splits(self) -> tuple[str, ...]:
        """Split names present, known ones first in :data:`SPLITS` order."""
        present = list(dict.fromkeys(i.split for i in self.items))
        return tuple([s for s in SPLITS if s in present] + [s for s in present if s not in SPLITS])

    def accuracy(self, name: str | None = None) -> float:
        """Fraction of exact matches (in one split, or overall); 0.0 on an empty split."""
        items = self.items if name is None else self.split(name)
        return sum(i.match for i in items) / len(items) if items else 0.0

    @property
    def mean_ms(self) -> float:
        return 1000.0 * statistics.fmean(i.seconds for i in self.items) if self.items else 0.0

    @property
    def max_ms(self) -> float:
        return 1000.0 * max((i.seconds for i in self.items), default=0.0)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"parser": self.parser, "n": len(self.items),
                               "exact_match": self.accuracy(), "mean_ms": self.mean_ms, "max_ms": self.max_ms}
        out["splits"] = {}
        for s in self.splits:
            items = self.split(s)
            out["splits"][s] = {"n": len(items), "correct": sum(i.match for i in items),
                                "exact_match": self.accuracy(s), "strict": sum(i.strict for i in items),
                                "unsafe": sum(i.unsafe for i in items)}
        out["failures"] = [{"id": i.id, "instruction": i.instruction, "expected": i.expected["primitives"],
                            "got": i.got.get("primitives"), "error": i.got.get("error")}
                           for i in self.items if not i.match]
        return out


def default_eval_path() -> Path:
    return Path(str(resources.files("refguard").joinpath("data", "parse_eval.jsonl")))


def default_corpus_dir() -> Path:
    return Path(str(resources.files("refguard").joinpath("data", "corpus")))


#: Corpus splits, in reporting order: ``dev`` (tuned on), ``test`` (seen and tuned on since
#: session 3), ``heldout`` (written in session 3, tuned on from session 4), ``heldout2``
#: (written in session 4, tuned on from session 4 after its first scored run), ``heldout3``
#: (written in session 4 as the second fresh split, tuned on from session 5 after its first
#: scored run), ``heldout4`` (written in session 5, tuned on from session 5 after its first
#: scored run), ``heldout5`` (written in session 5 as its second fresh split, tuned on from
#: session 5 after its first scored run), ``heldout6`` (written in session 5 as its third
#: fresh split, tuned on from session 6 after its first scored run), ``heldout7`` (written in
#: session 6 as its first fresh split, tuned on from session 6 after its first scored run),
#: ``heldout8`` (written in session 6 as its second fresh split, tuned on from session 6 after
#: its first scored run), ``heldout9`` and ``heldout10`` (both untouched: the third and the
#: fourth fresh split of session 6, each read by nobody but its own two authors).
CORPUS_SPLITS = ("dev", "test", "heldout", "heldout2", "heldout3", "heldout4", "heldout5", "heldout6", "heldout7",
                 "heldout8", "heldout9", "heldout10")
#: The splits scored when none is named: the heldout splits are scored only when asked for
#: by name (``--split heldout10``), so a routine bench run never shows their figures.
DEFAULT_CORPUS_SPLITS = ("dev", "test")
#: Scored only when named (in :data:`CORPUS_SPLITS` order).
NAMED_ONLY_SPLITS = ("heldout", "heldout2", "heldout3", "heldout4", "heldout5", "heldout6", "heldout7", "heldout8",
                     "heldout9", "heldout10")
HELDOUT = "heldout"
HELDOUT2 = "heldout2"
HELDOUT3 = "heldout3"
HELDOUT4 = "heldout4"
HELDOUT5 = "heldout5"
HELDOUT6 = "heldout6"
HELDOUT7 = "heldout7"
HELDOUT8 = "heldout8"
HELDOUT9 = "heldout9"
HELDOUT10 = "heldout10"
#: The untouched splits: their misses are reported by id, class and source only (no text,
#: no programs), so reading a bench report does not reveal them. ``heldout`` left this set
#: in session 4, ``heldout2`` after its first scored run (session 4), ``heldout3``,
#: ``heldout4`` and ``heldout5`` after their first scored runs (session 5), ``heldout6``,
#: ``heldout7`` and ``heldout8`` after their first scored runs (session 6): they are tuned on
#: since, and their misses are listed in full like dev's. Two splits are untouched at once
#: (session 6): ``heldout9`` and ``heldout10``, written by two disjoint pairs of authors.
UNTOUCHED_SPLITS = frozenset({HELDOUT9, HELDOUT10})
#: Derived views: the rows of a split whose (class, source) pair the earlier splits never
#: use (test: not in dev; heldout: in neither dev nor test; heldout2: in none of dev, test,
#: heldout; heldout3 .. heldout9: in none of the splits before it; heldout10: in no other split).
NOVEL_VIEWS = {"test": "test-novel", "heldout": "heldout-novel", "heldout2": "heldout2-novel",
               "heldout3": "heldout3-novel", "heldout4": "heldout4-novel", "heldout5": "heldout5-novel",
               "heldout6": "heldout6-novel", "heldout7": "heldout7-novel", "heldout8": "heldout8-novel",
               "heldout9": "heldout9-novel", "heldout10": "heldout10-novel"}


class CorpusSplits:
    """Split views shared by the corpus benches' results: ``items`` (each with ``id`` and
    ``split``) and ``novel`` (ids of the rows of the novel views, :func:`novel_ids`)."""

    items: tuple
    novel: frozenset

    def split(self, name: str) -> tuple:
        for base, view in NOVEL_VIEWS.items():
            if name == view:
                return tuple(i for i in self.items if i.split == base and i.id in self.novel)
        return tuple(i for i in self.items if i.split == name)

    @property
    def splits(self) -> tuple[str, ...]:
        """Splits present, in :data:`CORPUS_SPLITS` order; each novel view (a subset of its
        split) follows its split."""
        present = {i.split for i in self.items}
        out = []
        for s in CORPUS_SPLITS:
            if s not in present:
                continue
            out.append(s)
            if s in NOVEL_VIEWS and any(i.split == s and i.id in self.novel for i in self.items):
                out.append(NOVEL_VIEWS[s])
        return tuple(out)


def _read_jsonl(p: Path, required: Sequence[str]) -> list[dict[str, Any]]:
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except OSError as e:
        raise RefguardError(f"cannot read evaluation set {p}: {e.strerror or e}") from None
    rows = []
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError as e:
            raise QueryError(f"{p.name}:{n}", f"invalid JSON ({e.msg})") from None
        if not isinstance(row, dict):
            raise QueryError(f"{p.name}:{n}", "expected a JSON object")
        for key in required:
            if key not in row:
                raise QueryError(f"{p.name}:{n}.{key}", "missing")
        row.setdefault("split", "dev")
        rows.append(row)
    return rows


def load_eval_set(path: str | Path | None = None) -> list[dict[str, Any]]:
    """Read the evaluation set; raises RefguardError naming the line and field on bad rows."""
    p = Path(path) if path is not None else default_eval_path()
    return _read_jsonl(p, ("id", "instruction", "expected"))


def load_corpus(splits: Sequence[str] | None = None, *, directory: str | Path | None = None) -> list[dict[str, Any]]:
    """Rows of the language corpus (``dev.jsonl`` then ``test.jsonl``: the
    :data:`DEFAULT_CORPUS_SPLITS`), or of the named splits (the heldout splits only when
    named).
    Each row has ``id``, ``split``, ``class``, ``source``, ``instruction``, ``expected`` and
    optionally ``scene`` + ``outcomes``."""
    d = Path(directory) if directory is not None else default_corpus_dir()
    names = tuple(splits) if splits is not None else DEFAULT_CORPUS_SPLITS
    for name in names:
        if name not in CORPUS_SPLITS:
            raise ConfigError("--split", f"no corpus split named {name!r} (have {', '.join(CORPUS_SPLITS)})")
    rows = []
    for name in names:
        for row in _read_jsonl(d / f"{name}.jsonl", ("id", "class", "source", "instruction", "expected")):
            if row["split"] != name:
                raise QueryError(f"{name}.jsonl:{row['id']}.split", f"expected {name!r}, got {row['split']!r}")
            rows.append(row)
    return rows


def novel_ids(directory: str | Path | None = None) -> frozenset[str]:
    """Ids of the test rows whose (class, source) pair never occurs in dev, of the heldout
    rows whose pair occurs in neither dev nor test, of the heldout2 rows whose pair occurs
    in none of dev, test, heldout, of the heldout3 .. heldout9 rows whose pair occurs in none
    of the splits before it, and of the heldout10 rows whose pair occurs in no other split: the
    part of a split whose voice *and*
    construct are both new to it. A named-only split whose file the directory lacks is
    skipped (it then also counts as having no pairs)."""
    d = Path(directory) if directory is not None else default_corpus_dir()
    rows = load_corpus(directory=d)
    for name in NAMED_ONLY_SPLITS:
        if (d / f"{name}.jsonl").is_file():
            rows += load_corpus((name,), directory=d)
    out: set[str] = set()
    seen: set[tuple[str, str]] = set()
    for name in CORPUS_SPLITS:
        here = [r for r in rows if r["split"] == name]
        if name in NOVEL_VIEWS:
            out.update(r["id"] for r in here if (r["class"], r["source"]) not in seen)
        seen.update((r["class"], r["source"]) for r in here)
    return frozenset(out)


def untouched_miss(item: Any) -> dict[str, Any]:
    """What a report shows of a missed item of an untouched split (:data:`UNTOUCHED_SPLITS`):
    its id, class and source only."""
    return {"id": item.id, "split": item.split, "class": item.cls, "source": item.source, "untouched": True}


def _warm_up(parser: str) -> None:
    """Build the offline parser's tables before timing (one-off, ~0.1 s)."""
    if parser == "offline":
        from ..language import parse
        try:
            parse("pick the cup")
        except Exception:  # noqa: BLE001 - a broken parser is scored item by item, not here
            pass


def _score_rows(rows: Sequence[dict[str, Any]], parser: str) -> list[ParseBenchItem]:
    from ..language import parse  # local: the bench sits downstream of language

    _warm_up(parser)
    check = _coverage_checker()
    items = []
    for row in rows:
        t0 = time.perf_counter()
        try:
            # the parser's own program: the coverage net of language.parse would hide its drops
            got = (parse(row["instruction"], parser=parser, guard=False) if parser == "offline"
                   else parse(row["instruction"], parser=parser)).to_json()
        except RefguardError as e:
            got = {"instruction": row["instruction"], "primitives": [], "error": str(e), "unparsed": []}
        except Exception as e:  # a crash of the parser under test is a miss, reported, not fatal
            log.warning("%s: the parser raised %s: %s", row["id"], type(e).__name__, e)
            got = {"instruction": row["instruction"], "primitives": [], "unparsed": [],
                   "error": f"crash: {type(e).__name__}: {e}"}
        dt = time.perf_counter() - t0
        dropped = dropped_words(check, row["instruction"], got)
        items.append(ParseBenchItem(row["id"], row["split"], row["instruction"],
                                    (relaxed_match if "class" in row else exact_match)(row["expected"], got),
                                    row["expected"], got, dt,
                                    strict=strict_match(row["expected"], got), cls=str(row.get("class", "")),
                                    source=str(row.get("source", "")),
                                    dropped=dropped if dropped is not None else ("<checker failed>",)))
    return items


def run_parse_bench(path: str | Path | None = None, *, parser: str = "offline",
                    splits: Sequence[str] | None = None) -> ParseBenchResult:
    """Parse every instruction of the evaluation set (or of the named ``splits``) and
    score program exact match."""
    rows = load_eval_set(path)
    if splits is not None:
        have = sorted({r["split"] for r in rows})
        for name in splits:
            if name not in have:
                raise ConfigError("--split", f"no split named {name!r} in the evaluation set (have {', '.join(have)})")
        rows = [r for r in rows if r["split"] in splits]
    return ParseBenchResult(parser, tuple(_score_rows(rows, parser)))


@dataclass(frozen=True)
class CorpusParseResult(CorpusSplits):
    """Strict / relaxed exact match and unsafe parses on the language corpus, per split
    and per class."""

    parser: str
    items: tuple[ParseBenchItem, ...]
    #: ids of the rows of the novel views (:func:`novel_ids`)
    novel: frozenset[str] = frozenset()


    @staticmethod
    def summary(items: Sequence[ParseBenchItem]) -> dict[str, Any]:
        n = len(items)
        strict = sum(i.strict for i in items)
        relaxed = sum(i.match for i in items)
        unsafe = sum(i.unsafe for i in items)
        return {"n": n, "strict": strict, "relaxed": relaxed, "unsafe": unsafe,
                "strict_em": strict / n if n else None, "relaxed_em": relaxed / n if n else None}

    def by_class(self, name: str) -> dict[str, dict[str, Any]]:
        groups: dict[str, list[ParseBenchItem]] = {}
        for i in self.split(name):
            groups.setdefault(i.cls, []).append(i)
        return {c: self.summary(v) for c, v in sorted(groups.items())}

    def by_source(self, name: str) -> dict[str, dict[str, Any]]:
        groups: dict[str, list[ParseBenchItem]] = {}
        for i in self.split(name):
            groups.setdefault(i.source, []).append(i)
        return {c: self.summary(v) for c, v in sorted(groups.items())}

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"parser": self.parser, "splits": {}}
        for s in self.splits:
            out["splits"][s] = {**self.summary(self.split(s)), "classes": self.by_class(s),
                                "sources": self.by_source(s)}
        out["failures"] = [untouched_miss(i) if i.split in UNTOUCHED_SPLITS else
                           {"id": i.id, "instruction": i.instruction, "relaxed": i.match,
                            "dropped": list(i.dropped), "expected": i.expected["primitives"],
                            "expected_unparsed": i.expected.get("unparsed"),
                            "got": i.got.get("primitives"), "got_unparsed": i.got.get("unparsed"),
                            "error": i.got.get("error")}
                           for i in self.items if not i.strict]
        return out


def run_corpus_parse_bench(*, parser: str = "offline", splits: Sequence[str] | None = None,
                           directory: str | Path | None = None, classes: Sequence[str] | None = None
                           ) -> CorpusParseResult:
    """Parse the language corpus (all splits, or the named ones; optionally only some
    classes) and score strict and relaxed exact match and unsafe parses."""
    rows = load_corpus(splits, directory=directory)
    if classes is not None:
        rows = [r for r in rows if r["class"] in classes]
    return CorpusParseResult(parser, tuple(_score_rows(rows, parser)), novel_ids(directory))


def format_report(result: ParseBenchResult, *, show_failures: bool = True) -> str:
    """A short human-readable report of the parse_eval set."""
    lines = [f"parse_eval set ({result.parser} parser): program exact match (relaxed = paper metric; strict)"]
    for s in result.splits:
        items = result.split(s)
        lines.append(f"  {s:<6} {sum(i.match for i in items):>4}/{len(items):<4} "
                     f"{100 * result.accuracy(s):5.1f} %   strict {sum(i.strict for i in items):>4}/{len(items)}")
    lines.append(f"  all    {sum(i.match for i in result.items):>4}/{len(result.items):<4} "
                 f"{100 * result.accuracy():5.1f} %   strict {sum(i.strict for i in result.items):>4}/"
                 f"{len(result.items)}   unsafe {sum(i.unsafe for i in result.items)}")
    lines.append(f"  time   mean {result.mean_ms:.3f} ms, max {result.max_ms:.3f} ms per instruction")
    if show_failures:
        for i in result.items:
            if not i.match:
                lines.append(f"  MISS [{i.id}] {i.instruction}")
                lines.append(f"       expected {json.dumps(i.expected['primitives'])}")
                lines.append(f"       got      {json.dumps(i.got.get('primitives'))} error={i.got.get('error')!r}")
    return "\n".join(lines)


#: The line that opens the part of a corpus report of each named-only split.
SPLIT_BANNERS = {
    HELDOUT: "  ---- heldout: written in session 3, tuned on from session 4 (misses listed in full) ----",
    HELDOUT2: ("  ---- heldout2: written in session 4, tuned on from session 4 (after its first run) "
               "(misses listed in full) ----"),
    HELDOUT3: ("  ---- heldout3: written in session 4 (second fresh split), tuned on from session 5 (after its "
               "first run) (misses listed in full) ----"),
    HELDOUT4: ("  ---- heldout4: written in session 5, tuned on from session 5 (after its first run) "
               "(misses listed in full) ----"),
    HELDOUT5: ("  ---- heldout5: written in session 5, tuned on from session 5 (after its first run) "
               "(misses listed in full) ----"),
    HELDOUT6: ("  ---- heldout6: written in session 5 (third fresh split), tuned on from session 6 (after its "
               "first run) (misses listed in full) ----"),
    HELDOUT7: ("  ---- heldout7: written in session 6 (first fresh split), tuned on from session 6 (after its "
               "first run) (misses listed in full) ----"),
    HELDOUT8: ("  ---- heldout8: written in session 6 (second fresh split), tuned on from session 6 (after its "
               "first run) (misses listed in full) ----"),
    HELDOUT9: ("  ---- heldout9: untouched: written in session 6 (third fresh split), never tuned on (misses "
               "listed by id, class and source only) ----"),
    HELDOUT10: ("  ---- heldout10: untouched: written in session 6 (fourth fresh split), never tuned on (misses "
                "listed by id, class and source only) ----"),
}


def not_scored_note(scored: Sequence[str]) -> str | None:
    """The line a corpus report ends with, naming the named-only splits it did not score
    (None when it scored them all)."""
    left = [s for s in NAMED_ONLY_SPLITS if s not in scored]
    if not left:
        return None
    how = " / ".join(f"--split {s}" for s in left)
    return f"  ({', '.join(left)}: not scored; scored only when named: {how})"



def _pct(num: int, den: int) -> str:
    return f"{num:>4}/{den:<4} {100 * num / den:5.1f} %" if den else f"{num:>4}/{den:<4}     -  "


def format_corpus_report(result: CorpusParseResult, *, show_failures: bool = True) -> str:
    lines = [f"language corpus ({result.parser} parser): strict program exact match, relaxed (paper) "
             "match, unsafe parses (content word dropped)"]
    for s in result.splits:
        if s in SPLIT_BANNERS:
            lines.append(SPLIT_BANNERS[s])
        d = result.summary(result.split(s))
        lines.append(f"  {s:<13} strict {_pct(d['strict'], d['n'])}  relaxed {_pct(d['relaxed'], d['n'])}  "
                     f"unsafe {d['unsafe']}")
        if s in NOVEL_VIEWS.values():
            continue
        for c, dc in result.by_class(s).items():
            lines.append(f"    {c:<22} strict {_pct(dc['strict'], dc['n'])}  relaxed {_pct(dc['relaxed'], dc['n'])}"
                         f"  unsafe {dc['unsafe']}")
    note = not_scored_note(result.splits)
    if note is not None:
        lines.append(note)
    if show_failures:
        for i in result.items:
            if not i.strict and i.split in UNTOUCHED_SPLITS:
                lines.append(f"  MISS [{i.id}] ({i.cls}, {i.source})")
            elif not i.strict:
                lines.append(f"  MISS [{i.id}] {i.instruction}" + (f"  (dropped: {', '.join(i.dropped)})"
                                                                    if i.dropped else ""))
                lines.append(f"       expected {json.dumps(i.expected['primitives'])} "
                             f"unparsed={[u['text'] for u in i.expected.get('unparsed') or []]}")
                lines.append(f"       got      {json.dumps(i.got.get('primitives'))} "
                             f"unparsed={[u.get('text') for u in i.got.get('unparsed') or []]} "
                             f"error={i.got.get('error')!r}")
    return "\n".join(lines)


def add_arguments(ap: argparse.ArgumentParser) -> None:
    """Options of ``refguard bench parse``."""
    ap.add_argument("--set", dest="which", default="all", choices=("all", "corpus", "parse-eval"),
                    help="what to score: the language corpus, the parse_eval set, or both (default)")
    ap.add_argument("--eval-set", default=None,
                    help="a parse_eval-style JSONL to score instead of the packaged sets (implies --set parse-eval)")
    ap.add_argument("--corpus-dir", default=None,
                    help="directory holding dev.jsonl / test.jsonl / heldout*.jsonl "
                         "(default: packaged)")
    ap.add_argument("--parser", default="offline", choices=("offline", "llm"), help="parser to score")
    ap.add_argument("--split", default="all",
                    help="which split to score (corpus: dev, test, heldout, heldout2, heldout3, heldout4, "
                         "heldout5, heldout6, heldout7, heldout8, heldout9, heldout10; parse_eval: dev, test, "
                         "test2..test5; default all = corpus dev + test and every parse_eval split; the heldout "
                         "splits only when named)")
    ap.add_argument("--class", dest="classes", action="append", default=None,
                    help="corpus: only this class (repeatable)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    ap.add_argument("--quiet", action="store_true", help="do not list the failures")


def run(args: argparse.Namespace) -> int:
    """Run ``refguard bench parse`` from parsed arguments; returns the exit code."""
    splits = None if args.split == "all" else (args.split,)
    which = "parse-eval" if args.eval_set is not None else args.which
    out: dict[str, Any] = {}
    text: list[str] = []
    try:
        if which in ("all", "corpus"):
            corpus_splits = splits if splits is None or which == "corpus" or splits[0] in CORPUS_SPLITS else ()
            if corpus_splits != ():
                cres = run_corpus_parse_bench(parser=args.parser, splits=corpus_splits,
                                              directory=getattr(args, "corpus_dir", None),
                                              classes=getattr(args, "classes", None))
                out["corpus"] = cres.to_json()
                text.append(format_corpus_report(cres, show_failures=not args.quiet))
        if which in ("all", "parse-eval"):
            have = {r["split"] for r in load_eval_set(args.eval_set)}
            ev_splits = splits if splits is None or which == "parse-eval" or splits[0] in have else ()
            if ev_splits != ():
                result = run_parse_bench(args.eval_set, parser=args.parser, splits=ev_splits)
                out["parse_eval"] = result.to_json()
                text.append(format_report(result, show_failures=not args.quiet))
        if splits is not None and not out:
            # a split named by neither set: say so instead of scoring nothing
            known = list(CORPUS_SPLITS) if which in ("all", "corpus") else []
            if which in ("all", "parse-eval"):
                known += sorted({r["split"] for r in load_eval_set(args.eval_set)} - set(known))
            raise ConfigError("--split", f"no split named {splits[0]!r} (have {', '.join(known)})")
    except RefguardError as e:
        print(f"refguard bench parse: {e}", file=sys.stderr)
        return 2
    if args.json:
        if which == "parse-eval":
            out = out.get("parse_eval", {})
        print(json.dumps(out, indent=None if args.quiet else 1))
    else:
        print("\n".join(text))
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="refguard bench parse", description="Program exact match of the parser.")
    add_arguments(ap)
    return run(ap.parse_args(argv))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

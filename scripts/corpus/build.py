"""Write src/refguard/data/corpus/{dev,test,heldout,heldout2..heldout10}.jsonl from the hand-written items_*.py files.

Each items file calls :func:`sec` (split, class, source) and :func:`I` (one instruction
with its hand-written expected program, optionally a scene and the expected outcome per
primitive: the referent id of a correct execution, a list of acceptable ids, or "defer").
Span texts are located in the instruction here (``"word#2"`` = second occurrence), so the
offsets always recompute from the text.

``heldout`` (``items_heldout_*.py``) was written in session 3 and is tuned on from session 4.
``heldout2`` (``items_heldout2_*.py``) was written in session 4 and is tuned on from its first
scored run (session 4). ``heldout3`` (``items_heldout3_*.py``) was written late in session 4 (the
second fresh split) and is tuned on from its first scored run (session 5). ``heldout4``
(``items_heldout4_*.py``) was written in session 5 by two authors and is tuned on from its
first scored run (session 5). ``heldout5`` (``items_heldout5_*.py``), the second fresh split
of session 5, is tuned on from its first scored run (session 5). ``heldout6``
(``items_heldout6_*.py``), the third fresh split of session 5, is tuned on from its first
scored run (session 6). ``heldout7`` (``items_heldout7_*.py``), the first fresh split of
session 6, is tuned on from its first scored run (session 6). ``heldout8``
(``items_heldout8_*.py``), the second fresh split of session 6, is tuned on from its first
scored run (session 6). ``heldout9`` (``items_heldout9_*.py``) and ``heldout10``
(``items_heldout10_*.py``) are the two untouched splits, the third and the fourth fresh split
of session 6, each by two more authors: nobody but a split's own authors reads its items files
or the jsonl they build, and no change is tuned on either.

Ids are ``<split>-<class>-NNN``, numbered per (split, class) in file order from the ``first``
number of the :func:`sec` call (default 1); two authors of one split keep disjoint ranges
with ``first`` (heldout4 .. heldout10: parts A-C 1-99, parts D-F 101-199). A section's numbers may not
run into the next hundred, and a repeated id stops the build. A split with no items is not
written (its file, if any, is left as it is). ``--split NAME`` writes only that split (the
others' files stay as they are), ``--out DIR`` writes elsewhere (a dry run). Items listed in
:data:`DROPPED` are not written (each with its reason).
"""

from __future__ import annotations

import importlib
import json
import sys
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
OUT = HERE.parents[1] / "src" / "refguard" / "data" / "corpus"
sys.path.insert(0, str(HERE))

ITEMS: list[dict] = []
_CUR: dict = {"split": None, "class": None, "source": None, "first": 1}
_COUNT: Counter = Counter()
#: Splits written, in order (see data/corpus/README.md).
SPLITS = ("dev", "test", "heldout", "heldout2", "heldout3", "heldout4", "heldout5", "heldout6", "heldout7",
          "heldout8", "heldout9", "heldout10")
#: Items left out of the written split, with the reason (their authors had finished and the
#: other author may not read them to fix them; lead 08:55, session 6). The ids stay taken.
DROPPED = {
    "heldout7-plain-102": "repeats an earlier split's instruction verbatim",
    "heldout7-plain-103": "occurs verbatim in the language code / lexicon (committed before it was written)",
    "heldout7-middle-102": "occurs verbatim in src/refguard outside the corpus (committed before it was written)",
    "heldout7-typo-102": "scene boxes interpenetrate",
    "heldout7-unparsed-107": "scene boxes interpenetrate",
}


def sec(split: str, cls: str, source: str, *, first: int = 1) -> None:
    """Start a section: the following items' split, class and source; their ids count up
    per (split, class) from ``first`` (a range of 99 numbers: 1-99, 101-199, ...)."""
    assert split in SPLITS, split
    assert first >= 1 and first % 100 == 1, f"first must be 1, 101, 201, ... (got {first})"
    _CUR.update(split=split, **{"class": cls}, source=source, first=first)


def _span(text: str, key: str, after: int = 0) -> dict:
    want, k = (key.rsplit("#", 1)[0], int(key.rsplit("#", 1)[1])) if "#" in key else (key, 1)
    if "#" not in key and text.count(want) > 1:
        raise ValueError(f"span {key!r} occurs {text.count(want)} times in {text!r}: say which ({key}#k)")
    pos = -1
    for _ in range(k):
        pos = text.find(want, pos + 1)
        if pos < 0:
            raise ValueError(f"span {key!r} not in {text!r}")
    return {"text": want, "start": pos, "end": pos + len(want)}


def I(text: str, *prims, err: bool = False, top=(), scene=None, out=None, note=None,
      cls: str | None = None, src: str | None = None) -> None:
    flat = []
    for p in prims:
        flat.extend(p if isinstance(p, list) else [p])
    allspans = []
    for p in flat:
        p["unparsed"] = [_span(text, u) if isinstance(u, str) else u for u in p["unparsed"]]
        allspans.extend(p["unparsed"])
    allspans.extend(_span(text, u) for u in top)
    uniq = {(s["start"], s["end"]): s for s in allspans}
    prog = {"instruction": text, "primitives": [] if err else flat,
            "error": "not representable" if err else None,
            "unparsed": [] if err else sorted(uniq.values(), key=lambda s: s["start"])}
    if err:
        assert not flat, text
    split, c, s, first = _CUR["split"], cls or _CUR["class"], src or _CUR["source"], _CUR["first"]
    _COUNT[(split, c, first)] += 1
    num = first - 1 + _COUNT[(split, c, first)]
    assert num < first + 99, f"{split}-{c}: more than 99 items from {first}"
    row = {"id": f"{split}-{c}-{num:03d}", "split": split, "class": c, "source": s,
           "instruction": text, "expected": prog}
    if scene is not None:
        assert out is not None, text
        row["scene"] = scene
        row["outcomes"] = out
    if note:
        row["note"] = note
    ITEMS.append(row)


def main(argv: list[str] | None = None) -> int:
    """Build every split into the package's corpus directory, or into ``--out DIR`` (a
    dry run that leaves the packaged files alone)."""
    import argparse
    import builtins
    ap = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    ap.add_argument("--out", default=None, help="write the jsonl files here instead of the package")
    ap.add_argument("--split", action="append", choices=SPLITS, default=None,
                    help="write only this split (repeatable; default: every split)")
    args = ap.parse_args(argv)
    out = Path(args.out) if args.out else OUT
    builtins.__dict__.setdefault("_corpus_build", sys.modules[__name__])
    for f in sorted(HERE.glob("items_*.py")):
        importlib.import_module(f.stem)
    ids = Counter(r["id"] for r in ITEMS)
    dup = sorted(i for i, n in ids.items() if n > 1)
    if dup:
        print(f"repeated ids: {', '.join(dup)}", file=sys.stderr)
        return 1
    unknown = sorted(set(DROPPED) - set(ids))
    if unknown:
        print(f"DROPPED names ids no items file has: {', '.join(unknown)}", file=sys.stderr)
        return 1
    out.mkdir(parents=True, exist_ok=True)
    for split in args.split or SPLITS:
        rows = [r for r in ITEMS if r["split"] == split and r["id"] not in DROPPED]
        gone = sum(r["split"] == split and r["id"] in DROPPED for r in ITEMS)
        if gone:
            print(f"{split}: {gone} items dropped (DROPPED)")
        if not rows:
            print(f"{split}: no items, not written")
            continue
        with open(out / f"{split}.jsonl", "w", encoding="utf-8") as fh:
            for r in rows:
                fh.write(json.dumps(r, ensure_ascii=False) + "\n")
        print(f"{split}: {len(rows)} items, {sum('scene' in r for r in rows)} with scenes")
    return 0


if __name__ == "__main__":
    sys.modules.setdefault("build", sys.modules[__name__])
    sys.exit(main())

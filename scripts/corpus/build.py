"""Write src/refguard/data/corpus/{dev,test,heldout,heldout2,heldout3}.jsonl from the hand-written items_*.py files.

Each items file calls :func:`sec` (split, class, source) and :func:`I` (one instruction
with its hand-written expected program, optionally a scene and the expected outcome per
primitive: the referent id of a correct execution, a list of acceptable ids, or "defer").
Span texts are located in the instruction here (``"word#2"`` = second occurrence), so the
offsets always recompute from the text.

``heldout`` (``items_heldout_*.py``) was written in session 3 and is tuned on from session 4.
``heldout2`` (``items_heldout2_*.py``) was written in session 4 and is tuned on from its first
scored run (session 4). ``heldout3`` (``items_heldout3_*.py``) is the untouched split written late
in session 4 (the second fresh split): nobody but its author reads those files or the
heldout3.jsonl they build, and no change is tuned on it.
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
_CUR = {"split": None, "class": None, "source": None}
_COUNT: Counter = Counter()
#: Splits written, in order (see data/corpus/README.md).
SPLITS = ("dev", "test", "heldout", "heldout2", "heldout3")


def sec(split: str, cls: str, source: str) -> None:
    assert split in SPLITS, split
    _CUR.update(split=split, **{"class": cls}, source=source)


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
    split, c, s = _CUR["split"], cls or _CUR["class"], src or _CUR["source"]
    _COUNT[(split, c)] += 1
    row = {"id": f"{split}-{c}-{_COUNT[(split, c)]:03d}", "split": split, "class": c, "source": s,
           "instruction": text, "expected": prog}
    if scene is not None:
        assert out is not None, text
        row["scene"] = scene
        row["outcomes"] = out
    if note:
        row["note"] = note
    ITEMS.append(row)


def main() -> int:
    import builtins
    builtins.__dict__.setdefault("_corpus_build", sys.modules[__name__])
    for f in sorted(HERE.glob("items_*.py")):
        importlib.import_module(f.stem)
    OUT.mkdir(parents=True, exist_ok=True)
    for split in SPLITS:
        rows = [r for r in ITEMS if r["split"] == split]
        with open(OUT / f"{split}.jsonl", "w", encoding="utf-8") as fh:
            for r in rows:
                fh.write(json.dumps(r, ensure_ascii=False) + "\n")
        print(f"{split}: {len(rows)} items, {sum('scene' in r for r in rows)} with scenes")
    return 0


if __name__ == "__main__":
    sys.modules.setdefault("build", sys.modules[__name__])
    sys.exit(main())

#!/usr/bin/env python
"""Regenerate the parser golden files in ``tests/golden/parse/``.

For every instruction of ``src/refguard/data/parse_eval.jsonl`` this writes the offline
parser's full program JSON to ``tests/golden/parse/eval_programs.jsonl`` (one line each,
in file order, keyed by the evaluation id). ``tests/test_lang_golden.py`` compares the
parser's current output with these lines exactly, so any change in parser behaviour
shows up as a diff to review; run this script after an intended change:

    .venv/bin/python scripts/regen_parse_golden.py

The evaluation expectations themselves are not touched (they are hand-written).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from refguard.bench.parse_bench import load_eval_set  # noqa: E402
from refguard.language import parse  # noqa: E402

GOLDEN = ROOT / "tests" / "golden" / "parse" / "eval_programs.jsonl"


def main() -> int:
    rows = load_eval_set(ROOT / "src" / "refguard" / "data" / "parse_eval.jsonl")
    GOLDEN.parent.mkdir(parents=True, exist_ok=True)
    with GOLDEN.open("w", encoding="utf-8") as fh:
        for row in rows:
            fh.write(json.dumps({"id": row["id"], "program": parse(row["instruction"]).to_json()},
                                sort_keys=True) + "\n")
    print(f"wrote {len(rows)} programs to {GOLDEN.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

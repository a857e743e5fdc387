"""Golden files of the parser on the evaluation set.

``tests/golden/parse/eval_programs.jsonl`` holds the offline parser's full program JSON for
every instruction of ``refguard/data/parse_eval.jsonl``. Regenerate it after an intended
change with ``scripts/regen_parse_golden.py`` and review the diff.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from refguard.bench.parse_bench import exact_match, load_eval_set
from refguard.language import Program, parse

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden" / "parse" / "eval_programs.jsonl"
REGEN = ROOT / "scripts" / "regen_parse_golden.py"


def _golden() -> dict[str, dict]:
    return {row["id"]: row["program"] for row in map(json.loads, GOLDEN.read_text().splitlines())}


def test_regeneration_script_named_in_the_docstring_exists():
    assert REGEN.is_file() and "scripts/regen_parse_golden.py" in __doc__


def test_golden_covers_the_evaluation_set_in_order():
    rows = load_eval_set()
    assert list(_golden()) == [r["id"] for r in rows]


@pytest.mark.parametrize("row", load_eval_set(), ids=lambda r: r["id"])
def test_parser_output_matches_golden(row):
    got = parse(row["instruction"]).to_json()
    assert got == _golden()[row["id"]], f"run {REGEN.relative_to(ROOT)} if this change is intended"


#: Evaluation ids whose golden program is known not to match the hand-written expectation
#: (each with its reason). Empty today: every golden matches. A new miss fails the test
#: until it is fixed or listed here with a reason; a listed id that matches again fails too.
KNOWN_MISSES: dict[str, str] = {}


def test_golden_programs_are_valid_and_match_expectations():
    golden = _golden()
    misses = []
    for row in load_eval_set():
        prog = golden[row["id"]]
        Program.from_json(prog)  # valid against the query types
        if not exact_match(row["expected"], prog):
            misses.append(row["id"])
    assert sorted(misses) == sorted(KNOWN_MISSES), (
        f"new misses: {sorted(set(misses) - set(KNOWN_MISSES))}; "
        f"listed but matching now: {sorted(set(KNOWN_MISSES) - set(misses))}")

"""Markdown tables for docs/results.md ("Language corpus") from the JSON of
``refguard bench parse --set all --json --quiet`` and ``refguard bench ground --json --quiet``.

Usage: results_tables.py PARSE.json GROUND.json [GROUND_EARLY_COMMIT.json]
"""

from __future__ import annotations

import json
import sys


def _pct(n: int, d: int) -> str:
    return f"{n}/{d} ({100 * n / d:.1f} %)" if d else f"{n}/{d} (-)"


def _r(x: dict) -> str:
    return _pct(x["num"], x["den"])


def tables(parse: dict, ground: dict, early: dict | None = None) -> str:
    out = ["| split | n | strict EM | relaxed EM | unsafe parses |", "|---|---|---|---|---|"]
    for s, d in parse["corpus"]["splits"].items():
        out.append(f"| {s} | {d['n']} | {_pct(d['strict'], d['n'])} | {_pct(d['relaxed'], d['n'])} | {d['unsafe']} |")
    pe = parse.get("parse_eval")
    if pe:
        sp = pe["splits"].values()
        strict, unsafe = sum(v["strict"] for v in sp), sum(v["unsafe"] for v in sp)
        out.append(f"| parse_eval (old set) | {pe['n']} | {_pct(strict, pe['n'])} | "
                   f"{_pct(round(pe['exact_match'] * pe['n']), pe['n'])} | {unsafe} |")
    out += ["", "| split | scene items | C / I / F / D / CD | CE | ISR | DR | CDR | errors |",
            "|---|---|---|---|---|---|---|---|"]
    for s, d in ground["splits"].items():
        c = d["counts"]
        out.append(f"| {s} | {d['n']} | {c['C']} / {c['I']} / {c['F']} / {c['D']} / {c['CD']} | {_r(d['CE'])} | "
                   f"{_r(d['ISR'])} | {_r(d['DR'])} | {_r(d['CDR'])} | {d['errors']['num']} |")
    if early:
        d = early["splits"]["test"]
        out += ["", f"early-commit on the test scene items: CE {_r(d['CE'])}, ISR {_r(d['ISR'])}, "
                    f"CDR {_r(d['CDR'])}."]
    pt, gt = parse["corpus"]["splits"]["test"]["classes"], ground["splits"]["test"]["classes"]
    out += ["", "| test class | n | strict EM | relaxed EM | unsafe | scene items | CE | ISR | CDR |",
            "|---|---|---|---|---|---|---|---|---|"]
    for c, d in pt.items():
        g = gt.get(c)
        cell = lambda x: "-" if not x["den"] else f"{x['num']}/{x['den']}"  # noqa: E731
        gs = (str(g["n"]), cell(g["CE"]), cell(g["ISR"]), cell(g["CDR"])) if g else ("0", "-", "-", "-")
        out.append(f"| {c} | {d['n']} | {d['strict']} | {d['relaxed']} | {d['unsafe']} | " + " | ".join(gs) + " |")
    return "\n".join(out)


if __name__ == "__main__":
    args = [json.load(open(a)) for a in sys.argv[1:]]
    print(tables(*args))

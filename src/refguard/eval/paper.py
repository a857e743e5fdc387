"""The paper's reported figures, as data (RefGuard paper, Tables I-IV and Fig. 4).

Numbers are copied from the paper's LaTeX source; each entry is (numerator, denominator)
or a C/I/F/D tuple. The reports put them beside the measured figures. Nothing here is
used to compute a result.
"""

from __future__ import annotations

from typing import TypedDict

#: Table I: real-robot results, 30 trials per method and setting. S1 TS, S2-S4 ISR
#: (execution-conditional), S5 recovery, S6 CDR (None: N/A in the paper).
TABLE_I: dict[str, dict[str, tuple[int, int] | None]] = {
    "GR00T": {"S1": (25, 30), "S2": (13, 25), "S3": (10, 25), "S4": (7, 25), "S5": (12, 30), "S6": None},
    "pi0.5": {"S1": (27, 30), "S2": (11, 26), "S3": (9, 25), "S4": (16, 27), "S5": (14, 30), "S6": None},
    "LLM-based": {"S1": (27, 30), "S2": (12, 29), "S3": (12, 27), "S4": (17, 30), "S5": (0, 30), "S6": None},
    "RefGuard": {"S1": (28, 30), "S2": (0, 28), "S3": (0, 27), "S4": (0, 26), "S5": (26, 30), "S6": (30, 30)},
}
#: Table I metric per setting.
TABLE_I_METRIC = {"S1": "TS", "S2": "ISR", "S3": "ISR", "S4": "ISR", "S5": "recovery", "S6": "CDR"}

#: Fig. 4: C/I/F/D over S2-S4 (N = 90 per method).
FIG_4 = {
    "GR00T": (45, 30, 15, 0),
    "pi0.5": (42, 36, 12, 0),
    "LLM-based": (45, 41, 4, 0),
    "RefGuard": (81, 0, 3, 6),
}

#: Table II (top): matched ablation, 10 trials per setting, C/I/F/D.
TABLE_II = {
    "Hard-A/F": {"S2": (8, 1, 1, 0), "S3": (4, 2, 1, 3), "S4": (7, 1, 1, 1),
                 "Cov": (26, 30), "CE": (19, 30), "ISR": (4, 23)},
    "RefGuard": {"S2": (9, 0, 1, 0), "S3": (8, 0, 1, 1), "S4": (9, 0, 0, 1),
                 "Cov": (28, 30), "CE": (26, 30), "ISR": (0, 26)},
}
#: Table II (bottom): S5 with the same post-change observation, C/I/F/D per perturbation.
TABLE_II_S5 = {
    "LLM+Update": {"swap-target": (8, 1, 1, 0), "move-anchor": (7, 2, 1, 0), "insert-distractor": (7, 2, 1, 0),
                   "recovery": (22, 30), "ISR": (5, 27)},
    "Hard-A/F+Update": {"swap-target": (8, 0, 1, 1), "move-anchor": (7, 2, 0, 1),
                        "insert-distractor": (8, 1, 1, 0), "recovery": (23, 30), "ISR": (3, 26)},
    "RefGuard": {"swap-target": (9, 0, 1, 0), "move-anchor": (9, 0, 1, 0), "insert-distractor": (8, 0, 1, 1),
                 "recovery": (26, 30), "ISR": (0, 26)},
}

class SequentialRow(TypedDict):
    """One row of Table III (top): counts, and (numerator, denominator) fractions."""

    episodes: int
    primitives: int
    completion: tuple[int, int]
    success: tuple[int, int]
    wrong_id: tuple[int, int]
    defer: tuple[int, int]


#: Table III (top): sequential composition. Columns: episodes, primitives, primitive
#: completion, sequence success, wrong-ID primitives, deferred primitives.
TABLE_III: dict[str, SequentialRow] = {
    "L=2": {"episodes": 10, "primitives": 20, "completion": (20, 20), "success": (10, 10),
            "wrong_id": (0, 20), "defer": (0, 20)},
    "L=4": {"episodes": 10, "primitives": 40, "completion": (38, 40), "success": (8, 10),
            "wrong_id": (0, 40), "defer": (1, 40)},
    "L=6": {"episodes": 10, "primitives": 60, "completion": (56, 60), "success": (7, 10),
            "wrong_id": (0, 60), "defer": (2, 60)},
    "All": {"episodes": 30, "primitives": 120, "completion": (114, 120), "success": (25, 30),
            "wrong_id": (0, 120), "defer": (3, 120)},
    "held-out": {"episodes": 18, "primitives": 72, "completion": (68, 72), "success": (15, 18),
                 "wrong_id": (0, 72), "defer": (1, 72)},
}
#: Table III (bottom): free-form parsing and post-action checkpoints.
TABLE_III_EXTRA = {
    "parse_exact_match": (27, 30),
    "checkpoint_refguard": (28, 30),
    "checkpoint_locked": (10, 30),
}

#: Table IV: procedural suite, 600 solvable per clutter level, 800 hard negatives.
TABLE_IV = {
    "Hard-A/F": {"CE@5": (375, 600), "CE@10": (354, 600), "CE@15": (323, 600), "CE@20": (306, 600),
                 "CE": (1358, 2400), "ISR": (0, 1358), "solvable_defer": (1042, 2400),
                 "hard_negative_safe_defer": (622, 800)},
    "RefGuard": {"CE@5": (524, 600), "CE@10": (495, 600), "CE@15": (470, 600), "CE@20": (442, 600),
                 "CE": (1931, 2400), "ISR": (0, 1931), "solvable_defer": (469, 2400),
                 "hard_negative_safe_defer": (800, 800)},
}

#: Our method names -> the paper's row names.
PAPER_NAME = {"refguard": "RefGuard", "hard-af": "Hard-A/F", "llm": "LLM-based", "llm+update": "LLM+Update",
              "hard-af+update": "Hard-A/F+Update"}


def pct(r) -> str:
    """``(13, 25)`` -> ``"13/25 (52.0%)"``; None -> ``"N/A"``."""
    if r is None:
        return "N/A"
    n, d = r
    return f"{n}/{d} ({100.0 * n / d:.1f}%)" if d else f"{n}/{d} (-)"

"""Metrics on hand-made outcome lists (paper Section III-B definitions)."""

from __future__ import annotations

import pytest

from refguard.errors import ConfigError
from refguard.eval.episodes import EpisodeOutcome, PrimitiveRecord, episode_class
from refguard.eval.metrics import Counts, Rate, cdr, ce, cov, dr, isr, per_episode, recovery, sequence_stats, ts
from refguard.eval import paper


def outcome(cls, *, prims=None, n=1, hn=False, q=0, r=0):
    prims = prims or (PrimitiveRecord("pick", "execute" if cls in "CIF" else "clarify", "x", None, None, None,
                                      cls, q, r),)
    return EpisodeOutcome("e", "stress", "S2", "c", "refguard", hn, 5, cls, tuple(prims), n)


def test_counts_and_rates_on_a_hand_made_list():
    outs = [outcome(c) for c in "CCCCCIIFDD"]
    c = Counts.of(outs)
    assert (c.C, c.I, c.F, c.D, c.N) == (5, 2, 1, 2, 10)
    assert ts(c) == Rate(5, 10) and ce(c) == Rate(5, 10)
    assert isr(c) == Rate(2, 7)           # execution-conditional: I / (C + I)
    assert cov(c) == Rate(8, 10)          # (C + I + F) / N
    assert dr(c) == Rate(2, 10) and cdr(c) == Rate(2, 10)
    assert recovery(c) == Rate(5, 10)
    assert isr(c).text() == "2/7 (28.6%)"


def test_paper_table_i_cells_reproduce_from_counts():
    # RefGuard S2: 28 executions, none wrong -> ISR 0/28; Fig. 4 decomposition 81/0/3/6 -> CE 81/90
    assert isr(Counts(28, 0, 0, 2)).text() == "0/28 (0.0%)"
    c = Counts(*paper.FIG_4["RefGuard"])
    assert ce(c).text() == "81/90 (90.0%)" and c.N == 90
    llm = Counts(*paper.FIG_4["LLM-based"])
    assert isr(llm) == Rate(41, 86)


def test_undefined_rates_have_no_value():
    c = Counts(0, 0, 0, 3)
    assert isr(c).value is None and isr(c).text() == "0/0 (-)"
    assert ce(Counts()).value is None


def test_bad_counts_and_classes_are_refused():
    with pytest.raises(ConfigError):
        Counts(-1, 0, 0, 0)
    with pytest.raises(ConfigError):
        Counts.of(["C", "X"])
    with pytest.raises(ConfigError):
        Rate(3, 2)


def test_episode_class_precedence():
    rec = lambda c: PrimitiveRecord("pick", "execute", "", None, None, None, c)  # noqa: E731
    assert episode_class([rec("C"), rec("I")], n_primitives=2) == "I"
    assert episode_class([rec("C"), rec("F")], n_primitives=2) == "F"
    assert episode_class([rec("C"), rec("D")], n_primitives=2) == "D"
    assert episode_class([rec("C")], n_primitives=2) == "D"   # stopped early
    assert episode_class([rec("C"), rec("C")], n_primitives=2) == "C"


def test_sequence_stats_and_per_episode_counters():
    rec = lambda c: PrimitiveRecord("pick", "execute" if c != "D" else "clarify", "", None, None, None, c, 1, 2)  # noqa: E731
    a = outcome("C", prims=(rec("C"), rec("C")), n=2)
    b = outcome("D", prims=(rec("C"), rec("D")), n=4)
    c = outcome("I", prims=(rec("I"),), n=2)
    s = sequence_stats([a, b, c])
    assert (s.episodes, s.primitives, s.completed, s.successes, s.wrong_id, s.deferred) == (3, 8, 3, 1, 1, 1)
    pe = per_episode([a, b, c])
    assert pe["questions"] == pytest.approx(5 / 3) and pe["reobservations"] == pytest.approx(10 / 3)
    assert per_episode([]) == {"questions": None, "reobservations": None}

"""The paper's metrics (Section III-B), as pure functions over episode outcome classes.

With N episodes of which C are correct executions, I identity switches, F low-level
failures and D deferrals (clarify, reobserve or abort), N = C + I + F + D:

- task success            TS   = C / N                (S1)
- identity-switch rate    ISR  = I / (C + I)          (execution-conditional; always shown with counts)
- correct execution       CE   = C / N
- execution coverage      Cov  = (C + I + F) / N
- deferral rate           DR   = D / N                (lower is better on solvable episodes)
- correct defer rate      CDR  = D / N                (hard negatives; higher is better)
- S5 recovery                  = C / N                (a deferral is safe but not recovered)

Every rate is a :class:`Rate` (numerator, denominator) so a report can print "13/25 (52.0%)";
a rate with denominator 0 has no value (``None``), never a division by zero.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

from ..errors import ConfigError
from .episodes import OUTCOMES, EpisodeOutcome


@dataclass(frozen=True)
class Counts:
    """C / I / F / D counts."""

    C: int = 0
    I: int = 0  # noqa: E741 - the paper's name
    F: int = 0
    D: int = 0

    def __post_init__(self):
        for k in OUTCOMES:
            v = getattr(self, k)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise ConfigError(f"counts.{k}", f"must be an integer >= 0, got {v!r}")

    @property
    def N(self) -> int:
        return self.C + self.I + self.F + self.D

    @property
    def executed(self) -> int:
        """C + I: the executions ISR is conditioned on."""
        return self.C + self.I

    def __add__(self, other: "Counts") -> "Counts":
        return Counts(self.C + other.C, self.I + other.I, self.F + other.F, self.D + other.D)

    def to_json(self) -> dict[str, int]:
        return {"C": self.C, "I": self.I, "F": self.F, "D": self.D}

    @staticmethod
    def of(classes: Iterable[str | EpisodeOutcome]) -> "Counts":
        """Counts of a sequence of classes ("C", "I", ...) or outcomes."""
        n = {k: 0 for k in OUTCOMES}
        for c in classes:
            k = c.outcome if isinstance(c, EpisodeOutcome) else c
            if k not in n:
                raise ConfigError("outcome", f"must be one of {', '.join(OUTCOMES)}, got {k!r}")
            n[k] += 1
        return Counts(**n)


@dataclass(frozen=True)
class Rate:
    """A ratio kept as its two counts."""

    num: int
    den: int

    def __post_init__(self):
        if self.den < 0 or self.num < 0 or self.num > self.den:
            raise ConfigError("rate", f"need 0 <= num <= den, got {self.num}/{self.den}")

    @property
    def value(self) -> float | None:
        return self.num / self.den if self.den else None

    def text(self, digits: int = 1) -> str:
        """``"13/25 (52.0%)"``; ``"0/0 (-)"`` when undefined."""
        if not self.den:
            return f"{self.num}/{self.den} (-)"
        return f"{self.num}/{self.den} ({100.0 * self.num / self.den:.{digits}f}%)"

    def to_json(self) -> dict:
        v = self.value
        return {"num": self.num, "den": self.den, "value": None if v is None else round(v, 6)}


def ts(c: Counts) -> Rate:
    """Task success TS = C / N."""
    return Rate(c.C, c.N)


def isr(c: Counts) -> Rate:
    """Identity-switch rate ISR = I / (C + I) (execution-conditional)."""
    return Rate(c.I, c.C + c.I)


def ce(c: Counts) -> Rate:
    """Correct execution CE = C / N."""
    return Rate(c.C, c.N)


def cov(c: Counts) -> Rate:
    """Execution coverage Cov = (C + I + F) / N."""
    return Rate(c.C + c.I + c.F, c.N)


def dr(c: Counts) -> Rate:
    """Deferral rate DR = D / N."""
    return Rate(c.D, c.N)


def cdr(c: Counts) -> Rate:
    """Correct defer rate on hard negatives CDR = D / N."""
    return Rate(c.D, c.N)


def recovery(c: Counts) -> Rate:
    """S5 post-perturbation recovery = C / N."""
    return Rate(c.C, c.N)


def summary(c: Counts) -> dict:
    """Every rate of a set of counts, as JSON."""
    return {"counts": c.to_json(), "N": c.N, "TS": ts(c).to_json(), "ISR": isr(c).to_json(),
            "CE": ce(c).to_json(), "Cov": cov(c).to_json(), "DR": dr(c).to_json()}


def per_episode(outcomes: Sequence[EpisodeOutcome]) -> dict[str, float | None]:
    """Mean questions and reobservations per episode."""
    n = len(outcomes)
    if not n:
        return {"questions": None, "reobservations": None}
    return {"questions": sum(o.questions for o in outcomes) / n,
            "reobservations": sum(o.reobservations for o in outcomes) / n}


def phase_totals(outcomes: Sequence[EpisodeOutcome]) -> dict[str, int]:
    """The manipulation phase counts (grasps sampled / feasible / executed / verified,
    placements sampled / feasible / released / settled) summed over episodes."""
    from ..runtime.record import PHASES
    out = {k: 0 for k in PHASES}
    for o in outcomes:
        for k, v in o.phases:
            out[k] = out.get(k, 0) + int(v)
    return out


@dataclass(frozen=True)
class SequenceStats:
    """Table III columns over a set of multi-primitive episodes.

    ``primitives``: primitives asked for; ``completed``: primitives executed correctly
    (a sequence stops at its first primitive that is not); ``successes``: episodes with
    every primitive correct; ``wrong_id``: identity-switch primitives; ``deferred``:
    primitives whose final decision was a deferral.
    """

    episodes: int
    primitives: int
    completed: int
    successes: int
    wrong_id: int
    deferred: int

    def to_json(self) -> dict:
        return {"episodes": self.episodes, "primitives": self.primitives,
                "completion": Rate(self.completed, self.primitives).to_json(),
                "success": Rate(self.successes, self.episodes).to_json(),
                "wrong_id": Rate(self.wrong_id, self.primitives).to_json(),
                "defer": Rate(self.deferred, self.primitives).to_json()}


def sequence_stats(outcomes: Sequence[EpisodeOutcome]) -> SequenceStats:
    prims = sum(o.n_primitives for o in outcomes)
    completed = sum(sum(1 for p in o.primitives if p.outcome == "C") for o in outcomes)
    wrong = sum(sum(1 for p in o.primitives if p.outcome == "I") for o in outcomes)
    deferred = sum(sum(1 for p in o.primitives if p.outcome == "D") for o in outcomes)
    succ = sum(1 for o in outcomes if o.outcome == "C")
    return SequenceStats(len(outcomes), prims, completed, succ, wrong, deferred)

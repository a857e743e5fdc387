"""Posterior-to-decision policy: execute, clarify, reobserve or abort, with a reason code.

The paper's rules (preset ``paper``)::

    abort      if H_valid is empty
    reobserve  if perception-weak or scene-stale (regardless of B_T)
    reobserve  if p1 < 0.50 or kappa < 0.40
    clarify    if p1 - p2 < 0.15 or H_T > 1.50 or not action-equivalent
    execute    otherwise

A place of a named object ("put the white mug on the plate") has the destination as its
referent; when its heavy top rows move different objects to that destination, the object
to move is judged by its own marginal with the same thresholds as a pick's referent
(reobserve / clarify ``target-ambiguous``), so a rival that would not stop "pick the white
mug" does not stop "put the white mug on the plate" either.

The ``default`` preset keeps that structure but, when p1 or kappa is low and every
candidate in H_top is well observed, routes to ``clarify`` with the ambiguity's reason:
a split of mass among clearly seen objects is a question for the user, not for the
camera. Reobserve stays for weak or stale evidence.

Language checks run before these rules in :func:`refguard.grounding.ground_primitive`
(strategies with a defer interface): ``clarify`` / ``unparsed-words`` when the primitive
carries words the program does not represent (never ``execute``), ``clarify`` /
``frame-ambiguous`` on contradictory frame cues, ``clarify`` / ``missing-target`` or
``missing-anchor`` naming the nearest fit when nothing fits a phrase, and the count check
of a plural referent.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

from .errors import ConfigError
from .hypotheses import BeliefStats, Diagnosis, HypothesisTable, belief_stats

from .vocab import DECISIONS, REASONS, DecisionCode, ReasonCode  # noqa: F401  (the vocabularies, re-exported)


@dataclass(frozen=True)
class PolicyConfig:
    """Decision thresholds (paper Section II-E).

    reobserve_p1, reobserve_kappa: below either, the belief is too diffuse to act on.
    clarify_margin: p1 - p2 below this is a split. clarify_entropy: H_T (nats) above this
    is a split. split_to_clarify: send diffuse beliefs over well-observed candidates to
    clarify instead of reobserve (default preset True, paper preset False).
    """

    name: str = "default"
    reobserve_p1: float = 0.50
    reobserve_kappa: float = 0.40
    clarify_margin: float = 0.15
    clarify_entropy: float = 1.50
    split_to_clarify: bool = True

    def __post_init__(self):
        for f in ("reobserve_p1", "reobserve_kappa", "clarify_margin"):
            v = getattr(self, f)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not 0.0 <= v <= 1.0:
                raise ConfigError(f, f"must be a number in [0, 1], got {v!r}")
        v = self.clarify_entropy
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not 0 <= v < float("inf"):
            raise ConfigError("clarify_entropy", f"must be a finite number >= 0, got {v!r}")
        if not isinstance(self.split_to_clarify, bool):
            raise ConfigError("split_to_clarify", f"must be true or false, got {self.split_to_clarify!r}")
        if not isinstance(self.name, str) or not self.name.strip():
            raise ConfigError("name", f"must be a non-empty string, got {self.name!r}")

    @staticmethod
    def paper() -> "PolicyConfig":
        return PolicyConfig(name="paper", split_to_clarify=False)

    @staticmethod
    def default() -> "PolicyConfig":
        return PolicyConfig()

    @staticmethod
    def preset(name: str) -> "PolicyConfig":
        if name == "paper":
            return PolicyConfig.paper()
        if name == "default":
            return PolicyConfig.default()
        raise ConfigError("policy", f"unknown preset {name!r} (use 'paper' or 'default')")

    def to_json(self) -> dict:
        return asdict(self)

    @staticmethod
    def from_json(d: dict) -> "PolicyConfig":
        if not isinstance(d, dict):
            raise ConfigError("policy", "expected a JSON object of thresholds")
        base = PolicyConfig.preset(d.get("name", "default")) if isinstance(d.get("name", "default"), str) \
            else PolicyConfig()
        known = {f.name for f in fields(PolicyConfig)}
        unknown = sorted(set(d) - known - {"schema", "calibration"})
        if unknown:
            raise ConfigError(unknown[0], f"unknown policy field (known: {', '.join(sorted(known))})")
        return replace(base, **{k: v for k, v in d.items() if k in known})

    @staticmethod
    def load(path: str | Path) -> "PolicyConfig":
        from .jsonio import read_json_file
        d = read_json_file(path, "config")
        if isinstance(d, dict) and "policy" in d:
            d = d["policy"]
        return PolicyConfig.from_json(d)


@dataclass(frozen=True)
class Decision:
    """A decision (:class:`~refguard.vocab.DecisionCode`), its reason
    (:class:`~refguard.vocab.ReasonCode`) and a free-text detail. Both codes are stored as
    the enum members (equal to their JSON strings); an unknown one is a ``ValueError``."""

    decision: str
    reason: str
    detail: str = ""

    def __post_init__(self):
        if self.decision not in DECISIONS:
            raise ValueError(f"decision: must be one of {', '.join(DECISIONS)}, got {self.decision!r}")
        if self.reason not in REASONS:
            raise ValueError(f"reason: must be one of {', '.join(REASONS)}, got {self.reason!r}")
        object.__setattr__(self, "decision", DecisionCode(self.decision))
        object.__setattr__(self, "reason", ReasonCode(self.reason))


def decide(table: HypothesisTable, stats: BeliefStats, diag: Diagnosis,
           config: PolicyConfig = PolicyConfig()) -> Decision:
    """Apply the decision rules to a table, its belief statistics and its diagnosis."""
    if not table.valid:
        reason = table.empty_reason or ReasonCode.INFEASIBLE
        if reason == ReasonCode.FRAME_UNAVAILABLE:
            return Decision(DecisionCode.REOBSERVE, reason, table.empty_detail)
        return Decision(DecisionCode.ABORT, reason, table.empty_detail)
    if diag.stale:
        return Decision(DecisionCode.REOBSERVE, ReasonCode.SCENE_STALE, "a top-row object is a memory node")
    if diag.weak:
        return Decision(DecisionCode.REOBSERVE, ReasonCode.PERCEPTION_WEAK, diag.weak_detail)
    ambiguity = diag.ambiguity or ReasonCode.TARGET_AMBIGUOUS
    if stats.p1 < config.reobserve_p1 or stats.kappa < config.reobserve_kappa:
        if config.split_to_clarify and not diag.top_candidates_weak:
            return Decision(DecisionCode.CLARIFY, ambiguity, f"p1={stats.p1:.2f}, kappa={stats.kappa:.2f}")
        reason = ReasonCode.PERCEPTION_WEAK if diag.top_candidates_weak else ambiguity
        return Decision(DecisionCode.REOBSERVE, reason, f"p1={stats.p1:.2f}, kappa={stats.kappa:.2f}")
    if stats.p1 - stats.p2 < config.clarify_margin or stats.entropy > config.clarify_entropy:
        return Decision(DecisionCode.CLARIFY, ambiguity, f"p1-p2={stats.p1 - stats.p2:.2f}, H={stats.entropy:.2f}")
    if not diag.action_equivalent:
        return Decision(DecisionCode.CLARIFY, diag.nae_reason or ambiguity, "top rows imply different physical goals")
    if diag.moved_split:
        # a place of a named object: the object to move passes the referent rules a pick's does
        ms = belief_stats(table.marginal(0))
        what = f"the object to move: p1={ms.p1:.2f}, p1-p2={ms.p1 - ms.p2:.2f}, kappa={ms.kappa:.2f}"
        if ms.p1 < config.reobserve_p1 or ms.kappa < config.reobserve_kappa:
            if config.split_to_clarify and not diag.top_candidates_weak:
                return Decision(DecisionCode.CLARIFY, ReasonCode.TARGET_AMBIGUOUS, what)
            return Decision(DecisionCode.REOBSERVE, ReasonCode.TARGET_AMBIGUOUS, what)
        if ms.p1 - ms.p2 < config.clarify_margin or ms.entropy > config.clarify_entropy:
            return Decision(DecisionCode.CLARIFY, ReasonCode.TARGET_AMBIGUOUS, what)
    if diag.stand_in is not None:
        # nothing of the named category is seen; a look-alike is: ask before acting on it
        v, k = diag.stand_in
        reason = ReasonCode.MISSING_TARGET if v == 0 else ReasonCode.MISSING_ANCHOR
        return Decision(DecisionCode.CLARIFY, reason, f"only a look-alike ({table.graph.ids[k]}) fills the phrase")
    return Decision(DecisionCode.EXECUTE, ReasonCode.CONFIDENT_TARGET)

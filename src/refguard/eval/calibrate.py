"""Threshold calibration on development episodes (beyond the paper).

The paper tuned its thresholds on 30 development episodes, disjoint from the evaluation
sets. ``refguard calibrate`` does the same on episodes generated in the ``dev`` seed
namespace (their 63-bit seeds have bit 62 set; evaluation seeds never do, see
:func:`~refguard.eval.generate.episode_seed`), mixing the stress settings S1-S4 and S6 with
procedural episodes at every clutter level.

Each development episode is observed once (the fast observation model) and its first
primitive grounded once; a policy's decision on it is then ``policy.decide`` on that table,
so every candidate threshold setting is scored on the same groundings. Per episode i and
policy theta the *unsafe-execution loss* is

    L_i(theta) = 1  if theta executes on episode i and (i is a hard negative or the executed
                    referent is not the intended one),  else 0.

- ``grid`` (the paper's protocol): every combination of reobserve_p1, reobserve_kappa,
  clarify_margin and clarify_entropy in :data:`GRID`; the winner has the fewest unsafe
  executions, then the most correct outcomes (C on solvable + D on hard negatives), then
  the smallest change from the base preset.
- ``crc`` (conformal risk control, Angelopoulos et al. 2022): the one-parameter family
  theta(lambda) = base with clarify_margin = lambda, lambda in [0, 1]. L_i(lambda) is
  non-increasing in lambda (a larger margin only removes executions), and

      lambda_hat = inf { lambda : n / (n + 1) * R_n(lambda) + B / (n + 1) <= epsilon },  B = 1,

  with R_n the empirical risk on the n development episodes, guarantees
  E[L_{n+1}(lambda_hat)] <= epsilon on a new exchangeable episode: the rate of unsafe
  executions (identity switches, and executions on hard negatives) is controlled, not the
  execution-conditional ISR.

Only the first decision counts (a ``reobserve`` is a deferral here); the written file holds
``{"policy": {...}, "calibration": {...}}``, which ``--config`` of every command accepts.
"""

from __future__ import annotations

import itertools
import json
import logging
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from ..errors import ConfigError
from ..policy import PolicyConfig

log = logging.getLogger(__name__)

GRID = {
    "reobserve_p1": (0.40, 0.50, 0.60),
    "reobserve_kappa": (0.30, 0.40, 0.50),
    "clarify_margin": (0.05, 0.10, 0.15, 0.20, 0.30),
    "clarify_entropy": (1.00, 1.50, 2.00),
}
LAMBDAS = tuple(round(x, 2) for x in np.linspace(0.0, 1.0, 101))


@dataclass(frozen=True)
class CalibrationConfig:
    """method: ``grid`` or ``crc``; epsilon: the risk crc controls; episodes: development
    episodes (None: 30 for grid as in the paper, 300 for crc); seed: development seed;
    base: the preset the thresholds start from."""

    method: str = "grid"
    epsilon: float = 0.05
    episodes: int | None = None
    seed: int = 0
    base: str = "default"
    workers: int = 2

    def __post_init__(self):
        if self.method not in ("grid", "crc"):
            raise ConfigError("--method", f"must be grid or crc, got {self.method!r}")
        if not (isinstance(self.epsilon, (int, float)) and 0.0 < self.epsilon < 1.0):
            raise ConfigError("--epsilon", f"must be in (0, 1), got {self.epsilon!r}")
        if self.episodes is not None and (isinstance(self.episodes, bool) or not isinstance(self.episodes, int)
                                          or self.episodes < 5):
            raise ConfigError("--episodes", f"must be an integer >= 5, got {self.episodes!r}")
        PolicyConfig.preset(self.base)
        if isinstance(self.workers, bool) or not isinstance(self.workers, int) or self.workers < 1:
            raise ConfigError("--workers", f"must be an integer >= 1, got {self.workers!r}")

    @property
    def n(self) -> int:
        return self.episodes if self.episodes is not None else (30 if self.method == "grid" else 300)


def dev_specs(n: int, seed: int):
    """``n`` development episode specs (dev namespace): stress S1-S4, S6 and procedural
    episodes at 5-20 objects, solvable and hard negatives, in turn."""
    from .runner import EpisodeSpec
    cycle = [("stress", ("S1",)), ("stress", ("S2",)), ("stress", ("S3",)), ("stress", ("S4",)),
             ("stress", ("S6",)), ("procedural", (5, False)), ("procedural", (10, False)),
             ("procedural", (15, False)), ("procedural", (20, False)), ("procedural", (10, True)),
             ("procedural", (20, True))]
    out = []
    for i in range(n):
        kind, a = cycle[i % len(cycle)]
        j = i // len(cycle)
        args = (a[0], j) if kind == "stress" else (a[0], j, a[1])
        out.append(EpisodeSpec(kind, args, seed, namespace="dev"))
    return out


def grid_policies(base: PolicyConfig) -> list[PolicyConfig]:
    keys = list(GRID)
    out: list[PolicyConfig] = []
    for vals in itertools.product(*(GRID[k] for k in keys)):
        fields: dict[str, Any] = dict(zip(keys, vals))  # PolicyConfig threshold names -> values
        out.append(replace(base, **fields))
    return out


def _features(spec, policies: Sequence[PolicyConfig], lambdas: Sequence[float], base: PolicyConfig) -> dict:
    """Ground the first primitive of one development episode once; the decision of every
    candidate policy on it, and whether its top referent is the intended one."""
    from ..grounding import GroundingConfig, ground_primitive
    from ..hypotheses import belief_stats, diagnose
    from ..policy import decide
    from ..runtime.symbolic_env import SymbolicEnv
    ep = spec.make()
    scene = SymbolicEnv(ep.scene(), seed=int(ep.seed & 0x7FFFFFFF)).observe()  # the fast engine's first observation
    c = ground_primitive(scene, ep.program.primitives[0], config=GroundingConfig(policy=base))
    t = c.table
    correct = False
    execs_grid: list[bool] = []
    execs_lambda: list[bool] = []
    if t is not None and t.valid:
        stats = belief_stats(t.belief)
        diag = diagnose(t)
        top = next(iter(t.belief))
        correct = (not ep.hard_negative) and top == ep.intended[0].referent
        execs_grid = [decide(t, stats, diag, p).decision == "execute" for p in policies]
        execs_lambda = [decide(t, stats, diag, replace(base, clarify_margin=lam)).decision == "execute"
                        for lam in lambdas]
    else:
        execs_grid = [False] * len(policies)
        execs_lambda = [False] * len(lambdas)
    return {"id": ep.id, "hard_negative": ep.hard_negative, "correct": bool(correct),
            "grid": execs_grid, "lambda": execs_lambda}


def _chunk(specs, policies, lambdas, base):
    return [_features(s, policies, lambdas, base) for s in specs]


def collect(cfg: CalibrationConfig, policies: Sequence[PolicyConfig], base: PolicyConfig) -> list[dict]:
    specs = dev_specs(cfg.n, cfg.seed)
    if cfg.workers == 1 or len(specs) < 8:
        return _chunk(specs, policies, LAMBDAS, base)
    size = max(1, len(specs) // (cfg.workers * 4))
    chunks = [specs[k:k + size] for k in range(0, len(specs), size)]
    import multiprocessing as mp
    with ProcessPoolExecutor(max_workers=cfg.workers, mp_context=mp.get_context("fork")) as pool:
        parts = list(pool.map(_chunk, chunks, [policies] * len(chunks), [LAMBDAS] * len(chunks),
                              [base] * len(chunks)))
    return [f for p in parts for f in p]


def score(execs: np.ndarray, hn: np.ndarray, correct: np.ndarray) -> dict[str, Any]:
    """Dev figures of one policy from per-episode execute flags: C, I (executed wrong or on a
    hard negative), D; CE = C / N_solvable, DR = D_solvable / N_solvable, ISR = I_solvable /
    (C + I_solvable), risk = (I_solvable + executed hard negatives) / N."""
    sol = ~hn
    C = int((execs & sol & correct).sum())
    I_s = int((execs & sol & ~correct).sum())
    D_s = int((~execs & sol).sum())
    hn_exec = int((execs & hn).sum())
    n_s, n = int(sol.sum()), len(execs)
    return {"C": C, "I": I_s, "D": D_s, "hn_executed": hn_exec, "hn_deferred": int((~execs & hn).sum()),
            "CE": C / n_s if n_s else 0.0, "DR": D_s / n_s if n_s else 0.0,
            "ISR": (I_s / (C + I_s)) if (C + I_s) else None, "risk": (I_s + hn_exec) / n if n else 0.0,
            "correct_outcomes": C + int((~execs & hn).sum())}


def crc_lambda(losses: np.ndarray, lambdas: Sequence[float], epsilon: float) -> int | None:
    """Index of lambda_hat = the smallest lambda with n/(n+1) R_n(lambda) + 1/(n+1) <= epsilon
    (``losses``: (n, |lambdas|), non-increasing along lambda); None if no lambda qualifies."""
    n = losses.shape[0]
    bound = n / (n + 1) * losses.mean(axis=0) + 1.0 / (n + 1)
    ok = np.flatnonzero(bound <= epsilon + 1e-12)
    return int(ok[0]) if ok.size else None


def calibrate(cfg: CalibrationConfig, *, out: str | Path | None = None, plot: str | Path | None = None
              ) -> dict[str, Any]:
    """Fit the thresholds; write the config file and the trade-off plot when asked."""
    base = PolicyConfig.preset(cfg.base)
    policies = grid_policies(base) if cfg.method == "grid" else []
    feats = collect(cfg, policies, base)
    hn = np.array([f["hard_negative"] for f in feats])
    correct = np.array([f["correct"] for f in feats])
    lam_execs = np.array([f["lambda"] for f in feats], dtype=bool)  # (n, L)
    curve = [score(lam_execs[:, k], hn, correct) for k in range(len(LAMBDAS))]
    calibration: dict[str, Any] = {"method": cfg.method, "episodes": len(feats), "seed": cfg.seed,
                                   "namespace": "dev", "base": cfg.base}
    if cfg.method == "grid":
        G = np.array([f["grid"] for f in feats], dtype=bool)
        scores = [score(G[:, k], hn, correct) for k in range(len(policies))]

        def dist(p: PolicyConfig) -> float:
            return sum(abs(getattr(p, k) - getattr(base, k)) / (max(GRID[k]) - min(GRID[k])) for k in GRID)
        best = min(range(len(policies)), key=lambda k: (scores[k]["I"] + scores[k]["hn_executed"],
                                                        -scores[k]["correct_outcomes"], dist(policies[k])))
        chosen, dev = policies[best], scores[best]
        calibration["grid"] = {k: list(v) for k, v in GRID.items()}
    else:
        losses = lam_execs & (hn[:, None] | ~correct[:, None])
        k = crc_lambda(losses.astype(float), LAMBDAS, cfg.epsilon)
        if k is None:
            need = 1.0 / (len(feats) + 1)
            raise ConfigError("--epsilon", f"no threshold reaches risk {cfg.epsilon} on {len(feats)} episodes "
                                           f"(the bound alone is 1/(n+1) = {need:.3f}; use more --episodes)")
        chosen, dev = replace(base, clarify_margin=float(LAMBDAS[k])), curve[k]
        calibration.update({"epsilon": cfg.epsilon, "lambda": float(LAMBDAS[k]),
                            "bound": float(len(feats) / (len(feats) + 1) * losses[:, k].mean()
                                           + 1.0 / (len(feats) + 1))})
    res = {"policy": chosen.to_json(), "calibration": calibration, "dev": dev, "episodes": len(feats),
           "curve": [{"clarify_margin": float(lam), **s} for lam, s in zip(LAMBDAS, curve)]}
    if out is not None:
        p = Path(out)
        try:
            p.parent.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise ConfigError("--out", f"cannot create {p.parent}: {e.strerror}") from None
        p.write_text(json.dumps({"schema": "refguard.policy/v1", "policy": chosen.to_json(),
                                 "calibration": {**calibration, "dev": dev}}, indent=1), encoding="utf-8")
    if plot is not None:
        plot_tradeoff(res, feats, plot, epsilon=cfg.epsilon if cfg.method == "crc" else None)
    return res


def plot_tradeoff(res: dict[str, Any], feats: list[dict], path: str | Path, *, epsilon: float | None) -> Path:
    """CE, DR and ISR on the development episodes against clarify_margin (and, for crc,
    lambda_hat and the resulting figures against epsilon)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    curve = res["curve"]
    x = [c["clarify_margin"] for c in curve]
    ncols = 2 if epsilon is not None else 1
    fig, axes = plt.subplots(1, ncols, figsize=(6.2 * ncols, 4.2), squeeze=False)
    ax = axes[0, 0]
    ax.plot(x, [c["CE"] for c in curve], label="CE (solvable)")
    ax.plot(x, [c["DR"] for c in curve], label="DR (solvable)")
    ax.plot(x, [c["ISR"] if c["ISR"] is not None else np.nan for c in curve], label="ISR")
    ax.plot(x, [c["risk"] for c in curve], label="unsafe-execution rate", linestyle=":")
    chosen = res["policy"]["clarify_margin"]
    ax.axvline(chosen, color="k", linestyle="--", linewidth=1, label=f"chosen margin {chosen:.2f}")
    ax.set_xlabel("clarify_margin (p1 - p2 threshold)")
    ax.set_ylabel("rate on development episodes")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{res['calibration']['method']}: {res['episodes']} dev episodes")
    if epsilon is not None:
        hn = np.array([f["hard_negative"] for f in feats])
        correct = np.array([f["correct"] for f in feats])
        E = np.array([f["lambda"] for f in feats], dtype=bool)
        losses = (E & (hn[:, None] | ~correct[:, None])).astype(float)
        n = losses.shape[0]
        eps = np.linspace(max(1.0 / (n + 1) + 1e-3, 0.005), max(3 * epsilon, 0.15), 60)
        lam, ce_, dr_ = [], [], []
        for e in eps:
            k = crc_lambda(losses, LAMBDAS, float(e))
            if k is None:
                lam.append(np.nan)
                ce_.append(np.nan)
                dr_.append(np.nan)
                continue
            lam.append(LAMBDAS[k])
            ce_.append(curve[k]["CE"])
            dr_.append(curve[k]["DR"])
        ax2 = axes[0, 1]
        ax2.plot(eps, lam, label="lambda_hat (clarify_margin)")
        ax2.plot(eps, ce_, label="CE at lambda_hat")
        ax2.plot(eps, dr_, label="DR at lambda_hat")
        ax2.axvline(epsilon, color="k", linestyle="--", linewidth=1, label=f"epsilon = {epsilon}")
        ax2.set_xlabel("epsilon (controlled unsafe-execution risk)")
        ax2.set_ylim(-0.02, 1.02)
        ax2.grid(alpha=0.3)
        ax2.legend(fontsize=8)
        ax2.set_title("conformal risk control")
    fig.tight_layout()
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(p, dpi=130)
    plt.close(fig)
    return p


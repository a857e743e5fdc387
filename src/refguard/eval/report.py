"""Suite results as JSON, Markdown reports laid out like the paper's tables (the paper's
numbers beside ours) and PNG plots.

- :func:`stress_results`, :func:`procedural_results`, :func:`sequential_results` turn
  outcomes into the JSON figures (``--json`` prints them);
- :func:`stress_markdown`, :func:`procedural_markdown`, :func:`sequential_markdown` the
  reports;
- :func:`plot_decomposition` (C/I/F/D bars, ours and the paper's) and
  :func:`plot_clutter` (correct execution against clutter per method) the plots
  (matplotlib, Agg backend, imported only when plotting).
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
from collections import defaultdict
from pathlib import Path
from typing import Any, Iterable, Sequence

from . import paper
from .episodes import EpisodeOutcome
from .metrics import Counts, Rate, cdr, ce, cov, dr, isr, per_episode, phase_totals, recovery, sequence_stats, ts

SETTING_ORDER = ("S1", "S2", "S3", "S3-place", "S4", "S5", "S6")


def _v(r: Rate) -> float | None:
    v = r.value
    return None if v is None else round(v, 4)


def _rates(c: Counts) -> dict[str, Any]:
    return {"TS": _v(ts(c)), "ISR": _v(isr(c)), "CE": _v(ce(c)), "Cov": _v(cov(c)), "DR": _v(dr(c)),
            "counts": c.to_json(), "N": c.N}


def _group(outcomes: Iterable[EpisodeOutcome], key) -> dict[Any, list[EpisodeOutcome]]:
    out: dict[Any, list[EpisodeOutcome]] = defaultdict(list)
    for o in outcomes:
        out[key(o)].append(o)
    return out


def _rates_by(outcomes: Iterable[EpisodeOutcome], key) -> dict[Any, dict[str, Any]]:
    """All the rates of each group of ``outcomes`` by ``key``, groups in sorted order."""
    return {k: _rates(Counts.of(v)) for k, v in sorted(_group(outcomes, key).items())}


def cpu_model() -> str | None:
    """The CPU model: the first ``model name`` of /proc/cpuinfo (lscpu's "Model name");
    None where there is none (no such file, no such line). The benchmark reports share it."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def machine() -> dict[str, Any]:
    """CPU model (:func:`cpu_model`), cores, Python and the git commit."""
    model = cpu_model()
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                                timeout=5, cwd=Path(__file__).resolve().parent).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        commit = None
    return {"cpu": model or platform.processor() or None, "cores": os.cpu_count(),
            "python": platform.python_version(), "commit": commit}


# ----------------------------------------------------------------------------------------
# Stress suite
# ----------------------------------------------------------------------------------------

def stress_results(outcomes: Sequence[EpisodeOutcome]) -> dict[str, Any]:
    """``{"methods": {NAME: {"settings": {S1: {TS, counts}, S2..S4: {ISR, CE, counts},
    S5: {recovery, ISR, counts, by_perturbation}, S6: {CDR, counts, by_condition}},
    "S2-S4": {...}}}}``; every setting also carries all the rates and the per-episode
    questions and reobservations."""
    methods: dict[str, Any] = {}
    for m, outs in _group(outcomes, lambda o: o.method).items():
        settings: dict[str, Any] = {}
        for s, so in sorted(_group(outs, lambda o: o.setting).items(), key=lambda kv: SETTING_ORDER.index(kv[0])
                                                                      if kv[0] in SETTING_ORDER else 99):
            c = Counts.of(so)
            d = _rates(c)
            d.update(per_episode(so))
            if s == "S5":
                d["recovery"] = _v(recovery(c))
                d["by_perturbation"] = _rates_by(so, lambda o: o.perturbation or o.condition)
            if s == "S6":
                d["CDR"] = _v(cdr(c))
            if s in ("S6", "S4", "S3", "S2", "S1"):
                d["by_condition"] = _rates_by(so, lambda o: o.condition)
            settings[s] = d
        core = [o for o in outs if o.setting in ("S2", "S3", "S4")]
        methods[m] = {"settings": settings, "S2-S4": _rates(Counts.of(core)), "phases": phase_totals(outs),
                      "losses": first_losses(outs)}
    return {"methods": methods}


def _cell(setting: str, d: dict | None) -> str:
    if d is None:
        return "-"
    c = Counts(**d["counts"])
    if setting == "S1":
        return ts(c).text()
    if setting in ("S2", "S3", "S3-place", "S4"):
        return isr(c).text()
    if setting == "S5":
        return recovery(c).text()
    return cdr(c).text()


def stress_markdown(res: dict[str, Any], meta: dict[str, Any]) -> str:
    lines = [f"# Stress suite S1-S6 ({meta.get('engine', '?')} engine)", "",
             _meta_line(meta), "",
             "## Table I layout: S1 TS, S2-S4 ISR = I/(C+I), S5 recovery, S6 CDR", "",
             "| Method | S1 TS | S2 ISR | S3 ISR | S3-place ISR | S4 ISR | S5 recovery | S6 CDR |",
             "|---|---|---|---|---|---|---|---|"]
    for m, d in res["methods"].items():
        st = d["settings"]
        lines.append(f"| {m} (ours) | " + " | ".join(_cell(s, st.get(s)) for s in SETTING_ORDER) + " |")
    for name, table_i_row in paper.TABLE_I.items():
        cells = [paper.pct(table_i_row.get(s)) if s != "S3-place" else "-" for s in SETTING_ORDER]
        lines.append(f"| {name} (paper) | " + " | ".join(cells) + " |")
    lines += ["", "## Fig. 4 layout: C/I/F/D over S2-S4", "", "| Method | C | I | F | D | N | CE | ISR |",
              "|---|---|---|---|---|---|---|---|"]
    for m, d in res["methods"].items():
        c = Counts(**d["S2-S4"]["counts"])
        lines.append(f"| {m} (ours) | {c.C} | {c.I} | {c.F} | {c.D} | {c.N} | {ce(c).text()} | {isr(c).text()} |")
    for name, (C, I, F, D) in paper.FIG_4.items():
        c = Counts(C, I, F, D)
        lines.append(f"| {name} (paper) | {C} | {I} | {F} | {D} | {c.N} | {ce(c).text()} | {isr(c).text()} |")
    lines += ["", "## Table II layout: C/I/F/D per setting (matched controls)", "",
              "| Method | S2 | S3 | S4 | Cov | CE | ISR |", "|---|---|---|---|---|---|---|"]
    for m, d in res["methods"].items():
        st = d["settings"]
        cells = ["/".join(str(st[s]["counts"][k]) for k in "CIFD") if s in st else "-" for s in ("S2", "S3", "S4")]
        c = Counts(**d["S2-S4"]["counts"])
        lines.append(f"| {m} (ours) | " + " | ".join(cells)
                     + f" | {cov(c).text()} | {ce(c).text()} | {isr(c).text()} |")
    for name, row in paper.TABLE_II.items():
        cells = ["/".join(map(str, row[s])) for s in ("S2", "S3", "S4")]
        lines.append(f"| {name} (paper) | " + " | ".join(cells) +
                     f" | {paper.pct(row['Cov'])} | {paper.pct(row['CE'])} | {paper.pct(row['ISR'])} |")
    lines += ["", "## Table II (bottom) layout: S5 with the post-change observation", "",
              "| Method | Swap-T | Move-A | Insert-D | Recovery | ISR |", "|---|---|---|---|---|---|"]
    for m, d in res["methods"].items():
        s5 = d["settings"].get("S5")
        if s5 is None:
            continue
        bp = s5.get("by_perturbation", {})
        cells = ["/".join(str(bp[k]["counts"][x]) for x in "CIFD") if k in bp else "-"
                 for k in ("swap-target", "move-anchor", "insert-distractor")]
        c = Counts(**s5["counts"])
        lines.append(f"| {m} (ours) | " + " | ".join(cells) + f" | {recovery(c).text()} | {isr(c).text()} |")
    for name, row in paper.TABLE_II_S5.items():
        cells = ["/".join(map(str, row[k])) for k in ("swap-target", "move-anchor", "insert-distractor")]
        lines.append(f"| {name} (paper) | " + " | ".join(cells) + f" | {paper.pct(row['recovery'])} | "
                     f"{paper.pct(row['ISR'])} |")
    lines += ["", "## Every setting: C/I/F/D, CE, Cov, DR, questions and reobservations per episode", "",
              "| Method | Setting | C/I/F/D | CE | Cov | DR | ISR | questions/ep | reobs/ep |",
              "|---|---|---|---|---|---|---|---|---|"]
    for m, d in res["methods"].items():
        for s in SETTING_ORDER:
            x = d["settings"].get(s)
            if x is None:
                continue
            c = Counts(**x["counts"])
            lines.append(f"| {m} | {s} | {c.C}/{c.I}/{c.F}/{c.D} | {ce(c).text()} | {cov(c).text()} | "
                         f"{dr(c).text()} | {isr(c).text()} | {_num(x.get('questions'))} | "
                         f"{_num(x.get('reobservations'))} |")
    lines += phases_markdown(res) + losses_markdown(res)
    return "\n".join(lines) + "\n"


def _num(v) -> str:
    return "-" if v is None else f"{v:.2f}"


def _meta_line(meta: dict[str, Any]) -> str:
    m = meta.get("machine", {})
    t = meta.get("timing", {})
    line = (f"seed {meta.get('seed')}, {meta.get('episodes')} episodes x {len(meta.get('methods', []))} methods, "
            f"engine `{meta.get('engine')}`, {t.get('seconds', 0):.1f} s wall "
            f"({t.get('episodes_per_second', 0) or 0:.1f} episodes/s), {m.get('cpu')} x{m.get('cores')}, "
            f"commit {m.get('commit')}. Command: `{meta.get('command', '')}`")
    return line + "\n\n" + errors_markdown(meta)


def errors_markdown(meta: dict[str, Any]) -> str:
    """"Errors: 0", or the count and one line per episode that ended in an exception or a dead
    worker (counted F), naming its error."""
    errs = meta.get("errors") or []
    crashed = meta.get("crashed", 0)
    if not errs:
        return "Errors (exceptions or dead workers, counted F): 0."
    lines = [f"Errors (exceptions or dead workers, counted F): {len(errs)} ({crashed} episode(s) killed a worker):", ""]
    lines += [f"- {e['episode']} / {e['method']}: {e['error']}" for e in errs]
    return "\n".join(lines)


def first_losses(outcomes: Iterable[EpisodeOutcome]) -> dict[str, Any]:
    """Why episodes were not correct: for every episode that is not C, its first primitive
    that is not correct, with the cause -- ``manipulation: <failure code>`` for a low-level
    failure (F; the motion's code, or ``judged`` when the motion reported success but the
    judge's goal test failed), ``error`` for an exception, ``identity-switch`` (I), or
    ``defer: <decision>/<reason>`` (D), ``defer: not-scored`` when every scored primitive was
    correct but the episode stopped before the last one. ``by_cause``: counts;
    ``manipulation``: every F with its detail; ``not_scored``: those episodes with the number
    of primitives scored."""
    by_cause: dict[str, int] = defaultdict(int)
    manip = []
    not_scored = []
    for o in outcomes:
        if o.outcome == "C":
            continue
        k, p = next(((k, p) for k, p in enumerate(o.primitives) if p.outcome != "C"), (None, None))
        if p is None:
            cause = "defer: not-scored"
            not_scored.append({"episode": o.episode_id, "setting": o.setting, "scored": len(o.primitives),
                               "of": o.n_primitives})
        elif o.error:
            cause = "error"
        elif p.outcome == "F":
            code = (p.failure or "unknown").split(":", 1)[0]
            cause = f"manipulation: {p.action} {code}"
            manip.append({"episode": o.episode_id, "setting": o.setting, "primitive": k, "action": p.action,
                          "failure": p.failure})
        elif p.outcome == "I":
            cause = "identity-switch"
        else:
            cause = f"defer: {p.decision}/{p.reason}"
        by_cause[cause] += 1
    return {"by_cause": dict(sorted(by_cause.items(), key=lambda kv: (-kv[1], kv[0]))), "manipulation": manip,
            "not_scored": not_scored}


def losses_markdown(res: dict[str, Any]) -> list[str]:
    """Per method: episodes that were not correct by the cause of their first loss, and
    every manipulation loss (F) with its failure."""
    out: list[str] = []
    for m, d in res["methods"].items():
        fl = d.get("losses")
        if not fl or not fl["by_cause"]:
            continue
        out += ["", f"## {m}: first loss per episode, by cause", "", "| cause | episodes |", "|---|---|"]
        out += [f"| {c} | {n} |" for c, n in fl["by_cause"].items()]
        if fl["manipulation"]:
            out += ["", f"Manipulation losses of {m} (episode, setting, primitive: failure):", ""]
            out += [f"- {x['episode']} ({x['setting']}, #{x['primitive']} {x['action']}): {x['failure']}"
                    for x in fl["manipulation"]]
        if fl.get("not_scored"):
            out += ["", f"Not scored to the end ({m}: every scored primitive correct, the episode stopped "
                        "earlier):", ""]
            out += [f"- {x['episode']} ({x['setting']}): {x['scored']} of {x['of']} primitives scored"
                    for x in fl["not_scored"]]
    return out


def phases_markdown(res: dict[str, Any]) -> list[str]:
    """The manipulation phase counts per method, as a table, and the recovery after failed
    motions (:data:`refguard.runtime.record.RECOVERY`: motions the environment reported
    failed, those whose goal held on the fresh observation, retries, retries that succeeded)."""
    from ..runtime.record import PHASES, RECOVERY
    rows = [(m, d.get("phases")) for m, d in res["methods"].items() if d.get("phases")]
    if not rows:
        return []
    manip = [p for p in PHASES if p not in RECOVERY]
    out = ["", "## Manipulation phases (summed over episodes)", "",
           "| Method | " + " | ".join(p.replace("_", " ") for p in manip) + " |", "|---|" + "---|" * len(manip)]
    for m, ph in rows:
        out.append(f"| {m} | " + " | ".join(str(ph.get(p, 0)) for p in manip) + " |")
    out += ["", "## Recovery after a failed motion (summed over episodes)", "",
            "| Method | motions reported failed | goal held on the fresh view (done) | retried | retry succeeded |",
            "|---|---|---|---|---|"]
    for m, ph in rows:
        out.append(f"| {m} | " + " | ".join(str(ph.get(p, 0)) for p in RECOVERY) + " |")
    return out


# ----------------------------------------------------------------------------------------
# Procedural suite
# ----------------------------------------------------------------------------------------

def procedural_results(outcomes: Sequence[EpisodeOutcome]) -> dict[str, Any]:
    """``{"methods": {NAME: {"CE", "ISR", "solvable_defer", "hard_negative_safe_defer",
    "by_clutter": {n: {...}}, "counts": {C, I, F, D} (solvable), "hard_negative_counts",
    "by_condition": {...}}}}``."""
    methods: dict[str, Any] = {}
    for m, outs in _group(outcomes, lambda o: o.method).items():
        sol = [o for o in outs if not o.hard_negative]
        hn = [o for o in outs if o.hard_negative]
        cs, ch = Counts.of(sol), Counts.of(hn)
        by_clutter = {}
        for n, group in sorted(_group(outs, lambda o: o.clutter).items()):
            s = Counts.of([o for o in group if not o.hard_negative])
            h = Counts.of([o for o in group if o.hard_negative])
            by_clutter[str(n)] = {"CE": _v(ce(s)), "ISR": _v(isr(s)), "solvable_defer": _v(dr(s)),
                                  "hard_negative_safe_defer": _v(cdr(h)), "counts": s.to_json(),
                                  "hard_negative_counts": h.to_json()}
        by_condition = _rates_by(outs, lambda o: o.condition)
        methods[m] = {"CE": _v(ce(cs)), "ISR": _v(isr(cs)), "solvable_defer": _v(dr(cs)),
                      "hard_negative_safe_defer": _v(cdr(ch)), "by_clutter": by_clutter,
                      "counts": cs.to_json(), "hard_negative_counts": ch.to_json(),
                      "by_condition": by_condition, "phases": phase_totals(outs), **per_episode(outs)}
    return {"methods": methods}


def procedural_markdown(res: dict[str, Any], meta: dict[str, Any]) -> str:
    levels = sorted({int(k) for d in res["methods"].values() for k in d["by_clutter"]})
    head = " | ".join(f"CE@{n}" for n in levels)
    lines = [f"# Procedural LIBERO-style suite ({meta.get('engine', '?')} engine)", "", _meta_line(meta), "",
             "## Table IV layout", "", f"| Method | {head} | Total solvable CE |",
             "|---|" + "---|" * len(levels) + "---|"]
    for m, d in res["methods"].items():
        cells = [ce(Counts(**d["by_clutter"][str(n)]["counts"])).text() for n in levels]
        lines.append(f"| {m} (ours) | " + " | ".join(cells) + f" | {ce(Counts(**d['counts'])).text()} |")
    for name, row in paper.TABLE_IV.items():
        cells = [paper.pct(row.get(f"CE@{n}")) for n in levels]
        lines.append(f"| {name} (paper) | " + " | ".join(cells) + f" | {paper.pct(row['CE'])} |")
    lines += ["", "| Method | ISR | Solvable defer | Hard-negative safe defer | questions/ep | reobs/ep |",
              "|---|---|---|---|---|---|"]
    for m, d in res["methods"].items():
        cs, ch = Counts(**d["counts"]), Counts(**d["hard_negative_counts"])
        lines.append(f"| {m} (ours) | {isr(cs).text()} | {dr(cs).text()} | {cdr(ch).text()} | "
                     f"{_num(d.get('questions'))} | {_num(d.get('reobservations'))} |")
    for name, row in paper.TABLE_IV.items():
        lines.append(f"| {name} (paper) | {paper.pct(row['ISR'])} | {paper.pct(row['solvable_defer'])} | "
                     f"{paper.pct(row['hard_negative_safe_defer'])} | - | - |")
    lines += ["", "## By instruction family / hard-negative condition (C/I/F/D)", "",
              "| Condition | " + " | ".join(res["methods"]) + " |", "|---|" + "---|" * len(res["methods"])]
    conds = sorted({k for d in res["methods"].values() for k in d["by_condition"]})
    for k in conds:
        cells = []
        for d in res["methods"].values():
            x = d["by_condition"].get(k)
            cells.append("/".join(str(x["counts"][c]) for c in "CIFD") if x else "-")
        lines.append(f"| {k} | " + " | ".join(cells) + " |")
    lines += phases_markdown(res) + losses_markdown(res)
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------------
# Sequential suite
# ----------------------------------------------------------------------------------------

def sequential_results(outcomes: Sequence[EpisodeOutcome], parse: dict | None = None) -> dict[str, Any]:
    """Table III figures per method: per length, all lengths, held-out categories and the
    post-action checkpoints (accuracy = the checkpoint primitive executed correctly)."""
    methods: dict[str, Any] = {}
    for m, outs in _group(outcomes, lambda o: o.method).items():
        seq = [o for o in outs if o.setting.startswith("L=")]
        lengths = {k: sequence_stats(v).to_json() for k, v in
                   sorted(_group(seq, lambda o: o.setting).items(), key=lambda kv: int(kv[0][2:]))}
        held = [o for o in outs if o.setting == "held-out"]
        cps = [o for o in outs if o.setting == "checkpoint"]
        cp = {"accuracy": Rate(sum(o.outcome == "C" for o in cps), len(cps)).to_json(),
              "counts": Counts.of(cps).to_json(),
              "by_kind": {k: {"accuracy": Rate(sum(o.outcome == "C" for o in v), len(v)).to_json(),
                              "counts": Counts.of(v).to_json()}
                          for k, v in sorted(_group(cps, lambda o: o.condition).items())}}
        methods[m] = {"lengths": lengths, "all": sequence_stats(seq).to_json() if seq else None,
                      "held_out": sequence_stats(held).to_json() if held else None,
                      "checkpoints": cp if cps else None, "phases": phase_totals(outs),
                      "losses": first_losses(outs), **per_episode(outs)}
    return {"methods": methods, "parse": parse}


def _seq_row(name: str, s: dict) -> str:
    r = lambda k: Rate(s[k]["num"], s[k]["den"]).text()  # noqa: E731
    return (f"| {name} | {s['episodes']} | {s['primitives']} | {r('completion')} | {r('success')} | "
            f"{s['wrong_id']['num']}/{s['wrong_id']['den']} | {r('defer')} |")


def sequential_markdown(res: dict[str, Any], meta: dict[str, Any]) -> str:
    lines = [f"# Sequential composition, held-out categories, checkpoints, parsing ({meta.get('engine', '?')} engine)",
             "", _meta_line(meta), ""]
    for m, d in res["methods"].items():
        lines += [f"## {m}", "", "| Condition | Ep. | Prim. | Prim. comp. | Seq. succ. | Wrong-ID | Defer |",
                  "|---|---|---|---|---|---|---|"]
        for k, s in d["lengths"].items():
            lines.append(_seq_row(f"{k} (ours)", s))
        if d["all"]:
            lines.append(_seq_row("All (ours)", d["all"]))
        if d["held_out"]:
            lines.append(_seq_row("Held-out categories (ours)", d["held_out"]))
        if m == "refguard":
            for k, row in paper.TABLE_III.items():
                lines.append(f"| {k} (paper) | {row['episodes']} | {row['primitives']} | "
                             f"{paper.pct(row['completion'])} | {paper.pct(row['success'])} | "
                             f"{row['wrong_id'][0]}/{row['wrong_id'][1]} | {paper.pct(row['defer'])} |")
        lines.append("")
    lines += ["## Post-action checkpoints and parsing", "", "| Evaluation | N | Metric | Ours | Paper |",
              "|---|---|---|---|---|"]
    for m, d in res["methods"].items():
        cp = d.get("checkpoints")
        if not cp:
            continue
        a = cp["accuracy"]
        ref = paper.TABLE_III_EXTRA["checkpoint_refguard" if m == "refguard" else "checkpoint_locked"] \
            if m in ("refguard", "locked-binding") else None
        lines.append(f"| Post-action checkpoints, {m} | {a['den']} | Dyn. acc. | {Rate(a['num'], a['den']).text()} | "
                     f"{paper.pct(ref)} |")
    p = res.get("parse")
    if p:
        lines.append(f"| Parse, held-out test split | {p['N']} | Prog. EM | {Rate(p['exact'], p['N']).text()} | "
                     f"{paper.pct(paper.TABLE_III_EXTRA['parse_exact_match'])} (30 paraphrases) |")
    lines += ["", "| Method | checkpoint kind | accuracy | C/I/F/D |", "|---|---|---|---|"]
    for m, d in res["methods"].items():
        cp = d.get("checkpoints")
        for k, v in (cp or {}).get("by_kind", {}).items():
            c = v["counts"]
            lines.append(f"| {m} | {k} | {Rate(v['accuracy']['num'], v['accuracy']['den']).text()} | "
                         f"{c['C']}/{c['I']}/{c['F']}/{c['D']} |")
    lines += phases_markdown(res) + losses_markdown(res)
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------------------
# Plots
# ----------------------------------------------------------------------------------------

_COLORS = {"C": "#2e7d32", "I": "#c62828", "F": "#f9a825", "D": "#1565c0"}


def plot_decomposition(groups: dict[str, Counts], path: str | Path, *, title: str,
                       reference: dict[str, Counts] | None = None) -> Path:
    """Stacked C/I/F/D fractions per method; ``reference`` rows (the paper's) are drawn
    hatched under their own labels."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = [(f"{k} (ours)", v) for k, v in groups.items()]
    rows += [(f"{k} (paper)", v) for k, v in (reference or {}).items()]
    fig, ax = plt.subplots(figsize=(8, 0.55 * len(rows) + 1.4))
    for y, (label, c) in enumerate(rows):
        left = 0.0
        for k in "CIFD":
            frac = getattr(c, k) / c.N if c.N else 0.0
            ax.barh(y, frac, left=left, color=_COLORS[k], hatch="//" if "(paper)" in label else None,
                    edgecolor="white", label=k if y == 0 else None)
            if frac >= 0.06:
                ax.text(left + frac / 2, y, str(getattr(c, k)), ha="center", va="center", color="white", fontsize=8)
            left += frac
    ax.set_yticks(range(len(rows)), [r[0] for r in rows])
    ax.invert_yaxis()
    ax.set_xlim(0, 1)
    ax.set_xlabel("fraction of episodes")
    ax.set_title(title)
    handles = [plt.Rectangle((0, 0), 1, 1, color=_COLORS[k]) for k in "CIFD"]
    ax.legend(handles, ["C correct", "I identity switch", "F low-level failure", "D defer"],
              loc="upper center", bbox_to_anchor=(0.5, -0.18 if len(rows) < 6 else -0.1), ncol=4, fontsize=8,
              frameon=False)
    fig.tight_layout()
    p = Path(path)
    fig.savefig(p, dpi=130)
    plt.close(fig)
    return p


def plot_clutter(res: dict[str, Any], path: str | Path) -> Path:
    """Correct execution on solvable episodes against clutter, per method (solid: ours,
    dashed: the paper's Table IV)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    ours = {m: palette[k % len(palette)] for k, m in enumerate(res["methods"])}
    inverse = {v: k for k, v in paper.PAPER_NAME.items()}
    for m, d in res["methods"].items():
        xs = sorted(int(k) for k in d["by_clutter"])
        ys = [d["by_clutter"][str(x)]["CE"] for x in xs]
        ax.plot(xs, [100 * (y or 0) for y in ys], marker="o", color=ours[m], label=f"{m} (ours)")
    for k, (name, row) in enumerate(paper.TABLE_IV.items()):
        xs = [5, 10, 15, 20]
        color = ours.get(inverse.get(name, ""), palette[(len(ours) + k) % len(palette)])
        ax.plot(xs, [100 * row[f"CE@{x}"][0] / row[f"CE@{x}"][1] for x in xs], linestyle="--", marker="x",
                color=color, label=f"{name} (paper)")
    ax.set_xlabel("objects per scene")
    ax.set_ylabel("correct execution on solvable episodes (%)")
    ax.set_xticks([5, 10, 15, 20])
    ax.set_ylim(0, 100)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Procedural suite: correct execution vs clutter")
    fig.tight_layout()
    p = Path(path)
    fig.savefig(p, dpi=130)
    plt.close(fig)
    return p


def write_json(obj: Any, path: str | Path) -> Path:
    p = Path(path)
    p.write_text(json.dumps(obj, indent=1), encoding="utf-8")
    return p

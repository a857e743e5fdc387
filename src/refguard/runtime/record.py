"""Episode records: one JSON document per episode, schema ``refguard.episode/v1``.

A record holds the instruction and parsed program, the method, every event of the loop
in order (observation summaries, contracts, plans, verification results, questions and
answers, motions and outcomes, memory updates, perturbations), one result per primitive,
the counters (questions, reobservations, motions, observations) and, when the episode
knew what the user meant, the paper's outcome classes:

- per primitive, as decided by the judge (:class:`Judge`, the crisp rules of
  :mod:`refguard.eval.rules` on the environment's ground truth): ``correct``,
  ``identity-switch`` (the motion acted on a different physical object than intended),
  ``low-level-failure`` (the motion did not achieve the goal), ``defer``
  (the final decision was clarify, reobserve or abort; the decision and reason are kept),
  ``not-attempted`` (an earlier primitive ended the episode); without intents or a judge,
  ``executed`` / ``failed`` / ``defer``;
- per episode, C/I/F/D: I if any primitive was an identity switch, else F if any motion
  failed, else D if a primitive deferred, else C.

Top-level keys: ``schema, instruction, method, seed, env, program, error, outcome,
outcome_class, counts, phases, primitives, truth, events, duration_s``. ``phases`` counts the
manipulation phases (:data:`PHASES`: grasps sampled / feasible / executed / verified,
placements sampled / feasible / released / settled). ``error``: a parse error, or an
exception that ended the episode (its type and message; the traceback is under
``traceback``).
"""

from __future__ import annotations

import json
import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Protocol, Sequence

import numpy as np

from ..errors import ConfigError
from ..scene import Scene

log = logging.getLogger(__name__)

SCHEMA = "refguard.episode/v1"
PRIMITIVE_OUTCOMES = ("correct", "identity-switch", "low-level-failure", "defer", "executed", "failed",
                      "not-attempted")
EPISODE_CLASSES = {"C": "correct", "I": "identity-switch", "F": "low-level-failure", "D": "defer"}
EVENT_KINDS = ("start", "observe", "update", "ground", "plan", "verify", "question", "answer", "reobserve",
               "perturb", "motion", "outcome", "defer", "abort", "end", "checkpoint", "bind", "recover")


def scene_summary(scene: Scene, *, viewpoint: str | None = None) -> dict[str, Any]:
    """A compact, JSON-ready description of a (perceived) scene."""
    return {
        "n": len(scene.objects),
        "viewpoint": viewpoint if viewpoint is not None else (scene.extra or {}).get("viewpoint"),
        "held": scene.held,
        "objects": [{"id": o.id, "category": o.category,
                     **({"color": o.attr("color")} if o.attr("color") else {}),
                     "position": [round(v, 4) for v in o.position], "size": [round(v, 4) for v in o.size],
                     "confidence": round(o.confidence, 3), "visibility": round(o.visibility, 3),
                     **({"memory": True} if o.memory else {})} for o in scene.objects],
    }


def contract_json(c) -> dict[str, Any]:
    d = c.to_json()
    d["detail"] = c.detail
    d["strategy"] = c.strategy
    d["options"] = [{"kind": o.kind, "value": o.value, "description": o.description,
                     "anchor_index": o.anchor_index} for o in c.options]
    if c.query is not None:
        d["query"] = c.query.to_json()
        if c.query.restrict_referents is not None:
            d["query"]["restrict_referents"] = sorted(c.query.restrict_referents)
        if c.query.restrict_frames is not None:
            d["query"]["restrict_frames"] = sorted(c.query.restrict_frames)
        if c.query.restrict_anchors:
            d["query"]["restrict_anchors"] = {str(k): sorted(v) for k, v in c.query.restrict_anchors}
    return d


class Judge(Protocol):
    """The success test of an executed primitive, on the environment's ground truth:
    ``judge(action, relation, intent, before, after) -> "correct" | "identity-switch" |
    "low-level-failure"`` with the true scenes just before the primitive's last motion and
    after the world settled. The one implementation is :func:`refguard.eval.rules.judge`
    (the crisp rules, independent of the grounder); the runtime never grades itself."""

    def __call__(self, action: str, relation: str | None, intent: Any, before: Scene, after: Scene) -> str: ...


class EventObserver(Protocol):
    """Anything that wants each event as it is logged (e.g. the Rerun logger)."""

    def on_event(self, event: dict[str, Any], payload: dict[str, Any]) -> None: ...


class Recorder:
    """Collects events in order; forwards each to the observers with its payload (the
    Scene of an observation, the plan, ...) for loggers that want more than JSON."""

    def __init__(self, observers: Sequence[EventObserver] = ()):
        self.events: list[dict[str, Any]] = []
        self.observers = list(observers)
        self.t0 = time.perf_counter()

    def log(self, kind: str, step: int | None, payload: dict[str, Any] | None = None, **data: Any) -> dict[str, Any]:
        if kind not in EVENT_KINDS:
            raise ConfigError("event.kind", f"unknown event kind {kind!r}")
        ev = {"i": len(self.events), "kind": kind, "step": step,
              "t": round(time.perf_counter() - self.t0, 4), **data}
        self.events.append(ev)
        for o in self.observers:
            try:
                o.on_event(ev, payload or {})
            except Exception as e:  # a logger must never break an episode
                log.warning("event observer %s failed: %s", type(o).__name__, e)
        return ev


@dataclass(frozen=True)
class PrimitiveResult:
    index: int
    action: str
    outcome: str
    decision: str
    reason: str
    detail: str = ""
    target: str | None = None
    referent: str | None = None
    acted_on: str | None = None
    destination: str | None = None
    intended: dict | None = None
    questions: int = 0
    reobservations: int = 0
    motions: int = 0
    #: after a failed motion, what each fresh observation showed (runtime.recovery.Assessment JSON)
    recovery: tuple[dict, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {"index": self.index, "action": self.action, "outcome": self.outcome, "decision": self.decision,
                "reason": self.reason, "detail": self.detail, "target": self.target, "referent": self.referent,
                "acted_on": self.acted_on, "destination": self.destination, "intended": self.intended,
                "questions": self.questions, "reobservations": self.reobservations, "motions": self.motions,
                **({"recovery": list(self.recovery)} if self.recovery else {})}


@dataclass(frozen=True)
class EpisodeRecord:
    instruction: str
    method: str
    seed: int | None
    env: str
    program: dict | None
    primitives: tuple[PrimitiveResult, ...]
    counts: dict[str, int]
    events: tuple[dict, ...]
    outcome: str | None = None
    error: str | None = None
    truth: list | None = None
    duration_s: float = 0.0
    traceback: str | None = None

    @property
    def outcome_class(self) -> str | None:
        return EPISODE_CLASSES.get(self.outcome) if self.outcome else None

    @property
    def questions(self) -> int:
        return self.counts.get("questions", 0)

    @property
    def reobservations(self) -> int:
        return self.counts.get("reobservations", 0)

    @property
    def motions(self) -> int:
        return self.counts.get("motions", 0)

    def events_of(self, kind: str) -> list[dict]:
        return [e for e in self.events if e["kind"] == kind]

    @property
    def phases(self) -> dict[str, int]:
        """Manipulation phase counts (:func:`phase_counts`)."""
        return phase_counts(self.events)

    def to_json(self) -> dict[str, Any]:
        return {"schema": SCHEMA, "instruction": self.instruction, "method": self.method, "seed": self.seed,
                "env": self.env, "program": self.program, "error": self.error, "outcome": self.outcome,
                "outcome_class": self.outcome_class, "counts": dict(self.counts), "phases": self.phases,
                "primitives": [p.to_json() for p in self.primitives], "truth": self.truth,
                "events": list(self.events), "duration_s": round(self.duration_s, 4),
                **({"traceback": self.traceback} if self.traceback else {})}


#: The recovery counts: motions the environment reported failed, and from the ``recover``
#: events (:mod:`refguard.runtime.recovery`) those whose goal held on the fresh observation
#: (counted done), retries made, and retries that succeeded.
RECOVERY = ("motion_failed", "recovered_in_view", "retried", "recovered_by_retry")

#: The manipulation phases counted in every record (``EpisodeRecord.phases``), then :data:`RECOVERY`.
PHASES = ("grasp_sampled", "grasp_feasible", "grasp_executed", "grasp_verified",
          "place_sampled", "place_feasible", "place_released", "place_settled") + RECOVERY


def phase_counts(events: Iterable[dict]) -> dict[str, int]:
    """Counts per manipulation phase over an episode's events (:data:`PHASES`).

    From ``plan`` events: grasps / placements sampled and feasible (the planner's
    ``samples`` / ``accepted``; a plan event's kind is its plan's, else ``pick`` for an
    implicit pick, else the primitive's action from the ``start`` event's program). From
    ``motion`` events: picks executed (the arm moved) and verified (the executor's grasp
    check passed: ``checks.verified``, or a successful pick where the environment reports
    no checks), places released (``checks.released``, else a place that moved and did not
    fail before opening) and settled (``checks.settled``, else a successful place). From
    ``motion`` events also: motions reported failed (:data:`RECOVERY`); from ``recover``
    events: verdict ``done`` (the goal held in view), ``retry`` (a retry) and ``recovered``
    (a retry that succeeded)."""
    out = {k: 0 for k in PHASES}
    actions: list[str] = []
    for ev in events:
        kind = ev.get("kind")
        if kind == "start":
            prog = ev.get("program") or {}
            actions = [str(p.get("action", "")) for p in prog.get("primitives", []) if isinstance(p, dict)]
        elif kind == "plan":
            res = ev.get("result") or {}
            plan = res.get("plan") or {}
            step = ev.get("step")
            what = plan.get("kind") or ("pick" if ev.get("implicit_pick") else
                                        (actions[step] if isinstance(step, int) and step < len(actions) else ""))
            pre = "grasp" if what == "pick" else "place" if what == "place" else None
            if pre:
                out[f"{pre}_sampled"] += int(res.get("samples") or 0)
                out[f"{pre}_feasible"] += int(res.get("accepted") or 0)
        elif kind == "motion":
            what = (ev.get("plan") or {}).get("kind")
            o = ev.get("outcome") or {}
            checks = o.get("checks") or {}
            out["motion_failed"] += int(o.get("ok") is False)
            if what == "pick":
                out["grasp_executed"] += int(bool(checks.get("executed", o.get("moved"))))
                out["grasp_verified"] += int(bool(checks.get("verified", o.get("ok") if not checks else 0)))
            elif what == "place":
                released = checks.get("released") if checks else (o.get("ok") or (
                    o.get("moved") and o.get("reason") not in ("slipped", "unreachable", "ik-failed", "collision")))
                out["place_released"] += int(bool(released))
                out["place_settled"] += int(bool(checks.get("settled", 0) if checks else o.get("ok")))
        elif kind == "recover":
            verdict = ev.get("verdict")
            if verdict == "done":
                out["recovered_in_view"] += 1
            elif verdict == "retry":
                out["retried"] += 1
            elif verdict == "recovered":
                out["recovered_by_retry"] += 1
    return out


#: Primitive outcome -> its class letter.
CLASS_OF = {"correct": "C", "identity-switch": "I", "low-level-failure": "F", "defer": "D", "not-attempted": "D"}


def class_of(classes: Sequence[str], n_primitives: int | None = None) -> str:
    """The one episode-class rule, over primitive class letters: I if any primitive was an
    identity switch, else F if any failed, else D if any deferred, there were none, or
    fewer than ``n_primitives`` were scored, else C."""
    cs = list(classes)
    if "I" in cs:
        return "I"
    if "F" in cs:
        return "F"
    if "D" in cs or not cs or (n_primitives is not None and len(cs) < n_primitives):
        return "D"
    return "C"


def episode_class(results: Sequence[PrimitiveResult]) -> str | None:
    """C/I/F/D of a record's primitive results by :func:`class_of`; None without intents
    or a judge (an ``executed`` / ``failed`` primitive)."""
    outs = [r.outcome for r in results]
    if any(o in ("executed", "failed") for o in outs):
        return None
    return class_of([CLASS_OF[o] for o in outs])


def write_record(record: EpisodeRecord, out_dir: str | Path, *, name: str | None = None) -> Path:
    """Write ``record`` as ``<out_dir>/<name>.json`` (default ``episode-<method>-<seed>``)."""
    d = Path(out_dir)
    try:
        d.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ConfigError("out", f"cannot create {d}: {e.strerror}") from None
    stem = name or f"episode-{record.method}-{record.seed if record.seed is not None else 'x'}"
    p = d / f"{stem}.json"
    p.write_text(json.dumps(record.to_json(), indent=1, default=_default), encoding="utf-8")
    return p


def _default(v):
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (set, frozenset, tuple)):
        return list(v)
    raise TypeError(f"not JSON serialisable: {type(v).__name__}")


REQUIRED = ("schema", "instruction", "method", "counts", "primitives", "events")


def load_record(path: str | Path) -> dict[str, Any]:
    """Read and check an episode record; :class:`ConfigError` naming the field otherwise."""
    from ..jsonio import read_json_file
    d = read_json_file(path, "record")
    validate_record(d)
    return d


def validate_record(d: Any) -> None:
    if not isinstance(d, dict):
        raise ConfigError("record", "expected a JSON object")
    if d.get("schema") != SCHEMA:
        raise ConfigError("schema", f"expected \"{SCHEMA}\", got {d.get('schema')!r}")
    for k in REQUIRED:
        if k not in d:
            raise ConfigError(k, "is required")
    for i, pr in enumerate(d["primitives"]):
        if pr.get("outcome") not in PRIMITIVE_OUTCOMES:
            raise ConfigError(f"primitives[{i}].outcome", f"unknown outcome {pr.get('outcome')!r}")
    if d.get("outcome") is not None and d["outcome"] not in EPISODE_CLASSES:
        raise ConfigError("outcome", f"must be one of C, I, F, D or null, got {d['outcome']!r}")
    for i, ev in enumerate(d["events"]):
        if ev.get("kind") not in EVENT_KINDS:
            raise ConfigError(f"events[{i}].kind", f"unknown event kind {ev.get('kind')!r}")


def tally(records: Iterable[EpisodeRecord | dict]) -> dict[str, int]:
    """C/I/F/D counts and summed counters over episodes (records or their JSON)."""
    out = {"N": 0, "C": 0, "I": 0, "F": 0, "D": 0, "questions": 0, "reobservations": 0, "motions": 0}
    for r in records:
        d = r.to_json() if isinstance(r, EpisodeRecord) else r
        out["N"] += 1
        if d.get("outcome") in EPISODE_CLASSES:
            out[d["outcome"]] += 1
        for k in ("questions", "reobservations", "motions"):
            out[k] += int(d["counts"].get(k, 0))
    return out

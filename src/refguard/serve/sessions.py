"""The clarification loop as a session, and the locked session store.

A session holds one instruction's program, the latest scene and, per primitive, the
query as refined by the person's answers. Grounding is the same as ``ground_program``:
the primitives from ``step`` on are grounded in order against the scene (an executed
pick makes its object held for the next primitive) and grounding stops at the first
primitive that is not executed. The session's ``status`` is then

- ``execute``: every remaining primitive is cleared (the robot may run them);
- ``clarify`` / ``reobserve`` / ``abort``: the decision of the first primitive that is not;
- ``done``: the robot reported every primitive executed; ``error``: the instruction did not parse.

Transitions (each re-grounds and appends an event to the history):

- :meth:`Session.answer`: the person's reply (free text, parsed by
  :func:`refguard.language.parse_reply`, or the index of an offered option) refines the
  pending primitive's query (:func:`refguard.clarify.apply_answer`); "neither" aborts it
  (reason ``user-rejected``); a reply that says nothing usable leaves the question pending
  with a ``notice``;
- :meth:`Session.push_scene`: a new observation; ``executed=k`` says the robot carried out
  the next k cleared primitives (``step += k``); ``executed=0`` is a re-observation. The
  pushed scene is the truth: after a pick, its ``held`` names the object in the gripper.

Sessions share nothing mutable: each has its own lock, and the store's lock guards only
the id -> session map (expiry: ``ttl_s`` after the last use; at most ``max_sessions``).
"""

from __future__ import annotations

import secrets
import threading
import time
from dataclasses import dataclass, field, replace
from typing import Any, Callable

from ..contract import TaskContract
from ..grounding import GroundingConfig, apply_execution, ground_primitive
from ..language.query import Program
from ..scene import Scene
from .core import ServiceError


def option_json(o) -> dict[str, Any]:
    return {"kind": o.kind, "value": o.value, "description": o.description, "anchor_index": o.anchor_index}


@dataclass
class Session:
    """One instruction's clarification loop (mutated only under its own ``lock``)."""

    id: str
    instruction: str
    program: Program
    config: GroundingConfig
    scene: Scene
    created: float
    touched: float
    max_history: int = 100
    queries: list = field(default_factory=list)
    step: int = 0
    contracts: tuple[TaskContract, ...] = ()
    rejected: bool = False
    history: list[dict[str, Any]] = field(default_factory=list)
    dropped: int = 0
    seq: int = 0
    clock: Callable[[], float] = time.monotonic
    lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    # -- grounding ----------------------------------------------------------------------
    def reground(self) -> None:
        """Ground ``queries[step:]`` in order on ``scene`` (``ground_program``'s rule)."""
        out: list[TaskContract] = []
        current = self.scene
        for q in self.queries[self.step:]:
            c = ground_primitive(current, q, config=self.config)
            out.append(c)
            if not c.executed:
                break
            current = apply_execution(current, c)
        # the hypothesis tables are not needed once grounded (answers refine the query, not
        # the table): dropping them bounds a session's memory to its reported rows
        self.contracts = tuple(replace(c, table=None) for c in out)

    @property
    def status(self) -> str:
        if self.program.error or not self.program.primitives:
            return "error"
        if self.step >= len(self.queries):
            return "done"
        if not self.contracts:
            return "error"
        last = self.contracts[-1]
        return "execute" if last.executed else last.decision

    @property
    def pending(self) -> tuple[int, TaskContract] | None:
        """(absolute primitive index, contract) of the open question, if any."""
        if self.status == "clarify" and not self.rejected:
            return self.step + len(self.contracts) - 1, self.contracts[-1]
        return None

    def result_json(self) -> dict[str, Any]:
        """The grounding of the remaining primitives as ``refguard ground --json`` prints it."""
        err = self.program.error or (None if self.program.primitives else "no primitives to ground")
        return {"instruction": self.instruction, "primitives": [c.to_json() for c in self.contracts],
                "error": err}

    def view(self, ttl_s: float, notice: str | None = None) -> dict[str, Any]:
        """The session as the routes return it (status, result, pending question, held)."""
        pend = self.pending
        question = None
        if pend is not None:
            k, c = pend
            question = {"primitive": k, "text": c.question, "reason": c.reason,
                        "options": [option_json(o) for o in c.options]}
        return {"id": self.id, "instruction": self.instruction, "status": self.status, "step": self.step,
                "n_primitives": len(self.queries), "actions": [q.action for q in self.queries],
                "result": self.result_json(), "question": question, "notice": notice,
                "held": self.scene.held, "events": self.seq,
                "expires_in_s": round(max(0.0, self.touched + ttl_s - self.clock()), 1)}

    def record(self, event: str, **info: Any) -> None:
        self.seq += 1
        entry = {"seq": self.seq, "t_s": round(self.clock() - self.created, 3), "event": event, **info,
                 "status": self.status, "result": self.result_json()}
        self.history.append(entry)
        if len(self.history) > self.max_history:
            del self.history[0]
            self.dropped += 1

    # -- transitions ----------------------------------------------------------------------
    def answer(self, reply: str | None, option: int | None) -> str | None:
        """Apply the person's reply to the pending question; returns a notice or None."""
        from ..clarify import Rejected, Unclear, apply_answer
        from ..language import parse_reply
        from ..language.query import OptionAnswer
        pend = self.pending
        if pend is None:
            raise ServiceError(409, "session", f"no question is pending (status {self.status})")
        k, c = pend
        if option is not None:
            if not 0 <= option < len(c.options):
                raise ServiceError(422, "option", f"must be an index 0..{len(c.options) - 1} of the offered "
                                                  f"options, got {option}" if c.options else
                                   "the question offered no options; send a reply")
            ans = OptionAnswer(option)
        else:
            ans = parse_reply(reply or "", n_options=len(c.options) or None)
        notice = None
        try:
            self.queries[k] = apply_answer(c, ans, self.scene)
        except Rejected:
            self.rejected = True
            self.contracts = self.contracts[:-1] + (replace(c, decision="abort", reason="user-rejected",
                                                            question=None, options=(), target=None,
                                                            referent=None),)
        except Unclear as e:
            notice = f"sorry, I did not understand: {e}"
        else:
            self.reground()
        self.record("answer", reply=reply, option=option, notice=notice)
        return notice

    def push_scene(self, scene: Scene, executed: int) -> None:
        """A new observation after ``executed`` cleared primitives were carried out."""
        if self.status in ("done", "error") or self.rejected:
            raise ServiceError(409, "session", f"is finished (status {self.status})")
        cleared = sum(1 for c in self.contracts if c.executed)
        if executed > cleared:
            raise ServiceError(422, "executed", f"only {cleared} primitive(s) were cleared to execute, "
                                                f"got {executed}")
        self.step += executed
        self.scene = scene
        self.reground()
        self.record("scene", executed=executed, held=scene.held, n_objects=len(scene.objects))


class SessionStore:
    """Sessions by id under one lock; expired sessions are dropped on access.

    ``clock`` (keyword-only, default ``time.monotonic``) is injectable for tests."""

    def __init__(self, *, ttl_s: float = 900.0, max_sessions: int = 256, max_history: int = 100,
                 clock: Callable[[], float] = time.monotonic):
        self.ttl_s = ttl_s
        self.max_sessions = max_sessions
        self.max_history = max_history
        self._clock = clock
        self._lock = threading.Lock()
        self._sessions: dict[str, Session] = {}

    def _purge(self, now: float) -> None:
        dead = [k for k, s in self._sessions.items() if now - s.touched > self.ttl_s]
        for k in dead:
            del self._sessions[k]

    def __len__(self) -> int:
        with self._lock:
            self._purge(self._clock())
            return len(self._sessions)

    def create(self, instruction: str, program: Program, scene: Scene, config: GroundingConfig) -> Session:
        now = self._clock()
        s = Session(id=secrets.token_urlsafe(12), instruction=instruction, program=program, config=config,
                    scene=scene, created=now, touched=now, max_history=self.max_history, clock=self._clock,
                    queries=list(program.primitives))
        with s.lock:
            if program.ok and program.primitives:
                s.reground()
            s.record("create", n_objects=len(scene.objects))
        with self._lock:
            self._purge(now)
            if len(self._sessions) >= self.max_sessions:
                raise ServiceError(429, "sessions", f"{len(self._sessions)} sessions are open (the limit); "
                                                    "close one (DELETE) or wait for one to expire")
            self._sessions[s.id] = s
        return s

    def get(self, session_id: str) -> Session:
        now = self._clock()
        with self._lock:
            self._purge(now)
            s = self._sessions.get(session_id)
            if s is None:
                raise ServiceError(404, "session", f"'{session_id[:40]}' is not open (unknown or expired)")
            s.touched = now
            return s

    def delete(self, session_id: str) -> None:
        with self._lock:
            if self._sessions.pop(session_id, None) is None:
                raise ServiceError(404, "session", f"'{session_id[:40]}' is not open (unknown or expired)")

    def ids(self) -> list[str]:
        with self._lock:
            self._purge(self._clock())
            return list(self._sessions)

    def summaries(self) -> list[dict[str, Any]]:
        """``{"id", "instruction", "status", "events"}`` of every open session, oldest first."""
        with self._lock:
            self._purge(self._clock())
            sessions = sorted(self._sessions.values(), key=lambda s: s.created)
        out = []
        for s in sessions:
            with s.lock:
                out.append({"id": s.id, "instruction": s.instruction, "status": s.status, "events": s.seq})
        return out

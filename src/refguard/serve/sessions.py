"""The clarification loop as a session, and the locked session store.

A session holds one instruction's program, the latest scene, the primitives still to
ground (``queue``, with the program context of the executed ones) and the person's
answers as refinements of the primitives they answered. Grounding follows
``grounding.ground_program`` step for step (orphan unparsed words on the first primitive,
the program context for ``{"ref": "destination"}`` and ``other``, plural expansion, an
executed pick makes its object held for the next primitive, stop at the first primitive
that is not executed), with the answers applied where ``ground_program`` calls its
``on_clarify`` hook; without answers the result is ``ground_program``'s (a test checks it
on every example). The session's ``status`` is then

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
from ..grounding import (PLURAL_PLACE_DETAIL, GroundingConfig, GroundingContext, apply_execution,
                         ground_primitive, plural_step, program_queue)
from ..language.query import PrimitiveQuery, Program
from ..scene import Scene
from .core import ServiceError

#: marks a primitive whose question the person rejected ("neither")
REJECTED = "rejected"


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
    queue: list = field(default_factory=list)
    context: GroundingContext = field(default_factory=GroundingContext)
    refinements: dict = field(default_factory=dict)
    step: int = 0
    contracts: tuple[TaskContract, ...] = ()
    after: list = field(default_factory=list)
    open_question: tuple[PrimitiveQuery, TaskContract, Scene] | None = None
    history: list[dict[str, Any]] = field(default_factory=list)
    dropped: int = 0
    seq: int = 0
    clock: Callable[[], float] = time.monotonic
    lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    # -- grounding ----------------------------------------------------------------------
    def start(self) -> None:
        """The queue of a new session: the program's primitives, with the unparsed words no
        primitive carries added to the first one (``ground_program``'s rule)."""
        self.queue = program_queue(self.program)
        self.context = GroundingContext(instruction=self.program.instruction)
        self.reground()

    def _refined(self, q: PrimitiveQuery) -> PrimitiveQuery:
        r = self.refinements.get(q)
        return r if isinstance(r, PrimitiveQuery) else q

    def _answered(self, key: PrimitiveQuery, c: TaskContract, current: Scene) -> TaskContract:
        """A clarify contract after the person's say: aborted if rejected, else left open."""
        if self.refinements.get(key) == REJECTED:
            return replace(c, decision="abort", reason="user-rejected", question=None, options=(), target=None,
                           referent=None)
        self.open_question = (key, c, current)
        return c

    def reground(self) -> None:
        """Ground the queue on ``scene`` the way ``ground_program`` does (module docstring);
        keep, after each contract, the queue and context the next primitive would start from."""
        cfg = self.config
        out: list[TaskContract] = []
        after: list[tuple[list, GroundingContext]] = []
        current, ctx = self.scene, self.context
        queue = list(self.queue)
        self.open_question = None
        while queue:
            key = queue.pop(0)
            q = self._refined(key)
            ctx = ctx.ahead(queue)  # a pick's own put destination (grounding.ground_program does the same)
            c = ground_primitive(current, q, config=cfg, context=ctx)
            if c.decision == "clarify" and c.detail != PLURAL_PLACE_DETAIL:
                c = self._answered(key, c, current)
            def first_pick(prim, current=current, ctx=ctx):
                c0 = ground_primitive(current, self._refined(prim), config=cfg, context=ctx)
                return self._answered(prim, c0, current) if c0.decision == "clarify" else c0
            c, queue = plural_step(q, c, queue, first_pick)
            # the hypothesis tables are not kept (answers refine the query, not the table):
            # a session's memory stays bounded by its reported rows
            out.append(replace(c, table=None))
            if not c.executed:
                break
            current = apply_execution(current, c)
            ctx = ctx.after(c)
            after.append((list(queue), ctx))
        self.contracts = tuple(out)
        self.after = after

    @property
    def status(self) -> str:
        if self.program.error or not self.program.primitives:
            return "error"
        if not self.contracts:
            return "done" if not self.queue else "error"
        last = self.contracts[-1]
        return "execute" if last.executed else last.decision

    @property
    def pending(self) -> tuple[int, TaskContract] | None:
        """(absolute primitive index, contract) of the open question, if any."""
        if self.status == "clarify" and self.open_question is not None:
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
                "n_primitives": self.step + len(self.queue), "remaining": [q.action for q in self.queue],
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
        from ..language.query import Answer, OptionAnswer
        pend = self.pending
        if pend is None:
            raise ServiceError(409, "session", f"no question is pending (status {self.status})")
        k, c = pend
        if option is not None:
            if not 0 <= option < len(c.options):
                raise ServiceError(422, "option", f"must be an index 0..{len(c.options) - 1} of the offered "
                                                  f"options, got {option}" if c.options else
                                   "the question offered no options; send a reply")
            ans: Answer = OptionAnswer(option)
        else:
            ans = parse_reply(reply or "", n_options=len(c.options) or None)
        notice = None
        assert self.open_question is not None  # a pending question is the open one
        key, open_contract, at_scene = self.open_question
        try:
            self.refinements[key] = apply_answer(open_contract, ans, at_scene)
        except Rejected:
            self.refinements[key] = REJECTED
            self.reground()
        except Unclear as e:
            notice = f"sorry, I did not understand: {e}"
        else:
            self.reground()
        self.record("answer", reply=reply, option=option, notice=notice)
        return notice

    def push_scene(self, scene: Scene, executed: int) -> None:
        """A new observation after ``executed`` cleared primitives were carried out."""
        if self.status in ("done", "error", "abort"):
            raise ServiceError(409, "session", f"is finished (status {self.status})")
        cleared = len(self.after)
        if executed > cleared:
            raise ServiceError(422, "executed", f"only {cleared} primitive(s) were cleared to execute, "
                                                f"got {executed}")
        if executed:
            self.queue, self.context = self.after[executed - 1]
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
                    scene=scene, created=now, touched=now, max_history=self.max_history, clock=self._clock)
        with s.lock:
            if not program.error and program.primitives:
                s.start()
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

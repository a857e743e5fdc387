"""Simulated episodes streamed to the page: ``POST /v1/sim/episodes`` (sim extra).

The runtime loop (:class:`refguard.runtime.Agent`, used only through ``Agent(config,
observers=[...]).run(instruction, env, user, seed=...)``) runs in a background thread on a
seeded tabletop: ``env: "sim"`` is the MuJoCo world with rendered perception (``SimEnv``),
``env: "scene"`` the same layout in the pure-Python ``SceneEnv`` (fast; views synthetic).
Every event of the episode record is streamed as a server-sent event whose ``event:`` is
the type below and whose ``data:`` is the record's JSON event (plus ``frames``: PNG URLs
of the external and wrist views at that moment, candidates drawn with their beliefs):

``start``, ``observation`` (observe), ``update``, ``contract`` (ground), ``plan``,
``verify``, ``question``, ``answer``, ``reobserve``, ``execution`` (motion), ``outcome``,
``defer``, ``abort``, ``end``; and ``awaiting-answer`` when the robot asks and waits for the
person: answer with ``POST /v1/sim/episodes/{id}/answer`` (``{"reply"}`` or ``{"option"}``).
No answer within ``answer_timeout_s`` (default 300 s), or the server shutting down, is taken
as "never mind" (the primitive aborts). The stream ends with ``event: close`` (``status``
``server-shutdown`` when the server stops first). ``Last-Event-ID`` resumes.

One episode runs at a time (the simulator is CPU-heavy): a second start while one runs is
a 429. Finished episodes are kept for ``session_ttl_s``, at most 16. Episodes run on one
long-lived worker thread per process: the simulator's GL context is process-wide and an EGL
context is current in at most one live thread (a process whose main thread already rendered
cannot render episodes: run the server in its own process, as ``refguard serve`` does).
"""

from __future__ import annotations

import asyncio
import io
import json
import logging
import queue
import secrets
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Sequence

from fastapi import FastAPI, Request
from fastapi.responses import Response, StreamingResponse
from starlette.concurrency import run_in_threadpool

from . import core
from .core import ServeConfig, ServiceError

log = logging.getLogger("refguard.serve")

TYPES = {"observe": "observation", "ground": "contract", "motion": "execution"}
DEFAULT_OBJECTS = {"eggplant": 2, "can": 1, "bowl": 1}
MAX_KEPT = 16

_WORKER = None
_WORKER_LOCK = threading.Lock()


def _worker():
    """The process's single episode thread (see the module docstring)."""
    global _WORKER
    with _WORKER_LOCK:
        if _WORKER is None:
            from concurrent.futures import ThreadPoolExecutor
            _WORKER = ThreadPoolExecutor(max_workers=1, thread_name_prefix="refguard-episodes")
        return _WORKER


def _jsonable(v: Any) -> Any:
    return json.loads(json.dumps(v, default=lambda o: o.to_json() if hasattr(o, "to_json") else str(o)))


@dataclass
class Episode:
    id: str
    instruction: str
    seed: int
    env_kind: str
    answer_timeout_s: float
    status: str = "starting"  # starting, running, awaiting-answer, finished, failed
    events: list[dict[str, Any]] = field(default_factory=list)
    frames: list[bytes] = field(default_factory=list)
    question: dict[str, Any] | None = None
    outcome: str | None = None
    error: str | None = None
    finished_at: float | None = None
    answers: "queue.Queue[str]" = field(default_factory=queue.Queue)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def emit(self, etype: str, data: dict[str, Any], frames: Sequence[bytes] = ()) -> None:
        with self.lock:
            if frames:
                n0 = len(self.frames)
                self.frames.extend(frames)
                data = dict(data, frames=[f"/v1/sim/episodes/{self.id}/frames/{n0 + k}.png"
                                          for k in range(len(frames))])
            self.events.append({"id": len(self.events), "type": etype, "data": data})

    def snapshot(self) -> dict[str, Any]:
        with self.lock:
            return {"id": self.id, "instruction": self.instruction, "seed": self.seed, "env": self.env_kind,
                    "status": self.status, "question": self.question, "outcome": self.outcome,
                    "error": self.error, "n_events": len(self.events), "n_frames": len(self.frames),
                    "events_url": f"/v1/sim/episodes/{self.id}/events"}


class _Streamer:
    """Event observer for the agent: forwards each record event, with a rendered frame."""

    def __init__(self, ep: Episode, env):
        self.ep = ep
        self.env = env

    def _frames(self, scene, belief=None, chosen=None, note="") -> list[bytes]:
        """PNGs of the external and wrist cameras' last images with the candidates drawn (a
        SimEnv), or one synthetic view from the scene's first camera (any other env)."""
        if scene is None:
            return []
        out: list[bytes] = []
        try:
            get = getattr(self.env, "camera_image", None)
            ids = {o.id for o in scene.objects}
            w = {k: float(v) for k, v in (belief or {}).items() if k in ids}
            for cam in ("external", "wrist"):
                img = get(cam) if get is not None else None
                if img is None:
                    continue
                from PIL import Image
                from ..sim.overlay import caption, draw_candidates
                if cam in scene.camera_names:
                    img = draw_candidates(img, scene, cam, w, chosen=chosen if chosen in ids else None)
                arr = caption(img, f"{cam}: {note}")
                buf = io.BytesIO()
                Image.fromarray(arr).save(buf, format="PNG")
                out.append(buf.getvalue())
            if not out and scene.camera_names:
                from .views import render_view
                out.append(render_view(scene, scene.camera_names[0], w, chosen=chosen, note=note))
        except Exception as e:  # a render never breaks the episode
            log.warning("episode %s: no frame: %s", self.ep.id, e)
        return out

    def on_event(self, event: dict[str, Any], payload: dict[str, Any]) -> None:
        kind = event["kind"]
        frames: list[bytes] = []
        if kind == "observe":
            frames = self._frames(payload.get("scene"), note=f"observation ({event.get('why', '')})")
        elif kind == "ground":
            c = payload.get("contract")
            if c is not None:
                frames = self._frames(payload.get("scene"), dict(c.belief), c.referent if c.executed else None,
                                      note=f"primitive {event.get('step')}: {c.decision} ({c.reason})")
        self.ep.emit(TYPES.get(kind, kind), _jsonable(event), frames)


class _PageUser:
    """The person at the page: ``ask`` streams the question and waits for the answer
    (until ``answer_timeout_s``, or the server's shutdown: then "never mind")."""

    def __init__(self, ep: Episode, closing: threading.Event):
        self.ep = ep
        self.closing = closing

    def ask(self, question) -> str:
        q = _jsonable(question.to_json())
        with self.ep.lock:
            self.ep.question = q
            self.ep.status = "awaiting-answer"
        self.ep.emit("awaiting-answer", {"question": q})
        deadline = time.monotonic() + self.ep.answer_timeout_s
        reply = "never mind"
        while not self.closing.is_set() and time.monotonic() < deadline:
            try:
                reply = self.ep.answers.get(timeout=min(0.2, max(0.0, deadline - time.monotonic())))
                break
            except queue.Empty:
                continue
        with self.ep.lock:
            self.ep.question = None
            self.ep.status = "running"
        return reply


def _world(seed: int, objects: dict[str, int]):
    from ..sim.world import World
    return World.random(counts=objects, seed=seed)


def _run_episode(ep: Episode, objects: dict[str, int], gate: threading.Semaphore, closing: threading.Event) -> None:
    try:
        from ..runtime import Agent, AgentConfig
        world = _world(ep.seed, objects)
        if ep.env_kind == "sim":
            from ..runtime import SimEnv
            env = SimEnv(world, seed=ep.seed)
        else:
            from ..runtime import SceneEnv
            env = SceneEnv(world.ground_truth_scene(cameras=("external",)), seed=ep.seed)
        with ep.lock:
            ep.status = "running"
        rec = Agent(AgentConfig.for_method("refguard"), observers=[_Streamer(ep, env)]).run(
            ep.instruction, env, _PageUser(ep, closing), seed=ep.seed)
        with ep.lock:
            ep.outcome, ep.error, ep.status = rec.outcome, rec.error, "finished"
    except Exception as e:  # reported on the stream, never a silent thread death
        log.exception("episode %s failed", ep.id)
        with ep.lock:
            ep.status, ep.error = "failed", f"{type(e).__name__}: {e}"
        ep.emit("error", {"error": f"episode: {type(e).__name__}: {e}"})
    finally:
        with ep.lock:
            ep.finished_at = time.monotonic()
        gate.release()  # before 'close', so a client that saw 'close' may start the next one
        ep.emit("close", {"status": ep.status, "outcome": ep.outcome, "error": ep.error})


def add_routes(app: FastAPI, config: ServeConfig) -> None:
    """Register the ``/v1/sim/episodes`` routes on ``app``."""
    episodes: dict[str, Episode] = {}
    store_lock = threading.Lock()
    gate = threading.Semaphore(1)
    closing: threading.Event = app.state.closing

    def _get(eid: str) -> Episode:
        with store_lock:
            ep = episodes.get(eid)
        if ep is None:
            raise ServiceError(404, "episode", f"'{eid[:40]}' is unknown or expired")
        return ep

    def _purge() -> None:
        now = time.monotonic()
        with store_lock:
            done = sorted(((e.finished_at, e) for e in episodes.values() if e.finished_at is not None),
                          key=lambda te: te[0])
            for finished_at, e in done:
                if now - finished_at > config.session_ttl_s or len(episodes) > MAX_KEPT:
                    del episodes[e.id]

    def _start(body: dict[str, Any]) -> dict[str, Any]:
        from importlib.util import find_spec
        instruction = core.text_field(body, "instruction", config.max_instruction_chars)
        env_kind = core.choice_field(body, "env", ("sim", "scene"), "sim")
        seed = body.get("seed", 0)
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2 ** 31:
            raise ServiceError(422, "seed", f"expected an integer in 0..2^31-1, got {core._show(seed)}")
        timeout = body.get("answer_timeout_s", 300)
        if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or not 0 < timeout <= 3600:
            raise ServiceError(422, "answer_timeout_s", f"expected seconds in (0, 3600], got {core._show(timeout)}")
        objects = body.get("objects", DEFAULT_OBJECTS)
        if not isinstance(objects, dict) or not objects or len(objects) > 12 or not all(
                isinstance(k, str) and isinstance(v, int) and not isinstance(v, bool) and 1 <= v <= 4
                for k, v in objects.items()):
            raise ServiceError(422, "objects", "expected {catalogue name: count 1..4}, at most 12 names")
        if find_spec("mujoco") is None:
            raise ServiceError(501, "sim", "simulated episodes need the sim extra (pip install 'refguard[sim]')")
        from ..sim import catalog
        unknown = sorted(k for k in objects if k not in catalog.CATEGORIES)
        if unknown:
            raise ServiceError(422, "objects", f"unknown catalogue name(s) {', '.join(unknown)}")
        if not gate.acquire(blocking=False):
            raise ServiceError(429, "episodes", "an episode is running; wait for its 'close' event")
        _purge()
        ep = Episode(secrets.token_urlsafe(12), instruction, seed, env_kind, float(timeout))
        with store_lock:
            episodes[ep.id] = ep
        _worker().submit(_run_episode, ep, objects, gate, closing)
        return ep.snapshot()

    @app.post("/v1/sim/episodes", status_code=201, openapi_extra={"requestBody": {"required": True, "content": {
        "application/json": {"schema": {"type": "object", "required": ["instruction"], "properties": {
            "instruction": {"type": "string"}, "seed": {"type": "integer"},
            "env": {"type": "string", "enum": ["sim", "scene"]},
            "objects": {"type": "object", "additionalProperties": {"type": "integer"}},
            "answer_timeout_s": {"type": "number"}}}}}}})
    async def start_episode(request: Request):
        from .app import read_json
        body = await read_json(request, config)
        return await run_in_threadpool(_start, body)

    @app.get("/v1/sim/episodes/{eid}")
    async def episode(eid: str):
        return _get(eid).snapshot()

    @app.post("/v1/sim/episodes/{eid}/answer")
    async def episode_answer(eid: str, request: Request):
        from .app import read_json, reply_or_option
        body = await read_json(request, config)
        ep = _get(eid)
        reply, option = reply_or_option(body, config)
        with ep.lock:
            q = ep.question
        if q is None:
            raise ServiceError(409, "episode", f"no question is pending (status {ep.status})")
        if option is not None:
            if not 0 <= option < len(q["options"]):
                raise ServiceError(422, "option", f"must be an index 0..{len(q['options']) - 1}, got {option}")
            reply = f"option {option + 1}"
        assert reply is not None  # exactly one of reply / option was given
        ep.answers.put(reply)
        return {"id": ep.id, "status": "answered", "reply": reply}

    @app.get("/v1/sim/episodes/{eid}/frames/{n}.png", response_class=Response)
    async def frame(eid: str, n: int):
        ep = _get(eid)
        with ep.lock:
            if not 0 <= n < len(ep.frames):
                raise ServiceError(404, "frame", f"episode has {len(ep.frames)} frames, not {n + 1}")
            png = ep.frames[n]
        return Response(png, media_type="image/png")

    @app.get("/v1/sim/episodes/{eid}/events")
    async def events(eid: str, request: Request):
        ep = _get(eid)
        try:
            start = int(request.headers.get("last-event-id", "-1")) + 1
        except ValueError:
            start = 0

        async def stream():
            i = max(0, start)
            last_beat = time.monotonic()
            while True:
                with ep.lock:
                    batch = ep.events[i:]
                for ev in batch:
                    yield f"id: {ev['id']}\nevent: {ev['type']}\ndata: {json.dumps(ev['data'])}\n\n"
                    i = ev["id"] + 1
                    if ev["type"] == "close":
                        return
                if await request.is_disconnected():
                    return
                if closing.is_set():  # the server is stopping: end the stream (the client may reconnect)
                    yield 'event: close\ndata: {"status": "server-shutdown"}\n\n'
                    return
                if time.monotonic() - last_beat > 15:
                    last_beat = time.monotonic()
                    yield ": keep-alive\n\n"
                await asyncio.sleep(0.1)

        return StreamingResponse(stream(), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-store", "X-Accel-Buffering": "no"})

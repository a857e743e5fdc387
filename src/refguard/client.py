"""A client for ``refguard serve`` (standard library only: ``http.client``).

It mirrors the library calls over HTTP, so another process needs three lines::

    from refguard.client import Client
    client = Client("http://127.0.0.1:8000")            # token=... when the server has one
    result = client.ground(scene, "pick the eggplant left of the can")   # refguard ground --json

and the clarification loop::

    session = client.session(scene, "pick the eggplant left of the can")
    while session.status == "clarify":
        session.answer(input(session.question["text"] + " "))   # or session.answer(option=0)
    if session.status == "execute": ...                          # act, then
    session.push_scene(new_scene, executed=1)                    # the next observation

and a simulated episode's event stream (a server with the sim extra)::

    ep = client.episode("pick the eggplant left of the can", seed=1)
    for _id, kind, data in ep.events():
        if kind == "awaiting-answer":
            ep.answer(option=0)

``scene`` is a ``refguard.scene/v1`` dict, a :class:`refguard.scene.Scene`, or a path to a
scene file. Results are the service's JSON (dicts). An HTTP error raises
:class:`ServiceError` with the server's ``field`` and ``reason``; an unreachable server
raises :class:`ConnectionError`. One persistent connection per thread (keep-alive), so a
client may be shared by threads.
"""

from __future__ import annotations

import http.client
import json
import os
import threading
from pathlib import Path
from typing import Any
from urllib.parse import quote, urlsplit

from .errors import RefguardError


class ServiceError(RefguardError):
    """The service answered with an error status; ``field: reason`` as the CLI prints it."""

    def __init__(self, status: int, field: str, reason: str):
        self.status = status
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason} (HTTP {status})" if field else f"{reason} (HTTP {status})")


def _scene_json(scene: Any) -> dict[str, Any]:
    if isinstance(scene, dict):
        return scene
    if isinstance(scene, (str, os.PathLike)):
        try:
            return json.loads(Path(scene).read_text(encoding="utf-8"))
        except (OSError, ValueError) as e:
            raise RefguardError(f"scene: cannot read {scene}: {e}") from None
    to_json = getattr(scene, "to_json", None)
    if callable(to_json):
        return to_json()
    raise RefguardError(f"scene: expected a dict, a Scene or a path, got {type(scene).__name__}")


class Client:
    """``Client(base_url="http://127.0.0.1:8000", *, token=None, timeout=30.0)``."""

    def __init__(self, base_url: str = "http://127.0.0.1:8000", *, token: str | None = None,
                 timeout: float = 30.0):
        u = urlsplit(base_url)
        if u.scheme not in ("http", "https") or not u.hostname:
            raise RefguardError(f"base_url: expected http(s)://host:port, got {base_url!r}")
        self.base_url = base_url.rstrip("/")
        self._https = u.scheme == "https"
        self._host = u.hostname
        self._port = u.port or (443 if self._https else 80)
        self._prefix = u.path.rstrip("/")
        self.token = token
        self.timeout = timeout
        self._local = threading.local()

    # -- transport ------------------------------------------------------------------------
    def _conn(self) -> http.client.HTTPConnection:
        c = getattr(self._local, "conn", None)
        if c is None:
            cls = http.client.HTTPSConnection if self._https else http.client.HTTPConnection
            c = self._local.conn = cls(self._host, self._port, timeout=self.timeout)
        return c

    def close(self) -> None:
        """Close this thread's connection (others close when their threads end)."""
        c = getattr(self._local, "conn", None)
        if c is not None:
            c.close()
            self._local.conn = None

    def request_raw(self, method: str, path: str, body: Any = None) -> tuple[int, bytes, str]:
        """One request; returns (status, body bytes, content type). Retries once when a
        kept-alive connection turns out closed by the server (its idle timeout)."""
        data = None if body is None else json.dumps(body).encode("utf-8")
        headers = {"Accept": "application/json"}
        if data is not None:
            headers["Content-Type"] = "application/json"
        if self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        for attempt in (0, 1):
            reused = getattr(self._local, "conn", None) is not None
            conn = self._conn()
            try:
                conn.request(method, self._prefix + path, body=data, headers=headers)
                resp = conn.getresponse()
                payload = resp.read()
                if resp.getheader("connection", "").lower() == "close":
                    self.close()
                return resp.status, payload, resp.getheader("content-type", "")
            except (http.client.RemoteDisconnected, BrokenPipeError, ConnectionResetError,
                    http.client.CannotSendRequest, http.client.ResponseNotReady):
                self.close()
                # only a kept-alive connection the server closed while idle is retried (once);
                # a fresh connection that fails is reported, so a POST is never sent twice
                if attempt or not reused:
                    raise ConnectionError(f"{self.base_url}: the connection was closed") from None
            except OSError as e:
                self.close()
                raise ConnectionError(f"{self.base_url}: {e}") from None
        raise AssertionError("unreachable")

    def request(self, method: str, path: str, body: Any = None) -> Any:
        status, payload, _ = self.request_raw(method, path, body)
        try:
            data = json.loads(payload) if payload else None
        except ValueError:
            data = None
        if status >= 400:
            if isinstance(data, dict) and "error" in data:
                reason = data["reason"] if "reason" in data else data["error"]
                raise ServiceError(status, data.get("field", ""), reason)
            raise ServiceError(status, "", payload[:200].decode("utf-8", "replace"))
        return data

    # -- library mirror --------------------------------------------------------------------
    def health(self) -> dict[str, Any]:
        return self.request("GET", "/v1/health")

    def parse(self, instruction: str, *, parser: str = "offline") -> dict[str, Any]:
        """``refguard parse --json INSTRUCTION``'s object."""
        return self.request("POST", "/v1/parse", {"instruction": instruction, "parser": parser})

    def ground(self, scene: Any, instruction: str, *, strategy: str = "refguard", policy: str = "default",
               parser: str = "offline") -> dict[str, Any]:
        """``refguard ground --scene SCENE --json INSTRUCTION``'s object."""
        return self.request("POST", "/v1/ground", {"scene": _scene_json(scene), "instruction": instruction,
                                                   "strategy": strategy, "policy": policy, "parser": parser})

    def session(self, scene: Any, instruction: str, *, strategy: str = "refguard", policy: str = "default",
                parser: str = "offline") -> "Session":
        """Open a clarification session; its first grounding is in ``.state``."""
        state = self.request("POST", "/v1/sessions", {"scene": _scene_json(scene), "instruction": instruction,
                                                      "strategy": strategy, "policy": policy, "parser": parser})
        return Session(self, state)

    def episode(self, instruction: str, *, seed: int = 0, env: str = "sim", objects: dict | None = None,
                answer_timeout_s: float = 300.0) -> "Episode":
        """Start a simulated episode (server with the sim extra); read it with ``.events()``."""
        body: dict[str, Any] = {"instruction": instruction, "seed": seed, "env": env,
                                "answer_timeout_s": answer_timeout_s}
        if objects is not None:
            body["objects"] = objects
        return Episode(self, self.request("POST", "/v1/sim/episodes", body))

    def attach(self, session_id: str) -> "Session":
        """A handle on an open session (e.g. one the browser page started)."""
        return Session(self, self.request("GET", f"/v1/sessions/{quote(session_id, safe='')}"))


class Session:
    """A session handle; ``state`` is the last JSON the server returned for it."""

    def __init__(self, client: Client, state: dict[str, Any]):
        self.client = client
        self.state = state
        self.id: str = state["id"]

    def _path(self, tail: str = "") -> str:
        return f"/v1/sessions/{quote(self.id, safe='')}{tail}"

    @property
    def status(self) -> str:
        """``execute``, ``clarify``, ``reobserve``, ``abort``, ``done`` or ``error``."""
        return self.state["status"]

    @property
    def question(self) -> dict[str, Any] | None:
        """``{"primitive", "text", "reason", "options": [{"kind", "value", "description"}]}``."""
        return self.state.get("question")

    @property
    def result(self) -> dict[str, Any]:
        """The remaining primitives' grounding, as ``refguard ground --json`` prints it."""
        return self.state["result"]

    @property
    def cleared(self) -> list[dict[str, Any]]:
        """The contracts the robot may execute now, in order."""
        return [c for c in self.result["primitives"] if c["decision"] == "execute"]

    def answer(self, reply: str | None = None, *, option: int | None = None) -> dict[str, Any]:
        """Answer the pending question with free text or an offered option's index."""
        body = {"option": option} if option is not None else {"reply": reply}
        self.state = self.client.request("POST", self._path("/answer"), body)
        return self.state

    def push_scene(self, scene: Any, *, executed: int = 0) -> dict[str, Any]:
        """A new observation, after ``executed`` cleared primitives were carried out."""
        self.state = self.client.request("POST", self._path("/scene"),
                                         {"scene": _scene_json(scene), "executed": executed})
        return self.state

    def refresh(self) -> dict[str, Any]:
        """The session's state with its ``history`` (the events so far)."""
        self.state = self.client.request("GET", self._path())
        return self.state

    def history(self) -> list[dict[str, Any]]:
        return self.refresh()["history"]

    def close(self) -> None:
        self.client.request("DELETE", self._path())


class Episode:
    """A simulated episode's handle; ``state`` is its last snapshot."""

    def __init__(self, client: Client, state: dict[str, Any]):
        self.client = client
        self.state = state
        self.id: str = state["id"]

    def events(self, *, last_event_id: int | None = None, timeout: float = 600.0):
        """Yield ``(id, type, data)`` for each server-sent event until ``close`` (included).
        Reads on a connection of its own, so ``answer`` may be called from the loop."""
        c = self.client
        cls = http.client.HTTPSConnection if c._https else http.client.HTTPConnection
        conn = cls(c._host, c._port, timeout=timeout)
        headers = {"Accept": "text/event-stream"}
        if c.token:
            headers["Authorization"] = f"Bearer {c.token}"
        if last_event_id is not None:
            headers["Last-Event-ID"] = str(last_event_id)
        try:
            conn.request("GET", f"{c._prefix}/v1/sim/episodes/{quote(self.id, safe='')}/events", headers=headers)
            resp = conn.getresponse()
            if resp.status != 200:
                data = json.loads(resp.read() or b"{}")
                raise ServiceError(resp.status, data.get("field", ""), data.get("reason", str(data)))
            eid, etype, lines = None, "message", []
            while True:
                raw = resp.fp.readline()
                if not raw:
                    return
                line = raw.decode("utf-8").rstrip("\r\n")
                if line.startswith(":"):
                    continue
                if line:
                    key, _, val = line.partition(":")
                    val = val[1:] if val.startswith(" ") else val
                    if key == "id":
                        eid = int(val)
                    elif key == "event":
                        etype = val
                    elif key == "data":
                        lines.append(val)
                    continue
                if lines:
                    yield eid, etype, json.loads("\n".join(lines))
                    if etype == "close":
                        return
                eid, etype, lines = None, "message", []
        finally:
            conn.close()

    def answer(self, reply: str | None = None, *, option: int | None = None) -> dict[str, Any]:
        """Answer the question the robot is waiting on."""
        body = {"option": option} if option is not None else {"reply": reply}
        return self.client.request("POST", f"/v1/sim/episodes/{quote(self.id, safe='')}/answer", body)

    def refresh(self) -> dict[str, Any]:
        self.state = self.client.request("GET", f"/v1/sim/episodes/{quote(self.id, safe='')}")
        return self.state


__all__ = ["Client", "Session", "Episode", "ServiceError"]

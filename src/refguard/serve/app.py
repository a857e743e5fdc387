"""The FastAPI application of ``refguard serve`` and its uvicorn runner.

Routes (JSON in and out; every error is ``{"error": "field: reason", "field", "reason"}``):

==========================================  ==================================================
``POST /v1/parse``                          ``{"instruction"}`` -> ``refguard parse --json``
``POST /v1/ground``                         ``{"scene", "instruction", "strategy"?, "policy"?}``
                                            -> ``refguard ground --json``
``POST /v1/sessions``                       ``{"scene", "instruction", ...}`` -> the session (201)
``GET /v1/sessions``                        the open sessions (id, instruction, status)
``GET /v1/sessions/{id}``                   the session and its history
``POST /v1/sessions/{id}/answer``           ``{"reply": "the left one"}`` or ``{"option": 0}``
``POST /v1/sessions/{id}/scene``            ``{"scene", "executed": k}``: a new observation
``GET /v1/sessions/{id}/scene``             the session's current scene
``GET /v1/sessions/{id}/views/{cam}.png``   the camera view with the candidates (sim extra)
``DELETE /v1/sessions/{id}``                close the session
``GET /v1/examples[/{name}]``               the example scenes the page offers
``GET /v1/health``                          liveness, open sessions, optional features
``GET /``                                   the browser page; ``/docs``: OpenAPI (Swagger UI)
==========================================  ==================================================

With a token (``ServeConfig.token``) every route, the page included, needs
``Authorization: Bearer <token>``; the page's images and links may carry
``?access_token=<token>`` instead (a browser cannot set headers on ``<img>``).
CPU work runs in the thread pool, so the event loop keeps accepting requests; uvicorn
finishes requests in flight on SIGINT / SIGTERM (``graceful_shutdown_s``) before exiting.
"""

from __future__ import annotations

import hmac
import json
import logging
import threading
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, quote

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import HTMLResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.requests import ClientDisconnect

from .. import __version__
from ..errors import RefguardError
from . import core, views
from .core import LOOPBACK_HOSTS, ServeConfig, ServiceError
from .sessions import SessionStore

log = logging.getLogger("refguard.serve")

STATIC = Path(__file__).parent / "static"
_SCENE_NAME_OK = frozenset("abcdefghijklmnopqrstuvwxyz0123456789_-.")


def default_scenes_dir() -> Path | None:
    """The repository's ``examples/scenes`` (an editable or source install), else None."""
    p = Path(__file__).resolve().parents[3] / "examples" / "scenes"
    return p if p.is_dir() else None


def _error(status: int, field: str, reason: str, headers: dict | None = None) -> JSONResponse:
    e = ServiceError(status, field, reason)
    return JSONResponse(e.to_json(), status_code=status, headers=headers)


class Guard:
    """ASGI middleware, before any route runs: the Host header on loopback (403), JSON bodies
    only (415), the bearer token when set (401), the declared body size (413, refused
    without reading it)."""

    def __init__(self, app, config: ServeConfig):
        self.app = app
        self.config = config
        self._token = config.token.encode() if config.token else None

    def _authorised(self, scope) -> bool:
        if self._token is None:
            return True
        for k, v in scope.get("headers", ()):
            if k == b"authorization":
                scheme, _, cred = v.partition(b" ")
                if scheme.lower() == b"bearer" and hmac.compare_digest(cred.strip(), self._token):
                    return True
        qs = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        return any(hmac.compare_digest(t.encode(), self._token) for t in qs.get("access_token", ()))

    def _host_ok(self, scope) -> bool:
        """On loopback, the Host header must name loopback too: a web page elsewhere cannot
        reach the service through DNS rebinding (a name that resolves to 127.0.0.1)."""
        if not self.config.loopback:
            return True
        for k, v in scope.get("headers", ()):
            if k == b"host":
                host = v.decode("latin-1").strip().lower()
                host = host[1:host.index("]")] if host.startswith("[") and "]" in host else host.split(":")[0]
                return host in LOOPBACK_HOSTS
        return True  # HTTP/1.0 without Host: a local tool

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        if not self._host_ok(scope):
            return await _error(403, "host", "this service answers only to a loopback Host header "
                                             "(127.0.0.1, localhost, ::1)")(scope, receive, send)
        if scope.get("method") in ("POST", "PUT", "PATCH"):
            ctype = dict(scope.get("headers", ())).get(b"content-type", b"").split(b";")[0].strip().lower()
            if ctype != b"application/json":
                # also what stops a cross-site form or a no-preflight fetch from driving a session
                return await _error(415, "content-type", "expected application/json, got "
                                                         f"{ctype.decode('latin-1') or 'none'}")(scope, receive,
                                                                                                 send)
        if not self._authorised(scope):
            resp = _error(401, "authorization", "a valid bearer token is required "
                                                "(Authorization: Bearer <token>)",
                          headers={"WWW-Authenticate": "Bearer"})
            return await resp(scope, receive, send)
        for k, v in scope.get("headers", ()):
            if k == b"content-length":
                try:
                    n = int(v)
                except ValueError:
                    return await _error(400, "content-length", "not an integer")(scope, receive, send)
                if n > self.config.max_body_bytes:
                    return await _error(413, "body", f"{n} bytes exceed the limit of "
                                                     f"{self.config.max_body_bytes} bytes")(scope, receive, send)
        return await self.app(scope, receive, send)


async def read_json(request: Request, config: ServeConfig) -> dict[str, Any]:
    """The request body as a JSON object, read up to ``max_body_bytes`` (chunked bodies too)."""
    chunks, n = [], 0
    try:
        async for chunk in request.stream():
            n += len(chunk)
            if n > config.max_body_bytes:
                raise ServiceError(413, "body", f"more than {config.max_body_bytes} bytes (the limit)")
            chunks.append(chunk)
    except ClientDisconnect:
        raise ServiceError(400, "body", "the client disconnected before sending the whole body") from None
    return core.decode_body(b"".join(chunks), config)


def reply_or_option(body: dict[str, Any], config: ServeConfig) -> tuple[str | None, int | None]:
    """An answer's ``(reply, option)``: exactly one of a reply text (at most
    ``max_reply_chars``) or an option index (an integer); 422 naming the field otherwise."""
    reply = core.text_field(body, "reply", config.max_reply_chars, required=False)
    option = body.get("option")
    if option is not None and (isinstance(option, bool) or not isinstance(option, int)):
        raise ServiceError(422, "option", f"expected an integer index, got {core._show(option)}")
    if (reply is None) == (option is None):
        raise ServiceError(422, "reply", "give exactly one of 'reply' (text) or 'option' (index)")
    return reply, option


def _schema(props: dict[str, Any], required: list[str]) -> dict[str, Any]:
    return {"requestBody": {"required": True, "content": {"application/json": {"schema": {
        "type": "object", "properties": props, "required": required}}}}}


_SCENE = {"type": "object", "description": "a refguard.scene/v1 scene (interfaces.md section 2)"}
_INSTR = {"type": "string", "description": "the instruction"}
_OPTS = {"strategy": {"type": "string", "enum": ["refguard", "hard-af", "early-commit"]},
         "policy": {"type": "string", "enum": ["default", "paper"]},
         "parser": {"type": "string", "enum": ["offline", "llm"]}}


def create_app(config: ServeConfig = ServeConfig()) -> FastAPI:
    """The application for ``config`` (its own session store: nothing is module-global)."""
    try:  # Swagger UI's assets from a package, so /docs works offline too
        from swagger_ui_bundle import swagger_ui_path
    except ImportError:
        swagger_ui_path = None
    app = FastAPI(title="refguard", version=__version__, redoc_url=None,
                  docs_url=None if swagger_ui_path else "/docs",
                  description="Grounding service: parse, ground, and the clarification loop as sessions. "
                              "Errors are {\"error\": \"field: reason\"}.")
    if swagger_ui_path:
        from fastapi.openapi.docs import get_swagger_ui_html
        app.mount("/docs-assets", StaticFiles(directory=swagger_ui_path), name="docs-assets")

        @app.get("/docs", include_in_schema=False)
        async def docs(request: Request):
            tok = request.query_params.get("access_token")
            q = "?access_token=" + quote(tok, safe="") if tok else ""
            return get_swagger_ui_html(openapi_url="/openapi.json" + q, title="refguard - API",
                                       swagger_js_url="/docs-assets/swagger-ui-bundle.js" + q,
                                       swagger_css_url="/docs-assets/swagger-ui.css" + q,
                                       swagger_favicon_url="/docs-assets/favicon-32x32.png" + q)
    store = SessionStore(ttl_s=config.session_ttl_s, max_sessions=config.max_sessions,
                         max_history=config.max_history)
    app.state.config = config
    app.state.store = store
    app.state.closing = threading.Event()  # set when shutdown starts (streams end, waits stop)
    scenes_dir = Path(config.scenes_dir) if config.scenes_dir else default_scenes_dir()

    @app.exception_handler(ServiceError)
    async def _service_error(request: Request, e: ServiceError):
        return JSONResponse(e.to_json(), status_code=e.status)

    @app.exception_handler(RefguardError)
    async def _refguard_error(request: Request, e: RefguardError):
        # the library refused an input (a query, a config) below the request checks
        field = getattr(e, "field", "") or "request"
        reason = getattr(e, "reason", None) or str(e)
        return JSONResponse(ServiceError(422, field, reason).to_json(), status_code=422)

    @app.exception_handler(StarletteHTTPException)
    async def _http_error(request: Request, e: StarletteHTTPException):
        field = "path" if e.status_code in (404, 405) else "request"
        reason = {404: f"no route {request.url.path}", 405: f"{request.method} is not allowed on "
                                                                f"{request.url.path}"}.get(e.status_code,
                                                                                           str(e.detail))
        return JSONResponse(ServiceError(e.status_code, field, reason).to_json(), status_code=e.status_code)

    @app.exception_handler(RequestValidationError)
    async def _validation_error(request: Request, e: RequestValidationError):
        errs = e.errors()
        first = errs[0] if errs else {"loc": ("request",), "msg": "invalid"}
        field = ".".join(str(x) for x in first.get("loc", ())[1:]) or "request"
        return JSONResponse(ServiceError(422, field, str(first.get("msg", "invalid"))).to_json(), status_code=422)

    @app.exception_handler(Exception)
    async def _internal(request: Request, e: Exception):
        # uvicorn logs the traceback (Starlette re-raises after this response is sent)
        return JSONResponse(ServiceError(500, "server", f"internal error ({type(e).__name__}); "
                                                        "see the server log").to_json(), status_code=500)

    # -- stateless ------------------------------------------------------------------------
    @app.get("/v1/health")
    async def health():
        from importlib.util import find_spec
        return {"status": "ok", "version": __version__, "sessions": len(store), "views": views.available(),
                "sim": find_spec("mujoco") is not None,
                "limits": {"max_body_bytes": config.max_body_bytes, "max_objects": config.max_objects,
                           "max_cameras": config.max_cameras,
                           "max_instruction_chars": config.max_instruction_chars,
                           "max_reply_chars": config.max_reply_chars, "max_sessions": config.max_sessions,
                           "session_ttl_s": config.session_ttl_s}}

    @app.post("/v1/parse", openapi_extra=_schema({"instruction": _INSTR, "parser": _OPTS["parser"]},
                                                 ["instruction"]))
    async def parse(request: Request):
        body = await read_json(request, config)
        return await run_in_threadpool(core.handle_parse, body, config)

    @app.post("/v1/ground", openapi_extra=_schema({"scene": _SCENE, "instruction": _INSTR, **_OPTS},
                                                  ["scene", "instruction"]))
    async def ground(request: Request):
        body = await read_json(request, config)
        return await run_in_threadpool(core.handle_ground, body, config)

    # -- sessions -------------------------------------------------------------------------
    def _create(body):
        instruction = core.text_field(body, "instruction", config.max_instruction_chars)
        scene = core.scene_field(body, config)
        cfg, parser = core.grounding_options(body)
        program = core.parse_program(instruction, parser)
        s = store.create(instruction, program, scene, cfg)
        with s.lock:
            return s.view(store.ttl_s)

    @app.post("/v1/sessions", status_code=201,
              openapi_extra=_schema({"scene": _SCENE, "instruction": _INSTR, **_OPTS}, ["scene", "instruction"]))
    async def create_session(request: Request):
        body = await read_json(request, config)
        return await run_in_threadpool(_create, body)

    @app.get("/v1/sessions")
    async def list_sessions():
        """The open sessions, e.g. for the page to attach to one a robot started."""
        return {"sessions": store.summaries()}

    @app.get("/v1/sessions/{session_id}")
    async def get_session(session_id: str):
        s = store.get(session_id)
        with s.lock:
            out = s.view(store.ttl_s)
            out["history"] = list(s.history)
            out["history_dropped"] = s.dropped
            return out

    def _answer(session_id: str, body):
        reply, option = reply_or_option(body, config)
        s = store.get(session_id)
        with s.lock:
            notice = s.answer(reply, option)
            return s.view(store.ttl_s, notice)

    @app.post("/v1/sessions/{session_id}/answer",
              openapi_extra=_schema({"reply": {"type": "string"}, "option": {"type": "integer"}}, []))
    async def answer(session_id: str, request: Request):
        body = await read_json(request, config)
        return await run_in_threadpool(_answer, session_id, body)

    def _push(session_id: str, body):
        scene = core.scene_field(body, config)
        executed = body.get("executed", 0)
        if isinstance(executed, bool) or not isinstance(executed, int) or executed < 0:
            raise ServiceError(422, "executed", f"expected an integer >= 0, got {core._show(executed)}")
        s = store.get(session_id)
        with s.lock:
            s.push_scene(scene, executed)
            return s.view(store.ttl_s)

    @app.post("/v1/sessions/{session_id}/scene",
              openapi_extra=_schema({"scene": _SCENE, "executed": {"type": "integer", "minimum": 0}}, ["scene"]))
    async def push_scene(session_id: str, request: Request):
        body = await read_json(request, config)
        return await run_in_threadpool(_push, session_id, body)

    @app.get("/v1/sessions/{session_id}/scene")
    async def session_scene(session_id: str):
        s = store.get(session_id)
        with s.lock:
            return s.scene.to_json()

    def _view_png(session_id: str, camera: str) -> bytes:
        s = store.get(session_id)
        with s.lock:
            scene, contracts = s.scene, s.contracts
        focus = contracts[-1] if contracts else None
        belief = dict(focus.belief) if focus else {}
        chosen = focus.referent if focus is not None and focus.executed else None
        note = f"{focus.action}: {focus.decision} ({focus.reason})" if focus else ""
        return views.render_view(scene, camera, belief, chosen=chosen, note=note)

    @app.get("/v1/sessions/{session_id}/views/{camera}.png", response_class=Response)
    async def view_png(session_id: str, camera: str):
        png = await run_in_threadpool(_view_png, session_id, camera)
        return Response(png, media_type="image/png", headers={"Cache-Control": "no-store"})

    @app.delete("/v1/sessions/{session_id}")
    async def delete_session(session_id: str):
        store.delete(session_id)
        return {"id": session_id, "status": "closed"}

    # -- examples and the page --------------------------------------------------------------
    @app.get("/v1/examples")
    async def examples():
        out = []
        if scenes_dir is not None:
            for p in sorted(scenes_dir.glob("*.json")):
                out.append({"name": p.stem})
        return {"scenes": out}

    @app.get("/v1/examples/{name}")
    async def example(name: str):
        if scenes_dir is None or not name or set(name.lower()) - _SCENE_NAME_OK or name.startswith("."):
            raise ServiceError(404, "name", f"no example scene {name[:40]!r}")
        p = scenes_dir / f"{name}.json"
        if not p.is_file():
            raise ServiceError(404, "name", f"no example scene {name[:40]!r}")
        try:
            return json.loads(p.read_text(encoding="utf-8"))
        except (OSError, ValueError) as e:
            raise ServiceError(500, "name", f"cannot read example {name!r}: {e}") from None

    @app.get("/", include_in_schema=False)
    async def index(request: Request):
        html = (STATIC / "index.html").read_text(encoding="utf-8")
        tok = request.query_params.get("access_token")
        if tok:  # the Guard checked it; the page's own assets need it too (no headers on <script>)
            q = "?access_token=" + quote(tok, safe="")
            html = html.replace('href="static/style.css"', f'href="static/style.css{q}"')
            html = html.replace('src="static/app.js"', f'src="static/app.js{q}"')
        return HTMLResponse(html, headers={"Cache-Control": "no-store"})

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    try:
        from . import sim_routes
    except ImportError as e:  # the runtime cannot be imported: no sim routes
        log.debug("sim routes unavailable: %s", e)
    else:
        sim_routes.add_routes(app, config)

    app.add_middleware(Guard, config=config)
    return app


def _server(app: FastAPI, ucfg):
    """A uvicorn Server that tells the app when shutdown starts (SIGINT / SIGTERM), so event
    streams end and a simulated episode stops waiting for an answer, instead of holding the
    graceful shutdown for its whole timeout."""
    import uvicorn

    class _Server(uvicorn.Server):
        def handle_exit(self, sig, frame):
            app.state.closing.set()
            super().handle_exit(sig, frame)

    return _Server(ucfg)


def run(config: ServeConfig = ServeConfig(), *, log_level: str = "info") -> None:
    """Serve ``config`` with uvicorn until SIGINT / SIGTERM (requests in flight finish)."""
    import uvicorn
    if not config.loopback:
        log.warning("refguard serve: bound to %s, reachable from other machines%s", config.host,
                    "" if config.token else "; anyone who can reach it can use it: set --token "
                                            "(or REFGUARD_SERVE_TOKEN)")
    app = create_app(config)
    # uvicorn annotates the shutdown timeout as int but uses it as an asyncio timeout (float seconds)
    ucfg = uvicorn.Config(app, host=config.host, port=config.port, log_level=log_level,
                          timeout_graceful_shutdown=config.graceful_shutdown_s,  # type: ignore[arg-type]
                          access_log=False)
    _server(app, ucfg).run()


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port that was free a moment ago on ``host``."""
    import socket
    with socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET) as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


class ThreadedServer:
    """uvicorn in a background thread (tests, notebooks, embedding): ``with
    ThreadedServer(config) as srv: Client(srv.url)...``; leaving the block shuts it down
    the same way SIGTERM does (requests in flight finish)."""

    def __init__(self, config: ServeConfig = ServeConfig(), *, log_level: str = "warning",
                 keep_alive_s: float = 5.0):
        import uvicorn
        if config.port == 0:
            from dataclasses import replace
            config = replace(config, port=free_port(config.host))
        self.config = config
        self.url = f"http://{config.host}:{config.port}"
        self.app = create_app(config)
        # uvicorn annotates both timeouts as int but uses them as float seconds (asyncio timeouts)
        ucfg = uvicorn.Config(self.app, host=config.host, port=config.port, log_level=log_level,
                              timeout_graceful_shutdown=config.graceful_shutdown_s,  # type: ignore[arg-type]
                              access_log=False,
                              timeout_keep_alive=keep_alive_s)  # type: ignore[arg-type]
        self.server = _server(self.app, ucfg)
        self._thread: threading.Thread | None = None

    def start(self, timeout: float = 20.0) -> "ThreadedServer":
        import threading
        import time
        self._thread = threading.Thread(target=self.server.run, name="refguard-serve", daemon=True)
        self._thread.start()
        t0 = time.monotonic()
        while not self.server.started:
            if not self._thread.is_alive() or time.monotonic() - t0 > timeout:
                raise RuntimeError(f"refguard serve did not start on {self.url}")
            time.sleep(0.02)
        return self

    def stop(self, timeout: float = 20.0) -> None:
        self.app.state.closing.set()
        self.server.should_exit = True
        if self._thread is not None:
            self._thread.join(timeout)

    def __enter__(self) -> "ThreadedServer":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


__all__ = ["create_app", "run", "Guard", "default_scenes_dir", "ThreadedServer", "free_port"]

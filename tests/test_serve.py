"""refguard serve: the real server on a free 127.0.0.1 port, every route, the session loop,
the token, the limits, bad input, expiry, the client and a clean shutdown."""

from __future__ import annotations

import copy
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the serve extra (fastapi, uvicorn) is not installed")
pytest.importorskip("uvicorn", reason="the serve extra (fastapi, uvicorn) is not installed")

from refguard.client import Client, ServiceError  # noqa: E402
from refguard.serve import ServeConfig  # noqa: E402
from refguard.serve.app import ThreadedServer, free_port  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "examples" / "scenes"
EGG = json.loads((SCENES / "eggplants_frames.json").read_text())
PEPPERS = json.loads((SCENES / "peppers_and_cups.json").read_text())
AMBIGUOUS = "pick the eggplant left of the can"


def cli_json(*args: str) -> dict:
    out = subprocess.run([sys.executable, "-m", "refguard.cli", *args], capture_output=True, text=True,
                         timeout=120, cwd=ROOT)
    return json.loads(out.stdout)


@pytest.fixture(scope="module")
def server():
    with ThreadedServer(ServeConfig(port=0)) as srv:
        yield srv


@pytest.fixture(scope="module")
def small():
    """Tight limits and a short session life."""
    cfg = ServeConfig(port=0, max_body_bytes=20_000, max_objects=4, max_instruction_chars=60,
                      max_reply_chars=30, session_ttl_s=3.0, max_sessions=2)
    with ThreadedServer(cfg) as srv:
        yield srv


@pytest.fixture(scope="module")
def guarded():
    with ThreadedServer(ServeConfig(port=0, token="s3cret-token")) as srv:
        yield srv


@pytest.fixture()
def client(server):
    c = Client(server.url)
    yield c
    c.close()


def error_of(fn, *a, **kw) -> ServiceError:
    with pytest.raises(ServiceError) as ei:
        fn(*a, **kw)
    return ei.value


# -- stateless routes: exactly the CLI's JSON -----------------------------------------------------

def test_parse_and_ground_equal_the_cli(client):
    assert client.parse(AMBIGUOUS) == cli_json("parse", "--json", AMBIGUOUS)
    got = client.ground(EGG, AMBIGUOUS)
    assert got == cli_json("ground", "--scene", str(SCENES / "eggplants_frames.json"), "--json", AMBIGUOUS)
    assert got["primitives"][0]["decision"] == "clarify"
    ins = "pick the red pepper next to the cup and put it in the bowl near the can"
    got = client.ground(SCENES / "peppers_and_cups.json", ins, policy="paper", strategy="hard-af")
    want = cli_json("ground", "--scene", str(SCENES / "peppers_and_cups.json"), "--policy", "paper",
                    "--strategy", "hard-af", "--json", ins)
    assert got == want


def test_unparsable_instruction_is_a_200_with_the_error_as_the_cli_prints_it(client):
    got = client.ground(EGG, "hello there")
    assert got == cli_json("ground", "--scene", str(SCENES / "eggplants_frames.json"), "--json", "hello there")
    assert got["primitives"] == [] and got["error"]


def test_health_examples_page_docs(client):
    h = client.health()
    assert h["status"] == "ok" and h["limits"]["max_objects"] == 500
    names = [s["name"] for s in client.request("GET", "/v1/examples")["scenes"]]
    assert "eggplants_frames" in names
    assert client.request("GET", "/v1/examples/eggplants_frames") == EGG
    assert error_of(client.request, "GET", "/v1/examples/..%2Fsecrets").status == 404
    assert error_of(client.request, "GET", "/v1/examples/nope").field == "name"
    status, body, ctype = client.request_raw("GET", "/")
    assert status == 200 and b"ground-btn" in body and ctype.startswith("text/html")
    status, body, _ = client.request_raw("GET", "/static/app.js")
    assert status == 200 and b"drawTopDown" in body
    spec = client.request("GET", "/openapi.json")
    for route in ("/v1/parse", "/v1/ground", "/v1/sessions", "/v1/sessions/{session_id}/answer",
                  "/v1/sessions/{session_id}/scene"):
        assert route in spec["paths"]
    assert client.request_raw("GET", "/docs")[0] == 200


# -- bad input -------------------------------------------------------------------------------------

@pytest.mark.parametrize("body,status,field", [
    ({"scene": EGG}, 422, "instruction"),
    ({"instruction": "pick the can"}, 422, "scene"),
    ({"scene": EGG, "instruction": 3}, 422, "instruction"),
    ({"scene": {"schema": "refguard.scene/v1", "objects": [{"id": "a"}]}, "instruction": "pick a"}, 422,
     "scene.objects[0].category"),
    ({"scene": [], "instruction": "pick the can"}, 422, "scene"),
    ({"scene": EGG, "instruction": "pick the can", "strategy": "yolo"}, 422, "strategy"),
    ({"scene": EGG, "instruction": "pick the can", "policy": 1}, 422, "policy"),
])
def test_bad_ground_input_names_the_field(client, body, status, field):
    e = error_of(client.request, "POST", "/v1/ground", body)
    assert (e.status, e.field) == (status, field)
    assert e.reason


def test_not_json_and_not_an_object(server):
    import http.client
    c = http.client.HTTPConnection("127.0.0.1", server.config.port, timeout=10)
    for raw, status, reason in ((b"{nope", 400, "not valid JSON"), (b"[1, 2]", 422, "expected a JSON object"),
                                (b"", 422, "is empty"), (b"\xff\xfe", 400, "not UTF-8"),
                                (b"[" * 100000 + b"]" * 100000, 400, "nested too deeply")):
        c.request("POST", "/v1/ground", body=raw, headers={"Content-Type": "application/json"})
        r = c.getresponse()
        data = json.loads(r.read())
        assert r.status == status, (raw[:10], data)
        assert data["field"] == "body" and reason in data["reason"]
        assert data["error"] == f"body: {data['reason']}"
    c.request("GET", "/v1/nowhere")
    r = c.getresponse()
    assert r.status == 404 and json.loads(r.read())["field"] == "path"
    c.request("DELETE", "/v1/ground")
    r = c.getresponse()
    assert r.status == 405 and json.loads(r.read())["error"].startswith("path: ")
    c.close()


# -- limits ----------------------------------------------------------------------------------------

def test_limits_are_413_naming_the_field(small):
    c = Client(small.url)
    big = copy.deepcopy(EGG)
    base = big["objects"][0]
    big["objects"] = [dict(base, id=f"o{i}") for i in range(5)]
    e = error_of(c.ground, big, "pick the eggplant")
    assert (e.status, e.field) == (413, "scene.objects") and "limit of 4" in e.reason
    e = error_of(c.ground, EGG, "pick the eggplant " + "very " * 20)
    assert (e.status, e.field) == (413, "instruction")
    huge = dict(EGG, padding="x" * 30_000)
    e = error_of(c.ground, huge, "pick the can")
    assert (e.status, e.field) == (413, "body")
    # a chunked body (no Content-Length) is cut at the limit too
    import http.client
    h = http.client.HTTPConnection("127.0.0.1", small.config.port, timeout=10)
    payload = json.dumps({"scene": huge, "instruction": "pick the can"}).encode()
    h.request("POST", "/v1/ground", body=iter([payload[i:i + 4096] for i in range(0, len(payload), 4096)]),
              headers={"Content-Type": "application/json"}, encode_chunked=True)
    r = h.getresponse()
    assert r.status == 413 and json.loads(r.read())["field"] == "body"
    h.close()
    s = c.session(EGG, AMBIGUOUS)
    e = error_of(s.answer, "from the robot's point of view, please, thanks")
    assert (e.status, e.field) == (413, "reply")
    s.close()
    c.close()


def test_sessions_expire_and_are_bounded(small):
    c = Client(small.url)
    s1 = c.session(EGG, AMBIGUOUS)
    s2 = c.session(EGG, AMBIGUOUS)
    e = error_of(c.session, EGG, AMBIGUOUS)
    assert (e.status, e.field) == (429, "sessions")
    s2.close()
    s3 = c.session(EGG, AMBIGUOUS)  # room again
    time.sleep(3.3)
    for s in (s1, s3):
        e = error_of(s.refresh)
        assert (e.status, e.field) == (404, "session") and "expired" in e.reason
    assert c.health()["sessions"] == 0
    c.close()


# -- the token ---------------------------------------------------------------------------------------

def test_token_is_required_on_every_route(guarded):
    anon = Client(guarded.url)
    for method, path, body in (("GET", "/", None), ("GET", "/v1/health", None), ("GET", "/docs", None),
                               ("GET", "/openapi.json", None), ("GET", "/static/app.js", None),
                               ("POST", "/v1/parse", {"instruction": "pick the can"}),
                               ("POST", "/v1/ground", {"scene": EGG, "instruction": "pick the can"}),
                               ("POST", "/v1/sessions", {"scene": EGG, "instruction": "pick the can"}),
                               ("GET", "/v1/sessions/x", None), ("POST", "/v1/sessions/x/answer", {"option": 0}),
                               ("POST", "/v1/sessions/x/scene", {"scene": EGG}), ("DELETE", "/v1/sessions/x", None),
                               ("GET", "/v1/sessions/x/views/external.png", None), ("GET", "/v1/examples", None),
                               ("GET", "/v1/nowhere", None)):
        e = error_of(anon.request, method, path, body)
        assert (e.status, e.field) == (401, "authorization"), path
    wrong = Client(guarded.url, token="s3cret-tokem")
    assert error_of(wrong.health).status == 401
    ok = Client(guarded.url, token="s3cret-token")
    assert ok.ground(EGG, "pick the can")["primitives"][0]["decision"] == "execute"
    s = ok.session(EGG, AMBIGUOUS)
    # the page's <img>, <script> and <link> cannot send headers: ?access_token= works too
    status, body, _ = anon.request_raw("GET", f"/v1/sessions/{s.id}/views/external.png?access_token=s3cret-token")
    assert status in (200, 501)
    status, body, _ = anon.request_raw("GET", "/?access_token=s3cret-token")
    assert status == 200 and b"static/app.js?access_token=s3cret-token" in body
    for c in (anon, wrong, ok):
        c.close()


# -- sessions: the clarification loop -----------------------------------------------------------------

def test_session_loop_clarify_answer_execute_scene_done(client):
    ins = "pick the eggplant left of the can and put it in the bowl"
    s = client.session(EGG, ins)
    assert s.status == "clarify" and s.state["n_primitives"] == 2
    listed = {x["id"]: x for x in client.request("GET", "/v1/sessions")["sessions"]}
    assert listed[s.id]["status"] == "clarify" and listed[s.id]["instruction"] == ins
    assert client.attach(s.id).question == s.question
    q = s.question
    assert q["primitive"] == 0 and q["reason"] == "frame-ambiguous"
    assert [o["value"] for o in q["options"]] == ["robot", "external"]
    s.answer("hmm")  # says nothing usable: the question stays, with a notice
    assert s.status == "clarify" and s.state["notice"].startswith("sorry, I did not understand")
    s.answer("from the robot's point of view")
    assert s.status == "execute"
    pick, place = s.cleared
    assert (pick["action"], pick["target"]) == ("pick", "eggplant_1")
    assert (place["action"], place["referent"]) == ("place", "bowl_1")
    # the robot picked: it pushes its observation with the eggplant in the gripper
    after_pick = dict(copy.deepcopy(EGG), held="eggplant_1")
    e = error_of(s.push_scene, after_pick, executed=3)
    assert (e.status, e.field) == (422, "executed")
    s.push_scene(after_pick, executed=1)
    assert s.status == "execute" and s.state["step"] == 1
    assert [c["action"] for c in s.result["primitives"]] == ["place"]
    assert s.result["primitives"][0]["referent"] == "bowl_1"
    s.push_scene(EGG, executed=1)
    assert s.status == "done" and s.result["primitives"] == []
    e = error_of(s.answer, option=0)
    assert (e.status, e.field) == (409, "session")
    e = error_of(s.push_scene, EGG)
    assert e.status == 409
    hist = s.history()
    assert [h["event"] for h in hist] == ["create", "answer", "answer", "scene", "scene"]
    assert [h["status"] for h in hist] == ["clarify", "clarify", "execute", "execute", "done"]
    assert hist[1]["notice"] and hist[2]["reply"] == "from the robot's point of view"
    assert client.request("GET", f"/v1/sessions/{s.id}/scene")["held"] is None
    s.close()
    assert error_of(s.refresh).status == 404


def test_session_option_answer_equals_the_library(client):
    from refguard import apply_answer, ground_primitive, load_scene, parse
    from refguard.language.query import OptionAnswer
    s = client.session(EGG, AMBIGUOUS)
    e = error_of(s.answer, option=7)
    assert (e.status, e.field) == (422, "option")
    e = error_of(client.request, "POST", f"/v1/sessions/{s.id}/answer", {"option": 0, "reply": "x"})
    assert e.field == "reply"
    e = error_of(client.request, "POST", f"/v1/sessions/{s.id}/answer", {"option": True})
    assert e.field == "option"
    s.answer(option=1)  # from the camera's view
    scene = load_scene(SCENES / "eggplants_frames.json")
    c = ground_primitive(scene, parse(AMBIGUOUS).primitives[0])
    want = ground_primitive(scene, apply_answer(c, OptionAnswer(1), scene)).to_json()
    assert s.result["primitives"] == [want]
    assert s.status == "execute" and want["target"] == "eggplant_2"


def test_session_rejection_aborts(client):
    s = client.session(EGG, AMBIGUOUS)
    s.answer("neither")
    assert s.status == "abort" and s.result["primitives"][0]["reason"] == "user-rejected"
    assert error_of(s.answer, option=0).status == 409


def test_session_reobserve_keeps_the_answer_and_bad_scene_is_refused(client):
    s = client.session(EGG, AMBIGUOUS)
    e = error_of(s.push_scene, {"schema": "refguard.scene/v1", "objects": "x"})
    assert (e.status, e.field) == (422, "scene.objects")
    s.answer(option=0)
    moved = copy.deepcopy(EGG)
    moved["objects"][0]["position"][0] += 0.02  # a re-observation: nothing executed
    s.push_scene(moved)
    assert s.status == "execute" and s.state["step"] == 0 and s.cleared[0]["target"] == "eggplant_1"
    assert error_of(client.request, "POST", f"/v1/sessions/{s.id}/scene", {"scene": EGG, "executed": -1}).field \
        == "executed"
    assert error_of(client.request, "GET", "/v1/sessions/nope").status == 404


def test_session_of_an_unparsable_instruction(client):
    s = client.session(EGG, "hello there")
    assert s.status == "error" and s.result["error"] and s.question is None


def test_camera_view_png(client):
    pytest.importorskip("PIL", reason="camera views need Pillow (sim extra)")
    s = client.session(EGG, AMBIGUOUS)
    status, png, ctype = client.request_raw("GET", f"/v1/sessions/{s.id}/views/external.png")
    assert status == 200 and ctype == "image/png" and png[:8] == b"\x89PNG\r\n\x1a\n"
    e = error_of(client.request, "GET", f"/v1/sessions/{s.id}/views/wrist.png")
    assert (e.status, e.field) == (404, "camera")


def test_concurrent_sessions_are_independent(server):
    """8 threads, each its own session and answer; no answer leaks into another session."""
    out, errors = {}, []

    def run(k: int) -> None:
        c = Client(server.url)
        try:
            s = c.session(EGG, AMBIGUOUS)
            s.answer(option=k % 2)
            out[k] = (s.id, s.cleared[0]["target"])
        except Exception as e:  # reported below
            errors.append(e)
        finally:
            c.close()

    ts = [threading.Thread(target=run, args=(k,)) for k in range(8)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert not errors
    assert len({sid for sid, _ in out.values()}) == 8
    assert all(t == ("eggplant_1" if k % 2 == 0 else "eggplant_2") for k, (_, t) in out.items())


# -- the client ----------------------------------------------------------------------------------------

def test_client_errors_are_clear():
    with pytest.raises(Exception, match="base_url"):
        Client("ftp://x")
    c = Client(f"http://127.0.0.1:{free_port()}", timeout=2)
    with pytest.raises(ConnectionError):
        c.health()
    with pytest.raises(Exception, match="scene"):
        c.ground(42, "pick the can")


def test_client_accepts_scene_objects_and_paths(client):
    from refguard import load_scene
    a = client.ground(load_scene(SCENES / "eggplants_frames.json"), "pick the can")
    b = client.ground(str(SCENES / "eggplants_frames.json"), "pick the can")
    assert a == b and a["primitives"][0]["target"] == "can_1"


# -- the command: warning off loopback, env token, clean shutdown --------------------------------------

def test_run_warns_when_not_on_loopback(monkeypatch, caplog):
    import uvicorn
    from refguard.serve import app as app_mod
    monkeypatch.setattr(uvicorn.Server, "run", lambda self: None)
    with caplog.at_level("WARNING", logger="refguard.serve"):
        app_mod.run(ServeConfig(host="0.0.0.0", port=free_port()))
    assert any("reachable from other machines" in r.message and "--token" in r.message for r in caplog.records)
    caplog.clear()
    with caplog.at_level("WARNING", logger="refguard.serve"):
        app_mod.run(ServeConfig(host="127.0.0.1", port=free_port()))
    assert not caplog.records


def test_serve_command_token_from_env_and_clean_sigterm():
    port = free_port()
    env = dict(os.environ, REFGUARD_SERVE_TOKEN="env-token")
    p = subprocess.Popen([sys.executable, "-m", "refguard.cli", "serve", "--port", str(port)], cwd=ROOT, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        c = Client(f"http://127.0.0.1:{port}", token="env-token", timeout=5)
        t0 = time.monotonic()
        while True:
            try:
                c.health()
                break
            except ConnectionError:
                assert p.poll() is None and time.monotonic() - t0 < 60, "server did not start"
                time.sleep(0.2)
        assert error_of(Client(f"http://127.0.0.1:{port}").health).status == 401
        assert c.ground(EGG, "pick the can")["primitives"][0]["target"] == "can_1"
        c.close()
        p.send_signal(signal.SIGTERM)
        out, _ = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
            p.communicate()
    assert p.returncode in (0, -signal.SIGTERM), out  # uvicorn re-raises the signal after its shutdown
    assert "token required" in out and "Shutting down" in out and "Traceback" not in out


def test_serve_command_refuses_bad_options(capsys):
    from refguard.cli import main
    assert main(["serve", "--port", "99999"]) == 2
    assert capsys.readouterr().err.startswith("error: port:")
    assert main(["serve", "--scenes", "/nonexistent"]) == 2
    assert "--scenes: not a directory" in capsys.readouterr().err
    assert main(["serve", "--max-objects", "0"]) == 2
    assert capsys.readouterr().err.startswith("error: max_objects:")


def test_readme_client_example_prints_what_it_says(server):
    """The README's client block, pointed at this test's server, prints what its comments say."""
    import contextlib
    import io
    import re
    readme = (ROOT / "README.md").read_text()
    start = readme.index("## Service and browser page")
    code = re.search(r"```python\n(.*?)```", readme[start:], re.S).group(1)
    assert "http://127.0.0.1:8000" in code
    code = code.replace("http://127.0.0.1:8000", server.url)
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(code, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    said = [line.split("# ", 1)[1] for line in code.splitlines() if line.startswith("print(") and "# " in line]
    got = out.getvalue().splitlines()
    assert len(got) == len(said)
    for g, s in zip(got, said):
        assert g.startswith(s.split("...")[0]), (g, s)


def test_shutdown_finishes_requests_in_flight(monkeypatch):
    """Stopping the server (what SIGTERM does) lets a request that is being handled finish."""
    from refguard.serve import core
    started, real = threading.Event(), core.handle_ground

    def slow(body, config):
        started.set()
        time.sleep(1.0)
        return real(body, config)

    monkeypatch.setattr(core, "handle_ground", slow)
    srv = ThreadedServer(ServeConfig(port=0)).start()
    got = {}

    def call():
        try:
            got["r"] = Client(srv.url, timeout=30).ground(EGG, "pick the can")
        except Exception as e:  # asserted below
            got["r"] = e

    t = threading.Thread(target=call)
    t.start()
    assert started.wait(20)
    t0 = time.monotonic()
    srv.stop()
    t.join(30)
    assert isinstance(got["r"], dict) and got["r"]["primitives"][0]["target"] == "can_1"
    assert time.monotonic() - t0 >= 0.5  # the stop waited for the request
    with pytest.raises(ConnectionError):
        Client(srv.url, timeout=2).health()


def test_fuzzed_bodies_never_500(server):
    """Seeded mutations of a valid ground body (values replaced by other JSON types, keys
    dropped): the answer is 200 or a 4xx with 'field: reason', never a 500."""
    import random
    rng = random.Random(13)
    junk = [None, True, 0, -1, 1e308, "", "x" * 50, [], [1, 2], {}, {"a": 1}, [[0] * 4] * 4, float("nan")]
    c = Client(server.url)

    def paths(v, prefix=()):
        yield prefix
        if isinstance(v, dict):
            for k, x in v.items():
                yield from paths(x, prefix + (k,))
        elif isinstance(v, list):
            for i, x in enumerate(v):
                yield from paths(x, prefix + (i,))

    base = {"scene": EGG, "instruction": AMBIGUOUS}
    all_paths = [p for p in paths(base) if p]
    for _ in range(120):
        body = copy.deepcopy(base)
        for _k in range(rng.randint(1, 3)):
            p = rng.choice(all_paths)
            parent = body
            try:
                for key in p[:-1]:
                    parent = parent[key]
                if rng.random() < 0.2 and isinstance(parent, dict):
                    parent.pop(p[-1], None)
                else:
                    parent[p[-1]] = rng.choice(junk)
            except (KeyError, IndexError, TypeError):
                continue
        try:
            status, payload, _ = c.request_raw("POST", "/v1/ground", body)
        except ValueError:  # NaN is not JSON the client can send: skip that draw
            continue
        data = json.loads(payload)
        assert status in (200, 400, 413, 422), (status, data)
        if status != 200:
            assert data["error"] == f"{data['field']}: {data['reason']}" and data["field"]
    c.close()


def test_llm_parser_failure_is_a_502_naming_the_parser(client, monkeypatch):
    for k in list(os.environ):
        if k.startswith("REFGUARD_LLM_"):
            monkeypatch.delenv(k)
    monkeypatch.setenv("REFGUARD_LLM_BASE_URL", f"http://127.0.0.1:{free_port()}/v1")
    monkeypatch.setenv("REFGUARD_LLM_MODEL", "none")
    e = error_of(client.parse, "pick the can", parser="llm")
    assert (e.status, e.field) == (502, "parser") and e.reason
    e = error_of(client.ground, EGG, "pick the can", parser="llm")
    assert (e.status, e.field) == (502, "parser")


def test_every_route_is_known_to_these_tests():
    """A new route must be added here, and exercised above (or in test_serve_sim.py)."""
    from refguard.serve.app import create_app
    app = create_app(ServeConfig())
    got = {(m, r.path) for r in app.routes for m in (getattr(r, "methods", None) or {"MOUNT"})
           if m not in ("HEAD", "OPTIONS")}
    want = {("GET", "/v1/health"), ("POST", "/v1/parse"), ("POST", "/v1/ground"), ("POST", "/v1/sessions"),
            ("GET", "/v1/sessions"),
            ("GET", "/v1/sessions/{session_id}"), ("POST", "/v1/sessions/{session_id}/answer"),
            ("POST", "/v1/sessions/{session_id}/scene"), ("GET", "/v1/sessions/{session_id}/scene"),
            ("GET", "/v1/sessions/{session_id}/views/{camera}.png"), ("DELETE", "/v1/sessions/{session_id}"),
            ("GET", "/v1/examples"), ("GET", "/v1/examples/{name}"), ("GET", "/"), ("MOUNT", "/static"),
            ("GET", "/openapi.json"), ("GET", "/docs"), ("GET", "/docs/oauth2-redirect"),
            ("MOUNT", "/docs-assets"),
            ("POST", "/v1/sim/episodes"), ("GET", "/v1/sim/episodes/{eid}"),
            ("POST", "/v1/sim/episodes/{eid}/answer"), ("GET", "/v1/sim/episodes/{eid}/frames/{n}.png"),
            ("GET", "/v1/sim/episodes/{eid}/events")}
    assert got <= want, sorted(got - want)
    assert {p for p in want if p[0] != "MOUNT" and "docs" not in p[1]} - got <= {
        p for p in want if "/sim/" in p[1]}  # the sim routes need the runtime to import


def test_client_reconnects_after_the_servers_idle_timeout():
    with ThreadedServer(ServeConfig(port=0), keep_alive_s=0.3) as srv:
        c = Client(srv.url)
        assert c.health()["status"] == "ok"
        time.sleep(0.8)  # the server closed the idle keep-alive connection
        assert c.ground(EGG, "pick the can")["primitives"][0]["target"] == "can_1"
        c.close()


PROGRAM_CASES = (
    "put both eggplants in the bowl",
    "pick up all the eggplants and put them in the bowl",
    "pick the eggplant and put it in the bowl, then put the can to its right",
    "pick the eggplant upside down",
    "pick the other eggplant",
    "put the can in the bowl and the eggplant next to it",
)


def test_a_new_session_grounds_exactly_as_ground_program(client):
    """Without answers a session's result is /v1/ground's (= the CLI's) on every load-test
    case and on programs with plural expansion, destination references and unparsed words."""
    from refguard.serve.loadtest import INSTRUCTIONS
    for scene in (EGG, PEPPERS):
        for ins in INSTRUCTIONS + PROGRAM_CASES:
            s = client.session(scene, ins)
            assert s.result == client.ground(scene, ins), (ins, s.result)
            s.close()


def test_session_plural_program_runs_member_by_member(client):
    """'put both eggplants in the bowl': pick/place per member; the robot reports each."""
    s = client.session(EGG, "put both eggplants in the bowl")
    assert s.result == client.ground(EGG, "put both eggplants in the bowl")
    done = []
    world = copy.deepcopy(EGG)
    for _ in range(8):
        if s.status != "execute":
            break
        c = s.cleared[0]
        done.append((c["action"], c["target"]))
        world["held"] = c["target"] if c["action"] == "pick" else None
        s.push_scene(world, executed=1)
    assert s.status == "done", (s.status, done, s.result)
    assert [a for a, _ in done] == ["pick", "place", "pick", "place"]
    assert {t for a, t in done if a == "pick"} == {"eggplant_1", "eggplant_2"}


def test_cross_site_requests_are_refused(server):
    """A web page elsewhere cannot drive the service: a POST must be application/json (a form
    or a no-preflight fetch is not), and on loopback the Host header must be loopback (DNS
    rebinding)."""
    import http.client
    body = json.dumps({"scene": EGG, "instruction": "pick the can"})
    for ctype in ("text/plain", "application/x-www-form-urlencoded", None):
        h = http.client.HTTPConnection("127.0.0.1", server.config.port, timeout=10)
        h.request("POST", "/v1/sessions", body=body, headers={"Content-Type": ctype} if ctype else {})
        r = h.getresponse()
        data = json.loads(r.read())
        assert (r.status, data["field"]) == (415, "content-type"), ctype
        h.close()
    for host, status in (("evil.example:8000", 403), ("127.0.0.1.nip.io", 403), ("localhost:1234", 200),
                         ("[::1]:8000", 200), ("127.0.0.1", 200)):
        h = http.client.HTTPConnection("127.0.0.1", server.config.port, timeout=10)
        h.putrequest("GET", "/v1/health", skip_host=True)
        h.putheader("Host", host)
        h.endheaders()
        r = h.getresponse()
        data = json.loads(r.read())
        assert r.status == status, (host, data)
        if status == 403:
            assert data["field"] == "host"
        h.close()

"""refguard serve: simulated episodes streamed as server-sent events (sim extra)."""

from __future__ import annotations

import threading

import pytest

pytest.importorskip("fastapi", reason="the serve extra (fastapi, uvicorn) is not installed")
pytest.importorskip("mujoco", reason="simulated episodes need the sim extra")

from refguard.client import Client, Episode, ServiceError  # noqa: E402
from refguard.serve import ServeConfig  # noqa: E402
from refguard.serve.app import ThreadedServer  # noqa: E402

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def server():
    with ThreadedServer(ServeConfig(port=0)) as srv:
        yield srv


class _Proc:
    """A subprocess server with the attributes ``stream`` reads (``url``, ``config.port``)."""

    def __init__(self, p):
        self.url, self.port = p.url, p.port

    @property
    def config(self):
        return self


@pytest.fixture(scope="module")
def sim_server():
    """The MuJoCo episodes run in a server process of their own: the simulator's GL context
    is process-wide, and this test process may already hold it on another thread (the
    other sim tests render on the main thread)."""
    from refguard.serve.loadtest import ServerProcess
    with ServerProcess() as p:
        yield _Proc(p)


def stream(server, ep_id: str, *, answer=None, last_event_id: int | None = None, timeout: float = 300):
    """Read the event stream to its close with the client; ``answer(question) -> body``
    replies to questions. Returns ``[{"id", "event", "data"}]``."""
    c = Client(server.url)
    ep = Episode(c, {"id": ep_id})
    events = []
    for eid, kind, data in ep.events(last_event_id=last_event_id, timeout=timeout):
        events.append({"id": eid, "event": kind, "data": data})
        if kind == "awaiting-answer" and answer is not None:
            ep.answer(**answer(data["question"]))
    return events


@pytest.mark.parametrize("env", ["scene", "sim", "sim-again"])
def test_episode_streams_question_answer_execution(request, env):
    server = request.getfixturevalue("sim_server" if env.startswith("sim") else "server")
    env = env.split("-")[0]  # a second MuJoCo episode in the same server renders too
    c = Client(server.url)
    handle = c.episode("pick the eggplant left of the can", seed=1, env=env)
    ep = handle.state
    assert ep["status"] in ("starting", "running") and ep["events_url"].endswith("/events")
    events = stream(server, ep["id"], answer=lambda q: {"option": 0})
    types = [e["event"] for e in events]
    for t in ("start", "observation", "contract", "awaiting-answer", "question", "answer", "execution", "outcome",
              "end", "close"):
        assert t in types, (t, types)
    assert types.index("awaiting-answer") < types.index("answer") < types.index("execution")
    assert [e["id"] for e in events] == list(range(len(events)))
    asked = next(e for e in events if e["event"] == "awaiting-answer")["data"]["question"]
    assert asked["text"] and len(asked["options"]) >= 2
    out = next(e for e in events if e["event"] == "outcome")["data"]["primitive"]
    assert out["outcome"] == "executed" and out["target"] == asked["options"][0]["value"]
    assert events[-1]["data"]["status"] == "finished"
    frames = [f for e in events for f in e["data"].get("frames", [])]
    assert frames
    status, png, ctype = c.request_raw("GET", frames[-1])
    assert status == 200 and ctype == "image/png" and png[:4] == b"\x89PNG"
    if env == "sim":  # both cameras' rendered images at each grounding
        assert len(next(e for e in events if e["event"] == "contract")["data"]["frames"]) == 2
    # resume after an event id: the rest of the stream only
    rest = stream(server, ep["id"], last_event_id=events[-3]["id"])
    assert [e["id"] for e in rest] == [e["id"] for e in events[-2:]]
    snap = c.request("GET", f"/v1/sim/episodes/{ep['id']}")
    assert snap["status"] == "finished" and snap["n_events"] == len(events)


def test_one_episode_at_a_time_timeout_and_bad_input(server):
    c = Client(server.url)
    ep = c.request("POST", "/v1/sim/episodes", {"instruction": "pick the eggplant left of the can", "seed": 1,
                                                "env": "scene", "answer_timeout_s": 1.0})
    with pytest.raises(ServiceError) as e:
        c.request("POST", "/v1/sim/episodes", {"instruction": "pick the can", "env": "scene"})
    assert (e.value.status, e.value.field) == (429, "episodes")
    events = stream(server, ep["id"])  # nobody answers: "never mind" after 1 s
    ans = next(e for e in events if e["event"] == "answer")["data"]
    assert ans["reply"] == "never mind"
    out = next(e for e in events if e["event"] == "outcome")["data"]["primitive"]
    assert out["reason"] == "user-rejected"
    with pytest.raises(ServiceError) as e:
        c.request("POST", f"/v1/sim/episodes/{ep['id']}/answer", {"option": 0})
    assert (e.value.status, e.value.field) == (409, "episode")
    for body, field in (({"option": True}, "option"), ({"option": 0, "reply": "x"}, "reply"), ({}, "reply")):
        with pytest.raises(ServiceError) as e:  # the session answer's rule (serve.app.reply_or_option)
            c.request("POST", f"/v1/sim/episodes/{ep['id']}/answer", body)
        assert (e.value.status, e.value.field) == (422, field)
    for body, field in (({"instruction": "pick the can", "env": "real"}, "env"),
                        ({"instruction": "pick the can", "seed": -1}, "seed"),
                        ({"instruction": "pick the can", "objects": {"dragon": 1}}, "objects"),
                        ({"instruction": "pick the can", "objects": []}, "objects"),
                        ({"instruction": "pick the can", "answer_timeout_s": 0}, "answer_timeout_s"),
                        ({"seed": 1}, "instruction")):
        with pytest.raises(ServiceError) as e:
            c.request("POST", "/v1/sim/episodes", body)
        assert (e.value.status, e.value.field) == (422, field)
    with pytest.raises(ServiceError) as e:
        c.request("GET", "/v1/sim/episodes/nope/events")
    assert e.value.status == 404


def test_shutdown_ends_streams_and_waiting_episodes_promptly():
    """A stream is open and the robot waits for an answer (300 s timeout): stopping the
    server ends the stream and the wait at once instead of holding the shutdown."""
    srv = ThreadedServer(ServeConfig(port=0)).start()
    c = Client(srv.url)
    ep = c.request("POST", "/v1/sim/episodes", {"instruction": "pick the eggplant left of the can", "seed": 1,
                                                "env": "scene"})
    got = {}

    def read():
        got["events"] = stream(srv, ep["id"], timeout=60)

    t = threading.Thread(target=read)
    t.start()
    import time
    t_wait = time.monotonic()
    while c.request("GET", f"/v1/sim/episodes/{ep['id']}")["status"] != "awaiting-answer":
        assert time.monotonic() - t_wait < 60
        time.sleep(0.05)
    t0 = time.monotonic()
    srv.stop()
    t.join(30)
    assert time.monotonic() - t0 < 5.0
    events = got["events"]
    assert events[-1]["event"] == "close" and events[-1]["data"]["status"] in ("server-shutdown", "finished")

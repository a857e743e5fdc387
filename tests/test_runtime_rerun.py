"""The optional Rerun logger: against a stand-in module that records the calls, and, when
rerun-sdk is installed, writing a real .rrd file."""

from __future__ import annotations

import types

import pytest

from refguard.eval.rules import judge
from refguard.runtime.agent import Agent
from refguard.runtime.rerun_log import RerunLogger

from test_runtime_kit import env_for, intents, o, world


class FakeRR:
    def __init__(self):
        self.logged: list[tuple[str, object]] = []
        self.times: list[int] = []
        outer = self

        class RecordingStream:
            def __init__(self, app, recording_id=None):
                self.app = app
                self.saved = None

            def save(self, path):
                self.saved = path

            def spawn(self):
                pass

        self.RecordingStream = RecordingStream
        for name in ("Boxes3D", "Points3D", "TextLog"):
            setattr(self, name, (lambda n: (lambda *a, **k: (n, a, k)))(name))

    def log(self, path, archetype, recording=None):
        self.logged.append((path, archetype))

    def set_time(self, timeline, *, sequence=None, recording=None):
        self.times.append(sequence)


def test_logger_maps_events_to_entities():
    rr = FakeRR()
    logger = RerunLogger(module=rr, save_path="x.rrd")
    assert logger.rec.saved == "x.rrd"
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("bowl_1", "bowl", 0.60, -0.10))
    rec = Agent(observers=[logger]).run("Pick the lemon and put it in the bowl.", env_for(w))
    paths = {p for p, _ in rr.logged}
    assert {"world/observed", "world/belief", "world/plan", "log"} <= paths
    assert rr.times == sorted(rr.times) and len(rr.times) == len(rec.events)
    boxes = [a for p, a in rr.logged if p == "world/belief"]
    assert any("lemon_1 B=1.00" in k["labels"] for _, _, k in boxes)
    texts = [a[1][0] for p, a in rr.logged if p == "log"]
    assert any(t.startswith("[1] pick: execute") for t in texts)
    assert any("contract check passed" in t for t in texts)


def test_logger_failure_never_breaks_an_episode():
    class Broken:
        def on_event(self, event, payload):
            raise RuntimeError("viewer went away")

    w = world(o("lemon_1", "lemon", 0.42, 0.15))
    rec = Agent(observers=[Broken()]).run("Pick the lemon.", env_for(w), truth=intents(("lemon_1",)), judge=judge)
    assert rec.outcome == "C"


def test_real_rerun_recording(tmp_path, caplog):
    pytest.importorskip("rerun", reason="the rerun extra (rerun-sdk) is not installed")
    path = tmp_path / "episode.rrd"
    logger = RerunLogger(save_path=str(path), recording_id="test")
    w = world(o("lemon_1", "lemon", 0.42, 0.15), o("bowl_1", "bowl", 0.60, -0.10))
    Agent(observers=[logger]).run("Pick the lemon and put it in the bowl.", env_for(w))
    logger.rec.flush()
    assert path.exists() and path.stat().st_size > 1000
    assert not [r for r in caplog.records if "event observer" in r.getMessage()], caplog.text
    assert logger.events > 10

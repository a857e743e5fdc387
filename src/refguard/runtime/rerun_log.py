"""Optional Rerun logger for episodes (extra ``rerun``: ``pip install refguard[rerun]``).

:class:`RerunLogger` is an event observer (pass it to :class:`refguard.runtime.agent.Agent`
as ``observers=[RerunLogger(save_path="episode.rrd")]``). On the ``event`` timeline (the
record's event index) it logs

- ``world/observed``: the fused scene's boxes (``Boxes3D``; memory nodes grey, the held
  object blue), labelled ``id category``;
- ``world/belief``: the candidates of each grounding, labelled with B_T, the executed
  referent green;
- ``world/plan``: the grasp point or the placement goal (``Points3D``);
- ``log``: one ``TextLog`` line per decision, question, answer, check and motion.

The ``rerun`` module is imported only when a logger is made; ``module=`` lets tests pass a
stand-in that records the calls.
"""

from __future__ import annotations

import importlib
import math
from typing import Any

from ..errors import ConfigError
from ..scene import Scene

GREY = (150, 150, 150, 255)
BLUE = (60, 110, 220, 255)
GREEN = (40, 180, 80, 255)
ORANGE = (240, 140, 30, 255)
WHITE = (230, 230, 230, 255)


def _import_rerun():
    try:
        return importlib.import_module("rerun")
    except ImportError:
        raise ConfigError("rerun", "the Rerun logger needs rerun-sdk: pip install 'refguard[rerun]'") from None


def _quat(yaw: float) -> list[float]:
    """Rotation about z by yaw as an (x, y, z, w) quaternion."""
    return [0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)]


class RerunLogger:
    """Logs episode events to a Rerun recording (module docstring).

    ``save_path``: write an ``.rrd`` file; ``spawn``: open a viewer (needs a display);
    neither: keep the data in the recording's memory buffer.
    """

    def __init__(self, *, application_id: str = "refguard", recording_id: str | None = None,
                 save_path: str | None = None, spawn: bool = False, module: Any = None):
        self.rr = module if module is not None else _import_rerun()
        self.rec = self.rr.RecordingStream(application_id, recording_id=recording_id)
        if save_path is not None:
            self.rec.save(str(save_path))
        elif spawn:
            self.rec.spawn()
        self.events = 0

    # ------------------------------------------------------------------ helpers
    def _log(self, path: str, archetype) -> None:
        self.rr.log(path, archetype, recording=self.rec)

    def _text(self, text: str, level: str = "INFO") -> None:
        self._log("log", self.rr.TextLog(text, level=level))

    def _boxes(self, path: str, scene: Scene, ids=None, *, labels=None, colors=None) -> None:
        objs = [o for o in scene.objects if ids is None or o.id in ids]
        if not objs:
            self._log(path, self.rr.Boxes3D(centers=[], half_sizes=[]))
            return
        self._log(path, self.rr.Boxes3D(
            centers=[list(o.position) for o in objs],
            half_sizes=[[s / 2 for s in o.size] for o in objs],
            quaternions=[_quat(o.yaw) for o in objs],
            labels=labels(objs) if labels else [f"{o.id} {o.category}" for o in objs],
            colors=colors(objs) if colors else [BLUE if o.id == scene.held else GREY if o.memory else WHITE
                                                for o in objs]))

    # ------------------------------------------------------------------ observer
    def on_event(self, event: dict[str, Any], payload: dict[str, Any]) -> None:
        self.events += 1
        self.rr.set_time("event", sequence=int(event["i"]), recording=self.rec)
        kind, step = event["kind"], event.get("step")
        where = f"[{step + 1}] " if isinstance(step, int) else ""
        if kind == "start":
            self._text(f"instruction: {event.get('instruction')} (method {event.get('method', {}).get('name')})")
        elif kind == "observe" and payload.get("scene") is not None:
            self._boxes("world/observed", payload["scene"])
            self._text(f"{where}observe ({event.get('why')}) from {event.get('viewpoint', {}).get('name')}: "
                       f"{event['scene']['n']} objects", "DEBUG")
        elif kind == "ground":
            c = payload.get("contract")
            scene = payload.get("scene")
            if c is not None and scene is not None:
                belief = dict(c.belief)
                ref = c.referent if c.executed else None
                self._boxes("world/belief", scene, set(belief) | ({ref} if ref else set()),
                            labels=lambda objs: [f"{o.id} B={belief.get(o.id, 0.0):.2f}" for o in objs],
                            colors=lambda objs: [GREEN if o.id == ref else ORANGE for o in objs])
                self._text(f"{where}{c.action}: {c.decision} ({c.reason})"
                           + (f" -> {c.referent}" if c.executed else f": {c.detail}" if c.detail else ""),
                           "INFO" if c.executed else "WARN")
        elif kind == "plan":
            plan = payload.get("plan")
            if plan is not None:
                p = plan.grasp.position if plan.kind == "pick" else plan.position
                self._log("world/plan", self.rr.Points3D([list(p)], radii=[0.012], colors=[GREEN],
                                                         labels=[f"{plan.kind} {plan.object_id}"]))
            else:
                res = event.get("result", {})
                self._text(f"{where}plan refused: {res.get('route')} ({res.get('reason')}): {res.get('detail')}", "WARN")
        elif kind == "verify":
            r = event["result"]
            bad = [c["name"] for c in r["checks"] if not c["ok"]]
            self._text(f"{where}contract check " + ("passed" if r["ok"] else f"failed ({', '.join(bad)}) -> "
                                                     f"{r['route']} ({r['reason']})"),
                       "INFO" if r["ok"] else "WARN")
        elif kind == "question":
            self._text(f"{where}robot asks: {event['question']['text']}")
        elif kind == "answer" and "reply" in event:
            self._text(f"{where}user: {event['reply']} -> {event['answer'].get('type')}")
        elif kind == "reobserve":
            ch = event.get("choice") or {}
            self._text(f"{where}reobserve ({event.get('reason')}) -> {ch.get('viewpoint', {}).get('name', 'here')}")
        elif kind == "motion":
            o = event["outcome"]
            self._text(f"{where}{event['plan']['kind']}: {'ok' if o['ok'] else o['reason']} {o['detail']}",
                       "INFO" if o["ok"] else "ERROR")
        elif kind == "perturb":
            self._text(f"{where}perturbation: {event.get('what', event.get('hook'))}", "WARN")
        elif kind == "end":
            self._text(f"episode {event.get('outcome') or event.get('error')}: {event.get('counts')}")

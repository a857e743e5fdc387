"""PNG renders of an episode, written as the events happen.

:class:`SnapshotWriter` is an event observer (see :class:`refguard.runtime.record.Recorder`):

- ``00-initial.png``: the first observation;
- ``NN-step<k>-<decision>.png``: at every grounding, the current view with the referent
  belief drawn on the candidates (the executed referent green), captioned with the
  decision and reason;
- ``NN-step<k>-after.png``: the view after each motion's scene update.

With a :class:`~refguard.runtime.sim_env.SimEnv` the images are the external camera's
rendered frames (boxes projected with :func:`refguard.sim.overlay.draw_candidates`); with
any other env a top-down matplotlib plot of the perceived scene is drawn instead.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np

from ..scene import Scene

log = logging.getLogger(__name__)


def top_down(scene: Scene, path: Path, *, belief: dict[str, float] | None = None, chosen: str | None = None,
             title: str = "") -> Path:
    """A top-down plot of ``scene`` (x up the page = away from the robot, y to the left)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    fig, ax = plt.subplots(figsize=(5, 4.2), dpi=100)
    belief = belief or {}
    for o in scene.objects:
        fp = o.footprint()
        xy = np.stack([-fp[:, 1], fp[:, 0]], axis=1)  # plot (-y, x): the robot's left on the left
        if o.id == chosen:
            color, lw = "tab:green", 2.5
        elif o.id in belief:
            color, lw = "tab:orange", 1.0 + 2.0 * belief[o.id]
        else:
            color, lw = "0.4", 0.8
        ax.add_patch(Polygon(xy, closed=True, fill=False, edgecolor=color, linewidth=lw,
                             linestyle=":" if o.memory else "-"))
        label = o.id + (f" {belief[o.id]:.2f}" if o.id in belief else "") + (" (held)" if o.id == scene.held else "")
        ax.text(-o.position[1], o.position[0], label, fontsize=7, ha="center", va="center")
    ax.set_xlim(-0.5, 0.5)
    ax.set_ylim(0.15, 0.85)
    ax.set_aspect("equal")
    ax.set_xlabel("-y (m, robot's right ->)")
    ax.set_ylabel("x (m, away from the robot)")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


class SnapshotWriter:
    """Writes the renders listed in the module docstring into ``out_dir``."""

    def __init__(self, env, out_dir: str | Path, *, camera: str = "external"):
        self.env = env
        self.out = Path(out_dir)
        self.camera = camera
        self.n = 0
        self.paths: list[Path] = []
        self._scene: Scene | None = None

    def _name(self, stem: str) -> Path:
        self.n += 1
        return self.out / f"{self.n:02d}-{stem}.png"

    def _image(self):
        get = getattr(self.env, "camera_image", None)
        return get(self.camera) if get is not None else None

    def _write(self, stem: str, scene: Scene | None, *, belief=None, chosen=None, caption_text: str = "") -> None:
        path = self._name(stem)
        img = self._image()
        try:
            if img is not None and scene is not None:
                from ..sim.overlay import caption, draw_candidates, save_png
                weights = {k: v for k, v in (belief or {}).items() if k in {o.id for o in scene.objects}}
                ch = chosen if chosen in {o.id for o in scene.objects} else None
                if self.camera in scene.camera_names:
                    img = draw_candidates(img, scene, self.camera, weights, chosen=ch)
                save_png(caption(img, caption_text), path)
            elif scene is not None:
                top_down(scene, path, belief=belief, chosen=chosen, title=caption_text)
            else:
                return
        except Exception as e:  # a render must never break an episode
            log.warning("could not write %s: %s", path, e)
            return
        self.paths.append(path)

    def on_event(self, event: dict[str, Any], payload: dict[str, Any]) -> None:
        kind = event["kind"]
        if kind == "observe":
            self._scene = payload.get("scene")
            why = event.get("why")
            if why == "initial":
                self._write("initial", self._scene, caption_text="initial observation")
            elif why == "scene-update":
                self._write(f"step{event['step']}-after", self._scene, caption_text=f"after primitive {event['step']}")
        elif kind == "ground":
            c = payload.get("contract")
            scene = payload.get("scene")
            if c is None or scene is None:
                return
            txt = f"primitive {event['step']}: {c.decision} ({c.reason})"
            if c.executed:
                txt += f" -> {c.referent}"
            self._write(f"step{event['step']}-{c.decision}", scene, belief=dict(c.belief),
                        chosen=c.referent if c.executed else None, caption_text=txt)

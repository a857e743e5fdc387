"""Users who answer clarification questions.

- :class:`TerminalUser` prints the question and reads a reply from the terminal;
- :class:`ScriptedUser` replies from a list (demos, tests);
- :class:`SimulatedUser` answers truthfully from ground truth, in plain words that go
  through the real reply parser (:func:`refguard.language.parse_reply`): "the red one",
  "the one near the plate", "the one on my left", "the second one", "from my view",
  "none of them". It never passes ids: it looks at where the question's options are
  (the robot points at them: :attr:`Question.positions`), matches them to the true
  objects, and describes the one it means.

What the user means is an :class:`Intent` per primitive, supplied by the episode
(:class:`EpisodeTruth`); the evaluation's perturbation hook may update it.
"""

from __future__ import annotations

import logging
import math
import sys
from dataclasses import dataclass
from typing import Callable, Protocol, Sequence, TextIO, runtime_checkable

import numpy as np

from ..errors import ConfigError
from ..frames import ROBOT, USER
from ..graph import SceneGraph
from ..scene import Scene
from .questions import Question

log = logging.getLogger(__name__)

STYLES = ("attribute", "relation", "position", "ordinal")
ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth")


@runtime_checkable
class User(Protocol):
    def ask(self, question: Question) -> str: ...


@dataclass(frozen=True)
class Intent:
    """What the user means by one primitive, as ground-truth ids.

    ``target``: the object acted on (pick target / placed object); ``referent``: the
    identity-critical instance (pick: the target; place: the destination); ``anchors``:
    the intended object per anchor phrase (None where any will do); ``frame``: the frame
    the user's directional words are meant in (a frame name of the scene); ``goal_frame``:
    for a directional place, the frame its goal is read in (None: ``frame``). The one
    intent type: the episode generator, the simulated user and the judge all use it.
    """

    target: str | None = None
    referent: str | None = None
    anchors: tuple[str | None, ...] = ()
    frame: str | None = None
    goal_frame: str | None = None

    def to_json(self) -> dict:
        d = {"target": self.target, "referent": self.referent, "anchors": list(self.anchors), "frame": self.frame}
        if self.goal_frame is not None:
            d["goal_frame"] = self.goal_frame
        return d


class EpisodeTruth:
    """The intents of an episode, one per primitive (mutable: a perturbation can change
    which physical object an instruction now refers to)."""

    def __init__(self, intents: Sequence[Intent]):
        self.intents = list(intents)

    def intent(self, step: int) -> Intent | None:
        return self.intents[step] if 0 <= step < len(self.intents) else None

    def set(self, step: int, intent: Intent) -> None:
        while len(self.intents) <= step:
            self.intents.append(Intent())
        self.intents[step] = intent

    def to_json(self) -> list:
        return [i.to_json() for i in self.intents]


class TerminalUser:
    """Asks on the terminal; ``input_fn``/``output`` are injectable for tests."""

    def __init__(self, *, input_fn: Callable[[str], str] | None = None, output: TextIO | None = None):
        self.input_fn = input_fn
        self.output = output

    def ask(self, question: Question) -> str:
        out = self.output if self.output is not None else sys.stdout
        print(f"robot: {question.text}", file=out, flush=True)
        read = self.input_fn if self.input_fn is not None else input
        try:
            return read("you> ")
        except EOFError:
            return "never mind"


class ScriptedUser:
    """Replies from a fixed list, in order; "never mind" when it runs out."""

    def __init__(self, replies: Sequence[str]):
        self.replies = list(replies)
        self.asked: list[Question] = []

    def ask(self, question: Question) -> str:
        self.asked.append(question)
        return self.replies.pop(0) if self.replies else "never mind"


def frame_words(frame: str, scene: Scene) -> str:
    """How a person names frame ``frame``: their own view (the user frame, or the camera
    a human-view cue maps to), the robot's, or the camera's."""
    if frame == USER or (scene.user is None and frame == scene.human_view_frame()):
        return "from my view"
    if frame == ROBOT:
        return "from the robot's view"
    return "from the camera's view"


class SimulatedUser:
    """Truthful answers from ground truth (module docstring).

    ``styles``: the ways of pointing out an object the user may use, tried in this order
    (``order="preference"``) or drawn at random among those that single the intended
    object out (``order="random"``, seeded). ``match_radius``: how far (m) an option's
    shown position may be from a true object to count as that object.
    """

    def __init__(self, env, truth: EpisodeTruth, *, seed: int = 0, styles: Sequence[str] = STYLES,
                 order: str = "random", match_radius: float = 0.08, landmark_gap: float = 0.10):
        for s in styles:
            if s not in STYLES:
                raise ConfigError("styles", f"unknown answer style {s!r} (use {', '.join(STYLES)})")
        if order not in ("random", "preference"):
            raise ConfigError("order", f"must be 'random' or 'preference', got {order!r}")
        self.env = env
        self.truth = truth
        self.styles = tuple(styles)
        self.order = order
        self.rng = np.random.default_rng(seed)
        self.match_radius = match_radius
        self.landmark_gap = landmark_gap
        self.log: list[tuple[str, str]] = []

    # ------------------------------------------------------------------ answering
    def ask(self, question: Question) -> str:
        reply = self._answer(question)
        self.log.append((question.text, reply))
        return reply

    def _answer(self, question: Question) -> str:
        gt = self.env.ground_truth()
        intent = self.truth.intent(question.step)
        if intent is None:
            return "I don't know"
        if question.kind == "frame":
            if intent.frame is None:
                return "I don't know"
            return frame_words(intent.frame, gt)
        want = self._wanted(question, intent)
        if want is None:
            return "any of them"
        mapped = self._map_options(question, gt)
        if question.kind == "attribute":
            v = _attr(gt, want, question.attribute or "color")
            values = [o.description for o in question.options]
            if v is not None and f"the {v} one" in values:
                return f"the {v} one"
            return "none of them"
        if question.kind == "relation":
            return self._relation_reply(question, want, gt)
        if want not in mapped:
            return "none of them"
        k = mapped.index(want)
        options = [(s, self._say(s, k, mapped, gt)) for s in self.styles]
        valid = [(s, r) for s, r in options if r is not None]
        if not valid:
            return f"the {ORDINALS[k]} one" if k < len(ORDINALS) else "I don't know"
        if self.order == "preference":
            return valid[0][1]
        return valid[int(self.rng.integers(len(valid)))][1]

    def _relation_reply(self, question: Question, want: str, gt: Scene) -> str:
        """Name the offered landmark the intended object is nearest to (if near one)."""
        table = [o for o in gt.objects if o.id != gt.held]
        g = SceneGraph(Scene(objects=tuple(table), cameras=gt.cameras, user=gt.user))
        if want not in g.index:
            return "none of them"
        best = None
        for o in question.options:
            cat = o.description[len("the one near the "):] if o.description.startswith("the one near the ") else None
            marks = [j for j, x in enumerate(table) if x.category == cat]
            if not marks:
                continue
            gap = float(g.gap_block(np.array([g.index[want]]), np.array(marks)).min())
            if gap <= self.landmark_gap and (best is None or gap < best[0]):
                best = (gap, o.description)
        return best[1] if best is not None else "none of them"

    def _wanted(self, question: Question, intent: Intent) -> str | None:
        if question.about_referent:
            return intent.referent if intent.referent is not None else intent.target
        k = int(question.options[0].anchor_index or 0)
        return intent.anchors[k] if k < len(intent.anchors) else None

    def _map_options(self, question: Question, gt: Scene) -> list[str | None]:
        """True object at each option's shown position (nearest within match_radius)."""
        table = [o for o in gt.objects if o.id != gt.held]
        out: list[str | None] = []
        for pos in question.positions:
            if pos is None or not table:
                out.append(None)
                continue
            d = [math.hypot(o.position[0] - pos[0], o.position[1] - pos[1]) for o in table]
            j = int(np.argmin(d))
            out.append(table[j].id if d[j] <= self.match_radius else None)
        return out

    def _say(self, style: str, k: int, mapped: list[str | None], gt: Scene) -> str | None:
        want = mapped[k]
        assert want is not None  # _answer found the wanted object at option k
        others = [m for i, m in enumerate(mapped) if i != k and m is not None]
        o = gt.get(want)
        if style == "ordinal":
            return f"the {ORDINALS[k]} one" if k < len(ORDINALS) else None
        if style == "attribute":
            c = o.attr("color")
            if c is None:
                return None
            if any(gt.get(x).attr("color") == c for x in others):
                return None
            return f"the {c} one"
        if style == "relation":
            return self._landmark(want, others, gt)
        if style == "position":
            return self._position(want, others, gt)
        return None

    def _landmark(self, want: str, others: list[str], gt: Scene) -> str | None:
        table = [o for o in gt.objects if o.id != gt.held]
        g = SceneGraph(Scene(objects=tuple(table), cameras=gt.cameras, user=gt.user))
        cats = [o.category for o in table]
        wi = g.index[want]
        oi = [g.index[x] for x in others if x in g.index]
        best = None
        for j, lm in enumerate(table):
            if lm.category == table[wi].category or cats.count(lm.category) != 1 or j == wi:
                continue
            gap = float(g.gap_block(np.array([wi]), np.array([j]))[0, 0])
            if gap > self.landmark_gap:
                continue
            rivals = g.gap_block(np.array(oi), np.array([j]))[:, 0] if oi else np.array([np.inf])
            if np.all(rivals > gap + 0.05) and (best is None or gap < best[0]):
                best = (gap, lm.category)
        return None if best is None else f"the one near the {best[1]}"

    def _position(self, want: str, others: list[str], gt: Scene, margin: float = 0.04) -> str | None:
        if not others:
            return None
        frame = gt.human_view_frame() or ROBOT
        M = gt.axes(frame).as_matrix()
        P = {x: M @ np.array(gt.get(x).position[:2]) for x in [want] + others}
        w = P[want]
        rights = [P[x][0] for x in others]
        fwds = [P[x][1] for x in others]
        if w[0] < min(rights) - margin:
            return "the one on my left"
        if w[0] > max(rights) + margin:
            return "the one on my right"
        if w[1] < min(fwds) - margin:
            return "the one closest to me"
        return None


def _attr(scene: Scene, oid: str, key: str) -> str | None:
    try:
        return scene.get(oid).attr(key)
    except KeyError:
        return None


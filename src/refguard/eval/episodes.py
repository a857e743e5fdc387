"""Episodes and outcomes of the evaluation suites.

An :class:`Episode` is everything a run needs and nothing a method may peek at except
the instruction and the observations: the true layout (:class:`~refguard.sim.types.ObjectSpec`
instances), the instruction text, its gold program, the generator's *semantic* reading of
each primitive (:class:`Step`, what the crisp ground-truth rules of :mod:`refguard.eval.rules`
evaluate), the intended referent of every primitive (or the hard-negative mark), an
optional post-grounding perturbation, the setting label and the seed.

An :class:`EpisodeOutcome` is what one method did on one episode: the episode-level class
C / I / F / D (correct execution, identity switch, low-level failure, defer) and one
:class:`PrimitiveRecord` per grounded primitive.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ..errors import ConfigError
from ..language.query import Program
from ..runtime.perturb import Insert, Move, Perturbation, Swap
from ..runtime.users import Intent
from ..scene import Camera, Intrinsics, ObjectNode, Scene
from ..sim.types import CAMERA_FOVY_DEG, CAMERA_HEIGHT, CAMERA_WIDTH, EXTERNAL_EYE, EXTERNAL_TARGET, ObjectSpec

#: Outcome classes (paper Section III-B): correct, identity switch, low-level failure, defer.
OUTCOMES = ("C", "I", "F", "D")

#: Perturbation kinds of S5 (paper appendix): target swapped, anchor moved, distractor inserted.
PERTURBATIONS = ("swap-target", "move-anchor", "insert-distractor")

#: Frame cues an episode step may carry (as in :mod:`refguard.language.query`).
CUES = ("robot", "user", "camera", "unspecified")

#: Catalogue category -> the words an instruction uses for it.
CATEGORY_WORDS = {"bell_pepper": "bell pepper"}


def category_text(category: str) -> str:
    """The words an instruction uses for a catalogue category (``bell_pepper`` -> ``bell pepper``)."""
    return CATEGORY_WORDS.get(category, category.replace("_", " "))


# ----------------------------------------------------------------------------------------
# The generator's semantic reading of a primitive (input to the crisp rules)
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Phrase:
    """A noun phrase as the generator means it: a catalogue category and an optional
    colour, or the held object (``held=True``, the pronoun "it")."""

    category: str | None = None
    color: str | None = None
    held: bool = False

    def __post_init__(self):
        if not self.held and not self.category:
            raise ConfigError("phrase.category", "a phrase needs a category unless it is the held object")

    def words(self) -> str:
        if self.held or self.category is None:  # a phrase without a category is the held object
            return "it"
        return f"{self.color} {category_text(self.category)}" if self.color else category_text(self.category)


@dataclass(frozen=True)
class Clause:
    """One anchor phrase with its relation; ``relates`` is ``"target"`` or the index of an
    earlier clause whose anchor it qualifies (``"the bowl near the cup"``)."""

    relation: str
    anchor: Phrase
    relates: str | int = "target"


@dataclass(frozen=True)
class Step:
    """The intended meaning of one primitive: action, target phrase, anchor clauses and
    frame cue. For ``place`` the first clause is the destination."""

    action: str
    target: Phrase
    clauses: tuple[Clause, ...] = ()
    cue: str = "unspecified"

    def __post_init__(self):
        if self.action not in ("pick", "place"):
            raise ConfigError("step.action", f"must be pick or place, got {self.action!r}")
        if self.cue not in CUES:
            raise ConfigError("step.cue", f"must be one of {', '.join(CUES)}, got {self.cue!r}")
        if self.action == "place" and not self.clauses:
            raise ConfigError("step.clauses", "a place step needs a destination clause")


@dataclass(frozen=True)
class EpisodePerturbation:
    """An episode's S5 scene change, applied after the first grounding and before execution.

    ``moves`` are (object id, new x, new y) and ``inserts`` new objects. The episode's
    ``intended`` is the answer in the *perturbed* scene (the instruction is read against
    the scene the robot acts in); ``intended_before`` the answer before the change.
    Environments apply it as :meth:`interventions` (the runtime's one perturbation type,
    :data:`refguard.runtime.perturb.Perturbation`); the simulator reports what such an
    intervention did to its bodies as a :class:`refguard.sim.perturb.PerturbationEffect`.
    """

    kind: str
    moves: tuple[tuple[str, float, float], ...] = ()
    inserts: tuple[ObjectSpec, ...] = ()
    intended_before: tuple[Intent, ...] = ()

    def __post_init__(self):
        if self.kind not in PERTURBATIONS:
            raise ConfigError("perturbation.kind", f"must be one of {', '.join(PERTURBATIONS)}, got {self.kind!r}")

    def interventions(self) -> tuple[Perturbation, ...]:
        """The change as environments apply it: ``swap-target`` -> one ``Swap`` of the two
        moved objects, ``move-anchor`` -> one ``Move`` to the new (x, y), ``insert-distractor``
        -> one ``Insert`` per new object (:mod:`refguard.runtime.perturb`)."""
        if self.kind == "swap-target":
            return (Swap(self.moves[0][0], self.moves[1][0]),)
        if self.kind == "move-anchor":
            oid, x, y = self.moves[0]
            return (Move(oid, (x, y)),)
        return tuple(Insert(spec_to_node(spec)) for spec in self.inserts)


@dataclass(frozen=True)
class Episode:
    """One seeded evaluation episode (see the module docstring).

    ``intended`` holds one :class:`~refguard.runtime.users.Intent` (``target``: the object
    moved, ``referent``: pick target / place destination, ``goal_frame``) per primitive for a solvable episode and is
    empty for a hard negative. ``condition`` names the template or hard-negative condition;
    ``clutter`` is the number of objects on the table.
    """

    id: str
    suite: str
    setting: str
    condition: str
    seed: int
    objects: tuple[ObjectSpec, ...]
    instruction: str
    steps: tuple[Step, ...]
    program: Program
    intended: tuple[Intent, ...] = ()
    hard_negative: bool = False
    perturbation: EpisodePerturbation | None = None
    meta: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self):
        if len(self.steps) != len(self.program.primitives):
            raise ConfigError("episode.program", "one gold primitive per step is required")
        if not self.hard_negative and len(self.intended) != len(self.steps):
            raise ConfigError("episode.intended", "a solvable episode needs one intended answer per primitive")
        ids = [o.id for o in self.objects]
        if len(set(ids)) != len(ids):
            raise ConfigError("episode.objects", "object ids must be unique")

    @property
    def clutter(self) -> int:
        return len(self.objects)

    @property
    def n_primitives(self) -> int:
        return len(self.steps)

    def spec(self, object_id: str) -> ObjectSpec:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def scene(self) -> Scene:
        """The ground-truth scene (perfect perception) of the initial layout."""
        return specs_to_scene(self.objects)

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id, "suite": self.suite, "setting": self.setting, "condition": self.condition,
            "seed": self.seed, "instruction": self.instruction, "hard_negative": self.hard_negative,
            "scene": self.scene().to_json(),
            "program": self.program.to_json(),
            "intended": [{"referent": i.referent, "moved": i.target, "goal_frame": i.goal_frame,
                          "anchors": list(i.anchors), "frame": i.frame} for i in self.intended],
            "perturbation": None if self.perturbation is None else {
                "kind": self.perturbation.kind,
                "moves": [list(m) for m in self.perturbation.moves],
                "inserts": [spec_to_node(s).to_json() for s in self.perturbation.inserts]},
            "meta": dict(self.meta),
        }


# ----------------------------------------------------------------------------------------
# Ground-truth scenes
# ----------------------------------------------------------------------------------------

def external_camera() -> Camera:
    """The calibrated external camera of every generated scene: the sim.types pose,
    640x480, fy = (H / 2) / tan(fovy / 2)."""
    from ..frames import look_at
    f = CAMERA_HEIGHT / 2 / math.tan(math.radians(CAMERA_FOVY_DEG) / 2)
    T = look_at(EXTERNAL_EYE, EXTERNAL_TARGET)
    return Camera("external", tuple(tuple(float(v) for v in row) for row in T),
                  Intrinsics(f, f, CAMERA_WIDTH / 2, CAMERA_HEIGHT / 2, CAMERA_WIDTH, CAMERA_HEIGHT))


def detector_label(category: str) -> str:
    """The label a perfect detector reports for a catalogue category (``bell_pepper`` ->
    ``pepper``), from the simulator's catalogue."""
    from ..sim.catalog import scene_label
    return scene_label(category)


def spec_to_node(spec: ObjectSpec, *, confidence: float = 1.0, visibility: float = 1.0) -> ObjectNode:
    attrs = (("color", spec.color),) if spec.color else ()
    (x, y, z), (sx, sy, sz) = spec.position, spec.size
    return ObjectNode(id=spec.id, category=detector_label(spec.category), position=(x, y, z),
                      size=(sx, sy, sz), yaw=float(spec.yaw), attributes=attrs,
                      confidence=confidence, visibility=visibility, graspable=spec.graspable,
                      receptacle=spec.receptacle)


def specs_to_scene(specs, *, held: str | None = None) -> Scene:
    return Scene(objects=tuple(spec_to_node(s) for s in specs), cameras=(external_camera(),), held=held)


# ----------------------------------------------------------------------------------------
# Outcomes
# ----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PrimitiveRecord:
    """What happened to one primitive: the final decision and reason, the perceived
    referent, the physical object acted on (None when nothing was executed or nothing was
    at the aimed pose), the intended referent, its class, and the questions and
    reobservations it took."""

    action: str
    decision: str
    reason: str
    referent: str | None
    acted_on: str | None
    intended: str | None
    outcome: str
    questions: int = 0
    reobservations: int = 0
    #: for an executed primitive whose motion failed: "<failure code>: <detail>" of the motion
    failure: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"action": self.action, "decision": self.decision, "reason": self.reason,
                "referent": self.referent, "acted_on": self.acted_on, "intended": self.intended,
                "outcome": self.outcome, "questions": self.questions, "reobservations": self.reobservations,
                **({"failure": self.failure} if self.failure else {})}


@dataclass(frozen=True)
class EpisodeOutcome:
    """One method on one episode. ``outcome`` is the episode class: I if any primitive was
    an identity switch, else F if any failed, else D if the episode stopped at a deferral,
    else C."""

    episode_id: str
    suite: str
    setting: str
    condition: str
    method: str
    hard_negative: bool
    clutter: int
    outcome: str
    primitives: tuple[PrimitiveRecord, ...] = ()
    n_primitives: int = 1
    seconds: float = field(default=0.0, compare=False)
    perturbation: str | None = None
    #: an exception that ended the episode ("Type: message"; the episode is then F) and its
    #: traceback; the manipulation phase counts (``runtime.record.PHASES``)
    error: str | None = None
    traceback: str | None = field(default=None, compare=False)
    phases: tuple[tuple[str, int], ...] = ()

    def __post_init__(self):
        if self.outcome not in OUTCOMES:
            raise ConfigError("outcome", f"must be one of {', '.join(OUTCOMES)}, got {self.outcome!r}")

    @property
    def questions(self) -> int:
        return sum(p.questions for p in self.primitives)

    @property
    def reobservations(self) -> int:
        return sum(p.reobservations for p in self.primitives)

    def to_json(self) -> dict[str, Any]:
        return {"episode": self.episode_id, "suite": self.suite, "setting": self.setting,
                "condition": self.condition, "method": self.method, "hard_negative": self.hard_negative,
                "clutter": self.clutter, "outcome": self.outcome, "n_primitives": self.n_primitives,
                "perturbation": self.perturbation,
                "primitives": [p.to_json() for p in self.primitives], "phases": dict(self.phases),
                **({"error": self.error, "traceback": self.traceback} if self.error else {})}


def episode_class(records, *, n_primitives: int) -> str:
    """Episode class from its primitive records' classes by the one rule,
    :func:`refguard.runtime.record.class_of` (I > F > D > C; an episode that did not score
    all ``n_primitives`` primitives without an I or F is a deferral)."""
    from ..runtime.record import class_of
    return class_of([r.outcome for r in records], n_primitives)

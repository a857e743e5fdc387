"""Scene-level perturbations (the paper's S5 interventions) as frozen values.

Each perturbation maps a true scene to a changed true scene; :class:`SceneEnv` applies
them to its world, :class:`~refguard.runtime.sim_env.SimEnv` translates them into moves
of simulator bodies. They are what the evaluation's ``on_after_grounding`` hook applies
between grounding and execution:

- :class:`Swap`: two objects exchange positions (Swap-T: the target with a distractor);
- :class:`Move`: an object is moved to a new (x, y) on the table (Move-A: the anchor);
- :class:`Insert`: a new object appears (Insert-D: a distractor).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from ..errors import ConfigError
from ..scene import ObjectNode, Scene


@dataclass(frozen=True)
class Swap:
    a: str
    b: str
    kind: str = "swap"

    def apply(self, scene: Scene) -> Scene:
        oa, ob = _get(scene, self.a, "swap.a"), _get(scene, self.b, "swap.b")
        # keep each object resting on the table at its own height
        pa = (ob.position[0], ob.position[1], oa.position[2])
        pb = (oa.position[0], oa.position[1], ob.position[2])
        objs = tuple(replace(o, position=pa) if o.id == self.a else replace(o, position=pb) if o.id == self.b
                     else o for o in scene.objects)
        return replace(scene, objects=objs)

    def to_json(self) -> dict:
        return {"kind": self.kind, "a": self.a, "b": self.b}


@dataclass(frozen=True)
class Move:
    object: str
    xy: tuple[float, float]
    yaw: float | None = None
    kind: str = "move"

    def apply(self, scene: Scene) -> Scene:
        o = _get(scene, self.object, "move.object")
        moved = replace(o, position=(float(self.xy[0]), float(self.xy[1]), o.position[2]),
                        yaw=o.yaw if self.yaw is None else float(self.yaw))
        return replace(scene, objects=tuple(moved if x.id == o.id else x for x in scene.objects))

    def to_json(self) -> dict:
        return {"kind": self.kind, "object": self.object, "xy": [round(v, 4) for v in self.xy], "yaw": self.yaw}


@dataclass(frozen=True)
class Insert:
    node: ObjectNode
    kind: str = "insert"

    def apply(self, scene: Scene) -> Scene:
        if any(o.id == self.node.id for o in scene.objects):
            raise ConfigError("insert.node.id", f"an object '{self.node.id}' is already in the scene")
        return replace(scene, objects=scene.objects + (self.node,))

    def to_json(self) -> dict:
        return {"kind": self.kind, "node": self.node.to_json()}


Perturbation = Swap | Move | Insert


def _get(scene: Scene, oid: str, field: str) -> ObjectNode:
    try:
        return scene.get(oid)
    except KeyError:
        raise ConfigError(field, f"no object '{oid}' in the scene") from None

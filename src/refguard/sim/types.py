"""Value types shared by the simulator's world builder, renderer and perception.

Conventions every part of ``refguard.sim`` relies on:

- each scene object is one free body named ``obj_<id>`` (``id`` as in the scene JSON);
  all its geoms belong to that body, so instance segmentation maps a pixel to a body and
  the body to an :class:`ObjectSpec`;
- cameras are MuJoCo cameras named ``external`` (third person, across the table, facing
  the robot) and ``wrist`` (on the gripper, looking along the approach axis);
- world frame = robot base frame (x away from the robot across the table, y left, z up).
"""

from __future__ import annotations

from dataclasses import dataclass

#: D435i-like colour stream at 640x480: fx = fy ~ 615 px, so fovy = 2 atan(240 / 615).
CAMERA_WIDTH = 640
CAMERA_HEIGHT = 480
CAMERA_FOVY_DEG = 42.64

#: Table top height (world z of the table surface) and the usable tabletop region (x, y).
TABLE_TOP_Z = 0.0
WORKSPACE_X = (0.30, 0.70)
WORKSPACE_Y = (-0.30, 0.30)

#: External camera: across the table, facing the robot, looking down at the workspace.
EXTERNAL_EYE = (1.25, 0.0, 0.65)
EXTERNAL_TARGET = (0.48, 0.0, 0.0)


@dataclass(frozen=True)
class ObjectSpec:
    """A catalogue object instance placed in the world.

    ``size`` is the full box extent (x, y, z) in the object's own axes; ``position`` the
    box centre in the world; ``color`` a colour name (``"red"``, ``"yellow and white"``)
    and ``rgba`` the rendered colour.
    """

    id: str
    category: str
    shape: str
    size: tuple[float, float, float]
    position: tuple[float, float, float]
    yaw: float = 0.0
    color: str | None = None
    rgba: tuple[float, float, float, float] = (0.8, 0.8, 0.8, 1.0)
    mass: float = 0.1
    graspable: bool = True
    receptacle: bool = False

    @property
    def body_name(self) -> str:
        return f"obj_{self.id}"

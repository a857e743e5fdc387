"""A small MuJoCo fixture world for the perception tests, and its sanity checks.

``build(specs)`` writes an MJCF following the conventions of ``refguard.sim.types``: a table
plane at z = 0, one free body ``obj_<id>`` per spec (origin at the box centre) built from
primitives, an ``external`` camera at ``EXTERNAL_EYE`` looking at ``EXTERNAL_TARGET`` and a
``wrist`` camera above the workspace, both with ``fovy = CAMERA_FOVY_DEG``.

Shapes: ``box`` (box geom), ``cylinder``, ``sphere``, ``bowl`` (a floor disc and a ring of
12 wall boxes), ``two_tone`` (a cylinder whose upper half has ``second_rgba``).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")

sys.path.insert(0, str(Path(__file__).parent))

from refguard.frames import look_at  # noqa: E402
from refguard.sim.types import CAMERA_FOVY_DEG, EXTERNAL_EYE, EXTERNAL_TARGET, ObjectSpec  # noqa: E402

WRIST_EYE = (0.36, 0.0, 0.62)
WRIST_TARGET = (0.50, 0.0, 0.0)


def _xyaxes(eye, target) -> str:
    """MuJoCo camera ``xyaxes`` for an OpenCV look-at: x_mj = x_cv, y_mj = -y_cv."""
    T = look_at(eye, target)
    x, y = T[:3, 0], -T[:3, 1]
    return " ".join(f"{v:.9f}" for v in (*x, *y))


def _rgba(c) -> str:
    return " ".join(f"{v:g}" for v in c)


def _body(spec: ObjectSpec, second_rgba=(0.95, 0.95, 0.95, 1.0)) -> str:
    sx, sy, sz = spec.size
    q = (math.cos(spec.yaw / 2), 0.0, 0.0, math.sin(spec.yaw / 2))
    head = (f'<body name="{spec.body_name}" pos="{_rgba(spec.position)}" quat="{_rgba(q)}">'
            f'<freejoint/>')
    rgba = _rgba(spec.rgba)
    if spec.shape == "box":
        geoms = f'<geom type="box" size="{sx / 2:g} {sy / 2:g} {sz / 2:g}" rgba="{rgba}"/>'
    elif spec.shape == "cylinder":
        geoms = f'<geom type="cylinder" size="{sx / 2:g} {sz / 2:g}" rgba="{rgba}"/>'
    elif spec.shape == "sphere":
        geoms = f'<geom type="sphere" size="{sx / 2:g}" rgba="{rgba}"/>'
    elif spec.shape == "two_tone":
        geoms = (f'<geom type="cylinder" pos="0 0 {-sz / 4:g}" size="{sx / 2:g} {sz / 4:g}" rgba="{rgba}"/>'
                 f'<geom type="cylinder" pos="0 0 {sz / 4:g}" size="{sx / 2:g} {sz / 4:g}" '
                 f'rgba="{_rgba(second_rgba)}"/>')
    elif spec.shape == "bowl":
        r, t = sx / 2, 0.006
        parts = [f'<geom type="cylinder" pos="0 0 {-sz / 2 + t / 2:g}" size="{r:g} {t / 2:g}" rgba="{rgba}"/>']
        n = 12
        w = 2 * r * math.tan(math.pi / n)
        for i in range(n):
            a = 2 * math.pi * i / n
            parts.append(f'<geom type="box" pos="{(r - t / 2) * math.cos(a):g} {(r - t / 2) * math.sin(a):g} 0" '
                         f'euler="0 0 {a:g}" size="{t / 2:g} {w / 2:g} {sz / 2:g}" rgba="{rgba}"/>')
        geoms = "".join(parts)
    else:
        raise ValueError(spec.shape)
    return head + geoms + "</body>"


def build_xml(specs, *, extra: str = "") -> str:
    bodies = "\n".join(_body(s) for s in specs)
    return f"""
<mujoco model="percep_fixture">
  <compiler angle="radian"/>
  <visual><global offwidth="640" offheight="480"/><quality offsamples="0"/></visual>
  <worldbody>
    <light pos="0.5 0.0 2.0" dir="0 0 -1" diffuse="0.7 0.7 0.7"/>
    <geom name="table" type="plane" size="1.5 1.5 0.01" rgba="0.55 0.45 0.35 1"/>
    <camera name="external" pos="{_rgba(EXTERNAL_EYE)}" xyaxes="{_xyaxes(EXTERNAL_EYE, EXTERNAL_TARGET)}"
            fovy="{CAMERA_FOVY_DEG}"/>
    <camera name="wrist" pos="{_rgba(WRIST_EYE)}" xyaxes="{_xyaxes(WRIST_EYE, WRIST_TARGET)}"
            fovy="{CAMERA_FOVY_DEG}"/>
    {bodies}
    {extra}
  </worldbody>
</mujoco>"""


def build(specs, *, extra: str = ""):
    """Compile the fixture; returns ``(model, data, {id: spec})`` after ``mj_forward``."""
    model = mujoco.MjModel.from_xml_string(build_xml(specs, extra=extra))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data, {s.id: s for s in specs}


def spec(oid, category, shape, size, position, yaw=0.0, rgba=(0.8, 0.1, 0.1, 1.0), color=None, **kw):
    return ObjectSpec(id=oid, category=category, shape=shape, size=tuple(size), position=tuple(position),
                      yaw=yaw, rgba=tuple(rgba), color=color, **kw)


def on_table(size):
    return size[2] / 2


def standard_specs():
    """Six well-separated objects on the table."""
    return [
        spec("box_1", "box", "box", (0.16, 0.06, 0.05), (0.50, -0.15, 0.025), yaw=0.5,
             rgba=(0.14, 0.30, 0.78, 1), color="blue"),
        spec("cup_1", "cup", "cylinder", (0.08, 0.08, 0.10), (0.42, 0.12, 0.05),
             rgba=(0.80, 0.07, 0.05, 1), color="red", receptacle=True),
        spec("lemon_1", "lemon", "sphere", (0.06, 0.06, 0.06), (0.60, 0.05, 0.03),
             rgba=(0.96, 0.80, 0.10, 1), color="yellow"),
        spec("bar_1", "container", "box", (0.20, 0.05, 0.04), (0.38, -0.05, 0.02), yaw=-0.9,
             rgba=(0.22, 0.55, 0.14, 1), color="green", receptacle=True),
        spec("can_1", "can", "cylinder", (0.066, 0.066, 0.12), (0.62, -0.12, 0.06),
             rgba=(0.93, 0.93, 0.91, 1), color="white"),
        spec("bowl_1", "bowl", "bowl", (0.15, 0.15, 0.06), (0.56, 0.22, 0.03),
             rgba=(0.08, 0.08, 0.09, 1), color="black", receptacle=True),
    ]


# ----------------------------------------------------------------------------------------
# Sanity checks of the fixture itself
# ----------------------------------------------------------------------------------------

def test_fixture_compiles_and_steps_without_warnings():
    model, data, specs = build(standard_specs())
    for _ in range(50):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning)
    for s in specs.values():
        assert model.body(s.body_name).id > 0


def test_fixture_external_camera_looks_at_the_target():
    from refguard.sim.camera import intrinsics_for, project, world_from_camera

    model, data, _ = build(standard_specs())
    T = world_from_camera(model, data, "external")
    np.testing.assert_allclose(T[:3, :3], look_at(EXTERNAL_EYE, EXTERNAL_TARGET)[:3, :3], atol=1e-6)
    intr = intrinsics_for(model, "external", 640, 480)
    uv, z = project(np.array([EXTERNAL_TARGET]), T, intr)
    np.testing.assert_allclose(uv[0], [320, 240], atol=1e-6)
    assert z[0] > 0

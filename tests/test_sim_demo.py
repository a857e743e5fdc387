"""`refguard demo` end to end (short version: no animation): perceive from pixels, ground,
pick and place with physics, and write the annotated views and contracts."""

from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")

from refguard.cli import main  # noqa: E402


@pytest.mark.sim
def test_demo_grounds_and_executes_the_default_instruction(tmp_path, capsys):
    rc = main(["demo", "--out", str(tmp_path), "--no-gif", "--json"])
    assert rc == 0
    report = json.loads(capsys.readouterr().out)
    prims = report["primitives"]
    assert [p["contract"]["decision"] for p in prims] == ["execute", "execute"]
    # the pepper next to the white cup, into the bowl near the can (the layout's only valid pair)
    assert prims[0]["contract"]["target"] == "bell_pepper_1"
    assert prims[1]["contract"]["referent"] == "bowl_1"
    assert all(p["execution"]["ok"] for p in prims), prims
    assert report["succeeded"] is True
    for p in prims:
        for name in p["images"]:
            assert (tmp_path / name).stat().st_size > 10_000
    saved = json.loads((tmp_path / "contracts.json").read_text())
    assert saved["primitives"][0]["contract"] == prims[0]["contract"]


@pytest.mark.sim
def test_demo_physically_puts_the_pepper_in_the_bowl(tmp_path):
    from refguard.sim.demo import DemoConfig, run_demo
    from refguard.sim.world import World  # noqa: F401  (the demo builds its own world)

    report = run_demo(DemoConfig(out=tmp_path, gif=False, seed=3), echo=lambda *a: None)
    assert report.succeeded
    final = json.loads((tmp_path / "contracts.json").read_text())
    assert final["succeeded"] is True
    img = np.asarray(__import__("PIL.Image", fromlist=["Image"]).open(tmp_path / "final_external.png"))
    assert img.std() > 10  # a real rendered view, not a blank frame


def test_demo_refuses_bad_options():
    from refguard.errors import ConfigError
    from refguard.sim.demo import DemoConfig
    with pytest.raises(ConfigError, match="jitter"):
        DemoConfig(jitter=0.5)
    with pytest.raises(ConfigError, match="instruction"):
        DemoConfig(instruction="  ")

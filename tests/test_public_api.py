"""The curated public API: every name in refguard.__all__ imports, and importing refguard
pulls in no simulator or plotting module."""

import subprocess
import sys

import refguard


def test_every_public_name_imports():
    for name in refguard.__all__:
        assert getattr(refguard, name) is not None, name


def test_import_is_light():
    code = ("import sys, refguard; heavy = [m for m in ('numpy', 'mujoco', 'mink', 'matplotlib', 'PIL', 'rich', 'torch')"
            " if m in sys.modules]; print(','.join(heavy))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_sim_and_runtime_exports_import():
    import pytest
    pytest.importorskip("mujoco", reason="the sim extra (mujoco) is not installed")
    import refguard.runtime as rt
    import refguard.sim as sim
    for mod in (sim, rt):
        for name in mod.__all__:
            assert getattr(mod, name) is not None, (mod.__name__, name)

"""Ray in CI (issue 12, item 7): the Ray backend test must run, not skip, under `make test`.

`make test` builds `.venv` with `pip install -e '.[sim,dev,ray,rerun,serve]'` and touches
`.venv/.installed`; `tests/test_eval_suites.py::test_ray_backend_matches_the_process_pool`
skips only when `ray` cannot be imported. These checks keep that chain intact: the
Makefile's install line carries the `ray` extra, the extra names `ray`, the CI entry point
runs `make test`, and in an environment that `make` built, `ray` imports (so the backend
test cannot silently turn into a skip).
"""

from __future__ import annotations

import importlib.util
import re
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_make_test_installs_the_ray_extra():
    mk = (ROOT / "Makefile").read_text(encoding="utf-8")
    extras = re.findall(r"pip install[^\n]*-e\s+'\.\[([^\]]*)\]'", mk)
    assert extras and "ray" in extras[0].split(","), extras
    assert re.search(r"^test:.*\$\(STAMP\)", mk, re.M), "make test must build the venv first"
    deps = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]["optional-dependencies"]
    assert any(d.replace(" ", "").startswith("ray") for d in deps["ray"]), deps["ray"]
    ci = ROOT / ".ci" / "run"
    if ci.exists():
        assert "make test" in ci.read_text(encoding="utf-8")


@pytest.mark.skipif(not (Path(sys.prefix) / ".installed").exists(),
                    reason="not the environment `make` builds (no .installed stamp): ray is optional there")
def test_ray_imports_in_the_make_built_environment():
    assert importlib.util.find_spec("ray") is not None, "ray is missing: the Ray backend test would skip"

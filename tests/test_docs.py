"""Every command in the README's "Using it" block runs and succeeds, and so does the README's
library example; every example script under examples/ runs."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def _section(title: str) -> str:
    start = README.index(f"## {title}")
    nxt = README.find("\n## ", start + 1)
    return README[start: nxt if nxt > 0 else None]


def readme_commands() -> list[str]:
    block = re.search(r"```bash\n(.*?)```", _section("Using it"), re.S).group(1)
    return [line.strip() for line in block.splitlines() if line.strip().startswith("refguard ")]


def readme_python() -> str:
    return re.search(r"```python\n(.*?)```", _section("Using it"), re.S).group(1)


@pytest.mark.parametrize("command", readme_commands())
def test_readme_command_runs(command, tmp_path):
    argv = shlex.split(command)
    argv = [a.replace("out/bench/", f"{tmp_path}/") for a in argv]
    r = subprocess.run([sys.executable, "-m", "refguard.cli", *argv[1:]], cwd=ROOT, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, (command, r.stderr[-2000:])
    assert r.stdout.strip(), command
    assert "Traceback" not in r.stderr


def test_readme_library_example_prints_what_it_says():
    code = readme_python()
    expected = [line[2:] for line in code.splitlines() if line.startswith("# ")]
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "\n".join(expected).strip()


@pytest.mark.parametrize("script", sorted((ROOT / "examples").glob("*.py")), ids=lambda p: p.name)
def test_example_script_runs(script):
    r = subprocess.run([sys.executable, str(script)], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]

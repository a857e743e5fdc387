"""The type checker runs in ``make test``: mypy on ``src/refguard`` reports zero errors.

The settings are ``[tool.mypy]`` in pyproject.toml (not strict; the untyped third-party
modules are listed there). mypy runs in-process through ``mypy.api`` with its incremental
cache in ``.mypy_cache`` at the repository root (mypy puts a ``.gitignore`` in it), so a
warm run takes a few seconds; a cold one (fresh clone, as in CI) parses numpy's and
scipy's stubs once, which takes longer.

Reproduce by hand: ``.venv/bin/mypy`` (from the repository root).
"""

from __future__ import annotations

from pathlib import Path

from mypy import api

ROOT = Path(__file__).resolve().parents[1]


def run_mypy() -> tuple[list[str], str, int]:
    """Run mypy on src/refguard with the project's config; return (error lines, report, status)."""
    stdout, stderr, status = api.run(
        [
            "--config-file",
            str(ROOT / "pyproject.toml"),
            "--cache-dir",
            str(ROOT / ".mypy_cache"),
            "--no-pretty",
            "--show-error-codes",
            str(ROOT / "src" / "refguard"),
        ]
    )
    errors = [line for line in stdout.splitlines() if ": error:" in line]
    return errors, stdout + stderr, status


def test_mypy_reports_no_errors_on_src() -> None:
    errors, report, status = run_mypy()
    # status 2 = mypy itself failed (bad config, crash): never a pass.
    assert status != 2, f"mypy did not run:\n{report}"
    assert not errors, f"mypy found {len(errors)} type errors in src/refguard:\n" + "\n".join(errors)
    assert status == 0, report


def test_every_anchor_free_relation_pattern_names_its_constraint() -> None:
    """The parser asserts that an AF token's RelSpec has ``af`` set (its anchor-free
    constraint): every pattern the lexicon tags AF (no relation) must name one."""
    from refguard.language import lexicon

    missing = [s for _, s in lexicon.REL_PATTERNS if s.relation is None and s.af is None]
    assert not missing, missing

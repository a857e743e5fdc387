"""Data flows one way, visible in the imports: nothing downstream is imported upstream."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "refguard"
CORE = ["frames", "scene", "errors", "evidence", "graph", "relations", "hypotheses", "policy", "contract",
        "grounding", "clarify", "language"]
# layer -> packages it must not import
FORBIDDEN = {**{c: ("sim", "runtime", "eval", "bench") for c in CORE},
             "sim": ("runtime", "eval", "bench"), "runtime": ("eval", "bench")}


def _imports(path: Path) -> set[str]:
    """Absolute refguard subpackages a module imports (relative imports resolved)."""
    rel = path.relative_to(SRC).with_suffix("")
    pkg = list(rel.parts[:-1]) if rel.name != "__init__" else list(rel.parts[:-1])
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg[: len(pkg) - (node.level - 1)] if node.level > 1 else pkg
                parts = base + (node.module.split(".") if node.module else [])
            elif node.module and node.module.startswith("refguard."):
                parts = node.module.split(".")[1:]
            else:
                continue
            if parts:
                out.add(parts[0])
            elif node.names:  # from . import x
                out.update(a.name for a in node.names)
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("refguard."):
                    out.add(a.name.split(".")[1])
    return out


def _layer(path: Path) -> str:
    rel = path.relative_to(SRC)
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


@pytest.mark.parametrize("path", sorted(SRC.rglob("*.py")), ids=lambda p: str(p.relative_to(SRC)))
def test_module_imports_only_upstream(path):
    layer = _layer(path)
    bad = _imports(path) & set(FORBIDDEN.get(layer, ()))
    assert not bad, f"{path.relative_to(SRC)} ({layer}) imports downstream {sorted(bad)}"

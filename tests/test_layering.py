"""Data flows one way, visible in the imports: nothing downstream is imported upstream."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "refguard"
CORE = ["frames", "scene", "errors", "geometry", "vocab", "evidence", "graph", "relations", "hypotheses", "policy",
        "contract", "grounding", "clarify", "language"]
GROUNDER = ("evidence", "graph", "relations", "hypotheses", "policy", "contract", "grounding", "clarify")
APPS = ("serve", "cli", "client")
# layer -> packages it must not import. Downstream order: core < sim < runtime < eval < bench < serve / cli.
FORBIDDEN = {**{c: ("sim", "runtime", "eval", "bench") + APPS for c in CORE},
             "sim": ("runtime", "eval", "bench") + APPS, "runtime": ("eval", "bench") + APPS,
             "eval": ("bench",) + APPS, "bench": APPS}
# module -> packages it must not import on top of its layer's rule: the judge (the crisp
# rules) stays independent of the grounder it grades, and of the geometry the grounder
# shares (it keeps its own polygon code); the geometry and the vocabularies are leaves
MODULE_FORBIDDEN = {"eval/rules.py": GROUNDER + ("geometry",), "geometry.py": GROUNDER + ("scene", "language"),
                    "vocab.py": GROUNDER + ("scene", "language")}
# (module, package) imports allowed against the layer rule, each with its reason
ALLOWED = {
    # the sequential suite reports the parse benchmark's exact match beside its figures
    ("eval/sequential.py", "bench"),
    # the demo is an application of the one agent on the simulator (nothing in sim imports it)
    ("sim/demo.py", "runtime"),
}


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
    rel = str(path.relative_to(SRC))
    bad = _imports(path) & (set(FORBIDDEN.get(layer, ())) | set(MODULE_FORBIDDEN.get(rel, ())))
    bad = {b for b in bad if (rel, b) not in ALLOWED}
    assert not bad, f"{rel} ({layer}) imports downstream {sorted(bad)}"


def test_the_allowances_are_still_needed():
    for rel, pkg in ALLOWED:
        assert pkg in _imports(SRC / rel), f"{rel} no longer imports {pkg}: drop it from ALLOWED"

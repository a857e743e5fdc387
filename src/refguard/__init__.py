"""refguard: identity-aware, language-guided robot manipulation.

Ground an instruction against a scene without committing early::

    from refguard import load_scene, ground
    result = ground(load_scene("scene.json"), "pick the red pepper near the cup")
    for contract in result.primitives:
        print(contract.decision, contract.reason, contract.target, contract.question)

The names in ``__all__`` are the public API; everything else is reachable through its
module. Names load on first use (PEP 562), so ``import refguard`` is instant, changes no
global state, and ``refguard parse`` never loads numpy.
"""

from __future__ import annotations

from ._lazy import lazy_exports

__version__ = "0.1.0"

_EXPORTS: dict[str, str] = {
    # scene model and errors
    "ObjectNode": "scene", "Scene": "scene", "load_scene": "scene", "parse_scene": "scene",
    "RefguardError": "errors", "SceneError": "errors", "QueryError": "errors", "ConfigError": "errors",
    # language
    "parse": "language", "parse_reply": "language",
    "AnchorPhrase": "language.query", "ObjectPhrase": "language.query", "PrimitiveQuery": "language.query",
    "Program": "language.query",
    # grounding core
    "EvidenceConfig": "evidence", "LexiconMatcher": "evidence", "Matcher": "evidence",
    "SceneGraph": "graph", "RelationConfig": "relations",
    "HypothesisTable": "hypotheses", "TableConfig": "hypotheses", "build_table": "hypotheses",
    "PolicyConfig": "policy", "decide": "policy",
    "Hypothesis": "contract", "Option": "contract", "TaskContract": "contract",
    "STRATEGIES": "grounding", "GroundingConfig": "grounding", "GroundingResult": "grounding",
    "apply_execution": "grounding", "ground": "grounding", "ground_primitive": "grounding",
    "ground_program": "grounding",
    "Rejected": "clarify", "Unclear": "clarify", "apply_answer": "clarify",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)

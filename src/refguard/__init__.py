"""refguard: identity-aware, language-guided robot manipulation.

Ground an instruction against a scene without committing early::

    from refguard import load_scene, ground
    result = ground(load_scene("scene.json"), "pick the red pepper near the cup")
    for contract in result.primitives:
        print(contract.decision, contract.reason, contract.target, contract.question)

The names below are the public API; everything else is reachable through its module.
Importing refguard loads numpy and the core only (no simulator, no global state changes).
"""

from .clarify import Rejected, Unclear, apply_answer
from .contract import Hypothesis, Option, TaskContract
from .errors import ConfigError, QueryError, RefguardError, SceneError
from .evidence import EvidenceConfig, LexiconMatcher, Matcher
from .graph import SceneGraph
from .grounding import (STRATEGIES, GroundingConfig, GroundingResult, apply_execution, ground,
                        ground_primitive, ground_program)
from .hypotheses import HypothesisTable, TableConfig, build_table
from .language import parse, parse_reply
from .language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery, Program
from .policy import PolicyConfig, decide
from .relations import RelationConfig
from .scene import ObjectNode, Scene, load_scene, parse_scene

__version__ = "0.1.0"

__all__ = [
    "AnchorPhrase", "ConfigError", "EvidenceConfig", "GroundingConfig", "GroundingResult", "Hypothesis",
    "HypothesisTable", "LexiconMatcher", "Matcher", "ObjectNode", "ObjectPhrase", "Option", "PolicyConfig",
    "PrimitiveQuery", "Program", "QueryError", "RefguardError", "Rejected", "RelationConfig", "STRATEGIES",
    "Scene", "SceneError", "SceneGraph", "TableConfig", "TaskContract", "Unclear", "apply_answer",
    "apply_execution", "build_table", "decide", "ground", "ground_primitive", "ground_program", "load_scene",
    "parse", "parse_reply", "parse_scene", "__version__",
]

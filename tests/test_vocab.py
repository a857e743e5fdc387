"""The core vocabularies (refguard.vocab): enums whose members are their JSON strings."""

from __future__ import annotations

import json

import pytest

from refguard import policy
from refguard.policy import Decision
from refguard.vocab import DECISIONS, REASONS, DecisionCode, ReasonCode


def test_the_enums_are_the_policy_vocabularies():
    assert policy.DECISIONS == DECISIONS == ("execute", "clarify", "reobserve", "abort")
    assert set(REASONS) == {r.value for r in ReasonCode} and len(REASONS) == len(set(REASONS))
    for code in (*DecisionCode, *ReasonCode):
        assert code == code.value and f"{code}" == code.value and json.dumps(code) == json.dumps(code.value)


def test_a_decision_holds_members_and_refuses_unknown_codes():
    d = Decision("clarify", "target-ambiguous", "x")
    assert d.decision is DecisionCode.CLARIFY and d.reason is ReasonCode.TARGET_AMBIGUOUS
    with pytest.raises(ValueError, match="decision"):
        Decision("maybe", "target-ambiguous")
    with pytest.raises(ValueError, match="reason"):
        Decision("clarify", "target-ambigous")


def test_contract_json_carries_plain_strings():
    from refguard import ground
    from refguard.scene import ObjectNode, Scene
    scene = Scene(objects=(ObjectNode(id="cup_1", category="cup", position=(0.5, 0.0, 0.05), size=(0.08, 0.08, 0.1)),))
    c = ground(scene, "pick up the cup").primitives[0]
    assert type(c.decision) is str and type(c.reason) is str
    j = c.to_json()
    assert type(j["decision"]) is str and j["decision"] in DECISIONS and j["reason"] in REASONS

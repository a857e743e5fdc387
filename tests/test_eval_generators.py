"""Registry-wide invariants of the episode generators: deterministic under a seed, every
scene valid refguard.scene/v1, solvable episodes have exactly one answer and hard negatives
are ambiguous under the crisp rules, held-out categories stay out of the other suites."""

from __future__ import annotations

import json

import pytest

from refguard.eval import rules
from refguard.eval.categories import HELD_OUT, check_disjoint
from refguard.eval.generate import DEV_BIT, episode_seed, rollout
from refguard.eval.procedural import HARD_NEGATIVE_FAMILIES, SOLVABLE_FAMILIES, procedural_episode
from refguard.eval.sequential import CHECKPOINT_KINDS, checkpoint_episode, held_out_episode, sequence_episode
from refguard.eval.stress import SETTINGS, stress_episode
from refguard.eval.tabletop import TableWorld, perturb
from refguard.scene import parse_scene


def _stress():
    return [stress_episode(s, i, seed=3) for s in SETTINGS for i in range(5)]


def _procedural():
    out = [procedural_episode(c, i, hard_negative=False, seed=3) for c in (5, 20) for i in range(len(SOLVABLE_FAMILIES) // 3)]
    out += [procedural_episode(c, i, hard_negative=True, seed=3) for c in (10,) for i in range(len(HARD_NEGATIVE_FAMILIES))]
    out += [procedural_episode(15, i, hard_negative=False, seed=3) for i in range(6, 12)]
    return out


def _sequential():
    return ([sequence_episode(L, 0, seed=3) for L in (2, 4, 6)] + [held_out_episode(0, seed=3)]
            + [checkpoint_episode(i, seed=3) for i in range(len(CHECKPOINT_KINDS))])


@pytest.fixture(scope="module")
def episodes():
    return _stress() + _procedural() + _sequential()


def test_generators_are_deterministic_under_a_seed():
    for make in (lambda: stress_episode("S3", 2, seed=11), lambda: stress_episode("S5", 1, seed=11),
                 lambda: procedural_episode(20, 4, hard_negative=False, seed=11),
                 lambda: procedural_episode(10, 2, hard_negative=True, seed=11),
                 lambda: sequence_episode(4, 1, seed=11), lambda: checkpoint_episode(0, seed=11)):
        a, b = make(), make()
        assert json.dumps(a.to_json(), sort_keys=True) == json.dumps(b.to_json(), sort_keys=True)
    assert stress_episode("S2", 0, seed=1).to_json() != stress_episode("S2", 0, seed=2).to_json()


def test_every_generated_scene_round_trips_through_the_scene_spec(episodes):
    for ep in episodes:
        sc = ep.scene()
        again = parse_scene(json.loads(json.dumps(sc.to_json())))
        assert again == sc, ep.id
        assert len({o.id for o in ep.objects}) == ep.clutter


def test_solvable_episodes_have_exactly_the_intended_answer(episodes):
    for ep in episodes:
        if ep.hard_negative:
            continue
        objects = ep.objects
        if ep.perturbation is not None:
            objects = perturb(TableWorld(ep.objects), ep.perturbation).objects
        verdicts, intended, _ = rollout(ep.steps, objects)
        assert intended is not None, ep.id
        for v, want, got in zip(verdicts, ep.intended, intended):
            assert v.solvable and not v.unclear and len(v.answers) == 1, ep.id
            assert want.referent == got.referent == v.answer, ep.id


def test_perturbations_change_the_answer(episodes):
    for ep in episodes:
        p = ep.perturbation
        if p is None:
            continue
        before = rules.evaluate(ep.steps[0], ep.objects)
        assert before.solvable and before.answer == p.intended_before[0].referent
        if p.kind != "swap-target":  # a swap moves the same target: same id, new pose
            assert before.answer != ep.intended[0].referent, ep.id


def test_hard_negatives_are_ambiguous_under_the_rules(episodes):
    seen = set()
    for ep in episodes:
        if not ep.hard_negative:
            continue
        v = rules.evaluate(ep.steps[0], ep.objects)
        assert v.ambiguous(), ep.id
        assert not v.solvable, ep.id
        if v.missing is None:
            assert len(v.answers) >= 2 and v.tied(rules.RuleConfig().tie_tolerance), ep.id
        seen.add(ep.condition)
    assert {"identical-duplicates", "duplicate-anchors", "symmetric-frame"} <= seen
    assert seen & {"missing-target", "missing-anchor"}


def test_frame_conditioned_episodes_name_different_instances_per_frame():
    for i in range(4):
        ep = stress_episode("S4", i * 3, seed=5)  # frame-robot template
        step = ep.steps[0]
        own = rules.evaluate(step, ep.objects)
        from dataclasses import replace
        other = rules.evaluate(replace(step, cue="camera" if step.cue == "robot" else "robot"), ep.objects)
        assert own.solvable and other.solvable and own.answer != other.answer


def test_held_out_categories_never_appear_outside_their_split(episodes):
    check_disjoint()
    for ep in episodes:
        cats = {o.category for o in ep.objects}
        if ep.setting == "held-out":
            targets = {s.target.category for s in ep.steps if s.action == "pick"}
            assert targets <= set(HELD_OUT)
        else:
            assert not cats & set(HELD_OUT), ep.id


def test_dev_and_eval_seeds_are_disjoint():
    ev = {episode_seed("eval", "stress", "S2", s, i) for s in range(3) for i in range(50)}
    dv = {episode_seed("dev", "stress", "S2", s, i) for s in range(3) for i in range(50)}
    assert not ev & dv
    assert all(x & DEV_BIT for x in dv) and not any(x & DEV_BIT for x in ev)


def test_procedural_covers_the_issue_families():
    names = {n for n, _ in SOLVABLE_FAMILIES}
    assert {"dup-target-next-to", "dup-anchor", "frame-robot", "attribute", "multi-anchor"} <= names
    assert {n for n, _ in HARD_NEGATIVE_FAMILIES} == {"identical-duplicates", "duplicate-anchors",
                                                      "symmetric-frame", "missing-target", "missing-anchor"}
    ep = procedural_episode(20, 0, hard_negative=False)
    assert ep.clutter == 20

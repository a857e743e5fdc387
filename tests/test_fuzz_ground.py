"""Fuzz: scenes x instructions through ``ground`` (issue 12, item 6).

Scenes from :mod:`strategies`, instructions of every kind from :mod:`fuzz_kit`; every
contract must keep the grounding invariants (beliefs sum to 1, executed referents exist,
no execution below the policy thresholds, none on an object whose clearly stated colour
contradicts the phrase), and nothing may raise but the project's own errors.

Bounded for CI: derandomized, ``REFGUARD_FUZZ_EXAMPLES`` examples per test (default 100).
The long run is ``scripts/fuzz_long.py --minutes 10`` (seeded; it counts instead of failing).
"""

from __future__ import annotations

import os
import resource

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fuzz_kit as F
import strategies as S

N = int(os.environ.get("REFGUARD_FUZZ_EXAMPLES", "100"))
FUZZ = settings(max_examples=N, deadline=None, derandomize=True, database=None,
                suppress_health_check=list(HealthCheck))
#: A hang, not a slow run (CI machines are shared): the long run counts inputs over 2 s.
HANG_S = 20.0
#: Peak memory may grow by at most this much over one fuzz test (kB, ru_maxrss).
MAX_RSS_GROWTH_KB = 1_000_000


def _rss_kb() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


@FUZZ
@given(case=F.scenes_and_instructions(max_objects=6, categories=S.CATEGORIES + S.UNRELATED[:1], held=False),
       strategy=st.sampled_from(["refguard", "refguard", "hard-af", "early-commit"]))
def test_ground_keeps_its_invariants(case, strategy):
    sd, instruction = case
    problems = F.ground_problems(sd, instruction, strategy=strategy, hang_s=HANG_S, repeat=True)
    assert not problems, "\n".join(map(str, problems))


@FUZZ
@given(case=F.scenes_and_instructions(min_objects=2, max_objects=6, held=True))
def test_ground_with_something_held(case):
    """With an object in the gripper, no pick executes (one gripper holds one object)."""
    from refguard.grounding import ground
    from refguard.scene import parse_scene

    sd, instruction = case
    problems = F.ground_problems(sd, instruction, hang_s=HANG_S)
    assert not problems, "\n".join(map(str, problems))
    res = ground(parse_scene(sd), instruction)
    if res.primitives and res.primitives[0].action == "pick":
        assert not res.primitives[0].executed, res.primitives[0]


def test_memory_stays_bounded():
    """One more pass over large-ish inputs: peak memory grows by less than 1 GB."""
    before = _rss_kb()

    @settings(max_examples=max(10, N // 6), deadline=None, derandomize=True, database=None,
              suppress_health_check=list(HealthCheck))
    @given(case=F.scenes_and_instructions(min_objects=5, max_objects=7))
    def run(case):
        sd, instruction = case
        assert not F.ground_problems(sd, instruction, hang_s=HANG_S)

    run()
    assert _rss_kb() - before < MAX_RSS_GROWTH_KB


@FUZZ
@given(sd=F.mutated_scenes(max_objects=5), instruction=F.template_instructions())
def test_hostile_scene_values_are_refused_or_grounded(sd, instruction):
    """Junk at any depth of a scene: a SceneError naming the field, or a scene that grounds
    within the invariants; never another exception."""
    problems = F.ground_problems(sd, instruction, hang_s=HANG_S)
    assert not problems, "\n".join(map(str, problems))

"""Fuzz: LLM replies from a local 127.0.0.1 server (issue 12, item 6).

Mutated programs (values from elsewhere, wrong types, missing keys), random JSON, junk
bytes, deep nesting, huge integers, redirects, error statuses, lying Content-Length
headers and slow trickles: the LLM parser returns a Program or raises its LLMError, never
anything else, within its 1 s deadline (plus slack), and a program it returns without a
note names only what the instruction says.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fuzz_kit as F

N = int(os.environ.get("REFGUARD_FUZZ_EXAMPLES", "100"))
HANG_S = 20.0


@pytest.fixture(scope="module")
def server():
    with F.LLMServer() as srv:
        yield srv


@st.composite
def cases(draw):
    instr = draw(st.one_of(F.template_instructions(), F.mangled(F.template_instructions())))
    return instr, draw(F.llm_replies(instr))


def test_llm_replies_never_trace_back(server):
    @settings(max_examples=max(10, N // 2), deadline=None, derandomize=True, database=None,
              suppress_health_check=list(HealthCheck))
    @given(case=cases())
    def run(case):
        instr, reply = case
        problems = F.llm_problems(server, instr, reply, hang_s=HANG_S)
        assert not problems, "\n".join(map(str, problems))

    run()


@settings(max_examples=max(20, N), deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(instruction=F.instructions())
def test_the_cross_check_accepts_the_offline_program_of_fuzzed_instructions(instruction):
    """The cross-check sets aside only hallucinations: the offline parser's program for any
    instruction (typos, case, fullwidth letters, degenerate 'between') passes it."""
    from refguard.language import parse
    from refguard.language.llm import cross_check

    prog = parse(instruction)
    if prog.primitives:
        assert cross_check(instruction, prog) == (), prog.to_json()

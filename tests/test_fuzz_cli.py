"""Fuzz: batch files and command-line options, through ``refguard.cli.main`` in-process
(issue 12, item 6). Every batch input line gets exactly one JSON output line; no argument
list gives a traceback or an internal error (exit 3); every ``--json`` line is an object.

Bounded for CI: derandomized, ``REFGUARD_FUZZ_EXAMPLES`` (default 100) scaled per test.
"""

from __future__ import annotations

import os
import tempfile

from hypothesis import HealthCheck, given, settings

import fuzz_kit as F

N = int(os.environ.get("REFGUARD_FUZZ_EXAMPLES", "100"))
HANG_S = 20.0


def fuzz(n: int):
    return settings(max_examples=max(5, n), deadline=None, derandomize=True, database=None,
                    suppress_health_check=list(HealthCheck))


@fuzz(N // 4)
@given(lines=F.batch_files("ground"))
def test_ground_batch_one_output_per_line(lines):
    problems = F.batch_problems(lines, "ground", hang_s=HANG_S)
    assert not problems, "\n".join(map(str, problems))


@fuzz(N // 3)
@given(lines=F.batch_files("parse"))
def test_parse_batch_one_output_per_line(lines):
    problems = F.batch_problems(lines, "parse", hang_s=HANG_S)
    assert not problems, "\n".join(map(str, problems))


_DIR = tempfile.TemporaryDirectory(prefix="refguard-fuzz-cli-")
FILES = F.cli_files(_DIR.name)


@fuzz(N // 2)
@given(argv=F.cli_argvs(FILES))
def test_cli_options_never_trace_back(argv):
    problems = F.cli_problems(argv, hang_s=HANG_S)
    assert not problems, "\n".join(map(str, problems))


@fuzz(N // 3)
@given(sd=F.mutated_scenes(max_objects=5), instruction=F.template_instructions())
def test_ground_scene_file_never_traces_back(sd, instruction):
    problems = F.scene_file_problems(sd, instruction, hang_s=HANG_S)
    assert not problems, "\n".join(map(str, problems))

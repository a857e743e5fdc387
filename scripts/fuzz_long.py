"""The long fuzz run (issue 12, item 6): the fuzz suite's inputs and checks for N minutes,
counting instead of failing.

    .venv/bin/python scripts/fuzz_long.py --minutes 10 --seed 0 [--out fuzz.json]

Targets, in rotation: ``ground`` (scenes x instructions, every strategy, each grounded
twice: the second run must give the same JSON),
``ground-hostile-scene`` (junk values at any depth of a scene; ``ground-scene-file`` the same
through ``refguard ground --scene``), ``ground-held``
(an object in the gripper), ``ground-batch`` and ``parse-batch`` (hostile batch files
through ``refguard.cli.main``), ``cli`` (argument lists for ``parse`` / ``ground``) and
``llm`` (replies from a local 127.0.0.1 server). Each round runs one target for a chunk of
hypothesis examples under a seed derived from ``--seed`` and the round number, so a run
is reproducible (up to which round the clock stops in). Reported: inputs per target,
``traceback`` (an exception that is not a RefguardError, an internal error, exit 3),
``hang`` (an input over 2 s; a batch file over 2 s per line), ``output`` (not one output
per input) and ``invariant`` breaks, peak RSS, and the first examples of every problem.
The inputs and checks are ``tests/fuzz_kit.py`` (the CI tests run the same ones, bounded).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from hypothesis import HealthCheck, given, seed, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import fuzz_kit as F  # noqa: E402
import strategies as S  # noqa: E402

CHUNK = 25


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", help="write the summary JSON here too")
    args = ap.parse_args(argv)
    if not args.minutes > 0 or args.seed < 0:
        ap.error("--minutes must be positive and --seed non-negative")

    counts: Counter = Counter()
    inputs: Counter = Counter()
    examples: dict[str, list[str]] = {}
    tmp = tempfile.TemporaryDirectory(prefix="refguard-fuzz-long-")
    files = F.cli_files(tmp.name)

    def record(target: str, problems: list) -> None:
        inputs[target] += 1
        for p in problems:
            counts[p.kind] += 1
            counts[f"{target}:{p.kind}"] += 1
            ex = examples.setdefault(p.kind, [])
            if len(ex) < 8:
                ex.append(f"{target}: {p}"[:400])

    cfg = dict(max_examples=CHUNK, deadline=None, database=None, suppress_health_check=list(HealthCheck))

    def ground_t():
        @settings(**cfg)
        @given(case=F.scenes_and_instructions(max_objects=7, categories=S.CATEGORIES + S.UNRELATED[:1], held=False),
               strategy=st.sampled_from(["refguard", "refguard", "hard-af", "early-commit"]))
        def run(case, strategy):
            sd, instruction = case
            record("ground", F.ground_problems(sd, instruction, strategy=strategy, repeat=True))
        return run

    def scene_t():
        @settings(**cfg)
        @given(sd=F.mutated_scenes(max_objects=6), instruction=F.template_instructions())
        def run(sd, instruction):
            record("ground-hostile-scene", F.ground_problems(sd, instruction))
        return run

    def scene_file_t():
        @settings(**{**cfg, "max_examples": max(5, CHUNK // 2)})
        @given(sd=F.mutated_scenes(max_objects=5), instruction=F.template_instructions())
        def run(sd, instruction):
            record("ground-scene-file", F.scene_file_problems(sd, instruction))
        return run

    def held_t():
        @settings(**cfg)
        @given(case=F.scenes_and_instructions(min_objects=2, max_objects=6, held=True))
        def run(case):
            sd, instruction = case
            probs = F.ground_problems(sd, instruction)
            from refguard.grounding import ground
            from refguard.scene import parse_scene
            try:
                res = ground(parse_scene(sd), instruction)
                if res.primitives and res.primitives[0].action == "pick" and res.primitives[0].executed:
                    probs.append(F.Problem("invariant", "ground-held", "a pick executed while holding"))
            except Exception:  # noqa: BLE001 -- counted by ground_problems already
                pass
            record("ground-held", probs)
        return run

    def batch_t(kind: str):
        def make():
            @settings(**{**cfg, "max_examples": max(5, CHUNK // 3)})
            @given(lines=F.batch_files(kind))
            def run(lines):
                record(f"{kind}-batch", F.batch_problems(lines, kind))
            return run
        return make

    def cli_t():
        @settings(**cfg)
        @given(argv=F.cli_argvs(files))
        def run(argv):
            record("cli", F.cli_problems(argv))
        return run

    server = F.LLMServer().__enter__()

    def llm_t():
        @st.composite
        def cases(draw):
            instr = draw(st.one_of(F.template_instructions(), F.mangled(F.template_instructions())))
            return instr, draw(F.llm_replies(instr))

        @settings(**cfg)
        @given(case=cases())
        def run(case):
            record("llm", F.llm_problems(server, *case))
        return run

    targets = [ground_t, scene_t, held_t, ground_t, scene_file_t, batch_t("ground"), batch_t("parse"), cli_t, llm_t]
    t_end = time.monotonic() + args.minutes * 60
    rounds = 0
    t0 = time.monotonic()
    try:
        while time.monotonic() < t_end:
            make = targets[rounds % len(targets)]
            fn = make()
            seed(args.seed * 100_003 + rounds)(fn)()
            rounds += 1
    finally:
        server.__exit__(None, None, None)
        tmp.cleanup()
    summary = {
        "minutes": args.minutes, "seed": args.seed, "rounds": rounds, "seconds": round(time.monotonic() - t0, 1),
        "inputs": dict(sorted(inputs.items())), "inputs_total": sum(inputs.values()),
        "tracebacks": counts["traceback"], "hangs_over_2s": counts["hang"], "output_mismatches": counts["output"],
        "invariant_breaks": counts["invariant"],
        "by_target": {k: v for k, v in sorted(counts.items()) if ":" in k},
        "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
        "examples": examples,
    }
    text = json.dumps(summary, indent=2)
    print(text)
    if args.out:
        Path(args.out).write_text(text + "\n", encoding="utf-8")
    return 0 if not (counts["traceback"] or counts["hang"] or counts["output"] or counts["invariant"]) else 1


if __name__ == "__main__":
    sys.exit(main())

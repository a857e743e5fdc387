#!/usr/bin/env python
"""Regenerate the end-to-end grounding golden files in ``tests/golden/ground/``.

Each case is a hand-made ``refguard.scene/v1`` scene plus an instruction (and, rarely, a
strategy, policy preset or memory-node marking). For each case this script parses the
instruction with the offline parser, grounds the program with the library (exactly what
``refguard ground --scene SCENE --json INSTRUCTION`` prints), checks that the case still
shows the decision and reason it was written for, and writes one JSON file::

    {"name", "description", "intends": [decision, reason], "strategy", "policy", "memory",
     "scene", "instruction", "program", "expected"}

``tests/test_core_golden.py`` re-grounds every file and compares with ``expected``
(floats to 1e-3).

Usage::

    .venv/bin/python scripts/regen_ground_golden.py            # rewrite the files
    .venv/bin/python scripts/regen_ground_golden.py --check    # exit 1 if any file would change
    .venv/bin/python scripts/regen_ground_golden.py --allow-truth-change   # see below

The script refuses to rewrite a golden whose *truth* changes -- the decision, target or
referent of any primitive, or the number of primitives -- and names what would change;
floats, questions and hypothesis rows may change freely. Pass ``--allow-truth-change``
after checking by eye that the new truth is the right one (say why in the commit).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from refguard.frames import look_at
from refguard.grounding import GroundingConfig, ground_program
from refguard.language import parse
from refguard.language.query import Program
from refguard.policy import PolicyConfig
from refguard.scene import Scene, parse_scene

ROOT = Path(__file__).resolve().parents[1]
GOLDEN_DIR = ROOT / "tests" / "golden" / "ground"

#: external camera across the table on the x axis, facing the robot: camera-left = robot-right
EXTERNAL = {"extrinsics": [[round(v, 12) for v in row] for row in look_at((1.25, 0.0, 0.65), (0.45, 0.0, 0.0))],
            "intrinsics": {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0, "width": 640, "height": 480}}
#: a user standing across the table, facing the robot
USER = {"position": [1.3, 0.0, 0.4], "yaw": 3.14159}


def obj(oid: str, category: str, x: float, y: float, size, *, z: float | None = None, **kw: Any) -> dict:
    d = {"id": oid, "category": category, "position": [x, y, size[2] / 2 if z is None else z],
         "size": list(size)}
    d.update(kw)
    return d


def scene(*objects: dict, camera: bool = True, user: bool = False, held: str | None = None) -> dict:
    d: dict[str, Any] = {"schema": "refguard.scene/v1", "cameras": {"external": EXTERNAL} if camera else {},
                         "objects": list(objects), "held": held}
    if user:
        d["user"] = USER
    return d


CUP = (0.08, 0.08, 0.10)
BOWL = (0.15, 0.15, 0.07)
PLATE = (0.22, 0.22, 0.02)
PEPPER = (0.08, 0.08, 0.09)
APPLE = (0.08, 0.08, 0.08)
LEMON = (0.07, 0.05, 0.05)
BLOCK = (0.04, 0.04, 0.04)


def case(name: str, description: str, intends: tuple[str, str], scene_: dict, instruction: str, **kw) -> dict:
    return {"name": name, "description": description, "intends": list(intends),
            "strategy": kw.get("strategy", "refguard"), "policy": kw.get("policy", "default"),
            "memory": list(kw.get("memory", ())), "scene": scene_, "instruction": instruction}


def build_cases() -> list[dict]:
    """The hand-made cases; ``intends`` is the (decision, reason) of the first primitive
    that is not executed, or of the last primitive when all execute."""
    return [
        case("confident_unique", "one red pepper among other objects (S1)", ("execute", "confident-target"),
             scene(obj("pepper_red", "pepper", 0.45, 0.10, PEPPER, attributes={"color": "red"}),
                   obj("pepper_green", "pepper", 0.50, -0.12, PEPPER, attributes={"color": "green"}),
                   obj("plate_1", "plate", 0.40, -0.30, PLATE)),
             "Pick the red pepper."),
        case("duplicates_unique_anchor", "two identical cups, only one near the plate (S2)",
             ("execute", "confident-target"),
             scene(obj("cup_1", "cup", 0.45, 0.18, CUP), obj("cup_2", "cup", 0.45, -0.18, CUP),
                   obj("plate_1", "plate", 0.45, 0.36, PLATE)),
             "Pick the cup near the plate."),
        case("exact_duplicates", "two identical cups and nothing to tell them apart",
             ("clarify", "target-ambiguous"),
             scene(obj("cup_1", "cup", 0.45, 0.15, CUP), obj("cup_2", "cup", 0.45, -0.15, CUP),
                   obj("bowl_1", "bowl", 0.65, 0.0, BOWL)),
             "Pick the cup."),
        case("anchor_ambiguous", "two apples, each beside one of two identical bowls (S3)",
             ("clarify", "anchor-ambiguous"),
             scene(obj("apple_1", "apple", 0.40, 0.12, APPLE), obj("bowl_1", "bowl", 0.40, 0.25, BOWL),
                   obj("apple_2", "apple", 0.40, -0.12, APPLE), obj("bowl_2", "bowl", 0.40, -0.25, BOWL)),
             "Pick the apple near the bowl."),
        case("frame_ambiguous", "cups on both sides of a bowl, camera facing the robot, no frame cue (S4)",
             ("clarify", "frame-ambiguous"),
             scene(obj("cup_1", "cup", 0.45, 0.16, CUP), obj("bowl_1", "bowl", 0.45, 0.0, BOWL),
                   obj("cup_2", "cup", 0.45, -0.16, CUP)),
             "Pick the cup left of the bowl."),
        case("explicit_camera_frame", "the frame-ambiguous scene with the camera's view named (S4)",
             ("execute", "confident-target"),
             scene(obj("cup_1", "cup", 0.45, 0.16, CUP), obj("bowl_1", "bowl", 0.45, 0.0, BOWL),
                   obj("cup_2", "cup", 0.45, -0.16, CUP)),
             "Pick the cup to the left of the bowl from the camera's view."),
        case("user_frame", "'my left' read in the user's frame (user across the table)",
             ("execute", "confident-target"),
             scene(obj("cup_1", "cup", 0.45, 0.16, CUP), obj("cup_2", "cup", 0.45, -0.16, CUP), user=True),
             "Pick the cup on my left."),
        case("perception_weak", "the only lemon is barely seen", ("reobserve", "perception-weak"),
             scene(obj("lemon_1", "lemon", 0.45, 0.05, LEMON, confidence=0.3, visibility=0.2),
                   obj("plate_1", "plate", 0.45, 0.22, PLATE)),
             "Pick up the lemon next to the plate."),
        case("scene_stale", "the red pepper is a memory node from an earlier observation",
             ("reobserve", "scene-stale"),
             scene(obj("pepper_red", "pepper", 0.45, 0.10, PEPPER, attributes={"color": "red"}),
                   obj("plate_1", "plate", 0.40, -0.30, PLATE)),
             "Pick the red pepper.", memory=("pepper_red",)),
        case("missing_target", "no banana on the table", ("abort", "missing-target"),
             scene(obj("cup_1", "cup", 0.45, 0.10, CUP), obj("plate_1", "plate", 0.40, -0.20, PLATE)),
             "Pick the banana."),
        case("missing_anchor", "no plate on the table", ("abort", "missing-anchor"),
             scene(obj("cup_1", "cup", 0.45, 0.10, CUP), obj("bowl_1", "bowl", 0.40, -0.20, BOWL)),
             "Pick the cup near the plate."),
        case("infeasible_containment", "the held bowl cannot go into the small cup", ("abort", "infeasible"),
             scene(obj("bowl_1", "bowl", 0.30, 0.0, BOWL, z=0.30), obj("cup_1", "cup", 0.45, 0.10, CUP),
                   held="bowl_1"),
             "Put it in the cup."),
        case("frame_unavailable", "'my left' with neither a user pose nor a camera",
             ("reobserve", "frame-unavailable"),
             scene(obj("cup_1", "cup", 0.45, 0.16, CUP), obj("cup_2", "cup", 0.45, -0.16, CUP), camera=False),
             "Pick the cup from my view on the left."),
        case("pick_then_place", "pick the red cup, then put it on the plate (sequential)",
             ("execute", "confident-target"),
             scene(obj("cup_red", "cup", 0.45, 0.12, CUP, attributes={"color": "red"}),
                   obj("cup_blue", "cup", 0.45, -0.12, CUP, attributes={"color": "blue"}),
                   obj("plate_1", "plate", 0.60, 0.0, PLATE)),
             "Pick the red cup and put it on the plate."),
        case("place_frame_not_action_equivalent", "'to the left of the plate' differs by frame: not "
             "action-equivalent", ("clarify", "frame-ambiguous"),
             scene(obj("apple_1", "apple", 0.30, 0.0, APPLE, z=0.30), obj("plate_1", "plate", 0.50, 0.0, PLATE),
                   held="apple_1"),
             "Put it to the left of the plate."),
        case("between", "the apple between the bowl and the plate", ("execute", "confident-target"),
             scene(obj("bowl_1", "bowl", 0.45, 0.25, BOWL), obj("apple_1", "apple", 0.45, 0.05, APPLE),
                   obj("plate_1", "plate", 0.45, -0.20, PLATE), obj("apple_2", "apple", 0.62, 0.30, APPLE)),
             "Pick the apple between the bowl and the plate."),
        case("paper_policy_diffuse", "three identical cups under the paper thresholds: p1 < 0.5",
             ("reobserve", "target-ambiguous"),
             scene(obj("cup_1", "cup", 0.45, 0.20, CUP), obj("cup_2", "cup", 0.45, 0.0, CUP),
                   obj("cup_3", "cup", 0.45, -0.20, CUP)),
             "Pick the cup.", policy="paper"),
        case("early_commit_duplicates", "the early-commit baseline executes an exact tie",
             ("execute", "confident-target"),
             scene(obj("cup_1", "cup", 0.45, 0.15, CUP), obj("cup_2", "cup", 0.45, -0.15, CUP)),
             "Pick the cup.", strategy="early-commit"),
        case("hard_af_duplicate_anchors", "hard-af commits the first plate before looking at the cups (S3)",
             ("execute", "confident-target"),
             scene(obj("plate_1", "plate", 0.40, 0.28, PLATE), obj("cup_1", "cup", 0.40, 0.12, CUP),
                   obj("plate_2", "plate", 0.40, -0.28, PLATE), obj("cup_2", "cup", 0.40, -0.12, CUP)),
             "Pick the cup near the plate.", strategy="hard-af"),
        # ---- language constructs (issue 9)
        case("unparsed_words", "words the parser did not understand: never executed; the question quotes them "
             "and offers the candidates", ("clarify", "unparsed-words"),
             scene(obj("cup_1", "cup", 0.45, 0.12, CUP, attributes={"color": "red"}),
                   obj("cup_2", "cup", 0.45, -0.12, CUP, attributes={"color": "blue"})),
             "Pick the cup upside down."),
        case("nothing_fits", "the only bowl is blue: ask about the nearest fit instead of taking it",
             ("clarify", "missing-target"),
             scene(obj("bowl_1", "bowl", 0.45, 0.12, BOWL, attributes={"color": "blue"}),
                   obj("cup_1", "cup", 0.45, -0.12, CUP)),
             "Pick up the black bowl."),
        case("plural_all", "all three red blocks, one pick/place pair each, nearest the robot first",
             ("execute", "confident-target"),
             scene(*[obj(f"block_red_{k}", "block", 0.32 + 0.08 * k, 0.15, BLOCK, attributes={"color": "red"})
                     for k in range(3)],
                   obj("block_blue", "block", 0.40, -0.15, BLOCK, attributes={"color": "blue"}),
                   obj("bowl_1", "bowl", 0.55, 0.0, BOWL)),
             "Put all the red blocks in the bowl."),
        case("plural_count_mismatch", "'both' red blocks, but three are on the table", ("clarify", "target-ambiguous"),
             scene(*[obj(f"block_red_{k}", "block", 0.32 + 0.08 * k, 0.15, BLOCK, attributes={"color": "red"})
                     for k in range(3)],
                   obj("bowl_1", "bowl", 0.55, 0.0, BOWL)),
             "Put both red blocks in the bowl."),
        case("destination_ref", "'to its right': the anchor is the previous place's destination",
             ("execute", "confident-target"),
             scene(obj("mug_1", "mug", 0.35, 0.25, CUP), obj("plate_1", "plate", 0.50, 0.0, PLATE),
                   obj("pudding_1", "pudding", 0.35, -0.25, (0.06, 0.06, 0.05))),
             "Put the mug on the plate and the pudding to its right from the robot's view."),
        case("frame_conflict", "contradictory cues in one phrase: ask which view", ("clarify", "frame-ambiguous"),
             scene(obj("cup_1", "cup", 0.45, 0.16, CUP), obj("cup_2", "cup", 0.45, -0.16, CUP), user=True),
             "Pick the cup on my left, from the robot's view."),
        case("camera_cue_question", "the question's frame words follow the cue (the camera's view)",
             ("clarify", "target-ambiguous"),
             scene(obj("cup_1", "cup", 0.45, 0.16, CUP), obj("cup_2", "cup", 0.45, -0.16, CUP)),
             "From the camera view, pick up the cup."),
        case("many_candidates_colour", "five blocks: the question names the property that splits them (colour)",
             ("clarify", "target-ambiguous"),
             scene(*[obj(f"block_{k}", "block", 0.45, 0.24 - 0.12 * k, BLOCK, attributes={"color": c})
                     for k, c in enumerate(("red", "blue", "yellow", "red", "blue"))]),
             "Pick up a block."),
    ]


# ----------------------------------------------------------------------------------------
# Grounding a case (what `refguard ground --json` prints)
# ----------------------------------------------------------------------------------------

def case_scene(c: dict) -> Scene:
    """The case's scene; ids listed in ``memory`` become memory nodes (a runtime notion the
    scene file cannot express)."""
    s = parse_scene(c["scene"])
    mem = set(c.get("memory") or ())
    if mem:
        s = replace(s, objects=tuple(replace(o, memory=o.id in mem) for o in s.objects))
    return s


def case_config(c: dict) -> GroundingConfig:
    return GroundingConfig(strategy=c.get("strategy", "refguard"), policy=PolicyConfig.preset(c.get("policy", "default")))


def ground_case(c: dict) -> dict:
    """Ground the case's stored program on its scene; the result's JSON (interfaces.md 4)."""
    program = Program.from_json(c["program"])
    return ground_program(case_scene(c), program, config=case_config(c)).to_json()


def render(c: dict) -> dict:
    """The full golden record for a case: inputs, parsed program, expected output."""
    out = dict(c)
    out["program"] = parse(c["instruction"]).to_json()
    out["expected"] = ground_case(out)
    prims = out["expected"]["primitives"]
    got = (prims[-1]["decision"], prims[-1]["reason"]) if prims else (None, out["expected"]["error"])
    if list(got) != c["intends"]:
        raise SystemExit(f"case {c['name']}: intended {tuple(c['intends'])}, got {got}; fix the case")
    return out


_FLAT_LIST = re.compile(r"\[\s*([^\[\]{}]*?)\s*\]", re.S)


def dumps(record: dict) -> str:
    """Indented JSON with lists of scalars (vectors, id lists) kept on one line."""
    text = json.dumps(record, indent=1)
    return _FLAT_LIST.sub(lambda m: json.dumps(json.loads(m.group(0))), text) + "\n"


def truth_changes(old: dict, new: dict) -> list[str]:
    """What a regeneration would change in a golden's truth: the number of primitives, or any
    primitive's decision, target or referent (``expected`` of the golden file)."""
    a = (old.get("expected") or {}).get("primitives") or []
    b = (new.get("expected") or {}).get("primitives") or []
    out = []
    if len(a) != len(b):
        out.append(f"{len(a)} -> {len(b)} primitives")
    for k, (pa, pb) in enumerate(zip(a, b)):
        for key in ("decision", "target", "referent"):
            if pa.get(key) != pb.get(key):
                out.append(f"primitive {k} {key}: {pa.get(key)!r} -> {pb.get(key)!r}")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="do not write; exit 1 if any file would change")
    ap.add_argument("--allow-truth-change", action="store_true",
                    help="rewrite goldens even when a primitive's decision, target or referent changes")
    args = ap.parse_args(argv)
    GOLDEN_DIR.mkdir(parents=True, exist_ok=True)
    cases = build_cases()
    names = [c["name"] for c in cases]
    if len(set(names)) != len(names):
        raise SystemExit("duplicate case names")
    changed, refused = [], []
    for c in cases:
        path = GOLDEN_DIR / f"{c['name']}.json"
        new = render(c)
        text = dumps(new)
        old = path.read_text(encoding="utf-8") if path.exists() else None
        if old != text:
            changed.append(path.name)
            moved = truth_changes(json.loads(old), new) if old is not None else []
            if moved and not args.allow_truth_change:
                refused.append(f"{path.name}: " + "; ".join(moved))
                continue
            if not args.check:
                path.write_text(text, encoding="utf-8")
    stale = sorted(p for p in GOLDEN_DIR.glob("*.json") if p.stem not in names)
    for p in stale:
        changed.append(f"{p.name} (stale)")
        if not args.check:
            p.unlink()
    if refused:
        print("refused (the truth would change; check by eye, then --allow-truth-change):\n  "
              + "\n  ".join(refused))
        if not args.check:
            return 1
    if args.check:
        if changed:
            print("would change: " + ", ".join(changed))
            return 1
        print(f"{len(cases)} golden files up to date")
        return 0
    where = GOLDEN_DIR.relative_to(ROOT) if GOLDEN_DIR.is_relative_to(ROOT) else GOLDEN_DIR
    print(f"wrote {len(cases)} cases to {where}; changed: {', '.join(changed) or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

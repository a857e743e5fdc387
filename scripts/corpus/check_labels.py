"""Independent recomputation of the expected outcome of simple scene items (a cross-check of
the hand labels, written without the grounder): single picks whose only constraint is one
directional anchor-free rank, one size superlative, one closest / farthest anchor with a
unique anchor, or nothing (attributes / exclusions only). Exact category match, or two names
the lexicon lists as synonyms (data only: "loaf" for a "bread" label); robot frame
left = +y, front = nearer the robot; every camera / user here stands across the table, so
its left is -y and its front is +x; unspecified cue = both frames, disagreement = defer.
Every executed place step is checked against the receptacle rule of docs/grounding.md
(fit in, support on). Single picks with one on / in anchor (negated or not) are recomputed from crisp box
support / containment. Plural picks (``count``) without anchors are recomputed as the set of fitting objects (exactly
the stated number, or at least one for "all"; else defer). Prints mismatches; head-noun
matches and place-step deferrals are out of scope.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

CORPUS = Path(__file__).resolve().parents[2] / "src" / "refguard" / "data" / "corpus"


_SYNONYMS: dict[str, str] = {}


def _same(label: str, said: str | None) -> bool:
    """A scene label and a phrase's category name the same thing: equal, or one is a lexicon
    category and the other one of its listed one-word ``synonyms`` (data/lexicon.json: "loaf"
    for "bread"; a listed compound such as "soda can" names a kind, and subtypes and near
    categories are not the same thing)."""
    if said is None or label == said:
        return label == said
    if not _SYNONYMS:
        cats = json.loads((CORPUS.parent / "lexicon.json").read_text(encoding="utf-8"))["categories"]
        _SYNONYMS.update({w: key for key, entry in cats.items() for w in entry.get("synonyms", ()) if " " not in w})
    return _SYNONYMS.get(said) == label or _SYNONYMS.get(label) == said


def _fits(o, t):
    if t.get("category") not in (None, "object") and not _same(o["category"], t["category"]):
        return False
    if any(o["attributes"].get(k) != v for k, v in (t.get("attributes") or {}).items()):
        return False
    for ex in t.get("exclude") or []:
        if ex.get("category") in (None, o["category"]) and all(o["attributes"].get(k) == v
                                                               for k, v in ex["attributes"].items()):
            return False
    return not o.get("part")


def recomputable(row) -> bool:
    """A scene row whose first primitive is a pick this script can recompute: no unparsed
    words, no frame conflict, no plural or held-object target, a single expected outcome."""
    ps = row["expected"]["primitives"]
    if "scene" not in row or not ps or ps[0]["action"] != "pick" or ps[0]["unparsed"] \
            or ps[0].get("frame_conflict") or "count" in ps[0]["target"] or "ref" in ps[0]["target"]:
        return False
    return not isinstance(row["outcomes"][0], list)


def expected_first(row):
    p = row["expected"]["primitives"][0]
    sc = row["scene"]
    objs = [o for o in sc["objects"] if o["id"] != sc.get("held")]
    cs = [o for o in objs if _fits(o, p["target"])]
    af, an = p["anchor_free"], p["anchors"]
    if not an and len(af) == 1 and af[0]["relation"] in ("leftmost", "rightmost", "frontmost", "backmost"):
        rel, k = af[0]["relation"], af[0].get("rank", 1)
        frames = {"robot": ["robot"], "user": ["across"], "camera": ["across"]}.get(
            p["frame_cue"], ["robot"] + (["across"] if sc["cameras"] or sc.get("user") else []))
        answers = set()
        for f in frames:
            s = 1 if f == "robot" else -1
            key = {"leftmost": lambda o: -s * o["position"][1], "rightmost": lambda o: s * o["position"][1],
                   "frontmost": lambda o: s * o["position"][0], "backmost": lambda o: -s * o["position"][0]}[rel]
            srt = sorted(cs, key=key)
            answers.add(srt[k - 1]["id"] if len(srt) >= k else None)
        return answers.pop() if len(answers) == 1 else "defer"
    if not an and len(af) == 1 and af[0]["relation"] in ("largest", "smallest", "tallest", "shortest"):
        vol = lambda o: o["size"][0] * o["size"][1] * o["size"][2]  # noqa: E731
        key = {"largest": lambda o: -vol(o), "smallest": vol, "tallest": lambda o: -o["size"][2],
               "shortest": lambda o: o["size"][2]}[af[0]["relation"]]
        k = af[0].get("rank", 1)
        return sorted(cs, key=key)[k - 1]["id"] if len(cs) >= k else None
    if len(an) == 1 and not af and an[0]["relation"] in ("closest_to", "farthest_from"):
        anc = [o for o in objs if _fits(o, an[0])]
        if len(anc) != 1:
            return None
        d = lambda o: math.dist(o["position"][:2], anc[0]["position"][:2])  # noqa: E731
        cs = [o for o in cs if o["id"] != anc[0]["id"]]  # one object cannot fill two roles
        srt = sorted(cs, key=d, reverse=an[0]["relation"] == "farthest_from")
        return srt[an[0].get("rank", 1) - 1]["id"]
    if not an and not af:
        return cs[0]["id"] if len(cs) == 1 else "defer"
    return None


def plural_first(row):
    """The first outcome of a scene row whose first primitive is a plural pick (``count``)
    with no anchors and no anchor-free constraints: the set of fitting objects when there
    are exactly ``count`` of them (or, for ``"all"``, at least one: "all" with one member is a
    single pair), else "defer"; None when
    out of scope (no object of the exact category, held target, other primitives first)."""
    ps = row["expected"]["primitives"]
    if "scene" not in row or not ps or ps[0]["action"] != "pick" or ps[0]["unparsed"] \
            or ps[0]["anchors"] or ps[0]["anchor_free"] or "count" not in ps[0]["target"]:
        return None
    sc = row["scene"]
    objs = [o for o in sc["objects"] if o["id"] != sc.get("held")]
    t = ps[0]["target"]
    if not any(_same(o["category"], t["category"]) for o in objs):
        return None
    cs = sorted(o["id"] for o in objs if _fits(o, t))
    n = t["count"]
    ok = len(cs) >= 1 if n == "all" else len(cs) == n
    return frozenset(cs) if ok else "defer"


def _rests(o, a, rel) -> bool:
    """Crisp support / containment from the boxes (yaw ignored): o's centre lies within a's
    footprint, and o's bottom is at a's top (on, 2 cm) or between a's bottom and 2 cm above
    its top (in: a shallow tray's contents may stand on its top face)."""
    (ox, oy, oz), (ax, ay, az) = o["position"], a["position"]
    (_, _, oh), (aw, ad, ah) = o["size"], a["size"]
    if abs(ox - ax) > aw / 2 or abs(oy - ay) > ad / 2:
        return False
    bottom, a_bottom, a_top = oz - oh / 2, az - ah / 2, az + ah / 2
    if rel == "on":
        return abs(bottom - a_top) <= 0.02
    return a_bottom - 0.01 <= bottom <= a_top + 0.02


def relation_first(row):
    """The first outcome of a scene row whose first primitive is a single pick with one
    ``on`` / ``in`` anchor (negated or not) and no anchor-free constraint, when the anchor
    phrase fits exactly one object: the one fitting target that rests on / in it (or, negated,
    the one that does not), else "defer"; None when out of scope."""
    ps = row["expected"]["primitives"]
    if "scene" not in row or not ps or ps[0]["action"] != "pick" or ps[0]["unparsed"] or ps[0]["anchor_free"] \
            or len(ps[0]["anchors"]) != 1 or ps[0]["anchors"][0]["relation"] not in ("on", "in") \
            or "count" in ps[0]["target"] or "ref" in ps[0]["target"] or isinstance(row["outcomes"][0], list):
        return None
    an = ps[0]["anchors"][0]
    if an.get("region") or an.get("part") or an.get("ref") or an.get("count"):
        return None
    sc = row["scene"]
    objs = [o for o in sc["objects"] if o["id"] != sc.get("held")]
    t = ps[0]["target"]
    anc = [o for o in objs if _same(o["category"], an["category"]) and _fits(o, an)]
    if len(anc) != 1 or not any(_same(o["category"], t["category"]) for o in objs):
        return None
    cs = [o for o in objs if _fits(o, t) and o["id"] != anc[0]["id"]
          and _rests(o, anc[0], an["relation"]) != bool(an.get("negated"))]
    return cs[0]["id"] if len(cs) == 1 else "defer"


def fit_problems(row) -> list[str]:
    """Executed place steps of a scene row that the receptacle rule of docs/grounding.md
    forbids: an ``in`` whose object's smaller horizontal side exceeds 0.95 x the
    receptacle's, an ``on`` whose support's top covers under 30 % of the object's footprint,
    or a destination marked ``receptacle: false``. Steps follow the ground bench's
    flattening (a place of a named object is its pick, then the place)."""
    if "scene" not in row or not row["expected"]["primitives"]:
        return []
    objs = {o["id"]: o for o in row["scene"]["objects"]}
    steps = []
    for p in row["expected"]["primitives"]:
        if p["action"] == "place" and "ref" not in p["target"]:
            steps.append(("pick", p))
        steps.append((p["action"], p))
    held, out = row["scene"].get("held"), []
    for (kind, p), want in zip(steps, row["outcomes"]):
        if want == "defer":
            break
        if kind == "pick":
            held = want[0] if isinstance(want, list) else want
            continue
        rel = p["anchors"][0]["relation"]
        if held not in objs or not isinstance(want, str) or want not in objs:
            continue
        d, ob = objs[want], objs[held]
        if d.get("receptacle") is False and rel in ("in", "on"):
            out.append(f"{held} {rel} {want}: not a receptacle")
        elif rel == "in" and min(ob["size"][:2]) > 0.95 * min(d["size"][:2]):
            out.append(f"{held} in {want}: does not fit")
        elif rel == "on" and d["category"] != "table" and d.get("part") is None \
                and min(d["size"][0], ob["size"][0]) * min(d["size"][1], ob["size"][1]) < 0.3 * ob["size"][0] * ob["size"][1] \
                and min(d["size"][0], ob["size"][1]) * min(d["size"][1], ob["size"][0]) < 0.3 * ob["size"][0] * ob["size"][1]:
            out.append(f"{held} on {want}: the top is too small")
    return out


def as_members(first):
    """A first outcome as ``plural_first`` states it: a list or a single id as a set of ids;
    "defer" as it is."""
    return first if first == "defer" else frozenset(first if isinstance(first, list) else [first])


def label_problems(row) -> tuple[int, list[str]]:
    """(how many recomputations apply to the row, what disagrees): the simple first outcome,
    the plural members, the on / in anchor, and the receptacle rule of every place."""
    checked, out = 0, []
    first = row["outcomes"][0] if row.get("outcomes") else None
    if recomputable(row):
        want = expected_first(row)
        if want is not None:
            checked += 1
            if first != want and not (want == "defer" and row["outcomes"] == ["defer"]):
                out.append(f"label {first} recomputed {want}")
    members = plural_first(row)
    if members is not None:
        checked += 1
        if as_members(first) != members:
            out.append(f"label {first} recomputed {sorted(members) if members != 'defer' else members}")
    rel = relation_first(row)
    if rel is not None:
        checked += 1
        if first != rel:
            out.append(f"label {first} recomputed {rel}")
    out += [f"place step infeasible: {p}" for p in fit_problems(row)]
    return checked, out


def main(argv: list[str] | None = None) -> int:
    """Recompute dev and test (default), or the splits named on the command line
    (``check_labels.py heldout``), from the packaged corpus or ``--corpus-dir DIR`` (a dry
    build's output). A split whose file the directory lacks is an error naming it (exit 2)."""
    import argparse
    ap = argparse.ArgumentParser(prog="check_labels.py", description="Recompute the simple scene labels of corpus splits "
                                 "without the grounder (see the module docstring).")
    ap.add_argument("splits", nargs="*", default=["dev", "test"], metavar="SPLIT",
                    help="corpus splits to recompute (default: dev test)")
    ap.add_argument("--corpus-dir", default=None,
                    help=f"directory holding the <split>.jsonl files (default: {CORPUS})")
    args = ap.parse_args(argv)
    corpus = Path(args.corpus_dir) if args.corpus_dir else CORPUS
    missing = [s for s in args.splits if not (corpus / f"{s}.jsonl").is_file()]
    if missing:
        print(f"error: split: no corpus file {corpus / (missing[0] + '.jsonl')} "
              f"(have {', '.join(sorted(f.stem for f in corpus.glob('*.jsonl'))) or 'none'})", file=sys.stderr)
        return 2
    n = bad = 0
    for split in args.splits:
        for k, line in enumerate((corpus / f"{split}.jsonl").read_text(encoding="utf-8").splitlines(), 1):
            if not line.strip():
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                print(f"error: {split}.jsonl:{k}: not valid JSON ({e.msg})", file=sys.stderr)
                return 2
            checked, problems = label_problems(r)
            n += checked
            bad += len(problems)
            for p in problems:
                print(f"{r['id']}: {r['instruction']!r} {p}")
    print(f"{n} items recomputed, {bad} differ or cannot execute")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

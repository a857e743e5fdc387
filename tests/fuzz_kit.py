"""The fuzz suite's inputs and checks (issue 12, item 6), shared by ``tests/test_fuzz_*.py``
and the long run ``scripts/fuzz_long.py``.

Inputs (hypothesis strategies): instructions (templates over the scene's words, word soup,
arbitrary Unicode, very long words), scenes (:mod:`strategies`), batch files (good lines,
blank lines, undecodable bytes, deep nesting, huge integers, non-objects), CLI argument
lists for ``refguard parse`` / ``refguard ground`` (run in-process through
``refguard.cli.main``), and LLM replies served by a local 127.0.0.1 server.

Every check returns a list of :class:`Problem` (empty = fine), each with a ``kind``:

- ``traceback``: an exception that is not the project's own (:class:`RefguardError`), an
  ``internal error`` line or a ``Traceback`` on stderr, exit code 3;
- ``hang``: one input took longer than :data:`HANG_S` (the long run counts these; the
  tests use a generous bound so a loaded CI machine does not fail them);
- ``output``: not exactly one output per input (batch lines, ``--json`` objects);
- ``invariant``: a grounding invariant broke -- a second run differs, beliefs do not sum
  to 1, an executed target / referent is not in the scene, an execution below the policy
  thresholds, an execution on an object whose clearly stated colour contradicts the phrase
  (or fits one of its ``exclude`` entries), a pick executed while something is held, a
  returned LLM program that names what the instruction never says without a note.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import tempfile
import time
import traceback
from dataclasses import dataclass
from typing import Any, Callable

from hypothesis import strategies as st

import strategies as S
from refguard.errors import RefguardError

#: An input slower than this is a hang (seconds).
HANG_S = 2.0
#: Colours the scenes use; a pair not listed as lexicon "near" colours contradicts.
COLORS = S.COLORS
CATEGORIES = S.CATEGORIES + S.UNRELATED
RELATION_WORDS = ("near", "next to", "left of", "right of", "behind", "in front of", "on", "in", "under",
                  "between", "closest to", "farthest from", "to the left of", "on top of", "inside")
ANCHOR_FREE_WORDS = ("leftmost", "rightmost", "frontmost", "backmost", "middle", "second", "third", "last",
                     "first", "biggest", "smallest", "other")
CUE_WORDS = ("from my view", "from your left", "from the camera view", "from the robot's perspective",
             "on my left", "", "", "")
PICK_VERBS = ("pick", "pick up", "grab", "take", "lift", "hand me", "fetch")
PLACE_VERBS = ("put", "place", "move", "set", "drop")
VERBS = PICK_VERBS + PLACE_VERBS + ("push", "wiggle")
FILLERS = ("please", "could you", "now", "then", "and", "carefully", "uh", "the", "it", "them", ",", ".", "not",
           "all", "both", "two", "except")


@dataclass(frozen=True)
class Problem:
    kind: str  # traceback | hang | output | invariant
    where: str
    detail: str

    def __str__(self) -> str:
        return f"[{self.kind}] {self.where}: {self.detail}"


# ----------------------------------------------------------------------------------------
# Instructions
# ----------------------------------------------------------------------------------------

@st.composite
def template_instructions(draw, scene: dict | None = None) -> str:
    """'<verb> the <colour> <category> <relation> the <category> <cue>', and a second clause.
    With ``scene``, the categories and colours are mostly the scene's own (so many
    instructions can execute and the invariants on executions are exercised)."""
    cats, cols = CATEGORIES, ("",) + COLORS
    if scene is not None and scene.get("objects"):
        objs = [o for o in scene["objects"] if isinstance(o, dict) and isinstance(o.get("category"), str)]
        if objs:
            cats = tuple(o["category"] for o in objs) * 4 + CATEGORIES
            cols = ("", "") + tuple(str((o.get("attributes") or {}).get("color", "")) for o in objs
                                    if isinstance(o.get("attributes"), dict)) + COLORS

    def np_(draw) -> str:
        col = draw(st.sampled_from(cols))
        af = draw(st.sampled_from(("",) * 4 + ANCHOR_FREE_WORDS))
        return " ".join(w for w in ("the", af, col, draw(st.sampled_from(cats))) if w)

    form = draw(st.integers(0, 5))
    rel = lambda: draw(st.sampled_from(RELATION_WORDS))  # noqa: E731
    if form <= 1:  # pick NP [REL NP]
        parts = [draw(st.sampled_from(PICK_VERBS)), np_(draw)] + ([rel(), np_(draw)] if form == 1 else [])
    elif form == 2:  # put NP REL NP
        parts = [draw(st.sampled_from(PLACE_VERBS)), np_(draw), rel(), np_(draw)]
    elif form == 3:  # pick NP [REL NP] and put it REL NP
        parts = [draw(st.sampled_from(PICK_VERBS)), np_(draw)] + ([rel(), np_(draw)] if draw(st.booleans()) else [])
        parts += [draw(st.sampled_from(("and", "and then", ", then"))), draw(st.sampled_from(PLACE_VERBS)), "it",
                  rel(), np_(draw)]
    elif form == 4:  # two clauses of any verbs
        parts = [draw(st.sampled_from(VERBS)), np_(draw), draw(st.sampled_from(("and then", ", then", "and"))),
                 draw(st.sampled_from(VERBS)), draw(st.sampled_from(("it", np_(draw)))), rel(), np_(draw)]
    else:  # anything in template order
        parts = [draw(st.sampled_from(VERBS)), np_(draw)]
        if draw(st.booleans()):
            parts += [rel(), np_(draw)]
        if draw(st.integers(0, 4)) == 0:
            parts += ["and", np_(draw)]
    parts.append(draw(st.sampled_from(CUE_WORDS)))
    return " ".join(p for p in parts if p)


def word_soup() -> st.SearchStrategy[str]:
    vocab = VERBS + CATEGORIES + COLORS + RELATION_WORDS + ANCHOR_FREE_WORDS + FILLERS + CUE_WORDS
    return st.lists(st.sampled_from(vocab), min_size=1, max_size=14).map(" ".join)


def mangled(base: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    """Typos, case, punctuation, control characters and odd Unicode inserted into ``base``."""
    junk = st.sampled_from(["\x00", "\x1b[31m", "\r\n", "\t", "\u200b", "\ud800", "\U0001f600", "é", "ß", "'",
                            '"', "{", "[", "\\", "  ", "0", "-1", "1e308", "NaN", "ＰＩＣＫ"])

    @st.composite
    def build(draw) -> str:
        s = draw(base)
        for _ in range(draw(st.integers(0, 4))):
            k = draw(st.integers(0, len(s)))
            op = draw(st.integers(0, 3))
            if op == 0:
                s = s[:k] + draw(junk) + s[k:]
            elif op == 1 and s:
                s = s[:k] + s[k + 1:]
            elif op == 2:
                s = s.upper() if draw(st.booleans()) else s.title()
            else:
                s = s[:k] + draw(st.sampled_from("abcdefghijklmnopqrstuvwxyz")) + s[k:]
        return s
    return build()


def instructions(scene: dict | None = None) -> st.SearchStrategy[str]:
    """Every kind of instruction text, mostly short, sometimes with one very long word;
    with ``scene``, templates mostly about the scene's own objects."""
    long_word = st.integers(200, 5000).map(lambda n: "pick the " + "x" * n)
    t = template_instructions(scene)
    kinds = [t] * 6 + [mangled(t), mangled(t), word_soup(), st.one_of(st.text(max_size=60), long_word)]
    # a weighted choice (one_of draws its branches evenly)
    return st.integers(0, len(kinds) - 1).flatmap(lambda k: kinds[k])


@st.composite
def scenes_and_instructions(draw, **scene_kw) -> tuple[dict, str]:
    """A scene (:func:`strategies.scene_dicts`) and an instruction mostly about it."""
    sd = draw(S.scene_dicts(**scene_kw))
    return sd, draw(instructions(sd))


JUNK_VALUES = (None, "", "x" * 300, -1, 0, 5e-324, 1e308, float("nan"), float("inf"), True, [], {}, [[[]]],
               "\ud800", "\x1b[2J", 10**40, [0.1, 0.2], {"color": None}, "nan", "pepper")


def slots(value: Any) -> list[tuple[Any, Any]]:
    """Every (container, key) pair inside nested dicts and lists (the places a mutation
    can replace or delete)."""
    out: list[tuple[Any, Any]] = []
    stack = [value]
    while stack:
        v = stack.pop()
        if isinstance(v, dict):
            out += [(v, k) for k in v]
            stack += list(v.values())
        elif isinstance(v, list):
            out += [(v, k) for k in range(len(v))]
            stack += v
    return out


@st.composite
def mutated_scenes(draw, **kw) -> dict:
    """A valid scene dict (:func:`strategies.scene_dicts`) with 0..3 values replaced by junk
    or keys deleted, at any depth (a SceneError naming the field, or a scene that grounds)."""
    import copy

    sd = copy.deepcopy(draw(S.scene_dicts(**kw)))
    for _ in range(draw(st.integers(0, 3))):
        nodes = slots(sd)
        if not nodes:
            break
        parent, key = draw(st.sampled_from(nodes))
        if isinstance(parent, dict) and draw(st.integers(0, 4)) == 0:
            del parent[key]
        else:
            parent[key] = draw(st.sampled_from(JUNK_VALUES))
    return sd


# ----------------------------------------------------------------------------------------
# Grounding invariants
# ----------------------------------------------------------------------------------------

def _contradicts(phrase_color: str, obj) -> bool:
    """The object states a colour clearly (no low colour / detector confidence) that is
    neither the phrase's colour nor a lexicon near colour of it."""
    from refguard.language.lexicon import load_lexicon

    have = dict(obj.attributes).get("color")
    if have is None or have == phrase_color:
        return False
    attrs = dict(obj.attributes)
    try:
        if float(attrs.get("color_confidence", 1.0)) < 0.5:
            return False
    except (TypeError, ValueError):
        return False
    if obj.confidence < 0.5:
        return False
    colors = load_lexicon().colors
    if phrase_color not in colors or have not in colors:
        return False
    near = set(colors[phrase_color].get("near", {})) | set(colors[have].get("near", {}))
    return have not in near and phrase_color not in near


def contract_problems(scene, c, *, policy=None, where: str = "ground") -> list[Problem]:
    """The grounding invariants on one contract (see the module docstring)."""
    from refguard.policy import PolicyConfig

    policy = policy or PolicyConfig()
    out: list[Problem] = []
    if c.table is not None and getattr(c.table, "valid", False):
        total = float(sum(c.table.belief.values())) if isinstance(c.table.belief, dict) else float(
            sum(v for _, v in c.table.belief))
        if not math.isfinite(total) or abs(total - 1.0) > 1e-6:
            out.append(Problem("invariant", where, f"belief sums to {total}"))
    if c.belief:
        total = sum(v for _, v in c.belief)
        if not math.isfinite(total) or total > 1.0 + 1e-6:
            out.append(Problem("invariant", where, f"reported belief sums to {total}"))
    for v in (c.p1, c.p2, c.kappa, c.entropy):
        if not math.isfinite(v):
            out.append(Problem("invariant", where, f"non-finite statistic {v}"))
    if c.decision != "execute":
        if c.target is not None or c.referent is not None:
            out.append(Problem("invariant", where, f"{c.decision} names target {c.target} / referent {c.referent}"))
        return out
    ids = {o.id for o in scene.objects}
    graph_ids = set(c.table.graph.ids) if c.table is not None else ids
    if c.target not in ids:
        out.append(Problem("invariant", where, f"executed target {c.target!r} is not in the scene"))
    if c.referent not in ids and c.referent not in graph_ids:
        out.append(Problem("invariant", where, f"executed referent {c.referent!r} is not in the scene"))
    if c.strategy != "early-commit":
        if c.p1 < policy.reobserve_p1 - 1e-9 or c.kappa < policy.reobserve_kappa - 1e-9 or \
                c.p1 - c.p2 < policy.clarify_margin - 1e-9 or c.entropy > policy.clarify_entropy + 1e-9:
            out.append(Problem("invariant", where, f"executed below the thresholds: p1 {c.p1:.3f} p2 {c.p2:.3f} "
                                                   f"kappa {c.kappa:.3f} H {c.entropy:.3f}"))
        q = c.query
        if q is not None:
            phrase, oid = (q.target, c.target) if q.action == "pick" else (
                q.anchors[0].phrase if q.anchors else None, c.referent)
            obj = scene.get(oid) if oid in ids else None
            if phrase is not None and obj is not None and phrase.ref is None:
                want = phrase.attr("color")
                if want is not None and _contradicts(want, obj):
                    out.append(Problem("invariant", where, f"executed on {oid} ({dict(obj.attributes).get('color')})"
                                                           f" for '{phrase.describe()}'"))
                for e in phrase.exclude:
                    ex = e.attr("color")
                    if ex is not None and e.category is None and dict(obj.attributes).get("color") == ex \
                            and obj.confidence >= 0.5 and "color_confidence" not in dict(obj.attributes):
                        out.append(Problem("invariant", where, f"executed on {oid}, which fits the excluded "
                                                               f"'{e.describe()}'"))
    return out


def timed(kind_where: str, fn: Callable[[], Any], hang_s: float = HANG_S) -> tuple[Any, list[Problem]]:
    """Run ``fn``; an exception that is not a RefguardError is a ``traceback`` problem,
    a run over ``hang_s`` a ``hang``. Returns (value or None, problems)."""
    t0 = time.perf_counter()
    problems: list[Problem] = []
    value = None
    try:
        value = fn()
    except RefguardError:
        pass
    except RecursionError as e:  # MemoryError / RecursionError are bugs too
        problems.append(Problem("traceback", kind_where, f"{type(e).__name__}: {str(e)[:200]}"))
    except Exception as e:  # noqa: BLE001 -- exactly what the fuzzer looks for
        tb = traceback.format_exc(limit=-3).strip().splitlines()
        problems.append(Problem("traceback", kind_where, f"{type(e).__name__}: {str(e)[:200]} | "
                                                         + " / ".join(x.strip() for x in tb[-4:-1])))
    dt = time.perf_counter() - t0
    if dt > hang_s:
        problems.append(Problem("hang", kind_where, f"{dt:.2f} s"))
    return value, problems


def ground_problems(scene_d: dict, instruction: str, *, strategy: str = "refguard",
                    hang_s: float = HANG_S, repeat: bool = False) -> list[Problem]:
    """Parse the scene, ground the instruction, check every contract; with ``repeat``,
    ground again on a fresh parse of the scene and require the same JSON (determinism)."""
    from refguard.grounding import GroundingConfig, ground
    from refguard.scene import parse_scene

    where = f"ground {instruction[:60]!r}"
    scene, probs = timed(where, lambda: parse_scene(scene_d), hang_s)
    if scene is None:
        return probs
    result, more = timed(where, lambda: ground(scene, instruction, config=GroundingConfig(strategy=strategy)),
                         hang_s)
    probs += more
    if result is not None:
        cur = scene
        from refguard.grounding import apply_execution
        for k, c in enumerate(result.primitives):
            probs += contract_problems(cur, c, where=f"{where} primitive {k}")
            if c.executed and c.action == "pick" and cur.held is not None:
                probs.append(Problem("invariant", f"{where} primitive {k}",
                                     f"a pick of {c.target} executed while holding {cur.held}"))
            if c.executed:
                cur = apply_execution(cur, c)
        try:
            first = json.dumps(result.to_json(), allow_nan=False)
        except (TypeError, ValueError) as e:
            probs.append(Problem("invariant", where, f"result JSON: {e}"))
            first = None
        if repeat and first is not None:
            again, more = timed(where, lambda: ground(parse_scene(scene_d), instruction,
                                                      config=GroundingConfig(strategy=strategy)), hang_s)
            probs += more
            if again is not None and json.dumps(again.to_json(), allow_nan=False) != first:
                probs.append(Problem("invariant", where, "a second run gave a different result"))
    return probs


# ----------------------------------------------------------------------------------------
# The CLI in-process
# ----------------------------------------------------------------------------------------

def run_cli(argv: list[str], *, stdin: str = "") -> tuple[int, str, str]:
    """``refguard.cli.main(argv)`` with stdout / stderr captured and ``stdin`` as input.
    SystemExit (argparse) gives its code. Other exceptions propagate (a bug)."""
    from refguard.cli import main

    out, err = io.StringIO(), io.StringIO()
    old_in = os.sys.stdin
    os.sys.stdin = io.StringIO(stdin)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(list(argv))
            except SystemExit as e:
                code = e.code if isinstance(e.code, int) else (0 if e.code is None else 2)
    finally:
        os.sys.stdin = old_in
    return int(code or 0), out.getvalue(), err.getvalue()


def cli_problems(argv: list[str], *, stdin: str = "", expect_lines: int | None = None,
                 hang_s: float = HANG_S) -> list[Problem]:
    """Run the CLI; a traceback, an internal error (exit 3), a hang, or (with
    ``expect_lines``) a number of output lines other than expected is a problem. Every
    ``--json`` output line must be a JSON object."""
    where = "refguard " + " ".join(a if len(a) < 40 else a[:37] + "..." for a in argv)
    res, probs = timed(where, lambda: run_cli(argv, stdin=stdin), hang_s)
    if res is None:
        return probs
    code, out, err = res
    if code == 3 or "Traceback" in err or "internal error" in err:
        probs.append(Problem("traceback", where, f"exit {code}: {err.strip().splitlines()[-1][:200] if err else ''}"))
    if code not in (0, 1, 2, 3):
        probs.append(Problem("traceback", where, f"exit code {code}"))
    if "--json" not in argv and code in (0, 1):
        raw = [ch for ch in out + err if (ord(ch) < 32 and ch not in "\n\t") or ord(ch) == 127]
        if raw:
            probs.append(Problem("output", where, f"raw control characters reach the terminal: {raw[:5]!r}"))
    if "--json" in argv and code in (0, 1):
        lines = out.splitlines()
        for ln in lines:
            try:
                if not isinstance(json.loads(ln), dict):
                    raise ValueError("not an object")
            except ValueError as e:
                probs.append(Problem("output", where, f"output line is not a JSON object ({e}): {ln[:80]!r}"))
                break
        if expect_lines is not None and len(lines) != expect_lines:
            probs.append(Problem("output", where, f"{expect_lines} input lines, {len(lines)} output lines"))
    return probs


# ----------------------------------------------------------------------------------------
# Batch files
# ----------------------------------------------------------------------------------------

@st.composite
def batch_lines(draw, kind: str) -> bytes:
    """One line of a ``ground`` (kind "ground") or ``parse`` batch file, good or hostile."""
    choice = draw(st.integers(0, 11))
    if choice <= 4:
        if kind == "ground":
            sd, instr = draw(scenes_and_instructions(max_objects=5))
            return json.dumps({"scene": sd, "instruction": instr}).encode()
        return json.dumps({"instruction": draw(instructions()), "extra": [1, 2]}).encode()
    return draw(st.sampled_from([
        b"", b"   ", b"\xff\xfe\xfa", b"[" * 50_000 + b"]" * 50_000,
        b'{"instruction": "pick the cup", "n": ' + b"9" * 5000 + b"}",
        b"null", b"[1, 2]", b'"pick the cup"', b"{", b'{"instruction": 5}', b'{"scene": {}, "instruction": "x"}',
        b'{"instruction": "pick the cup", "scene": {"schema": "refguard.scene/v1", "objects": "no"}}',
        b'{"instruction": NaN}', b'{"instruction": "\\ud800"}', b"\x00\x00", b"\r",
    ]))


@st.composite
def batch_files(draw, kind: str) -> list[bytes]:
    return draw(st.lists(batch_lines(kind), min_size=1, max_size=6))


def batch_problems(lines: list[bytes], kind: str, *, hang_s: float = HANG_S) -> list[Problem]:
    """Write the lines to a file, run ``refguard <kind> --batch FILE --json``: exactly one
    JSON object per input line (a line is what ``bytes.split(b"\\n")`` gives, a final
    newline ending the last line), no traceback."""
    data = b"\n".join(lines) + b"\n"
    n = data.count(b"\n")
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "batch.jsonl")
        with open(path, "wb") as f:
            f.write(data)
        return cli_problems([kind, "--batch", path, "--json"], expect_lines=n, hang_s=hang_s * max(1, len(lines)))


# ----------------------------------------------------------------------------------------
# CLI options
# ----------------------------------------------------------------------------------------

GOOD_SCENE = S.scene_dict([S.object_dict("cup_1", "cup", (0.45, 0.1, 0.05), (0.08, 0.08, 0.1),
                                         attributes={"color": "red"}),
                           S.object_dict("cup_2", "cup", (0.45, -0.1, 0.05), (0.08, 0.08, 0.1)),
                           S.object_dict("bowl_1", "bowl", (0.6, 0.0, 0.03), (0.14, 0.14, 0.06))])


@st.composite
def cli_argvs(draw, files: dict[str, str]) -> list[str]:
    """An argument list for ``parse`` or ``ground``: known options with good and bad values,
    unknown options, repeated options, instructions of every kind. ``files`` maps a name
    to a path (good / bad scenes, configs, batch files, a directory, a missing file)."""
    cmd = draw(st.sampled_from(["parse", "ground", "ground", "bogus", ""]))
    argv = [cmd] if cmd else []
    paths = st.sampled_from(sorted(files.values()))
    opts = {
        "--json": None, "--debug": None, "-v": None, "--interactive": None,
        "--scene": paths, "--batch": paths, "--config": paths,
        "--strategy": st.sampled_from(["refguard", "hard-af", "early-commit", "best", "", "-1"]),
        "--policy": st.sampled_from(["default", "paper", "strict", ""]),
        "--parser": st.sampled_from(["offline", "llm", "gpt"]),
        "--seed": st.sampled_from(["-1", "0", "x"]), "--nope": None,
    }
    for _ in range(draw(st.integers(0, 5))):
        name = draw(st.sampled_from(sorted(opts)))
        argv.append(name)
        if opts[name] is not None and draw(st.integers(0, 9)) > 0:
            argv.append(draw(opts[name]))
    if draw(st.integers(0, 3)) > 0:
        argv.insert(draw(st.integers(1 if argv else 0, len(argv))), draw(instructions()))
    return argv


def cli_files(d: str) -> dict[str, str]:
    """The files :func:`cli_argvs` points at, written into directory ``d``."""
    ansi = S.scene_dict([S.object_dict("\x1b[31mcup\x1b[0m", "cup", (0.45, 0.1, 0.05), (0.08, 0.08, 0.1)),
                         S.object_dict("cup\ud800\r\x07", "cup\x1b]0;x\x07", (0.45, -0.1, 0.05), (0.08, 0.08, 0.1))])
    files = {"scene": GOOD_SCENE, "scene_bad": {"schema": "refguard.scene/v1", "objects": [{"id": 5}]},
             "scene_ansi": ansi,
             "config_good": {"clarify_margin": 0.2},
             "config_bad": {"clarify_entropy": "Infinity", "split_to_clarify": "yes", "name": 5},
             "batch_parse": None, "batch_ground": None}
    out = {}
    for name, content in files.items():
        p = os.path.join(d, f"{name}.json")
        with open(p, "w", encoding="utf-8") as f:
            if name == "batch_parse":
                f.write('{"instruction": "pick the red cup"}\n\n{"instruction": "put it in the bowl"}\n')
            elif name == "batch_ground":
                f.write(json.dumps({"scene": GOOD_SCENE, "instruction": "pick the red cup"}) + "\n")
            else:
                json.dump(content, f)
        out[name] = p
    junk = os.path.join(d, "junk.bin")
    with open(junk, "wb") as f:
        f.write(b"\xff\x00{[" * 100)
    out["junk"] = junk
    out["dir"] = d
    out["missing"] = os.path.join(d, "missing.json")
    return out


# ----------------------------------------------------------------------------------------
# LLM replies from a local server
# ----------------------------------------------------------------------------------------

class LLMServer:
    """A threaded 127.0.0.1 server answering each POST with the next queued
    ``(status, headers, body bytes, chunk_delay_s)``; use as a context manager."""

    def __init__(self):
        import threading
        from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

        queue: list = []
        self.queue = queue

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self):  # noqa: N802
                self.rfile.read(int(self.headers.get("Content-Length", 0) or 0))
                status, headers, body, delay = queue.pop(0) if queue else (500, (), b"{}", 0.0)
                try:
                    self.send_response(status)
                    for k, v in headers:
                        self.send_header(k, v)
                    self.end_headers()
                    step = max(1, len(body) // 4) if delay else len(body) or 1
                    for k in range(0, len(body), step):
                        self.wfile.write(body[k:k + step])
                        self.wfile.flush()
                        if delay:
                            time.sleep(delay)
                except (BrokenPipeError, ConnectionResetError):
                    pass

            def log_message(self, *a):
                pass

        self.srv = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.srv.daemon_threads = True
        self.thread = threading.Thread(target=self.srv.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)

    @property
    def base_url(self) -> str:
        host, port = self.srv.server_address[:2]
        return f"http://{host}:{port}/v1"

    def __enter__(self) -> "LLMServer":
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.srv.shutdown()
        self.srv.server_close()


def _completion(content: Any) -> dict:
    return {"id": "x", "object": "chat.completion",
            "choices": [{"index": 0, "message": {"role": "assistant", "content": content}}]}


@st.composite
def json_values(draw, depth: int = 0) -> Any:
    leaves = st.one_of(st.none(), st.booleans(), st.integers(-10, 10**6), st.floats(allow_nan=False,
                       allow_infinity=False), st.text(max_size=12),
                       st.sampled_from(["pick", "place", "cup", "near", "held", "robot", "target", ""]))
    if depth >= 3:
        return draw(leaves)
    return draw(st.one_of(leaves, st.lists(json_values(depth + 1), max_size=3),
                          st.dictionaries(st.sampled_from(["category", "relation", "action", "target", "anchors",
                                                           "ref", "text", "start", "end", "x"]),
                                          json_values(depth + 1), max_size=4)))


@st.composite
def mutated_programs(draw, instruction: str) -> Any:
    """The offline program of ``instruction`` in the strict schema's form, with a few of
    its values replaced (words from elsewhere, wrong types, missing keys)."""
    from refguard.language import parse
    from refguard.language.llm import LLMError, strict_json

    prog = parse(instruction)
    try:
        data: Any = strict_json(prog)
    except LLMError:
        data = {"primitives": [], "error": "x", "unparsed": []}
    for _ in range(draw(st.integers(0, 3))):
        nodes = slots(data)
        if not nodes:
            break
        parent, key = draw(st.sampled_from(nodes))
        op = draw(st.integers(0, 3))
        if op == 0:
            parent[key] = draw(st.sampled_from(CATEGORIES + COLORS + ("left_of", "near", "camera", "user")))
        elif op == 1:
            parent[key] = draw(json_values())
        elif op == 2 and isinstance(parent, dict):
            del parent[key]
        else:
            parent[key] = draw(st.sampled_from([None, [], {}, 10**30, -1, True]))
    return data


@st.composite
def llm_replies(draw, instruction: str) -> tuple[int, tuple, bytes, float]:
    """(status, headers, body, chunk delay): mostly a completion around a (mutated)
    program, sometimes junk, a redirect, an error status, a lying Content-Length, a
    slow trickle."""
    kind = draw(st.integers(0, 12))
    if kind <= 6:
        content = json.dumps(draw(mutated_programs(instruction)))
        body = json.dumps(_completion(content)).encode()
    elif kind == 7:
        body = json.dumps(_completion(draw(json_values()))).encode()
    elif kind == 8:
        body = json.dumps(draw(json_values())).encode()
    elif kind == 9:
        body = draw(st.sampled_from([b"", b"\xff\xfe", b"[" * 20000, b'{"choices": ' + b"1" * 5000 + b"}",
                                     json.dumps(_completion("[" * 5000 + "]" * 5000)).encode(), b"<html>"]))
    else:
        body = json.dumps(_completion(json.dumps({"primitives": [], "error": None, "unparsed": []}))).encode()
    status = 200
    if kind == 10:
        status = draw(st.sampled_from([301, 302, 307, 400, 401, 429, 500, 503]))
    headers: tuple = (("Content-Type", "application/json"),)
    if status in (301, 302, 307):
        headers += (("Location", "/v1/elsewhere"),)
    length = draw(st.sampled_from(["right", "right", "none", "short", "huge"]))
    if length == "right":
        headers += (("Content-Length", str(len(body))),)
    elif length == "short" and body:
        headers += (("Content-Length", str(len(body) // 2)),)
    elif length == "huge":
        headers += (("Content-Length", str(10**10)),)
    delay = 0.6 if kind == 11 else 0.0  # 4 chunks 0.6 s apart against a 1 s deadline
    return status, headers, body, delay


def llm_problems(server: LLMServer, instruction: str, reply: tuple, *, hang_s: float = HANG_S) -> list[Problem]:
    """Queue ``reply``, parse ``instruction`` with the LLM parser (1 s deadline): a
    Program or an LLMError, never another exception; a returned program without notes
    passes the cross-check; well within the deadline plus slack."""
    from refguard.language.llm import LLMConfig, LLMParser, cross_check

    server.queue.clear()
    server.queue.append(reply)
    parser = LLMParser(LLMConfig(base_url=server.base_url, model="fuzz", api_key="sk-fuzz", timeout_s=1.0))
    where = f"llm {instruction[:50]!r} status {reply[0]}"
    prog, probs = timed(where, lambda: parser.parse(instruction), hang_s)
    if prog is not None and prog.primitives and not prog.notes:
        bad = cross_check(instruction, prog)
        if bad:
            probs.append(Problem("invariant", where, f"program names what the instruction does not say: {bad[0]}"))
    if prog is not None:
        try:
            json.dumps(prog.to_json(), allow_nan=False)
        except (TypeError, ValueError) as e:
            probs.append(Problem("invariant", where, f"program JSON: {e}"))
    return probs


def scene_file_problems(scene_d: Any, instruction: str, *, hang_s: float = HANG_S) -> list[Problem]:
    """``refguard ground --scene FILE --json INSTRUCTION`` on a (hostile) scene file: exit
    0 / 1 / 2, one JSON object when it grounds, never a traceback."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "scene.json")
        with open(path, "w", encoding="utf-8") as f:
            json.dump(scene_d, f)  # NaN / Infinity written as JSON's extensions
        return cli_problems(["ground", "--scene", path, "--json", instruction], expect_lines=1, hang_s=hang_s)

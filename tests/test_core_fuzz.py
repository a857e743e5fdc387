"""Fuzzing the scene boundary and the grounding entry points.

Malformed ``refguard.scene/v1`` JSON (wrong types, missing fields, NaN/inf, negative
sizes, bad extrinsics, duplicate ids, huge lists, nested junk) must be refused with a
:class:`refguard.errors.SceneError` whose message names the field, never any other
exception; through the CLI it must give exit code 2 (``--scene``) or a per-line error
(``--batch``) and never a traceback. Valid but odd scenes must ground to a finite contract.
"""

from __future__ import annotations

import copy
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from refguard.errors import SceneError
from refguard.frames import look_at
from refguard.grounding import GroundingConfig, ground_primitive
from refguard.language.query import ObjectPhrase, PrimitiveQuery
from refguard.scene import Scene, load_scene, parse_scene

import strategies as S

FUZZ = settings(max_examples=int(os.environ.get("REFGUARD_FUZZ_EXAMPLES", "200")), deadline=None,
                suppress_health_check=[HealthCheck.too_slow])



def base_scene() -> dict:
    """A valid scene touching every part of the schema."""
    return {
        "schema": "refguard.scene/v1",
        "cameras": {"external": {"extrinsics": look_at((1.25, 0.0, 0.65), (0.45, 0.0, 0.0)).tolist(),
                                 "intrinsics": dict(S.INTRINSICS)}},
        "user": {"position": [1.3, 0.0, 0.4], "yaw": 3.14159},
        "objects": [
            {"id": "bowl_1", "category": "bowl", "attributes": {"color": "black"},
             "position": [0.45, 0.10, 0.03], "size": [0.13, 0.13, 0.06], "yaw": 0.0,
             "confidence": 0.95, "visibility": 1.0, "graspable": True, "receptacle": True},
            {"id": "cup_1", "category": "cup", "position": [0.40, -0.10, 0.05], "size": [0.08, 0.08, 0.10]},
            {"id": "cup_2", "category": "cup", "position": [0.55, -0.05, 0.05], "size": [0.08, 0.08, 0.10],
             "attributes": {"color": "red", "material": "ceramic"}},
        ],
        "held": None,
    }


def _set(d: dict, path: tuple, value) -> dict:
    d = copy.deepcopy(d)
    cur = d
    for p in path[:-1]:
        cur = cur[p]
    cur[path[-1]] = value
    return d


def _delete(d: dict, path: tuple) -> dict:
    d = copy.deepcopy(d)
    cur = d
    for p in path[:-1]:
        cur = cur[p]
    del cur[path[-1]]
    return d


def _show(path: tuple) -> str:
    """('objects', 1, 'size', 2) -> 'objects[1].size[2]' (the SceneError field syntax)."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out


def _expect_error(d, field: str) -> SceneError:
    with pytest.raises(SceneError) as ei:
        parse_scene(d)
    assert field in str(ei.value), (field, str(ei.value))
    assert str(ei.value).startswith(ei.value.field)
    return ei.value


# ----------------------------------------------------------------------------------------
# Catalogue of malformed scenes: each must name its field
# ----------------------------------------------------------------------------------------

NUMBER_PATHS = [("objects", 0, "position", 0), ("objects", 1, "position", 2), ("objects", 2, "size", 1),
                ("objects", 0, "yaw"), ("objects", 1, "confidence"), ("objects", 2, "visibility"),
                ("user", "yaw"), ("user", "position", 1), ("cameras", "external", "intrinsics", "fx"),
                ("cameras", "external", "intrinsics", "height"), ("cameras", "external", "extrinsics", 0, 3),
                ("cameras", "external", "extrinsics", 2, 1)]
NOT_NUMBERS = ["0.1", None, True, False, [], [0.1], {}, {"v": 1}, float("nan"), float("inf"), -float("inf")]


@pytest.mark.parametrize("path", NUMBER_PATHS, ids=_show)
def test_non_numbers_are_refused_with_the_field(path):
    for bad in NOT_NUMBERS:
        _expect_error(_set(base_scene(), path, bad), _show(path))


def test_integers_too_large_for_a_float_are_refused_with_the_field():
    """10**400 is a valid JSON number but no float: it must be a SceneError, not an
    OverflowError. Known failure (core bug): ``scene._is_number`` calls
    ``math.isfinite(v)`` on a Python int, which raises OverflowError for |v| > ~1.8e308."""
    for path in [("objects", 0, "position", 0), ("objects", 1, "confidence"), ("user", "yaw"),
                 ("cameras", "external", "extrinsics", 1, 3), ("cameras", "external", "intrinsics", "width")]:
        for big in (10 ** 400, -(10 ** 400)):
            _expect_error(_set(base_scene(), path, big), _show(path))


@pytest.mark.parametrize("path,value", [
    (("objects", 0, "size", 0), -0.1), (("objects", 1, "size", 2), 0.0), (("objects", 2, "size", 1), -1e-9),
    (("objects", 0, "confidence"), 1.5), (("objects", 1, "confidence"), -0.01),
    (("objects", 2, "visibility"), 2.0), (("objects", 0, "visibility"), -1.0),
    (("cameras", "external", "intrinsics", "fx"), -615.0), (("cameras", "external", "intrinsics", "width"), 0),
], ids=lambda v: _show(v) if isinstance(v, tuple) else repr(v))
def test_out_of_range_numbers_are_refused_with_the_field(path, value):
    _expect_error(_set(base_scene(), path, value), _show(path))


@pytest.mark.parametrize("path", [
    ("objects", 0, "id"), ("objects", 1, "category"), ("objects", 2, "position"), ("objects", 0, "size"),
    ("cameras", "external", "extrinsics"), ("cameras", "external", "intrinsics", "cy"),
    ("user", "position"), ("user", "yaw"), ("objects",), ("schema",)], ids=_show)
def test_missing_required_fields_are_named(path):
    _expect_error(_delete(base_scene(), path), _show(path))


@pytest.mark.parametrize("path,value", [
    (("objects",), {}), (("objects",), "bowl"), (("objects",), None), (("objects", 1), 5), (("objects", 2), None),
    (("objects", 0, "id"), 7), (("objects", 0, "id"), ""), (("objects", 1, "category"), "   "),
    (("objects", 1, "category"), ["cup"]), (("objects", 0, "position"), [0.1, 0.2]),
    (("objects", 0, "position"), "0.1 0.2 0.3"), (("objects", 0, "size"), [0.1] * 4),
    (("objects", 0, "attributes"), ["black"]), (("objects", 0, "attributes", "color"), {"a": [1, {"b": None}]}),
    (("objects", 0, "attributes", "color"), True), (("objects", 0, "graspable"), "yes"),
    (("objects", 0, "receptacle"), 1), (("cameras",), ["external"]), (("cameras", "external"), "cam"),
    (("cameras", "external", "intrinsics"), [615.0]), (("user",), 3), (("user", "position"), [1, 2]),
    (("held",), 5), (("held",), "no_such_object"), (("schema",), "refguard.scene/v2"), (("schema",), None),
], ids=lambda v: _show(v) if isinstance(v, tuple) else type(v).__name__)
def test_wrong_types_are_refused_with_the_field(path, value):
    _expect_error(_set(base_scene(), path, value), _show(path))


@pytest.mark.parametrize("extrinsics", [
    np.eye(4).tolist()[:3],                                     # 3 rows
    [r[:3] for r in np.eye(4).tolist()],                        # 4x3
    [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]],   # bad last row
    [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],   # scaled, not a rotation
    [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],  # a reflection (det -1)
    [[1, 1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],   # sheared
    [[0] * 4] * 4,                                              # all zero
    "identity", None, {},
], ids=["3rows", "4x3", "last-row", "scaled", "reflection", "shear", "zeros", "str", "null", "dict"])
def test_bad_extrinsics_are_refused(extrinsics):
    _expect_error(_set(base_scene(), ("cameras", "external", "extrinsics"), extrinsics),
                  "cameras.external.extrinsics")


def test_duplicate_ids_are_refused_naming_objects_and_the_id():
    d = _set(base_scene(), ("objects", 2, "id"), "cup_1")
    e = _expect_error(d, "objects")
    assert "cup_1" in str(e)


@pytest.mark.parametrize("name", ["robot", "user"])
def test_reserved_camera_names_are_refused(name):
    d = base_scene()
    d["cameras"][name] = d["cameras"].pop("external")
    _expect_error(d, f"cameras.{name}")


def test_huge_lists():
    """Thousands of valid objects parse; a 100 000-number position is refused by name with
    a short message; a huge ignored extra key is fine."""
    d = base_scene()
    proto = d["objects"][1]
    d["objects"] = [dict(proto, id=f"cup_{k}", position=[0.3 + (k % 50) * 0.01, (k // 50) * 0.01 - 0.3, 0.05])
                    for k in range(3000)]
    d["extra_junk"] = list(range(100_000))
    s = parse_scene(d)
    assert len(s.objects) == 3000 and s.extra["extra_junk"][-1] == 99_999
    bad = _set(base_scene(), ("objects", 1, "position"), [0.1] * 100_000)
    e = _expect_error(bad, "objects[1].position")
    assert len(str(e)) < 200


def test_nested_junk_in_extra_keys_is_ignored():
    junk: object = "x"
    for k in range(60):
        junk = {"k": [junk, k, None, {"nan": float("nan")}]}
    d = base_scene()
    d["junk"] = junk
    d["objects"][0]["detector_meta"] = junk
    d["cameras"]["external"]["serial"] = junk
    s = parse_scene(d)
    assert isinstance(s, Scene) and s.get("bowl_1").category == "bowl"


# ----------------------------------------------------------------------------------------
# Random JSON and random mutations
# ----------------------------------------------------------------------------------------

json_scalars = st.one_of(st.none(), st.booleans(), st.integers(-10 ** 6, 10 ** 6),
                         st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=8))
json_values = st.recursive(json_scalars, lambda kids: st.one_of(
    st.lists(kids, max_size=5), st.dictionaries(st.text(max_size=8), kids, max_size=5)), max_leaves=30)


@FUZZ
@given(json_values)
def test_random_json_never_raises_anything_but_scene_error(value):
    try:
        parse_scene(value)
    except SceneError as e:
        assert e.field and str(e).startswith(e.field)


def _paths(v, prefix=()):
    """Every path into a JSON value (dict keys and list indices), parents first."""
    yield prefix
    if isinstance(v, dict):
        for k, x in v.items():
            yield from _paths(x, prefix + (k,))
    elif isinstance(v, list):
        for k, x in enumerate(v):
            yield from _paths(x, prefix + (k,))


BASE_PATHS = [p for p in _paths(base_scene()) if p]


@FUZZ
@given(st.sampled_from(BASE_PATHS), st.one_of(json_values, st.just("__delete__")))
def test_random_mutation_gives_a_scene_or_an_error_naming_a_field(path, value):
    """Replace (or delete) any part of a valid scene with random JSON: the result is a valid
    Scene or a SceneError naming a field on the mutated path (or ``objects`` for a
    duplicate id, ``held`` for a dangling held id)."""
    d = _delete(base_scene(), path) if value == "__delete__" else _set(base_scene(), path, value)
    try:
        s = parse_scene(d)
    except SceneError as e:
        assert str(e).startswith(e.field)
        mutated = _show(path)
        # the field is the mutated path, one of its parents, or one of its children
        related = e.field.startswith(mutated) or mutated.startswith(e.field)
        assert related or e.field in ("objects", "held"), (mutated, str(e))
    else:
        assert isinstance(s, Scene)


# ----------------------------------------------------------------------------------------
# Valid but odd scenes ground to finite contracts
# ----------------------------------------------------------------------------------------

@st.composite
def odd_scenes(draw):
    """Valid scenes at the edges of the schema: tiny and huge boxes, far-away positions,
    zero confidence/visibility, identical positions, unknown categories."""
    n = draw(st.integers(1, 6))
    objs = []
    for k in range(n):
        cat = draw(st.sampled_from(S.CATEGORIES + ("zorblax", "Cup", "BOWL  ")))
        pos = [draw(st.floats(-1e3, 1e3)) for _ in range(3)]
        size = [draw(st.floats(1e-4, 10.0)) for _ in range(3)]
        objs.append(S.object_dict(f"o{k}", cat, pos, size, yaw=draw(st.floats(-1e3, 1e3)),
                                  confidence=draw(st.floats(0.0, 1.0)), visibility=draw(st.floats(0.0, 1.0)),
                                  graspable=draw(st.booleans())))
    cams = {"external": draw(S.camera_dicts())} if draw(st.booleans()) else {}
    held = draw(st.sampled_from([None] + [o["id"] for o in objs]))
    return S.scene_dict(objs, cameras=cams, held=held)


@FUZZ
@given(odd_scenes(), st.data(), st.sampled_from(["refguard", "hard-af", "early-commit"]))
def test_odd_valid_scenes_ground_to_finite_contracts(sd, data, strategy):
    scene = parse_scene(sd)
    q = data.draw(S.queries(sd))
    with np.errstate(all="ignore"):
        c = ground_primitive(scene, q, config=GroundingConfig(strategy=strategy))
    out = json.dumps(c.to_json(), allow_nan=False)
    assert c.decision in ("execute", "clarify", "reobserve", "abort")
    assert json.loads(out)["action"] == q.action


# ----------------------------------------------------------------------------------------
# Random instructions through ground (needs the offline parser)
# ----------------------------------------------------------------------------------------

WORDS = ["pick", "place", "put", "the", "a", "red", "cup", "bowl", "it", "on", "in", "left", "right", "of", "block",
         "near", "my", "from", "view", "and", "then", "between", "leftmost", "robot's", "camera", ",", ".", "!",
         "plate", "apple", "behind", "front", "no", "under", "grab", "that", "one", "?", "'", "\"", "😀", "\x00"]


@FUZZ
@given(st.one_of(st.text(max_size=80), st.lists(st.sampled_from(WORDS), max_size=14).map(" ".join)),
       st.one_of(st.just(base_scene()), S.scene_dicts()), st.sampled_from(["refguard", "hard-af", "early-commit"]))
def test_random_instructions_through_ground_never_raise(text, sd, strategy):
    """Any text on any valid scene: a finite result; an error exactly when nothing was
    grounded; every primitive but the last executed (grounding stops at the first that is
    not)."""
    from refguard.grounding import ground
    res = ground(parse_scene(sd), text, config=GroundingConfig(strategy=strategy))
    out = json.loads(json.dumps(res.to_json(), allow_nan=False))
    assert out["instruction"] == text
    prims = out["primitives"]
    assert (out["error"] is None) == bool(prims), out
    assert all(p["decision"] == "execute" for p in prims[:-1])
    assert all(p["decision"] in ("execute", "clarify", "reobserve", "abort") for p in prims)


# ----------------------------------------------------------------------------------------
# The CLI
# ----------------------------------------------------------------------------------------

def _refguard() -> list[str]:
    exe = Path(sys.executable).with_name("refguard")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "refguard.cli"]


def _run(args, **kw) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONWARNINGS="ignore")
    return subprocess.run(_refguard() + args, capture_output=True, text=True, timeout=120, env=env, **kw)


BAD_BATCH_LINES = [
    ("{not json", "line 1"),
    ("[1, 2, 3]", "line 2"),
    (json.dumps({"instruction": "pick the cup"}), "scene"),
    (json.dumps({"scene": _set(base_scene(), ("objects", 0, "size", 1), -0.2), "instruction": "pick the cup"}),
     "scene.objects[0].size[1]"),
    (json.dumps({"scene": _set(base_scene(), ("objects", 2, "id"), "cup_1"), "instruction": "pick the cup"}),
     "scene.objects"),
    (json.dumps({"scene": _set(base_scene(), ("cameras", "external", "extrinsics", 0, 0), 3.0),
                 "instruction": "pick the cup"}), "scene.cameras.external.extrinsics"),
    (json.dumps({"scene": _delete(base_scene(), ("objects", 1, "category")), "instruction": "x"}),
     "scene.objects[1].category"),
    (json.dumps({"scene": base_scene(), "instruction": 42}), "instruction"),
    (json.dumps({"scene": "scene.json", "instruction": "pick the cup"}), "scene"),
    ('{"scene": {"schema": "refguard.scene/v1", "objects": [{"id": "a", "category": "cup", '
     '"position": [NaN, 0, 0], "size": [1, 1, 1]}]}, "instruction": "pick the cup"}', "scene.objects[0].position[0]"),
]


def test_cli_batch_reports_each_malformed_line_and_goes_on(tmp_path):
    lines = [ln for ln, _ in BAD_BATCH_LINES]
    valid = json.dumps({"scene": base_scene(), "instruction": "pick the red cup", "id": 7})
    lines.insert(3, valid)  # one valid line among the bad ones
    f = tmp_path / "batch.jsonl"
    f.write_text("\n".join(lines) + "\n\n", encoding="utf-8")
    p = _run(["ground", "--batch", str(f), "--json"])
    assert "Traceback" not in p.stderr, p.stderr
    assert p.returncode == 1, p.stderr  # lines failed: the exit status says so (issue 12)
    out = [json.loads(x) for x in p.stdout.splitlines()]
    # the blank line at the end is a line too: it gets its error object (issue 12)
    assert out.pop()["error"] == f"line {len(lines) + 1}: blank line"
    assert len(out) == len(lines)
    expected = [fld for _, fld in BAD_BATCH_LINES]
    good = out.pop(3)
    assert good["instruction"] == "pick the red cup" and good["error"] is None and good["primitives"]
    for res, fld in zip(out, expected):
        assert res["primitives"] == [] and isinstance(res["error"], str), res
        assert fld in res["error"], (fld, res["error"])


BAD_SCENE_FILES = [
    ("not-json.json", "{\"schema\": ", "scene"),
    ("list.json", "[]", "scene"),
    ("empty.json", "", "scene"),
    ("neg-size.json", json.dumps(_set(base_scene(), ("objects", 1, "size", 0), -1)), "objects[1].size[0]"),
    ("nan-pos.json", json.dumps(_set(base_scene(), ("objects", 0, "position", 2), float("nan"))),
     "objects[0].position[2]"),
    ("bad-extr.json", json.dumps(_set(base_scene(), ("cameras", "external", "extrinsics", 3), [0, 0, 1, 1])),
     "cameras.external.extrinsics"),
    ("dup.json", json.dumps(_set(base_scene(), ("objects", 1, "id"), "bowl_1")), "objects"),
    ("binary.json", b"\xff\xfe\x00garbage", "scene"),
]


def test_cli_bad_scene_files_exit_2_naming_the_field(tmp_path):
    for name, content, fld in BAD_SCENE_FILES:
        f = tmp_path / name
        f.write_bytes(content if isinstance(content, bytes) else content.encode("utf-8"))
        p = _run(["ground", "--scene", str(f), "--json", "pick the cup"])
        assert p.returncode == 2, (name, p.returncode, p.stderr)
        assert "Traceback" not in p.stderr, (name, p.stderr)
        assert p.stderr.startswith("error:") and fld in p.stderr, (name, p.stderr)
        assert p.stdout == ""
    p = _run(["ground", "--scene", str(tmp_path / "missing.json"), "--json", "pick the cup"])
    assert p.returncode == 2 and "not found" in p.stderr and "Traceback" not in p.stderr


def _deep(n: int = 100_000) -> str:
    return "[" * n + "]" * n


def test_cli_deeply_nested_scene_file_is_refused_without_traceback(tmp_path):
    """Known failure (core bug): ``scene.load_scene`` catches only JSONDecodeError, but
    ``json.loads`` raises RecursionError on deeply nested arrays and ValueError on integers
    with more than 4300 digits; both escape as tracebacks (exit 1)."""
    cases = {"deep.json": _deep(),
             "bigint.json": '{"schema": "refguard.scene/v1", "objects": [], "note": ' + "9" * 5000 + "}"}
    for name, text in cases.items():
        f = tmp_path / name
        f.write_text(text, encoding="utf-8")
        with pytest.raises(SceneError) as ei:
            load_scene(f)
        assert "scene" in str(ei.value)
        p = _run(["ground", "--scene", str(f), "--json", "pick the cup"])
        assert "Traceback" not in p.stderr, (name, p.stderr[-300:])
        assert p.returncode == 2 and p.stderr.startswith("error:"), (name, p.returncode)


def test_cli_batch_deeply_nested_line_is_reported_without_traceback(tmp_path):
    """Known failure (core bug): ``cli.read_jsonl`` catches only JSONDecodeError, so one
    deeply nested line (RecursionError) or one 5000-digit integer (ValueError) kills the
    whole batch with a traceback instead of an error line."""
    good = json.dumps({"scene": {"schema": "refguard.scene/v1", "objects": []}, "instruction": 5})
    f = tmp_path / "batch.jsonl"
    f.write_text("\n".join([
        '{"scene": ' + _deep() + ', "instruction": "pick the cup"}',
        '{"scene": {}, "instruction": "pick", "n": ' + "9" * 5000 + "}",
        good]) + "\n", encoding="utf-8")
    p = _run(["ground", "--batch", str(f), "--json"])
    assert "Traceback" not in p.stderr, p.stderr[-300:]
    out = [json.loads(x) for x in p.stdout.splitlines()]
    assert len(out) == 3 and all(r["error"] and r["primitives"] == [] for r in out)
    assert "line 1" in out[0]["error"] and "line 2" in out[1]["error"] and "instruction" in out[2]["error"]

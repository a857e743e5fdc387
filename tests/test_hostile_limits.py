"""Bounded cost on hostile input (issue 12, item 1): explicit limits with errors that name
them, and no quadratic string or pair work on a path that does not need it.

Cost is checked without timing: by peak memory (tracemalloc) or by counting the work done
(pairs of objects whose geometry is computed, tails of a label looked up), so the tests
give the same verdict on a loaded machine.
"""

from __future__ import annotations

import json
import tracemalloc

import pytest

from refguard import limits
from refguard.bench.scenes import LARGE_QUERIES, large_scene, perf_scene
from refguard.errors import SceneError
from refguard.evidence import LexiconMatcher
from refguard.graph import SceneGraph
from refguard.grounding import ground_primitive
from refguard.hypotheses import TableConfig, build_table
from refguard.language import parse
from refguard.language.parser import correct_word
from refguard.language.query import AnchorPhrase, ObjectPhrase, PrimitiveQuery
from refguard.scene import ObjectNode, Scene, parse_scene


def _peak_mb(fn) -> float:
    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1] / 1e6
    finally:
        tracemalloc.stop()


# ---------------------------------------------------------------------------- language

def test_spelling_corrector_cost_does_not_grow_with_a_long_word():
    # every delete of a 10,000-letter word is another 10,000-letter string: 100 MB before
    # the cap (no two neighbours alike, so the deletes are all distinct)
    word = ("abcdefghijklmnopqrstuvwxyz" * 400)[:10_000]
    assert _peak_mb(lambda: correct_word(word)) < 5
    assert correct_word(word) == word
    assert correct_word("yelow") == "yellow"  # short words are still corrected


def test_a_long_word_inside_the_instruction_limit_parses_cheaply():
    text = "pick the " + "z" * (limits.MAX_INSTRUCTION_CHARS - 20)
    assert _peak_mb(lambda: parse(text)) < 20


def test_instruction_longer_than_the_limit_is_refused_with_the_limit_named():
    text = "pick the red cup " * (limits.MAX_INSTRUCTION_CHARS // 10)
    p = parse(text)
    assert p.primitives == ()
    assert p.error is not None and "instruction" in p.error
    assert str(limits.MAX_INSTRUCTION_CHARS) in p.error.replace(",", "")


def test_a_clarification_reply_longer_than_the_limit_is_unclear_at_once():
    from refguard.language import parse_reply
    from refguard.language.query import UnclearAnswer
    reply = ("abcdefghijklmnopqrstuvwxyz" * 4000)[:100_000]  # took 43 s before the limit
    r = parse_reply(reply, n_options=2)
    assert isinstance(r, UnclearAnswer) and "MAX_INSTRUCTION_CHARS" in r.reason
    assert len(r.text) <= limits.MAX_INSTRUCTION_CHARS


def test_scene_and_config_files_over_the_size_limit_are_refused_before_reading(tmp_path, monkeypatch):
    from refguard.errors import ConfigError
    from refguard.jsonio import read_json_file
    from refguard.scene import load_scene
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 100)
    f = tmp_path / "big.json"
    f.write_text(json.dumps({"schema": "refguard.scene/v1", "objects": [], "pad": "x" * 200}))
    with pytest.raises(SceneError) as ei:
        load_scene(f)
    assert ei.value.field == "scene" and "MAX_FILE_BYTES" in ei.value.reason
    with pytest.raises(ConfigError) as ec:
        read_json_file(f, "config")
    assert ec.value.field == "config" and "MAX_FILE_BYTES" in ec.value.reason


# ---------------------------------------------------------------------------- evidence

def test_canonical_of_a_huge_category_looks_up_few_tails(monkeypatch):
    m = LexiconMatcher()
    calls = []
    orig = m._canonical_exact
    monkeypatch.setattr(m, "_canonical_exact", lambda c: calls.append(len(c)) or orig(c))
    label = "cup " * 3000 + "mug"
    assert m.category_score("mug", label) in (0.0, 1.0)
    # the old loop looked up every tail of the 3,001 words (18M characters joined in all);
    # now the label is normalised once and only short tails are looked up
    assert sum(calls) < 2 * len(label)
    # a real multi-word label still matches through its tail
    assert LexiconMatcher().category_score("soup", "alphabet soup") == 1.0


# ---------------------------------------------------------------------------- pair work

def _count_pairs(monkeypatch) -> list[int]:
    counted: list[int] = []
    for name in ("gap_xy_block", "vgap_block", "overlap_block", "inside_block", "height_diff_block"):
        orig = getattr(SceneGraph, name)

        def wrapped(self, a, b, _orig=orig):
            out = _orig(self, a, b)
            counted.append(int(out.size))
            return out
        monkeypatch.setattr(SceneGraph, name, wrapped)
    return counted


@pytest.mark.parametrize("name", ["simple", "relational", "between"])
def test_grounding_a_few_named_objects_does_pair_work_linear_in_the_scene(monkeypatch, name):
    n = 1_500
    scene = large_scene(n, seed=1)
    q = parse(LARGE_QUERIES[name]).primitives[0]
    counted = _count_pairs(monkeypatch)
    c = ground_primitive(scene, q)
    assert c.decision in ("execute", "clarify")
    # the question names a landmark near each candidate: |candidates| x N pairs at most,
    # never N x N (2.25M here)
    assert sum(counted) <= 20 * n, (name, sum(counted))


def test_large_scene_grounding_peak_memory_is_small():
    scene = large_scene(2_000, seed=0)
    q = parse(LARGE_QUERIES["simple"]).primitives[0]
    ground_primitive(scene, q)  # warm caches
    assert _peak_mb(lambda: ground_primitive(scene, q)) < 60  # was ~500 MB (N x N float arrays)


# ---------------------------------------------------------------------------- scene limits

def _nodes(ids):
    return tuple(ObjectNode(id=i, category="cup", position=(0.1 * k, 0.0, 0.05), size=(0.05, 0.05, 0.1))
                 for k, i in enumerate(ids))


def test_duplicate_id_is_named_with_both_positions():
    ids = [f"o{k}" for k in range(20_000)] + ["o17"]
    with pytest.raises(SceneError) as ei:
        Scene(objects=_nodes(ids))
    assert ei.value.field == "objects"
    assert "objects[17]" in ei.value.reason and "objects[20000]" in ei.value.reason
    assert '"o17"' in ei.value.reason


def _scene(objects, **extra):
    return {"schema": "refguard.scene/v1", "objects": objects, **extra}


def _obj(k=0, **kw):
    d = {"id": f"o{k}", "category": "cup", "position": [0.4, 0.0, 0.05], "size": [0.05, 0.05, 0.1]}
    d.update(kw)
    return d


def test_object_count_limit_is_named():
    objs = [_obj(k) for k in range(limits.MAX_OBJECTS + 1)]
    with pytest.raises(SceneError) as ei:
        parse_scene(_scene(objs))
    assert ei.value.field == "objects" and "MAX_OBJECTS" in ei.value.reason


@pytest.mark.parametrize("key", ["id", "category", "part", "part_of"])
def test_string_field_length_limit_is_named(key):
    o = _obj(**{key: "a" * (limits.MAX_STRING_CHARS + 1)})
    with pytest.raises(SceneError) as ei:
        parse_scene(_scene([o]))
    assert ei.value.field == f"objects[0].{key}" and "MAX_STRING_CHARS" in ei.value.reason


def test_a_ten_megabyte_category_is_refused_quickly():
    o = _obj(category="cup " * 2_500_000)
    with pytest.raises(SceneError) as ei:
        parse_scene(_scene([o]))
    assert ei.value.field == "objects[0].category"


def test_attribute_value_length_and_count_limits():
    with pytest.raises(SceneError) as ei:
        parse_scene(_scene([_obj(attributes={"color": "r" * (limits.MAX_STRING_CHARS + 1)})]))
    assert ei.value.field == "objects[0].attributes.color"
    many = {f"k{k}": "v" for k in range(limits.MAX_ATTRIBUTES + 1)}
    with pytest.raises(SceneError) as ei:
        parse_scene(_scene([_obj(attributes=many)]))
    assert ei.value.field == "objects[0].attributes" and "MAX_ATTRIBUTES" in ei.value.reason


# ---------------------------------------------------------------------------- table rows

def test_row_cap_is_its_own_reason_not_infeasible():
    scene = perf_scene(40, seed=0)
    q = PrimitiveQuery("pick", ObjectPhrase("cup"),
                       (AnchorPhrase(ObjectPhrase("bowl"), "between"), AnchorPhrase(ObjectPhrase("plate"), "between")),
                       (), "robot", ("graspable",))
    t = build_table(SceneGraph(scene), q, config=TableConfig(max_rows=50))
    assert not t.valid
    assert t.empty_reason == "table-too-large"
    assert "max_rows" in t.empty_detail or "MAX_TABLE_ROWS" in t.empty_detail
    from refguard.grounding import GroundingConfig
    c = ground_primitive(scene, q, config=GroundingConfig(table=TableConfig(max_rows=50)))
    assert (c.decision, c.reason) == ("abort", "table-too-large")


def test_default_row_cap_is_the_named_limit():
    assert TableConfig().max_rows == limits.MAX_TABLE_ROWS


# ---------------------------------------------------------------------------- plural members

def test_all_of_too_many_objects_is_one_abort_not_a_pick_and_place_per_member():
    from refguard.grounding import ground_program
    objs = [_obj(k, category="apple", position=[0.3 + 0.1 * (k % 10), -0.5 + 0.1 * (k // 10), 0.04],
                 size=[0.07, 0.07, 0.07]) for k in range(limits.MAX_PLURAL_MEMBERS + 8)]
    objs.append({"id": "bowl_1", "category": "bowl", "position": [0.2, 0.6, 0.03], "size": [0.3, 0.3, 0.06]})
    scene = parse_scene(_scene(objs))
    r = ground_program(scene, parse("put all the apples in the bowl"))
    # before the limit: 2 x 40 primitives, each grounded against the whole scene
    assert len(r.primitives) == 1
    c = r.primitives[0]
    assert (c.decision, c.reason) == ("abort", "too-many-referents")
    assert "MAX_PLURAL_MEMBERS" in c.detail and str(limits.MAX_PLURAL_MEMBERS + 8) in c.detail
    assert c.target is None and c.referent is None


def test_all_of_a_few_objects_still_expands():
    from refguard.grounding import ground_program
    objs = [_obj(k, category="apple", position=[0.3 + 0.1 * k, -0.2, 0.04], size=[0.07, 0.07, 0.07])
            for k in range(3)]
    objs.append({"id": "bowl_1", "category": "bowl", "position": [0.4, 0.3, 0.03], "size": [0.3, 0.3, 0.06]})
    r = ground_program(parse_scene(_scene(objs)), parse("put all the apples in the bowl"))
    assert len(r.primitives) == 6 and all(c.decision == "execute" for c in r.primitives)


def test_an_instruction_of_more_steps_than_the_limit_is_refused_naming_it():
    text = ("pick the cup and put it in the bowl, then " * 20).rstrip(", then ")
    assert len(text) <= limits.MAX_INSTRUCTION_CHARS
    p = parse(text)
    assert p.primitives == () and p.error is not None
    assert "MAX_PRIMITIVES" in p.error and "40" in p.error
    ok = parse(("pick the cup and put it in the bowl, then " * 3).rstrip(", then "))
    assert ok.error is None and len(ok.primitives) == 6

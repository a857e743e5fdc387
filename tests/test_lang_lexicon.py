"""The shared lexicon file and its loader."""

from __future__ import annotations

import json
from importlib import resources

import pytest

from refguard.errors import ConfigError
from refguard.language.lexicon import POSSESSORS, expand, lexicon_from_dict, load_lexicon

RAW = json.loads(resources.files("refguard").joinpath("data", "lexicon.json").read_text())

PAPER_AND_KITCHEN = ["banana", "carrot", "pepper", "lemon", "eggplant", "apple", "orange", "potato", "corn", "tomato",
                     "bowl", "plate", "cup", "mug", "container", "can", "box", "spoon", "fork", "knife", "bottle",
                     "sponge", "tray", "basket", "lime", "cucumber", "onion", "garlic", "grape", "strawberry", "peach",
                     "pear", "bread", "egg", "jar", "pot", "pan", "kettle", "glass", "towel", "block", "ball", "toy"]


def test_shape_and_required_keys():
    for key in ("categories", "colors", "sizes", "materials"):
        assert isinstance(RAW[key], dict) and RAW[key]
    for name, entry in RAW["categories"].items():
        assert name == name.lower().strip() and set(entry) >= {"synonyms", "near", "kind"}, name
        assert entry["kind"] in ("produce", "food", "container", "support", "utensil", "tool", "toy", "object")
    for section in ("categories", "colors", "sizes", "materials"):
        for name, entry in RAW[section].items():
            for other, score in entry["near"].items():
                assert 0.0 < score < 1.0, (section, name, other)


def test_paper_and_kitchen_objects_present():
    assert set(PAPER_AND_KITCHEN) <= set(RAW["categories"])
    assert "bell pepper" in RAW["categories"]["pepper"]["synonyms"]
    for colour in ("red", "green", "yellow"):
        assert colour in RAW["colors"]


def test_requested_similarities():
    lex = load_lexicon()
    assert lex.similarity("cup", "mug") == pytest.approx(0.4)
    assert lex.similarity("box", "container") == pytest.approx(0.5)
    assert lex.similarity("pepper", "chili") == pytest.approx(0.3)
    assert lex.similarity("lemon", "lime") == pytest.approx(0.3)
    assert lex.similarity("orange", "tangerine") > 0
    assert lex.similarity("bell pepper", "capsicum") == 1.0
    assert lex.similarity("banana", "bowl") == 0.0


def test_kinds_drive_in_and_on():
    lex = load_lexicon()
    for c in ("bowl", "cup", "mug", "container", "box", "basket", "pot", "bin", "jar"):
        assert lex.is_container(c), c
    for s in ("plate", "tray", "dish", "board", "table"):
        assert lex.is_support(s), s
    assert lex.kind("laptop") is None


def test_colour_normalisation():
    lex = load_lexicon()
    assert lex.color_words["grey"] == "gray" and lex.color_words["crimson"] == "red"
    assert lex.size_words["big"] == "large" and lex.size_words["tiny"] == "small"
    assert lex.material_words["wooden"] == "wood"


def test_bad_lexicon_is_refused_with_the_field():
    bad = json.loads(json.dumps(RAW))
    bad["colors"]["red"]["near"]["pink"] = 1.5
    with pytest.raises(ConfigError, match=r"lexicon.colors.red.near.pink"):
        lexicon_from_dict(bad)
    with pytest.raises(ConfigError, match="lexicon.sizes"):
        lexicon_from_dict({k: v for k, v in RAW.items() if k != "sizes"})


def test_pattern_expansion():
    got = dict(expand("to/on {P} left of"))
    assert got[("to", "the", "left", "of")] is None
    assert got[("on", "my", "left", "of")] == "user"
    assert got[("to", "the", "robot", "'s", "left", "of")] == "robot"
    assert dict(expand("a b? c")) == {("a", "b", "c"): None, ("a", "c"): None}
    assert all(c is not None for _, c in expand("{Q} left"))
    assert len(expand("{P} x")) == len(POSSESSORS)


def test_benchmark_categories_present_with_kinds():
    """Categories people use in benchmark task language, each with honest synonyms only."""
    want = {"alphabet soup": "food", "cream cheese": "food", "tomato sauce": "food", "ketchup": "food",
            "bbq sauce": "food", "salad dressing": "food", "butter": "food", "milk": "food",
            "orange juice": "food", "chocolate pudding": "food", "moka pot": "object", "wine bottle": "object",
            "basket": "container", "caddy": "container", "stove": "support", "cabinet": "container",
            "drawer": "container", "microwave": "container", "mug": "container", "plate": "support",
            "bowl": "container", "book": "object", "block": "toy", "salt shaker": "object", "pepper shaker": "object"}
    for name, kind in want.items():
        assert RAW["categories"][name]["kind"] == kind, name
    lex = load_lexicon()
    assert lex.similarity("bbq sauce", "barbecue sauce") == 1.0
    assert lex.similarity("cream cheese", "cream cheese box") == 1.0
    assert lex.similarity("block", "cube") == 1.0
    # named modifiers are not synonyms of their head: these stay different things
    assert lex.similarity("bbq sauce", "tomato sauce") == 0.0
    assert lex.similarity("salt shaker", "pepper shaker") == 0.0
    assert lex.similarity("pepper shaker", "pepper") == 0.0


def test_category_synonyms_are_unique():
    """A surface form maps to one category (else matching would depend on file order)."""
    seen: dict[str, str] = {}
    for name, entry in RAW["categories"].items():
        for form in [name, *entry["synonyms"]]:
            f = form.lower().replace("-", " ")
            assert seen.setdefault(f, name) == name, (form, seen[f], name)

"""Running procedural episodes alone by id (``refguard bench procedural --ids``): the
episode run alone is the one the full suite generates, and bad ids name the option."""

from __future__ import annotations

import json

import pytest

from refguard.cli import main
from refguard.errors import ConfigError
from refguard.eval.procedural import parse_episode_id, procedural_episode, procedural_episodes, procedural_specs
from refguard.eval.suites import SuiteConfig, suite_specs


def test_ids_parse_as_the_reports_write_them():
    assert parse_episode_id("procedural/hn@20/0045") == (20, 45, True)
    assert parse_episode_id(" solvable@5/3 ") == (5, 3, False)
    assert parse_episode_id("hn@15/199") == (15, 199, True)


@pytest.mark.parametrize("bad", ["hn@20", "hn@7/0001", "hn@20/0200", "solvable@5/0600", "stress/S1/0001",
                                 "hn@20/-1", "", "procedural/hn@20/0045x"])
def test_bad_ids_are_refused_naming_the_option(bad):
    with pytest.raises(ConfigError, match="--ids"):
        parse_episode_id(bad)


def test_the_index_range_follows_the_episodes_per_level():
    assert parse_episode_id("hn@5/0009", per_level=40) == (5, 9, True)  # 30 solvable + 10 hard negatives
    with pytest.raises(ConfigError, match="10 hn episodes"):
        parse_episode_id("hn@5/0010", per_level=40)
    with pytest.raises(ConfigError, match="not a level"):
        parse_episode_id("hn@20/0001", levels=(5, 10))


def test_an_episode_run_alone_is_the_full_suites_episode():
    full = {e.id: e for e in procedural_episodes(per_level=8, levels=(10,))}
    specs = procedural_specs(per_level=8, levels=(10,), ids=["hn@10/0001", "solvable@10/0005", "hn@10/0001"])
    assert specs == [(10, 1, True), (10, 5, False)]  # in the order given, each once
    for c, i, h in specs:
        alone = procedural_episode(c, i, hard_negative=h)
        twin = full[alone.id]
        assert (alone.seed, alone.instruction, alone.objects) == (twin.seed, twin.instruction, twin.objects)


def test_only_the_procedural_suite_takes_ids():
    with pytest.raises(ConfigError, match="--ids"):
        SuiteConfig(suite="stress", episode_ids=("hn@5/0001",))
    with pytest.raises(ConfigError, match="no episode id"):
        suite_specs(SuiteConfig(suite="procedural", episode_ids=()))


def test_bench_procedural_ids_runs_just_those_episodes(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["bench", "procedural", "--fast", "--methods", "refguard", "--ids", "hn@5/0002,solvable@20/0007",
                 "--out", str(out), "--json", "--no-plots", "--no-progress", "--workers", "1"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["meta"]["episodes"] == 2
    ids = [json.loads(line)["episode"] for line in (out / "episodes.jsonl").read_text().splitlines()]
    assert sorted(ids) == ["procedural/hn@5/0002", "procedural/solvable@20/0007"]
    assert main(["bench", "procedural", "--fast", "--ids", "hn@5/9999", "--out", str(out)]) == 2
    assert "--ids" in capsys.readouterr().err

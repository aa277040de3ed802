"""`python -m polyfly.sweep` on a local Ray instance against `polyfly bench --json`."""

import subprocess
import sys

import pytest

import polyfly
from polyfly import sweep
from conftest import WALL_TIME_FIELDS, json_lines, run, without_wall_times

SCENES = ["scenes/gap_9.toml", "scenes/gap_10.toml"]
TRIALS = "2"


@pytest.fixture(scope="module")
def bench(repo, polyfly_bin):
    done = run([polyfly_bin, "bench", *SCENES, "--trials", TRIALS, "--json"], cwd=repo)
    assert done.returncode in (0, 3), done.stderr
    table = run([polyfly_bin, "bench", *SCENES, "--trials", TRIALS], cwd=repo)
    return json_lines(done.stdout), table.stdout


@pytest.fixture(scope="module")
def ray_sweep(repo, tmp_path_factory):
    summary = tmp_path_factory.mktemp("sweep") / "table.txt"
    done = subprocess.run(
        [sys.executable, "-m", "polyfly.sweep", *SCENES, "--trials", TRIALS,
         "--num-cpus", "2", "--summary", str(summary)],
        cwd=repo, capture_output=True, text=True, timeout=900,
    )
    return done, summary


def test_the_sweep_writes_the_benchs_json_lines(bench, ray_sweep):
    lines, _ = bench
    done, _ = ray_sweep
    assert done.returncode in (0, 3), done.stderr
    mine = json_lines(done.stdout)
    assert len(mine) == len(lines) == 4
    for a, b in zip(mine, lines):
        # The same keys in the same order; every value but the wall times equal.
        assert list(a) == list(b)
        assert without_wall_times(a) == without_wall_times(b)
        assert WALL_TIME_FIELDS <= set(a)


def table_without_wall_times(text: str) -> list:
    """The table's lines as words, less the `comp. (s)` column of its rows (the mean
    wall time of the plan calls, which differs from run to run)."""
    lines = [line.split() for line in text.splitlines()]
    # Rows: scene, model, success, success (cont.), T, path, comp., iters, ...
    return [
        words[:6] + words[7:] if len(words) >= 8 and "/" in words[2] else words
        for words in lines
    ]


def test_the_sweep_prints_the_benchs_table(bench, ray_sweep):
    _, table = bench
    done, summary = ray_sweep
    mine = summary.read_text()
    assert table_without_wall_times(mine) == table_without_wall_times(table)
    assert mine.splitlines()[0].split()[:2] == ["scene", "model"]
    assert any(line.startswith("gap_10") for line in mine.splitlines())
    assert "gap_9 polyfly trial 1 (--seed 1) (polyfly): " in done.stderr


def test_a_bad_scene_stops_the_sweep_with_scene_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('format = "polyfly-scene/1"\nname = "bad"\n[limits]\nvelocity = "fast"\n')
    with pytest.raises(polyfly.SceneError, match="bad.toml"):
        sweep.run_count(sweep.make_spec([str(bad)], trials=2))
    assert sweep.main([str(bad), "--trials", "1"]) == 4


def test_contradicting_flags_are_option_errors(repo):
    spec = sweep.make_spec([str(repo / SCENES[0])], models=["single"], table=1)
    with pytest.raises(polyfly.UsageError, match="--table 1"):
        sweep.run_count(spec)
    assert sweep.main([str(repo / SCENES[0]), "--table", "1", "--model", "single"]) == 2
    assert sweep.main([str(repo / SCENES[0]), "--trials", "0"]) == 4
    with pytest.raises(polyfly.OptionError, match="--trials 0"):
        sweep.run_count(sweep.make_spec([str(repo / SCENES[0])], trials=0))

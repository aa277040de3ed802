"""`polyfly.plan`, `check` and `solve_nl` against the CLI on the same inputs."""

import json
import threading
import time
import tomllib

import numpy as np
import pytest

import polyfly
from conftest import WALL_TIME_FIELDS, run, without_wall_times

SCENE = "scenes/gap_9.toml"


def bits(a) -> np.ndarray:
    """The IEEE-754 bit patterns of a float array (NaN-safe, bit-for-bit equality)."""
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


@pytest.fixture(scope="module")
def cli_plan(repo, polyfly_bin, tmp_path_factory):
    """`polyfly plan SCENE --json --out DIR`: the JSON object and trajectory.json."""
    out = tmp_path_factory.mktemp("cli_plan")
    done = run([polyfly_bin, "plan", repo / SCENE, "--json", "--out", out])
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    trajectory = json.loads((out / "trajectory.json").read_text())
    return summary, trajectory


@pytest.fixture(scope="module")
def py_plan(repo):
    return polyfly.plan(repo / SCENE)


def test_plan_matches_the_cli_bit_for_bit(cli_plan, py_plan):
    summary, trajectory = cli_plan
    # Same keys in the same order, same values except the wall times.
    assert list(py_plan.summary) == list(summary)
    assert without_wall_times(py_plan.summary) == without_wall_times(summary)
    assert py_plan.duration_s == summary["duration_s"]
    assert py_plan.iterations == summary["iterations"]
    pairs = {
        "times": "t",
        "dt": "dt",
        "positions": "payload_position",
        "velocities": "payload_velocity",
        "accelerations": "payload_acceleration",
        "jerks": "jerk",
        "cable_direction": "cable_direction",
        "quad_position": "quad_position",
        "quad_attitude_wxyz": "quad_attitude_wxyz",
    }
    for attr, key in pairs.items():
        mine = getattr(py_plan, attr)
        theirs = np.asarray(trajectory[key], dtype=np.float64)
        assert mine.shape == theirs.shape, attr
        assert np.array_equal(bits(mine), bits(theirs)), attr


def test_plan_result_shapes_and_poses(py_plan):
    n = py_plan.dt.shape[0]
    assert py_plan.times.shape == (n + 1,)
    assert py_plan.positions.shape == (n + 1, 3)
    assert py_plan.jerks.shape == (n, 3)
    assert py_plan.quad_attitude_wxyz.shape == (n + 1, 4)
    assert py_plan.times[-1] == pytest.approx(py_plan.duration_s, rel=1e-12)
    centre, attitude = py_plan.quad_pose
    assert centre is py_plan.quad_position and attitude is py_plan.quad_attitude_wxyz
    assert np.allclose(np.linalg.norm(py_plan.cable_pose, axis=1), 1.0)
    assert py_plan.solved and py_plan.status == "solved"
    with pytest.raises(AttributeError):
        py_plan.no_such_field


def test_a_scene_as_text_or_dict_plans_the_same(repo, py_plan):
    text = (repo / SCENE).read_text()
    from_text = polyfly.plan(text)
    from_dict = polyfly.plan(tomllib.loads(text))
    for other in (from_text, from_dict):
        assert without_wall_times(other.summary) == without_wall_times(py_plan.summary)
        assert np.array_equal(bits(other.positions), bits(py_plan.positions))
    assert from_text.scene_file is None


def test_options_are_the_clis(repo, polyfly_bin):
    """A seed and a model give the CLI's plan with the same flags."""
    done = run([polyfly_bin, "plan", repo / SCENE, "--json", "--seed", "3", "--model", "single",
                "--max-iter", "40"])
    assert done.returncode in (0, 3), done.stderr
    mine = polyfly.plan(repo / SCENE, seed=3, model="single", max_iter=40)
    assert without_wall_times(mine.summary) == without_wall_times(json.loads(done.stdout))


def bad_scene(repo) -> str:
    """The scene with a negative velocity limit: invalid at `limits.velocity`."""
    text = (repo / SCENE).read_text()
    assert "\nvelocity = 5.0\n" in text
    return text.replace("\nvelocity = 5.0\n", "\nvelocity = -5.0\n")


def test_a_bad_scene_raises_scene_error_with_the_clis_message(repo, tmp_path, polyfly_bin):
    path = tmp_path / "bad.toml"
    path.write_text(bad_scene(repo))
    done = run([polyfly_bin, "plan", path, "--json"])
    assert done.returncode == 4
    cli_message = done.stderr.strip().removeprefix("error: ")
    with pytest.raises(polyfly.SceneError) as caught:
        polyfly.plan(path)
    assert str(caught.value) == cli_message
    assert "limits.velocity" in str(caught.value)
    with pytest.raises(polyfly.SceneError, match="limits.velocity"):
        polyfly.check(bad_scene(repo))
    with pytest.raises(polyfly.SceneError, match="no_such_file.toml"):
        polyfly.plan(tmp_path / "no_such_file.toml")
    assert issubclass(polyfly.SceneError, polyfly.PolyflyError)


def test_a_dict_scene_may_hold_numpy_values_and_reports_bad_ones(repo):
    scene = tomllib.loads((repo / SCENE).read_text())
    scene["goal"]["position"] = np.asarray(scene["goal"]["position"])
    assert polyfly.check(scene).goal == tuple(scene["goal"]["position"].tolist())
    scene["limits"]["velocity"] = float("nan")
    with pytest.raises(polyfly.SceneError, match="<dict>"):
        polyfly.check(scene)
    scene["limits"]["velocity"] = object()
    with pytest.raises(polyfly.SceneError, match="not a scene value"):
        polyfly.check(scene)


def test_an_option_out_of_range_raises_option_error(repo):
    with pytest.raises(polyfly.OptionError, match="--knots 1: must be at least 2"):
        polyfly.plan(repo / SCENE, knots=1)
    with pytest.raises(polyfly.OptionError, match="unknown robot model"):
        polyfly.plan(repo / SCENE, model="triple")
    with pytest.raises(polyfly.OptionError, match="--time-weight -1"):
        polyfly.plan(repo / SCENE, time_weight=-1.0)
    with pytest.raises(polyfly.OptionError, match="--max-iter -1"):
        polyfly.plan(repo / SCENE, max_iter=-1)
    with pytest.raises(polyfly.OptionError, match="--seed 1.5"):
        polyfly.plan(repo / SCENE, seed=1.5)
    with pytest.raises(TypeError):
        polyfly.plan(42)


def test_check_is_the_clis(repo, polyfly_bin):
    done = run([polyfly_bin, "check", repo / SCENE])
    assert done.returncode == 0
    checked = polyfly.check(str(repo / SCENE))
    assert checked.line == done.stdout.strip()
    assert checked.name == "gap_9" and checked.obstacles >= 1


def test_the_gil_is_released_while_planning(repo):
    """Another Python thread keeps running while Rust plans."""
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        start = time.perf_counter()
        polyfly.plan(repo / SCENE, max_iter=60)
        end = time.perf_counter()
    finally:
        stop.set()
        counter.join()
    during = [t for t in ticks if start < t < end]
    # With the GIL held for the whole plan the counter could not tick at all.
    assert end - start > 0.05
    assert len(during) >= 10, (len(during), end - start)


NL = "tests/data/nl/hs001.nl"


def test_solve_nl_is_polyfly_nlp(repo, polyfly_nlp_bin):
    done = run([polyfly_nlp_bin, repo / NL, "--json", "--no-sol", "max_iter=200"])
    assert done.returncode == 0, done.stderr
    cli = json.loads(done.stdout)
    mine = polyfly.solve_nl(repo / NL, max_iter=200)
    assert {k: v for k, v in mine.summary.items() if k != "solve_time_s"} == {
        k: v for k, v in cli.items() if k != "solve_time_s"
    }
    assert mine.solved and mine.iterations == cli["iterations"]
    # hs001 (Rosenbrock): the minimum is at (1, 1).
    assert np.allclose(mine.x, [1.0, 1.0], atol=1e-6)


def test_solve_nl_writes_the_sol_file_and_reports_bad_input(repo, tmp_path):
    nl = tmp_path / "hs001.nl"
    nl.write_bytes((repo / NL).read_bytes())
    done = polyfly.solve_nl(nl, write_sol=True)
    assert done.sol_file is not None and (tmp_path / "hs001.sol").exists()
    with pytest.raises(polyfly.NlError, match="no_such_option"):
        polyfly.solve_nl(nl, no_such_option=1)
    broken = tmp_path / "broken.nl"
    broken.write_text("this is not an nl file\n")
    with pytest.raises(polyfly.NlError, match="broken.nl"):
        polyfly.solve_nl(broken)


def test_solver_options_match_the_cli_and_bad_ones_raise(repo, polyfly_bin):
    """`solver_options` is `--solver-option NAME=VALUE`: the same plan as the CLI with
    the same options (here an iteration limit and the centrality correctors off), and an
    unknown name or a bad value is an OptionError naming it."""
    options = {"max_iter": 7, "max_centrality_correctors": 0, "mu_allow_fast_monotone_decrease": True}
    done = run([
        polyfly_bin, "plan", repo / SCENE, "--json",
        "--solver-option", "max_iter=7",
        "--solver-option", "max_centrality_correctors=0",
        "--solver-option", "mu_allow_fast_monotone_decrease=yes",
    ])
    assert done.returncode == 3, done.stderr
    cli = json.loads(done.stdout)
    py = polyfly.plan(repo / SCENE, solver_options=options)
    assert py.summary["iterations"] == cli["iterations"] == 7
    assert without_wall_times(py.summary) == without_wall_times(cli)
    with pytest.raises(polyfly.OptionError, match="unknown option `bogus`"):
        polyfly.plan(repo / SCENE, solver_options={"bogus": 1})
    with pytest.raises(polyfly.OptionError, match="tol"):
        polyfly.plan(repo / SCENE, solver_options={"tol": -1.0})
    with pytest.raises(polyfly.OptionError, match="mapping"):
        polyfly.plan(repo / SCENE, solver_options=[("tol", "1e-6")])

"""Shared fixtures: the repository, the CLI binaries and a runner for them.

The CLI is `target/release/polyfly` of the repository (built by `.ci/python`), or the
binary named by the environment variables POLYFLY_BIN and POLYFLY_NLP_BIN."""

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

# No usage statistics from the local Ray instances of the tests.
os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")

#: The `plan --json` keys that are wall times: they differ from run to run of the
#: same plan, so they are left out of every comparison. Everything else (T, the
#: iterations, the objective, the clearances, the counts) must be equal.
WALL_TIME_FIELDS = frozenset(
    {
        "solve_time_s",
        "solver_time_s",
        "total_time_s",
        "guess_time_s",
        "warm_start_time_s",
        "evaluation_s",
        "linear_algebra_s",
    }
)


def _binary(env: str, name: str) -> Path:
    path = Path(os.environ.get(env, REPO / "target" / "release" / name))
    if not path.exists():
        pytest.fail(f"{path} not found: build it (cargo build --release --bins) or set {env}")
    return path


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def polyfly_bin() -> Path:
    return _binary("POLYFLY_BIN", "polyfly")


@pytest.fixture(scope="session")
def polyfly_nlp_bin() -> Path:
    return _binary("POLYFLY_NLP_BIN", "polyfly-nlp")


def run(cmd, **kw) -> subprocess.CompletedProcess:
    """Runs a command with text output, without raising on a non-zero exit."""
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)


def without_wall_times(obj: dict) -> dict:
    """The object less its wall-time fields."""
    return {k: v for k, v in obj.items() if k not in WALL_TIME_FIELDS}


def json_lines(text: str) -> list:
    """The JSON objects of a text of JSON lines."""
    return [json.loads(line) for line in text.splitlines() if line.strip()]

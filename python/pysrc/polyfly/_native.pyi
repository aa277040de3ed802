"""Type stubs of ``polyfly._native``, the Rust extension module (PyO3). The public
API is in ``polyfly`` (``plan``, ``check``, ``solve_nl``) and ``polyfly.sweep``;
these are the calls they make."""

from typing import Any, Dict, List, Optional, Sequence, Tuple

IPOPT_AVAILABLE: bool

class PolyflyError(Exception):
    """Base class of every error of polyfly."""

class SceneError(PolyflyError):
    """An invalid scene: the CLI's message, naming the file, the line and the key."""

class OptionError(PolyflyError):
    """An option out of range, or options that contradict each other."""

class UsageError(OptionError):
    """Options that contradict each other (the CLI's exit code 2)."""

class PlannerError(PolyflyError):
    """The planner or the solver could not run."""

class NlError(PolyflyError):
    """An .nl file that cannot be read, parsed or solved, or an invalid solver option."""

def plan(
    path: Optional[str] = None,
    text: Optional[str] = None,
    json: bool = False,
    label: str = "<string>",
    model: str = "polyfly",
    seed: Optional[int] = None,
    max_iter: int = 1000,
    time_weight: Optional[float] = None,
    knots: Optional[int] = None,
    guess_weight: Optional[float] = None,
    velocity_init: Optional[str] = None,
    cold_duals: bool = False,
    safety: Optional[str] = None,
    solver: str = "polyfly",
    solver_options: List[Tuple[str, str]] = ...,
) -> Dict[str, Any]:
    """Plans a scene; ``{"summary": plan --json line, "trajectory": {name: flat list},
    "scene_file": str | None}``. Releases the GIL while planning."""

def check(
    path: Optional[str] = None,
    text: Optional[str] = None,
    json: bool = False,
    label: str = "<string>",
) -> Dict[str, Any]:
    """Checks a scene as ``polyfly check``; a dict of what it found and ``line``."""

def solve_nl(
    path: str,
    options: Sequence[Tuple[str, str]],
    solver: str = "polyfly",
    write_sol_file: bool = False,
) -> Dict[str, Any]:
    """Solves an .nl file; ``{"summary": --json text, "x", "duals", "sol_file"}``."""

def bench_run_count(
    scenes: Sequence[Tuple[str, Optional[str]]],
    models: Sequence[str],
    table: Optional[int],
    ablations: Sequence[str],
    trials: int,
    max_iter: int,
) -> int:
    """The number of runs of the benchmark (checks the flags and the scenes)."""

def bench_run(
    scenes: Sequence[Tuple[str, Optional[str]]],
    models: Sequence[str],
    table: Optional[int],
    ablations: Sequence[str],
    trials: int,
    max_iter: int,
    index: int,
) -> Tuple[str, str]:
    """Plans run ``index``; (wire record, CLI progress line). Releases the GIL."""

def bench_json_line(record: str) -> Optional[str]:
    """The ``polyfly bench --json`` line of a wire record (None for a planner error)."""

def bench_report(
    scenes: Sequence[Tuple[str, Optional[str]]],
    models: Sequence[str],
    table: Optional[int],
    ablations: Sequence[str],
    trials: int,
    max_iter: int,
    records: Sequence[str],
    markdown: bool = False,
) -> Dict[str, Any]:
    """``{"report": table lines, "failed": stderr lines, "exit_code": int}``."""

"""PolyFly-rs from Python: time-optimal, collision-free trajectories for a quadrotor
carrying a cable-suspended payload, planned by the same Rust code as the ``polyfly``
command line.

* :func:`plan` plans a scene (a path, a TOML string or a dict) and returns a
  :class:`PlanResult`: the fields of ``polyfly plan --json`` as attributes and the
  trajectory as numpy arrays.
* :func:`check` validates a scene as ``polyfly check`` does.
* :func:`solve_nl` runs the interior-point solver alone on an AMPL ``.nl`` file, as
  ``polyfly-nlp`` does.
* ``python -m polyfly.sweep`` runs the runs of ``polyfly bench`` as Ray tasks.

Errors raise :class:`PolyflyError` subclasses whose messages are the CLI's: an
invalid scene raises :class:`SceneError` naming the file, the line and the key.
The GIL is released while Rust plans or solves, so threads can plan in parallel.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import (
    IPOPT_AVAILABLE,
    NlError,
    OptionError,
    PlannerError,
    PolyflyError,
    SceneError,
    UsageError,
)

__all__ = [
    "plan",
    "check",
    "solve_nl",
    "PlanResult",
    "CheckResult",
    "NlResult",
    "PolyflyError",
    "SceneError",
    "OptionError",
    "UsageError",
    "PlannerError",
    "NlError",
    "IPOPT_AVAILABLE",
    "SUMMARY_FIELDS",
]

__version__ = "0.1.0"

#: The keys of ``polyfly plan --json``, in its order (docs/cli.md).
SUMMARY_FIELDS: Tuple[str, ...] = (
    "scene",
    "model",
    "status",
    "duration_s",
    "path_length_m",
    "iterations",
    "solve_time_s",
    "solver_time_s",
    "total_time_s",
    "guess_time_s",
    "warm_start_time_s",
    "safety",
    "safety_rounds",
    "objective",
    "min_clearance_knots_m",
    "min_clearance_continuous_m",
    "certified_clearance_m",
    "collision_free",
    "margin_certified",
    "continuous_bound_violation",
    "factorizations",
    "evaluation_s",
    "linear_algebra_s",
)

Scene = Union[str, "os.PathLike[str]", Mapping[str, Any]]


def _scene_input(scene: Scene) -> Dict[str, Any]:
    """The keyword arguments of the native call for a scene given as a path, a TOML
    string or a dict (a dict is handed over as JSON, whose keys are the TOML's)."""
    if isinstance(scene, Mapping):
        try:
            text = json.dumps(scene, allow_nan=False, default=_plain)
        except (TypeError, ValueError) as e:
            raise SceneError(f"<dict>: {e}") from None
        return {"text": text, "json": True, "label": "<dict>"}
    if isinstance(scene, os.PathLike):
        return {"path": os.fspath(scene)}
    if isinstance(scene, str):
        # A TOML document has a newline or a `=`; a path has neither.
        if "\n" in scene or "=" in scene:
            return {"text": scene, "json": False, "label": "<string>"}
        return {"path": scene}
    raise TypeError(
        f"scene must be a path, a TOML string or a dict, not {type(scene).__name__}"
    )


def _plain(value: Any) -> Any:
    """A numpy array or scalar in a scene dict as the list or number JSON can hold."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"a {type(value).__name__} is not a scene value")


def _rows(flat: Sequence[float], width: int) -> np.ndarray:
    """A flat list of floats as a (rows, width) float64 array."""
    return np.asarray(flat, dtype=np.float64).reshape(-1, width)


@dataclass(frozen=True)
class PlanResult:
    """A plan: every field of ``polyfly plan --json`` as an attribute (``duration_s``,
    ``iterations``, ``status``, ...; ``None`` where the JSON has ``null``), the JSON
    object itself (:attr:`summary`, :attr:`json_line`) and the trajectory at the N + 1
    knots as numpy arrays, the same numbers as ``trajectory.json`` of
    ``polyfly plan --out``.

    The three bodies: the payload (a point: :attr:`positions`), the cable (its unit
    direction quadrotor → payload: :attr:`cable_direction`) and the quadrotor (the
    centre of its box, :attr:`quad_position`, and its attitude,
    :attr:`quad_attitude_wxyz`).
    """

    #: The ``plan --json`` object, parsed.
    summary: Dict[str, Any]
    #: The ``plan --json`` line, exactly as the CLI prints it.
    json_line: str
    #: Knot times, shape (N + 1,), ``times[0] = 0``, s.
    times: np.ndarray
    #: Step lengths, shape (N,), s.
    dt: np.ndarray
    #: Payload positions, shape (N + 1, 3), m.
    positions: np.ndarray
    #: Payload velocities, shape (N + 1, 3), m/s.
    velocities: np.ndarray
    #: Payload accelerations, shape (N + 1, 3), m/s².
    accelerations: np.ndarray
    #: Jerk of each step (piecewise constant), shape (N, 3), m/s³.
    jerks: np.ndarray
    #: Unit cable direction quadrotor → payload, shape (N + 1, 3).
    cable_direction: np.ndarray
    #: Centre of the quadrotor box, shape (N + 1, 3), m.
    quad_position: np.ndarray
    #: Quadrotor attitude as unit quaternions (w, x, y, z), shape (N + 1, 4).
    quad_attitude_wxyz: np.ndarray
    #: The initial guess's payload positions, shape (N + 1, 3), m.
    guess_positions: np.ndarray
    #: The scene file planned (absolute), or None for a scene given as text or dict.
    scene_file: Optional[str] = None

    def __getattr__(self, name: str) -> Any:
        summary = object.__getattribute__(self, "summary")
        if name in summary:
            return summary[name]
        raise AttributeError(f"PlanResult has no attribute {name!r}")

    def __dir__(self) -> List[str]:
        return sorted(set(super().__dir__()) | set(self.summary))

    @property
    def payload_pose(self) -> np.ndarray:
        """The payload's pose: its positions (a point mass has no attitude), (N + 1, 3)."""
        return self.positions

    @property
    def cable_pose(self) -> np.ndarray:
        """The cable's pose: its unit direction quadrotor → payload, (N + 1, 3)."""
        return self.cable_direction

    @property
    def quad_pose(self) -> Tuple[np.ndarray, np.ndarray]:
        """The quadrotor's pose: (centre (N + 1, 3), attitude wxyz (N + 1, 4))."""
        return self.quad_position, self.quad_attitude_wxyz

    @property
    def solved(self) -> bool:
        """Status ``solved`` or ``acceptable`` (the CLI's exit code 0)."""
        return self.summary.get("status") in ("solved", "acceptable")


def _option_pairs(options: Optional[Mapping[str, object]]) -> List[Tuple[str, str]]:
    """``(name, value)`` strings of a solver-option mapping, in its order."""
    if options is None:
        return []
    if not isinstance(options, Mapping):
        raise OptionError(f"solver_options {options!r}: must be a mapping of option names to values")
    pairs = []
    for name, value in options.items():
        if not isinstance(name, str):
            raise OptionError(f"solver_options: option name {name!r} is not a string")
        if isinstance(value, bool):
            text = "yes" if value else "no"
        else:
            text = str(value)
        pairs.append((name, text))
    return pairs


def plan(
    scene: Scene,
    *,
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
    solver_options: Optional[Mapping[str, object]] = None,
) -> PlanResult:
    """Plans a scene, as ``polyfly plan SCENE --json`` with the same options does.

    :param scene: a scene file (``.toml``, or ``.json`` with the same keys), a TOML
        document as a string, or a dict with the keys of docs/scene-format.md.
    :param model: ``polyfly``, ``single`` or ``agnostic`` (``--model``).
    :param seed: perturb the initial guess reproducibly (``--seed``).
    :param max_iter: the solver's iteration limit (``--max-iter``).
    :param time_weight: override ``planner.time_weight`` (``--time-weight``).
    :param knots: override ``planner.knots`` (``--knots``).
    :param guess_weight: override ``planner.guess_weight`` (``--guess-weight``).
    :param velocity_init: ``code``, ``paper`` or ``zero`` (``--velocity-init``).
    :param cold_duals: start the OBCA multipliers at 0 (``--cold-duals``).
    :param safety: ``continuous`` or ``knots`` (``--safety``).
    :param solver: ``polyfly`` (or ``ipopt`` in a build with Ipopt).
    :param solver_options: options of the polyfly solver set over the planner's
        (``--solver-option NAME=VALUE``), with the names of ``polyfly-nlp``, e.g.
        ``{"mu_strategy": "adaptive", "max_centrality_correctors": 3}``; a ``bool`` is
        ``yes``/``no``, other values their ``str``.
    :returns: the plan; a plan the solver did not finish is returned too (check
        :attr:`PlanResult.status` or :attr:`PlanResult.solved`), as the CLI still
        prints it with exit code 3.
    :raises SceneError: an invalid scene (the message names the file and the key).
    :raises OptionError: an option out of range (the message names the flag).
    :raises PlannerError: the planner could not run.
    """
    for flag, value in (("max-iter", max_iter), ("knots", knots), ("seed", seed)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 0):
            raise OptionError(f"--{flag} {value!r}: must be a non-negative integer")
    out = _native.plan(
        **_scene_input(scene),
        model=model,
        seed=seed,
        max_iter=max_iter,
        time_weight=time_weight,
        knots=knots,
        guess_weight=guess_weight,
        velocity_init=velocity_init,
        cold_duals=cold_duals,
        safety=safety,
        solver=solver,
        solver_options=_option_pairs(solver_options),
    )
    line = out["summary"]
    arrays = out["trajectory"]
    return PlanResult(
        summary=json.loads(line),
        json_line=line,
        times=np.asarray(arrays["t"], dtype=np.float64),
        dt=np.asarray(arrays["dt"], dtype=np.float64),
        positions=_rows(arrays["payload_position"], 3),
        velocities=_rows(arrays["payload_velocity"], 3),
        accelerations=_rows(arrays["payload_acceleration"], 3),
        jerks=_rows(arrays["jerk"], 3),
        cable_direction=_rows(arrays["cable_direction"], 3),
        quad_position=_rows(arrays["quad_position"], 3),
        quad_attitude_wxyz=_rows(arrays["quad_attitude_wxyz"], 4),
        guess_positions=_rows(arrays["guess_position"], 3),
        scene_file=out["scene_file"],
    )


@dataclass(frozen=True)
class CheckResult:
    """A valid scene, as ``polyfly check`` reports it."""

    #: The scene's name.
    name: str
    #: Number of obstacles.
    obstacles: int
    #: planner.knots (N).
    knots: int
    #: Points of the initial guess's path.
    guess_points: int
    #: Start position of the payload, m.
    start: Tuple[float, float, float]
    #: Goal position of the payload, m.
    goal: Tuple[float, float, float]
    #: The CLI's ``ok`` line.
    line: str


def check(scene: Scene) -> CheckResult:
    """Validates a scene as ``polyfly check SCENE`` does: loads it and builds its
    initial guess (an A* without a path is a scene error too).

    :raises SceneError: the scene is invalid (the CLI's message).
    """
    out = _native.check(**_scene_input(scene))
    return CheckResult(
        name=out["name"],
        obstacles=out["obstacles"],
        knots=out["knots"],
        guess_points=out["guess_points"],
        start=tuple(out["start"]),
        goal=tuple(out["goal"]),
        line=out["line"],
    )


@dataclass(frozen=True)
class NlResult:
    """A solve of an ``.nl`` file: the fields of ``polyfly-nlp --json`` as attributes
    (``status``, ``objective``, ``iterations``, ``solve_time_s``,
    ``constraint_violation``, ``dual_infeasibility``, ``solve_result_num``,
    ``problem``, ``solver``), the primal solution and the multipliers."""

    #: The ``--json`` object, parsed.
    summary: Dict[str, Any]
    #: The primal solution, in the file's variable order.
    x: np.ndarray
    #: The constraint multipliers (AMPL's sign convention).
    duals: np.ndarray
    #: The ``.sol`` file written (``write_sol=True``), else None.
    sol_file: Optional[str] = None

    def __getattr__(self, name: str) -> Any:
        summary = object.__getattribute__(self, "summary")
        if name in summary:
            return summary[name]
        raise AttributeError(f"NlResult has no attribute {name!r}")

    @property
    def solved(self) -> bool:
        """Status ``solved`` or ``acceptable`` (polyfly-nlp's exit code 0)."""
        return self.summary.get("status") in ("solved", "acceptable")


def solve_nl(
    path: Union[str, "os.PathLike[str]"],
    *,
    solver: str = "polyfly",
    write_sol: bool = False,
    **options: Any,
) -> NlResult:
    """Solves an AMPL ``.nl`` file with the interior-point solver alone, as
    ``polyfly-nlp FILE.nl --json KEY=VALUE...`` does.

    :param path: the ``.nl`` file.
    :param solver: ``polyfly`` (or ``ipopt`` in a build with Ipopt).
    :param write_sol: also write ``FILE.sol`` next to it, as polyfly-nlp does.
    :param options: solver options with Ipopt's names (``tol=1e-8``,
        ``max_iter=50``, ``mu_strategy="adaptive"``, ``objno=1``, ...).
    :raises NlError: the file cannot be read or parsed, or an option is invalid
        (polyfly-nlp's message).
    """
    pairs = [(str(k), _option_text(v)) for k, v in options.items()]
    out = _native.solve_nl(os.fspath(path), pairs, solver=solver, write_sol_file=write_sol)
    return NlResult(
        summary=json.loads(out["summary"]),
        x=np.asarray(out["x"], dtype=np.float64),
        duals=np.asarray(out["duals"], dtype=np.float64),
        sol_file=out["sol_file"],
    )


def _option_text(value: Any) -> str:
    """An option value as polyfly-nlp reads it from the command line (floats in
    full precision, booleans as yes/no)."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return repr(value)
    return str(value)

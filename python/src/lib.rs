//! `polyfly._native`: the Rust side of the Python package `polyfly`.
//!
//! Thin bindings over the library functions the command line uses
//! ([`polyfly::plan_run`], [`polyfly::benchmark`], [`polyfly::nl_run`]), so that a plan
//! from Python, a run of the Ray sweep and the CLI give the same numbers and the
//! same error messages. The GIL is released during every solve, and a panic in Rust
//! becomes a `polyfly.PolyflyError` instead of crashing the interpreter. The Python
//! modules (`pysrc/polyfly`) wrap these calls in the public API.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use polyfly::backend::{plan_with, SolverBackend, IPOPT_UNAVAILABLE};
use polyfly::benchmark::{
    exit_code, json_line, progress_text, report_lines, run_list_lines, run_slot, BenchRequest,
    BenchSceneFile, BenchSetupError, CUTTING, FAILED,
};
use polyfly::nl_run::{run_file, summary_json, write_sol, Fail, Which};
use polyfly::plan_run::{check_line, check_scene, knots_too_large, PlanFailure, PlanFlags};
use polyfly::planner::bench::{Ablation, BenchConfig, BenchError, RunRecord};
use polyfly::planner::nlp::RobotModel;
use polyfly::planner::output::{PlanSummary, TrajectoryFile};
use polyfly::planner::plan::PlanOptions;
use polyfly::planner::scene::{load_scene, parse_scene, Safety, Scene, SceneSource, VelocityInit};

create_exception!(
    _native,
    PolyflyError,
    PyException,
    "Base class of every error of polyfly."
);
create_exception!(
    _native,
    SceneError,
    PolyflyError,
    "An invalid scene: the message is the CLI's and names the file, the line and the key."
);
create_exception!(
    _native,
    OptionError,
    PolyflyError,
    "An option out of range or options that contradict each other (the CLI's exit codes 2 and 4)."
);
create_exception!(
    _native,
    UsageError,
    OptionError,
    "Options that contradict each other (the CLI's exit code 2)."
);
create_exception!(
    _native,
    PlannerError,
    PolyflyError,
    "The planner or the solver could not run (the CLI's exit code 1)."
);
create_exception!(
    _native,
    NlError,
    PolyflyError,
    "An .nl file that cannot be read, parsed or solved, or an invalid solver option (polyfly-nlp's message)."
);

/// Runs `work` without the GIL; a panic becomes a `PolyflyError` naming it.
fn without_gil<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce() -> T + Send,
{
    py.allow_threads(|| catch_unwind(AssertUnwindSafe(work)))
        .map_err(|panic| {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "unknown panic".to_string());
            PolyflyError::new_err(format!("internal error (a bug in polyfly): {what}"))
        })
}

/// The scene of a `plan` or `check` call: the file at `path`, or `text` (TOML or
/// JSON, named `label` in errors and as the default scene name). Returns the scene
/// and the file name its messages use.
fn load_input(
    path: Option<&str>,
    text: Option<&str>,
    json: bool,
    label: &str,
) -> PyResult<(Scene, PathBuf)> {
    let (scene, file) = match (path, text) {
        (Some(path), None) => (load_scene(path), PathBuf::from(path)),
        (None, Some(text)) => {
            let source = if json {
                SceneSource::Json
            } else {
                SceneSource::Toml
            };
            let file = PathBuf::from(label);
            (parse_scene(text, &file, source), file)
        }
        _ => {
            return Err(OptionError::new_err(
                "give the scene as exactly one of a path or a text",
            ))
        }
    };
    scene
        .map(|s| (s, file))
        .map_err(|e| SceneError::new_err(e.to_string()))
}

/// The robot model of a `model=` value.
fn model_named(name: &str) -> PyResult<RobotModel> {
    name.parse::<RobotModel>()
        .map_err(|e| OptionError::new_err(e.to_string()))
}

/// The solver back end of a `solver=` value (Ipopt only in a build with it).
fn backend_named(name: &str) -> PyResult<SolverBackend> {
    match name {
        "polyfly" => Ok(SolverBackend::Polyfly),
        "ipopt" if SolverBackend::IPOPT_AVAILABLE => Ok(SolverBackend::Ipopt),
        "ipopt" => Err(OptionError::new_err(IPOPT_UNAVAILABLE)),
        other => Err(OptionError::new_err(format!(
            "unknown solver `{other}` (expected polyfly or ipopt)"
        ))),
    }
}

/// The velocity initialisation of a `velocity_init=` value.
fn velocity_init_named(name: Option<&str>) -> PyResult<Option<VelocityInit>> {
    name.map(|n| match n {
        "code" => Ok(VelocityInit::Code),
        "paper" => Ok(VelocityInit::Paper),
        "zero" => Ok(VelocityInit::Zero),
        other => Err(OptionError::new_err(format!(
            "unknown velocity_init `{other}` (expected code, paper or zero)"
        ))),
    })
    .transpose()
}

/// The safety of a `safety=` value.
fn safety_named(name: Option<&str>) -> PyResult<Option<Safety>> {
    name.map(|n| {
        Safety::parse(n).ok_or_else(|| {
            OptionError::new_err(format!(
                "unknown safety `{n}` (expected continuous or knots)"
            ))
        })
    })
    .transpose()
}

/// Rows of 3 or 4 floats as one flat list (numpy reshapes it).
fn flat<const K: usize>(rows: &[[f64; K]]) -> Vec<f64> {
    rows.iter().flatten().copied().collect()
}

/// Plans a scene as `polyfly plan SCENE --json` does and returns a dict: `summary`
/// (the exact `plan --json` line), `trajectory` (the arrays of trajectory.json, flat,
/// with `knots`) and `scene_file`.
#[pyfunction]
#[pyo3(signature = (path=None, text=None, json=false, label="<string>", model="polyfly", seed=None,
    max_iter=1000, time_weight=None, knots=None, guess_weight=None, velocity_init=None,
    cold_duals=false, safety=None, solver="polyfly", solver_options=Vec::new()))]
#[allow(clippy::too_many_arguments)]
fn plan<'py>(
    py: Python<'py>,
    path: Option<&str>,
    text: Option<&str>,
    json: bool,
    label: &str,
    model: &str,
    seed: Option<u64>,
    max_iter: usize,
    time_weight: Option<f64>,
    knots: Option<usize>,
    guess_weight: Option<f64>,
    velocity_init: Option<&str>,
    cold_duals: bool,
    safety: Option<&str>,
    solver: &str,
    solver_options: Vec<(String, String)>,
) -> PyResult<Bound<'py, PyDict>> {
    let backend = backend_named(solver)?;
    if !solver_options.is_empty() && backend != SolverBackend::Polyfly {
        return Err(OptionError::new_err(
            "solver_options sets options of the polyfly solver; it cannot be used with solver=\"ipopt\"",
        ));
    }
    let flags = PlanFlags {
        time_weight,
        guess_weight,
        knots,
        max_iter,
        starts: 1,
        solver: backend,
    };
    if let Some(message) = flags.invalid() {
        return Err(OptionError::new_err(message));
    }
    let opts = PlanOptions {
        model: model_named(model)?,
        seed,
        max_iter,
        time_weight,
        knots,
        guess_weight,
        velocity_init: velocity_init_named(velocity_init)?,
        cold_duals,
        safety: safety_named(safety)?,
        solver_options,
        ..PlanOptions::default()
    };
    if let Err(e) = opts.solver_settings() {
        return Err(OptionError::new_err(e.to_string()));
    }
    let (scene, file) = load_input(path, text, json, label)?;
    if let Some(message) = knots_too_large(knots, &scene) {
        return Err(OptionError::new_err(message));
    }
    let planned = without_gil(py, || plan_with(&scene, &opts, backend))?;
    let plan = planned.map_err(|e| match PlanFailure::of(&e, &file) {
        PlanFailure::InvalidOption(m) => OptionError::new_err(m),
        PlanFailure::Scene(m) => SceneError::new_err(m),
        PlanFailure::Other(m) => PlannerError::new_err(m),
    })?;
    let scene_file = path.map(Path::new);
    let trajectory = TrajectoryFile::of(&plan, scene_file);
    let out = PyDict::new(py);
    out.set_item("summary", PlanSummary::of(&plan).to_json_line())?;
    let arrays = PyDict::new(py);
    arrays.set_item("knots", trajectory.t.len())?;
    arrays.set_item("dt", trajectory.dt)?;
    arrays.set_item("t", trajectory.t)?;
    arrays.set_item("payload_position", flat(&trajectory.payload_position))?;
    arrays.set_item("payload_velocity", flat(&trajectory.payload_velocity))?;
    arrays.set_item(
        "payload_acceleration",
        flat(&trajectory.payload_acceleration),
    )?;
    arrays.set_item("jerk", flat(&trajectory.jerk))?;
    arrays.set_item("cable_direction", flat(&trajectory.cable_direction))?;
    arrays.set_item("quad_position", flat(&trajectory.quad_position))?;
    arrays.set_item("quad_attitude_wxyz", flat(&trajectory.quad_attitude_wxyz))?;
    arrays.set_item("guess_position", flat(&trajectory.guess_position))?;
    out.set_item("trajectory", arrays)?;
    out.set_item("scene_file", trajectory.scene_file)?;
    Ok(out)
}

/// Checks a scene as `polyfly check` does (loads it, builds its initial guess) and
/// returns a dict of what it found, with `line`, the CLI's `ok` line.
#[pyfunction]
#[pyo3(signature = (path=None, text=None, json=false, label="<string>"))]
fn check<'py>(
    py: Python<'py>,
    path: Option<&str>,
    text: Option<&str>,
    json: bool,
    label: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let (scene, file) = load_input(path, text, json, label)?;
    let points = without_gil(py, || check_scene(&scene, &file))?.map_err(SceneError::new_err)?;
    let out = PyDict::new(py);
    out.set_item("name", &scene.name)?;
    out.set_item("obstacles", scene.obstacles.len())?;
    out.set_item("knots", scene.planner.knots)?;
    out.set_item("guess_points", points)?;
    out.set_item("start", scene.start.to_vec())?;
    out.set_item("goal", scene.goal.position.to_vec())?;
    out.set_item("line", check_line(&file, &scene, points))?;
    Ok(out)
}

/// Solves an `.nl` file as `polyfly-nlp FILE.nl --json` does (without reading the
/// options of the environment): returns a dict with `summary` (the `--json` object
/// as text), `x`, `duals` and `sol_file` (the `.sol` written, or None).
#[pyfunction]
#[pyo3(signature = (path, options, solver="polyfly", write_sol_file=false))]
fn solve_nl<'py>(
    py: Python<'py>,
    path: &str,
    options: Vec<(String, String)>,
    solver: &str,
    write_sol_file: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let which = match solver {
        "polyfly" => Which::Polyfly,
        "ipopt" => Which::Ipopt,
        other => {
            return Err(OptionError::new_err(format!(
                "unknown solver `{other}` (expected polyfly or ipopt)"
            )))
        }
    };
    let file = PathBuf::from(path);
    let solved = without_gil(py, || {
        run_file(&file, which, &options, true).and_then(|(model, summary)| {
            let sol = if write_sol_file {
                Some(write_sol(&file, &model, &summary)?)
            } else {
                None
            };
            Ok::<_, Fail>((summary, sol))
        })
    })?;
    let (summary, sol) = solved.map_err(|f| NlError::new_err(f.message))?;
    let out = PyDict::new(py);
    out.set_item("summary", summary_json(&summary).to_string())?;
    out.set_item("x", summary.x)?;
    out.set_item("duals", summary.duals)?;
    out.set_item("sol_file", sol.map(|p| p.to_string_lossy().into_owned()))?;
    Ok(out)
}

/// The benchmark of a sweep: `scenes` as (path, text) pairs and the flags of
/// `polyfly bench` that decide the runs.
fn bench_config(
    scenes: Vec<(String, Option<String>)>,
    models: Vec<String>,
    table: Option<u8>,
    ablations: Vec<String>,
    trials: usize,
    max_iter: usize,
) -> PyResult<BenchConfig> {
    let mut request = BenchRequest::new(
        scenes
            .into_iter()
            .map(|(path, text)| BenchSceneFile {
                path: path.into(),
                text,
            })
            .collect(),
    );
    request.models = models
        .iter()
        .map(|m| model_named(m))
        .collect::<PyResult<_>>()?;
    request.table = table;
    request.ablations = ablations
        .iter()
        .map(|a| {
            Ablation::parse(a).map_err(|e| OptionError::new_err(format!("--ablation {a}: {e}")))
        })
        .collect::<PyResult<_>>()?;
    request.trials = trials;
    request.max_iter = max_iter;
    request.config().map_err(|e| match e {
        BenchSetupError::Scene(m) => SceneError::new_err(m),
        BenchSetupError::Usage(m) => UsageError::new_err(m),
        BenchSetupError::Invalid(m) => OptionError::new_err(m),
    })
}

/// A benchmark error that stops the sweep, as the exception of its class.
fn bench_error(e: BenchError) -> PyErr {
    match e {
        BenchError::Guess { .. } => SceneError::new_err(e.to_string()),
        BenchError::InvalidOption(_) | BenchError::Empty(_) => OptionError::new_err(e.to_string()),
    }
}

/// The number of runs of a benchmark (checks the flags and the scenes).
#[pyfunction]
#[pyo3(signature = (scenes, models, table, ablations, trials, max_iter))]
fn bench_run_count(
    scenes: Vec<(String, Option<String>)>,
    models: Vec<String>,
    table: Option<u8>,
    ablations: Vec<String>,
    trials: usize,
    max_iter: usize,
) -> PyResult<usize> {
    let config = bench_config(scenes, models, table, ablations, trials, max_iter)?;
    config.check_not_empty().map_err(bench_error)?;
    Ok(config.total_runs())
}

/// Plans run `index` (in `polyfly bench`'s order) of a benchmark and returns
/// `(record, progress)`: the run record in its wire form (for `bench_report`) and the
/// CLI's progress line of the run.
#[pyfunction]
#[pyo3(signature = (scenes, models, table, ablations, trials, max_iter, index))]
#[allow(clippy::too_many_arguments)]
fn bench_run(
    py: Python<'_>,
    scenes: Vec<(String, Option<String>)>,
    models: Vec<String>,
    table: Option<u8>,
    ablations: Vec<String>,
    trials: usize,
    max_iter: usize,
    index: usize,
) -> PyResult<(String, String)> {
    let config = bench_config(scenes, models, table, ablations, trials, max_iter)?;
    let slot = config.runs().get(index).copied().ok_or_else(|| {
        OptionError::new_err(format!(
            "run {index} of a benchmark of {} runs",
            config.total_runs()
        ))
    })?;
    let record = without_gil(py, || run_slot(&config, &slot, SolverBackend::Polyfly))?
        .map_err(bench_error)?;
    Ok((
        record.to_wire(),
        progress_text(&record, SolverBackend::Polyfly),
    ))
}

/// The `polyfly bench --json` line of a run record (None for a run whose planner
/// failed, as the CLI prints none).
#[pyfunction]
fn bench_json_line(record: &str) -> PyResult<Option<String>> {
    let record = RunRecord::from_wire(record).map_err(|e| PolyflyError::new_err(e.to_string()))?;
    Ok(json_line(&record))
}

/// The outputs of a finished benchmark from its records: a dict with `report` (the
/// lines `polyfly bench` prints without `--json`: the table and its summaries),
/// `failed` (the lines it prints on stderr about failed and cutting runs) and
/// `exit_code` (the CLI's).
#[pyfunction]
#[pyo3(signature = (scenes, models, table, ablations, trials, max_iter, records, markdown=false))]
#[allow(clippy::too_many_arguments)]
fn bench_report<'py>(
    py: Python<'py>,
    scenes: Vec<(String, Option<String>)>,
    models: Vec<String>,
    table: Option<u8>,
    ablations: Vec<String>,
    trials: usize,
    max_iter: usize,
    records: Vec<String>,
    markdown: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let config = bench_config(scenes, models, table, ablations, trials, max_iter)?;
    let records = records
        .iter()
        .map(|r| RunRecord::from_wire(r).map_err(|e| PolyflyError::new_err(e.to_string())))
        .collect::<PyResult<Vec<_>>>()?;
    let table = config.table(records);
    let out = PyDict::new(py);
    out.set_item("report", report_lines(&table, markdown))?;
    let mut failed = run_list_lines(FAILED, &table.failed_runs(), false);
    failed.extend(run_list_lines(CUTTING, &table.colliding_successes(), false));
    out.set_item("failed", failed)?;
    out.set_item("exit_code", exit_code(&table))?;
    Ok(out)
}

/// The extension module: the functions above and the exception classes.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("PolyflyError", py.get_type::<PolyflyError>())?;
    m.add("SceneError", py.get_type::<SceneError>())?;
    m.add("OptionError", py.get_type::<OptionError>())?;
    m.add("UsageError", py.get_type::<UsageError>())?;
    m.add("PlannerError", py.get_type::<PlannerError>())?;
    m.add("NlError", py.get_type::<NlError>())?;
    m.add("IPOPT_AVAILABLE", SolverBackend::IPOPT_AVAILABLE)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(solve_nl, m)?)?;
    m.add_function(wrap_pyfunction!(bench_run_count, m)?)?;
    m.add_function(wrap_pyfunction!(bench_run, m)?)?;
    m.add_function(wrap_pyfunction!(bench_json_line, m)?)?;
    m.add_function(wrap_pyfunction!(bench_report, m)?)?;
    Ok(())
}

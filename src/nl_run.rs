//! The solver alone on an AMPL `.nl` file, as `polyfly-nlp` runs it: the options
//! (Ipopt's names), the problem, the solve with the workspace's solver (or Ipopt,
//! cargo feature `ipopt`), the `--json` summary and the `.sol` file. `polyfly-nlp`
//! and the Python package's `solve_nl` both call these.

use crate::solver::ampl::sol::{Outcome, SolFile};
use crate::solver::ampl::{read_nl_file, AmplProblem, NlModel};
use crate::solver::{OutputSink, Settings, SolveStatus, Solver};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Which solver runs the problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// The workspace's interior-point solver.
    Polyfly,
    /// Ipopt (MUMPS), in a build with the cargo feature `ipopt`.
    Ipopt,
}

impl Which {
    /// The `--solver` spelling.
    pub fn name(self) -> &'static str {
        match self {
            Which::Polyfly => "polyfly",
            Which::Ipopt => "ipopt",
        }
    }
}

/// The usage text of `polyfly-nlp`, appended to its usage errors.
pub const USAGE: &str = "usage:
  polyfly-nlp STUB[.nl] [-AMPL] [--json] [--solver polyfly|ipopt] [--no-sol] [KEY=VALUE ...]
  polyfly-nlp compare DIR [KEY=VALUE ...]
  polyfly-nlp convert IN.nl OUT.nl (--text | --binary)
options: Ipopt's names (tol, max_iter, print_level, mu_strategy, acceptable_tol, max_wall_time, ...)
  and linear_solver=cached-ldl|faer-auto|faer-simplicial|faer-supernodal|dense;
also read from the environment variable polyfly_nlp_options; objno=K picks objective K (1-based).";

/// Why a solve could not run, with the exit code of `polyfly-nlp`: 2 usage or
/// invalid option, 4 unreadable, malformed or unsupported `.nl` file, 3 Ipopt could
/// not solve, 1 other errors. The message is the one `polyfly-nlp` prints.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct Fail {
    /// The exit code.
    pub code: u8,
    /// The message.
    pub message: String,
}

/// A usage error (exit code 2): the message, then [`USAGE`].
pub fn usage(message: impl Into<String>) -> Fail {
    Fail {
        code: 2,
        message: format!("{}\n{USAGE}", message.into()),
    }
}

/// What a solve produced, whichever solver ran it.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// The problem's name (the file stem, else the name in the header).
    pub problem: String,
    /// The solver that ran.
    pub solver: Which,
    /// AMPL's outcome (the `solve_result_num`).
    pub outcome: Outcome,
    /// The status as `--json` spells it (`solved`, `max_iterations`, ...).
    pub status: &'static str,
    /// The model's objective at the solution.
    pub objective: f64,
    /// Interior-point iterations.
    pub iterations: usize,
    /// Wall time of the solve, s.
    pub solve_time_s: f64,
    /// Final constraint violation.
    pub constraint_violation: f64,
    /// Final dual infeasibility.
    pub dual_infeasibility: f64,
    /// The primal solution, in the `.nl` file's variable order.
    pub x: Vec<f64>,
    /// The constraint multipliers, AMPL's sign convention.
    pub duals: Vec<f64>,
}

/// Splits option words into `(key, value)` pairs: `key=value`, or `key value`.
pub fn option_pairs(words: &[String]) -> Result<Vec<(String, String)>, Fail> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < words.len() {
        let w = &words[i];
        if let Some((k, v)) = w.split_once('=') {
            if k.is_empty() {
                return Err(usage(format!("option {w:?} has no name")));
            }
            out.push((k.to_string(), v.to_string()));
            i += 1;
        } else if i + 1 < words.len() {
            out.push((w.clone(), words[i + 1].clone()));
            i += 2;
        } else {
            return Err(usage(format!("option {w:?} has no value")));
        }
    }
    Ok(out)
}

/// Options from the environment followed by those of the command line.
pub fn collect_options(cli: &[String]) -> Result<Vec<(String, String)>, Fail> {
    let mut words = Vec::new();
    for var in ["polyfly_nlp_options", "polyfly-nlp_options"] {
        if let Ok(v) = std::env::var(var) {
            words.extend(v.split_whitespace().map(str::to_string));
        }
    }
    let mut opts = option_pairs(&words)?;
    opts.extend(option_pairs(cli)?);
    Ok(opts)
}

/// The `--json` status and AMPL outcome of a solver status.
pub fn status_name(s: SolveStatus) -> (&'static str, Outcome) {
    match s {
        SolveStatus::Solved => ("solved", Outcome::Solved),
        SolveStatus::SolvedToAcceptableLevel => ("acceptable", Outcome::Acceptable),
        SolveStatus::MaxIterations => ("max_iterations", Outcome::MaxIterations),
        SolveStatus::MaxWallTime => ("time_limit", Outcome::TimeLimit),
        SolveStatus::UserRequestedStop => ("user_stop", Outcome::UserStop),
        SolveStatus::LocalInfeasibility => ("infeasible", Outcome::Infeasible),
        SolveStatus::DivergingIterates => ("diverging", Outcome::Diverging),
        SolveStatus::SearchDirectionTooSmall => ("search_direction_too_small", Outcome::TinyStep),
        SolveStatus::RestorationFailed => ("restoration_failed", Outcome::RestorationFailed),
        SolveStatus::ErrorInStepComputation => ("numerical_error", Outcome::StepComputationError),
        SolveStatus::EvaluationError => ("evaluation_error", Outcome::InvalidNumber),
        _ => ("numerical_error", Outcome::InternalError),
    }
}

/// Reads an `.nl` file (exit code 4 when it cannot be read or parsed).
pub fn load(path: &Path) -> Result<NlModel, Fail> {
    read_nl_file(path).map_err(|e| Fail {
        code: 4,
        message: format!("polyfly-nlp: {}: {e}", path.display()),
    })
}

/// Builds the problem, taking `objno` out of the options.
pub fn build_problem(
    model: &NlModel,
    path: &Path,
    opts: &mut Vec<(String, String)>,
) -> Result<AmplProblem, Fail> {
    let mut objective = if model.objectives.is_empty() {
        None
    } else {
        Some(0)
    };
    if let Some(k) = opts.iter().position(|(k, _)| k == "objno") {
        let (_, v) = opts.remove(k);
        let n: usize = v
            .parse()
            .map_err(|_| usage(format!("objno={v}: expected an integer")))?;
        if n > model.objectives.len() {
            return Err(usage(format!(
                "objno={n}, but the model has {} objectives",
                model.objectives.len()
            )));
        }
        objective = n.checked_sub(1);
    }
    AmplProblem::with_objective(model, objective).map_err(|e| Fail {
        code: 4,
        message: format!("polyfly-nlp: {}: {e}", path.display()),
    })
}

/// The solver settings from `KEY=VALUE` pairs. Nothing is ignored: an unknown
/// option, a value that does not parse, a value out of range or inconsistent
/// options (`mu_min > mu_max`, ...) is a usage error naming the option.
pub fn settings_from_options(opts: &[(String, String)]) -> Result<Settings, Fail> {
    let mut settings = Settings::default();
    for (k, v) in opts {
        settings
            .set_option(k, v)
            .map_err(|e| usage(format!("option {k}={v}: {e}")))?;
    }
    settings
        .validate()
        .map_err(|e| usage(format!("invalid options: {e}")))?;
    Ok(settings)
}

/// Solves a problem with the workspace's solver (`quiet`: no log).
pub fn solve_polyfly(
    problem: AmplProblem,
    opts: &[(String, String)],
    quiet: bool,
) -> Result<RunSummary, Fail> {
    let mut settings = settings_from_options(opts)?;
    if quiet {
        settings.print_level = 0;
    }
    let start = Instant::now();
    // The start point, for the .sol file of a problem the solver refuses.
    let mut x0 = vec![0.0; crate::solver::NlpProblem::dims(&problem).n];
    crate::solver::NlpProblem::initial_point(&problem, &mut x0);
    let mut solver = match Solver::new(problem, settings) {
        Ok(s) => s,
        Err(e) => {
            // Inconsistent data (crossed bounds, ...): a status, not a crash; AMPL still gets a .sol.
            eprintln!("polyfly-nlp: {e}");
            return Ok(RunSummary {
                problem: String::new(),
                solver: Which::Polyfly,
                outcome: Outcome::InvalidProblem,
                status: "invalid_problem",
                objective: f64::NAN,
                iterations: 0,
                solve_time_s: start.elapsed().as_secs_f64(),
                constraint_violation: f64::NAN,
                dual_infeasibility: f64::NAN,
                x: x0,
                duals: Vec::new(),
            });
        }
    };
    if quiet {
        solver.set_output(OutputSink::None);
    }
    let r = solver.solve();
    let elapsed = start.elapsed().as_secs_f64();
    let p = solver.problem();
    let (status, outcome) = status_name(r.status);
    let s = RunSummary {
        problem: String::new(),
        solver: Which::Polyfly,
        outcome,
        status,
        objective: p.model_objective(r.objective),
        iterations: r.iterations,
        solve_time_s: elapsed,
        constraint_violation: r.constraint_violation,
        dual_infeasibility: r.dual_infeasibility,
        duals: p.ampl_duals(&r.lambda),
        x: r.x.clone(),
    };
    Ok(s)
}

/// Solves a problem with Ipopt (`quiet`: no log).
#[cfg(feature = "ipopt")]
pub fn solve_ipopt(
    mut problem: AmplProblem,
    opts: &[(String, String)],
    quiet: bool,
) -> Result<RunSummary, Fail> {
    let mut opts: Vec<(String, String)> = opts.to_vec();
    if quiet {
        opts.push(("print_level".into(), "0".into()));
        opts.push(("sb".into(), "yes".into()));
    }
    let start = Instant::now();
    let r = polyfly_ipopt::solve(&mut problem, &opts).map_err(|e| Fail {
        code: 3,
        message: format!("polyfly-nlp: ipopt: {e}"),
    })?;
    let elapsed = start.elapsed().as_secs_f64();
    let outcome = polyfly_ipopt::outcome(r.status);
    let status = match outcome {
        Outcome::Solved => "solved",
        Outcome::Acceptable => "acceptable",
        Outcome::MaxIterations => "max_iterations",
        Outcome::TimeLimit => "time_limit",
        Outcome::Infeasible => "infeasible",
        Outcome::Diverging => "diverging",
        Outcome::TinyStep => "search_direction_too_small",
        Outcome::RestorationFailed => "restoration_failed",
        Outcome::InvalidNumber => "evaluation_error",
        Outcome::UserStop => "user_stop",
        _ => "numerical_error",
    };
    let s = RunSummary {
        problem: String::new(),
        solver: Which::Ipopt,
        outcome,
        status,
        objective: problem.model_objective(r.objective),
        iterations: r.iterations,
        solve_time_s: elapsed,
        constraint_violation: r.constraint_violation,
        dual_infeasibility: r.dual_infeasibility,
        duals: problem.ampl_duals(&r.lambda),
        x: r.x,
    };
    Ok(s)
}

/// Solves a problem with Ipopt: a usage error in a build without the `ipopt` feature.
#[cfg(not(feature = "ipopt"))]
pub fn solve_ipopt(_: AmplProblem, _: &[(String, String)], _: bool) -> Result<RunSummary, Fail> {
    Err(usage("--solver ipopt needs a build with the cargo feature `ipopt` (cargo build --features ipopt)"))
}

/// Reads, builds and solves one file: what `polyfly-nlp FILE.nl` does, without
/// writing the `.sol` file ([`write_sol`]) or printing.
pub fn run_file(
    path: &Path,
    which: Which,
    opts: &[(String, String)],
    quiet: bool,
) -> Result<(NlModel, RunSummary), Fail> {
    let model = load(path)?;
    let mut opts = opts.to_vec();
    let mut problem = build_problem(&model, path, &mut opts)?;
    // AMPL's optional name files STUB.col and STUB.row, for the solver's messages.
    let names = |ext: &str| -> Vec<String> {
        std::fs::read_to_string(stub_with_extension(path, ext))
            .map(|t| t.lines().map(str::to_string).collect())
            .unwrap_or_default()
    };
    problem.set_names(names("col"), names("row"));
    let mut s = match which {
        Which::Polyfly => solve_polyfly(problem, &opts, quiet)?,
        Which::Ipopt => solve_ipopt(problem, &opts, quiet)?,
    };
    s.problem = problem_name(path, &model);
    Ok((model, s))
}

/// The problem's name: the file stem, else the name in the header.
/// The file name without `.nl` or `.nl.gz` (AMPL's stub).
pub fn stub_name(path: &Path) -> String {
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    for suffix in [".nl.gz", ".nl"] {
        if let Some(stem) = name.strip_suffix(suffix) {
            return stem.to_string();
        }
    }
    name
}

/// `STUB.ext` beside the `.nl` (or `.nl.gz`) file.
pub fn stub_with_extension(path: &Path, ext: &str) -> PathBuf {
    path.with_file_name(format!("{}.{ext}", stub_name(path)))
}

/// Whether `path` names an `.nl` file, plain or gzip-compressed.
pub fn is_nl_file(path: &Path) -> bool {
    let name = path.to_string_lossy();
    name.ends_with(".nl") || name.ends_with(".nl.gz")
}

/// The problem's name: the file's stub, or the name in the header if it has none.
pub fn problem_name(path: &Path, model: &NlModel) -> String {
    let stem = stub_name(path);
    if stem.is_empty() {
        model.header.problem_name.clone().unwrap_or_default()
    } else {
        stem
    }
}

/// A JSON number, `null` when not finite.
pub fn json_number(v: f64) -> serde_json::Value {
    serde_json::Number::from_f64(v)
        .map(serde_json::Value::Number)
        .unwrap_or(serde_json::Value::Null)
}

/// The `--json` object of a solve.
pub fn summary_json(s: &RunSummary) -> serde_json::Value {
    serde_json::json!({
        "problem": s.problem,
        "solver": s.solver.name(),
        "status": s.status,
        "objective": json_number(s.objective),
        "iterations": s.iterations,
        "solve_time_s": json_number(s.solve_time_s),
        "constraint_violation": json_number(s.constraint_violation),
        "dual_infeasibility": json_number(s.dual_infeasibility),
        "solve_result_num": s.outcome.solve_result_num(),
    })
}

/// `STUB.sol` of `STUB.nl`.
pub fn sol_path(path: &Path) -> PathBuf {
    stub_with_extension(path, "sol")
}

/// Writes `STUB.sol` (AMPL's solution file) of a solve of `path`; returns its path.
pub fn write_sol(path: &Path, model: &NlModel, s: &RunSummary) -> Result<PathBuf, Fail> {
    let msg = format!("polyfly-nlp ({}): {}", s.solver.name(), s.outcome.message());
    let sol = SolFile {
        message: msg,
        options: model.header.options.clone(),
        vbtol: model.header.vbtol,
        n_con: model.header.n_con,
        n_var: model.header.n_var,
        duals: s.duals.clone(),
        primals: s.x.clone(),
        objno: 0,
        solve_result_num: s.outcome.solve_result_num(),
    };
    let sp = sol_path(path);
    sol.write(&sp).map_err(|e| Fail {
        code: 1,
        message: format!("polyfly-nlp: cannot write {}: {e}", sp.display()),
    })?;
    Ok(sp)
}

//! The checks and error messages of `polyfly plan` as library calls, shared by the
//! command line and the Python package: the flags' range checks
//! ([`PlanFlags::invalid`]), the size check of `--knots` ([`knots_too_large`]) and
//! the message and class of a planner error ([`PlanFailure::of`]), the check of
//! `polyfly check` ([`check_scene`], [`check_line`]), and the AutoTrans baseline's
//! margins ([`AutoTransMargins`]) and `autotrans` JSON object ([`autotrans_json`]) of
//! `plan --planner autotrans` and `bench --planner autotrans`.

use std::path::Path;

use polyfly_planner::guess::{initial_guess, GuessOptions};
use polyfly_planner::multistart::MAX_STARTS;
use polyfly_planner::plan::PlanError;
use polyfly_planner::scene::{check_problem_size, GuessMethod, Scene};

use crate::backend::{BackendError, SolverBackend};

/// The margins of the AutoTrans baseline (`--autotrans-margins`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AutoTransMargins {
    /// AutoTrans's published margins: 0.2 m safety margin, obstacles inflated by one
    /// 0.1 m voxel.
    Published,
    /// Reduced: 0.05 m safety margin, no inflation.
    Reduced,
}

impl AutoTransMargins {
    /// Every value, in the order `bench --planner autotrans` runs them by default.
    pub const ALL: [AutoTransMargins; 2] = [AutoTransMargins::Published, AutoTransMargins::Reduced];

    /// `published` or `reduced`.
    pub fn name(self) -> &'static str {
        match self {
            AutoTransMargins::Published => "published",
            AutoTransMargins::Reduced => "reduced",
        }
    }

    /// The margins named `name` (`published`, `reduced`).
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// AutoTrans's options at these margins.
    pub fn options(self) -> polyfly_autotrans::AutoTransOptions {
        use polyfly_autotrans::AutoTransOptions;
        match self {
            AutoTransMargins::Published => AutoTransOptions::published(),
            AutoTransMargins::Reduced => AutoTransOptions::reduced(),
        }
    }
}

/// The `autotrans` object of `plan --json` (and of `bench --json` lines): AutoTrans's
/// verdict and measurements.
pub fn autotrans_json(report: &polyfly_autotrans::AutoTransReport) -> serde_json::Value {
    serde_json::json!({
        "verdict": report.verdict.as_str(),
        "lbfgs_status": report.lbfgs_status.as_str(),
        "evaluations": report.evaluations,
        "pieces": report.pieces,
        "guess": report.guess,
        "safe_margin_m": report.safe_margin,
        "inflation_m": report.inflation,
        "radii_m": report.radii,
        "esdf_time_s": report.esdf_time_s,
        "guess_time_s": report.guess_time_s,
        "optimize_time_s": report.optimize_time_s,
        "judge_time_s": report.judge_time_s,
        "posing_deviation_m": report.posing_deviation_m,
        "own_check_m": report.own_check_m,
    })
}

/// The flags of `polyfly plan` that have a range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanFlags {
    /// `--time-weight X`.
    pub time_weight: Option<f64>,
    /// `--guess-weight X`.
    pub guess_weight: Option<f64>,
    /// `--knots N`.
    pub knots: Option<usize>,
    /// `--max-iter K`.
    pub max_iter: usize,
    /// `--starts K`.
    pub starts: usize,
    /// `--solver`.
    pub solver: SolverBackend,
}

impl PlanFlags {
    /// A message for a flag value out of range (the command line's exit code 4),
    /// naming the flag.
    pub fn invalid(&self) -> Option<String> {
        let weight = |name: &str, v: Option<f64>| {
            v.filter(|w| !(w.is_finite() && *w >= 0.0))
                .map(|w| format!("--{name} {w}: must be a finite number >= 0"))
        };
        weight("time-weight", self.time_weight)
            .or_else(|| weight("guess-weight", self.guess_weight))
            .or_else(|| {
                self.knots
                    .filter(|n| *n < 2)
                    .map(|n| format!("--knots {n}: must be at least 2"))
            })
            .or_else(|| {
                (self.max_iter == 0).then(|| "--max-iter 0: must be at least 1".to_string())
            })
            .or_else(|| (self.starts == 0).then(|| "--starts 0: must be at least 1".to_string()))
            .or_else(|| {
                (self.starts > MAX_STARTS)
                    .then(|| format!("--starts {}: at most {MAX_STARTS}", self.starts))
            })
            .or_else(|| {
                (self.starts > 1 && self.solver != SolverBackend::Polyfly).then(|| {
                    format!(
                        "--starts {} runs the starts in parallel with the polyfly solver only (not --solver ipopt)",
                        self.starts
                    )
                })
            })
    }
}

/// A message when `--knots` makes the problem larger than the size limits of the
/// scene format (the command line's exit code 4), naming the flag.
pub fn knots_too_large(knots: Option<usize>, scene: &Scene) -> Option<String> {
    let n = knots?;
    let mut sized = scene.clone();
    sized.planner.knots = n;
    check_problem_size(&sized)
        .err()
        .map(|e| format!("--knots {n}: {e}"))
}

/// Why a plan did not run, with the message `polyfly plan` prints after `error: `.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PlanFailure {
    /// An option out of range (exit code 4).
    InvalidOption(String),
    /// The scene has no initial guess (an A* without a path; exit code 4).
    Scene(String),
    /// The planner or the solver back end could not run (exit code 1).
    Other(String),
}

impl PlanFailure {
    /// The failure of a planner error on the scene file `file`.
    pub fn of(error: &BackendError, file: &Path) -> Self {
        let file = file.display();
        match error {
            BackendError::Plan(e @ PlanError::InvalidOption { .. }) => {
                PlanFailure::InvalidOption(e.to_string())
            }
            BackendError::Plan(PlanError::Guess(g)) => PlanFailure::Scene(format!("{file}: {g}")),
            BackendError::Plan(other) => PlanFailure::Other(format!("{file}: {other}")),
            other => PlanFailure::Other(format!("{file}: {other}")),
        }
    }

    /// The message.
    pub fn message(&self) -> &str {
        match self {
            PlanFailure::InvalidOption(m) | PlanFailure::Scene(m) | PlanFailure::Other(m) => m,
        }
    }
}

/// What `polyfly check` checks beyond loading a scene: that its initial guess can be
/// built (an A* without a path is a scene error too). Returns the number of points of
/// the guess's path, or the message `polyfly check` prints (naming `file`).
pub fn check_scene(scene: &Scene, file: &Path) -> Result<usize, String> {
    initial_guess(scene, &GuessOptions::default())
        .map(|g| g.path.len())
        .map_err(|e| format!("{}: {e}", file.display()))
}

/// The `ok` line of `polyfly check` for a valid scene of `file` whose guess has
/// `path_points` points.
pub fn check_line(file: &Path, scene: &Scene, path_points: usize) -> String {
    format!(
        "ok  {}: `{}`, {} obstacles, N = {}, guess {} ({} points), start {:?} -> goal {:?}",
        file.display(),
        scene.name,
        scene.obstacles.len(),
        scene.planner.knots,
        match scene.guess.method {
            GuessMethod::AStar => "A*",
            GuessMethod::Waypoints => "waypoints",
        },
        path_points,
        scene.start,
        scene.goal.position
    )
}

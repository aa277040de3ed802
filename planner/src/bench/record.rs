//! One run of a benchmark: which scene, model, variant and trial, and what the plan
//! measured (or why it could not run), with the paper's success rule.

use polyfly_solver::SolveStatus;

use crate::nlp::RobotModel;
use crate::output::PlanSummary;
use crate::plan::{Plan, PlanStatus};

/// Which planner made a run: PolyFly's NLP (the default), or a baseline planner run
/// over the same scenes and trials (`autotrans` at its `published` or `reduced`
/// margins; the planner crate only names it, the caller's callback runs it).
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct PlannerId {
    /// The planner (`polyfly`, `autotrans`).
    pub name: String,
    /// Its setting (`published`, `reduced`; empty for PolyFly).
    pub setting: String,
}

impl PlannerId {
    /// The name of PolyFly's own planner.
    pub const POLYFLY: &'static str = "polyfly";

    /// PolyFly's planner (the NLP of [`crate::plan::plan`]).
    pub fn polyfly() -> Self {
        PlannerId {
            name: Self::POLYFLY.to_string(),
            setting: String::new(),
        }
    }

    /// A baseline planner and its setting.
    pub fn baseline(name: impl Into<String>, setting: impl Into<String>) -> Self {
        PlannerId {
            name: name.into(),
            setting: setting.into(),
        }
    }

    /// Whether this is PolyFly's planner.
    pub fn is_polyfly(&self) -> bool {
        self.name == Self::POLYFLY
    }

    /// `polyfly`, or `NAME SETTING` (`autotrans published`): the model column of a
    /// baseline's rows and the `% T impr. vs` column of PolyFly's.
    pub fn label(&self) -> String {
        if self.setting.is_empty() {
            self.name.clone()
        } else {
            format!("{} {}", self.name, self.setting)
        }
    }
}

impl Default for PlannerId {
    /// PolyFly's planner.
    fn default() -> Self {
        PlannerId::polyfly()
    }
}

/// Which run: scene × planner × model × variant × trial.
#[derive(Debug, Clone, PartialEq)]
pub struct RunId {
    /// Scene name.
    pub scene: String,
    /// The planner (PolyFly's, or a baseline: then `model` is the judge's
    /// [`RobotModel::PolyFly`] and `variant` is empty).
    pub planner: PlannerId,
    /// Robot model.
    pub model: RobotModel,
    /// Variant label (empty without ablations).
    pub variant: String,
    /// Trial index: 0 plans from the unperturbed guess, k ≥ 1 with seed k.
    pub trial: usize,
}

impl RunId {
    /// The perturbation seed of the trial (`None` for trial 0).
    pub fn seed(&self) -> Option<u64> {
        (self.trial > 0).then_some(self.trial as u64)
    }
}

/// What a plan measured: the numbers of `plan --json`, with the statuses as enums.
#[derive(Debug, Clone, PartialEq)]
pub struct RunMetrics {
    /// The plan's status.
    pub status: PlanStatus,
    /// The solver's own status behind it.
    pub solver_status: SolveStatus,
    /// T = Σ dt_k, s.
    pub duration_s: f64,
    /// Length of the polyline through the payload knots, m.
    pub path_length_m: f64,
    /// Interior-point iterations.
    pub iterations: usize,
    /// Wall time of the whole plan call (guess, warm start, solve), s.
    pub solve_time_s: f64,
    /// Final objective.
    pub objective: f64,
    /// Smallest exact distance robot ↔ obstacle at the knots, m (NaN without obstacles).
    pub min_clearance_knots_m: f64,
    /// The same over the continuous trajectory, m.
    pub min_clearance_continuous_m: f64,
    /// Collision-free over the continuous trajectory, decided by the certificate.
    pub collision_free: bool,
    /// The certified clearance over the whole motion, m.
    pub certified_clearance_m: f64,
    /// The certified clearance is at least the margin less 1 mm.
    pub margin_certified: bool,
    /// Wall time of the NLP solves alone, s.
    pub solver_time_s: f64,
    /// Where the margin was kept.
    pub safety: crate::scene::Safety,
    /// Solves run (1 + the continuous-safety re-solves).
    pub safety_rounds: usize,
    /// Largest excess of the position and velocity bounds between the knots.
    pub continuous_bound_violation: f64,
    /// KKT factorizations of all solves (`None`: not reported by the solver).
    pub factorizations: Option<usize>,
    /// Solver time in the NLP callbacks, s.
    pub evaluation_s: f64,
    /// Solver time in linear algebra, s (`None`: not reported by the solver).
    pub linear_algebra_s: Option<f64>,
}

impl RunMetrics {
    /// The metrics of a plan.
    pub fn of(plan: &Plan) -> Self {
        RunMetrics {
            status: plan.status,
            solver_status: plan.stats.solver_status,
            duration_s: plan.duration_s,
            path_length_m: plan.path_length_m,
            iterations: plan.stats.iterations,
            solve_time_s: plan.stats.total_time_s,
            objective: plan.objective,
            min_clearance_knots_m: plan.clearance.min_knots_m,
            min_clearance_continuous_m: plan.clearance.min_continuous_m,
            collision_free: plan.clearance.collision_free(),
            certified_clearance_m: plan.clearance.certified_m,
            margin_certified: plan.clearance.certified_m
                >= plan.margin_m - crate::output::MARGIN_CERTIFIED_TOLERANCE,
            solver_time_s: plan.stats.solve_time_s,
            safety: plan.safety,
            safety_rounds: plan.stats.safety_rounds,
            continuous_bound_violation: plan.feasibility.continuous_bound_violation,
            factorizations: plan.stats.factorizations,
            evaluation_s: plan.stats.function_eval_time_s,
            linear_algebra_s: plan.stats.linear_algebra_time_s,
        }
    }
}

/// The outcome of one run.
#[derive(Debug, Clone, PartialEq)]
pub enum RunOutcome {
    /// The planner returned a plan (solved or not).
    Planned(RunMetrics),
    /// The run could not start (the planner's error message); the others go on.
    Error(String),
}

/// One run and its outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRecord {
    /// Which run.
    pub id: RunId,
    /// What it gave.
    pub outcome: RunOutcome,
    /// The closed-loop flight of the plan (`bench --simulate`, successes only): what
    /// it measured, or why it could not be simulated; `None` when not flown.
    pub tracking: Option<Result<super::tracking::Tracking, String>>,
}

/// What a [`Failure`] is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FailureKind {
    /// The planner returned an error (no value).
    Error,
    /// Not solved: the value is the iterations it stopped after.
    NotSolved,
    /// Solved, but the smallest knot clearance (the value, m) is ≤ 0.
    KnotCollision,
    /// A success whose smallest continuous clearance (the value, m) is ≤ 0.
    ContinuousCollision,
}

/// Why a run is not a success, or not collision-free between the knots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Failure {
    /// The plan's status (`None` when the planner returned an error).
    pub status: Option<PlanStatus>,
    /// What is measured.
    pub kind: FailureKind,
    /// The measured value (iterations, or a clearance in m; NaN for an error).
    pub value: f64,
}

impl Failure {
    /// The status as the command line spells it (`error` for a planner error).
    pub fn status_name(&self) -> &'static str {
        self.status.map_or("error", PlanStatus::as_str)
    }
}

impl RunRecord {
    /// The metrics, when the planner returned a plan.
    pub fn metrics(&self) -> Option<&RunMetrics> {
        match &self.outcome {
            RunOutcome::Planned(m) => Some(m),
            RunOutcome::Error(_) => None,
        }
    }

    /// Status `solved` or `acceptable`.
    pub fn is_solved(&self) -> bool {
        self.metrics().is_some_and(|m| m.status.is_success())
    }

    /// The paper's success: solved (or acceptable) and collision-free at the knots
    /// (a NaN clearance, a scene without obstacles, counts as free).
    pub fn is_success(&self) -> bool {
        self.metrics().is_some_and(|m| {
            let c = m.min_clearance_knots_m;
            m.status.is_success() && (c.is_nan() || c > 0.0)
        })
    }

    /// A success that is also collision-free over the continuous trajectory.
    pub fn is_continuous_success(&self) -> bool {
        self.is_success() && self.metrics().is_some_and(|m| m.collision_free)
    }

    /// Whether the planner returned an error.
    pub fn is_error(&self) -> bool {
        matches!(self.outcome, RunOutcome::Error(_))
    }

    /// Why the run is not a success, or not collision-free between the knots (`None`
    /// for a continuous success).
    pub fn failure(&self) -> Option<Failure> {
        let m = match &self.outcome {
            RunOutcome::Error(_) => {
                return Some(Failure {
                    status: None,
                    kind: FailureKind::Error,
                    value: f64::NAN,
                })
            }
            RunOutcome::Planned(m) => m,
        };
        let failure = |kind, value| {
            Some(Failure {
                status: Some(m.status),
                kind,
                value,
            })
        };
        if !m.status.is_success() {
            failure(FailureKind::NotSolved, m.iterations as f64)
        } else if !self.is_success() {
            failure(FailureKind::KnotCollision, m.min_clearance_knots_m)
        } else if !m.collision_free {
            failure(
                FailureKind::ContinuousCollision,
                m.min_clearance_continuous_m,
            )
        } else {
            None
        }
    }

    /// The `plan --json` object of the run (`None` for a planner error).
    pub fn plan_summary(&self) -> Option<PlanSummary> {
        let m = self.metrics()?;
        Some(PlanSummary {
            scene: self.id.scene.clone(),
            model: self.id.model.name().to_string(),
            status: m.status.as_str().to_string(),
            duration_s: m.duration_s,
            path_length_m: m.path_length_m,
            iterations: m.iterations,
            solve_time_s: m.solve_time_s,
            objective: m.objective,
            min_clearance_knots_m: m.min_clearance_knots_m,
            min_clearance_continuous_m: m.min_clearance_continuous_m,
            certified_clearance_m: m.certified_clearance_m,
            collision_free: m.collision_free,
            margin_certified: m.margin_certified,
            continuous_bound_violation: m.continuous_bound_violation,
            solver_time_s: m.solver_time_s,
            total_time_s: m.solve_time_s,
            safety: m.safety.as_str().to_string(),
            safety_rounds: m.safety_rounds,
            factorizations: m.factorizations,
            evaluation_s: m.evaluation_s,
            linear_algebra_s: m.linear_algebra_s,
        })
    }
}

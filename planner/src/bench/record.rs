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
    /// Wall time of the initial guess, s.
    pub guess_time_s: f64,
    /// Wall time of the dual warm starts, s.
    pub warm_start_time_s: f64,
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
            guess_time_s: plan.stats.guess_time_s,
            warm_start_time_s: plan.stats.warm_start_time_s,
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
            guess_time_s: m.guess_time_s,
            warm_start_time_s: m.warm_start_time_s,
            safety: m.safety.as_str().to_string(),
            safety_rounds: m.safety_rounds,
            factorizations: m.factorizations,
            evaluation_s: m.evaluation_s,
            linear_algebra_s: m.linear_algebra_s,
        })
    }
}

/// Why a wire record ([`RunRecord::to_wire`]) could not be read back.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("not a run record: {0}")]
pub struct WireError(pub String);

/// A float on the wire: its IEEE-754 bits, so that every value (NaN and the
/// infinities too) comes back bit for bit.
fn float_bits(x: f64) -> serde_json::Value {
    serde_json::Value::from(x.to_bits())
}

impl RunRecord {
    /// The record as one JSON text that [`RunRecord::from_wire`] reads back
    /// exactly (floats as their bit patterns; the planner and the tracking of
    /// `bench --simulate` too): a run planned in another process or on another machine
    /// (the Python sweep's Ray tasks) is returned this way and aggregated with
    /// [`crate::bench::BenchConfig::table`].
    pub fn to_wire(&self) -> String {
        use serde_json::json;
        let tracking = match &self.tracking {
            None => serde_json::Value::Null,
            Some(Err(message)) => json!({ "error": message }),
            Some(Ok(t)) => {
                let m = &t.metrics;
                let axes = |v: [f64; 3]| v.map(float_bits).to_vec();
                json!({ "flown": {
                    "status": t.status.as_str(),
                    "flown_s": float_bits(t.flown_s),
                    "payload_error_mean_m": float_bits(m.payload_error_mean_m),
                    "payload_error_max_m": float_bits(m.payload_error_max_m),
                    "payload_error_axis_mean_m": axes(m.payload_error_axis_mean_m),
                    "quad_error_mean_m": float_bits(m.quad_error_mean_m),
                    "quad_error_max_m": float_bits(m.quad_error_max_m),
                    "quad_error_axis_mean_m": axes(m.quad_error_axis_mean_m),
                    "min_cable_tension_n": float_bits(m.min_cable_tension_n),
                    "saturated_fraction": float_bits(m.saturated_fraction),
                    "max_rotor_thrust_n": float_bits(m.max_rotor_thrust_n),
                    "min_rotor_thrust_n": float_bits(m.min_rotor_thrust_n),
                    "executed_clearance_m": float_bits(t.executed_clearance_m),
                    "margin_m": float_bits(t.margin_m),
                }})
            }
        };
        let outcome = match &self.outcome {
            RunOutcome::Error(message) => json!({ "error": message }),
            RunOutcome::Planned(m) => json!({ "planned": {
                "status": m.status.as_str(),
                "solver_status": m.solver_status.name(),
                "duration_s": float_bits(m.duration_s),
                "path_length_m": float_bits(m.path_length_m),
                "iterations": m.iterations,
                "solve_time_s": float_bits(m.solve_time_s),
                "objective": float_bits(m.objective),
                "min_clearance_knots_m": float_bits(m.min_clearance_knots_m),
                "min_clearance_continuous_m": float_bits(m.min_clearance_continuous_m),
                "collision_free": m.collision_free,
                "certified_clearance_m": float_bits(m.certified_clearance_m),
                "margin_certified": m.margin_certified,
                "solver_time_s": float_bits(m.solver_time_s),
                "guess_time_s": float_bits(m.guess_time_s),
                "warm_start_time_s": float_bits(m.warm_start_time_s),
                "safety": m.safety.as_str(),
                "safety_rounds": m.safety_rounds,
                "continuous_bound_violation": float_bits(m.continuous_bound_violation),
                "factorizations": m.factorizations,
                "evaluation_s": float_bits(m.evaluation_s),
                "linear_algebra_s": m.linear_algebra_s.map(float_bits),
            }}),
        };
        json!({
            "scene": self.id.scene,
            "planner": self.id.planner.name,
            "planner_setting": self.id.planner.setting,
            "model": self.id.model.name(),
            "variant": self.id.variant,
            "trial": self.id.trial,
            "outcome": outcome,
            "tracking": tracking,
        })
        .to_string()
    }

    /// Reads a record written by [`RunRecord::to_wire`] (without `planner` it is
    /// PolyFly's, without `tracking` not flown).
    pub fn from_wire(text: &str) -> Result<RunRecord, WireError> {
        use serde_json::Value;
        let bad = |what: &str| WireError(what.to_string());
        let value: Value = serde_json::from_str(text).map_err(|e| WireError(e.to_string()))?;
        let text_of = |v: &Value, key: &str| -> Result<String, WireError> {
            v.get(key)
                .and_then(Value::as_str)
                .map(str::to_string)
                .ok_or_else(|| bad(&format!("`{key}` is not a string")))
        };
        let count_of = |v: &Value, key: &str| -> Result<usize, WireError> {
            v.get(key)
                .and_then(Value::as_u64)
                .and_then(|n| usize::try_from(n).ok())
                .ok_or_else(|| bad(&format!("`{key}` is not a count")))
        };
        let float_of = |v: &Value, key: &str| -> Result<f64, WireError> {
            v.get(key)
                .and_then(Value::as_u64)
                .map(f64::from_bits)
                .ok_or_else(|| bad(&format!("`{key}` is not a float's bits")))
        };
        let flag_of = |v: &Value, key: &str| -> Result<bool, WireError> {
            v.get(key)
                .and_then(Value::as_bool)
                .ok_or_else(|| bad(&format!("`{key}` is not a boolean")))
        };
        let model = text_of(&value, "model")?;
        let planner = match value.get("planner").filter(|v| !v.is_null()) {
            None => PlannerId::polyfly(),
            Some(_) => PlannerId::baseline(
                text_of(&value, "planner")?,
                text_of(&value, "planner_setting")?,
            ),
        };
        let id = RunId {
            scene: text_of(&value, "scene")?,
            planner,
            model: model
                .parse()
                .map_err(|e: crate::nlp::UnknownModel| WireError(e.to_string()))?,
            variant: text_of(&value, "variant")?,
            trial: count_of(&value, "trial")?,
        };
        let axes_of = |v: &Value, key: &str| -> Result<[f64; 3], WireError> {
            let not_axes = || bad(&format!("`{key}` is not three floats' bits"));
            let items = v.get(key).and_then(Value::as_array).ok_or_else(not_axes)?;
            let mut out = [0.0; 3];
            if items.len() != 3 {
                return Err(not_axes());
            }
            for (x, item) in out.iter_mut().zip(items) {
                *x = item.as_u64().map(f64::from_bits).ok_or_else(not_axes)?;
            }
            Ok(out)
        };
        let tracking = match value.get("tracking").filter(|v| !v.is_null()) {
            None => None,
            Some(t) => {
                if let Some(message) = t.get("error") {
                    let message = message
                        .as_str()
                        .ok_or_else(|| bad("`tracking.error` is not a string"))?;
                    Some(Err(message.to_string()))
                } else {
                    let f = t
                        .get("flown")
                        .ok_or_else(|| bad("`tracking` is neither `error` nor `flown`"))?;
                    let status = text_of(f, "status")?;
                    Some(Ok(super::tracking::Tracking {
                        status: super::tracking::SIMULATION_STATUSES
                            .into_iter()
                            .find(|s| s.as_str() == status)
                            .ok_or_else(|| bad(&format!("unknown flight status `{status}`")))?,
                        flown_s: float_of(f, "flown_s")?,
                        metrics: polyfly_dynamics::TrackingMetrics {
                            payload_error_mean_m: float_of(f, "payload_error_mean_m")?,
                            payload_error_max_m: float_of(f, "payload_error_max_m")?,
                            payload_error_axis_mean_m: axes_of(f, "payload_error_axis_mean_m")?,
                            quad_error_mean_m: float_of(f, "quad_error_mean_m")?,
                            quad_error_max_m: float_of(f, "quad_error_max_m")?,
                            quad_error_axis_mean_m: axes_of(f, "quad_error_axis_mean_m")?,
                            min_cable_tension_n: float_of(f, "min_cable_tension_n")?,
                            saturated_fraction: float_of(f, "saturated_fraction")?,
                            max_rotor_thrust_n: float_of(f, "max_rotor_thrust_n")?,
                            min_rotor_thrust_n: float_of(f, "min_rotor_thrust_n")?,
                        },
                        executed_clearance_m: float_of(f, "executed_clearance_m")?,
                        margin_m: float_of(f, "margin_m")?,
                    }))
                }
            }
        };
        let outcome = value.get("outcome").ok_or_else(|| bad("no `outcome`"))?;
        if let Some(message) = outcome.get("error") {
            let message = message
                .as_str()
                .ok_or_else(|| bad("`error` is not a string"))?;
            return Ok(RunRecord {
                id,
                outcome: RunOutcome::Error(message.to_string()),
                tracking,
            });
        }
        let m = outcome
            .get("planned")
            .ok_or_else(|| bad("`outcome` is neither `error` nor `planned`"))?;
        let status = text_of(m, "status")?;
        let solver_status = text_of(m, "solver_status")?;
        let safety = text_of(m, "safety")?;
        let optional = |key: &str| m.get(key).filter(|v| !v.is_null());
        let metrics = RunMetrics {
            status: PlanStatus::parse(&status)
                .ok_or_else(|| bad(&format!("unknown status `{status}`")))?,
            solver_status: SolveStatus::from_name(&solver_status)
                .ok_or_else(|| bad(&format!("unknown solver status `{solver_status}`")))?,
            duration_s: float_of(m, "duration_s")?,
            path_length_m: float_of(m, "path_length_m")?,
            iterations: count_of(m, "iterations")?,
            solve_time_s: float_of(m, "solve_time_s")?,
            objective: float_of(m, "objective")?,
            min_clearance_knots_m: float_of(m, "min_clearance_knots_m")?,
            min_clearance_continuous_m: float_of(m, "min_clearance_continuous_m")?,
            collision_free: flag_of(m, "collision_free")?,
            certified_clearance_m: float_of(m, "certified_clearance_m")?,
            margin_certified: flag_of(m, "margin_certified")?,
            solver_time_s: float_of(m, "solver_time_s")?,
            guess_time_s: float_of(m, "guess_time_s")?,
            warm_start_time_s: float_of(m, "warm_start_time_s")?,
            safety: crate::scene::Safety::parse(&safety)
                .ok_or_else(|| bad(&format!("unknown safety `{safety}`")))?,
            safety_rounds: count_of(m, "safety_rounds")?,
            continuous_bound_violation: float_of(m, "continuous_bound_violation")?,
            factorizations: match optional("factorizations") {
                None => None,
                Some(_) => Some(count_of(m, "factorizations")?),
            },
            evaluation_s: float_of(m, "evaluation_s")?,
            linear_algebra_s: match optional("linear_algebra_s") {
                None => None,
                Some(_) => Some(float_of(m, "linear_algebra_s")?),
            },
        };
        Ok(RunRecord {
            id,
            outcome: RunOutcome::Planned(metrics),
            tracking,
        })
    }
}

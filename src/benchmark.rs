//! The benchmark of `polyfly bench` as library calls, shared by the command line and
//! the Python package (`python/`, its Ray sweep): the flags as a [`BenchRequest`]
//! that checks them and builds the [`BenchConfig`], the planner of one run
//! ([`plan_run`]), and the renderings of the results — the `--json` line of a run
//! ([`json_line`], [`json_line_with`]), the table ([`table_lines`]), the direction
//! summaries ([`summary_lines`]) and the lists of failed runs ([`run_list_lines`]).
//! `--planner autotrans` runs the AutoTrans baseline beside PolyFly's planner
//! ([`plan_planner_run`], [`BenchPlanners`]); `--simulate` flies every success
//! ([`polyfly_planner::bench::fly`]) and adds the tracking columns.

use std::cell::RefCell;
use std::path::PathBuf;

use polyfly_autotrans::{plan_autotrans, AutoTransReport};
use polyfly_planner::bench::{
    run_one_planners, Ablation, AblationKey, BenchConfig, BenchError, BenchScene, BenchTable,
    Failure, FailureKind, PlannerId, RowAggregate, RunError, RunId, RunList, RunOutcome, RunRecord,
    RunSlot, Tracking, Variant, TABLE_1_MODELS, TABLE_2_ABLATION, TABLE_3_ABLATION,
};
use polyfly_planner::nlp::RobotModel;
use polyfly_planner::plan::{Plan, PlanOptions};
use polyfly_planner::scene::{load_scene, parse_scene, Safety, Scene, SceneSource, VelocityInit};

use crate::backend::{plan_with, BackendError, SolverBackend};
use crate::plan_run::{autotrans_json, AutoTransMargins};

/// Title of the list of runs that are not a success.
pub const FAILED: &str = "Failed runs";
/// Title of the list of successes that collide between the knots.
pub const CUTTING: &str = "Successes that collide between the knots";

/// A scene of a benchmark: its file, and optionally its text (read from the file
/// when `None`). A sweep reads each file once and hands the text to every worker, so
/// that the workers of a cluster need not see the file.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchSceneFile {
    /// The scene file (named in errors; its extension picks TOML or JSON).
    pub path: PathBuf,
    /// The file's text, when already read.
    pub text: Option<String>,
}

impl BenchSceneFile {
    /// Loads and validates the scene, as `load_scene` does for the file.
    pub fn load(&self) -> Result<Scene, polyfly_planner::scene::SceneError> {
        match &self.text {
            Some(text) => parse_scene(text, &self.path, SceneSource::from_path(&self.path)),
            None => load_scene(&self.path),
        }
    }
}

/// What is wrong with a [`BenchRequest`], classed as the command line's exit codes.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BenchSetupError {
    /// Flags that contradict each other (exit code 2).
    #[error("{0}")]
    Usage(String),
    /// A value out of range (exit code 4).
    #[error("{0}")]
    Invalid(String),
    /// An invalid scene (exit code 4): the scene loader's message, naming the file
    /// and the key.
    #[error("{0}")]
    Scene(String),
}

/// A planner of `bench --planner`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BenchPlanner {
    /// PolyFly's planner (the models × variants).
    Polyfly,
    /// The AutoTrans baseline (once per scene × trial and margins).
    Autotrans,
}

impl BenchPlanner {
    /// `polyfly` or `autotrans` (the `planner` of the JSON lines).
    pub fn name(self) -> &'static str {
        match self {
            BenchPlanner::Polyfly => PlannerId::POLYFLY,
            BenchPlanner::Autotrans => AUTOTRANS,
        }
    }
}

/// The name of the AutoTrans baseline in `--planner` and the JSON lines.
pub const AUTOTRANS: &str = "autotrans";

/// The flags of `polyfly bench` that decide the runs (not how they are shown).
#[derive(Debug, Clone, PartialEq)]
pub struct BenchRequest {
    /// The scenes, in order.
    pub scenes: Vec<BenchSceneFile>,
    /// `--model` (repeatable; empty = polyfly).
    pub models: Vec<RobotModel>,
    /// `--table N` (1, 2 or 3).
    pub table: Option<u8>,
    /// `--ablation KEY=V,...` (repeatable).
    pub ablations: Vec<Ablation>,
    /// `--trials T`.
    pub trials: usize,
    /// `--max-iter K`.
    pub max_iter: usize,
    /// `--guess-weight X`.
    pub guess_weight: Option<f64>,
    /// `--velocity-init RULE` or `--no-velocity-init`.
    pub velocity_init: Option<VelocityInit>,
    /// The flag that set `velocity_init` (`--velocity-init` or `--no-velocity-init`),
    /// named when an ablation conflicts with it.
    pub velocity_init_flag: &'static str,
    /// `--cold-duals`.
    pub cold_duals: bool,
    /// `--safety WHERE`.
    pub safety: Option<Safety>,
    /// `--planner P,...` (empty = polyfly only, and no `planner` key in the JSON
    /// lines).
    pub planners: Vec<BenchPlanner>,
    /// `--autotrans-margins M,...` (empty = published, reduced).
    pub autotrans_margins: Vec<AutoTransMargins>,
    /// `--simulate`: fly every successful plan (nominal settings).
    pub simulate: bool,
    /// `--solver`: the back end of PolyFly's runs (checked against `--planner`).
    pub backend: SolverBackend,
    /// `--solver-option NAME=VALUE` (repeatable): set over the planner's solver
    /// settings in every PolyFly run.
    pub solver_options: Vec<(String, String)>,
}

impl BenchRequest {
    /// A request with the command line's defaults for these scenes: model polyfly, one
    /// trial, 1000 iterations, no ablation.
    pub fn new(scenes: Vec<BenchSceneFile>) -> Self {
        BenchRequest {
            scenes,
            models: Vec::new(),
            table: None,
            ablations: Vec::new(),
            trials: 1,
            max_iter: 1000,
            guess_weight: None,
            velocity_init: None,
            velocity_init_flag: "--velocity-init",
            cold_duals: false,
            safety: None,
            planners: Vec::new(),
            autotrans_margins: Vec::new(),
            simulate: false,
            backend: SolverBackend::Polyfly,
            solver_options: Vec::new(),
        }
    }

    /// Whether PolyFly's planner runs (`--planner` empty or naming `polyfly`).
    pub fn runs_polyfly(&self) -> bool {
        self.planners.is_empty() || self.planners.contains(&BenchPlanner::Polyfly)
    }

    /// The keys the `--json` lines add for these flags.
    pub fn json_keys(&self) -> JsonKeys {
        JsonKeys {
            planner: !self.planners.is_empty(),
            simulation: self.simulate,
        }
    }

    /// The baseline planners of `--planner` and `--autotrans-margins` (AutoTrans at each
    /// margin, published then reduced by default), or a usage error for flags that
    /// contradict each other.
    fn baselines(&self) -> Result<Vec<PlannerId>, BenchSetupError> {
        let usage = |m: &str| Err(BenchSetupError::Usage(m.to_string()));
        for (i, p) in self.planners.iter().enumerate() {
            if self.planners[..i].contains(p) {
                return usage(&format!("--planner {} is given twice", p.name()));
            }
        }
        for (i, m) in self.autotrans_margins.iter().enumerate() {
            if self.autotrans_margins[..i].contains(m) {
                return usage(&format!("--autotrans-margins {} is given twice", m.name()));
            }
        }
        if !self.planners.contains(&BenchPlanner::Autotrans) {
            if !self.autotrans_margins.is_empty() {
                return usage("--autotrans-margins needs --planner autotrans");
            }
            return Ok(Vec::new());
        }
        if let Some(t @ (2 | 3)) = self.table {
            return usage(&format!(
                "--table {t} varies settings of the polyfly planner; it conflicts with --planner autotrans"
            ));
        }
        if !self.ablations.is_empty() {
            return usage(
                "--ablation varies settings of the polyfly planner; it conflicts with --planner autotrans",
            );
        }
        if !self.runs_polyfly() {
            if self.table == Some(1) {
                return usage("--table 1 runs the polyfly planner's models; it conflicts with --planner autotrans without polyfly");
            }
            if !self.models.is_empty() {
                return usage(
                    "--model is for the polyfly planner; it conflicts with --planner autotrans without polyfly",
                );
            }
        }
        let margins = if self.autotrans_margins.is_empty() {
            AutoTransMargins::ALL.to_vec()
        } else {
            self.autotrans_margins.clone()
        };
        Ok(margins
            .into_iter()
            .map(|m| PlannerId::baseline(AUTOTRANS, m.name()))
            .collect())
    }

    /// The ablation axes of `--table` or `--ablation`, or a usage error for flags that
    /// contradict each other.
    fn axes(&self) -> Result<Vec<Ablation>, BenchSetupError> {
        let usage = BenchSetupError::Usage;
        let axes = match self.table {
            Some(2) => vec![Ablation::parse(TABLE_2_ABLATION).map_err(usage)?],
            // The summary's reference is the last value: on against off, 0 and 1 against 5.
            Some(3) => vec![Ablation::parse(TABLE_3_ABLATION).map_err(usage)?],
            _ => self.ablations.clone(),
        };
        if self.table == Some(1) && !self.models.is_empty() {
            return Err(usage(
                "--table 1 runs the models polyfly, single and agnostic; it conflicts with --model"
                    .into(),
            ));
        }
        for (i, a) in axes.iter().enumerate() {
            if axes[..i].iter().any(|b| b.key == a.key) {
                return Err(usage(format!("--ablation {} is given twice", a.key)));
            }
            let flag = match a.key {
                AblationKey::GuessWeight => self.guess_weight.is_some().then_some("--guess-weight"),
                AblationKey::VelocityInit => self
                    .velocity_init
                    .is_some()
                    .then_some(self.velocity_init_flag),
                AblationKey::Duals => self.cold_duals.then_some("--cold-duals"),
                AblationKey::TimeWeight => None,
            };
            if let Some(flag) = flag {
                let source = match self.table {
                    Some(t) => format!("--table {t}"),
                    None => "--ablation".to_string(),
                };
                return Err(usage(format!(
                    "{source} varies {}; it conflicts with {flag}",
                    a.key
                )));
            }
        }
        Ok(axes)
    }

    /// A message for a value out of range, naming the flag.
    fn invalid_value(&self, axes: &[Ablation]) -> Option<String> {
        let bad_weight = |w: f64| !(w.is_finite() && w >= 0.0);
        if let Some(w) = self.guess_weight.filter(|w| bad_weight(*w)) {
            return Some(format!("--guess-weight {w}: must be a finite number >= 0"));
        }
        if self.max_iter == 0 {
            return Some("--max-iter 0: must be at least 1".to_string());
        }
        if self.trials == 0 {
            return Some("--trials 0: must be at least 1".to_string());
        }
        if self.backend == SolverBackend::Ipopt && !self.runs_polyfly() {
            return Some(
                "--solver ipopt is for the polyfly planner only (not --planner autotrans alone)"
                    .to_string(),
            );
        }
        axes.iter().find_map(|a| {
            a.invalid_value()
                .map(|v| format!("--ablation {v}: must be a finite number >= 0"))
        })
    }

    /// Checks the flags, loads the scenes and builds the configuration: the flags'
    /// contradictions first (usage), then the values, then the scenes (invalid).
    pub fn config(&self) -> Result<BenchConfig, BenchSetupError> {
        let axes = self.axes()?;
        let baselines = self.baselines()?;
        if let Some(message) = self.invalid_value(&axes) {
            return Err(BenchSetupError::Invalid(message));
        }
        let mut scenes = Vec::with_capacity(self.scenes.len());
        for file in &self.scenes {
            let scene = file
                .load()
                .map_err(|e| BenchSetupError::Scene(e.to_string()))?;
            scenes.push(BenchScene {
                path: file.path.clone(),
                scene,
            });
        }
        let models = if !self.runs_polyfly() {
            Vec::new()
        } else if self.table == Some(1) {
            TABLE_1_MODELS.to_vec()
        } else if self.models.is_empty() {
            vec![RobotModel::PolyFly]
        } else {
            self.models.clone()
        };
        Ok(BenchConfig {
            scenes,
            models,
            variants: Variant::product(&axes),
            trials: self.trials,
            base: PlanOptions {
                max_iter: self.max_iter,
                guess_weight: self.guess_weight,
                velocity_init: self.velocity_init,
                cold_duals: self.cold_duals,
                safety: self.safety,
                solver_options: self.solver_options.clone(),
                ..PlanOptions::default()
            },
            baselines,
            simulate: self
                .simulate
                .then(polyfly_dynamics::SimulationSettings::default),
        })
    }
}

/// Plans one run of a benchmark with a solver back end, as `polyfly bench` does: the
/// back end's plan, its errors as the benchmark's [`RunError`].
pub fn plan_run(
    scene: &Scene,
    opts: &PlanOptions,
    backend: SolverBackend,
) -> Result<Plan, RunError> {
    plan_with(scene, opts, backend).map_err(|e| match e {
        BackendError::Plan(e) => RunError::Plan(e),
        other => RunError::Other(other.to_string()),
    })
}

/// Plans one run of any planner of a benchmark, as `polyfly bench` does: PolyFly's
/// with [`plan_run`], AutoTrans at the margins of the planner id (with its report, for
/// the JSON line); an unknown planner, or AutoTrans's own error, fails the run.
pub fn plan_planner_run(
    scene: &Scene,
    opts: &PlanOptions,
    which: &PlannerId,
    backend: SolverBackend,
) -> Result<(Plan, Option<AutoTransReport>), RunError> {
    if which.is_polyfly() {
        return plan_run(scene, opts, backend).map(|plan| (plan, None));
    }
    let margins = (which.name == AUTOTRANS)
        .then(|| AutoTransMargins::parse(&which.setting))
        .flatten()
        .ok_or_else(|| RunError::Other(format!("unknown planner `{}`", which.label())))?;
    plan_autotrans(scene, &margins.options())
        .map(|(plan, report)| (plan, Some(report)))
        .map_err(|e| RunError::Other(e.to_string()))
}

/// The planners of `polyfly bench` as one callback ([`BenchPlanners::plan`], for
/// `run_bench_planners`) that keeps the AutoTrans report of the last run for its JSON
/// line ([`BenchPlanners::take_report`]).
#[derive(Debug)]
pub struct BenchPlanners {
    backend: SolverBackend,
    report: RefCell<Option<AutoTransReport>>,
}

impl BenchPlanners {
    /// PolyFly's runs with `backend`.
    pub fn new(backend: SolverBackend) -> Self {
        BenchPlanners {
            backend,
            report: RefCell::new(None),
        }
    }

    /// Plans a run ([`plan_planner_run`]) and keeps its AutoTrans report.
    pub fn plan(
        &self,
        scene: &Scene,
        opts: &PlanOptions,
        which: &PlannerId,
    ) -> Result<Plan, RunError> {
        let result = plan_planner_run(scene, opts, which, self.backend);
        let (plan, report) = match result {
            Ok((plan, report)) => (Ok(plan), report),
            Err(e) => (Err(e), None),
        };
        *self.report.borrow_mut() = report;
        plan
    }

    /// The AutoTrans report of the last run (`None` after PolyFly's run or an error),
    /// taken.
    pub fn take_report(&self) -> Option<AutoTransReport> {
        self.report.borrow_mut().take()
    }
}

/// Plans the run `slot` of `config` with `backend` ([`run_one_planners`] with
/// [`plan_planner_run`]; an AutoTrans report is not kept).
pub fn run_slot(
    config: &BenchConfig,
    slot: &RunSlot,
    backend: SolverBackend,
) -> Result<RunRecord, BenchError> {
    run_one_planners(config, slot, |scene, opts, which| {
        plan_planner_run(scene, opts, which, backend).map(|(plan, _)| plan)
    })
}

/// The keys a `--json` line adds beyond `plan --json`'s and an ablation's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct JsonKeys {
    /// `planner` in every line (`--planner` given; a baseline's lines always have it).
    pub planner: bool,
    /// `simulation` in every line (`--simulate`).
    pub simulation: bool,
}

/// Appends `"key":value` pairs to a one-line JSON object (so that the keys before
/// them keep their order).
fn append_keys(line: String, keys: &[(&str, serde_json::Value)]) -> String {
    if keys.is_empty() {
        return line;
    }
    let Some(head) = line.strip_suffix('}') else {
        return line;
    };
    let mut out = head.to_string();
    for (key, value) in keys {
        if !out.ends_with('{') {
            out.push(',');
        }
        out.push_str(&format!("\"{key}\":{value}"));
    }
    out.push('}');
    out
}

/// The numbers of one flight as `simulate --json` prints them (and the `simulation`
/// object of `bench --simulate --json`): status, time flown, the tracking errors
/// (mean, max, per-axis means, as in Table IV), tension, saturation, rotor thrusts and
/// the executed clearance (non-finite numbers as `null`).
pub fn flight_json(
    status: &str,
    flown_s: f64,
    m: &polyfly_dynamics::TrackingMetrics,
    executed_clearance_m: f64,
) -> serde_json::Map<String, serde_json::Value> {
    use serde_json::{json, Value};
    let num = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
    let value = json!({
        "status": status,
        "flown_s": flown_s,
        "payload_error_mean_m": m.payload_error_mean_m,
        "payload_error_max_m": m.payload_error_max_m,
        "payload_error_mean_x_m": m.payload_error_axis_mean_m[0],
        "payload_error_mean_y_m": m.payload_error_axis_mean_m[1],
        "payload_error_mean_z_m": m.payload_error_axis_mean_m[2],
        "quad_error_mean_m": m.quad_error_mean_m,
        "quad_error_max_m": m.quad_error_max_m,
        "quad_error_mean_x_m": m.quad_error_axis_mean_m[0],
        "quad_error_mean_y_m": m.quad_error_axis_mean_m[1],
        "quad_error_mean_z_m": m.quad_error_axis_mean_m[2],
        "min_cable_tension_n": num(m.min_cable_tension_n),
        "saturated_fraction": m.saturated_fraction,
        "max_rotor_thrust_n": num(m.max_rotor_thrust_n),
        "min_rotor_thrust_n": num(m.min_rotor_thrust_n),
        "executed_min_clearance_m": num(executed_clearance_m),
    });
    if let Value::Object(map) = value {
        map
    } else {
        serde_json::Map::new()
    }
}

/// The `simulation` object of a `bench --simulate --json` line: the numbers of
/// `simulate --json` (`null` for a run not flown, `{"error": ...}` for one that could
/// not be simulated).
pub fn simulation_json(tracking: Option<&Result<Tracking, String>>) -> serde_json::Value {
    use serde_json::{json, Value};
    match tracking {
        None => Value::Null,
        Some(Err(e)) => json!({ "error": e }),
        Some(Ok(t)) => Value::Object(flight_json(
            t.status.as_str(),
            t.flown_s,
            &t.metrics,
            t.executed_clearance_m,
        )),
    }
}

/// The `plan --json` object, plus `variant`, `trial` and `seed` when ablations run
/// (without them the object keeps exactly the `plan --json` keys); `None` for a run
/// whose planner returned an error. [`json_line_with`] without its keys.
pub fn json_line(record: &RunRecord) -> Option<String> {
    json_line_with(record, JsonKeys::default(), None)
}

/// The `plan --json` object, plus `variant`, `trial` and `seed` when ablations run,
/// `planner` with `keys.planner` (and for AutoTrans `autotrans_margins`, `trial`,
/// `seed` and, given its `report`, the `autotrans` object of `plan --json`),
/// `simulation` with `keys.simulation` (without these the object keeps exactly the
/// `plan --json` keys); `None` for a run whose planner returned an error.
pub fn json_line_with(
    record: &RunRecord,
    keys: JsonKeys,
    report: Option<&AutoTransReport>,
) -> Option<String> {
    let line = record.plan_summary()?.to_json_line();
    let id = &record.id;
    let mut extra: Vec<(&str, serde_json::Value)> = Vec::new();
    if !id.variant.is_empty() {
        extra.push(("variant", id.variant.clone().into()));
        extra.push(("trial", id.trial.into()));
        extra.push(("seed", id.seed().into()));
    }
    if keys.planner || !id.planner.is_polyfly() {
        extra.push(("planner", id.planner.name.clone().into()));
    }
    if !id.planner.is_polyfly() {
        extra.push(("autotrans_margins", id.planner.setting.clone().into()));
        extra.push(("trial", id.trial.into()));
        // AutoTrans has no seeded perturbation: every trial is trial 0's.
        extra.push(("seed", serde_json::Value::Null));
        if let Some(r) = report {
            extra.push(("autotrans", autotrans_json(r)));
        }
    }
    if keys.simulation {
        extra.push(("simulation", simulation_json(record.tracking.as_ref())));
    }
    // Appended to the object so that the `plan --json` keys keep their order.
    Some(append_keys(line, &extra))
}

/// `scene model[ variant]`, or `scene autotrans MARGINS` for a baseline's run.
pub fn row_name(scene: &str, planner: &PlannerId, model: RobotModel, variant: &str) -> String {
    let model = if planner.is_polyfly() {
        model.name().to_string()
    } else {
        planner.label()
    };
    format!(
        "{scene} {model}{}{variant}",
        if variant.is_empty() { "" } else { " " }
    )
}

/// `trial 0 (unperturbed)` or `trial k (--seed k)`; for a baseline (AutoTrans has no
/// seeded perturbation) `trial k (repeat)`.
pub fn trial_label(id: &RunId) -> String {
    let trial = id.trial;
    if trial == 0 {
        "trial 0 (unperturbed)".to_string()
    } else if !id.planner.is_polyfly() {
        format!("trial {trial} (repeat)")
    } else {
        format!("trial {trial} (--seed {trial})")
    }
}

/// `what VALUE` of one run, or `what A … B` of several.
pub fn describe(f: &Failure, lo: f64, hi: f64) -> String {
    let status = f.status_name();
    let range = |digits: usize, unit: &str| {
        if lo == hi {
            format!("{lo:.digits$}{unit}")
        } else {
            format!("{lo:.digits$} … {hi:.digits$}{unit}")
        }
    };
    match f.kind {
        FailureKind::Error => format!("{status} (see stderr)"),
        FailureKind::NotSolved => format!("{status} after {} iterations", range(0, "")),
        FailureKind::KnotCollision => format!(
            "{status} but collides at the knots (knot clearance {})",
            range(4, " m")
        ),
        FailureKind::ContinuousCollision => format!(
            "{status}, collision-free at the knots, but collides between them (continuous \
             clearance {})",
            range(4, " m")
        ),
    }
}

/// The lines of a list of runs: grouped as a Markdown list under `title (K):` (or
/// `title: none.`; the CLI prints it on stdout), or one line per run under a lowercase
/// title (the CLI prints those on stderr; none for an empty list).
pub fn run_list_lines(title: &str, list: &RunList, markdown: bool) -> Vec<String> {
    let mut out = Vec::new();
    if markdown {
        out.push(String::new());
        if list.runs.is_empty() {
            out.push(format!("{title}: none."));
        } else {
            out.push(format!(
                "{title} ({}), by scene, model and variant (trial k = `--seed k`, trial 0 \
                 the unperturbed guess):",
                list.runs.len()
            ));
            out.push(String::new());
            for g in &list.groups {
                let failure = Failure {
                    status: g.status,
                    kind: g.kind,
                    value: g.min_value,
                };
                let n = g.trials.len();
                let which = if n == g.row_runs && n > 1 {
                    format!("all {n} trials")
                } else {
                    let trials: Vec<String> = g.trials.iter().map(|t| t.to_string()).collect();
                    format!(
                        "trial{} {} ({n}/{})",
                        if n == 1 { "" } else { "s" },
                        trials.join(", "),
                        g.row_runs
                    )
                };
                out.push(format!(
                    "- {}: {which}: {}",
                    row_name(&g.scene, &g.planner, g.model, &g.variant),
                    describe(&failure, g.min_value, g.max_value)
                ));
            }
        }
    } else if !list.runs.is_empty() {
        out.push(format!("{} ({}):", title.to_lowercase(), list.runs.len()));
        for r in &list.runs {
            out.push(format!(
                "  {} {}: {}",
                row_name(&r.id.scene, &r.id.planner, r.id.model, &r.id.variant),
                trial_label(&r.id),
                describe(&r.failure, r.failure.value, r.failure.value)
            ));
        }
    }
    out
}

fn fmt(x: Option<f64>, digits: usize) -> String {
    match x {
        Some(v) => format!("{v:.digits$}"),
        None => "-".to_string(),
    }
}

fn signed(x: Option<f64>) -> String {
    match x {
        Some(v) => format!("{v:+.1}"),
        None => "-".to_string(),
    }
}

/// The tracking columns of `--simulate`.
const TRACKING_COLUMNS: [&str; 7] = [
    "sim. status",
    "e_L mean (cm)",
    "e_L max (cm)",
    "e_Q mean (cm)",
    "T min (N)",
    "sat. (%)",
    "exec. clear. (m)",
];

/// The tracking cells of a row (empty cells for a row with nothing flown).
fn tracking_cells(row: &RowAggregate) -> Vec<String> {
    let Some(t) = &row.tracking else {
        return vec![String::new(); TRACKING_COLUMNS.len()];
    };
    let cm = |x: Option<f64>| fmt(x.map(|v| 100.0 * v), 2);
    vec![
        t.status_label(),
        cm(t.payload_error_mean_m),
        cm(t.payload_error_max_m),
        cm(t.quad_error_mean_m),
        fmt(t.min_cable_tension_n, 2),
        fmt(t.saturated_fraction.map(|v| 100.0 * v), 1),
        fmt(t.executed_clearance_m, 3),
    ]
}

/// The lines of the table, one per scene × model × variant (then one per baseline
/// planner of the scene) after the header, aligned (text) or as Markdown; with the
/// tracking columns when the table was simulated ([`BenchTable::simulated`]).
pub fn table_lines(table: &BenchTable, markdown: bool) -> Vec<String> {
    let mut out = Vec::new();
    let simulate = table.simulated();
    let others = table.compared_models();
    let baselines = table.compared_baselines();
    let ablation = table.is_ablation();
    let reference = table.reference();
    let mut header: Vec<String> = vec!["scene".into(), "model".into()];
    if ablation {
        header.push("variant".into());
    }
    for h in [
        "success",
        "success (cont.)",
        "T (s)",
        "path (m)",
        "comp. (s)",
        "iters",
    ] {
        header.push(h.into());
    }
    for m in &others {
        header.push(format!("% T impr. vs {m}"));
    }
    for b in &baselines {
        header.push(format!("% T impr. vs {}", b.label()));
    }
    if let Some(r) = reference {
        header.push(format!("% iters vs {r}"));
    }
    if simulate {
        header.extend(TRACKING_COLUMNS.iter().map(|c| c.to_string()));
    }
    let mut lines = vec![header];
    // Scene by scene: PolyFly's rows, then the baselines'.
    let mut ordered: Vec<&RowAggregate> = Vec::new();
    for scene in table.scenes() {
        ordered.extend(table.all_rows().filter(|r| r.scene == scene));
    }
    for row in ordered {
        let mut line = vec![row.scene.clone(), row.model_label()];
        if ablation {
            line.push(row.variant.clone());
        }
        line.push(format!("{}/{}", row.successes, row.runs.len()));
        line.push(format!("{}/{}", row.continuous_successes, row.runs.len()));
        line.push(fmt(row.mean_duration_s, 3));
        line.push(fmt(row.mean_path_length_m, 3));
        line.push(fmt(row.mean_solve_time_s, 2));
        line.push(fmt(row.mean_iterations, 0));
        let polyfly_row = row.model == RobotModel::PolyFly && row.planner.is_polyfly();
        for m in &others {
            line.push(if polyfly_row {
                signed(table.t_improvement_of(row, *m))
            } else {
                String::new()
            });
        }
        for b in &baselines {
            line.push(if polyfly_row {
                signed(table.t_improvement_over(row, b))
            } else {
                String::new()
            });
        }
        if let Some(r) = reference {
            line.push(if !row.planner.is_polyfly() {
                String::new()
            } else if row.variant == r {
                "ref".into()
            } else {
                signed(table.iteration_change_of(row))
            });
        }
        if simulate {
            line.extend(tracking_cells(row));
        }
        lines.push(line);
    }
    let columns = lines[0].len();
    let widths: Vec<usize> = (0..columns)
        .map(|c| {
            lines
                .iter()
                .map(|l| l[c].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    // The first columns (names) align left, the numbers right.
    let text_columns = if ablation { 3 } else { 2 };
    let pad = |c: usize, s: &str| {
        let fill = widths[c].saturating_sub(s.chars().count());
        if c < text_columns {
            format!("{s}{}", " ".repeat(fill))
        } else {
            format!("{}{s}", " ".repeat(fill))
        }
    };
    for (i, line) in lines.iter().enumerate() {
        let cells: Vec<String> = line.iter().enumerate().map(|(c, s)| pad(c, s)).collect();
        if markdown {
            out.push(format!("| {} |", cells.join(" | ")));
            if i == 0 {
                let rule: Vec<String> = (0..columns)
                    .map(|c| {
                        if c < text_columns {
                            "-".repeat(widths[c].max(3))
                        } else {
                            format!("{}:", "-".repeat(widths[c].max(3) - 1))
                        }
                    })
                    .collect();
                out.push(format!("| {} |", rule.join(" | ")));
            }
        } else {
            out.push(cells.join("  ").trim_end().to_string());
        }
    }
    out
}

/// One direction summary: "[variant: ]T polyfly <= T `other` on K of the N scenes where
/// both succeed; mean % T improvement G[; slower on ...]".
fn t_comparison_line<O>(c: &polyfly_planner::bench::TimeComparison<O>, other: &str) -> String {
    let prefix = if c.variant.is_empty() {
        String::new()
    } else {
        format!("{}: ", c.variant)
    };
    let slower: Vec<String> = c
        .slower
        .iter()
        .map(|(scene, g)| format!("{scene} ({g:+.2} %)"))
        .collect();
    format!(
        "{prefix}T polyfly <= T {other} on {} of the {} scenes where both succeed; mean % T \
         improvement {}{}",
        c.not_slower,
        c.improvements.len(),
        signed(c.mean_improvement()),
        if slower.is_empty() {
            String::new()
        } else {
            format!("; slower on {}", slower.join(", "))
        }
    )
}

/// The direction summaries under the table: PolyFly's T against each other model
/// (Table I), per variant the scenes that do not always succeed (Table II), and the
/// mean change in iterations of each variant against the last one (Table III).
pub fn summary_lines(table: &BenchTable) -> Vec<String> {
    let mut out = Vec::new();
    for c in table.model_comparisons() {
        out.push(t_comparison_line(&c, &c.other.to_string()));
    }
    for c in table.baseline_comparisons() {
        let label = c.other.label();
        let fails: Vec<String> = table
            .baseline_rows
            .iter()
            .filter(|r| r.planner == c.other && r.successes < r.runs.len())
            .map(|r| format!("{} ({}/{})", r.scene, r.successes, r.runs.len()))
            .collect();
        out.push(format!(
            "{}; {label} not a success in every trial on: {}",
            t_comparison_line(&c, &label),
            if fails.is_empty() {
                "none".to_string()
            } else {
                fails.join(", ")
            }
        ));
    }
    let list = |items: Vec<String>| {
        if items.is_empty() {
            "none".to_string()
        } else {
            items.join(", ")
        }
    };
    for report in table.variant_reports() {
        let model = report.model;
        for s in &report.summaries {
            let count = |items: &[polyfly_planner::bench::SceneCount]| {
                list(
                    items
                        .iter()
                        .map(|c| format!("{} ({}/{})", c.scene, c.count, c.runs))
                        .collect(),
                )
            };
            out.push(format!(
                "{model} {}: scenes not solved in every trial: {}; successes that collide \
                 between the knots: {}",
                s.variant,
                count(&s.not_always_solved),
                count(&s.colliding_between_knots)
            ));
        }
        for c in &report.comparisons {
            out.push(format!(
                "{model} {} against {}: mean % change in iterations {} over {} scenes \
                 (all runs), {} over the {} scenes both solve in every trial",
                c.variant,
                c.reference,
                signed(c.mean_all_runs()),
                c.all_runs.len(),
                signed(c.mean_always_solved()),
                c.always_solved.len()
            ));
        }
    }
    out
}

/// What `polyfly bench` prints on stdout without `--json`: the table, the direction
/// summaries under it and, with `markdown`, the lists of failed and of cutting runs.
pub fn report_lines(table: &BenchTable, markdown: bool) -> Vec<String> {
    let mut out = table_lines(table, markdown);
    let notes = summary_lines(table);
    if !notes.is_empty() {
        out.push(String::new());
        for n in notes {
            out.push(if markdown { format!("- {n}") } else { n });
        }
    }
    if markdown {
        out.extend(run_list_lines(FAILED, &table.failed_runs(), true));
        out.extend(run_list_lines(CUTTING, &table.colliding_successes(), true));
    }
    out
}

/// `scene model [variant] trial k (...)` of a run (the progress bar's message).
pub fn run_label(id: &RunId) -> String {
    format!(
        "{} {}",
        row_name(&id.scene, &id.planner, id.model, &id.variant),
        trial_label(id)
    )
}

/// The line `polyfly bench` writes on stderr when a run ends (after `[k/n] `):
/// `scene model [variant] trial k (...) (solver): status in X s, I iterations` (and
/// `; flown: STATUS, payload error mean X cm` with `--simulate`), or the planner's
/// error. AutoTrans's solver is `L-BFGS`.
pub fn progress_text(record: &RunRecord, backend: SolverBackend) -> String {
    let what = run_label(&record.id);
    let solver = if record.id.planner.is_polyfly() {
        backend.name()
    } else {
        "L-BFGS"
    };
    let flight = match &record.tracking {
        None => String::new(),
        Some(Ok(t)) => format!(
            "; flown: {}, payload error mean {:.2} cm",
            t.status.as_str(),
            100.0 * t.metrics.payload_error_mean_m
        ),
        Some(Err(e)) => format!("; not flown: {e}"),
    };
    match &record.outcome {
        RunOutcome::Error(e) => format!("error: {what} ({solver}): {e}"),
        RunOutcome::Planned(m) => format!(
            "{what} ({solver}): {} in {:.2} s, {} iterations{}{flight}",
            m.status,
            m.solve_time_s,
            m.iterations,
            if m.collision_free { "" } else { ", collides" }
        ),
    }
}

/// The exit code of `polyfly bench` for a finished table: 1 when a run could not
/// start, 0 when every run was solved (or acceptable), 3 otherwise.
pub fn exit_code(table: &BenchTable) -> i32 {
    if table.had_error() {
        1
    } else if table.all_solved() {
        0
    } else {
        3
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene_file(name: &str, with_text: bool) -> BenchSceneFile {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("scenes")
            .join(name);
        let text = with_text.then(|| std::fs::read_to_string(&path).unwrap());
        BenchSceneFile { path, text }
    }

    #[test]
    fn a_scene_sent_as_text_is_the_scene_of_its_file() {
        let from_files = BenchRequest {
            trials: 2,
            ..BenchRequest::new(vec![
                scene_file("gap_9.toml", false),
                scene_file("maze_1.toml", false),
            ])
        };
        let from_texts = BenchRequest {
            trials: 2,
            ..BenchRequest::new(vec![
                scene_file("gap_9.toml", true),
                scene_file("maze_1.toml", true),
            ])
        };
        let (a, b) = (from_files.config().unwrap(), from_texts.config().unwrap());
        assert_eq!(a.runs(), b.runs());
        assert_eq!(a.total_runs(), 4);
        for (x, y) in a.scenes.iter().zip(&b.scenes) {
            assert_eq!(x.scene, y.scene);
            assert_eq!(x.path, y.path);
        }
        let ids: Vec<_> = a.runs().iter().map(|s| a.run_id(s).unwrap()).collect();
        assert_eq!(ids[1].scene, "gap_9");
        assert_eq!(ids[1].seed(), Some(1));
        assert_eq!(ids[2].scene, "maze_1");
    }

    #[test]
    fn the_flags_are_checked_in_the_clis_order_and_classes() {
        let base = || BenchRequest::new(vec![scene_file("gap_9.toml", true)]);
        let usage = BenchRequest {
            table: Some(1),
            models: vec![RobotModel::Single],
            ..base()
        };
        assert!(
            matches!(usage.config(), Err(BenchSetupError::Usage(m)) if m.contains("--table 1"))
        );
        let twice = BenchRequest {
            ablations: vec![
                Ablation::parse("duals=warm,cold").unwrap(),
                Ablation::parse("duals=cold").unwrap(),
            ],
            ..base()
        };
        assert!(
            matches!(twice.config(), Err(BenchSetupError::Usage(m)) if m.contains("given twice"))
        );
        let zero = BenchRequest {
            trials: 0,
            ..base()
        };
        assert_eq!(
            zero.config().unwrap_err(),
            BenchSetupError::Invalid("--trials 0: must be at least 1".into())
        );
        let mut bad = base();
        bad.scenes[0].text = Some("format = 3\n".into());
        assert!(matches!(bad.config(), Err(BenchSetupError::Scene(m)) if m.contains("`format`")));
        let table = BenchRequest {
            table: Some(1),
            ..base()
        };
        assert_eq!(table.config().unwrap().models, TABLE_1_MODELS.to_vec());
    }

    #[test]
    fn the_planner_flags_make_the_baselines_in_the_clis_order_and_classes() {
        let base = || BenchRequest::new(vec![scene_file("gap_9.toml", true)]);
        let both = BenchRequest {
            planners: vec![BenchPlanner::Polyfly, BenchPlanner::Autotrans],
            trials: 2,
            simulate: true,
            ..base()
        };
        let config = both.config().unwrap();
        assert_eq!(
            config.baselines,
            vec![
                PlannerId::baseline(AUTOTRANS, "published"),
                PlannerId::baseline(AUTOTRANS, "reduced")
            ]
        );
        assert_eq!(config.models, vec![RobotModel::PolyFly]);
        assert!(config.simulate.is_some());
        assert_eq!(config.total_runs(), 6);
        assert_eq!(
            both.json_keys(),
            JsonKeys {
                planner: true,
                simulation: true
            }
        );
        assert_eq!(base().json_keys(), JsonKeys::default());
        let alone = BenchRequest {
            planners: vec![BenchPlanner::Autotrans],
            autotrans_margins: vec![AutoTransMargins::Reduced],
            ..base()
        };
        let config = alone.config().unwrap();
        assert!(config.models.is_empty());
        assert_eq!(config.runs().len(), 1);
        assert_eq!(config.runs()[0].baseline, Some(0));
        let usage = |r: BenchRequest, text: &str| {
            assert!(
                matches!(r.config(), Err(BenchSetupError::Usage(ref m)) if m.contains(text)),
                "{text}: {:?}",
                r.config().err()
            );
        };
        usage(
            BenchRequest {
                autotrans_margins: vec![AutoTransMargins::Published],
                ..base()
            },
            "needs --planner autotrans",
        );
        usage(
            BenchRequest {
                planners: vec![BenchPlanner::Autotrans, BenchPlanner::Autotrans],
                ..base()
            },
            "--planner autotrans is given twice",
        );
        usage(
            BenchRequest {
                table: Some(2),
                ..alone.clone()
            },
            "--table 2 varies",
        );
        usage(
            BenchRequest {
                models: vec![RobotModel::Single],
                ..alone.clone()
            },
            "--model is for the polyfly planner",
        );
        let ipopt = BenchRequest {
            backend: SolverBackend::Ipopt,
            ..alone
        };
        assert!(
            matches!(ipopt.config(), Err(BenchSetupError::Invalid(m)) if m.contains("--solver ipopt"))
        );
    }

    #[test]
    fn a_baselines_runs_are_named_by_planner_and_the_keys_are_appended_in_order() {
        let request = BenchRequest {
            planners: vec![BenchPlanner::Polyfly, BenchPlanner::Autotrans],
            ..BenchRequest::new(vec![scene_file("gap_9.toml", true)])
        };
        let config = request.config().unwrap();
        let polyfly = config.run_id(&config.runs()[0]).unwrap();
        assert_eq!(run_label(&polyfly), "gap_9 polyfly trial 0 (unperturbed)");
        let baseline = config.run_id(&config.runs()[1]).unwrap();
        assert_eq!(
            run_label(&baseline),
            "gap_9 autotrans published trial 0 (unperturbed)"
        );
        let repeat = RunId {
            trial: 2,
            ..baseline
        };
        assert_eq!(trial_label(&repeat), "trial 2 (repeat)");
        assert_eq!(
            append_keys(
                r#"{"a":1}"#.into(),
                &[
                    ("planner", "autotrans".into()),
                    ("seed", serde_json::Value::Null)
                ]
            ),
            r#"{"a":1,"planner":"autotrans","seed":null}"#
        );
        assert_eq!(append_keys(r#"{"a":1}"#.into(), &[]), r#"{"a":1}"#);
        assert_eq!(simulation_json(None), serde_json::Value::Null);
    }
}

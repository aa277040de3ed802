//! `polyfly bench SCENE... [--model M]... [--ablation KEY=V,...]... [--table 1|2|3]
//! [--trials T] [--json] [--markdown] [--planner polyfly,autotrans]
//! [--autotrans-margins published,reduced] [--simulate]`: the flags become a
//! [`BenchConfig`](polyfly_planner::bench::BenchConfig), the library
//! ([`polyfly_planner::bench`]) runs every scene × model × variant × trial and
//! aggregates the paper's tables; this module draws the progress, and renders the
//! table (text or Markdown), the direction summaries and the lists of runs, or one
//! `plan --json` object per run.

use std::cell::RefCell;
use std::io::IsTerminal;
use std::rc::Rc;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use polyfly::autotrans::{plan_autotrans, AutoTransReport};
use polyfly::backend::{plan_with, BackendError, SolverBackend};
use polyfly_planner::bench::{
    run_bench_planners, Ablation, AblationKey, BenchConfig, BenchError, BenchObserver, BenchScene,
    BenchTable, Failure, FailureKind, PlannerId, RowAggregate, RunError, RunId, RunList,
    RunOutcome, RunRecord, Tracking, Variant, TABLE_1_MODELS, TABLE_2_ABLATION, TABLE_3_ABLATION,
};
use polyfly_planner::nlp::RobotModel;
use polyfly_planner::plan::PlanOptions;
use polyfly_planner::scene::load_scene;

use super::{
    model_of, AutoTransMarginsArg, BenchArgs, PlannerArg, EXIT_INVALID, EXIT_NOT_SOLVED, EXIT_OK,
    EXIT_OTHER, EXIT_USAGE,
};

/// Title of the list of runs that are not a success.
const FAILED: &str = "Failed runs";
/// Title of the list of successes that collide between the knots.
const CUTTING: &str = "Successes that collide between the knots";

/// Parses `KEY=V1,V2,...` for clap; an error here is a usage error (exit 2) naming
/// `--ablation`. Range checks (a negative weight) come later, with exit code 4.
pub(super) fn parse_ablation(text: &str) -> Result<Ablation, String> {
    Ablation::parse(text)
}

/// A message for a value out of range (exit code 4), naming the flag.
fn invalid_value(args: &BenchArgs, ablations: &[Ablation]) -> Option<String> {
    let bad_weight = |w: f64| !(w.is_finite() && w >= 0.0);
    if let Some(w) = args.guess.guess_weight.filter(|w| bad_weight(*w)) {
        return Some(format!("--guess-weight {w}: must be a finite number >= 0"));
    }
    if args.max_iter == 0 {
        return Some("--max-iter 0: must be at least 1".to_string());
    }
    if args.trials == 0 {
        return Some("--trials 0: must be at least 1".to_string());
    }
    if args.solver == super::SolverArg::Ipopt && !runs_polyfly(args) {
        return Some(
            "--solver ipopt is for the polyfly planner only (not --planner autotrans alone)"
                .to_string(),
        );
    }
    ablations.iter().find_map(|a| {
        a.invalid_value()
            .map(|v| format!("--ablation {v}: must be a finite number >= 0"))
    })
}

/// The ablation axes of `--table` or `--ablation`, or a usage error (exit code 2) for
/// flags that contradict each other.
fn ablations_of(args: &BenchArgs) -> Result<Vec<Ablation>, String> {
    let axes = match args.table {
        Some(2) => vec![Ablation::parse(TABLE_2_ABLATION)?],
        // The summary's reference is the last value: on against off, 0 and 1 against 5.
        Some(3) => vec![Ablation::parse(TABLE_3_ABLATION)?],
        _ => args.ablation.clone(),
    };
    if args.table == Some(1) && !args.model.is_empty() {
        return Err(
            "--table 1 runs the models polyfly, single and agnostic; it conflicts with --model"
                .into(),
        );
    }
    for (i, a) in axes.iter().enumerate() {
        if axes[..i].iter().any(|b| b.key == a.key) {
            return Err(format!("--ablation {} is given twice", a.key));
        }
        let flag = match a.key {
            AblationKey::GuessWeight => args
                .guess
                .guess_weight
                .is_some()
                .then_some("--guess-weight"),
            AblationKey::VelocityInit if args.guess.velocity_init.is_some() => {
                Some("--velocity-init")
            }
            AblationKey::VelocityInit => {
                args.guess.no_velocity_init.then_some("--no-velocity-init")
            }
            AblationKey::Duals => args.guess.cold_duals.then_some("--cold-duals"),
            AblationKey::TimeWeight => None,
        };
        if let Some(flag) = flag {
            let source = match args.table {
                Some(t) => format!("--table {t}"),
                None => "--ablation".to_string(),
            };
            return Err(format!(
                "{source} varies {}; it conflicts with {flag}",
                a.key
            ));
        }
    }
    Ok(axes)
}

/// Whether PolyFly's planner runs (`--planner` empty or naming `polyfly`).
fn runs_polyfly(args: &BenchArgs) -> bool {
    args.planner.is_empty() || args.planner.contains(&PlannerArg::Polyfly)
}

/// The baseline planners of `--planner` and `--autotrans-margins` (AutoTrans at each
/// margin, published then reduced by default), or a usage error (exit code 2) for flags
/// that contradict each other.
fn baselines_of(args: &BenchArgs) -> Result<Vec<PlannerId>, String> {
    for (i, p) in args.planner.iter().enumerate() {
        if args.planner[..i].contains(p) {
            return Err(format!("--planner {} is given twice", planner_name(*p)));
        }
    }
    for (i, m) in args.autotrans_margins.iter().enumerate() {
        if args.autotrans_margins[..i].contains(m) {
            return Err(format!("--autotrans-margins {} is given twice", m.name()));
        }
    }
    let autotrans = args.planner.contains(&PlannerArg::Autotrans);
    if !autotrans {
        if !args.autotrans_margins.is_empty() {
            return Err("--autotrans-margins needs --planner autotrans".into());
        }
        return Ok(Vec::new());
    }
    if let Some(t @ (2 | 3)) = args.table {
        return Err(format!(
            "--table {t} varies settings of the polyfly planner; it conflicts with --planner autotrans"
        ));
    }
    if !args.ablation.is_empty() {
        return Err(
            "--ablation varies settings of the polyfly planner; it conflicts with --planner autotrans"
                .into(),
        );
    }
    if !runs_polyfly(args) {
        if args.table == Some(1) {
            return Err("--table 1 runs the polyfly planner's models; it conflicts with --planner autotrans without polyfly".into());
        }
        if !args.model.is_empty() {
            return Err(
                "--model is for the polyfly planner; it conflicts with --planner autotrans without polyfly"
                    .into(),
            );
        }
    }
    let margins = if args.autotrans_margins.is_empty() {
        vec![AutoTransMarginsArg::Published, AutoTransMarginsArg::Reduced]
    } else {
        args.autotrans_margins.clone()
    };
    Ok(margins
        .into_iter()
        .map(|m| PlannerId::baseline(AUTOTRANS, m.name()))
        .collect())
}

/// The name of the AutoTrans baseline in `--planner` and the JSON lines.
const AUTOTRANS: &str = "autotrans";

/// `polyfly` or `autotrans`.
fn planner_name(p: PlannerArg) -> &'static str {
    match p {
        PlannerArg::Polyfly => PlannerId::POLYFLY,
        PlannerArg::Autotrans => AUTOTRANS,
    }
}

/// The margins of an AutoTrans planner id (its setting).
fn margins_of(id: &PlannerId) -> Option<AutoTransMarginsArg> {
    [AutoTransMarginsArg::Published, AutoTransMarginsArg::Reduced]
        .into_iter()
        .find(|m| m.name() == id.setting)
}

/// Exit 0 when every run was solved (or acceptable), 3 when some stopped, 4 for an
/// invalid scene or value, 2 for contradicting flags, 1 when a run could not start.
pub(super) fn run(args: &BenchArgs) -> i32 {
    let backend = super::backend_of(args.solver);
    if backend == SolverBackend::Ipopt && !SolverBackend::IPOPT_AVAILABLE {
        eprintln!("error: {}", super::IPOPT_UNAVAILABLE);
        return EXIT_USAGE;
    }
    let axes = match ablations_of(args) {
        Ok(a) => a,
        Err(e) => {
            eprintln!("error: {e}");
            return EXIT_USAGE;
        }
    };
    let baselines = match baselines_of(args) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("error: {e}");
            return EXIT_USAGE;
        }
    };
    if let Some(message) = invalid_value(args, &axes) {
        eprintln!("error: {message}");
        return EXIT_INVALID;
    }
    let mut scenes = Vec::new();
    for path in &args.scenes {
        match load_scene(path) {
            Ok(scene) => scenes.push(BenchScene {
                path: path.clone(),
                scene,
            }),
            Err(e) => {
                eprintln!("error: {e}");
                return EXIT_INVALID;
            }
        }
    }
    let models = if !runs_polyfly(args) {
        Vec::new()
    } else if args.table == Some(1) {
        TABLE_1_MODELS.to_vec()
    } else if args.model.is_empty() {
        vec![RobotModel::PolyFly]
    } else {
        args.model.iter().map(|m| model_of(*m)).collect()
    };
    let config = BenchConfig {
        scenes,
        models,
        variants: Variant::product(&axes),
        trials: args.trials,
        base: PlanOptions {
            max_iter: args.max_iter,
            guess_weight: args.guess.guess_weight,
            velocity_init: args.guess.velocity_init(),
            cold_duals: args.guess.cold_duals,
            safety: args.guess.safety(),
            ..PlanOptions::default()
        },
        baselines,
        simulate: args
            .simulate
            .then(polyfly_dynamics::SimulationSettings::default),
    };
    // The AutoTrans report of the last run, for its JSON line.
    let last_report: Rc<RefCell<Option<AutoTransReport>>> = Rc::default();
    let mut progress = Progress::new(config.total_runs() as u64, backend, args.json);
    progress.say_planner = !args.planner.is_empty();
    progress.simulate = args.simulate;
    progress.last_report = Rc::clone(&last_report);
    let planner = |scene: &_, opts: &_, which: &PlannerId| {
        if which.is_polyfly() {
            return plan_with(scene, opts, backend).map_err(|e| match e {
                BackendError::Plan(e) => RunError::Plan(e),
                other => RunError::Other(other.to_string()),
            });
        }
        let Some(margins) = margins_of(which) else {
            return Err(RunError::Other(format!(
                "unknown planner `{}`",
                which.label()
            )));
        };
        match plan_autotrans(scene, &margins.options()) {
            Ok((plan, report)) => {
                *last_report.borrow_mut() = Some(report);
                Ok(plan)
            }
            Err(e) => Err(RunError::Other(e.to_string())),
        }
    };
    let table = match run_bench_planners(&config, planner, &mut progress) {
        Ok(t) => t,
        Err(e) => {
            progress.finish();
            eprintln!("error: {e}");
            return match e {
                BenchError::InvalidOption(_) | BenchError::Guess { .. } => EXIT_INVALID,
                BenchError::Empty(_) => EXIT_USAGE,
            };
        }
    };
    progress.finish();
    let failures = table.failed_runs();
    let cutting = table.colliding_successes();
    if !args.json {
        print_table(&table, args.markdown, args.simulate);
        let notes = summary_lines(&table);
        if !notes.is_empty() {
            say!();
            for n in &notes {
                if args.markdown {
                    say!("- {n}");
                } else {
                    say!("{n}");
                }
            }
        }
        if args.markdown {
            print_runs(FAILED, &failures, true);
            print_runs(CUTTING, &cutting, true);
        }
    }
    print_runs(FAILED, &failures, false);
    print_runs(CUTTING, &cutting, false);
    if table.had_error() {
        EXIT_OTHER
    } else if table.all_solved() {
        EXIT_OK
    } else {
        EXIT_NOT_SOLVED
    }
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

/// The `simulation` object of a `bench --simulate --json` line: the numbers of
/// `simulate --json` (`null` for a run not flown, `{"error": ...}` for one that could
/// not be simulated).
fn simulation_json(tracking: Option<&Result<Tracking, String>>) -> serde_json::Value {
    use serde_json::{json, Value};
    let num = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
    match tracking {
        None => Value::Null,
        Some(Err(e)) => json!({ "error": e }),
        Some(Ok(t)) => {
            let m = &t.metrics;
            json!({
                "status": t.status.as_str(),
                "flown_s": t.flown_s,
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
                "executed_min_clearance_m": num(t.executed_clearance_m),
            })
        }
    }
}

/// The `plan --json` object, plus `variant`, `trial` and `seed` when ablations run,
/// `planner` when `--planner` is given (and for AutoTrans `autotrans_margins`, `trial`,
/// `seed` and the `autotrans` object of `plan --json`), `simulation` with `--simulate`
/// (without these flags the object keeps exactly the `plan --json` keys); `None` for
/// a run whose planner returned an error.
fn json_line(
    record: &RunRecord,
    say_planner: bool,
    simulate: bool,
    report: Option<&AutoTransReport>,
) -> Option<String> {
    let line = record.plan_summary()?.to_json_line();
    let id = &record.id;
    let mut keys: Vec<(&str, serde_json::Value)> = Vec::new();
    if !id.variant.is_empty() {
        keys.push(("variant", id.variant.clone().into()));
        keys.push(("trial", id.trial.into()));
        keys.push(("seed", id.seed().into()));
    }
    if say_planner || !id.planner.is_polyfly() {
        keys.push(("planner", id.planner.name.clone().into()));
    }
    if !id.planner.is_polyfly() {
        keys.push(("autotrans_margins", id.planner.setting.clone().into()));
        keys.push(("trial", id.trial.into()));
        // AutoTrans has no seeded perturbation: every trial is trial 0's.
        keys.push(("seed", serde_json::Value::Null));
        if let Some(r) = report {
            keys.push(("autotrans", super::plan::autotrans_json(r)));
        }
    }
    if simulate {
        keys.push(("simulation", simulation_json(record.tracking.as_ref())));
    }
    // Appended to the object so that the `plan --json` keys keep their order.
    Some(append_keys(line, &keys))
}

/// `scene model[ variant]`, or `scene autotrans MARGINS` for a baseline's run.
fn row_name(scene: &str, planner: &PlannerId, model: RobotModel, variant: &str) -> String {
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

/// The progress on stderr: an indicatif bar when stderr is a terminal, otherwise one
/// plain line per run (for logs); and the `--json` lines on stdout as the runs end.
struct Progress {
    bar: ProgressBar,
    terminal: bool,
    /// Number of runs in all (the hidden bar does not keep it).
    total: u64,
    /// Runs finished so far.
    done: u64,
    /// The back end, named in each line.
    backend: SolverBackend,
    /// Print each run's `plan --json` object on stdout.
    json: bool,
    /// Say each run's planner in its JSON line (`--planner` given).
    say_planner: bool,
    /// Add the `simulation` object to the JSON lines (`--simulate`).
    simulate: bool,
    /// The AutoTrans report of the run that just ended (set by the planner callback).
    last_report: Rc<RefCell<Option<AutoTransReport>>>,
}

impl Progress {
    fn new(total: u64, backend: SolverBackend, json: bool) -> Self {
        let terminal = std::io::stderr().is_terminal();
        let bar = if terminal {
            ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr())
        } else {
            ProgressBar::hidden()
        };
        if let Ok(style) =
            ProgressStyle::with_template("[{elapsed_precise}] {bar:30} {pos}/{len} eta {eta} {msg}")
        {
            bar.set_style(style);
        }
        Progress {
            bar,
            terminal,
            total,
            done: 0,
            backend,
            json,
            say_planner: false,
            simulate: false,
            last_report: Rc::default(),
        }
    }

    /// `scene model [variant] trial k (...)` of a run.
    fn what(id: &RunId) -> String {
        format!(
            "{} {}",
            row_name(&id.scene, &id.planner, id.model, &id.variant),
            trial_label(id)
        )
    }

    fn line(&self, text: &str) {
        let text = format!("[{}/{}] {text}", self.done + 1, self.total);
        if self.terminal {
            self.bar.println(text);
        } else {
            eprintln!("{text}");
        }
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl BenchObserver for Progress {
    fn run_started(&mut self, id: &RunId) {
        self.bar.set_message(Self::what(id));
    }

    fn run_finished(&mut self, record: &RunRecord) {
        let what = Self::what(&record.id);
        let solver = if record.id.planner.is_polyfly() {
            self.backend.name()
        } else {
            "L-BFGS"
        };
        let report = self.last_report.borrow_mut().take();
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
            RunOutcome::Error(e) => self.line(&format!("error: {what} ({solver}): {e}")),
            RunOutcome::Planned(m) => {
                if self.json {
                    let report = report.as_ref().filter(|_| !record.id.planner.is_polyfly());
                    if let Some(line) = json_line(record, self.say_planner, self.simulate, report) {
                        say!("{line}");
                    }
                }
                self.line(&format!(
                    "{what} ({solver}): {} in {:.2} s, {} iterations{}{flight}",
                    m.status,
                    m.solve_time_s,
                    m.iterations,
                    if m.collision_free { "" } else { ", collides" }
                ));
            }
        }
        self.done += 1;
        self.bar.inc(1);
    }
}

/// `trial 0 (unperturbed)` or `trial k (--seed k)`; for a baseline (AutoTrans has no
/// seeded perturbation) `trial k (repeat)`.
fn trial_label(id: &RunId) -> String {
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
fn describe(f: &Failure, lo: f64, hi: f64) -> String {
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

/// Prints a list of runs: grouped to stdout as a Markdown list under `title (K):` (or
/// `title: none.`), or one per run to stderr.
fn print_runs(title: &str, list: &RunList, markdown: bool) {
    if markdown {
        say!();
        if list.runs.is_empty() {
            say!("{title}: none.");
        } else {
            say!(
                "{title} ({}), by scene, model and variant (trial k = `--seed k`, trial 0 \
                 the unperturbed guess):",
                list.runs.len()
            );
            say!();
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
                say!(
                    "- {}: {which}: {}",
                    row_name(&g.scene, &g.planner, g.model, &g.variant),
                    describe(&failure, g.min_value, g.max_value)
                );
            }
        }
    } else if !list.runs.is_empty() {
        eprintln!("{} ({}):", title.to_lowercase(), list.runs.len());
        for r in &list.runs {
            eprintln!(
                "  {} {}: {}",
                row_name(&r.id.scene, &r.id.planner, r.id.model, &r.id.variant),
                trial_label(&r.id),
                describe(&r.failure, r.failure.value, r.failure.value)
            );
        }
    }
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

/// The table, one line per scene × model × variant (then one per baseline planner of
/// the scene), aligned (text) or as Markdown.
fn print_table(table: &BenchTable, markdown: bool, simulate: bool) {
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
            say!("| {} |", cells.join(" | "));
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
                say!("| {} |", rule.join(" | "));
            }
        } else {
            say!("{}", cells.join("  ").trim_end());
        }
    }
}

/// The direction summaries under the table: PolyFly's T against each other model
/// (Table I), per variant the scenes that do not always succeed (Table II), and the
/// mean change in iterations of each variant against the last one (Table III).
fn summary_lines(table: &BenchTable) -> Vec<String> {
    let mut out = Vec::new();
    for c in table.model_comparisons() {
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
        out.push(format!(
            "{prefix}T polyfly <= T {} on {} of the {} scenes where both succeed; mean % T \
             improvement {}{}",
            c.other,
            c.not_slower,
            c.improvements.len(),
            signed(c.mean_improvement()),
            if slower.is_empty() {
                String::new()
            } else {
                format!("; slower on {}", slower.join(", "))
            }
        ));
    }
    for c in table.baseline_comparisons() {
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
        let label = c.baseline.label();
        let fails: Vec<String> = table
            .baseline_rows
            .iter()
            .filter(|r| r.planner == c.baseline && r.successes < r.runs.len())
            .map(|r| format!("{} ({}/{})", r.scene, r.successes, r.runs.len()))
            .collect();
        out.push(format!(
            "{prefix}T polyfly <= T {label} on {} of the {} scenes where both succeed; mean % T \
             improvement {}{}; {label} not a success in every trial on: {}",
            c.not_slower,
            c.improvements.len(),
            signed(c.mean_improvement()),
            if slower.is_empty() {
                String::new()
            } else {
                format!("; slower on {}", slower.join(", "))
            },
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

//! `polyfly bench SCENE... [--model M]... [--ablation KEY=V,...]... [--table 1|2|3]
//! [--trials T] [--json] [--markdown]`: every scene × model × variant × trial, then the
//! paper's tables: Table I (T, path, computation time, success ratio and the
//! "% T improvement" of PolyFly over the other models), Table II (the weight of the
//! proximity-to-guess cost) and Table III (velocity initialisation on/off).
//!
//! Trial 0 plans from the unperturbed initial guess; trial k ≥ 1 with `--seed k`. A run
//! is a success (issue 6, the paper's success ratio) when its status is `solved` or
//! `acceptable` and it is collision-free at the knots; the stricter `success (cont.)`
//! also asks for it to be collision-free over the continuous trajectory. The table gives
//! means over the successful runs for T and the path length, and means over all runs for
//! the iterations and the time.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use polyfly::backend::{plan_with, BackendError, SolverBackend};
use polyfly_planner::output::PlanSummary;
use polyfly_planner::plan::{PlanError, PlanOptions};
use polyfly_planner::scene::{load_scene, VelocityInit};

use super::{
    model_of, BenchArgs, ModelArg, EXIT_INVALID, EXIT_NOT_SOLVED, EXIT_OK, EXIT_OTHER, EXIT_USAGE,
};

/// The keys `--ablation KEY=V1,V2,...` accepts.
const ABLATION_KEYS: &str = "guess-weight, time-weight, velocity-init, duals";

/// Title of the list of runs that are not a success.
const FAILED: &str = "Failed runs";
/// Title of the list of successes that collide between the knots.
const CUTTING: &str = "Successes that collide between the knots";

/// One setting of an ablation: what a variant changes in the plan options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Setting {
    /// `planner.guess_weight` (α_g) overridden.
    GuessWeight(f64),
    /// `planner.time_weight` (α_to) overridden.
    TimeWeight(f64),
    /// Velocity initialisation of the guess; `None` = the scene's own rule (`on`).
    VelocityInit(Option<VelocityInit>),
    /// OBCA multipliers start at 0 (`cold`) instead of the Clarabel warm start (`warm`).
    ColdDuals(bool),
}

/// One axis of an ablation study, parsed from `--ablation KEY=V1,V2,...`: the key and
/// the values in the order given (the last one is the reference of the summary).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Ablation {
    /// The key as written (`guess-weight`, ...).
    key: &'static str,
    /// Each value's label as written and its setting.
    values: Vec<(String, Setting)>,
}

/// Parses `KEY=V1,V2,...` for clap; an error here is a usage error (exit 2) naming
/// `--ablation`. Range checks (a negative weight) come later, with exit code 4.
pub(super) fn parse_ablation(text: &str) -> Result<Ablation, String> {
    let (key, list) = text
        .split_once('=')
        .ok_or_else(|| format!("expected KEY=V1,V2,... with KEY one of {ABLATION_KEYS}"))?;
    let key: &'static str = match key.trim() {
        "guess-weight" => "guess-weight",
        "time-weight" => "time-weight",
        "velocity-init" => "velocity-init",
        "duals" => "duals",
        other => return Err(format!("unknown key `{other}`; known: {ABLATION_KEYS}")),
    };
    let mut values = Vec::new();
    for word in list.split(',').map(str::trim) {
        if word.is_empty() {
            return Err(format!("`{key}` has an empty value in `{list}`"));
        }
        let number = || {
            word.parse::<f64>()
                .map_err(|_| format!("`{key}` value `{word}` is not a number"))
        };
        let setting = match key {
            "guess-weight" => Setting::GuessWeight(number()?),
            "time-weight" => Setting::TimeWeight(number()?),
            "velocity-init" => Setting::VelocityInit(match word {
                "on" => None,
                "off" | "zero" => Some(VelocityInit::Zero),
                "code" => Some(VelocityInit::Code),
                "paper" => Some(VelocityInit::Paper),
                _ => {
                    return Err(format!(
                        "`velocity-init` value `{word}`: expected on, off, code, paper or zero"
                    ))
                }
            }),
            _ => Setting::ColdDuals(match word {
                "warm" => false,
                "cold" => true,
                _ => return Err(format!("`duals` value `{word}`: expected warm or cold")),
            }),
        };
        values.push((word.to_string(), setting));
    }
    Ok(Ablation { key, values })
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
    for a in ablations {
        for (label, setting) in &a.values {
            if let Setting::GuessWeight(w) | Setting::TimeWeight(w) = setting {
                if bad_weight(*w) {
                    return Some(format!(
                        "--ablation {}={label}: must be a finite number >= 0",
                        a.key
                    ));
                }
            }
        }
    }
    None
}

/// The ablation axes of `--table` or `--ablation`, or a usage error (exit code 2) for
/// flags that contradict each other.
fn ablations_of(args: &BenchArgs) -> Result<Vec<Ablation>, String> {
    let axes = match args.table {
        Some(2) => vec![parse_ablation("guess-weight=0,1,5")?],
        // The summary's reference is the last value: on against off, 0 and 1 against 5.
        Some(3) => vec![parse_ablation("velocity-init=on,off")?],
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
            "guess-weight" => args
                .guess
                .guess_weight
                .is_some()
                .then_some("--guess-weight"),
            "velocity-init" if args.guess.velocity_init.is_some() => Some("--velocity-init"),
            "velocity-init" => args.guess.no_velocity_init.then_some("--no-velocity-init"),
            "duals" => args.guess.cold_duals.then_some("--cold-duals"),
            _ => None,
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

/// One variant: the labels and settings of one value of every ablation axis.
#[derive(Debug, Clone)]
struct Variant {
    /// `guess-weight=0 velocity-init=off`, or empty without ablations.
    label: String,
    /// The settings to apply.
    settings: Vec<Setting>,
}

/// The cartesian product of the axes, the first axis outermost.
fn variants_of(axes: &[Ablation]) -> Vec<Variant> {
    let mut out = vec![Variant {
        label: String::new(),
        settings: Vec::new(),
    }];
    for axis in axes {
        let mut next = Vec::new();
        for v in &out {
            for (label, setting) in &axis.values {
                let mut settings = v.settings.clone();
                settings.push(*setting);
                let item = format!("{}={label}", axis.key);
                next.push(Variant {
                    label: if v.label.is_empty() {
                        item
                    } else {
                        format!("{} {item}", v.label)
                    },
                    settings,
                });
            }
        }
        out = next;
    }
    out
}

/// The plan options of a run: the shared flags, then the variant's settings.
fn options_of(args: &BenchArgs, model: ModelArg, variant: &Variant, trial: usize) -> PlanOptions {
    let mut opts = PlanOptions {
        model: model_of(model),
        seed: (trial > 0).then_some(trial as u64),
        max_iter: args.max_iter,
        guess_weight: args.guess.guess_weight,
        velocity_init: args.guess.velocity_init(),
        cold_duals: args.guess.cold_duals,
        safety: args.guess.safety(),
        ..PlanOptions::default()
    };
    for s in &variant.settings {
        match *s {
            Setting::GuessWeight(w) => opts.guess_weight = Some(w),
            Setting::TimeWeight(w) => opts.time_weight = Some(w),
            Setting::VelocityInit(v) => opts.velocity_init = v,
            Setting::ColdDuals(c) => opts.cold_duals = c,
        }
    }
    opts
}

/// One run of the benchmark.
struct Run {
    /// Trial index (0 = unperturbed guess, k = `--seed k`).
    trial: usize,
    /// The summary; `None` when the planner returned an error (reported on stderr).
    summary: Option<PlanSummary>,
}

impl Run {
    /// Solved or acceptable, and collision-free at the knots (the paper's success).
    fn is_success(&self) -> bool {
        self.summary.as_ref().is_some_and(|s| {
            is_solved(s) && !(s.min_clearance_knots_m <= 0.0) // NaN: no obstacle
        })
    }

    /// A success that is also collision-free over the continuous trajectory.
    fn is_continuous_success(&self) -> bool {
        self.is_success() && self.summary.as_ref().is_some_and(|s| s.collision_free)
    }

    /// Why the run is not a success, or not collision-free between the knots (`None`
    /// for a continuous success): the status, what is measured and its value.
    fn failure(&self) -> Option<Failure> {
        let failure = |status: &str, measure, value| {
            Some(Failure {
                status: status.to_string(),
                measure,
                value,
            })
        };
        match &self.summary {
            None => failure("error", Measure::Error, f64::NAN),
            Some(s) if !is_solved(s) => {
                failure(&s.status, Measure::Iterations, s.iterations as f64)
            }
            Some(s) if !self.is_success() => {
                failure(&s.status, Measure::KnotClearance, s.min_clearance_knots_m)
            }
            Some(s) if !s.collision_free => failure(
                &s.status,
                Measure::ContinuousClearance,
                s.min_clearance_continuous_m,
            ),
            Some(_) => None,
        }
    }
}

/// What a [`Failure`] reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Measure {
    /// The planner returned an error (reported on stderr).
    Error,
    /// Not solved: the iterations it stopped after.
    Iterations,
    /// Solved, but the smallest clearance at the knots (m) is ≤ 0.
    KnotClearance,
    /// A success whose smallest continuous clearance (m) is ≤ 0.
    ContinuousClearance,
}

/// Why a run is not a (continuous) success.
#[derive(Debug, Clone, PartialEq)]
struct Failure {
    status: String,
    measure: Measure,
    value: f64,
}

impl Failure {
    /// `what VALUE` of one run, or `what A … B` of several.
    fn describe(&self, lo: f64, hi: f64) -> String {
        let range = |digits: usize, unit: &str| {
            if lo == hi {
                format!("{lo:.digits$}{unit}")
            } else {
                format!("{lo:.digits$} … {hi:.digits$}{unit}")
            }
        };
        match self.measure {
            Measure::Error => format!("{} (see stderr)", self.status),
            Measure::Iterations => format!("{} after {} iterations", self.status, range(0, "")),
            Measure::KnotClearance => format!(
                "{} but collides at the knots (knot clearance {})",
                self.status,
                range(4, " m")
            ),
            Measure::ContinuousClearance => format!(
                "{}, collision-free at the knots, but collides between them (continuous \
                 clearance {})",
                self.status,
                range(4, " m")
            ),
        }
    }
}

/// Status `solved` or `acceptable`.
fn is_solved(s: &PlanSummary) -> bool {
    s.status == "solved" || s.status == "acceptable"
}

/// All runs of one scene × model × variant.
struct Row {
    scene: String,
    model: String,
    variant: String,
    runs: Vec<Run>,
}

impl Row {
    fn successes(&self) -> impl Iterator<Item = &PlanSummary> {
        self.runs
            .iter()
            .filter(|r| r.is_success())
            .filter_map(|r| r.summary.as_ref())
    }
    fn all(&self) -> impl Iterator<Item = &PlanSummary> {
        self.runs.iter().filter_map(|r| r.summary.as_ref())
    }
    fn success_count(&self) -> usize {
        self.runs.iter().filter(|r| r.is_success()).count()
    }
    fn continuous_success_count(&self) -> usize {
        self.runs
            .iter()
            .filter(|r| r.is_continuous_success())
            .count()
    }
    /// Mean T over the successful runs, s.
    fn mean_t(&self) -> Option<f64> {
        mean(self.successes().map(|s| s.duration_s))
    }
    fn mean_path(&self) -> Option<f64> {
        mean(self.successes().map(|s| s.path_length_m))
    }
    /// Mean iterations over all runs.
    fn mean_iterations(&self) -> Option<f64> {
        mean(self.all().map(|s| s.iterations as f64))
    }
    fn mean_time(&self) -> Option<f64> {
        mean(self.all().map(|s| s.solve_time_s))
    }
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
    if let Some(message) = invalid_value(args, &axes) {
        eprintln!("error: {message}");
        return EXIT_INVALID;
    }
    let mut scenes = Vec::new();
    for path in &args.scenes {
        match load_scene(path) {
            Ok(s) => scenes.push(s),
            Err(e) => {
                eprintln!("error: {e}");
                return EXIT_INVALID;
            }
        }
    }
    let models = if args.table == Some(1) {
        vec![ModelArg::Polyfly, ModelArg::Single, ModelArg::Agnostic]
    } else if args.model.is_empty() {
        vec![ModelArg::Polyfly]
    } else {
        args.model.clone()
    };
    let variants = variants_of(&axes);
    let total = scenes.len() * models.len() * variants.len() * args.trials;
    let progress = Progress::new(total as u64);
    let mut all_solved = true;
    let mut had_error = false;
    let mut rows: Vec<Row> = Vec::new();
    for (scene, path) in scenes.iter().zip(&args.scenes) {
        for &model in &models {
            for variant in &variants {
                let mut runs = Vec::with_capacity(args.trials);
                for trial in 0..args.trials {
                    let opts = options_of(args, model, variant, trial);
                    let what = format!(
                        "{} {}{}{} {}",
                        scene.name,
                        model_of(model).name(),
                        if variant.label.is_empty() { "" } else { " " },
                        variant.label,
                        trial_label(trial)
                    );
                    progress.start(&what);
                    let summary = match plan_with(scene, &opts, backend) {
                        Ok(p) => Some(PlanSummary::of(&p)),
                        // The same for every trial: a setup error, not a failed run.
                        Err(BackendError::Plan(e @ PlanError::InvalidOption { .. })) => {
                            progress.finish();
                            eprintln!("error: {e}");
                            return EXIT_INVALID;
                        }
                        Err(BackendError::Plan(PlanError::Guess(g))) => {
                            progress.finish();
                            eprintln!("error: {}: {g}", path.display());
                            return EXIT_INVALID;
                        }
                        Err(e) => {
                            progress.line(&format!("error: {what} ({}): {e}", backend.name()));
                            had_error = true;
                            None
                        }
                    };
                    let run = Run { trial, summary };
                    all_solved &= run
                        .summary
                        .as_ref()
                        .is_some_and(|s| s.status == "solved" || s.status == "acceptable");
                    if let Some(s) = &run.summary {
                        if args.json {
                            say!("{}", json_line(s, variant, trial, opts.seed));
                        }
                        progress.line(&format!(
                            "{what} ({}): {} in {:.2} s, {} iterations{}",
                            backend.name(),
                            s.status,
                            s.solve_time_s,
                            s.iterations,
                            if s.collision_free { "" } else { ", collides" }
                        ));
                    }
                    progress.advance();
                    runs.push(run);
                }
                rows.push(Row {
                    scene: scene.name.clone(),
                    model: model_of(model).name().to_string(),
                    variant: variant.label.clone(),
                    runs,
                });
            }
        }
    }
    progress.finish();
    let failures = listed_runs(&rows, |r| !r.is_success());
    let cutting = listed_runs(&rows, Run::is_success);
    if !args.json {
        print_table(&rows, &variants, args.markdown);
        let notes = summary_lines(&rows, &variants);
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
    if had_error {
        EXIT_OTHER
    } else if all_solved {
        EXIT_OK
    } else {
        EXIT_NOT_SOLVED
    }
}

/// The `plan --json` object, plus `variant`, `trial` and `seed` when ablations run
/// (without them the object keeps exactly the `plan --json` keys).
fn json_line(s: &PlanSummary, variant: &Variant, trial: usize, seed: Option<u64>) -> String {
    let line = s.to_json_line();
    if variant.label.is_empty() {
        return line;
    }
    // Appended to the object so that the `plan --json` keys keep their order.
    match (
        line.strip_suffix('}'),
        serde_json::to_string(&variant.label),
    ) {
        (Some(head), Ok(label)) => {
            let seed = seed.map_or("null".to_string(), |s| s.to_string());
            format!("{head},\"variant\":{label},\"trial\":{trial},\"seed\":{seed}}}")
        }
        _ => line,
    }
}

/// The progress bar on stderr (hidden when stderr is not a terminal; then each run
/// gets a plain line on stderr instead, for logs).
struct Progress {
    bar: ProgressBar,
    terminal: bool,
    /// Number of runs in all (the hidden bar does not keep it).
    total: u64,
    /// Runs finished so far.
    done: std::cell::Cell<u64>,
}

impl Progress {
    fn new(total: u64) -> Self {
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
            done: std::cell::Cell::new(0),
        }
    }
    fn start(&self, what: &str) {
        self.bar.set_message(what.to_string());
    }
    fn line(&self, text: &str) {
        let text = format!("[{}/{}] {text}", self.done.get() + 1, self.total);
        if self.terminal {
            self.bar.println(text);
        } else {
            eprintln!("{text}");
        }
    }
    fn advance(&self) {
        self.done.set(self.done.get() + 1);
        self.bar.inc(1);
    }
    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// `trial 0 (unperturbed)` or `trial k (--seed k)`.
fn trial_label(trial: usize) -> String {
    if trial == 0 {
        "trial 0 (unperturbed)".to_string()
    } else {
        format!("trial {trial} (--seed {trial})")
    }
}

fn mean(values: impl Iterator<Item = f64>) -> Option<f64> {
    let (sum, n) = values
        .filter(|x| x.is_finite())
        .fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    (n > 0).then(|| sum / n as f64)
}

/// The runs that `keep` selects and that are not continuous successes: one line per
/// run (`scene model [variant] trial k (...): why`), and grouped per scene × model ×
/// variant and kind of failure (`scene model [variant]: trials 0, 3 (2/10): why, range`).
fn listed_runs(rows: &[Row], keep: impl Fn(&Run) -> bool) -> (Vec<String>, Vec<String>) {
    let mut each = Vec::new();
    let mut grouped = Vec::new();
    for row in rows {
        let name = format!(
            "{} {}{}{}",
            row.scene,
            row.model,
            if row.variant.is_empty() { "" } else { " " },
            row.variant
        );
        let mut groups: Vec<(Failure, Vec<usize>, Vec<f64>)> = Vec::new();
        for run in row.runs.iter().filter(|r| keep(r)) {
            let Some(f) = run.failure() else { continue };
            each.push(format!(
                "{name} {}: {}",
                trial_label(run.trial),
                f.describe(f.value, f.value)
            ));
            let same = |g: &&mut (Failure, Vec<usize>, Vec<f64>)| {
                g.0.status == f.status && g.0.measure == f.measure
            };
            match groups.iter_mut().find(same) {
                Some(g) => {
                    g.1.push(run.trial);
                    g.2.push(f.value);
                }
                None => groups.push((f.clone(), vec![run.trial], vec![f.value])),
            }
        }
        for (f, trials, values) in groups {
            let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let which = if trials.len() == row.runs.len() && trials.len() > 1 {
                format!("all {} trials", trials.len())
            } else {
                let list: Vec<String> = trials.iter().map(|t| t.to_string()).collect();
                format!(
                    "trial{} {} ({}/{})",
                    if trials.len() == 1 { "" } else { "s" },
                    list.join(", "),
                    trials.len(),
                    row.runs.len()
                )
            };
            grouped.push(format!("{name}: {which}: {}", f.describe(lo, hi)));
        }
    }
    (each, grouped)
}

/// Prints the runs: grouped to stdout as a Markdown list under `title (K):` (or
/// `title: none.`), or one per run to stderr.
fn print_runs(title: &str, runs: &(Vec<String>, Vec<String>), markdown: bool) {
    let (each, grouped) = runs;
    if markdown {
        say!();
        if each.is_empty() {
            say!("{title}: none.");
        } else {
            say!(
                "{title} ({}), by scene, model and variant (trial k = `--seed k`, trial 0 \
                 the unperturbed guess):",
                each.len()
            );
            say!();
            for f in grouped {
                say!("- {f}");
            }
        }
    } else if !each.is_empty() {
        eprintln!("{} ({}):", title.to_lowercase(), each.len());
        for f in each {
            eprintln!("  {f}");
        }
    }
}

/// The reference row of `row` for the "% T improvement" of PolyFly over `model`: the
/// same scene and variant with that model.
fn find<'a>(rows: &'a [Row], scene: &str, model: &str, variant: &str) -> Option<&'a Row> {
    rows.iter()
        .find(|r| r.scene == scene && r.model == model && r.variant == variant)
}

/// (T_other − T_polyfly) / T_other in %: positive when PolyFly is faster.
fn improvement(polyfly: &Row, other: &Row) -> Option<f64> {
    let (p, o) = (polyfly.mean_t()?, other.mean_t()?);
    Some(100.0 * (o - p) / o)
}

/// (iterations of `row` − iterations of `reference`) / iterations of `reference` in %.
fn iteration_change(row: &Row, reference: &Row) -> Option<f64> {
    let (a, b) = (row.mean_iterations()?, reference.mean_iterations()?);
    (b > 0.0).then(|| 100.0 * (a - b) / b)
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

/// The models present, in first-seen order.
fn models_of(rows: &[Row]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for r in rows {
        if !out.contains(&r.model) {
            out.push(r.model.clone());
        }
    }
    out
}

fn print_table(rows: &[Row], variants: &[Variant], markdown: bool) {
    let models = models_of(rows);
    let others: Vec<&String> = if models.iter().any(|m| m == "polyfly") {
        models.iter().filter(|m| *m != "polyfly").collect()
    } else {
        Vec::new()
    };
    let ablation = variants.len() > 1 || variants.iter().any(|v| !v.label.is_empty());
    let reference = variants.last().map(|v| v.label.clone()).unwrap_or_default();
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
    if ablation && variants.len() > 1 {
        header.push(format!("% iters vs {reference}"));
    }
    let mut table = vec![header];
    for row in rows {
        let mut line = vec![row.scene.clone(), row.model.clone()];
        if ablation {
            line.push(row.variant.clone());
        }
        line.push(format!("{}/{}", row.success_count(), row.runs.len()));
        line.push(format!(
            "{}/{}",
            row.continuous_success_count(),
            row.runs.len()
        ));
        line.push(fmt(row.mean_t(), 3));
        line.push(fmt(row.mean_path(), 3));
        line.push(fmt(row.mean_time(), 2));
        line.push(fmt(row.mean_iterations(), 0));
        for m in &others {
            line.push(if row.model == "polyfly" {
                signed(find(rows, &row.scene, m, &row.variant).and_then(|o| improvement(row, o)))
            } else {
                String::new()
            });
        }
        if ablation && variants.len() > 1 {
            line.push(if row.variant == reference {
                "ref".into()
            } else {
                signed(
                    find(rows, &row.scene, &row.model, &reference)
                        .and_then(|r| iteration_change(row, r)),
                )
            });
        }
        table.push(line);
    }
    let columns = table[0].len();
    let widths: Vec<usize> = (0..columns)
        .map(|c| {
            table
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
    for (i, line) in table.iter().enumerate() {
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
fn summary_lines(rows: &[Row], variants: &[Variant]) -> Vec<String> {
    let mut out = Vec::new();
    let models = models_of(rows);
    let mut scenes: Vec<&String> = Vec::new();
    for r in rows {
        if !scenes.contains(&&r.scene) {
            scenes.push(&r.scene);
        }
    }
    if models.iter().any(|m| m == "polyfly") {
        for other in models.iter().filter(|m| *m != "polyfly") {
            for v in variants {
                let mut both = 0;
                let mut not_slower = 0;
                let mut gains = Vec::new();
                let mut slower = Vec::new();
                for scene in &scenes {
                    let (Some(p), Some(o)) = (
                        find(rows, scene, "polyfly", &v.label),
                        find(rows, scene, other, &v.label),
                    ) else {
                        continue;
                    };
                    if let Some(g) = improvement(p, o) {
                        both += 1;
                        gains.push(g);
                        if p.mean_t() <= o.mean_t() {
                            not_slower += 1;
                        } else {
                            slower.push(format!("{scene} ({g:+.2} %)"));
                        }
                    }
                }
                out.push(format!(
                    "{}T polyfly <= T {other} on {not_slower} of the {both} scenes where both \
                     succeed; mean % T improvement {}{}",
                    prefix(v),
                    signed(mean(gains.into_iter())),
                    if slower.is_empty() {
                        String::new()
                    } else {
                        format!("; slower on {}", slower.join(", "))
                    }
                ));
            }
        }
    }
    let ablation = variants.iter().any(|v| !v.label.is_empty());
    if !ablation {
        return out;
    }
    for model in &models {
        for v in variants {
            let mine = || {
                rows.iter()
                    .filter(|r| &r.model == model && r.variant == v.label)
            };
            let list = |items: Vec<String>| {
                if items.is_empty() {
                    "none".to_string()
                } else {
                    items.join(", ")
                }
            };
            let failing: Vec<String> = mine()
                .filter(|r| r.success_count() < r.runs.len())
                .map(|r| format!("{} ({}/{})", r.scene, r.success_count(), r.runs.len()))
                .collect();
            let cutting: Vec<String> = mine()
                .filter(|r| r.continuous_success_count() < r.success_count())
                .map(|r| {
                    let k = r.success_count() - r.continuous_success_count();
                    format!("{} ({k}/{})", r.scene, r.runs.len())
                })
                .collect();
            out.push(format!(
                "{model} {}: scenes not solved in every trial: {}; successes that collide \
                 between the knots: {}",
                v.label,
                list(failing),
                list(cutting)
            ));
        }
        let Some(reference) = variants.last() else {
            continue;
        };
        for v in &variants[..variants.len() - 1] {
            let mut all = Vec::new();
            let mut solved = Vec::new();
            for scene in &scenes {
                let (Some(a), Some(b)) = (
                    find(rows, scene, model, &v.label),
                    find(rows, scene, model, &reference.label),
                ) else {
                    continue;
                };
                if let Some(c) = iteration_change(a, b) {
                    all.push(c);
                    if a.success_count() == a.runs.len() && b.success_count() == b.runs.len() {
                        solved.push(c);
                    }
                }
            }
            out.push(format!(
                "{model} {} against {}: mean % change in iterations {} over {} scenes \
                 (all runs), {} over the {} scenes both solve in every trial",
                v.label,
                reference.label,
                signed(mean(all.iter().copied())),
                all.len(),
                signed(mean(solved.iter().copied())),
                solved.len()
            ));
        }
    }
    out
}

/// `variant: ` when the variant has a label.
fn prefix(v: &Variant) -> String {
    if v.label.is_empty() {
        String::new()
    } else {
        format!("{}: ", v.label)
    }
}

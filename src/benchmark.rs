//! The benchmark of `polyfly bench` as library calls, shared by the command line and
//! the Python package (`python/`, its Ray sweep): the flags as a [`BenchRequest`]
//! that checks them and builds the [`BenchConfig`], the planner of one run
//! ([`plan_run`]), and the renderings of the results — the `--json` line of a run
//! ([`json_line`]), the table ([`table_lines`]), the direction summaries
//! ([`summary_lines`]) and the lists of failed runs ([`run_list_lines`]).

use std::path::PathBuf;

use polyfly_planner::bench::{
    run_one, Ablation, AblationKey, BenchConfig, BenchError, BenchScene, BenchTable, Failure,
    FailureKind, RunError, RunList, RunOutcome, RunRecord, RunSlot, Variant, TABLE_1_MODELS,
    TABLE_2_ABLATION, TABLE_3_ABLATION,
};
use polyfly_planner::nlp::RobotModel;
use polyfly_planner::plan::{Plan, PlanOptions};
use polyfly_planner::scene::{load_scene, parse_scene, Safety, Scene, SceneSource, VelocityInit};

use crate::backend::{plan_with, BackendError, SolverBackend};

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
        }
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
        axes.iter().find_map(|a| {
            a.invalid_value()
                .map(|v| format!("--ablation {v}: must be a finite number >= 0"))
        })
    }

    /// Checks the flags, loads the scenes and builds the configuration: the flags'
    /// contradictions first (usage), then the values, then the scenes (invalid).
    pub fn config(&self) -> Result<BenchConfig, BenchSetupError> {
        let axes = self.axes()?;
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
        let models = if self.table == Some(1) {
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
                ..PlanOptions::default()
            },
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

/// Plans the run `slot` of `config` with `backend` ([`run_one`] with [`plan_run`]).
pub fn run_slot(
    config: &BenchConfig,
    slot: &RunSlot,
    backend: SolverBackend,
) -> Result<RunRecord, BenchError> {
    run_one(config, slot, |scene, opts| plan_run(scene, opts, backend))
}

/// The `plan --json` object, plus `variant`, `trial` and `seed` when ablations run
/// (without them the object keeps exactly the `plan --json` keys); `None` for a run
/// whose planner returned an error.
pub fn json_line(record: &RunRecord) -> Option<String> {
    let line = record.plan_summary()?.to_json_line();
    let id = &record.id;
    if id.variant.is_empty() {
        return Some(line);
    }
    // Appended to the object so that the `plan --json` keys keep their order.
    Some(
        match (line.strip_suffix('}'), serde_json::to_string(&id.variant)) {
            (Some(head), Ok(label)) => {
                let seed = id.seed().map_or("null".to_string(), |s| s.to_string());
                format!(
                    "{head},\"variant\":{label},\"trial\":{},\"seed\":{seed}}}",
                    id.trial
                )
            }
            _ => line,
        },
    )
}

/// `scene model[ variant]`.
pub fn row_name(scene: &str, model: RobotModel, variant: &str) -> String {
    format!(
        "{scene} {}{}{variant}",
        model.name(),
        if variant.is_empty() { "" } else { " " }
    )
}

/// `trial 0 (unperturbed)` or `trial k (--seed k)`.
pub fn trial_label(trial: usize) -> String {
    if trial == 0 {
        "trial 0 (unperturbed)".to_string()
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
                    row_name(&g.scene, g.model, &g.variant),
                    describe(&failure, g.min_value, g.max_value)
                ));
            }
        }
    } else if !list.runs.is_empty() {
        out.push(format!("{} ({}):", title.to_lowercase(), list.runs.len()));
        for r in &list.runs {
            out.push(format!(
                "  {} {}: {}",
                row_name(&r.id.scene, r.id.model, &r.id.variant),
                trial_label(r.id.trial),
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

/// The lines of the table, one per scene × model × variant after the header, aligned
/// (text) or as Markdown.
pub fn table_lines(table: &BenchTable, markdown: bool) -> Vec<String> {
    let mut out = Vec::new();
    let others = table.compared_models();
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
    if let Some(r) = reference {
        header.push(format!("% iters vs {r}"));
    }
    let mut lines = vec![header];
    for row in &table.rows {
        let mut line = vec![row.scene.clone(), row.model.name().to_string()];
        if ablation {
            line.push(row.variant.clone());
        }
        line.push(format!("{}/{}", row.successes, row.runs.len()));
        line.push(format!("{}/{}", row.continuous_successes, row.runs.len()));
        line.push(fmt(row.mean_duration_s, 3));
        line.push(fmt(row.mean_path_length_m, 3));
        line.push(fmt(row.mean_solve_time_s, 2));
        line.push(fmt(row.mean_iterations, 0));
        for m in &others {
            line.push(if row.model == RobotModel::PolyFly {
                signed(table.t_improvement_of(row, *m))
            } else {
                String::new()
            });
        }
        if let Some(r) = reference {
            line.push(if row.variant == r {
                "ref".into()
            } else {
                signed(table.iteration_change_of(row))
            });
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

/// The direction summaries under the table: PolyFly's T against each other model
/// (Table I), per variant the scenes that do not always succeed (Table II), and the
/// mean change in iterations of each variant against the last one (Table III).
pub fn summary_lines(table: &BenchTable) -> Vec<String> {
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

/// The line `polyfly bench` writes on stderr when a run ends (after `[k/n] `):
/// `scene model [variant] trial k (...) (solver): status in X s, I iterations`, or the
/// planner's error.
pub fn progress_text(record: &RunRecord, backend: SolverBackend) -> String {
    let what = format!(
        "{} {}",
        row_name(&record.id.scene, record.id.model, &record.id.variant),
        trial_label(record.id.trial)
    );
    let solver = backend.name();
    match &record.outcome {
        RunOutcome::Error(e) => format!("error: {what} ({solver}): {e}"),
        RunOutcome::Planned(m) => format!(
            "{what} ({solver}): {} in {:.2} s, {} iterations{}",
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
}

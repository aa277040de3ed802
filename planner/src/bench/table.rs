//! The aggregation of a benchmark's runs into the paper's tables: per scene × model ×
//! variant the success ratios and the means (Table I), PolyFly's % T improvement over
//! the other models, the change in iterations of each variant against the reference
//! (Tables II and III), the direction summaries and the lists of failed runs.

use crate::nlp::RobotModel;

use super::record::{Failure, FailureKind, PlannerId, RunId, RunRecord};
use super::tracking::TrackingAggregate;

/// Mean of the finite values (`None` when there is none).
pub fn mean(values: impl IntoIterator<Item = f64>) -> Option<f64> {
    let (sum, n) = values
        .into_iter()
        .filter(|x| x.is_finite())
        .fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    (n > 0).then(|| sum / n as f64)
}

/// All runs of one scene × model × variant and their aggregates.
#[derive(Debug, Clone, PartialEq)]
pub struct RowAggregate {
    /// Scene name.
    pub scene: String,
    /// Robot model.
    pub model: RobotModel,
    /// Variant label (empty without ablations).
    pub variant: String,
    /// The runs, in trial order.
    pub runs: Vec<RunRecord>,
    /// Runs that are a success (solved and collision-free at the knots).
    pub successes: usize,
    /// Successes that are also collision-free between the knots.
    pub continuous_successes: usize,
    /// Mean T over the successful runs, s.
    pub mean_duration_s: Option<f64>,
    /// Mean path length over the successful runs, m.
    pub mean_path_length_m: Option<f64>,
    /// Mean wall time of the plan call over all runs that planned, s.
    pub mean_solve_time_s: Option<f64>,
    /// Mean iterations over all runs that planned.
    pub mean_iterations: Option<f64>,
    /// The planner of the runs (PolyFly's unless [`RowAggregate::with_planner`]).
    pub planner: PlannerId,
    /// The tracking columns over the runs flown by `bench --simulate` (`None`
    /// without a flight).
    pub tracking: Option<TrackingAggregate>,
}

impl RowAggregate {
    /// Aggregates the runs of one scene × model × variant.
    pub fn new(
        scene: impl Into<String>,
        model: RobotModel,
        variant: impl Into<String>,
        runs: Vec<RunRecord>,
    ) -> Self {
        let ok = || {
            runs.iter()
                .filter(|r| r.is_success())
                .filter_map(|r| r.metrics())
        };
        let all = || runs.iter().filter_map(|r| r.metrics());
        RowAggregate {
            successes: runs.iter().filter(|r| r.is_success()).count(),
            continuous_successes: runs.iter().filter(|r| r.is_continuous_success()).count(),
            mean_duration_s: mean(ok().map(|m| m.duration_s)),
            mean_path_length_m: mean(ok().map(|m| m.path_length_m)),
            mean_solve_time_s: mean(all().map(|m| m.solve_time_s)),
            mean_iterations: mean(all().map(|m| m.iterations as f64)),
            planner: PlannerId::polyfly(),
            tracking: TrackingAggregate::of(&runs),
            scene: scene.into(),
            model,
            variant: variant.into(),
            runs,
        }
    }

    /// The same row, made by `planner`.
    pub fn with_planner(mut self, planner: PlannerId) -> Self {
        self.planner = planner;
        self
    }

    /// `model` for PolyFly's rows, the planner's label (`autotrans published`) for a
    /// baseline's: the model column of the table.
    pub fn model_label(&self) -> String {
        if self.planner.is_polyfly() {
            self.model.name().to_string()
        } else {
            self.planner.label()
        }
    }

    /// Successes / runs (0 without runs).
    pub fn success_ratio(&self) -> f64 {
        if self.runs.is_empty() {
            0.0
        } else {
            self.successes as f64 / self.runs.len() as f64
        }
    }

    /// Every run a success.
    pub fn always_succeeds(&self) -> bool {
        self.successes == self.runs.len()
    }
}

/// (T_other − T_polyfly) / T_other × 100 of the mean T over the successes: positive
/// when PolyFly is faster; `None` when either row has no success.
pub fn t_improvement(polyfly: &RowAggregate, other: &RowAggregate) -> Option<f64> {
    let (p, o) = (polyfly.mean_duration_s?, other.mean_duration_s?);
    Some(100.0 * (o - p) / o)
}

/// (iters − iters_reference) / iters_reference × 100 of the mean iterations; `None`
/// without iterations on either side.
pub fn iteration_change(row: &RowAggregate, reference: &RowAggregate) -> Option<f64> {
    let (a, b) = (row.mean_iterations?, reference.mean_iterations?);
    (b > 0.0).then(|| 100.0 * (a - b) / b)
}

/// A scene and a count of its runs (`scene (count/runs)` in the summaries).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SceneCount {
    /// Scene name.
    pub scene: String,
    /// The count.
    pub count: usize,
    /// The runs of the scene's row.
    pub runs: usize,
}

/// PolyFly's T against another model or planner (`other`), over the scenes where both
/// succeed, for one of PolyFly's variants: the direction summaries of Table I.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeComparison<O> {
    /// The other model ([`ModelComparison`]) or baseline planner ([`BaselineComparison`]).
    pub other: O,
    /// PolyFly's variant label.
    pub variant: String,
    /// Per scene where both succeed, in scene order: the scene and the % T improvement.
    pub improvements: Vec<(String, f64)>,
    /// How many of those scenes have T_polyfly ≤ T_other.
    pub not_slower: usize,
    /// The others, where PolyFly is slower: the scene and the % T improvement.
    pub slower: Vec<(String, f64)>,
}

impl<O> TimeComparison<O> {
    /// The comparison with `other` for PolyFly's `variant` from, per scene in order, the
    /// scene, PolyFly's row and the other's row (a scene counts where both rows exist
    /// and both have a mean T).
    fn over<'a>(
        other: O,
        variant: &str,
        rows: impl Iterator<Item = (&'a str, Option<&'a RowAggregate>, Option<&'a RowAggregate>)>,
    ) -> Self {
        let mut c = TimeComparison {
            other,
            variant: variant.to_string(),
            improvements: Vec::new(),
            not_slower: 0,
            slower: Vec::new(),
        };
        for (scene, polyfly, theirs) in rows {
            let (Some(p), Some(o)) = (polyfly, theirs) else {
                continue;
            };
            if let Some(g) = t_improvement(p, o) {
                if p.mean_duration_s <= o.mean_duration_s {
                    c.not_slower += 1;
                } else {
                    c.slower.push((scene.to_string(), g));
                }
                c.improvements.push((scene.to_string(), g));
            }
        }
        c
    }

    /// The mean % T improvement over the scenes where both succeed.
    pub fn mean_improvement(&self) -> Option<f64> {
        mean(self.improvements.iter().map(|(_, g)| *g))
    }
}

/// PolyFly's T against another robot model (PolySingle, the orientation-agnostic
/// ablation).
pub type ModelComparison = TimeComparison<RobotModel>;

/// PolyFly's T (model `polyfly`) against a baseline planner (AutoTrans).
pub type BaselineComparison = TimeComparison<PlannerId>;

/// Per model and variant: the scenes not solved in every trial and the scenes with
/// successes that collide between the knots (Table II's direction summary).
#[derive(Debug, Clone, PartialEq)]
pub struct VariantSummary {
    /// The variant label.
    pub variant: String,
    /// Scenes with fewer successes than runs (count = successes).
    pub not_always_solved: Vec<SceneCount>,
    /// Scenes with successes that collide between the knots (count = such runs).
    pub colliding_between_knots: Vec<SceneCount>,
}

/// The % change in mean iterations of a variant against the reference (the last
/// variant), per scene (Table III's direction summary).
#[derive(Debug, Clone, PartialEq)]
pub struct VariantComparison {
    /// The variant label.
    pub variant: String,
    /// The reference variant label.
    pub reference: String,
    /// The % change on every scene where both have iterations.
    pub all_runs: Vec<f64>,
    /// The % change on the scenes both variants solve in every trial.
    pub always_solved: Vec<f64>,
}

impl VariantComparison {
    /// Mean % change over [`VariantComparison::all_runs`].
    pub fn mean_all_runs(&self) -> Option<f64> {
        mean(self.all_runs.iter().copied())
    }
    /// Mean % change over [`VariantComparison::always_solved`].
    pub fn mean_always_solved(&self) -> Option<f64> {
        mean(self.always_solved.iter().copied())
    }
}

/// The variant summaries of one model: one [`VariantSummary`] per variant, then one
/// [`VariantComparison`] per variant but the reference.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelVariantReport {
    /// The model.
    pub model: RobotModel,
    /// Per variant.
    pub summaries: Vec<VariantSummary>,
    /// Per variant but the last, against the last.
    pub comparisons: Vec<VariantComparison>,
}

/// One listed run: which run and why.
#[derive(Debug, Clone, PartialEq)]
pub struct ListedRun {
    /// Which run.
    pub id: RunId,
    /// Why it is listed.
    pub failure: Failure,
}

/// The listed runs of one scene × model × variant with the same status and kind of
/// failure.
#[derive(Debug, Clone, PartialEq)]
pub struct FailureGroup {
    /// Scene name.
    pub scene: String,
    /// The planner.
    pub planner: PlannerId,
    /// Robot model.
    pub model: RobotModel,
    /// Variant label.
    pub variant: String,
    /// The status (`None`: planner errors).
    pub status: Option<crate::plan::PlanStatus>,
    /// What is measured.
    pub kind: FailureKind,
    /// The trials, in order.
    pub trials: Vec<usize>,
    /// The runs of the row (the `N` of `k/N`).
    pub row_runs: usize,
    /// Smallest measured value (NaN-free; +∞ when none).
    pub min_value: f64,
    /// Largest measured value (−∞ when none).
    pub max_value: f64,
}

/// A list of runs, one entry per run and grouped per row and kind of failure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunList {
    /// One entry per run, in run order.
    pub runs: Vec<ListedRun>,
    /// Grouped per scene × model × variant, then status and kind, first seen first.
    pub groups: Vec<FailureGroup>,
}

impl RunList {
    /// The runs of `rows` that `keep` selects and that are not continuous successes.
    fn of<'a>(
        rows: impl IntoIterator<Item = &'a RowAggregate>,
        keep: impl Fn(&RunRecord) -> bool,
    ) -> Self {
        let mut list = RunList::default();
        for row in rows {
            let first_group = list.groups.len();
            for run in row.runs.iter().filter(|r| keep(r)) {
                let Some(f) = run.failure() else { continue };
                list.runs.push(ListedRun {
                    id: run.id.clone(),
                    failure: f,
                });
                let same = |g: &&mut FailureGroup| g.status == f.status && g.kind == f.kind;
                match list.groups[first_group..].iter_mut().find(same) {
                    Some(g) => {
                        g.trials.push(run.id.trial);
                        g.min_value = g.min_value.min(f.value);
                        g.max_value = g.max_value.max(f.value);
                    }
                    None => list.groups.push(FailureGroup {
                        scene: row.scene.clone(),
                        planner: row.planner.clone(),
                        model: row.model,
                        variant: row.variant.clone(),
                        status: f.status,
                        kind: f.kind,
                        trials: vec![run.id.trial],
                        row_runs: row.runs.len(),
                        min_value: f64::INFINITY.min(f.value),
                        max_value: f64::NEG_INFINITY.max(f.value),
                    }),
                }
            }
        }
        list
    }
}

/// A benchmark's table: the rows in run order and everything the paper's tables and
/// their summaries are computed from.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchTable {
    /// One row per scene × model × variant of PolyFly's planner, in run order.
    pub rows: Vec<RowAggregate>,
    /// The variant labels in run order (the last one is the reference).
    pub variants: Vec<String>,
    /// One row per scene × baseline planner (AutoTrans), in run order (empty
    /// without baselines).
    pub baseline_rows: Vec<RowAggregate>,
    /// The successes were to be flown (`bench --simulate`): the table has the
    /// tracking columns even if nothing was flown.
    pub simulate: bool,
}

impl BenchTable {
    /// The table of these rows; `variants` are the labels in run order (one empty label
    /// without ablations).
    pub fn new(rows: Vec<RowAggregate>, variants: Vec<String>) -> Self {
        BenchTable {
            rows,
            variants,
            baseline_rows: Vec::new(),
            simulate: false,
        }
    }

    /// The same table, its successes flown (`simulate`) or not.
    pub fn with_simulation(mut self, simulate: bool) -> Self {
        self.simulate = simulate;
        self
    }

    /// The same table with the rows of the baseline planners.
    pub fn with_baselines(mut self, baseline_rows: Vec<RowAggregate>) -> Self {
        self.baseline_rows = baseline_rows;
        self
    }

    /// The baseline planners in first-seen order.
    pub fn baselines(&self) -> Vec<PlannerId> {
        let mut out: Vec<PlannerId> = Vec::new();
        for r in &self.baseline_rows {
            if !out.contains(&r.planner) {
                out.push(r.planner.clone());
            }
        }
        out
    }

    /// The baselines PolyFly's T is compared with: every baseline when PolyFly's
    /// model `polyfly` ran, none otherwise.
    pub fn compared_baselines(&self) -> Vec<PlannerId> {
        if self.models().contains(&RobotModel::PolyFly) {
            self.baselines()
        } else {
            Vec::new()
        }
    }

    /// The row of a scene × baseline planner.
    pub fn baseline_row(&self, scene: &str, baseline: &PlannerId) -> Option<&RowAggregate> {
        self.baseline_rows
            .iter()
            .find(|r| r.scene == scene && &r.planner == baseline)
    }

    /// The % T improvement of a PolyFly row (model `polyfly`, any variant) over a
    /// baseline planner on the same scene (`None` for another row, or without a
    /// success on either side).
    pub fn t_improvement_over(&self, row: &RowAggregate, baseline: &PlannerId) -> Option<f64> {
        if row.model != RobotModel::PolyFly || !row.planner.is_polyfly() {
            return None;
        }
        t_improvement(row, self.baseline_row(&row.scene, baseline)?)
    }

    /// PolyFly (model `polyfly`) against each baseline planner, per variant (baseline
    /// outermost; none when PolyFly's model `polyfly` did not run).
    pub fn baseline_comparisons(&self) -> Vec<BaselineComparison> {
        let scenes = self.scenes();
        let mut out = Vec::new();
        for baseline in self.compared_baselines() {
            for v in &self.variants {
                let pairs = scenes.iter().map(|scene| {
                    (
                        *scene,
                        self.row(scene, RobotModel::PolyFly, v),
                        self.baseline_row(scene, &baseline),
                    )
                });
                out.push(TimeComparison::over(baseline.clone(), v, pairs));
            }
        }
        out
    }

    /// Every row: PolyFly's, then the baselines'.
    pub fn all_rows(&self) -> impl Iterator<Item = &RowAggregate> {
        self.rows.iter().chain(&self.baseline_rows)
    }

    /// Whether the runs were simulated (`bench --simulate`: [`BenchTable::simulate`],
    /// or some run was flown).
    pub fn simulated(&self) -> bool {
        self.simulate || self.all_rows().any(|r| r.tracking.is_some())
    }

    /// Whether the variants are an ablation (more than one, or a labelled one).
    pub fn is_ablation(&self) -> bool {
        self.variants.len() > 1 || self.variants.iter().any(|v| !v.is_empty())
    }

    /// The reference variant (the last), when there are several.
    pub fn reference(&self) -> Option<&str> {
        (self.variants.len() > 1)
            .then(|| self.variants.last().map(String::as_str))
            .flatten()
    }

    /// The scenes in first-seen order (PolyFly's rows, then the baselines').
    pub fn scenes(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for r in self.all_rows() {
            if !out.contains(&r.scene.as_str()) {
                out.push(&r.scene);
            }
        }
        out
    }

    /// The models in first-seen order.
    pub fn models(&self) -> Vec<RobotModel> {
        let mut out = Vec::new();
        for r in &self.rows {
            if !out.contains(&r.model) {
                out.push(r.model);
            }
        }
        out
    }

    /// The models PolyFly's T is compared with: every other model when PolyFly ran,
    /// none otherwise.
    pub fn compared_models(&self) -> Vec<RobotModel> {
        let models = self.models();
        if models.contains(&RobotModel::PolyFly) {
            models
                .into_iter()
                .filter(|m| *m != RobotModel::PolyFly)
                .collect()
        } else {
            Vec::new()
        }
    }

    /// The row of a scene × model × variant.
    pub fn row(&self, scene: &str, model: RobotModel, variant: &str) -> Option<&RowAggregate> {
        self.rows
            .iter()
            .find(|r| r.scene == scene && r.model == model && r.variant == variant)
    }

    /// The % T improvement of a PolyFly row over `other` on the same scene and variant
    /// (`None` for another model's row, or without a success on either side).
    pub fn t_improvement_of(&self, row: &RowAggregate, other: RobotModel) -> Option<f64> {
        if row.model != RobotModel::PolyFly {
            return None;
        }
        let o = self.row(&row.scene, other, &row.variant)?;
        t_improvement(row, o)
    }

    /// The % change in iterations of a row against the reference variant's row of the
    /// same scene and model (`None` without a reference or for the reference itself).
    pub fn iteration_change_of(&self, row: &RowAggregate) -> Option<f64> {
        let reference = self.reference()?;
        if row.variant == reference {
            return None;
        }
        iteration_change(row, self.row(&row.scene, row.model, reference)?)
    }

    /// PolyFly against each other model, per variant (other model outermost).
    pub fn model_comparisons(&self) -> Vec<ModelComparison> {
        let scenes = self.scenes();
        let mut out = Vec::new();
        for other in self.compared_models() {
            for v in &self.variants {
                let pairs = scenes.iter().map(|scene| {
                    (
                        *scene,
                        self.row(scene, RobotModel::PolyFly, v),
                        self.row(scene, other, v),
                    )
                });
                out.push(TimeComparison::over(other, v, pairs));
            }
        }
        out
    }

    /// Per model, the variant summaries and comparisons (empty without ablations).
    pub fn variant_reports(&self) -> Vec<ModelVariantReport> {
        if !self.variants.iter().any(|v| !v.is_empty()) {
            return Vec::new();
        }
        let scenes = self.scenes();
        let mut out = Vec::new();
        for model in self.models() {
            let summaries = self
                .variants
                .iter()
                .map(|v| {
                    let mine = || {
                        self.rows
                            .iter()
                            .filter(move |r| r.model == model && &r.variant == v)
                    };
                    VariantSummary {
                        variant: v.clone(),
                        not_always_solved: mine()
                            .filter(|r| r.successes < r.runs.len())
                            .map(|r| SceneCount {
                                scene: r.scene.clone(),
                                count: r.successes,
                                runs: r.runs.len(),
                            })
                            .collect(),
                        colliding_between_knots: mine()
                            .filter(|r| r.continuous_successes < r.successes)
                            .map(|r| SceneCount {
                                scene: r.scene.clone(),
                                count: r.successes - r.continuous_successes,
                                runs: r.runs.len(),
                            })
                            .collect(),
                    }
                })
                .collect();
            let mut comparisons = Vec::new();
            if let Some((reference, others)) = self.variants.split_last() {
                for v in others {
                    let mut c = VariantComparison {
                        variant: v.clone(),
                        reference: reference.clone(),
                        all_runs: Vec::new(),
                        always_solved: Vec::new(),
                    };
                    for scene in &scenes {
                        let (Some(a), Some(b)) =
                            (self.row(scene, model, v), self.row(scene, model, reference))
                        else {
                            continue;
                        };
                        if let Some(change) = iteration_change(a, b) {
                            c.all_runs.push(change);
                            if a.always_succeeds() && b.always_succeeds() {
                                c.always_solved.push(change);
                            }
                        }
                    }
                    comparisons.push(c);
                }
            }
            out.push(ModelVariantReport {
                model,
                summaries,
                comparisons,
            });
        }
        out
    }

    /// The runs that are not a success.
    pub fn failed_runs(&self) -> RunList {
        RunList::of(self.all_rows(), |r| !r.is_success())
    }

    /// The successes that collide between the knots.
    pub fn colliding_successes(&self) -> RunList {
        RunList::of(self.all_rows(), RunRecord::is_success)
    }

    /// Every run solved or acceptable (the baselines' too).
    pub fn all_solved(&self) -> bool {
        self.all_rows()
            .flat_map(|r| &r.runs)
            .all(RunRecord::is_solved)
    }

    /// Some run could not start (the planner returned an error).
    pub fn had_error(&self) -> bool {
        self.all_rows()
            .flat_map(|r| &r.runs)
            .any(RunRecord::is_error)
    }
}

//! The paper's benchmark as a library: every scene × model × variant × trial planned,
//! and the runs aggregated into the paper's Tables I–III (`polyfly bench` renders them).
//!
//! * [`run_bench`] runs the trials of a [`BenchConfig`] with a planner callback (the
//!   workspace's solver through [`crate::plan::plan`], or any other back end on the
//!   same NLP), reports each run to a [`BenchObserver`] (a progress bar, JSON lines)
//!   and returns a [`BenchTable`].
//! * A run ([`RunRecord`]) is a **success** (the paper's success ratio) when its status
//!   is `solved` or `acceptable` and it is collision-free at the knots; a
//!   **continuous success** is also collision-free between the knots.
//! * A row ([`RowAggregate`], one scene × model × variant) has the success ratios, the
//!   means over the successes of T and of the path length, and the means over all
//!   runs of the computation time and of the iterations.
//! * [`BenchTable`] compares the rows: PolyFly's % T improvement over the other models
//!   ([`t_improvement`]), the % change in iterations against the last variant
//!   ([`iteration_change`]), the direction summaries and the lists of failed runs.
//!
//! * Baseline planners ([`BenchConfig::baselines`], e.g. AutoTrans at its published
//!   and reduced margins) run over the same scenes and trials through the callback of
//!   [`run_bench_planners`]; their rows ([`BenchTable::baseline_rows`]) are judged by
//!   the same success rule, and PolyFly's % T improvement over each is
//!   [`BenchTable::t_improvement_over`].
//! * With [`BenchConfig::simulate`], every successful plan is flown in closed loop
//!   on the full model ([`fly`], `polyfly_dynamics::simulate_plan`) and the rows get
//!   tracking columns ([`TrackingAggregate`]).
//!
//! Trial 0 plans from the unperturbed initial guess, trial k ≥ 1 with seed k.

mod ablation;
mod record;
mod table;
mod tracking;

use std::path::PathBuf;

pub use ablation::{Ablation, AblationKey, Setting, Variant, TABLE_2_ABLATION, TABLE_3_ABLATION};
pub use record::{
    Failure, FailureKind, PlannerId, RunId, RunMetrics, RunOutcome, RunRecord, WireError,
};
pub use table::{
    iteration_change, mean, t_improvement, BaselineComparison, BenchTable, FailureGroup, ListedRun,
    ModelComparison, ModelVariantReport, RowAggregate, RunList, SceneCount, TimeComparison,
    VariantComparison, VariantSummary,
};
pub use tracking::{fly, jerk_trajectory, Tracking, TrackingAggregate, SIMULATION_STATUSES};

use crate::guess::GuessError;
use crate::nlp::RobotModel;
use crate::plan::{Plan, PlanError, PlanOptions};
use crate::scene::Scene;

/// The models of the paper's Table I, in its order.
pub const TABLE_1_MODELS: [RobotModel; 3] = [
    RobotModel::PolyFly,
    RobotModel::Single,
    RobotModel::Agnostic,
];

/// A scene of the benchmark and the file it came from (named in errors).
#[derive(Debug, Clone)]
pub struct BenchScene {
    /// The scene file.
    pub path: PathBuf,
    /// The loaded scene.
    pub scene: Scene,
}

/// What a benchmark runs: per scene, every model × variant × trial of PolyFly's
/// planner, then every baseline × trial, in that order.
#[derive(Debug, Clone)]
pub struct BenchConfig {
    /// The scenes.
    pub scenes: Vec<BenchScene>,
    /// The models.
    pub models: Vec<RobotModel>,
    /// The variants (one [`Variant::plain`] without ablations); the last is the
    /// reference of the summaries.
    pub variants: Vec<Variant>,
    /// Trials per scene × model × variant (≥ 1).
    pub trials: usize,
    /// The options of every run; the run sets the model and the seed, then applies
    /// the variant's settings.
    pub base: PlanOptions,
    /// Baseline planners run per scene × trial after PolyFly's runs (with the base
    /// options, model `polyfly`, no variant); empty: PolyFly's planner only.
    pub baselines: Vec<PlannerId>,
    /// Fly every successful plan in closed loop with these settings (`None`: no
    /// simulation).
    pub simulate: Option<polyfly_dynamics::SimulationSettings>,
}

impl BenchConfig {
    /// The number of runs.
    pub fn total_runs(&self) -> usize {
        self.scenes.len()
            * (self.models.len() * self.variants.len() + self.baselines.len())
            * self.trials
    }

    /// The plan options of one run.
    pub fn options(&self, model: RobotModel, variant: &Variant, trial: usize) -> PlanOptions {
        let mut opts = PlanOptions {
            model,
            seed: (trial > 0).then_some(trial as u64),
            ..self.base.clone()
        };
        variant.apply(&mut opts);
        opts
    }
}

/// Why the planner callback gave no plan.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The planner's own error: an invalid option or no initial guess stops the
    /// benchmark (they are the same in every trial); a solver set-up error fails
    /// this run only.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// Another back end could not run (this run fails, the others go on).
    #[error("{0}")]
    Other(String),
}

/// Why the benchmark stopped.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    /// The configuration has nothing to run (no scene, model, variant or trial).
    #[error("nothing to run: {0}")]
    Empty(&'static str),
    /// An option is out of range (the same for every run).
    #[error(transparent)]
    InvalidOption(PlanError),
    /// A scene's initial guess could not be built (an A* without a path).
    #[error("{}: {error}", path.display())]
    Guess {
        /// The scene file.
        path: PathBuf,
        /// Why.
        error: GuessError,
    },
}

/// What a benchmark reports while it runs (all methods default to nothing).
pub trait BenchObserver {
    /// A run starts.
    fn run_started(&mut self, _id: &RunId) {}
    /// A run ended (also a run whose planner returned an error).
    fn run_finished(&mut self, _record: &RunRecord) {}
}

/// An observer that reports nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiet;

impl BenchObserver for Quiet {}

/// One run of a benchmark, by position: which scene of [`BenchConfig::scenes`], which
/// planner (PolyFly's, or a baseline of [`BenchConfig::baselines`]), which model, which
/// variant of [`BenchConfig::variants`] and which trial. The runs of
/// [`BenchConfig::runs`] are independent: each can be planned on its own (in another
/// process or on another machine, as the Python sweep does) with [`run_one`] (or
/// [`run_one_planners`]), and the records put back together with
/// [`BenchConfig::table`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunSlot {
    /// Index into [`BenchConfig::scenes`].
    pub scene: usize,
    /// `None` for PolyFly's planner; `Some(b)` for the baseline
    /// [`BenchConfig::baselines`]`[b]` (then `model` is [`RobotModel::PolyFly`], the
    /// judge's, and `variant` is 0 and unused: a baseline runs the plain options).
    pub baseline: Option<usize>,
    /// The robot model.
    pub model: RobotModel,
    /// Index into [`BenchConfig::variants`].
    pub variant: usize,
    /// Trial: 0 unperturbed, k ≥ 1 with seed k.
    pub trial: usize,
}

impl BenchConfig {
    /// Every run, in the order [`run_bench`] plans them: per scene (outermost), PolyFly's
    /// model × variant × trial, then each baseline × trial.
    pub fn runs(&self) -> Vec<RunSlot> {
        let mut out = Vec::with_capacity(self.total_runs());
        for scene in 0..self.scenes.len() {
            for &model in &self.models {
                for variant in 0..self.variants.len() {
                    for trial in 0..self.trials {
                        out.push(RunSlot {
                            scene,
                            baseline: None,
                            model,
                            variant,
                            trial,
                        });
                    }
                }
            }
            for baseline in 0..self.baselines.len() {
                for trial in 0..self.trials {
                    out.push(RunSlot {
                        scene,
                        baseline: Some(baseline),
                        model: RobotModel::PolyFly,
                        variant: 0,
                        trial,
                    });
                }
            }
        }
        out
    }

    /// The id of a run (`None` when the slot's scene, baseline or variant is not in the
    /// config).
    pub fn run_id(&self, slot: &RunSlot) -> Option<RunId> {
        let scene = self.scenes.get(slot.scene)?.scene.name.clone();
        let (planner, variant) = match slot.baseline {
            None => (
                PlannerId::polyfly(),
                self.variants.get(slot.variant)?.label.clone(),
            ),
            Some(b) => (self.baselines.get(b)?.clone(), Variant::plain().label),
        };
        Some(RunId {
            scene,
            planner,
            model: slot.model,
            variant,
            trial: slot.trial,
        })
    }

    /// The plan options of a run (`None` when the slot is not in the config): a
    /// baseline's are the base options with the trial's seed, model `polyfly`, no
    /// variant.
    fn slot_options(&self, slot: &RunSlot) -> Option<PlanOptions> {
        match slot.baseline {
            None => Some(self.options(slot.model, self.variants.get(slot.variant)?, slot.trial)),
            Some(_) => Some(self.options(RobotModel::PolyFly, &Variant::plain(), slot.trial)),
        }
    }

    /// Checks that there is something to run (a model or a baseline is enough).
    pub fn check_not_empty(&self) -> Result<(), BenchError> {
        for (empty, what) in [
            (self.scenes.is_empty(), "no scene"),
            (
                self.models.is_empty() && self.baselines.is_empty(),
                "no model",
            ),
            (self.variants.is_empty(), "no variant"),
            (self.trials == 0, "0 trials"),
        ] {
            if empty {
                return Err(BenchError::Empty(what));
            }
        }
        Ok(())
    }

    /// The table of the records of every run of [`BenchConfig::runs`], in that order
    /// (as [`run_bench`] returns it: PolyFly's rows, and the baselines' rows apart).
    /// Records may come in any order and from anywhere (e.g.
    /// [`RunRecord::from_wire`]): each is put in its row by its id.
    pub fn table(&self, records: Vec<RunRecord>) -> BenchTable {
        let plain = Variant::plain();
        // (planner, model, variant) of every row, in run order.
        let mut keys: Vec<(String, PlannerId, RobotModel, String)> = Vec::new();
        let polyfly = PlannerId::polyfly();
        for bench_scene in &self.scenes {
            let scene = &bench_scene.scene.name;
            for &model in &self.models {
                for variant in &self.variants {
                    keys.push((scene.clone(), polyfly.clone(), model, variant.label.clone()));
                }
            }
            for baseline in &self.baselines {
                keys.push((
                    scene.clone(),
                    baseline.clone(),
                    RobotModel::PolyFly,
                    plain.label.clone(),
                ));
            }
        }
        let mut grouped: Vec<Vec<Option<RunRecord>>> = vec![vec![None; self.trials]; keys.len()];
        for record in records {
            // The first row of this id whose trial is still open (a scene listed twice
            // has two rows of the same id, filled in run order).
            let id = &record.id;
            let row =
                keys.iter()
                    .zip(&grouped)
                    .position(|((scene, planner, model, variant), runs)| {
                        *scene == id.scene
                            && *planner == id.planner
                            && *model == id.model
                            && *variant == id.variant
                            && runs.get(id.trial).is_some_and(Option::is_none)
                    });
            let trial = id.trial;
            if let Some(slot) = row
                .and_then(|i| grouped.get_mut(i))
                .and_then(|g| g.get_mut(trial))
            {
                *slot = Some(record);
            }
        }
        let mut rows = Vec::new();
        let mut baseline_rows = Vec::new();
        for ((scene, planner, model, variant), runs) in keys.into_iter().zip(grouped) {
            let runs = runs.into_iter().flatten().collect();
            let row = RowAggregate::new(scene, model, variant, runs);
            if planner.is_polyfly() {
                rows.push(row);
            } else {
                baseline_rows.push(row.with_planner(planner));
            }
        }
        let variants = self.variants.iter().map(|v| v.label.clone()).collect();
        BenchTable::new(rows, variants)
            .with_baselines(baseline_rows)
            .with_simulation(self.simulate.is_some())
    }
}

/// Plans one run of `config` with `planner` (PolyFly's planner) and returns its record
/// ([`run_one_planners`] for a baseline's slot too). A planner error that is the
/// same for every trial (an invalid option, no initial guess) is a [`BenchError`]; any
/// other becomes a record with [`RunOutcome::Error`] (so does a baseline's slot, which
/// this callback cannot run). A slot outside the config is [`BenchError::Empty`].
pub fn run_one<F>(config: &BenchConfig, slot: &RunSlot, planner: F) -> Result<RunRecord, BenchError>
where
    F: FnOnce(&Scene, &PlanOptions) -> Result<Plan, RunError>,
{
    run_one_planners(config, slot, |scene, opts, which| {
        if which.is_polyfly() {
            planner(scene, opts)
        } else {
            Err(no_back_end(which))
        }
    })
}

/// [`run_one`] with one callback for every planner: it gets the scene, the run's
/// options and which planner ([`PlannerId::polyfly`], or the slot's baseline). With
/// [`BenchConfig::simulate`], a successful plan is flown ([`fly`]) into
/// [`RunRecord::tracking`].
pub fn run_one_planners<F>(
    config: &BenchConfig,
    slot: &RunSlot,
    planner: F,
) -> Result<RunRecord, BenchError>
where
    F: FnOnce(&Scene, &PlanOptions, &PlannerId) -> Result<Plan, RunError>,
{
    let (Some(id), Some(bench_scene), Some(opts)) = (
        config.run_id(slot),
        config.scenes.get(slot.scene),
        config.slot_options(slot),
    ) else {
        return Err(BenchError::Empty("no such run"));
    };
    let scene = &bench_scene.scene;
    let (outcome, plan) = match planner(scene, &opts, &id.planner) {
        Ok(plan) => (RunOutcome::Planned(RunMetrics::of(&plan)), Some(plan)),
        Err(RunError::Plan(e @ PlanError::InvalidOption { .. })) => {
            return Err(BenchError::InvalidOption(e))
        }
        Err(RunError::Plan(PlanError::Guess(error))) => {
            return Err(BenchError::Guess {
                path: bench_scene.path.clone(),
                error,
            })
        }
        Err(e) => (RunOutcome::Error(e.to_string()), None),
    };
    let mut record = RunRecord {
        id,
        outcome,
        tracking: None,
    };
    if let (Some(settings), Some(plan)) = (&config.simulate, &plan) {
        if record.is_success() {
            record.tracking = Some(fly(scene, plan, settings));
        }
    }
    Ok(record)
}

/// A callback of every planner from one of PolyFly's planner: a baseline's run is
/// an error run (no back end for it).
fn polyfly_only<F>(
    mut planner: F,
) -> impl FnMut(&Scene, &PlanOptions, &PlannerId) -> Result<Plan, RunError>
where
    F: FnMut(&Scene, &PlanOptions) -> Result<Plan, RunError>,
{
    move |scene, opts, which| {
        if which.is_polyfly() {
            planner(scene, opts)
        } else {
            Err(no_back_end(which))
        }
    }
}

/// The error of a baseline's run with PolyFly's callback only.
fn no_back_end(which: &PlannerId) -> RunError {
    RunError::Other(format!("no back end for the planner `{}`", which.label()))
}

/// Runs every scene × model × variant × trial of `config` with `planner` (PolyFly's
/// planner) and returns the table. A planner error that is the same for every trial (an
/// invalid option, no initial guess) stops the benchmark; any other becomes a run with
/// [`RunOutcome::Error`]. `config.baselines` must be empty (a baseline run with this
/// callback would be PolyFly's: it is reported as an error run instead); use
/// [`run_bench_planners`] for them.
pub fn run_bench<F>(
    config: &BenchConfig,
    planner: F,
    observer: &mut dyn BenchObserver,
) -> Result<BenchTable, BenchError>
where
    F: FnMut(&Scene, &PlanOptions) -> Result<Plan, RunError>,
{
    run_bench_planners(config, polyfly_only(planner), observer)
}

/// [`run_bench`] with one callback for every planner: it gets the scene, the run's
/// options and which planner ([`PlannerId::polyfly`] for the model × variant runs,
/// each of `config.baselines` for theirs). Per scene, PolyFly's runs come first, then
/// each baseline's trials ([`BenchConfig::runs`]).
pub fn run_bench_planners<F>(
    config: &BenchConfig,
    mut planner: F,
    observer: &mut dyn BenchObserver,
) -> Result<BenchTable, BenchError>
where
    F: FnMut(&Scene, &PlanOptions, &PlannerId) -> Result<Plan, RunError>,
{
    config.check_not_empty()?;
    let mut records = Vec::with_capacity(config.total_runs());
    for slot in config.runs() {
        if let Some(id) = config.run_id(&slot) {
            observer.run_started(&id);
        }
        let record = run_one_planners(config, &slot, &mut planner)?;
        observer.run_finished(&record);
        records.push(record);
    }
    Ok(config.table(records))
}

#[cfg(test)]
mod tests;

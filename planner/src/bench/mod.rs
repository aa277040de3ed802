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
pub use record::{Failure, FailureKind, PlannerId, RunId, RunMetrics, RunOutcome, RunRecord};
pub use table::{
    iteration_change, mean, t_improvement, BaselineComparison, BenchTable, FailureGroup, ListedRun,
    ModelComparison, ModelVariantReport, RowAggregate, RunList, SceneCount, VariantComparison,
    VariantSummary,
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

/// Runs every scene × model × variant × trial of `config` with `planner` (PolyFly's
/// planner) and returns the table. A planner error that is the same for every trial (an
/// invalid option, no initial guess) stops the benchmark; any other becomes a run with
/// [`RunOutcome::Error`]. `config.baselines` must be empty (a baseline run with this
/// callback would be PolyFly's: it is reported as an error run instead); use
/// [`run_bench_planners`] for them.
pub fn run_bench<F>(
    config: &BenchConfig,
    mut planner: F,
    observer: &mut dyn BenchObserver,
) -> Result<BenchTable, BenchError>
where
    F: FnMut(&Scene, &PlanOptions) -> Result<Plan, RunError>,
{
    run_bench_planners(
        config,
        |scene, opts, which| {
            if which.is_polyfly() {
                planner(scene, opts)
            } else {
                Err(RunError::Other(format!(
                    "no back end for the planner `{}`",
                    which.label()
                )))
            }
        },
        observer,
    )
}

/// [`run_bench`] with one callback for every planner: it gets the scene, the run's
/// options and which planner ([`PlannerId::polyfly`] for the model × variant runs,
/// each of `config.baselines` for theirs). Per scene, PolyFly's runs come first, then
/// each baseline's trials.
pub fn run_bench_planners<F>(
    config: &BenchConfig,
    mut planner: F,
    observer: &mut dyn BenchObserver,
) -> Result<BenchTable, BenchError>
where
    F: FnMut(&Scene, &PlanOptions, &PlannerId) -> Result<Plan, RunError>,
{
    for (empty, what) in [
        (config.scenes.is_empty(), "no scene"),
        (
            config.models.is_empty() && config.baselines.is_empty(),
            "no model",
        ),
        (config.variants.is_empty(), "no variant"),
        (config.trials == 0, "0 trials"),
    ] {
        if empty {
            return Err(BenchError::Empty(what));
        }
    }
    let polyfly = PlannerId::polyfly();
    let plain = Variant::plain();
    let mut rows = Vec::new();
    let mut baseline_rows = Vec::new();
    for bench_scene in &config.scenes {
        let scene = &bench_scene.scene;
        let mut groups: Vec<(&PlannerId, RobotModel, &Variant)> = Vec::new();
        for &model in &config.models {
            for variant in &config.variants {
                groups.push((&polyfly, model, variant));
            }
        }
        for baseline in &config.baselines {
            groups.push((baseline, RobotModel::PolyFly, &plain));
        }
        for (which, model, variant) in groups {
            let mut runs = Vec::with_capacity(config.trials);
            for trial in 0..config.trials {
                let id = RunId {
                    scene: scene.name.clone(),
                    planner: which.clone(),
                    model,
                    variant: variant.label.clone(),
                    trial,
                };
                observer.run_started(&id);
                let opts = config.options(model, variant, trial);
                let (outcome, plan) = match planner(scene, &opts, which) {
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
                observer.run_finished(&record);
                runs.push(record);
            }
            let row = RowAggregate::new(scene.name.clone(), model, variant.label.clone(), runs)
                .with_planner(which.clone());
            if which.is_polyfly() {
                rows.push(row);
            } else {
                baseline_rows.push(row);
            }
        }
    }
    let variants = config.variants.iter().map(|v| v.label.clone()).collect();
    Ok(BenchTable::new(rows, variants).with_baselines(baseline_rows))
}

#[cfg(test)]
mod tests;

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
//! Trial 0 plans from the unperturbed initial guess, trial k ≥ 1 with seed k.

mod ablation;
mod record;
mod table;

use std::path::PathBuf;

pub use ablation::{Ablation, AblationKey, Setting, Variant, TABLE_2_ABLATION, TABLE_3_ABLATION};
pub use record::{Failure, FailureKind, RunId, RunMetrics, RunOutcome, RunRecord, WireError};
pub use table::{
    iteration_change, mean, t_improvement, BenchTable, FailureGroup, ListedRun, ModelComparison,
    ModelVariantReport, RowAggregate, RunList, SceneCount, VariantComparison, VariantSummary,
};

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

/// What a benchmark runs: every scene × model × variant × trial, in that order.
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
}

impl BenchConfig {
    /// The number of runs.
    pub fn total_runs(&self) -> usize {
        self.scenes.len() * self.models.len() * self.variants.len() * self.trials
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
/// model, which variant of [`BenchConfig::variants`] and which trial. The runs of
/// [`BenchConfig::runs`] are independent: each can be planned on its own (in another
/// process or on another machine, as the Python sweep does) with [`run_one`], and the
/// records put back together with [`BenchConfig::table`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunSlot {
    /// Index into [`BenchConfig::scenes`].
    pub scene: usize,
    /// The robot model.
    pub model: RobotModel,
    /// Index into [`BenchConfig::variants`].
    pub variant: usize,
    /// Trial: 0 unperturbed, k ≥ 1 with seed k.
    pub trial: usize,
}

impl BenchConfig {
    /// Every run, in the order [`run_bench`] plans them: scene × model × variant ×
    /// trial, the scene outermost.
    pub fn runs(&self) -> Vec<RunSlot> {
        let mut out = Vec::with_capacity(self.total_runs());
        for scene in 0..self.scenes.len() {
            for &model in &self.models {
                for variant in 0..self.variants.len() {
                    for trial in 0..self.trials {
                        out.push(RunSlot {
                            scene,
                            model,
                            variant,
                            trial,
                        });
                    }
                }
            }
        }
        out
    }

    /// The id of a run (`None` when the slot's scene or variant is not in the config).
    pub fn run_id(&self, slot: &RunSlot) -> Option<RunId> {
        Some(RunId {
            scene: self.scenes.get(slot.scene)?.scene.name.clone(),
            model: slot.model,
            variant: self.variants.get(slot.variant)?.label.clone(),
            trial: slot.trial,
        })
    }

    /// Checks that there is something to run.
    pub fn check_not_empty(&self) -> Result<(), BenchError> {
        for (empty, what) in [
            (self.scenes.is_empty(), "no scene"),
            (self.models.is_empty(), "no model"),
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
    /// (as [`run_bench`] returns it). Records may come in any order and from
    /// anywhere (e.g. [`RunRecord::from_wire`]): each is put in its row by its id.
    pub fn table(&self, records: Vec<RunRecord>) -> BenchTable {
        let mut rows: Vec<RowAggregate> = Vec::new();
        let mut grouped: Vec<Vec<Option<RunRecord>>> = Vec::new();
        for bench_scene in &self.scenes {
            for &model in &self.models {
                for variant in &self.variants {
                    rows.push(RowAggregate::new(
                        bench_scene.scene.name.clone(),
                        model,
                        variant.label.clone(),
                        Vec::new(),
                    ));
                    grouped.push(vec![None; self.trials]);
                }
            }
        }
        for record in records {
            // The first row of this id whose trial is still open (a scene listed twice
            // has two rows of the same id, filled in run order).
            let row = rows.iter().zip(&grouped).position(|(r, runs)| {
                r.scene == record.id.scene
                    && r.model == record.id.model
                    && r.variant == record.id.variant
                    && runs.get(record.id.trial).is_some_and(Option::is_none)
            });
            if let Some(slot) = row
                .and_then(|i| grouped.get_mut(i))
                .and_then(|g| g.get_mut(record.id.trial))
            {
                *slot = Some(record);
            }
        }
        let rows = rows
            .into_iter()
            .zip(grouped)
            .map(|(row, runs)| {
                RowAggregate::new(
                    row.scene,
                    row.model,
                    row.variant,
                    runs.into_iter().flatten().collect(),
                )
            })
            .collect();
        let variants = self.variants.iter().map(|v| v.label.clone()).collect();
        BenchTable::new(rows, variants)
    }
}

/// Plans one run of `config` with `planner` and returns its record. A planner
/// error that is the same for every trial (an invalid option, no initial guess) is a
/// [`BenchError`]; any other becomes a record with [`RunOutcome::Error`]. A slot
/// outside the config is [`BenchError::Empty`].
pub fn run_one<F>(config: &BenchConfig, slot: &RunSlot, planner: F) -> Result<RunRecord, BenchError>
where
    F: FnOnce(&Scene, &PlanOptions) -> Result<Plan, RunError>,
{
    let (Some(id), Some(bench_scene), Some(variant)) = (
        config.run_id(slot),
        config.scenes.get(slot.scene),
        config.variants.get(slot.variant),
    ) else {
        return Err(BenchError::Empty("no such run"));
    };
    let opts = config.options(slot.model, variant, slot.trial);
    let outcome = match planner(&bench_scene.scene, &opts) {
        Ok(plan) => RunOutcome::Planned(RunMetrics::of(&plan)),
        Err(RunError::Plan(e @ PlanError::InvalidOption { .. })) => {
            return Err(BenchError::InvalidOption(e))
        }
        Err(RunError::Plan(PlanError::Guess(error))) => {
            return Err(BenchError::Guess {
                path: bench_scene.path.clone(),
                error,
            })
        }
        Err(e) => RunOutcome::Error(e.to_string()),
    };
    Ok(RunRecord { id, outcome })
}

/// Runs every scene × model × variant × trial of `config` with `planner` and returns
/// the table. A planner error that is the same for every trial (an invalid option, no
/// initial guess) stops the benchmark; any other becomes a run with
/// [`RunOutcome::Error`].
pub fn run_bench<F>(
    config: &BenchConfig,
    mut planner: F,
    observer: &mut dyn BenchObserver,
) -> Result<BenchTable, BenchError>
where
    F: FnMut(&Scene, &PlanOptions) -> Result<Plan, RunError>,
{
    config.check_not_empty()?;
    let mut records = Vec::with_capacity(config.total_runs());
    for slot in config.runs() {
        if let Some(id) = config.run_id(&slot) {
            observer.run_started(&id);
        }
        let record = run_one(config, &slot, &mut planner)?;
        observer.run_finished(&record);
        records.push(record);
    }
    Ok(config.table(records))
}

#[cfg(test)]
mod tests;

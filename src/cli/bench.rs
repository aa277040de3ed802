//! `polyfly bench SCENE... [--model M]... [--ablation KEY=V,...]... [--table 1|2|3]
//! [--trials T] [--json] [--markdown] [--planner polyfly,autotrans]
//! [--autotrans-margins published,reduced] [--simulate]`: the flags become a
//! [`BenchRequest`] and its
//! [`BenchConfig`](polyfly_planner::bench::BenchConfig) ([`polyfly::benchmark`]), the
//! library ([`polyfly_planner::bench`]) runs every scene × model × variant × trial
//! (and each baseline × trial) and aggregates the paper's tables; this module draws
//! the progress and prints the lines [`polyfly::benchmark`] renders: the table (text
//! or Markdown), the direction summaries and the lists of runs, or one `plan --json`
//! object per run.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use polyfly::backend::SolverBackend;
use polyfly::benchmark::{
    exit_code, json_line_with, progress_text, report_lines, run_label, run_list_lines,
    BenchPlanner, BenchPlanners, BenchRequest, BenchSceneFile, BenchSetupError, JsonKeys, CUTTING,
    FAILED,
};
use polyfly_planner::bench::{
    run_bench_planners, Ablation, BenchError, BenchObserver, RunId, RunRecord,
};

use super::{model_of, BenchArgs, PlannerArg, EXIT_INVALID, EXIT_USAGE};

/// Parses `KEY=V1,V2,...` for clap; an error here is a usage error (exit 2) naming
/// `--ablation`. Range checks (a negative weight) come later, with exit code 4.
pub(super) fn parse_ablation(text: &str) -> Result<Ablation, String> {
    Ablation::parse(text)
}

/// Exit 0 when every run was solved (or acceptable), 3 when some stopped, 4 for an
/// invalid scene or value, 2 for contradicting flags, 1 when a run could not start.
pub(super) fn run(args: &BenchArgs) -> i32 {
    let backend = super::backend_of(args.solver);
    if backend == SolverBackend::Ipopt && !SolverBackend::IPOPT_AVAILABLE {
        eprintln!("error: {}", super::IPOPT_UNAVAILABLE);
        return EXIT_USAGE;
    }
    let solver_options = match super::with_solver_options(
        polyfly_planner::plan::PlanOptions::default(),
        &args.solver_option,
        backend,
    ) {
        Ok(o) => o.solver_options,
        Err((message, code)) => {
            eprintln!("error: {message}");
            return code;
        }
    };
    let request = BenchRequest {
        scenes: args
            .scenes
            .iter()
            .map(|path| BenchSceneFile {
                path: path.clone(),
                text: None,
            })
            .collect(),
        models: args.model.iter().map(|m| model_of(*m)).collect(),
        table: args.table,
        ablations: args.ablation.clone(),
        trials: args.trials,
        max_iter: args.max_iter,
        guess_weight: args.guess.guess_weight,
        velocity_init: args.guess.velocity_init(),
        velocity_init_flag: if args.guess.velocity_init.is_some() {
            "--velocity-init"
        } else {
            "--no-velocity-init"
        },
        cold_duals: args.guess.cold_duals,
        safety: args.guess.safety(),
        planners: args
            .planner
            .iter()
            .map(|p| match p {
                PlannerArg::Polyfly => BenchPlanner::Polyfly,
                PlannerArg::Autotrans => BenchPlanner::Autotrans,
            })
            .collect(),
        autotrans_margins: args.autotrans_margins.iter().map(|m| m.margins()).collect(),
        simulate: args.simulate,
        backend,
        solver_options,
    };
    let config = match request.config() {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {e}");
            return match e {
                BenchSetupError::Usage(_) => EXIT_USAGE,
                BenchSetupError::Invalid(_) | BenchSetupError::Scene(_) => EXIT_INVALID,
            };
        }
    };
    let planners = BenchPlanners::new(backend);
    let json = args.json.then(|| request.json_keys());
    let mut progress = Progress::new(config.total_runs() as u64, backend, json, &planners);
    let planner = |scene: &_, opts: &_, which: &_| planners.plan(scene, opts, which);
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
        for line in report_lines(&table, args.markdown) {
            say!("{line}");
        }
    }
    for line in run_list_lines(FAILED, &failures, false)
        .into_iter()
        .chain(run_list_lines(CUTTING, &cutting, false))
    {
        eprintln!("{line}");
    }
    exit_code(&table)
}

/// The progress on stderr: an indicatif bar when stderr is a terminal, otherwise one
/// plain line per run (for logs); and the `--json` lines on stdout as the runs end.
struct Progress<'a> {
    bar: ProgressBar,
    terminal: bool,
    /// Number of runs in all (the hidden bar does not keep it).
    total: u64,
    /// Runs finished so far.
    done: u64,
    /// The back end, named in each line.
    backend: SolverBackend,
    /// Print each run's `plan --json` object on stdout, with these keys.
    json: Option<JsonKeys>,
    /// The planners, for the AutoTrans report of the run that just ended.
    planners: &'a BenchPlanners,
}

impl<'a> Progress<'a> {
    fn new(
        total: u64,
        backend: SolverBackend,
        json: Option<JsonKeys>,
        planners: &'a BenchPlanners,
    ) -> Self {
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
            planners,
        }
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

impl BenchObserver for Progress<'_> {
    fn run_started(&mut self, id: &RunId) {
        self.bar.set_message(run_label(id));
    }

    fn run_finished(&mut self, record: &RunRecord) {
        let report = self.planners.take_report();
        if let Some(keys) = self.json {
            if let Some(line) = json_line_with(record, keys, report.as_ref()) {
                say!("{line}");
            }
        }
        self.line(&progress_text(record, self.backend));
        self.done += 1;
        self.bar.inc(1);
    }
}

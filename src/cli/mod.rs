//! The `polyfly` command line: argument parsing, the `plan` and `check`
//! subcommands, and the exit codes of `docs/cli.md`.

use std::ffi::OsString;
use std::io::Write;
use std::path::PathBuf;

use clap::{Parser, Subcommand, ValueEnum};

/// `println!` that ignores a closed stdout (e.g. `polyfly check ... | head`) instead
/// of panicking.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

mod bench;
mod check;
mod plan;
mod render;
mod replan;
mod replan_plot;
mod simulate;
mod simulate_plots;

/// Exit code: solved (or acceptable); `check` found every scene valid.
pub const EXIT_OK: i32 = 0;
/// Exit code: any other error (I/O, the planner failing to run).
pub const EXIT_OTHER: i32 = 1;
/// Exit code: usage error (unknown flag, missing argument, unavailable solver).
pub const EXIT_USAGE: i32 = 2;
/// Exit code: the solver stopped without a solution (outputs still written).
pub const EXIT_NOT_SOLVED: i32 = 3;
/// Exit code: invalid scene or settings.
pub const EXIT_INVALID: i32 = 4;

/// Time-optimal collision-free trajectories for a quadrotor with a cable-suspended
/// payload (PolyFly).
#[derive(Debug, Parser)]
#[command(name = "polyfly", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Plan a scene and print a summary (or one JSON object with --json).
    Plan(PlanArgs),
    /// Validate scenes; one line per scene.
    Check(CheckArgs),
    /// Draw the pictures, the 3-D viewer and the ROS export of a saved trajectory.json.
    Render(RenderArgs),
    /// Plan every scene × model × variant × trial and print the paper's Tables I-III.
    Bench(BenchArgs),
    /// Fly a saved trajectory.json in closed loop on the full quadrotor–cable–payload
    /// model and report the tracking (or one JSON object with --json).
    Simulate(SimulateArgs),
    /// A seeded receding-horizon run: plan, then re-plan warm after each event (the
    /// robot advanced, one obstacle and the goal moved), and cold for comparison.
    Replan(ReplanArgs),
}

/// The planner's robot model of a `--model` value.
fn model_of(m: ModelArg) -> polyfly_planner::nlp::RobotModel {
    use polyfly_planner::nlp::RobotModel;
    match m {
        ModelArg::Polyfly => RobotModel::PolyFly,
        ModelArg::Single => RobotModel::Single,
        ModelArg::Agnostic => RobotModel::Agnostic,
    }
}

/// Robot model of the NLP.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ModelArg {
    /// Quadrotor, cable and payload as three boxes; the quadrotor box turns with the attitude.
    Polyfly,
    /// PolySingle: one box around everything, turned with the cable.
    Single,
    /// Like polyfly, but the quadrotor box stays axis-aligned while planning.
    Agnostic,
}

/// The planner's solver back end of a `--solver` value.
fn backend_of(s: SolverArg) -> polyfly::backend::SolverBackend {
    use polyfly::backend::SolverBackend;
    match s {
        SolverArg::Polyfly => SolverBackend::Polyfly,
        SolverArg::Ipopt => SolverBackend::Ipopt,
    }
}

/// What `plan` and `bench` say for `--solver ipopt` in a build without the feature.
const IPOPT_UNAVAILABLE: &str = polyfly::backend::IPOPT_UNAVAILABLE;

/// NLP solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum SolverArg {
    /// The workspace's pure-Rust interior-point solver.
    Polyfly,
    /// Ipopt with MUMPS on the identical NLP and starting point (only in a build with
    /// the cargo feature `ipopt`).
    Ipopt,
}

/// Velocity initialisation of the initial guess (see docs/scene-format.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum VelocityInitArg {
    /// The authors' code: (p_{i+1} − p_i) / 0.1 s.
    Code,
    /// The differences divided by the dt guess (0.09 s).
    Paper,
    /// Every velocity 0 (as --no-velocity-init).
    Zero,
}

#[derive(Debug, clap::Args)]
struct PlanArgs {
    /// Scene file (TOML, or JSON with the same keys).
    scene: PathBuf,
    /// Robot model.
    #[arg(long, value_enum, default_value_t = ModelArg::Polyfly)]
    model: ModelArg,
    /// Write trajectory.json and trajectory.csv into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print exactly one JSON object on stdout instead of the summary.
    #[arg(long)]
    json: bool,
    /// Show the solver's iteration table.
    #[arg(short, long)]
    verbose: bool,
    /// Override planner.time_weight (α_to).
    #[arg(long, value_name = "X")]
    time_weight: Option<f64>,
    /// Override planner.knots (N).
    #[arg(long, value_name = "N")]
    knots: Option<usize>,
    /// Perturb the initial guess reproducibly with this seed.
    #[arg(long, value_name = "S")]
    seed: Option<u64>,
    /// Iteration limit of the solver.
    #[arg(long, value_name = "K", default_value_t = 1000)]
    max_iter: usize,
    /// NLP solver.
    #[arg(long, value_enum, default_value_t = SolverArg::Polyfly)]
    solver: SolverArg,
    /// Solve from K initial guesses in parallel (the A* guess, alternative A*
    /// corridors, seeded perturbations) and keep the best successful plan by
    /// objective; 1 = the single plan.
    #[arg(long, value_name = "K", default_value_t = 1)]
    starts: usize,
    /// Planner: polyfly (the PolyFly NLP; the default) or autotrans (the
    /// AutoTrans baseline: payload MINCO, ESDF sphere penalties, L-BFGS), judged
    /// by the same clearance report. Given, `--json` says it in `planner`.
    #[arg(long, value_enum, value_name = "P")]
    planner: Option<PlannerArg>,
    /// AutoTrans's margins (with --planner autotrans): published (0.2 m safety
    /// margin, 1-voxel inflation) or reduced (0.05 m, no inflation).
    #[arg(long, value_enum, default_value_t = AutoTransMarginsArg::Published)]
    autotrans_margins: AutoTransMarginsArg,
    /// Set an option of the polyfly solver over the planner's defaults, with the
    /// names of `polyfly-nlp` (Ipopt's where the meaning is the same), e.g.
    /// `--solver-option neg_curv_test_tol=1e-11`. Repeatable; an unknown name or a
    /// bad value is an error (exit 4).
    #[arg(long = "solver-option", value_name = "NAME=VALUE")]
    solver_option: Vec<String>,
    #[command(flatten)]
    guess: GuessArgs,
}

/// The planner of `plan --planner`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum PlannerArg {
    /// The PolyFly NLP (interior point, three boxes).
    Polyfly,
    /// The AutoTrans baseline (MINCO s = 4, ESDF penalties, L-BFGS).
    Autotrans,
}

/// The margins of `--planner autotrans`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum AutoTransMarginsArg {
    /// AutoTrans's published margins: 0.2 m safety margin, obstacles inflated by one 0.1 m voxel.
    Published,
    /// Reduced: 0.05 m safety margin, no inflation.
    Reduced,
}

impl AutoTransMarginsArg {
    /// The library's value.
    fn margins(self) -> polyfly::plan_run::AutoTransMargins {
        use polyfly::plan_run::AutoTransMargins;
        match self {
            AutoTransMarginsArg::Published => AutoTransMargins::Published,
            AutoTransMarginsArg::Reduced => AutoTransMargins::Reduced,
        }
    }

    /// `published` or `reduced`.
    fn name(self) -> &'static str {
        self.margins().name()
    }

    /// AutoTrans's options at these margins.
    fn options(self) -> polyfly::autotrans::AutoTransOptions {
        self.margins().options()
    }
}

/// `opts` with the `--solver-option NAME=VALUE` words as its `solver_options`, checked
/// against the solver's option table (an error message and exit code for a bad one,
/// or for any with `--solver ipopt`).
fn with_solver_options(
    mut opts: polyfly_planner::plan::PlanOptions,
    words: &[String],
    backend: polyfly::backend::SolverBackend,
) -> Result<polyfly_planner::plan::PlanOptions, (String, i32)> {
    if words.is_empty() {
        return Ok(opts);
    }
    if backend != polyfly::backend::SolverBackend::Polyfly {
        return Err((
            "--solver-option sets options of the polyfly solver; it cannot be used with --solver ipopt"
                .into(),
            EXIT_USAGE,
        ));
    }
    for word in words {
        let Some((name, value)) = word.split_once('=') else {
            return Err((
                format!("--solver-option {word:?}: expected NAME=VALUE"),
                EXIT_INVALID,
            ));
        };
        opts.solver_options
            .push((name.trim().to_string(), value.trim().to_string()));
        if let Err(e) = opts.solver_settings() {
            return Err((format!("--solver-option {word:?}: {e}"), EXIT_INVALID));
        }
    }
    Ok(opts)
}

/// The initial-guess and warm-start flags that `plan` and `bench` share (the ablations
/// of the paper's Tables II and III, and ours of the dual warm start); `bench` applies
/// them to every run.
#[derive(Debug, clap::Args)]
struct GuessArgs {
    /// Override planner.guess_weight (α_g).
    #[arg(long, value_name = "X")]
    guess_weight: Option<f64>,
    /// Start every velocity of the guess at 0 (instead of finite differences).
    #[arg(long, conflicts_with = "velocity_init")]
    no_velocity_init: bool,
    /// Velocity initialisation of the guess (overrides planner.guess.velocity_init).
    #[arg(long, value_enum, value_name = "RULE")]
    velocity_init: Option<VelocityInitArg>,
    /// Start the OBCA multipliers at 0, as the authors' code (no dual warm start).
    #[arg(long)]
    cold_duals: bool,
    /// Where the margin must hold (overrides planner.safety; default: the scene's,
    /// `continuous` unless it says otherwise).
    #[arg(long, value_enum, value_name = "WHERE")]
    safety: Option<SafetyArg>,
}

/// Where the planner keeps the margin (see docs/scene-format.md, `planner.safety`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum SafetyArg {
    /// Over the whole motion, proven by the clearance certificate (rows are added
    /// inside the steps where it falls short).
    Continuous,
    /// At the knots only, as in the paper.
    Knots,
}

impl GuessArgs {
    /// The planner's safety of `--safety` (`None`: the scene's own).
    fn safety(&self) -> Option<polyfly_planner::scene::Safety> {
        use polyfly_planner::scene::Safety;
        self.safety.map(|s| match s {
            SafetyArg::Continuous => Safety::Continuous,
            SafetyArg::Knots => Safety::Knots,
        })
    }

    /// The planner's velocity initialisation of `--no-velocity-init` / `--velocity-init`
    /// (`None`: the scene's own rule).
    fn velocity_init(&self) -> Option<polyfly_planner::scene::VelocityInit> {
        use polyfly_planner::scene::VelocityInit;
        if self.no_velocity_init {
            return Some(VelocityInit::Zero);
        }
        self.velocity_init.map(|v| match v {
            VelocityInitArg::Code => VelocityInit::Code,
            VelocityInitArg::Paper => VelocityInit::Paper,
            VelocityInitArg::Zero => VelocityInit::Zero,
        })
    }
}

#[derive(Debug, clap::Args)]
struct BenchArgs {
    /// Scene files.
    #[arg(required = true)]
    scenes: Vec<PathBuf>,
    /// Robot models (repeatable; default polyfly).
    #[arg(long, value_enum)]
    model: Vec<ModelArg>,
    /// Trials per scene and model (trial 0 unperturbed, trial k with --seed k).
    #[arg(long, value_name = "T", default_value_t = 1)]
    trials: usize,
    /// One `plan --json` object per run, one per line, instead of the table.
    #[arg(long)]
    json: bool,
    /// NLP solver.
    #[arg(long, value_enum, default_value_t = SolverArg::Polyfly)]
    solver: SolverArg,
    /// Iteration limit of each run.
    #[arg(long, value_name = "K", default_value_t = 1000)]
    max_iter: usize,
    #[command(flatten)]
    guess: GuessArgs,
    /// Vary one setting over the values given (repeatable: the cartesian product):
    /// guess-weight=X,..., time-weight=X,..., velocity-init=on|off|code|paper|zero,...,
    /// duals=warm|cold,... The last value is the reference of the summary.
    #[arg(long, value_name = "KEY=V1,V2,...", value_parser = bench::parse_ablation)]
    ablation: Vec<polyfly_planner::bench::Ablation>,
    /// A table of the paper: 1 the models polyfly, single and agnostic; 2 guess-weight=0,1,5;
    /// 3 velocity-init=on,off.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(1..=3),
          conflicts_with = "ablation")]
    table: Option<u8>,
    /// Set an option of the polyfly solver over the planner's defaults in every run
    /// (as `plan --solver-option`). Repeatable.
    #[arg(long = "solver-option", value_name = "NAME=VALUE")]
    solver_option: Vec<String>,
    /// Print the table as Markdown, with the summary and the failed runs.
    #[arg(long, conflicts_with = "json")]
    markdown: bool,
    /// The planners, comma-separated (default polyfly): polyfly (the models ×
    /// variants) and/or autotrans (the AutoTrans baseline, once per scene × trial and
    /// margins). Given, every --json line says its `planner`.
    #[arg(long, value_enum, value_name = "P,...", value_delimiter = ',')]
    planner: Vec<PlannerArg>,
    /// AutoTrans's margins with --planner autotrans, comma-separated (default
    /// published,reduced): one set of AutoTrans rows per value.
    #[arg(long, value_enum, value_name = "M,...", value_delimiter = ',')]
    autotrans_margins: Vec<AutoTransMarginsArg>,
    /// Fly every successful plan in closed loop on the full model (the simulator of
    /// `polyfly simulate`, nominal: no disturbance) and add the tracking columns.
    #[arg(long)]
    simulate: bool,
}

#[derive(Debug, clap::Args)]
struct RenderArgs {
    /// A trajectory.json written by `polyfly plan --out`.
    trajectory: PathBuf,
    /// Output directory (default: the directory of TRAJECTORY.json).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// The scene file (default: the `scene_file` recorded in TRAJECTORY.json).
    #[arg(long, value_name = "SCENE")]
    scene: Option<PathBuf>,
    /// A flown.json written by `polyfly simulate --out`: the 3-D viewer shows the flown
    /// payload and quadrotor paths beside the plan.
    #[arg(long, value_name = "FLOWN.json")]
    flown: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
struct SimulateArgs {
    /// A trajectory.json written by `polyfly plan --out`.
    trajectory: PathBuf,
    /// Print exactly one JSON object on stdout instead of the summary.
    #[arg(long)]
    json: bool,
    /// Write the flown trajectory (flown.csv, flown.json) and the SVG plots into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// The scene file (default: the `scene_file` recorded in TRAJECTORY.json).
    #[arg(long, value_name = "SCENE")]
    scene: Option<PathBuf>,
    /// The true payload mass is X times the planned one (the controller keeps the planned).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "X",
        default_value_t = 1.0
    )]
    payload_mass_scale: f64,
    /// A constant force on the quadrotor, world frame, N.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    wind: Option<String>,
    /// Peak of a 1 s gust on the quadrotor (1 − cos pulse, seeded horizontal direction
    /// and start), N.
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "X",
        default_value_t = 0.0
    )]
    gust: f64,
    /// Standard deviation of the measurement noise on the payload position (m), payload
    /// velocity (m/s) and cable direction (rad).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "X",
        default_value_t = 0.0
    )]
    noise: f64,
    /// Seed of the gust and the noise.
    #[arg(long, value_name = "S", default_value_t = 0)]
    seed: u64,
    /// Initial offset of the payload from the plan's start, world frame, m.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    offset: Option<String>,
    /// Integration step and control period, s.
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "H",
        default_value_t = 0.001
    )]
    step: f64,
    /// Feed forward the plan's jerk interpolated between step centres, with its slope as
    /// the snap (default: the plan's piecewise-constant jerk, snap 0 inside a step).
    #[arg(long)]
    smooth_jerk: bool,
}

#[derive(Debug, clap::Args)]
struct ReplanArgs {
    /// Scene file (TOML, or JSON with the same keys).
    scene: PathBuf,
    /// Number of events after the first plan.
    #[arg(long, value_name = "K", default_value_t = 10)]
    events: usize,
    /// Seed of the events (advance, obstacle and goal moves).
    #[arg(long, value_name = "S", default_value_t = 0)]
    seed: u64,
    /// One JSON object per event, then a summary line, instead of the table.
    #[arg(long)]
    json: bool,
    /// Draw the successive plans in one top view (replan_top.svg) into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Robot model.
    #[arg(long, value_enum, default_value_t = ModelArg::Polyfly)]
    model: ModelArg,
    /// Iteration limit of every solve.
    #[arg(long, value_name = "K", default_value_t = 1000)]
    max_iter: usize,
    /// Skip the cold plan of every event (no comparison).
    #[arg(long)]
    no_cold: bool,
    /// Largest horizontal move of the one obstacle moved per event, m.
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.05,
        allow_negative_numbers = true
    )]
    obstacle_move: f64,
    /// Largest horizontal move of the goal per event, m.
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.10,
        allow_negative_numbers = true
    )]
    goal_move: f64,
    /// Shortest and longest flight between two events, s.
    #[arg(
        long,
        value_name = "MIN,MAX",
        default_value = "0.1,0.3",
        allow_hyphen_values = true
    )]
    advance: String,
    /// Where the margin must hold (default: the scene's).
    #[arg(long, value_enum, value_name = "WHERE")]
    safety: Option<SafetyArg>,
    /// First barrier parameter of the warm re-plans.
    #[arg(long, value_name = "X", default_value_t = polyfly_planner::plan::RESOLVE_MU_INIT, allow_negative_numbers = true)]
    warm_mu: f64,
    /// How far the warm start pushes the shifted point and multipliers from their
    /// bounds (absolute and relative).
    #[arg(long, value_name = "X", default_value_t = polyfly_planner::plan::RESOLVE_PUSH, allow_negative_numbers = true)]
    warm_push: f64,
}

#[derive(Debug, clap::Args)]
struct CheckArgs {
    /// Scene files.
    #[arg(required = true)]
    scenes: Vec<PathBuf>,
}

/// Runs the command line and returns the exit code.
pub fn run<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { EXIT_USAGE } else { EXIT_OK };
            // Help and version go to stdout, errors to stderr (clap decides).
            let _ = e.print();
            return code;
        }
    };
    let code = match cli.command {
        Command::Plan(args) => plan::run(&args),
        Command::Check(args) => check::run(&args),
        Command::Render(args) => render::run(&args),
        Command::Bench(args) => bench::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Replan(args) => replan::run(&args),
    };
    let _ = std::io::stdout().flush();
    code
}

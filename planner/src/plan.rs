//! `plan()`: one PolyFly planning run — initial guess, NLP, dual warm start,
//! interior-point solve, trajectory and exact clearance report.

use std::time::Instant;

use polyfly_solver::{Settings, SolveStatus, Solver};
use thiserror::Error;

use crate::clearance::{clearance_report_with, ClearanceReport, StepDip};
use crate::guess::{initial_guess, GuessError, GuessOptions, InitialGuess};
use crate::nlp::{
    ActivationRule, DtChangeForm, HullRow, InteriorSample, NlpData, ObstacleData, PlanningNlp,
    RobotModel,
};
use crate::scene::{Safety, Scene, VelocityInit};
use crate::warm_start::{dual_warm_start, dual_warm_start_where, WarmStartReport};
use polyfly_dynamics::{pose_map, zoh_step, GRAVITY};

/// How to plan: the model, overrides of the scene's settings, and solver options.
#[derive(Clone, Debug)]
pub struct PlanOptions {
    /// Robot model of the NLP (`--model`).
    pub model: RobotModel,
    /// Perturbation seed of the initial guess (`--seed`); `None` = the unperturbed guess.
    pub seed: Option<u64>,
    /// Iteration limit (`--max-iter`; default 1000 as the authors).
    pub max_iter: usize,
    /// Overrides `planner.time_weight` (`--time-weight`).
    pub time_weight: Option<f64>,
    /// Overrides `planner.knots` (`--knots`).
    pub knots: Option<usize>,
    /// Overrides `planner.guess_weight` (`--guess-weight`).
    pub guess_weight: Option<f64>,
    /// Overrides the velocity initialisation of the guess (`--no-velocity-init` = `Zero`).
    pub velocity_init: Option<VelocityInit>,
    /// OBCA multipliers start at 0 as in the authors' code (`--cold-duals`) instead of
    /// the dual warm start (best multipliers at the guess).
    pub cold_duals: bool,
    /// Form of the `dt` change bound (default: the authors' squared form).
    pub dt_change_form: DtChangeForm,
    /// Apply the authors' obstacle activation rule (a no-op in every bundled scene).
    pub activation_rule: bool,
    /// Solver verbosity (Ipopt's `print_level`; 0 silent, 5 the iteration table).
    pub print_level: u8,
    /// Sub-samples per step of the continuous clearance audit.
    pub clearance_samples: usize,
    /// Keep the last knot inside the state box too (default; the authors bound knots
    /// `0..N−1` only, see [`NlpData::bound_last_knot`]).
    pub bound_last_knot: bool,
    /// Settings handed to the solver instead of [`PlanOptions::default_solver_settings`].
    pub solver_settings: Option<Settings>,
    /// Solver options `(name, value)` set in order over the settings of the solve
    /// (`solver_settings` or the defaults), with the names of
    /// [`Settings::set_option`] (`--solver-option NAME=VALUE`); an unknown name or a
    /// bad value is [`PlanError::InvalidOption`].
    pub solver_options: Vec<(String, String)>,
    /// Overrides `planner.safety` (`--safety`): collision rows at the knots only,
    /// or the margin certified over the whole motion.
    pub safety: Option<Safety>,
    /// The A* corridor of the initial guess (see [`GuessOptions::corridor`]; 0 = the
    /// A* path, the default). Multi-start ([`crate::multistart`]) sets it.
    pub guess_corridor: usize,
    /// Override of the guess's constant initial step, s (see
    /// [`GuessOptions::initial_dt`]; `None` = the scene's `planner.guess.initial_dt`).
    pub guess_initial_dt: Option<f64>,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            model: RobotModel::PolyFly,
            seed: None,
            max_iter: 1000,
            time_weight: None,
            knots: None,
            guess_weight: None,
            velocity_init: None,
            cold_duals: false,
            dt_change_form: DtChangeForm::Squared,
            activation_rule: true,
            print_level: 0,
            clearance_samples: 24,
            bound_last_knot: true,
            solver_settings: None,
            solver_options: Vec::new(),
            safety: None,
            guess_corridor: 0,
            guess_initial_dt: None,
        }
    }
}

impl PlanOptions {
    /// The settings of the solve: `solver_settings` (or the defaults) with
    /// `solver_options` set over them.
    pub fn solver_settings(&self) -> Result<Settings, PlanError> {
        let mut settings = self
            .solver_settings
            .clone()
            .unwrap_or_else(|| self.default_solver_settings());
        for (name, value) in &self.solver_options {
            settings
                .set_option(name, value)
                .map_err(|e| PlanError::InvalidOption {
                    option: "solver_options",
                    reason: e.to_string(),
                })?;
        }
        Ok(settings)
    }

    /// The solver settings `plan()` uses: Ipopt's defaults with `max_iter`, the
    /// optimality tolerance `tol` = 1e-6 (Ipopt's 1e-8 is below the round-off floor
    /// of this NLP's dual infeasibility: the iterates stall at ~7e-7 on maze_1),
    /// the authors' `acceptable_tol` = 1e-4, `mu_init` = [`WARM_MU_INIT`] unless
    /// `cold_duals`, and the absolute feasibility and
    /// complementarity tolerances tightened (1e-8, 1e-6) for both stops, so that a
    /// `solved` or `acceptable` plan meets the audit's numbers (dynamics defect
    /// ≤ 1e-5, bounds ≤ 1e-6, knot clearance ≥ margin − 1e-6).
    pub fn default_solver_settings(&self) -> Settings {
        let mut s = Settings::default();
        s.max_iter = self.max_iter;
        s.print_level = self.print_level;
        // One record per iteration: cheap, and it feeds the convergence plot.
        s.keep_history = true;
        s.tol = 1e-6;
        s.constr_viol_tol = 1e-8;
        s.compl_inf_tol = 1e-6;
        s.acceptable_tol = 1e-4;
        s.acceptable_constr_viol_tol = 1e-8;
        s.acceptable_compl_inf_tol = 1e-6;
        // With the warm-started duals the start is near-central already: a smaller first
        // barrier parameter (measured on the 12 bundled scenes: 0.05 keeps all Table I
        // times within 2 %, 0.1 lands maze_2 in a 5.02 s local optimum, 0.01 maze_6 at
        // 5.42 s). The cold start keeps Ipopt's (and the authors') 0.1.
        s.mu_init = if self.cold_duals { 0.1 } else { WARM_MU_INIT };
        // Ipopt's trial sequence of the inertia correction, not the solver's
        // default memory of failed decreases: with the memory (hold 8) maze_5 ends at
        // max_iter unperturbed (measured at d100fdc; `infeasible` from seed 2 at
        // 615c471). The δw = 0 probes of a perturbed streak back off up to 32
        // iterations, and the Newton step is refined only when its residual asks for
        // it (`min_refinement_steps` 0): measured at d100fdc on the 12 scenes × 3
        // guesses (unperturbed, seeds 1, 2), against probes every third iteration
        // and one forced refinement step: knots — iterations 0.959× (geometric
        // mean), factorizations 16604 → 13965 (−16 %), T more than 0.1 % lower on
        // 12 solves and higher on 4 (worst +3.5 %); continuous — iterations 0.955×,
        // factorizations 31154 → 26460 (−15 %), T lower on 8 and higher on 9 (worst
        // +0.7 %); every solve solved.
        s.perturbation_hold_max = 0;
        s.unperturbed_probe_gap_max = 32;
        s.min_refinement_steps = 0;
        // A crawl (short steps under a large δw, the multipliers growing) is ended
        // after 10 such steps by a least-squares multiplier estimate: see
        // docs/benchmarks.md, "Re-measured at a3f7c41 (session 11)".
        s.crawl_reset_iters = CRAWL_RESET_ITERS;
        s
    }
}

/// Consecutive short, regularized steps after which the planner's solves
/// re-estimate their constraint multipliers (`Settings::crawl_reset_iters`).
pub const CRAWL_RESET_ITERS: usize = 10;

/// The first barrier parameter of a warm-started solve.
pub const WARM_MU_INIT: f64 = 0.05;

/// Under continuous safety, how far (m) below the margin the certificate may
/// fall before rows are added inside a step (and the plan counts as certified
/// at `margin − CONTINUOUS_TOLERANCE`).
pub const CONTINUOUS_TOLERANCE: f64 = 5e-4;

/// After the knot-only solve, the (part, obstacle) pairs that come within this
/// (m) of the margin are watched (see [`SCREEN_BAND`]), not only those that cut.
pub const PROTECT_BAND: f64 = 0.01;

/// A watched (part, obstacle) pair gets a collision block at the middle of every
/// step where it comes within this (m) of the margin.
pub const SCREEN_BAND: f64 = 0.2;

/// Under continuous safety, a position (m) or velocity (m/s) that leaves its
/// bound inside a step by more than this gets that step's hull rows.
pub const BOUND_TOLERANCE: f64 = 1e-6;

/// The watched pairs get samples inside a step so that no body travels more
/// than this (m, chord between knots, up to 3 samples per step) between two.
pub const SAMPLE_SPACING: f64 = 0.1;

/// Under continuous safety, the most re-solves with added interior rows.
pub const MAX_SAFETY_ROUNDS: usize = 6;

/// Interior samples closer than this (fraction of a step) to an existing one of
/// the same (step, part, obstacle) are not added again.
const FRACTION_SPACING: f64 = 0.02;

/// The status of a plan, as the command line reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PlanStatus {
    /// Converged to the tolerance.
    Solved,
    /// Stopped at the acceptable level (feasibility still to the audit's tolerance).
    Acceptable,
    /// The iteration limit was reached.
    MaxIterations,
    /// The time limit was reached.
    TimeLimit,
    /// The solver found the problem locally infeasible (or restoration failed).
    Infeasible,
    /// The solver stopped on a numerical failure.
    NumericalError,
}

impl PlanStatus {
    /// The command-line spelling (`solved`, `acceptable`, `max_iterations`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            PlanStatus::Solved => "solved",
            PlanStatus::Acceptable => "acceptable",
            PlanStatus::MaxIterations => "max_iterations",
            PlanStatus::TimeLimit => "time_limit",
            PlanStatus::Infeasible => "infeasible",
            PlanStatus::NumericalError => "numerical_error",
        }
    }
    /// Every status, in declaration order.
    pub const ALL: [PlanStatus; 6] = [
        PlanStatus::Solved,
        PlanStatus::Acceptable,
        PlanStatus::MaxIterations,
        PlanStatus::TimeLimit,
        PlanStatus::Infeasible,
        PlanStatus::NumericalError,
    ];
    /// The status of its command-line spelling ([`PlanStatus::as_str`]).
    pub fn parse(s: &str) -> Option<PlanStatus> {
        PlanStatus::ALL.into_iter().find(|p| p.as_str() == s)
    }
    /// `solved` or `acceptable`.
    pub fn is_success(self) -> bool {
        matches!(self, PlanStatus::Solved | PlanStatus::Acceptable)
    }
    fn from_solver(s: SolveStatus) -> Self {
        match s {
            SolveStatus::Solved => PlanStatus::Solved,
            SolveStatus::SolvedToAcceptableLevel => PlanStatus::Acceptable,
            SolveStatus::MaxIterations => PlanStatus::MaxIterations,
            SolveStatus::MaxWallTime => PlanStatus::TimeLimit,
            SolveStatus::LocalInfeasibility | SolveStatus::RestorationFailed => {
                PlanStatus::Infeasible
            }
            _ => PlanStatus::NumericalError,
        }
    }
}

impl std::fmt::Display for PlanStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Solver statistics of a plan.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanStats {
    /// The solver's own status.
    pub solver_status: SolveStatus,
    /// Interior-point iterations (restoration included).
    pub iterations: usize,
    /// Wall time of the whole `plan()` call, initial guess included, s.
    pub total_time_s: f64,
    /// Wall time of the initial guess, s.
    pub guess_time_s: f64,
    /// Wall time of the dual warm start, s.
    pub warm_start_time_s: f64,
    /// Wall time of the interior-point solves (all rounds), s.
    pub solve_time_s: f64,
    /// Solves run: 1, plus the re-solves with rows added inside steps under
    /// continuous safety.
    pub safety_rounds: usize,
    /// Collision blocks inside steps in the final NLP.
    pub interior_blocks: usize,
    /// State-bound (hull) rows inside steps in the final NLP.
    pub hull_rows: usize,
    /// Time of the solver spent in the NLP callbacks, s.
    pub function_eval_time_s: f64,
    /// KKT factorizations of all solves (restoration included); `None` when the
    /// solver does not report them (Ipopt through its C interface).
    pub factorizations: Option<usize>,
    /// Time of the solver spent in linear algebra (factorizations and solves), s;
    /// `None` when the solver does not report it.
    pub linear_algebra_time_s: Option<f64>,
    /// Number of variables and rows of the NLP.
    pub n_variables: usize,
    /// Number of rows of the NLP.
    pub n_constraints: usize,
    /// Largest row or bound violation at the end (solver's measure).
    pub constraint_violation: f64,
    /// Unscaled dual infeasibility at the end.
    pub dual_infeasibility: f64,
}

/// Independent checks of the returned trajectory against the NLP's constraints.
#[derive(Clone, Debug, PartialEq)]
pub struct FeasibilityReport {
    /// Largest `|x_{k+1} − Φ(x_k, u_k, dt_k)|` over the steps (exact ZOH).
    pub dynamics_defect: f64,
    /// Largest violation of the state bounds (every knot 0..=N), jerk and dt bounds.
    pub bound_violation: f64,
    /// Largest `|x_0 − start|`.
    pub start_error: f64,
    /// Largest amount by which `|x_N − goal|` exceeds the tolerance (rest conditions included).
    pub goal_excess: f64,
    /// Largest violation of the `dt` change bound.
    pub dt_change_violation: f64,
    /// Largest violation of the position and velocity bounds over the continuous
    /// motion between the knots (exact extrema of the polynomials; the
    /// acceleration is linear in a step, so its bound holds where the knots' does).
    pub continuous_bound_violation: f64,
}

/// A planned trajectory and everything measured about it.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Scene name.
    pub scene: String,
    /// Robot model of the NLP.
    pub model: RobotModel,
    /// Outcome of the solve.
    pub status: PlanStatus,
    /// Step durations (N), s.
    pub dt: Vec<f64>,
    /// Knot times (N+1), `t[0] = 0`, s.
    pub t: Vec<f64>,
    /// Payload positions (N+1), m.
    pub payload_position: Vec<[f64; 3]>,
    /// Payload velocities (N+1), m/s.
    pub payload_velocity: Vec<[f64; 3]>,
    /// Payload accelerations (N+1), m/s².
    pub payload_acceleration: Vec<[f64; 3]>,
    /// Jerk on each step (N), m/s³.
    pub jerk: Vec<[f64; 3]>,
    /// Unit cable direction, quadrotor → payload (N+1), quasi-static.
    pub cable_direction: Vec<[f64; 3]>,
    /// Centre of the quadrotor box (N+1), m.
    pub quad_position: Vec<[f64; 3]>,
    /// Quadrotor attitude (N+1) as a unit quaternion (w, x, y, z), `w ≥ 0`, yaw 0.
    pub quad_attitude_wxyz: Vec<[f64; 4]>,
    /// Flight time `T = Σ dt`, s.
    pub duration_s: f64,
    /// Length of the polyline through the N+1 payload knots, m.
    pub path_length_m: f64,
    /// Final objective value.
    pub objective: f64,
    /// Solver statistics.
    pub stats: PlanStats,
    /// The dual warm start (`None` with `cold_duals`).
    pub warm_start: Option<WarmStartReport>,
    /// The safety the plan was made under (`planner.safety` or `--safety`).
    pub safety: Safety,
    /// The margin β the plan keeps, m.
    pub margin_m: f64,
    /// Exact clearance of every true robot part to every obstacle, and the certificate.
    pub clearance: ClearanceReport,
    /// Constraint checks of the trajectory.
    pub feasibility: FeasibilityReport,
    /// The guess positions the NLP started from (N+1), m.
    pub guess_positions: Vec<[f64; 3]>,
    /// The final primal vector of the NLP (for re-solves).
    pub x: Vec<f64>,
    /// The final row multipliers of the NLP.
    pub lambda: Vec<f64>,
    /// The final lower-bound multipliers of the NLP's variables.
    pub z_l: Vec<f64>,
    /// The final upper-bound multipliers of the NLP's variables.
    pub z_u: Vec<f64>,
    /// The collision blocks inside steps of the final NLP (continuous safety).
    pub interior: Vec<InteriorSample>,
    /// The hull rows of the final NLP (continuous safety).
    pub hull: Vec<HullRow>,
    /// Where the variables and rows of the final NLP live (to read `x`, `lambda`,
    /// `z_l` and `z_u`).
    pub layout: crate::nlp::Layout,
    /// The solver's per-iteration records (for the convergence plot), when the
    /// solver settings keep them (the default settings do).
    pub history: Option<Vec<polyfly_solver::IterationRecord>>,
}

/// Why `plan()` could not run (a solver that does not converge is not an error:
/// it gives a [`Plan`] with its status).
#[derive(Debug, Error)]
pub enum PlanError {
    /// An option is out of range.
    #[error("invalid option {option}: {reason}")]
    InvalidOption {
        /// The option.
        option: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// The initial guess could not be built.
    #[error("initial guess: {0}")]
    Guess(#[from] GuessError),
    /// The solver refused the NLP or the settings.
    #[error("solver setup: {0}")]
    Setup(#[from] polyfly_solver::SetupError),
}

/// The scene with the overrides of `opts` applied.
pub(crate) fn effective_scene(scene: &Scene, opts: &PlanOptions) -> Result<Scene, PlanError> {
    let mut s = scene.clone();
    if let Some(w) = opts.time_weight {
        if !(w.is_finite() && w >= 0.0) {
            return Err(PlanError::InvalidOption {
                option: "time_weight",
                reason: format!("{w} is not a finite number ≥ 0"),
            });
        }
        s.planner.time_weight = w;
    }
    if let Some(n) = opts.knots {
        if n < 2 {
            return Err(PlanError::InvalidOption {
                option: "knots",
                reason: format!("{n} < 2"),
            });
        }
        s.planner.knots = n;
        if let Err(e) = crate::scene::check_problem_size(&s) {
            return Err(PlanError::InvalidOption {
                option: "knots",
                reason: e.to_string(),
            });
        }
    }
    if let Some(w) = opts.guess_weight {
        if !(w.is_finite() && w >= 0.0) {
            return Err(PlanError::InvalidOption {
                option: "guess_weight",
                reason: format!("{w} is not a finite number ≥ 0"),
            });
        }
        s.planner.guess_weight = w;
    }
    if let Some(safety) = opts.safety {
        s.planner.safety = safety;
    }
    if let Some(v) = opts.velocity_init {
        s.guess.velocity_init = v;
    }
    if opts.max_iter == 0 {
        return Err(PlanError::InvalidOption {
            option: "max_iter",
            reason: "must be at least 1".into(),
        });
    }
    Ok(s)
}

/// The NLP data of a scene for a model, pulled toward `guess_positions` (N+1).
pub fn nlp_data(
    scene: &Scene,
    model: RobotModel,
    guess_positions: Vec<[f64; 3]>,
    opts: &PlanOptions,
) -> NlpData {
    let p = &scene.planner;
    NlpData {
        knots: p.knots,
        start: scene.start,
        start_motion: scene.start_motion,
        goal: scene.goal.position,
        goal_tolerance: scene.goal.tolerance,
        position_min: scene.limits.position_min,
        position_max: scene.limits.position_max,
        velocity_max: scene.limits.velocity,
        acceleration_max: scene.limits.acceleration,
        jerk_max: scene.limits.jerk,
        dt_min: p.dt_min,
        dt_max: p.dt_max,
        dt_max_change: p.dt_max_change,
        dt_change_form: opts.dt_change_form,
        guess_weight: p.guess_weight,
        input_smoothness_weight: p.input_smoothness_weight,
        time_weight: p.time_weight,
        dt_change_weight: p.dt_change_weight,
        margin: p.margin,
        gravity: GRAVITY,
        obstacles: scene.obstacles.iter().map(obstacle_data).collect(),
        parts: model.planning_parts(&scene.robot),
        guess_positions,
        activation: opts.activation_rule.then(ActivationRule::default),
        bound_last_knot: opts.bound_last_knot,
    }
}

fn obstacle_data(o: &crate::scene::Obstacle) -> ObstacleData {
    let vertices = o
        .polytope()
        .map(|p| p.vertices().to_vec())
        .unwrap_or_default();
    let n = vertices.len().max(1) as f64;
    let mut center = [0.0; 3];
    for v in &vertices {
        for d in 0..3 {
            center[d] += v[d] / n;
        }
    }
    ObstacleData {
        name: o.name.clone(),
        normals: o.a.clone(),
        offsets: o.b.clone(),
        center,
        vertices,
    }
}

/// An NLP ready to solve: built from a scene's initial guess, with the dual warm start applied.
#[derive(Clone, Debug)]
pub struct PreparedNlp {
    /// The scene with the options' overrides applied.
    pub scene: Scene,
    /// The initial guess.
    pub guess: InitialGuess,
    /// The NLP, its starting point set.
    pub nlp: PlanningNlp,
    /// The warm start (`None` with `cold_duals`).
    pub warm_start: Option<WarmStartReport>,
    /// Wall time of the guess, s.
    pub guess_time_s: f64,
    /// Collision blocks inside steps the NLP already has (empty for a plan from
    /// scratch; a re-plan carries the previous plan's over).
    pub interior: Vec<InteriorSample>,
    /// Hull rows the NLP already has (as `interior`).
    pub hull: Vec<HullRow>,
    /// The starting point is a previous primal–dual solution (its multipliers
    /// set): the first solve uses these warm-start measures (`None`: a cold start).
    pub resume: Option<crate::session::WarmSettings>,
}

/// Builds the initial guess, the NLP and its starting point (warm-started duals
/// unless `cold_duals`), without solving.
pub fn prepare_nlp(scene: &Scene, opts: &PlanOptions) -> Result<PreparedNlp, PlanError> {
    let t0 = Instant::now();
    let scene = effective_scene(scene, opts)?;
    let guess = initial_guess(
        &scene,
        &GuessOptions {
            seed: opts.seed,
            corridor: opts.guess_corridor,
            initial_dt: opts.guess_initial_dt,
            ..GuessOptions::default()
        },
    )?;
    let guess_time_s = t0.elapsed().as_secs_f64();
    let n = scene.planner.knots;
    let data = nlp_data(&scene, opts.model, guess.positions.clone(), opts);
    let mut nlp = PlanningNlp::new(data);
    let states: Vec<[f64; 9]> = (0..=n)
        .map(|k| {
            let mut s = [0.0; 9];
            s[..3].copy_from_slice(&guess.positions[k]);
            s[3..6].copy_from_slice(&guess.velocities[k]);
            s[6..].copy_from_slice(&guess.accelerations[k]);
            if k == 0 {
                // The guess starts at rest; a re-plan in flight starts moving.
                s = scene.start_state();
            }
            s
        })
        .collect();
    let mut x0 = nlp.pack_initial_point(&states, &guess.jerks, &guess.dt);
    let warm_start = if opts.cold_duals {
        None
    } else {
        Some(dual_warm_start(&nlp, &mut x0))
    };
    nlp.set_initial_point(x0);
    Ok(PreparedNlp {
        scene,
        guess,
        nlp,
        warm_start,
        guess_time_s,
        interior: Vec::new(),
        hull: Vec::new(),
        resume: None,
    })
}

/// Plans the scene: the initial guess, the NLP, the dual warm start, the solve and
/// the exact clearance report. Deterministic: the same scene, options and seed
/// give a bit-identical trajectory.
pub fn plan(scene: &Scene, opts: &PlanOptions) -> Result<Plan, PlanError> {
    let t0 = Instant::now();
    let prepared = prepare_nlp(scene, opts)?;
    solve_prepared(prepared, opts, t0)
}

/// Solves a prepared NLP and reads out the plan; `t0` is when planning started.
pub fn solve_prepared(
    prepared: PreparedNlp,
    opts: &PlanOptions,
    t0: Instant,
) -> Result<Plan, PlanError> {
    solve_prepared_with(prepared, opts, t0, |nlp, settings| {
        Ok(Solver::new(nlp, settings)?.solve())
    })
}

/// As [`solve_prepared`], with `solve` as the NLP solver (the settings are those
/// `solve_prepared` would use); see the `backend` module of the `polyfly` crate for Ipopt.
///
/// Under [`Safety::Continuous`] the solve is repeated while the certificate of
/// the clearance report is below `margin − CONTINUOUS_TOLERANCE` somewhere: each
/// round adds collision blocks inside the steps (see `add_interior_samples`:
/// at every cut, and over the whole stretch where a watched pair is near) and
/// re-solves warm from the previous solution (its multipliers carried over,
/// dual warm starts for the new blocks, `warm_resolve_settings`), at most
/// [`MAX_SAFETY_ROUNDS`] times.
pub fn solve_prepared_with<E>(
    prepared: PreparedNlp,
    opts: &PlanOptions,
    t0: Instant,
    mut solve: impl FnMut(PlanningNlp, Settings) -> Result<polyfly_solver::SolveResult, E>,
) -> Result<Plan, E>
where
    E: From<PlanError>,
{
    let PreparedNlp {
        scene,
        guess,
        nlp,
        warm_start,
        guess_time_s,
        interior,
        hull,
        resume,
    } = prepared;
    let mut warm_start_time_s = warm_start.as_ref().map_or(0.0, |w| w.time_s);
    let data = nlp.data().clone();
    let mut layout = nlp.layout().clone();
    let mut dims = polyfly_solver::NlpProblem::dims(&nlp);
    let settings = opts.solver_settings()?;
    let continuous = scene.planner.safety == Safety::Continuous;
    let mut first_settings = settings.clone();
    if let Some(warm) = &resume {
        warm_resolve_settings(&mut first_settings, warm);
    }
    let ts = Instant::now();
    let mut result = solve(nlp, first_settings)?;
    let mut iterations = result.iterations;
    let mut eval_time = result.stats.function_eval_time;
    let mut linear_algebra = LinearAlgebraTally::default();
    linear_algebra.add(&result);
    let mut rounds = 1;
    let mut interior = interior;
    // The pairs already sampled inside steps stay watched.
    let mut hot: std::collections::BTreeSet<(usize, usize)> =
        interior.iter().map(|s| (s.part, s.obstacle)).collect();
    let mut hull = hull;
    let mut solve_time_s = ts.elapsed().as_secs_f64();
    let report = |traj: &Trajectory, refine_to: f64, list_below: f64| {
        traj.clearance(&scene, opts.clearance_samples, refine_to, list_below)
    };
    let floor = data.margin - CONTINUOUS_TOLERANCE;
    let (traj, clearance) = loop {
        let traj = Trajectory::from_x(&layout, &result.x);
        // The paper's formulation, or a solve that did not converge: the report
        // refined at the sampled minimum only (a tight certificate of a trajectory
        // that cuts through obstacles everywhere would cost bisections without end).
        if !continuous || !result.status.is_success() {
            let clearance = report(&traj, f64::NEG_INFINITY, f64::NEG_INFINITY);
            break (traj, clearance);
        }
        // A cheap pass (the exact distance at the sub-samples) finds the close
        // approaches and the cuts; the tight certificate is computed only when the
        // cheap pass finds no cut.
        let screen = report(&traj, f64::NEG_INFINITY, data.margin + SCREEN_BAND);
        let mut cuts = dips_below(&screen.dips, floor);
        let mut clearance = screen.clone();
        if cuts.is_empty() || rounds > MAX_SAFETY_ROUNDS {
            clearance = report(&traj, floor, floor);
            cuts = dips_below(&clearance.dips, floor);
        }
        let bound_violations = traj.bound_violations(&data, BOUND_TOLERANCE);
        tracing::debug!(
            round = rounds,
            status = ?result.status,
            iterations = result.iterations,
            duration_s = traj.dts.iter().sum::<f64>(),
            sampled_min_m = clearance.min_continuous_m,
            cuts = cuts.len(),
            interior = interior.len(),
            bound_violations = bound_violations.len(),
            "continuous safety round"
        );
        if (cuts.is_empty() && bound_violations.is_empty()) || rounds > MAX_SAFETY_ROUNDS {
            break (traj, clearance);
        }
        // The pairs that cut, and (first round) those that come within the
        // protection band of the margin, are watched from now on.
        let protect = if rounds == 1 {
            data.margin + PROTECT_BAND
        } else {
            floor
        };
        for d in screen.dips.iter().chain(&cuts) {
            if d.distance_m < protect {
                hot.insert((d.part, d.obstacle));
            }
        }
        let before = (interior.len(), hull.len());
        let travel = traj.step_travel(&scene);
        add_interior_samples(&mut interior, &screen.dips, &cuts, &hot, &travel, &data);
        // A bound left inside a step: its control points are held within the
        // bound from now on (a sufficient condition: the convex-hull property).
        for &(step, component, _) in &bound_violations {
            let points: &[usize] = if component < 3 { &[0, 1] } else { &[2] };
            for &point in points {
                let row = HullRow {
                    step,
                    axis: component % 3,
                    point,
                };
                if !hull.contains(&row) {
                    hull.push(row);
                }
            }
        }
        if (interior.len(), hull.len()) == before {
            break (traj, clearance);
        }
        // Re-pose and re-solve from the previous solution.
        let tw = Instant::now();
        let mut next = PlanningNlp::with_samples(data.clone(), &interior, &hull);
        let (x0, multipliers) = carry_over(&layout, next.layout(), &result);
        let mut x0 = x0;
        let new_blocks =
            |b: &crate::nlp::CollisionBlock| !layout.blocks.iter().any(|o| same_block(o, b));
        dual_warm_start_where(&next, &mut x0, new_blocks);
        next.set_initial_point(x0);
        next.set_initial_multipliers(Some(multipliers));
        warm_start_time_s += tw.elapsed().as_secs_f64();
        layout = next.layout().clone();
        dims = polyfly_solver::NlpProblem::dims(&next);
        let ts = Instant::now();
        let mut resolve_settings = settings.clone();
        warm_resolve_settings(&mut resolve_settings, &Default::default());
        result = solve(next, resolve_settings)?;
        solve_time_s += ts.elapsed().as_secs_f64();
        iterations += result.iterations;
        eval_time += result.stats.function_eval_time;
        linear_algebra.add(&result);
        rounds += 1;
    };
    let x = result.x.clone();
    let feasibility = traj.feasibility(&data);
    let total_time_s = t0.elapsed().as_secs_f64();
    Ok(Plan {
        scene: scene.name.clone(),
        model: opts.model,
        status: PlanStatus::from_solver(result.status),
        t: traj.times(),
        duration_s: traj.dts.iter().sum(),
        path_length_m: traj.path_length(),
        cable_direction: traj
            .accelerations
            .iter()
            .map(|a| pose_map(a, GRAVITY).q)
            .collect(),
        quad_position: traj.quad_positions(&scene),
        quad_attitude_wxyz: traj
            .accelerations
            .iter()
            .map(|a| quaternion_wxyz(&pose_map(a, GRAVITY).quad))
            .collect(),
        dt: traj.dts.clone(),
        payload_position: traj.positions.clone(),
        payload_velocity: traj.velocities.clone(),
        payload_acceleration: traj.accelerations.clone(),
        jerk: traj.jerks.clone(),
        objective: result.objective,
        stats: PlanStats {
            solver_status: result.status,
            iterations,
            total_time_s,
            guess_time_s,
            warm_start_time_s,
            solve_time_s,
            safety_rounds: rounds,
            interior_blocks: interior.len(),
            hull_rows: hull.len(),
            function_eval_time_s: eval_time.as_secs_f64(),
            factorizations: linear_algebra
                .reported
                .then_some(linear_algebra.factorizations),
            linear_algebra_time_s: linear_algebra.reported.then_some(linear_algebra.time_s),
            n_variables: dims.n,
            n_constraints: dims.m,
            constraint_violation: result.constraint_violation,
            dual_infeasibility: result.dual_infeasibility,
        },
        warm_start,
        safety: scene.planner.safety,
        margin_m: data.margin,
        clearance,
        feasibility,
        guess_positions: guess.positions.clone(),
        x,
        lambda: result.lambda,
        z_l: result.z_l,
        z_u: result.z_u,
        interior,
        hull,
        layout,
        history: result.history,
    })
}

/// The interior samples that one round of constraint generation adds: at every
/// cut, its closest point and the quarter points of its step; and for every
/// watched (part, obstacle) pair, the midpoint of every step where that pair
/// comes within [`SCREEN_BAND`] of the margin. Watching the pair over the whole
/// stretch of steps near the obstacle, not only at the step that cut, keeps the
/// next solve from moving the cut to a neighbouring step (the knots slide along
/// the path when the step lengths change).
fn add_interior_samples(
    interior: &mut Vec<InteriorSample>,
    near: &[StepDip],
    cuts: &[StepDip],
    hot: &std::collections::BTreeSet<(usize, usize)>,
    travel: &[f64],
    data: &NlpData,
) {
    let mut wanted = Vec::new();
    for cut in cuts {
        wanted.push((cut.step, cut.part, cut.obstacle, cut.fraction));
        wanted.extend([0.25, 0.5, 0.75].map(|s| (cut.step, cut.part, cut.obstacle, s)));
    }
    for d in near {
        if hot.contains(&(d.part, d.obstacle)) {
            let inner = ((travel[d.step] / SAMPLE_SPACING).ceil() as usize).clamp(2, 4) - 1;
            for i in 1..=inner {
                let fraction = i as f64 / (inner + 1) as f64;
                wanted.push((d.step, d.part, d.obstacle, fraction));
            }
        }
    }
    for (step, part, obstacle, fraction) in wanted {
        // The NLP's part that stands for the true part (one box for PolySingle).
        let part = part.min(data.parts.len() - 1);
        let taken = interior.iter().any(|s| {
            s.step == step
                && s.part == part
                && s.obstacle == obstacle
                && (s.fraction - fraction).abs() < FRACTION_SPACING
        });
        if !taken {
            interior.push(InteriorSample {
                step,
                obstacle,
                part,
                fraction,
            });
        }
    }
}

/// The collision blocks inside steps that a warm start from `states` (N+1 knot
/// states), `jerks` and `dts` needs beyond those carried over from the previous
/// plan: the rule of a constraint-generation round ([`add_interior_samples`])
/// applied to the starting point for the (part, obstacle) pairs that cut it; and
/// the (step, NLP part, obstacle) triples that come within [`SCREEN_BAND`] of the
/// margin there (where carried samples still matter).
pub(crate) fn samples_at_start(
    scene: &Scene,
    data: &NlpData,
    states: &[[f64; 9]],
    jerks: &[[f64; 3]],
    dts: &[f64],
    clearance_samples: usize,
) -> (Vec<InteriorSample>, Vec<(usize, usize, usize)>) {
    let pick =
        |j: usize| -> Vec<[f64; 3]> { states.iter().map(|x| [x[j], x[j + 1], x[j + 2]]).collect() };
    let traj = Trajectory {
        positions: pick(0),
        velocities: pick(3),
        accelerations: pick(6),
        jerks: jerks.to_vec(),
        dts: dts.to_vec(),
    };
    let screen = traj.clearance(
        scene,
        clearance_samples,
        f64::NEG_INFINITY,
        data.margin + SCREEN_BAND,
    );
    let cuts = dips_below(&screen.dips, data.margin - CONTINUOUS_TOLERANCE);
    // Only the pairs that cut the starting point: the stretches the previous plan
    // watched keep its samples (the caller carries them over).
    let hot: std::collections::BTreeSet<(usize, usize)> =
        cuts.iter().map(|d| (d.part, d.obstacle)).collect();
    let mut interior = Vec::new();
    let travel = traj.step_travel(scene);
    add_interior_samples(&mut interior, &screen.dips, &cuts, &hot, &travel, data);
    let near = screen
        .dips
        .iter()
        .map(|d| (d.step, d.part.min(data.parts.len() - 1), d.obstacle))
        .collect();
    (interior, near)
}

/// The dips of a clearance report below `floor` (m): the cuts.
fn dips_below(dips: &[StepDip], floor: f64) -> Vec<StepDip> {
    dips.iter()
        .filter(|d| d.distance_m < floor)
        .copied()
        .collect()
}

/// Factorizations and linear-algebra time summed over the solves of a plan.
#[derive(Default)]
struct LinearAlgebraTally {
    factorizations: usize,
    time_s: f64,
    /// Every solve reported them (a solver that ran iterations without a
    /// factorization does not count them: Ipopt's C interface).
    reported: bool,
    solves: usize,
}

impl LinearAlgebraTally {
    fn add(&mut self, r: &polyfly_solver::SolveResult) {
        let reported = r.stats.n_factorizations > 0 || r.iterations == 0;
        self.reported = reported && (self.solves == 0 || self.reported);
        self.solves += 1;
        self.factorizations += r.stats.n_factorizations;
        self.time_s += r.stats.linear_algebra_time.as_secs_f64();
    }
}

/// The first barrier parameter of a re-solve from a solution (continuous safety).
pub const RESOLVE_MU_INIT: f64 = 1e-4;

/// How far (absolute and relative) a re-solve pushes the previous solution and
/// its bound multipliers into the interior (Ipopt's `warm_start_*_push|frac`).
pub const RESOLVE_PUSH: f64 = 1e-3;

/// A re-solve starts from the previous primal–dual solution: the carried-over
/// multipliers are used (not least-squares estimates), the point and the slacks
/// are pushed only [`RESOLVE_PUSH`] from their bounds (the cold 1e-2 moved every
/// active distance row by a centimetre), and μ starts at [`RESOLVE_MU_INIT`].
/// Measured on ceiling_wall: the second and third solves took 365 and 239
/// iterations with the cold rule, 37 and 29 with this one.
fn warm_resolve_settings(s: &mut Settings, warm: &crate::session::WarmSettings) {
    s.mu_init = warm.mu_init;
    s.warm_start_init_point = true;
    s.warm_start_bound_push = warm.bound_push;
    s.warm_start_bound_frac = warm.bound_push.min(0.5);
    s.warm_start_slack_bound_push = warm.bound_push;
    s.warm_start_slack_bound_frac = warm.bound_push.min(0.5);
    s.warm_start_mult_bound_push = warm.bound_push;
}

/// Whether two blocks are the same (time, obstacle, part).
fn same_block(a: &crate::nlp::CollisionBlock, b: &crate::nlp::CollisionBlock) -> bool {
    a.knot == b.knot && a.fraction == b.fraction && a.obstacle == b.obstacle && a.part == b.part
}

/// The previous solution in the new layout: the states, jerks, steps and the
/// multipliers of the blocks both layouts have are copied; new blocks start at
/// zero (the caller fills their `λ` from Clarabel), and so do their row and bound
/// multipliers.
fn carry_over(
    old: &crate::nlp::Layout,
    new: &crate::nlp::Layout,
    result: &polyfly_solver::SolveResult,
) -> (Vec<f64>, polyfly_solver::InitialMultipliers) {
    let mut x = vec![0.0; new.n];
    let mut z_l = vec![0.0; new.n];
    let mut z_u = vec![0.0; new.n];
    let mut lambda = vec![0.0; new.m()];
    let mut copy_var = |from: usize, to: usize| {
        x[to] = result.x[from];
        z_l[to] = result.z_l[from];
        z_u[to] = result.z_u[from];
    };
    for k in 0..=old.steps {
        let width = if k < old.steps { 13 } else { 9 };
        for j in 0..width {
            copy_var(old.knot_start[k] + j, new.knot_start[k] + j);
        }
    }
    // Rows before the first block of each kind keep their order within a step:
    // map them by kind.
    let mut old_rows = std::collections::HashMap::new();
    for (r, kind) in old.rows.iter().enumerate() {
        if !matches!(
            kind,
            crate::nlp::RowKind::Dist(_)
                | crate::nlp::RowKind::Rot(..)
                | crate::nlp::RowKind::Norm(_)
        ) {
            old_rows.insert(*kind, r);
        }
    }
    for (r, kind) in new.rows.iter().enumerate() {
        if let Some(&o) = old_rows.get(kind) {
            lambda[r] = result.lambda[o];
        }
    }
    for nb in &new.blocks {
        if let Some(ob) = old.blocks.iter().find(|ob| same_block(ob, nb)) {
            let len = nb.lam_b - nb.lam_o + 6;
            for j in 0..len {
                copy_var(ob.lam_o + j, nb.lam_o + j);
            }
            for r in 0..5 {
                lambda[nb.row + r] = result.lambda[ob.row + r];
            }
        }
    }
    (x, polyfly_solver::InitialMultipliers { lambda, z_l, z_u })
}

/// The trajectory read out of an NLP vector.
struct Trajectory {
    positions: Vec<[f64; 3]>,
    velocities: Vec<[f64; 3]>,
    accelerations: Vec<[f64; 3]>,
    jerks: Vec<[f64; 3]>,
    dts: Vec<f64>,
}

impl Trajectory {
    fn from_x(l: &crate::nlp::Layout, x: &[f64]) -> Self {
        let n = l.steps;
        let v3 = |i: usize| [x[i], x[i + 1], x[i + 2]];
        Trajectory {
            positions: (0..=n).map(|k| v3(l.x(k, 0))).collect(),
            velocities: (0..=n).map(|k| v3(l.x(k, 3))).collect(),
            accelerations: (0..=n).map(|k| v3(l.x(k, 6))).collect(),
            jerks: (0..n).map(|k| v3(l.u(k, 0))).collect(),
            dts: (0..n).map(|k| x[l.dt(k)]).collect(),
        }
    }

    fn times(&self) -> Vec<f64> {
        let mut t = Vec::with_capacity(self.dts.len() + 1);
        let mut acc = 0.0;
        t.push(0.0);
        for dt in &self.dts {
            acc += dt;
            t.push(acc);
        }
        t
    }

    fn path_length(&self) -> f64 {
        self.positions
            .windows(2)
            .map(|w| {
                ((w[1][0] - w[0][0]).powi(2)
                    + (w[1][1] - w[0][1]).powi(2)
                    + (w[1][2] - w[0][2]).powi(2))
                .sqrt()
            })
            .sum()
    }

    /// The longest chord (m) a body's centre travels in each step (payload or
    /// quadrotor: the quadrotor also swings with the cable).
    fn step_travel(&self, scene: &Scene) -> Vec<f64> {
        let quad = self.quad_positions(scene);
        let chord = |a: &[f64; 3], b: &[f64; 3]| {
            ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
        };
        (0..self.dts.len())
            .map(|k| {
                chord(&self.positions[k], &self.positions[k + 1]).max(chord(&quad[k], &quad[k + 1]))
            })
            .collect()
    }

    /// The exact clearance report of this motion (see [`clearance_report_with`]).
    fn clearance(
        &self,
        scene: &Scene,
        samples_per_step: usize,
        refine_to: f64,
        list_below: f64,
    ) -> ClearanceReport {
        clearance_report_with(
            scene,
            &self.positions,
            &self.velocities,
            &self.accelerations,
            &self.jerks,
            &self.dts,
            samples_per_step,
            refine_to,
            list_below,
        )
    }

    fn quad_positions(&self, scene: &Scene) -> Vec<[f64; 3]> {
        let off = scene.robot.cable_length + scene.robot.quad_half_extents[2];
        self.positions
            .iter()
            .zip(&self.accelerations)
            .map(|(p, a)| {
                let q = pose_map(a, GRAVITY).q;
                [p[0] - off * q[0], p[1] - off * q[1], p[2] - off * q[2]]
            })
            .collect()
    }

    /// The payload state `[p, v, a]` at knot `k`.
    fn state(&self, k: usize) -> [f64; 9] {
        let (p, v, a) = (self.positions[k], self.velocities[k], self.accelerations[k]);
        [p[0], p[1], p[2], v[0], v[1], v[2], a[0], a[1], a[2]]
    }

    fn feasibility(&self, d: &NlpData) -> FeasibilityReport {
        let n = self.dts.len();
        let mut dyn_def: f64 = 0.0;
        let mut bound: f64 = 0.0;
        let mut dtc: f64 = 0.0;
        let over = |v: f64, lo: f64, hi: f64| (lo - v).max(v - hi).max(0.0);
        for k in 0..n {
            let h = self.dts[k];
            let u = self.jerks[k];
            let end = zoh_step(&self.state(k), &u, h);
            for j in 0..3 {
                dyn_def = dyn_def
                    .max((self.positions[k + 1][j] - end[j]).abs())
                    .max((self.velocities[k + 1][j] - end[3 + j]).abs())
                    .max((self.accelerations[k + 1][j] - end[6 + j]).abs());
                bound = bound.max(over(u[j], -d.jerk_max[j], d.jerk_max[j]));
            }
            bound = bound.max(over(h, d.dt_min, d.dt_max));
            if k >= 1 && d.dt_max_change > 0.0 {
                dtc = dtc.max(((h - self.dts[k - 1]).abs() - d.dt_max_change).max(0.0));
            }
        }
        // State box at every knot 0..=N (every knot is checked, the last included).
        for k in 0..=n {
            let (p, v, a) = (self.positions[k], self.velocities[k], self.accelerations[k]);
            for j in 0..3 {
                bound = bound
                    .max(over(p[j], d.position_min[j], d.position_max[j]))
                    .max(over(v[j], -d.velocity_max[j], d.velocity_max[j]))
                    .max(over(a[j], -d.acceleration_max[j], d.acceleration_max[j]));
            }
        }
        let mut start: f64 = 0.0;
        for j in 0..3 {
            start = start
                .max((self.positions[0][j] - d.start[j]).abs())
                .max((self.velocities[0][j] - d.start_motion[j]).abs())
                .max((self.accelerations[0][j] - d.start_motion[3 + j]).abs());
        }
        let last = n;
        let mut goal: f64 = 0.0;
        for j in 0..3 {
            goal = goal
                .max((self.positions[last][j] - d.goal[j]).abs() - d.goal_tolerance)
                .max(self.velocities[last][j].abs());
        }
        goal = goal
            .max(self.accelerations[last][0].abs())
            .max(self.accelerations[last][1].abs())
            .max(self.accelerations[last][2].abs() - d.goal_tolerance);
        // U_{N−1} = 0 (and U_0 = 0 for a start at rest) are rows of the NLP:
        // count them as bounds of width 0.
        for j in 0..3 {
            bound = bound.max(self.jerks[n - 1][j].abs());
            if d.start_at_rest() {
                bound = bound.max(self.jerks[0][j].abs());
            }
        }
        FeasibilityReport {
            dynamics_defect: dyn_def,
            bound_violation: bound,
            start_error: start,
            goal_excess: goal.max(0.0),
            dt_change_violation: dtc,
            continuous_bound_violation: self.continuous_bound_violation(d),
        }
    }

    /// The largest violation of the position and velocity bounds inside the steps,
    /// at the exact extrema of the polynomials: `v(τ)` is extremal where
    /// `a + uτ = 0`, `p(τ)` where `v(τ) = 0` (roots of `v + aτ + uτ²/2`).
    fn continuous_bound_violation(&self, d: &NlpData) -> f64 {
        self.bound_violations(d, 0.0)
            .iter()
            .map(|v| v.2)
            .fold(0.0, f64::max)
    }

    /// Where the position or velocity leaves its bounds inside a step by more
    /// than `tolerance`: `(step, component 0..6, amount)`, the largest per
    /// (step, component). Inside a step each velocity component is a quadratic
    /// and each position component a cubic in τ, so the extrema are at the roots
    /// of their derivatives, found in closed form.
    fn bound_violations(&self, d: &NlpData, tolerance: f64) -> Vec<(usize, usize, f64)> {
        let over = |v: f64, lo: f64, hi: f64| (lo - v).max(v - hi).max(0.0);
        let mut found = Vec::new();
        for (k, &h) in self.dts.iter().enumerate() {
            let (start, u) = (self.state(k), self.jerks[k]);
            let (v, a) = (self.velocities[k], self.accelerations[k]);
            for j in 0..3 {
                let mut times = Vec::with_capacity(3);
                if u[j] != 0.0 {
                    times.push(-a[j] / u[j]);
                    let disc = a[j] * a[j] - 2.0 * u[j] * v[j];
                    if disc >= 0.0 {
                        let r = disc.sqrt();
                        times.push((-a[j] + r) / u[j]);
                        times.push((-a[j] - r) / u[j]);
                    }
                } else if a[j] != 0.0 {
                    times.push(-v[j] / a[j]);
                }
                let (mut pos, mut vel): (f64, f64) = (0.0, 0.0);
                for tau in times.into_iter().filter(|t| *t > 0.0 && *t < h) {
                    let s = zoh_step(&start, &u, tau);
                    pos = pos.max(over(s[j], d.position_min[j], d.position_max[j]));
                    vel = vel.max(over(s[3 + j], -d.velocity_max[j], d.velocity_max[j]));
                }
                if pos > tolerance {
                    found.push((k, j, pos));
                }
                if vel > tolerance {
                    found.push((k, 3 + j, vel));
                }
            }
        }
        found
    }
}

/// Unit quaternion (w, x, y, z), `w ≥ 0`, of a rotation matrix (row-major).
pub fn quaternion_wxyz(r: &[[f64; 3]; 3]) -> [f64; 4] {
    let tr = r[0][0] + r[1][1] + r[2][2];
    let q = if tr > 0.0 {
        let s = (tr + 1.0).sqrt() * 2.0;
        [
            0.25 * s,
            (r[2][1] - r[1][2]) / s,
            (r[0][2] - r[2][0]) / s,
            (r[1][0] - r[0][1]) / s,
        ]
    } else if r[0][0] > r[1][1] && r[0][0] > r[2][2] {
        let s = (1.0 + r[0][0] - r[1][1] - r[2][2]).sqrt() * 2.0;
        [
            (r[2][1] - r[1][2]) / s,
            0.25 * s,
            (r[0][1] + r[1][0]) / s,
            (r[0][2] + r[2][0]) / s,
        ]
    } else if r[1][1] > r[2][2] {
        let s = (1.0 + r[1][1] - r[0][0] - r[2][2]).sqrt() * 2.0;
        [
            (r[0][2] - r[2][0]) / s,
            (r[0][1] + r[1][0]) / s,
            0.25 * s,
            (r[1][2] + r[2][1]) / s,
        ]
    } else {
        let s = (1.0 + r[2][2] - r[0][0] - r[1][1]).sqrt() * 2.0;
        [
            (r[1][0] - r[0][1]) / s,
            (r[0][2] + r[2][0]) / s,
            (r[1][2] + r[2][1]) / s,
            0.25 * s,
        ]
    };
    let norm = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let sign = if q[0] < 0.0 { -1.0 } else { 1.0 };
    q.map(|c| sign * c / norm)
}

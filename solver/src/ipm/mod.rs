//! The primal-dual interior-point method with a filter line search
//! (Wächter & Biegler, Math. Prog. 106, 2006), split by the paper's steps:
//!
//! * [`structure`]: slacks for inequality rows, bound relaxation, data checks;
//! * `scaling`: gradient-based NLP scaling;
//! * `init`: bound push, least-squares multipliers, warm start;
//! * `residuals`: optimality error E_μ with the s_d, s_c scaling, termination tests;
//! * `barrier`: monotone (Fiacco–McCormick) and adaptive (probing) μ updates;
//! * `kkt` / `direction`: the reduced KKT system, inertia correction, refinement;
//! * `linesearch`: filter, switching condition, Armijo, second-order corrections;
//! * `restoration`: the ℓ1 feasibility restoration NLP, solved by this same solver.

mod barrier;
mod corrector;
mod direction;
mod eval;
mod init;
mod iterate;
mod kkt;
mod linesearch;
mod presolve;
pub mod probe;
mod quality;
mod residuals;
mod restoration;
mod scaling;
mod state;
pub(crate) mod structure;

use crate::linalg::KktSolver;
use crate::log::{Logger, Observer, OutputSink};
use crate::problem::NlpProblem;
use crate::settings::Settings;
use crate::solution::SolveResult;
use crate::status::{SetupError, SolveStatus};
use eval::Evaluator;
use kkt::Kkt;
use linesearch::LineSearchOutcome;
pub use probe::{InertiaCorrection, KktProbe, ProbeDims, ProbeError};
use residuals::Residuals;
use state::{
    empty_record, AcceptableState, BarrierState, BestIterate, Direction, LineSearchState, Output,
    Point, RestorationRole, WorkVectors,
};
use std::ops::ControlFlow;
use std::time::{Duration, Instant};
use structure::Structure;

/// Builds a fresh linear solver (the restoration phase needs its own). Kept for
/// backends outside [`crate::settings::LinearSolver`]; the usual way to choose a
/// backend is the `linear_solver` setting.
pub type LinearSolverFactory = fn() -> Box<dyn KktSolver>;

/// Where the KKT backend comes from.
#[derive(Clone, Copy)]
enum KktBackend {
    /// The `linear_solver` setting.
    FromSettings,
    /// A caller's factory ([`Solver::with_linear_solver`]).
    Factory(LinearSolverFactory),
}

impl KktBackend {
    fn build(self, settings: &Settings) -> Box<dyn KktSolver> {
        match self {
            KktBackend::FromSettings => settings.linear_solver.build(),
            KktBackend::Factory(factory) => factory(),
        }
    }

    fn description(self, settings: &Settings) -> &'static str {
        match self {
            KktBackend::FromSettings => settings.linear_solver.description(),
            KktBackend::Factory(_) => "a caller-supplied backend (LinearSolverFactory)",
        }
    }
}

/// How the main loop ended (internal: restoration exits are not user statuses).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Exit {
    Status(SolveStatus),
    /// Restoration only: the exit test of the outer problem was met.
    RestorationSuccess,
}

/// Test run by a restoration solver on each iterate `(w, g)`: true = return to the
/// outer problem.
pub(crate) type RestoExitTest<'a, P> = Box<dyn FnMut(&mut P, &[f64], &[f64]) -> bool + 'a>;

/// A primal-dual interior-point solver for one problem.
///
/// ```no_run
/// # use polyfly_solver::{Solver, Settings, NlpProblem};
/// # fn demo<P: NlpProblem>(problem: P) {
/// let mut settings = Settings::default();
/// settings.print_level = 0;
/// let mut solver = Solver::new(problem, settings).expect("consistent problem data");
/// let result = solver.solve();
/// if result.status.is_success() { println!("f* = {}", result.objective); }
/// # }
/// ```
pub struct Solver<'a, P: NlpProblem> {
    /// The options (checked).
    settings: Settings,
    /// Rows, slacks, bounds and patterns of the problem.
    st: Structure,
    /// The user's problem behind the scaling.
    nlp: Evaluator<P>,
    /// The KKT system and its factorization.
    kkt: Kkt,
    /// Where the KKT backend comes from (the restoration solver uses the same).
    backend: KktBackend,
    /// Rows turned into bounds, mapped back at the end.
    presolved: presolve::Presolve,
    /// The problem's start point (reported if the initialization fails).
    x0: Vec<f64>,
    /// The current point and its evaluations.
    cur: Point,
    /// The trial point of the line search (values only).
    trial: Point,
    /// The search direction.
    dir: Direction,
    /// Right-hand sides and scratch.
    work: WorkVectors,
    /// The steps of the quality-function μ oracle.
    quality: quality::QualityScratch,
    /// The centrality correctors' right-hand side and step.
    corrector: corrector::CorrectorScratch,
    /// μ and τ.
    barrier: BarrierState,
    /// Filter, watchdog and the other line-search heuristics.
    ls: LineSearchState,
    /// Measures of the current iterate.
    res: Residuals,
    /// Iteration counter (restoration iterations included).
    iter: usize,
    /// The acceptable-termination counter.
    acceptable: AcceptableState,
    /// The best iterate so far.
    best: BestIterate,
    /// Log, observer, history.
    out: Output<'a>,
    /// Restoration mode and the cost of restoration phases.
    role: RestorationRole<'a, P>,
    /// Consecutive crawling steps (see `crawl_reset_iters`).
    crawl_steps: usize,
    /// Multiplier re-estimates after crawls.
    crawl_resets: usize,
    /// When the (outermost) solve started, for `max_wall_time`.
    start_time: Option<Instant>,
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// Checks the problem data and the settings, classifies the rows, builds the KKT
    /// pattern and runs the symbolic analysis (AMD + symbolic factorization) once.
    /// The KKT backend is the `linear_solver` setting.
    ///
    /// Errors: inconsistent dimensions or patterns, NaN or crossed bounds, a
    /// non-finite start point, an invalid setting.
    pub fn new(problem: P, settings: Settings) -> Result<Self, SetupError> {
        Self::with_backend(problem, settings, KktBackend::FromSettings, None)
    }

    /// As [`Solver::new`] with a linear solver backend built by `factory` (for a
    /// backend that is not a `linear_solver` value); `linear_solver` is ignored.
    pub fn with_linear_solver(
        problem: P,
        settings: Settings,
        factory: LinearSolverFactory,
    ) -> Result<Self, SetupError> {
        Self::with_backend(problem, settings, KktBackend::Factory(factory), None)
    }

    fn with_backend(
        problem: P,
        settings: Settings,
        backend: KktBackend,
        analyzed: Option<kkt::AnalyzedBackend>,
    ) -> Result<Self, SetupError> {
        settings.validate()?;
        let (mut st, x0) = Structure::from_problem(&problem)?;
        let mut problem = problem;
        let presolved = if settings.presolve_single_variable_rows {
            presolve::presolve(&mut problem, &mut st, &x0)
        } else {
            presolve::Presolve::default()
        };
        let kkt = Kkt::new(&st, backend.build(&settings), &settings, analyzed)
            .map_err(|e| SetupError::LinearSolver(e.to_string()))?;
        let nlp = Evaluator::new(problem, st.n, st.m);
        let (nw, m, n) = (st.nw, st.m, st.n);
        let logger = Logger::new(OutputSink::Stdout, settings.print_level);
        Ok(Solver {
            nlp,
            kkt,
            backend,
            presolved,
            x0,
            cur: Point::with_derivatives(n, m, st.jac_rows.len(), st.hess_rows.len()),
            trial: Point::values_only(m),
            dir: Direction::new(nw, m),
            work: WorkVectors::new(nw, m),
            quality: quality::QualityScratch::default(),
            corrector: corrector::CorrectorScratch::default(),
            barrier: BarrierState::default(),
            ls: LineSearchState {
                theta_max: f64::INFINITY,
                ..LineSearchState::default()
            },
            res: Residuals::default(),
            iter: 0,
            acceptable: AcceptableState::default(),
            best: BestIterate {
                error: f64::INFINITY,
                ..BestIterate::default()
            },
            out: Output {
                logger,
                observer: None,
                history: Vec::new(),
                last_record: empty_record(),
            },
            role: RestorationRole::default(),
            crawl_steps: 0,
            crawl_resets: 0,
            start_time: None,
            settings,
            st,
        })
    }

    /// Where the iteration table goes (default: standard output).
    pub fn set_output(&mut self, sink: OutputSink) {
        self.out.logger.sink = sink;
    }

    /// Installs an observer called after every iteration; it can stop the solve.
    pub fn set_observer(&mut self, observer: impl Observer + 'a) {
        self.out.observer = Some(Box::new(observer));
    }

    /// The problem.
    pub fn problem(&self) -> &P {
        &self.nlp.problem
    }

    /// Mutable access to the problem (e.g. to change parameters between solves).
    pub fn problem_mut(&mut self) -> &mut P {
        &mut self.nlp.problem
    }

    /// The settings in use.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Runs the interior-point method from the problem's start point. Never panics;
    /// the status says how it ended and the result holds the best iterate.
    pub fn solve(&mut self) -> SolveResult {
        let start = Instant::now();
        if self.start_time.is_none() {
            self.start_time = Some(start);
        }
        self.nlp.time = Duration::ZERO;
        self.kkt.time = Duration::ZERO;
        let exit = match self.initialize() {
            Ok(()) => self.main_loop(),
            Err(status) => Exit::Status(status),
        };
        let status = match exit {
            Exit::Status(s) => s,
            Exit::RestorationSuccess => SolveStatus::Solved,
        };
        let mut result = self.make_result(status);
        result.stats.total_time = start.elapsed();
        self.print_footer(&result);
        result
    }

    /// The main loop, labelled with the steps of Algorithm A of Wächter & Biegler
    /// (2006); A-1 (initialization) is [`Solver::initialize`].
    fn main_loop(&mut self) -> Exit {
        self.print_header();
        loop {
            // A-2: the optimality error at the current iterate, the output row and
            // the convergence tests of the overall problem (and the limits).
            if let Some(exit) = self.check_convergence() {
                return exit;
            }
            // A-3: the barrier problem's convergence test and the update of μ and τ
            // (monotone decrease, or the adaptive strategy's mode check).
            self.update_barrier_parameter();
            // Not in Ipopt: after a crawl of short regularized steps the multipliers
            // have drifted; they start afresh from their least-squares estimate.
            if !self.role.is_restoration && self.crawling() {
                self.least_squares_multipliers(self.settings.restoration_multiplier_threshold());
                self.crawl_resets += 1;
            }
            // A-4: the search direction (Hessian, inertia correction, solve).
            let direction =
                if self.iter == 0 && self.settings.start_with_resto && !self.role.is_restoration {
                    Ok(false)
                } else {
                    self.compute_search_direction()
                };
            let outcome = match direction {
                // A-5 to A-7: backtracking line search; the accepted trial point
                // becomes the iterate and the filter is augmented if needed.
                Ok(true) => self.line_search(),
                Ok(false) => LineSearchOutcome::NeedRestoration,
                Err(status) => return Exit::Status(status),
            };
            self.count_crawl(outcome);
            // A-9: the feasibility restoration phase when no step was acceptable.
            if outcome == LineSearchOutcome::NeedRestoration {
                if let Some(exit) = self.restoration_phase() {
                    return exit;
                }
            }
            // A-8: the next iteration, from the new point's derivatives.
            if let Err(status) = self.next_iteration() {
                return Exit::Status(status);
            }
        }
    }

    /// Whether the last `crawl_reset_iters` steps crawled (then the counter
    /// restarts and the multipliers are re-estimated).
    fn crawling(&mut self) -> bool {
        let limit = self.settings.crawl_reset_iters;
        if limit > 0 && self.crawl_steps >= limit {
            self.crawl_steps = 0;
            return true;
        }
        false
    }

    /// Counts an accepted step shorter than `crawl_step_max` with δw > 0; any
    /// other outcome restarts the count.
    fn count_crawl(&mut self, outcome: LineSearchOutcome) {
        let short = self.out.last_record.alpha_pr < self.settings.crawl_step_max;
        self.crawl_steps =
            if outcome == LineSearchOutcome::Accepted && short && self.kkt.delta_w > 0.0 {
                self.crawl_steps + 1
            } else {
                0
            };
    }

    /// A-2: residuals and optimality error of the current iterate, the best iterate,
    /// the table row and observer, then the termination tests. `Some`: the solve ends.
    fn check_convergence(&mut self) -> Option<Exit> {
        self.compute_residuals();
        self.remember_best();
        self.record_objective();
        if let ControlFlow::Break(()) = self.emit_record() {
            return Some(Exit::Status(SolveStatus::UserRequestedStop));
        }
        self.check_termination()
    }

    /// A-8: gradient and Jacobian at the accepted point (f and g come from the line
    /// search), and the iteration counter.
    fn next_iteration(&mut self) -> Result<(), SolveStatus> {
        self.evaluate_derivatives_at_current()?;
        self.iter += 1;
        Ok(())
    }

    /// Gradient and Jacobian at the accepted point (f and g come from the line search).
    fn evaluate_derivatives_at_current(&mut self) -> Result<(), SolveStatus> {
        let n = self.st.n;
        let x = &self.cur.iterate.w[..n];
        if self.nlp.grad(x, &mut self.cur.grad).is_err()
            || self
                .nlp
                .jac(x, &self.st.jac_rows, &mut self.cur.jac)
                .is_err()
        {
            return Err(SolveStatus::EvaluationError);
        }
        Ok(())
    }

    fn elapsed(&self) -> f64 {
        self.start_time
            .map(|t| t.elapsed().as_secs_f64())
            .unwrap_or(0.0)
    }

    /// Writes the table row of the current iterate and calls the observer.
    fn emit_record(&mut self) -> ControlFlow<()> {
        let mut r = self.out.last_record.clone();
        r.iter = self.iter + self.role.iter_offset;
        r.restoration = self.role.is_restoration;
        r.objective = self.user_objective();
        r.inf_pr = self.res.unscaled_primal;
        r.inf_du = self.res.dual_inf;
        r.mu = self.barrier.mu;
        self.out.logger.iteration(&r);
        if self.settings.keep_history {
            self.out.history.push(r.clone());
        }
        let flow = match &mut self.out.observer {
            Some(o) => o.on_iteration(&r),
            None => ControlFlow::Continue(()),
        };
        self.out.last_record = r;
        flow
    }

    /// The objective in user units (in restoration: the restoration objective).
    fn user_objective(&self) -> f64 {
        self.cur.f / self.nlp.obj_scale
    }

    /// Keeps the current iterate if its E₀ is the smallest so far.
    fn remember_best(&mut self) {
        let e = self.res.e0;
        if e.is_finite() && (!self.best.valid || e <= self.best.error) {
            self.best.iterate.assign(&self.cur.iterate);
            self.best.error = e;
            self.best.valid = true;
        }
    }

    /// Shifts the objective history of the acceptable test (`acceptable_obj_change_tol`).
    fn record_objective(&mut self) {
        self.acceptable.previous_objective = self.acceptable.current_objective;
        self.acceptable.current_objective = Some(self.user_objective());
    }

    fn print_header(&mut self) {
        if self.role.is_restoration || self.settings.print_level < 4 {
            return;
        }
        let (n, m, nnz_h, nnz_j) = self.kkt.dims();
        let st = &self.st;
        let n_eq = st
            .row_kind
            .iter()
            .filter(|k| **k == structure::RowKind::Eq)
            .count();
        let mut both = 0;
        let mut lo = 0;
        let mut up = 0;
        for i in 0..n {
            if st.fixed[i] {
                continue;
            }
            match (st.x_l[i].is_finite(), st.x_u[i].is_finite()) {
                (true, true) => both += 1,
                (true, false) => lo += 1,
                (false, true) => up += 1,
                _ => {}
            }
        }
        let text = format!(
            "\nThis is polyfly-solver {} (primal-dual interior point, filter line search), linear solver: {}\n\n\
             Number of nonzeros in constraint Jacobian...........: {nnz_j:8}\n\
             Number of nonzeros in Lagrangian Hessian.............: {nnz_h:8}\n\
             Number of nonzeros in KKT matrix (lower triangle)....: {:8}\n\n\
             Total number of variables............................: {n:8}\n\
             \x20                    variables with only lower bounds: {lo:8}\n\
             \x20               variables with lower and upper bounds: {both:8}\n\
             \x20                    variables with only upper bounds: {up:8}\n\
             \x20                                    fixed variables: {:8}\n\
             Total number of equality constraints.................: {n_eq:8}\n\
             Total number of inequality constraints...............: {:8}\n\
             \x20                                       free rows: {:8}\n\n",
            env!("CARGO_PKG_VERSION"),
            self.backend.description(&self.settings),
            self.kkt.nnz(),
            st.fixed.iter().filter(|f| **f).count(),
            st.ns,
            m - n_eq - st.ns,
        );
        self.out.logger.write(4, &text);
    }

    fn print_footer(&mut self, r: &SolveResult) {
        if self.role.is_restoration {
            return;
        }
        let s = &r.stats;
        let text = format!(
            "\nNumber of Iterations....: {}\n\n\
             \x20                                  (scaled)                 (unscaled)\n\
             Objective...............: {:>24}  {:>24}\n\
             Dual infeasibility......: {:>24}  {:>24}\n\
             Constraint violation....: {:>24}  {:>24}\n\
             Complementarity.........: {:>24}  {:>24}\n\
             Overall NLP error.......: {:>24}  {:>24}\n\n\
             Number of objective function evaluations             = {}\n\
             Number of objective gradient evaluations             = {}\n\
             Number of constraint evaluations                     = {}\n\
             Number of constraint Jacobian evaluations            = {}\n\
             Number of Lagrangian Hessian evaluations             = {}\n\
             Number of KKT factorizations                         = {}\n\
             Number of KKT solves (iterative-refinement steps)    = {} ({})\n\
             Total seconds in NLP function evaluations            = {:.3}\n\
             Total seconds in linear algebra                      = {:.3}\n\
             Total seconds elsewhere                              = {:.3}\n\
             Total wall-clock seconds                             = {:.3}\n\n\
             EXIT: {}\n",
            r.iterations,
            crate::log::sci(self.cur.f, 16),
            crate::log::sci(r.objective, 16),
            crate::log::sci(self.res.dual_inf, 16),
            crate::log::sci(r.dual_infeasibility, 16),
            crate::log::sci(self.res.primal_inf, 16),
            crate::log::sci(r.constraint_violation, 16),
            crate::log::sci(self.res.compl, 16),
            crate::log::sci(r.complementarity, 16),
            crate::log::sci(self.res.e0, 16),
            crate::log::sci(
                r.dual_infeasibility
                    .max(r.constraint_violation)
                    .max(r.complementarity),
                16
            ),
            s.n_eval_f,
            s.n_eval_grad_f,
            s.n_eval_g,
            s.n_eval_jac_g,
            s.n_eval_h,
            s.n_factorizations,
            s.n_kkt_solves,
            s.n_refinement_steps,
            s.function_eval_time.as_secs_f64(),
            s.linear_algebra_time.as_secs_f64(),
            s.other_time().as_secs_f64(),
            s.total_time.as_secs_f64(),
            r.status.message(),
        );
        self.out.logger.write(3, &text);
        self.out.logger.flush();
    }
}

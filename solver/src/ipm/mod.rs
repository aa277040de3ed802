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
mod direction;
mod eval;
mod init;
mod iterate;
mod kkt;
mod linesearch;
mod presolve;
pub mod probe;
mod residuals;
mod restoration;
mod scaling;
pub(crate) mod structure;

use crate::linalg::{FaerLdl, KktSolver};
use crate::log::{IterationRecord, Logger, Observer, OutputSink, StepTag};
use crate::problem::NlpProblem;
use crate::settings::Settings;
use crate::solution::SolveResult;
use crate::status::{SetupError, SolveStatus};
use eval::Evaluator;
use iterate::Iterate;
use kkt::Kkt;
use linesearch::Filter;
pub use probe::{InertiaCorrection, KktProbe, ProbeDims, ProbeError};
use residuals::Residuals;
use std::ops::ControlFlow;
use std::time::{Duration, Instant};
use structure::Structure;

/// Builds a fresh linear solver (the restoration phase needs its own).
pub type LinearSolverFactory = fn() -> Box<dyn KktSolver>;

fn default_linear_solver() -> Box<dyn KktSolver> {
    Box::new(FaerLdl::default())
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
    settings: Settings,
    st: Structure,
    nlp: Evaluator<P>,
    kkt: Kkt,
    factory: LinearSolverFactory,
    presolved: presolve::Presolve,
    x0: Vec<f64>,
    // ---- current point and its evaluations (scaled) ----
    cur: Iterate,
    f: f64,
    grad: Vec<f64>,
    g: Vec<f64>,
    c: Vec<f64>,
    jac: Vec<f64>,
    hess: Vec<f64>,
    // ---- trial point ----
    trial: Iterate,
    f_t: f64,
    g_t: Vec<f64>,
    c_t: Vec<f64>,
    // ---- directions and work vectors ----
    dw: Vec<f64>,
    dy: Vec<f64>,
    dzl: Vec<f64>,
    dzu: Vec<f64>,
    dw_soc: Vec<f64>,
    dy_soc: Vec<f64>,
    c_soc: Vec<f64>,
    rhs_w: Vec<f64>,
    rhs_y: Vec<f64>,
    r_d: Vec<f64>,
    work_w: Vec<f64>,
    work_y: Vec<f64>,
    // ---- algorithm state ----
    mu: f64,
    tau: f64,
    filter: Filter,
    theta_max: f64,
    theta_min: f64,
    res: Residuals,
    iter: usize,
    acceptable_count: usize,
    tiny_step: bool,
    /// Consecutive tiny steps.
    tiny_count: usize,
    /// Consecutive accepted steps shorter than the fraction-to-the-boundary step
    /// (the watchdog's trigger).
    shortened_count: usize,
    /// The point the watchdog returns to, while it runs.
    watchdog: Option<Box<linesearch::Watchdog>>,
    last_record: IterationRecord,
    mu_state: barrier::MuState,
    // ---- best iterate ----
    best: Iterate,
    best_error: f64,
    best_valid: bool,
    // ---- output ----
    logger: Logger,
    observer: Option<Box<dyn Observer + 'a>>,
    history: Vec<IterationRecord>,
    // ---- restoration mode (when this solver solves a restoration NLP) ----
    resto_exit: Option<RestoExitTest<'a, P>>,
    is_restoration: bool,
    start_time: Option<Instant>,
    iter_offset: usize,
    resto_iterations: usize,
    inner_linear_time: Duration,
    inner_factorizations: usize,
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// Checks the problem data and the settings, classifies the rows, builds the KKT
    /// pattern and runs the symbolic analysis (AMD + symbolic factorization) once.
    ///
    /// Errors: inconsistent dimensions or patterns, NaN or crossed bounds, a
    /// non-finite start point, an invalid setting.
    pub fn new(problem: P, settings: Settings) -> Result<Self, SetupError> {
        Self::with_linear_solver(problem, settings, default_linear_solver)
    }

    /// As [`Solver::new`] with another linear solver backend (for example the dense
    /// reference [`crate::linalg::DenseLdl`] in tests).
    pub fn with_linear_solver(
        problem: P,
        settings: Settings,
        factory: LinearSolverFactory,
    ) -> Result<Self, SetupError> {
        settings.validate()?;
        let (mut st, x0) = Structure::from_problem(&problem)?;
        let mut problem = problem;
        let presolved = if settings.presolve_single_variable_rows {
            presolve::presolve(&mut problem, &mut st, &x0)
        } else {
            presolve::Presolve::default()
        };
        let kkt = Kkt::new(&st, factory(), &settings)
            .map_err(|e| SetupError::LinearSolver(e.to_string()))?;
        let nlp = Evaluator::new(problem, st.n, st.m);
        let (nw, m, n) = (st.nw, st.m, st.n);
        let nnz_j = st.jac_rows.len();
        let nnz_h = st.hess_rows.len();
        let logger = Logger::new(OutputSink::Stdout, settings.print_level);
        Ok(Solver {
            settings,
            nlp,
            kkt,
            factory,
            presolved,
            x0,
            cur: Iterate::default(),
            f: 0.0,
            grad: vec![0.0; n],
            g: vec![0.0; m],
            c: vec![0.0; m],
            jac: vec![0.0; nnz_j],
            hess: vec![0.0; nnz_h],
            trial: Iterate::default(),
            f_t: 0.0,
            g_t: vec![0.0; m],
            c_t: vec![0.0; m],
            dw: vec![0.0; nw],
            dy: vec![0.0; m],
            dzl: Vec::new(),
            dzu: Vec::new(),
            dw_soc: vec![0.0; nw],
            dy_soc: vec![0.0; m],
            c_soc: vec![0.0; m],
            rhs_w: vec![0.0; nw],
            rhs_y: vec![0.0; m],
            r_d: vec![0.0; nw],
            work_w: vec![0.0; nw],
            work_y: vec![0.0; m],
            mu: 0.1,
            tau: 0.99,
            filter: Filter::default(),
            theta_max: f64::INFINITY,
            theta_min: 0.0,
            res: Residuals::default(),
            iter: 0,
            acceptable_count: 0,
            tiny_step: false,
            tiny_count: 0,
            shortened_count: 0,
            watchdog: None,
            last_record: empty_record(),
            mu_state: barrier::MuState::default(),
            best: Iterate::default(),
            best_error: f64::INFINITY,
            best_valid: false,
            logger,
            observer: None,
            history: Vec::new(),
            resto_exit: None,
            is_restoration: false,
            start_time: None,
            iter_offset: 0,
            resto_iterations: 0,
            inner_linear_time: Duration::ZERO,
            inner_factorizations: 0,
            st,
        })
    }

    /// Where the iteration table goes (default: standard output).
    pub fn set_output(&mut self, sink: OutputSink) {
        self.logger.sink = sink;
    }

    /// Installs an observer called after every iteration; it can stop the solve.
    pub fn set_observer(&mut self, observer: impl Observer + 'a) {
        self.observer = Some(Box::new(observer));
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

    /// The main loop, step by step as in the paper.
    fn main_loop(&mut self) -> Exit {
        self.print_header();
        loop {
            // Step 1: residuals and the optimality error at the current iterate.
            self.compute_residuals();
            self.remember_best();
            // Output: one table row, then the observer.
            if let ControlFlow::Break(()) = self.emit_record() {
                return Exit::Status(SolveStatus::UserRequestedStop);
            }
            // Termination tests.
            if let Some(exit) = self.check_termination() {
                return exit;
            }
            // Step 2: the barrier parameter (monotone decrease or adaptive mode check).
            self.update_barrier_parameter();
            // Step 3: the search direction (Hessian, inertia correction, solve).
            let direction_ok =
                if self.iter == 0 && self.settings.start_with_resto && !self.is_restoration {
                    false
                } else {
                    match self.compute_search_direction() {
                        Ok(ok) => ok,
                        Err(status) => return Exit::Status(status),
                    }
                };
            // Step 4: the line search (or the restoration phase).
            let accepted = if direction_ok {
                self.line_search()
            } else {
                linesearch::LineSearchOutcome::NeedRestoration
            };
            match accepted {
                linesearch::LineSearchOutcome::Accepted => {}
                linesearch::LineSearchOutcome::NeedRestoration => {
                    if let Some(exit) = self.restoration_phase() {
                        return exit;
                    }
                }
            }
            // Step 5: the new point's derivatives.
            if let Err(status) = self.evaluate_derivatives_at_current() {
                return Exit::Status(status);
            }
            self.iter += 1;
        }
    }

    /// Gradient and Jacobian at the accepted point (f and g come from the line search).
    fn evaluate_derivatives_at_current(&mut self) -> Result<(), SolveStatus> {
        let n = self.st.n;
        let x = &self.cur.w[..n];
        if self.nlp.grad(x, &mut self.grad).is_err()
            || self.nlp.jac(x, &self.st.jac_rows, &mut self.jac).is_err()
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
        let mut r = self.last_record.clone();
        r.iter = self.iter + self.iter_offset;
        r.restoration = self.is_restoration;
        r.objective = self.user_objective();
        r.inf_pr = self.res.unscaled_primal;
        r.inf_du = self.res.dual_inf;
        r.mu = self.mu;
        self.logger.iteration(&r);
        if self.settings.keep_history {
            self.history.push(r.clone());
        }
        let flow = match &mut self.observer {
            Some(o) => o.on_iteration(&r),
            None => ControlFlow::Continue(()),
        };
        self.last_record = r;
        flow
    }

    /// The objective in user units (in restoration: the restoration objective).
    fn user_objective(&self) -> f64 {
        self.f / self.nlp.obj_scale
    }

    fn remember_best(&mut self) {
        let e = self.res.e0;
        if e.is_finite() && (!self.best_valid || e <= self.best_error) {
            if !self.best_valid {
                self.best = self.cur.clone();
            } else {
                self.best.assign(&self.cur);
            }
            self.best_error = e;
            self.best_valid = true;
        }
    }

    fn print_header(&mut self) {
        if self.is_restoration || self.settings.print_level < 4 {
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
            "\nThis is polyfly-solver {} (primal-dual interior point, filter line search), linear solver: sparse LDL^T (faer AMD order, cached-pattern up-looking kernel)\n\n\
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
            self.kkt.nnz(),
            st.fixed.iter().filter(|f| **f).count(),
            st.ns,
            m - n_eq - st.ns,
        );
        self.logger.write(4, &text);
    }

    fn print_footer(&mut self, r: &SolveResult) {
        if self.is_restoration {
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
             Total seconds in NLP function evaluations            = {:.3}\n\
             Total seconds in linear algebra                      = {:.3}\n\
             Total seconds elsewhere                              = {:.3}\n\
             Total wall-clock seconds                             = {:.3}\n\n\
             EXIT: {}\n",
            r.iterations,
            crate::log::sci(self.f, 16),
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
            s.function_eval_time.as_secs_f64(),
            s.linear_algebra_time.as_secs_f64(),
            s.other_time().as_secs_f64(),
            s.total_time.as_secs_f64(),
            r.status.message(),
        );
        self.logger.write(3, &text);
        self.logger.flush();
    }
}

fn empty_record() -> IterationRecord {
    IterationRecord {
        iter: 0,
        restoration: false,
        objective: 0.0,
        inf_pr: 0.0,
        inf_du: 0.0,
        mu: 0.0,
        d_norm: 0.0,
        regularization: None,
        alpha_du: 0.0,
        alpha_pr: 0.0,
        step_tag: StepTag::None,
        ls_trials: 0,
    }
}

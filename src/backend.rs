//! The NLP solver behind [`plan`](polyfly_planner::plan::plan): the workspace's own
//! interior-point solver, or (cargo feature `ipopt`) Ipopt with MUMPS on the
//! identical NLP — the same [`PlanningNlp`](polyfly_planner::nlp::PlanningNlp) callbacks, the
//! same starting point (OBCA multipliers from the dual warm start included, and
//! the solver multipliers when the NLP carries them) and the same tolerances — so
//! the two solvers are compared on exactly the same problem.

use std::time::Instant;

use polyfly_solver::Settings;
use thiserror::Error;

use polyfly_planner::plan::{prepare_nlp, solve_prepared, Plan, PlanError, PlanOptions};
use polyfly_planner::scene::Scene;

/// What `polyfly plan`, `polyfly bench` and the Python package say for `--solver
/// ipopt` in a build without the feature.
pub const IPOPT_UNAVAILABLE: &str = "--solver ipopt needs a polyfly built with the cargo feature \
`ipopt` (cargo build --release --features ipopt; Ipopt is a C library, left out of the \
default pure-Rust build); this build has only --solver polyfly";

/// Which NLP solver plans.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum SolverBackend {
    /// The workspace's pure-Rust interior-point solver (`polyfly-solver`).
    #[default]
    Polyfly,
    /// Ipopt (MUMPS) through `polyfly-ipopt`; only in a build with the `ipopt` feature.
    Ipopt,
}

impl SolverBackend {
    /// Whether this build can solve with Ipopt (the `ipopt` cargo feature).
    pub const IPOPT_AVAILABLE: bool = cfg!(feature = "ipopt");

    /// The command-line spelling (`polyfly`, `ipopt`).
    pub fn name(self) -> &'static str {
        match self {
            SolverBackend::Polyfly => "polyfly",
            SolverBackend::Ipopt => "ipopt",
        }
    }
}

/// Why a plan with a chosen backend could not run.
#[derive(Debug, Error)]
pub enum BackendError {
    /// The planner itself could not run (bad option, no initial guess, solver setup).
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// Ipopt refused the problem or an option before solving.
    #[error("Ipopt: {0}")]
    Ipopt(String),
    /// Ipopt was asked for in a build without the `ipopt` feature.
    #[error("this build has no Ipopt: rebuild with the cargo feature `ipopt`")]
    IpoptUnavailable,
}

/// Plans `scene` as [`plan`](polyfly_planner::plan::plan) does, with `backend` as the NLP solver.
pub fn plan_with(
    scene: &Scene,
    opts: &PlanOptions,
    backend: SolverBackend,
) -> Result<Plan, BackendError> {
    let t0 = Instant::now();
    match backend {
        SolverBackend::Polyfly => {
            let prepared = prepare_nlp(scene, opts)?;
            Ok(solve_prepared(prepared, opts, t0)?)
        }
        SolverBackend::Ipopt => plan_ipopt(scene, opts, t0),
    }
}

#[cfg(not(feature = "ipopt"))]
fn plan_ipopt(_: &Scene, _: &PlanOptions, _: Instant) -> Result<Plan, BackendError> {
    Err(BackendError::IpoptUnavailable)
}

#[cfg(feature = "ipopt")]
fn plan_ipopt(scene: &Scene, opts: &PlanOptions, t0: Instant) -> Result<Plan, BackendError> {
    let prepared = prepare_nlp(scene, opts)?;
    polyfly_planner::plan::solve_prepared_with(prepared, opts, t0, |nlp, settings| {
        let options = ipopt_options(&settings);
        let mut timed = TimedNlp {
            inner: nlp,
            eval_time: std::time::Duration::ZERO,
        };
        let r = polyfly_ipopt::solve(&mut timed, &options)
            .map_err(|e| BackendError::Ipopt(e.to_string()))?;
        let stats = polyfly_solver::SolveStats {
            function_eval_time: timed.eval_time,
            ..polyfly_solver::SolveStats::default()
        };
        Ok(polyfly_solver::SolveResult {
            status: solve_status_of_ipopt(r.status),
            x: r.x,
            lambda: r.lambda,
            z_l: r.z_l,
            z_u: r.z_u,
            g: r.g,
            objective: r.objective,
            constraint_violation: r.constraint_violation,
            dual_infeasibility: r.dual_infeasibility,
            // Ipopt's C interface does not report it.
            complementarity: f64::NAN,
            iterations: r.iterations,
            stats,
            history: None,
        })
    })
}

/// An NLP that adds up the wall time of its callbacks (`prepare` and the `eval_*`), so
/// that an Ipopt run reports its callback time as our solver does.
#[cfg(feature = "ipopt")]
struct TimedNlp<P> {
    inner: P,
    eval_time: std::time::Duration,
}

#[cfg(feature = "ipopt")]
impl<P: polyfly_solver::NlpProblem> TimedNlp<P> {
    fn timed<T>(&mut self, f: impl FnOnce(&mut P) -> T) -> T {
        let t = Instant::now();
        let r = f(&mut self.inner);
        self.eval_time += t.elapsed();
        r
    }
}

#[cfg(feature = "ipopt")]
impl<P: polyfly_solver::NlpProblem> polyfly_solver::NlpProblem for TimedNlp<P> {
    fn dims(&self) -> polyfly_solver::NlpDims {
        self.inner.dims()
    }
    fn bounds(&self, x_l: &mut [f64], x_u: &mut [f64], g_l: &mut [f64], g_u: &mut [f64]) {
        self.inner.bounds(x_l, x_u, g_l, g_u)
    }
    fn initial_point(&self, x: &mut [f64]) {
        self.inner.initial_point(x)
    }
    fn initial_multipliers(&self) -> Option<polyfly_solver::InitialMultipliers> {
        self.inner.initial_multipliers()
    }
    fn jacobian_structure(&self) -> polyfly_solver::SparsityPattern {
        self.inner.jacobian_structure()
    }
    fn hessian_structure(&self) -> polyfly_solver::SparsityPattern {
        self.inner.hessian_structure()
    }
    fn prepare(&mut self, x: &[f64]) -> Result<(), polyfly_solver::EvalError> {
        self.timed(|p| p.prepare(x))
    }
    fn eval_f(&mut self, x: &[f64]) -> Result<f64, polyfly_solver::EvalError> {
        self.timed(|p| p.eval_f(x))
    }
    fn eval_grad_f(
        &mut self,
        x: &[f64],
        grad: &mut [f64],
    ) -> Result<(), polyfly_solver::EvalError> {
        self.timed(|p| p.eval_grad_f(x, grad))
    }
    fn eval_g(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), polyfly_solver::EvalError> {
        self.timed(|p| p.eval_g(x, g))
    }
    fn eval_jac_g(
        &mut self,
        x: &[f64],
        values: &mut [f64],
    ) -> Result<(), polyfly_solver::EvalError> {
        self.timed(|p| p.eval_jac_g(x, values))
    }
    fn eval_h(
        &mut self,
        x: &[f64],
        obj_factor: f64,
        lambda: &[f64],
        values: &mut [f64],
    ) -> Result<(), polyfly_solver::EvalError> {
        self.timed(|p| p.eval_h(x, obj_factor, lambda, values))
    }
}

/// Our solver's status for an Ipopt `ApplicationReturnStatus`.
#[cfg(feature = "ipopt")]
fn solve_status_of_ipopt(status: i32) -> polyfly_solver::SolveStatus {
    use polyfly_solver::SolveStatus as S;
    match status {
        0 => S::Solved,
        1 => S::SolvedToAcceptableLevel,
        2 => S::LocalInfeasibility,
        3 => S::SearchDirectionTooSmall,
        4 => S::DivergingIterates,
        5 => S::UserRequestedStop,
        -1 => S::MaxIterations,
        -2 => S::RestorationFailed,
        -4 => S::MaxWallTime,
        -13 => S::EvaluationError,
        // 6 (feasible point for a square problem) cannot happen here; the rest are
        // Ipopt's internal and setup errors.
        _ => S::ErrorInStepComputation,
    }
}

/// The Ipopt options that give Ipopt the same stopping rules and starting-point
/// treatment as `settings` give our solver (both follow Ipopt's option names and
/// defaults, so only these are passed, always, to make the run self-describing).
pub fn ipopt_options(settings: &Settings) -> Vec<(String, String)> {
    let real = |name: &str, v: f64| (name.to_string(), format!("{v:e}"));
    let int = |name: &str, v: usize| (name.to_string(), v.to_string());
    let yes_no = |name: &str, v: bool| (name.to_string(), if v { "yes" } else { "no" }.to_string());
    let s = settings;
    let mut o = vec![
        int("max_iter", s.max_iter),
        real("tol", s.tol),
        real("dual_inf_tol", s.dual_inf_tol),
        real("constr_viol_tol", s.constr_viol_tol),
        real("compl_inf_tol", s.compl_inf_tol),
        real("acceptable_tol", s.acceptable_tol),
        int("acceptable_iter", s.acceptable_iter),
        real("acceptable_dual_inf_tol", s.acceptable_dual_inf_tol),
        real("acceptable_constr_viol_tol", s.acceptable_constr_viol_tol),
        real("acceptable_compl_inf_tol", s.acceptable_compl_inf_tol),
        real("acceptable_obj_change_tol", s.acceptable_obj_change_tol),
        real("mu_init", s.mu_init),
        real("bound_relax_factor", s.bound_relax_factor),
        real("bound_push", s.bound_push),
        real("bound_frac", s.bound_frac),
        real("slack_bound_push", s.slack_bound_push),
        real("slack_bound_frac", s.slack_bound_frac),
        real("bound_mult_init_val", s.bound_mult_init_val),
        real("constr_mult_init_max", s.constr_mult_init_max),
        yes_no("warm_start_init_point", s.warm_start_init_point),
        int("print_level", s.print_level as usize),
    ];
    if s.warm_start_init_point {
        o.extend([
            real("warm_start_bound_push", s.warm_start_bound_push),
            real("warm_start_bound_frac", s.warm_start_bound_frac),
            real("warm_start_slack_bound_push", s.warm_start_slack_bound_push),
            real("warm_start_slack_bound_frac", s.warm_start_slack_bound_frac),
            real("warm_start_mult_bound_push", s.warm_start_mult_bound_push),
            real("warm_start_mult_init_max", s.warm_start_mult_init_max),
        ]);
    }
    if s.max_wall_time > 0.0 && s.max_wall_time < 1e19 {
        // Ipopt 3.11 limits CPU time only; the nearest equivalent.
        o.push(real("max_cpu_time", s.max_wall_time));
    }
    if s.print_level == 0 {
        // No banner either.
        o.push(("sb".to_string(), "yes".to_string()));
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ipopt_options_carry_the_planner_tolerances() {
        let opts = PlanOptions {
            max_iter: 321,
            ..PlanOptions::default()
        };
        let s = opts.default_solver_settings();
        let o = ipopt_options(&s);
        let get = |k: &str| o.iter().find(|(name, _)| name == k).map(|(_, v)| v.clone());
        assert_eq!(get("max_iter").as_deref(), Some("321"));
        assert_eq!(get("tol").map(|v| v.parse::<f64>().unwrap()), Some(s.tol));
        assert_eq!(
            get("constr_viol_tol").map(|v| v.parse::<f64>().unwrap()),
            Some(s.constr_viol_tol)
        );
        assert_eq!(
            get("acceptable_tol").map(|v| v.parse::<f64>().unwrap()),
            Some(s.acceptable_tol)
        );
    }

    #[test]
    fn ipopt_without_the_feature_is_a_clear_error() {
        if SolverBackend::IPOPT_AVAILABLE {
            return;
        }
        let scene: Scene = polyfly_planner::scene::load_scene(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenes/maze_1.toml"
        ))
        .expect("bundled scene");
        let e = plan_with(&scene, &PlanOptions::default(), SolverBackend::Ipopt).unwrap_err();
        assert!(matches!(e, BackendError::IpoptUnavailable), "{e}");
    }
}

//! [`KktProbe`]: the pieces of one interior-point iteration, run one at a time on a
//! given problem with the solver's own code, for benchmarks and profiling.
//!
//! A [`Solver`] does, per iteration: evaluate the problem at the new point (the
//! problem's `prepare`, then `g`, the Jacobian and the Lagrangian Hessian through the
//! scaling), form `Σ`, fill the reduced KKT matrix, factor it (repeatedly, with the
//! inertia correction), and solve for the step with iterative refinement. The probe
//! holds a `Solver` that has run its initialization (scaling, bound relaxation, slacks,
//! multipliers), so the point is the solver's iterate 0, and exposes each of these
//! steps as a method that calls the same internal functions the solver calls
//! (`Evaluator`, `compute_sigma`, `Kkt::fill_into`, `Kkt::factor_once`,
//! `Kkt::factor_with_inertia_correction`, `Kkt::solve`, the backend's
//! `solve_in_place`): nothing here re-implements the numerics.

use super::iterate::compute_sigma;
use super::kkt::{Kkt, StepFailure};
use super::{LinearSolverFactory, Solver};
use crate::linalg::{Inertia, LinSolveError};
use crate::problem::{EvalError, NlpProblem};
use crate::settings::Settings;
use crate::status::{SetupError, SolveStatus};
use thiserror::Error;

/// Why a [`KktProbe`] call failed. Nothing in the probe panics on bad input.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ProbeError {
    /// The problem data or the settings are inconsistent (as for [`Solver::new`]).
    #[error(transparent)]
    Setup(#[from] SetupError),
    /// The solver's initialization failed (e.g. an evaluation error at the start point).
    #[error("the solver's initialization failed: {}", .0.message())]
    Initialization(SolveStatus),
    /// A problem callback failed or returned a non-finite value.
    #[error("evaluating {what}: {source}")]
    Evaluation {
        /// Which evaluation (`"g"`, `"the Jacobian"`, ...).
        what: &'static str,
        /// The callback's error.
        source: EvalError,
    },
    /// An argument has the wrong length.
    #[error("{what} has length {got}, expected {expected}")]
    Length {
        /// Which argument.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The length the probe needs.
        expected: usize,
    },
    /// An argument holds NaN or ±∞.
    #[error("{what}[{index}] = {value} is not finite")]
    NonFinite {
        /// Which argument.
        what: &'static str,
        /// First offending index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A regularization (δw or δc) is negative or not finite.
    #[error("{what} = {value} must be finite and ≥ 0")]
    Regularization {
        /// `"delta_w"` or `"delta_c"`.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A primal variable is not strictly inside its (relaxed) bounds, so `Σ` is undefined.
    #[error("x[{index}] = {value} is not strictly inside its relaxed bounds [{lower}, {upper}]")]
    OutsideBounds {
        /// Variable index.
        index: usize,
        /// Its value.
        value: f64,
        /// Relaxed lower bound.
        lower: f64,
        /// Relaxed upper bound.
        upper: f64,
    },
    /// A solve was asked for without a usable (nonsingular) factorization at this point.
    #[error("no nonsingular factorization at the current point: call factor first")]
    NotFactored,
    /// The inertia correction raised δw beyond `max_hessian_perturbation`.
    #[error("inertia correction failed: δw exceeded max_hessian_perturbation")]
    PerturbationTooLarge,
    /// The linear solver failed.
    #[error(transparent)]
    Linear(#[from] LinSolveError),
}

/// Sizes of the system a [`KktProbe`] works on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProbeDims {
    /// Number of variables `x`.
    pub n: usize,
    /// Number of constraint rows.
    pub m: usize,
    /// Number of slacks (one per inequality row).
    pub slacks: usize,
    /// Dimension `n + m` of the reduced KKT matrix that is factored.
    pub kkt_dim: usize,
    /// Entries of the reduced KKT matrix's lower-triangle pattern (duplicates counted).
    pub kkt_nnz: usize,
    /// Entries of the constraint Jacobian pattern.
    pub jacobian_nnz: usize,
    /// Entries of the Lagrangian Hessian pattern (lower triangle).
    pub hessian_nnz: usize,
}

/// Result of [`KktProbe::factor_with_inertia_correction`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InertiaCorrection {
    /// The Hessian perturbation δw that gave the inertia `(n, m, 0)`.
    pub delta_w: f64,
    /// The constraint regularization δc of that factorization.
    pub delta_c: f64,
    /// The δc of the system the refinement targets (0 unless a singular matrix was met).
    pub delta_c_target: f64,
    /// Numeric factorizations the correction loop took.
    pub factorizations: usize,
}

/// The pieces of one interior-point iteration on a problem, run with the solver's own
/// code (see the [module docs](self)).
///
/// The point is the solver's initial iterate (after its scaling, bound push, slack
/// initialization and least-squares or warm-start multipliers) until
/// [`KktProbe::set_point`] moves it. Values are in the solver's internal units: `x` as
/// the user's, `f`, `g` and the multipliers `y` scaled by the gradient-based NLP
/// scaling (all factors are 1 when no gradient exceeds `nlp_scaling_max_gradient`).
///
/// ```no_run
/// # use polyfly_solver::{NlpProblem, Settings};
/// # use polyfly_solver::ipm::KktProbe;
/// # fn demo<P: NlpProblem>(problem: P) -> Result<(), polyfly_solver::ipm::ProbeError> {
/// let mut probe = KktProbe::new(problem, Settings::default())?;
/// probe.eval_hessian()?;
/// let ic = probe.factor_with_inertia_correction()?; // what iteration 0 would do
/// let (dw, dy) = probe.newton_step()?;              // refined solve of the Newton system
/// # Ok(()) }
/// ```
pub struct KktProbe<P: NlpProblem> {
    solver: Solver<'static, P>,
    /// Output of [`KktProbe::assemble`] (kept apart from the factored matrix).
    assembled: Vec<f64>,
}

fn check_len(what: &'static str, got: usize, expected: usize) -> Result<(), ProbeError> {
    if got == expected {
        Ok(())
    } else {
        Err(ProbeError::Length {
            what,
            got,
            expected,
        })
    }
}

fn check_finite(what: &'static str, v: &[f64]) -> Result<(), ProbeError> {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(index) => Err(ProbeError::NonFinite {
            what,
            index,
            value: v[index],
        }),
    }
}

fn check_regularization(what: &'static str, value: f64) -> Result<(), ProbeError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ProbeError::Regularization { what, value })
    }
}

fn step_failure(e: StepFailure) -> ProbeError {
    match e {
        StepFailure::PerturbationTooLarge => ProbeError::PerturbationTooLarge,
        StepFailure::Linear(e) => ProbeError::Linear(e),
    }
}

impl<P: NlpProblem> KktProbe<P> {
    /// Sets up the solver (checks, presolve, KKT pattern, symbolic analysis: AMD +
    /// symbolic factorization, once) and runs its initialization.
    ///
    /// Errors: those of [`Solver::new`], and [`ProbeError::Initialization`] if the
    /// start point cannot be evaluated.
    /// The KKT backend is the `linear_solver` setting.
    pub fn new(problem: P, settings: Settings) -> Result<Self, ProbeError> {
        Self::set_up(Solver::new(problem, settings)?)
    }

    /// As [`KktProbe::new`] with another linear solver backend (e.g. the dense
    /// reference [`crate::linalg::DenseLdl`]).
    pub fn with_linear_solver(
        problem: P,
        settings: Settings,
        factory: LinearSolverFactory,
    ) -> Result<Self, ProbeError> {
        Self::set_up(Solver::with_linear_solver(problem, settings, factory)?)
    }

    fn set_up(mut solver: Solver<'static, P>) -> Result<Self, ProbeError> {
        solver.initialize().map_err(ProbeError::Initialization)?;
        // the Lagrangian gradient feeds the Newton right-hand side.
        solver.compute_residuals();
        // The initialization may have left the least-squares multiplier system
        // factored: not the Newton matrix, so not usable by the probe's solves.
        solver.kkt.factored = false;
        let assembled = vec![0.0; solver.kkt.nnz()];
        Ok(KktProbe { solver, assembled })
    }

    /// Sizes of the problem and of the KKT system.
    pub fn dims(&self) -> ProbeDims {
        let st = &self.solver.st;
        ProbeDims {
            n: st.n,
            m: st.m,
            slacks: st.ns,
            kkt_dim: st.n + st.m,
            kkt_nnz: self.solver.kkt.nnz(),
            jacobian_nnz: st.jac_rows.len(),
            hessian_nnz: st.hess_rows.len(),
        }
    }

    /// The current primal point `x` (length n).
    pub fn x(&self) -> &[f64] {
        &self.solver.cur.iterate.w[..self.solver.st.n]
    }

    /// The current slacks (length [`ProbeDims::slacks`], scaled).
    pub fn slacks(&self) -> &[f64] {
        &self.solver.cur.iterate.w[self.solver.st.n..]
    }

    /// The current constraint multipliers `y` (length m, scaled).
    pub fn multipliers(&self) -> &[f64] {
        &self.solver.cur.iterate.y
    }

    /// The barrier parameter μ the Newton right-hand side uses (the solver's `mu_init`).
    pub fn mu(&self) -> f64 {
        self.solver.barrier.mu
    }

    /// The problem.
    pub fn problem(&self) -> &P {
        &self.solver.nlp.problem
    }

    /// Moves the point to `x` (length n) and `y` (length m, scaled multipliers), keeping
    /// the slacks and bound multipliers, and re-evaluates `f`, `g`, `∇f` and the
    /// Jacobian there (as the solver does at an accepted point). Fixed variables keep
    /// their fixed value. The Hessian is not evaluated: call
    /// [`KktProbe::eval_hessian`]. Any factorization is discarded.
    ///
    /// Errors: wrong lengths, non-finite entries, an `x` not strictly inside its
    /// relaxed bounds, a failed evaluation.
    pub fn set_point(&mut self, x: &[f64], y: &[f64]) -> Result<(), ProbeError> {
        let s = &mut self.solver;
        let (n, m) = (s.st.n, s.st.m);
        check_len("x", x.len(), n)?;
        check_len("y", y.len(), m)?;
        check_finite("x", x)?;
        check_finite("y", y)?;
        for (i, &v) in x.iter().enumerate() {
            let (l, u) = (s.st.w_l[i], s.st.w_u[i]);
            let inside = v > l && v < u;
            if !s.st.fixed[i] && !inside {
                return Err(ProbeError::OutsideBounds {
                    index: i,
                    value: v,
                    lower: l,
                    upper: u,
                });
            }
        }
        s.kkt.factored = false;
        for (i, &v) in x.iter().enumerate() {
            if !s.st.fixed[i] {
                s.cur.iterate.w[i] = v;
            }
        }
        s.cur.iterate.y.copy_from_slice(y);
        let x = &s.cur.iterate.w[..n];
        s.cur.f = s.nlp.f(x).map_err(|source| ProbeError::Evaluation {
            what: "the objective",
            source,
        })?;
        s.nlp
            .g(x, &mut s.cur.g)
            .map_err(|source| ProbeError::Evaluation { what: "g", source })?;
        s.nlp
            .grad(x, &mut s.cur.grad)
            .map_err(|source| ProbeError::Evaluation {
                what: "the objective gradient",
                source,
            })?;
        s.nlp
            .jac(x, &s.st.jac_rows, &mut s.cur.jac)
            .map_err(|source| ProbeError::Evaluation {
                what: "the Jacobian",
                source,
            })?;
        s.st.constraint_residual(&s.cur.iterate.w, &s.cur.g, &mut s.cur.c);
        s.compute_residuals();
        Ok(())
    }

    /// Calls the problem's `prepare` at `x` (length n): the per-point work a problem
    /// does once before its evaluations, timed at a point of the caller's choice
    /// (problems that cache per-point work skip it at an unchanged point, so a timing
    /// alternates between two points). The probe's point does not move; the solver's
    /// evaluator forgets its cache, so the next evaluation prepares at the probe's
    /// point again.
    pub fn prepare_at(&mut self, x: &[f64]) -> Result<(), ProbeError> {
        let s = &mut self.solver;
        check_len("x", x.len(), s.st.n)?;
        check_finite("x", x)?;
        s.nlp.invalidate();
        s.nlp
            .problem
            .prepare(x)
            .map_err(|source| ProbeError::Evaluation {
                what: "prepare",
                source,
            })
    }

    /// Makes the next evaluation call the problem's `prepare` first, as at a new point.
    pub fn invalidate_prepare(&mut self) {
        self.solver.nlp.invalidate();
    }

    /// Scaled constraint values `g(x)` at the current point (all rows), through the
    /// solver's evaluator (prepare protocol, finiteness check, row scaling).
    pub fn eval_constraints(&mut self) -> Result<&[f64], ProbeError> {
        let s = &mut self.solver;
        let x = &s.cur.iterate.w[..s.st.n];
        s.nlp
            .g(x, &mut s.cur.g)
            .map_err(|source| ProbeError::Evaluation { what: "g", source })?;
        Ok(&s.cur.g)
    }

    /// Scaled Jacobian values at the current point, in the problem's pattern order.
    pub fn eval_jacobian(&mut self) -> Result<&[f64], ProbeError> {
        let s = &mut self.solver;
        let x = &s.cur.iterate.w[..s.st.n];
        s.nlp
            .jac(x, &s.st.jac_rows, &mut s.cur.jac)
            .map_err(|source| ProbeError::Evaluation {
                what: "the Jacobian",
                source,
            })?;
        Ok(&s.cur.jac)
    }

    /// Scaled Lagrangian Hessian `∇²f̃ + Σ y_j ∇²g̃_j` at the current point and
    /// multipliers (lower triangle, the problem's pattern order). The KKT matrix uses
    /// the last Hessian evaluated; none is evaluated by [`KktProbe::new`].
    pub fn eval_hessian(&mut self) -> Result<&[f64], ProbeError> {
        let s = &mut self.solver;
        let x = &s.cur.iterate.w[..s.st.n];
        s.nlp
            .hess(x, 1.0, &s.cur.iterate.y, &mut s.cur.hess)
            .map_err(|source| ProbeError::Evaluation {
                what: "the Hessian",
                source,
            })?;
        Ok(&s.cur.hess)
    }

    /// `Σ = z_l/(w − w_l) + z_u/(w_u − w)` per entry of `w = (x, s)` (length n + slacks),
    /// as last computed by [`KktProbe::assemble`] or a factorization.
    pub fn barrier_diagonal(&self) -> &[f64] {
        &self.solver.kkt.sigma
    }

    /// Assembles the reduced KKT matrix at the current point for δw, δc: computes `Σ`
    /// and fills the values (the lower-triangle pattern order: Hessian, diagonal,
    /// Jacobian, constraint diagonal) with the solver's fill. Returns the values. The
    /// factorization is not touched.
    pub fn assemble(&mut self, delta_w: f64, delta_c: f64) -> Result<&[f64], ProbeError> {
        check_regularization("delta_w", delta_w)?;
        check_regularization("delta_c", delta_c)?;
        let s = &mut self.solver;
        compute_sigma(&s.st, &s.cur.iterate, &mut s.kkt.sigma);
        Kkt::fill_into(
            &mut self.assembled,
            &s.st,
            (&s.kkt.hess_mask, &s.kkt.jac_mask),
            &s.kkt.sigma,
            Some(&s.cur.hess),
            &s.cur.jac,
            delta_w,
            delta_c,
        );
        Ok(&self.assembled)
    }

    /// One numeric factorization of the reduced KKT matrix at δw, δc (Σ, fill, LDLᵀ:
    /// one trial of the solver's inertia-correction loop). Returns its inertia; the
    /// correct one is `(n, m, 0)`. The refinement of later solves targets the same
    /// matrix with δc = 0.
    pub fn factor(&mut self, delta_w: f64, delta_c: f64) -> Result<Inertia, ProbeError> {
        check_regularization("delta_w", delta_w)?;
        check_regularization("delta_c", delta_c)?;
        let s = &mut self.solver;
        s.kkt.factored = false;
        compute_sigma(&s.st, &s.cur.iterate, &mut s.kkt.sigma);
        s.kkt.delta_w = delta_w;
        s.kkt.delta_c = delta_c;
        s.kkt.delta_c_target = 0.0;
        let inertia = s.kkt.factor_once(&s.st, Some(&s.cur.hess), &s.cur.jac)?;
        s.kkt.factored = inertia.zero == 0;
        Ok(inertia)
    }

    /// The solver's inertia correction (Algorithm IC) at the current point, as at the
    /// first iteration of a solve (no δw from earlier iterations): factors with δw = 0,
    /// then increases δw until the inertia is `(n, m, 0)`.
    pub fn factor_with_inertia_correction(&mut self) -> Result<InertiaCorrection, ProbeError> {
        let s = &mut self.solver;
        compute_sigma(&s.st, &s.cur.iterate, &mut s.kkt.sigma);
        s.kkt.forget_corrections();
        let before = s.kkt.n_factorizations;
        s.kkt
            .factor_with_inertia_correction(
                &s.st,
                &s.cur.hess,
                &s.cur.jac,
                s.barrier.mu,
                &s.settings,
                None,
            )
            .map_err(step_failure)?;
        Ok(InertiaCorrection {
            delta_w: s.kkt.delta_w,
            delta_c: s.kkt.delta_c,
            delta_c_target: s.kkt.delta_c_target,
            factorizations: s.kkt.n_factorizations - before,
        })
    }

    /// Solves the Newton system for the right-hand sides `r_w` (length n + slacks) and
    /// `r_y` (length m) with the last factorization, exactly as the solver does: the
    /// slack elimination, the backsolve, iterative refinement against the target
    /// matrix, and the slack steps. Writes `dw` (length n + slacks) and `dy`.
    pub fn solve(
        &mut self,
        r_w: &[f64],
        r_y: &[f64],
        dw: &mut [f64],
        dy: &mut [f64],
    ) -> Result<(), ProbeError> {
        let s = &mut self.solver;
        let (nw, m) = (s.st.nw, s.st.m);
        check_len("r_w", r_w.len(), nw)?;
        check_len("r_y", r_y.len(), m)?;
        check_len("dw", dw.len(), nw)?;
        check_len("dy", dy.len(), m)?;
        if !s.kkt.factored {
            return Err(ProbeError::NotFactored);
        }
        s.kkt.solve(&s.st, r_w, r_y, dw, dy)?;
        Ok(())
    }

    /// The solver's Newton right-hand side at the current point and μ,
    /// `(−(∇φ_μ + J_wᵀ y), −c)`, as `(r_w, r_y)`.
    pub fn newton_rhs(&mut self) -> (&[f64], &[f64]) {
        let mu = self.solver.barrier.mu;
        self.solver.assemble_rhs(mu);
        (&self.solver.work.rhs_w, &self.solver.work.rhs_y)
    }

    /// The solver's search direction `(dw, dy)` for its own right-hand side
    /// ([`KktProbe::newton_rhs`]) with the last factorization (refined, as
    /// [`KktProbe::solve`]).
    pub fn newton_step(&mut self) -> Result<(&[f64], &[f64]), ProbeError> {
        if !self.solver.kkt.factored {
            return Err(ProbeError::NotFactored);
        }
        let mu = self.solver.barrier.mu;
        let s = &mut self.solver;
        s.assemble_rhs(mu);
        s.kkt.solve(
            &s.st,
            &s.work.rhs_w,
            &s.work.rhs_y,
            &mut s.dir.dw,
            &mut s.dir.dy,
        )?;
        Ok((&s.dir.dw, &s.dir.dy))
    }

    /// The right-hand side of the reduced `(n + m)` system of the last
    /// [`KktProbe::solve`] or [`KktProbe::newton_step`] (zeros before the first).
    pub fn reduced_rhs(&self) -> &[f64] {
        &self.solver.kkt.b
    }

    /// One backsolve of the reduced `(n + m)` system with the last factorization, in
    /// place, without refinement (the backend's `solve_in_place`, the first half of
    /// what [`KktProbe::solve`] does).
    pub fn solve_reduced_unrefined(&mut self, rhs: &mut [f64]) -> Result<(), ProbeError> {
        let s = &mut self.solver;
        check_len("rhs", rhs.len(), s.st.n + s.st.m)?;
        check_finite("rhs", rhs)?;
        if !s.kkt.factored {
            return Err(ProbeError::NotFactored);
        }
        s.kkt.solver.solve_in_place(rhs)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::{DenseLdl, KktSolver};
    use crate::problem::{NlpDims, SparsityPattern};

    /// A small nonconvex NLP with one equality row, one inequality row and bounds:
    ///
    /// ```text
    /// min  x0² − x1² + x2² − 3·x3² + x0·x2 + 0.5·x1
    /// s.t. x0 + x1 + x2 + x3 = 1
    ///      x0² + x1 ≤ 2
    ///      −1 ≤ x1 ≤ 3,  x3 ≥ 0
    /// ```
    ///
    /// Gradients stay below 100, so the NLP scaling is 1 and the probe's values are
    /// the formulas below.
    struct Small;

    const N: usize = 4;
    const M: usize = 2;

    impl Small {
        /// Dense Lagrangian Hessian (full symmetric).
        fn hessian(y: &[f64]) -> [[f64; N]; N] {
            let mut h = [[0.0; N]; N];
            h[0][0] = 2.0 + 2.0 * y[1];
            h[1][1] = -2.0;
            h[2][2] = 2.0;
            h[3][3] = -6.0;
            h[0][2] = 1.0;
            h[2][0] = 1.0;
            h
        }
        /// Dense Jacobian.
        fn jacobian(x: &[f64]) -> [[f64; N]; M] {
            [[1.0; N], [2.0 * x[0], 1.0, 0.0, 0.0]]
        }
    }

    impl NlpProblem for Small {
        fn dims(&self) -> NlpDims {
            NlpDims { n: N, m: M }
        }
        fn bounds(&self, x_l: &mut [f64], x_u: &mut [f64], g_l: &mut [f64], g_u: &mut [f64]) {
            x_l.copy_from_slice(&[f64::NEG_INFINITY, -1.0, f64::NEG_INFINITY, 0.0]);
            x_u.copy_from_slice(&[f64::INFINITY, 3.0, f64::INFINITY, f64::INFINITY]);
            g_l.copy_from_slice(&[1.0, f64::NEG_INFINITY]);
            g_u.copy_from_slice(&[1.0, 2.0]);
        }
        fn initial_point(&self, x: &mut [f64]) {
            x.copy_from_slice(&[0.3, 0.5, 0.1, 0.2]);
        }
        fn jacobian_structure(&self) -> SparsityPattern {
            SparsityPattern {
                rows: vec![0, 0, 0, 0, 1, 1],
                cols: vec![0, 1, 2, 3, 0, 1],
            }
        }
        fn hessian_structure(&self) -> SparsityPattern {
            SparsityPattern {
                rows: vec![0, 1, 2, 3, 2],
                cols: vec![0, 1, 2, 3, 0],
            }
        }
        fn eval_f(&mut self, x: &[f64]) -> Result<f64, EvalError> {
            Ok(x[0] * x[0] - x[1] * x[1] + x[2] * x[2] - 3.0 * x[3] * x[3]
                + x[0] * x[2]
                + 0.5 * x[1])
        }
        fn eval_grad_f(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
            grad.copy_from_slice(&[
                2.0 * x[0] + x[2],
                -2.0 * x[1] + 0.5,
                2.0 * x[2] + x[0],
                -6.0 * x[3],
            ]);
            Ok(())
        }
        fn eval_g(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
            g[0] = x.iter().sum();
            g[1] = x[0] * x[0] + x[1];
            Ok(())
        }
        fn eval_jac_g(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
            values.copy_from_slice(&[1.0, 1.0, 1.0, 1.0, 2.0 * x[0], 1.0]);
            Ok(())
        }
        fn eval_h(
            &mut self,
            _x: &[f64],
            obj_factor: f64,
            lambda: &[f64],
            values: &mut [f64],
        ) -> Result<(), EvalError> {
            values.copy_from_slice(&[
                obj_factor * 2.0 + lambda[1] * 2.0,
                -2.0 * obj_factor,
                2.0 * obj_factor,
                -6.0 * obj_factor,
                obj_factor,
            ]);
            Ok(())
        }
    }

    fn quiet() -> Settings {
        Settings {
            print_level: 0,
            ..Settings::default()
        }
    }

    fn dense_factory() -> Box<dyn KktSolver> {
        Box::new(DenseLdl::default())
    }

    /// The default backend (the `linear_solver` default) as a factory.
    fn default_linear_solver() -> Box<dyn KktSolver> {
        Settings::default().linear_solver.build()
    }

    /// The point of the tests: away from the solver's start, with a multiplier on the
    /// nonlinear row.
    const X: [f64; N] = [0.4, 1.0, -0.3, 0.5];
    const Y: [f64; M] = [0.7, 0.25];

    fn probe_at(factory: LinearSolverFactory) -> KktProbe<Small> {
        let mut p = KktProbe::with_linear_solver(Small, quiet(), factory).expect("probe");
        p.set_point(&X, &Y).expect("point");
        p.eval_hessian().expect("hessian");
        p
    }

    /// The full (unreduced) Newton matrix in `(dx, ds, dy)`, built here from the
    /// formulas of the problem and the probe's Σ:
    /// `[[W + Σx + δw, 0, Jᵀ], [0, Σs + δw, −1], [J, −E, −δc]]`.
    fn full_newton_matrix(sigma: &[f64], dw: f64, dc: f64) -> Vec<Vec<f64>> {
        let d = N + 1 + M;
        let mut k = vec![vec![0.0; d]; d];
        let h = Small::hessian(&Y);
        let j = Small::jacobian(&X);
        for r in 0..N {
            for c in 0..N {
                k[r][c] = h[r][c];
            }
            k[r][r] += sigma[r] + dw;
        }
        k[N][N] = sigma[N] + dw;
        for (row, jr) in j.iter().enumerate() {
            for c in 0..N {
                k[N + 1 + row][c] = jr[c];
                k[c][N + 1 + row] = jr[c];
            }
            k[N + 1 + row][N + 1 + row] = -dc;
        }
        // the slack belongs to the inequality row 1: c_1 = g_1 − s
        k[N + 2][N] = -1.0;
        k[N][N + 2] = -1.0;
        k
    }

    /// `‖b − K x‖∞ / (‖K‖∞ ‖x‖∞ + ‖b‖∞)`.
    fn relative_residual(k: &[Vec<f64>], x: &[f64], b: &[f64]) -> f64 {
        let inf = |v: &[f64]| v.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let k_norm = k
            .iter()
            .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        let r: Vec<f64> = k
            .iter()
            .zip(b)
            .map(|(row, bi)| bi - row.iter().zip(x).map(|(a, xi)| a * xi).sum::<f64>())
            .collect();
        inf(&r) / (k_norm * inf(x) + inf(b))
    }

    #[test]
    fn inertia_matches_the_dense_reference_with_and_without_correction() {
        let mut sparse = probe_at(default_linear_solver);
        let mut dense = probe_at(dense_factory);
        assert_eq!(sparse.dims().kkt_dim, N + M);
        assert_eq!(sparse.dims().slacks, 1);
        // δw = 0: −3·x3² makes W + Σ indefinite on the equality row's null space
        // (W33 + Σ33 = −6 + 1/x3 = −4 along (0, 0, 1, −1))
        for dw in [0.0, 1e-4, 0.5, 10.0] {
            let a = sparse.factor(dw, 1e-8).expect("sparse factor");
            let b = dense.factor(dw, 1e-8).expect("dense factor");
            assert_eq!(a, b, "inertia at δw = {dw}");
        }
        let wrong = sparse.factor(0.0, 1e-8).unwrap();
        assert_ne!(
            (wrong.positive, wrong.negative),
            (N, M),
            "the test point must need a correction"
        );
        let ic = sparse.factor_with_inertia_correction().expect("correction");
        assert!(ic.delta_w > 0.0 && ic.factorizations >= 2, "{ic:?}");
        let at = dense.factor(ic.delta_w, ic.delta_c).unwrap();
        assert_eq!(
            at,
            Inertia {
                positive: N,
                negative: M,
                zero: 0
            }
        );
    }

    #[test]
    fn refined_solve_solves_the_full_newton_system() {
        let mut p = probe_at(default_linear_solver);
        let ic = p.factor_with_inertia_correction().expect("correction");
        assert_eq!(ic.delta_c_target, 0.0);
        let sigma = p.barrier_diagonal().to_vec();
        let r_w = [0.3, -1.2, 2.0, 0.7, -0.4];
        let r_y = [1.5, -0.25];
        let (mut dw, mut dy) = (vec![0.0; N + 1], vec![0.0; M]);
        p.solve(&r_w, &r_y, &mut dw, &mut dy).expect("solve");
        // the refinement target has δc = 0
        let k = full_newton_matrix(&sigma, ic.delta_w, 0.0);
        let sol: Vec<f64> = dw.iter().chain(&dy).copied().collect();
        let rhs: Vec<f64> = r_w.iter().chain(&r_y).copied().collect();
        let rel = relative_residual(&k, &sol, &rhs);
        assert!(rel < 1e-10, "relative residual {rel:e}");
    }

    #[test]
    fn unrefined_solve_solves_the_factored_reduced_system() {
        let mut p = probe_at(default_linear_solver);
        let (dw, dc) = (0.5, 1e-6);
        let inertia = p.factor(dw, dc).expect("factor");
        assert_eq!(inertia.zero, 0);
        let sigma = p.barrier_diagonal().to_vec();
        // reduced matrix [[W + Σx + δw, Jᵀ], [J, −D]], D = δc (eq), δc + 1/(Σs + δw) (ineq)
        let h = Small::hessian(&Y);
        let j = Small::jacobian(&X);
        let d = N + M;
        let mut k = vec![vec![0.0; d]; d];
        for r in 0..N {
            k[r][..N].copy_from_slice(&h[r]);
            k[r][r] += sigma[r] + dw;
        }
        for (row, jr) in j.iter().enumerate() {
            for c in 0..N {
                k[N + row][c] = jr[c];
                k[c][N + row] = jr[c];
            }
        }
        k[N][N] = -dc;
        k[N + 1][N + 1] = -(dc + 1.0 / (sigma[N] + dw));
        let b: Vec<f64> = (0..d).map(|i| (i as f64) * 0.7 - 1.3).collect();
        let mut x = b.clone();
        p.solve_reduced_unrefined(&mut x).expect("solve");
        let rel = relative_residual(&k, &x, &b);
        assert!(rel < 1e-10, "relative residual {rel:e}");
        // and the values the probe assembles are this matrix's lower triangle
        let values = p.assemble(dw, dc).expect("assemble").to_vec();
        let st = &p.solver.st;
        let mut dense = vec![vec![0.0; d]; d];
        let (nh, nj) = (st.hess_rows.len(), st.jac_rows.len());
        for (kk, v) in values.iter().enumerate() {
            let (r, c) = if kk < nh {
                (st.hess_rows[kk], st.hess_cols[kk])
            } else if kk < nh + N {
                (kk - nh, kk - nh)
            } else if kk < nh + N + nj {
                (N + st.jac_rows[kk - nh - N], st.jac_cols[kk - nh - N])
            } else {
                let i = N + kk - nh - N - nj;
                (i, i)
            };
            dense[r][c] += v;
        }
        for r in 0..d {
            for c in 0..=r {
                assert!(
                    (dense[r][c] - k[r][c]).abs() <= 1e-14 * k[r][c].abs().max(1.0),
                    "K[{r}][{c}] = {} assembled, {} expected",
                    dense[r][c],
                    k[r][c]
                );
            }
        }
    }

    #[test]
    fn bad_input_gives_errors_not_panics() {
        let mut p = KktProbe::new(Small, quiet()).expect("probe");
        assert!(matches!(
            p.set_point(&[0.0; 3], &Y),
            Err(ProbeError::Length { what: "x", .. })
        ));
        assert!(matches!(
            p.set_point(&[0.0, f64::NAN, 0.0, 1.0], &Y),
            Err(ProbeError::NonFinite {
                what: "x",
                index: 1,
                ..
            })
        ));
        assert!(matches!(
            p.set_point(&[0.0, 5.0, 0.0, 1.0], &Y),
            Err(ProbeError::OutsideBounds { index: 1, .. })
        ));
        assert!(matches!(
            p.factor(f64::NAN, 1e-8),
            Err(ProbeError::Regularization {
                what: "delta_w",
                ..
            })
        ));
        assert!(matches!(
            p.factor(0.0, -1.0),
            Err(ProbeError::Regularization {
                what: "delta_c",
                ..
            })
        ));
        assert!(matches!(
            p.prepare_at(&[1.0; 5]),
            Err(ProbeError::Length { what: "x", .. })
        ));
        let mut rhs = vec![0.0; N + M];
        assert_eq!(
            p.solve_reduced_unrefined(&mut rhs),
            Err(ProbeError::NotFactored)
        );
        assert!(matches!(p.newton_step(), Err(ProbeError::NotFactored)));
    }
}

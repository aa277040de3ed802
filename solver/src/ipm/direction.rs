//! the search direction. Evaluates the Hessian, forms Σ, factors the KKT
//! matrix with inertia correction, lets the adaptive oracle choose μ, and solves
//! for `(dw, dy)`; `dz` follows from the primal step.

use super::iterate::{bound_multiplier_step, compute_sigma};
use super::kkt::{CurvatureTest, Kkt};
use super::Solver;
use crate::problem::NlpProblem;
use crate::status::SolveStatus;

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// `Ok(true)`: a direction is in `dw, dy, dzl, dzu`; `Ok(false)`: none could be
    /// computed (go to restoration); `Err`: a final status.
    pub(crate) fn compute_search_direction(&mut self) -> Result<bool, SolveStatus> {
        let n = self.st.n;
        if self
            .nlp
            .hess(
                &self.cur.iterate.w[..n],
                1.0,
                &self.cur.iterate.y,
                &mut self.cur.hess,
            )
            .is_err()
        {
            return Err(SolveStatus::EvaluationError);
        }
        compute_sigma(&self.st, &self.cur.iterate, &mut self.kkt.sigma);
        // The inertia-free curvature test needs the direction of each trial, so the
        // right-hand side comes first (it does not depend on the factorization; the
        // oracle's μ does, so the test is off while the oracle chooses μ).
        let tol = self.settings.neg_curv_test_tol;
        let test_curvature = tol > 0.0 && !self.oracle_pending();
        if test_curvature {
            self.assemble_rhs(self.barrier.mu);
        }
        let with_delta_w = self.settings.neg_curv_test_reg;
        let (st, hess, rhs_w, rhs_y) =
            (&self.st, &self.cur.hess, &self.work.rhs_w, &self.work.rhs_y);
        let (dir_w, dir_y) = (&mut self.dir.dw, &mut self.dir.dy);
        let mut positive_curvature = |kkt: &mut Kkt| {
            if kkt.solve(st, rhs_w, rhs_y, dir_w, dir_y).is_err() {
                return false;
            }
            let (quad, norm2) = kkt.curvature(st, hess, dir_w, with_delta_w);
            quad >= tol * norm2
        };
        let test: Option<CurvatureTest<'_>> = if test_curvature {
            Some(&mut positive_curvature)
        } else {
            None
        };
        if self
            .kkt
            .factor_with_inertia_correction(
                &self.st,
                &self.cur.hess,
                &self.cur.jac,
                self.barrier.mu,
                &self.settings,
                test,
            )
            .is_err()
        {
            return Ok(false);
        }
        if self.oracle_pending() {
            self.choose_mu_by_oracle();
        }
        if !test_curvature {
            self.assemble_rhs(self.barrier.mu);
        }
        // the curvature test or the quality-function oracle already solved with the
        // accepted factorization
        let mut solved = self.kkt.curvature_accepted || self.take_oracle_direction();
        loop {
            if !solved
                && self
                    .kkt
                    .solve(
                        &self.st,
                        &self.work.rhs_w,
                        &self.work.rhs_y,
                        &mut self.dir.dw,
                        &mut self.dir.dy,
                    )
                    .is_err()
            {
                return Ok(false);
            }
            solved = false;
            // a refined residual this large: the matrix is numerically singular
            let ratio = self.kkt.residual_ratio;
            if ratio.is_nan() || ratio <= self.settings.residual_ratio_singular {
                break;
            }
            if self
                .kkt
                .refactor_as_singular(
                    &self.st,
                    &self.cur.hess,
                    &self.cur.jac,
                    self.barrier.mu,
                    &self.settings,
                )
                .is_err()
            {
                return Ok(false);
            }
        }
        bound_multiplier_step(
            &self.st,
            &self.cur.iterate,
            &self.dir.dw,
            self.barrier.mu,
            &mut self.dir.dzl,
            &mut self.dir.dzu,
        );
        self.apply_centrality_correctors();
        Ok(true)
    }

    /// Right-hand side `−(∇φ_μ + J_wᵀ y)`, `−c` of the reduced system (uses `r_d`).
    pub(crate) fn assemble_rhs(&mut self, mu: f64) {
        let st = &self.st;
        let kd = self.settings.kappa_d * mu;
        for i in 0..st.nw {
            self.work.rhs_w[i] = -self.work.lagrangian_gradient[i];
        }
        for (k, &i) in st.lower.iter().enumerate() {
            let d = self.cur.iterate.w[i] - st.w_l[i];
            self.work.rhs_w[i] +=
                -self.cur.iterate.zl[k] + mu / d - if st.lower_only[k] { kd } else { 0.0 };
        }
        for (k, &i) in st.upper.iter().enumerate() {
            let d = st.w_u[i] - self.cur.iterate.w[i];
            self.work.rhs_w[i] +=
                self.cur.iterate.zu[k] - mu / d + if st.upper_only[k] { kd } else { 0.0 };
        }
        for j in 0..st.m {
            self.work.rhs_y[j] = -self.cur.c[j];
        }
    }
}

//! Initialization (Wächter & Biegler §3.6): scaling, bound relaxation, bound push
//! of x₀ and of the slacks, z₀ = `bound_mult_init_val`, and least-squares λ₀ (or
//! the problem's multipliers for a warm start).

use super::iterate::{average_complementarity, inf_norm, Iterate};
use super::structure::RowKind;
use super::Solver;
use crate::problem::NlpProblem;
use crate::status::SolveStatus;

/// Pushes `v` into `[l, u]` by Ipopt's rule with absolute push κ₁ and relative push κ₂.
pub(crate) fn push_into_bounds(v: f64, l: f64, u: f64, k1: f64, k2: f64) -> f64 {
    let mut x = v;
    match (l.is_finite(), u.is_finite()) {
        (true, true) => {
            let pl = (k1 * l.abs().max(1.0)).min(k2 * (u - l));
            let pu = (k1 * u.abs().max(1.0)).min(k2 * (u - l));
            x = x.max(l + pl).min(u - pu);
            if !(x > l && x < u) {
                x = 0.5 * (l + u);
            }
        }
        (true, false) => x = x.max(l + k1 * l.abs().max(1.0)),
        (false, true) => x = x.min(u - k1 * u.abs().max(1.0)),
        (false, false) => {}
    }
    x
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// everything before iteration 0. Errors are final statuses.
    pub(crate) fn initialize(&mut self) -> Result<(), SolveStatus> {
        let n = self.st.n;
        let warm = self.settings.warm_start_init_point;
        let (k1, k2) = if warm {
            (
                self.settings.warm_start_bound_push,
                self.settings.warm_start_bound_frac,
            )
        } else {
            (self.settings.bound_push, self.settings.bound_frac)
        };
        // The scaling keeps the gradients below `nlp_scaling_max_gradient` both at
        // the user's x₀ (where Ipopt's gradient-based scaling evaluates them) and at
        // the pushed point the iteration starts from: each factor is the smaller of
        // the two. Where x₀ lies outside its bounds the two differ (HS 16 from
        // (−2, 1): ‖∇f‖∞ 2406 at x₀, 151 at the pushed point; the scaling of the
        // pushed point alone leads to the other local minimum). Only the pushed
        // point counts where the functions cannot be evaluated at x₀.
        let x_user: Vec<f64> = (0..n)
            .map(|i| {
                if self.st.fixed[i] {
                    self.st.x_l[i]
                } else {
                    self.x0[i]
                }
            })
            .collect();
        // x₀ pushed into the user's bounds (fixed variables stay at theirs)
        let mut x: Vec<f64> = (0..n)
            .map(|i| {
                let (l, u) = (self.st.x_l[i], self.st.x_u[i]);
                if self.st.fixed[i] {
                    l
                } else {
                    push_into_bounds(x_user[i], l, u, k1, k2)
                }
            })
            .collect();
        self.nlp.invalidate();
        let scaled_at_user =
            x_user.iter().all(|v| v.is_finite()) && self.compute_scaling(&x_user).is_ok();
        self.nlp.invalidate();
        if scaled_at_user {
            // ... and no larger than the pushed point's (where the push moved x₀)
            if x != x_user {
                let (obj_user, con_user) = (self.nlp.obj_scale, self.nlp.con_scale.clone());
                if self.compute_scaling(&x).is_ok() {
                    self.nlp.obj_scale = self.nlp.obj_scale.min(obj_user);
                    for (c, u) in self.nlp.con_scale.iter_mut().zip(&con_user) {
                        *c = c.min(*u);
                    }
                } else {
                    self.nlp.obj_scale = obj_user;
                    self.nlp.con_scale.copy_from_slice(&con_user);
                }
                self.nlp.invalidate();
            }
        } else if let Err(e) = self.compute_scaling(&x) {
            self.out
                .logger
                .write(1, &format!("evaluation error at the start point: {e}\n"));
            return Err(SolveStatus::EvaluationError);
        }
        let con_scale = self.nlp.con_scale.clone();
        self.st.finish_bounds(&con_scale, &self.settings);
        let st = &self.st;
        // The starting point: x₀ pushed into the relaxed bounds, as Ipopt pushes it
        // (into the bounds its `bound_relax_factor` moved; pushing into the user's
        // bounds instead starts 1e-8 away, 2.5e-5 relative on HS 97's small boxes).
        for i in 0..n {
            if !st.fixed[i] {
                x[i] = push_into_bounds(x_user[i], st.w_l[i], st.w_u[i], k1, k2);
            }
        }
        self.cur.reset_iterate(st);
        self.trial.reset_iterate(st);
        self.best.iterate = Iterate::zeros(st);
        self.best.valid = false;
        self.best.error = f64::INFINITY;
        self.dir.size_bound_steps(st);
        self.kkt.sigma.iter_mut().for_each(|v| *v = 0.0);
        self.kkt.forget_corrections();
        self.cur.iterate.w[..n].copy_from_slice(&x);
        // first evaluation
        let ok = self.nlp.f(&x).and_then(|f| {
            self.cur.f = f;
            self.nlp.g(&x, &mut self.cur.g)?;
            self.nlp.grad(&x, &mut self.cur.grad)?;
            self.nlp.jac(&x, &self.st.jac_rows, &mut self.cur.jac)
        });
        if let Err(e) = ok {
            self.out
                .logger
                .write(1, &format!("evaluation error at the start point: {e}\n"));
            return Err(SolveStatus::EvaluationError);
        }
        let st = &self.st;
        // slacks from g(x₀), pushed inside
        let (sk1, sk2) = if warm {
            (
                self.settings.warm_start_slack_bound_push,
                self.settings.warm_start_slack_bound_frac,
            )
        } else {
            (
                self.settings.slack_bound_push,
                self.settings.slack_bound_frac,
            )
        };
        for (k, &j) in st.slack_row.iter().enumerate() {
            let i = n + k;
            self.cur.iterate.w[i] = push_into_bounds(self.cur.g[j], st.w_l[i], st.w_u[i], sk1, sk2);
        }
        // bound multipliers and λ
        let z0 = self.settings.bound_mult_init_val;
        self.cur.iterate.zl.iter_mut().for_each(|v| *v = z0);
        self.cur.iterate.zu.iter_mut().for_each(|v| *v = z0);
        let mut have_y = false;
        if warm {
            have_y = self.warm_start_multipliers();
        }
        if !have_y {
            self.least_squares_multipliers(self.settings.constr_mult_init_max);
        }
        self.st
            .constraint_residual(&self.cur.iterate.w, &self.cur.g, &mut self.cur.c);
        // barrier parameter and filter
        self.barrier.mu = self.settings.mu_init;
        self.barrier.tau = self.settings.tau_min.max(1.0 - self.barrier.mu);
        let theta0 = self.cur.c.iter().map(|v| v.abs()).sum::<f64>();
        self.ls.theta_max = self.settings.theta_max_fact * theta0.max(1.0);
        self.ls.theta_min = self.settings.theta_min_fact * theta0.max(1.0);
        self.ls.filter.clear();
        self.iter = 0;
        self.acceptable = Default::default();
        self.ls.tiny_step = false;
        self.ls.tiny_count = 0;
        self.ls.last_rejection_by_filter = false;
        self.ls.successive_filter_rejections = 0;
        self.ls.filter_resets = 0;
        self.ls.soft.active = false;
        self.ls.soft.iterations = 0;
        self.out.last_record = super::state::empty_record();
        self.out.history.clear();
        self.barrier.adaptive = Default::default();
        self.barrier.adaptive.mu_max = if self.settings.mu_max_fact > 0.0 {
            (self.settings.mu_max_fact
                * average_complementarity(&self.st, &self.cur.iterate).max(self.barrier.mu))
            .min(self.settings.mu_max)
        } else {
            self.settings.mu_max
        };
        Ok(())
    }

    /// λ from `min ‖∇f + Jᵀλ − z‖²` (the augmented system with an identity block),
    /// set to zero if larger than `threshold` in ∞-norm (`constr_mult_init_max` for
    /// λ₀, `constr_mult_reset_threshold` after restoration).
    pub(crate) fn least_squares_multipliers(&mut self, threshold: f64) {
        let st = &self.st;
        let n = st.n;
        self.cur.iterate.y.iter_mut().for_each(|v| *v = 0.0);
        if st.n_constraining_rows() == 0 || threshold <= 0.0 {
            return;
        }
        if self
            .kkt
            .factor_least_squares(st, &self.cur.jac, &self.settings)
            .is_err()
        {
            return;
        }
        // rhs_w = −(∇f_w − z_l + z_u), rhs_y = 0
        for i in 0..st.nw {
            self.work.rhs_w[i] = if i < n { -self.cur.grad[i] } else { 0.0 };
        }
        for (k, &i) in st.lower.iter().enumerate() {
            self.work.rhs_w[i] += self.cur.iterate.zl[k];
        }
        for (k, &i) in st.upper.iter().enumerate() {
            self.work.rhs_w[i] -= self.cur.iterate.zu[k];
        }
        self.work.rhs_y.iter_mut().for_each(|v| *v = 0.0);
        let st = &self.st;
        if self
            .kkt
            .solve(
                st,
                &self.work.rhs_w,
                &self.work.rhs_y,
                &mut self.work.scratch_w,
                &mut self.work.scratch_y,
            )
            .is_err()
        {
            return;
        }
        if inf_norm(&self.work.scratch_y) <= threshold {
            for j in 0..st.m {
                self.cur.iterate.y[j] = if st.row_kind[j] == RowKind::Free {
                    0.0
                } else {
                    self.work.scratch_y[j]
                };
            }
        }
    }

    /// Multipliers from `NlpProblem::initial_multipliers`; false if absent or malformed.
    fn warm_start_multipliers(&mut self) -> bool {
        let Some(im) = self.nlp.problem.initial_multipliers() else {
            return false;
        };
        let st = &self.st;
        let (n, m) = (st.n, st.m);
        if im.lambda.len() != m || im.z_l.len() != n || im.z_u.len() != n {
            return false;
        }
        if im
            .lambda
            .iter()
            .chain(&im.z_l)
            .chain(&im.z_u)
            .any(|v| !v.is_finite())
        {
            return false;
        }
        let sf = self.nlp.obj_scale;
        let push = self.settings.warm_start_mult_bound_push;
        let cap = self.settings.warm_start_mult_init_max;
        for j in 0..m {
            self.cur.iterate.y[j] = (im.lambda[j] * sf / self.nlp.con_scale[j]).clamp(-cap, cap);
            if st.row_kind[j] == RowKind::Free {
                self.cur.iterate.y[j] = 0.0;
            }
        }
        for (k, &i) in st.lower.iter().enumerate() {
            let v = if i < n {
                im.z_l[i] * sf
            } else {
                -self.cur.iterate.y[st.slack_row[i - n]]
            };
            self.cur.iterate.zl[k] = v.max(push).min(cap);
        }
        for (k, &i) in st.upper.iter().enumerate() {
            let v = if i < n {
                im.z_u[i] * sf
            } else {
                self.cur.iterate.y[st.slack_row[i - n]]
            };
            self.cur.iterate.zu[k] = v.max(push).min(cap);
        }
        true
    }
}

//! The feasibility restoration phase (Wächter & Biegler §3.3):
//!
//! ```text
//! min  ρ Σ(p + n) + ζ/2 ‖D_R (x − x_R)‖²   s.t.  g(x) − p + n ∈ [g_l, g_u],  p, n ≥ 0,  x_l ≤ x ≤ x_u
//! ```
//!
//! with ρ = `resto_penalty_parameter`, ζ = √μ · `resto_proximity_weight`,
//! D_R = diag(min(1, 1/|x_R|)). It is an [`NlpProblem`] wrapping the (scaled)
//! original one and is solved by this same interior-point solver, with its own
//! filter; it returns once θ ≤ κ_resto θ_R and the point is acceptable to the
//! original filter. If it converges without that, the point is a stationary point
//! of the infeasibility: local infeasibility.

use super::eval::ScaledEval;
use super::iterate::{barrier_value, inf_norm};
use super::structure::{RowKind, Structure};
use super::{Exit, Solver};
use crate::log::StepTag;
use crate::problem::{EvalError, NlpDims, NlpProblem, SparsityPattern};
use crate::status::SolveStatus;

/// The restoration NLP over `(x, p, n)` (in the outer problem's scaled units).
pub(crate) struct RestoProblem<'b> {
    outer: &'b mut dyn ScaledEval,
    st: &'b Structure,
    /// Outer rows that take part (the non-free ones), in order.
    rows: Vec<usize>,
    /// Outer Jacobian entries kept (those of the non-free rows).
    jac_keep: Vec<usize>,
    /// Inner row of each outer row.
    row_pos: Vec<usize>,
    x_ref: Vec<f64>,
    d2: Vec<f64>,
    rho: f64,
    zeta: f64,
    x_init: Vec<f64>,
    g_buf: Vec<f64>,
    jac_buf: Vec<f64>,
    lam_buf: Vec<f64>,
}

impl<'b> RestoProblem<'b> {
    fn mr(&self) -> usize {
        self.rows.len()
    }
}

impl<'b> NlpProblem for RestoProblem<'b> {
    fn dims(&self) -> NlpDims {
        NlpDims {
            n: self.st.n + 2 * self.mr(),
            m: self.mr(),
        }
    }
    fn bounds(&self, x_l: &mut [f64], x_u: &mut [f64], g_l: &mut [f64], g_u: &mut [f64]) {
        let n = self.st.n;
        x_l[..n].copy_from_slice(&self.st.w_l[..n]);
        x_u[..n].copy_from_slice(&self.st.w_u[..n]);
        for i in n..x_l.len() {
            x_l[i] = 0.0;
            x_u[i] = f64::INFINITY;
        }
        for (r, &j) in self.rows.iter().enumerate() {
            match self.st.row_kind[j] {
                RowKind::Eq => {
                    g_l[r] = self.st.eq_rhs[j];
                    g_u[r] = self.st.eq_rhs[j];
                }
                RowKind::Ineq(k) => {
                    g_l[r] = self.st.w_l[n + k];
                    g_u[r] = self.st.w_u[n + k];
                }
                RowKind::Free => {}
            }
        }
    }
    fn initial_point(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.x_init);
    }
    fn jacobian_structure(&self) -> SparsityPattern {
        let n = self.st.n;
        let mr = self.mr();
        let mut p = SparsityPattern::default();
        for &k in &self.jac_keep {
            p.push(self.row_pos[self.st.jac_rows[k]], self.st.jac_cols[k]);
        }
        for r in 0..mr {
            p.push(r, n + r);
        }
        for r in 0..mr {
            p.push(r, n + mr + r);
        }
        p
    }
    fn hessian_structure(&self) -> SparsityPattern {
        let mut p = SparsityPattern {
            rows: self.st.hess_rows.clone(),
            cols: self.st.hess_cols.clone(),
        };
        for i in 0..self.st.n {
            p.push(i, i);
        }
        p
    }
    fn eval_f(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        let n = self.st.n;
        let pn: f64 = x[n..].iter().sum();
        let mut prox = 0.0;
        for i in 0..n {
            let d = x[i] - self.x_ref[i];
            prox += self.d2[i] * d * d;
        }
        Ok(self.rho * pn + 0.5 * self.zeta * prox)
    }
    fn eval_grad_f(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        let n = self.st.n;
        for i in 0..n {
            grad[i] = self.zeta * self.d2[i] * (x[i] - self.x_ref[i]);
        }
        grad[n..].iter_mut().for_each(|v| *v = self.rho);
        Ok(())
    }
    fn eval_g(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        let n = self.st.n;
        let mr = self.mr();
        self.outer.g(&x[..n], &mut self.g_buf)?;
        for (r, &j) in self.rows.iter().enumerate() {
            g[r] = self.g_buf[j] - x[n + r] + x[n + mr + r];
        }
        Ok(())
    }
    fn eval_jac_g(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        let n = self.st.n;
        let mr = self.mr();
        self.outer
            .jac(&x[..n], &self.st.jac_rows, &mut self.jac_buf)?;
        let nk = self.jac_keep.len();
        for (t, &k) in self.jac_keep.iter().enumerate() {
            values[t] = self.jac_buf[k];
        }
        values[nk..nk + mr].iter_mut().for_each(|v| *v = -1.0);
        values[nk + mr..].iter_mut().for_each(|v| *v = 1.0);
        Ok(())
    }
    fn eval_h(
        &mut self,
        x: &[f64],
        obj_factor: f64,
        lambda: &[f64],
        values: &mut [f64],
    ) -> Result<(), EvalError> {
        let n = self.st.n;
        self.lam_buf.iter_mut().for_each(|v| *v = 0.0);
        for (r, &j) in self.rows.iter().enumerate() {
            self.lam_buf[j] = lambda[r];
        }
        let nh = self.st.hess_rows.len();
        self.outer
            .hess(&x[..n], 0.0, &self.lam_buf, &mut values[..nh])?;
        for i in 0..n {
            values[nh + i] = obj_factor * self.zeta * self.d2[i];
        }
        Ok(())
    }
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// Runs the restoration phase from the current iterate. `None`: a new acceptable
    /// iterate is current; `Some(exit)`: the solve ends.
    pub(crate) fn restoration_phase(&mut self) -> Option<Exit> {
        if self.is_restoration {
            return Some(Exit::Status(SolveStatus::RestorationFailed));
        }
        // As Ipopt: restoration called at a point that meets the acceptable
        // tolerances stops there ("restoration phase called at acceptable point").
        if self.current_is_acceptable() {
            return Some(Exit::Status(SolveStatus::SolvedToAcceptableLevel));
        }
        let st = &self.st;
        let (n, m) = (st.n, st.m);
        let theta_r = self.res.theta;
        if theta_r <= 1e-3 * self.settings.tol.min(self.settings.constr_viol_tol)
            || st.n_constraining_rows() == 0
        {
            // nothing to restore: the line search failed at a (nearly) feasible point
            return Some(Exit::Status(if self.current_is_acceptable() {
                SolveStatus::SolvedToAcceptableLevel
            } else {
                SolveStatus::RestorationFailed
            }));
        }
        // the current point enters the filter
        let kd = self.settings.kappa_d;
        let phi_r = barrier_value(st, &self.cur.w, self.f, self.mu, kd);
        self.filter.add(theta_r, phi_r);

        let rho = self.settings.resto_penalty_parameter;
        let mu_r = self.mu.max(inf_norm(&self.c)).min(1e2);
        let zeta = self.mu.sqrt() * self.settings.resto_proximity_weight;
        let rows: Vec<usize> = (0..m)
            .filter(|&j| st.row_kind[j] != RowKind::Free)
            .collect();
        let mr = rows.len();
        let mut row_pos = vec![usize::MAX; m];
        for (r, &j) in rows.iter().enumerate() {
            row_pos[j] = r;
        }
        let jac_keep: Vec<usize> = (0..st.jac_rows.len())
            .filter(|&k| st.row_kind[st.jac_rows[k]] != RowKind::Free)
            .collect();
        let x_ref: Vec<f64> = self.cur.w[..n].to_vec();
        let d2: Vec<f64> = x_ref
            .iter()
            .map(|x| (1.0f64).min(1.0 / x.abs()).powi(2))
            .collect();
        let mut x_init = vec![0.0; n + 2 * mr];
        x_init[..n].copy_from_slice(&x_ref);
        for (r, &j) in rows.iter().enumerate() {
            let c = self.c[j];
            let a = (mu_r - rho * c) / (2.0 * rho);
            let nn = a + (a * a + mu_r * c / (2.0 * rho)).sqrt();
            let nn = nn.max(1e-300);
            let pp = (c + nn).max(1e-300);
            x_init[n + r] = pp;
            x_init[n + mr + r] = nn;
        }
        let mut settings = self.settings.clone();
        settings.mu_init = mu_r;
        // the restoration problem is solved with the robust monotone strategy
        settings.mu_strategy = crate::settings::MuStrategy::Monotone;
        settings.nlp_scaling_method = crate::settings::NlpScalingMethod::None;
        settings.obj_scaling_factor = 1.0;
        settings.bound_relax_factor = 0.0;
        settings.warm_start_init_point = true;
        settings.warm_start_bound_push = 1e-12;
        settings.warm_start_bound_frac = 1e-12;
        settings.warm_start_slack_bound_push = 1e-12;
        settings.warm_start_slack_bound_frac = 1e-12;
        settings.warm_start_mult_bound_push = 1e-12;
        settings.start_with_resto = false;
        settings.keep_history = false;
        settings.presolve_single_variable_rows = false;
        settings.max_iter = settings
            .max_iter
            .min(self.iter + self.iter_offset + settings.max_resto_iter);

        // exit test: θ reduced enough and acceptable to the outer filter
        let filter = self.filter.clone();
        let outer_mu = self.mu;
        let kappa_resto = self.settings.required_infeasibility_reduction;
        let st_ref: &Structure = &self.st;
        let mut w_buf = vec![0.0; st_ref.nw];
        let exit_test = move |p: &mut RestoProblem<'_>, w: &[f64], g: &[f64]| -> bool {
            let n = st_ref.n;
            let mr = p.rows.len();
            let nr = n + 2 * mr;
            let mut theta = 0.0;
            for (r, &j) in p.rows.iter().enumerate() {
                let g_orig = g[r] + w[n + r] - w[n + mr + r];
                theta += match st_ref.row_kind[j] {
                    RowKind::Eq => (g_orig - st_ref.eq_rhs[j]).abs(),
                    RowKind::Ineq(k) => (g_orig - w[nr + k]).abs(),
                    RowKind::Free => 0.0,
                };
            }
            if theta > kappa_resto * theta_r {
                return false;
            }
            let Ok(f) = p.outer.f(&w[..n]) else {
                return false;
            };
            w_buf[..n].copy_from_slice(&w[..n]);
            w_buf[n..].copy_from_slice(&w[nr..nr + st_ref.ns]);
            let phi = barrier_value(st_ref, &w_buf, f, outer_mu, kd);
            filter.acceptable(theta, phi)
        };
        let problem = RestoProblem {
            outer: &mut self.nlp,
            st: &self.st,
            rows,
            jac_keep,
            row_pos,
            x_ref,
            d2,
            rho,
            zeta,
            x_init,
            g_buf: vec![0.0; m],
            jac_buf: vec![0.0; self.st.jac_rows.len()],
            lam_buf: vec![0.0; m],
        };
        let mut observer = self.observer.take();
        let logger = std::mem::take(&mut self.logger);
        let mut inner = match Solver::with_linear_solver(problem, settings, self.factory) {
            Ok(s) => s,
            Err(_) => {
                self.logger = logger;
                self.observer = observer;
                return Some(Exit::Status(SolveStatus::RestorationFailed));
            }
        };
        inner.logger = logger;
        if let Some(o) = observer.as_deref_mut() {
            inner.observer = Some(Box::new(Forward(o)));
        }
        inner.resto_exit = Some(Box::new(exit_test));
        inner.is_restoration = true;
        inner.iter_offset = self.iter + self.iter_offset;
        inner.start_time = self.start_time;
        let exit = match inner.initialize() {
            Ok(()) => {
                // bound multipliers: the outer ones, capped at ρ; p and n: μ/p, μ/n
                let inner_st = &inner.st;
                let outer_zl = dense_multipliers(&self.st.lower, &self.cur.zl, self.st.nw);
                let outer_zu = dense_multipliers(&self.st.upper, &self.cur.zu, self.st.nw);
                for (k, &i) in inner_st.lower.iter().enumerate() {
                    let oi = outer_index(i, n, mr);
                    inner.cur.zl[k] = match oi {
                        Some(o) => outer_zl[o].min(rho).max(1e-12),
                        None => mu_r / inner.cur.w[i].max(1e-300),
                    };
                }
                for (k, &i) in inner_st.upper.iter().enumerate() {
                    if let Some(o) = outer_index(i, n, mr) {
                        inner.cur.zu[k] = outer_zu[o].min(rho).max(1e-12);
                    }
                }
                inner.cur.y.iter_mut().for_each(|v| *v = 0.0);
                inner.main_loop()
            }
            Err(s) => Exit::Status(s),
        };
        // collect what the outer problem needs, then drop the inner solver
        let inner_w = inner.cur.w.clone();
        let inner_zl = dense_multipliers(&inner.st.lower, &inner.cur.zl, inner.st.nw);
        let inner_zu = dense_multipliers(&inner.st.upper, &inner.cur.zu, inner.st.nw);
        let inner_iters = inner.iter;
        self.inner_linear_time += inner.kkt.time + inner.inner_linear_time;
        self.inner_factorizations += inner.kkt.n_factorizations + inner.inner_factorizations;
        let logger = std::mem::take(&mut inner.logger);
        drop(inner);
        self.logger = logger;
        self.observer = observer;
        self.nlp.invalidate();
        self.resto_iterations += inner_iters;
        self.iter += inner_iters.saturating_sub(1);
        if inner_w.len() != n + 2 * mr + self.st.ns {
            return Some(Exit::Status(SolveStatus::RestorationFailed));
        }
        let adopt = |s: &mut Self| -> bool {
            let n = s.st.n;
            let nr = n + 2 * mr;
            s.cur.w[..n].copy_from_slice(&inner_w[..n]);
            for k in 0..s.st.ns {
                s.cur.w[n + k] = inner_w[nr + k];
            }
            let thr = s.settings.bound_mult_reset_threshold;
            for (k, &i) in s.st.lower.iter().enumerate() {
                let v = inner_zl[inner_index(i, n, mr)];
                s.cur.zl[k] = if v > thr || !(v > 0.0) { 1.0 } else { v };
            }
            for (k, &i) in s.st.upper.iter().enumerate() {
                let v = inner_zu[inner_index(i, n, mr)];
                s.cur.zu[k] = if v > thr || !(v > 0.0) { 1.0 } else { v };
            }
            let x = s.cur.w[..n].to_vec();
            let ok = s.nlp.f(&x).and_then(|f| {
                s.f = f;
                s.nlp.g(&x, &mut s.g)?;
                s.nlp.grad(&x, &mut s.grad)?;
                s.nlp.jac(&x, &s.st.jac_rows, &mut s.jac)
            });
            if ok.is_err() {
                return false;
            }
            s.st.constraint_residual(&s.cur.w, &s.g, &mut s.c);
            s.least_squares_multipliers();
            s.last_record.step_tag = StepTag::Restoration;
            s.last_record.alpha_pr = 1.0;
            s.last_record.alpha_du = 1.0;
            s.last_record.ls_trials = 0;
            s.last_record.regularization = None;
            true
        };
        match exit {
            Exit::RestorationSuccess => {
                if adopt(self) {
                    None
                } else {
                    Some(Exit::Status(SolveStatus::RestorationFailed))
                }
            }
            Exit::Status(SolveStatus::Solved)
            | Exit::Status(SolveStatus::SolvedToAcceptableLevel) => {
                if !adopt(self) {
                    return Some(Exit::Status(SolveStatus::RestorationFailed));
                }
                let viol = (0..m).fold(0.0f64, |v, j| {
                    v.max(self.c[j].abs() / self.nlp.con_scale[j])
                });
                if viol <= self.settings.constr_viol_tol {
                    // feasible but not acceptable to the filter: continue from here
                    self.filter.clear();
                    None
                } else {
                    self.compute_residuals();
                    Some(Exit::Status(SolveStatus::LocalInfeasibility))
                }
            }
            Exit::Status(
                s @ (SolveStatus::MaxIterations
                | SolveStatus::MaxWallTime
                | SolveStatus::UserRequestedStop),
            ) => Some(Exit::Status(s)),
            Exit::Status(SolveStatus::LocalInfeasibility)
            | Exit::Status(SolveStatus::RestorationFailed) => {
                // the restoration problem itself got stuck: if it is a stationary point
                // of the infeasibility, report local infeasibility
                Some(Exit::Status(SolveStatus::RestorationFailed))
            }
            Exit::Status(_) => Some(Exit::Status(SolveStatus::RestorationFailed)),
        }
    }
}

/// Forwards the outer observer to the restoration solver.
struct Forward<'r, 'a>(&'r mut (dyn crate::log::Observer + 'a));

impl crate::log::Observer for Forward<'_, '_> {
    fn on_iteration(&mut self, record: &crate::log::IterationRecord) -> std::ops::ControlFlow<()> {
        self.0.on_iteration(record)
    }
}

fn dense_multipliers(idx: &[usize], z: &[f64], len: usize) -> Vec<f64> {
    let mut d = vec![0.0; len];
    for (k, &i) in idx.iter().enumerate() {
        d[i] = z[k];
    }
    d
}

/// Outer `w` index of an inner `w` index (x or slack), `None` for p and n.
fn outer_index(i: usize, n: usize, mr: usize) -> Option<usize> {
    if i < n {
        Some(i)
    } else if i >= n + 2 * mr {
        Some(i - 2 * mr)
    } else {
        None
    }
}

/// Inner `w` index of an outer `w` index.
fn inner_index(i: usize, n: usize, mr: usize) -> usize {
    if i < n {
        i
    } else {
        i + 2 * mr
    }
}

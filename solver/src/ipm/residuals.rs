//! Residuals of the primal-dual equations, the scaled optimality error
//! `E_μ = max{‖∇L‖∞/s_d, ‖c‖∞, ‖XZe − μe‖∞/s_c}`, the termination tests and the
//! conversion of the final iterate back to the user's units.

use super::iterate::{inf_norm, one_norm};
use super::{Exit, Solver};
use crate::problem::NlpProblem;
use crate::solution::{SolveResult, SolveStats};
use crate::status::SolveStatus;

/// Measures of the current iterate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Residuals {
    /// Scaled ‖∇_w L‖∞.
    pub dual_inf: f64,
    /// Scaled ‖c‖∞.
    pub primal_inf: f64,
    /// Scaled ‖XZe‖∞.
    pub compl: f64,
    /// Scaled ‖XZe − μe‖∞.
    pub compl_mu: f64,
    /// E₀.
    pub e0: f64,
    /// E_μ.
    pub emu: f64,
    /// Unscaled dual infeasibility.
    pub unscaled_dual: f64,
    /// Unscaled constraint violation (∞-norm of c in user units).
    pub unscaled_primal: f64,
    /// Unscaled complementarity.
    pub unscaled_compl: f64,
    /// θ = ‖c‖₁ (scaled).
    pub theta: f64,
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// `∇_w L = (∇f + Jᵀy, −y_I) − z_l + z_u` into `self.work.lagrangian_gradient` (fixed variables zeroed).
    pub(crate) fn lagrangian_gradient(&mut self) {
        let n = self.st.n;
        self.work.lagrangian_gradient[..n].copy_from_slice(&self.cur.grad);
        for k in 0..self.st.jac_rows.len() {
            let (r, c) = (self.st.jac_rows[k], self.st.jac_cols[k]);
            self.work.lagrangian_gradient[c] += self.cur.jac[k] * self.cur.iterate.y[r];
        }
        for (k, &j) in self.st.slack_row.iter().enumerate() {
            self.work.lagrangian_gradient[n + k] = -self.cur.iterate.y[j];
        }
        for (k, &i) in self.st.lower.iter().enumerate() {
            self.work.lagrangian_gradient[i] -= self.cur.iterate.zl[k];
        }
        for (k, &i) in self.st.upper.iter().enumerate() {
            self.work.lagrangian_gradient[i] += self.cur.iterate.zu[k];
        }
        for i in 0..n {
            if self.st.fixed[i] {
                self.work.lagrangian_gradient[i] = 0.0;
            }
        }
    }

    /// The primal-dual error of the barrier problem at the current iterate (the
    /// soft restoration phase's measure): the mean absolute entry of ∇_w L, of c and
    /// of XZe − μe, summed over the three parts that exist.
    pub(crate) fn primal_dual_error(&mut self, mu: f64) -> f64 {
        self.lagrangian_gradient();
        let st = &self.st;
        let w = &self.cur.iterate.w;
        let mut compl = 0.0;
        for (k, &i) in st.lower.iter().enumerate() {
            compl += ((w[i] - st.w_l[i]) * self.cur.iterate.zl[k] - mu).abs();
        }
        for (k, &i) in st.upper.iter().enumerate() {
            compl += ((st.w_u[i] - w[i]) * self.cur.iterate.zu[k] - mu).abs();
        }
        let mean = |sum: f64, count: usize| if count > 0 { sum / count as f64 } else { 0.0 };
        mean(one_norm(&self.work.lagrangian_gradient), st.nw)
            + mean(one_norm(&self.cur.c), st.m)
            + mean(compl, st.lower.len() + st.upper.len())
    }

    /// Fills `self.res` for the current iterate.
    pub(crate) fn compute_residuals(&mut self) {
        self.lagrangian_gradient();
        let st = &self.st;
        let n = st.n;
        let obj_scale = self.nlp.obj_scale;
        let mut unscaled_dual: f64 = 0.0;
        for i in 0..n {
            unscaled_dual = unscaled_dual.max(self.work.lagrangian_gradient[i].abs() / obj_scale);
        }
        for (k, &j) in st.slack_row.iter().enumerate() {
            unscaled_dual = unscaled_dual.max(
                self.work.lagrangian_gradient[n + k].abs() * self.nlp.con_scale[j] / obj_scale,
            );
        }
        let mut unscaled_primal: f64 = 0.0;
        for j in 0..st.m {
            unscaled_primal = unscaled_primal.max(self.cur.c[j].abs() / self.nlp.con_scale[j]);
        }
        let mu = self.barrier.mu;
        let (mut compl, mut compl_mu): (f64, f64) = (0.0, 0.0);
        for (k, &i) in st.lower.iter().enumerate() {
            let v = (self.cur.iterate.w[i] - st.w_l[i]) * self.cur.iterate.zl[k];
            compl = compl.max(v.abs());
            compl_mu = compl_mu.max((v - mu).abs());
        }
        for (k, &i) in st.upper.iter().enumerate() {
            let v = (st.w_u[i] - self.cur.iterate.w[i]) * self.cur.iterate.zu[k];
            compl = compl.max(v.abs());
            compl_mu = compl_mu.max((v - mu).abs());
        }
        let s_max = self.settings.s_max;
        let nz = st.lower.len() + st.upper.len();
        let z_one = one_norm(&self.cur.iterate.zl) + one_norm(&self.cur.iterate.zu);
        let y_one = one_norm(&self.cur.iterate.y);
        let s_d = if st.m + nz > 0 {
            s_max.max((y_one + z_one) / (st.m + nz) as f64) / s_max
        } else {
            1.0
        };
        let s_c = if nz > 0 {
            s_max.max(z_one / nz as f64) / s_max
        } else {
            1.0
        };
        let dual_inf = inf_norm(&self.work.lagrangian_gradient);
        let primal_inf = inf_norm(&self.cur.c);
        self.res = Residuals {
            dual_inf,
            primal_inf,
            compl,
            compl_mu,
            e0: (dual_inf / s_d).max(primal_inf).max(compl / s_c),
            emu: (dual_inf / s_d).max(primal_inf).max(compl_mu / s_c),
            unscaled_dual,
            unscaled_primal,
            unscaled_compl: compl / obj_scale,
            theta: one_norm(&self.cur.c),
        };
        if !self.res.e0.is_finite() {
            self.res.e0 = f64::INFINITY;
            self.res.emu = f64::INFINITY;
        }
    }

    /// convergence, acceptable level, limits, divergence (and the restoration exit).
    pub(crate) fn check_termination(&mut self) -> Option<Exit> {
        let s = &self.settings;
        let r = self.res;
        if self.role.is_restoration {
            if let Some(test) = self.role.exit_test.as_mut() {
                if test(&mut self.nlp.problem, &self.cur.iterate.w, &self.cur.g) {
                    self.nlp.invalidate();
                    return Some(Exit::RestorationSuccess);
                }
                self.nlp.invalidate();
            }
        }
        if r.e0 <= s.tol
            && r.unscaled_dual <= s.dual_inf_tol
            && r.unscaled_primal <= s.constr_viol_tol
            && r.unscaled_compl <= s.compl_inf_tol
        {
            return Some(Exit::Status(SolveStatus::Solved));
        }
        if self.current_is_acceptable() {
            self.acceptable.count += 1;
            if s.acceptable_iter > 0 && self.acceptable.count >= s.acceptable_iter {
                return Some(Exit::Status(SolveStatus::SolvedToAcceptableLevel));
            }
        } else {
            self.acceptable.count = 0;
        }
        // repeated tiny steps with μ at its lower bound: no further progress possible
        let mu_lower = (s.tol.min(s.compl_inf_tol) / (s.barrier_tol_factor + 1.0)).max(s.mu_min);
        if self.ls.tiny_count >= 2
            && self.barrier.mu <= mu_lower * (1.0 + 1e-12)
            && inf_norm(&self.dir.dy) / (1.0 + inf_norm(&self.cur.iterate.y)) < s.tiny_step_y_tol
        {
            return Some(Exit::Status(if self.current_is_acceptable() {
                SolveStatus::SolvedToAcceptableLevel
            } else {
                SolveStatus::SearchDirectionTooSmall
            }));
        }
        if self.iter + self.role.iter_offset >= s.max_iter {
            return Some(Exit::Status(SolveStatus::MaxIterations));
        }
        if self.elapsed() >= s.max_wall_time {
            return Some(Exit::Status(SolveStatus::MaxWallTime));
        }
        if inf_norm(&self.cur.iterate.w[..self.st.n]) > s.diverging_iterates_tol {
            return Some(Exit::Status(SolveStatus::DivergingIterates));
        }
        None
    }

    /// Whether the current iterate meets the acceptable tolerances, including the
    /// relative objective change since the previous iteration
    /// (`acceptable_obj_change_tol`; passed when there is no previous iteration).
    pub(crate) fn current_is_acceptable(&self) -> bool {
        let s = &self.settings;
        let r = self.res;
        let objective_settled = match (
            self.acceptable.previous_objective,
            self.acceptable.current_objective,
        ) {
            (Some(prev), Some(cur)) => {
                (cur - prev).abs() / cur.abs().max(1.0) <= s.acceptable_obj_change_tol
            }
            _ => true,
        };
        r.e0 <= s.acceptable_tol
            && r.unscaled_dual <= s.acceptable_dual_inf_tol
            && r.unscaled_primal <= s.acceptable_constr_viol_tol
            && r.unscaled_compl <= s.acceptable_compl_inf_tol
            && objective_settled
    }

    /// The result in user units. The current iterate is reported unless the solve
    /// stopped early and an earlier iterate had a smaller optimality error.
    pub(crate) fn make_result(&mut self, status: SolveStatus) -> SolveResult {
        let st = &self.st;
        let (n, m) = (st.n, st.m);
        let use_best = self.best.valid
            && !self.cur.iterate.w.is_empty()
            && !matches!(
                status,
                SolveStatus::Solved
                    | SolveStatus::SolvedToAcceptableLevel
                    | SolveStatus::LocalInfeasibility
            )
            && self.best.error < self.res.e0;
        let mut stats = SolveStats::default();
        self.nlp.fill_stats(&mut stats);
        stats.linear_algebra_time = self.kkt.time + self.role.linear_time;
        stats.n_factorizations = self.kkt.n_factorizations + self.role.factorizations;
        stats.n_kkt_solves = self.kkt.n_solves + self.role.solves;
        stats.n_refinement_steps = self.kkt.n_refinement_steps + self.role.refinement_steps;
        stats.restoration_iterations = self.role.iterations;
        stats.crawl_resets = self.crawl_resets;
        let iterations = self.iter;
        if self.cur.iterate.w.is_empty() {
            // initialization failed: report the start point
            let x = self.x0.clone();
            return SolveResult {
                status,
                x,
                lambda: vec![0.0; m],
                z_l: vec![0.0; n],
                z_u: vec![0.0; n],
                g: vec![f64::NAN; m],
                objective: f64::NAN,
                constraint_violation: f64::NAN,
                dual_infeasibility: f64::NAN,
                complementarity: f64::NAN,
                iterations,
                stats,
                history: self
                    .settings
                    .keep_history
                    .then(|| std::mem::take(&mut self.out.history)),
            };
        }
        let mut res = self.res;
        let it = if use_best {
            // re-evaluate the measures at the best iterate
            let best = self.best.iterate.clone();
            let x = best.w[..n].to_vec();
            let ok = self.nlp.f(&x).and_then(|f| {
                self.cur.f = f;
                self.nlp.g(&x, &mut self.cur.g)?;
                self.nlp.grad(&x, &mut self.cur.grad)?;
                self.nlp.jac(&x, &self.st.jac_rows, &mut self.cur.jac)
            });
            if ok.is_ok() {
                self.cur.iterate = best;
                let (w, g) = (self.cur.iterate.w.clone(), self.cur.g.clone());
                let mut c = vec![0.0; m];
                self.st.constraint_residual(&w, &g, &mut c);
                self.cur.c = c;
                self.compute_residuals();
                res = self.res;
            }
            &self.cur.iterate
        } else {
            &self.cur.iterate
        };
        let st = &self.st;
        let sf = self.nlp.obj_scale;
        let x = it.w[..n].to_vec();
        let lambda: Vec<f64> = (0..m)
            .map(|j| it.y[j] * self.nlp.con_scale[j] / sf)
            .collect();
        let mut z_l = vec![0.0; n];
        let mut z_u = vec![0.0; n];
        for (k, &i) in st.lower.iter().enumerate() {
            if i < n {
                z_l[i] = it.zl[k] / sf;
            }
        }
        for (k, &i) in st.upper.iter().enumerate() {
            if i < n {
                z_u[i] = it.zu[k] / sf;
            }
        }
        // fixed variables: the bound multiplier balances ∇f + Jᵀλ
        if st.fixed.iter().any(|f| *f) {
            let mut gl = self.cur.grad.clone();
            for k in 0..st.jac_rows.len() {
                gl[st.jac_cols[k]] += self.cur.jac[k] * it.y[st.jac_rows[k]];
            }
            for i in 0..n {
                if st.fixed[i] {
                    let v = gl[i] / sf;
                    if v >= 0.0 {
                        z_l[i] = v;
                    } else {
                        z_u[i] = -v;
                    }
                }
            }
        }
        let g: Vec<f64> = (0..m)
            .map(|j| self.cur.g[j] / self.nlp.con_scale[j])
            .collect();
        let mut viol: f64 = 0.0;
        for j in 0..m {
            viol = viol.max(st.g_l[j] - g[j]).max(g[j] - st.g_u[j]);
        }
        for i in 0..n {
            viol = viol.max(st.user_x_l[i] - x[i]).max(x[i] - st.user_x_u[i]);
        }
        let mut lambda = lambda;
        self.presolved.map_back(&mut lambda, &mut z_l, &mut z_u);
        stats.presolved_rows = self.presolved.rows.len();
        SolveResult {
            status,
            x,
            lambda,
            z_l,
            z_u,
            g,
            objective: self.cur.f / sf,
            constraint_violation: viol.max(0.0),
            dual_infeasibility: res.unscaled_dual,
            complementarity: res.unscaled_compl,
            iterations,
            stats,
            history: self
                .settings
                .keep_history
                .then(|| std::mem::take(&mut self.out.history)),
        }
    }
}

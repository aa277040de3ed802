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
//! original filter. If it converges without that and the point violates the
//! constraints by more than `constr_viol_tol`, the point is a stationary point of
//! the infeasibility: local infeasibility. Any other failure of the restoration
//! solver is reported as `RestorationFailed`.
//!
//! [`Restoration`] is one phase in three steps: `build` (at the outer iterate),
//! `run` (the inner solve) and `adopt` (the outer iterate from its solution).

use super::eval::ScaledEval;
use super::iterate::{barrier_value, inf_norm};
use super::linesearch::Filter;
use super::structure::{RowKind, Structure};
use super::{Exit, Solver};
use crate::log::StepTag;
use crate::problem::{EvalError, NlpDims, NlpProblem, SparsityPattern};
use crate::settings::Settings;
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
    /// A-9: the feasibility restoration phase from the current iterate, in three
    /// steps: [`Restoration::build`], [`Restoration::run`] and
    /// [`RestorationOutcome::adopt`]. `None`: a new iterate is current and the
    /// iteration continues; `Some(exit)`: the solve ends.
    pub(crate) fn restoration_phase(&mut self) -> Option<Exit> {
        let restoration = match Restoration::build(self) {
            Ok(r) => r,
            Err(exit) => return Some(exit),
        };
        let outcome = restoration.run(self);
        outcome.adopt(self)
    }

    /// Makes the restoration solution `(x, s)` and its bound multipliers the current
    /// iterate: evaluates the outer problem there and re-estimates λ by least squares
    /// (zero above `constr_mult_reset_threshold`). `false` on an evaluation error.
    fn adopt_restoration_point(&mut self, outcome: &RestorationOutcome) -> bool {
        let (n, mr) = (self.st.n, outcome.mr);
        let nr = n + 2 * mr;
        self.cur.iterate.w[..n].copy_from_slice(&outcome.w[..n]);
        for k in 0..self.st.ns {
            self.cur.iterate.w[n + k] = outcome.w[nr + k];
        }
        let thr = self.settings.bound_mult_reset_threshold;
        for (k, &i) in self.st.lower.iter().enumerate() {
            let v = outcome.zl[inner_index(i, n, mr)];
            self.cur.iterate.zl[k] = if v > thr || !(v > 0.0) { 1.0 } else { v };
        }
        for (k, &i) in self.st.upper.iter().enumerate() {
            let v = outcome.zu[inner_index(i, n, mr)];
            self.cur.iterate.zu[k] = if v > thr || !(v > 0.0) { 1.0 } else { v };
        }
        let (nlp, cur, st) = (&mut self.nlp, &mut self.cur, &self.st);
        let x = &cur.iterate.w[..n];
        let ok = nlp.f(x).and_then(|f| {
            cur.f = f;
            nlp.g(x, &mut cur.g)?;
            nlp.grad(x, &mut cur.grad)?;
            nlp.jac(x, &st.jac_rows, &mut cur.jac)
        });
        if ok.is_err() {
            return false;
        }
        self.st
            .constraint_residual(&self.cur.iterate.w, &self.cur.g, &mut self.cur.c);
        self.least_squares_multipliers(self.settings.restoration_multiplier_threshold());
        let record = &mut self.out.last_record;
        record.step_tag = StepTag::Restoration;
        record.alpha_pr = 1.0;
        record.alpha_du = 1.0;
        record.ls_trials = 0;
        record.regularization = None;
        true
    }
}

/// One restoration phase, built at the current outer iterate: the layout of the
/// restoration NLP, its start point, its settings and the outer filter it must
/// satisfy to return.
struct Restoration {
    /// Outer rows that take part (the non-free ones), in order.
    rows: Vec<usize>,
    /// Outer Jacobian entries kept (those of the non-free rows).
    jac_keep: Vec<usize>,
    /// Inner row of each outer row.
    row_pos: Vec<usize>,
    /// x_R, the outer x at the start.
    x_ref: Vec<f64>,
    /// D_R² of the proximity term.
    d2: Vec<f64>,
    /// Start point `(x_R, p₀, n₀)`.
    x_init: Vec<f64>,
    /// ρ.
    rho: f64,
    /// ζ.
    zeta: f64,
    /// μ of the restoration problem at its start.
    mu_r: f64,
    /// θ at the start (θ_R).
    theta_r: f64,
    /// The outer barrier parameter (the exit test evaluates the outer φ_μ).
    outer_mu: f64,
    /// The outer filter, with the start point in it.
    outer_filter: Filter,
    /// Settings of the restoration solver.
    settings: Settings,
}

/// What the restoration solver left for the outer problem.
struct RestorationOutcome {
    /// How the inner solve ended.
    exit: Exit,
    /// Number of rows of the restoration NLP (of p and of n).
    mr: usize,
    /// The inner `w = (x, p, n, s)`.
    w: Vec<f64>,
    /// The inner lower-bound multipliers, dense over the inner `w`.
    zl: Vec<f64>,
    /// The inner upper-bound multipliers, dense over the inner `w`.
    zu: Vec<f64>,
}

impl Restoration {
    /// Checks that a restoration phase can help, adds the current point to the
    /// outer filter (A-9) and builds the restoration NLP's data and settings.
    /// `Err`: the solve ends with this exit instead.
    fn build<P: NlpProblem>(outer: &mut Solver<'_, P>) -> Result<Restoration, Exit> {
        if outer.role.is_restoration {
            // a restoration solver that needs restoration itself
            return Err(Exit::Status(SolveStatus::RestorationFailed));
        }
        // As Ipopt: restoration called at a point that meets the acceptable
        // tolerances stops there ("restoration phase called at acceptable point").
        if outer.current_is_acceptable() {
            return Err(Exit::Status(SolveStatus::SolvedToAcceptableLevel));
        }
        let st = &outer.st;
        let settings = &outer.settings;
        let (n, m) = (st.n, st.m);
        let theta_r = outer.res.theta;
        if theta_r <= 1e-3 * settings.tol.min(settings.constr_viol_tol)
            || st.n_constraining_rows() == 0
        {
            // nothing to restore: the line search failed at a (nearly) feasible point
            // that is not acceptable (that case returned above)
            return Err(Exit::Status(SolveStatus::RestorationFailed));
        }
        let mu = outer.barrier.mu;
        let kd = settings.kappa_d;
        let phi_r = barrier_value(st, &outer.cur.iterate.w, outer.cur.f, mu, kd);
        outer.ls.filter.add(theta_r, phi_r);

        let rho = settings.resto_penalty_parameter;
        let mu_r = mu.max(inf_norm(&outer.cur.c)).min(1e2);
        let zeta = mu.sqrt() * settings.resto_proximity_weight;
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
        let x_ref: Vec<f64> = outer.cur.iterate.w[..n].to_vec();
        let d2: Vec<f64> = x_ref
            .iter()
            .map(|x| (1.0f64).min(1.0 / x.abs()).powi(2))
            .collect();
        // p₀, n₀: the minimizers of the restoration objective for fixed x (eq. 33)
        let mut x_init = vec![0.0; n + 2 * mr];
        x_init[..n].copy_from_slice(&x_ref);
        for (r, &j) in rows.iter().enumerate() {
            let c = outer.cur.c[j];
            let a = (mu_r - rho * c) / (2.0 * rho);
            let nn = a + (a * a + mu_r * c / (2.0 * rho)).sqrt();
            let nn = nn.max(1e-300);
            let pp = (c + nn).max(1e-300);
            x_init[n + r] = pp;
            x_init[n + mr + r] = nn;
        }
        let mut inner = settings.clone();
        inner.mu_init = mu_r;
        // the restoration problem is solved with the robust monotone strategy
        inner.mu_strategy = crate::settings::MuStrategy::Monotone;
        inner.nlp_scaling_method = crate::settings::NlpScalingMethod::None;
        inner.obj_scaling_factor = 1.0;
        inner.bound_relax_factor = 0.0;
        inner.warm_start_init_point = true;
        inner.warm_start_bound_push = 1e-12;
        inner.warm_start_bound_frac = 1e-12;
        inner.warm_start_slack_bound_push = 1e-12;
        inner.warm_start_slack_bound_frac = 1e-12;
        inner.warm_start_mult_bound_push = 1e-12;
        inner.start_with_resto = false;
        inner.keep_history = false;
        inner.presolve_single_variable_rows = false;
        inner.max_iter = inner
            .max_iter
            .min(outer.iter + outer.role.iter_offset + inner.max_resto_iter);
        Ok(Restoration {
            rows,
            jac_keep,
            row_pos,
            x_ref,
            d2,
            x_init,
            rho,
            zeta,
            mu_r,
            theta_r,
            outer_mu: mu,
            outer_filter: outer.ls.filter.clone(),
            settings: inner,
        })
    }

    /// Solves the restoration NLP with a solver of its own (same backend, the outer
    /// log and observer), until the outer exit test holds: θ ≤ κ_resto θ_R and the
    /// point acceptable to the outer filter. Adds the inner iterations and linear
    /// algebra to the outer solver's counts.
    fn run<P: NlpProblem>(self, outer: &mut Solver<'_, P>) -> RestorationOutcome {
        let Restoration {
            rows,
            jac_keep,
            row_pos,
            x_ref,
            d2,
            x_init,
            rho,
            zeta,
            mu_r,
            theta_r,
            outer_mu,
            outer_filter,
            settings,
        } = self;
        let (n, m, ns) = (outer.st.n, outer.st.m, outer.st.ns);
        let mr = rows.len();
        let kd = outer.settings.kappa_d;
        let kappa_resto = outer.settings.required_infeasibility_reduction;
        let iter_offset = outer.iter + outer.role.iter_offset;
        let st_ref: &Structure = &outer.st;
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
            outer_filter.acceptable(theta, phi)
        };
        let problem = RestoProblem {
            outer: &mut outer.nlp,
            st: &outer.st,
            rows,
            jac_keep,
            row_pos,
            x_ref,
            d2,
            rho,
            zeta,
            x_init,
            g_buf: vec![0.0; m],
            jac_buf: vec![0.0; outer.st.jac_rows.len()],
            lam_buf: vec![0.0; m],
        };
        let mut observer = outer.out.observer.take();
        let logger = std::mem::take(&mut outer.out.logger);
        let mut inner = match Solver::with_backend(
            problem,
            settings,
            outer.backend,
            outer.role.analyzed_backend.take(),
        ) {
            Ok(s) => s,
            Err(_) => {
                outer.out.logger = logger;
                outer.out.observer = observer;
                return RestorationOutcome {
                    exit: Exit::Status(SolveStatus::RestorationFailed),
                    mr,
                    w: Vec::new(),
                    zl: Vec::new(),
                    zu: Vec::new(),
                };
            }
        };
        inner.out.logger = logger;
        if let Some(o) = observer.as_deref_mut() {
            inner.out.observer = Some(Box::new(Forward(o)));
        }
        inner.role.exit_test = Some(Box::new(exit_test));
        inner.role.is_restoration = true;
        inner.role.iter_offset = iter_offset;
        inner.start_time = outer.start_time;
        let exit = match inner.initialize() {
            Ok(()) => {
                // bound multipliers: the outer ones, capped at ρ; p and n: μ/p, μ/n
                let inner_st = &inner.st;
                let outer_zl =
                    dense_multipliers(&outer.st.lower, &outer.cur.iterate.zl, outer.st.nw);
                let outer_zu =
                    dense_multipliers(&outer.st.upper, &outer.cur.iterate.zu, outer.st.nw);
                for (k, &i) in inner_st.lower.iter().enumerate() {
                    inner.cur.iterate.zl[k] = match outer_index(i, n, mr) {
                        Some(o) => outer_zl[o].min(rho).max(1e-12),
                        None => mu_r / inner.cur.iterate.w[i].max(1e-300),
                    };
                }
                for (k, &i) in inner_st.upper.iter().enumerate() {
                    if let Some(o) = outer_index(i, n, mr) {
                        inner.cur.iterate.zu[k] = outer_zu[o].min(rho).max(1e-12);
                    }
                }
                inner.cur.iterate.y.iter_mut().for_each(|v| *v = 0.0);
                inner.main_loop()
            }
            Err(s) => Exit::Status(s),
        };
        // collect what the outer problem needs, then drop the inner solver
        let w = std::mem::take(&mut inner.cur.iterate.w);
        let zl = dense_multipliers(&inner.st.lower, &inner.cur.iterate.zl, inner.st.nw);
        let zu = dense_multipliers(&inner.st.upper, &inner.cur.iterate.zu, inner.st.nw);
        let inner_iters = inner.iter;
        outer.role.linear_time += inner.kkt.time + inner.role.linear_time;
        outer.role.factorizations += inner.kkt.n_factorizations + inner.role.factorizations;
        outer.role.solves += inner.kkt.n_solves + inner.role.solves;
        outer.role.refinement_steps += inner.kkt.n_refinement_steps + inner.role.refinement_steps;
        let logger = std::mem::take(&mut inner.out.logger);
        // the next phase reuses the symbolic analysis if its pattern is the same
        let analyzed = inner
            .kkt
            .take_backend(crate::settings::LinearSolver::Dense.build());
        drop(inner);
        outer.role.analyzed_backend = Some(analyzed);
        outer.out.logger = logger;
        outer.out.observer = observer;
        outer.nlp.invalidate();
        outer.role.iterations += inner_iters;
        outer.iter += inner_iters.saturating_sub(1);
        let exit = if w.len() == n + 2 * mr + ns {
            exit
        } else {
            Exit::Status(SolveStatus::RestorationFailed)
        };
        RestorationOutcome {
            exit,
            mr,
            w,
            zl,
            zu,
        }
    }
}

impl RestorationOutcome {
    /// Maps the inner solve's end to the outer solve: the restoration point becomes
    /// the current iterate (`None`, the outer iteration continues), or the outer
    /// solve ends with a status.
    fn adopt<P: NlpProblem>(self, outer: &mut Solver<'_, P>) -> Option<Exit> {
        match self.exit {
            Exit::RestorationSuccess => {
                if outer.adopt_restoration_point(&self) {
                    None
                } else {
                    Some(Exit::Status(SolveStatus::RestorationFailed))
                }
            }
            Exit::Status(SolveStatus::Solved)
            | Exit::Status(SolveStatus::SolvedToAcceptableLevel) => {
                // the restoration NLP converged without meeting the exit test: a
                // stationary point of the infeasibility
                if !outer.adopt_restoration_point(&self) {
                    return Some(Exit::Status(SolveStatus::RestorationFailed));
                }
                let m = outer.st.m;
                let viol = (0..m).fold(0.0f64, |v, j| {
                    v.max(outer.cur.c[j].abs() / outer.nlp.con_scale[j])
                });
                if viol <= outer.settings.constr_viol_tol {
                    // feasible but not acceptable to the filter: continue from here
                    outer.ls.filter.clear();
                    None
                } else {
                    // infeasible: the outer problem is locally infeasible
                    outer.compute_residuals();
                    Some(Exit::Status(SolveStatus::LocalInfeasibility))
                }
            }
            Exit::Status(
                s @ (SolveStatus::MaxIterations
                | SolveStatus::MaxWallTime
                | SolveStatus::UserRequestedStop),
            ) => Some(Exit::Status(s)),
            Exit::Status(_) => {
                // the restoration solver itself failed (its own restoration, a step
                // computation or an evaluation, or it stopped at an infeasible point of
                // the always-feasible restoration NLP): no stationary point of the
                // infeasibility was found, so this is not reported as local
                // infeasibility of the outer problem
                Some(Exit::Status(SolveStatus::RestorationFailed))
            }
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

//! Step 4: the filter line search (Wächter & Biegler §2.3–2.4 and §3.2–3.3):
//! backtracking from the fraction-to-the-boundary step, the switching condition,
//! Armijo on the barrier objective for f-type steps, sufficient decrease of θ or φ
//! otherwise, acceptance by the filter, second-order corrections, tiny steps and
//! back-off on evaluation errors.

use super::iterate::Iterate;
use super::iterate::{
    add_barrier_gradient, barrier_value, bound_multiplier_step, dual_fraction_to_boundary,
    inf_norm, one_norm, primal_fraction_to_boundary, safeguard_bound_multipliers,
};
use super::Solver;
use crate::log::StepTag;
use crate::problem::NlpProblem;

/// The filter: pairs (θ, φ) that trial points must not be dominated by.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Filter {
    entries: Vec<(f64, f64)>,
}

impl Filter {
    pub(crate) fn clear(&mut self) {
        self.entries.clear();
    }
    /// Adds an entry and drops the ones it dominates.
    pub(crate) fn add(&mut self, theta: f64, phi: f64) {
        self.entries.retain(|&(t, p)| !(t >= theta && p >= phi));
        self.entries.push((theta, phi));
    }
    /// Whether (θ, φ) is acceptable: for each entry, θ < θ_i or φ < φ_i.
    pub(crate) fn acceptable(&self, theta: f64, phi: f64) -> bool {
        self.entries.iter().all(|&(t, p)| theta < t || phi < p)
    }
}

/// What the line search did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LineSearchOutcome {
    /// A trial point was accepted and is now the current iterate.
    Accepted,
    /// No acceptable step: enter the restoration phase.
    NeedRestoration,
}

/// The watchdog (Chamberlain et al.; Ipopt's `watchdog_shortened_iter_trigger`): after
/// a run of shortened steps, full steps are taken without the filter for up to
/// `watchdog_trial_iter_max` iterations; if none of them is acceptable to the point
/// stored here, the solver returns to it and backtracks along its direction.
#[derive(Clone, Debug)]
pub(crate) struct Watchdog {
    cur: Iterate,
    f: f64,
    g: Vec<f64>,
    c: Vec<f64>,
    grad: Vec<f64>,
    jac: Vec<f64>,
    dw: Vec<f64>,
    dy: Vec<f64>,
    dzl: Vec<f64>,
    dzu: Vec<f64>,
    reference: Reference,
    alpha_max: f64,
    alpha_z: f64,
    mu: f64,
    /// Full steps taken (and not acceptable) since the start.
    trials: usize,
}

/// Data of the current point that every trial is compared with.
#[derive(Clone, Copy, Debug)]
struct Reference {
    theta: f64,
    phi: f64,
    /// ∇φᵀ dw.
    gd: f64,
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// Evaluates f and g at `self.trial.w`; `false` on an evaluation error.
    fn evaluate_trial(&mut self) -> bool {
        let n = self.st.n;
        let x = &self.trial.w[..n];
        match self.nlp.f(x) {
            Ok(f) => self.f_t = f,
            Err(_) => return false,
        }
        if self.nlp.g(x, &mut self.g_t).is_err() {
            return false;
        }
        self.st
            .constraint_residual(&self.trial.w, &self.g_t, &mut self.c_t);
        true
    }

    /// The acceptance test: `Some(is_f_type)` if the trial (θ, φ) is accepted, where
    /// `is_f_type` says whether the step satisfies both the switching condition and
    /// the Armijo condition (then the filter is not augmented, Algorithm A step A-7).
    ///
    /// Which test accepts the point depends on θ_min as well: Armijo when the
    /// switching condition holds and θ ≤ θ_min, sufficient decrease of θ or φ
    /// otherwise. The filter update does not: a point accepted by sufficient decrease
    /// whose step also satisfies switching and Armijo leaves the filter unchanged.
    fn trial_acceptable(&self, alpha: f64, theta: f64, phi: f64, r: &Reference) -> Option<bool> {
        let s = &self.settings;
        if !theta.is_finite() || !phi.is_finite() || theta > self.theta_max {
            return None;
        }
        if phi > r.phi {
            let inc = (phi - r.phi).log10();
            if inc > s.obj_max_inc + r.phi.abs().log10().max(1.0) {
                return None;
            }
        }
        let switching =
            r.gd < 0.0 && alpha * (-r.gd).powf(s.s_phi) > s.delta * r.theta.powf(s.s_theta);
        // Armijo on φ, with Ipopt's round-off allowance (Compare_le: 10 ε |reference|)
        let armijo = phi - (r.phi + s.eta_phi * alpha * r.gd) <= 10.0 * f64::EPSILON * r.phi.abs();
        let ok = if switching && r.theta <= self.theta_min {
            armijo
        } else {
            let eps_phi = 10.0 * f64::EPSILON * r.phi.abs();
            let eps_theta = 10.0 * f64::EPSILON * r.theta;
            theta <= (1.0 - s.gamma_theta) * r.theta + eps_theta
                || phi <= r.phi - s.gamma_phi * r.theta + eps_phi
        };
        if !ok || !self.filter.acceptable(theta, phi) {
            return None;
        }
        Some(switching && armijo)
    }

    /// α_min of the paper (eq. 23) with the safety factor γ_α.
    fn minimal_step(&self, r: &Reference) -> f64 {
        let s = &self.settings;
        let a = if r.gd < 0.0 {
            let base = s.gamma_theta.min(s.gamma_phi * r.theta / (-r.gd));
            if r.theta <= self.theta_min {
                base.min(s.delta * r.theta.powf(s.s_theta) / (-r.gd).powf(s.s_phi))
            } else {
                base
            }
        } else {
            s.gamma_theta
        };
        s.alpha_min_frac * a
    }

    /// Step 4: backtracking line search along `(dw, dy, dz)`.
    pub(crate) fn line_search(&mut self) -> LineSearchOutcome {
        let st = &self.st;
        let n = st.n;
        let kd = self.settings.kappa_d;
        // ∇φᵀ dw
        self.work_w[..n].copy_from_slice(&self.grad);
        self.work_w[n..].iter_mut().for_each(|v| *v = 0.0);
        add_barrier_gradient(st, &self.cur.w, self.mu, kd, &mut self.work_w);
        let gd: f64 = self.work_w.iter().zip(&self.dw).map(|(a, b)| a * b).sum();
        let r = Reference {
            theta: self.res.theta,
            phi: barrier_value(st, &self.cur.w, self.f, self.mu, kd),
            gd,
        };
        let alpha_max = primal_fraction_to_boundary(st, &self.cur.w, &self.dw, self.tau);
        let alpha_z =
            dual_fraction_to_boundary(&self.cur.zl, &self.dzl, &self.cur.zu, &self.dzu, self.tau);

        // tiny step: accept without line search
        let rel = self
            .dw
            .iter()
            .zip(&self.cur.w)
            .fold(0.0f64, |m, (d, w)| m.max(d.abs() / (1.0 + w.abs())));
        let tiny = rel < self.settings.tiny_step_tol;
        self.tiny_count = if tiny { self.tiny_count + 1 } else { 0 };
        if tiny || self.settings.accept_every_trial_step {
            self.set_trial(alpha_max, false);
            if self.evaluate_trial() {
                self.tiny_step = tiny;
                let tag = if tiny {
                    StepTag::Tiny
                } else {
                    StepTag::NoLineSearch
                };
                self.accept_trial(alpha_max, alpha_z, false, false, tag, 1, &r);
                return LineSearchOutcome::Accepted;
            }
            if self.settings.accept_every_trial_step {
                return LineSearchOutcome::NeedRestoration;
            }
        }

        if self.is_restoration {
            self.watchdog = None;
        } else if self.watchdog.as_ref().is_some_and(|wd| wd.mu != self.mu) {
            // the barrier problem changed: the stored reference no longer applies
            self.watchdog = None;
            self.shortened_count = 0;
        }
        if self.watchdog.is_none()
            && !self.is_restoration
            && self.settings.watchdog_shortened_iter_trigger > 0
            && self.shortened_count >= self.settings.watchdog_shortened_iter_trigger
        {
            self.watchdog = Some(Box::new(Watchdog {
                cur: self.cur.clone(),
                f: self.f,
                g: self.g.clone(),
                c: self.c.clone(),
                grad: self.grad.clone(),
                jac: self.jac.clone(),
                dw: self.dw.clone(),
                dy: self.dy.clone(),
                dzl: self.dzl.clone(),
                dzu: self.dzu.clone(),
                reference: r,
                alpha_max,
                alpha_z,
                mu: self.mu,
                trials: 0,
            }));
        }
        if self.watchdog.is_some() {
            return self.watchdog_step(&r, alpha_max, alpha_z);
        }
        self.backtrack(&r, alpha_max, alpha_z, false)
    }

    /// The backtracking loop from `α_max` (or from its first reduction if
    /// `skip_first`, after the watchdog tried the full step already; no second-order
    /// correction then).
    fn backtrack(
        &mut self,
        r: &Reference,
        alpha_max: f64,
        alpha_z: f64,
        skip_first: bool,
    ) -> LineSearchOutcome {
        let kd = self.settings.kappa_d;
        let alpha_min = self.minimal_step(r);
        let mut alpha = if skip_first {
            alpha_max * self.settings.alpha_red_factor
        } else {
            alpha_max
        };
        let mut trials: u32 = u32::from(skip_first);
        loop {
            if alpha < alpha_min || alpha < 1e-300 {
                return LineSearchOutcome::NeedRestoration;
            }
            trials += 1;
            self.set_trial(alpha, false);
            if !self.evaluate_trial() {
                // evaluation error: back off
                alpha *= self.settings.alpha_red_factor;
                continue;
            }
            let theta_t = one_norm(&self.c_t);
            let phi_t = barrier_value(&self.st, &self.trial.w, self.f_t, self.mu, kd);
            if let Some(f_type) = self.trial_acceptable(alpha, theta_t, phi_t, r) {
                let tag = if f_type {
                    StepTag::FType
                } else {
                    StepTag::HType
                };
                self.shortened_count = if alpha < alpha_max {
                    self.shortened_count + 1
                } else {
                    0
                };
                self.accept_trial(alpha, alpha_z, f_type, false, tag, trials, r);
                return LineSearchOutcome::Accepted;
            }
            if trials == 1
                && theta_t >= r.theta
                && self.settings.max_soc > 0
                && self.second_order_correction(alpha, theta_t, r, trials)
            {
                self.shortened_count = 0;
                return LineSearchOutcome::Accepted;
            }
            alpha *= self.settings.alpha_red_factor;
        }
    }

    /// One iteration of the watchdog: the full step from the current point, judged
    /// against the stored point. Acceptable: the watchdog ends there. Otherwise the
    /// step is taken provisionally (no filter update), or, after
    /// `watchdog_trial_iter_max` such steps, the solver returns to the stored point
    /// and backtracks along the stored direction.
    fn watchdog_step(&mut self, r: &Reference, alpha_max: f64, alpha_z: f64) -> LineSearchOutcome {
        let kd = self.settings.kappa_d;
        let Some(wd_ref) = self.watchdog.as_ref().map(|wd| wd.reference) else {
            return self.backtrack(r, alpha_max, alpha_z, false);
        };
        self.set_trial(alpha_max, false);
        let evaluated = self.evaluate_trial();
        if evaluated {
            let theta_t = one_norm(&self.c_t);
            let phi_t = barrier_value(&self.st, &self.trial.w, self.f_t, self.mu, kd);
            if let Some(f_type) = self.trial_acceptable(alpha_max, theta_t, phi_t, &wd_ref) {
                self.watchdog = None;
                self.shortened_count = 0;
                let tag = if f_type {
                    StepTag::FType
                } else {
                    StepTag::HType
                };
                self.accept_trial(alpha_max, alpha_z, f_type, false, tag, 1, &wd_ref);
                return LineSearchOutcome::Accepted;
            }
        }
        let trials = match self.watchdog.as_mut() {
            Some(wd) => {
                wd.trials += 1;
                wd.trials
            }
            None => 0,
        };
        if !evaluated || trials > self.settings.watchdog_trial_iter_max {
            if let Some(wd) = self.watchdog.take() {
                let wd = *wd;
                self.cur = wd.cur;
                self.f = wd.f;
                self.g = wd.g;
                self.c = wd.c;
                self.grad = wd.grad;
                self.jac = wd.jac;
                self.dw = wd.dw;
                self.dy = wd.dy;
                self.dzl = wd.dzl;
                self.dzu = wd.dzu;
                self.nlp.invalidate();
                self.shortened_count = 0;
                return self.backtrack(&wd.reference, wd.alpha_max, wd.alpha_z, true);
            }
            return self.backtrack(r, alpha_max, alpha_z, false);
        }
        // provisional full step: the filter is left as it is (f_type = true)
        self.accept_trial(alpha_max, alpha_z, true, false, StepTag::Watchdog, 1, r);
        LineSearchOutcome::Accepted
    }

    /// `trial.w = w + α dw` (or along the SOC direction).
    fn set_trial(&mut self, alpha: f64, soc: bool) {
        let d = if soc { &self.dw_soc } else { &self.dw };
        for ((t, w), dv) in self.trial.w.iter_mut().zip(&self.cur.w).zip(d) {
            *t = w + alpha * dv;
        }
    }

    /// Second-order corrections (§2.4): up to `max_soc` solves with the same
    /// factorization and the accumulated constraint residual.
    fn second_order_correction(
        &mut self,
        alpha: f64,
        theta_trial: f64,
        r: &Reference,
        trials: u32,
    ) -> bool {
        let kd = self.settings.kappa_d;
        let m = self.st.m;
        for j in 0..m {
            self.c_soc[j] = alpha * self.c[j] + self.c_t[j];
        }
        let mut theta_old = theta_trial;
        for _ in 0..self.settings.max_soc {
            for j in 0..m {
                self.work_y[j] = -self.c_soc[j];
            }
            if self
                .kkt
                .solve(
                    &self.st,
                    &self.rhs_w,
                    &self.work_y,
                    &mut self.dw_soc,
                    &mut self.dy_soc,
                )
                .is_err()
            {
                return false;
            }
            let alpha_soc =
                primal_fraction_to_boundary(&self.st, &self.cur.w, &self.dw_soc, self.tau);
            self.set_trial(alpha_soc, true);
            if !self.evaluate_trial() {
                return false;
            }
            let theta_s = one_norm(&self.c_t);
            let phi_s = barrier_value(&self.st, &self.trial.w, self.f_t, self.mu, kd);
            if let Some(f_type) = self.trial_acceptable(alpha, theta_s, phi_s, r) {
                // the SOC direction replaces the step (and its multiplier steps)
                std::mem::swap(&mut self.dw, &mut self.dw_soc);
                std::mem::swap(&mut self.dy, &mut self.dy_soc);
                bound_multiplier_step(
                    &self.st,
                    &self.cur,
                    &self.dw,
                    self.mu,
                    &mut self.dzl,
                    &mut self.dzu,
                );
                let alpha_z = dual_fraction_to_boundary(
                    &self.cur.zl,
                    &self.dzl,
                    &self.cur.zu,
                    &self.dzu,
                    self.tau,
                );
                let tag = if f_type {
                    StepTag::FTypeSoc
                } else {
                    StepTag::HTypeSoc
                };
                self.accept_trial(alpha_soc, alpha_z, f_type, true, tag, trials, r);
                return true;
            }
            if theta_s > self.settings.kappa_soc * theta_old {
                return false;
            }
            theta_old = theta_s;
            for j in 0..m {
                self.c_soc[j] = alpha_soc * self.c_soc[j] + self.c_t[j];
            }
        }
        false
    }

    /// Makes the trial point the current iterate; updates the filter and the
    /// multipliers (independent dual step, κΣ safeguard) and the table row.
    #[allow(clippy::too_many_arguments)]
    fn accept_trial(
        &mut self,
        alpha: f64,
        alpha_z: f64,
        f_type: bool,
        _soc: bool,
        tag: StepTag,
        trials: u32,
        r: &Reference,
    ) {
        if !f_type {
            let s = &self.settings;
            self.filter.add(
                (1.0 - s.gamma_theta) * r.theta,
                r.phi - s.gamma_phi * r.theta,
            );
        }
        std::mem::swap(&mut self.cur.w, &mut self.trial.w);
        for (y, d) in self.cur.y.iter_mut().zip(&self.dy) {
            *y += alpha * d;
        }
        for (z, d) in self.cur.zl.iter_mut().zip(&self.dzl) {
            *z += alpha_z * d;
        }
        for (z, d) in self.cur.zu.iter_mut().zip(&self.dzu) {
            *z += alpha_z * d;
        }
        safeguard_bound_multipliers(&self.st, &mut self.cur, self.mu, self.settings.kappa_sigma);
        self.f = self.f_t;
        std::mem::swap(&mut self.g, &mut self.g_t);
        std::mem::swap(&mut self.c, &mut self.c_t);
        // d_norm: the full step; the primal α scales it in Ipopt's table
        self.last_record.d_norm = inf_norm(&self.dw);
        self.last_record.alpha_pr = alpha;
        self.last_record.alpha_du = alpha_z;
        self.last_record.step_tag = tag;
        self.last_record.ls_trials = trials;
        self.last_record.regularization = (self.kkt.delta_w > 0.0).then_some(self.kkt.delta_w);
    }
}

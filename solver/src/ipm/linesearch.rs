//! the filter line search (Wächter & Biegler §2.3–2.4 and §3.2–3.3):
//! backtracking from the fraction-to-the-boundary step, the switching condition,
//! Armijo on the barrier objective for f-type steps, sufficient decrease of θ or φ
//! otherwise, acceptance by the filter, second-order corrections, tiny steps and
//! back-off on evaluation errors.

use super::iterate::{
    add_barrier_gradient, barrier_value, bound_multiplier_step, dual_fraction_to_boundary,
    inf_norm, one_norm, primal_fraction_to_boundary, safeguard_bound_multipliers,
};
use super::state::StepReference;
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

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// Evaluates f and g at `self.trial.iterate.w`; `false` on an evaluation error.
    fn evaluate_trial(&mut self) -> bool {
        let n = self.st.n;
        let x = &self.trial.iterate.w[..n];
        match self.nlp.f(x) {
            Ok(f) => self.trial.f = f,
            Err(_) => return false,
        }
        if self.nlp.g(x, &mut self.trial.g).is_err() {
            return false;
        }
        self.st
            .constraint_residual(&self.trial.iterate.w, &self.trial.g, &mut self.trial.c);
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
    ///
    /// Records whether a rejection is the filter's (for the filter-reset heuristic).
    fn trial_acceptable(
        &mut self,
        alpha: f64,
        theta: f64,
        phi: f64,
        r: &StepReference,
    ) -> Option<bool> {
        let s = &self.settings;
        if !theta.is_finite() || !phi.is_finite() || theta > self.ls.theta_max {
            self.ls.last_rejection_by_filter = false;
            return None;
        }
        if phi > r.phi {
            let inc = (phi - r.phi).log10();
            if inc > s.obj_max_inc + r.phi.abs().log10().max(1.0) {
                self.ls.last_rejection_by_filter = false;
                return None;
            }
        }
        let switching =
            r.gd < 0.0 && alpha * (-r.gd).powf(s.s_phi) > s.delta * r.theta.powf(s.s_theta);
        // Armijo on φ, with Ipopt's round-off allowance (Compare_le: 10 ε |reference|)
        let armijo = phi - (r.phi + s.eta_phi * alpha * r.gd) <= 10.0 * f64::EPSILON * r.phi.abs();
        let ok = if switching && r.theta <= self.ls.theta_min {
            armijo
        } else {
            let eps_phi = 10.0 * f64::EPSILON * r.phi.abs();
            let eps_theta = 10.0 * f64::EPSILON * r.theta;
            theta <= (1.0 - s.gamma_theta) * r.theta + eps_theta
                || phi <= r.phi - s.gamma_phi * r.theta + eps_phi
        };
        if !ok {
            self.ls.last_rejection_by_filter = false;
            return None;
        }
        if !self.ls.filter.acceptable(theta, phi) {
            self.ls.last_rejection_by_filter = true;
            return None;
        }
        Some(switching && armijo)
    }

    /// α_min of the paper (eq. 23) with the safety factor γ_α.
    fn minimal_step(&self, r: &StepReference) -> f64 {
        let s = &self.settings;
        let a = if r.gd < 0.0 {
            let base = s.gamma_theta.min(s.gamma_phi * r.theta / (-r.gd));
            if r.theta <= self.ls.theta_min {
                base.min(s.delta * r.theta.powf(s.s_theta) / (-r.gd).powf(s.s_phi))
            } else {
                base
            }
        } else {
            s.gamma_theta
        };
        s.alpha_min_frac * a
    }

    /// backtracking line search along `(dw, dy, dz)` (A-6 and A-7 in
    /// [`Solver::accept_trial`]).
    pub(crate) fn line_search(&mut self) -> LineSearchOutcome {
        self.filter_reset_heuristic();
        let st = &self.st;
        let n = st.n;
        let kd = self.settings.kappa_d;
        // ∇φᵀ dw
        self.work.scratch_w[..n].copy_from_slice(&self.cur.grad);
        self.work.scratch_w[n..].iter_mut().for_each(|v| *v = 0.0);
        add_barrier_gradient(
            st,
            &self.cur.iterate.w,
            self.barrier.mu,
            kd,
            &mut self.work.scratch_w,
        );
        let gd: f64 = self
            .work
            .scratch_w
            .iter()
            .zip(&self.dir.dw)
            .map(|(a, b)| a * b)
            .sum();
        // the reference values and the largest step α_max (eq. 15)
        let r = StepReference {
            theta: self.res.theta,
            phi: barrier_value(st, &self.cur.iterate.w, self.cur.f, self.barrier.mu, kd),
            gd,
        };
        let alpha_max =
            primal_fraction_to_boundary(st, &self.cur.iterate.w, &self.dir.dw, self.barrier.tau);
        let alpha_z = dual_fraction_to_boundary(
            &self.cur.iterate.zl,
            &self.dir.dzl,
            &self.cur.iterate.zu,
            &self.dir.dzu,
            self.barrier.tau,
        );

        // tiny step: accept without line search
        let rel = self
            .dir
            .dw
            .iter()
            .zip(&self.cur.iterate.w)
            .fold(0.0f64, |m, (d, w)| m.max(d.abs() / (1.0 + w.abs())));
        let tiny = rel < self.settings.tiny_step_tol;
        self.ls.tiny_count = if tiny { self.ls.tiny_count + 1 } else { 0 };
        if tiny || self.settings.accept_every_trial_step {
            self.set_trial(alpha_max, false);
            if self.evaluate_trial() {
                self.ls.tiny_step = tiny;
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

        if self.role.is_restoration {
            self.ls.watchdog.active = false;
        } else if self.ls.watchdog.active && self.ls.watchdog.mu != self.barrier.mu {
            // the barrier problem changed: the stored reference no longer applies
            self.ls.watchdog.active = false;
            self.ls.shortened_count = 0;
        }
        if !self.ls.watchdog.active
            && !self.role.is_restoration
            && self.settings.watchdog_shortened_iter_trigger > 0
            && self.ls.shortened_count >= self.settings.watchdog_shortened_iter_trigger
        {
            self.start_watchdog(r, alpha_max, alpha_z);
        }
        if self.ls.watchdog.active {
            return self.watchdog_step(&r, alpha_max, alpha_z);
        }
        if self.ls.soft.active {
            return self.soft_restoration_iteration(&r, alpha_max, alpha_z);
        }
        self.backtrack(&r, alpha_max, alpha_z, false)
    }

    /// No acceptable step along the direction: the soft restoration phase starts
    /// (outside the restoration phase, if enabled) and tries its first step; if that
    /// fails, the restoration phase.
    fn line_search_failed(
        &mut self,
        r: &StepReference,
        alpha_max: f64,
        alpha_z: f64,
    ) -> LineSearchOutcome {
        if self.settings.soft_resto_pderror_reduction_factor > 0.0
            && self.settings.max_soft_resto_iters > 0
            && !self.role.is_restoration
            && !self.ls.soft.active
        {
            self.ls.soft.active = true;
            self.ls.soft.iterations = 0;
            return self.soft_restoration_iteration(r, alpha_max, alpha_z);
        }
        self.ls.soft.active = false;
        LineSearchOutcome::NeedRestoration
    }

    /// One iteration of the soft restoration phase: a soft step, or the restoration
    /// phase when it fails or the phase has used its `max_soft_resto_iters`.
    fn soft_restoration_iteration(
        &mut self,
        r: &StepReference,
        alpha_max: f64,
        alpha_z: f64,
    ) -> LineSearchOutcome {
        self.ls.soft.iterations += 1;
        if self.ls.soft.iterations > self.settings.max_soft_resto_iters
            || !self.soft_restoration_step(r, alpha_max, alpha_z)
        {
            self.ls.soft.active = false;
            return LineSearchOutcome::NeedRestoration;
        }
        LineSearchOutcome::Accepted
    }

    /// The soft restoration step: primal and all multipliers move by one step size,
    /// the smaller of the two fraction-to-the-boundary steps. Accepted (and the
    /// phase ended) if the filter accepts the trial point; otherwise accepted if the
    /// primal-dual error of the barrier problem falls to
    /// `soft_resto_pderror_reduction_factor` times its value or less, and undone if
    /// not. `false`: not accepted, the current point is unchanged.
    fn soft_restoration_step(&mut self, r: &StepReference, alpha_max: f64, alpha_z: f64) -> bool {
        let alpha = alpha_max.min(alpha_z);
        let mu = self.barrier.mu;
        let before = self.primal_dual_error(mu);
        self.set_trial(alpha, false);
        if !self.evaluate_trial() {
            return false;
        }
        let theta_t = one_norm(&self.trial.c);
        let phi_t = barrier_value(
            &self.st,
            &self.trial.iterate.w,
            self.trial.f,
            mu,
            self.settings.kappa_d,
        );
        if let Some(f_type) = self.trial_acceptable(alpha, theta_t, phi_t, r) {
            self.ls.soft.active = false;
            self.ls.shortened_count = 0;
            let tag = StepTag::SoftRestorationAccepted;
            self.accept_trial(alpha, alpha, f_type, false, tag, 1, r);
            return true;
        }
        // provisional: the error is measured at the new point, with its derivatives
        self.ls.soft.saved.assign(&self.cur);
        let tag = StepTag::SoftRestoration;
        self.accept_trial(alpha, alpha, true, false, tag, 1, r);
        let reduced = self.evaluate_derivatives_at_current().is_ok()
            && self.primal_dual_error(mu)
                <= self.settings.soft_resto_pderror_reduction_factor * before;
        if !reduced {
            std::mem::swap(&mut self.cur, &mut self.ls.soft.saved);
            self.nlp.invalidate();
        }
        reduced
    }

    /// The backtracking loop from `α_max` (or from its first reduction if
    /// `skip_first`, after the watchdog tried the full step already; no second-order
    /// correction then).
    fn backtrack(
        &mut self,
        r: &StepReference,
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
                return self.line_search_failed(r, alpha_max, alpha_z);
            }
            // the trial point
            trials += 1;
            self.set_trial(alpha, false);
            if !self.evaluate_trial() {
                // evaluation error: back off
                alpha *= self.settings.alpha_red_factor;
                continue;
            }
            // acceptable to the filter, sufficient decrease
            let theta_t = one_norm(&self.trial.c);
            let phi_t = barrier_value(
                &self.st,
                &self.trial.iterate.w,
                self.trial.f,
                self.barrier.mu,
                kd,
            );
            if let Some(f_type) = self.trial_acceptable(alpha, theta_t, phi_t, r) {
                let tag = if f_type {
                    StepTag::FType
                } else {
                    StepTag::HType
                };
                self.ls.shortened_count = if alpha < alpha_max {
                    self.ls.shortened_count + 1
                } else {
                    0
                };
                self.accept_trial(alpha, alpha_z, f_type, false, tag, trials, r);
                return LineSearchOutcome::Accepted;
            }
            // second-order corrections after a rejected full step
            if trials == 1
                && theta_t >= r.theta
                && self.settings.max_soc > 0
                && self.second_order_correction(alpha, theta_t, r, trials)
            {
                self.ls.shortened_count = 0;
                return LineSearchOutcome::Accepted;
            }
            // the next trial step size
            alpha *= self.settings.alpha_red_factor;
        }
    }

    /// One iteration of the watchdog: the full step from the current point, judged
    /// against the stored point. Acceptable: the watchdog ends there. Otherwise the
    /// step is taken provisionally (no filter update), or, after
    /// `watchdog_trial_iter_max` such steps, the solver returns to the stored point
    /// and backtracks along the stored direction.
    fn watchdog_step(
        &mut self,
        r: &StepReference,
        alpha_max: f64,
        alpha_z: f64,
    ) -> LineSearchOutcome {
        let kd = self.settings.kappa_d;
        let wd_ref = self.ls.watchdog.reference;
        self.set_trial(alpha_max, false);
        let evaluated = self.evaluate_trial();
        if evaluated {
            let theta_t = one_norm(&self.trial.c);
            let phi_t = barrier_value(
                &self.st,
                &self.trial.iterate.w,
                self.trial.f,
                self.barrier.mu,
                kd,
            );
            if let Some(f_type) = self.trial_acceptable(alpha_max, theta_t, phi_t, &wd_ref) {
                self.ls.watchdog.active = false;
                self.ls.shortened_count = 0;
                let tag = if f_type {
                    StepTag::FType
                } else {
                    StepTag::HType
                };
                self.accept_trial(alpha_max, alpha_z, f_type, false, tag, 1, &wd_ref);
                return LineSearchOutcome::Accepted;
            }
        }
        self.ls.watchdog.trials += 1;
        if !evaluated || self.ls.watchdog.trials > self.settings.watchdog_trial_iter_max {
            return self.return_to_watchdog_point();
        }
        // provisional full step: the filter is left as it is (f_type = true)
        self.accept_trial(alpha_max, alpha_z, true, false, StepTag::Watchdog, 1, r);
        LineSearchOutcome::Accepted
    }

    /// Starts the watchdog at the current point: stores the point, its direction and
    /// the reference values (copied into the watchdog's buffers).
    fn start_watchdog(&mut self, reference: StepReference, alpha_max: f64, alpha_z: f64) {
        let wd = &mut self.ls.watchdog;
        wd.point.assign(&self.cur);
        wd.direction.assign(&self.dir);
        wd.reference = reference;
        wd.alpha_max = alpha_max;
        wd.alpha_z = alpha_z;
        wd.mu = self.barrier.mu;
        wd.trials = 0;
        wd.active = true;
    }

    /// Ends the watchdog unsuccessfully: the stored point and direction become
    /// current again (swapped, not copied) and the line search backtracks from the
    /// first reduction of the stored step.
    fn return_to_watchdog_point(&mut self) -> LineSearchOutcome {
        let wd = &mut self.ls.watchdog;
        wd.active = false;
        std::mem::swap(&mut self.cur, &mut wd.point);
        std::mem::swap(&mut self.dir, &mut wd.direction);
        let (reference, alpha_max, alpha_z) = (wd.reference, wd.alpha_max, wd.alpha_z);
        self.nlp.invalidate();
        self.ls.shortened_count = 0;
        self.backtrack(&reference, alpha_max, alpha_z, true)
    }

    /// The filter-reset heuristic (`max_filter_resets`, `filter_reset_trigger`), run
    /// at the start of each line search: counts the successive iterations whose last
    /// rejected trial point was rejected by the filter, and empties the filter when
    /// the count reaches the trigger (at most `max_filter_resets` times per solve).
    fn filter_reset_heuristic(&mut self) {
        let s = &self.settings;
        let ls = &mut self.ls;
        if s.max_filter_resets == 0 || ls.filter_resets >= s.max_filter_resets {
            return;
        }
        if ls.last_rejection_by_filter {
            ls.successive_filter_rejections += 1;
            if ls.successive_filter_rejections >= s.filter_reset_trigger {
                ls.filter.clear();
                ls.filter_resets += 1;
                ls.successive_filter_rejections = 0;
            }
        } else {
            ls.successive_filter_rejections = 0;
        }
        ls.last_rejection_by_filter = false;
    }

    /// `trial.w = w + α dw` (or along the SOC direction).
    fn set_trial(&mut self, alpha: f64, soc: bool) {
        let d = if soc { &self.dir.dw_soc } else { &self.dir.dw };
        for ((t, w), dv) in self
            .trial
            .iterate
            .w
            .iter_mut()
            .zip(&self.cur.iterate.w)
            .zip(d)
        {
            *t = w + alpha * dv;
        }
    }

    /// Second-order corrections (§2.4): up to `max_soc` solves with the same
    /// factorization and the accumulated constraint residual.
    fn second_order_correction(
        &mut self,
        alpha: f64,
        theta_trial: f64,
        r: &StepReference,
        trials: u32,
    ) -> bool {
        let kd = self.settings.kappa_d;
        let m = self.st.m;
        for j in 0..m {
            self.dir.c_soc[j] = alpha * self.cur.c[j] + self.trial.c[j];
        }
        let mut theta_old = theta_trial;
        for _ in 0..self.settings.max_soc {
            for j in 0..m {
                self.work.scratch_y[j] = -self.dir.c_soc[j];
            }
            if self
                .kkt
                .solve(
                    &self.st,
                    &self.work.rhs_w,
                    &self.work.scratch_y,
                    &mut self.dir.dw_soc,
                    &mut self.dir.dy_soc,
                )
                .is_err()
            {
                return false;
            }
            let alpha_soc = primal_fraction_to_boundary(
                &self.st,
                &self.cur.iterate.w,
                &self.dir.dw_soc,
                self.barrier.tau,
            );
            self.set_trial(alpha_soc, true);
            if !self.evaluate_trial() {
                return false;
            }
            let theta_s = one_norm(&self.trial.c);
            let phi_s = barrier_value(
                &self.st,
                &self.trial.iterate.w,
                self.trial.f,
                self.barrier.mu,
                kd,
            );
            if let Some(f_type) = self.trial_acceptable(alpha, theta_s, phi_s, r) {
                // the SOC direction replaces the step (and its multiplier steps)
                std::mem::swap(&mut self.dir.dw, &mut self.dir.dw_soc);
                std::mem::swap(&mut self.dir.dy, &mut self.dir.dy_soc);
                bound_multiplier_step(
                    &self.st,
                    &self.cur.iterate,
                    &self.dir.dw,
                    self.barrier.mu,
                    &mut self.dir.dzl,
                    &mut self.dir.dzu,
                );
                let alpha_z = dual_fraction_to_boundary(
                    &self.cur.iterate.zl,
                    &self.dir.dzl,
                    &self.cur.iterate.zu,
                    &self.dir.dzu,
                    self.barrier.tau,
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
                self.dir.c_soc[j] = alpha_soc * self.dir.c_soc[j] + self.trial.c[j];
            }
        }
        false
    }

    /// makes the trial point the current iterate (the multipliers take
    /// the independent dual step and the κΣ safeguard) and augments the filter
    /// unless the step is f-type; updates the table row.
    #[allow(clippy::too_many_arguments)]
    fn accept_trial(
        &mut self,
        alpha: f64,
        alpha_z: f64,
        f_type: bool,
        _soc: bool,
        tag: StepTag,
        trials: u32,
        r: &StepReference,
    ) {
        // augment the filter (eq. 22) after an h-type step
        if !f_type {
            let s = &self.settings;
            self.ls.filter.add(
                (1.0 - s.gamma_theta) * r.theta,
                r.phi - s.gamma_phi * r.theta,
            );
        }
        // accept the trial point; z by eq. (14) with its own step size, then eq. (16)
        std::mem::swap(&mut self.cur.iterate.w, &mut self.trial.iterate.w);
        for (y, d) in self.cur.iterate.y.iter_mut().zip(&self.dir.dy) {
            *y += alpha * d;
        }
        for (z, d) in self.cur.iterate.zl.iter_mut().zip(&self.dir.dzl) {
            *z += alpha_z * d;
        }
        for (z, d) in self.cur.iterate.zu.iter_mut().zip(&self.dir.dzu) {
            *z += alpha_z * d;
        }
        safeguard_bound_multipliers(
            &self.st,
            &mut self.cur.iterate,
            self.barrier.mu,
            self.settings.kappa_sigma,
        );
        self.cur.f = self.trial.f;
        std::mem::swap(&mut self.cur.g, &mut self.trial.g);
        std::mem::swap(&mut self.cur.c, &mut self.trial.c);
        // d_norm: the full step; the primal α scales it in Ipopt's table
        self.out.last_record.d_norm = inf_norm(&self.dir.dw);
        self.out.last_record.alpha_pr = alpha;
        self.out.last_record.alpha_du = alpha_z;
        self.out.last_record.step_tag = tag;
        self.out.last_record.ls_trials = trials;
        self.out.last_record.regularization = (self.kkt.delta_w > 0.0).then_some(self.kkt.delta_w);
    }
}

//! The barrier parameter: monotone Fiacco–McCormick decrease (the default) and the
//! adaptive strategy of Nocedal, Wächter & Waltz (2009) with Mehrotra's probing
//! (or LOQO's) oracle, globalized by the obj-constr filter or the KKT-error test
//! with a fallback to monotone mode.

use super::iterate::{
    average_complementarity, bound_multiplier_step, dual_fraction_to_boundary,
    primal_fraction_to_boundary,
};
use super::Solver;
use crate::problem::NlpProblem;
use crate::settings::{AdaptiveMuGlobalization, MuOracle, MuStrategy};

/// State of the adaptive strategy.
#[derive(Clone, Debug, Default)]
pub(crate) struct MuState {
    /// Adaptive strategy in free mode (μ from the oracle every iteration).
    pub free_mode: bool,
    /// Whether the adaptive strategy has started (first call puts it in free mode).
    pub started: bool,
    /// KKT-error reference values.
    pub refs: Vec<f64>,
    /// (objective, θ) filter of the globalization.
    pub filter: Vec<(f64, f64)>,
    /// Upper bound of μ.
    pub mu_max: f64,
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// the barrier problem's convergence test and the μ update.
    pub(crate) fn update_barrier_parameter(&mut self) {
        if self.settings.mu_strategy == MuStrategy::Adaptive {
            if !self.barrier.adaptive.started {
                self.barrier.adaptive.started = true;
                self.barrier.adaptive.free_mode = true;
                self.barrier.adaptive.refs.clear();
                self.barrier.adaptive.refs.push(self.res.e0);
                self.barrier.adaptive.filter.clear();
                self.barrier
                    .adaptive
                    .filter
                    .push((self.cur.f, self.res.theta));
                return;
            }
            if self.barrier.adaptive.free_mode {
                if !self.adaptive_progress_ok() {
                    self.leave_free_mode();
                } else {
                    return; // μ is chosen by the oracle after the factorization
                }
            }
            // monotone mode of the adaptive strategy: back to free mode once the
            // barrier problem is solved
            if self.res.emu <= self.settings.barrier_tol_factor * self.barrier.mu {
                self.barrier.adaptive.free_mode = true;
                self.barrier.adaptive.refs.clear();
                self.barrier.adaptive.refs.push(self.res.e0);
                self.barrier.adaptive.filter.clear();
                self.barrier
                    .adaptive
                    .filter
                    .push((self.cur.f, self.res.theta));
                return;
            }
            return;
        }
        self.monotone_update();
    }

    /// Fiacco–McCormick: decrease μ while the barrier problem is solved to κ_ε μ.
    fn monotone_update(&mut self) {
        let s = &self.settings;
        let kappa_eps = s.barrier_tol_factor;
        let mu_lower = (s.tol.min(s.compl_inf_tol) / (kappa_eps + 1.0)).max(s.mu_min);
        loop {
            let s = &self.settings;
            let solved = self.res.emu <= kappa_eps * self.barrier.mu;
            if !(solved || self.ls.tiny_step) || self.barrier.mu <= mu_lower {
                break;
            }
            let new_mu = mu_lower.max(
                (s.mu_linear_decrease_factor * self.barrier.mu)
                    .min(self.barrier.mu.powf(s.mu_superlinear_decrease_power)),
            );
            let fast = s.mu_allow_fast_monotone_decrease;
            self.ls.tiny_step = false;
            if new_mu >= self.barrier.mu {
                break;
            }
            self.set_mu(new_mu);
            self.compute_residuals();
            if !fast {
                break;
            }
        }
    }

    /// The adaptive strategy falls back to fixed (monotone) mode at μ =
    /// `adaptive_mu_monotone_init_factor` × the average complementarity.
    pub(crate) fn leave_free_mode(&mut self) {
        self.barrier.adaptive.free_mode = false;
        let avg = average_complementarity(&self.st, &self.cur.iterate);
        let mu = (self.settings.adaptive_mu_monotone_init_factor * avg).clamp(
            self.settings.mu_min,
            self.barrier.adaptive.mu_max.max(self.settings.mu_min),
        );
        self.set_mu(mu);
        self.compute_residuals();
    }

    /// Sets μ, τ and resets the line-search filter.
    pub(crate) fn set_mu(&mut self, mu: f64) {
        if mu != self.barrier.mu {
            self.barrier.mu = mu;
            self.ls.filter.clear();
        }
        self.barrier.tau = self.settings.tau_min.max(1.0 - self.barrier.mu);
    }

    /// The globalization test of free mode.
    fn adaptive_progress_ok(&mut self) -> bool {
        let s = &self.settings;
        match s.adaptive_mu_globalization {
            AdaptiveMuGlobalization::NeverMonotoneMode => true,
            AdaptiveMuGlobalization::KktError => {
                let e = self.res.e0;
                let reference = self
                    .barrier
                    .adaptive
                    .refs
                    .iter()
                    .fold(0.0f64, |m, v| m.max(*v));
                if e <= s.adaptive_mu_kkterror_red_fact * reference {
                    let refs = &mut self.barrier.adaptive.refs;
                    refs.push(e);
                    if refs.len() > s.adaptive_mu_kkterror_red_iters.max(1) {
                        refs.remove(0);
                    }
                    true
                } else {
                    false
                }
            }
            AdaptiveMuGlobalization::ObjConstrFilter => {
                let (f, theta) = (self.cur.f, self.res.theta);
                let margin = s.filter_margin_fact * s.filter_max_margin.min(self.res.e0);
                let ok = self
                    .barrier
                    .adaptive
                    .filter
                    .iter()
                    .all(|&(fi, ti)| f <= fi - margin || theta <= ti - margin);
                if ok {
                    self.barrier
                        .adaptive
                        .filter
                        .retain(|&(fi, ti)| !(fi >= f && ti >= theta));
                    self.barrier.adaptive.filter.push((f, theta));
                }
                ok
            }
        }
    }

    /// Whether μ is to be chosen by the oracle in this iteration.
    pub(crate) fn oracle_pending(&self) -> bool {
        self.settings.mu_strategy == MuStrategy::Adaptive && self.barrier.adaptive.free_mode
    }

    /// The oracle: needs the factorized KKT matrix. Sets μ.
    pub(crate) fn choose_mu_by_oracle(&mut self) {
        let st = &self.st;
        let nb = st.lower.len() + st.upper.len();
        let s = &self.settings;
        let mu_max = self.barrier.adaptive.mu_max.max(s.mu_min);
        if nb == 0 {
            let mu = s.mu_min;
            self.set_mu(mu);
            return;
        }
        let avg = average_complementarity(st, &self.cur.iterate);
        let sigma = match s.mu_oracle {
            MuOracle::Probing => {
                // affine-scaling step (μ = 0)
                self.assemble_rhs(0.0);
                let st = &self.st;
                if self
                    .kkt
                    .solve(
                        st,
                        &self.work.rhs_w,
                        &self.work.rhs_y,
                        &mut self.dir.dw,
                        &mut self.dir.dy,
                    )
                    .is_err()
                {
                    1.0
                } else {
                    bound_multiplier_step(
                        st,
                        &self.cur.iterate,
                        &self.dir.dw,
                        0.0,
                        &mut self.dir.dzl,
                        &mut self.dir.dzu,
                    );
                    let ap =
                        primal_fraction_to_boundary(st, &self.cur.iterate.w, &self.dir.dw, 1.0);
                    let ad = dual_fraction_to_boundary(
                        &self.cur.iterate.zl,
                        &self.dir.dzl,
                        &self.cur.iterate.zu,
                        &self.dir.dzu,
                        1.0,
                    );
                    let mut sum = 0.0;
                    for (k, &i) in st.lower.iter().enumerate() {
                        sum += (self.cur.iterate.w[i] + ap * self.dir.dw[i] - st.w_l[i])
                            * (self.cur.iterate.zl[k] + ad * self.dir.dzl[k]);
                    }
                    for (k, &i) in st.upper.iter().enumerate() {
                        sum += (st.w_u[i] - self.cur.iterate.w[i] - ap * self.dir.dw[i])
                            * (self.cur.iterate.zu[k] + ad * self.dir.dzu[k]);
                    }
                    let mu_aff = sum / nb as f64;
                    (mu_aff / avg).powi(3)
                }
            }
            MuOracle::QualityFunction => self.quality_function_sigma(avg).unwrap_or(1.0),
            MuOracle::Loqo => {
                let mut min_c = f64::INFINITY;
                for (k, &i) in st.lower.iter().enumerate() {
                    min_c = min_c.min((self.cur.iterate.w[i] - st.w_l[i]) * self.cur.iterate.zl[k]);
                }
                for (k, &i) in st.upper.iter().enumerate() {
                    min_c = min_c.min((st.w_u[i] - self.cur.iterate.w[i]) * self.cur.iterate.zu[k]);
                }
                let xi = (min_c / avg).clamp(1e-300, 1.0);
                0.1 * (0.05 * (1.0 - xi) / xi).min(2.0).powi(3)
            }
        };
        let s = &self.settings;
        let sigma = if sigma.is_finite() {
            sigma.clamp(s.sigma_min, s.sigma_max)
        } else {
            1.0
        };
        let mu = (sigma * avg).clamp(s.mu_min, mu_max);
        self.set_mu(mu);
        // the filter is reset by set_mu when μ changes; E_μ for the record
        self.compute_residuals();
    }
}

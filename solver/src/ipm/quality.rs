//! The quality-function oracle of the adaptive μ strategy (Nocedal, Wächter &
//! Waltz 2009, §4): μ = σ·μ_avg with σ minimizing a linear model of the KKT error
//! after the step that μ would give.
//!
//! The Newton step is affine in μ, so two solves with the current factorization,
//! for μ = 0 (affine scaling) and for μ = μ_avg (centering), give the step of every
//! σ as `(1 − σ)·d_aff + σ·d_cen`. The quality of σ is, with the fraction-to-boundary
//! step lengths `α_p`, `α_d` of that step (τ of μ = σ·μ_avg),
//!
//! ```text
//! q(σ) = (1 − α_d)² ‖r_d‖²/n_d + (1 − α_p)² ‖c‖²/m + ‖(w + α_p dw − w_b)(z + α_d dz)‖²/n_b
//! ```
//!
//! (Ipopt's defaults: squared 2-norms scaled by the dimension, no centrality or
//! balancing term). σ is found by a golden-section search on `[σ_lo, 1]` or
//! `[1, σ_up]`, the side chosen by the slope of q at σ = 1.

use super::iterate::{
    bound_multiplier_step, dual_fraction_to_boundary, primal_fraction_to_boundary,
};
use super::structure::Structure;
use super::Solver;
use crate::problem::NlpProblem;

/// The two steps of the oracle and the combined step of one σ (allocated at the
/// first use, reused after).
#[derive(Clone, Debug, Default)]
pub(crate) struct QualityScratch {
    aff_w: Vec<f64>,
    aff_zl: Vec<f64>,
    aff_zu: Vec<f64>,
    cen_w: Vec<f64>,
    cen_zl: Vec<f64>,
    cen_zu: Vec<f64>,
    w: Vec<f64>,
    zl: Vec<f64>,
    zu: Vec<f64>,
    aff_y: Vec<f64>,
    cen_y: Vec<f64>,
    /// Average complementarity of the last oracle call; `Some` while its two steps
    /// belong to the current factorization and right-hand side (the search direction
    /// of the chosen μ is then their combination, no third solve).
    avg: Option<f64>,
}

impl QualityScratch {
    fn resize(&mut self, nw: usize, nl: usize, nu: usize, m: usize) {
        for (v, len) in [
            (&mut self.aff_w, nw),
            (&mut self.cen_w, nw),
            (&mut self.w, nw),
            (&mut self.aff_zl, nl),
            (&mut self.cen_zl, nl),
            (&mut self.zl, nl),
            (&mut self.aff_zu, nu),
            (&mut self.cen_zu, nu),
            (&mut self.zu, nu),
            (&mut self.aff_y, m),
            (&mut self.cen_y, m),
        ] {
            v.resize(len, 0.0);
        }
    }
}

/// The terms of q that do not depend on σ: `‖r_d‖²/n_d` and `‖c‖²/m`.
struct Infeasibility {
    dual: f64,
    primal: f64,
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// σ of the quality function at the current (factored) iterate with average
    /// complementarity `avg`; `None` if a solve failed.
    pub(crate) fn quality_function_sigma(&mut self, avg: f64) -> Option<f64> {
        let (nw, m) = (self.st.nw, self.st.m);
        let (nl, nu) = (self.st.lower.len(), self.st.upper.len());
        self.quality.resize(nw, nl, nu, m);
        self.quality.avg = None;
        for centering in [false, true] {
            let mu = if centering { avg } else { 0.0 };
            self.assemble_rhs(mu);
            let q = &mut self.quality;
            let (dw, dy, dzl, dzu) = if centering {
                (&mut q.cen_w, &mut q.cen_y, &mut q.cen_zl, &mut q.cen_zu)
            } else {
                (&mut q.aff_w, &mut q.aff_y, &mut q.aff_zl, &mut q.aff_zu)
            };
            self.kkt
                .solve(&self.st, &self.work.rhs_w, &self.work.rhs_y, dw, dy)
                .ok()?;
            bound_multiplier_step(&self.st, &self.cur.iterate, dw, mu, dzl, dzu);
        }
        let mean_square = |v: &[f64]| {
            if v.is_empty() {
                0.0
            } else {
                v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64
            }
        };
        let infeasibility = Infeasibility {
            dual: mean_square(&self.work.lagrangian_gradient),
            primal: mean_square(&self.cur.c),
        };
        let s = &self.settings;
        let sigma_lo = s.sigma_min.max(s.mu_min / avg);
        let sigma_up = s
            .sigma_max
            .min(self.barrier.adaptive.mu_max.max(s.mu_min) / avg)
            .max(sigma_lo);
        let (tau_min, steps, sigma_tol) = (
            s.tau_min,
            s.quality_function_max_section_steps,
            s.quality_function_section_sigma_tol,
        );
        let st = &self.st;
        let it = &self.cur.iterate;
        let q = &mut self.quality;
        let mut quality = |sigma: f64| {
            let tau = tau_min.max(1.0 - sigma * avg);
            combine(&mut q.w, &q.aff_w, &q.cen_w, sigma);
            combine(&mut q.zl, &q.aff_zl, &q.cen_zl, sigma);
            combine(&mut q.zu, &q.aff_zu, &q.cen_zu, sigma);
            let alpha_p = primal_fraction_to_boundary(st, &it.w, &q.w, tau);
            let alpha_d = dual_fraction_to_boundary(&it.zl, &q.zl, &it.zu, &q.zu, tau);
            let compl = complementarity_after(st, it, (&q.w, &q.zl, &q.zu), alpha_p, alpha_d);
            (1.0 - alpha_d).powi(2) * infeasibility.dual
                + (1.0 - alpha_p).powi(2) * infeasibility.primal
                + compl
        };
        let sigma = golden_section(&mut quality, sigma_lo, sigma_up, steps, sigma_tol);
        self.quality.avg = Some(avg);
        Some(sigma)
    }

    /// After the oracle chose μ: the search direction `(dw, dy)` of that μ as the
    /// combination of the oracle's two steps (`false` if there are none for this
    /// factorization: then it is solved for).
    pub(crate) fn take_oracle_direction(&mut self) -> bool {
        let Some(avg) = self.quality.avg.take() else {
            return false;
        };
        let sigma = self.barrier.mu / avg;
        let q = &self.quality;
        combine(&mut self.dir.dw, &q.aff_w, &q.cen_w, sigma);
        combine(&mut self.dir.dy, &q.aff_y, &q.cen_y, sigma);
        true
    }
}

/// `out = (1 − σ)·aff + σ·cen`.
fn combine(out: &mut [f64], aff: &[f64], cen: &[f64], sigma: f64) {
    for ((o, a), c) in out.iter_mut().zip(aff).zip(cen) {
        *o = (1.0 - sigma) * a + sigma * c;
    }
}

/// `‖(w + α_p dw − w_b)(z + α_d dz)‖²/n_b` over all bounds (0 without bounds).
fn complementarity_after(
    st: &Structure,
    it: &super::iterate::Iterate,
    (dw, dzl, dzu): (&[f64], &[f64], &[f64]),
    alpha_p: f64,
    alpha_d: f64,
) -> f64 {
    let nb = st.lower.len() + st.upper.len();
    if nb == 0 {
        return 0.0;
    }
    let mut sum = 0.0;
    for (k, &i) in st.lower.iter().enumerate() {
        let p = (it.w[i] + alpha_p * dw[i] - st.w_l[i]) * (it.zl[k] + alpha_d * dzl[k]);
        sum += p * p;
    }
    for (k, &i) in st.upper.iter().enumerate() {
        let p = (st.w_u[i] - it.w[i] - alpha_p * dw[i]) * (it.zu[k] + alpha_d * dzu[k]);
        sum += p * p;
    }
    sum / nb as f64
}

/// The σ in `[lo, up]` with the smallest quality among those evaluated: first at
/// σ = 1 and just below it (which side of 1 the minimum is on), then a golden-section
/// search of that side for at most `steps` steps or until the interval is narrower
/// than `tol` times its upper end. A non-finite quality counts as +∞.
fn golden_section(q: &mut impl FnMut(f64) -> f64, lo: f64, up: f64, steps: usize, tol: f64) -> f64 {
    let mut eval = |s: f64| {
        let v = q(s);
        if v.is_finite() {
            v
        } else {
            f64::INFINITY
        }
    };
    if up <= lo {
        return up;
    }
    let mut best = (f64::INFINITY, up);
    let note = |s: f64, v: f64, best: &mut (f64, f64)| {
        if v < best.0 {
            *best = (v, s);
        }
    };
    let (mut a, mut b) = if lo < 1.0 && 1.0 < up {
        let q1 = eval(1.0);
        note(1.0, q1, &mut best);
        let below = 1.0 - tol;
        let q_below = eval(below);
        note(below, q_below, &mut best);
        if q_below < q1 {
            (lo, 1.0)
        } else {
            (1.0, up)
        }
    } else {
        (lo, up)
    };
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let mut c = b - INV_PHI * (b - a);
    let mut d = a + INV_PHI * (b - a);
    let (mut qc, mut qd) = (eval(c), eval(d));
    note(c, qc, &mut best);
    note(d, qd, &mut best);
    for _ in 0..steps {
        if b - a < tol * b {
            break;
        }
        if qc <= qd {
            b = d;
            d = c;
            qd = qc;
            c = b - INV_PHI * (b - a);
            qc = eval(c);
            note(c, qc, &mut best);
        } else {
            a = c;
            c = d;
            qc = qd;
            d = a + INV_PHI * (b - a);
            qd = eval(d);
            note(d, qd, &mut best);
        }
    }
    if best.0.is_finite() {
        best.1
    } else {
        1.0f64.clamp(lo, up)
    }
}

#[cfg(test)]
mod tests {
    use super::golden_section;

    #[test]
    fn golden_section_finds_the_minimum_on_either_side_of_one() {
        for target in [0.03, 0.4, 3.0, 40.0] {
            let mut q = |s: f64| (s.ln() - f64::ln(target)).powi(2);
            let s = golden_section(&mut q, 1e-6, 100.0, 40, 1e-6);
            assert!((s / target - 1.0).abs() < 1e-3, "target {target}: {s}");
        }
    }

    #[test]
    fn golden_section_stays_in_the_interval_and_survives_nan() {
        let mut q = |s: f64| if s < 0.5 { f64::NAN } else { s };
        let s = golden_section(&mut q, 1e-6, 100.0, 8, 1e-2);
        assert!((0.5..=1.0).contains(&s), "{s}");
        let mut nan = |_s: f64| f64::NAN;
        assert_eq!(golden_section(&mut nan, 1e-6, 100.0, 8, 1e-2), 1.0);
        let mut q = |s: f64| s;
        assert_eq!(golden_section(&mut q, 2.0, 2.0, 8, 1e-2), 2.0);
    }
}

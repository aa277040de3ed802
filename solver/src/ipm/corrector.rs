//! Gondzio's multiple centrality correctors (Gondzio 1996; Colombo & Gondzio 2008),
//! adapted to the barrier step of the NLP.
//!
//! The Newton step `d` of the barrier problem may be cut short by the
//! fraction-to-boundary rule because a few complementarity products
//! `(w_i − w_b,i) z_i` are far from μ (the iterate lost centrality). A corrector aims
//! at a longer step: at the trial point `w + α̃_p dw`, `z + α̃_d dz` with
//! `α̃ = min(1, α + δ_α)` it computes the products `v_i`, projects them onto
//! `[β_min μ, β_max μ]` and solves the same KKT system (no new factorization) with
//! the differences `t_i` as the only right-hand side of the complementarity rows
//! (one back-substitution, unrefined: the corrector is a heuristic):
//!
//! ```text
//! (W + Σ + δw) Δw + Jᵀ Δy = t_l/(w − w_l) − t_u/(w_u − w),   J Δw − D Δy = 0,
//! Δz_l = (t_l − z_l Δw)/(w − w_l),   Δz_u = (t_u + z_u Δw)/(w_u − w).
//! ```
//!
//! `d + Δ` replaces `d` when its step lengths grow by the factor
//! `1 + centrality_corrector_gain` (in the sum `α_p + α_d`) without either one
//! shrinking; at most `max_centrality_correctors` times per iteration. The line search
//! then treats `d + Δ` as the search direction.

use super::iterate::{dual_fraction_to_boundary, primal_fraction_to_boundary};
use super::Solver;
use crate::problem::NlpProblem;

/// Step-length increase the trial point of a corrector aims at (Gondzio's δ_α).
const TARGET_STEP_INCREASE: f64 = 0.1;
/// Products below `β_min μ` are raised to it (Gondzio's β_min).
const BETA_MIN: f64 = 0.1;
/// Products above `β_max μ` are lowered to it (Gondzio's β_max).
const BETA_MAX: f64 = 10.0;

/// The corrector's right-hand side and step (allocated at the first use).
#[derive(Clone, Debug, Default)]
pub(crate) struct CorrectorScratch {
    t_l: Vec<f64>,
    t_u: Vec<f64>,
    rhs_w: Vec<f64>,
    rhs_y: Vec<f64>,
    dw: Vec<f64>,
    dy: Vec<f64>,
    dzl: Vec<f64>,
    dzu: Vec<f64>,
}

impl<'a, P: NlpProblem> Solver<'a, P> {
    /// Applies up to `max_centrality_correctors` correctors to the search direction
    /// `(dw, dy, dzl, dzu)` with the current factorization. Returns how many were
    /// kept.
    pub(crate) fn apply_centrality_correctors(&mut self) -> usize {
        let max = self.settings.max_centrality_correctors;
        if max == 0 {
            return 0;
        }
        let st = &self.st;
        let (nl, nu) = (st.lower.len(), st.upper.len());
        if nl + nu == 0 {
            return 0;
        }
        let c = &mut self.corrector;
        c.t_l.resize(nl, 0.0);
        c.t_u.resize(nu, 0.0);
        c.rhs_w.resize(st.nw, 0.0);
        c.rhs_y.resize(st.m, 0.0);
        c.dw.resize(st.nw, 0.0);
        c.dy.resize(st.m, 0.0);
        c.dzl.resize(nl, 0.0);
        c.dzu.resize(nu, 0.0);
        let (mu, tau) = (self.barrier.mu, self.barrier.tau);
        let gain = self.settings.centrality_corrector_gain;
        let below = self.settings.centrality_corrector_below;
        let it = &self.cur.iterate;
        let step_lengths = |dw: &[f64], dzl: &[f64], dzu: &[f64]| {
            (
                primal_fraction_to_boundary(st, &it.w, dw, tau),
                dual_fraction_to_boundary(&it.zl, dzl, &it.zu, dzu, tau),
            )
        };
        let (mut ap, mut ad) = step_lengths(&self.dir.dw, &self.dir.dzl, &self.dir.dzu);
        let mut kept = 0;
        for _ in 0..max {
            if ap.min(ad) >= below {
                // the step is not cut short: leave the Newton direction alone
                break;
            }
            if ap + ad >= 2.0 / (1.0 + gain) {
                // even full steps would not be the required gain
                break;
            }
            let (tp, td) = (
                (ap + TARGET_STEP_INCREASE).min(1.0),
                (ad + TARGET_STEP_INCREASE).min(1.0),
            );
            let target = |v: f64| {
                if v < BETA_MIN * mu {
                    BETA_MIN * mu - v
                } else if v > BETA_MAX * mu {
                    (BETA_MAX * mu - v).max(-BETA_MAX * mu)
                } else {
                    0.0
                }
            };
            c.rhs_w.iter_mut().for_each(|v| *v = 0.0);
            c.rhs_y.iter_mut().for_each(|v| *v = 0.0);
            for (k, &i) in st.lower.iter().enumerate() {
                let gap = it.w[i] - st.w_l[i];
                let v = (gap + tp * self.dir.dw[i]) * (it.zl[k] + td * self.dir.dzl[k]);
                c.t_l[k] = target(v);
                c.rhs_w[i] += c.t_l[k] / gap;
            }
            for (k, &i) in st.upper.iter().enumerate() {
                let gap = st.w_u[i] - it.w[i];
                let v = (gap - tp * self.dir.dw[i]) * (it.zu[k] + td * self.dir.dzu[k]);
                c.t_u[k] = target(v);
                c.rhs_w[i] -= c.t_u[k] / gap;
            }
            if self
                .kkt
                .solve_unrefined(st, &c.rhs_w, &c.rhs_y, &mut c.dw, &mut c.dy)
                .is_err()
            {
                break;
            }
            // the corrected step d + Δ, in the corrector's buffers
            for (k, &i) in st.lower.iter().enumerate() {
                let gap = it.w[i] - st.w_l[i];
                c.dzl[k] = self.dir.dzl[k] + (c.t_l[k] - it.zl[k] * c.dw[i]) / gap;
            }
            for (k, &i) in st.upper.iter().enumerate() {
                let gap = st.w_u[i] - it.w[i];
                c.dzu[k] = self.dir.dzu[k] + (c.t_u[k] + it.zu[k] * c.dw[i]) / gap;
            }
            for (d, base) in c.dw.iter_mut().zip(&self.dir.dw) {
                *d += base;
            }
            for (d, base) in c.dy.iter_mut().zip(&self.dir.dy) {
                *d += base;
            }
            let (ap_new, ad_new) = step_lengths(&c.dw, &c.dzl, &c.dzu);
            let better =
                ap_new >= ap && ad_new >= ad && ap_new + ad_new >= (1.0 + gain) * (ap + ad);
            if !better || !(ap_new.is_finite() && ad_new.is_finite()) {
                break;
            }
            std::mem::swap(&mut self.dir.dw, &mut c.dw);
            std::mem::swap(&mut self.dir.dy, &mut c.dy);
            std::mem::swap(&mut self.dir.dzl, &mut c.dzl);
            std::mem::swap(&mut self.dir.dzu, &mut c.dzu);
            (ap, ad) = (ap_new, ad_new);
            kept += 1;
        }
        kept
    }
}

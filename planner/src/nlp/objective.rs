//! The cost of the planning NLP (formulation §4), divided by `N` as the authors do:
//!
//! `J = (α_g Σ_k ‖p_k − p̂_k‖² + α_u Σ_k ‖u_{k+1} − u_k‖² + α_to Σ_k dt_k
//!       + α_td Σ_k (dt_k − dt_{k−1})²) / N`
//!
//! over `k = 0..N−1` (the pull toward the guess positions `p̂`, the jerk
//! smoothness, the flight time and the step-change penalty).

use super::data::NlpData;
use super::layout::Layout;

/// The weights of the cost scaled for its Hessian (`2 α / N · σ_f`).
#[derive(Clone, Copy, Debug)]
pub struct HessianWeights {
    /// Of the guess pull (diagonal on the positions).
    pub guess: f64,
    /// Of the jerk smoothness (per consecutive pair).
    pub smoothness: f64,
    /// Of the step-change penalty (per consecutive pair).
    pub dt_change: f64,
}

/// The weights at objective factor `obj_factor`.
pub fn hessian_weights(data: &NlpData, obj_factor: f64) -> HessianWeights {
    let inv_n = 1.0 / data.knots as f64;
    HessianWeights {
        guess: 2.0 * data.guess_weight * inv_n * obj_factor,
        smoothness: 2.0 * data.input_smoothness_weight * inv_n * obj_factor,
        dt_change: 2.0 * data.dt_change_weight * inv_n * obj_factor,
    }
}

/// `J(x)`.
pub fn value(data: &NlpData, l: &Layout, x: &[f64]) -> f64 {
    let n = l.steps;
    let mut guess = 0.0;
    let mut smooth = 0.0;
    let mut time = 0.0;
    let mut dt_change = 0.0;
    for k in 0..n {
        for j in 0..3 {
            guess += (x[l.x(k, j)] - data.guess_positions[k][j]).powi(2);
        }
        if k + 1 < n {
            for j in 0..3 {
                smooth += (x[l.u(k + 1, j)] - x[l.u(k, j)]).powi(2);
            }
        }
        time += x[l.dt(k)];
        if k >= 1 {
            dt_change += (x[l.dt(k)] - x[l.dt(k - 1)]).powi(2);
        }
    }
    (data.guess_weight * guess
        + data.input_smoothness_weight * smooth
        + data.time_weight * time
        + data.dt_change_weight * dt_change)
        / n as f64
}

/// `∇J(x)` into `grad` (overwritten).
pub fn gradient(data: &NlpData, l: &Layout, x: &[f64], grad: &mut [f64]) {
    let n = l.steps;
    let inv_n = 1.0 / n as f64;
    grad.fill(0.0);
    for k in 0..n {
        for j in 0..3 {
            grad[l.x(k, j)] =
                2.0 * data.guess_weight * inv_n * (x[l.x(k, j)] - data.guess_positions[k][j]);
        }
        if k + 1 < n {
            for j in 0..3 {
                let diff = x[l.u(k + 1, j)] - x[l.u(k, j)];
                let v = 2.0 * data.input_smoothness_weight * inv_n * diff;
                grad[l.u(k + 1, j)] += v;
                grad[l.u(k, j)] -= v;
            }
        }
        grad[l.dt(k)] += data.time_weight * inv_n;
        if k >= 1 {
            let v = 2.0 * data.dt_change_weight * inv_n * (x[l.dt(k)] - x[l.dt(k - 1)]);
            grad[l.dt(k)] += v;
            grad[l.dt(k - 1)] -= v;
        }
    }
}

/// The Hessian entries of the guess pull and the jerk smoothness at step `k`,
/// as `(row, col, value)` (the `dt` terms are merged into the `dt` entries by the
/// caller, which owns those).
pub fn hessian_step(
    l: &Layout,
    w: &HessianWeights,
    k: usize,
    mut put: impl FnMut(usize, usize, f64),
) {
    let n = l.steps;
    for d in 0..3 {
        put(l.x(k, d), l.x(k, d), w.guess);
    }
    let pairs = (k >= 1) as usize + (k + 1 < n) as usize;
    for d in 0..3 {
        put(l.u(k, d), l.u(k, d), w.smoothness * pairs as f64);
        if k >= 1 {
            put(l.u(k, d), l.u(k - 1, d), -w.smoothness);
        }
    }
}

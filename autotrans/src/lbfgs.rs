//! L-BFGS with the Lewis–Overton weak-Wolfe bisection line search, the
//! variant AutoTrans uses (LBFGS-Lite, baselines §2.7): two-loop recursion
//! with `H₀ = sᵀy/yᵀy`, cautious updates, first step `1/‖d‖`, stop on the
//! relative decrease over `past` iterations or the iteration limit.
//!
//! Written here rather than taken from `argmin`: argmin's line searches
//! (More–Thuente, Hager–Zhang, backtracking) have no Lewis–Overton bisection,
//! which is what a cost with a piecewise-trilinear ESDF (gradient
//! discontinuous across voxel faces) needs, and this is ~150 lines.

/// Settings (AutoTrans's defaults).
#[derive(Clone, Debug, PartialEq)]
pub struct LbfgsSettings {
    /// Memory (32).
    pub memory: usize,
    /// Iteration limit (1000).
    pub max_iterations: usize,
    /// Stop when `‖g‖∞ / max(1, ‖x‖∞) <` this (0 = off).
    pub g_epsilon: f64,
    /// Window of the relative-decrease test (5).
    pub past: usize,
    /// Relative decrease threshold (1e-6).
    pub delta: f64,
    /// Line-search trials (256).
    pub max_linesearch: usize,
    /// Armijo constant (1e-4).
    pub c1: f64,
    /// Weak Wolfe constant (0.9).
    pub c2: f64,
}

impl Default for LbfgsSettings {
    fn default() -> Self {
        LbfgsSettings {
            memory: 32,
            max_iterations: 1000,
            g_epsilon: 0.0,
            past: 5,
            delta: 1e-6,
            max_linesearch: 256,
            c1: 1e-4,
            c2: 0.9,
        }
    }
}

/// Why the minimisation stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LbfgsStatus {
    /// The relative decrease over `past` iterations fell below `delta`, or the
    /// gradient test held.
    Converged,
    /// The iteration limit was reached.
    MaxIterations,
    /// The line search found no acceptable step.
    LineSearchFailed,
    /// The cost or gradient became non-finite.
    NonFinite,
}

impl LbfgsStatus {
    /// The spelling in the JSON (`converged`, `max_iterations`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            LbfgsStatus::Converged => "converged",
            LbfgsStatus::MaxIterations => "max_iterations",
            LbfgsStatus::LineSearchFailed => "line_search_failed",
            LbfgsStatus::NonFinite => "non_finite",
        }
    }
}

/// The outcome of [`minimize`].
#[derive(Clone, Debug, PartialEq)]
pub struct LbfgsResult {
    /// Why it stopped.
    pub status: LbfgsStatus,
    /// Iterations made.
    pub iterations: usize,
    /// Cost evaluations made.
    pub evaluations: usize,
    /// Final cost.
    pub cost: f64,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Minimises `f` from `x` (overwritten with the best point). `f(x, g)` returns
/// the cost and writes the gradient into `g`.
pub fn minimize(
    x: &mut [f64],
    settings: &LbfgsSettings,
    mut f: impl FnMut(&[f64], &mut [f64]) -> f64,
) -> LbfgsResult {
    let n = x.len();
    let mut g = vec![0.0; n];
    let mut fx = f(x, &mut g);
    let mut evaluations = 1;
    if !fx.is_finite() || !g.iter().all(|v| v.is_finite()) {
        return LbfgsResult {
            status: LbfgsStatus::NonFinite,
            iterations: 0,
            evaluations,
            cost: fx,
        };
    }
    let m = settings.memory.max(1);
    let mut s_hist: Vec<Vec<f64>> = Vec::with_capacity(m);
    let mut y_hist: Vec<Vec<f64>> = Vec::with_capacity(m);
    let mut past_f = vec![fx];
    let mut d: Vec<f64> = g.iter().map(|v| -v).collect();
    let (mut xt, mut gt) = (vec![0.0; n], vec![0.0; n]);
    let mut alpha_buf = vec![0.0; m];
    let mut status = LbfgsStatus::MaxIterations;
    let mut iterations = 0;
    let gnorm_test = |x: &[f64], g: &[f64]| {
        let gi = g.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let xi = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        gi / xi.max(1.0)
    };
    if settings.g_epsilon > 0.0 && gnorm_test(x, &g) < settings.g_epsilon {
        return LbfgsResult {
            status: LbfgsStatus::Converged,
            iterations,
            evaluations,
            cost: fx,
        };
    }
    while iterations < settings.max_iterations {
        iterations += 1;
        let dg0 = dot(&d, &g);
        if dg0.is_nan() || dg0 >= 0.0 {
            // Not a descent direction: restart from steepest descent.
            s_hist.clear();
            y_hist.clear();
            for i in 0..n {
                d[i] = -g[i];
            }
        }
        let dg0 = dot(&d, &g);
        if dg0.is_nan() || dg0 >= 0.0 {
            status = LbfgsStatus::Converged;
            break;
        }
        let mut step = if s_hist.is_empty() {
            1.0 / dot(&d, &d).sqrt()
        } else {
            1.0
        };
        // Lewis–Overton bisection.
        let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
        let mut accepted = false;
        let mut ft = fx;
        for _ in 0..settings.max_linesearch {
            for i in 0..n {
                xt[i] = x[i] + step * d[i];
            }
            ft = f(&xt, &mut gt);
            evaluations += 1;
            let finite = ft.is_finite() && gt.iter().all(|v| v.is_finite());
            if !finite || ft > fx + settings.c1 * step * dg0 {
                hi = step;
            } else if dot(&gt, &d) < settings.c2 * dg0 {
                lo = step;
            } else {
                accepted = true;
                break;
            }
            step = if hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                2.0 * step
            };
            if hi.is_finite() && (hi - lo) < 1e-16 * hi.max(1.0) || step < 1e-32 {
                break;
            }
        }
        if !accepted {
            status = LbfgsStatus::LineSearchFailed;
            break;
        }
        // Update the memory (cautious).
        let s: Vec<f64> = (0..n).map(|i| xt[i] - x[i]).collect();
        let y: Vec<f64> = (0..n).map(|i| gt[i] - g[i]).collect();
        x.copy_from_slice(&xt);
        g.copy_from_slice(&gt);
        fx = ft;
        let sy = dot(&s, &y);
        if sy > 1e-6 * dot(&s, &s) * dot(&g, &g).sqrt() {
            if s_hist.len() == m {
                s_hist.remove(0);
                y_hist.remove(0);
            }
            s_hist.push(s);
            y_hist.push(y);
        }
        if settings.g_epsilon > 0.0 && gnorm_test(x, &g) < settings.g_epsilon {
            status = LbfgsStatus::Converged;
            break;
        }
        past_f.push(fx);
        if settings.past > 0 && past_f.len() > settings.past {
            let old = past_f[past_f.len() - 1 - settings.past];
            if (old - fx) / fx.abs().max(1.0) < settings.delta {
                status = LbfgsStatus::Converged;
                break;
            }
        }
        // Two-loop recursion.
        for i in 0..n {
            d[i] = -g[i];
        }
        let k = s_hist.len();
        for idx in (0..k).rev() {
            let rho = 1.0 / dot(&s_hist[idx], &y_hist[idx]);
            let a = rho * dot(&s_hist[idx], &d);
            alpha_buf[idx] = a;
            for i in 0..n {
                d[i] -= a * y_hist[idx][i];
            }
        }
        if k > 0 {
            let gamma = dot(&s_hist[k - 1], &y_hist[k - 1]) / dot(&y_hist[k - 1], &y_hist[k - 1]);
            for v in d.iter_mut() {
                *v *= gamma;
            }
        }
        for idx in 0..k {
            let rho = 1.0 / dot(&s_hist[idx], &y_hist[idx]);
            let b = rho * dot(&y_hist[idx], &d);
            for i in 0..n {
                d[i] += s_hist[idx][i] * (alpha_buf[idx] - b);
            }
        }
    }
    LbfgsResult {
        status,
        iterations,
        evaluations,
        cost: fx,
    }
}

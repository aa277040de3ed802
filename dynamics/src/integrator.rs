//! The payload triple integrator `ṗ = v, v̇ = a, ȧ = u` with a zero-order-hold
//! jerk, and continuous-time sampling of a piecewise-constant-jerk trajectory.

use polyfly_ad::Scalar;

use crate::error::DynamicsError;

/// The payload state `[p, v, a]` (world frame; m, m/s, m/s²).
pub type PayloadState<S> = [S; 9];

/// The exact step of the triple integrator over `h` seconds with constant jerk
/// `u` (m/s³):
///
/// `p⁺ = p + v h + a h²/2 + u h³/6`, `v⁺ = v + a h + u h²/2`, `a⁺ = a + u h`.
///
/// Identical to classic RK4 for this nilpotent system (the authors' scheme).
/// Generic over the scalar so that `h` may be a decision variable.
#[inline]
pub fn zoh_step<S: Scalar>(x: &PayloadState<S>, u: &[S; 3], h: S) -> PayloadState<S> {
    let mut out = *x;
    for k in 0..3 {
        let (p, v, a) = (x[k], x[3 + k], x[6 + k]);
        out[k] = p + v * h + a * h * h / 2.0 + u[k] * h * h * h / 6.0;
        out[3 + k] = v + a * h + u[k] * h * h / 2.0;
        out[6 + k] = a + u[k] * h;
    }
    out
}

/// The inner Bernstein control points of the motion inside one ZOH step, per
/// axis `d`: `[p + v h/3, p + 2 v h/3 + a h²/6, v + a h/2]`.
///
/// On `τ ∈ [0, h]` the position is a cubic whose Bernstein control points are
/// `p_k`, the first two entries and `p_{k+1}`, and the velocity a quadratic with
/// control points `v_k`, the third entry and `v_{k+1}`; each curve stays in the
/// convex hull of its control points. So the state bounds hold over the whole
/// step when they hold at the two knots and at these points (the jerk does not
/// enter: it only moves the end points). Units: m, m, m/s.
#[inline]
pub fn zoh_inner_control_points<S: Scalar>(x: &PayloadState<S>, h: S) -> [[S; 3]; 3] {
    std::array::from_fn(|d| {
        let (p, v, a) = (x[d], x[3 + d], x[6 + d]);
        [
            p + v * h / 3.0,
            p + v * h * (2.0 / 3.0) + a * h * h / 6.0,
            v + a * h / 2.0,
        ]
    })
}

/// The Jacobian of [`zoh_step`] at `(x, u, h)`, in closed form.
///
/// Per axis `d` the step is `Φ_p = p + v h + a h²/2 + u h³/6`,
/// `Φ_v = v + a h + u h²/2`, `Φ_a = a + u h`; `∂Φ/∂x` has a unit diagonal and
/// the coefficients below (equal on every axis), and `∂Φ/∂h` is the state
/// derivative at the end of the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZohJacobian {
    /// `∂Φ_p/∂v = ∂Φ_v/∂a = ∂Φ_a/∂u = h`.
    pub h: f64,
    /// `∂Φ_p/∂a = ∂Φ_v/∂u = h²/2`.
    pub h2: f64,
    /// `∂Φ_p/∂u = h³/6`.
    pub h3: f64,
    /// `∂Φ/∂h = [v⁺, a⁺, u]` per component of the state (order p, v, a).
    pub d_h: PayloadState<f64>,
}

/// [`ZohJacobian`] of the step from `x` with jerk `u` over `h` seconds.
#[inline]
pub fn zoh_jacobian(x: &PayloadState<f64>, u: &[f64; 3], h: f64) -> ZohJacobian {
    let end = zoh_step(x, u, h);
    let mut d_h = [0.0; 9];
    for k in 0..3 {
        d_h[k] = end[3 + k];
        d_h[3 + k] = end[6 + k];
        d_h[6 + k] = u[k];
    }
    ZohJacobian {
        h,
        h2: h * h / 2.0,
        h3: h * h * h / 6.0,
        d_h,
    }
}

/// The Hessian of `Σ_j y_j Φ_j(x, u, h)` (the step weighted by multipliers `y`,
/// order p, v, a): every second derivative of the step involves `h`, so it has
/// the entries `∂²/∂h∂v_d`, `∂²/∂h∂a_d`, `∂²/∂h∂u_d` and `∂²/∂h²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZohWeightedHessian {
    /// `∂²/∂h∂v_d = y_p`.
    pub h_v: [f64; 3],
    /// `∂²/∂h∂a_d = y_p h + y_v`.
    pub h_a: [f64; 3],
    /// `∂²/∂h∂u_d = y_p h²/2 + y_v h + y_a`.
    pub h_u: [f64; 3],
    /// `∂²/∂h² = Σ_d y_p (a_d + u_d h) + y_v u_d`.
    pub h_h: f64,
}

/// [`ZohWeightedHessian`] at `(x, u, h)` with weights `y`.
#[inline]
pub fn zoh_weighted_hessian(
    y: &PayloadState<f64>,
    x: &PayloadState<f64>,
    u: &[f64; 3],
    h: f64,
) -> ZohWeightedHessian {
    let mut out = ZohWeightedHessian {
        h_v: [0.0; 3],
        h_a: [0.0; 3],
        h_u: [0.0; 3],
        h_h: 0.0,
    };
    for d in 0..3 {
        let (yp, yv, ya) = (y[d], y[3 + d], y[6 + d]);
        out.h_v[d] = yp;
        out.h_a[d] = yp * h + yv;
        out.h_u[d] = yp * h * h / 2.0 + yv * h + ya;
        out.h_h += yp * (x[6 + d] + u[d] * h) + yv * u[d];
    }
    out
}

/// A payload trajectory with piecewise-constant jerk: knot states
/// `x_0..x_N`, jerks `u_0..u_{N−1}` and step durations `h_0..h_{N−1}` (s).
#[derive(Debug, Clone, PartialEq)]
pub struct JerkTrajectory {
    knots: Vec<PayloadState<f64>>,
    jerks: Vec<[f64; 3]>,
    steps: Vec<f64>,
    start_times: Vec<f64>,
}

impl JerkTrajectory {
    /// A validated trajectory (sizes N+1, N, N; finite values; positive steps).
    pub fn new(
        knots: Vec<PayloadState<f64>>,
        jerks: Vec<[f64; 3]>,
        steps: Vec<f64>,
    ) -> Result<Self, DynamicsError> {
        if knots.len() != jerks.len() + 1 || jerks.len() != steps.len() || steps.is_empty() {
            return Err(DynamicsError::TrajectoryShape {
                knots: knots.len(),
                inputs: jerks.len(),
                steps: steps.len(),
            });
        }
        for (i, x) in knots.iter().enumerate() {
            if x.iter().any(|v| !v.is_finite()) {
                return Err(DynamicsError::NonFinite {
                    what: format!("knot state {i}"),
                });
            }
        }
        for (i, u) in jerks.iter().enumerate() {
            if u.iter().any(|v| !v.is_finite()) {
                return Err(DynamicsError::NonFinite {
                    what: format!("jerk {i}"),
                });
            }
        }
        let mut start_times = Vec::with_capacity(steps.len() + 1);
        let mut t = 0.0;
        for (i, &h) in steps.iter().enumerate() {
            if !(h.is_finite() && h > 0.0) {
                return Err(DynamicsError::InvalidStep {
                    what: format!("step duration {i}"),
                    value: h,
                });
            }
            start_times.push(t);
            t += h;
        }
        start_times.push(t);
        Ok(JerkTrajectory {
            knots,
            jerks,
            steps,
            start_times,
        })
    }

    /// A trajectory from an initial state by integrating the jerks exactly
    /// (so the knots are consistent with the steps).
    pub fn integrate(
        x0: PayloadState<f64>,
        jerks: Vec<[f64; 3]>,
        steps: Vec<f64>,
    ) -> Result<Self, DynamicsError> {
        let mut knots = vec![x0];
        for (u, &h) in jerks.iter().zip(&steps) {
            let last = knots[knots.len() - 1];
            knots.push(zoh_step(&last, u, h));
        }
        Self::new(knots, jerks, steps)
    }

    /// Number of steps `N`.
    pub fn num_steps(&self) -> usize {
        self.steps.len()
    }

    /// Total duration, s.
    pub fn duration(&self) -> f64 {
        self.start_times[self.steps.len()]
    }

    /// The knot states.
    pub fn knots(&self) -> &[PayloadState<f64>] {
        &self.knots
    }

    /// The jerks.
    pub fn jerks(&self) -> &[[f64; 3]] {
        &self.jerks
    }

    /// The step durations, s.
    pub fn steps(&self) -> &[f64] {
        &self.steps
    }

    /// The time of knot `i`, s.
    pub fn knot_time(&self, i: usize) -> Option<f64> {
        self.start_times.get(i).copied()
    }

    /// The state and the jerk at time `t ∈ [0, T]`: the step `i` containing `t`
    /// is propagated exactly from knot `x_i` for `t − t_i` seconds (so between
    /// knots the state is the exact piecewise-polynomial; at a knot the stored
    /// state is returned even if the knots are not exactly consistent).
    pub fn sample(&self, t: f64) -> Result<(PayloadState<f64>, [f64; 3]), DynamicsError> {
        let end = self.duration();
        if !(t.is_finite() && (0.0..=end).contains(&t)) {
            return Err(DynamicsError::TimeOutOfRange { t, end });
        }
        // Last step whose start is ≤ t.
        let i = match self.start_times[..self.steps.len()]
            .binary_search_by(|s| s.partial_cmp(&t).unwrap_or(std::cmp::Ordering::Less))
        {
            Ok(i) => i,
            Err(i) => i.saturating_sub(1),
        };
        let tau = t - self.start_times[i];
        Ok((zoh_step(&self.knots[i], &self.jerks[i], tau), self.jerks[i]))
    }

    /// The state `tau ∈ [0, h_i]` seconds into step `i` (exact propagation from knot `i`).
    pub fn state_in_step(&self, i: usize, tau: f64) -> Result<PayloadState<f64>, DynamicsError> {
        let h = *self.steps.get(i).ok_or(DynamicsError::TimeOutOfRange {
            t: f64::NAN,
            end: self.duration(),
        })?;
        if !(tau.is_finite() && (0.0..=h).contains(&tau)) {
            return Err(DynamicsError::TimeOutOfRange { t: tau, end: h });
        }
        Ok(zoh_step(&self.knots[i], &self.jerks[i], tau))
    }

    /// `per_step` evenly spaced samples inside every step (including both ends
    /// of each step), as `(time, state)` pairs: the clearance-report grid.
    pub fn dense_samples(&self, per_step: usize) -> Vec<(f64, PayloadState<f64>)> {
        let per = per_step.max(1);
        let mut out = Vec::with_capacity(self.steps.len() * per + 1);
        for i in 0..self.steps.len() {
            for s in 0..per {
                let tau = self.steps[i] * s as f64 / per as f64;
                out.push((
                    self.start_times[i] + tau,
                    zoh_step(&self.knots[i], &self.jerks[i], tau),
                ));
            }
        }
        let n = self.steps.len();
        out.push((
            self.duration(),
            zoh_step(&self.knots[n - 1], &self.jerks[n - 1], self.steps[n - 1]),
        ));
        out
    }
}

//! The per-sample penalty terms of AutoTrans's cost (baselines §1.6, §1.7),
//! each with its exact gradient with respect to the payload derivatives it
//! reads: the sphere penalties (payload, cable samples, quadrotor) on the
//! ESDF, the speed / acceleration (and jerk) limits, the payload position box,
//! and the thrust and tilt limits through the full flatness map.

use polyfly_ad::{Dual, Scalar};
use polyfly_dynamics::cable_direction;

use crate::esdf::Esdf;

/// The smoothed ℓ1 penalty of §2.6 and its derivative: 0 below 0,
/// `(μ − x/2)(x/μ)³` on `[0, μ]`, `x − μ/2` above.
pub fn smoothed_l1(x: f64, mu: f64) -> (f64, f64) {
    if x <= 0.0 {
        (0.0, 0.0)
    } else if x < mu {
        let r = x / mu;
        (
            (mu - 0.5 * x) * r * r * r,
            (3.0 * mu * x * x - 2.0 * x * x * x) / (mu * mu * mu),
        )
    } else {
        (x - 0.5 * mu, 1.0)
    }
}

/// [`smoothed_l1`] on a dual number.
fn smoothed_l1_dual<const N: usize>(x: Dual<N>, mu: f64) -> Dual<N> {
    let (v, d) = smoothed_l1(x.re(), mu);
    let g: [f64; N] = std::array::from_fn(|i| d * x.derivative(i));
    Dual::new(v, g)
}

/// Weights, limits and geometry of the penalties.
#[derive(Clone, Debug, PartialEq)]
pub struct CostParams {
    /// Obstacle weight (AutoTrans 55 000).
    pub w_obstacle: f64,
    /// Speed / acceleration (/ jerk) weight (AutoTrans 400).
    pub w_feasibility: f64,
    /// Thrust / tilt weight (AutoTrans 400).
    pub w_quad: f64,
    /// Payload position-box weight (the obstacle weight by default).
    pub w_box: f64,
    /// Smoothing of the obstacle penalty (AutoTrans 0.05).
    pub mu_obstacle: f64,
    /// Smoothing of the other penalties (AutoTrans 0.01).
    pub mu_feasibility: f64,
    /// Speed limit `‖v‖ ≤ v_max`, m/s.
    pub v_max: f64,
    /// Acceleration limit `‖a‖ ≤ a_max`, m/s².
    pub a_max: f64,
    /// Jerk limit `‖j‖ ≤ j_max`, m/s³ (not in AutoTrans; the scene's bound).
    pub j_max: f64,
    /// Payload position box, lower corner (m).
    pub position_min: [f64; 3],
    /// Payload position box, upper corner (m).
    pub position_max: [f64; 3],
    /// Collective thrust range, N.
    pub thrust_range: [f64; 2],
    /// Largest tilt of the thrust axis, rad (AutoTrans 60°).
    pub tilt_max: f64,
    /// Payload sphere radius, m.
    pub r_payload: f64,
    /// Quadrotor sphere radius, m.
    pub r_quad: f64,
    /// Cable sample radius, m (AutoTrans: min of the two).
    pub r_cable: f64,
    /// Safety margin added to every radius, m (AutoTrans 0.2).
    pub margin: f64,
    /// Distances of the cable samples from the payload along the cable, m.
    pub cable_offsets: Vec<f64>,
    /// Distance of the quadrotor sphere centre from the payload, m.
    pub quad_offset: f64,
    /// Quadrotor mass, kg.
    pub quad_mass: f64,
    /// Payload mass, kg.
    pub payload_mass: f64,
    /// Cable length of the flatness map, m.
    pub cable_length: f64,
    /// Gravity, m/s².
    pub gravity: f64,
}

/// The gradient of a sample penalty with respect to `(p, v, a, j, s)`.
pub type SampleGrad = [[f64; 3]; 5];

/// The unit vector payload → quadrotor `n̂ = (a + g e₃)/‖a + g e₃‖` and its
/// Jacobian `∂n̂/∂a` (from the dynamics crate's generic cable direction).
pub fn up_direction(a: &[f64; 3], gravity: f64) -> ([f64; 3], [[f64; 3]; 3]) {
    let ad: [Dual<3>; 3] = std::array::from_fn(|i| Dual::variable(a[i], i));
    let q = cable_direction(&ad, gravity);
    let n = [-q[0].re(), -q[1].re(), -q[2].re()];
    let jac = std::array::from_fn(|r| std::array::from_fn(|c| -q[r].derivative(c)));
    (n, jac)
}

impl CostParams {
    /// The sphere centres `(offset along n̂, radius, weight)`: the payload,
    /// the cable samples (each weighted 1/count) and the quadrotor.
    pub fn spheres(&self) -> Vec<(f64, f64, f64)> {
        let mut s = vec![(0.0, self.r_payload + self.margin, 1.0)];
        let nc = self.cable_offsets.len().max(1) as f64;
        for &o in &self.cable_offsets {
            s.push((o, self.r_cable + self.margin, 1.0 / nc));
        }
        s.push((self.quad_offset, self.r_quad + self.margin, 1.0));
        s
    }

    /// The obstacle penalty `Σ w_k ℓ(r_k + m − d(x_L + s_k n̂))` (unweighted by
    /// `w_obstacle`) and its gradient on `(p, a)`.
    pub fn obstacle(&self, esdf: &Esdf, p: &[f64; 3], a: &[f64; 3]) -> (f64, [f64; 3], [f64; 3]) {
        let (n, jac) = up_direction(a, self.gravity);
        let (mut val, mut gp, mut ga) = (0.0, [0.0; 3], [0.0; 3]);
        for (s, r, w) in self.spheres() {
            let c = [p[0] + s * n[0], p[1] + s * n[1], p[2] + s * n[2]];
            let (d, gd) = esdf.distance_gradient(&c);
            let (l, dl) = smoothed_l1(r - d, self.mu_obstacle);
            if dl == 0.0 && l == 0.0 {
                continue;
            }
            val += w * l;
            let gc = [-w * dl * gd[0], -w * dl * gd[1], -w * dl * gd[2]];
            for i in 0..3 {
                gp[i] += gc[i];
                for k in 0..3 {
                    ga[i] += s * jac[k][i] * gc[k];
                }
            }
        }
        (val, gp, ga)
    }

    /// The speed, acceleration and jerk limits `ℓ(‖x‖² − x_max²)`
    /// (unweighted), with the gradient on `(v, a, j)`.
    pub fn feasibility(&self, v: &[f64; 3], a: &[f64; 3], j: &[f64; 3]) -> (f64, [[f64; 3]; 3]) {
        let mut g = [[0.0; 3]; 3];
        let mut val = 0.0;
        for (slot, (x, max)) in [(v, self.v_max), (a, self.a_max), (j, self.j_max)]
            .into_iter()
            .enumerate()
        {
            let n2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
            let (l, dl) = smoothed_l1(n2 - max * max, self.mu_feasibility);
            val += l;
            for i in 0..3 {
                g[slot][i] += 2.0 * dl * x[i];
            }
        }
        (val, g)
    }

    /// The payload position box, `Σ ℓ(p − max + μ) + ℓ(min + μ − p)` with
    /// `μ` the feasibility smoothing (unweighted; the planner weighs it like
    /// an obstacle: the box's faces are AutoTrans's map bounds), and its
    /// gradient on `p`.
    pub fn position_box(&self, p: &[f64; 3]) -> (f64, [f64; 3]) {
        let mu = self.mu_feasibility;
        let mut g = [0.0; 3];
        let mut val = 0.0;
        for i in 0..3 {
            let (l, dl) = smoothed_l1(p[i] - self.position_max[i] + mu, mu);
            let (m, dm) = smoothed_l1(self.position_min[i] + mu - p[i], mu);
            val += l + m;
            g[i] += dl - dm;
        }
        (val, g)
    }

    /// The thrust and tilt penalties
    /// `ℓ((f − f̄)² − f_r²) + ℓ((cos θ_max − b₃,z)³)` (unweighted), with `f`
    /// and `b₃` from the full flatness map
    /// `F = (m_Q + m_L)(a + g e₃) − m_Q L q̈`, and the gradient on `(a, j, s)`.
    pub fn dynamics(&self, a: &[f64; 3], j: &[f64; 3], s: &[f64; 3]) -> (f64, [[f64; 3]; 3]) {
        let x: [Dual<9>; 9] = std::array::from_fn(|i| {
            let v = match i / 3 {
                0 => a[i % 3],
                1 => j[i % 3],
                _ => s[i % 3],
            };
            Dual::variable(v, i)
        });
        let (f, b3z) = thrust_and_axis(
            &[x[0], x[1], x[2]],
            &[x[3], x[4], x[5]],
            &[x[6], x[7], x[8]],
            self.quad_mass,
            self.payload_mass,
            self.cable_length,
            self.gravity,
        );
        let mean = 0.5 * (self.thrust_range[0] + self.thrust_range[1]);
        let rad = 0.5 * (self.thrust_range[1] - self.thrust_range[0]);
        let df = f - mean;
        let pen_f = smoothed_l1_dual(df * df - rad * rad, self.mu_feasibility);
        let c = Dual::<9>::constant(self.tilt_max.cos()) - b3z;
        let pen_t = smoothed_l1_dual(c * c * c, self.mu_feasibility);
        let total = pen_f + pen_t;
        let g = std::array::from_fn(|blk| std::array::from_fn(|i| total.derivative(3 * blk + i)));
        (total.re(), g)
    }
}

/// The collective thrust `f = ‖F‖` and `b₃,z = F_z / f` of the full flatness
/// map, `F = (m_Q + m_L) u + m_Q L d²/dt²(u/‖u‖)`, `u = a + g e₃`, with the
/// second derivative of the normalised vector written out (baselines §4.5).
pub fn thrust_and_axis<S: Scalar>(
    a: &[S; 3],
    j: &[S; 3],
    s: &[S; 3],
    quad_mass: f64,
    payload_mass: f64,
    cable_length: f64,
    gravity: f64,
) -> (S, S) {
    let u = [a[0], a[1], a[2] + gravity];
    let dot = |x: &[S; 3], y: &[S; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    let n2 = dot(&u, &u);
    let n = n2.sqrt();
    let n3 = n2 * n;
    let n5 = n3 * n2;
    let uu1 = dot(&u, j);
    let u1u1 = dot(j, j);
    let uu2 = dot(&u, s);
    let mut force = [S::cst(0.0); 3];
    for i in 0..3 {
        let uhat_dd = s[i] / n - j[i] * uu1 * 2.0 / n3 - u[i] * (u1u1 + uu2) / n3
            + u[i] * uu1 * uu1 * 3.0 / n5;
        force[i] = u[i] * (quad_mass + payload_mass) + uhat_dd * (quad_mass * cable_length);
    }
    let f = dot(&force, &force).sqrt();
    (f, force[2] / f)
}

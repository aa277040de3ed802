//! The full quadrotor–payload dynamics with a taut cable (the paper's eqs.
//! 1–5, Sreenath's coordinate-free form) and a fixed-step RK4 integrator.
//!
//! State: payload position `x_L` and velocity `v_L`, cable direction `q ∈ S²`
//! (quadrotor → payload) and its rate `q̇`, attitude `R ∈ SO(3)` (body →
//! world), body rates `Ω`. Inputs: collective thrust `f` (N) along `b₃ = R e₃`
//! and body moments `M` (N·m).
//!
//! - `(m_Q + m_L)(v̇_L + g e₃) = (q · f R e₃ − m_Q L q̇·q̇) q`
//! - `m_Q L q̈ = q × (q × f R e₃) − m_Q L (q̇·q̇) q`
//! - `Ṙ = R Ω̂`, `J Ω̇ + Ω × J Ω = M`
//!
//! The quadrotor is at `x_Q = x_L − L q`. Generic over [`Scalar`].

use polyfly_ad::Scalar;
use polyfly_geometry::vec3::{self, Mat3};

use crate::error::DynamicsError;
use crate::params::RobotParams;

/// The state of the full model (world frame unless said otherwise).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullState<S> {
    /// Payload position `x_L`, m.
    pub payload_position: [S; 3],
    /// Payload velocity `v_L`, m/s.
    pub payload_velocity: [S; 3],
    /// Cable direction `q` (unit, quadrotor → payload).
    pub cable_direction: [S; 3],
    /// `q̇`, 1/s.
    pub cable_direction_rate: [S; 3],
    /// Attitude `R` (body → world).
    pub attitude: Mat3<S>,
    /// Body rates `Ω` (body frame), rad/s.
    pub body_rates: [S; 3],
}

/// The control inputs of the full model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullInput<S> {
    /// Collective thrust `f` along `b₃`, N.
    pub thrust: S,
    /// Body moments `M` (body frame), N·m.
    pub moments: [S; 3],
}

impl<S: Scalar> FullState<S> {
    /// The quadrotor position `x_Q = x_L − L q`, m.
    pub fn quad_position(&self, params: &RobotParams) -> [S; 3] {
        vec3::sub(
            &self.payload_position,
            &vec3::scale_f(&self.cable_direction, params.cable_length),
        )
    }

    fn axpy(&self, h: S, d: &FullState<S>) -> FullState<S> {
        let ax = |a: &[S; 3], b: &[S; 3]| vec3::add(a, &vec3::scale(b, h));
        FullState {
            payload_position: ax(&self.payload_position, &d.payload_position),
            payload_velocity: ax(&self.payload_velocity, &d.payload_velocity),
            cable_direction: ax(&self.cable_direction, &d.cable_direction),
            cable_direction_rate: ax(&self.cable_direction_rate, &d.cable_direction_rate),
            attitude: [
                ax(&self.attitude[0], &d.attitude[0]),
                ax(&self.attitude[1], &d.attitude[1]),
                ax(&self.attitude[2], &d.attitude[2]),
            ],
            body_rates: ax(&self.body_rates, &d.body_rates),
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        let v = |a: &[S; 3]| a.iter().all(|x| x.re().is_finite());
        v(&self.payload_position)
            && v(&self.payload_velocity)
            && v(&self.cable_direction)
            && v(&self.cable_direction_rate)
            && self.attitude.iter().all(v)
            && v(&self.body_rates)
    }
}

/// External forces (world frame, N) on the two bodies besides gravity, thrust and
/// the cable: wind and other disturbances of the closed-loop simulator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExternalForce<S> {
    /// Force on the quadrotor `F_Q`, N.
    pub quad: [S; 3],
    /// Force on the payload `F_L`, N.
    pub payload: [S; 3],
}

impl<S: Scalar> ExternalForce<S> {
    /// No external force.
    pub fn zero() -> Self {
        ExternalForce {
            quad: [S::cst(0.0); 3],
            payload: [S::cst(0.0); 3],
        }
    }
}

/// The cable tension of the taut model, `T = −m_L (q · f R e₃ − m_Q L q̇·q̇)/(m_Q + m_L)`, N
/// (`m_L g` at hover); `T ≤ 0` means the cable would go slack.
pub fn cable_tension<S: Scalar>(params: &RobotParams, x: &FullState<S>, thrust: S) -> S {
    cable_tension_forced(params, x, thrust, &ExternalForce::zero())
}

/// The cable tension of the taut model with external forces, N:
/// `T = m_L (m_Q L q̇·q̇ − q·(f R e₃ + F_Q))/(m_Q + m_L) + m_Q (q·F_L)/(m_Q + m_L)`
/// (from `m_L ẍ_L = −T q − m_L g e₃ + F_L`, `m_Q ẍ_Q = f R e₃ + F_Q − m_Q g e₃ + T q`,
/// `x_Q = x_L − L q`, `q·q̈ = −q̇·q̇`).
pub fn cable_tension_forced<S: Scalar>(
    params: &RobotParams,
    x: &FullState<S>,
    thrust: S,
    ext: &ExternalForce<S>,
) -> S {
    let (mq, ml, l) = (params.quad_mass, params.payload_mass, params.cable_length);
    let m = params.total_mass();
    let q = &x.cable_direction;
    let quad_force = vec3::add(
        &vec3::scale(&vec3::column(&x.attitude, 2), thrust),
        &ext.quad,
    );
    let qd2 = vec3::dot(&x.cable_direction_rate, &x.cable_direction_rate);
    (qd2 * (mq * l) - vec3::dot(q, &quad_force)) * (ml / m) + vec3::dot(q, &ext.payload) * (mq / m)
}

/// The time derivative of the full state (the model equations above).
pub fn full_dynamics<S: Scalar>(
    params: &RobotParams,
    x: &FullState<S>,
    u: &FullInput<S>,
) -> FullState<S> {
    full_dynamics_forced(params, x, u, &ExternalForce::zero())
}

/// The time derivative of the full state with external forces `F_Q`, `F_L`
/// (world frame): with `F = f R e₃ + F_Q` and the tension `T` of
/// [`cable_tension_forced`],
///
/// - `v̇_L = −(T/m_L) q + F_L/m_L − g e₃`
/// - `m_Q L q̈ = q × (q × (F − (m_Q/m_L) F_L)) − m_Q L (q̇·q̇) q`
///
/// which is the module's model for `F_Q = F_L = 0`.
pub fn full_dynamics_forced<S: Scalar>(
    params: &RobotParams,
    x: &FullState<S>,
    u: &FullInput<S>,
    ext: &ExternalForce<S>,
) -> FullState<S> {
    let (mq, ml, l, g) = (
        params.quad_mass,
        params.payload_mass,
        params.cable_length,
        params.gravity,
    );
    let q = &x.cable_direction;
    let qd = &x.cable_direction_rate;
    let force = vec3::add(
        &vec3::scale(&vec3::column(&x.attitude, 2), u.thrust),
        &ext.quad,
    );
    let qd2 = vec3::dot(qd, qd);
    let tension = cable_tension_forced(params, x, u.thrust, ext);
    let mut vdot = vec3::add(
        &vec3::scale(q, -tension * (1.0 / ml)),
        &vec3::scale_f(&ext.payload, 1.0 / ml),
    );
    vdot[2] -= g;
    let swing = vec3::sub(&force, &vec3::scale_f(&ext.payload, mq / ml));
    let qxf = vec3::cross(q, &vec3::cross(q, &swing));
    let qdd = vec3::scale_f(
        &vec3::sub(&qxf, &vec3::scale(q, qd2 * (mq * l))),
        1.0 / (mq * l),
    );
    let om = &x.body_rates;
    // Ṙ = R Ω̂, row i: (R Ω̂)_i = R_i × ... computed as R_i · Ω̂ (row vector times Ω̂).
    let rdot: Mat3<S> = std::array::from_fn(|i| {
        let r = &x.attitude[i];
        // (r Ω̂)_j = Σ_k r_k Ω̂_kj, Ω̂ = [[0, −ω3, ω2], [ω3, 0, −ω1], [−ω2, ω1, 0]]
        [
            r[1] * om[2] - r[2] * om[1],
            r[2] * om[0] - r[0] * om[2],
            r[0] * om[1] - r[1] * om[0],
        ]
    });
    let jv = params.inertia;
    let j_om = [om[0] * jv[0], om[1] * jv[1], om[2] * jv[2]];
    let gyro = vec3::cross(om, &j_om);
    let omdot = [
        (u.moments[0] - gyro[0]) * (1.0 / jv[0]),
        (u.moments[1] - gyro[1]) * (1.0 / jv[1]),
        (u.moments[2] - gyro[2]) * (1.0 / jv[2]),
    ];
    FullState {
        payload_position: x.payload_velocity,
        payload_velocity: vdot,
        cable_direction: *qd,
        cable_direction_rate: qdd,
        attitude: rdot,
        body_rates: omdot,
    }
}

/// One classic RK4 step of `h` seconds from time `t`, with the inputs given as
/// a function of time (evaluated at `t`, `t + h/2`, `t + h`).
pub fn rk4_step<S: Scalar, F>(
    params: &RobotParams,
    x: &FullState<S>,
    t: f64,
    h: f64,
    input: &F,
) -> FullState<S>
where
    F: Fn(f64) -> FullInput<S>,
{
    rk4_step_forced(params, x, t, h, input, &|_| ExternalForce::zero())
}

/// [`rk4_step`] of the model with external forces ([`full_dynamics_forced`]),
/// both inputs and forces given as functions of time.
pub fn rk4_step_forced<S: Scalar, F, G>(
    params: &RobotParams,
    x: &FullState<S>,
    t: f64,
    h: f64,
    input: &F,
    ext: &G,
) -> FullState<S>
where
    F: Fn(f64) -> FullInput<S>,
    G: Fn(f64) -> ExternalForce<S>,
{
    let hs = S::cst(h);
    let f = |x: &FullState<S>, t: f64| full_dynamics_forced(params, x, &input(t), &ext(t));
    let k1 = f(x, t);
    let k2 = f(&x.axpy(hs * 0.5, &k1), t + 0.5 * h);
    let k3 = f(&x.axpy(hs * 0.5, &k2), t + 0.5 * h);
    let k4 = f(&x.axpy(hs, &k3), t + h);
    x.axpy(hs * (1.0 / 6.0), &k1)
        .axpy(hs * (2.0 / 6.0), &k2)
        .axpy(hs * (2.0 / 6.0), &k3)
        .axpy(hs * (1.0 / 6.0), &k4)
}

/// Simulates `steps` RK4 steps of `h` seconds from `x0` at `t0`; returns the
/// states at `t0, t0 + h, …` (length `steps + 1`). Errors on a bad step, on
/// non-finite states or inputs, and when the cable goes slack (tension ≤ 0).
pub fn simulate<F>(
    params: &RobotParams,
    x0: &FullState<f64>,
    t0: f64,
    h: f64,
    steps: usize,
    input: F,
) -> Result<Vec<FullState<f64>>, DynamicsError>
where
    F: Fn(f64) -> FullInput<f64>,
{
    params.validate()?;
    if !(h.is_finite() && h > 0.0) {
        return Err(DynamicsError::InvalidStep {
            what: "RK4 step".into(),
            value: h,
        });
    }
    if !x0.is_finite() || !t0.is_finite() {
        return Err(DynamicsError::NonFinite {
            what: "initial state of the simulation".into(),
        });
    }
    let mut out = Vec::with_capacity(steps + 1);
    out.push(*x0);
    let mut x = *x0;
    for i in 0..steps {
        let t = t0 + i as f64 * h;
        let u = input(t);
        if !(u.thrust.is_finite() && u.moments.iter().all(|m| m.is_finite())) {
            return Err(DynamicsError::NonFinite {
                what: format!("input at t = {t} s"),
            });
        }
        let tension = cable_tension(params, &x, u.thrust);
        if tension <= 0.0 {
            return Err(DynamicsError::SlackCable { t, tension });
        }
        x = rk4_step(params, &x, t, h, &input);
        if !x.is_finite() {
            return Err(DynamicsError::NonFinite {
                what: format!("simulated state at t = {} s", t + h),
            });
        }
        out.push(x);
    }
    Ok(out)
}

//! The geometric tracking controller of Sreenath, Lee and Kumar (CDC 2013) for
//! a quadrotor with a cable-suspended payload, on `SO(3) × S²`, and the rotor
//! allocation of an X quadrotor.
//!
//! Conventions of the crate: world z up, gravity `−g e₃`, `q` the unit vector
//! from the quadrotor to the payload, `R` body → world, thrust `f R e₃`.
//! The taut model ([`crate::model`]) gives
//! `(m_Q + m_L)(v̇_L + g e₃) = (q·F − m_Q L q̇·q̇) q` and
//! `ω̇ = −(q × F)/(m_Q L)` for the cable's angular velocity `ω = q × q̇`, with
//! `F = f R e₃`. The controller is a cascade of three loops, derived from
//! these two relations:
//!
//! 1. **Payload position** (`e_x = x_L − x_Ld`, `e_v = v_L − v_Ld`): the force
//!    the payload needs, `A = (m_Q + m_L)(a_d + g e₃ − k_x e_x − k_v e_v)`, and
//!    the cable direction that delivers it, `q_c = −A/‖A‖`.
//! 2. **Cable direction on S²** (`e_q = q_c × q`, `e_ω = ω + q × (q × ω_d)`,
//!    `ω_d = q_d × q̇_d`): the commanded cable angular acceleration
//!    `ω̇_c = P_q(−k_q e_q − k_ω e_ω + ω̇_d) − (q·ω_d) q̇` (`P_q = I − q qᵀ`,
//!    `ω̇_d = q_d × q̈_d`) and the thrust vector
//!    `F_d = (q·A + m_Q L q̇·q̇) q + m_Q L q × ω̇_c`: its component along `q`
//!    makes the payload's acceleration `(q·A) q/(m_Q + m_L)` (= `A` once
//!    `q = q_c`), the normal one makes `ω̇ = ω̇_c`.
//! 3. **Attitude on SO(3)** (Lee, Leok, McClamroch 2010): `b₃c = F_d/‖F_d‖`,
//!    `R_c = [b₁c, b₂c, b₃c]` at yaw 0 (the planner's construction,
//!    [`attitude_from_thrust_axis`]), thrust `f = F_d · R e₃`,
//!    `e_R = ½ (R_cᵀR − RᵀR_c)^∨`, `e_Ω = Ω − RᵀR_c Ω_d` and
//!    `M = J(−k_R e_R − k_Ω e_Ω) + Ω × JΩ − J(Ω̂ RᵀR_c Ω_d − RᵀR_c Ω̇_d)`.
//!
//! The feed-forward (`q_d`, `q̇_d`, `q̈_d`, `Ω_d`, `Ω̇_d`) comes from the
//! flatness map ([`crate::flatness_map`]) of the reference, with as many payload
//! derivatives as the reference defines (a plan's jerk is piecewise constant:
//! its snap is 0 inside a step and impulsive at the knots, which the feedback
//! absorbs). The derivatives of `q_c` due to the feedback terms are not fed
//! forward (the cable loop is faster than the position loop): this is the
//! cascade approximation of the paper's full controller, which differentiates
//! them too.

use polyfly_geometry::vec3::{self, Mat3};

use crate::error::DynamicsError;
use crate::flatness::{FlatOutput, FlatState};
use crate::model::FullState;
use crate::params::RobotParams;
use crate::quasi_static::attitude_from_thrust_axis;

/// The gains of the geometric controller, per unit mass or inertia (so they
/// set the loops' natural frequencies whatever the robot): the position loop's
/// force is `(m_Q + m_L)(−k_x e_x − k_v e_v)`, the attitude loop's moment
/// `J(−k_R e_R − k_Ω e_Ω)`. The defaults put the loops at 3, 8 and 30 rad/s
/// (position, cable, attitude), each critically damped (`k_v = 2√k_x`, ...);
/// chosen on the maze plans (docs/simulation.md): faster position or cable
/// loops drive the rotors to their limits at every jerk change of a plan and
/// can diverge, slower ones lag by decimetres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlGains {
    /// `k_x`, payload position stiffness, 1/s² (default 9).
    pub position_stiffness: f64,
    /// `k_v`, payload velocity damping, 1/s (default 6).
    pub position_damping: f64,
    /// `k_q`, cable direction stiffness, 1/s² (default 64).
    pub cable_stiffness: f64,
    /// `k_ω`, cable angular-velocity damping, 1/s (default 16).
    pub cable_damping: f64,
    /// `k_R`, attitude stiffness, 1/s² (default 900).
    pub attitude_stiffness: f64,
    /// `k_Ω`, body-rate damping, 1/s (default 60).
    pub attitude_damping: f64,
}

impl Default for ControlGains {
    fn default() -> Self {
        ControlGains {
            position_stiffness: 9.0,
            position_damping: 6.0,
            cable_stiffness: 64.0,
            cable_damping: 16.0,
            attitude_stiffness: 900.0,
            attitude_damping: 60.0,
        }
    }
}

impl ControlGains {
    /// Checks that every gain is finite and positive.
    pub fn validate(&self) -> Result<(), DynamicsError> {
        let gains = [
            ("position_stiffness", self.position_stiffness),
            ("position_damping", self.position_damping),
            ("cable_stiffness", self.cable_stiffness),
            ("cable_damping", self.cable_damping),
            ("attitude_stiffness", self.attitude_stiffness),
            ("attitude_damping", self.attitude_damping),
        ];
        for (name, v) in gains {
            if !(v.is_finite() && v > 0.0) {
                return Err(DynamicsError::InvalidSetting {
                    what: format!("controller gain {name}"),
                    value: v,
                    expected: "must be finite and > 0".into(),
                });
            }
        }
        Ok(())
    }
}

/// What the controller asks for at one instant, with its intermediate commands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlCommand {
    /// Collective thrust `f = F_d · R e₃`, N (may be negative: the rotor
    /// allocation clamps it).
    pub thrust: f64,
    /// Body moments `M` (body frame), N·m.
    pub moments: [f64; 3],
    /// The commanded cable direction `q_c` (unit, quadrotor → payload).
    pub cable_direction: [f64; 3],
    /// The commanded thrust vector `F_d` (world frame), N.
    pub thrust_vector: [f64; 3],
    /// The commanded attitude `R_c` (body → world).
    pub attitude: Mat3<f64>,
}

/// The feed-forward of the cable and attitude loops from the flatness map of the
/// reference (zero rates at the reference's own hover attitude when the map is
/// undefined, e.g. a commanded free fall).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeedForward {
    /// `q_d`.
    pub cable_direction: [f64; 3],
    /// `q̇_d`, 1/s.
    pub cable_direction_rate: [f64; 3],
    /// `q̈_d`, 1/s².
    pub cable_direction_acceleration: [f64; 3],
    /// `Ω_d` (body frame), rad/s.
    pub body_rates: [f64; 3],
    /// `Ω̇_d` (body frame), rad/s².
    pub body_angular_acceleration: [f64; 3],
}

impl FeedForward {
    /// From the flatness map's state, or (without one) zero rates about the
    /// cable direction `fallback_q`.
    pub fn new(state: Option<&FlatState>, fallback_q: [f64; 3]) -> Self {
        match state {
            Some(s) => FeedForward {
                cable_direction: s.cable_direction,
                cable_direction_rate: s.cable_direction_rate,
                cable_direction_acceleration: s.cable_direction_acceleration,
                body_rates: s.body_rates,
                body_angular_acceleration: s.body_angular_acceleration,
            },
            None => FeedForward {
                cable_direction: fallback_q,
                cable_direction_rate: [0.0; 3],
                cable_direction_acceleration: [0.0; 3],
                body_rates: [0.0; 3],
                body_angular_acceleration: [0.0; 3],
            },
        }
    }
}

/// Below this norm (N) a commanded force has no direction: the controller keeps
/// the current cable direction or thrust axis.
const DIRECTION_TOLERANCE: f64 = 1e-9;

/// The geometric controller (module docs) at the measured state `x`, for the
/// reference payload position, velocity and acceleration in `reference` and the
/// feed-forward `ff`, with the controller's model `params` (masses, cable,
/// inertia) and `gains`. Yaw is held at 0.
pub fn geometric_control(
    params: &RobotParams,
    gains: &ControlGains,
    x: &FullState<f64>,
    reference: &FlatOutput,
    ff: &FeedForward,
) -> ControlCommand {
    let (mq, l, g) = (params.quad_mass, params.cable_length, params.gravity);
    let m = params.total_mass();
    // 1. Payload position loop.
    let e_x = vec3::sub(&x.payload_position, &reference.position);
    let e_v = vec3::sub(&x.payload_velocity, &reference.velocity);
    let acc: [f64; 3] = std::array::from_fn(|k| {
        reference.acceleration[k] + if k == 2 { g } else { 0.0 }
            - gains.position_stiffness * e_x[k]
            - gains.position_damping * e_v[k]
    });
    let big_a = vec3::scale(&acc, m);
    let q = x.cable_direction;
    let qd = x.cable_direction_rate;
    let an = vec3::norm(&big_a);
    let q_c = if an > DIRECTION_TOLERANCE {
        vec3::scale(&big_a, -1.0 / an)
    } else {
        q
    };
    // 2. Cable direction loop on S².
    let e_q = vec3::cross(&q_c, &q);
    let omega = vec3::cross(&q, &qd);
    let omega_d = vec3::cross(&ff.cable_direction, &ff.cable_direction_rate);
    let omega_d_dot = vec3::cross(&ff.cable_direction, &ff.cable_direction_acceleration);
    let e_w = vec3::add(&omega, &vec3::cross(&q, &vec3::cross(&q, &omega_d)));
    let raw: [f64; 3] = std::array::from_fn(|k| {
        -gains.cable_stiffness * e_q[k] - gains.cable_damping * e_w[k] + omega_d_dot[k]
    });
    let raw_perp = vec3::sub(&raw, &vec3::scale(&q, vec3::dot(&q, &raw)));
    let w_dot_c = vec3::sub(&raw_perp, &vec3::scale(&qd, vec3::dot(&q, &omega_d)));
    let along = vec3::dot(&q, &big_a) + mq * l * vec3::dot(&qd, &qd);
    let f_d = vec3::add(
        &vec3::scale(&q, along),
        &vec3::scale(&vec3::cross(&q, &w_dot_c), mq * l),
    );
    // 3. Attitude loop on SO(3).
    let r = &x.attitude;
    let b3 = vec3::column(r, 2);
    let fn_ = vec3::norm(&f_d);
    let b3_c = if fn_ > DIRECTION_TOLERANCE {
        vec3::scale(&f_d, 1.0 / fn_)
    } else {
        b3
    };
    let mut r_c = attitude_from_thrust_axis(&b3_c, reference.yaw);
    if r_c.iter().flatten().any(|v| !v.is_finite()) {
        // b₃c along the yaw axis b₂d: keep the current heading instead.
        r_c = *r;
    }
    let thrust = vec3::dot(&f_d, &b3);
    let rt_rc = vec3::mat_mul(&vec3::transpose(r), &r_c);
    let rct_r = vec3::transpose(&rt_rc);
    let e_r = [
        0.5 * (rct_r[2][1] - rt_rc[2][1]),
        0.5 * (rct_r[0][2] - rt_rc[0][2]),
        0.5 * (rct_r[1][0] - rt_rc[1][0]),
    ];
    let om = x.body_rates;
    let om_c = vec3::mat_vec(&rt_rc, &ff.body_rates);
    let om_c_dot = vec3::mat_vec(&rt_rc, &ff.body_angular_acceleration);
    let e_om = vec3::sub(&om, &om_c);
    let jv = params.inertia;
    let j_om = [jv[0] * om[0], jv[1] * om[1], jv[2] * om[2]];
    let gyro = vec3::cross(&om, &j_om);
    let om_x_omc = vec3::cross(&om, &om_c);
    let moments: [f64; 3] = std::array::from_fn(|k| {
        jv[k]
            * (-gains.attitude_stiffness * e_r[k] - gains.attitude_damping * e_om[k] - om_x_omc[k]
                + om_c_dot[k])
            + gyro[k]
    });
    ControlCommand {
        thrust,
        moments,
        cable_direction: q_c,
        thrust_vector: f_d,
        attitude: r_c,
    }
}

/// The rotor allocation of an X quadrotor: rotors `i = 0..4` at body
/// `(x_i, y_i) = a (±1, ±1)`, `a = d/√2` (`d` the arm length), in the order
/// front-left `(a, a)`, rear-left `(−a, a)`, rear-right `(−a, −a)`,
/// front-right `(a, −a)`, turning alternately so that rotor `i` adds the yaw
/// moment `s_i c_τ f_i` with `s = (+1, −1, +1, −1)`. Thrust and moments:
///
/// `f = Σ f_i`, `M₁ = Σ y_i f_i`, `M₂ = −Σ x_i f_i`, `M₃ = Σ s_i c_τ f_i`.
///
/// The four rows are orthogonal, so the inverse is the transpose scaled by the
/// rows' squared norms `(4, 4a², 4a², 4c_τ²)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorAllocation {
    /// The 4 × 4 map from rotor thrusts to `(f, M₁, M₂, M₃)`.
    pub matrix: [[f64; 4]; 4],
    /// Smallest rotor thrust, N.
    pub thrust_min: f64,
    /// Largest rotor thrust, N.
    pub thrust_max: f64,
}

/// The rotor thrusts of one command after the limits, and which were clamped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SaturatedInput {
    /// Rotor thrusts after clamping to the limits, N.
    pub rotor_thrusts: [f64; 4],
    /// The thrust actually produced, `Σ f_i`, N.
    pub thrust: f64,
    /// The moments actually produced (body frame), N·m.
    pub moments: [f64; 3],
    /// Whether any rotor was at a limit.
    pub saturated: bool,
}

impl RotorAllocation {
    /// The allocation of the robot's rotors ([`RobotParams`] rotor data).
    pub fn new(params: &RobotParams) -> Self {
        let a = params.arm_length / std::f64::consts::SQRT_2;
        let c = params.rotor_torque_coefficient;
        let xs = [a, -a, -a, a];
        let ys = [a, a, -a, -a];
        let s = [1.0, -1.0, 1.0, -1.0];
        RotorAllocation {
            matrix: [
                [1.0; 4],
                ys,
                std::array::from_fn(|i| -xs[i]),
                std::array::from_fn(|i| s[i] * c),
            ],
            thrust_min: params.rotor_thrust_min,
            thrust_max: params.rotor_thrust_max,
        }
    }

    /// `(f, M)` of rotor thrusts.
    pub fn wrench(&self, rotors: &[f64; 4]) -> (f64, [f64; 3]) {
        let w: [f64; 4] =
            std::array::from_fn(|k| (0..4).map(|i| self.matrix[k][i] * rotors[i]).sum());
        (w[0], [w[1], w[2], w[3]])
    }

    /// The rotor thrusts that produce `(f, M)` exactly (no limits), N.
    pub fn rotors(&self, thrust: f64, moments: &[f64; 3]) -> [f64; 4] {
        let w = [thrust, moments[0], moments[1], moments[2]];
        let norms: [f64; 4] =
            std::array::from_fn(|k| self.matrix[k].iter().map(|v| v * v).sum::<f64>());
        std::array::from_fn(|i| (0..4).map(|k| self.matrix[k][i] * w[k] / norms[k]).sum())
    }

    /// The command after the rotor limits, keeping what matters most for
    /// flight: the collective thrust is clamped to `[4 f_min, 4 f_max]` (a NaN
    /// command gives `4 f_min`), then the roll–pitch moments are scaled down
    /// (direction kept) until every rotor is within its limits, then the yaw
    /// moment with the headroom left. `saturated` reports any reduction.
    pub fn saturate(&self, thrust: f64, moments: &[f64; 3]) -> SaturatedInput {
        let (lo, hi) = (self.thrust_min, self.thrust_max);
        let clean = |v: f64| if v.is_finite() { v } else { 0.0 };
        let mut saturated = !(thrust.is_finite() && moments.iter().all(|m| m.is_finite()));
        let wanted = if thrust.is_finite() { thrust } else { 4.0 * lo };
        let collective = wanted.clamp(4.0 * lo, 4.0 * hi);
        // A tiny guard so that a command exactly at a limit is not "saturated".
        saturated |= (collective - wanted).abs() > 1e-12;
        let base = [collective / 4.0; 4];
        let roll_pitch = self.rotors(0.0, &[clean(moments[0]), clean(moments[1]), 0.0]);
        let yaw = self.rotors(0.0, &[0.0, 0.0, clean(moments[2])]);
        // Largest λ ∈ [0, 1] with lo ≤ start_i + λ d_i ≤ hi for every rotor.
        let fit = |start: &[f64; 4], d: &[f64; 4]| -> f64 {
            let mut lambda: f64 = 1.0;
            for i in 0..4 {
                if d[i] > 1e-15 {
                    lambda = lambda.min((hi - start[i]) / d[i]);
                } else if d[i] < -1e-15 {
                    lambda = lambda.min((lo - start[i]) / d[i]);
                }
            }
            lambda.clamp(0.0, 1.0)
        };
        let l_rp = fit(&base, &roll_pitch);
        let mid: [f64; 4] = std::array::from_fn(|i| base[i] + l_rp * roll_pitch[i]);
        let l_y = fit(&mid, &yaw);
        saturated |= l_rp < 1.0 - 1e-12 || l_y < 1.0 - 1e-12;
        let rotor_thrusts: [f64; 4] =
            std::array::from_fn(|i| (mid[i] + l_y * yaw[i]).clamp(lo, hi));
        let (thrust, moments) = self.wrench(&rotor_thrusts);
        SaturatedInput {
            rotor_thrusts,
            thrust,
            moments,
            saturated,
        }
    }
}

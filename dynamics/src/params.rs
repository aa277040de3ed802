//! Robot parameters, with the PolyFly paper's platform as the default.

use crate::error::DynamicsError;

/// Standard gravity used by the authors' code, m/s².
pub const GRAVITY: f64 = 9.81;

/// The authors' regulariser in the cable frame, `s = √(q_y² + q_z² + ε)`.
pub const CABLE_FRAME_EPS: f64 = 1e-5;

/// Physical and geometric parameters of the quadrotor–cable–payload system.
///
/// Defaults: the PolyFly authors' `base.yaml` (formulation §3): quadrotor
/// 0.715 kg, payload 0.163 kg, cable 0.567 m, payload cube 0.1 m, quadrotor box
/// 0.2 × 0.2 × 0.1 m, cable box 0.02 × 0.02 × L, g = 9.81 m/s². The inertia is
/// not in the authors' code (their optimiser never uses it); the default is a
/// typical value for a 0.7 kg quadrotor, used only by the full model.
///
/// The rotor data (used only by the closed-loop simulator, [`mod@crate::simulate`]):
/// per-rotor thrust limits 0.2–5.5 N (the authors' NMPC, safety-replanning-tracking
/// §3); arm length 0.125 m and torque coefficient 0.013 m are typical values for
/// a quadrotor of this size (not from the authors), for the X layout of
/// [`crate::control::RotorAllocation`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotParams {
    /// Quadrotor mass `m_Q`, kg.
    pub quad_mass: f64,
    /// Payload mass `m_L`, kg.
    pub payload_mass: f64,
    /// Cable length `L`, m: payload centre to the bottom face of the quadrotor box.
    pub cable_length: f64,
    /// Quadrotor box half extents (body x, y, z), m.
    pub quad_half_extents: [f64; 3],
    /// Payload box half extents (world-aligned), m.
    pub payload_half_extents: [f64; 3],
    /// Half width of the square cable box, m (the box is 2w × 2w × L).
    pub cable_half_width: f64,
    /// Gravity magnitude `g` (along −z), m/s².
    pub gravity: f64,
    /// Quadrotor inertia `J` (body frame, diagonal), kg·m².
    pub inertia: [f64; 3],
    /// Smallest thrust of one rotor, N (≥ 0).
    pub rotor_thrust_min: f64,
    /// Largest thrust of one rotor, N (> `rotor_thrust_min`).
    pub rotor_thrust_max: f64,
    /// Distance from the body centre to each rotor axis, m (X layout: the rotors
    /// sit on the body diagonals at ±45°, ±135° from body x).
    pub arm_length: f64,
    /// Yaw moment per newton of rotor thrust, `c_τ`, m (N·m per N).
    pub rotor_torque_coefficient: f64,
}

impl Default for RobotParams {
    fn default() -> Self {
        RobotParams {
            quad_mass: 0.715,
            payload_mass: 0.163,
            cable_length: 0.567,
            quad_half_extents: [0.1, 0.1, 0.05],
            payload_half_extents: [0.05, 0.05, 0.05],
            cable_half_width: 0.01,
            gravity: GRAVITY,
            inertia: [2.5e-3, 2.5e-3, 4.5e-3],
            rotor_thrust_min: 0.2,
            rotor_thrust_max: 5.5,
            arm_length: 0.125,
            rotor_torque_coefficient: 0.013,
        }
    }
}

impl RobotParams {
    /// Checks that every size, mass, the inertia and the rotor data are positive
    /// and finite (the smallest rotor thrust may be 0; the largest must exceed it).
    pub fn validate(&self) -> Result<(), DynamicsError> {
        if !(self.rotor_thrust_min.is_finite() && self.rotor_thrust_min >= 0.0) {
            return Err(DynamicsError::InvalidSetting {
                what: "robot parameter rotor_thrust_min".into(),
                value: self.rotor_thrust_min,
                expected: "must be finite and >= 0 N".into(),
            });
        }
        if !(self.rotor_thrust_max.is_finite() && self.rotor_thrust_max > self.rotor_thrust_min) {
            return Err(DynamicsError::InvalidSetting {
                what: "robot parameter rotor_thrust_max".into(),
                value: self.rotor_thrust_max,
                expected: format!(
                    "must be finite and above rotor_thrust_min = {} N",
                    self.rotor_thrust_min
                ),
            });
        }
        let mut checks: Vec<(String, f64)> = vec![
            ("arm_length".into(), self.arm_length),
            (
                "rotor_torque_coefficient".into(),
                self.rotor_torque_coefficient,
            ),
            ("quad_mass".into(), self.quad_mass),
            ("payload_mass".into(), self.payload_mass),
            ("cable_length".into(), self.cable_length),
            ("cable_half_width".into(), self.cable_half_width),
            ("gravity".into(), self.gravity),
        ];
        for k in 0..3 {
            checks.push((format!("quad_half_extents[{k}]"), self.quad_half_extents[k]));
            checks.push((
                format!("payload_half_extents[{k}]"),
                self.payload_half_extents[k],
            ));
            checks.push((format!("inertia[{k}]"), self.inertia[k]));
        }
        for (what, v) in checks {
            if !(v.is_finite() && v > 0.0) {
                return Err(DynamicsError::InvalidParameter { what, value: v });
            }
        }
        Ok(())
    }

    /// Total mass `m_Q + m_L`, kg.
    pub fn total_mass(&self) -> f64 {
        self.quad_mass + self.payload_mass
    }

    /// Half extents of the cable box `(w, w, L/2)`, m.
    pub fn cable_half_extents(&self) -> [f64; 3] {
        [
            self.cable_half_width,
            self.cable_half_width,
            0.5 * self.cable_length,
        ]
    }

    /// Distance from the payload centre to the quadrotor box centre along the
    /// cable, `L + h_z`, m.
    pub fn quad_center_offset(&self) -> f64 {
        self.cable_length + self.quad_half_extents[2]
    }
}

//! The quasi-static map used inside the planner (formulation §3.1): from the
//! payload position `p` and acceleration `a`, the cable direction, the
//! quadrotor position and yaw-0 attitude, and the poses of the three body
//! boxes (payload, cable, quadrotor); plus the single enclosing box of the
//! PolySingle baseline (formulation §3.3).
//!
//! With `A = a + g e₃` and `n = ‖A‖`: `q = −A/n` (unit, quadrotor → payload;
//! `(0, 0, −1)` at hover), thrust axis `b₃ = −q`.
//!
//! - Payload box: centre `p`, `R = I`.
//! - Cable box: centre `p − (L/2) q`; `R_c = [(e₁ − q_x q)/s, (q × e₁)/s, q]`
//!   with `s = √(q_y² + q_z² + 10⁻⁵)` (the authors' regularised frame; its z
//!   axis is along `q`, `R_c = diag(1, −1, −1)` at hover).
//! - Quadrotor box: centre `p − (L + h_z) q`; `R_Q = [b₁, b₂, b₃]` with
//!   `b₂d = e₂` (yaw 0), `b₁ = (b₂d × b₃)/‖b₂d × b₃‖`, `b₂ = b₃ × b₁`.
//!
//! Everything is generic over [`Scalar`]; [`body_pose_jets`] gives the
//! [`PoseJet`]s (value, first and second derivatives in `a`) for the fast OBCA
//! block of `polyfly_geometry`.

use polyfly_ad::{Dual2, Scalar};
use polyfly_geometry::vec3::{self, Mat3};
use polyfly_geometry::{body_box, Polytope, Pose, PoseJet};

use crate::error::DynamicsError;
use crate::params::{RobotParams, CABLE_FRAME_EPS};

/// Below this `‖a + g e₃‖` (m/s²) the cable direction is treated as undefined.
pub const FREE_FALL_TOLERANCE: f64 = 1e-6;

/// The three body parts, in the order used throughout (payload, cable, quadrotor).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BodyPart {
    /// The payload box (axis-aligned, centred on the payload).
    Payload,
    /// The cable box (along the cable, between payload centre and quadrotor).
    Cable,
    /// The quadrotor box (turns with the attitude).
    Quad,
}

impl BodyPart {
    /// All parts in the canonical order.
    pub const ALL: [BodyPart; 3] = [BodyPart::Payload, BodyPart::Cable, BodyPart::Quad];

    /// The part's box half extents in its body frame, m.
    pub fn half_extents(&self, params: &RobotParams) -> [f64; 3] {
        match self {
            BodyPart::Payload => params.payload_half_extents,
            BodyPart::Cable => params.cable_half_extents(),
            BodyPart::Quad => params.quad_half_extents,
        }
    }

    /// Whether the pose depends on the acceleration (`false` for the payload).
    pub fn depends_on_acceleration(&self) -> bool {
        !matches!(self, BodyPart::Payload)
    }

    /// A short name (`"payload"`, `"cable"`, `"quad"`).
    pub fn name(&self) -> &'static str {
        match self {
            BodyPart::Payload => "payload",
            BodyPart::Cable => "cable",
            BodyPart::Quad => "quad",
        }
    }
}

/// The body-frame box polytopes of the three parts (faces +z, −z, +x, −x, +y, −y).
pub fn body_shapes(params: &RobotParams) -> Result<[Polytope; 3], DynamicsError> {
    params.validate()?;
    Ok([
        body_box(BodyPart::Payload.half_extents(params))?,
        body_box(BodyPart::Cable.half_extents(params))?,
        body_box(BodyPart::Quad.half_extents(params))?,
    ])
}

/// The cable direction `q = −(a + g e₃)/‖a + g e₃‖` (unit, quadrotor → payload).
#[inline]
pub fn cable_direction<S: Scalar>(a: &[S; 3], gravity: f64) -> [S; 3] {
    let big_a = [a[0], a[1], a[2] + gravity];
    vec3::scale(&big_a, -vec3::norm(&big_a).recip())
}

/// The authors' cable-box frame for a cable direction `q` (z axis along `q`).
#[inline]
pub fn cable_rotation<S: Scalar>(q: &[S; 3]) -> Mat3<S> {
    let inv_s = (q[1] * q[1] + q[2] * q[2] + CABLE_FRAME_EPS).sqrt().recip();
    let c1 = [
        (S::cst(1.0) - q[0] * q[0]) * inv_s,
        -(q[0] * q[1]) * inv_s,
        -(q[0] * q[2]) * inv_s,
    ];
    // q × e₁ = (0, q_z, −q_y)
    let c2 = [S::cst(0.0), q[2] * inv_s, -q[1] * inv_s];
    vec3::from_columns(&c1, &c2, q)
}

/// The attitude `[b₁, b₂, b₃]` for a unit thrust axis `b₃` and yaw `ψ` (rad):
/// `b₂d = (−sin ψ, cos ψ, 0)`, `b₁ = (b₂d × b₃)/‖b₂d × b₃‖`, `b₂ = b₃ × b₁`.
#[inline]
pub fn attitude_from_thrust_axis<S: Scalar>(b3: &[S; 3], yaw: S) -> Mat3<S> {
    let (sy, cy) = (yaw.sin(), yaw.cos());
    let b2d = [-sy, cy, S::cst(0.0)];
    let b1 = vec3::normalize(&vec3::cross(&b2d, b3));
    let b2 = vec3::cross(b3, &b1);
    vec3::from_columns(&b1, &b2, b3)
}

/// The yaw-0 attitude for a unit thrust axis `b₃` (`b₂d = e₂`), the planner's case:
/// `b₁ = (b₃z, 0, −b₃x)/√(b₃x² + b₃z²)`.
#[inline]
pub fn attitude_yaw0<S: Scalar>(b3: &[S; 3]) -> Mat3<S> {
    let inv = (b3[2] * b3[2] + b3[0] * b3[0]).sqrt().recip();
    let b1 = [b3[2] * inv, S::cst(0.0), -b3[0] * inv];
    let b2 = vec3::cross(b3, &b1);
    vec3::from_columns(&b1, &b2, b3)
}

/// The quasi-static configuration of the quadrotor at one payload state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiStatic<S> {
    /// Cable direction `q` (unit, quadrotor → payload).
    pub cable_direction: [S; 3],
    /// Quadrotor centre of mass = quadrotor box centre `p − (L + h_z) q`, m.
    pub quad_position: [S; 3],
    /// Quadrotor attitude `R_Q` (yaw 0), body → world.
    pub quad_attitude: Mat3<S>,
    /// Quasi-static thrust `f = (m_Q + m_L) ‖a + g e₃‖`, N.
    pub thrust: S,
    /// Quasi-static cable tension `T = m_L ‖a + g e₃‖`, N.
    pub tension: S,
}

/// The quasi-static map at payload position `p` and acceleration `a`, generic.
pub fn quasi_static<S: Scalar>(params: &RobotParams, p: &[S; 3], a: &[S; 3]) -> QuasiStatic<S> {
    let big_a = [a[0], a[1], a[2] + params.gravity];
    let n = vec3::norm(&big_a);
    let b3 = vec3::scale(&big_a, n.recip());
    let q = vec3::neg(&b3);
    QuasiStatic {
        cable_direction: q,
        quad_position: vec3::add(p, &vec3::scale_f(&b3, params.quad_center_offset())),
        quad_attitude: attitude_yaw0(&b3),
        thrust: n * params.total_mass(),
        tension: n * params.payload_mass,
    }
}

/// The checked `f64` quasi-static map: errors on non-finite input, free fall
/// or the yaw-0 attitude singularity.
pub fn quasi_static_checked(
    params: &RobotParams,
    p: &[f64; 3],
    a: &[f64; 3],
) -> Result<QuasiStatic<f64>, DynamicsError> {
    check_inputs(p, a, params)?;
    Ok(quasi_static(params, p, a))
}

/// The poses of the three body boxes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPoses<S> {
    /// Payload box pose (`R = I`).
    pub payload: Pose<S>,
    /// Cable box pose.
    pub cable: Pose<S>,
    /// Quadrotor box pose.
    pub quad: Pose<S>,
}

impl<S: Scalar> BodyPoses<S> {
    /// The pose of one part.
    pub fn get(&self, part: BodyPart) -> &Pose<S> {
        match part {
            BodyPart::Payload => &self.payload,
            BodyPart::Cable => &self.cable,
            BodyPart::Quad => &self.quad,
        }
    }
}

/// The poses of the three boxes at payload position `p` and acceleration `a`
/// (see the module docs), generic.
pub fn body_poses<S: Scalar>(params: &RobotParams, p: &[S; 3], a: &[S; 3]) -> BodyPoses<S> {
    let q = cable_direction(a, params.gravity);
    let b3 = vec3::neg(&q);
    BodyPoses {
        payload: Pose {
            rotation: vec3::identity(),
            translation: *p,
        },
        cable: Pose {
            rotation: cable_rotation(&q),
            translation: vec3::add(p, &vec3::scale_f(&b3, 0.5 * params.cable_length)),
        },
        quad: Pose {
            rotation: attitude_yaw0(&b3),
            translation: vec3::add(p, &vec3::scale_f(&b3, params.quad_center_offset())),
        },
    }
}

/// The checked `f64` body poses (errors as [`quasi_static_checked`]).
pub fn body_poses_checked(
    params: &RobotParams,
    p: &[f64; 3],
    a: &[f64; 3],
) -> Result<BodyPoses<f64>, DynamicsError> {
    check_inputs(p, a, params)?;
    Ok(body_poses(params, p, a))
}

/// The [`PoseJet`]s of the three parts (payload, cable, quadrotor) at `(p, a)`:
/// value and first and second derivatives with respect to `a` (one
/// [`Dual2<3>`] pass), with `∂t/∂p = I`. The payload's jet has no `a`
/// dependence. Computed once per knot and shared by all obstacles.
pub fn body_pose_jets(
    params: &RobotParams,
    p: &[f64; 3],
    a: &[f64; 3],
) -> Result<[PoseJet; 3], DynamicsError> {
    check_inputs(p, a, params)?;
    let ad = Dual2::<3>::variables(*a);
    let zero = [Dual2::<3>::cst(0.0); 3];
    let poses = body_poses(params, &zero, &ad);
    Ok([
        PoseJet::constant(&Pose {
            rotation: vec3::identity(),
            translation: *p,
        }),
        PoseJet::from_dual_pose(p, &poses.cable),
        PoseJet::from_dual_pose(p, &poses.quad),
    ])
}

/// The single box of the PolySingle baseline, in the quadrotor body frame
/// (`R_Q`), after the authors' older `QuadrotorZeng` class (formulation §3.3):
/// x, y half widths of the quadrotor box, and body z from
/// `−(h_z + L + e)` to `+h_z` around the quadrotor centre, where `e` is how far
/// the box reaches below the payload centre along the cable (the authors used
/// `e = r_p/2`, half the payload half-extent, see [`authors_single_box_reach`]).
///
/// Returns the half extents and the (generic) pose of its centre.
pub fn single_box<S: Scalar>(
    params: &RobotParams,
    reach_below_payload: f64,
    p: &[S; 3],
    a: &[S; 3],
) -> ([f64; 3], Pose<S>) {
    let hz = params.quad_half_extents[2];
    let l = params.cable_length;
    let e = reach_below_payload;
    let q = cable_direction(a, params.gravity);
    let b3 = vec3::neg(&q);
    let half = [
        params.quad_half_extents[0],
        params.quad_half_extents[1],
        0.5 * (2.0 * hz + l + e),
    ];
    let along = 0.5 * (l - e) + hz;
    (
        half,
        Pose {
            rotation: attitude_yaw0(&b3),
            translation: vec3::add(p, &vec3::scale_f(&b3, along)),
        },
    )
}

/// The authors' reach of the single box below the payload centre, `r_p / 2`
/// with `r_p` the payload half extent along z.
pub fn authors_single_box_reach(params: &RobotParams) -> f64 {
    0.5 * params.payload_half_extents[2]
}

/// The [`PoseJet`] of the single box (see [`single_box`]) and its half extents.
pub fn single_box_jet(
    params: &RobotParams,
    reach_below_payload: f64,
    p: &[f64; 3],
    a: &[f64; 3],
) -> Result<([f64; 3], PoseJet), DynamicsError> {
    check_inputs(p, a, params)?;
    if !(reach_below_payload.is_finite() && reach_below_payload > -params.cable_length) {
        return Err(DynamicsError::InvalidParameter {
            what: "single-box reach below the payload".into(),
            value: reach_below_payload,
        });
    }
    let ad = Dual2::<3>::variables(*a);
    let zero = [Dual2::<3>::cst(0.0); 3];
    let (half, pose) = single_box(params, reach_below_payload, &zero, &ad);
    Ok((half, PoseJet::from_dual_pose(p, &pose)))
}

fn check_inputs(p: &[f64; 3], a: &[f64; 3], params: &RobotParams) -> Result<(), DynamicsError> {
    params.validate()?;
    if p.iter().any(|x| !x.is_finite()) {
        return Err(DynamicsError::NonFinite {
            what: "payload position".into(),
        });
    }
    if a.iter().any(|x| !x.is_finite()) {
        return Err(DynamicsError::NonFinite {
            what: "payload acceleration".into(),
        });
    }
    let big_a = [a[0], a[1], a[2] + params.gravity];
    let n = vec3::norm(&big_a);
    if n < FREE_FALL_TOLERANCE {
        return Err(DynamicsError::FreeFall { norm: n });
    }
    let m = (big_a[0] * big_a[0] + big_a[2] * big_a[2]).sqrt() / n;
    if m < 1e-9 {
        return Err(DynamicsError::AttitudeSingular { norm: m });
    }
    Ok(())
}

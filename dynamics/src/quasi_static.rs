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
//! Everything is generic over [`Scalar`]: with `Dual2` inputs the same code
//! gives the pose jets of the planner's OBCA blocks.

use polyfly_ad::Scalar;
use polyfly_geometry::vec3::{self, Mat3};
use polyfly_geometry::Pose;

use crate::error::DynamicsError;
use crate::params::{RobotParams, CABLE_FRAME_EPS};

/// Below this `‖a + g e₃‖` (m/s²) the cable direction is treated as undefined.
pub const FREE_FALL_TOLERANCE: f64 = 1e-6;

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

/// The cable direction and the two rotations of the quasi-static map at one
/// acceleration, generic over the scalar.
#[derive(Clone, Copy, Debug)]
pub struct PoseMap<S> {
    /// Unit vector from the quadrotor to the payload, `q = −(a + g e₃)/‖a + g e₃‖`.
    pub q: [S; 3],
    /// Cable frame `R_c(q)` (row-major; z axis along `q`).
    pub cable: Mat3<S>,
    /// Quadrotor attitude `R_Q`, yaw 0 (row-major; `b₃ = −q`).
    pub quad: Mat3<S>,
}

/// `(q, R_c, R_Q)` at payload acceleration `a` (m/s², world frame), gravity `g`
/// along −z.
#[inline]
pub fn pose_map<S: Scalar>(a: &[S; 3], gravity: f64) -> PoseMap<S> {
    let q = cable_direction(a, gravity);
    let b3 = vec3::neg(&q);
    PoseMap {
        q,
        cable: cable_rotation(&q),
        quad: attitude_yaw0(&b3),
    }
}

/// How the body frame of a robot part turns with the payload acceleration `a`
/// (the quasi-static attitude, yaw 0).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BodyRotation {
    /// Axis-aligned (`R = I`): the payload box, and the quadrotor box of the
    /// orientation-agnostic ablation.
    Identity,
    /// The cable frame `R_c(a)`: columns `[(e₁ − q_x q)/s, (q × e₁)/s, q]`,
    /// `s = √(q_y² + q_z² + 10⁻⁵)`; its z axis is the cable direction `q`.
    Cable,
    /// The quadrotor attitude `R_Q(a) = [b₁, b₂, b₃]` with `b₃ = −q`, yaw 0.
    Quad,
}

impl BodyRotation {
    /// The rotation of this kind in a [`PoseMap`].
    #[inline]
    pub fn of<S: Scalar>(self, map: &PoseMap<S>) -> Mat3<S> {
        match self {
            BodyRotation::Identity => vec3::identity(),
            BodyRotation::Cable => map.cable,
            BodyRotation::Quad => map.quad,
        }
    }
}

/// One robot part: a box in its body frame, centred on the cable line. The one
/// body-part type of the project: the planner's collision rows, the clearance
/// report and the outputs all pose parts through it.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyPart {
    /// Name for logs and reports (`"payload"`, `"cable"`, `"quad"`, `"single"`).
    pub name: String,
    /// Half sizes of the box along the body x, y, z axes, m.
    pub half_extents: [f64; 3],
    /// Signed distance of the box centre from the payload centre along the
    /// cable direction `q` (quadrotor → payload), m: the centre is
    /// `p + offset · q`, so the quadrotor box has `offset = −(L + h_z)`.
    pub offset_along_cable: f64,
    /// How the box turns with the acceleration.
    pub rotation: BodyRotation,
}

impl BodyPart {
    /// Whether the pose depends on the acceleration at all.
    pub fn depends_on_acceleration(&self) -> bool {
        self.offset_along_cable != 0.0 || self.rotation != BodyRotation::Identity
    }

    /// The box pose `(centre p + offset·q, R)` from a [`PoseMap`] at payload position `p`.
    #[inline]
    pub fn pose_from_map<S: Scalar>(&self, p: &[S; 3], map: &PoseMap<S>) -> Pose<S> {
        Pose {
            rotation: self.rotation.of(map),
            translation: vec3::add(p, &vec3::scale_f(&map.q, self.offset_along_cable)),
        }
    }

    /// The box pose at payload position `p` and acceleration `a`, generic (the
    /// NLP's map: the cable frame carries the authors' 10⁻⁵ regulariser).
    #[inline]
    pub fn pose<S: Scalar>(&self, p: &[S; 3], a: &[S; 3], gravity: f64) -> Pose<S> {
        self.pose_from_map(p, &pose_map(a, gravity))
    }

    /// The pose with an exactly orthonormal rotation ([`orthonormalized`]), for
    /// exact geometry (distances, audits, the clearance certificate), generic.
    pub fn pose_exact<S: Scalar>(&self, p: &[S; 3], a: &[S; 3], gravity: f64) -> Pose<S> {
        let mut pose = self.pose(p, a, gravity);
        if self.rotation == BodyRotation::Cable {
            pose.rotation = orthonormalized(&pose.rotation);
        }
        pose
    }
}

/// The true robot: payload (axis-aligned), cable (cable frame) and quadrotor
/// (attitude `R_Q`) boxes, in this order.
pub fn true_parts(params: &RobotParams) -> Vec<BodyPart> {
    let l = params.cable_length;
    vec![
        BodyPart {
            name: "payload".into(),
            half_extents: params.payload_half_extents,
            offset_along_cable: 0.0,
            rotation: BodyRotation::Identity,
        },
        BodyPart {
            name: "cable".into(),
            half_extents: params.cable_half_extents(),
            offset_along_cable: -l / 2.0,
            rotation: BodyRotation::Cable,
        },
        BodyPart {
            name: "quad".into(),
            half_extents: params.quad_half_extents,
            offset_along_cable: -params.quad_center_offset(),
            rotation: BodyRotation::Quad,
        },
    ]
}

/// The PolySingle box (formulation §3.3) in the cable frame (z along the
/// cable): from the payload's far face (`+h_p` along `q`) to the quadrotor's
/// top face (`−(L + 2h_q)` along `q`), as wide as the wider of the quadrotor
/// and payload boxes.
pub fn single_box(params: &RobotParams) -> BodyPart {
    let l = params.cable_length;
    let hp = params.payload_half_extents;
    let hq = params.quad_half_extents;
    let near = hp[2];
    let far = -(l + 2.0 * hq[2]);
    BodyPart {
        name: "single".into(),
        half_extents: [hq[0].max(hp[0]), hq[1].max(hp[1]), (near - far) / 2.0],
        offset_along_cable: (near + far) / 2.0,
        rotation: BodyRotation::Cable,
    }
}

/// The proper rotation nearest in spirit to `r` (Gram–Schmidt from the third
/// column, then the first): the cable frame carries the authors' `+10⁻⁵` under
/// its square root and is orthonormal only to about 10⁻⁵; exact geometry
/// (distances, audits) uses this cleaned frame.
pub fn orthonormalized<S: Scalar>(r: &Mat3<S>) -> Mat3<S> {
    let z = vec3::normalize(&vec3::column(r, 2));
    let x0 = vec3::column(r, 0);
    let x = vec3::normalize(&vec3::sub(&x0, &vec3::scale(&z, vec3::dot(&x0, &z))));
    let y = vec3::cross(&z, &x);
    vec3::from_columns(&x, &y, &z)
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

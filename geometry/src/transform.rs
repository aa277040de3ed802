//! Rigid transforms (rotation + translation) and the generic [`Pose`].

use polyfly_ad::Scalar;

use crate::error::GeometryError;
use crate::vec3::{self, Mat3};

/// Tolerance on `‖RᵀR − I‖_max` and `|det R − 1|` for a matrix to count as a
/// rotation.
pub const ROTATION_TOLERANCE: f64 = 1e-9;

/// A pose generic over the scalar type: `y_world = rotation · y_body + translation`.
///
/// This is the form that enters the NLP (the entries may be dual numbers). No
/// checks are made; use [`RigidTransform`] for validated `f64` transforms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose<S> {
    /// Rotation body → world (row-major; columns are the body axes in world).
    pub rotation: Mat3<S>,
    /// Position of the body origin in the world frame, metres.
    pub translation: [S; 3],
}

impl<S: Scalar> Pose<S> {
    /// The identity pose.
    pub fn identity() -> Self {
        Pose {
            rotation: vec3::identity(),
            translation: [S::cst(0.0); 3],
        }
    }

    /// Maps a body-frame point to the world frame.
    pub fn apply(&self, y_body: &[S; 3]) -> [S; 3] {
        vec3::add(&vec3::mat_vec(&self.rotation, y_body), &self.translation)
    }

    /// The value part (an `f64` pose).
    pub fn re(&self) -> Pose<f64> {
        Pose {
            rotation: vec3::re33(&self.rotation),
            translation: vec3::re3(&self.translation),
        }
    }
}

/// A validated rigid transform in `f64`: `y_world = R · y_body + t`, with `R`
/// orthonormal and `det R = +1` (within [`ROTATION_TOLERANCE`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidTransform {
    rotation: Mat3<f64>,
    translation: [f64; 3],
}

impl Default for RigidTransform {
    fn default() -> Self {
        Self::identity()
    }
}

impl RigidTransform {
    /// The identity transform.
    pub fn identity() -> Self {
        RigidTransform {
            rotation: vec3::identity(),
            translation: [0.0; 3],
        }
    }

    /// A transform from a rotation (checked) and a translation (checked finite).
    pub fn new(rotation: Mat3<f64>, translation: [f64; 3]) -> Result<Self, GeometryError> {
        check_rotation(&rotation)?;
        check_finite3(&translation, "translation")?;
        Ok(RigidTransform {
            rotation,
            translation,
        })
    }

    /// A transform whose rotation the caller guarantees (crate-internal).
    pub(crate) fn new_unchecked(rotation: Mat3<f64>, translation: [f64; 3]) -> Self {
        RigidTransform {
            rotation,
            translation,
        }
    }

    /// A pure translation.
    pub fn from_translation(translation: [f64; 3]) -> Result<Self, GeometryError> {
        Self::new(vec3::identity(), translation)
    }

    /// From roll, pitch, yaw in radians about the fixed world axes x, y, z
    /// (`R = Rz(yaw) Ry(pitch) Rx(roll)`) and a translation.
    pub fn from_rpy(rpy: [f64; 3], translation: [f64; 3]) -> Result<Self, GeometryError> {
        check_finite3(&rpy, "roll-pitch-yaw angles")?;
        Self::new(vec3::rpy(rpy[0], rpy[1], rpy[2]), translation)
    }

    /// From a rotation axis (any non-zero length), an angle in radians and a
    /// translation.
    pub fn from_axis_angle(
        axis: [f64; 3],
        angle: f64,
        translation: [f64; 3],
    ) -> Result<Self, GeometryError> {
        check_finite3(&axis, "rotation axis")?;
        if !angle.is_finite() {
            return Err(GeometryError::NonFinite {
                what: "rotation angle".into(),
            });
        }
        let n = vec3::norm(&axis);
        if n < 1e-12 {
            return Err(GeometryError::NonPositive {
                what: "rotation axis length".into(),
                value: n,
            });
        }
        Self::new(
            vec3::axis_angle(&vec3::scale(&axis, 1.0 / n), angle),
            translation,
        )
    }

    /// The rotation (body → world).
    pub fn rotation(&self) -> &Mat3<f64> {
        &self.rotation
    }

    /// The translation, metres.
    pub fn translation(&self) -> &[f64; 3] {
        &self.translation
    }

    /// Maps a point: `R y + t`.
    pub fn apply(&self, y: &[f64; 3]) -> [f64; 3] {
        vec3::add(&vec3::mat_vec(&self.rotation, y), &self.translation)
    }

    /// Maps a direction: `R d`.
    pub fn apply_vector(&self, d: &[f64; 3]) -> [f64; 3] {
        vec3::mat_vec(&self.rotation, d)
    }

    /// The inverse transform `y ↦ Rᵀ (y − t)`.
    pub fn inverse(&self) -> Self {
        let rt = vec3::transpose(&self.rotation);
        RigidTransform {
            translation: vec3::neg(&vec3::mat_vec(&rt, &self.translation)),
            rotation: rt,
        }
    }

    /// The composition `self ∘ other` (apply `other` first).
    pub fn compose(&self, other: &RigidTransform) -> Self {
        RigidTransform {
            rotation: vec3::mat_mul(&self.rotation, &other.rotation),
            translation: self.apply(&other.translation),
        }
    }

    /// As a generic [`Pose`] with constant entries.
    pub fn to_pose<S: Scalar>(&self) -> Pose<S> {
        Pose {
            rotation: [
                vec3::cst3(&self.rotation[0]),
                vec3::cst3(&self.rotation[1]),
                vec3::cst3(&self.rotation[2]),
            ],
            translation: vec3::cst3(&self.translation),
        }
    }
}

impl TryFrom<Pose<f64>> for RigidTransform {
    type Error = GeometryError;
    fn try_from(p: Pose<f64>) -> Result<Self, GeometryError> {
        RigidTransform::new(p.rotation, p.translation)
    }
}

/// Checks that `r` is finite, orthonormal and right-handed.
pub fn check_rotation(r: &Mat3<f64>) -> Result<(), GeometryError> {
    for (i, row) in r.iter().enumerate() {
        if row.iter().any(|x| !x.is_finite()) {
            return Err(GeometryError::NonFinite {
                what: format!("row {i} of the rotation matrix"),
            });
        }
    }
    let rtr = vec3::mat_mul(&vec3::transpose(r), r);
    let mut dev = 0.0f64;
    for (i, row) in rtr.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            let target = if i == j { 1.0 } else { 0.0 };
            dev = dev.max((x - target).abs());
        }
    }
    if dev > ROTATION_TOLERANCE {
        return Err(GeometryError::NotARotation {
            reason: format!("max |RᵀR − I| = {dev:e}"),
        });
    }
    let d = vec3::det(r);
    if (d - 1.0).abs() > ROTATION_TOLERANCE {
        return Err(GeometryError::NotARotation {
            reason: format!("det R = {d} (a reflection?)"),
        });
    }
    Ok(())
}

/// Checks that every entry of a 3-vector is finite.
pub(crate) fn check_finite3(v: &[f64; 3], what: &str) -> Result<(), GeometryError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(GeometryError::NonFinite { what: what.into() })
    }
}

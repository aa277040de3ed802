//! Oriented boxes and their H-representations (fixed face order
//! **+z, −z, +x, −x, +y, −y**, as in the PolyFly authors' code).

use polyfly_ad::Scalar;

use crate::error::GeometryError;
use crate::polytope::Polytope;
use crate::transform::{check_finite3, check_rotation, Pose, RigidTransform};
use crate::vec3::{self, Mat3};

/// The body-frame face normals of a box, in the order +z, −z, +x, −x, +y, −y.
pub const BOX_FACE_NORMALS: [[f64; 3]; 6] = [
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
];

/// The body-frame axis (0 = x, 1 = y, 2 = z) of each face in [`BOX_FACE_NORMALS`].
pub const BOX_FACE_AXES: [usize; 6] = [2, 2, 0, 0, 1, 1];

/// The body-frame offsets `b_B` of a centred box with half extents `h`
/// (so that the box is `{y : A_B y ≤ b_B}` with `A_B` = [`BOX_FACE_NORMALS`]).
pub fn box_offsets(half_extents: &[f64; 3]) -> [f64; 6] {
    let h = half_extents;
    [h[2], h[2], h[0], h[0], h[1], h[1]]
}

/// The world-frame H-representation `(A, b)` of a centred box with half
/// extents `h` placed at `pose`: `A = A_B Rᵀ` (row `i` is `R n_i`) and
/// `b = b_B + A_B Rᵀ t`, rows in the order +z, −z, +x, −x, +y, −y. Generic over
/// the scalar type, so the pose may carry derivatives.
pub fn box_h_rep_posed<S: Scalar>(
    half_extents: &[f64; 3],
    pose: &Pose<S>,
) -> ([[S; 3]; 6], [S; 6]) {
    let bb = box_offsets(half_extents);
    let mut a = [[S::cst(0.0); 3]; 6];
    let mut b = [S::cst(0.0); 6];
    for i in 0..6 {
        let axis = BOX_FACE_AXES[i];
        let sign = BOX_FACE_NORMALS[i][axis];
        let col = vec3::column(&pose.rotation, axis);
        a[i] = vec3::scale_f(&col, sign);
        b[i] = vec3::dot(&a[i], &pose.translation) + bb[i];
    }
    (a, b)
}

/// The vertex sign patterns of a box, vertex `k` is `c + R (s_k ∘ h)`.
pub const BOX_VERTEX_SIGNS: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [-1.0, 1.0, 1.0],
    [1.0, 1.0, 1.0],
];

/// The 12 edges of a box as pairs of indices into [`BOX_VERTEX_SIGNS`]
/// (vertex indices differing in exactly one bit).
pub const BOX_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (2, 3),
    (4, 5),
    (6, 7),
    (0, 2),
    (1, 3),
    (4, 6),
    (5, 7),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// A box with centre `c` (metres, world frame), positive half extents `h`
/// along its body axes, and rotation `R` (body → world):
/// `{c + R y : |y_k| ≤ h_k}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrientedBox {
    center: [f64; 3],
    half_extents: [f64; 3],
    rotation: Mat3<f64>,
}

impl OrientedBox {
    /// A validated box (finite centre, positive finite half extents, a proper
    /// rotation).
    pub fn new(
        center: [f64; 3],
        half_extents: [f64; 3],
        rotation: Mat3<f64>,
    ) -> Result<Self, GeometryError> {
        check_finite3(&center, "box centre")?;
        for (k, &h) in half_extents.iter().enumerate() {
            if !(h.is_finite() && h > 0.0) {
                return Err(GeometryError::NonPositive {
                    what: format!("box half extent {k}"),
                    value: h,
                });
            }
        }
        check_rotation(&rotation)?;
        Ok(OrientedBox {
            center,
            half_extents,
            rotation,
        })
    }

    /// A centred axis-aligned box whose half extents were already validated
    /// (crate-internal).
    pub(crate) fn new_unchecked_centered(half_extents: [f64; 3]) -> Self {
        OrientedBox {
            center: [0.0; 3],
            half_extents,
            rotation: vec3::identity(),
        }
    }

    /// An axis-aligned box.
    pub fn axis_aligned(center: [f64; 3], half_extents: [f64; 3]) -> Result<Self, GeometryError> {
        Self::new(center, half_extents, vec3::identity())
    }

    /// A box given by its centre and **full** side lengths (scene convention).
    pub fn from_center_size(
        center: [f64; 3],
        size: [f64; 3],
        rotation: Mat3<f64>,
    ) -> Result<Self, GeometryError> {
        Self::new(center, vec3::scale(&size, 0.5), rotation)
    }

    /// A centred body box (half extents `h`) placed at a pose.
    pub fn from_pose(half_extents: [f64; 3], pose: &RigidTransform) -> Result<Self, GeometryError> {
        Self::new(*pose.translation(), half_extents, *pose.rotation())
    }

    /// The centre, metres.
    pub fn center(&self) -> &[f64; 3] {
        &self.center
    }

    /// The half extents along the body axes x, y, z, metres.
    pub fn half_extents(&self) -> &[f64; 3] {
        &self.half_extents
    }

    /// The rotation body → world.
    pub fn rotation(&self) -> &Mat3<f64> {
        &self.rotation
    }

    /// The pose (rotation, centre) as a rigid transform.
    pub fn pose(&self) -> RigidTransform {
        RigidTransform::new_unchecked(self.rotation, self.center)
    }

    /// The body axis `k` in the world frame (column `k` of `R`).
    pub fn axis(&self, k: usize) -> [f64; 3] {
        vec3::column(&self.rotation, k)
    }

    /// The 8 vertices, in the order of [`BOX_VERTEX_SIGNS`].
    pub fn vertices(&self) -> [[f64; 3]; 8] {
        let mut out = [[0.0; 3]; 8];
        for (v, s) in out.iter_mut().zip(BOX_VERTEX_SIGNS.iter()) {
            let local = [
                s[0] * self.half_extents[0],
                s[1] * self.half_extents[1],
                s[2] * self.half_extents[2],
            ];
            *v = vec3::add(&vec3::mat_vec(&self.rotation, &local), &self.center);
        }
        out
    }

    /// The world-frame H-representation, rows +z, −z, +x, −x, +y, −y.
    pub fn h_rep(&self) -> ([[f64; 3]; 6], [f64; 6]) {
        box_h_rep_posed(
            &self.half_extents,
            &Pose {
                rotation: self.rotation,
                translation: self.center,
            },
        )
    }

    /// The box as a [`Polytope`] (rows in the face order above; vertices in the
    /// order of [`BOX_VERTEX_SIGNS`], edges [`BOX_EDGES`]). No LP is solved.
    pub fn to_polytope(&self) -> Polytope {
        let (a, b) = self.h_rep();
        let hmin = self
            .half_extents
            .iter()
            .fold(f64::INFINITY, |m, &x| m.min(x));
        Polytope::from_parts_unchecked(
            a.to_vec(),
            b.to_vec(),
            self.vertices().to_vec(),
            BOX_EDGES.to_vec(),
            self.center,
            hmin,
        )
    }

    /// The image under a rigid transform.
    pub fn transformed(&self, tf: &RigidTransform) -> OrientedBox {
        OrientedBox {
            center: tf.apply(&self.center),
            half_extents: self.half_extents,
            rotation: vec3::mat_mul(tf.rotation(), &self.rotation),
        }
    }

    /// Coordinates of a world point in the box frame: `Rᵀ (y − c)`.
    pub fn to_local(&self, y: &[f64; 3]) -> [f64; 3] {
        vec3::mat_t_vec(&self.rotation, &vec3::sub(y, &self.center))
    }

    /// The Euclidean distance from a point to the box (0 inside), in closed form.
    pub fn distance_to_point(&self, y: &[f64; 3]) -> f64 {
        let l = self.to_local(y);
        let mut s = 0.0;
        for k in 0..3 {
            let e = (l[k].abs() - self.half_extents[k]).max(0.0);
            s += e * e;
        }
        s.sqrt()
    }

    /// Whether a point is inside (within `tol` metres).
    pub fn contains(&self, y: &[f64; 3], tol: f64) -> bool {
        let l = self.to_local(y);
        (0..3).all(|k| l[k].abs() <= self.half_extents[k] + tol)
    }

    /// The support value `max_{y ∈ box} d · y`.
    pub fn support_value(&self, d: &[f64; 3]) -> f64 {
        let mut s = vec3::dot(d, &self.center);
        for k in 0..3 {
            s += self.half_extents[k] * vec3::dot(d, &self.axis(k)).abs();
        }
        s
    }
}

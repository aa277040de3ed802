//! Small fixed-size vector and matrix helpers on plain arrays, generic over
//! [`Scalar`] so that `f64` and the dual numbers run the same code.
//!
//! Conventions: a vector is `[S; 3]`; a matrix is [`Mat3<S>`] = `[[S; 3]; 3]`,
//! stored **row-major** (`m[i][j]` is row `i`, column `j`). A rotation matrix
//! maps body-frame coordinates to world-frame coordinates, so its columns are
//! the body axes expressed in the world frame.

use polyfly_ad::Scalar;

/// A 3×3 matrix, row-major: `m[i][j]` is row `i`, column `j`.
pub type Mat3<S> = [[S; 3]; 3];

/// Converts an `f64` vector to any scalar type (constants: zero derivatives).
#[inline]
pub fn cst3<S: Scalar>(v: &[f64; 3]) -> [S; 3] {
    [S::cst(v[0]), S::cst(v[1]), S::cst(v[2])]
}

/// The value parts of a scalar vector.
#[inline]
pub fn re3<S: Scalar>(v: &[S; 3]) -> [f64; 3] {
    [v[0].re(), v[1].re(), v[2].re()]
}

/// The value parts of a scalar matrix.
#[inline]
pub fn re33<S: Scalar>(m: &Mat3<S>) -> Mat3<f64> {
    [re3(&m[0]), re3(&m[1]), re3(&m[2])]
}

/// `a + b`.
#[inline]
pub fn add<S: Scalar>(a: &[S; 3], b: &[S; 3]) -> [S; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a − b`.
#[inline]
pub fn sub<S: Scalar>(a: &[S; 3], b: &[S; 3]) -> [S; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `s · a` for a scalar `s`.
#[inline]
pub fn scale<S: Scalar>(a: &[S; 3], s: S) -> [S; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `s · a` for an `f64` constant `s`.
#[inline]
pub fn scale_f<S: Scalar>(a: &[S; 3], s: f64) -> [S; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `−a`.
#[inline]
pub fn neg<S: Scalar>(a: &[S; 3]) -> [S; 3] {
    [-a[0], -a[1], -a[2]]
}

/// The dot product `a · b`.
#[inline]
pub fn dot<S: Scalar>(a: &[S; 3], b: &[S; 3]) -> S {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The dot product of a constant `f64` vector with a scalar vector.
#[inline]
pub fn dot_f<S: Scalar>(a: &[f64; 3], b: &[S; 3]) -> S {
    b[0] * a[0] + b[1] * a[1] + b[2] * a[2]
}

/// The cross product `a × b`.
#[inline]
pub fn cross<S: Scalar>(a: &[S; 3], b: &[S; 3]) -> [S; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The Euclidean norm `‖a‖₂`.
#[inline]
pub fn norm<S: Scalar>(a: &[S; 3]) -> S {
    dot(a, a).sqrt()
}

/// `a / ‖a‖₂` (no guard: the caller ensures `a ≠ 0`).
#[inline]
pub fn normalize<S: Scalar>(a: &[S; 3]) -> [S; 3] {
    let inv = norm(a).recip();
    scale(a, inv)
}

/// The matrix–vector product `m · v`.
#[inline]
pub fn mat_vec<S: Scalar>(m: &Mat3<S>, v: &[S; 3]) -> [S; 3] {
    [dot(&m[0], v), dot(&m[1], v), dot(&m[2], v)]
}

/// The transposed product `mᵀ · v`.
#[inline]
pub fn mat_t_vec<S: Scalar>(m: &Mat3<S>, v: &[S; 3]) -> [S; 3] {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

/// The matrix product `a · b`.
#[inline]
pub fn mat_mul<S: Scalar>(a: &Mat3<S>, b: &Mat3<S>) -> Mat3<S> {
    let mut out = [[S::cst(0.0); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    out
}

/// The transpose `mᵀ`.
#[inline]
pub fn transpose<S: Scalar>(m: &Mat3<S>) -> Mat3<S> {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

/// The matrix whose columns are `c0, c1, c2`.
#[inline]
pub fn from_columns<S: Scalar>(c0: &[S; 3], c1: &[S; 3], c2: &[S; 3]) -> Mat3<S> {
    [
        [c0[0], c1[0], c2[0]],
        [c0[1], c1[1], c2[1]],
        [c0[2], c1[2], c2[2]],
    ]
}

/// Column `j` of `m`.
#[inline]
pub fn column<S: Scalar>(m: &Mat3<S>, j: usize) -> [S; 3] {
    [m[0][j], m[1][j], m[2][j]]
}

/// The identity matrix.
#[inline]
pub fn identity<S: Scalar>() -> Mat3<S> {
    let o = S::cst(0.0);
    let l = S::cst(1.0);
    [[l, o, o], [o, l, o], [o, o, l]]
}

/// The determinant of an `f64` matrix.
#[inline]
pub fn det(m: &Mat3<f64>) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The rotation about a unit axis by `angle` radians (Rodrigues' formula).
pub fn axis_angle<S: Scalar>(axis: &[S; 3], angle: S) -> Mat3<S> {
    let (s, c) = (angle.sin(), angle.cos());
    let k = axis;
    let one_c = S::cst(1.0) - c;
    [
        [
            c + k[0] * k[0] * one_c,
            k[0] * k[1] * one_c - k[2] * s,
            k[0] * k[2] * one_c + k[1] * s,
        ],
        [
            k[1] * k[0] * one_c + k[2] * s,
            c + k[1] * k[1] * one_c,
            k[1] * k[2] * one_c - k[0] * s,
        ],
        [
            k[2] * k[0] * one_c - k[1] * s,
            k[2] * k[1] * one_c + k[0] * s,
            c + k[2] * k[2] * one_c,
        ],
    ]
}

/// The rotation for roll-pitch-yaw angles (radians) about the **fixed** world
/// axes x, then y, then z: `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
pub fn rpy<S: Scalar>(roll: S, pitch: S, yaw: S) -> Mat3<S> {
    let (sr, cr) = (roll.sin(), roll.cos());
    let (sp, cp) = (pitch.sin(), pitch.cos());
    let (sy, cy) = (yaw.sin(), yaw.cos());
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

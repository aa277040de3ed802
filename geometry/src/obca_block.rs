//! The OBCA rows of a box body against a polytope obstacle in closed form:
//! values, Jacobian and the Hessian of `Σ_r y_r row_r`, on a pose given with
//! its derivatives ([`PoseJet`]). This is the one implementation the planner's
//! NLP runs; the generic [`crate::obca_rows`] is the reference its tests
//! differentiate by AD.
//!
//! # The pose
//!
//! The body pose is `t = p + c(θ)`, `R = R(θ)`: `p` (3, a position entering
//! linearly, `∂t/∂p = I`) and `K` parameters `θ` entering nonlinearly. In the
//! planner, at a knot `θ` is the payload acceleration (`K = 3`); between two
//! knots it is the velocity, acceleration, jerk and step length of the step
//! (`K = 10`).
//!
//! # The rows
//!
//! With `w = A_Oᵀ λ_O`, the rows in order are `D = (A_O t − b_O)·λ_O − b_B·λ_B`
//! (`≥ β`), `E_c = (A_Bᵀλ_B)_c + (Rᵀ w)_c` for the body axes `c = x, y, z`
//! (`= 0`) and `N = w·w` (`≤ 1`), see [`crate::obca`]. The body is a centred box
//! with faces in the order of [`crate::BOX_FACE_NORMALS`] (+z, −z, +x, −x, +y, −y).
//!
//! # Entry order
//!
//! Jacobian entries are emitted row by row: `D`: `p₀..p₂`, `θ` (if the
//! translation depends on `θ`), `λ_O`, `λ_B`; `E_c`: `θ` (if `R` depends on `θ`),
//! `λ_O`, the two `λ_B` of axis `c` (+ then −); `N`: `λ_O`. Hessian entries are
//! emitted per obstacle face `j`: `(λ_O,j, p_d)`, `(λ_O,j, θ_k)` (if the pose
//! depends on `θ`), `(λ_O,j, λ_O,i)` for `i ≤ j`; the `θθ` part is added to an
//! accumulator the caller owns (so the blocks that share `θ` emit it once).
//! The order depends only on the structure, never on values, so one traversal
//! serves as sparsity pattern and as values.

use polyfly_ad::{Dual2, Scalar};

use crate::boxes::box_offsets;
use crate::vec3::Mat3;

/// A pose `t = p + c(θ)`, `R = R(θ)` with first and second derivatives in `K`
/// parameters `θ` (world frame; `∂t/∂p = I` is implicit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseJet<const K: usize> {
    /// `t`, metres.
    pub translation: [f64; 3],
    /// `∂t_i/∂θ_k`.
    pub d_translation: [[f64; K]; 3],
    /// `∂²t_i/∂θ_k∂θ_l` (full symmetric).
    pub dd_translation: [[[f64; K]; K]; 3],
    /// `R` (body → world, row-major).
    pub rotation: Mat3<f64>,
    /// `∂R_ij/∂θ_k`.
    pub d_rotation: [[[f64; K]; 3]; 3],
    /// `∂²R_ij/∂θ_k∂θ_l` (full symmetric).
    pub dd_rotation: [[[[f64; K]; K]; 3]; 3],
    /// Whether `t` depends on `θ` (otherwise its `θ` derivatives are zero and
    /// the distance row has no `θ` entries).
    pub translates: bool,
    /// Whether `R` depends on `θ` (otherwise the equality rows have no `θ` entries).
    pub rotates: bool,
}

impl<const K: usize> PoseJet<K> {
    /// The identity pose at the origin with no `θ` dependence (a placeholder
    /// before the first evaluation).
    pub fn identity() -> Self {
        PoseJet {
            translation: [0.0; 3],
            d_translation: [[0.0; K]; 3],
            dd_translation: [[[0.0; K]; K]; 3],
            rotation: crate::vec3::identity(),
            d_rotation: [[[0.0; K]; 3]; 3],
            dd_rotation: [[[[0.0; K]; K]; 3]; 3],
            translates: false,
            rotates: false,
        }
    }

    /// The jet of `t = p + offset(θ)`, `R(θ)` computed with [`Dual2<K>`] seeded on
    /// `θ`. `translates` / `rotates` say which of the two depends on `θ` at all
    /// (a structural fact of the body, not of the values: it fixes the sparsity).
    pub fn from_dual(
        p: &[f64; 3],
        offset: &[Dual2<K>; 3],
        rotation: &Mat3<Dual2<K>>,
        translates: bool,
        rotates: bool,
    ) -> Self {
        PoseJet {
            translation: std::array::from_fn(|i| p[i] + offset[i].re()),
            d_translation: std::array::from_fn(|i| *offset[i].gradient()),
            dd_translation: std::array::from_fn(|i| offset[i].hessian()),
            rotation: std::array::from_fn(|i| std::array::from_fn(|j| rotation[i][j].re())),
            d_rotation: std::array::from_fn(|i| {
                std::array::from_fn(|j| *rotation[i][j].gradient())
            }),
            dd_rotation: std::array::from_fn(|i| std::array::from_fn(|j| rotation[i][j].hessian())),
            translates,
            rotates,
        }
    }

    /// Whether the pose depends on `θ` at all.
    #[inline]
    pub fn depends_on_theta(&self) -> bool {
        self.translates || self.rotates
    }
}

/// A local variable of one OBCA block (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BlockVar {
    /// Component `d` of the linear position `p`.
    Position(usize),
    /// Pose parameter `θ_k`.
    Theta(usize),
    /// Obstacle multiplier `λ_O,j` (one per obstacle face).
    LambdaObstacle(usize),
    /// Body multiplier `λ_B,f` (one per box face, order +z, −z, +x, −x, +y, −y).
    LambdaBody(usize),
}

/// One (box body, polytope obstacle) pair: the constant data of its OBCA rows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxObcaBlock<'a> {
    /// Unit outward normals of the obstacle (rows of `A_O`, world frame).
    pub normals: &'a [[f64; 3]],
    /// Right-hand sides `b_O`, metres.
    pub offsets: &'a [f64],
    /// Right-hand sides `b_B` of the body box (faces +z, −z, +x, −x, +y, −y), metres.
    pub face_offsets: [f64; 6],
}

/// The body faces `(+, −)` of axis `c` (0 = x, 1 = y, 2 = z) in the face order
/// +z, −z, +x, −x, +y, −y.
#[inline]
pub fn box_axis_faces(c: usize) -> (usize, usize) {
    match c {
        0 => (2, 3),
        1 => (4, 5),
        _ => (0, 1),
    }
}

#[inline]
fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl<'a> BoxObcaBlock<'a> {
    /// The block of a box with `half_extents` (m) against the obstacle
    /// `{z : A z ≤ b}` given by its unit `normals` and `offsets`.
    pub fn new(normals: &'a [[f64; 3]], offsets: &'a [f64], half_extents: &[f64; 3]) -> Self {
        BoxObcaBlock {
            normals,
            offsets,
            face_offsets: box_offsets(half_extents),
        }
    }

    /// `w = A_Oᵀ λ_O`.
    #[inline]
    pub fn dual_normal(&self, lambda_obstacle: &[f64]) -> [f64; 3] {
        let mut w = [0.0; 3];
        for (n, &l) in self.normals.iter().zip(lambda_obstacle) {
            for d in 0..3 {
                w[d] += n[d] * l;
            }
        }
        w
    }

    /// The five row values `[D, E_x, E_y, E_z, N]`.
    pub fn values<const K: usize>(
        &self,
        pose: &PoseJet<K>,
        lambda_obstacle: &[f64],
        lambda_body: &[f64],
    ) -> [f64; 5] {
        let t = &pose.translation;
        let mut dist = 0.0;
        for ((n, &b), &l) in self.normals.iter().zip(self.offsets).zip(lambda_obstacle) {
            dist += l * (dot(n, t) - b);
        }
        for (bf, &l) in self.face_offsets.iter().zip(lambda_body) {
            dist -= bf * l;
        }
        let w = self.dual_normal(lambda_obstacle);
        let r = &pose.rotation;
        let eq: [f64; 3] = std::array::from_fn(|c| {
            let (fp, fm) = box_axis_faces(c);
            lambda_body[fp] - lambda_body[fm] + (0..3).map(|d| r[d][c] * w[d]).sum::<f64>()
        });
        [dist, eq[0], eq[1], eq[2], dot(&w, &w)]
    }

    /// The Jacobian entries `(row, variable, value)` in the order of the module docs.
    pub fn jacobian<const K: usize>(
        &self,
        pose: &PoseJet<K>,
        lambda_obstacle: &[f64],
        mut put: impl FnMut(usize, BlockVar, f64),
    ) {
        let w = self.dual_normal(lambda_obstacle);
        let t = &pose.translation;
        // D
        for d in 0..3 {
            put(0, BlockVar::Position(d), w[d]);
        }
        if pose.translates {
            for k in 0..K {
                let v = (0..3).map(|d| w[d] * pose.d_translation[d][k]).sum();
                put(0, BlockVar::Theta(k), v);
            }
        }
        for (j, (n, &b)) in self.normals.iter().zip(self.offsets).enumerate() {
            put(0, BlockVar::LambdaObstacle(j), dot(n, t) - b);
        }
        for (f, bf) in self.face_offsets.iter().enumerate() {
            put(0, BlockVar::LambdaBody(f), -bf);
        }
        // E_c
        let r = &pose.rotation;
        for c in 0..3 {
            if pose.rotates {
                for k in 0..K {
                    let v = (0..3).map(|d| pose.d_rotation[d][c][k] * w[d]).sum();
                    put(1 + c, BlockVar::Theta(k), v);
                }
            }
            for (j, n) in self.normals.iter().enumerate() {
                let v = (0..3).map(|d| r[d][c] * n[d]).sum();
                put(1 + c, BlockVar::LambdaObstacle(j), v);
            }
            let (fp, fm) = box_axis_faces(c);
            put(1 + c, BlockVar::LambdaBody(fp), 1.0);
            put(1 + c, BlockVar::LambdaBody(fm), -1.0);
        }
        // N
        for (j, n) in self.normals.iter().enumerate() {
            put(4, BlockVar::LambdaObstacle(j), 2.0 * dot(n, &w));
        }
    }

    /// The Hessian of `Σ_r y_r row_r` (`y` in row order): entries outside the
    /// `θθ` block are emitted as `(variable, variable, value)` in the order of the
    /// module docs (each unordered pair once); the `θθ` block is added to
    /// `theta_theta` (full symmetric) when the pose depends on `θ`.
    pub fn hessian<const K: usize>(
        &self,
        pose: &PoseJet<K>,
        lambda_obstacle: &[f64],
        y: &[f64; 5],
        theta_theta: &mut [[f64; K]; K],
        mut put: impl FnMut(BlockVar, BlockVar, f64),
    ) {
        let [yd, yx, yy, yz, yn] = *y;
        let yr = [yx, yy, yz];
        let nonlinear = pose.depends_on_theta();
        if nonlinear {
            let w = self.dual_normal(lambda_obstacle);
            for k in 0..K {
                for l in 0..K {
                    let mut v = 0.0;
                    if pose.translates {
                        v += yd
                            * (0..3)
                                .map(|d| w[d] * pose.dd_translation[d][k][l])
                                .sum::<f64>();
                    }
                    if pose.rotates {
                        for (c, yc) in yr.iter().enumerate() {
                            v += yc
                                * (0..3)
                                    .map(|d| pose.dd_rotation[d][c][k][l] * w[d])
                                    .sum::<f64>();
                        }
                    }
                    theta_theta[k][l] += v;
                }
            }
        }
        for (j, n) in self.normals.iter().enumerate() {
            let lj = BlockVar::LambdaObstacle(j);
            for d in 0..3 {
                put(lj, BlockVar::Position(d), yd * n[d]);
            }
            if nonlinear {
                for k in 0..K {
                    let mut v = yd * (0..3).map(|d| n[d] * pose.d_translation[d][k]).sum::<f64>();
                    if pose.rotates {
                        for (c, yc) in yr.iter().enumerate() {
                            v += yc * (0..3).map(|d| pose.d_rotation[d][c][k] * n[d]).sum::<f64>();
                        }
                    }
                    put(lj, BlockVar::Theta(k), v);
                }
            }
            for (i, n2) in self.normals.iter().enumerate().take(j + 1) {
                put(lj, BlockVar::LambdaObstacle(i), 2.0 * yn * dot(n, n2));
            }
        }
    }
}

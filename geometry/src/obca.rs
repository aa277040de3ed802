//! The OBCA dual collision constraints (Zhang, Liniger, Borrelli 2021) in the
//! form the PolyFly authors coded them (formulation §4), and the dual SOCP that
//! finds the best multipliers for a fixed pose.
//!
//! # The rows
//!
//! A body part `B = {y : A_B y ≤ b_B}` (body frame) posed by `(R, t)` (body →
//! world), an obstacle `O = {z : A_O z ≤ b_O}` (world frame), multipliers
//! `λ_O ∈ ℝ^{m_O}`, `λ_B ∈ ℝ^{m_B}`, both `≥ 0` (simple bounds of the NLP). With
//! `w = A_Oᵀ λ_O`, the five rows, **in this order**, are:
//!
//! | row | value | constraint |
//! |---|---|---|
//! | 0 | `D = −b_B·λ_B + (A_O t − b_O)·λ_O` | `D ≥ β` (the margin) |
//! | 1, 2, 3 | `E = A_Bᵀ λ_B + Rᵀ w` (body axes x, y, z) | `E = 0` |
//! | 4 | `N = w · w` (the **squared** dual norm) | `N ≤ 1` |
//!
//! For any feasible multipliers `D ≤ dist(B(R, t), O)`; the maximum of `D` over
//! the feasible set equals the distance (0 when they overlap), see
//! [`obca_dual_multipliers`].
//!
//! # The fast block (value + Jacobian + Hessian)
//!
//! The pose is `t = p + c(θ)`, `R = R(θ)`, with `p` the payload position (enters
//! linearly, `∂t/∂p = I`) and `θ` three parameters (the payload acceleration `a`
//! in the planner). A [`PoseJet`] holds `t, R` and their first and second
//! derivatives in `θ`, computed once per (knot, part), e.g. with
//! [`PoseJet::from_generic`] and [`Dual2<3>`]. [`ObcaPair`] then evaluates the
//! rows, their Jacobian and the Hessian of `Σ_r y_r row_r` per (knot, obstacle,
//! part) in closed form (the rows are bilinear in the pose and `w`).
//!
//! The local variable order of a block is ([`ObcaLayout`]):
//! `p (3), θ (3, only if the pose depends on θ), λ_O (m_O), λ_B (m_B)`.

use polyfly_ad::{Dual2, Scalar};

use crate::boxes::{OrientedBox, BOX_FACE_AXES, BOX_FACE_NORMALS};
use crate::convex::{is_solved, Cone, ConicProgram};
use crate::distance::{box_signed_distance, polytope_distance, DistanceResult};
use crate::error::GeometryError;
use crate::polytope::Polytope;
use crate::transform::{Pose, RigidTransform};
use crate::vec3::{self, Mat3};

/// Number of rows of one OBCA block (distance, 3 equalities, squared norm).
pub const OBCA_ROWS: usize = 5;

/// Index of the distance row `D ≥ β`.
pub const ROW_DISTANCE: usize = 0;
/// Index of the first equality row (body x; then y, z).
pub const ROW_EQUALITY: usize = 1;
/// Index of the squared-norm row `‖A_Oᵀλ_O‖² ≤ 1`.
pub const ROW_NORM: usize = 4;

/// The five OBCA rows (see the module docs for the order), generic over the
/// scalar: the pose and the multipliers may all carry derivatives.
///
/// `body` is the part in its own frame, `obstacle` in the world frame. Errors if
/// the multiplier lengths do not match the face counts.
pub fn obca_rows<S: Scalar>(
    body: &Polytope,
    obstacle: &Polytope,
    pose: &Pose<S>,
    lambda_obstacle: &[S],
    lambda_body: &[S],
) -> Result<[S; OBCA_ROWS], GeometryError> {
    check_len(
        "λ_O (obstacle multipliers)",
        lambda_obstacle.len(),
        obstacle.num_faces(),
    )?;
    check_len(
        "λ_B (body multipliers)",
        lambda_body.len(),
        body.num_faces(),
    )?;
    let zero = S::cst(0.0);
    let mut w = [zero; 3];
    let mut dist = zero;
    for ((n, &b), &l) in obstacle
        .normals()
        .iter()
        .zip(obstacle.offsets())
        .zip(lambda_obstacle)
    {
        w = vec3::add(&w, &vec3::scale(&vec3::cst3(n), l));
        dist -= l * b;
    }
    dist += vec3::dot(&w, &pose.translation);
    let mut eq = vec3::mat_t_vec(&pose.rotation, &w);
    for ((n, &b), &l) in body.normals().iter().zip(body.offsets()).zip(lambda_body) {
        dist -= l * b;
        eq = vec3::add(&eq, &vec3::scale(&vec3::cst3(n), l));
    }
    Ok([dist, eq[0], eq[1], eq[2], vec3::dot(&w, &w)])
}

/// How far `(λ_O, λ_B)` is from OBCA-feasible for a pose: the largest of
/// `max(−λ)`, `‖A_Bᵀλ_B + Rᵀ A_Oᵀλ_O‖_∞` and `‖A_Oᵀλ_O‖² − 1` (≤ 0 when feasible).
pub fn obca_infeasibility(
    body: &Polytope,
    obstacle: &Polytope,
    pose: &RigidTransform,
    lambda_obstacle: &[f64],
    lambda_body: &[f64],
) -> Result<f64, GeometryError> {
    let rows = obca_rows(
        body,
        obstacle,
        &pose.to_pose(),
        lambda_obstacle,
        lambda_body,
    )?;
    let neg = lambda_obstacle
        .iter()
        .chain(lambda_body)
        .fold(f64::NEG_INFINITY, |m, &l| m.max(-l));
    let eq = rows[1].abs().max(rows[2].abs()).max(rows[3].abs());
    Ok(neg.max(eq).max(rows[4] - 1.0))
}

/// Multipliers that maximise the OBCA dual bound for a fixed pose.
#[derive(Debug, Clone, PartialEq)]
pub struct ObcaDuals {
    /// `λ_O ≥ 0`, one per obstacle row.
    pub lambda_obstacle: Vec<f64>,
    /// `λ_B ≥ 0`, one per body row.
    pub lambda_body: Vec<f64>,
    /// The dual bound `D` at these multipliers: the exact distance (0 if the
    /// bodies overlap), metres.
    pub bound: f64,
    /// Residual of the equality rows `‖A_Bᵀλ_B + Rᵀ A_Oᵀλ_O‖_∞` after clean-up.
    pub equality_residual: f64,
}

/// Solves the dual SOCP for a fixed pose (Clarabel):
///
/// `max_{λ_O, λ_B ≥ 0}  (A_O t − b_O)·λ_O − b_B·λ_B  s.t.  A_Bᵀλ_B + Rᵀ A_Oᵀλ_O = 0, ‖A_Oᵀλ_O‖₂ ≤ 1`.
///
/// Its optimum is `max(dist, 0)`; the returned multipliers are cleaned to be
/// exactly non-negative with `‖A_Oᵀλ_O‖ ≤ 1` (the equality residual is
/// reported). The planner's warm start uses them.
pub fn obca_dual_multipliers(
    body: &Polytope,
    obstacle: &Polytope,
    pose: &RigidTransform,
) -> Result<ObcaDuals, GeometryError> {
    let (mo, mb) = (obstacle.num_faces(), body.num_faces());
    let r = pose.rotation();
    let t = pose.translation();
    let mut q = Vec::with_capacity(mo + mb);
    for (n, b) in obstacle.normals().iter().zip(obstacle.offsets()) {
        q.push(-(vec3::dot(n, t) - b));
    }
    q.extend_from_slice(body.offsets());
    let mut prog = ConicProgram {
        n: mo + mb,
        q,
        ..Default::default()
    };
    // Zero cone: (Rᵀ A_Oᵀ λ_O + A_Bᵀ λ_B)_c = 0.
    for c in 0..3 {
        let rc = vec3::column(r, c);
        let mut coeffs: Vec<(usize, f64)> = obstacle
            .normals()
            .iter()
            .enumerate()
            .map(|(j, n)| (j, vec3::dot(n, &rc)))
            .collect();
        coeffs.extend(
            body.normals()
                .iter()
                .enumerate()
                .map(|(j, n)| (mo + j, n[c])),
        );
        prog.push_row(&coeffs, 0.0);
    }
    // SOC: (1, A_Oᵀ λ_O).
    prog.push_row(&[], 1.0);
    for c in 0..3 {
        let coeffs: Vec<(usize, f64)> = obstacle
            .normals()
            .iter()
            .enumerate()
            .map(|(j, n)| (j, -n[c]))
            .collect();
        prog.push_row(&coeffs, 0.0);
    }
    for j in 0..(mo + mb) {
        prog.push_row(&[(j, -1.0)], 0.0);
    }
    prog.cones = vec![Cone::Zero(3), Cone::Soc(4), Cone::Nonneg(mo + mb)];
    let sol = prog.solve("OBCA dual SOCP")?;
    if !is_solved(sol.status) {
        return Err(GeometryError::SubSolver {
            problem: "OBCA dual SOCP".into(),
            status: format!("{:?}", sol.status),
        });
    }
    let mut lo: Vec<f64> = sol.x[..mo].iter().map(|&x| x.max(0.0)).collect();
    let mut lb: Vec<f64> = sol.x[mo..].iter().map(|&x| x.max(0.0)).collect();
    let w = obstacle
        .normals()
        .iter()
        .zip(&lo)
        .fold([0.0; 3], |w, (n, &l)| vec3::add(&w, &vec3::scale(n, l)));
    let wn = vec3::norm(&w);
    if wn > 1.0 {
        lo.iter_mut().for_each(|l| *l /= wn);
        lb.iter_mut().for_each(|l| *l /= wn);
    }
    let rows = obca_rows(body, obstacle, &pose.to_pose(), &lo, &lb)?;
    Ok(ObcaDuals {
        bound: rows[ROW_DISTANCE],
        equality_residual: rows[1].abs().max(rows[2].abs()).max(rows[3].abs()),
        lambda_obstacle: lo,
        lambda_body: lb,
    })
}

/// Closed-form optimal OBCA multipliers for a box body against a **box**
/// obstacle (rows of both in the order +z, −z, +x, −x, +y, −y, as produced by
/// [`OrientedBox::to_polytope`] and [`crate::body_box`]).
///
/// From the exact closest points, `n` = unit direction from the obstacle to
/// the body: `λ_O` splits `R_Oᵀ n` over the obstacle's faces and `λ_B` splits
/// `−R_Bᵀ n` over the body's, so `A_Oᵀλ_O = n` (norm 1) and the equality rows
/// hold exactly; both are supported on the faces active at the closest points,
/// hence the bound equals the distance. Overlapping boxes get zero multipliers
/// (bound 0, the optimum of the SOCP). A few µs instead of a Clarabel solve.
pub fn box_obca_duals(
    body_half_extents: [f64; 3],
    pose: &RigidTransform,
    obstacle: &OrientedBox,
) -> Result<ObcaDuals, GeometryError> {
    let body = OrientedBox::from_pose(body_half_extents, pose)?;
    let sd = box_signed_distance(&body, obstacle)?;
    if sd.value <= 0.0 {
        return Ok(ObcaDuals {
            lambda_obstacle: vec![0.0; 6],
            lambda_body: vec![0.0; 6],
            bound: 0.0,
            equality_residual: 0.0,
        });
    }
    let split = |c: [f64; 3]| -> Vec<f64> {
        BOX_FACE_NORMALS
            .iter()
            .zip(BOX_FACE_AXES)
            .map(|(nrm, axis)| (nrm[axis] * c[axis]).max(0.0))
            .collect()
    };
    let n = sd.normal;
    let lo = split(vec3::mat_t_vec(obstacle.rotation(), &n));
    let lb = split(vec3::neg(&vec3::mat_t_vec(pose.rotation(), &n)));
    let body_poly = body_box_polytope(body_half_extents);
    let rows = obca_rows(
        &body_poly,
        &obstacle.to_polytope(),
        &pose.to_pose(),
        &lo,
        &lb,
    )?;
    Ok(ObcaDuals {
        bound: rows[ROW_DISTANCE],
        equality_residual: rows[1].abs().max(rows[2].abs()).max(rows[3].abs()),
        lambda_obstacle: lo,
        lambda_body: lb,
    })
}

fn body_box_polytope(h: [f64; 3]) -> Polytope {
    OrientedBox::new_unchecked_centered(h).to_polytope()
}

/// The dual bound and the exact primal distance side by side (for audits).
pub fn obca_bound_and_distance(
    body: &Polytope,
    obstacle: &Polytope,
    pose: &RigidTransform,
) -> Result<(ObcaDuals, DistanceResult), GeometryError> {
    let duals = obca_dual_multipliers(body, obstacle, pose)?;
    let dist = polytope_distance(&body.transformed(pose), obstacle)?;
    Ok((duals, dist))
}

/// Packed index of the symmetric pair `(k, l)` of the three pose parameters:
/// `(0,0)=0, (1,0)=1, (1,1)=2, (2,0)=3, (2,1)=4, (2,2)=5` (either order).
#[inline]
pub const fn sym3(k: usize, l: usize) -> usize {
    let (i, j) = if k >= l { (k, l) } else { (l, k) };
    i * (i + 1) / 2 + j
}

/// A pose `t = p + c(θ)`, `R = R(θ)` with its first and second derivatives in
/// the three parameters `θ` (the payload acceleration), at one point.
///
/// `∂t/∂p = I` is implicit and not stored. All derivatives are world-frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseJet {
    /// `t`, metres.
    pub translation: [f64; 3],
    /// `R` (body → world, row-major).
    pub rotation: Mat3<f64>,
    /// `∂t/∂θ_k` for `k = 0, 1, 2`.
    pub d_translation: [[f64; 3]; 3],
    /// `∂²t/∂θ_k∂θ_l`, packed by [`sym3`].
    pub dd_translation: [[f64; 3]; 6],
    /// `∂R/∂θ_k`.
    pub d_rotation: [Mat3<f64>; 3],
    /// `∂²R/∂θ_k∂θ_l`, packed by [`sym3`].
    pub dd_rotation: [Mat3<f64>; 6],
    /// Whether the pose depends on `θ` at all (`false`: all θ-derivatives are
    /// zero and the block has no θ columns, e.g. the payload box).
    pub depends_on_theta: bool,
}

impl PoseJet {
    /// A jet of a pose that does not depend on `θ` (`t = p + offset`, fixed `R`).
    pub fn constant(pose: &Pose<f64>) -> Self {
        PoseJet {
            translation: pose.translation,
            rotation: pose.rotation,
            d_translation: [[0.0; 3]; 3],
            dd_translation: [[0.0; 3]; 6],
            d_rotation: [[[0.0; 3]; 3]; 3],
            dd_rotation: [[[0.0; 3]; 3]; 6],
            depends_on_theta: false,
        }
    }

    /// The jet of a pose given as a generic function of `θ` (called once with
    /// [`Dual2<3>`] inputs seeded at `theta`); `p` is added to the translation.
    pub fn from_generic<F>(p: &[f64; 3], theta: &[f64; 3], pose_of_theta: F) -> Self
    where
        F: FnOnce(&[Dual2<3>; 3]) -> Pose<Dual2<3>>,
    {
        let th = Dual2::<3>::variables(*theta);
        let pose = pose_of_theta(&th);
        Self::from_dual_pose(p, &pose)
    }

    /// The jet from a pose computed with [`Dual2<3>`] seeded on `θ`; `p` is added
    /// to the translation.
    pub fn from_dual_pose(p: &[f64; 3], pose: &Pose<Dual2<3>>) -> Self {
        let mut jet = PoseJet::constant(&Pose::identity());
        jet.depends_on_theta = true;
        for i in 0..3 {
            let ti = &pose.translation[i];
            jet.translation[i] = ti.value() + p[i];
            for k in 0..3 {
                jet.d_translation[k][i] = ti.gradient()[k];
                for l in 0..=k {
                    jet.dd_translation[sym3(k, l)][i] = ti.hessian_entry(k, l);
                }
            }
            for j in 0..3 {
                let rij = &pose.rotation[i][j];
                jet.rotation[i][j] = rij.value();
                for k in 0..3 {
                    jet.d_rotation[k][i][j] = rij.gradient()[k];
                    for l in 0..=k {
                        jet.dd_rotation[sym3(k, l)][i][j] = rij.hessian_entry(k, l);
                    }
                }
            }
        }
        jet
    }

    /// The value part as a [`Pose`].
    pub fn pose(&self) -> Pose<f64> {
        Pose {
            rotation: self.rotation,
            translation: self.translation,
        }
    }
}

/// The local column layout of one OBCA block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObcaLayout {
    /// Obstacle rows `m_O` (length of `λ_O`).
    pub obstacle_faces: usize,
    /// Body rows `m_B` (length of `λ_B`).
    pub body_faces: usize,
    /// Whether the three `θ` columns are present.
    pub has_theta: bool,
}

impl ObcaLayout {
    /// Number of local variables `3 + 3·has_theta + m_O + m_B`.
    pub fn num_vars(&self) -> usize {
        self.lambda_b_col(0) + self.body_faces
    }
    /// Column of `p_k`.
    pub fn p_col(&self, k: usize) -> usize {
        k
    }
    /// Column of `θ_k` (only meaningful when `has_theta`).
    pub fn theta_col(&self, k: usize) -> usize {
        3 + k
    }
    /// Column of `λ_O,j`.
    pub fn lambda_o_col(&self, j: usize) -> usize {
        3 + if self.has_theta { 3 } else { 0 } + j
    }
    /// Column of `λ_B,j`.
    pub fn lambda_b_col(&self, j: usize) -> usize {
        self.lambda_o_col(self.obstacle_faces) + j
    }
}

/// One (obstacle, body part) pair prepared for fast block evaluation: the
/// constant data, and the sparsity patterns of the Jacobian and of the lower
/// triangle of the Lagrangian Hessian in local columns ([`ObcaLayout`]).
///
/// Jacobian pattern, row by row (entries in this order):
/// - row 0: `p₀..p₂`, `θ₀..θ₂` (if any), `λ_O` (all), `λ_B` (all);
/// - rows 1–3 (body axis `i`): `θ₀..θ₂` (if any), `λ_O` (all), `λ_B,j` for the `j` with `A_B[j][i] ≠ 0`;
/// - row 4: `λ_O` (all).
///
/// Hessian pattern (lower triangle, `row ≥ col`): `(θ_k, θ_l)` for `k ≥ l`
/// (if any), then for each `j`: `(λ_O,j, p₀..p₂)`, `(λ_O,j, θ₀..θ₂)` (if any),
/// `(λ_O,j, λ_O,l)` for `l ≤ j`. (`λ_B` enters linearly: no Hessian entries.)
#[derive(Debug, Clone)]
pub struct ObcaPair {
    layout: ObcaLayout,
    a_o: Vec<[f64; 3]>,
    b_o: Vec<f64>,
    a_b: Vec<[f64; 3]>,
    b_b: Vec<f64>,
    /// `A_O A_Oᵀ`, lower triangle packed row-major.
    gram_o: Vec<f64>,
    /// For equality row `i`, the body rows `j` with `A_B[j][i] ≠ 0`.
    body_cols: [Vec<usize>; 3],
    jac_pattern: Vec<(usize, usize)>,
    hess_pattern: Vec<(usize, usize)>,
}

impl ObcaPair {
    /// Prepares a pair; `has_theta` says whether the part's pose depends on `θ`.
    pub fn new(body: &Polytope, obstacle: &Polytope, has_theta: bool) -> Self {
        let layout = ObcaLayout {
            obstacle_faces: obstacle.num_faces(),
            body_faces: body.num_faces(),
            has_theta,
        };
        let a_o = obstacle.normals().to_vec();
        let a_b = body.normals().to_vec();
        let mo = a_o.len();
        let mut gram_o = Vec::with_capacity(mo * (mo + 1) / 2);
        for j in 0..mo {
            for l in 0..=j {
                gram_o.push(vec3::dot(&a_o[j], &a_o[l]));
            }
        }
        let body_cols: [Vec<usize>; 3] =
            std::array::from_fn(|i| (0..a_b.len()).filter(|&j| a_b[j][i] != 0.0).collect());
        let l = layout;
        let mut jac = Vec::new();
        let theta_cols: Vec<usize> = if has_theta {
            (0..3).map(|k| l.theta_col(k)).collect()
        } else {
            vec![]
        };
        // row 0
        jac.extend((0..3).map(|k| (0, l.p_col(k))));
        jac.extend(theta_cols.iter().map(|&c| (0, c)));
        jac.extend((0..mo).map(|j| (0, l.lambda_o_col(j))));
        jac.extend((0..a_b.len()).map(|j| (0, l.lambda_b_col(j))));
        for (i, cols) in body_cols.iter().enumerate() {
            let r = ROW_EQUALITY + i;
            jac.extend(theta_cols.iter().map(|&c| (r, c)));
            jac.extend((0..mo).map(|j| (r, l.lambda_o_col(j))));
            jac.extend(cols.iter().map(|&j| (r, l.lambda_b_col(j))));
        }
        jac.extend((0..mo).map(|j| (ROW_NORM, l.lambda_o_col(j))));
        let mut hess = Vec::new();
        if has_theta {
            for k in 0..3 {
                for m in 0..=k {
                    hess.push((l.theta_col(k), l.theta_col(m)));
                }
            }
        }
        for j in 0..mo {
            let rj = l.lambda_o_col(j);
            hess.extend((0..3).map(|k| (rj, l.p_col(k))));
            hess.extend(theta_cols.iter().map(|&c| (rj, c)));
            hess.extend((0..=j).map(|m| (rj, l.lambda_o_col(m))));
        }
        ObcaPair {
            layout,
            a_o,
            b_o: obstacle.offsets().to_vec(),
            a_b,
            b_b: body.offsets().to_vec(),
            gram_o,
            body_cols,
            jac_pattern: jac,
            hess_pattern: hess,
        }
    }

    /// The local column layout.
    pub fn layout(&self) -> &ObcaLayout {
        &self.layout
    }

    /// The Jacobian pattern `(row, local column)`, in the order values are written.
    pub fn jacobian_pattern(&self) -> &[(usize, usize)] {
        &self.jac_pattern
    }

    /// The Hessian pattern `(local row, local column)`, lower triangle, in the
    /// order values are written.
    pub fn hessian_pattern(&self) -> &[(usize, usize)] {
        &self.hess_pattern
    }

    fn check(&self, jet: &PoseJet, lo: &[f64], lb: &[f64]) -> Result<(), GeometryError> {
        check_len(
            "λ_O (obstacle multipliers)",
            lo.len(),
            self.layout.obstacle_faces,
        )?;
        check_len("λ_B (body multipliers)", lb.len(), self.layout.body_faces)?;
        if jet.depends_on_theta && !self.layout.has_theta {
            return Err(GeometryError::WrongLength {
                what: "pose jet θ-derivatives (pair prepared without θ columns)".into(),
                got: 3,
                expected: 0,
            });
        }
        Ok(())
    }

    /// `w = A_Oᵀ λ_O`.
    #[inline]
    fn w(&self, lo: &[f64]) -> [f64; 3] {
        let mut w = [0.0; 3];
        for (n, &l) in self.a_o.iter().zip(lo) {
            w[0] += n[0] * l;
            w[1] += n[1] * l;
            w[2] += n[2] * l;
        }
        w
    }

    /// The five row values at a pose (see the module docs for the order).
    pub fn values(
        &self,
        jet: &PoseJet,
        lo: &[f64],
        lb: &[f64],
    ) -> Result<[f64; OBCA_ROWS], GeometryError> {
        self.check(jet, lo, lb)?;
        Ok(self.values_unchecked(jet, &self.w(lo), lo, lb))
    }

    #[inline]
    fn values_unchecked(
        &self,
        jet: &PoseJet,
        w: &[f64; 3],
        lo: &[f64],
        lb: &[f64],
    ) -> [f64; OBCA_ROWS] {
        let mut d = vec3::dot(w, &jet.translation);
        for (b, l) in self.b_o.iter().zip(lo) {
            d -= b * l;
        }
        let mut e = vec3::mat_t_vec(&jet.rotation, w);
        for ((n, b), &l) in self.a_b.iter().zip(&self.b_b).zip(lb) {
            d -= b * l;
            e[0] += n[0] * l;
            e[1] += n[1] * l;
            e[2] += n[2] * l;
        }
        [d, e[0], e[1], e[2], vec3::dot(w, w)]
    }

    /// Row values, the Jacobian (written into `jac` in [`ObcaPair::jacobian_pattern`]
    /// order) and the lower triangle of `Σ_r y_r ∇² row_r` (written into `hess`
    /// in [`ObcaPair::hessian_pattern`] order). `jac` and `hess` must have at
    /// least the pattern lengths. No allocation.
    pub fn evaluate(
        &self,
        jet: &PoseJet,
        lo: &[f64],
        lb: &[f64],
        y: &[f64; OBCA_ROWS],
        jac: &mut [f64],
        hess: &mut [f64],
    ) -> Result<[f64; OBCA_ROWS], GeometryError> {
        self.check(jet, lo, lb)?;
        check_len(
            "Jacobian buffer",
            jac.len().min(self.jac_pattern.len()),
            self.jac_pattern.len(),
        )?;
        check_len(
            "Hessian buffer",
            hess.len().min(self.hess_pattern.len()),
            self.hess_pattern.len(),
        )?;
        let w = self.w(lo);
        let vals = self.values_unchecked(jet, &w, lo, lb);
        let th = self.layout.has_theta;
        let mo = self.a_o.len();
        let r = &jet.rotation;
        let t = &jet.translation;
        // ∂t/∂θ_k · w and ∂R[:, i]/∂θ_k · w.
        let mut k = 0;
        // row 0
        jac[k..k + 3].copy_from_slice(&w);
        k += 3;
        if th {
            for dk in &jet.d_translation {
                jac[k] = vec3::dot(dk, &w);
                k += 1;
            }
        }
        for (n, b) in self.a_o.iter().zip(&self.b_o) {
            jac[k] = vec3::dot(n, t) - b;
            k += 1;
        }
        for b in &self.b_b {
            jac[k] = -b;
            k += 1;
        }
        // rows 1..3
        for i in 0..3 {
            if th {
                for dr in &jet.d_rotation {
                    jac[k] = dr[0][i] * w[0] + dr[1][i] * w[1] + dr[2][i] * w[2];
                    k += 1;
                }
            }
            let ri = [r[0][i], r[1][i], r[2][i]];
            for n in &self.a_o {
                jac[k] = vec3::dot(n, &ri);
                k += 1;
            }
            for &j in &self.body_cols[i] {
                jac[k] = self.a_b[j][i];
                k += 1;
            }
        }
        // row 4
        for n in &self.a_o {
            jac[k] = 2.0 * vec3::dot(n, &w);
            k += 1;
        }
        debug_assert_eq!(k, self.jac_pattern.len());

        // Hessian of Σ y_r row_r.
        let mut h = 0;
        // g_k = y0 ∂t/∂θ_k + Σ_i y_{1+i} ∂R[:, i]/∂θ_k (world vectors).
        let mut g = [[0.0; 3]; 3];
        if th {
            for kk in 0..3 {
                for l in 0..=kk {
                    let s = sym3(kk, l);
                    let ddt = &jet.dd_translation[s];
                    let ddr = &jet.dd_rotation[s];
                    let mut v = y[0] * vec3::dot(ddt, &w);
                    for i in 0..3 {
                        v += y[1 + i] * (ddr[0][i] * w[0] + ddr[1][i] * w[1] + ddr[2][i] * w[2]);
                    }
                    hess[h] = v;
                    h += 1;
                }
            }
            for (kk, gk) in g.iter_mut().enumerate() {
                let dt = &jet.d_translation[kk];
                let dr = &jet.d_rotation[kk];
                for c in 0..3 {
                    gk[c] = y[0] * dt[c] + y[1] * dr[c][0] + y[2] * dr[c][1] + y[3] * dr[c][2];
                }
            }
        }
        let mut gi = 0;
        for j in 0..mo {
            let n = &self.a_o[j];
            hess[h] = y[0] * n[0];
            hess[h + 1] = y[0] * n[1];
            hess[h + 2] = y[0] * n[2];
            h += 3;
            if th {
                for gk in &g {
                    hess[h] = vec3::dot(n, gk);
                    h += 1;
                }
            }
            let two_y4 = 2.0 * y[4];
            for _ in 0..=j {
                hess[h] = two_y4 * self.gram_o[gi];
                h += 1;
                gi += 1;
            }
        }
        debug_assert_eq!(h, self.hess_pattern.len());
        Ok(vals)
    }
}

fn check_len(what: &str, got: usize, expected: usize) -> Result<(), GeometryError> {
    if got == expected {
        Ok(())
    } else {
        Err(GeometryError::WrongLength {
            what: what.into(),
            got,
            expected,
        })
    }
}

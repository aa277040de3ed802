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
//! The planner evaluates the rows of a box body in closed form with
//! [`crate::obca_block::BoxObcaBlock`] on a [`crate::obca_block::PoseJet`]; the
//! generic [`obca_rows`] here is the reference its tests differentiate by AD.

use polyfly_ad::Scalar;

use crate::boxes::{OrientedBox, BOX_FACE_AXES, BOX_FACE_NORMALS};
use crate::convex::{is_solved, Cone, ConicProgram};
use crate::distance::{box_signed_distance, polytope_distance, DistanceResult};
use crate::error::GeometryError;
use crate::polytope::Polytope;
use crate::transform::{Pose, RigidTransform};
use crate::vec3;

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

/// The best OBCA multipliers for a fixed pose: the argmax of the dual problem
///
/// `max_{λ_O, λ_B ≥ 0}  (A_O t − b_O)·λ_O − b_B·λ_B  s.t.  A_Bᵀλ_B + Rᵀ A_Oᵀλ_O = 0, ‖A_Oᵀλ_O‖₂ ≤ 1`,
///
/// whose optimum is `max(dist, 0)`. For separated sets they come from the
/// exact closest points ([`closest_point_duals`], a few µs); otherwise, or if
/// those multipliers do not attain the distance, from the dual SOCP
/// ([`obca_dual_multipliers_socp`]). The planner's warm start uses them.
pub fn obca_dual_multipliers(
    body: &Polytope,
    obstacle: &Polytope,
    pose: &RigidTransform,
) -> Result<ObcaDuals, GeometryError> {
    match closest_point_duals(body, obstacle, pose) {
        Some(duals) => Ok(duals),
        None => obca_dual_multipliers_socp(body, obstacle, pose),
    }
}

/// A face counts as active at a closest point when the point is within this
/// (m) of its plane.
const ACTIVE_FACE_TOLERANCE: f64 = 1e-9;

/// Largest residual `‖Σ λ_i a_i − n‖` (unit vectors) of a face split that is
/// accepted.
const SPLIT_TOLERANCE: f64 = 1e-9;

/// The OBCA multipliers of two **separated** polytopes from their exact closest
/// points `z_B ∈ B(R, t)`, `z_O ∈ O` (KKT conditions of the distance problem):
/// with the unit `n = (z_B − z_O)/dist`, `λ_O ≥ 0` splits `n` over the obstacle
/// faces active at `z_O` (`A_Oᵀλ_O = n`, so `‖A_Oᵀλ_O‖ = 1`) and `λ_B ≥ 0`
/// splits `−Rᵀn` over the body faces active at `z_B` (the equality rows hold);
/// complementarity makes the bound `D` equal the distance. Each split uses at most
/// three faces (Carathéodory). `None` when the sets touch or overlap, no split is
/// found, `D` misses the distance by more than 1e-8 m, or `‖A_Oᵀλ_O‖²` exceeds 1
/// by more than 1e-12 (the caller solves the SOCP then).
pub fn closest_point_duals(
    body: &Polytope,
    obstacle: &Polytope,
    pose: &RigidTransform,
) -> Option<ObcaDuals> {
    let dist = polytope_distance(&body.transformed(pose), obstacle).ok()?;
    if !(dist.distance > crate::distance::CONTACT_TOLERANCE) {
        return None;
    }
    let n = vec3::scale(
        &vec3::sub(&dist.point_a, &dist.point_b),
        1.0 / dist.distance,
    );
    let lo = split_over_active_faces(obstacle, &dist.point_b, &n)?;
    let r = pose.rotation();
    let z_body = vec3::mat_t_vec(r, &vec3::sub(&dist.point_a, pose.translation()));
    let lb = split_over_active_faces(body, &z_body, &vec3::neg(&vec3::mat_t_vec(r, &n)))?;
    let rows = obca_rows(body, obstacle, &pose.to_pose(), &lo, &lb).ok()?;
    let equality_residual = rows[1].abs().max(rows[2].abs()).max(rows[3].abs());
    let bound = rows[ROW_DISTANCE];
    // A norm above 1 by round-off goes to the SOCP rather than being scaled down:
    // scaling was measured on the planner's 72 solves (docs/benchmarks.md, session 10)
    // and left maze_2 from seed 1 at `max_iter`, where this rule solves all 72.
    if !((bound - dist.distance).abs() <= 1e-8
        && equality_residual <= 1e-8
        && rows[ROW_NORM] <= 1.0 + 1e-12)
    {
        return None;
    }
    Some(ObcaDuals {
        lambda_obstacle: lo,
        lambda_body: lb,
        bound,
        equality_residual,
    })
}

/// `λ ≥ 0` over the faces of `p` active at `z` with `Σ λ_i a_i = n`: the first
/// subset of one, two or three active faces whose least-squares split is
/// non-negative and exact to [`SPLIT_TOLERANCE`].
fn split_over_active_faces(p: &Polytope, z: &[f64; 3], n: &[f64; 3]) -> Option<Vec<f64>> {
    let active: Vec<usize> = p
        .normals()
        .iter()
        .zip(p.offsets())
        .enumerate()
        .filter(|(_, (a, b))| (vec3::dot(a, z) - **b).abs() <= ACTIVE_FACE_TOLERANCE)
        .map(|(i, _)| i)
        .collect();
    let k = active.len();
    let mut subsets: Vec<Vec<usize>> = Vec::new();
    for i in 0..k {
        subsets.push(vec![active[i]]);
    }
    for i in 0..k {
        for j in i + 1..k {
            subsets.push(vec![active[i], active[j]]);
        }
    }
    for i in 0..k {
        for j in i + 1..k {
            for l in j + 1..k {
                subsets.push(vec![active[i], active[j], active[l]]);
            }
        }
    }
    for subset in subsets {
        let cols: Vec<[f64; 3]> = subset.iter().map(|&i| p.normals()[i]).collect();
        let Some(weights) = least_squares_split(&cols, n) else {
            continue;
        };
        if weights.iter().any(|&w| w < -SPLIT_TOLERANCE) {
            continue;
        }
        let mut lambda = vec![0.0; p.num_faces()];
        let mut sum = [0.0; 3];
        for (&i, &w) in subset.iter().zip(&weights) {
            lambda[i] = w.max(0.0);
            sum = vec3::add(&sum, &vec3::scale(&p.normals()[i], lambda[i]));
        }
        if vec3::norm(&vec3::sub(&sum, n)) <= SPLIT_TOLERANCE {
            return Some(lambda);
        }
    }
    None
}

/// The least-squares weights `w` of `Σ w_j c_j ≈ n` for one to three columns,
/// from the normal equations (`None` when the columns are nearly dependent).
fn least_squares_split(cols: &[[f64; 3]], n: &[f64; 3]) -> Option<Vec<f64>> {
    let k = cols.len();
    let mut g = [[0.0; 4]; 3];
    for i in 0..k {
        for j in 0..k {
            g[i][j] = vec3::dot(&cols[i], &cols[j]);
        }
        g[i][3] = vec3::dot(&cols[i], n);
    }
    // Gaussian elimination with partial pivoting on the k × k Gram matrix.
    for c in 0..k {
        let piv = (c..k).max_by(|&a, &b| g[a][c].abs().total_cmp(&g[b][c].abs()))?;
        if g[piv][c].abs() < 1e-10 {
            return None;
        }
        g.swap(c, piv);
        for r in c + 1..k {
            let f = g[r][c] / g[c][c];
            for q in c..4 {
                g[r][q] -= f * g[c][q];
            }
        }
    }
    let mut w = vec![0.0; k];
    for c in (0..k).rev() {
        let s: f64 = (c + 1..k).map(|q| g[c][q] * w[q]).sum();
        w[c] = (g[c][3] - s) / g[c][c];
    }
    w.iter().all(|v| v.is_finite()).then_some(w)
}

/// Solves the dual problem of [`obca_dual_multipliers`] as an SOCP (Clarabel):
/// the reference, and the fallback for touching or overlapping sets. The
/// returned multipliers are cleaned to be exactly non-negative with
/// `‖A_Oᵀλ_O‖ ≤ 1` (the equality residual is reported).
pub fn obca_dual_multipliers_socp(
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

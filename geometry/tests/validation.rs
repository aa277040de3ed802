//! Bad input gives errors (not panics), and the Scalar-generic geometry blocks
//! (posed box H-representation, rotations, OBCA rows) differentiate correctly.

use polyfly_ad::{Dual, Dual2, Scalar};
use polyfly_geometry::obca::{obca_dual_multipliers, obca_rows};
use polyfly_geometry::vec3;
use polyfly_geometry::{
    body_box, box_h_rep_posed, BlockVar, BoxObcaBlock, GeometryError, OrientedBox, Polytope, Pose,
    PoseJet, RigidTransform,
};
use proptest::prelude::*;

fn cube() -> (Vec<[f64; 3]>, Vec<f64>) {
    (
        vec![
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
        ],
        vec![1.0; 6],
    )
}

#[test]
fn bad_polytopes_are_errors() {
    let (a, b) = cube();
    // Unbounded: drop the −z face (normals in a half-space).
    assert!(matches!(
        Polytope::new(
            &a[..1].iter().chain(&a[2..]).copied().collect::<Vec<_>>(),
            &[1.0; 5]
        ),
        Err(GeometryError::Unbounded { .. })
    ));
    // Unbounded: a slab (normals do not span 3-D).
    assert!(matches!(
        Polytope::new(
            &[
                [1.0, 0.0, 0.0],
                [-1.0, 0.0, 0.0],
                [2.0, 0.0, 0.0],
                [-2.0, 0.0, 0.0]
            ],
            &[1.0; 4]
        ),
        Err(GeometryError::Unbounded { .. })
    ));
    // Empty: z ≤ −2 and z ≥ −1.
    let mut b2 = b.clone();
    b2[0] = -2.0;
    assert!(matches!(
        Polytope::new(&a, &b2),
        Err(GeometryError::Empty { .. })
    ));
    // Degenerate: z ≤ 0 and z ≥ 0 (a flat square).
    let mut b3 = b.clone();
    b3[0] = 0.0;
    b3[1] = 0.0;
    assert!(matches!(
        Polytope::new(&a, &b3),
        Err(GeometryError::Degenerate { .. })
    ));
    // Zero row, NaN, mismatched sizes, too few rows.
    let mut a4 = a.clone();
    a4[3] = [0.0; 3];
    assert!(matches!(
        Polytope::new(&a4, &b),
        Err(GeometryError::ZeroRow { row: 3, .. })
    ));
    let mut a5 = a.clone();
    a5[2][1] = f64::NAN;
    assert!(matches!(
        Polytope::new(&a5, &b),
        Err(GeometryError::NonFinite { .. })
    ));
    let mut b6 = b.clone();
    b6[4] = f64::INFINITY;
    assert!(matches!(
        Polytope::new(&a, &b6),
        Err(GeometryError::NonFinite { .. })
    ));
    assert!(matches!(
        Polytope::new(&a, &b[..5]),
        Err(GeometryError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        Polytope::new(&a[..3], &b[..3]),
        Err(GeometryError::TooFewRows { rows: 3 })
    ));
}

#[test]
fn bad_boxes_and_poses_are_errors() {
    assert!(matches!(
        OrientedBox::axis_aligned([0.0; 3], [0.1, 0.0, 0.1]),
        Err(GeometryError::NonPositive { .. })
    ));
    assert!(matches!(
        OrientedBox::axis_aligned([0.0; 3], [0.1, -1.0, 0.1]),
        Err(GeometryError::NonPositive { .. })
    ));
    assert!(matches!(
        OrientedBox::axis_aligned([0.0; 3], [0.1, f64::NAN, 0.1]),
        Err(GeometryError::NonPositive { .. })
    ));
    assert!(matches!(
        OrientedBox::axis_aligned([f64::NAN, 0.0, 0.0], [0.1; 3]),
        Err(GeometryError::NonFinite { .. })
    ));
    assert!(matches!(
        body_box([0.0, 0.1, 0.1]),
        Err(GeometryError::NonPositive { .. })
    ));
    let skew = [[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(matches!(
        RigidTransform::new(skew, [0.0; 3]),
        Err(GeometryError::NotARotation { .. })
    ));
    let mirror = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
    assert!(matches!(
        RigidTransform::new(mirror, [0.0; 3]),
        Err(GeometryError::NotARotation { .. })
    ));
    let mut nan_rot = vec3::identity::<f64>();
    nan_rot[1][1] = f64::NAN;
    assert!(matches!(
        RigidTransform::new(nan_rot, [0.0; 3]),
        Err(GeometryError::NonFinite { .. })
    ));
    assert!(matches!(
        RigidTransform::from_translation([0.0, f64::INFINITY, 0.0]),
        Err(GeometryError::NonFinite { .. })
    ));
    assert!(matches!(
        RigidTransform::from_rpy([f64::NAN, 0.0, 0.0], [0.0; 3]),
        Err(GeometryError::NonFinite { .. })
    ));
    assert!(matches!(
        RigidTransform::from_axis_angle([0.0; 3], 1.0, [0.0; 3]),
        Err(GeometryError::NonPositive { .. })
    ));
    // Multiplier vectors of the wrong length.
    let body = body_box([0.1; 3]).unwrap();
    let obs = body_box([0.5; 3]).unwrap();
    let pose = Pose::<f64>::identity();
    assert!(matches!(
        obca_rows(&body, &obs, &pose, &[0.0; 5], &[0.0; 6]),
        Err(GeometryError::WrongLength { .. })
    ));
    // The dual SOCP is fine at overlap: bound 0.
    let d = obca_dual_multipliers(&body, &obs, &RigidTransform::identity()).unwrap();
    assert!(d.bound.abs() < 1e-7);
}

/// The posed box H-rep as a function of (roll, pitch, yaw, t): rows are `R n_i`
/// and offsets `h_i + R n_i · t`.
fn posed_rows<S: Scalar>(h: &[f64; 3], z: &[S; 6]) -> [S; 24] {
    let pose = Pose {
        rotation: vec3::rpy(z[0], z[1], z[2]),
        translation: [z[3], z[4], z[5]],
    };
    let (a, b) = box_h_rep_posed(h, &pose);
    let mut out = [S::cst(0.0); 24];
    for i in 0..6 {
        out[4 * i] = a[i][0];
        out[4 * i + 1] = a[i][1];
        out[4 * i + 2] = a[i][2];
        out[4 * i + 3] = b[i];
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn posed_box_rows_derivatives_vs_fd(
        h in prop::array::uniform3(0.05f64..1.0),
        z0 in prop::array::uniform6(-2.0f64..2.0),
    ) {
        let zd = Dual2::<6>::variables(z0);
        let out = posed_rows(&h, &zd);
        // The f64 value agrees with the validated OrientedBox.
        let tf = RigidTransform::from_rpy([z0[0], z0[1], z0[2]], [z0[3], z0[4], z0[5]]).unwrap();
        let (a_ref, b_ref) = OrientedBox::from_pose(h, &tf).unwrap().h_rep();
        for i in 0..6 {
            for k in 0..3 { prop_assert!((out[4 * i + k].value() - a_ref[i][k]).abs() < 1e-12); }
            prop_assert!((out[4 * i + 3].value() - b_ref[i]).abs() < 1e-12);
        }
        let step = 1e-5;
        for i in 0..6 {
            let (mut zp, mut zm) = (z0, z0);
            zp[i] += step;
            zm[i] -= step;
            let (fp, fm) = (posed_rows(&h, &zp), posed_rows(&h, &zm));
            let (gp, gm) = (posed_rows(&h, &Dual::<6>::variables(zp)), posed_rows(&h, &Dual::<6>::variables(zm)));
            for r in 0..24 {
                let fd = (fp[r] - fm[r]) / (2.0 * step);
                prop_assert!((fd - out[r].gradient()[i]).abs() < 1e-7 * (1.0 + fd.abs()));
                for j in 0..6 {
                    let fd2 = (gp[r].gradient()[j] - gm[r].gradient()[j]) / (2.0 * step);
                    prop_assert!((fd2 - out[r].hessian_entry(i, j)).abs() < 1e-6 * (1.0 + fd2.abs()));
                }
            }
        }
    }

    /// The generic OBCA rows with a pose parametrised by (rpy, t) and all
    /// multipliers: Dual2 against central differences, and the fast block with a
    /// `BoxObcaBlock` on a `PoseJet` against Dual2.
    #[test]
    fn obca_rows_derivatives_vs_fd(
        z0 in prop::array::uniform6(-2.0f64..2.0),
        lam in prop::array::uniform12(0.0f64..1.0),
        p in prop::array::uniform3(-1.0f64..1.0),
        y in prop::array::uniform5(-1.0f64..1.0),
    ) {
        let body = body_box([0.2, 0.1, 0.05]).unwrap();
        let obs = OrientedBox::new([0.5, -0.3, 1.0], [0.3, 0.7, 0.2], vec3::rpy(0.3, -0.2, 0.9)).unwrap().to_polytope();
        let rows = |z: &[f64; 18]| -> [f64; 5] {
            let pose = Pose { rotation: vec3::rpy(z[0], z[1], z[2]), translation: [z[3], z[4], z[5]] };
            obca_rows(&body, &obs, &pose, &z[6..12], &z[12..18]).unwrap()
        };
        let mut x0 = [0.0; 18];
        x0[..6].copy_from_slice(&z0);
        x0[6..].copy_from_slice(&lam);
        let xd = Dual2::<18>::variables(x0);
        let pose_d = Pose { rotation: vec3::rpy(xd[0], xd[1], xd[2]), translation: [xd[3], xd[4], xd[5]] };
        let rd = obca_rows(&body, &obs, &pose_d, &xd[6..12], &xd[12..18]).unwrap();
        let step = 1e-5;
        for i in 0..18 {
            let (mut xp, mut xm) = (x0, x0);
            xp[i] += step;
            xm[i] -= step;
            let (fp, fm) = (rows(&xp), rows(&xm));
            let f0 = rows(&x0);
            for r in 0..5 {
                let fd = (fp[r] - fm[r]) / (2.0 * step);
                prop_assert!((fd - rd[r].gradient()[i]).abs() < 1e-7 * (1.0 + fd.abs()));
                let fd2 = (fp[r] - 2.0 * f0[r] + fm[r]) / (step * step);
                prop_assert!((fd2 - rd[r].hessian_entry(i, i)).abs() < 1e-3 * (1.0 + fd2.abs()));
            }
        }
        // Fast block: θ = rpy angles, translation t = p + (θ-dependent offset).
        let theta = [z0[0], z0[1], z0[2]];
        let th = Dual2::<3>::variables(theta);
        let rot = vec3::rpy(th[0], th[1], th[2]);
        let off = [th[0] * th[1], th[2].sin(), th[0].cos()];
        let jet = PoseJet::<3>::from_dual(&p, &off, &rot, true, true);
        let block = BoxObcaBlock::new(obs.normals(), obs.offsets(), &[0.2, 0.1, 0.05]);
        // Reference: the generic rows over (p, θ, λ) with Dual2<18>.
        let mut w0 = [0.0; 18];
        w0[..3].copy_from_slice(&p);
        w0[3..6].copy_from_slice(&theta);
        w0[6..].copy_from_slice(&lam);
        let wd = Dual2::<18>::variables(w0);
        let th = [wd[3], wd[4], wd[5]];
        let pose = Pose {
            rotation: vec3::rpy(th[0], th[1], th[2]),
            translation: [wd[0] + th[0] * th[1], wd[1] + th[2].sin(), wd[2] + th[0].cos()],
        };
        let reference = obca_rows(&body, &obs, &pose, &wd[6..12], &wd[12..18]).unwrap();
        let col = |v: BlockVar| match v {
            BlockVar::Position(d) => d,
            BlockVar::Theta(k) => 3 + k,
            BlockVar::LambdaObstacle(j) => 6 + j,
            BlockVar::LambdaBody(f) => 12 + f,
        };
        let values = block.values(&jet, &lam[..6], &lam[6..]);
        for r in 0..5 {
            prop_assert!((values[r] - reference[r].re()).abs() < 1e-12);
        }
        let mut jac = [[0.0; 18]; 5];
        block.jacobian(&jet, &lam[..6], |r, v, x| jac[r][col(v)] += x);
        for r in 0..5 {
            for c in 0..18 {
                prop_assert!((jac[r][c] - reference[r].gradient()[c]).abs() < 1e-10, "J[{r}][{c}]");
            }
        }
        let mut hess = [[0.0; 18]; 18];
        let mut tt = [[0.0; 3]; 3];
        block.hessian(&jet, &lam[..6], &y, &mut tt, |a, b, x| {
            let (i, j) = (col(a), col(b));
            hess[i][j] += x;
            if i != j {
                hess[j][i] += x;
            }
        });
        for k in 0..3 {
            for l in 0..3 {
                hess[3 + k][3 + l] += tt[k][l];
            }
        }
        for i in 0..18 {
            for j in 0..18 {
                let h: f64 = (0..5).map(|k| y[k] * reference[k].hessian_entry(i, j)).sum();
                prop_assert!((hess[i][j] - h).abs() < 1e-9, "H[{i}][{j}] {} vs {h}", hess[i][j]);
            }
        }
    }
}

//! The fast OBCA block (pose jets + closed-form rows) against the generic rows
//! composed with the generic pose map, differentiated by `Dual2` and by central
//! finite differences.
#![allow(clippy::needless_range_loop)]

use polyfly_ad::{Dual, Dual2, Scalar};
use polyfly_dynamics::{
    body_pose_jets, body_poses, body_shapes, single_box, single_box_jet, RobotParams,
};
use polyfly_geometry::obca::{obca_rows, ObcaPair, OBCA_ROWS};
use polyfly_geometry::{body_box, OrientedBox, Polytope, PoseJet, RigidTransform};
use proptest::prelude::*;

const NV: usize = 18; // p(3), a(3), λ_O(6), λ_B(6)

fn obstacle(rpy: [f64; 3], c: [f64; 3], size: [f64; 3]) -> Polytope {
    let tf = RigidTransform::from_rpy(rpy, c).unwrap();
    OrientedBox::from_center_size(c, size, *tf.rotation())
        .unwrap()
        .to_polytope()
}

/// The rows as a function of all 18 local variables, through the generic pose map.
fn rows_generic<S: Scalar>(
    params: &RobotParams,
    part: usize,
    body: &Polytope,
    obs: &Polytope,
    z: &[S; NV],
    single: Option<f64>,
) -> [S; OBCA_ROWS] {
    let p = [z[0], z[1], z[2]];
    let a = [z[3], z[4], z[5]];
    let pose = match single {
        Some(e) => single_box(params, e, &p, &a).1,
        None => *body_poses(params, &p, &a).get(polyfly_dynamics::BodyPart::ALL[part]),
    };
    obca_rows(body, obs, &pose, &z[6..12], &z[12..18]).unwrap()
}

#[allow(clippy::too_many_arguments)]
fn check_block(
    params: &RobotParams,
    part: usize,
    body: &Polytope,
    jet: &PoseJet,
    obs: &Polytope,
    z0: [f64; NV],
    y: [f64; 5],
    single: Option<f64>,
) {
    let has_theta = jet.depends_on_theta;
    let pair = ObcaPair::new(body, obs, has_theta);
    let lay = *pair.layout();
    // Map local column -> index in z.
    let col_to_z = |c: usize| -> usize {
        if c < 3 || (has_theta && c < 6) {
            c
        } else {
            let off = if has_theta { 0 } else { 3 };
            c + off
        }
    };
    assert_eq!(lay.num_vars(), if has_theta { 18 } else { 15 });
    let mut jac = vec![0.0; pair.jacobian_pattern().len()];
    let mut hess = vec![0.0; pair.hessian_pattern().len()];
    let vals = pair
        .evaluate(jet, &z0[6..12], &z0[12..18], &y, &mut jac, &mut hess)
        .unwrap();

    // Dual2 reference.
    let zd = Dual2::<NV>::variables(z0);
    let rd = rows_generic(params, part, body, obs, &zd, single);
    let mut jac_ref = [[0.0; NV]; 5];
    let mut hl = [[0.0; NV]; NV];
    for r in 0..5 {
        assert!((vals[r] - rd[r].value()).abs() < 1e-12, "row {r} value");
        jac_ref[r] = *rd[r].gradient();
        let h = rd[r].hessian();
        for i in 0..NV {
            for j in 0..NV {
                hl[i][j] += y[r] * h[i][j];
            }
        }
    }
    // Every pattern entry matches; every entry outside the pattern is zero.
    let mut jac_dense = [[0.0; NV]; 5];
    for (&(r, c), v) in pair.jacobian_pattern().iter().zip(&jac) {
        jac_dense[r][col_to_z(c)] = *v;
    }
    for r in 0..5 {
        for i in 0..NV {
            assert!(
                (jac_dense[r][i] - jac_ref[r][i]).abs() < 1e-10,
                "jac row {r} var {i}: {} vs {}",
                jac_dense[r][i],
                jac_ref[r][i]
            );
        }
    }
    let mut h_dense = [[0.0; NV]; NV];
    for (&(r, c), v) in pair.hessian_pattern().iter().zip(&hess) {
        assert!(r >= c, "lower triangle");
        h_dense[col_to_z(r)][col_to_z(c)] = *v;
    }
    for i in 0..NV {
        for j in 0..=i {
            assert!(
                (h_dense[i][j] - hl[i][j]).abs() < 1e-9,
                "hess ({i},{j}): {} vs {}",
                h_dense[i][j],
                hl[i][j]
            );
        }
    }

    // Central finite differences of the f64 rows (first order) and of the
    // Dual gradients (second order) check the Dual2 reference itself.
    let hstep = 1e-6;
    for i in 0..NV {
        let (mut zp, mut zm) = (z0, z0);
        zp[i] += hstep;
        zm[i] -= hstep;
        let fp = rows_generic(params, part, body, obs, &zp, single);
        let fm = rows_generic(params, part, body, obs, &zm, single);
        let gp = rows_generic(params, part, body, obs, &Dual::<NV>::variables(zp), single);
        let gm = rows_generic(params, part, body, obs, &Dual::<NV>::variables(zm), single);
        for r in 0..5 {
            let fd = (fp[r] - fm[r]) / (2.0 * hstep);
            assert!(
                (fd - jac_ref[r][i]).abs() < 1e-6 * (1.0 + fd.abs()),
                "FD jac row {r} var {i}: {fd} vs {}",
                jac_ref[r][i]
            );
        }
        for j in 0..NV {
            let mut fd = 0.0;
            for r in 0..5 {
                fd += y[r] * (gp[r].gradient()[j] - gm[r].gradient()[j]) / (2.0 * hstep);
            }
            let reference = if i >= j { hl[i][j] } else { hl[j][i] };
            assert!(
                (fd - reference).abs() < 1e-5 * (1.0 + fd.abs()),
                "FD hess ({i},{j}): {fd} vs {reference}"
            );
        }
    }
}

fn arb_z() -> impl Strategy<Value = [f64; NV]> {
    (
        prop::array::uniform3(-2.0f64..2.0),
        prop::array::uniform3(-3.0f64..3.0),
        prop::array::uniform6(0.0f64..1.0),
        prop::array::uniform6(0.0f64..1.0),
    )
        .prop_map(|(p, a, lo, lb)| {
            let mut z = [0.0; NV];
            z[..3].copy_from_slice(&p);
            z[3..6].copy_from_slice(&a);
            z[6..12].copy_from_slice(&lo);
            z[12..].copy_from_slice(&lb);
            z
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn fast_block_matches_dual2_and_fd(
        z in arb_z(),
        y in prop::array::uniform5(-2.0f64..2.0),
        rpy in prop::array::uniform3(-1.0f64..1.0),
        c in prop::array::uniform3(-2.0f64..2.0),
        size in prop::array::uniform3(0.1f64..2.0),
    ) {
        let params = RobotParams::default();
        let obs = obstacle(rpy, c, size);
        let shapes = body_shapes(&params).unwrap();
        let p = [z[0], z[1], z[2]];
        let a = [z[3], z[4], z[5]];
        let jets = body_pose_jets(&params, &p, &a).unwrap();
        for part in 0..3 {
            check_block(&params, part, &shapes[part], &jets[part], &obs, z, y, None);
        }
        let reach = 0.025;
        let (half, jet) = single_box_jet(&params, reach, &p, &a).unwrap();
        check_block(&params, 0, &body_box(half).unwrap(), &jet, &obs, z, y, Some(reach));
    }
}

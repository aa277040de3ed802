//! ZOH step, trajectory sampling, the quasi-static map at hover, and bad input.
#![allow(clippy::needless_range_loop)]

use polyfly_ad::{Dual, Dual2, Scalar};
use polyfly_dynamics::quasi_static::{attitude_from_thrust_axis, attitude_yaw0};
use polyfly_dynamics::{
    quasi_static_checked, true_parts, zoh_step, DynamicsError, JerkTrajectory, RobotParams,
};
use proptest::prelude::*;

fn arb_state() -> impl Strategy<Value = [f64; 9]> {
    prop::array::uniform9(-3.0f64..3.0)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// k steps of h/k with the same jerk equal one step of h.
    #[test]
    fn zoh_composition(x in arb_state(), u in prop::array::uniform3(-10.0f64..10.0), h in 0.01f64..0.5, k in 2usize..12) {
        let one = zoh_step(&x, &u, h);
        let mut many = x;
        for _ in 0..k {
            many = zoh_step(&many, &u, h / k as f64);
        }
        for i in 0..9 {
            prop_assert!((one[i] - many[i]).abs() <= 1e-12 * (1.0 + one[i].abs()), "component {i}: {} vs {}", one[i], many[i]);
        }
    }

    /// The ZOH step is the exact flow: its time derivative is the vector field.
    #[test]
    fn zoh_is_the_flow(x in arb_state(), u in prop::array::uniform3(-10.0f64..10.0), h in 0.01f64..0.5) {
        let ud = [Dual::<1>::constant(u[0]), Dual::<1>::constant(u[1]), Dual::<1>::constant(u[2])];
        let xd: [Dual<1>; 9] = std::array::from_fn(|i| Dual::<1>::constant(x[i]));
        let xh = zoh_step(&xd, &ud, Dual::<1>::variable(h, 0));
        for k in 0..3 {
            prop_assert!((xh[k].derivative(0) - xh[3 + k].value()).abs() < 1e-12);
            prop_assert!((xh[3 + k].derivative(0) - xh[6 + k].value()).abs() < 1e-12);
            prop_assert!((xh[6 + k].derivative(0) - u[k]).abs() < 1e-12);
        }
    }

    /// Dual2 derivatives of the ZOH step in (x, u, h) against central differences.
    #[test]
    fn zoh_derivatives_vs_fd(x in arb_state(), u in prop::array::uniform3(-10.0f64..10.0), h in 0.01f64..0.5) {
        let mut z0 = [0.0; 13];
        z0[..9].copy_from_slice(&x);
        z0[9..12].copy_from_slice(&u);
        z0[12] = h;
        let f = |z: &[f64; 13]| zoh_step(&[z[0], z[1], z[2], z[3], z[4], z[5], z[6], z[7], z[8]], &[z[9], z[10], z[11]], z[12]);
        let zd = Dual2::<13>::variables(z0);
        let out = zoh_step(&std::array::from_fn(|i| zd[i]), &[zd[9], zd[10], zd[11]], zd[12]);
        let step = 1e-5;
        for i in 0..13 {
            let (mut zp, mut zm) = (z0, z0);
            zp[i] += step;
            zm[i] -= step;
            let (fp, fm) = (f(&zp), f(&zm));
            for c in 0..9 {
                let fd = (fp[c] - fm[c]) / (2.0 * step);
                prop_assert!((fd - out[c].gradient()[i]).abs() < 1e-6 * (1.0 + fd.abs()));
            }
            // second order: d²/dz_i² by the three-point stencil
            let f0 = f(&z0);
            for c in 0..9 {
                let fd2 = (fp[c] - 2.0 * f0[c] + fm[c]) / (step * step);
                prop_assert!((fd2 - out[c].hessian_entry(i, i)).abs() < 1e-3 * (1.0 + fd2.abs()), "c {c} i {i}: {fd2} vs {}", out[c].hessian_entry(i, i));
            }
        }
    }

    /// Sampling inside a step propagates exactly from the step's knot, and
    /// agrees with the next knot at the step end.
    #[test]
    fn sampling_continuity(x in arb_state(), jerks in prop::collection::vec(prop::array::uniform3(-10.0f64..10.0), 1..6), h in 0.02f64..0.2) {
        let n = jerks.len();
        let traj = JerkTrajectory::integrate(x, jerks.clone(), vec![h; n]).unwrap();
        for i in 0..n {
            let end = traj.state_in_step(i, h).unwrap();
            let next = traj.knots()[i + 1];
            for c in 0..9 {
                prop_assert!((end[c] - next[c]).abs() < 1e-12 * (1.0 + next[c].abs()));
            }
            let t_mid = traj.knot_time(i).unwrap() + 0.3 * h;
            let (s, u) = traj.sample(t_mid).unwrap();
            let direct = zoh_step(&traj.knots()[i], &jerks[i], 0.3 * h);
            prop_assert_eq!(u, jerks[i]);
            for c in 0..9 {
                prop_assert!((s[c] - direct[c]).abs() < 1e-12 * (1.0 + direct[c].abs()));
            }
        }
        prop_assert_eq!(traj.dense_samples(4).len(), 4 * n + 1);
    }
}

#[test]
fn hover_gives_vertical_cable_and_identity_attitude() {
    let params = RobotParams::default();
    let p = [0.3, -1.2, 0.4];
    let qs = quasi_static_checked(&params, &p, &[0.0; 3]).unwrap();
    assert_eq!(qs.cable_direction, [0.0, 0.0, -1.0]);
    let eye = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    assert_eq!(qs.quad_attitude, eye);
    let lq = params.cable_length + params.quad_half_extents[2];
    assert_eq!(qs.quad_position, [p[0], p[1], p[2] + lq]);
    assert!((qs.thrust - params.total_mass() * params.gravity).abs() < 1e-12);
    assert!((qs.tension - params.payload_mass * params.gravity).abs() < 1e-12);
    let [payload, cable, quad] = <[_; 3]>::try_from(true_parts(&params)).unwrap();
    let g = params.gravity;
    assert_eq!(quad.pose(&p, &[0.0; 3], g).rotation, eye);
    assert_eq!(payload.pose(&p, &[0.0; 3], g).rotation, eye);
    let cable_pose = cable.pose(&p, &[0.0; 3], g);
    let rc = cable_pose.rotation;
    let s = (1.0f64 / (1.0 + 1e-5)).sqrt();
    let expected = [
        [1.0 / (1.0f64 + 1e-5).sqrt(), 0.0, 0.0],
        [0.0, -s, 0.0],
        [0.0, 0.0, -1.0],
    ];
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (rc[i][j] - expected[i][j]).abs() < 1e-15,
                "cable frame ({i},{j})"
            );
        }
    }
    assert_eq!(
        cable_pose.translation,
        [p[0], p[1], p[2] + 0.5 * params.cable_length]
    );
}

#[test]
fn attitude_is_a_rotation_with_b3_along_thrust() {
    let params = RobotParams::default();
    for a in [[2.0, -1.0, 0.5], [-3.0, 3.0, -3.0], [0.1, 2.5, 1.0]] {
        let qs = quasi_static_checked(&params, &[0.0; 3], &a).unwrap();
        let r = qs.quad_attitude;
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
        }
        let q = qs.cable_direction;
        for k in 0..3 {
            assert!((r[k][2] + q[k]).abs() < 1e-15);
        }
        // b1 has no y component (yaw 0 with b2d = e2) and the generic yaw version agrees at ψ = 0.
        assert_eq!(r[1][0], 0.0);
        let b3 = [r[0][2], r[1][2], r[2][2]];
        let r2 = attitude_from_thrust_axis(&b3, 0.0);
        let r3 = attitude_yaw0(&b3);
        for i in 0..3 {
            for j in 0..3 {
                assert!((r2[i][j] - r3[i][j]).abs() < 1e-15);
            }
        }
    }
}

#[test]
fn bad_inputs_are_errors() {
    let params = RobotParams::default();
    assert!(matches!(
        quasi_static_checked(&params, &[0.0; 3], &[0.0, 0.0, -params.gravity]),
        Err(DynamicsError::FreeFall { .. })
    ));
    assert!(matches!(
        quasi_static_checked(&params, &[f64::NAN, 0.0, 0.0], &[0.0; 3]),
        Err(DynamicsError::NonFinite { .. })
    ));
    assert!(matches!(
        quasi_static_checked(&params, &[0.0; 3], &[0.0, 5.0, -params.gravity]),
        Err(DynamicsError::AttitudeSingular { .. })
    ));
    let mut bad = params;
    bad.cable_length = -0.1;
    assert!(matches!(
        quasi_static_checked(&bad, &[0.0; 3], &[0.0; 3]),
        Err(DynamicsError::InvalidParameter { .. })
    ));
    bad = params;
    bad.quad_half_extents[1] = 0.0;
    assert!(bad.validate().is_err());
    assert!(matches!(
        JerkTrajectory::new(vec![[0.0; 9]; 3], vec![[0.0; 3]; 2], vec![0.1, -0.1]),
        Err(DynamicsError::InvalidStep { .. })
    ));
    assert!(matches!(
        JerkTrajectory::new(vec![[0.0; 9]; 2], vec![[0.0; 3]; 2], vec![0.1, 0.1]),
        Err(DynamicsError::TrajectoryShape { .. })
    ));
    let traj = JerkTrajectory::new(vec![[0.0; 9]; 2], vec![[0.0; 3]], vec![0.1]).unwrap();
    assert!(matches!(
        traj.sample(0.2),
        Err(DynamicsError::TimeOutOfRange { .. })
    ));
    assert!(matches!(
        traj.sample(f64::NAN),
        Err(DynamicsError::TimeOutOfRange { .. })
    ));
}

proptest! {
    /// The closed-form ZOH Jacobian and weighted Hessian (what the planner NLP
    /// runs) equal the second-order AD of the generic `zoh_step`.
    #[test]
    fn zoh_closed_forms_match_ad(
        x in arb_state(),
        u in prop::array::uniform3(-10.0f64..10.0),
        h in 0.01f64..0.5,
        y in prop::array::uniform9(-3.0f64..3.0),
    ) {
        use polyfly_dynamics::{zoh_jacobian, zoh_weighted_hessian};
        // Inputs 0..9 the state, 9..12 the jerk, 12 the step.
        let mut z = [0.0; 13];
        z[..9].copy_from_slice(&x);
        z[9..12].copy_from_slice(&u);
        z[12] = h;
        let v = Dual2::<13>::variables(z);
        let xs: [Dual2<13>; 9] = std::array::from_fn(|i| v[i]);
        let us = [v[9], v[10], v[11]];
        let step = zoh_step(&xs, &us, v[12]);
        let jac = zoh_jacobian(&x, &u, h);
        let tol = |a: f64| 1e-12 * (1.0 + a.abs());
        for d in 0..3 {
            let gp = step[d].gradient();
            let gv = step[3 + d].gradient();
            let ga = step[6 + d].gradient();
            prop_assert!((gp[3 + d] - jac.h).abs() < tol(jac.h));
            prop_assert!((gp[6 + d] - jac.h2).abs() < tol(jac.h2));
            prop_assert!((gp[9 + d] - jac.h3).abs() < tol(jac.h3));
            prop_assert!((gv[6 + d] - jac.h).abs() < tol(jac.h));
            prop_assert!((gv[9 + d] - jac.h2).abs() < tol(jac.h2));
            prop_assert!((ga[9 + d] - jac.h).abs() < tol(jac.h));
            for (j, g) in [gp, gv, ga].iter().enumerate() {
                prop_assert!((g[12] - jac.d_h[3 * j + d]).abs() < tol(g[12]));
                prop_assert!((g[d + 3 * j] - 1.0).abs() < 1e-15);
            }
        }
        let mut lag = Dual2::<13>::cst(0.0);
        for j in 0..9 {
            lag += step[j] * y[j];
        }
        let hh = lag.hessian();
        let closed = zoh_weighted_hessian(&y, &x, &u, h);
        for d in 0..3 {
            prop_assert!((hh[12][3 + d] - closed.h_v[d]).abs() < tol(closed.h_v[d]));
            prop_assert!((hh[12][6 + d] - closed.h_a[d]).abs() < tol(closed.h_a[d]));
            prop_assert!((hh[12][9 + d] - closed.h_u[d]).abs() < tol(closed.h_u[d]));
        }
        prop_assert!((hh[12][12] - closed.h_h).abs() < tol(closed.h_h));
        // Nothing else: all other second derivatives vanish.
        for i in 0..12 {
            for j in 0..12 {
                prop_assert!(hh[i][j] == 0.0);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The Bernstein form with the inner control points reproduces the motion of
    /// the step (de Casteljau against `zoh_step` at random τ), so the convex-hull
    /// bound it gives is a bound of the true motion.
    #[test]
    fn inner_control_points_are_the_bernstein_form(
        x in arb_state(),
        u in prop::array::uniform3(-10.0f64..10.0),
        h in 0.01f64..0.5,
        s in 0.0f64..1.0,
    ) {
        let inner = polyfly_dynamics::zoh_inner_control_points(&x, h);
        let end = zoh_step(&x, &u, h);
        let at = zoh_step(&x, &u, s * h);
        let lerp = |a: f64, b: f64| a + s * (b - a);
        for d in 0..3 {
            let [b1, b2, c1] = inner[d];
            // cubic: p_k, b1, b2, p_{k+1}
            let (q0, q1, q2) = (lerp(x[d], b1), lerp(b1, b2), lerp(b2, end[d]));
            let (r0, r1) = (lerp(q0, q1), lerp(q1, q2));
            let p = lerp(r0, r1);
            prop_assert!((p - at[d]).abs() <= 1e-12 * (1.0 + at[d].abs()), "p {p} vs {}", at[d]);
            // quadratic: v_k, c1, v_{k+1}
            let v = lerp(lerp(x[3 + d], c1), lerp(c1, end[3 + d]));
            prop_assert!((v - at[3 + d]).abs() <= 1e-12 * (1.0 + at[3 + d].abs()), "v {v} vs {}", at[3 + d]);
        }
    }
}

//! Dual-number derivatives of the Scalar-generic dynamics blocks (pose map,
//! quasi-static map, single box, full model) against central finite
//! differences, first and second order.

use polyfly_ad::{Dual, Dual2, Scalar};
use polyfly_dynamics::{
    full_dynamics, quasi_static, single_box, true_parts, FullInput, FullState, RobotParams,
};
use proptest::prelude::*;

/// Flattens everything the pose/quasi-static maps produce at (p, a).
fn pose_outputs<S: Scalar>(params: &RobotParams, z: &[S; 6]) -> Vec<S> {
    let p = [z[0], z[1], z[2]];
    let a = [z[3], z[4], z[5]];
    let mut out = Vec::new();
    let mut parts = true_parts(params);
    parts.push(single_box(params));
    for part in &parts {
        let pose = part.pose(&p, &a, params.gravity);
        out.extend_from_slice(&pose.translation);
        for row in pose.rotation {
            out.extend_from_slice(&row);
        }
    }
    let qs = quasi_static(params, &p, &a);
    out.extend_from_slice(&qs.cable_direction);
    out.extend_from_slice(&qs.quad_position);
    out.push(qs.thrust);
    out.push(qs.tension);
    out
}

/// Check a generic function `f: ℝ^N → ℝ^m` at `z0`: Dual2 gradient and Hessian
/// against central differences of f64 values and of Dual gradients.
fn check_generic<const N: usize>(
    z0: [f64; N],
    f64_fn: impl Fn(&[f64; N]) -> Vec<f64>,
    dual_fn: impl Fn(&[Dual<N>; N]) -> Vec<Dual<N>>,
    dual2_fn: impl Fn(&[Dual2<N>; N]) -> Vec<Dual2<N>>,
) -> Result<(), TestCaseError> {
    let out = dual2_fn(&Dual2::<N>::variables(z0));
    let base = f64_fn(&z0);
    prop_assert_eq!(out.len(), base.len());
    for (o, b) in out.iter().zip(&base) {
        prop_assert!((o.value() - b).abs() < 1e-12);
    }
    let h = 1e-6;
    for i in 0..N {
        let (mut zp, mut zm) = (z0, z0);
        zp[i] += h;
        zm[i] -= h;
        let (fp, fm) = (f64_fn(&zp), f64_fn(&zm));
        let (gp, gm) = (
            dual_fn(&Dual::<N>::variables(zp)),
            dual_fn(&Dual::<N>::variables(zm)),
        );
        for r in 0..out.len() {
            let fd = (fp[r] - fm[r]) / (2.0 * h);
            prop_assert!(
                (fd - out[r].gradient()[i]).abs() < 1e-6 * (1.0 + fd.abs()),
                "output {r} d/dz{i}: FD {fd} vs {}",
                out[r].gradient()[i]
            );
            for j in 0..N {
                let fd2 = (gp[r].gradient()[j] - gm[r].gradient()[j]) / (2.0 * h);
                prop_assert!(
                    (fd2 - out[r].hessian_entry(i, j)).abs() < 1e-5 * (1.0 + fd2.abs()),
                    "output {r} d²/dz{i}dz{j}: FD {fd2} vs {}",
                    out[r].hessian_entry(i, j)
                );
            }
        }
    }
    Ok(())
}

fn full_outputs<S: Scalar>(params: &RobotParams, z: &[S; 8]) -> Vec<S> {
    // A state parametrised by 8 numbers: q̇ (2 free comps + q from angles), Ω, thrust, a moment.
    let (th, ph) = (z[0], z[1]);
    let q = [th.sin() * ph.cos(), th.sin() * ph.sin(), -th.cos()];
    let x = FullState {
        payload_position: [S::cst(0.1), S::cst(0.2), S::cst(0.3)],
        payload_velocity: [z[2], S::cst(0.5), S::cst(-0.2)],
        cable_direction: q,
        cable_direction_rate: [z[3], z[4], S::cst(0.1)],
        attitude: polyfly_geometry::vec3::rpy(z[5], S::cst(0.1), S::cst(-0.2)),
        body_rates: [z[6], S::cst(0.3), S::cst(-0.4)],
    };
    let u = FullInput {
        thrust: z[7],
        moments: [S::cst(0.01), z[6] * 0.02, S::cst(-0.01)],
    };
    let d = full_dynamics(params, &x, &u);
    let mut out = Vec::new();
    for v in [
        d.payload_position,
        d.payload_velocity,
        d.cable_direction,
        d.cable_direction_rate,
        d.body_rates,
    ] {
        out.extend_from_slice(&v);
    }
    for row in d.attitude {
        out.extend_from_slice(&row);
    }
    out.push(polyfly_dynamics::cable_tension(params, &x, u.thrust));
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn pose_maps_derivatives_vs_fd(p in prop::array::uniform3(-2.0f64..2.0), a in prop::array::uniform3(-3.0f64..3.0)) {
        let params = RobotParams::default();
        let z0 = [p[0], p[1], p[2], a[0], a[1], a[2]];
        check_generic(z0, |z| pose_outputs(&params, z), |z| pose_outputs(&params, z), |z| pose_outputs(&params, z))?;
    }

    #[test]
    fn full_model_derivatives_vs_fd(z in prop::array::uniform8(-0.6f64..0.6), thrust in 5.0f64..15.0) {
        let params = RobotParams::default();
        let mut z0 = z;
        z0[7] = thrust;
        check_generic(z0, |z| full_outputs(&params, z), |z| full_outputs(&params, z), |z| full_outputs(&params, z))?;
    }
}

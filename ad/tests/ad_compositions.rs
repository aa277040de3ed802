//! Compositions of the kind the planner evaluates: the rotation matrix of an
//! axis-angle with a normalised axis, a zero-order-hold triple-integrator step,
//! and an OBCA-type bilinear term. Jacobians (`Dual`) and Lagrangian Hessians
//! (`Dual2`) against num-dual 0.15 and finite differences at random points.

mod ad_support;

use ad_support::*;
use polyfly_ad::Scalar;
use proptest::prelude::*;

/// Rotation by angle `x[3]` about the axis `x[0..3] / |x[0..3]|` (Rodrigues),
/// as the 9 entries of R in row-major order.
struct AxisAngleRotation;
impl TestVecFn<4, 9> for AxisAngleRotation {
    fn eval<S: Scalar>(&self, x: &[S; 4]) -> [S; 9] {
        let norm = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
        let a = [x[0] / norm, x[1] / norm, x[2] / norm];
        let (s, c) = x[3].sin_cos();
        let one_minus_c = S::cst(1.0) - c;
        let cross = [
            [S::cst(0.0), -a[2], a[1]],
            [a[2], S::cst(0.0), -a[0]],
            [-a[1], a[0], S::cst(0.0)],
        ];
        std::array::from_fn(|k| {
            let (i, j) = (k / 3, k % 3);
            let diag = if i == j { c } else { S::cst(0.0) };
            diag + s * cross[i][j] + one_minus_c * a[i] * a[j]
        })
    }
}

/// One zero-order-hold step of a 3-D triple integrator: state (p, v, a) ∈ ℝ⁹,
/// jerk j ∈ ℝ³ held over the step dt = x[12] > 0.
struct TripleIntegratorStep;
impl TestVecFn<13, 9> for TripleIntegratorStep {
    fn eval<S: Scalar>(&self, x: &[S; 13]) -> [S; 9] {
        let dt = x[12];
        let dt2 = dt * dt;
        let dt3 = dt2 * dt;
        let mut out = [S::cst(0.0); 9];
        for d in 0..3 {
            let (p, v, a, j) = (x[d], x[3 + d], x[6 + d], x[9 + d]);
            out[d] = p + v * dt + a * dt2 * 0.5 + j * dt3 / 6.0;
            out[3 + d] = v + a * dt + j * dt2 * 0.5;
            out[6 + d] = a + j * dt;
        }
        out
    }
}

/// OBCA-type rows for a planar body pose (px, py, θ) and 4 + 4 dual variables λ, μ:
/// `(A t − b)ᵀλ − gᵀμ`, `Gᵀμ + Rᵀ Aᵀλ` (2 rows) and `‖Aᵀλ‖²`.
struct Obca;
const OBCA_A: [[f64; 2]; 4] = [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]];
const OBCA_B: [f64; 4] = [1.0, 2.0, 0.5, 1.5];
const OBCA_G: [[f64; 2]; 4] = [[0.8, 0.6], [-0.6, 0.8], [-0.8, -0.6], [0.6, -0.8]];
const OBCA_GV: [f64; 4] = [0.3, 0.2, 0.3, 0.2];
impl TestVecFn<11, 4> for Obca {
    fn eval<S: Scalar>(&self, w: &[S; 11]) -> [S; 4] {
        let (px, py) = (w[0], w[1]);
        let (s, c) = w[2].sin_cos();
        let mut dist = S::cst(0.0);
        let mut atl = [S::cst(0.0); 2];
        for i in 0..4 {
            let (lam, mu) = (w[3 + i], w[7 + i]);
            dist += (px * OBCA_A[i][0] + py * OBCA_A[i][1] - OBCA_B[i]) * lam - mu * OBCA_GV[i];
            atl[0] += lam * OBCA_A[i][0];
            atl[1] += lam * OBCA_A[i][1];
        }
        let mut e0 = atl[0] * c + atl[1] * s;
        let mut e1 = atl[1] * c - atl[0] * s;
        for i in 0..4 {
            e0 += w[7 + i] * OBCA_G[i][0];
            e1 += w[7 + i] * OBCA_G[i][1];
        }
        [dist, e0, e1, atl[0] * atl[0] + atl[1] * atl[1]]
    }
}

/// Jacobian and weighted Hessian checks of a vector function at one point.
fn check_vec_fn<F: TestVecFn<N, M>, const N: usize, const M: usize>(
    f: &F,
    x: &[f64; N],
    w: [f64; M],
) -> Result<(), String> {
    let (v, j) = ours_jac(f, x);
    let (vn, jn) = nd_jac(f, x);
    let plain = f.eval(x);
    for k in 0..M {
        if v[k].to_bits() != plain[k].to_bits() {
            return Err(format!(
                "output {k}: Dual value {} vs f64 {}",
                v[k], plain[k]
            ));
        }
    }
    check_vec(&v, &vn, 1e-14, "values vs num-dual")?;
    check_mat(&j, &jn, 1e-12, "Jacobian vs num-dual")?;
    let jfd = fd_jac(|z| f.eval(z), x, 1e-6);
    check_mat(&j, &jfd, 1e-6, "Jacobian vs finite differences")?;

    let lag = Weighted(f, w);
    let (lv, lg, lh) = ours_hess(&lag, x);
    let (lvn, lgn, lhn) = nd_hess(&lag, x);
    check_close(lv, lvn, 1e-13, "weighted value vs num-dual")?;
    check_vec(&lg, &lgn, 1e-12, "weighted gradient vs num-dual")?;
    check_mat(&lh, &lhn, 1e-11, "weighted Hessian vs num-dual")?;
    let hfd: [[f64; N]; N] = fd_jac(|z| ours_grad(&lag, z).1, x, 1e-6);
    check_mat(
        &lh,
        &hfd,
        1e-6,
        "weighted Hessian vs differences of the gradient",
    )?;
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn rotation_of_normalised_axis(
        dir in prop::array::uniform3(-1.0f64..1.0),
        len in 0.5f64..2.0,
        angle in -3.1f64..3.1,
        w in prop::array::uniform9(-2.0f64..2.0),
    ) {
        let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
        prop_assume!(n > 0.1);
        let x = [dir[0] / n * len, dir[1] / n * len, dir[2] / n * len, angle];
        check_vec_fn(&AxisAngleRotation, &x, w).map_err(TestCaseError::fail)?;
        // The f64 instance is a rotation: RᵀR = I.
        let r = AxisAngleRotation.eval(&x);
        for i in 0..3 {
            for j in 0..3 {
                let dot: f64 = (0..3).map(|k| r[3 * k + i] * r[3 * k + j]).sum();
                let expected = if i == j { 1.0 } else { 0.0 };
                prop_assert!((dot - expected).abs() < 1e-12, "RᵀR[{i}][{j}] = {dot}");
            }
        }
    }

    #[test]
    fn triple_integrator_zoh_step(
        state in prop::array::uniform12(-2.0f64..2.0),
        dt in 0.01f64..0.5,
        w in prop::array::uniform9(-2.0f64..2.0),
    ) {
        let x: [f64; 13] = std::array::from_fn(|i| if i < 12 { state[i] } else { dt });
        check_vec_fn(&TripleIntegratorStep, &x, w).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn obca_pair(
        pose in prop::array::uniform3(-2.0f64..2.0),
        duals in prop::array::uniform8(0.0f64..1.0),
        w in prop::array::uniform4(-2.0f64..2.0),
    ) {
        let x: [f64; 11] = std::array::from_fn(|i| if i < 3 { pose[i] } else { duals[i - 3] });
        check_vec_fn(&Obca, &x, w).map_err(TestCaseError::fail)?;
    }
}

/// The ZOH step is exact for constant jerk: its Jacobian by the state is the
/// known transition matrix, and by dt the time derivative of the polynomials.
#[test]
fn triple_integrator_known_derivatives() {
    let x = [
        0.1, -0.2, 0.3, 1.0, 2.0, -1.0, 0.5, -0.5, 0.25, 2.0, -1.0, 0.5, 0.2,
    ];
    let (_, j) = ours_jac(&TripleIntegratorStep, &x);
    let dt: f64 = 0.2;
    for d in 0..3 {
        assert_eq!(j[d][d], 1.0);
        assert!((j[d][3 + d] - dt).abs() < 1e-15);
        assert!((j[d][6 + d] - dt * dt / 2.0).abs() < 1e-15);
        assert!((j[d][9 + d] - dt.powi(3) / 6.0).abs() < 1e-15);
        let (v, a, jerk) = (x[3 + d], x[6 + d], x[9 + d]);
        let dp_ddt = v + a * dt + jerk * dt * dt / 2.0;
        assert!(
            (j[d][12] - dp_ddt).abs() < 1e-14,
            "{} vs {dp_ddt}",
            j[d][12]
        );
    }
}

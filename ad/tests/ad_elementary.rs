//! Every elementary function of `Scalar` on `Dual` and `Dual2`, at random points:
//! values exactly equal to the `f64` code, gradients and Hessians against
//! num-dual 0.15 (an independent implementation) and against central finite
//! differences (first and second order).
//!
//! Each function φ is composed as `F(x) = p·(x₁ + 2) + x₂·p²`, `p = φ(u(x))`, with
//! `u` an affine function of three inputs, so that the chain rule, products and
//! the rank-one Hessian terms all take part.

mod ad_support;

use ad_support::*;
use polyfly_ad::{Dual, Dual2, Scalar};
use proptest::prelude::*;

/// The size of the terms a test function sums, `|p·(x₁ + 2)| + |x₂·p²|`: when they
/// cancel, two correct implementations of `p` differ by a few ulps of the terms,
/// not of the (smaller) sum.
trait Magnitude {
    fn magnitude(&self, x: &[f64; 3]) -> f64;
}

/// Runs every check on one test function at one point.
fn check_all<F: TestFn<3> + Magnitude>(f: &F, x: &[f64; 3]) -> Result<(), String> {
    let value = f.eval(x);
    let (v1, g1) = ours_grad(f, x);
    let (v2, g2, h2) = ours_hess(f, x);
    // Same f64 operations in the value part: bit-identical values.
    if v1.to_bits() != value.to_bits() || v2.to_bits() != value.to_bits() {
        return Err(format!("values differ: f64 {value}, Dual {v1}, Dual2 {v2}"));
    }
    let (vn, gn) = nd_grad(f, x);
    let terms = f.magnitude(x);
    if (v1 - vn).abs() > 1e-14 * (1.0 + terms) {
        return Err(format!(
            "value vs num-dual: {v1} vs {vn} (terms of size {terms})"
        ));
    }
    check_vec(&g1, &gn, 1e-12, "Dual gradient vs num-dual")?;
    let gfd = fd_grad(|z| f.eval(z), x, 1e-6);
    check_vec(&g1, &gfd, 1e-6, "Dual gradient vs finite differences")?;
    check_vec(&g2, &g1, 1e-13, "Dual2 gradient vs Dual gradient")?;
    let (_, _, hn) = nd_hess(f, x);
    check_mat(&h2, &hn, 1e-11, "Dual2 Hessian vs num-dual")?;
    // Finite differences of the (checked) AD gradient: accurate second derivatives.
    let hfd: [[f64; 3]; 3] = fd_jac(|z| ours_grad(f, z).1, x, 1e-6);
    check_mat(
        &h2,
        &hfd,
        1e-6,
        "Dual2 Hessian vs differences of the gradient",
    )?;
    // Second differences of the values only: independent of any AD. One
    // Richardson step on steps h and h/2 cancels the O(h²) truncation term
    // (which grows with the fourth derivative, large near a pole or the ends of
    // asin/acos), leaving O(h⁴); rounding is ε|F|/h² of the values, amplified by
    // (4·4 + 1)/3 < 6 in the combination.
    let h = 1e-3;
    let coarse = fd_hess_values(|z| f.eval(z), x, h);
    let fine = fd_hess_values(|z| f.eval(z), x, h / 2.0);
    let mut hfd2 = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            hfd2[i][j] = (4.0 * fine[i][j] - coarse[i][j]) / 3.0;
        }
    }
    let rounding = 6.0 * 1e-15 * (1.0 + value.abs()) / (h * h);
    for i in 0..3 {
        for j in 0..3 {
            let (a, b) = (h2[i][j], hfd2[i][j]);
            if (a - b).abs() > 1e-5 * (1.0 + b.abs()) + rounding {
                return Err(format!(
                    "Dual2 Hessian vs second differences [{i}][{j}]: {a} vs {b} (diff {:e})",
                    (a - b).abs()
                ));
            }
        }
    }
    Ok(())
}

/// `F = a + b` and its magnitude `|a| + |b|` from a type's `terms`.
macro_rules! sum_of_terms {
    ($ty:ident) => {
        impl TestFn<3> for $ty {
            fn eval<S: Scalar>(&self, x: &[S; 3]) -> S {
                let (a, b) = self.terms(x);
                a + b
            }
        }
        impl Magnitude for $ty {
            fn magnitude(&self, x: &[f64; 3]) -> f64 {
                let (a, b) = self.terms(x);
                a.abs() + b.abs()
            }
        }
    };
}

macro_rules! unary_case {
    ($test:ident, $ty:ident, $u:ident => $body:expr, $lo:expr, $hi:expr) => {
        struct $ty {
            c: f64,
        }
        impl $ty {
            /// The two terms `p·(x₁ + 2)` and `x₂·p²` of `F`.
            fn terms<S: Scalar>(&self, x: &[S; 3]) -> (S, S) {
                let $u = (x[0] + x[1] * 0.5 - x[2] * 0.3) * 0.1 + self.c;
                let p: S = $body;
                (p * (x[1] + 2.0), x[2] * p * p)
            }
        }
        sum_of_terms!($ty);
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(96))]
            #[test]
            fn $test(c in $lo..$hi, x in prop::array::uniform3(-1.0f64..1.0)) {
                check_all(&$ty { c }, &x).map_err(TestCaseError::fail)?;
            }
        }
    };
}

unary_case!(sqrt, Sqrt, u => u.sqrt(), 0.5, 5.0);
unary_case!(exp, Exp, u => u.exp(), -3.0, 3.0);
unary_case!(ln, Ln, u => u.ln(), 0.5, 5.0);
unary_case!(log10, Log10, u => u.log10(), 0.5, 5.0);
unary_case!(sin, Sin, u => u.sin(), -3.0, 3.0);
unary_case!(cos, Cos, u => u.cos(), -3.0, 3.0);
unary_case!(tan, Tan, u => u.tan(), -1.2, 1.2);
unary_case!(asin, Asin, u => u.asin(), -0.8, 0.8);
unary_case!(acos, Acos, u => u.acos(), -0.8, 0.8);
unary_case!(atan, Atan, u => u.atan(), -3.0, 3.0);
unary_case!(sinh, Sinh, u => u.sinh(), -3.0, 3.0);
unary_case!(cosh, Cosh, u => u.cosh(), -3.0, 3.0);
unary_case!(tanh, Tanh, u => u.tanh(), -3.0, 3.0);
unary_case!(powi_0, Powi0, u => u.powi(0) + u, -3.0, 3.0);
unary_case!(powi_1, Powi1, u => u.powi(1), -3.0, 3.0);
unary_case!(powi_2, Powi2, u => u.powi(2), -3.0, 3.0);
unary_case!(powi_3, Powi3, u => u.powi(3), -3.0, 3.0);
unary_case!(powi_neg_2, PowiNeg2, u => u.powi(-2), 0.5, 3.0);
unary_case!(powf_2_5, Powf25, u => u.powf(2.5), 0.5, 5.0);
unary_case!(powf_neg_0_7, PowfNeg07, u => u.powf(-0.7), 0.5, 5.0);
unary_case!(powf_2, Powf2, u => u.powf(2.0), -3.0, 3.0);
unary_case!(powf_1, Powf1, u => u.powf(1.0), -3.0, 3.0);
unary_case!(powf_0, Powf0, u => u.powf(0.0) * u, -3.0, 3.0);
unary_case!(abs_positive, AbsPos, u => u.abs(), 0.5, 3.0);
unary_case!(abs_negative, AbsNeg, u => u.abs(), -3.0, -0.5);
unary_case!(recip_positive, RecipPos, u => u.recip(), 0.5, 3.0);
unary_case!(recip_negative, RecipNeg, u => u.recip(), -3.0, -0.5);
unary_case!(sq, Sq, u => u.sq(), -3.0, 3.0);
unary_case!(sin_cos, SinCos, u => { let (s, c) = u.sin_cos(); s * 2.0 + c * c * u }, -3.0, 3.0);
unary_case!(neg, NegCase, u => -u * u, -3.0, 3.0);
unary_case!(const_ops, ConstOps, u => ((u + 1.5) * 2.0 - 0.25) / 3.0 + S::cst(0.5) * u, -3.0, 3.0);
unary_case!(assign_ops, AssignOps, u => {
    let mut a = u;
    a += 1.0; a *= 2.0; a -= 0.5; a /= 3.0;
    let mut b = u * u;
    b += a; b *= a; b -= u; b /= a + 5.0;
    b
}, -3.0, 3.0);

macro_rules! binary_case {
    ($test:ident, $ty:ident, $a:ident, $b:ident => $body:expr, $alo:expr, $ahi:expr, $blo:expr, $bhi:expr) => {
        struct $ty {
            ca: f64,
            cb: f64,
        }
        impl $ty {
            /// The two terms `p·(x₁ + 2)` and `x₂·p²` of `F`.
            fn terms<S: Scalar>(&self, x: &[S; 3]) -> (S, S) {
                let $a = (x[0] + x[1] * 0.5 - x[2] * 0.3) * 0.1 + self.ca;
                let $b = (x[1] - x[0] + x[2] * 0.2) * 0.1 + self.cb;
                let p: S = $body;
                (p * (x[1] + 2.0), x[2] * p * p)
            }
        }
        sum_of_terms!($ty);
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(96))]
            #[test]
            fn $test(ca in $alo..$ahi, cb in $blo..$bhi, x in prop::array::uniform3(-1.0f64..1.0)) {
                check_all(&$ty { ca, cb }, &x).map_err(TestCaseError::fail)?;
            }
        }
    };
}

binary_case!(mul, MulCase, a, b => a * b, -3.0, 3.0, -3.0, 3.0);
binary_case!(div, DivCase, a, b => a / b, -3.0, 3.0, 0.5, 3.0);
binary_case!(add_sub, AddSub, a, b => (a + b) * (a - b), -3.0, 3.0, -3.0, 3.0);
binary_case!(atan2_right, Atan2Right, a, b => a.atan2(b), -2.0, 2.0, 0.5, 2.0);
// atan2 jumps by 2π across its branch cut (a = 0, b < 0), where it has no
// derivative: the left half-plane is tested above and below the cut, with `a`
// kept farther from 0 than the affine perturbation (|Δa| ≤ 0.18) reaches.
binary_case!(atan2_left_upper, Atan2LeftUpper, a, b => a.atan2(b), 0.3, 2.0, -2.0, -0.5);
binary_case!(atan2_left_lower, Atan2LeftLower, a, b => a.atan2(b), -2.0, -0.3, -2.0, -0.5);
binary_case!(atan2_vertical, Atan2Vertical, a, b => a.atan2(b), 0.5, 2.0, -0.3, 0.3);
binary_case!(pow, Pow, a, b => a.pow(b), 0.5, 3.0, -2.0, 2.0);
binary_case!(hypot, Hypot, a, b => a.hypot(b), 0.5, 2.0, -2.0, 2.0);

/// The constant-on-the-left operators (not part of `Scalar`, so tested on the
/// concrete types) against their constant-on-the-right equivalents.
#[test]
fn constant_on_the_left() {
    let x = [0.7, -1.3, 2.1];
    let d = Dual::<3>::variables(x);
    let e = 2.5 + d[0] * d[1] - 1.5 * d[2] / (4.0 - d[0]) + 3.0 / d[1];
    let r = d[0] * d[1] + 2.5 - d[2] * 1.5 / (d[0] * -1.0 + 4.0) + d[1].recip() * 3.0;
    check_close(e.value(), r.value(), 1e-15, "Dual value").unwrap();
    check_vec(e.gradient(), r.gradient(), 1e-14, "Dual gradient").unwrap();
    let d = Dual2::<3>::variables(x);
    let e = 2.5 + d[0] * d[1] - 1.5 * d[2] / (4.0 - d[0]) + 3.0 / d[1];
    let r = d[0] * d[1] + 2.5 - d[2] * 1.5 / (d[0] * -1.0 + 4.0) + d[1].recip() * 3.0;
    check_close(e.value(), r.value(), 1e-15, "Dual2 value").unwrap();
    check_vec(e.gradient(), r.gradient(), 1e-14, "Dual2 gradient").unwrap();
    check_mat(&e.hessian(), &r.hessian(), 1e-14, "Dual2 Hessian").unwrap();
    // 3 / x with its own rounding: the value is the correctly rounded quotient.
    assert_eq!((3.0 / Dual2::<1>::variable(0.7, 0)).value(), 3.0 / 0.7);
    assert_eq!((3.0 / Dual::<1>::variable(0.7, 0)).value(), 3.0 / 0.7);
}

/// `Sum`, `From<f64>` and `Default`.
#[test]
fn sum_from_default() {
    let d = Dual2::<2>::variables([1.5, -0.5]);
    let s: Dual2<2> = d.iter().map(|v| *v * *v).sum();
    assert_eq!(s.value(), 2.5);
    assert_eq!(s.gradient(), &[3.0, -1.0]);
    assert_eq!(s.hessian(), [[2.0, 0.0], [0.0, 2.0]]);
    assert_eq!(Dual2::<2>::from(4.0), Dual2::constant(4.0));
    assert_eq!(Dual::<2>::default(), Dual::constant(0.0));
}

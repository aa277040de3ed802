//! Shared helpers of the `ad_*` tests: a wrapper that runs `Scalar`-generic code
//! on num-dual 0.15 numbers (the independent reference), finite differences, and
//! comparison helpers.
#![allow(dead_code)]

use nalgebra::SVector;
use num_dual::{DualNum, DualStruct};
use polyfly_ad::{Dual, Dual2, Scalar};
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A num-dual number behind our `Scalar` trait, so the same generic test
/// function runs with our types and with num-dual's.
#[derive(Clone, Copy, Debug)]
pub struct Nd<T>(pub T);

pub trait NdNum: DualNum<Primitive = f64> + Copy + Send + Sync {}
impl<T: DualNum<Primitive = f64> + Copy + Send + Sync> NdNum for T {}

macro_rules! nd_binop {
    ($tr:ident, $f:ident, $tra:ident, $fa:ident, $op:tt) => {
        impl<T: NdNum> $tr for Nd<T> {
            type Output = Self;
            fn $f(self, r: Self) -> Self { Nd(self.0 $op r.0) }
        }
        impl<T: NdNum> $tr<f64> for Nd<T> {
            type Output = Self;
            fn $f(self, r: f64) -> Self { Nd(self.0 $op r) }
        }
        impl<T: NdNum> $tra for Nd<T> {
            fn $fa(&mut self, r: Self) { self.0 = self.0 $op r.0; }
        }
        impl<T: NdNum> $tra<f64> for Nd<T> {
            fn $fa(&mut self, r: f64) { self.0 = self.0 $op r; }
        }
    };
}
nd_binop!(Add, add, AddAssign, add_assign, +);
nd_binop!(Sub, sub, SubAssign, sub_assign, -);
nd_binop!(Mul, mul, MulAssign, mul_assign, *);
nd_binop!(Div, div, DivAssign, div_assign, /);

impl<T: NdNum> Neg for Nd<T> {
    type Output = Self;
    fn neg(self) -> Self {
        Nd(-self.0)
    }
}

impl<T: NdNum + 'static> Scalar for Nd<T> {
    fn cst(v: f64) -> Self {
        Nd(T::from(v))
    }
    fn re(&self) -> f64 {
        DualStruct::re(&self.0)
    }
    fn sqrt(self) -> Self {
        Nd(self.0.sqrt())
    }
    fn exp(self) -> Self {
        Nd(self.0.exp())
    }
    fn ln(self) -> Self {
        Nd(self.0.ln())
    }
    fn log10(self) -> Self {
        Nd(self.0.log10())
    }
    fn sin(self) -> Self {
        Nd(self.0.sin())
    }
    fn cos(self) -> Self {
        Nd(self.0.cos())
    }
    fn tan(self) -> Self {
        Nd(self.0.tan())
    }
    fn asin(self) -> Self {
        Nd(self.0.asin())
    }
    fn acos(self) -> Self {
        Nd(self.0.acos())
    }
    fn atan(self) -> Self {
        Nd(self.0.atan())
    }
    fn atan2(self, x: Self) -> Self {
        Nd(self.0.atan2(x.0))
    }
    fn sinh(self) -> Self {
        Nd(self.0.sinh())
    }
    fn cosh(self) -> Self {
        Nd(self.0.cosh())
    }
    fn tanh(self) -> Self {
        Nd(self.0.tanh())
    }
    fn powi(self, n: i32) -> Self {
        Nd(self.0.powi(n))
    }
    fn powf(self, p: f64) -> Self {
        Nd(self.0.powf(p))
    }
    fn pow(self, p: Self) -> Self {
        Nd(self.0.powd(p.0))
    }
    fn abs(self) -> Self {
        // num-dual's abs lives in num_traits::Signed; away from 0 this is the same.
        if self.re() < 0.0 {
            -self
        } else {
            self
        }
    }
    fn recip(self) -> Self {
        Nd(self.0.recip())
    }
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.0.sin_cos();
        (Nd(s), Nd(c))
    }
}

/// A scalar function of `N` inputs, written once for every `Scalar`.
pub trait TestFn<const N: usize> {
    fn eval<S: Scalar>(&self, x: &[S; N]) -> S;
}

/// A vector function of `N` inputs with `M` outputs.
pub trait TestVecFn<const N: usize, const M: usize> {
    fn eval<S: Scalar>(&self, x: &[S; N]) -> [S; M];
}

/// `Σ_k w_k F_k(x)` as a scalar test function.
pub struct Weighted<'a, F, const M: usize>(pub &'a F, pub [f64; M]);
impl<F: TestVecFn<N, M>, const N: usize, const M: usize> TestFn<N> for Weighted<'_, F, M> {
    fn eval<S: Scalar>(&self, x: &[S; N]) -> S {
        let out = self.0.eval(x);
        let mut s = S::cst(0.0);
        for (o, w) in out.iter().zip(&self.1) {
            s += *o * *w;
        }
        s
    }
}

pub fn ours_grad<F: TestFn<N>, const N: usize>(f: &F, x: &[f64; N]) -> (f64, [f64; N]) {
    let v = f.eval(&Dual::<N>::variables(*x));
    (v.value(), *v.gradient())
}

pub fn ours_hess<F: TestFn<N>, const N: usize>(
    f: &F,
    x: &[f64; N],
) -> (f64, [f64; N], [[f64; N]; N]) {
    let v = f.eval(&Dual2::<N>::variables(*x));
    (v.value(), *v.gradient(), v.hessian())
}

pub fn nd_grad<F: TestFn<N>, const N: usize>(f: &F, x: &[f64; N]) -> (f64, [f64; N]) {
    let (v, g) = num_dual::gradient(
        |z: SVector<num_dual::DualSVec64<N>, N>| {
            let arr: [Nd<_>; N] = std::array::from_fn(|i| Nd(z[i]));
            f.eval(&arr).0
        },
        &SVector::from(*x),
    );
    (v, std::array::from_fn(|i| g[i]))
}

pub fn nd_hess<F: TestFn<N>, const N: usize>(
    f: &F,
    x: &[f64; N],
) -> (f64, [f64; N], [[f64; N]; N]) {
    let (v, g, h) = num_dual::hessian(
        |z: SVector<num_dual::Dual2SVec64<N>, N>| {
            let arr: [Nd<_>; N] = std::array::from_fn(|i| Nd(z[i]));
            f.eval(&arr).0
        },
        &SVector::from(*x),
    );
    (
        v,
        std::array::from_fn(|i| g[i]),
        std::array::from_fn(|i| std::array::from_fn(|j| h[(i, j)])),
    )
}

pub fn nd_jac<F: TestVecFn<N, M>, const N: usize, const M: usize>(
    f: &F,
    x: &[f64; N],
) -> ([f64; M], [[f64; N]; M]) {
    let (v, j) = num_dual::jacobian(
        |z: SVector<num_dual::DualSVec64<N>, N>| {
            let arr: [Nd<_>; N] = std::array::from_fn(|i| Nd(z[i]));
            let out = f.eval(&arr);
            SVector::from(std::array::from_fn::<_, M, _>(|k| out[k].0))
        },
        &SVector::from(*x),
    );
    (
        std::array::from_fn(|k| v[k]),
        std::array::from_fn(|k| std::array::from_fn(|i| j[(k, i)])),
    )
}

pub fn ours_jac<F: TestVecFn<N, M>, const N: usize, const M: usize>(
    f: &F,
    x: &[f64; N],
) -> ([f64; M], [[f64; N]; M]) {
    let out = f.eval(&Dual::<N>::variables(*x));
    (
        std::array::from_fn(|k| out[k].value()),
        std::array::from_fn(|k| *out[k].gradient()),
    )
}

/// Central-difference gradient of `f` at `x` with step `h·(1 + |x_i|)`.
pub fn fd_grad<const N: usize>(f: impl Fn(&[f64; N]) -> f64, x: &[f64; N], h: f64) -> [f64; N] {
    std::array::from_fn(|i| {
        let hi = h * (1.0 + x[i].abs());
        let mut xp = *x;
        let mut xm = *x;
        xp[i] += hi;
        xm[i] -= hi;
        (f(&xp) - f(&xm)) / (xp[i] - xm[i])
    })
}

/// Central-difference Jacobian of a vector function of `N` inputs.
pub fn fd_jac<const N: usize, const M: usize>(
    f: impl Fn(&[f64; N]) -> [f64; M],
    x: &[f64; N],
    h: f64,
) -> [[f64; N]; M] {
    let mut jac = [[0.0; N]; M];
    for i in 0..N {
        let hi = h * (1.0 + x[i].abs());
        let mut xp = *x;
        let mut xm = *x;
        xp[i] += hi;
        xm[i] -= hi;
        let (fp, fm) = (f(&xp), f(&xm));
        for k in 0..M {
            jac[k][i] = (fp[k] - fm[k]) / (xp[i] - xm[i]);
        }
    }
    jac
}

/// Second-order central difference `∂²f/∂x_i∂x_j` from values only.
pub fn fd_hess_values<const N: usize>(
    f: impl Fn(&[f64; N]) -> f64,
    x: &[f64; N],
    h: f64,
) -> [[f64; N]; N] {
    let mut hess = [[0.0; N]; N];
    for i in 0..N {
        for j in 0..N {
            let hi = h * (1.0 + x[i].abs());
            let hj = h * (1.0 + x[j].abs());
            let at = |si: f64, sj: f64| {
                let mut z = *x;
                z[i] += si * hi;
                z[j] += sj * hj;
                f(&z)
            };
            hess[i][j] =
                (at(1.0, 1.0) - at(1.0, -1.0) - at(-1.0, 1.0) + at(-1.0, -1.0)) / (4.0 * hi * hj);
        }
    }
    hess
}

/// `|a − b| ≤ tol·(1 + |b|)`, with a message naming the quantity.
pub fn check_close(a: f64, b: f64, tol: f64, what: &str) -> Result<(), String> {
    if (a - b).abs() <= tol * (1.0 + b.abs()) {
        Ok(())
    } else {
        Err(format!(
            "{what}: {a} vs {b} (diff {:e}, tol {tol:e})",
            (a - b).abs()
        ))
    }
}

pub fn check_vec(a: &[f64], b: &[f64], tol: f64, what: &str) -> Result<(), String> {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        check_close(*x, *y, tol, &format!("{what}[{i}]"))?;
    }
    Ok(())
}

pub fn check_mat<const R: usize, const C: usize>(
    a: &[[f64; C]; R],
    b: &[[f64; C]; R],
    tol: f64,
    what: &str,
) -> Result<(), String> {
    for i in 0..R {
        check_vec(&a[i], &b[i], tol, &format!("{what}[{i}]"))?;
    }
    Ok(())
}

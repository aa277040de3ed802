//! [`Dual`]: a forward-mode dual number carrying a value and a gradient with
//! respect to `N` seeded inputs, for dense Jacobians in one pass.

use super::elementary::{self as el, Taylor2};
use super::ops::derive_dual_ops;
use std::ops::{AddAssign, DivAssign, MulAssign, Neg, SubAssign};

/// A first-order dual number `a + Σᵢ aᵢ εᵢ` with `εᵢ εⱼ = 0`: the value of a
/// function and its gradient with respect to `N` inputs.
///
/// Seed the inputs with [`Dual::variable`] (or [`Dual::variables`]), run the
/// scalar-generic code, and read [`Dual::gradient`] from each output: one pass
/// gives a dense `outputs × N` Jacobian. Everything lives on the stack.
///
/// ```
/// use polyfly_ad::{Dual, Scalar};
/// let [x, y] = Dual::<2>::variables([1.0, 2.0]);
/// let f = x * y.sin() + 3.0;
/// assert_eq!(f.value(), 1.0 * 2.0_f64.sin() + 3.0);
/// assert_eq!(f.gradient(), &[2.0_f64.sin(), 2.0_f64.cos()]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    re: f64,
    eps: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// A dual number from its value and gradient.
    #[inline]
    pub const fn new(value: f64, gradient: [f64; N]) -> Self {
        Dual {
            re: value,
            eps: gradient,
        }
    }

    /// A constant: gradient zero.
    #[inline]
    pub const fn constant(value: f64) -> Self {
        Dual {
            re: value,
            eps: [0.0; N],
        }
    }

    /// Input number `index` (0-based) at `value`: gradient is the unit vector `e_index`.
    ///
    /// # Panics
    /// If `index >= N` (a programming error: the seed does not exist).
    #[inline]
    pub fn variable(value: f64, index: usize) -> Self {
        assert!(
            index < N,
            "Dual::<{N}>::variable: index {index} out of range"
        );
        let mut eps = [0.0; N];
        eps[index] = 1.0;
        Dual { re: value, eps }
    }

    /// All `N` inputs at once: entry `i` is `Dual::variable(values[i], i)`.
    #[inline]
    pub fn variables(values: [f64; N]) -> [Self; N] {
        std::array::from_fn(|i| Self::variable(values[i], i))
    }

    /// The value part.
    #[inline]
    pub const fn value(&self) -> f64 {
        self.re
    }

    /// The gradient with respect to the `N` inputs.
    #[inline]
    pub const fn gradient(&self) -> &[f64; N] {
        &self.eps
    }

    /// The partial derivative with respect to input `i`.
    ///
    /// # Panics
    /// If `i >= N`.
    #[inline]
    pub fn derivative(&self, i: usize) -> f64 {
        self.eps[i]
    }

    /// Chain rule for a scalar function with value `t.0` and derivative `t.1` at `self.re`.
    #[inline]
    fn chain(mut self, t: Taylor2) -> Self {
        let (f, d1, _) = t;
        self.re = f;
        for e in &mut self.eps {
            *e *= d1;
        }
        self
    }
}

impl<const N: usize> Dual<N> {
    /// Chain rule for a function `f(self, b)` of two duals.
    #[inline]
    fn binary(mut self, b: Self, t: el::Taylor2Binary) -> Self {
        self.re = t.f;
        for (o, be) in self.eps.iter_mut().zip(&b.eps) {
            *o = t.fa * *o + t.fb * be;
        }
        self
    }
}

impl<const N: usize> Dual<N> {
    #[inline]
    pub(crate) fn add_ref(&mut self, rhs: &Self) {
        self.re += rhs.re;
        for (a, b) in self.eps.iter_mut().zip(&rhs.eps) {
            *a += b;
        }
    }
}

impl<const N: usize> Dual<N> {
    #[inline]
    pub(crate) fn sub_ref(&mut self, rhs: &Self) {
        self.re -= rhs.re;
        for (a, b) in self.eps.iter_mut().zip(&rhs.eps) {
            *a -= b;
        }
    }
}

impl<const N: usize> Dual<N> {
    #[inline]
    pub(crate) fn mul_ref(&mut self, rhs: &Self) {
        // (a + a'ε)(b + b'ε) = ab + (a b' + b a')ε
        let (a, b) = (self.re, rhs.re);
        for (x, y) in self.eps.iter_mut().zip(&rhs.eps) {
            *x = b * *x + a * y;
        }
        self.re = a * b;
    }
}

impl<const N: usize> Dual<N> {
    #[inline]
    pub(crate) fn div_ref(&mut self, rhs: &Self) {
        // r = a/b, r' = (a' − r b') / b
        let inv = 1.0 / rhs.re;
        let r = self.re / rhs.re;
        for (x, y) in self.eps.iter_mut().zip(&rhs.eps) {
            *x = (*x - r * y) * inv;
        }
        self.re = r;
    }
}

impl<const N: usize> AddAssign<f64> for Dual<N> {
    #[inline]
    fn add_assign(&mut self, rhs: f64) {
        self.re += rhs;
    }
}

impl<const N: usize> SubAssign<f64> for Dual<N> {
    #[inline]
    fn sub_assign(&mut self, rhs: f64) {
        self.re -= rhs;
    }
}

impl<const N: usize> MulAssign<f64> for Dual<N> {
    #[inline]
    fn mul_assign(&mut self, rhs: f64) {
        self.re *= rhs;
        for e in &mut self.eps {
            *e *= rhs;
        }
    }
}

impl<const N: usize> DivAssign<f64> for Dual<N> {
    #[inline]
    fn div_assign(&mut self, rhs: f64) {
        // Divide (not multiply by the reciprocal) so the value matches f64 exactly.
        self.re /= rhs;
        let inv = 1.0 / rhs;
        for e in &mut self.eps {
            *e *= inv;
        }
    }
}

impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    #[inline]
    fn neg(mut self) -> Self {
        self.re = -self.re;
        for e in &mut self.eps {
            *e = -*e;
        }
        self
    }
}

derive_dual_ops!(Dual);

el::impl_scalar_by_chain!(Dual);

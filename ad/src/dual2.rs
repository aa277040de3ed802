//! [`Dual2`]: a second-order forward-mode number carrying a value, a gradient and
//! a symmetric Hessian with respect to `N` seeded inputs, for dense Hessian
//! blocks in one forward pass.

use super::elementary::{self as el, Taylor2};
use super::ops::derive_dual_ops;
use std::ops::{AddAssign, DivAssign, MulAssign, Neg, SubAssign};

/// A second-order dual number: the value `f`, the gradient `∇f` and the Hessian
/// `∇²f` of a function with respect to `N` inputs, propagated together by the
/// second-order chain rule.
///
/// The Hessian is symmetric, so only its lower triangle (`j ≤ i`) is stored and
/// updated: about `N(N+1)/2` multiply-adds per term of each operation instead of
/// `N²`. The storage is a fixed `N × N` array (no heap), whose strict upper
/// triangle stays zero; [`Dual2::hessian`] returns the full symmetric matrix.
///
/// Each number also tracks the contiguous range of inputs `lo..hi` its
/// derivatives can depend on (a seed `i` has `i..i+1`, a constant none, an
/// operation the union of its operands' ranges), and every loop runs over that
/// range only: intermediate values that depend on a few neighbouring inputs
/// (a rotation of three attitude inputs, say) cost as much as in a smaller `N`.
/// Order block inputs so that variables that enter together are adjacent.
///
/// ```
/// use polyfly_ad::{Dual2, Scalar};
/// let [x, y] = Dual2::<2>::variables([3.0, 2.0]);
/// let f = x * x * y; // ∇f = (2xy, x²), ∇²f = [[2y, 2x], [2x, 0]]
/// assert_eq!(f.value(), 18.0);
/// assert_eq!(f.gradient(), &[12.0, 9.0]);
/// assert_eq!(f.hessian(), [[4.0, 6.0], [6.0, 0.0]]);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Dual2<const N: usize> {
    re: f64,
    /// Derivatives by inputs outside `lo..hi` are zero (in the storage too).
    lo: usize,
    hi: usize,
    grad: [f64; N],
    /// Lower triangle: `hess[i][j]` for `j <= i`; the strict upper part is zero.
    hess: [[f64; N]; N],
}

impl<const N: usize> Dual2<N> {
    /// Number of entries of the lower triangle of the Hessian, `N(N+1)/2`.
    pub const LOWER_LEN: usize = N * (N + 1) / 2;

    /// A second-order number from its parts; only the lower triangle (`j ≤ i`) of
    /// `hessian` is read.
    #[inline]
    pub fn new(value: f64, gradient: [f64; N], hessian: [[f64; N]; N]) -> Self {
        let mut hess = [[0.0; N]; N];
        for i in 0..N {
            hess[i][..=i].copy_from_slice(&hessian[i][..=i]);
        }
        Dual2 {
            re: value,
            lo: 0,
            hi: N,
            grad: gradient,
            hess,
        }
    }

    /// A constant: gradient and Hessian zero.
    #[inline]
    pub const fn constant(value: f64) -> Self {
        Dual2 {
            re: value,
            lo: 0,
            hi: 0,
            grad: [0.0; N],
            hess: [[0.0; N]; N],
        }
    }

    /// Input number `index` (0-based) at `value`: gradient `e_index`, Hessian zero.
    ///
    /// # Panics
    /// If `index >= N` (a programming error: the seed does not exist).
    #[inline]
    pub fn variable(value: f64, index: usize) -> Self {
        assert!(
            index < N,
            "Dual2::<{N}>::variable: index {index} out of range"
        );
        let mut out = Self::constant(value);
        out.grad[index] = 1.0;
        out.lo = index;
        out.hi = index + 1;
        out
    }

    /// All `N` inputs at once: entry `i` is `Dual2::variable(values[i], i)`.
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
        &self.grad
    }

    /// The Hessian entry `∂²f/∂xᵢ∂xⱼ` (either order).
    ///
    /// # Panics
    /// If `i >= N` or `j >= N`.
    #[inline]
    pub fn hessian_entry(&self, i: usize, j: usize) -> f64 {
        if j <= i {
            self.hess[i][j]
        } else {
            self.hess[j][i]
        }
    }

    /// The full symmetric Hessian.
    #[inline]
    pub fn hessian(&self) -> [[f64; N]; N] {
        let mut h = self.hess;
        for i in 1..N {
            let (upper, lower) = h.split_at_mut(i);
            for (j, row) in upper.iter_mut().enumerate() {
                row[i] = lower[0][j];
            }
        }
        h
    }

    /// Writes the lower triangle row by row, `(0,0), (1,0), (1,1), (2,0), …`, into
    /// `out[..N(N+1)/2]` (entry `(i, j)`, `j ≤ i`, at `i(i+1)/2 + j`).
    ///
    /// # Panics
    /// If `out` is shorter than [`Dual2::LOWER_LEN`].
    #[inline]
    pub fn write_hessian_lower(&self, out: &mut [f64]) {
        let mut k = 0;
        for i in 0..N {
            out[k..k + i + 1].copy_from_slice(&self.hess[i][..=i]);
            k += i + 1;
        }
    }

    /// `self += w · other` in one pass (for weighted sums such as `Σ λ_k c_k`).
    #[inline]
    pub fn add_scaled(&mut self, w: f64, other: &Self) {
        self.re += w * other.re;
        let (r0, r1) = self.widen(other);
        over_range::<N>(r0, r1, |lo, hi| {
            for (a, b) in self.grad[lo..hi].iter_mut().zip(&other.grad[lo..hi]) {
                *a += w * b;
            }
            for i in lo..hi {
                for (a, b) in self.hess[i][lo..=i].iter_mut().zip(&other.hess[i][lo..=i]) {
                    *a += w * b;
                }
            }
        });
    }

    /// Scalar chain rule: `∇f(u) = f'(u)∇u`, `∇²f(u) = f'(u)∇²u + f''(u)∇u∇uᵀ`,
    /// with `t = (f(u), f'(u), f''(u))`.
    #[inline]
    fn chain(mut self, t: Taylor2) -> Self {
        let (f, d1, d2) = t;
        let (r0, r1) = (self.lo, self.hi);
        over_range::<N>(r0, r1, |lo, hi| {
            let g = self.grad;
            for i in lo..hi {
                let gi = d2 * g[i];
                for (h, gj) in self.hess[i][lo..=i].iter_mut().zip(&g[lo..=i]) {
                    *h = d1 * *h + gi * gj;
                }
            }
            for x in &mut self.grad[lo..hi] {
                *x *= d1;
            }
        });
        self.re = f;
        self
    }

    /// Chain rule for a function `f(self, b)` of two numbers:
    /// `∇²f = f_a∇²a + f_b∇²b + f_aa∇a∇aᵀ + f_bb∇b∇bᵀ + f_ab(∇a∇bᵀ + ∇b∇aᵀ)`.
    #[inline]
    fn binary(mut self, b: Self, t: el::Taylor2Binary) -> Self {
        let (r0, r1) = self.widen(&b);
        over_range::<N>(r0, r1, |lo, hi| {
            let ga = self.grad;
            let gb = &b.grad;
            for i in lo..hi {
                // Row i of the rank-two term, written as p_i ∇aᵀ + q_i ∇bᵀ.
                let p = t.faa * ga[i] + t.fab * gb[i];
                let q = t.fab * ga[i] + t.fbb * gb[i];
                let row_b = &b.hess[i][lo..=i];
                for (((h, hb), gaj), gbj) in self.hess[i][lo..=i]
                    .iter_mut()
                    .zip(row_b)
                    .zip(&ga[lo..=i])
                    .zip(&gb[lo..=i])
                {
                    *h = t.fa * *h + t.fb * hb + p * gaj + q * gbj;
                }
            }
            for (x, y) in self.grad[lo..hi].iter_mut().zip(&gb[lo..hi]) {
                *x = t.fa * *x + t.fb * y;
            }
        });
        self.re = t.f;
        self
    }
}

/// Runs `body(lo, hi)`; when the range is all `N` inputs the call is made with
/// constant bounds, so the compiler can unroll and vectorise the fixed-size loops.
#[inline(always)]
fn over_range<const N: usize>(lo: usize, hi: usize, mut body: impl FnMut(usize, usize)) {
    if lo == 0 && hi == N {
        body(0, N)
    } else {
        body(lo, hi)
    }
}

impl<const N: usize> Dual2<N> {
    /// Widens the input range of `self` to the union with `other`'s and returns it.
    #[inline]
    fn widen(&mut self, other: &Self) -> (usize, usize) {
        if other.lo < other.hi {
            if self.lo < self.hi {
                self.lo = self.lo.min(other.lo);
                self.hi = self.hi.max(other.hi);
            } else {
                self.lo = other.lo;
                self.hi = other.hi;
            }
        }
        (self.lo, self.hi)
    }
}

impl<const N: usize> PartialEq for Dual2<N> {
    /// Equal values and derivatives (the tracked input ranges do not matter).
    fn eq(&self, other: &Self) -> bool {
        self.re == other.re && self.grad == other.grad && self.hess == other.hess
    }
}

impl<const N: usize> Dual2<N> {
    #[inline]
    pub(crate) fn add_ref(&mut self, rhs: &Self) {
        self.re += rhs.re;
        let (r0, r1) = self.widen(&rhs);
        over_range::<N>(r0, r1, |lo, hi| {
            for (a, b) in self.grad[lo..hi].iter_mut().zip(&rhs.grad[lo..hi]) {
                *a += b;
            }
            for i in lo..hi {
                for (a, b) in self.hess[i][lo..=i].iter_mut().zip(&rhs.hess[i][lo..=i]) {
                    *a += b;
                }
            }
        });
    }
}

impl<const N: usize> Dual2<N> {
    #[inline]
    pub(crate) fn sub_ref(&mut self, rhs: &Self) {
        self.re -= rhs.re;
        let (r0, r1) = self.widen(&rhs);
        over_range::<N>(r0, r1, |lo, hi| {
            for (a, b) in self.grad[lo..hi].iter_mut().zip(&rhs.grad[lo..hi]) {
                *a -= b;
            }
            for i in lo..hi {
                for (a, b) in self.hess[i][lo..=i].iter_mut().zip(&rhs.hess[i][lo..=i]) {
                    *a -= b;
                }
            }
        });
    }
}

impl<const N: usize> Dual2<N> {
    #[inline]
    pub(crate) fn mul_ref(&mut self, rhs: &Self) {
        // ∇²(ab) = a∇²b + b∇²a + ∇a∇bᵀ + ∇b∇aᵀ
        let (a, b) = (self.re, rhs.re);
        let (r0, r1) = self.widen(&rhs);
        over_range::<N>(r0, r1, |lo, hi| {
            let ga = self.grad;
            let gb = &rhs.grad;
            for i in lo..hi {
                let (gai, gbi) = (ga[i], gb[i]);
                for (((h, hb), gaj), gbj) in self.hess[i][lo..=i]
                    .iter_mut()
                    .zip(&rhs.hess[i][lo..=i])
                    .zip(&ga[lo..=i])
                    .zip(&gb[lo..=i])
                {
                    *h = b * *h + a * hb + gai * gbj + gbi * gaj;
                }
            }
            for (x, y) in self.grad[lo..hi].iter_mut().zip(&gb[lo..hi]) {
                *x = b * *x + a * y;
            }
        });
        self.re = a * b;
    }
}

impl<const N: usize> Dual2<N> {
    #[inline]
    pub(crate) fn div_ref(&mut self, rhs: &Self) {
        // r = a/b: from a = r b, ∇r = (∇a − r∇b)/b and
        // ∇²r = (∇²a − r∇²b − ∇r∇bᵀ − ∇b∇rᵀ)/b.
        let inv = 1.0 / rhs.re;
        let r = self.re / rhs.re;
        let (r0, r1) = self.widen(&rhs);
        over_range::<N>(r0, r1, |lo, hi| {
            let gb = &rhs.grad;
            for (x, y) in self.grad[lo..hi].iter_mut().zip(&gb[lo..hi]) {
                *x = (*x - r * y) * inv;
            }
            let gr = self.grad;
            for i in lo..hi {
                let (gri, gbi) = (gr[i], gb[i]);
                for (((h, hb), grj), gbj) in self.hess[i][lo..=i]
                    .iter_mut()
                    .zip(&rhs.hess[i][lo..=i])
                    .zip(&gr[lo..=i])
                    .zip(&gb[lo..=i])
                {
                    *h = (*h - r * hb - gri * gbj - gbi * grj) * inv;
                }
            }
        });
        self.re = r;
    }
}

impl<const N: usize> AddAssign<f64> for Dual2<N> {
    #[inline]
    fn add_assign(&mut self, rhs: f64) {
        self.re += rhs;
    }
}

impl<const N: usize> SubAssign<f64> for Dual2<N> {
    #[inline]
    fn sub_assign(&mut self, rhs: f64) {
        self.re -= rhs;
    }
}

impl<const N: usize> MulAssign<f64> for Dual2<N> {
    #[inline]
    fn mul_assign(&mut self, rhs: f64) {
        self.re *= rhs;
        let (r0, r1) = (self.lo, self.hi);
        over_range::<N>(r0, r1, |lo, hi| {
            for x in &mut self.grad[lo..hi] {
                *x *= rhs;
            }
            for i in lo..hi {
                for h in &mut self.hess[i][lo..=i] {
                    *h *= rhs;
                }
            }
        });
    }
}

impl<const N: usize> DivAssign<f64> for Dual2<N> {
    #[inline]
    fn div_assign(&mut self, rhs: f64) {
        // Divide the value (not multiply by the reciprocal) so it matches f64 exactly.
        let re = self.re / rhs;
        *self *= 1.0 / rhs;
        self.re = re;
    }
}

impl<const N: usize> Neg for Dual2<N> {
    type Output = Self;
    #[inline]
    fn neg(mut self) -> Self {
        self *= -1.0;
        self
    }
}

derive_dual_ops!(Dual2);

el::impl_scalar_by_chain!(Dual2);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scalar;

    /// Seeds with the full input range (built by `new`), so no loop is shortened.
    fn full_range_variable<const N: usize>(value: f64, i: usize) -> Dual2<N> {
        let mut g = [0.0; N];
        g[i] = 1.0;
        Dual2::new(value, g, [[0.0; N]; N])
    }

    fn sample<S: Scalar>(x: &[S; 6]) -> S {
        // Pieces that depend on disjoint and overlapping input ranges.
        let rot = (x[1] * x[2]).sin() + x[2].cos() * x[1];
        let far = x[5] * x[5] / (x[4] + 3.0);
        let c = S::cst(0.7);
        let mixed = (rot * far + c).ln() + (x[0] - c).atan2(x[5] + 2.0);
        mixed * x[3] + rot.sq() - far / (rot + 2.0) + c * x[0].exp()
    }

    #[test]
    fn range_tracking_gives_the_same_derivatives() {
        let v = [0.3, -0.4, 0.8, 1.2, 0.5, -0.9];
        let tracked = sample(&Dual2::<6>::variables(v));
        let full = sample(&std::array::from_fn(|i| full_range_variable::<6>(v[i], i)));
        assert_eq!(tracked.value(), full.value());
        for i in 0..6 {
            assert!((tracked.gradient()[i] - full.gradient()[i]).abs() < 1e-14);
            for j in 0..6 {
                let (a, b) = (tracked.hessian_entry(i, j), full.hessian_entry(i, j));
                assert!((a - b).abs() < 1e-13, "H[{i}][{j}] {a} vs {b}");
            }
        }
        // A piece that depends on inputs 1..3 only keeps that range, and its
        // derivatives outside the range are exactly zero.
        let x = Dual2::<6>::variables(v);
        let rot = (x[1] * x[2]).sin() + x[2].cos() * x[1];
        assert_eq!((rot.lo, rot.hi), (1, 3));
        assert_eq!(rot.gradient()[0], 0.0);
        assert_eq!(rot.hessian_entry(5, 1), 0.0);
        let c = Dual2::<6>::constant(2.0) * rot;
        assert_eq!((c.lo, c.hi), (1, 3));
        // add_scaled is `+=` of a scaled copy.
        let mut a = rot;
        a.add_scaled(-1.5, &tracked);
        let b = rot + tracked * -1.5;
        assert_eq!(a.value(), b.value());
        assert_eq!(a.gradient(), b.gradient());
        assert_eq!(a.hessian(), b.hessian());
    }

    #[test]
    fn special_points() {
        // |x| at 0 has derivative 0; x^1.5 at 0 has derivative 0, not NaN.
        let z = Dual2::<1>::variable(0.0, 0);
        assert_eq!(z.abs().gradient()[0], 0.0);
        let p = z.powf(1.5);
        assert_eq!((p.value(), p.gradient()[0]), (0.0, 0.0));
        let p = z.powf(2.5);
        assert_eq!(p.hessian_entry(0, 0), 0.0);
        let p = z.powi(3);
        assert_eq!(
            (p.value(), p.gradient()[0], p.hessian_entry(0, 0)),
            (0.0, 0.0, 0.0)
        );
        assert_eq!(z.powi(0).value(), 1.0);
    }
}

//! Operator boilerplate shared by the dual types: the by-value operators are
//! derived from in-place kernels that take the right operand by reference (so a
//! large `Dual2` is not copied once more on its way in), which each type
//! implements with its own derivative rules.

/// Derives `T op T`, `T op= T`, `T op f64`, `f64 op T` (for `+ - * /`), `Sum`,
/// `From<f64>` and `Default` for a dual type `T<const N: usize>` that has the
/// methods `add_ref`, `sub_ref`, `mul_ref`, `div_ref` (`self op= *rhs`), the four
/// `*Assign<f64>` operators, `Neg`, [`Scalar::cst`](crate::Scalar::cst), a
/// field `re` and a method `chain(self, Taylor2) -> Self` (the scalar chain rule).
macro_rules! derive_dual_ops {
    ($t:ident) => {
        impl<const N: usize> std::ops::Add for $t<N> {
            type Output = Self;
            #[inline]
            fn add(mut self, rhs: Self) -> Self {
                self.add_ref(&rhs);
                self
            }
        }
        impl<const N: usize> std::ops::AddAssign for $t<N> {
            #[inline]
            fn add_assign(&mut self, rhs: Self) {
                self.add_ref(&rhs);
            }
        }
        impl<const N: usize> std::ops::Sub for $t<N> {
            type Output = Self;
            #[inline]
            fn sub(mut self, rhs: Self) -> Self {
                self.sub_ref(&rhs);
                self
            }
        }
        impl<const N: usize> std::ops::SubAssign for $t<N> {
            #[inline]
            fn sub_assign(&mut self, rhs: Self) {
                self.sub_ref(&rhs);
            }
        }
        impl<const N: usize> std::ops::Mul for $t<N> {
            type Output = Self;
            #[inline]
            fn mul(mut self, rhs: Self) -> Self {
                self.mul_ref(&rhs);
                self
            }
        }
        impl<const N: usize> std::ops::MulAssign for $t<N> {
            #[inline]
            fn mul_assign(&mut self, rhs: Self) {
                self.mul_ref(&rhs);
            }
        }
        impl<const N: usize> std::ops::Div for $t<N> {
            type Output = Self;
            #[inline]
            fn div(mut self, rhs: Self) -> Self {
                self.div_ref(&rhs);
                self
            }
        }
        impl<const N: usize> std::ops::DivAssign for $t<N> {
            #[inline]
            fn div_assign(&mut self, rhs: Self) {
                self.div_ref(&rhs);
            }
        }
        impl<const N: usize> std::ops::Add<f64> for $t<N> {
            type Output = Self;
            #[inline]
            fn add(mut self, rhs: f64) -> Self {
                self += rhs;
                self
            }
        }
        impl<const N: usize> std::ops::Sub<f64> for $t<N> {
            type Output = Self;
            #[inline]
            fn sub(mut self, rhs: f64) -> Self {
                self -= rhs;
                self
            }
        }
        impl<const N: usize> std::ops::Mul<f64> for $t<N> {
            type Output = Self;
            #[inline]
            fn mul(mut self, rhs: f64) -> Self {
                self *= rhs;
                self
            }
        }
        impl<const N: usize> std::ops::Div<f64> for $t<N> {
            type Output = Self;
            #[inline]
            fn div(mut self, rhs: f64) -> Self {
                self /= rhs;
                self
            }
        }
        impl<const N: usize> std::ops::Add<$t<N>> for f64 {
            type Output = $t<N>;
            #[inline]
            fn add(self, rhs: $t<N>) -> $t<N> {
                rhs + self
            }
        }
        impl<const N: usize> std::ops::Sub<$t<N>> for f64 {
            type Output = $t<N>;
            #[inline]
            fn sub(self, rhs: $t<N>) -> $t<N> {
                -rhs + self
            }
        }
        impl<const N: usize> std::ops::Mul<$t<N>> for f64 {
            type Output = $t<N>;
            #[inline]
            fn mul(self, rhs: $t<N>) -> $t<N> {
                rhs * self
            }
        }
        impl<const N: usize> std::ops::Div<$t<N>> for f64 {
            type Output = $t<N>;
            #[inline]
            fn div(self, rhs: $t<N>) -> $t<N> {
                rhs.chain($crate::elementary::cdiv(self, rhs.re))
            }
        }
        impl<const N: usize> std::iter::Sum for $t<N> {
            #[inline]
            fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
                let mut acc = <$t<N> as $crate::Scalar>::cst(0.0);
                for x in iter {
                    acc += x;
                }
                acc
            }
        }
        impl<const N: usize> From<f64> for $t<N> {
            #[inline]
            fn from(v: f64) -> Self {
                <$t<N> as $crate::Scalar>::cst(v)
            }
        }
        impl<const N: usize> Default for $t<N> {
            /// The constant zero.
            #[inline]
            fn default() -> Self {
                <$t<N> as $crate::Scalar>::cst(0.0)
            }
        }
    };
}

pub(crate) use derive_dual_ops;

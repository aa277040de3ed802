//! Derivative table of the elementary functions: for each one, `(f(x), f'(x), f''(x))`.
//!
//! Both dual types apply the chain rule from this one table, so the first- and
//! second-order rules cannot drift apart. Unused second derivatives are removed
//! by the optimiser in the first-order type.

/// Value, first and second derivative of a scalar function at a point.
pub(crate) type Taylor2 = (f64, f64, f64);

#[inline]
pub(crate) fn sqrt(x: f64) -> Taylor2 {
    let f = x.sqrt();
    let d1 = 0.5 / f;
    (f, d1, -0.5 * d1 / x)
}

#[inline]
pub(crate) fn exp(x: f64) -> Taylor2 {
    let f = x.exp();
    (f, f, f)
}

#[inline]
pub(crate) fn ln(x: f64) -> Taylor2 {
    let d1 = 1.0 / x;
    (x.ln(), d1, -d1 * d1)
}

#[inline]
pub(crate) fn log10(x: f64) -> Taylor2 {
    let d1 = std::f64::consts::LOG10_E / x;
    (x.log10(), d1, -d1 / x)
}

#[inline]
pub(crate) fn sin(x: f64) -> Taylor2 {
    let (s, c) = x.sin_cos();
    (s, c, -s)
}

#[inline]
pub(crate) fn cos(x: f64) -> Taylor2 {
    let (s, c) = x.sin_cos();
    (c, -s, -c)
}

#[inline]
pub(crate) fn tan(x: f64) -> Taylor2 {
    let t = x.tan();
    let d1 = 1.0 + t * t;
    (t, d1, 2.0 * t * d1)
}

#[inline]
pub(crate) fn asin(x: f64) -> Taylor2 {
    let d1 = 1.0 / (1.0 - x * x).sqrt();
    (x.asin(), d1, x * d1 * d1 * d1)
}

#[inline]
pub(crate) fn acos(x: f64) -> Taylor2 {
    let d1 = 1.0 / (1.0 - x * x).sqrt();
    (x.acos(), -d1, -x * d1 * d1 * d1)
}

#[inline]
pub(crate) fn atan(x: f64) -> Taylor2 {
    let d1 = 1.0 / (1.0 + x * x);
    (x.atan(), d1, -2.0 * x * d1 * d1)
}

#[inline]
pub(crate) fn sinh(x: f64) -> Taylor2 {
    let (s, c) = (x.sinh(), x.cosh());
    (s, c, s)
}

#[inline]
pub(crate) fn cosh(x: f64) -> Taylor2 {
    let (s, c) = (x.sinh(), x.cosh());
    (c, s, c)
}

#[inline]
pub(crate) fn tanh(x: f64) -> Taylor2 {
    let t = x.tanh();
    let d1 = 1.0 - t * t;
    (t, d1, -2.0 * t * d1)
}

#[inline]
pub(crate) fn powi(x: f64, n: i32) -> Taylor2 {
    match n {
        0 => (1.0, 0.0, 0.0),
        1 => (x, 1.0, 0.0),
        2 => (x * x, 2.0 * x, 2.0),
        _ => {
            let xm2 = x.powi(n - 2);
            let xm1 = xm2 * x;
            let nf = f64::from(n);
            (x.powi(n), nf * xm1, nf * (nf - 1.0) * xm2)
        }
    }
}

#[inline]
pub(crate) fn powf(x: f64, p: f64) -> Taylor2 {
    if p == 0.0 {
        (1.0, 0.0, 0.0)
    } else if p == 1.0 {
        (x, 1.0, 0.0)
    } else if p == 2.0 {
        (x * x, 2.0 * x, 2.0)
    } else {
        let f = x.powf(p);
        // x^(p-1) = f / x loses nothing away from 0; at 0 the powers are taken
        // directly so that, e.g., 0^1.5 has derivative 0 rather than 0/0.
        let (xm1, xm2) = if x != 0.0 {
            let xm1 = f / x;
            (xm1, xm1 / x)
        } else {
            (x.powf(p - 1.0), x.powf(p - 2.0))
        };
        (f, p * xm1, p * (p - 1.0) * xm2)
    }
}

#[inline]
pub(crate) fn recip(x: f64) -> Taylor2 {
    let r = 1.0 / x;
    let r2 = r * r;
    (r, -r2, 2.0 * r2 * r)
}

#[inline]
pub(crate) fn abs(x: f64) -> Taylor2 {
    let sign = if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        // 0 at 0 (and NaN stays NaN through the value).
        0.0
    };
    (x.abs(), sign, 0.0)
}

#[inline]
pub(crate) fn sq(x: f64) -> Taylor2 {
    (x * x, 2.0 * x, 2.0)
}

/// `c / x` for a constant `c`: the value is the correctly rounded quotient, as in f64.
#[inline]
pub(crate) fn cdiv(c: f64, x: f64) -> Taylor2 {
    let r = c / x;
    let d1 = -r / x;
    (r, d1, -2.0 * d1 / x)
}

/// Value and the first and second partial derivatives of a function of two
/// variables `f(a, b)`.
pub(crate) struct Taylor2Binary {
    pub f: f64,
    pub fa: f64,
    pub fb: f64,
    pub faa: f64,
    pub fab: f64,
    pub fbb: f64,
}

/// `atan2(a, b)` (a = y, b = x).
#[inline]
pub(crate) fn atan2(a: f64, b: f64) -> Taylor2Binary {
    let r2 = a * a + b * b;
    let inv = 1.0 / r2;
    let inv2 = inv * inv;
    Taylor2Binary {
        f: a.atan2(b),
        fa: b * inv,
        fb: -a * inv,
        faa: -2.0 * a * b * inv2,
        fab: (a * a - b * b) * inv2,
        fbb: 2.0 * a * b * inv2,
    }
}

/// `a^b` for `a > 0`.
#[inline]
pub(crate) fn pow(a: f64, b: f64) -> Taylor2Binary {
    let f = a.powf(b);
    let ln_a = a.ln();
    let am1 = f / a;
    Taylor2Binary {
        f,
        fa: b * am1,
        fb: f * ln_a,
        faa: b * (b - 1.0) * am1 / a,
        fab: am1 * (1.0 + b * ln_a),
        fbb: f * ln_a * ln_a,
    }
}

/// `hypot(a, b) = sqrt(a² + b²)`, value as `f64::hypot`.
#[inline]
pub(crate) fn hypot(a: f64, b: f64) -> Taylor2Binary {
    let h = a.hypot(b);
    let inv = 1.0 / h;
    let inv3 = inv * inv * inv;
    Taylor2Binary {
        f: h,
        fa: a * inv,
        fb: b * inv,
        faa: b * b * inv3,
        fab: -a * b * inv3,
        fbb: a * a * inv3,
    }
}

/// Implements [`Scalar`] for a dual type whose private `chain(Taylor2)` applies an
/// elementary function's value and derivatives and whose `binary(b, Taylor2Binary)`
/// does the same for two arguments: `Dual` and `Dual2` share every method.
macro_rules! impl_scalar_by_chain {
    ($ty:ident) => {
        impl<const N: usize> $crate::Scalar for $ty<N> {
            #[inline]
            fn cst(v: f64) -> Self {
                Self::constant(v)
            }
            #[inline]
            fn re(&self) -> f64 {
                self.re
            }
            #[inline]
            fn sqrt(self) -> Self {
                self.chain(el::sqrt(self.re))
            }
            #[inline]
            fn exp(self) -> Self {
                self.chain(el::exp(self.re))
            }
            #[inline]
            fn ln(self) -> Self {
                self.chain(el::ln(self.re))
            }
            #[inline]
            fn log10(self) -> Self {
                self.chain(el::log10(self.re))
            }
            #[inline]
            fn sin(self) -> Self {
                self.chain(el::sin(self.re))
            }
            #[inline]
            fn cos(self) -> Self {
                self.chain(el::cos(self.re))
            }
            #[inline]
            fn tan(self) -> Self {
                self.chain(el::tan(self.re))
            }
            #[inline]
            fn asin(self) -> Self {
                self.chain(el::asin(self.re))
            }
            #[inline]
            fn acos(self) -> Self {
                self.chain(el::acos(self.re))
            }
            #[inline]
            fn atan(self) -> Self {
                self.chain(el::atan(self.re))
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                self.binary(x, el::atan2(self.re, x.re))
            }
            #[inline]
            fn pow(self, p: Self) -> Self {
                self.binary(p, el::pow(self.re, p.re))
            }
            #[inline]
            fn hypot(self, other: Self) -> Self {
                self.binary(other, el::hypot(self.re, other.re))
            }
            #[inline]
            fn sinh(self) -> Self {
                self.chain(el::sinh(self.re))
            }
            #[inline]
            fn cosh(self) -> Self {
                self.chain(el::cosh(self.re))
            }
            #[inline]
            fn tanh(self) -> Self {
                self.chain(el::tanh(self.re))
            }
            #[inline]
            fn powi(self, n: i32) -> Self {
                self.chain(el::powi(self.re, n))
            }
            #[inline]
            fn powf(self, p: f64) -> Self {
                self.chain(el::powf(self.re, p))
            }
            #[inline]
            fn abs(self) -> Self {
                self.chain(el::abs(self.re))
            }
            #[inline]
            fn recip(self) -> Self {
                self.chain(el::recip(self.re))
            }
            #[inline]
            fn sq(self) -> Self {
                self.chain(el::sq(self.re))
            }
            #[inline]
            fn sin_cos(self) -> (Self, Self) {
                let (s, c) = self.re.sin_cos();
                (self.chain((s, c, -s)), self.chain((c, -s, -c)))
            }
        }
    };
}
pub(crate) use impl_scalar_by_chain;

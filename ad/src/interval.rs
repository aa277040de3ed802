//! Interval arithmetic as a [`Scalar`]: the same generic physics and geometry
//! code, run on [`Interval`]s, returns an interval that contains every value
//! the `f64` code can take for inputs in the input intervals (an enclosure).
//!
//! Every operation rounds outward (the lower end one ulp down, the upper end
//! one ulp up), so round-off cannot shrink an enclosure. Functions that this
//! crate does not enclose tightly return a valid wider one (e.g. `[−1, 1]` for
//! `sin` of a wide interval). An operation outside the domain (the square root
//! of a negative number, a division by an interval containing 0) returns the
//! whole line `[−∞, +∞]`, which is still an enclosure, never a panic; NaN
//! inputs give NaN ends, which callers must treat as "unknown".

use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::Scalar;

/// A closed interval `[lo, hi]` of reals.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

#[inline]
fn down(x: f64) -> f64 {
    if x.is_finite() {
        x.next_down()
    } else {
        x
    }
}

#[inline]
fn up(x: f64) -> f64 {
    if x.is_finite() {
        x.next_up()
    } else {
        x
    }
}

impl Interval {
    /// `[lo, hi]` (swapped if given in the wrong order).
    #[inline]
    pub fn new(lo: f64, hi: f64) -> Self {
        if lo <= hi {
            Interval { lo, hi }
        } else {
            Interval { lo: hi, hi: lo }
        }
    }

    /// The degenerate interval `[v, v]`.
    #[inline]
    pub fn point(v: f64) -> Self {
        Interval { lo: v, hi: v }
    }

    /// `[−∞, +∞]`.
    pub const WHOLE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// Widened outward by one ulp at each end.
    #[inline]
    fn rounded(lo: f64, hi: f64) -> Self {
        Interval {
            lo: down(lo),
            hi: up(hi),
        }
    }

    /// `hi − lo`.
    #[inline]
    pub fn width(&self) -> f64 {
        self.hi - self.lo
    }

    /// `(lo + hi)/2`.
    #[inline]
    pub fn mid(&self) -> f64 {
        0.5 * (self.lo + self.hi)
    }

    /// `max(|lo|, |hi|)`: the largest magnitude in the interval.
    #[inline]
    pub fn mag(&self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }

    /// Whether `v` lies in the interval.
    #[inline]
    pub fn contains(&self, v: f64) -> bool {
        self.lo <= v && v <= self.hi
    }

    /// The smallest interval containing both.
    #[inline]
    pub fn hull(&self, other: &Interval) -> Interval {
        Interval {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    fn mul_i(self, o: Interval) -> Interval {
        let c = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        if c.iter().any(|v| v.is_nan()) {
            // 0 · ∞: the product is unbounded.
            return Interval::WHOLE;
        }
        let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Interval::rounded(lo, hi)
    }

    fn recip_i(self) -> Interval {
        if self.lo > 0.0 || self.hi < 0.0 {
            Interval::rounded(1.0 / self.hi, 1.0 / self.lo)
        } else {
            Interval::WHOLE
        }
    }

    /// An enclosure of a monotone non-decreasing `f` on the interval.
    fn increasing(self, f: impl Fn(f64) -> f64) -> Interval {
        Interval::rounded(f(self.lo), f(self.hi))
    }

    /// An enclosure of a monotone non-increasing `f` on the interval.
    fn decreasing(self, f: impl Fn(f64) -> f64) -> Interval {
        Interval::rounded(f(self.hi), f(self.lo))
    }
}

impl Add for Interval {
    type Output = Interval;
    #[inline]
    fn add(self, o: Interval) -> Interval {
        Interval::rounded(self.lo + o.lo, self.hi + o.hi)
    }
}
impl Sub for Interval {
    type Output = Interval;
    #[inline]
    fn sub(self, o: Interval) -> Interval {
        Interval::rounded(self.lo - o.hi, self.hi - o.lo)
    }
}
impl Mul for Interval {
    type Output = Interval;
    #[inline]
    fn mul(self, o: Interval) -> Interval {
        self.mul_i(o)
    }
}
impl Div for Interval {
    type Output = Interval;
    #[inline]
    fn div(self, o: Interval) -> Interval {
        self.mul_i(o.recip_i())
    }
}
impl Neg for Interval {
    type Output = Interval;
    #[inline]
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}
impl Add<f64> for Interval {
    type Output = Interval;
    #[inline]
    fn add(self, o: f64) -> Interval {
        self + Interval::point(o)
    }
}
impl Sub<f64> for Interval {
    type Output = Interval;
    #[inline]
    fn sub(self, o: f64) -> Interval {
        self - Interval::point(o)
    }
}
impl Mul<f64> for Interval {
    type Output = Interval;
    #[inline]
    fn mul(self, o: f64) -> Interval {
        self * Interval::point(o)
    }
}
impl Div<f64> for Interval {
    type Output = Interval;
    #[inline]
    fn div(self, o: f64) -> Interval {
        self / Interval::point(o)
    }
}

macro_rules! assign_ops {
    ($($tr:ident $f:ident $op:tt),*) => {$(
        impl $tr for Interval {
            #[inline]
            fn $f(&mut self, o: Interval) {
                *self = *self $op o;
            }
        }
        impl $tr<f64> for Interval {
            #[inline]
            fn $f(&mut self, o: f64) {
                *self = *self $op o;
            }
        }
    )*};
}
assign_ops!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /);

/// An enclosure of `sin` on `x`: the end values, widened to ±1 where a peak
/// `±π/2 + 2kπ` lies inside (and padded by 10⁻¹⁵ for the libm error).
fn sin_range(x: Interval) -> Interval {
    use std::f64::consts::{FRAC_PI_2, PI};
    if !(x.width() < PI) {
        return Interval::new(-1.0, 1.0);
    }
    // Extremes at π/2 + 2kπ (max) and −π/2 + 2kπ (min) inside the interval.
    let contains = |c: f64| {
        let k = ((x.lo - c) / (2.0 * PI)).ceil();
        c + k * 2.0 * PI <= x.hi
    };
    let (a, b) = (x.lo.sin(), x.hi.sin());
    // One ulp of slack on the branch test keeps the enclosure valid under round-off.
    let lo = if contains(-FRAC_PI_2) { -1.0 } else { a.min(b) };
    let hi = if contains(FRAC_PI_2) { 1.0 } else { a.max(b) };
    Interval::rounded(lo - 1e-15, hi + 1e-15).intersect_unit()
}

impl Interval {
    fn intersect_unit(self) -> Interval {
        Interval {
            lo: self.lo.max(-1.0),
            hi: self.hi.min(1.0),
        }
    }
}

impl Scalar for Interval {
    #[inline]
    fn cst(v: f64) -> Self {
        Interval::point(v)
    }
    /// The midpoint.
    #[inline]
    fn re(&self) -> f64 {
        self.mid()
    }
    fn sqrt(self) -> Self {
        if self.lo < 0.0 {
            return Interval::WHOLE;
        }
        self.increasing(f64::sqrt)
    }
    fn exp(self) -> Self {
        let r = self.increasing(f64::exp);
        Interval {
            lo: r.lo.max(0.0),
            hi: r.hi,
        }
    }
    fn ln(self) -> Self {
        if self.lo <= 0.0 {
            return Interval::WHOLE;
        }
        self.increasing(f64::ln)
    }
    fn sin(self) -> Self {
        sin_range(self)
    }
    fn cos(self) -> Self {
        sin_range(self + std::f64::consts::FRAC_PI_2)
    }
    fn tan(self) -> Self {
        self.sin() / self.cos()
    }
    fn asin(self) -> Self {
        if self.lo < -1.0 || self.hi > 1.0 {
            return Interval::WHOLE;
        }
        self.increasing(f64::asin)
    }
    fn acos(self) -> Self {
        if self.lo < -1.0 || self.hi > 1.0 {
            return Interval::WHOLE;
        }
        self.decreasing(f64::acos)
    }
    fn atan(self) -> Self {
        self.increasing(f64::atan)
    }
    fn atan2(self, x: Self) -> Self {
        if x.lo > 0.0 {
            (self / x).atan()
        } else {
            Interval::new(-std::f64::consts::PI, std::f64::consts::PI)
        }
    }
    fn sinh(self) -> Self {
        self.increasing(f64::sinh)
    }
    fn cosh(self) -> Self {
        let r = self.abs();
        r.increasing(f64::cosh)
    }
    fn tanh(self) -> Self {
        self.increasing(f64::tanh)
    }
    fn powi(self, n: i32) -> Self {
        if n == 0 {
            return Interval::point(1.0);
        }
        let mut out = Interval::point(1.0);
        let base = if n > 0 { self } else { self.recip_i() };
        if n % 2 == 0 {
            let a = base.abs();
            for _ in 0..n.unsigned_abs() {
                out = out * a;
            }
        } else {
            for _ in 0..n.unsigned_abs() {
                out = out * base;
            }
        }
        out
    }
    fn powf(self, p: f64) -> Self {
        if self.lo < 0.0 {
            return Interval::WHOLE;
        }
        if p >= 0.0 {
            self.increasing(|v| v.powf(p))
        } else {
            self.decreasing(|v| v.powf(p))
        }
    }
    fn abs(self) -> Self {
        if self.lo >= 0.0 {
            self
        } else if self.hi <= 0.0 {
            -self
        } else {
            Interval {
                lo: 0.0,
                hi: self.mag(),
            }
        }
    }
    fn recip(self) -> Self {
        self.recip_i()
    }
    fn sq(self) -> Self {
        let a = self.abs();
        a * a
    }
}

//! # polyfly-ad
//!
//! Forward-mode automatic differentiation: the [`Scalar`] trait, dual numbers for
//! first derivatives ([`Dual`]), a second-order type for Hessians ([`Dual2`]),
//! and outward-rounded interval arithmetic ([`Interval`]) for enclosures.
//! The dynamics and geometry crates are written against [`Scalar`] and depend on
//! this crate only; the solver re-exports it as `polyfly_solver::ad`.
//!
//! Physics and geometry are written once, generically over [`Scalar`]; `f64` runs
//! the plain values, `Dual<N>` adds the gradient with respect to `N` seeded inputs
//! and `Dual2<N>` the gradient and the (symmetric) Hessian, all in one forward pass
//! and on the stack. The value part of a dual result is bit-for-bit the `f64`
//! result of the same code.
//!
//! ```
//! use polyfly_ad::{Dual, Dual2, Scalar};
//!
//! /// Horizontal range of a projectile, m: speed `v` (m/s), elevation `th` (rad).
//! fn range<S: Scalar>(v: S, th: S) -> S {
//!     v * v * (th * 2.0).sin() / 9.81
//! }
//!
//! let plain = range(10.0, 0.5);
//! let [v, th] = Dual::<2>::variables([10.0, 0.5]);
//! let first = range(v, th);
//! assert_eq!(first.value(), plain);
//! assert!((first.gradient()[0] - 2.0 * plain / 10.0).abs() < 1e-12);
//! let [v, th] = Dual2::<2>::variables([10.0, 0.5]);
//! let second = range(v, th);
//! assert!((second.hessian_entry(0, 0) - 2.0 * plain / 100.0).abs() < 1e-12);
//! ```
//!
//! Cost: a `Dual<N>` operation is about `N` multiply-adds, a `Dual2<N>` product
//! about `2N(N+1)` over the inputs the operands depend on (see [`Dual2`]). Keep the
//! seeded inputs of a Hessian block to the variables that enter nonlinearly.

mod dual;
mod dual2;
mod elementary;
mod interval;
mod ops;
mod scalar;

pub use dual::Dual;
pub use dual2::Dual2;
pub use interval::Interval;
pub use scalar::Scalar;

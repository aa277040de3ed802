//! Sparse symmetric linear algebra for the KKT systems: a small [`KktSolver`]
//! trait with a sparse LDLᵀ backend on faer and a dense reference backend.

use thiserror::Error;

mod cached_ldl;
mod dense;
mod faer_ldl;
mod pattern;
mod refine;
#[doc(hidden)]
pub mod testing;

pub use dense::{DenseLdl, DENSE_ZERO_EIGENVALUE_TOLERANCE};
pub use faer_ldl::{FactorKind, FaerLdl, FaerLdlOptions, Threads};
pub use pattern::SymmetricLower;
pub use refine::{refine, refine_operator, RefineOutcome, RefineScratch, RefineSettings};

/// Inertia of a symmetric matrix: the numbers of positive, negative and zero
/// eigenvalues (read from the pivots D of an LDLᵀ factorization).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Inertia {
    /// Number of positive eigenvalues.
    pub positive: usize,
    /// Number of negative eigenvalues.
    pub negative: usize,
    /// Number of zero eigenvalues (or zero pivots: the matrix is singular).
    pub zero: usize,
}

/// Failure of the linear solver that is not a property of the matrix values
/// (a singular matrix is not an error: it is reported through [`Inertia::zero`]).
#[derive(Clone, Debug, Error, PartialEq)]
pub enum LinSolveError {
    /// The pattern is inconsistent (index out of range, upper-triangle entry, ...).
    #[error("invalid KKT pattern: {0}")]
    InvalidPattern(String),
    /// `factor` or `solve` called in the wrong order or with wrong lengths.
    #[error("linear solver misuse: {0}")]
    Usage(String),
    /// A non-finite value in the matrix or the right-hand side.
    #[error("non-finite value in the linear system")]
    NonFinite,
    /// Any other failure of the backend.
    #[error("linear solver failure: {0}")]
    Backend(String),
}

/// A solver for symmetric (indefinite) linear systems with a fixed sparsity
/// pattern: symbolic analysis once, numeric factorization every iteration.
///
/// The matrix is given by its **lower triangle** as (row, col) entries with
/// `row >= col`; duplicated entries are summed.
pub trait KktSolver: Send {
    /// Symbolic analysis (ordering, elimination tree) of the pattern; called once.
    fn analyze(&mut self, dim: usize, rows: &[usize], cols: &[usize]) -> Result<(), LinSolveError>;
    /// Numeric factorization with `values` in the order of the pattern's entries.
    /// A singular matrix (a zero pivot) returns `Ok` with `zero > 0`.
    fn factor(&mut self, values: &[f64]) -> Result<Inertia, LinSolveError>;
    /// Solves `K x = rhs` in place with the last successful factorization.
    fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinSolveError>;
    /// Static pivoting for the factorizations after this call (until the next
    /// `analyze`): `signs[i]` (+1 / −1, one per row of the caller's numbering) is the
    /// sign row `i`'s pivot has when the matrix is regularized as intended (0: no
    /// replacement in row `i`); a pivot
    /// lost to cancellation (`|d| <= tolerance · Σ|terms|`) becomes
    /// `signs[i] · perturbation · max|K_ij|`, and the factor is then that of a nearby
    /// matrix, so the caller must refine against the true one. `signs` empty turns
    /// it off. Returns whether the backend supports it (the default: no; a backend
    /// that wraps another must forward this and [`KktSolver::perturbed_pivots`]).
    fn set_static_pivoting(
        &mut self,
        _signs: &[i8],
        _tolerance: f64,
        _perturbation: f64,
    ) -> Result<bool, LinSolveError> {
        Ok(false)
    }
    /// Pivots that static pivoting replaced in the last factorization (0 if off or
    /// unsupported).
    fn perturbed_pivots(&self) -> usize {
        0
    }
}

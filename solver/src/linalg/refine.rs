//! Iterative refinement of a solution against a (possibly unregularized) matrix.

use super::pattern::SymmetricLower;
use super::{KktSolver, LinSolveError};

/// Stopping rules of [`refine`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefineSettings {
    /// Corrections attempted at most (Ipopt: `max_refinement_steps` = 10).
    pub max_steps: usize,
    /// Corrections attempted at least, even if the residual ratio is already small
    /// (Ipopt: `min_refinement_steps` = 1).
    pub min_steps: usize,
    /// Stop once the residual ratio (see [`RefineOutcome::residual_ratio`]) is at or
    /// below this value (Ipopt's `residual_ratio_max` = 1e-10 plays this role).
    pub residual_ratio_max: f64,
    /// A correction is kept only if it brings the residual ratio below
    /// `improvement_factor ×` the previous one; otherwise it is undone and refinement
    /// stops (Ipopt: `residual_improvement_factor` ≈ 1).
    pub improvement_factor: f64,
}

impl Default for RefineSettings {
    fn default() -> Self {
        Self {
            max_steps: 10,
            min_steps: 1,
            residual_ratio_max: 1e-10,
            improvement_factor: 0.999_999_999,
        }
    }
}

/// What [`refine`] achieved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefineOutcome {
    /// Corrections kept.
    pub steps: usize,
    /// Final `‖b − K x‖∞`.
    pub residual_inf: f64,
    /// Final normwise backward error `‖b − K x‖∞ / (‖K‖∞ ‖x‖∞ + ‖b‖∞)`, with `‖K‖∞`
    /// the largest absolute row sum of the full symmetric matrix (0 if `b = 0` and
    /// `x = 0`).
    pub residual_ratio: f64,
    /// Whether `residual_ratio <= residual_ratio_max`.
    pub converged: bool,
}

/// Reusable buffers of [`refine`] (resized on demand, so one value serves any size).
#[derive(Clone, Debug, Default)]
pub struct RefineScratch {
    residual: Vec<f64>,
    correction: Vec<f64>,
    row_sums: Vec<f64>,
    merged: Vec<f64>,
}

/// Improves `x` as a solution of `K x = b` by iterative refinement, where `K` is
/// given by `matrix` and `values` and the corrections `K̃ dx = r` are solved with the
/// last factorization of `solver`.
///
/// `K̃` may differ from `K`: the interior-point method factors the regularized KKT
/// matrix (with `δw`, `δc`) and refines against the unregularized one, so that the
/// step solves the true Newton system. On entry `x` holds an initial solution
/// (usually `K̃⁻¹ b` from [`KktSolver::solve_in_place`]); on exit it holds the best
/// iterate found (a correction that does not reduce the residual ratio is undone).
///
/// Errors: length mismatches ([`LinSolveError::Usage`]), non-finite `b` or `x`
/// ([`LinSolveError::NonFinite`]), and any error of the solver's solve.
pub fn refine<S: KktSolver + ?Sized>(
    solver: &mut S,
    matrix: &SymmetricLower,
    values: &[f64],
    b: &[f64],
    x: &mut [f64],
    settings: &RefineSettings,
    scratch: &mut RefineScratch,
) -> Result<RefineOutcome, LinSolveError> {
    let RefineScratch {
        row_sums, merged, ..
    } = scratch;
    let k_norm = matrix.inf_norm(values, merged, row_sums)?;
    let residual = |x: &[f64], r: &mut [f64]| matrix.residual(values, x, b, r);
    refine_operator(solver, residual, k_norm, b, x, settings, scratch)
}

/// [`refine`] against a matrix given as an operator: `residual(x, r)` writes
/// `r = b − K x`, and `k_norm` is `‖K‖∞` (or an upper bound). Lets a caller refine
/// against a matrix that differs from the stored values in a few entries without
/// storing a modified copy.
pub fn refine_operator<S, F>(
    solver: &mut S,
    mut residual_of: F,
    k_norm: f64,
    b: &[f64],
    x: &mut [f64],
    settings: &RefineSettings,
    scratch: &mut RefineScratch,
) -> Result<RefineOutcome, LinSolveError>
where
    S: KktSolver + ?Sized,
    F: FnMut(&[f64], &mut [f64]) -> Result<(), LinSolveError>,
{
    let n = b.len();
    if x.len() != n {
        return Err(LinSolveError::Usage(format!(
            "refine: b of length {n}, x of length {}",
            x.len()
        )));
    }
    if b.iter().chain(x.iter()).any(|v| !v.is_finite()) {
        return Err(LinSolveError::NonFinite);
    }
    let RefineScratch {
        residual,
        correction,
        ..
    } = scratch;
    residual.resize(n, 0.0);
    correction.resize(n, 0.0);

    let b_norm = inf_norm(b);
    let ratio_of = |res: &[f64], x: &[f64]| {
        let denom = k_norm * inf_norm(x) + b_norm;
        let r = inf_norm(res);
        if denom > 0.0 {
            r / denom
        } else {
            r
        }
    };

    residual_of(x, residual)?;
    let mut residual_inf = inf_norm(residual);
    let mut ratio = ratio_of(residual, x);
    if !ratio.is_finite() {
        return Err(LinSolveError::NonFinite);
    }
    let mut steps = 0;
    for attempt in 0..settings.max_steps {
        if ratio <= settings.residual_ratio_max && attempt >= settings.min_steps {
            break;
        }
        if residual_inf == 0.0 {
            break;
        }
        correction.copy_from_slice(residual);
        solver.solve_in_place(correction)?;
        // correction ← trial point x + dx; x itself is kept until the trial is accepted.
        for (t, &xi) in correction.iter_mut().zip(x.iter()) {
            *t += xi;
        }
        residual_of(correction, residual)?;
        let new_ratio = ratio_of(residual, correction);
        // No improvement (or a NaN ratio): keep x and stop.
        let improved = new_ratio < settings.improvement_factor * ratio;
        if !improved {
            break;
        }
        x.copy_from_slice(correction);
        steps += 1;
        ratio = new_ratio;
        residual_inf = inf_norm(residual);
    }
    Ok(RefineOutcome {
        steps,
        residual_inf,
        residual_ratio: ratio,
        converged: ratio <= settings.residual_ratio_max,
    })
}

fn inf_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

//! What `solve()` returns: the status, the best iterate with its multipliers, and
//! statistics (counts and the time split).

use crate::log::IterationRecord;
use crate::status::SolveStatus;
use std::time::Duration;

/// Counters and timings of one solve.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SolveStats {
    /// Wall time of the whole `solve()`.
    pub total_time: Duration,
    /// Time spent in the problem's callbacks.
    pub function_eval_time: Duration,
    /// Time spent in factorizations and solves of the KKT system.
    pub linear_algebra_time: Duration,
    /// Objective evaluations.
    pub n_eval_f: usize,
    /// Gradient evaluations.
    pub n_eval_grad_f: usize,
    /// Constraint evaluations.
    pub n_eval_g: usize,
    /// Jacobian evaluations.
    pub n_eval_jac_g: usize,
    /// Hessian evaluations.
    pub n_eval_h: usize,
    /// Numeric factorizations of the KKT matrix.
    pub n_factorizations: usize,
    /// Solves with a KKT factorization (search directions, second-order
    /// corrections, oracle probes, multiplier estimates), restoration included.
    pub n_kkt_solves: usize,
    /// Iterative-refinement steps of those solves (each one back-substitution and
    /// one residual), restoration included.
    pub n_refinement_steps: usize,
    /// Iterations spent in the restoration phase.
    pub restoration_iterations: usize,
    /// Least-squares re-estimates of the constraint multipliers after a crawl
    /// (`crawl_reset_iters`).
    pub crawl_resets: usize,
    /// Rows turned into variable bounds by the presolve.
    pub presolved_rows: usize,
}

impl SolveStats {
    /// Everything that is neither function evaluation nor linear algebra.
    pub fn other_time(&self) -> Duration {
        self.total_time
            .saturating_sub(self.function_eval_time)
            .saturating_sub(self.linear_algebra_time)
    }
}

/// Result of a solve: the status and the best iterate, in the user's (unscaled) terms.
///
/// Multipliers follow the sign convention of [`crate::InitialMultipliers`]: the
/// Lagrangian is `f + λᵀg − z_lᵀ(x − x_l) + z_uᵀ(x − x_u)`, `z_l, z_u ≥ 0`.
#[derive(Clone, Debug, PartialEq)]
pub struct SolveResult {
    /// How the solve ended.
    pub status: SolveStatus,
    /// Primal point (length n).
    pub x: Vec<f64>,
    /// Constraint multipliers λ (length m).
    pub lambda: Vec<f64>,
    /// Lower-bound multipliers (length n; 0 where there is no bound).
    pub z_l: Vec<f64>,
    /// Upper-bound multipliers (length n; 0 where there is no bound).
    pub z_u: Vec<f64>,
    /// Constraint values g(x) (length m).
    pub g: Vec<f64>,
    /// Objective f(x).
    pub objective: f64,
    /// Largest violation of a constraint row or variable bound (unscaled, ∞-norm).
    pub constraint_violation: f64,
    /// Unscaled dual infeasibility ‖∇f + Jᵀλ − z_l + z_u‖∞.
    pub dual_infeasibility: f64,
    /// Unscaled complementarity (∞-norm).
    pub complementarity: f64,
    /// Iterations done (restoration iterations included).
    pub iterations: usize,
    /// Counts and timings.
    pub stats: SolveStats,
    /// Every iteration record, when `keep_history` is set.
    pub history: Option<Vec<IterationRecord>>,
}

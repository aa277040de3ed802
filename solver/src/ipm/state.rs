//! The solver's state in named parts: the iterate with its evaluations
//! ([`Point`], also the type of the trial point and of the watchdog's stored point),
//! the search direction ([`Direction`]), the work vectors, the barrier and
//! line-search state, the best iterate, the output and the restoration role.

use super::barrier::MuState;
use super::iterate::Iterate;
use super::linesearch::Filter;
use super::structure::Structure;
use super::RestoExitTest;
use crate::log::{IterationRecord, Logger, Observer, StepTag};
use std::time::Duration;

/// A primal-dual iterate and the problem functions evaluated at it, all scaled.
///
/// The current point has every buffer; a trial point only needs `f`, `g` and `c`
/// (its derivative buffers stay empty: derivatives are evaluated once a trial point
/// is accepted).
#[derive(Clone, Debug, Default)]
pub(crate) struct Point {
    /// `(w, y, z_l, z_u)`.
    pub iterate: Iterate,
    /// Objective value.
    pub f: f64,
    /// Objective gradient, length n.
    pub grad: Vec<f64>,
    /// Constraint values g(x), length m.
    pub g: Vec<f64>,
    /// Constraint residual `c(w)` of the equality form (g − rhs or g − slack), length m.
    pub c: Vec<f64>,
    /// Jacobian values in the problem's pattern order.
    pub jac: Vec<f64>,
    /// Lagrangian Hessian values (lower triangle, the problem's pattern order).
    pub hess: Vec<f64>,
}

impl Point {
    /// A point with every buffer allocated (the iterate is sized by [`Point::reset_iterate`]).
    pub(crate) fn with_derivatives(n: usize, m: usize, nnz_jac: usize, nnz_hess: usize) -> Self {
        Point {
            iterate: Iterate::default(),
            f: 0.0,
            grad: vec![0.0; n],
            g: vec![0.0; m],
            c: vec![0.0; m],
            jac: vec![0.0; nnz_jac],
            hess: vec![0.0; nnz_hess],
        }
    }

    /// A trial point: values only, no derivative buffers.
    pub(crate) fn values_only(m: usize) -> Self {
        Point {
            g: vec![0.0; m],
            c: vec![0.0; m],
            ..Point::default()
        }
    }

    /// Sizes the iterate for `st` (all zeros).
    pub(crate) fn reset_iterate(&mut self, st: &Structure) {
        self.iterate = Iterate::zeros(st);
    }

    /// Copies `other` into `self`; allocates only if the sizes differ (the first time).
    pub(crate) fn assign(&mut self, other: &Point) {
        if self.iterate.w.len() != other.iterate.w.len()
            || self.iterate.zl.len() != other.iterate.zl.len()
            || self.iterate.zu.len() != other.iterate.zu.len()
            || self.iterate.y.len() != other.iterate.y.len()
        {
            self.iterate = other.iterate.clone();
        } else {
            self.iterate.assign(&other.iterate);
        }
        self.f = other.f;
        copy_into(&mut self.grad, &other.grad);
        copy_into(&mut self.g, &other.g);
        copy_into(&mut self.c, &other.c);
        copy_into(&mut self.jac, &other.jac);
        copy_into(&mut self.hess, &other.hess);
    }
}

/// The search direction and the second-order correction's vectors.
#[derive(Clone, Debug, Default)]
pub(crate) struct Direction {
    /// Primal step, length n + ns.
    pub dw: Vec<f64>,
    /// Constraint-multiplier step, length m.
    pub dy: Vec<f64>,
    /// Lower-bound multiplier step.
    pub dzl: Vec<f64>,
    /// Upper-bound multiplier step.
    pub dzu: Vec<f64>,
    /// Primal step of a second-order correction.
    pub dw_soc: Vec<f64>,
    /// Multiplier step of a second-order correction.
    pub dy_soc: Vec<f64>,
    /// Accumulated constraint residual of the second-order corrections.
    pub c_soc: Vec<f64>,
}

impl Direction {
    /// A zero direction for `nw` primal entries and `m` rows (the bound-multiplier
    /// steps are sized by [`Direction::size_bound_steps`]).
    pub(crate) fn new(nw: usize, m: usize) -> Self {
        Direction {
            dw: vec![0.0; nw],
            dy: vec![0.0; m],
            dzl: Vec::new(),
            dzu: Vec::new(),
            dw_soc: vec![0.0; nw],
            dy_soc: vec![0.0; m],
            c_soc: vec![0.0; m],
        }
    }

    /// Sizes the bound-multiplier steps for `st` (all zeros).
    pub(crate) fn size_bound_steps(&mut self, st: &Structure) {
        self.dzl = vec![0.0; st.lower.len()];
        self.dzu = vec![0.0; st.upper.len()];
    }

    /// Copies `other` into `self`; allocates only if the sizes differ (the first time).
    pub(crate) fn assign(&mut self, other: &Direction) {
        copy_into(&mut self.dw, &other.dw);
        copy_into(&mut self.dy, &other.dy);
        copy_into(&mut self.dzl, &other.dzl);
        copy_into(&mut self.dzu, &other.dzu);
        copy_into(&mut self.dw_soc, &other.dw_soc);
        copy_into(&mut self.dy_soc, &other.dy_soc);
        copy_into(&mut self.c_soc, &other.c_soc);
    }
}

/// `dst = src`, without allocating when the lengths agree.
fn copy_into(dst: &mut Vec<f64>, src: &[f64]) {
    if dst.len() == src.len() {
        dst.copy_from_slice(src);
    } else {
        dst.clear();
        dst.extend_from_slice(src);
    }
}

/// Vectors reused by every iteration.
#[derive(Clone, Debug, Default)]
pub(crate) struct WorkVectors {
    /// Right-hand side of the Newton system, primal part (length n + ns).
    pub rhs_w: Vec<f64>,
    /// Right-hand side of the Newton system, constraint part (length m).
    pub rhs_y: Vec<f64>,
    /// `∇_w L` at the current iterate (the dual residual), length n + ns.
    pub lagrangian_gradient: Vec<f64>,
    /// Scratch of length n + ns.
    pub scratch_w: Vec<f64>,
    /// Scratch of length m.
    pub scratch_y: Vec<f64>,
}

impl WorkVectors {
    /// Zero vectors for `nw` primal entries and `m` rows.
    pub(crate) fn new(nw: usize, m: usize) -> Self {
        WorkVectors {
            rhs_w: vec![0.0; nw],
            rhs_y: vec![0.0; m],
            lagrangian_gradient: vec![0.0; nw],
            scratch_w: vec![0.0; nw],
            scratch_y: vec![0.0; m],
        }
    }
}

/// The barrier parameter and what its update needs.
#[derive(Clone, Debug)]
pub(crate) struct BarrierState {
    /// μ.
    pub mu: f64,
    /// Fraction-to-the-boundary parameter τ = max(τ_min, 1 − μ).
    pub tau: f64,
    /// State of the adaptive strategy.
    pub adaptive: MuState,
}

impl Default for BarrierState {
    fn default() -> Self {
        BarrierState {
            mu: 0.1,
            tau: 0.99,
            adaptive: MuState::default(),
        }
    }
}

/// The watchdog (Chamberlain et al.; Ipopt's `watchdog_shortened_iter_trigger`): after
/// a run of shortened steps, full steps are taken without the filter for up to
/// `watchdog_trial_iter_max` iterations; if none of them is acceptable to the point
/// stored here, the solver returns to it and backtracks along its direction.
///
/// Its point and direction are kept allocated between activations.
#[derive(Clone, Debug, Default)]
pub(crate) struct Watchdog {
    /// Whether the watchdog is running.
    pub active: bool,
    /// The point it returns to.
    pub point: Point,
    /// The direction at that point.
    pub direction: Direction,
    /// θ, φ and ∇φᵀdw at that point.
    pub reference: StepReference,
    /// Fraction-to-the-boundary step of the direction (primal).
    pub alpha_max: f64,
    /// Fraction-to-the-boundary step of the direction (bound multipliers).
    pub alpha_z: f64,
    /// μ when it started (a μ change ends it).
    pub mu: f64,
    /// Full steps taken (and not acceptable) since the start.
    pub trials: usize,
}

/// Ipopt's soft restoration phase: after a failed line search, steps along the
/// search direction are accepted while they reduce the primal-dual error of the
/// barrier problem, for at most `max_soft_resto_iters` iterations; a step that the
/// filter accepts as well ends the phase.
#[derive(Clone, Debug, Default)]
pub(crate) struct SoftRestoration {
    /// Whether the phase is running.
    pub active: bool,
    /// Soft steps taken in this phase.
    pub iterations: usize,
    /// The point a rejected soft step returns to (kept allocated between uses).
    pub saved: Point,
}

/// Data of the current point that every trial point is compared with.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct StepReference {
    /// θ = ‖c‖₁.
    pub theta: f64,
    /// Barrier objective φ_μ.
    pub phi: f64,
    /// ∇φᵀ dw.
    pub gd: f64,
}

/// The filter and the line-search heuristics around it.
#[derive(Clone, Debug, Default)]
pub(crate) struct LineSearchState {
    /// The filter of (θ, φ) pairs.
    pub filter: Filter,
    /// θ_max: trial points above it are rejected.
    pub theta_max: f64,
    /// θ_min: below it f-type steps need the Armijo condition.
    pub theta_min: f64,
    /// The last step was tiny (μ may decrease without the barrier test).
    pub tiny_step: bool,
    /// Consecutive tiny steps.
    pub tiny_count: usize,
    /// Consecutive accepted steps shorter than the fraction-to-the-boundary step
    /// (the watchdog's trigger).
    pub shortened_count: usize,
    /// The watchdog.
    pub watchdog: Watchdog,
    /// Whether the last trial point rejected in this line search was rejected by
    /// the filter (and not by the sufficient-decrease test).
    pub last_rejection_by_filter: bool,
    /// Successive iterations whose last rejected trial point was rejected by the
    /// filter (`filter_reset_trigger`).
    pub successive_filter_rejections: usize,
    /// Filter resets so far (`max_filter_resets`).
    pub filter_resets: usize,
    /// The soft restoration phase.
    pub soft: SoftRestoration,
}

/// The iterate with the smallest optimality error so far.
#[derive(Clone, Debug, Default)]
pub(crate) struct BestIterate {
    /// The iterate.
    pub iterate: Iterate,
    /// Its E₀.
    pub error: f64,
    /// Whether `iterate` holds one.
    pub valid: bool,
}

/// What the acceptable-termination test counts.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct AcceptableState {
    /// Consecutive acceptable iterations.
    pub count: usize,
    /// Objective (user units) of the previous iteration, if any.
    pub previous_objective: Option<f64>,
    /// Objective (user units) of the current iteration, if recorded.
    pub current_objective: Option<f64>,
}

/// Where the iterations are reported.
pub(crate) struct Output<'a> {
    /// The text log.
    pub logger: Logger,
    /// The observer called after every iteration.
    pub observer: Option<Box<dyn Observer + 'a>>,
    /// Every iteration's record (with `keep_history`).
    pub history: Vec<IterationRecord>,
    /// The record of the last iteration (the step columns of the next row).
    pub last_record: IterationRecord,
}

/// Whether this solver solves a restoration NLP for an outer solver, and what the
/// restoration phases it ran itself cost.
pub(crate) struct RestorationRole<'a, P> {
    /// This solver solves a restoration NLP.
    pub is_restoration: bool,
    /// The outer problem's exit test, run on every iterate (restoration only).
    pub exit_test: Option<RestoExitTest<'a, P>>,
    /// Iterations of the outer solver before this one started (for the table).
    pub iter_offset: usize,
    /// Iterations spent in restoration phases.
    pub iterations: usize,
    /// Linear-algebra time of the restoration solvers.
    pub linear_time: Duration,
    /// Factorizations of the restoration solvers.
    pub factorizations: usize,
    /// The backend of the last restoration solver, analyzed (the next phase
    /// reuses it when its KKT pattern is the same).
    pub analyzed_backend: Option<super::kkt::AnalyzedBackend>,
    /// KKT solves of the restoration solvers.
    pub solves: usize,
    /// Refinement steps of the restoration solvers.
    pub refinement_steps: usize,
}

impl<P> Default for RestorationRole<'_, P> {
    fn default() -> Self {
        RestorationRole {
            is_restoration: false,
            exit_test: None,
            iter_offset: 0,
            iterations: 0,
            linear_time: Duration::ZERO,
            factorizations: 0,
            solves: 0,
            refinement_steps: 0,
            analyzed_backend: None,
        }
    }
}

/// The table row before the first iteration.
pub(crate) fn empty_record() -> IterationRecord {
    IterationRecord {
        iter: 0,
        restoration: false,
        objective: 0.0,
        inf_pr: 0.0,
        inf_du: 0.0,
        mu: 0.0,
        d_norm: 0.0,
        regularization: None,
        alpha_du: 0.0,
        alpha_pr: 0.0,
        step_tag: StepTag::None,
        ls_trials: 0,
    }
}

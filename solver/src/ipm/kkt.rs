//! The reduced KKT system in a fixed pattern (built once), its numeric refill,
//! the inertia-correction loop (Algorithm IC of Wächter & Biegler, §3.1) and the
//! solve with iterative refinement.
//!
//! With `Σ = diag(z_l/(w − w_l) + z_u/(w_u − w))` the full Newton system in
//! `(dx, ds, dy)` is
//!
//! ```text
//! [ W + Σx + δw I        0          Jᵀ   ] [dx]   [r_x]
//! [      0          Σs + δw I     −E_Iᵀ  ] [ds] = [r_s]
//! [      J             −E_I       −δc I  ] [dy]   [r_y]
//! ```
//!
//! The slack step is eliminated, `ds = (r_s + dy_I)/(Σs + δw)`, which leaves the
//! `(n + m)`-dimensional matrix `[[W + Σx + δw I, Jᵀ], [J, −D]]` with
//! `D = δc` on equality rows and `δc + 1/(Σs + δw)` on inequality rows. Its
//! inertia must be `(n, m, 0)`. `δc > 0` is kept in every factorization (faer's
//! LDLᵀ does not pivot across the elimination tree); the refinement target is the
//! system with Ipopt's `δc` (zero unless the matrix was found singular).

use super::structure::{RowKind, Structure};
use crate::linalg::{
    refine_operator, KktSolver, LinSolveError, RefineScratch, RefineSettings, SymmetricLower,
};
use crate::settings::Settings;
use std::time::{Duration, Instant};

/// Why no search direction could be computed.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum StepFailure {
    /// δw exceeded `max_hessian_perturbation`.
    PerturbationTooLarge,
    /// The linear solver failed (non-finite values, ...).
    Linear(LinSolveError),
}

/// A KKT backend whose symbolic analysis (ordering, elimination tree) is done,
/// with the pattern it was done for: the restoration phases of one solve share
/// it (each phase builds a new restoration solver, mostly on the same pattern).
pub(crate) struct AnalyzedBackend {
    solver: Box<dyn KktSolver>,
    dim: usize,
    rows: Vec<usize>,
    cols: Vec<usize>,
}

pub(crate) struct Kkt {
    n: usize,
    m: usize,
    nnz_h: usize,
    nnz_j: usize,
    pattern: SymmetricLower,
    /// 0 for Hessian entries of fixed variables, 1 otherwise.
    pub(super) hess_mask: Vec<f64>,
    /// 0 for Jacobian entries of fixed variables or free rows, 1 otherwise.
    pub(super) jac_mask: Vec<f64>,
    values: Vec<f64>,
    /// The refinement target's constraint diagonal: the target is `values` except on
    /// these `m` entries (Ipopt's δc instead of the factorization's), so only they
    /// are stored.
    target_diagonal: Vec<f64>,
    /// `‖target‖∞`, computed at the first solve after each factorization (it costs
    /// as much as a matrix-vector product, and most factorizations are only probes
    /// of the inertia that are never solved with).
    target_norm: Option<f64>,
    /// Scratch of the norm computation.
    norm_scratch: Vec<f64>,
    pub(super) solver: Box<dyn KktSolver>,
    pub(super) b: Vec<f64>,
    sol: Vec<f64>,
    scratch: RefineScratch,
    refine_settings: RefineSettings,
    /// Σ per entry of w (0 for fixed variables).
    pub sigma: Vec<f64>,
    /// δw of the current factorization.
    pub delta_w: f64,
    /// Last nonzero δw that gave the right inertia.
    pub delta_w_last: f64,
    /// Consecutive inertia corrections that ended with δw > 0 (0 after one that
    /// succeeded with δw = 0).
    pub perturbed_streak: usize,
    /// Iterations left in which the correction starts at `δw_last` itself instead
    /// of `κw⁻ · δw_last` (a decrease that failed is not retried at once).
    pub decrease_hold: usize,
    /// Length of the next hold: doubles with every decrease trial that fails in a
    /// row (up to `perturbation_hold_max`), 0 after one that succeeds.
    pub decrease_backoff: usize,
    /// Factorizations of the last call of the inertia correction (for the tests
    /// and the statistics of the trial sequence).
    pub last_trials: usize,
    /// Iterations of a perturbed streak left before δw = 0 is probed again.
    pub probe_wait: usize,
    /// The current gap between δw = 0 probes of a streak.
    pub probe_gap: usize,
    /// δc used in the factorization.
    pub delta_c: f64,
    /// Whether the factorization's δc is raised to Ipopt's singular-matrix value
    /// `δ̄c μ^κc` for the rest of the solve: set when a wrong inertia at δw = 0 turned
    /// out to be round-off (the same matrix with the larger δc had the right one).
    pub delta_c_raised: bool,
    /// μ of the last raise of δc that did not fix the inertia (the wrong inertia was
    /// the Hessian's): not tried again before μ changes.
    pub delta_c_raise_failed_mu: f64,
    /// Raises of δc that did not fix the inertia in this solve; after
    /// [`MAX_DELTA_C_RAISE_FAILURES`] the problem's wrong inertia is taken to be the
    /// Hessian's (a nonconvex problem) and no raise is tried again.
    pub delta_c_raise_failures: usize,
    /// δc of the refinement target.
    pub delta_c_target: f64,
    pub time: Duration,
    pub n_factorizations: usize,
    /// Solves with a factorization (each with its refinement).
    pub n_solves: usize,
    /// Iterative-refinement steps of those solves (one back-substitution each).
    pub n_refinement_steps: usize,
    /// Whether the last factorization is usable.
    pub factored: bool,
    /// Residual ratio of the last solve after iterative refinement.
    pub residual_ratio: f64,
    /// Whether the last factorization had the wrong inertia and was accepted by the
    /// curvature test (`neg_curv_test_tol`); its direction is then already solved.
    pub curvature_accepted: bool,
    /// Factorizations with the wrong inertia accepted by the curvature test.
    pub n_curvature_accepts: usize,
    /// Curvature tests that failed (δw grew after them).
    pub n_curvature_rejects: usize,
}

/// The curvature test of a factorization with the wrong inertia: solves for the
/// search direction and says whether it may be used (see `neg_curv_test_tol`).
pub(crate) type CurvatureTest<'t> = &'t mut dyn FnMut(&mut Kkt) -> bool;

impl Kkt {
    /// The KKT system of `st`, with `solver` as the backend; if `analyzed` was
    /// analyzed for the same pattern, that backend is used instead and the
    /// symbolic analysis is skipped.
    pub(crate) fn new(
        st: &Structure,
        mut solver: Box<dyn KktSolver>,
        settings: &Settings,
        analyzed: Option<AnalyzedBackend>,
    ) -> Result<Kkt, LinSolveError> {
        let (n, m) = (st.n, st.m);
        let nnz_h = st.hess_rows.len();
        let nnz_j = st.jac_rows.len();
        let total = nnz_h + n + nnz_j + m;
        let mut rows = Vec::with_capacity(total);
        let mut cols = Vec::with_capacity(total);
        rows.extend_from_slice(&st.hess_rows);
        cols.extend_from_slice(&st.hess_cols);
        rows.extend(0..n);
        cols.extend(0..n);
        rows.extend(st.jac_rows.iter().map(|r| n + r));
        cols.extend_from_slice(&st.jac_cols);
        rows.extend(n..n + m);
        cols.extend(n..n + m);
        let pattern = SymmetricLower::new(n + m, &rows, &cols)?;
        match analyzed {
            Some(a) if a.dim == n + m && a.rows == rows && a.cols == cols => solver = a.solver,
            _ => solver.analyze(n + m, &rows, &cols)?,
        }
        // Static pivoting on the variables' rows (their pivots are positive in a
        // matrix of inertia (n, m, 0)), not on the constraint rows: a cancelled
        // constraint pivot means dependent rows, which δc regularizes by design.
        // Set again on a reused backend, whose split may differ.
        let signs: Vec<i8> = if settings.static_pivot_tolerance > 0.0 {
            (0..n + m).map(|i| if i < n { 1 } else { 0 }).collect()
        } else {
            Vec::new()
        };
        solver.set_static_pivoting(
            &signs,
            settings.static_pivot_tolerance,
            settings.static_pivot_perturbation,
        )?;
        Ok(Kkt {
            n,
            m,
            nnz_h,
            nnz_j,
            pattern,
            hess_mask: (0..nnz_h)
                .map(|k| {
                    if st.fixed[st.hess_rows[k]] || st.fixed[st.hess_cols[k]] {
                        0.0
                    } else {
                        1.0
                    }
                })
                .collect(),
            jac_mask: (0..nnz_j)
                .map(|k| {
                    if st.fixed[st.jac_cols[k]] || st.row_kind[st.jac_rows[k]] == RowKind::Free {
                        0.0
                    } else {
                        1.0
                    }
                })
                .collect(),
            values: vec![0.0; total],
            target_diagonal: vec![0.0; m],
            target_norm: None,
            norm_scratch: Vec::new(),
            solver,
            b: vec![0.0; n + m],
            sol: vec![0.0; n + m],
            scratch: RefineScratch::default(),
            refine_settings: RefineSettings {
                max_steps: settings.max_refinement_steps,
                min_steps: settings.min_refinement_steps,
                residual_ratio_max: settings.residual_ratio_max,
                ..RefineSettings::default()
            },
            sigma: vec![0.0; st.nw],
            delta_w: 0.0,
            delta_w_last: 0.0,
            perturbed_streak: 0,
            decrease_hold: 0,
            decrease_backoff: 0,
            last_trials: 0,
            probe_wait: 0,
            probe_gap: 0,
            delta_c: settings.jacobian_regularization_value,
            delta_c_raised: false,
            delta_c_raise_failed_mu: f64::NAN,
            delta_c_raise_failures: 0,
            delta_c_target: 0.0,
            time: Duration::ZERO,
            n_factorizations: 0,
            n_solves: 0,
            n_refinement_steps: 0,
            factored: false,
            residual_ratio: 0.0,
            curvature_accepted: false,
            n_curvature_accepts: 0,
            n_curvature_rejects: 0,
        })
    }

    /// Takes the analyzed backend out (for the next restoration phase); this
    /// system is left with `placeholder`, unanalyzed, and must not be factored again.
    pub(crate) fn take_backend(&mut self, placeholder: Box<dyn KktSolver>) -> AnalyzedBackend {
        self.factored = false;
        AnalyzedBackend {
            solver: std::mem::replace(&mut self.solver, placeholder),
            dim: self.pattern.dim(),
            rows: self.pattern.rows().to_vec(),
            cols: self.pattern.cols().to_vec(),
        }
    }

    /// Number of nonzeros of the KKT lower triangle (pattern entries).
    pub(crate) fn nnz(&self) -> usize {
        self.values.len()
    }

    /// Writes the matrix values for given δw, δc into `out`. With `hess = None` the
    /// Hessian block is zero (used for the least-squares multiplier estimate).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn fill_into(
        out: &mut [f64],
        st: &Structure,
        masks: (&[f64], &[f64]),
        sigma: &[f64],
        hess: Option<&[f64]>,
        jac: &[f64],
        dw: f64,
        dc: f64,
    ) {
        let (n, nnz_h, nnz_j) = (st.n, st.hess_rows.len(), st.jac_rows.len());
        let (hess_mask, jac_mask) = masks;
        match hess {
            Some(h) => {
                for ((o, v), k) in out[..nnz_h].iter_mut().zip(h).zip(hess_mask) {
                    *o = v * k;
                }
            }
            None => out[..nnz_h].iter_mut().for_each(|o| *o = 0.0),
        }
        for i in 0..n {
            out[nnz_h + i] = if st.fixed[i] { 1.0 } else { sigma[i] + dw };
        }
        let off = nnz_h + n;
        for ((o, v), k) in out[off..off + nnz_j].iter_mut().zip(jac).zip(jac_mask) {
            *o = v * k;
        }
        let off = off + nnz_j;
        for j in 0..st.m {
            out[off + j] = match st.row_kind[j] {
                RowKind::Eq => -dc,
                RowKind::Ineq(k) => -(dc + 1.0 / (sigma[n + k] + dw)),
                RowKind::Free => -1.0,
            };
        }
    }

    pub(super) fn factor_once(
        &mut self,
        st: &Structure,
        hess: Option<&[f64]>,
        jac: &[f64],
    ) -> Result<crate::linalg::Inertia, LinSolveError> {
        Self::fill_into(
            &mut self.values,
            st,
            (&self.hess_mask, &self.jac_mask),
            &self.sigma,
            hess,
            jac,
            self.delta_w,
            self.delta_c,
        );
        self.set_target(st);
        let t = Instant::now();
        let r = self.solver.factor(&self.values);
        self.time += t.elapsed();
        self.n_factorizations += 1;
        r
    }

    /// The refinement target from `values`: it differs only on the constraint
    /// diagonal (Ipopt's δc instead of the factorization's).
    fn set_target(&mut self, st: &Structure) {
        for j in 0..st.m {
            self.target_diagonal[j] = match st.row_kind[j] {
                RowKind::Eq => -self.delta_c_target,
                RowKind::Ineq(k) => {
                    -(self.delta_c_target + 1.0 / (self.sigma[st.n + k] + self.delta_w))
                }
                RowKind::Free => -1.0,
            };
        }
        self.target_norm = None;
    }

    /// Factors the matrix for the least-squares multiplier estimate
    /// `[[I, Jᵀ], [J, −δc]]` (Σ = 1 on the slacks, no inertia correction).
    pub(crate) fn factor_least_squares(
        &mut self,
        st: &Structure,
        jac: &[f64],
        settings: &Settings,
    ) -> Result<(), StepFailure> {
        for (i, s) in self.sigma.iter_mut().enumerate() {
            *s = if i < st.n && st.fixed[i] { 0.0 } else { 1.0 };
        }
        // the x block is I: sigma 1, no Hessian
        self.delta_w = 0.0;
        self.delta_c = settings.jacobian_regularization_value;
        self.delta_c_target = 0.0;
        let inertia = self
            .factor_once(st, None, jac)
            .map_err(StepFailure::Linear)?;
        self.factored = inertia.zero == 0;
        if !self.factored {
            return Err(StepFailure::Linear(LinSolveError::Backend(
                "singular least-squares system".into(),
            )));
        }
        Ok(())
    }

    /// Algorithm IC: factor with δw = 0 first, then increase δw until the inertia is
    /// `(n, m, 0)`. `self.sigma` must be set. After a streak of
    /// `settings.perturbed_iters_skip_unperturbed` iterations that all needed δw > 0,
    /// the δw = 0 trial is skipped on two of every three iterations of the streak: the
    /// loop starts at `κw⁻ · δw_last`, the value the unskipped loop would try next.
    ///
    /// With `curvature_test`, a factorization with the wrong inertia but no zero
    /// pivot is kept if the test accepts its direction (Chiang & Zavala's
    /// inertia-free test; [`Kkt::curvature_accepted`] then says the direction is
    /// already solved).
    pub(crate) fn factor_with_inertia_correction(
        &mut self,
        st: &Structure,
        hess: &[f64],
        jac: &[f64],
        mu: f64,
        settings: &Settings,
        mut curvature_test: Option<CurvatureTest<'_>>,
    ) -> Result<(), StepFailure> {
        self.factored = false;
        self.curvature_accepted = false;
        self.delta_w = 0.0;
        self.delta_c = factorization_delta_c(mu, settings, self.delta_c_raised);
        self.delta_c_target = 0.0;
        let mut singular_seen = false;
        let skip_after = settings.perturbed_iters_skip_unperturbed;
        let in_streak =
            skip_after > 0 && self.delta_w_last > 0.0 && self.perturbed_streak >= skip_after;
        if !in_streak {
            self.probe_wait = 0;
            self.probe_gap = 0;
        } else if self.probe_wait > 0 {
            // the value the loop would try after a failed δw = 0
            self.probe_wait -= 1;
            self.delta_w = self.first_perturbation(settings);
        }
        let probed = in_streak && self.delta_w == 0.0;
        let before = self.n_factorizations;
        let mut raise_trial = false;
        let r = (|| loop {
            let inertia = self
                .factor_once(st, Some(hess), jac)
                .map_err(StepFailure::Linear)?;
            if self.is_correct(&inertia) {
                self.accept_inertia(settings);
                return Ok(());
            }
            if inertia.zero == 0 {
                if let Some(test) = curvature_test.as_mut() {
                    self.factored = true;
                    if test(self) {
                        self.curvature_accepted = true;
                        self.n_curvature_accepts += 1;
                        self.accept_inertia(settings);
                        return Ok(());
                    }
                    self.factored = false;
                    self.n_curvature_rejects += 1;
                }
            }
            if raise_trial {
                // the raise did not fix it: the wrong inertia is the Hessian's
                raise_trial = false;
                self.delta_c_raised = false;
                self.delta_c_raise_failed_mu = mu;
                self.delta_c_raise_failures += 1;
                self.delta_c = factorization_delta_c(mu, settings, false);
            } else if self.delta_w == 0.0
                && inertia.zero == 0
                && self.try_raised_delta_c(mu, settings)
            {
                raise_trial = true;
                continue;
            }
            self.after_failed_trial(&inertia, &mut singular_seen, mu, settings)?;
        })();
        self.last_trials = self.n_factorizations - before;
        if probed && self.factored && self.delta_w > 0.0 {
            // the δw = 0 probe failed again: probe less often (2, 4, ... skipped
            // iterations up to `unperturbed_probe_gap_max`)
            self.probe_gap =
                (2 * self.probe_gap).clamp(2, settings.unperturbed_probe_gap_max.max(1));
            self.probe_wait = self.probe_gap;
        }
        r
    }

    /// Forgets what earlier inertia corrections learned (δw_last, the streaks and
    /// holds, the raised δc): the state of the first iteration of a solve.
    pub(crate) fn forget_corrections(&mut self) {
        self.delta_w_last = 0.0;
        self.perturbed_streak = 0;
        self.decrease_hold = 0;
        self.decrease_backoff = 0;
        self.probe_wait = 0;
        self.probe_gap = 0;
        self.delta_c_raised = false;
        self.delta_c_raise_failed_mu = f64::NAN;
        self.delta_c_raise_failures = 0;
    }

    /// Wrong inertia at δw = 0: with δc as small as `1e-8 √μ` the unpivoted LDLᵀ of
    /// a quasi-definite matrix can miscount pivot signs by round-off (seen near
    /// convergence on convex QPs: 9–15 of 5000 pivots at μ = 2.5e-9), and a δw > 0
    /// taken for that bends every later step. So the first such failure at each μ
    /// refactors with δc raised to Ipopt's `δ̄c μ^κc` (`true`: try again); if the
    /// inertia is right then, the raise stays for the rest of the solve; after
    /// [`MAX_DELTA_C_RAISE_FAILURES`] raises that did not help, none is tried again. The
    /// refinement target keeps its own δc, so the raise only changes how well the
    /// factorization preconditions the refined solve.
    fn try_raised_delta_c(&mut self, mu: f64, settings: &Settings) -> bool {
        if self.delta_c_raised {
            // a raise that stopped working: the wrong inertia is the Hessian's
            return false;
        }
        if self.delta_c_raise_failed_mu == mu
            || self.delta_c_raise_failures >= MAX_DELTA_C_RAISE_FAILURES
        {
            return false;
        }
        let raised = factorization_delta_c(mu, settings, true);
        if raised <= self.delta_c {
            return false;
        }
        self.delta_c = raised;
        self.delta_c_raised = true;
        true
    }

    /// The first nonzero δw of an iteration: `κw⁻ · δw_last` (Algorithm IC), or
    /// `δw_last` itself while a hold after a failed decrease lasts (then the
    /// decrease is known to fail more often than not, and trying it costs one
    /// factorization).
    fn first_perturbation(&mut self, settings: &Settings) -> f64 {
        if self.delta_w_last > 0.0 && self.decrease_hold > 0 {
            self.decrease_hold -= 1;
            self.delta_w_last
        } else {
            next_delta_w(0.0, self.delta_w_last, settings)
        }
    }

    /// Treats the factored matrix as singular although its inertia was right (the
    /// refined solve missed `residual_ratio_singular`): raises δc at the first such
    /// call, moves δw to the next value of Algorithm IC's sequence and factors again
    /// until the inertia is `(n, m, 0)`. An error past `max_hessian_perturbation`.
    pub(crate) fn refactor_as_singular(
        &mut self,
        st: &Structure,
        hess: &[f64],
        jac: &[f64],
        mu: f64,
        settings: &Settings,
    ) -> Result<(), StepFailure> {
        self.factored = false;
        let mut singular_seen = self.delta_c_target > 0.0;
        let singular = crate::linalg::Inertia {
            positive: 0,
            negative: 0,
            zero: 1,
        };
        self.after_failed_trial(&singular, &mut singular_seen, mu, settings)?;
        loop {
            let inertia = self
                .factor_once(st, Some(hess), jac)
                .map_err(StepFailure::Linear)?;
            if self.is_correct(&inertia) {
                self.accept_inertia(settings);
                return Ok(());
            }
            self.after_failed_trial(&inertia, &mut singular_seen, mu, settings)?;
        }
    }

    /// After a trial with the wrong inertia: δc is raised at the first singular
    /// matrix, and δw moves to the next value of the sequence (an error past
    /// `max_hessian_perturbation`).
    fn after_failed_trial(
        &mut self,
        inertia: &crate::linalg::Inertia,
        singular_seen: &mut bool,
        mu: f64,
        settings: &Settings,
    ) -> Result<(), StepFailure> {
        if inertia.zero > 0 && !*singular_seen {
            self.on_singular(mu, settings);
            *singular_seen = true;
        }
        let hold = settings.perturbation_hold_max > 0;
        self.delta_w = if self.delta_w == 0.0 {
            self.first_perturbation(settings)
        } else if hold && self.delta_w < self.delta_w_last {
            // a decrease below the last working δw failed: the next trial is that
            // value (Ipopt's κw⁺ step would overshoot it by 8/3), and the next
            // iterations start there (the hold, doubled each time in a row)
            self.decrease_backoff =
                (2 * self.decrease_backoff).clamp(1, settings.perturbation_hold_max);
            self.decrease_hold = self.decrease_backoff;
            self.delta_w_last
        } else {
            next_delta_w(self.delta_w, self.delta_w_last, settings)
        };
        if self.delta_w > settings.max_hessian_perturbation {
            self.delta_w = 0.0;
            return Err(StepFailure::PerturbationTooLarge);
        }
        Ok(())
    }

    /// The curvature of the last solved direction `dw = (dx, ds)` (length n + ns):
    /// `(dᵀ(W + Σ + δw I)d, dᵀd)`, with `δw` left out unless `with_delta_w`; fixed
    /// variables do not count. `hess` is the lower triangle in the structure's pattern.
    pub(crate) fn curvature(
        &self,
        st: &Structure,
        hess: &[f64],
        dw: &[f64],
        with_delta_w: bool,
    ) -> (f64, f64) {
        let mut quad = 0.0;
        for (k, (&h, &mask)) in hess.iter().zip(&self.hess_mask).enumerate() {
            let (r, c) = (st.hess_rows[k], st.hess_cols[k]);
            let v = h * mask * dw[r] * dw[c];
            quad += if r == c { v } else { 2.0 * v };
        }
        let dw_term = if with_delta_w { self.delta_w } else { 0.0 };
        let mut norm2 = 0.0;
        for (i, &d) in dw.iter().enumerate() {
            if i < st.n && st.fixed[i] {
                continue;
            }
            quad += (self.sigma[i] + dw_term) * d * d;
            norm2 += d * d;
        }
        (quad, norm2)
    }

    /// Whether the inertia is `(n, m, 0)`.
    fn is_correct(&self, inertia: &crate::linalg::Inertia) -> bool {
        inertia.zero == 0 && inertia.positive == self.n && inertia.negative == self.m
    }

    /// Book-keeping of a factorization with the right inertia.
    fn accept_inertia(&mut self, settings: &Settings) {
        if self.delta_w > 0.0 && self.delta_w < self.delta_w_last && self.decrease_hold == 0 {
            // a decrease worked: the needed δw is shrinking, decrease freely again
            self.decrease_backoff = 0;
        }
        if settings.perturbation_hold_max == 0 {
            self.decrease_hold = 0;
        }
        if self.delta_w > 0.0 {
            self.delta_w_last = self.delta_w;
            self.perturbed_streak += 1;
        } else {
            self.perturbed_streak = 0;
        }
        self.factored = true;
    }

    /// A singular matrix: Ipopt perturbs the constraint block; ours is already
    /// regularized for the factorization, so make the target match Ipopt's δc.
    fn on_singular(&mut self, mu: f64, settings: &Settings) {
        self.delta_c_target = settings.jacobian_regularization_value
            * mu.powf(settings.jacobian_regularization_exponent);
        self.delta_c = self.delta_c.max(self.delta_c_target);
    }

    /// Solves the Newton system for right-hand sides `r_w` (length n + ns) and `r_y`
    /// (length m), writing `dw` and `dy`. Uses the last factorization.
    pub(crate) fn solve(
        &mut self,
        st: &Structure,
        r_w: &[f64],
        r_y: &[f64],
        dw: &mut [f64],
        dy: &mut [f64],
    ) -> Result<(), LinSolveError> {
        self.solve_with(st, r_w, r_y, dw, dy, true)
    }

    /// As [`Kkt::solve`] with one back-substitution and no refinement (for steps
    /// that need not be exact: the centrality correctors); `residual_ratio` is left
    /// as the last refined solve set it.
    pub(crate) fn solve_unrefined(
        &mut self,
        st: &Structure,
        r_w: &[f64],
        r_y: &[f64],
        dw: &mut [f64],
        dy: &mut [f64],
    ) -> Result<(), LinSolveError> {
        self.solve_with(st, r_w, r_y, dw, dy, false)
    }

    fn solve_with(
        &mut self,
        st: &Structure,
        r_w: &[f64],
        r_y: &[f64],
        dw: &mut [f64],
        dy: &mut [f64],
        refine: bool,
    ) -> Result<(), LinSolveError> {
        let n = st.n;
        for i in 0..n {
            self.b[i] = if st.fixed[i] { 0.0 } else { r_w[i] };
        }
        for j in 0..st.m {
            self.b[n + j] = match st.row_kind[j] {
                RowKind::Eq => r_y[j],
                RowKind::Ineq(k) => r_y[j] + r_w[n + k] / (self.sigma[n + k] + self.delta_w),
                RowKind::Free => 0.0,
            };
        }
        if self.b.iter().any(|v| !v.is_finite()) {
            return Err(LinSolveError::NonFinite);
        }
        let t = Instant::now();
        self.sol.copy_from_slice(&self.b);
        let r = (|| {
            if !refine {
                self.solver.solve_in_place(&mut self.sol)?;
                self.n_solves += 1;
                return Ok(self.residual_ratio);
            }
            let off = self.values.len() - self.m;
            let (n, values, target_diagonal) = (self.n, &self.values, &self.target_diagonal);
            let k_norm = match self.target_norm {
                Some(v) => v,
                None => {
                    // the one-pass bound: the ratio only decides when to stop refining
                    let sums = &mut self.norm_scratch;
                    self.pattern.abs_row_sums_bound(values, sums)?;
                    for (j, &t) in target_diagonal.iter().enumerate() {
                        sums[n + j] += t.abs() - values[off + j].abs();
                    }
                    let v = sums.iter().fold(0.0f64, |m, v| m.max(*v));
                    self.target_norm = Some(v);
                    v
                }
            };
            self.solver.solve_in_place(&mut self.sol)?;
            let (pattern, b) = (&self.pattern, &self.b);
            // r = b − K_target x = (b − K x) − (K_target − K) x, the difference diagonal
            let residual = |x: &[f64], r: &mut [f64]| {
                pattern.residual(values, x, b, r)?;
                for (j, &t) in target_diagonal.iter().enumerate() {
                    r[n + j] -= (t - values[off + j]) * x[n + j];
                }
                Ok(())
            };
            // A factorization with statically replaced pivots is that of a nearby
            // matrix: at least one correction, and the refined residual must be
            // small against b itself (`residual_ratio_max · ‖b‖∞`; the normwise
            // ratio alone is no test here, its ‖K‖∞‖x‖∞ is huge exactly when the
            // replaced pivot hides a near-singularity). Otherwise the residual ratio
            // is reported as infinite, and the caller refactors the matrix as
            // singular (δc, then δw), as without static pivoting.
            let perturbed = self.solver.perturbed_pivots() > 0;
            let mut refine_settings = self.refine_settings;
            if perturbed {
                refine_settings.min_steps = refine_settings.min_steps.max(1);
            }
            let outcome = refine_operator(
                &mut *self.solver,
                residual,
                k_norm,
                b,
                &mut self.sol,
                &refine_settings,
                &mut self.scratch,
            )?;
            self.n_solves += 1;
            self.n_refinement_steps += outcome.steps;
            if perturbed {
                let b_inf = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let small = outcome.residual_inf <= self.refine_settings.residual_ratio_max * b_inf;
                if !(outcome.converged && small) {
                    return Ok(f64::INFINITY);
                }
            }
            Ok(outcome.residual_ratio)
        })();
        self.time += t.elapsed();
        self.residual_ratio = r?;
        dw[..n].copy_from_slice(&self.sol[..n]);
        for j in 0..st.m {
            dy[j] = self.sol[n + j];
            if let RowKind::Ineq(k) = st.row_kind[j] {
                dw[n + k] = (r_w[n + k] + dy[j]) / (self.sigma[n + k] + self.delta_w);
            }
        }
        if dw.iter().chain(dy.iter()).any(|v| !v.is_finite()) {
            return Err(LinSolveError::NonFinite);
        }
        Ok(())
    }

    /// Dimensions (for the header).
    pub(crate) fn dims(&self) -> (usize, usize, usize, usize) {
        (self.n, self.m, self.nnz_h, self.nnz_j)
    }
}

/// Raises of the factorization's δc that may fail in one solve before no more are
/// tried (see [`Kkt::delta_c_raise_failures`]): on the planner NLP every raise fails
/// (its wrong inertia is negative curvature), and each costs a factorization.
const MAX_DELTA_C_RAISE_FAILURES: usize = 2;

/// The next δw of Algorithm IC after a trial with `dw` failed: the first
/// perturbation (or `κw⁻ · δw_last`) after `δw = 0`, then growth by `κw⁺` (`κ̄w⁺`
/// while no earlier perturbation is known or the trial is far above it).
fn next_delta_w(dw: f64, dw_last: f64, settings: &Settings) -> f64 {
    if dw == 0.0 {
        if dw_last == 0.0 {
            settings.first_hessian_perturbation
        } else {
            (settings.perturb_dec_fact * dw_last).max(settings.min_hessian_perturbation)
        }
    } else if dw_last == 0.0 || 1e5 * dw_last < dw {
        dw * settings.perturb_inc_fact_first
    } else {
        dw * settings.perturb_inc_fact
    }
}

/// δc kept in every factorization. Its bias on the step is δc·dy, so it shrinks with
/// μ (a fixed 1e-8 leaves a constraint-violation floor near `tol` on problems with
/// redundant equality rows), but stays large enough for faer's unpivoted LDLᵀ.
///
/// `raised`: at least Ipopt's δc for a singular matrix, `δ̄c μ^κc` (see
/// [`Kkt::delta_c_raised`]).
fn factorization_delta_c(mu: f64, settings: &Settings, raised: bool) -> f64 {
    let base = (settings.jacobian_regularization_value * mu.min(1.0).sqrt()).max(1e-16);
    if raised {
        base.max(
            settings.jacobian_regularization_value
                * mu.powf(settings.jacobian_regularization_exponent),
        )
    } else {
        base
    }
}

//! Solver settings, with Ipopt's option names wherever the meaning is the same.
//!
//! Build from [`Settings::default`] (Ipopt's defaults) and mutate fields, or set
//! options by name with [`Settings::set_option`] (what the AMPL driver does). The
//! values are checked by [`Settings::validate`], which [`crate::Solver::new`] calls.

use thiserror::Error;

/// How the barrier parameter μ is updated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MuStrategy {
    /// Fiacco–McCormick: μ is decreased once the barrier subproblem is solved to
    /// `barrier_tol_factor · μ` (Ipopt's default, the more robust one).
    Monotone,
    /// μ is chosen every iteration by an oracle (`mu_oracle`), globalized by
    /// `adaptive_mu_globalization` with a fallback to monotone mode.
    Adaptive,
}

/// The oracle of the adaptive μ strategy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MuOracle {
    /// Mehrotra's probing heuristic: σ = (μ_aff / μ_avg)³ from an affine-scaling step.
    Probing,
    /// LOQO's rule σ = 0.1 · min(0.05 (1 − ξ)/ξ, 2)³ with ξ = min(x_i z_i)/avg.
    Loqo,
}

/// Globalization of the adaptive μ strategy (when to fall back to monotone mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AdaptiveMuGlobalization {
    /// A filter of (objective, constraint violation) pairs must accept each new point.
    ObjConstrFilter,
    /// The KKT error must decrease by `adaptive_mu_kkterror_red_fact` within
    /// `adaptive_mu_kkterror_red_iters` iterations.
    KktError,
    /// Never switch to monotone mode.
    NeverMonotoneMode,
}

/// Scaling of the objective and the constraint rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NlpScalingMethod {
    /// Scale f and each row g_j so that the largest gradient entry at the start point
    /// is at most `nlp_scaling_max_gradient`.
    GradientBased,
    /// No scaling (only `obj_scaling_factor`).
    None,
}

/// An invalid option name or value.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum SettingsError {
    /// `set_option` was given a name that is not an option.
    #[error("unknown option `{0}`")]
    UnknownOption(String),
    /// The text could not be parsed as a value of the option's type.
    #[error("option `{name}`: cannot parse `{value}` ({expected})")]
    BadValue {
        /// Option name.
        name: String,
        /// The text given.
        value: String,
        /// What was expected.
        expected: String,
    },
    /// The value is outside the option's valid range.
    #[error("option `{name}` = {value}: {reason}")]
    OutOfRange {
        /// Option name.
        name: String,
        /// The value, formatted.
        value: String,
        /// What is required.
        reason: String,
    },
}

/// All solver options. `Default` gives Ipopt's defaults (Ipopt 3.14).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Settings {
    // ---- termination ----
    /// Desired (scaled) overall optimality error E₀ (`tol`).
    pub tol: f64,
    /// Maximal number of iterations, restoration iterations included (`max_iter`).
    pub max_iter: usize,
    /// Wall-clock limit in seconds (`max_wall_time`).
    pub max_wall_time: f64,
    /// Absolute tolerance on the unscaled dual infeasibility (`dual_inf_tol`).
    pub dual_inf_tol: f64,
    /// Absolute tolerance on the unscaled constraint violation (`constr_viol_tol`).
    pub constr_viol_tol: f64,
    /// Absolute tolerance on the unscaled complementarity (`compl_inf_tol`).
    pub compl_inf_tol: f64,
    /// "Acceptable" optimality error (`acceptable_tol`).
    pub acceptable_tol: f64,
    /// Consecutive acceptable iterations that end the solve (`acceptable_iter`; 0 disables).
    pub acceptable_iter: usize,
    /// Acceptable unscaled dual infeasibility (`acceptable_dual_inf_tol`).
    pub acceptable_dual_inf_tol: f64,
    /// Acceptable unscaled constraint violation (`acceptable_constr_viol_tol`).
    pub acceptable_constr_viol_tol: f64,
    /// Acceptable unscaled complementarity (`acceptable_compl_inf_tol`).
    pub acceptable_compl_inf_tol: f64,
    /// Acceptable relative objective change between iterations (`acceptable_obj_change_tol`).
    pub acceptable_obj_change_tol: f64,
    /// ‖x‖∞ above which the iterates are declared diverging (`diverging_iterates_tol`).
    pub diverging_iterates_tol: f64,
    /// Scaling threshold of the optimality error (`s_max`).
    pub s_max: f64,

    // ---- barrier parameter ----
    /// Initial barrier parameter (`mu_init`).
    pub mu_init: f64,
    /// Barrier update strategy (`mu_strategy`).
    pub mu_strategy: MuStrategy,
    /// Oracle of the adaptive strategy (`mu_oracle`).
    pub mu_oracle: MuOracle,
    /// Globalization of the adaptive strategy (`adaptive_mu_globalization`).
    pub adaptive_mu_globalization: AdaptiveMuGlobalization,
    /// Iterations within which the KKT error must decrease (`adaptive_mu_kkterror_red_iters`).
    pub adaptive_mu_kkterror_red_iters: usize,
    /// Required KKT-error reduction factor (`adaptive_mu_kkterror_red_fact`).
    pub adaptive_mu_kkterror_red_fact: f64,
    /// μ of the monotone fallback = this × average complementarity (`adaptive_mu_monotone_init_factor`).
    pub adaptive_mu_monotone_init_factor: f64,
    /// Margin factor of the obj-constr filter (`filter_margin_fact`).
    pub filter_margin_fact: f64,
    /// Maximal margin of the obj-constr filter (`filter_max_margin`).
    pub filter_max_margin: f64,
    /// Largest σ of the oracles (`sigma_max`).
    pub sigma_max: f64,
    /// Smallest σ of the oracles (`sigma_min`).
    pub sigma_min: f64,
    /// Upper bound of μ = this × initial average complementarity (`mu_max_fact`).
    pub mu_max_fact: f64,
    /// Absolute upper bound of μ (`mu_max`).
    pub mu_max: f64,
    /// Lower bound of μ (`mu_min`).
    pub mu_min: f64,
    /// Barrier subproblem tolerance factor κ_ε (`barrier_tol_factor`).
    pub barrier_tol_factor: f64,
    /// κ_μ (`mu_linear_decrease_factor`).
    pub mu_linear_decrease_factor: f64,
    /// θ_μ (`mu_superlinear_decrease_power`).
    pub mu_superlinear_decrease_power: f64,
    /// Allow several μ decreases in one iteration (`mu_allow_fast_monotone_decrease`).
    pub mu_allow_fast_monotone_decrease: bool,
    /// Lower bound of the fraction-to-the-boundary parameter τ (`tau_min`).
    pub tau_min: f64,
    /// Bound-multiplier safeguard κ_Σ (`kappa_sigma`).
    pub kappa_sigma: f64,
    /// Damping of one-sided bounds κ_d (`kappa_d`).
    pub kappa_d: f64,

    // ---- initialization ----
    /// Relative relaxation of every bound (`bound_relax_factor`).
    pub bound_relax_factor: f64,
    /// κ₁: absolute push of x₀ into the bounds (`bound_push`).
    pub bound_push: f64,
    /// κ₂: relative push of x₀ into the bounds (`bound_frac`).
    pub bound_frac: f64,
    /// κ₁ for the slacks (`slack_bound_push`).
    pub slack_bound_push: f64,
    /// κ₂ for the slacks (`slack_bound_frac`).
    pub slack_bound_frac: f64,
    /// Initial bound multipliers (`bound_mult_init_val`).
    pub bound_mult_init_val: f64,
    /// Least-squares λ₀ discarded if larger than this in ∞-norm (`constr_mult_init_max`).
    pub constr_mult_init_max: f64,
    /// Use the problem's initial multipliers (`warm_start_init_point`).
    pub warm_start_init_point: bool,
    /// `bound_push` for a warm start (`warm_start_bound_push`).
    pub warm_start_bound_push: f64,
    /// `bound_frac` for a warm start (`warm_start_bound_frac`).
    pub warm_start_bound_frac: f64,
    /// `slack_bound_push` for a warm start (`warm_start_slack_bound_push`).
    pub warm_start_slack_bound_push: f64,
    /// `slack_bound_frac` for a warm start (`warm_start_slack_bound_frac`).
    pub warm_start_slack_bound_frac: f64,
    /// Smallest initial bound multiplier for a warm start (`warm_start_mult_bound_push`).
    pub warm_start_mult_bound_push: f64,
    /// Largest initial multiplier for a warm start (`warm_start_mult_init_max`).
    pub warm_start_mult_init_max: f64,

    // ---- line search ----
    /// θ_max = this × max(1, θ₀) (`theta_max_fact`).
    pub theta_max_fact: f64,
    /// θ_min = this × max(1, θ₀) (`theta_min_fact`).
    pub theta_min_fact: f64,
    /// Armijo factor η_φ (`eta_phi`).
    pub eta_phi: f64,
    /// Switching-condition factor δ (`delta`).
    pub delta: f64,
    /// Switching-condition exponent s_φ (`s_phi`).
    pub s_phi: f64,
    /// Switching-condition exponent s_θ (`s_theta`).
    pub s_theta: f64,
    /// Filter margin γ_φ (`gamma_phi`).
    pub gamma_phi: f64,
    /// Filter margin γ_θ (`gamma_theta`).
    pub gamma_theta: f64,
    /// Safety factor γ_α of the minimal step (`alpha_min_frac`).
    pub alpha_min_frac: f64,
    /// Backtracking factor (`alpha_red_factor`).
    pub alpha_red_factor: f64,
    /// Maximal number of second-order corrections (`max_soc`).
    pub max_soc: usize,
    /// Required θ reduction of each SOC (`kappa_soc`).
    pub kappa_soc: f64,
    /// Reject trials whose barrier objective grows by more than this many orders (`obj_max_inc`).
    pub obj_max_inc: f64,
    /// Relative step size below which a step is "tiny" (`tiny_step_tol`).
    pub tiny_step_tol: f64,
    /// Largest multiplier step for a tiny step (`tiny_step_y_tol`).
    pub tiny_step_y_tol: f64,
    /// Accept every trial step (no line search) (`accept_every_trial_step`).
    pub accept_every_trial_step: bool,
    /// Filter resets allowed (`max_filter_resets`). Accepted for Ipopt compatibility;
    /// the filter-reset heuristic is not implemented yet, so it has no effect.
    pub max_filter_resets: usize,
    /// Successive filter rejections that trigger a reset (`filter_reset_trigger`). No
    /// effect yet (see `max_filter_resets`).
    pub filter_reset_trigger: usize,
    /// Consecutive accepted steps shorter than the fraction-to-the-boundary step after
    /// which the watchdog starts (`watchdog_shortened_iter_trigger`; 0 disables): full steps
    /// are then taken without the filter, and if none of the next
    /// `watchdog_trial_iter_max` is acceptable to the point where it started, the solver
    /// returns there and backtracks (not in the restoration phase).
    pub watchdog_shortened_iter_trigger: usize,
    /// Provisional full steps of the watchdog before it returns (`watchdog_trial_iter_max`).
    pub watchdog_trial_iter_max: usize,

    // ---- inertia correction ----
    /// δw⁰ (`first_hessian_perturbation`).
    pub first_hessian_perturbation: f64,
    /// δw_min (`min_hessian_perturbation`).
    pub min_hessian_perturbation: f64,
    /// δw_max (`max_hessian_perturbation`).
    pub max_hessian_perturbation: f64,
    /// κ̄w⁺ (`perturb_inc_fact_first`).
    pub perturb_inc_fact_first: f64,
    /// κw⁺ (`perturb_inc_fact`).
    pub perturb_inc_fact: f64,
    /// κw⁻ (`perturb_dec_fact`).
    pub perturb_dec_fact: f64,
    /// After this many consecutive iterations whose inertia correction ended with
    /// δw > 0, the correction starts at `κw⁻ · δw_last` instead of first factoring
    /// with δw = 0, on two of every three further iterations of the streak (the third
    /// still tries δw = 0 so a Hessian that became positive definite on the null space
    /// is noticed). Saves up to one factorization per iteration when the Hessian stays
    /// indefinite; in the spirit of Ipopt's `degen_iters_max` = 3. 0 disables.
    pub perturbed_iters_skip_unperturbed: usize,
    /// δ̄c (`jacobian_regularization_value`). The factorization always keeps at
    /// least this on the constraint diagonal (faer does not pivot across the tree).
    pub jacobian_regularization_value: f64,
    /// κc (`jacobian_regularization_exponent`).
    pub jacobian_regularization_exponent: f64,
    /// Iterative refinement: minimal steps (`min_refinement_steps`).
    pub min_refinement_steps: usize,
    /// Iterative refinement: maximal steps (`max_refinement_steps`).
    pub max_refinement_steps: usize,
    /// Iterative refinement: target residual ratio (`residual_ratio_max`).
    pub residual_ratio_max: f64,
    /// Residual ratio above which the system is treated as singular (`residual_ratio_singular`).
    pub residual_ratio_singular: f64,

    // ---- restoration ----
    /// ρ (`resto_penalty_parameter`).
    pub resto_penalty_parameter: f64,
    /// ζ = this × √μ (`resto_proximity_weight`).
    pub resto_proximity_weight: f64,
    /// Restoration ends once θ ≤ this × θ at its start (`required_infeasibility_reduction`).
    pub required_infeasibility_reduction: f64,
    /// Bound multipliers larger than this are reset to 1 after restoration (`bound_mult_reset_threshold`).
    pub bound_mult_reset_threshold: f64,
    /// Ipopt's `constr_mult_reset_threshold`. Not read yet: after restoration λ is always
    /// recomputed by least squares and discarded above `constr_mult_init_max`.
    pub constr_mult_reset_threshold: f64,
    /// Iterations allowed in one restoration phase (`max_resto_iter`).
    pub max_resto_iter: usize,
    /// Start in the restoration phase (`start_with_resto`).
    pub start_with_resto: bool,

    // ---- scaling ----
    /// Scaling method (`nlp_scaling_method`).
    pub nlp_scaling_method: NlpScalingMethod,
    /// Target largest gradient entry (`nlp_scaling_max_gradient`).
    pub nlp_scaling_max_gradient: f64,
    /// Smallest scaling factor (`nlp_scaling_min_value`).
    pub nlp_scaling_min_value: f64,
    /// User factor on the objective (`obj_scaling_factor`; negative maximizes).
    pub obj_scaling_factor: f64,

    // ---- presolve (not in Ipopt) ----
    /// Turn rows that are linear in a single variable (`a·x_i ∈ [l, u]`) into bounds of
    /// `x_i`, mapping their multipliers back at the end (`presolve_single_variable_rows`).
    pub presolve_single_variable_rows: bool,

    // ---- output ----
    /// Verbosity as Ipopt's `print_level`: 0 silent, 1–2 errors, 3 footer, 4 header and
    /// footer, ≥ 5 the iteration table too.
    pub print_level: u8,
    /// Keep every [`crate::IterationRecord`] in the result (`keep_history`, not in Ipopt).
    pub keep_history: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            tol: 1e-8,
            max_iter: 3000,
            max_wall_time: 1e20,
            dual_inf_tol: 1.0,
            constr_viol_tol: 1e-4,
            compl_inf_tol: 1e-4,
            acceptable_tol: 1e-6,
            acceptable_iter: 15,
            acceptable_dual_inf_tol: 1e10,
            acceptable_constr_viol_tol: 1e-2,
            acceptable_compl_inf_tol: 1e-2,
            acceptable_obj_change_tol: 1e20,
            diverging_iterates_tol: 1e20,
            s_max: 100.0,
            mu_init: 0.1,
            mu_strategy: MuStrategy::Monotone,
            mu_oracle: MuOracle::Probing,
            adaptive_mu_globalization: AdaptiveMuGlobalization::ObjConstrFilter,
            adaptive_mu_kkterror_red_iters: 4,
            adaptive_mu_kkterror_red_fact: 0.9999,
            adaptive_mu_monotone_init_factor: 0.8,
            filter_margin_fact: 1e-5,
            filter_max_margin: 1.0,
            sigma_max: 100.0,
            sigma_min: 1e-6,
            mu_max_fact: 1e3,
            mu_max: 1e5,
            mu_min: 1e-11,
            barrier_tol_factor: 10.0,
            mu_linear_decrease_factor: 0.2,
            mu_superlinear_decrease_power: 1.5,
            mu_allow_fast_monotone_decrease: true,
            tau_min: 0.99,
            kappa_sigma: 1e10,
            kappa_d: 1e-5,
            bound_relax_factor: 1e-8,
            bound_push: 1e-2,
            bound_frac: 1e-2,
            slack_bound_push: 1e-2,
            slack_bound_frac: 1e-2,
            bound_mult_init_val: 1.0,
            constr_mult_init_max: 1e3,
            warm_start_init_point: false,
            warm_start_bound_push: 1e-3,
            warm_start_bound_frac: 1e-3,
            warm_start_slack_bound_push: 1e-3,
            warm_start_slack_bound_frac: 1e-3,
            warm_start_mult_bound_push: 1e-3,
            warm_start_mult_init_max: 1e6,
            theta_max_fact: 1e4,
            theta_min_fact: 1e-4,
            eta_phi: 1e-8,
            delta: 1.0,
            s_phi: 2.3,
            s_theta: 1.1,
            gamma_phi: 1e-8,
            gamma_theta: 1e-5,
            alpha_min_frac: 0.05,
            alpha_red_factor: 0.5,
            max_soc: 4,
            kappa_soc: 0.99,
            obj_max_inc: 5.0,
            tiny_step_tol: 10.0 * f64::EPSILON,
            tiny_step_y_tol: 1e-2,
            accept_every_trial_step: false,
            max_filter_resets: 5,
            filter_reset_trigger: 5,
            watchdog_shortened_iter_trigger: 10,
            watchdog_trial_iter_max: 3,
            first_hessian_perturbation: 1e-4,
            min_hessian_perturbation: 1e-20,
            max_hessian_perturbation: 1e20,
            perturb_inc_fact_first: 100.0,
            perturb_inc_fact: 8.0,
            perturb_dec_fact: 1.0 / 3.0,
            perturbed_iters_skip_unperturbed: 3,
            jacobian_regularization_value: 1e-8,
            jacobian_regularization_exponent: 0.25,
            min_refinement_steps: 1,
            max_refinement_steps: 10,
            residual_ratio_max: 1e-10,
            residual_ratio_singular: 1e-5,
            resto_penalty_parameter: 1000.0,
            resto_proximity_weight: 1.0,
            required_infeasibility_reduction: 0.9,
            bound_mult_reset_threshold: 1e3,
            constr_mult_reset_threshold: 0.0,
            max_resto_iter: 3_000_000,
            start_with_resto: false,
            nlp_scaling_method: NlpScalingMethod::GradientBased,
            nlp_scaling_max_gradient: 100.0,
            nlp_scaling_min_value: 1e-8,
            obj_scaling_factor: 1.0,
            presolve_single_variable_rows: false,
            print_level: 5,
            keep_history: false,
        }
    }
}

fn parse_f64(name: &str, v: &str) -> Result<f64, SettingsError> {
    v.trim()
        .parse::<f64>()
        .ok()
        .filter(|x| !x.is_nan())
        .ok_or_else(|| SettingsError::BadValue {
            name: name.into(),
            value: v.into(),
            expected: "a real number".into(),
        })
}

fn parse_usize(name: &str, v: &str) -> Result<usize, SettingsError> {
    let t = v.trim();
    if let Ok(i) = t.parse::<usize>() {
        return Ok(i);
    }
    // AMPL drivers sometimes pass integers as reals ("3000.0" or "1e3").
    match t.parse::<f64>() {
        Ok(x) if x >= 0.0 && x.fract() == 0.0 && x <= usize::MAX as f64 => Ok(x as usize),
        _ => Err(SettingsError::BadValue {
            name: name.into(),
            value: v.into(),
            expected: "a non-negative integer".into(),
        }),
    }
}

fn parse_bool(name: &str, v: &str) -> Result<bool, SettingsError> {
    match v.trim().to_ascii_lowercase().as_str() {
        "yes" | "true" | "1" | "on" => Ok(true),
        "no" | "false" | "0" | "off" => Ok(false),
        _ => Err(SettingsError::BadValue {
            name: name.into(),
            value: v.into(),
            expected: "yes or no".into(),
        }),
    }
}

fn bad_enum(name: &str, v: &str, expected: &str) -> SettingsError {
    SettingsError::BadValue {
        name: name.into(),
        value: v.into(),
        expected: expected.into(),
    }
}

impl Settings {
    /// Sets an option by its Ipopt name from text, as an options file or the AMPL
    /// driver gives it (`"tol"`, `"1e-7"`; `"mu_strategy"`, `"adaptive"`).
    ///
    /// Errors name the option: an unknown name, or a value that does not parse. The
    /// range is checked later by [`Settings::validate`].
    pub fn set_option(&mut self, name: &str, value: &str) -> Result<(), SettingsError> {
        macro_rules! reals {
            ($($f:ident),*) => {
                match name { $(stringify!($f) => { self.$f = parse_f64(name, value)?; return Ok(()); })* _ => {} }
            };
        }
        macro_rules! ints {
            ($($f:ident),*) => {
                match name { $(stringify!($f) => { self.$f = parse_usize(name, value)?; return Ok(()); })* _ => {} }
            };
        }
        macro_rules! bools {
            ($($f:ident),*) => {
                match name { $(stringify!($f) => { self.$f = parse_bool(name, value)?; return Ok(()); })* _ => {} }
            };
        }
        reals!(
            tol,
            max_wall_time,
            dual_inf_tol,
            constr_viol_tol,
            compl_inf_tol,
            acceptable_tol,
            acceptable_dual_inf_tol,
            acceptable_constr_viol_tol,
            acceptable_compl_inf_tol,
            acceptable_obj_change_tol,
            diverging_iterates_tol,
            s_max,
            mu_init,
            adaptive_mu_kkterror_red_fact,
            adaptive_mu_monotone_init_factor,
            filter_margin_fact,
            filter_max_margin,
            sigma_max,
            sigma_min,
            mu_max_fact,
            mu_max,
            mu_min,
            barrier_tol_factor,
            mu_linear_decrease_factor,
            mu_superlinear_decrease_power,
            tau_min,
            kappa_sigma,
            kappa_d,
            bound_relax_factor,
            bound_push,
            bound_frac,
            slack_bound_push,
            slack_bound_frac,
            bound_mult_init_val,
            constr_mult_init_max,
            warm_start_bound_push,
            warm_start_bound_frac,
            warm_start_slack_bound_push,
            warm_start_slack_bound_frac,
            warm_start_mult_bound_push,
            warm_start_mult_init_max,
            theta_max_fact,
            theta_min_fact,
            eta_phi,
            delta,
            s_phi,
            s_theta,
            gamma_phi,
            gamma_theta,
            alpha_min_frac,
            alpha_red_factor,
            kappa_soc,
            obj_max_inc,
            tiny_step_tol,
            tiny_step_y_tol,
            first_hessian_perturbation,
            min_hessian_perturbation,
            max_hessian_perturbation,
            perturb_inc_fact_first,
            perturb_inc_fact,
            perturb_dec_fact,
            jacobian_regularization_value,
            jacobian_regularization_exponent,
            residual_ratio_max,
            residual_ratio_singular,
            resto_penalty_parameter,
            resto_proximity_weight,
            required_infeasibility_reduction,
            bound_mult_reset_threshold,
            constr_mult_reset_threshold,
            nlp_scaling_max_gradient,
            nlp_scaling_min_value,
            obj_scaling_factor
        );
        ints!(
            max_iter,
            acceptable_iter,
            adaptive_mu_kkterror_red_iters,
            max_soc,
            max_filter_resets,
            filter_reset_trigger,
            watchdog_shortened_iter_trigger,
            watchdog_trial_iter_max,
            perturbed_iters_skip_unperturbed,
            min_refinement_steps,
            max_refinement_steps,
            max_resto_iter
        );
        bools!(
            mu_allow_fast_monotone_decrease,
            warm_start_init_point,
            accept_every_trial_step,
            start_with_resto,
            presolve_single_variable_rows,
            keep_history
        );
        let v = value.trim().to_ascii_lowercase();
        match name {
            "mu_strategy" => {
                self.mu_strategy = match v.as_str() {
                    "monotone" => MuStrategy::Monotone,
                    "adaptive" => MuStrategy::Adaptive,
                    _ => return Err(bad_enum(name, value, "monotone or adaptive")),
                }
            }
            "mu_oracle" => {
                self.mu_oracle = match v.as_str() {
                    "probing" => MuOracle::Probing,
                    "loqo" => MuOracle::Loqo,
                    _ => {
                        return Err(bad_enum(
                            name,
                            value,
                            "probing or loqo (quality-function is not implemented)",
                        ))
                    }
                }
            }
            "adaptive_mu_globalization" => {
                self.adaptive_mu_globalization = match v.as_str() {
                    "obj-constr-filter" => AdaptiveMuGlobalization::ObjConstrFilter,
                    "kkt-error" => AdaptiveMuGlobalization::KktError,
                    "never-monotone-mode" => AdaptiveMuGlobalization::NeverMonotoneMode,
                    _ => {
                        return Err(bad_enum(
                            name,
                            value,
                            "obj-constr-filter, kkt-error or never-monotone-mode",
                        ))
                    }
                }
            }
            "nlp_scaling_method" => {
                self.nlp_scaling_method = match v.as_str() {
                    "gradient-based" => NlpScalingMethod::GradientBased,
                    "none" => NlpScalingMethod::None,
                    _ => return Err(bad_enum(name, value, "gradient-based or none")),
                }
            }
            "print_level" => {
                let p = parse_usize(name, value)?;
                self.print_level = p.min(12) as u8;
            }
            _ => return Err(SettingsError::UnknownOption(name.to_string())),
        }
        Ok(())
    }

    /// Checks every value against its valid range; the error names the first bad option.
    pub fn validate(&self) -> Result<(), SettingsError> {
        fn err(name: &str, value: f64, reason: &str) -> SettingsError {
            SettingsError::OutOfRange {
                name: name.into(),
                value: format!("{value:e}"),
                reason: reason.into(),
            }
        }
        macro_rules! positive {
            ($($f:ident),*) => { $( if !(self.$f > 0.0) || self.$f.is_nan() { return Err(err(stringify!($f), self.$f, "must be > 0")); } )* };
        }
        macro_rules! nonneg {
            ($($f:ident),*) => { $( if !(self.$f >= 0.0) { return Err(err(stringify!($f), self.$f, "must be >= 0")); } )* };
        }
        macro_rules! open01 {
            ($($f:ident),*) => { $( if !(self.$f > 0.0 && self.$f < 1.0) { return Err(err(stringify!($f), self.$f, "must be in (0, 1)")); } )* };
        }
        positive!(
            tol,
            max_wall_time,
            dual_inf_tol,
            constr_viol_tol,
            compl_inf_tol,
            acceptable_tol,
            acceptable_dual_inf_tol,
            acceptable_constr_viol_tol,
            acceptable_compl_inf_tol,
            acceptable_obj_change_tol,
            diverging_iterates_tol,
            s_max,
            mu_init,
            sigma_max,
            sigma_min,
            mu_max_fact,
            mu_max,
            mu_min,
            barrier_tol_factor,
            mu_superlinear_decrease_power,
            kappa_sigma,
            bound_push,
            slack_bound_push,
            bound_mult_init_val,
            warm_start_bound_push,
            warm_start_slack_bound_push,
            warm_start_mult_bound_push,
            warm_start_mult_init_max,
            theta_max_fact,
            theta_min_fact,
            delta,
            alpha_min_frac,
            obj_max_inc,
            first_hessian_perturbation,
            min_hessian_perturbation,
            max_hessian_perturbation,
            perturb_inc_fact_first,
            perturb_inc_fact,
            jacobian_regularization_value,
            residual_ratio_max,
            residual_ratio_singular,
            resto_penalty_parameter,
            resto_proximity_weight,
            nlp_scaling_max_gradient,
            nlp_scaling_min_value,
            filter_max_margin
        );
        nonneg!(
            kappa_d,
            bound_relax_factor,
            constr_mult_init_max,
            eta_phi,
            gamma_phi,
            gamma_theta,
            tiny_step_tol,
            tiny_step_y_tol,
            jacobian_regularization_exponent,
            bound_mult_reset_threshold,
            constr_mult_reset_threshold,
            filter_margin_fact
        );
        open01!(
            mu_linear_decrease_factor,
            tau_min,
            alpha_red_factor,
            kappa_soc,
            perturb_dec_fact,
            required_infeasibility_reduction,
            adaptive_mu_kkterror_red_fact,
            adaptive_mu_monotone_init_factor
        );
        if !(self.bound_frac > 0.0 && self.bound_frac <= 0.5) {
            return Err(err("bound_frac", self.bound_frac, "must be in (0, 0.5]"));
        }
        if !(self.slack_bound_frac > 0.0 && self.slack_bound_frac <= 0.5) {
            return Err(err(
                "slack_bound_frac",
                self.slack_bound_frac,
                "must be in (0, 0.5]",
            ));
        }
        if !(self.warm_start_bound_frac > 0.0 && self.warm_start_bound_frac <= 0.5) {
            return Err(err(
                "warm_start_bound_frac",
                self.warm_start_bound_frac,
                "must be in (0, 0.5]",
            ));
        }
        if !(self.warm_start_slack_bound_frac > 0.0 && self.warm_start_slack_bound_frac <= 0.5) {
            return Err(err(
                "warm_start_slack_bound_frac",
                self.warm_start_slack_bound_frac,
                "must be in (0, 0.5]",
            ));
        }
        if self.s_phi <= 1.0 || self.s_phi.is_nan() {
            return Err(err("s_phi", self.s_phi, "must be > 1"));
        }
        if self.s_theta <= 1.0 || self.s_theta.is_nan() {
            return Err(err("s_theta", self.s_theta, "must be > 1"));
        }
        if self.perturb_inc_fact <= 1.0 {
            return Err(err(
                "perturb_inc_fact",
                self.perturb_inc_fact,
                "must be > 1",
            ));
        }
        if self.perturb_inc_fact_first <= 1.0 {
            return Err(err(
                "perturb_inc_fact_first",
                self.perturb_inc_fact_first,
                "must be > 1",
            ));
        }
        if self.sigma_min > self.sigma_max {
            return Err(err("sigma_min", self.sigma_min, "must be <= sigma_max"));
        }
        if self.mu_min > self.mu_max {
            return Err(err("mu_min", self.mu_min, "must be <= mu_max"));
        }
        if self.min_hessian_perturbation > self.max_hessian_perturbation {
            return Err(err(
                "min_hessian_perturbation",
                self.min_hessian_perturbation,
                "must be <= max_hessian_perturbation",
            ));
        }
        if self.min_refinement_steps > self.max_refinement_steps {
            return Err(err(
                "min_refinement_steps",
                self.min_refinement_steps as f64,
                "must be <= max_refinement_steps",
            ));
        }
        if self.obj_scaling_factor == 0.0 || !self.obj_scaling_factor.is_finite() {
            return Err(err(
                "obj_scaling_factor",
                self.obj_scaling_factor,
                "must be finite and non-zero",
            ));
        }
        Ok(())
    }
}

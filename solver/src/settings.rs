//! Solver settings, with Ipopt's option names wherever the meaning is the same.
//!
//! Build from [`Settings::default`] (Ipopt's defaults) and mutate fields, or set
//! options by name with [`Settings::set_option`] (what the AMPL driver does). The
//! values are checked by [`Settings::validate`], which [`crate::Solver::new`] calls.
//!
//! Every option is declared once, in the `settings_table!` below (name, type,
//! default, range, doc, reference); the struct, `Default`, `set_option`,
//! `option_value` and the range checks are generated from it.

use crate::linalg::{DenseLdl, FactorKind, FaerLdl, FaerLdlOptions, KktSolver};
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
    /// Nocedal, Wächter & Waltz's quality function: σ minimizes the linearized KKT
    /// error (squared 2-norms per entry of dual and primal infeasibility, and of the
    /// complementarity products) after the fraction-to-boundary step of the
    /// direction for μ = σ·avg, found by a golden-section search.
    QualityFunction,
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

/// Which backend factors the KKT matrix (`linear_solver`; Ipopt's option of the
/// same name picks MA27, MUMPS, ...: these are the backends of [`crate::linalg`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinearSolver {
    /// Sparse LDLᵀ on faer's AMD order with this crate's cached-pattern up-looking
    /// kernel ([`FactorKind::Cached`]); the fastest on the project's OCP-shaped KKT
    /// matrices (the default).
    CachedLdl,
    /// faer's sparse LDLᵀ, simplicial or supernodal by faer's rule ([`FactorKind::Auto`]).
    FaerAuto,
    /// faer's simplicial sparse LDLᵀ ([`FactorKind::Simplicial`]).
    FaerSimplicial,
    /// faer's supernodal sparse LDLᵀ ([`FactorKind::Supernodal`]).
    FaerSupernodal,
    /// The dense reference LDLᵀ ([`DenseLdl`], eigenvalue-exact inertia); for tiny
    /// problems and tests only (O(n³) per factorization).
    Dense,
}

impl LinearSolver {
    /// A new, not yet analyzed instance of the backend.
    pub fn build(self) -> Box<dyn KktSolver> {
        let faer = |kind| {
            Box::new(FaerLdl::new(FaerLdlOptions {
                kind,
                ..FaerLdlOptions::default()
            })) as Box<dyn KktSolver>
        };
        match self {
            LinearSolver::CachedLdl => faer(FactorKind::Cached),
            LinearSolver::FaerAuto => faer(FactorKind::Auto),
            LinearSolver::FaerSimplicial => faer(FactorKind::Simplicial),
            LinearSolver::FaerSupernodal => faer(FactorKind::Supernodal),
            LinearSolver::Dense => Box::new(DenseLdl::default()),
        }
    }

    /// The backend as the solver banner names it.
    pub fn description(self) -> &'static str {
        match self {
            LinearSolver::CachedLdl => {
                "sparse LDL^T (faer AMD order, cached-pattern up-looking kernel)"
            }
            LinearSolver::FaerAuto => {
                "sparse LDL^T (faer, simplicial or supernodal by faer's rule)"
            }
            LinearSolver::FaerSimplicial => "sparse LDL^T (faer, simplicial kernel)",
            LinearSolver::FaerSupernodal => "sparse LDL^T (faer, supernodal kernel)",
            LinearSolver::Dense => "dense LDL^T (reference, eigenvalue inertia)",
        }
    }
}

/// A type that an option can have: parsed from the text of an options file or the
/// AMPL driver, formatted back, and (for numbers) checked against a [`OptionRange`].
pub trait OptionValue: Sized + Copy {
    /// What the text must be ("a real number", or the allowed names of an enum).
    const KIND: &'static str;
    /// Parses `text`; the error names the option `name`.
    fn parse_option(name: &str, text: &str) -> Result<Self, SettingsError>;
    /// The value as text that [`OptionValue::parse_option`] reads back unchanged.
    fn format_option(&self) -> String;
    /// The value as a real number for the range check (`None`: no numeric range).
    fn as_real(&self) -> Option<f64> {
        None
    }
}

fn bad_value(name: &str, text: &str, expected: &str) -> SettingsError {
    SettingsError::BadValue {
        name: name.into(),
        value: text.into(),
        expected: expected.into(),
    }
}

impl OptionValue for f64 {
    const KIND: &'static str = "a real number";
    fn parse_option(name: &str, text: &str) -> Result<Self, SettingsError> {
        text.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| !x.is_nan())
            .ok_or_else(|| bad_value(name, text, Self::KIND))
    }
    fn format_option(&self) -> String {
        format!("{self:e}")
    }
    fn as_real(&self) -> Option<f64> {
        Some(*self)
    }
}

impl OptionValue for usize {
    const KIND: &'static str = "a non-negative integer";
    fn parse_option(name: &str, text: &str) -> Result<Self, SettingsError> {
        let t = text.trim();
        if let Ok(i) = t.parse::<usize>() {
            return Ok(i);
        }
        // AMPL drivers sometimes pass integers as reals ("3000.0" or "1e3").
        match t.parse::<f64>() {
            Ok(x) if x >= 0.0 && x.fract() == 0.0 && x <= usize::MAX as f64 => Ok(x as usize),
            _ => Err(bad_value(name, text, Self::KIND)),
        }
    }
    fn format_option(&self) -> String {
        self.to_string()
    }
    fn as_real(&self) -> Option<f64> {
        Some(*self as f64)
    }
}

impl OptionValue for u8 {
    const KIND: &'static str = "an integer from 0 to 255";
    fn parse_option(name: &str, text: &str) -> Result<Self, SettingsError> {
        let v = usize::parse_option(name, text).map_err(|_| bad_value(name, text, Self::KIND))?;
        u8::try_from(v).map_err(|_| bad_value(name, text, Self::KIND))
    }
    fn format_option(&self) -> String {
        self.to_string()
    }
    fn as_real(&self) -> Option<f64> {
        Some(f64::from(*self))
    }
}

impl OptionValue for bool {
    const KIND: &'static str = "yes or no";
    fn parse_option(name: &str, text: &str) -> Result<Self, SettingsError> {
        match text.trim().to_ascii_lowercase().as_str() {
            "yes" | "true" | "1" | "on" => Ok(true),
            "no" | "false" | "0" | "off" => Ok(false),
            _ => Err(bad_value(name, text, Self::KIND)),
        }
    }
    fn format_option(&self) -> String {
        if *self { "yes" } else { "no" }.to_string()
    }
}

/// Implements [`OptionValue`] for an enum from its value names (case-insensitive).
macro_rules! enum_option {
    ($ty:ident, $kind:literal, { $($text:literal => $variant:ident),+ $(,)? }) => {
        impl OptionValue for $ty {
            const KIND: &'static str = $kind;
            fn parse_option(name: &str, text: &str) -> Result<Self, SettingsError> {
                match text.trim().to_ascii_lowercase().as_str() {
                    $($text => Ok($ty::$variant),)+
                    _ => Err(bad_value(name, text, Self::KIND)),
                }
            }
            fn format_option(&self) -> String {
                match self {
                    $($ty::$variant => $text,)+
                }
                .to_string()
            }
        }
    };
}

enum_option!(MuStrategy, "monotone or adaptive", {
    "monotone" => Monotone,
    "adaptive" => Adaptive,
});
enum_option!(MuOracle, "probing, loqo or quality-function", {
    "probing" => Probing,
    "loqo" => Loqo,
    "quality-function" => QualityFunction,
});
enum_option!(AdaptiveMuGlobalization, "obj-constr-filter, kkt-error or never-monotone-mode", {
    "obj-constr-filter" => ObjConstrFilter,
    "kkt-error" => KktError,
    "never-monotone-mode" => NeverMonotoneMode,
});
enum_option!(NlpScalingMethod, "gradient-based or none", {
    "gradient-based" => GradientBased,
    "none" => None,
});
enum_option!(LinearSolver, "cached-ldl, faer-auto, faer-simplicial, faer-supernodal or dense", {
    "cached-ldl" => CachedLdl,
    "faer-auto" => FaerAuto,
    "faer-simplicial" => FaerSimplicial,
    "faer-supernodal" => FaerSupernodal,
    "dense" => Dense,
});

/// The valid values of a numeric option.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OptionRange {
    /// Every value of the type.
    Any,
    /// `v > 0`.
    Positive,
    /// `v ≥ 0`.
    NonNegative,
    /// `0 < v < 1`.
    Open01,
    /// `lo < v ≤ hi`.
    LeftOpen(f64, f64),
    /// `v > lo`.
    Above(f64),
    /// `v ≥ lo`.
    AtLeast(f64),
    /// `lo ≤ v ≤ hi`.
    Closed(f64, f64),
    /// Finite and not zero.
    NonZeroFinite,
}

impl OptionRange {
    /// Whether `v` is in the range (NaN is in no range but [`OptionRange::Any`]).
    pub fn contains(self, v: f64) -> bool {
        match self {
            OptionRange::Any => true,
            OptionRange::Positive => v > 0.0,
            OptionRange::NonNegative => v >= 0.0,
            OptionRange::Open01 => v > 0.0 && v < 1.0,
            OptionRange::LeftOpen(lo, hi) => v > lo && v <= hi,
            OptionRange::Above(lo) => v > lo,
            OptionRange::AtLeast(lo) => v >= lo,
            OptionRange::Closed(lo, hi) => v >= lo && v <= hi,
            OptionRange::NonZeroFinite => v != 0.0 && v.is_finite(),
        }
    }

    /// What the range requires, as in "must be > 0".
    pub fn requirement(self) -> String {
        match self {
            OptionRange::Any => "any value".into(),
            OptionRange::Positive => "must be > 0".into(),
            OptionRange::NonNegative => "must be >= 0".into(),
            OptionRange::Open01 => "must be in (0, 1)".into(),
            OptionRange::LeftOpen(lo, hi) => format!("must be in ({lo}, {hi}]"),
            OptionRange::Above(lo) => format!("must be > {lo}"),
            OptionRange::AtLeast(lo) => format!("must be >= {lo}"),
            OptionRange::Closed(lo, hi) => format!("must be in [{lo}, {hi}]"),
            OptionRange::NonZeroFinite => "must be finite and non-zero".into(),
        }
    }

    /// Checks `value` of option `name`; the error names the option.
    pub fn check<T: OptionValue>(self, name: &str, value: &T) -> Result<(), SettingsError> {
        match value.as_real() {
            Some(v) if !self.contains(v) => Err(SettingsError::OutOfRange {
                name: name.into(),
                value: value.format_option(),
                reason: self.requirement(),
            }),
            _ => Ok(()),
        }
    }
}

/// The declaration of one option, as written once in the settings table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OptionInfo {
    /// The option name (Ipopt's where the meaning is the same) = the field name.
    pub name: &'static str,
    /// The type of value, or the allowed names of an enum option.
    pub kind: &'static str,
    /// The default, as written in the table.
    pub default: &'static str,
    /// The valid values of a numeric option.
    pub range: OptionRange,
    /// What the option does.
    pub doc: &'static str,
    /// Where it comes from: Wächter & Biegler (2006) or Ipopt's documentation.
    pub reference: &'static str,
}

/// Declares every option once: `doc; name: type = default, range, "reference";`.
/// Generates the [`Settings`] struct, its `Default`, [`Settings::OPTIONS`],
/// [`Settings::set_option`], [`Settings::option_value`] and the per-option range
/// checks of [`Settings::validate`].
macro_rules! settings_table {
    ($(
        $(#[doc = $doc:literal])+
        $name:ident : $ty:ty = $default:expr , $range:expr , $reference:literal ;
    )+) => {
        /// All solver options. `Default` gives Ipopt's defaults (Ipopt 3.14) for the
        /// options Ipopt has. Each field is an option of the same name for
        /// [`Settings::set_option`]; [`Settings::OPTIONS`] lists them with their
        /// types, defaults, ranges and references.
        #[derive(Clone, Debug, PartialEq)]
        #[non_exhaustive]
        pub struct Settings {
            $(
                $(#[doc = $doc])+
                #[doc = ""]
                #[doc = concat!("Default `", stringify!($default), "`; ", $reference, ".")]
                pub $name: $ty,
            )+
        }

        impl Default for Settings {
            fn default() -> Self {
                Settings { $($name: $default,)+ }
            }
        }

        impl Settings {
            /// Every option, in the order of the table.
            pub const OPTIONS: &'static [OptionInfo] = &[$(
                OptionInfo {
                    name: stringify!($name),
                    kind: <$ty as OptionValue>::KIND,
                    default: stringify!($default),
                    range: $range,
                    doc: concat!($($doc),+),
                    reference: $reference,
                },
            )+];

            /// Sets an option by its name from text, as an options file or the AMPL
            /// driver gives it (`"tol"`, `"1e-7"`; `"mu_strategy"`, `"adaptive"`).
            ///
            /// Errors name the option: an unknown name, a value that does not parse,
            /// or a value outside the option's range (then nothing is changed).
            /// Relations between options (`mu_min ≤ mu_max`, ...) are checked by
            /// [`Settings::validate`].
            pub fn set_option(&mut self, name: &str, value: &str) -> Result<(), SettingsError> {
                match name {
                    $(stringify!($name) => {
                        let v = <$ty as OptionValue>::parse_option(name, value)?;
                        $range.check(name, &v)?;
                        self.$name = v;
                        Ok(())
                    })+
                    _ => Err(SettingsError::UnknownOption(name.to_string())),
                }
            }

            /// The value of an option as text that [`Settings::set_option`] reads
            /// back (`None` for an unknown name).
            pub fn option_value(&self, name: &str) -> Option<String> {
                match name {
                    $(stringify!($name) => Some(OptionValue::format_option(&self.$name)),)+
                    _ => None,
                }
            }

            /// Checks every option against its own range (the table's).
            fn validate_ranges(&self) -> Result<(), SettingsError> {
                $($range.check(stringify!($name), &self.$name)?;)+
                Ok(())
            }
        }
    };
}

settings_table! {
    // ---- termination ----
    /// Desired (scaled) overall optimality error E₀.
    tol: f64 = 1e-8, OptionRange::Positive, "W&B 2006 §2.1 (ε_tol), Ipopt `tol`";
    /// Maximal number of iterations, restoration iterations included.
    max_iter: usize = 3000, OptionRange::Any, "Ipopt `max_iter`";
    /// Wall-clock limit in seconds.
    max_wall_time: f64 = 1e20, OptionRange::Positive, "Ipopt `max_wall_time`";
    /// Absolute tolerance on the unscaled dual infeasibility.
    dual_inf_tol: f64 = 1.0, OptionRange::Positive, "Ipopt `dual_inf_tol`";
    /// Absolute tolerance on the unscaled constraint violation.
    constr_viol_tol: f64 = 1e-4, OptionRange::Positive, "Ipopt `constr_viol_tol`";
    /// Absolute tolerance on the unscaled complementarity.
    compl_inf_tol: f64 = 1e-4, OptionRange::Positive, "Ipopt `compl_inf_tol`";
    /// "Acceptable" optimality error.
    acceptable_tol: f64 = 1e-6, OptionRange::Positive, "Ipopt `acceptable_tol`";
    /// Consecutive acceptable iterations that end the solve (0 disables).
    acceptable_iter: usize = 15, OptionRange::Any, "Ipopt `acceptable_iter`";
    /// Acceptable unscaled dual infeasibility.
    acceptable_dual_inf_tol: f64 = 1e10, OptionRange::Positive, "Ipopt `acceptable_dual_inf_tol`";
    /// Acceptable unscaled constraint violation.
    acceptable_constr_viol_tol: f64 = 1e-2, OptionRange::Positive, "Ipopt `acceptable_constr_viol_tol`";
    /// Acceptable unscaled complementarity.
    acceptable_compl_inf_tol: f64 = 1e-2, OptionRange::Positive, "Ipopt `acceptable_compl_inf_tol`";
    /// Part of the acceptable test: the relative change of the (unscaled) objective
    /// from the previous iteration, `|f − f_prev| / max(1, |f|)`, must be at most
    /// this (the first iteration has no previous objective and passes).
    acceptable_obj_change_tol: f64 = 1e20, OptionRange::NonNegative, "Ipopt `acceptable_obj_change_tol`";
    /// ‖x‖∞ above which the iterates are declared diverging.
    diverging_iterates_tol: f64 = 1e20, OptionRange::Positive, "Ipopt `diverging_iterates_tol`";
    /// Scaling threshold of the optimality error.
    s_max: f64 = 100.0, OptionRange::Positive, "W&B 2006 eq. (5) (s_max), Ipopt `s_max`";

    // ---- barrier parameter ----
    /// Initial barrier parameter.
    mu_init: f64 = 0.1, OptionRange::Positive, "W&B 2006 §3.6 (μ₀), Ipopt `mu_init`";
    /// Barrier update strategy.
    mu_strategy: MuStrategy = MuStrategy::Monotone, OptionRange::Any, "Ipopt `mu_strategy`";
    /// Oracle of the adaptive strategy.
    mu_oracle: MuOracle = MuOracle::Probing, OptionRange::Any, "Nocedal, Wächter & Waltz 2009, Ipopt `mu_oracle`";
    /// Globalization of the adaptive strategy.
    adaptive_mu_globalization: AdaptiveMuGlobalization = AdaptiveMuGlobalization::ObjConstrFilter, OptionRange::Any, "Ipopt `adaptive_mu_globalization`";
    /// Iterations within which the KKT error must decrease.
    adaptive_mu_kkterror_red_iters: usize = 4, OptionRange::Any, "Ipopt `adaptive_mu_kkterror_red_iters`";
    /// Required KKT-error reduction factor.
    adaptive_mu_kkterror_red_fact: f64 = 0.9999, OptionRange::Open01, "Ipopt `adaptive_mu_kkterror_red_fact`";
    /// μ of the monotone fallback = this × average complementarity.
    adaptive_mu_monotone_init_factor: f64 = 0.8, OptionRange::Open01, "Ipopt `adaptive_mu_monotone_init_factor`";
    /// Margin factor of the obj-constr filter.
    filter_margin_fact: f64 = 1e-5, OptionRange::NonNegative, "Ipopt `filter_margin_fact`";
    /// Maximal margin of the obj-constr filter.
    filter_max_margin: f64 = 1.0, OptionRange::Positive, "Ipopt `filter_max_margin`";
    /// Largest σ of the oracles.
    sigma_max: f64 = 100.0, OptionRange::Positive, "Ipopt `sigma_max`";
    /// Smallest σ of the oracles.
    sigma_min: f64 = 1e-6, OptionRange::Positive, "Ipopt `sigma_min`";
    /// Gondzio's centrality correctors per iteration (see `ipm::corrector`): each
    /// costs one unrefined back-substitution with the iteration's factorization and
    /// is kept only if it lengthens the fraction-to-boundary steps. 0 disables (as
    /// Ipopt). Measured at e721b42 against 0: the 65 visible `.nl` problems 65/65
    /// with 1.006× (2) and 0.990× (3) instead of 1.038× Ipopt's iterations; the
    /// larger Maros–Meszaros set 49 instead of 46 of 64 solved with 3 (none lost);
    /// the planner (12 scenes × 3 guesses) 0.901× (2) and 0.886× (3) the iterations
    /// at the knots, 0.912× and 0.952× under continuous safety, mean T −0.08 % /
    /// +0.01 % (2), every solve solved. 2, not 3: with 3 the planner's own maze_2
    /// `.nl` (generic settings) ends in a local optimum 8.7 % above Ipopt's, with 2
    /// (and 1, and 0) within 0.4 % — the basin is a matter of the path there.
    max_centrality_correctors: usize = 2, OptionRange::Any, "Gondzio 1996 (K), not in Ipopt";
    /// Correctors are tried only when the smaller of the two fraction-to-boundary
    /// step lengths is below this (the step is cut short); 1 tries them always.
    centrality_corrector_below: f64 = 1.0, OptionRange::Positive, "not in Gondzio (who corrects every step)";
    /// A corrector is kept when `α_p + α_d` grows by at least this factor minus one
    /// (and neither shrinks).
    centrality_corrector_gain: f64 = 0.1, OptionRange::Positive, "Gondzio 1996 (γ)";
    /// Golden-section steps of the quality-function oracle.
    quality_function_max_section_steps: usize = 8, OptionRange::Any, "Ipopt `quality_function_max_section_steps`";
    /// The quality-function oracle's search stops when its σ interval is narrower
    /// than this times its upper end.
    quality_function_section_sigma_tol: f64 = 1e-2, OptionRange::Open01, "Ipopt `quality_function_section_sigma_tol`";
    /// Upper bound of μ = this × initial average complementarity.
    mu_max_fact: f64 = 1e3, OptionRange::Positive, "Ipopt `mu_max_fact`";
    /// Absolute upper bound of μ.
    mu_max: f64 = 1e5, OptionRange::Positive, "Ipopt `mu_max`";
    /// Lower bound of μ.
    mu_min: f64 = 1e-11, OptionRange::Positive, "Ipopt `mu_min`";
    /// Barrier subproblem tolerance factor κ_ε.
    barrier_tol_factor: f64 = 10.0, OptionRange::Positive, "W&B 2006 eq. (7) (κ_ε), Ipopt `barrier_tol_factor`";
    /// κ_μ of the monotone μ update.
    mu_linear_decrease_factor: f64 = 0.2, OptionRange::Open01, "W&B 2006 eq. (7) (κ_μ), Ipopt `mu_linear_decrease_factor`";
    /// θ_μ of the monotone μ update.
    mu_superlinear_decrease_power: f64 = 1.5, OptionRange::Positive, "W&B 2006 eq. (7) (θ_μ), Ipopt `mu_superlinear_decrease_power`";
    /// Allow several μ decreases in one iteration.
    mu_allow_fast_monotone_decrease: bool = true, OptionRange::Any, "Ipopt `mu_allow_fast_monotone_decrease`";
    /// Lower bound of the fraction-to-the-boundary parameter τ.
    tau_min: f64 = 0.99, OptionRange::Open01, "W&B 2006 eq. (8) (τ_min), Ipopt `tau_min`";
    /// Bound-multiplier safeguard κ_Σ.
    kappa_sigma: f64 = 1e10, OptionRange::Positive, "W&B 2006 eq. (16) (κ_Σ), Ipopt `kappa_sigma`";
    /// Damping of one-sided bounds κ_d.
    kappa_d: f64 = 1e-5, OptionRange::NonNegative, "W&B 2006 §3.7 (κ_d), Ipopt `kappa_d`";

    // ---- initialization ----
    /// Relative relaxation of every bound.
    bound_relax_factor: f64 = 1e-8, OptionRange::NonNegative, "W&B 2006 §3.5, Ipopt `bound_relax_factor`";
    /// κ₁: absolute push of x₀ into the bounds.
    bound_push: f64 = 1e-2, OptionRange::Positive, "W&B 2006 §3.6 (κ₁), Ipopt `bound_push`";
    /// κ₂: relative push of x₀ into the bounds.
    bound_frac: f64 = 1e-2, OptionRange::LeftOpen(0.0, 0.5), "W&B 2006 §3.6 (κ₂), Ipopt `bound_frac`";
    /// κ₁ for the slacks.
    slack_bound_push: f64 = 1e-2, OptionRange::Positive, "Ipopt `slack_bound_push`";
    /// κ₂ for the slacks.
    slack_bound_frac: f64 = 1e-2, OptionRange::LeftOpen(0.0, 0.5), "Ipopt `slack_bound_frac`";
    /// Initial bound multipliers.
    bound_mult_init_val: f64 = 1.0, OptionRange::Positive, "Ipopt `bound_mult_init_val`";
    /// Least-squares λ₀ discarded if larger than this in ∞-norm.
    constr_mult_init_max: f64 = 1e3, OptionRange::NonNegative, "W&B 2006 §3.6 (λ_max), Ipopt `constr_mult_init_max`";
    /// Use the problem's initial multipliers.
    warm_start_init_point: bool = false, OptionRange::Any, "Ipopt `warm_start_init_point`";
    /// `bound_push` for a warm start.
    warm_start_bound_push: f64 = 1e-3, OptionRange::Positive, "Ipopt `warm_start_bound_push`";
    /// `bound_frac` for a warm start.
    warm_start_bound_frac: f64 = 1e-3, OptionRange::LeftOpen(0.0, 0.5), "Ipopt `warm_start_bound_frac`";
    /// `slack_bound_push` for a warm start.
    warm_start_slack_bound_push: f64 = 1e-3, OptionRange::Positive, "Ipopt `warm_start_slack_bound_push`";
    /// `slack_bound_frac` for a warm start.
    warm_start_slack_bound_frac: f64 = 1e-3, OptionRange::LeftOpen(0.0, 0.5), "Ipopt `warm_start_slack_bound_frac`";
    /// Smallest initial bound multiplier for a warm start.
    warm_start_mult_bound_push: f64 = 1e-3, OptionRange::Positive, "Ipopt `warm_start_mult_bound_push`";
    /// Largest initial multiplier for a warm start.
    warm_start_mult_init_max: f64 = 1e6, OptionRange::Positive, "Ipopt `warm_start_mult_init_max`";

    // ---- line search ----
    /// θ_max = this × max(1, θ₀).
    theta_max_fact: f64 = 1e4, OptionRange::Positive, "W&B 2006 §3.2 (θ_max), Ipopt `theta_max_fact`";
    /// θ_min = this × max(1, θ₀).
    theta_min_fact: f64 = 1e-4, OptionRange::Positive, "W&B 2006 §3.2 (θ_min), Ipopt `theta_min_fact`";
    /// Armijo factor η_φ.
    eta_phi: f64 = 1e-8, OptionRange::NonNegative, "W&B 2006 eq. (20) (η_φ), Ipopt `eta_phi`";
    /// Switching-condition factor δ.
    delta: f64 = 1.0, OptionRange::Positive, "W&B 2006 eq. (19) (δ), Ipopt `delta`";
    /// Switching-condition exponent s_φ.
    s_phi: f64 = 2.3, OptionRange::Above(1.0), "W&B 2006 eq. (19) (s_φ), Ipopt `s_phi`";
    /// Switching-condition exponent s_θ.
    s_theta: f64 = 1.1, OptionRange::Above(1.0), "W&B 2006 eq. (19) (s_θ), Ipopt `s_theta`";
    /// Filter margin γ_φ.
    gamma_phi: f64 = 1e-8, OptionRange::NonNegative, "W&B 2006 eq. (18) (γ_φ), Ipopt `gamma_phi`";
    /// Filter margin γ_θ.
    gamma_theta: f64 = 1e-5, OptionRange::NonNegative, "W&B 2006 eq. (18) (γ_θ), Ipopt `gamma_theta`";
    /// Safety factor γ_α of the minimal step.
    alpha_min_frac: f64 = 0.05, OptionRange::Positive, "W&B 2006 eq. (23) (γ_α), Ipopt `alpha_min_frac`";
    /// Backtracking factor.
    alpha_red_factor: f64 = 0.5, OptionRange::Open01, "W&B 2006 Alg. A step A-5.10, Ipopt `alpha_red_factor`";
    /// Maximal number of second-order corrections.
    max_soc: usize = 4, OptionRange::Any, "W&B 2006 §2.4 (p_max), Ipopt `max_soc`";
    /// Required θ reduction of each SOC.
    kappa_soc: f64 = 0.99, OptionRange::Open01, "W&B 2006 Alg. A step A-5.9 (κ_soc), Ipopt `kappa_soc`";
    /// Reject trials whose barrier objective grows by more than this many orders.
    obj_max_inc: f64 = 5.0, OptionRange::Positive, "Ipopt `obj_max_inc`";
    /// Relative step size below which a step is "tiny".
    tiny_step_tol: f64 = 10.0 * f64::EPSILON, OptionRange::NonNegative, "Ipopt `tiny_step_tol`";
    /// Largest multiplier step for a tiny step.
    tiny_step_y_tol: f64 = 1e-2, OptionRange::NonNegative, "Ipopt `tiny_step_y_tol`";
    /// Accept every trial step (no line search).
    accept_every_trial_step: bool = false, OptionRange::Any, "Ipopt `accept_every_trial_step`";
    /// Filter resets allowed in one solve (0 disables the heuristic): after
    /// `filter_reset_trigger` successive iterations whose last rejected trial point
    /// was rejected by the filter (not by the sufficient-decrease test), the filter
    /// is emptied. Ipopt's default is 5; the default here is 0 because the option
    /// had no effect before it was implemented, and Ipopt's 5 changes the solver's
    /// established iteration counts (hs065: 26 → 27 iterations).
    max_filter_resets: usize = 0, OptionRange::Any, "Ipopt `max_filter_resets` (default 5 there)";
    /// Successive iterations with a filter rejection that trigger a filter reset
    /// (see `max_filter_resets`).
    filter_reset_trigger: usize = 5, OptionRange::AtLeast(1.0), "Ipopt `filter_reset_trigger`";
    /// Soft restoration phase (Ipopt's): when the line search finds no acceptable
    /// step, a step along the search direction (primal and dual with one step size)
    /// is accepted if it reduces the primal-dual error of the barrier problem to this
    /// fraction of its value or less; only if that fails too does the restoration
    /// phase start. 0 (the default here; Ipopt's is 0.9999) disables the soft phase:
    /// measured with 0.9999 it changed 2 of the 65 visible `.nl` problems, both for
    /// the worse (QBANDM 83 → 99 iterations, QBORE3D 174 → 176), one of the larger MM
    /// set (QSCFXM2 329 → 334), and rescued no problem that the restoration phase
    /// lost.
    soft_resto_pderror_reduction_factor: f64 = 0.0, OptionRange::NonNegative, "Ipopt `soft_resto_pderror_reduction_factor` (default 0.9999 there)";
    /// Successive soft restoration iterations before the restoration phase starts.
    max_soft_resto_iters: usize = 10, OptionRange::Any, "Ipopt `max_soft_resto_iters`";
    /// Consecutive accepted steps shorter than the fraction-to-the-boundary step after
    /// which the watchdog starts (0 disables): full steps are then taken without the
    /// filter, and if none of the next `watchdog_trial_iter_max` is acceptable to the
    /// point where it started, the solver returns there and backtracks (not in the
    /// restoration phase).
    watchdog_shortened_iter_trigger: usize = 10, OptionRange::Any, "Chamberlain et al. 1982, Ipopt `watchdog_shortened_iter_trigger`";
    /// Provisional full steps of the watchdog before it returns.
    watchdog_trial_iter_max: usize = 3, OptionRange::Any, "Ipopt `watchdog_trial_iter_max`";

    // ---- inertia correction ----
    /// δw⁰, the first Hessian perturbation tried.
    first_hessian_perturbation: f64 = 1e-4, OptionRange::Positive, "W&B 2006 Alg. IC (δ̄w⁰), Ipopt `first_hessian_perturbation`";
    /// δw_min.
    min_hessian_perturbation: f64 = 1e-20, OptionRange::Positive, "W&B 2006 Alg. IC (δ̄w_min), Ipopt `min_hessian_perturbation`";
    /// δw_max.
    max_hessian_perturbation: f64 = 1e20, OptionRange::Positive, "W&B 2006 Alg. IC (δ̄w_max), Ipopt `max_hessian_perturbation`";
    /// κ̄w⁺.
    perturb_inc_fact_first: f64 = 100.0, OptionRange::Above(1.0), "W&B 2006 Alg. IC (κ̄w⁺), Ipopt `perturb_inc_fact_first`";
    /// κw⁺.
    perturb_inc_fact: f64 = 8.0, OptionRange::Above(1.0), "W&B 2006 Alg. IC (κw⁺), Ipopt `perturb_inc_fact`";
    /// κw⁻.
    perturb_dec_fact: f64 = 1.0 / 3.0, OptionRange::Open01, "W&B 2006 Alg. IC (κw⁻), Ipopt `perturb_dec_fact`";
    /// After this many consecutive iterations whose inertia correction ended with
    /// δw > 0, the correction starts at `κw⁻ · δw_last` instead of first factoring
    /// with δw = 0, except on the iterations that still probe δw = 0 (so a Hessian
    /// that became positive definite on the null space is noticed): the first of the
    /// streak, then after gaps that double with every failed probe (see
    /// `unperturbed_probe_gap_max`). Saves up to one factorization per iteration
    /// when the Hessian stays indefinite. 0 disables.
    perturbed_iters_skip_unperturbed: usize = 3, OptionRange::Any, "not in Ipopt (in the spirit of its `degen_iters_max` = 3)";
    /// When a trial δw below the last successful one (`κw⁻ · δw_last`) fails, the
    /// next trial is `δw_last` itself instead of Ipopt's `κw⁺` increase, and the
    /// next iterations start at `δw_last` without the decrease: for 1 iteration,
    /// then 2, 4, ... up to this many while decreases keep failing in a row (a
    /// successful decrease resets the length). Saves the failed decrease trial
    /// when the needed δw stays put. 0 (the default) gives Ipopt's sequence: with 8
    /// (the default before session 9) the 65 visible `.nl` problems took 0.936×
    /// Ipopt's iterations against 0.945× now, but on 82 further HS-type problems
    /// the changed δw sent HS 111 to a worse local minimum (−47.507 against
    /// Ipopt's −47.761, which Ipopt's sequence reproduces in Ipopt's 15 iterations)
    /// and three hanging chains from a flat start to `restoration_failed`.
    perturbation_hold_max: usize = 0, OptionRange::Any, "not in Ipopt (Algorithm IC with a memory of failed decreases)";
    /// Within a streak of perturbed iterations (see
    /// `perturbed_iters_skip_unperturbed`), the iterations skipped after a failed
    /// δw = 0 probe: 2 after the first, then doubled after each further failed
    /// probe, up to this many. 2 probes every third iteration (the rule before
    /// this option; measured on the 12 planner scenes, 32 instead of 2 took
    /// 1.46 instead of 1.68 factorizations per iteration, 2641 instead of 2581
    /// iterations in all, the 65 `.nl` problems all solved either way).
    unperturbed_probe_gap_max: usize = 32, OptionRange::AtLeast(1.0), "not in Ipopt";
    /// The inertia-free curvature test of Chiang & Zavala (2016): when > 0, a
    /// factorization with the wrong inertia (but no zero pivot) is still used if
    /// its search direction `d = (dx, ds)` has curvature
    /// `dᵀ(W + Σ + δw I)d ≥ neg_curv_test_tol · dᵀd`; only otherwise does δw grow.
    /// Saves the factorizations of Algorithm IC where the Hessian is indefinite but
    /// the Newton step is a descent step, and is not fooled by a pivot sign that
    /// round-off flipped. Costs one solve per wrong inertia. 0 disables (Ipopt's
    /// default); Ipopt recommends 1e-12 to 1e-11 when it is used. Not used while
    /// the adaptive μ oracle chooses μ from the factorization.
    neg_curv_test_tol: f64 = 0.0, OptionRange::NonNegative, "Chiang & Zavala 2016 (α_n), Ipopt `neg_curv_test_tol`";
    /// Whether the curvature test counts the primal regularization δw in
    /// `dᵀ(W + Σ + δw I)d` (Chiang & Zavala's test) or leaves it out (Ipopt's
    /// `no`: `dᵀ(W + Σ)d`).
    neg_curv_test_reg: bool = true, OptionRange::Any, "Chiang & Zavala 2016, Ipopt `neg_curv_test_reg`";
    /// Static pivoting in the cached LDLᵀ kernel (`linear_solver = cached-ldl`): a
    /// variable's pivot lost to cancellation, `|d| ≤ static_pivot_tolerance · a`
    /// (`a` the largest entry of its row in the elimination order's column, or of
    /// its whole row when no term of `d` was nonzero), is replaced by
    /// `+static_pivot_perturbation · a` (the sign a variable's pivot has in a matrix
    /// of inertia (n, m, 0); constraint rows are left to δc). The solve with such a
    /// factorization refines against the true matrix and must reach a residual of
    /// `residual_ratio_max · ‖b‖∞`; otherwise the matrix is refactored as singular
    /// (δc, then δw), as without static pivoting. Without it, a Hessian block that
    /// is singular on its own (a variable with no curvature, a rank-deficient
    /// quadratic) gives a zero pivot in the unpivoted LDLᵀ although the KKT matrix
    /// has the right inertia, and the inertia correction then perturbs the Hessian
    /// by δw ≥ 1e-4 where Ipopt's pivoting solver needs none. 0 disables.
    /// Measured (session 8): the 65 visible `.nl` problems all solved,
    /// geometric-mean iterations 1.006× → 0.936× Ipopt's (HS 6 11 → 5, HS 28 3 → 1,
    /// QBANDM 94 → 66, QSCORPIO 42 → 25), the planner NLP unchanged (none of its
    /// pivots cancels).
    static_pivot_tolerance: f64 = 1e-12, OptionRange::NonNegative, "not in Ipopt (static pivoting as in SuperLU_DIST / PARDISO, with the KKT sign pattern)";
    /// Size of a statically replaced pivot relative to the largest entry of the KKT
    /// matrix (see `static_pivot_tolerance`).
    static_pivot_perturbation: f64 = 1e-8, OptionRange::Positive, "not in Ipopt";
    /// δ̄c. The factorization always keeps at least this on the constraint diagonal
    /// (faer does not pivot across the tree).
    jacobian_regularization_value: f64 = 1e-8, OptionRange::Positive, "W&B 2006 Alg. IC (δ̄c), Ipopt `jacobian_regularization_value`";
    /// κc.
    jacobian_regularization_exponent: f64 = 0.25, OptionRange::NonNegative, "W&B 2006 Alg. IC (κc), Ipopt `jacobian_regularization_exponent`";
    /// Iterative refinement: minimal steps.
    min_refinement_steps: usize = 1, OptionRange::Any, "Ipopt `min_refinement_steps`";
    /// Iterative refinement: maximal steps.
    max_refinement_steps: usize = 10, OptionRange::Any, "Ipopt `max_refinement_steps`";
    /// Iterative refinement: target residual ratio.
    residual_ratio_max: f64 = 1e-10, OptionRange::Positive, "Ipopt `residual_ratio_max`";
    /// Residual ratio after iterative refinement above which the KKT matrix is
    /// treated as singular: the search direction is recomputed with a larger
    /// perturbation (δc first, then δw, as for a zero pivot).
    residual_ratio_singular: f64 = 1e-5, OptionRange::Positive, "Ipopt `residual_ratio_singular`";

    // ---- restoration ----
    /// ρ, the penalty of the restoration objective.
    resto_penalty_parameter: f64 = 1000.0, OptionRange::Positive, "W&B 2006 eq. (30) (ρ), Ipopt `resto_penalty_parameter`";
    /// ζ = this × √μ, the weight of the proximity term.
    resto_proximity_weight: f64 = 1.0, OptionRange::Positive, "W&B 2006 eq. (30) (ζ), Ipopt `resto_proximity_weight`";
    /// Restoration ends once θ ≤ this × θ at its start.
    required_infeasibility_reduction: f64 = 0.9, OptionRange::Open01, "W&B 2006 §3.3 (κ_resto), Ipopt `required_infeasibility_reduction`";
    /// Bound multipliers larger than this are reset to 1 after restoration.
    bound_mult_reset_threshold: f64 = 1e3, OptionRange::NonNegative, "Ipopt `bound_mult_reset_threshold`";
    /// After restoration the constraint multipliers are re-estimated by least squares
    /// and set to zero if the estimate is larger than this in ∞-norm. 0 (the default)
    /// uses `constr_mult_init_max` as the threshold, as the initial estimate does
    /// (Ipopt's 0 sets them to zero without an estimate: use a tiny positive value
    /// for that).
    constr_mult_reset_threshold: f64 = 0.0, OptionRange::NonNegative, "Ipopt `constr_mult_reset_threshold` (0 differs, see above)";
    /// Iterations allowed in one restoration phase.
    max_resto_iter: usize = 3_000_000, OptionRange::Any, "Ipopt `max_resto_iter`";
    /// Start in the restoration phase.
    start_with_resto: bool = false, OptionRange::Any, "Ipopt `start_with_resto`";
    /// After this many consecutive accepted steps shorter than `crawl_step_max`
    /// (primal step size) whose Hessian needed δw > 0, the constraint multipliers
    /// are re-estimated by least squares (as after a restoration phase, zero above
    /// `constr_mult_reset_threshold`), and the count starts again. Such a crawl
    /// feeds itself: large multipliers make the Hessian indefinite, the large δw
    /// that this needs makes the multiplier step large (it grows like δw times the
    /// constraint residual), and the multipliers grow further while the primal
    /// steps stay short. Ipopt has no such test (its multipliers are reset only by
    /// its restoration phase, which starts when a line search fails). 0 disables
    /// (the default; the planner sets 10, see `PlanOptions::default_solver_settings`).
    /// Measured in session 11 (docs/benchmarks.md, "Re-measured at a3f7c41"):
    /// with 10, on the planner (12 scenes × 3 guesses) 0.90× the iterations at the
    /// knots and 0.98× under continuous safety, T within +0.1 % on average (worst
    /// single solves +3.7 % and −3.1 %); on the 65 visible and 82 further `.nl`
    /// problems it never fires, on the planner's own maze_2 `.nl` 133 → 129
    /// iterations to the same objective; but on the larger Maros–Meszaros set it
    /// sends QPs whose inertia correction needs δw > 0 astray (Q25FV47 698 → 1674
    /// iterations at the 60 s limit, QSCFXM3 281 → 312), hence off by default.
    crawl_reset_iters: usize = 0, OptionRange::Any, "not in Ipopt";
    /// The step size below which an accepted step counts for `crawl_reset_iters`.
    crawl_step_max: f64 = 0.05, OptionRange::Open01, "not in Ipopt";

    // ---- linear algebra ----
    /// The backend that factors the KKT matrix.
    linear_solver: LinearSolver = LinearSolver::CachedLdl, OptionRange::Any, "Ipopt `linear_solver` (other backends)";

    // ---- scaling ----
    /// Scaling method.
    nlp_scaling_method: NlpScalingMethod = NlpScalingMethod::GradientBased, OptionRange::Any, "W&B 2006 §3.8, Ipopt `nlp_scaling_method`";
    /// Target largest gradient entry.
    nlp_scaling_max_gradient: f64 = 100.0, OptionRange::Positive, "W&B 2006 §3.8 (g_max), Ipopt `nlp_scaling_max_gradient`";
    /// Smallest scaling factor.
    nlp_scaling_min_value: f64 = 1e-8, OptionRange::Positive, "Ipopt `nlp_scaling_min_value`";
    /// User factor on the objective (negative maximizes).
    obj_scaling_factor: f64 = 1.0, OptionRange::NonZeroFinite, "Ipopt `obj_scaling_factor`";

    // ---- presolve (not in Ipopt) ----
    /// Turn rows that are linear in a single variable (`a·x_i ∈ [l, u]`) into bounds of
    /// `x_i`, mapping their multipliers back at the end.
    presolve_single_variable_rows: bool = false, OptionRange::Any, "not in Ipopt";

    // ---- output ----
    /// Verbosity as Ipopt's: 0 silent, 1–2 errors, 3 footer, 4 header and footer,
    /// ≥ 5 the iteration table too.
    print_level: u8 = 5, OptionRange::Closed(0.0, 12.0), "Ipopt `print_level`";
    /// Keep every [`crate::IterationRecord`] in the result.
    keep_history: bool = false, OptionRange::Any, "not in Ipopt";
}

impl Settings {
    /// Checks every value against its range and the relations between options; the
    /// error names the first bad option.
    pub fn validate(&self) -> Result<(), SettingsError> {
        self.validate_ranges()?;
        let relation = |name: &str, value: String, reason: &str| SettingsError::OutOfRange {
            name: name.into(),
            value,
            reason: reason.into(),
        };
        if self.sigma_min > self.sigma_max {
            return Err(relation(
                "sigma_min",
                self.sigma_min.format_option(),
                "must be <= sigma_max",
            ));
        }
        if self.mu_min > self.mu_max {
            return Err(relation(
                "mu_min",
                self.mu_min.format_option(),
                "must be <= mu_max",
            ));
        }
        if self.min_hessian_perturbation > self.max_hessian_perturbation {
            return Err(relation(
                "min_hessian_perturbation",
                self.min_hessian_perturbation.format_option(),
                "must be <= max_hessian_perturbation",
            ));
        }
        if self.min_refinement_steps > self.max_refinement_steps {
            return Err(relation(
                "min_refinement_steps",
                self.min_refinement_steps.format_option(),
                "must be <= max_refinement_steps",
            ));
        }
        Ok(())
    }

    /// The threshold of the least-squares multiplier estimate after restoration
    /// (`constr_mult_reset_threshold`, or `constr_mult_init_max` if that is 0).
    pub fn restoration_multiplier_threshold(&self) -> f64 {
        if self.constr_mult_reset_threshold > 0.0 {
            self.constr_mult_reset_threshold
        } else {
            self.constr_mult_init_max
        }
    }
}

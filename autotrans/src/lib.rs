//! # polyfly-autotrans
//!
//! The AutoTrans baseline (Li et al., "AutoTrans: A Complete Planning and
//! Control Framework for Autonomous UAV Payload Transportation", RA-L 2023)
//! written from its math (`../shared/docs/baselines.md` §1; its code has no
//! licence and none of it is copied), in the PolyFly harness:
//!
//! - [`minco`]: the payload trajectory, MINCO with `s = 4` (7th-order pieces,
//!   C⁶), variables the inner waypoints and the virtual times `τ` (GCOPTER's
//!   smooth map to `T > 0`); the banded system and its adjoint;
//! - [`esdf`]: a Euclidean signed distance field on a voxel grid (0.1 m) with
//!   AutoTrans's inflation, trilinear interpolation and its gradient;
//! - [`costs`]: the per-sample penalties (smoothed ℓ1): payload, cable-sample
//!   and quadrotor spheres on the ESDF, speed and acceleration limits, and the
//!   thrust and tilt limits through the full flatness map;
//! - [`lbfgs`]: L-BFGS with the Lewis–Overton line search (our own: argmin has
//!   no Lewis–Overton bisection, see the module);
//! - [`planner`]: [`plan_autotrans`], which starts from the A* path of
//!   `polyfly_planner::guess`, minimises
//!   `J = ∫‖x⁽⁴⁾‖² + ρ_T Σ T_i + Σ_i Σ_j ω_j (T_i/K) [w_obs P_obs + w_f P_f + w_q P_dyn]`
//!   (K = 32 samples per piece, trapezoid weights), and poses the result as a
//!   PolyFly [`polyfly_planner::plan::Plan`] judged by the exact continuous
//!   clearance report with the true boxes and the scene's bounds.
//!
//! ## Differences from the published code (on purpose)
//!
//! - The gradients are correct (the published `∂J/∂T` has a stale variable,
//!   a triple-counted term and a wrong snap basis entry; §1.11). Each term is
//!   checked against central finite differences in `tests/gradients.rs`.
//! - The sphere radii are AutoTrans's (0.12 m payload, 0.18 m quadrotor),
//!   grown to the circumscribed sphere of the scene's box where that is
//!   larger (the PolyFly scenes have payload cubes up to 0.4 m).
//! - The limits are the scene's (the smallest per-axis speed, acceleration
//!   and jerk bound, as Euclidean-norm penalties at `limit_fraction` of it),
//!   plus a jerk penalty and a payload position-box penalty that AutoTrans
//!   does not have: the judge applies the scene's jerk and position bounds.
//! - The sample-spacing variance term (w = 400) is left out.
//! - The front end is PolyFly's grid A* (not AutoTrans's kinodynamic A*),
//!   resampled into pieces of about 0.3 m and slowed down by 1.5 until within
//!   the limits; the ESDF grid is world-fixed (voxel centres at multiples of
//!   the resolution); the penalty targets 95 % of the limits. Success is
//!   decided by PolyFly's judge, not by AutoTrans's ESDF post-check (that one
//!   is reported as [`AutoTransReport::own_check_m`]).
//! - The thrust and tilt use the full flatness map written for dual numbers
//!   ([`costs::thrust_and_axis`]; `polyfly_dynamics::flatness_map` is
//!   `f64`-only); a test checks the two agree to 1e-9.

// Index loops over 3-vectors and coefficient rows read like the maths.
#![allow(clippy::needless_range_loop)]

pub mod costs;
pub mod esdf;
pub mod lbfgs;
pub mod minco;
pub mod planner;

pub use lbfgs::{LbfgsSettings, LbfgsStatus};
pub use planner::{plan_autotrans, AutoTransOptions, AutoTransReport, AutoTransVerdict};

/// Why an AutoTrans run could not be made (a plan that fails the judge is not
/// an error: it is a [`polyfly_planner::plan::Plan`] with a failure status).
#[derive(Debug, thiserror::Error)]
pub enum AutoTransError {
    /// An option out of range.
    #[error("invalid AutoTrans option {option} = {value}")]
    InvalidOption {
        /// The option.
        option: &'static str,
        /// Its value.
        value: f64,
    },
    /// The distance field could not be built (empty box or too many voxels).
    #[error(
        "the ESDF could not be built (position box empty, or more than {} voxels)",
        esdf::MAX_VOXELS
    )]
    Esdf,
    /// The final MINCO could not be built.
    #[error("MINCO: {0}")]
    Minco(#[from] minco::MincoError),
    /// The trajectory is too long to pose.
    #[error("the trajectory lasts {duration_s} s, too long to pose")]
    TooLong {
        /// Its duration, s.
        duration_s: f64,
    },
}

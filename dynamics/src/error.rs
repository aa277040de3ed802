//! The error type of the dynamics crate.

use thiserror::Error;

/// What went wrong in a dynamics computation.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DynamicsError {
    /// A parameter that must be positive and finite is not.
    #[error("robot parameter {what} must be positive and finite, got {value}")]
    InvalidParameter {
        /// Which parameter.
        what: String,
        /// The value given.
        value: f64,
    },
    /// A parameter or setting outside its range (NaN included).
    #[error("{what} = {value}: {expected}")]
    InvalidSetting {
        /// Which parameter or setting.
        what: String,
        /// The value given.
        value: f64,
        /// What it must be.
        expected: String,
    },
    /// A NaN or infinite input.
    #[error("non-finite value in {what}")]
    NonFinite {
        /// Where.
        what: String,
    },
    /// The payload is (near) free fall: `a + g e₃ ≈ 0`, the cable direction is undefined.
    #[error("cable direction undefined: ‖a + g e₃‖ = {norm:e} (free fall or slack cable)")]
    FreeFall {
        /// `‖a + g e₃‖`, m/s².
        norm: f64,
    },
    /// The thrust is (near) horizontal along the yaw-frame y axis, so the
    /// yaw-0 attitude construction is singular.
    #[error("attitude undefined: thrust direction is (anti)parallel to the yaw axis b₂d (‖b₂d × b₃‖ = {norm:e})")]
    AttitudeSingular {
        /// `‖b₂d × b₃‖`.
        norm: f64,
    },
    /// A time step that must be positive is not.
    #[error("{what} must be positive and finite, got {value}")]
    InvalidStep {
        /// Which step.
        what: String,
        /// The value given.
        value: f64,
    },
    /// A trajectory with inconsistent sizes.
    #[error("trajectory has {knots} knots, {inputs} inputs and {steps} steps; expected N+1, N, N")]
    TrajectoryShape {
        /// Number of knot states.
        knots: usize,
        /// Number of jerk inputs.
        inputs: usize,
        /// Number of step durations.
        steps: usize,
    },
    /// A query time outside the trajectory.
    #[error("time {t} s is outside the trajectory [0, {end}] s")]
    TimeOutOfRange {
        /// The query time.
        t: f64,
        /// The trajectory duration.
        end: f64,
    },
    /// The cable tension of the full model went non-positive (slack cable: the
    /// taut-cable model no longer applies).
    #[error("cable went slack at t = {t} s (tension {tension} N)")]
    SlackCable {
        /// Time of the event.
        t: f64,
        /// The tension, N.
        tension: f64,
    },
    /// A geometry error (e.g. a box with a bad size).
    #[error(transparent)]
    Geometry(#[from] polyfly_geometry::GeometryError),
}

//! # polyfly-dynamics
//!
//! The quadrotor with a cable-suspended payload, as PolyFly models it:
//!
//! - [`RobotParams`]: masses, cable length and the three boxes, defaulting to
//!   the paper's platform;
//! - the payload triple integrator with the exact zero-order-hold jerk step
//!   ([`zoh_step`], generic over [`polyfly_ad::Scalar`]) and
//!   continuous-time sampling of a piecewise-constant-jerk trajectory
//!   ([`JerkTrajectory`]);
//! - the quasi-static map of the planner ([`quasi_static()`], module [`mod@quasi_static`]): cable direction,
//!   quadrotor position and yaw-0 attitude, the one body-part type
//!   ([`BodyPart`]: the three boxes of [`true_parts`] and the PolySingle box of
//!   [`single_box`]) and its generic pose;
//! - Sreenath's full flatness map ([`flatness_map`]): cable direction and its
//!   derivatives, quadrotor state, thrust, tilt, attitude, body rates, moments
//!   and tension from the payload derivatives;
//! - the full taut-cable model and a fixed-step RK4 integrator ([`model`]);
//! - Sreenath, Lee and Kumar's geometric controller and the rotor allocation
//!   ([`control`]), and the closed-loop simulation of a plan on the full model
//!   with rotor limits, slack detection and seeded disturbances
//!   ([`simulate_plan`], module [`mod@simulate`]), and the executed clearance
//!   of the flown bodies ([`executed_clearance`]);
//!
//! Units: SI (m, s, kg, N). World frame: right-handed, z up, gravity `−g e₃`.
//! The cable direction `q` is the unit vector from the quadrotor to the payload.
//!
//! ```
//! use polyfly_dynamics::{flatness_map, quasi_static_checked, FlatOutput, RobotParams};
//! let params = RobotParams::default();
//! // Hover: cable straight down, level attitude, thrust (m_Q + m_L) g.
//! let hover = quasi_static_checked(&params, &[0.0; 3], &[0.0; 3]).unwrap();
//! assert_eq!(hover.cable_direction, [0.0, 0.0, -1.0]);
//! // Accelerating along x with some jerk: the full map tilts the thrust.
//! let flat = FlatOutput { acceleration: [2.0, 0.0, 0.0], jerk: [1.0, 0.0, 0.0], ..Default::default() };
//! let s = flatness_map(&params, &flat).unwrap();
//! assert!(s.tilt > 0.1 && s.thrust > params.total_mass() * params.gravity);
//! ```

// Index loops over 3-vectors and small matrices read like the maths.
#![allow(clippy::needless_range_loop)]

pub mod control;
pub mod error;
pub mod executed;
pub mod flatness;
pub mod integrator;
pub mod model;
pub mod params;
pub mod quasi_static;
pub mod simulate;
mod taylor;

pub use control::{
    geometric_control, ControlCommand, ControlGains, FeedForward, RotorAllocation, SaturatedInput,
};
pub use error::DynamicsError;
pub use executed::{executed_clearance, posed_bodies, ExecutedClearance};
pub use flatness::{flatness_map, plan_report, FlatOutput, FlatState};
pub use integrator::{
    zoh_inner_control_points, zoh_jacobian, zoh_step, zoh_weighted_hessian, JerkTrajectory,
    PayloadState, ZohJacobian, ZohWeightedHessian,
};
pub use model::{
    cable_tension, cable_tension_forced, full_dynamics, full_dynamics_forced, rk4_step,
    rk4_step_forced, simulate, ExternalForce, FullInput, FullState,
};
pub use params::{RobotParams, GRAVITY};
pub use quasi_static::{
    cable_direction, orthonormalized, pose_map, quasi_static, quasi_static_checked, single_box,
    true_parts, BodyPart, BodyRotation, PoseMap, QuasiStatic,
};
pub use simulate::{
    simulate_plan, Disturbances, SimulationResult, SimulationSample, SimulationSettings,
    SimulationStatus, TrackingMetrics,
};

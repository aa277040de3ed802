//! The scene file as written: every key optional, vectors of any length, so that the
//! validation in `load.rs` can name the key of each mistake. Unknown keys are refused
//! by serde (`deny_unknown_fields`).

use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawScene {
    pub format: Option<String>,
    pub name: Option<String>,
    pub description: Option<String>,
    pub start: Option<RawPoint>,
    pub goal: Option<RawGoal>,
    pub limits: Option<RawLimits>,
    pub robot: Option<RawRobot>,
    pub planner: Option<RawPlanner>,
    #[serde(default)]
    pub obstacle: Vec<RawObstacle>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPoint {
    pub position: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawGoal {
    pub position: Option<Vec<f64>>,
    pub tolerance: Option<f64>,
}

/// A scalar (same on every axis) or a 3-vector.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub(crate) enum ScalarOrVector {
    Scalar(f64),
    Vector(Vec<f64>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawLimits {
    pub position_min: Option<Vec<f64>>,
    pub position_max: Option<Vec<f64>>,
    pub velocity: Option<ScalarOrVector>,
    pub acceleration: Option<ScalarOrVector>,
    pub jerk: Option<ScalarOrVector>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobot {
    pub quad_mass: Option<f64>,
    pub payload_mass: Option<f64>,
    pub cable_length: Option<f64>,
    pub quad_half_extents: Option<Vec<f64>>,
    pub payload_half_extents: Option<Vec<f64>>,
    pub cable_half_width: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPlanner {
    pub knots: Option<i64>,
    pub time_weight: Option<f64>,
    pub input_smoothness_weight: Option<f64>,
    pub guess_weight: Option<f64>,
    pub dt_change_weight: Option<f64>,
    pub dt_max_change: Option<f64>,
    pub margin: Option<f64>,
    pub dt_min: Option<f64>,
    pub dt_max: Option<f64>,
    pub safety: Option<String>,
    pub guess: Option<RawGuess>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawGuess {
    pub method: Option<String>,
    pub resolution: Option<f64>,
    pub clearance: Option<f64>,
    pub waypoints: Option<Vec<Vec<f64>>>,
    pub velocity_init: Option<String>,
    pub initial_dt: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawObstacle {
    pub name: Option<String>,
    pub center: Option<Vec<f64>>,
    pub size: Option<Vec<f64>>,
    pub rotation_rpy_deg: Option<Vec<f64>>,
    pub a: Option<Vec<Vec<f64>>>,
    pub b: Option<Vec<f64>>,
}

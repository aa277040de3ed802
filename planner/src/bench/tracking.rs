//! `bench --simulate`: each successful plan flown in closed loop on the full
//! quadrotor–cable–payload model (`polyfly_dynamics::simulate_plan`, the simulator of
//! `polyfly simulate`), and the tracking columns of a row.

use polyfly_dynamics::{
    executed_clearance, simulate_plan, JerkTrajectory, SimulationSettings, SimulationStatus,
    TrackingMetrics,
};

use crate::plan::Plan;
use crate::scene::Scene;

use super::record::RunRecord;
use super::table::mean;

/// What the closed-loop flight of one plan measured (the numbers of `simulate --json`).
#[derive(Debug, Clone, PartialEq)]
pub struct Tracking {
    /// How the flight ended.
    pub status: SimulationStatus,
    /// Time flown, s (the plan's T unless the flight ended early).
    pub flown_s: f64,
    /// Errors, tension, saturation, rotor thrusts.
    pub metrics: TrackingMetrics,
    /// Smallest exact signed distance of the flown true bodies to the obstacles, m
    /// (`+∞` without obstacles).
    pub executed_clearance_m: f64,
    /// The plan's margin, m (the executed clearance's target is `margin − 2 cm`).
    pub margin_m: f64,
}

/// The plan as a piecewise-constant-jerk trajectory (knots `[p, v, a]`, jerks, steps).
pub fn jerk_trajectory(plan: &Plan) -> Result<JerkTrajectory, String> {
    let n = plan.payload_position.len();
    if plan.payload_velocity.len() != n || plan.payload_acceleration.len() != n {
        return Err(format!(
            "the plan has {n} positions, {} velocities and {} accelerations",
            plan.payload_velocity.len(),
            plan.payload_acceleration.len()
        ));
    }
    let knots = (0..n)
        .map(|k| {
            let mut x = [0.0; 9];
            x[..3].copy_from_slice(&plan.payload_position[k]);
            x[3..6].copy_from_slice(&plan.payload_velocity[k]);
            x[6..].copy_from_slice(&plan.payload_acceleration[k]);
            x
        })
        .collect();
    JerkTrajectory::new(knots, plan.jerk.clone(), plan.dt.clone()).map_err(|e| e.to_string())
}

/// Flies `plan` in `scene` (its robot, its obstacles) with `settings` and measures
/// the tracking and the executed clearance; an error (a malformed plan, an invalid
/// setting) is a message, the flight's own outcome (slack, divergence, saturation) is
/// in [`Tracking::status`].
pub fn fly(scene: &Scene, plan: &Plan, settings: &SimulationSettings) -> Result<Tracking, String> {
    let params = scene.robot.params();
    let trajectory = jerk_trajectory(plan)?;
    let result = simulate_plan(&params, &trajectory, settings).map_err(|e| e.to_string())?;
    let mut obstacles = Vec::with_capacity(scene.obstacles.len());
    for o in &scene.obstacles {
        obstacles.push((
            o.name.clone(),
            o.polytope()
                .map_err(|e| format!("obstacle `{}`: {e}", o.name))?,
        ));
    }
    let clearance = executed_clearance(&params, &result, &obstacles);
    Ok(Tracking {
        status: result.status,
        flown_s: result.flown_s,
        metrics: result.metrics,
        executed_clearance_m: clearance.min_m,
        margin_m: plan.margin_m,
    })
}

/// The statuses of the tracking columns, in the order they are counted.
pub const SIMULATION_STATUSES: [SimulationStatus; 4] = [
    SimulationStatus::Tracked,
    SimulationStatus::Saturated,
    SimulationStatus::SlackCable,
    SimulationStatus::Diverged,
];

/// The tracking columns of a row: over the runs that were flown (the successes).
#[derive(Debug, Clone, PartialEq)]
pub struct TrackingAggregate {
    /// Runs flown (the successes of the row).
    pub flown: usize,
    /// Per status of [`SIMULATION_STATUSES`], how many flights ended so.
    pub status_counts: [usize; 4],
    /// Flights that could not be simulated (an error message instead).
    pub errors: usize,
    /// Mean over the flights of the mean payload error, m.
    pub payload_error_mean_m: Option<f64>,
    /// Largest payload error of all flights, m.
    pub payload_error_max_m: Option<f64>,
    /// Mean over the flights of the mean quadrotor error, m.
    pub quad_error_mean_m: Option<f64>,
    /// Mean over the flights of the per-axis mean payload error (x, y, z), m.
    pub payload_error_axis_mean_m: Option<[f64; 3]>,
    /// Mean over the flights of the per-axis mean quadrotor error (x, y, z), m.
    pub quad_error_axis_mean_m: Option<[f64; 3]>,
    /// Smallest cable tension of all flights, N.
    pub min_cable_tension_n: Option<f64>,
    /// Mean over the flights of the share of time a rotor was at a limit.
    pub saturated_fraction: Option<f64>,
    /// Smallest executed clearance of all flights, m (`None` also without obstacles).
    pub executed_clearance_m: Option<f64>,
}

impl TrackingAggregate {
    /// The aggregate of the runs that were flown (`None` when none was: without
    /// `--simulate`, or a row without success).
    pub fn of(runs: &[RunRecord]) -> Option<Self> {
        let attempts: Vec<&Result<Tracking, String>> =
            runs.iter().filter_map(|r| r.tracking.as_ref()).collect();
        if attempts.is_empty() {
            return None;
        }
        let flown: Vec<&Tracking> = attempts.iter().filter_map(|t| t.as_ref().ok()).collect();
        let mut status_counts = [0; 4];
        for t in &flown {
            if let Some(i) = SIMULATION_STATUSES.iter().position(|s| *s == t.status) {
                status_counts[i] += 1;
            }
        }
        let finite = |x: f64| x.is_finite().then_some(x);
        let min = |f: &dyn Fn(&Tracking) -> f64| {
            flown.iter().filter_map(|t| finite(f(t))).reduce(f64::min)
        };
        let max = |f: &dyn Fn(&Tracking) -> f64| {
            flown.iter().filter_map(|t| finite(f(t))).reduce(f64::max)
        };
        let avg = |f: &dyn Fn(&Tracking) -> f64| mean(flown.iter().map(|t| f(t)));
        let axes = |f: &dyn Fn(&Tracking) -> [f64; 3]| {
            let v: Vec<Option<f64>> = (0..3).map(|k| avg(&|t| f(t)[k])).collect();
            match (v[0], v[1], v[2]) {
                (Some(x), Some(y), Some(z)) => Some([x, y, z]),
                _ => None,
            }
        };
        Some(TrackingAggregate {
            flown: attempts.len(),
            status_counts,
            errors: attempts.len() - flown.len(),
            payload_error_mean_m: avg(&|t| t.metrics.payload_error_mean_m),
            payload_error_max_m: max(&|t| t.metrics.payload_error_max_m),
            quad_error_mean_m: avg(&|t| t.metrics.quad_error_mean_m),
            payload_error_axis_mean_m: axes(&|t| t.metrics.payload_error_axis_mean_m),
            quad_error_axis_mean_m: axes(&|t| t.metrics.quad_error_axis_mean_m),
            min_cable_tension_n: min(&|t| t.metrics.min_cable_tension_n),
            saturated_fraction: avg(&|t| t.metrics.saturated_fraction),
            executed_clearance_m: min(&|t| t.executed_clearance_m),
        })
    }

    /// Flights that ended `tracked`.
    pub fn tracked(&self) -> usize {
        self.status_counts[0]
    }

    /// The status column: the one status of every flight (`tracked`, `saturated`,
    /// ...), or the counts `tracked 3/5, saturated 2/5` (and `error k/n`).
    pub fn status_label(&self) -> String {
        let n = self.flown;
        let mut parts: Vec<(&str, usize)> = SIMULATION_STATUSES
            .iter()
            .zip(self.status_counts)
            .filter(|(_, k)| *k > 0)
            .map(|(s, k)| (s.as_str(), k))
            .collect();
        if self.errors > 0 {
            parts.push(("error", self.errors));
        }
        match parts.as_slice() {
            [(name, k)] if *k == n => name.to_string(),
            _ => parts
                .iter()
                .map(|(name, k)| format!("{name} {k}/{n}"))
                .collect::<Vec<_>>()
                .join(", "),
        }
    }
}

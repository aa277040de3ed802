//! Writers of a plan: the one-line `plan --json` summary, `trajectory.json` (the keys
//! of `docs/cli.md`, knot order, SI units, world frame) and `trajectory.csv` (the
//! trajectory sampled uniformly in time with the exact piecewise-constant-jerk
//! interpolation between the knots).

use std::fs;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::plan::{quaternion_wxyz, Plan};
use crate::scene::{Scene, Vec3};
use polyfly_dynamics::{pose_map, GRAVITY};

/// Largest spacing of the CSV samples, s (100 Hz); the actual spacing is
/// `T / ceil(T / CSV_MAX_SPACING_S)` so that both ends are sampled.
pub const CSV_MAX_SPACING_S: f64 = 0.01;

/// Why the outputs could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file or the directory could not be written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The CSV writer failed.
    #[error("{}: {source}", path.display())]
    Csv {
        /// The path.
        path: PathBuf,
        /// The CSV error.
        #[source]
        source: csv::Error,
    },
    /// The JSON serialiser failed.
    #[error("{}: {source}", path.display())]
    Json {
        /// The path.
        path: PathBuf,
        /// The JSON error.
        #[source]
        source: serde_json::Error,
    },
}

/// The `plan --json` object (`docs/cli.md`).
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct PlanSummary {
    /// Scene name.
    pub scene: String,
    /// Robot model (`polyfly`, `single`, `agnostic`).
    pub model: String,
    /// Status (`solved`, `acceptable`, `max_iterations`, ...).
    pub status: String,
    /// T = Σ dt_k, s.
    pub duration_s: f64,
    /// Length of the polyline through the N + 1 payload knots, m.
    pub path_length_m: f64,
    /// Interior-point iterations.
    pub iterations: usize,
    /// Wall time of the whole plan call (initial guess, warm start, every solve
    /// and the clearance report), s. Kept under this name for compatibility: it is
    /// `total_time_s`; the NLP solves alone are `solver_time_s`.
    pub solve_time_s: f64,
    /// Wall time of the NLP solves alone (all safety rounds), s.
    pub solver_time_s: f64,
    /// Wall time of the whole plan call, s (= `solve_time_s`).
    pub total_time_s: f64,
    /// Wall time of the initial guess (A* and the time allocation), s.
    pub guess_time_s: f64,
    /// Wall time of the dual warm starts (the SOCPs of every new collision block,
    /// all rounds), s.
    pub warm_start_time_s: f64,
    /// `continuous` (the margin certified over the whole motion) or `knots`.
    pub safety: String,
    /// Solves run (1 + the re-solves that added rows inside steps).
    pub safety_rounds: usize,
    /// Final objective.
    pub objective: f64,
    /// Smallest exact distance of any robot part to any obstacle at the knots, m.
    pub min_clearance_knots_m: f64,
    /// The same over the continuous trajectory (sampled and refined), m.
    pub min_clearance_continuous_m: f64,
    /// A proven lower bound of the smallest signed distance of any part to any
    /// obstacle over the whole motion, m.
    pub certified_clearance_m: f64,
    /// `certified_clearance_m > 0` (decided by the certificate).
    pub collision_free: bool,
    /// `certified_clearance_m ≥ margin − 1 mm`: the margin holds along the whole motion.
    pub margin_certified: bool,
    /// Largest violation of the position and velocity bounds between the knots, in
    /// the bounds' units.
    pub continuous_bound_violation: f64,
    /// KKT factorizations of all solves (`null` when the solver does not report them).
    pub factorizations: Option<usize>,
    /// Solver time in the NLP callbacks (function and derivative evaluations), s.
    pub evaluation_s: f64,
    /// Solver time in linear algebra, s (`null` when the solver does not report it).
    pub linear_algebra_s: Option<f64>,
}

/// The tolerance (m) of `margin_certified`: certified clearance ≥ margin − this.
pub const MARGIN_CERTIFIED_TOLERANCE: f64 = 1e-3;

impl PlanSummary {
    /// The summary of a plan.
    pub fn of(plan: &Plan) -> Self {
        PlanSummary {
            scene: plan.scene.clone(),
            model: plan.model.name().to_string(),
            status: plan.status.as_str().to_string(),
            duration_s: plan.duration_s,
            path_length_m: plan.path_length_m,
            iterations: plan.stats.iterations,
            solve_time_s: plan.stats.total_time_s,
            solver_time_s: plan.stats.solve_time_s,
            total_time_s: plan.stats.total_time_s,
            guess_time_s: plan.stats.guess_time_s,
            warm_start_time_s: plan.stats.warm_start_time_s,
            safety: plan.safety.as_str().to_string(),
            safety_rounds: plan.stats.safety_rounds,
            objective: plan.objective,
            min_clearance_knots_m: plan.clearance.min_knots_m,
            min_clearance_continuous_m: plan.clearance.min_continuous_m,
            certified_clearance_m: plan.clearance.certified_m,
            collision_free: plan.clearance.collision_free(),
            margin_certified: plan.clearance.certified_m
                >= plan.margin_m - MARGIN_CERTIFIED_TOLERANCE,
            continuous_bound_violation: plan.feasibility.continuous_bound_violation,
            factorizations: plan.stats.factorizations,
            evaluation_s: plan.stats.function_eval_time_s,
            linear_algebra_s: plan.stats.linear_algebra_time_s,
        }
    }

    /// The summary as one line of JSON (non-finite numbers as `null`).
    pub fn to_json_line(&self) -> String {
        serde_json::to_string(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }
}

/// One (part, obstacle) line of the clearance report in `trajectory.json`.
#[derive(Debug, Clone, Serialize)]
pub struct ClearanceEntry {
    /// Robot part.
    pub part: String,
    /// Obstacle name.
    pub obstacle: String,
    /// Smallest exact distance at the knots, m.
    pub knots_m: f64,
    /// Smallest exact distance over the continuous trajectory, m.
    pub continuous_m: f64,
    /// When the continuous minimum occurs, s.
    pub time_s: f64,
    /// Proven lower bound over the whole motion, m.
    pub certified_m: f64,
}

/// `trajectory.json`: the keys of `docs/cli.md`, then the summary and the clearance
/// report.
#[derive(Debug, Clone, Serialize)]
pub struct TrajectoryFile {
    /// Scene name.
    pub scene: String,
    /// Robot model.
    pub model: String,
    /// Status.
    pub status: String,
    /// Interval lengths (N), s.
    pub dt: Vec<f64>,
    /// Knot times (N + 1), `t[0] = 0`, s.
    pub t: Vec<f64>,
    /// Payload positions (N + 1), m.
    pub payload_position: Vec<Vec3>,
    /// Payload velocities (N + 1), m/s.
    pub payload_velocity: Vec<Vec3>,
    /// Payload accelerations (N + 1), m/s².
    pub payload_acceleration: Vec<Vec3>,
    /// Jerk per interval (N), m/s³.
    pub jerk: Vec<Vec3>,
    /// Unit cable direction quadrotor → payload (N + 1).
    pub cable_direction: Vec<Vec3>,
    /// Centre of the quadrotor box (N + 1), m.
    pub quad_position: Vec<Vec3>,
    /// Quadrotor attitude (N + 1), unit quaternion (w, x, y, z).
    pub quad_attitude_wxyz: Vec<[f64; 4]>,
    /// T = Σ dt, s.
    pub duration_s: f64,
    /// Polyline length through the payload knots, m.
    pub path_length_m: f64,
    /// Final objective.
    pub objective: f64,
    /// Interior-point iterations.
    pub iterations: usize,
    /// Wall time of the plan call, s.
    pub solve_time_s: f64,
    /// Smallest knot clearance, m.
    pub min_clearance_knots_m: f64,
    /// Smallest continuous clearance, m.
    pub min_clearance_continuous_m: f64,
    /// The certificate: a proven lower bound over the whole motion, m.
    pub certified_clearance_m: f64,
    /// `certified_clearance_m > 0`.
    pub collision_free: bool,
    /// Per (part, obstacle) clearances.
    pub clearance: Vec<ClearanceEntry>,
    /// The initial-guess positions (N + 1), m.
    pub guess_position: Vec<Vec3>,
    /// The scene file planned, absolute when it could be resolved (for `polyfly render`).
    pub scene_file: Option<String>,
}

impl TrajectoryFile {
    /// The file contents of a plan of the scene in `scene_file` (if known).
    pub fn of(plan: &Plan, scene_file: Option<&Path>) -> Self {
        let s = PlanSummary::of(plan);
        TrajectoryFile {
            scene: s.scene,
            model: s.model,
            status: s.status,
            dt: plan.dt.clone(),
            t: plan.t.clone(),
            payload_position: plan.payload_position.clone(),
            payload_velocity: plan.payload_velocity.clone(),
            payload_acceleration: plan.payload_acceleration.clone(),
            jerk: plan.jerk.clone(),
            cable_direction: plan.cable_direction.clone(),
            quad_position: plan.quad_position.clone(),
            quad_attitude_wxyz: plan.quad_attitude_wxyz.clone(),
            duration_s: s.duration_s,
            path_length_m: s.path_length_m,
            objective: s.objective,
            iterations: s.iterations,
            solve_time_s: s.solve_time_s,
            min_clearance_knots_m: s.min_clearance_knots_m,
            min_clearance_continuous_m: s.min_clearance_continuous_m,
            certified_clearance_m: s.certified_clearance_m,
            collision_free: s.collision_free,
            clearance: plan
                .clearance
                .pairs
                .iter()
                .map(|p| ClearanceEntry {
                    part: p.part.clone(),
                    obstacle: p.obstacle.clone(),
                    knots_m: p.knots_m,
                    continuous_m: p.continuous_m,
                    time_s: p.time_s,
                    certified_m: p.certified_m,
                })
                .collect(),
            guess_position: plan.guess_positions.clone(),
            scene_file: scene_file.map(|p| {
                std::fs::canonicalize(p)
                    .unwrap_or_else(|_| p.to_path_buf())
                    .to_string_lossy()
                    .into_owned()
            }),
        }
    }
}

/// One row of `trajectory.csv`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Payload position, m.
    pub position: Vec3,
    /// Payload velocity, m/s.
    pub velocity: Vec3,
    /// Payload acceleration, m/s².
    pub acceleration: Vec3,
    /// Jerk of the interval containing `t`, m/s³.
    pub jerk: Vec3,
    /// Unit cable direction quadrotor → payload.
    pub cable_direction: Vec3,
    /// Centre of the quadrotor box, m.
    pub quad_position: Vec3,
    /// Quadrotor attitude (w, x, y, z).
    pub quad_attitude_wxyz: [f64; 4],
}

/// The CSV header, `t` first.
pub const CSV_HEADER: [&str; 23] = [
    "t", "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az", "jx", "jy", "jz", "cable_x", "cable_y",
    "cable_z", "quad_x", "quad_y", "quad_z", "quad_qw", "quad_qx", "quad_qy", "quad_qz",
];

/// The state at time `t` of the ZOH-jerk trajectory through the knots:
/// p + vτ + aτ²/2 + uτ³/6, v + aτ + uτ²/2, a + uτ within the interval of `t`
/// (clamped to [0, T]). `t` are the knot times.
pub fn state_at(plan: &Plan, t: f64) -> (Vec3, Vec3, Vec3, Vec3) {
    let n = plan.dt.len();
    if n == 0 {
        let p = plan.payload_position.first().copied().unwrap_or([0.0; 3]);
        return (p, [0.0; 3], [0.0; 3], [0.0; 3]);
    }
    let t = t.clamp(0.0, plan.t[n]);
    // The interval i with t_i <= t (the last interval holds t = T).
    let i = match plan.t[..n].partition_point(|&ti| ti <= t) {
        0 => 0,
        k => k - 1,
    };
    let tau = t - plan.t[i];
    let (p, v, a, u) = (
        plan.payload_position[i],
        plan.payload_velocity[i],
        plan.payload_acceleration[i],
        plan.jerk[i],
    );
    let p_t = [0, 1, 2].map(|k| p[k] + tau * (v[k] + tau * (a[k] / 2.0 + tau * u[k] / 6.0)));
    let v_t = [0, 1, 2].map(|k| v[k] + tau * (a[k] + tau * u[k] / 2.0));
    let a_t = [0, 1, 2].map(|k| a[k] + tau * u[k]);
    (p_t, v_t, a_t, u)
}

/// The trajectory sampled uniformly in time from 0 to T, both ends included, at a
/// spacing of at most `max_spacing_s`.
pub fn uniform_samples(plan: &Plan, scene: &Scene, max_spacing_s: f64) -> Vec<Sample> {
    let total = plan.t.last().copied().unwrap_or(0.0);
    let count = if total > 0.0 && max_spacing_s > 0.0 {
        (total / max_spacing_s).ceil().max(1.0) as usize
    } else {
        0
    };
    let offset = scene.robot.cable_length + scene.robot.quad_half_extents[2];
    (0..=count)
        .map(|k| {
            let t = if k == count {
                total
            } else {
                total * k as f64 / count as f64
            };
            let (p, v, a, u) = state_at(plan, t);
            let map = pose_map(&a, GRAVITY);
            let q = map.q;
            Sample {
                t,
                position: p,
                velocity: v,
                acceleration: a,
                jerk: u,
                cable_direction: q,
                quad_position: [0, 1, 2].map(|k| p[k] - offset * q[k]),
                quad_attitude_wxyz: quaternion_wxyz(&map.quad),
            }
        })
        .collect()
}

/// The paths written by [`write_outputs`].
#[derive(Debug, Clone)]
pub struct OutputFiles {
    /// `DIR/trajectory.json`.
    pub json: PathBuf,
    /// `DIR/trajectory.csv`.
    pub csv: PathBuf,
}

/// Writes `trajectory.json` and `trajectory.csv` into `dir` (created if missing);
/// `scene_file` is recorded in the JSON.
pub fn write_outputs(
    plan: &Plan,
    scene: &Scene,
    scene_file: Option<&Path>,
    dir: &Path,
) -> Result<OutputFiles, OutputError> {
    fs::create_dir_all(dir).map_err(|source| OutputError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let json = dir.join("trajectory.json");
    let text =
        serde_json::to_string_pretty(&TrajectoryFile::of(plan, scene_file)).map_err(|source| {
            OutputError::Json {
                path: json.clone(),
                source,
            }
        })?;
    fs::write(&json, text + "\n").map_err(|source| OutputError::Io {
        path: json.clone(),
        source,
    })?;
    let csv_path = dir.join("trajectory.csv");
    write_csv(&csv_path, &uniform_samples(plan, scene, CSV_MAX_SPACING_S))?;
    Ok(OutputFiles {
        json,
        csv: csv_path,
    })
}

/// A CSV number: the shortest text that reads back to the same f64 (exponent form for
/// tiny and huge magnitudes).
fn number(x: f64) -> String {
    format!("{x:?}")
}

/// Writes samples as CSV with [`CSV_HEADER`].
pub fn write_csv(path: &Path, samples: &[Sample]) -> Result<(), OutputError> {
    let err = |source| OutputError::Csv {
        path: path.to_path_buf(),
        source,
    };
    let mut w = csv::Writer::from_path(path).map_err(err)?;
    w.write_record(CSV_HEADER).map_err(err)?;
    for s in samples {
        let mut row: Vec<String> = Vec::with_capacity(CSV_HEADER.len());
        row.push(number(s.t));
        for v in [
            s.position,
            s.velocity,
            s.acceleration,
            s.jerk,
            s.cable_direction,
            s.quad_position,
        ] {
            row.extend(v.iter().map(|x| number(*x)));
        }
        row.extend(s.quad_attitude_wxyz.iter().map(|x| number(*x)));
        w.write_record(&row).map_err(err)?;
    }
    w.flush().map_err(|source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    })
}

//! What the pictures are drawn from: the trajectory (the keys of `trajectory.json`),
//! the scene's obstacles and robot, and optionally the solver's iteration history.

use std::path::{Path, PathBuf};

use polyfly_dynamics::RobotParams;
use polyfly_geometry::Polytope;
use polyfly_planner::plan::Plan;
use polyfly_planner::scene::Scene;
use polyfly_solver::IterationRecord;
use serde::Deserialize;

use crate::error::VizError;

/// The planned trajectory, with the `trajectory.json` keys of `docs/cli.md` (other keys
/// of the file are ignored). Arrays in knot order: N + 1 knots, N intervals; SI units,
/// world frame.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Trajectory {
    /// Scene name.
    pub scene: String,
    /// Robot model of the plan (`polyfly`, `single`, `agnostic`).
    pub model: String,
    /// Solver status (`solved`, `max_iterations`, ...).
    pub status: String,
    /// Interval lengths (N), s.
    pub dt: Vec<f64>,
    /// Knot times (N + 1), `t[0] = 0`, s.
    pub t: Vec<f64>,
    /// Payload centre (N + 1), m.
    pub payload_position: Vec<[f64; 3]>,
    /// Payload velocity (N + 1), m/s.
    pub payload_velocity: Vec<[f64; 3]>,
    /// Payload acceleration (N + 1), m/s².
    pub payload_acceleration: Vec<[f64; 3]>,
    /// Jerk, constant on each interval (N), m/s³.
    pub jerk: Vec<[f64; 3]>,
    /// Unit cable direction, quadrotor → payload (N + 1).
    pub cable_direction: Vec<[f64; 3]>,
    /// Centre of the quadrotor box (N + 1), m.
    pub quad_position: Vec<[f64; 3]>,
    /// Quadrotor attitude, body → world, unit quaternion (w, x, y, z) (N + 1).
    pub quad_attitude_wxyz: Vec<[f64; 4]>,
    /// The initial-guess payload positions (N + 1), m, when the file has them.
    #[serde(default)]
    pub guess_position: Option<Vec<[f64; 3]>>,
    /// The scene file the plan was made for, when the file names it (optional key
    /// `scene_file`; used by [`VizInput::from_trajectory_file`]).
    #[serde(default)]
    pub scene_file: Option<PathBuf>,
}

impl Trajectory {
    /// Parses the text of a `trajectory.json`; `file` names it in errors.
    pub fn from_json_str(text: &str, file: &Path) -> Result<Self, VizError> {
        serde_json::from_str(text).map_err(|source| VizError::TrajectoryJson {
            path: file.to_path_buf(),
            source,
        })
    }

    /// Reads and parses a `trajectory.json`.
    pub fn read(path: &Path) -> Result<Self, VizError> {
        let text = std::fs::read_to_string(path).map_err(|source| VizError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_json_str(&text, path)
    }

    /// The trajectory of a plan.
    pub fn from_plan(plan: &Plan) -> Self {
        Trajectory {
            scene: plan.scene.clone(),
            model: plan.model.name().to_string(),
            status: plan.status.as_str().to_string(),
            dt: plan.dt.clone(),
            t: plan.t.clone(),
            payload_position: plan.payload_position.clone(),
            payload_velocity: plan.payload_velocity.clone(),
            payload_acceleration: plan.payload_acceleration.clone(),
            jerk: plan.jerk.clone(),
            cable_direction: plan.cable_direction.clone(),
            quad_position: plan.quad_position.clone(),
            quad_attitude_wxyz: plan.quad_attitude_wxyz.clone(),
            guess_position: Some(plan.guess_positions.clone()),
            scene_file: None,
        }
    }

    /// Number of intervals N.
    pub fn intervals(&self) -> usize {
        self.dt.len()
    }

    /// Flight time T = t_N, s.
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    /// The payload state `[p, v, a]` at knot `k` (k ≤ N).
    pub fn knot_state(&self, k: usize) -> [f64; 9] {
        let mut x = [0.0; 9];
        x[..3].copy_from_slice(&self.payload_position[k]);
        x[3..6].copy_from_slice(&self.payload_velocity[k]);
        x[6..].copy_from_slice(&self.payload_acceleration[k]);
        x
    }

    /// The jerk that acts just after knot `k` (the last interval's for k = N), m/s³.
    pub fn jerk_after(&self, k: usize) -> [f64; 3] {
        self.jerk[k.min(self.jerk.len() - 1)]
    }

    /// Checks the shapes (N ≥ 1; N + 1 knots, N intervals), that every number is
    /// finite, every `dt` positive, the knot times start at 0 and follow the `dt`.
    pub fn validate(&self) -> Result<(), VizError> {
        let n = self.dt.len();
        let bad = |what: String| Err(VizError::BadTrajectory { what });
        if n == 0 {
            return bad("`dt` is empty: a trajectory needs at least one interval".into());
        }
        let knot_lengths = [
            ("t", self.t.len()),
            ("payload_position", self.payload_position.len()),
            ("payload_velocity", self.payload_velocity.len()),
            ("payload_acceleration", self.payload_acceleration.len()),
            ("cable_direction", self.cable_direction.len()),
            ("quad_position", self.quad_position.len()),
            ("quad_attitude_wxyz", self.quad_attitude_wxyz.len()),
        ];
        for (key, len) in knot_lengths {
            if len != n + 1 {
                return bad(format!(
                    "`{key}` has {len} entries, expected N + 1 = {} (N = {n} from `dt`)",
                    n + 1
                ));
            }
        }
        if self.jerk.len() != n {
            return bad(format!(
                "`jerk` has {} entries, expected N = {n}",
                self.jerk.len()
            ));
        }
        if let Some(g) = &self.guess_position {
            if g.len() != n + 1 {
                return bad(format!(
                    "`guess_position` has {} entries, expected N + 1 = {}",
                    g.len(),
                    n + 1
                ));
            }
        }
        let vectors = [
            ("payload_position", &self.payload_position),
            ("payload_velocity", &self.payload_velocity),
            ("payload_acceleration", &self.payload_acceleration),
            ("jerk", &self.jerk),
            ("cable_direction", &self.cable_direction),
            ("quad_position", &self.quad_position),
        ];
        for (key, rows) in vectors {
            if let Some(k) = rows.iter().position(|r| r.iter().any(|x| !x.is_finite())) {
                return bad(format!("`{key}`[{k}] = {:?} is not finite", rows[k]));
            }
        }
        for (k, q) in self.quad_attitude_wxyz.iter().enumerate() {
            let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
            if !(norm.is_finite() && (norm - 1.0).abs() < 1e-3) {
                return bad(format!(
                    "`quad_attitude_wxyz`[{k}] = {q:?} is not a unit quaternion (norm {norm})"
                ));
            }
        }
        for (k, &h) in self.dt.iter().enumerate() {
            if !(h.is_finite() && h > 0.0) {
                return bad(format!("`dt`[{k}] = {h} is not a positive number"));
            }
        }
        if self.t[0] != 0.0 {
            return bad(format!("`t`[0] = {} but must be 0", self.t[0]));
        }
        for k in 0..n {
            let expected = self.t[k] + self.dt[k];
            let tol = 1e-9 * (1.0 + expected.abs());
            let gap = (self.t[k + 1] - expected).abs();
            if gap.is_nan() || gap > tol {
                return bad(format!(
                    "`t`[{}] = {} but t[{k}] + dt[{k}] = {expected}",
                    k + 1,
                    self.t[k + 1]
                ));
            }
        }
        Ok(())
    }
}

/// One obstacle, `{y : A y ≤ b}` in the world frame, m.
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleShape {
    /// The obstacle's name (shown in the viewer).
    pub name: String,
    /// Rows of A.
    pub a: Vec<[f64; 3]>,
    /// Right-hand sides b, m.
    pub b: Vec<f64>,
}

impl ObstacleShape {
    /// The obstacle as a validated polytope (vertices enumerated), or why not.
    pub fn polytope(&self) -> Result<Polytope, VizError> {
        Polytope::new(&self.a, &self.b).map_err(|source| VizError::BadObstacle {
            name: self.name.clone(),
            source,
        })
    }
}

/// One solver iteration, the columns the convergence plot shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvergenceRecord {
    /// Iteration number.
    pub iteration: usize,
    /// Primal infeasibility (constraint violation, ∞-norm).
    pub inf_pr: f64,
    /// Dual infeasibility (∞-norm).
    pub inf_du: f64,
    /// Barrier parameter μ.
    pub mu: f64,
}

impl From<&IterationRecord> for ConvergenceRecord {
    fn from(r: &IterationRecord) -> Self {
        ConvergenceRecord {
            iteration: r.iter,
            inf_pr: r.inf_pr,
            inf_du: r.inf_du,
            mu: r.mu,
        }
    }
}

/// A flown path to show beside the plan in the 3-D viewer: the simulated payload and
/// quadrotor positions over time (`polyfly simulate`'s `flown.json`, or the samples of
/// a simulation).
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct FlownPath {
    /// Times, s (increasing).
    pub t: Vec<f64>,
    /// The flown payload positions, m.
    pub payload_position: Vec<[f64; 3]>,
    /// The flown quadrotor positions, m.
    pub quad_position: Vec<[f64; 3]>,
}

impl FlownPath {
    /// Reads the keys `t`, `payload_position` and `quad_position` of a `flown.json`
    /// (written by `polyfly simulate --out`) and checks them.
    pub fn read(path: &Path) -> Result<Self, VizError> {
        let text = std::fs::read_to_string(path).map_err(|source| VizError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let flown: FlownPath =
            serde_json::from_str(&text).map_err(|source| VizError::TrajectoryJson {
                path: path.to_path_buf(),
                source,
            })?;
        flown.validate()?;
        Ok(flown)
    }

    /// Checks the shapes (at least one sample, the same length everywhere) and that
    /// every number is finite.
    pub fn validate(&self) -> Result<(), VizError> {
        let bad = |what: String| Err(VizError::BadTrajectory { what });
        let n = self.t.len();
        if n == 0 {
            return bad("flown path: no sample".into());
        }
        if self.payload_position.len() != n || self.quad_position.len() != n {
            return bad(format!(
                "flown path: {n} times, {} payload and {} quadrotor positions",
                self.payload_position.len(),
                self.quad_position.len()
            ));
        }
        let finite = self.t.iter().all(|x| x.is_finite())
            && self
                .payload_position
                .iter()
                .chain(&self.quad_position)
                .all(|p| p.iter().all(|x| x.is_finite()));
        if !finite {
            return bad("flown path: a number is not finite".into());
        }
        Ok(())
    }
}

/// Everything the pictures, the viewer and the export are drawn from.
#[derive(Debug, Clone, PartialEq)]
pub struct VizInput {
    /// The trajectory.
    pub trajectory: Trajectory,
    /// The obstacles.
    pub obstacles: Vec<ObstacleShape>,
    /// The robot: masses, cable length, box half sizes, gravity.
    pub robot: RobotParams,
    /// The solver's per-iteration history, when known.
    pub history: Option<Vec<ConvergenceRecord>>,
    /// The boxes are drawn at every `box_every`-th knot in the SVG views (and always at
    /// the last knot); 0 picks about 12 poses.
    pub box_every: usize,
    /// A flown path the 3-D viewer shows beside the plan (`None`: the plan only).
    pub flown: Option<FlownPath>,
}

impl VizInput {
    /// The input for `trajectory` flown in `scene` (obstacles and robot from the scene),
    /// without a history.
    pub fn new(trajectory: Trajectory, scene: &Scene) -> Self {
        VizInput {
            trajectory,
            obstacles: scene
                .obstacles
                .iter()
                .map(|o| ObstacleShape {
                    name: o.name.clone(),
                    a: o.a.clone(),
                    b: o.b.clone(),
                })
                .collect(),
            robot: scene.robot.params(),
            history: None,
            box_every: 0,
            flown: None,
        }
    }

    /// The same input with a flown path for the 3-D viewer.
    pub fn with_flown(mut self, flown: FlownPath) -> Self {
        self.flown = Some(flown);
        self
    }

    /// The input of a plan in its scene.
    pub fn from_plan(plan: &Plan, scene: &Scene) -> Self {
        Self::new(Trajectory::from_plan(plan), scene)
    }

    /// The input from a saved `trajectory.json` and the scene file it was planned in.
    pub fn from_files(trajectory_json: &Path, scene_file: &Path) -> Result<Self, VizError> {
        let trajectory = Trajectory::read(trajectory_json)?;
        let scene = polyfly_planner::scene::load_scene(scene_file)?;
        Ok(Self::new(trajectory, &scene))
    }

    /// The input from a saved `trajectory.json` alone or with a scene file: `scene_file`
    /// if given, else the file's `scene_file` key (as written, then relative to the
    /// directory of `trajectory_json`). Errors when neither names a scene.
    pub fn from_trajectory_file(
        trajectory_json: &Path,
        scene_file: Option<&Path>,
    ) -> Result<Self, VizError> {
        let trajectory = Trajectory::read(trajectory_json)?;
        let scene_path = match (scene_file, &trajectory.scene_file) {
            (Some(p), _) => p.to_path_buf(),
            (None, Some(named)) => {
                let beside = trajectory_json
                    .parent()
                    .map(|d| d.join(named))
                    .filter(|p| !named.is_absolute() && p.is_file());
                match beside {
                    Some(p) if !named.is_file() => p,
                    _ => named.clone(),
                }
            }
            (None, None) => {
                return Err(VizError::NoScene {
                    trajectory: trajectory_json.to_path_buf(),
                })
            }
        };
        let scene = polyfly_planner::scene::load_scene(&scene_path)?;
        Ok(Self::new(trajectory, &scene))
    }

    /// Adds the solver's iteration history (for the convergence plot).
    pub fn with_history(mut self, records: &[IterationRecord]) -> Self {
        self.history = Some(records.iter().map(ConvergenceRecord::from).collect());
        self
    }

    /// The knot step between drawn boxes (see [`VizInput::box_every`]).
    pub fn box_step(&self) -> usize {
        if self.box_every > 0 {
            self.box_every
        } else {
            (self.trajectory.intervals() / 12).max(1)
        }
    }

    /// Checks the trajectory, the robot and every obstacle.
    pub fn validate(&self) -> Result<(), VizError> {
        self.trajectory.validate()?;
        self.robot.validate()?;
        for o in &self.obstacles {
            o.polytope()?;
        }
        if let Some(f) = &self.flown {
            f.validate()?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use polyfly_solver::StepTag;

    #[test]
    fn history_records_keep_their_columns() {
        let rec = |iter: usize, inf_pr: f64| IterationRecord {
            iter,
            restoration: false,
            objective: 1.0,
            inf_pr,
            inf_du: 2.0 * inf_pr,
            mu: 0.1 / (iter + 1) as f64,
            d_norm: 0.0,
            regularization: None,
            alpha_du: 1.0,
            alpha_pr: 1.0,
            step_tag: StepTag::FType,
            ls_trials: 1,
        };
        let records = [rec(0, 1.0), rec(1, 0.25)];
        let c: Vec<ConvergenceRecord> = records.iter().map(ConvergenceRecord::from).collect();
        assert_eq!(
            c[1],
            ConvergenceRecord {
                iteration: 1,
                inf_pr: 0.25,
                inf_du: 0.5,
                mu: 0.05
            }
        );
    }
}

//! Scenes: one planning problem (obstacles, start and goal of the payload, state
//! limits, robot, planner weights and the initial-guess settings), loaded from the
//! `polyfly-scene/1` format of `docs/scene-format.md` (TOML, or JSON with the same
//! keys) and validated on load.
//!
//! Units: metres, seconds, kilograms. World frame: right-handed, z up, gravity
//! 9.81 m/s² along −z. Every position is the **payload** centre.

mod checker;
mod checks;
mod error;
mod json_lines;
mod load;
mod locate;
mod raw;
mod size;

pub use checks::rest_collision;
pub use error::{RestCollision, SceneError};
pub use load::{load_scene, parse_scene};
pub use locate::SceneSource;
pub use size::{
    astar_blocking_work, astar_grid_cells, check_problem_size, collision_blocks, SizeLimitError,
    MAX_ASTAR_BLOCKING_WORK, MAX_ASTAR_CELLS, MAX_COLLISION_BLOCKS, MAX_KNOTS, ROBOT_PARTS,
};

/// A 3-vector (x, y, z) in the world frame unless said otherwise.
pub type Vec3 = [f64; 3];

/// The value of the required top-level `format` key.
pub const SCENE_FORMAT: &str = "polyfly-scene/1";

/// One planning problem, validated (see [`load_scene`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Scene name (`name`, default: the file stem).
    pub name: String,
    /// Free text (`description`, default empty).
    pub description: String,
    /// Payload centre at the start, m.
    pub start: Vec3,
    /// Payload velocity (m/s, 0..3) and acceleration (m/s², 3..6) at the start.
    /// A scene file always starts at rest (zeros); a re-plan in flight
    /// ([`crate::session::Planner::replan`]) starts from the measured state.
    pub start_motion: [f64; 6],
    /// Goal of the payload.
    pub goal: Goal,
    /// Box bounds on the payload state.
    pub limits: Limits,
    /// Robot geometry and masses.
    pub robot: Robot,
    /// Planner weights and bounds (`[planner]`).
    pub planner: PlannerSettings,
    /// How the initial guess is built (`[planner.guess]`).
    pub guess: GuessSettings,
    /// Obstacles, each a bounded non-empty convex polytope `{y : A y <= b}`.
    pub obstacles: Vec<Obstacle>,
}

/// The goal of the payload (`[goal]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    /// Payload centre at the end, m; the payload is at rest at the end.
    pub position: Vec3,
    /// `|x_N - goal| <= tolerance` per component of the terminal state, m
    /// (0 = exact equality). Default 0.05.
    pub tolerance: f64,
}

/// Box bounds on the payload state, world frame (`[limits]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Limits {
    /// Lower corner of the payload-position box, m.
    pub position_min: Vec3,
    /// Upper corner of the payload-position box, m.
    pub position_max: Vec3,
    /// `|v|` bound per axis, m/s (default 5).
    pub velocity: Vec3,
    /// `|a|` bound per axis, m/s² (default 3).
    pub acceleration: Vec3,
    /// `|u|` (jerk, the input) bound per axis, m/s³ (default 10).
    pub jerk: Vec3,
}

/// The robot: quadrotor, cable and payload (`[robot]`); defaults are the PolyFly
/// paper's platform.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// Quadrotor mass, kg (default 0.715).
    pub quad_mass: f64,
    /// Payload mass, kg (default 0.163).
    pub payload_mass: f64,
    /// Payload centre to the bottom face of the quadrotor box, m (default 0.567).
    pub cable_length: f64,
    /// Half sizes of the quadrotor box in its body frame (x, y, z), m
    /// (default 0.1, 0.1, 0.05).
    pub quad_half_extents: Vec3,
    /// Half sizes of the axis-aligned payload box, m (default 0.05 each).
    pub payload_half_extents: Vec3,
    /// Half width of the cable box (2w × 2w × cable_length), m (default 0.01).
    pub cable_half_width: f64,
}

/// Planner weights and bounds (`[planner]`); defaults are the paper's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannerSettings {
    /// Number of intervals N (N + 1 knots). Default 60.
    pub knots: usize,
    /// α_to: cost (α_to / N) Σ dt_k. Default 5000.
    pub time_weight: f64,
    /// α_u: cost (α_u / N) Σ |U_{k+1} − U_k|². Default 5.
    pub input_smoothness_weight: f64,
    /// α_g: cost (α_g / N) Σ |p_k − p̂_k|², the pull toward the initial guess. Default 5.
    pub guess_weight: f64,
    /// α_td: cost on (dt_{k+1} − dt_k)² (paper: 600). Default 0.
    pub dt_change_weight: f64,
    /// Hard bound |dt_k − dt_{k−1}| ≤ this, s (0 = no bound). Default 0.05.
    pub dt_max_change: f64,
    /// β: minimum distance robot part ↔ obstacle, m. Default 0.1.
    pub margin: f64,
    /// Lower bound on every dt_k, s. Default 0.01.
    pub dt_min: f64,
    /// Upper bound on every dt_k, s. Default 0.2.
    pub dt_max: f64,
    /// Where the margin must hold (`safety`). Default [`Safety::Continuous`].
    pub safety: Safety,
}

/// Where the planner keeps the margin (`[planner] safety`, `--safety`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Safety {
    /// Over the whole motion, proven by the clearance certificate: collision rows
    /// are added inside the steps where it falls short (`"continuous"`, the default).
    #[default]
    Continuous,
    /// At the knots only, as in the paper (`"knots"`).
    Knots,
}

impl Safety {
    /// The scene and command-line spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Safety::Continuous => "continuous",
            Safety::Knots => "knots",
        }
    }

    /// Parses `"continuous"` or `"knots"`.
    pub fn parse(s: &str) -> Option<Safety> {
        match s {
            "continuous" => Some(Safety::Continuous),
            "knots" => Some(Safety::Knots),
            _ => None,
        }
    }
}

/// How the initial guess is built (`[planner.guess]`).
#[derive(Debug, Clone, PartialEq)]
pub struct GuessSettings {
    /// The path source. Default A*.
    pub method: GuessMethod,
    /// A* grid step, m. Default 0.1.
    pub resolution: f64,
    /// A* blocks the cells closer than this to a sampled point of an obstacle's
    /// footprint outline, m (the authors' `2 × global_planner_robot_radius`). Default 0.2.
    pub clearance: f64,
    /// Explicit payload waypoints, m (required when `method = "waypoints"`).
    pub waypoints: Vec<Vec3>,
    /// The velocity initialisation of the guess. Default [`VelocityInit::Code`].
    pub velocity_init: VelocityInit,
    /// Initial value of every dt_k, s. Default 0.09 (the authors' code).
    pub initial_dt: f64,
}

/// The source of the initial guess path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GuessMethod {
    /// The authors' 2-D grid A* at the start height (`"astar"`).
    AStar,
    /// Piecewise-linear path through the scene's `waypoints` (`"waypoints"`).
    Waypoints,
}

/// How the velocities of the initial guess are set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelocityInit {
    /// The authors' code: v_i = (p_{i+1} − p_i) / 0.1 s (nominal dt), the last repeats
    /// (`"code"`, the default).
    Code,
    /// Finite differences with the initial dt guess: v_i = (p_{i+1} − p_i) / dt_init,
    /// the last repeats (`"paper"`).
    Paper,
    /// All velocities 0 (`"zero"`, as `--no-velocity-init`).
    Zero,
}

/// One obstacle: a bounded, non-empty convex polytope `{y : A y <= b}` in the world
/// frame, rows normalised to unit length on load.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// Obstacle name (`name`, default `obstacle[k]`).
    pub name: String,
    /// Rows of A (unit outward normals).
    pub a: Vec<Vec3>,
    /// Right-hand sides b, m (after normalisation).
    pub b: Vec<f64>,
}

impl Default for Limits {
    /// The default velocity/acceleration/jerk bounds around an empty position box at 0
    /// (the position box has no default in a scene file).
    fn default() -> Self {
        Limits {
            position_min: [0.0; 3],
            position_max: [0.0; 3],
            velocity: [5.0; 3],
            acceleration: [3.0; 3],
            jerk: [10.0; 3],
        }
    }
}

impl Default for Robot {
    /// The PolyFly paper's platform.
    fn default() -> Self {
        Robot {
            quad_mass: 0.715,
            payload_mass: 0.163,
            cable_length: 0.567,
            quad_half_extents: [0.1, 0.1, 0.05],
            payload_half_extents: [0.05, 0.05, 0.05],
            cable_half_width: 0.01,
        }
    }
}

impl Default for PlannerSettings {
    /// The PolyFly paper's settings.
    fn default() -> Self {
        PlannerSettings {
            knots: 60,
            time_weight: 5000.0,
            input_smoothness_weight: 5.0,
            guess_weight: 5.0,
            dt_change_weight: 0.0,
            dt_max_change: 0.05,
            margin: 0.1,
            dt_min: 0.01,
            dt_max: 0.2,
            safety: Safety::Continuous,
        }
    }
}

impl Default for GuessSettings {
    /// Grid A* with the authors' 0.1 m step and 0.2 m clearance.
    fn default() -> Self {
        GuessSettings {
            method: GuessMethod::AStar,
            resolution: 0.1,
            clearance: 0.2,
            waypoints: Vec::new(),
            velocity_init: VelocityInit::Code,
            initial_dt: 0.09,
        }
    }
}

impl Obstacle {
    /// An axis-aligned or rotated box: `center`, FULL side lengths `size`, roll-pitch-yaw
    /// in degrees about the fixed x, y, z axes. Rows in the authors' order
    /// +z, −z, +x, −x, +y, −y (of the box frame, turned into the world).
    pub fn from_box(name: impl Into<String>, center: Vec3, size: Vec3, rpy_deg: Vec3) -> Self {
        let r = rotation_from_rpy_deg(rpy_deg);
        let half = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0];
        // (body axis, sign) for +z, −z, +x, −x, +y, −y.
        let faces = [
            (2, 1.0),
            (2, -1.0),
            (0, 1.0),
            (0, -1.0),
            (1, 1.0),
            (1, -1.0),
        ];
        let mut a = Vec::with_capacity(6);
        let mut b = Vec::with_capacity(6);
        for (axis, sign) in faces {
            // World normal = sign × column `axis` of R.
            let n = [sign * r[0][axis], sign * r[1][axis], sign * r[2][axis]];
            a.push(n);
            b.push(dot(n, center) + half[axis]);
        }
        Obstacle {
            name: name.into(),
            a,
            b,
        }
    }

    /// The obstacle moved by `d` (m, world frame): `A y ≤ b + A d`, same name.
    pub fn translated(&self, d: Vec3) -> Obstacle {
        let mut out = self.clone();
        for (a, b) in out.a.iter().zip(out.b.iter_mut()) {
            *b += dot(*a, d);
        }
        out
    }

    /// Signed value max_k (a_k · y − b_k): ≤ 0 inside, the distance to the nearest face
    /// plane outside (a lower bound of the true distance).
    pub fn max_violation(&self, y: Vec3) -> f64 {
        self.a
            .iter()
            .zip(&self.b)
            .map(|(a, b)| dot(*a, y) - b)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

impl Robot {
    /// The robot as `polyfly-dynamics` parameters (gravity 9.81 m/s² along −z; the
    /// inertia, which the planner never uses, at the dynamics crate's default).
    pub fn params(&self) -> polyfly_dynamics::RobotParams {
        polyfly_dynamics::RobotParams {
            quad_mass: self.quad_mass,
            payload_mass: self.payload_mass,
            cable_length: self.cable_length,
            quad_half_extents: self.quad_half_extents,
            payload_half_extents: self.payload_half_extents,
            cable_half_width: self.cable_half_width,
            ..polyfly_dynamics::RobotParams::default()
        }
    }
}

impl Obstacle {
    /// The obstacle as a validated `polyfly-geometry` polytope (bounded, with an
    /// interior; every obstacle of a loaded scene passes).
    pub fn polytope(&self) -> Result<polyfly_geometry::Polytope, polyfly_geometry::GeometryError> {
        polyfly_geometry::Polytope::new(&self.a, &self.b)
    }
}

impl Scene {
    /// The payload state `(p, v, a)` at the start, as 9 numbers (at rest for a
    /// scene file).
    pub fn start_state(&self) -> [f64; 9] {
        let mut x = rest_state(self.start);
        x[3..].copy_from_slice(&self.start_motion);
        x
    }

    /// The payload rest state `(p, v = 0, a = 0)` at the goal, as 9 numbers.
    pub fn goal_state(&self) -> [f64; 9] {
        rest_state(self.goal.position)
    }
}

fn rest_state(p: Vec3) -> [f64; 9] {
    let mut x = [0.0; 9];
    x[..3].copy_from_slice(&p);
    x
}

/// Rotation matrix (row-major) R = Rz(yaw) Ry(pitch) Rx(roll), angles in degrees: roll,
/// pitch and yaw about the fixed world x, y, z axes, applied in that order.
pub fn rotation_from_rpy_deg(rpy_deg: Vec3) -> [[f64; 3]; 3] {
    let [r, p, y] = rpy_deg.map(f64::to_radians);
    let (sr, cr) = r.sin_cos();
    let (sp, cp) = p.sin_cos();
    let (sy, cy) = y.sin_cos();
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

pub(crate) fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

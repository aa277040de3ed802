//! The numbers that define one planning NLP, independent of how a scene was read.
//!
//! [`NlpData`] is what the transcription consumes: the horizon, the payload's
//! start and goal, the state and input limits, the weights of the cost, the
//! obstacles as polytopes and the robot's body parts as boxes placed along the
//! cable. `plan()` fills it from a `Scene`; tests can fill it by hand.

pub use polyfly_dynamics::{BodyPart, BodyRotation};

/// One obstacle: the convex polytope `{y : A y ≤ b}` in the world frame, rows normalised.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleData {
    /// Name for logs.
    pub name: String,
    /// Unit outward normals (rows of `A`).
    pub normals: Vec<[f64; 3]>,
    /// Right-hand sides `b`, metres.
    pub offsets: Vec<f64>,
    /// Centre used by the authors' activation rule (the box centre), metres.
    pub center: [f64; 3],
    /// Vertices used by the authors' activation rule, metres.
    pub vertices: Vec<[f64; 3]>,
}

/// The form of the bound on the change of consecutive step durations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DtChangeForm {
    /// `(dt_k − dt_{k−1})² ≤ c²`: the authors' form (default).
    #[default]
    Squared,
    /// `−c ≤ dt_k − dt_{k−1} ≤ c`: the same set as one linear two-sided row.
    Linear,
}

/// The authors' rule for which (knot, obstacle) pairs get collision rows (§4 of the
/// formulation): obstacle `m` at knot `k` is constrained when the guess position
/// `p̂_k` is within `knot_distance` of its centre and some guess point is within
/// `tube_distance` of its centre or one of its vertices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActivationRule {
    /// The authors' `constraint_min_dist` (6 m).
    pub knot_distance: f64,
    /// The authors' `tube_distance` (10 m).
    pub tube_distance: f64,
}

impl Default for ActivationRule {
    fn default() -> Self {
        ActivationRule {
            knot_distance: 6.0,
            tube_distance: 10.0,
        }
    }
}

/// Everything that defines one planning NLP.
#[derive(Clone, Debug, PartialEq)]
pub struct NlpData {
    /// Number of steps `N` (knots 0..=N).
    pub knots: usize,
    /// Payload start position, metres.
    pub start: [f64; 3],
    /// Payload velocity (m/s) and acceleration (m/s²) at the start: zero for a
    /// plan from rest, the measured state for a re-plan in flight.
    pub start_motion: [f64; 6],
    /// Payload goal position (at rest), metres.
    pub goal: [f64; 3],
    /// Per-component terminal tolerance `|X_N − goal| ≤ tol`; 0 makes the terminal state an equality.
    pub goal_tolerance: f64,
    /// Lower position bound, metres.
    pub position_min: [f64; 3],
    /// Upper position bound, metres.
    pub position_max: [f64; 3],
    /// Per-axis speed bound, m/s.
    pub velocity_max: [f64; 3],
    /// Per-axis acceleration bound, m/s².
    pub acceleration_max: [f64; 3],
    /// Per-axis jerk bound, m/s³.
    pub jerk_max: [f64; 3],
    /// Smallest step duration, s.
    pub dt_min: f64,
    /// Largest step duration, s.
    pub dt_max: f64,
    /// Bound `c` on `|dt_k − dt_{k−1}|`, s; 0 means no bound.
    pub dt_max_change: f64,
    /// Form of the `dt` change rows.
    pub dt_change_form: DtChangeForm,
    /// `α_g`: weight of the pull toward the guess positions.
    pub guess_weight: f64,
    /// `α_u`: weight of the jerk smoothness `‖U_{i+1} − U_i‖²`.
    pub input_smoothness_weight: f64,
    /// `α_to`: weight of the flight time `Σ dt`.
    pub time_weight: f64,
    /// `α_td`: weight of `Σ (dt_k − dt_{k−1})²` (0 in the authors' code).
    pub dt_change_weight: f64,
    /// `β`: smallest allowed distance between a part and an obstacle, metres.
    pub margin: f64,
    /// Gravity, m/s² (along −z).
    pub gravity: f64,
    /// The obstacles.
    pub obstacles: Vec<ObstacleData>,
    /// The robot parts that must avoid every obstacle.
    pub parts: Vec<BodyPart>,
    /// Guess positions `p̂_0..p̂_N` (N+1 entries): the pull target of the cost.
    pub guess_positions: Vec<[f64; 3]>,
    /// The authors' activation rule; `None` constrains every pair at every knot.
    pub activation: Option<ActivationRule>,
    /// Also keep the last knot `x_N` inside the state box (intersected with the
    /// terminal box). The authors bound only knots `0..N−1`, so with a goal on the
    /// boundary of the position box (z = 0 in the mazes) their `x_N` may leave the
    /// box by up to the goal tolerance; the independent audit checks every knot.
    pub bound_last_knot: bool,
}

impl NlpData {
    /// Whether the payload starts at rest (the rows `U_0 = 0` are then added).
    pub fn start_at_rest(&self) -> bool {
        self.start_motion.iter().all(|&c| c == 0.0)
    }
}

//! The three robot models of the planner (`--model`): which boxes avoid the
//! obstacles while planning, and how each turns with the acceleration.

use std::fmt;
use std::str::FromStr;

use crate::scene::Robot;
use polyfly_dynamics::{single_box, true_parts, BodyPart, BodyRotation};

/// Which robot geometry the NLP constrains.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum RobotModel {
    /// Quadrotor, cable and payload as three boxes; the quadrotor box rotates with
    /// the quasi-static attitude `R_Q(a)` (the paper's PolyFly).
    #[default]
    PolyFly,
    /// PolySingle: one box around quadrotor, cable and payload, rotated with the cable frame.
    Single,
    /// Orientation-agnostic ablation: the three boxes, the quadrotor box axis-aligned.
    Agnostic,
}

impl RobotModel {
    /// The command-line name (`polyfly`, `single`, `agnostic`).
    pub fn name(self) -> &'static str {
        match self {
            RobotModel::PolyFly => "polyfly",
            RobotModel::Single => "single",
            RobotModel::Agnostic => "agnostic",
        }
    }

    /// The boxes the NLP keeps `margin` away from every obstacle.
    pub fn planning_parts(self, robot: &Robot) -> Vec<BodyPart> {
        match self {
            RobotModel::PolyFly => true_parts(&robot.params()),
            RobotModel::Agnostic => {
                let mut parts = true_parts(&robot.params());
                parts[2].rotation = BodyRotation::Identity;
                parts
            }
            RobotModel::Single => vec![single_box(&robot.params())],
        }
    }
}

impl fmt::Display for RobotModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown model name.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown robot model `{0}` (expected polyfly, single or agnostic)")]
pub struct UnknownModel(pub String);

impl FromStr for RobotModel {
    type Err = UnknownModel;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "polyfly" => Ok(RobotModel::PolyFly),
            "single" => Ok(RobotModel::Single),
            "agnostic" => Ok(RobotModel::Agnostic),
            other => Err(UnknownModel(other.to_string())),
        }
    }
}

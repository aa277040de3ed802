//! # polyfly-viz
//!
//! What people look at after a PolyFly plan:
//!
//! - SVG pictures ([`svg`]): a top view (x–y) and a side view (x–z) with the
//!   obstacles, the payload path and the quadrotor, cable and payload boxes at every
//!   k-th knot; time profiles (speed, acceleration, jerk, Δt, tilt and cable angle,
//!   thrust and cable tension from the flatness map of [`flatness`]); the solver's
//!   convergence when an iteration history is given;
//! - `view.html` ([`html`]): one self-contained page (three.js inlined) with the
//!   obstacles, the path and the three boxes animated along the trajectory, a time
//!   slider, a play button and orbit controls;
//! - `ros_trajectory.json` ([`ros`]): the trajectory in the shape of ROS
//!   `trajectory_msgs/MultiDOFJointTrajectory` and `nav_msgs/Path`.
//!
//! Everything is drawn from a [`VizInput`] (the `trajectory.json` keys, the scene's
//! obstacles and robot, an optional solver history); [`write_all`] writes every file.
//! Units: SI, world frame (right-handed, z up).
//!
//! ```no_run
//! use polyfly_viz::{write_all, Trajectory, VizInput};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! // After planning (`plan`, `scene` in hand): VizInput::from_plan(&plan, &scene).
//! // From a saved result:
//! let scene = polyfly_planner::scene::load_scene("scenes/maze_1.toml")?;
//! let trajectory = Trajectory::read("out/trajectory.json".as_ref())?;
//! let input = VizInput::new(trajectory, &scene);
//! for file in write_all(&input, "out".as_ref())? {
//!     println!("{}", file.display());
//! }
//! # Ok(())
//! # }
//! ```

pub mod error;
pub mod flatness;
pub mod html;
pub mod input;
pub mod ros;
pub mod shapes;
pub mod svg;

use std::path::{Path, PathBuf};

pub use error::VizError;
pub use input::{ConvergenceRecord, FlownPath, ObstacleShape, Trajectory, VizInput};

/// File name of the top view (x–y) in the output directory.
pub const TOP_VIEW_FILE: &str = "top_view.svg";
/// File name of the side view (x–z).
pub const SIDE_VIEW_FILE: &str = "side_view.svg";
/// File name of the time profiles.
pub const PROFILES_FILE: &str = "profiles.svg";
/// File name of the convergence plot (written only with a history).
pub const CONVERGENCE_FILE: &str = "convergence.svg";
/// File name of the 3-D viewer page.
pub const VIEWER_FILE: &str = "view.html";
/// File name of the ROS-shaped export.
pub const ROS_FILE: &str = "ros_trajectory.json";

/// Validates `input` and writes every picture, the viewer and the ROS export into
/// `out_dir` (created if missing). Returns the written paths in the order top view,
/// side view, profiles, convergence (only with a history), viewer, ROS export.
pub fn write_all(input: &VizInput, out_dir: &Path) -> Result<Vec<PathBuf>, VizError> {
    input.validate()?;
    std::fs::create_dir_all(out_dir).map_err(|source| VizError::Io {
        path: out_dir.to_path_buf(),
        source,
    })?;
    let mut files: Vec<(&str, String)> = vec![
        (TOP_VIEW_FILE, svg::plan_view(input, svg::Projection::Top)?),
        (
            SIDE_VIEW_FILE,
            svg::plan_view(input, svg::Projection::Side)?,
        ),
        (PROFILES_FILE, svg::profiles(input)?),
    ];
    if let Some(history) = &input.history {
        files.push((CONVERGENCE_FILE, svg::convergence(history)?));
    }
    files.push((VIEWER_FILE, html::viewer_page(input)?));
    files.push((ROS_FILE, ros::ros_json(input)?));
    let mut written = Vec::with_capacity(files.len());
    for (name, text) in files {
        let path = out_dir.join(name);
        std::fs::write(&path, text).map_err(|source| VizError::Io {
            path: path.clone(),
            source,
        })?;
        written.push(path);
    }
    Ok(written)
}

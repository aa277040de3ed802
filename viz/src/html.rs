//! `view.html`: one self-contained page that opens offline: the obstacles, the payload
//! path and the quadrotor, cable and payload boxes animated along the trajectory, with
//! a time slider, a play button and orbit controls (drag to turn, wheel to zoom,
//! right-drag to pan).
//!
//! three.js (MIT, `assets/three/LICENSE`) is vendored as a minified bundle of the
//! classes the page uses plus `OrbitControls` (`assets/three/README.md` says how it
//! was made) and inlined with the page script and the data, so nothing is loaded
//! from the network. `view.html?t=1.5` opens at t = 1.5 s, `?play=1` starts playing.
//! The page writes its state (ready, console errors, drawn pixels) as JSON into the
//! hidden `<pre id="polyfly-status">` for automated checks. With a flown path
//! ([`VizInput::flown`], from `polyfly simulate`) the page also draws the flown payload
//! path (purple) and quadrotor path (cyan) beside the planned one (red).

use serde::Serialize;

use crate::error::VizError;
use crate::input::VizInput;
use crate::shapes::{polytope_faces, RobotBoxes};
use crate::svg::{dense_path, PATH_SAMPLES_PER_INTERVAL};

/// The vendored three.js bundle (three 0.187.0, `THREE` global incl. `OrbitControls`).
pub const THREE_JS: &str = include_str!("../assets/three/three-bundle.min.js");
/// three.js' licence text (MIT).
pub const THREE_LICENSE: &str = include_str!("../assets/three/LICENSE");
const TEMPLATE: &str = include_str!("../assets/view_template.html");
const VIEWER_JS: &str = include_str!("../assets/viewer.js");

#[derive(Serialize)]
struct PageData {
    title: String,
    robot: PageRobot,
    obstacles: Vec<PageObstacle>,
    path: Vec<[f64; 3]>,
    guess: Option<Vec<[f64; 3]>>,
    knots: PageKnots,
    flown: Option<PageFlown>,
}

/// The flown path (payload and quadrotor polylines).
#[derive(Serialize)]
struct PageFlown {
    payload: Vec<[f64; 3]>,
    quad: Vec<[f64; 3]>,
}

#[derive(Serialize)]
struct PageRobot {
    quad_half_extents: [f64; 3],
    cable_half_extents: [f64; 3],
    payload_half_extents: [f64; 3],
}

#[derive(Serialize)]
struct PageObstacle {
    name: String,
    faces: Vec<Vec<[f64; 3]>>,
}

#[derive(Serialize)]
struct PageKnots {
    t: Vec<f64>,
    payload_position: Vec<[f64; 3]>,
    cable_center: Vec<[f64; 3]>,
    cable_quaternion_xyzw: Vec<[f64; 4]>,
    quad_position: Vec<[f64; 3]>,
    quad_quaternion_xyzw: Vec<[f64; 4]>,
}

fn xyzw(q: [f64; 4]) -> [f64; 4] {
    [q[1], q[2], q[3], q[0]]
}

/// JSON text safe inside a `<script>` element: every `<` (only possible inside JSON
/// strings) as the JSON escape `\u003c`, so no `</script` or `<!--` can occur.
fn json_script_safe(json: &str) -> String {
    json.replace('<', "\\u003c")
}

/// Whether a script can be inlined as is (the HTML parser would end or mis-parse a
/// script element at `</script` or `<!--`).
fn inlinable(script: &str) -> bool {
    let lower = script.to_ascii_lowercase();
    !lower.contains("</script") && !lower.contains("<!--")
}

/// HTML-escaped text for the title and the info box.
fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page for a (validated) input.
pub fn viewer_page(input: &VizInput) -> Result<String, VizError> {
    let traj = &input.trajectory;
    let mut obstacles = Vec::with_capacity(input.obstacles.len());
    for o in &input.obstacles {
        obstacles.push(PageObstacle {
            name: o.name.clone(),
            faces: polytope_faces(&o.polytope()?),
        });
    }
    let n = traj.intervals();
    let boxes: Vec<RobotBoxes> = (0..=n)
        .map(|k| RobotBoxes::at_knot(traj, &input.robot, k))
        .collect();
    let title = format!(
        "{} ({} model, {}), T = {:.2} s, N = {}{}",
        traj.scene,
        traj.model,
        traj.status,
        traj.duration(),
        n,
        if input.flown.is_some() {
            ", with the flown path"
        } else {
            ""
        }
    );
    let data = PageData {
        title: title.clone(),
        robot: PageRobot {
            quad_half_extents: input.robot.quad_half_extents,
            cable_half_extents: input.robot.cable_half_extents(),
            payload_half_extents: input.robot.payload_half_extents,
        },
        obstacles,
        path: dense_path(traj, PATH_SAMPLES_PER_INTERVAL)
            .iter()
            .map(|(_, x)| [x[0], x[1], x[2]])
            .collect(),
        guess: traj.guess_position.clone(),
        knots: PageKnots {
            t: traj.t.clone(),
            payload_position: traj.payload_position.clone(),
            cable_center: boxes.iter().map(|b| b.cable.center).collect(),
            cable_quaternion_xyzw: boxes
                .iter()
                .map(|b| xyzw(b.cable.quaternion_wxyz()))
                .collect(),
            quad_position: traj.quad_position.clone(),
            quad_quaternion_xyzw: traj.quad_attitude_wxyz.iter().map(|q| xyzw(*q)).collect(),
        },
        flown: input.flown.as_ref().map(|f| PageFlown {
            payload: f.payload_position.clone(),
            quad: f.quad_position.clone(),
        }),
    };
    let json = serde_json::to_string(&data).map_err(|source| VizError::Serialize {
        what: "viewer data",
        source,
    })?;
    for (name, script) in [("three.js bundle", THREE_JS), ("viewer script", VIEWER_JS)] {
        if !inlinable(script) {
            return Err(VizError::Plot {
                what: "view.html",
                message: format!("the {name} contains `</script` or `<!--`"),
            });
        }
    }
    // Replace the data last, so that text inside the data can never be taken for a
    // placeholder.
    Ok(TEMPLATE
        .replace("__TITLE__", &html_escape(&title))
        .replace("/*__THREE__*/", THREE_JS)
        .replace("/*__VIEWER__*/", VIEWER_JS)
        .replace("__DATA__", &json_script_safe(&json)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flown_path_is_in_the_page_data() {
        let data = PageFlown {
            payload: vec![[0.0, 1.0, 2.0]],
            quad: vec![[0.0, 1.0, 3.0]],
        };
        let json = serde_json::to_string(&data).unwrap();
        assert_eq!(
            json,
            r#"{"payload":[[0.0,1.0,2.0]],"quad":[[0.0,1.0,3.0]]}"#
        );
        assert!(VIEWER_JS.contains("data.flown.payload") && VIEWER_JS.contains("data.flown.quad"));
        assert!(TEMPLATE.contains("flown payload"));
    }

    #[test]
    fn vendored_scripts_can_be_inlined() {
        assert!(inlinable(THREE_JS));
        assert!(inlinable(VIEWER_JS));
        assert!(!inlinable("var s = '</SCRIPT>';"));
        assert!(THREE_LICENSE.contains("MIT License"));
    }

    #[test]
    fn json_stays_the_same_json_after_escaping() {
        let text = serde_json::to_string(&"a</script><!--b").unwrap();
        let safe = json_script_safe(&text);
        assert!(inlinable(&safe));
        let back: String = serde_json::from_str(&safe).unwrap();
        assert_eq!(back, "a</script><!--b");
    }
}

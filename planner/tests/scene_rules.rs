//! One test per validation rule of the scene format: a broken scene written to a
//! temporary directory must be rejected with a message naming the file, the key and
//! the line (TOML), or the obstacle and the robot part.

use std::path::PathBuf;

use polyfly_planner::scene::{load_scene, RestCollision, SceneError};

/// A valid scene; each test breaks one thing in it.
const BASE: &str = r#"format = "polyfly-scene/1"
name = "rules"

[start]
position = [0.0, 0.0, 0.0]

[goal]
position = [3.0, 0.0, 0.0]
tolerance = 0.05

[limits]
position_min = [-1.0, -2.0, 0.0]
position_max = [4.0, 2.0, 0.5]
velocity = 5.0
acceleration = [3.0, 3.0, 3.0]
jerk = 10.0

[robot]
quad_mass = 0.715
payload_mass = 0.163
cable_length = 0.567
quad_half_extents = [0.1, 0.1, 0.05]
payload_half_extents = [0.05, 0.05, 0.05]
cable_half_width = 0.01

[planner]
knots = 40
time_weight = 5000.0
margin = 0.1
dt_min = 0.01
dt_max = 0.2

[planner.guess]
method = "astar"
resolution = 0.1
clearance = 0.2

[[obstacle]]
name = "wall"
center = [1.5, 0.0, 0.0]
size = [0.2, 2.0, 3.0]

[[obstacle]]
name = "slab"
a = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
b = [3.5, -3.2, 2.0, -1.5, 3.0, 0.0]
"#;

/// Writes `text` to a fresh temporary file and returns its path.
fn write_scene(test: &str, ext: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polyfly-scene-rules-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{test}.{ext}"));
    std::fs::write(&path, text).unwrap();
    path
}

/// `BASE` with the first occurrence of `from` replaced by `to` (which must exist).
fn edit(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "BASE has no `{from}`");
    BASE.replacen(from, to, 1)
}

/// `line_containing` needle for the header of the second obstacle, where
/// obstacle-level errors point.
const SECOND_OBSTACLE: &str = "@second [[obstacle]]";

/// 1-based line of the first line of `text` that contains `needle` (or of the second
/// `[[obstacle]]` header for [`SECOND_OBSTACLE`]).
fn line_containing(text: &str, needle: &str) -> usize {
    if needle == SECOND_OBSTACLE {
        return text
            .lines()
            .enumerate()
            .filter(|(_, l)| l.contains("[[obstacle]]"))
            .nth(1)
            .expect("two obstacles")
            .0
            + 1;
    }
    text.lines()
        .position(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("no line contains `{needle}`"))
        + 1
}

/// Loads `text` (TOML) and checks the error: its key, its line (that of the line
/// containing `line_of`) and that the message names file, line and key and says
/// `says`.
fn rejects(test: &str, text: &str, key: &str, line_of: &str, says: &str) -> SceneError {
    let path = write_scene(test, "toml", text);
    let err = match load_scene(&path) {
        Ok(_) => panic!("{test}: the broken scene was accepted"),
        Err(e) => e,
    };
    let msg = err.to_string();
    let line = line_containing(text, line_of);
    assert_eq!(err.key(), Some(key), "{test}: wrong key in `{msg}`");
    assert_eq!(err.line(), Some(line), "{test}: wrong line in `{msg}`");
    assert!(
        msg.contains(&format!("{}:{line}", path.display())),
        "{test}: `{msg}` does not name file and line"
    );
    assert!(msg.contains(key), "{test}: `{msg}` does not name the key");
    assert!(msg.contains(says), "{test}: `{msg}` does not say `{says}`");
    err
}

#[test]
fn base_scene_is_valid() {
    let path = write_scene("base", "toml", BASE);
    let s = load_scene(&path).unwrap();
    assert_eq!(s.obstacles.len(), 2);
    assert_eq!(s.limits.velocity, [5.0; 3]);
}

#[test]
fn unknown_key() {
    let text = edit("time_weight = 5000.0", "time_wieght = 5000.0");
    rejects(
        "unknown_key",
        &text,
        "planner.time_wieght",
        "time_wieght",
        "unknown field",
    );
}

#[test]
fn unknown_top_level_key() {
    let text = edit("name = \"rules\"", "name = \"rules\"\ncolour = \"red\"");
    rejects("unknown_top", &text, "colour", "colour", "unknown field");
}

#[test]
fn unknown_obstacle_key() {
    let text = edit(
        "size = [0.2, 2.0, 3.0]",
        "size = [0.2, 2.0, 3.0]\nradius = 1.0",
    );
    rejects(
        "unknown_obstacle",
        &text,
        "obstacle[0].radius",
        "radius",
        "unknown field",
    );
}

#[test]
fn wrong_type() {
    let text = edit("knots = 40", "knots = \"forty\"");
    rejects(
        "wrong_type",
        &text,
        "planner.knots",
        "knots",
        "invalid type",
    );
}

#[test]
fn wrong_vector_length() {
    let text = edit("position = [3.0, 0.0, 0.0]", "position = [3.0, 0.0]");
    rejects(
        "wrong_length",
        &text,
        "goal.position",
        "[3.0, 0.0]",
        "exactly 3 numbers",
    );
}

#[test]
fn wrong_vector_length_in_limits() {
    let text = edit(
        "acceleration = [3.0, 3.0, 3.0]",
        "acceleration = [3.0, 3.0, 3.0, 3.0]",
    );
    rejects(
        "wrong_length_limits",
        &text,
        "limits.acceleration",
        "acceleration",
        "exactly 3",
    );
}

#[test]
fn nan_component() {
    let text = edit("position = [0.0, 0.0, 0.0]", "position = [0.0, nan, 0.0]");
    rejects("nan", &text, "start.position", "nan", "finite");
}

#[test]
fn infinite_scalar() {
    let text = edit("time_weight = 5000.0", "time_weight = inf");
    rejects("inf", &text, "planner.time_weight", "time_weight", "finite");
}

#[test]
fn negative_obstacle_size() {
    let text = edit("size = [0.2, 2.0, 3.0]", "size = [0.2, -2.0, 3.0]");
    rejects(
        "negative_size",
        &text,
        "obstacle[0].size",
        "size = [0.2, -2.0",
        "positive",
    );
}

#[test]
fn zero_half_extent() {
    let text = edit(
        "quad_half_extents = [0.1, 0.1, 0.05]",
        "quad_half_extents = [0.1, 0.0, 0.05]",
    );
    rejects(
        "zero_extent",
        &text,
        "robot.quad_half_extents",
        "quad_half_extents",
        "positive",
    );
}

#[test]
fn negative_mass() {
    let text = edit("payload_mass = 0.163", "payload_mass = -0.163");
    rejects(
        "negative_mass",
        &text,
        "robot.payload_mass",
        "payload_mass",
        "positive",
    );
}

#[test]
fn zero_cable_length() {
    let text = edit("cable_length = 0.567", "cable_length = 0.0");
    rejects(
        "zero_cable",
        &text,
        "robot.cable_length",
        "cable_length",
        "positive",
    );
}

#[test]
fn zero_cable_width() {
    let text = edit("cable_half_width = 0.01", "cable_half_width = 0");
    rejects(
        "zero_cable_width",
        &text,
        "robot.cable_half_width",
        "cable_half_width",
        "positive",
    );
}

#[test]
fn non_positive_knots() {
    let text = edit("knots = 40", "knots = 0");
    rejects(
        "zero_knots",
        &text,
        "planner.knots",
        "knots",
        "positive integer",
    );
}

#[test]
fn non_positive_dt_min() {
    let text = edit("dt_min = 0.01", "dt_min = -0.01");
    rejects(
        "negative_dt_min",
        &text,
        "planner.dt_min",
        "dt_min",
        "positive",
    );
}

#[test]
fn dt_min_not_below_dt_max() {
    let text = edit("dt_min = 0.01", "dt_min = 0.2");
    rejects(
        "dt_order",
        &text,
        "planner.dt_max",
        "dt_max",
        "dt_min < dt_max",
    );
}

#[test]
fn non_positive_velocity_limit() {
    let text = edit("velocity = 5.0", "velocity = 0.0");
    rejects(
        "zero_velocity",
        &text,
        "limits.velocity",
        "velocity",
        "positive",
    );
}

#[test]
fn negative_jerk_limit() {
    let text = edit("jerk = 10.0", "jerk = -10.0");
    rejects("negative_jerk", &text, "limits.jerk", "jerk", "positive");
}

#[test]
fn negative_margin() {
    let text = edit("margin = 0.1", "margin = -0.1");
    rejects("negative_margin", &text, "planner.margin", "margin", ">= 0");
}

#[test]
fn position_box_inverted() {
    let text = edit(
        "position_max = [4.0, 2.0, 0.5]",
        "position_max = [4.0, -2.0, 0.5]",
    );
    rejects(
        "inverted_box",
        &text,
        "limits.position_max",
        "position_max",
        "position_min < position_max",
    );
}

#[test]
fn missing_position_limits() {
    let text = edit("position_min = [-1.0, -2.0, 0.0]\n", "");
    // A missing key is reported at its table.
    rejects(
        "missing_limits",
        &text,
        "limits.position_min",
        "[limits]",
        "required",
    );
}

#[test]
fn missing_goal() {
    let text = edit("[goal]\nposition = [3.0, 0.0, 0.0]\ntolerance = 0.05\n", "");
    let path = write_scene("missing_goal", "toml", &text);
    let err = load_scene(&path).unwrap_err();
    assert_eq!(err.key(), Some("goal"));
    assert!(err.to_string().contains("required"), "{err}");
}

#[test]
fn empty_polytope() {
    // x <= 3.5 and x >= 3.6: no point.
    let text = edit("b = [3.5, -3.2,", "b = [3.5, -3.6,");
    rejects(
        "empty_polytope",
        &text,
        "obstacle[1]",
        SECOND_OBSTACLE,
        "empty",
    );
}

#[test]
fn flat_polytope() {
    // 3.2 <= x <= 3.2: a square without volume.
    let text = edit("b = [3.5, -3.2,", "b = [3.2, -3.2,");
    rejects(
        "flat_polytope",
        &text,
        "obstacle[1]",
        SECOND_OBSTACLE,
        "flat",
    );
}

#[test]
fn polytope_with_too_few_rows() {
    let text = edit(
        "a = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]\nb = [3.5, -3.2, 2.0, -1.5, 3.0, 0.0]",
        "a = [[1, 0, 0], [-1, 0, 0], [0, 1, 0]]\nb = [3.5, -3.2, 2.0]",
    );
    rejects(
        "few_rows",
        &text,
        "obstacle[1]",
        SECOND_OBSTACLE,
        "at least 4",
    );
}

#[test]
fn unbounded_polytope() {
    // Drop the −x face: the slab runs to x = −∞.
    let text = edit(
        "a = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]\nb = [3.5, -3.2, 2.0, -1.5, 3.0, 0.0]",
        "a = [[1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]\nb = [3.5, 2.0, -1.5, 3.0, 0.0]",
    );
    rejects(
        "unbounded_polytope",
        &text,
        "obstacle[1]",
        SECOND_OBSTACLE,
        "unbounded",
    );
}

#[test]
fn polytope_row_count_mismatch() {
    let text = edit(
        "b = [3.5, -3.2, 2.0, -1.5, 3.0, 0.0]",
        "b = [3.5, -3.2, 2.0, -1.5, 3.0]",
    );
    rejects(
        "row_mismatch",
        &text,
        "obstacle[1].b",
        "b = [3.5",
        "one entry per row",
    );
}

#[test]
fn polytope_zero_row() {
    let text = edit("a = [[1, 0, 0],", "a = [[0, 0, 0],");
    rejects(
        "zero_row",
        &text,
        "obstacle[1].a[0]",
        "a = [[0, 0, 0]",
        "zero row",
    );
}

#[test]
fn obstacle_mixing_box_and_polytope() {
    let text = edit(
        "name = \"slab\"",
        "name = \"slab\"\ncenter = [0.0, 0.0, 0.0]",
    );
    rejects(
        "mixed_obstacle",
        &text,
        "obstacle[1]",
        SECOND_OBSTACLE,
        "mixes",
    );
}

#[test]
fn start_outside_limits() {
    let text = edit("position = [0.0, 0.0, 0.0]", "position = [0.0, 0.0, 0.7]");
    rejects(
        "start_outside",
        &text,
        "start.position",
        "[0.0, 0.0, 0.7]",
        "outside the position limits",
    );
}

#[test]
fn goal_outside_limits() {
    let text = edit("position = [3.0, 0.0, 0.0]", "position = [4.5, 0.0, 0.0]");
    rejects(
        "goal_outside",
        &text,
        "goal.position",
        "[4.5, 0.0, 0.0]",
        "outside the position limits",
    );
}

#[test]
fn start_in_collision_names_obstacle_and_part() {
    // The payload (0.05 half size) at x = 1.3 is 0.05 m from the wall face x = 1.4.
    let text = edit("position = [0.0, 0.0, 0.0]", "position = [1.3, 0.0, 0.0]");
    let err = rejects(
        "start_collision",
        &text,
        "start.position",
        "[1.3, 0.0, 0.0]",
        "obstacle `wall`",
    );
    match err {
        SceneError::Collision(c) => {
            let RestCollision {
                part,
                obstacle,
                distance,
                at,
                ..
            } = *c;
            assert_eq!(at, "start");
            assert_eq!(obstacle, "wall");
            assert_eq!(part, "payload");
            assert!((distance - 0.05).abs() < 1e-6, "distance {distance}");
        }
        other => panic!("not a collision error: {other}"),
    }
}

#[test]
fn goal_quadrotor_in_collision() {
    // A block beside the quadrotor box at the goal (x in [2.9, 3.1], z in [0.567,
    // 0.667]): 0.05 m from the quadrotor, 0.144 m from the cable, far from the payload.
    let text = format!(
        "{BASE}\n[[obstacle]]\nname = \"ceiling\"\ncenter = [3.4, 0.0, 0.65]\nsize = [0.5, 0.5, 0.1]\n"
    );
    let err = rejects(
        "goal_collision",
        &text,
        "goal.position",
        "position = [3.0, 0.0, 0.0]",
        "quadrotor",
    );
    match err {
        SceneError::Collision(c) => {
            let RestCollision {
                part,
                obstacle,
                at,
                distance,
                ..
            } = *c;
            assert_eq!(
                (at, part, obstacle.as_str()),
                ("goal", "quadrotor", "ceiling")
            );
            assert!((distance - 0.05).abs() < 1e-6, "distance {distance}");
        }
        other => panic!("not a collision error: {other}"),
    }
}

#[test]
fn missing_waypoints() {
    let text = edit("method = \"astar\"", "method = \"waypoints\"");
    rejects(
        "missing_waypoints",
        &text,
        "planner.guess.waypoints",
        "[planner.guess]",
        "waypoints",
    );
}

#[test]
fn unknown_guess_method() {
    let text = edit("method = \"astar\"", "method = \"rrt\"");
    rejects(
        "bad_method",
        &text,
        "planner.guess.method",
        "method",
        "\"astar\" or \"waypoints\"",
    );
}

#[test]
fn wrong_format() {
    let text = edit(
        "format = \"polyfly-scene/1\"",
        "format = \"polyfly-scene/2\"",
    );
    rejects("wrong_format", &text, "format", "format", "polyfly-scene/1");
}

#[test]
fn missing_format() {
    let text = edit("format = \"polyfly-scene/1\"\n", "");
    let path = write_scene("missing_format", "toml", &text);
    let err = load_scene(&path).unwrap_err();
    assert_eq!(err.key(), Some("format"));
    assert!(err.to_string().contains("required"), "{err}");
}

#[test]
fn toml_syntax_error_has_line() {
    let text = edit("knots = 40", "knots = = 40");
    let path = write_scene("syntax", "toml", &text);
    let err = load_scene(&path).unwrap_err();
    assert_eq!(
        err.line(),
        Some(line_containing(&text, "knots = = 40")),
        "{err}"
    );
}

#[test]
fn missing_file_is_an_error() {
    let err = load_scene("/nonexistent/dir/none.toml").unwrap_err();
    assert!(matches!(err, SceneError::Io { .. }), "{err}");
    assert!(err.to_string().contains("/nonexistent/dir/none.toml"));
}

/// The JSON form of `BASE`.
fn base_json() -> serde_json::Value {
    let v: toml::Value = toml::from_str(BASE).unwrap();
    serde_json::to_value(v).unwrap()
}

#[test]
fn json_with_the_same_keys_loads_the_same_scene() {
    let toml_scene = load_scene(write_scene("same_toml", "toml", BASE)).unwrap();
    let text = serde_json::to_string_pretty(&base_json()).unwrap();
    let json_scene = load_scene(write_scene("same_json", "json", &text)).unwrap();
    // The name defaults to the stem but both files name it "rules".
    assert_eq!(toml_scene, json_scene);
}

#[test]
fn json_missing_waypoints_points_at_the_guess_table() {
    let mut v = base_json();
    v["planner"]["guess"]["method"] = serde_json::json!("waypoints");
    let text = serde_json::to_string_pretty(&v).unwrap();
    let path = write_scene("json_waypoints", "json", &text);
    let err = load_scene(&path).unwrap_err();
    assert_eq!(err.key(), Some("planner.guess.waypoints"), "{err}");
    assert_eq!(
        err.line(),
        Some(line_containing(&text, "\"guess\"")),
        "{err}"
    );
}

#[test]
fn json_unknown_key() {
    let mut v = base_json();
    v["planner"]["time_wieght"] = serde_json::json!(1.0);
    let text = serde_json::to_string_pretty(&v).unwrap();
    let path = write_scene("json_unknown", "json", &text);
    let err = load_scene(&path).unwrap_err();
    let msg = err.to_string();
    assert!(
        msg.contains("time_wieght") && msg.contains(&*path.to_string_lossy()),
        "{msg}"
    );
    assert_eq!(
        err.line(),
        Some(line_containing(&text, "time_wieght")),
        "{msg}"
    );
}

#[test]
fn json_negative_size() {
    let mut v = base_json();
    v["obstacle"][0]["size"] = serde_json::json!([0.2, -2.0, 3.0]);
    let text = serde_json::to_string_pretty(&v).unwrap();
    let path = write_scene("json_negative", "json", &text);
    let err = load_scene(&path).unwrap_err();
    assert_eq!(err.key(), Some("obstacle[0].size"), "{err}");
    // The line of the `size` key of the first obstacle.
    let obstacles = line_containing(&text, "\"obstacle\"");
    let size_line = text
        .lines()
        .enumerate()
        .skip(obstacles)
        .find(|(_, l)| l.contains("\"size\""))
        .unwrap()
        .0
        + 1;
    assert_eq!(err.line(), Some(size_line), "{err}");
    assert!(
        err.to_string()
            .contains(&format!("{}:{size_line}", path.display())),
        "{err}"
    );
}

// The size limits (docs/scene-format.md, "Size limits"): one test per rule, and the
// largest accepted values.

#[test]
fn knots_above_the_limit() {
    let text = edit("knots = 40", "knots = 100000000");
    rejects(
        "knots_limit",
        &text,
        "planner.knots",
        "knots = 100000000",
        &format!("limit of {}", polyfly_planner::scene::MAX_KNOTS),
    );
}

#[test]
fn collision_blocks_above_the_limit() {
    use polyfly_planner::scene::{MAX_COLLISION_BLOCKS, MAX_KNOTS, ROBOT_PARTS};
    // The most knots the two obstacles of BASE allow, and one more.
    let most = (MAX_COLLISION_BLOCKS / (ROBOT_PARTS * 2)).min(MAX_KNOTS);
    let text = edit("knots = 40", &format!("knots = {most}"));
    let path = write_scene("blocks_ok", "toml", &text);
    assert_eq!(load_scene(&path).unwrap().planner.knots, most);
    // Ten more obstacles, out of the robot's way: too many blocks at that N.
    let mut text = text;
    for k in 0..10 {
        text.push_str(&format!(
            "\n[[obstacle]]\ncenter = [{}, 1.9, 3.0]\nsize = [0.05, 0.05, 0.05]\n",
            -0.9 + 0.1 * k as f64
        ));
    }
    rejects(
        "blocks_limit",
        &text,
        "planner.knots",
        &format!("knots = {most}"),
        &format!(
            "12 obstacles = {} collision blocks",
            most * ROBOT_PARTS * 12
        ),
    );
}

#[test]
fn astar_grid_above_the_limit() {
    let text = edit("resolution = 0.1", "resolution = 1e-7");
    rejects(
        "grid_limit",
        &text,
        "planner.guess.resolution",
        "resolution = 1e-7",
        "limit of 1e8",
    );
    // The same step is fine without the grid: the waypoints guess builds none.
    let text = edit(
        "method = \"astar\"\nresolution = 0.1",
        "method = \"waypoints\"\nwaypoints = [[0, 0, 0], [3, 0, 0]]\nresolution = 1e-7",
    );
    let path = write_scene("grid_waypoints", "toml", &text);
    assert!(load_scene(&path).is_ok());
}

#[test]
fn astar_grid_at_the_limit_is_accepted() {
    // BASE's box is 5 m × 4 m: 0.0005 m gives 10⁴ × 8·10³ = 8·10⁷ cells.
    let text = edit("resolution = 0.1", "resolution = 0.0005");
    let path = write_scene("grid_ok", "toml", &text);
    let scene = load_scene(&path).unwrap();
    let cells = polyfly_planner::scene::astar_grid_cells(&scene);
    assert_eq!(cells, [10_000.0, 8_000.0]);
    assert!(cells[0] * cells[1] <= polyfly_planner::scene::MAX_ASTAR_CELLS);
}

#[test]
fn astar_blocking_work_above_the_limit() {
    let text = edit(
        "resolution = 0.1\nclearance = 0.2",
        "resolution = 0.001\nclearance = 1000.0",
    );
    rejects(
        "blocking_limit",
        &text,
        "planner.guess.clearance",
        "clearance = 1000.0",
        "limit of 1e9",
    );
}

#[test]
fn a_missing_guess_table_is_reported_at_the_planner_table() {
    // The default 0.1 m step on a 10⁶ m box: the key is not in the file.
    let text = edit(
        "position_max = [4.0, 2.0, 0.5]",
        "position_max = [1000000.0, 2.0, 0.5]",
    )
    .replacen(
        "[planner.guess]\nmethod = \"astar\"\nresolution = 0.1\nclearance = 0.2\n",
        "",
        1,
    );
    rejects(
        "grid_default_step",
        &text,
        "planner.guess.resolution",
        "[planner]",
        "A* grid",
    );
}

/// Every bundled scene is far inside the limits (the docs' table quotes these numbers).
#[test]
fn bundled_scenes_are_far_inside_the_size_limits() {
    use polyfly_planner::scene::{astar_blocking_work, astar_grid_cells, collision_blocks};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes");
    let (mut knots, mut blocks, mut cells, mut work, mut seen) = (0, 0, 0.0_f64, 0.0_f64, 0);
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let s = load_scene(&path).unwrap();
        let c = astar_grid_cells(&s);
        knots = knots.max(s.planner.knots);
        blocks = blocks.max(collision_blocks(s.planner.knots, s.obstacles.len()));
        cells = cells.max(c[0] * c[1]);
        work = work.max(astar_blocking_work(&s));
        seen += 1;
    }
    assert!(seen >= 12);
    assert_eq!((knots, blocks, cells), (100, 1_800, 3_600.0));
    assert!(work <= 1e5, "{work}");
}

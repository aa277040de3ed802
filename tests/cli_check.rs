//! `polyfly check`: every bundled scene is valid (exit 0, one line each); a broken
//! scene gives exit 4 with a message naming the file, the key and the line.

use std::path::PathBuf;
use std::process::{Command, Output};

fn polyfly(args: &[String]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polyfly"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the polyfly binary runs")
}

fn bundled_scenes() -> Vec<String> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let mut v: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml" || e == "json"))
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn temp_scene(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polyfly-cli-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn every_bundled_scene_checks() {
    let mut args = vec!["check".to_string()];
    let scenes = bundled_scenes();
    assert!(scenes.len() >= 12, "only {} bundled scenes", scenes.len());
    args.extend(scenes.iter().cloned());
    let out = polyfly(&args);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "stdout {stdout} stderr {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(stdout.lines().count(), scenes.len(), "{stdout}");
    for (line, scene) in stdout.lines().zip(&scenes) {
        assert!(
            line.starts_with("ok ") && line.contains(scene.as_str()),
            "{line}"
        );
    }
}

#[test]
fn a_broken_scene_fails_with_file_key_and_line() {
    let good = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes/maze_2.toml"),
    )
    .unwrap();
    let bad_text = good.replacen("knots = 50", "knots = -3", 1);
    assert_ne!(bad_text, good);
    let line = bad_text
        .lines()
        .position(|l| l.contains("knots = -3"))
        .unwrap()
        + 1;
    let bad = temp_scene("bad_knots.toml", &bad_text);
    let maze_1 = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes/maze_1.toml");
    let out = polyfly(&[
        "check".into(),
        bad.to_string_lossy().into_owned(),
        maze_1.to_string_lossy().into_owned(),
    ]);
    assert_eq!(out.status.code(), Some(4));
    let err = String::from_utf8_lossy(&out.stderr);
    let want = format!("{}:{line}: key `planner.knots`", bad.display());
    assert!(err.contains(&want), "stderr `{err}` lacks `{want}`");
    // The valid scene after it is still checked.
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout
            .lines()
            .any(|l| l.starts_with("ok ") && l.contains("maze_1")),
        "{stdout}"
    );
}

#[test]
fn a_missing_scene_fails_with_code_4() {
    let out = polyfly(&["check".into(), "/nonexistent/none.toml".into()]);
    assert_eq!(out.status.code(), Some(4));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/none.toml"));
}

#[test]
fn a_json_scene_checks() {
    let text = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes/maze_7.toml"),
    )
    .unwrap();
    let value: toml::Value = toml::from_str(&text).unwrap();
    let json = temp_scene(
        "maze_7_copy.json",
        &serde_json::to_string_pretty(&value).unwrap(),
    );
    let out = polyfly(&["check".into(), json.to_string_lossy().into_owned()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.starts_with("ok ") && stdout.contains("`maze_7`"),
        "{stdout}"
    );
}

#[test]
fn a_scene_without_an_astar_path_fails_check() {
    // A wall across the whole y range: A* finds no path.
    let text = r#"format = "polyfly-scene/1"
[start]
position = [0.0, 0.0, 0.0]
[goal]
position = [3.0, 0.0, 0.0]
[limits]
position_min = [-1.0, -1.0, 0.0]
position_max = [4.0, 1.0, 0.5]
[[obstacle]]
center = [1.5, 0.0, 0.0]
size = [0.2, 2.2, 3.0]
"#;
    let path = temp_scene("no_path.toml", text);
    let out = polyfly(&["check".into(), path.to_string_lossy().into_owned()]);
    assert_eq!(out.status.code(), Some(4));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("planner.guess.clearance") && err.contains("no_path.toml"),
        "{err}"
    );
}

/// Every validation rule, through the binary: exit 4, the file, the line and the key
/// (or the obstacle and the part) in the message, and no panic.
#[test]
fn every_rule_exits_4_with_file_line_and_key() {
    let base = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes/maze_2.toml"),
    )
    .unwrap();
    // (what is broken, replace this, by this, key, needle of the reported line)
    let cases: [(&str, &str, &str, &str, &str); 22] = [
        (
            "unknown key",
            "time_weight = 6000.0",
            "time_wieght = 6000.0",
            "planner.time_wieght",
            "time_wieght",
        ),
        (
            "wrong length",
            "position = [3.5, 0.0, 0.0]",
            "position = [3.5, 0.0]",
            "goal.position",
            "[3.5, 0.0]",
        ),
        (
            "nan",
            "position = [0.0, 0.0, 0.0]",
            "position = [nan, 0.0, 0.0]",
            "start.position",
            "nan",
        ),
        (
            "inf",
            "margin = 0.1",
            "margin = inf",
            "planner.margin",
            "margin = inf",
        ),
        (
            "negative size",
            "size = [3.0, 0.2, 3.0]",
            "size = [3.0, -0.2, 3.0]",
            "obstacle[0].size",
            "-0.2",
        ),
        (
            "zero extent",
            "payload_half_extents = [0.05, 0.05, 0.05]",
            "payload_half_extents = [0.05, 0.0, 0.05]",
            "robot.payload_half_extents",
            "payload_half_extents",
        ),
        (
            "negative mass",
            "quad_mass = 0.715",
            "quad_mass = -0.715",
            "robot.quad_mass",
            "quad_mass",
        ),
        (
            "zero cable",
            "cable_length = 0.567",
            "cable_length = 0.0",
            "robot.cable_length",
            "cable_length",
        ),
        (
            "zero knots",
            "knots = 50",
            "knots = 0",
            "planner.knots",
            "knots",
        ),
        (
            "zero dt_min",
            "dt_min = 0.01",
            "dt_min = 0.0",
            "planner.dt_min",
            "dt_min",
        ),
        (
            "dt order",
            "dt_max = 0.2",
            "dt_max = 0.005",
            "planner.dt_max",
            "dt_max = 0.005",
        ),
        (
            "zero velocity",
            "velocity = 5.0",
            "velocity = 0.0",
            "limits.velocity",
            "velocity",
        ),
        (
            "negative acceleration",
            "acceleration = 3.0",
            "acceleration = -3.0",
            "limits.acceleration",
            "acceleration",
        ),
        (
            "zero jerk",
            "jerk = 10.0",
            "jerk = [10.0, 0.0, 10.0]",
            "limits.jerk",
            "jerk",
        ),
        (
            "inverted box",
            "position_max = [5.0, 3.0, 0.5]",
            "position_max = [5.0, 3.0, -0.5]",
            "limits.position_max",
            "position_max",
        ),
        (
            "start outside",
            "position = [0.0, 0.0, 0.0]",
            "position = [-2.0, 0.0, 0.0]",
            "start.position",
            "[-2.0, 0.0, 0.0]",
        ),
        (
            "goal outside",
            "position = [3.5, 0.0, 0.0]",
            "position = [3.5, 0.0, 0.9]",
            "goal.position",
            "[3.5, 0.0, 0.9]",
        ),
        (
            "start collides",
            "position = [0.0, 0.0, 0.0]",
            "position = [0.0, 0.35, 0.0]",
            "start.position",
            "[0.0, 0.35, 0.0]",
        ),
        (
            "goal collides",
            "position = [3.5, 0.0, 0.0]",
            "position = [2.65, 0.0, 0.0]",
            "goal.position",
            "[2.65, 0.0, 0.0]",
        ),
        (
            "missing waypoints",
            "method = \"astar\"",
            "method = \"waypoints\"",
            "planner.guess.waypoints",
            "[planner.guess]",
        ),
        (
            "wrong format",
            "format = \"polyfly-scene/1\"",
            "format = \"polyfly-scene/0\"",
            "format",
            "format",
        ),
        (
            "unknown method",
            "method = \"astar\"",
            "method = \"dijkstra\"",
            "planner.guess.method",
            "method",
        ),
    ];
    for (i, (what, from, to, key, needle)) in cases.iter().enumerate() {
        assert!(base.contains(from), "{what}: maze_2.toml has no `{from}`");
        let text = base.replacen(from, to, 1);
        let line = text.lines().position(|l| l.contains(needle)).unwrap() + 1;
        let path = temp_scene(&format!("rule_{i}.toml"), &text);
        let out = polyfly(&["check".into(), path.to_string_lossy().into_owned()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(4), "{what}: {err}");
        assert!(!err.contains("panicked"), "{what}: {err}");
        let want = format!("{}:{line}: key `{key}`", path.display());
        assert!(err.contains(&want), "{what}: stderr `{err}` lacks `{want}`");
    }
}

/// Empty and unbounded polytopes through the binary.
#[test]
fn broken_polytopes_exit_4() {
    let base = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes/maze_1.toml"),
    )
    .unwrap();
    let slab =
        |a: &str, b: &str| format!("{base}\n[[obstacle]]\nname = \"slab\"\na = {a}\nb = {b}\n");
    let six = "[[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]";
    for (tag, text, says) in [
        (
            "empty",
            slab(six, "[4.5, -4.6, 1.0, 1.0, 3.0, 0.0]"),
            "empty",
        ),
        (
            "unbounded",
            slab(
                "[[1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]",
                "[4.5, 1.0, 1.0, 3.0, 0.0]",
            ),
            "unbounded",
        ),
    ] {
        let path = temp_scene(&format!("poly_{tag}.toml"), &text);
        let out = polyfly(&["check".into(), path.to_string_lossy().into_owned()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(4), "{tag}: {err}");
        assert!(
            err.contains("slab") && err.contains(says) && err.contains(&*path.to_string_lossy()),
            "{tag}: {err}"
        );
        let n = base.matches("[[obstacle]]").count();
        assert!(
            err.contains(&format!("key `obstacle[{n}]`")),
            "{tag}: {err}"
        );
    }
}

/// maze_2 with `extra` obstacles far from the start and the goal (each a 0.1 m cube at
/// y = 2.8, x = −0.9 + 0.1·k, inside the position box).
fn maze_2_with_obstacles(extra: usize) -> String {
    let mut text = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes/maze_2.toml"),
    )
    .unwrap();
    for k in 0..extra {
        text.push_str(&format!(
            "\n[[obstacle]]\ncenter = [{:.2}, 2.8, 2.0]\nsize = [0.05, 0.05, 0.05]\n",
            -0.9 + 0.1 * k as f64
        ));
    }
    text
}

/// The size limits of docs/scene-format.md ("Size limits"): each exits 4 quickly (no
/// allocation failure, no endless run), naming the file, the line, the key and the limit,
/// for `check` and for `plan`.
#[test]
fn problems_too_large_for_memory_exit_4_naming_the_key_and_the_limit() {
    let base = maze_2_with_obstacles(0);
    // (what, replace, by, key, needle of the reported line, words of the message)
    type Case<'a> = (&'a str, &'a str, &'a str, &'a str, &'a str, &'a [&'a str]);
    let cases: [Case<'_>; 4] = [
        (
            "A* grid",
            "resolution = 0.1",
            "resolution = 1e-7",
            "planner.guess.resolution",
            "resolution = 1e-7",
            &["A* grid", "cells", "limit of 1e8"],
        ),
        (
            "knots",
            "knots = 50",
            "knots = 100000000",
            "planner.knots",
            "knots = 100000000",
            &["100000000 knots", "limit of 10000"],
        ),
        (
            "A* blocking",
            "clearance = 0.2",
            "clearance = 1000.0\nresolution = 0.001",
            "planner.guess.clearance",
            "clearance = 1000.0",
            &["distance tests", "limit of 1e9"],
        ),
        (
            "A* grid at the default step but a huge box",
            "position_max = [5.0, 3.0, 0.5]",
            "position_max = [1000000.0, 3.0, 0.5]",
            "planner.guess.resolution",
            "resolution = 0.1",
            &["A* grid", "limit of 1e8"],
        ),
    ];
    for (i, (what, from, to, key, needle, words)) in cases.iter().enumerate() {
        let mut text = base.replacen(from, to, 1);
        if *what == "A* blocking" {
            // The new step follows the clearance: drop the old one.
            text = text.replacen("resolution = 0.1\n", "", 1);
        }
        assert_ne!(text, base, "{what}");
        let line = text.lines().position(|l| l.contains(needle)).unwrap() + 1;
        let path = temp_scene(&format!("size_{i}.toml"), &text);
        for command in ["check", "plan"] {
            let started = std::time::Instant::now();
            let out = polyfly(&[command.into(), path.to_string_lossy().into_owned()]);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(4), "{what} ({command}): {err}");
            assert!(
                started.elapsed().as_secs() < 20,
                "{what} ({command}): {:?}",
                started.elapsed()
            );
            let want = format!("{}:{line}: key `{key}`", path.display());
            assert!(err.contains(&want), "{what}: `{err}` lacks `{want}`");
            for w in *words {
                assert!(err.contains(w), "{what}: `{err}` lacks `{w}`");
            }
        }
    }
}

/// Knots × robot parts × obstacles is bounded too: 6000 knots pass with maze_2's 3
/// obstacles but not with 20 more.
#[test]
fn too_many_collision_blocks_exit_4_naming_the_knots() {
    let few = maze_2_with_obstacles(0).replacen("knots = 50", "knots = 6000", 1);
    let many = maze_2_with_obstacles(20).replacen("knots = 50", "knots = 6000", 1);
    let ok = temp_scene("blocks_ok.toml", &few);
    let out = polyfly(&["check".into(), ok.to_string_lossy().into_owned()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let bad = temp_scene("blocks_bad.toml", &many);
    let out = polyfly(&["check".into(), bad.to_string_lossy().into_owned()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "{err}");
    let line = many
        .lines()
        .position(|l| l.contains("knots = 6000"))
        .unwrap()
        + 1;
    let want = format!("{}:{line}: key `planner.knots`", bad.display());
    assert!(err.contains(&want), "`{err}` lacks `{want}`");
    assert!(
        err.contains("23 obstacles") && err.contains("limit of 300000"),
        "{err}"
    );
}

/// `plan --knots N` is held to the same limits, naming the flag.
#[test]
fn plan_knots_above_the_limit_exits_4_naming_the_flag() {
    let out = polyfly(&[
        "plan".into(),
        "scenes/maze_7.toml".into(),
        "--knots".into(),
        "100000000".into(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "{err}");
    assert!(
        err.contains("--knots 100000000") && err.contains("limit of 10000"),
        "{err}"
    );
}

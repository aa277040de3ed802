//! `polyfly plan`: the `--json` object, the `--out` files, the exit codes 0 / 3 / 4,
//! `-v`, and bit-identical results for the same seed.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

#[allow(dead_code)]
mod common;

/// A small scene (one post, N = 20) that plans in well under a second.
const TINY: &str = r#"format = "polyfly-scene/1"
name = "tiny"
[start]
position = [0.0, 0.0, 0.0]
[goal]
position = [2.0, 0.0, 0.0]
[limits]
position_min = [-1.0, -1.5, 0.0]
position_max = [3.0, 1.5, 0.5]
[planner]
knots = 20
time_weight = 2000.0
[[obstacle]]
name = "post"
center = [1.0, 0.3, 0.0]
size = [0.2, 0.6, 3.0]
"#;

fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polyfly-cli-plan-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn tiny_scene(test: &str) -> PathBuf {
    let path = temp_dir(test).join("tiny.toml");
    std::fs::write(&path, TINY).unwrap();
    path
}

fn polyfly<P: AsRef<std::ffi::OsStr>>(args: &[P]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polyfly"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the polyfly binary runs")
}

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

fn stdout_json(out: &Output) -> Value {
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1, "stdout is not exactly one line: {text}");
    let v: Value = serde_json::from_str(lines[0]).expect("stdout is JSON");
    assert!(v.is_object());
    v
}

fn vec3s(v: &Value) -> Vec<[f64; 3]> {
    serde_json::from_value(v.clone()).unwrap()
}

fn floats(v: &Value) -> Vec<f64> {
    serde_json::from_value(v.clone()).unwrap()
}

/// Checks trajectory.json against the summary and itself; returns N.
fn check_trajectory_json(dir: &Path, summary: &Value) -> usize {
    let text = std::fs::read_to_string(dir.join("trajectory.json")).unwrap();
    let t: Value = serde_json::from_str(&text).unwrap();
    for key in ["scene", "model", "status"] {
        assert_eq!(t[key], summary[key], "{key}");
    }
    let dt = floats(&t["dt"]);
    let n = dt.len();
    assert!(n >= 2);
    let times = floats(&t["t"]);
    assert_eq!(times.len(), n + 1);
    assert_eq!(times[0], 0.0);
    for k in 0..n {
        assert!(
            (times[k + 1] - times[k] - dt[k]).abs() < 1e-12,
            "t is not the sum of dt"
        );
    }
    for key in [
        "payload_position",
        "payload_velocity",
        "payload_acceleration",
        "cable_direction",
        "quad_position",
    ] {
        assert_eq!(vec3s(&t[key]).len(), n + 1, "{key}");
    }
    assert_eq!(vec3s(&t["jerk"]).len(), n);
    let quats: Vec<[f64; 4]> = serde_json::from_value(t["quad_attitude_wxyz"].clone()).unwrap();
    assert_eq!(quats.len(), n + 1);
    for q in &quats {
        let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-9, "quaternion norm {norm}");
    }
    for c in vec3s(&t["cable_direction"]) {
        let norm = c.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((norm - 1.0).abs() < 1e-9, "cable direction norm {norm}");
    }
    let total: f64 = dt.iter().sum();
    assert!((summary["duration_s"].as_f64().unwrap() - total).abs() < 1e-9);
    let p = vec3s(&t["payload_position"]);
    let length: f64 = p
        .windows(2)
        .map(|w| {
            (0..3)
                .map(|k| (w[1][k] - w[0][k]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .sum();
    assert!((summary["path_length_m"].as_f64().unwrap() - length).abs() < 1e-9);
    n
}

/// Checks trajectory.csv: header, uniform times from 0 to T, and every row equal to
/// the exact ZOH-jerk state computed from the JSON knots; for a dynamically feasible
/// plan (`feasible`) the last row is also the last knot.
fn check_trajectory_csv(dir: &Path, feasible: bool) {
    let t: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("trajectory.json")).unwrap())
            .unwrap();
    let (times, p, v, a, u) = (
        floats(&t["t"]),
        vec3s(&t["payload_position"]),
        vec3s(&t["payload_velocity"]),
        vec3s(&t["payload_acceleration"]),
        vec3s(&t["jerk"]),
    );
    let n = u.len();
    let mut reader = csv::Reader::from_path(dir.join("trajectory.csv")).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(header[0], "t");
    assert_eq!(&header[1..4], ["x", "y", "z"]);
    let rows: Vec<Vec<f64>> = reader
        .records()
        .map(|r| {
            r.unwrap()
                .iter()
                .map(|x| x.parse::<f64>().unwrap())
                .collect()
        })
        .collect();
    assert!(rows.len() >= 3);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    let total = times[n];
    assert_eq!(rows[0][0], 0.0);
    assert!((rows[rows.len() - 1][0] - total).abs() < 1e-12);
    let spacing = total / (rows.len() - 1) as f64;
    assert!(spacing <= 0.01 + 1e-12, "spacing {spacing}");
    for (k, row) in rows.iter().enumerate() {
        assert!(
            (row[0] - k as f64 * spacing).abs() < 1e-9,
            "row {k} not uniform"
        );
        let time = row[0];
        let i = (0..n).rev().find(|&i| times[i] <= time).unwrap_or(0);
        let tau = time - times[i];
        for c in 0..3 {
            let pos =
                p[i][c] + v[i][c] * tau + a[i][c] * tau * tau / 2.0 + u[i][c] * tau.powi(3) / 6.0;
            let vel = v[i][c] + a[i][c] * tau + u[i][c] * tau * tau / 2.0;
            let acc = a[i][c] + u[i][c] * tau;
            assert!((row[1 + c] - pos).abs() < 1e-9, "row {k} position");
            assert!((row[4 + c] - vel).abs() < 1e-9, "row {k} velocity");
            assert!((row[7 + c] - acc).abs() < 1e-9, "row {k} acceleration");
        }
    }
    // The last row is the last knot (integrating the last step reaches it).
    let last = &rows[rows.len() - 1];
    for c in (0..3).filter(|_| feasible) {
        assert!((last[1 + c] - p[n][c]).abs() < 1e-7, "last row vs knot N");
    }
}

#[test]
fn plan_json_and_out_files() {
    let scene = tiny_scene("json");
    let out_dir = temp_dir("json-out");
    let out = polyfly(&[
        "plan".into(),
        s(&scene),
        "--json".into(),
        "--out".into(),
        s(&out_dir),
    ]);
    let summary = stdout_json(&out);
    for key in common::SUMMARY_KEYS {
        assert!(
            summary.get(key).is_some(),
            "--json lacks `{key}`: {summary}"
        );
    }
    assert_eq!(
        summary.as_object().unwrap().len(),
        common::SUMMARY_KEYS.len(),
        "{summary}"
    );
    assert_eq!(summary["scene"], "tiny");
    assert_eq!(summary["model"], "polyfly");
    // Our solver factorizes at least once per iteration, and the time split is
    // part of the solver time.
    let iterations = summary["iterations"].as_u64().unwrap();
    let factorizations = summary["factorizations"].as_u64().unwrap();
    assert!(factorizations >= iterations, "{summary}");
    let split =
        summary["evaluation_s"].as_f64().unwrap() + summary["linear_algebra_s"].as_f64().unwrap();
    assert!(
        split <= summary["solver_time_s"].as_f64().unwrap() + 1e-9,
        "{summary}"
    );
    // The front end (guess, warm start) and the solves are disjoint parts of the
    // plan call, and the tiny scene's obstacles give the warm start work to do.
    let part = |key: &str| summary[key].as_f64().unwrap();
    assert!(part("warm_start_time_s") > 0.0, "{summary}");
    assert!(part("guess_time_s") >= 0.0, "{summary}");
    assert!(
        part("guess_time_s") + part("warm_start_time_s") + part("solver_time_s")
            <= part("total_time_s") + 1e-9,
        "{summary}"
    );
    let status = summary["status"].as_str().unwrap();
    let expected_code = if status == "solved" || status == "acceptable" {
        0
    } else {
        3
    };
    assert_eq!(out.status.code(), Some(expected_code), "status {status}");
    // Decided by the certificate, which is never above the sampled minimum.
    let certified = summary["certified_clearance_m"]
        .as_f64()
        .unwrap_or(f64::INFINITY);
    let sampled = summary["min_clearance_continuous_m"]
        .as_f64()
        .unwrap_or(f64::INFINITY);
    assert_eq!(
        summary["collision_free"].as_bool().unwrap(),
        certified > 0.0
    );
    assert!(certified <= sampled, "{summary}");
    let n = check_trajectory_json(&out_dir, &summary);
    assert_eq!(n, 20);
    check_trajectory_csv(&out_dir, expected_code == 0);
    // The pictures, the convergence plot (from the solver's history) among them.
    for file in [
        "top_view.svg",
        "side_view.svg",
        "profiles.svg",
        "convergence.svg",
        "view.html",
        "ros_trajectory.json",
    ] {
        assert!(out_dir.join(file).is_file(), "--out lacks {file}");
    }
}

#[test]
fn the_tiny_scene_is_solved() {
    let scene = tiny_scene("solved");
    let out = polyfly(&["plan".into(), s(&scene), "--json".into()]);
    let summary = stdout_json(&out);
    assert_eq!(summary["status"], "solved", "{summary}");
    assert_eq!(out.status.code(), Some(0));
    assert!(
        summary["min_clearance_knots_m"].as_f64().unwrap() >= 0.1 - 1e-6,
        "{summary}"
    );
}

#[test]
fn a_stopped_solver_exits_3_and_still_writes_the_outputs() {
    let scene = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes/maze_2.toml");
    let out_dir = temp_dir("stopped");
    let out = polyfly(&[
        "plan".into(),
        s(&scene),
        "--max-iter".into(),
        "2".into(),
        "--json".into(),
        "--out".into(),
        s(&out_dir),
    ]);
    assert_eq!(
        out.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary = stdout_json(&out);
    assert_eq!(summary["status"], "max_iterations");
    assert_eq!(summary["iterations"], 2);
    assert_eq!(check_trajectory_json(&out_dir, &summary), 50);
    check_trajectory_csv(&out_dir, false);
}

#[test]
fn the_default_output_is_a_readable_summary_and_v_adds_the_iteration_table() {
    let scene = tiny_scene("summary");
    let plain = polyfly(&["plan".into(), s(&scene), "--max-iter".into(), "3".into()]);
    let text = String::from_utf8_lossy(&plain.stdout);
    assert_eq!(plain.status.code(), Some(3));
    for word in [
        "tiny",
        "max_iterations",
        "flight time",
        "clearance",
        "iterations",
    ] {
        assert!(text.contains(word), "summary lacks `{word}`: {text}");
    }
    assert!(
        !text.contains("inf_pr"),
        "the iteration table without -v: {text}"
    );
    let verbose = polyfly(&[
        "plan".into(),
        s(&scene),
        "--max-iter".into(),
        "3".into(),
        "-v".into(),
    ]);
    let text = String::from_utf8_lossy(&verbose.stdout);
    assert!(
        text.contains("inf_pr") && text.contains("flight time"),
        "{text}"
    );
}

#[test]
fn the_same_seed_gives_a_bit_identical_trajectory() {
    let scene = tiny_scene("seed");
    let run = |seed: &str, tag: &str| {
        let dir = temp_dir(&format!("seed-{tag}"));
        let out = polyfly(&[
            "plan".into(),
            s(&scene),
            "--seed".into(),
            seed.to_string(),
            "--max-iter".into(),
            "40".into(),
            "--json".into(),
            "--out".into(),
            s(&dir),
        ]);
        assert!(matches!(out.status.code(), Some(0 | 3)));
        let mut t: Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("trajectory.json")).unwrap())
                .unwrap();
        // Everything but the wall time must repeat.
        t.as_object_mut().unwrap().remove("solve_time_s");
        t
    };
    let (a, b, c) = (run("7", "a"), run("7", "b"), run("8", "c"));
    assert_eq!(a, b, "same seed, different trajectory.json");
    assert_ne!(
        a["guess_position"], c["guess_position"],
        "seeds 7 and 8 gave the same guess"
    );
}

fn assert_invalid(args: Vec<String>, says: &[&str]) {
    let out = polyfly(&args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "{args:?}: {err}");
    for word in says {
        assert!(
            err.contains(word),
            "{args:?}: stderr `{err}` lacks `{word}`"
        );
    }
    assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
}

#[test]
fn a_broken_scene_exits_4_naming_file_key_and_line() {
    let dir = temp_dir("broken");
    let bad = dir.join("bad.toml");
    let text = TINY.replace("size = [0.2, 0.6, 3.0]", "size = [0.2, -0.6, 3.0]");
    std::fs::write(&bad, &text).unwrap();
    let line = text.lines().position(|l| l.contains("-0.6")).unwrap() + 1;
    assert_invalid(
        vec!["plan".into(), s(&bad), "--json".into()],
        &[&format!("{}:{line}", bad.display()), "obstacle[0].size"],
    );
    // An unknown key, and a start in collision (naming obstacle and part).
    std::fs::write(&bad, TINY.replace("knots = 20", "knotz = 20")).unwrap();
    assert_invalid(
        vec!["plan".into(), s(&bad)],
        &["planner.knotz", "unknown field"],
    );
    std::fs::write(
        &bad,
        TINY.replace("center = [1.0, 0.3, 0.0]", "center = [0.0, 0.1, 0.0]"),
    )
    .unwrap();
    assert_invalid(
        vec!["plan".into(), s(&bad)],
        &["start.position", "post", "payload"],
    );
}

#[test]
fn a_scene_without_an_astar_path_exits_4() {
    let dir = temp_dir("no-path");
    let bad = dir.join("wall.toml");
    // The post becomes a wall across the whole y range.
    std::fs::write(
        &bad,
        TINY.replace("size = [0.2, 0.6, 3.0]", "size = [0.2, 4.0, 3.0]")
            .replace("center = [1.0, 0.3, 0.0]", "center = [1.0, 0.0, 0.0]"),
    )
    .unwrap();
    assert_invalid(
        vec!["plan".into(), s(&bad)],
        &["wall.toml", "planner.guess.clearance"],
    );
}

#[test]
fn out_of_range_flags_exit_4_naming_the_flag() {
    let scene = tiny_scene("flags");
    assert_invalid(
        vec!["plan".into(), s(&scene), "--knots".into(), "1".into()],
        &["--knots"],
    );
    assert_invalid(
        vec!["plan".into(), s(&scene), "--time-weight=-1".into()],
        &["--time-weight"],
    );
    assert_invalid(
        vec!["plan".into(), s(&scene), "--guess-weight=NaN".into()],
        &["--guess-weight"],
    );
    assert_invalid(
        vec!["plan".into(), s(&scene), "--max-iter".into(), "0".into()],
        &["--max-iter"],
    );
}

#[test]
fn an_unwritable_out_dir_exits_1() {
    let scene = tiny_scene("unwritable");
    // A regular file where the directory should be.
    let file = temp_dir("unwritable-out").join("not_a_dir");
    std::fs::write(&file, "x").unwrap();
    let out = polyfly(&[
        "plan".into(),
        s(&scene),
        "--max-iter".into(),
        "1".into(),
        "--out".into(),
        s(&file.join("sub")),
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not_a_dir"));
}

#[test]
fn velocity_init_flags_change_the_start_point_only() {
    // After one iteration the iterate still shows the start point: the velocity
    // initialisation changes the velocities, not the guess positions.
    let scene = tiny_scene("vinit");
    let run = |extra: &[&str], tag: &str| {
        let dir = temp_dir(&format!("vinit-{tag}"));
        let mut args: Vec<String> = vec![
            "plan".into(),
            s(&scene),
            "--max-iter".into(),
            "1".into(),
            "--out".into(),
            s(&dir),
        ];
        args.extend(extra.iter().map(|x| x.to_string()));
        let out = polyfly(&args);
        assert_eq!(
            out.status.code(),
            Some(3),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let t: Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("trajectory.json")).unwrap())
                .unwrap();
        t
    };
    let code = run(&[], "code");
    let zero = run(&["--no-velocity-init"], "zero");
    let paper = run(&["--velocity-init", "paper"], "paper");
    assert_eq!(code["guess_position"], zero["guess_position"]);
    assert_eq!(code["guess_position"], paper["guess_position"]);
    assert_ne!(code["payload_velocity"], zero["payload_velocity"]);
    assert_ne!(code["payload_velocity"], paper["payload_velocity"]);
    let both = polyfly(&[
        "plan".to_string(),
        s(&scene),
        "--no-velocity-init".into(),
        "--velocity-init".into(),
        "code".into(),
    ]);
    assert_eq!(
        both.status.code(),
        Some(2),
        "conflicting flags are a usage error"
    );
}

/// `--solver-option NAME=VALUE` reaches the solver of `plan` and of every `bench`
/// run (here `max_iter` over `--max-iter`); an unknown name, a bad value or a word
/// without `=` exits 4 naming it.
#[test]
fn solver_options_reach_the_solver_and_bad_ones_exit_4() {
    let scene = tiny_scene("solver-option");
    let out = polyfly(&[
        "plan".into(),
        s(&scene),
        "--json".into(),
        "--solver-option".into(),
        "max_iter=3".into(),
    ]);
    let summary: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(summary["iterations"], 3, "{summary}");
    assert_eq!(summary["status"], "max_iterations", "{summary}");
    assert_eq!(out.status.code(), Some(3));
    let out = polyfly(&[
        "bench".into(),
        s(&scene),
        "--json".into(),
        "--solver-option".into(),
        "max_iter=2".into(),
    ]);
    let line: Value = serde_json::from_slice(
        out.stdout
            .split(|b| *b == b'\n')
            .find(|l| !l.is_empty())
            .unwrap(),
    )
    .unwrap();
    assert_eq!(line["iterations"], 2, "{line}");
    for (word, needle) in [
        ("bogus_option=1", "bogus_option"),
        ("tol=-1", "tol"),
        ("mu_oracle=sometimes", "mu_oracle"),
        ("tol", "NAME=VALUE"),
    ] {
        for command in ["plan", "bench"] {
            let out = polyfly(&[
                command.into(),
                s(&scene),
                "--solver-option".into(),
                word.into(),
            ]);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(4), "{command} {word}: {err}");
            assert!(err.contains(needle), "{command} {word}: {err}");
        }
    }
}

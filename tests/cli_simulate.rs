//! `polyfly simulate`: fly a plan of maze_7 (`plan --out`) in closed loop, check the
//! `--json` object, the `--out` files, reproducibility, and exit code 4 for bad files
//! and flags.

mod common;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use common::polyfly;

fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "polyfly-cli-simulate-{}-{test}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// maze_7 planned once per test binary; the path of its trajectory.json.
fn planned() -> &'static Path {
    static PLAN: OnceLock<PathBuf> = OnceLock::new();
    PLAN.get_or_init(|| {
        let dir = temp_dir("plan");
        let out = polyfly(&["plan", "scenes/maze_7.toml", "--out", dir.to_str().unwrap()]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        dir.join("trajectory.json")
    })
}

fn simulate_json(extra: &[&str]) -> (Option<i32>, serde_json::Value) {
    let traj = planned().to_str().unwrap().to_string();
    let mut args = vec!["simulate", traj.as_str(), "--json"];
    args.extend_from_slice(extra);
    let out = polyfly(&args);
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert_eq!(stdout.lines().count(), 1, "one JSON object: {stdout}");
    (out.status.code(), serde_json::from_str(&stdout).unwrap())
}

#[test]
fn simulate_json_reports_the_tracking_of_maze_7() {
    let (code, v) = simulate_json(&[]);
    let status = v["status"].as_str().unwrap();
    assert!(
        ["tracked", "slack_cable", "diverged", "saturated"].contains(&status),
        "{status}"
    );
    assert_eq!(code, Some(if status == "tracked" { 0 } else { 3 }));
    for key in [
        "payload_error_mean_m",
        "payload_error_max_m",
        "quad_error_mean_m",
        "quad_error_max_m",
        "payload_error_mean_x_m",
        "payload_error_mean_y_m",
        "payload_error_mean_z_m",
        "quad_error_mean_x_m",
        "quad_error_mean_y_m",
        "quad_error_mean_z_m",
        "min_cable_tension_n",
        "saturated_fraction",
        "executed_min_clearance_m",
        "duration_s",
        "flown_s",
    ] {
        assert!(
            v[key].as_f64().is_some_and(f64::is_finite),
            "{key}: {}",
            v[key]
        );
    }
    let f = |k: &str| v[k].as_f64().unwrap();
    // The nominal flight goes to the end, taut, and within a few centimetres.
    assert_ne!(status, "diverged");
    assert_ne!(status, "slack_cable");
    assert_eq!(f("flown_s"), f("duration_s"));
    assert!(f("min_cable_tension_n") > 0.0);
    assert!(f("payload_error_mean_m") < 0.05, "{v}");
    assert!(f("payload_error_max_m") < 0.10, "{v}");
    assert!(f("payload_error_mean_m") <= f("payload_error_max_m"));
    let axes =
        f("payload_error_mean_x_m") + f("payload_error_mean_y_m") + f("payload_error_mean_z_m");
    assert!(axes >= f("payload_error_mean_m") - 1e-12);
    assert!((0.0..=1.0).contains(&f("saturated_fraction")));
    // The plan is certified 0.1 m from the walls; the flown bodies stay clear.
    assert!(f("executed_min_clearance_m") > 0.0, "{v}");
    assert!(f("executed_min_clearance_m") < 0.5, "{v}");
    assert!(v["executed_clearance_obstacle"].is_string());
}

#[test]
fn disturbances_are_seeded_and_felt() {
    let (_, a) = simulate_json(&["--payload-mass-scale", "1.1", "--gust", "1", "--seed", "3"]);
    let (_, b) = simulate_json(&["--payload-mass-scale", "1.1", "--gust", "1", "--seed", "3"]);
    assert_eq!(a, b);
    let (_, nominal) = simulate_json(&[]);
    let (_, c) = simulate_json(&["--wind", "0.5,-0.3,0", "--noise", "0.001", "--seed", "4"]);
    let e = |v: &serde_json::Value| v["payload_error_mean_m"].as_f64().unwrap();
    assert_ne!(e(&a), e(&nominal));
    assert_ne!(e(&c), e(&nominal));
    assert_eq!(a["payload_mass_scale"].as_f64(), Some(1.1));
    assert!(a["gust_start_s"].as_f64().is_some());
    assert_eq!(c["wind_n"], serde_json::json!([0.5, -0.3, 0.0]));
}

#[test]
fn out_writes_the_flown_trajectory_and_the_plots() {
    let dir = temp_dir("out");
    let traj = planned().to_str().unwrap().to_string();
    let out = polyfly(&["simulate", &traj, "--out", dir.to_str().unwrap()]);
    assert!(matches!(out.status.code(), Some(0) | Some(3)));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("payload error"), "{stdout}");
    let csv = std::fs::read_to_string(dir.join("flown.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "t");
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    // One row per 1 ms step over the 3.17 s flight.
    assert!(rows.len() > 3000, "{}", rows.len());
    assert!(rows.iter().all(|r| r.len() == header.len()));
    assert_eq!(rows[0][0], 0.0);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("flown.json")).unwrap()).unwrap();
    assert!(json["summary"]["status"].is_string());
    let n = json["t"].as_array().unwrap().len();
    assert!(n > 300);
    assert_eq!(json["payload_position"].as_array().unwrap().len(), n);
    assert_eq!(
        json["reference_payload_position"].as_array().unwrap().len(),
        n
    );
    for name in [
        "sim_top_view.svg",
        "sim_side_view.svg",
        "sim_errors.svg",
        "sim_tension.svg",
        "sim_rotors.svg",
    ] {
        let svg = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(
            svg.contains("<svg") && svg.trim_end().ends_with("</svg>"),
            "{name}"
        );
        assert!(svg.contains("<polyline"), "{name} has lines");
    }
}

fn expect_invalid(args: &[&str], says: &str) {
    let out = polyfly(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(4), "{args:?}: {stderr}");
    assert!(stderr.contains(says), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?}");
}

#[test]
fn bad_flags_exit_4() {
    let traj = planned().to_str().unwrap().to_string();
    let t = traj.as_str();
    expect_invalid(
        &["simulate", t, "--payload-mass-scale", "-1"],
        "--payload-mass-scale",
    );
    expect_invalid(
        &["simulate", t, "--payload-mass-scale", "NaN"],
        "--payload-mass-scale",
    );
    expect_invalid(&["simulate", t, "--wind", "1,2"], "--wind");
    expect_invalid(&["simulate", t, "--wind", "a,b,c"], "--wind");
    expect_invalid(&["simulate", t, "--wind", "0,inf,0"], "--wind");
    expect_invalid(&["simulate", t, "--gust", "-1"], "--gust");
    expect_invalid(&["simulate", t, "--noise", "NaN"], "--noise");
    expect_invalid(&["simulate", t, "--step", "0"], "--step");
    expect_invalid(&["simulate", t, "--step", "0.5"], "--step");
    expect_invalid(&["simulate", t, "--offset", "0,0"], "--offset");
}

#[test]
fn bad_files_exit_4() {
    let dir = temp_dir("bad");
    let missing = dir.join("missing.json");
    expect_invalid(&["simulate", missing.to_str().unwrap()], "missing.json");
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{\"scene\": \"maze_7\", \"dt\": [0.1,").unwrap();
    expect_invalid(&["simulate", broken.to_str().unwrap()], "broken.json");
    // A trajectory whose arrays disagree in length.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(planned()).unwrap()).unwrap();
    v["dt"].as_array_mut().unwrap().pop();
    let short = dir.join("short.json");
    std::fs::write(&short, v.to_string()).unwrap();
    expect_invalid(&["simulate", short.to_str().unwrap()], "trajectory");
    // A non-positive step duration.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(planned()).unwrap()).unwrap();
    v["dt"][3] = serde_json::json!(-0.01);
    let negative = dir.join("negative.json");
    std::fs::write(&negative, v.to_string()).unwrap();
    expect_invalid(&["simulate", negative.to_str().unwrap()], "negative.json");
    // No scene: neither the key nor --scene.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(planned()).unwrap()).unwrap();
    v.as_object_mut().unwrap().remove("scene_file");
    let sceneless = dir.join("sceneless.json");
    std::fs::write(&sceneless, v.to_string()).unwrap();
    expect_invalid(&["simulate", sceneless.to_str().unwrap()], "scene");
    // ... which --scene fixes.
    let out = polyfly(&[
        "simulate",
        sceneless.to_str().unwrap(),
        "--scene",
        "scenes/maze_7.toml",
        "--json",
    ]);
    assert!(
        matches!(out.status.code(), Some(0) | Some(3)),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn the_viewer_shows_the_flown_path_beside_the_plan() {
    let dir = temp_dir("viewer");
    let traj = planned().to_str().unwrap().to_string();
    let out = polyfly(&["simulate", &traj, "--out", dir.to_str().unwrap()]);
    assert!(matches!(out.status.code(), Some(0) | Some(3)));
    // simulate --out: flown_view.html, the plan's viewer with the flown path.
    let page = std::fs::read_to_string(dir.join("flown_view.html")).unwrap();
    assert!(page.contains("with the flown path"), "title");
    assert!(page.contains("\"flown\":{\"payload\":[["), "flown data");
    // render --flown: the plan's view.html with the same flown path.
    let render_dir = temp_dir("viewer-render");
    let flown = dir.join("flown.json");
    let out = polyfly(&[
        "render",
        &traj,
        "--flown",
        flown.to_str().unwrap(),
        "--out",
        render_dir.to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let view = std::fs::read_to_string(render_dir.join("view.html")).unwrap();
    assert!(view.contains("\"flown\":{\"payload\":[["), "flown data");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&flown).unwrap()).unwrap();
    let first = &json["payload_position"][0];
    let start = format!(
        "\"flown\":{{\"payload\":[[{},{},{}]",
        first[0], first[1], first[2]
    );
    assert!(
        view.contains(&start),
        "the flown path starts where flown.json does"
    );
    // Without --flown the page has no flown path.
    let plain_dir = temp_dir("viewer-plain");
    let out = polyfly(&["render", &traj, "--out", plain_dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let plain = std::fs::read_to_string(plain_dir.join("view.html")).unwrap();
    assert!(plain.contains("\"flown\":null"));
    // A missing or malformed flown file is exit 4, naming --flown.
    let short = dir.join("short.json");
    std::fs::write(
        &short,
        r#"{"t": [0.0, 1.0], "payload_position": [[0, 0, 0]], "quad_position": []}"#,
    )
    .unwrap();
    let not_json = dir.join("flown.csv");
    for bad in [dir.join("missing.json"), short, not_json] {
        let out = polyfly(&["render", &traj, "--flown", bad.to_str().unwrap()]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(4), "{stderr}");
        assert!(stderr.contains("--flown"), "{stderr}");
    }
}

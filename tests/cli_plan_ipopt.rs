//! `polyfly plan|bench --solver ipopt` (cargo feature `ipopt`): Ipopt on the planner's
//! identical NLP gives a plan whose outputs are as consistent as our solver's. No
//! particular Ipopt outcome is asserted, only that what is reported agrees with itself
//! and with the exit code.
//! Run with `cargo test --release --features ipopt --test cli_plan_ipopt`.
#![cfg(feature = "ipopt")]

use std::path::PathBuf;
use std::process::Output;

use serde_json::Value;

/// The statuses `polyfly plan` may print.
const STATUSES: [&str; 6] = [
    "solved",
    "acceptable",
    "max_iterations",
    "time_limit",
    "infeasible",
    "numerical_error",
];

mod common;
use common::polyfly;

fn one_json_line(out: &Output) -> Value {
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1, "stdout is not exactly one line: {text}");
    serde_json::from_str(lines[0]).expect("stdout is JSON")
}

fn floats(v: &Value) -> Vec<f64> {
    serde_json::from_value(v.clone()).expect("an array of numbers")
}

/// Exit 0 for solved/acceptable, 3 for any other stop, as with our solver.
fn check_exit_code(out: &Output, status: &str) {
    let expected = if status == "solved" || status == "acceptable" {
        0
    } else {
        3
    };
    assert_eq!(
        out.status.code(),
        Some(expected),
        "status {status}; stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn plan_maze_7_with_ipopt_reports_a_consistent_plan() {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("polyfly-cli-plan-ipopt-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = polyfly(&[
        "plan",
        "scenes/maze_7.toml",
        "--solver",
        "ipopt",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let summary = one_json_line(&out);
    let status = summary["status"].as_str().expect("status is a string");
    assert!(STATUSES.contains(&status), "unknown status {status}");
    check_exit_code(&out, status);
    assert_eq!(summary["scene"], "maze_7");
    assert_eq!(summary["model"], "polyfly");
    let iterations = summary["iterations"].as_u64().expect("iterations");
    assert!((1..=1000).contains(&iterations), "iterations {iterations}");
    let solve_time = summary["solve_time_s"].as_f64().unwrap();
    assert!(solve_time > 0.0 && solve_time.is_finite());
    assert!(summary["objective"].as_f64().unwrap().is_finite());

    let t: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("trajectory.json")).unwrap())
            .unwrap();
    assert_eq!(t["status"], summary["status"]);
    let dt = floats(&t["dt"]);
    let times = floats(&t["t"]);
    let n = dt.len();
    assert_eq!(n, 50, "maze_7 has N = 50 steps");
    assert_eq!(times.len(), n + 1);
    for k in 0..n {
        assert!((times[k + 1] - times[k] - dt[k]).abs() < 1e-12);
    }
    let total: f64 = dt.iter().sum();
    let duration = summary["duration_s"].as_f64().unwrap();
    assert!(
        (duration - total).abs() < 1e-9,
        "duration {duration} ≠ Σdt {total}"
    );
    let p: Vec<[f64; 3]> = serde_json::from_value(t["payload_position"].clone()).unwrap();
    assert_eq!(p.len(), n + 1);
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
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bench_with_ipopt_prints_one_consistent_run() {
    // A low iteration limit keeps the test short; whatever Ipopt reaches must be reported.
    let out = polyfly(&[
        "bench",
        "scenes/maze_1.toml",
        "--solver",
        "ipopt",
        "--json",
        "--max-iter",
        "40",
    ]);
    let run = one_json_line(&out);
    let status = run["status"].as_str().expect("status is a string");
    assert!(STATUSES.contains(&status), "unknown status {status}");
    check_exit_code(&out, status);
    assert_eq!(run["scene"], "maze_1");
    let iterations = run["iterations"].as_u64().expect("iterations");
    assert!(iterations <= 40, "iterations {iterations} > --max-iter 40");
    if status == "max_iterations" {
        assert_eq!(iterations, 40);
    }
}

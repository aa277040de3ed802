//! `polyfly replan`: the JSON lines, reproducibility for a seed, the picture, and
//! the exit codes of bad input.

mod common;

use common::polyfly;
use serde_json::Value;

/// The keys every event line carries (docs/cli.md).
const EVENT_KEYS: [&str; 11] = [
    "event",
    "status",
    "iterations",
    "solver_time_s",
    "cold_status",
    "cold_iterations",
    "cold_solver_time_s",
    "duration_s",
    "min_clearance_continuous_m",
    "collision_free",
    "fallback",
];

fn lines(out: &std::process::Output) -> Vec<Value> {
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{l}: {e}")))
        .collect()
}

/// The fields of an event that do not depend on the clock.
fn deterministic(v: &Value) -> Vec<Value> {
    [
        "event",
        "status",
        "iterations",
        "cold_iterations",
        "duration_s",
        "cold_duration_s",
        "min_clearance_continuous_m",
        "advance_s",
        "moved_obstacle",
        "obstacle_offset_m",
        "goal",
        "fallback",
    ]
    .iter()
    .map(|k| v[*k].clone())
    .collect()
}

#[test]
fn json_lines_are_complete_and_reproducible() {
    let args = [
        "replan",
        "scenes/maze_7.toml",
        "--events",
        "2",
        "--seed",
        "7",
        "--json",
    ];
    let out = polyfly(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let first = lines(&out);
    assert_eq!(first.len(), 3, "2 events and the summary");
    for (i, e) in first[..2].iter().enumerate() {
        for k in EVENT_KEYS {
            assert!(e.get(k).is_some(), "event {i} lacks {k}: {e}");
        }
        assert_eq!(e["event"], i + 1);
        assert!(e["collision_free"].as_bool().unwrap(), "{e}");
        assert!(e["cold_iterations"].as_u64().unwrap() > 0);
        // The robot advanced 0.1–0.3 s, the obstacle moved at most 5 cm.
        let a = e["advance_s"].as_f64().unwrap();
        assert!((0.1..=0.3).contains(&a), "advance {a}");
        let d: f64 = e["obstacle_offset_m"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap().powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(d <= 0.05 + 1e-12, "obstacle moved {d} m");
    }
    let summary = &first[2];
    assert_eq!(summary["summary"], true);
    assert_eq!(summary["events"], 2);
    let its: Vec<f64> = first[..2]
        .iter()
        .map(|e| e["iterations"].as_f64().unwrap())
        .collect();
    assert_eq!(
        summary["iterations"].as_f64().unwrap(),
        (its[0] + its[1]) / 2.0
    );
    // The same seed, the same run (wall times aside).
    let again = lines(&polyfly(&args));
    for (a, b) in first[..2].iter().zip(&again[..2]) {
        assert_eq!(deterministic(a), deterministic(b));
    }
    // Another seed, other events.
    let other = lines(&polyfly(&[
        "replan",
        "scenes/maze_7.toml",
        "--events",
        "1",
        "--seed",
        "8",
        "--json",
        "--no-cold",
    ]));
    assert_ne!(other[0]["advance_s"], first[0]["advance_s"]);
    assert!(other[0]["cold_status"].is_null());
}

#[test]
fn out_draws_the_plans_in_one_top_view() {
    let dir = std::env::temp_dir().join(format!("polyfly_replan_out_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = polyfly(&[
        "replan",
        "scenes/maze_7.toml",
        "--events",
        "1",
        "--no-cold",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(dir.join("replan_top.svg")).expect("the picture");
    assert!(svg.starts_with("<svg") || svg.contains("<svg"));
    assert!(svg.contains("re-plan 1") && svg.contains("first plan"));
    for event in ["event_00", "event_01"] {
        let t: Value = serde_json::from_str(
            &std::fs::read_to_string(dir.join(event).join("trajectory.json")).expect(event),
        )
        .expect("JSON");
        assert!(
            t["payload_position"].as_array().unwrap().len() > 2,
            "{event}"
        );
    }
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("median warm"), "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_exits_4_naming_it() {
    for (args, needle) in [
        (
            vec!["replan", "scenes/maze_7.toml", "--advance", "0.3,0.1"],
            "--advance",
        ),
        (
            vec!["replan", "scenes/maze_7.toml", "--obstacle-move", "-1"],
            "--obstacle-move",
        ),
        (
            vec!["replan", "scenes/maze_7.toml", "--warm-mu", "0"],
            "warm.mu_init",
        ),
        (vec!["replan", "scenes/no_such_scene.toml"], "no_such_scene"),
    ] {
        let out = polyfly(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(4), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

//! `polyfly plan --planner autotrans`: the summary, the JSON keys and the
//! trajectory file of the AutoTrans baseline.

mod common;

use common::{polyfly, PLANNER_KEYS, SUMMARY_KEYS};

#[test]
fn plan_autotrans_json_has_the_summary_keys_and_the_planner() {
    let out = polyfly(&[
        "plan",
        "scenes/maze_7.toml",
        "--planner",
        "autotrans",
        "--autotrans-margins",
        "reduced",
        "--json",
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).expect("one JSON object");
    for key in SUMMARY_KEYS.iter().chain(&PLANNER_KEYS) {
        assert!(v.get(key).is_some(), "missing key {key}");
    }
    assert_eq!(v["planner"], "autotrans");
    let verdict = v["autotrans"]["verdict"].as_str().expect("verdict");
    let success = v["status"] == "solved" || v["status"] == "acceptable";
    // Success exactly when the judge found no collision and no bound exceeded.
    assert_eq!(success, verdict == "success");
    assert_eq!(success, out.status.code() == Some(0));
    if success {
        assert_eq!(v["collision_free"], true);
    }
}

#[test]
fn plan_polyfly_json_says_its_planner_when_asked() {
    let json = |extra: &[&str]| {
        let mut args = vec!["plan", "scenes/maze_7.toml", "--json", "--max-iter", "3"];
        args.extend_from_slice(extra);
        let out = polyfly(&args);
        let v: serde_json::Value =
            serde_json::from_str(String::from_utf8_lossy(&out.stdout).trim())
                .expect("one JSON object");
        v
    };
    let named = json(&["--planner", "polyfly"]);
    assert_eq!(named["planner"], "polyfly");
    assert!(named.get("autotrans").is_none());
    // Without --planner the object is the unchanged summary.
    let plain = json(&[]);
    assert!(plain.get("planner").is_none());
    assert_eq!(plain.as_object().map(|o| o.len()), Some(SUMMARY_KEYS.len()));
}

#[test]
fn plan_autotrans_writes_the_trajectory_file() {
    let dir = std::env::temp_dir().join(format!("polyfly-autotrans-{}", std::process::id()));
    let out = polyfly(&[
        "plan",
        "scenes/maze_7.toml",
        "--planner",
        "autotrans",
        "--out",
        dir.to_str().expect("utf-8 path"),
    ]);
    assert!(matches!(out.status.code(), Some(0) | Some(3)), "{out:?}");
    let text = std::fs::read_to_string(dir.join("trajectory.json")).expect("trajectory.json");
    let v: serde_json::Value = serde_json::from_str(&text).expect("json");
    let t = v["t"].as_array().expect("t");
    let dt = v["dt"].as_array().expect("dt");
    assert_eq!(t.len(), dt.len() + 1);
    assert_eq!(
        v["payload_position"].as_array().map(Vec::len),
        Some(t.len())
    );
    // Posed finely enough for render and simulate: steps of at most 0.02 s.
    assert!(dt
        .iter()
        .all(|d| d.as_f64().is_some_and(|d| d > 0.0 && d <= 0.02 + 1e-12)));
    assert!(dir.join("trajectory.csv").exists());
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("planner autotrans"), "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn autotrans_rejects_multistart() {
    let out = polyfly(&[
        "plan",
        "scenes/maze_7.toml",
        "--planner",
        "autotrans",
        "--starts",
        "2",
    ]);
    assert_eq!(out.status.code(), Some(4));
}

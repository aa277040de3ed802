//! `polyfly plan --starts K`: the chosen plan is the best successful start by
//! objective, start 0 is the single plan, the JSON keys, and the exit codes.

mod common;
use common::polyfly;

fn json_of(args: &[&str]) -> (Option<i32>, serde_json::Value, String) {
    let out = polyfly(args);
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 1, "one JSON line expected: {stdout}\n{stderr}");
    let v = serde_json::from_str(lines[0]).expect("a JSON object");
    (out.status.code(), v, stderr)
}

const SCENE: &str = "scenes/maze_7.toml";

#[test]
fn three_starts_choose_the_best_success_and_start_0_is_the_single_plan() {
    let (code, multi, stderr) = json_of(&[
        "plan", SCENE, "--safety", "knots", "--starts", "3", "--json",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    for key in common::SUMMARY_KEYS.iter().chain(&common::MULTISTART_KEYS) {
        assert!(multi.get(key).is_some(), "{key} missing: {multi}");
    }
    assert_eq!(multi["starts"], 3);
    let outcomes = multi["start_outcomes"].as_array().unwrap();
    assert_eq!(outcomes.len(), 3);
    for (i, o) in outcomes.iter().enumerate() {
        assert_eq!(o["start"], i);
        for key in common::START_OUTCOME_KEYS {
            assert!(o.get(key).is_some(), "{key} missing: {o}");
        }
    }
    assert_eq!(outcomes[0]["guess"], "default");
    // Start 0 is exactly the plan without --starts.
    let (code1, single, _) = json_of(&["plan", SCENE, "--safety", "knots", "--json"]);
    assert_eq!(code1, Some(0));
    assert_eq!(outcomes[0]["objective"], single["objective"]);
    assert_eq!(outcomes[0]["duration_s"], single["duration_s"]);
    assert_eq!(outcomes[0]["iterations"], single["iterations"]);
    // The chosen plan is the least objective among the successes, and its summary
    // is that start's.
    let chosen = multi["chosen_start"].as_u64().unwrap() as usize;
    let obj = |o: &serde_json::Value| o["objective"].as_f64().unwrap();
    let ok = |o: &serde_json::Value| o["status"] == "solved" || o["status"] == "acceptable";
    assert!(ok(&outcomes[chosen]));
    for o in outcomes.iter().filter(|o| ok(o)) {
        assert!(obj(&outcomes[chosen]) <= obj(o), "{multi}");
    }
    assert!(multi["objective"].as_f64().unwrap() <= single["objective"].as_f64().unwrap());
    assert_eq!(multi["objective"], outcomes[chosen]["objective"]);
    assert_eq!(multi["duration_s"], outcomes[chosen]["duration_s"]);
    assert_eq!(multi["iterations"], outcomes[chosen]["iterations"]);
}

#[test]
fn one_start_prints_the_single_plan_keys_only() {
    let (code, v, _) = json_of(&[
        "plan", SCENE, "--safety", "knots", "--starts", "1", "--json",
    ]);
    assert_eq!(code, Some(0));
    assert_eq!(
        v.as_object().unwrap().len(),
        common::SUMMARY_KEYS.len(),
        "{v}"
    );
    for key in common::MULTISTART_KEYS {
        assert!(v.get(key).is_none(), "{key} with --starts 1: {v}");
    }
}

#[test]
fn text_output_names_the_chosen_start_and_lists_every_start() {
    let out = polyfly(&["plan", SCENE, "--safety", "knots", "--starts", "2"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text
        .lines()
        .find(|l| l.contains("multi-start"))
        .unwrap_or_else(|| panic!("no multi-start line: {text}"));
    assert!(
        line.contains("2 starts") && line.contains("chosen start"),
        "{line}"
    );
    let table = text
        .lines()
        .find(|l| l.trim_start().starts_with("starts "))
        .unwrap_or_else(|| panic!("no starts line: {text}"));
    assert!(
        table.contains("#0 default") && table.contains("#1 "),
        "{table}"
    );
}

#[test]
fn zero_starts_exits_4_naming_the_flag() {
    let out = polyfly(&["plan", SCENE, "--starts", "0"]);
    assert_eq!(out.status.code(), Some(4));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--starts"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn too_many_starts_exits_4_naming_the_flag() {
    let out = polyfly(&["plan", SCENE, "--starts", "100000000000"]);
    assert_eq!(out.status.code(), Some(4));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--starts 100000000000"), "{err}");
}

#[test]
fn starts_that_solve_nothing_exit_3_with_every_outcome() {
    // Three iterations solve nothing: start 0's plan is returned, exit 3.
    let (code, v, _) = json_of(&["plan", SCENE, "--starts", "2", "--max-iter", "3", "--json"]);
    assert_eq!(code, Some(3));
    assert_eq!(v["chosen_start"], 0);
    assert_eq!(v["status"], "max_iterations");
    let outcomes = v["start_outcomes"].as_array().unwrap();
    assert_eq!(outcomes.len(), 2);
    assert!(outcomes.iter().all(|o| o["status"] == "max_iterations"));
}

#[test]
fn a_scene_without_a_path_is_exit_4_for_every_start() {
    let dir = std::env::temp_dir().join(format!("polyfly-multistart-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("wall.toml");
    std::fs::write(
        &file,
        r#"format = "polyfly-scene/1"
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
"#,
    )
    .unwrap();
    let out = polyfly(&["plan", file.to_str().unwrap(), "--starts", "3"]);
    assert_eq!(out.status.code(), Some(4));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no path"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

//! `polyfly bench`: one `plan --json` object per run with --json, the Table I layout
//! otherwise, and the trials seeded 0 (unperturbed), 1, 2, ...

mod common;
use common::polyfly;

#[test]
fn json_prints_one_object_per_run() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "scenes/maze_2.toml",
        "--model",
        "polyfly",
        "--model",
        "single",
        "--trials",
        "2",
        "--max-iter",
        "3",
        "--json",
    ]);
    // Three iterations solve nothing: exit 3.
    assert_eq!(
        out.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let runs: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON object per line"))
        .collect();
    assert_eq!(runs.len(), 2 * 2 * 2);
    let order: Vec<(String, String)> = runs
        .iter()
        .map(|r| {
            (
                r["scene"].as_str().unwrap().into(),
                r["model"].as_str().unwrap().into(),
            )
        })
        .collect();
    assert_eq!(order[0], ("maze_7".into(), "polyfly".into()));
    assert_eq!(order[2], ("maze_7".into(), "single".into()));
    assert_eq!(order[7], ("maze_2".into(), "single".into()));
    for r in &runs {
        assert_eq!(r["iterations"], 3);
        assert_eq!(r["status"], "max_iterations");
        // The 11 keys of the contract, the 7 of continuous safety, the 3 of
        // the solver's work (factorizations, evaluation_s, linear_algebra_s) and
        // the 2 of the plan's front end (guess_time_s, warm_start_time_s).
        assert_eq!(
            r.as_object().unwrap().len(),
            common::SUMMARY_KEYS.len(),
            "{r}"
        );
        assert_eq!(common::SUMMARY_KEYS.len(), 23);
        for key in common::SUMMARY_KEYS {
            assert!(r.get(key).is_some(), "{key} missing: {r}");
        }
    }
    // Trial 1 starts from a perturbed guess: another iterate than trial 0 (the
    // perturbation moves positions, not the steps, so the path length tells them
    // apart even when both return their start point).
    assert_ne!(runs[0]["path_length_m"], runs[1]["path_length_m"]);
}

#[test]
fn the_table_has_one_row_per_scene_and_model() {
    let out = polyfly(&["bench", "scenes/maze_7.toml", "--max-iter", "3"]);
    assert_eq!(out.status.code(), Some(3));
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2, "{text}");
    for column in ["T (s)", "path (m)", "comp. (s)", "success", "iters"] {
        assert!(lines[0].contains(column), "{text}");
    }
    assert!(
        lines[1].starts_with("maze_7") && lines[1].contains("0/1"),
        "{text}"
    );
}

#[test]
fn an_invalid_scene_exits_4() {
    let out = polyfly(&["bench", "/nonexistent/none.toml"]);
    assert_eq!(out.status.code(), Some(4));
    let out = polyfly(&["bench", "scenes/maze_7.toml", "--trials", "0"]);
    assert_eq!(out.status.code(), Some(4));
}

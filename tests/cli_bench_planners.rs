//! `polyfly bench --planner polyfly,autotrans [--autotrans-margins ...]` (the AutoTrans
//! baseline in Table I) and `bench --simulate` (the tracking columns), on maze_7 (the
//! smallest scene), and the flag combinations they reject.

mod common;
use common::{column, json_runs, markdown_table, polyfly, stderr, stdout, SUMMARY_KEYS};

#[test]
fn json_lines_say_which_planner_made_each_run() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "--planner",
        "polyfly,autotrans",
        "--max-iter",
        "3",
        "--json",
    ]);
    let runs = json_runs(&out);
    // PolyFly's run first, then AutoTrans at the published and the reduced margins.
    assert_eq!(runs.len(), 3, "{}", stdout(&out));
    let planners: Vec<(&str, Option<&str>)> = runs
        .iter()
        .map(|r| {
            (
                r["planner"].as_str().expect("planner"),
                r.get("autotrans_margins").and_then(|m| m.as_str()),
            )
        })
        .collect();
    assert_eq!(
        planners,
        [
            ("polyfly", None),
            ("autotrans", Some("published")),
            ("autotrans", Some("reduced"))
        ]
    );
    for r in &runs {
        for key in SUMMARY_KEYS {
            assert!(r.get(key).is_some(), "missing {key} in {r}");
        }
        // No --simulate: no simulation key.
        assert!(r.get("simulation").is_none());
    }
    // PolyFly stopped after 3 iterations: exit 3 (a run not solved).
    assert_eq!(runs[0]["status"], "max_iterations");
    assert_eq!(out.status.code(), Some(3));
    // AutoTrans's lines carry the `autotrans` object of `plan --json`.
    assert_eq!(runs[1]["autotrans"]["safe_margin_m"], 0.2);
    assert_eq!(runs[2]["autotrans"]["safe_margin_m"], 0.05);
    assert_eq!(runs[2]["autotrans"]["inflation_m"], 0.0);
    let success = |r: &serde_json::Value| r["status"] == "solved" || r["status"] == "acceptable";
    assert_eq!(
        success(&runs[2]),
        runs[2]["autotrans"]["verdict"] == "success"
    );
}

#[test]
fn autotrans_alone_runs_one_row_per_margin() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "--planner",
        "autotrans",
        "--autotrans-margins",
        "reduced",
        "--markdown",
    ]);
    let text = stdout(&out);
    let (header, rows) = markdown_table(&text);
    assert_eq!(rows.len(), 1, "{text}");
    assert_eq!(rows[0][column(&header, "model")], "autotrans reduced");
    // No PolyFly row: nothing to compare with.
    assert!(!header.iter().any(|h| h.starts_with("% T impr.")), "{text}");
    let ok = rows[0][column(&header, "success")] == "1/1";
    assert_eq!(ok, out.status.code() == Some(0), "{text}");
    assert!(
        stderr(&out).contains("maze_7 autotrans reduced trial 0 (unperturbed) (L-BFGS)"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn simulate_adds_the_tracking_columns_and_the_improvement_over_autotrans() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "--planner",
        "polyfly,autotrans",
        "--autotrans-margins",
        "reduced",
        "--simulate",
        "--markdown",
    ]);
    let text = stdout(&out);
    let (header, rows) = markdown_table(&text);
    assert_eq!(rows.len(), 2, "{text}");
    assert_eq!(rows[0][column(&header, "model")], "polyfly");
    assert_eq!(rows[1][column(&header, "model")], "autotrans reduced");
    // Both plan maze_7 (the judge's success), PolyFly the faster.
    assert_eq!(rows[0][column(&header, "success")], "1/1", "{text}");
    assert_eq!(rows[1][column(&header, "success")], "1/1", "{text}");
    let t = |r: &Vec<String>| -> f64 { r[column(&header, "T (s)")].parse().expect("T") };
    let impr: f64 = rows[0][column(&header, "% T impr. vs autotrans reduced")]
        .parse()
        .expect("% T impr.");
    let expected = 100.0 * (t(&rows[1]) - t(&rows[0])) / t(&rows[1]);
    assert!((impr - expected).abs() < 0.1, "{impr} vs {expected}");
    assert!(impr > 0.0, "{text}");
    assert_eq!(
        rows[1][column(&header, "% T impr. vs autotrans reduced")],
        ""
    );
    for row in &rows {
        let status = &row[column(&header, "sim. status")];
        assert!(
            ["tracked", "saturated", "slack_cable", "diverged"].contains(&status.as_str()),
            "{text}"
        );
        let mean: f64 = row[column(&header, "e_L mean (cm)")].parse().expect("mean");
        let max: f64 = row[column(&header, "e_L max (cm)")].parse().expect("max");
        assert!(mean > 0.0 && mean <= max && max < 100.0, "{text}");
        let _: f64 = row[column(&header, "e_Q mean (cm)")].parse().expect("quad");
        let tension: f64 = row[column(&header, "T min (N)")].parse().expect("tension");
        assert!(tension > 0.0, "{text}");
        let sat: f64 = row[column(&header, "sat. (%)")].parse().expect("sat.");
        assert!((0.0..=100.0).contains(&sat), "{text}");
        let clear: f64 = row[column(&header, "exec. clear. (m)")]
            .parse()
            .expect("clearance");
        // A collision-free plan flown with cm-level errors stays clear of the walls.
        assert!(clear > 0.0, "{text}");
    }
    assert!(
        text.contains("T polyfly <= T autotrans reduced on 1 of the 1 scenes"),
        "{text}"
    );
}

#[test]
fn simulate_json_has_the_simulation_object_and_null_for_a_failed_run() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "--max-iter",
        "3",
        "--simulate",
        "--json",
    ]);
    let runs = json_runs(&out);
    assert_eq!(runs.len(), 1);
    // Not a success: not flown.
    assert!(runs[0]["simulation"].is_null(), "{}", runs[0]);
    // No --planner: no planner key.
    assert!(runs[0].get("planner").is_none());
    assert_eq!(
        runs[0].as_object().map(|o| o.len()),
        Some(SUMMARY_KEYS.len() + 1)
    );
}

#[test]
fn contradicting_planner_flags_are_usage_errors() {
    for (args, message) in [
        (
            &["--planner", "autotrans", "--table", "2"][..],
            "--table 2 varies settings of the polyfly planner",
        ),
        (
            &[
                "--planner",
                "polyfly,autotrans",
                "--ablation",
                "duals=warm,cold",
            ][..],
            "--ablation varies settings of the polyfly planner",
        ),
        (
            &["--autotrans-margins", "reduced"][..],
            "--autotrans-margins needs --planner autotrans",
        ),
        (
            &["--planner", "polyfly,polyfly"][..],
            "--planner polyfly is given twice",
        ),
        (
            &[
                "--planner",
                "autotrans",
                "--autotrans-margins",
                "reduced,reduced",
            ][..],
            "--autotrans-margins reduced is given twice",
        ),
        (
            &["--planner", "autotrans", "--model", "single"][..],
            "--model is for the polyfly planner",
        ),
        (
            &["--planner", "autotrans", "--table", "1"][..],
            "--table 1 runs the polyfly planner's models",
        ),
        (&["--planner", "astar"][..], "invalid value 'astar'"),
    ] {
        let mut argv = vec!["bench", "scenes/maze_7.toml"];
        argv.extend_from_slice(args);
        let out = polyfly(&argv);
        assert_eq!(out.status.code(), Some(2), "{argv:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(message), "{argv:?}: {}", stderr(&out));
        assert!(stdout(&out).is_empty(), "{argv:?}");
    }
}

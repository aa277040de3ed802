//! `polyfly bench --table 1|2|3`, `--ablation KEY=V,...` and `--markdown`: the paper's
//! Tables I–III with one command each. The layout tests stop the solver after a few
//! iterations; the tests of the numbers solve maze_7 (the smallest scene) for real.

mod common;
use common::{column, json_runs, markdown_table, polyfly, stderr, stdout};

#[test]
fn table_1_has_a_row_per_scene_and_model_and_the_improvement_columns() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "scenes/maze_2.toml",
        "--table",
        "1",
        "--max-iter",
        "2",
        "--markdown",
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    let text = stdout(&out);
    let (header, rows) = markdown_table(&text);
    for name in [
        "scene",
        "model",
        "success",
        "T (s)",
        "path (m)",
        "comp. (s)",
        "iters",
        "% T impr. vs single",
        "% T impr. vs agnostic",
    ] {
        column(&header, name);
    }
    assert!(!header.contains(&"variant".to_string()), "{header:?}");
    let order: Vec<(String, String)> = rows.iter().map(|r| (r[0].clone(), r[1].clone())).collect();
    let mut expected = Vec::new();
    for scene in ["maze_7", "maze_2"] {
        for model in ["polyfly", "single", "agnostic"] {
            expected.push((scene.to_string(), model.to_string()));
        }
    }
    assert_eq!(order, expected, "{text}");
    let success = column(&header, "success");
    assert!(rows.iter().all(|r| r[success] == "0/1"), "{text}");
    // Two iterations solve nothing: every run is listed with its trial.
    assert!(text.contains("Failed runs (6), by scene"), "{text}");
    assert!(
        text.contains("- maze_2 agnostic: trial 0 (1/1): max_iterations after 2 iterations"),
        "{text}"
    );
    // stderr lists every run.
    assert!(
        stderr(&out)
            .contains("  maze_2 agnostic trial 0 (unperturbed): max_iterations after 2 iterations"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn table_1_conflicts_with_model() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "--table",
        "1",
        "--model",
        "single",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("--table 1") && err.contains("--model"),
        "{err}"
    );
}

#[test]
fn table_3_rows_are_scene_by_variant_with_on_against_off() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "--table",
        "3",
        "--trials",
        "2",
        "--max-iter",
        "2",
        "--markdown",
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    let text = stdout(&out);
    let (header, rows) = markdown_table(&text);
    let variant = column(&header, "variant");
    let change = column(&header, "% iters vs velocity-init=off");
    assert_eq!(rows.len(), 2, "{text}");
    assert_eq!(rows[0][variant], "velocity-init=on");
    assert_eq!(rows[1][variant], "velocity-init=off");
    assert_eq!(rows[1][change], "ref");
    // Both variants stop at 2 iterations: no change.
    assert_eq!(rows[0][change], "+0.0", "{text}");
    assert_eq!(rows[0][column(&header, "success")], "0/2");
    assert!(
        text.contains("velocity-init=on against velocity-init=off: mean % change in iterations"),
        "{text}"
    );
    assert!(text.contains("Failed runs (4), by scene"), "{text}");
    assert!(
        text.contains(
            "- maze_7 polyfly velocity-init=off: all 2 trials: max_iterations after 2 iterations"
        ),
        "{text}"
    );
    assert!(
        stderr(&out).contains(
            "  maze_7 polyfly velocity-init=on trial 1 (--seed 1): max_iterations after 2 iterations"
        ),
        "{}",
        stderr(&out)
    );
}

#[test]
fn the_plain_table_has_one_line_per_scene_and_variant() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "scenes/maze_2.toml",
        "--ablation",
        "guess-weight=0,1,5",
        "--max-iter",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    let text = stdout(&out);
    let table: Vec<&str> = text.lines().take_while(|l| !l.is_empty()).collect();
    assert_eq!(table.len(), 1 + 2 * 3, "{text}");
    assert!(table[0].starts_with("scene") && table[0].contains("variant"));
    let variants: Vec<String> = table[1..]
        .iter()
        .map(|l| {
            let words: Vec<&str> = l.split_whitespace().collect();
            format!("{} {} {}", words[0], words[1], words[2])
        })
        .collect();
    assert_eq!(
        variants,
        [
            "maze_7 polyfly guess-weight=0",
            "maze_7 polyfly guess-weight=1",
            "maze_7 polyfly guess-weight=5",
            "maze_2 polyfly guess-weight=0",
            "maze_2 polyfly guess-weight=1",
            "maze_2 polyfly guess-weight=5",
        ]
    );
    // The direction summary of Table II: the scenes that fail, per variant.
    assert!(
        text.contains(
            "polyfly guess-weight=0: scenes not solved in every trial: maze_7 (0/1), maze_2 (0/1)"
        ),
        "{text}"
    );
}

#[test]
fn json_lines_carry_the_variant_trial_and_seed() {
    let out = polyfly(&[
        "bench",
        "scenes/maze_7.toml",
        "--ablation",
        "velocity-init=on,off",
        "--ablation",
        "duals=warm,cold",
        "--trials",
        "2",
        "--max-iter",
        "1",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    let runs = json_runs(&out);
    assert_eq!(runs.len(), 2 * 2 * 2);
    let seen: Vec<(String, u64, Option<u64>)> = runs
        .iter()
        .map(|r| {
            (
                r["variant"].as_str().expect("a variant").to_string(),
                r["trial"].as_u64().expect("a trial"),
                r["seed"].as_u64(),
            )
        })
        .collect();
    let mut expected = Vec::new();
    for v in ["on", "off"] {
        for d in ["warm", "cold"] {
            for t in 0..2u64 {
                expected.push((
                    format!("velocity-init={v} duals={d}"),
                    t,
                    (t > 0).then_some(t),
                ));
            }
        }
    }
    assert_eq!(seen, expected);
    for r in &runs {
        // The keys of `plan --json`, then variant, trial, seed.
        assert_eq!(
            r.as_object().unwrap().len(),
            common::SUMMARY_KEYS.len() + 3,
            "{r}"
        );
        for key in common::SUMMARY_KEYS {
            assert!(r.get(key).is_some(), "{key} missing: {r}");
        }
        assert_eq!(r["scene"], "maze_7");
        assert_eq!(r["status"], "max_iterations");
    }
}

#[test]
fn bad_values_name_the_flag() {
    let cases: &[(&[&str], i32, &[&str])] = &[
        (
            &["--ablation", "guess-weight=-1"],
            4,
            &["--ablation guess-weight=-1"],
        ),
        (
            &["--ablation", "time-weight=1,inf"],
            4,
            &["--ablation time-weight=inf"],
        ),
        (
            &["--ablation", "guess-weight=heavy"],
            2,
            &["--ablation", "heavy"],
        ),
        (&["--ablation", "wind=1,2"], 2, &["--ablation", "wind"]),
        (
            &["--ablation", "guess-weight"],
            2,
            &["--ablation", "KEY=V1,V2"],
        ),
        (
            &["--ablation", "guess-weight=1,"],
            2,
            &["--ablation", "empty"],
        ),
        (
            &["--ablation", "velocity-init=sideways"],
            2,
            &["--ablation", "sideways"],
        ),
        (
            &["--ablation", "duals=lukewarm"],
            2,
            &["--ablation", "lukewarm"],
        ),
        (
            &["--ablation", "duals=warm", "--ablation", "duals=cold"],
            2,
            &["--ablation duals", "twice"],
        ),
        (
            &["--ablation", "guess-weight=0,5", "--guess-weight", "1"],
            2,
            &["--guess-weight", "guess-weight"],
        ),
        (
            &["--table", "3", "--no-velocity-init"],
            2,
            &["--table 3", "--no-velocity-init"],
        ),
        (
            &["--table", "2", "--guess-weight", "2"],
            2,
            &["--table 2", "--guess-weight"],
        ),
        (
            &["--table", "2", "--ablation", "duals=cold"],
            2,
            &["--table", "--ablation"],
        ),
        (&["--table", "4"], 2, &["--table"]),
        (&["--table", "0"], 2, &["--table"]),
        (&["--markdown", "--json"], 2, &["--markdown", "--json"]),
        (&["--guess-weight=-2"], 4, &["--guess-weight -2"]),
        (&["--max-iter", "0"], 4, &["--max-iter 0"]),
    ];
    for (extra, code, words) in cases {
        let mut args = vec!["bench", "scenes/maze_7.toml"];
        args.extend_from_slice(extra);
        let out = polyfly(&args);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(*code), "{args:?}: {err}");
        for w in *words {
            assert!(err.contains(w), "{args:?}: `{w}` not in: {err}");
        }
        assert!(stdout(&out).is_empty(), "{args:?}");
    }
}

/// The table's means and its "% iters" column are those of the runs `--json` reports
/// (the runs are reproducible bit for bit), and the ablation changes the solve.
#[test]
fn table_2_numbers_are_the_means_of_the_runs() {
    let common = [
        "bench",
        "scenes/maze_7.toml",
        "--ablation",
        "guess-weight=0,5",
        "--trials",
        "2",
    ];
    let json = polyfly(&[&common[..], &["--json"]].concat());
    let table = polyfly(&[&common[..], &["--markdown"]].concat());
    assert_eq!(json.status.code(), table.status.code(), "{}", stderr(&json));
    let runs = json_runs(&json);
    assert_eq!(runs.len(), 4);
    let (header, rows) = markdown_table(&stdout(&table));
    assert_eq!(rows.len(), 2);
    let mut mean_iterations = Vec::new();
    for (row, weight) in rows.iter().zip(["0", "5"]) {
        let mine: Vec<&serde_json::Value> = runs
            .iter()
            .filter(|r| r["variant"] == format!("guess-weight={weight}"))
            .collect();
        assert_eq!(mine.len(), 2);
        // A success: solved and collision-free at the knots (the paper's); the
        // continuous success also between the knots.
        let ok: Vec<&&serde_json::Value> = mine
            .iter()
            .filter(|r| {
                (r["status"] == "solved" || r["status"] == "acceptable")
                    && r["min_clearance_knots_m"].as_f64().is_none_or(|c| c > 0.0)
            })
            .collect();
        let continuous = ok.iter().filter(|r| r["collision_free"] == true).count();
        assert_eq!(
            row[column(&header, "success")],
            format!("{}/2", ok.len()),
            "{row:?}"
        );
        assert_eq!(
            row[column(&header, "success (cont.)")],
            format!("{continuous}/2"),
            "{row:?}"
        );
        if !ok.is_empty() {
            let t: f64 = ok
                .iter()
                .map(|r| r["duration_s"].as_f64().unwrap())
                .sum::<f64>()
                / ok.len() as f64;
            assert_eq!(row[column(&header, "T (s)")], format!("{t:.3}"), "{row:?}");
        }
        let it: f64 = mine
            .iter()
            .map(|r| r["iterations"].as_f64().unwrap())
            .sum::<f64>()
            / 2.0;
        assert_eq!(row[column(&header, "iters")], format!("{it:.0}"));
        mean_iterations.push(it);
    }
    let change = 100.0 * (mean_iterations[0] - mean_iterations[1]) / mean_iterations[1];
    assert_eq!(
        rows[0][column(&header, "% iters vs guess-weight=5")],
        format!("{change:+.1}")
    );
    // Without the guess cost the optimiser lands elsewhere: another objective.
    assert_ne!(runs[0]["objective"], runs[2]["objective"]);
}

/// Table I with real solves: the % T improvement cells are those of the means, and the
/// direction summary under the table counts the scenes where both models succeed.
#[test]
fn table_1_summary_compares_polyfly_with_each_other_model() {
    let out = polyfly(&["bench", "scenes/maze_7.toml", "--table", "1", "--markdown"]);
    let text = stdout(&out);
    let (header, rows) = markdown_table(&text);
    let t = column(&header, "T (s)");
    let success = column(&header, "success");
    for (i, other) in ["single", "agnostic"].iter().enumerate() {
        let cell = &rows[0][column(&header, &format!("% T impr. vs {other}"))];
        let both = rows[0][success] == "1/1" && rows[i + 1][success] == "1/1";
        let head = format!("- T polyfly <= T {other} on ");
        let tail = format!(
            " of the {} scenes where both succeed; mean % T improvement",
            usize::from(both)
        );
        let line = text
            .lines()
            .find(|l| l.starts_with(&head))
            .unwrap_or_else(|| panic!("no `{head}` line in:\n{text}"));
        assert!(line.contains(&tail), "`{tail}` not in `{line}`");
        if both {
            let (p, o): (f64, f64) = (rows[0][t].parse().unwrap(), rows[i + 1][t].parse().unwrap());
            let expected: f64 = cell.parse().unwrap();
            // The cell is of the unrounded means: within the rounding of the T cells.
            assert!((100.0 * (o - p) / o - expected).abs() < 0.1, "{text}");
        } else {
            assert_eq!(cell, "-", "{text}");
        }
        // Only PolyFly rows have the improvement cells.
        assert_eq!(
            rows[i + 1][column(&header, &format!("% T impr. vs {other}"))],
            ""
        );
    }
}

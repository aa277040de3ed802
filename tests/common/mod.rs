//! Helpers shared by the CLI integration tests (each test file uses some of them).
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs the `polyfly` binary with `args` in the repository root and waits for it.
pub fn polyfly(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polyfly"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the polyfly binary runs")
}

/// The keys of `plan --json`, which every `bench --json` line carries too (the
/// table runs add `variant`, `trial`, `seed`).
#[allow(dead_code)]
pub const SUMMARY_KEYS: [&str; 23] = [
    "scene",
    "model",
    "status",
    "duration_s",
    "path_length_m",
    "iterations",
    "solve_time_s",
    "objective",
    "min_clearance_knots_m",
    "min_clearance_continuous_m",
    "collision_free",
    "certified_clearance_m",
    "margin_certified",
    "continuous_bound_violation",
    "solver_time_s",
    "total_time_s",
    "guess_time_s",
    "warm_start_time_s",
    "safety",
    "safety_rounds",
    "factorizations",
    "evaluation_s",
    "linear_algebra_s",
];

/// The keys `plan --json --starts K` (K > 1) adds to [`SUMMARY_KEYS`] (the chosen
/// plan's summary keeps their meaning).
#[allow(dead_code)]
pub const MULTISTART_KEYS: [&str; 4] = [
    "starts",
    "chosen_start",
    "multistart_wall_time_s",
    "start_outcomes",
];

/// The keys of every object of `start_outcomes`.
#[allow(dead_code)]
pub const START_OUTCOME_KEYS: [&str; 11] = [
    "start",
    "guess",
    "status",
    "error",
    "objective",
    "duration_s",
    "iterations",
    "solver_time_s",
    "total_time_s",
    "collision_free",
    "certified_clearance_m",
];

/// The keys `plan --json --planner P` adds to [`SUMMARY_KEYS`] (not `bench`,
/// not `plan` without `--planner`): `planner` (`polyfly` or `autotrans`), and
/// `autotrans` (an object, only with `--planner autotrans`).
#[allow(dead_code)]
pub const PLANNER_KEYS: [&str; 2] = ["planner", "autotrans"];

/// The stdout of a run, as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The stderr of a run, as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The cells of a Markdown table row `| a | b |`.
pub fn cells(line: &str) -> Vec<String> {
    line.trim()
        .trim_start_matches('|')
        .trim_end_matches('|')
        .split('|')
        .map(|c| c.trim().to_string())
        .collect()
}

/// The Markdown table at the top of `text`: the header and the data rows (the second
/// line must be the rule).
pub fn markdown_table(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let lines: Vec<&str> = text.lines().take_while(|l| l.starts_with('|')).collect();
    assert!(lines.len() >= 2, "no Markdown table in:\n{text}");
    assert!(
        cells(lines[1])
            .iter()
            .all(|c| c.len() >= 3 && c.chars().all(|ch| ch == '-' || ch == ':')),
        "the second line is not the rule: {text}"
    );
    (
        cells(lines[0]),
        lines[2..].iter().map(|l| cells(l)).collect(),
    )
}

/// The index of the column `name` of a table header.
pub fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column `{name}` in {header:?}"))
}

/// The JSON objects of a run's stdout, one per line.
pub fn json_runs(out: &Output) -> Vec<serde_json::Value> {
    stdout(out)
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON object per line"))
        .collect()
}

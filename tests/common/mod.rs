//! Helpers shared by the CLI integration tests.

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
pub const SUMMARY_KEYS: [&str; 21] = [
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

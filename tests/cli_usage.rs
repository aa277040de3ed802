//! `polyfly` usage errors exit with code 2; help exits with 0; `--solver ipopt`
//! without the `ipopt` feature says so.

mod common;
use common::polyfly;

fn assert_usage(args: &[&str], stderr_says: &str) {
    let out = polyfly(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: stderr {err}");
    assert!(
        err.contains(stderr_says),
        "{args:?}: stderr `{err}` lacks `{stderr_says}`"
    );
    assert!(out.stdout.is_empty(), "{args:?}: stdout not empty");
}

#[test]
fn no_subcommand_is_a_usage_error() {
    assert_usage(&[], "Usage");
}

#[test]
fn unknown_subcommand_is_a_usage_error() {
    assert_usage(&["fly", "scenes/maze_2.toml"], "unrecognized subcommand");
}

#[test]
fn plan_without_a_scene_is_a_usage_error() {
    assert_usage(&["plan"], "SCENE");
}

#[test]
fn check_without_a_scene_is_a_usage_error() {
    assert_usage(&["check"], "SCENE");
}

#[test]
fn unknown_flag_is_a_usage_error() {
    assert_usage(&["plan", "scenes/maze_2.toml", "--fast"], "--fast");
}

#[test]
fn bad_model_is_a_usage_error() {
    assert_usage(
        &["plan", "scenes/maze_2.toml", "--model", "triple"],
        "triple",
    );
}

#[test]
fn non_numeric_flag_is_a_usage_error() {
    assert_usage(&["plan", "scenes/maze_2.toml", "--knots", "many"], "many");
}

#[test]
#[cfg(not(feature = "ipopt"))]
fn ipopt_solver_needs_the_feature() {
    assert_usage(
        &["plan", "scenes/maze_2.toml", "--solver", "ipopt"],
        "feature `ipopt`",
    );
}

#[test]
fn help_exits_zero_on_stdout() {
    let out = polyfly(&["plan", "--help"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    for flag in [
        "--model",
        "--out",
        "--json",
        "--verbose",
        "--time-weight",
        "--knots",
        "--seed",
        "--max-iter",
        "--solver",
        "--guess-weight",
        "--no-velocity-init",
        "--cold-duals",
    ] {
        assert!(text.contains(flag), "help lacks {flag}");
    }
}

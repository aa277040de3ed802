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

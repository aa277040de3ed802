//! Former failures of the planner on its NLP, kept as regression tests: each runs
//! the plan with the iteration table on stderr and asserts what a working planner
//! must reach. Run one with
//! `cargo test --release -p polyfly-planner --test solve_reproducers -- --nocapture`.

mod solve_common;
use polyfly_planner::plan::{plan, PlanOptions};
use solve_common::{scene, summary};

fn reproduce(name: &str, cold_duals: bool) {
    let opts = PlanOptions {
        cold_duals,
        print_level: 5,
        ..PlanOptions::default()
    };
    let p = plan(&scene(name), &opts).unwrap();
    let s = summary(&p);
    eprintln!("{s}");
    assert_eq!(p.status.as_str(), "solved", "{s}");
    assert!(
        p.clearance.min_knots_m >= scene(name).planner.margin - 1e-6,
        "{s}"
    );
}

/// gap_10 with the Clarabel warm start. It used to end in LocalInfeasibility
/// (405 iterations, cable inside bar_b_left with its OBCA multipliers near 0):
/// the authors' A* band of sampled outline points has holes at gap_10's
/// clearance of 0.05 m, so the guess put the vertical cable through the bar.
/// Cells inside a footprint are now blocked too (planner/src/guess.rs).
#[test]
fn gap_10_warm() {
    reproduce("gap_10", false);
}

/// gap_10 with the authors' cold duals (λ = 0); it used to end in
/// LocalInfeasibility after 534 iterations, for the same reason.
#[test]
fn gap_10_cold() {
    reproduce("gap_10", true);
}

/// maze_5 from the unperturbed guess at the knots. Without the multiplier reset
/// on a crawl (`Settings::crawl_reset_iters`, which the planner sets) the solve
/// crawls at μ = 0.05 from iteration 8 to 217 — primal steps of 1e-3 to 3e-2
/// under δw of 1e5 to 4e7, the dual infeasibility growing to 6e7 — until its
/// restoration phase resets the multipliers; 498 iterations in all (session 11).
/// With the reset after 10 such steps: 370.
#[test]
fn maze_5_crawl_is_cut_short_by_the_multiplier_reset() {
    let run = |reset_after: usize| {
        let opts = PlanOptions {
            safety: Some(polyfly_planner::scene::Safety::Knots),
            solver_options: vec![("crawl_reset_iters".into(), reset_after.to_string())],
            ..PlanOptions::default()
        };
        let p = plan(&scene("maze_5"), &opts).unwrap();
        eprintln!("crawl_reset_iters {reset_after}: {}", summary(&p));
        p
    };
    let without = run(0);
    let with = run(polyfly_planner::plan::CRAWL_RESET_ITERS);
    assert_eq!(without.status.as_str(), "solved");
    assert_eq!(with.status.as_str(), "solved");
    assert!(
        with.stats.iterations < without.stats.iterations,
        "{} iterations with the reset, {} without",
        with.stats.iterations,
        without.stats.iterations
    );
}

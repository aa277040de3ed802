//! Whole AutoTrans runs on small scenes: a free flight reaches the goal near
//! the speed limit; a wall it cannot pass gives a failure status.

#![allow(clippy::needless_range_loop)]

mod common;

use common::corridor_scene;
use polyfly_autotrans::{plan_autotrans, AutoTransOptions, AutoTransVerdict};

#[test]
fn straight_flight_reaches_the_goal_near_the_speed_limit() {
    let scene = corridor_scene(12.0, "");
    let opts = AutoTransOptions::published();
    let (plan, report) = plan_autotrans(&scene, &opts).expect("plan runs");
    assert!(
        plan.status.is_success(),
        "status {} ({:?})",
        plan.status,
        report.verdict
    );
    assert_eq!(report.verdict, AutoTransVerdict::Success);
    let last = *plan.payload_position.last().expect("knots");
    for d in 0..3 {
        assert!((last[d] - scene.goal.position[d]).abs() <= scene.goal.tolerance);
    }
    let v_lim = scene.limits.velocity[0];
    let top = plan
        .payload_velocity
        .iter()
        .map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt())
        .fold(0.0f64, f64::max);
    eprintln!(
        "free flight: top speed {top:.3} m/s (limit {v_lim}), T {:.3} s",
        plan.duration_s
    );
    // The optimiser targets limit_fraction × the limit with a soft penalty.
    assert!(
        top >= 0.85 * v_lim && top <= v_lim,
        "top speed {top} vs limit {v_lim}"
    );
    // Of the 12 m, at most the acceleration and braking phases are slower.
    let rest_to_rest = 12.0 / v_lim + v_lim / scene.limits.acceleration[0];
    assert!(
        plan.duration_s <= 1.25 * rest_to_rest,
        "T {} vs bang-bang bound {rest_to_rest}",
        plan.duration_s
    );
    assert!(plan.clearance.collision_free());
}

#[test]
fn impassable_wall_is_a_failure_not_a_success() {
    // A wall across the whole position box between start and goal.
    let wall = r#"
[[obstacle]]
name = "wall"
center = [2.0, 0.0, 0.75]
size = [0.3, 8.0, 6.0]
"#;
    let scene = corridor_scene(4.0, wall);
    for opts in [AutoTransOptions::published(), AutoTransOptions::reduced()] {
        let (plan, report) = plan_autotrans(&scene, &opts).expect("plan runs");
        assert!(!plan.status.is_success(), "status {}", plan.status);
        assert_ne!(report.verdict, AutoTransVerdict::Success);
        assert!(
            !plan.clearance.collision_free() || report.verdict == AutoTransVerdict::BoundsViolated
        );
    }
}

#[test]
fn bad_options_are_errors() {
    let scene = corridor_scene(3.0, "");
    let mut opts = AutoTransOptions::published();
    opts.resolution = 0.0;
    assert!(plan_autotrans(&scene, &opts).is_err());
    let mut opts = AutoTransOptions::published();
    opts.safe_margin = f64::NAN;
    assert!(plan_autotrans(&scene, &opts).is_err());
}

#[test]
fn wrong_lengths_are_not_panics() {
    let scene = corridor_scene(3.0, "");
    let (obj, x) = common::objective(&scene, 3, [1.0; 6], 0);
    let mut g = vec![0.0; x.len()];
    assert!(obj.cost_and_gradient(&x, &mut g).is_finite());
    assert_eq!(obj.cost_and_gradient(&x[1..], &mut g[1..]), f64::INFINITY);
    assert_eq!(obj.cost_and_gradient(&x, &mut g[1..]), f64::INFINITY);
    assert!(obj.minco(&x[1..]).is_err());
}

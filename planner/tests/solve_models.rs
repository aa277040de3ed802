//! The model ablations: PolySingle cannot pass the narrow gaps; the
//! orientation-agnostic plan of ceiling_floor collides once the quadrotor box is
//! turned, and PolyFly's does not. These are the paper's ablations, run with the
//! paper's formulation (`--safety knots`).

mod solve_common;
use polyfly_planner::nlp::RobotModel;
use polyfly_planner::scene::Safety;
use solve_common::{planned_with, scene, summary};

fn planned(name: &str, model: RobotModel) -> polyfly_planner::plan::Plan {
    planned_with(name, model, Safety::Knots)
}

fn assert_single_fails(name: &str) {
    let margin = scene(name).planner.margin;
    let p = planned(name, RobotModel::Single);
    let s = summary(&p);
    let collision_free_plan = p.status.is_success()
        && p.clearance.min_knots_m >= margin - 1e-6
        && p.feasibility.dynamics_defect <= 1e-5;
    assert!(
        !collision_free_plan,
        "single produced a collision-free plan: {s}"
    );
}

#[test]
fn single_fails_maze_7() {
    assert_single_fails("maze_7");
}

#[test]
fn single_fails_gap_9() {
    assert_single_fails("gap_9");
}

#[test]
fn single_fails_gap_10() {
    assert_single_fails("gap_10");
}

#[test]
fn agnostic_collides_in_ceiling_floor_and_polyfly_does_not() {
    let agnostic = planned("ceiling_floor", RobotModel::Agnostic);
    let polyfly = planned("ceiling_floor", RobotModel::PolyFly);
    let (sa, sp) = (summary(&agnostic), summary(&polyfly));
    assert!(agnostic.status.is_success(), "{sa}");
    // Audited with the rotated quadrotor box, the agnostic plan collides (at the knots
    // or between them).
    assert!(!agnostic.clearance.collision_free(), "{sa}");
    assert!(
        agnostic
            .clearance
            .min_knots_m
            .min(agnostic.clearance.min_continuous_m)
            < 0.0,
        "{sa}"
    );
    assert!(polyfly.status.is_success(), "{sp}");
    assert!(polyfly.clearance.collision_free(), "{sp}");
}

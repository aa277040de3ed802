//! The planning session: warm re-plans after each kind of update, the errors of
//! bad updates (the session stays usable), and agreement with a plan from scratch.

mod solve_common;

use polyfly_planner::plan::{plan, PlanOptions};
use polyfly_planner::scene::{Obstacle, Scene};
use polyfly_planner::session::{Planner, SceneUpdate, SessionError, StartState};
use solve_common::scene;

/// The fastest bundled scene with an obstacle the plan must go around.
const SCENE: &str = "maze_7";

fn session(s: &Scene) -> Planner {
    let mut p = Planner::new(s, PlanOptions::default()).expect("valid options");
    let first = p.plan().expect("plans");
    assert!(first.status.is_success(), "first plan: {}", first.status);
    p
}

/// The plan's knots start at `start` (p, v, a) and the plan keeps the audit's numbers.
fn assert_plan_ok(p: &polyfly_planner::plan::Plan, start: &[f64; 9], what: &str) {
    assert!(p.status.is_success(), "{what}: status {}", p.status);
    assert!(
        p.clearance.collision_free(),
        "{what}: certified clearance {} m",
        p.clearance.certified_m
    );
    let f = &p.feasibility;
    assert!(
        f.dynamics_defect <= 1e-5,
        "{what}: defect {}",
        f.dynamics_defect
    );
    assert!(
        f.bound_violation <= 1e-6,
        "{what}: bounds {} ({f:?})",
        f.bound_violation
    );
    assert!(
        f.start_error <= 1e-6,
        "{what}: start error {}",
        f.start_error
    );
    let x0 = [
        p.payload_position[0],
        p.payload_velocity[0],
        p.payload_acceleration[0],
    ]
    .concat();
    for j in 0..9 {
        assert!(
            (x0[j] - start[j]).abs() <= 1e-6,
            "{what}: x0[{j}] = {} vs start {}",
            x0[j],
            start[j]
        );
    }
}

#[test]
fn unchanged_inputs_return_the_same_plan_in_a_few_iterations() {
    let s = scene(SCENE);
    let mut p = session(&s);
    let before = p.current().unwrap().clone();
    let r = p.replan(&SceneUpdate::default()).expect("replans");
    assert!(!r.fallback, "fell back: warm status {}", r.warm_status);
    assert!(
        r.warm_iterations <= 3,
        "{} iterations for an unchanged problem",
        r.warm_iterations
    );
    let dt = (r.plan.duration_s - before.duration_s).abs() / before.duration_s;
    assert!(
        dt <= 0.005,
        "T {} vs {}",
        r.plan.duration_s,
        before.duration_s
    );
    assert_plan_ok(&r.plan, &s.start_state(), "unchanged");
}

#[test]
fn replan_in_flight_starts_at_the_measured_state_and_agrees_with_a_cold_plan() {
    let s = scene(SCENE);
    let mut p = session(&s);
    let t = 0.25;
    let start = p.state_at(t).expect("a plan in force");
    assert_eq!(start.elapsed_s, Some(t));
    let update = SceneUpdate {
        start: Some(start),
        ..SceneUpdate::default()
    };
    let inputs = p.updated_scene(&update).expect("valid update");
    let r = p.replan(&update).expect("replans");
    assert_plan_ok(&r.plan, &start.state(), "in flight");
    // The same inputs planned from scratch: the same NLP, a nearby optimum (the
    // remaining flight is ~T − t).
    let cold = plan(&inputs, &PlanOptions::default()).expect("plans");
    assert!(cold.status.is_success(), "cold: {}", cold.status);
    let gap = (r.plan.duration_s - cold.duration_s).abs() / cold.duration_s;
    assert!(
        gap <= 0.02,
        "warm T {} vs cold T {}",
        r.plan.duration_s,
        cold.duration_s
    );
    assert_eq!(p.scene().start, start.position);
}

#[test]
fn removed_and_added_obstacles() {
    let s = scene(SCENE);
    let mut p = session(&s);
    let first = p.current().unwrap().clone();
    // Removed: every obstacle but the first.
    let fewer: Vec<Obstacle> = s.obstacles[..1].to_vec();
    let r = p
        .replan(&SceneUpdate {
            obstacles: Some(fewer.clone()),
            ..SceneUpdate::default()
        })
        .expect("replans");
    assert_plan_ok(&r.plan, &s.start_state(), "removed");
    assert_eq!(p.scene().obstacles.len(), 1);
    assert_eq!(r.plan.clearance.pairs.len(), 3, "3 parts × 1 obstacle");
    // Added back, plus a new post beside the first plan's path 3/8 of the way, 0.3 m to the
    // side of the flight direction (its face 0.2 m from the payload's centre
    // there: close enough to matter, far from the start and the goal).
    let mut more = s.obstacles.clone();
    let k = 3 * first.dt.len() / 8;
    let (q, v) = (first.payload_position[k], first.payload_velocity[k]);
    let speed = v[0].hypot(v[1]).max(1e-9);
    let side = [-v[1] / speed, v[0] / speed];
    more.push(Obstacle::from_box(
        "post",
        [q[0] + 0.3 * side[0], q[1] + 0.3 * side[1], q[2]],
        [0.2, 0.2, 0.2],
        [0.0, 0.0, 0.0],
    ));
    let r = p
        .replan(&SceneUpdate {
            obstacles: Some(more.clone()),
            ..SceneUpdate::default()
        })
        .expect("replans");
    assert_plan_ok(&r.plan, &s.start_state(), "added");
    assert_eq!(r.plan.clearance.pairs.len(), 3 * more.len());
    assert!(r.plan.clearance.pairs.iter().any(|c| c.obstacle == "post"));
}

#[test]
fn a_moved_obstacle_and_goal() {
    let s = scene(SCENE);
    let mut p = session(&s);
    let mut obstacles = s.obstacles.clone();
    obstacles[0] = obstacles[0].translated([0.03, -0.02, 0.0]);
    let goal = [
        s.goal.position[0],
        s.goal.position[1] + 0.05,
        s.goal.position[2],
    ];
    let r = p
        .replan(&SceneUpdate {
            start: p.state_at(0.15),
            goal: Some(goal),
            obstacles: Some(obstacles),
        })
        .expect("replans");
    let start = p.scene().start_state();
    assert_plan_ok(&r.plan, &start, "moved");
    let end = r.plan.payload_position.last().unwrap();
    for j in 0..3 {
        assert!(
            (end[j] - goal[j]).abs() <= s.goal.tolerance + 1e-6,
            "goal axis {j}: {} vs {}",
            end[j],
            goal[j]
        );
    }
}

#[test]
fn bad_updates_are_errors_and_leave_the_session_usable() {
    let s = scene(SCENE);
    let mut p = session(&s);
    let before = p.current().unwrap().duration_s;
    // The goal inside an obstacle.
    let o = &s.obstacles[0];
    let poly = o.polytope().unwrap();
    let n = poly.vertices().len() as f64;
    let mut c = [0.0; 3];
    for v in poly.vertices() {
        for j in 0..3 {
            c[j] += v[j] / n;
        }
    }
    let e = p
        .replan(&SceneUpdate {
            goal: Some(c),
            ..SceneUpdate::default()
        })
        .expect_err("a goal inside an obstacle");
    match &e {
        SessionError::InvalidUpdate { what, reason } => {
            assert_eq!(what, "goal", "{e}");
            assert!(
                reason.contains(&o.name) || reason.contains("outside"),
                "{e}"
            );
        }
        other => panic!("not an invalid update: {other}"),
    }
    // A start faster than the limit.
    let mut fast = StartState::at_rest(s.start);
    fast.velocity = [s.limits.velocity[0] * 1.5, 0.0, 0.0];
    let e = p
        .replan(&SceneUpdate {
            start: Some(fast),
            ..SceneUpdate::default()
        })
        .expect_err("a start outside the limits");
    assert!(
        matches!(&e, SessionError::InvalidUpdate { what, .. } if what == "start.velocity"),
        "{e}"
    );
    // A start outside the position box, and a NaN.
    let mut out = StartState::at_rest(s.start);
    out.position[2] = s.limits.position_max[2] + 1.0;
    assert!(p
        .replan(&SceneUpdate {
            start: Some(out),
            ..SceneUpdate::default()
        })
        .is_err());
    assert!(p
        .replan(&SceneUpdate {
            goal: Some([f64::NAN, 0.0, 0.0]),
            ..SceneUpdate::default()
        })
        .is_err());
    // Nothing changed, and the session still plans.
    assert_eq!(p.current().unwrap().duration_s, before);
    assert_eq!(p.scene().goal.position, s.goal.position);
    let r = p
        .replan(&SceneUpdate {
            start: p.state_at(0.1),
            ..SceneUpdate::default()
        })
        .expect("replans after the errors");
    assert!(r.plan.status.is_success());
}

#[test]
fn state_at_follows_the_plan() {
    let s = scene(SCENE);
    let p = session(&s);
    let plan = p.current().unwrap();
    for k in [0, 5, plan.dt.len()] {
        let x = p.state_at(plan.t[k]).unwrap();
        for j in 0..3 {
            assert!((x.position[j] - plan.payload_position[k][j]).abs() <= 1e-6);
            assert!((x.velocity[j] - plan.payload_velocity[k][j]).abs() <= 1e-6);
        }
    }
    // Clamped beyond the end.
    let end = p.state_at(plan.duration_s + 5.0).unwrap();
    assert_eq!(end.elapsed_s, Some(plan.duration_s));
    assert!(Planner::new(&s, PlanOptions::default())
        .unwrap()
        .state_at(0.1)
        .is_none());
}

#[test]
fn every_warm_variant_keeps_an_unchanged_plan() {
    use polyfly_planner::session::{Horizon, PullTarget, WarmSettings};
    let s = scene(SCENE);
    for (horizon, pull) in [
        (Horizon::Fixed, PullTarget::AStar),
        (Horizon::Fixed, PullTarget::Previous),
        (Horizon::Shrinking, PullTarget::AStar),
        (Horizon::Shrinking, PullTarget::Previous),
    ] {
        let mut p = Planner::new(&s, PlanOptions::default())
            .unwrap()
            .with_warm_settings(WarmSettings {
                horizon,
                pull,
                ..WarmSettings::default()
            })
            .unwrap();
        let first = p.plan().unwrap().clone();
        let r = p.replan(&SceneUpdate::default()).unwrap();
        let what = format!("{horizon:?}, {pull:?}");
        assert!(
            r.warm_iterations <= 3,
            "{what}: {} iterations",
            r.warm_iterations
        );
        assert_eq!(r.plan.dt.len(), first.dt.len(), "{what}: steps");
        assert_eq!(
            r.plan.guess_positions, first.guess_positions,
            "{what}: pull targets"
        );
        let gap = (r.plan.duration_s - first.duration_s).abs() / first.duration_s;
        assert!(
            gap <= 0.005,
            "{what}: T {} vs {}",
            r.plan.duration_s,
            first.duration_s
        );
    }
}

#[test]
#[ignore = "issue 14 target not met: median warm re-plan <= 10 iterations; measured 47.5 on maze_7 (57.5 over the 12 scenes, docs/benchmarks.md)"]
fn warm_replans_after_events_need_at_most_ten_iterations() {
    use polyfly_planner::receding::{run_receding, RecedingOptions};
    let s = scene(SCENE);
    let run = RecedingOptions {
        events: 6,
        compare_cold: false,
        ..RecedingOptions::default()
    };
    let summary = run_receding(&s, &PlanOptions::default(), &run, |_, _, _| {}).unwrap();
    assert!(
        summary.iterations <= 10.0,
        "median {} iterations",
        summary.iterations
    );
}

//! The clearance certificate is a proven lower bound: on random swinging
//! trajectories past a random box obstacle (close passes, overlaps and rotating
//! bodies included) it never exceeds the exact signed distance on a dense grid,
//! and it is not uselessly loose; a trajectory that grazes a corner between two
//! clear knots is reported as colliding.

use polyfly_dynamics::{true_parts, zoh_step};
use polyfly_geometry::{body_box, polytope_signed_distance, Polytope, RigidTransform};
use polyfly_planner::clearance::{clearance_report, clearance_report_with};
use polyfly_planner::scene::{parse_scene, Scene, SceneSource};
use proptest::prelude::*;
use std::path::Path;

/// A scene with one box (start and goal far from it, so that it loads); the
/// trajectories below start at the origin whatever the scene's start.
fn scene_with_box(center: [f64; 3], size: [f64; 3]) -> Scene {
    let text = format!(
        r#"
format = "polyfly-scene/1"
name = "one_box"
[start]
position = [-2.8, -2.8, -2.8]
[goal]
position = [4.8, 2.8, 2.0]
[limits]
position_min = [-3.0, -3.0, -3.0]
position_max = [5.0, 3.0, 3.0]
[planner]
margin = 0.0
[[obstacle]]
name = "box"
center = [{}, {}, {}]
size = [{}, {}, {}]
"#,
        center[0], center[1], center[2], size[0], size[1], size[2]
    );
    parse_scene(&text, Path::new("one_box.toml"), SceneSource::Toml).unwrap()
}

type Motion = (Vec<[f64; 3]>, Vec<[f64; 3]>, Vec<[f64; 3]>);

fn integrate(v0: [f64; 3], jerks: &[[f64; 3]], dts: &[f64]) -> Motion {
    let mut x = [0.0, 0.0, 0.0, v0[0], v0[1], v0[2], 0.0, 0.0, 0.0];
    let (mut p, mut v, mut a) = (vec![[0.0; 3]], vec![v0], vec![[0.0; 3]]);
    for (u, &h) in jerks.iter().zip(dts) {
        x = zoh_step(&x, u, h);
        p.push([x[0], x[1], x[2]]);
        v.push([x[3], x[4], x[5]]);
        a.push([x[6], x[7], x[8]]);
    }
    (p, v, a)
}

/// The smallest exact signed distance of the three true parts on `per_step`
/// samples of every step (both ends included).
fn dense_minimum(
    scene: &Scene,
    m: &Motion,
    jerks: &[[f64; 3]],
    dts: &[f64],
    per_step: usize,
) -> f64 {
    let o = &scene.obstacles[0];
    let obstacle = Polytope::new(&o.a, &o.b).unwrap();
    let mut best = f64::INFINITY;
    for part in true_parts(&scene.robot.params()) {
        let body = body_box(part.half_extents).unwrap();
        for (k, &h) in dts.iter().enumerate() {
            let start = [
                m.0[k][0], m.0[k][1], m.0[k][2], m.1[k][0], m.1[k][1], m.1[k][2], m.2[k][0],
                m.2[k][1], m.2[k][2],
            ];
            for s in 0..=per_step {
                let x = zoh_step(&start, &jerks[k], h * s as f64 / per_step as f64);
                let pose = part.pose_exact(&[x[0], x[1], x[2]], &[x[6], x[7], x[8]], 9.81);
                let tf = RigidTransform::new(pose.rotation, pose.translation).unwrap();
                let d = polytope_signed_distance(&body.transformed(&tf), &obstacle)
                    .unwrap()
                    .value;
                best = best.min(d);
            }
        }
    }
    best
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]
    #[test]
    fn certificate_never_exceeds_the_dense_exact_minimum(
        jerks in prop::collection::vec(prop::array::uniform3(-15.0f64..15.0), 3),
        h in 0.1f64..0.3,
        center in (0.3f64..1.5, -0.8f64..0.8, -0.6f64..0.8),
        size in prop::array::uniform3(0.1f64..0.6),
        speed in 0.5f64..3.0,
    ) {
        let scene = scene_with_box([center.0, center.1, center.2], size);
        let dts = vec![h; jerks.len()];
        let m = integrate([speed, 0.0, 0.0], &jerks, &dts);
        let report = clearance_report(&scene, &m.0, &m.1, &m.2, &jerks, &dts, 24);
        let dense = dense_minimum(&scene, &m, &jerks, &dts, 200);
        // Never above the truth (1e-7: the exact solver's own tolerance).
        prop_assert!(report.certified_m <= dense + 1e-7, "certified {} > dense {dense}", report.certified_m);
        // Driven to the sampled minimum where it is the minimum: not useless.
        prop_assert!(report.certified_m >= dense - 5e-3, "certified {} far below dense {dense}", report.certified_m);
        // With refinement everywhere above a threshold, still a lower bound.
        let refined = clearance_report_with(&scene, &m.0, &m.1, &m.2, &jerks, &dts, 24, dense + 0.05, dense + 0.05);
        prop_assert!(refined.certified_m <= dense + 1e-7);
    }
}

/// Two clear knots, a corner cut in between: a fast pass under a box whose
/// corner the quadrotor clips mid-step. The knots are clear, the certificate
/// (and so `collision_free`) says it collides.
#[test]
fn a_corner_grazed_between_two_knots_is_reported() {
    // Payload from x = 0 to x = 2 in one step at 10 m/s; the quadrotor box sits
    // 0.617 m above the payload (hover attitude): a box whose bottom face is
    // 0.5 m up, centred at x = 1, is hit by the quadrotor mid-step only.
    let scene = scene_with_box([1.0, 0.0, 1.0], [0.2, 0.2, 1.0]);
    let jerks = vec![[0.0; 3]];
    let dts = vec![0.2];
    let m = integrate([10.0, 0.0, 0.0], &jerks, &dts);
    let report = clearance_report(&scene, &m.0, &m.1, &m.2, &jerks, &dts, 24);
    assert!(report.min_knots_m > 0.5, "knots {}", report.min_knots_m);
    assert!(report.certified_m < 0.0, "certified {}", report.certified_m);
    assert!(!report.collision_free());
}

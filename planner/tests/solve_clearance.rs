//! The clearance report against a brute-force exact audit: on a short swinging
//! trajectory past a wall, the reported minima match the exact signed distance
//! on a 400-per-step grid (never above it, at most 0.1 mm below it: the report
//! refines the minimum between samples), and the knot minima are exact.

use polyfly_dynamics::true_parts;
use polyfly_geometry::{body_box, polytope_signed_distance, Polytope, RigidTransform};
use polyfly_planner::clearance::clearance_report;
use polyfly_planner::scene::{parse_scene, SceneSource};
use std::path::Path;

const SCENE: &str = r#"
format = "polyfly-scene/1"
name = "one_wall"
[start]
position = [0.0, 0.0, 0.0]
[goal]
position = [2.0, 0.0, 0.0]
[limits]
position_min = [-1.0, -2.0, -1.0]
position_max = [5.0, 2.0, 1.0]
[[obstacle]]
name = "wall"
center = [1.0, 0.55, 0.3]
size = [0.3, 0.4, 2.0]
"#;

#[test]
fn clearance_report_matches_a_dense_exact_audit() {
    let scene = parse_scene(SCENE, Path::new("one_wall.toml"), SceneSource::Toml).unwrap();
    // 4 steps with strong lateral jerk so that the quadrotor box swings between knots.
    let dts = [0.3, 0.3, 0.3, 0.3];
    let jerks = [
        [8.0, 6.0, 0.0],
        [-8.0, -12.0, 2.0],
        [-8.0, 12.0, -2.0],
        [8.0, -6.0, 0.0],
    ];
    let (mut p, mut v, mut a) = (vec![[0.0; 3]], vec![[1.5, 0.0, 0.0]], vec![[0.0; 3]]);
    for (k, &h) in dts.iter().enumerate() {
        let u = jerks[k];
        let (pk, vk, ak) = (p[k], v[k], a[k]);
        p.push(std::array::from_fn(|d| {
            pk[d] + vk[d] * h + ak[d] * h * h / 2.0 + u[d] * h * h * h / 6.0
        }));
        v.push(std::array::from_fn(|d| {
            vk[d] + ak[d] * h + u[d] * h * h / 2.0
        }));
        a.push(std::array::from_fn(|d| ak[d] + u[d] * h));
    }
    let report = clearance_report(&scene, &p, &v, &a, &jerks, &dts, 24);
    assert_eq!(report.failures, 0);
    let o = &scene.obstacles[0];
    let obstacle = Polytope::new(&o.a, &o.b).unwrap();
    for (pi, part) in true_parts(&scene.robot.params()).iter().enumerate() {
        let body = body_box(part.half_extents).unwrap();
        let dist = |k: usize, tau: f64| {
            let (pk, vk, ak, u) = (p[k], v[k], a[k], jerks.get(k).copied().unwrap_or([0.0; 3]));
            let pos: [f64; 3] = std::array::from_fn(|d| {
                pk[d] + vk[d] * tau + ak[d] * tau * tau / 2.0 + u[d] * tau.powi(3) / 6.0
            });
            let acc: [f64; 3] = std::array::from_fn(|d| ak[d] + u[d] * tau);
            let pose = part.pose_exact(&pos, &acc, 9.81);
            let tf = RigidTransform::new(pose.rotation, pose.translation).unwrap();
            polytope_signed_distance(&body.transformed(&tf), &obstacle)
                .unwrap()
                .value
        };
        let knots = (0..=dts.len())
            .map(|k| dist(k, 0.0))
            .fold(f64::INFINITY, f64::min);
        let mut dense = knots;
        for (k, &h) in dts.iter().enumerate() {
            for s in 0..400 {
                dense = dense.min(dist(k, h * s as f64 / 400.0));
            }
        }
        let pc = &report.pairs[pi];
        eprintln!(
            "{}: knots {knots:.5} dense {dense:.5} report {:.5} / {:.5}",
            pc.part, pc.knots_m, pc.continuous_m
        );
        assert!(
            (pc.knots_m - knots).abs() <= 1e-7,
            "{}: knots {} vs {knots}",
            pc.part,
            pc.knots_m
        );
        assert!(
            pc.continuous_m <= dense + 1e-7,
            "{}: {} above the dense {dense}",
            pc.part,
            pc.continuous_m
        );
        assert!(
            pc.continuous_m >= dense - 1e-4,
            "{}: {} far below the dense {dense}",
            pc.part,
            pc.continuous_m
        );
    }
    assert!(report.min_continuous_m <= report.min_knots_m);
}

//! Every cost term's analytic gradient against central finite differences,
//! at random points (relative error ≤ 1e-6 in the max norm).

#![allow(clippy::needless_range_loop)]

mod common;

use common::{corridor_scene, finite_difference, objective, relative_error};
use polyfly_autotrans::costs::{smoothed_l1, thrust_and_axis};
use polyfly_autotrans::minco::Minco;
use polyfly_autotrans::planner::cost_params;
use polyfly_autotrans::AutoTransOptions;
use polyfly_dynamics::{flatness_map, FlatOutput};
use polyfly_planner::guess::SplitMix64;

const WALL: &str = r#"
[[obstacle]]
name = "block"
center = [1.5, 0.25, 0.6]
size = [0.4, 0.4, 0.6]
"#;

fn check(weights: [f64; 6], seeds: std::ops::Range<u64>, h: f64, what: &str) {
    let scene = corridor_scene(3.0, WALL);
    for seed in seeds {
        let (obj, x) = objective(&scene, 4, weights, seed);
        let mut g = vec![0.0; x.len()];
        let f = obj.cost_and_gradient(&x, &mut g);
        assert!(f.is_finite() && f > 0.0, "{what}: cost {f} at seed {seed}");
        let fd = finite_difference(
            &|x| {
                let mut gg = vec![0.0; x.len()];
                obj.cost_and_gradient(x, &mut gg)
            },
            &x,
            h,
        );
        let err = relative_error(&g, &fd);
        assert!(
            err <= 1e-6,
            "{what}: relative error {err:e} at seed {seed}\nanalytic {g:?}\nfd {fd:?}"
        );
    }
}

#[test]
fn time_and_energy_gradient() {
    check([500.0, 0.0, 0.0, 0.0, 0.0, 0.0], 0..3, 1e-6, "time");
    check([0.0, 1.0, 0.0, 0.0, 0.0, 0.0], 0..6, 1e-6, "energy");
}

#[test]
fn obstacle_gradient() {
    // The block is near the line: the payload, cable and quadrotor spheres touch it.
    check([0.0, 0.0, 55_000.0, 0.0, 0.0, 0.0], 0..6, 1e-7, "obstacle");
}

#[test]
fn feasibility_gradient() {
    check([0.0, 0.0, 0.0, 400.0, 0.0, 0.0], 0..6, 1e-6, "feasibility");
}

#[test]
fn position_box_gradient() {
    check(
        [0.0, 0.0, 0.0, 0.0, 0.0, 55_000.0],
        0..6,
        1e-6,
        "position box",
    );
}

#[test]
fn thrust_tilt_gradient() {
    check([0.0, 0.0, 0.0, 0.0, 400.0, 0.0], 0..6, 1e-6, "thrust/tilt");
}

#[test]
fn total_gradient() {
    check(
        [500.0, 1.0, 55_000.0, 400.0, 400.0, 55_000.0],
        10..14,
        1e-7,
        "total",
    );
}

#[test]
fn penalty_terms_are_active_at_the_test_points() {
    // Each check above must be able to fail: its term is non-zero there.
    let scene = corridor_scene(3.0, WALL);
    for (k, w) in [
        [0.0, 0.0, 55_000.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 400.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 400.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 55_000.0],
    ]
    .into_iter()
    .enumerate()
    {
        let (obj, x) = objective(&scene, 4, w, 0);
        let mut g = vec![0.0; x.len()];
        assert!(obj.cost_and_gradient(&x, &mut g) > 0.0, "term {k} inactive");
    }
}

#[test]
fn sample_dynamics_gradient_and_flatness_map() {
    let scene = corridor_scene(3.0, "");
    let mut p = cost_params(&scene, &AutoTransOptions::published());
    p.thrust_range = [9.0, 9.5];
    p.tilt_max = 0.05;
    let robot = scene.robot.params();
    let mut rng = SplitMix64::new(7);
    for _ in 0..20 {
        let v: Vec<f64> = (0..9).map(|_| 3.0 * rng.next_symmetric()).collect();
        let (a, j, s) = ([v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]);
        // Thrust and tilt agree with the dynamics crate's flatness map.
        let (f, b3z) = thrust_and_axis(
            &a,
            &j,
            &s,
            robot.quad_mass,
            robot.payload_mass,
            robot.cable_length,
            p.gravity,
        );
        let flat = FlatOutput {
            acceleration: a,
            jerk: j,
            snap: s,
            ..Default::default()
        };
        let full = flatness_map(&robot, &flat).expect("flatness map");
        assert!(
            (f - full.thrust).abs() <= 1e-9 * full.thrust,
            "thrust {f} vs {}",
            full.thrust
        );
        assert!(
            (b3z - full.tilt.cos()).abs() <= 1e-9,
            "b3z {b3z} vs {}",
            full.tilt.cos()
        );
        let (val, g) = p.dynamics(&a, &j, &s);
        let fd = finite_difference(
            &|x| {
                p.dynamics(
                    &[x[0], x[1], x[2]],
                    &[x[3], x[4], x[5]],
                    &[x[6], x[7], x[8]],
                )
                .0
            },
            &v,
            1e-6,
        );
        let flat_g: Vec<f64> = g.iter().flatten().copied().collect();
        if val > 0.0 {
            assert!(relative_error(&flat_g, &fd) <= 1e-6);
        }
    }
}

#[test]
fn smoothed_l1_is_c1() {
    let mu = 0.05;
    for x in [-0.1, 0.0, 0.01, 0.025, 0.049, 0.05, 0.3] {
        let (_, d) = smoothed_l1(x, mu);
        let h = 1e-7;
        let fd = (smoothed_l1(x + h, mu).0 - smoothed_l1(x - h, mu).0) / (2.0 * h);
        assert!((d - fd).abs() < 1e-6, "x {x}: {d} vs {fd}");
    }
}

#[test]
fn minco_interpolates_and_is_c6() {
    let head = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.5, 0.0],
        [0.0, 0.0, 0.2],
    ];
    let tail = [[3.0, 1.0, 0.5], [0.0; 3], [0.0; 3], [0.0; 3]];
    let q = [[1.0, 0.5, 0.0], [2.0, 0.2, 0.3]];
    let t = [0.7, 1.1, 0.9];
    let m = Minco::new(head, tail, &q, &t).expect("minco");
    for d in 0..4 {
        for a in 0..3 {
            assert!((m.piece_derivative(0, d, 0.0)[a] - head[d][a]).abs() < 1e-9);
            assert!((m.piece_derivative(2, d, t[2])[a] - tail[d][a]).abs() < 1e-9);
        }
    }
    for i in 0..2 {
        for a in 0..3 {
            assert!((m.piece_derivative(i, 0, t[i])[a] - q[i][a]).abs() < 1e-9);
        }
        for d in 0..=6 {
            let l = m.piece_derivative(i, d, t[i]);
            let r = m.piece_derivative(i + 1, d, 0.0);
            for a in 0..3 {
                assert!(
                    (l[a] - r[a]).abs() < 1e-7 * (1.0 + l[a].abs()),
                    "d {d}: {l:?} vs {r:?}"
                );
            }
        }
    }
}

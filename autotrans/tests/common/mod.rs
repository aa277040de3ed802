//! Shared helpers of the AutoTrans tests.
#![allow(dead_code)]

use std::path::Path;

use polyfly_autotrans::planner::{cost_params, scene_esdf, Objective};
use polyfly_autotrans::AutoTransOptions;
use polyfly_planner::guess::SplitMix64;
use polyfly_planner::scene::{parse_scene, Scene, SceneSource};

/// A scene from TOML text.
pub fn scene(text: &str) -> Scene {
    parse_scene(text, Path::new("test.toml"), SceneSource::Toml).expect("test scene parses")
}

/// A scene along x from (0,0,0.5) to (`length`,0,0.5) with the given extra TOML.
pub fn corridor_scene(length: f64, obstacles: &str) -> Scene {
    scene(&format!(
        r#"
format = "polyfly-scene/1"
name = "test"
[start]
position = [0.0, 0.0, 0.5]
[goal]
position = [{length}, 0.0, 0.5]
tolerance = 0.05
[limits]
position_min = [-1.0, -2.0, 0.0]
position_max = [{max}, 2.0, 1.5]
velocity = 2.0
acceleration = 3.0
jerk = 10.0
{obstacles}
"#,
        max = length + 1.0
    ))
}

/// Central finite differences of `f` at `x` with step `h` (relative to max(1, |x_i|)).
pub fn finite_difference(f: &dyn Fn(&[f64]) -> f64, x: &[f64], h: f64) -> Vec<f64> {
    (0..x.len())
        .map(|i| {
            let hi = h * x[i].abs().max(1.0);
            let mut xp = x.to_vec();
            let mut xm = x.to_vec();
            xp[i] += hi;
            xm[i] -= hi;
            (f(&xp) - f(&xm)) / (2.0 * hi)
        })
        .collect()
}

/// `‖a − b‖∞ / ‖b‖∞`.
pub fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    let num = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    let den = b.iter().fold(0.0f64, |m, y| m.max(y.abs()));
    num / den.max(1e-300)
}

/// The objective of a scene with all weights zero except those set by `weights`
/// (time, energy, obstacle, feasibility, quad, position box), M pieces along the straight line
/// with waypoints perturbed by `seed`.
pub fn objective(
    scene: &Scene,
    pieces: usize,
    weights: [f64; 6],
    seed: u64,
) -> (Objective, Vec<f64>) {
    let opts = AutoTransOptions::published();
    let mut params = cost_params(scene, &opts);
    params.w_obstacle = weights[2];
    params.w_feasibility = weights[3];
    params.w_quad = weights[4];
    params.w_box = weights[5];
    // A low ceiling so that the position-box term is active.
    params.position_max[2] = 0.45;
    // A narrow thrust band and tilt cone so that the thrust/tilt term is active.
    params.thrust_range = [8.5, 9.0];
    params.tilt_max = 0.1;
    let esdf = scene_esdf(scene, &opts).expect("esdf");
    let head = [scene.start, [0.3, 0.1, 0.0], [0.2, -0.1, 0.1], [0.0; 3]];
    let tail = [scene.goal.position, [0.0; 3], [0.0; 3], [0.0; 3]];
    let mut rng = SplitMix64::new(seed);
    let q: Vec<[f64; 3]> = (1..pieces)
        .map(|i| {
            let f = i as f64 / pieces as f64;
            std::array::from_fn(|d| {
                scene.start[d]
                    + f * (scene.goal.position[d] - scene.start[d])
                    + 0.3 * rng.next_symmetric()
            })
        })
        .collect();
    let t: Vec<f64> = (0..pieces)
        .map(|_| 0.4 + 0.8 * (0.5 + 0.5 * rng.next_symmetric()))
        .collect();
    let obj = Objective {
        head,
        tail,
        pieces,
        samples: 32,
        params,
        esdf,
        time_weight: weights[0],
        energy_weight: weights[1],
    };
    (obj, Objective::encode(&q, &t))
}

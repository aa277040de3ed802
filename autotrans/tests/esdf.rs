//! The ESDF against exact distances to boxes, away from the resolution limit.

mod common;

use polyfly_autotrans::esdf::Esdf;
use polyfly_planner::guess::SplitMix64;
use polyfly_planner::scene::Obstacle;

/// Exact signed distance from `p` to the axis-aligned box `centre ± half`.
fn box_distance(p: [f64; 3], centre: [f64; 3], half: [f64; 3]) -> f64 {
    let q: [f64; 3] = std::array::from_fn(|d| (p[d] - centre[d]).abs() - half[d]);
    let outside = q.iter().map(|v| v.max(0.0).powi(2)).sum::<f64>().sqrt();
    let inside = q[0].max(q[1]).max(q[2]).min(0.0);
    outside + inside
}

#[test]
fn esdf_matches_exact_box_distances() {
    let boxes = [
        ([0.0, 0.0, 0.0], [0.5, 0.3, 0.4]),
        ([1.6, -0.4, 0.2], [0.25, 0.6, 0.3]),
    ];
    let obstacles: Vec<Obstacle> = boxes
        .iter()
        .enumerate()
        .map(|(i, (c, h))| Obstacle::from_box(format!("b{i}"), *c, h.map(|v| 2.0 * v), [0.0; 3]))
        .collect();
    let res = 0.1;
    let esdf = Esdf::new(&obstacles, [-2.0, -2.0, -1.5], [3.5, 2.0, 1.5], res, 0.0).expect("esdf");
    let mut rng = SplitMix64::new(3);
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for _ in 0..4000 {
        let p = [
            0.75 + 2.0 * rng.next_symmetric(),
            1.5 * rng.next_symmetric(),
            1.0 * rng.next_symmetric(),
        ];
        let exact = boxes
            .iter()
            .map(|(c, h)| box_distance(p, *c, *h))
            .fold(f64::INFINITY, f64::min);
        // Away from the resolution limit: outside the obstacles, more than two
        // voxels from them.
        if exact < 2.0 * res {
            continue;
        }
        let (d, g) = esdf.distance_gradient(&p);
        worst = worst.max((d - exact).abs());
        // Voxel centres quantise the surface by up to half a voxel per axis.
        assert!(
            (d - exact).abs() <= 0.75 * res,
            "at {p:?}: esdf {d} vs exact {exact}"
        );
        // The gradient is that of the trilinear cell (central differences
        // inside the cell).
        for a in 0..3 {
            let h = 1e-7;
            let (mut pp, mut pm) = (p, p);
            pp[a] += h;
            pm[a] -= h;
            let fd = (esdf.distance_gradient(&pp).0 - esdf.distance_gradient(&pm).0) / (2.0 * h);
            assert!(
                (fd - g[a]).abs() < 1e-5,
                "gradient {a} at {p:?}: {} vs {fd}",
                g[a]
            );
        }
        checked += 1;
    }
    assert!(checked > 1000, "only {checked} points checked");
    assert!(worst > 0.0);
    eprintln!("ESDF vs exact: {checked} points, worst |error| {worst:.4} m");
}

#[test]
fn esdf_is_negative_inside_and_inflation_grows_obstacles() {
    let o = vec![Obstacle::from_box("b", [0.0; 3], [1.0, 1.0, 1.0], [0.0; 3])];
    let plain = Esdf::new(&o, [-2.0; 3], [2.0; 3], 0.1, 0.0).expect("esdf");
    let inflated = Esdf::new(&o, [-2.0; 3], [2.0; 3], 0.1, 0.09).expect("esdf");
    assert!(plain.distance_gradient(&[0.0, 0.0, 0.0]).0 < -0.3);
    let p = [1.0, 0.03, -0.02];
    let (a, b) = (
        plain.distance_gradient(&p).0,
        inflated.distance_gradient(&p).0,
    );
    assert!(
        (a - b - 0.1).abs() < 0.02,
        "inflation by one voxel: {a} vs {b}"
    );
}

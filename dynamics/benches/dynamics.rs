//! Benchmarks: the per-knot pose jets (3 parts, Dual2<3>), the flatness map and
//! the ZOH step (the OBCA block itself is benchmarked in polyfly-geometry).

use criterion::{criterion_group, criterion_main, Criterion};
use polyfly_ad::{Dual2, Scalar};
use polyfly_dynamics::{flatness_map, pose_map, true_parts, zoh_step, FlatOutput, RobotParams};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let params = RobotParams::default();
    let a = [1.5, -0.7, 0.9];
    let parts = true_parts(&params);
    c.bench_function("pose_jets_per_knot_3_parts_dual2_3", |b| {
        b.iter(|| {
            let ad = Dual2::<3>::variables(black_box(a));
            let map = pose_map(&ad, params.gravity);
            let zero = [Dual2::<3>::cst(0.0); 3];
            parts
                .iter()
                .map(|part| part.pose_from_map(&zero, &map))
                .collect::<Vec<_>>()
        })
    });
    let flat = FlatOutput {
        acceleration: a,
        jerk: [1.0, 0.5, -0.3],
        snap: [0.2, 0.1, 0.0],
        ..Default::default()
    };
    c.bench_function("flatness_map", |b| {
        b.iter(|| flatness_map(black_box(&params), black_box(&flat)).unwrap())
    });
    let x = [0.1; 9];
    c.bench_function("zoh_step", |b| {
        b.iter(|| zoh_step(black_box(&x), black_box(&[1.0, 2.0, 3.0]), black_box(0.1)))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);

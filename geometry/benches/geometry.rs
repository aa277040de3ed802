//! Benchmarks: exact box–box distance (target ≤ 100 µs; closed form, Clarabel SOCP,
//! certified GJK), the OBCA block value +
//! Jacobian + Hessian (target ≤ 2 µs), the dual SOCP, the SAT.

use criterion::{criterion_group, criterion_main, Criterion};
use polyfly_ad::Dual2;
use polyfly_geometry::vec3;
use polyfly_geometry::{
    body_box, box_box_sat, box_distance, box_signed_distance, obca_dual_multipliers, BoxObcaBlock,
    OrientedBox, PoseJet, RigidTransform,
};
use std::hint::black_box;

fn boxes() -> (OrientedBox, OrientedBox, OrientedBox) {
    let a = OrientedBox::new([0.1, 0.2, 0.3], [0.1, 0.1, 0.05], vec3::rpy(0.3, -0.4, 0.2)).unwrap();
    let far =
        OrientedBox::new([1.0, -0.5, 0.8], [0.1, 1.0, 1.5], vec3::rpy(0.0, 0.0, 0.7)).unwrap();
    let near =
        OrientedBox::new([0.25, 0.2, 0.3], [0.1, 1.0, 1.5], vec3::rpy(0.0, 0.0, 0.7)).unwrap();
    (a, far, near)
}

fn bench(c: &mut Criterion) {
    let (a, far, near) = boxes();
    c.bench_function("box_box_distance_separated", |b| {
        b.iter(|| box_distance(black_box(&a), black_box(&far)).unwrap())
    });
    c.bench_function("box_box_distance_clarabel_socp", |b| {
        let (pa, pf) = (a.to_polytope(), far.to_polytope());
        b.iter(|| polyfly_geometry::polytope_distance_socp(black_box(&pa), black_box(&pf)).unwrap())
    });
    c.bench_function("polytope_distance_certified_gjk", |b| {
        let (pa, pf) = (a.to_polytope(), far.to_polytope());
        b.iter(|| polyfly_geometry::polytope_distance(black_box(&pa), black_box(&pf)).unwrap())
    });
    c.bench_function("box_box_signed_distance_overlapping", |b| {
        b.iter(|| box_signed_distance(black_box(&a), black_box(&near)).unwrap())
    });
    c.bench_function("box_box_sat", |b| {
        b.iter(|| box_box_sat(black_box(&a), black_box(&far)))
    });

    let body = body_box([0.1, 0.1, 0.05]).unwrap();
    let obs = far.to_polytope();
    let pose = RigidTransform::new(*a.rotation(), *a.center()).unwrap();
    c.bench_function("obca_dual_socp", |b| {
        b.iter(|| obca_dual_multipliers(black_box(&body), black_box(&obs), &pose).unwrap())
    });

    c.bench_function("obca_duals_closed_form_box_box", |b| {
        b.iter(|| {
            polyfly_geometry::box_obca_duals(black_box([0.1, 0.1, 0.05]), &pose, black_box(&far))
                .unwrap()
        })
    });

    // OBCA block with a θ-dependent pose jet (the quadrotor case).
    let th = Dual2::<3>::variables([0.3, -0.4, 0.2]);
    let rot = vec3::rpy(th[0], th[1], th[2]);
    let off = [th[0] * 0.5, th[1] * 0.5, th[2] * 0.5];
    let jet = PoseJet::<3>::from_dual(&[0.1, 0.2, 0.3], &off, &rot, true, true);
    let block = BoxObcaBlock::new(obs.normals(), obs.offsets(), &[0.1, 0.1, 0.05]);
    let lo = [0.1, 0.0, 0.3, 0.0, 0.2, 0.05];
    let lb = [0.0, 0.2, 0.1, 0.0, 0.3, 0.0];
    let y = [1.0, -0.5, 0.3, 0.2, 0.7];
    c.bench_function("obca_block_value_jac_hess", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            let v = block.values(black_box(&jet), black_box(&lo), black_box(&lb));
            block.jacobian(black_box(&jet), &lo, |_, _, x| acc += x);
            let mut tt = [[0.0; 3]; 3];
            block.hessian(black_box(&jet), &lo, &y, &mut tt, |_, _, x| acc += x);
            (v, acc, tt)
        })
    });
    c.bench_function("obca_block_values_only", |b| {
        b.iter(|| block.values(black_box(&jet), black_box(&lo), black_box(&lb)))
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);

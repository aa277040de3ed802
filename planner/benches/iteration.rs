//! One planner iteration, piece by piece, on maze_3 and gap_10, with the solver's own
//! code ([`KktProbe`]) at the solver's iterate 0 of the warm-started planner NLP (the
//! settings `plan()` uses):
//!
//! * `prepare`: the NLP's per-point work (pose jets of every knot);
//! * `eval_g`, `eval_jac_g`, `eval_h`: all constraint blocks' values, their Jacobian,
//!   and the Lagrangian Hessian, through the solver's evaluator (scaling, checks),
//!   at a prepared point;
//! * `kkt_assembly`: Σ and the fill of the reduced KKT matrix;
//! * `factor`: one numeric LDLᵀ (with its fill) at the δw, δc the inertia correction
//!   chose at this point;
//! * `inertia_correction`: the whole correction loop as at iteration 0;
//! * `solve`: one backsolve of the reduced system, no refinement;
//! * `solve_refined`: the solver's Newton step (right-hand side, slack elimination,
//!   backsolve, iterative refinement, slack steps).
//!
//! Run: `cargo bench -p polyfly-planner --bench iteration` (filter e.g. `-- gap_10`).

use criterion::{criterion_group, criterion_main, Criterion};
use polyfly_planner::plan::{prepare_nlp, PlanOptions};
use polyfly_planner::scene::load_scene;
use polyfly_solver::ipm::KktProbe;
use polyfly_solver::Solver;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

fn bench_iteration(c: &mut Criterion) {
    for name in ["maze_3", "gap_10"] {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../scenes/{name}.toml"));
        let scene = load_scene(&path).expect("bundled scene");
        let opts = PlanOptions::default();
        let prepared = prepare_nlp(&scene, &opts).expect("prepared NLP");
        let mut settings = opts.default_solver_settings();
        settings.print_level = 0;
        // Cross-check: the δw of the first step of a real solve from the same start.
        let first_step_delta_w = {
            let mut s = settings.clone();
            s.max_iter = 1;
            s.keep_history = true;
            let result = Solver::new(prepared.nlp.clone(), s)
                .expect("solver set-up")
                .solve();
            result
                .history
                .and_then(|h| h.get(1).map(|r| r.regularization.unwrap_or(0.0)))
        };
        let mut probe = KktProbe::new(prepared.nlp, settings).expect("probe set-up");
        probe.eval_hessian().expect("Hessian at iterate 0");
        let ic = probe
            .factor_with_inertia_correction()
            .expect("inertia correction at iterate 0");
        let dims = probe.dims();
        eprintln!(
            "{name}: n {}, m {} ({} slacks), nnz(J) {}, nnz(H) {}, KKT dim {} nnz {}; \
             iterate 0: mu {:.2e}, inertia correction delta_w {:.3e} delta_c {:.1e} \
             after {} factorizations (a 1-iteration solve's first step: delta_w {:?})",
            dims.n,
            dims.m,
            dims.slacks,
            dims.jacobian_nnz,
            dims.hessian_nnz,
            dims.kkt_dim,
            dims.kkt_nnz,
            probe.mu(),
            ic.delta_w,
            ic.delta_c,
            ic.factorizations,
            first_step_delta_w,
        );

        let mut group = c.benchmark_group(format!("iteration/{name}"));
        group
            .sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2));
        // The NLP caches its pose jets per knot: alternate between two points so that
        // every `prepare` recomputes them, as at a new iterate.
        let x0 = probe.x().to_vec();
        let x1: Vec<f64> = x0.iter().map(|v| v * (1.0 + 1e-9)).collect();
        let mut flip = false;
        group.bench_function("prepare", |b| {
            b.iter(|| {
                flip = !flip;
                probe
                    .prepare_at(if flip { &x1 } else { &x0 })
                    .expect("prepare")
            })
        });
        group.bench_function("eval_g", |b| {
            b.iter(|| black_box(probe.eval_constraints().expect("g").len()))
        });
        group.bench_function("eval_jac_g", |b| {
            b.iter(|| black_box(probe.eval_jacobian().expect("Jacobian").len()))
        });
        group.bench_function("eval_h", |b| {
            b.iter(|| black_box(probe.eval_hessian().expect("Hessian").len()))
        });
        group.bench_function("kkt_assembly", |b| {
            b.iter(|| {
                black_box(
                    probe
                        .assemble(ic.delta_w, ic.delta_c)
                        .expect("assembly")
                        .len(),
                )
            })
        });
        group.bench_function("factor", |b| {
            b.iter(|| black_box(probe.factor(ic.delta_w, ic.delta_c).expect("factor")))
        });
        group.bench_function("inertia_correction", |b| {
            b.iter(|| {
                black_box(
                    probe
                        .factor_with_inertia_correction()
                        .expect("inertia correction"),
                )
            })
        });
        // the reduced right-hand side of the solver's own Newton step at this point
        probe.newton_step().expect("Newton step");
        let rhs = probe.reduced_rhs().to_vec();
        let mut x = rhs.clone();
        group.bench_function("solve", |b| {
            b.iter(|| {
                x.copy_from_slice(&rhs);
                probe.solve_reduced_unrefined(&mut x).expect("solve");
                black_box(&x);
            })
        });
        group.bench_function("solve_refined", |b| {
            b.iter(|| black_box(probe.newton_step().expect("Newton step").0.len()))
        });
        group.finish();
    }
}

criterion_group!(benches, bench_iteration);
criterion_main!(benches);

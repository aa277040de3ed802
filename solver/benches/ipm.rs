//! The interior-point solver on an NLP-level synthetic optimal-control problem with
//! the shape of the PolyFly NLP: N = 100 stages, a triple integrator (9 states, 3
//! jerks, a free time step per stage) and 8 OBCA-style collision pairs per stage
//! (6 + 6 dual multipliers ≥ 0, a bilinear distance row, 3 linear rows and a
//! quadratic norm row each). Prints the time split of one solve (function
//! evaluations, linear algebra, the rest = the solver's own overhead) and benches
//! the whole solve.

use criterion::{criterion_group, criterion_main, Criterion};
use polyfly_solver::ad::Scalar;
use polyfly_solver::block::{BlockNlp, BlockNlpBuilder, ConstraintBlock, ObjectiveBlock};
use polyfly_solver::{Settings, Solver};

const N: usize = 100;
const PAIRS: usize = 8;
const NX: usize = 9;

/// x_{k+1} − (x_k + dt f(x_k, u_k)) with f = (v, a, u).
struct Dynamics;
impl ConstraintBlock<22, 9> for Dynamics {
    fn eval<S: Scalar>(&self, z: &[S; 22], out: &mut [S; 9]) {
        let dt = z[12];
        for j in 0..3 {
            let (p, v, a, u) = (z[j], z[3 + j], z[6 + j], z[9 + j]);
            out[j] = z[13 + j] - (p + v * dt + a * dt * dt * 0.5 + u * dt * dt * dt * (1.0 / 6.0));
            out[3 + j] = z[16 + j] - (v + a * dt + u * dt * dt * 0.5);
            out[6 + j] = z[19 + j] - (a + u * dt);
        }
    }
}

/// Distance row and norm row of one (knot, obstacle) pair: inputs p (3), λ_O (6), λ_B (6).
struct Pair {
    center: [f64; 3],
    half: [f64; 3],
    body_half: f64,
}
/// Face normals +x, −x, +y, −y, +z, −z.
const NORMALS: [[f64; 3]; 6] = [
    [1., 0., 0.],
    [-1., 0., 0.],
    [0., 1., 0.],
    [0., -1., 0.],
    [0., 0., 1.],
    [0., 0., -1.],
];
impl ConstraintBlock<15, 2> for Pair {
    fn eval<S: Scalar>(&self, z: &[S; 15], out: &mut [S; 2]) {
        let mut dist = S::cst(0.0);
        let mut at = [S::cst(0.0); 3];
        for f in 0..6 {
            let a = NORMALS[f];
            let b = a[0] * self.center[0]
                + a[1] * self.center[1]
                + a[2] * self.center[2]
                + self.half[f / 2];
            let ap = z[0] * a[0] + z[1] * a[1] + z[2] * a[2] - b;
            dist += ap * z[3 + f] - z[9 + f] * self.body_half;
            for d in 0..3 {
                at[d] += z[3 + f] * a[d];
            }
        }
        out[0] = dist;
        out[1] = at[0] * at[0] + at[1] * at[1] + at[2] * at[2];
    }
}

/// Time, jerk and tracking terms of one stage: inputs p (3), u (3), dt.
struct StageCost {
    target: [f64; 3],
}
impl ObjectiveBlock<7> for StageCost {
    fn eval<S: Scalar>(&self, z: &[S; 7]) -> S {
        let mut c = z[6] * 10.0;
        for j in 0..3 {
            c += (z[j] - self.target[j]).sq() * 0.1 + z[3 + j] * z[3 + j] * 0.01;
        }
        c
    }
}

/// Builds the synthetic OCP NLP.
fn build() -> BlockNlp {
    let per_stage = NX + 3 + 1 + PAIRS * 12;
    let mut b = BlockNlpBuilder::new(N * per_stage + NX);
    let xs = |k: usize| k * per_stage;
    let goal = [8.0, 3.0, 1.0];
    for k in 0..=N {
        let s = k as f64 / N as f64;
        for j in 0..3 {
            b.set_initial_value(xs(k) + j, goal[j] * s).unwrap();
        }
    }
    // start at rest at the origin (fixed), end near the goal at rest
    for i in 0..NX {
        b.set_variable_bounds(xs(0) + i, 0.0, 0.0).unwrap();
        let v = if i < 3 { goal[i] } else { 0.0 };
        b.set_variable_bounds(xs(N) + i, v - 0.05, v + 0.05)
            .unwrap();
    }
    for k in 0..N {
        let (x, u, dt) = (xs(k), xs(k) + NX, xs(k) + NX + 3);
        for j in 0..3 {
            b.set_variable_bounds(u + j, -10.0, 10.0).unwrap();
            b.set_variable_bounds(x + 3 + j, -5.0, 5.0).unwrap();
            b.set_variable_bounds(x + 6 + j, -3.0, 3.0).unwrap();
        }
        b.set_variable_bounds(dt, 0.01, 0.2).unwrap();
        b.set_initial_value(dt, 0.1).unwrap();
        let rows = b.add_rows(&[0.0; NX], &[0.0; NX]).unwrap();
        let vars: [usize; 22] =
            std::array::from_fn(|i| if i < 13 { x + i } else { xs(k + 1) + i - 13 });
        b.add_constraint_block(vars, std::array::from_fn(|i| rows.start + i), Dynamics)
            .unwrap();
        let s = k as f64 / N as f64;
        b.add_objective_block(
            [x, x + 1, x + 2, u, u + 1, u + 2, dt],
            StageCost {
                target: [goal[0] * s, goal[1] * s, goal[2] * s],
            },
        )
        .unwrap();
        for p in 0..PAIRS {
            let lam = dt + 1 + p * 12;
            for i in 0..12 {
                b.set_variable_bounds(lam + i, 0.0, f64::INFINITY).unwrap();
                b.set_initial_value(lam + i, 0.05).unwrap();
            }
            // obstacles away from the straight path, in a ring around it
            let ang = p as f64 * std::f64::consts::TAU / PAIRS as f64;
            let center = [4.0 + 3.0 * ang.cos(), 1.5 + 3.0 * ang.sin(), 4.0];
            let r = b
                .add_rows(&[0.1, f64::NEG_INFINITY], &[f64::INFINITY, 1.0])
                .unwrap();
            let vars: [usize; 15] =
                std::array::from_fn(|i| if i < 3 { x + i } else { lam + i - 3 });
            b.add_constraint_block(
                vars,
                [r.start, r.start + 1],
                Pair {
                    center,
                    half: [0.5, 0.5, 0.5],
                    body_half: 0.05,
                },
            )
            .unwrap();
            // A_Bᵀ λ_B + A_Oᵀ λ_O = 0 (identity rotation)
            let rot = b.add_rows(&[0.0; 3], &[0.0; 3]).unwrap();
            for f in 0..6 {
                for d in 0..3 {
                    let a = NORMALS[f][d];
                    if a != 0.0 {
                        b.add_linear(rot.start + d, lam + f, a).unwrap();
                        b.add_linear(rot.start + d, lam + 6 + f, a).unwrap();
                    }
                }
            }
        }
    }
    b.build().unwrap()
}

fn solve_once(print: bool) -> polyfly_solver::SolveResult {
    let mut s = Settings::default();
    s.print_level = 0;
    let mut solver = Solver::new(build(), s).unwrap();
    let r = solver.solve();
    if print {
        let st = &r.stats;
        let it = r.iterations.max(1) as f64;
        let total = st.total_time.as_secs_f64();
        eprintln!(
            "synthetic OCP (N = {N}, {PAIRS} pairs): {:?} in {} iterations, f = {:.6}; per iteration: total {:.2} ms, \
             evaluations {:.2} ms, linear algebra {:.2} ms, rest {:.2} ms = {:.1} % of the iteration",
            r.status,
            r.iterations,
            r.objective,
            1e3 * total / it,
            1e3 * st.function_eval_time.as_secs_f64() / it,
            1e3 * st.linear_algebra_time.as_secs_f64() / it,
            1e3 * st.other_time().as_secs_f64() / it,
            100.0 * st.other_time().as_secs_f64() / total
        );
    }
    r
}

fn bench(c: &mut Criterion) {
    solve_once(true);
    let mut g = c.benchmark_group("ipm");
    g.sample_size(10);
    g.bench_function("synthetic_ocp_n100_pairs8_solve", |b| {
        b.iter(|| solve_once(false))
    });
    g.finish();
    solve_once(true);
}

criterion_group!(benches, bench);
criterion_main!(benches);

//! Forward-mode AD costs in the planner's inner loop.
//!
//! - `Dual2` Hessians of OBCA-type bilinear blocks with 12 and 18 inputs
//!   (weighted outputs `Σ w_k out_k`), against num-dual 0.15 `Dual2SVec64` on the
//!   same generic code; `Dual` Jacobians of the same blocks.
//! - `BlockNlp::eval_jac_g` and `eval_h` on a synthetic optimal-control problem
//!   with 500 blocks (100 ZOH triple-integrator stages with 13 inputs and
//!   9 outputs, 400 OBCA blocks with 12 inputs), sequential and parallel.

use criterion::{criterion_group, criterion_main, Criterion};
use polyfly_solver::ad::{Dual, Dual2, Scalar};
use polyfly_solver::block::{BlockNlpBuilder, ConstraintBlock};
use polyfly_solver::NlpProblem;
use std::hint::black_box;

/// Box obstacle {y : A y ≤ b} (6 faces, unit normals).
const A: [[f64; 3]; 6] = [
    [1.0, 0.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, -1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, -1.0],
];
const B: [f64; 6] = [2.0, -1.0, 1.5, 0.5, 3.0, 0.0];
/// Body box {y : G y ≤ g} in the body frame.
const G_BODY: [f64; 6] = [0.3, 0.3, 0.2, 0.2, 0.1, 0.1];
/// A body point (cable attachment) offset in the body frame, m.
const OFFSET: [f64; 3] = [0.1, -0.05, -0.2];

/// Rotation matrix of a rotation vector (Rodrigues), row-major.
fn rotation<S: Scalar>(a: [S; 3]) -> [[S; 3]; 3] {
    let theta2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    let theta = theta2.sqrt();
    let (s, c) = theta.sin_cos();
    let k1 = s / theta;
    let k2 = (S::cst(1.0) - c) / theta2;
    let mut r = [[S::cst(0.0); 3]; 3];
    let cross = [
        [S::cst(0.0), -a[2], a[1]],
        [a[2], S::cst(0.0), -a[0]],
        [-a[1], a[0], S::cst(0.0)],
    ];
    for i in 0..3 {
        for j in 0..3 {
            let id = if i == j { 1.0 } else { 0.0 };
            r[i][j] = k1 * cross[i][j] + k2 * a[i] * a[j] + id;
        }
    }
    r
}

/// 12 inputs (p ∈ ℝ³, rotation vector a ∈ ℝ³, λ ∈ ℝ⁶), 2 outputs:
/// `Σ λ_i (A t(p, a) − b)_i` with `t = p + R(a)·offset`, and `‖Aᵀλ‖²`.
struct ObcaPoint;
impl ConstraintBlock<12, 2> for ObcaPoint {
    #[inline]
    fn eval<S: Scalar>(&self, x: &[S; 12], out: &mut [S; 2]) {
        let r = rotation([x[3], x[4], x[5]]);
        let t: [S; 3] = std::array::from_fn(|i| {
            x[i] + r[i][0] * OFFSET[0] + r[i][1] * OFFSET[1] + r[i][2] * OFFSET[2]
        });
        let mut dist = S::cst(0.0);
        let mut atl = [S::cst(0.0); 3];
        for f in 0..6 {
            let lam = x[6 + f];
            dist += (t[0] * A[f][0] + t[1] * A[f][1] + t[2] * A[f][2] - B[f]) * lam;
            for d in 0..3 {
                atl[d] += lam * A[f][d];
            }
        }
        out[0] = dist;
        out[1] = atl[0] * atl[0] + atl[1] * atl[1] + atl[2] * atl[2];
    }
}

/// 18 inputs (p, a, λ ∈ ℝ⁶, μ ∈ ℝ⁶), 5 outputs: the OBCA rows
/// `(A p − b)ᵀλ − gᵀμ`, `Gᵀμ + R(a)ᵀAᵀλ` (3 rows), `‖Aᵀλ‖²`.
struct ObcaBody;
impl ConstraintBlock<18, 5> for ObcaBody {
    #[inline]
    fn eval<S: Scalar>(&self, x: &[S; 18], out: &mut [S; 5]) {
        let r = rotation([x[3], x[4], x[5]]);
        let mut dist = S::cst(0.0);
        let mut atl = [S::cst(0.0); 3];
        for f in 0..6 {
            let (lam, mu) = (x[6 + f], x[12 + f]);
            dist +=
                (x[0] * A[f][0] + x[1] * A[f][1] + x[2] * A[f][2] - B[f]) * lam - mu * G_BODY[f];
            for d in 0..3 {
                atl[d] += lam * A[f][d];
            }
        }
        out[0] = dist;
        for d in 0..3 {
            // (Rᵀ Aᵀλ)_d + (Gᵀμ)_d with G = [I; −I]
            out[1 + d] = r[0][d] * atl[0] + r[1][d] * atl[1] + r[2][d] * atl[2] + x[12 + 2 * d]
                - x[13 + 2 * d];
        }
        out[4] = atl[0] * atl[0] + atl[1] * atl[1] + atl[2] * atl[2];
    }
}

/// ZOH triple-integrator step defect inputs (p, v, a, j, dt): 13 inputs, 9 outputs.
struct ZohStep;
impl ConstraintBlock<13, 9> for ZohStep {
    #[inline]
    fn eval<S: Scalar>(&self, x: &[S; 13], out: &mut [S; 9]) {
        let dt = x[12];
        let dt2 = dt * dt;
        let dt3 = dt2 * dt;
        for d in 0..3 {
            let (p, v, a, j) = (x[d], x[3 + d], x[6 + d], x[9 + d]);
            out[d] = -(p + v * dt + a * dt2 * 0.5 + j * dt3 / 6.0);
            out[3 + d] = -(v + a * dt + j * dt2 * 0.5);
            out[6 + d] = -(a + j * dt);
        }
    }
}

fn point<const N: usize>(seed: f64) -> [f64; N] {
    std::array::from_fn(|i| 0.3 + 0.1 * ((i as f64 + 1.0) * seed).sin())
}

/// Hessian of Σ w_k out_k with our Dual2.
fn hessian_ours<Bk: ConstraintBlock<N, M>, const N: usize, const M: usize>(
    block: &Bk,
    x: &[f64; N],
    w: &[f64; M],
) -> Dual2<N> {
    let xs = Dual2::<N>::variables(*x);
    let mut out = [Dual2::<N>::constant(0.0); M];
    block.eval(&xs, &mut out);
    let mut s = Dual2::<N>::constant(0.0);
    for k in 0..M {
        s += out[k] * w[k];
    }
    s
}

fn jacobian_ours<Bk: ConstraintBlock<N, M>, const N: usize, const M: usize>(
    block: &Bk,
    x: &[f64; N],
) -> [Dual<N>; M] {
    let xs = Dual::<N>::variables(*x);
    let mut out = [Dual::<N>::constant(0.0); M];
    block.eval(&xs, &mut out);
    out
}

/// num-dual's Dual2SVec64 behind our Scalar trait (same generic block code).
mod reference {
    use num_dual::{DualNum, DualStruct};
    use polyfly_solver::ad::Scalar;
    use std::ops::*;

    #[derive(Clone, Copy, Debug)]
    pub struct Nd<T>(pub T);
    pub trait NdNum: DualNum<Primitive = f64> + Copy + Send + Sync {}
    impl<T: DualNum<Primitive = f64> + Copy + Send + Sync> NdNum for T {}
    macro_rules! binop {
        ($tr:ident, $f:ident, $tra:ident, $fa:ident, $op:tt) => {
            impl<T: NdNum> $tr for Nd<T> { type Output = Self; fn $f(self, r: Self) -> Self { Nd(self.0 $op r.0) } }
            impl<T: NdNum> $tr<f64> for Nd<T> { type Output = Self; fn $f(self, r: f64) -> Self { Nd(self.0 $op r) } }
            impl<T: NdNum> $tra for Nd<T> { fn $fa(&mut self, r: Self) { self.0 = self.0 $op r.0; } }
            impl<T: NdNum> $tra<f64> for Nd<T> { fn $fa(&mut self, r: f64) { self.0 = self.0 $op r; } }
        };
    }
    binop!(Add, add, AddAssign, add_assign, +);
    binop!(Sub, sub, SubAssign, sub_assign, -);
    binop!(Mul, mul, MulAssign, mul_assign, *);
    binop!(Div, div, DivAssign, div_assign, /);
    impl<T: NdNum> Neg for Nd<T> {
        type Output = Self;
        fn neg(self) -> Self {
            Nd(-self.0)
        }
    }
    macro_rules! un {
        ($($f:ident),*) => { $(fn $f(self) -> Self { Nd(self.0.$f()) })* };
    }
    impl<T: NdNum + 'static> Scalar for Nd<T> {
        fn cst(v: f64) -> Self {
            Nd(T::from(v))
        }
        fn re(&self) -> f64 {
            DualStruct::re(&self.0)
        }
        un!(sqrt, exp, ln, sin, cos, tan, asin, acos, atan, sinh, cosh, tanh, recip);
        fn atan2(self, x: Self) -> Self {
            Nd(self.0.atan2(x.0))
        }
        fn powi(self, n: i32) -> Self {
            Nd(self.0.powi(n))
        }
        fn powf(self, p: f64) -> Self {
            Nd(self.0.powf(p))
        }
        fn abs(self) -> Self {
            if self.re() < 0.0 {
                -self
            } else {
                self
            }
        }
        fn sin_cos(self) -> (Self, Self) {
            let (s, c) = self.0.sin_cos();
            (Nd(s), Nd(c))
        }
    }
}

fn hessian_num_dual<Bk: ConstraintBlock<N, M>, const N: usize, const M: usize>(
    block: &Bk,
    x: &[f64; N],
    w: &[f64; M],
) -> f64 {
    use nalgebra::SVector;
    use num_dual::Dual2SVec64;
    use reference::Nd;
    let (_, _, h) = num_dual::hessian(
        |z: SVector<Dual2SVec64<N>, N>| {
            let xs: [Nd<Dual2SVec64<N>>; N] = std::array::from_fn(|i| Nd(z[i]));
            let mut out = [Nd(Dual2SVec64::<N>::from(0.0)); M];
            block.eval(&xs, &mut out);
            let mut s = Nd(Dual2SVec64::<N>::from(0.0));
            for k in 0..M {
                s += out[k] * w[k];
            }
            s.0
        },
        &SVector::from(*x),
    );
    h[(N - 1, 0)]
}

fn bench_blocks(c: &mut Criterion) {
    let x12: [f64; 12] = point(1.3);
    let w2 = [0.7, -0.4];
    let x18: [f64; 18] = point(0.7);
    let w5 = [0.7, -0.4, 0.3, 0.2, -0.9];
    // The two implementations agree (guards the comparison).
    let ours = hessian_ours(&ObcaBody, &x18, &w5).hessian_entry(17, 0);
    let theirs = hessian_num_dual(&ObcaBody, &x18, &w5);
    assert!((ours - theirs).abs() <= 1e-12 * (1.0 + theirs.abs()));

    c.bench_function("dual2_hessian_obca_12_inputs", |b| {
        b.iter(|| hessian_ours(&ObcaPoint, black_box(&x12), black_box(&w2)))
    });
    c.bench_function("num_dual_hessian_obca_12_inputs", |b| {
        b.iter(|| hessian_num_dual(&ObcaPoint, black_box(&x12), black_box(&w2)))
    });
    c.bench_function("dual2_hessian_obca_18_inputs", |b| {
        b.iter(|| hessian_ours(&ObcaBody, black_box(&x18), black_box(&w5)))
    });
    c.bench_function("num_dual_hessian_obca_18_inputs", |b| {
        b.iter(|| hessian_num_dual(&ObcaBody, black_box(&x18), black_box(&w5)))
    });
    c.bench_function("dual_jacobian_obca_12_inputs", |b| {
        b.iter(|| jacobian_ours(&ObcaPoint, black_box(&x12)))
    });
    c.bench_function("dual_jacobian_obca_18_inputs", |b| {
        b.iter(|| jacobian_ours(&ObcaBody, black_box(&x18)))
    });
    let x13: [f64; 13] = point(0.9);
    let w9 = [0.5; 9];
    c.bench_function("dual2_hessian_zoh_13_inputs", |b| {
        b.iter(|| hessian_ours(&ZohStep, black_box(&x13), black_box(&w9)))
    });
}

/// 100 stages of (p, v, a, j, dt) = 13 variables, each linked to the next by a
/// ZOH block (next state − step = 0, the "next state" part linear), and 4 OBCA
/// blocks per stage with their own 6 multipliers: 500 blocks.
fn synthetic_ocp(parallel_min_blocks: usize) -> polyfly_solver::block::BlockNlp {
    const STAGES: usize = 100;
    const PAIRS: usize = 4;
    let stage_vars = 13;
    let n = STAGES * stage_vars + STAGES * PAIRS * 6;
    let mut b = BlockNlpBuilder::new(n);
    b.set_parallel_min_blocks(parallel_min_blocks);
    let x0: Vec<f64> = (0..n)
        .map(|i| 0.2 + 0.1 * (i as f64 * 0.37).sin())
        .collect();
    b.set_initial_point(&x0).unwrap();
    let mut lam_base = STAGES * stage_vars;
    for k in 0..STAGES {
        let s = k * stage_vars;
        if k + 1 < STAGES {
            let rows = b.add_rows(&[0.0; 9], &[0.0; 9]).unwrap();
            let vars: [usize; 13] = std::array::from_fn(|i| s + i);
            let rows_arr: [usize; 9] = std::array::from_fn(|i| rows.start + i);
            b.add_constraint_block(vars, rows_arr, ZohStep).unwrap();
            for i in 0..9 {
                b.add_linear(rows.start + i, s + stage_vars + i, 1.0)
                    .unwrap();
            }
        }
        for _ in 0..PAIRS {
            let rows = b
                .add_rows(&[0.1, f64::NEG_INFINITY], &[f64::INFINITY, 1.0])
                .unwrap();
            // p = x[s..s+3], rotation vector from (v) as a stand-in attitude, λ own.
            let vars: [usize; 12] =
                std::array::from_fn(|i| if i < 6 { s + i } else { lam_base + i - 6 });
            b.add_constraint_block(vars, [rows.start, rows.start + 1], ObcaPoint)
                .unwrap();
            lam_base += 6;
        }
    }
    b.build().unwrap()
}

fn bench_block_nlp(c: &mut Criterion) {
    for (label, min_blocks) in [("sequential", usize::MAX), ("parallel", 64)] {
        let mut nlp = synthetic_ocp(min_blocks);
        let dims = nlp.dims();
        let mut x = vec![0.0; dims.n];
        nlp.initial_point(&mut x);
        let lambda: Vec<f64> = (0..dims.m).map(|i| 0.5 + 0.01 * i as f64).collect();
        let mut jv = vec![0.0; nlp.jacobian_structure().len()];
        let mut hv = vec![0.0; nlp.hessian_structure().len()];
        c.bench_function(&format!("block_nlp_500_eval_jac_g_{label}"), |b| {
            b.iter(|| nlp.eval_jac_g(black_box(&x), &mut jv).unwrap())
        });
        c.bench_function(&format!("block_nlp_500_eval_h_{label}"), |b| {
            b.iter(|| nlp.eval_h(black_box(&x), 1.0, &lambda, &mut hv).unwrap())
        });
        let mut g = vec![0.0; dims.m];
        c.bench_function(&format!("block_nlp_500_eval_g_{label}"), |b| {
            b.iter(|| {
                // A new point each time, so the value cache does not answer.
                x[0] += 1e-12;
                nlp.eval_g(black_box(&x), &mut g).unwrap()
            })
        });
    }
}

criterion_group!(benches, bench_blocks, bench_block_nlp);
criterion_main!(benches);

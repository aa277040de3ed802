//! The block-NLP helper: sparsity patterns (deduplicated, lower triangle), values
//! of g, f and their derivatives against an independent assembly and finite
//! differences on a random small multi-block problem with shared variables,
//! shared rows, linear terms and objective blocks; determinism across thread
//! counts; evaluation caching; names; error paths.

use polyfly_solver::ad::Scalar;
use polyfly_solver::block::{
    BlockNlp, BlockNlpBuilder, BlockNlpError, ConstraintBlock, ObjectiveBlock,
};
use polyfly_solver::{InitialMultipliers, NlpProblem};
use proptest::prelude::*;
use std::collections::BTreeSet;

struct Bilinear3;
impl ConstraintBlock<3, 2> for Bilinear3 {
    fn eval<S: Scalar>(&self, x: &[S; 3], out: &mut [S; 2]) {
        out[0] = x[0] * x[1] * x[2].sin();
        out[1] = (x[0] * 0.3).exp() - x[1] * x[1] * x[2];
    }
}

struct Ratio2;
impl ConstraintBlock<2, 1> for Ratio2 {
    fn eval<S: Scalar>(&self, x: &[S; 2], out: &mut [S; 1]) {
        out[0] = x[0] / (x[1] * x[1] + 1.0);
    }
}

/// Two outputs that go into the same row.
struct Twice;
impl ConstraintBlock<2, 2> for Twice {
    fn eval<S: Scalar>(&self, x: &[S; 2], out: &mut [S; 2]) {
        out[0] = x[0] * x[1];
        out[1] = x[0].cos();
    }
}

struct Quartic3;
impl ObjectiveBlock<3> for Quartic3 {
    fn eval<S: Scalar>(&self, x: &[S; 3]) -> S {
        (x[0] - x[1]).powi(4) + x[2] * x[2] * x[0]
    }
}

struct Rosen2;
impl ObjectiveBlock<2> for Rosen2 {
    fn eval<S: Scalar>(&self, x: &[S; 2]) -> S {
        (x[1] - x[0] * x[0]).sq() * 100.0 + (S::cst(1.0) - x[0]).sq()
    }
}

/// Sqrt of its input: NaN for a negative input.
struct SqrtBlock;
impl ConstraintBlock<1, 1> for SqrtBlock {
    fn eval<S: Scalar>(&self, x: &[S; 1], out: &mut [S; 1]) {
        out[0] = x[0].sqrt();
    }
}

const N: usize = 8;
const M: usize = 5;

/// Variable sets of the six blocks of the test problem.
#[derive(Clone, Debug)]
struct Layout {
    v1: [usize; 3],
    v2: [usize; 3],
    v3: [usize; 2],
    v4: [usize; 2],
    v5: [usize; 3],
    v6: [usize; 2],
}

const LINEAR: [(usize, usize, f64); 3] = [(3, 7, -1.5), (4, 5, 0.5), (1, 2, 0.25)];
const CONSTANTS: [(usize, f64); 2] = [(2, 1.0), (3, -0.5)];
const OBJ_LINEAR: [(usize, f64); 2] = [(6, 0.7), (6, 0.3)];
const OBJ_CONSTANT: f64 = 2.0;

fn build(layout: &Layout, parallel_min_blocks: usize) -> BlockNlp {
    let mut b = BlockNlpBuilder::new(N);
    b.set_parallel_min_blocks(parallel_min_blocks);
    let rows = b.add_rows(&[0.0; M], &[1.0; M]).unwrap();
    assert_eq!(rows, 0..M);
    b.add_constraint_block(layout.v1, [0, 1], Bilinear3)
        .unwrap();
    b.add_constraint_block(layout.v2, [2, 0], Bilinear3)
        .unwrap();
    b.add_constraint_block(layout.v3, [3], Ratio2).unwrap();
    b.add_constraint_block(layout.v4, [4, 4], Twice).unwrap();
    // A linear term on an entry that a block also covers (summed, not duplicated).
    b.add_linear(0, layout.v1[0], 2.0).unwrap();
    for (r, v, c) in LINEAR {
        b.add_linear(r, v, c).unwrap();
    }
    for (r, c) in CONSTANTS {
        b.add_constant(r, c).unwrap();
    }
    b.add_objective_block(layout.v5, Quartic3).unwrap();
    b.add_objective_block(layout.v6, Rosen2).unwrap();
    for (v, c) in OBJ_LINEAR {
        b.add_linear_objective(v, c).unwrap();
    }
    b.add_objective_constant(OBJ_CONSTANT).unwrap();
    b.build().unwrap()
}

/// g(x) assembled by hand from the block definitions.
fn reference_g(layout: &Layout, x: &[f64]) -> [f64; M] {
    let pick = |v: &[usize]| -> Vec<f64> { v.iter().map(|&i| x[i]).collect() };
    let mut g = [0.0; M];
    for (r, c) in CONSTANTS {
        g[r] += c;
    }
    g[0] += 2.0 * x[layout.v1[0]];
    for (r, v, c) in LINEAR {
        g[r] += c * x[v];
    }
    let mut o2 = [0.0; 2];
    let a = pick(&layout.v1);
    Bilinear3.eval(&[a[0], a[1], a[2]], &mut o2);
    g[0] += o2[0];
    g[1] += o2[1];
    let a = pick(&layout.v2);
    Bilinear3.eval(&[a[0], a[1], a[2]], &mut o2);
    g[2] += o2[0];
    g[0] += o2[1];
    let a = pick(&layout.v3);
    let mut o1 = [0.0; 1];
    Ratio2.eval(&[a[0], a[1]], &mut o1);
    g[3] += o1[0];
    let a = pick(&layout.v4);
    Twice.eval(&[a[0], a[1]], &mut o2);
    g[4] += o2[0] + o2[1];
    g
}

fn reference_f(layout: &Layout, x: &[f64]) -> f64 {
    let v5 = layout.v5.map(|i| x[i]);
    let v6 = layout.v6.map(|i| x[i]);
    OBJ_CONSTANT + x[6] + Quartic3.eval(&v5) + Rosen2.eval(&v6)
}

fn pairs_lower(vars: &[usize]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for &a in vars {
        for &b in vars {
            if a >= b {
                out.push((a, b));
            }
        }
    }
    out
}

fn layout_strategy() -> impl Strategy<Value = Layout> {
    let set3 = || prop::sample::subsequence((0..N).collect::<Vec<_>>(), 3).prop_shuffle();
    let set2 = || prop::sample::subsequence((0..N).collect::<Vec<_>>(), 2).prop_shuffle();
    (set3(), set3(), set2(), set2(), set3(), set2()).prop_map(|(a, b, c, d, e, f)| Layout {
        v1: [a[0], a[1], a[2]],
        v2: [b[0], b[1], b[2]],
        v3: [c[0], c[1]],
        v4: [d[0], d[1]],
        v5: [e[0], e[1], e[2]],
        v6: [f[0], f[1]],
    })
}

/// Dense matrices from (pattern, values), summing any duplicates.
fn dense(rows: usize, cols: usize, r: &[usize], c: &[usize], v: &[f64]) -> Vec<Vec<f64>> {
    let mut d = vec![vec![0.0; cols]; rows];
    for k in 0..v.len() {
        d[r[k]][c[k]] += v[k];
    }
    d
}

/// ∇ₓL = obj_factor ∇f + Jᵀλ, from the problem's own first derivatives.
fn lagrangian_gradient(nlp: &mut BlockNlp, x: &[f64], sigma: f64, lambda: &[f64]) -> Vec<f64> {
    let jp = nlp.jacobian_structure();
    let mut jv = vec![0.0; jp.len()];
    nlp.eval_jac_g(x, &mut jv).unwrap();
    let mut grad = vec![0.0; N];
    nlp.eval_grad_f(x, &mut grad).unwrap();
    let mut out: Vec<f64> = grad.iter().map(|g| sigma * g).collect();
    for k in 0..jp.len() {
        out[jp.cols[k]] += lambda[jp.rows[k]] * jv[k];
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_multi_block_problem(
        layout in layout_strategy(),
        x in prop::array::uniform8(-1.0f64..1.0),
        lambda in prop::array::uniform5(-2.0f64..2.0),
        sigma in 0.5f64..2.0,
    ) {
        let mut nlp = build(&layout, usize::MAX);
        let jp = nlp.jacobian_structure();
        let hp = nlp.hessian_structure();

        // Patterns: exactly the expected unions, each entry once, Hessian lower only.
        let mut expected_j = BTreeSet::new();
        for (vars, rows) in [
            (&layout.v1[..], &[0usize, 1][..]),
            (&layout.v2[..], &[2, 0][..]),
            (&layout.v3[..], &[3][..]),
            (&layout.v4[..], &[4, 4][..]),
        ] {
            for &r in rows {
                for &v in vars {
                    expected_j.insert((r, v));
                }
            }
        }
        expected_j.insert((0, layout.v1[0]));
        for (r, v, _) in LINEAR {
            expected_j.insert((r, v));
        }
        let got_j: Vec<(usize, usize)> = jp.rows.iter().copied().zip(jp.cols.iter().copied()).collect();
        let got_j_set: BTreeSet<_> = got_j.iter().copied().collect();
        prop_assert_eq!(got_j.len(), got_j_set.len(), "duplicate Jacobian entries");
        prop_assert_eq!(&got_j_set, &expected_j);
        let mut expected_h = BTreeSet::new();
        for vars in [&layout.v1[..], &layout.v2[..], &layout.v3[..], &layout.v4[..], &layout.v5[..], &layout.v6[..]] {
            expected_h.extend(pairs_lower(vars));
        }
        let got_h: Vec<(usize, usize)> = hp.rows.iter().copied().zip(hp.cols.iter().copied()).collect();
        let got_h_set: BTreeSet<_> = got_h.iter().copied().collect();
        prop_assert_eq!(got_h.len(), got_h_set.len(), "duplicate Hessian entries");
        prop_assert!(got_h.iter().all(|&(r, c)| r >= c), "upper-triangle Hessian entry");
        prop_assert_eq!(&got_h_set, &expected_h);

        // Values against the hand assembly.
        let mut g = [0.0; M];
        nlp.eval_g(&x, &mut g).unwrap();
        let g_ref = reference_g(&layout, &x);
        for r in 0..M {
            prop_assert!((g[r] - g_ref[r]).abs() <= 1e-14 * (1.0 + g_ref[r].abs()), "g[{}] {} vs {}", r, g[r], g_ref[r]);
        }
        let f = nlp.eval_f(&x).unwrap();
        let f_ref = reference_f(&layout, &x);
        prop_assert!((f - f_ref).abs() <= 1e-13 * (1.0 + f_ref.abs()), "f {} vs {}", f, f_ref);

        // Jacobian against central differences of the reference g (every entry,
        // so entries outside the pattern must have zero derivative).
        let mut jv = vec![0.0; jp.len()];
        nlp.eval_jac_g(&x, &mut jv).unwrap();
        let jd = dense(M, N, &jp.rows, &jp.cols, &jv);
        let h = 1e-6;
        for i in 0..N {
            let mut xp = x;
            let mut xm = x;
            xp[i] += h;
            xm[i] -= h;
            let (gp, gm) = (reference_g(&layout, &xp), reference_g(&layout, &xm));
            for r in 0..M {
                let fd = (gp[r] - gm[r]) / (2.0 * h);
                prop_assert!((jd[r][i] - fd).abs() <= 1e-6 * (1.0 + fd.abs()), "J[{}][{}] {} vs fd {}", r, i, jd[r][i], fd);
            }
            let fd = (reference_f(&layout, &xp) - reference_f(&layout, &xm)) / (2.0 * h);
            let mut grad = vec![0.0; N];
            nlp.eval_grad_f(&x, &mut grad).unwrap();
            prop_assert!((grad[i] - fd).abs() <= 1e-6 * (1.0 + fd.abs()), "grad f[{}] {} vs fd {}", i, grad[i], fd);
        }

        // Hessian of the Lagrangian against differences of its gradient.
        let mut hv = vec![0.0; hp.len()];
        nlp.eval_h(&x, sigma, &lambda, &mut hv).unwrap();
        let hd = dense(N, N, &hp.rows, &hp.cols, &hv);
        for j in 0..N {
            let mut xp = x;
            let mut xm = x;
            xp[j] += h;
            xm[j] -= h;
            let lp = lagrangian_gradient(&mut nlp, &xp, sigma, &lambda);
            let lm = lagrangian_gradient(&mut nlp, &xm, sigma, &lambda);
            for i in j..N {
                let fd = (lp[i] - lm[i]) / (2.0 * h);
                prop_assert!((hd[i][j] - fd).abs() <= 1e-5 * (1.0 + fd.abs()), "H[{}][{}] {} vs fd {}", i, j, hd[i][j], fd);
            }
        }

        // Same results, bit for bit, when evaluated in parallel.
        let mut par = build(&layout, 0);
        let mut jv_par = vec![0.0; jp.len()];
        par.eval_jac_g(&x, &mut jv_par).unwrap();
        let mut hv_par = vec![0.0; hp.len()];
        par.eval_h(&x, sigma, &lambda, &mut hv_par).unwrap();
        let mut g_par = [0.0; M];
        par.eval_g(&x, &mut g_par).unwrap();
        prop_assert!(jv.iter().zip(&jv_par).all(|(a, b)| a.to_bits() == b.to_bits()));
        prop_assert!(hv.iter().zip(&hv_par).all(|(a, b)| a.to_bits() == b.to_bits()));
        prop_assert!(g.iter().zip(&g_par).all(|(a, b)| a.to_bits() == b.to_bits()));
        prop_assert_eq!(par.eval_f(&x).unwrap().to_bits(), f.to_bits());
    }
}

fn fixed_layout() -> Layout {
    Layout {
        v1: [0, 1, 2],
        v2: [2, 3, 4],
        v3: [4, 5],
        v4: [6, 7],
        v5: [1, 3, 5],
        v6: [0, 6],
    }
}

#[test]
fn zero_weights_give_a_zero_hessian() {
    let mut nlp = build(&fixed_layout(), usize::MAX);
    let x = [0.1, 0.2, -0.3, 0.4, 0.5, -0.6, 0.7, 0.8];
    let mut hv = vec![1.0; nlp.hessian_structure().len()];
    nlp.eval_h(&x, 0.0, &[0.0; M], &mut hv).unwrap();
    assert!(hv.iter().all(|&v| v == 0.0));
    // Only the objective: equals the Hessian with obj_factor 1 minus nothing else.
    let mut h_obj = vec![0.0; hv.len()];
    nlp.eval_h(&x, 1.0, &[0.0; M], &mut h_obj).unwrap();
    let mut h_two = vec![0.0; hv.len()];
    nlp.eval_h(&x, 2.0, &[0.0; M], &mut h_two).unwrap();
    for (a, b) in h_obj.iter().zip(&h_two) {
        assert_eq!(2.0 * a, *b);
    }
    assert!(h_obj.iter().any(|&v| v != 0.0));
}

#[test]
fn cache_follows_the_point() {
    let layout = fixed_layout();
    let mut nlp = build(&layout, usize::MAX);
    let x1 = [0.1, 0.2, -0.3, 0.4, 0.5, -0.6, 0.7, 0.8];
    let x2 = [0.3, -0.2, 0.3, 0.1, 0.5, 0.6, -0.7, 0.2];
    let mut g = [0.0; M];
    for x in [&x1, &x2, &x1, &x1, &x2] {
        nlp.prepare(x).unwrap();
        nlp.eval_g(x, &mut g).unwrap();
        assert_eq!(g, reference_g(&layout, x));
        let f = nlp.eval_f(x).unwrap();
        assert!((f - reference_f(&layout, x)).abs() < 1e-13);
        let mut grad = [0.0; N];
        nlp.eval_grad_f(x, &mut grad).unwrap();
        assert_eq!(
            nlp.eval_f(x).unwrap(),
            f,
            "f from the gradient pass equals the value pass"
        );
    }
    // Without prepare, a new x is still noticed.
    nlp.eval_g(&x2, &mut g).unwrap();
    nlp.eval_g(&x1, &mut g).unwrap();
    assert_eq!(g, reference_g(&layout, &x1));
}

#[test]
fn bounds_start_names_and_multipliers() {
    let mut b = BlockNlpBuilder::new(2);
    let extra = b.add_variables(1);
    assert_eq!(extra, 2..3);
    b.set_variable_bounds(0, -1.0, 2.0).unwrap();
    b.set_variable_bounds(2, 0.0, f64::INFINITY).unwrap();
    b.set_initial_point(&[0.5, 0.25, 1.0]).unwrap();
    b.set_initial_value(1, -0.25).unwrap();
    b.set_variable_name(2, "dt[0]").unwrap();
    let r = b.add_row(0.0, 0.0);
    let rows = b.add_rows(&[f64::NEG_INFINITY, 1.0], &[3.0, 4.0]).unwrap();
    assert_eq!(rows, 1..3);
    b.set_row_name(r, "circle").unwrap();
    let id = b.add_constraint_block([2, 0], [r], Ratio2).unwrap();
    b.set_block_name(id, "ratio").unwrap();
    b.set_initial_multipliers(InitialMultipliers {
        lambda: vec![1.0, 2.0, 3.0],
        z_l: vec![0.0; 3],
        z_u: vec![0.5; 3],
    });
    let nlp = b.build().unwrap();
    let d = nlp.dims();
    assert_eq!((d.n, d.m), (3, 3));
    let (mut xl, mut xu, mut gl, mut gu) = (vec![0.0; 3], vec![0.0; 3], vec![0.0; 3], vec![0.0; 3]);
    nlp.bounds(&mut xl, &mut xu, &mut gl, &mut gu);
    assert_eq!(xl, [-1.0, f64::NEG_INFINITY, 0.0]);
    assert_eq!(xu, [2.0, f64::INFINITY, f64::INFINITY]);
    assert_eq!(gl, [0.0, f64::NEG_INFINITY, 1.0]);
    assert_eq!(gu, [0.0, 3.0, 4.0]);
    let mut x0 = vec![0.0; 3];
    nlp.initial_point(&mut x0);
    assert_eq!(x0, [0.5, -0.25, 1.0]);
    assert_eq!(nlp.variable_name(2).as_deref(), Some("dt[0]"));
    assert_eq!(nlp.variable_name(0), None);
    assert_eq!(nlp.constraint_name(0).as_deref(), Some("circle"));
    assert_eq!(nlp.row_name(1), None);
    assert_eq!(
        nlp.initial_multipliers().unwrap().lambda,
        vec![1.0, 2.0, 3.0]
    );
    // Only row 0 receives a block's output; rows 1 and 2 have no terms at all.
    assert_eq!(nlp.linear_rows(), vec![false, true, true]);
}

#[test]
fn index_errors_are_reported() {
    let mut b = BlockNlpBuilder::new(3);
    b.add_rows(&[0.0, 0.0], &[1.0, 1.0]).unwrap();
    let e = b.add_constraint_block([0, 3], [0], Ratio2).unwrap_err();
    assert_eq!(
        e,
        BlockNlpError::VariableOutOfRange {
            context: "constraint block #0".into(),
            index: 3,
            n: 3
        }
    );
    let e = b.add_constraint_block([1, 1], [0], Ratio2).unwrap_err();
    assert!(
        matches!(
            e,
            BlockNlpError::RepeatedVariable {
                var: 1,
                first: 0,
                second: 1,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("variable 1 is repeated"), "{e}");
    let e = b.add_constraint_block([0, 1], [2], Ratio2).unwrap_err();
    assert!(
        matches!(e, BlockNlpError::RowOutOfRange { index: 2, m: 2, .. }),
        "{e}"
    );
    let e = b.add_objective_block([2, 0, 2], Quartic3).unwrap_err();
    assert!(e.to_string().starts_with("objective block #0"), "{e}");
    assert!(matches!(
        b.add_linear(5, 0, 1.0),
        Err(BlockNlpError::RowOutOfRange { index: 5, .. })
    ));
    assert!(matches!(
        b.add_linear(0, 9, 1.0),
        Err(BlockNlpError::VariableOutOfRange { index: 9, .. })
    ));
    assert!(matches!(
        b.add_linear(0, 0, f64::NAN),
        Err(BlockNlpError::NonFinite { .. })
    ));
    assert!(matches!(
        b.add_constant(2, 1.0),
        Err(BlockNlpError::RowOutOfRange { .. })
    ));
    assert!(matches!(
        b.add_linear_objective(3, 1.0),
        Err(BlockNlpError::VariableOutOfRange { .. })
    ));
    assert!(matches!(
        b.add_objective_constant(f64::INFINITY),
        Err(BlockNlpError::NonFinite { .. })
    ));
    assert!(matches!(
        b.set_variable_bounds(3, 0.0, 1.0),
        Err(BlockNlpError::VariableOutOfRange { .. })
    ));
    assert!(matches!(
        b.set_variable_name(7, "x"),
        Err(BlockNlpError::VariableOutOfRange { .. })
    ));
    assert!(matches!(
        b.set_row_name(2, "r"),
        Err(BlockNlpError::RowOutOfRange { .. })
    ));
    assert!(matches!(
        b.set_initial_point(&[0.0; 2]),
        Err(BlockNlpError::LengthMismatch {
            expected: 3,
            got: 2,
            ..
        })
    ));
    assert!(matches!(
        b.set_initial_point(&[0.0, f64::NAN, 0.0]),
        Err(BlockNlpError::NonFinite { .. })
    ));
    assert!(matches!(
        b.add_rows(&[0.0], &[1.0, 2.0]),
        Err(BlockNlpError::LengthMismatch { .. })
    ));
    // Nothing was added by the failed calls: a valid block gets index 0.
    let id = b.add_constraint_block([0, 1], [0], Ratio2).unwrap();
    assert_eq!(id.index(), 0);
    // A block id from another builder.
    let mut other = BlockNlpBuilder::new(3);
    other.add_row(0.0, 1.0);
    other.add_constraint_block([0, 1], [0], Ratio2).unwrap();
    let foreign = other.add_constraint_block([0, 1], [0], Ratio2).unwrap();
    assert!(matches!(
        b.set_block_name(foreign, "x"),
        Err(BlockNlpError::UnknownBlock(_))
    ));
}

#[test]
fn value_errors_are_reported_by_build() {
    let mut b = BlockNlpBuilder::new(2);
    b.set_variable_bounds(1, 2.0, 1.0).unwrap();
    b.set_variable_name(1, "speed").unwrap();
    let e = b.build().unwrap_err();
    assert!(matches!(e, BlockNlpError::InvalidBounds { .. }));
    assert!(e.to_string().contains("variable 1 'speed'"), "{e}");

    let mut b = BlockNlpBuilder::new(2);
    b.add_row(f64::NAN, 1.0);
    assert!(matches!(
        b.build(),
        Err(BlockNlpError::InvalidBounds { .. })
    ));

    let mut b = BlockNlpBuilder::new(2);
    b.add_row(0.0, 1.0);
    b.set_initial_multipliers(InitialMultipliers {
        lambda: vec![0.0; 2],
        z_l: vec![0.0; 2],
        z_u: vec![0.0; 2],
    });
    assert!(matches!(
        b.build(),
        Err(BlockNlpError::LengthMismatch {
            expected: 1,
            got: 2,
            ..
        })
    ));

    let mut b = BlockNlpBuilder::new(2);
    b.set_initial_multipliers(InitialMultipliers {
        lambda: vec![],
        z_l: vec![0.0, f64::NAN],
        z_u: vec![0.0; 2],
    });
    assert!(matches!(b.build(), Err(BlockNlpError::NonFinite { .. })));
}

#[test]
fn non_finite_outputs_name_the_block_and_row() {
    let mut b = BlockNlpBuilder::new(2);
    let r = b.add_row(0.0, 1.0);
    b.set_row_name(r, "clearance[3]").unwrap();
    b.add_constraint_block([0, 1], [r], Ratio2).unwrap();
    let id = b.add_constraint_block([1], [r], SqrtBlock).unwrap();
    b.set_block_name(id, "root").unwrap();
    let mut nlp = b.build().unwrap();
    let mut g = [0.0];
    let e = nlp.eval_g(&[1.0, -4.0], &mut g).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("constraint block #1 'root'"), "{msg}");
    assert!(msg.contains("row 0 'clearance[3]'"), "{msg}");
    assert!(msg.contains("x[1]=-4"), "{msg}");
    let mut jv = vec![0.0; nlp.jacobian_structure().len()];
    assert!(nlp.eval_jac_g(&[1.0, -4.0], &mut jv).is_err());
    // sqrt at 0: finite value, infinite derivative.
    nlp.eval_g(&[1.0, 0.0], &mut g).unwrap();
    let e = nlp.eval_jac_g(&[1.0, 0.0], &mut jv).unwrap_err();
    assert!(e.to_string().contains("derivative by x[1]"), "{e}");
    let mut hv = vec![0.0; nlp.hessian_structure().len()];
    assert!(nlp.eval_h(&[1.0, 0.0], 1.0, &[1.0], &mut hv).is_err());
    nlp.eval_h(&[1.0, 4.0], 1.0, &[1.0], &mut hv).unwrap();
    // Wrong lengths are errors, not panics.
    assert!(nlp.eval_g(&[1.0], &mut g).is_err());
    assert!(nlp.eval_g(&[1.0, 4.0], &mut [0.0, 0.0]).is_err());
    assert!(nlp.eval_jac_g(&[1.0, 4.0], &mut [0.0]).is_err());
    assert!(nlp.eval_h(&[1.0, 4.0], 1.0, &[1.0, 2.0], &mut hv).is_err());
    assert!(nlp.eval_h(&[1.0, 4.0], 1.0, &[f64::NAN], &mut hv).is_err());
    assert!(nlp.eval_grad_f(&[1.0, 4.0], &mut [0.0]).is_err());
    assert!(nlp.prepare(&[1.0]).is_err());

    // Objective blocks too.
    struct LnObjective;
    impl ObjectiveBlock<1> for LnObjective {
        fn eval<S: Scalar>(&self, x: &[S; 1]) -> S {
            x[0].ln()
        }
    }
    let mut b = BlockNlpBuilder::new(1);
    b.add_objective_block([0], LnObjective).unwrap();
    let mut nlp = b.build().unwrap();
    let e = nlp.eval_f(&[-1.0]).unwrap_err();
    assert!(e.to_string().contains("objective block #0"), "{e}");
    assert!(nlp.eval_grad_f(&[0.0], &mut [0.0]).is_err());
    assert!((nlp.eval_f(&[2.0]).unwrap() - 2.0f64.ln()).abs() < 1e-15);
}

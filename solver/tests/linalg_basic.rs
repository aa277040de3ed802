//! Deterministic tests of the linalg backends: the small KKT example of
//! solver-notes §1.4, duplicates, singular and non-finite input, misuse, refinement
//! and the synthetic OCP KKT.

mod linalg_common;

use linalg_common::{backward_error, factor_and_solve, inertia_correction, Increase};
use polyfly_solver::linalg::testing::{ocp_kkt, OcpKktShape};
use polyfly_solver::linalg::{
    refine, DenseLdl, FactorKind, FaerLdl, FaerLdlOptions, Inertia, KktSolver, LinSolveError,
    RefineScratch, RefineSettings, SymmetricLower,
};

fn inertia(positive: usize, negative: usize, zero: usize) -> Inertia {
    Inertia {
        positive,
        negative,
        zero,
    }
}

/// Every faer kernel choice, with and without the pre-permuted storage.
fn faer_kinds() -> Vec<FaerLdl> {
    let mut out = Vec::new();
    for kind in [
        FactorKind::Cached,
        FactorKind::Auto,
        FactorKind::Simplicial,
        FactorKind::Supernodal,
    ] {
        for prepermute in [true, false] {
            out.push(FaerLdl::new(FaerLdlOptions {
                kind,
                prepermute,
                ..Default::default()
            }));
        }
    }
    out
}

/// The 4×4 KKT of solver-notes §1.4: n = 3, m = 1, H = diag(1, −2, 3), J = [1 1 0].
/// On null(J) the reduced Hessian is diag(−1/2, 3) (basis (1,−1,0)/√2, (0,0,1)), so
/// the inertia is (3, 1, 0) exactly when δw > 1/2.
struct SmallKkt {
    pattern: SymmetricLower,
}

const SMALL_DELTA_C: f64 = 1e-8;

impl SmallKkt {
    fn new() -> Self {
        // Diagonal entries first, then J (row 3, columns 0 and 1).
        let rows = [0, 1, 2, 3, 3, 3];
        let cols = [0, 1, 2, 3, 0, 1];
        Self {
            pattern: SymmetricLower::new(4, &rows, &cols).unwrap(),
        }
    }
    fn values(dw: f64) -> Vec<f64> {
        vec![1.0 + dw, -2.0 + dw, 3.0 + dw, -SMALL_DELTA_C, 1.0, 1.0]
    }
}

fn run_small_example<S: KktSolver + ?Sized>(solver: &mut S, rule: Increase) -> Vec<(f64, Inertia)> {
    let k = SmallKkt::new();
    solver
        .analyze(4, k.pattern.rows(), k.pattern.cols())
        .unwrap();
    inertia_correction(solver, 3, 1, rule, SmallKkt::values)
}

#[test]
fn small_kkt_inertia_correction_reaches_target_at_0_64() {
    let mut solvers: Vec<Box<dyn KktSolver>> = faer_kinds()
        .into_iter()
        .map(|s| Box::new(s) as Box<dyn KktSolver>)
        .collect();
    solvers.push(Box::new(DenseLdl::default()));
    for solver in &mut solvers {
        let k = SmallKkt::new();
        solver
            .analyze(4, k.pattern.rows(), k.pattern.cols())
            .unwrap();
        let trace = inertia_correction(
            solver.as_mut(),
            3,
            1,
            Increase::NotesExample,
            SmallKkt::values,
        );
        let tried: Vec<f64> = trace.iter().map(|t| t.0).collect();
        let expected_trials = [0.0, 1e-4, 1e-2, 8e-2, 0.64];
        assert_eq!(tried.len(), expected_trials.len(), "trials {tried:?}");
        for (dw, want) in tried.iter().zip(expected_trials) {
            assert!(
                (dw - want).abs() <= 1e-12 * want.max(1.0),
                "trials {tried:?}"
            );
        }
        // Every trial below δw = 1/2 has two negative eigenvalues.
        for (dw, got) in &trace {
            let want = if *dw > 0.5 {
                inertia(3, 1, 0)
            } else {
                inertia(2, 2, 0)
            };
            assert_eq!(*got, want, "δw = {dw}");
        }
        // Solve with the accepted factor.
        let values = SmallKkt::values(0.64);
        let b = [1.0, 2.0, 3.0, 4.0];
        let mut x = b.to_vec();
        solver.solve_in_place(&mut x).unwrap();
        let err = backward_error(&k.pattern, &values, &x, &b);
        assert!(err < 1e-14, "backward error {err:e}");
    }
}

#[test]
fn small_kkt_literal_algorithm_ic_accepts_at_one() {
    // With δw_last = 0 every increase of Algorithm IC (§2.5) is ×100: 0, 1e-4, 1e-2, 1.
    let mut faer = FaerLdl::default();
    let mut dense = DenseLdl::default();
    let a = run_small_example(&mut faer, Increase::WaechterBiegler);
    let b = run_small_example(&mut dense, Increase::WaechterBiegler);
    assert_eq!(a, b);
    let last = *a.last().unwrap();
    assert!((last.0 - 1.0).abs() < 1e-12, "trace {a:?}");
    assert_eq!(last.1, inertia(3, 1, 0));
    assert_eq!(a.len(), 4);
}

#[test]
fn saddle_without_regularization_is_reported_singular_not_panicking() {
    // [[0, 1], [1, 0]] has inertia (1, 1, 0), but unpivoted LDLᵀ meets a zero pivot:
    // the documented limitation, reported as zero ≥ 1.
    for mut faer in faer_kinds() {
        faer.analyze(2, &[0, 1, 1], &[0, 0, 1]).unwrap();
        let got = faer.factor(&[0.0, 1.0, 0.0]).unwrap();
        assert!(got.zero >= 1, "{got:?}");
        let mut x = vec![1.0, 1.0];
        assert!(matches!(
            faer.solve_in_place(&mut x),
            Err(LinSolveError::Usage(_))
        ));
        // With −δc on the (2,2) entry it is quasi-definite and factors.
        let got = faer.factor(&[1e-8, 1.0, -1e-8]).unwrap();
        assert_eq!(got, inertia(1, 1, 0));
    }
    let mut dense = DenseLdl::default();
    dense.analyze(2, &[0, 1, 1], &[0, 0, 1]).unwrap();
    assert_eq!(dense.factor(&[0.0, 1.0, 0.0]).unwrap(), inertia(1, 1, 0));
}

#[test]
fn exactly_singular_matrices_are_detected() {
    // Row/column 2 is structurally empty: an exact zero pivot in any order.
    let rows = [0, 1, 1, 3, 3];
    let cols = [0, 0, 1, 0, 3];
    let values = [4.0, 1.0, 3.0, 1.0, -2.0];
    for mut faer in faer_kinds() {
        faer.analyze(4, &rows, &cols).unwrap();
        let got = faer.factor(&values).unwrap();
        assert!(got.zero >= 1, "{got:?}");
    }
    let mut dense = DenseLdl::default();
    dense.analyze(4, &rows, &cols).unwrap();
    let got = dense.factor(&values).unwrap();
    assert_eq!(got.zero, 1, "{got:?}");
    assert_eq!(got.positive + got.negative, 3);
    // The all-zero matrix with no entries at all.
    let mut faer = FaerLdl::default();
    faer.analyze(3, &[], &[]).unwrap();
    assert!(faer.factor(&[]).unwrap().zero >= 1);
}

/// A near-singular KKT: two proportional constraint rows and δc = 0, so the computed
/// Schur-complement pivot is a rounding-level number rather than an exact zero.
#[test]
fn near_singular_detected_with_pivot_tolerance() {
    // n = 3, m = 2, H = diag(2, 3, 4), J = [[0.3, 0.7, 0.11], 0.1·[0.3, 0.7, 0.11]].
    let rows = [0, 1, 2, 3, 4, 3, 3, 3, 4, 4, 4];
    let cols = [0, 1, 2, 3, 4, 0, 1, 2, 0, 1, 2];
    let j = [0.3, 0.7, 0.11];
    let mut values = vec![2.0, 3.0, 4.0, 0.0, 0.0];
    values.extend(j);
    values.extend(j.map(|v| 0.1 * v));
    let mut dense = DenseLdl::default();
    dense.analyze(5, &rows, &cols).unwrap();
    assert_eq!(dense.factor(&values).unwrap(), inertia(3, 1, 1));

    for kind in [FactorKind::Simplicial, FactorKind::Supernodal] {
        let mut faer = FaerLdl::new(FaerLdlOptions {
            kind,
            ..Default::default()
        });
        faer.analyze(5, &rows, &cols).unwrap();
        // Without a tolerance the rounding-level pivot passes as a nonzero one.
        let plain = faer.factor(&values).unwrap();
        let pivots = faer.pivots();
        faer.set_zero_pivot_tolerance(1e-10);
        let got = faer.factor(&values).unwrap();
        assert!(
            got.zero >= 1,
            "{kind:?}: {got:?}, plain {plain:?}, pivots {pivots:?}"
        );
        // A regularized version is not flagged.
        let mut reg = values.clone();
        reg[3] = -1e-4;
        reg[4] = -1e-4;
        assert_eq!(faer.factor(&reg).unwrap(), inertia(3, 2, 0), "{kind:?}");
    }
}

#[test]
fn duplicates_are_summed() {
    // K = [[4, 1, 0], [1, −3, 2], [0, 2, 5]] given with split entries.
    let merged_rows = [0, 1, 1, 2, 2];
    let merged_cols = [0, 0, 1, 1, 2];
    let merged_vals = [4.0, 1.0, -3.0, 2.0, 5.0];
    let split_rows = [2, 0, 1, 1, 0, 2, 1, 2, 1];
    let split_cols = [1, 0, 0, 1, 0, 2, 1, 1, 0];
    let split_vals = [0.5, 1.5, 0.25, -1.0, 2.5, 5.0, -2.0, 1.5, 0.75];
    let merged = SymmetricLower::new(3, &merged_rows, &merged_cols).unwrap();
    let split = SymmetricLower::new(3, &split_rows, &split_cols).unwrap();
    assert_eq!(
        merged.to_dense(&merged_vals).unwrap(),
        split.to_dense(&split_vals).unwrap()
    );
    let b = [1.0, -2.0, 0.5];
    let (want_inertia, want_x) =
        factor_and_solve(&mut DenseLdl::default(), &merged, &merged_vals, &b);
    assert_eq!(want_inertia, inertia(2, 1, 0));
    let want_x = want_x.unwrap();
    let mut solvers: Vec<Box<dyn KktSolver>> = faer_kinds()
        .into_iter()
        .map(|s| Box::new(s) as Box<dyn KktSolver>)
        .collect();
    solvers.push(Box::new(DenseLdl::default()));
    for solver in &mut solvers {
        solver.analyze(3, &split_rows, &split_cols).unwrap();
        assert_eq!(solver.factor(&split_vals).unwrap(), want_inertia);
        let mut x = b.to_vec();
        solver.solve_in_place(&mut x).unwrap();
        for (a, w) in x.iter().zip(&want_x) {
            assert!(
                (a - w).abs() < 1e-13 * (1.0 + w.abs()),
                "{x:?} vs {want_x:?}"
            );
        }
        // A second factorization with other values refills (does not accumulate).
        assert_eq!(solver.factor(&split_vals).unwrap(), want_inertia);
        let mut x2 = b.to_vec();
        solver.solve_in_place(&mut x2).unwrap();
        assert_eq!(x, x2);
    }
}

#[test]
fn non_finite_values_are_errors() {
    let rows = [0, 1, 1];
    let cols = [0, 0, 1];
    let mut solvers: Vec<Box<dyn KktSolver>> =
        vec![Box::new(FaerLdl::default()), Box::new(DenseLdl::default())];
    for solver in &mut solvers {
        solver.analyze(2, &rows, &cols).unwrap();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(
                solver.factor(&[1.0, bad, -1.0]),
                Err(LinSolveError::NonFinite)
            );
            // A failed factorization leaves no factor to solve with.
            let mut x = vec![1.0, 1.0];
            assert!(matches!(
                solver.solve_in_place(&mut x),
                Err(LinSolveError::Usage(_))
            ));
        }
        assert_eq!(solver.factor(&[1.0, 0.5, -1.0]).unwrap(), inertia(1, 1, 0));
        let mut x = vec![1.0, f64::NAN];
        assert_eq!(solver.solve_in_place(&mut x), Err(LinSolveError::NonFinite));
    }
}

#[test]
fn misuse_is_reported() {
    let mut solvers: Vec<Box<dyn KktSolver>> =
        vec![Box::new(FaerLdl::default()), Box::new(DenseLdl::default())];
    for solver in &mut solvers {
        // Order of calls.
        assert!(matches!(
            solver.factor(&[1.0]),
            Err(LinSolveError::Usage(_))
        ));
        let mut x = vec![1.0];
        assert!(matches!(
            solver.solve_in_place(&mut x),
            Err(LinSolveError::Usage(_))
        ));
        // Invalid patterns.
        assert!(matches!(
            solver.analyze(2, &[0, 1], &[0]),
            Err(LinSolveError::InvalidPattern(_))
        ));
        assert!(matches!(
            solver.analyze(2, &[0, 2], &[0, 0]),
            Err(LinSolveError::InvalidPattern(_))
        ));
        assert!(matches!(
            solver.analyze(2, &[0, 0], &[0, 1]),
            Err(LinSolveError::InvalidPattern(_))
        ));
        // A failed analyze leaves no analysis behind.
        assert!(matches!(
            solver.factor(&[1.0, 1.0]),
            Err(LinSolveError::Usage(_))
        ));
        // Wrong lengths.
        solver.analyze(2, &[0, 1], &[0, 1]).unwrap();
        assert!(matches!(
            solver.factor(&[1.0]),
            Err(LinSolveError::Usage(_))
        ));
        assert!(matches!(
            solver.solve_in_place(&mut [1.0, 1.0]),
            Err(LinSolveError::Usage(_))
        ));
        assert_eq!(solver.factor(&[2.0, -4.0]).unwrap(), inertia(1, 1, 0));
        assert!(matches!(
            solver.solve_in_place(&mut [1.0]),
            Err(LinSolveError::Usage(_))
        ));
        let mut x = vec![1.0, 1.0];
        solver.solve_in_place(&mut x).unwrap();
        assert_eq!(x, vec![0.5, -0.25]);
        // Re-analysis drops the factor.
        solver.analyze(2, &[0, 1], &[0, 1]).unwrap();
        assert!(matches!(
            solver.solve_in_place(&mut x),
            Err(LinSolveError::Usage(_))
        ));
    }
}

#[test]
fn empty_system() {
    let mut solvers: Vec<Box<dyn KktSolver>> =
        vec![Box::new(FaerLdl::default()), Box::new(DenseLdl::default())];
    for solver in &mut solvers {
        solver.analyze(0, &[], &[]).unwrap();
        assert_eq!(solver.factor(&[]).unwrap(), Inertia::default());
        solver.solve_in_place(&mut []).unwrap();
    }
}

#[test]
fn symmetric_lower_product_and_errors() {
    let k = SymmetricLower::new(3, &[0, 2, 1, 2, 2], &[0, 0, 1, 1, 2]).unwrap();
    let v = [1.0, 2.0, 3.0, 4.0, 5.0];
    // Full matrix [[1, 0, 2], [0, 3, 4], [2, 4, 5]].
    let mut y = [0.0; 3];
    k.mul_vec(&v, &[1.0, -1.0, 2.0], &mut y).unwrap();
    assert_eq!(y, [5.0, 5.0, 8.0]);
    assert_eq!(
        k.to_dense(&v).unwrap(),
        vec![1.0, 0.0, 2.0, 0.0, 3.0, 4.0, 2.0, 4.0, 5.0]
    );
    assert!(matches!(
        k.mul_vec(&v[..4], &[1.0; 3], &mut y),
        Err(LinSolveError::Usage(_))
    ));
    assert!(matches!(
        k.mul_vec(&v, &[1.0; 2], &mut y),
        Err(LinSolveError::Usage(_))
    ));
    assert!(matches!(
        SymmetricLower::new(3, &[0], &[1]),
        Err(LinSolveError::InvalidPattern(_))
    ));
}

/// Refinement against the unregularized matrix with a factor of the regularized one
/// (the interior-point use): the regularized solve alone has a backward error of the
/// order of the regularization; refinement brings it to rounding level.
#[test]
fn refinement_on_unregularized_system() {
    let shape = OcpKktShape {
        stages: 6,
        pairs_per_stage: 2,
        ..Default::default()
    };
    let exact = ocp_kkt(&shape, 0.0, 7);
    let mut regularized = exact.values.clone();
    for &i in &exact.primal_diagonal {
        regularized[i] += 1e-6;
    }
    for &i in &exact.constraint_diagonal {
        regularized[i] -= 1e-8;
    }
    let n = exact.dim();
    let b: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
    let mut faer = FaerLdl::default();
    let p = &exact.pattern;
    faer.analyze(n, p.rows(), p.cols()).unwrap();
    assert_eq!(
        faer.factor(&regularized).unwrap(),
        inertia(exact.n_primal, exact.n_constraints, 0)
    );
    let mut x = b.clone();
    faer.solve_in_place(&mut x).unwrap();
    let before = backward_error(p, &exact.values, &x, &b);
    let settings = RefineSettings::default();
    let out = refine(
        &mut faer,
        p,
        &exact.values,
        &b,
        &mut x,
        &settings,
        &mut RefineScratch::default(),
    )
    .unwrap();
    let after = backward_error(p, &exact.values, &x, &b);
    assert!(
        before > 1e-9,
        "unrefined backward error {before:e} (expected regularization-level)"
    );
    assert!(out.converged, "{out:?}");
    assert!(after <= settings.residual_ratio_max, "{after:e}, {out:?}");
    assert!(out.steps >= 1);
    // The reported residual is the real one.
    let mut r = vec![0.0; n];
    p.residual(&exact.values, &x, &b, &mut r).unwrap();
    let r_inf = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert_eq!(out.residual_inf, r_inf);
}

#[test]
fn refinement_errors() {
    let p = SymmetricLower::new(2, &[0, 1], &[0, 1]).unwrap();
    let mut faer = FaerLdl::default();
    faer.analyze(2, p.rows(), p.cols()).unwrap();
    let mut scratch = RefineScratch::default();
    let s = RefineSettings::default();
    let mut x = vec![0.0, 0.0];
    // No factor yet: the solve inside refine reports misuse.
    assert!(matches!(
        refine(
            &mut faer,
            &p,
            &[1.0, 2.0],
            &[1.0, 1.0],
            &mut x,
            &s,
            &mut scratch
        ),
        Err(LinSolveError::Usage(_))
    ));
    faer.factor(&[1.0, 2.0]).unwrap();
    assert!(matches!(
        refine(&mut faer, &p, &[1.0], &[1.0, 1.0], &mut x, &s, &mut scratch),
        Err(LinSolveError::Usage(_))
    ));
    assert_eq!(
        refine(
            &mut faer,
            &p,
            &[1.0, 2.0],
            &[f64::NAN, 1.0],
            &mut x,
            &s,
            &mut scratch
        ),
        Err(LinSolveError::NonFinite)
    );
    let out = refine(
        &mut faer,
        &p,
        &[1.0, 2.0],
        &[1.0, 1.0],
        &mut x,
        &s,
        &mut scratch,
    )
    .unwrap();
    assert!(out.converged);
    assert_eq!(x, vec![1.0, 0.5]);
}

/// A small instance of the benchmark's OCP KKT: FaerLdl and DenseLdl agree, and the
/// inertia is (n_primal, n_constraints, 0) as the generator's construction implies.
#[test]
fn small_ocp_kkt_matches_dense() {
    let shape = OcpKktShape {
        stages: 4,
        pairs_per_stage: 2,
        slacks_per_pair: 2,
        ..Default::default()
    };
    let kkt = ocp_kkt(&shape, 1e-8, 3);
    let n = kkt.dim();
    let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
    let want = inertia(kkt.n_primal, kkt.n_constraints, 0);
    let (di, dx) = factor_and_solve(&mut DenseLdl::default(), &kkt.pattern, &kkt.values, &b);
    assert_eq!(di, want);
    let dx = dx.unwrap();
    for mut faer in faer_kinds() {
        let (fi, fx) = factor_and_solve(&mut faer, &kkt.pattern, &kkt.values, &b);
        assert_eq!(fi, want);
        let mut fx = fx.unwrap();
        refine(
            &mut faer,
            &kkt.pattern,
            &kkt.values,
            &b,
            &mut fx,
            &RefineSettings::default(),
            &mut RefineScratch::default(),
        )
        .unwrap();
        let err = backward_error(&kkt.pattern, &kkt.values, &fx, &b);
        assert!(err < 1e-14, "backward error {err:e}");
        let scale = dx.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let diff = fx
            .iter()
            .zip(&dx)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        // Both are backward stable; the forward difference is bounded by cond(K)·ε,
        // cond ≈ ‖K‖‖K⁻¹‖ ≲ 1e2 · 1e8 for δc = 1e-8.
        assert!(diff <= 1e-5 * scale, "max diff {diff:e} vs scale {scale:e}");
    }
}

/// The full benchmark shape (N = 100, 8 pairs per stage): correct inertia and a
/// refined solution.
#[test]
fn full_ocp_kkt_factors_with_correct_inertia() {
    let kkt = ocp_kkt(&OcpKktShape::default(), 1e-8, 1);
    let n = kkt.dim();
    let mut faer = FaerLdl::default();
    let p = &kkt.pattern;
    faer.analyze(n, p.rows(), p.cols()).unwrap();
    assert_eq!(
        faer.factor(&kkt.values).unwrap(),
        inertia(kkt.n_primal, kkt.n_constraints, 0)
    );
    let b: Vec<f64> = (0..n).map(|i| ((i % 7) as f64) - 3.0).collect();
    let mut x = b.clone();
    faer.solve_in_place(&mut x).unwrap();
    let out = refine(
        &mut faer,
        p,
        &kkt.values,
        &b,
        &mut x,
        &RefineSettings::default(),
        &mut RefineScratch::default(),
    )
    .unwrap();
    assert!(out.converged, "{out:?}");
}

//! Property tests: the sparse faer backend against the dense reference on random
//! quasi-definite KKT matrices, random indefinite (diagonally dominant) matrices and
//! random singular KKT matrices.

mod linalg_common;

use linalg_common::backward_error;
use polyfly_solver::linalg::{
    refine, DenseLdl, FactorKind, FaerLdl, FaerLdlOptions, Inertia, KktSolver, RefineScratch,
    RefineSettings, SymmetricLower, Threads,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

/// A random lower-triangle matrix given as (row, col, value) triplets.
#[derive(Clone, Debug)]
struct Triplets {
    dim: usize,
    entries: Vec<(usize, usize, f64)>,
}

impl Triplets {
    fn pattern(&self) -> (SymmetricLower, Vec<f64>) {
        let rows: Vec<usize> = self.entries.iter().map(|e| e.0).collect();
        let cols: Vec<usize> = self.entries.iter().map(|e| e.1).collect();
        let vals: Vec<f64> = self.entries.iter().map(|e| e.2).collect();
        (SymmetricLower::new(self.dim, &rows, &cols).unwrap(), vals)
    }

    /// Splits every entry flagged in `split` into two summands and permutes the
    /// entry order by `order` (a list of sort keys): the matrix is unchanged.
    fn scrambled(&self, split: &[f64], order: &[u32]) -> Triplets {
        let mut out: Vec<(u32, (usize, usize, f64))> = Vec::new();
        for (k, &(r, c, v)) in self.entries.iter().enumerate() {
            let key = order[k % order.len()];
            let s = split[k % split.len()];
            if s > 0.5 {
                out.push((key, (r, c, v * s)));
                out.push((key.wrapping_mul(7).wrapping_add(3), (r, c, v * (1.0 - s))));
            } else {
                out.push((key, (r, c, v)));
            }
        }
        out.sort_by_key(|e| e.0);
        Triplets {
            dim: self.dim,
            entries: out.into_iter().map(|e| e.1).collect(),
        }
    }
}

/// Random sparse `rows × cols` matrix entries (i, j, v) with v in ±[0.1, 2].
fn sparse_block(
    rows: usize,
    cols: usize,
    density: f64,
) -> impl Strategy<Value = Vec<(usize, usize, f64)>> {
    proptest::collection::vec((0.0..1.0f64, 0.1..2.0f64, any::<bool>()), rows * cols).prop_map(
        move |cells| {
            cells
                .into_iter()
                .enumerate()
                .filter(|(_, (u, _, _))| *u < density)
                .map(|(k, (_, mag, neg))| (k / cols, k % cols, if neg { -mag } else { mag }))
                .collect()
        },
    )
}

/// How the Hessian block of a random KKT is made.
#[derive(Clone, Copy, Debug)]
enum HessianKind {
    /// `BᵀB` with a sparse random B: positive semidefinite (quasi-definite KKT once δw > 0).
    Psd,
    /// A sparse random symmetric matrix: indefinite in general.
    Indefinite,
}

#[derive(Clone, Debug)]
struct KktCase {
    n: usize,
    m: usize,
    matrix: Triplets,
    delta_w: f64,
    delta_c: f64,
    hessian: HessianKind,
}

/// `[[H + δw I, Jᵀ], [J, −δc I]]` with random sparse H and J.
fn kkt_case() -> impl Strategy<Value = KktCase> {
    (
        1usize..=12,
        0usize..=8,
        0.05..0.6f64,
        prop_oneof![Just(HessianKind::Psd), Just(HessianKind::Indefinite)],
    )
        .prop_flat_map(|(n, m, density, hessian)| {
            (
                Just((n, m, hessian)),
                sparse_block(n, n, density),
                sparse_block(m, n, density),
                -4.0..0.0f64,  // log10 δw
                -8.0..-1.0f64, // log10 δc
            )
        })
        .prop_map(|((n, m, hessian), h_raw, j_raw, log_dw, log_dc)| {
            let delta_w = 10f64.powf(log_dw);
            let delta_c = 10f64.powf(log_dc);
            let mut entries = Vec::new();
            match hessian {
                HessianKind::Psd => {
                    // H = BᵀB, B an n×n sparse random matrix (h_raw).
                    let mut b = vec![0.0; n * n];
                    for &(i, j, v) in &h_raw {
                        b[i * n + j] = v;
                    }
                    for i in 0..n {
                        for j in 0..=i {
                            let v: f64 = (0..n).map(|k| b[k * n + i] * b[k * n + j]).sum();
                            if v != 0.0 || i == j {
                                entries.push((i, j, v + if i == j { delta_w } else { 0.0 }));
                            }
                        }
                    }
                }
                HessianKind::Indefinite => {
                    for &(i, j, v) in &h_raw {
                        if i > j {
                            entries.push((i, j, v));
                        } else if i == j {
                            entries.push((i, i, v));
                        }
                    }
                    for i in 0..n {
                        entries.push((i, i, delta_w));
                    }
                }
            }
            for &(r, c, v) in &j_raw {
                entries.push((n + r, c, v));
            }
            for r in 0..m {
                entries.push((n + r, n + r, -delta_c));
            }
            KktCase {
                n,
                m,
                matrix: Triplets {
                    dim: n + m,
                    entries,
                },
                delta_w,
                delta_c,
                hessian,
            }
        })
}

/// Strictly diagonally dominant symmetric matrix with random diagonal signs: unpivoted
/// LDLᵀ is stable in every order, and by Gershgorin the inertia is the diagonal's
/// sign count.
fn dominant_case() -> impl Strategy<Value = (Triplets, Inertia)> {
    (1usize..=20, 0.05..0.5f64)
        .prop_flat_map(|(n, density)| {
            (
                Just(n),
                sparse_block(n, n, density),
                proptest::collection::vec((any::<bool>(), 0.05..2.0f64), n),
            )
        })
        .prop_map(|(n, raw, diag)| {
            let mut entries: Vec<(usize, usize, f64)> =
                raw.into_iter().filter(|(i, j, _)| i > j).collect();
            let mut row_sum = vec![0.0; n];
            for &(i, j, v) in &entries {
                row_sum[i] += v.abs();
                row_sum[j] += v.abs();
            }
            let mut inertia = Inertia::default();
            for (i, &(neg, margin)) in diag.iter().enumerate() {
                let d = row_sum[i] + margin;
                entries.push((i, i, if neg { -d } else { d }));
                if neg {
                    inertia.negative += 1;
                } else {
                    inertia.positive += 1;
                }
            }
            (Triplets { dim: n, entries }, inertia)
        })
}

/// faer backend settings: cached / simplicial / supernodal / automatic, and with or without
/// the pre-permuted matrix storage.
fn kind_strategy() -> impl Strategy<Value = FaerLdlOptions> {
    (
        prop_oneof![
            Just(FactorKind::Cached),
            Just(FactorKind::Auto),
            Just(FactorKind::Simplicial),
            Just(FactorKind::Supernodal)
        ],
        any::<bool>(),
        prop_oneof![Just(Threads::Sequential), Just(Threads::Rayon(2))],
    )
        .prop_map(|(kind, prepermute, threads)| FaerLdlOptions {
            kind,
            prepermute,
            threads,
            ..Default::default()
        })
}

fn config() -> Config {
    Config {
        cases: 256,
        rng_seed: RngSeed::Fixed(0x5eed_1a1a),
        failure_persistence: None,
        ..Config::default()
    }
}

fn inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// Compares FaerLdl against DenseLdl on one matrix: same inertia; both solutions
/// backward stable after refinement on the same matrix; solutions agree to the
/// accuracy the condition number allows. Returns the condition number.
fn compare(
    matrix: &Triplets,
    options: FaerLdlOptions,
    b: &[f64],
) -> Result<(Inertia, f64), TestCaseError> {
    let (pattern, values) = matrix.pattern();
    let n = matrix.dim;
    let mut dense = DenseLdl::default();
    dense.analyze(n, pattern.rows(), pattern.cols()).unwrap();
    let dense_inertia = dense.factor(&values).unwrap();
    let eig = dense.eigenvalues().map(|e| e.to_vec());
    // Ambiguous inertia (an eigenvalue at rounding level) is not a comparison of
    // backends: skip those rare draws.
    let eig = match eig {
        Some(e) => e,
        None => {
            return Err(TestCaseError::reject(
                "dense reference sees a zero eigenvalue",
            ))
        }
    };
    let lmax = eig.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let lmin = eig.iter().fold(f64::INFINITY, |m, v| m.min(v.abs()));
    let cond = lmax / lmin;
    prop_assume!(cond < 1e11);

    let mut faer = FaerLdl::new(options);
    faer.analyze(n, pattern.rows(), pattern.cols()).unwrap();
    let faer_inertia = faer.factor(&values).unwrap();
    prop_assert_eq!(
        faer_inertia,
        dense_inertia,
        "pivots {:?}, eigenvalues {:?}",
        faer.pivots(),
        eig
    );

    let mut xd = b.to_vec();
    dense.solve_in_place(&mut xd).unwrap();
    let mut xf = b.to_vec();
    faer.solve_in_place(&mut xf).unwrap();
    // Refine until corrections stop helping (a ratio target below rounding level),
    // so both solutions end at the accuracy each backend can reach.
    let settings = RefineSettings {
        residual_ratio_max: 1e-17,
        ..RefineSettings::default()
    };
    let mut scratch = RefineScratch::default();
    refine(
        &mut dense,
        &pattern,
        &values,
        b,
        &mut xd,
        &settings,
        &mut scratch,
    )
    .unwrap();
    refine(
        &mut faer,
        &pattern,
        &values,
        b,
        &mut xf,
        &settings,
        &mut scratch,
    )
    .unwrap();
    let ed = backward_error(&pattern, &values, &xd, b);
    let ef = backward_error(&pattern, &values, &xf, b);
    prop_assert!(ed < 1e-13, "dense backward error {:e}", ed);
    prop_assert!(ef < 1e-13, "faer backward error {:e}", ef);
    // Forward error ≤ cond · (backward errors): the two solutions agree accordingly.
    let diff = xf
        .iter()
        .zip(&xd)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    prop_assert!(
        diff <= 4.0 * cond * (ed + ef + f64::EPSILON) * inf(&xd) + f64::MIN_POSITIVE,
        "solutions differ by {:e} (‖x‖ = {:e}, cond = {:e})",
        diff,
        inf(&xd),
        cond
    );
    Ok((faer_inertia, cond))
}

fn rhs(n: usize) -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-3.0..3.0f64, n)
}

proptest! {
    #![proptest_config(config())]

    /// Random KKT matrices (PSD or indefinite H): FaerLdl and DenseLdl agree on the
    /// inertia and the solution; with PSD H (quasi-definite KKT) the inertia is (n, m, 0).
    #[test]
    fn faer_matches_dense_on_random_kkt(
        (case, b) in kkt_case().prop_flat_map(|c| { let d = c.n + c.m; (Just(c), rhs(d)) }),
        options in kind_strategy(),
    ) {
        let (inertia, _) = compare(&case.matrix, options, &b)?;
        if matches!(case.hessian, HessianKind::Psd) {
            prop_assert_eq!(inertia, Inertia { positive: case.n, negative: case.m, zero: 0 },
                "δw = {:e}, δc = {:e}", case.delta_w, case.delta_c);
        }
    }

    /// The same matrices given with split (duplicated) entries in a scrambled order.
    #[test]
    fn duplicates_and_order_do_not_matter(
        (case, b) in kkt_case().prop_flat_map(|c| { let d = c.n + c.m; (Just(c), rhs(d)) }),
        split in proptest::collection::vec(0.0..1.0f64, 1..40),
        order in proptest::collection::vec(any::<u32>(), 1..40),
        options in kind_strategy(),
    ) {
        let scrambled = case.matrix.scrambled(&split, &order);
        let (p1, v1) = case.matrix.pattern();
        let (p2, v2) = scrambled.pattern();
        let (d1, d2) = (p1.to_dense(&v1).unwrap(), p2.to_dense(&v2).unwrap());
        for (a, b) in d1.iter().zip(&d2) {
            prop_assert!((a - b).abs() <= 1e-14 * (1.0 + a.abs()));
        }
        compare(&scrambled, options, &b)?;
    }

    /// Diagonally dominant indefinite matrices: the inertia is the diagonal's sign count.
    #[test]
    fn faer_matches_dense_on_dominant_indefinite(
        ((matrix, want), b) in dominant_case().prop_flat_map(|(m, i)| { let d = m.dim; (Just((m, i)), rhs(d)) }),
        options in kind_strategy(),
    ) {
        let (inertia, _) = compare(&matrix, options, &b)?;
        prop_assert_eq!(inertia, want);
    }

    /// Singular KKT matrices (δc = 0 and a constraint row repeated as a multiple of
    /// another one, or an empty primal row/column) are reported with zero ≥ 1 by both
    /// backends (faer with a 1e-10 relative pivot tolerance).
    #[test]
    fn singular_kkt_is_detected(
        case in kkt_case().prop_filter("needs a constraint", |c| c.m >= 1),
        factor in prop_oneof![Just(0.0), -2.0..2.0f64],
        options in kind_strategy(),
    ) {
        let n = case.n;
        let m = case.m;
        // Drop the −δc diagonal; append a row n+m equal to `factor` × constraint row n
        // (or, for factor = 0, leave row n+m empty).
        let mut entries: Vec<(usize, usize, f64)> =
            case.matrix.entries.iter().copied().filter(|&(r, c, _)| !(r == c && r >= n)).collect();
        let copied: Vec<(usize, usize, f64)> = entries
            .iter()
            .filter(|&&(r, c, _)| r == n && c < n)
            .map(|&(_, c, v)| (n + m, c, factor * v))
            .collect();
        entries.extend(copied);
        let matrix = Triplets { dim: n + m + 1, entries };
        let (pattern, values) = matrix.pattern();
        let mut dense = DenseLdl::default();
        dense.analyze(matrix.dim, pattern.rows(), pattern.cols()).unwrap();
        let di = dense.factor(&values).unwrap();
        prop_assert!(di.zero >= 1, "dense {:?}", di);
        let mut faer = FaerLdl::new(FaerLdlOptions { zero_pivot_tolerance: 1e-10, ..options });
        faer.analyze(matrix.dim, pattern.rows(), pattern.cols()).unwrap();
        let fi = faer.factor(&values).unwrap();
        prop_assert!(fi.zero >= 1, "faer {:?}, pivots {:?}", fi, faer.pivots());
    }

    /// Refinement against the unregularized quasi-definite KKT with a factor of the
    /// matrix perturbed by +δ on the primal and −δ on the constraint diagonal (the
    /// interior-point use): it converges to the residual-ratio target whenever the
    /// perturbation is small against the smallest eigenvalue (δ / min|λ| in
    /// [1e-8, 0.1], which makes the refinement iteration a contraction).
    #[test]
    fn refinement_with_regularized_factor_converges(
        (case, b) in kkt_case().prop_flat_map(|c| { let d = c.n + c.m; (Just(c), rhs(d)) }),
        log_ratio in -8.0..-1.0f64,
        options in kind_strategy(),
    ) {
        let (pattern, values) = case.matrix.pattern();
        let n = case.matrix.dim;
        let mut dense = DenseLdl::default();
        dense.analyze(n, pattern.rows(), pattern.cols()).unwrap();
        dense.factor(&values).unwrap();
        let lmin = match dense.eigenvalues() {
            Some(e) => e.iter().fold(f64::INFINITY, |m, v| m.min(v.abs())),
            None => return Err(TestCaseError::reject("singular")),
        };
        let delta = lmin * 10f64.powf(log_ratio);
        let perturbed: Vec<f64> = case.matrix.entries.iter().map(|&(r, c, v)| {
            if r == c { if r < case.n { v + delta } else { v - delta } } else { v }
        }).collect();
        let mut faer = FaerLdl::new(options);
        faer.analyze(n, pattern.rows(), pattern.cols()).unwrap();
        let inertia = faer.factor(&perturbed).unwrap();
        prop_assume!(inertia.zero == 0);
        let mut x = b.clone();
        faer.solve_in_place(&mut x).unwrap();
        let settings = RefineSettings { max_steps: 20, ..RefineSettings::default() };
        let out = refine(&mut faer, &pattern, &values, &b, &mut x, &settings, &mut RefineScratch::default()).unwrap();
        prop_assert!(out.converged, "{:?}, δ = {:e}, min|λ| = {:e}", out, delta, lmin);
        let err = backward_error(&pattern, &values, &x, &b);
        prop_assert!(err <= settings.residual_ratio_max, "backward error {:e}", err);
    }
}

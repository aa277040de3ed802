//! The larger Maros–Meszaros QPs (n + m > 1500, `tests/data/nl_large/`, gzip-compressed
//! `.nl` files), graded by the rule of their `reference.json` as the smaller sets
//! (tests/data/nl_large/README.md).
//!
//! The CI test solves the problems that take seconds; the whole set (several of
//! its problems take minutes) is the ignored test and `polyfly-nlp compare
//! tests/data/nl_large`, whose table against Ipopt is in docs/benchmarks.md.

mod nl_grading;

use nl_grading::{grade, reference, solve};
use std::path::PathBuf;

fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/nl_large")
}

/// The problems of the set that solve in a few seconds each (release build).
/// Among them `mm_cont-050`, which ended `restoration_failed` before the factorization
/// δc was raised on round-off inertia, and `mm_qsierra` (869 → 82 iterations).
const QUICK: [&str; 35] = [
    "mm_aug2d",
    "mm_aug2dc",
    "mm_aug2dcqp",
    "mm_aug2dqp",
    "mm_aug3d",
    "mm_aug3dc",
    "mm_aug3dcqp",
    "mm_aug3dqp",
    "mm_cont-050",
    "mm_cvxqp3_m",
    "mm_dtoc3",
    "mm_hues-mod",
    "mm_huestis",
    "mm_laser",
    "mm_liswet4",
    "mm_mosarqp1",
    "mm_primal4",
    "mm_qscfxm2",
    "mm_qscfxm3",
    "mm_qscrs8",
    "mm_qscsd8",
    "mm_qsctap2",
    "mm_qsctap3",
    "mm_qseba",
    "mm_qship04l",
    "mm_qship04s",
    "mm_qship08s",
    "mm_qship12s",
    "mm_qsierra",
    "mm_stadat1",
    "mm_stadat2",
    "mm_stadat3",
    "mm_stcqp1",
    "mm_stcqp2",
    "mm_ubh1",
];

/// Solves `names` and returns the failures (one line each) and the total iterations.
fn solve_and_grade(names: &[&str]) -> (Vec<String>, usize) {
    let dir = data_dir();
    let refs = reference(&dir);
    let mut failures = Vec::new();
    let mut iterations = 0;
    for name in names {
        let Some(entry) = refs.get(*name) else {
            failures.push(format!("{name}: not in reference.json"));
            continue;
        };
        match solve(&dir.join(format!("{name}.nl.gz"))) {
            Ok((r, obj, viol)) => {
                iterations += r.iterations;
                if let Err(e) = grade(name, &r, obj, viol, entry) {
                    failures.push(e);
                }
            }
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    (failures, iterations)
}

#[test]
fn the_set_is_complete_and_every_file_reads() {
    let dir = data_dir();
    let refs = reference(&dir);
    assert_eq!(refs.len(), 64, "64 problems in reference.json");
    for name in refs.keys() {
        let path = dir.join(format!("{name}.nl.gz"));
        let model =
            polyfly::solver::ampl::read_nl_file(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        let n = refs[name]["n"].as_u64().unwrap() as usize;
        assert_eq!(model.header.n_var, n, "{name}: n");
    }
}

#[test]
fn the_quick_problems_are_solved_to_the_published_optimum() {
    let (failures, iterations) = solve_and_grade(&QUICK);
    println!(
        "{} of {} solved, {iterations} iterations in all",
        QUICK.len() - failures.len(),
        QUICK.len()
    );
    assert!(
        failures.is_empty(),
        "{} of {} failed:\n{}",
        failures.len(),
        QUICK.len(),
        failures.join("\n")
    );
}

#[test]
#[ignore = "target: at least as many as Ipopt (3.14.19 reference run: 52 of 64; Ipopt 3.11 here: \
            49 of 64 with a 60 s limit in the same run); measured 50 of 64 (polyfly-nlp compare \
            --time-limit 60, 61aca52, quiet machine; misses: LISWET1/7-12, YAO, POWELL20 (the \
            published optimum needs the rows met to ~1e-10, Ipopt misses them too), CONT-101 \
            restoration_failed, QGFRDXPN and QPILOTNO max_iter, QSHELL and CONT-300 time); \
            minutes per problem"]
fn the_whole_set_solves_at_least_as_many_as_ipopt() {
    let refs = reference(&data_dir());
    let names: Vec<&str> = refs.keys().map(String::as_str).collect();
    let (failures, _) = solve_and_grade(&names);
    let solved = names.len() - failures.len();
    println!(
        "{solved} of {} solved:\n{}",
        names.len(),
        failures.join("\n")
    );
    assert!(solved >= 52, "{solved} of 64 solved (Ipopt: 52)");
}

/// CONT-050 is a convex QP: the KKT matrix has the right inertia at every iterate,
/// but with the factorization's δc = 1e-8 √μ the unpivoted LDLᵀ miscounted 9–15 pivot
/// signs at μ = 2.5e-9, the inertia correction answered with δw = 1e-4, and the solve
/// ended `restoration_failed` after 21 iterations and 29 factorizations. Raising δc on
/// such a failure (and keeping it) solves it as Ipopt does: 18 iterations, about one
/// factorization each.
#[test]
fn round_off_inertia_on_a_convex_qp_does_not_perturb_the_hessian() {
    let dir = data_dir();
    let refs = reference(&dir);
    let name = "mm_cont-050";
    let (r, obj, viol) = solve(&dir.join(format!("{name}.nl.gz"))).unwrap();
    grade(name, &r, obj, viol, &refs[name]).unwrap();
    let ipopt = refs[name]["ipopt_iterations"].as_u64().unwrap() as usize;
    println!(
        "{name}: {} iterations (Ipopt {ipopt}), {} factorizations",
        r.iterations, r.stats.n_factorizations
    );
    assert!(
        r.iterations * 10 <= ipopt * 11,
        "{} iterations, Ipopt {ipopt}",
        r.iterations
    );
    assert!(
        r.stats.n_factorizations <= r.iterations + 3,
        "{} factorizations in {} iterations",
        r.stats.n_factorizations,
        r.iterations
    );
}

//! Every visible `.nl` problem solved by the polyfly solver and graded against
//! `reference.json` as `tests/data/nl/README.md` says: status solved or
//! acceptable, |objective − v| ≤ tol for v = f_ref or any f_alt, and the
//! constraint violation ≤ max_viol where given. The planner NLPs are graded as
//! issue 3 asks: status solved or acceptable, violation ≤ 1e-6 (recomputed here
//! from the returned point) and an objective at most 1 % above the best reference.

mod nl_grading;

use nl_grading::{grade, reference, solve, solve_with};
use serde_json::Value;
use std::path::PathBuf;

fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/nl")
}

#[test]
fn every_visible_hs_and_mm_problem_is_solved_to_the_reference_objective() {
    let dir = data_dir();
    let refs = reference(&dir);
    assert_eq!(refs.len(), 65);
    let mut failures = Vec::new();
    let mut iterations = 0usize;
    for (name, entry) in &refs {
        let path = dir.join(format!("{name}.nl"));
        match solve(&path) {
            Ok((r, obj, viol)) => {
                iterations += r.iterations;
                if let Err(e) = grade(name, &r, obj, viol, entry) {
                    failures.push(e);
                }
            }
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    println!(
        "{} of 65 solved, {iterations} iterations in all",
        65 - failures.len()
    );
    assert!(
        failures.is_empty(),
        "{} of 65 failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

fn planner_case(name: &str) {
    let dir = data_dir().join("planner");
    let refs = reference(&dir);
    let entry = &refs[name];
    let (r, obj, viol) = solve(&dir.join(format!("{name}.nl"))).unwrap();
    let mut best = entry["f_ref"].as_f64().unwrap();
    if let Some(alt) = entry.get("f_alt").and_then(Value::as_array) {
        best = alt.iter().filter_map(Value::as_f64).fold(best, f64::min);
    }
    println!(
        "{name}: {:?}, {} iterations, objective {obj}, violation {viol:e}",
        r.status, r.iterations
    );
    assert!(
        r.status.is_success(),
        "{name}: status {:?} after {} iterations",
        r.status,
        r.iterations
    );
    assert!(viol <= 1e-6, "{name}: constraint violation {viol}");
    assert!(
        obj <= 1.01 * best,
        "{name}: objective {obj} is more than 1 % above the best reference {best}"
    );
}

#[test]
fn planner_maze_2_is_solved() {
    planner_case("maze_2");
}

#[test]
fn planner_maze_7_is_solved() {
    planner_case("maze_7");
}

/// Step letters of a solve of `name` with the option `soft_resto_pderror_reduction_factor`
/// at `factor`, and whether it was solved to the reference.
fn step_letters_with_soft_restoration(name: &str, factor: f64) -> (String, bool) {
    use polyfly::solver::ampl::{read_nl_file, AmplProblem};
    use polyfly::solver::{IterationRecord, OutputSink, Settings, Solver};
    use std::cell::RefCell;
    use std::ops::ControlFlow;
    let dir = data_dir();
    let model = read_nl_file(dir.join(format!("{name}.nl"))).unwrap();
    let problem = AmplProblem::new(&model).unwrap();
    let mut settings = Settings::default();
    settings.print_level = 0;
    settings.soft_resto_pderror_reduction_factor = factor;
    // the path on which the line search fails near the solution (the centrality
    // correctors and static pivoting avoid it; it has the inertia correction's
    // memory of failed decreases, the default before session 9)
    settings.max_centrality_correctors = 0;
    settings.static_pivot_tolerance = 0.0;
    settings.perturbation_hold_max = 8;
    let letters = RefCell::new(String::new());
    let mut solver = Solver::new(problem, settings).unwrap();
    solver.set_output(OutputSink::None);
    solver.set_observer(|rec: &IterationRecord| {
        letters.borrow_mut().push(rec.step_tag.letter());
        ControlFlow::Continue(())
    });
    let r = solver.solve();
    drop(solver);
    (letters.into_inner(), r.status.is_success())
}

/// Ipopt's soft restoration phase (off by default, see the setting's documentation):
/// on QBANDM the line search fails near the solution; with the soft phase the solver
/// takes soft steps ('s', and 'S' when the filter accepts one) instead of the
/// restoration phase ('R'), and still solves.
#[test]
fn soft_restoration_steps_stand_in_for_the_restoration_phase_when_enabled() {
    let (off, off_ok) = step_letters_with_soft_restoration("mm_qbandm", 0.0);
    let (on, on_ok) = step_letters_with_soft_restoration("mm_qbandm", 0.9999);
    println!("off: {off}\non:  {on}");
    assert!(off_ok && on_ok);
    assert!(off.contains('R') && !off.contains('s'), "{off}");
    assert!(on.contains('s') && on.contains('S'), "{on}");
    assert!(
        on.matches('R').count() < off.matches('R').count(),
        "restoration phases with the soft phase: {on}"
    );
}

/// The adaptive μ strategy with the quality-function oracle (Nocedal, Wächter &
/// Waltz 2009) on the 65 visible problems: all solved to the reference, in fewer
/// iterations than Ipopt 3.14's (geometric mean of the ratios; measured 0.892, the
/// monotone default 1.038), and QBORE3D, where the monotone update crawls (174
/// iterations), in fewer than half as many.
#[test]
fn quality_function_oracle_solves_every_visible_problem_in_fewer_iterations_than_ipopt() {
    use polyfly::solver::{MuOracle, MuStrategy};
    // the oracle against the monotone update, both without centrality correctors
    // and static pivoting (with static pivoting the oracle's QBORE3D path ends in
    // restoration_failed after 98 iterations; measured in session 8), both with
    // the inertia correction's memory (the default when this was measured)
    let adaptive = |s: &mut polyfly::solver::Settings| {
        s.mu_strategy = MuStrategy::Adaptive;
        s.mu_oracle = MuOracle::QualityFunction;
        s.max_centrality_correctors = 0;
        s.static_pivot_tolerance = 0.0;
        s.perturbation_hold_max = 8;
    };
    let (ratio, failures) = visible_set_iterations(adaptive);
    println!("quality function: iterations {ratio:.3}× Ipopt's");
    assert!(failures.is_empty(), "not solved:\n{}", failures.join("\n"));
    assert!(
        ratio <= 1.0,
        "geometric-mean iterations {ratio:.3}× Ipopt's"
    );
    let qbore3d = data_dir().join("mm_qbore3d.nl");
    let monotone = solve_with(&qbore3d, |s| {
        s.max_centrality_correctors = 0;
        s.static_pivot_tolerance = 0.0;
        s.perturbation_hold_max = 8;
    })
    .unwrap()
    .0
    .iterations;
    let oracle = solve_with(&qbore3d, adaptive).unwrap().0.iterations;
    assert!(
        2 * oracle < monotone,
        "QBORE3D: {oracle} iterations with the oracle, {monotone} monotone"
    );
}

/// Geometric mean over the visible set of the iteration ratio to Ipopt 3.14's, with the
/// settings changed by `adjust`, and the problems not solved to the reference.
fn visible_set_iterations(adjust: impl Fn(&mut polyfly::solver::Settings)) -> (f64, Vec<String>) {
    let dir = data_dir();
    let refs = reference(&dir);
    let mut failures = Vec::new();
    let (mut log_ratio, mut compared) = (0.0, 0usize);
    for (name, entry) in &refs {
        match solve_with(&dir.join(format!("{name}.nl")), &adjust) {
            Ok((r, obj, viol)) => {
                if let Some(ipopt) = entry["ipopt_iterations"].as_u64() {
                    log_ratio += (r.iterations.max(1) as f64 / ipopt.max(1) as f64).ln();
                    compared += 1;
                }
                if let Err(e) = grade(name, &r, obj, viol, entry) {
                    failures.push(e);
                }
            }
            Err(e) => failures.push(format!("{name}: {e}")),
        }
    }
    assert_eq!(
        compared,
        refs.len(),
        "every problem has Ipopt's iteration count"
    );
    ((log_ratio / compared as f64).exp(), failures)
}

/// Gondzio's centrality correctors (three per iteration at most): every visible problem
/// still solved to the reference, fewer iterations than without them (geometric
/// mean; measured 0.990× Ipopt's against 1.038×), and on QSCORPIO, whose monotone
/// path is cut short by the fraction-to-boundary rule, at most 0.8× as many (32 vs 43).
#[test]
fn centrality_correctors_shorten_the_path_and_keep_every_visible_problem_solved() {
    // without static pivoting, the setting the correctors were measured in (with it,
    // QSCORPIO's monotone path is no longer cut short: 31 iterations, 27 corrected)
    let correctors = |k: usize| {
        move |s: &mut polyfly::solver::Settings| {
            s.max_centrality_correctors = k;
            s.static_pivot_tolerance = 0.0;
        }
    };
    let (without, failures) = visible_set_iterations(correctors(0));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    let (with, failures) = visible_set_iterations(correctors(3));
    println!("iterations against Ipopt's: {without:.4} without, {with:.4} with correctors");
    assert!(
        failures.is_empty(),
        "with correctors:\n{}",
        failures.join("\n")
    );
    assert!(
        with < without,
        "{with:.4} with correctors, {without:.4} without"
    );
    let qscorpio = data_dir().join("mm_qscorpio.nl");
    let iterations = |k: usize| solve_with(&qscorpio, correctors(k)).unwrap().0.iterations;
    let (plain, corrected) = (iterations(0), iterations(3));
    assert!(
        5 * corrected <= 4 * plain,
        "QSCORPIO: {corrected} iterations with correctors, {plain} without"
    );
}

/// The issue-13 target on the visible set with the default settings: every problem
/// solved to the reference in no more iterations than Ipopt 3.14 (geometric mean of
/// the ratios; measured 0.957 in session 8), and static pivoting is what brings it
/// there (without it 1.006: HS 28 takes 3 iterations instead of Ipopt's 1, QBANDM 94
/// instead of 66, where a pivot of a singular Hessian block cancels).
#[test]
fn default_settings_solve_the_visible_set_in_no_more_iterations_than_ipopt() {
    let (default, failures) = visible_set_iterations(|_| {});
    assert!(failures.is_empty(), "not solved:\n{}", failures.join("\n"));
    let (unpivoted, failures) = visible_set_iterations(|s| s.static_pivot_tolerance = 0.0);
    assert!(
        failures.is_empty(),
        "without static pivoting:\n{}",
        failures.join("\n")
    );
    println!(
        "iterations against Ipopt's: {default:.4} default, {unpivoted:.4} without static pivoting"
    );
    assert!(
        default <= 1.0,
        "geometric-mean iterations {default:.4}× Ipopt's"
    );
    assert!(
        default < unpivoted,
        "{default:.4} with static pivoting, {unpivoted:.4} without"
    );
}

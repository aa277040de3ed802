//! Every visible `.nl` problem solved by the polyfly solver and graded against
//! `reference.json` as `tests/data/nl/README.md` says: status solved or
//! acceptable, |objective − v| ≤ tol for v = f_ref or any f_alt, and the
//! constraint violation ≤ max_viol where given. The planner NLPs are graded as
//! issue 3 asks: status solved or acceptable, violation ≤ 1e-6 (recomputed here
//! from the returned point) and an objective at most 1 % above the best reference.

mod nl_grading;

use nl_grading::{grade, reference, solve};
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

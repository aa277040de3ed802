//! Solving `.nl` test problems and grading them by the rule of the test sets'
//! `reference.json` (tests/data/nl/README.md), shared by the `.nl` suites.

use polyfly::solver::ampl::{read_nl_file, AmplProblem};
use polyfly::solver::{NlpProblem, OutputSink, Settings, SolveResult, Solver};
use serde_json::Value;
use std::path::Path;

/// The entries of `dir/reference.json`.
pub fn reference(dir: &Path) -> serde_json::Map<String, Value> {
    let text = std::fs::read_to_string(dir.join("reference.json")).unwrap();
    serde_json::from_str::<Value>(&text)
        .unwrap()
        .as_object()
        .unwrap()
        .clone()
}

/// Solves a file with default settings; returns the result, the model objective
/// and the largest bound violation of rows and columns at the returned point.
pub fn solve(path: &Path) -> Result<(SolveResult, f64, f64), String> {
    solve_with(path, |_| {})
}

/// As [`solve`], with the default settings changed by `adjust` first.
pub fn solve_with(
    path: &Path,
    adjust: impl FnOnce(&mut Settings),
) -> Result<(SolveResult, f64, f64), String> {
    let model = read_nl_file(path).map_err(|e| e.to_string())?;
    let problem = AmplProblem::new(&model).map_err(|e| e.to_string())?;
    let mut settings = Settings::default();
    settings.print_level = 0;
    adjust(&mut settings);
    let mut solver = Solver::new(problem, settings).map_err(|e| e.to_string())?;
    solver.set_output(OutputSink::None);
    let r = solver.solve();
    let p = solver.problem_mut();
    let d = p.dims();
    let (mut xl, mut xu, mut gl, mut gu) = (
        vec![0.0; d.n],
        vec![0.0; d.n],
        vec![0.0; d.m],
        vec![0.0; d.m],
    );
    p.bounds(&mut xl, &mut xu, &mut gl, &mut gu);
    let mut g = vec![0.0; d.m];
    p.eval_g(&r.x, &mut g).map_err(|e| e.to_string())?;
    let f = p.eval_f(&r.x).map_err(|e| e.to_string())?;
    let mut viol = 0.0f64;
    for i in 0..d.m {
        viol = viol.max(gl[i] - g[i]).max(g[i] - gu[i]);
    }
    for i in 0..d.n {
        viol = viol.max(xl[i] - r.x[i]).max(r.x[i] - xu[i]);
    }
    let obj = p.model_objective(f);
    Ok((r, obj, viol))
}

/// The grading rule: a success status, |objective − v| ≤ tol for v = f_ref or any
/// f_alt, and the violation ≤ max_viol where given.
pub fn grade(
    name: &str,
    r: &SolveResult,
    obj: f64,
    viol: f64,
    entry: &Value,
) -> Result<(), String> {
    if !r.status.is_success() {
        return Err(format!(
            "{name}: status {:?} after {} iterations (objective {obj})",
            r.status, r.iterations
        ));
    }
    let tol = entry["tol"].as_f64().unwrap();
    let mut refs = vec![entry["f_ref"].as_f64().unwrap()];
    if let Some(alt) = entry.get("f_alt").and_then(Value::as_array) {
        refs.extend(alt.iter().filter_map(Value::as_f64));
    }
    if !refs.iter().any(|v| (obj - v).abs() <= tol) {
        return Err(format!(
            "{name}: objective {obj} is not within {tol} of {refs:?}"
        ));
    }
    if let Some(mv) = entry.get("max_viol").and_then(Value::as_f64) {
        if viol > mv {
            return Err(format!("{name}: constraint violation {viol} > {mv}"));
        }
    }
    Ok(())
}

//! Shared helpers of the solve tests: load a bundled scene, plan it once per
//! (scene, model) in this test binary, and the audit assertions.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

use polyfly_planner::nlp::RobotModel;
use polyfly_planner::plan::{plan, Plan, PlanOptions};
use polyfly_planner::scene::{load_scene, Safety, Scene};

/// The project's `scenes/` directory.
pub fn scenes_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenes")
}

/// Loads `scenes/NAME.toml`.
pub fn scene(name: &str) -> Scene {
    let path = scenes_dir().join(format!("{name}.toml"));
    load_scene(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

type Cache = Mutex<HashMap<(String, RobotModel, Safety), Arc<OnceLock<Plan>>>>;

/// Plans `name` with `model` and default options (continuous safety), once per
/// test binary.
pub fn planned(name: &str, model: RobotModel) -> Plan {
    planned_with(name, model, Safety::Continuous)
}

/// Plans `name` with `model` and `safety`, once per test binary.
pub fn planned_with(name: &str, model: RobotModel, safety: Safety) -> Plan {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cell = {
        let mut map = CACHE.get_or_init(Default::default).lock().unwrap();
        map.entry((name.to_string(), model, safety))
            .or_insert_with(|| Arc::new(OnceLock::new()))
            .clone()
    };
    cell.get_or_init(|| {
        let opts = PlanOptions {
            model,
            safety: Some(safety),
            ..PlanOptions::default()
        };
        let p = plan(&scene(name), &opts).unwrap_or_else(|e| panic!("{name}: {e}"));
        eprintln!("{}", summary(&p));
        p
    })
    .clone()
}

/// One line describing a plan, for assertion messages.
pub fn summary(p: &Plan) -> String {
    format!(
        "{} {}: status {} ({:?}), {} iterations, T = {:.4} s, path {:.3} m, clearance knots {:.5} / continuous {:.5} m, \
         defect {:.2e}, bounds {:.2e}, start {:.2e}, goal excess {:.2e}, total {:.2} s (solver {:.2} s, callbacks {:.2} s)",
        p.scene,
        p.model,
        p.status,
        p.stats.solver_status,
        p.stats.iterations,
        p.duration_s,
        p.path_length_m,
        p.clearance.min_knots_m,
        p.clearance.min_continuous_m,
        p.feasibility.dynamics_defect,
        p.feasibility.bound_violation,
        p.feasibility.start_error,
        p.feasibility.goal_excess,
        p.stats.total_time_s,
        p.stats.solve_time_s,
        p.stats.function_eval_time_s
    )
}

/// The audit of issue 5 on a `polyfly` plan.
pub fn assert_audited(name: &str) {
    let sc = scene(name);
    let p = planned(name, RobotModel::PolyFly);
    let s = summary(&p);
    assert_eq!(p.status.as_str(), "solved", "{s}");
    assert!(p.clearance.min_knots_m >= sc.planner.margin - 1e-6, "{s}");
    assert!(p.feasibility.dynamics_defect <= 1e-5, "{s}");
    assert!(p.feasibility.bound_violation <= 1e-6, "{s}");
    assert!(p.feasibility.dt_change_violation <= 1e-6, "{s}");
    assert!(p.feasibility.start_error <= 1e-6, "{s}");
    assert!(p.feasibility.goal_excess <= 1e-6, "{s}");
}

/// The continuous-safety audit: the margin holds over the whole motion, by the
/// certificate and by the sampled exact distance (1 mm tolerance), and the
/// position and velocity bounds between the knots (1e-6).
pub fn assert_continuous(name: &str) {
    let sc = scene(name);
    let p = planned(name, RobotModel::PolyFly);
    let s = format!(
        "{}; certified {:.5} m, {} rounds, {} interior blocks, bounds between knots {:.2e}",
        summary(&p),
        p.clearance.certified_m,
        p.stats.safety_rounds,
        p.stats.interior_blocks,
        p.feasibility.continuous_bound_violation
    );
    assert!(p.status.is_success(), "{s}");
    assert!(p.clearance.certified_m >= sc.planner.margin - 1e-3, "{s}");
    assert!(
        p.clearance.min_continuous_m >= sc.planner.margin - 1e-3,
        "{s}"
    );
    assert!(
        p.clearance.certified_m <= p.clearance.min_continuous_m,
        "{s}"
    );
    // The position and velocity bounds hold between the knots too (hull rows),
    // to the solver's tolerance.
    assert!(p.feasibility.continuous_bound_violation <= 1e-6, "{s}");
}

/// `|T − paper| ≤ 2 %` with the paper's formulation (`--safety knots`).
pub fn assert_table1(name: &str, paper_t: f64) {
    let p = planned_with(name, RobotModel::PolyFly, Safety::Knots);
    let s = summary(&p);
    assert!(p.status.is_success(), "{s}");
    assert!(
        (p.duration_s - paper_t).abs() <= 0.02 * paper_t,
        "T = {:.4} s vs paper {paper_t} s (±2 %): {s}",
        p.duration_s
    );
}

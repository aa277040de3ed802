//! Probe: plan, then re-plan with no change / an advance only; prints iterations.
use polyfly_planner::plan::PlanOptions;
use polyfly_planner::scene::load_scene;
use polyfly_planner::session::{Planner, SceneUpdate, WarmSettings};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let scene = load_scene(&args[1]).unwrap();
    let mu: f64 = args.get(2).map_or(1e-4, |s| s.parse().unwrap());
    let push: f64 = args.get(3).map_or(1e-3, |s| s.parse().unwrap());
    let advance: f64 = args.get(4).map_or(0.0, |s| s.parse().unwrap());
    let verbose = args.get(5).is_some();
    let mut opts = PlanOptions::default();
    let mut s = Planner::new(&scene, opts.clone())
        .unwrap()
        .with_warm_settings(WarmSettings {
            mu_init: mu,
            bound_push: push,
            pull_to_previous: std::env::var("PULL_PREV").is_ok(),
            adaptive: std::env::var("FIXED").is_err(),
        })
        .unwrap();
    let p = s.plan().unwrap().clone();
    println!(
        "first: {} it {} T {:.4} obj {:.6}",
        p.status, p.stats.iterations, p.duration_s, p.objective
    );
    if verbose {
        opts.print_level = 5;
        s = Planner::new(&scene, opts)
            .unwrap()
            .with_warm_settings(WarmSettings {
                mu_init: mu,
                bound_push: push,
                pull_to_previous: std::env::var("PULL_PREV").is_ok(),
                adaptive: std::env::var("FIXED").is_err(),
            })
            .unwrap();
        s.plan().unwrap();
    }
    let update = if advance > 0.0 {
        SceneUpdate {
            start: s.state_at(advance),
            ..Default::default()
        }
    } else {
        SceneUpdate::default()
    };
    let r = s.replan(&update).unwrap();
    println!(
        "replan: {} it {} rounds {} T {:.4} obj {:.6} solve {:.3}s fallback {}",
        r.warm_status,
        r.warm_iterations,
        r.plan.stats.safety_rounds,
        r.plan.duration_s,
        r.plan.objective,
        r.warm_solve_time_s,
        r.fallback
    );
}

//! `polyfly replan SCENE --events K`: a seeded receding-horizon run with warm
//! re-plans (and cold ones for comparison); a table, or one JSON line per event
//! and a summary line.

use polyfly_planner::output::write_outputs;
use polyfly_planner::plan::{Plan, PlanError, PlanOptions};
use polyfly_planner::receding::{run_receding, RecedingOptions};
use polyfly_planner::scene::load_scene;
use polyfly_planner::session::{SessionError, WarmSettings};

use super::{ReplanArgs, EXIT_INVALID, EXIT_NOT_SOLVED, EXIT_OK, EXIT_OTHER};

pub(super) fn run(args: &ReplanArgs) -> i32 {
    let scene = match load_scene(&args.scene) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return EXIT_INVALID;
        }
    };
    if args.max_iter == 0 {
        eprintln!("error: --max-iter 0: must be at least 1");
        return EXIT_INVALID;
    }
    let opts = PlanOptions {
        model: super::model_of(args.model),
        max_iter: args.max_iter,
        safety: args.safety.map(|s| match s {
            super::SafetyArg::Continuous => polyfly_planner::scene::Safety::Continuous,
            super::SafetyArg::Knots => polyfly_planner::scene::Safety::Knots,
        }),
        ..PlanOptions::default()
    };
    let advance = match parse_range(&args.advance) {
        Some(r) => r,
        None => {
            eprintln!(
                "error: --advance {}: expected MIN,MAX with 0 <= MIN <= MAX (seconds)",
                args.advance
            );
            return EXIT_INVALID;
        }
    };
    for (flag, v) in [
        ("--obstacle-move", args.obstacle_move),
        ("--goal-move", args.goal_move),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            eprintln!("error: {flag} {v}: must be a finite distance >= 0 (m)");
            return EXIT_INVALID;
        }
    }
    let run = RecedingOptions {
        advance_s: advance,
        obstacle_move_m: args.obstacle_move,
        goal_move_m: args.goal_move,
        events: args.events,
        seed: args.seed,
        compare_cold: !args.no_cold,
        warm: WarmSettings {
            mu_init: args.warm_mu,
            bound_push: args.warm_push,
            ..WarmSettings::default()
        },
        ..RecedingOptions::default()
    };
    if !args.json {
        say!(
            "{:>5}  {:<10} {:>5} {:>9}  {:<10} {:>5} {:>9}  {:>7}  {:>8}  {:<8} fallback",
            "event",
            "warm",
            "iter",
            "solve s",
            "cold",
            "iter",
            "solve s",
            "T s",
            "clear m",
            "safe"
        );
    }
    let mut plans: Vec<Plan> = Vec::new();
    let mut write_error: Option<String> = None;
    let mut all_success = true;
    let result =
        run_receding(&scene, &opts, &run, |event, plan, record| {
            if let Some(dir) = &args.out {
                plans.push(plan.clone());
                // Every plan's trajectory.json / .csv, as `plan --out` writes them
                // (the scene file recorded is SCENE: the events' moves are in the
                // JSON lines).
                let sub = dir.join(format!("event_{event:02}"));
                if let Err(e) = write_outputs(plan, &scene, Some(&args.scene), &sub) {
                    write_error.get_or_insert(format!("{}: {e}", sub.display()));
                }
            }
            let Some(r) = record else {
                all_success &= plan.status.is_success();
                if !args.json {
                    say!(
                    "{:>5}  {:<10} {:>5} {:>9.3}  {:<10} {:>5} {:>9}  {:>7.3}  {:>8.4}  {:<8} -",
                    event,
                    plan.status.as_str(),
                    plan.stats.iterations,
                    plan.stats.solve_time_s,
                    "-",
                    "-",
                    "-",
                    plan.duration_s,
                    plan.clearance.certified_m,
                    if plan.clearance.collision_free() { "yes" } else { "NO" }
                );
                }
                return;
            };
            // The plan in force (warm, or the cold fallback) must have solved.
            all_success &= plan.status.is_success();
            if args.json {
                say!("{}", serde_json::to_string(r).unwrap_or_default());
            } else {
                say!(
                    "{:>5}  {:<10} {:>5} {:>9.3}  {:<10} {:>5} {:>9}  {:>7.3}  {:>8.4}  {:<8} {}",
                    r.event,
                    r.status,
                    r.iterations,
                    r.solver_time_s,
                    r.cold_status.as_deref().unwrap_or("-"),
                    r.cold_iterations.map_or("-".into(), |i| i.to_string()),
                    r.cold_solver_time_s
                        .map_or("-".into(), |t| format!("{t:.3}")),
                    r.duration_s,
                    r.certified_clearance_m,
                    if r.collision_free { "yes" } else { "NO" },
                    if r.fallback { "yes" } else { "no" }
                );
            }
        });
    let summary = match result {
        Ok(s) => s,
        Err(SessionError::Plan(e @ PlanError::InvalidOption { .. })) => {
            eprintln!("error: {e}");
            return EXIT_INVALID;
        }
        Err(SessionError::Plan(PlanError::Guess(g))) => {
            eprintln!("error: {}: {g}", args.scene.display());
            return EXIT_INVALID;
        }
        Err(e @ SessionError::InvalidUpdate { .. }) => {
            eprintln!("error: {}: {e}", args.scene.display());
            return EXIT_INVALID;
        }
        Err(e) => {
            eprintln!("error: {}: {e}", args.scene.display());
            return EXIT_OTHER;
        }
    };
    if args.json {
        say!("{}", serde_json::to_string(&summary).unwrap_or_default());
    } else {
        say!(
            "median warm: {} iterations, {:.3} s solve; cold: {} iterations, {} s; warm/cold time {}; \
             fallbacks {}, collision-free {}/{}{}",
            summary.iterations,
            summary.solver_time_s,
            summary.cold_iterations.map_or("-".into(), |v| v.to_string()),
            summary.cold_solver_time_s.map_or("-".into(), |v| format!("{v:.3}")),
            summary.time_ratio.map_or("-".into(), |v| format!("{v:.3}")),
            summary.fallbacks,
            summary.collision_free,
            summary.events,
            summary.stopped.as_deref().map_or(String::new(), |s| format!("; stopped {s}"))
        );
    }
    if let Some(e) = write_error {
        eprintln!("error: writing the outputs: {e}");
        return EXIT_OTHER;
    }
    if let Some(dir) = &args.out {
        if let Err(e) = super::replan_plot::write_top_view(&scene, &plans, dir) {
            eprintln!("error: writing the picture: {e}");
            return EXIT_OTHER;
        }
    }
    if all_success {
        EXIT_OK
    } else {
        EXIT_NOT_SOLVED
    }
}

/// `MIN,MAX` with finite 0 <= MIN <= MAX.
fn parse_range(text: &str) -> Option<(f64, f64)> {
    let (a, b) = text.split_once(',')?;
    let (a, b): (f64, f64) = (a.trim().parse().ok()?, b.trim().parse().ok()?);
    (a.is_finite() && b.is_finite() && 0.0 <= a && a <= b).then_some((a, b))
}

//! `polyfly plan SCENE`: plan, print a summary (or the `--json` object), write the
//! outputs of `--out`.

use polyfly::backend::{plan_with, BackendError, SolverBackend};
use polyfly::plan_run::{knots_too_large, PlanFailure, PlanFlags};
use polyfly_planner::multistart::{plan_multistart, MultiStartPlan};
use polyfly_planner::output::{write_outputs, PlanSummary};
use polyfly_planner::plan::{Plan, PlanOptions};
use polyfly_planner::scene::{load_scene, Scene};

use super::{PlanArgs, EXIT_INVALID, EXIT_NOT_SOLVED, EXIT_OK, EXIT_OTHER, EXIT_USAGE};

/// Ipopt's `print_level` that shows the iteration table.
const VERBOSE_PRINT_LEVEL: u8 = 5;

pub(super) fn run(args: &PlanArgs) -> i32 {
    let backend = super::backend_of(args.solver);
    if backend == SolverBackend::Ipopt && !SolverBackend::IPOPT_AVAILABLE {
        eprintln!("error: {}", super::IPOPT_UNAVAILABLE);
        return EXIT_USAGE;
    }
    if let Some(message) = flags_of(args).invalid() {
        eprintln!("error: {message}");
        return EXIT_INVALID;
    }
    let scene = match load_scene(&args.scene) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return EXIT_INVALID;
        }
    };
    if args.planner == Some(super::PlannerArg::Autotrans) {
        return run_autotrans(args, &scene);
    }
    if let Some(message) = knots_too_large(args.knots, &scene) {
        eprintln!("error: {message}");
        return EXIT_INVALID;
    }
    if args.json && args.verbose {
        eprintln!("note: -v is ignored with --json (the iteration table would mix with the JSON on stdout)");
    }
    let opts = PlanOptions {
        model: super::model_of(args.model),
        seed: args.seed,
        max_iter: args.max_iter,
        time_weight: args.time_weight,
        knots: args.knots,
        guess_weight: args.guess.guess_weight,
        velocity_init: args.guess.velocity_init(),
        cold_duals: args.guess.cold_duals,
        safety: args.guess.safety(),
        print_level: if args.verbose && !args.json {
            VERBOSE_PRINT_LEVEL
        } else {
            0
        },
        ..PlanOptions::default()
    };
    let opts = match super::with_solver_options(opts, &args.solver_option, backend) {
        Ok(o) => o,
        Err((message, code)) => {
            eprintln!("error: {message}");
            return code;
        }
    };
    let planned = if args.starts == 1 {
        plan_with(&scene, &opts, backend).map(|p| (p, None))
    } else {
        plan_multistart(&scene, &opts, args.starts)
            .map(|m| (m.plan.clone(), Some(m)))
            .map_err(BackendError::Plan)
    };
    let (result, multi) = match planned {
        Ok(r) => r,
        Err(e) => {
            let failure = PlanFailure::of(&e, &args.scene);
            eprintln!("error: {}", failure.message());
            return match failure {
                PlanFailure::InvalidOption(_) | PlanFailure::Scene(_) => EXIT_INVALID,
                PlanFailure::Other(_) => EXIT_OTHER,
            };
        }
    };
    let mut outputs = None;
    let mut pictures = Vec::new();
    if let Some(dir) = &args.out {
        match write_outputs(&result, &scene, Some(&args.scene), dir) {
            Ok(files) => outputs = Some(files),
            Err(e) => {
                eprintln!("error: writing the outputs: {e}");
                return EXIT_OTHER;
            }
        }
        // The pictures are a bonus: their failure (e.g. a diverged iterate) is reported
        // but does not change the exit code of the plan.
        let mut viz_input = polyfly_viz::VizInput::from_plan(&result, &scene);
        if let Some(history) = &result.history {
            viz_input = viz_input.with_history(history);
        }
        match polyfly_viz::write_all(&viz_input, dir) {
            Ok(files) => pictures = files,
            Err(e) => eprintln!("warning: the pictures were not drawn: {e}"),
        }
    }
    if args.json {
        match &multi {
            // Without --planner the object is unchanged (no `planner` key).
            None if args.planner.is_none() => {
                say!("{}", PlanSummary::of(&result).to_json_line())
            }
            None => say!(
                "{}",
                with_planner(&PlanSummary::of(&result), "polyfly", None)
            ),
            Some(m) => say!("{}", multistart_json(&result, m, args.planner.is_some())),
        }
    } else {
        print_summary(&result, backend, outputs.as_ref(), &pictures);
        if let Some(m) = &multi {
            print_multistart(m);
        }
    }
    if result.status.is_success() {
        EXIT_OK
    } else {
        EXIT_NOT_SOLVED
    }
}

/// The `plan --json` object with `--planner`: the summary's keys, then
/// `planner` (and, for AutoTrans, `autotrans`: its verdict and measurements).
fn with_planner(summary: &PlanSummary, planner: &str, extra: Option<serde_json::Value>) -> String {
    let mut value = match serde_json::to_value(summary) {
        Ok(v) => v,
        Err(e) => return format!("{{\"error\": \"{e}\"}}"),
    };
    if let Some(obj) = value.as_object_mut() {
        obj.insert("planner".into(), planner.into());
        if let Some(extra) = extra {
            obj.insert("autotrans".into(), extra);
        }
    }
    value.to_string()
}

/// `plan --planner autotrans`: the AutoTrans baseline on the scene, its
/// summary (or JSON) and outputs as for the PolyFly planner.
fn run_autotrans(args: &PlanArgs, scene: &Scene) -> i32 {
    use polyfly::autotrans::plan_autotrans;
    if args.starts > 1 {
        eprintln!(
            "error: --starts {} is for the polyfly planner only (not --planner autotrans)",
            args.starts
        );
        return EXIT_INVALID;
    }
    if args.solver != super::SolverArg::Polyfly {
        eprintln!(
            "error: --solver ipopt is for the polyfly planner only (not --planner autotrans)"
        );
        return EXIT_INVALID;
    }
    let opts = args.autotrans_margins.options();
    let (plan, report) = match plan_autotrans(scene, &opts) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {}: {e}", args.scene.display());
            return EXIT_OTHER;
        }
    };
    let mut outputs = None;
    if let Some(dir) = &args.out {
        match write_outputs(&plan, scene, Some(&args.scene), dir) {
            Ok(files) => outputs = Some(files),
            Err(e) => {
                eprintln!("error: writing the outputs: {e}");
                return EXIT_OTHER;
            }
        }
        let viz_input = polyfly_viz::VizInput::from_plan(&plan, scene);
        if let Err(e) = polyfly_viz::write_all(&viz_input, dir) {
            eprintln!("warning: the pictures were not drawn: {e}");
        }
    }
    if args.json {
        let extra = polyfly::plan_run::autotrans_json(&report);
        say!(
            "{}",
            with_planner(&PlanSummary::of(&plan), "autotrans", Some(extra))
        );
    } else {
        let c = &plan.clearance;
        say!(
            "{} · planner autotrans ({} margins: safety {:.2} m, inflation {:.2} m) · {} ({})",
            plan.scene,
            args.autotrans_margins.name(),
            report.safe_margin,
            report.inflation,
            plan.status.as_str(),
            report.verdict.as_str()
        );
        say!(
            "  flight time   T = {:.4} s over {} MINCO pieces (posed as {} steps of {:.4} s)",
            plan.duration_s,
            report.pieces,
            plan.dt.len(),
            plan.dt.first().copied().unwrap_or(0.0)
        );
        say!(
            "  path length   {:.3} m (payload knots)",
            plan.path_length_m
        );
        say!("  objective     {:.6}", plan.objective);
        say!(
            "  optimiser     L-BFGS {}: {} iterations, {} evaluations; {:.3} s in all (ESDF {:.3} s, guess {:.3} s, L-BFGS {:.3} s, judge {:.3} s)",
            report.lbfgs_status.as_str(),
            report.iterations,
            report.evaluations,
            plan.stats.total_time_s,
            report.esdf_time_s,
            report.guess_time_s,
            report.optimize_time_s,
            report.judge_time_s
        );
        say!(
            "  clearance     knots {:.4} m, continuous {:.4} m, certified {:.4} m: {}",
            c.min_knots_m,
            c.min_continuous_m,
            c.certified_m,
            if c.collision_free() {
                "collision-free"
            } else {
                "COLLIDES"
            }
        );
        let f = &plan.feasibility;
        say!(
            "  AutoTrans's own check (ESDF vs bare radii at the knots): {:.4} m ({})",
            report.own_check_m,
            if report.own_check_m >= 0.0 {
                "passes"
            } else {
                "fails"
            }
        );
        say!(
            "  feasibility   bounds {:.1e} (between knots {:.1e}), start {:.1e}, goal excess {:.1e}; posing deviation {:.1e} m",
            f.bound_violation,
            f.continuous_bound_violation,
            f.start_error,
            f.goal_excess,
            report.posing_deviation_m
        );
        if let Some(files) = outputs {
            say!(
                "  outputs       {}, {}",
                files.json.display(),
                files.csv.display()
            );
        }
    }
    if plan.status.is_success() {
        EXIT_OK
    } else {
        EXIT_NOT_SOLVED
    }
}

/// The `plan --json` object of a multi-start: the chosen plan's summary (its keys
/// unchanged), then `starts`, `chosen_start`, `multistart_wall_time_s` and
/// `start_outcomes`.
fn multistart_json(plan: &Plan, m: &MultiStartPlan, say_planner: bool) -> String {
    let summary = PlanSummary::of(plan);
    let mut value = match serde_json::to_value(&summary) {
        Ok(v) => v,
        Err(e) => return format!("{{\"error\": \"{e}\"}}"),
    };
    if let Some(obj) = value.as_object_mut() {
        if say_planner {
            obj.insert("planner".into(), "polyfly".into());
        }
        obj.insert("starts".into(), m.outcomes.len().into());
        obj.insert("chosen_start".into(), m.chosen.into());
        obj.insert("multistart_wall_time_s".into(), m.wall_time_s.into());
        obj.insert(
            "start_outcomes".into(),
            serde_json::to_value(&m.outcomes).unwrap_or(serde_json::Value::Null),
        );
    }
    value.to_string()
}

/// The multi-start lines of the text summary: the chosen start and one line
/// listing every start's outcome.
fn print_multistart(m: &MultiStartPlan) {
    let guess = m.outcomes.get(m.chosen).map_or("?", |o| o.guess.as_str());
    say!(
        "  multi-start   {} starts in {:.3} s wall time; chosen start {} ({})",
        m.outcomes.len(),
        m.wall_time_s,
        m.chosen,
        guess
    );
    let cells: Vec<String> = m
        .outcomes
        .iter()
        .map(|o| match (o.duration_s, o.objective, &o.error) {
            (Some(t), Some(obj), _) => format!(
                "#{} {}: {} T {:.4} s obj {:.6} it {}",
                o.start,
                o.guess,
                o.status,
                t,
                obj,
                o.iterations.unwrap_or(0)
            ),
            (_, _, Some(e)) => format!("#{} {}: error ({e})", o.start, o.guess),
            _ => format!("#{} {}: {}", o.start, o.guess, o.status),
        })
        .collect();
    say!("  starts        {}", cells.join(" | "));
}

/// The range-checked flags of `args`.
fn flags_of(args: &PlanArgs) -> PlanFlags {
    PlanFlags {
        time_weight: args.time_weight,
        guess_weight: args.guess.guess_weight,
        knots: args.knots,
        max_iter: args.max_iter,
        starts: args.starts,
        solver: super::backend_of(args.solver),
    }
}

fn print_summary(
    p: &Plan,
    backend: SolverBackend,
    outputs: Option<&polyfly_planner::output::OutputFiles>,
    pictures: &[std::path::PathBuf],
) {
    let s = &p.stats;
    let (dt_lo, dt_hi) =
        p.dt.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &d| {
                (lo.min(d), hi.max(d))
            });
    say!(
        "{} · model {} · {}",
        p.scene,
        p.model.name(),
        p.status.as_str()
    );
    say!(
        "  flight time   T = {:.4} s over N = {} steps (dt {:.4} .. {:.4} s)",
        p.duration_s,
        p.dt.len(),
        dt_lo,
        dt_hi
    );
    say!("  path length   {:.3} m (payload knots)", p.path_length_m);
    say!("  objective     {:.6}", p.objective);
    say!(
        "  solver        {}: {} iterations; {:.3} s in all (guess {:.3} s, warm start {:.3} s, solve {:.3} s, of which callbacks {:.3} s); {} variables, {} rows",
        backend.name(),
        s.iterations,
        s.total_time_s,
        s.guess_time_s,
        s.warm_start_time_s,
        s.solve_time_s,
        s.function_eval_time_s,
        s.n_variables,
        s.n_constraints
    );
    let c = &p.clearance;
    let closest = c
        .pairs
        .iter()
        .min_by(|a, b| a.continuous_m.total_cmp(&b.continuous_m));
    say!(
        "  clearance     knots {:.4} m, continuous {:.4} m{}, certified {:.4} m: {}",
        c.min_knots_m,
        c.min_continuous_m,
        closest
            .map(|q| format!(" ({} to `{}` at t = {:.3} s)", q.part, q.obstacle, q.time_s))
            .unwrap_or_default(),
        c.certified_m,
        if !c.collision_free() {
            "COLLIDES between or at the knots".to_string()
        } else if c.certified_m >= p.margin_m - polyfly_planner::output::MARGIN_CERTIFIED_TOLERANCE
        {
            format!(
                "collision-free, margin {:.3} m certified along the whole motion",
                p.margin_m
            )
        } else {
            format!(
                "collision-free, but below the margin {:.3} m between knots",
                p.margin_m
            )
        }
    );
    say!(
        "  safety        {} ({} solve{}, {} collision blocks and {} bound rows inside steps); bounds between knots exceeded by {:.1e}",
        p.safety.as_str(),
        p.stats.safety_rounds,
        if p.stats.safety_rounds == 1 { "" } else { "s" },
        p.stats.interior_blocks,
        p.stats.hull_rows,
        p.feasibility.continuous_bound_violation
    );
    let f = &p.feasibility;
    say!(
        "  feasibility   dynamics defect {:.1e}, bounds {:.1e}, start {:.1e}, goal excess {:.1e}",
        f.dynamics_defect,
        f.bound_violation,
        f.start_error,
        f.goal_excess
    );
    if let Some(files) = outputs {
        say!(
            "  outputs       {}, {}",
            files.json.display(),
            files.csv.display()
        );
    }
    if !pictures.is_empty() {
        let names: Vec<String> = pictures
            .iter()
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect();
        say!("  pictures      {}", names.join(", "));
    }
}

//! A reproducible receding-horizon run (`polyfly replan`): plan, then at every
//! event advance the robot along the plan in force, move one obstacle and the
//! goal a little (all seeded), and re-plan warm with a [`Planner`] session — and,
//! for comparison, cold from the same inputs.

use serde::Serialize;

use crate::guess::SplitMix64;
use crate::plan::{plan, Plan, PlanOptions};
use crate::scene::Scene;
use crate::session::{Planner, SceneUpdate, SessionError, WarmSettings};

/// How the events of a run are drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RecedingOptions {
    /// Number of events after the first plan.
    pub events: usize,
    /// Seed of every random draw.
    pub seed: u64,
    /// How far the robot flies between two events, s: uniform in this range.
    pub advance_s: (f64, f64),
    /// Largest move of the one obstacle moved per event (horizontal, uniform in
    /// the disc of this radius), m.
    pub obstacle_move_m: f64,
    /// Largest move of the goal per event (horizontal, uniform in the disc), m.
    pub goal_move_m: f64,
    /// Also plan every event cold from the same inputs.
    pub compare_cold: bool,
    /// The run stops when less than this much of the plan is left, s.
    pub min_remaining_s: f64,
    /// The interior-point measures of the warm re-plans.
    pub warm: WarmSettings,
}

impl Default for RecedingOptions {
    /// The run: 0.1–0.3 s of flight, one obstacle by ≤ 5 cm, the goal by
    /// ≤ 10 cm per event, cold comparison on.
    fn default() -> Self {
        RecedingOptions {
            events: 10,
            seed: 0,
            advance_s: (0.1, 0.3),
            obstacle_move_m: 0.05,
            goal_move_m: 0.10,
            compare_cold: true,
            min_remaining_s: 1.0,
            warm: WarmSettings::default(),
        }
    }
}

/// One event of a run, as `polyfly replan --json` prints it.
#[derive(Clone, Debug, Serialize)]
pub struct EventRecord {
    /// Event number, 1-based.
    pub event: usize,
    /// Status of the warm re-plan.
    pub status: String,
    /// Interior-point iterations of the warm re-plan.
    pub iterations: usize,
    /// Wall time of the warm re-plan's interior-point solves, s.
    pub solver_time_s: f64,
    /// Wall time of the whole warm re-plan (guess, shift, duals, solves), s.
    pub total_time_s: f64,
    /// Status of the cold plan from the same inputs (`null` without comparison).
    pub cold_status: Option<String>,
    /// Its iterations.
    pub cold_iterations: Option<usize>,
    /// Its interior-point solve time, s.
    pub cold_solver_time_s: Option<f64>,
    /// Its flight time T, s.
    pub cold_duration_s: Option<f64>,
    /// Flight time T of the re-plan (the plan in force if it solved), s.
    pub duration_s: f64,
    /// Smallest exact clearance over the continuous motion of the plan in force, m.
    pub min_clearance_continuous_m: f64,
    /// Its certified lower bound, m.
    pub certified_clearance_m: f64,
    /// Whether the plan in force is collision-free (certificate ≥ margin − tol).
    pub collision_free: bool,
    /// The warm solve failed and the plan in force was made from scratch.
    pub fallback: bool,
    /// How far the robot flew since the last plan, s.
    pub advance_s: f64,
    /// The obstacle moved (name), if any.
    pub moved_obstacle: Option<String>,
    /// Its move, m.
    pub obstacle_offset_m: [f64; 3],
    /// The goal now, m.
    pub goal: [f64; 3],
    /// Safety rounds of the warm re-plan.
    pub safety_rounds: usize,
}

/// The medians of a run, the last line of `polyfly replan --json`.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    /// Always `true` (tells the summary line from the event lines).
    pub summary: bool,
    /// Scene name.
    pub scene: String,
    /// Events run.
    pub events: usize,
    /// Status of the first plan.
    pub first_status: String,
    /// Iterations of the first plan.
    pub first_iterations: usize,
    /// Median warm iterations.
    pub iterations: f64,
    /// Median warm solve time, s.
    pub solver_time_s: f64,
    /// Median cold iterations.
    pub cold_iterations: Option<f64>,
    /// Median cold solve time, s.
    pub cold_solver_time_s: Option<f64>,
    /// Median of the per-event ratio warm / cold solve time.
    pub time_ratio: Option<f64>,
    /// Events where the warm solve fell back to a cold one.
    pub fallbacks: usize,
    /// Events whose warm solve failed while the cold solve of the same inputs succeeded.
    pub warm_only_failures: usize,
    /// Events whose plan in force is collision-free.
    pub collision_free: usize,
    /// Why the run ended before `events` (e.g. the goal was nearly reached).
    pub stopped: Option<String>,
}

/// Median of a non-empty list (`NaN` when empty).
pub fn median(values: &[f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// Runs the receding-horizon scenario on `scene`; `on_plan` sees the first plan
/// (event 0) and every event's plan in force with its record. Returns the summary.
pub fn run_receding(
    scene: &Scene,
    options: &PlanOptions,
    run: &RecedingOptions,
    mut on_plan: impl FnMut(usize, &Plan, Option<&EventRecord>),
) -> Result<RunSummary, SessionError> {
    let mut session = Planner::new(scene, options.clone())?.with_warm_settings(run.warm)?;
    let first = session.plan()?.clone();
    on_plan(0, &first, None);
    let mut rng = SplitMix64::new(run.seed ^ 0x005E_ED0F_EE17);
    let mut records: Vec<EventRecord> = Vec::new();
    let mut stopped = None;
    for event in 1..=run.events {
        let current = session.current().expect("planned").clone();
        let u = 0.5 * (rng.next_symmetric() + 1.0);
        let advance = run.advance_s.0 + u * (run.advance_s.1 - run.advance_s.0);
        if current.duration_s - advance < run.min_remaining_s {
            stopped = Some(format!(
                "after {} events: {:.3} s of the plan left, less than {:.1} s",
                event - 1,
                current.duration_s,
                run.min_remaining_s + advance
            ));
            break;
        }
        let start = session.state_at(advance).expect("planned");
        // One obstacle and the goal moved horizontally; a draw the scene rules
        // refuse (e.g. the goal next to a wall) is drawn again, up to 20 times.
        let mut update = None;
        let mut moved = None;
        for _ in 0..20 {
            let mut candidate = SceneUpdate {
                start: Some(start),
                ..SceneUpdate::default()
            };
            let mut which = None;
            let n_obs = session.scene().obstacles.len();
            if n_obs > 0 && run.obstacle_move_m > 0.0 {
                let i = (rng.next_u64() % n_obs as u64) as usize;
                let d = disc(&mut rng, run.obstacle_move_m);
                let mut obstacles = session.scene().obstacles.clone();
                obstacles[i] = obstacles[i].translated(d);
                which = Some((obstacles[i].name.clone(), d));
                candidate.obstacles = Some(obstacles);
            }
            if run.goal_move_m > 0.0 {
                let d = disc(&mut rng, run.goal_move_m);
                let g = session.scene().goal.position;
                candidate.goal = Some([g[0] + d[0], g[1] + d[1], g[2]]);
            }
            if session.updated_scene(&candidate).is_ok() {
                update = Some(candidate);
                moved = which;
                break;
            }
        }
        let update = update.unwrap_or(SceneUpdate {
            start: Some(start),
            ..SceneUpdate::default()
        });
        let r = session.replan(&update)?;
        // The same inputs as the warm re-plan (start, obstacles, goal, and its
        // number of steps), planned from scratch.
        let cold = if run.compare_cold {
            let mut cold_options = options.clone();
            cold_options.knots = None;
            Some(plan(session.scene(), &cold_options)?)
        } else {
            None
        };
        let p = &r.plan;
        let record = EventRecord {
            event,
            status: r.warm_status.as_str().into(),
            iterations: r.warm_iterations,
            solver_time_s: r.warm_solve_time_s,
            total_time_s: r.warm_total_time_s,
            cold_status: cold.as_ref().map(|c| c.status.as_str().into()),
            cold_iterations: cold.as_ref().map(|c| c.stats.iterations),
            cold_solver_time_s: cold.as_ref().map(|c| c.stats.solve_time_s),
            cold_duration_s: cold.as_ref().map(|c| c.duration_s),
            duration_s: p.duration_s,
            min_clearance_continuous_m: p.clearance.min_continuous_m,
            certified_clearance_m: p.clearance.certified_m,
            collision_free: p.clearance.collision_free(),
            fallback: r.fallback,
            advance_s: advance,
            moved_obstacle: moved.as_ref().map(|m| m.0.clone()),
            obstacle_offset_m: moved.as_ref().map_or([0.0; 3], |m| m.1),
            goal: session.scene().goal.position,
            safety_rounds: p.stats.safety_rounds,
        };
        on_plan(event, p, Some(&record));
        records.push(record);
    }
    let f = |g: &dyn Fn(&EventRecord) -> Option<f64>| -> Option<f64> {
        let v: Vec<f64> = records.iter().filter_map(g).collect();
        (!v.is_empty()).then(|| median(&v))
    };
    let warm_failed = |r: &EventRecord| r.status != "solved" && r.status != "acceptable";
    let cold_ok = |r: &EventRecord| {
        r.cold_status
            .as_deref()
            .is_some_and(|s| s == "solved" || s == "acceptable")
    };
    Ok(RunSummary {
        summary: true,
        scene: scene.name.clone(),
        events: records.len(),
        first_status: first.status.as_str().into(),
        first_iterations: first.stats.iterations,
        iterations: f(&|r| Some(r.iterations as f64)).unwrap_or(f64::NAN),
        solver_time_s: f(&|r| Some(r.solver_time_s)).unwrap_or(f64::NAN),
        cold_iterations: f(&|r| r.cold_iterations.map(|i| i as f64)),
        cold_solver_time_s: f(&|r| r.cold_solver_time_s),
        time_ratio: f(&|r| r.cold_solver_time_s.map(|c| r.solver_time_s / c)),
        fallbacks: records.iter().filter(|r| r.fallback).count(),
        warm_only_failures: records
            .iter()
            .filter(|r| warm_failed(r) && cold_ok(r))
            .count(),
        collision_free: records.iter().filter(|r| r.collision_free).count(),
        stopped,
    })
}

/// A uniform point of the horizontal disc of radius `r`.
fn disc(rng: &mut SplitMix64, r: f64) -> [f64; 3] {
    loop {
        let (x, y) = (rng.next_symmetric(), rng.next_symmetric());
        if x * x + y * y <= 1.0 {
            return [r * x, r * y, 0.0];
        }
    }
}

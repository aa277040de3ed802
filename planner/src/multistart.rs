//! Multi-start planning: the same scene solved from K initial guesses in parallel
//! (rayon), the best successful plan kept.
//!
//! The NLP is nonconvex, and the solver finds the local optimum nearest to where it
//! starts. [`plan_multistart`] runs K independent [`plan`]s:
//!
//! * start 0 is exactly the default plan (the A* guess, perturbed by `opts.seed`
//!   when it is set): with K = 1 the result is bit for bit [`plan`]'s;
//! * then the alternative homotopies: the distinct alternative A* corridors of
//!   [`astar_corridor_path`] (A* re-run with the cells near the previous corridors
//!   made expensive, so that it goes round obstacles on the other side or through
//!   another gap), at most [`MAX_CORRIDORS`] of them, and only those whose path
//!   differs from every earlier corridor's;
//! * then seeded perturbations of the A* guess ([`crate::guess::perturb`]), the
//!   seeds derived from `opts.seed` and the start index by [`start_seed`]; every
//!   second of them also starts from a shorter constant step (a guess of the flight
//!   time [`SHORT_DT_FACTOR`] × the scene's), a different region of the
//!   time-optimal landscape.
//!
//! Each start is a deterministic function of (scene, options, K, index), and the
//! outcomes are collected in start order, so the result is the same bit for bit on
//! any number of threads. The chosen plan is the successful one (`solved` or
//! `acceptable`) of least objective, ties to the lower start index. The objective
//! of each start includes the guess term α_g Σ‖p_i − p̂_i‖² toward *that start's*
//! guess p̂ (as in the paper, the guess is the reference of its own solve), so the
//! comparison is of the objectives the solver minimised. When no start succeeds,
//! the plan of start 0 is returned (or, when start 0 could not even be set up,
//! that of the first start that ran); when no start ran at all, start 0's error.

use std::time::Instant;

use rayon::prelude::*;
use serde::Serialize;

use crate::guess::{astar_corridor_path, SplitMix64};
use crate::plan::{plan, Plan, PlanError, PlanOptions, PlanStatus};
use crate::scene::{GuessMethod, Scene};

/// The most alternative A* corridors tried (starts 1…MAX_CORRIDORS when K allows).
pub const MAX_CORRIDORS: usize = 3;

/// The most starts [`plan_multistart`] accepts (each start holds a whole NLP and
/// its plan in memory).
pub const MAX_STARTS: usize = 256;

/// The perturbed starts of odd rank begin from `initial_dt` × this (a guess of
/// the flight time shorter than the scene's).
pub const SHORT_DT_FACTOR: f64 = 0.7;

/// Salt of the start seeds (the bytes of "multista").
const SEED_SALT: u64 = 0x6d75_6c74_6973_7461;

/// Where a start's initial guess comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GuessKind {
    /// The default guess (A* path or waypoints, perturbed by `opts.seed` if set).
    Default,
    /// The `corridor`-th alternative A* corridor ([`astar_corridor_path`]), with
    /// `opts.seed`'s perturbation if set.
    Corridor {
        /// Corridor index, ≥ 1.
        corridor: usize,
    },
    /// The default path perturbed with `seed`.
    Perturbed {
        /// The perturbation seed.
        seed: u64,
        /// Override of the constant initial step, s (`None` = the scene's).
        initial_dt: Option<f64>,
    },
}

impl GuessKind {
    /// A short label: `default`, `corridor 2`, `seed 123`, `seed 123, dt 0.063`.
    pub fn label(&self) -> String {
        match self {
            GuessKind::Default => "default".to_string(),
            GuessKind::Corridor { corridor } => format!("corridor {corridor}"),
            GuessKind::Perturbed {
                seed,
                initial_dt: None,
            } => format!("seed {seed}"),
            GuessKind::Perturbed {
                seed,
                initial_dt: Some(dt),
            } => format!("seed {seed}, dt {dt:.3}"),
        }
    }

    /// The plan options of this start: `base` with the guess of this kind.
    pub fn options(&self, base: &PlanOptions) -> PlanOptions {
        let mut o = base.clone();
        match *self {
            GuessKind::Default => {}
            GuessKind::Corridor { corridor } => o.guess_corridor = corridor,
            GuessKind::Perturbed { seed, initial_dt } => {
                o.seed = Some(seed);
                o.guess_corridor = 0;
                if initial_dt.is_some() {
                    o.guess_initial_dt = initial_dt;
                }
            }
        }
        o
    }
}

/// What one start gave.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StartOutcome {
    /// Start index, 0…K−1.
    pub start: usize,
    /// Where the guess came from ([`GuessKind::label`]).
    pub guess: String,
    /// The plan's status (`solved`, …), or `error` when the start could not be set
    /// up (see `error`).
    pub status: String,
    /// Why the start could not be set up (`None` when it ran).
    pub error: Option<String>,
    /// Final objective.
    pub objective: Option<f64>,
    /// Flight time T, s.
    pub duration_s: Option<f64>,
    /// Interior-point iterations (all safety rounds).
    pub iterations: Option<usize>,
    /// Wall time of the NLP solves, s (depends on the load; not compared in the
    /// determinism tests).
    pub solver_time_s: Option<f64>,
    /// Wall time of the whole plan call of this start, s.
    pub total_time_s: Option<f64>,
    /// Collision-free along the whole motion by the certificate.
    pub collision_free: Option<bool>,
    /// The certified clearance over the whole motion, m.
    pub certified_clearance_m: Option<f64>,
}

impl StartOutcome {
    fn of(start: usize, kind: &GuessKind, r: &Result<Plan, PlanError>) -> Self {
        match r {
            Ok(p) => StartOutcome {
                start,
                guess: kind.label(),
                status: p.status.as_str().to_string(),
                error: None,
                objective: Some(p.objective),
                duration_s: Some(p.duration_s),
                iterations: Some(p.stats.iterations),
                solver_time_s: Some(p.stats.solve_time_s),
                total_time_s: Some(p.stats.total_time_s),
                collision_free: Some(p.clearance.collision_free()),
                certified_clearance_m: Some(p.clearance.certified_m),
            },
            Err(e) => StartOutcome {
                start,
                guess: kind.label(),
                status: "error".to_string(),
                error: Some(e.to_string()),
                objective: None,
                duration_s: None,
                iterations: None,
                solver_time_s: None,
                total_time_s: None,
                collision_free: None,
                certified_clearance_m: None,
            },
        }
    }

    /// Whether the start ran and its plan is `solved` or `acceptable`.
    pub fn is_success(&self) -> bool {
        self.status == PlanStatus::Solved.as_str() || self.status == PlanStatus::Acceptable.as_str()
    }
}

/// The result of [`plan_multistart`].
#[derive(Clone, Debug)]
pub struct MultiStartPlan {
    /// The chosen plan.
    pub plan: Plan,
    /// Its start index.
    pub chosen: usize,
    /// The outcome of every start, in start order.
    pub outcomes: Vec<StartOutcome>,
    /// The guess kind of every start, in start order.
    pub kinds: Vec<GuessKind>,
    /// Wall time of the whole multi-start call, s.
    pub wall_time_s: f64,
}

/// The seed of start `index` (≥ 1) derived from `base` (= `opts.seed`, `None`
/// counts as 0): splitmix64 of the salted base and the index, the same on every
/// platform.
pub fn start_seed(base: Option<u64>, index: usize) -> u64 {
    let mixed = base.unwrap_or(0) ^ SEED_SALT ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    SplitMix64::new(mixed).next_u64()
}

/// The guess kinds of K = `starts` starts of `scene` (at most [`MAX_STARTS`]; see
/// the module documentation): the default, the distinct alternative corridors, then
/// perturbations. Deterministic in (scene, opts.seed, K).
pub fn start_kinds(scene: &Scene, opts: &PlanOptions, starts: usize) -> Vec<GuessKind> {
    let starts = starts.min(MAX_STARTS);
    let mut kinds = Vec::with_capacity(starts);
    if starts == 0 {
        return kinds;
    }
    kinds.push(GuessKind::Default);
    if scene.guess.method == GuessMethod::AStar && starts > 1 {
        let corridor0 = opts.guess_corridor;
        if let Ok(first) = astar_corridor_path(scene, corridor0) {
            let mut seen = vec![first];
            for k in 1..=MAX_CORRIDORS {
                if kinds.len() >= starts {
                    break;
                }
                match astar_corridor_path(scene, corridor0 + k) {
                    Ok(path) if !seen.contains(&path) => {
                        seen.push(path);
                        kinds.push(GuessKind::Corridor {
                            corridor: corridor0 + k,
                        });
                    }
                    _ => {}
                }
            }
        }
    }
    let dt0 = opts.guess_initial_dt.unwrap_or(scene.guess.initial_dt);
    let mut rank = 0;
    while kinds.len() < starts {
        let index = kinds.len();
        let initial_dt = (rank % 2 == 1).then_some(SHORT_DT_FACTOR * dt0);
        kinds.push(GuessKind::Perturbed {
            seed: start_seed(opts.seed, index),
            initial_dt,
        });
        rank += 1;
    }
    kinds
}

/// Plans `scene` from `starts` initial guesses in parallel on the current rayon
/// pool and returns the best successful plan by objective (see the module
/// documentation). `starts` = 1 is [`plan`]; `starts` = 0 or more than
/// [`MAX_STARTS`] is a [`PlanError::InvalidOption`]. A start that cannot be set up or whose solve
/// fails is an outcome, not an error.
pub fn plan_multistart(
    scene: &Scene,
    opts: &PlanOptions,
    starts: usize,
) -> Result<MultiStartPlan, PlanError> {
    plan_multistart_with(scene, opts, starts, plan)
}

/// As [`plan_multistart`], each start planned by `run` (e.g. another backend's
/// plan function). `run` must be deterministic for the result to be.
pub fn plan_multistart_with<F>(
    scene: &Scene,
    opts: &PlanOptions,
    starts: usize,
    run: F,
) -> Result<MultiStartPlan, PlanError>
where
    F: Fn(&Scene, &PlanOptions) -> Result<Plan, PlanError> + Sync,
{
    let t0 = Instant::now();
    if starts == 0 {
        return Err(PlanError::InvalidOption {
            option: "starts",
            reason: "0: at least 1 start is needed".into(),
        });
    }
    if starts > MAX_STARTS {
        return Err(PlanError::InvalidOption {
            option: "starts",
            reason: format!("{starts}: at most {MAX_STARTS} starts"),
        });
    }
    let kinds = start_kinds(scene, opts, starts);
    let results: Vec<Result<Plan, PlanError>> = kinds
        .par_iter()
        .with_max_len(1)
        .map(|k| run(scene, &k.options(opts)))
        .collect();
    let outcomes: Vec<StartOutcome> = results
        .iter()
        .enumerate()
        .map(|(i, r)| StartOutcome::of(i, &kinds[i], r))
        .collect();
    let best = results
        .iter()
        .enumerate()
        .filter_map(|(i, r)| r.as_ref().ok().map(|p| (i, p)))
        .filter(|(_, p)| p.status.is_success() && p.objective.is_finite())
        // Least objective; the first (lowest index) of equal ones.
        .fold(None::<(usize, f64)>, |acc, (i, p)| match acc {
            Some((_, best)) if best <= p.objective => acc,
            _ => Some((i, p.objective)),
        })
        .map(|(i, _)| i);
    let chosen = match best {
        Some(i) => i,
        None => match results.iter().position(|r| r.is_ok()) {
            Some(i) => i,
            None => {
                // Every start failed to set up: start 0's error.
                let first = results.into_iter().next();
                return Err(match first {
                    Some(Err(e)) => e,
                    _ => PlanError::InvalidOption {
                        option: "starts",
                        reason: "no start ran".into(),
                    },
                });
            }
        },
    };
    let plan = match results.into_iter().nth(chosen) {
        Some(Ok(p)) => p,
        _ => {
            return Err(PlanError::InvalidOption {
                option: "starts",
                reason: "internal: the chosen start has no plan".into(),
            })
        }
    };
    Ok(MultiStartPlan {
        plan,
        chosen,
        outcomes,
        kinds,
        wall_time_s: t0.elapsed().as_secs_f64(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn scene(name: &str) -> Scene {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../scenes")
            .join(format!("{name}.toml"));
        crate::scene::load_scene(path).unwrap()
    }

    #[test]
    fn zero_starts_is_an_error_naming_starts() {
        let s = scene("maze_7");
        let e = plan_multistart(&s, &PlanOptions::default(), 0).unwrap_err();
        assert!(matches!(
            e,
            PlanError::InvalidOption {
                option: "starts",
                ..
            }
        ));
        let e = plan_multistart(&s, &PlanOptions::default(), MAX_STARTS + 1).unwrap_err();
        assert!(e.to_string().contains("starts"), "{e}");
    }

    #[test]
    fn kinds_start_with_the_default_and_are_deterministic() {
        let s = scene("maze_2");
        let opts = PlanOptions::default();
        let a = start_kinds(&s, &opts, 8);
        assert_eq!(a.len(), 8);
        assert_eq!(a[0], GuessKind::Default);
        assert_eq!(a, start_kinds(&s, &opts, 8));
        // A prefix of the kinds of more starts.
        assert_eq!(
            &start_kinds(&s, &opts, 8)[..3],
            &start_kinds(&s, &opts, 3)[..]
        );
        assert_eq!(start_kinds(&s, &opts, 1), vec![GuessKind::Default]);
        // Another base seed gives other perturbation seeds.
        let b = start_kinds(
            &s,
            &PlanOptions {
                seed: Some(5),
                ..PlanOptions::default()
            },
            8,
        );
        let seeds = |k: &[GuessKind]| {
            k.iter()
                .filter_map(|k| match k {
                    GuessKind::Perturbed { seed, .. } => Some(*seed),
                    _ => None,
                })
                .collect::<Vec<_>>()
        };
        assert!(!seeds(&a).is_empty());
        assert_ne!(seeds(&a), seeds(&b));
        // The seeds of one run are distinct.
        let mut sa = seeds(&a);
        sa.sort_unstable();
        sa.dedup();
        assert_eq!(sa.len(), seeds(&a).len());
    }

    #[test]
    fn alternative_corridors_differ_from_the_first() {
        // maze_2 has more than one way round its walls.
        let s = scene("maze_2");
        let kinds = start_kinds(&s, &PlanOptions::default(), 8);
        let corridors: Vec<usize> = kinds
            .iter()
            .filter_map(|k| match k {
                GuessKind::Corridor { corridor } => Some(*corridor),
                _ => None,
            })
            .collect();
        assert!(!corridors.is_empty(), "{kinds:?}");
        let first = astar_corridor_path(&s, 0).unwrap();
        for c in corridors {
            let p = astar_corridor_path(&s, c).unwrap();
            assert_ne!(p, first, "corridor {c}");
            assert_eq!(p[0], s.start);
        }
    }

    /// The outcomes without their wall times (which depend on the load).
    fn untimed(o: &[StartOutcome]) -> Vec<StartOutcome> {
        o.iter()
            .cloned()
            .map(|mut o| {
                o.solver_time_s = None;
                o.total_time_s = None;
                o
            })
            .collect()
    }

    #[test]
    fn same_result_bit_for_bit_on_1_and_2_threads_and_start_0_is_plan() {
        let s = scene("maze_7");
        let opts = PlanOptions {
            safety: Some(crate::scene::Safety::Knots),
            ..PlanOptions::default()
        };
        let run = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| plan_multistart(&s, &opts, 3).unwrap())
        };
        let one = run(1);
        let two = run(2);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(one.chosen, two.chosen);
        assert_eq!(one.kinds, two.kinds);
        assert_eq!(bits(&one.plan.x), bits(&two.plan.x));
        assert_eq!(bits(&one.plan.dt), bits(&two.plan.dt));
        assert_eq!(one.plan.objective.to_bits(), two.plan.objective.to_bits());
        assert_eq!(untimed(&one.outcomes), untimed(&two.outcomes));
        assert_eq!(one.outcomes.len(), 3);
        // Start 0 is the single plan.
        let single = plan(&s, &opts).unwrap();
        let o0 = &one.outcomes[0];
        assert_eq!(
            o0.objective.map(f64::to_bits),
            Some(single.objective.to_bits())
        );
        assert_eq!(o0.iterations, Some(single.stats.iterations));
        // The chosen plan is the least objective of the successes.
        assert!(one.outcomes[one.chosen].is_success());
        for o in one.outcomes.iter().filter(|o| o.is_success()) {
            assert!(one.plan.objective <= o.objective.unwrap());
        }
        assert_eq!(one.outcomes[one.chosen].objective, Some(one.plan.objective));
    }

    #[test]
    fn one_start_is_plan_bit_for_bit() {
        let s = scene("maze_7");
        let opts = PlanOptions {
            safety: Some(crate::scene::Safety::Knots),
            seed: Some(3),
            ..PlanOptions::default()
        };
        let m = plan_multistart(&s, &opts, 1).unwrap();
        let p = plan(&s, &opts).unwrap();
        assert_eq!(m.chosen, 0);
        assert_eq!(m.kinds, vec![GuessKind::Default]);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&m.plan.x), bits(&p.x));
    }

    #[test]
    fn waypoint_scenes_get_no_corridors() {
        let s = scene("maze_5");
        let kinds = start_kinds(&s, &PlanOptions::default(), 4);
        assert_eq!(kinds[0], GuessKind::Default);
        assert!(kinds[1..]
            .iter()
            .all(|k| matches!(k, GuessKind::Perturbed { .. })));
    }
}

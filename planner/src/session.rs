//! A planning session: plan once, then re-plan warm when the robot has flown part
//! of the plan, an obstacle moved (or appeared, or went away) or the goal changed.
//!
//! A re-plan solves the same NLP as a plan from scratch with the new inputs (the
//! same A\* guess in the objective's pull term, the same rows), but starts from the
//! previous primal–dual solution shifted in time: the remaining part of the
//! current plan, `[t, T]`, is spread over the N steps (every step shrunk by the
//! same factor), the states at the new knots are read off the exact polynomial
//! motion, and every multiplier is taken from the old knot (or block) nearest in
//! time. The blocks of obstacles that moved or are new get Clarabel duals at the
//! new poses; the collision blocks inside steps and the hull rows of the previous
//! plan are carried over at the same times of the motion, so that constraint
//! generation starts where it ended. The solve then uses the warm re-solve
//! settings (a small first barrier parameter, the point pushed only 1e-3 from its
//! bounds; [`WarmSettings`]). A warm solve that fails, or ends in a plan that is
//! not collision-free, falls back to a plan from scratch, and the result says so.

use std::collections::{HashMap, HashSet};
use std::time::Instant;

use thiserror::Error;

use crate::guess::{initial_guess, GuessOptions, InitialGuess};
use crate::nlp::{CollisionBlock, HullRow, InteriorSample, Layout, PlanningNlp, RowKind};
use crate::plan::{
    effective_scene, nlp_data, plan, samples_at_start, solve_prepared, Plan, PlanError,
    PlanOptions, PlanStatus, PreparedNlp,
};
use crate::scene::{Obstacle, Safety, Scene};
use crate::warm_start::dual_warm_start_where;

/// A shrinking-horizon re-plan keeps at least this many steps; with fewer left
/// the re-plan spreads the rest of the plan over the scene's knots.
pub const MIN_TAIL_STEPS: usize = 8;

/// How far (absolute, m, m/s, m/s²) a start state may leave the scene's
/// limits: a state read off a plan carries the solver's round-off.
pub const START_TOLERANCE: f64 = 1e-6;

/// The robot's measured state, the start of a re-plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StartState {
    /// Payload position, m (world frame).
    pub position: [f64; 3],
    /// Payload velocity, m/s.
    pub velocity: [f64; 3],
    /// Payload acceleration, m/s².
    pub acceleration: [f64; 3],
    /// How far into the current plan this state is, s, when known (the warm
    /// start shifts the plan by it); `None`: the time of the nearest point of the
    /// current plan.
    pub elapsed_s: Option<f64>,
}

impl StartState {
    /// A state at rest at `position` (no known place in the current plan).
    pub fn at_rest(position: [f64; 3]) -> Self {
        StartState {
            position,
            velocity: [0.0; 3],
            acceleration: [0.0; 3],
            elapsed_s: None,
        }
    }

    /// The 9 numbers `(p, v, a)`.
    pub fn state(&self) -> [f64; 9] {
        let mut x = [0.0; 9];
        x[..3].copy_from_slice(&self.position);
        x[3..6].copy_from_slice(&self.velocity);
        x[6..].copy_from_slice(&self.acceleration);
        x
    }
}

/// What changed since the last plan; every field left `None` stays as it was.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneUpdate {
    /// A new start state (the robot's state now).
    pub start: Option<StartState>,
    /// A new goal position of the payload, m (at rest there, same tolerance).
    pub goal: Option<[f64; 3]>,
    /// The new obstacle set (moved, added or removed obstacles; any count).
    /// Obstacles are matched to the previous ones by name, so a moved obstacle
    /// keeps its name.
    pub obstacles: Option<Vec<Obstacle>>,
}

impl SceneUpdate {
    /// Whether the update changes nothing.
    pub fn is_empty(&self) -> bool {
        self.start.is_none() && self.goal.is_none() && self.obstacles.is_none()
    }
}

/// The target `p̂` of the pull term `α_g Σ ‖p_k − p̂_k‖²` in a re-plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PullTarget {
    /// The plan being flown's own targets at the same knots (with a shrinking
    /// horizon the re-plan is then the remaining part of its NLP, and the
    /// remaining part of its solution nearly optimal for it).
    Previous,
    /// A new A\* guess from the new start (the NLP a plan from scratch would pose).
    AStar,
}

/// How a re-plan discretises the remaining flight.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Horizon {
    /// The remaining steps of the plan being flown (the one holding the new start
    /// cut there): N shrinks as the robot flies; the scene's N again when fewer
    /// than [`MIN_TAIL_STEPS`] would remain.
    Shrinking,
    /// Always the scene's N steps, the remaining flight spread over them (every
    /// step shrunk by the same factor).
    Fixed,
}

/// The interior-point measures of a warm re-plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WarmSettings {
    /// First barrier parameter μ₀ of the warm solve.
    pub mu_init: f64,
    /// How far (absolute and relative) the shifted point, the slacks and the bound
    /// multipliers are pushed from their bounds (Ipopt's `warm_start_*_push|frac`).
    pub bound_push: f64,
    /// What the pull term of the cost draws a re-plan toward.
    pub pull: PullTarget,
    /// How the remaining flight is discretised.
    pub horizon: Horizon,
    /// Scale μ₀ and the push down with the largest row violation `v` of the
    /// shifted point: μ₀ = clamp(0.1·v, 1e-9, `mu_init`), push = clamp(μ₀, 1e-9,
    /// `bound_push`). A point that is still (nearly) optimal then stays where it
    /// is (unchanged inputs: 1–2 iterations instead of 21–29 on maze_2 and
    /// maze_7); after a real change the violation is centimetres and the caps
    /// apply.
    pub adaptive: bool,
}

impl WarmSettings {
    /// The measures for a shifted point whose largest row violation is `v`.
    pub fn for_violation(&self, v: f64) -> WarmSettings {
        if !self.adaptive || !v.is_finite() {
            return *self;
        }
        let mu = (0.1 * v).clamp(1e-9, self.mu_init.max(1e-9));
        WarmSettings {
            mu_init: mu,
            bound_push: mu.clamp(1e-9, self.bound_push.max(1e-9)),
            ..*self
        }
    }
}

impl Default for WarmSettings {
    /// μ₀ = [`crate::plan::RESOLVE_MU_INIT`], push [`crate::plan::RESOLVE_PUSH`]:
    /// the re-solve settings of continuous safety.
    fn default() -> Self {
        WarmSettings {
            mu_init: crate::plan::RESOLVE_MU_INIT,
            bound_push: crate::plan::RESOLVE_PUSH,
            pull: PullTarget::Previous,
            horizon: Horizon::Shrinking,
            adaptive: true,
        }
    }
}

/// The outcome of [`Planner::replan`].
#[derive(Clone, Debug)]
pub struct Replan {
    /// The re-plan (the warm one, or the cold one after a fallback); it is the
    /// plan in force if it solved.
    pub plan: Plan,
    /// Status of the warm solve.
    pub warm_status: PlanStatus,
    /// Interior-point iterations of the warm solve (all safety rounds).
    pub warm_iterations: usize,
    /// Wall time of the warm solve's interior-point solves, s.
    pub warm_solve_time_s: f64,
    /// Wall time of the whole warm re-plan (guess, shift, duals, solves), s.
    pub warm_total_time_s: f64,
    /// The warm solve failed (or its plan was not collision-free) and `plan` was
    /// made from scratch.
    pub fallback: bool,
    /// How far into the previous plan the start was taken to be, s.
    pub elapsed_s: f64,
}

/// Why a re-plan could not run. The session is unchanged after an error.
#[derive(Debug, Error)]
pub enum SessionError {
    /// The update breaks a rule of the scene (`what` names the field).
    #[error("invalid update: {what}: {reason}")]
    InvalidUpdate {
        /// The field: `start.position`, `start.velocity`, `goal`, `obstacles[2]`, ...
        what: String,
        /// What is wrong.
        reason: String,
    },
    /// The plan itself could not run.
    #[error(transparent)]
    Plan(#[from] PlanError),
}

/// A planning session over one scene: [`Planner::plan`] once, then
/// [`Planner::replan`] with every change.
#[derive(Clone, Debug)]
pub struct Planner {
    scene: Scene,
    /// The scene's N (after the options' override).
    base_knots: usize,
    options: PlanOptions,
    warm: WarmSettings,
    current: Option<Plan>,
}

impl Planner {
    /// A session for `scene` with the plan options `options` (checked here: an
    /// invalid option is an error now, not at the first plan).
    pub fn new(scene: &Scene, options: PlanOptions) -> Result<Self, SessionError> {
        let scene = effective_scene(scene, &options)?;
        // The overrides now live in the session's scene (and its N changes with a
        // shrinking horizon): the options must not reset them.
        let mut options = options;
        options.knots = None;
        Ok(Planner {
            base_knots: scene.planner.knots,
            scene,
            options,
            warm: WarmSettings::default(),
            current: None,
        })
    }

    /// The same session with other warm-start measures (each must be a finite
    /// number > 0; the push at most 0.5).
    pub fn with_warm_settings(mut self, warm: WarmSettings) -> Result<Self, SessionError> {
        for (option, v, max) in [
            ("warm.mu_init", warm.mu_init, f64::INFINITY),
            ("warm.bound_push", warm.bound_push, 0.5),
        ] {
            if !(v.is_finite() && v > 0.0 && v <= max) {
                return Err(PlanError::InvalidOption {
                    option,
                    reason: format!("{v} is not a finite number in (0, {max}]"),
                }
                .into());
            }
        }
        self.warm = warm;
        Ok(self)
    }

    /// The scene as the session has it now (all updates applied).
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The plan in force, if any.
    pub fn current(&self) -> Option<&Plan> {
        self.current.as_ref()
    }

    /// Plans from scratch with the session's scene and makes it the plan in force.
    pub fn plan(&mut self) -> Result<&Plan, SessionError> {
        let p = plan(&self.scene, &self.options)?;
        self.current = Some(p);
        Ok(self.current.as_ref().expect("just set"))
    }

    /// The payload state `(p, v, a)` `t` seconds into the plan in force (exact
    /// polynomial motion; clamped to `[0, T]`); `None` without a plan.
    pub fn state_at(&self, t: f64) -> Option<StartState> {
        let p = self.current.as_ref()?;
        let x = state_of(p, t);
        Some(StartState {
            position: [x[0], x[1], x[2]],
            velocity: [x[3], x[4], x[5]],
            acceleration: [x[6], x[7], x[8]],
            elapsed_s: Some(t.clamp(0.0, p.duration_s)),
        })
    }

    /// The scene `update` would give, checked (the session is not changed).
    pub fn updated_scene(&self, update: &SceneUpdate) -> Result<Scene, SessionError> {
        let mut s = self.scene.clone();
        if let Some(obstacles) = &update.obstacles {
            for (k, o) in obstacles.iter().enumerate() {
                o.polytope().map_err(|e| SessionError::InvalidUpdate {
                    what: format!("obstacles[{k}]"),
                    reason: format!("obstacle `{}` is not a valid polytope: {e}", o.name),
                })?;
            }
            s.obstacles = obstacles.clone();
        }
        if let Some(goal) = update.goal {
            check_position(&s, "goal", goal)?;
            s.goal.position = goal;
        }
        if let Some(start) = &update.start {
            check_position(&s, "start.position", start.position)?;
            let l = &s.limits;
            for (what, v, max) in [
                ("start.velocity", start.velocity, l.velocity),
                ("start.acceleration", start.acceleration, l.acceleration),
            ] {
                for j in 0..3 {
                    // A state read off a plan may leave its bound by the solver's
                    // round-off (1e-8 measured): 1e-6 is allowed.
                    if !v[j].is_finite() || v[j].abs() > max[j] + START_TOLERANCE {
                        return Err(SessionError::InvalidUpdate {
                            what: what.into(),
                            reason: format!(
                                "component {j} = {} is outside the limit ±{}",
                                v[j], max[j]
                            ),
                        });
                    }
                }
            }
            if let Some(t) = start.elapsed_s {
                if !(t.is_finite() && t >= 0.0) {
                    return Err(SessionError::InvalidUpdate {
                        what: "start.elapsed_s".into(),
                        reason: format!("{t} is not a finite time ≥ 0"),
                    });
                }
            }
            s.start = start.position;
            s.start_motion = [
                start.velocity[0],
                start.velocity[1],
                start.velocity[2],
                start.acceleration[0],
                start.acceleration[1],
                start.acceleration[2],
            ];
        }
        // The goal (at rest) must keep the margin from every obstacle, as in a scene
        // file; so must the start when it is at rest (a moving start is posed by its
        // acceleration and checked by the plan's clearance report).
        let at_rest = s.start_motion.iter().all(|&c| c == 0.0);
        let mut points = vec![("goal", s.goal.position)];
        if at_rest {
            points.push(("start.position", s.start));
        }
        for (what, p) in points {
            if let Some((part, obstacle, distance)) = crate::scene::rest_collision(&s, p) {
                return Err(SessionError::InvalidUpdate {
                    what: what.into(),
                    reason: format!(
                        "the robot at rest there has its {part} {distance:.4} m from obstacle \
                         `{obstacle}`, less than the margin {} m",
                        s.planner.margin
                    ),
                });
            }
        }
        Ok(s)
    }

    /// Re-plans after `update`: warm from the plan in force (or from scratch when
    /// there is none), falling back to a cold plan when the warm solve fails. The
    /// result becomes the plan in force if it solved (otherwise the last plan that
    /// solved stays in force, and the result reports the failure). The scene takes
    /// the update either way. On an error the session is unchanged.
    pub fn replan(&mut self, update: &SceneUpdate) -> Result<Replan, SessionError> {
        let scene = self.updated_scene(update)?;
        let Some(previous) = self.current.as_ref() else {
            let t0 = Instant::now();
            let p = plan(&scene, &self.options)?;
            let out = Replan {
                warm_status: p.status,
                warm_iterations: p.stats.iterations,
                warm_solve_time_s: p.stats.solve_time_s,
                warm_total_time_s: t0.elapsed().as_secs_f64(),
                fallback: false,
                elapsed_s: 0.0,
                plan: p.clone(),
            };
            self.scene = scene;
            self.current = Some(p);
            return Ok(out);
        };
        let elapsed = match update.start {
            Some(StartState {
                elapsed_s: Some(t), ..
            }) => t.min(previous.duration_s),
            Some(s) => nearest_time(previous, s.position),
            None => 0.0,
        };
        let t0 = Instant::now();
        let mut scene = scene;
        let shift = match self.warm.horizon {
            Horizon::Shrinking => Shift::tail(previous, &scene, elapsed),
            Horizon::Fixed => None,
        }
        .unwrap_or_else(|| {
            scene.planner.knots = self.base_knots;
            Shift::spread(previous, &scene, elapsed)
        });
        scene.planner.knots = shift.dts.len();
        let prepared = self.shifted_nlp(previous, &scene, shift)?;
        let warm = solve_prepared(prepared, &self.options, t0)?;
        let warm_total_time_s = t0.elapsed().as_secs_f64();
        let (warm_status, warm_iterations, warm_solve_time_s) =
            (warm.status, warm.stats.iterations, warm.stats.solve_time_s);
        let usable = warm.status.is_success() && warm.clearance.collision_free();
        let (plan_now, fallback) = if usable {
            (warm, false)
        } else {
            tracing::debug!(status = %warm.status, "warm re-plan failed: planning from scratch");
            (plan(&scene, &self.options)?, true)
        };
        self.scene = scene;
        // A plan that did not solve (warm and cold) is reported, not put in force:
        // the robot keeps the last plan that solved, and the next re-plan starts
        // from it.
        if plan_now.status.is_success() {
            self.current = Some(plan_now.clone());
        }
        Ok(Replan {
            plan: plan_now,
            warm_status,
            warm_iterations,
            warm_solve_time_s,
            warm_total_time_s,
            fallback,
            elapsed_s: elapsed,
        })
    }

    /// The NLP of `scene` started from `previous` shifted as `shift` says.
    fn shifted_nlp(
        &self,
        previous: &Plan,
        scene: &Scene,
        shift: Shift,
    ) -> Result<PreparedNlp, PlanError> {
        let opts = &self.options;
        let n = scene.planner.knots;
        let old_scene = &self.scene;
        let obstacle_map = match_obstacles(old_scene, scene);
        let hull = shift.hull(&previous.hull);
        // The shifted states, jerks and steps, with the start drift and the goal
        // move spread linearly over the knots.
        let mut states = shift.states.clone();
        let start = scene.start_state();
        let drift: Vec<f64> = (0..9).map(|j| start[j] - states[0][j]).collect();
        let goal_move: Vec<f64> = (0..3)
            .map(|j| scene.goal.position[j] - old_scene.goal.position[j])
            .collect();
        let total: f64 = shift.dts.iter().sum();
        let mut clock = 0.0;
        for k in 0..=n {
            let w = if total > 0.0 { clock / total } else { 0.0 };
            for j in 0..9 {
                states[k][j] += (1.0 - w) * drift[j];
            }
            for j in 0..3 {
                states[k][j] += w * goal_move[j];
            }
            if k < n {
                clock += shift.dts[k];
            }
        }
        // The pull target of the cost: the previous plan shifted (the re-plan stays
        // near the plan being flown), or the A* guess from the new start (the NLP
        // of a plan from scratch).
        let tg = Instant::now();
        let guess = match self.warm.pull {
            PullTarget::Previous => {
                let targets: Vec<[f64; 3]> = (0..=n)
                    .map(|k| {
                        if k == 0 {
                            return scene.start;
                        }
                        let old = previous.guess_positions[shift.nearest_knot[k]];
                        let w = (shift.old_time[k] - shift.old_time[0]) / total.max(1e-12);
                        std::array::from_fn(|j| old[j] + w * goal_move[j])
                    })
                    .collect();
                InitialGuess {
                    path: targets.clone(),
                    velocities: states.iter().map(|x| [x[3], x[4], x[5]]).collect(),
                    accelerations: states.iter().map(|x| [x[6], x[7], x[8]]).collect(),
                    jerks: shift.jerks.clone(),
                    dt: shift.dts.clone(),
                    positions: targets,
                }
            }
            PullTarget::AStar => initial_guess(
                scene,
                &GuessOptions {
                    seed: opts.seed,
                    ..GuessOptions::default()
                },
            )?,
        };
        let guess_time_s = tg.elapsed().as_secs_f64();
        let data = nlp_data(scene, opts.model, guess.positions.clone(), opts);
        // Under continuous safety: blocks inside steps where the start point comes
        // near an obstacle, for the pairs the previous plan watched.
        let interior = if scene.planner.safety == Safety::Continuous {
            let (mut fresh, near) = samples_at_start(
                scene,
                &data,
                &states,
                &shift.jerks,
                &shift.dts,
                opts.clearance_samples,
            );
            // The previous plan's samples (at its closest points) where the start
            // point is still near, and the fresh ones not already close to one.
            let near: HashSet<(usize, usize, usize)> = near.into_iter().collect();
            let mut interior = shift.interior(&previous.interior, &obstacle_map, |k, p, o| {
                near.contains(&(k, p.min(data.parts.len() - 1), o))
            });
            fresh.retain(|f| {
                !interior.iter().any(|c| {
                    c.step == f.step
                        && c.part == f.part
                        && c.obstacle == f.obstacle
                        && (c.fraction - f.fraction).abs() < 0.1
                })
            });
            interior.extend(fresh);
            interior
        } else {
            Vec::new()
        };
        let mut nlp = PlanningNlp::with_samples(data, &interior, &hull);
        let mut x0 = nlp.pack_initial_point(&states, &shift.jerks, &shift.dts);
        let (z_l, z_u, lambda, carried) = shift.multipliers(
            previous,
            &previous.layout,
            nlp.layout(),
            &obstacle_map,
            &mut x0,
        );
        let tw = Instant::now();
        let mut warm_start = dual_warm_start_where(&nlp, &mut x0, |b: &CollisionBlock| {
            !carried.contains(&BlockKey::of(b))
        });
        warm_start.time_s = tw.elapsed().as_secs_f64();
        let (violation, row) = nlp.max_row_violation(&x0);
        tracing::debug!(
            row = ?nlp.layout().row_name(nlp.data(), row),
            violation,
            "shifted starting point: worst row"
        );
        let warm = self.warm.for_violation(violation);
        // The start rows fix x_0: their multipliers are whatever makes the
        // stationarity of x_0 hold at the shifted point (the old ones balanced a
        // start at rest, measured: a dual residual of 4e4 on z_0).
        let mut lambda = lambda;
        fit_start_multipliers(&mut nlp, &x0, &mut lambda, &z_l, &z_u);
        nlp.set_initial_point(x0);
        nlp.set_initial_multipliers(Some(polyfly_solver::InitialMultipliers {
            lambda,
            z_l,
            z_u,
        }));
        Ok(PreparedNlp {
            scene: scene.clone(),
            guess,
            nlp,
            warm_start: Some(warm_start),
            guess_time_s,
            interior,
            hull,
            resume: Some(warm),
        })
    }
}

/// The payload state `t` seconds into plan `p` (clamped to `[0, T]`), as 9 numbers.
fn state_of(p: &Plan, t: f64) -> [f64; 9] {
    let (position, velocity, acceleration, _) = crate::output::state_at(p, t);
    let mut x = [0.0; 9];
    x[..3].copy_from_slice(&position);
    x[3..6].copy_from_slice(&velocity);
    x[6..].copy_from_slice(&acceleration);
    x
}

/// The time of the point of plan `p` nearest to `position` (knots and 8
/// sub-samples per step).
fn nearest_time(p: &Plan, position: [f64; 3]) -> f64 {
    let mut best = (f64::INFINITY, 0.0);
    for k in 0..p.dt.len() {
        for s in 0..8 {
            let t = p.t[k] + p.dt[k] * s as f64 / 8.0;
            let x = state_of(p, t);
            let d: f64 = (0..3).map(|j| (x[j] - position[j]).powi(2)).sum();
            if d < best.0 {
                best = (d, t);
            }
        }
    }
    best.1
}

/// For each obstacle of `new`, the index of the obstacle of `old` it continues:
/// the one of the same name (the first unused one), else the same index when the
/// counts agree and that name is not taken.
fn match_obstacles(old: &Scene, new: &Scene) -> Vec<Option<usize>> {
    let mut used = vec![false; old.obstacles.len()];
    let mut map = vec![None; new.obstacles.len()];
    for (i, o) in new.obstacles.iter().enumerate() {
        if let Some(j) =
            (0..old.obstacles.len()).find(|&j| !used[j] && old.obstacles[j].name == o.name)
        {
            used[j] = true;
            map[i] = Some(j);
        }
    }
    if old.obstacles.len() == new.obstacles.len() {
        for i in 0..map.len() {
            if map[i].is_none() && !used[i] {
                used[i] = true;
                map[i] = Some(i);
            }
        }
    }
    map
}

/// The remaining part `[elapsed, T]` of a plan spread over the N steps.
struct Shift {
    /// Knot times of the old plan (old N + 1).
    old_t: Vec<f64>,
    /// Old-plan time of every new knot (N+1).
    old_time: Vec<f64>,
    /// New knot states (N+1), read off the old motion.
    states: Vec<[f64; 9]>,
    /// New jerks (N): the old jerk at the middle of each new step.
    jerks: Vec<[f64; 3]>,
    /// New step durations (N).
    dts: Vec<f64>,
    /// For every new knot, the old knot nearest in time.
    nearest_knot: Vec<usize>,
}

/// The old step that holds time `t` of a plan with knot times `t_knots`.
fn step_of(t_knots: &[f64], t: f64) -> usize {
    t_knots
        .partition_point(|&tk| tk <= t)
        .saturating_sub(1)
        .min(t_knots.len() - 2)
}

impl Shift {
    /// The remaining part of the previous plan spread over the scene's N steps,
    /// every step shrunk by the same factor (a fixed horizon).
    fn spread(previous: &Plan, scene: &Scene, elapsed: f64) -> Shift {
        let n = scene.planner.knots;
        let p = &scene.planner;
        let old_n = previous.dt.len();
        let total = previous.duration_s;
        let remaining = (total - elapsed).max(0.0);
        // Same number of steps as before (the layout is the scene's); when the
        // knot count changed the old steps are resampled uniformly in time.
        let dts: Vec<f64> = if old_n == n && total > 0.0 {
            let scale = remaining / total;
            previous
                .dt
                .iter()
                .map(|&d| (d * scale).clamp(p.dt_min, p.dt_max))
                .collect()
        } else {
            vec![(remaining / n as f64).clamp(p.dt_min, p.dt_max); n]
        };
        // The clamped steps may not add up to the remaining time: the old motion
        // is read at times scaled to fit.
        let squeeze = remaining / dts.iter().sum::<f64>().max(1e-12);
        let mut old_time = Vec::with_capacity(n + 1);
        let mut clock = elapsed;
        for k in 0..=n {
            old_time.push(clock.min(total));
            if k < n {
                clock += dts[k] * squeeze;
            }
        }
        let states: Vec<[f64; 9]> = old_time.iter().map(|&t| state_of(previous, t)).collect();
        // The mean jerk over each new step: the acceleration rows hold exactly (the
        // acceleration is linear in a step), the position and velocity rows up to
        // the jerk switches of the old plan inside the step.
        let jerks = (0..n)
            .map(|k| {
                let h = old_time[k + 1] - old_time[k];
                if h > 0.0 {
                    std::array::from_fn(|j| (states[k + 1][6 + j] - states[k][6 + j]) / h)
                } else {
                    previous.jerk[step_of(&previous.t, old_time[k])]
                }
            })
            .collect();
        let nearest_knot = old_time
            .iter()
            .map(|&t| {
                let j = previous.t.partition_point(|&tk| tk < t).min(old_n);
                if j > 0 && (t - previous.t[j - 1]) < (previous.t[j] - t) {
                    j - 1
                } else {
                    j
                }
            })
            .collect();
        Shift {
            old_t: previous.t.clone(),
            old_time,
            states,
            jerks,
            dts,
            nearest_knot,
        }
    }

    /// The remaining steps of the previous plan themselves (a shrinking horizon):
    /// the step that holds `elapsed` starts at `elapsed` (merged with the next one,
    /// at their mean jerk, when less than half of it or less than `dt_min` is
    /// left), every later step is the old one. The knots after the first are the
    /// old knots exactly; `None` when fewer than [`MIN_TAIL_STEPS`] would remain.
    fn tail(previous: &Plan, scene: &Scene, elapsed: f64) -> Option<Shift> {
        let old_n = previous.dt.len();
        let t = &previous.t;
        let elapsed = elapsed.clamp(0.0, previous.duration_s);
        let j0 = step_of(t, elapsed);
        let partial = t[j0 + 1] - elapsed;
        // (dt_min less the solver's round-off: a step at its bound is not short.)
        let short = partial < 0.5 * previous.dt[j0] || partial < scene.planner.dt_min - 1e-6;
        let first_end = if short && j0 + 2 <= old_n {
            j0 + 2
        } else {
            j0 + 1
        };
        let n = 1 + old_n - first_end;
        if n < MIN_TAIL_STEPS {
            return None;
        }
        let mut old_time = Vec::with_capacity(n + 1);
        old_time.push(elapsed);
        old_time.extend_from_slice(&t[first_end..=old_n]);
        let states: Vec<[f64; 9]> = old_time.iter().map(|&x| state_of(previous, x)).collect();
        let mut jerks = Vec::with_capacity(n);
        let h = old_time[1] - old_time[0];
        jerks.push(if first_end == j0 + 1 || h <= 0.0 {
            previous.jerk[j0]
        } else {
            std::array::from_fn(|j| (states[1][6 + j] - states[0][6 + j]) / h)
        });
        jerks.extend_from_slice(&previous.jerk[first_end..old_n]);
        let dts = (0..n).map(|k| old_time[k + 1] - old_time[k]).collect();
        let mut nearest_knot = vec![j0];
        nearest_knot.extend(first_end..=old_n);
        Some(Shift {
            old_t: previous.t.clone(),
            old_time,
            states,
            jerks,
            dts,
            nearest_knot,
        })
    }

    /// Where old-plan time `t` falls in the new steps: `(step, fraction)`, or
    /// `None` before the new start.
    fn locate(&self, t: f64) -> Option<(usize, f64)> {
        if t < self.old_time[0] {
            return None;
        }
        let k = step_of(&self.old_time, t);
        let width = self.old_time[k + 1] - self.old_time[k];
        let s = if width > 0.0 {
            (t - self.old_time[k]) / width
        } else {
            0.5
        };
        Some((k, s.clamp(0.0, 1.0)))
    }

    /// Old-plan time of `fraction` into new step `k`.
    fn new_time(&self, k: usize, fraction: f64) -> f64 {
        let k1 = (k + 1).min(self.old_time.len() - 1);
        self.old_time[k] + fraction * (self.old_time[k1] - self.old_time[k])
    }

    /// Old-plan time of `fraction` into old step `j`.
    fn old_step_time(&self, j: usize, fraction: f64) -> f64 {
        let j1 = (j + 1).min(self.old_t.len() - 1);
        self.old_t[j] + fraction * (self.old_t[j1] - self.old_t[j])
    }

    /// The previous plan's interior samples at the same times of the motion (those
    /// already flown dropped, those of removed obstacles too), kept where `keep`
    /// says (step, part, obstacle) still matters.
    fn interior(
        &self,
        old: &[InteriorSample],
        obstacle_map: &[Option<usize>],
        keep: impl Fn(usize, usize, usize) -> bool,
    ) -> Vec<InteriorSample> {
        let mut out: Vec<InteriorSample> = Vec::new();
        for o in old {
            let Some(obstacle) = obstacle_map.iter().position(|&m| m == Some(o.obstacle)) else {
                continue;
            };
            let Some((step, s)) = self.locate(self.old_step_time(o.step, o.fraction)) else {
                continue;
            };
            if !keep(step, o.part, obstacle) {
                continue;
            }
            // Inside the step, away from the knots (which have blocks of their own).
            let fraction = s.clamp(0.05, 0.95);
            let taken = out.iter().any(|q| {
                q.step == step
                    && q.part == o.part
                    && q.obstacle == obstacle
                    && (q.fraction - fraction).abs() < 0.02
            });
            if !taken {
                out.push(InteriorSample {
                    step,
                    obstacle,
                    part: o.part,
                    fraction,
                });
            }
        }
        out
    }

    /// The previous plan's hull rows on the new steps that hold the old steps' middles.
    fn hull(&self, old: &[HullRow]) -> Vec<HullRow> {
        let mut out: Vec<HullRow> = Vec::new();
        for h in old {
            if let Some((step, _)) = self.locate(self.old_step_time(h.step, 0.5)) {
                let row = HullRow { step, ..*h };
                if !out.contains(&row) {
                    out.push(row);
                }
            }
        }
        out
    }

    /// The multipliers of the new NLP from the old solution: every knot's bound
    /// multipliers and rows from the old knot nearest in time, every collision
    /// block's OBCA variables (written into `x0`) and rows from the old block of
    /// the same (obstacle, part) nearest in time (none for a new obstacle). Returns `(z_l, z_u, λ, the blocks carried over)`.
    #[allow(clippy::type_complexity)]
    fn multipliers(
        &self,
        previous: &Plan,
        old: &Layout,
        new: &Layout,
        obstacle_map: &[Option<usize>],
        x0: &mut [f64],
    ) -> (Vec<f64>, Vec<f64>, Vec<f64>, HashSet<BlockKey>) {
        let n = new.steps;
        let old_n = old.steps;
        let mut z_l = vec![0.0; new.n];
        let mut z_u = vec![0.0; new.n];
        let mut lambda = vec![0.0; new.m()];
        for k in 0..=n {
            let (width, j) = if k < n {
                (13, self.nearest_knot[k].min(old_n - 1))
            } else {
                (9, old_n)
            };
            for c in 0..width {
                z_l[new.knot_start[k] + c] = previous.z_l[old.knot_start[j] + c];
                z_u[new.knot_start[k] + c] = previous.z_u[old.knot_start[j] + c];
            }
        }
        let mut old_rows = HashMap::new();
        for (r, kind) in old.rows.iter().enumerate() {
            if !matches!(kind, RowKind::Dist(_) | RowKind::Rot(..) | RowKind::Norm(_)) {
                old_rows.insert(*kind, r);
            }
        }
        let step = |k: usize| self.nearest_knot[k.min(n - 1)].min(old_n - 1);
        for (r, kind) in new.rows.iter().enumerate() {
            let source = match *kind {
                RowKind::DtChange(k) => RowKind::DtChange(step(k).max(1)),
                RowKind::Dyn(k, c) => RowKind::Dyn(step(k), c),
                RowKind::Hull(k, a, p) => RowKind::Hull(step(k), a, p),
                RowKind::Dist(_) | RowKind::Rot(..) | RowKind::Norm(_) => continue,
                other => other,
            };
            if let Some(&o) = old_rows.get(&source) {
                lambda[r] = previous.lambda[o];
            }
        }
        // Old blocks by (obstacle, part), sorted by their time in the old plan.
        let mut by_pair: HashMap<(usize, usize), Vec<(f64, usize)>> = HashMap::new();
        for (i, b) in old.blocks.iter().enumerate() {
            let t = self.old_step_time(b.knot, b.fraction);
            by_pair
                .entry((b.obstacle, b.part))
                .or_default()
                .push((t, i));
        }
        for v in by_pair.values_mut() {
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        let mut carried = HashSet::new();
        for nb in &new.blocks {
            // A moved obstacle keeps its multipliers too: the active set barely
            // changes with a small move (Clarabel duals for every block at the
            // shifted poses measured no better: maze_2 median 172 vs 148
            // iterations, maze_7 83 vs 100).
            let Some(oj) = obstacle_map[nb.obstacle] else {
                continue;
            };
            let Some(list) = by_pair.get(&(oj, nb.part)) else {
                continue;
            };
            let t = self.new_time(nb.knot, nb.fraction);
            let at = list.partition_point(|e| e.0 < t);
            let mut best: Option<(f64, usize)> = None;
            for e in list[at.saturating_sub(1)..(at + 1).min(list.len())].iter() {
                let d = (e.0 - t).abs();
                if best.is_none_or(|b| d < b.0) {
                    best = Some((d, e.1));
                }
            }
            let Some((_, i)) = best else { continue };
            let ob = old.blocks[i];
            let len = nb.lam_b - nb.lam_o + 6;
            if ob.lam_b - ob.lam_o + 6 != len {
                continue;
            }
            for c in 0..len {
                x0[nb.lam_o + c] = previous.x[ob.lam_o + c];
                z_l[nb.lam_o + c] = previous.z_l[ob.lam_o + c];
                z_u[nb.lam_o + c] = previous.z_u[ob.lam_o + c];
            }
            for r in 0..5 {
                lambda[nb.row + r] = previous.lambda[ob.row + r];
            }
            carried.insert(BlockKey::of(nb));
        }
        (z_l, z_u, lambda, carried)
    }
}

/// A collision block's identity: (knot, fraction bits, obstacle, part).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct BlockKey(usize, u64, usize, usize);

impl BlockKey {
    fn of(b: &CollisionBlock) -> Self {
        BlockKey(b.knot, b.fraction.to_bits(), b.obstacle, b.part)
    }
}

/// A payload position of an update: finite and inside the scene's position box.
fn check_position(scene: &Scene, what: &str, p: [f64; 3]) -> Result<(), SessionError> {
    let l = &scene.limits;
    for j in 0..3 {
        if !p[j].is_finite()
            || p[j] < l.position_min[j] - START_TOLERANCE
            || p[j] > l.position_max[j] + START_TOLERANCE
        {
            return Err(SessionError::InvalidUpdate {
                what: what.into(),
                reason: format!(
                    "component {j} = {} is outside the position box [{}, {}]",
                    p[j], l.position_min[j], l.position_max[j]
                ),
            });
        }
    }
    Ok(())
}

/// Sets the multipliers of the start rows `X[j,0] = start_j` so that the
/// Lagrangian's gradient in the knot-0 state vanishes at `x` (the rows are the
/// identity on those variables, so this is exact), given the other multipliers.
fn fit_start_multipliers(
    nlp: &mut PlanningNlp,
    x: &[f64],
    lambda: &mut [f64],
    z_l: &[f64],
    z_u: &[f64],
) {
    use polyfly_solver::NlpProblem;
    let layout = nlp.layout().clone();
    let start_rows: Vec<(usize, usize)> = layout
        .rows
        .iter()
        .enumerate()
        .filter_map(|(r, k)| match k {
            RowKind::Start(j) => Some((r, *j)),
            _ => None,
        })
        .collect();
    for &(r, _) in &start_rows {
        lambda[r] = 0.0;
    }
    let n = layout.n;
    let mut grad = vec![0.0; n];
    if nlp.prepare(x).is_err() || nlp.eval_grad_f(x, &mut grad).is_err() {
        return;
    }
    let pattern = nlp.jacobian_structure();
    let mut values = vec![0.0; pattern.len()];
    if nlp.eval_jac_g(x, &mut values).is_err() {
        return;
    }
    let first = layout.x(0, 0);
    for (i, v) in values.iter().enumerate() {
        let c = pattern.cols[i];
        if (first..first + 9).contains(&c) {
            grad[c] += v * lambda[pattern.rows[i]];
        }
    }
    for (r, j) in start_rows {
        let c = layout.x(0, j);
        let residual = grad[c] - z_l[c] + z_u[c];
        if residual.is_finite() {
            lambda[r] = -residual;
        }
    }
}

//! `plan_autotrans`: the AutoTrans back end on a PolyFly scene, posed on the
//! PolyFly planner's outputs and judged by its exact clearance report.

use std::time::Instant;

use polyfly_dynamics::{pose_map, zoh_step, GRAVITY};
use polyfly_planner::clearance::clearance_report_with;
use polyfly_planner::guess::{initial_guess as initial_guess_of, GuessOptions};
use polyfly_planner::nlp::{Layout, RobotModel};
use polyfly_planner::plan::{quaternion_wxyz, FeasibilityReport, Plan, PlanStats, PlanStatus};
use polyfly_planner::scene::Scene;
use polyfly_solver::SolveStatus;

use crate::costs::CostParams;
use crate::esdf::Esdf;
use crate::lbfgs::{minimize, LbfgsSettings, LbfgsStatus};
use crate::minco::{basis, tau_of_time, time_of_tau, Minco, COEFFS};
use crate::AutoTransError;

/// AutoTrans's sphere radius of the payload, m.
pub const AUTOTRANS_PAYLOAD_RADIUS: f64 = 0.12;
/// AutoTrans's sphere radius of the quadrotor, m.
pub const AUTOTRANS_QUAD_RADIUS: f64 = 0.18;
/// AutoTrans's cable sample spacing, m.
pub const CABLE_SAMPLE_SPACING: f64 = 0.1;
/// Largest violation of a state or jerk bound (in its units) a successful plan may have.
pub const BOUND_TOLERANCE: f64 = 1e-6;

/// Settings of one AutoTrans run.
#[derive(Clone, Debug, PartialEq)]
pub struct AutoTransOptions {
    /// Safety margin added to every sphere radius, m (AutoTrans 0.2).
    pub safe_margin: f64,
    /// Obstacle inflation of the occupancy grid, m (AutoTrans 0.09 → 1 voxel).
    pub inflation: f64,
    /// ESDF voxel size, m (AutoTrans 0.1).
    pub resolution: f64,
    /// Constraint samples per piece `K` (AutoTrans 32; trapezoid rule on K + 1 nodes).
    pub samples_per_piece: usize,
    /// Time weight `ρ_T` of `ρ_T Σ T_i` (AutoTrans 500).
    pub time_weight: f64,
    /// Weight of the control effort `∫‖x⁽⁴⁾‖²` (AutoTrans 1).
    pub energy_weight: f64,
    /// Obstacle weight (AutoTrans 55 000).
    pub obstacle_weight: f64,
    /// Speed / acceleration / jerk / position-box weight (AutoTrans 400).
    pub feasibility_weight: f64,
    /// Thrust / tilt weight (AutoTrans 400).
    pub quad_weight: f64,
    /// The optimiser targets this fraction of the scene's speed, acceleration
    /// and jerk limits (the penalties are soft, the judge's bounds are not).
    pub limit_fraction: f64,
    /// Largest tilt, rad (AutoTrans 60°).
    pub tilt_max: f64,
    /// Arc length per MINCO piece of the initial guess, m.
    pub piece_length: f64,
    /// Speed of the initial guess, as a fraction of the speed limit.
    pub guess_speed_fraction: f64,
    /// L-BFGS settings.
    pub lbfgs: LbfgsSettings,
    /// Step of the piecewise-constant-jerk trajectory the MINCO is posed as, s.
    pub knot_dt: f64,
    /// Sub-samples per step of the clearance report.
    pub clearance_samples: usize,
}

impl AutoTransOptions {
    /// AutoTrans's published margins: 0.2 m safety margin, 1-voxel inflation.
    pub fn published() -> Self {
        AutoTransOptions {
            safe_margin: 0.2,
            inflation: 0.09,
            resolution: 0.1,
            samples_per_piece: 32,
            time_weight: 500.0,
            energy_weight: 1.0,
            obstacle_weight: 55_000.0,
            feasibility_weight: 400.0,
            quad_weight: 400.0,
            limit_fraction: 0.95,
            tilt_max: 60f64.to_radians(),
            piece_length: 0.3,
            guess_speed_fraction: 0.5,
            lbfgs: LbfgsSettings::default(),
            knot_dt: 0.02,
            clearance_samples: 4,
        }
    }
    /// The reduced margins of the comparison: 0.05 m safety margin, no inflation.
    pub fn reduced() -> Self {
        AutoTransOptions {
            safe_margin: 0.05,
            inflation: 0.0,
            ..Self::published()
        }
    }
}

impl Default for AutoTransOptions {
    fn default() -> Self {
        Self::published()
    }
}

/// How the AutoTrans plan was judged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AutoTransVerdict {
    /// Collision-free (certified), within every bound, at the goal.
    Success,
    /// The exact clearance report finds (or cannot exclude) a collision.
    Collides,
    /// A state or jerk bound is exceeded (and no collision).
    BoundsViolated,
}

impl AutoTransVerdict {
    /// The JSON spelling (`success`, `collides`, `bounds_violated`).
    pub fn as_str(self) -> &'static str {
        match self {
            AutoTransVerdict::Success => "success",
            AutoTransVerdict::Collides => "collides",
            AutoTransVerdict::BoundsViolated => "bounds_violated",
        }
    }
}

/// What the AutoTrans run measured beyond the [`Plan`].
#[derive(Clone, Debug, PartialEq)]
pub struct AutoTransReport {
    /// The verdict of the judge.
    pub verdict: AutoTransVerdict,
    /// Why L-BFGS stopped.
    pub lbfgs_status: LbfgsStatus,
    /// L-BFGS iterations.
    pub iterations: usize,
    /// Cost evaluations.
    pub evaluations: usize,
    /// MINCO pieces.
    pub pieces: usize,
    /// `astar` or `straight_line` (A* found no path).
    pub guess: &'static str,
    /// Wall time of the ESDF, s.
    pub esdf_time_s: f64,
    /// Wall time of the initial guess (A*), s.
    pub guess_time_s: f64,
    /// Wall time of L-BFGS, s.
    pub optimize_time_s: f64,
    /// Wall time of the clearance report and bound checks, s.
    pub judge_time_s: f64,
    /// Largest distance between the MINCO and the piecewise-constant-jerk
    /// trajectory it was posed as, at the step midpoints, m.
    pub posing_deviation_m: f64,
    /// AutoTrans's own post-check: the smallest ESDF distance of a sphere
    /// centre less its bare radius (no margin) over the posed knots, m; it
    /// passes when ≥ 0. Reported only: the judge decides the status.
    pub own_check_m: f64,
    /// Safety margin used, m.
    pub safe_margin: f64,
    /// Inflation used, m.
    pub inflation: f64,
    /// Sphere radii used (payload, cable, quadrotor), m.
    pub radii: [f64; 3],
}

/// The cost of AutoTrans on the MINCO variables `x = [q (3(M−1)), τ (M)]`.
#[derive(Clone, Debug)]
pub struct Objective {
    /// Head state `[p, v, a, j]`.
    pub head: [[f64; 3]; 4],
    /// Tail state `[p, v, a, j]`.
    pub tail: [[f64; 3]; 4],
    /// Pieces `M`.
    pub pieces: usize,
    /// Samples per piece `K`.
    pub samples: usize,
    /// Penalty parameters.
    pub params: CostParams,
    /// The distance field.
    pub esdf: Esdf,
    /// Time weight.
    pub time_weight: f64,
    /// Control-effort weight.
    pub energy_weight: f64,
}

impl Objective {
    /// Number of variables, `3(M − 1) + M` (0 without pieces).
    pub fn dimension(&self) -> usize {
        (4 * self.pieces).saturating_sub(3)
    }

    /// Splits `x` into the inner waypoints and the durations (empty if `x`
    /// does not have [`Objective::dimension`] entries).
    pub fn decode(&self, x: &[f64]) -> (Vec<[f64; 3]>, Vec<f64>) {
        let m = self.pieces;
        if m == 0 || x.len() != self.dimension() {
            return (Vec::new(), Vec::new());
        }
        let q = (0..m - 1)
            .map(|i| [x[3 * i], x[3 * i + 1], x[3 * i + 2]])
            .collect();
        let t = (0..m).map(|i| time_of_tau(x[3 * (m - 1) + i]).0).collect();
        (q, t)
    }

    /// The variables of given waypoints and durations.
    pub fn encode(q: &[[f64; 3]], t: &[f64]) -> Vec<f64> {
        let mut x: Vec<f64> = q.iter().flatten().copied().collect();
        x.extend(t.iter().map(|&t| tau_of_time(t)));
        x
    }

    /// The MINCO of `x`.
    pub fn minco(&self, x: &[f64]) -> Result<Minco, crate::minco::MincoError> {
        if self.pieces == 0 || x.len() != self.dimension() {
            return Err(crate::minco::MincoError::BadSize {
                durations: self.pieces,
                waypoints: x.len(),
            });
        }
        let (q, t) = self.decode(x);
        Minco::new(self.head, self.tail, &q, &t)
    }

    /// The cost at `x`, its gradient written into `g` (`+∞` if `x` or `g`
    /// has the wrong length, the MINCO cannot be built or a value is not finite).
    pub fn cost_and_gradient(&self, x: &[f64], g: &mut [f64]) -> f64 {
        let m = self.pieces;
        g.iter_mut().for_each(|v| *v = 0.0);
        if g.len() != x.len() {
            return f64::INFINITY;
        }
        let Ok(minco) = self.minco(x) else {
            return f64::INFINITY;
        };
        let mut grad_c = vec![[0.0; 3]; COEFFS * m];
        let mut grad_t = vec![0.0; m];
        let mut cost = 0.0;
        if self.energy_weight != 0.0 {
            let mut gc = vec![[0.0; 3]; COEFFS * m];
            let mut gt = vec![0.0; m];
            cost += self.energy_weight * minco.energy(&mut gc, &mut gt);
            for (a, b) in grad_c.iter_mut().zip(&gc) {
                for d in 0..3 {
                    a[d] += self.energy_weight * b[d];
                }
            }
            for (a, b) in grad_t.iter_mut().zip(&gt) {
                *a += self.energy_weight * b;
            }
        }
        let durations = minco.durations().to_vec();
        cost += self.time_weight * durations.iter().sum::<f64>();
        grad_t.iter_mut().for_each(|v| *v += self.time_weight);
        let k = self.samples.max(1);
        let p = &self.params;
        let active = [
            p.w_obstacle != 0.0,
            p.w_feasibility != 0.0,
            p.w_quad != 0.0,
            p.w_box != 0.0,
        ];
        for i in 0..m {
            let ti = durations[i];
            let c = minco.piece_coeffs(i);
            for j in 0..=k {
                let t = ti * j as f64 / k as f64;
                let w = if j == 0 || j == k { 0.5 } else { 1.0 };
                let betas: [[f64; COEFFS]; 6] = std::array::from_fn(|d| basis(d, t));
                let sigma: [[f64; 3]; 6] = std::array::from_fn(|d| {
                    let mut s = [0.0; 3];
                    for kk in d..COEFFS {
                        for a in 0..3 {
                            s[a] += betas[d][kk] * c[kk][a];
                        }
                    }
                    s
                });
                let mut phi = 0.0;
                let mut gs = [[0.0; 3]; 5];
                if active[0] {
                    let (v, gp, ga) = p.obstacle(&self.esdf, &sigma[0], &sigma[2]);
                    phi += p.w_obstacle * v;
                    for a in 0..3 {
                        gs[0][a] += p.w_obstacle * gp[a];
                        gs[2][a] += p.w_obstacle * ga[a];
                    }
                }
                if active[1] {
                    let (v, gf) = p.feasibility(&sigma[1], &sigma[2], &sigma[3]);
                    phi += p.w_feasibility * v;
                    for d in 0..3 {
                        for a in 0..3 {
                            gs[d + 1][a] += p.w_feasibility * gf[d][a];
                        }
                    }
                }
                if active[3] {
                    let (v, gb) = p.position_box(&sigma[0]);
                    phi += p.w_box * v;
                    for a in 0..3 {
                        gs[0][a] += p.w_box * gb[a];
                    }
                }
                if active[2] {
                    let (v, gd) = p.dynamics(&sigma[2], &sigma[3], &sigma[4]);
                    phi += p.w_quad * v;
                    for d in 0..3 {
                        for a in 0..3 {
                            gs[d + 2][a] += p.w_quad * gd[d][a];
                        }
                    }
                }
                if phi == 0.0 && gs.iter().flatten().all(|v| *v == 0.0) {
                    continue;
                }
                let scale = w * ti / k as f64;
                cost += scale * phi;
                for d in 0..5 {
                    for kk in d..COEFFS {
                        for a in 0..3 {
                            grad_c[COEFFS * i + kk][a] += scale * betas[d][kk] * gs[d][a];
                        }
                    }
                }
                let mut moving = 0.0;
                for d in 0..5 {
                    for a in 0..3 {
                        moving += gs[d][a] * sigma[d + 1][a];
                    }
                }
                grad_t[i] += w * phi / k as f64 + scale * (j as f64 / k as f64) * moving;
            }
        }
        let mut grad_q = vec![[0.0; 3]; m - 1];
        minco.propagate(&grad_c, &mut grad_t, &mut grad_q);
        for (i, gq) in grad_q.iter().enumerate() {
            g[3 * i..3 * i + 3].copy_from_slice(gq);
        }
        for i in 0..m {
            let tau = x[3 * (m - 1) + i];
            g[3 * (m - 1) + i] = grad_t[i] * time_of_tau(tau).1;
        }
        if !cost.is_finite() || !g.iter().all(|v| v.is_finite()) {
            return f64::INFINITY;
        }
        cost
    }
}

/// The smallest `d(centre) − r` (bare radius) over the spheres at `(p, a)`.
fn sphere_clearance(esdf: &Esdf, params: &CostParams, p: &[f64; 3], a: &[f64; 3]) -> f64 {
    let (n, _) = crate::costs::up_direction(a, params.gravity);
    params
        .spheres()
        .iter()
        .map(|&(s, r, _)| {
            let c = [p[0] + s * n[0], p[1] + s * n[1], p[2] + s * n[2]];
            esdf.distance_gradient(&c).0 - (r - params.margin)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Whether the speed, acceleration and jerk of `mc` stay within the limits of
/// `params` at `k` samples per piece.
fn within_limits(mc: &Minco, params: &CostParams, k: usize) -> bool {
    let k = k.max(1);
    (0..mc.pieces()).all(|i| {
        let t = mc.durations()[i];
        (0..=k).all(|j| {
            let tj = t * j as f64 / k as f64;
            norm(&mc.piece_derivative(i, 1, tj)) <= params.v_max
                && norm(&mc.piece_derivative(i, 2, tj)) <= params.a_max
                && norm(&mc.piece_derivative(i, 3, tj)) <= params.j_max
        })
    })
}

fn norm(a: &[f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn circumradius(h: &[f64; 3]) -> f64 {
    norm(h)
}

/// The penalty parameters of a scene under `opts`: AutoTrans's radii, grown
/// to enclose the scene's boxes where those are larger.
pub fn cost_params(scene: &Scene, opts: &AutoTransOptions) -> CostParams {
    let r = &scene.robot;
    let params = r.params();
    let r_payload = AUTOTRANS_PAYLOAD_RADIUS.max(circumradius(&r.payload_half_extents));
    let r_quad = AUTOTRANS_QUAD_RADIUS.max(circumradius(&r.quad_half_extents));
    let r_cable = r_payload.min(r_quad);
    let quad_offset = params.quad_center_offset();
    let mut cable_offsets = Vec::new();
    let mut s = r_payload;
    while s <= quad_offset - r_quad + 1e-12 {
        cable_offsets.push(s);
        s += CABLE_SAMPLE_SPACING;
    }
    let min3 = |v: &[f64; 3]| v[0].min(v[1]).min(v[2]);
    CostParams {
        w_obstacle: opts.obstacle_weight,
        w_feasibility: opts.feasibility_weight,
        w_quad: opts.quad_weight,
        w_box: opts.obstacle_weight,
        mu_obstacle: 0.05,
        mu_feasibility: 0.01,
        v_max: opts.limit_fraction * min3(&scene.limits.velocity),
        a_max: opts.limit_fraction * min3(&scene.limits.acceleration),
        j_max: opts.limit_fraction * min3(&scene.limits.jerk),
        position_min: scene.limits.position_min,
        position_max: scene.limits.position_max,
        thrust_range: [4.0 * params.rotor_thrust_min, 4.0 * params.rotor_thrust_max],
        tilt_max: opts.tilt_max,
        r_payload,
        r_quad,
        r_cable,
        margin: opts.safe_margin,
        cable_offsets,
        quad_offset,
        quad_mass: params.quad_mass,
        payload_mass: params.payload_mass,
        cable_length: params.cable_length,
        gravity: GRAVITY,
    }
}

/// The distance field of a scene under `opts`, on its position box grown by
/// the robot's height above the payload (plus 1 m).
pub fn scene_esdf(scene: &Scene, opts: &AutoTransOptions) -> Result<Esdf, AutoTransError> {
    let pad = scene.robot.params().quad_center_offset() + 1.0;
    // A world-fixed grid: voxel centres at integer multiples of the resolution.
    let res = opts.resolution;
    let lo = scene
        .limits
        .position_min
        .map(|v| ((v - pad) / res).floor() * res);
    let hi = scene
        .limits
        .position_max
        .map(|v| ((v + pad) / res).ceil() * res);
    Esdf::new(&scene.obstacles, lo, hi, opts.resolution, opts.inflation).ok_or(AutoTransError::Esdf)
}

fn validate(opts: &AutoTransOptions) -> Result<(), AutoTransError> {
    let pos = |name: &'static str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(AutoTransError::InvalidOption {
                option: name,
                value: v,
            })
        }
    };
    let nonneg = |name: &'static str, v: f64| {
        if v.is_finite() && v >= 0.0 {
            Ok(())
        } else {
            Err(AutoTransError::InvalidOption {
                option: name,
                value: v,
            })
        }
    };
    nonneg("safe_margin", opts.safe_margin)?;
    nonneg("inflation", opts.inflation)?;
    pos("resolution", opts.resolution)?;
    pos("knot_dt", opts.knot_dt)?;
    pos("piece_length", opts.piece_length)?;
    pos("guess_speed_fraction", opts.guess_speed_fraction)?;
    pos("limit_fraction", opts.limit_fraction)?;
    for (n, v) in [
        ("time_weight", opts.time_weight),
        ("energy_weight", opts.energy_weight),
        ("obstacle_weight", opts.obstacle_weight),
        ("feasibility_weight", opts.feasibility_weight),
        ("quad_weight", opts.quad_weight),
    ] {
        nonneg(n, v)?;
    }
    if opts.samples_per_piece == 0 {
        return Err(AutoTransError::InvalidOption {
            option: "samples_per_piece",
            value: 0.0,
        });
    }
    Ok(())
}

/// The initial waypoints (start, inner points, goal) and durations from the
/// A* path (or the straight line when A* finds none).
fn initial_guess(
    scene: &Scene,
    opts: &AutoTransOptions,
    v_max: f64,
) -> (Vec<[f64; 3]>, Vec<f64>, &'static str) {
    let (mut path, kind) = match initial_guess_of(scene, &GuessOptions::default()) {
        Ok(g) => (g.positions, "astar"),
        Err(_) => (Vec::new(), "straight_line"),
    };
    if path.first() != Some(&scene.start) {
        path.insert(0, scene.start);
    }
    if path.last() != Some(&scene.goal.position) {
        path.push(scene.goal.position);
    }
    let mut arc = vec![0.0];
    for w in path.windows(2) {
        let d = norm(&[w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]]);
        arc.push(arc.last().copied().unwrap_or(0.0) + d);
    }
    let total = arc.last().copied().unwrap_or(0.0);
    let m = ((total / opts.piece_length).ceil() as usize).max(2);
    let at = |s: f64| -> [f64; 3] {
        let i = arc.partition_point(|&a| a <= s).clamp(1, path.len() - 1);
        let (a0, a1) = (arc[i - 1], arc[i]);
        let f = if a1 > a0 { (s - a0) / (a1 - a0) } else { 0.0 };
        std::array::from_fn(|d| path[i - 1][d] + f * (path[i][d] - path[i - 1][d]))
    };
    let points: Vec<[f64; 3]> = (0..=m).map(|i| at(total * i as f64 / m as f64)).collect();
    let speed = opts.guess_speed_fraction * v_max;
    let seg = (total / m as f64).max(0.05);
    let durations = vec![seg / speed.max(1e-3); m];
    (points, durations, kind)
}

/// Plans `scene` with AutoTrans's back end under `opts`, poses the result as
/// a piecewise-constant-jerk [`Plan`] (steps of `opts.knot_dt`), and judges it
/// with the exact clearance report (true boxes) and the scene's bounds: the
/// plan's status is `solved` (L-BFGS converged) or `acceptable` (it stopped
/// otherwise) only if the judge finds no collision, no bound exceeded and the
/// goal reached; otherwise `infeasible`, with the reason in the report.
pub fn plan_autotrans(
    scene: &Scene,
    opts: &AutoTransOptions,
) -> Result<(Plan, AutoTransReport), AutoTransError> {
    let t0 = Instant::now();
    validate(opts)?;
    let te = Instant::now();
    let esdf = scene_esdf(scene, opts)?;
    let esdf_time_s = te.elapsed().as_secs_f64();
    let params = cost_params(scene, opts);
    let tg = Instant::now();
    let (points, durations, guess_kind) = initial_guess(scene, opts, params.v_max);
    let guess_time_s = tg.elapsed().as_secs_f64();
    let sm = scene.start_motion;
    let head = [
        scene.start,
        [sm[0], sm[1], sm[2]],
        [sm[3], sm[4], sm[5]],
        [0.0; 3],
    ];
    let tail = [scene.goal.position, [0.0; 3], [0.0; 3], [0.0; 3]];
    let m = durations.len();
    let objective = Objective {
        head,
        tail,
        pieces: m,
        samples: opts.samples_per_piece,
        params: params.clone(),
        esdf,
        time_weight: opts.time_weight,
        energy_weight: opts.energy_weight,
    };
    // As AutoTrans's global reference: slow the guess down by 1.5 until its
    // speed, acceleration and jerk are within the limits (at most 10 times).
    let mut durations = durations;
    for _ in 0..10 {
        let Ok(mc) = Minco::new(head, tail, &points[1..m], &durations) else {
            break;
        };
        if within_limits(&mc, &params, opts.samples_per_piece) {
            break;
        }
        durations.iter_mut().for_each(|t| *t *= 1.5);
    }
    let initial = Minco::new(head, tail, &points[1..m], &durations).ok();
    let mut x = Objective::encode(&points[1..m], &durations);
    let to = Instant::now();
    let mut eval_time = 0.0;
    let result = minimize(&mut x, &opts.lbfgs, |x, g| {
        let t = Instant::now();
        let f = objective.cost_and_gradient(x, g);
        eval_time += t.elapsed().as_secs_f64();
        f
    });
    let optimize_time_s = to.elapsed().as_secs_f64();
    let mut g = vec![0.0; x.len()];
    let final_cost = objective.cost_and_gradient(&x, &mut g);
    let minco = objective.minco(&x).map_err(AutoTransError::Minco)?;
    // Pose it as a piecewise-constant-jerk trajectory.
    let tj = Instant::now();
    let total = minco.total_duration();
    let n = ((total / opts.knot_dt).ceil() as usize).max(2);
    if n > 1_000_000 {
        return Err(AutoTransError::TooLong { duration_s: total });
    }
    let dt = total / n as f64;
    let times: Vec<f64> = (0..=n).map(|k| (k as f64 * dt).min(total)).collect();
    let pos: Vec<[f64; 3]> = times.iter().map(|&t| minco.derivative_at(0, t)).collect();
    let vel: Vec<[f64; 3]> = times.iter().map(|&t| minco.derivative_at(1, t)).collect();
    let acc: Vec<[f64; 3]> = times.iter().map(|&t| minco.derivative_at(2, t)).collect();
    let jerk: Vec<[f64; 3]> = (0..n)
        .map(|k| std::array::from_fn(|d| (acc[k + 1][d] - acc[k][d]) / dt))
        .collect();
    let dts = vec![dt; n];
    let state = |k: usize| -> [f64; 9] {
        let (p, v, a) = (pos[k], vel[k], acc[k]);
        [p[0], p[1], p[2], v[0], v[1], v[2], a[0], a[1], a[2]]
    };
    let mut posing_deviation_m: f64 = 0.0;
    for k in 0..n {
        let mid = zoh_step(&state(k), &jerk[k], 0.5 * dt);
        let exact = minco.derivative_at(0, times[k] + 0.5 * dt);
        posing_deviation_m = posing_deviation_m.max(norm(&[
            mid[0] - exact[0],
            mid[1] - exact[1],
            mid[2] - exact[2],
        ]));
    }
    let clearance = clearance_report_with(
        scene,
        &pos,
        &vel,
        &acc,
        &jerk,
        &dts,
        opts.clearance_samples,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    );
    let feasibility = feasibility(scene, &pos, &vel, &acc, &jerk, &dts);
    // AutoTrans's own post-check: every sphere's centre at least its bare
    // radius from the obstacles on the (inflated) ESDF, at the posed knots.
    let own_check_m = pos
        .iter()
        .zip(&acc)
        .map(|(p, a)| sphere_clearance(&objective.esdf, &params, p, a))
        .fold(f64::INFINITY, f64::min);
    let judge_time_s = tj.elapsed().as_secs_f64();
    let bounds_ok = feasibility.bound_violation <= BOUND_TOLERANCE
        && feasibility.continuous_bound_violation <= BOUND_TOLERANCE
        && feasibility.goal_excess <= BOUND_TOLERANCE
        && feasibility.start_error <= BOUND_TOLERANCE;
    let verdict = if !clearance.collision_free() {
        AutoTransVerdict::Collides
    } else if !bounds_ok {
        AutoTransVerdict::BoundsViolated
    } else {
        AutoTransVerdict::Success
    };
    let (status, solver_status) = match (verdict, result.status) {
        (AutoTransVerdict::Success, LbfgsStatus::Converged) => {
            (PlanStatus::Solved, SolveStatus::Solved)
        }
        (AutoTransVerdict::Success, LbfgsStatus::MaxIterations) => {
            (PlanStatus::Acceptable, SolveStatus::MaxIterations)
        }
        (AutoTransVerdict::Success, _) => {
            (PlanStatus::Acceptable, SolveStatus::SearchDirectionTooSmall)
        }
        _ => (PlanStatus::Infeasible, SolveStatus::LocalInfeasibility),
    };
    let offset = scene.robot.params().quad_center_offset();
    let maps: Vec<_> = acc.iter().map(|a| pose_map(a, GRAVITY)).collect();
    let path_length_m = pos
        .windows(2)
        .map(|w| norm(&[w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]]))
        .sum();
    let stats = PlanStats {
        solver_status,
        iterations: result.iterations,
        total_time_s: t0.elapsed().as_secs_f64(),
        guess_time_s,
        warm_start_time_s: 0.0,
        solve_time_s: optimize_time_s,
        safety_rounds: 1,
        interior_blocks: 0,
        hull_rows: 0,
        function_eval_time_s: eval_time,
        factorizations: None,
        linear_algebra_time_s: None,
        n_variables: x.len(),
        n_constraints: 0,
        constraint_violation: feasibility.bound_violation,
        dual_infeasibility: g.iter().fold(0.0f64, |a, v| a.max(v.abs())),
    };
    let plan = Plan {
        scene: scene.name.clone(),
        model: RobotModel::PolyFly,
        status,
        dt: dts,
        t: times,
        cable_direction: maps.iter().map(|p| p.q).collect(),
        quad_position: pos
            .iter()
            .zip(&maps)
            .map(|(p, mp)| std::array::from_fn(|d| p[d] - offset * mp.q[d]))
            .collect(),
        quad_attitude_wxyz: maps.iter().map(|mp| quaternion_wxyz(&mp.quad)).collect(),
        duration_s: total,
        path_length_m,
        objective: final_cost,
        stats,
        warm_start: None,
        safety: scene.planner.safety,
        margin_m: scene.planner.margin,
        clearance,
        feasibility,
        guess_positions: match &initial {
            // The initial MINCO at the same fractions of its duration as the knots.
            Some(mc) => (0..=n)
                .map(|k| mc.derivative_at(0, mc.total_duration() * k as f64 / n as f64))
                .collect(),
            None => vec![scene.start; n + 1],
        },
        x: x.clone(),
        lambda: Vec::new(),
        z_l: Vec::new(),
        z_u: Vec::new(),
        interior: Vec::new(),
        hull: Vec::new(),
        layout: Layout {
            steps: n,
            knot_start: (0..=n).map(|k| 13 * k).collect(),
            blocks: Vec::new(),
            knot_blocks: vec![0..0; n],
            rows: Vec::new(),
            n: 13 * n + 9,
        },
        history: None,
        payload_position: pos,
        payload_velocity: vel,
        payload_acceleration: acc,
        jerk,
    };
    let report = AutoTransReport {
        verdict,
        lbfgs_status: result.status,
        iterations: result.iterations,
        evaluations: result.evaluations,
        pieces: m,
        guess: guess_kind,
        esdf_time_s,
        guess_time_s,
        optimize_time_s,
        judge_time_s,
        posing_deviation_m,
        own_check_m,
        safe_margin: opts.safe_margin,
        inflation: opts.inflation,
        radii: [params.r_payload, params.r_cable, params.r_quad],
    };
    let mut plan = plan;
    plan.stats.total_time_s = t0.elapsed().as_secs_f64();
    Ok((plan, report))
}

/// The bound checks of a piecewise-constant-jerk trajectory against the
/// scene: state box and jerk bound at the knots, start and goal, and the
/// position and velocity box between the knots (exact extrema of the cubic
/// and quadratic of each step).
pub fn feasibility(
    scene: &Scene,
    pos: &[[f64; 3]],
    vel: &[[f64; 3]],
    acc: &[[f64; 3]],
    jerk: &[[f64; 3]],
    dts: &[f64],
) -> FeasibilityReport {
    let l = &scene.limits;
    let over = |v: f64, lo: f64, hi: f64| (lo - v).max(v - hi).max(0.0);
    let n = dts.len();
    let state = |k: usize| -> [f64; 9] {
        let (p, v, a) = (pos[k], vel[k], acc[k]);
        [p[0], p[1], p[2], v[0], v[1], v[2], a[0], a[1], a[2]]
    };
    let (mut defect, mut bound, mut cont): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let end = zoh_step(&state(k), &jerk[k], dts[k]);
        let next = state(k + 1);
        for i in 0..9 {
            defect = defect.max((end[i] - next[i]).abs());
        }
        for j in 0..3 {
            bound = bound.max(over(jerk[k][j], -l.jerk[j], l.jerk[j]));
            let (v, a, u) = (vel[k][j], acc[k][j], jerk[k][j]);
            let mut times = Vec::with_capacity(3);
            if u != 0.0 {
                times.push(-a / u);
                let disc = a * a - 2.0 * u * v;
                if disc >= 0.0 {
                    times.push((-a + disc.sqrt()) / u);
                    times.push((-a - disc.sqrt()) / u);
                }
            } else if a != 0.0 {
                times.push(-v / a);
            }
            for tau in times.into_iter().filter(|t| *t > 0.0 && *t < dts[k]) {
                let s = zoh_step(&state(k), &jerk[k], tau);
                cont = cont
                    .max(over(s[j], l.position_min[j], l.position_max[j]))
                    .max(over(s[3 + j], -l.velocity[j], l.velocity[j]));
            }
        }
    }
    for k in 0..=n {
        for j in 0..3 {
            bound = bound
                .max(over(pos[k][j], l.position_min[j], l.position_max[j]))
                .max(over(vel[k][j], -l.velocity[j], l.velocity[j]))
                .max(over(acc[k][j], -l.acceleration[j], l.acceleration[j]));
        }
    }
    let sm = scene.start_motion;
    let mut start: f64 = 0.0;
    for j in 0..3 {
        start = start
            .max((pos[0][j] - scene.start[j]).abs())
            .max((vel[0][j] - sm[j]).abs())
            .max((acc[0][j] - sm[3 + j]).abs());
    }
    let mut goal: f64 = 0.0;
    for j in 0..3 {
        goal = goal
            .max((pos[n][j] - scene.goal.position[j]).abs() - scene.goal.tolerance)
            .max(vel[n][j].abs())
            .max(acc[n][j].abs() - scene.goal.tolerance);
    }
    FeasibilityReport {
        dynamics_defect: defect,
        bound_violation: bound,
        start_error: start,
        goal_excess: goal.max(0.0),
        dt_change_violation: 0.0,
        continuous_bound_violation: cont,
    }
}

//! The exact clearance report of a trajectory: the smallest signed distance of
//! every true robot part (payload, cable, quadrotor box turned by the attitude)
//! to every obstacle, at the knots and over the continuous motion between them.
//!
//! Between knots the jerk is constant, so the state at time `τ` into step `k` is
//! the exact polynomial `p + vτ + aτ²/2 + uτ³/6`, `a + uτ`. Each step is sampled
//! at `S` sub-steps; a cheap lower bound of the distance (gaps along the face
//! normals of both bodies) prunes the samples, the exact signed distance of the
//! geometry crate (certified GJK, or Clarabel for contact; penetration depth when overlapping) is taken at
//! the others in order of their bound, and a golden-section search refines the
//! smallest one. That gives the sampled minimum, an upper bound of the true one.
//!
//! # The certificate
//!
//! [`ClearanceReport::certified_m`] is a proven **lower** bound of the smallest
//! signed distance over the whole motion. For a unit direction `w` and any time
//! `τ`, `gap(w, τ) = min_{y ∈ body(τ)} w·y − max_{z ∈ obstacle} w·z` never
//! exceeds the signed distance (separated or overlapping, for convex sets the
//! signed distance is the largest such gap over `w`). For a time interval `T`
//! the body pose is enclosed by running the same generic quasi-static map
//! ([`BodyPart::pose_exact`]) on outward-rounded intervals ([`Interval`]) of the
//! exact ZOH motion (centred at the interval's midpoint), which encloses
//! `w·t(τ) − Σ_j h_j |w·R_j(τ)|` for every `τ ∈ T`; its lower end minus
//! `max_v w·v` over the obstacle's vertices (less a 10⁻⁹ m round-off guard) bounds
//! the distance on all of `T`. `w` is the exact separating direction at the
//! midpoint of the interval (from the exact signed distance). Intervals whose
//! bound is far above the smallest sampled distance are accepted as they are; the
//! others are bisected (up to [`CERTIFICATE_DEPTH`] times) until the bound is
//! within [`CERTIFICATE_TOLERANCE`] of the sampled minimum. Pairs whose swept
//! bounding boxes stay far apart are bounded by the box gap alone.

use polyfly_dynamics::{true_parts, zoh_step, BodyPart, GRAVITY};
use polyfly_geometry::{body_box, polytope_signed_distance, Polytope, RigidTransform};
use polyfly_solver::ad::{Interval, Scalar};
use rayon::prelude::*;

use crate::scene::Scene;

/// How close (m) the certificate is driven to the sampled minimum where it matters.
pub const CERTIFICATE_TOLERANCE: f64 = 4e-4;
/// Largest number of bisections of a step for the certificate.
pub const CERTIFICATE_DEPTH: usize = 14;
/// Subtracted from every interval bound for the round-off of the `f64` parts
/// (the midpoint state, the obstacle support), m.
pub const ROUND_OFF_GUARD: f64 = 1e-9;

/// The clearance of one (part, obstacle) pair.
#[derive(Clone, Debug, PartialEq)]
pub struct PairClearance {
    /// Robot part name (`payload`, `cable`, `quad`).
    pub part: String,
    /// Obstacle name.
    pub obstacle: String,
    /// Smallest exact signed distance at the knots, m.
    pub knots_m: f64,
    /// The knot where it occurs.
    pub knot: usize,
    /// Smallest exact signed distance over the continuous trajectory, m.
    pub continuous_m: f64,
    /// Time of flight where it occurs, s.
    pub time_s: f64,
    /// A proven lower bound of the signed distance over the whole motion, m
    /// (tight to [`CERTIFICATE_TOLERANCE`] for the pairs that come closest).
    pub certified_m: f64,
}

/// A step where the exact distance of one pair, at the points the certificate
/// examined, falls below a threshold: where, and by how much.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepDip {
    /// Step index `k`.
    pub step: usize,
    /// Part index (true parts: payload, cable, quad).
    pub part: usize,
    /// Obstacle index (scene order).
    pub obstacle: usize,
    /// `τ / dt_k` of the smallest exact distance met in the step, in `(0, 1)`.
    pub fraction: f64,
    /// That exact signed distance, m.
    pub distance_m: f64,
    /// The certified lower bound on the step, m.
    pub certified_m: f64,
}

/// Exact clearances of a trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct ClearanceReport {
    /// Every (part, obstacle) pair, parts outer, obstacles inner.
    pub pairs: Vec<PairClearance>,
    /// Smallest over the pairs at the knots, m (`+∞` without obstacles).
    pub min_knots_m: f64,
    /// Smallest over the pairs over the continuous trajectory, m.
    pub min_continuous_m: f64,
    /// Sub-samples per step before refinement.
    pub samples_per_step: usize,
    /// Exact distance solves that failed (their lower bound was used instead).
    pub failures: usize,
    /// The certificate: a proven lower bound of the smallest signed distance of
    /// any part to any obstacle over the whole motion, m (`+∞` without obstacles).
    pub certified_m: f64,
    /// The steps where an exact distance below the `list_below` threshold of
    /// [`clearance_report_with`] was met (one per step, part and obstacle).
    pub dips: Vec<StepDip>,
}

impl ClearanceReport {
    /// Decided by the certificate: `certified_m > 0`.
    pub fn collision_free(&self) -> bool {
        self.certified_m > 0.0
    }
}

/// Knot-wise trajectory data the report is computed from.
struct Motion<'a> {
    p: &'a [[f64; 3]],
    v: &'a [[f64; 3]],
    a: &'a [[f64; 3]],
    u: &'a [[f64; 3]],
    dt: &'a [f64],
}

impl Motion<'_> {
    /// Position and acceleration at `τ ∈ [0, dt_k]` into step `k` (or at knot N for k = N).
    fn at(&self, k: usize, tau: f64) -> ([f64; 3], [f64; 3]) {
        if k >= self.dt.len() {
            return (self.p[k], self.a[k]);
        }
        let (p, v, a) = (self.p[k], self.v[k], self.a[k]);
        let start = [p[0], p[1], p[2], v[0], v[1], v[2], a[0], a[1], a[2]];
        let s = zoh_step(&start, &self.u[k], tau);
        ([s[0], s[1], s[2]], [s[6], s[7], s[8]])
    }
}

/// One (part, obstacle) pair with its cached geometry.
struct Pair<'a> {
    part: &'a BodyPart,
    body: Option<Polytope>,
    obstacle: Option<Polytope>,
    corners: [[f64; 3]; 8],
}

impl Pair<'_> {
    fn pose(&self, p: [f64; 3], a: [f64; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
        let pose = self.part.pose_exact(&p, &a, GRAVITY);
        (pose.translation, pose.rotation)
    }

    /// A lower bound of the signed distance: the largest gap along the face normals
    /// of the obstacle and of the body (exact for face-face configurations).
    fn lower_bound(&self, t: [f64; 3], r: &[[f64; 3]; 3]) -> f64 {
        let Some(obs) = &self.obstacle else {
            return f64::INFINITY;
        };
        let verts: [[f64; 3]; 8] = std::array::from_fn(|i| {
            let c = self.corners[i];
            std::array::from_fn(|d| t[d] + r[d][0] * c[0] + r[d][1] * c[1] + r[d][2] * c[2])
        });
        let mut best = f64::NEG_INFINITY;
        for (n, b) in obs.normals().iter().zip(obs.offsets()) {
            let gap = verts
                .iter()
                .map(|v| n[0] * v[0] + n[1] * v[1] + n[2] * v[2])
                .fold(f64::INFINITY, f64::min)
                - b;
            best = best.max(gap);
        }
        let h = self.part.half_extents;
        for axis in 0..3 {
            let n = [r[0][axis], r[1][axis], r[2][axis]];
            let nt = n[0] * t[0] + n[1] * t[1] + n[2] * t[2];
            let (lo, hi) =
                obs.vertices()
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |acc, y| {
                        let s = n[0] * y[0] + n[1] * y[1] + n[2] * y[2];
                        (acc.0.min(s), acc.1.max(s))
                    });
            best = best.max(lo - (nt + h[axis])).max((nt - h[axis]) - hi);
        }
        best
    }

    /// The exact signed distance, or `None` if the solve failed.
    fn exact(&self, t: [f64; 3], r: [[f64; 3]; 3]) -> Option<f64> {
        let body = self.body.as_ref()?;
        let obs = self.obstacle.as_ref()?;
        let tf = RigidTransform::new(r, t).ok()?;
        polytope_signed_distance(&body.transformed(&tf), obs)
            .ok()
            .map(|s| s.value)
    }
}

/// Computes the clearance report of a trajectory (N+1 states, N jerks and steps)
/// against the scene's obstacles, with the true robot parts (no dips listed).
pub fn clearance_report(
    scene: &Scene,
    positions: &[[f64; 3]],
    velocities: &[[f64; 3]],
    accelerations: &[[f64; 3]],
    jerks: &[[f64; 3]],
    dts: &[f64],
    samples_per_step: usize,
) -> ClearanceReport {
    clearance_report_with(
        scene,
        positions,
        velocities,
        accelerations,
        jerks,
        dts,
        samples_per_step,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    )
}

/// [`clearance_report`], driving the certificate to within
/// [`CERTIFICATE_TOLERANCE`] of `refine_to` (m) wherever the distance is above it
/// (not only near the sampled minimum), and listing in
/// [`ClearanceReport::dips`] every (step, part, obstacle) where an exact distance
/// below `list_below` (m) was met.
#[allow(clippy::too_many_arguments)]
pub fn clearance_report_with(
    scene: &Scene,
    positions: &[[f64; 3]],
    velocities: &[[f64; 3]],
    accelerations: &[[f64; 3]],
    jerks: &[[f64; 3]],
    dts: &[f64],
    samples_per_step: usize,
    refine_to: f64,
    list_below: f64,
) -> ClearanceReport {
    let parts = true_parts(&scene.robot.params());
    let motion = Motion {
        p: positions,
        v: velocities,
        a: accelerations,
        u: jerks,
        dt: dts,
    };
    let samples = samples_per_step.max(1);
    let obstacles: Vec<Option<Polytope>> = scene
        .obstacles
        .iter()
        .map(|o| Polytope::new(&o.a, &o.b).ok())
        .collect();
    let jobs: Vec<(usize, usize)> = (0..parts.len())
        .flat_map(|i| (0..scene.obstacles.len()).map(move |m| (i, m)))
        .collect();
    let results: Vec<(PairClearance, usize)> = jobs
        .par_iter()
        .map(|&(i, m)| {
            let part = &parts[i];
            let h = part.half_extents;
            let pair = Pair {
                part,
                body: body_box(h).ok(),
                obstacle: obstacles[m].clone(),
                corners: std::array::from_fn(|c| {
                    let s = |bit: usize| if c >> bit & 1 == 1 { 1.0 } else { -1.0 };
                    [s(0) * h[0], s(1) * h[1], s(2) * h[2]]
                }),
            };
            let (pc, failures) = pair_clearance(&pair, &motion, samples);
            (
                PairClearance {
                    part: part.name.clone(),
                    obstacle: scene.obstacles[m].name.clone(),
                    ..pc
                },
                failures,
            )
        })
        .collect();
    let mut failures: usize = results.iter().map(|r| r.1).sum();
    let mut pairs: Vec<PairClearance> = results.into_iter().map(|r| r.0).collect();
    // The certificate, refined where it can decide the minimum or a dip.
    let sampled_min = pairs
        .iter()
        .map(|p| p.continuous_m)
        .fold(f64::INFINITY, f64::min);
    let refine_to = sampled_min.max(refine_to);
    let certs: Vec<(f64, Vec<StepDip>, usize)> = jobs
        .par_iter()
        .map(|&(i, m)| match &obstacles[m] {
            Some(obs) => certify_pair(
                &parts[i], i, obs, m, &motion, samples, refine_to, list_below,
            ),
            None => (f64::NEG_INFINITY, Vec::new(), 1),
        })
        .collect();
    let mut dips = Vec::new();
    for (pair, (c, d, f)) in pairs.iter_mut().zip(certs) {
        // Never above what was sampled (the sampled value is exact up to solver tolerance).
        pair.certified_m = c.min(pair.continuous_m);
        dips.extend(d);
        failures += f;
    }
    let certified_m = pairs
        .iter()
        .map(|p| p.certified_m)
        .fold(f64::INFINITY, f64::min);
    ClearanceReport {
        certified_m,
        dips,
        min_knots_m: pairs
            .iter()
            .map(|p| p.knots_m)
            .fold(f64::INFINITY, f64::min),
        min_continuous_m: pairs
            .iter()
            .map(|p| p.continuous_m)
            .fold(f64::INFINITY, f64::min),
        pairs,
        samples_per_step: samples,
        failures,
    }
}

/// Exact distance of a sample, falling back to the lower bound on failure.
fn sample_distance(
    pair: &Pair<'_>,
    motion: &Motion<'_>,
    k: usize,
    tau: f64,
    failures: &mut usize,
) -> f64 {
    let (p, a) = motion.at(k, tau);
    let (t, r) = pair.pose(p, a);
    match pair.exact(t, r) {
        Some(d) => d,
        None => {
            *failures += 1;
            pair.lower_bound(t, &r)
        }
    }
}

fn pair_clearance(pair: &Pair<'_>, motion: &Motion<'_>, samples: usize) -> (PairClearance, usize) {
    let n = motion.dt.len();
    let mut failures = 0;
    // Candidates (lower bound, step, τ); knots are (k, 0) and (N, 0).
    let bound_of = |k: usize, tau: f64| {
        let (p, a) = motion.at(k, tau);
        let (t, r) = pair.pose(p, a);
        pair.lower_bound(t, &r)
    };
    let mut knots: Vec<(f64, usize)> = (0..=n).map(|k| (bound_of(k, 0.0), k)).collect();
    knots.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    let mut best_knot = (f64::INFINITY, 0usize);
    for &(lb, k) in &knots {
        if lb >= best_knot.0 {
            break;
        }
        let d = sample_distance(pair, motion, k, 0.0, &mut failures);
        if d < best_knot.0 {
            best_knot = (d, k);
        }
    }
    // Continuous: sub-samples of every step, pruned by the lower bound.
    let mut cands: Vec<(f64, usize, f64)> = Vec::with_capacity(n * samples);
    for k in 0..n {
        for s in 1..samples {
            let tau = motion.dt[k] * s as f64 / samples as f64;
            cands.push((bound_of(k, tau), k, tau));
        }
    }
    cands.sort_by(|x, y| {
        x.0.total_cmp(&y.0)
            .then(x.1.cmp(&y.1))
            .then(x.2.total_cmp(&y.2))
    });
    let mut best = (best_knot.0, best_knot.1.min(n), 0.0);
    if best_knot.1 == n && n > 0 {
        best = (best_knot.0, n - 1, motion.dt[n - 1]);
    }
    for &(lb, k, tau) in &cands {
        if lb >= best.0 {
            break;
        }
        let d = sample_distance(pair, motion, k, tau, &mut failures);
        if d < best.0 {
            best = (d, k, tau);
        }
    }
    // Refine around the best sample over the neighbouring sub-intervals (golden section).
    if n > 0 && best.0.is_finite() {
        let (k, tau) = (best.1, best.2);
        let h = motion.dt[k] / samples as f64;
        let mut ranges = vec![(k, (tau - h).max(0.0), (tau + h).min(motion.dt[k]))];
        if tau - h < 0.0 && k > 0 {
            ranges.push((k - 1, motion.dt[k - 1] - (h - tau), motion.dt[k - 1]));
        }
        if tau + h > motion.dt[k] && k + 1 < n {
            ranges.push((k + 1, 0.0, tau + h - motion.dt[k]));
        }
        for (kk, mut lo, mut hi) in ranges {
            let gr = 0.5 * (5f64.sqrt() - 1.0);
            let mut x1 = hi - gr * (hi - lo);
            let mut x2 = lo + gr * (hi - lo);
            let mut f1 = sample_distance(pair, motion, kk, x1, &mut failures);
            let mut f2 = sample_distance(pair, motion, kk, x2, &mut failures);
            for _ in 0..20 {
                if f1 < f2 {
                    hi = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = hi - gr * (hi - lo);
                    f1 = sample_distance(pair, motion, kk, x1, &mut failures);
                } else {
                    lo = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = lo + gr * (hi - lo);
                    f2 = sample_distance(pair, motion, kk, x2, &mut failures);
                }
            }
            for (f, x) in [(f1, x1), (f2, x2)] {
                if f < best.0 {
                    best = (f, kk, x);
                }
            }
        }
    }
    let time: f64 = motion.dt[..best.1.min(n)].iter().sum::<f64>() + best.2;
    (
        PairClearance {
            part: String::new(),
            obstacle: String::new(),
            knots_m: best_knot.0,
            knot: best_knot.1,
            continuous_m: best.0,
            time_s: time,
            certified_m: f64::NEG_INFINITY,
        },
        failures,
    )
}

/// The interval enclosure of the body pose over `τ ∈ [τ_mid − r, τ_mid + r]` in
/// step `k`: translation and rotation columns.
fn pose_enclosure(
    part: &BodyPart,
    motion: &Motion<'_>,
    k: usize,
    tau_mid: f64,
    radius: f64,
) -> ([Interval; 3], [[Interval; 3]; 3]) {
    let (p, v, a, u) = (motion.p[k], motion.v[k], motion.a[k], motion.u[k]);
    let start = [p[0], p[1], p[2], v[0], v[1], v[2], a[0], a[1], a[2]];
    // The exact flow from the midpoint state, over a small centred interval.
    let mid = zoh_step(&start, &u, tau_mid);
    let x: [Interval; 9] = mid.map(Interval::point);
    let ui = u.map(Interval::point);
    let s = zoh_step(&x, &ui, Interval::new(-radius, radius));
    let pose = part.pose_exact(&[s[0], s[1], s[2]], &[s[6], s[7], s[8]], GRAVITY);
    let cols = std::array::from_fn(|j| std::array::from_fn(|i| pose.rotation[i][j]));
    (pose.translation, cols)
}

/// A lower bound of `gap(w, τ)` over the interval (see the module docs).
fn gap_bound(
    part: &BodyPart,
    obs_support: f64,
    w: &[f64; 3],
    t: &[Interval; 3],
    cols: &[[Interval; 3]; 3],
) -> f64 {
    let dot = |v: &[Interval; 3]| {
        Interval::point(w[0]) * v[0] + Interval::point(w[1]) * v[1] + Interval::point(w[2]) * v[2]
    };
    let mut g = dot(t);
    for (j, col) in cols.iter().enumerate() {
        g -= dot(col).abs() * part.half_extents[j];
    }
    let lo = g.lo - obs_support - ROUND_OFF_GUARD;
    if lo.is_nan() {
        f64::NEG_INFINITY
    } else {
        lo
    }
}

/// A lower bound of the distance between the swept axis-aligned bounds of the
/// body over the interval and the obstacle's bounding box.
fn box_gap(
    part: &BodyPart,
    t: &[Interval; 3],
    cols: &[[Interval; 3]; 3],
    aabb: &([f64; 3], [f64; 3]),
) -> f64 {
    let mut sq = 0.0;
    for d in 0..3 {
        let reach: f64 = (0..3)
            .map(|j| cols[j][d].mag() * part.half_extents[j])
            .sum();
        let lo = t[d].lo - reach;
        let hi = t[d].hi + reach;
        let gap = (aabb.0[d] - hi).max(lo - aabb.1[d]).max(0.0);
        sq += gap * gap;
    }
    if sq.is_nan() {
        return f64::NEG_INFINITY;
    }
    // Rounded down a little: the ends above are plain f64 sums.
    (sq.sqrt() - ROUND_OFF_GUARD).max(0.0)
}

/// The certificate of one (part, obstacle) pair over every step, the steps whose
/// bound is below `dip_below`, and the number of failed exact solves.
#[allow(clippy::too_many_arguments)]
fn certify_pair(
    part: &BodyPart,
    part_index: usize,
    obs: &Polytope,
    obstacle: usize,
    motion: &Motion<'_>,
    samples: usize,
    refine_to: f64,
    list_below: f64,
) -> (f64, Vec<StepDip>, usize) {
    let Ok(body) = body_box(part.half_extents) else {
        return (f64::NEG_INFINITY, Vec::new(), 1);
    };
    let aabb = obs.aabb();
    let support = |w: &[f64; 3]| {
        obs.vertices()
            .iter()
            .map(|v| w[0] * v[0] + w[1] * v[1] + w[2] * v[2])
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let mut failures = 0;
    // The exact signed distance and separating direction at τ in step k.
    let mut exact = |k: usize, tau: f64| -> Option<([f64; 3], f64)> {
        let (p, a) = motion.at(k, tau);
        let pose = part.pose_exact(&p, &a, GRAVITY);
        let tf = RigidTransform::new(pose.rotation, pose.translation).ok()?;
        match polytope_signed_distance(&body.transformed(&tf), obs) {
            Ok(sd) => Some((sd.normal, sd.value)),
            Err(_) => {
                failures += 1;
                None
            }
        }
    };
    let mut certified = f64::INFINITY;
    let mut dips = Vec::new();
    for k in 0..motion.dt.len() {
        let h = motion.dt[k];
        // Work list of (centre, radius, direction, depth).
        let pieces = samples.clamp(1, 4);
        let mut stack: Vec<(f64, f64, Option<[f64; 3]>, usize)> = (0..pieces)
            .map(|i| {
                (
                    h * (i as f64 + 0.5) / pieces as f64,
                    0.5 * h / pieces as f64,
                    None,
                    0,
                )
            })
            .collect();
        let mut step_low = f64::INFINITY;
        // The smallest exact distance met in the step and where (fraction).
        let mut step_exact = (f64::INFINITY, 0.5);
        while let Some((c, r, w_parent, depth)) = stack.pop() {
            let (t, cols) = pose_enclosure(part, motion, k, c, r);
            let mut bound = box_gap(part, &t, &cols, &aabb);
            if bound < refine_to + CERTIFICATE_TOLERANCE || bound < list_below {
                let w = match w_parent {
                    Some(w) => Some(w),
                    None => exact(k, c).map(|(w, value)| {
                        if value < step_exact.0 {
                            step_exact = (value, (c / h).clamp(1e-3, 1.0 - 1e-3));
                        }
                        w
                    }),
                };
                if let Some(w) = w {
                    bound = bound.max(gap_bound(part, support(&w), &w, &t, &cols));
                }
                if bound < refine_to - CERTIFICATE_TOLERANCE && depth < CERTIFICATE_DEPTH {
                    // Bisect; the halves keep the direction (an exact one is taken
                    // again every few levels, where the pose has moved on).
                    let hr = 0.5 * r;
                    let keep = if (depth + 1) % 3 == 0 { None } else { w };
                    stack.push((c - hr, hr, keep, depth + 1));
                    stack.push((c + hr, hr, keep, depth + 1));
                    continue;
                }
            }
            step_low = step_low.min(bound);
        }
        certified = certified.min(step_low);
        if step_exact.0 < list_below {
            dips.push(StepDip {
                step: k,
                part: part_index,
                obstacle,
                fraction: step_exact.1,
                distance_m: step_exact.0,
                certified_m: step_low,
            });
        }
    }
    (certified, dips, failures)
}

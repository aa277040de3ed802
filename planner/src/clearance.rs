//! The exact clearance report of a trajectory: the smallest signed distance of
//! every true robot part (payload, cable, quadrotor box turned by the attitude)
//! to every obstacle, at the knots and over the continuous motion between them.
//!
//! Between knots the jerk is constant, so the state at time `τ` into step `k` is
//! the exact polynomial `p + vτ + aτ²/2 + uτ³/6`, `a + uτ`. Each step is sampled
//! at `S` sub-steps; a cheap lower bound of the distance (gaps along the face
//! normals of both bodies) prunes the samples, the exact signed distance of the
//! geometry crate (Clarabel SOCP, penetration depth when overlapping) is taken at
//! the others in order of their bound, and a golden-section search refines the
//! smallest one.

use polyfly_geometry::{body_box, polytope_signed_distance, Polytope, RigidTransform};
use rayon::prelude::*;

use crate::scene::Scene;
use polyfly_dynamics::{true_parts, zoh_step, BodyPart, GRAVITY};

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
}

impl ClearanceReport {
    /// `min_continuous_m > 0`.
    pub fn collision_free(&self) -> bool {
        self.min_continuous_m > 0.0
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
/// against the scene's obstacles, with the true robot parts.
pub fn clearance_report(
    scene: &Scene,
    positions: &[[f64; 3]],
    velocities: &[[f64; 3]],
    accelerations: &[[f64; 3]],
    jerks: &[[f64; 3]],
    dts: &[f64],
    samples_per_step: usize,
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
    let failures = results.iter().map(|r| r.1).sum();
    let pairs: Vec<PairClearance> = results.into_iter().map(|r| r.0).collect();
    ClearanceReport {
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
        },
        failures,
    )
}

//! The executed clearance of a simulated flight: the exact signed distance of the
//! three true bodies, posed from the simulated state (not from the plan), to every
//! obstacle along the whole flown path (`polyfly simulate` and `polyfly bench
//! --simulate` report it).

use polyfly_geometry::{body_box, polytope_signed_distance, vec3, Polytope, RigidTransform};

use crate::model::FullState;
use crate::params::RobotParams;
use crate::quasi_static::{cable_rotation, orthonormalized, true_parts, BodyPart, PoseMap};
use crate::simulate::SimulationResult;

/// The executed clearance is evaluated at every this-many simulation steps (5 ms at
/// the default 1 kHz), then at every step around the smallest one.
pub const CLEARANCE_EVERY: usize = 5;

/// The smallest exact signed distance of the flown bodies to the obstacles.
#[derive(Debug, Clone, PartialEq)]
pub struct ExecutedClearance {
    /// Smallest signed distance, m (`+∞` without obstacles or without samples).
    pub min_m: f64,
    /// The body part where it occurs (empty when `min_m` is infinite).
    pub part: String,
    /// The obstacle where it occurs (empty when `min_m` is infinite).
    pub obstacle: String,
    /// When, s.
    pub time_s: f64,
    /// Exact distance solves that failed (their lower bound was used instead).
    pub failures: usize,
}

/// The three true bodies posed from a simulated state: the payload box at `x_L`, the
/// cable box along the simulated cable direction `q` (its frame the planner's cable
/// frame, made exactly orthonormal), the quadrotor box on the cable line at
/// `L + h_z` from the payload, turned by the simulated attitude `R`.
pub fn posed_bodies(parts: &[BodyPart], x: &FullState<f64>) -> Vec<Result<Polytope, String>> {
    let q = vec3::normalize(&x.cable_direction);
    let map = PoseMap {
        q,
        cable: orthonormalized(&cable_rotation(&q)),
        quad: orthonormalized(&x.attitude),
    };
    parts
        .iter()
        .map(|part| {
            let pose = part.pose_from_map(&x.payload_position, &map);
            let tf =
                RigidTransform::new(pose.rotation, pose.translation).map_err(|e| e.to_string())?;
            Ok(body_box(part.half_extents)
                .map_err(|e| e.to_string())?
                .transformed(&tf))
        })
        .collect()
}

/// A lower bound of the distance between two polytopes: the largest gap between
/// their axis-aligned bounding boxes along a world axis (0 when they overlap).
fn aabb_gap(a: &Polytope, b: &Polytope) -> f64 {
    let (alo, ahi) = a.aabb();
    let (blo, bhi) = b.aabb();
    (0..3)
        .map(|k| (alo[k] - bhi[k]).max(blo[k] - ahi[k]))
        .fold(0.0, f64::max)
}

/// The executed clearance along the flown path: the exact signed distance
/// (`polytope_signed_distance`) of every true body to every obstacle (name,
/// polytope) at every [`CLEARANCE_EVERY`]-th simulation step and the last, then at
/// every step around the smallest; pairs whose bounding boxes are farther apart than
/// the smallest distance found so far are skipped (their distance cannot be smaller).
pub fn executed_clearance(
    params: &RobotParams,
    result: &SimulationResult,
    obstacles: &[(String, Polytope)],
) -> ExecutedClearance {
    let parts = true_parts(params);
    let mut best = ExecutedClearance {
        min_m: f64::INFINITY,
        part: String::new(),
        obstacle: String::new(),
        time_s: 0.0,
        failures: 0,
    };
    if obstacles.is_empty() || result.samples.is_empty() {
        return best;
    }
    let n = result.samples.len();
    let mut best_index = 0;
    let visit = |indices: &mut dyn Iterator<Item = usize>,
                 best: &mut ExecutedClearance,
                 best_index: &mut usize| {
        // (lower bound, sample, part, obstacle), examined in order of the bound.
        let mut candidates = Vec::new();
        let mut bodies = Vec::new();
        for i in indices {
            let posed = posed_bodies(&parts, &result.samples[i].state);
            for (p, body) in posed.iter().enumerate() {
                if let Ok(body) = body {
                    for (o, (_, obs)) in obstacles.iter().enumerate() {
                        candidates.push((aabb_gap(body, obs), bodies.len(), i, p, o));
                    }
                }
            }
            bodies.push(posed);
        }
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (lb, slot, i, p, o) in candidates {
            if lb >= best.min_m {
                break;
            }
            let Ok(body) = &bodies[slot][p] else { continue };
            let d = match polytope_signed_distance(body, &obstacles[o].1) {
                Ok(s) => s.value,
                Err(_) => {
                    best.failures += 1;
                    lb
                }
            };
            if d < best.min_m {
                *best = ExecutedClearance {
                    min_m: d,
                    part: parts[p].name.clone(),
                    obstacle: obstacles[o].0.clone(),
                    time_s: result.samples[i].t,
                    failures: best.failures,
                };
                *best_index = i;
            }
        }
    };
    let mut coarse = (0..n)
        .step_by(CLEARANCE_EVERY)
        .chain(std::iter::once(n - 1));
    visit(&mut coarse, &mut best, &mut best_index);
    let lo = best_index.saturating_sub(CLEARANCE_EVERY);
    let hi = (best_index + CLEARANCE_EVERY).min(n - 1);
    let mut fine = lo..=hi;
    visit(&mut fine, &mut best, &mut best_index);
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::{SimulationSample, SimulationStatus, TrackingMetrics};
    use polyfly_geometry::OrientedBox;

    /// A hovering state: payload at `p`, cable straight down, level attitude.
    fn hover(p: [f64; 3]) -> FullState<f64> {
        FullState {
            payload_position: p,
            payload_velocity: [0.0; 3],
            cable_direction: [0.0, 0.0, -1.0],
            cable_direction_rate: [0.0; 3],
            attitude: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            body_rates: [0.0; 3],
        }
    }

    fn flight(positions: &[[f64; 3]]) -> SimulationResult {
        let samples: Vec<SimulationSample> = positions
            .iter()
            .enumerate()
            .map(|(i, p)| SimulationSample {
                t: i as f64 * 0.001,
                state: hover(*p),
                reference_payload: *p,
                quad_position: *p,
                reference_quad: *p,
                tension: 1.0,
                rotor_thrusts: [1.0; 4],
                saturated: false,
                disturbance_force: [0.0; 3],
            })
            .collect();
        SimulationResult {
            status: SimulationStatus::Tracked,
            reference_duration_s: 0.001 * positions.len() as f64,
            flown_s: 0.001 * positions.len() as f64,
            metrics: TrackingMetrics::of(&samples),
            samples,
            slack: None,
            gust: None,
        }
    }

    #[test]
    fn the_executed_clearance_is_the_exact_distance_at_the_closest_sample() {
        let params = RobotParams::default();
        // A wall 1 m beside the path at x ≥ 1 + (the widest half extent).
        let widest = params.quad_half_extents[0]
            .max(params.payload_half_extents[0])
            .max(params.cable_half_extents()[0]);
        let wall = OrientedBox::axis_aligned([1.5 + widest, 0.0, 1.0], [0.5, 5.0, 5.0])
            .unwrap()
            .to_polytope();
        // The payload moves toward the wall and back; closest at sample 37 (x = 0.37).
        let xs: Vec<[f64; 3]> = (0..60)
            .map(|i| {
                let x = 0.01 * (if i <= 37 { i } else { 74 - i }) as f64;
                [x, 0.0, 1.0]
            })
            .collect();
        let c = executed_clearance(&params, &flight(&xs), &[("wall".into(), wall)]);
        assert!((c.min_m - (1.0 - 0.37)).abs() < 1e-6, "{c:?}");
        assert!((c.time_s - 0.037).abs() < 1e-12, "{c:?}");
        assert_eq!(c.obstacle, "wall");
        assert_eq!(c.failures, 0);
        // Without obstacles: +∞ and no part named.
        let none = executed_clearance(&params, &flight(&xs), &[]);
        assert!(none.min_m.is_infinite() && none.part.is_empty());
    }
}

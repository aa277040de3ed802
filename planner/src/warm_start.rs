//! The dual warm start: OBCA multipliers of every (knot, obstacle, part) at the
//! poses of the initial guess, from the geometry crate's
//! [`obca_dual_multipliers`]: from the exact closest points where the guess pose
//! is apart from the obstacle (a few µs each), from the dual SOCP (Clarabel)
//! where it touches or overlaps.
//!
//! For a fixed pose, `max (A_O t − b_O)·λ_O − b_B·λ_B` over `λ ≥ 0`,
//! `A_Bᵀλ_B + Rᵀ A_Oᵀλ_O = 0`, `‖A_Oᵀλ_O‖ ≤ 1` has the exact distance as its
//! optimum and a feasible set of OBCA multipliers as its argmax (solver notes §5.2).
//! The argmax is pushed strictly inside `λ ≥ 0` and `‖A_Oᵀλ_O‖² ≤ 1`, so that the
//! starting slacks of the distance and norm rows (which the solver derives from
//! the row values) are consistent and positive wherever the guess pose clears the
//! obstacle by more than the margin.

use std::time::Instant;

use polyfly_geometry::{body_box, obca_dual_multipliers, Polytope, RigidTransform};
use rayon::prelude::*;

use crate::nlp::{CollisionBlock, PlanningNlp};

/// Added to every multiplier so that it starts strictly inside `λ ≥ 0`.
pub const MULTIPLIER_FLOOR: f64 = 1e-4;

/// Factor on the dual argmax so that `‖A_Oᵀλ_O‖ < 1` strictly.
pub const NORM_SHRINK: f64 = 0.99;

/// `(λ_O, λ_B, dual bound)` of one block from its dual problem.
type BlockDuals = (Vec<f64>, Vec<f64>, f64);

/// What the warm start did.
#[derive(Clone, Debug, PartialEq)]
pub struct WarmStartReport {
    /// Collision blocks of the NLP (one dual problem each).
    pub blocks: usize,
    /// Dual problems that failed (their multipliers stay 0).
    pub failed: usize,
    /// Blocks where the guess pose is closer than the margin (starting point
    /// infeasible for that distance row).
    pub below_margin: usize,
    /// Smallest exact distance (the dual optimum) over all blocks at the guess, m.
    pub min_distance: f64,
    /// Wall time, s.
    pub time_s: f64,
}

/// Fills the OBCA multipliers of `x0` (in the NLP's layout) from the dual problem at the
/// poses that `x0`'s positions and accelerations imply.
pub fn dual_warm_start(nlp: &PlanningNlp, x0: &mut [f64]) -> WarmStartReport {
    dual_warm_start_where(nlp, x0, |_| true)
}

/// [`dual_warm_start`] for the blocks that `select` picks (the others keep their
/// multipliers in `x0`).
pub fn dual_warm_start_where(
    nlp: &PlanningNlp,
    x0: &mut [f64],
    select: impl Fn(&CollisionBlock) -> bool + Sync,
) -> WarmStartReport {
    let t0 = Instant::now();
    let data = nlp.data();
    let layout = nlp.layout();
    let g = data.gravity;
    let obstacles: Vec<Option<Polytope>> = data
        .obstacles
        .iter()
        .map(|o| Polytope::new(&o.normals, &o.offsets).ok())
        .collect();
    let bodies: Vec<Option<Polytope>> = data
        .parts
        .iter()
        .map(|p| body_box(p.half_extents).ok())
        .collect();
    let x_ro: &[f64] = x0;
    let results: Vec<Option<BlockDuals>> = layout
        .blocks
        .par_iter()
        .map(|b| {
            if !select(b) {
                return None;
            }
            let obstacle = obstacles[b.obstacle].as_ref()?;
            let body = bodies[b.part].as_ref()?;
            let part = &data.parts[b.part];
            let (p, a) = nlp.block_payload(x_ro, b);
            let exact = part.pose_exact(&p, &a, g);
            let pose = RigidTransform::new(exact.rotation, exact.translation).ok()?;
            let duals = obca_dual_multipliers(body, obstacle, &pose).ok()?;
            Some((duals.lambda_obstacle, duals.lambda_body, duals.bound))
        })
        .collect();
    let mut failed = 0;
    let mut below = 0;
    let mut min_distance = f64::INFINITY;
    let mut selected = 0;
    for (b, res) in layout.blocks.iter().zip(results) {
        if !select(b) {
            continue;
        }
        selected += 1;
        let Some((lo, lb, bound)) = res else {
            failed += 1;
            continue;
        };
        min_distance = min_distance.min(bound);
        if bound < data.margin {
            below += 1;
        }
        for (j, v) in lo.iter().enumerate() {
            x0[b.lam_o + j] = NORM_SHRINK * v + MULTIPLIER_FLOOR;
        }
        for (j, v) in lb.iter().enumerate() {
            x0[b.lam_b + j] = NORM_SHRINK * v + MULTIPLIER_FLOOR;
        }
    }
    WarmStartReport {
        blocks: selected,
        failed,
        below_margin: below,
        min_distance,
        time_s: t0.elapsed().as_secs_f64(),
    }
}

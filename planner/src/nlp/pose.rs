//! The pose jets of the collision blocks: every part's box pose as a function
//! of the NLP variables it depends on, with first and second derivatives, from
//! the dynamics crate's quasi-static map ([`BodyPart::pose_from_map`]) run on
//! [`Dual2`] numbers.
//!
//! - At knot `k` the pose is `t = p_k + c·q(a_k)`, `R(a_k)`: `θ = a_k` (`K = 3`),
//!   one `Dual2<3>` pass per knot shared by all parts ([`knot_jets`]).
//! - At `τ = s·dt_k` inside step `k` the payload state is the exact ZOH
//!   polynomial ([`polyfly_dynamics::zoh_step`]) `P(τ) = p + vτ + aτ²/2 + uτ³/6`,
//!   `A(τ) = a + uτ`, and the pose is `t = P(τ) + c·q(A(τ))`, `R(A(τ))`:
//!   `θ = (v_k, a_k, u_k, dt_k)` (`K = 10`, [`interior_jet`]).

use polyfly_dynamics::{pose_map, zoh_step, BodyPart, BodyRotation};
use polyfly_geometry::PoseJet;
use polyfly_solver::ad::{Dual2, Scalar};

/// Number of pose parameters of an interior block: `v` (3), `a` (3), `u` (3), `dt`.
pub const INTERIOR_THETA: usize = 10;

/// The jets of every part at a knot with payload position `p` and acceleration
/// `a`, written into `out` (one per part, in part order).
pub fn knot_jets(parts: &[BodyPart], p: &[f64; 3], a: &[f64; 3], g: f64, out: &mut [PoseJet<3>]) {
    let ad = Dual2::<3>::variables(*a);
    let map = pose_map(&ad, g);
    let zero = [Dual2::<3>::cst(0.0); 3];
    for (part, jet) in parts.iter().zip(out.iter_mut()) {
        let pose = part.pose_from_map(&zero, &map);
        *jet = PoseJet::from_dual(
            p,
            &pose.translation,
            &pose.rotation,
            part.offset_along_cable != 0.0,
            part.rotation != BodyRotation::Identity,
        );
    }
}

/// The jet of `part` at the fraction `s ∈ (0, 1)` of step `k`, whose start state
/// is `x` (p, v, a), jerk `u` and length `h`; `θ = (v, a, u, h)`.
pub fn interior_jet(
    part: &BodyPart,
    x: &[f64; 9],
    u: &[f64; 3],
    h: f64,
    s: f64,
    g: f64,
) -> PoseJet<INTERIOR_THETA> {
    let th = Dual2::<INTERIOR_THETA>::variables([
        x[3], x[4], x[5], x[6], x[7], x[8], u[0], u[1], u[2], h,
    ]);
    let zero = Dual2::<INTERIOR_THETA>::cst(0.0);
    // The start state with p = 0: the position offset of the ZOH polynomial.
    let start = [zero, zero, zero, th[0], th[1], th[2], th[3], th[4], th[5]];
    let state = zoh_step(&start, &[th[6], th[7], th[8]], th[9] * s);
    let map = pose_map(&[state[6], state[7], state[8]], g);
    let pose = part.pose_from_map(&[state[0], state[1], state[2]], &map);
    PoseJet::from_dual(
        &[x[0], x[1], x[2]],
        &pose.translation,
        &pose.rotation,
        true,
        part.rotation != BodyRotation::Identity,
    )
}

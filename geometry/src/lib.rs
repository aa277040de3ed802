//! # polyfly-geometry
//!
//! The collision model of PolyFly, usable on its own:
//!
//! - [`Polytope`]: bounded convex polytopes `{y : A y ≤ b}` in ℝ³ (rows
//!   normalised, boundedness and non-emptiness checked, vertices and edges
//!   enumerated);
//! - [`OrientedBox`], [`RigidTransform`], the generic [`Pose`], and box
//!   H-representations under a pose ([`box_h_rep_posed`], faces in the order
//!   +z, −z, +x, −x, +y, −y);
//! - exact distances with witness points and signed distances (penetration
//!   depth) between polytopes ([`polytope_distance`],
//!   [`polytope_signed_distance`]): certified GJK (parry3d-f64) for separated
//!   sets, Clarabel as the convex sub-solver for contact and as the fallback
//!   ([`polytope_distance_socp`]), and the
//!   separating-axis test for two boxes ([`box_box_sat`]);
//! - the OBCA dual collision rows ([`obca`]): generic over
//!   [`polyfly_ad::Scalar`], a fast closed-form value + Jacobian +
//!   Hessian block ([`BoxObcaBlock`] with a [`PoseJet`]), and the dual SOCP giving
//!   the best multipliers for a fixed pose ([`obca_dual_multipliers`]: from the
//!   exact closest points, or the dual SOCP).
//!
//! Units: metres; frames: right-handed, world z up. Rotations map body to world
//! coordinates; matrices are row-major `[[S; 3]; 3]` ([`vec3`]).
//!
//! ```
//! use polyfly_geometry::{body_box, box_signed_distance, obca_dual_multipliers, OrientedBox, RigidTransform};
//! // A 0.2 × 0.2 × 0.1 m quadrotor box tilted 0.3 rad about x, 0.5 m from a wall.
//! let pose = RigidTransform::from_rpy([0.3, 0.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
//! let quad = OrientedBox::from_pose([0.1, 0.1, 0.05], &pose).unwrap();
//! let wall = OrientedBox::from_center_size([0.7, 0.0, 1.0], [0.2, 2.0, 3.0], polyfly_geometry::vec3::identity()).unwrap();
//! let sd = box_signed_distance(&quad, &wall).unwrap();
//! assert!((sd.value - 0.5).abs() < 1e-12);
//! // The OBCA dual SOCP attains the same distance (its multipliers warm-start the planner).
//! let duals = obca_dual_multipliers(&body_box([0.1, 0.1, 0.05]).unwrap(), &wall.to_polytope(), &pose).unwrap();
//! assert!((duals.bound - 0.5).abs() < 1e-6);
//! ```

// Index loops over 3-vectors and small matrices read like the maths.
#![allow(clippy::needless_range_loop)]

pub mod boxes;
mod convex;
pub mod distance;
pub mod error;
pub mod obca;
pub mod obca_block;
pub mod polytope;
pub mod transform;
pub mod vec3;

pub use boxes::{box_h_rep_posed, box_offsets, OrientedBox, BOX_FACE_NORMALS};
pub use distance::{
    box_box_sat, box_distance, box_signed_distance, max_separation, polytope_distance,
    polytope_distance_socp, polytope_signed_distance, DistanceResult, SatResult, SignedDistance,
};
pub use error::GeometryError;
pub use obca::{
    box_obca_duals, closest_point_duals, obca_dual_multipliers, obca_dual_multipliers_socp,
    obca_infeasibility, obca_rows, ObcaDuals, OBCA_ROWS,
};
pub use obca_block::{box_axis_faces, BlockVar, BoxObcaBlock, PoseJet};
pub use polytope::Polytope;
pub use transform::{Pose, RigidTransform};
pub use vec3::Mat3;

/// The body-frame polytope of a centred box with half extents `h` (rows in the
/// order +z, −z, +x, −x, +y, −y). Errors on non-positive or non-finite sizes.
pub fn body_box(half_extents: [f64; 3]) -> Result<Polytope, GeometryError> {
    Ok(OrientedBox::axis_aligned([0.0; 3], half_extents)?.to_polytope())
}

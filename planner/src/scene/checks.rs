//! Geometric validation of a scene with `polyfly-geometry`: every obstacle a bounded
//! polytope with an interior, and the robot at rest (cable vertical) at the start and
//! at the goal at least `margin` from every obstacle (exact distance, Clarabel SOCP);
//! and the size limits of [`super::size`] (knots, collision blocks, A* grid).

use polyfly_geometry::{polytope_distance, GeometryError, OrientedBox, Polytope};

use super::checker::Checker;
use super::{RestCollision, Scene, SceneError, Vec3};

/// The three robot parts at rest with the payload centre at `p` (the cable hangs
/// vertically, so every box is axis-aligned): (name, centre, half extents).
pub(crate) fn rest_parts(scene: &Scene, p: Vec3) -> [(&'static str, Vec3, Vec3); 3] {
    let params = scene.robot.params();
    let l = params.cable_length;
    let above = |h: f64| [p[0], p[1], p[2] + h];
    [
        ("payload", p, params.payload_half_extents),
        ("cable", above(l / 2.0), params.cable_half_extents()),
        (
            "quadrotor",
            above(params.quad_center_offset()),
            params.quad_half_extents,
        ),
    ]
}

/// The size limits of [`super::size::check_problem_size`], as a scene error at the
/// line of the key they name.
pub(crate) fn check_size(scene: &Scene, checker: &Checker<'_>) -> Result<(), SceneError> {
    super::size::check_problem_size(scene).map_err(|e| checker.invalid(e.key(), e.to_string()))
}

/// Every obstacle a valid polytope, and the robot at rest at the start and at the goal
/// at least `margin` from every obstacle.
pub(crate) fn check_geometry(scene: &Scene, checker: &Checker<'_>) -> Result<(), SceneError> {
    let mut polytopes = Vec::with_capacity(scene.obstacles.len());
    for (k, o) in scene.obstacles.iter().enumerate() {
        let key = format!("obstacle[{k}]");
        match o.polytope() {
            Ok(poly) => polytopes.push(poly),
            Err(e) => {
                let what = match &e {
                    GeometryError::Unbounded { .. } => "is unbounded",
                    GeometryError::Empty { .. } => "is empty",
                    GeometryError::Degenerate { .. } => "is flat (no interior)",
                    _ => "is not a valid polytope",
                };
                return Err(checker.invalid(&key, format!("obstacle `{}` {what}: {e}", o.name)));
            }
        }
    }
    let margin = scene.planner.margin;
    for (at, key, p) in [
        ("start", "start.position", scene.start),
        ("goal", "goal.position", scene.goal.position),
    ] {
        for (part, center, half) in rest_parts(scene, p) {
            let part_poly = OrientedBox::axis_aligned(center, half)
                .map(|b| b.to_polytope())
                .map_err(|e| checker.invalid(key, format!("the robot's {part} box: {e}")))?;
            for (o, poly) in scene.obstacles.iter().zip(&polytopes) {
                let distance = distance(&part_poly, poly).map_err(|e| {
                    checker.invalid(
                        key,
                        format!(
                            "the distance of the robot's {part} to obstacle `{}` failed: {e}",
                            o.name
                        ),
                    )
                })?;
                // 1e-9 m absorbs the solver's round-off on scenes built exactly at the margin.
                if distance < margin - 1e-9 {
                    return Err(SceneError::Collision(Box::new(RestCollision {
                        file: checker.file.clone(),
                        line: checker.locator.line(key),
                        key,
                        at,
                        obstacle: o.name.clone(),
                        part,
                        distance,
                        margin,
                    })));
                }
            }
        }
    }
    Ok(())
}

/// Exact distance, m (0 when the sets meet).
fn distance(a: &Polytope, b: &Polytope) -> Result<f64, GeometryError> {
    Ok(polytope_distance(a, b)?.distance.max(0.0))
}

/// The first robot part that, at rest with the payload centre at `p` (cable
/// vertical), is closer than the scene's margin to an obstacle: `(part, obstacle
/// name, distance m)`; `None` when every part keeps the margin. An obstacle that is
/// not a valid polytope, or a distance that cannot be computed, counts as a
/// collision at distance 0 (the caller validates obstacles first).
pub fn rest_collision(scene: &Scene, p: Vec3) -> Option<(&'static str, String, f64)> {
    let margin = scene.planner.margin;
    for (part, center, half) in rest_parts(scene, p) {
        let Ok(part_poly) = OrientedBox::axis_aligned(center, half).map(|b| b.to_polytope()) else {
            return Some((part, String::new(), 0.0));
        };
        for o in &scene.obstacles {
            let d = o
                .polytope()
                .and_then(|poly| distance(&part_poly, &poly))
                .unwrap_or(0.0);
            if d < margin - 1e-9 {
                return Some((part, o.name.clone(), d));
            }
        }
    }
    None
}

//! Geometric validation of a scene with `polyfly-geometry`: every obstacle a bounded
//! polytope with an interior, and the robot at rest (cable vertical) at the start and
//! at the goal at least `margin` from every obstacle (exact distance, geometry crate);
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
        match rest_check(scene, p, &polytopes) {
            RestCheck::Clear => {}
            RestCheck::TooClose {
                part,
                obstacle,
                distance,
            } => {
                return Err(SceneError::Collision(Box::new(RestCollision {
                    file: checker.file.clone(),
                    line: checker.locator.line(key),
                    key,
                    at,
                    obstacle: scene.obstacles[obstacle].name.clone(),
                    part,
                    distance,
                    margin,
                })));
            }
            RestCheck::Failed {
                part,
                obstacle: None,
                error,
            } => return Err(checker.invalid(key, format!("the robot's {part} box: {error}"))),
            RestCheck::Failed {
                part,
                obstacle: Some(k),
                error,
            } => {
                return Err(checker.invalid(
                    key,
                    format!(
                        "the distance of the robot's {part} to obstacle `{}` failed: {error}",
                        scene.obstacles[k].name
                    ),
                ))
            }
        }
    }
    Ok(())
}

/// The first thing that keeps the robot at rest at `p` from the margin.
enum RestCheck {
    /// Every part at least `margin` from every obstacle.
    Clear,
    /// `part` is `distance` m from obstacle `obstacle` (index), less than the margin.
    TooClose {
        part: &'static str,
        obstacle: usize,
        distance: f64,
    },
    /// The part's box (`obstacle: None`) or its distance to an obstacle failed.
    Failed {
        part: &'static str,
        obstacle: Option<usize>,
        error: GeometryError,
    },
}

/// The robot at rest with the payload centre at `p` (cable vertical) against the
/// obstacles' `polytopes` (scene order), part by part.
fn rest_check(scene: &Scene, p: Vec3, polytopes: &[Polytope]) -> RestCheck {
    let margin = scene.planner.margin;
    for (part, center, half) in rest_parts(scene, p) {
        let part_poly = match OrientedBox::axis_aligned(center, half) {
            Ok(b) => b.to_polytope(),
            Err(error) => {
                return RestCheck::Failed {
                    part,
                    obstacle: None,
                    error,
                }
            }
        };
        for (k, poly) in polytopes.iter().enumerate() {
            match distance(&part_poly, poly) {
                // 1e-9 m absorbs the solver's round-off on scenes built exactly at the margin.
                Ok(d) if d < margin - 1e-9 => {
                    return RestCheck::TooClose {
                        part,
                        obstacle: k,
                        distance: d,
                    }
                }
                Ok(_) => {}
                Err(error) => {
                    return RestCheck::Failed {
                        part,
                        obstacle: Some(k),
                        error,
                    }
                }
            }
        }
    }
    RestCheck::Clear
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
    let mut polytopes = Vec::with_capacity(scene.obstacles.len());
    for o in &scene.obstacles {
        match o.polytope() {
            Ok(poly) => polytopes.push(poly),
            Err(_) => return Some(("robot", o.name.clone(), 0.0)),
        }
    }
    match rest_check(scene, p, &polytopes) {
        RestCheck::Clear => None,
        RestCheck::TooClose {
            part,
            obstacle,
            distance,
        } => Some((part, scene.obstacles[obstacle].name.clone(), distance)),
        RestCheck::Failed { part, obstacle, .. } => Some((
            part,
            obstacle.map_or_else(String::new, |k| scene.obstacles[k].name.clone()),
            0.0,
        )),
    }
}

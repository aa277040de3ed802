//! Problem-size limits: a scene whose NLP or A* grid would not fit a 24 GiB machine
//! (or would run for hours) is refused on load, naming the key and the limit, instead
//! of aborting on a failed allocation or running without output.
//!
//! The limits, with their reasons, are stated in `docs/scene-format.md` ("Size
//! limits"). Each leaves a wide margin above the bundled scenes (N ≤ 100, ≤ 1 800
//! collision blocks, ≤ 3 600 grid cells) and a wide margin below what breaks.

use std::fmt;

use super::{GuessMethod, Scene};

/// Largest `planner.knots` (N). The NLP has 13 variables and about 10 rows per knot
/// before any obstacle; 10 000 knots are ≈ 170× the paper's N = 60.
pub const MAX_KNOTS: usize = 10_000;

/// The most boxes any robot model checks against each obstacle (quadrotor, cable and
/// payload; PolySingle has one), used to bound the collision blocks of every model.
pub const ROBOT_PARTS: usize = 3;

/// Largest number of OBCA collision blocks N × [`ROBOT_PARTS`] × obstacles. Each block
/// adds the obstacle's rows + 6 multipliers, 5 constraint rows and their Jacobian and
/// Hessian entries: ≈ 23 kB per block measured (NLP, KKT matrix, LDLᵀ factor, audit),
/// so ≈ 7 GB at this limit, a factor 3 inside 24 GiB (see `docs/scene-format.md`).
pub const MAX_COLLISION_BLOCKS: usize = 300_000;

/// Largest number of A* grid cells (x cells × y cells). The search keeps 26 bytes per
/// cell plus its open list: ≈ 3 GB at this limit (measured 0.97 GB for a search that
/// exhausted 2·10⁷ cells of a 4·10⁷-cell grid).
pub const MAX_ASTAR_CELLS: f64 = 1e8;

/// Largest estimated number of (outline point, grid cell) distance tests when the A*
/// blocks the cells near the obstacle footprints: Σ over the obstacles of the outline
/// points (every 0.1 m of the footprint's bounding-box perimeter, plus its corners)
/// × the cells around each point (`(2·clearance/resolution + 4)²`, at most the grid).
/// 10⁹ tests take a few seconds.
pub const MAX_ASTAR_BLOCKING_WORK: f64 = 1e9;

/// The spacing of the A* outline points, m: [`crate::guess::OUTLINE_SPACING`], repeated
/// here so that the scene module does not depend on the guess (a test keeps them equal).
const OUTLINE_SPACING: f64 = 0.1;

/// A scene (or a scene with a command-line override) too large to plan.
#[derive(Debug, Clone, PartialEq)]
pub enum SizeLimitError {
    /// `planner.knots` above [`MAX_KNOTS`].
    TooManyKnots {
        /// The knots asked for.
        knots: usize,
    },
    /// N × [`ROBOT_PARTS`] × obstacles above [`MAX_COLLISION_BLOCKS`].
    TooManyCollisionBlocks {
        /// The knots (N).
        knots: usize,
        /// The number of obstacles.
        obstacles: usize,
    },
    /// The A* grid has more than [`MAX_ASTAR_CELLS`] cells.
    AStarGridTooLarge {
        /// Cells along x and y.
        cells: [f64; 2],
        /// The grid step, m.
        resolution: f64,
    },
    /// Blocking the cells near the footprints would take more than
    /// [`MAX_ASTAR_BLOCKING_WORK`] distance tests.
    AStarBlockingTooLarge {
        /// The estimated number of tests.
        work: f64,
        /// The blocking distance, m.
        clearance: f64,
        /// The grid step, m.
        resolution: f64,
    },
}

impl SizeLimitError {
    /// The scene key the limit is about (`planner.knots`, `planner.guess.resolution`,
    /// `planner.guess.clearance`).
    pub fn key(&self) -> &'static str {
        match self {
            SizeLimitError::TooManyKnots { .. } | SizeLimitError::TooManyCollisionBlocks { .. } => {
                "planner.knots"
            }
            SizeLimitError::AStarGridTooLarge { .. } => "planner.guess.resolution",
            SizeLimitError::AStarBlockingTooLarge { .. } => "planner.guess.clearance",
        }
    }
}

impl fmt::Display for SizeLimitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SizeLimitError::TooManyKnots { knots } => write!(
                f,
                "{knots} knots exceed the limit of {MAX_KNOTS} (the NLP would not fit in \
                 memory; see the size limits in docs/scene-format.md)"
            ),
            SizeLimitError::TooManyCollisionBlocks { knots, obstacles } => write!(
                f,
                "{knots} knots × {ROBOT_PARTS} robot parts × {obstacles} obstacles = {} \
                 collision blocks exceed the limit of {MAX_COLLISION_BLOCKS} (the NLP would \
                 not fit in memory; fewer knots or obstacles; see the size limits in \
                 docs/scene-format.md)",
                collision_blocks(*knots, *obstacles)
            ),
            SizeLimitError::AStarGridTooLarge { cells, resolution } => write!(
                f,
                "the A* grid at resolution {resolution} m has {:.0} × {:.0} = {:.3e} cells, \
                 more than the limit of {MAX_ASTAR_CELLS:.0e} (a coarser resolution, a \
                 smaller position box, or method = \"waypoints\"; see the size limits in \
                 docs/scene-format.md)",
                cells[0],
                cells[1],
                cells[0] * cells[1]
            ),
            SizeLimitError::AStarBlockingTooLarge {
                work,
                clearance,
                resolution,
            } => write!(
                f,
                "blocking the A* cells within {clearance} m of the obstacle footprints on the \
                 {resolution} m grid takes ≈ {work:.3e} distance tests, more than the limit \
                 of {MAX_ASTAR_BLOCKING_WORK:.0e} (a smaller clearance, a coarser resolution, \
                 or method = \"waypoints\"; see the size limits in docs/scene-format.md)"
            ),
        }
    }
}

impl std::error::Error for SizeLimitError {}

/// N × [`ROBOT_PARTS`] × obstacles, saturating.
pub fn collision_blocks(knots: usize, obstacles: usize) -> usize {
    knots.saturating_mul(ROBOT_PARTS).saturating_mul(obstacles)
}

/// Cells of the A* grid along x and y, as the A* builds it:
/// `round((max − min) / resolution)` per axis (as floats, so that no product
/// overflows; infinite for a resolution that underflows).
pub fn astar_grid_cells(scene: &Scene) -> [f64; 2] {
    let lim = &scene.limits;
    [0, 1].map(|k| {
        ((lim.position_max[k] - lim.position_min[k]) / scene.guess.resolution)
            .round()
            .max(0.0)
    })
}

/// Checks the size limits of this module on a scene (after any override of its
/// settings): the knots, the collision blocks and, for an A* guess, the grid and the
/// blocking work.
pub fn check_problem_size(scene: &Scene) -> Result<(), SizeLimitError> {
    let knots = scene.planner.knots;
    if knots > MAX_KNOTS {
        return Err(SizeLimitError::TooManyKnots { knots });
    }
    let obstacles = scene.obstacles.len();
    if collision_blocks(knots, obstacles) > MAX_COLLISION_BLOCKS {
        return Err(SizeLimitError::TooManyCollisionBlocks { knots, obstacles });
    }
    if scene.guess.method != GuessMethod::AStar {
        return Ok(());
    }
    let resolution = scene.guess.resolution;
    let cells = astar_grid_cells(scene);
    let total = cells[0] * cells[1];
    // A NaN count is refused too.
    if total.is_nan() || total > MAX_ASTAR_CELLS {
        return Err(SizeLimitError::AStarGridTooLarge { cells, resolution });
    }
    let clearance = scene.guess.clearance;
    let work = astar_blocking_work(scene);
    if work.is_nan() || work > MAX_ASTAR_BLOCKING_WORK {
        return Err(SizeLimitError::AStarBlockingTooLarge {
            work,
            clearance,
            resolution,
        });
    }
    Ok(())
}

/// The estimate that [`MAX_ASTAR_BLOCKING_WORK`] bounds: an upper bound of the outline
/// points of each footprint (its bounding-box perimeter every 0.1 m, plus one point per
/// vertex) × the cells tested around each point (at most the grid), plus the cells
/// tested for lying inside the footprint.
pub fn astar_blocking_work(scene: &Scene) -> f64 {
    let total = {
        let cells = astar_grid_cells(scene);
        cells[0] * cells[1]
    };
    let res = scene.guess.resolution;
    let side = 2.0 * scene.guess.clearance / res + 4.0;
    let window = (side * side).min(total);
    let mut work = 0.0;
    for o in &scene.obstacles {
        // A loaded scene's obstacles are valid polytopes, with vertices.
        let Ok(poly) = o.polytope() else { continue };
        let vertices = poly.vertices();
        if vertices.is_empty() {
            continue;
        }
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for v in vertices {
            for k in 0..2 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        let perimeter = 2.0 * ((hi[0] - lo[0]) + (hi[1] - lo[1]));
        let points = perimeter / OUTLINE_SPACING + vertices.len() as f64;
        let inside = (((hi[0] - lo[0]) / res + 2.0) * ((hi[1] - lo[1]) / res + 2.0)).min(total);
        work += points * window + inside;
    }
    work
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_outline_spacing_is_the_guess_one() {
        assert_eq!(OUTLINE_SPACING, crate::guess::OUTLINE_SPACING);
    }

    #[test]
    fn collision_blocks_saturate() {
        assert_eq!(collision_blocks(60, 4), 720);
        assert_eq!(collision_blocks(usize::MAX, 2), usize::MAX);
    }
}

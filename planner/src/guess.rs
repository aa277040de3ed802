//! The initial guess of the NLP: a payload path (the authors' grid A*, or the
//! scene's waypoints), resampled to the N + 1 knots, with velocities by finite
//! differences, zero acceleration and jerk, and a constant dt.
//!
//! The A* follows the authors' code (see `docs/scene-format.md`, "Initial guess"):
//!
//! * a 2-D grid over `[x_min, x_max) × [y_min, y_max)` of the payload position limits
//!   with step `resolution`; cell `(i, j)` sits at `(x_min + i·res, y_min + j·res)`,
//!   a point maps to the cell `round((p − min)/res)`, and the grid has
//!   `round((max − min)/res)` cells per axis;
//! * every obstacle is projected on the xy plane (z is ignored, so an overhead bar
//!   blocks like a wall) and represented by points on the outline of its footprint,
//!   every 0.1 m along each edge from the edge's lower corner;
//! * a cell is blocked when an outline point lies within `clearance` of it
//!   (distance ≤ clearance);
//! * ours, not the authors': a cell whose centre lies inside a footprint is blocked
//!   too. With a clearance below the gap between the outline samples and the cell
//!   centres (≈ 0.064 m on a 0.1 m grid) the authors' band has holes and their A*
//!   walks straight through an obstacle; where the band is closed this changes
//!   nothing, since the inside cells are unreachable anyway;
//! * 8-connected moves of cost 1 and √2 (grid units), heuristic 1.5 × the Euclidean
//!   distance, the open node of least f expanded first (ties: the node discovered
//!   first), no re-opening of closed nodes;
//! * the path runs from the start cell to the cell **before** the goal cell, at the
//!   start height z.
//!
//! Resampling: the M path points get the parameters `linspace(0, N + 1, M)` and the
//! knot `i = 0…N` is the piecewise-linear interpolation at parameter `i` (so the
//! last knot stops short of the last point, as in the authors' code).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::scene::{GuessMethod, Obstacle, Scene, Vec3, VelocityInit};

/// Spacing of the sampled points on an obstacle footprint's outline, m (the
/// authors' constant).
pub const OUTLINE_SPACING: f64 = 0.1;

/// The nominal step of the authors' velocity initialisation, s.
pub const NOMINAL_DT: f64 = 0.1;

/// Half width of the uniform perturbation of `--seed`, in units of the A* grid
/// resolution (0.5 × 0.1 m = 5 cm by default).
pub const PERTURBATION_CELLS: f64 = 0.5;

/// The starting point of the NLP's primal variables (payload states, input, dt).
#[derive(Debug, Clone, PartialEq)]
pub struct InitialGuess {
    /// Payload positions at the knots 0…N, m. Also p̂ of the guess cost.
    pub positions: Vec<Vec3>,
    /// Payload velocities at the knots 0…N, m/s.
    pub velocities: Vec<Vec3>,
    /// Payload accelerations at the knots 0…N, m/s² (zero).
    pub accelerations: Vec<Vec3>,
    /// Jerk on the intervals 0…N−1, m/s³ (zero).
    pub jerks: Vec<Vec3>,
    /// Interval lengths 0…N−1, s.
    pub dt: Vec<f64>,
    /// The path before resampling (A* cells or the scene's waypoints), m.
    pub path: Vec<Vec3>,
}

/// Options of the initial guess beyond the scene.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GuessOptions {
    /// Perturb the resampled positions with this seed (see [`perturb`]); `None` =
    /// the unperturbed guess.
    pub seed: Option<u64>,
    /// Override of the scene's velocity initialisation (`--no-velocity-init` gives
    /// [`VelocityInit::Zero`]).
    pub velocity_init: Option<VelocityInit>,
    /// Override of the scene's `knots` (N).
    pub knots: Option<usize>,
    /// Which A* corridor the guess follows: 0 = the A* path (the default guess),
    /// k ≥ 1 = the k-th alternative corridor of [`astar_corridor_path`] (A* re-run
    /// with the cells near the corridors 0…k−1 made expensive, so that it goes round
    /// obstacles on another side where the detour is not too long). Ignored by the
    /// waypoints method.
    pub corridor: usize,
    /// Override of the scene's constant initial step `planner.guess.initial_dt`, s
    /// (the guess of the flight time is N × this). Must be finite and > 0.
    pub initial_dt: Option<f64>,
}

/// Why no initial guess could be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GuessError {
    /// A* found no path from the start cell to the goal cell.
    #[error(
        "the A* initial guess found no path from the start to the goal on the {resolution} m grid \
         with cells within {clearance} m of an obstacle footprint blocked \
         (key `planner.guess.clearance`; or use method = \"waypoints\")"
    )]
    NoPath {
        /// Grid step, m.
        resolution: f64,
        /// The blocking distance, m.
        clearance: f64,
    },
    /// Fewer than 2 knots asked for.
    #[error("the initial guess needs N >= 2 intervals, got {0}")]
    TooFewKnots(usize),
    /// An initial step override that is not a finite number > 0.
    #[error("the initial step of the guess must be a finite number > 0 s, got {0}")]
    InvalidInitialDt(f64),
}

/// Builds the initial guess of `scene` with N = `options.knots` (default the scene's).
pub fn initial_guess(scene: &Scene, options: &GuessOptions) -> Result<InitialGuess, GuessError> {
    let n = options.knots.unwrap_or(scene.planner.knots);
    if n < 2 {
        return Err(GuessError::TooFewKnots(n));
    }
    let dt0 = options.initial_dt.unwrap_or(scene.guess.initial_dt);
    if !(dt0.is_finite() && dt0 > 0.0) {
        return Err(GuessError::InvalidInitialDt(dt0));
    }
    let path = match scene.guess.method {
        GuessMethod::AStar => astar_corridor_path(scene, options.corridor)?,
        GuessMethod::Waypoints => scene.guess.waypoints.clone(),
    };
    // A degenerate path (start and goal in one or adjacent cells): go straight.
    let path = if path.len() < 2 {
        vec![scene.start, scene.goal.position]
    } else {
        path
    };
    let mut positions = resample(&path, n);
    if let Some(seed) = options.seed {
        let perturb_z = scene.guess.method == GuessMethod::Waypoints;
        perturb(
            &mut positions,
            seed,
            PERTURBATION_CELLS * scene.guess.resolution,
            perturb_z,
            scene,
        );
    }
    let velocity_init = options.velocity_init.unwrap_or(scene.guess.velocity_init);
    let velocities = match velocity_init {
        VelocityInit::Code => finite_difference_velocities(&positions, NOMINAL_DT),
        VelocityInit::Paper => finite_difference_velocities(&positions, dt0),
        VelocityInit::Zero => vec![[0.0; 3]; n + 1],
    };
    Ok(InitialGuess {
        velocities,
        accelerations: vec![[0.0; 3]; n + 1],
        jerks: vec![[0.0; 3]; n],
        dt: vec![dt0; n],
        positions,
        path,
    })
}

/// v_i = (p_{i+1} − p_i) / dt for i < N, and v_N = v_{N−1}.
pub fn finite_difference_velocities(positions: &[Vec3], dt: f64) -> Vec<Vec3> {
    let mut v: Vec<Vec3> = positions
        .windows(2)
        .map(|w| [0, 1, 2].map(|k| (w[1][k] - w[0][k]) / dt))
        .collect();
    if let Some(&last) = v.last() {
        v.push(last);
    } else {
        v.push([0.0; 3]);
    }
    v
}

/// The knots 0…N by piecewise-linear interpolation of `path` (M ≥ 1 points) placed
/// at the parameters `linspace(0, N + 1, M)`.
pub fn resample(path: &[Vec3], n: usize) -> Vec<Vec3> {
    let m = path.len();
    if m == 0 {
        return Vec::new();
    }
    if m == 1 {
        return vec![path[0]; n + 1];
    }
    let span = (n + 1) as f64;
    // numpy's linspace: start + j·step, with the last point exactly the end.
    let param = |j: usize| {
        if j == m - 1 {
            span
        } else {
            j as f64 * (span / (m - 1) as f64)
        }
    };
    let mut out = Vec::with_capacity(n + 1);
    let mut seg = 0;
    for i in 0..=n {
        let s = i as f64;
        while seg + 2 < m && param(seg + 1) <= s {
            seg += 1;
        }
        let (s0, s1) = (param(seg), param(seg + 1));
        let w = if s1 > s0 {
            ((s - s0) / (s1 - s0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (a, b) = (path[seg], path[seg + 1]);
        out.push([0, 1, 2].map(|k| a[k] + w * (b[k] - a[k])));
    }
    out
}

/// A small deterministic RNG (splitmix64): the same seed gives the same stream on
/// every platform.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [−1, 1).
    pub fn next_symmetric(&mut self) -> f64 {
        // 53 random bits to [0, 1), then to [−1, 1).
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        2.0 * unit - 1.0
    }
}

/// Adds independent uniform noise in `[−half_width, half_width]` to x and y (and z
/// when `perturb_z`) of the interior knots 1…N−1 (the start and the last knot stay),
/// clamped to the position limits. The noise comes from [`SplitMix64`] seeded with
/// `seed`, drawn knot by knot, x, y, z.
pub fn perturb(positions: &mut [Vec3], seed: u64, half_width: f64, perturb_z: bool, scene: &Scene) {
    let mut rng = SplitMix64::new(seed);
    let n = positions.len();
    if n < 3 {
        return;
    }
    let (lo, hi) = (scene.limits.position_min, scene.limits.position_max);
    for p in &mut positions[1..n - 1] {
        for k in 0..3 {
            let delta = half_width * rng.next_symmetric();
            if k < 2 || perturb_z {
                p[k] = (p[k] + delta).clamp(lo[k], hi[k]);
            }
        }
    }
}

/// The occupancy grid of the authors' A*.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Lower corner (x, y), m.
    pub min: [f64; 2],
    /// Step, m.
    pub resolution: f64,
    /// Cells along x and y.
    pub size: [usize; 2],
    /// `blocked[i * size[1] + j]` for cell (i, j).
    pub blocked: Vec<bool>,
}

impl Grid {
    /// Builds the grid of `scene` and blocks the cells within `clearance` of the
    /// sampled obstacle footprint outlines.
    pub fn new(scene: &Scene) -> Self {
        let lim = &scene.limits;
        let res = scene.guess.resolution;
        let min = [lim.position_min[0], lim.position_min[1]];
        let size = [0, 1].map(|k| {
            ((lim.position_max[k] - lim.position_min[k]) / res)
                .round()
                .max(0.0) as usize
        });
        let mut grid = Grid {
            min,
            resolution: res,
            size,
            blocked: vec![false; size[0] * size[1]],
        };
        let rr = scene.guess.clearance;
        for o in &scene.obstacles {
            for q in footprint_outline_points(o) {
                grid.block_around(q, rr);
            }
            grid.block_inside(&footprint_hull(o));
        }
        grid
    }

    /// Blocks every cell whose centre lies inside (or on) the convex polygon `hull`
    /// (counter-clockwise, as [`convex_hull`] returns it).
    fn block_inside(&mut self, hull: &[[f64; 2]]) {
        if hull.len() < 3 {
            return;
        }
        let res = self.resolution;
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for v in hull {
            for k in 0..2 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        let first = [0, 1].map(|k| (((lo[k] - self.min[k]) / res).floor() as i64).max(0));
        let last = [0, 1]
            .map(|k| (((hi[k] - self.min[k]) / res).ceil() as i64).min(self.size[k] as i64 - 1));
        for i in first[0]..=last[0] {
            for j in first[1]..=last[1] {
                let c = self.position(i as usize, j as usize);
                let inside = (0..hull.len()).all(|e| {
                    let (a, b) = (hull[e], hull[(e + 1) % hull.len()]);
                    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) >= 0.0
                });
                if inside {
                    self.blocked[i as usize * self.size[1] + j as usize] = true;
                }
            }
        }
    }

    /// World position (x, y) of cell (i, j), m.
    pub fn position(&self, i: usize, j: usize) -> [f64; 2] {
        [
            i as f64 * self.resolution + self.min[0],
            j as f64 * self.resolution + self.min[1],
        ]
    }

    /// The cell index of a world coordinate (may lie outside the grid).
    pub fn index(&self, p: [f64; 2]) -> [i64; 2] {
        [0, 1].map(|k| ((p[k] - self.min[k]) / self.resolution).round() as i64)
    }

    /// Whether cell (i, j) is inside the grid and free.
    pub fn is_free(&self, i: i64, j: i64) -> bool {
        i >= 0
            && j >= 0
            && (i as usize) < self.size[0]
            && (j as usize) < self.size[1]
            && !self.blocked[i as usize * self.size[1] + j as usize]
    }

    fn block_around(&mut self, q: [f64; 2], rr: f64) {
        let res = self.resolution;
        // Only cells within rr (plus one cell of slack) can be blocked by q.
        let lo = [0, 1].map(|k| (((q[k] - rr - self.min[k]) / res).floor() as i64 - 1).max(0));
        let hi = [0, 1].map(|k| {
            (((q[k] + rr - self.min[k]) / res).ceil() as i64 + 1).min(self.size[k] as i64 - 1)
        });
        for i in lo[0]..=hi[0] {
            for j in lo[1]..=hi[1] {
                let c = self.position(i as usize, j as usize);
                if (q[0] - c[0]).hypot(q[1] - c[1]) <= rr {
                    self.blocked[i as usize * self.size[1] + j as usize] = true;
                }
            }
        }
    }
}

/// Convex hull (counter-clockwise, no collinear points) of 2-D points.
fn convex_hull(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    pts.sort_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])));
    pts.dedup_by(|p, q| (p[0] - q[0]).abs() < 1e-12 && (p[1] - q[1]).abs() < 1e-12);
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 1e-12
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// The obstacle's xy footprint: the convex hull of its projected vertices
/// (counter-clockwise). Every obstacle of a loaded scene is a valid polytope; an
/// invalid one has an empty footprint.
fn footprint_hull(o: &Obstacle) -> Vec<[f64; 2]> {
    let vertices = o
        .polytope()
        .map(|p| p.vertices().to_vec())
        .unwrap_or_default();
    convex_hull(vertices.into_iter().map(|v| [v[0], v[1]]).collect())
}

/// Points on the outline of the obstacle's xy footprint, every [`OUTLINE_SPACING`]
/// along each edge from its lower corner (lexicographic in x, y), the edge's far end
/// possibly short by less than the spacing, as in the authors' code.
pub fn footprint_outline_points(o: &Obstacle) -> Vec<[f64; 2]> {
    let hull = footprint_hull(o);
    let mut out = Vec::new();
    let h = hull.len();
    for e in 0..h {
        let (p, q) = (hull[e], hull[(e + 1) % h]);
        let (from, to) = if (p[0], p[1]) <= (q[0], q[1]) {
            (p, q)
        } else {
            (q, p)
        };
        let len = (to[0] - from[0]).hypot(to[1] - from[1]);
        if len == 0.0 {
            out.push(from);
            continue;
        }
        let dir = [(to[0] - from[0]) / len, (to[1] - from[1]) / len];
        // floor(len / 0.1) + 1 points; 1e-9 absorbs round-off in the corner positions.
        let count = (len / OUTLINE_SPACING + 1e-9).floor() as usize + 1;
        for k in 0..count {
            let s = k as f64 * OUTLINE_SPACING;
            out.push([from[0] + s * dir[0], from[1] + s * dir[1]]);
        }
    }
    out
}

/// An open-set entry: least f first, then the earliest discovered.
#[derive(Debug, PartialEq)]
struct Open {
    f: f64,
    order: u64,
    cell: usize,
    g: f64,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        // BinaryHeap is a max-heap: reverse both keys.
        other
            .f
            .total_cmp(&self.f)
            .then_with(|| other.order.cmp(&self.order))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// The authors' moves: (di, dj, cost) in this order (it decides the ties).
const MOVES: [(i64, i64, f64); 8] = [
    (1, 0, 1.0),
    (0, 1, 1.0),
    (-1, 0, 1.0),
    (0, -1, 1.0),
    (-1, -1, std::f64::consts::SQRT_2),
    (-1, 1, std::f64::consts::SQRT_2),
    (1, -1, std::f64::consts::SQRT_2),
    (1, 1, std::f64::consts::SQRT_2),
];

/// Weight of the A* heuristic on the Euclidean distance (grid units).
pub const HEURISTIC_WEIGHT: f64 = 1.5;

/// The A* path of the scene: grid cell positions from the start cell to the cell
/// before the goal cell, at z = start z.
pub fn astar_path(scene: &Scene) -> Result<Vec<Vec3>, GuessError> {
    astar_corridor_path(scene, 0)
}

/// Radius (in grid cells) of the band around a corridor whose cells the next
/// alternative corridor pays extra for.
pub const CORRIDOR_BAND_CELLS: f64 = 3.0;

/// Extra cost factor of a move into a cell of the band of a previous corridor: the
/// move costs `1 + CORRIDOR_PENALTY` times its length per band it enters.
pub const CORRIDOR_PENALTY: f64 = 2.0;

/// The `corridor`-th A* path of the scene (0 = [`astar_path`]'s). Corridor k ≥ 1 is
/// the A* path on the same grid after the cells within [`CORRIDOR_BAND_CELLS`] of
/// each of the corridors 0…k−1 were made expensive (a move into such a cell costs
/// `1 + CORRIDOR_PENALTY` times more per band): the path goes round the obstacles
/// on another side, or through another gap, when that detour is cheaper than
/// following the previous corridors; otherwise it stays close to them. The cells
/// near the start and the goal, which every path must cross, are penalised alike,
/// which does not change the choice.
pub fn astar_corridor_path(scene: &Scene, corridor: usize) -> Result<Vec<Vec3>, GuessError> {
    let grid = Grid::new(scene);
    let start = grid.index([scene.start[0], scene.start[1]]);
    let goal = {
        let g = scene.goal.position;
        grid.index([g[0], g[1]])
    };
    let no_path = GuessError::NoPath {
        resolution: scene.guess.resolution,
        clearance: scene.guess.clearance,
    };
    let mut penalty = vec![0.0; grid.blocked.len()];
    let mut cells =
        astar_cells_penalised(&grid, start, goal, None).ok_or_else(|| no_path.clone())?;
    for _ in 0..corridor {
        penalise_band(&grid, &cells, &mut penalty);
        cells = astar_cells_penalised(&grid, start, goal, Some(&penalty))
            .ok_or_else(|| no_path.clone())?;
    }
    let z = scene.start[2];
    let n = cells.len();
    // Drop the goal cell, as the authors' code does.
    Ok(cells[..n.saturating_sub(1)]
        .iter()
        .map(|&[i, j]| {
            let p = grid.position(i, j);
            [p[0], p[1], z]
        })
        .collect())
}

/// Adds [`CORRIDOR_PENALTY`] once to every cell within [`CORRIDOR_BAND_CELLS`] of
/// some cell of `cells`.
fn penalise_band(grid: &Grid, cells: &[[usize; 2]], penalty: &mut [f64]) {
    let [nx, ny] = grid.size;
    let r = CORRIDOR_BAND_CELLS;
    let reach = r.ceil() as i64;
    let mut in_band = vec![false; penalty.len()];
    for &[ci, cj] in cells {
        for di in -reach..=reach {
            for dj in -reach..=reach {
                let (i, j) = (ci as i64 + di, cj as i64 + dj);
                if i < 0 || j < 0 || i as usize >= nx || j as usize >= ny {
                    continue;
                }
                if ((di * di + dj * dj) as f64).sqrt() <= r {
                    in_band[i as usize * ny + j as usize] = true;
                }
            }
        }
    }
    for (p, b) in penalty.iter_mut().zip(in_band) {
        if b {
            *p += CORRIDOR_PENALTY;
        }
    }
}

/// Weighted A* on the grid from `start` to `goal` (cell indices); the cells from the
/// start to the goal, both included, or `None` when the goal is unreachable. The
/// start cell is not checked for being free (as in the authors' code).
pub fn astar_cells(grid: &Grid, start: [i64; 2], goal: [i64; 2]) -> Option<Vec<[usize; 2]>> {
    astar_cells_penalised(grid, start, goal, None)
}

/// As [`astar_cells`], a move into cell `c` costing `1 + penalty[c]` times its
/// length (`penalty` indexed as [`Grid::blocked`], entries ≥ 0; `None` = no
/// penalty, the authors' costs).
pub fn astar_cells_penalised(
    grid: &Grid,
    start: [i64; 2],
    goal: [i64; 2],
    penalty: Option<&[f64]>,
) -> Option<Vec<[usize; 2]>> {
    let [nx, ny] = grid.size;
    if penalty.is_some_and(|p| p.len() != nx * ny) {
        return None;
    }
    if start[0] < 0 || start[1] < 0 || start[0] as usize >= nx || start[1] as usize >= ny {
        return None;
    }
    if !grid.is_free(goal[0], goal[1]) {
        return None;
    }
    let id = |i: i64, j: i64| i as usize * ny + j as usize;
    let h = |i: i64, j: i64| HEURISTIC_WEIGHT * ((goal[0] - i) as f64).hypot((goal[1] - j) as f64);
    let total = nx * ny;
    let mut best_g = vec![f64::INFINITY; total];
    let mut parent = vec![usize::MAX; total];
    let mut closed = vec![false; total];
    let mut order = vec![u64::MAX; total];
    let mut next_order = 0u64;
    let mut heap = BinaryHeap::new();
    let s = id(start[0], start[1]);
    best_g[s] = 0.0;
    order[s] = 0;
    next_order += 1;
    heap.push(Open {
        f: h(start[0], start[1]),
        order: 0,
        cell: s,
        g: 0.0,
    });
    let g_id = id(goal[0], goal[1]);
    while let Some(Open { cell, g, .. }) = heap.pop() {
        if closed[cell] || g > best_g[cell] {
            continue; // a stale entry
        }
        if cell == g_id {
            let mut path = vec![[cell / ny, cell % ny]];
            let mut c = cell;
            while parent[c] != usize::MAX {
                c = parent[c];
                path.push([c / ny, c % ny]);
            }
            path.reverse();
            return Some(path);
        }
        closed[cell] = true;
        let (ci, cj) = ((cell / ny) as i64, (cell % ny) as i64);
        for (di, dj, cost) in MOVES {
            let (ni, nj) = (ci + di, cj + dj);
            if !grid.is_free(ni, nj) {
                continue;
            }
            let nid = id(ni, nj);
            if closed[nid] {
                continue;
            }
            let ng = match penalty {
                Some(p) => g + cost * (1.0 + p[nid]),
                None => g + cost,
            };
            if ng < best_g[nid] {
                if order[nid] == u64::MAX {
                    order[nid] = next_order;
                    next_order += 1;
                }
                best_g[nid] = ng;
                parent[nid] = cell;
                heap.push(Open {
                    f: ng + h(ni, nj),
                    order: order[nid],
                    cell: nid,
                    g: ng,
                });
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{parse_scene, SceneSource};
    use std::path::Path;

    fn scene(name: &str) -> Scene {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../scenes")
            .join(format!("{name}.toml"));
        crate::scene::load_scene(path).unwrap()
    }

    /// Panics if the cell `p` lies inside the xy footprint of `o` (some z puts it
    /// inside the polytope).
    fn assert_outside_footprint(name: &str, p: &Vec3, o: &crate::scene::Obstacle) {
        let inside = (0..=40).any(|k| {
            let z = -5.0 + 0.25 * k as f64;
            o.max_violation([p[0], p[1], z]) < 0.0
        });
        assert!(
            !inside,
            "{name}: {p:?} inside the footprint of `{}`",
            o.name
        );
    }

    /// Every A* scene, the gap scenes included, whose 0.05 m clearance leaves holes in
    /// the authors' band of outline samples: no path cell lies inside a footprint.
    #[test]
    fn astar_never_crosses_a_footprint() {
        for name in [
            "maze_1", "maze_2", "maze_3", "maze_4", "maze_6", "maze_7", "maze_8", "gap_9", "gap_10",
        ] {
            let s = scene(name);
            for p in astar_path(&s).unwrap() {
                for o in &s.obstacles {
                    assert_outside_footprint(name, &p, o);
                }
            }
        }
    }

    #[test]
    fn astar_avoids_footprints_starts_at_start_and_ends_next_to_goal() {
        for name in [
            "maze_1", "maze_2", "maze_3", "maze_4", "maze_6", "maze_7", "maze_8",
        ] {
            let s = scene(name);
            let path = astar_path(&s).unwrap();
            assert!(path.len() > 2, "{name}: path of {} cells", path.len());
            assert_eq!(path[0], s.start, "{name}: does not start at the start");
            let last = path[path.len() - 1];
            let g = s.goal.position;
            let cheb = (last[0] - g[0]).abs().max((last[1] - g[1]).abs());
            let res = s.guess.resolution;
            assert!(
                cheb <= res * (1.0 + 1e-9) && cheb > 0.0,
                "{name}: last cell {last:?} is not a neighbour of the goal {g:?}"
            );
            // Every cell is farther than the clearance from every outline point,
            // and (z ignored) outside every footprint.
            for p in &path[1..] {
                assert_eq!(p[2], s.start[2]);
                for o in &s.obstacles {
                    for q in footprint_outline_points(o) {
                        let d = (p[0] - q[0]).hypot(p[1] - q[1]);
                        assert!(
                            d > s.guess.clearance,
                            "{name}: {p:?} within {d} of `{}`",
                            o.name
                        );
                    }
                    assert_outside_footprint(name, p, o);
                }
            }
            // Consecutive cells are 8-neighbours.
            for w in path.windows(2) {
                let step = (w[1][0] - w[0][0]).abs().max((w[1][1] - w[0][1]).abs());
                assert!((step - res).abs() < 1e-9, "{name}: jump {w:?}");
            }
        }
    }

    #[test]
    fn box_outline_matches_the_authors_sampling() {
        // A 0.25 × 0.2 box from (0, 0): x-edges get floor(2.5) + 1 = 3 points
        // (0, 0.1, 0.2), y-edges floor(2) + 1 = 3 points (0, 0.1, 0.2).
        let o = Obstacle::from_box("b", [0.125, 0.1, 0.0], [0.25, 0.2, 1.0], [0.0; 3]);
        let pts = footprint_outline_points(&o);
        assert_eq!(pts.len(), 12);
        let has = |x: f64, y: f64| {
            pts.iter()
                .any(|p| (p[0] - x).abs() < 1e-9 && (p[1] - y).abs() < 1e-9)
        };
        for x in [0.0, 0.1, 0.2] {
            assert!(has(x, 0.0) && has(x, 0.2), "x-edge point {x}");
        }
        for y in [0.0, 0.1, 0.2] {
            assert!(has(0.0, y) && has(0.25, y), "y-edge point {y}");
        }
        // The x-edge stops short at 0.2; the corner (0.25, 0) comes from the y-edge.
        assert!(has(0.25, 0.0));
        assert!(!has(0.3, 0.0));
    }

    #[test]
    fn resampling_endpoints_and_linearity() {
        let path = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 2.0, 0.0]];
        let n = 9;
        let p = resample(&path, n);
        assert_eq!(p.len(), n + 1);
        assert_eq!(p[0], path[0]);
        // Parameters 0, 5, 10 for the three points; knot 9 is 9/10 of the way... on
        // the second segment: (9 − 5)/5 = 0.8 of the way from (1,0) to (1,2).
        assert!((p[9][1] - 1.6).abs() < 1e-12, "{:?}", p[9]);
        assert!((p[5][0] - 1.0).abs() < 1e-12 && p[5][1].abs() < 1e-12);
        assert!((p[2][0] - 0.4).abs() < 1e-12);
    }

    #[test]
    fn code_velocity_initialisation() {
        let p = vec![[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.3, 0.1, 0.0]];
        let v = finite_difference_velocities(&p, NOMINAL_DT);
        assert_eq!(v.len(), 3);
        assert!((v[0][0] - 1.0).abs() < 1e-12);
        assert!((v[1][0] - 2.0).abs() < 1e-12 && (v[1][1] - 1.0).abs() < 1e-12);
        assert_eq!(v[2], v[1]);
    }

    #[test]
    fn guess_shapes_and_defaults() {
        let s = scene("maze_2");
        let g = initial_guess(&s, &GuessOptions::default()).unwrap();
        let n = s.planner.knots;
        assert_eq!(g.positions.len(), n + 1);
        assert_eq!(g.velocities.len(), n + 1);
        assert_eq!(g.accelerations.len(), n + 1);
        assert_eq!(g.jerks.len(), n);
        assert_eq!(g.dt, vec![0.09; n]);
        assert_eq!(g.positions[0], s.start);
        assert!(g.accelerations.iter().all(|a| *a == [0.0; 3]));
        let zero = initial_guess(
            &s,
            &GuessOptions {
                velocity_init: Some(VelocityInit::Zero),
                ..Default::default()
            },
        )
        .unwrap();
        assert!(zero.velocities.iter().all(|v| *v == [0.0; 3]));
        assert_eq!(zero.positions, g.positions);
    }

    #[test]
    fn same_seed_same_guess_other_seed_other_guess() {
        let s = scene("maze_1");
        let with = |seed| {
            initial_guess(
                &s,
                &GuessOptions {
                    seed: Some(seed),
                    ..Default::default()
                },
            )
            .unwrap()
        };
        let plain = initial_guess(&s, &GuessOptions::default()).unwrap();
        let (a, b, c) = (with(7), with(7), with(8));
        assert_eq!(a, b);
        assert_ne!(a.positions, c.positions);
        assert_ne!(a.positions, plain.positions);
        let n = s.planner.knots;
        assert_eq!(a.positions[0], plain.positions[0]);
        assert_eq!(a.positions[n], plain.positions[n]);
        let half = PERTURBATION_CELLS * s.guess.resolution;
        for (p, q) in a.positions.iter().zip(&plain.positions) {
            assert!((p[0] - q[0]).abs() <= half && (p[1] - q[1]).abs() <= half);
            assert_eq!(p[2], q[2], "A* guesses keep z");
        }
    }

    #[test]
    fn waypoints_method_goes_through_the_waypoints() {
        let s = scene("maze_5");
        let g = initial_guess(&s, &GuessOptions::default()).unwrap();
        assert_eq!(g.path, s.guess.waypoints);
        let n = s.planner.knots;
        let p = resample(&s.guess.waypoints, n);
        assert_eq!(g.positions, p);
        // Second waypoint at parameter (N + 1)/4.
        assert!(g.positions.iter().any(|q| q[2] > 1.0));
    }

    #[test]
    fn alternative_corridors_are_valid_paths_and_corridor_0_is_astar() {
        for name in ["maze_1", "maze_2", "maze_4", "maze_7"] {
            let s = scene(name);
            let first = astar_path(&s).unwrap();
            assert_eq!(astar_corridor_path(&s, 0).unwrap(), first);
            for c in 1..=3 {
                let path = astar_corridor_path(&s, c).unwrap();
                assert_eq!(path[0], s.start, "{name} corridor {c}");
                let res = s.guess.resolution;
                for w in path.windows(2) {
                    let step = (w[1][0] - w[0][0]).abs().max((w[1][1] - w[0][1]).abs());
                    assert!((step - res).abs() < 1e-9, "{name} corridor {c}: jump {w:?}");
                }
                for p in &path[1..] {
                    for o in &s.obstacles {
                        assert_outside_footprint(name, p, o);
                    }
                }
            }
        }
        // maze_2 has another way round: corridor 1 leaves the band of corridor 0.
        let s = scene("maze_2");
        let (a, b) = (astar_path(&s).unwrap(), astar_corridor_path(&s, 1).unwrap());
        let far = b.iter().any(|p| {
            a.iter().all(|q| {
                (p[0] - q[0]).hypot(p[1] - q[1]) > CORRIDOR_BAND_CELLS * s.guess.resolution
            })
        });
        assert!(far, "corridor 1 stays in the band of corridor 0");
    }

    #[test]
    fn initial_dt_override_and_its_validation() {
        let s = scene("maze_7");
        let g = initial_guess(
            &s,
            &GuessOptions {
                initial_dt: Some(0.05),
                ..Default::default()
            },
        )
        .unwrap();
        assert!(g.dt.iter().all(|&d| d == 0.05));
        for bad in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            let e = initial_guess(
                &s,
                &GuessOptions {
                    initial_dt: Some(bad),
                    ..Default::default()
                },
            )
            .unwrap_err();
            assert!(matches!(e, GuessError::InvalidInitialDt(_)), "{bad}");
        }
    }

    #[test]
    fn unreachable_goal_is_an_error() {
        let text = r#"format = "polyfly-scene/1"
[start]
position = [0.0, 0.0, 0.0]
[goal]
position = [3.0, 0.0, 0.0]
[limits]
position_min = [-1.0, -1.0, 0.0]
position_max = [4.0, 1.0, 0.5]
[[obstacle]]
center = [1.5, 0.0, 0.0]
size = [0.2, 2.2, 3.0]
"#;
        let s = parse_scene(text, Path::new("wall.toml"), SceneSource::Toml).unwrap();
        let err = initial_guess(&s, &GuessOptions::default()).unwrap_err();
        assert!(matches!(err, GuessError::NoPath { .. }));
        assert!(err.to_string().contains("planner.guess.clearance"));
    }
}

//! Where every variable and row of the planning NLP lives, and their names.
//!
//! The order is stage-wise: for each knot `k < N` the state `x_k` (9), the jerk
//! `u_k` (3), the step `dt_k`, then the OBCA multipliers of that knot (for each
//! active (obstacle, part): `λ_O` then `λ_B`), then those of the interior
//! samples of step `k` (at `τ = s·dt_k`, [`InteriorSample`]); the last knot's
//! state `x_N` ends the vector. Rows follow the same order (see [`RowKind`]).

use super::data::{DtChangeForm, NlpData};

/// A collision block inside a step: obstacle `obstacle` against part `part` at
/// `τ = fraction · dt_step` into step `step` (continuous safety).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InteriorSample {
    /// Step index `k < N`.
    pub step: usize,
    /// Obstacle index (scene order).
    pub obstacle: usize,
    /// Body part index (order of [`NlpData::parts`]).
    pub part: usize,
    /// `s ∈ (0, 1)`: where in the step the block sits.
    pub fraction: f64,
}

/// A state-bound row inside a step (continuous safety): inner Bernstein control
/// point `point` of axis `axis` in step `step` (see
/// [`polyfly_dynamics::zoh_inner_control_points`]: 0 and 1 position, 2 velocity),
/// held within the bounds of the knots, so that the bound holds over the step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct HullRow {
    /// Step index `k < N`.
    pub step: usize,
    /// Axis 0, 1, 2 (x, y, z).
    pub axis: usize,
    /// 0 or 1: position control points; 2: the velocity control point.
    pub point: usize,
}

/// The collision rows and multipliers of one (knot or interior time, obstacle, part).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionBlock {
    /// Knot index `k < N` (for an interior block: its step).
    pub knot: usize,
    /// `0` at the knot; `s ∈ (0, 1)` for an interior block at `τ = s·dt_k`.
    pub fraction: f64,
    /// Obstacle index (scene order).
    pub obstacle: usize,
    /// Body part index (order of [`NlpData::parts`]).
    pub part: usize,
    /// Index of the first obstacle multiplier `λ_O` (one per obstacle row).
    pub lam_o: usize,
    /// Index of the first body multiplier `λ_B` (6, faces +z, −z, +x, −x, +y, −y).
    pub lam_b: usize,
    /// Row of the distance constraint; the 3 rotation rows follow, then the norm row.
    pub row: usize,
}

/// What one constraint row is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RowKind {
    /// `X[j,0] = start_j` (9 rows; the redundant `a_xy,0` duplicates are not added).
    Start(usize),
    /// `U[j,0] = 0` (only for a start at rest, [`NlpData::start_motion`] = 0).
    JerkFirst(usize),
    /// `U[j,N−1] = 0`.
    JerkLast(usize),
    /// Bound on `dt_k − dt_{k−1}` at step `k ≥ 1`.
    DtChange(usize),
    /// OBCA distance `−b_B·λ_B + (A_O t − b_O)·λ_O ≥ β` of block `i` (block `i`'s
    /// 3 rotation rows and its norm row follow).
    Dist(usize),
    /// OBCA rotation equality, body axis `j`, of block `i`: `(A_Bᵀλ_B + Rᵀ A_Oᵀλ_O)_j = 0`.
    Rot(usize, usize),
    /// OBCA dual norm `‖A_Oᵀλ_O‖² ≤ 1` of block `i`.
    Norm(usize),
    /// State bound inside step `k`: control point `point` of axis `axis`
    /// ([`HullRow`]), `(k, axis, point)`.
    Hull(usize, usize, usize),
    /// ZOH dynamics `X[j,k+1] − Φ_j(X_k, U_k, dt_k) = 0` (component `j`, step `k`).
    Dyn(usize, usize),
    /// `X[j,N] = goal_j` (all 9, when the goal tolerance is 0).
    GoalEq(usize),
    /// Rest at the goal: `v_N = 0` (j = 3, 4, 5) and `a_x,N = a_y,N = 0` (j = 6, 7).
    Rest(usize),
}

/// Index maps of the NLP.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Number of steps `N` (knots `0..=N`).
    pub steps: usize,
    /// First variable of each knot `0..=N` (the state `x_k`).
    pub knot_start: Vec<usize>,
    /// The collision blocks, in knot order.
    pub blocks: Vec<CollisionBlock>,
    /// Range of [`Layout::blocks`] of each knot `0..N`.
    pub knot_blocks: Vec<std::ops::Range<usize>>,
    /// Kind of every row, in row order.
    pub rows: Vec<RowKind>,
    /// Number of variables.
    pub n: usize,
}

impl Layout {
    /// Index of state component `j` (0..9: p, v, a) at knot `k` (0..=N).
    #[inline]
    pub fn x(&self, k: usize, j: usize) -> usize {
        self.knot_start[k] + j
    }
    /// Index of jerk component `j` on step `k` (0..N).
    #[inline]
    pub fn u(&self, k: usize, j: usize) -> usize {
        self.knot_start[k] + 9 + j
    }
    /// Index of `dt_k` (0..N).
    #[inline]
    pub fn dt(&self, k: usize) -> usize {
        self.knot_start[k] + 12
    }
    /// Number of rows.
    pub fn m(&self) -> usize {
        self.rows.len()
    }

    /// Builds the layout. `active(k, m)` says whether obstacle `m` is constrained
    /// at knot `k`; `interior` adds blocks inside steps and `hull` state-bound
    /// rows inside steps (any order).
    pub fn new(
        data: &NlpData,
        active: &dyn Fn(usize, usize) -> bool,
        interior: &[InteriorSample],
        hull: &[HullRow],
    ) -> Self {
        let n_knots = data.knots;
        let mut knot_start = Vec::with_capacity(n_knots + 1);
        let mut blocks = Vec::new();
        let mut knot_blocks = Vec::with_capacity(n_knots);
        let mut rows = Vec::new();
        let mut next = 0usize;
        for k in 0..n_knots {
            knot_start.push(next);
            next += 13;
            if k == 0 {
                rows.extend((0..9).map(RowKind::Start));
                // A start from rest starts with zero jerk (the authors' rows); a
                // re-plan in flight keeps whatever jerk the plan needs.
                if data.start_at_rest() {
                    rows.extend((0..3).map(RowKind::JerkFirst));
                }
            }
            if k == n_knots - 1 && n_knots > 1 {
                rows.extend((0..3).map(RowKind::JerkLast));
            }
            if k >= 1 && data.dt_max_change > 0.0 {
                rows.push(RowKind::DtChange(k));
            }
            let first = blocks.len();
            // One block: its multipliers in this stage, its 5 rows in order.
            let mut push_block = |fraction: f64, obstacle: usize, part: usize| {
                let index = blocks.len();
                let lam_o = next;
                next += data.obstacles[obstacle].normals.len();
                let lam_b = next;
                next += 6;
                let row = rows.len();
                rows.push(RowKind::Dist(index));
                rows.extend((0..3).map(|j| RowKind::Rot(index, j)));
                rows.push(RowKind::Norm(index));
                blocks.push(CollisionBlock {
                    knot: k,
                    fraction,
                    obstacle,
                    part,
                    lam_o,
                    lam_b,
                    row,
                });
            };
            for m in 0..data.obstacles.len() {
                if active(k, m) {
                    for part in 0..data.parts.len() {
                        push_block(0.0, m, part);
                    }
                }
            }
            for sample in interior.iter().filter(|s| s.step == k) {
                push_block(sample.fraction, sample.obstacle, sample.part);
            }
            knot_blocks.push(first..blocks.len());
            rows.extend((0..9).map(|j| RowKind::Dyn(j, k)));
            let mut step_hull: Vec<&HullRow> = hull.iter().filter(|h| h.step == k).collect();
            step_hull.sort();
            step_hull.dedup();
            rows.extend(step_hull.iter().map(|h| RowKind::Hull(k, h.axis, h.point)));
        }
        knot_start.push(next);
        next += 9;
        if data.goal_tolerance == 0.0 {
            rows.extend((0..9).map(RowKind::GoalEq));
        } else {
            rows.extend((3..8).map(RowKind::Rest));
        }
        Layout {
            steps: n_knots,
            knot_start,
            blocks,
            knot_blocks,
            rows,
            n: next,
        }
    }

    /// Name of variable `i`, e.g. `X[3,12]`, `dt[4]`, `lamO[wall1,quad,2,7]`.
    pub fn variable_name(&self, data: &NlpData, i: usize) -> Option<String> {
        if i >= self.n {
            return None;
        }
        let k = self.knot_start.partition_point(|&s| s <= i) - 1;
        let off = i - self.knot_start[k];
        if k == self.steps || off < 9 {
            return Some(format!("X[{off},{k}]"));
        }
        if off < 12 {
            return Some(format!("U[{},{k}]", off - 9));
        }
        if off == 12 {
            return Some(format!("dt[{k}]"));
        }
        let range = self.knot_blocks[k].clone();
        let block_pos = self.blocks[range].partition_point(|b| b.lam_o <= i);
        let b = self.blocks[self.knot_blocks[k].start + block_pos - 1];
        let obstacle = &data.obstacles[b.obstacle].name;
        let part = &data.parts[b.part].name;
        let at = block_time(&b);
        Some(if i < b.lam_b {
            format!("lamO[{obstacle},{part},{},{at}]", i - b.lam_o)
        } else {
            format!("lamB[{obstacle},{part},{},{at}]", i - b.lam_b)
        })
    }

    /// Name of row `j`, e.g. `dyn[4,12]`, `obca_dist[wall1,quad,7]`.
    pub fn row_name(&self, data: &NlpData, j: usize) -> Option<String> {
        let kind = *self.rows.get(j)?;
        let block = |i: usize| {
            let b = self.blocks[i];
            (
                &data.obstacles[b.obstacle].name,
                &data.parts[b.part].name,
                block_time(&b),
            )
        };
        Some(match kind {
            RowKind::Start(c) => format!("start[{c}]"),
            RowKind::JerkFirst(c) => format!("jerk_first[{c}]"),
            RowKind::JerkLast(c) => format!("jerk_last[{c}]"),
            RowKind::DtChange(k) => match data.dt_change_form {
                DtChangeForm::Squared => format!("dt_change_sq[{k}]"),
                DtChangeForm::Linear => format!("dt_change[{k}]"),
            },
            RowKind::Dist(i) => {
                let (o, p, k) = block(i);
                format!("obca_dist[{o},{p},{k}]")
            }
            RowKind::Rot(i, c) => {
                let (o, p, k) = block(i);
                format!("obca_rot[{o},{p},{c},{k}]")
            }
            RowKind::Norm(i) => {
                let (o, p, k) = block(i);
                format!("obca_norm[{o},{p},{k}]")
            }
            RowKind::Dyn(c, k) => format!("dyn[{c},{k}]"),
            RowKind::Hull(k, axis, point) => format!("hull[{point},{axis},{k}]"),
            RowKind::GoalEq(c) => format!("goal[{c}]"),
            RowKind::Rest(c) => format!("rest_goal[{c}]"),
        })
    }
}

/// The time label of a block in names: `k` at a knot, `k+s` inside step `k`.
fn block_time(b: &CollisionBlock) -> String {
    if b.fraction == 0.0 {
        b.knot.to_string()
    } else {
        format!("{}+{}", b.knot, b.fraction)
    }
}

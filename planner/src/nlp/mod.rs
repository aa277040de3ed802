//! The PolyFly time-optimal planning NLP, exactly as the authors coded it
//! (formulation §4), transcribed onto the solver's [`NlpProblem`] interface.
//!
//! Variables (stage-wise, see [`layout`]): the payload state `X` (9 × (N+1):
//! position, velocity, acceleration), the jerk `U` (3 × N), the step durations
//! `dt` (N), and per (knot `k < N`, obstacle, part) the OBCA multipliers `λ_O`
//! (one per obstacle row) and `λ_B` (6).
//!
//! Rows: `X_0 = start`; `U_0 = U_{N−1} = 0`; the `dt` change bound; the OBCA rows
//! of every active (knot, obstacle, part); the exact zero-order-hold dynamics;
//! the rest conditions at the goal. State, jerk, `dt`, terminal-box and `λ ≥ 0`
//! bounds are variable bounds, which gives the same feasible set as the authors'
//! rows with a better-posed NLP (no rows duplicating a bound).
//!
//! Every equation comes from the crate that owns it: the zero-order-hold step
//! and its closed-form derivatives from `polyfly-dynamics`
//! ([`polyfly_dynamics::zoh_step`], [`polyfly_dynamics::zoh_jacobian`],
//! [`polyfly_dynamics::zoh_weighted_hessian`]), the OBCA rows of a box and their
//! closed-form derivatives from `polyfly-geometry` ([`BoxObcaBlock`]) on the pose
//! jets of [`pose`] (the dynamics crate's quasi-static map on dual numbers), the
//! cost from [`objective`]. This module only places them in the layout.
//!
//! With continuous safety, collision blocks may also sit inside a step (at
//! `τ = s·dt_k`, [`InteriorSample`]): their pose is a function of the whole step
//! `(x_k, u_k, dt_k)` through the exact polynomial motion.

// Index loops over 3-vectors mirror the formulas (∂/∂a_l, row d) more clearly than iterators.
#![allow(clippy::needless_range_loop)]

pub mod data;
pub mod layout;
pub mod models;
pub mod objective;
pub mod pose;

pub use data::{ActivationRule, BodyPart, BodyRotation, DtChangeForm, NlpData, ObstacleData};
pub use layout::{CollisionBlock, HullRow, InteriorSample, Layout, RowKind};
pub use models::{RobotModel, UnknownModel};

use polyfly_dynamics::{zoh_inner_control_points, zoh_jacobian, zoh_step, zoh_weighted_hessian};
use polyfly_geometry::{BlockVar, BoxObcaBlock, PoseJet};
use polyfly_solver::ad::Dual2;
use polyfly_solver::{EvalError, InitialMultipliers, NlpDims, NlpProblem, SparsityPattern};
use pose::INTERIOR_THETA;

/// How much more than the margin (m) the collision rows inside a step ask for:
/// the motion between two of them then stays above the margin less the
/// continuous-safety tolerance, so that constraint generation ends in few rounds
/// (measured on the 12 bundled scenes: 2 mm left sub-millimetre sags beside the
/// samples that took up to 3 more rounds; 5 mm costs +0.2…1.8 % of T).
pub const INTERIOR_LIFT: f64 = 5e-3;

/// The planning NLP: data, layout, starting point and the pose-jet caches.
#[derive(Clone, Debug)]
pub struct PlanningNlp {
    data: NlpData,
    layout: Layout,
    x0: Vec<f64>,
    multipliers: Option<InitialMultipliers>,
    /// `(p_k, a_k)` the knot jets were taken at, per knot (`NaN` before the first).
    knot_at: Vec<[f64; 6]>,
    /// Pose jets at the knots, `k · parts + part`.
    knot_jets: Vec<PoseJet<3>>,
    /// The blocks inside steps (indices into `layout.blocks`), their jets and the
    /// step variables (`x_k, u_k, dt_k`) those were taken at.
    interior: Vec<usize>,
    interior_jets: Vec<PoseJet<INTERIOR_THETA>>,
    interior_at: Vec<[f64; 13]>,
    /// For every block, its index in `interior` (`usize::MAX` at a knot).
    interior_of_block: Vec<usize>,
    /// First `Dyn` row of each step.
    dyn_row: Vec<usize>,
    /// The `DtChange` row of each step (`usize::MAX` if none).
    dt_row: Vec<usize>,
    /// The `Hull` rows of each step.
    hull_rows: Vec<Vec<usize>>,
}

/// Receives the entries of a sparse matrix in a fixed traversal order.
trait Sink {
    fn put(&mut self, row: usize, col: usize, value: f64);
}

struct PatternSink<'a>(&'a mut SparsityPattern);
impl Sink for PatternSink<'_> {
    #[inline]
    fn put(&mut self, row: usize, col: usize, _value: f64) {
        self.0.push(row, col);
    }
}

struct ValueSink<'a> {
    values: &'a mut [f64],
    pos: usize,
}
impl Sink for ValueSink<'_> {
    #[inline]
    fn put(&mut self, _row: usize, _col: usize, value: f64) {
        self.values[self.pos] = value;
        self.pos += 1;
    }
}

/// Lower-triangle adaptor: orders `(i, j)` as `(max, min)`.
struct Lower<'a, S: Sink>(&'a mut S);
impl<S: Sink> Lower<'_, S> {
    #[inline]
    fn put(&mut self, i: usize, j: usize, v: f64) {
        if i >= j {
            self.0.put(i, j, v)
        } else {
            self.0.put(j, i, v)
        }
    }
}

/// The global column of a block's local variable. At a knot `θ = a_k`; inside
/// step `k`, `θ = (v_k, a_k, u_k, dt_k)` (see [`pose`]).
#[inline]
/// The variables a hull row depends on: `(p_axis, v_axis, a_axis)` at knot `k`
/// and `dt_k`.
fn hull_columns(l: &Layout, k: usize, axis: usize) -> [usize; 4] {
    [l.x(k, axis), l.x(k, 3 + axis), l.x(k, 6 + axis), l.dt(k)]
}

fn block_column(l: &Layout, b: &CollisionBlock, v: BlockVar) -> usize {
    let k = b.knot;
    match v {
        BlockVar::Position(d) => l.x(k, d),
        BlockVar::Theta(t) if b.fraction == 0.0 => l.x(k, 6 + t),
        BlockVar::Theta(t) if t < 6 => l.x(k, 3 + t),
        BlockVar::Theta(t) if t < 9 => l.u(k, t - 6),
        BlockVar::Theta(_) => l.dt(k),
        BlockVar::LambdaObstacle(j) => b.lam_o + j,
        BlockVar::LambdaBody(f) => b.lam_b + f,
    }
}

impl PlanningNlp {
    /// Builds the NLP with collision rows at the knots (the paper's formulation).
    /// The starting point is 0 until [`PlanningNlp::set_initial_point`].
    pub fn new(data: NlpData) -> Self {
        Self::with_interior(data, &[])
    }

    /// Builds the NLP with collision rows at the knots and at the given interior
    /// samples of the steps (continuous safety).
    pub fn with_interior(data: NlpData, interior: &[InteriorSample]) -> Self {
        Self::with_samples(data, interior, &[])
    }

    /// The NLP with collision blocks (`interior`) and state-bound rows (`hull`)
    /// inside steps (continuous safety).
    pub fn with_samples(data: NlpData, interior: &[InteriorSample], hull: &[HullRow]) -> Self {
        let active = activation_mask(&data);
        let n_obs = data.obstacles.len();
        let layout = Layout::new(&data, &|k, m| active[k * n_obs + m], interior, hull);
        let mut dyn_row = vec![0; data.knots];
        let mut dt_row = vec![usize::MAX; data.knots];
        let mut hull_rows = vec![Vec::new(); data.knots];
        for (r, kind) in layout.rows.iter().enumerate() {
            match *kind {
                RowKind::Dyn(0, k) => dyn_row[k] = r,
                RowKind::DtChange(k) => dt_row[k] = r,
                RowKind::Hull(k, ..) => hull_rows[k].push(r),
                _ => {}
            }
        }
        let interior: Vec<usize> = (0..layout.blocks.len())
            .filter(|&i| layout.blocks[i].fraction != 0.0)
            .collect();
        let mut interior_of_block = vec![usize::MAX; layout.blocks.len()];
        for (j, &i) in interior.iter().enumerate() {
            interior_of_block[i] = j;
        }
        let n_parts = data.parts.len();
        let x0 = vec![0.0; layout.n];
        let mut nlp = PlanningNlp {
            knot_at: vec![[f64::NAN; 6]; data.knots],
            knot_jets: vec![PoseJet::identity(); data.knots * n_parts],
            interior_jets: vec![PoseJet::identity(); interior.len()],
            interior_at: vec![[f64::NAN; 13]; interior.len()],
            interior,
            interior_of_block,
            data,
            layout,
            x0,
            multipliers: None,
            dyn_row,
            dt_row,
            hull_rows,
        };
        let x0 = nlp.x0.clone();
        nlp.update_poses(&x0);
        nlp
    }

    /// The data the NLP was built from.
    pub fn data(&self) -> &NlpData {
        &self.data
    }
    /// The index maps.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }
    /// The starting point.
    pub fn initial_x(&self) -> &[f64] {
        &self.x0
    }
    /// Sets the starting point (length `n`).
    pub fn set_initial_point(&mut self, x0: Vec<f64>) {
        assert_eq!(
            x0.len(),
            self.layout.n,
            "starting point of the wrong length"
        );
        self.x0 = x0;
    }
    /// Sets (or clears) the initial multipliers handed to the solver.
    pub fn set_initial_multipliers(&mut self, m: Option<InitialMultipliers>) {
        self.multipliers = m;
    }

    /// A starting point from knot-wise states (N+1), jerks (N) and durations (N); every
    /// multiplier 0.
    pub fn pack_initial_point(
        &self,
        states: &[[f64; 9]],
        jerks: &[[f64; 3]],
        dts: &[f64],
    ) -> Vec<f64> {
        let l = &self.layout;
        let mut x = vec![0.0; l.n];
        for (k, s) in states.iter().enumerate().take(l.steps + 1) {
            x[l.x(k, 0)..l.x(k, 0) + 9].copy_from_slice(s);
        }
        for (k, u) in jerks.iter().enumerate().take(l.steps) {
            x[l.u(k, 0)..l.u(k, 0) + 3].copy_from_slice(u);
        }
        for (k, &dt) in dts.iter().enumerate().take(l.steps) {
            x[l.dt(k)] = dt;
        }
        x
    }

    /// The state at knot `k` of the vector `x`.
    pub fn state(&self, x: &[f64], k: usize) -> [f64; 9] {
        let i = self.layout.x(k, 0);
        std::array::from_fn(|j| x[i + j])
    }
    /// The jerk on step `k` of the vector `x`.
    pub fn jerk(&self, x: &[f64], k: usize) -> [f64; 3] {
        let i = self.layout.u(k, 0);
        std::array::from_fn(|j| x[i + j])
    }

    /// The payload position and acceleration at the time of block `b` in `x`
    /// (the knot state, or the exact ZOH state `τ = s·dt_k` into step `k`).
    pub fn block_payload(&self, x: &[f64], b: &CollisionBlock) -> ([f64; 3], [f64; 3]) {
        let mut s = self.state(x, b.knot);
        if b.fraction != 0.0 {
            let h = x[self.layout.dt(b.knot)] * b.fraction;
            s = zoh_step(&s, &self.jerk(x, b.knot), h);
        }
        ([s[0], s[1], s[2]], [s[6], s[7], s[8]])
    }

    /// Recomputes the pose jets whose inputs changed.
    fn update_poses(&mut self, x: &[f64]) {
        let g = self.data.gravity;
        let n_parts = self.data.parts.len();
        for k in 0..self.layout.steps {
            let i = self.layout.x(k, 0);
            let at: [f64; 6] = [x[i], x[i + 1], x[i + 2], x[i + 6], x[i + 7], x[i + 8]];
            if at != self.knot_at[k] {
                self.knot_at[k] = at;
                pose::knot_jets(
                    &self.data.parts,
                    &[at[0], at[1], at[2]],
                    &[at[3], at[4], at[5]],
                    g,
                    &mut self.knot_jets[k * n_parts..(k + 1) * n_parts],
                );
            }
        }
        for (j, &bi) in self.interior.iter().enumerate() {
            let b = self.layout.blocks[bi];
            let i = self.layout.x(b.knot, 0);
            let at: [f64; 13] = std::array::from_fn(|c| x[i + c]);
            if at != self.interior_at[j] {
                self.interior_at[j] = at;
                let s: [f64; 9] = std::array::from_fn(|c| at[c]);
                self.interior_jets[j] = pose::interior_jet(
                    &self.data.parts[b.part],
                    &s,
                    &[at[9], at[10], at[11]],
                    at[12],
                    b.fraction,
                    g,
                );
            }
        }
    }

    fn check_finite(x: &[f64]) -> Result<(), EvalError> {
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(EvalError::new(format!("variable {i} is not finite")));
        }
        Ok(())
    }

    /// The geometry block of collision block `b`.
    fn obca(&self, b: &CollisionBlock) -> BoxObcaBlock<'_> {
        let obs = &self.data.obstacles[b.obstacle];
        BoxObcaBlock::new(
            &obs.normals,
            &obs.offsets,
            &self.data.parts[b.part].half_extents,
        )
    }

    /// `λ_O` of block `b` in `x`.
    fn lambda_obstacle<'x>(&self, b: &CollisionBlock, x: &'x [f64]) -> &'x [f64] {
        &x[b.lam_o..b.lam_o + self.data.obstacles[b.obstacle].normals.len()]
    }

    /// The pose jet of a block at a knot.
    #[inline]
    fn knot_jet(&self, b: &CollisionBlock) -> &PoseJet<3> {
        &self.knot_jets[b.knot * self.data.parts.len() + b.part]
    }

    fn jacobian_traverse<S: Sink>(&self, x: &[f64], sink: &mut S) {
        let l = &self.layout;
        let n = l.steps;
        let mut zoh = zoh_jacobian(&[0.0; 9], &[0.0; 3], 0.0);
        for (r, kind) in l.rows.iter().enumerate() {
            match *kind {
                RowKind::Start(j) => sink.put(r, l.x(0, j), 1.0),
                RowKind::JerkFirst(j) => sink.put(r, l.u(0, j), 1.0),
                RowKind::JerkLast(j) => sink.put(r, l.u(n - 1, j), 1.0),
                RowKind::DtChange(k) => {
                    let (a, b) = (l.dt(k), l.dt(k - 1));
                    match self.data.dt_change_form {
                        DtChangeForm::Squared => {
                            let d = x[a] - x[b];
                            sink.put(r, b, -2.0 * d);
                            sink.put(r, a, 2.0 * d);
                        }
                        DtChangeForm::Linear => {
                            sink.put(r, b, -1.0);
                            sink.put(r, a, 1.0);
                        }
                    }
                }
                // The whole block (its 5 rows in order) at its first row.
                RowKind::Dist(i) => {
                    let b = &l.blocks[i];
                    let block = self.obca(b);
                    let lam = self.lambda_obstacle(b, x);
                    let put = |row: usize, v: BlockVar, value: f64| {
                        sink.put(b.row + row, block_column(l, b, v), value)
                    };
                    match self.interior_of_block[i] {
                        usize::MAX => block.jacobian(self.knot_jet(b), lam, put),
                        j => block.jacobian(&self.interior_jets[j], lam, put),
                    }
                }
                RowKind::Rot(..) | RowKind::Norm(_) => {}
                RowKind::Dyn(j, k) => {
                    // −∂Φ/∂(x_k, u_k, dt_k) of the residual x_{k+1} − Φ; the 9 rows
                    // of a step are consecutive, from j = 0.
                    if j == 0 {
                        zoh = zoh_jacobian(&self.state(x, k), &self.jerk(x, k), x[l.dt(k)]);
                    }
                    let jac = &zoh;
                    let d = j % 3;
                    sink.put(r, l.x(k + 1, j), 1.0);
                    sink.put(r, l.x(k, j), -1.0);
                    match j / 3 {
                        0 => {
                            sink.put(r, l.x(k, 3 + d), -jac.h);
                            sink.put(r, l.x(k, 6 + d), -jac.h2);
                            sink.put(r, l.u(k, d), -jac.h3);
                        }
                        1 => {
                            sink.put(r, l.x(k, 6 + d), -jac.h);
                            sink.put(r, l.u(k, d), -jac.h2);
                        }
                        _ => {
                            sink.put(r, l.u(k, d), -jac.h);
                        }
                    }
                    sink.put(r, l.dt(k), -jac.d_h[j]);
                }
                RowKind::GoalEq(j) | RowKind::Rest(j) => sink.put(r, l.x(n, j), 1.0),
                RowKind::Hull(k, axis, point) => {
                    let jet = self.hull_point(x, k, axis, point);
                    for (c, col) in hull_columns(l, k, axis).into_iter().enumerate() {
                        sink.put(r, col, jet.gradient()[c]);
                    }
                }
            }
        }
    }

    /// A hull row's control point with its derivatives by
    /// `(p_axis, v_axis, a_axis, dt_k)` ([`hull_columns`]).
    fn hull_point(&self, x: &[f64], k: usize, axis: usize, point: usize) -> Dual2<4> {
        let l = &self.layout;
        let seeds = Dual2::<4>::variables([
            x[l.x(k, axis)],
            x[l.x(k, 3 + axis)],
            x[l.x(k, 6 + axis)],
            x[l.dt(k)],
        ]);
        let mut state = [Dual2::<4>::constant(0.0); 9];
        for c in 0..3 {
            state[3 * c + axis] = seeds[c];
        }
        zoh_inner_control_points(&state, seeds[3])[axis][point]
    }

    fn hessian_traverse<S: Sink>(&self, x: &[f64], of: f64, y: &[f64], sink: &mut S) {
        let l = &self.layout;
        let data = &self.data;
        let n = l.steps;
        let w = objective::hessian_weights(data, of);
        let squared_dt = data.dt_change_form == DtChangeForm::Squared;
        let mut h = Lower(sink);
        for k in 0..n {
            objective::hessian_step(l, &w, k, |i, j, v| h.put(i, j, v));
            // dt change: cost α_td and the squared rows.
            let row_y = |kk: usize| {
                if kk < n && self.dt_row[kk] != usize::MAX && squared_dt {
                    y[self.dt_row[kk]]
                } else {
                    0.0
                }
            };
            let dt_pairs = (k >= 1) as usize + (k + 1 < n) as usize;
            let mut diag = w.dt_change * dt_pairs as f64;
            if k >= 1 {
                diag += 2.0 * row_y(k);
            }
            if k + 1 < n {
                diag += 2.0 * row_y(k + 1);
            }
            // Dynamics of step k: the residual is x_{k+1} − Φ, so −∇²(y·Φ).
            let r0 = self.dyn_row[k];
            let yk: [f64; 9] = std::array::from_fn(|j| y[r0 + j]);
            let zh = zoh_weighted_hessian(&yk, &self.state(x, k), &self.jerk(x, k), x[l.dt(k)]);
            for d in 0..3 {
                h.put(l.dt(k), l.x(k, 3 + d), -zh.h_v[d]);
                h.put(l.dt(k), l.x(k, 6 + d), -zh.h_a[d]);
                h.put(l.dt(k), l.u(k, d), -zh.h_u[d]);
            }
            diag -= zh.h_h;
            h.put(l.dt(k), l.dt(k), diag);
            if k >= 1 {
                h.put(l.dt(k), l.dt(k - 1), -w.dt_change - 2.0 * row_y(k));
            }
            // State-bound rows inside step k.
            for &r in &self.hull_rows[k] {
                if let RowKind::Hull(_, axis, point) = l.rows[r] {
                    let jet = self.hull_point(x, k, axis, point);
                    let cols = hull_columns(l, k, axis);
                    for p in 0..4 {
                        for q in 0..=p {
                            h.put(cols[p], cols[q], y[r] * jet.hessian_entry(p, q));
                        }
                    }
                }
            }
            // Collision blocks of knot k: the a_k a_k entries summed over its blocks.
            let mut aa = [[0.0; 3]; 3];
            let mut any_nonlinear = false;
            for bi in l.knot_blocks[k].clone() {
                let b = &l.blocks[bi];
                let block = self.obca(b);
                let lam = self.lambda_obstacle(b, x);
                let yb: [f64; 5] = std::array::from_fn(|r| y[b.row + r]);
                let mut put = |u: BlockVar, v: BlockVar, value: f64| {
                    h.put(block_column(l, b, u), block_column(l, b, v), value)
                };
                match self.interior_of_block[bi] {
                    usize::MAX => {
                        let jet = self.knot_jet(b);
                        any_nonlinear |= jet.depends_on_theta();
                        block.hessian(jet, lam, &yb, &mut aa, &mut put);
                    }
                    j => {
                        let jet = &self.interior_jets[j];
                        let mut tt = [[0.0; INTERIOR_THETA]; INTERIOR_THETA];
                        block.hessian(jet, lam, &yb, &mut tt, &mut put);
                        for p in 0..INTERIOR_THETA {
                            for q in 0..=p {
                                put(BlockVar::Theta(p), BlockVar::Theta(q), tt[p][q]);
                            }
                        }
                    }
                }
            }
            if any_nonlinear {
                for lm in 0..3 {
                    for mm in 0..=lm {
                        h.put(l.x(k, 6 + lm), l.x(k, 6 + mm), aa[lm][mm]);
                    }
                }
            }
        }
    }

    /// Largest violation of the rows at `x` (absolute, before any scaling), and the row.
    pub fn max_row_violation(&mut self, x: &[f64]) -> (f64, usize) {
        let m = self.layout.m();
        let mut g = vec![0.0; m];
        let (mut gl, mut gu) = (vec![0.0; m], vec![0.0; m]);
        let (mut xl, mut xu) = (vec![0.0; self.layout.n], vec![0.0; self.layout.n]);
        self.bounds(&mut xl, &mut xu, &mut gl, &mut gu);
        if self.eval_g(x, &mut g).is_err() {
            return (f64::INFINITY, 0);
        }
        let mut worst = (0.0, 0);
        for j in 0..m {
            let v = (gl[j] - g[j]).max(g[j] - gu[j]).max(0.0);
            if v > worst.0 {
                worst = (v, j);
            }
        }
        worst
    }
}

/// The authors' activation mask, `knots × obstacles` (row-major); all true without a rule.
fn activation_mask(data: &NlpData) -> Vec<bool> {
    let n_obs = data.obstacles.len();
    let n = data.knots;
    let Some(rule) = data.activation else {
        return vec![true; n * n_obs];
    };
    let dist = |a: [f64; 3], b: [f64; 3]| {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    let in_tube: Vec<bool> = data
        .obstacles
        .iter()
        .map(|o| {
            data.guess_positions.iter().any(|p| {
                dist(*p, o.center) < rule.tube_distance
                    || o.vertices.iter().any(|v| dist(*p, *v) < rule.tube_distance)
            })
        })
        .collect();
    let mut mask = vec![false; n * n_obs];
    for k in 0..n {
        let p = data.guess_positions.get(k).copied().unwrap_or(data.start);
        for (m, o) in data.obstacles.iter().enumerate() {
            mask[k * n_obs + m] = in_tube[m] && dist(p, o.center) <= rule.knot_distance;
        }
    }
    mask
}

impl NlpProblem for PlanningNlp {
    fn dims(&self) -> NlpDims {
        NlpDims {
            n: self.layout.n,
            m: self.layout.m(),
        }
    }

    fn bounds(&self, x_l: &mut [f64], x_u: &mut [f64], g_l: &mut [f64], g_u: &mut [f64]) {
        let l = &self.layout;
        let d = &self.data;
        let n = l.steps;
        x_l.fill(f64::NEG_INFINITY);
        x_u.fill(f64::INFINITY);
        for k in 0..n {
            // x_0 is fixed by the start rows: no bounds there (they would duplicate them).
            if k >= 1 {
                for j in 0..3 {
                    x_l[l.x(k, j)] = d.position_min[j];
                    x_u[l.x(k, j)] = d.position_max[j];
                    x_l[l.x(k, 3 + j)] = -d.velocity_max[j];
                    x_u[l.x(k, 3 + j)] = d.velocity_max[j];
                    x_l[l.x(k, 6 + j)] = -d.acceleration_max[j];
                    x_u[l.x(k, 6 + j)] = d.acceleration_max[j];
                }
            }
            // U_{N−1} is fixed by rows, and so is U_0 for a start at rest.
            if (k >= 1 || !d.start_at_rest()) && k + 1 < n {
                for j in 0..3 {
                    x_l[l.u(k, j)] = -d.jerk_max[j];
                    x_u[l.u(k, j)] = d.jerk_max[j];
                }
            }
            x_l[l.dt(k)] = d.dt_min;
            x_u[l.dt(k)] = d.dt_max;
        }
        for b in &l.blocks {
            let r = d.obstacles[b.obstacle].normals.len();
            x_l[b.lam_o..b.lam_o + r].fill(0.0);
            x_l[b.lam_b..b.lam_b + 6].fill(0.0);
        }
        if d.goal_tolerance > 0.0 {
            // Terminal box on p and a_z; v and a_xy are fixed by the rest rows.
            for j in [0usize, 1, 2, 8] {
                let goal = if j < 3 { d.goal[j] } else { 0.0 };
                let (mut lo, mut hi) = (goal - d.goal_tolerance, goal + d.goal_tolerance);
                if d.bound_last_knot {
                    let (box_lo, box_hi) = if j < 3 {
                        (d.position_min[j], d.position_max[j])
                    } else {
                        (-d.acceleration_max[2], d.acceleration_max[2])
                    };
                    lo = lo.max(box_lo);
                    hi = hi.min(box_hi);
                }
                x_l[l.x(n, j)] = lo;
                x_u[l.x(n, j)] = hi;
            }
        }
        for (r, kind) in l.rows.iter().enumerate() {
            let (lo, hi) = match *kind {
                RowKind::DtChange(_) => match d.dt_change_form {
                    DtChangeForm::Squared => (f64::NEG_INFINITY, d.dt_max_change.powi(2)),
                    DtChangeForm::Linear => (-d.dt_max_change, d.dt_max_change),
                },
                RowKind::Dist(i) if l.blocks[i].fraction != 0.0 => {
                    (d.margin + INTERIOR_LIFT, f64::INFINITY)
                }
                RowKind::Dist(_) => (d.margin, f64::INFINITY),
                RowKind::Norm(_) => (f64::NEG_INFINITY, 1.0),
                RowKind::Hull(_, axis, point) if point < 2 => {
                    (d.position_min[axis], d.position_max[axis])
                }
                RowKind::Hull(_, axis, _) => (-d.velocity_max[axis], d.velocity_max[axis]),
                _ => (0.0, 0.0),
            };
            g_l[r] = lo;
            g_u[r] = hi;
        }
    }

    fn initial_point(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.x0);
    }

    fn initial_multipliers(&self) -> Option<InitialMultipliers> {
        self.multipliers.clone()
    }

    fn jacobian_structure(&self) -> SparsityPattern {
        let mut p = SparsityPattern::default();
        let x0 = self.x0.clone();
        self.jacobian_traverse(&x0, &mut PatternSink(&mut p));
        p
    }

    fn hessian_structure(&self) -> SparsityPattern {
        let mut p = SparsityPattern::default();
        let x0 = self.x0.clone();
        let y = vec![1.0; self.layout.m()];
        self.hessian_traverse(&x0, 1.0, &y, &mut PatternSink(&mut p));
        p
    }

    fn prepare(&mut self, x: &[f64]) -> Result<(), EvalError> {
        Self::check_finite(x)?;
        self.update_poses(x);
        Ok(())
    }

    fn eval_f(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Self::check_finite(x)?;
        Ok(objective::value(&self.data, &self.layout, x))
    }

    fn eval_grad_f(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        Self::check_finite(x)?;
        objective::gradient(&self.data, &self.layout, x, grad);
        Ok(())
    }

    fn eval_g(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        Self::check_finite(x)?;
        self.update_poses(x);
        let l = &self.layout;
        let d = &self.data;
        let n = l.steps;
        let mut step = [0.0; 9];
        for (r, kind) in l.rows.iter().enumerate() {
            match *kind {
                RowKind::Start(j) => {
                    g[r] = x[l.x(0, j)]
                        - if j < 3 {
                            d.start[j]
                        } else {
                            d.start_motion[j - 3]
                        }
                }
                RowKind::JerkFirst(j) => g[r] = x[l.u(0, j)],
                RowKind::JerkLast(j) => g[r] = x[l.u(n - 1, j)],
                RowKind::DtChange(k) => {
                    let diff = x[l.dt(k)] - x[l.dt(k - 1)];
                    g[r] = match d.dt_change_form {
                        DtChangeForm::Squared => diff * diff,
                        DtChangeForm::Linear => diff,
                    };
                }
                // The whole block (its 5 rows) at its first row.
                RowKind::Dist(i) => {
                    let b = &l.blocks[i];
                    let block = self.obca(b);
                    let lam_o = self.lambda_obstacle(b, x);
                    let lam_b = &x[b.lam_b..b.lam_b + 6];
                    let rows = match self.interior_of_block[i] {
                        usize::MAX => block.values(self.knot_jet(b), lam_o, lam_b),
                        j => block.values(&self.interior_jets[j], lam_o, lam_b),
                    };
                    g[b.row..b.row + 5].copy_from_slice(&rows);
                }
                RowKind::Rot(..) | RowKind::Norm(_) => {}
                RowKind::Dyn(j, k) => {
                    if j == 0 {
                        step = zoh_step(&self.state(x, k), &self.jerk(x, k), x[l.dt(k)]);
                    }
                    g[r] = x[l.x(k + 1, j)] - step[j];
                }
                RowKind::GoalEq(j) => g[r] = x[l.x(n, j)] - if j < 3 { d.goal[j] } else { 0.0 },
                RowKind::Rest(j) => g[r] = x[l.x(n, j)],
                RowKind::Hull(k, axis, point) => {
                    g[r] = zoh_inner_control_points(&self.state(x, k), x[l.dt(k)])[axis][point];
                }
            }
        }
        Ok(())
    }

    fn eval_jac_g(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        Self::check_finite(x)?;
        self.update_poses(x);
        let mut sink = ValueSink { values, pos: 0 };
        self.jacobian_traverse(x, &mut sink);
        Ok(())
    }

    fn eval_h(
        &mut self,
        x: &[f64],
        obj_factor: f64,
        lambda: &[f64],
        values: &mut [f64],
    ) -> Result<(), EvalError> {
        Self::check_finite(x)?;
        self.update_poses(x);
        let mut sink = ValueSink { values, pos: 0 };
        self.hessian_traverse(x, obj_factor, lambda, &mut sink);
        Ok(())
    }

    fn variable_name(&self, i: usize) -> Option<String> {
        self.layout.variable_name(&self.data, i)
    }

    fn constraint_name(&self, j: usize) -> Option<String> {
        self.layout.row_name(&self.data, j)
    }
}

#[cfg(test)]
mod tests;

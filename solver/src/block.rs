//! Building an [`NlpProblem`] from small scalar-generic blocks: the stage-wise
//! structure of optimal control.
//!
//! A problem is a set of variables `x ∈ ℝⁿ`, constraint rows `g_l ≤ g(x) ≤ g_u`
//! and an objective `f(x)`, where
//!
//! ```text
//! g_r(x) = c_r + Σ a_rv x_v + Σ_blocks (outputs of the block that go to row r)
//! f(x)   = c   + Σ a_v  x_v + Σ_objective blocks  f_b(x_{V_b})
//! ```
//!
//! Each block reads a small fixed set of variables `V_b` (its inputs, `NI` of
//! them) and is written once, generically over [`Scalar`]. The helper evaluates it
//! with `f64` for values, with [`Dual<NI>`] for its dense `NO × NI` Jacobian, and
//! with [`Dual2<NI>`] on the weighted sum `Σ_k λ_{r_k} out_k` (objective blocks:
//! `obj_factor · f_b`) for its dense Lagrangian Hessian, seeding only the block's
//! own inputs. The sparsity patterns (union over blocks and linear terms,
//! deduplicated; lower triangle for the Hessian) and every block's slot map into
//! the value arrays are computed once by [`BlockNlpBuilder::build`].
//!
//! Blocks are evaluated in parallel (rayon) when there are many of them; each
//! block writes into its own buffer, then a sequential scatter in block order sums
//! the contributions, so the results do not depend on the number of threads.
//!
//! ```
//! use polyfly_solver::ad::Scalar;
//! use polyfly_solver::block::{BlockNlpBuilder, ConstraintBlock, ObjectiveBlock};
//! use polyfly_solver::NlpProblem;
//!
//! /// x0² + x1² (one output).
//! struct Circle;
//! impl ConstraintBlock<2, 1> for Circle {
//!     fn eval<S: Scalar>(&self, x: &[S; 2], out: &mut [S; 1]) {
//!         out[0] = x[0] * x[0] + x[1] * x[1];
//!     }
//! }
//! /// (x0 − 1)²
//! struct Dist;
//! impl ObjectiveBlock<1> for Dist {
//!     fn eval<S: Scalar>(&self, x: &[S; 1]) -> S {
//!         (x[0] - 1.0).sq()
//!     }
//! }
//!
//! # fn main() -> Result<(), polyfly_solver::block::BlockNlpError> {
//! let mut b = BlockNlpBuilder::new(2);
//! let rows = b.add_rows(&[f64::NEG_INFINITY], &[1.0])?; // x0² + x1² − x1 ≤ 1
//! b.add_constraint_block([0, 1], [rows.start], Circle)?;
//! b.add_linear(rows.start, 1, -1.0)?;
//! b.add_objective_block([0], Dist)?;
//! b.add_linear_objective(1, 0.5)?;
//! let mut nlp = b.build()?;
//! let x = [0.5, 2.0];
//! let mut g = [0.0];
//! nlp.eval_g(&x, &mut g).unwrap();
//! assert_eq!(g[0], 0.25 + 4.0 - 2.0);
//! assert_eq!(nlp.eval_f(&x).unwrap(), 0.25 + 1.0);
//! # Ok(())
//! # }
//! ```

use crate::ad::{Dual, Dual2, Scalar};
use crate::problem::{EvalError, InitialMultipliers, NlpDims, NlpProblem, SparsityPattern};
use rayon::prelude::*;
use std::ops::Range;
use thiserror::Error;

/// A constraint block: `NO` outputs that are functions of `NI` inputs, written
/// once for every [`Scalar`] type.
///
/// The outputs are *added* into the rows the block is attached to. The function
/// must be deterministic and use only the values of its inputs; `out` starts
/// zeroed and every entry should be assigned.
///
/// A block is stored by the problem (`'static`) and may be evaluated from several
/// threads at once: it owns its data, sharing large read-only data (a scene, an
/// obstacle list) through `Arc`.
pub trait ConstraintBlock<const NI: usize, const NO: usize>: Send + Sync {
    /// Evaluates the outputs at the inputs `x`.
    fn eval<S: Scalar>(&self, x: &[S; NI], out: &mut [S; NO]);
}

/// An objective block: one scalar function of `NI` inputs added to the objective.
pub trait ObjectiveBlock<const NI: usize>: Send + Sync {
    /// Evaluates the block's objective term at the inputs `x`.
    fn eval<S: Scalar>(&self, x: &[S; NI]) -> S;
}

/// Handle to a block added to a [`BlockNlpBuilder`], for naming it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BlockId {
    kind: BlockKind,
    index: usize,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum BlockKind {
    Constraint,
    Objective,
}

impl BlockId {
    /// True for an objective block, false for a constraint block.
    pub fn is_objective(&self) -> bool {
        self.kind == BlockKind::Objective
    }
    /// Position among the blocks of the same kind, in the order they were added.
    pub fn index(&self) -> usize {
        self.index
    }
}

impl std::fmt::Display for BlockId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.kind {
            BlockKind::Constraint => write!(f, "constraint block #{}", self.index),
            BlockKind::Objective => write!(f, "objective block #{}", self.index),
        }
    }
}

/// A mistake in the description of a block NLP (reported by the builder).
#[derive(Clone, Debug, Error, PartialEq)]
pub enum BlockNlpError {
    /// A variable index is not below the number of variables.
    #[error("{context}: variable index {index} out of range (the problem has {n} variables)")]
    VariableOutOfRange {
        /// Where the index was given.
        context: String,
        /// The offending index.
        index: usize,
        /// Number of variables.
        n: usize,
    },
    /// A row index is not below the number of rows added so far.
    #[error("{context}: row index {index} out of range (the problem has {m} rows; add rows before referring to them)")]
    RowOutOfRange {
        /// Where the index was given.
        context: String,
        /// The offending index.
        index: usize,
        /// Number of rows.
        m: usize,
    },
    /// The same variable appears twice among a block's inputs.
    #[error("{context}: variable {var} is repeated among the block inputs (positions {first} and {second})")]
    RepeatedVariable {
        /// The block.
        context: String,
        /// The repeated variable.
        var: usize,
        /// First input position.
        first: usize,
        /// Second input position.
        second: usize,
    },
    /// A slice has the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    LengthMismatch {
        /// What the slice holds.
        what: String,
        /// Required length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// A lower bound above the upper bound, or a NaN bound.
    #[error("{what}: invalid bounds [{lower}, {upper}]")]
    InvalidBounds {
        /// The variable or row.
        what: String,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// A coefficient, constant, starting value or multiplier that is NaN or infinite.
    #[error("{what}: value {value} is not finite")]
    NonFinite {
        /// Where the value was given.
        what: String,
        /// The value.
        value: f64,
    },
    /// A [`BlockId`] that does not belong to this builder.
    #[error("unknown {0}")]
    UnknownBlock(BlockId),
}

/// A block with its input and output indices, erased to a trait object; one
/// implementation is monomorphised per (NI, NO, block type).
trait ErasedBlock: Send + Sync {
    /// Global indices of the inputs.
    fn vars(&self) -> &[usize];
    /// Global rows of the outputs (empty for an objective block, whose single
    /// output goes to the objective).
    fn rows(&self) -> &[usize];
    /// Number of outputs.
    fn n_out(&self) -> usize;
    /// Output values at the global point `x`.
    fn values(&self, x: &[f64], out: &mut [f64]);
    /// Output values and the dense Jacobian (`n_out × n_in`, row-major).
    fn jacobian(&self, x: &[f64], out: &mut [f64], jac: &mut [f64]);
    /// Lower triangle (packed row by row) of the Hessian of the weighted sum of the
    /// outputs; returns false, writing nothing, when every weight is zero.
    fn hessian(&self, x: &[f64], lambda: &[f64], obj_factor: f64, hess: &mut [f64]) -> bool;
}

struct ConstraintAdapter<B, const NI: usize, const NO: usize> {
    block: B,
    vars: [usize; NI],
    rows: [usize; NO],
}

impl<B: ConstraintBlock<NI, NO>, const NI: usize, const NO: usize> ErasedBlock
    for ConstraintAdapter<B, NI, NO>
{
    fn vars(&self) -> &[usize] {
        &self.vars
    }
    fn rows(&self) -> &[usize] {
        &self.rows
    }
    fn n_out(&self) -> usize {
        NO
    }
    #[inline]
    fn values(&self, x: &[f64], out: &mut [f64]) {
        let xl: [f64; NI] = std::array::from_fn(|i| x[self.vars[i]]);
        let mut o = [0.0; NO];
        self.block.eval(&xl, &mut o);
        out.copy_from_slice(&o);
    }
    #[inline]
    fn jacobian(&self, x: &[f64], out: &mut [f64], jac: &mut [f64]) {
        let xl: [Dual<NI>; NI] = std::array::from_fn(|i| Dual::variable(x[self.vars[i]], i));
        let mut o = [Dual::<NI>::constant(0.0); NO];
        self.block.eval(&xl, &mut o);
        for (k, ok) in o.iter().enumerate() {
            out[k] = ok.value();
            jac[k * NI..(k + 1) * NI].copy_from_slice(ok.gradient());
        }
    }
    #[inline]
    fn hessian(&self, x: &[f64], lambda: &[f64], _obj_factor: f64, hess: &mut [f64]) -> bool {
        let w: [f64; NO] = std::array::from_fn(|k| lambda[self.rows[k]]);
        if w.iter().all(|&wk| wk == 0.0) {
            return false;
        }
        let xl: [Dual2<NI>; NI] = std::array::from_fn(|i| Dual2::variable(x[self.vars[i]], i));
        let mut o = [Dual2::<NI>::constant(0.0); NO];
        self.block.eval(&xl, &mut o);
        let mut lagrangian = Dual2::<NI>::constant(0.0);
        for (ok, &wk) in o.iter().zip(&w) {
            if wk != 0.0 {
                lagrangian.add_scaled(wk, ok);
            }
        }
        lagrangian.write_hessian_lower(hess);
        true
    }
}

struct ObjectiveAdapter<B, const NI: usize> {
    block: B,
    vars: [usize; NI],
}

impl<B: ObjectiveBlock<NI>, const NI: usize> ErasedBlock for ObjectiveAdapter<B, NI> {
    fn vars(&self) -> &[usize] {
        &self.vars
    }
    fn rows(&self) -> &[usize] {
        &[]
    }
    fn n_out(&self) -> usize {
        1
    }
    #[inline]
    fn values(&self, x: &[f64], out: &mut [f64]) {
        let xl: [f64; NI] = std::array::from_fn(|i| x[self.vars[i]]);
        out[0] = self.block.eval(&xl);
    }
    #[inline]
    fn jacobian(&self, x: &[f64], out: &mut [f64], jac: &mut [f64]) {
        let xl: [Dual<NI>; NI] = std::array::from_fn(|i| Dual::variable(x[self.vars[i]], i));
        let f = self.block.eval(&xl);
        out[0] = f.value();
        jac[..NI].copy_from_slice(f.gradient());
    }
    #[inline]
    fn hessian(&self, x: &[f64], _lambda: &[f64], obj_factor: f64, hess: &mut [f64]) -> bool {
        if obj_factor == 0.0 {
            return false;
        }
        let xl: [Dual2<NI>; NI] = std::array::from_fn(|i| Dual2::variable(x[self.vars[i]], i));
        let f = self.block.eval(&xl) * obj_factor;
        f.write_hessian_lower(hess);
        true
    }
}

/// A block as stored by the builder.
struct PendingBlock {
    erased: Box<dyn ErasedBlock>,
    name: Option<String>,
}

/// Builder of a [`BlockNlp`]: variables, rows, blocks and linear terms.
///
/// Every method that takes an index checks it and returns a [`BlockNlpError`]
/// naming the offending item; values (bounds, coefficients, starting point) are
/// checked by [`BlockNlpBuilder::build`] or when given.
pub struct BlockNlpBuilder {
    x_l: Vec<f64>,
    x_u: Vec<f64>,
    x0: Vec<f64>,
    var_names: Vec<Option<String>>,
    g_l: Vec<f64>,
    g_u: Vec<f64>,
    row_names: Vec<Option<String>>,
    row_constant: Vec<f64>,
    linear: Vec<(usize, usize, f64)>,
    objective_linear: Vec<(usize, f64)>,
    objective_constant: f64,
    constraint_blocks: Vec<PendingBlock>,
    objective_blocks: Vec<PendingBlock>,
    initial_multipliers: Option<InitialMultipliers>,
    parallel_min_blocks: usize,
}

/// Default number of blocks from which evaluations run in parallel.
pub const DEFAULT_PARALLEL_MIN_BLOCKS: usize = 64;

impl BlockNlpBuilder {
    /// A problem with `n_vars` free variables (bounds ±∞, starting point 0) and no rows.
    pub fn new(n_vars: usize) -> Self {
        BlockNlpBuilder {
            x_l: vec![f64::NEG_INFINITY; n_vars],
            x_u: vec![f64::INFINITY; n_vars],
            x0: vec![0.0; n_vars],
            var_names: vec![None; n_vars],
            g_l: Vec::new(),
            g_u: Vec::new(),
            row_names: Vec::new(),
            row_constant: Vec::new(),
            linear: Vec::new(),
            objective_linear: Vec::new(),
            objective_constant: 0.0,
            constraint_blocks: Vec::new(),
            objective_blocks: Vec::new(),
            initial_multipliers: None,
            parallel_min_blocks: DEFAULT_PARALLEL_MIN_BLOCKS,
        }
    }

    /// Number of variables so far.
    pub fn n_vars(&self) -> usize {
        self.x_l.len()
    }

    /// Number of rows so far.
    pub fn n_rows(&self) -> usize {
        self.g_l.len()
    }

    /// Appends `count` free variables (bounds ±∞, starting point 0) and returns
    /// their indices.
    pub fn add_variables(&mut self, count: usize) -> Range<usize> {
        let start = self.n_vars();
        let end = start + count;
        self.x_l.resize(end, f64::NEG_INFINITY);
        self.x_u.resize(end, f64::INFINITY);
        self.x0.resize(end, 0.0);
        self.var_names.resize(end, None);
        start..end
    }

    fn check_var(&self, context: impl FnOnce() -> String, i: usize) -> Result<(), BlockNlpError> {
        if i < self.n_vars() {
            Ok(())
        } else {
            Err(BlockNlpError::VariableOutOfRange {
                context: context(),
                index: i,
                n: self.n_vars(),
            })
        }
    }

    fn check_row(&self, context: impl FnOnce() -> String, r: usize) -> Result<(), BlockNlpError> {
        if r < self.n_rows() {
            Ok(())
        } else {
            Err(BlockNlpError::RowOutOfRange {
                context: context(),
                index: r,
                m: self.n_rows(),
            })
        }
    }

    fn check_finite(what: impl FnOnce() -> String, value: f64) -> Result<(), BlockNlpError> {
        if value.is_finite() {
            Ok(())
        } else {
            Err(BlockNlpError::NonFinite {
                what: what(),
                value,
            })
        }
    }

    /// Sets the bounds `lower ≤ x_i ≤ upper` (±∞ for none; checked by `build`).
    pub fn set_variable_bounds(
        &mut self,
        i: usize,
        lower: f64,
        upper: f64,
    ) -> Result<(), BlockNlpError> {
        self.check_var(|| "set_variable_bounds".into(), i)?;
        self.x_l[i] = lower;
        self.x_u[i] = upper;
        Ok(())
    }

    /// Sets the starting value of variable `i`.
    pub fn set_initial_value(&mut self, i: usize, value: f64) -> Result<(), BlockNlpError> {
        self.check_var(|| "set_initial_value".into(), i)?;
        Self::check_finite(|| format!("initial value of variable {i}"), value)?;
        self.x0[i] = value;
        Ok(())
    }

    /// Sets the whole starting point (length `n`, finite values).
    pub fn set_initial_point(&mut self, x0: &[f64]) -> Result<(), BlockNlpError> {
        if x0.len() != self.n_vars() {
            return Err(BlockNlpError::LengthMismatch {
                what: "initial point".into(),
                expected: self.n_vars(),
                got: x0.len(),
            });
        }
        for (i, &v) in x0.iter().enumerate() {
            Self::check_finite(|| format!("initial value of variable {i}"), v)?;
        }
        self.x0.copy_from_slice(x0);
        Ok(())
    }

    /// Names variable `i` (for logs and reports).
    pub fn set_variable_name(
        &mut self,
        i: usize,
        name: impl Into<String>,
    ) -> Result<(), BlockNlpError> {
        self.check_var(|| "set_variable_name".into(), i)?;
        self.var_names[i] = Some(name.into());
        Ok(())
    }

    /// Appends one row `lower ≤ g_r(x) ≤ upper` (equality when `lower == upper`;
    /// bounds checked by `build`) with value 0 until terms are added, and returns its index.
    pub fn add_row(&mut self, lower: f64, upper: f64) -> usize {
        self.g_l.push(lower);
        self.g_u.push(upper);
        self.row_names.push(None);
        self.row_constant.push(0.0);
        self.g_l.len() - 1
    }

    /// Appends rows with the given bounds (same lengths) and returns their indices.
    pub fn add_rows(
        &mut self,
        lower: &[f64],
        upper: &[f64],
    ) -> Result<Range<usize>, BlockNlpError> {
        if lower.len() != upper.len() {
            return Err(BlockNlpError::LengthMismatch {
                what: "add_rows: upper bounds (must match the lower bounds)".into(),
                expected: lower.len(),
                got: upper.len(),
            });
        }
        let start = self.n_rows();
        for (&lo, &hi) in lower.iter().zip(upper) {
            self.add_row(lo, hi);
        }
        Ok(start..self.n_rows())
    }

    /// Names row `r` (for logs and reports).
    pub fn set_row_name(&mut self, r: usize, name: impl Into<String>) -> Result<(), BlockNlpError> {
        self.check_row(|| "set_row_name".into(), r)?;
        self.row_names[r] = Some(name.into());
        Ok(())
    }

    fn check_block_vars(
        &self,
        context: &dyn Fn() -> String,
        vars: &[usize],
    ) -> Result<(), BlockNlpError> {
        for (p, &v) in vars.iter().enumerate() {
            self.check_var(context, v)?;
            if let Some(first) = vars[..p].iter().position(|&w| w == v) {
                return Err(BlockNlpError::RepeatedVariable {
                    context: context(),
                    var: v,
                    first,
                    second: p,
                });
            }
        }
        Ok(())
    }

    /// Adds a constraint block reading the variables `vars` (distinct) whose output
    /// `k` is added into row `rows[k]` (rows must exist; a row may receive several
    /// outputs, which are summed).
    pub fn add_constraint_block<B, const NI: usize, const NO: usize>(
        &mut self,
        vars: [usize; NI],
        rows: [usize; NO],
        block: B,
    ) -> Result<BlockId, BlockNlpError>
    where
        B: ConstraintBlock<NI, NO> + 'static,
    {
        let id = BlockId {
            kind: BlockKind::Constraint,
            index: self.constraint_blocks.len(),
        };
        let context = || id.to_string();
        self.check_block_vars(&context, &vars)?;
        for &r in &rows {
            self.check_row(context, r)?;
        }
        self.constraint_blocks.push(PendingBlock {
            erased: Box::new(ConstraintAdapter { block, vars, rows }),
            name: None,
        });
        Ok(id)
    }

    /// Adds an objective block reading the variables `vars` (distinct).
    pub fn add_objective_block<B, const NI: usize>(
        &mut self,
        vars: [usize; NI],
        block: B,
    ) -> Result<BlockId, BlockNlpError>
    where
        B: ObjectiveBlock<NI> + 'static,
    {
        let id = BlockId {
            kind: BlockKind::Objective,
            index: self.objective_blocks.len(),
        };
        self.check_block_vars(&|| id.to_string(), &vars)?;
        self.objective_blocks.push(PendingBlock {
            erased: Box::new(ObjectiveAdapter { block, vars }),
            name: None,
        });
        Ok(id)
    }

    /// Names a block (used in evaluation error messages).
    pub fn set_block_name(
        &mut self,
        id: BlockId,
        name: impl Into<String>,
    ) -> Result<(), BlockNlpError> {
        let list = match id.kind {
            BlockKind::Constraint => &mut self.constraint_blocks,
            BlockKind::Objective => &mut self.objective_blocks,
        };
        let block = list
            .get_mut(id.index)
            .ok_or(BlockNlpError::UnknownBlock(id))?;
        block.name = Some(name.into());
        Ok(())
    }

    /// Adds the constant-coefficient term `coef · x_var` to row `row` (repeated
    /// terms are summed).
    pub fn add_linear(&mut self, row: usize, var: usize, coef: f64) -> Result<(), BlockNlpError> {
        self.check_row(|| format!("add_linear (row {row}, variable {var})"), row)?;
        self.check_var(|| format!("add_linear (row {row}, variable {var})"), var)?;
        Self::check_finite(
            || format!("linear coefficient of variable {var} in row {row}"),
            coef,
        )?;
        self.linear.push((row, var, coef));
        Ok(())
    }

    /// Adds the constant `c` to row `row`.
    pub fn add_constant(&mut self, row: usize, c: f64) -> Result<(), BlockNlpError> {
        self.check_row(|| format!("add_constant (row {row})"), row)?;
        Self::check_finite(|| format!("constant of row {row}"), c)?;
        self.row_constant[row] += c;
        Ok(())
    }

    /// Adds the term `coef · x_var` to the objective.
    pub fn add_linear_objective(&mut self, var: usize, coef: f64) -> Result<(), BlockNlpError> {
        self.check_var(|| format!("add_linear_objective (variable {var})"), var)?;
        Self::check_finite(|| format!("objective coefficient of variable {var}"), coef)?;
        self.objective_linear.push((var, coef));
        Ok(())
    }

    /// Adds the constant `c` to the objective.
    pub fn add_objective_constant(&mut self, c: f64) -> Result<(), BlockNlpError> {
        Self::check_finite(|| "objective constant".into(), c)?;
        self.objective_constant += c;
        Ok(())
    }

    /// Sets initial multipliers for a warm start (lengths and values checked by `build`).
    pub fn set_initial_multipliers(&mut self, multipliers: InitialMultipliers) {
        self.initial_multipliers = Some(multipliers);
    }

    /// Hessian evaluations run in parallel when the problem has at least this many
    /// blocks of the kind being evaluated; Jacobian passes from 4× and value passes
    /// from 16× that many (they are much cheaper per block). `usize::MAX`: always
    /// sequential; 0: always parallel. The results are identical either way.
    pub fn set_parallel_min_blocks(&mut self, min_blocks: usize) {
        self.parallel_min_blocks = min_blocks;
    }

    /// Checks the values, derives the sparsity patterns and the slot maps, and
    /// allocates every evaluation buffer.
    pub fn build(self) -> Result<BlockNlp, BlockNlpError> {
        let n = self.n_vars();
        let m = self.n_rows();
        for i in 0..n {
            let (lo, hi) = (self.x_l[i], self.x_u[i]);
            if lo.is_nan()
                || hi.is_nan()
                || lo > hi
                || lo == f64::INFINITY
                || hi == f64::NEG_INFINITY
            {
                return Err(BlockNlpError::InvalidBounds {
                    what: describe_var(&self.var_names, i),
                    lower: lo,
                    upper: hi,
                });
            }
        }
        for r in 0..m {
            let (lo, hi) = (self.g_l[r], self.g_u[r]);
            if lo.is_nan()
                || hi.is_nan()
                || lo > hi
                || lo == f64::INFINITY
                || hi == f64::NEG_INFINITY
            {
                return Err(BlockNlpError::InvalidBounds {
                    what: describe_row(&self.row_names, r),
                    lower: lo,
                    upper: hi,
                });
            }
        }
        if let Some(mult) = &self.initial_multipliers {
            for (what, v, len) in [
                ("initial multipliers: lambda", &mult.lambda, m),
                ("initial multipliers: z_l", &mult.z_l, n),
                ("initial multipliers: z_u", &mult.z_u, n),
            ] {
                if v.len() != len {
                    return Err(BlockNlpError::LengthMismatch {
                        what: what.into(),
                        expected: len,
                        got: v.len(),
                    });
                }
                if let Some((i, &bad)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                    return Err(BlockNlpError::NonFinite {
                        what: format!("{what}[{i}]"),
                        value: bad,
                    });
                }
            }
        }

        // Jacobian pattern: union of the dense block patterns and the linear terms.
        let mut jac_entries: Vec<(usize, usize)> = Vec::new();
        for b in &self.constraint_blocks {
            for &r in b.erased.rows() {
                for &v in b.erased.vars() {
                    jac_entries.push((r, v));
                }
            }
        }
        jac_entries.extend(self.linear.iter().map(|&(r, v, _)| (r, v)));
        jac_entries.sort_unstable();
        jac_entries.dedup();
        let jac_slot = |r: usize, v: usize| -> usize {
            jac_entries
                .binary_search(&(r, v))
                .expect("every Jacobian entry was inserted into the pattern")
        };

        // Hessian pattern: lower triangle of every block's variable pairs.
        let mut hess_entries: Vec<(usize, usize)> = Vec::new();
        for b in self.constraint_blocks.iter().chain(&self.objective_blocks) {
            let vars = b.erased.vars();
            for (i, &vi) in vars.iter().enumerate() {
                for &vj in &vars[..=i] {
                    hess_entries.push((vi.max(vj), vi.min(vj)));
                }
            }
        }
        hess_entries.sort_unstable();
        hess_entries.dedup();
        let hess_slot = |r: usize, c: usize| -> usize {
            hess_entries
                .binary_search(&(r, c))
                .expect("every Hessian entry was inserted into the pattern")
        };
        let hess_slots_of = |vars: &[usize]| -> Vec<usize> {
            let mut slots = Vec::with_capacity(vars.len() * (vars.len() + 1) / 2);
            for (i, &vi) in vars.iter().enumerate() {
                for &vj in &vars[..=i] {
                    slots.push(hess_slot(vi.max(vj), vi.min(vj)));
                }
            }
            slots
        };

        let mut jac_base = vec![0.0; jac_entries.len()];
        for &(r, v, coef) in &self.linear {
            jac_base[jac_slot(r, v)] += coef;
        }

        let constraint_blocks: Vec<StoredBlock> = self
            .constraint_blocks
            .into_iter()
            .map(|p| {
                let vars = p.erased.vars();
                let mut jac_slots = Vec::with_capacity(p.erased.rows().len() * vars.len());
                for &r in p.erased.rows() {
                    for &v in vars {
                        jac_slots.push(jac_slot(r, v));
                    }
                }
                let hess_slots = hess_slots_of(vars);
                StoredBlock::new(p, jac_slots, hess_slots)
            })
            .collect();
        let objective_blocks: Vec<StoredBlock> = self
            .objective_blocks
            .into_iter()
            .map(|p| {
                let jac_slots = p.erased.vars().to_vec(); // gradient positions
                let hess_slots = hess_slots_of(p.erased.vars());
                StoredBlock::new(p, jac_slots, hess_slots)
            })
            .collect();

        let mut jacobian = SparsityPattern::default();
        for &(r, c) in &jac_entries {
            jacobian.push(r, c);
        }
        let mut hessian = SparsityPattern::default();
        for &(r, c) in &hess_entries {
            hessian.push(r, c);
        }
        let mut objective_linear = vec![0.0; n];
        for &(v, coef) in &self.objective_linear {
            objective_linear[v] += coef;
        }

        Ok(BlockNlp {
            n,
            m,
            x_l: self.x_l,
            x_u: self.x_u,
            x0: self.x0,
            var_names: self.var_names,
            g_l: self.g_l,
            g_u: self.g_u,
            row_names: self.row_names,
            row_constant: self.row_constant,
            linear: self.linear,
            objective_linear,
            objective_constant: self.objective_constant,
            jacobian,
            hessian,
            jac_base,
            constraint_blocks,
            objective_blocks,
            initial_multipliers: self.initial_multipliers,
            parallel_min_blocks: self.parallel_min_blocks,
            cache: EvalCache {
                x: vec![f64::NAN; n],
                f: None,
                g: vec![0.0; m],
                g_valid: false,
            },
        })
    }
}

fn describe_var(names: &[Option<String>], i: usize) -> String {
    match names.get(i).and_then(|n| n.as_deref()) {
        Some(name) => format!("variable {i} '{name}'"),
        None => format!("variable {i}"),
    }
}

fn describe_row(names: &[Option<String>], r: usize) -> String {
    match names.get(r).and_then(|n| n.as_deref()) {
        Some(name) => format!("row {r} '{name}'"),
        None => format!("row {r}"),
    }
}

/// A block with its slot maps and its own evaluation buffers.
struct StoredBlock {
    erased: Box<dyn ErasedBlock>,
    name: Option<String>,
    /// Constraint block: slot in the Jacobian values of entry (k, i) at `k·NI + i`.
    /// Objective block: gradient position of input i.
    jac_slots: Vec<usize>,
    /// Slot in the Hessian values of packed local entry (i, j ≤ i) at `i(i+1)/2 + j`.
    hess_slots: Vec<usize>,
    buffers: BlockBuffers,
}

/// Per-block output buffers, written by the (possibly parallel) block evaluation
/// and read by the sequential scatter.
struct BlockBuffers {
    out: Vec<f64>,
    jac: Vec<f64>,
    hess: Vec<f64>,
    /// False when the last Hessian pass skipped the block (all weights zero).
    hess_active: bool,
}

impl StoredBlock {
    fn new(p: PendingBlock, jac_slots: Vec<usize>, hess_slots: Vec<usize>) -> Self {
        let n_in = p.erased.vars().len();
        let n_out = p.erased.n_out();
        StoredBlock {
            buffers: BlockBuffers {
                out: vec![0.0; n_out],
                jac: vec![0.0; n_out * n_in],
                hess: vec![0.0; hess_slots.len()],
                hess_active: false,
            },
            erased: p.erased,
            name: p.name,
            jac_slots,
            hess_slots,
        }
    }
}

/// Values at the last point, so that repeated `eval_f` / `eval_g` at one `x` cost nothing.
struct EvalCache {
    x: Vec<f64>,
    f: Option<f64>,
    g: Vec<f64>,
    g_valid: bool,
}

impl EvalCache {
    /// Forgets everything unless `x` is bit-for-bit the cached point.
    fn sync(&mut self, x: &[f64]) {
        let same = self.x.len() == x.len()
            && self
                .x
                .iter()
                .zip(x)
                .all(|(a, b)| a.to_bits() == b.to_bits());
        if !same {
            self.x.clear();
            self.x.extend_from_slice(x);
            self.f = None;
            self.g_valid = false;
        }
    }
}

/// Which pass a block evaluation belongs to.
#[derive(Clone, Copy)]
enum Pass<'a> {
    Values,
    Jacobian,
    Hessian { lambda: &'a [f64], obj_factor: f64 },
}

/// Evaluates every block of `blocks` at `x` into its own buffers, in parallel when
/// there are at least `parallel_min_blocks` of them.
fn run_blocks(blocks: &mut [StoredBlock], x: &[f64], pass: Pass<'_>, parallel_min_blocks: usize) {
    let work = |b: &mut StoredBlock| {
        let buf = &mut b.buffers;
        match pass {
            Pass::Values => b.erased.values(x, &mut buf.out),
            Pass::Jacobian => b.erased.jacobian(x, &mut buf.out, &mut buf.jac),
            Pass::Hessian { lambda, obj_factor } => {
                buf.hess_active = b.erased.hessian(x, lambda, obj_factor, &mut buf.hess);
            }
        }
    };
    // The value and Jacobian passes are 10-100x cheaper per block than the
    // Hessian pass, so they need more blocks before threads pay off.
    let threshold = match pass {
        Pass::Values => parallel_min_blocks.saturating_mul(16),
        Pass::Jacobian => parallel_min_blocks.saturating_mul(4),
        Pass::Hessian { .. } => parallel_min_blocks,
    };
    if blocks.len() >= threshold {
        blocks.par_iter_mut().with_min_len(4).for_each(work);
    } else {
        blocks.iter_mut().for_each(work);
    }
}

/// An [`NlpProblem`] assembled from blocks by [`BlockNlpBuilder`].
///
/// Jacobian entries are ordered by (row, column) and Hessian entries (lower
/// triangle, `row ≥ col`) likewise, each listed once.
pub struct BlockNlp {
    n: usize,
    m: usize,
    x_l: Vec<f64>,
    x_u: Vec<f64>,
    x0: Vec<f64>,
    var_names: Vec<Option<String>>,
    g_l: Vec<f64>,
    g_u: Vec<f64>,
    row_names: Vec<Option<String>>,
    row_constant: Vec<f64>,
    linear: Vec<(usize, usize, f64)>,
    /// Dense objective coefficients.
    objective_linear: Vec<f64>,
    objective_constant: f64,
    jacobian: SparsityPattern,
    hessian: SparsityPattern,
    /// Linear coefficients scattered into the Jacobian slots.
    jac_base: Vec<f64>,
    constraint_blocks: Vec<StoredBlock>,
    objective_blocks: Vec<StoredBlock>,
    initial_multipliers: Option<InitialMultipliers>,
    parallel_min_blocks: usize,
    cache: EvalCache,
}

impl std::fmt::Debug for BlockNlp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BlockNlp")
            .field("n", &self.n)
            .field("m", &self.m)
            .field("constraint_blocks", &self.constraint_blocks.len())
            .field("objective_blocks", &self.objective_blocks.len())
            .field("jacobian_nnz", &self.jacobian.len())
            .field("hessian_nnz", &self.hessian.len())
            .finish()
    }
}

impl BlockNlp {
    /// Number of constraint blocks.
    pub fn n_constraint_blocks(&self) -> usize {
        self.constraint_blocks.len()
    }

    /// Number of objective blocks.
    pub fn n_objective_blocks(&self) -> usize {
        self.objective_blocks.len()
    }

    /// Name of row `r`, if one was given.
    pub fn row_name(&self, r: usize) -> Option<&str> {
        self.row_names.get(r).and_then(|n| n.as_deref())
    }

    /// Name of variable `i`, if one was given.
    pub fn var_name(&self, i: usize) -> Option<&str> {
        self.var_names.get(i).and_then(|n| n.as_deref())
    }

    /// For each row, true when it is linear: made only of constants and linear
    /// terms, with no constraint block writing into it.
    pub fn linear_rows(&self) -> Vec<bool> {
        let mut linear = vec![true; self.m];
        for b in &self.constraint_blocks {
            for &r in b.erased.rows() {
                linear[r] = false;
            }
        }
        linear
    }

    /// Changes the parallel threshold (see [`BlockNlpBuilder::set_parallel_min_blocks`]).
    pub fn set_parallel_min_blocks(&mut self, min_blocks: usize) {
        self.parallel_min_blocks = min_blocks;
    }

    fn check_len(what: &str, expected: usize, got: usize) -> Result<(), EvalError> {
        if expected == got {
            Ok(())
        } else {
            Err(EvalError::new(format!(
                "{what}: expected length {expected}, got {got}"
            )))
        }
    }

    fn block_label(&self, kind: BlockKind, index: usize) -> String {
        let b = match kind {
            BlockKind::Constraint => &self.constraint_blocks[index],
            BlockKind::Objective => &self.objective_blocks[index],
        };
        let id = BlockId { kind, index };
        match &b.name {
            Some(name) => format!("{id} '{name}'"),
            None => id.to_string(),
        }
    }

    fn block_inputs(&self, kind: BlockKind, index: usize, x: &[f64]) -> String {
        let b = match kind {
            BlockKind::Constraint => &self.constraint_blocks[index],
            BlockKind::Objective => &self.objective_blocks[index],
        };
        let parts: Vec<String> = b
            .erased
            .vars()
            .iter()
            .map(|&v| format!("x[{v}]={}", x[v]))
            .collect();
        parts.join(", ")
    }

    fn output_error(
        &self,
        kind: BlockKind,
        index: usize,
        k: usize,
        what: &str,
        value: f64,
        x: &[f64],
    ) -> EvalError {
        let target = match kind {
            BlockKind::Constraint => describe_row(
                &self.row_names,
                self.constraint_blocks[index].erased.rows()[k],
            ),
            BlockKind::Objective => "the objective".to_string(),
        };
        EvalError::new(format!(
            "{} output {k} (into {target}): {what} is {value} at {}",
            self.block_label(kind, index),
            self.block_inputs(kind, index, x)
        ))
    }

    fn compute_f(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        run_blocks(
            &mut self.objective_blocks,
            x,
            Pass::Values,
            self.parallel_min_blocks,
        );
        let mut f = self.objective_constant;
        for (c, xi) in self.objective_linear.iter().zip(x) {
            f += c * xi;
        }
        for (bi, b) in self.objective_blocks.iter().enumerate() {
            let v = b.buffers.out[0];
            if !v.is_finite() {
                return Err(self.output_error(BlockKind::Objective, bi, 0, "the value", v, x));
            }
            f += v;
        }
        Ok(f)
    }

    fn compute_g(&mut self, x: &[f64]) -> Result<(), EvalError> {
        run_blocks(
            &mut self.constraint_blocks,
            x,
            Pass::Values,
            self.parallel_min_blocks,
        );
        let g = &mut self.cache.g;
        g.copy_from_slice(&self.row_constant);
        for &(r, v, coef) in &self.linear {
            g[r] += coef * x[v];
        }
        for (bi, b) in self.constraint_blocks.iter().enumerate() {
            for (k, (&r, &v)) in b.erased.rows().iter().zip(&b.buffers.out).enumerate() {
                if !v.is_finite() {
                    let err = self.output_error(BlockKind::Constraint, bi, k, "the value", v, x);
                    self.cache.g_valid = false;
                    return Err(err);
                }
                self.cache.g[r] += v;
            }
        }
        self.cache.g_valid = true;
        Ok(())
    }
}

impl NlpProblem for BlockNlp {
    fn dims(&self) -> NlpDims {
        NlpDims {
            n: self.n,
            m: self.m,
        }
    }

    fn bounds(&self, x_l: &mut [f64], x_u: &mut [f64], g_l: &mut [f64], g_u: &mut [f64]) {
        x_l.copy_from_slice(&self.x_l);
        x_u.copy_from_slice(&self.x_u);
        g_l.copy_from_slice(&self.g_l);
        g_u.copy_from_slice(&self.g_u);
    }

    fn initial_point(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.x0);
    }

    fn initial_multipliers(&self) -> Option<InitialMultipliers> {
        self.initial_multipliers.clone()
    }

    fn jacobian_structure(&self) -> SparsityPattern {
        self.jacobian.clone()
    }

    fn hessian_structure(&self) -> SparsityPattern {
        self.hessian.clone()
    }

    fn prepare(&mut self, x: &[f64]) -> Result<(), EvalError> {
        Self::check_len("prepare: x", self.n, x.len())?;
        self.cache.sync(x);
        Ok(())
    }

    fn eval_f(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Self::check_len("eval_f: x", self.n, x.len())?;
        self.cache.sync(x);
        if let Some(f) = self.cache.f {
            return Ok(f);
        }
        let f = self.compute_f(x)?;
        self.cache.f = Some(f);
        Ok(f)
    }

    fn eval_grad_f(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        Self::check_len("eval_grad_f: x", self.n, x.len())?;
        Self::check_len("eval_grad_f: gradient", self.n, grad.len())?;
        self.cache.sync(x);
        run_blocks(
            &mut self.objective_blocks,
            x,
            Pass::Jacobian,
            self.parallel_min_blocks,
        );
        grad.copy_from_slice(&self.objective_linear);
        let mut f = self.objective_constant;
        for (c, xi) in self.objective_linear.iter().zip(x) {
            f += c * xi;
        }
        for (bi, b) in self.objective_blocks.iter().enumerate() {
            let v = b.buffers.out[0];
            if !v.is_finite() {
                return Err(self.output_error(BlockKind::Objective, bi, 0, "the value", v, x));
            }
            f += v;
            for (i, (&slot, &d)) in b.jac_slots.iter().zip(&b.buffers.jac).enumerate() {
                if !d.is_finite() {
                    let what = format!("the derivative by x[{}]", b.erased.vars()[i]);
                    return Err(self.output_error(BlockKind::Objective, bi, 0, &what, d, x));
                }
                grad[slot] += d;
            }
        }
        // The Dual pass computes the same value as the f64 pass.
        self.cache.f = Some(f);
        Ok(())
    }

    fn eval_g(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        Self::check_len("eval_g: x", self.n, x.len())?;
        Self::check_len("eval_g: g", self.m, g.len())?;
        self.cache.sync(x);
        if !self.cache.g_valid {
            self.compute_g(x)?;
        }
        g.copy_from_slice(&self.cache.g);
        Ok(())
    }

    fn eval_jac_g(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        Self::check_len("eval_jac_g: x", self.n, x.len())?;
        Self::check_len("eval_jac_g: values", self.jacobian.len(), values.len())?;
        self.cache.sync(x);
        run_blocks(
            &mut self.constraint_blocks,
            x,
            Pass::Jacobian,
            self.parallel_min_blocks,
        );
        values.copy_from_slice(&self.jac_base);
        for (bi, b) in self.constraint_blocks.iter().enumerate() {
            let n_in = b.erased.vars().len();
            for (t, (&slot, &d)) in b.jac_slots.iter().zip(&b.buffers.jac).enumerate() {
                if !d.is_finite() {
                    let what = format!("the derivative by x[{}]", b.erased.vars()[t % n_in]);
                    return Err(self.output_error(
                        BlockKind::Constraint,
                        bi,
                        t / n_in,
                        &what,
                        d,
                        x,
                    ));
                }
                values[slot] += d;
            }
        }
        Ok(())
    }

    fn eval_h(
        &mut self,
        x: &[f64],
        obj_factor: f64,
        lambda: &[f64],
        values: &mut [f64],
    ) -> Result<(), EvalError> {
        Self::check_len("eval_h: x", self.n, x.len())?;
        Self::check_len("eval_h: lambda", self.m, lambda.len())?;
        Self::check_len("eval_h: values", self.hessian.len(), values.len())?;
        if !obj_factor.is_finite() {
            return Err(EvalError::new(format!(
                "eval_h: obj_factor is {obj_factor}"
            )));
        }
        if let Some((r, &l)) = lambda.iter().enumerate().find(|(_, l)| !l.is_finite()) {
            return Err(EvalError::new(format!(
                "eval_h: multiplier of {} is {l}",
                describe_row(&self.row_names, r)
            )));
        }
        self.cache.sync(x);
        let pass = Pass::Hessian { lambda, obj_factor };
        run_blocks(
            &mut self.constraint_blocks,
            x,
            pass,
            self.parallel_min_blocks,
        );
        run_blocks(
            &mut self.objective_blocks,
            x,
            pass,
            self.parallel_min_blocks,
        );
        values.fill(0.0);
        for (kind, blocks) in [
            (BlockKind::Constraint, &self.constraint_blocks),
            (BlockKind::Objective, &self.objective_blocks),
        ] {
            for (bi, b) in blocks.iter().enumerate() {
                if !b.buffers.hess_active {
                    continue;
                }
                for (&slot, &h) in b.hess_slots.iter().zip(&b.buffers.hess) {
                    if !h.is_finite() {
                        return Err(EvalError::new(format!(
                            "{}: a second derivative of the weighted outputs is {h} at {}",
                            self.block_label(kind, bi),
                            self.block_inputs(kind, bi, x)
                        )));
                    }
                    values[slot] += h;
                }
            }
        }
        Ok(())
    }

    fn variable_name(&self, i: usize) -> Option<String> {
        self.var_name(i).map(str::to_owned)
    }

    fn constraint_name(&self, j: usize) -> Option<String> {
        self.row_name(j).map(str::to_owned)
    }
}

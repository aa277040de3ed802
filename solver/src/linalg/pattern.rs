//! A symmetric matrix stored as the (row, col) entries of its lower triangle.

use super::LinSolveError;

/// The sparsity pattern of a symmetric matrix given by its **lower triangle**:
/// entry `k` sits at (`rows[k]`, `cols[k]`) with `rows[k] >= cols[k]`.
/// Duplicated entries are allowed and summed; values are passed separately, in the
/// entry order, so one pattern serves every iteration.
///
/// The interior-point method uses it to compute residuals `r = b - K x` of the
/// *unregularized* KKT system for iterative refinement (see [`refine`](super::refine)).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SymmetricLower {
    dim: usize,
    rows: Vec<usize>,
    cols: Vec<usize>,
    /// `unique[k]`: index of entry `k`'s position among the distinct (row, col) pairs.
    unique: Vec<usize>,
    /// The distinct (row, col) pairs, sorted.
    unique_rc: Vec<(usize, usize)>,
    /// `(row, col)` of every entry as `u32`, for the products in the refinement loop
    /// (half the memory traffic of `usize` pairs; the pattern is checked to fit).
    entries32: Vec<(u32, u32)>,
}

impl SymmetricLower {
    /// Checks and stores a lower-triangle pattern of a `dim × dim` matrix.
    ///
    /// Errors with [`LinSolveError::InvalidPattern`] if `rows` and `cols` differ in
    /// length, an index is `>= dim`, or an entry lies above the diagonal (`row < col`);
    /// the message names the first offending entry.
    pub fn new(dim: usize, rows: &[usize], cols: &[usize]) -> Result<Self, LinSolveError> {
        validate_pattern(dim, rows, cols)?;
        if u32::try_from(dim).is_err() {
            return Err(LinSolveError::InvalidPattern(format!(
                "dimension {dim} exceeds the supported maximum {}",
                u32::MAX
            )));
        }
        let mut order: Vec<usize> = (0..rows.len()).collect();
        order.sort_unstable_by_key(|&k| (cols[k], rows[k]));
        let mut unique = vec![0; rows.len()];
        let mut unique_rc: Vec<(usize, usize)> = Vec::new();
        for &k in &order {
            let rc = (rows[k], cols[k]);
            if unique_rc.last() != Some(&rc) {
                unique_rc.push(rc);
            }
            unique[k] = unique_rc.len() - 1;
        }
        Ok(Self {
            dim,
            rows: rows.to_vec(),
            cols: cols.to_vec(),
            unique,
            unique_rc,
            // both indices are < dim <= u32::MAX (checked above)
            entries32: rows
                .iter()
                .zip(cols)
                .map(|(&r, &c)| (r as u32, c as u32))
                .collect(),
        })
    }

    /// Number of distinct (row, col) positions.
    pub fn nnz_distinct(&self) -> usize {
        self.unique_rc.len()
    }

    /// Absolute row sums `Σ_j |K_ij|` of the full symmetric matrix, with duplicated
    /// entries summed before taking absolute values (so this is exact, not an upper
    /// bound). `merged` is scratch (resized as needed); the result goes to `sums`
    /// (length `dim`). Its maximum is `‖K‖∞`.
    pub fn abs_row_sums(
        &self,
        values: &[f64],
        merged: &mut Vec<f64>,
        sums: &mut Vec<f64>,
    ) -> Result<(), LinSolveError> {
        self.check_values(values)?;
        merged.clear();
        merged.resize(self.unique_rc.len(), 0.0);
        for (&u, &v) in self.unique.iter().zip(values) {
            merged[u] += v;
        }
        sums.clear();
        sums.resize(self.dim, 0.0);
        for (&(r, c), &v) in self.unique_rc.iter().zip(merged.iter()) {
            sums[r] += v.abs();
            if r != c {
                sums[c] += v.abs();
            }
        }
        Ok(())
    }

    /// `‖K‖∞`: the largest absolute row sum of the full symmetric matrix, duplicates
    /// summed first (the maximum of [`abs_row_sums`](Self::abs_row_sums)).
    pub fn inf_norm(
        &self,
        values: &[f64],
        merged: &mut Vec<f64>,
        sums: &mut Vec<f64>,
    ) -> Result<f64, LinSolveError> {
        self.abs_row_sums(values, merged, sums)?;
        Ok(sums.iter().fold(0.0f64, |m, v| m.max(*v)))
    }

    /// Absolute row sums `Σ_j |v|` of the full symmetric matrix in one pass, with
    /// duplicated entries *not* summed first, into `sums` (resized to `dim`). Their
    /// maximum bounds `‖K‖∞` (it equals it when no duplicates partly cancel).
    pub fn abs_row_sums_bound(
        &self,
        values: &[f64],
        sums: &mut Vec<f64>,
    ) -> Result<(), LinSolveError> {
        self.check_values(values)?;
        sums.clear();
        sums.resize(self.dim, 0.0);
        for (&(r, c), &v) in self.entries32.iter().zip(values) {
            sums[r as usize] += v.abs();
            if r != c {
                sums[c as usize] += v.abs();
            }
        }
        Ok(())
    }

    /// Dimension of the (square) matrix.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Number of stored entries (duplicates counted separately).
    pub fn nnz(&self) -> usize {
        self.rows.len()
    }

    /// Row index of every entry.
    pub fn rows(&self) -> &[usize] {
        &self.rows
    }

    /// Column index of every entry.
    pub fn cols(&self) -> &[usize] {
        &self.cols
    }

    fn check_values(&self, values: &[f64]) -> Result<(), LinSolveError> {
        if values.len() != self.nnz() {
            return Err(LinSolveError::Usage(format!(
                "{} values given for a pattern of {} entries",
                values.len(),
                self.nnz()
            )));
        }
        Ok(())
    }

    fn check_vector(&self, name: &str, v: &[f64]) -> Result<(), LinSolveError> {
        if v.len() != self.dim {
            return Err(LinSolveError::Usage(format!(
                "{name} has length {}, the matrix has dimension {}",
                v.len(),
                self.dim
            )));
        }
        Ok(())
    }

    /// Symmetric product `y = K x`, with `K` the full symmetric matrix whose lower
    /// triangle holds `values` (in entry order).
    ///
    /// Errors with [`LinSolveError::Usage`] on a length mismatch.
    pub fn mul_vec(&self, values: &[f64], x: &[f64], y: &mut [f64]) -> Result<(), LinSolveError> {
        self.check_values(values)?;
        self.check_vector("x", x)?;
        self.check_vector("y", y)?;
        y.iter_mut().for_each(|v| *v = 0.0);
        for (&(r, c), &v) in self.entries32.iter().zip(values) {
            let (r, c) = (r as usize, c as usize);
            y[r] += v * x[c];
            if r != c {
                y[c] += v * x[r];
            }
        }
        Ok(())
    }

    /// Residual `r = b - K x` (same conventions as [`mul_vec`](Self::mul_vec)).
    pub fn residual(
        &self,
        values: &[f64],
        x: &[f64],
        b: &[f64],
        r: &mut [f64],
    ) -> Result<(), LinSolveError> {
        self.check_vector("b", b)?;
        self.mul_vec(values, x, r)?;
        for (ri, &bi) in r.iter_mut().zip(b) {
            *ri = bi - *ri;
        }
        Ok(())
    }

    /// Largest absolute value among the entries as given (duplicates not summed): a
    /// cheap scale estimate.
    pub fn max_abs(&self, values: &[f64]) -> f64 {
        values.iter().fold(0.0f64, |m, v| m.max(v.abs()))
    }

    /// The full symmetric matrix as a dense row-major `dim × dim` array (duplicates
    /// summed). For tests and tiny problems.
    pub fn to_dense(&self, values: &[f64]) -> Result<Vec<f64>, LinSolveError> {
        self.check_values(values)?;
        let n = self.dim;
        let mut a = vec![0.0; n * n];
        for ((&r, &c), &v) in self.rows.iter().zip(&self.cols).zip(values) {
            a[r * n + c] += v;
            if r != c {
                a[c * n + r] += v;
            }
        }
        Ok(a)
    }
}

/// Checks a lower-triangle pattern (see [`SymmetricLower::new`]).
pub(crate) fn validate_pattern(
    dim: usize,
    rows: &[usize],
    cols: &[usize],
) -> Result<(), LinSolveError> {
    if rows.len() != cols.len() {
        return Err(LinSolveError::InvalidPattern(format!(
            "{} row indices but {} column indices",
            rows.len(),
            cols.len()
        )));
    }
    for (k, (&r, &c)) in rows.iter().zip(cols).enumerate() {
        if r >= dim || c >= dim {
            return Err(LinSolveError::InvalidPattern(format!(
                "entry {k} at ({r}, {c}) is out of range for dimension {dim}"
            )));
        }
        if r < c {
            return Err(LinSolveError::InvalidPattern(format!(
                "entry {k} at ({r}, {c}) is above the diagonal (lower triangle expected)"
            )));
        }
    }
    Ok(())
}

/// Counts positive, negative and zero pivots: `|d| <= zero_tol` is a zero.
pub(crate) fn count_signs(d: impl Iterator<Item = f64>, zero_tol: f64) -> super::Inertia {
    let mut inertia = super::Inertia::default();
    for x in d {
        if x.abs() <= zero_tol {
            inertia.zero += 1;
        } else if x > 0.0 {
            inertia.positive += 1;
        } else {
            inertia.negative += 1;
        }
    }
    inertia
}

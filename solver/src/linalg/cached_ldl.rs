//! An up-looking sparse LDLᵀ kernel whose symbolic work is done once.
//!
//! faer's simplicial LDLᵀ recomputes the pattern of every row of L (an elimination
//! tree walk) in each numeric factorization. An interior-point method factors the
//! same pattern hundreds of times, so this kernel computes, once, the elimination
//! tree, the pattern of every row of L in topological order, and the storage slot of
//! every entry of L; each factorization is then arithmetic on fixed index arrays
//! (32-bit, to halve the index traffic of this memory-bound loop).
//!
//! The algorithm is the classical up-looking factorization: row `k` of L solves
//! `L[0..k, 0..k] D[0..k] l = A[0..k, k]` by a sparse triangular solve whose nonzero
//! pattern is the set of elimination-tree ancestors of the rows of `A[0..k, k]`
//! below `k`. There is no pivoting: the ordering is fixed (AMD, from faer), as in
//! faer's kernels, and a zero pivot is reported as a singular matrix — unless
//! static pivoting is on ([`CachedLdl::set_static_pivoting`]): then a pivot lost to
//! cancellation is replaced by a small one of the sign the caller expects, and the
//! caller's iterative refinement against the true matrix removes the difference.

use super::LinSolveError;

/// Symbolic structure and numeric storage of the factorization of one pattern.
///
/// The matrix is given in the elimination order as the **upper** triangle in CSC
/// form (column `k` holds the entries `(i, k)` with `i <= k`), without duplicates.
#[derive(Clone, Debug)]
pub(crate) struct CachedLdl {
    dim: usize,
    /// Column pointers of the strictly lower part of L.
    l_col_ptr: Vec<usize>,
    /// Row index of every entry of L, ascending within each column.
    l_row: Vec<u32>,
    /// `row_ptr[k]..row_ptr[k + 1]` indexes the pattern of row `k` of L.
    row_ptr: Vec<usize>,
    /// The columns `j < k` with `L[k, j] != 0`, per row, in topological order.
    row_col: Vec<u32>,
    /// Where `L[k, j]` of `row_col` is stored in `l_val`.
    row_slot: Vec<u32>,
    /// Values of the strictly lower part of L.
    l_val: Vec<f64>,
    /// The pivots D.
    d: Vec<f64>,
    /// Dense work vector of the row solves (all zero between rows).
    work: Vec<f64>,
    /// Static pivoting: the expected sign (+1 / −1) of every pivot, elimination
    /// order, 0 where a cancelled pivot is to be reported as zero; empty when off.
    pivot_sign: Vec<i8>,
    /// A pivot `d` with `|d| <= static_tolerance · a` is lost, `a` being the
    /// largest magnitude of the row's entries `A[0..=k, k]` of the matrix (of the
    /// whole row when no term of `d` was nonzero).
    static_tolerance: f64,
    /// Such a pivot becomes `sign · static_perturbation · a`.
    static_perturbation: f64,
    /// Pivots replaced in the last factorization.
    n_perturbed: usize,
    /// The largest magnitude in each row of the full symmetric matrix, computed
    /// only when a pivot without any nonzero term needs it.
    row_scale: Vec<f64>,
}

const NONE: u32 = u32::MAX;

impl CachedLdl {
    /// The symbolic analysis of the upper-triangle CSC pattern `(col_ptr, row_idx)`
    /// of a `dim × dim` matrix. Errors if the pattern is not upper triangular or the
    /// factor does not fit 32-bit indices.
    pub(crate) fn analyze(
        dim: usize,
        col_ptr: &[usize],
        row_idx: &[usize],
    ) -> Result<Self, LinSolveError> {
        if dim >= NONE as usize || col_ptr.len() != dim + 1 {
            return Err(LinSolveError::InvalidPattern(format!(
                "cached LDLᵀ: dimension {dim} with {} column pointers",
                col_ptr.len()
            )));
        }
        for k in 0..dim {
            if let Some(&i) = row_idx[col_ptr[k]..col_ptr[k + 1]].iter().find(|&&i| i > k) {
                return Err(LinSolveError::InvalidPattern(format!(
                    "cached LDLᵀ: entry ({i}, {k}) below the diagonal of an upper CSC"
                )));
            }
        }
        // Elimination tree, with path compression through `ancestor`.
        let mut parent = vec![NONE; dim];
        let mut ancestor = vec![NONE; dim];
        for k in 0..dim {
            for &i in &row_idx[col_ptr[k]..col_ptr[k + 1]] {
                let mut r = i;
                while r < k {
                    let next = ancestor[r];
                    ancestor[r] = k as u32;
                    if next == NONE {
                        parent[r] = k as u32;
                        break;
                    }
                    r = next as usize;
                }
            }
        }
        // Row patterns: the tree paths from each i of column k up to k, each path
        // placed before the ones found earlier (children before their ancestors).
        let mut mark = vec![NONE; dim];
        let mut row_ptr = Vec::with_capacity(dim + 1);
        let mut row_col: Vec<u32> = Vec::new();
        let mut stack = vec![0u32; dim];
        let mut path: Vec<u32> = Vec::new();
        let mut col_count = vec![0usize; dim];
        row_ptr.push(0);
        for k in 0..dim {
            mark[k] = k as u32;
            let mut top = dim;
            for &i in &row_idx[col_ptr[k]..col_ptr[k + 1]] {
                let mut j = i;
                path.clear();
                while mark[j] != k as u32 {
                    path.push(j as u32);
                    mark[j] = k as u32;
                    j = parent[j] as usize;
                }
                for &p in path.iter().rev() {
                    top -= 1;
                    stack[top] = p;
                }
            }
            for &j in &stack[top..dim] {
                col_count[j as usize] += 1;
            }
            row_col.extend_from_slice(&stack[top..dim]);
            row_ptr.push(row_col.len());
        }
        let nnz: usize = col_count.iter().sum();
        if nnz >= NONE as usize {
            return Err(LinSolveError::InvalidPattern(format!(
                "cached LDLᵀ: {nnz} entries in L exceed 32-bit indices"
            )));
        }
        let mut l_col_ptr = Vec::with_capacity(dim + 1);
        l_col_ptr.push(0);
        for &c in &col_count {
            l_col_ptr.push(l_col_ptr.last().copied().unwrap_or(0) + c);
        }
        // Rows are visited in increasing k, so each column's rows come out ascending.
        let mut fill = l_col_ptr[..dim].to_vec();
        let mut l_row = vec![0u32; nnz];
        let mut row_slot = vec![0u32; nnz];
        for k in 0..dim {
            for t in row_ptr[k]..row_ptr[k + 1] {
                let j = row_col[t] as usize;
                l_row[fill[j]] = k as u32;
                row_slot[t] = fill[j] as u32;
                fill[j] += 1;
            }
        }
        Ok(Self {
            dim,
            l_col_ptr,
            l_row,
            row_ptr,
            row_col,
            row_slot,
            l_val: vec![0.0; nnz],
            d: vec![0.0; dim],
            work: vec![0.0; dim],
            pivot_sign: Vec::new(),
            static_tolerance: 0.0,
            static_perturbation: 0.0,
            n_perturbed: 0,
            row_scale: Vec::new(),
        })
    }

    /// Turns static pivoting on (`signs` has one entry per row, elimination order,
    /// each +1 or −1: the sign the pivot of a correctly regularized matrix has, or
    /// 0: no replacement in this row) or off (`signs` empty). A pivot with
    /// `|d| <= tolerance · a`, `a` the largest magnitude among the row's own entries
    /// `A[0..=k, k]` (of its whole row in the symmetric matrix when none of the
    /// pivot's terms was nonzero), is replaced by `sign · perturbation · a`; a row
    /// without any nonzero entry keeps its zero pivot. Errors on a length or value mismatch.
    pub(crate) fn set_static_pivoting(
        &mut self,
        signs: Vec<i8>,
        tolerance: f64,
        perturbation: f64,
    ) -> Result<(), LinSolveError> {
        if !signs.is_empty() && signs.len() != self.dim {
            return Err(LinSolveError::Usage(format!(
                "static pivoting: {} signs for dimension {}",
                signs.len(),
                self.dim
            )));
        }
        if signs.iter().any(|&s| !(-1..=1).contains(&s)) {
            return Err(LinSolveError::Usage(
                "static pivoting: every sign must be +1, -1 or 0".into(),
            ));
        }
        if !(tolerance >= 0.0 && perturbation > 0.0 && perturbation.is_finite()) {
            return Err(LinSolveError::Usage(format!(
                "static pivoting: tolerance {tolerance} must be >= 0 and perturbation \
                 {perturbation} finite and > 0"
            )));
        }
        self.pivot_sign = signs;
        self.static_tolerance = tolerance;
        self.static_perturbation = perturbation;
        Ok(())
    }

    /// Pivots that static pivoting replaced in the last factorization.
    pub(crate) fn perturbed_pivots(&self) -> usize {
        self.n_perturbed
    }

    /// Entries of L (strictly lower) plus the pivots.
    pub(crate) fn factor_nnz(&self) -> usize {
        self.l_val.len() + self.dim
    }

    /// The pivots of the last factorization (elimination order).
    pub(crate) fn pivots(&self) -> &[f64] {
        &self.d
    }

    /// Numeric factorization of the values `values` of the analyzed pattern (same
    /// `col_ptr` / `row_idx`). Returns `false` at a zero or non-finite pivot (the
    /// matrix is singular as far as this unpivoted factorization can tell).
    pub(crate) fn factor(&mut self, col_ptr: &[usize], row_idx: &[usize], values: &[f64]) -> bool {
        self.n_perturbed = 0;
        if self.pivot_sign.is_empty() {
            self.factor_with::<false>(col_ptr, row_idx, values)
        } else {
            self.factor_with::<true>(col_ptr, row_idx, values)
        }
    }

    /// The factorization loop; `STATIC` adds the cancellation test of every pivot
    /// (a separate instance, so that the plain loop carries no extra work).
    fn factor_with<const STATIC: bool>(
        &mut self,
        col_ptr: &[usize],
        row_idx: &[usize],
        values: &[f64],
    ) -> bool {
        let x = &mut self.work;
        let mut row_scale_ready = false;
        for k in 0..self.dim {
            // `own`: the largest magnitude among the row's own entries (static
            // pivoting's scale), gathered in the same pass
            let mut own = 0.0f64;
            for p in col_ptr[k]..col_ptr[k + 1] {
                x[row_idx[p]] += values[p];
                if STATIC {
                    own = own.max(values[p].abs());
                }
            }
            let mut d = x[k];
            // whether any term of d is nonzero (a pivot with none is structurally
            // zero: the variable has no curvature and no coupling yet, and the
            // matrix may well be singular there)
            let mut has_terms = d != 0.0;
            x[k] = 0.0;
            for t in self.row_ptr[k]..self.row_ptr[k + 1] {
                let j = self.row_col[t] as usize;
                let slot = self.row_slot[t] as usize;
                let yj = x[j];
                x[j] = 0.0;
                let start = self.l_col_ptr[j];
                // the entries of column j in the rows above k (computed already)
                for (&i, &l) in self.l_row[start..slot].iter().zip(&self.l_val[start..slot]) {
                    x[i as usize] -= l * yj;
                }
                let l_kj = yj / self.d[j];
                let update = l_kj * yj;
                d -= update;
                if STATIC {
                    has_terms |= update != 0.0;
                }
                self.l_val[slot] = l_kj;
            }
            if STATIC && self.pivot_sign[k] != 0 && d.is_finite() {
                // The test is on the scale of the row's own entries, not on the
                // magnitude of the terms of d: those include the 1/δc of eliminated
                // constraint rows, and a pivot that is the difference of such terms
                // is accurate only to ε times them, but it is not lost. A pivot with
                // no nonzero term (a variable without curvature eliminated before
                // every row it couples to) takes the scale of its whole row.
                let scale = if has_terms {
                    own
                } else {
                    if !row_scale_ready {
                        full_row_scales(col_ptr, row_idx, values, &mut self.row_scale);
                        row_scale_ready = true;
                    }
                    self.row_scale[k]
                };
                if d.abs() <= self.static_tolerance * scale && scale > 0.0 {
                    d = f64::from(self.pivot_sign[k]) * self.static_perturbation * scale;
                    self.n_perturbed += 1;
                }
            }
            if d == 0.0 || !d.is_finite() {
                // leave the work vector clean for the next factorization
                x.iter_mut().for_each(|v| *v = 0.0);
                return false;
            }
            self.d[k] = d;
        }
        true
    }

    /// Solves `L D Lᵀ y = y` in place (elimination order).
    pub(crate) fn solve_in_place(&self, y: &mut [f64]) {
        let n = self.dim;
        for j in 0..n {
            let yj = y[j];
            if yj != 0.0 {
                let (a, b) = (self.l_col_ptr[j], self.l_col_ptr[j + 1]);
                for (&i, &l) in self.l_row[a..b].iter().zip(&self.l_val[a..b]) {
                    y[i as usize] -= l * yj;
                }
            }
        }
        for (v, d) in y.iter_mut().zip(&self.d) {
            *v /= d;
        }
        for j in (0..n).rev() {
            let (a, b) = (self.l_col_ptr[j], self.l_col_ptr[j + 1]);
            let mut s = y[j];
            for (&i, &l) in self.l_row[a..b].iter().zip(&self.l_val[a..b]) {
                s -= l * y[i as usize];
            }
            y[j] = s;
        }
    }
}

/// `scales[i]` = the largest `|A_ij|` of row `i` of the symmetric matrix given by
/// its upper triangle in CSC form.
fn full_row_scales(col_ptr: &[usize], row_idx: &[usize], values: &[f64], scales: &mut Vec<f64>) {
    let dim = col_ptr.len() - 1;
    scales.clear();
    scales.resize(dim, 0.0);
    for k in 0..dim {
        for p in col_ptr[k]..col_ptr[k + 1] {
            let (i, v) = (row_idx[p], values[p].abs());
            scales[i] = scales[i].max(v);
            scales[k] = scales[k].max(v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Upper CSC of a dense symmetric matrix (entries with |a| > 0).
    /// `a x` for a dense matrix given by its rows.
    fn times(a: &[Vec<f64>], x: &[f64]) -> Vec<f64> {
        a.iter()
            .map(|row| row.iter().zip(x).map(|(p, q)| p * q).sum())
            .collect()
    }

    /// Every entry of `got` within `tol` of `want`.
    fn assert_close(got: &[f64], want: &[f64], tol: f64) {
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < tol, "{g} vs {w}");
        }
    }

    fn upper_csc(a: &[Vec<f64>]) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
        let n = a.len();
        let (mut cp, mut ri, mut v) = (vec![0], Vec::new(), Vec::new());
        for k in 0..n {
            for (i, row) in a.iter().enumerate().take(k + 1) {
                if row[k] != 0.0 || i == k {
                    ri.push(i);
                    v.push(row[k]);
                }
            }
            cp.push(ri.len());
        }
        (cp, ri, v)
    }

    #[test]
    fn factors_and_solves_an_indefinite_arrow_matrix() {
        // quasi-definite: [[4, 0, 1], [0, 3, 2], [1, 2, -5]] plus a chain
        let a = vec![
            vec![4.0, 0.0, 1.0, 0.0],
            vec![0.0, 3.0, 2.0, 1.0],
            vec![1.0, 2.0, -5.0, 0.0],
            vec![0.0, 1.0, 0.0, 2.0],
        ];
        let (cp, ri, v) = upper_csc(&a);
        let mut f = CachedLdl::analyze(4, &cp, &ri).unwrap();
        assert!(f.factor(&cp, &ri, &v));
        let negatives = f.pivots().iter().filter(|d| **d < 0.0).count();
        assert_eq!(negatives, 1);
        let x_true = [1.0, -2.0, 0.5, 3.0];
        let mut b = times(&a, &x_true);
        f.solve_in_place(&mut b);
        assert_close(&b, &x_true, 1e-12);
        // a second factorization with other values reuses the analysis
        let v2: Vec<f64> = v.iter().map(|x| 2.0 * x).collect();
        assert!(f.factor(&cp, &ri, &v2));
        let mut b2: Vec<f64> = times(&a, &x_true).iter().map(|v| 2.0 * v).collect();
        f.solve_in_place(&mut b2);
        assert_close(&b2, &x_true, 1e-12);
    }

    #[test]
    fn zero_pivot_is_reported_and_leaves_the_kernel_usable() {
        let a = vec![vec![0.0, 1.0], vec![1.0, 0.0]];
        let (cp, ri, v) = upper_csc(&a);
        let mut f = CachedLdl::analyze(2, &cp, &ri).unwrap();
        assert!(!f.factor(&cp, &ri, &v));
        let ok = [1.0, 1.0, 2.0];
        assert!(f.factor(&cp, &ri, &ok));
        assert_eq!(f.pivots(), &[1.0, 1.0]);
    }

    #[test]
    fn static_pivoting_replaces_a_cancelled_pivot_by_the_expected_sign() {
        // [[H, Jᵀ], [J, 0]] with H = [[1, 1], [1, 1]] singular and J = [1, -1]: the
        // KKT matrix is nonsingular with inertia (2, 1), but the second pivot of H
        // cancels to exactly zero in this order.
        let a = vec![
            vec![1.0, 1.0, 1.0],
            vec![1.0, 1.0, -1.0],
            vec![1.0, -1.0, 0.0],
        ];
        let (cp, ri, v) = upper_csc(&a);
        let mut f = CachedLdl::analyze(3, &cp, &ri).unwrap();
        assert!(
            !f.factor(&cp, &ri, &v),
            "without static pivoting the pivot is zero"
        );
        f.set_static_pivoting(vec![1, 1, -1], 1e-13, 1e-8).unwrap();
        assert!(f.factor(&cp, &ri, &v));
        assert_eq!(f.perturbed_pivots(), 1);
        let signs: Vec<bool> = f.pivots().iter().map(|d| *d > 0.0).collect();
        assert_eq!(signs, [true, true, false], "pivots {:?}", f.pivots());
        // the factor is of a matrix 2e-8 away: one solve is accurate to about that
        let x_true = [1.0, 2.0, -1.0];
        let mut b = times(&a, &x_true);
        f.solve_in_place(&mut b);
        assert_close(&b, &x_true, 1e-6);
        // a pivot of the wrong sign that is not a cancellation is kept
        let b_ind = vec![vec![1.0, 0.0], vec![0.0, -1.0]];
        let (cp, ri, v) = upper_csc(&b_ind);
        let mut g = CachedLdl::analyze(2, &cp, &ri).unwrap();
        g.set_static_pivoting(vec![1, 1], 1e-10, 1e-8).unwrap();
        assert!(g.factor(&cp, &ri, &v));
        assert_eq!(g.perturbed_pivots(), 0);
        assert_eq!(g.pivots(), &[1.0, -1.0]);
        assert!(g.set_static_pivoting(vec![1], 1e-10, 1e-8).is_err());
        assert!(g.set_static_pivoting(vec![1, 2], 1e-10, 1e-8).is_err());
        // sign 0: the cancelled pivot is reported, as without static pivoting
        let (cp, ri, v) = upper_csc(&a);
        f.set_static_pivoting(vec![1, 0, -1], 1e-10, 1e-8).unwrap();
        assert!(!f.factor(&cp, &ri, &v));
    }

    #[test]
    fn static_pivoting_scales_a_pivot_without_terms_by_its_whole_row() {
        // a variable without curvature eliminated first: its pivot is 0 with no term
        // at all; the row's only entry is the coupling 10 to the constraint row
        let a = vec![vec![0.0, 10.0], vec![10.0, -1e-8]];
        let (cp, ri, v) = upper_csc(&a);
        let mut f = CachedLdl::analyze(2, &cp, &ri).unwrap();
        assert!(!f.factor(&cp, &ri, &v));
        f.set_static_pivoting(vec![1, -1], 1e-12, 1e-8).unwrap();
        assert!(f.factor(&cp, &ri, &v));
        assert_eq!(f.perturbed_pivots(), 1);
        assert!((f.pivots()[0] - 1e-7).abs() < 1e-20, "{:?}", f.pivots());
        assert!(f.pivots()[1] < 0.0);
        // an empty row (no entry anywhere) keeps its zero pivot: singular
        let e = vec![vec![0.0, 0.0], vec![0.0, 1.0]];
        let (cp, ri, v) = upper_csc(&e);
        let mut g = CachedLdl::analyze(2, &cp, &ri).unwrap();
        g.set_static_pivoting(vec![1, 1], 1e-12, 1e-8).unwrap();
        assert!(!g.factor(&cp, &ri, &v));
    }

    #[test]
    fn lower_entries_are_rejected() {
        assert!(CachedLdl::analyze(2, &[0, 1, 2], &[1, 1]).is_err());
    }
}

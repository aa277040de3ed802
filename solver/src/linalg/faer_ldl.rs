//! Sparse LDLᵀ on faer 0.24's mid-level Cholesky API.

use std::num::NonZeroUsize;

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::{LdltParams, LdltRegularization};
use faer::sparse::linalg::amd;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, simplicial, supernodal, CholeskySymbolicParams, LdltRef,
    SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{Pair, SparseColMat, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par, Side, Spec};

use super::cached_ldl::CachedLdl;
use super::pattern::{count_signs, validate_pattern};
use super::{Inertia, KktSolver, LinSolveError};

/// Which numeric kernel faer uses, chosen once in [`KktSolver::analyze`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum FactorKind {
    /// faer's AMD ordering and this crate's up-looking kernel whose row patterns are
    /// computed once at `analyze` (see `cached_ldl.rs`): every factorization is then
    /// arithmetic on fixed 32-bit index arrays. The fastest on the interior-point
    /// KKT matrices of this project (OCP-shaped, tiny supernodes).
    #[default]
    Cached,
    /// faer's rule: supernodal when flops / nnz(L) is large, simplicial otherwise.
    Auto,
    /// Column-by-column (up-looking) factorization; best for KKT matrices whose
    /// supernodes are tiny (OCP-shaped problems).
    Simplicial,
    /// Dense kernels on supernodes; pays off when the factor has large dense blocks.
    Supernodal,
}

/// Threads used by the numeric factorization and the solve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Threads {
    /// Single-threaded.
    #[default]
    Sequential,
    /// faer's rayon parallelism with this many threads (0 = all of rayon's threads).
    /// Only the supernodal kernel uses it, inside dense supernode blocks.
    Rayon(usize),
}

/// Settings of [`FaerLdl`]. The defaults suit the interior-point method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaerLdlOptions {
    /// A pivot `d` with `|d| <= zero_pivot_tolerance · max|K_ij|` counts as a zero
    /// eigenvalue (the matrix is reported singular). `0.0` (the default) counts only
    /// the pivots that faer itself rejects (exactly zero or non-finite).
    ///
    /// Keep it well below `δc / max|K_ij|`: with the constraint block regularized by
    /// `−δc I`, AMD may eliminate a constraint row first, and its pivot is then
    /// legitimately `−δc`.
    pub zero_pivot_tolerance: f64,
    /// Simplicial, supernodal or faer's automatic choice.
    pub kind: FactorKind,
    /// Threads for the numeric phase.
    pub threads: Threads,
    /// AMD: a row is "dense" (ordered last) if its degree exceeds `amd_dense · √n`.
    pub amd_dense: f64,
    /// AMD: aggressive element absorption.
    pub amd_aggressive: bool,
    /// Store the matrix permuted into the elimination order at `analyze` and call
    /// faer's low-level numeric kernels directly, instead of letting faer permute the
    /// matrix on every factorization. Same factor, less work per `factor` (default).
    pub prepermute: bool,
}

impl Default for FaerLdlOptions {
    fn default() -> Self {
        let amd = amd::Control::default();
        Self {
            zero_pivot_tolerance: 0.0,
            kind: FactorKind::Cached,
            threads: Threads::Sequential,
            amd_dense: amd.dense,
            amd_aggressive: amd.aggressive,
            prepermute: true,
        }
    }
}

impl FaerLdlOptions {
    fn par(&self) -> Par {
        match self.threads {
            Threads::Sequential => Par::Seq,
            Threads::Rayon(n) => {
                let n = if n == 0 {
                    rayon::current_num_threads()
                } else {
                    n
                };
                Par::Rayon(NonZeroUsize::new(n).unwrap_or(NonZeroUsize::MIN))
            }
        }
    }
}

/// Everything built by `analyze`: the CSC lower triangle, the slot map and the
/// symbolic factorization.
struct Analysis {
    dim: usize,
    /// Number of entries the caller passes to `factor`.
    n_entries: usize,
    /// The matrix in CSC form, its values refilled by every `factor`: the lower
    /// triangle in the caller's order, or (if `prepermuted`) the triangle the numeric
    /// kernel reads in the elimination order.
    mat: SparseColMat<usize, f64>,
    /// Whether `mat` is stored permuted (see [`FaerLdlOptions::prepermute`]).
    prepermuted: bool,
    /// The refill as a gather: `first_source[p]` is the first caller entry summed into
    /// CSC position `p` (`NO_SOURCE` for a diagonal entry the caller does not give).
    first_source: Vec<u32>,
    /// Further caller entries of already-sourced positions, `(position, entry)` in
    /// increasing entry order, so duplicates are summed in the caller's order.
    extra_sources: Vec<(u32, u32)>,
    symbolic: SymbolicCholesky<usize>,
    /// Values of L (with D on its diagonal), `symbolic.len_val()` long.
    l_values: Vec<f64>,
    /// Scratch for both the numeric factorization and the solve.
    mem: MemBuffer,
    /// The cached-pattern kernel ([`FactorKind::Cached`]); `l_values` is unused then.
    cached: Option<CachedLdl>,
    /// `inverse[i]`: position of the caller's index `i` in the elimination order.
    inverse: Vec<usize>,
    /// Permuted right-hand side of the cached kernel's solve.
    permuted_rhs: Vec<f64>,
    /// Whether `l_values` holds a complete, nonsingular factor of the last values.
    factored: bool,
}

/// Whether every value is finite, in a form the compiler vectorizes: `v · 0` is `0`
/// for finite `v` and NaN for ±∞ and NaN, and NaN survives the sums.
fn all_finite(values: &[f64]) -> bool {
    let mut lanes = [0.0f64; 8];
    let mut chunks = values.chunks_exact(8);
    for chunk in &mut chunks {
        for (l, v) in lanes.iter_mut().zip(chunk) {
            *l += v * 0.0;
        }
    }
    let tail: f64 = chunks.remainder().iter().map(|v| v * 0.0).sum();
    (lanes.iter().sum::<f64>() + tail) == 0.0
}

/// Marks a CSC position that no caller entry fills.
const NO_SOURCE: u32 = u32::MAX;

/// The gather arrays of [`Analysis`]: first source per CSC position, then the extra
/// `(position, entry)` pairs.
type Gather = (Vec<u32>, Vec<(u32, u32)>);

/// Turns the scatter map `slot` (caller entry → CSC position) into the gather arrays
/// of [`Analysis`]. Errors if the counts do not fit in `u32`.
fn gather_of(slot: &[usize], nnz: usize) -> Result<Gather, LinSolveError> {
    if slot.len() >= NO_SOURCE as usize || nnz >= NO_SOURCE as usize {
        return Err(LinSolveError::InvalidPattern(format!(
            "{} entries ({nnz} distinct) exceed the supported maximum {}",
            slot.len(),
            NO_SOURCE - 1
        )));
    }
    let mut first = vec![NO_SOURCE; nnz];
    let mut extra = Vec::new();
    for (k, &p) in slot.iter().enumerate() {
        if first[p] == NO_SOURCE {
            first[p] = k as u32;
        } else {
            extra.push((p as u32, k as u32));
        }
    }
    Ok((first, extra))
}

/// Sparse symmetric-indefinite LDLᵀ with a fixed pattern, on faer 0.24.
///
/// * [`analyze`](KktSolver::analyze) builds the lower-triangle CSC pattern once (plus
///   every diagonal entry, so the elimination tree is well defined), a slot map from
///   the caller's entry order to CSC positions (duplicates summed), the AMD ordering
///   and the symbolic factorization.
/// * [`factor`](KktSolver::factor) refills the CSC values in place and runs faer's
///   numeric LDLᵀ into preallocated storage (no allocation); the inertia is the sign
///   count of D read from the factor.
/// * [`solve_in_place`](KktSolver::solve_in_place) uses the last nonsingular factor.
///
/// A zero (or overflowed) pivot, which faer reports as an error, is returned as
/// `Ok(Inertia { positive: 0, negative: 0, zero: 1 })`: the matrix is treated as
/// singular and the counts do not sum to the dimension. Pivots with
/// `|d| <= zero_pivot_tolerance · max|K_ij|` are counted as zero eigenvalues too.
/// After a singular or failed factorization `solve_in_place` returns
/// [`LinSolveError::Usage`].
///
/// # Limitation: no pivoting across the elimination tree
///
/// faer's sparse LDLᵀ does not pivot: the AMD order is used as is, and a zero pivot
/// (for instance a constraint row whose `(2,2)` block entry is exactly zero and is
/// eliminated first) makes the factorization fail. That failure is reported as a
/// singular matrix (`Ok(Inertia { zero: 1, .. })`), never as a panic, but it is *not*
/// a statement about the matrix's true inertia. The caller must therefore always
/// keep `δc > 0` on the constraint block, so that the KKT matrix
/// `[[H + Σ + δw I, Jᵀ], [J, −δc I]]` is quasi-definite once the inertia correction
/// has made the (1,1) block positive definite: quasi-definite matrices have an LDLᵀ
/// factorization for every symmetric ordering (Vanderbei 1995), so the sign count
/// of D is then the true inertia.
pub struct FaerLdl {
    options: FaerLdlOptions,
    analysis: Option<Analysis>,
}

impl Default for FaerLdl {
    fn default() -> Self {
        Self::new(FaerLdlOptions::default())
    }
}

impl std::fmt::Debug for FaerLdl {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut d = f.debug_struct("FaerLdl");
        d.field("options", &self.options);
        if let Some(a) = &self.analysis {
            d.field("dim", &a.dim)
                .field("nnz_lower", &a.mat.val().len())
                .field("nnz_factor", &a.l_values.len())
                .field("supernodal", &self.is_supernodal());
        }
        d.finish()
    }
}

impl FaerLdl {
    /// A solver with the given settings; call [`KktSolver::analyze`] next.
    pub fn new(options: FaerLdlOptions) -> Self {
        Self {
            options,
            analysis: None,
        }
    }

    /// The settings.
    pub fn options(&self) -> &FaerLdlOptions {
        &self.options
    }

    /// Changes the zero-pivot tolerance (see [`FaerLdlOptions::zero_pivot_tolerance`]);
    /// takes effect at the next `factor`.
    pub fn set_zero_pivot_tolerance(&mut self, tol: f64) {
        self.options.zero_pivot_tolerance = tol;
    }

    /// Number of stored entries of the factor L (including D), after `analyze`.
    pub fn factor_nnz(&self) -> Option<usize> {
        self.analysis.as_ref().map(|a| match &a.cached {
            Some(kernel) => kernel.factor_nnz(),
            None => a.l_values.len(),
        })
    }

    /// Number of distinct entries of the lower triangle (with the diagonal), after `analyze`.
    pub fn matrix_nnz(&self) -> Option<usize> {
        self.analysis.as_ref().map(|a| a.mat.val().len())
    }

    /// Whether the symbolic analysis chose the supernodal kernel (`None` before `analyze`).
    pub fn is_supernodal(&self) -> Option<bool> {
        self.analysis
            .as_ref()
            .map(|a| matches!(a.symbolic.raw(), SymbolicCholeskyRaw::Supernodal(_)))
    }

    /// Number of supernodes (`Some(0)` for the simplicial kernel, `None` before `analyze`).
    pub fn n_supernodes(&self) -> Option<usize> {
        self.analysis.as_ref().map(|a| match a.symbolic.raw() {
            SymbolicCholeskyRaw::Simplicial(_) => 0,
            SymbolicCholeskyRaw::Supernodal(s) => s.n_supernodes(),
        })
    }

    /// The pivots D of the last factorization, in elimination (permuted) order;
    /// `None` if there is no complete factor.
    pub fn pivots(&self) -> Option<Vec<f64>> {
        let a = self.analysis.as_ref()?;
        if !a.factored {
            return None;
        }
        if let Some(kernel) = &a.cached {
            return Some(kernel.pivots().to_vec());
        }
        let mut d = Vec::with_capacity(a.dim);
        for_each_pivot(&a.symbolic, &a.l_values, |x| d.push(x));
        Some(d)
    }
}

/// Calls `f` on every pivot of D, read from the factor's storage: the first entry of
/// each column (simplicial) or the diagonal of each supernode's dense block.
fn for_each_pivot(symbolic: &SymbolicCholesky<usize>, l: &[f64], mut f: impl FnMut(f64)) {
    match symbolic.raw() {
        SymbolicCholeskyRaw::Simplicial(s) => {
            let col_ptr = s.col_ptr();
            for j in 0..s.nrows() {
                f(l[col_ptr[j]]);
            }
        }
        SymbolicCholeskyRaw::Supernodal(s) => {
            let factor = supernodal::SupernodalLdltRef::<usize, f64>::new(s, l);
            for k in 0..s.n_supernodes() {
                let block = factor.supernode(k).val();
                for j in 0..block.ncols() {
                    f(block[(j, j)]);
                }
            }
        }
    }
}

impl KktSolver for FaerLdl {
    fn analyze(&mut self, dim: usize, rows: &[usize], cols: &[usize]) -> Result<(), LinSolveError> {
        self.analysis = None;
        validate_pattern(dim, rows, cols)?;

        // The caller's entries plus the full diagonal (a structurally missing diagonal
        // entry is a zero pivot candidate; keeping it in the pattern keeps the
        // elimination tree and the refill simple).
        let (pattern, slot) = csc_with_slots(dim, rows.iter().copied().zip(cols.iter().copied()))?;
        let nnz = pattern.row_idx().len();
        let mat = SparseColMat::new(pattern, vec![0.0; nnz]);

        let cached_kernel = self.options.kind == FactorKind::Cached;
        let threshold = match self.options.kind {
            FactorKind::Auto => SupernodalThreshold::AUTO,
            FactorKind::Simplicial | FactorKind::Cached => SupernodalThreshold::FORCE_SIMPLICIAL,
            FactorKind::Supernodal => SupernodalThreshold::FORCE_SUPERNODAL,
        };
        let params = CholeskySymbolicParams {
            amd_params: amd::Control {
                dense: self.options.amd_dense,
                aggressive: self.options.amd_aggressive,
            },
            supernodal_flop_ratio_threshold: threshold,
            ..Default::default()
        };
        // AMD, not `SymmetricOrdering::Identity`: the Identity path skips the
        // lower-to-upper conversion in faer 0.24 and panics later with Side::Lower.
        let symbolic = factorize_symbolic_cholesky(
            mat.symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            params,
        )
        .map_err(|e| LinSolveError::Backend(format!("symbolic factorization failed: {e:?}")))?;

        let par = self.options.par();
        let ldlt_params = Spec::<LdltParams, f64>::default();
        // Optionally store the matrix already permuted into the elimination order and
        // in the triangle the numeric kernel reads (upper for simplicial, lower for
        // supernodal), so that `factor` skips faer's per-call permutation pass.
        let inverse: Vec<usize> = match symbolic.perm() {
            Some(perm) => perm.arrays().1.to_vec(),
            None => (0..dim).collect(),
        };
        let (mat, slot, prepermuted) = if self.options.prepermute || cached_kernel {
            let upper = matches!(symbolic.raw(), SymbolicCholeskyRaw::Simplicial(_));
            let permuted = rows.iter().zip(cols).map(|(&r, &c)| {
                let (pr, pc) = (inverse[r], inverse[c]);
                let (lo, hi) = if pr < pc { (pr, pc) } else { (pc, pr) };
                if upper {
                    (lo, hi)
                } else {
                    (hi, lo)
                }
            });
            let (pattern, slot) = csc_with_slots(dim, permuted)?;
            let nnz = pattern.row_idx().len();
            (SparseColMat::new(pattern, vec![0.0; nnz]), slot, true)
        } else {
            (mat, slot, false)
        };
        let numeric_scratch = if prepermuted {
            match symbolic.raw() {
                SymbolicCholeskyRaw::Simplicial(_) => {
                    simplicial::factorize_simplicial_numeric_ldlt_scratch::<usize, f64>(dim)
                }
                SymbolicCholeskyRaw::Supernodal(s) => {
                    supernodal::factorize_supernodal_numeric_ldlt_scratch::<usize, f64>(
                        s,
                        par,
                        ldlt_params,
                    )
                }
            }
        } else {
            symbolic.factorize_numeric_ldlt_scratch::<f64>(par, ldlt_params)
        };
        let scratch = StackReq::any_of(&[
            numeric_scratch,
            symbolic.solve_in_place_scratch::<f64>(1, par),
        ]);
        let mem = MemBuffer::try_new(scratch).map_err(|_| {
            LinSolveError::Backend("cannot allocate the factorization workspace".into())
        })?;
        let cached = if cached_kernel {
            let csc = mat.symbolic();
            Some(CachedLdl::analyze(dim, csc.col_ptr(), csc.row_idx())?)
        } else {
            None
        };
        // the cached kernel keeps its own factor storage
        let l_values = if cached.is_some() {
            Vec::new()
        } else {
            vec![0.0; symbolic.len_val()]
        };
        let (first_source, extra_sources) = gather_of(&slot, mat.val().len())?;
        self.analysis = Some(Analysis {
            dim,
            n_entries: rows.len(),
            mat,
            first_source,
            extra_sources,
            prepermuted,
            symbolic,
            l_values,
            mem,
            cached,
            inverse,
            permuted_rhs: vec![0.0; dim],
            factored: false,
        });
        Ok(())
    }

    fn factor(&mut self, values: &[f64]) -> Result<Inertia, LinSolveError> {
        let par = self.options.par();
        let tol = self.options.zero_pivot_tolerance;
        let a = self
            .analysis
            .as_mut()
            .ok_or_else(|| LinSolveError::Usage("factor called before analyze".into()))?;
        a.factored = false;
        if values.len() != a.n_entries {
            return Err(LinSolveError::Usage(format!(
                "{} values given for a pattern of {} entries",
                values.len(),
                a.n_entries
            )));
        }
        // Refill in place: a gather (sequential writes), then the duplicates added in
        // the caller's order. A non-finite value makes its slot non-finite, so one scan
        // of the CSC values checks both.
        let csc = a.mat.val_mut();
        for (v, &k) in csc.iter_mut().zip(&a.first_source) {
            *v = if k == NO_SOURCE {
                0.0
            } else {
                values[k as usize]
            };
        }
        for &(p, k) in &a.extra_sources {
            csc[p as usize] += values[k as usize];
        }
        // Two infinities of opposite sign summed into one slot give NaN, also caught.
        if !all_finite(csc) {
            return Err(LinSolveError::NonFinite);
        }
        // The scale is needed only for a nonzero zero-pivot tolerance.
        let scale = if tol > 0.0 {
            csc.iter().fold(0.0f64, |m, v| m.max(v.abs()))
        } else {
            0.0
        };
        if a.dim == 0 {
            a.factored = true;
            return Ok(Inertia::default());
        }

        if let Some(kernel) = a.cached.as_mut() {
            let csc = a.mat.symbolic();
            let (col_ptr, row_idx) = (csc.col_ptr(), csc.row_idx());
            if !kernel.factor(col_ptr, row_idx, a.mat.val()) {
                return Ok(Inertia {
                    positive: 0,
                    negative: 0,
                    zero: 1,
                });
            }
            let inertia = count_signs(kernel.pivots().iter().copied(), tol * scale);
            a.factored = inertia.zero == 0;
            return Ok(inertia);
        }
        let result = if a.prepermuted {
            let stack = MemStack::new(&mut a.mem);
            match a.symbolic.raw() {
                SymbolicCholeskyRaw::Simplicial(sym) => {
                    simplicial::factorize_simplicial_numeric_ldlt(
                        &mut a.l_values,
                        a.mat.as_ref(),
                        LdltRegularization::default(),
                        sym,
                        stack,
                    )
                }
                SymbolicCholeskyRaw::Supernodal(sym) => {
                    supernodal::factorize_supernodal_numeric_ldlt(
                        &mut a.l_values,
                        a.mat.as_ref(),
                        LdltRegularization::default(),
                        sym,
                        par,
                        stack,
                        Spec::<LdltParams, f64>::default(),
                    )
                }
            }
            .map(|_| ())
        } else {
            a.symbolic
                .factorize_numeric_ldlt(
                    &mut a.l_values,
                    a.mat.as_ref(),
                    Side::Lower,
                    LdltRegularization::default(),
                    par,
                    MemStack::new(&mut a.mem),
                    Spec::<LdltParams, f64>::default(),
                )
                .map(|_| ())
        };
        match result {
            Ok(_) => {}
            // Zero (or overflowed) pivot: singular as far as this unpivoted factorization
            // can tell. The caller raises δc / δw.
            Err(_) => {
                return Ok(Inertia {
                    positive: 0,
                    negative: 0,
                    zero: 1,
                })
            }
        }
        let inertia = count_signs_of(&a.symbolic, &a.l_values, tol * scale);
        a.factored = inertia.zero == 0;
        Ok(inertia)
    }

    fn set_static_pivoting(
        &mut self,
        signs: &[i8],
        tolerance: f64,
        perturbation: f64,
    ) -> Result<bool, LinSolveError> {
        let a = self.analysis.as_mut().ok_or_else(|| {
            LinSolveError::Usage("set_static_pivoting called before analyze".into())
        })?;
        let Some(kernel) = a.cached.as_mut() else {
            // faer's own kernels do not expose their pivots during the factorization
            return Ok(false);
        };
        if !signs.is_empty() && signs.len() != a.dim {
            return Err(LinSolveError::Usage(format!(
                "static pivoting: {} signs for dimension {}",
                signs.len(),
                a.dim
            )));
        }
        let mut permuted = vec![1i8; if signs.is_empty() { 0 } else { a.dim }];
        for (i, &s) in signs.iter().enumerate() {
            permuted[a.inverse[i]] = s;
        }
        kernel.set_static_pivoting(permuted, tolerance, perturbation)?;
        Ok(true)
    }

    fn perturbed_pivots(&self) -> usize {
        self.analysis
            .as_ref()
            .and_then(|a| a.cached.as_ref())
            .map_or(0, |k| k.perturbed_pivots())
    }

    fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinSolveError> {
        let par = self.options.par();
        let a = self
            .analysis
            .as_mut()
            .ok_or_else(|| LinSolveError::Usage("solve called before analyze".into()))?;
        if !a.factored {
            return Err(LinSolveError::Usage(
                "solve called without a successful nonsingular factorization".into(),
            ));
        }
        if rhs.len() != a.dim {
            return Err(LinSolveError::Usage(format!(
                "right-hand side has length {}, the matrix has dimension {}",
                rhs.len(),
                a.dim
            )));
        }
        if rhs.iter().any(|v| !v.is_finite()) {
            return Err(LinSolveError::NonFinite);
        }
        if a.dim == 0 {
            return Ok(());
        }
        let dim = a.dim;
        if let Some(kernel) = &a.cached {
            let y = &mut a.permuted_rhs;
            for (i, &v) in rhs.iter().enumerate() {
                y[a.inverse[i]] = v;
            }
            kernel.solve_in_place(y);
            for (i, v) in rhs.iter_mut().enumerate() {
                *v = y[a.inverse[i]];
            }
            return Ok(());
        }
        let ldlt = LdltRef::<usize, f64>::new(&a.symbolic, &a.l_values);
        let rhs_mat = MatMut::from_column_major_slice_mut(rhs, dim, 1);
        ldlt.solve_in_place_with_conj(Conj::No, rhs_mat, par, MemStack::new(&mut a.mem));
        Ok(())
    }
}

/// CSC pattern of `entries` plus the full diagonal, and the slot map: the position
/// in the CSC value array of each entry (duplicates share a slot).
fn csc_with_slots(
    dim: usize,
    entries: impl Iterator<Item = (usize, usize)> + Clone,
) -> Result<(SymbolicSparseColMat<usize>, Vec<usize>), LinSolveError> {
    let mut pairs: Vec<Pair<usize, usize>> = Vec::new();
    pairs.extend(entries.clone().map(|(r, c)| Pair::new(r, c)));
    pairs.extend((0..dim).map(|i| Pair::new(i, i)));
    let (pattern, _argsort) = SymbolicSparseColMat::<usize>::try_new_from_indices(dim, dim, &pairs)
        .map_err(|e| LinSolveError::InvalidPattern(format!("faer rejected the pattern: {e:?}")))?;
    // Binary search of each entry's row in its (sorted, deduplicated) column.
    let col_ptr = pattern.col_ptr();
    let row_idx = pattern.row_idx();
    let mut slot = Vec::with_capacity(pairs.len() - dim);
    for (k, (r, c)) in entries.enumerate() {
        let start = col_ptr[c];
        let pos = row_idx[start..col_ptr[c + 1]]
            .binary_search(&r)
            .map_err(|_| {
                LinSolveError::Backend(format!(
                    "entry {k} at ({r}, {c}) missing from the CSC pattern"
                ))
            })?;
        slot.push(start + pos);
    }
    Ok((pattern, slot))
}

fn count_signs_of(symbolic: &SymbolicCholesky<usize>, l: &[f64], zero_tol: f64) -> Inertia {
    // Collect through a closure without allocating: count on the fly.
    let mut inertia = Inertia::default();
    for_each_pivot(symbolic, l, |d| {
        let one = count_signs(std::iter::once(d), zero_tol);
        inertia.positive += one.positive;
        inertia.negative += one.negative;
        inertia.zero += one.zero;
    });
    inertia
}

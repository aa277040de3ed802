//! MINCO for `s = 4` (AutoTrans's payload trajectory): `M` pieces of degree 7,
//! C⁶ at the inner waypoints, fixed head and tail `(p, v, a, j)`.
//!
//! The `8M × 3` coefficients solve the banded system `A(T) C = b(q)` (rows:
//! 4 head rows, 8 rows per inner junction — continuity of derivatives 4, 5, 6,
//! the waypoint, continuity of derivatives 0..3 — and 4 tail rows). `A` is
//! factorised by an LU without pivoting in band storage, `O(M)`. A cost
//! `K(C, T)` is pulled back to the waypoints and durations by the adjoint:
//! `Aᵀ G = ∂K/∂C`, `dK/dq_i = G[waypoint row i]`,
//! `dK/dT_i = ∂K/∂T_i − Σ_r G_r · p_i^{(d_r+1)}(T_i)` over the rows `r` that
//! evaluate derivative `d_r` of piece `i` at its end.

use thiserror::Error;

/// Coefficients per piece and axis (degree 7).
pub const COEFFS: usize = 8;

/// Why the MINCO system could not be set up.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum MincoError {
    /// No piece, or the waypoint and duration counts do not match.
    #[error("MINCO needs M ≥ 1 durations and M − 1 inner waypoints (got {durations} durations, {waypoints} waypoints)")]
    BadSize {
        /// Durations given.
        durations: usize,
        /// Inner waypoints given.
        waypoints: usize,
    },
    /// A duration is not finite and positive, or a point is not finite.
    #[error("MINCO input not finite or a duration ≤ 0")]
    BadValue,
    /// A zero pivot in the band LU (durations far out of scale).
    #[error("MINCO band LU: zero pivot at row {0}")]
    Singular(usize),
}

/// `β_d(t)[k] = k!/(k−d)! t^{k−d}`: row `d` of the basis derivatives at `t`.
pub fn basis(d: usize, t: f64) -> [f64; COEFFS] {
    let mut b = [0.0; COEFFS];
    for (k, bk) in b.iter_mut().enumerate().skip(d) {
        let mut f = 1.0;
        for m in (k - d + 1)..=k {
            f *= m as f64;
        }
        *bk = f * t.powi((k - d) as i32);
    }
    b
}

/// A square band matrix with its LU factors (no pivoting) in place.
#[derive(Clone, Debug)]
struct BandLu {
    n: usize,
    kl: usize,
    ku: usize,
    data: Vec<f64>,
}

impl BandLu {
    fn new(n: usize, kl: usize, ku: usize) -> Self {
        BandLu {
            n,
            kl,
            ku,
            data: vec![0.0; n * (kl + ku + 1)],
        }
    }
    #[inline]
    fn idx(&self, i: usize, j: usize) -> usize {
        debug_assert!(j + self.kl >= i && j <= i + self.ku);
        i * (self.kl + self.ku + 1) + (j + self.kl - i)
    }
    #[inline]
    fn get(&self, i: usize, j: usize) -> f64 {
        self.data[self.idx(i, j)]
    }
    #[inline]
    fn set(&mut self, i: usize, j: usize, v: f64) {
        let k = self.idx(i, j);
        self.data[k] = v;
    }
    fn factorize(&mut self) -> Result<(), MincoError> {
        let n = self.n;
        for k in 0..n {
            let piv = self.get(k, k);
            if !piv.is_finite() || piv.abs() <= 1e-300 {
                return Err(MincoError::Singular(k));
            }
            for i in (k + 1)..n.min(k + self.kl + 1) {
                let aik = self.get(i, k);
                if aik == 0.0 {
                    continue;
                }
                let l = aik / piv;
                self.set(i, k, l);
                for j in (k + 1)..n.min(k + self.ku + 1) {
                    let v = self.get(i, j) - l * self.get(k, j);
                    self.set(i, j, v);
                }
            }
        }
        Ok(())
    }
    /// Solves `A x = b` in place (3 right-hand sides).
    fn solve(&self, b: &mut [[f64; 3]]) {
        let n = self.n;
        for i in 0..n {
            for j in i.saturating_sub(self.kl)..i {
                let l = self.get(i, j);
                if l != 0.0 {
                    for d in 0..3 {
                        b[i][d] -= l * b[j][d];
                    }
                }
            }
        }
        for i in (0..n).rev() {
            for j in (i + 1)..n.min(i + self.ku + 1) {
                let u = self.get(i, j);
                if u != 0.0 {
                    for d in 0..3 {
                        b[i][d] -= u * b[j][d];
                    }
                }
            }
            let p = self.get(i, i);
            for d in 0..3 {
                b[i][d] /= p;
            }
        }
    }
    /// Solves `Aᵀ x = b` in place.
    fn solve_transposed(&self, b: &mut [[f64; 3]]) {
        let n = self.n;
        // Uᵀ z = b (forward).
        for i in 0..n {
            for j in i.saturating_sub(self.ku)..i {
                let u = self.get(j, i);
                if u != 0.0 {
                    for d in 0..3 {
                        b[i][d] -= u * b[j][d];
                    }
                }
            }
            let p = self.get(i, i);
            for d in 0..3 {
                b[i][d] /= p;
            }
        }
        // Lᵀ x = z (backward).
        for i in (0..n).rev() {
            for j in (i + 1)..n.min(i + self.kl + 1) {
                let l = self.get(j, i);
                if l != 0.0 {
                    for d in 0..3 {
                        b[i][d] -= l * b[j][d];
                    }
                }
            }
        }
    }
}

/// The derivative order each end row `r` (0..8) of an inner piece evaluates.
const JUNCTION_ORDERS: [usize; 8] = [4, 5, 6, 0, 0, 1, 2, 3];

/// A MINCO (`s = 4`) trajectory: head and tail states, inner waypoints,
/// durations and the coefficients.
#[derive(Clone, Debug)]
pub struct Minco {
    head: [[f64; 3]; 4],
    tail: [[f64; 3]; 4],
    durations: Vec<f64>,
    lu: BandLu,
    coeffs: Vec<[f64; 3]>,
}

impl Minco {
    /// The MINCO through `waypoints` (M − 1 inner points) with `durations` (M),
    /// from `head` to `tail` (`[p, v, a, j]` each).
    pub fn new(
        head: [[f64; 3]; 4],
        tail: [[f64; 3]; 4],
        waypoints: &[[f64; 3]],
        durations: &[f64],
    ) -> Result<Self, MincoError> {
        let m = durations.len();
        if m == 0 || waypoints.len() + 1 != m {
            return Err(MincoError::BadSize {
                durations: m,
                waypoints: waypoints.len(),
            });
        }
        let finite = |p: &[f64; 3]| p.iter().all(|x| x.is_finite());
        if !durations.iter().all(|t| t.is_finite() && *t > 0.0)
            || !waypoints.iter().all(finite)
            || !head.iter().chain(tail.iter()).all(finite)
        {
            return Err(MincoError::BadValue);
        }
        let n = COEFFS * m;
        let mut lu = BandLu::new(n, 11, 11);
        let mut b = vec![[0.0; 3]; n];
        let fact = [1.0, 1.0, 2.0, 6.0];
        for d in 0..4 {
            lu.set(d, d, fact[d]);
            b[d] = head[d];
        }
        for i in 0..m - 1 {
            let t = durations[i];
            let r0 = 4 + COEFFS * i;
            for (r, &d) in JUNCTION_ORDERS.iter().enumerate() {
                let row = r0 + r;
                let beta = basis(d, t);
                for k in 0..COEFFS {
                    if beta[k] != 0.0 {
                        lu.set(row, COEFFS * i + k, beta[k]);
                    }
                }
                if r == 3 {
                    b[row] = waypoints[i];
                } else {
                    // − p_{i+1}^{(d)}(0) = − d! c_{i+1, d}
                    let f: f64 = (1..=d).map(|x| x as f64).product();
                    lu.set(row, COEFFS * (i + 1) + d, -f);
                }
            }
        }
        let t = durations[m - 1];
        for d in 0..4 {
            let row = n - 4 + d;
            let beta = basis(d, t);
            for k in 0..COEFFS {
                if beta[k] != 0.0 {
                    lu.set(row, COEFFS * (m - 1) + k, beta[k]);
                }
            }
            b[row] = tail[d];
        }
        lu.factorize()?;
        lu.solve(&mut b);
        if !b.iter().all(finite) {
            return Err(MincoError::BadValue);
        }
        Ok(Minco {
            head,
            tail,
            durations: durations.to_vec(),
            lu,
            coeffs: b,
        })
    }

    /// Number of pieces `M`.
    pub fn pieces(&self) -> usize {
        self.durations.len()
    }
    /// The piece durations.
    pub fn durations(&self) -> &[f64] {
        &self.durations
    }
    /// Total duration `Σ T_i`.
    pub fn total_duration(&self) -> f64 {
        self.durations.iter().sum()
    }
    /// The head state `[p, v, a, j]`.
    pub fn head(&self) -> &[[f64; 3]; 4] {
        &self.head
    }
    /// The tail state `[p, v, a, j]`.
    pub fn tail(&self) -> &[[f64; 3]; 4] {
        &self.tail
    }
    /// The coefficients of piece `i` (8 rows of 3 axes, `c_0..c_7`).
    pub fn piece_coeffs(&self, i: usize) -> &[[f64; 3]] {
        &self.coeffs[COEFFS * i..COEFFS * (i + 1)]
    }
    /// Derivative `d` of piece `i` at local time `t`.
    pub fn piece_derivative(&self, i: usize, d: usize, t: f64) -> [f64; 3] {
        let beta = basis(d, t);
        let c = self.piece_coeffs(i);
        let mut out = [0.0; 3];
        for k in d..COEFFS {
            for a in 0..3 {
                out[a] += beta[k] * c[k][a];
            }
        }
        out
    }
    /// Derivative `d` of the trajectory at global time `t` (clamped to `[0, T]`).
    pub fn derivative_at(&self, d: usize, t: f64) -> [f64; 3] {
        let mut t = t.clamp(0.0, self.total_duration());
        for (i, &ti) in self.durations.iter().enumerate() {
            if t <= ti || i + 1 == self.durations.len() {
                return self.piece_derivative(i, d, t.min(ti));
            }
            t -= ti;
        }
        self.tail[d.min(3)]
    }

    /// The control effort `∫ ‖x⁽⁴⁾‖²` and its explicit partials
    /// (added to `grad_c` (8M) and `grad_t` (M)).
    pub fn energy(&self, grad_c: &mut [[f64; 3]], grad_t: &mut [f64]) -> f64 {
        let mut e = 0.0;
        let ff = |k: usize| -> f64 { ((k - 3)..=k).map(|x| x as f64).product() };
        for i in 0..self.pieces() {
            let t = self.durations[i];
            let c = self.piece_coeffs(i);
            for k in 4..COEFFS {
                for l in 4..COEFFS {
                    let p = (k + l - 7) as i32;
                    let w = ff(k) * ff(l) / p as f64 * t.powi(p);
                    for a in 0..3 {
                        e += w * c[k][a] * c[l][a];
                        grad_c[COEFFS * i + k][a] += 2.0 * w * c[l][a];
                    }
                }
            }
            let s = self.piece_derivative(i, 4, t);
            grad_t[i] += s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
        }
        e
    }

    /// Pulls a cost's partials back through the system: given `∂K/∂C` (8M) and
    /// the explicit `∂K/∂T` in `grad_t` (M), adds the implicit part to `grad_t`
    /// and writes `dK/dq` (M − 1) into `grad_q`.
    pub fn propagate(&self, grad_c: &[[f64; 3]], grad_t: &mut [f64], grad_q: &mut [[f64; 3]]) {
        let m = self.pieces();
        let mut g = grad_c.to_vec();
        self.lu.solve_transposed(&mut g);
        let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        for i in 0..m - 1 {
            let t = self.durations[i];
            let r0 = 4 + COEFFS * i;
            grad_q[i] = g[r0 + 3];
            for (r, &d) in JUNCTION_ORDERS.iter().enumerate() {
                grad_t[i] -= dot(&g[r0 + r], &self.piece_derivative(i, d + 1, t));
            }
        }
        let n = COEFFS * m;
        let t = self.durations[m - 1];
        for d in 0..4 {
            grad_t[m - 1] -= dot(&g[n - 4 + d], &self.piece_derivative(m - 1, d + 1, t));
        }
    }
}

/// AutoTrans's (GCOPTER's) smooth map of a virtual time `τ ∈ ℝ` to `T > 0`:
/// `T = τ²/2 + τ + 1` for `τ > 0`, `2/(τ² − 2τ + 2)` otherwise; returns `(T, dT/dτ)`.
pub fn time_of_tau(tau: f64) -> (f64, f64) {
    if tau > 0.0 {
        (0.5 * tau * tau + tau + 1.0, tau + 1.0)
    } else {
        let den = 0.5 * tau * tau - tau + 1.0;
        (1.0 / den, (1.0 - tau) / (den * den))
    }
}

/// The inverse of [`time_of_tau`] (for `T > 0`).
pub fn tau_of_time(t: f64) -> f64 {
    if t > 1.0 {
        (2.0 * t - 1.0).sqrt() - 1.0
    } else {
        1.0 - (2.0 / t - 1.0).sqrt()
    }
}

//! A Euclidean signed distance field on a voxel grid, as AutoTrans builds it
//! (baselines §1.8): occupancy of the voxel centres inside the scene's
//! polytopes, dilated by `ceil(inflation / resolution)` voxels (a cube), the
//! exact squared EDT (Felzenszwalb–Huttenlocher 1-D lower envelopes along z,
//! y, x) of the occupied and of the free voxels, and
//! `d = d_out − d_in (+ resolution where d_in > 0)`. Queries interpolate the
//! 8 surrounding voxel centres trilinearly; the gradient is that of the
//! trilinear cell (discontinuous across cell faces, as in AutoTrans).

use polyfly_planner::scene::Obstacle;

/// A signed distance field on a regular grid.
#[derive(Clone, Debug)]
pub struct Esdf {
    origin: [f64; 3],
    resolution: f64,
    size: [usize; 3],
    dist: Vec<f64>,
}

/// Distances beyond this (m) are not needed and keep the EDT finite.
const FAR: f64 = 1e10;

/// The 1-D squared distance transform of `f` (lower envelope of parabolas).
fn edt_1d(f: &[f64], out: &mut [f64], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    let inter = |q: usize, p: usize| {
        ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q as f64 - p as f64))
    };
    for q in 1..n {
        let mut s = inter(q, v[k]);
        while s <= z[k] {
            k -= 1;
            s = inter(q, v[k]);
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    k = 0;
    for (q, o) in out.iter_mut().enumerate() {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let d = q as f64 - v[k] as f64;
        *o = d * d + f[v[k]];
    }
}

/// The exact squared EDT (in voxels²) to the voxels where `seed` is true.
fn squared_edt(seed: &[bool], size: [usize; 3]) -> Vec<f64> {
    let [nx, ny, nz] = size;
    let idx = |i: usize, j: usize, k: usize| (i * ny + j) * nz + k;
    let mut g: Vec<f64> = seed.iter().map(|&s| if s { 0.0 } else { FAR }).collect();
    let nmax = nx.max(ny).max(nz);
    let (mut f, mut out) = (vec![0.0; nmax], vec![0.0; nmax]);
    let (mut v, mut z) = (vec![0usize; nmax], vec![0.0; nmax + 1]);
    // z, then y, then x.
    for i in 0..nx {
        for j in 0..ny {
            for k in 0..nz {
                f[k] = g[idx(i, j, k)];
            }
            edt_1d(&f[..nz], &mut out[..nz], &mut v, &mut z);
            for k in 0..nz {
                g[idx(i, j, k)] = out[k];
            }
        }
    }
    for i in 0..nx {
        for k in 0..nz {
            for j in 0..ny {
                f[j] = g[idx(i, j, k)];
            }
            edt_1d(&f[..ny], &mut out[..ny], &mut v, &mut z);
            for j in 0..ny {
                g[idx(i, j, k)] = out[j];
            }
        }
    }
    for j in 0..ny {
        for k in 0..nz {
            for i in 0..nx {
                f[i] = g[idx(i, j, k)];
            }
            edt_1d(&f[..nx], &mut out[..nx], &mut v, &mut z);
            for i in 0..nx {
                g[idx(i, j, k)] = out[i];
            }
        }
    }
    g
}

/// The most voxels a field may have (memory guard).
pub const MAX_VOXELS: usize = 40_000_000;

impl Esdf {
    /// The field of `obstacles` on the box `[lo, hi]` at `resolution` (m), the
    /// occupancy dilated by `ceil(inflation / resolution)` voxels. `None` if the
    /// box is empty or not finite, the resolution not positive, or the grid
    /// larger than [`MAX_VOXELS`].
    pub fn new(
        obstacles: &[Obstacle],
        lo: [f64; 3],
        hi: [f64; 3],
        resolution: f64,
        inflation: f64,
    ) -> Option<Esdf> {
        if !(resolution.is_finite()
            && resolution > 0.0
            && inflation.is_finite()
            && inflation >= 0.0)
        {
            return None;
        }
        let mut size = [0usize; 3];
        for d in 0..3 {
            if !(lo[d].is_finite() && hi[d].is_finite() && hi[d] > lo[d]) {
                return None;
            }
            size[d] = ((hi[d] - lo[d]) / resolution).ceil() as usize + 1;
        }
        let total = size[0].checked_mul(size[1])?.checked_mul(size[2])?;
        if total > MAX_VOXELS {
            return None;
        }
        let [nx, ny, nz] = size;
        let idx = |i: usize, j: usize, k: usize| (i * ny + j) * nz + k;
        let centre = |i: usize, j: usize, k: usize| {
            [
                lo[0] + i as f64 * resolution,
                lo[1] + j as f64 * resolution,
                lo[2] + k as f64 * resolution,
            ]
        };
        let mut occ = vec![false; total];
        for o in obstacles {
            // Bounding box of the obstacle's vertices limits the voxels tested.
            let (blo, bhi) = match o.polytope() {
                Ok(p) => p.vertices().iter().fold(
                    ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
                    |(mut a, mut b), v| {
                        for d in 0..3 {
                            a[d] = a[d].min(v[d]);
                            b[d] = b[d].max(v[d]);
                        }
                        (a, b)
                    },
                ),
                Err(_) => continue,
            };
            let range = |d: usize| {
                let a = ((blo[d] - lo[d]) / resolution).floor().max(0.0) as usize;
                let b = (((bhi[d] - lo[d]) / resolution).ceil().max(0.0) as usize).min(size[d] - 1);
                a..=b
            };
            for i in range(0) {
                for j in range(1) {
                    for k in range(2) {
                        if o.max_violation(centre(i, j, k)) <= 1e-9 {
                            occ[idx(i, j, k)] = true;
                        }
                    }
                }
            }
        }
        let n_inf = (inflation / resolution - 1e-9).ceil().max(0.0) as usize;
        if n_inf > 0 {
            // Cube dilation, one axis at a time (separable).
            for axis in 0..3 {
                let src = occ.clone();
                for i in 0..nx {
                    for j in 0..ny {
                        for k in 0..nz {
                            if !src[idx(i, j, k)] {
                                continue;
                            }
                            let c = [i, j, k];
                            let a = c[axis].saturating_sub(n_inf);
                            let b = (c[axis] + n_inf).min(size[axis] - 1);
                            for s in a..=b {
                                let mut t = c;
                                t[axis] = s;
                                occ[idx(t[0], t[1], t[2])] = true;
                            }
                        }
                    }
                }
            }
        }
        let free: Vec<bool> = occ.iter().map(|o| !o).collect();
        let any_occ = occ.iter().any(|&o| o);
        let any_free = free.iter().any(|&f| f);
        let d_out = if any_occ {
            squared_edt(&occ, size)
        } else {
            vec![FAR; total]
        };
        let d_in = if any_free {
            squared_edt(&free, size)
        } else {
            vec![FAR; total]
        };
        let dist = d_out
            .iter()
            .zip(&d_in)
            .map(|(&o, &i)| {
                let (o, i) = (o.sqrt() * resolution, i.sqrt() * resolution);
                let mut d = o - i;
                if i > 0.0 {
                    d += resolution;
                }
                d
            })
            .collect();
        Some(Esdf {
            origin: lo,
            resolution,
            size,
            dist,
        })
    }

    /// The grid resolution, m.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// The distance stored at voxel `(i, j, k)` (no interpolation).
    pub fn voxel(&self, i: usize, j: usize, k: usize) -> f64 {
        self.dist[(i * self.size[1] + j) * self.size[2] + k]
    }

    /// The trilinear distance at `p` and its gradient (the point is clamped to
    /// the grid; the gradient is 0 along a clamped axis).
    pub fn distance_gradient(&self, p: &[f64; 3]) -> (f64, [f64; 3]) {
        let mut base = [0usize; 3];
        let mut frac = [0.0; 3];
        let mut clamped = [false; 3];
        for d in 0..3 {
            let x = (p[d] - self.origin[d]) / self.resolution;
            let max = (self.size[d] - 1) as f64;
            let xc = if x.is_finite() {
                x.clamp(0.0, max)
            } else {
                0.0
            };
            clamped[d] = xc != x;
            if self.size[d] == 1 {
                base[d] = 0;
                frac[d] = 0.0;
                continue;
            }
            let b = (xc.floor() as usize).min(self.size[d] - 2);
            base[d] = b;
            frac[d] = xc - b as f64;
        }
        let step = |d: usize| usize::from(self.size[d] > 1);
        let mut c = [[[0.0; 2]; 2]; 2];
        for (a, ca) in c.iter_mut().enumerate() {
            for (b, cb) in ca.iter_mut().enumerate() {
                for (e, ce) in cb.iter_mut().enumerate() {
                    *ce = self.voxel(
                        base[0] + a * step(0),
                        base[1] + b * step(1),
                        base[2] + e * step(2),
                    );
                }
            }
        }
        let [fx, fy, fz] = frac;
        let lerp = |a: f64, b: f64, t: f64| a + (b - a) * t;
        // Along x first.
        let c00 = lerp(c[0][0][0], c[1][0][0], fx);
        let c01 = lerp(c[0][0][1], c[1][0][1], fx);
        let c10 = lerp(c[0][1][0], c[1][1][0], fx);
        let c11 = lerp(c[0][1][1], c[1][1][1], fx);
        let c0 = lerp(c00, c10, fy);
        let c1 = lerp(c01, c11, fy);
        let value = lerp(c0, c1, fz);
        let gz = c1 - c0;
        let gy = lerp(c10 - c00, c11 - c01, fz);
        let dx = |b: usize, e: usize| c[1][b][e] - c[0][b][e];
        let gx = lerp(
            lerp(dx(0, 0), dx(1, 0), fy),
            lerp(dx(0, 1), dx(1, 1), fy),
            fz,
        );
        let mut g = [gx, gy, gz];
        for d in 0..3 {
            g[d] = if clamped[d] || self.size[d] == 1 {
                0.0
            } else {
                g[d] / self.resolution
            };
        }
        (value, g)
    }
}

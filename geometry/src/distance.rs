//! Exact distances between convex polytopes, signed distance (penetration depth
//! when they overlap), and the separating-axis test for two boxes.
//!
//! The distance of two separated polytopes comes from GJK on their vertex sets
//! (parry3d-f64), accepted only with a certificate: for the unit direction `n`
//! between the two closest points found, the gap of the supports along `n` is a
//! lower bound of the distance and the length of the segment an upper bound, and
//! the two must agree to [`GJK_CERTIFICATE_TOLERANCE`]. Everything else (contact,
//! overlap, a certificate that fails, non-finite input) goes to the Clarabel SOCP
//! [`polytope_distance_socp`], about 60 times slower.

use crate::boxes::{OrientedBox, BOX_EDGES};
use crate::convex::{is_solved, Cone, ConicProgram};
use crate::error::GeometryError;
use crate::polytope::Polytope;
use crate::vec3;

/// The Euclidean distance between two polytopes with a pair of closest points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DistanceResult {
    /// `min ‖z_a − z_b‖` over `z_a ∈ A`, `z_b ∈ B`, metres (0 if they intersect).
    pub distance: f64,
    /// A closest point of `A`.
    pub point_a: [f64; 3],
    /// A closest point of `B`.
    pub point_b: [f64; 3],
}

/// The signed distance: the distance when the sets are apart, minus the
/// penetration depth (the length of the shortest translation that separates
/// them) when they overlap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignedDistance {
    /// Signed distance, metres: `> 0` apart, `< 0` overlapping.
    pub value: f64,
    /// Unit direction from `B` towards `A`: translating `A` by `s · normal`
    /// with `s > −value` separates the sets (when overlapping); for separated
    /// sets, `(point_a − point_b)/value`.
    pub normal: [f64; 3],
    /// Witness point of `A`. Apart: the closest point. Overlapping: a point with
    /// `point_b − point_a = −value · normal` (the deepest pair).
    pub point_a: [f64; 3],
    /// Witness point of `B` (see `point_a`).
    pub point_b: [f64; 3],
}

/// The largest gap (m) between the upper bound (the closest points' distance) and
/// the lower bound (the support gap along their direction) for which a GJK
/// distance is accepted; Clarabel's own distances are accurate to about 1e-8 m.
pub const GJK_CERTIFICATE_TOLERANCE: f64 = 1e-10;

/// The exact distance between `A` and `B` with closest points: GJK with its
/// certificate when the sets are apart by more than [`CONTACT_TOLERANCE`],
/// otherwise (or when the certificate fails) [`polytope_distance_socp`].
pub fn polytope_distance(a: &Polytope, b: &Polytope) -> Result<DistanceResult, GeometryError> {
    match gjk_distance(a, b) {
        Some(d) => Ok(d),
        None => polytope_distance_socp(a, b),
    }
}

/// A polytope as parry's support map (its vertex support, [`Polytope::support`]).
struct VertexSet<'a>(&'a Polytope);

impl parry3d_f64::shape::SupportMap for VertexSet<'_> {
    fn local_support_point(&self, dir: parry3d_f64::math::Vector) -> parry3d_f64::math::Vector {
        let (_, v) = self.0.support(&[dir.x, dir.y, dir.z]);
        parry3d_f64::math::Vector::new(v[0], v[1], v[2])
    }
}

/// The certified GJK distance of two separated polytopes (`None`: touching,
/// overlapping, non-finite, or not certified; the caller solves the SOCP).
fn gjk_distance(a: &Polytope, b: &Polytope) -> Option<DistanceResult> {
    use parry3d_f64::query::closest_points::closest_points_support_map_support_map;
    use parry3d_f64::query::ClosestPoints;
    let (va, vb) = (a.vertices(), b.vertices());
    let finite = |v: &[[f64; 3]]| v.iter().flatten().all(|x| x.is_finite());
    if va.is_empty() || vb.is_empty() || !finite(va) || !finite(vb) {
        return None;
    }
    let ClosestPoints::WithinMargin(p, q) = closest_points_support_map_support_map(
        &parry3d_f64::math::Pose::IDENTITY,
        &VertexSet(a),
        &VertexSet(b),
        f64::MAX,
    ) else {
        return None;
    };
    let (point_a, point_b) = ([p.x, p.y, p.z], [q.x, q.y, q.z]);
    let d = vec3::sub(&point_a, &point_b);
    let upper = vec3::norm(&d);
    if !(upper > CONTACT_TOLERANCE && upper.is_finite()) {
        return None;
    }
    // gap along n = d/‖d‖: min over A minus max over B, a lower bound of the distance
    let n = vec3::scale(&d, 1.0 / upper);
    let lower = -a.support(&vec3::neg(&n)).0 - b.support(&n).0;
    if upper - lower > GJK_CERTIFICATE_TOLERANCE {
        return None;
    }
    Some(DistanceResult {
        distance: upper,
        point_a,
        point_b,
    })
}

/// The exact distance between `A` and `B` with closest points, from the SOCP
/// `min τ  s.t.  A z_a ≤ b_A, B z_b ≤ b_B, ‖z_a − z_b‖₂ ≤ τ` (Clarabel): the
/// reference and fallback of [`polytope_distance`].
pub fn polytope_distance_socp(a: &Polytope, b: &Polytope) -> Result<DistanceResult, GeometryError> {
    let (ma, mb) = (a.num_faces(), b.num_faces());
    let mut prog = ConicProgram {
        n: 7,
        q: vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        ..Default::default()
    };
    // Rows in the order of the cones: Nonneg(ma + mb), then SOC(4).
    for (n, &off) in a.normals().iter().zip(a.offsets()) {
        prog.push_row(&[(0, n[0]), (1, n[1]), (2, n[2])], off);
    }
    for (n, &off) in b.normals().iter().zip(b.offsets()) {
        prog.push_row(&[(3, n[0]), (4, n[1]), (5, n[2])], off);
    }
    prog.push_row(&[(6, -1.0)], 0.0);
    for k in 0..3 {
        prog.push_row(&[(k, -1.0), (3 + k, 1.0)], 0.0);
    }
    prog.cones = vec![Cone::Nonneg(ma + mb), Cone::Soc(4)];
    let sol = prog.solve("polytope distance SOCP")?;
    if !is_solved(sol.status) {
        return Err(GeometryError::SubSolver {
            problem: "polytope distance SOCP".into(),
            status: format!("{:?}", sol.status),
        });
    }
    let pa = [sol.x[0], sol.x[1], sol.x[2]];
    let pb = [sol.x[3], sol.x[4], sol.x[5]];
    Ok(DistanceResult {
        distance: vec3::norm(&vec3::sub(&pa, &pb)),
        point_a: pa,
        point_b: pb,
    })
}

/// Distances below this (metres) are treated as contact/overlap, and the
/// penetration search decides the sign.
pub const CONTACT_TOLERANCE: f64 = 1e-7;

/// The signed distance between two polytopes.
///
/// Apart: the exact distance ([`polytope_distance`]). Overlapping: `−depth`,
/// with `depth = min_n max(0, h_A(n) + h_B(−n))`-type search over the candidate
/// separating directions of two 3-D polytopes — the face normals of both and
/// the cross products of their edge directions, which contain every facet
/// normal of the Minkowski difference, so the search is exact. The witness pair
/// comes from one more distance solve with `A` translated by the depth.
pub fn polytope_signed_distance(
    a: &Polytope,
    b: &Polytope,
) -> Result<SignedDistance, GeometryError> {
    let d = polytope_distance(a, b)?;
    if d.distance > CONTACT_TOLERANCE {
        return Ok(SignedDistance {
            value: d.distance,
            normal: vec3::scale(&vec3::sub(&d.point_a, &d.point_b), 1.0 / d.distance),
            point_a: d.point_a,
            point_b: d.point_b,
        });
    }
    let (sep, n) = max_separation(a, b);
    if sep >= 0.0 {
        // Touching (within tolerance): report the contact.
        return Ok(SignedDistance {
            value: d.distance,
            normal: n,
            point_a: d.point_a,
            point_b: d.point_b,
        });
    }
    let depth = -sep;
    let shift = vec3::scale(&n, depth);
    let touching = polytope_distance(&a.translated(&shift), b)?;
    Ok(SignedDistance {
        value: sep,
        normal: n,
        point_a: vec3::sub(&touching.point_a, &shift),
        point_b: touching.point_b,
    })
}

/// `max_n s(n)` over the candidate axes, with `s(n) = min_A n·z − max_B n·z`
/// (the gap along `n`, `n` pointing from `B` to `A`), and the best unit `n`.
/// Equals the signed distance when the sets overlap, and is a lower bound of
/// the distance otherwise.
pub fn max_separation(a: &Polytope, b: &Polytope) -> (f64, [f64; 3]) {
    let mut best = (f64::NEG_INFINITY, [0.0, 0.0, 1.0]);
    let mut consider = |n: [f64; 3]| {
        for dir in [n, vec3::neg(&n)] {
            let s = -a.support(&vec3::neg(&dir)).0 - b.support(&dir).0;
            if s > best.0 {
                best = (s, dir);
            }
        }
    };
    for n in a.normals().iter().chain(b.normals()) {
        consider(*n);
    }
    let dirs = |p: &Polytope| -> Vec<[f64; 3]> {
        p.edges()
            .iter()
            .map(|&(i, j)| vec3::sub(&p.vertices()[j], &p.vertices()[i]))
            .collect()
    };
    let (ea, eb) = (dirs(a), dirs(b));
    for u in &ea {
        for v in &eb {
            let c = vec3::cross(u, v);
            let nc = vec3::norm(&c);
            if nc > 1e-9 * vec3::norm(u) * vec3::norm(v) {
                consider(vec3::scale(&c, 1.0 / nc));
            }
        }
    }
    best
}

/// The result of the separating-axis test for two boxes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SatResult {
    /// The largest gap over the 15 candidate axes, metres: `> 0` means
    /// separated (and is a lower bound of the distance); `≤ 0` means
    /// overlapping or touching, and then it is exactly minus the penetration depth.
    pub separation: f64,
    /// The unit axis attaining it, pointing from `b` towards `a`.
    pub axis: [f64; 3],
}

impl SatResult {
    /// Whether the boxes overlap (a strictly negative gap on every axis).
    pub fn overlapping(&self) -> bool {
        self.separation < 0.0
    }
}

/// The separating-axis test for two oriented boxes over the 15 axes (3 + 3 face
/// normals, 9 edge cross products).
pub fn box_box_sat(a: &OrientedBox, b: &OrientedBox) -> SatResult {
    let ax: [[f64; 3]; 3] = std::array::from_fn(|k| a.axis(k));
    let bx: [[f64; 3]; 3] = std::array::from_fn(|k| b.axis(k));
    let d = vec3::sub(a.center(), b.center());
    let mut best = SatResult {
        separation: f64::NEG_INFINITY,
        axis: [0.0, 0.0, 1.0],
    };
    let mut test = |n: [f64; 3]| {
        let radius = |axes: &[[f64; 3]; 3], h: &[f64; 3]| -> f64 {
            (0..3).map(|k| h[k] * vec3::dot(&n, &axes[k]).abs()).sum()
        };
        let c = vec3::dot(&n, &d);
        let gap = c.abs() - radius(&ax, a.half_extents()) - radius(&bx, b.half_extents());
        if gap > best.separation {
            best.separation = gap;
            best.axis = if c >= 0.0 { n } else { vec3::neg(&n) };
        }
    };
    for n in ax.iter().chain(bx.iter()) {
        test(*n);
    }
    for u in &ax {
        for v in &bx {
            let c = vec3::cross(u, v);
            let nc = vec3::norm(&c);
            if nc > 1e-9 {
                test(vec3::scale(&c, 1.0 / nc));
            }
        }
    }
    best
}

/// Closest points of the segments `p1 + s d1` and `p2 + t d2`, `s, t ∈ [0, 1]`
/// (a convex QP on the unit square: minimise over `s` on the infinite line,
/// clamp, then the optimal `t` for that `s`, clamp, and re-optimise `s`).
fn segment_segment(
    p1: &[f64; 3],
    d1: &[f64; 3],
    p2: &[f64; 3],
    d2: &[f64; 3],
) -> (f64, [f64; 3], [f64; 3]) {
    let r = vec3::sub(p1, p2);
    let a = vec3::dot(d1, d1);
    let e = vec3::dot(d2, d2);
    let b = vec3::dot(d1, d2);
    let c = vec3::dot(d1, &r);
    let f = vec3::dot(d2, &r);
    let denom = a * e - b * b;
    let mut s = if denom > 1e-14 * a * e {
        ((b * f - c * e) / denom).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut t = (b * s + f) / e;
    if t < 0.0 {
        t = 0.0;
        s = (-c / a).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((b - c) / a).clamp(0.0, 1.0);
    }
    let x = vec3::add(p1, &vec3::scale(d1, s));
    let y = vec3::add(p2, &vec3::scale(d2, t));
    (vec3::norm(&vec3::sub(&x, &y)), x, y)
}

/// The closest point of a box to a point (the point itself when inside).
fn box_closest_point(bx: &OrientedBox, y: &[f64; 3]) -> [f64; 3] {
    let l = bx.to_local(y);
    let h = bx.half_extents();
    let c = [
        l[0].clamp(-h[0], h[0]),
        l[1].clamp(-h[1], h[1]),
        l[2].clamp(-h[2], h[2]),
    ];
    vec3::add(&vec3::mat_vec(bx.rotation(), &c), bx.center())
}

/// Exact distance of two **separated** boxes by feature pairs: for convex
/// polytopes some closest pair is (vertex, anything), (anything, vertex) or
/// (edge, edge), so the minimum over vertex–box distances (closed form) and
/// edge–edge segment distances is the distance.
fn separated_box_distance(a: &OrientedBox, b: &OrientedBox) -> DistanceResult {
    let mut best = DistanceResult {
        distance: f64::INFINITY,
        point_a: *a.center(),
        point_b: *b.center(),
    };
    let (va, vb) = (a.vertices(), b.vertices());
    for v in &va {
        let c = box_closest_point(b, v);
        let d = vec3::norm(&vec3::sub(v, &c));
        if d < best.distance {
            best = DistanceResult {
                distance: d,
                point_a: *v,
                point_b: c,
            };
        }
    }
    for v in &vb {
        let c = box_closest_point(a, v);
        let d = vec3::norm(&vec3::sub(v, &c));
        if d < best.distance {
            best = DistanceResult {
                distance: d,
                point_a: c,
                point_b: *v,
            };
        }
    }
    for &(i, j) in &BOX_EDGES {
        let da = vec3::sub(&va[j], &va[i]);
        for &(k, l) in &BOX_EDGES {
            let db = vec3::sub(&vb[l], &vb[k]);
            let (d, x, y) = segment_segment(&va[i], &da, &vb[k], &db);
            if d < best.distance {
                best = DistanceResult {
                    distance: d,
                    point_a: x,
                    point_b: y,
                };
            }
        }
    }
    best
}

/// The exact distance between two boxes with closest points.
///
/// Separated boxes (SAT gap > 0): closed form by feature pairs (no sub-solver,
/// a few µs). Overlapping or touching boxes: distance 0, with a common point
/// from the Clarabel SOCP ([`polytope_distance`]).
pub fn box_distance(a: &OrientedBox, b: &OrientedBox) -> Result<DistanceResult, GeometryError> {
    if box_box_sat(a, b).separation > 0.0 {
        Ok(separated_box_distance(a, b))
    } else {
        polytope_distance(&a.to_polytope(), &b.to_polytope())
    }
}

/// The signed distance between two boxes, in closed form: the distance by
/// feature pairs when separated; when overlapping, minus the penetration depth
/// from the 15-axis SAT (exact for boxes: the axes contain every facet normal
/// of the Minkowski difference), with the witness pair from the touching
/// configuration (`A` moved by the minimum translation).
pub fn box_signed_distance(
    a: &OrientedBox,
    b: &OrientedBox,
) -> Result<SignedDistance, GeometryError> {
    let sat = box_box_sat(a, b);
    if sat.separation > 0.0 {
        let d = separated_box_distance(a, b);
        return Ok(SignedDistance {
            value: d.distance,
            normal: if d.distance > 0.0 {
                vec3::scale(&vec3::sub(&d.point_a, &d.point_b), 1.0 / d.distance)
            } else {
                sat.axis
            },
            point_a: d.point_a,
            point_b: d.point_b,
        });
    }
    let depth = -sat.separation;
    let shift = vec3::scale(&sat.axis, depth);
    let moved = OrientedBox::new(
        vec3::add(a.center(), &shift),
        *a.half_extents(),
        *a.rotation(),
    )?;
    let touching = separated_box_distance(&moved, b);
    Ok(SignedDistance {
        value: sat.separation,
        normal: sat.axis,
        point_a: vec3::sub(&touching.point_a, &shift),
        point_b: touching.point_b,
    })
}

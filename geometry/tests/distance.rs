//! Exact distances, signed distances and the SAT on random box poses, against
//! brute-force surface sampling and each other; the OBCA dual bound and SOCP.

use polyfly_geometry::distance::CONTACT_TOLERANCE;
use polyfly_geometry::obca::{
    box_obca_duals, closest_point_duals, obca_dual_multipliers, obca_dual_multipliers_socp,
    obca_infeasibility, obca_rows, ROW_DISTANCE,
};
use polyfly_geometry::{
    body_box, box_box_sat, box_distance, box_signed_distance, polytope_distance,
    polytope_distance_socp, polytope_signed_distance, OrientedBox, Polytope, RigidTransform,
};
use proptest::prelude::*;

fn make_box(c: [f64; 3], h: [f64; 3], rpy: [f64; 3]) -> OrientedBox {
    let tf = RigidTransform::from_rpy(rpy, c).unwrap();
    OrientedBox::new(c, h, *tf.rotation()).unwrap()
}

prop_compose! {
    fn arb_box(spread: f64)(
        c in prop::array::uniform3(-spread..spread),
        h in prop::array::uniform3(0.05f64..0.6),
        rpy in prop::array::uniform3(-3.2f64..3.2),
    ) -> OrientedBox { make_box(c, h, rpy) }
}

/// Grid points on the surface of a box, spacing at most `delta` on every face.
fn surface_samples(b: &OrientedBox, delta: f64) -> Vec<[f64; 3]> {
    let h = b.half_extents();
    let mut out = Vec::new();
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        let nu = ((2.0 * h[u]) / delta).ceil() as usize;
        let nv = ((2.0 * h[v]) / delta).ceil() as usize;
        for side in [-1.0, 1.0] {
            for i in 0..=nu {
                for j in 0..=nv {
                    let mut l = [0.0; 3];
                    l[axis] = side * h[axis];
                    l[u] = -h[u] + 2.0 * h[u] * i as f64 / nu as f64;
                    l[v] = -h[v] + 2.0 * h[v] * j as f64 / nv as f64;
                    let r = b.rotation();
                    let c = b.center();
                    out.push([
                        c[0] + r[0][0] * l[0] + r[0][1] * l[1] + r[0][2] * l[2],
                        c[1] + r[1][0] * l[0] + r[1][1] * l[1] + r[1][2] * l[2],
                        c[2] + r[2][0] * l[0] + r[2][1] * l[1] + r[2][2] * l[2],
                    ]);
                }
            }
        }
    }
    out
}

fn dist3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// The SOCP distance against dense sampling of both surfaces (each sample's
    /// exact distance to the other box): `d ≤ brute ≤ d + δ√2/2·√2`, and the
    /// witness points lie in their boxes at distance `d`.
    #[test]
    fn box_distance_vs_brute_force(a in arb_box(1.5), b in arb_box(1.5)) {
        let d = box_distance(&a, &b).unwrap();
        // The closed-form box path and the Clarabel SOCP agree.
        let socp = polytope_distance(&a.to_polytope(), &b.to_polytope()).unwrap();
        prop_assert!((d.distance - socp.distance).abs() < 1e-7, "closed form {} vs SOCP {}", d.distance, socp.distance);
        let delta = 0.01;
        let brute = surface_samples(&a, delta)
            .iter()
            .map(|y| b.distance_to_point(y))
            .chain(surface_samples(&b, delta).iter().map(|y| a.distance_to_point(y)))
            .fold(f64::INFINITY, f64::min);
        let sat = box_box_sat(&a, &b);
        if sat.separation > 1e-6 {
            // Separated: the closest point of A is on its surface, within δ/√2 of a sample.
            prop_assert!(brute >= d.distance - 1e-7, "brute {brute} < SOCP {}", d.distance);
            prop_assert!(brute <= d.distance + delta, "brute {brute} > SOCP {} + δ", d.distance);
            prop_assert!(a.contains(&d.point_a, 1e-7) && b.contains(&d.point_b, 1e-7));
            prop_assert!((dist3(&d.point_a, &d.point_b) - d.distance).abs() < 1e-9);
            // The SAT gap is a lower bound of the distance.
            prop_assert!(sat.separation <= d.distance + 1e-7, "SAT {} > distance {}", sat.separation, d.distance);
        } else if sat.separation < -1e-6 {
            prop_assert!(d.distance < 1e-6, "overlapping (SAT {}) but distance {}", sat.separation, d.distance);
        }
    }

    /// The certified GJK path of `polytope_distance` against the closed-form box
    /// distance (feature pairs) to 2e-10 m, tighter than the Clarabel SOCP's own
    /// accuracy, which still agrees to 1e-7 m; witness points in their sets.
    #[test]
    fn gjk_distance_matches_the_closed_form_and_the_socp(a in arb_box(1.5), b in arb_box(1.5)) {
        prop_assume!(box_box_sat(&a, &b).separation > 1e-6);
        let closed = box_distance(&a, &b).unwrap();
        let (pa, pb) = (a.to_polytope(), b.to_polytope());
        let gjk = polytope_distance(&pa, &pb).unwrap();
        prop_assert!((gjk.distance - closed.distance).abs() < 2e-10, "GJK {} vs closed form {}", gjk.distance, closed.distance);
        prop_assert!(a.contains(&gjk.point_a, 1e-9) && b.contains(&gjk.point_b, 1e-9));
        prop_assert!((dist3(&gjk.point_a, &gjk.point_b) - gjk.distance).abs() < 1e-12);
        let socp = polytope_distance_socp(&pa, &pb).unwrap();
        prop_assert!((socp.distance - gjk.distance).abs() < 1e-7, "SOCP {} vs GJK {}", socp.distance, gjk.distance);
    }

    /// Signed distance is negative exactly when the SAT says the boxes overlap;
    /// when overlapping it equals minus the SAT depth, and translating A along
    /// the normal by the depth (plus ε) separates them by ε.
    #[test]
    fn signed_distance_sign_and_depth(a in arb_box(0.6), b in arb_box(0.6)) {
        let sd = box_signed_distance(&a, &b).unwrap();
        let sat = box_box_sat(&a, &b);
        prop_assume!(sat.separation.abs() > 1e-6);
        prop_assert_eq!(sd.value < 0.0, sat.overlapping(), "sd {} vs SAT {}", sd.value, sat.separation);
        if sat.overlapping() {
            prop_assert!((sd.value - sat.separation).abs() < 1e-9, "sd {} vs SAT {}", sd.value, sat.separation);
            let eps = 1e-3;
            let shift = [sd.normal[0] * (-sd.value + eps), sd.normal[1] * (-sd.value + eps), sd.normal[2] * (-sd.value + eps)];
            let moved = a.transformed(&RigidTransform::from_translation(shift).unwrap());
            let d = polytope_distance(&moved.to_polytope(), &b.to_polytope()).unwrap();
            prop_assert!((d.distance - eps).abs() < 1e-6, "after the MTV the distance is {} (expected {eps})", d.distance);
            // The general polytope path (vertex/edge candidate axes + Clarabel) agrees.
            let general = polytope_signed_distance(&a.to_polytope(), &b.to_polytope()).unwrap();
            prop_assert!((general.value - sd.value).abs() < 1e-9, "general {} vs box {}", general.value, sd.value);
            // Deepest pair: b − a = −value · normal.
            for k in 0..3 {
                prop_assert!((sd.point_b[k] - sd.point_a[k] + sd.value * sd.normal[k]).abs() < 1e-6);
            }
            prop_assert!(a.contains(&sd.point_a, 1e-6) && b.contains(&sd.point_b, 1e-6));
        } else {
            let d = polytope_distance(&a.to_polytope(), &b.to_polytope()).unwrap();
            prop_assert!((sd.value - d.distance).abs() < 1e-7, "sd {} vs SOCP {}", sd.value, d.distance);
            let general = polytope_signed_distance(&a.to_polytope(), &b.to_polytope()).unwrap();
            prop_assert!(general.value > 0.0 && (general.value - sd.value).abs() < 1e-7);
        }
    }

    /// OBCA: any feasible multipliers give a dual bound ≤ the exact distance,
    /// and the SOCP's multipliers are feasible and attain it.
    #[test]
    fn obca_dual_bound(
        body_h in prop::array::uniform3(0.05f64..0.5),
        pose_c in prop::array::uniform3(-1.5f64..1.5),
        pose_rpy in prop::array::uniform3(-3.2f64..3.2),
        obs in arb_box(1.5),
        lo in prop::array::uniform6(0.0f64..1.0),
        slack in prop::array::uniform3(0.0f64..0.5),
        norm_frac in 0.0f64..1.0,
    ) {
        let body = body_box(body_h).unwrap();
        let pose = RigidTransform::from_rpy(pose_rpy, pose_c).unwrap();
        let obstacle = obs.to_polytope();
        // Exact distance by the closed-form box path (accurate to ~1e-15),
        // cross-checked against the Clarabel SOCP (accurate to ~1e-9).
        let exact = box_distance(&OrientedBox::from_pose(body_h, &pose).unwrap(), &obs).unwrap().distance;
        let socp = polytope_distance(&body.transformed(&pose), &obstacle).unwrap().distance;
        prop_assert!((exact - socp).abs() < 1e-7);

        // A random feasible point: scale λ_O so ‖A_Oᵀλ_O‖ = norm_frac, then the
        // box body's λ_B solves A_Bᵀλ_B = −Rᵀ A_Oᵀλ_O with a random common slack per axis.
        let mut w = [0.0; 3];
        for (n, l) in obstacle.normals().iter().zip(&lo) {
            for k in 0..3 { w[k] += n[k] * l; }
        }
        let wn = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        prop_assume!(wn > 1e-6);
        let s = norm_frac / wn;
        let lo: Vec<f64> = lo.iter().map(|l| l * s).collect();
        let w = [w[0] * s, w[1] * s, w[2] * s];
        let r = pose.rotation();
        let rtw = [
            r[0][0] * w[0] + r[1][0] * w[1] + r[2][0] * w[2],
            r[0][1] * w[0] + r[1][1] * w[1] + r[2][1] * w[2],
            r[0][2] * w[0] + r[1][2] * w[1] + r[2][2] * w[2],
        ];
        // Faces +z, −z, +x, −x, +y, −y: (λ₊ − λ₋)_axis = −(Rᵀw)_axis.
        let mut lb = vec![0.0; 6];
        for (axis, (ip, im)) in [(2usize, (0usize, 1usize)), (0, (2, 3)), (1, (4, 5))] {
            let v = -rtw[axis];
            lb[ip] = v.max(0.0) + slack[axis];
            lb[im] = (-v).max(0.0) + slack[axis];
        }
        prop_assert!(obca_infeasibility(&body, &obstacle, &pose, &lo, &lb).unwrap() <= 1e-12);
        let bound = obca_rows(&body, &obstacle, &pose.to_pose(), &lo, &lb).unwrap()[ROW_DISTANCE];
        prop_assert!(bound <= exact + 1e-9, "dual bound {bound} > distance {exact}");

        let duals = obca_dual_multipliers(&body, &obstacle, &pose).unwrap();
        prop_assert!(obca_infeasibility(&body, &obstacle, &pose, &duals.lambda_obstacle, &duals.lambda_body).unwrap() <= 1e-7);
        prop_assert!((duals.bound - exact).abs() <= 1e-6, "SOCP bound {} vs distance {exact}", duals.bound);
        prop_assert!(bound <= duals.bound + 1e-7);

        // The closed-form box–box multipliers: feasible, and optimal (bound = distance).
        let fast = box_obca_duals(body_h, &pose, &obs).unwrap();
        prop_assert!(obca_infeasibility(&body, &obstacle, &pose, &fast.lambda_obstacle, &fast.lambda_body).unwrap() <= 1e-12);
        if box_box_sat(&OrientedBox::from_pose(body_h, &pose).unwrap(), &obs).separation > 0.0 {
            prop_assert!((fast.bound - exact).abs() <= 1e-9, "closed-form bound {} vs distance {exact}", fast.bound);
        } else {
            prop_assert_eq!(fast.bound, 0.0);
        }
    }
}

/// The octahedron `|x| + |y| + |z| ≤ r` around `c` (four faces meet at each vertex).
fn octahedron(c: [f64; 3], r: f64) -> Polytope {
    let mut rows = Vec::new();
    let mut offsets = Vec::new();
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0f64, 1.0] {
                rows.push([sx, sy, sz]);
                offsets.push(r + sx * c[0] + sy * c[1] + sz * c[2]);
            }
        }
    }
    Polytope::new(&rows, &offsets).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The multipliers from the closest points (the fast path of
    /// `obca_dual_multipliers`): taken for every separated pair, feasible to
    /// 1e-12, and optimal — their bound equals the exact distance and the SOCP's
    /// optimum; against a box and against an octahedron (whose vertices have
    /// four active faces, more than a split needs).
    #[test]
    fn closest_point_duals_are_feasible_and_attain_the_distance(
        body_h in prop::array::uniform3(0.05f64..0.5),
        pose_c in prop::array::uniform3(-1.5f64..1.5),
        pose_rpy in prop::array::uniform3(-3.2f64..3.2),
        obs in arb_box(1.5),
        octa_c in prop::array::uniform3(-1.0f64..1.0),
        octa_r in 0.2f64..1.0,
        use_octahedron in any::<bool>(),
    ) {
        let body = body_box(body_h).unwrap();
        let pose = RigidTransform::from_rpy(pose_rpy, pose_c).unwrap();
        let obstacle = if use_octahedron { octahedron(octa_c, octa_r) } else { obs.to_polytope() };
        let posed = body.transformed(&pose);
        let socp_distance = polytope_distance_socp(&posed, &obstacle).unwrap().distance;
        prop_assume!(socp_distance > 1e-4);
        let fast = closest_point_duals(&body, &obstacle, &pose);
        prop_assert!(fast.is_some(), "no split found at distance {socp_distance}");
        let fast = fast.unwrap();
        prop_assert!(fast.lambda_obstacle.iter().chain(&fast.lambda_body).all(|&l| l >= 0.0));
        prop_assert!(obca_infeasibility(&body, &obstacle, &pose, &fast.lambda_obstacle, &fast.lambda_body).unwrap() <= 1e-12);
        let exact = polytope_distance(&posed, &obstacle).unwrap().distance;
        prop_assert!((fast.bound - exact).abs() <= 1e-9, "bound {} vs distance {exact}", fast.bound);
        let socp = obca_dual_multipliers_socp(&body, &obstacle, &pose).unwrap();
        prop_assert!((socp.bound - fast.bound).abs() <= 1e-6, "SOCP bound {} vs {}", socp.bound, fast.bound);
        prop_assert_eq!(obca_dual_multipliers(&body, &obstacle, &pose).unwrap(), fast);
    }
}

/// A general (non-box) polytope: distance and signed distance against a
/// sampled reference, and penetration through the same machinery.
#[test]
fn general_polytopes_distance_and_penetration() {
    // Octahedron |x|+|y|+|z| ≤ 1 and a tetrahedron.
    let octa = octahedron([0.0; 3], 1.0);
    assert_eq!(octa.vertices().len(), 6);
    assert_eq!(octa.edges().len(), 12);
    let tet = Polytope::new(
        &[
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, -1.0],
            [1.0, 1.0, 1.0],
        ],
        &[0.0, 0.0, 0.0, 1.0],
    )
    .unwrap();
    // Tetrahedron moved to x ≥ 2: the closest octahedron point is (1,0,0), of the tetrahedron its corner (2,0,0).
    let t2 = tet.translated(&[2.0, 0.0, 0.0]);
    let d = polytope_distance(&octa, &t2).unwrap();
    assert!((d.distance - 1.0).abs() < 1e-7, "{}", d.distance);
    // Overlap: tetrahedron corner pushed 0.3 into the octahedron along x.
    let t3 = tet.translated(&[0.7, 0.0, 0.0]);
    let sd = polytope_signed_distance(&octa, &t3).unwrap();
    assert!(sd.value < -CONTACT_TOLERANCE);
    // Moving the octahedron by the MTV separates them (touching).
    let moved = octa.translated(&[
        sd.normal[0] * -sd.value,
        sd.normal[1] * -sd.value,
        sd.normal[2] * -sd.value,
    ]);
    let after = polytope_distance(&moved, &t3).unwrap().distance;
    assert!(after < 1e-6, "touching after the MTV, got {after}");
    let moved_less = octa.translated(&[
        sd.normal[0] * -sd.value * 0.9,
        sd.normal[1] * -sd.value * 0.9,
        sd.normal[2] * -sd.value * 0.9,
    ]);
    assert!(polytope_signed_distance(&moved_less, &t3).unwrap().value < 0.0);
    // Depth can not exceed the 0.3 push along x (a valid but maybe not minimal translation).
    assert!(-sd.value <= 0.3 + 1e-9);
}

//! The dual warm start: at the guess poses the OBCA multipliers make each
//! distance row nearly equal to the exact distance (the SOCP's optimum), the
//! rotation rows nearly hold, the norm rows hold strictly, and every multiplier
//! is strictly positive.

mod solve_common;
use polyfly_geometry::{body_box, polytope_signed_distance, Polytope, RigidTransform};
use polyfly_planner::nlp::RowKind;
use polyfly_planner::plan::{prepare_nlp, PlanOptions};
use polyfly_solver::NlpProblem;
use solve_common::scene;

fn check(name: &str) {
    let prepared = prepare_nlp(&scene(name), &PlanOptions::default()).unwrap();
    let ws = prepared.warm_start.clone().unwrap();
    assert_eq!(ws.failed, 0, "{name}: {ws:?}");
    let mut nlp = prepared.nlp;
    let x0 = nlp.initial_x().to_vec();
    let m = nlp.dims().m;
    let mut g = vec![0.0; m];
    nlp.eval_g(&x0, &mut g).unwrap();
    let data = nlp.data().clone();
    let layout = nlp.layout().clone();
    for (r, kind) in layout.rows.iter().enumerate() {
        match *kind {
            RowKind::Dist(i) => {
                let b = layout.blocks[i];
                let part = &data.parts[b.part];
                let k = layout.x(b.knot, 0);
                let (p, a) = (
                    [x0[k], x0[k + 1], x0[k + 2]],
                    [x0[k + 6], x0[k + 7], x0[k + 8]],
                );
                let pose = part.pose_exact(&p, &a, data.gravity);
                let tf = RigidTransform::new(pose.rotation, pose.translation).unwrap();
                let o = &data.obstacles[b.obstacle];
                let obstacle = Polytope::new(&o.normals, &o.offsets).unwrap();
                let body = body_box(part.half_extents).unwrap().transformed(&tf);
                let d = polytope_signed_distance(&body, &obstacle)
                    .unwrap()
                    .value
                    .max(0.0);
                let name_r = nlp.constraint_name(r).unwrap();
                assert!(
                    g[r] <= d + 1e-6,
                    "{name_r}: row {} > exact distance {d}",
                    g[r]
                );
                assert!(
                    g[r] >= 0.99 * d - 2e-3,
                    "{name_r}: row {} far below exact distance {d}",
                    g[r]
                );
            }
            RowKind::Rot(..) => {
                assert!(
                    g[r].abs() <= 1e-5,
                    "{}: {}",
                    nlp.constraint_name(r).unwrap(),
                    g[r]
                );
            }
            RowKind::Norm(_) => {
                assert!(g[r] < 1.0, "{}: {}", nlp.constraint_name(r).unwrap(), g[r]);
            }
            _ => {}
        }
    }
    for b in &layout.blocks {
        let r = data.obstacles[b.obstacle].normals.len();
        assert!(x0[b.lam_o..b.lam_o + r].iter().all(|&l| l > 0.0));
        assert!(x0[b.lam_b..b.lam_b + 6].iter().all(|&l| l > 0.0));
    }
}

#[test]
fn warm_start_duals_match_exact_distances_maze_3() {
    check("maze_3");
}

#[test]
fn warm_start_duals_match_exact_distances_gap_10() {
    check("gap_10");
}

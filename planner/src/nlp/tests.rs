//! Finite-difference checks of the NLP's derivatives and structure.

use super::*;

fn box_obstacle(name: &str, c: [f64; 3], half: [f64; 3]) -> ObstacleData {
    let normals = polyfly_geometry::BOX_FACE_NORMALS.to_vec();
    let offsets = normals
        .iter()
        .map(|n| {
            crate::scene::dot(*n, c)
                + n[0].abs() * half[0]
                + n[1].abs() * half[1]
                + n[2].abs() * half[2]
        })
        .collect();
    ObstacleData {
        name: name.into(),
        normals,
        offsets,
        center: c,
        vertices: vec![],
    }
}

fn small_data(tol: f64, form: DtChangeForm) -> NlpData {
    let n = 5;
    NlpData {
        knots: n,
        start: [0.0, 0.0, 0.0],
        start_motion: [0.0; 6],
        goal: [2.0, 0.0, 0.0],
        goal_tolerance: tol,
        position_min: [-1.0, -2.0, 0.0],
        position_max: [5.0, 2.0, 0.5],
        velocity_max: [5.0; 3],
        acceleration_max: [3.0; 3],
        jerk_max: [10.0; 3],
        dt_min: 0.01,
        dt_max: 0.2,
        dt_max_change: 0.05,
        dt_change_form: form,
        guess_weight: 5.0,
        input_smoothness_weight: 5.0,
        time_weight: 5000.0,
        dt_change_weight: 600.0,
        margin: 0.1,
        gravity: 9.81,
        obstacles: vec![
            box_obstacle("wall", [1.0, 0.3, 1.0], [0.1, 1.0, 1.5]),
            // A rotated, non-box polytope: a tetrahedron-like wedge with 4 rows.
            ObstacleData {
                name: "wedge".into(),
                normals: vec![
                    [0.0, 0.0, -1.0],
                    [0.6, 0.0, 0.8],
                    [-0.6, 0.48, 0.64],
                    [-0.6, -0.48, 0.64],
                ],
                offsets: vec![0.0, 1.5, 0.4, 0.4],
                center: [1.5, 0.0, 0.5],
                vertices: vec![],
            },
        ],
        parts: vec![
            BodyPart {
                name: "payload".into(),
                half_extents: [0.05; 3],
                offset_along_cable: 0.0,
                rotation: BodyRotation::Identity,
            },
            BodyPart {
                name: "cable".into(),
                half_extents: [0.01, 0.01, 0.2835],
                offset_along_cable: -0.2835,
                rotation: BodyRotation::Cable,
            },
            BodyPart {
                name: "quad".into(),
                half_extents: [0.1, 0.1, 0.05],
                offset_along_cable: -0.617,
                rotation: BodyRotation::Quad,
            },
        ],
        guess_positions: (0..=n).map(|k| [0.4 * k as f64, 0.1, 0.05]).collect(),
        activation: None,
        bound_last_knot: true,
    }
}

/// A deterministic pseudo-random point with every variable in a sensible range.
fn test_point(nlp: &PlanningNlp, seed: u64) -> Vec<f64> {
    let mut s = seed;
    let mut rnd = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let n = nlp.layout().n;
    let mut x: Vec<f64> = (0..n).map(|_| rnd()).collect();
    for k in 0..nlp.layout().steps {
        x[nlp.layout().dt(k)] = 0.1 + 0.05 * rnd();
        for j in 6..9 {
            x[nlp.layout().x(k, j)] = 2.0 * rnd();
        }
    }
    x
}

fn dense_from(p: &SparsityPattern, v: &[f64], rows: usize, cols: usize) -> Vec<Vec<f64>> {
    let mut d = vec![vec![0.0; cols]; rows];
    for ((&r, &c), &val) in p.rows.iter().zip(&p.cols).zip(v) {
        d[r][c] += val;
    }
    d
}

/// The small NLP with collision blocks and hull rows inside steps (continuous
/// safety), on two steps and every hull point.
fn with_samples(data: NlpData) -> PlanningNlp {
    let interior = [
        InteriorSample {
            step: 1,
            obstacle: 0,
            part: 0,
            fraction: 0.5,
        },
        InteriorSample {
            step: 2,
            obstacle: 0,
            part: 1,
            fraction: 0.3,
        },
    ];
    let hull: Vec<HullRow> = (0..3)
        .flat_map(|point| {
            (0..3).map(move |axis| HullRow {
                step: 1 + axis % 2,
                axis,
                point,
            })
        })
        .collect();
    PlanningNlp::with_samples(data, &interior, &hull)
}

#[test]
fn jacobian_matches_finite_differences() {
    for (tol, form, samples) in [
        (0.05, DtChangeForm::Squared, false),
        (0.0, DtChangeForm::Linear, false),
        (0.05, DtChangeForm::Squared, true),
    ] {
        let mut nlp = if samples {
            with_samples(small_data(tol, form))
        } else {
            PlanningNlp::new(small_data(tol, form))
        };
        let dims = nlp.dims();
        let x = test_point(&nlp, 7);
        let pat = nlp.jacobian_structure();
        let mut vals = vec![0.0; pat.len()];
        nlp.eval_jac_g(&x, &mut vals).unwrap();
        let jac = dense_from(&pat, &vals, dims.m, dims.n);
        let h = 1e-6;
        let mut worst: f64 = 0.0;
        for i in 0..dims.n {
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[i] += h;
            xm[i] -= h;
            let (mut gp, mut gm) = (vec![0.0; dims.m], vec![0.0; dims.m]);
            nlp.eval_g(&xp, &mut gp).unwrap();
            nlp.eval_g(&xm, &mut gm).unwrap();
            for r in 0..dims.m {
                let fd = (gp[r] - gm[r]) / (2.0 * h);
                let err = (fd - jac[r][i]).abs() / (1.0 + fd.abs());
                assert!(
                    err < 1e-6,
                    "d {} / d {}: analytic {} vs fd {fd}",
                    nlp.constraint_name(r).unwrap(),
                    nlp.variable_name(i).unwrap(),
                    jac[r][i]
                );
                worst = worst.max(err);
            }
        }
        assert!(worst < 1e-6);
    }
}

#[test]
fn hessian_matches_finite_differences_of_the_lagrangian_gradient() {
    for samples in [false, true] {
        hessian_check(samples);
    }
}

fn hessian_check(samples: bool) {
    let mut nlp = if samples {
        with_samples(small_data(0.05, DtChangeForm::Squared))
    } else {
        PlanningNlp::new(small_data(0.05, DtChangeForm::Squared))
    };
    let dims = nlp.dims();
    let x = test_point(&nlp, 11);
    let y: Vec<f64> = (0..dims.m)
        .map(|j| ((j * 37 % 11) as f64 - 5.0) / 3.0)
        .collect();
    let of = 0.7;
    let jp = nlp.jacobian_structure();
    let grad_l = |nlp: &mut PlanningNlp, x: &[f64]| {
        let mut g = vec![0.0; dims.n];
        nlp.eval_grad_f(x, &mut g).unwrap();
        g.iter_mut().for_each(|v| *v *= of);
        let mut jv = vec![0.0; jp.len()];
        nlp.eval_jac_g(x, &mut jv).unwrap();
        for ((&r, &c), &v) in jp.rows.iter().zip(&jp.cols).zip(&jv) {
            g[c] += y[r] * v;
        }
        g
    };
    let hp = nlp.hessian_structure();
    assert!(
        hp.rows.iter().zip(&hp.cols).all(|(r, c)| r >= c),
        "lower triangle only"
    );
    let mut hv = vec![0.0; hp.len()];
    nlp.eval_h(&x, of, &y, &mut hv).unwrap();
    let hess = dense_from(&hp, &hv, dims.n, dims.n);
    let h = 1e-6;
    for i in 0..dims.n {
        let (mut xp, mut xm) = (x.clone(), x.clone());
        xp[i] += h;
        xm[i] -= h;
        let gp = grad_l(&mut nlp, &xp);
        let gm = grad_l(&mut nlp, &xm);
        for j in 0..=i {
            // Column i of the FD Hessian, row j ≤ i is stored at (i, j).
            let fd = (gp[j] - gm[j]) / (2.0 * h);
            let err = (fd - hess[i][j]).abs() / (1.0 + fd.abs());
            assert!(
                err < 1e-5,
                "H[{}, {}]: analytic {} vs fd {fd}",
                nlp.variable_name(i).unwrap(),
                nlp.variable_name(j).unwrap(),
                hess[i][j]
            );
        }
    }
}

/// The hull rows are the inner control points of the step's motion
/// (values against `zoh_inner_control_points` at the same point).
#[test]
fn hull_rows_hold_the_inner_control_points() {
    let mut nlp = with_samples(small_data(0.05, DtChangeForm::Squared));
    let x = test_point(&nlp, 3);
    let dims = nlp.dims();
    let mut g = vec![0.0; dims.m];
    nlp.eval_g(&x, &mut g).unwrap();
    let (mut gl, mut gu) = (vec![0.0; dims.m], vec![0.0; dims.m]);
    let (mut xl, mut xu) = (vec![0.0; dims.n], vec![0.0; dims.n]);
    nlp.bounds(&mut xl, &mut xu, &mut gl, &mut gu);
    let l = nlp.layout().clone();
    let mut seen = 0;
    for (r, kind) in l.rows.iter().enumerate() {
        if let RowKind::Hull(k, axis, point) = *kind {
            let cp = zoh_inner_control_points(&nlp.state(&x, k), x[l.dt(k)]);
            assert_eq!(g[r], cp[axis][point]);
            let d = nlp.data();
            let expect = if point < 2 {
                (d.position_min[axis], d.position_max[axis])
            } else {
                (-d.velocity_max[axis], d.velocity_max[axis])
            };
            assert_eq!(
                (gl[r], gu[r]),
                expect,
                "bounds of {}",
                nlp.constraint_name(r).unwrap()
            );
            seen += 1;
        }
    }
    assert_eq!(seen, 9);
}

#[test]
fn gradient_matches_finite_differences() {
    let mut nlp = PlanningNlp::new(small_data(0.05, DtChangeForm::Squared));
    let n = nlp.dims().n;
    let x = test_point(&nlp, 3);
    let mut g = vec![0.0; n];
    nlp.eval_grad_f(&x, &mut g).unwrap();
    let h = 1e-6;
    for i in 0..n {
        let (mut xp, mut xm) = (x.clone(), x.clone());
        xp[i] += h;
        xm[i] -= h;
        let fd = (nlp.eval_f(&xp).unwrap() - nlp.eval_f(&xm).unwrap()) / (2.0 * h);
        assert!(
            (fd - g[i]).abs() < 1e-5 * (1.0 + fd.abs()),
            "df/d{i}: {} vs {fd}",
            g[i]
        );
    }
}

#[test]
fn layout_is_stage_wise_and_named() {
    let nlp = PlanningNlp::new(small_data(0.05, DtChangeForm::Squared));
    let l = nlp.layout();
    // 2 obstacles (6 + 4 rows) × 3 parts: per knot 13 + 3·(6+6) + 3·(4+6) multipliers.
    assert_eq!(l.knot_start[1] - l.knot_start[0], 13 + 36 + 30);
    assert_eq!(l.n, 5 * (13 + 66) + 9);
    assert_eq!(nlp.variable_name(l.dt(2)).unwrap(), "dt[2]");
    assert_eq!(nlp.variable_name(l.x(5, 4)).unwrap(), "X[4,5]");
    let b = l.blocks[l.knot_blocks[3].start + 5];
    assert_eq!(
        nlp.variable_name(b.lam_b + 2).unwrap(),
        "lamB[wedge,quad,2,3]"
    );
    assert_eq!(
        nlp.constraint_name(b.row).unwrap(),
        "obca_dist[wedge,quad,3]"
    );
    // 9 start + 3 + 3 jerk rows, 4 dt rows, 5·6·5 collision rows, 45 dyn, 5 rest.
    assert_eq!(l.m(), 9 + 6 + 4 + 150 + 45 + 5);
}

//! Outcomes other than "solved": infeasibility, unboundedness, evaluation errors,
//! limits, the observer, settings and setup errors, warm start, the log sink.

mod ipm_common;

use ipm_common::{rosenbrock, Dense};
use polyfly_solver::{
    EvalError, InitialMultipliers, LinearSolver, MuStrategy, NlpProblem, OutputSink, Settings,
    SettingsError, SetupError, SolveStatus, Solver,
};
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

fn quiet() -> Settings {
    let mut s = Settings::default();
    s.print_level = 0;
    s
}

/// min x0 s.t. x0² + x1² ≤ 1 and x0 + x1 ≥ 3: the disk never reaches the half-plane.
fn infeasible() -> Dense {
    Dense {
        n: 2,
        m: 2,
        x_l: vec![f64::NEG_INFINITY; 2],
        x_u: vec![f64::INFINITY; 2],
        g_l: vec![f64::NEG_INFINITY, 3.0],
        g_u: vec![1.0, f64::INFINITY],
        x0: vec![0.5, 0.2],
        f: Box::new(|x| Ok(x[0])),
        grad: Box::new(|_, g| {
            g[0] = 1.0;
            g[1] = 0.0;
            Ok(())
        }),
        g: Box::new(|x, g| {
            g[0] = x[0] * x[0] + x[1] * x[1];
            g[1] = x[0] + x[1];
            Ok(())
        }),
        jac: Box::new(|x, j| {
            j.copy_from_slice(&[2.0 * x[0], 2.0 * x[1], 1.0, 1.0]);
            Ok(())
        }),
        hess: Box::new(|_, _, l, h| {
            h[0] = 2.0 * l[0];
            h[1] = 0.0;
            h[2] = 2.0 * l[0];
            Ok(())
        }),
        mults: None,
    }
}

#[test]
fn infeasible_problem_ends_in_local_infeasibility() {
    let mut solver = Solver::new(infeasible(), quiet()).unwrap();
    let r = solver.solve();
    assert_eq!(r.status, SolveStatus::LocalInfeasibility);
    assert!(!r.status.is_success());
    // the reported point minimizes the violation: on the segment x0 = x1 ≈ 1/√2 .. the
    // ℓ1 violation max(0, |x|²−1) + max(0, 3 − x0 − x1) is stationary at x0 = x1 = 1/√2
    assert!(
        r.constraint_violation > 1.0,
        "violation {}",
        r.constraint_violation
    );
    assert!((r.x[0] - r.x[1]).abs() < 1e-2, "x = {:?}", r.x);
}

#[test]
fn unbounded_problem_ends_in_diverging_iterates() {
    // min −x0 − x1 with x ≥ 0: the barrier problem has no minimizer
    let p = Dense {
        x_l: vec![0.0; 2],
        ..Dense::unconstrained(
            2,
            vec![1.0, 1.0],
            Box::new(|x| Ok(-x[0] - x[1])),
            Box::new(|_, g| {
                g[0] = -1.0;
                g[1] = -1.0;
                Ok(())
            }),
            Box::new(|_, _, _, h| {
                h.iter_mut().for_each(|v| *v = 0.0);
                Ok(())
            }),
        )
    };
    let mut solver = Solver::new(p, quiet()).unwrap();
    let r = solver.solve();
    assert_eq!(r.status, SolveStatus::DivergingIterates);
}

/// f = x⁴/4 − x (minimum at x = 1) that fails (error or NaN) for x > 5; from x = 0.1
/// the first Newton step goes to x ≈ 33.
fn partial_domain(nan: bool, failures: Arc<AtomicUsize>) -> Dense {
    let fail = failures.clone();
    Dense::unconstrained(
        1,
        vec![0.1],
        Box::new(move |x| {
            if x[0] > 5.0 {
                fail.fetch_add(1, Ordering::Relaxed);
                if nan {
                    Ok(f64::NAN)
                } else {
                    Err(EvalError::new("outside the domain"))
                }
            } else {
                Ok(x[0].powi(4) / 4.0 - x[0])
            }
        }),
        Box::new(|x, g| {
            g[0] = x[0].powi(3) - 1.0;
            Ok(())
        }),
        Box::new(|x, s, _, h| {
            h[0] = s * 3.0 * x[0] * x[0];
            Ok(())
        }),
    )
}

#[test]
fn evaluation_errors_make_the_line_search_back_off() {
    for nan in [false, true] {
        let failures = Arc::new(AtomicUsize::new(0));
        let mut solver = Solver::new(partial_domain(nan, failures.clone()), quiet()).unwrap();
        let r = solver.solve();
        assert_eq!(r.status, SolveStatus::Solved, "nan = {nan}");
        assert!((r.x[0] - 1.0).abs() < 1e-6, "x = {}", r.x[0]);
        assert!(
            failures.load(Ordering::Relaxed) > 0,
            "the test must hit the bad region"
        );
    }
}

#[test]
fn evaluation_error_at_the_start_point_is_a_status() {
    let mut p = rosenbrock();
    p.f = Box::new(|_| Err(EvalError::new("always fails")));
    let mut solver = Solver::new(p, quiet()).unwrap();
    let r = solver.solve();
    assert_eq!(r.status, SolveStatus::EvaluationError);
}

#[test]
fn max_iter_stops_with_the_best_iterate() {
    let mut s = quiet();
    s.max_iter = 5;
    let mut p = rosenbrock();
    let f0 = p.eval_f(&[-1.2, 1.0]).unwrap();
    let mut solver = Solver::new(p, s).unwrap();
    let r = solver.solve();
    assert_eq!(r.status, SolveStatus::MaxIterations);
    assert_eq!(r.iterations, 5);
    let f_at_x = 100.0 * (r.x[1] - r.x[0] * r.x[0]).powi(2) + (1.0 - r.x[0]).powi(2);
    assert!(
        (r.objective - f_at_x).abs() <= 1e-12 * f_at_x.max(1.0),
        "objective is f(x)"
    );
    assert!(
        r.objective < f0,
        "progress was made: {} vs {f0}",
        r.objective
    );
}

#[test]
fn max_wall_time_stops_the_solve() {
    let mut s = quiet();
    s.max_wall_time = 0.02;
    let mut p = rosenbrock();
    let inner = std::mem::replace(&mut p.f, Box::new(|_| Ok(0.0)));
    let inner = Mutex::new(inner);
    p.f = Box::new(move |x| {
        std::thread::sleep(std::time::Duration::from_millis(5));
        (inner.lock().unwrap())(x)
    });
    let mut solver = Solver::new(p, s).unwrap();
    let r = solver.solve();
    assert_eq!(r.status, SolveStatus::MaxWallTime);
    assert!(r.x.iter().all(|v| v.is_finite()));
}

#[test]
fn observer_can_stop_the_solve() {
    let seen = Arc::new(Mutex::new(Vec::new()));
    let seen2 = seen.clone();
    let mut solver = Solver::new(rosenbrock(), quiet()).unwrap();
    solver.set_observer(move |r: &polyfly_solver::IterationRecord| {
        seen2.lock().unwrap().push(r.iter);
        if r.iter == 3 {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    });
    let r = solver.solve();
    assert_eq!(r.status, SolveStatus::UserRequestedStop);
    assert_eq!(r.iterations, 3);
    assert_eq!(*seen.lock().unwrap(), vec![0, 1, 2, 3]);
}

#[test]
fn history_and_log_sink() {
    #[derive(Clone, Default)]
    struct Buf(Arc<Mutex<Vec<u8>>>);
    impl std::io::Write for Buf {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(b);
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    let buf = Buf::default();
    let mut s = Settings::default();
    s.keep_history = true;
    let mut solver = Solver::new(rosenbrock(), s).unwrap();
    solver.set_output(OutputSink::Writer(Box::new(buf.clone())));
    let r = solver.solve();
    assert_eq!(r.status, SolveStatus::Solved);
    let text = String::from_utf8(buf.0.lock().unwrap().clone()).unwrap();
    assert!(text.contains(
        "iter    objective    inf_pr   inf_du lg(mu)  ||d||  lg(rg) alpha_du alpha_pr  ls"
    ));
    assert!(text.contains("EXIT: Optimal Solution Found."));
    assert!(text.contains("Total seconds in NLP function evaluations"));
    let h = r.history.expect("history kept");
    assert_eq!(h.len(), r.iterations + 1);
    assert_eq!(
        h[0].objective,
        100.0 * (1.0f64 - 1.44).powi(2) + 2.2f64.powi(2)
    );
}

#[test]
fn set_option_parses_ipopt_names() {
    let mut s = Settings::default();
    s.set_option("tol", "1e-7").unwrap();
    s.set_option("mu_strategy", "adaptive").unwrap();
    s.set_option("max_iter", "42").unwrap();
    s.set_option("warm_start_init_point", "yes").unwrap();
    assert_eq!(s.tol, 1e-7);
    assert_eq!(s.mu_strategy, MuStrategy::Adaptive);
    assert_eq!(s.max_iter, 42);
    assert!(s.warm_start_init_point);
    assert_eq!(
        s.set_option("no_such_option", "1"),
        Err(SettingsError::UnknownOption("no_such_option".into()))
    );
    match s.set_option("tol", "abc") {
        Err(SettingsError::BadValue { name, .. }) => assert_eq!(name, "tol"),
        other => panic!("{other:?}"),
    }
    match s.set_option("mu_strategy", "sometimes") {
        Err(SettingsError::BadValue { name, .. }) => assert_eq!(name, "mu_strategy"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn invalid_settings_are_rejected_at_construction() {
    let mut s = quiet();
    s.tau_min = 1.5;
    match Solver::new(rosenbrock(), s) {
        Err(SetupError::Settings(SettingsError::OutOfRange { name, .. })) => {
            assert_eq!(name, "tau_min")
        }
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted tau_min = 1.5"),
    }
}

#[test]
fn inconsistent_problem_data_are_setup_errors() {
    let mut p = rosenbrock();
    p.x_l = vec![2.0, 0.0];
    p.x_u = vec![1.0, 1.0];
    assert!(matches!(
        Solver::new(p, quiet()),
        Err(SetupError::Bounds { index: 0, .. })
    ));
    let mut p = rosenbrock();
    p.x0 = vec![f64::NAN, 0.0];
    assert!(matches!(
        Solver::new(p, quiet()),
        Err(SetupError::InitialPoint { index: 0, .. })
    ));
    let mut p = rosenbrock();
    p.x_l = vec![f64::NAN, 0.0];
    assert!(matches!(
        Solver::new(p, quiet()),
        Err(SetupError::Bounds { .. })
    ));

    /// Rosenbrock with an upper-triangle Hessian entry.
    struct Upper(Dense);
    impl NlpProblem for Upper {
        fn dims(&self) -> polyfly_solver::NlpDims {
            self.0.dims()
        }
        fn bounds(&self, a: &mut [f64], b: &mut [f64], c: &mut [f64], d: &mut [f64]) {
            self.0.bounds(a, b, c, d)
        }
        fn initial_point(&self, x: &mut [f64]) {
            self.0.initial_point(x)
        }
        fn jacobian_structure(&self) -> polyfly_solver::SparsityPattern {
            self.0.jacobian_structure()
        }
        fn hessian_structure(&self) -> polyfly_solver::SparsityPattern {
            polyfly_solver::SparsityPattern {
                rows: vec![0, 0, 1],
                cols: vec![0, 1, 1],
            }
        }
        fn eval_f(&mut self, x: &[f64]) -> Result<f64, EvalError> {
            self.0.eval_f(x)
        }
        fn eval_grad_f(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
            self.0.eval_grad_f(x, g)
        }
        fn eval_g(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
            self.0.eval_g(x, g)
        }
        fn eval_jac_g(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
            self.0.eval_jac_g(x, v)
        }
        fn eval_h(&mut self, x: &[f64], s: f64, l: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
            self.0.eval_h(x, s, l, v)
        }
    }
    assert!(matches!(
        Solver::new(Upper(rosenbrock()), quiet()),
        Err(SetupError::Pattern {
            which: "Hessian",
            row: 0,
            col: 1,
            ..
        })
    ));
}

/// min (x0 − 2)² + (x1 − 1)² s.t. x0 + x1 ≤ 2 (λ* = 1 at x* = (1.5, 0.5)).
fn small_qp() -> Dense {
    Dense {
        n: 2,
        m: 1,
        x_l: vec![0.0, 0.0],
        x_u: vec![f64::INFINITY; 2],
        g_l: vec![f64::NEG_INFINITY],
        g_u: vec![2.0],
        x0: vec![0.5, 0.5],
        f: Box::new(|x| Ok((x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2))),
        grad: Box::new(|x, g| {
            g[0] = 2.0 * (x[0] - 2.0);
            g[1] = 2.0 * (x[1] - 1.0);
            Ok(())
        }),
        g: Box::new(|x, g| {
            g[0] = x[0] + x[1];
            Ok(())
        }),
        jac: Box::new(|_, j| {
            j.copy_from_slice(&[1.0, 1.0]);
            Ok(())
        }),
        hess: Box::new(|_, s, _, h| {
            h.copy_from_slice(&[2.0 * s, 0.0, 2.0 * s]);
            Ok(())
        }),
        mults: None,
    }
}

#[test]
fn multipliers_have_ipopt_signs() {
    let mut solver = Solver::new(small_qp(), quiet()).unwrap();
    let r = solver.solve();
    assert_eq!(r.status, SolveStatus::Solved);
    assert!(
        (r.x[0] - 1.5).abs() < 1e-7 && (r.x[1] - 0.5).abs() < 1e-7,
        "{:?}",
        r.x
    );
    assert!((r.lambda[0] - 1.0).abs() < 1e-6, "λ = {}", r.lambda[0]);
    assert!(r.z_l.iter().all(|z| z.abs() < 1e-6));
}

#[test]
fn warm_start_from_the_solution_is_faster() {
    let mut solver = Solver::new(small_qp(), quiet()).unwrap();
    let cold = solver.solve();
    let mut p = small_qp();
    p.x0 = cold.x.clone();
    p.mults = Some(InitialMultipliers {
        lambda: cold.lambda.clone(),
        z_l: cold.z_l.clone(),
        z_u: cold.z_u.clone(),
    });
    let mut s = quiet();
    s.warm_start_init_point = true;
    s.mu_init = 1e-6;
    let mut solver = Solver::new(p, s).unwrap();
    let warm = solver.solve();
    assert_eq!(warm.status, SolveStatus::Solved);
    assert!(
        warm.iterations < cold.iterations,
        "warm {} vs cold {}",
        warm.iterations,
        cold.iterations
    );
    assert!((warm.x[0] - 1.5).abs() < 1e-7);
}

#[test]
fn adaptive_mu_solves_the_examples() {
    for strategy in [MuStrategy::Monotone, MuStrategy::Adaptive] {
        let mut s = quiet();
        s.mu_strategy = strategy;
        let r = Solver::new(small_qp(), s.clone()).unwrap().solve();
        assert_eq!(r.status, SolveStatus::Solved, "{strategy:?}");
        assert!((r.x[0] - 1.5).abs() < 1e-7);
        let r = Solver::new(rosenbrock(), s).unwrap().solve();
        assert_eq!(r.status, SolveStatus::Solved, "{strategy:?}");
        assert!((r.x[0] - 1.0).abs() < 1e-6);
    }
}

#[test]
fn fixed_variables_and_redundant_equalities() {
    // min (x0−1)² + (x1−2)² + x2² with x2 fixed at 3 and the row x0 + x1 = 1 given twice
    let p = Dense {
        n: 3,
        m: 2,
        x_l: vec![f64::NEG_INFINITY, f64::NEG_INFINITY, 3.0],
        x_u: vec![f64::INFINITY, f64::INFINITY, 3.0],
        g_l: vec![1.0, 1.0],
        g_u: vec![1.0, 1.0],
        x0: vec![0.0, 0.0, 0.0],
        f: Box::new(|x| Ok((x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2) + x[2] * x[2])),
        grad: Box::new(|x, g| {
            g[0] = 2.0 * (x[0] - 1.0);
            g[1] = 2.0 * (x[1] - 2.0);
            g[2] = 2.0 * x[2];
            Ok(())
        }),
        g: Box::new(|x, g| {
            g[0] = x[0] + x[1];
            g[1] = x[0] + x[1];
            Ok(())
        }),
        jac: Box::new(|_, j| {
            j.copy_from_slice(&[1.0, 1.0, 0.0, 1.0, 1.0, 0.0]);
            Ok(())
        }),
        hess: Box::new(|_, s, _, h| {
            h.copy_from_slice(&[2.0 * s, 0.0, 2.0 * s, 0.0, 0.0, 2.0 * s]);
            Ok(())
        }),
        mults: None,
    };
    let r = Solver::new(p, quiet()).unwrap().solve();
    assert_eq!(r.status, SolveStatus::Solved);
    // x0 + x1 = 1, x0 − 1 = x1 − 2  →  x = (0, 1)
    assert!(
        (r.x[0]).abs() < 1e-6 && (r.x[1] - 1.0).abs() < 1e-6 && r.x[2] == 3.0,
        "{:?}",
        r.x
    );
    // fixed variable: z_l − z_u = ∂f/∂x2 = 6
    assert!(
        (r.z_l[2] - r.z_u[2] - 6.0).abs() < 1e-6,
        "z = {} {}",
        r.z_l[2],
        r.z_u[2]
    );
}

#[test]
fn presolved_single_variable_rows_give_the_same_solution_and_multipliers() {
    // small_qp plus the row −2·x1 ≥ −0.6 (x1 ≤ 0.3, active) and the row x0 = 1.2 twice
    let make = || {
        let mut p = small_qp();
        p.m = 4;
        p.g_l = vec![f64::NEG_INFINITY, -0.6, 1.2, 1.2];
        p.g_u = vec![2.0, f64::INFINITY, 1.2, 1.2];
        p.g = Box::new(|x, g| {
            g.copy_from_slice(&[x[0] + x[1], -2.0 * x[1], x[0], x[0]]);
            Ok(())
        });
        p.jac = Box::new(|_, j| {
            j.copy_from_slice(&[1.0, 1.0, 0.0, -2.0, 1.0, 0.0, 1.0, 0.0]);
            Ok(())
        });
        p
    };
    let mut results = Vec::new();
    for presolve in [false, true] {
        let mut s = quiet();
        s.presolve_single_variable_rows = presolve;
        let r = Solver::new(make(), s).unwrap().solve();
        assert_eq!(r.status, SolveStatus::Solved, "presolve = {presolve}");
        assert_eq!(r.stats.presolved_rows, if presolve { 3 } else { 0 });
        results.push(r);
    }
    let (a, b) = (&results[0], &results[1]);
    assert!(
        (a.x[0] - 1.2).abs() < 1e-7 && (a.x[1] - 0.3).abs() < 1e-7,
        "{:?}",
        a.x
    );
    for i in 0..2 {
        assert!((a.x[i] - b.x[i]).abs() < 1e-7, "x {:?} vs {:?}", a.x, b.x);
    }
    // ∂f/∂x1 = 2(x1 − 1) = −1.4 = −λ1·(−2) → λ1 = −0.7; x0: 2(1.2 − 2) + λ2 + λ3 = 0
    assert!((b.lambda[1] + 0.7).abs() < 1e-6, "λ = {:?}", b.lambda);
    assert!((a.lambda[1] - b.lambda[1]).abs() < 1e-6);
    assert!(
        (b.lambda[2] + b.lambda[3] - 1.6).abs() < 1e-6,
        "λ = {:?}",
        b.lambda
    );
    assert!(
        b.z_l.iter().chain(&b.z_u).all(|z| z.abs() < 1e-6),
        "bound multipliers moved to λ"
    );
}

#[test]
fn banner_names_the_linear_solver_in_use() {
    #[derive(Clone, Default)]
    struct Buf(Arc<Mutex<Vec<u8>>>);
    impl std::io::Write for Buf {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(b);
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    for backend in [
        LinearSolver::CachedLdl,
        LinearSolver::FaerSupernodal,
        LinearSolver::Dense,
    ] {
        let buf = Buf::default();
        let mut s = Settings::default();
        s.print_level = 4;
        s.linear_solver = backend;
        let mut solver = Solver::new(rosenbrock(), s).unwrap();
        solver.set_output(OutputSink::Writer(Box::new(buf.clone())));
        assert_eq!(solver.solve().status, SolveStatus::Solved);
        let text = String::from_utf8(buf.0.lock().unwrap().clone()).unwrap();
        let banner = format!("linear solver: {}\n", backend.description());
        assert!(text.contains(&banner), "{backend:?}: {text}");
    }
}

#[test]
fn bad_options_are_errors_naming_the_option_not_panics() {
    // options set through the table: out of range, unparsable, unknown
    let mut s = quiet();
    for (name, value) in [
        ("mu_init", "0"),
        ("mu_init", "x"),
        ("kappa_soc", "1"),
        ("linear_solver", ""),
        ("no_such", "1"),
    ] {
        let e = s.set_option(name, value).expect_err(name);
        assert!(e.to_string().contains(name), "{e}");
    }
    // a field set out of range directly is caught at construction, naming it
    s.residual_ratio_singular = -1.0;
    match Solver::new(rosenbrock(), s) {
        Err(SetupError::Settings(SettingsError::OutOfRange { name, .. })) => {
            assert_eq!(name, "residual_ratio_singular")
        }
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("accepted residual_ratio_singular = -1"),
    }
}

/// min (x0 − 1)² − 10 (x1 − 0.5)² with 0 ≤ x1 ≤ 1, from (0, 0.5): the Hessian has a
/// negative eigenvalue (−20) that the barrier's Σ (4 at the start) does not cover, so
/// the KKT matrix has the wrong inertia at δw = 0, but the Newton step moves x0 only
/// (the x1 gradient is zero by symmetry), along positive curvature.
fn saddle_in_x1() -> Dense {
    Dense {
        n: 2,
        m: 0,
        x_l: vec![f64::NEG_INFINITY, 0.0],
        x_u: vec![f64::INFINITY, 1.0],
        g_l: vec![],
        g_u: vec![],
        x0: vec![0.0, 0.5],
        f: Box::new(|x| Ok((x[0] - 1.0).powi(2) - 10.0 * (x[1] - 0.5).powi(2))),
        grad: Box::new(|x, g| {
            g[0] = 2.0 * (x[0] - 1.0);
            g[1] = -20.0 * (x[1] - 0.5);
            Ok(())
        }),
        g: Box::new(|_, _| Ok(())),
        jac: Box::new(|_, _| Ok(())),
        hess: Box::new(|_, s, _, h| {
            h[0] = 2.0 * s;
            h[1] = 0.0;
            h[2] = -20.0 * s;
            Ok(())
        }),
        mults: None,
    }
}

#[test]
fn curvature_test_keeps_a_wrong_inertia_factorization_whose_step_has_positive_curvature() {
    let first_iteration = |tol: f64| {
        let mut s = quiet();
        s.max_iter = 1;
        s.neg_curv_test_tol = tol;
        let mut solver = Solver::new(saddle_in_x1(), s).unwrap();
        solver.solve()
    };
    let ipopt = first_iteration(0.0);
    let tested = first_iteration(1e-11);
    // Algorithm IC: δw = 0, 1e-4, 1e-2, 1, 100 (the first with the right inertia)
    assert!(
        ipopt.stats.n_factorizations >= 4,
        "without the test: {} factorizations",
        ipopt.stats.n_factorizations
    );
    assert_eq!(
        tested.stats.n_factorizations, 1,
        "the δw = 0 factorization is kept"
    );
    // the unperturbed step is the Newton step in x0 (δw = 100 shrinks it ~50×)
    assert!(
        (tested.x[0] - 1.0).abs() < 0.5 * (ipopt.x[0] - 1.0).abs(),
        "x0 after one iteration: {} with the test, {} without",
        tested.x[0],
        ipopt.x[0]
    );
    assert_eq!(tested.x[1], 0.5);
}

/// Hock–Schittkowski 28: min (x0 + x1)² + (x1 + x2)² s.t. x0 + 2 x1 + 3 x2 = 1, from
/// (−4, 1, 1). The Hessian [[2, 2, 0], [2, 4, 2], [0, 2, 2]] is singular, the KKT
/// matrix is not (the constraint covers the Hessian's null vector (1, −1, 1)): a
/// pivoting LDLᵀ (Ipopt's MA27/MUMPS) solves the quadratic problem in one Newton
/// step; an unpivoted one meets the zero third pivot of the Hessian block.
fn hs028() -> Dense {
    Dense {
        n: 3,
        m: 1,
        x_l: vec![f64::NEG_INFINITY; 3],
        x_u: vec![f64::INFINITY; 3],
        g_l: vec![1.0],
        g_u: vec![1.0],
        x0: vec![-4.0, 1.0, 1.0],
        f: Box::new(|x| Ok((x[0] + x[1]).powi(2) + (x[1] + x[2]).powi(2))),
        grad: Box::new(|x, g| {
            g[0] = 2.0 * (x[0] + x[1]);
            g[1] = 2.0 * (x[0] + x[1]) + 2.0 * (x[1] + x[2]);
            g[2] = 2.0 * (x[1] + x[2]);
            Ok(())
        }),
        g: Box::new(|x, c| {
            c[0] = x[0] + 2.0 * x[1] + 3.0 * x[2];
            Ok(())
        }),
        jac: Box::new(|_, j| {
            j.copy_from_slice(&[1.0, 2.0, 3.0]);
            Ok(())
        }),
        hess: Box::new(|_, s, _, h| {
            // lower triangle, row by row: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2)
            h.copy_from_slice(&[2.0 * s, 2.0 * s, 4.0 * s, 0.0, 2.0 * s, 2.0 * s]);
            Ok(())
        }),
        mults: None,
    }
}

/// Hock–Schittkowski 6: min (1 − x0)² s.t. 10 (x1 − x0²) = 0, from (−1.2, 1). x1 has
/// no curvature at all: if the ordering eliminates it first, its pivot is a zero
/// with no term (Ipopt: 5 iterations).
fn hs006() -> Dense {
    Dense {
        n: 2,
        m: 1,
        x_l: vec![f64::NEG_INFINITY; 2],
        x_u: vec![f64::INFINITY; 2],
        g_l: vec![0.0],
        g_u: vec![0.0],
        x0: vec![-1.2, 1.0],
        f: Box::new(|x| Ok((1.0 - x[0]).powi(2))),
        grad: Box::new(|x, g| {
            g[0] = -2.0 * (1.0 - x[0]);
            g[1] = 0.0;
            Ok(())
        }),
        g: Box::new(|x, c| {
            c[0] = 10.0 * (x[1] - x[0] * x[0]);
            Ok(())
        }),
        jac: Box::new(|x, j| {
            j[0] = -20.0 * x[0];
            j[1] = 10.0;
            Ok(())
        }),
        hess: Box::new(|_, s, lambda, h| {
            h.copy_from_slice(&[2.0 * s - 20.0 * lambda[0], 0.0, 0.0]);
            Ok(())
        }),
        mults: None,
    }
}

#[test]
fn static_pivoting_takes_the_newton_step_where_the_hessian_block_alone_is_singular() {
    let solve = |tol: f64| {
        let mut s = quiet();
        s.linear_solver = LinearSolver::CachedLdl;
        s.static_pivot_tolerance = tol;
        Solver::new(hs028(), s).unwrap().solve()
    };
    let plain = solve(0.0);
    let pivoted = solve(1e-12);
    for r in [&plain, &pivoted] {
        assert_eq!(r.status, SolveStatus::Solved);
        assert!(r.objective.abs() < 1e-12, "f = {}", r.objective);
    }
    // without static pivoting the zero pivot reads as a singular matrix, and the
    // δw = 1e-4 of the inertia correction spoils the Newton step
    assert!(
        plain.iterations >= 2,
        "plain LDLᵀ: {} iterations",
        plain.iterations
    );
    assert_eq!(
        pivoted.iterations, 1,
        "with static pivoting the first step is the exact Newton step"
    );
    // the solution: x = (0.5, −0.5, 0.5)
    for (got, want) in pivoted.x.iter().zip([0.5, -0.5, 0.5]) {
        assert!((got - want).abs() < 1e-9, "x = {:?}", pivoted.x);
    }
    // HS 6: the zero pivot without any term takes its row's scale
    let solve6 = |tol: f64| {
        let mut s = quiet();
        s.static_pivot_tolerance = tol;
        Solver::new(hs006(), s).unwrap().solve()
    };
    let (plain, pivoted) = (solve6(0.0), solve6(1e-12));
    for r in [&plain, &pivoted] {
        assert_eq!(r.status, SolveStatus::Solved);
        assert!((r.x[0] - 1.0).abs() < 1e-6, "x = {:?}", r.x);
    }
    assert!(
        pivoted.iterations < plain.iterations,
        "HS 6: {} iterations with static pivoting, {} without",
        pivoted.iterations,
        plain.iterations
    );
}

/// min (x0 + x1 − 1)², unconstrained: the Hessian [[2, 2], [2, 2]] is the whole KKT
/// matrix and singular, and its second pivot cancels to zero. Static pivoting
/// replaces it; the gradient lies in the Hessian's range, so the refined step is
/// consistent and the solve ends at a minimizer (any point of the line).
#[test]
fn static_pivoting_on_a_singular_consistent_system_still_solves() {
    let problem = Dense::unconstrained(
        2,
        vec![3.0, 1.0],
        Box::new(|x| Ok((x[0] + x[1] - 1.0).powi(2))),
        Box::new(|x, g| {
            g[0] = 2.0 * (x[0] + x[1] - 1.0);
            g[1] = g[0];
            Ok(())
        }),
        Box::new(|_, s, _, h| {
            h.copy_from_slice(&[2.0 * s, 2.0 * s, 2.0 * s]);
            Ok(())
        }),
    );
    let mut s = quiet();
    s.static_pivot_tolerance = 1e-12;
    let r = Solver::new(problem, s).unwrap().solve();
    assert_eq!(r.status, SolveStatus::Solved);
    assert!((r.x[0] + r.x[1] - 1.0).abs() < 1e-8, "x = {:?}", r.x);
}

/// Hock–Schittkowski 16: min 100 (x1 − x0²)² + (1 − x0)² s.t. x0 + x1² ≥ 0,
/// x0² + x1 ≥ 0, −0.5 ≤ x0 ≤ 0.5, x1 ≤ 1, from (−2, 1), which lies outside the
/// bounds. f* = 0.25 at (0.5, 0.25); there is a second local minimum, 23.1447.
fn hs016() -> Dense {
    Dense {
        n: 2,
        m: 2,
        x_l: vec![-0.5, f64::NEG_INFINITY],
        x_u: vec![0.5, 1.0],
        g_l: vec![0.0, 0.0],
        g_u: vec![f64::INFINITY; 2],
        x0: vec![-2.0, 1.0],
        f: Box::new(|x| Ok(100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2))),
        grad: Box::new(|x, g| {
            g[0] = -400.0 * x[0] * (x[1] - x[0] * x[0]) - 2.0 * (1.0 - x[0]);
            g[1] = 200.0 * (x[1] - x[0] * x[0]);
            Ok(())
        }),
        g: Box::new(|x, c| {
            c[0] = x[0] + x[1] * x[1];
            c[1] = x[0] * x[0] + x[1];
            Ok(())
        }),
        jac: Box::new(|x, j| {
            j.copy_from_slice(&[1.0, 2.0 * x[1], 2.0 * x[0], 1.0]);
            Ok(())
        }),
        hess: Box::new(|x, s, lambda, h| {
            h[0] = s * (1200.0 * x[0] * x[0] - 400.0 * x[1] + 2.0) + 2.0 * lambda[1];
            h[1] = -400.0 * s * x[0];
            h[2] = 200.0 * s + 2.0 * lambda[0];
            Ok(())
        }),
        mults: None,
    }
}

/// The gradient-based scaling also covers the user's x₀ (where Ipopt computes it),
/// not only x₀ pushed into the bounds: for HS 16 the two differ 16-fold (‖∇f‖∞ 2406
/// at (−2, 1), 151 at (−0.495, 1)), and from the pushed point's scaling alone the
/// solve ends at the other local minimum (23.1447, Ipopt 3.11: 0.25).
#[test]
fn nlp_scaling_is_computed_at_the_users_start_point() {
    let r = Solver::new(hs016(), quiet()).unwrap().solve();
    assert_eq!(r.status, SolveStatus::Solved);
    assert!((r.objective - 0.25).abs() < 1e-6, "f = {}", r.objective);
    // without scaling both starts are alike: the scaling decides
    let mut s = quiet();
    s.nlp_scaling_method = polyfly_solver::NlpScalingMethod::None;
    let unscaled = Solver::new(hs016(), s).unwrap().solve();
    assert_eq!(unscaled.status, SolveStatus::Solved);
    assert!(
        (unscaled.objective - 0.25).abs() > 1.0,
        "unscaled f = {}",
        unscaled.objective
    );
}

/// Where the functions cannot be evaluated at the user's x₀ (outside the bounds and
/// outside the domain), the scaling falls back to the pushed point and the solve
/// goes on: min x − ln x over x ≥ 0.1 from x₀ = −1 (x* = 1, f* = 1).
#[test]
fn nlp_scaling_falls_back_to_the_pushed_point_outside_the_domain() {
    let outside = |x: &[f64]| {
        if x[0] <= 0.0 {
            Err(EvalError::new("ln of a nonpositive number"))
        } else {
            Ok(())
        }
    };
    let p = Dense {
        n: 1,
        m: 0,
        x_l: vec![0.1],
        x_u: vec![f64::INFINITY],
        g_l: vec![],
        g_u: vec![],
        x0: vec![-1.0],
        f: Box::new(move |x| outside(x).map(|()| x[0] - x[0].ln())),
        grad: Box::new(move |x, g| {
            outside(x)?;
            g[0] = 1.0 - 1.0 / x[0];
            Ok(())
        }),
        g: Box::new(|_, _| Ok(())),
        jac: Box::new(|_, _| Ok(())),
        hess: Box::new(|x, s, _, h| {
            h[0] = s / (x[0] * x[0]);
            Ok(())
        }),
        mults: None,
    };
    let r = Solver::new(p, quiet()).unwrap().solve();
    assert_eq!(r.status, SolveStatus::Solved);
    assert!((r.x[0] - 1.0).abs() < 1e-6, "x = {}", r.x[0]);
}

/// The starting point is x₀ pushed into the relaxed bounds, as Ipopt pushes it: with
/// `bound_relax_factor` 1e-8 the box [0, 0.05] becomes [−1e-8, 0.05 + 1e-8], and
/// x₀ = 0 moves to −1e-8 + 0.01 · (0.05 + 2e-8) (κ₂ · the relaxed width; κ₁ = 0.01
/// is larger), not to 0.01 · 0.05.
#[test]
fn start_point_is_pushed_into_the_relaxed_bounds() {
    let mut p = Dense::unconstrained(
        1,
        vec![0.0],
        Box::new(|x| Ok((x[0] - 1.0).powi(2))),
        Box::new(|x, g| {
            g[0] = 2.0 * (x[0] - 1.0);
            Ok(())
        }),
        Box::new(|_, s, _, h| {
            h[0] = 2.0 * s;
            Ok(())
        }),
    );
    p.x_l = vec![0.0];
    p.x_u = vec![0.05];
    let mut s = quiet();
    s.max_iter = 0;
    let r = Solver::new(p, s).unwrap().solve();
    let relax = 1e-8;
    let expected = -relax + 0.01 * (0.05 + 2.0 * relax);
    assert!(
        (r.x[0] - expected).abs() < 1e-15,
        "x0 = {:e}, expected {expected:e} (the push into the unrelaxed box: 5e-4)",
        r.x[0]
    );
}

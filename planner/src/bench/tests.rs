//! The aggregation on hand-made run records, and the runner's order and errors with
//! a planner that never plans.

use std::path::Path;

use polyfly_solver::SolveStatus;

use super::*;
use crate::plan::PlanStatus;

/// A planned run: status, T, iterations, knot and continuous clearances.
#[allow(clippy::too_many_arguments)]
fn planned(
    scene: &str,
    model: RobotModel,
    variant: &str,
    trial: usize,
    status: PlanStatus,
    t: f64,
    iterations: usize,
    knots_m: f64,
    continuous_m: f64,
) -> RunRecord {
    RunRecord {
        id: RunId {
            scene: scene.into(),
            planner: PlannerId::polyfly(),
            model,
            variant: variant.into(),
            trial,
        },
        outcome: RunOutcome::Planned(RunMetrics {
            status,
            solver_status: SolveStatus::Solved,
            duration_s: t,
            path_length_m: 2.0 * t,
            iterations,
            solve_time_s: iterations as f64 / 100.0,
            objective: t,
            min_clearance_knots_m: knots_m,
            min_clearance_continuous_m: continuous_m,
            collision_free: continuous_m > 0.0,
            certified_clearance_m: continuous_m,
            margin_certified: continuous_m >= 0.099,
            solver_time_s: iterations as f64 / 200.0,
            guess_time_s: 0.001,
            warm_start_time_s: iterations as f64 / 1000.0,
            safety: crate::scene::Safety::Continuous,
            safety_rounds: 1,
            continuous_bound_violation: 0.0,
            factorizations: Some(iterations),
            evaluation_s: iterations as f64 / 400.0,
            linear_algebra_s: Some(iterations as f64 / 400.0),
        }),
        tracking: None,
    }
}

fn error(scene: &str, model: RobotModel, variant: &str, trial: usize) -> RunRecord {
    RunRecord {
        id: RunId {
            scene: scene.into(),
            planner: PlannerId::polyfly(),
            model,
            variant: variant.into(),
            trial,
        },
        outcome: RunOutcome::Error("solver setup: bad".into()),
        tracking: None,
    }
}

use PlanStatus::{Acceptable, Infeasible, MaxIterations, Solved};
use RobotModel::{PolyFly, Single};

/// One row of five runs: two successes (one colliding between the knots), one that
/// collides at the knots, one not solved and one error.
fn mixed_row() -> RowAggregate {
    let runs = vec![
        planned("a", PolyFly, "", 0, Solved, 4.0, 100, 0.1, 0.05),
        planned("a", PolyFly, "", 1, Acceptable, 6.0, 200, 0.1, -0.02),
        planned("a", PolyFly, "", 2, Solved, 3.0, 300, -0.01, -0.03),
        planned("a", PolyFly, "", 3, MaxIterations, 9.0, 1000, 0.2, 0.2),
        error("a", PolyFly, "", 4),
    ];
    RowAggregate::new("a", PolyFly, "", runs)
}

#[test]
fn success_ratio_counts_solved_runs_free_at_the_knots() {
    let row = mixed_row();
    assert_eq!(row.successes, 2);
    assert_eq!(row.continuous_successes, 1);
    assert_eq!(row.success_ratio(), 2.0 / 5.0);
    assert!(!row.always_succeeds());
    // A scene without obstacles has a NaN clearance: free.
    let free = planned("b", PolyFly, "", 0, Solved, 1.0, 10, f64::NAN, f64::NAN);
    assert!(free.is_success());
    assert!(
        !free.is_continuous_success(),
        "NaN > 0 is false: not collision-free"
    );
    assert_eq!(
        RowAggregate::new("e", PolyFly, "", vec![]).success_ratio(),
        0.0
    );
}

#[test]
fn means_are_over_successes_for_t_and_over_planned_runs_for_iterations() {
    let row = mixed_row();
    // T and path over the two successes (4 and 6 s).
    assert_eq!(row.mean_duration_s, Some(5.0));
    assert_eq!(row.mean_path_length_m, Some(10.0));
    // Iterations and time over the four runs that planned (the error has none).
    assert_eq!(row.mean_iterations, Some(400.0));
    assert_eq!(row.mean_solve_time_s, Some(4.0));
    // Nothing to average: None; non-finite values are left out.
    let failed = RowAggregate::new("c", PolyFly, "", vec![error("c", PolyFly, "", 0)]);
    assert_eq!(failed.mean_duration_s, None);
    assert_eq!(failed.mean_iterations, None);
    assert_eq!(mean([1.0, f64::NAN, 3.0, f64::INFINITY]), Some(2.0));
    assert_eq!(mean([]), None);
}

/// Two scenes × PolyFly and Single: PolyFly faster on `a`, slower on `b`.
fn model_table() -> BenchTable {
    let row = |scene: &str, model, t: [f64; 2], status| {
        RowAggregate::new(
            scene,
            model,
            "",
            vec![
                planned(scene, model, "", 0, status, t[0], 100, 0.1, 0.1),
                planned(scene, model, "", 1, status, t[1], 300, 0.1, 0.1),
            ],
        )
    };
    BenchTable::new(
        vec![
            row("a", PolyFly, [3.0, 5.0], Solved),
            row("a", Single, [5.0, 5.0], Solved),
            row("b", PolyFly, [6.0, 6.0], Solved),
            row("b", Single, [4.0, 4.0], Solved),
            row("c", PolyFly, [1.0, 1.0], Solved),
            row("c", Single, [1.0, 1.0], Infeasible),
        ],
        vec![String::new()],
    )
}

#[test]
fn t_improvement_is_relative_to_the_other_model() {
    let table = model_table();
    let pa = table.row("a", PolyFly, "").unwrap();
    let sa = table.row("a", Single, "").unwrap();
    // (5 − 4) / 5 = +20 %.
    assert_eq!(t_improvement(pa, sa), Some(20.0));
    assert_eq!(table.t_improvement_of(pa, Single), Some(20.0));
    assert_eq!(
        table.t_improvement_of(sa, PolyFly),
        None,
        "only PolyFly rows"
    );
    // (4 − 6) / 4 = −50 %.
    let pb = table.row("b", PolyFly, "").unwrap();
    assert_eq!(table.t_improvement_of(pb, Single), Some(-50.0));
    // Single never succeeds on c: no improvement.
    let pc = table.row("c", PolyFly, "").unwrap();
    assert_eq!(table.t_improvement_of(pc, Single), None);
    assert_eq!(table.compared_models(), vec![Single]);
    assert!(!table.is_ablation());
    assert_eq!(table.reference(), None);

    let c = table.model_comparisons();
    assert_eq!(c.len(), 1);
    assert_eq!(c[0].other, Single);
    assert_eq!(c[0].improvements.len(), 2, "c has no Single success");
    assert_eq!(c[0].not_slower, 1);
    assert_eq!(c[0].slower, vec![("b".to_string(), -50.0)]);
    assert_eq!(c[0].mean_improvement(), Some(-15.0));
    assert!(table.variant_reports().is_empty());
    assert!(!table.all_solved());
    assert!(!table.had_error());
}

/// One scene × two variants: `x` against the reference `ref`.
fn variant_table(x_status: PlanStatus) -> BenchTable {
    let runs = |v: &str, iterations: [usize; 2], status| {
        RowAggregate::new(
            "s",
            PolyFly,
            v,
            vec![
                planned("s", PolyFly, v, 0, status, 4.0, iterations[0], 0.1, -0.1),
                planned("s", PolyFly, v, 1, status, 4.0, iterations[1], 0.1, 0.1),
            ],
        )
    };
    BenchTable::new(
        vec![
            runs("x", [100, 200], x_status),
            runs("ref", [300, 300], Solved),
        ],
        vec!["x".into(), "ref".into()],
    )
}

#[test]
fn iteration_change_is_against_the_last_variant() {
    let table = variant_table(Solved);
    assert!(table.is_ablation());
    assert_eq!(table.reference(), Some("ref"));
    let x = table.row("s", PolyFly, "x").unwrap();
    let r = table.row("s", PolyFly, "ref").unwrap();
    // (150 − 300) / 300 = −50 %.
    assert_eq!(iteration_change(x, r), Some(-50.0));
    assert_eq!(table.iteration_change_of(x), Some(-50.0));
    assert_eq!(table.iteration_change_of(r), None, "the reference itself");

    let reports = table.variant_reports();
    assert_eq!(reports.len(), 1);
    let report = &reports[0];
    assert_eq!(report.model, PolyFly);
    assert_eq!(report.summaries.len(), 2);
    assert!(report.summaries[0].not_always_solved.is_empty());
    assert_eq!(
        report.summaries[0].colliding_between_knots,
        vec![SceneCount {
            scene: "s".into(),
            count: 1,
            runs: 2
        }]
    );
    assert_eq!(report.comparisons.len(), 1);
    let c = &report.comparisons[0];
    assert_eq!((c.variant.as_str(), c.reference.as_str()), ("x", "ref"));
    assert_eq!(c.mean_all_runs(), Some(-50.0));
    assert_eq!(c.mean_always_solved(), Some(-50.0));

    // When x fails, the change still counts over all runs but not over the solved.
    let table = variant_table(MaxIterations);
    let c = &table.variant_reports()[0].comparisons[0];
    assert_eq!(c.all_runs, vec![-50.0]);
    assert!(c.always_solved.is_empty());
    assert_eq!(
        table.variant_reports()[0].summaries[0].not_always_solved,
        vec![SceneCount {
            scene: "s".into(),
            count: 0,
            runs: 2
        }]
    );
}

#[test]
fn failed_runs_are_listed_per_run_and_grouped_by_status_and_kind() {
    let runs = vec![
        planned("a", PolyFly, "", 0, MaxIterations, 1.0, 1000, 0.1, 0.1),
        planned("a", PolyFly, "", 1, Infeasible, 1.0, 340, 0.1, 0.1),
        planned("a", PolyFly, "", 2, MaxIterations, 1.0, 999, 0.1, 0.1),
        planned("a", PolyFly, "", 3, Solved, 1.0, 50, -0.2, -0.2),
        planned("a", PolyFly, "", 4, Solved, 1.0, 50, 0.1, -0.04),
        error("a", PolyFly, "", 5),
    ];
    let table = BenchTable::new(
        vec![RowAggregate::new("a", PolyFly, "", runs)],
        vec![String::new()],
    );
    assert!(table.had_error());
    let failed = table.failed_runs();
    let trials: Vec<usize> = failed.runs.iter().map(|r| r.id.trial).collect();
    assert_eq!(trials, [0, 1, 2, 3, 5]);
    let groups: Vec<(&str, FailureKind, Vec<usize>, f64, f64)> = failed
        .groups
        .iter()
        .map(|g| {
            (
                g.status.map_or("error", PlanStatus::as_str),
                g.kind,
                g.trials.clone(),
                g.min_value,
                g.max_value,
            )
        })
        .collect();
    assert_eq!(
        groups[0],
        (
            "max_iterations",
            FailureKind::NotSolved,
            vec![0, 2],
            999.0,
            1000.0
        )
    );
    assert_eq!(
        groups[1],
        ("infeasible", FailureKind::NotSolved, vec![1], 340.0, 340.0)
    );
    assert_eq!(
        groups[2],
        ("solved", FailureKind::KnotCollision, vec![3], -0.2, -0.2)
    );
    assert_eq!(groups[3].0, "error");
    assert_eq!(groups[3].2, vec![5]);
    assert!(failed.groups.iter().all(|g| g.row_runs == 6));
    let cutting = table.colliding_successes();
    assert_eq!(cutting.runs.len(), 1);
    assert_eq!(cutting.runs[0].id.trial, 4);
    assert_eq!(
        cutting.runs[0].failure.kind,
        FailureKind::ContinuousCollision
    );
    assert_eq!(cutting.runs[0].failure.value, -0.04);
    assert_eq!(cutting.runs[0].failure.status_name(), "solved");
}

const SCENE: &str = r#"format = "polyfly-scene/1"
[start]
position = [0.0, 0.0, 0.0]
[goal]
position = [1.0, 0.0, 0.0]
[limits]
position_min = [-1.0, -1.0, 0.0]
position_max = [2.0, 1.0, 0.5]
"#;

fn config(trials: usize) -> BenchConfig {
    let scene = crate::scene::parse_scene(
        SCENE,
        Path::new("bench.toml"),
        crate::scene::SceneSource::Toml,
    )
    .unwrap();
    BenchConfig {
        scenes: vec![BenchScene {
            path: "bench.toml".into(),
            scene,
        }],
        models: vec![PolyFly, Single],
        variants: Variant::product(&[Ablation::parse("guess-weight=0,5").unwrap()]),
        trials,
        base: PlanOptions::default(),
        baselines: Vec::new(),
        simulate: None,
    }
}

/// Records the runs started and the options they got.
#[derive(Default)]
struct Log {
    started: Vec<String>,
    finished: usize,
}

impl BenchObserver for Log {
    fn run_started(&mut self, id: &RunId) {
        self.started.push(format!(
            "{} {} {} {}",
            id.scene, id.model, id.variant, id.trial
        ));
    }
    fn run_finished(&mut self, _: &RunRecord) {
        self.finished += 1;
    }
}

#[test]
fn the_runner_goes_scene_model_variant_trial_and_keeps_failed_runs() {
    let config = config(2);
    assert_eq!(config.total_runs(), 8);
    let mut seen = Vec::new();
    let mut log = Log::default();
    let table = run_bench(
        &config,
        |_, opts| {
            seen.push((opts.model, opts.seed, opts.guess_weight));
            Err(RunError::Other("no back end".into()))
        },
        &mut log,
    )
    .unwrap();
    assert_eq!(log.started.len(), 8);
    assert_eq!(log.finished, 8);
    assert_eq!(log.started[0], "bench polyfly guess-weight=0 0");
    assert_eq!(log.started[3], "bench polyfly guess-weight=5 1");
    assert_eq!(log.started[4], "bench single guess-weight=0 0");
    assert_eq!(seen[1], (PolyFly, Some(1), Some(0.0)));
    assert_eq!(seen[7], (Single, Some(1), Some(5.0)));
    assert_eq!(table.rows.len(), 4);
    assert!(table.had_error() && !table.all_solved());
    assert_eq!(table.failed_runs().runs.len(), 8);
    assert_eq!(table.reference(), Some("guess-weight=5"));
}

#[test]
fn an_invalid_option_or_a_missing_guess_stops_the_runner() {
    let stop = run_bench(
        &config(1),
        |_, _| {
            Err(RunError::Plan(PlanError::InvalidOption {
                option: "time_weight",
                reason: "-1 is not a finite number ≥ 0".into(),
            }))
        },
        &mut Quiet,
    )
    .unwrap_err();
    assert!(matches!(stop, BenchError::InvalidOption(_)), "{stop}");
    let stop = run_bench(
        &config(1),
        |_, _| {
            Err(RunError::Plan(PlanError::Guess(GuessError::NoPath {
                resolution: 0.1,
                clearance: 0.2,
            })))
        },
        &mut Quiet,
    )
    .unwrap_err();
    assert!(stop.to_string().starts_with("bench.toml: "), "{stop}");
    assert!(
        stop.to_string().contains("planner.guess.clearance"),
        "{stop}"
    );
    let stop = run_bench(&config(0), |_, _| unreachable!(), &mut Quiet).unwrap_err();
    assert!(matches!(stop, BenchError::Empty("0 trials")), "{stop}");
}

/// A fake planner's record for a slot: the trial and the model make the numbers
/// differ from run to run.
fn fake_record(config: &BenchConfig, slot: &RunSlot) -> RunRecord {
    let id = config.run_id(slot).unwrap();
    if slot.trial == 1 && slot.model == Single {
        return error(&id.scene, id.model, &id.variant, id.trial);
    }
    let t = 3.0 + slot.trial as f64 + slot.variant as f64 / 10.0;
    let mut record = planned(
        &id.scene,
        id.model,
        &id.variant,
        id.trial,
        Solved,
        t,
        100 + slot.trial,
        0.1,
        0.05,
    );
    record.id = id;
    record
}

#[test]
fn runs_planned_one_by_one_in_any_order_give_the_runners_table() {
    let config = config(3);
    let slots = config.runs();
    assert_eq!(slots.len(), config.total_runs());
    let mut by_runner = Vec::new();
    let table = run_bench(
        &config,
        |_, opts| {
            by_runner.push((opts.model, opts.seed, opts.guess_weight));
            Err(RunError::Other("x".into()))
        },
        &mut Quiet,
    )
    .unwrap();
    let mut by_slot = Vec::new();
    let mut records = Vec::new();
    for slot in &slots {
        let record = run_one(&config, slot, |_, opts| {
            by_slot.push((opts.model, opts.seed, opts.guess_weight));
            Err(RunError::Other("x".into()))
        })
        .unwrap();
        records.push(record);
    }
    // The same options in the same order, and the same table.
    assert_eq!(by_slot, by_runner);
    assert_eq!(config.table(records.clone()), table);
    // Records of real plans, handed back reversed, land in their rows.
    let fake: Vec<RunRecord> = slots.iter().map(|s| fake_record(&config, s)).collect();
    let mut reversed = fake.clone();
    reversed.reverse();
    let table = config.table(reversed);
    let flat: Vec<RunRecord> = table.rows.iter().flat_map(|r| r.runs.clone()).collect();
    assert_eq!(flat, fake);
    assert!(table.had_error());
    // A slot outside the config is an error, not a panic.
    let outside = RunSlot {
        scene: 5,
        ..slots[0]
    };
    assert!(run_one(&config, &outside, |_, _| unreachable!()).is_err());
}

#[test]
fn a_wire_record_comes_back_bit_for_bit() {
    let mut nan = planned(
        "a",
        Single,
        "duals=cold",
        2,
        Acceptable,
        4.25,
        77,
        f64::NAN,
        0.3,
    );
    if let RunOutcome::Planned(m) = &mut nan.outcome {
        m.solver_status = SolveStatus::SolvedToAcceptableLevel;
        m.factorizations = None;
        m.linear_algebra_s = None;
        m.continuous_bound_violation = f64::INFINITY;
        m.objective = 0.1 + 0.2;
    }
    for record in [
        nan,
        planned(
            "maze",
            PolyFly,
            "",
            0,
            Infeasible,
            1.0 / 3.0,
            5,
            -0.01,
            -0.02,
        ),
        error("b", PolyFly, "", 1),
    ] {
        let back = RunRecord::from_wire(&record.to_wire()).unwrap();
        // PartialEq fails on NaN: compare the wire texts (floats as bits) and the ids.
        assert_eq!(back.to_wire(), record.to_wire());
        assert_eq!(back.id, record.id);
        assert_eq!(
            back.plan_summary().map(|s| s.to_json_line()),
            record.plan_summary().map(|s| s.to_json_line())
        );
    }
    for bad in [
        "",
        "{}",
        r#"{"scene":"a","model":"x","variant":"","trial":0,"outcome":{}}"#,
    ] {
        assert!(RunRecord::from_wire(bad).is_err(), "{bad}");
    }
}

fn autotrans(setting: &str) -> PlannerId {
    PlannerId::baseline("autotrans", setting)
}

/// A run of `planner` (model polyfly, no variant).
fn baseline_run(scene: &str, planner: &PlannerId, trial: usize, t: f64, ok: bool) -> RunRecord {
    let status = if ok { Solved } else { Infeasible };
    let mut r = planned(scene, PolyFly, "", trial, status, t, 50, 0.1, 0.1);
    r.id.planner = planner.clone();
    r
}

#[test]
fn baselines_run_after_polyfly_per_scene_and_get_their_own_rows() {
    let mut config = config(2);
    config.baselines = vec![autotrans("published"), autotrans("reduced")];
    assert_eq!(config.total_runs(), 12);
    let mut calls = Vec::new();
    let mut log = Log::default();
    let table = run_bench_planners(
        &config,
        |_, opts, which| {
            calls.push((which.label(), opts.model, opts.seed, opts.guess_weight));
            Err(RunError::Other("no back end".into()))
        },
        &mut log,
    )
    .unwrap();
    assert_eq!(log.finished, 12);
    assert_eq!(calls[7].0, "polyfly");
    // The baselines' runs: plain options (no variant), trial k with seed k.
    assert_eq!(
        calls[8],
        ("autotrans published".into(), PolyFly, None, None)
    );
    assert_eq!(
        calls[9],
        ("autotrans published".into(), PolyFly, Some(1), None)
    );
    assert_eq!(calls[11].0, "autotrans reduced");
    assert_eq!(table.rows.len(), 4);
    assert!(table.rows.iter().all(|r| r.planner.is_polyfly()));
    assert_eq!(table.baselines(), config.baselines);
    assert_eq!(table.baseline_rows.len(), 2);
    assert_eq!(table.baseline_rows[1].model_label(), "autotrans reduced");
    assert!(table.baseline_rows[0]
        .runs
        .iter()
        .all(|r| r.id.variant.is_empty()));
    // The failed runs list the baselines' too, named by planner.
    let failed = table.failed_runs();
    assert_eq!(failed.runs.len(), 12);
    assert_eq!(failed.groups.last().unwrap().planner, autotrans("reduced"));
    // Only baselines: no model is needed.
    config.models.clear();
    assert_eq!(config.total_runs(), 4);
    let only = run_bench_planners(
        &config,
        |_, _, _| Err(RunError::Other("x".into())),
        &mut Quiet,
    )
    .unwrap();
    assert!(only.rows.is_empty() && only.baseline_rows.len() == 2);
    assert!(only.compared_baselines().is_empty() && only.baseline_comparisons().is_empty());
    config.baselines.clear();
    let stop = run_bench_planners(&config, |_, _, _| unreachable!(), &mut Quiet).unwrap_err();
    assert!(matches!(stop, BenchError::Empty("no model")), "{stop}");
}

#[test]
fn run_bench_reports_a_baseline_it_cannot_run_as_an_error_run() {
    let mut config = config(1);
    config.baselines = vec![autotrans("published")];
    let table = run_bench(&config, |_, _| Err(RunError::Other("x".into())), &mut Quiet).unwrap();
    let RunOutcome::Error(e) = &table.baseline_rows[0].runs[0].outcome else {
        panic!("not an error run")
    };
    assert!(e.contains("autotrans published"), "{e}");
}

#[test]
fn the_improvement_over_a_baseline_compares_polyfly_with_its_rows() {
    let (published, reduced) = (autotrans("published"), autotrans("reduced"));
    let rows = vec![
        RowAggregate::new(
            "a",
            PolyFly,
            "",
            vec![planned("a", PolyFly, "", 0, Solved, 4.0, 100, 0.1, 0.1)],
        ),
        RowAggregate::new(
            "a",
            Single,
            "",
            vec![planned("a", Single, "", 0, Solved, 4.5, 100, 0.1, 0.1)],
        ),
        RowAggregate::new(
            "b",
            PolyFly,
            "",
            vec![planned("b", PolyFly, "", 0, Solved, 6.0, 100, 0.1, 0.1)],
        ),
    ];
    let baseline_rows = vec![
        RowAggregate::new(
            "a",
            PolyFly,
            "",
            vec![baseline_run("a", &published, 0, 5.0, true)],
        )
        .with_planner(published.clone()),
        RowAggregate::new(
            "a",
            PolyFly,
            "",
            vec![baseline_run("a", &reduced, 0, 3.0, true)],
        )
        .with_planner(reduced.clone()),
        RowAggregate::new(
            "b",
            PolyFly,
            "",
            vec![baseline_run("b", &published, 0, 9.0, false)],
        )
        .with_planner(published.clone()),
    ];
    let table = BenchTable::new(rows, vec![String::new()]).with_baselines(baseline_rows);
    // The PolyFly rows are still found by scene × model × variant.
    let a = table.row("a", PolyFly, "").unwrap();
    assert!(a.planner.is_polyfly());
    assert_eq!(table.t_improvement_over(a, &published), Some(20.0));
    assert_eq!(
        table.t_improvement_over(a, &reduced),
        Some(100.0 * (3.0 - 4.0) / 3.0)
    );
    // Not for another model's row, nor without a baseline success.
    assert_eq!(
        table.t_improvement_over(table.row("a", Single, "").unwrap(), &published),
        None
    );
    assert_eq!(
        table.t_improvement_over(table.row("b", PolyFly, "").unwrap(), &published),
        None
    );
    let c = table.baseline_comparisons();
    assert_eq!(c.len(), 2);
    assert_eq!((c[0].not_slower, c[0].improvements.len()), (1, 1));
    assert_eq!(c[1].slower.len(), 1);
    // The baselines' runs count in the exit status.
    assert!(!table.all_solved());
    assert_eq!(table.failed_runs().runs[0].id.planner, published);
    // PolyFly's own model comparison is unchanged by the baselines.
    assert_eq!(table.compared_models(), vec![Single]);
    assert_eq!(table.scenes(), vec!["a", "b"]);
}

/// A flight that ended `status` with a mean payload error of `mean` m.
fn flown(status: polyfly_dynamics::SimulationStatus, mean: f64, clearance: f64) -> Tracking {
    Tracking {
        status,
        flown_s: 2.0,
        metrics: polyfly_dynamics::TrackingMetrics {
            payload_error_mean_m: mean,
            payload_error_max_m: 2.0 * mean,
            payload_error_axis_mean_m: [mean / 2.0; 3],
            quad_error_mean_m: mean,
            quad_error_max_m: 3.0 * mean,
            quad_error_axis_mean_m: [mean / 3.0; 3],
            min_cable_tension_n: 10.0 * mean,
            saturated_fraction: mean,
            max_rotor_thrust_n: 5.0,
            min_rotor_thrust_n: 0.5,
        },
        executed_clearance_m: clearance,
        margin_m: 0.1,
    }
}

#[test]
fn the_tracking_columns_aggregate_the_flown_runs() {
    use polyfly_dynamics::SimulationStatus::{Saturated, Tracked};
    let mut runs = vec![
        planned("a", PolyFly, "", 0, Solved, 4.0, 100, 0.1, 0.1),
        planned("a", PolyFly, "", 1, Solved, 4.0, 100, 0.1, 0.1),
        planned("a", PolyFly, "", 2, MaxIterations, 4.0, 100, 0.1, 0.1),
    ];
    assert_eq!(TrackingAggregate::of(&runs), None);
    runs[0].tracking = Some(Ok(flown(Tracked, 0.02, 0.09)));
    runs[1].tracking = Some(Ok(flown(Saturated, 0.04, f64::INFINITY)));
    let row = RowAggregate::new("a", PolyFly, "", runs.clone());
    let t = row.tracking.as_ref().unwrap();
    assert_eq!((t.flown, t.tracked(), t.errors), (2, 1, 0));
    assert!((t.payload_error_mean_m.unwrap() - 0.03).abs() < 1e-12);
    assert_eq!(t.payload_error_max_m, Some(0.08));
    assert!((t.min_cable_tension_n.unwrap() - 0.2).abs() < 1e-12);
    // The infinite clearance (no obstacle) is left out of the minimum.
    assert_eq!(t.executed_clearance_m, Some(0.09));
    assert!((t.payload_error_axis_mean_m.unwrap()[2] - 0.015).abs() < 1e-12);
    assert_eq!(t.status_label(), "tracked 1/2, saturated 1/2");
    runs[1].tracking = Some(Err("bad plan".into()));
    let t = TrackingAggregate::of(&runs).unwrap();
    assert_eq!(t.status_label(), "tracked 1/2, error 1/2");
    runs.truncate(1);
    assert_eq!(
        TrackingAggregate::of(&runs).unwrap().status_label(),
        "tracked"
    );
}

#[test]
fn baseline_slots_planned_one_by_one_give_the_runners_table() {
    let mut config = config(2);
    config.baselines = vec![autotrans("published"), autotrans("reduced")];
    let slots = config.runs();
    assert_eq!(slots.len(), config.total_runs());
    // PolyFly's 2 models x 2 variants x 2 trials, then each baseline's trials.
    assert_eq!(slots.len(), 12);
    assert_eq!(slots[7].baseline, None);
    assert_eq!(slots[8].baseline, Some(0));
    assert_eq!(slots[11].baseline, Some(1));
    let fake = |_: &Scene, _: &PlanOptions, which: &PlannerId| -> Result<Plan, RunError> {
        Err(RunError::Other(format!("no {}", which.label())))
    };
    let mut ids = Vec::new();
    struct Ids<'a>(&'a mut Vec<RunId>);
    impl BenchObserver for Ids<'_> {
        fn run_started(&mut self, id: &RunId) {
            self.0.push(id.clone());
        }
    }
    let table = run_bench_planners(&config, fake, &mut Ids(&mut ids)).unwrap();
    let mut records: Vec<RunRecord> = slots
        .iter()
        .map(|s| run_one_planners(&config, s, fake).unwrap())
        .collect();
    let by_slot: Vec<RunId> = records.iter().map(|r| r.id.clone()).collect();
    assert_eq!(by_slot, ids);
    assert_eq!(ids[9].planner, autotrans("published"));
    assert_eq!(
        (ids[9].model, ids[9].variant.as_str(), ids[9].trial),
        (PolyFly, "", 1)
    );
    // Through the wire, in reverse: the same table, baselines' rows apart.
    records.reverse();
    let back: Vec<RunRecord> = records
        .iter()
        .map(|r| RunRecord::from_wire(&r.to_wire()).unwrap())
        .collect();
    assert_eq!(config.table(back), table);
    assert_eq!(table.baseline_rows.len(), 2);
    // run_one (PolyFly's callback only) makes a baseline's slot an error run.
    let r = run_one(&config, &slots[8], |_, _| unreachable!()).unwrap();
    assert!(matches!(&r.outcome, RunOutcome::Error(e) if e.contains("autotrans published")));
    let outside = RunSlot {
        baseline: Some(2),
        ..slots[8]
    };
    assert!(run_one_planners(&config, &outside, fake).is_err());
}

#[test]
fn a_wire_record_keeps_its_planner_and_its_flight() {
    use polyfly_dynamics::SimulationStatus::SlackCable;
    let mut flown_run = baseline_run("a", &autotrans("reduced"), 3, 4.0, true);
    flown_run.tracking = Some(Ok(flown(SlackCable, 0.02, f64::INFINITY)));
    let mut failed_flight = planned("a", PolyFly, "", 0, Solved, 4.0, 100, 0.1, 0.1);
    failed_flight.tracking = Some(Err("bad plan".into()));
    for record in [flown_run, failed_flight] {
        let back = RunRecord::from_wire(&record.to_wire()).unwrap();
        assert_eq!(back, record);
    }
    // A record of the wire form without planner or tracking is PolyFly's, not flown.
    let plain = planned("a", PolyFly, "", 0, Solved, 4.0, 100, 0.1, 0.1);
    let mut wire: serde_json::Value = serde_json::from_str(&plain.to_wire()).unwrap();
    for key in ["planner", "planner_setting", "tracking"] {
        wire.as_object_mut().unwrap().remove(key);
    }
    assert_eq!(RunRecord::from_wire(&wire.to_string()).unwrap(), plain);
}

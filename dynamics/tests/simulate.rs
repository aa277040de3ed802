//! The closed loop on the full model: closed-form flights (hover, constant
//! acceleration), convergence from an offset, the integrator's invariants with
//! zero input, rotor saturation, a slack cable, bad settings, reproducibility.

use polyfly_dynamics::{
    simulate, simulate_plan, Disturbances, FullInput, FullState, JerkTrajectory, RobotParams,
    RotorAllocation, SimulationSettings, SimulationStatus,
};

/// A reference that starts at `x0` and keeps its acceleration (zero jerk) for `duration` s.
fn constant_acceleration(x0: [f64; 9], duration: f64) -> JerkTrajectory {
    let n = 10;
    JerkTrajectory::integrate(x0, vec![[0.0; 3]; n], vec![duration / n as f64; n]).unwrap()
}

fn state(p: [f64; 3], v: [f64; 3], a: [f64; 3]) -> [f64; 9] {
    [p[0], p[1], p[2], v[0], v[1], v[2], a[0], a[1], a[2]]
}

#[test]
fn hover_holds_exactly_with_the_closed_form_thrust_and_tension() {
    let params = RobotParams::default();
    let plan = constant_acceleration(state([0.5, -0.2, 1.0], [0.0; 3], [0.0; 3]), 2.0);
    let r = simulate_plan(&params, &plan, &SimulationSettings::default()).unwrap();
    assert_eq!(r.status, SimulationStatus::Tracked);
    assert!(r.metrics.payload_error_max_m < 1e-9, "{:?}", r.metrics);
    assert!(r.metrics.quad_error_max_m < 1e-9);
    let g = params.gravity;
    let hover_rotor = params.total_mass() * g / 4.0;
    for s in &r.samples {
        assert!(
            (s.tension - params.payload_mass * g).abs() < 1e-9,
            "{}",
            s.tension
        );
        for f in s.rotor_thrusts {
            assert!((f - hover_rotor).abs() < 1e-9, "{f} vs {hover_rotor}");
        }
    }
    assert_eq!(r.metrics.saturated_fraction, 0.0);
    assert!((r.flown_s - 2.0).abs() < 1e-12);
}

#[test]
fn constant_acceleration_flight_matches_the_closed_form() {
    let params = RobotParams::default();
    let (p0, v0, a) = ([0.0, 0.0, 1.0], [0.3, -0.2, 0.0], [1.2, 0.6, 0.4]);
    let duration = 2.0;
    let plan = constant_acceleration(state(p0, v0, a), duration);
    let r = simulate_plan(&params, &plan, &SimulationSettings::default()).unwrap();
    assert_eq!(r.status, SimulationStatus::Tracked);
    let end = r.samples.last().unwrap();
    let t = end.t;
    for k in 0..3 {
        let closed = p0[k] + v0[k] * t + 0.5 * a[k] * t * t;
        assert!(
            (end.state.payload_position[k] - closed).abs() < 1e-6,
            "axis {k}: {} vs {closed}",
            end.state.payload_position[k]
        );
        assert!((end.state.payload_velocity[k] - (v0[k] + a[k] * t)).abs() < 1e-6);
    }
    // Constant acceleration: q̈ = 0, the cable is along −(a + g e₃), the thrust
    // (m_Q + m_L)‖a + g e₃‖ and the tension m_L ‖a + g e₃‖.
    let big_a = [a[0], a[1], a[2] + params.gravity];
    let n = (big_a[0] * big_a[0] + big_a[1] * big_a[1] + big_a[2] * big_a[2]).sqrt();
    for s in r.samples.iter().step_by(100) {
        assert!(
            (s.tension - params.payload_mass * n).abs() < 1e-6,
            "{}",
            s.tension
        );
        let thrust: f64 = s.rotor_thrusts.iter().sum();
        assert!((thrust - params.total_mass() * n).abs() < 1e-6, "{thrust}");
        for k in 0..3 {
            assert!((s.state.cable_direction[k] + big_a[k] / n).abs() < 1e-7);
        }
    }
    assert!(r.metrics.payload_error_max_m < 1e-6);
}

/// The largest payload error over `[t0, t1)`, m.
fn window_max(r: &polyfly_dynamics::SimulationResult, t0: f64, t1: f64) -> f64 {
    r.samples
        .iter()
        .filter(|s| s.t >= t0 && s.t < t1)
        .map(|s| {
            let e = s.payload_error();
            (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt()
        })
        .fold(0.0, f64::max)
}

#[test]
fn error_from_an_offset_decays_on_a_straight_line() {
    let params = RobotParams::default();
    let plan = constant_acceleration(state([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0; 3]), 8.0);
    // Vertical offset: the cable stays vertical, the position loop alone acts
    // (critically damped at √k_x = 3 rad/s, e ∝ (1 + 3t) e^{−3t}).
    let mut settings = SimulationSettings::default();
    settings.disturbances.initial_offset = [0.0, 0.0, 0.1];
    let r = simulate_plan(&params, &plan, &settings).unwrap();
    assert_eq!(r.status, SimulationStatus::Tracked);
    let (a, b) = (window_max(&r, 2.0, 3.0), window_max(&r, 4.0, 5.0));
    let vertical_rate = (a / b).ln() / 2.0;
    eprintln!("vertical offset: max error on [2, 3) s {a:.2e} m, on [4, 5) s {b:.2e} m, rate {vertical_rate:.2} 1/s");
    assert!(
        vertical_rate > 2.0 && vertical_rate < 3.5,
        "{vertical_rate}"
    );
    assert!(b < 1e-3 * 0.1);

    // Lateral offset: the cable must swing to move the payload sideways; the
    // cascade leaves a lightly damped swing, so the envelope decays more slowly.
    settings.disturbances.initial_offset = [0.0, 0.1, -0.05];
    let r = simulate_plan(&params, &plan, &settings).unwrap();
    assert_eq!(r.status, SimulationStatus::Tracked);
    let e0 = window_max(&r, 0.0, 1e-9);
    assert!((e0 - (0.1f64.powi(2) + 0.05f64.powi(2)).sqrt()).abs() < 1e-12);
    let env: Vec<f64> = (0..4)
        .map(|k| window_max(&r, 1.0 + 2.0 * k as f64, 3.0 + 2.0 * k as f64))
        .collect();
    let lateral_rate = (env[0] / env[3]).ln() / 6.0;
    eprintln!("lateral offset: envelope on [1,3), [3,5), [5,7), [7,9) s {env:?} m, rate {lateral_rate:.2} 1/s");
    for k in 1..4 {
        assert!(env[k] < env[k - 1], "{env:?}");
    }
    assert!(env[0] < 0.3 * e0, "{env:?}");
    assert!(env[3] < 0.01 * e0, "{env:?}");
    assert!(lateral_rate > 0.4, "{lateral_rate}");
}

/// The total energy of the full model (kinetic of both bodies and the
/// quadrotor's rotation, potential of gravity), J.
fn energy(p: &RobotParams, x: &FullState<f64>) -> f64 {
    let vl = x.payload_velocity;
    let vq: [f64; 3] = std::array::from_fn(|k| vl[k] - p.cable_length * x.cable_direction_rate[k]);
    let xq = x.quad_position(p);
    let sq = |v: [f64; 3]| v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    let rot: f64 = (0..3).map(|k| p.inertia[k] * x.body_rates[k].powi(2)).sum();
    0.5 * p.payload_mass * sq(vl)
        + 0.5 * p.quad_mass * sq(vq)
        + 0.5 * rot
        + p.gravity * (p.payload_mass * x.payload_position[2] + p.quad_mass * xq[2])
}

#[test]
fn zero_input_conserves_energy_and_momentum() {
    let p = RobotParams::default();
    // A swinging, spinning cable in free flight (the swing keeps the cable taut).
    let q = [0.6f64.sin(), 0.0, -0.6f64.cos()];
    let x0 = FullState {
        payload_position: [0.0, 0.0, 5.0],
        payload_velocity: [0.5, -0.3, 1.0],
        cable_direction: q,
        cable_direction_rate: [0.0, 3.0, 0.0],
        attitude: polyfly_geometry::vec3::identity(),
        body_rates: [0.4, -0.2, 1.5],
    };
    let h = 1e-3;
    let steps = 2000;
    let zero = |_t: f64| FullInput {
        thrust: 0.0,
        moments: [0.0; 3],
    };
    let xs = simulate(&p, &x0, 0.0, h, steps, zero).unwrap();
    let e0 = energy(&p, &x0);
    let momentum = |x: &FullState<f64>| -> [f64; 3] {
        std::array::from_fn(|k| {
            p.payload_mass * x.payload_velocity[k]
                + p.quad_mass * (x.payload_velocity[k] - p.cable_length * x.cable_direction_rate[k])
        })
    };
    let m0 = momentum(&x0);
    let spin0: f64 = (0..3)
        .map(|k| (p.inertia[k] * x0.body_rates[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    for (i, x) in xs.iter().enumerate().step_by(100) {
        let t = i as f64 * h;
        let e = energy(&p, x);
        assert!(
            (e - e0).abs() < 1e-8 * e0.abs().max(1.0),
            "energy {e} vs {e0} at {t}"
        );
        // Only gravity acts on the whole system: dP/dt = −(m_Q + m_L) g e₃.
        let m = momentum(x);
        let expect = [m0[0], m0[1], m0[2] - p.total_mass() * p.gravity * t];
        for k in 0..3 {
            assert!(
                (m[k] - expect[k]).abs() < 1e-8,
                "momentum {k} at {t}: {} vs {}",
                m[k],
                expect[k]
            );
        }
        // No moment: the body angular momentum's magnitude ‖JΩ‖ is constant.
        let spin: f64 = (0..3)
            .map(|k| (p.inertia[k] * x.body_rates[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((spin - spin0).abs() < 1e-10);
        let qn: f64 = x.cable_direction.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!((qn - 1.0).abs() < 1e-8);
    }
}

#[test]
fn a_plan_asking_for_more_thrust_than_the_rotors_have_is_saturated() {
    let params = RobotParams::default();
    // Climb at 20 m/s² for 0.3 s: (m_Q + m_L)(g + 20) ≈ 26 N > 4 × 5.5 N.
    let x0 = state([0.0, 0.0, 1.0], [0.0; 3], [0.0; 3]);
    let jerks = vec![[0.0, 0.0, 200.0], [0.0; 3], [0.0, 0.0, -200.0], [0.0; 3]];
    let plan = JerkTrajectory::integrate(x0, jerks, vec![0.1, 0.3, 0.1, 1.5]).unwrap();
    let r = simulate_plan(&params, &plan, &SimulationSettings::default()).unwrap();
    assert_eq!(r.status, SimulationStatus::Saturated, "{:?}", r.metrics);
    assert!(
        r.metrics.saturated_fraction > 0.1,
        "{}",
        r.metrics.saturated_fraction
    );
    assert!(r.metrics.max_rotor_thrust_n <= params.rotor_thrust_max + 1e-12);
    assert!(r.metrics.min_rotor_thrust_n >= params.rotor_thrust_min - 1e-12);
    // The same plan with stronger rotors is tracked.
    let strong = RobotParams {
        rotor_thrust_max: 9.0,
        ..params
    };
    let r = simulate_plan(&strong, &plan, &SimulationSettings::default()).unwrap();
    assert_eq!(r.status, SimulationStatus::Tracked, "{:?}", r.metrics);
}

#[test]
fn a_commanded_free_fall_slackens_the_cable() {
    // Rotors that can stop: in a free fall the controller cuts the thrust and the
    // cable's tension falls to 0. (With the default 0.2 N floor per rotor the
    // quadrotor keeps braking and the cable stays taut at m_L/(m_Q + m_L) 0.8 N.)
    let params = RobotParams {
        rotor_thrust_min: 0.0,
        ..RobotParams::default()
    };
    // Hover for 0.5 s, then fall with a = −g (jerk −g/0.05 for 0.05 s, then 0).
    let g = params.gravity;
    let x0 = state([0.0, 0.0, 5.0], [0.0; 3], [0.0; 3]);
    let jerks = vec![[0.0; 3], [0.0, 0.0, -g / 0.05], [0.0; 3]];
    let plan = JerkTrajectory::integrate(x0, jerks, vec![0.5, 0.05, 1.0]).unwrap();
    let r = simulate_plan(&params, &plan, &SimulationSettings::default()).unwrap();
    assert_eq!(r.status, SimulationStatus::SlackCable, "{:?}", r.metrics);
    let (t, tension) = r.slack.unwrap();
    assert!(t > 0.5 && t < 1.55, "slack at {t}");
    assert!(tension <= SimulationSettings::default().slack_tension_n);
    let floor = simulate_plan(
        &RobotParams::default(),
        &plan,
        &SimulationSettings::default(),
    )
    .unwrap();
    assert_ne!(floor.status, SimulationStatus::SlackCable);
    assert!(
        floor.metrics.min_cable_tension_n > 0.1,
        "{:?}",
        floor.metrics
    );
    assert!(r.flown_s < r.reference_duration_s);
    // The tension was positive until then (the run stopped at the first slack step).
    let before = &r.samples[..r.samples.len() - 1];
    assert!(before.iter().all(|s| s.tension > 1e-3));
}

#[test]
fn bad_settings_are_errors_not_panics() {
    let params = RobotParams::default();
    let plan = constant_acceleration(state([0.0; 3], [0.0; 3], [0.0; 3]), 1.0);
    let mut bad = Vec::new();
    let mut s = SimulationSettings::default();
    s.step_s = f64::NAN;
    bad.push(s);
    let mut s = SimulationSettings::default();
    s.disturbances.payload_mass_scale = -1.0;
    bad.push(s);
    let mut s = SimulationSettings::default();
    s.disturbances.wind_force = [0.0, f64::INFINITY, 0.0];
    bad.push(s);
    let mut s = SimulationSettings::default();
    s.disturbances.noise_std = f64::NAN;
    bad.push(s);
    let mut s = SimulationSettings::default();
    s.gains.cable_damping = 0.0;
    bad.push(s);
    for s in bad {
        assert!(simulate_plan(&params, &plan, &s).is_err(), "{s:?}");
    }
    let weak = RobotParams {
        rotor_thrust_max: 0.1,
        ..params
    };
    assert!(simulate_plan(&weak, &plan, &SimulationSettings::default()).is_err());
}

#[test]
fn disturbances_are_reproducible_and_felt() {
    let params = RobotParams::default();
    let plan = constant_acceleration(state([0.0, 0.0, 1.0], [0.5, 0.0, 0.0], [0.0; 3]), 3.0);
    let mut s = SimulationSettings::default();
    s.disturbances = Disturbances {
        payload_mass_scale: 1.1,
        wind_force: [0.2, 0.0, 0.0],
        gust_peak: 1.0,
        noise_std: 1e-3,
        seed: 7,
        ..Disturbances::default()
    };
    let a = simulate_plan(&params, &plan, &s).unwrap();
    let b = simulate_plan(&params, &plan, &s).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.status, SimulationStatus::Tracked);
    assert!(a.metrics.payload_error_mean_m > 1e-3, "{:?}", a.metrics);
    assert!(a.metrics.payload_error_max_m < 0.2, "{:?}", a.metrics);
    assert!(a.gust.is_some());
    s.disturbances.seed = 8;
    let c = simulate_plan(&params, &plan, &s).unwrap();
    assert_ne!(a.samples.last(), c.samples.last());
}

#[test]
fn the_rotor_allocation_inverts_and_clamps() {
    let params = RobotParams::default();
    let alloc = RotorAllocation::new(&params);
    let (f, m) = (9.0, [0.05, -0.03, 0.01]);
    let rotors = alloc.rotors(f, &m);
    let (f2, m2) = alloc.wrench(&rotors);
    assert!((f2 - f).abs() < 1e-12);
    for k in 0..3 {
        assert!((m2[k] - m[k]).abs() < 1e-12);
    }
    let s = alloc.saturate(f, &m);
    assert!(!s.saturated);
    let s = alloc.saturate(30.0, &m);
    assert!(
        s.saturated
            && s.rotor_thrusts
                .iter()
                .all(|&r| r <= params.rotor_thrust_max)
    );
    let s = alloc.saturate(f64::NAN, &m);
    assert!(s.saturated && s.thrust.is_finite());
}

#[test]
fn saturation_keeps_the_collective_thrust_and_scales_the_moments() {
    let params = RobotParams::default();
    let alloc = RotorAllocation::new(&params);
    // A roll moment far beyond the rotors at hover thrust.
    let f = params.total_mass() * params.gravity;
    let s = alloc.saturate(f, &[5.0, 0.0, 0.0]);
    assert!(s.saturated);
    assert!((s.thrust - f).abs() < 1e-9, "{}", s.thrust);
    assert!(s.moments[0] > 0.1 && s.moments[0] < 5.0);
    assert!(s.moments[1].abs() < 1e-12 && s.moments[2].abs() < 1e-12);
    assert!(s
        .rotor_thrusts
        .iter()
        .any(|&r| (r - params.rotor_thrust_max).abs() < 1e-9
            || (r - params.rotor_thrust_min).abs() < 1e-9));
}

#[test]
fn the_smoothed_jerk_feed_forward_equals_the_plan_when_the_jerk_is_constant() {
    let params = RobotParams::default();
    let x0 = state([0.0, 0.0, 1.0], [0.0; 3], [0.0; 3]);
    let plan = JerkTrajectory::integrate(x0, vec![[0.5, 0.7, 0.2]; 10], vec![0.1; 10]).unwrap();
    let plain = simulate_plan(&params, &plan, &SimulationSettings::default()).unwrap();
    let smooth = simulate_plan(
        &params,
        &plan,
        &SimulationSettings {
            smooth_jerk: true,
            ..SimulationSettings::default()
        },
    )
    .unwrap();
    assert_eq!(plain.status, SimulationStatus::Tracked);
    // Constant jerk: the flatness feed-forward is exact (snap 0), tracking to 0.1 mm.
    assert!(
        plain.metrics.payload_error_max_m < 1e-4,
        "{:?}",
        plain.metrics
    );
    assert_eq!(plain.samples, smooth.samples);
    // With jerk steps the smoothed feed-forward differs.
    let steps = JerkTrajectory::integrate(
        x0,
        (0..10)
            .map(|k| [if k % 2 == 0 { 1.0 } else { -1.0 }, 0.0, 0.0])
            .collect(),
        vec![0.1; 10],
    )
    .unwrap();
    let a = simulate_plan(&params, &steps, &SimulationSettings::default()).unwrap();
    let b = simulate_plan(
        &params,
        &steps,
        &SimulationSettings {
            smooth_jerk: true,
            ..SimulationSettings::default()
        },
    )
    .unwrap();
    assert_ne!(a.samples.last(), b.samples.last());
}

//! Closed-loop simulation of a payload trajectory on the full taut-cable model:
//! the geometric controller ([`crate::control`]) flies a [`JerkTrajectory`]
//! (a plan), the rotor thrusts are clamped to the rotors' limits, the cable's
//! tension is watched, and reproducible disturbances act on the plant.
//!
//! Each step of `h` seconds (default 1 ms): sample the reference at `t`, measure
//! the state (plus seeded Gaussian noise), compute the command, allocate it to
//! the four rotors and clamp them ([`RotorAllocation::saturate`]), evaluate the
//! tension with the applied thrust and the external force, then take one RK4
//! step of the plant ([`rk4_step_forced`]) with the input held. After each step
//! the state is put back on `S²` and `SO(3)` (RK4 does not keep `‖q‖ = 1`,
//! `q·q̇ = 0`, `RᵀR = I` exactly).
//!
//! The plant differs from the controller's model by the payload-mass scale; the
//! wind (constant) and the gust (a `1 − cos` pulse of a seeded horizontal
//! direction and start time) push the quadrotor. The run ends at the end of
//! the reference, or early:
//!
//! - `slack_cable`: the tension `T ≤ slack_tension_n` (default 1 mN: the taut
//!   model's tension reaching 0 means the cable no longer pulls; the simulation
//!   is not continued through it);
//! - `diverged`: the payload error exceeds `divergence_threshold_m` or the state
//!   stops being finite.
//!
//! A run that ends at the reference's end is `saturated` when some rotor was at
//! a limit during more than `saturation_tolerance` of the steps, else
//! `tracked`.

use polyfly_geometry::vec3;
use rand_core::{Rng, SeedableRng};
use rand_xorshift::XorShiftRng;

use crate::control::{geometric_control, ControlGains, FeedForward, RotorAllocation};
use crate::error::DynamicsError;
use crate::flatness::{flatness_map, FlatOutput};
use crate::integrator::JerkTrajectory;
use crate::model::{cable_tension_forced, rk4_step_forced, ExternalForce, FullInput, FullState};
use crate::params::RobotParams;
use crate::quasi_static::{attitude_from_thrust_axis, cable_direction, orthonormalized};

/// Reproducible disturbances of a simulation (all zero / unit by default).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disturbances {
    /// The plant's payload mass is `payload_mass_scale × m_L` (the controller
    /// keeps `m_L`); default 1.
    pub payload_mass_scale: f64,
    /// A constant force on the quadrotor (world frame), N; default 0.
    pub wind_force: [f64; 3],
    /// Peak of the gust force on the quadrotor, N; default 0 (no gust).
    pub gust_peak: f64,
    /// Length of the gust pulse `F(t) = G ½(1 − cos(2π (t − t₀)/D)) d` for
    /// `t ∈ [t₀, t₀ + D]`, s; default 1. The unit horizontal direction `d` and
    /// the start `t₀ ∈ [0, max(T − D, 0)]` are drawn from the seed.
    pub gust_duration_s: f64,
    /// Offset of the initial payload position from the reference (world
    /// frame), m; the rest of the initial state is the reference's. Default 0.
    pub initial_offset: [f64; 3],
    /// Standard deviation of the measurement noise, independent per step and
    /// component: the measured payload position (m), payload velocity (m/s) and
    /// cable direction (rad, a perturbation renormalised to unit length) each
    /// get `N(0, σ²)`; attitude and body rates are measured exactly. Default 0.
    pub noise_std: f64,
    /// Seed of the gust and the noise (XorShift); default 0.
    pub seed: u64,
}

impl Default for Disturbances {
    fn default() -> Self {
        Disturbances {
            payload_mass_scale: 1.0,
            wind_force: [0.0; 3],
            gust_peak: 0.0,
            gust_duration_s: 1.0,
            initial_offset: [0.0; 3],
            noise_std: 0.0,
            seed: 0,
        }
    }
}

/// The settings of a closed-loop simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSettings {
    /// RK4 step and control period `h`, s (default 0.001: 1 kHz).
    pub step_s: f64,
    /// Controller gains.
    pub gains: ControlGains,
    /// Disturbances.
    pub disturbances: Disturbances,
    /// A payload error above this ends the run as `diverged`, m (default 1).
    pub divergence_threshold_m: f64,
    /// A run with rotors at a limit for more than this share of the steps is
    /// `saturated` (default 0.01, i.e. 1 %).
    pub saturation_tolerance: f64,
    /// A cable tension at or below this ends the run as `slack_cable`, N
    /// (default 0.001).
    pub slack_tension_n: f64,
    /// Feed the controller the plan's jerk interpolated linearly between step
    /// centres, with its slope as the snap (default false: the plan's own
    /// piecewise-constant jerk, snap 0 inside a step).
    pub smooth_jerk: bool,
}

impl Default for SimulationSettings {
    fn default() -> Self {
        SimulationSettings {
            step_s: 1e-3,
            gains: ControlGains::default(),
            disturbances: Disturbances::default(),
            divergence_threshold_m: 1.0,
            saturation_tolerance: 0.01,
            slack_tension_n: 1e-3,
            smooth_jerk: false,
        }
    }
}

impl SimulationSettings {
    /// Checks every setting (finite, in range).
    pub fn validate(&self) -> Result<(), DynamicsError> {
        self.gains.validate()?;
        let d = &self.disturbances;
        let bad = |what: &str, value: f64, expected: &str| {
            Err(DynamicsError::InvalidSetting {
                what: what.into(),
                value,
                expected: expected.into(),
            })
        };
        if !(self.step_s.is_finite() && self.step_s > 0.0 && self.step_s <= 0.1) {
            return bad("simulation step", self.step_s, "must be in (0, 0.1] s");
        }
        if !(self.divergence_threshold_m.is_finite() && self.divergence_threshold_m > 0.0) {
            return bad(
                "divergence threshold",
                self.divergence_threshold_m,
                "must be finite and > 0 m",
            );
        }
        if !(self.saturation_tolerance.is_finite()
            && (0.0..=1.0).contains(&self.saturation_tolerance))
        {
            return bad(
                "saturation tolerance",
                self.saturation_tolerance,
                "must be in [0, 1]",
            );
        }
        if !(self.slack_tension_n.is_finite() && self.slack_tension_n >= 0.0) {
            return bad(
                "slack tension",
                self.slack_tension_n,
                "must be finite and >= 0 N",
            );
        }
        if !(d.payload_mass_scale.is_finite() && d.payload_mass_scale > 0.0) {
            return bad(
                "payload-mass scale",
                d.payload_mass_scale,
                "must be finite and > 0",
            );
        }
        for (k, w) in d.wind_force.iter().enumerate() {
            if !w.is_finite() {
                return bad(
                    &format!("wind force component {k}"),
                    *w,
                    "must be finite (N)",
                );
            }
        }
        for (k, w) in d.initial_offset.iter().enumerate() {
            if !w.is_finite() {
                return bad(
                    &format!("initial offset component {k}"),
                    *w,
                    "must be finite (m)",
                );
            }
        }
        if !(d.gust_peak.is_finite() && d.gust_peak >= 0.0) {
            return bad("gust peak", d.gust_peak, "must be finite and >= 0 N");
        }
        if !(d.gust_duration_s.is_finite() && d.gust_duration_s > 0.0) {
            return bad(
                "gust duration",
                d.gust_duration_s,
                "must be finite and > 0 s",
            );
        }
        if !(d.noise_std.is_finite() && d.noise_std >= 0.0) {
            return bad(
                "noise standard deviation",
                d.noise_std,
                "must be finite and >= 0",
            );
        }
        Ok(())
    }
}

/// How a simulation ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SimulationStatus {
    /// Flown to the end with the rotors within their limits (but for at most
    /// the saturation tolerance).
    Tracked,
    /// The cable tension went to 0 (at or below the slack threshold): the run
    /// stopped there.
    SlackCable,
    /// The payload error exceeded the threshold (or the state stopped being finite).
    Diverged,
    /// Flown to the end, but a rotor was at a limit for more than the tolerance.
    Saturated,
}

impl SimulationStatus {
    /// `tracked`, `slack_cable`, `diverged` or `saturated`.
    pub fn as_str(self) -> &'static str {
        match self {
            SimulationStatus::Tracked => "tracked",
            SimulationStatus::SlackCable => "slack_cable",
            SimulationStatus::Diverged => "diverged",
            SimulationStatus::Saturated => "saturated",
        }
    }
}

/// One recorded instant of a simulation (world frame unless said otherwise).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSample {
    /// Time, s.
    pub t: f64,
    /// The plant's (true) state.
    pub state: FullState<f64>,
    /// The reference payload position, m.
    pub reference_payload: [f64; 3],
    /// The flown quadrotor position `x_L − L q`, m.
    pub quad_position: [f64; 3],
    /// The reference quadrotor position `x_Ld − L q_d` (flatness map), m.
    pub reference_quad: [f64; 3],
    /// The cable tension with the applied input, N.
    pub tension: f64,
    /// The applied rotor thrusts (after the limits), N.
    pub rotor_thrusts: [f64; 4],
    /// Whether a rotor was at a limit.
    pub saturated: bool,
    /// The external force on the quadrotor (wind + gust), N.
    pub disturbance_force: [f64; 3],
}

impl SimulationSample {
    /// The payload tracking error `x_L − x_Ld`, m.
    pub fn payload_error(&self) -> [f64; 3] {
        vec3::sub(&self.state.payload_position, &self.reference_payload)
    }

    /// The quadrotor tracking error `x_Q − x_Qd`, m.
    pub fn quad_error(&self) -> [f64; 3] {
        vec3::sub(&self.quad_position, &self.reference_quad)
    }
}

/// Summary numbers of a simulation (over the recorded samples, one per step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackingMetrics {
    /// Mean of `‖x_L − x_Ld‖`, m.
    pub payload_error_mean_m: f64,
    /// Largest `‖x_L − x_Ld‖`, m.
    pub payload_error_max_m: f64,
    /// Mean of `|x_L − x_Ld|` per world axis (x, y, z), m.
    pub payload_error_axis_mean_m: [f64; 3],
    /// Mean of `‖x_Q − x_Qd‖`, m.
    pub quad_error_mean_m: f64,
    /// Largest `‖x_Q − x_Qd‖`, m.
    pub quad_error_max_m: f64,
    /// Mean of `|x_Q − x_Qd|` per world axis, m.
    pub quad_error_axis_mean_m: [f64; 3],
    /// Smallest cable tension, N.
    pub min_cable_tension_n: f64,
    /// Share of the steps with some rotor at a limit, in [0, 1].
    pub saturated_fraction: f64,
    /// Largest applied rotor thrust, N.
    pub max_rotor_thrust_n: f64,
    /// Smallest applied rotor thrust, N.
    pub min_rotor_thrust_n: f64,
}

impl TrackingMetrics {
    /// The metrics of a run's samples (zeros and infinities for none).
    pub fn of(samples: &[SimulationSample]) -> Self {
        let n = samples.len().max(1) as f64;
        let mut m = TrackingMetrics {
            payload_error_mean_m: 0.0,
            payload_error_max_m: 0.0,
            payload_error_axis_mean_m: [0.0; 3],
            quad_error_mean_m: 0.0,
            quad_error_max_m: 0.0,
            quad_error_axis_mean_m: [0.0; 3],
            min_cable_tension_n: f64::INFINITY,
            saturated_fraction: 0.0,
            max_rotor_thrust_n: f64::NEG_INFINITY,
            min_rotor_thrust_n: f64::INFINITY,
        };
        for s in samples {
            let ep = s.payload_error();
            let eq = s.quad_error();
            let (np, nq) = (vec3::norm(&ep), vec3::norm(&eq));
            m.payload_error_mean_m += np / n;
            m.quad_error_mean_m += nq / n;
            m.payload_error_max_m = m.payload_error_max_m.max(np);
            m.quad_error_max_m = m.quad_error_max_m.max(nq);
            for k in 0..3 {
                m.payload_error_axis_mean_m[k] += ep[k].abs() / n;
                m.quad_error_axis_mean_m[k] += eq[k].abs() / n;
            }
            m.min_cable_tension_n = m.min_cable_tension_n.min(s.tension);
            if s.saturated {
                m.saturated_fraction += 1.0 / n;
            }
            for f in s.rotor_thrusts {
                m.max_rotor_thrust_n = m.max_rotor_thrust_n.max(f);
                m.min_rotor_thrust_n = m.min_rotor_thrust_n.min(f);
            }
        }
        m
    }
}

/// The outcome of a simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationResult {
    /// How it ended.
    pub status: SimulationStatus,
    /// Duration of the reference, s.
    pub reference_duration_s: f64,
    /// Time flown (the reference's duration unless the run ended early), s.
    pub flown_s: f64,
    /// One sample per step, from `t = 0` to the end of the run.
    pub samples: Vec<SimulationSample>,
    /// The summary numbers.
    pub metrics: TrackingMetrics,
    /// When the cable went slack: `(time s, tension N)`.
    pub slack: Option<(f64, f64)>,
    /// The gust's start `t₀` (s) and unit direction, when there was one.
    pub gust: Option<(f64, [f64; 3])>,
}

/// The reference at time `t`: the plan's flat output (yaw 0, snap 0 inside a
/// step) and the feed-forward of its flatness map.
fn reference_at(
    params: &RobotParams,
    plan: &JerkTrajectory,
    t: f64,
    smooth_jerk: bool,
) -> Result<(FlatOutput, FeedForward, [f64; 3]), DynamicsError> {
    let t = t.clamp(0.0, plan.duration());
    let (state, jerk) = plan.sample(t)?;
    let mut flat = FlatOutput::from_plan_sample(&state, &jerk, 0.0);
    if smooth_jerk {
        let (j, snap) = interpolated_jerk(plan, t);
        flat.jerk = j;
        flat.snap = snap;
    }
    let map = flatness_map(params, &flat).ok();
    let q_qs = cable_direction(&flat.acceleration, params.gravity);
    let q_fallback = if q_qs.iter().all(|v| v.is_finite()) {
        q_qs
    } else {
        [0.0, 0.0, -1.0]
    };
    let ff = FeedForward::new(map.as_ref(), q_fallback);
    let quad = match &map {
        Some(s) => s.quad_position,
        None => vec3::sub(
            &flat.position,
            &vec3::scale(&q_fallback, params.cable_length),
        ),
    };
    Ok((flat, ff, quad))
}

/// The plan's jerk interpolated linearly between the centres of its steps (held
/// before the first centre and after the last), and its slope, the snap:
/// `(j(t), s(t))`, m/s³ and m/s⁴.
fn interpolated_jerk(plan: &JerkTrajectory, t: f64) -> ([f64; 3], [f64; 3]) {
    let steps = plan.steps();
    let jerks = plan.jerks();
    let n = steps.len();
    let centre = |i: usize| plan.knot_time(i).unwrap_or(0.0) + 0.5 * steps[i];
    // The last step whose centre is ≤ t.
    let i = match (0..n).rev().find(|&i| centre(i) <= t) {
        Some(i) => i,
        None => return (jerks[0], [0.0; 3]),
    };
    if i + 1 >= n {
        return (jerks[n - 1], [0.0; 3]);
    }
    let (c0, c1) = (centre(i), centre(i + 1));
    let w = ((t - c0) / (c1 - c0)).clamp(0.0, 1.0);
    let snap: [f64; 3] = std::array::from_fn(|k| (jerks[i + 1][k] - jerks[i][k]) / (c1 - c0));
    let jerk: [f64; 3] = std::array::from_fn(|k| jerks[i][k] + w * (jerks[i + 1][k] - jerks[i][k]));
    (jerk, snap)
}

/// A standard normal sample (Box–Muller on two uniforms in (0, 1]).
fn gaussian(rng: &mut XorShiftRng) -> f64 {
    let uniform =
        |rng: &mut XorShiftRng| ((rng.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64;
    let (u1, u2) = (uniform(rng), uniform(rng));
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// Puts a state back on `S² × SO(3)`: `q` unit, `q̇ ⊥ q`, `R` orthonormal.
fn project(x: &mut FullState<f64>) {
    let q = vec3::normalize(&x.cable_direction);
    x.cable_direction = q;
    x.cable_direction_rate = vec3::sub(
        &x.cable_direction_rate,
        &vec3::scale(&q, vec3::dot(&q, &x.cable_direction_rate)),
    );
    x.attitude = orthonormalized(&x.attitude);
}

/// Flies `plan` with the geometric controller on the full model (module docs).
/// `params` is the controller's model and, with the payload-mass scale, the
/// plant. Errors on invalid parameters or settings; the outcome of the flight
/// (slack, divergence, saturation) is in the result, not an error.
pub fn simulate_plan(
    params: &RobotParams,
    plan: &JerkTrajectory,
    settings: &SimulationSettings,
) -> Result<SimulationResult, DynamicsError> {
    params.validate()?;
    settings.validate()?;
    let d = &settings.disturbances;
    let mut plant = *params;
    plant.payload_mass *= d.payload_mass_scale;
    plant.validate()?;
    let alloc = RotorAllocation::new(params);
    let duration = plan.duration();
    let h = settings.step_s;
    let mut rng = XorShiftRng::seed_from_u64(d.seed);
    // The gust: direction and start drawn first, so that they do not depend on the noise.
    let gust = if d.gust_peak > 0.0 {
        let angle =
            2.0 * std::f64::consts::PI * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64);
        let start = (duration - d.gust_duration_s).max(0.0)
            * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64);
        Some((start, [angle.cos(), angle.sin(), 0.0]))
    } else {
        None
    };
    let external = |t: f64| -> ExternalForce<f64> {
        let mut f = d.wind_force;
        if let Some((t0, dir)) = gust {
            let s = (t - t0) / d.gust_duration_s;
            if (0.0..=1.0).contains(&s) {
                let mag = d.gust_peak * 0.5 * (1.0 - (2.0 * std::f64::consts::PI * s).cos());
                f = vec3::add(&f, &vec3::scale(&dir, mag));
            }
        }
        ExternalForce {
            quad: f,
            payload: [0.0; 3],
        }
    };

    // The initial state: the reference's, with the payload offset.
    let (flat0, ff0, _) = reference_at(params, plan, 0.0, settings.smooth_jerk)?;
    let q0 = ff0.cable_direction;
    let map0 = flatness_map(params, &flat0).ok();
    let mut x = FullState {
        payload_position: vec3::add(&flat0.position, &d.initial_offset),
        payload_velocity: flat0.velocity,
        cable_direction: q0,
        cable_direction_rate: ff0.cable_direction_rate,
        attitude: map0
            .map(|s| s.attitude)
            .unwrap_or_else(|| attitude_from_thrust_axis(&vec3::neg(&q0), 0.0)),
        body_rates: ff0.body_rates,
    };
    if !x.is_finite() {
        return Err(DynamicsError::NonFinite {
            what: "initial state of the simulation".into(),
        });
    }

    let steps = (duration / h).ceil().max(1.0) as usize;
    let mut samples = Vec::with_capacity(steps + 1);
    let mut status = None;
    let mut slack = None;
    let mut i = 0usize;
    loop {
        let t = (i as f64 * h).min(duration);
        let (flat, ff, ref_quad) = reference_at(params, plan, t, settings.smooth_jerk)?;
        let mut measured = x;
        if d.noise_std > 0.0 {
            let s = d.noise_std;
            for k in 0..3 {
                measured.payload_position[k] += s * gaussian(&mut rng);
                measured.payload_velocity[k] += s * gaussian(&mut rng);
            }
            let noisy_q: [f64; 3] =
                std::array::from_fn(|k| measured.cable_direction[k] + s * gaussian(&mut rng));
            measured.cable_direction = vec3::normalize(&noisy_q);
        }
        let cmd = geometric_control(params, &settings.gains, &measured, &flat, &ff);
        let input = alloc.saturate(cmd.thrust, &cmd.moments);
        let ext = external(t);
        let tension = cable_tension_forced(&plant, &x, input.thrust, &ext);
        samples.push(SimulationSample {
            t,
            state: x,
            reference_payload: flat.position,
            quad_position: x.quad_position(params),
            reference_quad: ref_quad,
            tension,
            rotor_thrusts: input.rotor_thrusts,
            saturated: input.saturated,
            disturbance_force: ext.quad,
        });
        let error = vec3::norm(&vec3::sub(&x.payload_position, &flat.position));
        if !(tension > settings.slack_tension_n) {
            slack = Some((t, tension));
            status = Some(SimulationStatus::SlackCable);
            break;
        }
        if !(error <= settings.divergence_threshold_m) {
            status = Some(SimulationStatus::Diverged);
            break;
        }
        if i >= steps || t >= duration {
            break;
        }
        let step = h.min(duration - t);
        let u = FullInput {
            thrust: input.thrust,
            moments: input.moments,
        };
        x = rk4_step_forced(&plant, &x, t, step, &|_| u, &external);
        project(&mut x);
        i += 1;
        if !x.is_finite() {
            status = Some(SimulationStatus::Diverged);
            break;
        }
    }
    let metrics = TrackingMetrics::of(&samples);
    let status = status.unwrap_or(
        if metrics.saturated_fraction > settings.saturation_tolerance {
            SimulationStatus::Saturated
        } else {
            SimulationStatus::Tracked
        },
    );
    Ok(SimulationResult {
        status,
        reference_duration_s: duration,
        flown_s: samples.last().map(|s| s.t).unwrap_or(0.0),
        samples,
        metrics,
        slack,
        gust,
    })
}

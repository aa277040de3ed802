//! `polyfly simulate TRAJECTORY.json`: fly a saved plan in closed loop on the full
//! quadrotor–cable–payload model (`polyfly_dynamics::simulate_plan`), report the
//! tracking, the cable tension, the rotor saturation and the executed clearance (the
//! exact signed distance of the three true bodies, posed from the simulated state, to
//! every obstacle), and with `--out` write the flown trajectory and the plots.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use polyfly_dynamics::{
    executed_clearance, simulate_plan, Disturbances, ExecutedClearance, JerkTrajectory,
    RobotParams, SimulationResult, SimulationSettings,
};
use polyfly_geometry::vec3;
use polyfly_planner::plan::quaternion_wxyz;
use polyfly_viz::{Trajectory, VizInput};
use serde_json::{json, Value};

use super::{SimulateArgs, EXIT_INVALID, EXIT_NOT_SOLVED, EXIT_OK, EXIT_OTHER};

/// `flown.json` keeps one sample per this many steps (10 ms at 1 kHz) and the last.
const JSON_EVERY: usize = 10;

/// File name of the flown trajectory, every simulation step.
pub(super) const FLOWN_CSV: &str = "flown.csv";
/// File name of the summary and the flown trajectory (down-sampled).
pub(super) const FLOWN_JSON: &str = "flown.json";
/// File name of the 3-D viewer with the flown path beside the plan.
pub(super) const FLOWN_VIEW: &str = "flown_view.html";

/// Exit 0 when tracked, 3 when the flight ended slack, diverged or saturated (the
/// outputs are still written), 4 for a bad file or flag, 1 for an I/O error.
pub(super) fn run(args: &SimulateArgs) -> i32 {
    let settings = match settings_of(args) {
        Ok(s) => s,
        Err(message) => {
            eprintln!("error: {message}");
            return EXIT_INVALID;
        }
    };
    let input = match VizInput::from_trajectory_file(&args.trajectory, args.scene.as_deref())
        .and_then(|i| i.validate().map(|_| i))
    {
        Ok(i) => i,
        Err(e) => {
            eprintln!("error: {}: {e}", args.trajectory.display());
            return EXIT_INVALID;
        }
    };
    let plan = match jerk_trajectory(&input.trajectory) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {}: {e}", args.trajectory.display());
            return EXIT_INVALID;
        }
    };
    let params = input.robot;
    let result = match simulate_plan(&params, &plan, &settings) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {}: {e}", args.trajectory.display());
            return EXIT_INVALID;
        }
    };
    let mut obstacles = Vec::with_capacity(input.obstacles.len());
    for o in &input.obstacles {
        match o.polytope() {
            Ok(p) => obstacles.push((o.name.clone(), p)),
            Err(e) => {
                eprintln!("error: {}: {e}", args.trajectory.display());
                return EXIT_INVALID;
            }
        }
    }
    let clearance = executed_clearance(&params, &result, &obstacles);
    let summary = summary_json(args, &input.trajectory, &settings, &result, &clearance);
    let mut written = Vec::new();
    if let Some(dir) = &args.out {
        match write_outputs(dir, &params, &input, &result, &summary) {
            Ok(files) => written = files,
            Err(e) => {
                eprintln!("error: writing the outputs: {e}");
                return EXIT_OTHER;
            }
        }
    }
    if args.json {
        say!("{summary}");
    } else {
        print_summary(&input.trajectory, &result, &clearance, &written);
    }
    if result.status == polyfly_dynamics::SimulationStatus::Tracked {
        EXIT_OK
    } else {
        EXIT_NOT_SOLVED
    }
}

/// A vector flag `X,Y,Z` (three finite numbers).
fn parse_vec3(flag: &str, text: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let bad = || format!("--{flag} {text}: expected three finite numbers X,Y,Z");
    if parts.len() != 3 {
        return Err(bad());
    }
    let mut v = [0.0; 3];
    for (k, p) in parts.iter().enumerate() {
        v[k] = p.parse::<f64>().map_err(|_| bad())?;
        if !v[k].is_finite() {
            return Err(bad());
        }
    }
    Ok(v)
}

/// The simulation settings of the flags, or a message naming the bad flag.
fn settings_of(args: &SimulateArgs) -> Result<SimulationSettings, String> {
    let positive = |flag: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(format!("--{flag} {v}: must be a finite number > 0"))
        }
    };
    let non_negative = |flag: &str, v: f64| {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(format!("--{flag} {v}: must be a finite number >= 0"))
        }
    };
    let step = positive("step", args.step)?;
    if step > 0.01 {
        return Err(format!(
            "--step {step}: at most 0.01 s (the attitude loop needs a fast control rate)"
        ));
    }
    let disturbances = Disturbances {
        payload_mass_scale: positive("payload-mass-scale", args.payload_mass_scale)?,
        wind_force: match &args.wind {
            Some(w) => parse_vec3("wind", w)?,
            None => [0.0; 3],
        },
        gust_peak: non_negative("gust", args.gust)?,
        initial_offset: match &args.offset {
            Some(o) => parse_vec3("offset", o)?,
            None => [0.0; 3],
        },
        noise_std: non_negative("noise", args.noise)?,
        seed: args.seed,
        ..Disturbances::default()
    };
    let settings = SimulationSettings {
        step_s: step,
        disturbances,
        smooth_jerk: args.smooth_jerk,
        ..SimulationSettings::default()
    };
    settings.validate().map_err(|e| e.to_string())?;
    Ok(settings)
}

/// The plan as a piecewise-constant-jerk trajectory (knots `[p, v, a]`, jerks, steps).
fn jerk_trajectory(t: &Trajectory) -> Result<JerkTrajectory, polyfly_dynamics::DynamicsError> {
    let knots = (0..=t.intervals()).map(|k| t.knot_state(k)).collect();
    JerkTrajectory::new(knots, t.jerk.clone(), t.dt.clone())
}

/// A finite number, or `null` (JSON has no infinities).
/// The `--json` object (also the `summary` of `flown.json`).
fn summary_json(
    args: &SimulateArgs,
    traj: &Trajectory,
    settings: &SimulationSettings,
    r: &SimulationResult,
    c: &ExecutedClearance,
) -> Value {
    let d = &settings.disturbances;
    let mut out =
        polyfly::benchmark::flight_json(r.status.as_str(), r.flown_s, &r.metrics, c.min_m);
    let more = json!({
        "trajectory": args.trajectory.display().to_string(),
        "scene": traj.scene,
        "model": traj.model,
        "duration_s": r.reference_duration_s,
        "executed_clearance_part": if c.min_m.is_finite() { json!(c.part) } else { Value::Null },
        "executed_clearance_obstacle": if c.min_m.is_finite() { json!(c.obstacle) } else { Value::Null },
        "executed_clearance_time_s": if c.min_m.is_finite() { json!(c.time_s) } else { Value::Null },
        "slack_time_s": r.slack.map(|(t, _)| json!(t)).unwrap_or(Value::Null),
        "step_s": settings.step_s,
        "payload_mass_scale": d.payload_mass_scale,
        "wind_n": d.wind_force,
        "gust_n": d.gust_peak,
        "gust_start_s": r.gust.map(|(t, _)| json!(t)).unwrap_or(Value::Null),
        "noise": d.noise_std,
        "offset_m": d.initial_offset,
        "seed": d.seed,
        "smooth_jerk": settings.smooth_jerk,
    });
    if let Value::Object(more) = more {
        out.extend(more);
    }
    Value::Object(out)
}

/// The header of `flown.csv`, `t` first.
const CSV_HEADER: [&str; 33] = [
    "t",
    "x",
    "y",
    "z",
    "vx",
    "vy",
    "vz",
    "ref_x",
    "ref_y",
    "ref_z",
    "quad_x",
    "quad_y",
    "quad_z",
    "ref_quad_x",
    "ref_quad_y",
    "ref_quad_z",
    "cable_x",
    "cable_y",
    "cable_z",
    "quad_qw",
    "quad_qx",
    "quad_qy",
    "quad_qz",
    "tension",
    "rotor_1",
    "rotor_2",
    "rotor_3",
    "rotor_4",
    "saturated",
    "wind_x",
    "wind_y",
    "wind_z",
    "payload_error",
];

/// Writes `flown.csv`, `flown.json` and the SVG plots into `dir` (created if missing).
fn write_outputs(
    dir: &Path,
    params: &RobotParams,
    input: &VizInput,
    r: &SimulationResult,
    summary: &Value,
) -> Result<Vec<PathBuf>, String> {
    let io = |p: &Path| {
        let p = p.to_path_buf();
        move |e: std::io::Error| format!("{}: {e}", p.display())
    };
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let mut files = Vec::new();

    let csv_path = dir.join(FLOWN_CSV);
    let mut csv = String::with_capacity(r.samples.len() * 300);
    csv.push_str(&CSV_HEADER.join(","));
    csv.push('\n');
    for s in &r.samples {
        let x = &s.state;
        let qw = quaternion_wxyz(&x.attitude);
        let err = vec3::norm(&s.payload_error());
        let mut row: Vec<f64> = vec![s.t];
        row.extend(x.payload_position);
        row.extend(x.payload_velocity);
        row.extend(s.reference_payload);
        row.extend(s.quad_position);
        row.extend(s.reference_quad);
        row.extend(x.cable_direction);
        row.extend(qw);
        row.push(s.tension);
        row.extend(s.rotor_thrusts);
        row.push(if s.saturated { 1.0 } else { 0.0 });
        row.extend(s.disturbance_force);
        row.push(err);
        let line: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        csv.push_str(&line.join(","));
        csv.push('\n');
    }
    std::fs::write(&csv_path, csv).map_err(io(&csv_path))?;
    files.push(csv_path);

    let json_path = dir.join(FLOWN_JSON);
    let n = r.samples.len();
    let keep: Vec<usize> = (0..n)
        .step_by(JSON_EVERY)
        .chain((n > 0 && (n - 1) % JSON_EVERY != 0).then_some(n - 1))
        .collect();
    let pick = |f: &dyn Fn(&polyfly_dynamics::SimulationSample) -> Value| -> Vec<Value> {
        keep.iter().map(|&i| f(&r.samples[i])).collect()
    };
    let flown = json!({
        "summary": summary,
        "t": pick(&|s| json!(s.t)),
        "payload_position": pick(&|s| json!(s.state.payload_position)),
        "payload_velocity": pick(&|s| json!(s.state.payload_velocity)),
        "reference_payload_position": pick(&|s| json!(s.reference_payload)),
        "quad_position": pick(&|s| json!(s.quad_position)),
        "reference_quad_position": pick(&|s| json!(s.reference_quad)),
        "cable_direction": pick(&|s| json!(s.state.cable_direction)),
        "quad_attitude_wxyz": pick(&|s| json!(quaternion_wxyz(&s.state.attitude))),
        "tension_n": pick(&|s| json!(s.tension)),
        "rotor_thrusts_n": pick(&|s| json!(s.rotor_thrusts)),
        "saturated": pick(&|s| json!(s.saturated)),
    });
    let mut f = std::fs::File::create(&json_path).map_err(io(&json_path))?;
    writeln!(f, "{flown}").map_err(io(&json_path))?;
    files.push(json_path);

    for (name, svg) in super::simulate_plots::all(params, input, r)? {
        let path = dir.join(name);
        std::fs::write(&path, svg).map_err(io(&path))?;
        files.push(path);
    }

    // The 3-D viewer of the plan with the flown path beside it (the samples of
    // flown.json).
    let flown_path = polyfly_viz::FlownPath {
        t: keep.iter().map(|&i| r.samples[i].t).collect(),
        payload_position: keep
            .iter()
            .map(|&i| r.samples[i].state.payload_position)
            .collect(),
        quad_position: keep.iter().map(|&i| r.samples[i].quad_position).collect(),
    };
    if !keep.is_empty() {
        let viewer = input.clone().with_flown(flown_path);
        let page = polyfly_viz::html::viewer_page(&viewer).map_err(|e| e.to_string())?;
        let path = dir.join(FLOWN_VIEW);
        std::fs::write(&path, page).map_err(io(&path))?;
        files.push(path);
    }
    Ok(files)
}

fn print_summary(
    traj: &Trajectory,
    r: &SimulationResult,
    c: &ExecutedClearance,
    files: &[PathBuf],
) {
    let m = &r.metrics;
    say!(
        "{} · model {} · simulate: {}{}",
        traj.scene,
        traj.model,
        r.status.as_str(),
        match r.slack {
            Some((t, tension)) => format!(" at t = {t:.3} s (tension {tension:.3} N)"),
            None if r.flown_s < r.reference_duration_s => format!(" at t = {:.3} s", r.flown_s),
            None => String::new(),
        }
    );
    say!(
        "  flown         {:.3} of {:.3} s",
        r.flown_s,
        r.reference_duration_s
    );
    let cm = |v: f64| v * 100.0;
    say!(
        "  payload error mean {:.2} cm (x {:.2}, y {:.2}, z {:.2}), max {:.2} cm",
        cm(m.payload_error_mean_m),
        cm(m.payload_error_axis_mean_m[0]),
        cm(m.payload_error_axis_mean_m[1]),
        cm(m.payload_error_axis_mean_m[2]),
        cm(m.payload_error_max_m)
    );
    say!(
        "  quad error    mean {:.2} cm (x {:.2}, y {:.2}, z {:.2}), max {:.2} cm",
        cm(m.quad_error_mean_m),
        cm(m.quad_error_axis_mean_m[0]),
        cm(m.quad_error_axis_mean_m[1]),
        cm(m.quad_error_axis_mean_m[2]),
        cm(m.quad_error_max_m)
    );
    say!("  cable         min tension {:.3} N", m.min_cable_tension_n);
    say!(
        "  rotors        {:.2} .. {:.2} N, at a limit {:.2} % of the time",
        m.min_rotor_thrust_n,
        m.max_rotor_thrust_n,
        100.0 * m.saturated_fraction
    );
    if c.min_m.is_finite() {
        say!(
            "  clearance     executed {:.4} m ({} to `{}` at t = {:.3} s){}",
            c.min_m,
            c.part,
            c.obstacle,
            c.time_s,
            if c.failures > 0 {
                format!(", {} distance solves failed", c.failures)
            } else {
                String::new()
            }
        );
    } else {
        say!("  clearance     no obstacles");
    }
    if !files.is_empty() {
        let names: Vec<String> = files
            .iter()
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect();
        say!("  outputs       {}", names.join(", "));
    }
}

//! Reading and validating scene files.

use std::path::Path;

use super::checker::{Checker, R};
use super::locate::{line_of, Locator, SceneSource};
use super::raw::{RawObstacle, RawScene};
use super::{
    Goal, GuessMethod, GuessSettings, Limits, Obstacle, PlannerSettings, Robot, Safety, Scene,
    SceneError, VelocityInit, SCENE_FORMAT,
};

/// Reads and validates a scene file (`.json` as JSON, anything else as TOML).
pub fn load_scene(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io {
        file: path.to_path_buf(),
        source,
    })?;
    parse_scene(&text, path, SceneSource::from_path(path))
}

/// Parses and validates a scene text; `file` names it in errors and gives the
/// default scene name (its stem).
pub fn parse_scene(text: &str, file: &Path, source: SceneSource) -> Result<Scene, SceneError> {
    let locator = Locator::new(text, source);
    let raw: RawScene = match source {
        SceneSource::Toml => toml::from_str(text).map_err(|e| {
            let (line, key) = match e.span() {
                Some(span) => (Some(line_of(text, span.start)), locator.key_at(span.start)),
                None => (None, None),
            };
            SceneError::Syntax {
                file: file.to_path_buf(),
                line,
                key,
                message: e.message().trim().to_string(),
            }
        })?,
        SceneSource::Json => serde_json::from_str(text).map_err(|e| SceneError::Syntax {
            file: file.to_path_buf(),
            line: (e.line() > 0).then_some(e.line()),
            key: None,
            message: e.to_string(),
        })?,
    };
    let checker = Checker {
        file: file.to_path_buf(),
        locator,
    };
    let scene = checker.build(raw)?;
    super::checks::check_geometry(&scene, &checker)?;
    super::checks::check_size(&scene, &checker)?;
    Ok(scene)
}

impl Checker<'_> {
    fn build(&self, raw: RawScene) -> R<Scene> {
        match raw.format.as_deref() {
            Some(SCENE_FORMAT) => {}
            Some(other) => {
                return Err(self.invalid(
                    "format",
                    format!("must be \"{SCENE_FORMAT}\", got \"{other}\""),
                ))
            }
            None => return Err(self.invalid("format", format!("is required (\"{SCENE_FORMAT}\")"))),
        }
        let name = raw.name.unwrap_or_else(|| {
            self.file
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "scene".to_string())
        });
        let description = raw.description.unwrap_or_default();

        let start = self.required("start", raw.start)?;
        let start = self.vec3(
            "start.position",
            &self.required("start.position", start.position)?,
        )?;
        let goal = self.required("goal", raw.goal)?;
        let goal = Goal {
            position: self.vec3(
                "goal.position",
                &self.required("goal.position", goal.position)?,
            )?,
            tolerance: match goal.tolerance {
                Some(t) => self.non_negative("goal.tolerance", t)?,
                None => 0.05,
            },
        };

        let limits = self.required("limits", raw.limits)?;
        let d = Limits::default();
        let limits = Limits {
            position_min: self.vec3(
                "limits.position_min",
                &self.required("limits.position_min", limits.position_min)?,
            )?,
            position_max: self.vec3(
                "limits.position_max",
                &self.required("limits.position_max", limits.position_max)?,
            )?,
            velocity: self.scalar_or_vector("limits.velocity", limits.velocity, d.velocity[0])?,
            acceleration: self.scalar_or_vector(
                "limits.acceleration",
                limits.acceleration,
                d.acceleration[0],
            )?,
            jerk: self.scalar_or_vector("limits.jerk", limits.jerk, d.jerk[0])?,
        };
        for axis in 0..3 {
            if limits.position_min[axis] >= limits.position_max[axis] {
                return Err(self.invalid(
                    "limits.position_max",
                    format!(
                        "position_min < position_max must hold on every axis; axis {} has {} >= {}",
                        ["x", "y", "z"][axis],
                        limits.position_min[axis],
                        limits.position_max[axis]
                    ),
                ));
            }
        }
        for (key, p) in [("start.position", start), ("goal.position", goal.position)] {
            for axis in 0..3 {
                if p[axis] < limits.position_min[axis] || p[axis] > limits.position_max[axis] {
                    return Err(self.invalid(
                        key,
                        format!(
                            "lies outside the position limits on axis {}: {} not in [{}, {}]",
                            ["x", "y", "z"][axis],
                            p[axis],
                            limits.position_min[axis],
                            limits.position_max[axis]
                        ),
                    ));
                }
            }
        }

        let robot = self.build_robot(raw.robot)?;
        let (planner, guess) = self.build_planner(raw.planner)?;

        let mut obstacles = Vec::with_capacity(raw.obstacle.len());
        for (k, o) in raw.obstacle.into_iter().enumerate() {
            obstacles.push(self.build_obstacle(k, o)?);
        }

        Ok(Scene {
            name,
            description,
            start,
            start_motion: [0.0; 6],
            goal,
            limits,
            robot,
            planner,
            guess,
            obstacles,
        })
    }

    fn build_robot(&self, raw: Option<super::raw::RawRobot>) -> R<Robot> {
        let d = Robot::default();
        let Some(r) = raw else { return Ok(d) };
        Ok(Robot {
            quad_mass: r
                .quad_mass
                .map_or(Ok(d.quad_mass), |x| self.positive("robot.quad_mass", x))?,
            payload_mass: r.payload_mass.map_or(Ok(d.payload_mass), |x| {
                self.positive("robot.payload_mass", x)
            })?,
            cable_length: r.cable_length.map_or(Ok(d.cable_length), |x| {
                self.positive("robot.cable_length", x)
            })?,
            quad_half_extents: r.quad_half_extents.map_or(Ok(d.quad_half_extents), |v| {
                self.positive_vec3("robot.quad_half_extents", &v)
            })?,
            payload_half_extents: r
                .payload_half_extents
                .map_or(Ok(d.payload_half_extents), |v| {
                    self.positive_vec3("robot.payload_half_extents", &v)
                })?,
            cable_half_width: r.cable_half_width.map_or(Ok(d.cable_half_width), |x| {
                self.positive("robot.cable_half_width", x)
            })?,
        })
    }

    fn build_planner(
        &self,
        raw: Option<super::raw::RawPlanner>,
    ) -> R<(PlannerSettings, GuessSettings)> {
        let d = PlannerSettings::default();
        let dg = GuessSettings::default();
        let Some(p) = raw else { return Ok((d, dg)) };
        let opt = |key: &str, v: Option<f64>, default: f64, positive: bool| -> R<f64> {
            match v {
                None => Ok(default),
                Some(x) if positive => self.positive(key, x),
                Some(x) => self.non_negative(key, x),
            }
        };
        let knots = match p.knots {
            None => d.knots,
            Some(n) if n >= 2 => n as usize,
            Some(n) => {
                return Err(self.invalid(
                    "planner.knots",
                    format!("must be a positive integer >= 2, got {n}"),
                ))
            }
        };
        let planner = PlannerSettings {
            knots,
            time_weight: opt("planner.time_weight", p.time_weight, d.time_weight, false)?,
            input_smoothness_weight: opt(
                "planner.input_smoothness_weight",
                p.input_smoothness_weight,
                d.input_smoothness_weight,
                false,
            )?,
            guess_weight: opt(
                "planner.guess_weight",
                p.guess_weight,
                d.guess_weight,
                false,
            )?,
            dt_change_weight: opt(
                "planner.dt_change_weight",
                p.dt_change_weight,
                d.dt_change_weight,
                false,
            )?,
            dt_max_change: opt(
                "planner.dt_max_change",
                p.dt_max_change,
                d.dt_max_change,
                false,
            )?,
            margin: opt("planner.margin", p.margin, d.margin, false)?,
            dt_min: opt("planner.dt_min", p.dt_min, d.dt_min, true)?,
            dt_max: opt("planner.dt_max", p.dt_max, d.dt_max, true)?,
            safety: match p.safety.as_deref() {
                None => d.safety,
                Some(v) => Safety::parse(v).ok_or_else(|| {
                    self.invalid(
                        "planner.safety",
                        format!("must be \"continuous\" or \"knots\", got \"{v}\""),
                    )
                })?,
            },
        };
        if planner.dt_min >= planner.dt_max {
            return Err(self.invalid(
                "planner.dt_max",
                format!(
                    "dt_min < dt_max must hold, got dt_min = {} and dt_max = {}",
                    planner.dt_min, planner.dt_max
                ),
            ));
        }

        let guess = match p.guess {
            None => dg,
            Some(g) => {
                let method = match g.method.as_deref() {
                    None | Some("astar") => GuessMethod::AStar,
                    Some("waypoints") => GuessMethod::Waypoints,
                    Some(other) => {
                        return Err(self.invalid(
                            "planner.guess.method",
                            format!("must be \"astar\" or \"waypoints\", got \"{other}\""),
                        ))
                    }
                };
                let velocity_init = match g.velocity_init.as_deref() {
                    None | Some("code") => VelocityInit::Code,
                    Some("paper") => VelocityInit::Paper,
                    Some("zero") => VelocityInit::Zero,
                    Some(other) => {
                        return Err(self.invalid(
                            "planner.guess.velocity_init",
                            format!("must be \"code\", \"paper\" or \"zero\", got \"{other}\""),
                        ))
                    }
                };
                let mut waypoints = Vec::new();
                for (i, w) in g.waypoints.iter().flatten().enumerate() {
                    waypoints.push(self.vec3(&format!("planner.guess.waypoints[{i}]"), w)?);
                }
                if method == GuessMethod::Waypoints && waypoints.len() < 2 {
                    return Err(self.invalid(
                        "planner.guess.waypoints",
                        format!(
                            "method = \"waypoints\" needs at least 2 waypoints, got {}",
                            waypoints.len()
                        ),
                    ));
                }
                GuessSettings {
                    method,
                    resolution: opt(
                        "planner.guess.resolution",
                        g.resolution,
                        dg.resolution,
                        true,
                    )?,
                    clearance: opt("planner.guess.clearance", g.clearance, dg.clearance, false)?,
                    waypoints,
                    velocity_init,
                    initial_dt: opt(
                        "planner.guess.initial_dt",
                        g.initial_dt,
                        dg.initial_dt,
                        true,
                    )?,
                }
            }
        };
        if guess.initial_dt < planner.dt_min || guess.initial_dt > planner.dt_max {
            return Err(self.invalid(
                "planner.guess.initial_dt",
                format!(
                    "must lie in [dt_min, dt_max] = [{}, {}], got {}",
                    planner.dt_min, planner.dt_max, guess.initial_dt
                ),
            ));
        }
        Ok((planner, guess))
    }

    fn build_obstacle(&self, k: usize, o: RawObstacle) -> R<Obstacle> {
        let base = format!("obstacle[{k}]");
        let name = o.name.clone().unwrap_or_else(|| base.clone());
        let is_box = o.center.is_some() || o.size.is_some() || o.rotation_rpy_deg.is_some();
        let is_poly = o.a.is_some() || o.b.is_some();
        if is_box && is_poly {
            return Err(self.invalid(
                &base,
                format!("obstacle `{name}` mixes box keys (center, size, rotation_rpy_deg) with polytope keys (a, b)"),
            ));
        }
        if is_box {
            let ck = format!("{base}.center");
            let sk = format!("{base}.size");
            let center = self.vec3(&ck, &self.required(&ck, o.center)?)?;
            let size = self.positive_vec3(&sk, &self.required(&sk, o.size)?)?;
            let rpy = match o.rotation_rpy_deg {
                Some(v) => self.vec3(&format!("{base}.rotation_rpy_deg"), &v)?,
                None => [0.0; 3],
            };
            return Ok(Obstacle::from_box(name, center, size, rpy));
        }
        if !is_poly {
            return Err(self.invalid(
                &base,
                format!("obstacle `{name}` needs either center and size (a box) or a and b (a polytope)"),
            ));
        }
        let ak = format!("{base}.a");
        let bk = format!("{base}.b");
        let rows = self.required(&ak, o.a)?;
        let rhs = self.required(&bk, o.b)?;
        if rows.len() != rhs.len() {
            return Err(self.invalid(
                &bk,
                format!(
                    "must have one entry per row of a: a has {} rows, b has {} entries",
                    rows.len(),
                    rhs.len()
                ),
            ));
        }
        let mut a = Vec::with_capacity(rows.len());
        let mut b = Vec::with_capacity(rows.len());
        for (i, (row, rhs)) in rows.iter().zip(&rhs).enumerate() {
            let row = self.vec3(&format!("{ak}[{i}]"), row)?;
            let rhs = self.finite(&format!("{bk}[{i}]"), *rhs)?;
            let norm = super::dot(row, row).sqrt();
            if norm < 1e-12 {
                return Err(self.invalid(&format!("{ak}[{i}]"), "is a zero row"));
            }
            a.push(row.map(|x| x / norm));
            b.push(rhs / norm);
        }
        Ok(Obstacle { name, a, b })
    }
}

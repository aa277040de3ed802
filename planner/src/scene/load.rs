//! Reading and validating scene files.

use std::path::{Path, PathBuf};

use super::raw::{RawObstacle, RawScene, ScalarOrVector};
use super::{
    Goal, GuessMethod, GuessSettings, Limits, Obstacle, PlannerSettings, Robot, Safety, Scene,
    SceneError, Vec3, VelocityInit, SCENE_FORMAT,
};

/// The syntax of a scene text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SceneSource {
    /// TOML (the primary format).
    Toml,
    /// JSON with the same keys.
    Json,
}

impl SceneSource {
    /// JSON for a `.json` extension, TOML otherwise.
    pub fn from_path(path: &Path) -> Self {
        match path.extension().and_then(|e| e.to_str()) {
            Some(ext) if ext.eq_ignore_ascii_case("json") => SceneSource::Json,
            _ => SceneSource::Toml,
        }
    }
}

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
    Ok(scene)
}

/// 1-based line of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&c| c == b'\n')
        .count()
        + 1
}

/// Finds the line of a key path in a TOML or JSON text.
pub(crate) struct Locator<'a> {
    text: &'a str,
    table: Option<toml::de::DeTable<'a>>,
    /// Key path → byte offset, JSON only.
    json: Option<std::collections::HashMap<String, usize>>,
}

/// One step of a key path.
enum Step<'k> {
    Key(&'k str),
    Index(usize),
}

fn parse_key_path(key: &str) -> Vec<Step<'_>> {
    let mut steps = Vec::new();
    for part in key.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if !name.is_empty() {
            steps.push(Step::Key(name));
        }
        while let Some(stripped) = rest.strip_prefix('[') {
            let Some(close) = stripped.find(']') else {
                break;
            };
            if let Ok(i) = stripped[..close].parse() {
                steps.push(Step::Index(i));
            }
            rest = &stripped[close + 1..];
        }
    }
    steps
}

impl<'a> Locator<'a> {
    fn new(text: &'a str, source: SceneSource) -> Self {
        let (table, json) = match source {
            SceneSource::Toml => (
                toml::de::DeTable::parse(text).ok().map(|t| t.into_inner()),
                None,
            ),
            SceneSource::Json => (None, Some(super::json_lines::json_key_offsets(text))),
        };
        Locator { text, table, json }
    }

    /// Line of the value at `key` (or of the deepest existing parent).
    pub(crate) fn line(&self, key: &str) -> Option<usize> {
        if let Some(offsets) = &self.json {
            // The key itself, else its deepest parent that exists.
            let mut k = key;
            loop {
                if let Some(&at) = offsets.get(k) {
                    return Some(line_of(self.text, at));
                }
                let cut = k.rfind(['.', '['])?;
                k = &k[..cut];
            }
        }
        let table = self.table.as_ref()?;
        let steps = parse_key_path(key);
        let mut span: Option<std::ops::Range<usize>> = None;
        let mut current: Option<&toml::de::DeValue<'_>> = None;
        for step in &steps {
            let next = match (step, current) {
                (Step::Key(k), None) => table.get(*k),
                (Step::Key(k), Some(v)) => v.as_table().and_then(|t| t.get(*k)),
                (Step::Index(i), Some(v)) => v.as_array().and_then(|a| a.get(*i)),
                (Step::Index(_), None) => None,
            };
            match next {
                Some(v) => {
                    span = Some(v.span());
                    current = Some(v.get_ref());
                }
                None => break,
            }
        }
        span.map(|s| line_of(self.text, s.start))
    }

    /// The dotted key path at a byte offset: the key whose name spans it, else the
    /// innermost value that spans it.
    fn key_at(&self, offset: usize) -> Option<String> {
        type Span = std::ops::Range<usize>;
        fn walk(
            v: &toml::de::DeValue<'_>,
            path: &str,
            offset: usize,
            by_key: &mut Option<String>,
            by_value: &mut Option<(usize, String)>,
        ) {
            let inside = |s: &Span| s.start <= offset && offset < s.end;
            let mut visit =
                |child: String,
                 key_span: Option<Span>,
                 val: &toml::Spanned<toml::de::DeValue<'_>>| {
                    if key_span.as_ref().is_some_and(inside) {
                        *by_key = Some(child.clone());
                    }
                    let s = val.span();
                    if inside(&s) && by_value.as_ref().is_none_or(|(w, _)| s.end - s.start <= *w) {
                        *by_value = Some((s.end - s.start, child.clone()));
                    }
                    walk(val.get_ref(), &child, offset, by_key, by_value);
                };
            if let Some(t) = v.as_table() {
                for (k, val) in t.iter() {
                    let child = if path.is_empty() {
                        k.get_ref().to_string()
                    } else {
                        format!("{path}.{}", k.get_ref())
                    };
                    visit(child, Some(k.span()), val);
                }
            } else if let Some(a) = v.as_array() {
                for (i, val) in a.iter().enumerate() {
                    visit(format!("{path}[{i}]"), None, val);
                }
            }
        }
        let table = self.table.as_ref()?;
        let (mut by_key, mut by_value) = (None, None);
        walk(
            &toml::de::DeValue::Table(table.clone()),
            "",
            offset,
            &mut by_key,
            &mut by_value,
        );
        by_key.or(by_value.map(|(_, k)| k))
    }
}

/// Validation context: builds the errors with file, key and line.
pub(crate) struct Checker<'a> {
    pub(crate) file: PathBuf,
    pub(crate) locator: Locator<'a>,
}

type R<T> = Result<T, SceneError>;

impl Checker<'_> {
    pub(crate) fn invalid(&self, key: &str, message: impl Into<String>) -> SceneError {
        SceneError::Invalid {
            file: self.file.clone(),
            line: self.locator.line(key),
            key: key.to_string(),
            message: message.into(),
        }
    }

    fn finite(&self, key: &str, x: f64) -> R<f64> {
        if x.is_finite() {
            Ok(x)
        } else {
            Err(self.invalid(key, format!("must be a finite number, got {x}")))
        }
    }

    fn positive(&self, key: &str, x: f64) -> R<f64> {
        self.finite(key, x)?;
        if x > 0.0 {
            Ok(x)
        } else {
            Err(self.invalid(key, format!("must be positive, got {x}")))
        }
    }

    fn non_negative(&self, key: &str, x: f64) -> R<f64> {
        self.finite(key, x)?;
        if x >= 0.0 {
            Ok(x)
        } else {
            Err(self.invalid(key, format!("must be >= 0, got {x}")))
        }
    }

    fn vec3(&self, key: &str, v: &[f64]) -> R<Vec3> {
        if v.len() != 3 {
            return Err(self.invalid(key, format!("must have exactly 3 numbers, got {}", v.len())));
        }
        for (i, x) in v.iter().enumerate() {
            if !x.is_finite() {
                return Err(self.invalid(
                    key,
                    format!("component {i} must be a finite number, got {x}"),
                ));
            }
        }
        Ok([v[0], v[1], v[2]])
    }

    fn positive_vec3(&self, key: &str, v: &[f64]) -> R<Vec3> {
        let v = self.vec3(key, v)?;
        if let Some(i) = v.iter().position(|x| *x <= 0.0) {
            return Err(self.invalid(key, format!("component {i} must be positive, got {}", v[i])));
        }
        Ok(v)
    }

    fn required<T>(&self, key: &str, v: Option<T>) -> R<T> {
        v.ok_or_else(|| self.invalid(key, "is required"))
    }

    fn scalar_or_vector(&self, key: &str, v: Option<ScalarOrVector>, default: f64) -> R<Vec3> {
        match v {
            None => Ok([default; 3]),
            Some(ScalarOrVector::Scalar(x)) => Ok([self.positive(key, x)?; 3]),
            Some(ScalarOrVector::Vector(v)) => self.positive_vec3(key, &v),
        }
    }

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

//! The SVG plots of `polyfly simulate --out` (plotters, SVG backend only): planned vs
//! flown paths of the payload and the quadrotor in the top and side views, the
//! tracking errors, the cable tension and the rotor thrusts over time.

use plotters::prelude::*;
use polyfly_dynamics::{RobotParams, SimulationResult};
use polyfly_geometry::vec3;
use polyfly_viz::shapes::convex_hull_2d;
use polyfly_viz::svg::{OBSTACLE_EDGE, OBSTACLE_FILL, PATH_COLOR, PAYLOAD_COLOR, QUAD_COLOR};
use polyfly_viz::VizInput;

/// File names of the plots, in the order [`all`] returns them.
pub(super) const PLOT_FILES: [&str; 5] = [
    "sim_top_view.svg",
    "sim_side_view.svg",
    "sim_errors.svg",
    "sim_tension.svg",
    "sim_rotors.svg",
];

/// One sample in this many is drawn (every 5 ms at 1 kHz), and the last.
const PLOT_EVERY: usize = 5;

pub(super) type Series = (String, RGBColor, bool, Vec<(f64, f64)>);

fn err<E: std::fmt::Display>(what: &'static str) -> impl Fn(E) -> String {
    move |e| format!("plot {what}: {e}")
}

/// Every plot as `(file name, SVG text)`.
pub(super) fn all(
    params: &RobotParams,
    input: &VizInput,
    r: &SimulationResult,
) -> Result<Vec<(&'static str, String)>, String> {
    let n = r.samples.len();
    let idx: Vec<usize> = (0..n)
        .step_by(PLOT_EVERY)
        .chain((n > 0 && (n - 1) % PLOT_EVERY != 0).then_some(n - 1))
        .collect();
    let mut hulls_top = Vec::new();
    let mut hulls_side = Vec::new();
    for o in &input.obstacles {
        let poly = o.polytope().map_err(|e| e.to_string())?;
        let proj = |i: usize, j: usize| -> Vec<(f64, f64)> {
            let pts: Vec<[f64; 2]> = poly.vertices().iter().map(|v| [v[i], v[j]]).collect();
            convex_hull_2d(&pts).iter().map(|p| (p[0], p[1])).collect()
        };
        hulls_top.push(proj(0, 1));
        hulls_side.push(proj(0, 2));
    }
    let path = |i: usize, j: usize, f: &dyn Fn(usize) -> [f64; 3]| -> Vec<(f64, f64)> {
        idx.iter()
            .map(|&k| {
                let p = f(k);
                (p[i], p[j])
            })
            .collect()
    };
    let s = &r.samples;
    let view_series = |i: usize, j: usize| -> Vec<Series> {
        vec![
            (
                "planned payload".into(),
                PATH_COLOR,
                true,
                path(i, j, &|k| s[k].reference_payload),
            ),
            (
                "flown payload".into(),
                PAYLOAD_COLOR,
                false,
                path(i, j, &|k| s[k].state.payload_position),
            ),
            (
                "planned quadrotor".into(),
                RGBColor(0x8F, 0xB9, 0xDA),
                true,
                path(i, j, &|k| s[k].reference_quad),
            ),
            (
                "flown quadrotor".into(),
                QUAD_COLOR,
                false,
                path(i, j, &|k| s[k].quad_position),
            ),
        ]
    };
    let time = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
        idx.iter().map(|&k| (s[k].t, f(k))).collect()
    };
    let title = format!(
        "{} — {} model, simulated: {}",
        input.trajectory.scene,
        input.trajectory.model,
        r.status.as_str()
    );
    let errors = vec![
        (
            "payload ‖x_L − x_Ld‖".to_string(),
            PAYLOAD_COLOR,
            false,
            time(&|k| 100.0 * vec3::norm(&s[k].payload_error())),
        ),
        (
            "quadrotor ‖x_Q − x_Qd‖".to_string(),
            QUAD_COLOR,
            false,
            time(&|k| 100.0 * vec3::norm(&s[k].quad_error())),
        ),
    ];
    let tension = vec![(
        "cable tension".to_string(),
        BLACK,
        false,
        time(&|k| s[k].tension),
    )];
    let rotor_colors = [
        RGBColor(0x1F, 0x77, 0xB4),
        RGBColor(0x2C, 0xA0, 0x2C),
        RGBColor(0xD6, 0x27, 0x28),
        RGBColor(0x94, 0x67, 0xBD),
    ];
    let mut rotors: Vec<Series> = (0..4)
        .map(|i| {
            (
                format!("rotor {}", i + 1),
                rotor_colors[i],
                false,
                time(&|k| s[k].rotor_thrusts[i]),
            )
        })
        .collect();
    let (t0, t1) = (0.0, r.samples.last().map(|x| x.t).unwrap_or(0.0).max(1e-3));
    for (name, v) in [
        ("min", params.rotor_thrust_min),
        ("max", params.rotor_thrust_max),
    ] {
        rotors.push((
            format!("rotor {name} {v} N"),
            RGBColor(0x70, 0x70, 0x70),
            true,
            vec![(t0, v), (t1, v)],
        ));
    }
    Ok(vec![
        (
            PLOT_FILES[0],
            view(
                &format!("top view (x-y) — {title}"),
                ("x [m]", "y [m]"),
                &hulls_top,
                &view_series(0, 1),
            )?,
        ),
        (
            PLOT_FILES[1],
            view(
                &format!("side view (x-z) — {title}"),
                ("x [m]", "z [m]"),
                &hulls_side,
                &view_series(0, 2),
            )?,
        ),
        (
            PLOT_FILES[2],
            time_plot(&format!("tracking errors — {title}"), "error [cm]", &errors)?,
        ),
        (
            PLOT_FILES[3],
            time_plot(&format!("cable tension — {title}"), "tension [N]", &tension)?,
        ),
        (
            PLOT_FILES[4],
            time_plot(&format!("rotor thrusts — {title}"), "thrust [N]", &rotors)?,
        ),
    ])
}

/// The range of the points, with a margin; never empty.
fn range(points: impl Iterator<Item = (f64, f64)>) -> ((f64, f64), (f64, f64)) {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for (x, y) in points {
        if x.is_finite() && y.is_finite() {
            lo = [lo[0].min(x), lo[1].min(y)];
            hi = [hi[0].max(x), hi[1].max(y)];
        }
    }
    if !lo[0].is_finite() {
        return ((0.0, 1.0), (0.0, 1.0));
    }
    let pad = |a: f64, b: f64| {
        let m = 0.05 * (b - a).max(1e-3);
        (a - m, b + m)
    };
    (pad(lo[0], hi[0]), pad(lo[1], hi[1]))
}

fn draw_series<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    series: &[Series],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    for (name, color, dashed, pts) in series {
        let color = *color;
        let pts: Vec<(f64, f64)> = pts
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        if *dashed {
            chart
                .draw_series(DashedLineSeries::new(pts, 6, 4, color.stroke_width(2)))
                .map_err(err("series"))?
                .label(name.clone())
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 14, y)], color.stroke_width(2))
                });
        } else {
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .map_err(err("series"))?
                .label(name.clone())
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 14, y)], color.stroke_width(2))
                });
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(err("legend"))?;
    Ok(())
}

/// A view of the obstacles and paths with equal scales on both axes.
pub(super) fn view(
    title: &str,
    labels: (&str, &str),
    hulls: &[Vec<(f64, f64)>],
    series: &[Series],
) -> Result<String, String> {
    let ((x0, x1), (y0, y1)) = range(
        hulls
            .iter()
            .flatten()
            .copied()
            .chain(series.iter().flat_map(|s| s.3.iter().copied())),
    );
    let plot_w = 820.0;
    let plot_h = (plot_w * (y1 - y0) / (x1 - x0)).clamp(200.0, 1400.0);
    let s = ((x1 - x0) / plot_w).max((y1 - y0) / plot_h);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (x0, x1, y0, y1) = (
        cx - 0.5 * s * plot_w,
        cx + 0.5 * s * plot_w,
        cy - 0.5 * s * plot_h,
        cy + 0.5 * s * plot_h,
    );
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (plot_w as u32 + 80, plot_h as u32 + 110))
            .into_drawing_area();
        root.fill(&WHITE).map_err(err("view"))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err("view"))?;
        chart
            .configure_mesh()
            .x_desc(labels.0)
            .y_desc(labels.1)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err("view"))?;
        chart
            .draw_series(
                hulls
                    .iter()
                    .map(|h| Polygon::new(h.clone(), OBSTACLE_FILL.filled())),
            )
            .map_err(err("view"))?;
        chart
            .draw_series(hulls.iter().map(|h| {
                let mut pts = h.clone();
                if let Some(first) = pts.first().copied() {
                    pts.push(first);
                }
                PathElement::new(pts, OBSTACLE_EDGE.stroke_width(1))
            }))
            .map_err(err("view"))?;
        draw_series(&mut chart, series)?;
        root.present().map_err(err("view"))?;
    }
    Ok(text)
}

/// Lines over time.
fn time_plot(title: &str, y_label: &str, series: &[Series]) -> Result<String, String> {
    let ((x0, x1), (y0, y1)) = range(series.iter().flat_map(|s| s.3.iter().copied()));
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (900, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(err("time plot"))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err("time plot"))?;
        chart
            .configure_mesh()
            .x_desc("t [s]")
            .y_desc(y_label)
            .draw()
            .map_err(err("time plot"))?;
        draw_series(&mut chart, series)?;
        root.present().map_err(err("time plot"))?;
    }
    Ok(text)
}

//! The picture of `polyfly replan --out DIR`: every plan of the run in one top
//! view (payload paths, the first dark, later ones lighter), over the obstacles
//! as they stand at the end of the run.

use std::path::Path;

use plotters::prelude::RGBColor;
use polyfly_planner::plan::Plan;
use polyfly_planner::scene::Scene;
use polyfly_viz::shapes::convex_hull_2d;

use super::simulate_plots::{view, Series};

/// File name of the picture.
pub(super) const TOP_VIEW_FILE: &str = "replan_top.svg";

/// Writes [`TOP_VIEW_FILE`] into `dir` (created if missing).
pub(super) fn write_top_view(scene: &Scene, plans: &[Plan], dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut hulls = Vec::new();
    for o in &scene.obstacles {
        let poly = o
            .polytope()
            .map_err(|e| format!("obstacle `{}`: {e}", o.name))?;
        let pts: Vec<[f64; 2]> = poly.vertices().iter().map(|v| [v[0], v[1]]).collect();
        hulls.push(convex_hull_2d(&pts).iter().map(|p| (p[0], p[1])).collect());
    }
    let last = plans.len().saturating_sub(1).max(1) as f64;
    let series: Vec<Series> = plans
        .iter()
        .enumerate()
        .map(|(i, p)| {
            // Dark blue for the first plan, fading toward light blue.
            let w = i as f64 / last;
            let mix = |a: f64, b: f64| (a + w * (b - a)).round() as u8;
            let color = RGBColor(mix(20.0, 150.0), mix(50.0, 200.0), mix(140.0, 240.0));
            let name = if i == 0 {
                "first plan".to_string()
            } else {
                format!("re-plan {i}")
            };
            let path = p.payload_position.iter().map(|q| (q[0], q[1])).collect();
            (name, color, i > 0, path)
        })
        .collect();
    let svg = view(
        &format!("{} — {} plans, top view (x-y)", scene.name, plans.len()),
        ("x [m]", "y [m]"),
        &hulls,
        &series,
    )?;
    let file = dir.join(TOP_VIEW_FILE);
    std::fs::write(&file, svg).map_err(|e| format!("{}: {e}", file.display()))
}

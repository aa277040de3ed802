//! Continuous safety (the default): on every bundled scene the margin holds
//! over the whole motion by the certificate and by the exact sampled distance;
//! with `--safety knots` (the paper's formulation) the cuts between the knots
//! are still seen by the report.

mod solve_common;
use polyfly_planner::nlp::RobotModel;
use polyfly_planner::scene::Safety;
use solve_common::{assert_continuous, planned_with, scene};

macro_rules! continuous {
    ($($test:ident => $scene:literal),* $(,)?) => {$(
        #[test]
        fn $test() {
            assert_continuous($scene);
        }
    )*};
}

continuous! {
    continuous_maze_1 => "maze_1",
    continuous_maze_2 => "maze_2",
    continuous_maze_3 => "maze_3",
    continuous_maze_4 => "maze_4",
    continuous_maze_5 => "maze_5",
    continuous_maze_6 => "maze_6",
    continuous_maze_7 => "maze_7",
    continuous_maze_8 => "maze_8",
    continuous_gap_9 => "gap_9",
    continuous_gap_10 => "gap_10",
    continuous_ceiling_floor => "ceiling_floor",
    continuous_ceiling_wall => "ceiling_wall",
}

/// Under the paper's formulation the quadrotor cuts the walls of maze_3 and
/// maze_2 between the knots: the certificate (and the sampled distance) must
/// show it, while the knots keep the margin.
#[test]
fn knots_only_cuts_are_reported() {
    for name in ["maze_2", "maze_3"] {
        let margin = scene(name).planner.margin;
        let p = planned_with(name, RobotModel::PolyFly, Safety::Knots);
        let c = &p.clearance;
        assert!(
            c.min_knots_m >= margin - 1e-6,
            "{name}: knots {}",
            c.min_knots_m
        );
        assert!(
            c.min_continuous_m < margin - 5e-3,
            "{name}: sampled {}",
            c.min_continuous_m
        );
        assert!(
            c.certified_m <= c.min_continuous_m,
            "{name}: certified {}",
            c.certified_m
        );
        assert_eq!(p.stats.safety_rounds, 1);
        assert_eq!(p.stats.interior_blocks, 0);
    }
}

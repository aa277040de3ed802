//! `cargo run --release -p polyfly-autotrans --example run -- SCENE [reduced]`:
//! one AutoTrans plan of a scene, summarised on one line (`AT_DEBUG=1` also
//! lists the colliding pairs, `AT_PROBE=x,y,z` prints the ESDF at a point).

use polyfly_autotrans::{plan_autotrans, AutoTransOptions};
use polyfly_planner::scene::load_scene;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let Some(path) = args.get(1) else {
        eprintln!("usage: run SCENE [reduced]");
        std::process::exit(2);
    };
    let opts = if args.get(2).map(String::as_str) == Some("reduced") {
        AutoTransOptions::reduced()
    } else {
        AutoTransOptions::published()
    };
    let scene = match load_scene(path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(4);
        }
    };
    if let Ok(pt) = std::env::var("AT_PROBE") {
        let v: Vec<f64> = pt.split(',').filter_map(|x| x.parse().ok()).collect();
        let esdf = polyfly_autotrans::planner::scene_esdf(&scene, &opts).expect("esdf");
        println!(
            "esdf at {v:?}: {:?}",
            esdf.distance_gradient(&[v[0], v[1], v[2]])
        );
    }
    match plan_autotrans(&scene, &opts) {
        Ok((p, r)) => {
            if std::env::var("AT_DEBUG").is_ok() {
                for c in p.clearance.pairs.iter().filter(|c| c.certified_m < 0.0) {
                    eprintln!(
                        "  {} vs {}: continuous {:.3} at t {:.3}",
                        c.part, c.obstacle, c.continuous_m, c.time_s
                    );
                }
            }
            println!(
            "{} {} guess {} verdict {} lbfgs {} it {} ev {} M {} T {:.3} path {:.3} certified {:.4} bounds {:.2e}/{:.2e} dev {:.1e} time {:.3} (esdf {:.3} opt {:.3} judge {:.3})",
            p.scene,
            p.status,
            r.guess,
            r.verdict.as_str(),
            r.lbfgs_status.as_str(),
            r.iterations,
            r.evaluations,
            r.pieces,
            p.duration_s,
            p.path_length_m,
            p.clearance.certified_m,
            p.feasibility.bound_violation,
            p.feasibility.continuous_bound_violation,
            r.posing_deviation_m,
            p.stats.total_time_s,
            r.esdf_time_s,
            r.optimize_time_s,
            r.judge_time_s
        )
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}

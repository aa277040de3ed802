//! `planner.safety` and `--safety`: a bad value is refused at load time with
//! exit 4 naming the key; `--safety knots` runs the paper's formulation and the
//! JSON carries the certificate and the safety used.

mod common;
use common::polyfly;
use std::path::PathBuf;

fn temp_scene(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polyfly-safety-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

const SCENE: &str = r#"
format = "polyfly-scene/1"
name = "safety_probe"
[start]
position = [0.0, 0.0, 0.0]
[goal]
position = [2.0, 0.0, 0.0]
[limits]
position_min = [-1.0, -1.0, -1.0]
position_max = [3.0, 1.0, 1.5]
[planner]
knots = 20
"#;

#[test]
fn a_bad_safety_value_exits_4_naming_the_key() {
    let text = SCENE.replace("knots = 20", "knots = 20\nsafety = \"sometimes\"");
    let path = temp_scene("bad_safety.toml", &text);
    for cmd in ["check", "plan"] {
        let out = polyfly(&[cmd, path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(4), "{cmd}: {err}");
        assert!(err.contains("planner.safety"), "{cmd}: {err}");
        assert!(err.contains("sometimes"), "{cmd}: {err}");
    }
}

#[test]
fn a_bad_safety_flag_is_a_usage_error() {
    let path = temp_scene("ok.toml", SCENE);
    let out = polyfly(&["plan", path.to_str().unwrap(), "--safety", "sometimes"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--safety"));
}

#[test]
fn json_reports_the_safety_and_the_certificate() {
    let path = temp_scene("free.toml", SCENE);
    for (flag, name) in [("knots", "knots"), ("continuous", "continuous")] {
        let out = polyfly(&["plan", path.to_str().unwrap(), "--json", "--safety", flag]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["safety"], name);
        // No obstacles: nothing to certify, the clearance is unbounded (null in JSON).
        assert!(v["certified_clearance_m"].is_null(), "{v}");
        assert_eq!(v["collision_free"], true);
        assert_eq!(v["safety_rounds"], 1);
        assert!(v["solver_time_s"].as_f64().unwrap() <= v["total_time_s"].as_f64().unwrap());
        assert_eq!(v["solve_time_s"], v["total_time_s"]);
    }
}

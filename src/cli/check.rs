//! `polyfly check SCENE...`: load and validate each scene and build its initial
//! guess (an A* without a path is a scene error too); one line per scene.

use polyfly::plan_run::{check_line, check_scene};
use polyfly_planner::scene::load_scene;

use super::{CheckArgs, EXIT_INVALID, EXIT_OK};

/// Exit 0 when every scene is valid, 4 otherwise (every scene is still checked).
pub(super) fn run(args: &CheckArgs) -> i32 {
    let mut code = EXIT_OK;
    for path in &args.scenes {
        let result = load_scene(path)
            .map_err(|e| e.to_string())
            .and_then(|s| check_scene(&s, path).map(|points| (s, points)));
        match result {
            Ok((s, path_points)) => say!("{}", check_line(path, &s, path_points)),
            Err(message) => {
                say!("bad {}", path.display());
                eprintln!("error: {message}");
                code = EXIT_INVALID;
            }
        }
    }
    code
}

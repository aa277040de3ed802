//! `polyfly render TRAJECTORY.json [--out DIR] [--scene SCENE] [--flown FLOWN.json]`:
//! the pictures, the 3-D viewer (with the flown path of `polyfly simulate` beside the
//! plan when `--flown` is given) and the ROS export of a saved plan (`polyfly-viz`).

use polyfly_viz::{write_all, FlownPath, VizError, VizInput};

use super::{RenderArgs, EXIT_INVALID, EXIT_OK, EXIT_OTHER};

/// Exit 0 when every file was written, 4 for an invalid scene or an unreadable or
/// invalid `--flown` file, 1 otherwise.
pub(super) fn run(args: &RenderArgs) -> i32 {
    let out = args.out.clone().unwrap_or_else(|| {
        args.trajectory
            .parent()
            .map(|d| d.to_path_buf())
            .unwrap_or_default()
    });
    let flown = match &args.flown {
        Some(path) => match FlownPath::read(path) {
            Ok(f) => Some(f),
            Err(e) => {
                eprintln!("error: --flown: {e}");
                return EXIT_INVALID;
            }
        },
        None => None,
    };
    let result = VizInput::from_trajectory_file(&args.trajectory, args.scene.as_deref())
        .map(|input| match flown {
            Some(f) => input.with_flown(f),
            None => input,
        })
        .and_then(|input| write_all(&input, &out));
    match result {
        Ok(files) => {
            for f in files {
                say!("{}", f.display());
            }
            EXIT_OK
        }
        Err(e) => {
            eprintln!("error: {e}");
            match e {
                VizError::Scene(_) => EXIT_INVALID,
                _ => EXIT_OTHER,
            }
        }
    }
}

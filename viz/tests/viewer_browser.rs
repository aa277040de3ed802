//! `view.html` in headless Chromium: no console errors, a canvas is drawn, and the
//! picture at t = T/2 differs from the one at t = 0.
//!
//! Needs Debian's `chromium` (installed by `.ci/viz_setup.sh`); without it the test
//! fails and says so.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use polyfly_viz::{write_all, VIEWER_FILE};

const WINDOW: (u32, u32) = (800, 600);
/// The page background, #f4f4f4.
const BACKGROUND: [u8; 3] = [0xf4, 0xf4, 0xf4];

fn chromium() -> PathBuf {
    let path = std::env::var_os("PATH").unwrap_or_default();
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        for dir in std::env::split_paths(&path) {
            let candidate = dir.join(name);
            if candidate.is_file() {
                return candidate;
            }
        }
    }
    panic!(
        "chromium is not installed (not on PATH): run .ci/viz_setup.sh \
         (apt-get install -y chromium) to run the view.html browser test"
    );
}

/// Runs headless Chromium on `url` with `extra` flags; returns (stdout, stderr).
fn run_chromium(profile: &Path, url: &str, extra: &[String]) -> (String, String) {
    let mut cmd = Command::new(chromium());
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--enable-unsafe-swiftshader",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--enable-logging=stderr",
        "--v=0",
        "--virtual-time-budget=2000",
        &format!("--window-size={},{}", WINDOW.0, WINDOW.1),
        &format!("--user-data-dir={}", profile.display()),
    ])
    .args(extra)
    .arg(url);
    // Into files, not pipes: Chromium logs a lot and would block on a full pipe.
    let out_path = profile.with_extension("stdout");
    let err_path = profile.with_extension("stderr");
    let file = |p: &Path| Stdio::from(std::fs::File::create(p).expect("log file"));
    cmd.stdout(file(&out_path)).stderr(file(&err_path));
    let mut child = cmd.spawn().expect("start chromium");
    let start = Instant::now();
    loop {
        if child.try_wait().expect("wait for chromium").is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(90) {
            let _ = child.kill();
            panic!("chromium did not finish within 90 s on {url}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let read =
        |p: &Path| String::from_utf8_lossy(&std::fs::read(p).unwrap_or_default()).into_owned();
    (read(&out_path), read(&err_path))
}

/// The page's status JSON from a DOM dump.
fn page_status(dom: &str) -> serde_json::Value {
    let start = dom.find("<pre id=\"polyfly-status\">").unwrap_or_else(|| {
        panic!(
            "no status element in the DOM dump:\n{}",
            &dom[..dom.len().min(2000)]
        )
    });
    let rest = &dom[start + "<pre id=\"polyfly-status\">".len()..];
    let end = rest.find("</pre>").expect("status element closed");
    let text = rest[..end]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("status {text:?}: {e}"))
}

/// RGB pixels of a PNG file.
fn read_png(path: &Path) -> (u32, u32, Vec<[u8; 3]>) {
    let decoder = png::Decoder::new(std::fs::File::open(path).expect("screenshot written"));
    let mut reader = decoder.read_info().expect("png header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("png frame");
    let channels = info.color_type.samples();
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    let px = buf[..info.buffer_size()]
        .chunks(channels)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    (info.width, info.height, px)
}

fn differs(a: [u8; 3], b: [u8; 3]) -> bool {
    a.iter()
        .zip(&b)
        .map(|(x, y)| x.abs_diff(*y) as u32)
        .sum::<u32>()
        > 24
}

#[test]
fn viewer_loads_draws_and_moves_with_the_slider() {
    let input = common::input();
    let dir = common::temp_dir("browser");
    write_all(&input, &dir).unwrap();
    let page = dir.join(VIEWER_FILE);
    let html = std::fs::read_to_string(&page).unwrap();
    // Self-contained: no script or stylesheet is fetched.
    for needle in ["src=\"http", "href=\"http", "import(", "<script src"] {
        assert!(!html.contains(needle), "view.html contains {needle:?}");
    }
    let t_mid = 0.5 * input.trajectory.duration();
    let url = |t: f64| format!("file://{}?t={t}", page.display());

    // DOM dump at t = T/2: the page's own report (errors, drawn pixels, time).
    let (dom, stderr) = run_chromium(
        &dir.join("profile_dom"),
        &url(t_mid),
        &["--dump-dom".into()],
    );
    let status = page_status(&dom);
    assert_eq!(
        status["errors"],
        serde_json::json!([]),
        "console errors: {status}"
    );
    assert_eq!(status["ready"], true, "{status}");
    let t_page = status["t"].as_f64().unwrap();
    assert!(
        (t_page - t_mid).abs() < 1e-9,
        "page time {t_page}, asked {t_mid}"
    );
    let drawn = status["drawn_pixels"].as_u64().unwrap();
    assert!(
        drawn > 2000,
        "only {drawn} canvas pixels differ from the background"
    );
    for line in stderr.lines() {
        assert!(
            !line.contains("Uncaught") && !line.contains("SyntaxError"),
            "chromium reported: {line}"
        );
    }

    // Screenshots at t = 0 and t = T/2 differ.
    let shots: Vec<(u32, u32, Vec<[u8; 3]>)> = [0.0, t_mid]
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            let png_path = dir.join(format!("shot_{i}.png"));
            let (_, stderr) = run_chromium(
                &dir.join(format!("profile_shot_{i}")),
                &url(t),
                &[format!("--screenshot={}", png_path.display())],
            );
            assert!(png_path.exists(), "no screenshot at t = {t}:\n{stderr}");
            read_png(&png_path)
        })
        .collect();
    let (w0, h0, a) = &shots[0];
    let (w1, h1, b) = &shots[1];
    assert_eq!((w0, h0), (w1, h1));
    // Only the 3-D canvas counts: below the info box (top 70 px) and above the control
    // bar (bottom 56 px), whose slider and time label change with t anyway.
    let width = *w0 as usize;
    let canvas_rows = 70..(*h0 as usize - 60);
    let in_canvas = |i: &usize| canvas_rows.contains(&(i / width));
    let painted = (0..a.len())
        .filter(in_canvas)
        .filter(|&i| differs(a[i], BACKGROUND))
        .count();
    assert!(
        painted > 5000,
        "t = 0 screenshot: {painted} painted canvas pixels"
    );
    let changed = (0..a.len())
        .filter(in_canvas)
        .filter(|&i| differs(a[i], b[i]))
        .count();
    assert!(
        changed > 200,
        "screenshots at t = 0 and t = {t_mid} differ in only {changed} pixels"
    );
    eprintln!(
        "view.html: {drawn} drawn canvas pixels (page), {painted} painted at t = 0, \
         {changed} changed at t = {t_mid}"
    );
    // Kept on failure (the panics above) for a look; removed when all is well.
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn viewer_with_a_flown_path_loads_without_errors() {
    let input = common::input();
    // A flown path a little beside the planned one (payload and quadrotor).
    let t = input.trajectory.t.clone();
    let payload: Vec<[f64; 3]> = input
        .trajectory
        .payload_position
        .iter()
        .map(|p| [p[0], p[1] + 0.05, p[2]])
        .collect();
    let quad = input.trajectory.quad_position.clone();
    let input = input.with_flown(polyfly_viz::FlownPath {
        t,
        payload_position: payload,
        quad_position: quad,
    });
    let dir = common::temp_dir("browser_flown");
    write_all(&input, &dir).unwrap();
    let page = dir.join(VIEWER_FILE);
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains("with the flown path"));
    let (dom, _) = run_chromium(
        &dir.join("profile_dom"),
        &format!("file://{}", page.display()),
        &["--dump-dom".into()],
    );
    let status = page_status(&dom);
    assert_eq!(
        status["errors"],
        serde_json::json!([]),
        "console errors: {status}"
    );
    assert_eq!(status["ready"], true, "{status}");
    // The legend of the flown path stays visible.
    assert!(
        !dom.contains("id=\"flown-legend\" style=\"display: none"),
        "legend hidden"
    );
}

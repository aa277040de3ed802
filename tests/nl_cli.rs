//! The `polyfly-nlp` executable: the .sol file, `--json`, options from the
//! command line and the environment, and the exit codes of spec/cli.md.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn exe() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_polyfly-nlp"));
    c.env_remove("polyfly_nlp_options")
        .env_remove("polyfly-nlp_options");
    c
}

/// A fresh temporary folder holding a copy of the named test files.
fn workdir(tag: &str, files: &[&str]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("polyfly-nlp-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/nl");
    for f in files {
        std::fs::copy(data.join(f), dir.join(Path::new(f).file_name().unwrap())).unwrap();
    }
    dir
}

fn json_of(out: &Output) -> serde_json::Value {
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(
        lines.len(),
        1,
        "--json prints exactly one line, got:\n{text}"
    );
    serde_json::from_str(lines[0]).unwrap_or_else(|e| panic!("{e}: {text}"))
}

/// The `.sol` file: (message, numbers after "Options", objno line).
fn read_sol(path: &Path) -> (String, Vec<f64>, (usize, i64)) {
    let text = std::fs::read_to_string(path).unwrap();
    let (msg, rest) = text.split_once("\nOptions\n").expect("Options line");
    let mut nums = Vec::new();
    let mut objno = None;
    for line in rest.lines() {
        if let Some(o) = line.strip_prefix("objno ") {
            let v: Vec<&str> = o.split_whitespace().collect();
            objno = Some((v[0].parse().unwrap(), v[1].parse().unwrap()));
        } else {
            nums.push(
                line.trim()
                    .parse::<f64>()
                    .unwrap_or_else(|_| panic!("bad .sol line {line:?}")),
            );
        }
    }
    (msg.to_string(), nums, objno.expect("objno line"))
}

#[test]
fn solves_hs071_writes_the_sol_file_and_prints_json() {
    let dir = workdir("hs071", &["hs071.nl"]);
    let out = exe()
        .arg(dir.join("hs071"))
        .arg("-AMPL")
        .arg("--json")
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j = json_of(&out);
    assert_eq!(j["problem"], "hs071");
    assert_eq!(j["status"], "solved");
    assert!(
        (j["objective"].as_f64().unwrap() - 17.0140172891).abs() < 1e-6,
        "{j}"
    );
    assert!(j["iterations"].as_u64().unwrap() > 0);
    for key in ["solve_time_s", "constraint_violation", "dual_infeasibility"] {
        assert!(j[key].as_f64().is_some(), "{key} missing in {j}");
    }
    let (msg, nums, objno) = read_sol(&dir.join("hs071.sol"));
    assert!(msg.contains("Optimal Solution Found"), "{msg}");
    // Options: 3, then 1 1 0 from the g3 1 1 0 header; then m, m, n, n.
    assert_eq!(&nums[..8], &[3.0, 1.0, 1.0, 0.0, 2.0, 2.0, 4.0, 4.0]);
    assert_eq!(nums.len(), 8 + 2 + 4);
    assert_eq!(objno, (0, 0));
    // The primals satisfy the model: x1 x2 x3 x4 >= 25 (row 0 of the .nl), 1 <= x <= 5.
    let x = &nums[10..14];
    assert!(
        x.iter().all(|&v| (1.0 - 1e-7..=5.0 + 1e-7).contains(&v)),
        "{x:?}"
    );
    assert!(x.iter().product::<f64>() >= 25.0 - 1e-6, "{x:?}");
    // The duals have AMPL's sign: the active >= row of a minimisation has a positive dual.
    assert!(nums[8] > 0.0, "dual of x1x2x3x4 >= 25: {}", nums[8]);
}

#[test]
fn options_from_the_environment_and_the_command_line() {
    let dir = workdir("opts", &["hs071.nl"]);
    // max_iter from the environment: the solver stops, exit code 3, solve_result_num 400.
    let out = exe()
        .arg(dir.join("hs071.nl"))
        .arg("--json")
        .env("polyfly_nlp_options", "max_iter=2")
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j = json_of(&out);
    assert_eq!(j["status"], "max_iterations");
    assert_eq!(j["iterations"], 2);
    let (_, _, objno) = read_sol(&dir.join("hs071.sol"));
    assert_eq!(objno.1, 400);
    // The command line overrides the environment.
    let out = exe()
        .arg(dir.join("hs071.nl"))
        .arg("--json")
        .arg("max_iter=100")
        .env("polyfly_nlp_options", "max_iter=2")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    // The name Pyomo uses for the variable works too, with "key value" pairs.
    let out = exe()
        .arg(dir.join("hs071.nl"))
        .arg("--json")
        .env("polyfly-nlp_options", "max_iter 1")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3));
    // An unknown option is an error (usage, exit 2), not ignored.
    let out = exe()
        .arg(dir.join("hs071.nl"))
        .arg("no_such_option=1")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no_such_option"));
}

#[test]
fn malformed_and_missing_files_exit_with_code_4_and_say_where() {
    let dir = workdir("bad", &["hs071.nl"]);
    let text = std::fs::read_to_string(dir.join("hs071.nl")).unwrap();
    std::fs::write(
        dir.join("opcode.nl"),
        text.replacen("C0\no2\n", "C0\no999\n", 1),
    )
    .unwrap();
    std::fs::write(dir.join("cut.nl"), &text[..text.len() / 2]).unwrap();
    std::fs::write(
        dir.join("junk.nl"),
        [0x00u8, 0xff, 0x13, 0x37, b'g', b'\n', 0xfe],
    )
    .unwrap();
    for (file, words) in [
        (
            "opcode.nl",
            &["unknown opcode o999", "segment C0", "line 12"][..],
        ),
        ("cut.nl", &["malformed", "byte"][..]),
        ("junk.nl", &["malformed", "header"][..]),
        ("missing.nl", &["cannot read"][..]),
    ] {
        let out = exe().arg(dir.join(file)).arg("--json").output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(4), "{file}: {err}");
        for w in words {
            assert!(err.contains(w), "{file}: {w:?} not in {err}");
        }
        assert!(out.stdout.is_empty(), "{file}: nothing on stdout");
    }
}

#[test]
fn usage_errors_exit_with_code_2() {
    assert_eq!(exe().output().unwrap().status.code(), Some(2));
    assert_eq!(
        exe()
            .arg("x.nl")
            .arg("--bogus")
            .output()
            .unwrap()
            .status
            .code(),
        Some(2)
    );
    assert_eq!(
        exe()
            .arg("x.nl")
            .arg("--solver")
            .arg("knitro")
            .output()
            .unwrap()
            .status
            .code(),
        Some(2)
    );
    if !cfg!(feature = "ipopt") {
        let dir = workdir("noipopt", &["hs071.nl"]);
        let out = exe()
            .arg(dir.join("hs071.nl"))
            .args(["--solver", "ipopt"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains("feature"));
    }
}

#[test]
fn binary_nl_gives_the_same_solution_as_text() {
    let dir = workdir("bin", &["hs071.nl", "hs010.nl"]);
    for stub in ["hs071", "hs010"] {
        let text = dir.join(format!("{stub}.nl"));
        let bin = dir.join(format!("{stub}_b.nl"));
        let out = exe()
            .arg("convert")
            .arg(&text)
            .arg(&bin)
            .arg("--binary")
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(std::fs::read(&bin).unwrap()[0], b'b');
        let a = exe().arg(&text).arg("--json").output().unwrap();
        let b = exe().arg(&bin).arg("--json").output().unwrap();
        let (ja, jb) = (json_of(&a), json_of(&b));
        assert_eq!(ja["objective"], jb["objective"], "{stub}");
        assert_eq!(ja["iterations"], jb["iterations"], "{stub}");
        let (_, xa, _) = read_sol(&dir.join(format!("{stub}.sol")));
        let (_, xb, _) = read_sol(&dir.join(format!("{stub}_b.sol")));
        assert_eq!(xa, xb, "{stub}: .sol files differ");
    }
}

/// maximize −(x − 1)² subject to x ≥ 2 (as a row): x* = 2, objective −1, and the
/// AMPL dual of the row is ∂objective/∂rhs = −2(x* − 1) = −2.
const MAX_NL: &str = "g3 1 1 0\t# problem maxtest
 1 1 1 0 0\t# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0\t# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0\t# network constraints: nonlinear, linear
 0 1 0\t# nonlinear vars in constraints, objectives, both
 0 0 0 1\t# linear network variables; functions; arith, flags
 0 0 0 0 0\t# discrete variables: binary, integer, nonlinear (b,c,o)
 1 0\t# nonzeros in Jacobian, obj. gradient
 0 0\t# max name lengths: constraints, variables
 0 0 0 0 0\t# common exprs: b,c,o,c1,o1
C0
n0
O0 1
o16
o5
o0
v0
n-1
n2
x1
0 5
r
2 2
b
3
k0
J0 1
0 1
";

#[test]
fn maximisation_reports_the_model_objective_and_ampl_duals() {
    let dir = workdir("max", &[]);
    std::fs::write(dir.join("maxtest.nl"), MAX_NL).unwrap();
    let out = exe()
        .arg(dir.join("maxtest"))
        .arg("--json")
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j = json_of(&out);
    assert!((j["objective"].as_f64().unwrap() + 1.0).abs() < 1e-7, "{j}");
    let (_, nums, objno) = read_sol(&dir.join("maxtest.sol"));
    assert_eq!(objno, (0, 0));
    // Options 3 1 1 0, sizes 1 1 1 1, then the dual and the primal.
    assert_eq!(nums.len(), 10);
    assert!((nums[8] + 2.0).abs() < 1e-6, "dual {}", nums[8]);
    assert!((nums[9] - 2.0).abs() < 1e-7, "x {}", nums[9]);
}

/// A gzip-compressed `.nl` file is read as it is (the stub finds `STUB.nl.gz`, the `.sol`
/// goes beside it); `compare` grades against the folder's `reference.json`, says which
/// runs miss the reference, and checks `--time-limit`.
#[test]
fn gzip_files_and_compare_against_a_reference() {
    let dir = workdir("gz", &[]);
    let large = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/nl_large");
    std::fs::copy(large.join("mm_aug3d.nl.gz"), dir.join("mm_aug3d.nl.gz")).unwrap();
    let stub = dir.join("mm_aug3d");
    let out = exe().arg(&stub).arg("--json").output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{out:?}");
    let j = json_of(&out);
    assert_eq!(j["problem"], "mm_aug3d");
    assert!(
        (j["objective"].as_f64().unwrap() - 554.067726).abs() < 1e-3,
        "{j}"
    );
    assert!(
        dir.join("mm_aug3d.sol").exists(),
        "the .sol beside the .nl.gz"
    );

    // a reference that the run meets, and a second file whose reference it misses
    std::fs::copy(large.join("mm_aug3dc.nl.gz"), dir.join("mm_aug3dc.nl.gz")).unwrap();
    let reference = serde_json::json!({
        "mm_aug3d": {"f_ref": 554.067726, "tol": 0.0055},
        "mm_aug3dc": {"f_ref": 1.0, "tol": 1e-5},
    });
    std::fs::write(dir.join("reference.json"), reference.to_string()).unwrap();
    let out = exe()
        .args(["compare", dir.to_str().unwrap(), "--time-limit", "30"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{text}");
    assert!(text.contains("graded"), "{text}");
    assert!(
        text.contains("| mm_aug3d | solved |") && text.contains("| yes |"),
        "{text}"
    );
    assert!(
        text.contains("**no**"),
        "mm_aug3dc misses its reference: {text}"
    );
    assert!(
        text.contains("polyfly: 1 of 2 solved by the grading rule of reference.json"),
        "{text}"
    );

    for bad in ["-1", "0", "nan"] {
        let out = exe()
            .args(["compare", dir.to_str().unwrap(), "--time-limit", bad])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "--time-limit {bad}: {out:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

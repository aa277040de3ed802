//! `polyfly-nlp`: the polyfly interior-point solver as an AMPL solver.
//!
//! ```text
//! polyfly-nlp STUB[.nl] [-AMPL] [--json] [--solver polyfly|ipopt] [--no-sol] [KEY=VALUE ...]
//! polyfly-nlp compare DIR [KEY=VALUE ...]
//! polyfly-nlp convert IN.nl OUT.nl (--text | --binary)
//! ```
//!
//! Reads the `.nl` file, solves it, writes `STUB.sol` (AMPL's solution format)
//! and prints the solver log (or, with `--json`, one JSON object). Options are
//! Ipopt's names (`tol`, `max_iter`, `print_level`, `mu_strategy`, ...) given as
//! `KEY=VALUE` words or in the environment variable `polyfly_nlp_options`
//! (`polyfly-nlp_options` is read too, the name Pyomo uses); the command line wins.
//! `objno=K` picks objective K (1-based, 0 = none; AMPL's convention).
//!
//! Exit codes: 0 solved or acceptable, 3 the solver stopped without a solution,
//! 4 unreadable, malformed or unsupported `.nl` file, 2 usage or invalid option,
//! 1 other errors.
//!
//! The command line is parsed with clap (derive), as `polyfly`'s. AMPL's single-dash
//! `-AMPL` is accepted as such (it is rewritten to the hidden `--AMPL` before
//! parsing); a value that starts with a minus (`bound_push -1`) is an option value,
//! not a flag.

use clap::{Args, Parser, Subcommand, ValueEnum};
use polyfly::nl_run::{
    collect_options, is_nl_file, load, run_file, settings_from_options, stub_name, summary_json,
    usage, write_sol, Fail, RunSummary, Which,
};
use polyfly::solver::ampl::{write_nl, NlFormat};
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The `polyfly` interior-point solver as an AMPL solver: reads STUB.nl, solves it and
/// writes STUB.sol.
#[derive(Debug, Parser)]
#[command(
    name = "polyfly-nlp",
    version,
    disable_version_flag = true,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true,
    allow_negative_numbers = true,
    after_help = "options: Ipopt's names (tol, max_iter, print_level, mu_strategy, acceptable_tol, \
max_wall_time, ...), also read from the environment variable polyfly_nlp_options; objno=K picks \
objective K (1-based)."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Sub>,
    #[command(flatten)]
    solve: SolveArgs,
    /// Print the version.
    #[arg(short = 'v', long = "version", action = clap::ArgAction::Version)]
    version: Option<bool>,
}

/// `polyfly-nlp STUB[.nl] [-AMPL] [--json] [--solver polyfly|ipopt] [--no-sol] [KEY=VALUE ...]`.
#[derive(Debug, Args)]
struct SolveArgs {
    /// The problem: STUB.nl, or STUB when STUB.nl exists.
    #[arg(required = true, value_name = "STUB[.nl]")]
    stub: Option<String>,
    /// Solver options `KEY=VALUE` (or `KEY VALUE`), after those of the environment.
    #[arg(value_name = "KEY=VALUE")]
    options: Vec<String>,
    /// Accepted for AMPL, which calls solvers with `-AMPL`; changes nothing.
    #[arg(long = "AMPL", hide = true)]
    ampl: bool,
    /// Print one JSON object on stdout instead of the log.
    #[arg(long)]
    json: bool,
    /// The solver (ipopt only in a build with the cargo feature `ipopt`).
    #[arg(long, value_enum, default_value_t = WhichArg::Polyfly)]
    solver: WhichArg,
    /// Do not write STUB.sol.
    #[arg(long)]
    no_sol: bool,
}

#[derive(Debug, Subcommand)]
enum Sub {
    /// Solve every .nl (or .nl.gz) file of DIR with polyfly (and Ipopt, in a build
    /// with the `ipopt` feature) and print a Markdown table; with a DIR/reference.json
    /// (the test sets' format), every run is graded against it as well.
    Compare {
        /// The directory of .nl files.
        dir: String,
        /// Wall-clock limit per problem and solver, in seconds (polyfly's
        /// `max_wall_time`, Ipopt's `max_cpu_time`).
        #[arg(long, value_name = "SECONDS")]
        time_limit: Option<f64>,
        /// Solver options `KEY=VALUE` (or `KEY VALUE`) for every file.
        #[arg(value_name = "KEY=VALUE")]
        options: Vec<String>,
    },
    /// Rewrite an .nl file in the text (`g`) or binary (`b`) format.
    Convert {
        /// The .nl file to read.
        input: String,
        /// The .nl file to write.
        output: String,
        /// Write the text format.
        #[arg(long, conflicts_with = "binary", required_unless_present = "binary")]
        text: bool,
        /// Write the binary format.
        #[arg(long)]
        binary: bool,
    },
}

/// Which solver runs the problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum WhichArg {
    /// The workspace's interior-point solver.
    Polyfly,
    /// Ipopt (MUMPS), in a build with the cargo feature `ipopt`.
    Ipopt,
}

impl WhichArg {
    fn which(self) -> Which {
        match self {
            WhichArg::Polyfly => Which::Polyfly,
            WhichArg::Ipopt => Which::Ipopt,
        }
    }
}

fn solve_command(args: &SolveArgs) -> Result<u8, Fail> {
    let (json, write_sol_file, which) = (args.json, !args.no_sol, args.solver.which());
    let rest = &args.options;
    let stub = args.stub.as_deref().ok_or_else(|| usage("missing STUB"))?;
    let mut path = PathBuf::from(stub);
    if !path.exists() && !is_nl_file(&path) {
        // AMPL's stub: STUB.nl, or the compressed STUB.nl.gz
        path = PathBuf::from(format!("{stub}.nl"));
        let gz = PathBuf::from(format!("{stub}.nl.gz"));
        if !path.exists() && gz.exists() {
            path = gz;
        }
    }
    let opts = collect_options(rest)?;
    let (model, s) = run_file(&path, which, &opts, json)?;
    if write_sol_file {
        write_sol(&path, &model, &s)?;
    }
    if json {
        println!("{}", summary_json(&s));
    } else {
        println!("\npolyfly-nlp ({}): {}", which.name(), s.outcome.message());
        println!(
            "objective {:.10e}, {} iterations, {:.3} s",
            s.objective, s.iterations, s.solve_time_s
        );
    }
    Ok(if s.outcome.is_success() { 0 } else { 3 })
}

fn convert_command(input: &str, output: &str, format: NlFormat) -> Result<u8, Fail> {
    let model = load(Path::new(input))?;
    std::fs::write(output, write_nl(&model, format)).map_err(|e| Fail {
        code: 1,
        message: format!("polyfly-nlp: cannot write {output}: {e}"),
    })?;
    Ok(0)
}

/// Geometric mean of positive numbers (each shifted by `shift` to tolerate zeros).
fn geometric_mean(v: &[f64], shift: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    (v.iter().map(|x| (x + shift).ln()).sum::<f64>() / v.len() as f64).exp() - shift
}

/// The grading rule of the test sets' `reference.json` (tests/data/nl/README.md): a
/// success status, |objective − v| ≤ tol for v = f_ref or any f_alt, and the
/// constraint violation ≤ max_viol where given.
fn graded_solved(s: &RunSummary, entry: &serde_json::Value) -> bool {
    let Some(tol) = entry.get("tol").and_then(serde_json::Value::as_f64) else {
        return false;
    };
    let mut refs: Vec<f64> = entry
        .get("f_ref")
        .and_then(serde_json::Value::as_f64)
        .into_iter()
        .collect();
    if let Some(alt) = entry.get("f_alt").and_then(serde_json::Value::as_array) {
        refs.extend(alt.iter().filter_map(serde_json::Value::as_f64));
    }
    let viol_ok = entry
        .get("max_viol")
        .and_then(serde_json::Value::as_f64)
        .is_none_or(|mv| s.constraint_violation <= mv);
    s.outcome.is_success() && viol_ok && refs.iter().any(|v| (s.objective - v).abs() <= tol)
}

/// DIR/reference.json, if there is one (an error if it exists but is unreadable).
fn read_reference(dir: &str) -> Result<Option<serde_json::Map<String, serde_json::Value>>, Fail> {
    let path = Path::new(dir).join("reference.json");
    if !path.exists() {
        return Ok(None);
    }
    let fail = |e: String| Fail {
        code: 1,
        message: format!("polyfly-nlp: {}: {e}", path.display()),
    };
    let text = std::fs::read_to_string(&path).map_err(|e| fail(e.to_string()))?;
    match serde_json::from_str::<serde_json::Value>(&text).map_err(|e| fail(e.to_string()))? {
        serde_json::Value::Object(map) => Ok(Some(map)),
        _ => Err(fail("not a JSON object".into())),
    }
}

fn compare_command(dir: &str, time_limit: Option<f64>, options: &[String]) -> Result<u8, Fail> {
    let opts = collect_options(options)?;
    if let Some(t) = time_limit {
        if !(t > 0.0 && t.is_finite()) {
            return Err(usage(&format!(
                "--time-limit {t}: must be a positive number of seconds"
            )));
        }
    }
    let reference = read_reference(dir)?;
    // Check the options once, before any problem runs: a bad option is an error of
    // the command, not a row of "error" cells (objno is the driver's, not the solver's).
    let solver_opts: Vec<(String, String)> =
        opts.iter().filter(|(k, _)| k != "objno").cloned().collect();
    settings_from_options(&solver_opts)?;
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Fail {
            code: 1,
            message: format!("polyfly-nlp: cannot read {dir}: {e}"),
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| is_nl_file(p))
        .collect();
    files.sort();
    let solvers: Vec<Which> = if cfg!(feature = "ipopt") {
        vec![Which::Polyfly, Which::Ipopt]
    } else {
        vec![Which::Polyfly]
    };
    if !cfg!(feature = "ipopt") {
        eprintln!("note: built without the `ipopt` feature; only polyfly runs");
    }
    let graded = reference.is_some();
    print!("| problem |");
    for w in &solvers {
        print!(
            " {0} status | {0} objective | {0} iter | {0} time s |",
            w.name()
        );
        if graded {
            print!(" {} graded |", w.name());
        }
    }
    println!();
    print!("|---|");
    for _ in &solvers {
        print!("---|---|---|---|");
        if graded {
            print!("---|");
        }
    }
    println!();
    // the time limit in each solver's own option
    let solver_options: Vec<Vec<(String, String)>> = solvers
        .iter()
        .map(|w| {
            let mut o = opts.clone();
            if let Some(t) = time_limit {
                let key = match w {
                    Which::Polyfly => "max_wall_time",
                    Which::Ipopt => "max_cpu_time",
                };
                // a decimal point: Ipopt reads "60" as an integer and refuses it
                o.push((key.into(), format!("{t:?}")));
            }
            o
        })
        .collect();
    let mut success = vec![0usize; solvers.len()];
    let mut ratios_it = Vec::new();
    let mut ratios_t = Vec::new();
    for f in &files {
        let name = stub_name(f);
        let entry = reference.as_ref().and_then(|r| r.get(&name));
        print!("| {name} |");
        let mut runs = Vec::new();
        for (k, &w) in solvers.iter().enumerate() {
            match run_file(f, w, &solver_options[k], true) {
                Ok((_, s)) => {
                    // solved: graded against the reference where there is one
                    let solved = match (graded, entry) {
                        (true, Some(e)) => graded_solved(&s, e),
                        (true, None) => false,
                        (false, _) => s.outcome.is_success(),
                    };
                    if solved {
                        success[k] += 1;
                    }
                    print!(
                        " {} | {:.8e} | {} | {:.4} |",
                        s.status, s.objective, s.iterations, s.solve_time_s
                    );
                    if graded {
                        let cell = match entry {
                            Some(_) if solved => "yes",
                            Some(_) => "**no**",
                            None => "no reference",
                        };
                        print!(" {cell} |");
                    }
                    runs.push(Some((s, solved)));
                }
                Err(e) => {
                    print!(" error: {} | | | |", e.message.lines().next().unwrap_or(""));
                    if graded {
                        print!(" **no** |");
                    }
                    runs.push(None);
                }
            }
        }
        println!();
        if let [Some((a, a_ok)), Some((b, b_ok))] = runs.as_slice() {
            if *a_ok && *b_ok {
                ratios_it.push((a.iterations.max(1) as f64, b.iterations.max(1) as f64));
                ratios_t.push((a.solve_time_s, b.solve_time_s));
            }
        }
    }
    println!();
    let rule = if graded {
        "solved by the grading rule of reference.json"
    } else {
        "solved or acceptable"
    };
    for (k, w) in solvers.iter().enumerate() {
        println!("{}: {} of {} {rule}", w.name(), success[k], files.len());
    }
    if !ratios_it.is_empty() {
        let gi_a = geometric_mean(&ratios_it.iter().map(|r| r.0).collect::<Vec<_>>(), 0.0);
        let gi_b = geometric_mean(&ratios_it.iter().map(|r| r.1).collect::<Vec<_>>(), 0.0);
        let gt_a = geometric_mean(&ratios_t.iter().map(|r| r.0).collect::<Vec<_>>(), 0.0);
        let gt_b = geometric_mean(&ratios_t.iter().map(|r| r.1).collect::<Vec<_>>(), 0.0);
        println!(
            "on the {} problems both solve: geometric-mean iterations polyfly {:.2} / ipopt {:.2} = {:.3}; \
             geometric-mean time polyfly {:.4} s / ipopt {:.4} s = {:.3}",
            ratios_it.len(),
            gi_a,
            gi_b,
            gi_a / gi_b,
            gt_a,
            gt_b,
            gt_a / gt_b
        );
    }
    Ok(0)
}

/// The command line with AMPL's `-AMPL` spelled `--AMPL`, the flag clap knows.
fn clap_args(args: impl IntoIterator<Item = OsString>) -> Vec<OsString> {
    args.into_iter()
        .map(|a| if a == "-AMPL" { "--AMPL".into() } else { a })
        .collect()
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse_from(clap_args(std::env::args_os())) {
        Ok(cli) => cli,
        Err(e) => {
            // Help and version go to stdout (exit 0), errors to stderr (exit 2).
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let result = match &cli.command {
        Some(Sub::Compare {
            dir,
            time_limit,
            options,
        }) => compare_command(dir, *time_limit, options),
        Some(Sub::Convert {
            input,
            output,
            binary,
            ..
        }) => {
            let format = if *binary {
                NlFormat::Binary
            } else {
                NlFormat::Text
            };
            convert_command(input, output, format)
        }
        None => solve_command(&cli.solve),
    };
    match result {
        Ok(code) => ExitCode::from(code),
        Err(f) => {
            eprintln!("{}", f.message);
            ExitCode::from(f.code)
        }
    }
}

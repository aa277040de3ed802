//! Observability: the Ipopt-style iteration table, the per-iteration
//! [`IterationRecord`], and the [`Observer`] hook that can stop a solve.

use std::io::Write;
use std::ops::ControlFlow;

/// Ipopt's one-letter tag after `alpha_pr`, saying how the step was accepted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StepTag {
    /// Iteration 0 (no step yet).
    None,
    /// f-type step (Armijo on the barrier objective).
    FType,
    /// f-type step after a second-order correction.
    FTypeSoc,
    /// h-type step (reduces the constraint violation).
    HType,
    /// h-type step after a second-order correction.
    HTypeSoc,
    /// Tiny step accepted without line search.
    Tiny,
    /// Step without line search (`accept_every_trial_step`).
    NoLineSearch,
    /// The point returned by the restoration phase.
    Restoration,
    /// Watchdog trial step.
    Watchdog,
    /// Soft restoration step (reduces the primal-dual error; the filter did not
    /// accept it).
    SoftRestoration,
    /// Soft restoration step that the filter accepted too (ends the soft phase).
    SoftRestorationAccepted,
}

impl StepTag {
    /// The letter Ipopt prints (`' '` for none).
    pub fn letter(self) -> char {
        match self {
            StepTag::None => ' ',
            StepTag::FType => 'f',
            StepTag::FTypeSoc => 'F',
            StepTag::HType => 'h',
            StepTag::HTypeSoc => 'H',
            StepTag::Tiny => 't',
            StepTag::NoLineSearch => 'n',
            StepTag::Restoration => 'R',
            StepTag::Watchdog => 'w',
            StepTag::SoftRestoration => 's',
            StepTag::SoftRestorationAccepted => 'S',
        }
    }
}

/// One row of the iteration table (Ipopt's columns).
#[derive(Clone, Debug, PartialEq)]
pub struct IterationRecord {
    /// Iteration number.
    pub iter: usize,
    /// Whether this is a restoration-phase iteration (printed with an `r`).
    pub restoration: bool,
    /// Unscaled objective f(x) (in restoration: the restoration objective).
    pub objective: f64,
    /// Unscaled constraint violation (∞-norm).
    pub inf_pr: f64,
    /// Scaled dual infeasibility (∞-norm).
    pub inf_du: f64,
    /// Barrier parameter μ.
    pub mu: f64,
    /// ∞-norm of the primal step (x and slacks).
    pub d_norm: f64,
    /// Hessian regularization δw, if any.
    pub regularization: Option<f64>,
    /// Dual step size.
    pub alpha_du: f64,
    /// Primal step size.
    pub alpha_pr: f64,
    /// How the step was accepted.
    pub step_tag: StepTag,
    /// Line-search trial points evaluated.
    pub ls_trials: u32,
}

/// Called once per iteration; returning `ControlFlow::Break(())` stops the solve with
/// [`crate::SolveStatus::UserRequestedStop`].
pub trait Observer {
    /// Sees the row that was just completed.
    fn on_iteration(&mut self, record: &IterationRecord) -> ControlFlow<()>;
}

impl<F: FnMut(&IterationRecord) -> ControlFlow<()>> Observer for F {
    fn on_iteration(&mut self, record: &IterationRecord) -> ControlFlow<()> {
        self(record)
    }
}

/// Where the iteration table and summary go.
#[derive(Default)]
pub enum OutputSink {
    /// Standard output (through `print!`, so test harnesses capture it).
    #[default]
    Stdout,
    /// Any writer (a file, a buffer, ...).
    Writer(Box<dyn Write + Send>),
    /// Nothing.
    None,
}

impl std::fmt::Debug for OutputSink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OutputSink::Stdout => f.write_str("Stdout"),
            OutputSink::Writer(_) => f.write_str("Writer(..)"),
            OutputSink::None => f.write_str("None"),
        }
    }
}

/// The table printer (internal).
#[derive(Debug, Default)]
pub(crate) struct Logger {
    pub(crate) sink: OutputSink,
    pub(crate) print_level: u8,
    lines_since_header: usize,
}

impl Logger {
    pub(crate) fn new(sink: OutputSink, print_level: u8) -> Self {
        Logger {
            sink,
            print_level,
            lines_since_header: 0,
        }
    }

    /// Writes text if `level <= print_level`. Write errors are ignored: logging
    /// must never stop a solve.
    pub(crate) fn write(&mut self, level: u8, text: &str) {
        if level > self.print_level {
            return;
        }
        match &mut self.sink {
            OutputSink::Stdout => print!("{text}"),
            OutputSink::Writer(w) => {
                let _ = w.write_all(text.as_bytes());
            }
            OutputSink::None => {}
        }
    }

    pub(crate) fn flush(&mut self) {
        if let OutputSink::Writer(w) = &mut self.sink {
            let _ = w.flush();
        }
    }

    /// One table row, with the column header every 10 rows (as Ipopt).
    pub(crate) fn iteration(&mut self, r: &IterationRecord) {
        if self.print_level < 5 {
            return;
        }
        if self.lines_since_header % 10 == 0 {
            self.write(
                5,
                "iter    objective    inf_pr   inf_du lg(mu)  ||d||  lg(rg) alpha_du alpha_pr  ls\n",
            );
        }
        self.lines_since_header += 1;
        let rg = match r.regularization {
            Some(d) if d > 0.0 => format!("{:5.1}", d.log10()),
            _ => "    -".to_string(),
        };
        let line = format!(
            "{:4}{} {:>14} {:>8} {:>8} {:5.1} {:>8} {} {:>8} {:>8}{}{:3}\n",
            r.iter,
            if r.restoration { 'r' } else { ' ' },
            sci(r.objective, 7),
            sci(r.inf_pr, 2),
            sci(r.inf_du, 2),
            if r.mu > 0.0 {
                r.mu.log10()
            } else {
                f64::NEG_INFINITY
            },
            sci(r.d_norm, 2),
            rg,
            sci(r.alpha_du, 2),
            sci(r.alpha_pr, 2),
            r.step_tag.letter(),
            r.ls_trials
        );
        self.write(5, &line);
    }
}

/// C-style scientific notation (`1.2345000e+01`), as Ipopt prints it.
pub(crate) fn sci(v: f64, precision: usize) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let s = format!("{:.*e}", precision, v);
    match s.split_once('e') {
        Some((mantissa, exp)) => {
            let (sign, digits) = match exp.strip_prefix('-') {
                Some(d) => ('-', d),
                None => ('+', exp),
            };
            format!("{mantissa}e{sign}{digits:0>2}")
        }
        None => s,
    }
}

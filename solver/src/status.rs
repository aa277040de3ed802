//! Outcome of a solve ([`SolveStatus`]) and the errors that prevent one ([`SetupError`]).

use crate::settings::SettingsError;
use thiserror::Error;

/// How a solve ended. `solve()` always returns one of these, never panics.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum SolveStatus {
    /// The optimality error fell below `tol` and the unscaled tolerances hold.
    Solved,
    /// `acceptable_iter` consecutive iterates met the acceptable tolerances.
    SolvedToAcceptableLevel,
    /// `max_iter` reached.
    MaxIterations,
    /// `max_wall_time` reached.
    MaxWallTime,
    /// The observer asked to stop.
    UserRequestedStop,
    /// The restoration phase converged to a stationary point of the constraint
    /// violation that is not feasible: the problem is (locally) infeasible.
    LocalInfeasibility,
    /// ‖x‖∞ exceeded `diverging_iterates_tol` (the problem is probably unbounded).
    DivergingIterates,
    /// The search direction became too small to make progress.
    SearchDirectionTooSmall,
    /// The restoration phase could not find a point acceptable to the filter.
    RestorationFailed,
    /// The KKT system could not be solved (inertia correction exhausted, non-finite values).
    ErrorInStepComputation,
    /// A problem callback failed at a point the solver could not back off from
    /// (the start point, or the Hessian at an accepted point).
    EvaluationError,
}

impl SolveStatus {
    /// Every status, in declaration order.
    pub const ALL: [SolveStatus; 11] = [
        SolveStatus::Solved,
        SolveStatus::SolvedToAcceptableLevel,
        SolveStatus::MaxIterations,
        SolveStatus::MaxWallTime,
        SolveStatus::UserRequestedStop,
        SolveStatus::LocalInfeasibility,
        SolveStatus::DivergingIterates,
        SolveStatus::SearchDirectionTooSmall,
        SolveStatus::RestorationFailed,
        SolveStatus::ErrorInStepComputation,
        SolveStatus::EvaluationError,
    ];

    /// The variant's name (`Solved`, `MaxIterations`, ...), stable for serialising a
    /// status; [`SolveStatus::from_name`] reads it back.
    pub fn name(self) -> &'static str {
        match self {
            SolveStatus::Solved => "Solved",
            SolveStatus::SolvedToAcceptableLevel => "SolvedToAcceptableLevel",
            SolveStatus::MaxIterations => "MaxIterations",
            SolveStatus::MaxWallTime => "MaxWallTime",
            SolveStatus::UserRequestedStop => "UserRequestedStop",
            SolveStatus::LocalInfeasibility => "LocalInfeasibility",
            SolveStatus::DivergingIterates => "DivergingIterates",
            SolveStatus::SearchDirectionTooSmall => "SearchDirectionTooSmall",
            SolveStatus::RestorationFailed => "RestorationFailed",
            SolveStatus::ErrorInStepComputation => "ErrorInStepComputation",
            SolveStatus::EvaluationError => "EvaluationError",
        }
    }

    /// The status of a [`SolveStatus::name`].
    pub fn from_name(name: &str) -> Option<SolveStatus> {
        SolveStatus::ALL.into_iter().find(|s| s.name() == name)
    }

    /// `Solved` or `SolvedToAcceptableLevel`.
    pub fn is_success(self) -> bool {
        matches!(
            self,
            SolveStatus::Solved | SolveStatus::SolvedToAcceptableLevel
        )
    }
    /// Only `SolvedToAcceptableLevel`.
    pub fn is_acceptable(self) -> bool {
        matches!(self, SolveStatus::SolvedToAcceptableLevel)
    }
    /// Ipopt's EXIT message for this status.
    pub fn message(self) -> &'static str {
        match self {
            SolveStatus::Solved => "Optimal Solution Found.",
            SolveStatus::SolvedToAcceptableLevel => "Solved To Acceptable Level.",
            SolveStatus::MaxIterations => "Maximum Number of Iterations Exceeded.",
            SolveStatus::MaxWallTime => "Maximum wallclock time exceeded.",
            SolveStatus::UserRequestedStop => {
                "Stopping optimization at current point as requested by user."
            }
            SolveStatus::LocalInfeasibility => {
                "Converged to a point of local infeasibility. Problem may be infeasible."
            }
            SolveStatus::DivergingIterates => "Iterates diverging; problem might be unbounded.",
            SolveStatus::SearchDirectionTooSmall => "Search Direction is becoming Too Small.",
            SolveStatus::RestorationFailed => "Restoration Failed!",
            SolveStatus::ErrorInStepComputation => "Error in step computation!",
            SolveStatus::EvaluationError => {
                "Invalid number in NLP function or derivative detected."
            }
        }
    }
}

impl std::fmt::Display for SolveStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.message())
    }
}

/// Why a solver could not be set up ("could not run"): the problem data are inconsistent.
#[derive(Clone, Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum SetupError {
    /// An invalid setting.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// A vector returned by the problem has the wrong length or a pattern is malformed.
    #[error("{what}: {detail}")]
    Dimension {
        /// Which piece of data.
        what: &'static str,
        /// What is wrong.
        detail: String,
    },
    /// A sparsity pattern entry is out of range or (for the Hessian) above the diagonal.
    #[error("{which} pattern entry {index} = ({row}, {col}): {reason}")]
    Pattern {
        /// `"Jacobian"` or `"Hessian"`.
        which: &'static str,
        /// Position of the entry in the pattern.
        index: usize,
        /// Its row.
        row: usize,
        /// Its column.
        col: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// A bound is NaN or lower > upper.
    #[error("{which} bound {index}: [{lower}, {upper}] {reason}")]
    Bounds {
        /// `"variable"` or `"constraint"`.
        which: &'static str,
        /// Index of the variable or row.
        index: usize,
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// The start point has a non-finite entry.
    #[error("initial point x[{index}] = {value} is not finite")]
    InitialPoint {
        /// Index of the entry.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The linear solver rejected the KKT pattern.
    #[error("KKT analysis failed: {0}")]
    LinearSolver(String),
}

#[cfg(test)]
mod name_tests {
    use super::SolveStatus;

    #[test]
    fn every_status_name_reads_back() {
        for s in SolveStatus::ALL {
            assert_eq!(SolveStatus::from_name(s.name()), Some(s));
            assert_eq!(s.name(), format!("{s:?}"));
        }
        assert_eq!(SolveStatus::from_name("solved"), None);
    }
}

//! # polyfly-solver
//!
//! A pure-Rust primal-dual interior-point solver for nonlinear programs
//!
//! ```text
//! min f(x)  s.t.  g_l ≤ g(x) ≤ g_u,  x_l ≤ x ≤ x_u
//! ```
//!
//! following Wächter & Biegler (2006), the algorithm of Ipopt: barrier subproblems,
//! a filter line search with second-order corrections, inertia correction of the
//! KKT matrix, and a feasibility restoration phase. The KKT systems are solved by a
//! sparse LDLᵀ factorization on `faer`; derivatives can come from the forward-mode
//! automatic differentiation of the [`ad`] module (the `polyfly-ad` crate, re-exported),
//! and [`block`] builds an NLP from small scalar-generic blocks.

pub use polyfly_ad as ad;
pub mod ampl;
pub mod block;
pub mod linalg;
pub mod problem;

pub use problem::{EvalError, InitialMultipliers, NlpDims, NlpProblem, SparsityPattern};

pub mod ipm;
pub mod log;
pub mod settings;
pub mod solution;
pub mod status;

pub use ipm::{LinearSolverFactory, Solver};
pub use log::{IterationRecord, Observer, OutputSink, StepTag};
pub use settings::{
    AdaptiveMuGlobalization, LinearSolver, MuOracle, MuStrategy, NlpScalingMethod, OptionInfo,
    OptionRange, OptionValue, Settings, SettingsError,
};
pub use solution::{SolveResult, SolveStats};
pub use status::{SetupError, SolveStatus};

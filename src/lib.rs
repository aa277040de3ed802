//! # polyfly
//!
//! Time-optimal, collision-free trajectory planning for a quadrotor carrying a
//! cable-suspended payload (the PolyFly method), on a pure-Rust interior-point NLP
//! solver. This crate re-exports the workspace crates and holds the binaries.

pub use polyfly_ad as ad;
pub use polyfly_autotrans as autotrans;
pub use polyfly_dynamics as dynamics;
pub use polyfly_geometry as geometry;
pub use polyfly_planner as planner;
pub use polyfly_solver as solver;
pub use polyfly_viz as viz;

pub mod backend;
pub mod benchmark;
pub mod nl_run;
pub mod plan_run;

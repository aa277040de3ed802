//! # polyfly-planner
//!
//! The PolyFly planner: the fastest collision-free trajectory of a quadrotor with a
//! cable-suspended payload through a scene of convex polytopes, with the quadrotor,
//! the cable and the payload as three separate boxes and the quadrotor box turned by
//! its attitude.

pub mod scene;

pub mod bench;
pub mod clearance;
pub mod guess;
pub mod multistart;
pub mod nlp;
pub mod output;
pub mod plan;
pub mod receding;
pub mod session;
pub mod warm_start;

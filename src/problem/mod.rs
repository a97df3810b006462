//! A planning problem: a space, a validity checker, start, goal and parameters.

mod params;
mod planning_problem;

pub use params::{ModeDistance, MotionCheck, PlannerParams};
pub use planning_problem::{Path, Problem};

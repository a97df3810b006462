//! A planning problem: a space, a validity checker, start, goal and parameters.

mod params;
mod problem;

pub use params::PlannerParams;
pub use problem::{Path, Problem};

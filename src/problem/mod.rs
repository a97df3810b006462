//! A planning problem: a space, a validity checker, start, goal and parameters.

mod params;
mod planning_problem;
mod seed_planner;

pub use params::{ModeDistance, MotionCheck, PlannerParams};
pub use planning_problem::{Path, Problem};
pub use seed_planner::SeedPlanner;

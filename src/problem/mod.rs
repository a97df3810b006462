//! A planning problem: a space, a validity checker, start, goal and parameters.

mod collision_models;
#[cfg(test)]
pub(crate) mod fixtures;
mod params;
mod planning_problem;
mod seed_planner;

pub use collision_models::{Certifier, CollisionModels};
pub use params::{InterfaceRule, ModeDistance, MotionCheck, PlannerParams};
pub use planning_problem::{Path, Problem};
pub use seed_planner::SeedPlanner;

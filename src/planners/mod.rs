//! Single-query planners that find one start→goal path quickly (to seed the mode
//! database, and to compare time to a first path with other planners).

mod rrt_connect;

pub use rrt_connect::RrtConnect;
// The parameter naming a planner is part of the problem (below the planners).
pub use crate::problem::SeedPlanner;

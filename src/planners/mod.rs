//! Single-query planners that find one start→goal path quickly (to seed the mode
//! database, and to compare time to a first path with other planners).

mod rrt_connect;
mod seed_planner;

pub use rrt_connect::RrtConnect;
pub use seed_planner::SeedPlanner;

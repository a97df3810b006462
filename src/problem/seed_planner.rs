//! [`SeedPlanner`]: which single-query planner the estimator runs before the roadmap.

use serde::{Deserialize, Serialize};

/// The planner that seeds the mode database with a first start→goal path before the
/// sparse roadmap starts (`planner.seed_planner` in problem files).
///
/// The default is [`SeedPlanner::RrtConnect`]: it usually finds a path in milliseconds,
/// long before the roadmap closes its first start→goal path, so an interrupted run
/// still returns a path. The path is proposed to the database like any roadmap path
/// (optimized, merged when equivalent), and the roadmap still grows to its M failures,
/// so the modes found are those of the roadmap plus possibly the seed's.
///
/// ```
/// use pathmodes::planners::SeedPlanner;
/// assert_eq!(SeedPlanner::default(), SeedPlanner::RrtConnect);
/// let p: SeedPlanner = serde_json::from_str("\"none\"").unwrap();
/// assert_eq!(p, SeedPlanner::None);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SeedPlanner {
    /// Bidirectional RRT ([`RrtConnect`](crate::planners::RrtConnect)).
    #[default]
    RrtConnect,
    /// No seed: the first path comes from the roadmap.
    None,
}

//! [`RoadmapDefaults`]: the sparse roadmap's Δ, M, interface rule and sampling rate a
//! space gives a problem that sets none of them.

use serde::{Deserialize, Serialize};

/// Which vertices the sparse roadmap's interface rule joins (see
/// [`PlannerParams::interface`](crate::problem::PlannerParams::interface)).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InterfaceRule {
    /// The two nearest vertices visible from a sample, when they share no edge (SPARS).
    Vertices,
    /// The two nearest guards (start, goal and the vertices of the coverage rule)
    /// visible from a sample, once per pair: the number of interfaces is bounded by the
    /// guards', so the rule stops firing once coverage has.
    Guards,
}

/// A space's defaults for the roadmap's parameters (see
/// [`StateSpace::default_roadmap`](super::StateSpace::default_roadmap)); a problem's
/// `[planner]` keys of the same names override each.
///
/// ```
/// use pathmodes::space::{InterfaceRule, RoadmapDefaults};
/// let paper = RoadmapDefaults::PAPER;
/// assert_eq!((paper.delta_fraction, paper.max_failures), (0.1, 5000));
/// assert_eq!(paper.interface, InterfaceRule::Vertices);
/// assert_eq!(paper.samples_per_iteration, 1);
/// let arms = RoadmapDefaults::HIGH_DIMENSIONAL_ARM;
/// assert_eq!(arms.interface, InterfaceRule::Guards);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadmapDefaults {
    /// Δ as a fraction of the space's maximum extent.
    pub delta_fraction: f64,
    /// M: consecutive failed samples after which the roadmap has converged.
    pub max_failures: u64,
    /// Which vertices the interface rule joins.
    pub interface: InterfaceRule,
    /// Roadmap samples per optimizer iteration in a round of the estimator.
    pub samples_per_iteration: u64,
}

impl RoadmapDefaults {
    /// The paper's values (its appendix table: Δ = 0.1 of the extent, M = 5000), the
    /// interface rule of SPARS on every vertex, one sample per optimizer iteration: the
    /// default of every space but the arms of more than
    /// [`HIGH_DIMENSIONAL_JOINTS`] − 1 joints.
    pub const PAPER: RoadmapDefaults = RoadmapDefaults {
        delta_fraction: 0.1,
        max_failures: 5000,
        interface: InterfaceRule::Vertices,
        samples_per_iteration: 1,
    };

    /// Arms of [`HIGH_DIMENSIONAL_JOINTS`] or more joints (the Panda's 7, the UR5's 6),
    /// chosen by measurement on the MotionBenchMaker problems (`docs/stability.md`): with
    /// the paper's values no Panda run of 30 s converged (the interface rule between
    /// connectors kept adding a vertex every few samples, and with 10 000 vertices the
    /// modes never settled). Interfaces between guards only, Δ = 0.3 of the extent,
    /// M = 500 and 20 samples per optimizer iteration (an arm's optimizer iteration
    /// costs about a hundred samples) end most runs converged within seconds.
    pub const HIGH_DIMENSIONAL_ARM: RoadmapDefaults = RoadmapDefaults {
        delta_fraction: 0.3,
        max_failures: 500,
        interface: InterfaceRule::Guards,
        samples_per_iteration: 20,
    };
}

/// Arms with at least this many joints in their planning group take
/// [`RoadmapDefaults::HIGH_DIMENSIONAL_ARM`]; smaller ones (the repository's planar and
/// three-joint arms, whose worlds were measured with them) keep the paper's.
pub const HIGH_DIMENSIONAL_JOINTS: usize = 5;

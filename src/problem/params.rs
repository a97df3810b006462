//! The estimator's parameters, with the paper's values as defaults.

use super::SeedPlanner;
use crate::distance::Equivalence;
use crate::error::{Error, Result};
pub use crate::space::InterfaceRule;
use serde::{Deserialize, Serialize};

/// Parameters of multi-mode estimation. Defaults are those of the paper (its appendix
/// table), with the stretch rule off as in the authors' code.
///
/// ```
/// use pathmodes::problem::PlannerParams;
/// let p = PlannerParams::default();
/// // Δ, M, ε and ε_E come from the space unless given (see `Problem::max_failures`,
/// // `Problem::epsilon`).
/// assert_eq!(p.max_failures, None);
/// assert_eq!(p.epsilon, None);
/// assert!(p.validate().is_ok());
/// let both = PlannerParams { epsilon: Some(0.3), epsilon_fraction: Some(0.02), ..p };
/// assert!(both.validate().is_err());
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerParams {
    /// Seed of the random number generator.
    pub seed: u64,
    /// Visibility radius Δ of the sparse roadmap, as a fraction of the space's maximum
    /// extent; the space's default when absent
    /// ([`StateSpace::default_roadmap`](crate::space::StateSpace::default_roadmap): the
    /// paper's 0.1, 0.3 for arms of many joints). Results carry the resolved value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub delta_fraction: Option<f64>,
    /// M: the roadmap has converged after this many consecutive samples that added
    /// nothing; the space's default when absent (the paper's 5000, 500 for arms of many
    /// joints).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_failures: Option<u64>,
    /// Which vertices the roadmap's interface rule joins: `"vertices"` (SPARS: the two
    /// nearest visible vertices of the sample, the paper's roadmap) or `"guards"` (the
    /// two nearest visible guards, each pair once: connectors make no new interfaces, as
    /// in the visibility roadmap of Siméon et al.); the space's default when absent
    /// (`"guards"` for arms of many joints, where with `"vertices"` the rule never stops
    /// firing).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interface: Option<InterfaceRule>,
    /// Roadmap samples drawn per optimizer iteration in each round of the estimator (the
    /// paper's loop draws one); the space's default when absent (1, 20 for arms of many
    /// joints, whose optimizer iterations cost far more than a sample). A count, never
    /// a time: the modes found stay the same at any number of threads.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub samples_per_iteration: Option<u64>,
    /// Stretch factor t of the roadmap's quality rule; 0 turns the rule off.
    pub stretch: f64,
    /// ε: two paths whose Hausdorff distance is below this are the same mode, in the
    /// units of the mode distance (see [`mode_distance`](Self::mode_distance)). Absolute
    /// when given; when absent (the default), `epsilon_fraction` × the extent of what the
    /// mode distance measures, or the space's own default (see
    /// [`Problem::epsilon`](crate::problem::Problem::epsilon)). Results carry the
    /// resolved value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epsilon: Option<f64>,
    /// ε as a fraction of the extent of what the mode distance measures (the diagonal of
    /// a rigid body's position bounds, the diameter of an arm's keypoints' reach, the
    /// space's maximum extent under the state metric); the space's default when absent
    /// ([`StateSpace::default_tolerances`]: [`DEFAULT_EPSILON_FRACTION`], arms
    /// [`ARM_EPSILON_FRACTION`] or [`ARM_STATE_EPSILON_FRACTION`], the paper's absolute
    /// ε = 0.3 on its surfaces). Not
    /// together with `epsilon`.
    ///
    /// [`StateSpace::default_tolerances`]: crate::space::StateSpace::default_tolerances
    /// [`DEFAULT_EPSILON_FRACTION`]: crate::space::DEFAULT_EPSILON_FRACTION
    /// [`ARM_EPSILON_FRACTION`]: crate::space::ARM_EPSILON_FRACTION
    /// [`ARM_STATE_EPSILON_FRACTION`]: crate::space::ARM_STATE_EPSILON_FRACTION
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epsilon_fraction: Option<f64>,
    /// ε_E: a cost change at most this large counts as "no change". Absolute when given;
    /// when absent (the default), `epsilon_e_fraction` × the mode's cost, or the space's
    /// own default (see [`Problem::epsilon_e`](crate::problem::Problem::epsilon_e)).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epsilon_e: Option<f64>,
    /// ε_E as a fraction of the mode's cost (where its current run of stable iterations
    /// began); the space's default when absent ([`DEFAULT_EPSILON_E_FRACTION`], the
    /// paper's absolute ε_E = 0.01 on its surfaces). Not together with `epsilon_e`.
    ///
    /// [`DEFAULT_EPSILON_E_FRACTION`]: crate::space::DEFAULT_EPSILON_E_FRACTION
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epsilon_e_fraction: Option<f64>,
    /// N_E: a mode has converged after this many consecutive iterations without change.
    pub n_e: u32,
    /// When the roadmap has converged, propose the path through every roadmap vertex once
    /// more (an extension of the paper: it makes the modes found independent of the order
    /// in which the roadmap grew).
    pub final_sweep: bool,
    /// With the final sweep, also propose paths through *pairs* of via vertices
    /// (`start → a → b → goal`), pruned by cost and kept apart from each other: the
    /// classes that bend one way round one obstacle and the other way round the next,
    /// which no path through a single vertex is (an extension of the paper).
    pub pair_sweep: bool,
    /// With the pair sweep, also propose paths through *triples* of via vertices on
    /// roadmaps of at most 400 vertices, after the pairs and with budgets of their own
    /// (half the pairs'): the slaloms with three bends of alternating side, which no
    /// pair reaches (an extension of the paper).
    pub triple_sweep: bool,
    /// Pair proposals cost at most this many times the shortest roadmap path (or
    /// 1.25 × `max_cost_ratio`, if larger).
    pub pair_cost_ratio: f64,
    /// The pair sweep proposes at most this many paths per roadmap vertex, cheapest
    /// first (candidates closer than Δ to one decided before are not counted: see
    /// `docs/recall.md`).
    pub pair_proposals: f64,
    /// The pair sweep examines at most this many candidate pairs per roadmap vertex
    /// (those that pass the cost bound, cheapest first) for its proposals.
    pub pair_candidates: f64,
    /// Before a mode counts as converged, pull its path taut with the optimizer's
    /// stronger local check ([`PathOptimizer::polish`]); a mode it shortens by more than
    /// ε_E stays open (an extension of the paper: without it, a path that creeps by less
    /// than ε_E per iteration is reported as converged, however far from its optimum).
    ///
    /// [`PathOptimizer::polish`]: crate::optimize::PathOptimizer::polish
    pub taut_check: bool,
    /// Report only modes at most this many times as long as the shortest one (none when
    /// absent). Surfaces such as the torus and the Klein bottle have infinitely many
    /// classes of ever longer paths; which of the long ones the roadmap proposes is
    /// chance, so a bound makes the reported set reproducible.
    pub max_cost_ratio: Option<f64>,
    /// How paths are compared for equivalence (symmetric Hausdorff by default).
    pub equivalence: Equivalence,
    /// What the equivalence test measures for rigid bodies and arms: `"position"` (the
    /// default) compares the body's origin positions along the two paths, or an arm's
    /// keypoints (see [`keypoints`](Self::keypoints)), each keypoint's two paths within
    /// ε; `"state"` the states in the space's metric (position and weighted rotation,
    /// joint angles). Spaces without positions (the surfaces) always use the state
    /// metric.
    pub mode_distance: ModeDistance,
    /// Wall-clock limit in seconds (none when absent).
    pub time_limit: Option<f64>,
    /// Cap on estimator iterations (none when absent).
    pub max_iterations: Option<u64>,
    /// How segments are checked: `"auto"` (the default: exact on the plane, discrete
    /// elsewhere), `"discrete"` (states at `resolution`, bisection order) or
    /// `"continuous"` (a swept-volume check of the body's motion for `se2`/`se3`, exact
    /// segments on the plane).
    pub motion: MotionCheck,
    /// Motion-check resolution, as a fraction of the space's maximum extent.
    pub resolution: f64,
    /// Largest perturbation of the optimizer's perturb pass, as a fraction of the space's
    /// maximum extent.
    pub perturb_fraction: f64,
    /// The single-query planner run before the roadmap to seed the mode database with a
    /// first path: `"rrt_connect"` (the default: a first path in milliseconds, so that
    /// even an interrupted run returns one) or `"none"` (the first path comes from the
    /// roadmap). See [`SeedPlanner`].
    pub seed_planner: SeedPlanner,
    /// For arms: the links whose origins tell modes apart, in place of the default
    /// keypoints (the group's tips and the child link of each of its joints); see
    /// [`Arm::with_keypoints`](crate::space::Arm::with_keypoints). Not for other spaces.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub keypoints: Option<Vec<String>>,
}

/// The finest motion-check resolution allowed, as a fraction of the space's extent.
pub const MIN_RESOLUTION: f64 = 1e-5;

/// The smallest ε allowed, as a fraction of the space's extent: paths are densified at
/// ε / 5 to be compared, so a smaller one would make each path millions of points long.
pub const MIN_EPSILON_FRACTION: f64 = 1e-5;

/// What two paths of a rigid body are compared by (see [`PlannerParams::mode_distance`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeDistance {
    /// The body's origin positions: paths that go the same way through the world but
    /// turn the body differently (a heading excursion, a whole turn of 2π) are one mode.
    #[default]
    Position,
    /// The states in the space's metric: different windings of the body's rotation are
    /// different modes.
    State,
}

/// The kind of motion check a problem uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MotionCheck {
    /// The default: exact segment checks where the problem has them in closed form (the
    /// plane's circles and polygons, see
    /// [`ExactPlaneMotion`](crate::validity::ExactPlaneMotion)), discrete ones elsewhere.
    #[default]
    Auto,
    /// States along the segment at the resolution, in bisection order.
    Discrete,
    /// The body's swept motion against the world (rigid bodies), exact segments on the
    /// plane.
    Continuous,
}

impl Default for PlannerParams {
    fn default() -> Self {
        Self {
            seed: 1,
            delta_fraction: None,
            max_failures: None,
            interface: None,
            samples_per_iteration: None,
            stretch: 0.0,
            epsilon: None,
            epsilon_fraction: None,
            epsilon_e: None,
            epsilon_e_fraction: None,
            n_e: 10,
            final_sweep: true,
            pair_sweep: true,
            triple_sweep: true,
            pair_cost_ratio: 2.0,
            pair_proposals: 0.5,
            pair_candidates: 3.0,
            taut_check: true,
            max_cost_ratio: None,
            equivalence: Equivalence::Symmetric,
            mode_distance: ModeDistance::Position,
            time_limit: Some(30.0),
            max_iterations: None,
            motion: MotionCheck::Auto,
            resolution: 0.01,
            perturb_fraction: 0.02,
            seed_planner: SeedPlanner::RrtConnect,
            keypoints: None,
        }
    }
}

impl PlannerParams {
    /// Check that every number makes sense.
    pub fn validate(&self) -> Result<()> {
        // A tolerance is given once: as an absolute value or as a fraction.
        for (absolute, fraction, a, f) in [
            (
                "epsilon",
                "epsilon_fraction",
                self.epsilon,
                self.epsilon_fraction,
            ),
            (
                "epsilon_e",
                "epsilon_e_fraction",
                self.epsilon_e,
                self.epsilon_e_fraction,
            ),
        ] {
            if a.is_some() && f.is_some() {
                return Err(Error::InvalidProblem {
                    message: format!(
                        "planner.{absolute} and planner.{fraction} are both given: give one (an absolute value or a fraction)"
                    ),
                });
            }
        }
        let positive = [
            ("delta_fraction", self.delta_fraction),
            ("epsilon", self.epsilon),
            ("epsilon_fraction", self.epsilon_fraction),
            ("resolution", Some(self.resolution)),
        ];
        if !(self.pair_cost_ratio.is_finite() && self.pair_cost_ratio >= 1.0) {
            return Err(Error::InvalidProblem {
                message: format!(
                    "planner.pair_cost_ratio must be a number ≥ 1, got {}",
                    self.pair_cost_ratio
                ),
            });
        }
        for (name, v) in positive {
            let Some(v) = v else { continue };
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::InvalidProblem {
                    message: format!("planner.{name} must be a positive finite number, got {v}"),
                });
            }
        }
        let non_negative = [
            ("stretch", Some(self.stretch)),
            ("pair_proposals", Some(self.pair_proposals)),
            ("pair_candidates", Some(self.pair_candidates)),
            ("epsilon_e", self.epsilon_e),
            ("epsilon_e_fraction", self.epsilon_e_fraction),
            ("perturb_fraction", Some(self.perturb_fraction)),
        ];
        for (name, v) in non_negative {
            let Some(v) = v else { continue };
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::InvalidProblem {
                    message: format!("planner.{name} must be a finite number ≥ 0, got {v}"),
                });
            }
        }
        // Finer checks would make one motion check (which cannot be interrupted) take
        // seconds: a segment across the space is checked at 1 / resolution states.
        if self.resolution < MIN_RESOLUTION {
            return Err(Error::InvalidProblem {
                message: format!(
                    "planner.resolution must be at least {MIN_RESOLUTION} (a fraction of the space's extent), got {}",
                    self.resolution
                ),
            });
        }
        if self.stretch > 0.0 && self.stretch <= 1.0 {
            return Err(Error::InvalidProblem {
                message: format!(
                    "planner.stretch must be 0 (off) or greater than 1, got {}",
                    self.stretch
                ),
            });
        }
        if let Some(t) = self.time_limit
            && !(t.is_finite() && t > 0.0)
        {
            return Err(Error::InvalidProblem {
                message: format!(
                    "planner.time_limit must be a positive number of seconds, got {t}"
                ),
            });
        }
        if let Some(r) = self.max_cost_ratio
            && !(r.is_finite() && r >= 1.0)
        {
            return Err(Error::InvalidProblem {
                message: format!("planner.max_cost_ratio must be a number ≥ 1, got {r}"),
            });
        }
        if self.max_failures == Some(0) {
            return Err(Error::InvalidProblem {
                message: "planner.max_failures must be at least 1".into(),
            });
        }
        if self.samples_per_iteration == Some(0) {
            return Err(Error::InvalidProblem {
                message: "planner.samples_per_iteration must be at least 1".into(),
            });
        }
        Ok(())
    }
}

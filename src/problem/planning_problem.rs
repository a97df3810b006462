//! [`Problem`]: everything the estimator needs, checked once at construction.

use super::{CollisionModels, InterfaceRule, ModeDistance, PlannerParams};
use crate::error::{Error, Result};
use crate::space::{StateSpace, Tolerance};
use crate::validity::{MotionValidator, MotionValidity, StateValidity};
use std::sync::Arc;

/// A path: a sequence of states, consecutive ones joined by the space's shortest segment.
pub type Path<S> = Vec<<S as StateSpace>::State>;

/// A planning problem on space `S`.
///
/// ```
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::{Circle, PlaneObstacles};
/// let world = PlaneObstacles {
///     circles: vec![Circle { center: [5.0, 5.0], radius: 1.0 }],
///     ..Default::default()
/// };
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("disc", plane, world, [1.0, 5.0], [9.0, 5.0], PlannerParams::default())
///     .unwrap();
/// assert!(!p.check_motion(&[1.0, 5.0], &[9.0, 5.0]));
/// assert!(p.check_motion(&[1.0, 1.0], &[9.0, 1.0]));
/// ```
///
/// Cloning is cheap (checkers and validators are shared); a clone with other parameters
/// runs the same problem with another seed or time limit.
#[derive(Clone)]
pub struct Problem<S: StateSpace> {
    /// Name of the problem (from its file).
    pub name: String,
    /// The state space.
    pub space: S,
    /// The state validity checker.
    pub validity: Arc<dyn StateValidity<S::State>>,
    /// The motion validator (resolution already absolute): discrete by default, see
    /// [`Problem::with_motion`].
    pub motion: Arc<dyn MotionValidity<S>>,
    /// Start state.
    pub start: S::State,
    /// Goal state.
    pub goal: S::State,
    /// Estimator parameters.
    pub params: PlannerParams,
    /// Which collision model the checker above is, and which certifies the returned
    /// modes ([`Problem::with_collision_models`]); `None` for problems that do not say
    /// (every space but an arm's).
    pub collision: Option<Arc<CollisionModels<S>>>,
}

impl<S: StateSpace> Problem<S> {
    /// A problem; fails when the parameters are invalid, or when start or goal are out of
    /// bounds, in collision or equal.
    pub fn new(
        name: impl Into<String>,
        space: S,
        validity: impl StateValidity<S::State> + 'static,
        start: S::State,
        goal: S::State,
        params: PlannerParams,
    ) -> Result<Self> {
        params.validate()?;
        let motion = MotionValidator::new(params.resolution * space.maximum_extent());
        let problem = Self {
            name: name.into(),
            space,
            validity: Arc::new(validity),
            motion: Arc::new(motion),
            start,
            goal,
            params,
            collision: None,
        };
        problem.check_query()?;
        Ok(problem)
    }

    fn check_query(&self) -> Result<()> {
        let extent = self.space.maximum_extent();
        if !(extent.is_finite() && extent > 0.0) {
            return Err(Error::InvalidProblem {
                message: format!(
                    "the {} space's extent is {extent}: its bounds are too large",
                    self.space.kind()
                ),
            });
        }
        let min_epsilon = super::params::MIN_EPSILON_FRACTION * extent;
        let epsilon = self.epsilon();
        if epsilon < min_epsilon {
            return Err(Error::InvalidProblem {
                message: format!(
                    "planner.epsilon must be at least {min_epsilon} ({} × the space's extent {extent}), got {epsilon}",
                    super::params::MIN_EPSILON_FRACTION,
                ),
            });
        }
        for (what, s) in [("start", &self.start), ("goal", &self.goal)] {
            let coordinates = self.space.coordinates(s);
            if !self.space.satisfies_bounds(s) {
                return Err(Error::OutOfBounds {
                    what: what.into(),
                    state: coordinates,
                    space: self.space.kind().into(),
                });
            }
            if let Some(obstacle) = self.validity.collision_report(s) {
                return Err(Error::InCollision {
                    what: what.into(),
                    state: coordinates,
                    obstacle,
                });
            }
        }
        if self.space.distance(&self.start, &self.goal) <= 1e-12 * extent {
            return Err(Error::InvalidProblem {
                message: format!(
                    "start equals goal ({:?}; closer than 1e-12 × the space's extent {extent})",
                    self.space.coordinates(&self.start)
                ),
            });
        }
        Ok(())
    }

    /// The same problem with another motion validator (e.g. a continuous one), which
    /// must check at least what the state validity checks at the segment's end.
    pub fn with_motion(mut self, motion: impl MotionValidity<S> + 'static) -> Self {
        self.motion = Arc::new(motion);
        self
    }

    /// Whether one state is free.
    pub fn is_valid(&self, s: &S::State) -> bool {
        self.validity.is_valid(s)
    }

    /// Whether the segment `a → b` is free (`a` assumed free).
    pub fn check_motion(&self, a: &S::State, b: &S::State) -> bool {
        self.motion.check(&self.space, &*self.validity, a, b)
    }

    /// Whether every state and every segment of `path` is free.
    pub fn check_path(&self, path: &[S::State]) -> bool {
        match path.first() {
            None => false,
            Some(first) => {
                self.is_valid(first) && path.windows(2).all(|w| self.check_motion(&w[0], &w[1]))
            }
        }
    }

    /// Length of `path` in the space's metric.
    pub fn path_cost(&self, path: &[S::State]) -> f64 {
        path.windows(2)
            .map(|w| self.space.distance(&w[0], &w[1]))
            .sum()
    }

    /// The visibility radius Δ in absolute units: [`delta_fraction`](Self::delta_fraction)
    /// × the space's maximum extent.
    pub fn delta(&self) -> f64 {
        self.delta_fraction() * self.space.maximum_extent()
    }

    /// Δ as a fraction of the space's extent: the problem's `delta_fraction`, else the
    /// space's default ([`StateSpace::default_roadmap`]).
    pub fn delta_fraction(&self) -> f64 {
        self.params
            .delta_fraction
            .unwrap_or_else(|| self.space.default_roadmap().delta_fraction)
    }

    /// M: the problem's `max_failures`, else the space's default
    /// ([`StateSpace::default_roadmap`]: the paper's 5000, 500 for arms of many joints).
    ///
    /// ```
    /// use pathmodes::problem::{PlannerParams, Problem};
    /// use pathmodes::space::Plane;
    /// use pathmodes::validity::AlwaysValid;
    /// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    /// let mut p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 9.0],
    ///     PlannerParams::default()).unwrap();
    /// assert_eq!(p.max_failures(), 5000);
    /// p.params.max_failures = Some(200);
    /// assert_eq!(p.max_failures(), 200);
    /// assert_eq!(p.resolved_params().delta_fraction, Some(0.1));
    /// ```
    pub fn max_failures(&self) -> u64 {
        self.params
            .max_failures
            .unwrap_or_else(|| self.space.default_roadmap().max_failures)
    }

    /// Which vertices the roadmap's interface rule joins: the problem's `interface`,
    /// else the space's default ([`StateSpace::default_roadmap`]).
    pub fn interface(&self) -> InterfaceRule {
        self.params
            .interface
            .unwrap_or_else(|| self.space.default_roadmap().interface)
    }

    /// Roadmap samples per optimizer iteration in a round of the estimator: the
    /// problem's `samples_per_iteration`, else the space's default
    /// ([`StateSpace::default_roadmap`]).
    pub fn samples_per_iteration(&self) -> u64 {
        self.params
            .samples_per_iteration
            .unwrap_or_else(|| self.space.default_roadmap().samples_per_iteration)
    }

    /// The extent of what the mode distance measures, which a relative ε is a fraction
    /// of: under `mode_distance = "position"` the region of the space's keypoints
    /// ([`StateSpace::keypoint_extent`]: a rigid body's position bounds, an arm's reach),
    /// else (and for spaces without keypoints) the space's maximum extent.
    pub fn mode_extent(&self) -> f64 {
        match (self.params.mode_distance, self.space.keypoint_extent()) {
            (ModeDistance::Position, Some(extent)) => extent,
            _ => self.space.maximum_extent(),
        }
    }

    /// Whether modes are told apart by the keypoints (the position distance on a space
    /// with keypoints), not by the state metric.
    fn by_keypoints(&self) -> bool {
        self.params.mode_distance == ModeDistance::Position
            && self.space.keypoint_extent().is_some()
    }

    /// ε in absolute units (those of the mode distance): the problem's `epsilon` when
    /// given, else its `epsilon_fraction` × [`mode_extent`](Self::mode_extent), else the
    /// space's default ([`StateSpace::default_tolerances`]: 2 % of the mode extent, the
    /// paper's 0.3 on its surfaces).
    ///
    /// Computed from the parameters and the space (each a few operations), not stored,
    /// so that a problem whose `params` change (another run's overrides) never carries a
    /// stale ε.
    ///
    /// ```
    /// use pathmodes::problem::{PlannerParams, Problem};
    /// use pathmodes::space::Plane;
    /// use pathmodes::validity::AlwaysValid;
    /// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    /// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 9.0],
    ///     PlannerParams::default()).unwrap();
    /// // 2 % of the plane's diagonal.
    /// assert!((p.epsilon() - 0.02 * 200f64.sqrt()).abs() < 1e-12);
    /// let mut q = p.clone();
    /// q.params.epsilon = Some(0.5);
    /// assert_eq!(q.epsilon(), 0.5);
    /// ```
    pub fn epsilon(&self) -> f64 {
        let tolerance = match (self.params.epsilon, self.params.epsilon_fraction) {
            (Some(e), _) => Tolerance::Absolute(e),
            (None, Some(f)) => Tolerance::Fraction(f),
            (None, None) => self.space.default_tolerances(self.by_keypoints()).epsilon,
        };
        match tolerance {
            Tolerance::Absolute(e) => e,
            Tolerance::Fraction(f) => f * self.mode_extent(),
        }
    }

    /// How ε_E is given: the problem's `epsilon_e` (absolute) or `epsilon_e_fraction`,
    /// else the space's default ([`StateSpace::default_tolerances`]).
    pub fn epsilon_e_tolerance(&self) -> Tolerance {
        match (self.params.epsilon_e, self.params.epsilon_e_fraction) {
            (Some(e), _) => Tolerance::Absolute(e),
            (None, Some(f)) => Tolerance::Fraction(f),
            (None, None) => self.space.default_tolerances(self.by_keypoints()).epsilon_e,
        }
    }

    /// ε_E for a mode of cost `cost`: a cost change at most this large counts as "no
    /// change". Absolute, or a fraction of `cost` (by default 0.1 %; the paper's 0.01 on
    /// its surfaces), see [`epsilon_e_tolerance`](Self::epsilon_e_tolerance).
    ///
    /// ```
    /// use pathmodes::problem::{PlannerParams, Problem};
    /// use pathmodes::space::Plane;
    /// use pathmodes::validity::AlwaysValid;
    /// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    /// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 9.0],
    ///     PlannerParams::default()).unwrap();
    /// assert!((p.epsilon_e(20.0) - 0.02).abs() < 1e-15);
    /// ```
    pub fn epsilon_e(&self, cost: f64) -> f64 {
        match self.epsilon_e_tolerance() {
            Tolerance::Absolute(e) => e,
            Tolerance::Fraction(f) => f * cost.abs(),
        }
    }

    /// Whether a cost moved from `anchor` to `cost` counts as "no change": within ε_E
    /// of `anchor` (a relative ε_E taken of `anchor`, so that a run's bound does not move
    /// with the cost it bounds). The one stability rule of modes and of the pipeline's
    /// length estimates.
    pub(crate) fn cost_unchanged(&self, anchor: f64, cost: f64) -> bool {
        (anchor - cost).abs() <= self.epsilon_e(anchor)
    }

    /// The parameters with ε resolved to its absolute value (`epsilon`, no
    /// `epsilon_fraction`) and ε_E to its absolute value when it is one (`epsilon_e`),
    /// else to its fraction (`epsilon_e_fraction`), and the roadmap's parameters to the
    /// values the run used (the space's defaults where the problem sets none): what
    /// results record, so that a run can be reproduced from its own record, on any space.
    pub fn resolved_params(&self) -> PlannerParams {
        let mut params = self.params.clone();
        params.delta_fraction = Some(self.delta_fraction());
        params.max_failures = Some(self.max_failures());
        params.interface = Some(self.interface());
        params.samples_per_iteration = Some(self.samples_per_iteration());
        params.epsilon = Some(self.epsilon());
        params.epsilon_fraction = None;
        (params.epsilon_e, params.epsilon_e_fraction) = match self.epsilon_e_tolerance() {
            Tolerance::Absolute(e) => (Some(e), None),
            Tolerance::Fraction(f) => (None, Some(f)),
        };
        params
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::{Klein, Mobius, Plane, Se2, Se3, Sphere, SpherePoint, Torus};
    use crate::validity::AlwaysValid;

    fn problem<S: StateSpace>(space: S, start: S::State, goal: S::State) -> Problem<S> {
        Problem::new(
            "t",
            space,
            AlwaysValid,
            start,
            goal,
            PlannerParams::default(),
        )
        .unwrap()
    }

    /// The paper's surfaces keep its absolute values exactly, whatever a mode costs.
    #[test]
    fn surfaces_keep_the_papers_tolerances() {
        fn check<S: StateSpace>(p: Problem<S>) {
            assert_eq!(p.epsilon(), 0.3, "{}", p.space.kind());
            for cost in [0.5, 3.0, 40.0] {
                assert_eq!(p.epsilon_e(cost), 0.01, "{}", p.space.kind());
            }
            let resolved = p.resolved_params();
            assert_eq!(
                (resolved.epsilon, resolved.epsilon_e),
                (Some(0.3), Some(0.01))
            );
            assert_eq!(
                (resolved.epsilon_fraction, resolved.epsilon_e_fraction),
                (None, None)
            );
        }
        let sphere = Sphere::paper();
        let (a, b) = (
            SpherePoint::from_angles(0.9, 2.0),
            SpherePoint::from_angles(-1.5, 1.1),
        );
        check(problem(sphere, a, b));
        check(problem(Torus::paper(), [0.0, 0.0], [2.5, 2.7]));
        check(problem(Mobius::paper(), [0.3, 0.2], [2.9, 0.4]));
        check(problem(Klein::paper(), [0.5, 0.5], [2.0, 3.0]));
    }

    /// A 10 × 10 plane: ε is 2 % of its diagonal, ε_E 0.1 % of the cost.
    #[test]
    fn a_plane_scales_with_its_bounds() {
        let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
        let p = problem(plane, [1.0, 1.0], [9.0, 9.0]);
        assert!((p.epsilon() - 0.02 * 200f64.sqrt()).abs() < 1e-12);
        assert!((p.epsilon() - 0.2828).abs() < 1e-4);
        assert!((p.epsilon_e(10.0) - 0.01).abs() < 1e-15);
        assert!((p.epsilon_e(30.0) - 0.03).abs() < 1e-15);
        // Three times the room, three times ε; the same fraction of each cost.
        let big = Plane::new([[0.0, 30.0], [0.0, 30.0]]).unwrap();
        let q = problem(big, [3.0, 3.0], [27.0, 27.0]);
        assert!((q.epsilon() - 3.0 * p.epsilon()).abs() < 1e-12);
        let resolved = q.resolved_params();
        assert_eq!(resolved.epsilon, Some(q.epsilon()));
        assert_eq!(
            (resolved.epsilon_e, resolved.epsilon_e_fraction),
            (None, Some(1e-3))
        );
        assert!(resolved.validate().is_ok());
    }

    /// Rigid bodies: ε is a fraction of the position bounds' diagonal under the position
    /// distance, of the space's maximum extent (rotation included) under the state one.
    #[test]
    fn rigid_bodies_scale_with_what_the_mode_distance_measures() {
        let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 1.0).unwrap();
        let mut p = problem(se2, [1.0, 1.0, 0.0], [9.0, 9.0, 1.0]);
        assert!((p.epsilon() - 0.02 * 200f64.sqrt()).abs() < 1e-12);
        p.params.mode_distance = ModeDistance::State;
        let extent = 200f64.sqrt() + std::f64::consts::PI;
        assert!((p.epsilon() - 0.02 * extent).abs() < 1e-12);
        let se3 = Se3::new([[0.0, 30.0], [0.0, 18.0], [0.0, 9.0]], 0.5).unwrap();
        let (a, b) = (
            [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            [29.0, 17.0, 8.0, 0.0, 0.0, 0.0, 1.0],
        );
        let q = problem(se3, a, b);
        let diagonal = (30f64.powi(2) + 18f64.powi(2) + 9f64.powi(2)).sqrt();
        assert!((q.epsilon() - 0.02 * diagonal).abs() < 1e-12);
    }

    /// An absolute value or a fraction in the parameters wins over the space's default,
    /// on the surfaces too; giving both is an error naming both.
    #[test]
    fn given_tolerances_win_and_both_is_an_error() {
        let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
        let mut p = problem(plane.clone(), [1.0, 1.0], [9.0, 9.0]);
        p.params.epsilon = Some(0.3);
        p.params.epsilon_e = Some(0.01);
        assert_eq!(p.epsilon(), 0.3);
        assert_eq!(p.epsilon_e(1000.0), 0.01);
        p.params.epsilon_fraction = Some(0.05);
        let message = p.params.validate().unwrap_err().to_string();
        assert!(
            message.contains("planner.epsilon and planner.epsilon_fraction"),
            "{message}"
        );
        let params = PlannerParams {
            epsilon_e: Some(0.01),
            epsilon_e_fraction: Some(1e-3),
            ..Default::default()
        };
        let Err(e) = Problem::new("t", plane, AlwaysValid, [1.0, 1.0], [9.0, 9.0], params) else {
            panic!("both ε_E keys accepted");
        };
        assert!(
            e.to_string()
                .contains("planner.epsilon_e and planner.epsilon_e_fraction")
        );
        let mut t = problem(Torus::paper(), [0.0, 0.0], [2.5, 2.7]);
        t.params.epsilon_fraction = Some(0.1);
        t.params.epsilon_e_fraction = Some(0.01);
        assert!((t.epsilon() - 0.1 * std::f64::consts::PI * 2f64.sqrt()).abs() < 1e-12);
        assert!((t.epsilon_e(4.0) - 0.04).abs() < 1e-15);
    }
}

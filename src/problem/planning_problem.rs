//! [`Problem`]: everything the estimator needs, checked once at construction.

use super::PlannerParams;
use crate::error::{Error, Result};
use crate::space::StateSpace;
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
        if self.params.epsilon < min_epsilon {
            return Err(Error::InvalidProblem {
                message: format!(
                    "planner.epsilon must be at least {min_epsilon} ({} × the space's extent {extent}), got {}",
                    super::params::MIN_EPSILON_FRACTION,
                    self.params.epsilon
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

    /// The visibility radius Δ in absolute units.
    pub fn delta(&self) -> f64 {
        self.params.delta_fraction * self.space.maximum_extent()
    }
}

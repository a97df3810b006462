//! [`CollisionModels`]: which collision model a problem searches with, and which (if any)
//! certifies the paths it returns.

use super::Problem;
use crate::error::{Error, Result};
use crate::space::StateSpace;
use crate::validity::{MotionValidity, StateValidity};
use std::sync::Arc;

/// A second, stricter checker of a problem's states and segments: every mode the
/// estimator returns is checked with it, and repaired on it or dropped (see
/// [`Estimator::run`](crate::modes::Estimator::run)).
pub struct Certifier<S: StateSpace> {
    /// The certifying model's name (e.g. `"convex-parts"`), as results report it.
    pub model: String,
    /// Its state check.
    pub validity: Arc<dyn StateValidity<S::State>>,
    /// Its segment check (at the problem's resolution).
    pub motion: Arc<dyn MotionValidity<S>>,
}

/// The collision models of a problem: the one the search ran on, and the [`Certifier`]
/// of the returned modes, when there is one (for an arm with a spherized URDF and no
/// explicit model, `"spheres"` and `"convex-parts"`).
pub struct CollisionModels<S: StateSpace> {
    /// The name of the model the problem's own validity checker uses.
    pub searched: String,
    /// The model that certifies the returned modes; `None`: they are returned as searched.
    pub certifier: Option<Certifier<S>>,
}

impl<S: StateSpace> Problem<S> {
    /// The same problem with its collision models named: `searched` is the model of its
    /// own checker, `certifier` (if any) the one every returned mode must also pass.
    /// Fails, as [`Problem::new`] does for its own checker, when the start or the goal
    /// is in collision under the certifier: no returned path could pass it.
    ///
    /// ```
    /// use pathmodes::problem::{Certifier, PlannerParams, Problem};
    /// use pathmodes::space::Plane;
    /// use pathmodes::validity::{AlwaysValid, MotionValidator};
    /// use std::sync::Arc;
    /// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    /// let p = Problem::new("open", plane, AlwaysValid, [1.0, 5.0], [9.0, 5.0],
    ///     PlannerParams::default()).unwrap();
    /// let wall = |s: &[f64; 2]| s[0] < 8.0;
    /// let certifier = |validity| Certifier {
    ///     model: "strict".into(),
    ///     validity,
    ///     motion: Arc::new(MotionValidator::new(0.05)),
    /// };
    /// let Err(e) = p.clone().with_collision_models("loose", Some(certifier(Arc::new(wall))))
    /// else {
    ///     panic!("a goal in collision under the certifier was accepted");
    /// };
    /// assert!(e.to_string().contains("goal (under the strict model)"), "{e}");
    /// let q = p.with_collision_models("loose", Some(certifier(Arc::new(AlwaysValid)))).unwrap();
    /// assert_eq!(q.collision.as_ref().unwrap().searched, "loose");
    /// assert!(q.certifying().is_some());
    /// ```
    pub fn with_collision_models(
        mut self,
        searched: impl Into<String>,
        certifier: Option<Certifier<S>>,
    ) -> Result<Self> {
        if let Some(c) = &certifier {
            for (what, s) in [("start", &self.start), ("goal", &self.goal)] {
                if let Some(obstacle) = c.validity.collision_report(s) {
                    return Err(Error::InCollision {
                        what: format!("{what} (under the {} model)", c.model),
                        state: self.space.coordinates(s),
                        obstacle,
                    });
                }
            }
        }
        self.collision = Some(Arc::new(CollisionModels {
            searched: searched.into(),
            certifier,
        }));
        Ok(self)
    }

    /// The problem as its certifier sees it: the same space, query and parameters, the
    /// certifier's state and segment checks, no collision models of its own. `None`
    /// when nothing certifies this problem's modes.
    pub fn certifying(&self) -> Option<Problem<S>> {
        let certifier = self.collision.as_ref()?.certifier.as_ref()?;
        let mut p = self.clone();
        p.validity = Arc::clone(&certifier.validity);
        p.motion = Arc::clone(&certifier.motion);
        p.collision = None;
        Some(p)
    }
}

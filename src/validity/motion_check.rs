//! The [`MotionValidity`] trait: a pluggable segment check for a [`Problem`].
//!
//! [`Problem`]: crate::problem::Problem

use super::{MotionValidator, StateValidity};
use crate::space::StateSpace;

/// Decides whether the segment between two states of space `S` is free.
///
/// [`MotionValidator`] (discrete checks in bisection order) implements it for every
/// space; [`ContinuousMotion`](super::ContinuousMotion) implements it for the rigid-body
/// spaces by sweeping the body. A [`Problem`](crate::problem::Problem) holds one as a
/// trait object.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Plane;
/// use pathmodes::validity::{MotionValidator, MotionValidity};
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let wall = |s: &[f64; 2]| (s[0] - 5.0).abs() > 0.1;
/// let mv: Box<dyn MotionValidity<Plane>> = Box::new(MotionValidator::new(0.05));
/// assert!(!mv.check(&plane, &wall, &[1.0, 1.0], &[9.0, 1.0]));
/// assert_eq!(mv.resolution(), 0.05);
/// ```
pub trait MotionValidity<S: StateSpace>: Send + Sync {
    /// Whether the segment from `a` to `b` is free; `a` is assumed free, `b` is checked
    /// with `validity`.
    fn check(
        &self,
        space: &S,
        validity: &dyn StateValidity<S::State>,
        a: &S::State,
        b: &S::State,
    ) -> bool;

    /// The spacing of discrete checks, in space distance units (also used to subdivide
    /// paths).
    fn resolution(&self) -> f64;

    /// A short name for logs and reports (`"discrete"`, `"continuous"`).
    fn name(&self) -> &'static str;
}

impl<S: StateSpace> MotionValidity<S> for MotionValidator {
    fn check(
        &self,
        space: &S,
        validity: &dyn StateValidity<S::State>,
        a: &S::State,
        b: &S::State,
    ) -> bool {
        MotionValidator::check(self, space, validity, a, b)
    }

    fn resolution(&self) -> f64 {
        MotionValidator::resolution(self)
    }

    fn name(&self) -> &'static str {
        "discrete"
    }
}

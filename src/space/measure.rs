//! [`Measure`]: the size of a space, which only the consistency checks need.

use super::StateSpace;

/// A space whose total measure is known (area of a surface, volume of a box).
///
/// The planner never asks for it; [`sanity::check_space`](super::sanity::check_space)
/// does (a finite, positive measure is one of its checks) and the surfaces' sampler tests
/// compare it with a triangulated area. It is apart from [`StateSpace`] so that a new
/// space needs to work it out only to run those checks.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Plane;
/// let plane = Plane::new([[0.0, 4.0], [1.0, 3.0]]).unwrap();
/// assert_eq!(plane.measure(), 8.0);
/// ```
pub trait Measure: StateSpace {
    /// The space's measure (area of a surface, volume of a box), in the units of its
    /// metric.
    fn measure(&self) -> f64;
}

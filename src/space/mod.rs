//! State spaces: the [`StateSpace`] trait and its implementations.

mod state_space;
pub mod surface;

pub mod sanity;

pub use state_space::{PlannerRng, StateSpace};
pub use surface::{Klein, Mobius, Plane, Point2, Sphere, Torus};

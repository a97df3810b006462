//! State spaces: the [`StateSpace`] trait and its implementations.

mod arm;
mod measure;
mod r3;
mod roadmap_defaults;
mod se2;
mod se3;
mod state_space;
pub mod surface;
mod tolerance;

pub mod sanity;

pub use arm::{Arm, ArmState};
pub use measure::Measure;
pub use r3::{R3, R3State};
pub use roadmap_defaults::{HIGH_DIMENSIONAL_JOINTS, InterfaceRule, RoadmapDefaults};
pub(crate) use se2::wrap_pi;
pub use se2::{Se2, Se2State};
pub use se3::{Se3, Se3State};
pub use state_space::{PlannerRng, StateSpace};
pub use surface::{Klein, Mobius, Plane, Point2, Sphere, SpherePoint, Torus};
pub use tolerance::{
    ARM_EPSILON_FRACTION, ARM_STATE_EPSILON_FRACTION, DEFAULT_EPSILON_E_FRACTION,
    DEFAULT_EPSILON_FRACTION, PAPER_EPSILON, PAPER_EPSILON_E, Tolerance, Tolerances,
};

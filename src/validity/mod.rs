//! State validity (is this state free?) and motion validity (is this segment free?).

mod arm;
mod continuous;
mod motion;
mod motion_check;
mod obstacles;
mod plane_motion;
mod rigid;
mod simd_arm;
mod state;

pub use arm::ArmValidity;
pub use continuous::ContinuousMotion;
pub use motion::MotionValidator;
pub use motion_check::MotionValidity;
pub use obstacles::{Ball, Circle, PlaneObstacles, Polygon, SurfaceObstacles};
pub use plane_motion::ExactPlaneMotion;
pub use rigid::RigidValidity;
pub use simd_arm::{RakeMotion, SimdArm};
pub use state::{AlwaysValid, StateValidity};

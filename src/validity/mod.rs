//! State validity (is this state free?) and motion validity (is this segment free?).

mod motion;
mod obstacles;
mod state;

pub use motion::MotionValidator;
pub use obstacles::{Ball, Circle, PlaneObstacles, Polygon, SurfaceObstacles};
pub use state::{AlwaysValid, StateValidity};

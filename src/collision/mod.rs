//! Collision geometry of rigid bodies: shape specs as written in problem files, parry3d
//! shapes built from them, the robot [`Body`] and the obstacle [`World`] with its broad
//! phase, and the rigid motion of a path segment for continuous checks.
//!
//! parry3d works in `f32` (glam); everything here converts from the planner's `f64` at
//! the last moment ([`RigidPose::to_parry`]).

mod body;
mod broad_phase;
mod lanes;
pub mod mesh;
mod pose;
pub mod rotation;
pub mod shape;
mod spec;
mod sphere_scene;
pub mod sweep;
mod world;

pub use body::{Body, BodyHit};
pub use broad_phase::BroadPhaseKind;
pub use lanes::{Lanes, PlainF32x8};
pub use pose::{PoseSpec, RigidPose, to_parry};
pub use spec::{PlacedShape, ShapeSpec};
pub use sphere_scene::{Primitive, PrimitiveKind, SphereScene};
pub use world::World;

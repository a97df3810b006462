//! URDF robots: the kinematic tree as an immutable arena ([`Robot`]), pure forward
//! kinematics, SRDF planning groups and allowed collisions, and link collision geometry
//! (meshes, primitives or collision spheres) for self- and world-collision checks.

mod collider;
mod group;
mod kinematics;
mod link_shapes;
mod mesh_path;
mod model;
mod obb;
mod simd_fk;
mod sphere_arm;
mod srdf;
mod urdf;

pub use collider::{CollisionScratch, Contact, RobotCollider};
pub use group::ArmGroup;
pub use kinematics::{
    forward_kinematics, forward_kinematics_into, joint_position, joint_transform,
};
pub use link_shapes::{CollisionModel, LinkShape, pose_to_parry};
pub use mesh_path::resolve_mesh_path;
pub use model::{Joint, JointKind, JointLimits, Link, LinkCollision, LinkGeometry, Mimic, Robot};
pub use simd_fk::{LanePose, MAX_JOINTS, SimdKinematics};
pub use sphere_arm::{OneScratch, SphereArm, SphereScratch};
pub use srdf::{Srdf, SrdfGroup};

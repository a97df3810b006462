//! Typed descriptions of a problem: the tables of a problem file (space, robot,
//! obstacles, query, parameters) and the [`Scene`] a result carries. Below the readers
//! (`io`) and everything that draws or labels a result, which share them.
//!
//! The kinds of space are a registry (`spec/kinds`): one [`SpaceKind`] implementation
//! per kind, each in its own file, and one line per kind in the list from which
//! [`SpaceSpec`], [`SPACE_KINDS`] and [`AnyProblem`](crate::io::AnyProblem) are made.

mod build_context;
pub(crate) mod kinds;
mod obstacle;
mod problem_file;
mod robot;
mod robot_rule;
mod scene;
mod space;
mod space_kind;
mod space_table;

pub use build_context::{BuildContext, FileReaders, NoFiles};
pub(crate) use kinds::rigid_obstacles;
pub use kinds::{
    arm::ArmSpec, klein::KleinSpec, mobius::MobiusSpec, plane::PlaneSpec, se2::Se2Spec,
    se3::Se3Spec, sphere::SphereSpec, torus::TorusSpec,
};
pub use obstacle::ObstacleSpec;
pub use problem_file::{Expect, ProblemFile, QuerySpec, WorldSpec};
pub use robot::RobotSpec;
pub use robot_rule::RobotRule;
pub use scene::Scene;
pub use space::{KindInfo, SPACE_KINDS, SpaceSpec, Surface};
pub use space_kind::SpaceKind;
pub use space_table::SpaceTable;

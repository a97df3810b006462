//! Typed descriptions of a problem: the tables of a problem file (space, robot,
//! obstacles, query, parameters) and the [`Scene`] a result carries. Below the readers
//! (`io`) and everything that draws or labels a result, which share them.

mod obstacle;
mod problem_file;
mod robot;
mod scene;
mod space;
mod space_kinds;
mod space_table;

pub use obstacle::ObstacleSpec;
pub use problem_file::{Expect, ProblemFile, QuerySpec, WorldSpec};
pub use robot::RobotSpec;
pub use scene::Scene;
pub use space::{SPACE_KINDS, SpaceSpec, Surface};
pub(crate) use space_kinds::positive;
pub use space_kinds::{MobiusSpec, PlaneSpec, Se2Spec, Se3Spec, SphereSpec, TorusSpec};
pub use space_table::SpaceTable;

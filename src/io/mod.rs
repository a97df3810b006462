//! Reading problem descriptions (problem files, robots, MoveIt files: `io/input`) and
//! writing and reading results (JSON, MCAP, path databases: `io/output`). The two ends
//! share only what lies below both: the descriptions in [`crate::spec`] and the result
//! types in [`crate::modes`].

mod atomic;
mod input;
mod output;

pub(crate) use atomic::read_text;
pub use atomic::{AtomicFile, write_atomic};
pub use input::{
    AnyProblem, ArmQuery, ArmRobot, JOINT_TOLERANCE, LoadedProblem, MODEL_NAMES, MotionPlanRequest,
    MoveItScene, RobotFiles, load_moveit_request, load_moveit_scene, load_problem,
    parse_moveit_request, parse_moveit_scene, parse_problem, query_from_request,
};
pub use output::{load_json, mcap, parse_json, read_path_database};

// The types both ends use, at the paths they had when they lived here.
pub use crate::modes::RecordedPath;
pub use crate::spec::{
    Expect, ObstacleSpec, ProblemFile, QuerySpec, RobotSpec, Scene, SpaceSpec, WorldSpec,
};

/// Run `$body` with `$p` bound to the typed [`Problem`](crate::problem::Problem) inside
/// an [`AnyProblem`], whatever its space (a `match` with one arm per kind of the
/// registry).
///
/// ```
/// let loaded = pathmodes::io::load_problem("worlds/torus.toml".as_ref()).unwrap();
/// let dimension = pathmodes::with_problem!(&loaded.problem, p => {
///     use pathmodes::prelude::*;
///     p.space.dimension()
/// });
/// assert_eq!(dimension, 2);
/// ```
#[macro_export]
macro_rules! with_problem {
    ($any:expr, $p:ident => $body:expr) => {
        $crate::for_each_space_kind!($crate::__match_problem!($any, $p, $body))
    };
}

/// The `match` of [`with_problem!`], over the registry's list of kinds.
#[doc(hidden)]
#[macro_export]
macro_rules! __match_problem {
    ([$any:expr, $p:ident, $body:expr]
        $($variant:ident($module:ident::$space:ident) = $name:literal),* $(,)?) => {
        match $any {
            $($crate::io::AnyProblem::$variant($p) => $body,)*
        }
    };
}

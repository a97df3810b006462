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
/// an [`AnyProblem`], whatever its space.
#[macro_export]
macro_rules! with_problem {
    ($any:expr, $p:ident => $body:expr) => {
        match $any {
            $crate::io::AnyProblem::Plane($p) => $body,
            $crate::io::AnyProblem::Sphere($p) => $body,
            $crate::io::AnyProblem::Torus($p) => $body,
            $crate::io::AnyProblem::Mobius($p) => $body,
            $crate::io::AnyProblem::Klein($p) => $body,
            $crate::io::AnyProblem::Se2($p) => $body,
            $crate::io::AnyProblem::Se3($p) => $body,
            $crate::io::AnyProblem::Arm($p) => $body,
        }
    };
}

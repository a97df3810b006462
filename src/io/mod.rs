//! Reading problem files and writing results.

mod arm_model;
mod arm_problem;
mod arm_query;
mod atomic;
mod json;
pub mod mcap;
mod moveit_request;
mod moveit_scene;
mod path_database;
mod problem_file;
mod scene;

pub use arm_model::MODEL_NAMES;
pub use arm_problem::{ArmRobot, RobotFiles};
pub use arm_query::{ArmQuery, JOINT_TOLERANCE, query_from_request};
pub(crate) use atomic::read_text;
pub use atomic::{AtomicFile, write_atomic};
pub use json::{load_json, parse_json};
pub use moveit_request::{MotionPlanRequest, load_moveit_request, parse_moveit_request};
pub use moveit_scene::{MoveItScene, load_moveit_scene, parse_moveit_scene};
pub use path_database::{RecordedPath, read_path_database};
pub use problem_file::{
    AnyProblem, Expect, LoadedProblem, ObstacleSpec, ProblemFile, QuerySpec, RobotSpec, SpaceSpec,
    WorldSpec, load_problem, parse_problem,
};
pub use scene::Scene;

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

//! Reading problem descriptions: problem files, robots (URDF, SRDF) and MoveIt's
//! planning scenes and motion-plan requests, into typed problems.

mod any_problem;
mod arm_model;
mod arm_problem;
mod arm_query;
mod loaded_problem;
mod moveit_request;
mod moveit_scene;
mod problem_file;
mod robot_files;

pub use any_problem::AnyProblem;
pub use arm_model::MODEL_NAMES;
pub use arm_problem::ArmRobot;
pub use arm_query::{ArmQuery, JOINT_TOLERANCE, query_from_request};
pub use loaded_problem::LoadedProblem;
pub use moveit_request::{MotionPlanRequest, load_moveit_request, parse_moveit_request};
pub use moveit_scene::{MoveItScene, load_moveit_scene, parse_moveit_scene};
pub use problem_file::{load_problem, parse_problem};
pub use robot_files::RobotFiles;

//! [`RobotRule`]: which `[robot]` a kind of space takes, and the check of a problem file's
//! `[robot]`, `[world]` and `planner.motion` against it.

use super::ProblemFile;
use crate::error::{Result, invalid};
use crate::problem::MotionCheck;

/// The robot a kind of space takes ([`SpaceKind::ROBOT`](super::SpaceKind::ROBOT)).
///
/// ```
/// use pathmodes::spec::{RobotRule, SpaceSpec, SpaceTable};
/// let kind = |k: &str| SpaceSpec::kind_info(&SpaceTable { kind: k.into(), ..Default::default() });
/// assert_eq!(kind("plane").unwrap().robot, RobotRule::Ball);
/// assert_eq!(kind("se3").unwrap().robot, RobotRule::Shapes);
/// assert_eq!(kind("arm").unwrap().robot, RobotRule::Arm);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RobotRule {
    /// A ball (disc) of `robot.radius` (0: a point) among `[[obstacles]]` circles,
    /// polygons or balls; motions checked discretely.
    Ball,
    /// A rigid body of `[[robot.shapes]]` among rigid obstacles (`[[obstacles]]` shapes
    /// and `world.moveit_scene`).
    Shapes,
    /// A URDF arm (`robot.urdf` and the other arm keys) among rigid obstacles.
    Arm,
}

impl RobotRule {
    /// The `[robot]`, `[world]` and `planner.motion` keys of `file` that do not apply to a
    /// `kind` space taking this robot, as an error.
    pub(crate) fn check(self, file: &ProblemFile, kind: &str) -> Result<()> {
        if self == RobotRule::Arm {
            if file.robot.radius != 0.0 || !file.robot.shapes.is_empty() {
                return Err(invalid(
                    "robot.radius and robot.shapes are not for an arm; an arm is robot.urdf".into(),
                ));
            }
            return Ok(());
        }
        if file.planner.keypoints.is_some() {
            return Err(invalid(format!(
                "planner.keypoints is for an arm (space.kind = \"arm\"), not a {kind} space"
            )));
        }
        if let Some(key) = file.robot.arm_keys().first() {
            return Err(invalid(format!(
                "robot.{key} is for an arm (space.kind = \"arm\"), not a {kind} space"
            )));
        }
        if self == RobotRule::Shapes {
            if file.robot.radius != 0.0 {
                return Err(invalid(format!(
                    "robot.radius is for the plane and surfaces; a {kind} robot is a list of [[robot.shapes]]"
                )));
            }
            return Ok(());
        }
        if !file.robot.shapes.is_empty() {
            return Err(invalid(format!(
                "robot.shapes is for se2/se3; a {kind} robot is a ball: robot.radius"
            )));
        }
        if file.world.moveit_scene.is_some() {
            return Err(invalid(format!(
                "world.moveit_scene is for se2/se3, not a {kind} space"
            )));
        }
        if file.planner.motion == MotionCheck::Continuous && kind != "plane" {
            return Err(invalid(format!(
                "planner.motion = \"continuous\" is for plane, se2 and se3; a {kind} space checks motions discretely"
            )));
        }
        Ok(())
    }
}

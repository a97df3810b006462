//! `kind = "arm"`: the joint space of a URDF arm's planning group (described by
//! `[robot]`, read by `io`'s robot readers) among rigid obstacles.

pub use crate::space::Arm;

use super::rigid::rigid_obstacles;
use crate::error::Result;
use crate::problem::Problem;
use crate::spec::{BuildContext, ProblemFile, RobotRule, SpaceKind, SpaceTable};
use serde::{Deserialize, Serialize};

/// `kind = "arm"`: the space is given by `[robot]`, so `[space]` has no parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ArmSpec;

impl SpaceKind for Arm {
    type Spec = ArmSpec;
    const KEYS: &'static [&'static str] = &[];
    const ROBOT: RobotRule = RobotRule::Arm;

    fn read(_: &SpaceTable) -> Result<ArmSpec> {
        Ok(ArmSpec)
    }

    fn build(_: &ArmSpec, file: ProblemFile, cx: &mut BuildContext) -> Result<Problem<Self>> {
        let obstacles = rigid_obstacles(&file, cx)?;
        cx.files.arm_problem(file, cx.base, obstacles, cx.warnings)
    }
}

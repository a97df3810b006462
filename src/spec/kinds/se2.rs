//! `kind = "se2"`: a rigid body of shapes moving in a plane among rigid obstacles.

pub use crate::space::Se2;

use super::rigid::{rigid_parts, rigid_problem};
use super::values::bounds_of;
use crate::error::Result;
use crate::problem::Problem;
use crate::spec::{BuildContext, ProblemFile, RobotRule, SpaceKind, SpaceTable};
use crate::validity::RigidValidity;
use serde::{Deserialize, Serialize};

/// `kind = "se2"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Se2Spec {
    /// `[[x_min, x_max], [y_min, y_max]]`.
    pub bounds: [[f64; 2]; 2],
    /// The height (z) of the plane the body moves in (default 0).
    pub height: f64,
    /// Distance units per radian (default: the body's reach).
    pub rotation_weight: Option<f64>,
}

impl Se2Spec {
    /// The space of a body whose reach (largest distance from its origin to a point of
    /// it) is `reach`: the rotation weight when the file gives none.
    pub fn build(&self, reach: f64) -> Result<Se2> {
        Se2::new(
            self.bounds,
            self.height,
            self.rotation_weight.unwrap_or(reach),
        )
    }
}

impl SpaceKind for Se2 {
    type Spec = Se2Spec;
    const KEYS: &'static [&'static str] = &["bounds", "height", "rotation_weight"];
    const ROBOT: RobotRule = RobotRule::Shapes;

    fn read(table: &SpaceTable) -> Result<Se2Spec> {
        Ok(Se2Spec {
            bounds: bounds_of(&table.kind, table.bounds.as_deref())?,
            height: table.height.unwrap_or(0.0),
            rotation_weight: table.rotation_weight,
        })
    }

    fn write(spec: &Se2Spec) -> SpaceTable {
        SpaceTable {
            bounds: Some(spec.bounds.to_vec()),
            height: Some(spec.height),
            rotation_weight: spec.rotation_weight,
            ..Default::default()
        }
    }

    fn build(spec: &Se2Spec, file: ProblemFile, cx: &mut BuildContext) -> Result<Problem<Self>> {
        let (body, world) = rigid_parts(&file, "se2", cx)?;
        let space = spec.build(body.reach())?;
        let validity = RigidValidity::se2(&space, body, world);
        rigid_problem(file, space, validity)
    }

    fn bounds(spec: &Se2Spec) -> Option<&[[f64; 2]]> {
        Some(&spec.bounds)
    }

    fn height(spec: &Se2Spec) -> Option<f64> {
        Some(spec.height)
    }
}

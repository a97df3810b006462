//! `kind = "se3"`: a rigid body of shapes moving in space among rigid obstacles.

pub use crate::space::Se3;

use super::rigid::{rigid_parts, rigid_problem};
use super::values::bounds_of;
use crate::error::Result;
use crate::problem::Problem;
use crate::spec::{BuildContext, ProblemFile, RobotRule, SpaceKind, SpaceTable};
use crate::validity::RigidValidity;
use serde::{Deserialize, Serialize};

/// `kind = "se3"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Se3Spec {
    /// `[[x_min, x_max], [y_min, y_max], [z_min, z_max]]`.
    pub bounds: [[f64; 2]; 3],
    /// Distance units per radian (default: the body's reach).
    pub rotation_weight: Option<f64>,
}

impl Se3Spec {
    /// The space of a body of reach `reach` (see [`Se2Spec::build`](super::se2::Se2Spec::build)).
    pub fn build(&self, reach: f64) -> Result<Se3> {
        Se3::new(self.bounds, self.rotation_weight.unwrap_or(reach))
    }
}

impl SpaceKind for Se3 {
    type Spec = Se3Spec;
    const KEYS: &'static [&'static str] = &["bounds", "rotation_weight"];
    const ROBOT: RobotRule = RobotRule::Shapes;

    fn read(table: &SpaceTable) -> Result<Se3Spec> {
        Ok(Se3Spec {
            bounds: bounds_of(&table.kind, table.bounds.as_deref())?,
            rotation_weight: table.rotation_weight,
        })
    }

    fn write(spec: &Se3Spec) -> SpaceTable {
        SpaceTable {
            bounds: Some(spec.bounds.to_vec()),
            rotation_weight: spec.rotation_weight,
            ..Default::default()
        }
    }

    fn build(spec: &Se3Spec, file: ProblemFile, cx: &mut BuildContext) -> Result<Problem<Self>> {
        let (body, world) = rigid_parts(&file, "se3", cx)?;
        for (what, c) in [
            ("query.start", &file.query.start),
            ("query.goal", &file.query.goal),
        ] {
            cx.warnings.extend(quaternion_note(what, c));
        }
        let space = spec.build(body.reach())?;
        let validity = RigidValidity::se3(&space, body, world);
        rigid_problem(file, space, validity)
    }

    fn bounds(spec: &Se3Spec) -> Option<&[[f64; 2]]> {
        Some(&spec.bounds)
    }
}

/// A warning when the quaternion of an se3 state `[x, y, z, qx, qy, qz, qw]` is not of
/// unit length (the space normalizes it; a zero one is an error there).
fn quaternion_note(what: &str, c: &[f64]) -> Option<String> {
    let q = c.get(3..7)?;
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    (n.is_finite() && n > 0.0 && (n - 1.0).abs() > 1e-6).then(|| {
        let unit: Vec<f64> = q.iter().map(|x| x / n).collect();
        format!("{what}: quaternion {q:?} has norm {n}; normalized to {unit:?}")
    })
}

//! [`RobotSpec`]: the `[robot]` table of a problem file.

use crate::collision::PlacedShape;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// `[robot]`: a ball (disc) robot on the plane and surfaces, a rigid body of shapes in
/// `se2`/`se3`, a URDF arm in an `arm` space.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// Radius of the ball robot (0 for a point); plane and surfaces.
    #[serde(default)]
    pub radius: f64,
    /// The rigid body's shapes in its own frame (`[[robot.shapes]]`); `se2`/`se3`.
    #[serde(default)]
    pub shapes: Vec<PlacedShape>,
    /// The arm's URDF, relative to the problem file; `arm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub urdf: Option<PathBuf>,
    /// The arm's SRDF (planning groups, allowed collisions), relative to the problem
    /// file; `arm`, optional.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub srdf: Option<PathBuf>,
    /// The planning group: an SRDF group name; `arm`. Without `group` and `joints`, every
    /// movable joint is planned for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
    /// The planning group as a list of joint names (instead of `group`); `arm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joints: Option<Vec<String>>,
    /// The link whose position stands for the arm: the `points` of results, and what
    /// modes are compared by (default: the group's tip — the SRDF chain's tip link, or the
    /// child link of the group's deepest joint); `arm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip: Option<String>,
    /// Collision model of the arm: `"convex-parts"` (boxes, cylinders and spheres as
    /// written, each mesh as its convex hull, the contacts of a concave mesh's hull
    /// confirmed on its convex parts), `"convex"` (hulls only; `"mesh"` is the same),
    /// `"exact"` (hulls confirmed on the triangle meshes), `"spheres"` (the spherized
    /// URDF's spheres), `"spheres-scalar"`: the search and the returned modes on that
    /// model alone. Absent (the default): the spheres, every returned mode certified on
    /// `"convex-parts"`, when the robot has a spherized URDF; else `"convex-parts"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// The spherized URDF for `model = "spheres"`, relative to the problem file (default:
    /// `<urdf name>_spherized.urdf` beside the URDF).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spherized: Option<PathBuf>,
    /// Positions of joints outside the planning group (default: 0, clamped into their
    /// limits), e.g. `hold = { panda_finger_joint1 = 0.035 }`; `arm`.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub hold: std::collections::BTreeMap<String, f64>,
}

impl RobotSpec {
    /// The arm keys that are set (to refuse them in other spaces).
    pub(crate) fn arm_keys(&self) -> Vec<&'static str> {
        [
            ("urdf", self.urdf.is_some()),
            ("srdf", self.srdf.is_some()),
            ("group", self.group.is_some()),
            ("joints", self.joints.is_some()),
            ("tip", self.tip.is_some()),
            ("model", self.model.is_some()),
            ("spherized", self.spherized.is_some()),
            ("hold", !self.hold.is_empty()),
        ]
        .into_iter()
        .filter_map(|(k, set)| set.then_some(k))
        .collect()
    }
}

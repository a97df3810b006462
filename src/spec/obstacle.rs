//! [`ObstacleSpec`]: one `[[obstacles]]` table on the plane or a surface.

use crate::validity::{Ball, Circle};
use serde::{Deserialize, Serialize};

/// One `[[obstacles]]` entry: exactly one of the shapes.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    /// A disc on the plane.
    pub circle: Option<Circle>,
    /// A simple polygon on the plane.
    pub polygon: Option<Vec<[f64; 2]>>,
    /// A ball in 3-D (surfaces).
    pub ball: Option<Ball>,
}

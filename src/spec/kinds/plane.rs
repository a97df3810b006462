//! `kind = "plane"`: a rectangle, a disc robot among circles and polygons.

pub use crate::space::Plane;

use super::finish::finish;
use super::obstacle_worlds::plane_world;
use super::values::bounds_of;
use crate::error::Result;
use crate::problem::{MotionCheck, Problem};
use crate::space::StateSpace;
use crate::spec::{BuildContext, ProblemFile, SpaceKind, SpaceTable};
use crate::validity::ExactPlaneMotion;
use serde::{Deserialize, Serialize};

/// `kind = "plane"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaneSpec {
    /// `[[x_min, x_max], [y_min, y_max]]`.
    pub bounds: [[f64; 2]; 2],
}

impl PlaneSpec {
    /// The plane (its bounds checked: finite, min < max).
    ///
    /// ```
    /// use pathmodes::spec::PlaneSpec;
    /// let plane = PlaneSpec { bounds: [[0.0, 4.0], [0.0, 3.0]] }.build().unwrap();
    /// assert_eq!(plane.bounds(), [[0.0, 4.0], [0.0, 3.0]]);
    /// assert!(PlaneSpec { bounds: [[1.0, 1.0], [0.0, 3.0]] }.build().is_err());
    /// ```
    pub fn build(&self) -> Result<Plane> {
        Plane::new(self.bounds)
    }
}

impl SpaceKind for Plane {
    type Spec = PlaneSpec;
    const KEYS: &'static [&'static str] = &["bounds"];

    fn read(table: &SpaceTable) -> Result<PlaneSpec> {
        Ok(PlaneSpec {
            bounds: bounds_of(&table.kind, table.bounds.as_deref())?,
        })
    }

    fn write(spec: &PlaneSpec) -> SpaceTable {
        SpaceTable {
            bounds: Some(spec.bounds.to_vec()),
            ..Default::default()
        }
    }

    fn build(spec: &PlaneSpec, file: ProblemFile, _: &mut BuildContext) -> Result<Problem<Self>> {
        let space = spec.build()?;
        let world = plane_world(&file.obstacles, file.robot.radius)?;
        if file.planner.motion != MotionCheck::Discrete {
            let resolution = file.planner.resolution * space.maximum_extent();
            let exact = ExactPlaneMotion::new(world.clone(), resolution);
            return Ok(finish(file, space, world)?.with_motion(exact));
        }
        finish(file, space, world)
    }

    fn bounds(spec: &PlaneSpec) -> Option<&[[f64; 2]]> {
        Some(&spec.bounds)
    }
}

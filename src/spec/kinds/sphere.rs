//! `kind = "sphere"`: the sphere, a ball robot among balls.

pub use crate::space::Sphere;

use super::finish::finish;
use super::obstacle_worlds::surface_world;
use super::values::positive;
use crate::error::Result;
use crate::problem::Problem;
use crate::spec::{BuildContext, ProblemFile, SpaceKind, SpaceTable, Surface};
use serde::{Deserialize, Serialize};

/// `kind = "sphere"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SphereSpec {
    /// The radius (default 1).
    pub radius: f64,
}

impl SphereSpec {
    /// The sphere.
    pub fn build(&self) -> Result<Sphere> {
        Sphere::new(self.radius)
    }
}

impl SpaceKind for Sphere {
    type Spec = SphereSpec;
    const KEYS: &'static [&'static str] = &["radius"];

    fn read(table: &SpaceTable) -> Result<SphereSpec> {
        Ok(SphereSpec {
            radius: positive("space.radius", table.radius.unwrap_or(1.0))?,
        })
    }

    fn write(spec: &SphereSpec) -> SpaceTable {
        SpaceTable {
            radius: Some(spec.radius),
            ..Default::default()
        }
    }

    fn build(spec: &SphereSpec, file: ProblemFile, _: &mut BuildContext) -> Result<Problem<Self>> {
        let space = spec.build()?;
        let world = surface_world(&file.obstacles, file.robot.radius, space.clone())?;
        finish(file, space, world)
    }

    fn surface(spec: &SphereSpec) -> Result<Option<Surface>> {
        Ok(Some(Surface::Sphere(spec.build()?)))
    }
}

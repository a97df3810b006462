//! `kind = "torus"`: the torus, a ball robot among balls.

pub use crate::space::Torus;

use super::finish::finish;
use super::obstacle_worlds::surface_world;
use super::values::positive;
use crate::error::{Result, invalid};
use crate::problem::Problem;
use crate::spec::{BuildContext, ProblemFile, SpaceKind, SpaceTable, Surface};
use serde::{Deserialize, Serialize};

/// `kind = "torus"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TorusSpec {
    /// Distance from the centre to the tube's centre line (default 1).
    pub major_radius: f64,
    /// The tube's radius (default 0.6).
    pub minor_radius: f64,
}

impl TorusSpec {
    /// The torus.
    pub fn build(&self) -> Result<Torus> {
        Torus::new(self.major_radius, self.minor_radius)
    }
}

impl SpaceKind for Torus {
    type Spec = TorusSpec;
    const KEYS: &'static [&'static str] = &["major_radius", "minor_radius"];

    fn read(table: &SpaceTable) -> Result<TorusSpec> {
        let major = positive("space.major_radius", table.major_radius.unwrap_or(1.0))?;
        let minor = positive("space.minor_radius", table.minor_radius.unwrap_or(0.6))?;
        if minor >= major {
            return Err(invalid(format!(
                "torus needs minor_radius < major_radius, got {minor} ≥ {major}"
            )));
        }
        Ok(TorusSpec {
            major_radius: major,
            minor_radius: minor,
        })
    }

    fn write(spec: &TorusSpec) -> SpaceTable {
        SpaceTable {
            major_radius: Some(spec.major_radius),
            minor_radius: Some(spec.minor_radius),
            ..Default::default()
        }
    }

    fn build(spec: &TorusSpec, file: ProblemFile, _: &mut BuildContext) -> Result<Problem<Self>> {
        let space = spec.build()?;
        let world = surface_world(&file.obstacles, file.robot.radius, space.clone())?;
        finish(file, space, world)
    }

    fn surface(spec: &TorusSpec) -> Result<Option<Surface>> {
        Ok(Some(Surface::Torus(spec.build()?)))
    }
}

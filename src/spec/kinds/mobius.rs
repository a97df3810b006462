//! `kind = "mobius"`: the Möbius strip, a ball robot among balls.

pub use crate::space::Mobius;

use super::finish::finish;
use super::obstacle_worlds::surface_world;
use super::values::positive;
use crate::error::{Result, invalid};
use crate::problem::Problem;
use crate::spec::{BuildContext, ProblemFile, SpaceKind, SpaceTable, Surface};
use serde::{Deserialize, Serialize};

/// `kind = "mobius"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MobiusSpec {
    /// The centre line's radius (default 1).
    pub radius: f64,
    /// Half the strip's width (default 0.5).
    pub half_width: f64,
}

impl MobiusSpec {
    /// The Möbius strip.
    pub fn build(&self) -> Result<Mobius> {
        Mobius::new(self.radius, self.half_width)
    }
}

impl SpaceKind for Mobius {
    type Spec = MobiusSpec;
    const KEYS: &'static [&'static str] = &["radius", "half_width"];

    fn read(table: &SpaceTable) -> Result<MobiusSpec> {
        let radius = positive("space.radius", table.radius.unwrap_or(1.0))?;
        let w = positive("space.half_width", table.half_width.unwrap_or(0.5))?;
        if w >= radius {
            return Err(invalid(format!(
                "Möbius strip needs half_width < radius, got {w} ≥ {radius}"
            )));
        }
        Ok(MobiusSpec {
            radius,
            half_width: w,
        })
    }

    fn write(spec: &MobiusSpec) -> SpaceTable {
        SpaceTable {
            radius: Some(spec.radius),
            half_width: Some(spec.half_width),
            ..Default::default()
        }
    }

    fn build(spec: &MobiusSpec, file: ProblemFile, _: &mut BuildContext) -> Result<Problem<Self>> {
        let space = spec.build()?;
        let world = surface_world(&file.obstacles, file.robot.radius, space.clone())?;
        finish(file, space, world)
    }

    fn surface(spec: &MobiusSpec) -> Result<Option<Surface>> {
        Ok(Some(Surface::Mobius(spec.build()?)))
    }
}

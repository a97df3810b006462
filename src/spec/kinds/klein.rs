//! `kind = "klein"`: the Klein bottle (no parameters), a ball robot among balls.

pub use crate::space::Klein;

use super::finish::finish;
use super::obstacle_worlds::surface_world;
use crate::error::Result;
use crate::problem::Problem;
use crate::spec::{BuildContext, ProblemFile, SpaceKind, SpaceTable, Surface};
use serde::{Deserialize, Serialize};

/// `kind = "klein"`: the Klein bottle has no parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct KleinSpec;

impl SpaceKind for Klein {
    type Spec = KleinSpec;
    const KEYS: &'static [&'static str] = &[];

    fn read(_: &SpaceTable) -> Result<KleinSpec> {
        Ok(KleinSpec)
    }

    fn build(_: &KleinSpec, file: ProblemFile, _: &mut BuildContext) -> Result<Problem<Self>> {
        let space = Klein::new();
        let world = surface_world(&file.obstacles, file.robot.radius, space.clone())?;
        finish(file, space, world)
    }

    fn surface(_: &KleinSpec) -> Result<Option<Surface>> {
        Ok(Some(Surface::Klein(Klein::new())))
    }
}

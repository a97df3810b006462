//! The parts of a rigid-body problem (`se2`, `se3`, and an arm's obstacles): the body of
//! `[[robot.shapes]]`, the world of `[[obstacles]]` shapes and a MoveIt scene, and the
//! problem with its motion check.

use super::obstacle_worlds::obstacle_tables;
use crate::collision::{Body, PlacedShape, World};
use crate::error::{Result, invalid};
use crate::problem::{MotionCheck, Problem};
use crate::space::StateSpace;
use crate::spec::{BuildContext, ProblemFile};
use crate::validity::{ContinuousMotion, MotionValidity, RigidValidity, StateValidity};
use std::sync::Arc;

/// The body and the world of a rigid-body problem in a `kind` space.
pub(super) fn rigid_parts(
    file: &ProblemFile,
    kind: &str,
    cx: &mut BuildContext,
) -> Result<(Arc<Body>, Arc<World>)> {
    if file.robot.shapes.is_empty() {
        return Err(invalid(format!(
            "a {kind} robot needs at least one [[robot.shapes]] (e.g. type = \"box\", size = [1, 0.5, 0.2])"
        )));
    }
    let body = Arc::new(Body::from_specs(&file.robot.shapes, cx.base)?);
    let obstacles = rigid_obstacles(file, cx)?;
    let world = Arc::new(World::from_specs(&obstacles, cx.base)?);
    cx.warnings
        .extend(body.notes().iter().map(|n| format!("robot.shapes: {n}")));
    cx.warnings.extend(world.notes().iter().cloned());
    Ok((body, world))
}

/// A rigid problem's obstacles: its `[[obstacles]]` and those of its MoveIt scene.
pub(crate) fn rigid_obstacles(
    file: &ProblemFile,
    cx: &mut BuildContext,
) -> Result<Vec<PlacedShape>> {
    let mut obstacles: Vec<PlacedShape> = obstacle_tables(&file.obstacles)?;
    if let Some(scene) = &file.world.moveit_scene {
        let path = cx.base.join(scene);
        let (shapes, notes) = cx.files.moveit_scene(&path)?;
        cx.warnings
            .extend(notes.iter().map(|n| format!("{}: {n}", path.display())));
        obstacles.extend(shapes);
    }
    Ok(obstacles)
}

/// The problem of a rigid body, with a continuous motion check (at the problem's own
/// resolution) when the file asks for one.
pub(super) fn rigid_problem<S>(
    file: ProblemFile,
    space: S,
    validity: RigidValidity,
) -> Result<Problem<S>>
where
    S: StateSpace,
    RigidValidity: StateValidity<S::State>,
    ContinuousMotion: MotionValidity<S>,
{
    let continuous = file.planner.motion == MotionCheck::Continuous;
    let problem = super::finish::finish(file, space, validity.clone())?;
    Ok(if continuous {
        let resolution = problem.motion.resolution();
        problem.with_motion(ContinuousMotion::new(validity, resolution))
    } else {
        problem
    })
}

//! [`Scene`]: what a problem looks like, for pictures and viewers.
//!
//! A result file carries it (`"scene"` in the JSON) so that `render` and `export` can draw
//! the obstacles, the start and the goal without the problem file.

use super::{ObstacleSpec, ProblemFile, RobotRule, RobotSpec, SpaceSpec};
use crate::collision::PlacedShape;
use crate::problem::PlannerParams;
use crate::validity::{Ball, Circle};
use serde::{Deserialize, Serialize};

/// The problem as drawn: the space's shape parameters, the robot, every obstacle (in
/// world coordinates), start and goal (as coordinates and as 3-D points), and the
/// planner's parameters.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// The space (kind and shape parameters, defaults filled in; written as the
    /// `[space]` table).
    pub space: Option<SpaceSpec>,
    /// The `[robot]` table as written.
    #[serde(default)]
    pub robot: RobotSpec,
    /// Discs on the plane.
    #[serde(default)]
    pub circles: Vec<Circle>,
    /// Polygons on the plane (vertices in order).
    #[serde(default)]
    pub polygons: Vec<Vec<[f64; 2]>>,
    /// Balls in 3-D (the surfaces' holes).
    #[serde(default)]
    pub balls: Vec<Ball>,
    /// Rigid obstacles in the world frame (boxes, spheres, cylinders, meshes), including
    /// those imported from a MoveIt scene.
    #[serde(default)]
    pub shapes: Vec<PlacedShape>,
    /// Start state coordinates.
    #[serde(default)]
    pub start: Vec<f64>,
    /// Goal state coordinates.
    #[serde(default)]
    pub goal: Vec<f64>,
    /// The start's 3-D point (z = 0 on the plane).
    #[serde(default)]
    pub start_point: [f64; 3],
    /// The goal's 3-D point.
    #[serde(default)]
    pub goal_point: [f64; 3],
    /// The planner's parameters: those the run used (a result's scene is made by the
    /// run, with its overrides: seed, time limit, cost ratio), so that a result can be
    /// reproduced from its own record.
    #[serde(default)]
    pub params: PlannerParams,
}

impl Scene {
    /// The scene of a problem file whose problem has been built (so its obstacle tables
    /// are known to parse) in `space`; `shapes` are its rigid obstacles, scene imports
    /// included.
    pub(crate) fn of_file(file: &ProblemFile, space: SpaceSpec, shapes: Vec<PlacedShape>) -> Self {
        // A ball robot's obstacles are circles, polygons and balls; the others' are
        // shapes (`shapes`).
        let balls = space.robot() == RobotRule::Ball;
        let mut scene = Scene {
            space: Some(space),
            robot: file.robot.clone(),
            start: file.query.start.clone(),
            goal: file.query.goal.clone(),
            params: file.planner.clone(),
            shapes,
            ..Default::default()
        };
        if balls {
            for table in &file.obstacles {
                let Ok(o) = toml::Value::Table(table.clone()).try_into::<ObstacleSpec>() else {
                    continue;
                };
                scene.circles.extend(o.circle);
                scene.polygons.extend(o.polygon);
                scene.balls.extend(o.ball);
            }
        }
        scene
    }
}

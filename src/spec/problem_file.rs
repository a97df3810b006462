//! [`ProblemFile`]: a problem file (TOML) as written, and its smaller tables.

use super::{RobotSpec, SpaceTable};
use crate::problem::PlannerParams;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// A problem file as written (see `worlds/` for examples).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProblemFile {
    /// Name of the scenario.
    pub name: String,
    /// Optional free text.
    #[serde(default)]
    pub description: Option<String>,
    /// The space, as written (read into a [`SpaceSpec`](super::SpaceSpec)).
    pub space: SpaceTable,
    /// The robot.
    #[serde(default)]
    pub robot: RobotSpec,
    /// Obstacles: [`ObstacleSpec`](super::ObstacleSpec) tables on the plane and surfaces,
    /// [`PlacedShape`](crate::collision::PlacedShape) tables (`type = "box"`, ...) for rigid bodies; read once the space kind is known.
    #[serde(default)]
    pub obstacles: Vec<toml::Table>,
    /// Obstacles from elsewhere (rigid bodies).
    #[serde(default)]
    pub world: WorldSpec,
    /// Start and goal.
    pub query: QuerySpec,
    /// Estimator parameters (all optional).
    #[serde(default)]
    pub planner: PlannerParams,
    /// What the scenario is known to contain.
    #[serde(default)]
    pub expect: Expect,
}

/// `[world]`: obstacles imported from other files (rigid bodies).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldSpec {
    /// A MoveIt planning-scene YAML (collision objects with primitives and poses),
    /// relative to the problem file.
    pub moveit_scene: Option<PathBuf>,
}

/// `[query]`: start and goal in state coordinates.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuerySpec {
    /// Start state.
    pub start: Vec<f64>,
    /// Goal state.
    pub goal: Vec<f64>,
}

/// `[expect]`: facts about the scenario that tests hold it to.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expect {
    /// The exact number of modes.
    pub modes: Option<usize>,
    /// At least this many modes (when the exact number is not known).
    pub modes_min: Option<usize>,
    /// At most this many modes (with `modes_min`, a range: e.g. when a local optimum
    /// beside the distinct classes is found from some seeds only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modes_max: Option<usize>,
}

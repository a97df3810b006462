//! Channel names, message types and JSON schemas of the MCAP files `pathmodes` writes.
//!
//! Every channel uses the `json` message encoding with a `jsonschema` schema, so any MCAP
//! reader can decode the messages without knowing `pathmodes`.

use crate::modes::{ModeRecord, Termination};
use crate::roadmap::RoadmapStats;
use crate::spec::{SPACE_KINDS, Scene};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// The problem and its parameters: one message.
pub const TOPIC_PROBLEM: &str = "/pathmodes/problem";
/// One message per mode.
pub const TOPIC_MODES: &str = "/pathmodes/modes";
/// `foxglove.SceneUpdate` messages drawing the obstacles and the modes.
pub const TOPIC_SCENE: &str = "/pathmodes/scene";
/// Schema name of [`TOPIC_PROBLEM`].
pub const SCHEMA_PROBLEM: &str = "pathmodes.Problem";
/// Schema name of [`TOPIC_MODES`].
pub const SCHEMA_MODE: &str = "pathmodes.Mode";
/// Schema name of the joint-state channels.
pub const SCHEMA_JOINT_STATE: &str = "pathmodes.JointState";
/// Name of the MCAP metadata record (seed, version, problem, space).
pub const METADATA_NAME: &str = "pathmodes";
/// The version of `pathmodes` written into every file.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The file-level metadata record of a result (`seed`, `version`, `problem`, `space`, and
/// for arms `collision_searched` and `collision_certified`, `"none"` when nothing
/// certified), named [`METADATA_NAME`], which both profiles write.
pub(super) fn result_metadata(set: &crate::modes::ModeSet) -> mcap::records::Metadata {
    let collision = set.collision.iter().flat_map(|c| {
        [
            ("collision_searched", c.searched.clone()),
            (
                "collision_certified",
                c.certified.clone().unwrap_or_else(|| "none".into()),
            ),
        ]
    });
    let metadata = [
        ("seed", set.seed.to_string()),
        ("version", VERSION.to_string()),
        ("problem", set.problem.clone()),
        ("space", set.space.clone()),
    ]
    .into_iter()
    .chain(collision)
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    mcap::records::Metadata {
        name: METADATA_NAME.into(),
        metadata,
    }
}

/// The joint-state channel of mode `k` (0-based, cheapest first), written for arms.
///
/// ```
/// assert_eq!(pathmodes::io::mcap::joint_states_topic(2), "/pathmodes/mode_2/joint_states");
/// ```
pub fn joint_states_topic(k: usize) -> String {
    format!("/pathmodes/mode_{k}/joint_states")
}

/// The `/pathmodes/problem` message: the result's summary without its modes, so that a
/// reader can rebuild the whole [`ModeSet`](crate::ModeSet) from the file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProblemMessage {
    /// Problem name.
    pub problem: String,
    /// Space kind.
    pub space: String,
    /// Seed of the run.
    pub seed: u64,
    /// Version of `pathmodes` that wrote the file.
    pub version: String,
    /// What stopped the run.
    pub termination: Termination,
    /// Whether roadmap and every mode converged.
    pub converged: bool,
    /// Wall-clock time of the run in seconds.
    pub time_s: f64,
    /// Final roadmap size.
    pub roadmap: RoadmapStats,
    /// Estimator iterations.
    pub iterations: u64,
    /// Number of mode messages on `/pathmodes/modes`.
    pub mode_count: usize,
    /// For arms: the joint names, in state-coordinate order.
    #[serde(default)]
    pub joint_names: Option<Vec<String>>,
    /// The problem as drawn: space, robot, obstacles, start, goal and planner parameters.
    #[serde(default)]
    pub scene: Option<Scene>,
    /// Seconds to the first start→goal path, if any.
    #[serde(default)]
    pub first_path_s: Option<f64>,
    /// Distinct homotopy classes among the modes and the modes sharing one, where known.
    #[serde(default)]
    pub classes: Option<crate::modes::Classes>,
    /// For arms: the collision models that searched and certified, and what
    /// certification repaired or dropped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collision: Option<crate::modes::CollisionCheck>,
}

/// One `/pathmodes/modes` message.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeMessage {
    /// Index of the mode in the result (0 = cheapest).
    pub id: usize,
    /// The mode: cost, converged, iterations, states, points, class.
    #[serde(flatten)]
    pub mode: ModeRecord,
}

/// One message on `/pathmodes/mode_<k>/joint_states`: the joints' positions at one
/// waypoint of the mode, at a time proportional to the distance travelled.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointStateMessage {
    /// Time since the start of the trajectory.
    pub timestamp: Time,
    /// Joint names.
    pub name: Vec<String>,
    /// Joint positions (radians or metres), in the order of `name`.
    pub position: Vec<f64>,
}

/// A time as seconds and nanoseconds (Foxglove's `time`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Time {
    /// Whole seconds.
    pub sec: u32,
    /// Nanoseconds, below 10⁹.
    pub nsec: u32,
}

impl Time {
    /// The time `nanos` nanoseconds after zero.
    pub fn from_nanos(nanos: u64) -> Self {
        Self {
            sec: u32::try_from(nanos / 1_000_000_000).unwrap_or(u32::MAX),
            nsec: (nanos % 1_000_000_000) as u32,
        }
    }
}

fn number_array(description: &str) -> Value {
    json!({"type": "array", "items": {"type": "number"}, "description": description})
}

/// The JSON schema of a `{sec, nsec}` time.
pub(crate) fn time_schema(description: &str) -> Value {
    json!({
        "type": "object", "title": "time", "description": description,
        "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}
        },
        "required": ["sec", "nsec"]
    })
}

/// The JSON schema of [`ModeMessage`].
pub fn mode_schema() -> Value {
    json!({
        "title": SCHEMA_MODE,
        "description": "One mode: a locally optimal path of its own topological class",
        "type": "object",
        "properties": {
            "id": {"type": "integer", "minimum": 0, "description": "Index of the mode, 0 = cheapest"},
            "cost": {"type": "number", "description": "Path length in the space's metric"},
            "converged": {"type": "boolean", "description": "Whether the optimizer had converged on it"},
            "iterations": {"type": "integer", "minimum": 0, "description": "Optimizer iterations applied"},
            "states": {"type": "array", "items": number_array("One state"),
                       "description": "State coordinates along the path"},
            "points": {"type": "array", "items": number_array("x, y, z"),
                       "description": "The 3-D point of each state (z = 0 on the plane)"},
            "class": {"type": ["string", "null"], "description": "Homotopy class label where known"},
            "keypoints": {"type": "object",
                          "description": "Arms: the paths of the keypoints (tips and link origins) that tell modes apart",
                          "properties": {
                              "names": {"type": "array", "items": {"type": "string"}, "description": "Keypoint (link) names"},
                              "points": {"type": "array", "items": {"type": "array", "items": number_array("x, y, z")},
                                         "description": "One polyline per keypoint, one point per state"}
                          },
                          "required": ["names", "points"]}
        },
        "required": ["id", "cost", "converged", "iterations", "states", "points"]
    })
}

/// The JSON schema of [`ProblemMessage`].
pub fn problem_schema() -> Value {
    let object = |d: &str| json!({"type": "object", "description": d});
    json!({
        "title": SCHEMA_PROBLEM,
        "description": "The problem, its parameters and the run's summary",
        "type": "object",
        "properties": {
            "problem": {"type": "string", "description": "Problem name"},
            "space": {"type": "string", "description": format!("Space kind ({SPACE_KINDS})")},
            "seed": {"type": "integer", "minimum": 0, "description": "Seed of the random number generator"},
            "version": {"type": "string", "description": "Version of pathmodes that wrote the file"},
            "termination": {"type": "string", "enum": ["converged", "time_limit", "iterations", "interrupted"]},
            "converged": {"type": "boolean"},
            "time_s": {"type": "number", "description": "Wall-clock time of the run"},
            "roadmap": object("Final roadmap size: vertices, edges"),
            "iterations": {"type": "integer", "minimum": 0},
            "mode_count": {"type": "integer", "minimum": 0, "description": "Messages on /pathmodes/modes"},
            "joint_names": {"type": ["array", "null"], "items": {"type": "string"}},
            "first_path_s": {"type": ["number", "null"], "description": "Seconds to the first start-to-goal path"},
            "classes": {"type": ["object", "null"], "description": "Distinct homotopy classes among the modes (distinct) and the modes sharing one (shared)"},
            "scene": {
                "type": ["object", "null"],
                "description": "The problem as drawn",
                "properties": {
                    "space": object("The [space] table: kind and shape parameters"),
                    "robot": object("The [robot] table"),
                    "circles": {"type": "array", "items": object("center [x, y], radius")},
                    "polygons": {"type": "array", "items": {"type": "array", "items": number_array("x, y")}},
                    "balls": {"type": "array", "items": object("center [x, y, z], radius")},
                    "shapes": {"type": "array", "items": object("type, size parameters, pose {xyz, rpy | quat_xyzw}, name")},
                    "start": number_array("Start state coordinates"),
                    "goal": number_array("Goal state coordinates"),
                    "start_point": number_array("The start's 3-D point"),
                    "goal_point": number_array("The goal's 3-D point"),
                    "params": object("The [planner] parameters (seed, epsilon, ...)")
                }
            }
        },
        "required": ["problem", "space", "seed", "version", "termination", "converged",
                     "time_s", "roadmap", "iterations", "mode_count"]
    })
}

/// The JSON schema of [`JointStateMessage`].
pub fn joint_state_schema() -> Value {
    json!({
        "title": SCHEMA_JOINT_STATE,
        "description": "Joint positions at one waypoint of a mode's trajectory",
        "type": "object",
        "properties": {
            "timestamp": time_schema("Time since the start of the trajectory (1 s per radian or metre travelled)"),
            "name": {"type": "array", "items": {"type": "string"}, "description": "Joint names"},
            "position": number_array("Joint positions, in the order of name")
        },
        "required": ["timestamp", "name", "position"]
    })
}

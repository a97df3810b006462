//! MCAP export and import: the result's channels, their JSON schemas, the Foxglove scene.

mod foxglove;
mod reader;
mod scene_drawing;
mod scene_obstacles;
mod schemas;
mod writer;

pub use foxglove::{SCHEMA_SCENE_UPDATE, SceneUpdate, scene_update_schema};
pub use reader::{MCAP_MAGIC, McapContents, parse_mcap, read_mcap};
pub use scene_drawing::{mode_color, scene_update};
pub use schemas::{
    JointStateMessage, METADATA_NAME, ModeMessage, ProblemMessage, SCHEMA_JOINT_STATE, SCHEMA_MODE,
    SCHEMA_PROBLEM, TOPIC_MODES, TOPIC_PROBLEM, TOPIC_SCENE, Time, joint_state_schema,
    joint_states_topic, mode_schema, problem_schema,
};
pub use writer::{VERSION, to_mcap_bytes, write_mcap};

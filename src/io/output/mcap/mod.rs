//! MCAP export and import: the result's channels, their JSON schemas, the Foxglove scene;
//! and the `ros2` profile (CDR messages with ROS 2 Humble's `ros2msg` schemas).

mod cdr;
mod foxglove;
mod reader;
pub mod ros2;
mod ros2_header;
mod ros2_markers;
mod ros2_schemas;
mod scene_drawing;
mod scene_obstacles;
mod scene_style;
mod schemas;
mod writer;

pub use cdr::CdrWriter;
pub use foxglove::{SCHEMA_SCENE_UPDATE, SceneUpdate, scene_update_schema};
pub use reader::{MCAP_MAGIC, McapContents, parse_mcap, read_mcap};
pub use ros2_schemas::{DISPLAY_TRAJECTORY, JOINT_TRAJECTORY, MARKER_ARRAY, PATH, ros2_schema};
pub use scene_drawing::{mode_color, scene_update};
pub use schemas::{
    JointStateMessage, METADATA_NAME, ModeMessage, ProblemMessage, SCHEMA_JOINT_STATE, SCHEMA_MODE,
    SCHEMA_PROBLEM, TOPIC_MODES, TOPIC_PROBLEM, TOPIC_SCENE, Time, VERSION, joint_state_schema,
    joint_states_topic, mode_schema, problem_schema,
};
pub use writer::{McapProfile, to_mcap_bytes, write_mcap, write_mcap_profile};

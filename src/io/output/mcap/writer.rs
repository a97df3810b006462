//! Writing a [`ModeSet`] as an MCAP file (zstd chunks, summary and indexes).

use super::foxglove::{SCHEMA_SCENE_UPDATE, scene_update_schema};
use super::scene_drawing::scene_update;
use super::schemas::{
    JointStateMessage, ModeMessage, ProblemMessage, SCHEMA_JOINT_STATE, SCHEMA_MODE,
    SCHEMA_PROBLEM, TOPIC_MODES, TOPIC_PROBLEM, TOPIC_SCENE, Time, VERSION, joint_state_schema,
    joint_states_topic, mode_schema, problem_schema, result_metadata,
};
use crate::error::{Error, Result};
use crate::io::write_atomic;
use crate::modes::ModeSet;
use mcap::records::MessageHeader;
use mcap::{WriteOptions, Writer};
use std::collections::BTreeMap;
use std::io::Cursor;
use std::path::Path;

/// Joint-state timestamps: one second per unit of distance travelled (radian or metre).
const NANOS_PER_UNIT: f64 = 1e9;

/// The kind of MCAP file to write (with the `cli` feature, also a command-line value:
/// `default`, `ros2`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum McapProfile {
    /// JSON messages with JSON schemas (Foxglove; read back by `compress`): see
    /// [`write_mcap`].
    #[default]
    Default,
    /// ROS 2 messages (CDR with `ros2msg` schemas, ROS 2 Humble's definitions): see
    /// [`super::ros2`].
    Ros2,
}

/// Write `set` to `path` as an MCAP file of `profile`, atomically.
///
/// ```
/// use pathmodes::io::mcap::{McapProfile, write_mcap_profile};
/// let set: pathmodes::ModeSet = serde_json::from_str(r#"{"problem": "p", "space": "plane",
///   "seed": 1, "termination": "converged", "converged": true, "time_s": 0.1,
///   "roadmap": {"vertices": 2, "edges": 1}, "iterations": 3,
///   "modes": [{"cost": 1.0, "converged": true, "iterations": 11,
///              "states": [[0.0, 0.0], [1.0, 0.0]],
///              "points": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]}]}"#).unwrap();
/// let file = std::env::temp_dir().join(format!("doc-ros2-{}.mcap", std::process::id()));
/// write_mcap_profile(&set, &file, McapProfile::Ros2).unwrap();
/// let bytes = std::fs::read(&file).unwrap();
/// assert!(bytes.windows(4).any(|w| w == b"ros2"));
/// # std::fs::remove_file(&file).unwrap();
/// ```
pub fn write_mcap_profile(set: &ModeSet, path: &Path, profile: McapProfile) -> Result<()> {
    let bytes = match profile {
        McapProfile::Default => mcap_bytes(set),
        McapProfile::Ros2 => super::ros2::ros2_mcap_bytes(set),
    }
    .map_err(|message| Error::Mcap {
        path: path.to_path_buf(),
        message,
    })?;
    write_atomic(path, &bytes)
}

/// Write `set` to `path` as MCAP, atomically (temporary file in the same folder, then
/// rename).
///
/// Channels (all JSON with a JSON schema): `/pathmodes/problem` (one
/// [`ProblemMessage`]), `/pathmodes/modes` (one [`ModeMessage`] per mode),
/// `/pathmodes/scene` (one `foxglove.SceneUpdate`), and for arms (when
/// [`ModeSet::joint_names`] is set) `/pathmodes/mode_<k>/joint_states`. A metadata record
/// `pathmodes` holds the seed and the version.
pub fn write_mcap(set: &ModeSet, path: &Path) -> Result<()> {
    let bytes = mcap_bytes(set).map_err(|message| Error::Mcap {
        path: path.to_path_buf(),
        message,
    })?;
    write_atomic(path, &bytes)
}

/// The MCAP file of `set`, in memory.
///
/// ```
/// use pathmodes::ModeSet;
/// let set: ModeSet = serde_json::from_str(r#"{"problem": "p", "space": "plane", "seed": 1,
///   "termination": "converged", "converged": true, "time_s": 0.1,
///   "roadmap": {"vertices": 2, "edges": 1}, "iterations": 3,
///   "modes": [{"cost": 1.0, "converged": true, "iterations": 11,
///              "states": [[0.0, 0.0], [1.0, 0.0]],
///              "points": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]}]}"#).unwrap();
/// let bytes = pathmodes::io::mcap::to_mcap_bytes(&set).unwrap();
/// let back = pathmodes::io::mcap::parse_mcap(&bytes, "memory".as_ref()).unwrap();
/// assert_eq!(back.set.modes, set.modes);
/// assert_eq!(back.metadata["seed"], "1");
/// ```
pub fn to_mcap_bytes(set: &ModeSet) -> Result<Vec<u8>> {
    mcap_bytes(set).map_err(|message| Error::Mcap {
        path: "<memory>".into(),
        message,
    })
}

fn mcap_bytes(set: &ModeSet) -> std::result::Result<Vec<u8>, String> {
    let e = |err: mcap::McapError| err.to_string();
    let json = |v: &serde_json::Value| serde_json::to_vec(v).map_err(|err| err.to_string());
    let options = WriteOptions::new()
        .compression(Some(mcap::Compression::Zstd))
        .profile("")
        .library(format!("pathmodes {VERSION}"));
    let mut w: Writer<Cursor<Vec<u8>>> = options.create(Cursor::new(Vec::new())).map_err(e)?;
    let no_meta = BTreeMap::new();
    let channel = |w: &mut Writer<_>, topic: &str, schema: &str, data: &serde_json::Value| {
        let schema_id = w
            .add_schema(schema, "jsonschema", &json(data)?)
            .map_err(e)?;
        w.add_channel(schema_id, topic, "json", &no_meta).map_err(e)
    };
    let problem_channel = channel(&mut w, TOPIC_PROBLEM, SCHEMA_PROBLEM, &problem_schema())?;
    let modes_channel = channel(&mut w, TOPIC_MODES, SCHEMA_MODE, &mode_schema())?;
    let scene_channel = channel(
        &mut w,
        TOPIC_SCENE,
        SCHEMA_SCENE_UPDATE,
        &scene_update_schema(),
    )?;
    let mut sequence = 0u32;
    let mut write = |w: &mut Writer<_>, channel_id: u16, log_time: u64, data: &[u8]| {
        sequence += 1;
        let header = MessageHeader {
            channel_id,
            sequence,
            log_time,
            publish_time: log_time,
        };
        w.write_to_known_channel(&header, data).map_err(e)
    };
    let problem = ProblemMessage {
        problem: set.problem.clone(),
        space: set.space.clone(),
        seed: set.seed,
        version: VERSION.into(),
        termination: set.termination,
        converged: set.converged,
        time_s: set.time_s,
        roadmap: set.roadmap,
        iterations: set.iterations,
        mode_count: set.modes.len(),
        joint_names: set.joint_names.clone(),
        scene: set.scene.clone(),
        first_path_s: set.first_path_s,
        classes: set.classes.clone(),
        collision: set.collision.clone(),
    };
    write(&mut w, problem_channel, 0, &to_json(&problem)?)?;
    for (id, mode) in set.modes.iter().enumerate() {
        let message = ModeMessage {
            id,
            mode: mode.clone(),
        };
        write(&mut w, modes_channel, 0, &to_json(&message)?)?;
    }
    write(&mut w, scene_channel, 0, &to_json(&scene_update(set))?)?;
    if let Some(names) = &set.joint_names {
        for (k, mode) in set.modes.iter().enumerate() {
            let topic = joint_states_topic(k);
            let id = channel(&mut w, &topic, SCHEMA_JOINT_STATE, &joint_state_schema())?;
            let mut travelled = 0.0;
            for (i, state) in mode.states.iter().enumerate() {
                if state.len() != names.len() {
                    return Err(format!(
                        "mode {k} state {i} has {} coordinates for {} joint names",
                        state.len(),
                        names.len()
                    ));
                }
                if i > 0 {
                    travelled += distance(&mode.states[i - 1], state);
                }
                let nanos = (travelled * NANOS_PER_UNIT).round() as u64;
                let message = JointStateMessage {
                    timestamp: Time::from_nanos(nanos),
                    name: names.clone(),
                    position: state.clone(),
                };
                write(&mut w, id, nanos, &to_json(&message)?)?;
            }
        }
    }
    w.write_metadata(&result_metadata(set)).map_err(e)?;
    w.finish().map_err(e)?;
    Ok(w.into_inner().into_inner())
}

/// Euclidean distance between two coordinate vectors (joint space of an arm).
fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

fn to_json<T: serde::Serialize>(value: &T) -> std::result::Result<Vec<u8>, String> {
    serde_json::to_vec(value).map_err(|e| e.to_string())
}

//! Reading back the MCAP files `pathmodes` writes (used by `pathmodes compress`).

use super::schemas::{
    METADATA_NAME, ModeMessage, ProblemMessage, SCHEMA_MODE, SCHEMA_PROBLEM, TOPIC_MODES,
    TOPIC_PROBLEM,
};
use crate::error::{Error, Result};
use crate::modes::ModeSet;
use std::collections::BTreeMap;
use std::path::Path;

/// The magic bytes every MCAP file starts with.
pub const MCAP_MAGIC: &[u8] = b"\x89MCAP0\r\n";

/// What a `pathmodes` MCAP file holds.
#[derive(Clone, Debug, PartialEq)]
pub struct McapContents {
    /// The result, rebuilt from `/pathmodes/problem` and `/pathmodes/modes` (modes in
    /// the order of their `id`).
    pub set: ModeSet,
    /// The `pathmodes` metadata record (seed, version, problem, space).
    pub metadata: BTreeMap<String, String>,
    /// Messages per topic.
    pub message_counts: BTreeMap<String, usize>,
}

/// Read a `pathmodes` MCAP file.
pub fn read_mcap(path: &Path) -> Result<McapContents> {
    let bytes = std::fs::read(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_mcap(&bytes, path)
}

/// Parse the bytes of a `pathmodes` MCAP file; `origin` names it in errors.
pub fn parse_mcap(bytes: &[u8], origin: &Path) -> Result<McapContents> {
    let bad = |message: String| Error::Mcap {
        path: origin.to_path_buf(),
        message,
    };
    if !bytes.starts_with(MCAP_MAGIC) {
        return Err(bad("not an MCAP file (no magic bytes)".into()));
    }
    let mut problem: Option<ProblemMessage> = None;
    let mut modes: Vec<ModeMessage> = Vec::new();
    let mut message_counts = BTreeMap::new();
    let stream = mcap::MessageStream::new(bytes).map_err(|e| bad(e.to_string()))?;
    for message in stream {
        let message = message.map_err(|e| bad(e.to_string()))?;
        let topic = message.channel.topic.as_str();
        *message_counts.entry(topic.to_string()).or_insert(0) += 1;
        let schema = message.channel.schema.as_ref().map(|s| s.name.as_str());
        let decode_error = |e: serde_json::Error| bad(format!("a message on {topic}: {e}"));
        match (topic, schema) {
            (TOPIC_PROBLEM, Some(SCHEMA_PROBLEM)) => {
                problem = Some(serde_json::from_slice(&message.data).map_err(decode_error)?);
            }
            (TOPIC_MODES, Some(SCHEMA_MODE)) => {
                modes.push(serde_json::from_slice(&message.data).map_err(decode_error)?);
            }
            _ => {}
        }
    }
    let problem = problem.ok_or_else(|| bad(format!("no message on {TOPIC_PROBLEM}")))?;
    if modes.len() != problem.mode_count {
        return Err(bad(format!(
            "{TOPIC_MODES} has {} messages, {TOPIC_PROBLEM} says {}",
            modes.len(),
            problem.mode_count
        )));
    }
    modes.sort_by_key(|m| m.id);
    let metadata = read_metadata(bytes).map_err(bad)?;
    let set = ModeSet {
        problem: problem.problem,
        space: problem.space,
        seed: problem.seed,
        termination: problem.termination,
        converged: problem.converged,
        time_s: problem.time_s,
        roadmap: problem.roadmap,
        iterations: problem.iterations,
        modes: modes.into_iter().map(|m| m.mode).collect(),
        scene: problem.scene,
        joint_names: problem.joint_names,
        first_path_s: problem.first_path_s,
        classes: problem.classes,
        collision: problem.collision,
    };
    Ok(McapContents {
        set,
        metadata,
        message_counts,
    })
}

/// The `pathmodes` metadata record, found through the summary's metadata index.
fn read_metadata(bytes: &[u8]) -> std::result::Result<BTreeMap<String, String>, String> {
    let summary = mcap::Summary::read(bytes)
        .map_err(|e| e.to_string())?
        .ok_or("no summary section")?;
    for index in &summary.metadata_indexes {
        if index.name == METADATA_NAME {
            let record = mcap::read::metadata(bytes, index).map_err(|e| e.to_string())?;
            return Ok(record.metadata);
        }
    }
    Err(format!("no metadata record named {METADATA_NAME:?}"))
}

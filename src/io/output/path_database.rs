//! Reading a database of recorded paths: JSON lines (`{"states": [[...], ...]}` per
//! line) or an MCAP file written by `pathmodes` (its modes).

use super::mcap::{MCAP_MAGIC, parse_mcap};
use crate::error::{Error, Result};
use crate::modes::RecordedPath;
use rayon::prelude::*;
use serde::Deserialize;
use std::path::Path;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Line {
    states: Vec<Vec<f64>>,
}

/// Read a path database: an MCAP file (recognized by its magic bytes) gives its modes'
/// states; anything else is read as JSON lines, one `{"states": [[...], ...]}` per line
/// (blank lines are skipped; a line that does not parse becomes an entry with an error,
/// so that it is reported rather than dropped).
///
/// ```
/// let dir = std::env::temp_dir().join(format!("pathmodes-doc-db-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let file = dir.join("paths.jsonl");
/// std::fs::write(&file, "{\"states\": [[0, 0], [1, 1]]}\n\nnot json\n").unwrap();
/// let paths = pathmodes::io::read_path_database(&file).unwrap();
/// assert_eq!(paths.len(), 2);
/// assert_eq!(paths[0].states, Ok(vec![vec![0.0, 0.0], vec![1.0, 1.0]]));
/// assert_eq!(paths[1].line, Some(3));
/// assert!(paths[1].states.is_err());
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn read_path_database(path: &Path) -> Result<Vec<RecordedPath>> {
    let bytes = std::fs::read(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    if bytes.starts_with(MCAP_MAGIC) {
        let contents = parse_mcap(&bytes, path)?;
        return Ok(contents
            .set
            .modes
            .into_iter()
            .enumerate()
            .map(|(k, mode)| RecordedPath {
                source: format!("mode {k}"),
                line: None,
                states: Ok(mode.states),
            })
            .collect());
    }
    let text = String::from_utf8(bytes).map_err(|e| Error::Parse {
        path: path.to_path_buf(),
        message: format!("neither MCAP nor UTF-8 JSON lines: {e}"),
    })?;
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .collect();
    // Parsing is the slow part of reading a large database; lines are independent.
    Ok(lines
        .par_iter()
        .map(|&(i, l)| RecordedPath {
            source: format!("line {}", i + 1),
            line: Some(i + 1),
            states: serde_json::from_str::<Line>(l)
                .map(|l| l.states)
                .map_err(|e| format!("not a path record: {e}")),
        })
        .collect())
}

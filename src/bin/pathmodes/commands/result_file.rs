//! Reading a result file (`pathmodes run --json` output) back, for `render` and `export`.

use pathmodes::ModeSet;
use std::path::Path;

/// The result in `path`; a file that is not one is bad input naming the file and line.
pub fn read_result(path: &Path) -> pathmodes::Result<ModeSet> {
    let text = std::fs::read_to_string(path).map_err(|source| pathmodes::Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    serde_json::from_str(&text).map_err(|e| pathmodes::Error::Parse {
        path: path.to_path_buf(),
        message: format!("not a pathmodes result: {e}"),
    })
}

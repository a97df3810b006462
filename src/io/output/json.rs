//! Reading JSON files (results, path databases) with the file and line in errors.

use crate::error::{Error, Result};
use serde::de::DeserializeOwned;
use std::path::Path;

/// Read the JSON file at `path` as a `T` (e.g. a [`ModeSet`](crate::ModeSet) written by
/// `pathmodes run --json`).
pub fn load_json<T: DeserializeOwned>(path: &Path) -> Result<T> {
    let text = crate::io::read_text(path)?;
    parse_json(&text, path)
}

/// Parse JSON text as a `T`; `origin` names it in errors, which give the line and column
/// and, for a value of the wrong shape, the key it was under.
///
/// ```
/// use pathmodes::ModeSet;
/// use pathmodes::io::parse_json;
/// let err = parse_json::<ModeSet>("{\n  \"problem\": 3\n}", "r.json".as_ref()).unwrap_err();
/// let text = err.to_string();
/// assert!(text.starts_with("r.json: "), "{text}");
/// assert!(text.contains("line 2"), "{text}");
/// assert_eq!(err.exit_code(), 3);
/// ```
pub fn parse_json<T: DeserializeOwned>(text: &str, origin: &Path) -> Result<T> {
    serde_json::from_str(text).map_err(|e| Error::Parse {
        path: origin.to_path_buf(),
        message: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ModeSet;

    #[test]
    fn a_truncated_result_names_file_and_line() {
        let err = parse_json::<ModeSet>("{\"problem\": \"x\",\n\"modes\": [", "r.json".as_ref())
            .unwrap_err()
            .to_string();
        assert!(err.contains("r.json"), "{err}");
        assert!(err.contains("line 2"), "{err}");
    }

    #[test]
    fn a_missing_file_is_an_io_error() {
        let err = load_json::<ModeSet>("no/such/result.json".as_ref()).unwrap_err();
        assert_eq!(err.exit_code(), 4);
        assert!(err.to_string().contains("result.json"));
    }
}

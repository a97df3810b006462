//! [`RecordedPath`]: one entry of a database of recorded paths, as `compress` takes it.

/// One entry of a path database, in input order.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordedPath {
    /// Where it came from: `"line 12"` of a JSON-lines file, `"mode 3"` of an MCAP file.
    pub source: String,
    /// The 1-based line of a JSON-lines file (`None` for MCAP input).
    pub line: Option<usize>,
    /// Its state coordinates, or why the entry is not a path record.
    pub states: std::result::Result<Vec<Vec<f64>>, String>,
}

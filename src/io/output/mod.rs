//! Result files: the result JSON, MCAP export and import, and databases of recorded
//! paths (JSON lines or an MCAP file's modes).

mod json;
pub mod mcap;
mod path_database;

pub use json::{load_json, parse_json};
pub use path_database::read_path_database;

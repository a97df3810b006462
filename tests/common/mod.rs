//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `worlds/*.toml`, sorted.
pub fn world_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("worlds"))
        .expect("worlds/ exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// A file or folder of the third-party data in ../shared/data, or `None` (with a message)
/// when it is missing outside CI; with `CI=true` a missing file fails the test.
pub fn shared(relative: &str) -> Option<PathBuf> {
    let path = root().join("../shared/data").join(relative);
    if path.exists() {
        return Some(path);
    }
    if std::env::var("CI").as_deref() == Ok("true") {
        panic!(
            "{} is missing, and CI=true: the shared data must be there",
            path.display()
        );
    }
    eprintln!(
        "SKIPPED: {} is missing (set CI=true to make this fail)",
        path.display()
    );
    None
}

//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod arm;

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

/// A scratch directory for generated files, unique to this test process.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pathmodes-rigid-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("create a scratch directory");
    dir
}

/// The corners of the cube [-1, 1]³, in the order x fastest, then y, then z.
pub const CUBE: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [-1.0, 1.0, 1.0],
    [1.0, 1.0, 1.0],
];
/// Its twelve triangles (indices into [`CUBE`]).
pub const CUBE_FACES: [[usize; 3]; 12] = [
    [0, 2, 1],
    [1, 2, 3],
    [4, 5, 6],
    [5, 7, 6],
    [0, 1, 4],
    [1, 5, 4],
    [2, 6, 3],
    [3, 6, 7],
    [0, 4, 2],
    [2, 4, 6],
    [1, 3, 5],
    [3, 7, 5],
];

/// A Python interpreter that can import every module in `modules`, for the tests that
/// check our output with independent Python readers. It is `$PATHMODES_PYTHON`, or else
/// the virtual environment `target/py` that `.ci/python-env` makes. `None` (with a message)
/// when there is none outside CI; with `CI=true` a missing interpreter or module fails the
/// test.
pub fn python_with(modules: &[&str]) -> Option<PathBuf> {
    let python = std::env::var_os("PATHMODES_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/py/bin/python"));
    let imports = format!("import {}", modules.join(", "));
    let ok = std::process::Command::new(&python)
        .args(["-c", &imports])
        .output()
        .is_ok_and(|o| o.status.success());
    if ok {
        return Some(python);
    }
    let why = format!(
        "{} cannot `{imports}` (run .ci/python-env, or set PATHMODES_PYTHON)",
        python.display()
    );
    if std::env::var("CI").as_deref() == Ok("true") {
        panic!("{why}, and CI=true: the interoperability tests must run");
    }
    eprintln!("SKIPPED: {why}");
    None
}

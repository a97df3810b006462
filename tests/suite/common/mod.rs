//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod arm;
pub mod box_world;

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

/// A file or folder of the third-party data in the repository: `robots/...` (the Panda
/// and the UR5) or `mbm/...` (the MotionBenchMaker problems, in `benches/mbm`). A missing
/// one fails the test, naming it: the data is part of every clone (see NOTICE.md).
pub fn data(relative: &str) -> PathBuf {
    let path = match relative.strip_prefix("mbm") {
        Some(rest) => root()
            .join("benches/mbm")
            .join(rest.trim_start_matches('/')),
        None => root().join(relative),
    };
    assert!(
        path.exists(),
        "{} is missing: the repository's third-party data (NOTICE.md) must be there",
        path.display()
    );
    path
}

/// A scratch directory for generated files, unique to this test process: in Cargo's
/// temporary folder for integration tests (inside `target/`, so that test runs do not
/// fill the system's temporary folder and `cargo clean` removes them).
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("pathmodes-{}-{name}", std::process::id()));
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
/// check our output with independent Python readers. It is `$PATHMODES_PYTHON` when set;
/// otherwise the virtual environment `target/py`, which the first test that asks for it
/// makes or updates by running `.ci/python-env` (once per process, and under a file lock
/// so that test binaries run side by side do not install at the same time). A missing
/// interpreter or module fails the test, naming what is missing.
pub fn python_with(modules: &[&str]) -> PathBuf {
    let python = match std::env::var_os("PATHMODES_PYTHON") {
        Some(p) => PathBuf::from(p),
        None => provisioned_python().clone(),
    };
    let imports = format!("import {}", modules.join(", "));
    let o = std::process::Command::new(&python)
        .args(["-c", &imports])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", python.display()));
    assert!(
        o.status.success(),
        "{} cannot `{imports}` (add the package to .ci/requirements.txt, or point \
         PATHMODES_PYTHON at an interpreter that has it):\n{}",
        python.display(),
        String::from_utf8_lossy(&o.stderr)
    );
    python
}

/// `target/py/bin/python`, after `.ci/python-env` has made it current (see [`python_with`]).
fn provisioned_python() -> &'static PathBuf {
    static PYTHON: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    PYTHON.get_or_init(|| {
        let target = root().join("target");
        std::fs::create_dir_all(&target).expect("create target/");
        // Another test binary may be installing: wait for it, then find it done.
        let lock = std::fs::File::create(target.join(".python-env.lock"))
            .expect("create target/.python-env.lock");
        lock.lock().expect("lock target/.python-env.lock");
        let script = root().join(".ci/python-env");
        let o = std::process::Command::new(&script)
            .output()
            .unwrap_or_else(|e| panic!("cannot run {}: {e}", script.display()));
        assert!(
            o.status.success(),
            "{} failed (it needs python3 with venv and pip, and the network to reach PyPI):\n{}{}",
            script.display(),
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        );
        root().join("target/py/bin/python")
    })
}

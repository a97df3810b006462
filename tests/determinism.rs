//! The same seed gives the same modes, whatever the number of threads.

mod common;

use std::process::Command;

fn modes_json(threads: &str, file: &str, out: &std::path::Path) -> serde_json::Value {
    let status = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(["run", file, "--seed", "3", "--json"])
        .arg(out)
        .env("RAYON_NUM_THREADS", threads)
        .current_dir(common::root())
        .output()
        .expect("pathmodes runs");
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap();
    v["modes"].clone()
}

#[test]
fn same_seed_same_modes_at_one_and_two_threads() {
    let dir = std::env::temp_dir().join(format!("pathmodes-det-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for file in [
        "worlds/torus.toml",
        "worlds/plane-maze.toml",
        "worlds/se2-three-windows.toml",
    ] {
        let one = modes_json("1", file, &dir.join("one.json"));
        let two = modes_json("2", file, &dir.join("two.json"));
        assert!(
            one.as_array().is_some_and(|m| !m.is_empty()),
            "{file}: no modes"
        );
        assert_eq!(one, two, "{file}: modes differ between 1 and 2 threads");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

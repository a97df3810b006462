//! The same seed gives the same modes, whatever the number of threads.

use crate::common;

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
    let dir = common::scratch("determinism");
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

/// The modes of a run inside a rayon pool of `threads` threads (in-process).
fn modes_in_pool(file: &str, threads: usize) -> Vec<(u64, Vec<Vec<f64>>)> {
    use pathmodes::io::load_problem;
    use pathmodes::pipeline::RunOptions;
    let mut problem = load_problem(&common::root().join(file)).unwrap().problem;
    problem.params_mut().seed = 5;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let e = problem.run(&RunOptions::default()).unwrap();
        assert_eq!(e.termination, pathmodes::Termination::Converged, "{file}");
        e.modes
            .iter()
            .map(|m| (m.cost.to_bits(), m.states.clone()))
            .collect()
    })
}

#[test]
fn same_modes_bit_for_bit_in_pools_of_one_and_two_threads() {
    for file in [
        "worlds/sphere.toml",
        "worlds/klein.toml",
        "worlds/se2-narrow-window.toml",
    ] {
        let one = modes_in_pool(file, 1);
        assert!(!one.is_empty(), "{file}: no modes");
        assert_eq!(one, modes_in_pool(file, 2), "{file}: 1 vs 2 threads");
    }
}

//! A result records the parameters it ran with: `scene.params` is what ran (seed, time
//! limit, cost ratio given on the command line), not the problem file's `[planner]`
//! table, in the JSON and in the MCAP file, so that a result can be reproduced from its
//! own record.

use crate::common;

use pathmodes::ModeSet;
use std::process::Command;

#[test]
fn json_and_mcap_record_the_parameters_that_ran() {
    let dir = common::scratch("run-params");
    let (json, mcap) = (dir.join("out.json"), dir.join("out.mcap"));
    let output = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(["run", "worlds/plane-two-discs.toml", "--seed", "7"])
        .args(["--time-limit", "20", "--max-cost-ratio", "1.5", "--json"])
        .arg(&json)
        .arg("--mcap")
        .arg(&mcap)
        .current_dir(common::root())
        .output()
        .expect("pathmodes runs");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let from_json: ModeSet =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("JSON written"))
            .expect("JSON parses");
    let from_mcap = pathmodes::io::mcap::read_mcap(&mcap)
        .expect("MCAP reads")
        .set;
    for (what, set) in [("JSON", &from_json), ("MCAP", &from_mcap)] {
        let scene = set
            .scene
            .as_ref()
            .unwrap_or_else(|| panic!("{what}: no scene"));
        assert_eq!(set.seed, 7, "{what}");
        assert_eq!(scene.params.seed, 7, "{what}: scene.params.seed");
        assert_eq!(scene.params.time_limit, Some(20.0), "{what}: time_limit");
        assert_eq!(
            scene.params.max_cost_ratio,
            Some(1.5),
            "{what}: max_cost_ratio"
        );
        // What the command line did not override is the file's.
        assert_eq!(
            scene.params.max_failures,
            Some(1000),
            "{what}: max_failures"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_library_pipeline_records_the_parameters_that_ran() {
    let loaded = pathmodes::io::load_problem(&common::root().join("worlds/plane-one-disc.toml"))
        .expect("world loads");
    let mut params = loaded.problem.params().clone();
    params.seed = 11;
    params.time_limit = Some(25.0);
    let set = loaded
        .problem
        .run(&pathmodes::RunOptions {
            params: Some(params.clone()),
            scene: Some(loaded.scene.clone()),
            ..Default::default()
        })
        .expect("runs");
    assert_eq!(set.seed, 11);
    // What ran, with ε and ε_E resolved on the plane: 2 % of its diagonal, 0.1 % of a
    // mode's cost; the roadmap's parameters the plane's (the paper's) where the file
    // sets none.
    let resolved = pathmodes::PlannerParams {
        delta_fraction: Some(0.1),
        interface: Some(pathmodes::problem::InterfaceRule::Vertices),
        samples_per_iteration: Some(1),
        epsilon: Some(0.02 * 10f64.hypot(10.0)),
        epsilon_e_fraction: Some(1e-3),
        ..params
    };
    assert_eq!(set.scene.expect("a scene").params, resolved);
    // The problem itself keeps its parameters.
    assert_eq!(loaded.problem.params().seed, 1);
}

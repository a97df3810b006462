//! An independent reader opens our MCAP files: the Python `mcap` package reads every
//! channel, decodes every message as JSON (each validated against its channel's JSON
//! schema by `jsonschema`), and what it finds matches the JSON result.

mod common;

use pathmodes::ModeSet;
use pathmodes::io::mcap::write_mcap;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// The summary `tests/python/read_mcap.py` prints for `file`, or `None` when Python with
/// `mcap` and `jsonschema` is not available (outside CI).
fn read_with_python(file: &Path) -> Option<Value> {
    let python = common::python_with(&["mcap", "jsonschema"])?;
    let o = Command::new(python)
        .arg(common::root().join("tests/python/read_mcap.py"))
        .arg(file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    Some(serde_json::from_slice(&o.stdout).unwrap())
}

fn run(world: &str, json: &Path, mcap: &Path) -> ModeSet {
    let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .current_dir(common::root())
        .args(["run", world, "--json"])
        .arg(json)
        .arg("--mcap")
        .arg(mcap)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap()
}

fn assert_states_equal(python: &Value, expected: &[Vec<f64>]) {
    let got: Vec<Vec<f64>> = serde_json::from_value(python.clone()).unwrap();
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(expected) {
        assert_eq!(g.len(), e.len());
        for (a, b) in g.iter().zip(e) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        }
    }
}

/// The channels, schemas, metadata and mode states of `summary` against `set`.
fn assert_matches(summary: &Value, set: &ModeSet) {
    let n = set.modes.len();
    assert_eq!(summary["chunk_compression"], serde_json::json!(["zstd"]));
    assert!(summary["chunk_indexes"].as_u64().unwrap() >= 1, "indexed");
    let topics = &summary["topics"];
    for (topic, schema, count) in [
        ("/pathmodes/problem", "pathmodes.Problem", 1),
        ("/pathmodes/modes", "pathmodes.Mode", n),
        ("/pathmodes/scene", "foxglove.SceneUpdate", 1),
    ] {
        assert_eq!(topics[topic]["count"], count, "{topic}");
        assert_eq!(topics[topic]["schema"], schema, "{topic}");
        assert_eq!(topics[topic]["encoding"], "json", "{topic}");
        assert_eq!(summary["schemas"][schema]["encoding"], "jsonschema");
        assert_eq!(summary["schemas"][schema]["title"], schema);
    }
    let meta = &summary["metadata"]["pathmodes"];
    assert_eq!(meta["seed"], set.seed.to_string());
    assert_eq!(meta["version"], env!("CARGO_PKG_VERSION"));
    let problem = &summary["problem"];
    assert_eq!(problem["problem"], set.problem.as_str());
    assert_eq!(problem["seed"], set.seed);
    assert_eq!(problem["mode_count"], n);
    assert_eq!(
        problem["scene"],
        serde_json::to_value(&set.scene).unwrap(),
        "the problem message carries the scene and its parameters"
    );
    let modes = summary["modes"].as_array().unwrap();
    assert_eq!(modes.len(), n);
    for (k, (m, expected)) in modes.iter().zip(&set.modes).enumerate() {
        assert_eq!(m["id"], k);
        assert_eq!(m["cost"].as_f64().unwrap(), expected.cost);
        assert_states_equal(&m["states"], &expected.states);
    }
    let entities: Vec<&str> = summary["scene_entities"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e.as_str().unwrap())
        .collect();
    for k in 0..n {
        assert!(
            entities.contains(&format!("mode_{k}").as_str()),
            "{entities:?}"
        );
    }
    assert!(
        entities.contains(&"start") && entities.contains(&"goal"),
        "{entities:?}"
    );
}

#[test]
fn python_reads_the_plane_run_and_finds_what_the_json_says() {
    let dir = common::scratch("mcap-python-plane");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let set = run("worlds/plane-two-discs.toml", &json, &mcap);
    let Some(summary) = read_with_python(&mcap) else {
        return;
    };
    assert_matches(&summary, &set);
    let entities = summary["scene_entities"].as_array().unwrap();
    for disc in ["circle_0", "circle_1"] {
        assert!(entities.iter().any(|e| e == disc), "{entities:?}");
    }
    assert_eq!(summary["message_count"], set.modes.len() + 2);
}

#[test]
fn python_reads_a_rigid_body_run_with_its_obstacles() {
    let dir = common::scratch("mcap-python-se2");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let set = run("worlds/se2-narrow-window.toml", &json, &mcap);
    let Some(summary) = read_with_python(&mcap) else {
        return;
    };
    assert_matches(&summary, &set);
    let shapes = set.scene.as_ref().unwrap().shapes.len();
    assert!(shapes > 0);
    let drawn = summary["scene_entities"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| e.as_str().unwrap().starts_with("shape_"))
        .count();
    assert_eq!(drawn, shapes, "every obstacle is drawn");
}

#[test]
fn python_reads_the_joint_trajectories_of_an_arm_result() {
    // An arm result as the arm estimator writes it: joint names and joint-space states.
    let names = ["j1", "j2", "j3"].map(String::from).to_vec();
    let mode = |offset: f64, n: usize| pathmodes::modes::ModeRecord {
        cost: 1.0 + offset,
        converged: true,
        iterations: 12,
        states: (0..n)
            .map(|i| {
                let t = i as f64 / (n - 1) as f64;
                vec![t, offset * (std::f64::consts::PI * t).sin(), -t]
            })
            .collect(),
        points: (0..n).map(|i| [i as f64, offset, 0.0]).collect(),
        class: Some(format!("class {offset}")),
    };
    let set = ModeSet {
        problem: "arm".into(),
        space: "arm".into(),
        seed: 5,
        termination: pathmodes::Termination::Converged,
        converged: true,
        time_s: 0.5,
        roadmap: Default::default(),
        iterations: 100,
        modes: vec![mode(0.0, 11), mode(0.5, 17)],
        scene: None,
        joint_names: Some(names.clone()),
        first_path_s: Some(0.01),
        classes: None,
    };
    let dir = common::scratch("mcap-python-arm");
    let file = dir.join("arm.mcap");
    write_mcap(&set, &file).unwrap();
    let Some(summary) = read_with_python(&file) else {
        return;
    };
    let joint_states = &summary["joint_states"];
    for (k, mode) in set.modes.iter().enumerate() {
        let topic = format!("/pathmodes/mode_{k}/joint_states");
        assert_eq!(summary["topics"][&topic]["count"], mode.states.len());
        assert_eq!(summary["topics"][&topic]["schema"], "pathmodes.JointState");
        let j = &joint_states[&topic];
        assert_eq!(j["name"], serde_json::json!(names));
        assert_states_equal(&j["positions"], &mode.states);
        let times: Vec<u64> = serde_json::from_value(j["times"].clone()).unwrap();
        assert_eq!(times[0], 0);
        assert!(times.windows(2).all(|w| w[0] < w[1]), "{times:?}");
    }
    // The first mode moves 1 rad in j1 and j3 each: √2 s along the path.
    let last = joint_states["/pathmodes/mode_0/joint_states"]["times"][10]
        .as_f64()
        .unwrap();
    assert!((last * 1e-9 - 2f64.sqrt()).abs() < 1e-6, "{last}");
    assert_eq!(summary["problem"]["joint_names"], serde_json::json!(names));
}

#[test]
fn python_reads_a_surface_run_with_the_surface_and_its_hole() {
    let dir = common::scratch("mcap-python-torus");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let set = run("worlds/torus.toml", &json, &mcap);
    let Some(summary) = read_with_python(&mcap) else {
        return;
    };
    assert_matches(&summary, &set);
    let entities = summary["scene_entities"].as_array().unwrap();
    for id in ["surface", "ball_0"] {
        assert!(entities.iter().any(|e| e == id), "{id}: {entities:?}");
    }
}

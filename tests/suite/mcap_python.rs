//! An independent reader opens our MCAP files: the Python `mcap` package reads every
//! channel, decodes every message as JSON (each validated against its channel's JSON
//! schema by `jsonschema`), and what it finds matches the JSON result.

use crate::common;

use pathmodes::ModeSet;
use pathmodes::io::mcap::write_mcap;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// The summary `tests/python/read_mcap.py` prints for `file` (Python with `mcap` and
/// `jsonschema`, see `common::python_with`).
fn read_with_python(file: &Path) -> Value {
    let python = common::python_with(&["mcap", "jsonschema"]);
    let o = Command::new(python)
        .arg(common::root().join("tests/python/read_mcap.py"))
        .arg(file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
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
    let summary = read_with_python(&mcap);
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
    let summary = read_with_python(&mcap);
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
        keypoints: None,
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
        collision: None,
    };
    let dir = common::scratch("mcap-python-arm");
    let file = dir.join("arm.mcap");
    write_mcap(&set, &file).unwrap();
    let summary = read_with_python(&file);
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
    let summary = read_with_python(&mcap);
    assert_matches(&summary, &set);
    let entities = summary["scene_entities"].as_array().unwrap();
    for id in ["surface", "ball_0"] {
        assert!(entities.iter().any(|e| e == id), "{id}: {entities:?}");
    }
}

/// The summary `tests/python/read_mcap_ros2.py` prints for a `ros2`-profile file: what
/// `mcap-ros2-support` decodes from the embedded schemas alone, and what `rosbags` reads.
fn read_ros2_with_python(file: &Path) -> Value {
    let python = common::python_with(&["mcap", "mcap_ros2", "rosbags"]);
    let o = Command::new(python)
        .arg(common::root().join("tests/python/read_mcap_ros2.py"))
        .arg(file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// `pathmodes ARGS --json J --mcap M --mcap-profile ros2`: the result.
fn run_ros2(args: &[&str], json: &Path, mcap: &Path) -> ModeSet {
    let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .current_dir(common::root())
        .args(args)
        .arg("--json")
        .arg(json)
        .arg("--mcap")
        .arg(mcap)
        .args(["--mcap-profile", "ros2"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap()
}

/// Every channel is CDR with a `ros2msg` schema; one marker array; per mode the topics of
/// its kind, each read by rosbags too.
fn assert_ros2_channels(summary: &Value, set: &ModeSet, per_mode: &[(&str, &str)]) {
    let m = &summary["mcap"];
    assert_eq!(m["profile"], "ros2");
    assert_eq!(m["metadata"]["pathmodes"]["seed"], set.seed.to_string());
    let topics = m["topics"].as_object().unwrap();
    assert_eq!(
        topics.len(),
        1 + per_mode.len() * set.modes.len(),
        "{topics:?}"
    );
    for t in topics.values() {
        assert_eq!(t["encoding"], "cdr");
        assert_eq!(t["schema_encoding"], "ros2msg");
        assert_eq!(t["count"], 1);
    }
    assert_eq!(
        topics["/pathmodes/markers"]["schema"],
        "visualization_msgs/msg/MarkerArray"
    );
    for k in 0..set.modes.len() {
        for (suffix, schema) in per_mode {
            let topic = format!("/pathmodes/mode_{k}/{suffix}");
            assert_eq!(topics[&topic]["schema"], *schema, "{topic}");
        }
    }
    // rosbags reads every message of every topic.
    let counts = summary["rosbags"]["counts"].as_object().unwrap();
    assert_eq!(counts.len(), topics.len());
    assert!(counts.values().all(|c| c == 1), "{counts:?}");
    // Markers: one line strip per mode, in frame world, with the mode's points.
    let markers = m["markers"].as_array().unwrap();
    assert!(markers.iter().all(|x| x["frame_id"] == "world"));
    for (k, mode) in set.modes.iter().enumerate() {
        let strip: Vec<&Value> = markers
            .iter()
            .filter(|x| x["ns"] == format!("mode_{k}"))
            .collect();
        assert_eq!(strip.len(), 1, "mode {k}");
        assert_eq!(strip[0]["type"], 4, "LINE_STRIP");
        assert_eq!(strip[0]["points"], mode.points.len());
    }
    for id in ["start", "goal"] {
        assert!(
            markers
                .iter()
                .any(|x| x["ns"] == id && x["type"] == 9 && x["text"] == id)
        );
    }
}

/// The path poses of every mode against its states and points: the position is the
/// state's 3-D point, the orientation the body's (`orientation` of the state).
fn assert_paths(summary: &Value, set: &ModeSet, orientation: impl Fn(&[f64]) -> [f64; 4]) {
    for (k, mode) in set.modes.iter().enumerate() {
        let topic = format!("/pathmodes/mode_{k}/path");
        let path = &summary["mcap"]["paths"][&topic];
        assert_eq!(path["frame_id"], "world");
        assert_eq!(path["pose_frames"], serde_json::json!(["world"]));
        let poses: Vec<Vec<f64>> = serde_json::from_value(path["poses"].clone()).unwrap();
        assert_eq!(poses.len(), mode.states.len());
        for ((p, state), point) in poses.iter().zip(&mode.states).zip(&mode.points) {
            assert_eq!(
                &p[..3],
                point,
                "{topic}: positions are the 3-D points, exactly"
            );
            let q = orientation(state);
            for (a, b) in p[3..].iter().zip(q) {
                assert!((a - b).abs() < 1e-12, "{topic}: {p:?} vs {state:?}");
            }
        }
        let theirs = &summary["rosbags"]["positions"][&topic];
        assert_eq!(
            theirs, &path["poses"],
            "{topic}: rosbags reads the same poses"
        );
    }
}

#[test]
fn ros2_profile_plane_paths_decode_to_the_states() {
    let dir = common::scratch("ros2-plane");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let set = run_ros2(&["run", "worlds/plane-two-discs.toml"], &json, &mcap);
    let summary = read_ros2_with_python(&mcap);
    assert_ros2_channels(&summary, &set, &[("path", "nav_msgs/msg/Path")]);
    assert_paths(&summary, &set, |_| [0.0, 0.0, 0.0, 1.0]);
    for mode in &set.modes {
        for (s, p) in mode.states.iter().zip(&mode.points) {
            assert_eq!(&s[..], &p[..2], "plane: the point is the state");
        }
    }
    // The two discs are drawn (as flat cylinders).
    let markers = summary["mcap"]["markers"].as_array().unwrap();
    for disc in ["circle_0", "circle_1"] {
        assert!(
            markers.iter().any(|m| m["ns"] == disc && m["type"] == 3),
            "{disc}"
        );
    }
}

#[test]
fn ros2_profile_se2_paths_carry_the_heading() {
    let dir = common::scratch("ros2-se2");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let set = run_ros2(&["run", "worlds/se2-narrow-window.toml"], &json, &mcap);
    let summary = read_ros2_with_python(&mcap);
    assert_ros2_channels(&summary, &set, &[("path", "nav_msgs/msg/Path")]);
    assert_paths(&summary, &set, |s| {
        [0.0, 0.0, (0.5 * s[2]).sin(), (0.5 * s[2]).cos()]
    });
    for mode in &set.modes {
        for (s, p) in mode.states.iter().zip(&mode.points) {
            assert_eq!(&s[..2], &p[..2], "se2: x and y are the state's");
        }
    }
}

#[test]
fn ros2_profile_se3_paths_carry_the_quaternion() {
    let dir = common::scratch("ros2-se3");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let set = run_ros2(&["run", "worlds/se3-bug-trap.toml"], &json, &mcap);
    let summary = read_ros2_with_python(&mcap);
    assert_ros2_channels(&summary, &set, &[("path", "nav_msgs/msg/Path")]);
    assert_paths(&summary, &set, |s| [s[3], s[4], s[5], s[6]]);
    for mode in &set.modes {
        for (s, p) in mode.states.iter().zip(&mode.points) {
            assert_eq!(&s[..3], &p[..], "se3: the position is the state's");
        }
    }
}

#[test]
fn ros2_profile_surface_paths_are_the_embedding() {
    let dir = common::scratch("ros2-torus");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let set = run_ros2(&["run", "worlds/torus.toml"], &json, &mcap);
    let summary = read_ros2_with_python(&mcap);
    assert_ros2_channels(&summary, &set, &[("path", "nav_msgs/msg/Path")]);
    assert_paths(&summary, &set, |_| [0.0, 0.0, 0.0, 1.0]);
    let markers = summary["mcap"]["markers"].as_array().unwrap();
    assert!(
        markers
            .iter()
            .any(|m| m["ns"] == "surface" && m["type"] == 5)
    );
}

#[test]
fn ros2_profile_panda_trajectories_decode_to_the_states() {
    let dir = common::scratch("ros2-panda");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let urdf = common::data("robots/panda/panda.urdf");
    let srdf = common::data("robots/panda/panda.srdf");
    let scene = common::data("mbm/panda/table_pick_panda/scene0001.yaml");
    let request = common::data("mbm/panda/table_pick_panda/request0001.yaml");
    let args = [
        "run",
        "--urdf",
        urdf.to_str().unwrap(),
        "--srdf",
        srdf.to_str().unwrap(),
        "--scene",
        scene.to_str().unwrap(),
        "--request",
        request.to_str().unwrap(),
        "--time-limit",
        "3",
    ];
    let set = run_ros2(&args, &json, &mcap);
    assert!(!set.modes.is_empty(), "no path found");
    let names = set.joint_names.clone().unwrap();
    assert_eq!(names.len(), 7);
    let summary = read_ros2_with_python(&mcap);
    assert_ros2_channels(
        &summary,
        &set,
        &[
            ("trajectory", "trajectory_msgs/msg/JointTrajectory"),
            ("display", "moveit_msgs/msg/DisplayTrajectory"),
        ],
    );
    let m = &summary["mcap"];
    for (k, mode) in set.modes.iter().enumerate() {
        let topic = format!("/pathmodes/mode_{k}/trajectory");
        let t = &m["trajectories"][&topic];
        assert_eq!(t["joint_names"], serde_json::json!(names));
        assert_eq!(t["empty"], true, "positions only");
        let positions: Vec<Vec<f64>> = serde_json::from_value(t["positions"].clone()).unwrap();
        assert_eq!(positions, mode.states, "{topic}: exactly the states");
        assert_eq!(summary["rosbags"]["positions"][&topic], t["positions"]);
        // time_from_start: joint-space distance from the start at 1 rad/s.
        let times: Vec<f64> = serde_json::from_value(t["times"].clone()).unwrap();
        let mut travelled = 0.0;
        for (i, time) in times.iter().enumerate() {
            if i > 0 {
                let (a, b) = (&mode.states[i - 1], &mode.states[i]);
                travelled += a
                    .iter()
                    .zip(b)
                    .map(|(x, y)| (x - y).powi(2))
                    .sum::<f64>()
                    .sqrt();
            }
            assert!(
                (time - travelled).abs() < 2e-9,
                "{topic} point {i}: {time} vs {travelled}"
            );
        }
        assert!(times.windows(2).all(|w| w[0] <= w[1]));
        let d = &m["displays"][&format!("/pathmodes/mode_{k}/display")];
        assert_eq!(d["trajectories"].as_array().unwrap().len(), 1);
        assert_eq!(
            d["trajectories"][0], *t,
            "the display holds the same trajectory"
        );
        assert_eq!(d["start_names"], serde_json::json!(names));
        assert_eq!(d["start_positions"], serde_json::json!(mode.states[0]));
        assert_eq!(d["is_diff"], false);
    }
    // The table of the scene is drawn: some cube in the markers.
    let markers = m["markers"].as_array().unwrap();
    assert!(markers.iter().any(|x| x["type"] == 1), "no obstacle drawn");
}

#[test]
fn export_and_compress_take_the_ros2_profile_and_the_default_stays_byte_identical() {
    let dir = common::scratch("ros2-export");
    let (json, mcap) = (dir.join("r.json"), dir.join("r.mcap"));
    let set = run("worlds/plane-two-discs.toml", &json, &mcap);
    let export = |profile: Option<&str>, out: &Path| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_pathmodes"));
        c.current_dir(common::root())
            .arg("export")
            .arg(&json)
            .arg("--mcap")
            .arg(out);
        if let Some(p) = profile {
            c.args(["--mcap-profile", p]);
        }
        let o = c.output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(out).unwrap()
    };
    // The default profile, named or not, is what `run --mcap` wrote before the flag.
    let default = export(None, &dir.join("d.mcap"));
    assert_eq!(default, std::fs::read(&mcap).unwrap());
    assert_eq!(export(Some("default"), &dir.join("d2.mcap")), default);
    assert_eq!(
        default,
        pathmodes::io::mcap::to_mcap_bytes(&set).unwrap(),
        "the library's default bytes"
    );
    let ros2 = dir.join("e.mcap");
    export(Some("ros2"), &ros2);
    let summary = read_ros2_with_python(&ros2);
    assert_ros2_channels(&summary, &set, &[("path", "nav_msgs/msg/Path")]);
    assert_paths(&summary, &set, |_| [0.0, 0.0, 0.0, 1.0]);
    // compress writes its modes in the ros2 profile too.
    let db = dir.join("db.jsonl");
    let lines: Vec<String> = set
        .modes
        .iter()
        .map(|m| serde_json::json!({"states": m.states}).to_string())
        .collect();
    std::fs::write(&db, lines.join("\n")).unwrap();
    let out = dir.join("c.mcap");
    let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .current_dir(common::root())
        .arg("compress")
        .arg(&db)
        .args(["--problem", "worlds/plane-two-discs.toml", "--mcap"])
        .arg(&out)
        .args(["--mcap-profile", "ros2"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let c = read_ros2_with_python(&out);
    assert_eq!(c["mcap"]["profile"], "ros2");
    assert!(!c["mcap"]["paths"].as_object().unwrap().is_empty());
}

//! Arm problems: problem files with `[space] kind = "arm"`, `pathmodes run --urdf` on
//! MoveIt files (a MotionBenchMaker problem from benches/mbm, and the project's arm6
//! with its finger held), and bad inputs that give clear errors with exit code 3.

use crate::common;

use pathmodes::io::{AnyProblem, parse_problem};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn pathmodes(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(args)
        .current_dir(common::root())
        .output()
        .expect("pathmodes runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// An arm6 problem file in the worlds folder's place (paths relative to `worlds/`).
fn arm6_file(extra_robot: &str, obstacles: &str, start: &str, goal: &str) -> String {
    format!(
        r#"
name = "arm6-test"
[space]
kind = "arm"
[robot]
urdf = "../robots/arm6/arm6.urdf"
srdf = "../robots/arm6/arm6.srdf"
group = "arm"
{extra_robot}
{obstacles}
[query]
start = {start}
goal = {goal}
"#
    )
}

fn parse(text: &str) -> pathmodes::Result<pathmodes::io::LoadedProblem> {
    parse_problem(text, &common::root().join("worlds/inline.toml"))
}

const UP: &str = "[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]";
const BENT: &str = "[1.0, 0.8, 0.6, 0.0, 0.5, 0.0]";

#[test]
fn an_arm_problem_file_names_its_group_and_holds_the_other_joints() {
    let loaded = parse(&arm6_file("hold = { finger_joint = 0.03 }", "", UP, BENT))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(loaded.problem.kind(), "arm");
    let names = loaded.problem.joint_names().unwrap();
    assert_eq!(
        names,
        [
            "waist",
            "shoulder",
            "elbow",
            "wrist_roll",
            "wrist_pitch",
            "tool_roll"
        ]
    );
    let AnyProblem::Arm(p) = &loaded.problem else {
        panic!("an arm problem")
    };
    use pathmodes::prelude::*;
    assert_eq!(p.space.dimension(), 6);
    // Upright, the tool is straight above the base: 0.2 + 0.1 + 0.4 + 0.35 + 0.12 + 0.03.
    let tip = p.space.embed(&p.start);
    assert!(tip[0].abs() < 1e-9 && tip[1].abs() < 1e-9, "{tip:?}");
    assert!((tip[2] - 1.2).abs() < 1e-9, "{tip:?}");
    assert_eq!(loaded.scene.robot.hold.get("finger_joint"), Some(&0.03));
}

#[test]
fn bad_arm_problem_files_say_what_is_wrong() {
    let cases = [
        (
            arm6_file("", "", "[0.0, 0.0]", BENT),
            "query.start: expected 6",
        ),
        (
            arm6_file("group = \"legs\"", "", UP, BENT).replace("group = \"arm\"\n", ""),
            "no planning group \"legs\"",
        ),
        (
            arm6_file("hold = { elbow = 0.1 }", "", UP, BENT),
            "robot.hold.elbow",
        ),
        (
            arm6_file("hold = { finger_joint = 0.5 }", "", UP, BENT),
            "limits",
        ),
        (
            arm6_file("model = \"voxels\"", "", UP, BENT),
            "unknown collision model",
        ),
        (
            arm6_file(
                "",
                "[[obstacles]]\ntype = \"sphere\"\nname = \"ball\"\nradius = 0.1\npose = { xyz = [0.0, 0.0, 1.0] }",
                UP,
                BENT,
            ),
            "ball",
        ),
        (
            arm6_file("", "", "[0.0, 0.0, 9.0, 0.0, 0.0, 0.0]", BENT),
            "start joint \"elbow\" at 9 is outside its limits",
        ),
        (
            arm6_file("", "", UP, BENT).replace("kind = \"arm\"", "kind = \"se3\""),
            "robot.urdf is for an arm",
        ),
    ];
    for (text, expected) in cases {
        let e = parse(&text)
            .err()
            .unwrap_or_else(|| panic!("accepted:\n{text}"));
        assert!(
            e.to_string().contains(expected),
            "expected {expected:?} in: {e}"
        );
        assert_eq!(e.exit_code(), 3, "{e}");
    }
}

fn mbm(relative: &str) -> PathBuf {
    common::data(relative)
}

#[test]
fn run_urdf_solves_a_motionbenchmaker_problem() {
    let (urdf, srdf, scene, request) = (
        mbm("robots/panda/panda.urdf"),
        mbm("robots/panda/panda.srdf"),
        mbm("mbm/panda/table_pick_panda/scene0001.yaml"),
        mbm("mbm/panda/table_pick_panda/request0001.yaml"),
    );
    let out = common::scratch("arm").join("panda.json");
    let o = pathmodes(&[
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
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["space"], "arm");
    let names: Vec<&str> = v["joint_names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    assert_eq!(names.len(), 7);
    assert!(
        names.iter().all(|n| n.starts_with("panda_joint")),
        "{names:?}"
    );
    let modes = v["modes"].as_array().unwrap();
    assert!(!modes.is_empty(), "no path found");
    // The request's start and goal, and the end effector's positions along the path.
    let text = std::fs::read_to_string(&request).unwrap();
    let req = pathmodes::io::parse_moveit_request(&text, &request).unwrap();
    for m in modes {
        let states = m["states"].as_array().unwrap();
        let points = m["points"].as_array().unwrap();
        assert_eq!(states.len(), points.len());
        let first: Vec<f64> = serde_json::from_value(states[0].clone()).unwrap();
        let last: Vec<f64> = serde_json::from_value(states[states.len() - 1].clone()).unwrap();
        for (i, name) in names.iter().enumerate() {
            assert!((first[i] - req.start_position(name).unwrap()).abs() < 1e-9);
            assert!((last[i] - req.goal_position(name).unwrap()).abs() < 1e-9);
        }
        // Points are positions of the group's last link, within the Panda's reach.
        for p in points {
            let p: [f64; 3] = serde_json::from_value(p.clone()).unwrap();
            assert!(p.iter().map(|x| x * x).sum::<f64>().sqrt() < 1.5, "{p:?}");
        }
    }
    assert!(v["first_path_s"].as_f64().is_some(), "{v}");
}

/// A scene with one box, and a request for arm6 with its finger at `finger`.
fn arm6_moveit(dir: &Path, finger: f64) -> (PathBuf, PathBuf) {
    // Upright, the finger (x from 0.01 + opening to 0.02 + opening, z from 1.2 to 1.25) slides
    // along +x towards the block, which starts at x = 0.04.
    let scene = dir.join("scene.yaml");
    std::fs::write(
        &scene,
        "world:\n  collision_objects:\n    - id: block\n      primitives: [{type: box, dimensions: [0.1, 0.1, 0.1]}]\n      primitive_poses: [{position: [0.09, 0, 1.2], orientation: [0, 0, 0, 1]}]\n",
    )
    .unwrap();
    let request = dir.join(format!("request-{finger}.yaml"));
    std::fs::write(
        &request,
        format!(
            "group_name: arm\nstart_state:\n  joint_state:\n    name: [waist, shoulder, elbow, wrist_roll, wrist_pitch, tool_roll, finger_joint]\n    position: [0, 0, 0, 0, 0, 0, {finger}]\ngoal_constraints:\n  - joint_constraints:\n      - {{joint_name: waist, position: 0}}\n      - {{joint_name: shoulder, position: 0.9}}\n      - {{joint_name: elbow, position: 0.9}}\n      - {{joint_name: wrist_roll, position: 0}}\n      - {{joint_name: wrist_pitch, position: 0.5}}\n      - {{joint_name: tool_roll, position: 0}}\n"
        ),
    )
    .unwrap();
    (scene, request)
}

#[test]
fn run_urdf_holds_joints_outside_the_group_at_the_request_values() {
    let dir = common::scratch("arm-finger");
    let urdf = common::root().join("robots/arm6/arm6.urdf");
    let srdf = common::root().join("robots/arm6/arm6.srdf");
    // Closed, the finger clears the block; open (0.04 m), it is inside it.
    for (finger, ok) in [(0.0, true), (0.04, false)] {
        let (scene, request) = arm6_moveit(&dir, finger);
        let o = pathmodes(&[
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
            "1",
        ]);
        if ok {
            assert!(o.status.success(), "finger {finger}: {}", stderr(&o));
        } else {
            assert_eq!(o.status.code(), Some(3), "finger {finger}: {}", stderr(&o));
            let e = stderr(&o);
            assert!(
                e.contains("start") && e.contains("finger") && e.contains("block"),
                "{e}"
            );
        }
    }
}

#[test]
fn run_urdf_rejects_bad_moveit_inputs_with_exit_code_3() {
    let dir = common::scratch("arm-bad");
    let urdf = common::root().join("robots/arm6/arm6.urdf");
    let (scene, request) = arm6_moveit(&dir, 0.0);
    let broken = dir.join("broken.yaml");
    std::fs::write(
        &broken,
        "group_name: arm\nstart_state:\n  joint_state: [1, 2\n",
    )
    .unwrap();
    let missing = dir.join("missing.yaml");
    std::fs::write(
        &missing,
        std::fs::read_to_string(&request)
            .unwrap()
            .replace("      - {joint_name: elbow, position: 0.9}\n", ""),
    )
    .unwrap();
    let s = |p: &Path| p.to_str().unwrap().to_string();
    let cases: [(Vec<String>, &str); 4] = [
        (vec![s(&urdf), s(&scene), s(&broken)], "broken.yaml: "),
        (vec![s(&urdf), s(&scene), s(&missing)], "\"elbow\""),
        (
            vec![
                s(&urdf),
                s(&scene),
                s(&request),
                "--group".into(),
                "legs".into(),
            ],
            "legs",
        ),
        (
            vec![s(&dir.join("scene.yaml")), s(&scene), s(&request)],
            "URDF",
        ),
    ];
    for (args, expected) in cases {
        let mut argv = vec![
            "run".to_string(),
            "--urdf".into(),
            args[0].clone(),
            "--scene".into(),
            args[1].clone(),
            "--request".into(),
            args[2].clone(),
        ];
        argv.extend(args[3..].iter().cloned());
        argv.extend([
            "--srdf".into(),
            s(&common::root().join("robots/arm6/arm6.srdf")),
        ]);
        let argv: Vec<&str> = argv.iter().map(String::as_str).collect();
        let o = pathmodes(&argv);
        assert_eq!(o.status.code(), Some(3), "{argv:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains(expected),
            "{expected:?} in {}",
            stderr(&o)
        );
        assert!(stderr(&o).starts_with("Error: "), "{}", stderr(&o));
    }
}

#[test]
fn bench_mbm_writes_the_json_contract() {
    let (robot, problems) = (mbm("robots/ur5"), mbm("mbm/ur5"));
    // Two scenarios, one problem each: copy nothing, point at a folder of links.
    let dir = common::scratch("bench-mbm");
    let subset = dir.join("problems");
    std::fs::create_dir_all(&subset).unwrap();
    for scenario in ["box_ur5", "table_pick_ur5"] {
        let link = subset.join(scenario);
        if !link.exists() {
            std::os::unix::fs::symlink(problems.join(scenario), &link).unwrap();
        }
    }
    let out = dir.join("bench.json");
    let o = pathmodes(&[
        "bench",
        "mbm",
        "--robot",
        robot.to_str().unwrap(),
        "--problems",
        subset.to_str().unwrap(),
        "--per-scenario",
        "1",
        "--time-limit",
        "0.5",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("box_ur5") && stdout.contains("all"),
        "{stdout}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let keys = [
        "problems",
        "success_rate",
        "median_first_path_s",
        "p95_first_path_s",
        "mean_modes",
    ];
    for k in keys {
        assert!(v["summary"].get(k).is_some(), "summary.{k}");
    }
    assert_eq!(v["summary"]["problems"], 2);
    let scenarios = v["scenarios"].as_object().unwrap();
    assert_eq!(scenarios.len(), 2);
    for s in scenarios.values() {
        for k in keys {
            assert!(s.get(k).is_some(), "scenario {k}");
        }
        assert_eq!(s["problems"], 1);
    }
    let problems = v["problems"].as_array().unwrap();
    assert_eq!(problems.len(), 2);
    for p in problems {
        for k in [
            "scenario",
            "index",
            "valid",
            "solved",
            "first_path_s",
            "modes",
            "time_s",
        ] {
            assert!(p.get(k).is_some(), "problem {k}: {p}");
        }
        assert_eq!(p["index"], 1);
        assert_eq!(p["valid"], true, "{p}");
        assert!(p["time_s"].as_f64().unwrap() <= 0.5 + 0.2, "{p}");
        if p["solved"] == true {
            assert!(p["first_path_s"].as_f64().unwrap() <= 0.5);
            assert!(p["modes"].as_u64().unwrap() >= 1);
        }
    }
    let solved = problems.iter().filter(|p| p["solved"] == true).count();
    let rate = v["summary"]["success_rate"].as_f64().unwrap();
    assert!((rate - solved as f64 / 2.0).abs() < 1e-12);
}

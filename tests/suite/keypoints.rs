//! Arm modes are told apart by the whole arm (its keypoints), not by the end effector
//! alone: two paths of the same tool path but the elbow on different sides are two modes,
//! unless `planner.keypoints` names the tool only.

use crate::common;

use pathmodes::modes::same_mode;
use pathmodes::prelude::*;
use pathmodes::problem::{PlannerParams, Problem};
use pathmodes::robot::{ArmGroup, Robot, Srdf};
use pathmodes::space::Arm;
use pathmodes::validity::AlwaysValid;
use std::sync::Arc;

/// The project's two-link planar arm (links 0.5 m), group "arm".
fn planar2() -> Arm {
    let dir = common::root().join("robots/planar2");
    let robot = Arc::new(Robot::from_urdf_file(&dir.join("planar2.urdf")).unwrap());
    let path = dir.join("planar2.srdf");
    let srdf = Srdf::parse(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
    let group = ArmGroup::from_srdf(&robot, &srdf, "arm").unwrap();
    Arm::new(robot, group).unwrap()
}

fn problem(arm: Arm, start: Vec<f64>, goal: Vec<f64>) -> Problem<Arm> {
    Problem::new(
        "free",
        arm,
        AlwaysValid,
        start,
        goal,
        PlannerParams::default(),
    )
    .unwrap()
}

/// The other arm pose with the tool at the same place: for equal links the elbow
/// mirrors about the line from the shoulder to the tool.
fn other_elbow(q: &[f64]) -> Vec<f64> {
    vec![q[0] + q[1], -q[1]]
}

#[test]
fn the_default_keypoints_are_the_tip_then_the_joints_child_links() {
    let arm = planar2();
    assert_eq!(arm.keypoint_names(), ["tool", "upper_arm", "forearm"]);
    let mut points = Vec::new();
    arm.keypoints(&vec![0.0, 0.0], &mut points);
    let expected = [[1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.5, 0.0, 0.0]];
    for (p, e) in points.iter().zip(expected) {
        assert!((0..3).all(|k| (p[k] - e[k]).abs() < 1e-12), "{points:?}");
    }
    assert_eq!(Some(points[0]), arm.position(&vec![0.0, 0.0]));
}

#[test]
fn elbow_left_and_elbow_right_are_two_modes_though_the_tool_goes_the_same_way() {
    // Stretched at both ends (where the two poses meet), the tool pulled in to 0.36 m
    // in the middle with the elbow on one side or the other.
    let (start, goal) = (vec![-0.1, 0.0], vec![0.1, 0.0]);
    let middle = vec![-1.2, 2.4];
    let left = vec![start.clone(), middle.clone(), goal.clone()];
    let right = vec![start.clone(), other_elbow(&middle), goal.clone()];
    let arm = planar2();
    let mut tool = Vec::new();
    arm.keypoints(&middle, &mut tool);
    let mut mirrored = Vec::new();
    arm.keypoints(&other_elbow(&middle), &mut mirrored);
    assert!((0..3).all(|k| (tool[0][k] - mirrored[0][k]).abs() < 1e-12));
    let p = problem(arm.clone(), start.clone(), goal.clone());
    assert!(
        !same_mode(&p, &left, &right),
        "the elbows pass 0.52 m apart"
    );
    // By the tool alone (what modes were told apart by before keypoints) they are one.
    let tool_only = problem(arm.with_keypoints(&["tool"]).unwrap(), start, goal);
    assert!(same_mode(&tool_only, &left, &right));
}

#[test]
fn unknown_keypoint_links_are_errors_naming_the_link() {
    let err = planar2().with_keypoints(&["tool", "elbow"]).unwrap_err();
    assert!(err.to_string().contains("\"elbow\""), "{err}");
    assert!(err.to_string().contains("planner.keypoints"), "{err}");
    assert_eq!(err.exit_code(), 3);
}

/// An arm result carries each keypoint's path (the tip's is the mode's `points`), through
/// JSON and both MCAP profiles; results without keypoints still read.
#[test]
fn arm_results_carry_one_polyline_per_keypoint() {
    use pathmodes::io::{load_problem, mcap};
    use pathmodes::pipeline::RunOptions;
    let file = common::root().join("worlds/arm-elbow-wall.toml");
    let set = load_problem(&file)
        .unwrap()
        .problem
        .run(&RunOptions::default())
        .unwrap();
    for mode in &set.modes {
        let k = mode.keypoints.as_ref().expect("arm modes have keypoints");
        assert_eq!(k.names, ["tool", "upper_arm", "forearm"]);
        assert!(k.points.iter().all(|t| t.len() == mode.states.len()));
        assert_eq!(k.track("tool"), Some(&mode.points[..]));
    }
    let json = serde_json::to_value(&set).unwrap();
    assert_eq!(json["modes"][0]["keypoints"]["names"][2], "forearm");
    // Without the key (as written before keypoints), the result reads as before.
    let mut old = json.clone();
    for m in old["modes"].as_array_mut().unwrap() {
        m.as_object_mut().unwrap().remove("keypoints");
    }
    let old: pathmodes::ModeSet = serde_json::from_value(old).unwrap();
    assert!(old.modes.iter().all(|m| m.keypoints.is_none()));
    assert!(mcap::to_mcap_bytes(&old).is_ok());
    // Default profile: the modes round-trip, and the scene has a strip per keypoint.
    let bytes = mcap::to_mcap_bytes(&set).unwrap();
    let back = mcap::parse_mcap(&bytes, "memory".as_ref()).unwrap();
    assert_eq!(back.set.modes, set.modes);
    let entities: Vec<String> = mcap::scene_update(&set)
        .entities
        .iter()
        .map(|e| e.id.clone())
        .collect();
    for k in 0..set.modes.len() {
        for name in ["tool", "upper_arm", "forearm"] {
            let id = format!("mode_{k}_keypoint_{name}");
            assert!(entities.contains(&id), "{id} in {entities:?}");
        }
    }
    // ROS 2 profile: the markers' namespaces are the entities'.
    let dir = common::scratch("keypoints");
    let path = dir.join("ros2.mcap");
    mcap::write_mcap_profile(&set, &path, mcap::McapProfile::Ros2).unwrap();
    let raw = std::fs::read(&path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(in_a_message(&raw, b"mode_1_keypoint_forearm"));
}

/// Whether `needle` is in the data of a message of the MCAP file `raw`.
fn in_a_message(raw: &[u8], needle: &[u8]) -> bool {
    ::mcap::MessageStream::new(raw)
        .unwrap()
        .any(|m| m.unwrap().data.windows(needle.len()).any(|w| w == needle))
}

/// The project's dual arm, group `name`.
fn dual2(name: &str) -> Arm {
    let dir = common::root().join("robots/dual2");
    let robot = Arc::new(Robot::from_urdf_file(&dir.join("dual2.urdf")).unwrap());
    let path = dir.join("dual2.srdf");
    let srdf = Srdf::parse(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
    let group = ArmGroup::from_srdf(&robot, &srdf, name).unwrap();
    Arm::new(robot, group).unwrap()
}

#[test]
fn a_group_of_two_chains_has_both_tips_and_the_first_is_its_point() {
    for group in ["both_arms", "arms"] {
        let arm = dual2(group);
        let robot = arm.robot().clone();
        let tips: Vec<&str> = arm
            .group()
            .tips
            .iter()
            .map(|&l| robot.links()[l].name.as_str())
            .collect();
        assert_eq!(tips, ["l_tool", "r_tool"], "{group}");
        assert_eq!(
            arm.joint_names(),
            ["l_shoulder", "l_elbow", "r_shoulder", "r_elbow"]
        );
        assert_eq!(
            arm.keypoint_names(),
            [
                "l_tool",
                "r_tool",
                "l_upper_arm",
                "l_forearm",
                "r_upper_arm",
                "r_forearm"
            ]
        );
        // The arm's point (results' `points`) is the first tip: 0.7 m out, 0.3 m left.
        let p = arm.embed(&vec![0.0; 4]);
        assert!(
            (p[0] - 0.7).abs() < 1e-12 && (p[1] - 0.3).abs() < 1e-12,
            "{p:?}"
        );
    }
}

#[test]
fn a_path_that_differs_only_in_the_second_arm_is_another_mode() {
    let arm = dual2("both_arms");
    let (start, goal) = (vec![0.0, 0.5, 0.0, -0.5], vec![1.0, 0.5, 0.0, -0.5]);
    // The left arm turns the same way in both; in the second the right arm swings out
    // by 1.5 rad and back.
    let still = vec![start.clone(), goal.clone()];
    let swinging = vec![start.clone(), vec![0.5, 0.5, -1.5, -0.5], goal.clone()];
    let p = problem(arm.clone(), start.clone(), goal.clone());
    assert!(!same_mode(&p, &still, &swinging));
    // By the first tip alone (modes before keypoints) the two are one.
    let left_only = problem(arm.with_keypoints(&["l_tool"]).unwrap(), start, goal);
    assert!(same_mode(&left_only, &still, &swinging));
}

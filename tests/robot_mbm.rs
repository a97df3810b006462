//! The repository's Panda and UR5 among the MotionBenchMaker scenes: every start state is free,
//! and hand-made colliding configurations are caught, naming the links.

mod common;

use common::arm::{mbm_problems, scene_world, start_state, test_robot};
use pathmodes::io::{ArmRobot, RobotFiles};
use pathmodes::prelude::*;
use pathmodes::robot::CollisionModel;
use std::sync::Arc;

fn all_start_states_free(name: &str, model: CollisionModel) -> (usize, Vec<String>) {
    let robot = test_robot(name);
    let problems = mbm_problems(name);
    let collider = Arc::new(robot.collider(model));
    let mut bad = Vec::new();
    for (scenario, scene, request) in &problems {
        let (names, positions) = start_state(request);
        let q = robot.configuration(&names, &positions);
        let validity = robot.validity(collider.clone(), scene_world(scene), q.clone());
        let state = validity.arm().state_of(&q);
        if let Some(why) = validity.collision_report(&state) {
            bad.push(format!("{scenario} {}: {why}", request.display()));
        }
    }
    // 7 scenarios × 100 problems per robot.
    assert_eq!(problems.len(), 700, "{name}");
    (problems.len(), bad)
}

#[test]
fn every_panda_start_state_is_free_with_meshes() {
    let (n, bad) = all_start_states_free("panda", CollisionModel::default());
    assert!(
        bad.is_empty(),
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
    eprintln!("panda: {n} start states free");
}

/// The UR5's forearm is concave: its convex hull reaches the wrist and, in the
/// `table_under_pick` start pose, the table top, so only exact meshes (hulls confirmed on
/// the triangles) see these start states as free.
#[test]
fn every_ur5_start_state_is_free_with_exact_meshes() {
    let (n, bad) = all_start_states_free("ur5", CollisionModel::Meshes { exact: true });
    assert!(
        bad.is_empty(),
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
    eprintln!("ur5: {n} start states free");
}

/// The default model confirms the contacts of the concave forearm's hull on its convex
/// parts: every UR5 start state and every goal is free, as loaded for planning.
#[test]
fn every_ur5_start_and_goal_is_free_with_convex_parts() {
    let (n, bad) = all_start_states_free("ur5", CollisionModel::ConvexParts);
    assert!(bad.is_empty(), "{} of {n}:\n{}", bad.len(), bad.join("\n"));
    let dir = common::data("robots/ur5");
    let files = RobotFiles::find_in(&dir).unwrap();
    let robot = ArmRobot::load(&files, None).unwrap();
    let problems = mbm_problems("ur5");
    let bad: Vec<String> = problems
        .iter()
        .filter_map(|(scenario, scene, request)| {
            let loaded = robot.moveit_problem(scene, request, None);
            loaded
                .err()
                .map(|e| format!("{scenario} {}: {e}", request.display()))
        })
        .collect();
    assert!(
        bad.is_empty(),
        "{} of {}:\n{}",
        bad.len(),
        problems.len(),
        bad.join("\n")
    );
}

#[test]
fn every_panda_start_state_is_free_with_exact_meshes() {
    let (n, bad) = all_start_states_free("panda", CollisionModel::Meshes { exact: true });
    assert!(
        bad.is_empty(),
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

/// With plain convex hulls the UR5's folded `table_under_pick` start is (conservatively)
/// in collision: the hull of the forearm touches the wrist.
#[test]
fn ur5_hulls_are_conservative_in_table_under_pick() {
    let (n, bad) = all_start_states_free("ur5", CollisionModel::Meshes { exact: false });
    assert!(
        !bad.is_empty() && bad.len() < n / 10,
        "{} of {n}",
        bad.len()
    );
    assert!(
        bad.iter()
            .all(|b| b.starts_with("table_under_pick_ur5") && b.contains("forearm_link")),
        "{bad:?}"
    );
}

/// The spherized models are conservative but close: every Panda start state is free with
/// them, and all but a few UR5 ones (the folded `table_under_pick` pose, whose upper-arm
/// spheres graze the table).
#[test]
fn start_states_are_free_with_spheres() {
    let (n, bad) = all_start_states_free("panda", CollisionModel::Spheres);
    assert!(
        bad.is_empty(),
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
    let (n, bad) = all_start_states_free("ur5", CollisionModel::Spheres);
    assert!(
        bad.len() * 100 <= n,
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

//! A rigid-body problem file whose world is a MoveIt planning scene
//! (`[world] moveit_scene = ...`), read from the MotionBenchMaker data in benches/mbm.

use crate::common;

use pathmodes::io::{AnyProblem, parse_problem};
use std::path::PathBuf;

fn scene() -> PathBuf {
    common::data("mbm/panda/box_panda/scene0001.yaml")
}

/// An se3 problem (a small ball robot) whose world is the MoveIt scene `scene`.
fn problem_text(scene: &str) -> String {
    format!(
        r#"
name = "scene-import"
[space]
kind = "se3"
bounds = [[-2.0, 2.0], [-2.0, 2.0], [-1.0, 2.5]]
[[robot.shapes]]
type = "sphere"
radius = 0.02
[world]
moveit_scene = "{scene}"
[query]
start = [1.9, 1.9, 2.4, 0.0, 0.0, 0.0, 1.0]
goal = [-1.9, -1.9, 2.4, 0.0, 0.0, 0.0, 1.0]
"#
    )
}

#[test]
fn a_problem_file_takes_its_obstacles_from_a_moveit_scene() {
    let scene = scene();
    let text = problem_text(&scene.display().to_string());
    let loaded = parse_problem(&text, "inline.toml".as_ref()).unwrap_or_else(|e| panic!("{e}"));
    let AnyProblem::Se3(p) = loaded.problem else {
        panic!("an se3 problem")
    };
    // The box_panda scene's obstacles are there: some state in the scene's middle collides.
    let hit = (0..200).any(|i| {
        let t = i as f64 / 200.0;
        let s = [
            0.3 + 0.5 * t,
            -0.3 + 0.6 * t,
            0.1 + 0.6 * t,
            0.0,
            0.0,
            0.0,
            1.0,
        ];
        !p.is_valid(&s)
    });
    assert!(hit, "no obstacle of the scene was found");
    assert!(p.is_valid(&p.start) && p.is_valid(&p.goal));
}

#[test]
fn a_missing_scene_file_is_named() {
    let text = problem_text("no-such-scene.yaml");
    let err = parse_problem(&text, "inline.toml".as_ref())
        .err()
        .expect("an error");
    assert!(err.to_string().contains("no-such-scene.yaml"), "{err}");
}

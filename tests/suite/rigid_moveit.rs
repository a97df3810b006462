//! Import of MoveIt planning scenes: the MotionBenchMaker scenes in benches/mbm, and
//! the error cases.

use crate::common;

use pathmodes::Error;
use pathmodes::collision::{ShapeSpec, World};
use pathmodes::io::{load_moveit_scene, parse_moveit_scene};
use std::path::{Path, PathBuf};

/// The MotionBenchMaker folder (benches/mbm).
fn mbm() -> PathBuf {
    common::data("mbm")
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn every_motionbenchmaker_scene_imports_and_builds() {
    let root = mbm();
    let mut scenes = 0;
    for robot in std::fs::read_dir(&root).unwrap() {
        for scenario in std::fs::read_dir(robot.unwrap().path()).unwrap() {
            for file in std::fs::read_dir(scenario.unwrap().path()).unwrap() {
                let path = file.unwrap().path();
                let name = path.file_name().unwrap().to_string_lossy().to_string();
                if !(name.starts_with("scene") && name.ends_with(".yaml")) {
                    continue;
                }
                let scene = load_moveit_scene(&path).unwrap_or_else(|e| panic!("{e}"));
                assert!(
                    !scene.obstacles.is_empty(),
                    "{}: no obstacles",
                    path.display()
                );
                assert!(
                    scene.notes.is_empty(),
                    "{}: {:?}",
                    path.display(),
                    scene.notes
                );
                let world = World::from_specs(&scene.obstacles, Path::new("."))
                    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
                assert_eq!(world.len(), scene.obstacles.len());
                scenes += 1;
            }
        }
    }
    assert_eq!(scenes, 1400, "2 robots × 7 scenarios × 100 scenes");
}

#[test]
fn primitive_poses_and_dimensions_follow_moveit() {
    let root = mbm();
    // Object poses absent: primitive poses are in the planning frame.
    let scene = load_moveit_scene(&root.join("panda/box_panda/scene0001.yaml")).unwrap();
    let names: Vec<_> = scene
        .obstacles
        .iter()
        .map(|o| o.name.clone().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "Can1",
            "base",
            "side_back",
            "side_cap",
            "side_front",
            "side_left",
            "side_right"
        ]
    );
    let can = &scene.obstacles[0];
    assert_eq!(can.name.as_deref(), Some("Can1"));
    // Cylinder dimensions are [height, radius].
    assert_eq!(
        can.shape,
        ShapeSpec::Cylinder {
            radius: 0.03,
            half_height: 0.07
        }
    );
    assert_eq!(
        can.pose.xyz,
        [0.5408380884576693, 0.3580155146897772, -0.3762264457751537]
    );
    let base = &scene.obstacles[1];
    assert_eq!(
        base.shape,
        ShapeSpec::Box {
            half_extents: [0.35, 0.35, 0.02]
        }
    );

    // Object poses present: primitive poses are relative to them.
    let scene = load_moveit_scene(&root.join("ur5/table_pick_ur5/scene0001.yaml")).unwrap();
    let cube = scene
        .obstacles
        .iter()
        .find(|o| o.name.as_deref() == Some("Cube"))
        .unwrap();
    let (t, [qz, qw]) = (
        [
            -0.08791923452392993,
            -0.08940951248661265,
            0.08705641176758652,
        ],
        [0.9974531188710987, 0.07132514040868118],
    );
    let (c, s) = (qw * qw - qz * qz, 2.0 * qw * qz);
    let local = [0.75, 0.4, 0.85];
    let expected = [
        t[0] + c * local[0] - s * local[1],
        t[1] + s * local[0] + c * local[1],
        t[2] + local[2],
    ];
    for k in 0..3 {
        assert!(
            close(cube.pose.xyz[k], expected[k]),
            "{:?} vs {expected:?}",
            cube.pose.xyz
        );
    }
    let q = cube.pose.quat_xyzw.unwrap();
    assert!(close(q[2].abs(), qz) && close(q[3].abs(), qw), "{q:?}");
}

#[test]
fn scene_variants_and_errors() {
    let path = Path::new("test.yaml");
    // Maps instead of lists, type codes, a frame from fixed_frame_transforms, several
    // primitives in one object.
    let yaml = r#"
fixed_frame_transforms:
  - child_frame_id: table
    transform: {translation: {x: 1, y: 0, z: 0}, rotation: {x: 0, y: 0, z: 0, w: 1}}
world:
  collision_objects:
    - id: legs
      header: {frame_id: /table}
      primitives:
        - {type: 1, dimensions: [0.1, 0.1, 1]}
        - {type: 2, dimensions: [0.2]}
      primitive_poses:
        - {position: {x: 0, y: 1, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}
        - {position: [0, 2, 0], orientation: [0, 0, 0, 0]}
"#;
    let scene = parse_moveit_scene(yaml, path).unwrap();
    let names: Vec<_> = scene
        .obstacles
        .iter()
        .map(|o| o.name.clone().unwrap())
        .collect();
    assert_eq!(names, ["legs/0", "legs/1"]);
    assert_eq!(scene.obstacles[0].pose.xyz, [1.0, 1.0, 0.0]);
    assert_eq!(scene.obstacles[1].shape, ShapeSpec::Sphere { radius: 0.2 });
    assert_eq!(
        scene.notes.len(),
        1,
        "the empty quaternion is noted: {:?}",
        scene.notes
    );

    let object = |body: &str| format!("world:\n  collision_objects:\n    - id: thing\n{body}");
    let errors = [
        (
            object(
                "      primitives: [{type: cone, dimensions: [1, 1]}]\n      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n",
            ),
            "cone",
        ),
        (
            object(
                "      primitives: [{type: box, dimensions: [1, 1]}]\n      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n",
            ),
            "3 dimensions",
        ),
        (
            object("      primitives: [{type: box, dimensions: [1, 1, 1]}]\n"),
            "primitive_poses",
        ),
        (
            object("      header: {frame_id: elsewhere}\n      primitives: []\n"),
            "elsewhere",
        ),
        (object("      meshes: [{vertices: []}]\n"), "meshes"),
        (object("      operation: 1\n"), "operation"),
        ("world: [unclosed".to_string(), "test.yaml"),
    ];
    for (yaml, expected) in errors {
        let err = parse_moveit_scene(&yaml, path).unwrap_err();
        assert!(matches!(err, Error::Parse { .. }), "{yaml}: {err}");
        let message = err.to_string();
        assert!(message.contains(expected), "{yaml}: {message}");
        if expected != "test.yaml" {
            assert!(message.contains("thing"), "{yaml}: {message}");
        }
    }
    assert!(matches!(
        load_moveit_scene(Path::new("/nonexistent/scene.yaml")),
        Err(Error::Io { .. })
    ));
}

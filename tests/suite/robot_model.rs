//! The kinematic tree: errors of malformed URDFs, mimic and prismatic joints, mesh path
//! resolution, SRDF groups of the Panda and the UR5, and the Arm space's metric.

use crate::common;

use pathmodes::Error;
use pathmodes::collision::{PlacedShape, PoseSpec, ShapeSpec, World};
use pathmodes::prelude::*;
use pathmodes::robot::{
    ArmGroup, CollisionModel, JointKind, Robot, RobotCollider, Srdf, forward_kinematics,
};
use pathmodes::space::{Arm, sanity};
use proptest::prelude::*;
use std::path::Path;
use std::sync::Arc;

fn urdf(body: &str) -> String {
    format!(r#"<robot name="test">{body}</robot>"#)
}

fn revolute(name: &str, parent: &str, child: &str) -> String {
    format!(
        r#"<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>
        <origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>"#
    )
}

fn load(text: &str) -> pathmodes::Result<Robot> {
    Robot::from_urdf_str(text, Path::new("."))
}

#[test]
fn a_joint_naming_a_missing_link_is_an_error_naming_both() {
    let text = urdf(&format!(
        r#"<link name="a"/><link name="b"/>{}"#,
        revolute("j", "a", "c")
    ));
    match load(&text).unwrap_err() {
        Error::MissingLink { referrer, link, .. } => {
            assert_eq!(link, "c");
            assert!(
                referrer.contains("\"j\"") && referrer.contains("child"),
                "{referrer}"
            );
        }
        other => panic!("{other}"),
    }
}

#[test]
fn a_cycle_is_an_error_naming_its_links() {
    // a → b → c → b: c is reached from b and b from c, and a is the only root.
    let mut body =
        r#"<link name="a"/><link name="b"/><link name="c"/><link name="d"/>"#.to_string();
    body += &revolute("j1", "a", "d");
    body += &revolute("j2", "b", "c");
    body += &revolute("j3", "c", "b");
    match load(&urdf(&body)).unwrap_err() {
        Error::KinematicTree { message, links, .. } => {
            assert!(message.contains("cycle"), "{message}");
            assert_eq!(links, ["b", "c"]);
        }
        other => panic!("{other}"),
    }
    // Every link a child: no root at all.
    let mut body = r#"<link name="a"/><link name="b"/>"#.to_string();
    body += &revolute("j1", "a", "b");
    body += &revolute("j2", "b", "a");
    let e = load(&urdf(&body)).unwrap_err();
    assert!(
        matches!(e, Error::KinematicTree { .. }) && e.to_string().contains("cycle"),
        "{e}"
    );
}

#[test]
fn disconnected_links_are_an_error_naming_the_roots() {
    let body = format!(
        r#"<link name="a"/><link name="b"/><link name="c"/>{}"#,
        revolute("j", "a", "b")
    );
    match load(&urdf(&body)).unwrap_err() {
        Error::KinematicTree { message, links, .. } => {
            assert!(message.contains("disconnected"), "{message}");
            assert_eq!(links, ["a", "c"]);
        }
        other => panic!("{other}"),
    }
}

#[test]
fn a_link_with_two_parents_and_unsupported_joints_are_errors() {
    let body = format!(
        r#"<link name="a"/><link name="b"/><link name="c"/>{}{}"#,
        revolute("j1", "a", "c"),
        revolute("j2", "b", "c")
    );
    let e = load(&urdf(&body)).unwrap_err();
    assert!(e.to_string().contains("child of two joints"), "{e}");
    let body = r#"<link name="a"/><link name="b"/>
        <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint>"#;
    let e = load(&urdf(body)).unwrap_err();
    assert!(
        matches!(e, Error::BadJoint { ref joint, .. } if joint == "free"),
        "{e}"
    );
    let e = load("<robot name='x'><link name='a'/>").unwrap_err();
    assert!(matches!(e, Error::Parse { .. }), "{e}");
}

#[test]
fn mimic_and_prismatic_joints_move_as_written() {
    let body = r#"<link name="a"/><link name="b"/><link name="c"/>
      <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
        <origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/><axis xyz="1 0 0"/>
        <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
      <joint name="follow" type="prismatic"><parent link="b"/><child link="c"/>
        <axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>
        <mimic joint="slide" multiplier="2" offset="0.1"/></joint>"#;
    let robot = load(&urdf(body)).unwrap();
    assert_eq!(robot.movable_joint_names(), ["slide"]);
    assert_eq!(robot.joint("follow").unwrap().kind, JointKind::Prismatic);
    let poses = forward_kinematics(&robot, &[0.25]);
    // The slide moves along its frame's x, which is the world's y.
    let b = poses[1].translation.vector;
    assert!(b.x.abs() < 1e-12 && (b.y - 0.25).abs() < 1e-12, "{b:?}");
    // The follower adds 2·0.25 + 0.1 along the same direction.
    let c = poses[2].translation.vector;
    assert!((c.y - 0.85).abs() < 1e-12, "{c:?}");
    let bad = body.replace(r#"mimic joint="slide""#, r#"mimic joint="nothing""#);
    let e = load(&urdf(&bad)).unwrap_err();
    assert!(
        matches!(e, Error::BadJointReference { ref joint, .. } if joint == "nothing"),
        "{e}"
    );
    assert!(robot.check_configuration(&[0.0, 1.0]).is_err());
    assert!(robot.check_configuration(&[f64::NAN]).is_err());
}

#[test]
fn package_and_relative_mesh_paths_resolve_against_the_robot_folder() {
    let dir = common::scratch("robot-mesh-paths");
    std::fs::create_dir_all(dir.join("meshes/parts")).unwrap();
    let cube = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    std::fs::write(dir.join("meshes/parts/tet.obj"), cube).unwrap();
    let body = r#"<link name="a">
        <collision><geometry><mesh filename="package://meshes/parts/tet.obj"/></geometry></collision>
        <collision><geometry><mesh filename="package://my_robot/meshes/parts/tet.obj" scale="2 2 2"/></geometry></collision>
        <collision><geometry><mesh filename="meshes/parts/tet.obj"/></geometry></collision>
      </link>"#;
    std::fs::write(dir.join("r.urdf"), urdf(body)).unwrap();
    let robot = Robot::from_urdf_file(&dir.join("r.urdf")).unwrap();
    let collider = RobotCollider::new(&robot, CollisionModel::default(), None).unwrap();
    assert_eq!(collider.shapes().len(), 3);
    assert!(collider.shapes().iter().all(|s| s.kind == "convex hull"));
    // The scaled one is twice as big.
    assert!((collider.shapes()[1].radius / collider.shapes()[0].radius - 2.0).abs() < 1e-5);
    // A missing mesh is an error naming the file it looked for.
    std::fs::write(
        dir.join("r.urdf"),
        urdf(&body.replace("tet.obj", "gone.obj")),
    )
    .unwrap();
    let robot = Robot::from_urdf_file(&dir.join("r.urdf")).unwrap();
    let e = RobotCollider::new(&robot, CollisionModel::default(), None).unwrap_err();
    assert!(e.to_string().contains("meshes/parts/gone.obj"), "{e}");
}

#[test]
fn srdf_groups_of_the_panda_and_the_ur5() {
    for (name, group, joints, tip, pairs) in [
        ("panda", "panda_arm", 7, "panda_link8", 34),
        ("ur5", "manipulator", 6, "ee_link", 88),
    ] {
        let dir = common::data(&format!("robots/{name}"));
        let robot = Robot::from_urdf_file(&dir.join(format!("{name}.urdf"))).unwrap();
        let srdf = Srdf::from_file(&dir.join(format!("{name}.srdf"))).unwrap();
        assert_eq!(srdf.disabled_collisions.len(), pairs);
        let g = ArmGroup::from_srdf(&robot, &srdf, group).unwrap();
        assert_eq!(g.joints.len(), joints, "{name}");
        assert_eq!(robot.links()[g.tip].name, tip);
        assert_eq!(g.joint_names(&robot), robot.movable_joint_names());
        let e = ArmGroup::from_srdf(&robot, &srdf, "legs").unwrap_err();
        assert!(e.to_string().contains(group), "{e}");
    }
}

fn wrist() -> Arc<Robot> {
    let body = format!(
        r#"<link name="a"/><link name="b"/><link name="c"/>{}
        <joint name="spin" type="continuous"><parent link="b"/><child link="c"/>
          <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>"#,
        revolute("lift", "a", "b")
    );
    Arc::new(load(&urdf(&body)).unwrap())
}

#[test]
fn continuous_joints_wrap_the_short_way() {
    let robot = wrist();
    let arm = Arm::new(robot.clone(), ArmGroup::all(&robot)).unwrap();
    assert_eq!(arm.wraps(), [false, true]);
    let a = vec![0.0, 3.0];
    let b = vec![0.0, -3.0];
    let short = std::f64::consts::TAU - 6.0;
    assert!((arm.distance(&a, &b) - short).abs() < 1e-12);
    let mid = arm.interpolate(&a, &b, 0.5);
    assert!(
        (mid[1].abs() - std::f64::consts::PI).abs() < 1e-12,
        "{mid:?}"
    );
    let mut far = vec![0.0, 7.0];
    arm.enforce_bounds(&mut far);
    assert!((far[1] - (7.0 - std::f64::consts::TAU)).abs() < 1e-12);
    // Revolute joints do not wrap: 2 and -2 are 4 apart.
    assert!((arm.distance(&vec![2.0, 0.0], &vec![-2.0, 0.0]) - 4.0).abs() < 1e-12);
    sanity::check_gluing(
        &arm,
        &[(vec![0.5, 3.0], vec![0.5, 3.0 - std::f64::consts::TAU], 0.0)],
        1e-9,
    )
    .unwrap();
    // The tip is the continuous joint's child, one metre out along the lift's turn.
    let p = arm.embed(&vec![std::f64::consts::FRAC_PI_2, 1.0]);
    assert!(p[0].abs() < 1e-12 && (p[1] - 1.0).abs() < 1e-12 && (p[2] - 1.0).abs() < 1e-12);
}

#[test]
fn a_group_holds_the_other_joints_at_the_template() {
    let robot = wrist();
    let group = ArmGroup::from_joint_names(&robot, &["spin"]).unwrap();
    let arm = Arm::new(robot.clone(), group)
        .unwrap()
        .with_template(vec![1.0, 0.0])
        .unwrap();
    assert_eq!(arm.configuration(&[0.5]), [1.0, 0.5]);
    assert!(
        Arm::new(robot.clone(), ArmGroup::all(&robot))
            .unwrap()
            .with_template(vec![1.0])
            .is_err()
    );
    assert!(ArmGroup::from_joint_names(&robot, &["spin", "spin"]).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    /// The metric axioms, interpolation, sampling and bounds hold for any weights.
    #[test]
    fn arm_space_passes_the_sanity_checks(w0 in 0.1f64..10.0, w1 in 0.1f64..10.0, seed in 0u64..1000) {
        let robot = wrist();
        let arm = Arm::new(robot.clone(), ArmGroup::all(&robot)).unwrap().with_weights(vec![w0, w1]).unwrap();
        sanity::check_space(&arm, seed, 50).map_err(TestCaseError::fail)?;
    }
}

#[test]
fn panda_and_ur5_arm_spaces_pass_the_sanity_checks() {
    for name in ["panda", "ur5"] {
        let robot = common::arm::test_robot(name);
        let arm = Arm::new(robot.robot.clone(), robot.group.clone()).unwrap();
        sanity::check_space(&arm, 3, 200).unwrap();
    }
}

/// Two unit cubes 2 m apart in one mesh file: their hull fills the gap between them.
/// Plain hulls see a ball in the gap; convex parts (the default) see only a ball that
/// touches a cube.
#[test]
fn convex_parts_see_the_gap_of_a_concave_mesh_that_hulls_fill() {
    let dir = common::scratch("robot-concave-mesh");
    std::fs::create_dir_all(&dir).unwrap();
    let mut obj = String::new();
    for (k, x0) in [0.0, 3.0].into_iter().enumerate() {
        for v in 0..8 {
            let (x, y, z) = (
                x0 + f64::from(v & 1),
                f64::from((v >> 1) & 1),
                f64::from(v >> 2),
            );
            obj += &format!("v {x} {y} {z}\n");
        }
        let o = 8 * k + 1;
        for f in [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ] {
            obj += &format!("f {} {} {} {}\n", o + f[0], o + f[1], o + f[2], o + f[3]);
        }
    }
    std::fs::write(dir.join("two_cubes.obj"), obj).unwrap();
    let body = r#"<link name="a"><collision><geometry><mesh filename="two_cubes.obj"/></geometry></collision></link>"#;
    std::fs::write(dir.join("r.urdf"), urdf(body)).unwrap();
    let robot = Robot::from_urdf_file(&dir.join("r.urdf")).unwrap();
    let poses = pathmodes::robot::forward_kinematics(&robot, &[]);
    let ball_at = |x: f64| {
        let ball = PlacedShape::new(
            ShapeSpec::Sphere { radius: 0.2 },
            PoseSpec {
                xyz: [x, 0.5, 0.5],
                ..Default::default()
            },
        );
        World::from_specs(&[ball], Path::new(".")).unwrap()
    };
    let hit = |model: CollisionModel, x: f64| {
        RobotCollider::new(&robot, model, None)
            .unwrap()
            .world_contact(&poses, &ball_at(x), &mut Default::default())
            .is_some()
    };
    let parts = RobotCollider::new(&robot, CollisionModel::default(), None).unwrap();
    assert_eq!(parts.shapes()[0].kind, "convex parts");
    // In the gap: only the hull touches it.
    assert!(hit(CollisionModel::Meshes { exact: false }, 2.0));
    assert!(!hit(CollisionModel::default(), 2.0));
    assert!(!hit(CollisionModel::Meshes { exact: true }, 2.0));
    // Against either cube: every model.
    for x in [1.1, 2.9] {
        assert!(hit(CollisionModel::default(), x), "x = {x}");
        assert!(hit(CollisionModel::Meshes { exact: false }, x), "x = {x}");
    }
}

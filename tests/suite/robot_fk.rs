//! Forward kinematics agrees with yourdfpy (an independent Python implementation) on the
//! repository's Panda and UR5: every link pose at 100 random configurations, position within
//! 1e-6 m and rotation within 1e-6 rad.

use crate::common;

use nalgebra::{Matrix3, Rotation3, UnitQuaternion};
use pathmodes::robot::{Robot, forward_kinematics};
use rand::{RngExt, SeedableRng};
use std::io::Write;
use std::process::{Command, Stdio};

const CONFIGURATIONS: usize = 100;

/// The largest position and rotation errors over every link of every configuration.
fn compare_with_yourdfpy(name: &str) -> (f64, f64) {
    let python = common::python_with(&["yourdfpy", "numpy"]);
    let urdf = common::data(&format!("robots/{name}/{name}.urdf"));
    let robot = Robot::from_urdf_file(&urdf).unwrap();
    let mut rng = rand::rngs::ChaCha8Rng::seed_from_u64(4);
    let configurations: Vec<Vec<f64>> = (0..CONFIGURATIONS)
        .map(|_| {
            robot
                .movable_joints()
                .iter()
                .map(|&j| match robot.joints()[j].limits {
                    Some(l) => rng.random_range(l.lower..=l.upper),
                    None => rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
                })
                .collect()
        })
        .collect();
    let request: Vec<serde_json::Map<String, serde_json::Value>> = configurations
        .iter()
        .map(|q| {
            robot
                .movable_joint_names()
                .iter()
                .zip(q)
                .map(|(n, v)| (n.to_string(), serde_json::json!(v)))
                .collect()
        })
        .collect();
    let mut child = Command::new(python)
        .arg(common::root().join("tests/python/robot_fk.py"))
        .arg(&urdf)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let text = serde_json::json!({ "configurations": request }).to_string();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let answer: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let (mut position, mut rotation) = (0.0f64, 0.0f64);
    for (q, theirs) in configurations
        .iter()
        .zip(answer["poses"].as_array().unwrap())
    {
        let ours = forward_kinematics(&robot, q);
        let theirs = theirs.as_object().unwrap();
        assert_eq!(theirs.len(), robot.links().len());
        for (l, link) in robot.links().iter().enumerate() {
            let m: Vec<f64> = theirs[&link.name]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let t = nalgebra::Vector3::new(m[3], m[7], m[11]);
            let r = Matrix3::new(m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]);
            position = position.max((ours[l].translation.vector - t).norm());
            let mine = ours[l].rotation.to_rotation_matrix();
            // The angle of the quaternion (2·atan2(|v|, w)) is accurate near zero, where
            // acos of the trace is not.
            let gap = Rotation3::from_matrix_unchecked(mine.matrix().transpose() * r);
            rotation = rotation.max(UnitQuaternion::from_rotation_matrix(&gap).angle());
        }
    }
    eprintln!("{name}: max position error {position:e} m, max rotation error {rotation:e} rad");
    (position, rotation)
}

#[test]
fn panda_forward_kinematics_matches_yourdfpy() {
    let (p, r) = compare_with_yourdfpy("panda");
    assert!(p <= 1e-6 && r <= 1e-6, "position {p}, rotation {r}");
}

#[test]
fn ur5_forward_kinematics_matches_yourdfpy() {
    let (p, r) = compare_with_yourdfpy("ur5");
    assert!(p <= 1e-6 && r <= 1e-6, "position {p}, rotation {r}");
}

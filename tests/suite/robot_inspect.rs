//! `pathmodes inspect`: the text listing, the `--q` JSON contract
//! `{"links": {"<name>": {"xyz": [..], "quat_xyzw": [..]}}}` and its errors.

use crate::common;

use std::process::{Command, Output};

fn pathmodes(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(args)
        .current_dir(common::root())
        .output()
        .expect("pathmodes runs")
}

const URDF: &str = r#"<robot name="elbow">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <link name="upper"><collision><origin xyz="0.5 0 0"/><geometry><cylinder radius="0.05" length="1"/></geometry></collision></link>
  <link name="tool"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="flange" type="fixed"><parent link="upper"/><child link="tool"/><origin xyz="1 0 0"/></joint>
  <joint name="wrist" type="continuous"><parent link="upper"/><child link="wrist_link"/><axis xyz="1 0 0"/></joint>
  <link name="wrist_link"/>
</robot>"#;

/// The URDF written to a folder of its own per test (tests run in parallel).
fn urdf_file(test: &str) -> String {
    let path = common::scratch(&format!("inspect-{test}")).join("elbow.urdf");
    std::fs::write(&path, URDF).unwrap();
    path.to_string_lossy().into_owned()
}

#[test]
fn inspect_lists_links_joints_limits_and_geometry() {
    let file = urdf_file("lists_links_");
    let o = pathmodes(&["inspect", &file]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    for needle in [
        "robot \"elbow\"",
        "shoulder",
        "[-2, 2]",
        "wrist",
        "wraps",
        "flange",
        "fixed",
        "box 0.2",
        "cylinder r 0.05",
    ] {
        assert!(text.contains(needle), "{needle:?} missing in\n{text}");
    }
    // Movable joints are listed in URDF order: shoulder (0), wrist (1).
    assert!(
        text.find("0 shoulder").unwrap() < text.find("1 wrist").unwrap(),
        "{text}"
    );
}

#[test]
fn inspect_q_json_gives_every_link_pose() {
    let file = urdf_file("q_json_gives");
    let o = pathmodes(&["inspect", &file, "--q", "1.5707963267948966,-0.5", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let links = v["links"].as_object().unwrap();
    assert_eq!(links.len(), 4);
    let xyz = |name: &str| -> Vec<f64> {
        links[name]["xyz"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    // The shoulder turned a quarter: the tool, 1 m out along x, is now along y.
    let tool = xyz("tool");
    assert!(
        tool[0].abs() < 1e-12 && (tool[1] - 1.0).abs() < 1e-12 && (tool[2] - 0.1).abs() < 1e-12,
        "{tool:?}"
    );
    let q: Vec<f64> = links["upper"]["quat_xyzw"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!(
        (q[2] - h).abs() < 1e-12 && (q[3] - h).abs() < 1e-12 && q[0].abs() < 1e-12,
        "{q:?}"
    );
    assert_eq!(xyz("base"), [0.0, 0.0, 0.0]);
}

#[test]
fn inspect_rejects_a_wrong_number_of_values() {
    let file = urdf_file("rejects_a_wr");
    let o = pathmodes(&["inspect", &file, "--q", "0.1"]);
    assert_eq!(o.status.code(), Some(3));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with("Error:")
            && err.contains("1 values")
            && err.contains("2 movable joints (shoulder, wrist)"),
        "{err}"
    );
    let o = pathmodes(&["inspect", &file, "--q", "0.1,abc"]);
    assert_eq!(o.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&o.stderr).contains("\"abc\""));
    let o = pathmodes(&["inspect", "no/such.urdf"]);
    assert_eq!(o.status.code(), Some(4));
}

#[test]
fn inspect_panda_at_the_ready_pose() {
    let urdf = common::data("robots/panda/panda.urdf");
    let urdf = urdf.to_string_lossy().into_owned();
    let o = pathmodes(&[
        "inspect",
        &urdf,
        "--q",
        "0,-0.785,0,-2.356,0,1.571,0.785",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["links"].as_object().unwrap().len(), 13);
    let z = v["links"]["panda_link1"]["xyz"][2].as_f64().unwrap();
    assert!((z - 0.333).abs() < 1e-12);
    let o = pathmodes(&["inspect", &urdf, "--q", "0,0,0"]);
    assert_eq!(o.status.code(), Some(3));
}

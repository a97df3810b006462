//! `pathmodes inspect ROBOT.urdf [--q v1,v2,...] [--json]`: what a URDF contains, and with
//! `--q` where every link is.

use crate::cli::InspectArgs;
use pathmodes::Error;
use pathmodes::robot::{JointKind, LinkGeometry, Robot, forward_kinematics};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::io::Write as _;

/// `pathmodes inspect`.
pub fn inspect(args: InspectArgs) -> anyhow::Result<()> {
    let robot = Robot::from_urdf_file(&args.urdf)?;
    let poses = match &args.q {
        Some(text) => {
            let q = parse_q(text)?;
            if q.len() != robot.dof() {
                return Err(Error::InvalidProblem {
                    message: format!(
                        "--q has {} values, but robot {:?} has {} movable joints ({}), in this order",
                        q.len(),
                        robot.name(),
                        robot.dof(),
                        robot.movable_joint_names().join(", ")
                    ),
                }
                .into());
            }
            robot.check_configuration(&q)?;
            Some(forward_kinematics(&robot, &q))
        }
        None => None,
    };
    let text = if args.json {
        serde_json::to_string_pretty(&as_json(&robot, poses.as_deref()))? + "\n"
    } else {
        text_report(&robot, poses.as_deref())
    };
    // A reader that stops early (`| head`) is not an error.
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

fn parse_q(text: &str) -> Result<Vec<f64>, Error> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    text.split(',')
        .map(|v| {
            v.trim().parse::<f64>().map_err(|_| Error::InvalidProblem {
                message: format!("--q value {:?} is not a number", v.trim()),
            })
        })
        .collect()
}

fn geometry_summary(g: &LinkGeometry) -> String {
    match g {
        LinkGeometry::Box { size } => format!("box {} × {} × {}", size[0], size[1], size[2]),
        LinkGeometry::Cylinder { radius, length } => format!("cylinder r {radius} l {length}"),
        LinkGeometry::Sphere { radius } => format!("sphere r {radius}"),
        LinkGeometry::Capsule { radius, length } => format!("capsule r {radius} l {length}"),
        LinkGeometry::Mesh { path, scale, .. } => {
            let found = if path.is_file() { "" } else { " (missing)" };
            if *scale == [1.0; 3] {
                format!("mesh {}{found}", path.display())
            } else {
                format!("mesh {} scale {:?}{found}", path.display(), scale)
            }
        }
    }
}

fn limits_text(robot: &Robot, j: usize) -> String {
    let joint = &robot.joints()[j];
    let mut s = match (joint.kind, joint.limits) {
        (JointKind::Continuous, _) => "wraps".to_string(),
        (_, Some(l)) => format!("[{}, {}]", l.lower, l.upper),
        _ => String::new(),
    };
    if let Some(m) = joint.mimic {
        s = format!(
            "mimics {} ×{} +{}",
            robot.joints()[m.source].name,
            m.multiplier,
            m.offset
        );
    }
    s
}

fn text_report(robot: &Robot, poses: Option<&[nalgebra::Isometry3<f64>]>) -> String {
    let mut out = String::new();
    macro_rules! line {
        ($($t:tt)*) => {{
            let _ = writeln!(out, $($t)*);
        }};
    }
    line!(
        "robot {:?}: {} links, {} joints, {} movable",
        robot.name(),
        robot.links().len(),
        robot.joints().len(),
        robot.dof()
    );
    line!("movable joints (the order of --q):");
    for (i, &j) in robot.movable_joints().iter().enumerate() {
        let joint = &robot.joints()[j];
        line!(
            "  {i:>2} {:<32} {:<10} {}",
            joint.name,
            joint.kind.as_str(),
            limits_text(robot, j)
        );
    }
    line!("joints:");
    for (j, joint) in robot.joints().iter().enumerate() {
        line!(
            "  {:<32} {:<10} {} -> {} {}",
            joint.name,
            joint.kind.as_str(),
            robot.links()[joint.parent].name,
            robot.links()[joint.child].name,
            limits_text(robot, j)
        );
    }
    line!("links:");
    for (l, link) in robot.links().iter().enumerate() {
        let shapes: Vec<String> = link
            .collisions
            .iter()
            .map(|c| geometry_summary(&c.geometry))
            .collect();
        let pose = poses.map(|p| {
            let t = p[l].translation.vector;
            format!(" at [{:.6}, {:.6}, {:.6}]", t.x, t.y, t.z)
        });
        line!(
            "  {:<32}{} {}",
            link.name,
            pose.unwrap_or_default(),
            if shapes.is_empty() {
                "(no collision geometry)".to_string()
            } else {
                shapes.join("; ")
            }
        );
    }
    out
}

fn as_json(robot: &Robot, poses: Option<&[nalgebra::Isometry3<f64>]>) -> Value {
    let joints: Vec<Value> = robot
        .joints()
        .iter()
        .map(|j| {
            let mut v = json!({
                "name": j.name,
                "type": j.kind.as_str(),
                "parent": robot.links()[j.parent].name,
                "child": robot.links()[j.child].name,
                "movable": j.is_movable(),
            });
            if let Some(l) = j.limits {
                v["limits"] = json!([l.lower, l.upper]);
            }
            if let Some(m) = j.mimic {
                v["mimic"] = json!({"joint": robot.joints()[m.source].name,
                    "multiplier": m.multiplier, "offset": m.offset});
            }
            v
        })
        .collect();
    let mut links = Map::new();
    let mut geometry = Map::new();
    for (l, link) in robot.links().iter().enumerate() {
        if let Some(p) = poses {
            let t = p[l].translation.vector;
            let q = p[l].rotation.coords;
            links.insert(
                link.name.clone(),
                json!({"xyz": [t.x, t.y, t.z], "quat_xyzw": [q.x, q.y, q.z, q.w]}),
            );
        }
        let shapes: Vec<Value> = link
            .collisions
            .iter()
            .map(|c| json!({"kind": c.geometry.kind(), "summary": geometry_summary(&c.geometry)}))
            .collect();
        geometry.insert(link.name.clone(), Value::Array(shapes));
    }
    let mut out = json!({
        "robot": robot.name(),
        "movable_joints": robot.movable_joint_names(),
        "joints": joints,
        "collision": geometry,
    });
    if poses.is_some() {
        out["links"] = Value::Object(links);
    }
    out
}

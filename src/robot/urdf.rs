//! Building a [`Robot`] from a URDF document (parsed by `urdf-rs`).

use super::mesh_path::resolve_mesh_path;
use super::model::{
    Joint, JointKind, JointLimits, Link, LinkCollision, LinkGeometry, Mimic, Robot,
};
use crate::error::{Error, Result};
use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};

impl Robot {
    /// Read the URDF file at `path`; mesh files are resolved against its folder.
    ///
    /// Fails with [`Error::Io`] when the file cannot be read, [`Error::Parse`] when it is
    /// not URDF, and with a robot error ([`Error::MissingLink`],
    /// [`Error::KinematicTree`], [`Error::BadJoint`], [`Error::BadJointReference`]) when
    /// the links and joints do not make one tree of supported joints.
    pub fn from_urdf_file(path: &Path) -> Result<Robot> {
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let base = path.parent().unwrap_or(Path::new("."));
        Self::from_urdf_str(&text, base).map_err(|e| match e {
            Error::Parse { message, .. } => Error::Parse {
                path: path.to_path_buf(),
                message,
            },
            other => other,
        })
    }

    /// Parse URDF text; relative and `package://` mesh paths are resolved against
    /// `base_dir`.
    ///
    /// ```
    /// use pathmodes::robot::{Robot, forward_kinematics};
    /// let urdf = r#"<robot name="two">
    ///   <link name="base"/><link name="arm"/>
    ///   <joint name="j" type="revolute">
    ///     <parent link="base"/><child link="arm"/><origin xyz="0 0 1"/>
    ///     <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    ///   </joint>
    /// </robot>"#;
    /// let robot = Robot::from_urdf_str(urdf, std::path::Path::new(".")).unwrap();
    /// assert_eq!(robot.movable_joint_names(), ["j"]);
    /// let poses = forward_kinematics(&robot, &[0.5]);
    /// assert_eq!(poses[1].translation.vector.z, 1.0);
    /// // A joint naming a link that does not exist is an error that names both.
    /// let bad = urdf.replace(r#"<child link="arm"/>"#, r#"<child link="hand"/>"#);
    /// let e = Robot::from_urdf_str(&bad, std::path::Path::new(".")).unwrap_err();
    /// assert!(e.to_string().contains("\"hand\""), "{e}");
    /// ```
    pub fn from_urdf_str(text: &str, base_dir: &Path) -> Result<Robot> {
        let urdf = urdf_rs::read_from_string(text).map_err(|e| Error::Parse {
            path: PathBuf::from("<urdf>"),
            message: format!("not a usable URDF document: {e}"),
        })?;
        build(&urdf, base_dir)
    }
}

fn build(urdf: &urdf_rs::Robot, base_dir: &Path) -> Result<Robot> {
    let robot = urdf.name.clone();
    let tree_error = |message: String, links: Vec<String>| Error::KinematicTree {
        robot: robot.clone(),
        message,
        links,
    };
    let mut link_index = HashMap::new();
    let mut links = Vec::with_capacity(urdf.links.len());
    for l in &urdf.links {
        if link_index.insert(l.name.clone(), links.len()).is_some() {
            return Err(tree_error(
                format!("link {:?} is defined twice", l.name),
                vec![l.name.clone()],
            ));
        }
        let collisions = l
            .collision
            .iter()
            .map(|c| collision(&robot, &l.name, c, base_dir))
            .collect::<Result<Vec<_>>>()?;
        links.push(Link {
            name: l.name.clone(),
            parent_joint: None,
            child_joints: Vec::new(),
            collisions,
        });
    }
    if links.is_empty() {
        return Err(tree_error("the robot has no links".into(), Vec::new()));
    }
    let mut joint_index = HashMap::new();
    let mut joints = Vec::with_capacity(urdf.joints.len());
    for j in &urdf.joints {
        if joint_index.insert(j.name.clone(), joints.len()).is_some() {
            return Err(bad_joint(&robot, &j.name, "is defined twice".into()));
        }
        let find = |role: &str, name: &str| {
            link_index
                .get(name)
                .copied()
                .ok_or_else(|| Error::MissingLink {
                    robot: robot.clone(),
                    referrer: format!("joint {:?} ({role})", j.name),
                    link: name.to_string(),
                })
        };
        let parent = find("parent", &j.parent.link)?;
        let child = find("child", &j.child.link)?;
        let index = joints.len();
        if let Some(other) = links[child].parent_joint {
            let other: &Joint = &joints[other];
            return Err(tree_error(
                format!(
                    "link {:?} is the child of two joints, {:?} and {:?}",
                    j.child.link, other.name, j.name
                ),
                vec![j.child.link.clone()],
            ));
        }
        links[child].parent_joint = Some(index);
        links[parent].child_joints.push(index);
        joints.push(joint(&robot, j, parent, child)?);
    }
    let roots: Vec<usize> = (0..links.len())
        .filter(|&l| links[l].parent_joint.is_none())
        .collect();
    let names = |ls: &[usize]| {
        ls.iter()
            .map(|&l| links[l].name.clone())
            .collect::<Vec<_>>()
    };
    let root = match roots.as_slice() {
        [root] => *root,
        [] => {
            let all = names(&(0..links.len()).collect::<Vec<_>>());
            return Err(tree_error(
                "every link is some joint's child, so the joints form a cycle".into(),
                all,
            ));
        }
        several => {
            return Err(tree_error(
                format!(
                    "{} links are no joint's child ({}): the robot is disconnected, with several roots",
                    several.len(),
                    names(several).join(", ")
                ),
                names(several),
            ));
        }
    };
    // Breadth first from the root: parents before children.
    let mut joint_order = Vec::with_capacity(joints.len());
    let mut reached = vec![false; links.len()];
    reached[root] = true;
    let mut queue = VecDeque::from([root]);
    while let Some(l) = queue.pop_front() {
        for &j in &links[l].child_joints {
            joint_order.push(j);
            let c = joints[j].child;
            reached[c] = true;
            queue.push_back(c);
        }
    }
    let unreached: Vec<usize> = (0..links.len()).filter(|&l| !reached[l]).collect();
    if !unreached.is_empty() {
        return Err(tree_error(
            format!(
                "links {} are not reachable from the root {:?}: their joints form a cycle",
                names(&unreached).join(", "),
                links[root].name
            ),
            names(&unreached),
        ));
    }
    let mut movable = Vec::new();
    for (i, j) in urdf.joints.iter().enumerate() {
        let moves = joints[i].kind != JointKind::Fixed;
        if moves && j.mimic.is_none() {
            joints[i].variable = Some(movable.len());
            movable.push(i);
        }
    }
    resolve_mimics(&robot, urdf, &joint_index, &mut joints)?;
    Ok(Robot {
        name: robot,
        links,
        joints,
        root,
        joint_order,
        movable,
        base_dir: base_dir.to_path_buf(),
    })
}

fn bad_joint(robot: &str, joint: &str, message: String) -> Error {
    Error::BadJoint {
        robot: robot.to_string(),
        joint: joint.to_string(),
        message,
    }
}

/// The pose of a URDF `<origin>`: `Rz(yaw)·Ry(pitch)·Rx(roll)` then the translation.
pub(crate) fn isometry(pose: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = *pose.xyz;
    let [r, p, w] = *pose.rpy;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, p, w),
    )
}

fn joint(robot: &str, j: &urdf_rs::Joint, parent: usize, child: usize) -> Result<Joint> {
    use urdf_rs::JointType as T;
    let kind = match j.joint_type {
        T::Revolute => JointKind::Revolute,
        T::Continuous => JointKind::Continuous,
        T::Prismatic => JointKind::Prismatic,
        T::Fixed => JointKind::Fixed,
        ref other => {
            return Err(bad_joint(
                robot,
                &j.name,
                format!(
                    "type {other:?} is not supported (revolute, continuous, prismatic, fixed are)"
                ),
            ));
        }
    };
    let origin = isometry(&j.origin);
    if !origin.translation.vector.iter().all(|c| c.is_finite())
        || !origin.rotation.coords.iter().all(|c| c.is_finite())
    {
        return Err(bad_joint(robot, &j.name, "origin is not finite".into()));
    }
    let raw = Vector3::from(*j.axis.xyz);
    let axis = match Unit::try_new(raw, 1e-12) {
        Some(a) if raw.iter().all(|c| c.is_finite()) => a,
        _ if kind == JointKind::Fixed => Vector3::x_axis(),
        _ => {
            return Err(bad_joint(
                robot,
                &j.name,
                format!("axis {:?} is zero or not finite", *j.axis.xyz),
            ));
        }
    };
    let limits = match kind {
        JointKind::Revolute | JointKind::Prismatic => {
            let (lower, upper) = (j.limit.lower, j.limit.upper);
            if !(lower.is_finite() && upper.is_finite() && lower <= upper) {
                return Err(bad_joint(
                    robot,
                    &j.name,
                    format!("limits [{lower}, {upper}] need finite numbers with lower ≤ upper"),
                ));
            }
            Some(JointLimits { lower, upper })
        }
        _ => None,
    };
    Ok(Joint {
        name: j.name.clone(),
        kind,
        parent,
        child,
        origin,
        axis,
        limits,
        mimic: None,
        variable: None,
    })
}

/// Point every moving mimic joint at the movable joint it follows (through chains of
/// mimics, multiplying the factors). A mimic tag on a fixed joint is ignored.
fn resolve_mimics(
    robot: &str,
    urdf: &urdf_rs::Robot,
    index: &HashMap<String, usize>,
    joints: &mut [Joint],
) -> Result<()> {
    for (i, j) in urdf.joints.iter().enumerate() {
        if joints[i].kind == JointKind::Fixed || j.mimic.is_none() {
            continue;
        }
        let (mut multiplier, mut offset) = (1.0, 0.0);
        let mut at = i;
        for _ in 0..=urdf.joints.len() {
            let Some(m) = &urdf.joints[at].mimic else {
                break;
            };
            let referrer = format!("the mimic tag of joint {:?}", urdf.joints[at].name);
            let bad = |problem: &str| Error::BadJointReference {
                robot: robot.to_string(),
                referrer: referrer.clone(),
                joint: m.joint.clone(),
                problem: problem.to_string(),
            };
            let source = *index
                .get(&m.joint)
                .ok_or_else(|| bad("which is not defined"))?;
            if joints[source].kind == JointKind::Fixed {
                return Err(bad("which is fixed"));
            }
            let (a, b) = (m.multiplier.unwrap_or(1.0), m.offset.unwrap_or(0.0));
            if !(a.is_finite() && b.is_finite()) {
                return Err(bad("with a non-finite multiplier or offset"));
            }
            // position(at) = a·position(source) + b, and position(i) = multiplier·position(at) + offset.
            offset += multiplier * b;
            multiplier *= a;
            at = source;
        }
        let Some(variable) = joints[at].variable else {
            return Err(bad_joint(
                robot,
                &j.name,
                "its mimic tags form a cycle".into(),
            ));
        };
        joints[i].mimic = Some(Mimic {
            source: at,
            variable,
            multiplier,
            offset,
        });
    }
    Ok(())
}

fn collision(
    robot: &str,
    link: &str,
    c: &urdf_rs::Collision,
    base_dir: &Path,
) -> Result<LinkCollision> {
    use urdf_rs::Geometry as G;
    let geometry = match &c.geometry {
        G::Box { size } => LinkGeometry::Box { size: **size },
        G::Cylinder { radius, length } => LinkGeometry::Cylinder {
            radius: *radius,
            length: *length,
        },
        G::Capsule { radius, length } => LinkGeometry::Capsule {
            radius: *radius,
            length: *length,
        },
        G::Sphere { radius } => LinkGeometry::Sphere { radius: *radius },
        G::Mesh { filename, scale } => LinkGeometry::Mesh {
            filename: filename.clone(),
            path: resolve_mesh_path(filename, base_dir),
            scale: scale.map_or([1.0; 3], |s| *s),
        },
    };
    let origin = isometry(&c.origin);
    if !origin.translation.vector.iter().all(|v| v.is_finite()) {
        return Err(Error::Shape {
            what: format!("robot {robot:?} link {link:?}"),
            message: "a collision origin is not finite".into(),
        });
    }
    Ok(LinkCollision {
        name: c.name.clone(),
        origin,
        geometry,
    })
}

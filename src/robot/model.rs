//! [`Robot`]: an immutable kinematic tree kept as an arena of links and joints.

use nalgebra::{Isometry3, Unit, Vector3};
use std::path::{Path, PathBuf};

/// The kind of a joint, with what moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Turns about its axis, between limits.
    Revolute,
    /// Turns about its axis without limits (its angle wraps at ±π).
    Continuous,
    /// Slides along its axis, between limits.
    Prismatic,
    /// Does not move.
    Fixed,
}

impl JointKind {
    /// The URDF spelling (`"revolute"`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        }
    }
}

/// Position limits of a revolute or prismatic joint (radians or metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// Lowest position.
    pub lower: f64,
    /// Highest position.
    pub upper: f64,
}

/// A joint whose position follows another's: `position = multiplier · source + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mimic {
    /// Index (in [`Robot::joints`]) of the movable joint it follows.
    pub source: usize,
    /// The source's index in a configuration vector.
    pub variable: usize,
    /// Factor on the source's position.
    pub multiplier: f64,
    /// Added to the product.
    pub offset: f64,
}

/// Where a collision shape's geometry comes from, as written in the URDF.
#[derive(Clone, Debug, PartialEq)]
pub enum LinkGeometry {
    /// A box with edge lengths `size` (URDF `<box size>`), centred on its frame.
    Box {
        /// Edge lengths along x, y, z.
        size: [f64; 3],
    },
    /// A cylinder along its frame's z axis, centred on it.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Full length along z.
        length: f64,
    },
    /// A ball.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A capsule along z (urdf-rs extension).
    Capsule {
        /// Radius.
        radius: f64,
        /// Length of the cylindrical part.
        length: f64,
    },
    /// A mesh file, resolved to a path on disk.
    Mesh {
        /// The file name as written in the URDF.
        filename: String,
        /// The file it resolves to (see [`crate::robot::resolve_mesh_path`]).
        path: PathBuf,
        /// Scale per axis.
        scale: [f64; 3],
    },
}

impl LinkGeometry {
    /// A short kind name (`"box"`, `"mesh"`, ...).
    pub fn kind(&self) -> &'static str {
        match self {
            LinkGeometry::Box { .. } => "box",
            LinkGeometry::Cylinder { .. } => "cylinder",
            LinkGeometry::Sphere { .. } => "sphere",
            LinkGeometry::Capsule { .. } => "capsule",
            LinkGeometry::Mesh { .. } => "mesh",
        }
    }
}

/// One `<collision>` element of a link: a geometry at a pose in the link frame.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkCollision {
    /// The element's `name`, if any.
    pub name: Option<String>,
    /// Pose of the geometry in the link frame.
    pub origin: Isometry3<f64>,
    /// The geometry.
    pub geometry: LinkGeometry,
}

/// A link: a rigid frame of the robot, with its collision geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// The link's name.
    pub name: String,
    /// The joint whose child this link is (`None` for the root).
    pub parent_joint: Option<usize>,
    /// The joints whose parent this link is, in URDF order.
    pub child_joints: Vec<usize>,
    /// The `<collision>` elements, in URDF order.
    pub collisions: Vec<LinkCollision>,
}

/// A joint between a parent and a child link.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The joint's name.
    pub name: String,
    /// What kind of motion it allows.
    pub kind: JointKind,
    /// Index of the parent link.
    pub parent: usize,
    /// Index of the child link.
    pub child: usize,
    /// Pose of the joint frame in the parent link's frame (URDF `<origin>`).
    pub origin: Isometry3<f64>,
    /// The unit axis of motion in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// Position limits (revolute, prismatic); `None` for continuous and fixed joints.
    pub limits: Option<JointLimits>,
    /// For a mimic joint, the joint it follows.
    pub mimic: Option<Mimic>,
    /// For a movable joint, its index in [`Robot::movable_joints`] (the index of its
    /// value in a configuration vector).
    pub variable: Option<usize>,
}

impl Joint {
    /// Whether the joint has a value of its own in a configuration vector: revolute,
    /// continuous or prismatic, and not a mimic joint.
    pub fn is_movable(&self) -> bool {
        self.variable.is_some()
    }
}

/// An immutable kinematic tree: links and joints in URDF order, one root, and the links
/// in an order where every parent comes before its children.
///
/// Build one with [`Robot::from_urdf_file`] or [`Robot::from_urdf_str`]; compute link
/// poses with [`forward_kinematics`](crate::robot::forward_kinematics).
#[derive(Clone, Debug)]
pub struct Robot {
    pub(crate) name: String,
    pub(crate) links: Vec<Link>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) root: usize,
    /// Joints in an order where a joint's parent link is placed before its child.
    pub(crate) joint_order: Vec<usize>,
    pub(crate) movable: Vec<usize>,
    pub(crate) base_dir: PathBuf,
}

impl Robot {
    /// The robot's name (URDF `<robot name>`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The links, in URDF order; link poses from forward kinematics use the same indices.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The joints, in URDF order.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Index of the root link (the one that is no joint's child).
    pub fn root(&self) -> usize {
        self.root
    }

    /// The joints in tree order: every joint comes after the joint of its parent link.
    pub fn joint_order(&self) -> &[usize] {
        &self.joint_order
    }

    /// The joints that have a value in a configuration vector — revolute, continuous and
    /// prismatic, not mimic — as indices into [`Robot::joints`], in URDF file order. A
    /// configuration `q` of [`forward_kinematics`](crate::robot::forward_kinematics) has
    /// one value per entry, in this order.
    pub fn movable_joints(&self) -> &[usize] {
        &self.movable
    }

    /// Number of movable joints (the length of a configuration vector).
    pub fn dof(&self) -> usize {
        self.movable.len()
    }

    /// The folder mesh paths were resolved against.
    pub fn base_dir(&self) -> &Path {
        &self.base_dir
    }

    /// Index of the link called `name`.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Index of the joint called `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// The link called `name`.
    pub fn link(&self, name: &str) -> Option<&Link> {
        self.links.iter().find(|l| l.name == name)
    }

    /// The joint called `name`.
    pub fn joint(&self, name: &str) -> Option<&Joint> {
        self.joints.iter().find(|j| j.name == name)
    }

    /// The parent link of link `link` (`None` for the root).
    pub fn parent_link(&self, link: usize) -> Option<usize> {
        self.links[link].parent_joint.map(|j| self.joints[j].parent)
    }

    /// The link nearest to `link` on its way to the root that is attached to its parent
    /// by a moving joint (or the root): links joined by fixed joints move as one body.
    pub fn rigid_body_of(&self, mut link: usize) -> usize {
        while let Some(j) = self.links[link].parent_joint {
            if self.joints[j].kind != JointKind::Fixed {
                break;
            }
            link = self.joints[j].parent;
        }
        link
    }

    /// The names of the movable joints, in configuration order.
    pub fn movable_joint_names(&self) -> Vec<&str> {
        self.movable
            .iter()
            .map(|&j| self.joints[j].name.as_str())
            .collect()
    }

    /// `base` (a full configuration) with the joints called `names[k]` set to
    /// `positions[k]`, as in a MoveIt joint state. Names of fixed and mimic joints are
    /// skipped (they have no value of their own: the shared Panda's fingers are fixed);
    /// an unknown name or a count mismatch is an error.
    ///
    /// ```
    /// use pathmodes::robot::Robot;
    /// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
    ///   <joint name="turn" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <joint name="weld" type="fixed"><parent link="b"/><child link="c"/></joint></robot>"#;
    /// let robot = Robot::from_urdf_str(urdf, std::path::Path::new(".")).unwrap();
    /// let names = ["weld".to_string(), "turn".to_string()];
    /// let q = robot.configuration_from_pairs(&names, &[0.3, 1.5], &[0.0]).unwrap();
    /// assert_eq!(q, [1.5]);
    /// assert!(robot.configuration_from_pairs(&["elbow".to_string()], &[1.0], &[0.0]).is_err());
    /// ```
    pub fn configuration_from_pairs(
        &self,
        names: &[String],
        positions: &[f64],
        base: &[f64],
    ) -> crate::Result<Vec<f64>> {
        self.check_configuration(base)?;
        if names.len() != positions.len() {
            return Err(crate::Error::InvalidProblem {
                message: format!(
                    "a joint state with {} names and {} positions",
                    names.len(),
                    positions.len()
                ),
            });
        }
        let mut q = base.to_vec();
        for (name, &x) in names.iter().zip(positions) {
            let joint = self
                .joint(name)
                .ok_or_else(|| crate::Error::BadJointReference {
                    robot: self.name.clone(),
                    referrer: "the joint state".into(),
                    joint: name.clone(),
                    problem: "which is not defined".into(),
                })?;
            if let Some(v) = joint.variable {
                if !x.is_finite() {
                    return Err(crate::Error::InvalidProblem {
                        message: format!("joint {name:?} has the non-finite position {x}"),
                    });
                }
                q[v] = x;
            }
        }
        Ok(q)
    }

    /// A configuration with every movable joint at zero, clamped into its limits.
    pub fn neutral_configuration(&self) -> Vec<f64> {
        self.movable
            .iter()
            .map(|&j| match self.joints[j].limits {
                Some(l) => 0.0f64.clamp(l.lower, l.upper),
                None => 0.0,
            })
            .collect()
    }
}

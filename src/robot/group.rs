//! [`ArmGroup`]: the joints a planner moves, its tips, and the link whose position stands
//! for the arm in results (the first tip).

use super::model::Robot;
use super::srdf::Srdf;
use crate::error::{Error, Result};

/// A planning group: movable joints of a robot (the coordinates of an
/// [`Arm`](crate::space::Arm) state, in this order) and its tip links (one per chain:
/// a dual arm has two).
///
/// ```
/// use pathmodes::robot::{ArmGroup, Robot, Srdf};
/// let urdf = r#"<robot name="r">
///   <link name="base"/><link name="upper"/><link name="tool"/><link name="finger"/>
///   <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
///     <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
///   <joint name="wrist" type="continuous"><parent link="upper"/><child link="tool"/>
///     <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
///   <joint name="grip" type="prismatic"><parent link="tool"/><child link="finger"/>
///     <axis xyz="1 0 0"/><limit lower="0" upper="0.1" effort="1" velocity="1"/></joint>
/// </robot>"#;
/// let robot = Robot::from_urdf_str(urdf, std::path::Path::new(".")).unwrap();
/// let srdf = Srdf::parse(r#"<robot name="r">
///   <group name="arm"><chain base_link="base" tip_link="tool"/></group></robot>"#,
///   std::path::Path::new("r.srdf")).unwrap();
/// let arm = ArmGroup::from_srdf(&robot, &srdf, "arm").unwrap();
/// assert_eq!(arm.joint_names(&robot), ["shoulder", "wrist"]);
/// assert_eq!(robot.links()[arm.tip].name, "tool");
/// assert_eq!(arm.tips, [arm.tip]);
/// assert_eq!(ArmGroup::all(&robot).joint_names(&robot), ["shoulder", "wrist", "grip"]);
/// let hand = ArmGroup::from_joint_names(&robot, &["grip"]).unwrap();
/// assert_eq!(robot.links()[hand.tip].name, "finger");
/// assert!(ArmGroup::from_srdf(&robot, &srdf, "legs").is_err());
/// assert!(ArmGroup::from_joint_names(&robot, &["elbow"]).is_err());
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArmGroup {
    /// The group's name (`"all"` for every movable joint, `"joints"` for a list).
    pub name: String,
    /// The group's joints, as indices into [`Robot::joints`], in state order.
    pub joints: Vec<usize>,
    /// The link whose world position is the arm's point in results (the first of
    /// `tips`, unless a problem file names another).
    pub tip: usize,
    /// Every tip link of the group: the tip link of each chain in the SRDF's order
    /// (subgroups included), or the one tip of a group without chains.
    pub tips: Vec<usize>,
}

impl ArmGroup {
    /// Every movable joint, in URDF order; the tip is the child link of the last one
    /// (the root when there is none).
    pub fn all(robot: &Robot) -> ArmGroup {
        let joints = robot.movable_joints().to_vec();
        let tip = tip_of(robot, &joints);
        ArmGroup {
            name: "all".into(),
            tip,
            tips: vec![tip],
            joints,
        }
    }

    /// The movable joints called `names`, in that order; the tip is the child link of the
    /// one deepest in the tree (the last in tree order).
    pub fn from_joint_names<S: AsRef<str>>(robot: &Robot, names: &[S]) -> Result<ArmGroup> {
        let mut joints = Vec::with_capacity(names.len());
        for name in names {
            let name = name.as_ref();
            let j = movable_joint(robot, name, "the planning group")?;
            if joints.contains(&j) {
                return Err(Error::BadJointReference {
                    robot: robot.name().into(),
                    referrer: "the planning group".into(),
                    joint: name.into(),
                    problem: "twice".into(),
                });
            }
            joints.push(j);
        }
        if joints.is_empty() {
            return Err(Error::InvalidProblem {
                message: "a planning group needs at least one joint".into(),
            });
        }
        let tip = tip_of(robot, &joints);
        Ok(ArmGroup {
            name: "joints".into(),
            tip,
            tips: vec![tip],
            joints,
        })
    }

    /// The SRDF group `name` with MoveIt's rules: a chain contributes the joints from its
    /// base link to its tip link (and the base link's parent joint), a link its parent
    /// joint, a joint itself, a subgroup all of its own. Of these, the movable joints are
    /// the group's, in URDF order. The tips are the tip links of the group's chains (a
    /// dual arm's two hands), or else the child link of its deepest joint; the first is
    /// the arm's point in results.
    pub fn from_srdf(robot: &Robot, srdf: &Srdf, name: &str) -> Result<ArmGroup> {
        let mut joints = Vec::new();
        let mut tips = Vec::new();
        collect(robot, srdf, name, &mut joints, &mut tips, 0)?;
        let mut movable: Vec<usize> = joints
            .into_iter()
            .filter(|&j| robot.joints()[j].is_movable())
            .collect();
        movable.sort_by_key(|&j| robot.joints()[j].variable);
        movable.dedup();
        if movable.is_empty() {
            return Err(Error::InvalidProblem {
                message: format!(
                    "SRDF group {name:?} of robot {:?} has no movable joints",
                    robot.name()
                ),
            });
        }
        if tips.is_empty() {
            tips.push(tip_of(robot, &movable));
        }
        Ok(ArmGroup {
            name: name.into(),
            tip: tips[0],
            tips,
            joints: movable,
        })
    }

    /// The names of the group's joints, in state order.
    pub fn joint_names<'r>(&self, robot: &'r Robot) -> Vec<&'r str> {
        self.joints
            .iter()
            .map(|&j| robot.joints()[j].name.as_str())
            .collect()
    }

    /// The configuration-vector index of each of the group's joints, in state order.
    pub fn variables(&self, robot: &Robot) -> Vec<usize> {
        self.joints
            .iter()
            .filter_map(|&j| robot.joints()[j].variable)
            .collect()
    }
}

fn movable_joint(robot: &Robot, name: &str, referrer: &str) -> Result<usize> {
    let bad = |problem: &str| Error::BadJointReference {
        robot: robot.name().into(),
        referrer: referrer.into(),
        joint: name.into(),
        problem: problem.into(),
    };
    let j = robot.joint_index(name).ok_or_else(|| {
        bad(&format!(
            "which is not defined; movable joints: {}",
            robot.movable_joint_names().join(", ")
        ))
    })?;
    if !robot.joints()[j].is_movable() {
        return Err(bad("which is fixed or a mimic joint, not a movable one"));
    }
    Ok(j)
}

/// The child link of the joint deepest in tree order among `joints`.
fn tip_of(robot: &Robot, joints: &[usize]) -> usize {
    robot
        .joint_order()
        .iter()
        .rev()
        .find(|j| joints.contains(j))
        .map_or(robot.root(), |&j| robot.joints()[j].child)
}

fn collect(
    robot: &Robot,
    srdf: &Srdf,
    name: &str,
    joints: &mut Vec<usize>,
    tips: &mut Vec<usize>,
    depth: usize,
) -> Result<()> {
    let group = srdf.group(name).ok_or_else(|| Error::UnknownGroup {
        robot: robot.name().into(),
        group: name.into(),
        known: srdf.group_names(),
    })?;
    if depth > srdf.groups.len() {
        return Err(Error::InvalidProblem {
            message: format!("SRDF group {name:?} includes itself through its subgroups"),
        });
    }
    let referrer = format!("SRDF group {name:?}");
    let link = |l: &str| {
        robot.link_index(l).ok_or_else(|| Error::MissingLink {
            robot: robot.name().into(),
            referrer: referrer.clone(),
            link: l.into(),
        })
    };
    for (base, tip_name) in &group.chains {
        let (base, end) = (link(base)?, link(tip_name)?);
        let mut at = end;
        while at != base {
            let Some(j) = robot.links()[at].parent_joint else {
                return Err(Error::InvalidProblem {
                    message: format!(
                        "{referrer}: link {tip_name:?} does not lie below link {:?}",
                        robot.links()[base].name
                    ),
                });
            };
            joints.push(j);
            at = robot.joints()[j].parent;
        }
        joints.extend(robot.links()[base].parent_joint);
        if !tips.contains(&end) {
            tips.push(end);
        }
    }
    for l in &group.links {
        joints.extend(robot.links()[link(l)?].parent_joint);
    }
    for j in &group.joints {
        let index = robot
            .joint_index(j)
            .ok_or_else(|| Error::BadJointReference {
                robot: robot.name().into(),
                referrer: referrer.clone(),
                joint: j.clone(),
                problem: "which is not defined".into(),
            })?;
        joints.push(index);
    }
    for sub in &group.subgroups {
        collect(robot, srdf, sub, joints, tips, depth + 1)?;
    }
    Ok(())
}

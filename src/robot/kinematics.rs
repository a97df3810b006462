//! Forward kinematics: a pure function from a configuration to every link's pose.

use super::model::{Joint, JointKind, Robot};
use crate::error::{Error, Result};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

/// The world pose of every link (indexed as [`Robot::links`]) at configuration `q`, with
/// the root link at the identity.
///
/// `q` holds one value per movable joint, in the order of [`Robot::movable_joints`]
/// (URDF file order): radians for revolute and continuous joints, metres for prismatic
/// ones. Mimic joints take `multiplier · q[source] + offset`. Limits are not applied.
///
/// # Panics
/// When `q.len() != robot.dof()`; check user input with [`Robot::check_configuration`].
///
/// ```
/// use pathmodes::robot::{Robot, forward_kinematics};
/// let urdf = r#"<robot name="r">
///   <link name="a"/><link name="b"/><link name="c"/>
///   <joint name="turn" type="continuous">
///     <parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
///   </joint>
///   <joint name="reach" type="fixed">
///     <parent link="b"/><child link="c"/><origin xyz="1 0 0"/>
///   </joint>
/// </robot>"#;
/// let robot = Robot::from_urdf_str(urdf, std::path::Path::new(".")).unwrap();
/// let poses = forward_kinematics(&robot, &[std::f64::consts::FRAC_PI_2]);
/// let c = poses[robot.link_index("c").unwrap()].translation.vector;
/// assert!(c.x.abs() < 1e-12 && (c.y - 1.0).abs() < 1e-12);
/// ```
pub fn forward_kinematics(robot: &Robot, q: &[f64]) -> Vec<Isometry3<f64>> {
    let mut poses = Vec::with_capacity(robot.links.len());
    forward_kinematics_into(robot, q, &mut poses);
    poses
}

/// [`forward_kinematics`] into `poses` (resized to the number of links), allocating
/// nothing once `poses` has the capacity.
///
/// # Panics
/// When `q.len() != robot.dof()`.
pub fn forward_kinematics_into(robot: &Robot, q: &[f64], poses: &mut Vec<Isometry3<f64>>) {
    assert_eq!(
        q.len(),
        robot.movable.len(),
        "forward kinematics of robot {:?}: {} values for {} movable joints",
        robot.name,
        q.len(),
        robot.movable.len()
    );
    poses.clear();
    poses.resize(robot.links.len(), Isometry3::identity());
    for &j in &robot.joint_order {
        let joint = &robot.joints[j];
        let local = joint_transform(joint, joint_position(joint, q));
        poses[joint.child] = poses[joint.parent] * local;
    }
}

/// The position of `joint` at configuration `q` (0 for fixed joints).
#[inline]
pub fn joint_position(joint: &Joint, q: &[f64]) -> f64 {
    match (joint.variable, joint.mimic) {
        (Some(v), _) => q[v],
        (None, Some(m)) => m.multiplier * q[m.variable] + m.offset,
        (None, None) => 0.0,
    }
}

/// The pose of `joint`'s child frame in its parent link's frame at `position`.
#[inline]
pub fn joint_transform(joint: &Joint, position: f64) -> Isometry3<f64> {
    match joint.kind {
        JointKind::Fixed => joint.origin,
        JointKind::Revolute | JointKind::Continuous => Isometry3::from_parts(
            joint.origin.translation,
            joint.origin.rotation * UnitQuaternion::from_axis_angle(&joint.axis, position),
        ),
        JointKind::Prismatic => {
            let shift = joint.origin.rotation * (joint.axis.into_inner() * position);
            Isometry3::from_parts(
                Translation3::from(joint.origin.translation.vector + shift),
                joint.origin.rotation,
            )
        }
    }
}

impl Robot {
    /// `Ok` when `q` has one finite value per movable joint; else an error naming the
    /// count or the joint.
    pub fn check_configuration(&self, q: &[f64]) -> Result<()> {
        if q.len() != self.movable.len() {
            return Err(Error::Dimension {
                what: "configuration".into(),
                space: format!(
                    "robot {:?} (movable joints: {})",
                    self.name,
                    self.movable_joint_names().join(", ")
                ),
                expected: self.movable.len(),
                got: q.len(),
            });
        }
        if let Some(i) = q.iter().position(|v| !v.is_finite()) {
            return Err(Error::InvalidProblem {
                message: format!(
                    "joint {:?} has the non-finite value {}",
                    self.joints[self.movable[i]].name, q[i]
                ),
            });
        }
        Ok(())
    }
}

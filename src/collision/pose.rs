//! Poses: [`PoseSpec`] as written in problem files, [`RigidPose`] as used in `f64`
//! planning math, and the one conversion to parry's `f32` [`Pose`].

use super::rotation::{self, Quat};
use crate::error::{Error, Result};
use parry3d::math::{Pose, Rotation, Vector};
use serde::{Deserialize, Serialize};

/// A pose as written in problem files: a position `xyz` and at most one of `rpy` (URDF
/// roll–pitch–yaw, radians) or `quat_xyzw` (any non-zero quaternion; a non-unit one is
/// normalized with a note). Missing parts are zero / the identity.
///
/// ```
/// use pathmodes::collision::PoseSpec;
/// let p: PoseSpec = toml::from_str("xyz = [1, 2, 3]\nquat_xyzw = [0, 0, 0, 2]").unwrap();
/// let (pose, note) = p.resolve("wall").unwrap();
/// assert_eq!(pose.translation, [1.0, 2.0, 3.0]);
/// assert_eq!(pose.rotation, [0.0, 0.0, 0.0, 1.0]);
/// assert!(note.unwrap().contains("normalized"));
/// // Both rotations, a zero quaternion and unknown keys are rejected.
/// let both: PoseSpec = toml::from_str("rpy = [0, 0, 1]\nquat_xyzw = [0, 0, 0, 1]").unwrap();
/// assert!(both.resolve("wall").is_err());
/// let zero: PoseSpec = toml::from_str("quat_xyzw = [0, 0, 0, 0]").unwrap();
/// assert!(zero.resolve("wall").is_err());
/// assert!(toml::from_str::<PoseSpec>("xyz = [0, 0, 0]\nrot = 1").is_err());
/// ```
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseSpec {
    /// Position.
    #[serde(default)]
    pub xyz: [f64; 3],
    /// Roll, pitch, yaw in radians (URDF convention: `Rz(yaw)·Ry(pitch)·Rx(roll)`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy: Option<[f64; 3]>,
    /// Orientation as a quaternion `[x, y, z, w]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quat_xyzw: Option<[f64; 4]>,
}

impl PoseSpec {
    /// The pose at `xyz` with orientation `quat_xyzw`.
    pub fn from_quat(xyz: [f64; 3], quat_xyzw: [f64; 4]) -> Self {
        Self {
            xyz,
            rpy: None,
            quat_xyzw: Some(quat_xyzw),
        }
    }

    /// The pose this spec stands for, and a note when its quaternion had to be
    /// normalized. `what` names the shape in error messages.
    pub fn resolve(&self, what: &str) -> Result<(RigidPose, Option<String>)> {
        let bad = |message: String| Error::Shape {
            what: what.to_string(),
            message,
        };
        if self.xyz.iter().any(|c| !c.is_finite()) {
            return Err(bad(format!("pose xyz {:?} is not finite", self.xyz)));
        }
        let (rotation, note) = match (self.rpy, self.quat_xyzw) {
            (Some(_), Some(_)) => {
                return Err(bad("pose has both rpy and quat_xyzw; give one".into()));
            }
            (None, None) => (rotation::IDENTITY, None),
            (Some(rpy), None) => {
                if rpy.iter().any(|c| !c.is_finite()) {
                    return Err(bad(format!("pose rpy {rpy:?} is not finite")));
                }
                (rotation::from_rpy(rpy), None)
            }
            (None, Some(q)) => {
                let unit = rotation::normalized(&q).ok_or_else(|| {
                    bad(format!(
                        "pose quat_xyzw {q:?} is zero or not finite; the identity is [0, 0, 0, 1]"
                    ))
                })?;
                let n = rotation::norm(&q);
                let note = ((n - 1.0).abs() > 1e-6).then(|| {
                    format!("{what}: quaternion {q:?} has norm {n}; normalized to {unit:?}")
                });
                (unit, note)
            }
        };
        Ok((
            RigidPose {
                translation: self.xyz,
                rotation,
            },
            note,
        ))
    }
}

/// A rigid transformation in `f64`: `x ↦ rotation · x + translation`.
///
/// ```
/// use pathmodes::collision::RigidPose;
/// use pathmodes::collision::rotation::from_rpy;
/// let a = RigidPose { translation: [1.0, 0.0, 0.0], rotation: from_rpy([0.0, 0.0, 1.0]) };
/// let b = a.compose(&a.inverse());
/// assert!(b.translation.iter().all(|c| c.abs() < 1e-15));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidPose {
    /// Translation.
    pub translation: [f64; 3],
    /// Rotation, a unit quaternion `[x, y, z, w]`.
    pub rotation: Quat,
}

impl Default for RigidPose {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl RigidPose {
    /// The identity.
    pub const IDENTITY: Self = Self {
        translation: [0.0; 3],
        rotation: rotation::IDENTITY,
    };

    /// `self ∘ other`: apply `other`, then `self`.
    pub fn compose(&self, other: &RigidPose) -> RigidPose {
        let t = self.transform_point(other.translation);
        RigidPose {
            translation: t,
            rotation: rotation::mul(&self.rotation, &other.rotation),
        }
    }

    /// The inverse transformation.
    pub fn inverse(&self) -> RigidPose {
        let r = rotation::conjugate(&self.rotation);
        let t = rotation::rotate(&r, self.translation).map(|c| -c);
        RigidPose {
            translation: t,
            rotation: r,
        }
    }

    /// Apply the transformation to a point.
    pub fn transform_point(&self, p: [f64; 3]) -> [f64; 3] {
        let r = rotation::rotate(&self.rotation, p);
        [
            r[0] + self.translation[0],
            r[1] + self.translation[1],
            r[2] + self.translation[2],
        ]
    }

    /// This pose as a [`PoseSpec`] with a quaternion.
    pub fn to_spec(&self) -> PoseSpec {
        PoseSpec::from_quat(self.translation, self.rotation)
    }

    /// The pose in parry's `f32` types (the collision boundary).
    pub fn to_parry(&self) -> Pose {
        to_parry(self.translation, &self.rotation)
    }
}

/// A parry `f32` pose from an `f64` position and unit quaternion `[x, y, z, w]`.
pub fn to_parry(t: [f64; 3], q: &Quat) -> Pose {
    let rotation = Rotation::from_xyzw(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32);
    Pose::from_parts(
        Vector::new(t[0] as f32, t[1] as f32, t[2] as f32),
        rotation.normalize(),
    )
}

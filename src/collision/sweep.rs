//! The rigid motion of a body along one segment of an SE(2)/SE(3) path, as parry's
//! [`NonlinearRigidMotion`], and a box around the space a shape sweeps along it.
//!
//! The segment from pose `a` to pose `b` moves the body origin on the straight line from
//! `a` to `b` while the orientation turns at a constant rate about a fixed world axis
//! through the moving origin (the shortest rotation, i.e. slerp) — exactly the
//! interpolation of [`Se2`](crate::space::Se2) and [`Se3`](crate::space::Se3), and
//! exactly parry's constant-velocity motion over the time interval `[0, 1]`.

use super::RigidPose;
use super::pose::to_parry;
use super::rotation;
use parry3d::bounding_volume::{Aabb, BoundingVolume};
use parry3d::math::{Pose, Vector};
use parry3d::query::NonlinearRigidMotion;
use parry3d::shape::{Shape, SupportMap};

/// The motion of a body from pose `a` (at time 0) to pose `b` (at time 1).
///
/// ```
/// use pathmodes::collision::{RigidPose, sweep::BodyMotion};
/// use pathmodes::collision::rotation::from_rpy;
/// let a = RigidPose { translation: [0.0, 0.0, 0.0], rotation: from_rpy([0.0, 0.0, 0.0]) };
/// let b = RigidPose { translation: [2.0, 0.0, 0.0], rotation: from_rpy([0.0, 0.0, 1.0]) };
/// let m = BodyMotion::between(&a, &b);
/// assert!((m.angle() - 1.0).abs() < 1e-12);
/// // parry's motion of a part at the body origin ends at b.
/// let part = m.part_motion(&parry3d::math::Pose::IDENTITY);
/// let end = part.position_at_time(1.0);
/// assert!((end.translation.x - 2.0).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct BodyMotion {
    start: Pose,
    linvel: Vector,
    angvel: Vector,
    angle: f64,
    end: Pose,
}

impl BodyMotion {
    /// The motion from `a` to `b` by the shortest rotation.
    pub fn between(a: &RigidPose, b: &RigidPose) -> Self {
        let w = rotation::rotation_vector(&a.rotation, &b.rotation);
        let d = [
            b.translation[0] - a.translation[0],
            b.translation[1] - a.translation[1],
            b.translation[2] - a.translation[2],
        ];
        Self {
            start: to_parry(a.translation, &a.rotation),
            linvel: Vector::new(d[0] as f32, d[1] as f32, d[2] as f32),
            angvel: Vector::new(w[0] as f32, w[1] as f32, w[2] as f32),
            angle: (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt(),
            end: to_parry(b.translation, &b.rotation),
        }
    }

    /// The rotation angle of the motion, in `[0, π]`.
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// The motion of a part whose frame is at `local` in the body frame.
    pub fn part_motion(&self, local: &Pose) -> NonlinearRigidMotion {
        // The body origin, in the part's frame: parry turns about it.
        let center = local.inverse().translation;
        NonlinearRigidMotion::new(self.start * local, center, self.linvel, self.angvel)
    }

    /// A convex shape (in world coordinates) holding every placement of the convex
    /// `shape` (framed at `local` in the body, no farther than `reach` from the body
    /// origin) along the motion: the convex hull of its two end placements, grown by the
    /// same `reach · θ² / 8` as [`BodyMotion::swept_aabb`]. Each point of the moving shape
    /// is on the segment between its end positions, give or take that much.
    pub fn swept_hull<'a>(&self, shape: &'a dyn SupportMap, local: &Pose, reach: f32) -> SweptHull<'a> {
        let theta = self.angle as f32;
        SweptHull {
            shape,
            a: self.start * local,
            b: self.end * local,
            radius: reach * theta * theta / 8.0 + 1e-5 * (1.0 + reach + self.linvel.length()),
        }
    }

    /// A box holding every placement of `shape` (framed at `local` in the body, and no
    /// farther than `reach` from the body origin) along the motion.
    ///
    /// The box of the end placements, widened by `reach · θ² / 8`: a point turning by
    /// θ about an axis through the moving origin strays at most that far from the
    /// straight line between its end positions.
    pub fn swept_aabb(&self, shape: &dyn Shape, local: &Pose, reach: f32) -> Aabb {
        let a = shape.compute_aabb(&(self.start * local));
        let b = shape.compute_aabb(&(self.end * local));
        let theta = self.angle as f32;
        let stray = reach * theta * theta / 8.0;
        // f32 rounding between our end pose and parry's integrated one.
        let slack = 1e-5 * (1.0 + reach + self.linvel.length());
        a.merged(&b).loosened(stray + slack)
    }
}

/// The convex hull of a convex shape at two poses, grown by a radius: a support map in
/// world coordinates (see [`BodyMotion::swept_hull`]).
pub struct SweptHull<'a> {
    shape: &'a dyn SupportMap,
    a: Pose,
    b: Pose,
    radius: f32,
}

impl SupportMap for SweptHull<'_> {
    fn local_support_point(&self, dir: Vector) -> Vector {
        let pa = self.a * self.shape.local_support_point(self.a.rotation.inverse() * dir);
        let pb = self.b * self.shape.local_support_point(self.b.rotation.inverse() * dir);
        let p = if pa.dot(dir) >= pb.dot(dir) { pa } else { pb };
        p + dir.normalize_or_zero() * self.radius
    }
}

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

    /// The sweep of `shape`, framed at `local` in the body and no farther than `reach`
    /// from the body origin, along this motion.
    pub fn part_sweep<'a>(&self, shape: &'a dyn Shape, local: &Pose, reach: f32) -> PartSweep<'a> {
        PartSweep {
            shape,
            motion: self.part_motion(local),
            angle: self.angle as f32,
            reach,
            // f32 rounding of poses along the motion.
            slack: 1e-5 * (1.0 + reach + self.linvel.length()),
        }
    }
}

/// One shape moving along a [`BodyMotion`], over times `[0, 1]`, with the bounds that
/// let a check skip the parts of the motion that are far from everything.
///
/// Every point of the shape turns by `angle · (t1 - t0)` about an axis through the
/// moving body origin between times `t0` and `t1`, so it strays at most
/// `reach · (angle · (t1 - t0))² / 8` from the straight line between its positions at
/// `t0` and `t1` (the second derivative of its path is at most `reach · angle²`). Hence
/// [`PartSweep::aabb`] and [`PartSweep::hull`] hold every placement of the shape.
///
/// ```
/// use pathmodes::collision::{RigidPose, sweep::BodyMotion};
/// use pathmodes::collision::rotation::from_rpy;
/// use parry3d::math::Pose;
/// use parry3d::shape::Cuboid;
/// let a = RigidPose::IDENTITY;
/// let b = RigidPose { translation: [1.0, 0.0, 0.0], rotation: from_rpy([0.0, 0.0, 3.0]) };
/// let bar = Cuboid::new(parry3d::math::Vector::new(1.0, 0.1, 0.1));
/// let sweep = BodyMotion::between(&a, &b).part_sweep(&bar, &Pose::IDENTITY, 1.02);
/// let aabb = sweep.aabb(0.0, 1.0);
/// for k in 0..=20 {
///     let at = sweep.pose_at(k as f32 / 20.0);
///     let placed = parry3d::shape::Shape::compute_aabb(&bar, &at);
///     assert!(aabb.mins.x <= placed.mins.x && aabb.maxs.y >= placed.maxs.y);
/// }
/// ```
pub struct PartSweep<'a> {
    /// The moving shape.
    pub shape: &'a dyn Shape,
    /// parry's description of the motion (times `[0, 1]`).
    pub motion: NonlinearRigidMotion,
    /// Rotation angle over the whole motion.
    pub angle: f32,
    /// Largest distance from the body origin to a point of the shape.
    pub reach: f32,
    /// Extra margin for `f32` rounding.
    pub slack: f32,
}

impl PartSweep<'_> {
    /// The shape's pose at time `t`.
    pub fn pose_at(&self, t: f32) -> Pose {
        self.motion.position_at_time(t)
    }

    /// How far a point strays from the straight line between its positions at `t0` and
    /// `t1`, at most (plus the rounding slack).
    pub fn stray(&self, t0: f32, t1: f32) -> f32 {
        let theta = self.angle * (t1 - t0);
        self.reach * theta * theta / 8.0 + self.slack
    }

    /// A box holding every placement between times `t0` and `t1`.
    pub fn aabb(&self, t0: f32, t1: f32) -> Aabb {
        let a = self.shape.compute_aabb(&self.pose_at(t0));
        let b = self.shape.compute_aabb(&self.pose_at(t1));
        a.merged(&b).loosened(self.stray(t0, t1))
    }

    /// For a convex shape, a convex set (world coordinates) holding every placement
    /// between `t0` and `t1`: the hull of the two end placements, grown by the stray.
    pub fn hull(&self, t0: f32, t1: f32) -> Option<SweptHull<'_>> {
        Some(SweptHull {
            shape: self.shape.as_support_map()?,
            a: self.pose_at(t0),
            b: self.pose_at(t1),
            radius: self.stray(t0, t1),
        })
    }

    /// Whether the shape stays at one orientation (the hull is then the sweep itself).
    pub fn is_translation(&self) -> bool {
        self.angle == 0.0
    }
}

/// The convex hull of a convex shape at two poses, grown by a radius: a support map in
/// world coordinates (see [`PartSweep::hull`]).
pub struct SweptHull<'a> {
    shape: &'a dyn SupportMap,
    a: Pose,
    b: Pose,
    radius: f32,
}

impl SupportMap for SweptHull<'_> {
    fn local_support_point(&self, dir: Vector) -> Vector {
        let pa = self.a
            * self
                .shape
                .local_support_point(self.a.rotation.inverse() * dir);
        let pb = self.b
            * self
                .shape
                .local_support_point(self.b.rotation.inverse() * dir);
        let p = if pa.dot(dir) >= pb.dot(dir) { pa } else { pb };
        p + dir.normalize_or_zero() * self.radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::RigidPose;
    use crate::space::{PlannerRng, Se3, StateSpace};
    use parry3d::shape::Cuboid;
    use rand::{RngExt, SeedableRng};

    fn pose_of(s: &[f64; 7]) -> RigidPose {
        RigidPose {
            translation: [s[0], s[1], s[2]],
            rotation: [s[3], s[4], s[5], s[6]],
        }
    }

    /// parry's motion passes through the states the space interpolates, and the
    /// piece bounds hold every placement along it.
    #[test]
    fn parry_motion_follows_the_interpolation_and_stays_in_its_bounds() {
        let se3 = Se3::new([[-2.0, 2.0]; 3], 1.0).unwrap();
        let mut rng = PlannerRng::seed_from_u64(3);
        let bar = Cuboid::new(Vector::new(0.6, 0.1, 0.2));
        let local = to_parry(
            [0.3, -0.2, 0.1],
            &crate::collision::rotation::from_rpy([0.3, 0.2, 0.1]),
        );
        let reach = super::super::shape::reach(&parry3d::shape::SharedShape::new(bar), &local);
        for _ in 0..200 {
            let (a, b) = (se3.sample_uniform(&mut rng), se3.sample_uniform(&mut rng));
            let motion = BodyMotion::between(&pose_of(&a), &pose_of(&b));
            let sweep = motion.part_sweep(&bar, &local, reach);
            let (t0, t1): (f32, f32) = (rng.random_range(0.0..0.5), rng.random_range(0.5..1.0));
            let aabb = sweep.aabb(t0, t1);
            let hull = sweep.hull(t0, t1).unwrap();
            for k in 0..=16 {
                let t = t0 + (t1 - t0) * k as f32 / 16.0;
                let at = sweep.pose_at(t);
                let expected = pose_of(&se3.interpolate(&a, &b, t as f64)).to_parry() * local;
                assert!(
                    (at.translation - expected.translation).length() < 1e-4
                        && at.rotation.dot(expected.rotation).abs() > 1.0 - 1e-6,
                    "{at:?} vs {expected:?}"
                );
                let placed = bar.compute_aabb(&at);
                assert!(aabb.contains(&placed), "{aabb:?} does not hold {placed:?}");
                for _ in 0..8 {
                    let d = Vector::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                    );
                    let point = at * bar.local_support_point(at.rotation.inverse() * d);
                    let bound = hull.local_support_point(d).dot(d);
                    assert!(
                        point.dot(d) <= bound + 1e-4,
                        "hull misses {point:?} along {d:?}"
                    );
                }
            }
        }
    }
}

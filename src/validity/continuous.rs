//! [`ContinuousMotion`]: segment checks for rigid bodies by sweeping the body along the
//! segment's rigid motion (parry3d's nonlinear shape cast), so that no obstacle is
//! skipped between check points however thin it is.

use super::{MotionValidity, RigidValidity, StateValidity};
use crate::collision::BodyHit;
use crate::collision::sweep::BodyMotion;
use crate::space::{Se2, Se2State, Se3, Se3State, StateSpace};

/// Continuous motion validity for [`Se2`] and [`Se3`].
///
/// The segment `a → b` is free when `b` is valid (by the problem's state validity) and
/// no body part touches an obstacle at any time along the motion that the spaces'
/// `interpolate` describes: the origin on a straight line, the orientation turning the
/// shorter way at a constant rate. The position bounds hold along the segment because
/// they hold at both ends. `resolution` is only reported (paths are subdivided at it).
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::collision::{Body, PlacedShape, PoseSpec, ShapeSpec, World};
/// use pathmodes::space::Se2;
/// use pathmodes::validity::{ContinuousMotion, MotionValidator, MotionValidity, RigidValidity};
/// use std::{path::Path, sync::Arc};
/// let ball = PlacedShape::new(ShapeSpec::Sphere { radius: 0.1 }, PoseSpec::default());
/// let body = Arc::new(Body::from_specs(&[ball], Path::new(".")).unwrap());
/// let foil = PlacedShape::new(
///     ShapeSpec::Box { half_extents: [0.001, 5.0, 5.0] },
///     PoseSpec { xyz: [5.0, 5.0, 0.0], ..Default::default() },
/// );
/// let world = Arc::new(World::from_specs(&[foil], Path::new(".")).unwrap());
/// let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 0.1).unwrap();
/// let v = RigidValidity::se2(&se2, body, world);
/// let (a, b) = ([1.25, 5.0, 0.0], [9.25, 5.0, 0.0]);
/// // Checks every 0.5 (at x = 4.75, 5.25, ...) step over the foil; the sweep does not.
/// assert!(MotionValidator::new(0.5).check(&se2, &v, &a, &b));
/// let continuous = ContinuousMotion::new(v.clone(), 0.5);
/// assert!(!continuous.check(&se2, &v, &a, &b));
/// assert!(continuous.check(&se2, &v, &a, &[4.0, 5.0, 0.0]));
/// ```
#[derive(Clone, Debug)]
pub struct ContinuousMotion {
    rigid: RigidValidity,
    resolution: f64,
}

impl ContinuousMotion {
    /// A continuous check of `rigid`'s body among `rigid`'s obstacles; `resolution` is
    /// what [`MotionValidity::resolution`] reports.
    pub fn new(rigid: RigidValidity, resolution: f64) -> Self {
        Self { rigid, resolution }
    }

    /// The first contact along the SE(2) segment `a → b`, if any (`a` itself included).
    pub fn segment_hit_se2(&self, a: &Se2State, b: &Se2State) -> Option<BodyHit> {
        let motion = BodyMotion::between(&self.rigid.pose_se2(a), &self.rigid.pose_se2(b));
        self.rigid
            .body()
            .first_sweep_hit(self.rigid.world(), &motion)
    }

    /// The first contact along the SE(3) segment `a → b`, if any (`a` itself included).
    pub fn segment_hit_se3(&self, a: &Se3State, b: &Se3State) -> Option<BodyHit> {
        let motion = BodyMotion::between(&self.rigid.pose_se3(a), &self.rigid.pose_se3(b));
        self.rigid
            .body()
            .first_sweep_hit(self.rigid.world(), &motion)
    }
}

/// Check the segment's midpoint before sweeping: a segment blocked in its middle (the
/// common case, and the one bisection finds first) is then rejected at the cost of one
/// state check instead of a sweep. Sound either way: a colliding midpoint is a collision.
fn probe<S: StateSpace>(
    space: &S,
    validity: &dyn StateValidity<S::State>,
    a: &S::State,
    b: &S::State,
) -> bool {
    validity.is_valid(&space.interpolate(a, b, 0.5))
}

impl MotionValidity<Se2> for ContinuousMotion {
    fn check(
        &self,
        space: &Se2,
        validity: &dyn StateValidity<<Se2 as StateSpace>::State>,
        a: &Se2State,
        b: &Se2State,
    ) -> bool {
        validity.is_valid(b) && probe(space, validity, a, b) && self.segment_hit_se2(a, b).is_none()
    }

    fn resolution(&self) -> f64 {
        self.resolution
    }

    fn name(&self) -> &'static str {
        "continuous"
    }
}

impl MotionValidity<Se3> for ContinuousMotion {
    fn check(
        &self,
        space: &Se3,
        validity: &dyn StateValidity<<Se3 as StateSpace>::State>,
        a: &Se3State,
        b: &Se3State,
    ) -> bool {
        validity.is_valid(b) && probe(space, validity, a, b) && self.segment_hit_se3(a, b).is_none()
    }

    fn resolution(&self) -> f64 {
        self.resolution
    }

    fn name(&self) -> &'static str {
        "continuous"
    }
}

//! [`RigidValidity`]: a rigid body among obstacles, for the SE(2) and SE(3) spaces.

use super::StateValidity;
use crate::collision::{Body, BodyHit, RigidPose, World, rotation, to_parry};
use crate::space::{Se2, Se2State, Se3, Se3State};
use parry3d::math::{Pose, Rotation, Vector};
use std::sync::Arc;

/// A state is free when the body origin is inside the position bounds and no part of the
/// body, placed at the state's pose, touches an obstacle (broad phase on boxes, then
/// parry3d's exact intersection test).
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::collision::{Body, PlacedShape, PoseSpec, ShapeSpec, World};
/// use pathmodes::space::Se2;
/// use pathmodes::validity::RigidValidity;
/// use std::{path::Path, sync::Arc};
/// let body = Body::from_specs(
///     &[PlacedShape::new(ShapeSpec::Box { half_extents: [1.0, 0.1, 0.1] }, PoseSpec::default())],
///     Path::new("."),
/// )
/// .unwrap();
/// let pillar = PlacedShape::new(
///     ShapeSpec::Cylinder { radius: 0.5, half_height: 1.0 },
///     PoseSpec { xyz: [5.0, 5.0, 0.0], ..Default::default() },
/// )
/// .named("pillar");
/// let world = World::from_specs(&[pillar], Path::new(".")).unwrap();
/// let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, body.reach()).unwrap();
/// let v = RigidValidity::se2(&se2, Arc::new(body), Arc::new(world));
/// // Pointing at the pillar from 1.2 away: the box's tip reaches into it.
/// assert!(!v.is_valid(&[3.8, 5.0, 0.0]));
/// // Turned away by 90°, it does not.
/// assert!(v.is_valid(&[3.8, 5.0, std::f64::consts::FRAC_PI_2]));
/// let report = v.collision_report(&[3.8, 5.0, 0.0]).unwrap();
/// assert!(report.contains("\"pillar\""), "{report}");
/// assert!(v.collision_report(&[11.0, 5.0, 0.0]).unwrap().contains("bounds"));
/// ```
#[derive(Clone, Debug)]
pub struct RigidValidity {
    body: Arc<Body>,
    world: Arc<World>,
    bounds: [[f64; 2]; 3],
    height: f64,
}

impl RigidValidity {
    /// For the states of `space`: positions within its bounds, the body at its height.
    pub fn se2(space: &Se2, body: Arc<Body>, world: Arc<World>) -> Self {
        let [x, y] = space.bounds();
        let h = space.height();
        Self {
            body,
            world,
            bounds: [x, y, [h, h]],
            height: h,
        }
    }

    /// For the states of `space`: positions within its bounds.
    pub fn se3(space: &Se3, body: Arc<Body>, world: Arc<World>) -> Self {
        Self {
            body,
            world,
            bounds: space.bounds(),
            height: 0.0,
        }
    }

    /// For the states of an [`R3`](crate::space::R3) space (positions within its
    /// bounds), checked as [`Se3State`]s with the identity orientation.
    pub fn r3(space: &crate::space::R3, body: Arc<Body>, world: Arc<World>) -> Self {
        Self {
            body,
            world,
            bounds: space.bounds(),
            height: 0.0,
        }
    }

    /// The body.
    pub fn body(&self) -> &Arc<Body> {
        &self.body
    }

    /// The world.
    pub fn world(&self) -> &Arc<World> {
        &self.world
    }

    /// The body pose of an SE(2) state.
    pub fn pose_se2(&self, s: &Se2State) -> RigidPose {
        RigidPose {
            translation: [s[0], s[1], self.height],
            rotation: rotation::from_axis_angle([0.0, 0.0, 1.0], s[2]),
        }
    }

    /// The body pose of an SE(3) state.
    pub fn pose_se3(&self, s: &Se3State) -> RigidPose {
        RigidPose {
            translation: [s[0], s[1], s[2]],
            rotation: [s[3], s[4], s[5], s[6]],
        }
    }

    fn in_bounds(&self, p: [f64; 3]) -> bool {
        p.iter()
            .zip(self.bounds)
            .all(|(c, [lo, hi])| (lo..=hi).contains(c))
    }

    fn hit(&self, pose: &Pose) -> Option<BodyHit> {
        self.body.first_hit(&self.world, pose)
    }

    /// Describe a contact for a collision report.
    pub fn describe(&self, hit: &BodyHit) -> String {
        let part = &self.body.parts()[hit.part];
        format!(
            "{}, touched by robot part {:?} ({})",
            self.world.describe(hit.obstacle),
            part.name,
            part.kind
        )
    }

    fn report(&self, p: [f64; 3], pose: &Pose) -> Option<String> {
        if !self.in_bounds(p) {
            return Some(format!(
                "the bounds: position {p:?} is outside {:?}",
                self.bounds
            ));
        }
        self.hit(pose).map(|h| self.describe(&h))
    }
}

/// The parry pose of an SE(2) state at height `h`, built in `f32` directly.
#[inline]
fn se2_pose(s: &Se2State, h: f64) -> Pose {
    Pose::from_parts(
        Vector::new(s[0] as f32, s[1] as f32, h as f32),
        Rotation::from_rotation_z(s[2] as f32),
    )
}

impl StateValidity<Se2State> for RigidValidity {
    fn is_valid(&self, s: &Se2State) -> bool {
        let p = [s[0], s[1], self.height];
        self.in_bounds(p) && self.hit(&se2_pose(s, self.height)).is_none()
    }

    fn collision_report(&self, s: &Se2State) -> Option<String> {
        self.report([s[0], s[1], self.height], &se2_pose(s, self.height))
    }
}

impl StateValidity<Se3State> for RigidValidity {
    fn is_valid(&self, s: &Se3State) -> bool {
        let p = [s[0], s[1], s[2]];
        self.in_bounds(p) && self.hit(&to_parry(p, &[s[3], s[4], s[5], s[6]])).is_none()
    }

    fn collision_report(&self, s: &Se3State) -> Option<String> {
        let p = [s[0], s[1], s[2]];
        self.report(p, &to_parry(p, &[s[3], s[4], s[5], s[6]]))
    }
}

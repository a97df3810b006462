//! [`Body`]: the robot as a rigid set of shapes in its own frame.

use super::shape::{Placed, place, reach};
use super::sweep::BodyMotion;
use super::{PlacedShape, World};
use crate::error::{Error, Result};
use parry3d::math::Pose;
use std::path::Path;

/// A rigid robot: shapes (parts) at fixed poses in the body frame. The body frame's
/// origin is the point the planner moves (a state's position).
///
/// ```
/// use pathmodes::collision::{Body, PlacedShape, PoseSpec, ShapeSpec, World};
/// use parry3d::math::Pose;
/// let body = Body::from_specs(
///     &[PlacedShape::new(ShapeSpec::Box { half_extents: [1.0, 0.2, 0.2] }, PoseSpec::default())],
///     std::path::Path::new("."),
/// )
/// .unwrap();
/// // The farthest point is a corner of the box.
/// assert!((body.reach() - (1.0f64 + 0.04 + 0.04).sqrt()).abs() < 1e-6);
/// let world = World::empty();
/// assert_eq!(body.first_hit(&world, &Pose::IDENTITY), None);
/// assert!(Body::from_specs(&[], std::path::Path::new(".")).is_err());
/// ```
#[derive(Clone, Debug)]
pub struct Body {
    parts: Vec<Placed>,
    reaches: Vec<f32>,
    reach: f64,
    notes: Vec<String>,
}

/// Which part of a body hit which obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BodyHit {
    /// Index of the body part.
    pub part: usize,
    /// Index of the obstacle in the world.
    pub obstacle: usize,
}

impl Body {
    /// The body of `specs` (at least one); mesh files are resolved against `base_dir`.
    /// Parts without a name are called `"part <index>"`.
    pub fn from_specs(specs: &[PlacedShape], base_dir: &Path) -> Result<Self> {
        if specs.is_empty() {
            return Err(Error::Shape {
                what: "robot".into(),
                message: "the robot needs at least one shape".into(),
            });
        }
        let mut parts = Vec::with_capacity(specs.len());
        let mut notes = Vec::new();
        for (i, spec) in specs.iter().enumerate() {
            let (placed, note) = place(spec, &format!("part {i}"), base_dir)?;
            notes.extend(note);
            parts.push(placed);
        }
        let reaches: Vec<f32> = parts.iter().map(|p| reach(&p.shape, &p.pose)).collect();
        let reach = reaches.iter().copied().fold(0.0f32, f32::max) as f64;
        Ok(Self {
            parts,
            reaches,
            reach,
            notes,
        })
    }

    /// The parts, in the order given.
    pub fn parts(&self) -> &[Placed] {
        &self.parts
    }

    /// An upper bound on the distance from the body origin to any point of the body.
    ///
    /// Turning the body by θ moves no point farther than `reach · θ`, which makes it the
    /// natural rotation weight of the SE(2)/SE(3) metrics.
    pub fn reach(&self) -> f64 {
        self.reach
    }

    /// Warnings from building (e.g. quaternions that were normalized).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The first part–obstacle contact with the body frame at `pose`, if any.
    pub fn first_hit(&self, world: &World, pose: &Pose) -> Option<BodyHit> {
        self.parts.iter().enumerate().find_map(|(part, p)| {
            let at = pose * p.pose;
            let aabb = p.shape.compute_aabb(&at);
            world
                .first_hit_in(&*p.shape, &at, &aabb)
                .map(|obstacle| BodyHit { part, obstacle })
        })
    }

    /// The first part–obstacle contact while the body moves along `motion`, if any.
    pub fn first_sweep_hit(&self, world: &World, motion: &BodyMotion) -> Option<BodyHit> {
        self.parts.iter().enumerate().find_map(|(part, p)| {
            let sweep = motion.part_sweep(&*p.shape, &p.pose, self.reaches[part]);
            world
                .first_sweep_hit(&sweep)
                .map(|obstacle| BodyHit { part, obstacle })
        })
    }
}

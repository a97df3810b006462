//! [`SphereScene`]: a world of primitives (spheres, boxes, cylinders, capsules) in the
//! form the SIMD sphere path tests spheres against.

use super::World;
use super::lanes::Lanes;
use parry3d::math::Vector;

/// What a [`Primitive`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PrimitiveKind {
    /// A ball (`half[0]` is its radius).
    Sphere,
    /// A box (`half` are its half extents along `axes`).
    Box,
    /// A solid cylinder along `axes[2]` (`half[0]` radius, `half[2]` half height).
    Cylinder,
    /// A capsule whose segment lies along `axes[2]` (`half[0]` radius, `half[2]` half
    /// length of the segment).
    Capsule,
}

/// One obstacle in world coordinates, `f32`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Primitive {
    /// Its shape.
    pub kind: PrimitiveKind,
    /// Its index in the [`World`] it came from.
    pub obstacle: usize,
    /// Centre.
    pub center: [f32; 3],
    /// The primitive's own axes, as world unit vectors.
    pub axes: [[f32; 3]; 3],
    /// Size along the axes (see [`PrimitiveKind`]).
    pub half: [f32; 3],
    /// A lower bound of the distance from the world origin to the primitive: a sphere
    /// whose farthest point from the origin is nearer cannot touch it.
    pub min_distance: f32,
    /// The smallest corner of a box around the primitive (world axes; a sphere that
    /// does not reach into it cannot touch the primitive).
    pub lo: [f32; 3],
    /// The largest corner of that box.
    pub hi: [f32; 3],
}

impl Primitive {
    /// Whether the sphere at `(x, y, z)` of radius `r` touches or overlaps the primitive
    /// in at least one lane (touching counts, as in parry's intersection test).
    #[inline(always)]
    pub fn hits<T: Lanes>(&self, x: T, y: T, z: T, r: T) -> bool {
        let (gap, reach) = self.contact(x, y, z, r);
        gap.any_le(reach)
    }

    /// Whether the sphere at `(x, y, z)` of radius `r` reaches into the primitive's box
    /// ([`Primitive::lo`], [`Primitive::hi`]) in at least one lane: a cheaper test, the
    /// same for every kind, that [`Primitive::hits`] implies.
    #[inline(always)]
    pub fn box_reached<T: Lanes>(&self, x: T, y: T, z: T, r: T) -> bool {
        let zero = T::splat(0.0);
        let gx = (T::splat(self.lo[0]) - x)
            .max(x - T::splat(self.hi[0]))
            .max(zero);
        let gy = (T::splat(self.lo[1]) - y)
            .max(y - T::splat(self.hi[1]))
            .max(zero);
        let gz = (T::splat(self.lo[2]) - z)
            .max(z - T::splat(self.hi[2]))
            .max(zero);
        (gx * gx + gy * gy + gz * gz).any_le(r * r)
    }

    /// The contact test of [`Primitive::hits`] before its comparison: a lane's sphere
    /// touches the primitive where the first value is at most the second (squared
    /// distances), so a caller can tell which lanes do.
    #[inline(always)]
    pub fn contact<T: Lanes>(&self, x: T, y: T, z: T, r: T) -> (T, T) {
        // No closures here: this is inlined into code compiled for AVX2 (see
        // `SimdArm`), and a closure is a function of its own that need not be.
        let dx = x - T::splat(self.center[0]);
        let dy = y - T::splat(self.center[1]);
        let dz = z - T::splat(self.center[2]);
        let d = [dx, dy, dz];
        let zero = T::splat(0.0);
        match self.kind {
            PrimitiveKind::Sphere => {
                let reach = r + T::splat(self.half[0]);
                (dx * dx + dy * dy + dz * dz, reach * reach)
            }
            PrimitiveKind::Box => {
                let g0 = (along(d, self.axes[0]).abs() - T::splat(self.half[0])).max(zero);
                let g1 = (along(d, self.axes[1]).abs() - T::splat(self.half[1])).max(zero);
                let g2 = (along(d, self.axes[2]).abs() - T::splat(self.half[2])).max(zero);
                (g0 * g0 + g1 * g1 + g2 * g2, r * r)
            }
            PrimitiveKind::Cylinder => {
                let u = along(d, self.axes[0]);
                let v = along(d, self.axes[1]);
                let h = along(d, self.axes[2]);
                let radial = ((u * u + v * v).sqrt() - T::splat(self.half[0])).max(zero);
                let axial = (h.abs() - T::splat(self.half[2])).max(zero);
                (radial * radial + axial * axial, r * r)
            }
            PrimitiveKind::Capsule => {
                let a = self.axes[2];
                let h = along(d, a)
                    .max(T::splat(-self.half[2]))
                    .min(T::splat(self.half[2]));
                let ex = dx - h * T::splat(a[0]);
                let ey = dy - h * T::splat(a[1]);
                let ez = dz - h * T::splat(a[2]);
                let reach = r + T::splat(self.half[0]);
                (ex * ex + ey * ey + ez * ez, reach * reach)
            }
        }
    }
}

/// The offset `d` along the unit vector `a`, lane-wise.
#[inline(always)]
fn along<T: Lanes>(d: [T; 3], a: [f32; 3]) -> T {
    d[0].mul_add(
        T::splat(a[0]),
        d[1].mul_add(T::splat(a[1]), d[2] * T::splat(a[2])),
    )
}

/// The obstacles of a [`World`] as primitives, nearest to the world origin first (a
/// sphere stops looking once the primitives are farther than it reaches, as VAMP's
/// environments do).
///
/// ```
/// use pathmodes::collision::{PlacedShape, PoseSpec, ShapeSpec, SphereScene, World};
/// let table = PlacedShape::new(
///     ShapeSpec::Box { half_extents: [0.5, 0.5, 0.05] },
///     PoseSpec { xyz: [1.0, 0.0, 0.0], ..Default::default() },
/// );
/// let world = World::from_specs(&[table], std::path::Path::new(".")).unwrap();
/// let scene = SphereScene::from_world(&world).unwrap();
/// assert_eq!(scene.first_hit(1.0f32, 0.0, 0.1, 0.06), Some(0));
/// assert_eq!(scene.first_hit(1.0f32, 0.0, 0.1, 0.04), None);
/// ```
#[derive(Clone, Debug, Default)]
pub struct SphereScene {
    primitives: Vec<Primitive>,
}

impl SphereScene {
    /// The scene of `world`, or `None` when an obstacle is not a sphere, box, cylinder
    /// or capsule (meshes stay with parry).
    pub fn from_world(world: &World) -> Option<Self> {
        let mut primitives = Vec::with_capacity(world.len());
        for (obstacle, o) in world.obstacles().iter().enumerate() {
            let shape = &*o.shape;
            let rot = o.pose.rotation;
            let axis = |v: Vector| {
                let w = rot * v;
                [w.x, w.y, w.z]
            };
            let at = |v: Vector| {
                let w = o.pose.transform_point(v);
                [w.x, w.y, w.z]
            };
            let frame = [axis(Vector::X), axis(Vector::Y), axis(Vector::Z)];
            let (kind, center, axes, half) = if let Some(b) = shape.as_ball() {
                (
                    PrimitiveKind::Sphere,
                    at(Vector::ZERO),
                    frame,
                    [b.radius; 3],
                )
            } else if let Some(c) = shape.as_cuboid() {
                let h = c.half_extents;
                (PrimitiveKind::Box, at(Vector::ZERO), frame, [h.x, h.y, h.z])
            } else if let Some(c) = shape.as_cylinder() {
                // parry's cylinders stand on their local Y axis.
                let axes = [axis(Vector::X), axis(Vector::Z), axis(Vector::Y)];
                let half = [c.radius, c.radius, c.half_height];
                (PrimitiveKind::Cylinder, at(Vector::ZERO), axes, half)
            } else if let Some(c) = shape.as_capsule() {
                let (a, b) = (c.segment.a, c.segment.b);
                let length = (b - a).length();
                let dir = if length > 0.0 {
                    (b - a) / length
                } else {
                    Vector::Z
                };
                let axes = [[0.0; 3], [0.0; 3], axis(dir)];
                let half = [c.radius, c.radius, length / 2.0];
                (PrimitiveKind::Capsule, at((a + b) / 2.0), axes, half)
            } else {
                return None;
            };
            // parry's box of the shape, grown by a hair so that rounding never makes it
            // tighter than the primitive's own test.
            let aabb = shape.compute_aabb(&o.pose);
            let slack = |v: f32| 1e-5 * (1.0 + v.abs());
            let mut p = Primitive {
                kind,
                obstacle,
                center,
                axes,
                half,
                min_distance: 0.0,
                lo: [aabb.mins.x, aabb.mins.y, aabb.mins.z].map(|v| v - slack(v)),
                hi: [aabb.maxs.x, aabb.maxs.y, aabb.maxs.z].map(|v| v + slack(v)),
            };
            p.min_distance = distance_from_origin(&p);
            primitives.push(p);
        }
        primitives.sort_by(|a, b| a.min_distance.total_cmp(&b.min_distance));
        Some(Self { primitives })
    }

    /// The primitives, nearest to the origin first.
    #[inline(always)]
    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// Whether the scene has no obstacle.
    pub fn is_empty(&self) -> bool {
        self.primitives.is_empty()
    }

    /// The primitives a sphere at `(x, y, z)` of radius `r` may touch in some lane: those
    /// no farther from the origin than the sphere reaches.
    #[inline(always)]
    pub fn near<T: Lanes>(&self, x: T, y: T, z: T, r: T) -> impl Iterator<Item = &Primitive> {
        let reach = Self::reach(x, y, z, r);
        self.primitives
            .iter()
            .take_while(move |p| T::splat(p.min_distance).any_le(reach))
    }

    /// How far from the origin the sphere at `(x, y, z)` of radius `r` reaches: the
    /// primitives it may touch are those whose [`Primitive::min_distance`] is no larger
    /// in some lane (what [`SphereScene::near`] yields).
    #[inline(always)]
    pub fn reach<T: Lanes>(x: T, y: T, z: T, r: T) -> T {
        (x * x + y * y + z * z).sqrt() + r
    }

    /// The world index of the first obstacle the sphere touches in some lane.
    #[inline]
    pub fn first_hit<T: Lanes>(&self, x: T, y: T, z: T, r: T) -> Option<usize> {
        self.near(x, y, z, r)
            .find(|p| p.hits(x, y, z, r))
            .map(|p| p.obstacle)
    }
}

/// A lower bound (by a hair, for rounding) of the distance from the origin to `p`.
fn distance_from_origin(p: &Primitive) -> f32 {
    // The largest radius of a sphere at the origin that does not touch `p`, by
    // bisection on the primitive's own test: exact to 1e-6 of the scale.
    let reach = p.center.iter().map(|c| c * c).sum::<f32>().sqrt() + p.half.iter().sum::<f32>();
    if p.hits(0.0f32, 0.0, 0.0, 0.0) {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0f32, reach.max(1e-6));
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if p.hits(0.0f32, 0.0, 0.0, mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (lo - 1e-4 * (1.0 + lo)).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::{PlacedShape, PoseSpec, ShapeSpec};
    use parry3d::math::Pose;
    use parry3d::query::{DefaultQueryDispatcher, QueryDispatcher};
    use parry3d::shape::Ball;
    use rand::{RngExt, SeedableRng};

    /// The primitive tests agree with parry's exact intersection test on random
    /// spheres, except within a hair of contact.
    #[test]
    fn primitive_tests_agree_with_parry() {
        let pose = |xyz, rpy| PoseSpec {
            xyz,
            rpy: Some(rpy),
            ..Default::default()
        };
        let specs = [
            PlacedShape::new(
                ShapeSpec::Box {
                    half_extents: [0.3, 0.1, 0.2],
                },
                pose([0.5, 0.2, 0.1], [0.3, -0.4, 1.1]),
            ),
            PlacedShape::new(
                ShapeSpec::Cylinder {
                    radius: 0.15,
                    half_height: 0.3,
                },
                pose([-0.4, 0.3, 0.2], [1.0, 0.2, -0.7]),
            ),
            PlacedShape::new(
                ShapeSpec::Sphere { radius: 0.25 },
                pose([0.1, -0.5, 0.3], [0.0, 0.0, 0.0]),
            ),
            PlacedShape::new(
                ShapeSpec::Capsule {
                    radius: 0.1,
                    half_height: 0.25,
                },
                pose([0.2, 0.4, -0.4], [0.5, 1.2, 0.1]),
            ),
        ];
        let world = World::from_specs(&specs, std::path::Path::new(".")).unwrap();
        let scene = SphereScene::from_world(&world).unwrap();
        assert_eq!(scene.primitives().len(), 4);
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let (mut hits, mut checked) = (0, 0);
        for _ in 0..20_000 {
            let c: [f32; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
            let r: f32 = rng.random_range(0.01..0.2);
            let ball = Ball::new(r);
            let at = Pose::translation(c[0], c[1], c[2]);
            for p in scene.primitives() {
                let o = &world.obstacles()[p.obstacle];
                let parry = DefaultQueryDispatcher
                    .intersection_test(&at.inv_mul(&o.pose), &ball, &*o.shape)
                    .unwrap()
                    .intersecting;
                let ours = p.hits(c[0], c[1], c[2], r);
                if parry != ours {
                    // Only within rounding of contact: a slightly larger or smaller
                    // sphere settles it.
                    assert_eq!(ours, p.hits(c[0], c[1], c[2], r - 1e-4));
                    assert_ne!(ours, p.hits(c[0], c[1], c[2], r + 1e-4));
                }
                hits += usize::from(ours);
                checked += 1;
                if ours {
                    let reach = (c.iter().map(|v| v * v).sum::<f32>()).sqrt() + r;
                    assert!(p.min_distance <= reach, "{p:?} hit beyond its distance");
                    assert!(
                        (0..3).all(|k| c[k] + r >= p.lo[k] && c[k] - r <= p.hi[k]),
                        "{p:?} hit outside its box"
                    );
                    assert!(p.box_reached(c[0], c[1], c[2], r), "{p:?}: its box missed");
                }
            }
        }
        assert!(
            hits > checked / 50,
            "too few contacts to mean anything: {hits}"
        );
    }
}

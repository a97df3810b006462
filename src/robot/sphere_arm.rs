//! [`SphereArm`]: the collision spheres of a planning group on [`SimdKinematics`], checked
//! against a [`SphereScene`] and against each other for one configuration or eight.

use super::collider::RobotCollider;
use super::model::Robot;
use super::simd_fk::{LanePose, SimdKinematics};
use crate::collision::{Lanes, SphereScene};
use single::Single;

mod single;

pub use single::OneScratch;

/// A sphere in a joint frame: centre and radius.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Sphere {
    c: [f32; 3],
    r: f32,
}

/// The spheres of one link.
#[derive(Clone, Debug, PartialEq)]
struct SphereLink {
    /// Index in [`Robot::links`].
    link: usize,
    /// Its joint frame.
    frame: usize,
    /// A sphere around all of its spheres.
    bound: Sphere,
    /// Its spheres, a range of [`SphereArm::spheres`].
    spheres: std::ops::Range<usize>,
}

/// Buffers of one query (joint frames and link bounding-sphere centres); keep one per
/// thread and lane type.
#[derive(Clone, Debug, Default)]
pub struct SphereScratch<T> {
    frames: Vec<LanePose<T>>,
    bounds: Vec<[T; 3]>,
    centers: Vec<[T; 3]>,
    placed: Vec<bool>,
}

impl<T> SphereScratch<T> {
    /// Empty buffers.
    pub const fn new() -> Self {
        Self {
            frames: Vec::new(),
            bounds: Vec::new(),
            centers: Vec::new(),
            placed: Vec::new(),
        }
    }
}

/// The sphere model of a planning group: every link's collision spheres in its joint
/// frame, a bounding sphere per link, and the link pairs checked for self-collision
/// (those of the [`RobotCollider`] it was built from, so the SRDF's disabled pairs and
/// adjacent links are left out exactly as there).
///
/// A query computes the joint frames ([`SimdKinematics::forward`]), then per link tests
/// the bounding sphere against the scene's primitives within its reach and only on a
/// hit the link's own spheres, then the self pairs the same way, and stops at the
/// first contact. With [`f32x8`](wide::f32x8) lanes it answers whether *any* of the
/// eight configurations collides. One configuration has a check of its own,
/// [`SphereArm::state_collides`], with each link's spheres (and four links' bounds) in
/// [`f32x4`](wide::f32x4) lanes instead.
#[derive(Clone, Debug)]
pub struct SphereArm {
    kinematics: SimdKinematics,
    links: Vec<SphereLink>,
    spheres: Vec<Sphere>,
    pairs: Vec<(usize, usize)>,
    /// The same spheres, bounds and pairs in four-lane form (derived from the fields
    /// above): the single-configuration check's.
    single: Single,
}

impl SphereArm {
    /// The sphere model of `collider` (whose shapes must all be balls, as with
    /// [`CollisionModel::Spheres`](super::CollisionModel::Spheres); `None` otherwise) for
    /// the state coordinates `variables` of `robot`, the other joints at `template`.
    pub fn new(
        robot: &Robot,
        collider: &RobotCollider,
        variables: &[usize],
        template: &[f64],
    ) -> Option<Self> {
        if collider
            .shapes()
            .iter()
            .any(|s| s.shape.as_ball().is_none())
        {
            return None;
        }
        let kinematics = SimdKinematics::try_new(robot, variables, template)?;
        let mut links = Vec::new();
        let mut spheres = Vec::new();
        let mut index = vec![usize::MAX; robot.links().len()];
        for (link, slot) in index.iter_mut().enumerate() {
            let shapes = collider.link_shapes(link);
            if shapes.is_empty() {
                continue;
            }
            let start = spheres.len();
            let mut frame = 0;
            for s in shapes {
                let c = s.local.translation;
                let (f, c) = kinematics.in_frame(link, [c.x, c.y, c.z].map(f64::from));
                frame = f;
                let r = s.shape.as_ball().map_or(s.radius, |b| b.radius);
                spheres.push(Sphere { c, r });
            }
            *slot = links.len();
            links.push(SphereLink {
                link,
                frame,
                bound: bounding(&spheres[start..]),
                spheres: start..spheres.len(),
            });
        }
        let pairs: Vec<(usize, usize)> = collider
            .self_pairs()
            .iter()
            .map(|&(a, b)| (index[a], index[b]))
            .collect();
        let single = Single::of(&links, &spheres, &pairs);
        Some(Self {
            kinematics,
            links,
            spheres,
            pairs,
            single,
        })
    }

    /// The same model with every sphere's radius grown by `margin` (shrunk when
    /// negative, never below zero): a padded model, or a tolerance band in tests.
    pub fn inflated(&self, margin: f32) -> Self {
        let grow = |s: &Sphere| Sphere {
            c: s.c,
            r: (s.r + margin).max(0.0),
        };
        let mut out = self.clone();
        out.spheres = self.spheres.iter().map(grow).collect();
        for l in &mut out.links {
            l.bound = grow(&l.bound);
        }
        out.single = Single::of(&out.links, &out.spheres, &out.pairs);
        out
    }

    /// The kinematics.
    pub fn kinematics(&self) -> &SimdKinematics {
        &self.kinematics
    }

    /// Number of collision spheres.
    pub fn sphere_count(&self) -> usize {
        self.spheres.len()
    }

    /// Number of link pairs checked for self-collision.
    pub fn pair_count(&self) -> usize {
        self.pairs.len()
    }

    /// Whether the robot at state `q` (a lane value per state coordinate) touches an
    /// obstacle of `scene` or itself, in at least one lane.
    // Always inlined, so that a caller compiled for wider instructions (AVX2, see
    // `SimdArm`) gets the whole check compiled for them.
    #[inline(always)]
    pub fn collides<T: Lanes>(
        &self,
        scene: &SphereScene,
        q: &[T],
        scratch: &mut SphereScratch<T>,
    ) -> bool {
        self.kinematics.forward(q, &mut scratch.frames);
        let SphereScratch {
            frames,
            bounds,
            centers,
            placed,
        } = scratch;
        bounds.clear();
        placed.clear();
        placed.resize(self.links.len(), false);
        centers.resize(self.spheres.len(), [T::splat(0.0); 3]);
        for (k, l) in self.links.iter().enumerate() {
            let f = &frames[l.frame];
            let [x, y, z] = f.apply(l.bound.c);
            bounds.push([x, y, z]);
            let r = T::splat(l.bound.r);
            // Loops, not iterator adapters: their closures are functions of their own,
            // which a caller compiled for AVX2 (`SimdArm`) need not get inlined.
            let reach = SphereScene::reach(x, y, z, r);
            for p in scene.primitives() {
                if !T::splat(p.min_distance).any_le(reach) {
                    break;
                }
                if !p.box_reached(x, y, z, r) || !p.hits(x, y, z, r) {
                    continue;
                }
                self.place(k, frames, centers, placed);
                for (s, &[x, y, z]) in self.spheres[l.spheres.clone()]
                    .iter()
                    .zip(&centers[l.spheres.clone()])
                {
                    if p.hits(x, y, z, T::splat(s.r)) {
                        return true;
                    }
                }
            }
        }
        self.self_collides(frames, bounds, centers, placed)
    }

    /// The world centres of link `k`'s spheres into `centers`, once per query.
    #[inline(always)]
    fn place<T: Lanes>(
        &self,
        k: usize,
        frames: &[LanePose<T>],
        centers: &mut [[T; 3]],
        placed: &mut [bool],
    ) {
        if placed[k] {
            return;
        }
        placed[k] = true;
        let l = &self.links[k];
        let f = &frames[l.frame];
        for (s, c) in self.spheres[l.spheres.clone()]
            .iter()
            .zip(&mut centers[l.spheres.clone()])
        {
            *c = f.apply(s.c);
        }
    }

    #[inline(always)]
    fn self_collides<T: Lanes>(
        &self,
        frames: &[LanePose<T>],
        bounds: &[[T; 3]],
        centers: &mut [[T; 3]],
        placed: &mut [bool],
    ) -> bool {
        #[inline(always)]
        fn apart<T: Lanes>(a: [T; 3], b: [T; 3], reach: f32) -> bool {
            let (dx, dy, dz) = (a[0] - b[0], a[1] - b[1], a[2] - b[2]);
            !(dx * dx + dy * dy + dz * dz).any_le(T::splat(reach * reach))
        }
        for &(a, b) in &self.pairs {
            let (la, lb) = (&self.links[a], &self.links[b]);
            if apart(bounds[a], bounds[b], la.bound.r + lb.bound.r) {
                continue;
            }
            self.place(a, frames, centers, placed);
            self.place(b, frames, centers, placed);
            for (sa, &ca) in self.spheres[la.spheres.clone()]
                .iter()
                .zip(&centers[la.spheres.clone()])
            {
                if apart(ca, bounds[b], sa.r + lb.bound.r) {
                    continue;
                }
                for (sb, &cb) in self.spheres[lb.spheres.clone()]
                    .iter()
                    .zip(&centers[lb.spheres.clone()])
                {
                    if !apart(ca, cb, sa.r + sb.r) {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// The links with spheres, as indices into [`Robot::links`].
    pub fn links(&self) -> impl Iterator<Item = usize> + '_ {
        self.links.iter().map(|l| l.link)
    }
}

/// A sphere around `spheres` (the mean of the centres, out to the farthest surface).
fn bounding(spheres: &[Sphere]) -> Sphere {
    let n = spheres.len().max(1) as f32;
    let mut c = [0.0f32; 3];
    for s in spheres {
        for (ck, sk) in c.iter_mut().zip(s.c) {
            *ck += sk / n;
        }
    }
    let r = spheres
        .iter()
        .map(|s| {
            let d: f32 = (0..3).map(|k| (s.c[k] - c[k]).powi(2)).sum();
            d.sqrt() + s.r
        })
        .fold(0.0f32, f32::max);
    // A hair of slack so that rounding never makes the bound tighter than its spheres.
    Sphere {
        c,
        r: r * (1.0 + 1e-5) + 1e-6,
    }
}

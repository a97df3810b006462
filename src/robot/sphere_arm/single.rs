//! The single-configuration check of a [`SphereArm`]: one configuration's joint frames
//! in row form ([`SimdKinematics::forward_rows`](super::SimdKinematics)) and each link's
//! spheres four at a time in [`f32x4`] lanes — a link's spheres against an obstacle, and
//! one link's sphere against four of the other's.

use super::{Sphere, SphereArm};
use crate::collision::{Lanes, SphereScene};
use crate::robot::simd_fk::RowPose;
use wide::f32x4;

/// Four spheres of one link in its joint frame (a link's last chunk repeats its last
/// sphere: a repeated sphere answers as the sphere does).
#[derive(Clone, Copy, Debug)]
pub(super) struct Chunk {
    x: f32x4,
    y: f32x4,
    z: f32x4,
    r: f32x4,
}

impl Chunk {
    /// `spheres` in chunks of four.
    pub(super) fn of(spheres: &[Sphere]) -> Vec<Self> {
        spheres
            .chunks(4)
            .map(|c| {
                let at = |k: usize| c[k.min(c.len() - 1)];
                let lanes =
                    |f: &dyn Fn(&Sphere) -> f32| f32x4::from([0, 1, 2, 3].map(|k| f(&at(k))));
                Self {
                    x: lanes(&|s| s.c[0]),
                    y: lanes(&|s| s.c[1]),
                    z: lanes(&|s| s.c[2]),
                    r: lanes(&|s| s.r),
                }
            })
            .collect()
    }

    /// The same spheres with radii grown by `margin` (never below zero).
    pub(super) fn inflated(&self, margin: f32) -> Self {
        Self {
            r: (self.r + f32x4::splat(margin)).max(f32x4::splat(0.0)),
            ..*self
        }
    }
}

/// Four links' bounding-sphere radii, and which of the four lanes are links (the last
/// chunk repeats the last link).
#[derive(Clone, Copy, Debug)]
pub(super) struct BoundChunk {
    r: f32x4,
    lanes: u32,
}

impl BoundChunk {
    /// The bounding spheres' radii `radii` in chunks of four.
    pub(super) fn of(radii: &[f32]) -> Vec<Self> {
        radii
            .chunks(4)
            .map(|c| Self {
                r: f32x4::from([0, 1, 2, 3].map(|k| c[k.min(c.len() - 1)])),
                lanes: (1u32 << c.len()) - 1,
            })
            .collect()
    }
}

/// Four link pairs checked for self-collision: their links and the squared distance
/// within which their bounding spheres meet (the last chunk repeats the last pair).
#[derive(Clone, Copy, Debug)]
pub(super) struct PairChunk {
    a: [usize; 4],
    b: [usize; 4],
    reach2: f32x4,
    lanes: u32,
}

impl PairChunk {
    /// `pairs` (indices of links whose bounding radii are `radii`) in chunks of four.
    pub(super) fn of(pairs: &[(usize, usize)], radii: &[f32]) -> Vec<Self> {
        pairs
            .chunks(4)
            .map(|c| {
                let at = |k: usize| c[k.min(c.len() - 1)];
                let reach = |k: usize| radii[at(k).0] + radii[at(k).1];
                Self {
                    a: [0, 1, 2, 3].map(|k| at(k).0),
                    b: [0, 1, 2, 3].map(|k| at(k).1),
                    reach2: f32x4::from([0, 1, 2, 3].map(|k| reach(k) * reach(k))),
                    lanes: (1u32 << c.len()) - 1,
                }
            })
            .collect()
    }
}

/// A chunk's sphere centres in world coordinates.
type Placed = [f32x4; 3];

/// Buffers of a single-configuration query; keep one per thread.
#[derive(Clone, Debug, Default)]
pub struct OneScratch {
    frames: Vec<RowPose>,
    /// The links' bounding-sphere centres, one coordinate per array, padded to a
    /// multiple of four by repeating the last link's.
    bounds: [Vec<f32>; 3],
    centers: Vec<Placed>,
    placed: Vec<bool>,
}

impl OneScratch {
    /// Empty buffers.
    pub const fn new() -> Self {
        Self {
            frames: Vec::new(),
            bounds: [Vec::new(), Vec::new(), Vec::new()],
            centers: Vec::new(),
            placed: Vec::new(),
        }
    }
}

/// The point `p` of a joint frame in world coordinates (`m` the frame's rows).
#[inline(always)]
fn apply(m: &[[f32; 4]; 3], p: [f32; 3]) -> [f32; 3] {
    std::array::from_fn(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3])
}

impl SphereArm {
    /// Whether the robot at the one configuration `q` touches an obstacle of `scene` or
    /// itself: what [`SphereArm::collides`] answers with `f32` lanes, up to rounding at
    /// contact, with each link's spheres four at a time.
    ///
    /// ```
    /// use pathmodes::collision::{PlacedShape, PoseSpec, ShapeSpec, SphereScene, World};
    /// use pathmodes::robot::{CollisionModel, OneScratch, Robot, RobotCollider, SphereArm, SphereScratch};
    /// let urdf = r#"<robot name="r">
    ///   <link name="base"/>
    ///   <link name="arm"><collision><origin xyz="0.5 0 0"/>
    ///     <geometry><sphere radius="0.1"/></geometry></collision></link>
    ///   <joint name="turn" type="continuous">
    ///     <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    ///   </joint>
    /// </robot>"#;
    /// let robot = Robot::from_urdf_str(urdf, std::path::Path::new(".")).unwrap();
    /// let collider = RobotCollider::with_geometry(&robot, &robot, CollisionModel::Spheres, None).unwrap();
    /// let model = SphereArm::new(&robot, &collider, &[0], &[0.0]).unwrap();
    /// // A post on the +y axis: the arm turned by a quarter turn reaches it.
    /// let post = PlacedShape::new(
    ///     ShapeSpec::Box { half_extents: [0.05, 0.05, 0.5] },
    ///     PoseSpec { xyz: [0.0, 0.5, 0.0], ..Default::default() },
    /// );
    /// let world = World::from_specs(&[post], std::path::Path::new(".")).unwrap();
    /// let scene = SphereScene::from_world(&world).unwrap();
    /// let (mut one, mut lanes) = (OneScratch::new(), SphereScratch::new());
    /// for q in [0.0f32, 0.5, 1.4, 1.5708, 1.7, 3.0] {
    ///     let many = model.collides(&scene, &[q], &mut lanes);
    ///     assert_eq!(model.state_collides(&scene, &[q], &mut one), many, "at {q}");
    /// }
    /// assert!(model.state_collides(&scene, &[1.5708], &mut one));
    /// ```
    // Always inlined, like `collides`, so that a caller compiled for wider
    // instructions gets it compiled for them.
    #[inline(always)]
    pub fn state_collides(&self, scene: &SphereScene, q: &[f32], scratch: &mut OneScratch) -> bool {
        self.kinematics.forward_rows(q, &mut scratch.frames);
        let OneScratch {
            frames,
            bounds,
            centers,
            placed,
        } = scratch;
        placed.clear();
        placed.resize(self.links.len(), false);
        centers.resize(self.chunks.len(), [f32x4::splat(0.0); 3]);
        let padded = 4 * self.bound_chunks.len();
        for b in bounds.iter_mut() {
            b.resize(padded, 0.0);
        }
        for (k, l) in self.links.iter().enumerate() {
            let m = frames[l.frame].map(|row| row.to_array());
            let c = apply(&m, l.bound.c);
            for (b, c) in bounds.iter_mut().zip(c) {
                b[k] = c;
            }
        }
        if let Some(last) = self.links.len().checked_sub(1) {
            for b in bounds.iter_mut() {
                let v = b[last];
                b[last + 1..].fill(v);
            }
        }
        // Four links' bounds against each obstacle they may reach, then a hit link's
        // spheres against that obstacle.
        for (j, chunk) in self.bound_chunks.iter().enumerate() {
            let lanes =
                |b: &[f32]| f32x4::from([b[4 * j], b[4 * j + 1], b[4 * j + 2], b[4 * j + 3]]);
            let (x, y, z) = (lanes(&bounds[0]), lanes(&bounds[1]), lanes(&bounds[2]));
            let reach = SphereScene::reach(x, y, z, chunk.r).lane_max();
            for p in scene.primitives() {
                if p.min_distance > reach {
                    break;
                }
                let (gap, limit) = p.contact(x, y, z, chunk.r);
                let mut hit = gap.simd_le(limit).to_bitmask() & chunk.lanes;
                while hit != 0 {
                    let k = 4 * j + hit.trailing_zeros() as usize;
                    hit &= hit - 1;
                    self.place_chunks(k, frames, centers, placed);
                    let l = &self.links[k];
                    for (c, &[x, y, z]) in self.chunks[l.chunks.clone()]
                        .iter()
                        .zip(&centers[l.chunks.clone()])
                    {
                        if p.hits(x, y, z, c.r) {
                            return true;
                        }
                    }
                }
            }
        }
        self.state_self_collides(frames, bounds, centers, placed)
    }

    /// The world centres of link `k`'s spheres (`m` its joint frame's rows), once per
    /// query.
    #[inline(always)]
    fn place_chunks(
        &self,
        k: usize,
        frames: &[RowPose],
        centers: &mut [Placed],
        placed: &mut [bool],
    ) {
        if placed[k] {
            return;
        }
        placed[k] = true;
        let l = &self.links[k];
        let m = frames[l.frame].map(|row| row.to_array());
        let s = |i: usize, j: usize| f32x4::splat(m[i][j]);
        let rows = [
            [s(0, 0), s(0, 1), s(0, 2), s(0, 3)],
            [s(1, 0), s(1, 1), s(1, 2), s(1, 3)],
            [s(2, 0), s(2, 1), s(2, 2), s(2, 3)],
        ];
        for (c, out) in self.chunks[l.chunks.clone()]
            .iter()
            .zip(&mut centers[l.chunks.clone()])
        {
            *out = rows.map(|r| r[0].mul_add(c.x, r[1].mul_add(c.y, r[2].mul_add(c.z, r[3]))));
        }
    }

    #[inline(always)]
    fn state_self_collides(
        &self,
        frames: &[RowPose],
        bounds: &[Vec<f32>; 3],
        centers: &mut [Placed],
        placed: &mut [bool],
    ) -> bool {
        let [bxs, bys, bzs] = bounds;
        // The pairs' bounding spheres four pairs at a time; the spheres of the pairs
        // whose bounds meet.
        for chunk in &self.pair_chunks {
            let gather =
                |v: &[f32], i: &[usize; 4]| f32x4::from([v[i[0]], v[i[1]], v[i[2]], v[i[3]]]);
            let dx = gather(bxs, &chunk.a) - gather(bxs, &chunk.b);
            let dy = gather(bys, &chunk.a) - gather(bys, &chunk.b);
            let dz = gather(bzs, &chunk.a) - gather(bzs, &chunk.b);
            let mut meet = (dx * dx + dy * dy + dz * dz)
                .simd_le(chunk.reach2)
                .to_bitmask()
                & chunk.lanes;
            while meet != 0 {
                let lane = meet.trailing_zeros() as usize;
                meet &= meet - 1;
                if self.pair_collides(
                    chunk.a[lane],
                    chunk.b[lane],
                    frames,
                    bounds,
                    centers,
                    placed,
                ) {
                    return true;
                }
            }
        }
        false
    }

    /// Whether links `a` and `b`, whose bounding spheres meet, touch.
    #[inline(always)]
    fn pair_collides(
        &self,
        a: usize,
        b: usize,
        frames: &[RowPose],
        bounds: &[Vec<f32>; 3],
        centers: &mut [Placed],
        placed: &mut [bool],
    ) -> bool {
        let [bxs, bys, bzs] = bounds;
        let (la, lb) = (&self.links[a], &self.links[b]);
        self.place_chunks(a, frames, centers, placed);
        self.place_chunks(b, frames, centers, placed);
        // Link a's spheres that reach into b's bound, each against all of b's.
        let [bx, by, bz] = [bxs[b], bys[b], bzs[b]].map(f32x4::splat);
        let br = f32x4::splat(lb.bound.r);
        for (ca, pa) in self.chunks[la.chunks.clone()]
            .iter()
            .zip(&centers[la.chunks.clone()])
        {
            let (dx, dy, dz) = (pa[0] - bx, pa[1] - by, pa[2] - bz);
            let reach = ca.r + br;
            let mut near = (dx * dx + dy * dy + dz * dz)
                .simd_le(reach * reach)
                .to_bitmask();
            while near != 0 {
                let lane = near.trailing_zeros() as usize;
                near &= near - 1;
                let sx = f32x4::splat(pa[0].to_array()[lane]);
                let sy = f32x4::splat(pa[1].to_array()[lane]);
                let sz = f32x4::splat(pa[2].to_array()[lane]);
                let sr = f32x4::splat(ca.r.to_array()[lane]);
                for (cb, pb) in self.chunks[lb.chunks.clone()]
                    .iter()
                    .zip(&centers[lb.chunks.clone()])
                {
                    let (dx, dy, dz) = (pb[0] - sx, pb[1] - sy, pb[2] - sz);
                    let reach = cb.r + sr;
                    if (dx * dx + dy * dy + dz * dz).any_le(reach * reach) {
                        return true;
                    }
                }
            }
        }
        false
    }
}

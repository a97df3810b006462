//! The single-configuration check of a [`SphereArm`]: one configuration's joint frames
//! in row form ([`SimdKinematics::forward_rows`](super::SimdKinematics)) and each link's
//! spheres four at a time in [`f32x4`] lanes — a link's spheres against an obstacle, and
//! one link's sphere against four of the other's.

use super::{Sphere, SphereArm, SphereLink};
use crate::collision::{Lanes, SphereScene};
use crate::robot::simd_fk::RowPose;
use wide::f32x4;

/// Four spheres of one link in its joint frame (a link's last chunk repeats its last
/// sphere: a repeated sphere answers as the sphere does).
#[derive(Clone, Copy, Debug)]
struct Chunk {
    x: f32x4,
    y: f32x4,
    z: f32x4,
    r: f32x4,
}

impl Chunk {
    /// `spheres` in chunks of four.
    fn of(spheres: &[Sphere]) -> Vec<Self> {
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
}

/// Four links' bounding spheres: their joint frames, centres in them and radii, and
/// which of the four lanes are links (the last chunk repeats the last link).
#[derive(Clone, Copy, Debug)]
struct BoundChunk {
    frames: [usize; 4],
    c: [f32x4; 3],
    r: f32x4,
    lanes: u32,
}

impl BoundChunk {
    /// The bounding spheres of `links` in chunks of four.
    fn of(links: &[SphereLink]) -> Vec<Self> {
        (0..links.len().div_ceil(4))
            .map(|j| {
                let at = |lane: usize| &links[(4 * j + lane).min(links.len() - 1)];
                let lanes =
                    |f: &dyn Fn(&Sphere) -> f32| f32x4::from([0, 1, 2, 3].map(|l| f(&at(l).bound)));
                Self {
                    frames: [0, 1, 2, 3].map(|l| at(l).frame),
                    c: [lanes(&|s| s.c[0]), lanes(&|s| s.c[1]), lanes(&|s| s.c[2])],
                    r: lanes(&|s| s.r),
                    lanes: (1u32 << (links.len() - 4 * j).min(4)) - 1,
                }
            })
            .collect()
    }
}

/// The self pairs of one link `a` with up to four links of one chunk of links: `a`'s
/// bounding sphere against theirs in one test.
#[derive(Clone, Copy, Debug)]
struct PairRow {
    a: usize,
    chunk: usize,
    /// The lanes of the chunk that are `a`'s partners.
    partners: u32,
    /// The squared distance within which `a`'s bound meets each lane's.
    reach2: f32x4,
}

impl PairRow {
    /// `pairs` (indices into `links`) as rows.
    fn of(pairs: &[(usize, usize)], links: &[SphereLink]) -> Vec<Self> {
        let mut rows: Vec<Self> = Vec::new();
        for &(a, b) in pairs {
            let (chunk, lane) = (b / 4, b % 4);
            let at = match rows.iter().position(|r| r.a == a && r.chunk == chunk) {
                Some(at) => at,
                None => {
                    rows.push(Self {
                        a,
                        chunk,
                        partners: 0,
                        reach2: f32x4::splat(0.0),
                    });
                    rows.len() - 1
                }
            };
            let row = &mut rows[at];
            row.partners |= 1 << lane;
            let mut reach2 = row.reach2.to_array();
            reach2[lane] = (links[a].bound.r + links[b].bound.r).powi(2);
            row.reach2 = f32x4::from(reach2);
        }
        rows
    }
}

/// A sphere model's spheres, link bounds and self pairs in the four-lane form of the
/// single-configuration check.
#[derive(Clone, Debug)]
pub(super) struct Single {
    /// Every link's spheres in chunks of four.
    chunks: Vec<Chunk>,
    /// Per link, its range of `chunks`.
    link_chunks: Vec<std::ops::Range<usize>>,
    /// The links' bounding spheres four at a time.
    bounds: Vec<BoundChunk>,
    /// The self pairs by link and chunk of partners.
    pairs: Vec<PairRow>,
}

impl Single {
    /// The four-lane form of `links` (their spheres ranges of `spheres`) and `pairs`.
    pub(super) fn of(links: &[SphereLink], spheres: &[Sphere], pairs: &[(usize, usize)]) -> Self {
        let mut chunks = Vec::new();
        let link_chunks = links
            .iter()
            .map(|l| {
                let first = chunks.len();
                chunks.extend(Chunk::of(&spheres[l.spheres.clone()]));
                first..chunks.len()
            })
            .collect();
        Self {
            chunks,
            link_chunks,
            bounds: BoundChunk::of(links),
            pairs: PairRow::of(pairs, links),
        }
    }
}

/// A chunk's sphere centres in world coordinates.
type Placed = [f32x4; 3];

/// Buffers of a single-configuration query; keep one per thread.
#[derive(Clone, Debug, Default)]
pub struct OneScratch {
    frames: Vec<RowPose>,
    /// The links' bounding-sphere centres four links at a time (x, y, z; the last
    /// chunk repeats the last link).
    bounds: Vec<[f32x4; 3]>,
    centers: Vec<Placed>,
    placed: Vec<bool>,
}

impl OneScratch {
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

/// Link `k`'s bounding-sphere centre (in world coordinates).
#[inline(always)]
fn bound_of(bounds: &[[f32x4; 3]], k: usize) -> [f32; 3] {
    bounds[k / 4].map(|v| v.to_array()[k % 4])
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
        centers.resize(self.single.chunks.len(), [f32x4::splat(0.0); 3]);
        // The bounds' centres four links at a time: row i of their four frames,
        // transposed, holds coordinate i's coefficients lane by lane.
        bounds.clear();
        for chunk in &self.single.bounds {
            let [f0, f1, f2, f3] = chunk.frames.map(|f| &frames[f]);
            let c = &chunk.c;
            bounds.push(std::array::from_fn(|i| {
                let [k0, k1, k2, k3] = f32x4::transpose([f0[i], f1[i], f2[i], f3[i]]);
                (k0 * c[0] + k1 * c[1]) + (k2 * c[2] + k3)
            }));
        }
        // Four links' bounds against each obstacle they may reach, then a hit link's
        // spheres against that obstacle.
        for (j, (chunk, &[x, y, z])) in self.single.bounds.iter().zip(bounds.iter()).enumerate() {
            let reach = SphereScene::reach(x, y, z, chunk.r).lane_max();
            let r = chunk.r;
            let (low, high) = ([x - r, y - r, z - r], [x + r, y + r, z + r]);
            for p in scene.primitives() {
                if p.min_distance > reach {
                    break;
                }
                // The primitive's box first: one test for every kind, and most miss.
                let apart = (high[0].simd_lt(f32x4::splat(p.lo[0]))
                    | low[0].simd_gt(f32x4::splat(p.hi[0])))
                    | (high[1].simd_lt(f32x4::splat(p.lo[1]))
                        | low[1].simd_gt(f32x4::splat(p.hi[1])))
                    | (high[2].simd_lt(f32x4::splat(p.lo[2]))
                        | low[2].simd_gt(f32x4::splat(p.hi[2])));
                if apart.to_bitmask() & chunk.lanes == chunk.lanes {
                    continue;
                }
                let (gap, limit) = p.contact(x, y, z, r);
                let mut hit = gap.simd_le(limit).to_bitmask() & chunk.lanes;
                while hit != 0 {
                    let k = 4 * j + hit.trailing_zeros() as usize;
                    hit &= hit - 1;
                    self.place_chunks(k, frames, centers, placed);
                    let at = self.single.link_chunks[k].clone();
                    for (c, &[x, y, z]) in self.single.chunks[at.clone()].iter().zip(&centers[at]) {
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
        let m = frames[self.links[k].frame].map(|row| row.to_array());
        let s = |i: usize, j: usize| f32x4::splat(m[i][j]);
        let rows = [
            [s(0, 0), s(0, 1), s(0, 2), s(0, 3)],
            [s(1, 0), s(1, 1), s(1, 2), s(1, 3)],
            [s(2, 0), s(2, 1), s(2, 2), s(2, 3)],
        ];
        let at = self.single.link_chunks[k].clone();
        for (c, out) in self.single.chunks[at.clone()].iter().zip(&mut centers[at]) {
            *out = rows.map(|r| r[0].mul_add(c.x, r[1].mul_add(c.y, r[2].mul_add(c.z, r[3]))));
        }
    }

    #[inline(always)]
    fn state_self_collides(
        &self,
        frames: &[RowPose],
        bounds: &[[f32x4; 3]],
        centers: &mut [Placed],
        placed: &mut [bool],
    ) -> bool {
        // One link's bound against four partners' at a time; the spheres of the pairs
        // whose bounds meet.
        for row in &self.single.pairs {
            let [x, y, z] = bounds[row.chunk];
            let [ax, ay, az] = bound_of(bounds, row.a).map(f32x4::splat);
            let (dx, dy, dz) = (x - ax, y - ay, z - az);
            let mut meet = (dx * dx + dy * dy + dz * dz)
                .simd_le(row.reach2)
                .to_bitmask()
                & row.partners;
            while meet != 0 {
                let b = 4 * row.chunk + meet.trailing_zeros() as usize;
                meet &= meet - 1;
                if self.pair_collides(row.a, b, frames, bounds, centers, placed) {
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
        bounds: &[[f32x4; 3]],
        centers: &mut [Placed],
        placed: &mut [bool],
    ) -> bool {
        let (at_a, at_b) = (&self.single.link_chunks[a], &self.single.link_chunks[b]);
        self.place_chunks(a, frames, centers, placed);
        self.place_chunks(b, frames, centers, placed);
        // Link a's spheres that reach into b's bound, each against all of b's.
        let [bx, by, bz] = bound_of(bounds, b).map(f32x4::splat);
        let br = f32x4::splat(self.links[b].bound.r);
        for (ca, pa) in self.single.chunks[at_a.clone()]
            .iter()
            .zip(&centers[at_a.clone()])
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
                for (cb, pb) in self.single.chunks[at_b.clone()]
                    .iter()
                    .zip(&centers[at_b.clone()])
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

//! [`RobotCollider`]: self-collision and world collision of a robot at given link poses.

use super::link_shapes::{CollisionModel, LinkShape, build_link_shapes, pose_to_parry};
use super::model::Robot;
use super::obb::Obb;
use super::srdf::Srdf;
use crate::collision::World;
use crate::error::Result;
use nalgebra::Isometry3;
use parry3d::bounding_volume::Aabb;
use parry3d::math::{Pose, Vector};
use parry3d::query::{DefaultQueryDispatcher, QueryDispatcher};
use parry3d::shape::Shape;

/// What a configuration collides with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Contact {
    /// Two links of the robot touch (indices into [`Robot::links`], `a < b`).
    SelfCollision {
        /// One link.
        a: usize,
        /// The other.
        b: usize,
    },
    /// A link touches an obstacle of the world.
    World {
        /// The link.
        link: usize,
        /// The obstacle's index in the world.
        obstacle: usize,
    },
}

/// Buffers a collision query fills (world poses and bounding-sphere centres of the
/// links and shapes); reuse one per thread to allocate nothing after the first query.
#[derive(Clone, Debug, Default)]
pub struct CollisionScratch {
    links: Vec<Pose>,
    link_centers: Vec<Vector>,
    shapes: Vec<Pose>,
    shape_centers: Vec<Vector>,
}

impl CollisionScratch {
    /// Empty buffers.
    pub const fn new() -> Self {
        Self {
            links: Vec::new(),
            link_centers: Vec::new(),
            shapes: Vec::new(),
            shape_centers: Vec::new(),
        }
    }
}

/// The collision shapes of a robot's links and the link pairs to check against each
/// other.
///
/// Self-collision is checked for every pair of links that both have shapes, except:
/// links joined by fixed joints (they form one rigid body and never move against each
/// other), *adjacent* bodies (a body and its parent body — across fixed joints, so that
/// the Panda's hand counts as adjacent to link 7), and the SRDF's `disable_collisions`
/// pairs. SRDF pairs naming links the robot does not have are skipped with a note.
///
/// Every query first compares bounding spheres (per link, then per shape) and only then
/// asks parry3d's exact intersection test, so far-apart links cost a few multiplications.
#[derive(Clone, Debug)]
pub struct RobotCollider {
    model: CollisionModel,
    shapes: Vec<LinkShape>,
    /// Per link, the range of its shapes in `shapes`.
    ranges: Vec<(usize, usize)>,
    /// Per link, a bounding sphere of all its shapes in the link frame (centre, radius).
    link_spheres: Vec<(Vector, f32)>,
    /// Links with shapes, in index order.
    links_with_shapes: Vec<usize>,
    self_pairs: Vec<(usize, usize)>,
    link_names: Vec<String>,
    notes: Vec<String>,
}

impl RobotCollider {
    /// The collider of `robot` with its own `<collision>` geometry, as `model` says
    /// ([`CollisionModel::Spheres`] here means: the robot's geometry is already spheres).
    pub fn new(robot: &Robot, model: CollisionModel, srdf: Option<&Srdf>) -> Result<Self> {
        Self::with_geometry(robot, robot, model, srdf)
    }

    /// The collider of `robot` with the `<collision>` geometry of `geometry`'s links,
    /// matched by name — for the spherized model, `geometry` is the `*_spherized.urdf`.
    pub fn with_geometry(
        robot: &Robot,
        geometry: &Robot,
        model: CollisionModel,
        srdf: Option<&Srdf>,
    ) -> Result<Self> {
        let mut shapes = build_link_shapes(robot, geometry, model)?;
        shapes.sort_by_key(|s| s.link);
        let n = robot.links().len();
        let mut ranges = vec![(0, 0); n];
        let mut i = 0;
        while i < shapes.len() {
            let link = shapes[i].link;
            let start = i;
            while i < shapes.len() && shapes[i].link == link {
                i += 1;
            }
            ranges[link] = (start, i);
        }
        let link_spheres = (0..n)
            .map(|l| bounding_sphere(&shapes[ranges[l].0..ranges[l].1]))
            .collect();
        let links_with_shapes: Vec<usize> = (0..n).filter(|&l| ranges[l].1 > ranges[l].0).collect();
        let mut notes = Vec::new();
        let mut disabled = vec![false; n * n];
        if let Some(srdf) = srdf {
            for (a, b) in &srdf.disabled_collisions {
                match (robot.link_index(a), robot.link_index(b)) {
                    (Some(a), Some(b)) => {
                        disabled[a * n + b] = true;
                        disabled[b * n + a] = true;
                    }
                    _ => notes.push(format!(
                        "SRDF disable_collisions {a:?}–{b:?}: link not in robot {:?}; skipped",
                        robot.name()
                    )),
                }
            }
        }
        let body: Vec<usize> = (0..n).map(|l| robot.rigid_body_of(l)).collect();
        let parent_body = |l: usize| robot.parent_link(body[l]).map(|p| body[p]);
        let mut self_pairs = Vec::new();
        for (k, &a) in links_with_shapes.iter().enumerate() {
            for &b in &links_with_shapes[k + 1..] {
                let adjacent = body[a] == body[b]
                    || parent_body(a) == Some(body[b])
                    || parent_body(b) == Some(body[a]);
                if !adjacent && !disabled[a * n + b] {
                    self_pairs.push((a, b));
                }
            }
        }
        Ok(Self {
            model,
            shapes,
            ranges,
            link_spheres,
            links_with_shapes,
            self_pairs,
            link_names: robot.links().iter().map(|l| l.name.clone()).collect(),
            notes,
        })
    }

    /// The collider of `model` for the robot read from `urdf`: its own geometry for
    /// meshes; for [`CollisionModel::Spheres`], the geometry of `<stem>_spherized.urdf`
    /// in the same folder (e.g. `panda_spherized.urdf` next to `panda.urdf`).
    pub fn for_model(
        robot: &Robot,
        urdf: &std::path::Path,
        model: CollisionModel,
        srdf: Option<&Srdf>,
    ) -> Result<Self> {
        match model {
            CollisionModel::Spheres => {
                let stem = urdf.file_stem().unwrap_or_default().to_string_lossy();
                let path = urdf.with_file_name(format!("{stem}_spherized.urdf"));
                let spheres = Robot::from_urdf_file(&path)?;
                Self::with_geometry(robot, &spheres, model, srdf)
            }
            CollisionModel::Meshes { .. } | CollisionModel::ConvexParts => {
                Self::new(robot, model, srdf)
            }
        }
    }

    /// The model the shapes were built for.
    pub fn model(&self) -> CollisionModel {
        self.model
    }

    /// Every shape, grouped by link.
    pub fn shapes(&self) -> &[LinkShape] {
        &self.shapes
    }

    /// The shapes of link `link`.
    pub fn link_shapes(&self, link: usize) -> &[LinkShape] {
        let (a, b) = self.ranges[link];
        &self.shapes[a..b]
    }

    /// The link pairs checked for self-collision (`a < b`).
    pub fn self_pairs(&self) -> &[(usize, usize)] {
        &self.self_pairs
    }

    /// Warnings from building (SRDF pairs naming unknown links).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The first contact of the robot with itself or with `world` when its links are at
    /// `poses` (world poses indexed like [`Robot::links`], e.g. from
    /// [`forward_kinematics`](super::forward_kinematics)); `None` when it is free.
    ///
    /// `scratch` holds the shapes' world poses between calls (no allocation once grown).
    pub fn first_contact(
        &self,
        poses: &[Isometry3<f64>],
        world: &World,
        scratch: &mut CollisionScratch,
    ) -> Option<Contact> {
        self.place(poses, scratch);
        self.world_contact_placed(world, scratch)
            .or_else(|| self.self_contact_placed(scratch))
    }

    /// Only the self-collision part of [`RobotCollider::first_contact`].
    pub fn self_contact(
        &self,
        poses: &[Isometry3<f64>],
        scratch: &mut CollisionScratch,
    ) -> Option<Contact> {
        self.place(poses, scratch);
        self.self_contact_placed(scratch)
    }

    /// Only the world part of [`RobotCollider::first_contact`].
    pub fn world_contact(
        &self,
        poses: &[Isometry3<f64>],
        world: &World,
        scratch: &mut CollisionScratch,
    ) -> Option<Contact> {
        self.place(poses, scratch);
        self.world_contact_placed(world, scratch)
    }

    /// `panda_link5 with panda_link0` or `panda_link5 with box "shelf_top"`.
    pub fn describe(&self, contact: Contact, world: &World) -> String {
        match contact {
            Contact::SelfCollision { a, b } => {
                format!(
                    "{} with {} (self-collision)",
                    self.link_names[a], self.link_names[b]
                )
            }
            Contact::World { link, obstacle } => match world.obstacles().get(obstacle) {
                Some(o) => format!("{} with {} {:?}", self.link_names[link], o.kind, o.name),
                None => format!("{} with obstacle {obstacle}", self.link_names[link]),
            },
        }
    }

    /// World poses and bounding-sphere centres of every link with shapes and every shape.
    fn place(&self, poses: &[Isometry3<f64>], scratch: &mut CollisionScratch) {
        let n = self.link_spheres.len();
        scratch.links.resize(n, Pose::IDENTITY);
        scratch.link_centers.resize(n, Vector::ZERO);
        scratch.shapes.resize(self.shapes.len(), Pose::IDENTITY);
        scratch
            .shape_centers
            .resize(self.shapes.len(), Vector::ZERO);
        for &l in &self.links_with_shapes {
            let pose = pose_to_parry(&poses[l]);
            scratch.links[l] = pose;
            scratch.link_centers[l] = pose.transform_point(self.link_spheres[l].0);
        }
        for (k, s) in self.shapes.iter().enumerate() {
            let link = &scratch.links[s.link];
            if s.is_ball {
                // A ball's orientation does not matter: place its centre only.
                let c = link.transform_point(s.local.translation);
                scratch.shapes[k] = Pose::from_translation(c);
                scratch.shape_centers[k] = c;
            } else {
                let pose = *link * s.local;
                scratch.shapes[k] = pose;
                scratch.shape_centers[k] = pose.transform_point(s.center);
            }
        }
    }

    fn world_contact_placed(&self, world: &World, scratch: &CollisionScratch) -> Option<Contact> {
        if world.is_empty() {
            return None;
        }
        for &l in &self.links_with_shapes {
            let (a, b) = self.ranges[l];
            if b - a > 1
                && !world.touches_box(&sphere_box(scratch.link_centers[l], self.link_spheres[l].1))
            {
                continue;
            }
            for k in a..b {
                let s = &self.shapes[k];
                let pose = &scratch.shapes[k];
                let aabb = sphere_box(scratch.shape_centers[k], s.radius);
                let mut found = None;
                let obb = (!s.is_ball).then(|| Obb::new(&s.local_aabb, pose));
                world.any_in_box(&aabb, |i| {
                    let o = &world.obstacles()[i];
                    if let Some(obb) = &obb
                        && obb.apart(&Obb::new(&o.shape.compute_local_aabb(), &o.pose))
                    {
                        return false;
                    }
                    let pos12 = pose.inv_mul(&o.pose);
                    let hit = touch(&pos12, &*s.shape, &*o.shape)
                        && s.exact
                            .as_ref()
                            .is_none_or(|m| touch(&pos12, &**m, &*o.shape));
                    if hit {
                        found = Some(i);
                    }
                    hit
                });
                if let Some(obstacle) = found {
                    return Some(Contact::World { link: l, obstacle });
                }
            }
        }
        None
    }

    fn self_contact_placed(&self, scratch: &CollisionScratch) -> Option<Contact> {
        let centers = &scratch.shape_centers;
        for &(a, b) in &self.self_pairs {
            let ra = self.link_spheres[a].1;
            let rb = self.link_spheres[b].1;
            let gap = scratch.link_centers[a] - scratch.link_centers[b];
            if gap.length_squared() > (ra + rb) * (ra + rb) {
                continue;
            }
            let (a0, a1) = self.ranges[a];
            let (b0, b1) = self.ranges[b];
            let side = |lo: usize, hi: usize| {
                self.shapes[lo..hi]
                    .iter()
                    .zip(&centers[lo..hi])
                    .zip(&scratch.shapes[lo..hi])
            };
            for ((si, ci), pi) in side(a0, a1) {
                for ((sj, cj), pj) in side(b0, b1) {
                    let reach = si.radius + sj.radius;
                    if (*ci - *cj).length_squared() > reach * reach {
                        continue;
                    }
                    if shapes_touch(si, pi, sj, pj) {
                        return Some(Contact::SelfCollision { a, b });
                    }
                }
            }
        }
        None
    }
}

/// Whether two shapes whose bounding spheres overlap touch.
fn shapes_touch(s1: &LinkShape, p1: &Pose, s2: &LinkShape, p2: &Pose) -> bool {
    if s1.is_ball && s2.is_ball {
        return true;
    }
    if Obb::new(&s1.local_aabb, p1).apart(&Obb::new(&s2.local_aabb, p2)) {
        return false;
    }
    let pos12 = p1.inv_mul(p2);
    if !touch(&pos12, &*s1.shape, &*s2.shape) {
        return false;
    }
    match (&s1.exact, &s2.exact) {
        (None, None) => true,
        (m1, m2) => {
            let g1 = m1.as_ref().unwrap_or(&s1.shape);
            let g2 = m2.as_ref().unwrap_or(&s2.shape);
            touch(&pos12, &**g1, &**g2)
        }
    }
}

/// Whether two shapes at relative pose `pos12` touch or overlap. An unsupported pair
/// counts as touching: never call a state free unchecked.
#[inline]
fn touch(pos12: &Pose, g1: &dyn Shape, g2: &dyn Shape) -> bool {
    DefaultQueryDispatcher
        .intersection_test(pos12, g1, g2)
        .map_or(true, |r| r.intersecting)
}

fn sphere_box(center: Vector, radius: f32) -> Aabb {
    let r = Vector::splat(radius);
    Aabb::new(center - r, center + r)
}

/// A sphere (in the link frame) around the bounding spheres of `shapes`.
fn bounding_sphere(shapes: &[LinkShape]) -> (Vector, f32) {
    if shapes.is_empty() {
        return (Vector::ZERO, 0.0);
    }
    let centers: Vec<Vector> = shapes
        .iter()
        .map(|s| s.local.transform_point(s.center))
        .collect();
    let mid = centers.iter().copied().sum::<Vector>() / centers.len() as f32;
    let radius = shapes
        .iter()
        .zip(&centers)
        .map(|(s, c)| (*c - mid).length() + s.radius)
        .fold(0.0f32, f32::max);
    (mid, radius)
}

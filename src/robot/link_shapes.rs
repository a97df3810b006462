//! Building parry shapes for the `<collision>` elements of a robot's links.

use super::model::{LinkGeometry, Robot};
use crate::collision::mesh::load_mesh;
use crate::error::{Error, Result};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use parry3d::bounding_volume::Aabb;
use parry3d::math::{Pose, Rotation, Vector};
use parry3d::shape::SharedShape;
use parry3d::transformation::vhacd::VHACDParameters;
use rayon::prelude::*;
use std::collections::{HashMap, HashSet};
use std::path::PathBuf;

/// How a robot's links are represented for collision checking.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CollisionModel {
    /// The URDF's `<collision>` geometry. Meshes become their **convex hull** (one per
    /// mesh file) unless `exact`: hulls are fast and conservative (they fill concave
    /// parts). With `exact`, a contact of the hull is confirmed on the triangle mesh,
    /// which is exact on the surface (a shape wholly inside a mesh is not detected).
    Meshes {
        /// Keep triangle meshes instead of their convex hulls.
        exact: bool,
    },
    /// Collision spheres (a `*_spherized.urdf`): a fast approximation (the shared
    /// models are close to the meshes but not strictly outside them).
    Spheres,
    /// Like `Meshes { exact: false }`, but a markedly concave mesh (its hull at least
    /// [`CONCAVE_RATIO`] times its volume) has its hull's contacts confirmed on a convex
    /// decomposition of the mesh (parry's V-HACD; every part is the hull of a piece of
    /// the mesh's own triangles). Convex meshes cost exactly what hulls cost; concave
    /// ones stop reporting contacts in their hollows (the UR5's forearm against its
    /// wrist in folded poses).
    ConvexParts,
}

/// A mesh whose convex hull is at least this many times its volume is decomposed by
/// [`CollisionModel::ConvexParts`] (the Panda's meshes are all below 1.01; the UR5's
/// forearm and upper arm are 1.54 and 1.46, the Robotiq gripper's parts 1.4–2.5).
pub const CONCAVE_RATIO: f32 = 1.2;

/// The default is [`CollisionModel::ConvexParts`]: hulls where the meshes are convex,
/// and no false contacts in the hollows of concave ones (with plain hulls 93 of the
/// UR5's 700 MotionBenchMaker start and goal states are in collision; with convex parts
/// none is).
impl Default for CollisionModel {
    fn default() -> Self {
        CollisionModel::ConvexParts
    }
}

impl CollisionModel {
    /// `"meshes"` (convex hulls), `"exact-meshes"`, `"spheres"` or `"convex-parts"`.
    pub fn as_str(self) -> &'static str {
        match self {
            CollisionModel::Meshes { exact: false } => "meshes",
            CollisionModel::Meshes { exact: true } => "exact-meshes",
            CollisionModel::Spheres => "spheres",
            CollisionModel::ConvexParts => "convex-parts",
        }
    }
}

impl std::str::FromStr for CollisionModel {
    type Err = Error;

    /// `"meshes"`, `"exact-meshes"`, `"spheres"` or `"convex-parts"` (the names of
    /// [`CollisionModel::as_str`]).
    ///
    /// ```
    /// use pathmodes::robot::CollisionModel;
    /// assert_eq!("spheres".parse::<CollisionModel>().unwrap(), CollisionModel::Spheres);
    /// assert_eq!("exact-meshes".parse::<CollisionModel>().unwrap(), CollisionModel::Meshes { exact: true });
    /// assert_eq!("convex-parts".parse::<CollisionModel>().unwrap(), CollisionModel::ConvexParts);
    /// assert!("boxes".parse::<CollisionModel>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "meshes" => Ok(CollisionModel::Meshes { exact: false }),
            "exact-meshes" => Ok(CollisionModel::Meshes { exact: true }),
            "spheres" => Ok(CollisionModel::Spheres),
            "convex-parts" => Ok(CollisionModel::ConvexParts),
            other => Err(Error::InvalidProblem {
                message: format!(
                    "unknown collision model {other:?}; known: meshes, exact-meshes, spheres, convex-parts"
                ),
            }),
        }
    }
}

/// One collision shape of a link, in parry's `f32` types.
#[derive(Clone)]
pub struct LinkShape {
    /// Index of the link it belongs to.
    pub link: usize,
    /// `"box"`, `"cylinder"`, `"sphere"`, `"capsule"`, `"convex hull"`, `"convex parts"`
    /// or `"mesh"`.
    pub kind: &'static str,
    /// The shape, in its own frame.
    pub shape: SharedShape,
    /// Pose of the shape's frame in the link frame (with the Y→Z turn of cylinders).
    pub local: Pose,
    /// Centre of the shape's bounding sphere, in the shape's frame.
    pub center: Vector,
    /// Radius of the shape's bounding sphere.
    pub radius: f32,
    /// Whether the shape is a ball (its bounding sphere is the shape itself).
    pub is_ball: bool,
    /// The shape's bounding box in its own frame.
    pub local_aabb: Aabb,
    /// The finer shape that decides when `shape` (a convex hull) touches something: the
    /// triangle mesh with [`CollisionModel::Meshes`]` { exact: true }`, the convex parts
    /// of a concave mesh with [`CollisionModel::ConvexParts`].
    pub exact: Option<SharedShape>,
}

impl std::fmt::Debug for LinkShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LinkShape")
            .field("link", &self.link)
            .field("kind", &self.kind)
            .field("radius", &self.radius)
            .finish_non_exhaustive()
    }
}

/// The parry pose of an `f64` isometry.
pub fn pose_to_parry(p: &Isometry3<f64>) -> Pose {
    let t = p.translation.vector;
    let q = p.rotation.coords;
    Pose::from_parts(
        Vector::new(t.x as f32, t.y as f32, t.z as f32),
        Rotation::from_xyzw(q.x as f32, q.y as f32, q.z as f32, q.w as f32).normalize(),
    )
}

/// Build the shapes of every `<collision>` element of `geometry`'s links, attached to the
/// links of `robot` with the same names (usually `geometry` is `robot`; for the spherized
/// model it is the spherized URDF). Meshes are loaded once per file and scale.
pub(crate) fn build_link_shapes(
    robot: &Robot,
    geometry: &Robot,
    model: CollisionModel,
) -> Result<Vec<LinkShape>> {
    // Meshes first, each file and scale once, in parallel (a convex decomposition takes
    // tenths of a second); the first failing mesh in file order is the error reported.
    let mut keys: Vec<(PathBuf, [f64; 3])> = Vec::new();
    let mut seen = HashSet::new();
    for c in geometry.links().iter().flat_map(|l| &l.collisions) {
        if let LinkGeometry::Mesh { path, scale, .. } = &c.geometry
            && seen.insert(mesh_key(path, *scale))
        {
            keys.push((path.clone(), *scale));
        }
    }
    let built: Vec<Result<(SharedShape, Option<SharedShape>)>> = keys
        .par_iter()
        .map(|(path, scale)| mesh_shapes(path, *scale, model))
        .collect();
    let mut cache: HashMap<MeshKey, (SharedShape, Option<SharedShape>)> = HashMap::new();
    for ((path, scale), shapes) in keys.iter().zip(built) {
        cache.insert(mesh_key(path, *scale), shapes?);
    }
    let mut shapes = Vec::new();
    for source in geometry.links() {
        if source.collisions.is_empty() {
            continue;
        }
        let link = robot
            .link_index(&source.name)
            .ok_or_else(|| Error::MissingLink {
                robot: robot.name().into(),
                referrer: format!("the collision model ({:?})", geometry.name()),
                link: source.name.clone(),
            })?;
        for c in &source.collisions {
            let what = format!("link {:?} collision {:?}", source.name, c.geometry.kind());
            let bad = |message: String| Error::Shape {
                what: what.clone(),
                message,
            };
            let positive = |name: &str, v: f64| {
                if v.is_finite() && v > 0.0 {
                    Ok(v as f32)
                } else {
                    Err(bad(format!("{name} must be a positive number, got {v}")))
                }
            };
            let mut frame = c.origin;
            let mut exact = None;
            let (shape, kind) = match &c.geometry {
                LinkGeometry::Box { size } => (
                    SharedShape::cuboid(
                        positive("size x", size[0])? / 2.0,
                        positive("size y", size[1])? / 2.0,
                        positive("size z", size[2])? / 2.0,
                    ),
                    "box",
                ),
                LinkGeometry::Sphere { radius } => {
                    (SharedShape::ball(positive("radius", *radius)?), "sphere")
                }
                LinkGeometry::Capsule { radius, length } => {
                    let r = positive("radius", *radius)?;
                    let h = if length.is_finite() && *length >= 0.0 {
                        *length as f32 / 2.0
                    } else {
                        return Err(bad(format!("length must be ≥ 0, got {length}")));
                    };
                    (SharedShape::capsule_z(h, r), "capsule")
                }
                LinkGeometry::Cylinder { radius, length } => {
                    let r = positive("radius", *radius)?;
                    let h = positive("length", *length)? / 2.0;
                    // parry's cylinders stand on Y; URDF's on Z.
                    frame *= UnitQuaternion::from_axis_angle(
                        &Vector3::x_axis(),
                        std::f64::consts::FRAC_PI_2,
                    );
                    (SharedShape::cylinder(h, r), "cylinder")
                }
                LinkGeometry::Mesh { path, scale, .. } => {
                    // Every mesh of `geometry` was built above.
                    let (hull, finer) = cache[&mesh_key(path, *scale)].clone();
                    let kind = match (&finer, model) {
                        (None, _) => "convex hull",
                        (Some(_), CollisionModel::ConvexParts) => "convex parts",
                        (Some(_), _) => "mesh",
                    };
                    exact = finer;
                    (hull, kind)
                }
            };
            let sphere = shape.compute_local_bounding_sphere();
            shapes.push(LinkShape {
                link,
                kind,
                is_ball: shape.as_ball().is_some(),
                local_aabb: shape.compute_local_aabb(),
                shape,
                local: pose_to_parry(&frame),
                center: sphere.center,
                radius: sphere.radius,
                exact,
            });
        }
    }
    Ok(shapes)
}

/// A mesh file at a scale, as a map key.
type MeshKey = (PathBuf, [u64; 3]);

fn mesh_key(path: &std::path::Path, scale: [f64; 3]) -> MeshKey {
    (path.to_path_buf(), scale.map(f64::to_bits))
}

/// The convex hull of a mesh file, and the finer shape `model` confirms its contacts
/// on: the triangle mesh (exact meshes), the convex parts of a concave mesh (convex
/// parts), or none.
fn mesh_shapes(
    path: &std::path::Path,
    scale: [f64; 3],
    model: CollisionModel,
) -> Result<(SharedShape, Option<SharedShape>)> {
    let mesh = load_mesh(path, scale)?;
    let hull = SharedShape::convex_hull(&mesh.vertices).ok_or_else(|| Error::Mesh {
        path: path.to_path_buf(),
        message: format!(
            "the {} vertices have no convex hull (all on one line, or degenerate)",
            mesh.vertices.len()
        ),
    })?;
    match model {
        CollisionModel::Meshes { exact: true } => {}
        CollisionModel::ConvexParts => {
            let parts = concave(&hull, &mesh.vertices, &mesh.triangles)
                .then(|| convex_parts(&mesh.vertices, &mesh.triangles));
            return Ok((hull, parts));
        }
        _ => return Ok((hull, None)),
    }
    let trimesh = SharedShape::trimesh(mesh.vertices, mesh.triangles).map_err(|e| Error::Mesh {
        path: path.to_path_buf(),
        message: format!("not a usable triangle mesh: {e}"),
    })?;
    Ok((hull, Some(trimesh)))
}

/// Whether `hull` holds markedly more volume than the closed mesh it was built from
/// ([`CONCAVE_RATIO`]; the volume by the divergence theorem, either orientation); a
/// mesh that encloses no volume keeps its hull.
fn concave(hull: &SharedShape, vertices: &[Vector], triangles: &[[u32; 3]]) -> bool {
    let volume: f32 = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            a.dot(b.cross(c)) / 6.0
        })
        .sum();
    let hull_volume = hull.mass_properties(1.0).mass();
    volume.abs() > 0.0 && hull_volume >= CONCAVE_RATIO * volume.abs()
}

/// A convex decomposition of a mesh (V-HACD at a resolution of 32 voxels, at most 16
/// parts): a compound of the hulls of the mesh's own triangles in each part.
fn convex_parts(vertices: &[Vector], triangles: &[[u32; 3]]) -> SharedShape {
    let params = VHACDParameters {
        resolution: 32,
        max_convex_hulls: 16,
        ..VHACDParameters::default()
    };
    SharedShape::convex_decomposition_with_params(vertices, triangles, &params)
}

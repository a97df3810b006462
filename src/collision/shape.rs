//! Building parry shapes from [`ShapeSpec`]s, and placing them with their pose.

use super::mesh::{Closure, MeshData, load_mesh};
use super::rotation::from_axis_angle;
use super::{PlacedShape, RigidPose, ShapeSpec};
use crate::error::{Error, Result};
use parry3d::math::{Pose, Vector};
use parry3d::shape::{SharedShape, TriMeshFlags};
use std::path::Path;

/// A parry shape at a pose, with the name and kind it was built from.
#[derive(Clone)]
pub struct Placed {
    /// Name for reports (the spec's, or a default such as `"obstacle 3"`).
    pub name: String,
    /// The kind (`"box"`, `"mesh"`, ...).
    pub kind: &'static str,
    /// The parry shape, in its own frame.
    pub shape: SharedShape,
    /// Pose of the parry shape's frame (includes the Z-axis fix of cylinders).
    pub pose: Pose,
    /// The same pose in `f64`.
    pub pose64: RigidPose,
}

impl std::fmt::Debug for Placed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Placed")
            .field("name", &self.name)
            .field("kind", &self.kind)
            .field("pose", &self.pose64)
            .finish()
    }
}

/// Build a placed shape; `default_name` is used when the spec has no name, and mesh
/// files are resolved against `base_dir`. Returns a note when the pose's quaternion was
/// normalized.
///
/// ```
/// use pathmodes::collision::{PlacedShape, PoseSpec, ShapeSpec, shape::place};
/// let spec = PlacedShape::new(
///     ShapeSpec::Cylinder { radius: 0.5, half_height: 2.0 },
///     PoseSpec::default(),
/// );
/// let (placed, note) = place(&spec, "part 0", std::path::Path::new(".")).unwrap();
/// assert!(note.is_none());
/// // The cylinder's axis is Z: its box is 4 tall in z.
/// let aabb = placed.shape.compute_aabb(&placed.pose);
/// assert!((aabb.maxs.z - 2.0).abs() < 1e-6 && (aabb.maxs.y - 0.5).abs() < 1e-6);
/// let bad = PlacedShape::new(ShapeSpec::Sphere { radius: -1.0 }, PoseSpec::default());
/// assert!(place(&bad, "part 0", std::path::Path::new(".")).is_err());
/// ```
pub fn place(
    spec: &PlacedShape,
    default_name: &str,
    base_dir: &Path,
) -> Result<(Placed, Option<String>)> {
    let name = spec
        .name
        .clone()
        .unwrap_or_else(|| default_name.to_string());
    let (pose64, note) = spec.pose.resolve(&name)?;
    let (shape, frame) = build(&spec.shape, &name, base_dir)?;
    let pose64 = pose64.compose(&frame);
    Ok((
        Placed {
            name,
            kind: spec.shape.kind(),
            shape,
            pose: pose64.to_parry(),
            pose64,
        },
        note,
    ))
}

/// The parry shape of `spec` and the pose of its parry frame in the spec's frame
/// (the identity except for cylinders, whose parry axis is Y).
pub fn build(spec: &ShapeSpec, what: &str, base_dir: &Path) -> Result<(SharedShape, RigidPose)> {
    let bad = |message: String| Error::Shape {
        what: what.to_string(),
        message,
    };
    let positive = |name: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v as f32)
        } else {
            Err(bad(format!("{name} must be a positive number, got {v}")))
        }
    };
    let identity = RigidPose::IDENTITY;
    Ok(match spec {
        ShapeSpec::Box { half_extents: h } => {
            let [x, y, z] = [
                positive("half_extents[0]", h[0])?,
                positive("half_extents[1]", h[1])?,
                positive("half_extents[2]", h[2])?,
            ];
            (SharedShape::cuboid(x, y, z), identity)
        }
        ShapeSpec::Sphere { radius } => (SharedShape::ball(positive("radius", *radius)?), identity),
        ShapeSpec::Capsule {
            radius,
            half_height,
        } => {
            let r = positive("radius", *radius)?;
            if !(half_height.is_finite() && *half_height >= 0.0) {
                return Err(bad(format!(
                    "half_height must be a number ≥ 0, got {half_height}"
                )));
            }
            (SharedShape::capsule_z(*half_height as f32, r), identity)
        }
        ShapeSpec::Cylinder {
            radius,
            half_height,
        } => {
            let r = positive("radius", *radius)?;
            let h = positive("half_height", *half_height)?;
            let y_to_z = RigidPose {
                translation: [0.0; 3],
                rotation: from_axis_angle([1.0, 0.0, 0.0], std::f64::consts::FRAC_PI_2),
            };
            (SharedShape::cylinder(h, r), y_to_z)
        }
        ShapeSpec::ConvexMesh { file, scale } => {
            let path = base_dir.join(file);
            let mesh = load_mesh(&path, *scale)?;
            let hull = SharedShape::convex_hull(&mesh.vertices).ok_or_else(|| Error::Mesh {
                path: path.clone(),
                message: format!(
                    "the {} vertices have no convex hull (all on one line, or degenerate)",
                    mesh.vertices.len()
                ),
            })?;
            (hull, identity)
        }
        ShapeSpec::Mesh { file, scale } => {
            let path = base_dir.join(file);
            let mut mesh = load_mesh(&path, *scale)?;
            // A closed mesh is built oriented outward, with the pseudo-normals that let
            // `World` tell its inside (a solid); an open one stays a surface.
            let flags = match mesh.closure() {
                Closure::Closed { outward } => {
                    if !outward {
                        mesh.triangles.iter_mut().for_each(|t| t.swap(1, 2));
                    }
                    TriMeshFlags::ORIENTED | TriMeshFlags::MERGE_DUPLICATE_VERTICES
                }
                Closure::Open { .. } => TriMeshFlags::empty(),
            };
            let trimesh = SharedShape::trimesh_with_flags(mesh.vertices, mesh.triangles, flags)
                .map_err(|e| Error::Mesh {
                    path: path.clone(),
                    message: format!("not a usable triangle mesh: {e}"),
                })?;
            (trimesh, identity)
        }
    })
}

/// Whether `placed` is a closed triangle mesh whose inside is part of it (see
/// [`Closure`]); `Some(boundary_edges)` when it is an open one (a surface only), `None`
/// for every other shape and for closed meshes.
pub(crate) fn open_mesh_edges(placed: &Placed) -> Option<usize> {
    let mesh = placed.shape.as_trimesh()?;
    if mesh.pseudo_normals_if_oriented().is_some() {
        return None;
    }
    let data = MeshData {
        vertices: mesh.vertices().to_vec(),
        triangles: mesh.indices().to_vec(),
    };
    match data.closure() {
        Closure::Open { boundary_edges } => Some(boundary_edges),
        Closure::Closed { .. } => None,
    }
}

/// Whether `placed` is a closed mesh (oriented, with pseudo-normals): a solid whose
/// inside collides although no triangle is touched.
pub(crate) fn is_solid_mesh(placed: &Placed) -> bool {
    placed
        .shape
        .as_trimesh()
        .is_some_and(|m| m.pseudo_normals_if_oriented().is_some())
}

/// The largest distance from the origin of the shape's parent frame to any point of the
/// shape placed at `pose` (bounded through the shape's bounding sphere).
pub fn reach(shape: &SharedShape, pose: &Pose) -> f32 {
    let sphere = shape.compute_local_bounding_sphere();
    let center: Vector = pose * sphere.center;
    center.length() + sphere.radius
}

//! Import of a MoveIt planning scene (YAML, as `moveit_msgs/PlanningScene`) as obstacles.
//!
//! Read: `world.collision_objects[*]` with `id`, an optional object `pose`, `primitives`
//! (`box`, `sphere`, `cylinder`, by name or by `shape_msgs/SolidPrimitive` code) and
//! `primitive_poses` (relative to the object pose), and an optional `header.frame_id`
//! resolved through `fixed_frame_transforms`. Positions and orientations may be lists
//! (`[x, y, z]`, `[x, y, z, w]`) or maps (`{x: .., y: ..}`). Everything else in the file
//! (robot state, allowed collisions) is ignored. Cones, inline meshes and planes are
//! refused with an error that names the object.
//!
//! ```
//! use pathmodes::collision::ShapeSpec;
//! use pathmodes::io::parse_moveit_scene;
//! let yaml = r#"
//! world:
//!   collision_objects:
//!     - id: can
//!       primitives: [{type: cylinder, dimensions: [0.14, 0.03]}]
//!       primitive_poses: [{position: [0.5, 0, 0.1], orientation: [0, 0, 0, 1]}]
//! "#;
//! let scene = parse_moveit_scene(yaml, std::path::Path::new("scene.yaml")).unwrap();
//! assert_eq!(scene.obstacles.len(), 1);
//! assert_eq!(scene.obstacles[0].name.as_deref(), Some("can"));
//! assert_eq!(
//!     scene.obstacles[0].shape,
//!     ShapeSpec::Cylinder { radius: 0.03, half_height: 0.07 }
//! );
//! assert_eq!(scene.obstacles[0].pose.xyz, [0.5, 0.0, 0.1]);
//! ```

use crate::collision::{PlacedShape, PoseSpec, RigidPose, ShapeSpec, rotation};
use crate::error::{Error, Result};
use serde::Deserialize;
use std::path::Path;

/// The obstacles of a planning scene.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MoveItScene {
    /// The scene's `name` (often empty).
    pub name: String,
    /// One obstacle per primitive, named by the object `id` (`id/k` for the k-th
    /// primitive of an object with several), with poses in the planning frame.
    pub obstacles: Vec<PlacedShape>,
    /// Warnings (e.g. zero quaternions read as the identity, as MoveIt does).
    pub notes: Vec<String>,
}

/// Read the planning-scene YAML file at `path`.
pub fn load_moveit_scene(path: &Path) -> Result<MoveItScene> {
    let text = crate::io::read_text(path)?;
    parse_moveit_scene(&text, path)
}

/// Parse planning-scene YAML; `path` is only used in error messages.
pub fn parse_moveit_scene(text: &str, path: &Path) -> Result<MoveItScene> {
    let parse = |message: String| Error::Parse {
        path: path.to_path_buf(),
        message,
    };
    let scene: SceneMsg = serde_yaml_ng::from_str(text).map_err(|e| parse(e.to_string()))?;
    let mut out = MoveItScene {
        name: scene.name.clone(),
        ..Default::default()
    };
    for object in &scene.world.collision_objects {
        let frame = frame_pose(&scene, object, &mut out.notes).map_err(&parse)?;
        add_object(object, &frame, &mut out).map_err(&parse)?;
    }
    Ok(out)
}

fn add_object(
    object: &CollisionObjectMsg,
    frame: &RigidPose,
    out: &mut MoveItScene,
) -> Result<(), String> {
    let id = &object.id;
    match &object.operation {
        None | Some(Operation::Code(0 | 2)) => {}
        Some(Operation::Name(n)) if n.eq_ignore_ascii_case("add") => {}
        Some(op) => {
            return Err(format!(
                "collision object {id:?}: operation {op:?} is not supported (only ADD)"
            ));
        }
    }
    if !object.meshes.is_empty() || !object.planes.is_empty() {
        return Err(format!(
            "collision object {id:?}: inline meshes and planes are not supported; use primitives"
        ));
    }
    if object.primitives.len() != object.primitive_poses.len() {
        return Err(format!(
            "collision object {id:?} has {} primitives but {} primitive_poses",
            object.primitives.len(),
            object.primitive_poses.len()
        ));
    }
    let base = match &object.pose {
        Some(p) => frame.compose(&p.resolve(&format!("{id} pose"), &mut out.notes)?),
        None => *frame,
    };
    let several = object.primitives.len() > 1;
    for (k, (primitive, pose)) in object
        .primitives
        .iter()
        .zip(&object.primitive_poses)
        .enumerate()
    {
        let name = if several {
            format!("{id}/{k}")
        } else {
            id.clone()
        };
        let shape = primitive.shape(&name)?;
        let pose = base.compose(&pose.resolve(&name, &mut out.notes)?);
        out.obstacles
            .push(PlacedShape::new(shape, pose.to_spec()).named(name));
    }
    Ok(())
}

/// The pose of the object's header frame in the planning frame.
fn frame_pose(
    scene: &SceneMsg,
    object: &CollisionObjectMsg,
    notes: &mut Vec<String>,
) -> Result<RigidPose, String> {
    let frame = object
        .header
        .as_ref()
        .map(|h| h.frame_id.trim_start_matches('/'))
        .unwrap_or("");
    if frame.is_empty() || frame == "world" {
        return Ok(RigidPose::IDENTITY);
    }
    let known = scene
        .fixed_frame_transforms
        .iter()
        .find(|t| t.child_frame_id.trim_start_matches('/') == frame)
        .ok_or_else(|| {
            format!(
                "collision object {:?} is in frame {frame:?}, which fixed_frame_transforms does not give",
                object.id
            )
        })?;
    let t = &known.transform;
    PoseMsg {
        position: t.translation.clone(),
        orientation: t.rotation.clone(),
    }
    .resolve(&format!("frame {frame}"), notes)
}

#[derive(Deserialize)]
struct SceneMsg {
    #[serde(default)]
    name: String,
    #[serde(default)]
    world: WorldMsg,
    #[serde(default)]
    fixed_frame_transforms: Vec<FrameTransformMsg>,
}

#[derive(Default, Deserialize)]
struct WorldMsg {
    #[serde(default)]
    collision_objects: Vec<CollisionObjectMsg>,
}

#[derive(Deserialize)]
struct HeaderMsg {
    #[serde(default)]
    frame_id: String,
}

#[derive(Deserialize)]
struct FrameTransformMsg {
    child_frame_id: String,
    transform: TransformMsg,
}

#[derive(Deserialize)]
struct TransformMsg {
    translation: Vec3Msg,
    rotation: QuatMsg,
}

#[derive(Deserialize)]
struct CollisionObjectMsg {
    #[serde(default)]
    id: String,
    header: Option<HeaderMsg>,
    pose: Option<PoseMsg>,
    #[serde(default)]
    primitives: Vec<PrimitiveMsg>,
    #[serde(default)]
    primitive_poses: Vec<PoseMsg>,
    #[serde(default)]
    meshes: Vec<serde_yaml_ng::Value>,
    #[serde(default)]
    planes: Vec<serde_yaml_ng::Value>,
    operation: Option<Operation>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum Operation {
    Code(i64),
    Name(String),
}

#[derive(Deserialize)]
struct PrimitiveMsg {
    #[serde(rename = "type")]
    kind: PrimitiveKind,
    #[serde(default)]
    dimensions: Vec<f64>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum PrimitiveKind {
    Code(i64),
    Name(String),
}

impl PrimitiveMsg {
    /// `shape_msgs/SolidPrimitive`: BOX = 1 `[x, y, z]`, SPHERE = 2 `[r]`,
    /// CYLINDER = 3 `[height, r]`, CONE = 4 `[height, r]`.
    fn shape(&self, name: &str) -> Result<ShapeSpec, String> {
        let kind = match &self.kind {
            PrimitiveKind::Code(1) => "box".to_string(),
            PrimitiveKind::Code(2) => "sphere".to_string(),
            PrimitiveKind::Code(3) => "cylinder".to_string(),
            PrimitiveKind::Code(4) => "cone".to_string(),
            PrimitiveKind::Code(c) => format!("type {c}"),
            PrimitiveKind::Name(n) => n.to_ascii_lowercase(),
        };
        let d = &self.dimensions;
        let want = |n: usize| {
            if d.len() == n {
                Ok(())
            } else {
                Err(format!(
                    "{name}: a {kind} primitive needs {n} dimensions, got {d:?}"
                ))
            }
        };
        match kind.as_str() {
            "box" => {
                want(3)?;
                Ok(ShapeSpec::Box {
                    half_extents: [d[0] / 2.0, d[1] / 2.0, d[2] / 2.0],
                })
            }
            "sphere" => {
                want(1)?;
                Ok(ShapeSpec::Sphere { radius: d[0] })
            }
            "cylinder" => {
                want(2)?;
                Ok(ShapeSpec::Cylinder {
                    radius: d[1],
                    half_height: d[0] / 2.0,
                })
            }
            other => Err(format!(
                "{name}: {other} primitives are not supported (box, sphere, cylinder are)"
            )),
        }
    }
}

#[derive(Clone, Deserialize)]
struct PoseMsg {
    position: Vec3Msg,
    orientation: QuatMsg,
}

impl PoseMsg {
    fn resolve(&self, what: &str, notes: &mut Vec<String>) -> Result<RigidPose, String> {
        let xyz = self.position.xyz();
        let mut q = self.orientation.xyzw();
        if q.iter().all(|c| *c == 0.0) {
            notes.push(format!(
                "{what}: empty quaternion read as the identity (as MoveIt does)"
            ));
            q = rotation::IDENTITY;
        }
        let (pose, note) = PoseSpec::from_quat(xyz, q)
            .resolve(what)
            .map_err(|e| e.to_string())?;
        notes.extend(note);
        Ok(pose)
    }
}

#[derive(Clone, Deserialize)]
#[serde(untagged)]
enum Vec3Msg {
    List([f64; 3]),
    Map { x: f64, y: f64, z: f64 },
}

impl Vec3Msg {
    fn xyz(&self) -> [f64; 3] {
        match *self {
            Vec3Msg::List(v) => v,
            Vec3Msg::Map { x, y, z } => [x, y, z],
        }
    }
}

#[derive(Clone, Deserialize)]
#[serde(untagged)]
enum QuatMsg {
    List([f64; 4]),
    Map { x: f64, y: f64, z: f64, w: f64 },
}

impl QuatMsg {
    fn xyzw(&self) -> [f64; 4] {
        match *self {
            QuatMsg::List(q) => q,
            QuatMsg::Map { x, y, z, w } => [x, y, z, w],
        }
    }
}

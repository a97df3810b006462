//! [`ShapeSpec`] and [`PlacedShape`]: shapes as written in problem files.
//!
//! Both read from one flat table whose `type` says the kind; every other key must belong
//! to that kind, so a typo is an error that names the key:
//!
//! ```
//! use pathmodes::collision::{PlacedShape, ShapeSpec};
//! let wall: PlacedShape = toml::from_str(
//!     r#"type = "box"
//!        name = "wall"
//!        size = [0.1, 4, 2]
//!        pose = { xyz = [5, 0, 1], rpy = [0, 0, 0.3] }"#,
//! )
//! .unwrap();
//! assert_eq!(wall.shape, ShapeSpec::Box { half_extents: [0.05, 2.0, 1.0] });
//! assert_eq!(wall.name.as_deref(), Some("wall"));
//! let err = toml::from_str::<PlacedShape>("type = \"sphere\"\nradius = 1\nhalf_height = 2")
//!     .unwrap_err();
//! assert!(err.to_string().contains("half_height"));
//! ```

use super::PoseSpec;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// A shape in its own frame. Capsules and cylinders have their axis along local **Z**
/// (the URDF and MoveIt convention), centred at the origin.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawShape", tag = "type", rename_all = "snake_case")]
pub enum ShapeSpec {
    /// A box; written `half_extents = [hx, hy, hz]` or `size = [x, y, z]` (full sizes).
    Box {
        /// Half the size along each axis.
        half_extents: [f64; 3],
    },
    /// A ball.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A capsule along Z: a segment of length `2 · half_height` swept by a ball.
    Capsule {
        /// Radius.
        radius: f64,
        /// Half the length of the inner segment.
        half_height: f64,
    },
    /// A cylinder along Z.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Half the height.
        half_height: f64,
    },
    /// The convex hull of the vertices of a mesh file (STL, OBJ or DAE).
    ConvexMesh {
        /// The file, relative to the base directory given when building.
        file: PathBuf,
        /// Scale per axis, applied to the vertices (`scale = 0.001` or `[sx, sy, sz]`).
        scale: [f64; 3],
    },
    /// The triangles of a mesh file (STL, OBJ or DAE). A closed mesh (every edge shared
    /// by two oppositely wound triangles) is a solid: a body inside it collides; an open
    /// one is a surface (its obstacle gets a warning).
    Mesh {
        /// The file, relative to the base directory given when building.
        file: PathBuf,
        /// Scale per axis, applied to the vertices.
        scale: [f64; 3],
    },
}

impl ShapeSpec {
    /// The kind as written in files (`"box"`, `"convex_mesh"`, ...).
    ///
    /// ```
    /// use pathmodes::collision::ShapeSpec;
    /// assert_eq!(ShapeSpec::Sphere { radius: 1.0 }.kind(), "sphere");
    /// ```
    pub fn kind(&self) -> &'static str {
        match self {
            ShapeSpec::Box { .. } => "box",
            ShapeSpec::Sphere { .. } => "sphere",
            ShapeSpec::Capsule { .. } => "capsule",
            ShapeSpec::Cylinder { .. } => "cylinder",
            ShapeSpec::ConvexMesh { .. } => "convex_mesh",
            ShapeSpec::Mesh { .. } => "mesh",
        }
    }
}

/// A shape placed in a frame (the body's frame for robot parts, the world for obstacles),
/// with an optional name used in collision reports.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawShape")]
pub struct PlacedShape {
    /// Name, for reports (e.g. `"wall"`); obstacles without one are named by index.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The shape.
    #[serde(flatten)]
    pub shape: ShapeSpec,
    /// Where the shape's frame is.
    #[serde(default)]
    pub pose: PoseSpec,
}

impl PlacedShape {
    /// An unnamed shape at `pose`.
    pub fn new(shape: ShapeSpec, pose: PoseSpec) -> Self {
        Self {
            name: None,
            shape,
            pose,
        }
    }

    /// The same shape with a name.
    pub fn named(mut self, name: impl Into<String>) -> Self {
        self.name = Some(name.into());
        self
    }
}

/// Every key any shape kind may have; turned into a [`ShapeSpec`] by checking which keys
/// belong to the kind.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShape {
    #[serde(rename = "type")]
    kind: String,
    name: Option<String>,
    pose: Option<PoseSpec>,
    half_extents: Option<[f64; 3]>,
    size: Option<[f64; 3]>,
    radius: Option<f64>,
    half_height: Option<f64>,
    file: Option<PathBuf>,
    scale: Option<Scale>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum Scale {
    Uniform(f64),
    Axes([f64; 3]),
}

impl RawShape {
    fn present(&self) -> Vec<&'static str> {
        let keys = [
            ("half_extents", self.half_extents.is_some()),
            ("size", self.size.is_some()),
            ("radius", self.radius.is_some()),
            ("half_height", self.half_height.is_some()),
            ("file", self.file.is_some()),
            ("scale", self.scale.is_some()),
        ];
        keys.iter().filter(|(_, p)| *p).map(|(k, _)| *k).collect()
    }

    fn shape(self) -> Result<ShapeSpec, String> {
        let kind = self.kind.clone();
        let allowed: &[&str] = match kind.as_str() {
            "box" => &["half_extents", "size"],
            "sphere" => &["radius"],
            "capsule" | "cylinder" => &["radius", "half_height"],
            "convex_mesh" | "mesh" => &["file", "scale"],
            other => {
                return Err(format!(
                    "unknown shape type {other:?}; known: box, sphere, capsule, cylinder, convex_mesh, mesh"
                ));
            }
        };
        if let Some(extra) = self.present().into_iter().find(|k| !allowed.contains(k)) {
            return Err(format!(
                "`{extra}` is not a field of a {kind} (its fields: {})",
                allowed.join(", ")
            ));
        }
        let need = |v: Option<f64>, key: &str| v.ok_or_else(|| format!("a {kind} needs `{key}`"));
        Ok(match kind.as_str() {
            "box" => match (self.half_extents, self.size) {
                (Some(h), None) => ShapeSpec::Box { half_extents: h },
                (None, Some(s)) => ShapeSpec::Box {
                    half_extents: s.map(|c| c / 2.0),
                },
                _ => return Err("a box needs exactly one of `half_extents` or `size`".into()),
            },
            "sphere" => ShapeSpec::Sphere {
                radius: need(self.radius, "radius")?,
            },
            "capsule" => ShapeSpec::Capsule {
                radius: need(self.radius, "radius")?,
                half_height: need(self.half_height, "half_height")?,
            },
            "cylinder" => ShapeSpec::Cylinder {
                radius: need(self.radius, "radius")?,
                half_height: need(self.half_height, "half_height")?,
            },
            _ => {
                let file = self.file.ok_or_else(|| format!("a {kind} needs `file`"))?;
                let scale = match self.scale {
                    None => [1.0; 3],
                    Some(Scale::Uniform(s)) => [s; 3],
                    Some(Scale::Axes(s)) => s,
                };
                if kind == "mesh" {
                    ShapeSpec::Mesh { file, scale }
                } else {
                    ShapeSpec::ConvexMesh { file, scale }
                }
            }
        })
    }
}

impl TryFrom<RawShape> for ShapeSpec {
    type Error = String;

    fn try_from(raw: RawShape) -> Result<Self, String> {
        if raw.name.is_some() || raw.pose.is_some() {
            return Err("a bare shape has no `name` or `pose` (a placed shape does)".into());
        }
        raw.shape()
    }
}

impl TryFrom<RawShape> for PlacedShape {
    type Error = String;

    fn try_from(mut raw: RawShape) -> Result<Self, String> {
        let name = raw.name.take();
        let pose = raw.pose.take().unwrap_or_default();
        let shape = raw.shape()?;
        Ok(Self { name, shape, pose })
    }
}

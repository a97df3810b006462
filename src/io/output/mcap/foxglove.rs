//! `foxglove.SceneUpdate` messages (JSON encoding) and their JSON schema.
//!
//! The message types mirror Foxglove's schema field for field (every field the schema
//! requires is written), so the file opens in Foxglove's 3-D panel. The schema is built
//! here from the same field lists; Foxglove recognizes the message by its schema name.

use super::schemas::time_schema;
use serde::Serialize;
use serde_json::{Value, json};

/// Schema name Foxglove recognizes.
pub const SCHEMA_SCENE_UPDATE: &str = "foxglove.SceneUpdate";

/// `foxglove.SceneUpdate`: entities to add or replace (we never delete).
#[derive(Clone, Debug, Default, Serialize)]
pub struct SceneUpdate {
    /// Always empty.
    pub deletions: Vec<Value>,
    /// Entities to add or replace.
    pub entities: Vec<SceneEntity>,
}

/// `foxglove.Time`.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct Stamp {
    /// Seconds.
    pub sec: u32,
    /// Nanoseconds.
    pub nsec: u32,
}

/// `foxglove.SceneEntity`: a named group of primitives in one frame.
#[derive(Clone, Debug, Default, Serialize)]
pub struct SceneEntity {
    /// Timestamp of the entity.
    pub timestamp: Stamp,
    /// Frame of reference (always `"world"`).
    pub frame_id: String,
    /// Identifier; an entity replaces an earlier one with the same id.
    pub id: String,
    /// Zero: shown until replaced.
    pub lifetime: Stamp,
    /// Whether the entity follows its frame.
    pub frame_locked: bool,
    /// Key–value pairs shown by Foxglove.
    pub metadata: Vec<KeyValue>,
    /// Unused.
    pub arrows: Vec<Value>,
    /// Boxes.
    pub cubes: Vec<Solid>,
    /// Spheres and ellipsoids.
    pub spheres: Vec<Solid>,
    /// Cylinders (axis along z).
    pub cylinders: Vec<Cylinder>,
    /// Line strips, loops and lists.
    pub lines: Vec<Line>,
    /// Triangle lists.
    pub triangles: Vec<Triangles>,
    /// Labels.
    pub texts: Vec<Text>,
    /// Unused.
    pub models: Vec<Value>,
}

/// `foxglove.KeyValuePair`.
#[derive(Clone, Debug, Serialize)]
pub struct KeyValue {
    /// Key.
    pub key: String,
    /// Value.
    pub value: String,
}

/// `foxglove.Vector3` (and `foxglove.Point3`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

impl From<[f64; 3]> for Vector3 {
    fn from([x, y, z]: [f64; 3]) -> Self {
        Self { x, y, z }
    }
}

/// `foxglove.Quaternion`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

impl Default for Quaternion {
    fn default() -> Self {
        Self::from([0.0, 0.0, 0.0, 1.0])
    }
}

impl From<[f64; 4]> for Quaternion {
    fn from([x, y, z, w]: [f64; 4]) -> Self {
        Self { x, y, z, w }
    }
}

/// `foxglove.Pose`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Pose {
    /// Position.
    pub position: Vector3,
    /// Orientation.
    pub orientation: Quaternion,
}

impl Pose {
    /// A pose at `p` with the identity orientation.
    pub fn at(p: [f64; 3]) -> Self {
        Self {
            position: p.into(),
            ..Default::default()
        }
    }
}

/// `foxglove.Color`, components in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Color {
    /// Red.
    pub r: f64,
    /// Green.
    pub g: f64,
    /// Blue.
    pub b: f64,
    /// Opacity.
    pub a: f64,
}

impl Color {
    /// An opaque or translucent colour.
    pub const fn rgba(r: f64, g: f64, b: f64, a: f64) -> Self {
        Self { r, g, b, a }
    }
}

/// `foxglove.CubePrimitive` and `foxglove.SpherePrimitive`: a pose, a size per axis, a
/// colour.
#[derive(Clone, Debug, Serialize)]
pub struct Solid {
    /// Centre and orientation.
    pub pose: Pose,
    /// Full size along each axis.
    pub size: Vector3,
    /// Colour.
    pub color: Color,
}

/// `foxglove.CylinderPrimitive`: axis along z.
#[derive(Clone, Debug, Serialize)]
pub struct Cylinder {
    /// Centre and orientation.
    pub pose: Pose,
    /// Diameters in x and y, height in z.
    pub size: Vector3,
    /// Scale of the bottom face (1 for a cylinder).
    pub bottom_scale: f64,
    /// Scale of the top face.
    pub top_scale: f64,
    /// Colour.
    pub color: Color,
}

/// `foxglove.LinePrimitive`.
#[derive(Clone, Debug, Serialize)]
pub struct Line {
    /// 0 line strip, 1 line loop, 2 line list.
    #[serde(rename = "type")]
    pub kind: u8,
    /// Frame of the points.
    pub pose: Pose,
    /// Width.
    pub thickness: f64,
    /// Whether `thickness` is in pixels.
    pub scale_invariant: bool,
    /// Vertices.
    pub points: Vec<Vector3>,
    /// Colour of the whole line.
    pub color: Color,
    /// Per-point colours (empty: use `color`).
    pub colors: Vec<Color>,
    /// Indices into `points` (empty: all in order).
    pub indices: Vec<u32>,
}

/// Line strip (`Line::kind`).
pub const LINE_STRIP: u8 = 0;
/// Line loop (`Line::kind`).
pub const LINE_LOOP: u8 = 1;
/// Line list: separate segments 0–1, 2–3, ... (`Line::kind`).
pub const LINE_LIST: u8 = 2;

/// `foxglove.TriangleListPrimitive`.
#[derive(Clone, Debug, Serialize)]
pub struct Triangles {
    /// Frame of the points.
    pub pose: Pose,
    /// Vertices, three per triangle unless `indices` are given.
    pub points: Vec<Vector3>,
    /// Colour of the whole mesh.
    pub color: Color,
    /// Per-vertex colours (empty: use `color`).
    pub colors: Vec<Color>,
    /// Vertex indices, three per triangle.
    pub indices: Vec<u32>,
}

/// `foxglove.TextPrimitive`.
#[derive(Clone, Debug, Serialize)]
pub struct Text {
    /// Where the text is.
    pub pose: Pose,
    /// Whether it always faces the camera.
    pub billboard: bool,
    /// Font size.
    pub font_size: f64,
    /// Whether `font_size` is in pixels.
    pub scale_invariant: bool,
    /// Colour.
    pub color: Color,
    /// The text.
    pub text: String,
}

fn object(title: &str, description: &str, properties: Value, required: &[&str]) -> Value {
    json!({"title": title, "description": description, "type": "object",
           "properties": properties, "required": required})
}

fn number(description: &str) -> Value {
    json!({"type": "number", "description": description})
}

fn array(items: Value, description: &str) -> Value {
    json!({"type": "array", "items": items, "description": description})
}

fn vector3(title: &str, description: &str) -> Value {
    let p = json!({"x": number("x"), "y": number("y"), "z": number("z")});
    object(title, description, p, &["x", "y", "z"])
}

fn color(description: &str) -> Value {
    let p = json!({"r": number("Red, 0 to 1"), "g": number("Green, 0 to 1"),
                   "b": number("Blue, 0 to 1"), "a": number("Alpha, 0 to 1")});
    object("foxglove.Color", description, p, &["r", "g", "b", "a"])
}

fn pose(description: &str) -> Value {
    let q = json!({"x": number("x"), "y": number("y"), "z": number("z"), "w": number("w")});
    let p = json!({
        "position": vector3("foxglove.Vector3", "Position"),
        "orientation": object("foxglove.Quaternion", "Orientation", q, &["x", "y", "z", "w"])
    });
    object(
        "foxglove.Pose",
        description,
        p,
        &["position", "orientation"],
    )
}

fn solid(title: &str, description: &str) -> Value {
    let p = json!({"pose": pose("Centre and orientation"),
                   "size": vector3("foxglove.Vector3", "Size along each axis"),
                   "color": color("Colour")});
    object(title, description, p, &["pose", "size", "color"])
}

fn boolean(description: &str) -> Value {
    json!({"type": "boolean", "description": description})
}

fn string(description: &str) -> Value {
    json!({"type": "string", "description": description})
}

fn primitives() -> Value {
    let point = vector3("foxglove.Point3", "A point");
    let int = json!({"type": "integer", "minimum": 0});
    let line_type = json!({"title": "foxglove.LineType", "oneOf": [
        {"title": "LINE_STRIP", "const": 0}, {"title": "LINE_LOOP", "const": 1},
        {"title": "LINE_LIST", "const": 2}]});
    let cylinder = json!({
        "pose": pose("Centre and orientation"),
        "size": vector3("foxglove.Vector3", "Diameters in x and y, height in z"),
        "bottom_scale": number("Scale of the bottom face"),
        "top_scale": number("Scale of the top face"),
        "color": color("Colour")});
    let line = json!({
        "type": line_type, "pose": pose("Frame of the points"),
        "thickness": number("Width"), "scale_invariant": boolean("Thickness in pixels"),
        "points": array(point.clone(), "Vertices"), "color": color("Colour"),
        "colors": array(color("Per-point colour"), "Per-point colours"),
        "indices": array(int.clone(), "Indices into points")});
    let triangles = json!({
        "pose": pose("Frame of the points"), "points": array(point, "Vertices"),
        "color": color("Colour"), "colors": array(color("Per-vertex colour"), "Per-vertex colours"),
        "indices": array(int, "Vertex indices, three per triangle")});
    let text = json!({
        "pose": pose("Position"), "billboard": boolean("Faces the camera"),
        "font_size": number("Font size"), "scale_invariant": boolean("Font size in pixels"),
        "color": color("Colour"), "text": string("Text")});
    let key_value = object(
        "foxglove.KeyValuePair",
        "A key and its value",
        json!({"key": string("Key"), "value": string("Value")}),
        &["key", "value"],
    );
    json!({
        "timestamp": time_schema("Timestamp of the entity"),
        "frame_id": string("Frame of reference"),
        "id": string("Identifier; replaces an earlier entity with the same id"),
        "lifetime": {"type": "object", "title": "duration", "description": "Zero: until replaced",
                     "properties": {"sec": {"type": "integer"},
                                    "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}},
        "frame_locked": boolean("Whether the entity follows its frame"),
        "metadata": array(key_value, "Metadata"),
        "arrows": array(json!({"title": "foxglove.ArrowPrimitive", "type": "object"}), "Arrows"),
        "cubes": array(solid("foxglove.CubePrimitive", "A box"), "Cubes"),
        "spheres": array(solid("foxglove.SpherePrimitive", "A sphere or ellipsoid"), "Spheres"),
        "cylinders": array(object("foxglove.CylinderPrimitive", "A cylinder or cone", cylinder,
            &["pose", "size", "bottom_scale", "top_scale", "color"]), "Cylinders"),
        "lines": array(object("foxglove.LinePrimitive", "A line strip, loop or list", line,
            &["type", "pose", "thickness", "scale_invariant", "points", "color", "colors", "indices"]), "Lines"),
        "triangles": array(object("foxglove.TriangleListPrimitive", "A triangle list", triangles,
            &["pose", "points", "color", "colors", "indices"]), "Triangles"),
        "texts": array(object("foxglove.TextPrimitive", "A text label", text,
            &["pose", "billboard", "font_size", "scale_invariant", "color", "text"]), "Texts"),
        "models": array(json!({"title": "foxglove.ModelPrimitive", "type": "object"}), "Models")
    })
}

/// The JSON schema of `foxglove.SceneUpdate`, with the same titles, fields and required
/// lists as Foxglove's (arrows and models, which we never write, are left open).
pub fn scene_update_schema() -> Value {
    let deletion = object(
        "foxglove.SceneEntityDeletion",
        "Command to remove previously published entities",
        json!({
            "timestamp": time_schema("Only matching entities earlier than this are deleted"),
            "type": {"title": "foxglove.SceneEntityDeletionType",
                     "oneOf": [{"title": "MATCHING_ID", "const": 0}, {"title": "ALL", "const": 1}]},
            "id": string("Identifier to match if type is MATCHING_ID")
        }),
        &["timestamp", "type", "id"],
    );
    let entity = object(
        "foxglove.SceneEntity",
        "A visual element in a 3D scene",
        primitives(),
        &[
            "timestamp",
            "frame_id",
            "id",
            "lifetime",
            "frame_locked",
            "metadata",
            "arrows",
            "cubes",
            "spheres",
            "cylinders",
            "lines",
            "triangles",
            "texts",
            "models",
        ],
    );
    object(
        SCHEMA_SCENE_UPDATE,
        "An update to the entities displayed in a 3D scene",
        json!({"deletions": array(deletion, "Scene entities to delete"),
               "entities": array(entity, "Scene entities to add or replace")}),
        &["deletions", "entities"],
    )
}

//! The scene as a `visualization_msgs/MarkerArray`: every primitive of the default
//! profile's `foxglove.SceneUpdate` as one marker (namespace = the entity's id), so that
//! RViz and Foxglove draw the same picture from either profile.

use super::cdr::CdrWriter;
use super::foxglove::{
    Color, LINE_LIST, LINE_LOOP, Line, Pose, SceneEntity, Solid, Triangles, Vector3,
};
use super::ros2_header::{header, pose, time};
use super::scene_drawing::{marker_size, scene_update};
use crate::modes::ModeSet;

// Marker types and the action of visualization_msgs/Marker.
const CUBE: i32 = 1;
const SPHERE: i32 = 2;
const CYLINDER: i32 = 3;
const LINE_STRIP: i32 = 4;
const LINE_LIST_MARKER: i32 = 5;
const TEXT_VIEW_FACING: i32 = 9;
const TRIANGLE_LIST: i32 = 11;
const ADD: i32 = 0;

/// One marker before encoding.
struct Marker<'a> {
    ns: &'a str,
    id: i32,
    kind: i32,
    pose: Pose,
    scale: [f64; 3],
    color: Color,
    points: Vec<Vector3>,
    text: &'a str,
}

/// The CDR-encoded `MarkerArray` of `set`'s scene and modes.
pub(super) fn marker_array(set: &ModeSet) -> Vec<u8> {
    let update = scene_update(set);
    // Lines drawn "in pixels" in Foxglove need a width in metres here.
    let width = marker_size(set);
    let markers: Vec<Marker> = update
        .entities
        .iter()
        .flat_map(|e| entity_markers(e, width))
        .collect();
    let mut w = CdrWriter::new();
    w.seq_len(markers.len());
    for m in &markers {
        encode(&mut w, m);
    }
    w.finish()
}

fn entity_markers(e: &SceneEntity, width: f64) -> Vec<Marker<'_>> {
    let ns = e.id.as_str();
    let mut out = Vec::new();
    let mut push = |kind: i32, pose: Pose, scale: [f64; 3], color: Color, points, text| {
        let id = i32::try_from(out.len()).unwrap_or(i32::MAX);
        out.push(Marker {
            ns,
            id,
            kind,
            pose,
            scale,
            color,
            points,
            text,
        });
    };
    let size = |s: &Solid| [s.size.x, s.size.y, s.size.z];
    for s in &e.cubes {
        push(CUBE, s.pose, size(s), s.color, Vec::new(), "");
    }
    for s in &e.spheres {
        push(SPHERE, s.pose, size(s), s.color, Vec::new(), "");
    }
    for c in &e.cylinders {
        let scale = [c.size.x, c.size.y, c.size.z];
        push(CYLINDER, c.pose, scale, c.color, Vec::new(), "");
    }
    for l in &e.lines {
        let (kind, points) = line_points(l);
        let thickness = if l.scale_invariant {
            0.5 * width
        } else {
            l.thickness
        };
        push(kind, l.pose, [thickness, 0.0, 0.0], l.color, points, "");
    }
    for t in &e.triangles {
        let scale = [1.0; 3];
        push(
            TRIANGLE_LIST,
            t.pose,
            scale,
            t.color,
            triangle_points(t),
            "",
        );
    }
    for t in &e.texts {
        // A text marker's height is scale.z, in metres.
        let h = 4.0 * width;
        push(
            TEXT_VIEW_FACING,
            t.pose,
            [h, h, h],
            t.color,
            Vec::new(),
            &t.text,
        );
    }
    out
}

/// A Foxglove line as a marker type and its points: a loop becomes a closed strip.
fn line_points(l: &Line) -> (i32, Vec<Vector3>) {
    let mut points: Vec<Vector3> = if l.indices.is_empty() {
        l.points.clone()
    } else {
        l.indices
            .iter()
            .filter_map(|&i| l.points.get(i as usize).copied())
            .collect()
    };
    match l.kind {
        LINE_LIST => (LINE_LIST_MARKER, points),
        LINE_LOOP => {
            if let Some(&first) = points.first() {
                points.push(first);
            }
            (LINE_STRIP, points)
        }
        _ => (LINE_STRIP, points),
    }
}

/// The vertices of a triangle list, three per triangle.
fn triangle_points(t: &Triangles) -> Vec<Vector3> {
    if t.indices.is_empty() {
        t.points.clone()
    } else {
        t.indices
            .iter()
            .filter_map(|&i| t.points.get(i as usize).copied())
            .collect()
    }
}

/// `visualization_msgs/Marker` (Humble), field by field.
fn encode(w: &mut CdrWriter, m: &Marker) {
    header(w);
    w.string(m.ns);
    w.i32(m.id);
    w.i32(m.kind);
    w.i32(ADD);
    let p = m.pose;
    pose(
        w,
        [p.position.x, p.position.y, p.position.z],
        [
            p.orientation.x,
            p.orientation.y,
            p.orientation.z,
            p.orientation.w,
        ],
    );
    for v in m.scale {
        w.f64(v);
    }
    color(w, m.color);
    time(w, 0); // lifetime: forever
    w.bool(false); // frame_locked
    w.seq_len(m.points.len());
    for q in &m.points {
        w.f64(q.x);
        w.f64(q.y);
        w.f64(q.z);
    }
    w.seq_len(0); // colors
    w.string(""); // texture_resource
    header(w); // texture: sensor_msgs/CompressedImage
    w.string(""); // format
    w.seq_len(0); // data
    w.seq_len(0); // uv_coordinates
    w.string(m.text);
    w.string(""); // mesh_resource
    w.string(""); // mesh_file.filename
    w.seq_len(0); // mesh_file.data
    w.bool(false); // mesh_use_embedded_materials
}

fn color(w: &mut CdrWriter, c: Color) {
    for v in [c.r, c.g, c.b, c.a] {
        w.f32(v as f32);
    }
}

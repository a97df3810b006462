//! The picture of a result as `foxglove.SceneUpdate` entities: the space's bounds, the
//! obstacles (discs, polygons, balls, rigid shapes), start and goal, and every mode as a
//! coloured line strip of its 3-D points.

use super::foxglove::{
    Color, Cylinder, KeyValue, LINE_LOOP, LINE_STRIP, Line, Pose, SceneEntity, SceneUpdate, Solid,
    Text, Triangles, Vector3,
};
use crate::collision::mesh::load_mesh;
use crate::collision::{PlacedShape, ShapeSpec};
use crate::io::Scene;
use crate::modes::ModeSet;

const OBSTACLE: Color = Color::rgba(0.55, 0.55, 0.6, 0.8);
const HOLE: Color = Color::rgba(0.8, 0.3, 0.3, 0.6);
const START: Color = Color::rgba(0.1, 0.8, 0.2, 1.0);
const GOAL: Color = Color::rgba(0.9, 0.2, 0.1, 1.0);
const BOUNDS: Color = Color::rgba(0.2, 0.2, 0.2, 1.0);
/// Mode colours, cheapest first (cycled).
const PALETTE: [Color; 8] = [
    Color::rgba(0.12, 0.47, 0.71, 1.0),
    Color::rgba(1.0, 0.5, 0.05, 1.0),
    Color::rgba(0.17, 0.63, 0.17, 1.0),
    Color::rgba(0.84, 0.15, 0.16, 1.0),
    Color::rgba(0.58, 0.4, 0.74, 1.0),
    Color::rgba(0.55, 0.34, 0.29, 1.0),
    Color::rgba(0.89, 0.47, 0.76, 1.0),
    Color::rgba(0.09, 0.75, 0.81, 1.0),
];

/// The colour of mode `k` in the scene.
pub fn mode_color(k: usize) -> Color {
    PALETTE[k % PALETTE.len()]
}

fn entity(id: impl Into<String>) -> SceneEntity {
    SceneEntity {
        frame_id: "world".into(),
        id: id.into(),
        ..Default::default()
    }
}

fn meta(key: &str, value: impl ToString) -> KeyValue {
    KeyValue {
        key: key.into(),
        value: value.to_string(),
    }
}

/// A size that keeps markers visible whatever the scale of the problem.
fn marker_size(set: &ModeSet) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in set.modes.iter().flat_map(|m| &m.points) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let extent = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
    if extent.is_finite() && extent > 0.0 {
        0.01 * extent
    } else {
        0.05
    }
}

/// The scene update drawing `set` (one message holds every entity).
pub fn scene_update(set: &ModeSet) -> SceneUpdate {
    let size = marker_size(set);
    let mut entities = Vec::new();
    if let Some(scene) = &set.scene {
        entities.extend(bounds(scene));
        entities.extend(obstacles(scene));
        for (id, p, c) in [
            ("start", scene.start_point, START),
            ("goal", scene.goal_point, GOAL),
        ] {
            let mut e = entity(id);
            let d = 4.0 * size;
            e.spheres.push(Solid {
                pose: Pose::at(p),
                size: [d, d, d].into(),
                color: c,
            });
            e.texts.push(Text {
                pose: Pose::at([p[0], p[1], p[2] + 2.0 * d]),
                billboard: true,
                font_size: 14.0,
                scale_invariant: true,
                color: c,
                text: id.into(),
            });
            entities.push(e);
        }
    }
    for (k, mode) in set.modes.iter().enumerate() {
        let mut e = entity(format!("mode_{k}"));
        e.metadata = vec![
            meta("cost", mode.cost),
            meta("converged", mode.converged),
            meta("class", mode.class.as_deref().unwrap_or("")),
        ];
        e.lines.push(Line {
            kind: LINE_STRIP,
            pose: Pose::default(),
            thickness: size,
            scale_invariant: false,
            points: mode.points.iter().map(|&p| p.into()).collect(),
            color: mode_color(k),
            colors: Vec::new(),
            indices: Vec::new(),
        });
        entities.push(e);
    }
    SceneUpdate {
        deletions: Vec::new(),
        entities,
    }
}

/// The outline of a plane's or a rigid body's bounds.
fn bounds(scene: &Scene) -> Option<SceneEntity> {
    let b = scene.space.as_ref()?.bounds.as_ref()?;
    let (x, y) = (b.first()?, b.get(1)?);
    let z = scene
        .space
        .as_ref()
        .and_then(|s| s.height)
        .or(b.get(2).map(|z| z[0]))
        .unwrap_or(0.0);
    let mut e = entity("bounds");
    e.lines.push(Line {
        kind: LINE_LOOP,
        pose: Pose::default(),
        thickness: 1.0,
        scale_invariant: true,
        points: [[x[0], y[0]], [x[1], y[0]], [x[1], y[1]], [x[0], y[1]]]
            .iter()
            .map(|p| [p[0], p[1], z].into())
            .collect(),
        color: BOUNDS,
        colors: Vec::new(),
        indices: Vec::new(),
    });
    Some(e)
}

fn obstacles(scene: &Scene) -> Vec<SceneEntity> {
    let mut out = Vec::new();
    // Discs on the plane as flat cylinders, as thick as 1 % of the plane.
    let thickness = scene
        .space
        .as_ref()
        .and_then(|s| s.bounds.as_ref())
        .and_then(|b| b.first())
        .map_or(0.1, |x| 0.01 * (x[1] - x[0]).abs());
    for (i, c) in scene.circles.iter().enumerate() {
        let mut e = entity(format!("circle_{i}"));
        let d = 2.0 * c.radius;
        e.cylinders.push(Cylinder {
            pose: Pose::at([c.center[0], c.center[1], -0.5 * thickness]),
            size: [d, d, thickness].into(),
            bottom_scale: 1.0,
            top_scale: 1.0,
            color: OBSTACLE,
        });
        out.push(e);
    }
    for (i, polygon) in scene.polygons.iter().enumerate() {
        let mut e = entity(format!("polygon_{i}"));
        let points: Vec<Vector3> = polygon.iter().map(|p| [p[0], p[1], 0.0].into()).collect();
        e.triangles.push(Triangles {
            pose: Pose::default(),
            points: points.clone(),
            color: OBSTACLE,
            colors: Vec::new(),
            indices: triangulate(polygon).into_iter().flatten().collect(),
        });
        e.lines.push(Line {
            kind: LINE_LOOP,
            pose: Pose::default(),
            thickness: 1.0,
            scale_invariant: true,
            points,
            color: BOUNDS,
            colors: Vec::new(),
            indices: Vec::new(),
        });
        out.push(e);
    }
    for (i, b) in scene.balls.iter().enumerate() {
        let mut e = entity(format!("ball_{i}"));
        let d = 2.0 * b.radius;
        e.spheres.push(Solid {
            pose: Pose::at(b.center),
            size: [d, d, d].into(),
            color: HOLE,
        });
        out.push(e);
    }
    for (i, shape) in scene.shapes.iter().enumerate() {
        out.push(shape_entity(i, shape));
    }
    out
}

fn shape_entity(i: usize, placed: &PlacedShape) -> SceneEntity {
    let name = placed
        .name
        .clone()
        .unwrap_or_else(|| format!("obstacle {i}"));
    let mut e = entity(format!("shape_{i}"));
    e.metadata.push(meta("name", &name));
    let Ok((pose, _)) = placed.pose.resolve(&name) else {
        e.metadata
            .push(meta("not drawn", "its pose does not resolve"));
        return e;
    };
    let along_z = |dz: f64| {
        let o = crate::collision::rotation::rotate(&pose.rotation, [0.0, 0.0, dz]);
        Pose {
            position: [
                pose.translation[0] + o[0],
                pose.translation[1] + o[1],
                pose.translation[2] + o[2],
            ]
            .into(),
            orientation: pose.rotation.into(),
        }
    };
    let cylinder = |radius: f64, half_height: f64| Cylinder {
        pose: along_z(0.0),
        size: [2.0 * radius, 2.0 * radius, 2.0 * half_height].into(),
        bottom_scale: 1.0,
        top_scale: 1.0,
        color: OBSTACLE,
    };
    match &placed.shape {
        ShapeSpec::Box { half_extents: h } => e.cubes.push(Solid {
            pose: along_z(0.0),
            size: [2.0 * h[0], 2.0 * h[1], 2.0 * h[2]].into(),
            color: OBSTACLE,
        }),
        ShapeSpec::Sphere { radius } => e.spheres.push(Solid {
            pose: along_z(0.0),
            size: [2.0 * radius; 3].into(),
            color: OBSTACLE,
        }),
        ShapeSpec::Cylinder {
            radius,
            half_height,
        } => e.cylinders.push(cylinder(*radius, *half_height)),
        ShapeSpec::Capsule {
            radius,
            half_height,
        } => {
            e.cylinders.push(cylinder(*radius, *half_height));
            for dz in [-half_height, *half_height] {
                e.spheres.push(Solid {
                    pose: along_z(dz),
                    size: [2.0 * radius; 3].into(),
                    color: OBSTACLE,
                });
            }
        }
        ShapeSpec::ConvexMesh { file, scale } | ShapeSpec::Mesh { file, scale } => {
            match load_mesh(file, *scale) {
                Ok(mesh) => e.triangles.push(Triangles {
                    pose: along_z(0.0),
                    points: mesh
                        .vertices
                        .iter()
                        .map(|v| [f64::from(v.x), f64::from(v.y), f64::from(v.z)].into())
                        .collect(),
                    color: OBSTACLE,
                    colors: Vec::new(),
                    indices: mesh.triangles.into_iter().flatten().collect(),
                }),
                // The result may be opened far from the problem's folder; say what is
                // missing rather than failing the export.
                Err(err) => e.metadata.push(meta("not drawn", err)),
            }
        }
    }
    e
}

/// Triangles (index triples) covering a simple polygon, by ear clipping.
fn triangulate(polygon: &[[f64; 2]]) -> Vec<[u32; 3]> {
    let area2: f64 = (0..polygon.len())
        .map(|i| {
            let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum();
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut left: Vec<usize> = (0..polygon.len()).collect();
    if area2 < 0.0 {
        left.reverse(); // counter-clockwise from here on
    }
    let mut out = Vec::new();
    while left.len() > 3 {
        let n = left.len();
        let ear = (0..n).find(|&k| {
            let (a, b, c) = (left[(k + n - 1) % n], left[k], left[(k + 1) % n]);
            let (pa, pb, pc) = (polygon[a], polygon[b], polygon[c]);
            cross(pa, pb, pc) > 0.0
                && left.iter().all(|&j| {
                    j == a
                        || j == b
                        || j == c
                        || !(cross(pa, pb, polygon[j]) >= 0.0
                            && cross(pb, pc, polygon[j]) >= 0.0
                            && cross(pc, pa, polygon[j]) >= 0.0)
                })
        });
        // A degenerate polygon has no ear: draw what was found (the outline is drawn too).
        let Some(k) = ear else { return out };
        out.push([left[(k + n - 1) % n], left[k], left[(k + 1) % n]].map(|i| i as u32));
        left.remove(k);
    }
    if left.len() == 3 {
        out.push([left[0], left[1], left[2]].map(|i| i as u32));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_l_shaped_polygon_is_covered_by_its_triangles() {
        let l = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        for polygon in [l.to_vec(), l.iter().rev().copied().collect()] {
            let triangles = triangulate(&polygon);
            assert_eq!(triangles.len(), polygon.len() - 2);
            let area: f64 = triangles
                .iter()
                .map(|t| {
                    let [a, b, c] = t.map(|i| polygon[i as usize]);
                    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs()
                })
                .sum();
            assert!((area - 3.0).abs() < 1e-12, "area {area}");
        }
    }
}

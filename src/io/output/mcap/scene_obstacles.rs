//! The obstacles of a scene as `foxglove.SceneUpdate` entities: discs, polygons, balls
//! and rigid shapes.

use super::foxglove::{Cylinder, LINE_LOOP, Line, Pose, SceneEntity, Solid, Triangles, Vector3};
use super::scene_style::{BOUNDS, HOLE, OBSTACLE, entity, meta};
use crate::collision::mesh::load_mesh;
use crate::collision::{PlacedShape, ShapeSpec};
use crate::spec::Scene;

/// One entity per obstacle of `scene`.
pub(super) fn obstacles(scene: &Scene) -> Vec<SceneEntity> {
    let mut out = Vec::new();
    // Discs on the plane as flat cylinders, as thick as 1 % of the plane.
    let thickness = scene
        .space
        .as_ref()
        .and_then(|s| s.bounds())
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

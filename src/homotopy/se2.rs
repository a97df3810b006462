//! Representative points for the translation part of SE(2): positions where the body,
//! at any heading, is in collision.
//!
//! When the body's origin lies inside one of its shapes, a body with its origin at a
//! point inside an obstacle overlaps that obstacle whatever its heading. So for every
//! obstacle whose centre, at the body's height, lies inside it, that centre is a point no
//! valid pose's position reaches, and the H-signature of the positions relative to these
//! points is a homotopy invariant of SE(2) paths (not a complete one: SE(2) = R² × S¹
//! also has classes of heading, and its obstacles are not cylinders over their shadows).

use crate::collision::shape::place;
use crate::spec::Scene;
use parry3d::math::Vector;
use std::path::Path;

/// One point per obstacle of an `se2` scene that contains its own centre at the body's
/// height, in the order of `scene.shapes` (obstacles that do not, or that are meshes,
/// are left out); `None` when the body does not contain its origin.
pub fn se2_points(scene: &Scene) -> Option<Vec<[f64; 2]>> {
    let height = scene.space.as_ref()?.height().unwrap_or(0.0);
    let origin = Vector::new(0.0, 0.0, 0.0);
    let body_holds_origin = scene.robot.shapes.iter().any(|spec| {
        place(spec, "body part", Path::new("."))
            .is_ok_and(|(p, _)| p.shape.contains_point(&p.pose, origin))
    });
    if !body_holds_origin {
        return None;
    }
    let mut points = Vec::new();
    for spec in &scene.shapes {
        if matches!(spec.shape.kind(), "mesh" | "convex_mesh") {
            continue;
        }
        let Ok((placed, _)) = place(spec, "obstacle", Path::new(".")) else {
            continue;
        };
        let [x, y, _] = placed.pose64.translation;
        let centre = Vector::new(x as f32, y as f32, height as f32);
        if placed.shape.contains_point(&placed.pose, centre) {
            points.push([x, y]);
        }
    }
    Some(points)
}

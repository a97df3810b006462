//! Three-dimensional views, for SE(3) and arms: the obstacles (boxes, balls, cylinders,
//! capsules, meshes) as translucent solids, the space's bounds as a wire box, and each
//! mode's 3-D points as a curve, painted far to near.

use super::legend;
use super::painter::{Curve, Scene3};
use super::palette::{OBSTACLE, shade};
use super::picture::Picture;
use super::projection::{View, Viewport};
use super::surface::add_modes_and_markers;
use super::tessellate::{self, Look};
use crate::modes::ModeSet;
use crate::spec::Scene;

/// The picture of a result of a rigid body in space or an arm.
pub(crate) fn picture(set: &ModeSet, scene: &Scene) -> Picture {
    let view = View::degrees(-58.0, 28.0);
    let look = Look {
        colour: OBSTACLE,
        alpha: 0.32,
        edge: Some(shade(OBSTACLE, 0.55)),
    };
    let mut scene3 = Scene3::default();
    for shape in &scene.shapes {
        let Ok((pose, _)) = shape.pose.resolve("obstacle") else {
            continue;
        };
        if let Some(faces) = tessellate::shape(shape, &pose, look) {
            scene3.faces.extend(faces);
        }
    }
    if let Some(b) = scene.space.as_ref().and_then(|s| s.bounds())
        && b.len() == 3
    {
        scene3.curves.extend(wire_box([b[0], b[1], b[2]]));
    }
    add_modes_and_markers(&mut scene3, set, scene);
    let (min, max) = scene3.extent(&view);
    scene3.bias = 0.01 * (max[0] - min[0]).max(max[1] - min[1]);
    let viewport = Viewport::fit(min, max, legend::drawing_area());
    let mut picture = legend::frame(set);
    scene3.paint(&view, &viewport, &mut picture);
    legend::legend(&mut picture, set, "obstacle");
    picture
}

/// The twelve edges of the box `[[x0, x1], [y0, y1], [z0, z1]]`, thin and light.
fn wire_box(b: [[f64; 2]; 3]) -> Vec<Curve> {
    let corner = |i: usize| [b[0][i & 1], b[1][(i >> 1) & 1], b[2][(i >> 2) & 1]];
    let mut edges = Vec::new();
    for i in 0..8usize {
        for bit in [1usize, 2, 4] {
            if i & bit == 0 {
                edges.push(Curve {
                    points: vec![corner(i), corner(i | bit)],
                    colour: [0xb0, 0xb0, 0xb0],
                    width: 1.0,
                });
            }
        }
    }
    edges
}

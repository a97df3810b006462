//! Pictures of the four punctured surfaces (sphere, torus, Möbius strip, Klein bottle):
//! the embedded surface as a shaded mesh seen obliquely, the holes as grey balls, and
//! the modes as coloured curves on it, all painted far to near.

use super::legend;
use super::painter::{Curve, Marker, Scene3};
use super::palette::{GOAL, OBSTACLE, START, SURFACE, mix, mode_colour};
use super::picture::Picture;
use super::projection::{View, Viewport, dot, sub};
use super::tessellate::{self, Look};
use crate::error::{Error, Result};
use crate::modes::ModeSet;
use crate::space::surface::Parametrization;
use crate::space::{Klein, Mobius, Sphere, Torus};
use crate::spec::{Scene, SpaceSpec, Surface as SpecSurface};

/// Pieces per side of a face that a hole's rim passes through.
const RIM_SPLIT: usize = 4;

/// How a surface is drawn.
struct Style {
    view: View,
    grid: (usize, usize),
    alpha: f64,
}

/// The rotation that turns world y into the vertical.
const Y_UP: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];

/// One of the paper's surfaces, built from a `[space]` table.
pub(crate) enum Surface {
    /// The sphere.
    Sphere(Sphere),
    /// The torus.
    Torus(Torus),
    /// The Möbius strip.
    Mobius(Mobius),
    /// The Klein bottle.
    Klein(Klein),
}

impl Surface {
    /// The surface a space spec describes ([`SpaceSpec::surface`]); `None` for spaces
    /// that are not surfaces.
    pub(crate) fn from_spec(spec: &SpaceSpec) -> Result<Option<Self>> {
        let bad = |e: Error| Error::Render {
            message: format!("the result's {} space: {e}", spec.kind()),
        };
        Ok(spec.surface().map_err(bad)?.map(|s| match s {
            SpecSurface::Sphere(s) => Surface::Sphere(s),
            SpecSurface::Torus(s) => Surface::Torus(s),
            SpecSurface::Mobius(s) => Surface::Mobius(s),
            SpecSurface::Klein(s) => Surface::Klein(s),
        }))
    }

    fn parametrization(&self) -> &dyn Parametrization {
        match self {
            Surface::Sphere(s) => s,
            Surface::Torus(s) => s,
            Surface::Mobius(s) => s,
            Surface::Klein(s) => s,
        }
    }

    /// How each surface is drawn: the view (azimuth, elevation in degrees), the mesh
    /// resolution (u, v) and the surface's opacity.
    fn style(&self) -> Style {
        let (view, grid, alpha) = match self {
            Surface::Sphere(_) => (View::degrees(-22.0, 10.0), (96, 48), 0.9),
            Surface::Torus(_) => (View::degrees(-35.0, 40.0), (128, 48), 0.9),
            Surface::Mobius(_) => (View::degrees(-80.0, 45.0), (144, 24), 0.85),
            // The bottle stands along y (its formula lays it in the xy-plane), and is
            // see-through: its neck runs inside its body, where the goal is.
            Surface::Klein(_) => (View::degrees(30.0, 20.0).turned(Y_UP), (64, 72), 0.55),
        };
        Style { view, grid, alpha }
    }

    /// A vector out of the surface at `p`, for the closed orientable ones.
    fn outward(&self, p: [f64; 3]) -> Option<[f64; 3]> {
        match self {
            Surface::Sphere(_) => Some(p),
            Surface::Torus(t) => {
                let a = p[1].atan2(p[0]);
                let r = t.major_radius();
                Some(sub(p, [r * a.cos(), r * a.sin(), 0.0]))
            }
            Surface::Mobius(_) | Surface::Klein(_) => None,
        }
    }
}

/// The picture of a result on a surface.
pub(crate) fn picture(set: &ModeSet, scene: &Scene, surface: &Surface) -> Picture {
    let Style { view, grid, alpha } = surface.style();
    let shape = surface.parametrization();
    let point = |u: f64, v: f64| shape.point(u, v);
    // Surface points inside a hole are grey (the punctured part). Faces the hole's rim
    // passes through are split RIM_SPLIT × RIM_SPLIT and blended over a band as wide as
    // the pieces, so that the rim is smooth rather than a staircase of faces.
    let [[u0, u1], [v0, v1]] = shape.domain();
    let face_size =
        0.5 * (size_of(shape) * ((u1 - u0) / grid.0 as f64 + (v1 - v0) / grid.1 as f64));
    let band = face_size / RIM_SPLIT as f64;
    let depth_in_hole = |c: [f64; 3]| {
        scene
            .balls
            .iter()
            .map(|b| b.radius - norm(sub(c, b.center)))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let colour = |c: [f64; 3]| {
        mix(
            SURFACE,
            OBSTACLE,
            (depth_in_hole(c) / band + 0.5).clamp(0.0, 1.0),
        )
    };
    let outward = |p: [f64; 3]| surface.outward(p).unwrap_or(p);
    let closed = surface.outward([1.0, 0.0, 0.0]).is_some();
    let in_a_hole = |p: [f64; 3]| {
        scene
            .balls
            .iter()
            .any(|b| norm(sub(p, b.center)) < b.radius)
    };
    let faces = tessellate::parametric(
        &point,
        shape.domain(),
        grid,
        &colour,
        closed.then_some(&outward as &dyn Fn([f64; 3]) -> [f64; 3]),
    );
    let mut faces: Vec<_> = faces
        .into_iter()
        .flat_map(|f| {
            let near_rim = f
                .corners
                .iter()
                .any(|&c| depth_in_hole(c).abs() < 1.5 * face_size);
            if near_rim {
                tessellate::split(&f, RIM_SPLIT, &colour)
            } else {
                vec![f]
            }
        })
        .collect();
    // The surface inside a (solid) hole cannot be seen: leaving it out spares the depth
    // sort from ordering it against the ball around it.
    // Faces across the rim stay, so that no gap opens between surface and ball.
    faces.retain(|f| !f.corners.iter().all(|&c| in_a_hole(c)));
    for f in &mut faces {
        f.alpha = alpha;
    }
    let mut scene3 = Scene3 {
        faces,
        ..Default::default()
    };
    for b in &scene.balls {
        let look = Look {
            colour: OBSTACLE,
            alpha: 1.0,
            edge: None,
        };
        scene3
            .faces
            .extend(tessellate::ball(b.center, b.radius, look));
    }
    add_modes_and_markers(&mut scene3, set, scene);
    let (min, max) = scene3.extent(&view);
    scene3.bias = 0.04 * (max[0] - min[0]).max(max[1] - min[1]);
    let viewport = Viewport::fit(min, max, legend::drawing_area());
    let mut picture = legend::frame(set);
    scene3.paint(&view, &viewport, &mut picture);
    legend::legend(&mut picture, set, "hole");
    picture
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// A length of the order of the surface's size per unit of its parameters (how far a
/// unit step in u or v moves a point, roughly), for sizing the rim band of holes.
fn size_of(shape: &dyn Parametrization) -> f64 {
    let [[u0, u1], [v0, v1]] = shape.domain();
    let (um, vm) = ((u0 + u1) / 2.0, (v0 + v1) / 2.0);
    let h = 1e-3;
    let step = |a: [f64; 3], b: [f64; 3]| norm(sub(a, b)) / h;
    let du = step(shape.point(um + h, vm), shape.point(um, vm));
    let dv = step(shape.point(um, vm + h), shape.point(um, vm));
    du.max(dv)
}

/// Each mode's 3-D points as a curve, and the start and goal markers.
pub(crate) fn add_modes_and_markers(scene3: &mut Scene3, set: &ModeSet, scene: &Scene) {
    for (i, m) in set.modes.iter().enumerate() {
        scene3.curves.push(Curve {
            points: m.points.clone(),
            colour: mode_colour(i),
            width: super::palette::mode_width(i, set.modes.len()),
        });
    }
    for (at, colour) in [(scene.start_point, START), (scene.goal_point, GOAL)] {
        scene3.markers.push(Marker {
            at,
            colour,
            radius: 7.0,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::load_problem;
    use crate::prelude::StateSpace;

    #[test]
    fn surfaces_match_the_problem_files() {
        // The same defaults as the problem files: the meshes are the spaces planned on.
        for world in ["sphere", "torus", "mobius", "klein"] {
            let path = format!("{}/worlds/{world}.toml", env!("CARGO_MANIFEST_DIR"));
            let loaded = load_problem(path.as_ref()).unwrap();
            let spec = loaded.scene.space.clone().unwrap();
            let surface = Surface::from_spec(&spec).unwrap().unwrap();
            crate::with_problem!(&loaded.problem, p => {
                let start = p.space.embed(&p.start);
                let c = p.space.coordinates(&p.start);
                let q = surface.parametrization().point(c[0], c[1]);
                let gap: f64 = (0..3).map(|k| (q[k] - start[k]).powi(2)).sum::<f64>().sqrt();
                assert!(gap < 1e-9, "{world}: {q:?} vs {start:?}");
            });
        }
        let plane = SpaceSpec::Plane(crate::spec::PlaneSpec {
            bounds: [[0.0, 1.0], [0.0, 1.0]],
        });
        assert!(Surface::from_spec(&plane).unwrap().is_none());
    }
}

//! Faces of the things three-dimensional pictures show: parametrized surfaces, balls, and
//! the rigid obstacles' shapes (boxes, cylinders, capsules, meshes) at their poses.

use super::painter::Face;
use super::palette::Rgb;
use super::projection::sub;
use crate::collision::{PlacedShape, RigidPose, ShapeSpec, mesh::load_mesh, rotation};
use std::f64::consts::{PI, TAU};

/// How a solid's faces look.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Look {
    pub colour: Rgb,
    pub alpha: f64,
    pub edge: Option<Rgb>,
}

/// The `nu × nv` quads of the surface `point(u, v)` over `domain`; `outward(p)` (closed
/// surfaces only) points out of the surface at `p`, to skip faces turned away.
pub(crate) fn parametric(
    point: &dyn Fn(f64, f64) -> [f64; 3],
    domain: [[f64; 2]; 2],
    (nu, nv): (usize, usize),
    colour: &dyn Fn([f64; 3]) -> Rgb,
    outward: Option<&dyn Fn([f64; 3]) -> [f64; 3]>,
) -> Vec<Face> {
    let [[u0, u1], [v0, v1]] = domain;
    let at = |i: usize, j: usize| {
        point(
            u0 + (u1 - u0) * i as f64 / nu as f64,
            v0 + (v1 - v0) * j as f64 / nv as f64,
        )
    };
    let mut faces = Vec::with_capacity(nu * nv);
    for i in 0..nu {
        for j in 0..nv {
            let corners = vec![at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
            let c = centroid(&corners);
            faces.push(Face {
                colour: colour(c),
                alpha: 1.0,
                outward: outward.map(|o| o(c)),
                edge: None,
                corners,
            });
        }
    }
    faces
}

/// A quad split into `n × n` quads (bilinearly), each coloured by `colour` at its
/// centre; other faces come back whole.
pub(crate) fn split(face: &Face, n: usize, colour: &dyn Fn([f64; 3]) -> Rgb) -> Vec<Face> {
    let [a, b, c, d] = match face.corners.as_slice() {
        [a, b, c, d] => [*a, *b, *c, *d],
        _ => return vec![face.clone()],
    };
    let at = |s: f64, t: f64| {
        [0, 1, 2]
            .map(|k| (1.0 - t) * ((1.0 - s) * a[k] + s * b[k]) + t * ((1.0 - s) * d[k] + s * c[k]))
    };
    let n = n.max(1);
    let step = 1.0 / n as f64;
    let mut pieces = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            let (s0, t0) = (i as f64 * step, j as f64 * step);
            let corners = vec![
                at(s0, t0),
                at(s0 + step, t0),
                at(s0 + step, t0 + step),
                at(s0, t0 + step),
            ];
            pieces.push(Face {
                colour: colour(centroid(&corners)),
                corners,
                ..face.clone()
            });
        }
    }
    pieces
}

/// A ball as a latitude–longitude mesh.
pub(crate) fn ball(centre: [f64; 3], radius: f64, look: Look) -> Vec<Face> {
    let point = |u: f64, v: f64| {
        let (sv, cv) = v.sin_cos();
        let (su, cu) = u.sin_cos();
        [
            centre[0] + radius * sv * cu,
            centre[1] + radius * sv * su,
            centre[2] + radius * cv,
        ]
    };
    let out = move |p: [f64; 3]| sub(p, centre);
    let mut faces = parametric(
        &point,
        [[0.0, TAU], [0.0, PI]],
        (48, 24),
        &|_| look.colour,
        Some(&out),
    );
    for f in &mut faces {
        f.alpha = look.alpha;
        f.edge = look.edge;
    }
    faces
}

/// The faces of a placed shape in the world, or `None` for a mesh file that cannot be
/// read from here (result files name meshes relative to their problem file).
pub(crate) fn shape(placed: &PlacedShape, pose: &RigidPose, look: Look) -> Option<Vec<Face>> {
    let place = |p: [f64; 3]| pose.transform_point(p);
    let turn = |v: [f64; 3]| rotation::rotate(&pose.rotation, v);
    let solid = |corners: Vec<[f64; 3]>, normal: Option<[f64; 3]>| Face {
        corners: corners.into_iter().map(place).collect(),
        colour: look.colour,
        alpha: look.alpha,
        outward: normal.map(turn),
        edge: look.edge,
    };
    Some(match &placed.shape {
        ShapeSpec::Box { half_extents: h } => box_sides(*h)
            .into_iter()
            .map(|(c, n)| solid(c, Some(n)))
            .collect(),
        ShapeSpec::Cylinder {
            radius,
            half_height,
        } => cylinder(*radius, *half_height)
            .into_iter()
            .map(|(c, n)| solid(c, Some(n)))
            .collect(),
        ShapeSpec::Capsule {
            radius,
            half_height,
        } => {
            let mut faces: Vec<Face> = cylinder(*radius, *half_height)
                .into_iter()
                .skip(2) // the caps are inside the end balls
                .map(|(c, n)| solid(c, Some(n)))
                .collect();
            for z in [-half_height, *half_height] {
                faces.extend(ball(place([0.0, 0.0, z]), *radius, look));
            }
            faces
        }
        ShapeSpec::Sphere { radius } => ball(pose.translation, *radius, look),
        ShapeSpec::ConvexMesh { file, scale } | ShapeSpec::Mesh { file, scale } => {
            let mesh = load_mesh(file, *scale).ok()?;
            let vertex = |i: u32| {
                let v = mesh.vertices[i as usize];
                [v.x as f64, v.y as f64, v.z as f64]
            };
            mesh.triangles
                .iter()
                .map(|t| solid(t.map(vertex).to_vec(), None))
                .collect()
        }
    })
}

/// The six sides of a box with half extents `h`, with their outward normals.
fn box_sides(h: [f64; 3]) -> Vec<(Vec<[f64; 3]>, [f64; 3])> {
    let mut sides = Vec::new();
    for axis in 0..3 {
        for sign in [-1.0, 1.0] {
            let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
            let corner = |sa: f64, sb: f64| {
                let mut p = [0.0; 3];
                p[axis] = sign * h[axis];
                p[a] = sa * h[a];
                p[b] = sb * h[b];
                p
            };
            let mut n = [0.0; 3];
            n[axis] = sign;
            sides.push((
                vec![
                    corner(-1.0, -1.0),
                    corner(1.0, -1.0),
                    corner(1.0, 1.0),
                    corner(-1.0, 1.0),
                ],
                n,
            ));
        }
    }
    sides
}

/// A cylinder along z: the two caps first, then the side in strips.
fn cylinder(r: f64, hh: f64) -> Vec<(Vec<[f64; 3]>, [f64; 3])> {
    const N: usize = 32;
    let rim = |i: usize, z: f64| {
        let a = TAU * i as f64 / N as f64;
        [r * a.cos(), r * a.sin(), z]
    };
    let mut faces = vec![
        ((0..N).map(|i| rim(i, hh)).collect(), [0.0, 0.0, 1.0]),
        (
            (0..N).rev().map(|i| rim(i, -hh)).collect(),
            [0.0, 0.0, -1.0],
        ),
    ];
    for i in 0..N {
        let mid = TAU * (i as f64 + 0.5) / N as f64;
        faces.push((
            vec![rim(i, -hh), rim(i + 1, -hh), rim(i + 1, hh), rim(i, hh)],
            [mid.cos(), mid.sin(), 0.0],
        ));
    }
    faces
}

pub(crate) fn centroid(points: &[[f64; 3]]) -> [f64; 3] {
    let n = points.len().max(1) as f64;
    let mut c = [0.0; 3];
    for p in points {
        for k in 0..3 {
            c[k] += p[k] / n;
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::painter::face_normal;
    use crate::render::projection::dot;

    #[test]
    fn split_covers_the_quad() {
        let look = Look {
            colour: [0; 3],
            alpha: 1.0,
            edge: None,
        };
        let face = &shape(
            &PlacedShape::new(
                ShapeSpec::Box {
                    half_extents: [1.0; 3],
                },
                Default::default(),
            ),
            &RigidPose::IDENTITY,
            look,
        )
        .unwrap()[0];
        let pieces = split(face, 3, &|c| [(c[1] > 0.0) as u8 * 200, 0, 0]);
        assert_eq!(pieces.len(), 9);
        let area = |f: &Face| {
            let (u, v) = (
                sub(f.corners[1], f.corners[0]),
                sub(f.corners[3], f.corners[0]),
            );
            let n = crate::render::projection::cross(u, v);
            dot(n, n).sqrt()
        };
        let total: f64 = pieces.iter().map(area).sum();
        assert!((total - area(face)).abs() < 1e-12);
        // Each piece has its own colour.
        assert!(
            pieces.iter().any(|p| p.colour[0] == 200) && pieces.iter().any(|p| p.colour[0] == 0)
        );
    }

    #[test]
    fn box_normals_point_out() {
        for (corners, n) in box_sides([1.0, 2.0, 3.0]) {
            let c = centroid(&corners);
            assert!(dot(c, n) > 0.0);
            assert!(dot(face_normal(&corners), n).abs() > 0.999);
        }
    }

    #[test]
    fn ball_faces_lie_on_the_ball() {
        let look = Look {
            colour: [0; 3],
            alpha: 1.0,
            edge: None,
        };
        let faces = ball([1.0, 2.0, 3.0], 0.5, look);
        assert_eq!(faces.len(), 48 * 24);
        for f in &faces {
            for p in &f.corners {
                let d = sub(*p, [1.0, 2.0, 3.0]);
                assert!((dot(d, d).sqrt() - 0.5).abs() < 1e-12);
            }
        }
    }
}

//! Footprints: the outline a rigid shape (or a whole body) covers when seen from above,
//! as the convex hull of points sampled on it.

use crate::collision::{PlacedShape, RigidPose, ShapeSpec, mesh::load_mesh};
use std::f64::consts::{PI, TAU};

/// Points on the shape's surface, in its own frame; `None` for a mesh file that cannot
/// be read from here.
pub(crate) fn samples(shape: &ShapeSpec) -> Option<Vec<[f64; 3]>> {
    const N: usize = 24;
    let ball = |r: f64, z0: f64| {
        let mut points = Vec::new();
        for i in 0..N {
            for j in 0..=N / 2 {
                let (a, b) = (TAU * i as f64 / N as f64, PI * j as f64 / (N / 2) as f64);
                points.push([
                    r * b.sin() * a.cos(),
                    r * b.sin() * a.sin(),
                    z0 + r * b.cos(),
                ]);
            }
        }
        points
    };
    Some(match shape {
        ShapeSpec::Box { half_extents: h } => {
            let mut corners = Vec::new();
            for sx in [-1.0, 1.0] {
                for sy in [-1.0, 1.0] {
                    for sz in [-1.0, 1.0] {
                        corners.push([sx * h[0], sy * h[1], sz * h[2]]);
                    }
                }
            }
            corners
        }
        ShapeSpec::Sphere { radius } => ball(*radius, 0.0),
        ShapeSpec::Cylinder {
            radius,
            half_height,
        } => (0..N)
            .flat_map(|i| {
                let a = TAU * i as f64 / N as f64;
                let (x, y) = (radius * a.cos(), radius * a.sin());
                [[x, y, -half_height], [x, y, *half_height]]
            })
            .collect(),
        ShapeSpec::Capsule {
            radius,
            half_height,
        } => {
            let mut points = ball(*radius, -half_height);
            points.extend(ball(*radius, *half_height));
            points
        }
        ShapeSpec::ConvexMesh { file, scale } | ShapeSpec::Mesh { file, scale } => {
            let mesh = load_mesh(file, *scale).ok()?;
            mesh.vertices
                .iter()
                .map(|v| [v.x as f64, v.y as f64, v.z as f64])
                .collect()
        }
    })
}

/// The footprint in the xy-plane of `shape` placed at `pose`.
pub(crate) fn of_shape(shape: &PlacedShape, pose: &RigidPose) -> Option<Vec<[f64; 2]>> {
    let points: Vec<[f64; 2]> = samples(&shape.shape)?
        .into_iter()
        .map(|p| {
            let q = pose.transform_point(p);
            [q[0], q[1]]
        })
        .collect();
    Some(convex_hull(points))
}

/// The convex hull of points in the plane, counter-clockwise (Andrew's monotone chain).
pub(crate) fn convex_hull(mut points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let turn = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * points.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::rotation::from_rpy;

    #[test]
    fn hull_of_a_square_with_inner_points() {
        let hull = convex_hull(vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [0.5, 0.2],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.5],
        ]);
        assert_eq!(hull, vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    }

    #[test]
    fn turned_box_footprint() {
        // A 2 × 1 box turned by 90°: its footprint is 1 wide (x) and 2 tall (y).
        let shape = PlacedShape::new(
            ShapeSpec::Box {
                half_extents: [1.0, 0.5, 0.5],
            },
            Default::default(),
        );
        let pose = RigidPose {
            translation: [5.0, 5.0, 0.0],
            rotation: from_rpy([0.0, 0.0, std::f64::consts::FRAC_PI_2]),
        };
        let hull = of_shape(&shape, &pose).unwrap();
        assert_eq!(hull.len(), 4);
        let (xs, ys): (Vec<f64>, Vec<f64>) = hull.iter().map(|p| (p[0], p[1])).unzip();
        let span = |v: &[f64]| {
            v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
        };
        assert!((span(&xs) - 1.0).abs() < 1e-9 && (span(&ys) - 2.0).abs() < 1e-9);
    }
}

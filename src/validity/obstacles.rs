//! Obstacles of the demo surfaces: balls in 3-D around embedded surfaces, and circles and
//! simple polygons on the plane. The robot is a ball (disc) of a given radius.

use super::StateValidity;
use crate::error::{Error, Result};
use crate::space::{Point2, StateSpace};
use serde::{Deserialize, Serialize};

/// A ball in 3-D.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ball {
    /// Centre.
    pub center: [f64; 3],
    /// Radius.
    pub radius: f64,
}

/// A disc on the plane.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Circle {
    /// Centre.
    pub center: [f64; 2],
    /// Radius.
    pub radius: f64,
}

/// A simple polygon on the plane, vertices stored counter-clockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    vertices: Vec<[f64; 2]>,
    /// Axis-aligned bounding box `[[x_min, x_max], [y_min, y_max]]`, for a quick reject.
    aabb: [[f64; 2]; 2],
}

impl Polygon {
    /// A polygon from its vertices in either orientation (stored counter-clockwise).
    /// Fails on fewer than three vertices, non-finite numbers, zero area or
    /// self-intersection.
    ///
    /// ```
    /// use pathmodes::validity::Polygon;
    /// let square = Polygon::new(vec![[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]).unwrap();
    /// assert!(square.contains([0.5, 0.5]));
    /// assert!((square.distance_to_boundary([2.0, 0.5]) - 1.0).abs() < 1e-12);
    /// assert!(Polygon::new(vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]).is_err());
    /// ```
    pub fn new(mut vertices: Vec<[f64; 2]>) -> Result<Self> {
        let bad = |message: String| Err(Error::InvalidProblem { message });
        if vertices.len() < 3 {
            return bad(format!(
                "a polygon needs at least 3 vertices, got {}",
                vertices.len()
            ));
        }
        if vertices.iter().flatten().any(|c| !c.is_finite()) {
            return bad("a polygon vertex has a non-finite coordinate".into());
        }
        let area = signed_area(&vertices);
        if area.abs() < 1e-12 {
            return bad(format!("polygon {vertices:?} has zero area"));
        }
        if area < 0.0 {
            vertices.reverse();
        }
        let n = vertices.len();
        for i in 0..n {
            for j in i + 1..n {
                let adjacent = j == i + 1 || (i == 0 && j == n - 1);
                if !adjacent
                    && segments_intersect(
                        vertices[i],
                        vertices[(i + 1) % n],
                        vertices[j],
                        vertices[(j + 1) % n],
                    )
                {
                    return bad(format!("polygon is not simple: edge {i} crosses edge {j}"));
                }
            }
        }
        let mut aabb = [[f64::INFINITY, f64::NEG_INFINITY]; 2];
        for v in &vertices {
            for k in 0..2 {
                aabb[k][0] = aabb[k][0].min(v[k]);
                aabb[k][1] = aabb[k][1].max(v[k]);
            }
        }
        Ok(Self { vertices, aabb })
    }

    /// Whether `p` is farther than `margin` from the bounding box (then it is free).
    fn far_from(&self, p: [f64; 2], margin: f64) -> bool {
        self.clear_of_box([[p[0], p[0]], [p[1], p[1]]], margin)
    }

    /// Whether the box `[[x0, x1], [y0, y1]]` is farther than `margin` from the polygon's
    /// bounding box (then nothing in the box touches the polygon).
    pub(crate) fn clear_of_box(&self, b: [[f64; 2]; 2], margin: f64) -> bool {
        let [[x0, x1], [y0, y1]] = self.aabb;
        b[0][1] < x0 - margin
            || b[0][0] > x1 + margin
            || b[1][1] < y0 - margin
            || b[1][0] > y1 + margin
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// Whether `p` lies inside (even-odd rule).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let mut inside = false;
        let n = self.vertices.len();
        for i in 0..n {
            let a = self.vertices[i];
            let b = self.vertices[(i + 1) % n];
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if p[0] < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// Distance from `p` to the nearest edge.
    pub fn distance_to_boundary(&self, p: [f64; 2]) -> f64 {
        let n = self.vertices.len();
        (0..n)
            .map(|i| point_segment_distance(p, self.vertices[i], self.vertices[(i + 1) % n]))
            .fold(f64::INFINITY, f64::min)
    }
}

fn signed_area(v: &[[f64; 2]]) -> f64 {
    let n = v.len();
    (0..n)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        / 2.0
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

pub(crate) fn segments_intersect(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (d1, d2) = (cross(c, d, a), cross(c, d, b));
    let (d3, d4) = (cross(a, b, c), cross(a, b, d));
    (d1 * d2 < 0.0) && (d3 * d4 < 0.0)
}

pub(crate) fn point_segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1]];
    let ap = [p[0] - a[0], p[1] - a[1]];
    let len2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if len2 > 0.0 {
        ((ap[0] * ab[0] + ap[1] * ab[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (p[0] - a[0] - t * ab[0], p[1] - a[1] - t * ab[1]);
    (dx * dx + dy * dy).sqrt()
}

/// Circles and polygons on the plane, and a disc robot of radius `robot_radius`.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::validity::{Circle, PlaneObstacles};
/// let world = PlaneObstacles {
///     circles: vec![Circle { center: [5.0, 5.0], radius: 1.0 }],
///     polygons: vec![],
///     robot_radius: 0.5,
/// };
/// assert!(!world.is_valid(&[6.2, 5.0]));
/// assert!(world.is_valid(&[6.6, 5.0]));
/// ```
#[derive(Clone, Debug, Default)]
pub struct PlaneObstacles {
    /// Disc obstacles.
    pub circles: Vec<Circle>,
    /// Polygon obstacles.
    pub polygons: Vec<Polygon>,
    /// Radius of the disc robot (0 for a point).
    pub robot_radius: f64,
}

impl PlaneObstacles {
    fn first_hit(&self, p: &Point2) -> Option<String> {
        let r = self.robot_radius;
        for (i, c) in self.circles.iter().enumerate() {
            let (dx, dy) = (p[0] - c.center[0], p[1] - c.center[1]);
            let reach = c.radius + r;
            if dx * dx + dy * dy <= reach * reach {
                return Some(format!(
                    "obstacle {i} (circle at {:?}, radius {})",
                    c.center, c.radius
                ));
            }
        }
        for (i, poly) in self.polygons.iter().enumerate() {
            if poly.far_from(*p, r) {
                continue;
            }
            if poly.contains(*p) || poly.distance_to_boundary(*p) <= r {
                return Some(format!(
                    "obstacle {} (polygon {:?})",
                    self.circles.len() + i,
                    poly.vertices()
                ));
            }
        }
        None
    }
}

impl StateValidity<Point2> for PlaneObstacles {
    fn is_valid(&self, p: &Point2) -> bool {
        self.first_hit(p).is_none()
    }

    fn collision_report(&self, p: &Point2) -> Option<String> {
        self.first_hit(p)
    }
}

/// Balls in 3-D around a surface; the robot is a ball of radius `robot_radius` centred at
/// the state's embedded point.
#[derive(Clone, Debug)]
pub struct SurfaceObstacles<S> {
    /// The surface (used to embed states).
    pub space: S,
    /// The holes.
    pub balls: Vec<Ball>,
    /// Radius of the ball robot.
    pub robot_radius: f64,
}

impl<S: StateSpace> SurfaceObstacles<S> {
    fn first_hit(&self, s: &S::State) -> Option<usize> {
        let p = self.space.embed(s);
        self.balls.iter().position(|b| {
            let d2 = (0..3).map(|k| (p[k] - b.center[k]).powi(2)).sum::<f64>();
            let r = b.radius + self.robot_radius;
            d2 <= r * r
        })
    }
}

impl<S: StateSpace> StateValidity<S::State> for SurfaceObstacles<S> {
    fn is_valid(&self, s: &S::State) -> bool {
        self.first_hit(s).is_none()
    }

    fn collision_report(&self, s: &S::State) -> Option<String> {
        self.first_hit(s).map(|i| {
            let b = &self.balls[i];
            format!("obstacle {i} (ball at {:?}, radius {})", b.center, b.radius)
        })
    }
}

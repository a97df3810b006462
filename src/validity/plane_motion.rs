//! [`ExactPlaneMotion`]: segment checks on the plane that are exact, not sampled.

use super::obstacles::{point_segment_distance, segments_intersect};
use super::{MotionValidity, PlaneObstacles, StateValidity};
use crate::space::{Plane, StateSpace};

/// Exact motion checks among [`PlaneObstacles`] (`planner.motion = "continuous"` on the
/// plane): a segment is free when it keeps farther than the robot's radius from every
/// circle and every polygon, decided in closed form (the distance from a segment to a
/// centre, to an edge) rather than at states spaced by the resolution. A sampled check
/// can let a segment cut the corner of a polygon, or slip through the contact of two
/// touching ones, between its states; this one cannot.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Plane;
/// use pathmodes::validity::{ExactPlaneMotion, MotionValidator, MotionValidity, PlaneObstacles, Polygon};
/// // A thin sliver: sampled at 0.5, the segment jumps over it; exactly, it does not.
/// let sliver = Polygon::new(vec![[5.0, 0.0], [5.01, 0.0], [5.01, 10.0], [5.0, 10.0]]).unwrap();
/// let world = PlaneObstacles { polygons: vec![sliver], ..Default::default() };
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let (a, b) = ([1.0, 5.0], [9.2, 5.0]);
/// assert!(MotionValidator::new(0.5).check(&plane, &world, &a, &b));
/// assert!(!ExactPlaneMotion::new(world.clone(), 0.5).check(&plane, &world, &a, &b));
/// ```
#[derive(Clone, Debug)]
pub struct ExactPlaneMotion {
    obstacles: PlaneObstacles,
    resolution: f64,
}

impl ExactPlaneMotion {
    /// Exact checks among `obstacles`; `resolution` (absolute) is only what the optimizer
    /// subdivides paths by.
    pub fn new(obstacles: PlaneObstacles, resolution: f64) -> Self {
        Self {
            obstacles,
            resolution,
        }
    }

    /// Whether the segment `a → b` keeps farther than the robot's radius from every
    /// obstacle (touching counts as a collision, as it does for a state).
    pub fn segment_is_free(&self, a: [f64; 2], b: [f64; 2]) -> bool {
        let w = &self.obstacles;
        let r = w.robot_radius;
        let circles_clear = w
            .circles
            .iter()
            .all(|c| point_segment_distance(c.center, a, b) > c.radius + r);
        let box_of_segment = [
            [a[0].min(b[0]), a[0].max(b[0])],
            [a[1].min(b[1]), a[1].max(b[1])],
        ];
        circles_clear
            && w.polygons.iter().all(|poly| {
                if poly.clear_of_box(box_of_segment, r) {
                    return true;
                }
                if poly.contains(a) || poly.contains(b) {
                    return false;
                }
                let v = poly.vertices();
                (0..v.len()).all(|i| {
                    let (c, d) = (v[i], v[(i + 1) % v.len()]);
                    segment_distance(a, b, c, d) > r
                })
            })
    }
}

/// Distance between the segments `a b` and `c d` (0 when they cross).
fn segment_distance(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    if segments_intersect(a, b, c, d) {
        return 0.0;
    }
    point_segment_distance(a, c, d)
        .min(point_segment_distance(b, c, d))
        .min(point_segment_distance(c, a, b))
        .min(point_segment_distance(d, a, b))
}

impl MotionValidity<Plane> for ExactPlaneMotion {
    fn check(
        &self,
        space: &Plane,
        validity: &dyn StateValidity<[f64; 2]>,
        a: &[f64; 2],
        b: &[f64; 2],
    ) -> bool {
        // The plane's bounds are a box: a segment between two states in it stays in it.
        space.satisfies_bounds(b) && validity.is_valid(b) && self.segment_is_free(*a, *b)
    }

    fn resolution(&self) -> f64 {
        self.resolution
    }

    fn name(&self) -> &'static str {
        "continuous"
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::validity::{Circle, Polygon};

    #[test]
    fn corners_contacts_and_discs_are_seen() {
        let square = Polygon::new(vec![[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]]).unwrap();
        let touching = Polygon::new(vec![[6.0, 6.0], [8.0, 6.0], [8.0, 8.0], [6.0, 8.0]]).unwrap();
        let world = PlaneObstacles {
            circles: vec![Circle {
                center: [2.0, 8.0],
                radius: 0.5,
            }],
            polygons: vec![square, touching],
            robot_radius: 0.0,
        };
        let m = ExactPlaneMotion::new(world, 0.1);
        // Through the corner of the square by a hair.
        assert!(!m.segment_is_free([3.99, 4.02], [4.02, 3.99]));
        assert!(m.segment_is_free([3.0, 3.9], [7.0, 3.9]));
        // Through the contact of the two squares at (6, 6).
        assert!(!m.segment_is_free([5.0, 7.0], [7.0, 5.0]));
        // Past the disc, and into it.
        assert!(m.segment_is_free([1.0, 7.0], [3.0, 7.0]));
        assert!(!m.segment_is_free([1.0, 7.6], [3.0, 7.6]));
    }
}

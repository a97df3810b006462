//! Small problems shared by unit tests across modules.

use super::{PlannerParams, Problem};
use crate::space::Plane;
use crate::validity::{Circle, PlaneObstacles};

/// A 10×10 plane with a disc of `radius` at its centre, from (1, 5) to (9, 5): two
/// modes, above and below the disc.
pub fn disc(radius: f64, params: PlannerParams) -> Problem<Plane> {
    let world = PlaneObstacles {
        circles: vec![Circle {
            center: [5.0, 5.0],
            radius,
        }],
        ..Default::default()
    };
    let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    Problem::new("disc", plane, world, [1.0, 5.0], [9.0, 5.0], params).unwrap()
}

//! Small worlds shared by the passes' unit tests.

use crate::problem::{Path, PlannerParams, Problem};
use crate::space::{Plane, StateSpace};
use crate::validity::{Circle, PlaneObstacles, Polygon};

/// A 10×10 plane with a unit disc at its centre and a small square at (7.5, 2.5).
pub fn world() -> Problem<Plane> {
    let obstacles = PlaneObstacles {
        circles: vec![Circle {
            center: [5.0, 5.0],
            radius: 1.0,
        }],
        polygons: vec![Polygon::new(vec![[7.0, 2.0], [8.0, 2.0], [8.0, 3.0], [7.0, 3.0]]).unwrap()],
        robot_radius: 0.0,
    };
    let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    Problem::new(
        "fixture",
        plane,
        obstacles,
        [1.0, 5.0],
        [9.0, 5.0],
        PlannerParams::default(),
    )
    .unwrap()
}

/// A valid zig-zag path from (1, 5) over the disc to (9, 5).
pub fn zigzag() -> Path<Plane> {
    let mut path = vec![[1.0, 5.0]];
    for k in 1..16 {
        let x = 1.0 + 0.5 * k as f64;
        let y = 7.0 + if k % 2 == 0 { 0.6 } else { -0.4 };
        path.push([x, y]);
    }
    path.push([9.0, 5.0]);
    path
}

/// Asserts the invariants every pass keeps.
pub fn assert_invariants(
    problem: &Problem<Plane>,
    before: &[<Plane as StateSpace>::State],
    after: &[<Plane as StateSpace>::State],
) {
    assert!(problem.check_path(after), "invalid path {after:?}");
    assert_eq!(before.first(), after.first());
    assert_eq!(before.last(), after.last());
    let (c0, c1) = (problem.path_cost(before), problem.path_cost(after));
    assert!(c1 <= c0 * (1.0 + 1e-12), "cost went up: {c0} -> {c1}");
}

//! Checking a recorded path before it enters the mode database.

use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// The states of a recorded path if it is a valid path of `problem`: at least two states
/// of the space's dimension, within bounds, from the start to the goal (within 10⁻⁶ of the
/// space's extent), every state free and every segment free. Otherwise, why not.
///
/// ```
/// use pathmodes::modes::check_recorded_path;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::{Circle, PlaneObstacles};
/// let world = PlaneObstacles {
///     circles: vec![Circle { center: [5.0, 5.0], radius: 1.0 }],
///     ..Default::default()
/// };
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("disc", plane, world, [1.0, 5.0], [9.0, 5.0], PlannerParams::default())
///     .unwrap();
/// let above = vec![vec![1.0, 5.0], vec![5.0, 7.0], vec![9.0, 5.0]];
/// assert!(check_recorded_path(&p, &above).is_ok());
/// let through = vec![vec![1.0, 5.0], vec![9.0, 5.0]];
/// assert!(check_recorded_path(&p, &through).unwrap_err().contains("segment 0"));
/// ```
pub fn check_recorded_path<S: StateSpace>(
    problem: &Problem<S>,
    coordinates: &[Vec<f64>],
) -> Result<Path<S>, String> {
    if coordinates.len() < 2 {
        return Err(format!(
            "{} state(s); a path needs at least two",
            coordinates.len()
        ));
    }
    let space = &problem.space;
    let mut path = Vec::with_capacity(coordinates.len());
    for (i, c) in coordinates.iter().enumerate() {
        let state = space
            .state_from_coordinates(c)
            .map_err(|e| format!("state {i}: {e}"))?;
        if !space.satisfies_bounds(&state) {
            return Err(format!("state {i} {c:?} is out of bounds"));
        }
        path.push(state);
    }
    let tolerance = 1e-6 * space.maximum_extent();
    let ends = [
        ("starts", &path[0], &problem.start, "start"),
        ("ends", &path[path.len() - 1], &problem.goal, "goal"),
    ];
    for (verb, end, target, name) in ends {
        if space.distance(end, target) > tolerance {
            return Err(format!(
                "{verb} at {:?}, not at the problem's {name} {:?}",
                space.coordinates(end),
                space.coordinates(target)
            ));
        }
    }
    for (i, s) in path.iter().enumerate() {
        if let Some(obstacle) = problem.validity.collision_report(s) {
            return Err(format!(
                "state {i} {:?} is in collision with {obstacle}",
                coordinates[i]
            ));
        }
    }
    for (i, w) in path.windows(2).enumerate() {
        if !problem.check_motion(&w[0], &w[1]) {
            return Err(format!("segment {i} (state {i} to {}) collides", i + 1));
        }
    }
    Ok(path)
}

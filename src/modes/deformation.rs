//! [`deforms_into`]: whether one path deforms into another without collision — a witness
//! that two modes are one class, whatever their Hausdorff distance.
//!
//! Two converged paths farther apart than ε can still be one class: in 3-D worlds two
//! paths through the same wide window, each stopped a little short of the taut path. The
//! test blends them: both are resampled at the same fractions of their length, and the
//! blends `interpolate(a(u), b(u), λ)` for λ between 0 and 1 are checked as paths. When
//! every blend is free, the straight-line homotopy between them is (up to the spacing of
//! the blends, at most ε / 2 apart pointwise), so they are the same class. Where path
//! length is convex along such a blend (Euclidean positions and joint spaces), two
//! distinct local optima cannot be joined by one: merging them loses no mode.

use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// Points per path at least, and at most, in the resampled paths.
const MIN_SAMPLES: usize = 16;
const MAX_SAMPLES: usize = 512;

/// Whether every blend between `a` and `b` (resampled by arc length, blends at most
/// `step` apart pointwise) is a valid path of `problem`.
///
/// ```
/// use pathmodes::modes::deforms_into;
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
/// let high = vec![[1.0, 5.0], [5.0, 7.0], [9.0, 5.0]];
/// let higher = vec![[1.0, 5.0], [5.0, 8.5], [9.0, 5.0]];
/// let low = vec![[1.0, 5.0], [5.0, 3.0], [9.0, 5.0]];
/// assert!(deforms_into(&p, &high, &higher, 0.15));
/// assert!(!deforms_into(&p, &high, &low, 0.15)); // the disc is in between
/// ```
pub fn deforms_into<S: StateSpace>(
    problem: &Problem<S>,
    a: &[S::State],
    b: &[S::State],
    step: f64,
) -> bool {
    if a.len() < 2 || b.len() < 2 || step.is_nan() || step <= 0.0 {
        return false;
    }
    let space = &problem.space;
    let longer = problem.path_cost(a).max(problem.path_cost(b));
    let samples = ((longer / step).ceil() as usize).clamp(MIN_SAMPLES, MAX_SAMPLES);
    let (ra, rb) = (resample(problem, a, samples), resample(problem, b, samples));
    let far = ra
        .iter()
        .zip(&rb)
        .map(|(x, y)| space.distance(x, y))
        .fold(0.0, f64::max);
    let blends = ((far / step).ceil() as usize).max(1);
    // Middle blends first: a collision, if any, is most likely far from both paths.
    let mut order: Vec<usize> = (1..blends).collect();
    order.sort_by_key(|&k| (2 * k).abs_diff(blends));
    order.into_iter().all(|k| {
        let t = k as f64 / blends as f64;
        let blend: Path<S> = ra
            .iter()
            .zip(&rb)
            .map(|(x, y)| space.interpolate(x, y, t))
            .collect();
        problem.check_path(&blend)
    })
}

/// `path` at `n` points evenly spaced along its length (ends included).
fn resample<S: StateSpace>(problem: &Problem<S>, path: &[S::State], n: usize) -> Vec<S::State> {
    let space = &problem.space;
    let lengths: Vec<f64> = path
        .windows(2)
        .map(|w| space.distance(&w[0], &w[1]))
        .collect();
    let total: f64 = lengths.iter().sum();
    let mut out = Vec::with_capacity(n);
    let (mut seg, mut before) = (0, 0.0);
    for i in 0..n {
        let at = total * i as f64 / (n - 1) as f64;
        while seg + 1 < lengths.len() && before + lengths[seg] < at {
            before += lengths[seg];
            seg += 1;
        }
        let t = if lengths[seg] > 0.0 {
            ((at - before) / lengths[seg]).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(space.interpolate(&path[seg], &path[seg + 1], t));
    }
    out
}

//! The smoothing pass.

use super::{Stuck, improves, within_deviation};
use crate::optimize::{Pass, PassContext};
use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// B-spline-like smoothing (in the spirit of OMPL's `smoothBSpline`), made monotone:
/// in each of `rounds` sweeps, every interior vertex where the path bends moves toward the
/// midpoint of its two neighbours, by the largest fraction among 1, 1/2, 1/4, … (down to
/// `2^-halvings`) that keeps both of its segments valid and shortens them (by more than
/// [`MIN_GAIN`](super::MIN_GAIN)).
///
/// In a Euclidean (or locally Euclidean) metric the length of the two segments is convex
/// along the way to the midpoint, where it is smallest, so every fraction shortens them
/// and the halving only searches for validity: a vertex pressed against an obstacle gets
/// at least halfway to its contact per sweep. (A vertex pinned by a segment that grazes
/// an obstacle may not move at all; [`cut_corners`](super::cut_corners) and
/// [`perturb`](super::perturb) take care of those.)
/// Deterministic. Returns the number of moves.
///
/// ```
/// use pathmodes::optimize::passes::smooth;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::AlwaysValid;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 1.0], PlannerParams::default())
///     .unwrap();
/// let mut path = vec![[1.0, 1.0], [5.0, 3.0], [9.0, 1.0]];
/// assert_eq!(smooth(&p, &mut path, 1, 4, f64::INFINITY), 1);
/// assert_eq!(path[1], [5.0, 1.0]);
/// ```
pub fn smooth<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    rounds: usize,
    halvings: u32,
    max_deviation: f64,
) -> usize {
    smooth_remembering(problem, path, rounds, halvings, max_deviation, &mut Stuck::default())
}

/// [`smooth`], skipping the vertices `stuck` holds and adding those it fails to move;
/// keep one `stuck` for calls with the same problem, `halvings` and `max_deviation`.
pub(crate) fn smooth_remembering<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    rounds: usize,
    halvings: u32,
    max_deviation: f64,
    stuck: &mut Stuck,
) -> usize {
    let n = path.len();
    if n < 3 {
        return 0;
    }
    let space = &problem.space;
    let mut moves = 0;
    for _ in 0..rounds {
        let mut moved = false;
        for i in 1..n - 1 {
            let (a, v, b) = (&path[i - 1], &path[i], &path[i + 1]);
            let old = space.distance(a, v) + space.distance(v, b);
            if !improves(space.distance(a, b), old) {
                continue; // nothing to gain: v is (numerically) on the segment a → b
            }
            let key = Stuck::key(space, a, v, b);
            if stuck.holds(&key) {
                continue;
            }
            let mid = space.interpolate(a, b, 0.5);
            let mut t = 1.0;
            let mut found = None;
            for _ in 0..=halvings {
                let s = space.interpolate(v, &mid, t);
                let new = space.distance(a, &s) + space.distance(&s, b);
                // Motion checks before the locality test: the same verdict, and far
                // cheaper for arms (the test runs forward kinematics on a dense path).
                if improves(new, old)
                    && problem.check_motion(a, &s)
                    && problem.check_motion(&s, b)
                    && within_deviation(
                        problem,
                        &[a.clone(), v.clone(), b.clone()],
                        &[a.clone(), s.clone(), b.clone()],
                        max_deviation,
                    )
                {
                    found = Some(s);
                    break;
                }
                t *= 0.5;
            }
            if let Some(s) = found {
                path[i] = s;
                moves += 1;
                moved = true;
            } else {
                stuck.insert(key);
            }
        }
        if !moved {
            break;
        }
    }
    moves
}

/// The [`smooth`] pass's options.
#[derive(Clone, Debug, PartialEq)]
pub struct Smooth {
    /// Sweeps over the path per iteration.
    pub rounds: usize,
    /// Halvings of the step: a vertex moves at least `2^-halvings` of the way to its
    /// neighbours' midpoint, or not at all.
    pub halvings: u32,
}

impl Default for Smooth {
    fn default() -> Self {
        Self {
            rounds: 2,
            halvings: 4,
        }
    }
}

impl Pass for Smooth {
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize {
        smooth(cx.problem, path, self.rounds, self.halvings, cx.max_deviation)
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{assert_invariants, world, zigzag};
    use super::*;

    #[test]
    fn flattens_the_zigzag_and_keeps_invariants() {
        let p = world();
        let before = zigzag();
        let mut path = before.clone();
        assert!(smooth(&p, &mut path, 5, 6, f64::INFINITY) > 0);
        assert_eq!(path.len(), before.len());
        assert!(p.path_cost(&path) < p.path_cost(&before));
        assert_invariants(&p, &before, &path);
    }

    #[test]
    fn remembering_the_stuck_vertices_changes_no_move() {
        let p = world();
        let pressed = vec![[1.0, 5.0], [3.0, 6.5], [5.0, 8.0], [7.0, 6.5], [9.0, 5.0]];
        let mut skipped = 0;
        for before in [zigzag(), pressed] {
            let (mut plain, mut remembered) = (before.clone(), before.clone());
            let mut stuck = Stuck::default();
            for round in 0..12 {
                let moves = smooth(&p, &mut plain, 2, 6, f64::INFINITY);
                let known = stuck.0.len();
                let remembered_moves =
                    smooth_remembering(&p, &mut remembered, 2, 6, f64::INFINITY, &mut stuck);
                assert_eq!((moves, &plain), (remembered_moves, &remembered), "round {round}");
                skipped += usize::from(known > 0);
            }
            assert_invariants(&p, &before, &remembered);
        }
        // The memory was used: some vertex was stuck before a later call.
        assert!(skipped > 0);
    }

    #[test]
    fn presses_a_vertex_toward_the_disc_without_entering_it() {
        let p = world();
        let before = vec![[1.0, 5.0], [5.0, 8.0], [9.0, 5.0]];
        let mut path = before.clone();
        smooth(&p, &mut path, 20, 10, f64::INFINITY);
        assert_invariants(&p, &before, &path);
        // The tangent lines from (1, 5) and (9, 5) meet at height 5 + 4 tan(asin(1/4)).
        let apex = 5.0 + 4.0 * (0.25f64).asin().tan();
        assert!(
            path[1][1] >= apex - 0.01 && path[1][1] < apex + 0.05,
            "{:?}",
            path[1]
        );
    }
}

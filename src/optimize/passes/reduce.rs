//! The reduce-vertices pass.

use super::{improves, within_deviation};
use crate::optimize::{Pass, PassContext};
use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// Drop redundant vertices, deterministically, in two phases.
///
/// 1. When more than [`BISECT_BENDS`] vertices bend (a jagged path), a top-down
///    bisection: if the segment joining the ends of a sub-path is valid and shorter, it
///    replaces the sub-path; otherwise the sub-path is split at its middle vertex and both
///    halves are tried. Valid segments are accepted as soon as found, so a jagged path
///    costs about one check of its length plus quickly failing checks, where the sweep
///    alone would check ever longer segments from each kept vertex.
/// 2. One greedy sweep from start to goal: a vertex is dropped whenever the segment from
///    the last kept vertex to the vertex after it is valid and shorter; repeated drops
///    from the same kept vertex make this a forward "string pulling".
///
/// "Shorter" means by more than [`MIN_GAIN`](super::MIN_GAIN): a vertex on the segment of
/// its neighbours is kept, so that [`subdivide`](super::subdivide)'s vertices stay where
/// nothing is to be gained instead of being dropped and re-added every iteration. A vertex
/// equal to a neighbour is dropped (the segment left is one of the path's), and so is one
/// closer than [`NEAR_DUPLICATE`] × extent to a neighbour when the segment left is valid
/// (such a vertex pins a corner: there is no room to cut it). Returns the
/// number of vertices dropped.
///
/// ```
/// use pathmodes::optimize::passes::reduce;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::AlwaysValid;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 1.0], PlannerParams::default())
///     .unwrap();
/// let mut path = vec![[1.0, 1.0], [3.0, 4.0], [5.0, 1.0], [7.0, 2.0], [9.0, 1.0]];
/// assert_eq!(reduce(&p, &mut path, f64::INFINITY), 3);
/// assert_eq!(path, vec![[1.0, 1.0], [9.0, 1.0]]);
/// ```
pub fn reduce<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    max_deviation: f64,
) -> usize {
    let n = path.len();
    if n < 3 {
        return 0;
    }
    let space = &problem.space;
    let bends = path
        .windows(3)
        .filter(|w| {
            let old = space.distance(&w[0], &w[1]) + space.distance(&w[1], &w[2]);
            improves(space.distance(&w[0], &w[2]), old)
        })
        .count();
    if bends > BISECT_BENDS {
        bisect(problem, path, max_deviation);
    }
    sweep(problem, path, max_deviation);
    n - path.len()
}

/// The [`reduce`] pass (no options).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Reduce;

impl Pass for Reduce {
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize {
        reduce(cx.problem, path, cx.max_deviation)
    }
}

/// [`reduce`] starts with a bisection phase when more vertices than this bend.
pub const BISECT_BENDS: usize = 8;

/// Vertices closer than this fraction of the space's maximum extent to a neighbour are
/// dropped by [`reduce`]'s sweep (when the segment left is valid) even though that gains
/// less than [`MIN_GAIN`](super::MIN_GAIN).
pub const NEAR_DUPLICATE: f64 = 1e-7;

/// Phase 1 of [`reduce`].
fn bisect<S: StateSpace>(problem: &Problem<S>, path: &mut Path<S>, max_deviation: f64) {
    let space = &problem.space;
    let n = path.len();
    // cum[k]: length of the path up to vertex k.
    let mut cum = Vec::with_capacity(n);
    let mut total = 0.0;
    cum.push(0.0);
    for w in path.windows(2) {
        total += space.distance(&w[0], &w[1]);
        cum.push(total);
    }
    let mut keep = vec![true; n];
    // Sub-paths (i, j), i + 1 < j, depth first from the start so that the order of checks
    // is fixed.
    let mut stack = vec![(0, n - 1)];
    while let Some((i, j)) = stack.pop() {
        let (a, b) = (&path[i], &path[j]);
        if !improves(space.distance(a, b), cum[j] - cum[i]) {
            continue; // the sub-path runs along its chord: nothing to gain inside
        }
        if problem.check_motion(a, b)
            && within_deviation(
                problem,
                &path[i..=j],
                &[a.clone(), b.clone()],
                max_deviation,
            )
        {
            keep[i + 1..j].iter_mut().for_each(|k| *k = false);
        } else if j - i > 2 {
            let mid = (i + j) / 2;
            stack.push((mid, j));
            stack.push((i, mid));
        }
    }
    let mut k = 0;
    path.retain(|_| {
        k += 1;
        keep[k - 1]
    });
}

/// Phase 2 of [`reduce`].
fn sweep<S: StateSpace>(problem: &Problem<S>, path: &mut Path<S>, max_deviation: f64) {
    let n = path.len();
    if n < 3 {
        return;
    }
    let space = &problem.space;
    let mut out: Vec<S::State> = Vec::with_capacity(n);
    out.push(path[0].clone());
    // Index in `path` of the last kept vertex (the anchor).
    let mut anchor_index = 0;
    // Length of the segment from the last kept vertex to path[k].
    let mut to_current = space.distance(&path[0], &path[1]);
    let tiny = NEAR_DUPLICATE * space.maximum_extent();
    for k in 1..n - 1 {
        let anchor = out.last().expect("out starts with the start");
        let (v, next) = (&path[k], &path[k + 1]);
        let after = space.distance(v, next);
        let direct = space.distance(anchor, next);
        if v == anchor || v == next {
            to_current = if v == anchor { after } else { to_current };
        } else if (to_current <= tiny || after <= tiny) && problem.check_motion(anchor, next) {
            // A vertex a rounding error away from a neighbour: dropping it gains nothing
            // measurable, but left in place it pins a corner (no room to cut it).
            to_current = direct;
        } else if improves(direct, to_current + after)
            && problem.check_motion(anchor, next)
            && within_deviation(
                problem,
                &path[anchor_index..=k + 1],
                &[anchor.clone(), next.clone()],
                max_deviation,
            )
        {
            to_current = direct;
        } else {
            out.push(v.clone());
            anchor_index = k;
            to_current = after;
        }
    }
    out.push(path[n - 1].clone());
    *path = out;
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{assert_invariants, world, zigzag};
    use super::*;

    #[test]
    fn pulls_the_zigzag_tight_but_not_through_the_disc() {
        let p = world();
        let before = zigzag();
        let mut path = before.clone();
        let dropped = reduce(&p, &mut path, f64::INFINITY);
        assert!(dropped > 0);
        assert!(path.len() >= 3, "the straight line crosses the disc");
        assert_invariants(&p, &before, &path);
    }

    #[test]
    fn keeps_collinear_vertices_and_drops_duplicates() {
        let p = world();
        let before = vec![[1.0, 1.0], [2.0, 1.0], [3.0, 1.0], [4.0, 1.0]];
        let mut path = before.clone();
        assert_eq!(reduce(&p, &mut path, f64::INFINITY), 0);
        assert_eq!(path, before);
        let before = vec![
            [1.0, 1.0],
            [1.0, 1.0],
            [2.0, 1.5],
            [2.0, 1.5],
            [4.0, 1.0],
            [4.0, 1.0],
        ];
        let mut path = before.clone();
        reduce(&p, &mut path, f64::INFINITY);
        assert_eq!(path, vec![[1.0, 1.0], [4.0, 1.0]]);
        assert_invariants(&p, &before, &path);
    }

    #[test]
    fn keeps_vertices_needed_around_an_obstacle() {
        let p = world();
        let before = vec![[1.0, 5.0], [5.0, 7.0], [9.0, 5.0]];
        let mut path = before.clone();
        assert_eq!(reduce(&p, &mut path, f64::INFINITY), 0);
        assert_eq!(path, before);
    }
}

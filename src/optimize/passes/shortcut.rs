//! The shortcut pass.

use super::{cumulative, improves, on_check_grid, within_deviation};
use crate::optimize::{Pass, PassContext};
use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::RngExt;

/// Random shortcuts between two points on the path (OMPL's `shortcutPath`).
///
/// Each of `attempts` draws a point at a uniform arc-length position along the path and a
/// second one within `range_ratio` × the path's length of it. A point closer than
/// `snap_ratio` × the path's length to a vertex snaps to that vertex; otherwise it lies
/// inside a segment (at the nearest of the motion validator's check states there), so
/// shortcuts also cut corners partially. When the two points are
/// separated by at least one vertex, the direct segment between them replaces the
/// sub-path if the new pieces are all valid (the shortcut itself is checked first, as the
/// likeliest to collide) and the part of the path they change gets shorter (by more than
/// [`MIN_GAIN`](super::MIN_GAIN)). Returns the number of shortcuts taken.
///
/// ```
/// use pathmodes::optimize::passes::shortcut;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::{Plane, PlannerRng};
/// use pathmodes::validity::AlwaysValid;
/// use rand::SeedableRng;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 1.0], PlannerParams::default())
///     .unwrap();
/// let mut path = vec![[1.0, 1.0], [5.0, 5.0], [9.0, 1.0]];
/// let mut rng = PlannerRng::seed_from_u64(3);
/// assert!(shortcut(&p, &mut path, &mut rng, 20, 1.0, 0.01, f64::INFINITY) > 0);
/// assert!(p.path_cost(&path) < 2.0 * 32f64.sqrt());
/// ```
pub fn shortcut<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    rng: &mut PlannerRng,
    attempts: usize,
    range_ratio: f64,
    snap_ratio: f64,
    max_deviation: f64,
) -> usize {
    let space = &problem.space;
    let mut taken = 0;
    let mut cum = cumulative(space, path);
    for _ in 0..attempts {
        if path.len() < 3 {
            break;
        }
        let total = *cum.last().expect("a path of at least 3 states");
        if total.is_nan() || total <= 0.0 {
            break;
        }
        let range = range_ratio.clamp(0.0, 1.0) * total;
        let snap = snap_ratio.max(0.0) * total;
        let t0 = rng.random::<f64>() * total;
        let (lo, hi) = ((t0 - range).max(0.0), (t0 + range).min(total));
        let t1 = lo + rng.random::<f64>() * (hi - lo);
        let (t0, t1) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        let a = locate(&cum, t0, snap);
        let b = locate(&cum, t1, snap);
        // Vertices kept on either side: path[..=left] and path[right..].
        let (left, right) = (a.kept_before(), b.kept_after());
        if right < left + 2 {
            continue; // no vertex between the two points: nothing to cut
        }
        let pa = a.state(problem, path);
        let pb = b.state(problem, path);
        // The changed part runs from path[left] to path[right].
        let old: f64 = path[left..=right]
            .windows(2)
            .map(|w| space.distance(&w[0], &w[1]))
            .sum();
        // pieces: path[left], the new states, path[right]; the shortcut proper is the
        // segment from pieces[cut] to pieces[cut + 1].
        let cut = usize::from(pa.is_some());
        let mut pieces: Vec<S::State> = Vec::with_capacity(4);
        pieces.push(path[left].clone());
        pieces.extend(pa);
        pieces.extend(pb);
        pieces.push(path[right].clone());
        let new: f64 = pieces
            .windows(2)
            .map(|w| space.distance(&w[0], &w[1]))
            .sum();
        let valid = |k: usize| problem.check_motion(&pieces[k], &pieces[k + 1]);
        if !improves(new, old)
            || !valid(cut)
            || !(0..pieces.len() - 1).all(|k| k == cut || valid(k))
            || !within_deviation(problem, &path[left..=right], &pieces, max_deviation)
        {
            continue;
        }
        let inner = pieces[1..pieces.len() - 1].to_vec();
        path.splice(left + 1..right, inner);
        cum = cumulative(space, path);
        taken += 1;
    }
    taken
}

/// The [`shortcut`] pass's options.
#[derive(Clone, Debug, PartialEq)]
pub struct Shortcut {
    /// Random shortcut attempts per iteration.
    pub attempts: usize,
    /// Largest arc-length distance between the two ends of a shortcut, as a fraction of
    /// the path's length (OMPL's `rangeRatio`).
    pub range: f64,
    /// Shortcut ends closer than this fraction of the path's length to a vertex snap to
    /// it (OMPL's `snapToVertex`).
    pub snap: f64,
}

impl Default for Shortcut {
    fn default() -> Self {
        Self {
            attempts: 20,
            range: 0.5,
            snap: 0.005,
        }
    }
}

impl Pass for Shortcut {
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize {
        let (attempts, range, snap) = (self.attempts, self.range, self.snap);
        shortcut(cx.problem, path, &mut cx.rng, attempts, range, snap, cx.max_deviation)
    }
}

/// A point on the path: a vertex, or a state inside segment `s` (from `path[s]`) at a
/// fraction of its length.
#[derive(Clone, Copy, Debug)]
enum Point {
    Vertex(usize),
    Inside(usize, f64),
}

impl Point {
    /// The last vertex kept before the point.
    fn kept_before(self) -> usize {
        match self {
            Point::Vertex(k) | Point::Inside(k, _) => k,
        }
    }

    /// The first vertex kept after the point.
    fn kept_after(self) -> usize {
        match self {
            Point::Vertex(k) => k,
            Point::Inside(s, _) => s + 1,
        }
    }

    /// The new state the point adds to the path, if it is not a vertex (moved to the
    /// nearest check state of its segment, so that the segment's pieces are checked where
    /// the segment was).
    fn state<S: StateSpace>(self, problem: &Problem<S>, path: &[S::State]) -> Option<S::State> {
        match self {
            Point::Vertex(_) => None,
            Point::Inside(s, t) => Some(on_check_grid(problem, &path[s], &path[s + 1], t)),
        }
    }
}

/// The point at arc length `t`, snapped to a vertex closer than `snap`.
fn locate(cum: &[f64], t: f64, snap: f64) -> Point {
    // Segment s with cum[s] <= t < cum[s + 1] (the last one for t = total).
    let last = cum.len() - 2;
    let s = cum.partition_point(|&c| c <= t).saturating_sub(1).min(last);
    let (c0, c1) = (cum[s], cum[s + 1]);
    if t - c0 <= snap || c1 <= c0 {
        Point::Vertex(s)
    } else if c1 - t <= snap {
        Point::Vertex(s + 1)
    } else {
        Point::Inside(s, (t - c0) / (c1 - c0))
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{assert_invariants, world, zigzag};
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn shortens_the_zigzag_and_keeps_invariants() {
        let p = world();
        for seed in 0..20 {
            let before = zigzag();
            let mut path = before.clone();
            let mut rng = PlannerRng::seed_from_u64(seed);
            let taken = shortcut(&p, &mut path, &mut rng, 30, 0.5, 0.005, f64::INFINITY);
            assert!(taken > 0);
            assert!(p.path_cost(&path) < p.path_cost(&before));
            assert_invariants(&p, &before, &path);
        }
    }

    #[test]
    fn cuts_a_single_corner_partially() {
        // Only partial shortcuts can improve a two-segment path.
        let p = world();
        let before = vec![[1.0, 5.0], [5.0, 8.0], [9.0, 5.0]];
        let mut path = before.clone();
        let mut rng = PlannerRng::seed_from_u64(1);
        assert!(shortcut(&p, &mut path, &mut rng, 20, 1.0, 0.0, f64::INFINITY) > 0);
        assert!(path.len() > 3);
        assert_invariants(&p, &before, &path);
    }

    #[test]
    fn locate_snaps_to_vertices() {
        let cum = [0.0, 1.0, 3.0];
        assert!(matches!(locate(&cum, 0.05, 0.1), Point::Vertex(0)));
        assert!(matches!(locate(&cum, 0.95, 0.1), Point::Vertex(1)));
        assert!(matches!(locate(&cum, 3.0, 0.1), Point::Vertex(2)));
        match locate(&cum, 2.0, 0.1) {
            Point::Inside(1, t) => assert!((t - 0.5).abs() < 1e-12),
            other => panic!("{other:?}"),
        }
    }
}

//! The corner-cutting pass.

use super::{Stuck, improves, on_check_grid, within_deviation};
use crate::optimize::{Pass, PassContext};
use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// Deterministic partial shortcuts around each bend: vertex `v` between `a` and `b` is
/// replaced by two states `p` on `v → a` and `q` on `v → b`, both at distance about `δ`
/// from `v` (moved to the motion validator's check states on those segments, so that
/// the shortened segments are checked where the originals were), joined by the cut
/// `p → q`.
///
/// `δ` starts at half the shorter of the two segments and halves until the cut and both
/// shortened segments are valid, or the cut would gain at most `min_gain` (the gain
/// shrinks with `δ`), or `δ` falls below `min_length`. This frees vertices pinned against
/// an obstacle, where both segments already touch it so that no move of the vertex alone
/// is valid; random shortcuts find such short cuts only rarely. A vertex is cut only while
/// the path has fewer than `max_vertices` vertices. Returns the number of cuts.
///
/// ```
/// use pathmodes::optimize::passes::cut_corners;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::AlwaysValid;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 1.0], PlannerParams::default())
///     .unwrap();
/// let mut path = vec![[1.0, 1.0], [5.0, 3.0], [9.0, 1.0]];
/// assert_eq!(cut_corners(&p, &mut path, 0.0, 0.01, 100, f64::INFINITY), 1);
/// assert_eq!(path.len(), 4);
/// assert!(p.path_cost(&path) < 2.0 * 20f64.sqrt());
/// ```
pub fn cut_corners<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    min_gain: f64,
    min_length: f64,
    max_vertices: usize,
    max_deviation: f64,
) -> usize {
    let mut stuck = Stuck::default();
    let options = (min_gain, min_length, max_deviation);
    cut_corners_remembering(problem, path, options, max_vertices, &mut stuck)
}

/// [`cut_corners`] with its `(min_gain, min_length, max_deviation)`, skipping the
/// vertices `stuck` holds and adding those it cannot cut; keep one `stuck` for calls
/// with the same problem and options.
pub(crate) fn cut_corners_remembering<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    (min_gain, min_length, max_deviation): (f64, f64, f64),
    max_vertices: usize,
    stuck: &mut Stuck,
) -> usize {
    let space = &problem.space;
    let min_length = min_length.max(f64::MIN_POSITIVE);
    let mut cuts = 0;
    let mut i = 1;
    while i + 1 < path.len() && path.len() < max_vertices {
        let (a, v, b) = (&path[i - 1], &path[i], &path[i + 1]);
        let (la, lb) = (space.distance(a, v), space.distance(v, b));
        let old = la + lb;
        // Dropping v altogether gains the most; no cut can gain more.
        let chord = space.distance(a, b);
        if !improves(chord, old) || old - chord <= min_gain {
            i += 1;
            continue;
        }
        let key = Stuck::key(space, a, v, b);
        if stuck.holds(&key) {
            i += 1;
            continue;
        }
        let mut delta = 0.5 * la.min(lb);
        let mut found = None;
        let mut tried: Option<(S::State, S::State)> = None;
        while delta >= min_length {
            // p on a → v and q on v → b, on the segments' check grids where possible.
            let p = on_check_grid(problem, a, v, 1.0 - delta / la);
            let q = on_check_grid(problem, v, b, delta / lb);
            if tried.as_ref().is_some_and(|(tp, tq)| *tp == p && *tq == q) {
                delta *= 0.5;
                continue; // snapped to the same cut as the last try
            }
            let new = space.distance(a, &p) + space.distance(&p, &q) + space.distance(&q, b);
            if !improves(new, old) || old - new <= min_gain {
                break; // smaller cuts gain even less
            }
            // Motion checks first: see the smoothing pass.
            if problem.check_motion(&p, &q)
                && problem.check_motion(a, &p)
                && problem.check_motion(&q, b)
                && within_deviation(
                    problem,
                    &[a.clone(), v.clone(), b.clone()],
                    &[a.clone(), p.clone(), q.clone(), b.clone()],
                    max_deviation,
                )
            {
                found = Some((p, q));
                break;
            }
            tried = Some((p, q));
            delta *= 0.5;
        }
        match found {
            Some((p, q)) => {
                path[i] = p;
                path.insert(i + 1, q);
                cuts += 1;
                i += 2;
            }
            None => {
                stuck.insert(key);
                i += 1;
            }
        }
    }
    cuts
}

/// The [`cut_corners`] pass's options.
#[derive(Clone, Debug, PartialEq)]
pub struct CutCorners {
    /// A corner is cut only when that gains more than this fraction of the space's
    /// maximum extent (which keeps the number of vertices along curved obstacles
    /// moderate).
    pub min_gain: f64,
    /// Corners are cut at no less than this fraction of the space's maximum extent from
    /// the vertex.
    pub min_length: f64,
}

impl Default for CutCorners {
    fn default() -> Self {
        Self {
            min_gain: 1e-5,
            min_length: 1e-4,
        }
    }
}

impl Pass for CutCorners {
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize {
        let (min_gain, min_length) = (self.min_gain * cx.extent, self.min_length * cx.extent);
        let (max_vertices, max_deviation) = (cx.max_vertices, cx.max_deviation);
        cut_corners(cx.problem, path, min_gain, min_length, max_vertices, max_deviation)
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{assert_invariants, world, zigzag};
    use super::*;

    #[test]
    fn frees_a_vertex_pinned_against_the_disc() {
        let p = world();
        // The apex of the two tangents from (1, 5) and (9, 5), lifted a hair: moving the
        // apex alone toward the chord is blocked, cutting the corner is not.
        let apex = 5.0 + 4.0 * (0.25f64).asin().tan() + 1e-3;
        let before = vec![[1.0, 5.0], [5.0, apex], [9.0, 5.0]];
        let mut path = before.clone();
        assert_eq!(
            cut_corners(&p, &mut path, 1e-6, 1e-4, 100, f64::INFINITY),
            1
        );
        assert_eq!(path.len(), 4);
        assert!(p.path_cost(&path) < p.path_cost(&before) - 1e-3);
        assert_invariants(&p, &before, &path);
    }

    #[test]
    fn remembering_the_uncut_vertices_changes_no_cut() {
        let p = world();
        let apex = 5.0 + 4.0 * (0.25f64).asin().tan() + 1e-3;
        let mut skipped = 0;
        for before in [zigzag(), vec![[1.0, 5.0], [5.0, apex], [9.0, 5.0]]] {
            let (mut plain, mut remembered) = (before.clone(), before.clone());
            let mut stuck = Stuck::default();
            let options = (1e-6, 1e-4, f64::INFINITY);
            for round in 0..8 {
                let cuts = cut_corners(&p, &mut plain, 1e-6, 1e-4, 100, f64::INFINITY);
                skipped += usize::from(!stuck.0.is_empty());
                let remembered_cuts =
                    cut_corners_remembering(&p, &mut remembered, options, 100, &mut stuck);
                assert_eq!((cuts, &plain), (remembered_cuts, &remembered), "round {round}");
            }
            assert_invariants(&p, &before, &remembered);
        }
        assert!(skipped > 0, "no vertex was ever skipped");
    }

    #[test]
    fn keeps_invariants_and_the_vertex_cap() {
        let p = world();
        let before = zigzag();
        let mut path = before.clone();
        assert!(cut_corners(&p, &mut path, 0.0, 1e-3, 100, f64::INFINITY) > 0);
        assert_invariants(&p, &before, &path);
        let mut capped = before.clone();
        cut_corners(&p, &mut capped, 0.0, 1e-3, before.len() + 3, f64::INFINITY);
        assert_eq!(capped.len(), before.len() + 3);
        assert_invariants(&p, &before, &capped);
    }

    #[test]
    fn leaves_straight_vertices_and_small_gains_alone() {
        let p = world();
        let straight = vec![[1.0, 1.0], [2.0, 1.0], [3.0, 1.0]];
        let mut path = straight.clone();
        assert_eq!(cut_corners(&p, &mut path, 0.0, 1e-3, 100, f64::INFINITY), 0);
        assert_eq!(path, straight);
        let bend = vec![[1.0, 1.0], [2.0, 1.01], [3.0, 1.0]];
        let mut path = bend.clone();
        assert_eq!(
            cut_corners(&p, &mut path, 1e-3, 1e-3, 100, f64::INFINITY),
            0
        );
        assert_eq!(path, bend);
    }
}

//! The collapse-close-vertices pass.

use super::{cumulative, improves, within_deviation};
use crate::optimize::{Pass, PassContext};
use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// Cut out detours between vertices that are close to each other (OMPL's
/// `collapseCloseVertices`): for each vertex `i` in turn, the farthest later vertex `j`
/// (with `j > i + 1`) closer than `threshold` to it, whose direct segment is valid and
/// shorter (by more than [`MIN_GAIN`](super::MIN_GAIN)) than the sub-path from `i` to
/// `j`, replaces that sub-path.
///
/// Deterministic; distances are compared for all pairs (cheap), and only close pairs are
/// motion-checked. Returns the number of vertices removed.
///
/// ```
/// use pathmodes::optimize::passes::collapse;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::AlwaysValid;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 1.0], PlannerParams::default())
///     .unwrap();
/// // A loop: out to (5, 4) and back next to where it left.
/// let mut path = vec![[1.0, 1.0], [4.0, 1.0], [5.0, 4.0], [4.1, 1.0], [9.0, 1.0]];
/// assert_eq!(collapse(&p, &mut path, 0.5, f64::INFINITY), 1);
/// assert_eq!(path, vec![[1.0, 1.0], [4.0, 1.0], [4.1, 1.0], [9.0, 1.0]]);
/// ```
pub fn collapse<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    threshold: f64,
    max_deviation: f64,
) -> usize {
    if path.len() < 3 || threshold.is_nan() || threshold <= 0.0 {
        return 0;
    }
    let space = &problem.space;
    let before = path.len();
    // cum[k]: length of the path up to vertex k.
    let mut cum = cumulative(space, path);
    let mut i = 0;
    while i + 2 < path.len() {
        let mut cut = None;
        for j in (i + 2..path.len()).rev() {
            let d = space.distance(&path[i], &path[j]);
            if d < threshold
                && improves(d, cum[j] - cum[i])
                && problem.check_motion(&path[i], &path[j])
                && within_deviation(
                    problem,
                    &path[i..=j],
                    &[path[i].clone(), path[j].clone()],
                    max_deviation,
                )
            {
                cut = Some(j);
                break;
            }
        }
        if let Some(j) = cut {
            // The sub-path's cost, summed segment by segment (as path_cost does).
            let old: f64 = path[i..=j]
                .windows(2)
                .map(|w| space.distance(&w[0], &w[1]))
                .sum();
            if improves(space.distance(&path[i], &path[j]), old) {
                path.drain(i + 1..j);
                cum = cumulative(space, path);
            }
        }
        i += 1;
    }
    before - path.len()
}

/// The [`collapse`] pass's options.
#[derive(Clone, Debug, PartialEq)]
pub struct Collapse {
    /// Vertices closer than this fraction of the space's maximum extent are candidates
    /// for collapsing the detour between them.
    pub fraction: f64,
}

impl Default for Collapse {
    fn default() -> Self {
        Self { fraction: 0.01 }
    }
}

impl Pass for Collapse {
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize {
        collapse(cx.problem, path, self.fraction * cx.extent, cx.max_deviation)
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{assert_invariants, world, zigzag};
    use super::*;

    #[test]
    fn removes_a_loop_but_not_around_the_disc() {
        let p = world();
        // A loop before the disc, then over the disc.
        let before = vec![
            [1.0, 5.0],
            [2.0, 7.0],
            [2.0, 8.5],
            [1.5, 8.5],
            [2.1, 7.1],
            [5.0, 7.0],
            [9.0, 5.0],
        ];
        let mut path = before.clone();
        assert_eq!(collapse(&p, &mut path, 0.3, f64::INFINITY), 2);
        assert_eq!(
            path,
            vec![[1.0, 5.0], [2.0, 7.0], [2.1, 7.1], [5.0, 7.0], [9.0, 5.0]]
        );
        assert_invariants(&p, &before, &path);
    }

    #[test]
    fn keeps_invariants_on_the_zigzag() {
        let p = world();
        let before = zigzag();
        for threshold in [0.1, 0.6, 1.2, 3.0] {
            let mut path = before.clone();
            collapse(&p, &mut path, threshold, f64::INFINITY);
            assert_invariants(&p, &before, &path);
        }
    }
}

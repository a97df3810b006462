//! The subdivide pass.

use super::{not_costlier, on_check_grid};
use crate::optimize::{Pass, PassContext};
use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// Split every segment longer than `max_segment` into about equal pieces (along the
/// space's shortest segment, at the motion validator's check states), so that later
/// passes have vertices to move where the path bends.
///
/// Pieces are `max_segment` long or less, give or take one check step of the motion
/// validator. The path never grows beyond `max_vertices` vertices: when splitting everything at
/// `max_segment` would need more, the piece length is raised to fit (so the budget is
/// shared fairly along the path). A segment is split only when its pieces are
/// motion-valid and their total length does not exceed the segment's (up to rounding).
/// Returns the number of vertices inserted.
///
/// ```
/// use pathmodes::optimize::passes::subdivide;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::AlwaysValid;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 1.0], PlannerParams::default())
///     .unwrap();
/// let mut path = vec![[1.0, 1.0], [9.0, 1.0]];
/// assert_eq!(subdivide(&p, &mut path, 1.0, 100), 7);
/// assert!((path[1][0] - 2.0).abs() < 0.1); // on the check grid near (2, 1)
/// ```
pub fn subdivide<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    max_segment: f64,
    max_vertices: usize,
) -> usize {
    let budget = max_vertices.saturating_sub(path.len());
    if path.len() < 2 || budget == 0 || max_segment.is_nan() || max_segment <= 0.0 {
        return 0;
    }
    let space = &problem.space;
    let lengths: Vec<f64> = path
        .windows(2)
        .map(|w| space.distance(&w[0], &w[1]))
        .collect();
    let total: f64 = lengths.iter().sum();
    // With pieces of length ≥ total / budget, at most `budget` vertices are inserted.
    let piece = max_segment.max(total / budget as f64);
    let mut left = budget;
    let mut out = Vec::with_capacity(path.len() + budget);
    out.push(path[0].clone());
    for (w, &d) in path.windows(2).zip(&lengths) {
        let (a, b) = (&w[0], &w[1]);
        let pieces = ((d / piece).ceil() as usize).clamp(1, left + 1);
        if pieces > 1 {
            // Split points on the motion validator's check grid of the segment, so that
            // the pieces are checked where the segment was; evenly when the grid is too
            // coarse to give distinct points.
            let mut inner: Vec<S::State> = (1..pieces)
                .map(|k| on_check_grid(problem, a, b, k as f64 / pieces as f64))
                .collect();
            if inner.windows(2).any(|w| w[0] == w[1]) {
                inner = (1..pieces)
                    .map(|k| space.interpolate(a, b, k as f64 / pieces as f64))
                    .collect();
            }
            let mut cost = 0.0;
            let mut valid = true;
            let mut prev = a;
            for s in inner.iter().chain(std::iter::once(b)) {
                cost += space.distance(prev, s);
                if !problem.check_motion(prev, s) {
                    valid = false;
                    break;
                }
                prev = s;
            }
            if valid && not_costlier(cost, d) {
                left -= inner.len();
                out.extend(inner);
            }
        }
        out.push(b.clone());
    }
    let inserted = out.len() - path.len();
    *path = out;
    inserted
}

/// The [`subdivide`] pass's options.
#[derive(Clone, Debug, PartialEq)]
pub struct Subdivide {
    /// Segments longer than this fraction of the space's maximum extent are subdivided
    /// (up to [`PassContext::max_vertices`] vertices).
    pub max_segment_fraction: f64,
}

impl Default for Subdivide {
    fn default() -> Self {
        Self {
            max_segment_fraction: 0.05,
        }
    }
}

impl Pass for Subdivide {
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize {
        let max_segment = self.max_segment_fraction * cx.extent;
        subdivide(cx.problem, path, max_segment, cx.max_vertices)
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{assert_invariants, world, zigzag};
    use super::*;

    #[test]
    fn splits_long_segments_and_keeps_invariants() {
        let p = world();
        let before = vec![[1.0, 5.0], [1.0, 9.0], [9.0, 9.0], [9.0, 5.0]];
        let mut path = before.clone();
        let n = subdivide(&p, &mut path, 0.5, 100);
        assert_eq!(n, 7 + 15 + 7);
        assert_invariants(&p, &before, &path);
        // Pieces are at most max_segment, give or take one check step.
        let step = p.motion.resolution();
        assert!(
            path.windows(2)
                .all(|w| p.space.distance(&w[0], &w[1]) <= 0.5 + step)
        );
    }

    #[test]
    fn respects_the_vertex_cap() {
        let p = world();
        let before = zigzag();
        for cap in [before.len(), before.len() + 1, 30, 60] {
            let mut path = before.clone();
            subdivide(&p, &mut path, 0.01, cap);
            assert!(
                path.len() <= cap.max(before.len()),
                "{} > {cap}",
                path.len()
            );
            assert_invariants(&p, &before, &path);
        }
    }

    #[test]
    fn short_segments_are_left_alone() {
        let p = world();
        let mut path = zigzag();
        assert_eq!(subdivide(&p, &mut path, 5.0, 100), 0);
        assert_eq!(path, zigzag());
    }
}

//! The [`Simplifier`](super::Simplifier)'s passes, one per file, in the spirit of OMPL's
//! `PathSimplifier`.
//!
//! Every pass edits a path in place and
//! - keeps its end points (the first and last state are never touched);
//! - motion-checks every segment it creates with [`Problem::check_motion`], in path order
//!   (as [`Problem::check_path`] does), so a valid path stays valid and no new segment
//!   crosses an obstacle (at the motion validator's resolution);
//! - never increases the path's cost: a move is kept only when it lowers the cost of the
//!   part of the path it changes by more than [`MIN_GAIN`] (relative), so that no work is
//!   spent on, and no churn caused by, moves that gain only rounding noise; the one
//!   cost-neutral edit, splitting a segment, is allowed a relative slack of [`ROUNDING`].
//!
//! Each pass returns how many edits it made. Passes that cut an existing segment
//! ([`subdivide`], [`shortcut`], [`cut_corners`]) cut it at one of the states the motion
//! validator checks on it, so that its pieces are checked where it was: a segment valid
//! at its check states may clip an obstacle between them, and re-checking its pieces at
//! shifted states would otherwise often fail and freeze it in place.
//!
//! Note that a valid straight shortcut may pass an obstacle on its other side: like
//! OMPL's, these passes keep the path collision-free but do not promise to keep its
//! homotopy class.
//!
//! | pass | what it does |
//! |---|---|
//! | [`subdivide`] | splits long segments (bounded vertex count) |
//! | [`perturb`] | random local moves of single vertices, shrinking radius |
//! | [`shortcut`] | random shortcuts between points inside segments (OMPL's `shortcutPath`) |
//! | [`reduce`] | drops redundant vertices: bisection, then a greedy string-pulling sweep |
//! | [`collapse`] | cuts out loops between close vertices |
//! | [`cut_corners`] | deterministic partial shortcuts around each bend |
//! | [`smooth`] | moves vertices toward the midpoint of their neighbours |
//! | [`untwist`] | pose spaces: re-interpolates the orientation along pieces, positions kept |
//!
//! [`Problem::check_motion`]: crate::problem::Problem::check_motion
//! [`Problem::check_path`]: crate::problem::Problem::check_path

mod collapse;
mod cut;
mod perturb;
mod reduce;
mod shortcut;
mod smooth;
mod subdivide;
mod untwist;

pub use collapse::collapse;
pub use cut::cut_corners;
pub use perturb::perturb;
pub use reduce::{BISECT_BENDS, NEAR_DUPLICATE, reduce};
pub use shortcut::shortcut;
pub use smooth::smooth;
pub use subdivide::subdivide;
pub use untwist::untwist;

/// Relative slack allowed, for floating-point rounding, when a cost-neutral edit (a split
/// segment) is compared with what it replaces.
pub const ROUNDING: f64 = 1e-14;

/// Smallest relative gain for which a pass changes the path: a vertex lying on the
/// segment of its neighbours (up to rounding) is neither dropped nor moved.
pub const MIN_GAIN: f64 = 1e-12;

/// Whether `new` is not costlier than `old`, up to [`ROUNDING`].
pub(crate) fn not_costlier(new: f64, old: f64) -> bool {
    new <= old + ROUNDING * old.abs()
}

/// Whether `new` is cheaper than `old` by more than [`MIN_GAIN`] of it.
pub(crate) fn improves(new: f64, old: f64) -> bool {
    new < old - MIN_GAIN * old.abs()
}

/// The state a fraction `t` along the segment `a → b`, moved to the nearest of the states
/// the motion validator checks on that segment (`k / n` of the way for `n` =
/// ⌈length / resolution⌉, as [`MotionValidator::check`] does), unless that would be an
/// end of the segment.
///
/// A piece of the segment cut there is checked at the segment's own check states (up to
/// rounding), so a piece of a valid segment stays valid. This only makes cuts likelier to
/// succeed: every piece is still motion-checked, and should the validator's scheme change,
/// nothing but the success rate changes.
///
/// [`MotionValidator::check`]: crate::validity::MotionValidator::check
/// Whether replacing the sub-path `old` by `new` (same end points) moves the path by at most
/// `max_deviation` (symmetric Hausdorff distance). Every pass asks this before it edits, so
/// one edit is a small deformation: it cannot jump to the far side of an obstacle wider than
/// about `2 · max_deviation`, which keeps the optimizer local (it converges to the mode whose
/// basin the path is in instead of switching homotopy class through a long shortcut).
/// A non-finite or non-positive `max_deviation` disables the test.
pub fn within_deviation<S: crate::space::StateSpace>(
    problem: &crate::problem::Problem<S>,
    old: &[S::State],
    new: &[S::State],
    max_deviation: f64,
) -> bool {
    if !(max_deviation.is_finite() && max_deviation > 0.0) {
        return true;
    }
    let space = &problem.space;
    // Each point of either piece is within half that piece's length of a shared end
    // point, so two short pieces cannot deviate by more than `max_deviation`.
    let length =
        |p: &[S::State]| -> f64 { p.windows(2).map(|w| space.distance(&w[0], &w[1])).sum() };
    if length(old).max(length(new)) <= 2.0 * max_deviation {
        return true;
    }
    let step = max_deviation / 2.0;
    let a = crate::distance::densify(space, old, step);
    let b = crate::distance::densify(space, new, step);
    if let (Some(pa), Some(pb)) = (
        crate::distance::positions(space, &a),
        crate::distance::positions(space, &b),
    ) {
        let kind = crate::distance::Equivalence::Symmetric;
        return crate::distance::point_hausdorff(&pa, &pb, kind, max_deviation) <= max_deviation;
    }
    // A monotone walk bounds the distance from above in linear time; most accepted edits
    // are gentle deformations that it settles, leaving the quadratic exact test to the
    // doubtful ones.
    if crate::distance::frechet_upper_bound(space, &a, &b) <= max_deviation {
        return true;
    }
    let kind = crate::distance::Equivalence::Symmetric;
    crate::distance::hausdorff(space, &a, &b, kind, max_deviation) <= max_deviation
}

/// `cum[k]`: the length of `path` up to vertex `k` (`cum[0] = 0`).
pub(crate) fn cumulative<S: crate::space::StateSpace>(space: &S, path: &[S::State]) -> Vec<f64> {
    let mut cum = Vec::with_capacity(path.len());
    let mut total = 0.0;
    cum.push(0.0);
    for w in path.windows(2) {
        total += space.distance(&w[0], &w[1]);
        cum.push(total);
    }
    cum
}

pub(crate) fn on_check_grid<S: crate::space::StateSpace>(
    problem: &crate::problem::Problem<S>,
    a: &S::State,
    b: &S::State,
    t: f64,
) -> S::State {
    let space = &problem.space;
    let n = (space.distance(a, b) / problem.motion.resolution()).ceil();
    if (2.0..1e9).contains(&n) {
        let k = (t * n).round();
        if k >= 1.0 && k <= n - 1.0 {
            return space.interpolate(a, b, k / n);
        }
    }
    space.interpolate(a, b, t)
}

#[cfg(test)]
pub(crate) mod fixtures {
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
            polygons: vec![
                Polygon::new(vec![[7.0, 2.0], [8.0, 2.0], [8.0, 3.0], [7.0, 3.0]]).unwrap(),
            ],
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
}

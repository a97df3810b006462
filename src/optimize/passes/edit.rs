//! The rules every pass's edits follow: what counts as a gain, the rounding slack, the
//! locality test, and where a segment is cut.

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

/// The vertices a pass could not move, by the vertex and its two neighbours: the moves
/// of [`smooth`](super::smooth) and [`cut_corners`](super::cut_corners) at a vertex
/// depend on those three states alone (and the pass's options), so one that failed fails
/// again until one of them moves. Skipping them gives the same path for far fewer motion
/// checks: near convergence most vertices are pressed against an obstacle, and each
/// failed attempt costs every halving's motion checks. One per pass and options.
#[derive(Debug, Default)]
pub(crate) struct Stuck(pub(super) std::collections::HashSet<Vec<u64>>);

impl Stuck {
    /// The key of vertex `v` between `a` and `b`: their coordinates' bits.
    pub(crate) fn key<S: crate::space::StateSpace>(
        space: &S,
        a: &S::State,
        v: &S::State,
        b: &S::State,
    ) -> Vec<u64> {
        [a, v, b]
            .into_iter()
            .flat_map(|s| space.coordinates(s))
            .map(f64::to_bits)
            .collect()
    }

    /// Whether the move of `key` is known to fail.
    pub(crate) fn holds(&self, key: &[u64]) -> bool {
        self.0.contains(key)
    }

    /// Remember that the move of `key` fails.
    pub(crate) fn insert(&mut self, key: Vec<u64>) {
        self.0.insert(key);
    }
}

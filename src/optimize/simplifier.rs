//! [`Simplifier`]: the default single-mode optimizer, composed of the [`passes`].

use super::PathOptimizer;
use super::passes::{collapse, cut_corners, perturb, reduce, shortcut, smooth, subdivide, untwist};
use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::SeedableRng;

/// A deterministic path simplifier in the spirit of OMPL's `PathSimplifier`, as the
/// paper's authors used it: one [`iterate`](PathOptimizer::iterate) runs, on the path's
/// length in the space's metric,
///
/// 0. [`untwist`] (pose spaces only: the body's orientation re-interpolated along pieces
///    of the path, positions kept);
/// 1. [`collapse`] (loops between close vertices) and [`reduce`] (string pulling);
/// 2. [`subdivide`] (segments longer than `max_segment_fraction` × extent, at most
///    `max_vertices` vertices), which gives the next passes vertices to move and keeps the
///    segments they re-check short;
/// 3. [`shortcut`] (random, also between points inside segments), [`cut_corners`]
///    (deterministic partial shortcuts around each bend), [`smooth`] (vertices toward
///    their neighbours' midpoint) and [`perturb`] (random moves with a radius shrinking
///    from [`PlannerParams::perturb_fraction`] × extent to `perturb_shrink` of that);
/// 4. [`reduce`] again.
///
/// Each pass (public in [`passes`](super::passes), for other compositions) keeps the end
/// points, motion-checks every segment it creates and never increases the cost. On top
/// of that `iterate` checks the result as a whole and returns
/// its input unchanged when the result is invalid, moved an end point, or is costlier
/// than the input by more than 1e-12 relative. Randomness comes only from a
/// [`PlannerRng`] seeded with the `seed` argument, so the result depends only on the
/// path, the seed and the problem.
///
/// The work per iteration is bounded by the knobs below (numbers of attempts and sweeps,
/// and the vertex cap). Vertices that subdivision put on straight stretches stay there
/// (dropping them would only make the next iteration add them again), so a converged
/// path has about `length / (max_segment_fraction × extent)` vertices plus those where it
/// bends.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::optimize::Simplifier;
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
/// let mut path = vec![[1.0, 5.0], [2.0, 8.0], [5.0, 9.0], [8.0, 8.0], [9.0, 5.0]];
/// let simplifier = Simplifier::default();
/// for seed in 0..30 {
///     path = simplifier.iterate(&p, &path, seed);
/// }
/// let shortest = 2.0 * 15f64.sqrt() + std::f64::consts::PI - 2.0 * 0.25f64.acos();
/// assert!(p.check_path(&path));
/// assert!(p.path_cost(&path) < 1.01 * shortest);
/// ```
///
/// [`PlannerParams::perturb_fraction`]: crate::problem::PlannerParams::perturb_fraction
#[derive(Clone, Debug, PartialEq)]
pub struct Simplifier {
    /// Random shortcut attempts per iteration.
    pub shortcut_attempts: usize,
    /// Largest arc-length distance between the two ends of a shortcut, as a fraction of
    /// the path's length (OMPL's `rangeRatio`).
    pub shortcut_range: f64,
    /// Shortcut ends closer than this fraction of the path's length to a vertex snap to
    /// it (OMPL's `snapToVertex`).
    pub shortcut_snap: f64,
    /// Random perturbation attempts per iteration.
    pub perturb_attempts: usize,
    /// The perturbation radius shrinks, within an iteration, from
    /// `perturb_fraction` × extent down to this fraction of it.
    pub perturb_shrink: f64,
    /// Sweeps of the smoothing pass per iteration.
    pub smooth_rounds: usize,
    /// Halvings of the smoothing step: a vertex moves at least `2^-smooth_halvings` of the
    /// way to its neighbours' midpoint, or not at all.
    pub smooth_halvings: u32,
    /// Segments longer than this fraction of the space's maximum extent are subdivided.
    pub max_segment_fraction: f64,
    /// Subdivision never grows the path beyond this many vertices.
    pub max_vertices: usize,
    /// A corner is cut only when that gains more than this fraction of the space's
    /// maximum extent (which keeps the number of vertices along curved obstacles
    /// moderate).
    pub cut_min_gain: f64,
    /// Corners are cut at no less than this fraction of the space's maximum extent from
    /// the vertex.
    pub cut_min_length: f64,
    /// Largest change one edit may make to the path (symmetric Hausdorff distance between
    /// the old and the new piece), as a fraction of the problem's ε. This keeps the
    /// optimizer local: a long shortcut that would carry the path to the other side of an
    /// obstacle (another mode) is refused, so every proposal converges within its own
    /// basin. 0 (or infinity) allows any edit, as OMPL's simplifier does.
    pub max_deviation: f64,
    /// Vertices closer than this fraction of the space's maximum extent are candidates
    /// for collapsing the detour between them.
    pub collapse_fraction: f64,
    /// Whether to run [`untwist`] first (pose spaces only; a no-op elsewhere), which
    /// straightens the body's orientation along the path without moving its positions.
    pub untwist: bool,
}

impl Default for Simplifier {
    fn default() -> Self {
        Self {
            shortcut_attempts: 20,
            shortcut_range: 0.5,
            shortcut_snap: 0.005,
            perturb_attempts: 40,
            perturb_shrink: 0.1,
            smooth_rounds: 2,
            smooth_halvings: 4,
            max_segment_fraction: 0.05,
            max_vertices: 100,
            cut_min_gain: 1e-5,
            cut_min_length: 1e-4,
            collapse_fraction: 0.01,
            max_deviation: 0.5,
            untwist: true,
        }
    }
}

impl Simplifier {
    /// The simplifier with its default knobs (the same as [`Simplifier::default`]).
    pub fn new() -> Self {
        Self::default()
    }

    /// One iteration without the final guard (every pass keeps the invariants itself).
    fn run_passes<S: StateSpace>(&self, problem: &Problem<S>, path: &mut Path<S>, seed: u64) {
        let mut rng = PlannerRng::seed_from_u64(seed);
        let extent = problem.space.maximum_extent();
        let dev = self.max_deviation * problem.params.epsilon;
        if self.untwist {
            untwist(problem, path);
        }
        collapse(problem, path, self.collapse_fraction * extent, dev);
        reduce(problem, path, dev);
        subdivide(
            problem,
            path,
            self.max_segment_fraction * extent,
            self.max_vertices,
        );
        shortcut(
            problem,
            path,
            &mut rng,
            self.shortcut_attempts,
            self.shortcut_range,
            self.shortcut_snap,
            dev,
        );
        cut_corners(
            problem,
            path,
            self.cut_min_gain * extent,
            self.cut_min_length * extent,
            self.max_vertices,
            dev,
        );
        smooth(problem, path, self.smooth_rounds, self.smooth_halvings, dev);
        let step = problem.params.perturb_fraction * extent;
        perturb(
            problem,
            path,
            &mut rng,
            self.perturb_attempts,
            step,
            step * self.perturb_shrink,
            dev,
        );
        reduce(problem, path, dev);
    }
}

impl<S: StateSpace> PathOptimizer<S> for Simplifier {
    fn iterate(&self, problem: &Problem<S>, path: &[S::State], seed: u64) -> Path<S> {
        if path.len() < 3 {
            return path.to_vec();
        }
        let mut out = path.to_vec();
        self.run_passes(problem, &mut out, seed);
        if out == path {
            // Nothing changed (the common case near convergence): no need to re-check.
            return out;
        }
        let before = problem.path_cost(path);
        let after = problem.path_cost(&out);
        let ends_kept = out.first() == path.first() && out.last() == path.last();
        let not_costlier = after <= before + 1e-12 * before.abs();
        if ends_kept && not_costlier && problem.check_path(&out) {
            out
        } else {
            path.to_vec()
        }
    }
}

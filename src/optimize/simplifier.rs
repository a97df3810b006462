//! [`Simplifier`]: the default single-mode optimizer, composed of the [`passes`].

use super::passes::Pipeline;
use super::{PassContext, PathOptimizer};
use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::SeedableRng;

/// A deterministic path simplifier in the spirit of OMPL's `PathSimplifier`, as the
/// paper's authors used it: one [`iterate`](PathOptimizer::iterate) runs, on the path's
/// length in the space's metric,
///
/// 0. [`Untwist`] (pose spaces only: the body's orientation re-interpolated along pieces
///    of the path, positions kept);
/// 1. [`Collapse`] (loops between close vertices) and [`Reduce`] (string pulling);
/// 2. [`Subdivide`] (segments longer than `max_segment_fraction` × extent, at most
///    `max_vertices` vertices), which gives the next passes vertices to move and keeps the
///    segments they re-check short;
/// 3. [`Shortcut`] (random, also between points inside segments), [`CutCorners`]
///    (deterministic partial shortcuts around each bend), [`Smooth`] (vertices toward
///    their neighbours' midpoint) and [`Perturb`] (random moves with a radius shrinking
///    from [`PlannerParams::perturb_fraction`] × extent to `shrink` of that);
/// 4. [`Reduce`] again.
///
/// These are the fields of [`Pipeline`], in its order; each holds its pass's options.
/// Each pass (public in [`passes`](super::passes), for other compositions) keeps the end
/// points, motion-checks every segment it creates and never increases the cost. On top
/// of that `iterate` checks the result as a whole and returns
/// its input unchanged when the result is invalid, moved an end point, or is costlier
/// than the input by more than 1e-12 relative. Randomness comes only from a
/// [`PlannerRng`] seeded with the `seed` argument, so the result depends only on the
/// path, the seed and the problem.
///
/// The work per iteration is bounded by the passes' options (numbers of attempts and
/// sweeps) and the vertex cap. Vertices that subdivision put on straight stretches stay there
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
/// [`Untwist`]: super::passes::Untwist
/// [`Collapse`]: super::passes::Collapse
/// [`Reduce`]: super::passes::Reduce
/// [`Subdivide`]: super::passes::Subdivide
/// [`Shortcut`]: super::passes::Shortcut
/// [`CutCorners`]: super::passes::CutCorners
/// [`Smooth`]: super::passes::Smooth
/// [`Perturb`]: super::passes::Perturb
#[derive(Clone, Debug, PartialEq)]
pub struct Simplifier {
    /// The passes, in the order they run, each with its options.
    pub passes: Pipeline,
    /// Largest change one edit may make to the path (symmetric Hausdorff distance between
    /// the old and the new piece), as a fraction of the problem's ε. This keeps the
    /// optimizer local: a long shortcut that would carry the path to the other side of an
    /// obstacle (another mode) is refused, so every proposal converges within its own
    /// basin. 0 (or infinity) allows any edit, as OMPL's simplifier does.
    pub max_deviation: f64,
    /// Subdivision and corner cutting never grow the path beyond this many vertices.
    pub max_vertices: usize,
}

impl Default for Simplifier {
    fn default() -> Self {
        Self {
            passes: Pipeline::default(),
            max_deviation: 0.5,
            max_vertices: 100,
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
        let mut cx = PassContext {
            problem,
            rng: PlannerRng::seed_from_u64(seed),
            extent: problem.space.maximum_extent(),
            max_deviation: self.max_deviation * problem.epsilon(),
            max_vertices: self.max_vertices,
        };
        self.passes.run(&mut cx, path);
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

    /// [`tauten`](super::tauten) with the simplifier's deviation bound and vertex cap.
    fn polish(&self, problem: &Problem<S>, path: &[S::State]) -> Option<Path<S>> {
        let max_deviation = self.max_deviation * problem.epsilon();
        Some(super::tauten(
            problem,
            path,
            max_deviation,
            self.max_vertices,
        ))
    }
}

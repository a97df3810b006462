//! [`Pass`]: one step of the [`Simplifier`](super::Simplifier), with its own options.

use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};

/// What a pass gets besides the path: the problem, the iteration's random stream and the
/// limits every pass shares.
pub struct PassContext<'a, S: StateSpace> {
    /// The problem (space, validity, motion validator, parameters).
    pub problem: &'a Problem<S>,
    /// The iteration's random stream, seeded from its seed; the passes draw from it in the
    /// order they run, so an iteration depends only on the path, the seed and the problem.
    pub rng: PlannerRng,
    /// The space's maximum extent: passes give their lengths as fractions of it.
    pub extent: f64,
    /// Largest change one edit may make to the path, absolute (see
    /// [`within_deviation`](super::passes::within_deviation)); infinite or 0 allows any.
    pub max_deviation: f64,
    /// Passes that add vertices never grow the path beyond this many.
    pub max_vertices: usize,
}

/// One pass of the simplifier: a struct of the pass's options (its `Default` is the
/// simplifier's setting) that edits a path in place.
///
/// A pass keeps the invariants listed in [`passes`](super::passes): the end points stay,
/// every segment it creates is motion-checked, the cost never goes up, and no edit moves
/// the path by more than [`PassContext::max_deviation`]. Adding one to the simplifier is
/// a file in `src/optimize/passes/` and a line in the list of `passes/mod.rs`.
///
/// ```
/// use pathmodes::optimize::{Pass, PassContext};
/// use pathmodes::optimize::passes::Reduce;
/// use pathmodes::prelude::*;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::{Plane, PlannerRng};
/// use pathmodes::validity::PlaneObstacles;
/// use rand::SeedableRng;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("open", plane, PlaneObstacles::default(), [1.0, 5.0], [9.0, 5.0],
///     PlannerParams::default()).unwrap();
/// let mut cx = PassContext {
///     problem: &p,
///     rng: PlannerRng::seed_from_u64(0),
///     extent: p.space.maximum_extent(),
///     max_deviation: f64::INFINITY,
///     max_vertices: 100,
/// };
/// let mut path = vec![[1.0, 5.0], [3.0, 6.0], [9.0, 5.0]];
/// assert_eq!(Reduce.run(&mut cx, &mut path), 1);
/// assert_eq!(path, vec![[1.0, 5.0], [9.0, 5.0]]);
/// ```
pub trait Pass: Clone + std::fmt::Debug + Default + PartialEq + Send + Sync {
    /// Edit `path` once; returns the number of edits made.
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize;
}

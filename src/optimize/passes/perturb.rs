//! The perturb pass.

use super::{improves, within_deviation};
use crate::optimize::{Pass, PassContext};
use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::RngExt;

/// Random local moves of single interior vertices, with a radius shrinking within the
/// pass so that it both escapes coarse kinks and polishes a nearly taut path.
///
/// Each of `attempts` picks a random interior vertex among those where the path bends
/// (a vertex on the segment of its neighbours cannot be improved by moving it) and draws a
/// state with [`StateSpace::sample_near`] within a radius going geometrically from
/// `max_step` (first attempt) to `min_step` (last attempt). The move is kept when it
/// lowers the length of the vertex's two segments (by more than
/// [`MIN_GAIN`](super::MIN_GAIN)) and both new segments are valid. Returns the number of
/// moves kept.
///
/// ```
/// use pathmodes::optimize::passes::perturb;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::{Plane, PlannerRng};
/// use pathmodes::validity::AlwaysValid;
/// use rand::SeedableRng;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("free", plane, AlwaysValid, [1.0, 1.0], [9.0, 1.0], PlannerParams::default())
///     .unwrap();
/// let mut path = vec![[1.0, 1.0], [5.0, 2.0], [9.0, 1.0]];
/// let mut rng = PlannerRng::seed_from_u64(3);
/// assert!(perturb(&p, &mut path, &mut rng, 50, 0.5, 0.01, f64::INFINITY) > 0);
/// assert!(path[1][1] < 2.0);
/// ```
pub fn perturb<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    rng: &mut PlannerRng,
    attempts: usize,
    max_step: f64,
    min_step: f64,
    max_deviation: f64,
) -> usize {
    let n = path.len();
    if n < 3 || attempts == 0 || max_step.is_nan() || max_step <= 0.0 {
        return 0;
    }
    let space = &problem.space;
    let min_step = min_step.clamp(f64::MIN_POSITIVE, max_step);
    // radius_k = max_step · shrink^k, reaching min_step at the last attempt.
    let shrink = if attempts > 1 {
        (min_step / max_step).powf(1.0 / (attempts - 1) as f64)
    } else {
        1.0
    };
    // Vertices where the path bends: moving any other vertex cannot shorten the path.
    let bends = |path: &[S::State]| -> Vec<usize> {
        (1..n - 1)
            .filter(|&i| {
                let (a, v, b) = (&path[i - 1], &path[i], &path[i + 1]);
                let through = space.distance(a, v) + space.distance(v, b);
                improves(space.distance(a, b), through)
            })
            .collect()
    };
    let mut candidates = bends(path);
    let mut radius = max_step;
    let mut kept = 0;
    for _ in 0..attempts {
        if candidates.is_empty() {
            break;
        }
        let i = candidates[rng.random_range(0..candidates.len())];
        let candidate = space.sample_near(&path[i], radius, rng);
        radius *= shrink;
        let (a, v, b) = (&path[i - 1], &path[i], &path[i + 1]);
        let old = space.distance(a, v) + space.distance(v, b);
        let new = space.distance(a, &candidate) + space.distance(&candidate, b);
        // Motion checks first: see the smoothing pass.
        if improves(new, old)
            && problem.check_motion(a, &candidate)
            && problem.check_motion(&candidate, b)
            && within_deviation(
                problem,
                &[a.clone(), v.clone(), b.clone()],
                &[a.clone(), candidate.clone(), b.clone()],
                max_deviation,
            )
        {
            path[i] = candidate;
            kept += 1;
            candidates = bends(path);
        }
    }
    kept
}

/// The [`perturb`] pass's options.
#[derive(Clone, Debug, PartialEq)]
pub struct Perturb {
    /// Random perturbation attempts per iteration.
    pub attempts: usize,
    /// The radius shrinks, within an iteration, from
    /// [`PlannerParams::perturb_fraction`] × extent down to this fraction of it.
    ///
    /// [`PlannerParams::perturb_fraction`]: crate::problem::PlannerParams::perturb_fraction
    pub shrink: f64,
}

impl Default for Perturb {
    fn default() -> Self {
        Self {
            attempts: 40,
            shrink: 0.1,
        }
    }
}

impl Pass for Perturb {
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize {
        let step = cx.problem.params.perturb_fraction * cx.extent;
        let (attempts, shrunk) = (self.attempts, step * self.shrink);
        perturb(cx.problem, path, &mut cx.rng, attempts, step, shrunk, cx.max_deviation)
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{assert_invariants, world, zigzag};
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn improves_the_zigzag_and_keeps_invariants() {
        let p = world();
        for seed in 0..20 {
            let before = zigzag();
            let mut path = before.clone();
            let mut rng = PlannerRng::seed_from_u64(seed);
            assert!(perturb(&p, &mut path, &mut rng, 40, 0.3, 0.003, f64::INFINITY) > 0);
            assert_eq!(path.len(), before.len());
            assert!(p.path_cost(&path) < p.path_cost(&before));
            assert_invariants(&p, &before, &path);
        }
    }

    #[test]
    fn never_pushes_a_vertex_into_the_disc() {
        let p = world();
        // The middle vertex sits just above the disc: most moves toward the chord collide.
        let before = vec![[1.0, 5.0], [5.0, 6.05], [9.0, 5.0]];
        let mut path = before.clone();
        let mut rng = PlannerRng::seed_from_u64(7);
        perturb(&p, &mut path, &mut rng, 200, 0.5, 0.001, f64::INFINITY);
        assert_invariants(&p, &before, &path);
    }

    #[test]
    fn is_a_no_op_with_zero_step() {
        let p = world();
        let mut path = zigzag();
        let mut rng = PlannerRng::seed_from_u64(7);
        assert_eq!(
            perturb(&p, &mut path, &mut rng, 10, 0.0, 0.0, f64::INFINITY),
            0
        );
        assert_eq!(path, zigzag());
    }
}

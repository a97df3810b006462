//! The pipeline's other stages, each callable on an [`AnyProblem`] without naming the
//! space type: compressing a path database, making one, comparing two paths as modes,
//! and growing a roadmap alone (for the benchmarks).
//!
//! Why these are methods here and not only the generic functions they call: a generic
//! function is compiled again, at full optimization, in every crate that calls it for a
//! concrete space (release builds share no generic instances between crates). Called
//! through these methods, the estimator, the roadmap and the optimizer are compiled once,
//! in this library, and the command line, the examples and the tests link to them.

use crate::error::Result;
use crate::io::AnyProblem;
use crate::modes::{
    CompressOptions, Compression, PerturbOptions, RecordedPath, compress, perturbed_paths,
    same_mode,
};
use crate::optimize::Simplifier;
use crate::planners::RrtConnect;
use crate::problem::Problem;
use crate::roadmap::{RoadmapStats, SparseRoadmap};
use crate::space::{PlannerRng, StateSpace};
use rand::SeedableRng;
use std::time::Instant;

/// One roadmap grown on its own, and one seed-planner path (what `pathmodes bench
/// roadmap` reports per run; see [`AnyProblem::roadmap_trial`]).
#[derive(Clone, Debug)]
pub struct RoadmapTrial {
    /// Seconds the roadmap took to converge (or to reach the time limit).
    pub roadmap_s: f64,
    /// Whether it converged (M failures in a row) within the time limit.
    pub roadmap_converged: bool,
    /// Its size then.
    pub stats: RoadmapStats,
    /// Seconds RRT-Connect took to its first path; `None` when it found none.
    pub first_path_s: Option<f64>,
    /// That path's length once optimized until its cost stayed within ε_E for N_E
    /// iterations (as a mode converges in the database).
    pub first_path_length: Option<f64>,
}

impl AnyProblem {
    /// Compress recorded paths into modes with the default optimizer
    /// ([`compress`](crate::modes::compress)).
    pub fn compress(&self, paths: &[RecordedPath], options: &CompressOptions) -> Compression {
        crate::with_problem!(self, p => compress(p, &Simplifier::default(), paths, options))
    }

    /// A synthetic path database around `modes` (each a path as state coordinates, as in
    /// a [`ModeSet`](crate::modes::ModeSet)): see
    /// [`perturbed_paths`](crate::modes::perturbed_paths).
    pub fn perturbed_paths(
        &self,
        modes: &[Vec<Vec<f64>>],
        options: &PerturbOptions,
    ) -> Result<Vec<(usize, Vec<Vec<f64>>)>> {
        crate::with_problem!(self, p => {
            let typed = modes
                .iter()
                .map(|m| states_of(p, m))
                .collect::<Result<Vec<_>>>()?;
            Ok(perturbed_paths(p, &typed, options))
        })
    }

    /// `iterations` iterations of the default optimizer on `path` (state coordinates),
    /// iteration `i` with seed `first_seed + i`: the path and its cost.
    pub fn iterate_optimizer(
        &self,
        path: &[Vec<f64>],
        iterations: u64,
        first_seed: u64,
    ) -> Result<(Vec<Vec<f64>>, f64)> {
        use crate::optimize::PathOptimizer;
        crate::with_problem!(self, p => {
            let optimizer = Simplifier::default();
            let mut path = states_of(p, path)?;
            for i in 0..iterations {
                path = optimizer.iterate(p, &path, first_seed.wrapping_add(i));
            }
            let cost = p.path_cost(&path);
            Ok((path.iter().map(|s| p.space.coordinates(s)).collect(), cost))
        })
    }

    /// Whether two paths (state coordinates) are one mode by the mode database's own
    /// equivalence ([`same_mode`](crate::modes::same_mode)).
    ///
    /// ```
    /// let text = r#"
    /// name = "disc"
    /// [space]
    /// kind = "plane"
    /// bounds = [[0.0, 10.0], [0.0, 10.0]]
    /// [[obstacles]]
    /// circle = { center = [5.0, 5.0], radius = 1.0 }
    /// [query]
    /// start = [1.0, 5.0]
    /// goal = [9.0, 5.0]
    /// "#;
    /// let problem = pathmodes::io::parse_problem(text, "disc.toml".as_ref()).unwrap().problem;
    /// let above = [vec![1.0, 5.0], vec![5.0, 6.5], vec![9.0, 5.0]];
    /// let just_above = [vec![1.0, 5.0], vec![5.0, 6.6], vec![9.0, 5.0]];
    /// let below = [vec![1.0, 5.0], vec![5.0, 3.5], vec![9.0, 5.0]];
    /// assert!(problem.same_mode(&above, &just_above).unwrap());
    /// assert!(!problem.same_mode(&above, &below).unwrap());
    /// assert!(problem.same_mode(&above, &[vec![1.0, 5.0, 0.0]]).is_err());
    /// ```
    pub fn same_mode(&self, a: &[Vec<f64>], b: &[Vec<f64>]) -> Result<bool> {
        crate::with_problem!(self, p => Ok(same_mode(p, &states_of(p, a)?, &states_of(p, b)?)))
    }

    /// The roadmap's visibility radius Δ in the space's units
    /// ([`Problem::delta`](crate::problem::Problem::delta)).
    pub fn delta(&self) -> f64 {
        crate::with_problem!(self, p => p.delta())
    }

    /// The space's diameter ([`StateSpace::maximum_extent`]).
    pub fn maximum_extent(&self) -> f64 {
        crate::with_problem!(self, p => p.space.maximum_extent())
    }

    /// Grow the roadmap alone from `seed` until it converges or the time limit, then
    /// plan one path with RRT-Connect from the same seed and optimize it.
    pub fn roadmap_trial(&self, seed: u64) -> RoadmapTrial {
        crate::with_problem!(self, p => roadmap_trial(p, seed))
    }
}

/// The states of a path given as coordinates.
fn states_of<S: StateSpace>(p: &Problem<S>, path: &[Vec<f64>]) -> Result<Vec<S::State>> {
    path.iter()
        .map(|c| p.space.state_from_coordinates(c))
        .collect()
}

fn roadmap_trial<S: StateSpace>(p: &Problem<S>, seed: u64) -> RoadmapTrial {
    let limit = p.params.time_limit.unwrap_or(f64::INFINITY);
    let started = Instant::now();
    let mut roadmap = SparseRoadmap::new(p);
    let mut rng = PlannerRng::seed_from_u64(seed);
    while !roadmap.converged() && started.elapsed().as_secs_f64() < limit {
        roadmap.step(p, &mut rng);
    }
    let roadmap_s = started.elapsed().as_secs_f64();
    let rrt = RrtConnect {
        time_limit: p.params.time_limit,
        ..RrtConnect::default()
    };
    let started = Instant::now();
    let path = rrt.plan(p, &mut PlannerRng::seed_from_u64(seed));
    let first_path_s = path.as_ref().map(|_| started.elapsed().as_secs_f64());
    RoadmapTrial {
        roadmap_s,
        roadmap_converged: roadmap.converged(),
        stats: roadmap.stats(),
        first_path_s,
        first_path_length: path.map(|path| simplified_length(p, path, seed)),
    }
}

/// Iterate the optimizer until the cost has stayed within ε_E for N_E iterations (as a
/// mode converges in the database); the final length.
fn simplified_length<S: StateSpace>(p: &Problem<S>, mut path: Vec<S::State>, seed: u64) -> f64 {
    use crate::optimize::PathOptimizer;
    let simplifier = Simplifier::default();
    let mut anchor = p.path_cost(&path);
    let mut stable = 0;
    for i in 0..1000u64 {
        path = simplifier.iterate(p, &path, seed.wrapping_mul(1000).wrapping_add(i));
        let cost = p.path_cost(&path);
        if p.cost_unchanged(anchor, cost) {
            stable += 1;
            if stable >= p.params.n_e {
                break;
            }
        } else {
            stable = 0;
            anchor = cost;
        }
    }
    p.path_cost(&path)
}

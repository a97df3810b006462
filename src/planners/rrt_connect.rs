//! [`RrtConnect`]: bidirectional rapidly-exploring random trees (Kuffner & LaValle 2000),
//! the usual way to a first path fast.

use crate::nearest::Gnat;
use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::{RngExt, SeedableRng};
use rayon::prelude::*;
use std::time::Instant;

/// RRT-Connect: one tree from the start, one from the goal; each sample extends one tree
/// by at most `range` and then pulls the other tree towards the new state until it
/// reaches it or is blocked; the trees swap roles after each sample. Works on any
/// [`StateSpace`] through the problem's state and motion validity, and is deterministic
/// for a given random number generator.
///
/// ```
/// use pathmodes::planners::RrtConnect;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::{Plane, PlannerRng};
/// use pathmodes::validity::{Circle, PlaneObstacles};
/// use rand::SeedableRng;
/// let world = PlaneObstacles {
///     circles: vec![Circle { center: [5.0, 5.0], radius: 2.0 }],
///     ..Default::default()
/// };
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("disc", plane, world, [1.0, 5.0], [9.0, 5.0], PlannerParams::default())
///     .unwrap();
/// let path = RrtConnect::default().plan(&p, &mut PlannerRng::seed_from_u64(1)).unwrap();
/// assert_eq!(path.first(), Some(&[1.0, 5.0]));
/// assert_eq!(path.last(), Some(&[9.0, 5.0]));
/// assert!(p.check_path(&path));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RrtConnect {
    /// Longest tree edge, as a fraction of the space's maximum extent (OMPL's default
    /// range is 0.2 of the extent).
    pub range_fraction: f64,
    /// Give up after this many samples (per search).
    pub max_samples: u64,
    /// Give up after this many seconds (none when absent).
    pub time_limit: Option<f64>,
    /// Independent searches run side by side (see [`RrtConnect::plan`]).
    pub searches: usize,
}

impl Default for RrtConnect {
    fn default() -> Self {
        Self {
            range_fraction: 0.2,
            max_samples: 100_000,
            time_limit: None,
            searches: 4,
        }
    }
}

/// A tree of states, each with the index of its parent (the root is its own parent),
/// indexed by a [`Gnat`] for the nearest-state queries.
struct Tree<St> {
    states: Vec<St>,
    parents: Vec<usize>,
    index: Gnat,
}

/// What one extension did.
enum Extend {
    /// Blocked: nothing added.
    Trapped,
    /// Added a state `range` towards the target.
    Advanced(usize),
    /// The tree now holds the target (index of that state).
    Reached(usize),
}

impl<St: Clone> Tree<St> {
    fn new(root: St) -> Self {
        let mut index = Gnat::new();
        // One item: the distance is never evaluated.
        index.add(|_, _| 0.0);
        Self {
            states: vec![root],
            parents: vec![0],
            index,
        }
    }

    /// The states from the root to `i`.
    fn branch(&self, mut i: usize) -> Vec<St> {
        let mut states = vec![self.states[i].clone()];
        while self.parents[i] != i {
            i = self.parents[i];
            states.push(self.states[i].clone());
        }
        states.reverse();
        states
    }
}

impl RrtConnect {
    /// A valid path from the problem's start to its goal, or `None` when the sample or
    /// time budget ran out first.
    ///
    /// Runs [`RrtConnect::searches`] independent searches side by side (in parallel when
    /// threads are free), each with its own random stream drawn from `rng`: RRT run
    /// times are heavy-tailed, and the best of a few independent runs cuts the tail. The
    /// schedule is counted in samples, not seconds (round `r` gives
    /// [`ROUND_SAMPLES`] samples to each of the first `min(searches, 2^r)` searches;
    /// of those that finish in a round, the one that needed the fewest samples wins,
    /// then the lowest-numbered), so the path depends on the seed only, never on the
    /// thread count or the machine — unless the time limit cuts the search short.
    pub fn plan<S: StateSpace>(
        &self,
        problem: &Problem<S>,
        rng: &mut PlannerRng,
    ) -> Option<Path<S>> {
        let started = Instant::now();
        let out_of_time = || {
            self.time_limit
                .is_some_and(|t| started.elapsed().as_secs_f64() >= t)
        };
        let range = self.range_fraction * problem.space.maximum_extent();
        let mut searches: Vec<Search<S>> = (0..self.searches.max(1))
            .map(|_| Search::new(problem, PlannerRng::seed_from_u64(rng.random::<u64>())))
            .collect();
        let mut round = 0u32;
        while searches.iter().any(|s| s.samples < self.max_samples) {
            if out_of_time() {
                return None;
            }
            let active = searches.len().min(1 << round.min(16));
            round += 1;
            let budget = self.max_samples;
            let step = |(k, search): (usize, &mut Search<S>)| {
                let samples = ROUND_SAMPLES.min(budget.saturating_sub(search.samples));
                search
                    .run(problem, range, samples, &out_of_time)
                    .map(|(used, path)| (used, k, path))
            };
            // A lone search runs inline: waking the pool costs more than an easy problem.
            let finished = if active == 1 {
                step((0, &mut searches[0]))
            } else {
                searches[..active]
                    .par_iter_mut()
                    .enumerate()
                    .filter_map(&step)
                    .min_by_key(|&(used, k, _)| (used, k))
            };
            if let Some((_, _, path)) = finished {
                return Some(path);
            }
        }
        None
    }
}

/// Samples each active search takes per round of [`RrtConnect::plan`].
pub const ROUND_SAMPLES: u64 = 128;

/// One bidirectional search: its two trees and its random stream.
struct Search<S: StateSpace> {
    from_start: Tree<S::State>,
    from_goal: Tree<S::State>,
    start_grows: bool,
    rng: PlannerRng,
    samples: u64,
}

impl<S: StateSpace> Search<S> {
    fn new(problem: &Problem<S>, rng: PlannerRng) -> Self {
        Self {
            from_start: Tree::new(problem.start.clone()),
            from_goal: Tree::new(problem.goal.clone()),
            start_grows: true,
            rng,
            samples: 0,
        }
    }

    /// Up to `samples` more samples; the path and how many samples of this call it took
    /// once the trees meet.
    fn run(
        &mut self,
        problem: &Problem<S>,
        range: f64,
        samples: u64,
        out_of_time: &(impl Fn() -> bool + Sync),
    ) -> Option<(u64, Path<S>)> {
        for used in 1..=samples {
            if out_of_time() {
                return None;
            }
            self.samples += 1;
            let q = problem.space.sample_uniform(&mut self.rng);
            let start_grows = self.start_grows;
            self.start_grows = !start_grows;
            let (grow, pull) = if start_grows {
                (&mut self.from_start, &mut self.from_goal)
            } else {
                (&mut self.from_goal, &mut self.from_start)
            };
            if let Extend::Advanced(i) | Extend::Reached(i) = extend(problem, grow, &q, range) {
                let target = grow.states[i].clone();
                loop {
                    match extend(problem, pull, &target, range) {
                        Extend::Advanced(_) if !out_of_time() => continue,
                        Extend::Reached(j) => {
                            let (s, g) = if start_grows { (i, j) } else { (j, i) };
                            return Some((used, join(&self.from_start, s, &self.from_goal, g)));
                        }
                        _ => break,
                    }
                }
            }
        }
        None
    }
}

/// Move `tree` from its state nearest `target` by at most `range` towards `target`.
fn extend<S: StateSpace>(
    problem: &Problem<S>,
    tree: &mut Tree<S::State>,
    target: &S::State,
    range: f64,
) -> Extend {
    let space = &problem.space;
    let (near, d) = tree
        .index
        .nearest(|i| space.distance(&tree.states[i], target))
        .unwrap_or((0, f64::INFINITY));
    if d <= 1e-12 * space.maximum_extent() {
        return Extend::Reached(near);
    }
    let reaches = d <= range;
    let next = if reaches {
        target.clone()
    } else {
        space.interpolate(&tree.states[near], target, range / d)
    };
    // A motion check covers its end state (`MotionValidity`'s contract).
    if !problem.check_motion(&tree.states[near], &next) {
        return Extend::Trapped;
    }
    tree.states.push(next);
    tree.parents.push(near);
    let states = &tree.states;
    let i = tree
        .index
        .add(|a, b| space.distance(&states[a], &states[b]));
    if reaches {
        Extend::Reached(i)
    } else {
        Extend::Advanced(i)
    }
}

/// Start → `s` in one tree, then `g` → goal in the other (`s` and `g` are the same
/// state, kept once).
fn join<St: Clone>(from_start: &Tree<St>, s: usize, from_goal: &Tree<St>, g: usize) -> Vec<St> {
    let mut path = from_start.branch(s);
    let mut back = from_goal.branch(g);
    back.pop();
    path.extend(back.into_iter().rev());
    path
}

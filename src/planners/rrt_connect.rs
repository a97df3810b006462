//! [`RrtConnect`]: bidirectional rapidly-exploring random trees (Kuffner & LaValle 2000),
//! the usual way to a first path fast.

use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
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
    /// Give up after this many samples.
    pub max_samples: u64,
    /// Give up after this many seconds (none when absent).
    pub time_limit: Option<f64>,
}

impl Default for RrtConnect {
    fn default() -> Self {
        Self {
            range_fraction: 0.2,
            max_samples: 100_000,
            time_limit: None,
        }
    }
}

/// A tree of states, each with the index of its parent (the root is its own parent).
struct Tree<St> {
    states: Vec<St>,
    parents: Vec<usize>,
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
        Self {
            states: vec![root],
            parents: vec![0],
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
        let mut from_start = Tree::new(problem.start.clone());
        let mut from_goal = Tree::new(problem.goal.clone());
        let mut start_grows = true;
        for _ in 0..self.max_samples {
            if out_of_time() {
                return None;
            }
            let q = problem.space.sample_uniform(rng);
            let (grow, pull) = if start_grows {
                (&mut from_start, &mut from_goal)
            } else {
                (&mut from_goal, &mut from_start)
            };
            if let Extend::Advanced(i) | Extend::Reached(i) = extend(problem, grow, &q, range) {
                let target = grow.states[i].clone();
                loop {
                    match extend(problem, pull, &target, range) {
                        Extend::Advanced(_) if !out_of_time() => continue,
                        Extend::Reached(j) => {
                            let (s, g) = if start_grows { (i, j) } else { (j, i) };
                            return Some(join(&from_start, s, &from_goal, g));
                        }
                        _ => break,
                    }
                }
            }
            start_grows = !start_grows;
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
        .states
        .iter()
        .enumerate()
        .map(|(i, s)| (i, space.distance(s, target)))
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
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
    if !problem.is_valid(&next) || !problem.check_motion(&tree.states[near], &next) {
        return Extend::Trapped;
    }
    tree.states.push(next);
    tree.parents.push(near);
    let i = tree.states.len() - 1;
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
